//! The rows of `reproduce` in the unobstructed game: T1, T1-slope, T2,
//! T2-0.927, T2-slope, T1-3d, T2-3d, T1-3d-off, T2-3d-off, T3d-spread, T3,
//! T4 and R, each from a row builder with its derived tolerance.

use super::rows::{Kind, Report, ReproduceError, Row, Run, Scale};
use super::slope_row;
use crate::bounds;
use crate::rules::Tolerances;
use crate::sensor::{ReportPolicy, Sensor};
use crate::simulation::{play, GameConfig, Outcome, RuleViolation};
use crate::target::{Flee, Phase, RandomWalk, Tangent, Target};
use crate::tracker::{self, Tracker};
use crate::Vector;

/// The capture radius of the T3 runs, in units of d0: a run ends when D
/// falls to it. Below it GreedyTrack's step slack (which grows as 1/D)
/// would swamp the comparison with 0; a captured run has lost the gain
/// the row bounds anyway.
pub const T3_CAPTURE_RADIUS: f64 = 0.1;

/// A named target of the plane game in R^D.
pub fn target_by_name<const D: usize>(
    name: &str,
    alpha: Option<f64>,
    seed: u64,
) -> Option<Box<dyn Target<D>>> {
    Some(match name {
        "tangent" => Box::new(Tangent),
        "flee" => Box::new(Flee::new(ReportPolicy::Uniform, seed)),
        "random-walk" => Box::new(RandomWalk::<D>::new(ReportPolicy::Uniform, seed)),
        "phase" => Box::new(Phase::<D>::new(alpha)),
        _ => return None,
    })
}

/// Plays one game in R^D from P = 0, Q = (d0, 0, ..).
///
/// # Errors
/// A broken rule.
pub fn run_game<const D: usize>(
    cfg: &GameConfig,
    tracker: &mut dyn Tracker<D>,
    target: &mut dyn Target<D>,
) -> Result<Outcome<D>, RuleViolation> {
    let p0 = Vector::<D>::zeros();
    let mut q0 = Vector::<D>::zeros();
    q0[0] = cfg.d0;
    play(cfg, tracker, target, p0, q0)
}

fn record<const D: usize>(label: String, o: &Outcome<D>) -> Run {
    Run {
        label,
        trajectory: crate::trajectory::Trajectory::of_plane(o),
    }
}

/// GreedyTrack's discretization slack per unit time: a step of length
/// `sigma dt` toward a report at angle at most arcsin(1/lambda) from the
/// target shortens the distance by at least `sigma dt sqrt(1 - 1/lambda^2)`
/// minus `sigma^2 dt^2 / (2 lambda^2 (D - sigma dt))`, so over time t the
/// continuous bound is exceeded by at most `t sigma^2 dt / (2 lambda^2 (D_min - sigma dt))`.
/// (Where the distance fell below `2 sigma dt`, `d_min - sigma dt` is
/// replaced by `sigma dt`: a conservative, finite slack.)
pub fn greedy_slack_rate(lambda: f64, sigma: f64, dt: f64, d_min: f64) -> f64 {
    greedy_step_slack(lambda, sigma, dt, d_min) / dt
}

/// The slack of one GreedyTrack step taken at distance `d` (see
/// [`greedy_slack_rate`]): `sigma^2 dt^2 / (2 lambda^2 max(d - sigma dt,
/// sigma dt))`.
pub fn greedy_step_slack(lambda: f64, sigma: f64, dt: f64, d: f64) -> f64 {
    let s = sigma * dt;
    s * s / (2.0 * lambda * lambda * (d - s).max(s))
}

