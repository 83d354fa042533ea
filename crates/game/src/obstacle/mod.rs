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
pub(crate) mod walk_memo;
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
}
