//! Exact geometric predicates.
//!
//! Every yes/no geometric decision of the crate goes through this module. The
//! predicates are evaluated on *input* coordinates only (never on constructed
//! points), with Shewchuk's adaptive-precision arithmetic from the `robust`
//! crate, so their answers are exact for every finite `f64` input in the
//! range that [`validate_coordinate`] accepts.

use crate::Point;

/// The exact side of a point relative to a directed line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Orientation {
    /// Strictly to the left (counterclockwise turn).
    Left,
    /// Exactly on the line.
    Collinear,
    /// Strictly to the right (clockwise turn).
    Right,
}

/// Smallest non-zero magnitude a coordinate may have (2^-142, spade's limit).
pub const MIN_COORDINATE: f64 = 1.793_662_034_335_766e-43;
/// Largest magnitude a coordinate may have (2^201, spade's limit).
pub const MAX_COORDINATE: f64 = 3.213_876_088_517_980_6e60;

/// Why a coordinate cannot be used by the exact predicates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum CoordinateError {
    /// NaN or an infinity.
    #[error("coordinate is not finite")]
    NotFinite,
    /// Non-zero but smaller in magnitude than [`MIN_COORDINATE`].
    #[error("coordinate magnitude is below 2^-142 (and not zero)")]
    TooSmall,
    /// Larger in magnitude than [`MAX_COORDINATE`].
    #[error("coordinate magnitude exceeds 2^201")]
    TooLarge,
}

/// Checks that a coordinate lies in the range the exact predicates handle.
///
/// ```
/// use trackability_geometry::predicates::{validate_coordinate, CoordinateError};
/// assert!(validate_coordinate(1.5).is_ok());
/// assert_eq!(validate_coordinate(f64::NAN), Err(CoordinateError::NotFinite));
/// ```
///
/// # Errors
/// The reason the coordinate is rejected.
pub fn validate_coordinate(c: f64) -> Result<(), CoordinateError> {
    if !c.is_finite() {
        Err(CoordinateError::NotFinite)
    } else if c != 0.0 && c.abs() < MIN_COORDINATE {
        Err(CoordinateError::TooSmall)
    } else if c.abs() > MAX_COORDINATE {
        Err(CoordinateError::TooLarge)
    } else {
        Ok(())
    }
}

/// Twice the signed area of the triangle (a, b, c), computed exactly in sign:
/// positive when c lies left of the directed line a→b.
#[inline]
pub fn orient2d_value(a: Point, b: Point, c: Point) -> f64 {
    robust::orient2d(
        robust::Coord { x: a.x, y: a.y },
        robust::Coord { x: b.x, y: b.y },
        robust::Coord { x: c.x, y: c.y },
    )
}

/// The exact side of `c` relative to the directed line `a → b`.
///
/// ```
/// use trackability_geometry::{Point, predicates::{orient, Orientation}};
/// let (a, b) = (Point::new(0.0, 0.0), Point::new(1.0, 0.0));
/// assert_eq!(orient(a, b, Point::new(0.3, 1e-300)), Orientation::Left);
/// assert_eq!(orient(a, b, Point::new(7.0, 0.0)), Orientation::Collinear);
/// ```
#[inline]
pub fn orient(a: Point, b: Point, c: Point) -> Orientation {
    let v = orient2d_value(a, b, c);
    if v > 0.0 {
        Orientation::Left
    } else if v < 0.0 {
        Orientation::Right
    } else {
        Orientation::Collinear
    }
}

/// [`orient`] with the floating-point filter inlined, and a lower bound on
/// the distance of `c` from the line `a b` (`a != b`): the determinant's
/// sign where it is farther from zero than Shewchuk's bound on its
/// rounding error (then the sign is exact), else [`orient`] itself and the
/// bound 0. For hot loops that test many points against stored lines.
///
/// The determinant is twice the area of the triangle `a b c`, the line's
/// length times the distance: the distance is at least the determinant's
/// size less its error bound, over the line's L1 length (at least its
/// length), taken [`CLEARANCE_ROUNDING`] smaller for the roundings.
#[inline]
pub(crate) fn orient_with_clearance(a: Point, b: Point, c: Point) -> (Orientation, f64) {
    let left = (a.x - c.x) * (b.y - c.y);
    let right = (a.y - c.y) * (b.x - c.x);
    let det = left - right;
    let bound = DETERMINANT_ERROR * (left.abs() + right.abs());
    let side = if det > bound {
        Orientation::Left
    } else if -det > bound {
        Orientation::Right
    } else {
        return (orient(a, b, c), 0.0);
    };
    let length = (b.x - a.x).abs() + (b.y - a.y).abs();
    (
        side,
        (det.abs() - bound) / length * (1.0 - CLEARANCE_ROUNDING),
    )
}