/// GreedyTrack's slack summed step by step over a run recorded at every
/// step: `S_k` = the sum of [`greedy_step_slack`] at D of steps 0..k.
/// Returns (max over k >= 10 of `S_k / t_k`, the T1 tolerance; `S_N`, the
/// whole run's, the T3 tolerance). A run not recorded at every step
/// (`record_every` above 1) gives NaN: the rows built on it fail.
pub fn greedy_run_slack<const D: usize>(
    o: &Outcome<D>,
    lambda: f64,
    sigma: f64,
    dt: f64,
) -> (f64, f64) {
    if o.samples.len() as u64 != o.steps_checked + 1 {
        return (f64::NAN, f64::NAN);
    }
    let mut sum = 0.0;
    let mut rate = 0.0f64;
    for (k, pair) in o.samples.windows(2).enumerate() {
        sum += greedy_step_slack(lambda, sigma, dt, pair[0].d);
        if k + 1 >= 10 {
            rate = rate.max(sum / pair[1].t);
        }
    }
    (rate, sum)
}

fn tracker<const D: usize>(name: &str) -> Result<Box<dyn Tracker<D>>, ReproduceError> {
    Ok(tracker::by_name::<D>(
        name,
        &crate::strategy::TrackerParams::default(),
    )?)
}

fn named_target<const D: usize>(
    name: &str,
    alpha: Option<f64>,
    seed: u64,
) -> Result<Box<dyn Target<D>>, ReproduceError> {
    target_by_name::<D>(name, alpha, seed).ok_or_else(|| ReproduceError::Unknown {
        what: "target",
        name: name.into(),
    })
}

/// One game in R^2 or R^3 by names, recorded.
fn named_run(
    dim: usize,
    cfg: &GameConfig,
    tracker_name: &str,
    target_name: &str,
    seed: u64,
    label: String,
) -> Result<(RunStats, Run), ReproduceError> {
    fn go<const D: usize>(
        cfg: &GameConfig,
        tr: &str,
        tg: &str,
        seed: u64,
        label: String,
    ) -> Result<(RunStats, Run), ReproduceError> {
        let o = run_game::<D>(
            cfg,
            &mut *tracker::<D>(tr)?,
            &mut *named_target::<D>(tg, None, seed)?,
        )?;
        // GreedyTrack's slack, for the relative error the rate rows play
        // (an exact sensor deflects nothing: lambda infinite, no slack).
        let lambda = cfg.sensor.lambda().unwrap_or(f64::INFINITY);
        Ok((
            RunStats::of(&o, lambda, cfg.sigma, cfg.dt),
            record(label, &o),
        ))
    }
    if dim == 2 {
        go::<2>(cfg, tracker_name, target_name, seed, label)
    } else {
        go::<3>(cfg, tracker_name, target_name, seed, label)
    }
}

/// What the rate rows read of a run.
pub(crate) struct RunStats {
    max_rate: f64,
    max_gain: f64,
    slack_rate: f64,
    slack: f64,
    captured: bool,
}

impl RunStats {
    /// A run's statistics, GreedyTrack's slack for the row's `lambda` and
    /// `sigma`.
    pub(crate) fn of<const D: usize>(o: &Outcome<D>, lambda: f64, sigma: f64, dt: f64) -> Self {
        let (slack_rate, slack) = greedy_run_slack(o, lambda, sigma, dt);
        Self {
            max_rate: o.max_rate,
            max_gain: o.max_gain,
            slack_rate,
            slack,
            captured: o.captured,
        }
    }
}

/// A T1 row (GreedyTrack's rate against its upper bound at `lambda`).
pub(crate) fn t1_row(
    id: &'static str,
    dim: usize,
    target: &str,
    lambda: f64,
    stats: &RunStats,
) -> Row {
    let bound = bounds::greedy_rate(lambda);
    Row {
        id,
        setting: format!(
            "R^{dim}, relative error, sigma 1: max over t >= 10 dt of (D(t) - D(0))/t; \
             tolerance = max over t of GreedyTrack's step slack summed to t, over t{}",
            if dim == 3 {
                " (greedy in R^3 plays in the plane of P, Q and the report: \
                 its run equals the 2D one to rounding)"
            } else {
                ""
            }
        ),
        tracker: "greedy".into(),
        target: target.into(),
        lambda: Some(lambda),
        sigma: 1.0,
        measured: stats.max_rate,
        bound,
        tolerance: stats.slack_rate,
        kind: Kind::Upper,
        phases: None,
        scale: bound,
    }
}

