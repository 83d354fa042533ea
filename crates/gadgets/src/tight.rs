//! Gadget trees tuned to their certificate ([`CertifiedTree`], the row
//! T7-tight): a rung as long as the certificate admits, and design distances
//! that follow the certified growth instead of the paper's d/(2 lambda).
//!
//! (How, and why it is sound: [`CertifiedTree`].)

use crate::phase::{GadgetNetwork, GadgetTree, Growth, DEFAULT_RUNG};
use crate::GadgetError;
#[cfg(doc)]
use crate::PhaseCertificate;

/// The grid of the rung search, as a fraction of d/lambda.
pub const RUNG_STEP: f64 = 0.01;

/// How many times a certified tree is built to let its design follow its
/// certified growth (the first with the paper's distances).
pub const DESIGN_PASSES: usize = 3;

/// Builder of a gadget tree for (lambda, d0, k) whose design follows its
/// certificate ([`Growth::Certified`]): the gadgets of [`GadgetTree`] with
/// a rung as long as the certificate admits and d_(i+1) = d_i + g_i.
///
/// A phase from design distance d_i ends, wherever the tracker is, at
/// least g_i farther from the target than d_i, g_i the certified growth
/// ([`PhaseCertificate::certified_growth`]); the proof's induction then
/// holds with d_(i+1) = d_i + g_i, and a phase lasts (1 + 1/lambda) d_i, so
/// the target's cumulative rate is at least min g_i / ((1 + 1/lambda) d_i)
/// ([`GadgetNetwork::certified_rate`]). The rung r costs its length in
/// growth (g is about r less the corners the corridors cut), and P2 caps r:
/// the reports on c fall a rung, plus what a bend adds on its outer side,
/// from the target on a or b.
///
/// 1. **The rung**: the longest effective rung on a grid of [`RUNG_STEP`]
///    d/lambda, from [`DEFAULT_RUNG`] up to a full d/lambda (the Lemma's
///    range), with which the tree with the paper's design certifies (P2's
///    bound being certified: [`PhaseCertificate::certified_report_ratio`]),
///    found by scanning the grid down from d/lambda. P2 depends on where
///    the bends fall, so the whole tree is searched, not one gadget, and it
///    is not monotone in the rung: a shorter rung may fail where a longer
///    one certifies, so the scan does not stop at the first failure. If the
///    tree does not certify with it once its design grows, the next shorter
///    rung of the grid.
/// 2. **The design**: the paper's distances first; then each pass sets
///    d_(i+1) = d_i (1 + g_i / d_i) with the relative growths g_i / d_i the
///    last build certified, and builds again ([`DESIGN_PASSES`] builds in
///    all: the geometry scales with d but for the corridors' fixed width, so
///    the relative growth settles at once). What mismatch is left is
///    measured, not assumed away: the final build certifies P3 against the
///    final design, and a design above the certified growth would show as a
///    negative certified margin, which the rows carry as a deficit.
///
/// ```
/// # fn main() -> Result<(), trackability_gadgets::GadgetError> {
/// use trackability_gadgets::CertifiedTree;
/// let net = CertifiedTree::new(4.0, 1.0, 1).build()?;
/// // Beyond the paper's 1/(2 + 2 lambda), below the construction's 1/(1 + lambda).
/// assert!(net.certified_rate() > 0.1 && net.certified_rate() < 0.2);
/// # Ok(()) }
/// ```
#[derive(Clone, Copy, Debug)]
pub struct CertifiedTree {
    tree: GadgetTree,
}

impl CertifiedTree {
    /// The builder for precision `lambda`, start distance `d0`, `k` phases.
    pub fn new(lambda: f64, d0: f64, k: usize) -> Self {
        Self::of(GadgetTree::new(lambda, d0, k))
    }

    /// The certified design of `tree`'s gadgets: its corridor half-width,
    /// and its rung if one is set ([`GadgetTree::with_rung`]), else the
    /// searched one.
    pub fn of(tree: GadgetTree) -> Self {
        Self { tree }
    }

    /// Searches the rung (unless one is set), then builds
    /// [`DESIGN_PASSES`] times, each design from the last build's
    /// certified growths.
    ///
    /// # Errors
    /// As [`GadgetTree::build`]; the certificate's error of the paper's
    /// rung when not even that certifies.
    pub fn build(self) -> Result<GadgetNetwork, GadgetError> {
        let tree = self.tree;
        let mut rung = match tree.rung {
            Some(r) => r,
            None => searched_rung(&tree)?,
        };
        loop {
            match follow_growth(&tree, rung) {
                Err(GadgetError::Certificate { .. })
                    if tree.rung.is_none() && rung > DEFAULT_RUNG =>
                {
                    rung = grid(grid_index(rung) - 1);
                }
                other => return other,
            }
        }
    }
}

