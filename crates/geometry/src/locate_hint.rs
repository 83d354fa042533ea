//! The last points a thread located in each triangulation, as starting
//! points for the next location.
//!
//! Point location from the triangulation's hierarchy costs a few thousand
//! instructions on a large domain; a walk from a face near the point costs
//! a few orientation tests per face crossed. A game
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

/// The recent points, each with its triangulation's id and a face holding
/// it (in its closure); replaced round robin.
#[derive(Default)]
struct Recent {
    entries: Vec<(u64, Point, u32)>,
    next: usize,
}

thread_local! {
    static RECENT: RefCell<Recent> = RefCell::new(Recent::default());
}

/// The face found for the recent point of triangulation `id` nearest to
/// `p`, if the thread located any.
pub(crate) fn hint(id: u64, p: Point) -> Option<u32> {
    RECENT.with(|r| {
        let r = r.borrow();
        let mut best: Option<(f64, u32)> = None;
        for &(key, q, face) in &r.entries {
            let d = (q - p).norm_squared();
            if key == id && best.is_none_or(|(bd, _)| d < bd) {
                best = Some((d, face));
            }
        }
        best.map(|(_, face)| face)
    })
}

/// Notes that `p` was found in (the closure of) face `face`.
pub(crate) fn note(id: u64, p: Point, face: u32) {
    RECENT.with(|r| {
        let mut r = r.borrow_mut();
        if r.entries.len() < RECENT_POINTS {
            r.entries.push((id, p, face));
        } else {
            let k = r.next;
            r.entries[k] = (id, p, face);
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

    proptest::proptest! {
        /// A walk from any face finds a point where spade's hierarchy
        /// does (or gives up), inside faces, on edges and at vertices.
        #[test]
        fn a_walk_from_any_face_finds_what_spade_finds(
            holes in proptest::collection::vec((0u8..4, 0u8..4, 1.0f64..3.0), 0..8),
            start in 0usize..10_000,
            (x, y) in (-1.0f64..21.0, -1.0f64..21.0),
            snap in 0u8..3,
        ) {
            let holes: Vec<(u8, u8, f64)> = holes.into_iter().map(|(i, j, s)| (i, j, s.round())).collect();
            let d = crate::test_shapes::room_with_squares(&holes);
            let t = d.triangulation();
            // Half the points on the integer grid or its half steps: on
            // vertices and edges of the integer-cornered squares.
            let p = match snap {
                0 => Point::new(x, y),
                1 => Point::new(x.round(), y.round()),
                _ => Point::new((2.0 * x).round() / 2.0, y.round()),
            };
            let faces = t.tri.len();
            let f = 1 + (start % (faces - 1)) as u32;
            let spade = t.spade_position(p);
            if let Some(found) = t.walk_from(f, p) {
                proptest::prop_assert_eq!(
                    Some(found.named_from_lower_vertex()),
                    spade.map(Anchor::named_from_lower_vertex)
                );
            } else {
                // Only a point outside the hull or far away is left to spade.
                proptest::prop_assert!(
                    spade.is_none() || faces > crate::triangulation::LOCATE_WALK_CAP
                );
            }
        }
    }
}