/// A T3 row (GreedyTrack at `sigma` = sigma*(lambda) never lets D grow).
pub(crate) fn t3_row(target: &str, lambda: f64, sigma: f64, d0: f64, stats: &RunStats) -> Row {
    Row {
        id: "T3",
        setting: format!(
            "plane, sigma = sigma*(lambda): max over t of D(t) - D(0), up to capture \
             (D <= {T3_CAPTURE_RADIUS} d0 ends the run{}); tolerance = GreedyTrack's step \
             slack summed over the run; scale d0",
            if stats.captured { ": captured" } else { "" }
        ),
        tracker: "greedy".into(),
        target: target.into(),
        lambda: Some(lambda),
        sigma,
        measured: stats.max_gain,
        bound: 0.0,
        tolerance: stats.slack,
        kind: Kind::Upper,
        phases: None,
        scale: d0,
    }
}

/// What a T2-kind row claims of its run: the game it says was played.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PhaseClaim {
    /// lambda.
    pub lambda: f64,
    /// The alpha played.
    pub alpha: f64,
    /// d0.
    pub d0: f64,
    /// The time step.
    pub dt: f64,
}

/// A T2-kind row: the smallest per-phase rate of a phase run against the
/// exact bound at `alpha` and sigma 1, with the phase-rounding tolerance.
pub(crate) fn t2_row(
    id: &'static str,
    dim: usize,
    tracker: &str,
    claim: PhaseClaim,
    phase_ends: &[(f64, f64)],
) -> Row {
    let PhaseClaim {
        lambda,
        alpha,
        d0,
        dt,
    } = claim;
    let rates = crate::rules::phase_rates(Some((0.0, d0)), phase_ends).0;
    let bound = bounds::phase_rate(lambda, alpha, 1.0);
    Row {
        id,
        setting: format!(
            "R^{dim}, phase target (alpha {alpha:.6}), sigma 1: min over completed phases of \
             the per-phase rate; tolerance = how far the phases as played (sides rounded up to \
             whole steps, half-base less the adversary margin) fall below the bound, plus rounding"
        ),
        tracker: tracker.into(),
        target: "phase".into(),
        lambda: Some(lambda),
        sigma: 1.0,
        measured: rates.iter().copied().fold(f64::INFINITY, f64::min),
        bound,
        tolerance: phase_rounding_tolerance(phase_ends, d0, lambda, alpha, 1.0, dt),
        kind: Kind::Lower,
        phases: Some(rates.len()),
        scale: bound,
    }
}

/// T1, T1-slope and T1-3d; random-walk as information (its rate is
/// negative: the row could not fail).
pub(crate) fn t1_rows(
    scale: &Scale,
    base: &GameConfig,
    out: &mut Report,
    progress: &mut impl FnMut(&str),
) -> Result<(), ReproduceError> {
    for (id, dim, lambdas) in [
        ("T1", 2, &[1.5, 2.0, 4.0, 8.0, 16.0][..]),
        ("T1-3d", 3, &[2.0, 4.0, 8.0][..]),
    ] {
        let targets: &[&str] = if dim == 2 {
            &["tangent", "flee", "phase", "random-walk"]
        } else {
            &["tangent"]
        };
        for &target in targets {
            for &l in lambdas {
                let cfg = GameConfig {
                    sensor: Sensor::Relative { lambda: l },
                    horizon: scale.rate_horizon,
                    ..*base
                };
                let label = format!("{id}-{target}-greedy-lambda{l}");
                let (stats, run) = named_run(dim, &cfg, "greedy", target, 1, label.clone())?;
                progress(&label);
                out.runs.push(run);
                let row = t1_row(id, dim, target, l, &stats);
                if target == "random-walk" {
                    out.information.push(row);
                } else {
                    out.rows.push(row);
                }
            }
        }
        if dim == 2 {
            let slope = slope_row(
                "T1-slope",
                "slope of log(rate) on log(lambda), T1 tangent rows",
                &out.rows,
                |r| r.id == "T1" && r.target == "tangent",
            );
            out.rows.push(slope);
        }
    }
    Ok(())
}

