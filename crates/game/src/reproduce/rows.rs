//! The rows of `reproduce` and what they are measured on: row ids, the
//! comparison kinds, rows, runs, scales, the report and its error.

use crate::simulation::RuleViolation;

/// The row ids, in table order (PAPER-NOTES.md, "Rows of reproduce", with
/// the T5 spread as a row of its own).
pub const ROW_IDS: &[&str] = &[
    "T1",
    "T1-slope",
    "T2",
    "T2-0.927",
    "T2-slope",
    "T1-3d",
    "T2-3d",
    "T1-3d-off",
    "T2-3d-off",
    "T3d-spread",
    "T3",
    "T4",
    "T8",
    "T8-paper",
    "R",
    "T5",
    "T5-tight",
    "T5-spread",
    "T6",
    "T7",
    "T7-invariant",
    "T7-tight",
    "T6-slope",
    "T7-slope",
];

/// How a row's measurement is compared with its bound.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Holds iff measured <= bound + tolerance.
    Upper,
    /// Holds iff measured >= bound - tolerance.
    Lower,
    /// Holds iff |measured - bound| <= tolerance.
    Approx,
}

impl Kind {
    /// The JSON name.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Upper => "upper",
            Kind::Lower => "lower",
            Kind::Approx => "approx",
        }
    }
}

/// One row of the table.
#[derive(Clone, Debug)]
pub struct Row {
    /// Row id (T1, T1-slope, ...).
    pub id: &'static str,
    /// The setting in words.
    pub setting: String,
    /// Tracker name.
    pub tracker: String,
    /// Target name.
    pub target: String,
    /// lambda (None for absolute error or a slope over several).
    pub lambda: Option<f64>,
    /// Tracker speed.
    pub sigma: f64,
    /// The measured value.
    pub measured: f64,
    /// The bound.
    pub bound: f64,
    /// The tolerance, derived as the row says.
    pub tolerance: f64,
    /// How to compare.
    pub kind: Kind,
    /// For a phase statistic: how many phase ends it used (zero fails the
    /// row); `None` for rows that are not phase statistics.
    pub phases: Option<usize>,
    /// What the tolerance is measured against: |bound|, or where the bound
    /// is 0 the row's stated scale (T3: d0; T4: the sigma = 1 per-phase
    /// rate; T7-invariant: the design growth). A tolerance not under
    /// [`TOLERANCE_SHARE`] of it fails the row (it could not fail
    /// otherwise). Not a JSON key: the setting states it.
    pub scale: f64,
}

/// The largest share of its scale a row's tolerance may take (PAPER-NOTES:
/// "under 10 % of the bound"); a comparison that cannot meet it is an
/// information line, not a row.
pub const TOLERANCE_SHARE: f64 = 0.1;

impl Row {
    /// Whether the tolerance is under [`TOLERANCE_SHARE`] of the scale.
    pub fn can_fail(&self) -> bool {
        self.tolerance.is_finite()
            && self.tolerance >= 0.0
            && self.tolerance < TOLERANCE_SHARE * self.scale.abs()
    }

    /// Whether the row holds: a finite measured value, at least one phase
    /// for a phase statistic, a tolerance under [`TOLERANCE_SHARE`] of the
    /// scale, and the comparison of its kind.
    pub fn holds(&self) -> bool {
        if !self.measured.is_finite() || self.phases == Some(0) || !self.can_fail() {
            return false;
        }
        self.compares()
    }

    /// The comparison of the row's kind alone (what an information line
    /// reports: it is not held to the tolerance rule).
    pub fn compares(&self) -> bool {
        match self.kind {
            Kind::Upper => self.measured <= self.bound + self.tolerance,
            Kind::Lower => self.measured >= self.bound - self.tolerance,
            Kind::Approx => (self.measured - self.bound).abs() <= self.tolerance,
        }
    }

    /// The row as JSON with the contract's keys.
    pub fn to_json(&self) -> serde_json::Value {
        let mut v = serde_json::json!({
            "id": self.id,
            "setting": self.setting,
            "tracker": self.tracker,
            "target": self.target,
            "lambda": self.lambda,
            "sigma": self.sigma,
            "measured": self.measured,
            "bound": self.bound,
            "tolerance": self.tolerance,
            "kind": self.kind.name(),
            "holds": self.holds(),
        });
        if let Some(n) = self.phases {
            v["phases"] = n.into();
        }
        v
    }
}

/// A recorded run behind one or more rows.
#[derive(Clone, Debug)]
pub struct Run {
    /// A file-name friendly label.
    pub label: String,
    /// The game as played (its phase ends are the row's).
    pub trajectory: crate::trajectory::Trajectory,
}

/// The phases of the full run's gadget trees (T7): at least six, so that
/// the cumulative statistic is taken over more than a handful of phases.
pub const DEEP_TREE_PHASES: usize = 6;

