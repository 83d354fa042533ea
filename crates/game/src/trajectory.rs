//! A played game as every output writes it, in one layout for both games
//! and every dimension: time, tracker P, target Q, report O (z = 0 in the
//! plane), D, the phase ends, and the domain it was played on.

use crate::obstacle::ObstacleOutcome;
use crate::simulation::Outcome;
use std::sync::Arc;
use trackability_geometry::Domain;

/// One recorded step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    /// Time.
    pub t: f64,
    /// The tracker (x, y, z; z = 0 in two dimensions).
    pub p: [f64; 3],
    /// The target.
    pub q: [f64; 3],
    /// The report.
    pub o: [f64; 3],
    /// The distance D (Euclidean in the plane, geodesic among obstacles).
    pub d: f64,
}

/// A recorded game.
#[derive(Clone, Debug)]
pub struct Trajectory {
    /// 2 or 3.
    pub dim: usize,
    /// The recorded steps, in time order.
    pub steps: Vec<Step>,
    /// (t, D) at the phase ends.
    pub phase_ends: Vec<(f64, f64)>,
    /// The domain among whose obstacles it was played, if any.
    pub domain: Option<Arc<Domain>>,
}

impl Trajectory {
    /// The columns of [`Self::rows`]: DESIGN.md's trajectory layout
    /// `t,px,py,qx,qy,ox,oy,d`, with `pz,qz,oz` appended in 3D.
    pub fn header(&self) -> &'static [&'static str] {
        const PLANE: [&str; 8] = ["t", "px", "py", "qx", "qy", "ox", "oy", "d"];
        const SPACE: [&str; 11] = [
            "t", "px", "py", "qx", "qy", "ox", "oy", "d", "pz", "qz", "oz",
        ];
        if self.dim == 3 {
            &SPACE
        } else {
            &PLANE
        }
    }

    /// The steps as rows of [`Self::header`]'s columns.
    pub fn rows(&self) -> impl Iterator<Item = Vec<f64>> + '_ {
        self.steps.iter().map(move |s| {
            let mut r = vec![s.t, s.p[0], s.p[1], s.q[0], s.q[1], s.o[0], s.o[1], s.d];
            if self.dim == 3 {
                r.extend([s.p[2], s.q[2], s.o[2]]);
            }
            r
        })
    }

    /// A plane game's outcome.
    pub fn of_plane<const D: usize>(o: &Outcome<D>) -> Self {
        let xyz = |v: &crate::Vector<D>| {
            let mut a = [0.0; 3];
            for (k, x) in v.iter().take(3).enumerate() {
                a[k] = *x;
            }
            a
        };
        Self {
            dim: D,
            steps: o
                .samples
                .iter()
                .map(|s| Step {
                    t: s.t,
                    p: xyz(&s.p),
                    q: xyz(&s.q),
                    o: xyz(&s.o),
                    d: s.d,
                })
                .collect(),
            phase_ends: o.phase_ends.clone(),
            domain: None,
        }
    }

    /// An obstacle game's outcome on `domain`, with the phase ends `marks`
    /// (the target's or the tracker's, as the caller measures).
    pub fn of_obstacles(o: &ObstacleOutcome, domain: Arc<Domain>, marks: Vec<(f64, f64)>) -> Self {
        Self {
            dim: 2,
            steps: o
                .samples
                .iter()
                .map(|s| Step {
                    t: s.t,
                    p: [s.p.x, s.p.y, 0.0],
                    q: [s.q.x, s.q.y, 0.0],
                    o: [s.o.x, s.o.y, 0.0],
                    d: s.d,
                })
                .collect(),
            phase_ends: marks,
            domain: Some(domain),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_layout_is_designs_with_z_appended() {
        let mut t = Trajectory {
            dim: 3,
            steps: vec![Step {
                t: 0.5,
                p: [1.0, 2.0, 3.0],
                q: [4.0, 5.0, 6.0],
                o: [7.0, 8.0, 9.0],
                d: 10.0,
            }],
            phase_ends: Vec::new(),
            domain: None,
        };
        assert_eq!(t.header().join(","), "t,px,py,qx,qy,ox,oy,d,pz,qz,oz");
        assert_eq!(
            t.rows().next().unwrap(),
            vec![0.5, 1.0, 2.0, 4.0, 5.0, 7.0, 8.0, 10.0, 3.0, 6.0, 9.0]
        );
        t.dim = 2;
        assert_eq!(t.header().len(), 8);
        assert_eq!(t.rows().next().unwrap().len(), 8);
    }
}
