//! The last points a thread located in each triangulation, as starting
//! points for the next location, and as answers for a point asked again.
//!
//! Point location from the triangulation's hierarchy costs a few thousand
//! instructions on a large domain; a walk from a face near the point costs
//! a few orientation tests per face crossed. A game
//! asks about points that move a little each step, so the vertex found
//! for the nearest recent point is a good start; and it asks about the same
//! point several times (a move's end is checked to be in free space, then
//! the segment to it is tested, then distances are measured from it),
//! which is answered by the anchor kept for the same bits. The hint only
//! decides where the walk starts: every location is still decided by
//! exact tests, and the answer does not depend on it (an edge is named the
//! same way whichever way it was reached, [`crate::triangulation::Anchor`]),
//! so the anchor kept for a point is the one a location would find again.

use crate::triangulation::Anchor;
use crate::Point;
use std::cell::RefCell;

/// How many located points a thread keeps (over all triangulations): a
/// game moves four at a time (the tracker, the target, its report and its
/// next position); each location scans them all.
const RECENT_POINTS: usize = 4;

/// Which triangulation a hint belongs to: a number per triangulation built
/// (an address could be reused by the next one).
static NEXT_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

/// A new triangulation's key in the threads' hints.
pub(crate) fn next_id() -> u64 {
    NEXT_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
}

/// The recent points, slot by slot (a slot's triangulation id, the point,
/// a face holding it (in its closure) and the anchor found for it,
/// unclassified), replaced round robin: laid out by field so that the scan
/// for the nearest runs over plain arrays.
struct Recent {
    /// Each slot's triangulation id, [`EMPTY`] until the slot is used.
    ids: [u64; RECENT_POINTS],
    xs: [f64; RECENT_POINTS],
    ys: [f64; RECENT_POINTS],
    faces: [u32; RECENT_POINTS],
    anchors: [Anchor; RECENT_POINTS],
    next: usize,
}

/// The id of a slot not yet used (no triangulation gets it: ids count up
/// from 0).
const EMPTY: u64 = u64::MAX;

thread_local! {
    static RECENT: RefCell<Recent> = const {
        RefCell::new(Recent {
            ids: [EMPTY; RECENT_POINTS],
            xs: [0.0; RECENT_POINTS],
            ys: [0.0; RECENT_POINTS],
            faces: [0; RECENT_POINTS],
            anchors: [Anchor::Face(0); RECENT_POINTS],
            next: 0,
        })
    };
}

/// What the thread knows of a point about to be located.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Hint {
    /// The same point (to the bit) was located lately: its anchor.
    Located(Anchor),
    /// The face found for the nearest recent point.
    Near(u32),
    /// No point of this triangulation was located lately.
    Nothing,
}

impl Hint {
    /// The face to walk from: the nearest recent point's, if any.
    pub(crate) fn face(self) -> Option<u32> {
        match self {
            Hint::Near(f) => Some(f),
            _ => None,
        }
    }
}

/// What the thread knows of `p` in triangulation `id`: its anchor if the
/// same point was located lately, else the face of the nearest recent
/// point.
pub(crate) fn hint(id: u64, p: Point) -> Hint {
    RECENT.with(|r| {
        let r = r.borrow();
        let (mut least, mut slot) = (f64::INFINITY, RECENT_POINTS);
        for i in 0..RECENT_POINTS {
            let (dx, dy) = (r.xs[i] - p.x, r.ys[i] - p.y);
            let d = dx * dx + dy * dy;
            if r.ids[i] == id && d < least {
                (least, slot) = (d, i);
            }
        }
        if slot == RECENT_POINTS {
            Hint::Nothing
        } else if least == 0.0
            && r.xs[slot].to_bits() == p.x.to_bits()
            && r.ys[slot].to_bits() == p.y.to_bits()
        {
            // A distance of zero is the same point, or -0.0 for 0.0.
            Hint::Located(r.anchors[slot])
        } else {
            Hint::Near(r.faces[slot])
        }
    })
}

/// Notes that `p` was found at `anchor`, in (the closure of) face `face`.
pub(crate) fn note(id: u64, p: Point, face: u32, anchor: Anchor) {
    RECENT.with(|r| {
        let mut r = r.borrow_mut();
        let k = r.next;
        r.ids[k] = id;
        r.xs[k] = p.x;
        r.ys[k] = p.y;
        r.faces[k] = face;
        r.anchors[k] = anchor;
        r.next = (k + 1) % RECENT_POINTS;
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hint_is_the_nearest_recent_point_of_the_same_triangulation() {
        let (a, b) = (next_id(), next_id());
        let at = Anchor::Face;
        assert_eq!(hint(a, Point::new(0.0, 0.0)), Hint::Nothing);
        note(a, Point::new(0.0, 0.0), 1, at(1));
        note(a, Point::new(5.0, 0.0), 2, at(2));
        note(b, Point::new(4.9, 0.0), 3, at(3));
        assert_eq!(hint(a, Point::new(4.0, 0.0)), Hint::Near(2));
        assert_eq!(hint(a, Point::new(1.0, 0.0)), Hint::Near(1));
        assert_eq!(hint(b, Point::new(0.0, 0.0)), Hint::Near(3));
        // Older points give way to newer ones.
        for k in 0..RECENT_POINTS as u32 {
            note(b, Point::new(100.0, 0.0), 10 + k, at(10 + k));
        }
        assert_eq!(hint(a, Point::new(4.0, 0.0)), Hint::Nothing);
    }

    #[test]
    fn a_point_located_lately_is_answered_by_its_bits_only() {
        let (a, b) = (next_id(), next_id());
        let p = Point::new(0.5, 0.25);
        note(a, p, 4, Anchor::Vertex(9));
        assert_eq!(hint(a, p), Hint::Located(Anchor::Vertex(9)));
        assert_eq!(hint(b, p), Hint::Nothing, "another triangulation");
        let nudged = Point::new(0.5, f64::from_bits(0.25f64.to_bits() + 1));
        assert_eq!(hint(a, nudged), Hint::Near(4));
        note(a, Point::new(0.0, 1.0), 5, Anchor::Face(5));
        assert_eq!(
            hint(a, Point::new(-0.0, 1.0)),
            Hint::Near(5),
            "-0.0 is not 0.0's bits"
        );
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
