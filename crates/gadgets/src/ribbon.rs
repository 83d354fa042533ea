//! A ribbon: three parallel corridors a, c, b leaving one junction, the
//! body of both the U-trap and the phase gadget.
//!
//! In the ribbon's own frame (x forward, y to the left) the junction, the
//! phase's start Q(t_i), is the origin. Corridor c runs straight ahead to
//! q_c = (L, 0); corridor a climbs a leg to y = `sep`, runs ahead and turns
//! left again by `turn` to end at q_a = (L - sep - turn, sep + turn), so that
//! its centerline is L long as well; b is a's mirror image. Without rungs
//! the corridors meet only at the junction (a U-trap: the wall between a and
//! c is the arm of the U). With rungs, straight corridors slanting backwards
//! join c at x = s to a at x = s - reach (and to b likewise): walking from
//! c to a costs the "effective rung" `rho + reach - sep` (rho the rung's
//! length) in arc length, whichever rung is used, while every point of a
//! stays that close to the point of c at the same arc length.
//!
//! Every corridor is a thickened segment (half-width `half_width`) given as
//! a convex quadrilateral; the free space is their union. All coordinates
//! come from + - x / and sqrt, and frames turn by right angles only, so no
//! platform's maths library enters.

use trackability_geometry::Point;

/// The four axis directions a frame can face.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Heading {
    /// +x.
    East,
    /// +y.
    North,
    /// -x.
    West,
    /// -y.
    South,
}

impl Heading {
    /// The unit vector.
    pub fn unit(self) -> (f64, f64) {
        match self {
            Heading::East => (1.0, 0.0),
            Heading::North => (0.0, 1.0),
            Heading::West => (-1.0, 0.0),
            Heading::South => (0.0, -1.0),
        }
    }

    /// A quarter turn counterclockwise.
    pub fn left(self) -> Heading {
        match self {
            Heading::East => Heading::North,
            Heading::North => Heading::West,
            Heading::West => Heading::South,
            Heading::South => Heading::East,
        }
    }

    /// A quarter turn clockwise.
    pub fn right(self) -> Heading {
        self.left().left().left()
    }
}

/// A placed frame: origin and heading of the local x axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// Where the local origin lies.
    pub origin: Point,
    /// Where the local x axis points.
    pub heading: Heading,
}

impl Frame {
    /// The world point of local `(x, y)`.
    pub fn at(&self, x: f64, y: f64) -> Point {
        let (ux, uy) = self.heading.unit();
        let (vx, vy) = self.heading.left().unit();
        Point::new(
            self.origin.x + x * ux + y * vx,
            self.origin.y + x * uy + y * vy,
        )
    }

    /// The world direction of local `(x, y)`.
    pub fn dir(&self, x: f64, y: f64) -> nalgebra::Vector2<f64> {
        let (ux, uy) = self.heading.unit();
        let (vx, vy) = self.heading.left().unit();
        nalgebra::Vector2::new(x * ux + y * vx, x * uy + y * vy)
    }
}

/// Rungs between c and the side corridors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rungs {
    /// How far back (along x) a rung's side end lies from its c end.
    pub reach: f64,
    /// The c end of the first rung.
    pub first: f64,
    /// Number of rungs on each side (at least 2).
    pub count: usize,
}

/// The shape of one ribbon.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RibbonShape {
    /// Centerline length of each of a, b, c.
    pub length: f64,
    /// Distance between the centerlines of c and of a (and b).
    pub sep: f64,
    /// Final left turn of a (right turn of b).
    pub turn: f64,
    /// Added to the final turn beyond the nominal length, to make up for
    /// the corners the measured path cuts (0 in a first, measuring build).
    pub turn_extra: f64,
    /// Half the width of every corridor.
    pub half_width: f64,
    /// How far every dead end reaches past its nominal end point, so that
    /// the end point can be tuned along it.
    pub end_room: f64,
    /// The rungs, if any.
    pub rungs: Option<Rungs>,
}

impl RibbonShape {
    /// The x at which a runs straight before its last turn.
    pub fn side_end(&self) -> f64 {
        self.length - self.sep - self.turn
    }

