//! The paper's results, measured: the rows of `trackability reproduce`
//! (PAPER-NOTES.md, "Rows of reproduce"): the plane game (T1, T1-slope,
//! T2, T2-slope, T1-3d, T2-3d, T3, T4, R) and, among obstacles, T6 in a
//! pillar room, and T5, T5-spread, T6 (decoy comb, gadget tree), T7 on the
//! gadgets ([`gadget_rows`]) with the T6 and T7 slopes. Each row is
//! measured from the trajectory of its run, which [`Run`] keeps for
//! writing.

pub mod gadget_rows;
mod rows;

pub use rows::{Kind, Report, ReproduceError, Row, Run, Scale, ROW_IDS};

use crate::bounds;
use crate::sensor::{ReportPolicy, Sensor};
use crate::simulation::{play, GameConfig, Outcome, RuleViolation};
use crate::target::{Flee, Phase, RandomWalk, Tangent, Target};
use crate::tracker::{self, Tracker};
use crate::Vector;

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
    sigma * sigma * dt / (2.0 * lambda * lambda * (d_min - sigma * dt).max(sigma * dt))
}

fn tracker<const D: usize>(name: &str) -> Result<Box<dyn Tracker<D>>, ReproduceError> {
    Ok(tracker::by_name::<D>(
        name,
        &crate::strategy::TrackerParams::default(),
    )?)
}

fn named_target<const D: usize>(name: &str) -> Result<Box<dyn Target<D>>, ReproduceError> {
    target_by_name::<D>(name, None, 1).ok_or_else(|| ReproduceError::Unknown {
        what: "target",
        name: name.into(),
    })
}

/// The obstacle field of the T6 rows: a 60 x 60 room with a 4 x 4 grid of
/// square pillars of side 6.
pub fn pillar_room() -> trackability_geometry::Domain {
    use trackability_geometry::{Domain, Point};
    let sq = |x: f64, y: f64, s: f64| {
        vec![
            Point::new(x, y),
            Point::new(x + s, y),
            Point::new(x + s, y + s),
            Point::new(x, y + s),
        ]
    };
    let mut holes = Vec::new();
    for i in 0..4 {
        for j in 0..4 {
            holes.push(sq(
                9.0 + 12.0 * f64::from(i),
                9.0 + 12.0 * f64::from(j),
                6.0,
            ));
        }
    }
    Domain::new(sq(0.0, 0.0, 60.0), holes)
        .unwrap_or_else(|e| panic!("the pillar room is valid: {e}"))
}

/// T6: ModifiedGreedy among obstacles with geodesic error; the per-phase
/// rate is at most 2/(lambda + 1). Tolerance: a phase's end is seen at
/// step resolution, which adds at most one step of the target's motion:
/// dt over the shortest phase.
fn t6_rows(
    scale: &Scale,
    rows: &mut Vec<Row>,
    runs: &mut Vec<Run>,
    progress: &mut impl FnMut(&str),
) -> Result<(), ReproduceError> {
    use crate::obstacle::{
        self, GeodesicFlee, GeodesicWaypoints, ObstacleConfig, ObstacleSensor, World,
    };
    use trackability_geometry::Point;
    let world = World::new(std::sync::Arc::new(pillar_room()));
    let (p0, q0) = (Point::new(3.0, 30.0), Point::new(4.0, 30.0));
    for target in ["flee", "scripted"] {
        for &l in &[2.0, 4.0, 8.0] {
            let cfg = ObstacleConfig {
                sensor: ObstacleSensor::PathProportional { lambda: l },
                sigma: 1.0,
                horizon: scale.obstacle_horizon,
                dt: scale.dt.max(0.01),
                capture_radius: 1e-9,
                max_steps: crate::simulation::DEFAULT_MAX_STEPS,
                tolerances: Default::default(),
                record_every: 1,
            };
            let mut tg: Box<dyn obstacle::ObstacleTarget> = if target == "flee" {
                Box::new(GeodesicFlee { lambda: l })
            } else {
                let w = [
                    (30.0, 4.0),
                    (56.0, 4.0),
                    (56.0, 56.0),
                    (4.0, 56.0),
                    (4.0, 4.0),
                ];
                Box::new(GeodesicWaypoints::new(
                    w.iter().map(|&(x, y)| Point::new(x, y)).collect(),
                ))
            };
            let o = obstacle::play_obstacles(
                &world,
                &cfg,
                &mut obstacle::GeodesicModifiedGreedy::default(),
                &mut *tg,
                p0,
                q0,
            )?;
            let label = format!("T6-{target}-modified-greedy-lambda{l}");
            progress(&label);
            let starts = &o.tracker_phase_starts;
            let (rates, shortest) = obstacle::phase_rates(None, starts);
            runs.push(Run {
                label,
                trajectory: crate::trajectory::Trajectory::of_obstacles(
                    &o,
                    world.domain.clone(),
                    starts.clone(),
                ),
            });
            rows.push(Row {
                id: "T6",
                setting: "pillar room, geodesic error: max over ModifiedGreedy's phases of the per-phase rate".into(),
                tracker: "modified-greedy".into(),
                target: target.into(),
                lambda: Some(l),
                sigma: 1.0,
                measured: rates.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                bound: bounds::modified_greedy_rate(l),
                tolerance: cfg.dt / shortest,
                kind: Kind::Upper,
                phases: Some(rates.len()),
            });
        }
    }
    // These targets stay far below the bound (fleeing with reports ahead
    // gains almost nothing per phase): the T6-slope row is taken over the
    // decoy target, which attains it.
    Ok(())
}

