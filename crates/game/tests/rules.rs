//! The simulator's rule checks, the adversary's branch choice against a
//! tracker defined only here, determinism, and the paper's results in their
//! quick form (every row of `reproduce --quick` holds).
// Test helpers unwrap: a failure there is a failed test.
#![allow(clippy::unwrap_used)]

use trackability_game::reproduce::{reproduce, run_game, Scale};
use trackability_game::sensor::ReportPolicy;
use trackability_game::sensor::Sensor;
use trackability_game::simulation::{GameConfig, RuleViolation};
use trackability_game::target::{Context, Flee, Phase, Tangent, Target, TargetAction};
use trackability_game::tracker::{Greedy, Tracker, TrackerView};
use trackability_game::{bounds, Vector};

fn cfg(lambda: f64) -> GameConfig {
    GameConfig {
        sensor: Sensor::Relative { lambda },
        horizon: 5.0,
        ..GameConfig::default()
    }
}

/// Reports a point just outside the allowed error from step 37 on.
struct Tampering;

impl Target<2> for Tampering {
    fn name(&self) -> &'static str {
        "tampering"
    }
    fn act(&mut self, ctx: &Context<2>, _t: &dyn Tracker<2>) -> TargetAction<2> {
        let d = (ctx.q - ctx.p).norm();
        let off = if ctx.t >= 0.365 {
            ctx.sensor.radius(d) * 1.000001
        } else {
            0.0
        };
        TargetAction {
            report: ctx.q + Vector::<2>::new(0.0, off),
            next: ctx.q,
            phase_end: false,
        }
    }
}

#[test]
fn a_tampered_report_is_caught_with_its_step() {
    let e = run_game::<2>(&cfg(2.0), &mut Greedy, &mut Tampering).unwrap_err();
    assert!(
        matches!(e, RuleViolation::SensorBound { step: 37, .. }),
        "{e}"
    );
    assert!(
        e.to_string()
            .starts_with("step 37 (t = 0.37): the report is"),
        "{e}"
    );
}

/// Moves 1.5 times its speed limit.
#[derive(Clone)]
struct Cheater;

impl Tracker<2> for Cheater {
    fn name(&self) -> &'static str {
        "cheater"
    }
    fn step(&mut self, v: &TrackerView<'_, 2>) -> Vector<2> {
        v.p + (v.observed - v.p).normalize() * (1.5 * v.sigma * v.dt)
    }
    fn box_clone(&self) -> Box<dyn Tracker<2>> {
        Box::new(self.clone())
    }
}

struct Sprinter;

impl Target<2> for Sprinter {
    fn name(&self) -> &'static str {
        "sprinter"
    }
    fn act(&mut self, ctx: &Context<2>, _t: &dyn Tracker<2>) -> TargetAction<2> {
        TargetAction {
            report: ctx.q,
            next: ctx.q + Vector::<2>::new(2.0 * ctx.dt, 0.0),
            phase_end: false,
        }
    }
}

#[test]
fn speed_limits_are_enforced() {
    let e = run_game::<2>(&cfg(2.0), &mut Cheater, &mut Tangent).unwrap_err();
    assert!(
        matches!(e, RuleViolation::TrackerSpeed { step: 0, .. }),
        "{e}"
    );
    let e = run_game::<2>(&cfg(2.0), &mut Greedy, &mut Sprinter).unwrap_err();
    assert!(
        matches!(e, RuleViolation::TargetSpeed { step: 0, .. }),
        "{e}"
    );
}

/// A tracker known only to this test: it drifts sideways (+y) while
/// following. The phase target, forward-simulating it, must go to -y.
#[derive(Clone)]
struct Drifter;

impl Tracker<2> for Drifter {
    fn name(&self) -> &'static str {
        "drifter"
    }
    fn step(&mut self, v: &TrackerView<'_, 2>) -> Vector<2> {
        let dir = ((v.observed - v.p).normalize() + Vector::<2>::new(0.0, 0.5)).normalize();
        v.p + dir * (v.sigma * v.dt)
    }
    fn box_clone(&self) -> Box<dyn Tracker<2>> {
        Box::new(self.clone())
    }
}

