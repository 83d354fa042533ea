//! A channel: a corridor of constant width between two ports whose
//! shortest path has a prescribed length, made of skinny zigzag bends.
//!
//! The centerline runs from port A = (0, 0) to port B = (span, 0) through
//! `teeth` zigzag points at height +/- amplitude; the corridor is its offset
//! by half the width on both sides (mitred joins, built with + - x / and
//! sqrt only). The builder measures the shortest path from A to B with the
//! geometry crate and bisects the amplitude until the measured length
//! matches the prescribed one to 1e-9 relative.

use crate::branching::LENGTH_TOLERANCE;
use crate::{GadgetError, Property};
use std::sync::Arc;
use trackability_geometry::{Domain, MeshEngine, Point, ShortestPathEngine, VisibilityEngine};

/// Builder of a [`ChannelGadget`].
///
/// ```
/// # fn main() -> Result<(), trackability_gadgets::GadgetError> {
/// use trackability_gadgets::Channel;
/// let g = Channel::new(10.0, 14.0).with_width(0.2).with_teeth(6).build()?;
/// assert!((g.certificate.length_mesh - 14.0).abs() <= 14.0 * 1e-9);
/// # Ok(()) }
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Channel {
    span: f64,
    length: f64,
    width: f64,
    teeth: usize,
}

/// What the builder measured.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChannelCertificate {
    /// The prescribed length.
    pub length: f64,
    /// The shortest path A -> B measured by the mesh engine.
    pub length_mesh: f64,
    /// The same measured by the visibility engine.
    pub length_visibility: f64,
    /// The corridor's width (perpendicular distance between its walls).
    pub width: f64,
    /// The zigzag amplitude found.
    pub amplitude: f64,
    /// Bisection steps used.
    pub iterations: usize,
}

/// A built channel: its domain, ports and certificate.
#[derive(Debug)]
pub struct ChannelGadget {
    /// Free space: the corridor.
    pub domain: Arc<Domain>,
    /// Port A (start of the centerline).
    pub a: Point,
    /// Port B (end of the centerline).
    pub b: Point,
    /// The measurements.
    pub certificate: ChannelCertificate,
}

impl Channel {
    /// A channel between ports `span` apart with shortest path `length`.
    pub fn new(span: f64, length: f64) -> Self {
        Self {
            span,
            length,
            width: span / 50.0,
            teeth: 8,
        }
    }

    /// The corridor width (default span / 50).
    pub fn with_width(mut self, width: f64) -> Self {
        self.width = width;
        self
    }

    /// The number of zigzag points (default 8).
    pub fn with_teeth(mut self, teeth: usize) -> Self {
        self.teeth = teeth;
        self
    }

    /// The distance between the ports.
    pub fn span(&self) -> f64 {
        self.span
    }

    /// The prescribed shortest-path length.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// The corridor width.
    pub fn width(&self) -> f64 {
        self.width
    }

    /// The number of zigzag points.
    pub fn teeth(&self) -> usize {
        self.teeth
    }

    fn centerline(&self, amplitude: f64) -> Vec<Point> {
        let m = self.teeth + 1;
        let mut pts = vec![Point::new(0.0, 0.0)];
        for i in 1..m {
            let y = if i % 2 == 1 { amplitude } else { -amplitude };
            pts.push(Point::new(self.span * i as f64 / m as f64, y));
        }
        pts.push(Point::new(self.span, 0.0));
        pts
    }

    /// The corridor around a centerline: its boundary ring.
    fn corridor(&self, line: &[Point]) -> Vec<Point> {
        let h = self.width / 2.0;
        let n = line.len();
        let normal = |a: Point, b: Point| {
            let d = b - a;
            let len = (d.x * d.x + d.y * d.y).sqrt();
            left_normal(d.x / len, d.y / len)
        };
        let mut left = Vec::with_capacity(n);
        let mut right = Vec::with_capacity(n);
        for i in 0..n {
            let (nx, ny) = if i == 0 {
                normal(line[0], line[1])
            } else if i == n - 1 {
                normal(line[n - 2], line[n - 1])
            } else {
                // Mitre: the bisector of the two normals, scaled to keep the width.
                let (ax, ay) = normal(line[i - 1], line[i]);
                let (bx, by) = normal(line[i], line[i + 1]);
                let (sx, sy) = (ax + bx, ay + by);
                let dot = sx * ax + sy * ay;
                (sx / dot, sy / dot)
            };
            left.push(Point::new(line[i].x + nx * h, line[i].y + ny * h));
            right.push(Point::new(line[i].x - nx * h, line[i].y - ny * h));
        }
        right.reverse();
        left.extend(right);
        left
    }

    fn measure(&self, amplitude: f64) -> Result<(Arc<Domain>, f64), GadgetError> {
        let ring = self.corridor(&self.centerline(amplitude));
        let d = Arc::new(Domain::new(ring, vec![])?);
        let l = MeshEngine::new(d.clone())
            .distance(Point::new(0.0, 0.0), Point::new(self.span, 0.0))
            .map_err(GadgetError::query("the channel's length"))?
            .ok_or_else(|| GadgetError::unreachable("the channel's ports"))?;
        Ok((d, l))
    }

