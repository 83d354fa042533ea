//! The game among obstacles, shared by `play` and `sweep`: on a domain file
//! or a fixture (built once, shared by the runs on it), with the targets,
//! trackers and sensors of the obstacle game.

use crate::catalog::{self, Environment, Fixture};
use crate::format::num;
use crate::format::read_script;
use anyhow::{anyhow, bail, Context, Result};
use std::path::PathBuf;
use std::sync::Arc;
use trackability_game::obstacle::{self, ObstacleConfig, ObstacleOutcome, ObstacleSensor, World};
use trackability_geometry::{Domain, Point, PointLocation};

/// What the game is played on.
pub(crate) enum Ground {
    /// A domain file and how to read it.
    File(PathBuf, super::ReadArgs),
    /// A built fixture and its name.
    Fixture(String, Arc<Fixture>),
}

impl Ground {
    /// The fixture `name`, built.
    pub(crate) fn fixture(name: &str) -> Result<Self> {
        let f = catalog::build(name).context("--fixture")?;
        Ok(Ground::Fixture(name.to_string(), Arc::new(f)))
    }
}

/// The options of the unobstructed game that an obstacle game has no use
/// for, and why: given there, each is an error, never silently ignored.
const PLANE_ONLY: [(&str, &str); 5] = [
    ("--d0", "D(0) is the distance between the starts"),
    ("--seed", "the obstacle game draws nothing at random"),
    ("--dim", "the obstacle game is planar"),
    ("--eps", "its sensors are relative and geodesic"),
    ("--alpha", "alpha belongs to the plane's phase target"),
];

/// Refuses the first plane-only option that `given` says was given.
pub(crate) fn refuse_plane_options(given: impl Fn(&str) -> bool) -> Result<()> {
    match PLANE_ONLY.iter().find(|(option, _)| given(option)) {
        Some((option, why)) => {
            bail!("{option} does not apply to an obstacle game (--domain or --fixture): {why}")
        }
        None => Ok(()),
    }
}

/// Who plays, and how (the options of `play` for obstacle games).
#[derive(Clone, Debug)]
pub(crate) struct ObstacleSpec {
    pub tracker: String,
    pub target: String,
    pub sensor: String,
    pub lambda: Option<f64>,
    pub sigma: f64,
    pub dt: f64,
    pub time: Option<f64>,
    pub script: Option<PathBuf>,
    pub tracker_start: Option<String>,
    pub max_steps: u64,
    pub params: trackability_game::strategy::TrackerParams,
    /// Most recorded samples (`--max-samples`).
    pub max_samples: u64,
}

/// A game played.
pub(crate) struct ObstacleGame {
    pub outcome: ObstacleOutcome,
    pub domain: Arc<Domain>,
    pub source: String,
    /// A GeoJSON domain file's `crs` member.
    pub crs: Option<serde_json::Value>,
    pub lambda: f64,
    pub sensor: ObstacleSensor,
    pub p0: Point,
    pub q0: Point,
    pub horizon: f64,
    /// The recording stride the game used.
    pub record_every: u64,
}

/// What an obstacle game is played on, and by whom.
struct ObstacleSetup {
    domain: Arc<Domain>,
    source: String,
    /// A GeoJSON domain file's `crs` member, for game.geojson.
    crs: Option<serde_json::Value>,
    p0: Point,
    q0: Point,
    target: Box<dyn trackability_game::obstacle::ObstacleTarget>,
    horizon: f64,
    lambda: f64,
    /// What the environment tells trackers (a tree fixture's junctions
    /// and ends).
    knowledge: Option<trackability_game::obstacle::Knowledge>,
}

