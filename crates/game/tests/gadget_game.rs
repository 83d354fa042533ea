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
                .engine()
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

/// Junction-wait is the U-trap's best response: it stands at each
/// junction through the trap, ends every trap exactly the branch's length
/// from the target, and makes the rate the trap's c = 1/2 (T5-tight).
#[test]
fn junction_wait_ends_each_trap_a_branch_length_away() {
    let chain = UTrap::new(1.0, 8.0).build().unwrap();
    let tree = Arc::new(chain.tree.clone());
    let (o, _) = play_branch(
        &tree,
        ObstacleSensor::Euclidean { lambda: 8.0 },
        "junction-wait",
        true,
        4e-3,
    )
    .unwrap();
    for (k, &(t, d)) in o.target_phase_ends.iter().enumerate() {
        let length = tree.branches.iter().find(|b| b.depth == k).unwrap().length;
        assert!(
            (d - length).abs() <= 1e-8 * length,
            "trap {k}: D = {d}, l = {length}"
        );
        let rate = (d - 1.0) / t;
        assert!((rate - 0.5).abs() < 1e-6, "trap {k}: rate {rate}");
    }
}

/// Best-response ends the first phase at the certificate's P3 minimum: no
/// sampled point within reach is closer to both ends, so D(t_1) is the
/// design distance plus P3's sampled margin, less what the tracker gains
/// while the target rests at the phase's end (the phase rounded up to
/// whole steps: it walks that much beyond P3's reach).
#[test]
fn best_response_ends_the_first_phase_at_the_certified_minimum() {
    let lambda = 4.0;
    let net = GadgetTree::new(lambda, 1.0, 2).build().unwrap();
    let tree = Arc::new(net.tree.clone());
    let (o, _) = play_branch(
        &tree,
        ObstacleSensor::PathProportional { lambda },
        "best-response",
        false,
        4e-3,
    )
    .unwrap();
    let (_, d1) = o.target_phase_ends[0];
    let b = &tree.branches[0];
    let dt = 4e-3;
    let rest = (b.phase_length() / dt).ceil() * dt - b.paths[0].length.min(b.paths[1].length);
    let certified = 1.0 + 1.0 / (2.0 * lambda) + net.certificates[0].growth_margin - rest;
    assert!(d1 >= certified - 1e-9, "{d1} < {certified}");
    assert!(
        d1 - certified < 1e-3,
        "best-response ended far from the minimax point: {d1} vs {certified}"
    );
}

/// The trackers that read a tree's junctions refuse, with a typed error, a
/// world that does not tell them.
#[test]
fn informed_trackers_refuse_a_domain_without_a_tree() {
    use trackability_game::obstacle::{tracker_by_name, TrackerEnv};
    use trackability_game::strategy::{TrackerError, TrackerParams};
    let env = TrackerEnv {
        lambda: 2.0,
        knowledge: None,
    };
    for name in ["junction-wait", "best-response"] {
        assert!(matches!(
            tracker_by_name(name, &TrackerParams::default(), &env),
            Err(TrackerError::NeedsKnowledge { tracker, .. }) if tracker == name
        ));
    }
}

/// delayed-greedy's default wait is the first phase's duration: 2 d0 on a
/// trap chain, (1 + 1/lambda) d0 on a gadget tree.
#[test]
fn the_first_phase_lasts_as_long_as_its_longest_branch() {
    use trackability_game::obstacle::Knowledge;
    let chain = UTrap::new(1.0, 8.0).with_traps(2).build().unwrap();
    let k = Knowledge::of_tree(&chain.tree);
    assert!((k.first_phase_length(8.0) - 2.0).abs() < 1e-8);
    let net = GadgetTree::new(4.0, 1.0, 2).build().unwrap();
    let k = Knowledge::of_tree(&net.tree);
    assert!((k.first_phase_length(4.0) - 1.25).abs() < 1e-8);
    // Phases of 1.25 and 1.40625, in steps of 0.3: 5 and 5.
    assert_eq!(k.phase_end_steps(0.3), vec![5, 10]);
}

