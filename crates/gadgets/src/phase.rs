//! The phase gadget of the paper's Lemma and the tree of gadgets.
//!
//! A phase gadget for (lambda, d, delta) is a ribbon with rungs (see
//! [`crate::ribbon`]): corridors a, c, b of length L = (1 + 1/lambda) d
//! leave the junction Q(t_i), c in the middle and a, b at distance sep =
//! d/(12 lambda) on either side (d/(24 lambda) in trees too deep for the
//! wider ribbons: [`SEP_DIVISORS`]), joined to c by rungs slanting backwards
//! whose effective length is r = 0.7 d/lambda. Then, on the centerlines,
//!
//! - the point at arc length l on a is within r of the point at l on c
//!   (through the rung that spans l), and r <= d/lambda: property (2) of
//!   the Lemma, with margin 0.3 d/lambda, of which a bend's outer side uses
//!   2 sep = d/(6 lambda) (the reports there may fall that much farther);
//! - from the point at l on c, q_a is L - l + r away (every rung costs r),
//!   so a tracker that walked d/lambda into the gadget is still
//!   L - d/lambda + r >= d (1 + 1/(2 lambda)) from the farther of q_a and
//!   q_b: the growth property, with margin 0.2 d/lambda;
//! - walking a side then a rung forward to c costs at least sep/2 more than
//!   walking c (the sides never run ahead of c: the inner side of a bend
//!   takes a bump that makes up what the bend saves it), and a rung backward
//!   costs r: the paths along a, b, c stay shortest.
//!
//! Every corridor is 2 delta wide; delta also bounds the junction (its
//! three mouths are within 2 delta of each other). The builder measures
//! all of this on the domain it built ([`PhaseCertificate`]) and fails if a
//! property does not hold.

use crate::branching::{build_tree, design_distances, BranchTree, End, TreePlan, LENGTH_TOLERANCE};
use crate::ribbon::{RibbonShape, Rungs};
use crate::{GadgetError, Property};
use trackability_geometry::{MeshEngine, Point, ShortestPathEngine, VisibilityEngine};

/// What the builder measured on one phase gadget.
#[derive(Clone, Debug, PartialEq)]
pub struct PhaseCertificate {
    /// Depth of the gadget in its tree.
    pub depth: usize,
    /// lambda.
    pub lambda: f64,
    /// The design distance d_i.
    pub d: f64,
    /// Half the narrowest corridor's width.
    pub delta: f64,
    /// The prescribed length (1 + 1/lambda) d of the paths to q_a, q_b, q_c.
    pub length: f64,
    /// Their lengths measured by the mesh engine.
    pub lengths_mesh: [f64; 3],
    /// Their lengths measured by the visibility engine.
    pub lengths_visibility: [f64; 3],
    /// (P1) The largest |d(Q(t_i), x(s)) - s| over the sampled prefixes.
    pub prefix_error: f64,
    /// (P2) The largest d(x_c(l), x_a(l)) or d(x_c(l), x_b(l)), over d/lambda.
    pub report_ratio: f64,
    /// (P2, certified) An upper bound on the true maximum of P2 over every
    /// l: `report_ratio` plus L/n over d/lambda, n + 1 the evenly spaced
    /// samples ([`P2_SAMPLES`]): l -> d(x_c(l), x_a(l)) is 2-Lipschitz (both
    /// points move at unit speed) and every l is within L/(2n) of a sample.
    pub certified_report_ratio: f64,
    /// The design distance this phase must reach, d_(i+1): d (1 + 1/(2
    /// lambda)) for the paper's trees ([`Growth::Paper`]).
    pub goal: f64,
    /// (P3) The smallest max(d(p, q_a), d(p, q_b)) - `goal` over the
    /// sampled points p within d/lambda of Q(t_i).
    pub growth_margin: f64,
    /// (P3, certified) A lower bound on the true minimum of P3 over every
    /// point within d/lambda of Q(t_i): the smallest max(d(p, q_a), d(p,
    /// q_b)) - `goal` over the covering samples
    /// ([`crate::BranchTree::covering_samples`]) within d/lambda +
    /// `covering_radius`, less `covering_radius` (max(d_a, d_b) is
    /// 1-Lipschitz in p). At least 0: P3 is proved; negative: P3 rests on
    /// the samples (measured, not proved).
    pub certified_growth_margin: f64,
    /// (P3) The covering radius of those samples.
    pub covering_radius: f64,
    /// (P4) The smallest d(start, x) - d(start, Q(t_i)) - d(Q(t_i), x) over
    /// the sampled points x of the gadget: 0 when every path enters through
    /// the point Q(t_i), at least -[`JUNCTION_SLACK`] delta when it enters
    /// through the junction around it.
    pub entry_error: f64,
    /// Points sampled for P1 to P4.
    pub samples: usize,
}