#[test]
fn phase_target_fools_a_tracker_it_has_never_seen() {
    let c = GameConfig {
        horizon: 2.0,
        ..cfg(4.0)
    };
    let o = run_game::<2>(&c, &mut Drifter, &mut Phase::<2>::new(None)).unwrap();
    let end = o.samples.last().unwrap();
    assert!(end.p.y > 0.0, "the drifter drifts up");
    assert!(
        end.q.y < 0.0,
        "the target went to the other side: {:?}",
        end.q
    );
    let rate = o.phase_rates(1.0)[0];
    assert!(
        rate >= bounds::phase_rate(4.0, bounds::alpha_max(4.0, 1.0), 1.0),
        "{rate}"
    );
}

#[test]
fn same_configuration_and_seed_give_identical_games() {
    let c = GameConfig {
        horizon: 3.0,
        ..cfg(3.0)
    };
    let a = run_game::<2>(&c, &mut Greedy, &mut Flee::new(ReportPolicy::Uniform, 7)).unwrap();
    let b = run_game::<2>(&c, &mut Greedy, &mut Flee::new(ReportPolicy::Uniform, 7)).unwrap();
    assert_eq!(a.samples, b.samples);
    let c2 = run_game::<2>(&c, &mut Greedy, &mut Flee::new(ReportPolicy::Uniform, 8)).unwrap();
    assert_ne!(a.samples, c2.samples);
}

#[test]
fn tangent_adversary_is_within_two_percent_of_greedys_bound() {
    for l in [1.5, 2.0, 4.0, 8.0, 16.0] {
        let c = GameConfig {
            horizon: 20.0,
            ..cfg(l)
        };
        let o = run_game::<2>(&c, &mut Greedy, &mut Tangent).unwrap();
        let b = bounds::greedy_rate(l);
        assert!(
            (o.max_rate - b).abs() <= 0.02 * b,
            "lambda {l}: {} vs {b}",
            o.max_rate
        );
    }
}

#[test]
fn bad_parameters_are_rejected() {
    let bad = [
        GameConfig {
            sensor: Sensor::Relative { lambda: 0.5 },
            ..GameConfig::default()
        },
        GameConfig {
            sensor: Sensor::Relative { lambda: f64::NAN },
            ..GameConfig::default()
        },
        GameConfig {
            sensor: Sensor::Absolute { eps: 0.0 },
            ..GameConfig::default()
        },
        GameConfig {
            sigma: 0.0,
            ..GameConfig::default()
        },
        GameConfig {
            sigma: -1.0,
            ..GameConfig::default()
        },
        GameConfig {
            dt: 0.0,
            ..GameConfig::default()
        },
        GameConfig {
            dt: 1000.0,
            ..GameConfig::default()
        },
        GameConfig {
            d0: -1.0,
            ..GameConfig::default()
        },
    ];
    for c in bad {
        assert!(c.validate().is_err(), "{c:?}");
    }
    assert!(GameConfig::default().validate().is_ok());
}

#[test]
fn every_row_of_the_quick_reproduce_holds() {
    let report = reproduce(Scale::quick(), |_| {}).unwrap();
    let ids: Vec<&str> = report.rows.iter().map(|r| r.id).collect();
    for id in trackability_game::reproduce::ROW_IDS {
        assert!(ids.contains(id), "row {id} missing");
    }
    let failing: Vec<String> = report
        .rows
        .iter()
        .filter(|r| !r.holds())
        .map(|r| format!("{:?}", r))
        .collect();
    assert!(failing.is_empty(), "{}", failing.join("\n"));
}

