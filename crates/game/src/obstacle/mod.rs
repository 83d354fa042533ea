//! The game among polygonal obstacles: players move along shortest paths
//! in free space, D(t) is the geodesic distance, and the error bound is
//! relative, measured in the plane (Euclidean: `|Q - Q~| <= |P - Q| /
//! lambda`, the report in free space) or along shortest paths
//! (path-proportionate: `d_g(Q, Q~) <= d_g(P, Q) / lambda`).
//!
//! Step k: the target reports `O_k` (checked: in free space, within the
//! bound), the tracker chooses a goal and the simulator walks it along the
//! shortest path toward the goal by `sigma dt` (so it never leaves free
//! space), and the target moves to `Q_{k+1}` (checked: in free space and at
//! most `dt` from `Q_k` along a shortest path, so that it may round a
//! corner within a step). Every rule is checked every step.

mod informed;
mod play;
mod sensor;
mod targets;
mod trackers;
pub(crate) mod walk_log;
mod world;

pub use crate::rules::phase_rates;
pub use informed::{BestResponse, JunctionWait};
pub use play::{
    play_obstacles, play_obstacles_observed, ObstacleConfig, ObstacleOutcome, ObstacleSample,
    ObstacleViolation,
};
pub use sensor::ObstacleSensor;
pub use targets::{
    first_step, GeodesicFlee, GeodesicWaypoints, ObstacleAction, ObstacleTarget, TargetView,
};
pub use trackers::{
    tracker_by_name, GeodesicAveraging, GeodesicDelayedGreedy, GeodesicGreedy,
    GeodesicModifiedGreedy, GeodesicPredictive, ObstacleTracker, ObstacleView, TrackerEnv,
    OBSTACLE_TRACKERS, OBSTACLE_TRACKER_NAMES,
};
pub use world::{Knowledge, KnownBranch, MoveError, World, MAX_BRANCH_SAMPLES};

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Arc;
    use trackability_geometry::{Domain, Point};

    fn world() -> World {
        let sq = |x: f64, y: f64, s: f64| {
            vec![
                Point::new(x, y),
                Point::new(x + s, y),
                Point::new(x + s, y + s),
                Point::new(x, y + s),
            ]
        };
        World::new(Arc::new(
            Domain::new(sq(0.0, 0.0, 10.0), vec![sq(4.0, 2.0, 2.0)]).expect("valid"),
        ))
    }

    fn cfg(sensor: ObstacleSensor) -> ObstacleConfig {
        ObstacleConfig {
            sensor,
            sigma: 1.0,
            horizon: 4.0,
            dt: 0.05,
            capture_radius: 1e-9,
            max_steps: crate::simulation::DEFAULT_MAX_STEPS,
            tolerances: Default::default(),
            record_every: 1,
        }
    }

    #[test]
    fn tracker_walks_around_the_obstacle_and_distance_is_geodesic() {
        let w = world();
        let c = ObstacleConfig {
            sigma: 2.0,
            horizon: 10.0,
            ..cfg(ObstacleSensor::PathProportional { lambda: 2.0 })
        };
        let (p0, q0) = (Point::new(5.0, 1.0), Point::new(5.0, 5.0));
        let o = play_obstacles(
            &w,
            &c,
            &mut GeodesicGreedy,
            &mut GeodesicWaypoints::new(vec![Point::new(5.0, 5.0)]),
            p0,
            q0,
        )
        .unwrap();
        // Geodesic, not Euclidean: the hole is in between.
        assert!(o.samples[0].d > 4.0 + 1e-6);
        assert!(o.captured, "a faster tracker catches a standing target");
        for s in &o.samples {
            assert!(w.domain.contains(s.p));
        }
    }

    struct BadReporter(Point);

    impl ObstacleTarget for BadReporter {
        fn name(&self) -> &'static str {
            "bad"
        }
        fn act(
            &mut self,
            view: &TargetView<'_>,
            _t: &dyn ObstacleTracker,
        ) -> Result<ObstacleAction, MoveError> {
            let q = view.q;
            Ok(ObstacleAction {
                report: self.0,
                next: q,
                phase_end: false,
            })
        }
    }

    #[test]
    fn reports_inside_obstacles_or_beyond_the_bound_are_caught() {
        let w = world();
        let (p0, q0) = (Point::new(1.0, 1.0), Point::new(9.0, 9.0));
        let e = play_obstacles(
            &w,
            &cfg(ObstacleSensor::Euclidean { lambda: 2.0 }),
            &mut GeodesicGreedy,
            &mut BadReporter(Point::new(5.0, 3.0)),
            p0,
            q0,
        )
        .unwrap_err();
        assert!(
            matches!(
                e,
                ObstacleViolation::OutsideFreeSpace {
                    what: "report",
                    step: 0,
                    ..
                }
            ),
            "{e}"
        );
        let e = play_obstacles(
            &w,
            &cfg(ObstacleSensor::PathProportional { lambda: 8.0 }),
            &mut GeodesicGreedy,
            &mut BadReporter(Point::new(9.0, 5.0)),
            p0,
            q0,
        )
        .unwrap_err();
        assert!(
            matches!(e, ObstacleViolation::SensorBound { step: 0, .. }),
            "{e}"
        );
    }

    struct Jumper;

    impl ObstacleTarget for Jumper {
        fn name(&self) -> &'static str {
            "jumper"
        }
        fn act(
            &mut self,
            view: &TargetView<'_>,
            _t: &dyn ObstacleTracker,
        ) -> Result<ObstacleAction, MoveError> {
            let (q, dt) = (view.q, view.dt);
            // A short step straight into the hole.
            Ok(ObstacleAction {
                report: q,
                next: q + (Point::new(5.0, 3.0) - q).normalize() * dt,
                phase_end: false,
            })
        }
    }

    /// The broken rule of a game against the [`Jumper`] from `q0`.
    fn jumping_from(q0: Point) -> ObstacleViolation {
        play_obstacles(
            &world(),
            &cfg(ObstacleSensor::PathProportional { lambda: 2.0 }),
            &mut GeodesicGreedy,
            &mut Jumper,
            Point::new(1.0, 9.0),
            q0,
        )
        .unwrap_err()
    }

    #[test]
    fn a_start_outside_free_space_is_caught_at_the_first_step() {
        // The target's position is checked at the first step; later, as
        // the next position of the step before.
        let e = jumping_from(Point::new(5.0, 3.0));
        assert!(
            matches!(
                e,
                ObstacleViolation::OutsideFreeSpace {
                    what: "target",
                    step: 0,
                    ..
                }
            ),
            "{e}"
        );
    }

    #[test]
    fn a_move_into_an_obstacle_is_caught() {
        let e = jumping_from(Point::new(5.0, 4.02));
        assert!(
            matches!(
                e,
                ObstacleViolation::OutsideFreeSpace {
                    what: "target's next position",
                    ..
                }
            ),
            "{e}"
        );
    }

    struct WallHopper;

    impl ObstacleTarget for WallHopper {
        fn name(&self) -> &'static str {
            "hopper"
        }
        fn act(
            &mut self,
            view: &TargetView<'_>,
            _t: &dyn ObstacleTracker,
        ) -> Result<ObstacleAction, MoveError> {
            let q = view.q;
            Ok(ObstacleAction {
                report: q,
                next: Point::new(q.x, 2.03),
                phase_end: false,
            })
        }
    }

    #[test]
    fn a_short_hop_through_a_thin_wall_is_too_long_along_shortest_paths() {
        // A wall 0.01 thick: the hop is 0.04 < dt in the plane, but about
        // 2 along shortest paths.
        let rect = |x0: f64, y0: f64, x1: f64, y1: f64| {
            vec![
                Point::new(x0, y0),
                Point::new(x1, y0),
                Point::new(x1, y1),
                Point::new(x0, y1),
            ]
        };
        let w = World::new(Arc::new(
            Domain::new(rect(0.0, 0.0, 10.0, 10.0), vec![rect(4.0, 2.0, 6.0, 2.01)]).unwrap(),
        ));
        let e = play_obstacles(
            &w,
            &cfg(ObstacleSensor::PathProportional { lambda: 2.0 }),
            &mut GeodesicGreedy,
            &mut WallHopper,
            Point::new(1.0, 9.0),
            Point::new(5.0, 1.99),
        )
        .unwrap_err();
        assert!(matches!(e, ObstacleViolation::TargetMove { .. }), "{e}");
    }

    #[test]
    fn the_euclidean_sensor_bounds_the_error_by_the_euclidean_distance() {
        // Players on either side of the hole: geodesic distance > 4,
        // Euclidean 4; a report 2.2 away is within d_g/2 but not |P - Q|/2.
        let w = world();
        let e = play_obstacles(
            &w,
            &cfg(ObstacleSensor::Euclidean { lambda: 2.0 }),
            &mut GeodesicGreedy,
            &mut BadReporter(Point::new(7.2, 5.0)),
            Point::new(5.0, 1.0),
            Point::new(5.0, 5.0),
        );
        assert!(
            matches!(e, Err(ObstacleViolation::SensorBound { step: 0, .. })),
            "{e:?}"
        );
    }

    #[test]
    fn modified_greedy_commits_to_its_phase_goal() {
        let w = world();
        let mut mg = GeodesicModifiedGreedy::default();
        let view = |p: Point, observed: Point| ObstacleView {
            world: &w,
            t: 0.0,
            dt: 0.01,
            sigma: 1.0,
            lambda: 2.0,
            p,
            observed,
        };
        let g1 = mg.goal(&view(Point::new(1.0, 1.0), Point::new(8.0, 8.0)));
        assert!(mg.phase_started());
        let g2 = mg.goal(&view(Point::new(1.5, 1.5), Point::new(2.0, 8.0)));
        assert_eq!(g1, g2);
        assert!(!mg.phase_started());
        let g3 = mg.goal(&view(Point::new(8.0, 8.0), Point::new(2.0, 8.0)));
        assert_eq!(g3, Point::new(2.0, 8.0));
        assert!(mg.phase_started());
    }

    /// A standing target at `q0` against a greedy tracker from `p0`, caught
    /// within `radius`, recording every `record_every`-th step.
    fn standing(
        w: &World,
        radius: f64,
        record_every: u64,
        p0: Point,
        q0: Point,
    ) -> ObstacleOutcome {
        let c = ObstacleConfig {
            capture_radius: radius,
            record_every,
            ..cfg(ObstacleSensor::Euclidean { lambda: 2.0 })
        };
        play_obstacles(
            w,
            &c,
            &mut GeodesicGreedy,
            &mut GeodesicWaypoints::new(vec![q0]),
            p0,
            q0,
        )
        .unwrap()
    }

    #[test]
    fn capture_is_decided_by_the_distance_at_the_radius_and_not_beyond() {
        let w = world();
        let p0 = Point::new(1.0, 1.0);
        // Exactly at the radius: caught at once.
        let o = standing(&w, 0.5, 1, p0, Point::new(1.5, 1.0));
        assert!(o.captured);
        assert_eq!(o.samples.len(), 1);
        assert_eq!(o.samples[0].d, 0.5);
        // One ulp beyond (within the path slack, so measured): caught after
        // the tracker's first step of 0.05, not at once.
        let o = standing(
            &w,
            0.5,
            1,
            p0,
            Point::new(f64::from_bits(1.5f64.to_bits() + 1), 1.0),
        );
        assert!(o.captured);
        assert_eq!(o.samples.len(), 2, "{:?}", o.samples);
        assert!(o.samples[0].d > 0.5);
        assert_eq!(o.samples[1].t, 0.05);
    }

    #[test]
    fn a_target_within_the_radius_in_the_plane_but_behind_the_hole_is_not_caught() {
        // Across the hole (4, 2)-(6, 4): 2.2 apart in the plane, about 4.01
        // along shortest paths; the radius 2.3 is between.
        let w = world();
        let (p0, q0) = (Point::new(5.0, 1.9), Point::new(5.0, 4.1));
        let o = standing(&w, 2.3, 1, p0, q0);
        assert!(o.samples[0].d > 4.0);
        let caught_at = o.samples.last().unwrap();
        assert!(o.captured && caught_at.t > 1.0, "{caught_at:?}");
        assert!(caught_at.d <= 2.3);
    }

    #[test]
    fn recorded_distances_are_geodesic_when_steps_between_are_not_measured() {
        let w = world();
        let (p0, q0) = (Point::new(5.0, 1.0), Point::new(5.0, 5.0));
        let o = standing(&w, 1e-9, 3, p0, q0);
        assert!(o.samples.len() > 10);
        for s in &o.samples {
            assert_eq!(Some(s.d), w.distance(s.p, s.q).unwrap());
        }
    }

    #[test]
    fn sparse_recording_plays_the_same_game() {
        // Steps that are not recorded measure no distance: the game and the
        // rows it keeps are those of the game recorded every step.
        let w = world();
        let (p0, q0) = (Point::new(5.0, 1.0), Point::new(5.0, 5.0));
        let every = standing(&w, 1e-9, 1, p0, q0);
        let third = standing(&w, 1e-9, 3, p0, q0);
        assert_eq!(every.steps_checked, third.steps_checked);
        assert_eq!(every.captured, third.captured);
        let (last, rest) = third.samples.split_last().unwrap();
        assert_eq!(last, every.samples.last().unwrap());
        for (i, s) in rest.iter().enumerate() {
            assert_eq!(*s, every.samples[3 * i], "row {i}");
        }
    }

    #[test]
    fn players_in_two_components_are_caught_at_the_first_step() {
        let sq = |x: f64| {
            vec![
                Point::new(x, 0.0),
                Point::new(x + 1.0, 0.0),
                Point::new(x + 1.0, 1.0),
                Point::new(x, 1.0),
            ]
        };
        let w = World::new(Arc::new(
            Domain::from_polygons(vec![
                trackability_geometry::PolygonWithHoles::new(sq(0.0), vec![]),
                trackability_geometry::PolygonWithHoles::new(sq(2.0), vec![]),
            ])
            .unwrap(),
        ));
        let e = play_obstacles(
            &w,
            &cfg(ObstacleSensor::Euclidean { lambda: 2.0 }),
            &mut GeodesicGreedy,
            &mut GeodesicWaypoints::new(vec![Point::new(2.5, 0.5)]),
            Point::new(0.5, 0.5),
            Point::new(2.5, 0.5),
        )
        .unwrap_err();
        assert!(
            matches!(e, ObstacleViolation::Disconnected { step: 0 }),
            "{e}"
        );
    }

    /// Reports where it stands and asserts, each step, that the distance it
    /// reads is the players' geodesic distance.
    struct DistanceReader;

    impl ObstacleTarget for DistanceReader {
        fn name(&self) -> &'static str {
            "reader"
        }
        fn act(
            &mut self,
            view: &TargetView<'_>,
            _t: &dyn ObstacleTracker,
        ) -> Result<ObstacleAction, MoveError> {
            let d = view.d()?;
            assert_eq!(Some(d), view.world.distance(view.p, view.q)?);
            // Asked again, the same (kept for the step).
            assert_eq!(view.d()?, d);
            Ok(ObstacleAction {
                report: view.q,
                next: view.q,
                phase_end: false,
            })
        }
    }

    #[test]
    fn a_target_reads_the_players_geodesic_distance() {
        let w = world();
        let o = play_obstacles(
            &w,
            &cfg(ObstacleSensor::PathProportional { lambda: 2.0 }),
            &mut GeodesicGreedy,
            &mut DistanceReader,
            Point::new(5.0, 1.0),
            Point::new(5.0, 5.0),
        )
        .unwrap();
        assert!(o.steps_checked > 10);
    }
}