impl PhaseCertificate {
    /// The certified growth g_i of this phase: the proved lower bound on
    /// max(d(p, q_a), d(p, q_b)) - d over the tracker's positions p at the
    /// phase's end (`goal` + the certified P3 margin - d).
    pub fn certified_growth(&self) -> f64 {
        self.goal + self.certified_growth_margin - self.d
    }
}

/// The evenly spaced intervals P2 samples along the paths (n + 1 points).
pub const P2_SAMPLES: usize = 256;

/// The tolerance of P1 and P4 (relative to the path length): the
/// engines' rounding.
pub const MEASURE_TOLERANCE: f64 = 1e-9;

/// How much shorter than through the point Q(t_i) itself, in units of
/// delta, a path may enter a gadget (P4): the junction is a cross of
/// corridors 2 delta wide whose corners a path may cut, and Q(t_i), tuned
/// along the parent's corridor, lies within a few delta of its center; a
/// path through the junction is shorter than through Q(t_i) by at most
/// twice the distance from Q(t_i) to the junction's far corners.
pub const JUNCTION_SLACK: f64 = 8.0;

/// A tree of certified phase gadgets.
#[derive(Clone, Debug)]
pub struct GadgetNetwork {
    /// The domain, named points and measured paths.
    pub tree: BranchTree,
    /// lambda.
    pub lambda: f64,
    /// Corridor half-width.
    pub delta: f64,
    /// One certificate per gadget, in the order of `tree.branches`.
    pub certificates: Vec<PhaseCertificate>,
    /// The effective rung as a fraction of d/lambda.
    pub rung: f64,
    /// How the design distances grow.
    pub growth: Growth,
    /// The design distances d_0 .. d_k (k + 1 values: d_(i+1) is the goal of
    /// phase i).
    pub design: Vec<f64>,
    /// The ribbons' separation as a divisor of d/lambda: sep = d/(divisor
    /// lambda), one of [`SEP_DIVISORS`].
    pub sep_divisor: f64,
}

impl GadgetNetwork {
    /// The smallest P3 margin over the gadgets.
    pub fn growth_margin(&self) -> f64 {
        self.certificates
            .iter()
            .map(|c| c.growth_margin)
            .fold(f64::INFINITY, f64::min)
    }

    /// The smallest certified P3 margin over the gadgets (a proved lower
    /// bound where it is at least 0).
    pub fn certified_growth_margin(&self) -> f64 {
        self.certificates
            .iter()
            .map(|c| c.certified_growth_margin)
            .fold(f64::INFINITY, f64::min)
    }

    /// The certified growth g_i of each phase: the least
    /// [`PhaseCertificate::certified_growth`] over the gadgets of depth i.
    pub fn certified_growths(&self) -> Vec<f64> {
        let mut out = vec![f64::INFINITY; self.tree.phases()];
        for c in &self.certificates {
            out[c.depth] = out[c.depth].min(c.certified_growth());
        }
        out
    }

    /// The certified rate: min over phases i of g_i / ((1 + 1/lambda) d_i),
    /// the growth over the phase's design duration (the T7-tight bound;
    /// at least 1/(2 + 2 lambda) wherever the paper's trees certify).
    pub fn certified_rate(&self) -> f64 {
        let duration = 1.0 + 1.0 / self.lambda;
        self.certified_growths()
            .iter()
            .zip(&self.design)
            .map(|(g, d)| g / (duration * d))
            .fold(f64::INFINITY, f64::min)
    }

    /// The largest certified P2 ratio over the gadgets.
    pub fn certified_report_ratio(&self) -> f64 {
        self.certificates
            .iter()
            .map(|c| c.certified_report_ratio)
            .fold(0.0, f64::max)
    }

    /// The largest P2 ratio over the gadgets.
    pub fn report_ratio(&self) -> f64 {
        self.certificates
            .iter()
            .map(|c| c.report_ratio)
            .fold(0.0, f64::max)
    }

    /// The largest relative length error over the gadgets' paths.
    pub fn length_error(&self) -> f64 {
        self.certificates
            .iter()
            .flat_map(|c| {
                c.lengths_mesh
                    .iter()
                    .chain(&c.lengths_visibility)
                    .map(move |l| (l - c.length).abs())
            })
            .fold(0.0, f64::max)
    }
}

