//! The oracle's minimum over pairs of seen nodes, and the pairs near it
//! kept for the next queries between the same two node lists.
//!
//! A query's length is the least `|s u| + D(u, v) + |v t|` over the nodes
//! `u` seen from `s` and `v` seen from `t`, computed in floats as
//! `(du + D) + dv`; the answer is the pair of least float sum, ties to the
//! least index in the lists (`u`'s first, then `v`'s), whatever order the
//! pairs are scanned in.
//!
//! A pair is left out where another pair is at least as short for every
//! `s` and `t` (by the triangle inequality): `(u, v)` when the graph's way
//! from `u` to `v` starts at a node `w` also seen from `s` (`(w, v)` is as
//! short: `|s w| <= |s u| + |u w|`), or ends through a node also seen from
//! `t` ([`ListMarks::dominated`]). Each such step is strictly nearer the other
//! end (the tables' invariant), so every pair left out leads to one kept,
//! and the least over the pairs kept is the distance, to rounding, as the
//! least over all is. Left out, the near-ties of a corridor (a wall's
//! vertices in a row, each the way to the next) no longer crowd the band.
//!
//! A game asks about two players a step apart many times with the same
//! seen nodes (the records of `side_record` hand them over). From the
//! second query between the same two lists, a scan keeps the pairs whose
//! sums are within a band above the least ([`PairBand`]; the first leaves
//! a mark only, so unrelated queries pay for no band).
//! While `s` and `t` stay within `δs` and `δt` of where the band was
//! scanned, every sum moves by at most `δs + δt`, so a pair left out (more
//! than the band above the least) cannot come down to the least of the
//! kept pairs as long as `2 (δs + δt)` and the sums' rounding stay below
//! the band ([`PairBand::holds`]): the least over the kept pairs, with the
//! same ties, is the least over all.

use super::hub_labels::Best;
use super::latest::Latest;
use super::mesh_engine::Marks;
use super::oracle::NO_NODE;
use crate::Point;
use std::rc::Rc;

/// Graph nodes seen from a point, with their positions. The distance of a
/// node from the point is `(position - point).norm()`, computed where a
/// sum needs it: a record's nodes serve every point it holds for, and a
/// band's minimum reads only the nodes of its pairs.
pub(super) type Seen = Rc<[(u32, Point)]>;

/// The distance of a seen node at `at` from `p`: the one rule every sum of
/// the oracle uses, so that a band's sums and a scan's are the same to the
/// bit.
#[inline]
pub(super) fn node_distance(at: Point, p: Point) -> f64 {
    (at - p).norm()
}

/// The relative margin for the rounding of a sum of three lengths (each a
/// rounded norm or table entry, then two additions: a few `eps` in all)
/// and of the bounds on how far the ends moved.
const PAIR_ROUNDING: f64 = 32.0 * f64::EPSILON;

/// The band kept above the least sum, relative to it: the pairs within it
/// are kept, and the band holds while the ends move less than about half
/// of it (a few dozen steps of a game at dt 1e-4 on a tree of unit
/// ribbons).
const PAIR_BAND: f64 = 1.0 / 8.0;

/// How many bands a thread keeps.
const PAIR_BANDS: usize = 8;

/// What a scan needs of the oracle: its all-pairs lengths and ways.
pub(super) struct Tables<'a> {
    /// The lengths, row by row.
    pub(super) length: &'a [f64],
    /// The first node of each way, row by row.
    pub(super) next: &'a [u32],
    /// Nodes per row.
    pub(super) n: usize,
}

/// The pairs of two node lists whose sums were within `band` of the least
/// when the ends were at `start` and `goal`.
struct PairBand {
    oracle: u64,
    from: Seen,
    to: Seen,
    start: Point,
    goal: Point,
    least: f64,
    band: f64,
    /// Indices into `from` and `to`.
    kept: Vec<(u32, u32)>,
}

impl PairBand {
    /// Whether the band is of these node lists (compared by node).
    fn of(&self, oracle: u64, from: &Seen, to: &Seen) -> bool {
        let same = |a: &Seen, b: &Seen| {
            Rc::ptr_eq(a, b)
                || (a.len() == b.len() && a.iter().zip(b.iter()).all(|(x, y)| x.0 == y.0))
        };
        self.oracle == oracle && same(&self.from, from) && same(&self.to, to)
    }

