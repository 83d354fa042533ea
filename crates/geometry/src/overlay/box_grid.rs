//! A uniform grid of bucketed bounding boxes: which boxes may hold a
//! point, and which pairs of boxes may overlap. The overlay's noding and
//! its free-space tests ask these questions of up to hundreds of thousands
//! of pieces (a robot radius adds some forty per boundary vertex); a scan
//! of every box per question made them quadratic.
//!
//! Only a filter: every candidate is still decided by the exact
//! predicates, and a box is registered in every cell it touches (closed
//! intervals), so no true candidate is missed.

use crate::Point;

/// Axis-aligned boxes `(lo, hi)` bucketed in a grid of about one cell per
/// box.
pub(super) struct BoxGrid {
    lo: Point,
    /// Cell side in x and y.
    cell: (f64, f64),
    cols: usize,
    rows: usize,
    /// The boxes of each cell, by index.
    cells: Vec<Vec<u32>>,
    /// Boxes that would span more cells than [`BIG_ROWS`] rows of the
    /// grid (a long diagonal edge), kept aside and compared with
    /// everything.
    big: Vec<u32>,
    boxes: Vec<(Point, Point)>,
}

/// A box is registered in at most this many rows' worth of cells (a long
/// axis-parallel edge costs cells in proportion to its length); a box
/// spanning more area goes to the list compared with every box.
const BIG_ROWS: usize = 8;

/// The most cells per side: 2^11, four million cells at most.
const MAX_SIDE: usize = 1 << 11;

impl BoxGrid {
    pub(super) fn new(boxes: Vec<(Point, Point)>) -> Self {
        let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
        let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
        for (a, b) in &boxes {
            lo = Point::new(lo.x.min(a.x), lo.y.min(a.y));
            hi = Point::new(hi.x.max(b.x), hi.y.max(b.y));
        }
        let side = ((boxes.len() as f64).sqrt().ceil() as usize).clamp(1, MAX_SIDE);
        let extent = |a: f64, b: f64| {
            let w = (b - a) / side as f64;
            if w.is_finite() && w > 0.0 {
                w
            } else {
                1.0
            }
        };
        let cell = (extent(lo.x, hi.x), extent(lo.y, hi.y));
        let mut grid = Self {
            lo,
            cell,
            cols: side,
            rows: side,
            cells: vec![Vec::new(); side * side],
            big: Vec::new(),
            boxes: Vec::new(),
        };
        for (i, &(a, b)) in boxes.iter().enumerate() {
            let (c0, r0) = grid.cell_of(a);
            let (c1, r1) = grid.cell_of(b);
            if (c1 - c0 + 1) * (r1 - r0 + 1) > BIG_ROWS * side {
                grid.big.push(i as u32);
                continue;
            }
            for r in r0..=r1 {
                for c in c0..=c1 {
                    grid.cells[r * grid.cols + c].push(i as u32);
                }
            }
        }
        grid.boxes = boxes;
        grid
    }

    /// The cell holding `p`, clamped to the grid.
    fn cell_of(&self, p: Point) -> (usize, usize) {
        let at = |v: f64, lo: f64, w: f64, n: usize| {
            let k = ((v - lo) / w).floor();
            if k.is_nan() || k < 0.0 {
                0
            } else {
                (k as usize).min(n - 1)
            }
        };
        (
            at(p.x, self.lo.x, self.cell.0, self.cols),
            at(p.y, self.lo.y, self.cell.1, self.rows),
        )
    }

    /// The boxes that may hold `p` (closed boxes: all that do, and some
    /// that do not).
    pub(super) fn near(&self, p: Point) -> impl Iterator<Item = usize> + '_ {
        let (c, r) = self.cell_of(p);
        self.cells[r * self.cols + c]
            .iter()
            .chain(&self.big)
            .map(|&i| i as usize)
            .filter(move |&i| {
                let (a, b) = self.boxes[i];
                a.x <= p.x && p.x <= b.x && a.y <= p.y && p.y <= b.y
            })
    }

    /// Every pair `(i, j)`, `i < j`, of boxes that overlap (closed), each
    /// once: a pair is reported in the cell holding the low corner of the
    /// two boxes' intersection.
    pub(super) fn overlapping_pairs(&self) -> Vec<(usize, usize)> {
        let overlap = |i: usize, j: usize| {
            let ((ai, bi), (aj, bj)) = (self.boxes[i], self.boxes[j]);
            !(ai.x > bj.x || aj.x > bi.x || ai.y > bj.y || aj.y > bi.y)
        };
        let mut pairs = Vec::new();
        let mut is_big = vec![false; self.boxes.len()];
        for &b in &self.big {
            is_big[b as usize] = true;
        }
        for &b in &self.big {
            let b = b as usize;
            for (j, &big) in is_big.iter().enumerate() {
                // Two big boxes: once, from the smaller index.
                if j != b && (!big || b < j) && overlap(b, j) {
                    pairs.push((b.min(j), b.max(j)));
                }
            }
        }
        for (k, cell) in self.cells.iter().enumerate() {
            for (x, &i) in cell.iter().enumerate() {
                let (ai, bi) = self.boxes[i as usize];
                for &j in &cell[x + 1..] {
                    let (aj, bj) = self.boxes[j as usize];
                    if ai.x > bj.x || aj.x > bi.x || ai.y > bj.y || aj.y > bi.y {
                        continue;
                    }
                    let corner = Point::new(ai.x.max(aj.x), ai.y.max(aj.y));
                    let (c, r) = self.cell_of(corner);
                    if r * self.cols + c == k {
                        let (i, j) = (i as usize, j as usize);
                        pairs.push((i.min(j), i.max(j)));
                    }
                }
            }
        }
        pairs
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    proptest::proptest! {
        /// The grid's pairs are exactly the overlapping pairs, each once,
        /// and `near` finds every box holding a point.
        #[test]
        fn the_grid_finds_every_overlap_once(
            raw in proptest::collection::vec((-50.0f64..50.0, -50.0f64..50.0, 0.0f64..30.0, 0.0f64..30.0), 1..300),
            px in -50.0f64..80.0, py in -50.0f64..80.0,
        ) {
            let boxes: Vec<(Point, Point)> = raw
                .iter()
                .map(|&(x, y, w, h)| (Point::new(x, y), Point::new(x + w, y + h)))
                .collect();
            let grid = BoxGrid::new(boxes.clone());
            let mut got = grid.overlapping_pairs();
            got.sort_unstable();
            let mut want = Vec::new();
            for i in 0..boxes.len() {
                for j in i + 1..boxes.len() {
                    let ((a, b), (c, d)) = (boxes[i], boxes[j]);
                    if !(a.x > d.x || c.x > b.x || a.y > d.y || c.y > b.y) {
                        want.push((i, j));
                    }
                }
            }
            proptest::prop_assert_eq!(got, want);
            let p = Point::new(px, py);
            let mut near: Vec<usize> = grid.near(p).collect();
            near.sort_unstable();
            let holding: Vec<usize> = (0..boxes.len())
                .filter(|&i| boxes[i].0.x <= p.x && p.x <= boxes[i].1.x && boxes[i].0.y <= p.y && p.y <= boxes[i].1.y)
                .collect();
            proptest::prop_assert_eq!(near, holding);
        }
    }
}