/// Builder of one phase gadget (a tree of one phase, entered from the
/// tracker's position at distance d).
///
/// ```
/// # fn main() -> Result<(), trackability_gadgets::GadgetError> {
/// use trackability_gadgets::PhaseGadget;
/// let g = PhaseGadget::new(4.0, 1.0).build()?;
/// let c = &g.certificates[0];
/// assert!(c.report_ratio <= 1.0 && c.growth_margin >= 0.0);
/// # Ok(()) }
/// ```
#[derive(Clone, Copy, Debug)]
pub struct PhaseGadget {
    tree: GadgetTree,
}

impl PhaseGadget {
    /// The builder of a gadget for precision `lambda` and distance `d` (a
    /// gadget tree of one phase).
    pub fn new(lambda: f64, d: f64) -> Self {
        Self {
            tree: GadgetTree::new(lambda, d, 1),
        }
    }

    /// The effective rung as a fraction of d/lambda (as
    /// [`GadgetTree::with_rung`]).
    pub fn with_rung(self, fraction: f64) -> Self {
        Self {
            tree: self.tree.with_rung(fraction),
        }
    }

    /// The corridor half-width (as [`GadgetTree::with_delta`]).
    pub fn with_delta(self, delta: f64) -> Self {
        Self {
            tree: self.tree.with_delta(delta),
        }
    }

    /// Builds, measures and certifies the gadget.
    ///
    /// # Errors
    /// As [`GadgetTree::build`].
    pub fn build(self) -> Result<GadgetNetwork, GadgetError> {
        self.tree.build()
    }
}

/// Builder of the tree of gadgets for (lambda, d0, k): the tracker's start,
/// then k phases, 2^k - 1 gadgets, d_(i+1) = d_i (1 + 1/(2 lambda)) (or as
/// certified: [`CertifiedTree`](crate::CertifiedTree)).
///
/// The layout (see [`BranchTree`](crate::BranchTree)) holds k = 6 for lambda 2, 4
/// and 8 (63 gadgets; 10,588, 19,364 and 34,916 vertices; built and
/// certified in 5, 8 and 18 s on two cores; lambda 2 with the narrower
/// ribbons of [`SEP_DIVISORS`]) and k = 7 for lambda 4 and 8; deeper, the
/// legs that keep the subtrees apart outgrow the ribbons and the build
/// fails with [`GadgetError::Layout`] or [`GadgetError::Crowded`].
#[derive(Clone, Copy, Debug)]
pub struct GadgetTree {
    pub(crate) lambda: f64,
    pub(crate) d0: f64,
    pub(crate) phases: usize,
    pub(crate) delta: Option<f64>,
    pub(crate) rung: Option<f64>,
}

/// How the design distances of a gadget tree grow from phase to phase.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Growth {
    /// The paper's: d_(i+1) = d_i (1 + 1/(2 lambda)), rungs of
    /// [`DEFAULT_RUNG`] d/lambda (rows T7 and T7-invariant).
    Paper,
    /// As certified (row T7-tight): a rung as long as the certificate admits
    /// and d_(i+1) = d_i + g_i, g_i the certified growth of phase i
    /// ([`CertifiedTree`](crate::CertifiedTree)).
    Certified,
}

/// The default corridor half-width, as a fraction of [`max_delta`].
pub const DEFAULT_DELTA_FRACTION: f64 = 0.75;

/// The default effective rung, as a fraction of d/lambda: between the 1/2
/// the growth property needs and the 1 the report bound allows, less the
/// 2 sep = d/(6 lambda) a bend's outer side may add to the reports' distance.
pub const DEFAULT_RUNG: f64 = 0.7;

/// `v` positive and finite, or a typed error naming `name`.
pub(crate) fn check_positive(name: &'static str, v: f64) -> Result<(), GadgetError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(GadgetError::Parameter {
            name,
            value: v,
            why: "must be positive and finite",
        })
    }
}

pub(crate) fn check_lambda(lambda: f64) -> Result<(), GadgetError> {
    if lambda.is_finite() && lambda >= 1.0 {
        Ok(())
    } else {
        Err(GadgetError::Parameter {
            name: "lambda",
            value: lambda,
            why: "the localization precision must be finite and at least 1",
        })
    }
}