/// Measures every row. `progress` is called after each run with its label.
///
/// # Errors
/// A broken rule in any run (which would be a bug: every strategy here
/// keeps the rules).
pub fn reproduce(scale: Scale, mut progress: impl FnMut(&str)) -> Result<Report, ReproduceError> {
    let mut rows = Vec::new();
    let mut runs = Vec::new();
    let dt = scale.dt;
    let base = GameConfig {
        dt,
        d0: 1.0,
        sigma: 1.0,
        ..GameConfig::default()
    };
    // T1 and T1-3d.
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
                    ..base
                };
                let label = format!("{id}-{target}-greedy-lambda{l}");
                let (rate, d_min, run) = if dim == 2 {
                    let o = run_game::<2>(
                        &cfg,
                        &mut *tracker::<2>("greedy")?,
                        &mut *named_target::<2>(target)?,
                    )?;
                    (o.max_rate, o.d_min, record(label.clone(), &o))
                } else {
                    let o = run_game::<3>(
                        &cfg,
                        &mut *tracker::<3>("greedy")?,
                        &mut *named_target::<3>(target)?,
                    )?;
                    (o.max_rate, o.d_min, record(label.clone(), &o))
                };
                progress(&label);
                runs.push(run);
                rows.push(Row {
                    id,
                    setting: format!(
                        "R^{dim}, relative error, sigma 1: max over t >= 10 dt of (D(t) - D(0))/t"
                    ),
                    tracker: "greedy".into(),
                    target: target.into(),
                    lambda: Some(l),
                    sigma: 1.0,
                    measured: rate,
                    bound: bounds::greedy_rate(l),
                    tolerance: greedy_slack_rate(l, 1.0, dt, d_min),
                    kind: Kind::Upper,
                    phases: None,
                });
            }
        }
        if dim == 2 {
            let slope = slope_row(
                "T1-slope",
                "slope of log(rate) on log(lambda), T1 tangent rows",
                &rows,
                |r| r.id == "T1" && r.target == "tangent",
            );
            rows.push(slope);
        }
    }
    // T2, T2-0.927 (the paper's alpha, feasible for lambda >= 1.0246) and
    // T2-3d; alpha None is alpha_max(lambda), computed exactly.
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
                    ..base
                };
                let label = format!("{id}-phase-{tr}-lambda{l}");
                let (rates, alpha, run) = phase_run(dim, &cfg, tr, alpha, &label)?;
                progress(&label);
                runs.push(run);
                let bound = bounds::phase_rate(l, alpha, 1.0);
                rows.push(Row {
                    id,
                    setting: format!("R^{dim}, phase target (alpha {alpha:.6}), sigma 1: min over completed phases of the per-phase rate"),
                    tracker: tr.into(),
                    target: "phase".into(),
                    lambda: Some(l),
                    sigma: 1.0,
                    measured: rates.iter().copied().fold(f64::INFINITY, f64::min),
                    bound,
                    tolerance: 0.01 * bound,
                    kind: Kind::Lower,
                    phases: Some(rates.len()),
                });
            }
        }
        if id == "T2" {
            let slope = slope_row(
                "T2-slope",
                "slope of log(rate) on log(lambda), T2 greedy rows",
                &rows,
                |r| r.id == "T2" && r.tracker == "greedy",
            );
            rows.push(slope);
        }
    }
    // T3: sigma = sigma*(lambda) against every target.
    for &l in &[2.0, 4.0, 8.0] {
        let s = bounds::sigma_star(l);
        for target in ["tangent", "flee", "phase", "random-walk"] {
            let cfg = GameConfig {
                sensor: Sensor::Relative { lambda: l },
                sigma: s,
                horizon: scale.rate_horizon,
                ..base
            };
            let label = format!("T3-{target}-greedy-lambda{l}");
            let mut tgt =
                target_by_name::<2>(target, None, 2).ok_or_else(|| ReproduceError::Unknown {
                    what: "target",
                    name: target.to_string(),
                })?;
            let o = run_game::<2>(&cfg, &mut tracker::Greedy, &mut *tgt)?;
            progress(&label);
            runs.push(record(label, &o));
            rows.push(Row {
                id: "T3",
                setting: "plane, sigma = sigma*(lambda): max over t of D(t) - D(0)".into(),
                tracker: "greedy".into(),
                target: target.into(),
                lambda: Some(l),
                sigma: s,
                measured: o.max_gain,
                bound: 0.0,
                tolerance: scale.rate_horizon * greedy_slack_rate(l, s, dt, o.d_min),
                kind: Kind::Upper,
                phases: None,
            });
        }
    }
    // T4: sigma = sigma_low(lambda), alpha 0.68, every tracker.
    for &l in &[2.0, 4.0, 8.0] {
        let s = bounds::sigma_low(l, 0.68);
        for &tr in tracker::TRACKERS {
            let cfg = GameConfig {
                sensor: Sensor::Relative { lambda: l },
                sigma: s,
                horizon: scale.phase_horizon,
                ..base
            };
            let label = format!("T4-phase-{tr}-lambda{l}");
            let (rates, _, run) = phase_run(2, &cfg, tr, Some(0.68), &label)?;
            progress(&label);
            let shortest = phase_durations(&run.trajectory.phase_ends)
                .into_iter()
                .fold(f64::INFINITY, f64::min);
            runs.push(run);
            rows.push(Row {
                id: "T4",
                setting: "plane, phase target alpha 0.68, sigma = sigma_low(lambda): min over completed phases of the per-phase rate".into(),
                tracker: tr.into(),
                target: "phase".into(),
                lambda: Some(l),
                sigma: s,
                measured: rates.iter().copied().fold(f64::INFINITY, f64::min),
                bound: 0.0,
                tolerance: 1e-9 * base.d0 / shortest,
                kind: Kind::Lower,
                phases: Some(rates.len()),
            });
        }
    }
    // R: Rote's absolute error.
    {
        let cfg = GameConfig {
            sensor: Sensor::Absolute { eps: 1.0 },
            horizon: scale.rote_horizon,
            record_every: 100,
            ..base
        };
        let label = "R-phase-greedy-eps1".to_string();
        let o = run_game::<2>(&cfg, &mut tracker::Greedy, &mut Phase::<2>::new(None))?;
        progress(&label);
        let (ts, ds): (Vec<f64>, Vec<f64>) = o
            .phase_ends
            .iter()
            .filter(|(t, _)| *t >= scale.rote_horizon / 100.0)
            .copied()
            .unzip();
        runs.push(record(label, &o));
        rows.push(Row {
            id: "R",
            setting: format!("plane, absolute error eps = d0 = 1, T = {}: slope of log D on log t over phase ends with t >= T/100", scale.rote_horizon),
            tracker: "greedy".into(),
            target: "phase".into(),
            lambda: None,
            sigma: 1.0,
            measured: bounds::log_log_slope(&ts, &ds),
            bound: 1.0 / 3.0,
            tolerance: 0.03,
            kind: Kind::Approx,
            phases: None,
        });
    }
    gadget_rows::t5_rows(&scale, &mut rows, &mut runs, &mut progress)?;
    t6_rows(&scale, &mut rows, &mut runs, &mut progress)?;
    gadget_rows::t6_decoy_rows(&scale, &mut rows, &mut runs, &mut progress)?;
    gadget_rows::t7_rows(&scale, &mut rows, &mut runs, &mut progress)?;
    rows.push(slope_row(
        "T6-slope",
        "the T6 rows against the decoy target (the bound's worst case): slope of log(rate) on log(lambda)",
        &rows,
        |r| r.id == "T6" && r.target == "decoy",
    ));
    rows.push(slope_row(
        "T7-slope",
        "the T7 modified-greedy rows: slope of log(rate) on log(lambda)",
        &rows,
        |r| r.id == "T7" && r.tracker == "modified-greedy",
    ));
    // Keep table order.
    let order = ROW_IDS;
    rows.sort_by_key(|r| order.iter().position(|o| *o == r.id).unwrap_or(order.len()));
    Ok(Report { rows, runs })
}