    /// Builds and certifies the channel.
    ///
    /// # Errors
    /// A parameter out of range (span, width or teeth not positive, length
    /// not longer than the span, or longer than the widest zigzag allows), or
    /// a failed measurement.
    pub fn build(self) -> Result<ChannelGadget, GadgetError> {
        let pos = |name: &'static str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(GadgetError::Parameter {
                    name,
                    value: v,
                    why: "must be a finite positive number",
                })
            }
        };
        pos("span", self.span)?;
        pos("width", self.width)?;
        if self.teeth == 0 {
            return Err(GadgetError::Parameter {
                name: "teeth",
                value: 0.0,
                why: "at least one zigzag point",
            });
        }
        if !(self.length.is_finite() && self.length > self.span) {
            return Err(GadgetError::Parameter {
                name: "length",
                value: self.length,
                why: "must be longer than the span between the ports",
            });
        }
        let seg = self.span / (self.teeth + 1) as f64;
        if self.width * 4.0 > seg {
            return Err(GadgetError::Parameter {
                name: "width",
                value: self.width,
                why: "must be below a quarter of the zigzag's step span/(teeth+1)",
            });
        }
        // Bracket: the amplitude that makes even the centerline long enough.
        let mut hi = self.length;
        let (_, l_hi) = self.measure(hi)?;
        if l_hi < self.length {
            return Err(GadgetError::Parameter {
                name: "length",
                value: self.length,
                why: "too long for this channel",
            });
        }
        let mut lo = 0.0;
        let mut best = None;
        let mut iterations = 0;
        for _ in 0..200 {
            iterations += 1;
            let mid = 0.5 * (lo + hi);
            let (d, l) = self.measure(mid)?;
            if ((l - self.length) / self.length).abs() <= LENGTH_TOLERANCE * 0.5 {
                best = Some((d, l, mid));
                break;
            }
            if l < self.length {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let (domain, length_mesh, amplitude) = best.ok_or(GadgetError::Certificate {
            depth: 0,
            property: Property::ChannelLength,
            measured: f64::NAN,
            limit: self.length,
        })?;
        let (a, b) = (Point::new(0.0, 0.0), Point::new(self.span, 0.0));
        let length_visibility = VisibilityEngine::new(domain.clone())
            .distance(a, b)
            .map_err(GadgetError::query("the channel's length"))?
            .ok_or_else(|| GadgetError::unreachable("the channel's ports"))?;
        if ((length_visibility - length_mesh) / length_mesh).abs() > LENGTH_TOLERANCE {
            return Err(GadgetError::Certificate {
                depth: 0,
                property: Property::EnginesAgree,
                measured: length_visibility,
                limit: length_mesh,
            });
        }
        Ok(ChannelGadget {
            domain,
            a,
            b,
            certificate: ChannelCertificate {
                length: self.length,
                length_mesh,
                length_visibility,
                width: self.width,
                amplitude,
                iterations,
            },
        })
    }
}

/// The left normal of a unit direction.
fn left_normal(dx: f64, dy: f64) -> (f64, f64) {
    (-dy, dx)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn channel_lengths_are_tuned_and_certified() {
        for (span, length, width, teeth) in [
            (10.0, 12.0, 0.2, 4),
            (10.0, 25.0, 0.1, 9),
            (3.0, 3.5, 0.05, 3),
        ] {
            let g = Channel::new(span, length)
                .with_width(width)
                .with_teeth(teeth)
                .build()
                .unwrap();
            let c = g.certificate;
            assert_relative_eq!(c.length_mesh, length, max_relative = LENGTH_TOLERANCE);
            assert_relative_eq!(c.length_visibility, length, max_relative = LENGTH_TOLERANCE);
            assert!(g.domain.contains(g.a) && g.domain.contains(g.b));
        }
    }

    #[test]
    fn bad_parameters_are_typed_errors() {
        let e = Channel::new(10.0, 9.0).build().unwrap_err();
        assert!(
            matches!(e, GadgetError::Parameter { name: "length", .. }),
            "{e}"
        );
        let e = Channel::new(10.0, 12.0)
            .with_width(-1.0)
            .build()
            .unwrap_err();
        assert!(
            matches!(e, GadgetError::Parameter { name: "width", .. }),
            "{e}"
        );
        let e = Channel::new(10.0, 12.0)
            .with_width(1.0)
            .with_teeth(9)
            .build()
            .unwrap_err();
        assert!(e.to_string().contains("quarter of the zigzag"), "{e}");
        let e = Channel::new(10.0, 12.0).with_teeth(0).build().unwrap_err();
        assert!(
            matches!(e, GadgetError::Parameter { name: "teeth", .. }),
            "{e}"
        );
    }
}