/// The separations a gadget tree's ribbons may have, as divisors of
/// d/lambda (sep = d/(divisor lambda)), in the order tried: the first whose
/// layout fits (see [`BranchTree`](crate::BranchTree)) is built. d/(12 lambda)
/// keeps a bend's outer side, where the report may fall 2 sep farther,
/// within the bound with the margin the module doc states; the narrower
/// d/(24 lambda) halves the ribbons' height (and that excess), so deeper
/// trees fit (lambda 2 at k = 6), at the price of a narrower delta (the
/// rungs are flatter). The certificate measures either.
pub const SEP_DIVISORS: [f64; 2] = [12.0, 24.0];

/// The ribbon of a phase gadget: sep = d/(`divisor` lambda) (see
/// [`SEP_DIVISORS`]).
fn gadget_shape(lambda: f64, d: f64, delta: f64, rung: f64, divisor: f64) -> RibbonShape {
    let sep = d / (divisor * lambda);
    RibbonShape {
        length: (1.0 + 1.0 / lambda) * d,
        sep,
        turn: 0.5 * sep,
        turn_extra: [0.0; 2],
        half_width: delta,
        end_room: 16.0 * delta,
        rungs: Some(Rungs {
            effective: rung * d / lambda,
        }),
        bend: None,
    }
}

/// The largest corridor half-width a gadget for (lambda, d) admits: walls
/// at least as thick as the corridors between neighbouring rungs and
/// between a ribbon and its children, and corners cut by the corridors'
/// width that eat at most half of the designed growth margin d/(4 lambda).
///
/// Where a rung meets a corridor at the angle phi (tan phi = sep / reach),
/// a path turning from one into the other cuts the hairpin by at most
/// 2 delta cot(phi/2); a path from c to q_a crosses one rung (two
/// hairpins) and may enter through the junction ([`JUNCTION_SLACK`] delta).
pub fn max_delta(lambda: f64, d: f64) -> f64 {
    max_delta_for(lambda, d, DEFAULT_RUNG)
}

/// [`max_delta`] for an effective rung `rung` d/lambda (the corner budget
/// is taken from a margin of at least d/(4 lambda), so that a rung outside
/// the Lemma's range is refused by the certificate, not here).
pub fn max_delta_for(lambda: f64, d: f64, rung: f64) -> f64 {
    delta_limit(lambda, d, rung, SEP_DIVISORS[0])
}

/// [`max_delta_for`] for ribbons of separation d/(`divisor` lambda).
fn delta_limit(lambda: f64, d: f64, rung: f64, divisor: f64) -> f64 {
    let s = gadget_shape(lambda, d, 0.0, rung, divisor);
    let walls = (s.rung_pitch() / 4.0).min(s.turn / 4.0);
    let reach = s.max_reach();
    // cot(phi/2) = (1 + cos phi) / sin phi, from tan phi = sep / reach.
    let hyp = (reach * reach + s.sep * s.sep).sqrt();
    let cot_half = (1.0 + reach / hyp) / (s.sep / hyp);
    let margin = (rung - 0.5).max(0.25) * d / lambda;
    let corners = 0.5 * margin / (4.0 * cot_half + JUNCTION_SLACK);
    walls.min(corners)
}

impl GadgetTree {
    /// The tree for precision `lambda`, start distance `d0`, `k` phases.
    pub fn new(lambda: f64, d0: f64, k: usize) -> Self {
        Self {
            lambda,
            d0,
            phases: k,
            delta: None,
            rung: None,
        }
    }

    /// The effective rung as a fraction of d/lambda (default
    /// [`DEFAULT_RUNG`]). The Lemma holds for fractions in (1/2, 1): below,
    /// the paths run side by side too cheaply joined and P3 fails; above,
    /// the reports fall too far from the target and P2 fails. The
    /// certificate, not this setter, decides.
    pub fn with_rung(mut self, fraction: f64) -> Self {
        self.rung = Some(fraction);
        self
    }

    /// The corridor half-width (default 3/4 of [`max_delta`]).
    pub fn with_delta(mut self, delta: f64) -> Self {
        self.delta = Some(delta);
        self
    }

    /// Builds, measures and certifies every gadget.
    ///
    /// # Errors
    /// A parameter out of range (lambda < 1, d0 <= 0, k = 0 or too deep,
    /// delta <= 0 or too large for the gadget), a layout that does not fit,
    /// or a property that does not hold.
    pub fn build(self) -> Result<GadgetNetwork, GadgetError> {
        let rung = self.rung.unwrap_or(DEFAULT_RUNG);
        self.build_designed(rung, self.paper_design()?, Growth::Paper)
    }

