//! The obstacle lower bounds played on the gadgets: the branch adversary
//! forward-simulates the tracker exactly, every report keeps its bound, and
//! the distance grows as the lemmas say.
// Test helpers unwrap: a failure there is a failed test.
#![allow(clippy::unwrap_used)]

use std::sync::Arc;
use trackability_gadgets::{End, GadgetTree, UTrap};
use trackability_game::obstacle::{ObstacleSensor, World, OBSTACLE_TRACKERS};
use trackability_game::reproduce::gadget_rows::play_branch;

#[test]
fn the_gadget_target_ends_every_phase_in_the_branch_farther_from_the_tracker() {
    let net = GadgetTree::new(4.0, 1.0, 3).build().unwrap();
    let tree = Arc::new(net.tree.clone());
    let world = World::new(tree.domain.clone());
    for tracker in OBSTACLE_TRACKERS {
        let (o, target) = play_branch(
            &tree,
            ObstacleSensor::PathProportional { lambda: 4.0 },
            tracker,
            false,
            4e-3,
        )
        .unwrap();
        assert_eq!(o.target_phase_ends.len(), 3, "{tracker}");
        assert_eq!(target.choices().len(), 3);
        let mut d_design = 1.0;
        for (k, &(node, end)) in target.choices().iter().enumerate() {
            let b = &tree.branches[node];
            // The sample after phase k's last step.
            let (t, d) = o.target_phase_ends[k];
            let s = o
                .samples
                .iter()
                .find(|s| (s.t - t).abs() < 1e-9)
                .copied()
                .unwrap_or(*o.samples.last().unwrap());
            let other = if end == End::A { End::B } else { End::A };
            let d_other = world
                .engine
                .distance(s.p, b.ends[other as usize])
                .unwrap()
                .unwrap();
            assert!(
                d >= d_other - 1e-9,
                "{tracker}, phase {k}: the target went to the nearer end ({d} < {d_other})"
            );
            // Lemma: D(t_(i+1)) >= d_(i+1) = d_i (1 + 1/(2 lambda)).
            d_design *= 1.0 + 1.0 / 8.0;
            assert!(
                d >= d_design - 8.0 * net.delta,
                "{tracker}, phase {k}: D = {d}"
            );
        }
    }
}

#[test]
fn the_u_trap_target_gains_half_its_time_against_every_tracker() {
    for lambda in [2.0, 32.0] {
        let chain = UTrap::new(1.0, lambda).build().unwrap();
        let tree = Arc::new(chain.tree.clone());
        for tracker in OBSTACLE_TRACKERS {
            let (o, _) = play_branch(
                &tree,
                ObstacleSensor::Euclidean { lambda },
                tracker,
                true,
                4e-3,
            )
            .unwrap();
            let (t, d) = *o.target_phase_ends.last().unwrap();
            let rate = (d - 1.0) / t;
            assert!(
                rate >= chain.certificate.guaranteed_rate * (1.0 - 1e-3),
                "lambda {lambda} {tracker}: rate {rate}"
            );
            // Every report was checked by the simulator against |P - Q| / lambda.
            assert_eq!(o.steps_checked as usize + 1, o.samples.len());
        }
    }
}

#[test]
fn reports_along_c_without_rungs_break_the_geodesic_bound_and_are_caught() {
    // In a U-trap the report beside the target is close in the plane but
    // 2l away along shortest paths: the path-proportionate sensor refuses it.
    let chain = UTrap::new(1.0, 4.0).with_traps(1).build().unwrap();
    let tree = Arc::new(chain.tree);
    let e = play_branch(
        &tree,
        ObstacleSensor::PathProportional { lambda: 4.0 },
        "greedy",
        false,
        4e-3,
    )
    .unwrap_err();
    assert!(
        matches!(
            e,
            trackability_game::reproduce::ReproduceError::Obstacles(
                trackability_game::obstacle::ObstacleViolation::SensorBound { .. }
            )
        ),
        "{e}"
    );
}

/// Why T7 is cumulative: delayed-greedy, a legal tracker, gives up the first
/// phase; the per-phase rate of a later phase then falls far below the
/// theorem's 1/(2 + 2 lambda), which bounds D after each phase, not each
/// phase's gain. The cumulative statistic holds.
#[test]
fn a_per_phase_rate_fails_against_delayed_greedy_where_the_cumulative_holds() {
    let lambda = 2.0;
    let net = GadgetTree::new(lambda, 1.0, 3).build().unwrap();
    let tree = Arc::new(net.tree.clone());
    let (o, _) = play_branch(
        &tree,
        ObstacleSensor::PathProportional { lambda },
        "delayed-greedy",
        false,
        4e-3,
    )
    .unwrap();
    let bound = trackability_game::bounds::gadget_rate(lambda);
    let (per_phase, _) =
        trackability_game::rules::phase_rates(Some((0.0, tree.d0)), &o.target_phase_ends);
    let worst_phase = per_phase.iter().copied().fold(f64::INFINITY, f64::min);
    let cumulative = o
        .target_phase_ends
        .iter()
        .map(|&(t, d)| (d - tree.d0) / t)
        .fold(f64::INFINITY, f64::min);
    assert!(worst_phase < 0.5 * bound, "per-phase {worst_phase}");
    assert!(cumulative >= 0.95 * bound, "cumulative {cumulative}");
}
