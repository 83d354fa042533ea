//! Every row kind able to fail: each test plays a deliberately broken
//! variant that reaches the row's own builder (a sensor looser than the
//! row's lambda, a tracker faster or slower than the row's sigma, a trap
//! chain that does not guarantee the bound the row states, a run that
//! stays in a plane, a perturbed slope) and checks that the row fails.
// Test helpers unwrap: a failure there is a failed test.
#![allow(clippy::unwrap_used)]

use super::gadget_rows::{
    play_branch_at, play_decoy, t5_row, t5_spread_row, t5_tight_row, t6_row, t7_rows_of,
    t7_tight_row_of,
};
use super::plane_rows::{
    rote_row_of, run_game, spread_row, t1_row, t2_row, t3_row, t4_row, PhaseClaim, RunStats,
};
use super::slope_row;
use super::speed_rows::t8_rows_of;
use crate::bounds;
use crate::obstacle::ObstacleSensor;
use crate::sensor::Sensor;
use crate::simulation::GameConfig;
use crate::target::{Phase, Tangent, Target};
use crate::tracker::Greedy;
use std::sync::Arc;

fn cfg(lambda: f64, sigma: f64, horizon: f64) -> GameConfig {
    GameConfig {
        sensor: Sensor::Relative { lambda },
        sigma,
        horizon,
        dt: 0.01,
        ..GameConfig::default()
    }
}

#[test]
fn t1_fails_when_the_sensor_errs_more_than_its_lambda() {
    let o = run_game::<2>(&cfg(1.5, 1.0, 10.0), &mut Greedy, &mut Tangent).unwrap();
    // The same run, honestly labelled, holds.
    assert!(t1_row("T1", 2, "tangent", 1.5, &RunStats::of(&o, 1.5, 1.0, 0.01)).holds());
    let row = t1_row("T1", 2, "tangent", 4.0, &RunStats::of(&o, 4.0, 1.0, 0.01));
    assert!(!row.holds(), "{row:?}");
}

#[test]
fn t2_fails_against_a_tracker_faster_than_sigma_one() {
    let (lambda, alpha) = (2.0, bounds::alpha_max(2.0, 1.0));
    let claim = PhaseClaim {
        lambda,
        alpha,
        d0: 1.0,
        dt: 0.01,
    };
    let mut honest = Phase::<2>::new(Some(alpha));
    let o = run_game::<2>(&cfg(lambda, 1.0, 12.0), &mut Greedy, &mut honest).unwrap();
    assert!(t2_row("T2", 2, "greedy", claim, &o.phase_ends).holds());
    let mut target = Phase::<2>::new(Some(alpha));
    let o = run_game::<2>(&cfg(lambda, 1.2, 12.0), &mut Greedy, &mut target).unwrap();
    assert_eq!(Target::<2>::alpha(&target), Some(alpha));
    let row = t2_row("T2", 2, "greedy", claim, &o.phase_ends);
    assert!(!row.holds(), "{row:?}");
}

#[test]
fn t3_fails_against_a_tracker_slower_than_sigma_star() {
    let lambda = 2.0;
    let star = bounds::sigma_star(lambda);
    let o = run_game::<2>(&cfg(lambda, 1.0, 10.0), &mut Greedy, &mut Tangent).unwrap();
    let row = t3_row(
        "tangent",
        lambda,
        star,
        1.0,
        &RunStats::of(&o, lambda, star, 0.01),
    );
    assert!(!row.holds(), "{row:?}");
}

#[test]
fn t3d_spread_fails_for_a_run_that_stays_in_a_plane() {
    let o = run_game::<3>(&cfg(2.0, 1.0, 10.0), &mut Greedy, &mut Tangent).unwrap();
    let row = spread_row(&o, "greedy", "tangent", 2.0, "planar");
    assert!(!row.holds(), "{row:?}");
}

