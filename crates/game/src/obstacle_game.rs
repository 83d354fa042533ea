//! A game among obstacles named as a user names it: on a domain or a
//! fixture, with the targets, trackers and sensors of the obstacle game by
//! their command-line names, every rule checked; its phases and its summary
//! with the keys of `summary.json`. One place for the command line's
//! `play` and `sweep` and for the Python package's `play` and sweeps.

use crate::bounds;
use crate::branch_target::BranchTarget;
use crate::decoy_target::DecoyTarget;
use crate::obstacle::{
    self, GeodesicFlee, GeodesicWaypoints, Knowledge, ObstacleConfig, ObstacleOutcome,
    ObstacleSensor, ObstacleTarget, ObstacleViolation, TrackerEnv, World,
};
use crate::simulation::{record_stride, step_count, ConfigError};
use crate::strategy::{TrackerError, TrackerParams};
use crate::sweep_table::{Finished, Params};
use std::sync::Arc;
use trackability_gadgets::catalog::{self, CatalogError, Fixture};
use trackability_geometry::predicates::CoordinateError;
use trackability_geometry::{
    DistanceOracle, Domain, MeshEngine, Point, PointLocation, ShortestPathEngine,
    DEFAULT_MEMORY_BUDGET,
};

/// The options of the unobstructed game that an obstacle game has no use
/// for, and why: given there, each is an error, never silently ignored.
pub const PLANE_ONLY: [(&str, &str); 5] = [
    ("--d0", "D(0) is the distance between the starts"),
    ("--seed", "the obstacle game draws nothing at random"),
    ("--dim", "the obstacle game is planar"),
    ("--eps", "its sensors are relative and geodesic"),
    ("--alpha", "alpha belongs to the plane's phase target"),
];

/// The horizon of a game on a plain domain when none is given.
pub const DEFAULT_HORIZON: f64 = 100.0;

/// The lambda of a game on a plain domain when none is given.
pub const DEFAULT_LAMBDA: f64 = 2.0;

