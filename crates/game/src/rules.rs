//! The rules both games check every step, their tolerances, and the phase
//! bookkeeping both share. One place for each: the plane simulator
//! ([`crate::simulation`]) and the obstacle simulator ([`crate::obstacle`])
//! call these checks.

/// Relative tolerance of the speed checks (rounding of a step's length).
pub const SPEED_TOLERANCE: f64 = 1e-12;

/// Relative rounding tolerance of the bound check: a report is accepted if
/// its error is at most the bound times `1 + REPORT_TOLERANCE`.
pub const REPORT_TOLERANCE: f64 = 1e-12;

/// Positions are `f64`: a difference of two positions is known only to a
/// few units in the last place of the coordinates, so every check also
/// allows this many machine epsilons times the largest coordinate involved.
pub const COORDINATE_ULPS: f64 = 8.0;

/// How far a shortest-path length computed by the mesh engine may be off,
/// relative to the domain's extent (its windows are cut by constructed
/// intersection points, each rounded). Used where the obstacle simulator
/// checks a length measured along shortest paths: the target's move around
/// a corner and the geodesic error of a report.
pub const PATH_LENGTH_TOLERANCE: f64 = 1e-12;

/// The tolerances of the rule checks; the default is the constants above.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// [`SPEED_TOLERANCE`].
    pub speed: f64,
    /// [`REPORT_TOLERANCE`].
    pub report: f64,
    /// [`COORDINATE_ULPS`].
    pub coordinate_ulps: f64,
    /// [`PATH_LENGTH_TOLERANCE`].
    pub path_length: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Self {
            speed: SPEED_TOLERANCE,
            report: REPORT_TOLERANCE,
            coordinate_ulps: COORDINATE_ULPS,
            path_length: PATH_LENGTH_TOLERANCE,
        }
    }
}

impl Tolerances {
    /// What the rounding of coordinates of magnitude up to `scale` allows.
    pub fn rounding(&self, scale: f64) -> f64 {
        self.coordinate_ulps * f64::EPSILON * scale
    }

    /// Whether a move of length `moved` keeps to the speed limit `limit`
    /// (per step); `slack` is added for lengths measured along shortest
    /// paths, `scale` is the largest coordinate involved.
    pub fn move_allowed(&self, moved: f64, limit: f64, slack: f64, scale: f64) -> bool {
        moved <= limit * (1.0 + self.speed) + slack + self.rounding(scale)
    }

    /// Whether a report's error keeps to the bound, as [`Self::move_allowed`].
    pub fn report_allowed(&self, error: f64, bound: f64, slack: f64, scale: f64) -> bool {
        error <= bound * (1.0 + self.report) + slack + self.rounding(scale)
    }
}

/// Per-phase rates `(D_(i+1) - D_i) / (t_(i+1) - t_i)` over consecutive
/// `(t, D)` marks (after `start`, if given), and the shortest phase.
pub fn phase_rates(start: Option<(f64, f64)>, marks: &[(f64, f64)]) -> (Vec<f64>, f64) {
    let mut prev = start;
    let mut rates = Vec::new();
    let mut shortest = f64::INFINITY;
    for &(t, d) in marks {
        if let Some((t0, d0)) = prev {
            if t > t0 {
                rates.push((d - d0) / (t - t0));
                shortest = shortest.min(t - t0);
            }
        }
        prev = Some((t, d));
    }
    (rates, shortest)
}