/// The exact per-phase lower bound of a phase as played: started at
/// distance `d`, lasting `length` (the phase's sides, rounded up to whole
/// steps), with half-base `h`, against a tracker of speed `sigma` walking
/// `sigma length` straight toward the base midpoint (the best it can do:
/// [`bounds::phase_growth_factor`] for `length` = 2 d, `h` = alpha d /
/// lambda).
pub fn played_phase_rate(d: f64, length: f64, h: f64, sigma: f64) -> f64 {
    let (s, a) = (length / d, (h / d).powi(2));
    let axis = (s * s - a).sqrt() + 1.0 - sigma * s;
    ((axis * axis + a).sqrt() - 1.0) / s
}

/// T2's tolerance: how far the bound of the phases as played (rounded to
/// whole steps, the half-base reduced by the adversary margin) falls below
/// the ideal one, plus the rounding of each rate (every step's positions
/// rounded: [`Tolerances::rounding`] per step). Phase ends `(t, D)`,
/// starting from `(0, d0)`; `dt` the step. GreedyTrack walks the axis the
/// bound assumes and meets the played bound to rounding.
pub fn phase_rounding_tolerance(
    ends: &[(f64, f64)],
    d0: f64,
    lambda: f64,
    alpha: f64,
    sigma: f64,
    dt: f64,
) -> f64 {
    let ideal = bounds::phase_rate(lambda, alpha, sigma);
    let mut prev = (0.0, d0);
    let mut worst = 0.0f64;
    for &(t, d) in ends {
        let (t0, d_start) = prev;
        let length = t - t0;
        let h = alpha * d_start / lambda * (1.0 - crate::sensor::ADVERSARY_MARGIN);
        let played = played_phase_rate(d_start, length, h, sigma);
        // Coordinates, not distances, are rounded: the target walks at
        // speed 1 from distance d0, so |Q(t)| <= d0 + t and |P| <= |Q| + D.
        let steps = (length / dt).round() + 1.0;
        let magnitude = d0 + t + d.max(d_start);
        let rounding = Tolerances::default().rounding(magnitude) * steps / length;
        worst = worst.max((ideal - played).max(0.0) + rounding);
        prev = (t, d);
    }
    worst
}

/// T2, T2-0.927, T2-slope and T2-3d; alpha None is alpha_max(lambda),
/// computed exactly.
pub(crate) fn t2_rows(
    scale: &Scale,
    base: &GameConfig,
    out: &mut Report,
    progress: &mut impl FnMut(&str),
) -> Result<(), ReproduceError> {
    for (id, dim, lambdas, trackers, alpha) in [
        ("T2", 2, &[2.0, 4.0, 8.0, 16.0][..], tracker::TRACKERS, None),
        (
            "T2-0.927",
            2,
            &[2.0, 4.0, 8.0][..],
            &["greedy"][..],
            Some(0.927),
        ),
        ("T2-3d", 3, &[2.0, 4.0, 8.0][..], &["greedy"][..], None),
    ] {
        for &tr in trackers {
            for &l in lambdas {
                let cfg = GameConfig {
                    sensor: Sensor::Relative { lambda: l },
                    horizon: scale.phase_horizon,
                    ..*base
                };
                let label = format!("{id}-phase-{tr}-lambda{l}");
                let (_, alpha, run) = phase_run(dim, &cfg, tr, alpha, &label)?;
                progress(&label);
                let claim = PhaseClaim {
                    lambda: l,
                    alpha,
                    d0: cfg.d0,
                    dt: cfg.dt,
                };
                let row = t2_row(id, dim, tr, claim, &run.trajectory.phase_ends);
                out.runs.push(run);
                out.rows.push(row);
            }
        }
        if id == "T2" {
            let slope = slope_row(
                "T2-slope",
                "slope of log(rate) on log(lambda), T2 greedy rows",
                &out.rows,
                |r| r.id == "T2" && r.tracker == "greedy",
            );
            out.rows.push(slope);
        }
    }
    Ok(())
}