#[test]
fn a_slope_row_fails_when_the_rates_do_not_follow_the_bound() {
    let rows: Vec<super::Row> = [2.0f64, 4.0, 8.0]
        .iter()
        .map(|&l| {
            let bound = bounds::greedy_rate(l);
            let stats_row = super::Row {
                measured: bound * l.powf(0.3),
                ..t1_row(
                    "T1",
                    2,
                    "tangent",
                    l,
                    &RunStats::of(&empty_run(), l, 1.0, 0.01),
                )
            };
            super::Row { bound, ..stats_row }
        })
        .collect();
    let honest: Vec<super::Row> = rows
        .iter()
        .map(|r| super::Row {
            measured: r.bound,
            ..r.clone()
        })
        .collect();
    assert!(slope_row("T1-slope", "test", &honest, |_| true).holds());
    let row = slope_row("T1-slope", "test", &rows, |_| true);
    assert!(!row.holds(), "{row:?}");
}

/// A game of no steps (for rows whose measurement a test sets).
fn empty_run() -> crate::simulation::Outcome<2> {
    run_game::<2>(&cfg(2.0, 1.0, 0.01), &mut Greedy, &mut Tangent).unwrap()
}

#[test]
fn t5_fails_on_a_chain_that_does_not_guarantee_its_rate() {
    // Traps growing by 1.5 guarantee 1/3, not the 1/2 the row states.
    let chain = trackability_gadgets::UTrap::new(1.0, 2.0)
        .with_traps(3)
        .with_growth(1.5)
        .build()
        .unwrap();
    let tree = Arc::new(chain.tree.clone());
    let (o, _) = play_branch_at(
        &tree,
        ObstacleSensor::Euclidean { lambda: 2.0 },
        "junction-wait",
        true,
        4e-3,
        1.0,
    )
    .unwrap();
    let row = t5_row(&chain, &o, "junction-wait", 2.0);
    assert!(!row.holds(), "{row:?}");
    // Junction-wait attains the chain's own 1/3, not the row's 1/2.
    let row = t5_tight_row(&tree, &o.target_phase_ends, row.measured, 2.0);
    assert!(!row.holds(), "{row:?}");
}

#[test]
fn t5_spread_fails_when_the_rate_depends_on_lambda() {
    assert!(t5_spread_row("greedy", &[0.5, 0.55, 0.6]).holds());
    let row = t5_spread_row("greedy", &[0.5, 0.6, 0.9]);
    assert!(!row.holds(), "{row:?}");
}

/// A faster tracker cannot reach the T7 rows: the gadget target's reports
/// assume D >= d_i, and the simulator refuses the first report that
/// breaks the bound. The broken variant is a certificate that lies: a
/// lambda 8 tree (growth 1/16 per phase) claimed as a lambda 2 one.
#[test]
fn t7_and_its_invariant_fail_on_a_tree_claimed_for_another_lambda() {
    let lambda = 8.0;
    let net = trackability_gadgets::GadgetTree::new(lambda, 1.0, 2)
        .build()
        .unwrap();
    let tree = Arc::new(net.tree.clone());
    let sensor = ObstacleSensor::PathProportional { lambda };
    let (o, _) = play_branch_at(&tree, sensor, "greedy", false, 4e-3, 1.0).unwrap();
    assert!(t7_rows_of(&net, &o, "greedy", lambda, 4e-3)
        .iter()
        .all(|r| r.holds()));
    let mut lie = net.clone();
    lie.lambda = 2.0;
    // The design a lambda 2 tree would have: d_(i+1) = d_i (1 + 1/4).
    lie.design = vec![1.0, 1.25, 1.5625];
    for row in t7_rows_of(&lie, &o, "greedy", 2.0, 4e-3) {
        assert!(!row.holds(), "{row:?}");
    }
    let faster = play_branch_at(&tree, sensor, "greedy", false, 4e-3, 1.5);
    assert!(matches!(
        faster,
        Err(super::ReproduceError::Obstacles(
            crate::obstacle::ObstacleViolation::SensorBound { .. }
        ))
    ));
}