    /// The paper's design distances d_0 .. d_k: d_(i+1) = d_i (1 + 1/(2
    /// lambda)).
    pub(crate) fn paper_design(&self) -> Result<Vec<f64>, GadgetError> {
        check_lambda(self.lambda)?;
        check_positive("d0", self.d0)?;
        let growth = 1.0 + 0.5 / self.lambda;
        design_distances(self.d0, self.phases + 1, |d| d * growth)
    }

    /// Builds and certifies the tree with effective rung `rung` d/lambda
    /// and design distances `design` (d_0 .. d_k, k = the tree's phases,
    /// from [`GadgetTree::paper_design`] or grown from it), which grow as
    /// `growth` says.
    pub(crate) fn build_designed(
        &self,
        rung: f64,
        design: Vec<f64>,
        growth: Growth,
    ) -> Result<GadgetNetwork, GadgetError> {
        let lambda = self.lambda;
        check_positive("rung", rung)?;
        // The ribbons' separation: the first of SEP_DIVISORS whose layout
        // fits (a tree that fits with the widest is built as it always was);
        // where neither does, the narrower ribbons' layout error.
        let [wide, narrow] = SEP_DIVISORS;
        let (tree, delta, sep_divisor) = match self.tree_with(rung, &design, wide, true)? {
            Ok(built) => built,
            Err(wide_layout) => match self.tree_with(rung, &design, narrow, false)? {
                Ok(built) => built,
                // A delta set too wide for the narrower ribbons: the wider
                // ribbons' layout error stands.
                Err(GadgetError::Parameter { .. }) => return Err(wide_layout),
                Err(narrow_layout) => return Err(narrow_layout),
            },
        };
        let certificates = certify(&tree, lambda, delta, &design[1..])?;
        Ok(GadgetNetwork {
            tree,
            lambda,
            delta,
            certificates,
            rung,
            growth,
            design,
            sep_divisor,
        })
    }

    /// The tree laid out with ribbons of separation d/(`divisor` lambda),
    /// the corridor half-width chosen (or checked) for them: `Ok(Ok(..))`
    /// built, `Ok(Err(..))` the layout does not fit (or, when `first` is
    /// false, a delta set by the user is too wide for these ribbons: a
    /// `GadgetError::Parameter`), `Err` any other failure.
    fn tree_with(
        &self,
        rung: f64,
        design: &[f64],
        divisor: f64,
        first: bool,
    ) -> Result<Result<(BranchTree, f64, f64), GadgetError>, GadgetError> {
        let lambda = self.lambda;
        let limit = delta_limit(lambda, self.d0, rung, divisor);
        let delta = self.delta.unwrap_or(DEFAULT_DELTA_FRACTION * limit);
        check_positive("delta", delta)?;
        if delta > limit {
            let e = GadgetError::Parameter {
                name: "delta",
                value: delta,
                why: "too large for the gadget: corridors of width 2 delta would leave no wall \
                      between neighbouring rungs or cut the rungs' corners by more than half the \
                      growth margin (at most max_delta(lambda, d0))",
            };
            return if first { Err(e) } else { Ok(Err(e)) };
        }
        let plan = TreePlan {
            distances: design[..self.phases].to_vec(),
            shape: Box::new(move |d| gadget_shape(lambda, d, delta, rung, divisor)),
            start_half_width: delta,
        };
        match build_tree(&plan) {
            Ok(tree) => Ok(Ok((tree, delta, divisor))),
            Err(e @ (GadgetError::Layout { .. } | GadgetError::Crowded { .. })) => Ok(Err(e)),
            Err(e) => Err(e),
        }
    }
}

fn query(e: trackability_geometry::QueryError) -> GadgetError {
    GadgetError::query("a gadget's distances")(e)
}

/// Measures P1 to P4 on every gadget of the tree (the gadgets in
/// parallel: each certificate is measured on its own, so the results are
/// the same on any number of threads).
fn certify(
    tree: &BranchTree,
    lambda: f64,
    delta: f64,
    goals: &[f64],
) -> Result<Vec<PhaseCertificate>, GadgetError> {
    use rayon::prelude::*;
    let mesh = MeshEngine::new(tree.domain.clone());
    let vis = VisibilityEngine::new(tree.domain.clone());
    let prefixes: Vec<(Vec<Point>, Vec<f64>)> = tree.branches.iter().map(prefix_points).collect();
    // P4's distances from the start to every fourth P1 point of every
    // gadget, in one sweep (a sweep per gadget would cover the tree once
    // per gadget).
    let all: Vec<Point> = prefixes
        .iter()
        .flat_map(|(pts, _)| pts.iter().step_by(4).copied())
        .collect();
    let mut from_start = distances(&mesh, tree.start, &all)?.into_iter();
    let from_start: Vec<Vec<f64>> = prefixes
        .iter()
        .map(|(pts, _)| from_start.by_ref().take(pts.len().div_ceil(4)).collect())
        .collect();
    let engines = Engines {
        mesh: &mesh,
        vis: &vis,
    };
    (0..tree.branches.len())
        .into_par_iter()
        .map(|index| {
            certify_one(
                tree,
                &engines,
                index,
                (&prefixes[index], &from_start[index]),
                (lambda, delta),
                goals,
            )
        })
        .collect()
}

