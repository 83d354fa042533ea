//! The paper's results, measured: the rows of `trackability reproduce`
//! (PAPER-NOTES.md, "Rows of reproduce"): the plane game ([`plane_rows`]:
//! T1, T1-slope, T2, T2-0.927, T2-slope, T1-3d, T2-3d, T1-3d-off,
//! T2-3d-off, T3d-spread, T3, T4, R; [`speed_rows`]: T8, T8-paper) and,
//! among obstacles, T6 in a pillar room (information), and T5, T5-tight,
//! T5-spread, T6 (decoy comb, gadget tree), T7 and T7-invariant on the
//! gadgets ([`gadget_rows`]) with the T6 and T7 slopes. Each row is
//! measured from the trajectory of its run, which [`Run`] keeps for
//! writing; comparisons with no theorem to fail are
//! [`Report::information`] lines.

#[cfg(test)]
mod broken;
pub mod gadget_rows;
pub mod plane_rows;
mod rows;
pub mod speed_rows;

pub use plane_rows::{
    greedy_run_slack, greedy_slack_rate, greedy_step_slack, run_game, target_by_name,
    T3_CAPTURE_RADIUS,
};
pub use rows::{Kind, Report, ReproduceError, Row, Run, Scale, ROW_IDS, TOLERANCE_SHARE};

use crate::bounds;
use crate::simulation::GameConfig;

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
/// These targets stay far below the bound (fleeing with reports ahead
/// gains almost nothing per phase: 1-4 % of it), so they are information
/// lines; the T6 rows are the decoy's and the gadget target's.
fn t6_rows(
    scale: &Scale,
    out: &mut Report,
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
            out.runs.push(Run {
                label,
                trajectory: crate::trajectory::Trajectory::of_obstacles(
                    &o,
                    world.domain.clone(),
                    starts.clone(),
                ),
            });
            out.information.push(gadget_rows::t6_row(
                "pillar room",
                target,
                l,
                starts,
                cfg.dt,
            ));
        }
    }
    Ok(())
}

/// How many runs [`reproduce`] plays (and calls `progress` for), in the
/// quick and the full run alike: for progress bars with a total. A test
/// checks it against both runs.
pub const PLANNED_RUNS: usize = 163;

/// Measures every row. `progress` is called after each run with its label
/// ([`PLANNED_RUNS`] times).
///
/// # Errors
/// A broken rule in any run (which would be a bug: every strategy here
/// keeps the rules).
pub fn reproduce(scale: Scale, mut progress: impl FnMut(&str)) -> Result<Report, ReproduceError> {
    let mut out = Report {
        rows: Vec::new(),
        information: Vec::new(),
        runs: Vec::new(),
    };
    let base = GameConfig {
        dt: scale.dt,
        d0: 1.0,
        sigma: 1.0,
        ..GameConfig::default()
    };
    plane_rows::t1_rows(&scale, &base, &mut out, &mut progress)?;
    plane_rows::t2_rows(&scale, &base, &mut out, &mut progress)?;
    plane_rows::off_plane_rows(&scale, &base, &mut out, &mut progress)?;
    plane_rows::t3_rows(&scale, &base, &mut out, &mut progress)?;
    plane_rows::t4_rows(&scale, &base, &mut out, &mut progress)?;
    speed_rows::t8_rows(&mut out, &mut progress)?;
    plane_rows::rote_row(&scale, &base, &mut out, &mut progress)?;
    gadget_rows::t5_rows(&scale, &mut out, &mut progress)?;
    t6_rows(&scale, &mut out, &mut progress)?;
    gadget_rows::t6_decoy_rows(&scale, &mut out, &mut progress)?;
    gadget_rows::t7_rows(&scale, &mut out, &mut progress)?;
    gadget_rows::t7_tight_rows(&scale, &mut out, &mut progress)?;
    out.rows.push(slope_row(
        "T6-slope",
        "the T6 rows against the decoy target (the bound's worst case): slope of log(rate) on log(lambda)",
        &out.rows,
        |r| r.id == "T6" && r.target == "decoy",
    ));
    out.rows.push(slope_row(
        "T7-slope",
        "per lambda the smallest T7 rate over the trackers: slope of log(rate) on log(lambda)",
        &t7_minima(&out.rows),
        |_| true,
    ));
    // Keep table order.
    let order = ROW_IDS;
    out.rows
        .sort_by_key(|r| order.iter().position(|o| *o == r.id).unwrap_or(order.len()));
    Ok(out)
}

/// Per lambda, the T7 row with the smallest measured rate (the T7-slope's
/// points: the worst case over the trackers).
fn t7_minima(rows: &[Row]) -> Vec<Row> {
    let mut best: Vec<Row> = Vec::new();
    for r in rows.iter().filter(|r| r.id == "T7") {
        match best.iter_mut().find(|b| b.lambda == r.lambda) {
            Some(b) if r.measured < b.measured => *b = r.clone(),
            Some(_) => {}
            None => best.push(r.clone()),
        }
    }
    best
}

/// Share of the bound's slope a slope row may differ by (PAPER-NOTES: 5 %).
pub const SLOPE_SHARE: f64 = 0.05;

/// The slope row over the rows `pick` selects: the least-squares slope of
/// log(measured) on log(lambda) against the same slope of their bounds.
pub(crate) fn slope_row(
    id: &'static str,
    setting: &str,
    rows: &[Row],
    pick: impl Fn(&Row) -> bool,
) -> Row {
    let chosen: Vec<&Row> = rows.iter().filter(|r| pick(r)).collect();
    let ls: Vec<f64> = chosen.iter().map(|r| r.lambda.unwrap_or(1.0)).collect();
    let ms: Vec<f64> = chosen.iter().map(|r| r.measured).collect();
    let bs: Vec<f64> = chosen.iter().map(|r| r.bound).collect();
    let bound = bounds::log_log_slope(&ls, &bs);
    Row {
        id,
        setting: format!("{setting}; tolerance {SLOPE_SHARE} of the bound's slope"),
        tracker: chosen.first().map_or(String::new(), |r| r.tracker.clone()),
        target: chosen.first().map_or(String::new(), |r| r.target.clone()),
        lambda: None,
        sigma: 1.0,
        measured: bounds::log_log_slope(&ls, &ms),
        bound,
        tolerance: SLOPE_SHARE * bound.abs(),
        kind: Kind::Approx,
        phases: None,
        scale: bound,
    }
}

pub(crate) fn phase_durations(ends: &[(f64, f64)]) -> Vec<f64> {
    let mut prev = 0.0;
    ends.iter()
        .map(|&(t, _)| {
            let d = t - prev;
            prev = t;
            d
        })
        .collect()
}