/// Why an obstacle game could not be set up or played.
#[derive(Debug, thiserror::Error)]
pub enum ObstacleGameError {
    /// A plane-only option given to an obstacle game.
    #[error("{option} does not apply to an obstacle game (--domain or --fixture): {why}")]
    PlaneOnly {
        /// The option.
        option: &'static str,
        /// Why it does not apply.
        why: &'static str,
    },
    /// The fixture's name or its builder.
    #[error("--fixture: {0}")]
    Fixture(#[from] CatalogError),
    /// The fixture's distance oracle.
    #[error("--fixture: {0}")]
    Oracle(#[from] trackability_geometry::OracleError),
    /// A name no target or sensor has, a target without what it needs, a
    /// bad time step.
    #[error("{0}")]
    Setup(String),
    /// A start or waypoint that cannot be located.
    #[error("{what} ({x:?}, {y:?}): {error}")]
    Locate {
        /// What the point is.
        what: String,
        /// Its x.
        x: f64,
        /// Its y.
        y: f64,
        /// Why it cannot be located.
        error: CoordinateError,
    },
    /// A start or waypoint outside free space.
    #[error("{what} ({x:?}, {y:?}) is not in free space of {source_name}: it is {location}")]
    NotFree {
        /// What the point is.
        what: String,
        /// Its x.
        x: f64,
        /// Its y.
        y: f64,
        /// The domain's name.
        source_name: String,
        /// Where it lies instead.
        location: String,
    },
    /// The tracker's name or parameters (said as the option that names it).
    #[error("--tracker: {0}")]
    Tracker(#[from] TrackerError),
    /// A parameter of the game out of range.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A rule broken while playing (or the work cap).
    #[error("rule violation: {0}")]
    Rule(#[from] ObstacleViolation),
}

/// Refuses the first plane-only option that `given` says was given.
///
/// # Errors
/// [`ObstacleGameError::PlaneOnly`] naming it.
pub fn refuse_plane_options(given: impl Fn(&str) -> bool) -> Result<(), ObstacleGameError> {
    match PLANE_ONLY.iter().find(|(option, _)| given(option)) {
        Some(&(option, why)) => Err(ObstacleGameError::PlaneOnly { option, why }),
        None => Ok(()),
    }
}

/// What the game is played on: a domain, and the fixture it is, if any.
#[derive(Clone)]
pub struct Ground {
    /// Free space.
    pub domain: Arc<Domain>,
    /// The engine every game on this ground asks (built once with it): the
    /// mesh engine for a domain file, the distance oracle for a fixture
    /// (a gadget of a few thousand vertices, many games).
    pub engine: Arc<dyn ShortestPathEngine + Send + Sync>,
    /// The domain as messages and summaries name it (a file, `fixture NAME`).
    pub source: String,
    /// The fixture and its name (its tree or comb sets the starts and the
    /// branch targets).
    pub fixture: Option<(String, Arc<Fixture>)>,
}

impl std::fmt::Debug for Ground {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Ground")
            .field("domain", &self.domain)
            .field("source", &self.source)
            .field("fixture", &self.fixture)
            .finish_non_exhaustive()
    }
}

impl Ground {
    /// A plain domain, named `source`.
    pub fn domain(domain: Arc<Domain>, source: impl Into<String>) -> Self {
        Self {
            engine: Arc::new(MeshEngine::new(domain.clone())),
            domain,
            source: source.into(),
            fixture: None,
        }
    }

    /// A built fixture, named `name`, with its distance oracle.
    ///
    /// # Errors
    /// The oracle's tables over their memory budget.
    pub fn of_fixture(
        name: impl Into<String>,
        fixture: Arc<Fixture>,
    ) -> Result<Self, ObstacleGameError> {
        let name = name.into();
        let domain = fixture.domain();
        Ok(Self {
            engine: Arc::new(DistanceOracle::build(
                domain.clone(),
                DEFAULT_MEMORY_BUDGET,
            )?),
            domain,
            source: format!("fixture {name}"),
            fixture: Some((name, fixture)),
        })
    }

    /// The catalog's fixture `name`, built.
    ///
    /// # Errors
    /// An unknown name, a builder's error.
    pub fn fixture(name: &str) -> Result<Self, ObstacleGameError> {
        Self::of_fixture(name, Arc::new(catalog::build(name)?))
    }

    fn built(&self) -> Option<&Fixture> {
        self.fixture.as_ref().map(|(_, f)| f.as_ref())
    }
}

/// A scripted target's waypoints and where they came from (for messages).
#[derive(Clone, Debug)]
pub struct Script {
    /// The waypoints, the first the target's start.
    pub points: Vec<Point>,
    /// Their source (a file name).
    pub source: String,
}

/// Who plays, and how (the options of `play` for obstacle games).
#[derive(Clone, Debug)]
pub struct ObstacleSpec {
    /// The tracker's name.
    pub tracker: String,
    /// The target's name: scripted, flee, u-trap, gadget, decoy.
    pub target: String,
    /// The sensor's name: relative (Euclidean error) or geodesic.
    pub sensor: String,
    /// lambda (None: the fixture's own, else [`DEFAULT_LAMBDA`]).
    pub lambda: Option<f64>,
    /// The tracker's speed.
    pub sigma: f64,
    /// The time step.
    pub dt: f64,
    /// The horizon (None: the fixture's schedule, else [`DEFAULT_HORIZON`]).
    pub time: Option<f64>,
    /// The waypoints of scripted and flee.
    pub script: Option<Script>,
    /// The tracker's start (None: the fixture's).
    pub tracker_start: Option<Point>,
    /// Most simulated steps, forward simulations included.
    pub max_steps: u64,
    /// The tracker's parameters.
    pub params: TrackerParams,
    /// Most recorded samples (every step is still checked).
    pub max_samples: u64,
}

impl ObstacleSpec {
    /// The spec with the command line's defaults: sensor relative, sigma 1,
    /// dt 0.01, the fixture's lambda and horizon, the default caps.
    pub fn new(tracker: impl Into<String>, target: impl Into<String>) -> Self {
        Self {
            tracker: tracker.into(),
            target: target.into(),
            sensor: "relative".into(),
            lambda: None,
            sigma: 1.0,
            dt: 0.01,
            time: None,
            script: None,
            tracker_start: None,
            max_steps: crate::simulation::DEFAULT_MAX_STEPS,
            params: TrackerParams::default(),
            max_samples: crate::simulation::DEFAULT_MAX_SAMPLES,
        }
    }
}

impl ObstacleSpec {
    /// The spec of a sweep run on a fixture: its parameters, the tracker's
    /// parameters, the step cap; a thousand samples recorded (a sweep keeps
    /// no trajectory).
    pub fn of_run(p: &Params, params: TrackerParams, max_steps: u64) -> Self {
        Self {
            lambda: p.lambda,
            sigma: p.sigma,
            dt: p.dt,
            time: p.time,
            sensor: p.sensor.clone(),
            max_steps,
            params,
            max_samples: 1000,
            ..Self::new(p.tracker.clone(), p.target.clone())
        }
    }
}

/// Plays one run of a sweep over fixtures on `ground` (its fixture, built
/// once for every run on it).
///
/// # Errors
/// The run's error message: a bad parameter, a name, a rule violation.
pub fn play_run(
    p: &Params,
    ground: &Ground,
    params: TrackerParams,
    max_steps: u64,
) -> Result<Finished, String> {
    let spec = ObstacleSpec::of_run(p, params, max_steps);
    play(ground, &spec, &mut |_, _| {})
        .map(|game| game.finished())
        .map_err(|e| e.to_string())
}

/// A game played.
#[derive(Clone, Debug)]
pub struct ObstacleGame {
    /// What happened.
    pub outcome: ObstacleOutcome,
    /// The lambda played.
    pub lambda: f64,
    /// The sensor played.
    pub sensor: ObstacleSensor,
    /// The tracker's start.
    pub p0: Point,
    /// The target's start.
    pub q0: Point,
    /// The horizon played.
    pub horizon: f64,
    /// The recording stride the game used.
    pub record_every: u64,
}

/// What an obstacle game is played by, from where, for how long.
struct Setup {
    p0: Point,
    q0: Point,
    target: Box<dyn ObstacleTarget>,
    horizon: f64,
    lambda: f64,
    /// What the environment tells trackers (a tree fixture's junctions and
    /// ends).
    knowledge: Option<Knowledge>,
}

fn setup_error(text: impl Into<String>) -> ObstacleGameError {
    ObstacleGameError::Setup(text.into())
}

/// The starts and the target of the game.
fn setup(ground: &Ground, a: &ObstacleSpec) -> Result<Setup, ObstacleGameError> {
    let fixture = ground.built();
    let lambda = a
        .lambda
        .or_else(|| fixture.and_then(Fixture::lambda))
        .unwrap_or(DEFAULT_LAMBDA);
    let tree = fixture.and_then(Fixture::tree).map(|t| Arc::new(t.clone()));
    let comb = fixture.and_then(Fixture::comb).map(|c| Arc::new(c.clone()));
    let p0 = a
        .tracker_start
        .or_else(|| fixture.and_then(Fixture::tracker_start))
        .ok_or_else(|| {
            setup_error(
                "--domain games need --tracker-start X,Y (fixtures with a start provide it)",
            )
        })?;
    let script = || -> Result<Vec<Point>, ObstacleGameError> {
        let s = a
            .script
            .as_ref()
            .filter(|s| !s.points.is_empty())
            .ok_or_else(|| setup_error(format!("--target {} needs --script FILE", a.target)))?;
        // A waypoint the target cannot reach would make it stand still for
        // the rest of the game: refused, naming the waypoint.
        for (i, &p) in s.points.iter().enumerate() {
            require_free(ground, &format!("{}: waypoint {}", s.source, i + 1), p)?;
        }
        Ok(s.points.clone())
    };
    // The fixtures' horizons are counted in steps of dt: a bad dt is named
    // before it turns into a bad horizon.
    if !(a.dt.is_finite() && a.dt > 0.0) {
        return Err(setup_error(format!(
            "--dt: dt must be a finite positive number, got {}",
            a.dt
        )));
    }
    // The U-trap's reports lie across thin walls: close in the plane, far
    // along paths. Under the geodesic sensor every one breaks the report
    // rule, so the pairing is refused before the first step.
    if a.target == "u-trap" && a.sensor == "geodesic" {
        return Err(setup_error(
            "--target u-trap reports for the relative (Euclidean-error) sensor: its reports lie \
             across the traps' walls, beyond what --sensor geodesic allows (use --sensor relative)",
        ));
    }
    let (target, q0, horizon): (Box<dyn ObstacleTarget>, Point, Option<f64>) =
        match (a.target.as_str(), &tree, &comb) {
            ("u-trap", Some(t), _) => (
                Box::new(BranchTarget::u_trap(t.clone(), a.sigma)),
                t.branches[0].root,
                Some(t.horizon(a.dt)),
            ),
            ("gadget", Some(t), _) => (
                Box::new(BranchTarget::gadget(t.clone(), a.sigma)),
                t.branches[0].root,
                Some(t.horizon(a.dt)),
            ),
            ("decoy", _, Some(c)) => (
                Box::new(DecoyTarget::new(c.clone(), lambda)),
                c.target_start,
                Some(c.duration),
            ),
            ("u-trap" | "gadget", None, _) => return Err(setup_error(format!(
                "--target {}: needs a tree fixture (--fixture u-trap-lambda.. , phase-gadget-lambda.. or gadget-tree-k3-lambda..)",
                a.target
            ))),
            ("decoy", _, None) => {
                return Err(setup_error(
                    "--target decoy: needs --fixture decoy-comb-lambda..",
                ))
            }
            ("scripted", ..) => {
                let w = script()?;
                let q0 = w[0];
                (Box::new(GeodesicWaypoints::new(w)), q0, None)
            }
            ("flee", ..) => {
                let w = script()?;
                (Box::new(GeodesicFlee { lambda }), w[0], None)
            }
            (other, ..) => return Err(setup_error(format!(
                "--target {other:?}: among obstacles the targets are scripted, flee (both start at the --script's first point), u-trap, gadget and decoy"
            ))),
        };
    let p0_what = if a.tracker_start.is_some() {
        "--tracker-start"
    } else {
        "the tracker's start"
    };
    let q0_what = if matches!(a.target.as_str(), "scripted" | "flee") {
        "the script's first waypoint"
    } else {
        "the target's start"
    };
    for (what, p) in [(p0_what, p0), (q0_what, q0)] {
        require_free(ground, what, p)?;
    }
    Ok(Setup {
        knowledge: tree.as_deref().map(Knowledge::of_tree),
        p0,
        q0,
        target,
        horizon: a.time.or(horizon).unwrap_or(DEFAULT_HORIZON),
        lambda,
    })
}

/// Checks that `p` lies in closed free space of the ground, naming `what`
/// and where the point lies otherwise.
fn require_free(ground: &Ground, what: &str, p: Point) -> Result<(), ObstacleGameError> {
    let location = ground
        .domain
        .try_locate(p)
        .map_err(|error| ObstacleGameError::Locate {
            what: what.to_string(),
            x: p.x,
            y: p.y,
            error,
        })?;
    if matches!(location, PointLocation::Free | PointLocation::Boundary) {
        return Ok(());
    }
    Err(ObstacleGameError::NotFree {
        what: what.to_string(),
        x: p.x,
        y: p.y,
        source_name: ground.source.clone(),
        location: location.description().to_string(),
    })
}

/// The sensor named `name` for `lambda`.
///
/// # Errors
/// A name the obstacle game has no sensor for.
pub fn sensor_by_name(name: &str, lambda: f64) -> Result<ObstacleSensor, ObstacleGameError> {
    match name {
        "relative" => Ok(ObstacleSensor::Euclidean { lambda }),
        "geodesic" => Ok(ObstacleSensor::PathProportional { lambda }),
        other => Err(setup_error(format!(
            "--sensor {other:?}: among obstacles the sensors are relative (Euclidean error) and geodesic"
        ))),
    }
}

/// Sets up and plays one game, every rule checked; `progress` hears
/// (steps done, steps in all).
///
/// # Errors
/// Bad input (named), or a rule violation (naming the step and the rule).
pub fn play(
    ground: &Ground,
    a: &ObstacleSpec,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<ObstacleGame, ObstacleGameError> {
    let Setup {
        p0,
        q0,
        mut target,
        horizon,
        lambda,
        knowledge,
    } = setup(ground, a)?;
    let sensor = sensor_by_name(&a.sensor, lambda)?;
    let mut world = World::with_shared_engine(ground.domain.clone(), ground.engine.clone());
    world.knowledge = knowledge;
    let env = TrackerEnv {
        lambda,
        knowledge: world.knowledge.as_ref(),
    };
    let mut tracker = obstacle::tracker_by_name(&a.tracker, &a.params, &env)?;
    let cfg = ObstacleConfig {
        sensor,
        sigma: a.sigma,
        horizon,
        dt: a.dt,
        capture_radius: 1e-9,
        max_steps: a.max_steps,
        tolerances: Default::default(),
        // Samples capped as in the plane (every step is still checked).
        record_every: record_stride(step_count(horizon, a.dt), a.max_samples),
    };
    // Every parameter checked before the first step (play_obstacles checks
    // again; here the message needs no step number).
    cfg.validate()?;
    let outcome = obstacle::play_obstacles_observed(
        &world,
        &cfg,
        &mut *tracker,
        &mut *target,
        p0,
        q0,
        progress,
    )?;
    Ok(ObstacleGame {
        outcome,
        lambda,
        sensor,
        p0,
        q0,
        horizon,
        record_every: cfg.record_every,
    })
}

/// The phases of a game: the target's where it has them (u-trap, gadget),
/// else ModifiedGreedy's; which of the two; the per-phase rates.
pub fn phases(o: &ObstacleOutcome) -> (&[(f64, f64)], &'static str, Vec<f64>) {
    let (ends, of) = if o.target_phase_ends.is_empty() {
        (&o.tracker_phase_starts, "tracker")
    } else {
        (&o.target_phase_ends, "target")
    };
    let d0 = o.samples.first().map_or(f64::NAN, |s| s.d);
    let start = (of == "target").then_some((0.0, d0));
    let (rates, _) = obstacle::phase_rates(start, ends);
    (ends, of, rates)
}

impl ObstacleGame {
    /// D at the first and last recorded samples, and the last one's time.
    pub fn ends(&self) -> (f64, f64, f64) {
        let s = &self.outcome.samples;
        let d0 = s.first().map_or(f64::NAN, |s| s.d);
        let (t_end, d_end) = s.last().map_or((0.0, f64::NAN), |s| (s.t, s.d));
        (d0, d_end, t_end)
    }

    /// The game as a sweep row's result.
    pub fn finished(&self) -> Finished {
        let (d0, d_end, t_end) = self.ends();
        Finished {
            captured: self.outcome.captured,
            lambda: Some(self.lambda),
            time: self.horizon,
            d0,
            d_end,
            t_end,
            rate: (d_end - d0) / t_end.max(f64::MIN_POSITIVE),
            phase_rates: phases(&self.outcome).2,
            max_rate: None,
            steps_checked: self.outcome.steps_checked,
        }
    }

    /// The summary with the keys of `summary.json`: every parameter, the
    /// starts, `d0`, `d_end`, `rate`, the phases and their rates,
    /// `steps_checked`, `record_every` and the bounds that apply.
    pub fn summary(&self, ground: &Ground, spec: &ObstacleSpec) -> serde_json::Value {
        let o = &self.outcome;
        let (d0, d_end, t_end) = self.ends();
        let (phase_ends, phases_of, phase_rates) = phases(o);
        let (p0, q0, lambda) = (self.p0, self.q0, self.lambda);
        serde_json::json!({
            "schema": 1,
            "version": env!("CARGO_PKG_VERSION"),
            "status": if o.captured { "captured" } else { "ok" },
            "domain": ground.source,
            "fixture": ground.fixture.as_ref().map(|(name, _)| name),
            "tracker": spec.tracker, "target": spec.target, "sensor": self.sensor.name(),
            "lambda": lambda, "sigma": spec.sigma,
            "time": self.horizon, "dt": spec.dt, "seed": null, "dim": 2,
            "tracker_start": [p0.x, p0.y], "target_start": [q0.x, q0.y],
            "d0": d0, "d_end": d_end, "t_end": t_end, "rate": (d_end - d0) / t_end.max(f64::MIN_POSITIVE),
            "phases_of": phases_of,
            "phase_ends": phase_ends.iter().map(|&(t, d)| serde_json::json!({"t": t, "d": d})).collect::<Vec<_>>(),
            "phase_rates": phase_rates,
            "steps_checked": o.steps_checked,
            "record_every": self.record_every,
            "bounds": {
                "modified_greedy_rate": bounds::modified_greedy_rate(lambda),
                "gadget_rate": bounds::gadget_rate(lambda),
                "u_trap_rate": trackability_gadgets::GUARANTEED_RATE,
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_u_trap_game_plays_from_the_fixtures_starts() {
        let ground = Ground::fixture("u-trap-lambda2").unwrap();
        let mut spec = ObstacleSpec::new("greedy", "u-trap");
        spec.dt = 0.01;
        let game = play(&ground, &spec, &mut |_, _| {}).unwrap();
        let f = ground.built().unwrap();
        assert_eq!(Some(game.p0), f.tracker_start());
        assert_eq!(game.lambda, 2.0);
        let s = game.summary(&ground, &spec);
        assert_eq!(s["fixture"], "u-trap-lambda2");
        assert_eq!(s["phases_of"], "target");
        assert_eq!(game.finished().steps_checked, game.outcome.steps_checked);
    }

    #[test]
    fn a_domain_game_needs_a_start_and_a_script() {
        let ground = Ground::fixture("channel-span10-length14").unwrap();
        let spec = ObstacleSpec::new("greedy", "scripted");
        let e = play(&ground, &spec, &mut |_, _| {}).unwrap_err();
        assert!(e.to_string().contains("--tracker-start"), "{e}");
        let mut spec = spec;
        spec.tracker_start = Some(Point::new(0.0, 0.0));
        let e = play(&ground, &spec, &mut |_, _| {}).unwrap_err();
        assert!(e.to_string().contains("needs --script"), "{e}");
        spec.script = Some(Script {
            points: vec![Point::new(5.0, 50.0)],
            source: "w.csv".into(),
        });
        let e = play(&ground, &spec, &mut |_, _| {}).unwrap_err();
        assert!(matches!(e, ObstacleGameError::NotFree { .. }), "{e}");
        assert!(e.to_string().starts_with("w.csv: waypoint 1"), "{e}");
    }

    /// The u-trap target under the geodesic sensor broke the report rule
    /// at step 7 and was reported as a rule violation, as if a player had
    /// cheated: the pairing is refused up front.
    #[test]
    fn the_u_trap_target_is_refused_under_the_geodesic_sensor() {
        let ground = Ground::fixture("u-trap-lambda8").unwrap();
        let mut spec = ObstacleSpec::new("modified-greedy", "u-trap");
        spec.sensor = "geodesic".into();
        let e = play(&ground, &spec, &mut |_, _| {}).unwrap_err();
        assert!(matches!(e, ObstacleGameError::Setup(_)), "{e}");
        assert!(e.to_string().contains("use --sensor relative"), "{e}");
    }

    #[test]
    fn plane_options_and_unknown_sensors_are_refused() {
        let e = refuse_plane_options(|o| o == "--seed").unwrap_err();
        assert!(e.to_string().starts_with("--seed does not apply"), "{e}");
        assert!(refuse_plane_options(|_| false).is_ok());
        assert!(sensor_by_name("absolute", 2.0).is_err());
    }
}