    /// Whether no pair left out can be least for ends at `start` and
    /// `goal`: twice the (bounded) moves plus the sums' rounding below
    /// the band.
    fn holds(&self, start: Point, goal: Point) -> bool {
        let moved = |a: Point, b: Point| (a.x - b.x).abs() + (a.y - b.y).abs();
        let moves = (moved(start, self.start) + moved(goal, self.goal)) * (1.0 + PAIR_ROUNDING);
        2.0 * moves * (1.0 + PAIR_ROUNDING) + PAIR_ROUNDING * (self.least + self.band) < self.band
    }
}

/// The nodes of a query's two lists, marked for the query (the mesh
/// engine's stamped [`Marks`]).
#[derive(Default)]
struct ListMarks {
    from: Marks,
    to: Marks,
}

impl ListMarks {
    /// Marks `from` and `to` (for `n` nodes) for a new query.
    fn mark(&mut self, n: usize, from: &Seen, to: &Seen) {
        self.from.start(n);
        self.to.start(n);
        for &(u, _) in from.iter() {
            self.from.mark(u);
        }
        for &(v, _) in to.iter() {
            self.to.mark(v);
        }
    }

    /// Whether the pair `(u, v)` is left out: the way from `u` to `v`
    /// starts at another node of `from`, or (the way from `v` to `u`) at
    /// another node of `to`.
    fn dominated(&self, tables: &Tables<'_>, u: u32, v: u32) -> bool {
        let hop = |a: u32, b: u32| tables.next[a as usize * tables.n + b as usize];
        let (w, x) = (hop(u, v), hop(v, u));
        (w != u && w != NO_NODE && self.from.is_marked(w))
            || (x != v && x != NO_NODE && self.to.is_marked(x))
    }
}

thread_local! {
    static MARKS: std::cell::RefCell<ListMarks> = std::cell::RefCell::new(ListMarks::default());
}

/// A thread's bands, the oldest replaced first.
#[derive(Default)]
struct Bands {
    bands: Latest<PairBand, PAIR_BANDS>,
    /// Queries answered from a band (for tests).
    #[cfg(test)]
    answered: usize,
}

thread_local! {
    static BANDS: std::cell::RefCell<Bands> = std::cell::RefCell::new(Bands::default());
}

/// The pair of least sum (ties to the least indices) over every pair of
/// `from` and `to`, the ends at `start` and `goal`: from the thread's band
/// of the same lists where it holds, else by a scan that keeps a new band.
pub(super) fn best_pair(
    oracle: u64,
    tables: &Tables<'_>,
    (start, from): (Point, &Seen),
    (goal, to): (Point, &Seen),
) -> Option<Best> {
    // The first query between two lists leaves only a mark (a band of
    // width 0, which never holds): a batch of unrelated queries pays for
    // no band; a repeated pair of lists (a game's players) keeps one.
    let (from_band, repeated) = BANDS.with(|b| {
        let bands = b.borrow();
        let mut repeated = false;
        for band in bands.bands.iter().filter(|band| band.of(oracle, from, to)) {
            repeated = true;
            if band.holds(start, goal) {
                let kept = band.kept.iter().map(|&(i, j)| (i as usize, j as usize));
                return (
                    Some(least_of(tables, (start, from), (goal, to), kept)),
                    true,
                );
            }
        }
        (None, repeated)
    });
    if let Some(best) = from_band {
        #[cfg(test)]
        BANDS.with(|b| b.borrow_mut().answered += 1);
        return best;
    }
    let (best, kept) = scan(tables, (start, from), (goal, to), repeated);
    let best = best?;
    let band = PairBand {
        oracle,
        from: from.clone(),
        to: to.clone(),
        start,
        goal,
        least: best.length,
        band: if repeated {
            best.length * PAIR_BAND
        } else {
            0.0
        },
        kept,
    };
    BANDS.with(|b| {
        let mut bands = b.borrow_mut();
        match bands.bands.iter().position(|old| old.of(oracle, from, to)) {
            Some(i) => bands.bands[i] = band,
            None => {
                bands.bands.keep(band);
            }
        }
    });
    Some(best)
}