    /// The c ends of the rungs.
    pub fn rung_positions(&self) -> Vec<f64> {
        let Some(r) = self.rungs else {
            return Vec::new();
        };
        let n = r.count.max(2) - 1;
        let h = (self.length - r.first) / n as f64;
        (0..=n).map(|k| r.first + h * k as f64).collect()
    }

    /// The effective rung: arc length gained by crossing a rung, rho + reach
    /// - sep (0 without rungs).
    pub fn effective_rung(&self) -> f64 {
        self.rungs.map_or(0.0, |r| {
            (r.reach * r.reach + self.sep * self.sep).sqrt() + r.reach - self.sep
        })
    }

    /// The perpendicular gap between neighbouring rungs, walls included
    /// (infinite without rungs).
    pub fn rung_pitch(&self) -> f64 {
        let Some(r) = self.rungs else {
            return f64::INFINITY;
        };
        let xs = self.rung_positions();
        let h = xs[1] - xs[0];
        h * self.sep / (r.reach * r.reach + self.sep * self.sep).sqrt()
    }

    /// The nominal named points in the local frame: q_a, q_b, q_c.
    pub fn ends(&self) -> [(f64, f64); 3] {
        let x = self.side_end();
        let y = self.sep + self.turn + self.turn_extra;
        [(x, y), (x, -y), (self.length, 0.0)]
    }

    /// The convex pieces whose union is the ribbon's free space, in world
    /// coordinates. Side ends reach `end_room` past q_a and q_b (where a
    /// child ribbon, if any, continues), c past q_c.
    pub fn pieces(&self, frame: &Frame) -> Vec<Vec<Point>> {
        let w = self.half_width;
        let (s, x_end, room) = (self.sep, self.side_end(), self.end_room);
        let at = |x: f64, y: f64| frame.at(x, y);
        let mut out = vec![thick(at(0.0, 0.0), at(self.length + room, 0.0), w, true)];
        for side in [1.0, -1.0] {
            out.push(thick(at(0.0, 0.0), at(0.0, side * s), w, true));
            out.push(thick(at(0.0, side * s), at(x_end, side * s), w, true));
            out.push(thick(
                at(x_end, side * s),
                at(x_end, side * (s + self.turn + self.turn_extra + room)),
                w,
                true,
            ));
            if let Some(r) = self.rungs {
                for x in self.rung_positions() {
                    out.push(thick(at(x, 0.0), at(x - r.reach, side * s), w, false));
                }
            }
        }
        out
    }
}

/// The segment `a b` thickened by `w` on both sides, as a counterclockwise
/// quadrilateral; `extend` also lengthens it by `w` at both ends (so that
/// corridors meeting at right angles fill their corner).
pub fn thick(a: Point, b: Point, w: f64, extend: bool) -> Vec<Point> {
    let d = b - a;
    let u = d / d.norm();
    let n = nalgebra::Vector2::new(-u.y, u.x) * w;
    let (a, b) = if extend {
        (a - u * w, b + u * w)
    } else {
        (a, b)
    };
    vec![a - n, b - n, b + n, a + n]
}

/// The reach of the rungs that makes the effective rung `r` for corridor
/// separation `sep`: solves sqrt(reach^2 + sep^2) + reach - sep = r.
pub fn reach_for(r: f64, sep: f64) -> f64 {
    r * (r + 2.0 * sep) / (2.0 * (r + sep))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headings_turn_and_frames_map_exactly() {
        assert_eq!(Heading::East.left(), Heading::North);
        assert_eq!(Heading::East.right(), Heading::South);
        let f = Frame {
            origin: Point::new(1.0, 2.0),
            heading: Heading::North,
        };
        assert_eq!(f.at(3.0, 1.0), Point::new(0.0, 5.0));
    }

    #[test]
    fn the_reach_gives_the_effective_rung() {
        let shape = RibbonShape {
            length: 3.0,
            sep: 0.1,
            turn: 0.05,
            turn_extra: 0.0,
            half_width: 0.001,
            end_room: 0.01,
            rungs: Some(Rungs {
                reach: reach_for(0.6, 0.1),
                first: 0.5,
                count: 6,
            }),
        };
        assert!((shape.effective_rung() - 0.6).abs() < 1e-15);
        assert_eq!(shape.rung_positions().len(), 6);
        assert_eq!(*shape.rung_positions().last().unwrap(), 3.0);
    }
}
