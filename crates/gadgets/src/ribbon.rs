//! A ribbon: three parallel corridors a, c, b leaving one junction, the
//! body of both the U-trap and the phase gadget.
//!
//! In the ribbon's own frame (x forward, y to the left) the junction, the
//! phase's start Q(t_i), is the origin. Without a bend corridor c runs
//! straight ahead to q_c = (L, 0); corridor a climbs a leg to y = `sep`,
//! runs ahead and turns left again by `turn` to end at q_a = (L - sep - turn,
//! sep + turn), so that its centerline is L long as well; b is a's mirror
//! image. Without rungs
//! the corridors meet only at the junction (a U-trap: the wall between a and
//! c is the arm of the U). With rungs, straight corridors slanting backwards
//! join c at x = s to a at x = s - reach (and to b likewise): walking from
//! c to a costs the "effective rung" `rho + reach - sep` (rho the rung's
//! length) in arc length, whichever rung is used, while every point of a
//! stays that close to the point of c at the same arc length.
//!
//! A ribbon may bend by a quarter turn ([`Bend`]): all three corridors turn
//! together, the outer side falls 2 sep further behind c, the inner side
//! takes a bump of 2 sep away from c (else it would run ahead of c and make
//! a shortcut to it through a rung), and the rungs after the bend are
//! re-slanted on each side so that the effective rung stays the same.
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
    /// The effective rung r: the arc length a walk from c to a side
    /// corridor (or back) loses by crossing, whichever rung it takes.
    pub effective: f64,
}

/// A quarter turn of the whole ribbon: c turns at station `at`, the side
/// corridors turn with it (the inner one gains 2 sep of arc length on c,
/// the outer one loses as much, and the rungs after the bend are slanted
/// anew on each side so that the effective rung stays the same).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bend {
    /// Where along c the bend is.
    pub at: f64,
    /// Whether it turns left (else right).
    pub left: bool,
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
    /// Added to the final turn of a and of b beyond the nominal length, to
    /// make up for the corners the measured paths cut (0 in a first,
    /// measuring build).
    pub turn_extra: [f64; 2],
    /// Half the width of every corridor.
    pub half_width: f64,
    /// How far every dead end reaches past its nominal end point, so that
    /// the end point can be tuned along it.
    pub end_room: f64,
    /// The rungs, if any.
    pub rungs: Option<Rungs>,
    /// The bend, if any.
    pub bend: Option<Bend>,
}

/// A corridor's centerline (local coordinates, ending past its named end),
/// its named end and the direction its dead end runs.
type Corridor = (Vec<(f64, f64)>, (f64, f64), (f64, f64));

/// One straight run of rungs: the c ends from `from` to `to` (stations
/// along c's straight part), the side ends `reach` back.
#[derive(Clone, Copy, Debug, PartialEq)]
struct RungRun {
    side: f64,
    reach: f64,
    from: f64,
    to: f64,
    spacing: f64,
    after_bend: bool,
}

impl RibbonShape {
    /// +1 for a left bend, -1 for a right one, 0 without.
    fn sigma(&self) -> f64 {
        match self.bend {
            Some(b) if b.left => 1.0,
            Some(_) => -1.0,
            None => 0.0,
        }
    }

    /// Where c bends (its length without a bend).
    fn bend_at(&self) -> f64 {
        self.bend.map_or(self.length, |b| b.at)
    }

    /// The post-bend frame in local coordinates: corner, forward, left.
    fn post(&self) -> ((f64, f64), (f64, f64), (f64, f64)) {
        let sg = self.sigma();
        ((self.bend_at(), 0.0), (0.0, sg), (-sg, 0.0))
    }

    /// The arc length by which side `side` (+1: a, -1: b) runs behind c
    /// beside the same station: sep before the bend and on the bend's inner
    /// side (whose bump adds the 2 sep the bend saves it: a side ahead of c
    /// would make a shortcut to c through a rung), 3 sep on the outer side.
    pub fn side_offset(&self, side: f64, after_bend: bool) -> f64 {
        if after_bend && !self.is_inner(side) {
            self.sep * (1.0 - 2.0 * side * self.sigma())
        } else {
            // The inner side's bump makes up the 2 sep the bend saves it.
            self.sep
        }
    }

    /// Whether `side` is on the inside of the bend.
    fn is_inner(&self, side: f64) -> bool {
        side * self.sigma() > 0.0
    }

    /// The inner side's bump at the bend: how far after the corner it
    /// starts, and how long it runs out there.
    fn bump(&self) -> (f64, f64) {
        (4.0 * self.half_width, 4.0 * self.half_width)
    }