/// The pair of least sum over every pair, by a scan alone (no band kept
/// or used).
#[cfg(test)]
pub(super) fn best_pair_scanned(
    tables: &Tables<'_>,
    (start, from): (Point, &Seen),
    (goal, to): (Point, &Seen),
) -> Option<Best> {
    scan(tables, (start, from), (goal, to), false).0
}

/// How many queries this thread answered from a band (for tests).
#[cfg(test)]
pub(super) fn answered() -> usize {
    BANDS.with(|b| b.borrow().answered)
}

/// Whether the pair `(l, i, j)` comes before the best so far.
#[inline]
fn better(l: f64, i: usize, j: usize, best: (f64, usize, usize)) -> bool {
    l < best.0 || (l == best.0 && (i, j) < (best.1, best.2))
}

/// The least pair among `pairs` (indices into `from` and `to`), the ends
/// at `start` and `goal`.
fn least_of(
    tables: &Tables<'_>,
    (start, from): (Point, &Seen),
    (goal, to): (Point, &Seen),
    pairs: impl Iterator<Item = (usize, usize)>,
) -> Option<Best> {
    let mut best = (f64::INFINITY, usize::MAX, usize::MAX);
    // The pairs come row by row (as a scan kept them): a row's distance
    // from the start once.
    let mut row = (usize::MAX, 0.0);
    for (i, j) in pairs {
        if row.0 != i {
            row = (i, node_distance(from[i].1, start));
        }
        let ((u, du), (v, at_v)) = ((from[i].0, row.1), to[j]);
        let dv = node_distance(at_v, goal);
        let l = du + tables.length[u as usize * tables.n + v as usize] + dv;
        if better(l, i, j, best) {
            best = (l, i, j);
        }
    }
    to_best(best, from, to)
}

fn to_best(best: (f64, usize, usize), from: &Seen, to: &Seen) -> Option<Best> {
    (best.1 != usize::MAX && best.0.is_finite()).then(|| Best {
        length: best.0,
        u: from[best.1].0,
        v: to[best.2].0,
        hub: NO_NODE,
    })
}

/// The lengths per seen node a scan keeps on the stack (more take a heap
/// buffer).
const STACK_BOUNDS: usize = 128;

/// A buffer of `len` lengths: on the stack when they fit, else on the heap.
fn lengths_buffer<'a>(
    on_stack: &'a mut [f64; STACK_BOUNDS],
    on_heap: &'a mut Vec<f64>,
    len: usize,
) -> &'a mut [f64] {
    if len <= STACK_BOUNDS {
        &mut on_stack[..len]
    } else {
        on_heap.resize(len, 0.0);
        on_heap
    }
}