/// The rung of grid point `i`: DEFAULT_RUNG + i RUNG_STEP.
fn grid(i: i64) -> f64 {
    DEFAULT_RUNG + i as f64 * RUNG_STEP
}

fn grid_index(rung: f64) -> i64 {
    ((rung - DEFAULT_RUNG) / RUNG_STEP).round() as i64
}

/// The longest rung of the grid, at most a full d/lambda (the Lemma's
/// range), with which the tree with the paper's design certifies: the grid
/// scanned down from d/lambda to DEFAULT_RUNG (which must certify: else
/// its error). Certification is not monotone in the rung (where the bends
/// fall moves P2), so a bisection could stop below a longer rung that
/// certifies; the scan cannot, at the cost of up to 31 builds.
fn searched_rung(tree: &GadgetTree) -> Result<f64, GadgetError> {
    let design = tree.paper_design()?;
    for i in (1..=grid_index(1.0)).rev() {
        match tree.build_designed(grid(i), design.clone(), Growth::Paper) {
            Ok(_) => return Ok(grid(i)),
            Err(GadgetError::Certificate { .. }) => {}
            Err(e) => return Err(e),
        }
    }
    // Down to the paper's rung: its certificate decides (its error if not).
    tree.build_designed(DEFAULT_RUNG, design, Growth::Paper)?;
    Ok(DEFAULT_RUNG)
}

/// [`DESIGN_PASSES`] builds with rung `rung`, each designed from the last's
/// certified relative growths.
fn follow_growth(tree: &GadgetTree, rung: f64) -> Result<GadgetNetwork, GadgetError> {
    let mut design = tree.paper_design()?;
    let mut net = tree.build_designed(rung, design.clone(), Growth::Certified)?;
    for _ in 1..DESIGN_PASSES {
        let relative: Vec<f64> = net
            .certified_growths()
            .iter()
            .zip(&design)
            .map(|(g, d)| g / d)
            .collect();
        design = vec![tree.d0];
        for r in &relative {
            design.push(design[design.len() - 1] * (1.0 + r));
        }
        net = tree.build_designed(rung, design.clone(), Growth::Certified)?;
    }
    Ok(net)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_certified_tree_grows_as_its_certificate_says_and_beats_the_paper() {
        let net = CertifiedTree::new(4.0, 1.0, 2).build().unwrap();
        assert_eq!(net.growth, Growth::Certified);
        assert!(net.rung > DEFAULT_RUNG && net.rung <= 1.0, "{}", net.rung);
        assert!(net.certified_report_ratio() <= 1.0);
        // The design follows the certified growth: d_(i+1) - d_i = g_i,
        // to what one more pass would change.
        for (g, d) in net.certified_growths().iter().zip(net.design.windows(2)) {
            let step = d[1] - d[0];
            assert!((step - g).abs() <= 1e-3 * g, "{step} {g}");
        }
        let paper = 1.0 / (2.0 + 2.0 * 4.0);
        assert!(
            net.certified_rate() > 1.3 * paper,
            "{}",
            net.certified_rate()
        );
        assert!(net.certified_rate() < 1.0 / 5.0);
        // Every longer rung of the grid fails the certificate (the scan
        // took the longest that certifies), unless it is a full d/lambda.
        for i in grid_index(net.rung) + 1..=grid_index(1.0) {
            let longer = GadgetTree::new(4.0, 1.0, 2).with_rung(grid(i)).build();
            assert!(
                matches!(longer, Err(GadgetError::Certificate { .. })),
                "rung {}: {}",
                grid(i),
                longer.map(|n| n.report_ratio()).unwrap_or(f64::NAN)
            );
        }
    }

    #[test]
    fn a_paper_tree_certifies_its_own_design() {
        let net = GadgetTree::new(2.0, 1.0, 2).build().unwrap();
        assert_eq!(net.design.len(), 3);
        assert_eq!(net.design[1], 1.0 * (1.0 + 0.25));
        assert!(
            net.certified_rate() >= 1.0 / 6.0,
            "{}",
            net.certified_rate()
        );
        for c in &net.certificates {
            assert_eq!(c.goal, net.design[c.depth + 1]);
        }
    }
}