/// The oracle's answers, each checked against a search from scratch by the
/// mesh engine (lengths to 1e-9, the same reachability, the same errors).
struct CheckedOracle {
    oracle: trackability_geometry::DistanceOracle,
    mesh: trackability_geometry::MeshEngine,
    asked: std::sync::atomic::AtomicUsize,
}

impl CheckedOracle {
    fn agree(&self, a: Option<f64>, b: Option<f64>, what: &str) {
        self.asked
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        match (a, b) {
            (Some(x), Some(y)) => assert!((x - y).abs() <= 1e-9 * y.max(1.0), "{what}: {x} vs {y}"),
            (None, None) => {}
            _ => panic!("{what}: reachability differs: {a:?} vs {b:?}"),
        }
    }
}

impl trackability_geometry::ShortestPathEngine for CheckedOracle {
    fn domain(&self) -> &trackability_geometry::Domain {
        self.oracle.domain()
    }

    fn shortest_path(
        &self,
        from: trackability_geometry::Point,
        to: trackability_geometry::Point,
    ) -> Result<Option<trackability_geometry::Path>, trackability_geometry::QueryError> {
        let (o, m) = (
            self.oracle.shortest_path(from, to),
            self.mesh.shortest_path(from, to),
        );
        assert_eq!(o.is_ok(), m.is_ok(), "{from:?} -> {to:?}");
        let (o, m) = (o?, m?);
        self.agree(
            o.as_ref().map(|p| p.length),
            m.as_ref().map(|p| p.length),
            "path",
        );
        Ok(o)
    }

    fn distances_from(
        &self,
        from: trackability_geometry::Point,
        targets: &[trackability_geometry::Point],
    ) -> Result<Vec<Option<f64>>, trackability_geometry::QueryError> {
        let (o, m) = (
            self.oracle.distances_from(from, targets)?,
            self.mesh.distances_from(from, targets)?,
        );
        for (a, b) in o.iter().zip(&m) {
            self.agree(*a, *b, "one to many");
        }
        Ok(o)
    }

    fn distance(
        &self,
        from: trackability_geometry::Point,
        to: trackability_geometry::Point,
    ) -> Result<Option<f64>, trackability_geometry::QueryError> {
        let (o, m) = (self.oracle.distance(from, to), self.mesh.distance(from, to));
        assert_eq!(o.is_ok(), m.is_ok(), "{from:?} -> {to:?}");
        let (o, m) = (o?, m?);
        self.agree(o, m, "distance");
        Ok(o)
    }
}

#[test]
fn every_question_of_a_game_on_the_oracle_is_answered_as_a_search_from_scratch_answers_it() {
    use trackability_game::reproduce::gadget_rows::play_branch_on;
    let chain = UTrap::new(1.0, 8.0).with_traps(3).build().unwrap();
    let net = GadgetTree::new(2.0, 1.0, 3).build().unwrap();
    for (tree, sensor, u_trap, tracker, dt) in [
        (
            Arc::new(chain.tree.clone()),
            ObstacleSensor::Euclidean { lambda: 8.0 },
            true,
            "greedy",
            5e-4,
        ),
        (
            Arc::new(net.tree.clone()),
            ObstacleSensor::PathProportional { lambda: 2.0 },
            false,
            "modified-greedy",
            4e-3,
        ),
    ] {
        let d = tree.domain.clone();
        let checked = Arc::new(CheckedOracle {
            oracle: trackability_geometry::DistanceOracle::build(d.clone(), 1 << 30).unwrap(),
            mesh: trackability_geometry::MeshEngine::new(d.clone()),
            asked: Default::default(),
        });
        let world = World::with_shared_engine(d, checked.clone())
            .with_knowledge(trackability_game::obstacle::Knowledge::of_tree(&tree));
        let (o, _) = play_branch_on(&world, &tree, sensor, tracker, u_trap, dt, 1.0).unwrap();
        let asked = checked.asked.load(std::sync::atomic::Ordering::Relaxed);
        // At least the players' distance at every step.
        assert!(
            o.steps_checked > 1000 && asked as u64 > o.steps_checked,
            "{asked} questions in {} steps",
            o.steps_checked
        );
    }
}