/// The relative margin by which [`orient_with_clearance`] takes a
/// distance smaller than computed (and a caller bounding a travel, larger):
/// each is a few roundings of at most `eps / 2` (about three `eps` in
/// all); eight `eps` covers them with room.
pub(crate) const CLEARANCE_ROUNDING: f64 = 8.0 * f64::EPSILON;

/// Shewchuk's bound on the relative rounding error of the floating-point
/// orientation determinant, `(3 + 16 eps) eps` with `eps` = 2^-53: where
/// the determinant exceeds it times the sum of its two products' sizes,
/// its sign is exact.
const DETERMINANT_ERROR: f64 = (3.0 + 16.0 * (f64::EPSILON / 2.0)) * (f64::EPSILON / 2.0);

/// Sign of [`orient2d_value`] as -1, 0 or 1.
#[inline]
pub fn orient_sign(a: Point, b: Point, c: Point) -> i8 {
    match orient(a, b, c) {
        Orientation::Left => 1,
        Orientation::Collinear => 0,
        Orientation::Right => -1,
    }
}

/// Lexicographic comparison of two points (x first, then y). Exact, and
/// `-0.0` equals `0.0` (as the numbers are equal): ordering by `total_cmp`
/// would put the same point on two sides of itself.
#[inline]
pub fn lex_cmp(a: Point, b: Point) -> std::cmp::Ordering {
    cmp_coordinate(a.x, b.x).then(cmp_coordinate(a.y, b.y))
}

/// Numeric order of two coordinates, `-0.0 == 0.0`; total (a NaN, which
/// validation keeps out, falls back to `total_cmp`).
#[inline]
fn cmp_coordinate(a: f64, b: f64) -> std::cmp::Ordering {
    a.partial_cmp(&b).unwrap_or_else(|| a.total_cmp(&b))
}

/// The point with `-0.0` coordinates replaced by `0.0` (the same point; done
/// once where coordinates enter the crate, so that nothing downstream sees
/// a signed zero).
#[inline]
pub fn normalize_point(p: Point) -> Point {
    // x + 0.0 is x for every x but -0.0, which it turns into +0.0.
    Point::new(p.x + 0.0, p.y + 0.0)
}

/// Checks both coordinates of a point with [`validate_coordinate`].
///
/// # Errors
/// The reason the first bad coordinate is rejected.
pub fn validate_point(p: Point) -> Result<(), CoordinateError> {
    validate_coordinate(p.x)?;
    validate_coordinate(p.y)
}

/// For collinear points `a`, `b`, `p` with `a != b`, whether `p` lies in the
/// closed segment `[a, b]`. Exact: on a line, order along the line is the
/// lexicographic order (or its reverse).
#[inline]
pub fn collinear_between(a: Point, b: Point, p: Point) -> bool {
    let (lo, hi) = if lex_cmp(a, b).is_le() {
        (a, b)
    } else {
        (b, a)
    };
    lex_cmp(lo, p).is_le() && lex_cmp(p, hi).is_le()
}

/// For collinear points, whether `p` lies strictly beyond `b` as seen from `a`
/// (on the ray a→b, past b). Exact.
#[inline]
pub fn collinear_beyond(a: Point, b: Point, p: Point) -> bool {
    let ab = lex_cmp(a, b);
    let bp = lex_cmp(b, p);
    ab != std::cmp::Ordering::Equal && ab == bp
}

/// For points `a`, `b` collinear with `c` (and distinct from it), whether
/// they lie on the same ray from `c`. Exact: along a line, direction is the
/// sign of the lexicographic comparison.
#[inline]
pub fn same_direction(c: Point, a: Point, b: Point) -> bool {
    lex_cmp(c, a) == lex_cmp(c, b)
}

/// The clockwise angle from the ray `c -> r` to the ray `c -> w`, in
/// [0, 2 pi), as a half (0: [0, pi), 1: [pi, 2 pi)); exact.
fn clockwise_half(c: Point, r: Point, w: Point) -> u8 {
    match orient(c, r, w) {
        Orientation::Right => 0,
        Orientation::Left => 1,
        Orientation::Collinear => u8::from(!same_direction(c, r, w)),
    }
}

