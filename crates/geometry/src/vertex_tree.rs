//! The turning vertices in a k-d tree, for one question: does a convex
//! region bounded by up to three lines hold any of them (with a vertex id
//! at least a given one)? An expansion of visibility asks it of the part of
//! a window beyond the edge it is about to cross, and drops the window when
//! the answer is no: every vertex the window could still see lies there.
//!
//! Every decision is an exact orientation test: a box is passed over when
//! its four corners, which are coordinates of input points, all fail one of
//! the region's half-planes (the box, convex, then lies outside it), and a
//! point is tested itself.

use crate::predicates::{orient, Orientation};
use crate::Point;

/// Points per leaf.
const LEAF: usize = 4;

/// A half-plane: the points left of the line `from → to`, with or without
/// the line itself.
#[derive(Clone, Copy, Debug)]
pub(crate) struct HalfPlane {
    pub from: Point,
    pub to: Point,
    /// Whether points on the line belong to it.
    pub closed: bool,
}

impl HalfPlane {
    /// Whether `x` lies in it.
    #[inline]
    pub(crate) fn holds(&self, x: Point) -> bool {
        match orient(self.from, self.to, x) {
            Orientation::Left => true,
            Orientation::Collinear => self.closed,
            Orientation::Right => false,
        }
    }
}

/// A node: the bounding box of points `lo..hi` of the tree's order, the
/// largest vertex id among them, and its children (`NO_CHILD` at a leaf).
#[derive(Clone, Copy, Debug)]
struct Node {
    min: Point,
    max: Point,
    lo: u32,
    hi: u32,
    max_id: u32,
    children: [u32; 2],
}

const NO_CHILD: u32 = u32::MAX;

/// Vertices (a point and its id) in a k-d tree, split at the median of the
/// longer side of each box.
#[derive(Clone, Debug)]
pub(crate) struct VertexTree {
    points: Vec<Point>,
    ids: Vec<u32>,
    nodes: Vec<Node>,
}

impl VertexTree {
    /// The tree of the given vertices.
    pub(crate) fn new(vertices: impl IntoIterator<Item = (u32, Point)>) -> Self {
        let mut items: Vec<(u32, Point)> = vertices.into_iter().collect();
        let mut tree = VertexTree {
            points: Vec::with_capacity(items.len()),
            ids: Vec::with_capacity(items.len()),
            nodes: Vec::with_capacity(2 * items.len() / LEAF + 1),
        };
        if !items.is_empty() {
            let len = items.len();
            tree.split(&mut items, 0, len);
            tree.points = items.iter().map(|&(_, p)| p).collect();
            tree.ids = items.iter().map(|&(id, _)| id).collect();
        }
        tree
    }

    /// Adds the node of `items[lo..hi]` (reordering them) and returns its
    /// index.
    fn split(&mut self, items: &mut [(u32, Point)], lo: usize, hi: usize) -> u32 {
        let part = &items[lo..hi];
        let (mut min, mut max) = (part[0].1, part[0].1);
        let mut max_id = 0;
        for &(id, p) in part {
            min = Point::new(min.x.min(p.x), min.y.min(p.y));
            max = Point::new(max.x.max(p.x), max.y.max(p.y));
            max_id = max_id.max(id);
        }
        let at = self.nodes.len() as u32;
        self.nodes.push(Node {
            min,
            max,
            lo: lo as u32,
            hi: hi as u32,
            max_id,
            children: [NO_CHILD; 2],
        });
        if hi - lo > LEAF {
            let mid = lo + (hi - lo) / 2;
            if max.x - min.x >= max.y - min.y {
                items[lo..hi].select_nth_unstable_by(mid - lo, |a, b| a.1.x.total_cmp(&b.1.x));
            } else {
                items[lo..hi].select_nth_unstable_by(mid - lo, |a, b| a.1.y.total_cmp(&b.1.y));
            }
            let left = self.split(items, lo, mid);
            let right = self.split(items, mid, hi);
            self.nodes[at as usize].children = [left, right];
        }
        at
    }

