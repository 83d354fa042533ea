//! The U-trap chain: the environment in which Euclidean error defeats every
//! tracker (the paper's U-shaped obstacle, made into a chain so that the
//! target's gain goes on over the whole horizon).
//!
//! Each trap is a ribbon without rungs (see [`crate::ribbon`]): from the
//! junction, corridors a and b run beside the straight corridor c at
//! distance `width` < d0/(2 lambda), each behind a thin wall, the arm of
//! a U. A target walking a while the sensor reports the point beside it on c
//! cannot be told from one walking b (or c): the reports are the same
//! within `width`, far below the error allowed. But the branches meet only
//! at the junction, so a tracker that is not in the target's branch at the
//! phase's end is at least the branch's length away.
//!
//! Trap i is l_i = rho^(i+1) d0 long (rho = 2 by default) and starts where
//! trap i - 1 ended (both of its ends lead to a next trap: a binary tree,
//! whose branches never rejoin). Whatever the tracker does, at the end of
//! trap i it is at least l_i from the end of one of the two branches, which
//! the target (knowing the tracker's choice by forward simulation) takes:
//! D >= l_i after T = l_0 + ... + l_i. Hence the guaranteed rate after k
//! traps,
//!
//!   c = (l_(k-1) - d0) / (l_0 + ... + l_(k-1))
//!     = (rho^k - 1) / (rho (rho^k - 1)/(rho - 1)) = (rho - 1)/rho,
//!
//! 1/2 for rho = 2, for every lambda (the width alone depends on lambda).
//! The trap's shape sets the rate: longer traps (larger rho) approach rate
//! 1 against the tracker that waits at the junction, the best response.

use crate::branching::{build_tree, design_distances, BranchTree, End, TreePlan};
use crate::phase::{check_lambda, check_positive};
use crate::ribbon::RibbonShape;
use crate::{GadgetError, Property};
use trackability_geometry::{MeshEngine, Point, ShortestPathEngine};

/// The rate the default chain (rho = 2) guarantees against every tracker
/// (see the module documentation), for the prescribed lengths.
pub const GUARANTEED_RATE: f64 = 0.5;

/// The rate a chain of growth `rho` guarantees: (rho - 1)/rho, whatever the
/// number of traps.
pub fn guaranteed_rate(rho: f64) -> f64 {
    (rho - 1.0) / rho
}

/// Builder of a [`UTrapChain`].
///
/// ```
/// # fn main() -> Result<(), trackability_gadgets::GadgetError> {
/// use trackability_gadgets::UTrap;
/// let u = UTrap::new(1.0, 8.0).with_traps(2).build()?;
/// assert!(u.certificate.report_offset < 1.0 / 16.0);
/// # Ok(()) }
/// ```
#[derive(Clone, Copy, Debug)]
pub struct UTrap {
    d0: f64,
    lambda: f64,
    traps: usize,
    width: Option<f64>,
    growth: f64,
}

/// What the builder measured on the chain.
#[derive(Clone, Debug, PartialEq)]
pub struct UTrapCertificate {
    /// lambda.
    pub lambda: f64,
    /// d0.
    pub d0: f64,
    /// The distance between the centerlines of c and of a or b.
    pub width: f64,
    /// The largest Euclidean distance between the point at arc length l on
    /// a or b and the report, the point at l on c (must be < d0/(2 lambda)).
    pub report_offset: f64,
    /// The largest |d(junction, x(s)) - s| over sampled prefixes.
    pub prefix_error: f64,
    /// The smallest max(d(p, q_a), d(p, q_b)) - l_i over sampled points p
    /// of trap i: along its paths and around its junction
    /// ([`BranchTree::near_root_samples`] within l_i - d_i). 0 for ideal
    /// corridors; the corridors' width lets the tracker cut corners.
    pub trap_margin: f64,
    /// The guaranteed rate for the measured lengths and margin.
    pub guaranteed_rate: f64,
    /// Corridor half-width.
    pub half_width: f64,
}

/// A built and measured chain of traps.
#[derive(Clone, Debug)]
pub struct UTrapChain {
    /// The domain, named points and paths.
    pub tree: BranchTree,
    /// lambda.
    pub lambda: f64,
    /// The measurements.
    pub certificate: UTrapCertificate,
}

impl UTrap {
    /// Traps for start distance `d0` and precision `lambda`.
    pub fn new(d0: f64, lambda: f64) -> Self {
        Self {
            d0,
            lambda,
            traps: 3,
            width: None,
            growth: 2.0,
        }
    }

    /// The number of traps in a row (the tree's depth; default 3).
    pub fn with_traps(mut self, k: usize) -> Self {
        self.traps = k;
        self
    }

    /// The ratio rho of each trap's length to the design distance at its
    /// start, which is also the growth of that distance per trap (default
    /// 2): trap i is rho^(i+1) d0 long and the guaranteed rate is
    /// (rho - 1)/rho ([`guaranteed_rate`]).
    pub fn with_growth(mut self, rho: f64) -> Self {
        self.growth = rho;
        self
    }

    /// The distance between corridor centerlines (default d0/(12 lambda):
    /// where a trap bends, the report on c may fall about 3 widths from the
    /// target on the outer side, still below d0/(2 lambda)).
    pub fn with_width(mut self, width: f64) -> Self {
        self.width = Some(width);
        self
    }