    /// The straight runs of rungs.
    fn rung_runs(&self) -> Vec<RungRun> {
        let Some(r) = self.rungs else {
            return Vec::new();
        };
        let y = self.sep;
        let reach0 = reach_for_offset(r.effective, y, y);
        let mut runs = Vec::new();
        let (from0, spacing0) = (reach0 + 0.5 * y, 0.5 * (reach0 - y));
        for side in [1.0, -1.0] {
            // Before a short leg no rung fits: the junction is close enough.
            if self.bend_at() >= from0 + spacing0 {
                runs.push(RungRun {
                    side,
                    reach: reach0,
                    from: from0,
                    to: self.bend_at(),
                    spacing: spacing0,
                    after_bend: false,
                });
            }
            if self.bend.is_some() {
                let off = self.side_offset(side, true);
                let reach = reach_for_offset(r.effective, y, off);
                let (g, j) = self.bump();
                let after_corner = if self.is_inner(side) { y + g + j } else { -y };
                runs.push(RungRun {
                    side,
                    reach,
                    from: reach + after_corner,
                    to: self.length - self.bend_at(),
                    spacing: 0.5 * (reach - off),
                    after_bend: true,
                });
            }
        }
        runs
    }

    /// How many rungs the ribbon has, counted in f64 before anything is
    /// built (a lambda of 1e10 asks for about 1e11 of them).
    pub fn rung_count(&self) -> f64 {
        self.rung_runs()
            .iter()
            .filter(|run| run.to >= run.from)
            .map(|run| ((run.to - run.from) / run.spacing).ceil().max(1.0))
            .sum()
    }

    /// The rungs as segments from their c end to their side end, in local
    /// coordinates.
    fn local_rungs(&self) -> Vec<((f64, f64), (f64, f64))> {
        let ((kx, ky), (ux, uy), (vx, vy)) = self.post();
        let mut out = Vec::new();
        for run in self.rung_runs() {
            if run.to < run.from {
                continue;
            }
            let n = (((run.to - run.from) / run.spacing).ceil() as usize).max(1);
            let h = (run.to - run.from) / n as f64;
            for k in 0..=n {
                let t = run.from + h * k as f64;
                let s = run.side * self.sep;
                if run.after_bend {
                    let tb = t - run.reach;
                    out.push((
                        (kx + ux * t, ky + uy * t),
                        (kx + vx * s + ux * tb, ky + vy * s + uy * tb),
                    ));
                } else {
                    out.push(((t, 0.0), (t - run.reach, s)));
                }
            }
        }
        out
    }

    /// The rungs as world segments (c end, side end).
    pub fn rung_segments(&self, frame: &Frame) -> Vec<(Point, Point)> {
        self.local_rungs()
            .into_iter()
            .map(|(a, b)| (frame.at(a.0, a.1), frame.at(b.0, b.1)))
            .collect()
    }

    /// The effective rung (0 without rungs).
    pub fn effective_rung(&self) -> f64 {
        self.rungs.map_or(0.0, |r| r.effective)
    }