/// T3: sigma = sigma*(lambda) against every target, up to capture
/// ([`T3_CAPTURE_RADIUS`]).
pub(crate) fn t3_rows(
    scale: &Scale,
    base: &GameConfig,
    out: &mut Report,
    progress: &mut impl FnMut(&str),
) -> Result<(), ReproduceError> {
    for &l in &[2.0, 4.0, 8.0] {
        let s = bounds::sigma_star(l);
        for target in ["tangent", "flee", "phase", "random-walk"] {
            let cfg = GameConfig {
                sensor: Sensor::Relative { lambda: l },
                sigma: s,
                horizon: scale.gain_horizon,
                capture_radius: T3_CAPTURE_RADIUS,
                ..*base
            };
            let label = format!("T3-{target}-greedy-lambda{l}");
            let (stats, run) = named_run(2, &cfg, "greedy", target, 2, label.clone())?;
            progress(&label);
            out.runs.push(run);
            out.rows.push(t3_row(target, l, s, cfg.d0, &stats));
        }
    }
    Ok(())
}

/// T4: sigma = sigma_low(lambda), alpha 0.68, every tracker. The scale is
/// the sigma = 1 per-phase rate at the same alpha.
pub(crate) fn t4_rows(
    scale: &Scale,
    base: &GameConfig,
    out: &mut Report,
    progress: &mut impl FnMut(&str),
) -> Result<(), ReproduceError> {
    let alpha = 0.68;
    for &l in &[2.0, 4.0, 8.0] {
        let s = bounds::sigma_low(l, alpha);
        for &tr in tracker::TRACKERS {
            let cfg = GameConfig {
                sensor: Sensor::Relative { lambda: l },
                sigma: s,
                horizon: scale.phase_horizon,
                ..*base
            };
            let label = format!("T4-phase-{tr}-lambda{l}");
            let (_, _, run) = phase_run(2, &cfg, tr, Some(alpha), &label)?;
            progress(&label);
            let row = t4_row(tr, l, s, alpha, &run.trajectory.phase_ends, base.d0);
            out.runs.push(run);
            out.rows.push(row);
        }
    }
    Ok(())
}

/// A T4 row: at sigma = sigma_low(lambda, alpha) (the row's `sigma`) the
/// phase target still keeps every phase from shrinking D.
pub(crate) fn t4_row(
    tracker: &str,
    lambda: f64,
    sigma: f64,
    alpha: f64,
    phase_ends: &[(f64, f64)],
    d0: f64,
) -> Row {
    let rates = crate::rules::phase_rates(Some((0.0, d0)), phase_ends).0;
    let shortest = super::phase_durations(phase_ends)
        .into_iter()
        .fold(f64::INFINITY, f64::min);
    Row {
        id: "T4",
        setting: format!(
            "plane, phase target alpha {alpha}, sigma = sigma_low(lambda): min over completed \
             phases of the per-phase rate; tolerance 1e-9 d0 per phase; scale: the sigma = 1 \
             per-phase rate at alpha {alpha}"
        ),
        tracker: tracker.into(),
        target: "phase".into(),
        lambda: Some(lambda),
        sigma,
        measured: rates.iter().copied().fold(f64::INFINITY, f64::min),
        bound: 0.0,
        tolerance: 1e-9 * d0 / shortest,
        kind: Kind::Lower,
        phases: Some(rates.len()),
        scale: bounds::phase_rate(lambda, alpha, 1.0),
    }
}

/// R: Rote's absolute error, phase target against greedy.
pub(crate) fn rote_row(
    scale: &Scale,
    base: &GameConfig,
    out: &mut Report,
    progress: &mut impl FnMut(&str),
) -> Result<(), ReproduceError> {
    let cfg = GameConfig {
        sensor: Sensor::Absolute { eps: 1.0 },
        horizon: scale.rote_horizon,
        record_every: 100,
        ..*base
    };
    let label = "R-phase-greedy-eps1".to_string();
    let o = run_game::<2>(&cfg, &mut tracker::Greedy, &mut Phase::<2>::new(None))?;
    progress(&label);
    let row = rote_row_of(&o.phase_ends, scale.rote_horizon);
    out.runs.push(record(label, &o));
    out.rows.push(row);
    Ok(())
}