/// Run lengths.
#[derive(Clone, Copy, Debug)]
pub struct Scale {
    /// Horizon of the rate runs (T1).
    pub rate_horizon: f64,
    /// Horizon of the T3 runs: GreedyTrack's step slack grows with
    /// horizon times dt, and T3's tolerance must stay under a tenth of d0.
    pub gain_horizon: f64,
    /// Horizon of the phase runs (T2, T4).
    pub phase_horizon: f64,
    /// Horizon of the off-plane runs (T1-3d-off, T2-3d-off, T3d-spread),
    /// the same in both runs: the spread out of a plane saturates while
    /// D(T) grows, so a longer run would only shrink their ratio.
    pub off_plane_horizon: f64,
    /// Horizon of Rote's run (R), at least 10^4.
    pub rote_horizon: f64,
    /// Time step.
    pub dt: f64,
    /// Horizon of the obstacle runs (T6).
    pub obstacle_horizon: f64,
    /// Time step of the runs on the gadgets (T5, T7).
    pub gadget_dt: f64,
    /// Phases of the certified trees (T7-tight): each is built three times
    /// to let its design follow its certificate.
    pub tight_phases: usize,
    /// Phases of the paper's gadget trees (T6 against the gadget target,
    /// T7, T7-invariant): the fixtures' depth in the quick run, six in the
    /// full run (the deeper layout, see `trackability_gadgets::BranchTree`).
    pub tree_phases: usize,
}

impl Scale {
    /// `reproduce --quick`.
    pub fn quick() -> Self {
        Self {
            rate_horizon: 20.0,
            gain_horizon: 20.0,
            phase_horizon: 30.0,
            off_plane_horizon: 20.0,
            rote_horizon: 1e4,
            dt: 0.01,
            obstacle_horizon: 15.0,
            gadget_dt: 4e-3,
            tight_phases: 2,
            tree_phases: trackability_gadgets::catalog::PHASES,
        }
    }
    /// The full run.
    pub fn full() -> Self {
        Self {
            rate_horizon: 200.0,
            gain_horizon: 100.0,
            phase_horizon: 300.0,
            off_plane_horizon: 20.0,
            rote_horizon: 1e5,
            dt: 0.005,
            obstacle_horizon: 40.0,
            gadget_dt: 1e-3,
            tight_phases: 3,
            tree_phases: DEEP_TREE_PHASES,
        }
    }
}

/// The result of `reproduce`: rows and the runs they were measured on.
pub struct Report {
    /// The rows, in table order.
    pub rows: Vec<Row>,
    /// Information lines: comparisons with no theorem to fail (PAPER-NOTES
    /// names them: the measured value far below the bound; and T1's bound
    /// against trackers it is not about), printed after the table, not in
    /// `--json`.
    pub information: Vec<Row>,
    /// The runs.
    pub runs: Vec<Run>,
}

/// A run of `reproduce` broke a rule (a bug: every strategy keeps them).
#[derive(Debug, thiserror::Error)]
pub enum ReproduceError {
    /// In the plane game.
    #[error(transparent)]
    Plane(#[from] RuleViolation),
    /// Among obstacles.
    #[error(transparent)]
    Obstacles(#[from] crate::obstacle::ObstacleViolation),
    /// A gadget that cannot be built or certified.
    #[error(transparent)]
    Gadget(#[from] trackability_gadgets::GadgetError),
    /// A tracker that cannot be built.
    #[error(transparent)]
    Tracker(#[from] crate::strategy::TrackerError),
    /// The distance oracle of a tree's world that cannot be built.
    #[error(transparent)]
    Oracle(#[from] trackability_geometry::OracleError),
    /// A strategy name that does not exist.
    #[error("unknown {what} {name:?}")]
    Unknown {
        /// What was named.
        what: &'static str,
        /// The name.
        name: String,
    },
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(measured: f64, phases: Option<usize>) -> Row {
        Row {
            id: "T7",
            setting: String::new(),
            tracker: "greedy".into(),
            target: "gadget".into(),
            lambda: Some(2.0),
            sigma: 1.0,
            measured,
            bound: 0.1,
            tolerance: 0.005,
            kind: Kind::Lower,
            phases,
            scale: 0.1,
        }
    }

    #[test]
    fn a_row_without_phases_or_with_a_non_finite_value_fails() {
        assert!(row(0.2, Some(3)).holds());
        assert!(!row(0.2, Some(0)).holds());
        assert!(!row(f64::NAN, Some(3)).holds());
        assert!(!row(f64::INFINITY, None).holds());
        assert_eq!(row(0.2, Some(3)).to_json()["phases"], 3);
        assert!(row(0.2, None).to_json().get("phases").is_none());
    }

    #[test]
    fn a_row_whose_tolerance_is_not_under_a_tenth_of_its_scale_fails() {
        let mut r = row(0.097, Some(3));
        assert!(r.holds());
        r.tolerance = 0.1 * r.scale;
        assert!(!r.can_fail() && !r.holds() && r.compares());
        r.tolerance = f64::NAN;
        assert!(!r.holds());
    }
}