    /// Builds and measures.
    ///
    /// # Errors
    /// lambda < 1, d0 <= 0, a width not below d0/(2 lambda), k = 0 or too
    /// deep, or a measured property that fails.
    pub fn build(self) -> Result<UTrapChain, GadgetError> {
        check_lambda(self.lambda)?;
        check_positive("d0", self.d0)?;
        let limit = self.d0 / (2.0 * self.lambda);
        let width = self.width.unwrap_or(self.d0 / (12.0 * self.lambda));
        if !(width.is_finite() && width > 0.0 && width < limit) {
            return Err(GadgetError::Parameter {
                name: "width",
                value: width,
                why: "the trap's width must be positive and below d0/(2 lambda)",
            });
        }
        let rho = self.growth;
        if !(rho.is_finite() && rho > 1.0 && rho <= 64.0) {
            return Err(GadgetError::Parameter {
                name: "growth",
                value: rho,
                why: "each trap must be longer than the distance at its start: 1 < rho <= 64",
            });
        }
        let half_width = width / 16.0;
        let plan = TreePlan {
            distances: design_distances(self.d0, self.traps, |d| rho * d)?,
            shape: Box::new(move |d| RibbonShape {
                length: rho * d,
                sep: width,
                turn: 0.5 * width,
                turn_extra: [0.0; 2],
                half_width,
                end_room: 16.0 * half_width,
                rungs: None,
                bend: None,
            }),
            start_half_width: half_width,
        };
        let tree = build_tree(&plan)?;
        let certificate = certify(&tree, self.lambda, width, half_width)?;
        if certificate.report_offset >= limit {
            return Err(GadgetError::Certificate {
                depth: 0,
                property: Property::ReportOffset,
                measured: certificate.report_offset,
                limit,
            });
        }
        Ok(UTrapChain {
            tree,
            lambda: self.lambda,
            certificate,
        })
    }
}

fn certify(
    tree: &BranchTree,
    lambda: f64,
    width: f64,
    half_width: f64,
) -> Result<UTrapCertificate, GadgetError> {
    let mesh = MeshEngine::new(tree.domain.clone());
    let many = |a: Point, bs: &[Point]| -> Result<Vec<f64>, GadgetError> {
        mesh.distances_from(a, bs)
            .map_err(GadgetError::query("the trap's samples"))?
            .into_iter()
            .map(|d| d.ok_or_else(|| GadgetError::unreachable("a sample of a trap")))
            .collect()
    };
    let (mut report_offset, mut prefix_error, mut trap_margin) = (0.0f64, 0.0f64, f64::INFINITY);
    for (index, b) in tree.branches.iter().enumerate() {
        let n = 256;
        let mut pts = Vec::new();
        let mut arcs = Vec::new();
        for j in 0..=n {
            let l = b.length * j as f64 / n as f64;
            let xc = b.path(End::C).point_at(l);
            for end in [End::A, End::B, End::C] {
                let x = b.path(end).point_at(l);
                report_offset = report_offset.max((x - xc).norm());
                pts.push(x);
                arcs.push(l);
            }
        }
        let dr = many(b.root, &pts)?;
        for (d, s) in dr.iter().zip(&arcs) {
            prefix_error = prefix_error.max((d - s).abs());
        }
        // The margin also over the junction's surroundings, where a
        // tracker may stand at the trap's end closer to both ends than
        // along either path (the points the best-response tracker picks
        // from: within l_i - d_i of the junction).
        pts.extend(tree.near_root_samples(index, b.length - b.d));
        let da = many(b.ends[0], &pts)?;
        let db = many(b.ends[1], &pts)?;
        for k in 0..pts.len() {
            trap_margin = trap_margin.min(da[k].max(db[k]) - b.length);
        }
    }
    let k = tree.phases();
    let lengths: Vec<f64> = (0..k)
        .map(|depth| {
            tree.branches
                .iter()
                .find(|b| b.depth == depth)
                .map_or(0.0, |b| b.length)
        })
        .collect();
    let total: f64 = lengths.iter().sum();
    let last = lengths.last().copied().unwrap_or(0.0);
    let guaranteed_rate = (last + trap_margin.min(0.0) - tree.d0) / total;
    if prefix_error > 1e-9 * total {
        return Err(GadgetError::Certificate {
            depth: 0,
            property: Property::TrapPrefix,
            measured: prefix_error,
            limit: 1e-9 * total,
        });
    }
    if trap_margin < -8.0 * half_width {
        return Err(GadgetError::Certificate {
            depth: 0,
            property: Property::TrapMargin,
            measured: trap_margin,
            limit: -8.0 * half_width,
        });
    }
    Ok(UTrapCertificate {
        lambda,
        d0: tree.d0,
        width,
        report_offset,
        prefix_error,
        trap_margin,
        guaranteed_rate,
        half_width,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_chain_of_traps_is_narrow_and_guarantees_half() {
        let u = UTrap::new(1.0, 2.0).build().unwrap();
        let c = &u.certificate;
        assert_eq!(u.tree.branches.len(), 7);
        assert!(c.report_offset < 0.25 * 0.75, "{c:?}");
        assert!(
            c.guaranteed_rate > 0.49 && c.guaranteed_rate <= 0.5,
            "{c:?}"
        );
    }

    #[test]
    fn bad_parameters_are_typed_errors() {
        for (u, name) in [
            (UTrap::new(1.0, 0.9), "lambda"),
            (UTrap::new(-1.0, 2.0), "d0"),
            (UTrap::new(1.0, 2.0).with_width(0.25), "width"),
            (UTrap::new(1.0, 2.0).with_traps(0), "k"),
            (UTrap::new(1.0, 2.0).with_growth(1.0), "growth"),
        ] {
            match u.build() {
                Err(GadgetError::Parameter { name: n, .. }) => assert_eq!(n, name),
                other => panic!("{other:?}"),
            }
        }
    }
}