/// Orders directions around `c` by their clockwise angle from the ray
/// `c -> r` (0 for the ray itself, growing clockwise up to 2 pi): `Less`
/// when `c -> a` comes first. Exact (no `atan2`): the half-plane of each
/// direction, then the orientation of the pair. All points distinct from
/// `c`.
///
/// ```
/// use trackability_geometry::{Point, predicates::clockwise_from};
/// use std::cmp::Ordering;
/// let (c, r) = (Point::new(0.0, 0.0), Point::new(1.0, 0.0));
/// // Clockwise from east: south (90 degrees) before west (180) before north (270).
/// assert_eq!(clockwise_from(c, r, Point::new(0.0, -1.0), Point::new(-1.0, 0.0)), Ordering::Less);
/// assert_eq!(clockwise_from(c, r, Point::new(0.0, 1.0), Point::new(-1.0, 0.0)), Ordering::Greater);
/// ```
pub fn clockwise_from(c: Point, r: Point, a: Point, b: Point) -> std::cmp::Ordering {
    let (ha, hb) = (clockwise_half(c, r, a), clockwise_half(c, r, b));
    ha.cmp(&hb).then_with(|| match orient(c, a, b) {
        // b clockwise of a: a comes first.
        Orientation::Right => std::cmp::Ordering::Less,
        Orientation::Left => std::cmp::Ordering::Greater,
        Orientation::Collinear => std::cmp::Ordering::Equal,
    })
}

/// How two closed segments meet.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SegmentIntersection {
    /// No common point.
    None,
    /// They cross at a single point interior to both.
    Proper,
    /// They share exactly one point that is an endpoint of at least one.
    Touching,
    /// They are collinear and share a segment of positive length.
    Overlap,
}

/// How segments `[a, b]` and `[c, d]` on one line meet: by comparing
/// their ends along it.
fn along_one_line(a: Point, b: Point, c: Point, d: Point) -> SegmentIntersection {
    let (ab_lo, ab_hi) = ordered(a, b);
    let (cd_lo, cd_hi) = ordered(c, d);
    let lo = if lex_cmp(ab_lo, cd_lo).is_ge() {
        ab_lo
    } else {
        cd_lo
    };
    let hi = if lex_cmp(ab_hi, cd_hi).is_le() {
        ab_hi
    } else {
        cd_hi
    };
    match lex_cmp(lo, hi) {
        std::cmp::Ordering::Less => SegmentIntersection::Overlap,
        std::cmp::Ordering::Equal => SegmentIntersection::Touching,
        std::cmp::Ordering::Greater => SegmentIntersection::None,
    }
}

/// Exact classification of how segments `[a, b]` and `[c, d]` meet.
pub fn segment_intersection(a: Point, b: Point, c: Point, d: Point) -> SegmentIntersection {
    // Both of c and d strictly on one side of line ab: apart, without the
    // other two tests (the common answer where most pairs are far apart).
    let o1 = orient_sign(a, b, c);
    let o2 = orient_sign(a, b, d);
    if o1 * o2 > 0 {
        return SegmentIntersection::None;
    }
    if o1 == 0 && o2 == 0 {
        // Collinear (or degenerate): compare along the line. A segment
        // that is a point is on every line through itself: it meets [c, d]
        // only on cd's line.
        if a == b && orient_sign(c, d, a) != 0 {
            return SegmentIntersection::None;
        }
        return along_one_line(a, b, c, d);
    }
    let o3 = orient_sign(c, d, a);
    let o4 = orient_sign(c, d, b);
    if o3 * o4 > 0 {
        return SegmentIntersection::None;
    }
    if o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0 {
        SegmentIntersection::Proper
    } else {
        SegmentIntersection::Touching
    }
}