#[test]
fn t4_phase_target_holds_its_distance_against_faster_trackers() {
    // lambda in {2, 4, 8}, sigma in {1, (1 + sigma_low)/2, sigma_low}, alpha 0.68, every tracker.
    for l in [2.0, 4.0, 8.0] {
        let low = bounds::sigma_low(l, 0.68);
        for s in [1.0, (1.0 + low) / 2.0, low] {
            for name in trackability_game::tracker::TRACKERS {
                let c = GameConfig {
                    sigma: s,
                    horizon: 12.0,
                    ..cfg(l)
                };
                let mut tr =
                    trackability_game::tracker::by_name::<2>(name, &Default::default()).unwrap();
                let o = run_game::<2>(&c, &mut *tr, &mut Phase::<2>::new(Some(0.68))).unwrap();
                assert!(!o.phase_ends.is_empty());
                for &(t, d) in &o.phase_ends {
                    assert!(d >= 1.0 - 1e-9, "lambda {l} sigma {s} {name}: D({t}) = {d}");
                }
            }
        }
    }
}

#[test]
fn perpendicular_reports_stay_inside_the_bound() {
    let c = GameConfig {
        horizon: 5.0,
        ..cfg(3.0)
    };
    let o = run_game::<2>(
        &c,
        &mut Greedy,
        &mut Flee::new(ReportPolicy::Perpendicular, 0),
    )
    .unwrap();
    assert_eq!(o.steps_checked, 500);
    assert!(
        o.max_rate
            <= bounds::greedy_rate(3.0)
                + trackability_game::reproduce::greedy_slack_rate(3.0, 1.0, 0.01, o.d_min)
    );
}

/// The full-length reproduce (as `trackability reproduce`): every row
/// holds, it prints the same rows as `--quick` (same ids, trackers,
/// targets and lambdas, in the same order), and its T7 rows are taken over
/// at least six phases for every tracker at lambda 2, 4 and 8. Run with `cargo test --release
/// -- --ignored` (.ci/run does).
#[test]
#[ignore]
fn every_row_of_the_full_reproduce_holds() {
    let (mut full_calls, mut quick_calls) = (0, 0);
    let report = reproduce(Scale::full(), |_| full_calls += 1).unwrap();
    let quick = reproduce(Scale::quick(), |_| quick_calls += 1).unwrap();
    // Progress bars count on the plan.
    use trackability_game::reproduce::PLANNED_RUNS;
    assert_eq!((full_calls, quick_calls), (PLANNED_RUNS, PLANNED_RUNS));
    assert_eq!(
        (report.runs.len(), quick.runs.len()),
        (PLANNED_RUNS, PLANNED_RUNS)
    );
    let key = |r: &trackability_game::reproduce::Row| {
        (
            r.id,
            r.tracker.clone(),
            r.target.clone(),
            r.lambda.map(f64::to_bits),
        )
    };
    let full_rows: Vec<_> = report.rows.iter().map(key).collect();
    let quick_rows: Vec<_> = quick.rows.iter().map(key).collect();
    assert_eq!(
        full_rows, quick_rows,
        "--quick and the full run print different rows"
    );
    let failing: Vec<String> = report
        .rows
        .iter()
        .filter(|r| !r.holds())
        .map(|r| format!("{:?}", r))
        .collect();
    assert!(failing.is_empty(), "{}", failing.join("\n"));
    let t7: Vec<_> = report.rows.iter().filter(|r| r.id == "T7").collect();
    assert_eq!(
        t7.len(),
        3 * trackability_game::obstacle::OBSTACLE_TRACKER_NAMES.len()
    );
    for r in t7 {
        assert!(r.phases >= Some(6), "{r:?}");
    }
}