/// The points P1 checks on a gadget's three paths (at arc lengths L j/64,
/// j = 1 .. 64, the far ends included) and their arc lengths.
fn prefix_points(b: &crate::branching::Branch) -> (Vec<Point>, Vec<f64>) {
    let m = 64;
    let mut pts = Vec::new();
    let mut arc = Vec::new();
    for path in &b.paths {
        for j in 1..=m {
            let s = path.length * j as f64 / m as f64;
            pts.push(path.point_at(s));
            arc.push(s);
        }
    }
    (pts, arc)
}

/// The mesh engine's lengths from `a` to every point of `bs`, each
/// reachable (else a typed error).
fn distances(mesh: &MeshEngine, a: Point, bs: &[Point]) -> Result<Vec<f64>, GadgetError> {
    mesh.distances_from(a, bs)
        .map_err(query)?
        .into_iter()
        .map(|d| d.ok_or_else(|| GadgetError::unreachable("a sample of a gadget")))
        .collect()
}

/// The engines every gadget's certificate is measured with.
struct Engines<'a> {
    mesh: &'a MeshEngine,
    vis: &'a VisibilityEngine,
}

/// Measures P1 to P4 on gadget `index` of the tree, given its P1 points
/// with their arc lengths ([`prefix_points`]) and the lengths from the
/// start to every fourth of them.
fn certify_one(
    tree: &BranchTree,
    engines: &Engines<'_>,
    index: usize,
    ((prefix_pts, prefix_s), from_start): (&(Vec<Point>, Vec<f64>), &[f64]),
    (lambda, delta): (f64, f64),
    goals: &[f64],
) -> Result<PhaseCertificate, GadgetError> {
    let (mesh, vis) = (engines.mesh, engines.vis);
    let dist = |a: Point, b: Point| -> Result<f64, GadgetError> {
        mesh.distance(a, b)
            .map_err(query)?
            .ok_or_else(|| GadgetError::unreachable("two points of a gadget"))
    };
    let many = |a: Point, bs: &[Point]| distances(mesh, a, bs);
    let d_start_root0 = tree.d0;
    let b = &tree.branches[index];
    let (d, length) = (b.d, b.length);
    let reach = d / lambda;
    let mut lengths_visibility = [0.0; 3];
    for (k, end) in b.ends.iter().enumerate() {
        lengths_visibility[k] = vis
            .distance(b.root, *end)
            .map_err(query)?
            .ok_or_else(|| GadgetError::unreachable("an end of a gadget"))?;
    }
    let lengths_mesh = [b.paths[0].length, b.paths[1].length, b.paths[2].length];
    for (k, (m, v)) in lengths_mesh.iter().zip(&lengths_visibility).enumerate() {
        let name = ["q_a", "q_b", "q_c"][k];
        if (m - length).abs() > LENGTH_TOLERANCE * length
            || (v - length).abs() > LENGTH_TOLERANCE * length
        {
            let _ = name;
            return Err(GadgetError::Certificate {
                depth: b.depth,
                property: Property::BranchLength,
                measured: if (m - length).abs() >= (v - length).abs() {
                    *m
                } else {
                    *v
                },
                limit: length,
            });
        }
    }
    // P1: prefixes are shortest paths.
    let from_root = many(b.root, prefix_pts)?;
    let prefix_error = from_root
        .iter()
        .zip(prefix_s)
        .map(|(d, s)| (d - s).abs())
        .fold(0.0, f64::max);
    // P2: the report on c stays within d/lambda of a and b.
    let n = P2_SAMPLES;
    let mut worst: f64 = 0.0;
    for j in 0..=n {
        let l = length * j as f64 / n as f64;
        let xc = b.path(End::C).point_at(l);
        for end in [End::A, End::B] {
            worst = worst.max(dist(xc, b.path(end).point_at(l))?);
        }
    }
    let report_ratio = worst / reach;
    let certified_report_ratio = (worst + length / n as f64) / reach;
    // P3: wherever the tracker can be at the phase's end.
    let near = tree.near_root_samples(index, reach);
    let dr = many(b.root, &near)?;
    let da = many(b.ends[0], &near)?;
    let db = many(b.ends[1], &near)?;
    let goal = goals[b.depth];
    let mut growth_margin = f64::INFINITY;
    let mut samples = prefix_pts.len() + 2 * (n + 1);
    for k in 0..near.len() {
        if dr[k] <= reach {
            samples += 1;
            growth_margin = growth_margin.min(da[k].max(db[k]) - goal);
        }
    }
    // P3 certified: the samples cover every reachable point within the
    // covering radius; the minimum over the samples that can be nearest
    // to one of them, less the radius.
    let (cover, covering_radius) = tree.covering_samples(index, reach);
    let (cr, ca, cb) = (
        many(b.root, &cover)?,
        many(b.ends[0], &cover)?,
        many(b.ends[1], &cover)?,
    );
    let certified_growth_margin = cr
        .iter()
        .zip(ca.iter().zip(&cb))
        .filter(|(r, _)| **r <= reach + covering_radius)
        .map(|(_, (a, b))| a.max(*b) - goal)
        .fold(f64::INFINITY, f64::min)
        - covering_radius;
    // P4: entered only through the root.
    let d_root = if b.depth == 0 {
        d_start_root0
    } else {
        dist(tree.start, b.root)?
    };
    // The probes are every fourth point of P1 (their distances from the
    // start measured for all gadgets at once by `certify`).
    let probe_root: Vec<f64> = from_root.iter().step_by(4).copied().collect();
    let entry_error = from_start
        .iter()
        .zip(&probe_root)
        .map(|(s, r)| s - d_root - r)
        .fold(f64::INFINITY, f64::min);
    let cert = PhaseCertificate {
        depth: b.depth,
        lambda,
        d,
        delta,
        length,
        lengths_mesh,
        lengths_visibility,
        prefix_error,
        report_ratio,
        certified_report_ratio,
        goal,
        growth_margin,
        certified_growth_margin,
        covering_radius,
        entry_error,
        samples,
    };
    let tol = MEASURE_TOLERANCE * (length + d_root);
    let fail = |property: Property, measured: f64, limit: f64| {
        Err(GadgetError::Certificate {
            depth: b.depth,
            property,
            measured,
            limit,
        })
    };
    if prefix_error > tol {
        return fail(Property::P1Prefix, prefix_error, tol);
    }
    if certified_report_ratio > 1.0 {
        return fail(Property::P2Reports, certified_report_ratio, 1.0);
    }
    if growth_margin < 0.0 {
        return fail(Property::P3Growth, growth_margin, 0.0);
    }
    if entry_error < -tol - JUNCTION_SLACK * delta {
        return fail(
            Property::P4Entry,
            entry_error,
            -tol - JUNCTION_SLACK * delta,
        );
    }
    Ok(cert)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_phase_gadget_meets_the_lemma_with_margins() {
        let g = PhaseGadget::new(2.0, 1.0).build().unwrap();
        let c = &g.certificates[0];
        assert!(c.report_ratio <= 0.8, "{c:?}");
        // Designed 0.2 d/lambda; the corridors' width lets paths cut the
        // hairpins where rungs meet the corridors (about 14 delta each).
        assert!(c.growth_margin >= 0.12 * 1.0 / 2.0, "{c:?}");
        assert!(c.prefix_error <= 1e-9, "{c:?}");
        assert!(c.entry_error >= -JUNCTION_SLACK * c.delta, "{c:?}");
    }

    /// Guards the abort: a phase gadget at lambda 1e10 asked for about
    /// 1e11 rungs and the allocation of gigabytes aborted the process.
    #[test]
    fn a_gadget_too_large_is_refused_before_anything_is_built() {
        let e = PhaseGadget::new(1e10, 1.0).build().unwrap_err();
        assert!(
            matches!(e, GadgetError::TooLarge { vertices, cap } if vertices > cap as f64),
            "{e}"
        );
        let e = GadgetTree::new(1e6, 1.0, 3).build().unwrap_err();
        assert!(matches!(e, GadgetError::TooLarge { .. }), "{e}");
    }

    #[test]
    fn bad_parameters_are_typed_errors() {
        let name = |r: Result<GadgetNetwork, GadgetError>| match r {
            Err(GadgetError::Parameter { name, .. }) => name,
            other => panic!("{other:?}"),
        };
        assert_eq!(name(GadgetTree::new(0.5, 1.0, 2).build()), "lambda");
        assert_eq!(name(GadgetTree::new(2.0, 0.0, 2).build()), "d0");
        assert_eq!(name(GadgetTree::new(2.0, 1.0, 0).build()), "k");
        assert_eq!(name(GadgetTree::new(2.0, 1.0, 40).build()), "k");
        assert_eq!(
            name(GadgetTree::new(2.0, 1.0, 2).with_delta(0.05).build()),
            "delta"
        );
        assert_eq!(
            name(GadgetTree::new(2.0, 1.0, 2).with_delta(-1.0).build()),
            "delta"
        );
    }

    #[test]
    fn the_certificate_catches_side_by_side_paths_and_distant_reports() {
        // Cheap rungs: a and c run side by side behind thin walls, close
        // along shortest paths (P2 holds) but the tracker gains on both
        // branches at once: P3 fails.
        match PhaseGadget::new(2.0, 1.0).with_rung(0.3).build() {
            Err(GadgetError::Certificate {
                property: Property::P3Growth,
                ..
            }) => {}
            other => panic!("{other:?}"),
        }
        // Dear rungs: the reports on c are too far from the target.
        match PhaseGadget::new(2.0, 1.0).with_rung(1.2).build() {
            Err(GadgetError::Certificate {
                property: Property::P2Reports,
                ..
            }) => {}
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_tree_too_deep_for_the_layout_is_refused() {
        // At lambda 2 seven phases fit no layout: with the narrower ribbons
        // and two straight depths the subtrees reach the start corridor.
        match GadgetTree::new(2.0, 1.0, 7).build() {
            Err(GadgetError::Layout {
                depth,
                leg_needed,
                leg_available,
            }) => {
                assert!(depth >= 1 && leg_needed > leg_available);
            }
            Err(GadgetError::Crowded { gap, .. }) => assert!(gap > 0.0),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn deeper_trees_run_their_first_depths_straight_then_narrow_their_ribbons() {
        // Four phases at lambda 2 fit the drawing of a binary tree, as the
        // fixtures always were; five need straight depths; six also the
        // narrower ribbons. Every one certified (P2 and P3 certified).
        for (k, straight, divisor) in [(4, 0, 12.0), (5, 1, 12.0), (6, 1, 24.0)] {
            let g = GadgetTree::new(2.0, 1.0, k).build().unwrap();
            assert_eq!(g.tree.phases(), k);
            assert_eq!(g.certificates.len(), (1 << k) - 1);
            assert_eq!(g.tree.straight_depths, straight, "k = {k}");
            assert_eq!(g.sep_divisor, divisor, "k = {k}");
            let sep = g.tree.branches[0].shape.sep;
            assert_eq!(sep, g.tree.d0 / (divisor * 2.0));
            for c in &g.certificates {
                assert!(c.certified_report_ratio <= 1.0, "{c:?}");
                assert!(c.certified_growth_margin >= 0.0, "{c:?}");
            }
        }
    }

    #[test]
    fn a_delta_too_wide_for_the_narrower_ribbons_keeps_the_layout_error() {
        // Six phases at lambda 2 need the narrower ribbons; a delta set for
        // the wider ones does not fit those, so the wider layout's error
        // stands (not a complaint about delta, which fits what was asked).
        let wide = max_delta(2.0, 1.0);
        assert!(0.9 * wide > delta_limit(2.0, 1.0, DEFAULT_RUNG, SEP_DIVISORS[1]));
        match GadgetTree::new(2.0, 1.0, 6).with_delta(0.9 * wide).build() {
            Err(GadgetError::Layout { .. } | GadgetError::Crowded { .. }) => {}
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn straight_depths_part_in_opposite_directions() {
        // With one straight depth the first ribbon's children run north and
        // south without a bend, and their children spread and bend back.
        let g = GadgetTree::new(2.0, 1.0, 5).build().unwrap();
        use crate::ribbon::Heading;
        let depth = |i: usize| &g.tree.branches[i];
        let children = depth(0).children.map(Option::unwrap);
        let headings = children.map(|c| depth(c).frame.heading);
        assert_eq!(headings, [Heading::North, Heading::South]);
        for c in children {
            assert!(depth(c).shape.bend.is_none());
            for gc in depth(c).children.map(Option::unwrap) {
                assert!(depth(gc).shape.bend.is_some());
            }
        }
    }
}