/// The slope row over the rows `pick` selects: the least-squares slope of
/// log(measured) on log(lambda) against the same slope of their bounds.
fn slope_row(id: &'static str, setting: &str, rows: &[Row], pick: impl Fn(&Row) -> bool) -> Row {
    let chosen: Vec<&Row> = rows.iter().filter(|r| pick(r)).collect();
    let ls: Vec<f64> = chosen.iter().map(|r| r.lambda.unwrap_or(1.0)).collect();
    let ms: Vec<f64> = chosen.iter().map(|r| r.measured).collect();
    let bs: Vec<f64> = chosen.iter().map(|r| r.bound).collect();
    Row {
        id,
        setting: setting.into(),
        tracker: chosen.first().map_or(String::new(), |r| r.tracker.clone()),
        target: chosen.first().map_or(String::new(), |r| r.target.clone()),
        lambda: None,
        sigma: 1.0,
        measured: bounds::log_log_slope(&ls, &ms),
        bound: bounds::log_log_slope(&ls, &bs),
        tolerance: 0.1,
        kind: Kind::Approx,
        phases: None,
    }
}

fn phase_durations(ends: &[(f64, f64)]) -> Vec<f64> {
    let mut prev = 0.0;
    ends.iter()
        .map(|&(t, _)| {
            let d = t - prev;
            prev = t;
            d
        })
        .collect()
}

fn phase_run(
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