    /// The smallest perpendicular gap between neighbouring rungs, walls
    /// included, over every run a ribbon of this kind may have (with or
    /// without a bend either way); infinite without rungs.
    pub fn rung_pitch(&self) -> f64 {
        let Some(r) = self.rungs else {
            return f64::INFINITY;
        };
        let y = self.sep;
        [y, 3.0 * y]
            .iter()
            .map(|&off| {
                let reach = reach_for_offset(r.effective, y, off);
                let h = 0.5 * (reach - off);
                h * y / (reach * reach + y * y).sqrt()
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// The leg to run before a bend when the layout needs at least
    /// `needed`: a short leg without rungs (the reports, reached through the
    /// junction, stay within r while 2 (leg + 2 sep) <= r), or one long
    /// enough for two rungs before the bend.
    pub fn leg_for(&self, needed: f64) -> f64 {
        let y = self.sep;
        let short = (2.0 * y + 8.0 * self.half_width).max(needed);
        match self.rungs {
            Some(r) => {
                if short <= 0.5 * r.effective - 2.0 * y - 8.0 * self.half_width {
                    short
                } else {
                    let reach = reach_for_offset(r.effective, y, y);
                    needed.max(reach + 0.5 * y + 0.5 * (reach - y))
                }
            }
            None => short,
        }
    }

    /// The longest leg before a bend: what remains after it must hold the
    /// side corridors' corners, two rungs on either side and the end turn.
    pub fn max_leg(&self) -> f64 {
        let y = self.sep;
        let tail = match self.rungs {
            Some(_) => {
                let reach = self.max_reach();
                reach + 2.0 * y + 0.5 * (reach + y) + self.turn + 16.0 * self.half_width
            }
            None => 3.0 * y + self.turn,
        };
        self.length - tail
    }

    /// The largest reach over the same runs (the flattest rung).
    pub fn max_reach(&self) -> f64 {
        self.rungs.map_or(0.0, |r| {
            reach_for_offset(r.effective, self.sep, 3.0 * self.sep)
        })
    }

    /// The corridors' polylines (a, b, c) in local coordinates, each ending
    /// `end_room` past its named end, with the named ends and the
    /// directions their dead ends run.
    fn polylines(&self) -> [Corridor; 3] {
        let (y, e, room, len) = (self.sep, self.turn, self.end_room, self.length);
        let ((kx, ky), (ux, uy), (vx, vy)) = self.post();
        let sg = self.sigma();
        let side_line = |side: f64, extra: f64| {
            let mut pts = vec![(0.0, 0.0), (0.0, side * y)];
            let (p3, dir) = if self.bend.is_some() {
                let v = self.bend_at();
                let corner = (v - side * sg * y, side * y);
                pts.push(corner);
                let mut t_end = len - y - v + 2.0 * sg * side * y - e;
                if self.is_inner(side) {
                    // Out by sep away from c and back: 2 sep more.
                    let (g, j) = self.bump();
                    let (ox, oy) = (vx * side * y, vy * side * y);
                    let p = (corner.0 + ux * g, corner.1 + uy * g);
                    let q = (p.0 + ox, p.1 + oy);
                    let r = (q.0 + ux * j, q.1 + uy * j);
                    pts.extend([p, q, r, (r.0 - ox, r.1 - oy)]);
                    t_end -= 2.0 * y;
                }
                (
                    (
                        kx + vx * side * y + ux * t_end,
                        ky + vy * side * y + uy * t_end,
                    ),
                    (vx * side, vy * side),
                )
            } else {
                ((len - y - e, side * y), (0.0, side))
            };
            pts.push(p3);
            let end = (p3.0 + dir.0 * (e + extra), p3.1 + dir.1 * (e + extra));
            pts.push((end.0 + dir.0 * room, end.1 + dir.1 * room));
            (pts, end, dir)
        };
        let c = if self.bend.is_some() {
            let t = len - self.bend_at();
            let end = (kx + ux * t, ky + uy * t);
            (
                vec![(0.0, 0.0), (kx, ky), (end.0 + ux * room, end.1 + uy * room)],
                end,
                (ux, uy),
            )
        } else {
            (vec![(0.0, 0.0), (len + room, 0.0)], (len, 0.0), (1.0, 0.0))
        };
        [
            side_line(1.0, self.turn_extra[0]),
            side_line(-1.0, self.turn_extra[1]),
            c,
        ]
    }

    /// The nominal named points in the local frame: q_a, q_b, q_c.
    pub fn ends(&self) -> [(f64, f64); 3] {
        let p = self.polylines();
        [p[0].1, p[1].1, p[2].1]
    }

    /// The local directions in which the dead ends at q_a, q_b, q_c run
    /// (along which the end points are tuned).
    pub fn end_dirs(&self) -> [(f64, f64); 3] {
        let p = self.polylines();
        [p[0].2, p[1].2, p[2].2]
    }

    /// The heading of c after the bend.
    pub fn final_heading(&self, frame: &Frame) -> Heading {
        match self.bend {
            Some(b) if b.left => frame.heading.left(),
            Some(_) => frame.heading.right(),
            None => frame.heading,
        }
    }

    /// The convex pieces whose union is the ribbon's free space, in world
    /// coordinates. Side ends reach `end_room` past q_a and q_b (where a
    /// child ribbon, if any, continues), c past q_c.
    pub fn pieces(&self, frame: &Frame) -> Vec<Vec<Point>> {
        let w = self.half_width;
        let mut out = Vec::new();
        for (line, _, _) in self.polylines() {
            for pair in line.windows(2) {
                let (a, b) = (pair[0], pair[1]);
                if a != b {
                    out.push(thick(frame.at(a.0, a.1), frame.at(b.0, b.1), w, true));
                }
            }
        }
        for (a, b) in self.rung_segments(frame) {
            out.push(thick(a, b, w, false));
        }
        out
    }
}

/// The reach of a rung whose side end lies `offset` of arc length ahead of
/// its c end's station, for the effective rung `r` and corridor separation
/// `sep`: solves sqrt(reach^2 + sep^2) + reach - offset = r.
pub fn reach_for_offset(r: f64, sep: f64, offset: f64) -> f64 {
    let a = r + offset;
    (a * a - sep * sep) / (2.0 * a)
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
    fn the_reach_gives_the_effective_rung_on_every_run() {
        let y = 0.1;
        for off in [y, -y, 3.0 * y] {
            let reach = reach_for_offset(0.6, y, off);
            assert!(((reach * reach + y * y).sqrt() + reach - off - 0.6).abs() < 1e-15);
        }
        let shape = RibbonShape {
            length: 3.0,
            sep: y,
            turn: 0.05,
            turn_extra: [0.0; 2],
            half_width: 0.001,
            end_room: 0.01,
            rungs: Some(Rungs { effective: 0.6 }),
            bend: Some(Bend {
                at: 1.0,
                left: true,
            }),
        };
        // Every corridor's centerline is `length` long to its named end.
        for (line, end, _) in shape.polylines() {
            let mut pts: Vec<(f64, f64)> = line[..line.len() - 1].to_vec();
            pts.push(end);
            let len: f64 = pts
                .windows(2)
                .map(|w| ((w[1].0 - w[0].0).powi(2) + (w[1].1 - w[0].1).powi(2)).sqrt())
                .sum();
            assert!((len - 3.0).abs() < 1e-12, "{len}");
        }
        let f = Frame {
            origin: Point::origin(),
            heading: Heading::East,
        };
        assert_eq!(shape.final_heading(&f), Heading::North);
        assert!(shape.rung_segments(&f).len() > 10);
    }
}
