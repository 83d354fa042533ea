//! T8 and T8-paper: the paper's omitted improvement of the speed bound
//! ("a more careful choice of alpha", factor 5.32 for lambda >= 2),
//! measured by bisection over games against the exact factor.
//!
//! For each tracker speed sigma the phase target plays alpha_max(lambda,
//! sigma), the exact condition's root; the threshold sigma_m is the largest
//! sigma at which it still forces every completed phase to grow against
//! GreedyTrack. The factor (sigma* - 1)/(sigma_m - 1) says how much of
//! sigma*'s margin over 1 the phase target defeats.

use super::plane_rows::{played_phase_rate, run_game};
use super::rows::{Kind, Report, ReproduceError, Row, Run};
use crate::bounds;
use crate::sensor::Sensor;
use crate::simulation::GameConfig;
use crate::target::Phase;
use crate::tracker;

/// The time step of the T8 games, in units of d0: near the threshold the
/// factor moves about 100 times the per-phase growth's error, which is of
/// the order of dt/d0.
pub const T8_STEP: f64 = 1e-4;

/// Halvings of the speed interval [1, sigma*] in the bisection over games.
pub const T8_HALVINGS: usize = 18;

/// The precisions of the T8 rows.
pub const T8_LAMBDAS: [f64; 3] = [2.0, 4.0, 8.0];

/// The phases a T8 game plays (near the threshold each lasts about 2 d0).
const T8_PHASES: f64 = 3.0;

/// The paper's factor, an upper bound for T8-paper.
pub const PAPER_SPEED_FACTOR: f64 = 5.32;

/// Whether the phase target forces every completed phase to grow against
/// GreedyTrack of speed `sigma` (and the game, for the record).
fn grows(
    lambda: f64,
    sigma: f64,
    record_every: usize,
) -> Result<(bool, usize, crate::simulation::Outcome<2>), ReproduceError> {
    let cfg = GameConfig {
        sensor: Sensor::Relative { lambda },
        sigma,
        d0: 1.0,
        dt: T8_STEP,
        horizon: 2.0 * T8_PHASES + 0.5,
        record_every,
        ..GameConfig::default()
    };
    let o = run_game::<2>(&cfg, &mut tracker::Greedy, &mut Phase::<2>::new(None))?;
    let rates = o.phase_rates(cfg.d0);
    let grows = !rates.is_empty() && rates.iter().all(|&r| r > 0.0);
    Ok((grows, rates.len(), o))
}

/// T8 and T8-paper for each lambda of [`T8_LAMBDAS`].
pub(crate) fn t8_rows(
    out: &mut Report,
    progress: &mut impl FnMut(&str),
) -> Result<(), ReproduceError> {
    for &l in &T8_LAMBDAS {
        let star = bounds::sigma_star(l);
        let (mut lo, mut hi) = (1.0, star);
        for _ in 0..T8_HALVINGS {
            let mid = 0.5 * (lo + hi);
            if grows(l, mid, usize::MAX)?.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let label = format!("T8-phase-greedy-lambda{l}");
        let (held, phases, o) = grows(l, lo, 100)?;
        progress(&label);
        out.runs.push(Run {
            label,
            trajectory: crate::trajectory::Trajectory::of_plane(&o),
        });
        out.rows.extend(t8_rows_of(l, (lo, hi), held, phases));
    }
    Ok(())
}

/// T8 and T8-paper at `lambda` from the bisection's last bracket `(lo,
/// hi)` (`held`: whether the game at `lo` grew in every one of its
/// `phases` completed phases).
pub(crate) fn t8_rows_of(l: f64, (lo, hi): (f64, f64), held: bool, phases: usize) -> [Row; 2] {
    let star = bounds::sigma_star(l);
    let factor = |s: f64| (star - 1.0) / (s - 1.0);
    // The exact threshold, and the one of the phases as played: sides
    // up to dt longer than 2 d (d >= d0 near the threshold only to
    // rounding, so dt/d0 bounds the excess), half-base less the
    // adversary margin. The measured threshold lies between them to
    // the bisection's width.
    let exact = bounds::speed_threshold(l, None);
    let side = 2.0 + T8_STEP;
    let played = bounds::speed_threshold(
        l,
        Some(&|a: f64, s: f64| {
            let h = a / l * (1.0 - crate::sensor::ADVERSARY_MARGIN);
            1.0 + played_phase_rate(1.0, side, h, s) * side
        }),
    );
    let resolution = factor(lo) - factor(hi);
    let discretization = (factor(exact) - factor(played)).abs();
    let tolerance = resolution + discretization;
    let measured = if held { factor(lo) } else { f64::NAN };
    let setting = format!(
        "plane, GreedyTrack of speed sigma against the phase target with alpha = alpha_max(lambda, sigma) \
         from the exact condition: (sigma* - 1)/(sigma_m - 1), sigma_m (the row's sigma) the largest \
         sigma at which every completed phase grows, by {T8_HALVINGS} halvings over games of dt = \
         {T8_STEP} d0; tolerance = the bisection's width plus how far phases rounded up to whole \
         steps move the threshold"
    );
    let t8 = Row {
        id: "T8",
        setting: format!("{setting}; bound: the exact factor from the formulas"),
        tracker: "greedy".into(),
        target: "phase".into(),
        lambda: Some(l),
        sigma: lo,
        measured,
        bound: bounds::speed_factor(l),
        tolerance,
        kind: Kind::Approx,
        phases: Some(phases),
        scale: bounds::speed_factor(l),
    };
    let paper = Row {
        id: "T8-paper",
        setting: format!(
            "{setting}; bound: the paper's factor {PAPER_SPEED_FACTOR} for lambda >= 2"
        ),
        tracker: "greedy".into(),
        target: "phase".into(),
        lambda: Some(l),
        sigma: lo,
        measured,
        bound: PAPER_SPEED_FACTOR,
        tolerance,
        kind: Kind::Upper,
        phases: Some(phases),
        scale: PAPER_SPEED_FACTOR,
    };
    [t8, paper]
}
