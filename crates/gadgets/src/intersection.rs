//! An intersection: three ports a, b, c whose pairwise shortest paths are
//! all 2 delta long, with a corridor leaving each port (the paper's
//! triangles, which let a channel branch in two with the same path length
//! whichever branch is taken).
//!
//! The free space is the equilateral triangle with corners a, b, c (side
//! 2 delta, so every pair sees the other along an edge) and three straight
//! corridors of half-width delta/4 leaving the corners outwards (they
//! start delta/2 inside the corners, where the triangle is wider).

use crate::branching::union_domain;
use crate::ribbon::thick;
use crate::{GadgetError, Property};
use std::sync::Arc;
use trackability_geometry::{Domain, MeshEngine, Point, ShortestPathEngine, VisibilityEngine};

/// Builder of an [`IntersectionGadget`].
///
/// ```
/// # fn main() -> Result<(), trackability_gadgets::GadgetError> {
/// use trackability_gadgets::Intersection;
/// let x = Intersection::new(0.01).build()?;
/// for d in x.certificate.pairwise_mesh {
///     assert!((d - 0.02).abs() <= 0.02 * 1e-9);
/// }
/// # Ok(()) }
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Intersection {
    delta: f64,
    arm: Option<f64>,
}

/// What the builder measured.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IntersectionCertificate {
    /// delta.
    pub delta: f64,
    /// d(a, b), d(b, c), d(c, a) by the mesh engine.
    pub pairwise_mesh: [f64; 3],
    /// The same by the visibility engine.
    pub pairwise_visibility: [f64; 3],
}

/// A built intersection.
#[derive(Clone, Debug)]
pub struct IntersectionGadget {
    /// Free space.
    pub domain: Arc<Domain>,
    /// The ports a, b, c.
    pub ports: [Point; 3],
    /// The far ends of the three corridors.
    pub arm_ends: [Point; 3],
    /// The measurements.
    pub certificate: IntersectionCertificate,
}

impl Intersection {
    /// An intersection whose ports are pairwise 2 `delta` apart.
    pub fn new(delta: f64) -> Self {
        Self { delta, arm: None }
    }

    /// The length of the corridors leaving the ports (default 8 delta).
    pub fn with_arm(mut self, arm: f64) -> Self {
        self.arm = Some(arm);
        self
    }

    /// Builds and measures.
    ///
    /// # Errors
    /// delta or the arm not positive and finite; pairwise distances that
    /// are not 2 delta.
    pub fn build(self) -> Result<IntersectionGadget, GadgetError> {
        let delta = self.delta;
        let arm = self.arm.unwrap_or(8.0 * delta);
        for (name, v) in [("delta", delta), ("arm", arm)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(GadgetError::Parameter {
                    name,
                    value: v,
                    why: "must be positive and finite",
                });
            }
        }
        let h = delta / 3.0f64.sqrt();
        let ports = [
            Point::new(0.0, 2.0 * h),
            Point::new(-delta, -h),
            Point::new(delta, -h),
        ];
        let mut pieces = vec![ports.to_vec()];
        let mut arm_ends = [Point::origin(); 3];
        for (k, p) in ports.iter().enumerate() {
            let out = p.coords / p.coords.norm();
            arm_ends[k] = p + out * arm;
            // From inside the corner (where the triangle is wider than the
            // corridor), so that the pieces overlap.
            pieces.push(thick(
                p - out * (0.5 * delta),
                p + out * (arm + 0.25 * delta),
                delta / 4.0,
                false,
            ));
        }
        let domain = Arc::new(union_domain(&pieces)?);
        let mesh = MeshEngine::new(domain.clone());
        let vis = VisibilityEngine::new(domain.clone());
        let mut pairwise_mesh = [0.0; 3];
        let mut pairwise_visibility = [0.0; 3];
        for k in 0..3 {
            let (a, b) = (ports[k], ports[(k + 1) % 3]);
            let m = mesh.distance(a, b);
            let v = vis.distance(a, b);
            match (m, v) {
                (Ok(Some(m)), Ok(Some(v))) => {
                    pairwise_mesh[k] = m;
                    pairwise_visibility[k] = v;
                }
                (Err(e), _) | (_, Err(e)) => {
                    return Err(GadgetError::query("the ports' distances")(e))
                }
                _ => return Err(GadgetError::unreachable("two ports of an intersection")),
            }
        }
        for d in pairwise_mesh.iter().chain(&pairwise_visibility) {
            if (d - 2.0 * delta).abs() > 2.0 * delta * crate::branching::LENGTH_TOLERANCE {
                return Err(GadgetError::Certificate {
                    depth: 0,
                    property: Property::PortDistance,
                    measured: *d,
                    limit: 2.0 * delta,
                });
            }
        }
        Ok(IntersectionGadget {
            domain,
            ports,
            arm_ends,
            certificate: IntersectionCertificate {
                delta,
                pairwise_mesh,
                pairwise_visibility,
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ports_are_pairwise_two_delta_apart_and_arms_are_reachable() {
        let x = Intersection::new(0.5).with_arm(3.0).build().unwrap();
        let mesh = MeshEngine::new(x.domain.clone());
        let d = mesh
            .distance(x.arm_ends[0], x.arm_ends[1])
            .unwrap()
            .unwrap();
        // Through the ports (the corridors' width lets it cut their corners).
        assert!((6.5..=7.0 + 1e-9).contains(&d), "{d}");
        assert!(matches!(
            Intersection::new(0.0).build(),
            Err(GadgetError::Parameter { name: "delta", .. })
        ));
    }
}
