//! The last points a thread located in each triangulation, as starting
//! points for the next location.
//!
//! Point location walks the triangulation from a hint vertex; from the
//! triangulation's hierarchy that walk costs a few thousand instructions
//! on a large domain, from a vertex near the point a few triangles. A game
//! asks about points that move a little each step, so the vertex found
//! for the nearest recent point is a good start. The hint only decides
//! where the walk starts: every location is still decided by exact tests,
//! and the answer does not depend on it (an edge is named the same way
//! whichever way it was reached, [`crate::triangulation::Anchor`]).

use crate::Point;
use std::cell::RefCell;

/// How many located points a thread keeps (over all triangulations).
const RECENT_POINTS: usize = 8;

/// Which triangulation a hint belongs to: a number per triangulation built
/// (an address could be reused by the next one).
static NEXT_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

/// A new triangulation's key in the threads' hints.
pub(crate) fn next_id() -> u64 {
    NEXT_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
}

/// The recent points, each with its triangulation's id and a vertex of the
/// face, edge or vertex it was found at; replaced round robin.
#[derive(Default)]
struct Recent {
    entries: Vec<(u64, Point, u32)>,
    next: usize,
}

thread_local! {
    static RECENT: RefCell<Recent> = RefCell::new(Recent::default());
}

/// The vertex found for the recent point of triangulation `id` nearest to
/// `p`, if the thread located any.
pub(crate) fn hint(id: u64, p: Point) -> Option<u32> {
    RECENT.with(|r| {
        r.borrow()
            .entries
            .iter()
            .filter(|e| e.0 == id)
            .min_by(|a, b| {
                (a.1 - p)
                    .norm_squared()
                    .total_cmp(&(b.1 - p).norm_squared())
            })
            .map(|e| e.2)
    })
}

/// Notes that `p` was found at (a face, edge or vertex holding) `vertex`.
pub(crate) fn note(id: u64, p: Point, vertex: u32) {
    RECENT.with(|r| {
        let mut r = r.borrow_mut();
        if r.entries.len() < RECENT_POINTS {
            r.entries.push((id, p, vertex));
        } else {
            let k = r.next;
            r.entries[k] = (id, p, vertex);
            r.next = (k + 1) % RECENT_POINTS;
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hint_is_the_nearest_recent_point_of_the_same_triangulation() {
        let (a, b) = (next_id(), next_id());
        assert_eq!(hint(a, Point::new(0.0, 0.0)), None);
        note(a, Point::new(0.0, 0.0), 1);
        note(a, Point::new(5.0, 0.0), 2);
        note(b, Point::new(4.9, 0.0), 3);
        assert_eq!(hint(a, Point::new(4.0, 0.0)), Some(2));
        assert_eq!(hint(a, Point::new(1.0, 0.0)), Some(1));
        assert_eq!(hint(b, Point::new(0.0, 0.0)), Some(3));
        // Older points give way to newer ones.
        for k in 0..RECENT_POINTS as u32 {
            note(b, Point::new(100.0, 0.0), 10 + k);
        }
        assert_eq!(hint(a, Point::new(4.0, 0.0)), None);
    }
}

#[cfg(test)]
mod anchors {
    use crate::test_shapes::rect;
    use crate::triangulation::Anchor;
    use crate::{Domain, Point};

    #[test]
    fn a_point_gets_the_same_anchor_whichever_recent_point_the_walk_starts_from() {
        // Every edge's midpoint (exact: integer corners), located after
        // points elsewhere of the domain, is named from its lower vertex.
        let d = Domain::new(
            rect(0.0, 0.0, 16.0, 16.0),
            vec![rect(2.0, 2.0, 6.0, 14.0), rect(10.0, 4.0, 12.0, 16.0)],
        )
        .unwrap();
        let t = d.triangulation();
        let starts =
            [(1.0, 1.0), (15.0, 15.0), (8.0, 8.0), (1.0, 15.0)].map(|(x, y)| Point::new(x, y));
        for f in (0..t.tri.len()).filter(|&f| t.is_free(f as u32)) {
            let tri = t.tri[f];
            for i in 0..3 {
                let (a, b) = (tri[i], tri[(i + 1) % 3]);
                let mid = Point::from((t.p(a).coords + t.p(b).coords) / 2.0);
                let mut seen = Vec::new();
                for start in starts {
                    t.anchor(start).unwrap();
                    seen.push(t.anchor(mid).unwrap());
                }
                assert!(seen.windows(2).all(|w| w[0] == w[1]), "{seen:?}");
                if let Anchor::Edge { a: x, b: y, .. } = seen[0] {
                    assert!(x < y && [x, y] == [a.min(b), a.max(b)]);
                }
            }
        }
    }
}