    /// Whether some vertex with id at least `min_id` lies in every one of
    /// `region`'s half-planes.
    pub(crate) fn any_in(&self, region: &[HalfPlane], min_id: u32) -> bool {
        if self.nodes.is_empty() {
            return false;
        }
        let mut stack = [0u32; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let node = &self.nodes[stack[top] as usize];
            if node.max_id < min_id || !self.box_may_meet(node, region) {
                continue;
            }
            if node.children[0] == NO_CHILD {
                let found = (node.lo..node.hi).any(|i| {
                    let i = i as usize;
                    self.ids[i] >= min_id && region.iter().all(|h| h.holds(self.points[i]))
                });
                if found {
                    return true;
                }
            } else {
                // Depth is at most log2 of the points over LEAF, well below 64.
                stack[top] = node.children[0];
                stack[top + 1] = node.children[1];
                top += 2;
            }
        }
        false
    }

    /// False when the node's box lies outside one of the half-planes: its
    /// corner farthest into the half-plane fails it (which corner that is
    /// follows from the signs of the line's direction, exact in floating
    /// point, so the test is as exact as testing all four).
    fn box_may_meet(&self, node: &Node, region: &[HalfPlane]) -> bool {
        region.iter().all(|h| {
            // Left of from → to is where the normal (-dy, dx) points.
            let (dx, dy) = (h.to.x - h.from.x, h.to.y - h.from.y);
            let x = if dy < 0.0 { node.max.x } else { node.min.x };
            let y = if dx > 0.0 { node.max.y } else { node.min.y };
            h.holds(Point::new(x, y))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn naive(points: &[(u32, Point)], region: &[HalfPlane], min_id: u32) -> bool {
        points
            .iter()
            .any(|&(id, p)| id >= min_id && region.iter().all(|h| h.holds(p)))
    }

    fn point() -> impl Strategy<Value = Point> {
        // Small integers, so that points fall on the region's lines often.
        (-20i32..20, -20i32..20).prop_map(|(x, y)| Point::new(x as f64, y as f64))
    }

    proptest! {
        /// The tree answers as testing every vertex does, for regions whose
        /// lines pass through vertices (points on a line, in or out by the
        /// half-plane's closure, are the case that matters).
        #[test]
        fn the_tree_answers_as_testing_every_vertex(
            points in proptest::collection::vec(point(), 0..200),
            lines in proptest::collection::vec((point(), point(), any::<bool>()), 1..4),
            min_id in 0u32..200,
        ) {
            let items: Vec<(u32, Point)> =
                points.iter().enumerate().map(|(i, &p)| (i as u32, p)).collect();
            let region: Vec<HalfPlane> = lines
                .iter()
                .filter(|(a, b, _)| a != b)
                .map(|&(from, to, closed)| HalfPlane { from, to, closed })
                .collect();
            let tree = VertexTree::new(items.iter().copied());
            prop_assert_eq!(tree.any_in(&region, min_id), naive(&items, &region, min_id));
        }
    }

    #[test]
    fn a_point_on_an_open_line_is_not_in_and_on_a_closed_one_is() {
        let items: Vec<(u32, Point)> = (0..100)
            .map(|i| (i, Point::new(i as f64, (i % 7) as f64)))
            .collect();
        let tree = VertexTree::new(items.iter().copied());
        // The line y = 6 from left to right: points above it are on its left.
        let line = |closed| HalfPlane {
            from: Point::new(-200.0, 6.0),
            to: Point::new(200.0, 6.0),
            closed,
        };
        assert!(!tree.any_in(&[line(false)], 0));
        assert!(tree.any_in(&[line(true)], 0));
        // The points on it have ids 6, 13, ..., 97: none from 98 on.
        assert!(!tree.any_in(&[line(true)], 98));
        assert!(tree.any_in(&[line(true)], 97));
    }
}