/// The R row of a run of horizon `horizon` with these phase ends: the
/// slope of log D on log t over the phase ends with t >= T/100.
pub(crate) fn rote_row_of(phase_ends: &[(f64, f64)], horizon: f64) -> Row {
    let (ts, ds): (Vec<f64>, Vec<f64>) = phase_ends
        .iter()
        .filter(|(t, _)| *t >= horizon / 100.0)
        .copied()
        .unzip();
    Row {
        id: "R",
        setting: format!(
            "plane, absolute error eps = d0 = 1, T = {horizon}: slope of log D on log t over phase ends \
             with t >= T/100"
        ),
        tracker: "greedy".into(),
        target: "phase".into(),
        lambda: None,
        sigma: 1.0,
        measured: bounds::log_log_slope(&ts, &ds),
        bound: 1.0 / 3.0,
        tolerance: 0.03,
        kind: Kind::Approx,
        phases: None,
        scale: 1.0 / 3.0,
    }
}

pub(crate) fn phase_run(
    dim: usize,
    cfg: &GameConfig,
    tr: &str,
    alpha: Option<f64>,
    label: &str,
) -> Result<(Vec<f64>, f64, Run), ReproduceError> {
    if dim == 2 {
        let mut target = Phase::<2>::new(alpha);
        let o = run_game::<2>(cfg, &mut *tracker::<2>(tr)?, &mut target)?;
        Ok((
            o.phase_rates(cfg.d0),
            Target::<2>::alpha(&target).unwrap_or(0.0),
            record(label.into(), &o),
        ))
    } else {
        let mut target = Phase::<3>::new(alpha);
        let o = run_game::<3>(cfg, &mut *tracker::<3>(tr)?, &mut target)?;
        Ok((
            o.phase_rates(cfg.d0),
            Target::<3>::alpha(&target).unwrap_or(0.0),
            record(label.into(), &o),
        ))
    }
}

/// The golden angle, pi (3 - sqrt 5): the T2-3d-off phase target turns its
/// base by it each phase (no two phases' bases align).
pub const GOLDEN_ANGLE: f64 = 2.399_963_229_728_653;

/// Radians per unit time at which the T1-3d-off tangent target turns its
/// tangent point about the line PQ.
pub const TANGENT_TURN_RATE: f64 = 0.5;

/// The trackers of the off-plane rows: GreedyTrack and the two with
/// memory.
pub const OFF_PLANE_TRACKERS: [&str; 3] = ["greedy", "predictive", "averaging"];

/// The RMS distance of `points` from their best-fit plane (through their
/// mean, normal to the covariance's least eigenvector).
pub fn plane_spread(points: &[Vector<3>]) -> f64 {
    if points.is_empty() {
        return f64::NAN;
    }
    let n = points.len() as f64;
    let mean = points.iter().fold(Vector::<3>::zeros(), |s, p| s + p) / n;
    let cov = points.iter().fold(nalgebra::Matrix3::zeros(), |c, p| {
        let d = p - mean;
        c + d * d.transpose()
    }) / n;
    let eig = nalgebra::SymmetricEigen::new(cov);
    eig.eigenvalues
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min)
        .max(0.0)
        .sqrt()
}