/// The crossing point of two properly crossing segments, to about one ulp:
/// computed in double-double arithmetic (about 106 bits) and rounded once,
/// then kept inside both segments' boxes. A construction, not a decision:
/// the exact tests above say whether the segments cross.
pub fn crossing_point(a: Point, b: Point, c: Point, d: Point) -> Point {
    let sub = |x: f64, y: f64| Dd::sum(x, -y);
    let (rx, ry, sx, sy) = (sub(b.x, a.x), sub(b.y, a.y), sub(d.x, c.x), sub(d.y, c.y));
    let (cx, cy) = (sub(c.x, a.x), sub(c.y, a.y));
    let num = cx.mul(sy).add(cy.mul(sx).neg());
    let den = rx.mul(sy).add(ry.mul(sx).neg());
    let t = num.div(den);
    let x = Dd::sum(a.x, 0.0).add(rx.mul(t)).value();
    let y = Dd::sum(a.y, 0.0).add(ry.mul(t)).value();
    let clamp = |v: f64, e: [f64; 4]| {
        let lo = e[0].min(e[1]).max(e[2].min(e[3]));
        let hi = e[0].max(e[1]).min(e[2].max(e[3]));
        if lo <= hi {
            v.clamp(lo, hi)
        } else {
            v
        }
    };
    let x = clamp(x, [a.x, b.x, c.x, d.x]);
    let y = clamp(y, [a.y, b.y, c.y, d.y]);
    Point::new(x + 0.0, y + 0.0)
}

/// A double-double number `hi + lo` (|lo| at most half an ulp of `hi`).
#[derive(Clone, Copy)]
struct Dd {
    hi: f64,
    lo: f64,
}

impl Dd {
    /// The exact sum of two f64 (Knuth's two-sum).
    fn sum(a: f64, b: f64) -> Self {
        let s = a + b;
        let bb = s - a;
        Self {
            hi: s,
            lo: (a - (s - bb)) + (b - bb),
        }
    }

    fn normalized(hi: f64, lo: f64) -> Self {
        let s = hi + lo;
        Self {
            hi: s,
            lo: lo - (s - hi),
        }
    }

    fn add(self, o: Self) -> Self {
        let s = Self::sum(self.hi, o.hi);
        Self::normalized(s.hi, s.lo + self.lo + o.lo)
    }

    fn neg(self) -> Self {
        Self {
            hi: -self.hi,
            lo: -self.lo,
        }
    }

    fn mul(self, o: Self) -> Self {
        let p = self.hi * o.hi;
        let e = self.hi.mul_add(o.hi, -p) + (self.hi * o.lo + self.lo * o.hi);
        Self::normalized(p, e)
    }

    fn div(self, o: Self) -> Self {
        let q1 = self.hi / o.hi;
        let r = self.add(o.mul(Self { hi: q1, lo: 0.0 }).neg());
        let q2 = r.hi / o.hi;
        let r = r.add(o.mul(Self { hi: q2, lo: 0.0 }).neg());
        let q3 = r.hi / o.hi;
        Self::normalized(q1, q2).add(Self { hi: q3, lo: 0.0 })
    }

    fn value(self) -> f64 {
        self.hi + self.lo
    }
}