/// T7-tight's broken variant is a certificate that claims half as much
/// growth again as it proved (and a design that follows the claim): the
/// game, played on the real tree, grows only as certified.
#[test]
fn t7_tight_fails_on_a_certificate_that_claims_more_growth() {
    let lambda = 4.0;
    let net = trackability_gadgets::CertifiedTree::new(lambda, 1.0, 2)
        .build()
        .unwrap();
    let tree = Arc::new(net.tree.clone());
    let sensor = ObstacleSensor::PathProportional { lambda };
    let (o, _) = play_branch_at(&tree, sensor, "greedy", false, 4e-3, 1.0).unwrap();
    let row = t7_tight_row_of(&net, &o, "greedy", lambda, 4e-3);
    assert!(row.holds(), "{row:?}");
    let mut lie = net.clone();
    for (i, g) in net.certified_growths().iter().enumerate() {
        lie.design[i + 1] = lie.design[i] + 1.5 * g;
    }
    for c in &mut lie.certificates {
        let claimed = 1.5 * c.certified_growth();
        c.goal = lie.design[c.depth + 1];
        c.certified_growth_margin = c.d + claimed - c.goal;
    }
    let row = t7_tight_row_of(&lie, &o, "greedy", lambda, 4e-3);
    assert!(row.bound > 1.3 * net.certified_rate(), "{row:?}");
    assert!(!row.holds(), "{row:?}");
}

#[test]
fn t4_fails_against_a_tracker_faster_than_sigma_low() {
    let (lambda, alpha) = (2.0, 0.68);
    let low = bounds::sigma_low(lambda, alpha);
    let play = |sigma: f64| {
        let mut target = Phase::<2>::new(Some(alpha));
        run_game::<2>(&cfg(lambda, sigma, 12.0), &mut Greedy, &mut target).unwrap()
    };
    assert!(t4_row("greedy", lambda, low, alpha, &play(low).phase_ends, 1.0).holds());
    let row = t4_row(
        "greedy",
        lambda,
        low,
        alpha,
        &play(1.1 * low).phase_ends,
        1.0,
    );
    assert!(!row.holds(), "{row:?}");
}

#[test]
fn rote_fails_against_a_faster_tracker() {
    let c = GameConfig {
        sensor: Sensor::Absolute { eps: 1.0 },
        horizon: 2000.0,
        ..cfg(2.0, 1.0, 2000.0)
    };
    let o = run_game::<2>(&c, &mut Greedy, &mut Phase::<2>::new(None)).unwrap();
    assert!(rote_row_of(&o.phase_ends, 2000.0).holds());
    let faster = GameConfig { sigma: 1.5, ..c };
    let o = run_game::<2>(&faster, &mut Greedy, &mut Phase::<2>::new(None)).unwrap();
    let row = rote_row_of(&o.phase_ends, 2000.0);
    assert!(!row.holds(), "{row:?}");
}

#[test]
fn t6_fails_when_the_sensor_errs_more_than_its_lambda() {
    let (o, _) = play_decoy(2.0, 3, 4e-3).unwrap();
    assert!(t6_row("comb", "decoy", 2.0, &o.tracker_phase_starts, 4e-3).holds());
    let row = t6_row("comb", "decoy", 8.0, &o.tracker_phase_starts, 4e-3);
    assert!(!row.holds(), "{row:?}");
}

#[test]
fn t8_fails_on_a_threshold_claimed_for_another_lambda() {
    let s = bounds::speed_threshold(2.0, None);
    let bracket = (s - 1e-7, s + 1e-7);
    assert!(t8_rows_of(2.0, bracket, true, 3).iter().all(|r| r.holds()));
    // lambda 2's threshold claimed as lambda 4's: the factor measured with
    // lambda 4's sigma* is about 1.1, far from its exact 4.26 (T8 fails;
    // T8-paper's upper bound 5.32 still holds).
    let [t8, _] = t8_rows_of(4.0, bracket, true, 3);
    assert!(!t8.holds(), "{t8:?}");
    // A bisection whose bracket never saw growth fails both.
    for row in t8_rows_of(2.0, bracket, false, 3) {
        assert!(!row.holds(), "{row:?}");
    }
}
