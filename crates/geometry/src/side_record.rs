//! The sides a point was found on, test by test: a certificate that
//! another point gets the same answer from an exact computation.
//!
//! A visibility expansion from a point `s` decides everything it does by
//! orientation tests of `s` against lines through two input vertices (the
//! rest of its work depends on the triangulation alone). A [`SideRecord`]
//! keeps every such test with its answer. If another point `s'` is on the
//! same side of every recorded line ([`SideRecord::holds_for`], by the same
//! exact test), the expansion from `s'` takes the same branches, step by
//! step, and finds the same vertices: by induction over its steps, the
//! first test whose answer differed would have to be one the expansion
//! from `s` took and recorded. No tolerance is involved: a point on a line
//! `s` was on holds only if it is exactly on it too.

use crate::predicates::{orient, orient_filtered, Orientation};
use crate::Point;
use std::cell::RefCell;

/// One test: the line `p → q` and the side the point was on.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Test {
    p: Point,
    q: Point,
    side: Orientation,
}

/// The orientation tests one point took part in, with their answers.
#[derive(Debug, Default)]
pub(crate) struct SideRecord {
    tests: RefCell<Vec<Test>>,
}

/// The tests a record has room for before it grows (an expansion in a
/// gadget tree takes about 400).
const RECORD_CAPACITY: usize = 512;

impl SideRecord {
    /// An empty record, with room for [`RECORD_CAPACITY`] tests.
    pub(crate) fn new() -> Self {
        Self {
            tests: RefCell::new(Vec::with_capacity(RECORD_CAPACITY)),
        }
    }

    /// The exact side of `s` relative to the directed line `p → q`
    /// (`orient(p, q, s)`), recorded. A test of a degenerate line
    /// (`p == q`) answers collinear whatever `s` is and is not recorded.
    #[inline]
    pub(crate) fn orient(&self, p: Point, q: Point, s: Point) -> Orientation {
        let side = orient(p, q, s);
        if p != q {
            self.tests.borrow_mut().push(Test { p, q, side });
        }
        side
    }

    /// The tests recorded.
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.tests.borrow().len()
    }

    /// Whether `s` is on the recorded side of every recorded line (the
    /// first test that differs ends the check).
    pub(crate) fn holds_for(&self, s: Point) -> bool {
        self.tests
            .borrow()
            .iter()
            .all(|t| orient_filtered(t.p, t.q, s) == t.side)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn a_record_holds_for_points_on_the_same_sides_only() {
        let record = SideRecord::default();
        let s = p(1.0, 1.0);
        assert_eq!(
            record.orient(p(0.0, 0.0), p(4.0, 0.0), s),
            Orientation::Left
        );
        assert_eq!(
            record.orient(p(0.0, 3.0), p(4.0, 3.0), s),
            Orientation::Right
        );
        assert_eq!(record.len(), 2);
        assert!(record.holds_for(p(3.0, 2.9)));
        assert!(!record.holds_for(p(3.0, 3.0)), "on a line s was not on");
        assert!(!record.holds_for(p(3.0, -0.1)));
    }

    #[test]
    fn a_point_on_a_line_holds_only_for_points_exactly_on_it() {
        let record = SideRecord::default();
        record.orient(p(0.0, 0.0), p(2.0, 2.0), p(1.0, 1.0));
        assert!(record.holds_for(p(5.0, 5.0)));
        // A classic failure case of naive floating point evaluation.
        assert!(!record.holds_for(p(24.0, 24.000000000000004)));
    }

    #[test]
    fn degenerate_lines_are_not_recorded() {
        let record = SideRecord::default();
        assert_eq!(
            record.orient(p(1.0, 1.0), p(1.0, 1.0), p(0.0, 3.0)),
            Orientation::Collinear
        );
        assert_eq!(record.len(), 0);
        assert!(record.holds_for(p(-7.0, 2.0)));
    }

    proptest! {
        /// A record holds for a point exactly when every recorded test
        /// gives it the recorded answer.
        #[test]
        fn a_record_holds_exactly_when_every_test_agrees(
            lines in proptest::collection::vec(
                ((-10.0f64..10.0, -10.0f64..10.0), (-10.0f64..10.0, -10.0f64..10.0)), 1..8),
            s in (-10.0f64..10.0, -10.0f64..10.0),
            s2 in (-10.0f64..10.0, -10.0f64..10.0),
        ) {
            let (s, s2) = (p(s.0, s.1), p(s2.0, s2.1));
            let record = SideRecord::default();
            let mut agree = true;
            for ((ax, ay), (bx, by)) in lines {
                let (a, b) = (p(ax, ay), p(bx, by));
                record.orient(a, b, s);
                agree &= orient(a, b, s2) == orient(a, b, s);
            }
            prop_assert_eq!(record.holds_for(s2), agree);
            prop_assert!(record.holds_for(s));
        }
    }
}