fn ordered(a: Point, b: Point) -> (Point, Point) {
    if lex_cmp(a, b).is_le() {
        (a, b)
    } else {
        (b, a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn the_filtered_orientation_is_the_exact_one_at_and_next_to_a_line() {
        // Points on lines through awkward coordinates and one ulp either
        // side: the filter must hand every undecided case to orient, and
        // its clearance must not pass the distance (0 on the line).
        let lines = [
            (p(0.5, 0.5), p(12.0, 12.0)),
            (p(0.1, 0.3), p(0.7, 2.1)),
            (p(-1e-7, 3.0), p(1e7, -3.0)),
        ];
        for (a, b) in lines {
            for k in 0..50 {
                let f = f64::from(k) / 7.0;
                let on = p(a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f);
                for y in [on.y.next_down(), on.y, on.y.next_up(), on.y + 1e-3] {
                    let s = p(on.x, y);
                    let (side, clearance) = orient_with_clearance(a, b, s);
                    assert_eq!(side, orient(a, b, s), "{s:?}");
                    assert!(
                        clearance >= 0.0 && clearance <= distance_to_line(a, b, s),
                        "{s:?}"
                    );
                    if side == Orientation::Collinear {
                        assert_eq!(clearance, 0.0);
                    }
                }
            }
        }
    }

    /// An upper bound on the distance of `s` from the line `a b`: the
    /// determinant's size plus its error bound, over the Euclidean length
    /// taken a little smaller.
    fn distance_to_line(a: Point, b: Point, s: Point) -> f64 {
        let left = (a.x - s.x) * (b.y - s.y);
        let right = (a.y - s.y) * (b.x - s.x);
        let det = (left - right).abs() + DETERMINANT_ERROR * (left.abs() + right.abs());
        let length = ((b.x - a.x).powi(2) + (b.y - a.y).powi(2)).sqrt();
        det / (length * (1.0 - 1e-12))
    }

    proptest::proptest! {
        /// The clearance is a lower bound of the distance: a point moved
        /// by less than it (in L1) stays on the same side.
        #[test]
        fn a_point_moved_by_less_than_its_clearance_keeps_its_side(
            a in (-10.0f64..10.0, -10.0f64..10.0),
            b in (-10.0f64..10.0, -10.0f64..10.0),
            s in (-10.0f64..10.0, -10.0f64..10.0),
            toward in 0.0f64..1.0,
        ) {
            let (a, b, s) = (p(a.0, a.1), p(b.0, b.1), p(s.0, s.1));
            proptest::prop_assume!(a != b);
            let (side, clearance) = orient_with_clearance(a, b, s);
            proptest::prop_assert_eq!(side, orient(a, b, s));
            // Move straight toward the line by `toward` of the clearance,
            // in L1 at most the clearance.
            let (nx, ny) = (-(b.y - a.y), b.x - a.x);
            let n1 = nx.abs() + ny.abs();
            let sign = if side == Orientation::Left { 1.0 } else { -1.0 };
            let moved = p(s.x - sign * nx / n1 * clearance * toward, s.y - sign * ny / n1 * clearance * toward);
            if clearance > 0.0 {
                proptest::prop_assert_eq!(orient(a, b, moved), side);
            }
        }
    }

    /// How segments meet by the rule spelled out with all four tests taken
    /// (what [`segment_intersection`] answers with its early exits).
    fn segment_intersection_by_four_tests(
        a: Point,
        b: Point,
        c: Point,
        d: Point,
    ) -> SegmentIntersection {
        let [o1, o2, o3, o4] =
            [(a, b, c), (a, b, d), (c, d, a), (c, d, b)].map(|(x, y, z)| orient_sign(x, y, z));
        if o1 == 0 && o2 == 0 {
            if a == b && o3 != 0 {
                return SegmentIntersection::None;
            }
            return along_one_line(a, b, c, d);
        }
        if o1 * o2 > 0 || o3 * o4 > 0 {
            SegmentIntersection::None
        } else if o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0 {
            SegmentIntersection::Proper
        } else {
            SegmentIntersection::Touching
        }
    }

    proptest::proptest! {
        /// The early exits change no answer: on a small grid (so that
        /// collinear, touching and overlapping segments are common) and
        /// whichever way round the segments are given.
        #[test]
        fn segments_meet_as_the_four_tests_say(
            ends in proptest::array::uniform8(-3i32..4),
            scale in proptest::sample::select(vec![1.0, 0.1, 1e-9]),
        ) {
            let q = |i: usize| p(f64::from(ends[i]) * scale, f64::from(ends[i + 1]) * scale);
            let (a, b, c, d) = (q(0), q(2), q(4), q(6));
            let expected = segment_intersection_by_four_tests(a, b, c, d);
            for (w, x, y, z) in [(a, b, c, d), (b, a, c, d), (c, d, a, b), (d, c, b, a)] {
                proptest::prop_assert_eq!(segment_intersection(w, x, y, z), expected);
            }
        }
    }

    #[test]
    fn a_point_off_a_segments_line_does_not_touch_it() {
        // The point (-3, 1) as a segment against [(-3, 0), (0, 0)]: it was
        // "touching" one way round (every line through a point is
        // collinear with it) and apart the other.
        let (a, c, d) = (p(-3.0, 1.0), p(-3.0, 0.0), p(0.0, 0.0));
        assert_eq!(segment_intersection(a, a, c, d), SegmentIntersection::None);
        assert_eq!(segment_intersection(c, d, a, a), SegmentIntersection::None);
        assert_eq!(
            segment_intersection(c, c, c, d),
            SegmentIntersection::Touching
        );
    }

    #[test]
    fn orientation_is_exact_for_nearly_collinear_points() {
        // A classic failure case of naive floating point evaluation.
        let a = p(0.5, 0.5);
        let b = p(12.0, 12.0);
        let c = p(24.0, 24.0);
        assert_eq!(orient(a, b, c), Orientation::Collinear);
        let c2 = p(24.0, 24.000000000000004);
        assert_eq!(orient(a, b, c2), Orientation::Left);
    }

    #[test]
    fn segment_intersection_cases() {
        use SegmentIntersection::*;
        let o = p(0.0, 0.0);
        assert_eq!(
            segment_intersection(o, p(2.0, 2.0), p(0.0, 2.0), p(2.0, 0.0)),
            Proper
        );
        assert_eq!(
            segment_intersection(o, p(2.0, 0.0), p(1.0, 0.0), p(1.0, 1.0)),
            Touching
        );
        assert_eq!(
            segment_intersection(o, p(2.0, 0.0), p(1.0, 0.0), p(3.0, 0.0)),
            Overlap
        );
        assert_eq!(
            segment_intersection(o, p(1.0, 0.0), p(1.0, 0.0), p(3.0, 0.0)),
            Touching
        );
        assert_eq!(
            segment_intersection(o, p(1.0, 0.0), p(2.0, 0.0), p(3.0, 0.0)),
            None
        );
        assert_eq!(
            segment_intersection(o, p(1.0, 1.0), p(0.0, 1.0), p(1.0, 2.0)),
            None
        );
    }

    #[test]
    fn collinear_order_helpers() {
        assert!(collinear_between(p(0.0, 0.0), p(2.0, 2.0), p(1.0, 1.0)));
        assert!(!collinear_between(p(0.0, 0.0), p(2.0, 2.0), p(3.0, 3.0)));
        assert!(collinear_beyond(p(0.0, 0.0), p(1.0, 1.0), p(3.0, 3.0)));
        assert!(!collinear_beyond(p(0.0, 0.0), p(1.0, 1.0), p(0.5, 0.5)));
        assert!(collinear_beyond(p(0.0, 5.0), p(0.0, 1.0), p(0.0, -3.0)));
    }

    /// Guards the -0.0 bug: `total_cmp` ordered -0.0 before 0.0, so a query
    /// at (-0, 9) was "not between" vertices at x = 0 and the visibility
    /// engine answered "unreachable" inside a square.
    #[test]
    fn negative_zero_equals_zero_in_every_order_test() {
        assert_eq!(
            lex_cmp(p(-0.0, 9.0), p(0.0, 9.0)),
            std::cmp::Ordering::Equal
        );
        assert!(collinear_between(p(0.0, 0.0), p(0.0, 10.0), p(-0.0, 9.0)));
        assert!(collinear_between(p(-0.0, 0.0), p(0.0, 10.0), p(0.0, 10.0)));
        assert!(!collinear_beyond(p(0.0, 0.0), p(-0.0, 0.0), p(0.0, 3.0)));
        assert!(normalize_point(p(-0.0, -0.0)).x.is_sign_positive());
        assert_eq!(normalize_point(p(-1.5, 2.0)), p(-1.5, 2.0));
    }

    /// The exact replacement of the `atan2` ordering in the `.mesh` reader.
    #[test]
    fn clockwise_order_is_exact_and_total() {
        use std::cmp::Ordering::*;
        let c = p(0.0, 0.0);
        let r = p(1.0, 0.0);
        let dirs = [
            p(1.0, 0.0),
            p(1.0, -1.0),
            p(0.0, -1.0),
            p(-1.0, -1e-300),
            p(-1.0, 0.0),
            p(-1.0, 1e-300),
            p(0.0, 1.0),
            p(1.0, 1e-300),
        ];
        for i in 0..dirs.len() {
            for j in 0..dirs.len() {
                assert_eq!(clockwise_from(c, r, dirs[i], dirs[j]), i.cmp(&j), "{i} {j}");
            }
        }
        // Same ray, different lengths: equal.
        assert_eq!(clockwise_from(c, r, p(0.0, -1.0), p(0.0, -5.0)), Equal);
        assert_eq!(clockwise_from(c, r, p(3.0, 0.0), p(0.0, -5.0)), Less);
        assert_eq!(clockwise_from(c, r, p(-3.0, 0.0), p(0.0, 5.0)), Less);
        assert_eq!(clockwise_from(c, r, p(0.0, 5.0), p(-3.0, 0.0)), Greater);
    }

    #[test]
    fn coordinate_limits() {
        assert_eq!(validate_coordinate(1e-300), Err(CoordinateError::TooSmall));
        assert_eq!(validate_coordinate(1e100), Err(CoordinateError::TooLarge));
        assert!(validate_coordinate(0.0).is_ok());
        assert!(validate_coordinate(-1e60).is_ok());
    }
}