/// Trackers are built from a name plus parameters; a parameter the tracker
/// does not take is refused, not ignored.
#[test]
fn trackers_take_their_parameters_and_refuse_others() {
    use trackability_game::strategy::{TrackerError, TrackerParams};
    let env = trackability_game::obstacle::TrackerEnv {
        lambda: 2.0,
        knowledge: None,
    };
    let window = TrackerParams {
        window: Some(3),
        ..TrackerParams::default()
    };
    assert!(trackability_game::tracker::by_name::<2>("averaging", &window).is_ok());
    assert!(matches!(
        trackability_game::tracker::by_name::<2>("greedy", &window),
        Err(TrackerError::Parameter {
            parameter: "window",
            ..
        })
    ));
    assert!(matches!(
        trackability_game::obstacle::tracker_by_name("nope", &TrackerParams::default(), &env),
        Err(TrackerError::Unknown { .. })
    ));
    // delayed-greedy's default wait comes from a tree or trap fixture:
    // elsewhere it needs --wait, a typed refusal.
    assert!(matches!(
        trackability_game::obstacle::tracker_by_name(
            "delayed-greedy",
            &TrackerParams::default(),
            &env
        ),
        Err(TrackerError::NeedsKnowledge {
            tracker: "delayed-greedy",
            ..
        })
    ));
    let wait = TrackerParams {
        wait: Some(1.5),
        ..TrackerParams::default()
    };
    assert!(trackability_game::obstacle::tracker_by_name("delayed-greedy", &wait, &env).is_ok());
    let knowledge = trackability_game::obstacle::Knowledge {
        d0: 1.0,
        ..Default::default()
    };
    let told = trackability_game::obstacle::TrackerEnv {
        lambda: 2.0,
        knowledge: Some(&knowledge),
    };
    assert!(trackability_game::obstacle::tracker_by_name(
        "delayed-greedy",
        &TrackerParams::default(),
        &told
    )
    .is_ok());
}

/// Each step a tracker sees the time, the step, its speed and lambda.
#[test]
fn a_tracker_sees_the_time_and_lambda() {
    /// (t, lambda) of every step seen.
    type Seen = std::sync::Arc<std::sync::Mutex<Vec<(f64, Option<f64>)>>>;
    #[derive(Clone, Default)]
    struct Recorder(Seen);
    impl Tracker<2> for Recorder {
        fn name(&self) -> &'static str {
            "recorder"
        }
        fn step(&mut self, v: &TrackerView<'_, 2>) -> Vector<2> {
            if let Ok(mut seen) = self.0.lock() {
                seen.push((v.t, v.lambda));
            }
            *v.p
        }
        fn box_clone(&self) -> Box<dyn Tracker<2>> {
            Box::new(self.clone())
        }
    }
    let rec = Recorder::default();
    let cfg = GameConfig {
        sensor: Sensor::Relative { lambda: 3.0 },
        horizon: 0.05,
        ..GameConfig::default()
    };
    run_game::<2>(&cfg, &mut rec.clone(), &mut Tangent).unwrap();
    let seen = rec.0.lock().unwrap().clone();
    assert_eq!(seen.len(), 5);
    assert!((seen[4].0 - 0.04).abs() < 1e-12 && seen[4].1 == Some(3.0));
}

/// T1-3d and T2-3d are GreedyTrack's consistency rows: in R^3 it plays in
/// the plane of P, Q and the report, so its runs equal the 2D ones to
/// rounding (1e-12 relative).
#[test]
fn greedy_in_three_dimensions_equals_its_planar_run() {
    let c = GameConfig {
        sensor: Sensor::Relative { lambda: 2.0 },
        horizon: 8.0,
        ..GameConfig::default()
    };
    let a = run_game::<2>(&c, &mut Greedy, &mut Tangent).unwrap();
    let b = run_game::<3>(&c, &mut Greedy, &mut Tangent).unwrap();
    assert!((a.max_rate - b.max_rate).abs() <= 1e-12 * a.max_rate.abs());
    let a = run_game::<2>(&c, &mut Greedy, &mut Phase::<2>::new(None)).unwrap();
    let b = run_game::<3>(&c, &mut Greedy, &mut Phase::<3>::new(None)).unwrap();
    let (ra, rb) = (a.phase_rates(1.0), b.phase_rates(1.0));
    assert_eq!(ra.len(), rb.len());
    assert!(!ra.is_empty());
    for (x, y) in ra.iter().zip(&rb) {
        assert!((x - y).abs() <= 1e-12 * x.abs(), "{x} vs {y}");
    }
}