/// The environment, the starts and the target of `--domain` or
/// `--fixture`.
fn setup(ground: &Ground, a: &ObstacleSpec) -> Result<ObstacleSetup> {
    use trackability_game::branch_target::BranchTarget;
    use trackability_game::decoy_target::DecoyTarget;
    use trackability_game::obstacle::GeodesicFlee;
    let (domain, source, crs, fixture) = match ground {
        Ground::File(path, read) => {
            let input = super::load_input(path, read)?;
            (input.domain, path.display().to_string(), input.crs, None)
        }
        Ground::Fixture(name, f) => (
            f.domain(),
            format!("fixture {name}"),
            None,
            Some(f.as_ref()),
        ),
    };
    let lambda = a
        .lambda
        .or_else(|| fixture.as_ref().and_then(|f| f.lambda()))
        .unwrap_or(2.0);
    let tree = fixture
        .as_ref()
        .and_then(|f| f.tree())
        .map(|t| Arc::new(t.clone()));
    let comb = match fixture.as_ref().map(|f| &f.env) {
        Some(Environment::Comb(c, _)) => Some(Arc::new(c.clone())),
        _ => None,
    };
    let tracker_start = match a.tracker_start.as_deref() {
        Some(s) => Some(crate::format::parse_point(s, "--tracker-start")?),
        None => tree
            .as_ref()
            .map(|t| t.start)
            .or(comb.as_ref().map(|c| c.start)),
    };
    let p0 = tracker_start.ok_or_else(|| {
        anyhow!("--domain games need --tracker-start X,Y (fixtures with a start provide it)")
    })?;
    let script = || -> Result<Vec<Point>> {
        let path = a
            .script
            .as_ref()
            .ok_or_else(|| anyhow!("--target {} needs --script FILE", a.target))?;
        let pts: Vec<Point> = read_script::<2>(path)?
            .iter()
            .map(|v| Point::new(v[0], v[1]))
            .collect();
        // A waypoint the target cannot reach would make it stand still for
        // the rest of the game: refused, naming the waypoint.
        for (i, &p) in pts.iter().enumerate() {
            require_free(
                &domain,
                &source,
                &format!("{}: waypoint {}", path.display(), i + 1),
                p,
            )?;
        }
        Ok(pts)
    };
    // The fixtures' horizons are counted in steps of dt: a bad dt is named
    // before it turns into a bad horizon.
    if !(a.dt.is_finite() && a.dt > 0.0) {
        bail!("--dt: dt must be a finite positive number, got {}", a.dt);
    }
    let (target, q0, horizon): (Box<dyn obstacle::ObstacleTarget>, Point, Option<f64>) =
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
            ("u-trap" | "gadget", None, _) => bail!(
                "--target {}: needs a tree fixture (--fixture u-trap-lambda.. , phase-gadget-lambda.. or gadget-tree-k3-lambda..)",
                a.target
            ),
            ("decoy", _, None) => bail!("--target decoy: needs --fixture decoy-comb-lambda.."),
            ("scripted", ..) => {
                let w = script()?;
                let q0 = w[0];
                (Box::new(obstacle::GeodesicWaypoints::new(w)), q0, None)
            }
            ("flee", ..) => {
                let w = script()?;
                (Box::new(GeodesicFlee { lambda }), w[0], None)
            }
            (other, ..) => bail!(
                "--target {other:?}: among obstacles the targets are scripted, flee (both start at the --script's first point), u-trap, gadget and decoy"
            ),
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
        require_free(&domain, &source, what, p)?;
    }
    Ok(ObstacleSetup {
        knowledge: tree
            .as_ref()
            .map(|t| trackability_game::obstacle::Knowledge::of_tree(t)),
        domain,
        source,
        crs,
        p0,
        q0,
        target,
        horizon: a.time.or(horizon).unwrap_or(100.0),
        lambda,
    })
}

/// Checks that `p` lies in closed free space of the domain (`source` names
/// it), naming `what` and where the point lies otherwise.
fn require_free(domain: &Domain, source: &str, what: &str, p: Point) -> Result<()> {
    let (x, y) = (num(p.x), num(p.y));
    let location = domain
        .try_locate(p)
        .with_context(|| format!("{what} ({x}, {y})"))?;
    if !matches!(location, PointLocation::Free | PointLocation::Boundary) {
        bail!(
            "{what} ({x}, {y}) is not in free space of {source}: it is {}",
            location.description()
        );
    }
    Ok(())
}

/// Sets up and plays one game, every rule checked.
///
/// # Errors
/// Bad input (named), or a rule violation (naming the step and the rule).
pub(crate) fn run(ground: &Ground, a: &ObstacleSpec) -> Result<ObstacleGame> {
    let setup = setup(ground, a)?;
    let lambda = setup.lambda;
    let sensor = match a.sensor.as_str() {
        "relative" => ObstacleSensor::Euclidean { lambda },
        "geodesic" => ObstacleSensor::PathProportional { lambda },
        other => bail!("--sensor {other:?}: among obstacles the sensors are relative (Euclidean error) and geodesic"),
    };
    let ObstacleSetup {
        domain,
        source,
        crs,
        p0,
        q0,
        mut target,
        horizon,
        knowledge,
        ..
    } = setup;
    let mut world = World::new(domain.clone());
    world.knowledge = knowledge;
    let env = obstacle::TrackerEnv {
        lambda,
        knowledge: world.knowledge.as_ref(),
    };
    let mut tracker =
        obstacle::tracker_by_name(&a.tracker, &a.params, &env).context("--tracker")?;
    let cfg = ObstacleConfig {
        sensor,
        sigma: a.sigma,
        horizon,
        dt: a.dt,
        capture_radius: 1e-9,
        max_steps: a.max_steps,
        tolerances: Default::default(),
        // Samples capped as in the plane (every step is still checked).
        record_every: trackability_game::simulation::record_stride(
            trackability_game::simulation::step_count(horizon, a.dt),
            a.max_samples,
        ),
    };
    // Every parameter checked before the first step (play_obstacles checks
    // again; here the message needs no step number).
    cfg.validate()?;
    let mut bar = crate::output::StepProgress::default();
    let outcome = obstacle::play_obstacles_observed(
        &world,
        &cfg,
        &mut *tracker,
        &mut *target,
        p0,
        q0,
        &mut |done, total| bar.update(done, total),
    )
    .context("rule violation")?;
    drop(bar);
    Ok(ObstacleGame {
        outcome,
        domain,
        source,
        crs,
        lambda,
        sensor,
        p0,
        q0,
        horizon,
        record_every: cfg.record_every,
    })
}

/// The phases of a game: the target's where it has them (u-trap,
/// gadget), else ModifiedGreedy's; which of the two; the per-phase rates.
pub(crate) fn phases(o: &ObstacleOutcome) -> (&[(f64, f64)], &'static str, Vec<f64>) {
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