/// The least pair by a scan of the rows, and (if `keep`) the pairs within
/// the band above it. `|s u| + |u t|` bounds every sum of row `u` from
/// below (`D(u, v) + |v t| >= |u t|`): the row of least bound is scanned
/// first, then the others in order, each skipped where its bound, less
/// the rounding margin, passes the least so far (plus the band, if kept).
fn scan(
    tables: &Tables<'_>,
    (start, from): (Point, &Seen),
    (goal, to): (Point, &Seen),
    keep: bool,
) -> (Option<Best>, Vec<(u32, u32)>) {
    let (mut stack_from, mut stack_to, mut stack_bounds) = (
        [0.0f64; STACK_BOUNDS],
        [0.0f64; STACK_BOUNDS],
        [0.0f64; STACK_BOUNDS],
    );
    let (mut heap_from, mut heap_to, mut heap_bounds) = (Vec::new(), Vec::new(), Vec::new());
    let dist_from = lengths_buffer(&mut stack_from, &mut heap_from, from.len());
    let dist_to = lengths_buffer(&mut stack_to, &mut heap_to, to.len());
    let bounds = lengths_buffer(&mut stack_bounds, &mut heap_bounds, from.len());
    for (d, &(_, at)) in dist_to.iter_mut().zip(to.iter()) {
        *d = node_distance(at, goal);
    }
    for ((d, b), &(_, at)) in dist_from.iter_mut().zip(bounds.iter_mut()).zip(from.iter()) {
        *d = node_distance(at, start);
        *b = (*d + node_distance(at, goal)) * (1.0 - PAIR_ROUNDING);
    }
    let Some(first) = (0..from.len()).min_by(|&a, &b| bounds[a].total_cmp(&bounds[b])) else {
        return (None, Vec::new());
    };
    let widen = if keep { 1.0 + PAIR_BAND } else { 1.0 };
    MARKS.with(|marks| {
        let mut marks = marks.borrow_mut();
        marks.mark(tables.n, from, to);
        let mut best = (f64::INFINITY, usize::MAX, usize::MAX);
        let mut kept = Vec::new();
        for i in std::iter::once(first).chain((0..from.len()).filter(|&i| i != first)) {
            if bounds[i] > best.0 * widen {
                continue;
            }
            let (u, du) = (from[i].0, dist_from[i]);
            let row = &tables.length[u as usize * tables.n..][..tables.n];
            for (j, (&(v, _), &dv)) in to.iter().zip(dist_to.iter()).enumerate() {
                let l = du + row[v as usize] + dv;
                if better(l, i, j, best) && !marks.dominated(tables, u, v) {
                    best = (l, i, j);
                }
                if keep && l <= best.0 * widen {
                    kept.push((i as u32, j as u32));
                }
            }
        }
        if keep {
            let limit = best.0 * widen;
            kept.retain(|&(i, j)| {
                let (i, j) = (i as usize, j as usize);
                let (u, v) = (from[i].0, to[j].0);
                dist_from[i] + tables.length[u as usize * tables.n + v as usize] + dist_to[j]
                    <= limit
                    && !marks.dominated(tables, u, v)
            });
        }
        (to_best(best, from, to), kept)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// Ends walking by steps small and large: every minimum from a band
        /// is the scan's, to the bit and the pair (tables with detours
        /// over straight lines, so the scan's bounds hold; the two lists
        /// disjoint, so no pair is left out by its way).
        #[test]
        fn a_band_gives_the_scans_answer_wherever_it_is_used(
            nodes in proptest::collection::vec((-5.0f64..5.0, -5.0f64..5.0), 10),
            detours in proptest::collection::vec(0.0f64..0.5, 100),
            walk in proptest::collection::vec(
                ((-1.0f64..1.0, -1.0f64..1.0), (-1.0f64..1.0, -1.0f64..1.0), 0u32..4), 1..60),
        ) {
            let at: Vec<Point> = nodes.iter().map(|&(x, y)| Point::new(x, y)).collect();
            let n = at.len();
            let mut length = vec![0.0; n * n];
            for u in 0..n {
                for v in 0..n {
                    let detour = detours[u.min(v) * n + u.max(v)];
                    length[u * n + v] = if u == v { 0.0 } else { (at[u] - at[v]).norm() + detour };
                }
            }
            let next: Vec<u32> = (0..n * n).map(|k| (k % n) as u32).collect();
            let tables = Tables { length: &length, next: &next, n };
            let seen = |nodes: std::ops::Range<u32>| -> Seen {
                nodes.map(|u| (u, at[u as usize])).collect()
            };
            // A key of its own per case: a band belongs to one oracle's tables.
            static CASE: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(u64::MAX / 2);
            let oracle = CASE.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let (mut s, mut t) = (Point::new(-1.0, 0.0), Point::new(1.0, 0.0));
            for ((sx, sy), (tx, ty), scale) in walk {
                // Steps from 1e-3 to 3 (the room is 10 wide).
                let size = 3.0 * 10f64.powi(-(scale as i32));
                s += nalgebra::Vector2::new(sx, sy) * size;
                t += nalgebra::Vector2::new(tx, ty) * size;
                let (from, to) = (seen(0..5), seen(5..10));
                let banded = best_pair(oracle, &tables, (s, &from), (t, &to)).expect("connected");
                let scanned = best_pair_scanned(&tables, (s, &from), (t, &to)).expect("connected");
                prop_assert_eq!(banded.length.to_bits(), scanned.length.to_bits());
                prop_assert_eq!((banded.u, banded.v), (scanned.u, scanned.v));
            }
        }
    }
}
