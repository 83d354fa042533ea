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
//! from `s` took and recorded. No tolerance decides a side: a point on a
//! line `s` was on holds only if it is exactly on it too, and a test is
//! skipped only where bounds taken from the safe side of their rounding
//! show the exact test would pass ([`SideRecord::holds_for`]).

use crate::predicates::{orient, orient_with_clearance, Orientation, CLEARANCE_ROUNDING};
use crate::Point;
use std::cell::{Cell, RefCell};

/// One test: the line `p → q` and the side the point was on; and, for
/// the checks that follow, how far the checked points may travel before
/// the test must be taken again.
#[derive(Clone, Debug, PartialEq)]
struct Test {
    p: Point,
    q: Point,
    side: Orientation,
    /// The test holds for every point until the checked points have
    /// travelled this far in all ([`SideRecord::holds_for`]; 0: take it).
    clear_until: Cell<f64>,
}

/// The orientation tests one point took part in, with their answers.
///
/// Checks of a sequence of points (a player's positions step by step)
/// skip the tests whose line is farther from the last point that took
/// them than the points have travelled since: the line cannot lie
/// between, so the answer is the same. Distances and travel are bounded
/// from the safe side of their rounding ([`CLEARANCE_ROUNDING`]), so a
/// skipped test is one the exact test would pass.
#[derive(Debug, Default)]
pub(crate) struct SideRecord {
    tests: RefCell<Vec<Test>>,
    /// The last point checked.
    last: Cell<Option<Point>>,
    /// An upper bound on the length of the chain of points checked so far.
    travelled: Cell<f64>,
}

/// The tests a record has room for before it grows (an expansion in a
/// gadget tree takes about 400, a few over 512: with room for 512 their
/// regrowing cost the tree's game at dt 1e-3 2 % of its instructions).
const RECORD_CAPACITY: usize = 1024;

impl SideRecord {
    /// An empty record, with room for [`RECORD_CAPACITY`] tests.
    pub(crate) fn new() -> Self {
        Self {
            tests: RefCell::new(Vec::with_capacity(RECORD_CAPACITY)),
            ..Self::default()
        }
    }

    /// The exact side of `s` relative to the directed line `p → q`
    /// (`orient(p, q, s)`), recorded. A test of a degenerate line
    /// (`p == q`) answers collinear whatever `s` is and is not recorded.
    #[inline]
    pub(crate) fn orient(&self, p: Point, q: Point, s: Point) -> Orientation {
        let side = orient(p, q, s);
        if p != q {
            self.tests.borrow_mut().push(Test {
                p,
                q,
                side,
                clear_until: Cell::new(0.0),
            });
        }
        side
    }

    /// The tests recorded.
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.tests.borrow().len()
    }

    /// Whether `s` is on the recorded side of every recorded line (the
    /// first test that differs ends the check). A test is taken unless the
    /// points checked since it was last taken have travelled less than its
    /// line's distance from the point that took it; a test taken is the
    /// exact one (Shewchuk's float filter, `orient` where it cannot
    /// decide).
    pub(crate) fn holds_for(&self, s: Point) -> bool {
        let step = self.last.get().map_or(0.0, |last| {
            ((s.x - last.x).abs() + (s.y - last.y).abs()) * (1.0 + CLEARANCE_ROUNDING)
        });
        let travelled = (self.travelled.get() + step) * (1.0 + CLEARANCE_ROUNDING);
        self.last.set(Some(s));
        self.travelled.set(travelled);
        self.tests.borrow().iter().all(|t| {
            if t.clear_until.get() > travelled {
                return true;
            }
            let (side, clearance) = orient_with_clearance(t.p, t.q, s);
            if side != t.side {
                return false;
            }
            // Rounded down: the sum's rounding grows with the travel.
            let until = travelled + clearance;
            t.clear_until.set(until - until * f64::EPSILON);
            true
        })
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

    #[test]
    fn a_test_failed_by_a_point_is_taken_again_by_the_next() {
        // Regression: a failed test must not be skipped afterwards (the
        // failing point is on the wrong side: nearby points are too).
        let record = SideRecord::default();
        record.orient(p(0.0, 0.0), p(4.0, 0.0), p(1.0, 1.0));
        assert!(!record.holds_for(p(1.0, -1.0)));
        assert!(!record.holds_for(p(1.0, -1.0 + 1e-6)));
        assert!(record.holds_for(p(1.0, 1.0)));
    }

    #[test]
    fn a_walk_takes_a_test_again_once_it_has_come_as_far_as_the_line() {
        // A walk toward y = 0 in steps of 0.1 from y = 1: the line's test
        // is skipped while the walk is nearer where it was taken than the
        // line was, and the walk fails exactly when it reaches the line.
        let record = SideRecord::default();
        record.orient(p(-5.0, 0.0), p(5.0, 0.0), p(0.0, 1.0));
        for k in 0..10 {
            let y = 1.0 - f64::from(k) * 0.1;
            assert!(record.holds_for(p(0.0, y)), "y {y}");
        }
        assert!(!record.holds_for(p(0.0, 0.0)), "on the line");
        assert!(!record.holds_for(p(0.0, -1e-300)), "beyond it by a hair");
        assert!(record.holds_for(p(0.0, 1e-300)), "back by a hair");
    }

    proptest! {
        /// Along a walk whose steps land near and on the recorded lines, the
        /// check (which skips the tests whose lines are farther than the
        /// walk has come) answers at every point as taking every test does.
        #[test]
        fn a_walk_is_checked_as_every_test_would_check_it(
            lines in proptest::collection::vec(
                ((-4.0f64..4.0, -4.0f64..4.0), (-4.0f64..4.0, -4.0f64..4.0)), 1..12),
            start in (-4.0f64..4.0, -4.0f64..4.0),
            steps in proptest::collection::vec(
                (0usize..12, 0.0f64..1.0, -0.3f64..0.3, -0.3f64..0.3), 1..40),
        ) {
            let lines: Vec<(Point, Point)> = lines
                .into_iter()
                .map(|((ax, ay), (bx, by))| (p(ax, ay), p(bx, by)))
                .collect();
            let s = p(start.0, start.1);
            let record = SideRecord::default();
            for &(a, b) in &lines {
                record.orient(a, b, s);
            }
            let mut at = s;
            for (line, f, dx, dy) in steps {
                // A small step, or a jump onto a recorded line.
                at = if line < lines.len() && f < 0.3 {
                    let (a, b) = lines[line];
                    p(a.x + (b.x - a.x) * f / 0.3, a.y + (b.y - a.y) * f / 0.3)
                } else {
                    p(at.x + dx * f * f, at.y + dy * f * f)
                };
                let agree = lines.iter().all(|&(a, b)| a == b || orient(a, b, at) == orient(a, b, s));
                prop_assert_eq!(record.holds_for(at), agree, "at {:?}", at);
            }
        }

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