/// T1-3d-off, T2-3d-off and T3d-spread: in R^3 against targets that turn
/// (the tangent point about PQ, the phase base about the axis), GreedyTrack
/// and the trackers with memory.
///
/// Two kinds of comparison are information lines, not rows: T1-3d-off for
/// the trackers with memory (T1's bound is GreedyTrack's theorem; the
/// turning tangent target drives predictive to about 5 times it and
/// averaging a few per cent over it), and T3d-spread of predictive's runs
/// (against it the phase target's drifts cancel and Q stays within 2-7 %
/// of D(T) of a plane; its tangent runs belong to information lines).
pub(crate) fn off_plane_rows(
    scale: &Scale,
    base: &GameConfig,
    out: &mut Report,
    progress: &mut impl FnMut(&str),
) -> Result<(), ReproduceError> {
    for &tr in &OFF_PLANE_TRACKERS {
        for &l in &[2.0, 4.0, 8.0] {
            // T1-3d-off.
            let cfg = GameConfig {
                sensor: Sensor::Relative { lambda: l },
                horizon: scale.off_plane_horizon,
                ..*base
            };
            let label = format!("T1-3d-off-tangent-{tr}-lambda{l}");
            let o = run_game::<3>(
                &cfg,
                &mut *tracker::<3>(tr)?,
                &mut crate::target::TurningTangent {
                    rate: TANGENT_TURN_RATE,
                },
            )?;
            progress(&label);
            let stats = RunStats::of(&o, l, 1.0, cfg.dt);
            let (rows, spreads) = if tr == "greedy" {
                (&mut out.rows, true)
            } else {
                (&mut out.information, tr != "predictive")
            };
            rows.push(Row {
                setting: format!(
                    "R^3, relative error, sigma 1, the tangent target turning its tangent point about PQ at \
                     {TANGENT_TURN_RATE} rad per unit time: max over t >= 10 dt of (D(t) - D(0))/t; \
                     tolerance as T1 (GreedyTrack's step slack summed)"
                ),
                tracker: tr.into(),
                ..t1_row("T1-3d-off", 3, "tangent", l, &stats)
            });
            let spread = spread_row(&o, tr, "tangent", l, &label);
            if spreads {
                out.rows.push(spread);
            } else {
                out.information.push(spread);
            }
            out.runs.push(record(label, &o));
            // T2-3d-off, over the same horizon.
            let label = format!("T2-3d-off-phase-{tr}-lambda{l}");
            let mut target = Phase::<3>::turning(None, GOLDEN_ANGLE);
            let o = run_game::<3>(&cfg, &mut *tracker::<3>(tr)?, &mut target)?;
            progress(&label);
            let alpha = Target::<3>::alpha(&target).unwrap_or(0.0);
            out.rows.push(Row {
                setting: format!(
                    "R^3, phase target (alpha {alpha:.6}) turning its base by the golden angle about the \
                     axis each phase, sigma 1: min over completed phases of the per-phase rate; tolerance \
                     as T2 (the phases as played)"
                ),
                ..t2_row(
                    "T2-3d-off",
                    3,
                    tr,
                    PhaseClaim {
                        lambda: l,
                        alpha,
                        d0: cfg.d0,
                        dt: cfg.dt,
                    },
                    &o.phase_ends,
                )
            });
            let spread = spread_row(&o, tr, "phase", l, &label);
            if tr == "predictive" {
                out.information.push(spread);
            } else {
                out.rows.push(spread);
            }
            out.runs.push(record(label, &o));
        }
    }
    Ok(())
}

/// The smallest spread a T3d-spread row accepts, in units of D(T).
pub const MIN_SPREAD: f64 = 0.05;

/// T3d-spread of one off-plane run: the RMS distance of Q's trajectory
/// from its best-fit plane over D(T).
pub(crate) fn spread_row(
    o: &Outcome<3>,
    tracker: &str,
    target: &str,
    lambda: f64,
    label: &str,
) -> Row {
    let qs: Vec<Vector<3>> = o.samples.iter().map(|s| s.q).collect();
    Row {
        id: "T3d-spread",
        setting: format!(
            "{label}: RMS distance of Q's trajectory from its best-fit plane, over D(T) (the run really \
             leaves the plane)"
        ),
        tracker: tracker.into(),
        target: target.into(),
        lambda: Some(lambda),
        sigma: 1.0,
        measured: plane_spread(&qs) / o.d_end(),
        bound: MIN_SPREAD,
        tolerance: 0.0,
        kind: Kind::Lower,
        phases: None,
        scale: MIN_SPREAD,
    }
}
