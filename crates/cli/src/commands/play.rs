//! `trackability play`: one game, its trajectory and summary.

use crate::format::{num, read_script};
use crate::output::{outln, RunFolder};
use crate::pictures::game;
use crate::Outcome;
use anyhow::{bail, Context, Result};
use std::path::PathBuf;
use trackability_game::obstacle_game::{self, ObstacleGame, ObstacleSpec};
use trackability_game::plane_game;
use trackability_game::trajectory::Trajectory;
use trackability_game::{bounds, sensor::Sensor, simulation::GameConfig, tracker};

/// Arguments of `trackability play`.
#[derive(clap::Args, Debug)]
pub(crate) struct PlayArgs {
    /// Domain file: plays the game among its obstacles (targets scripted
    /// with --script and flee; sensors relative and geodesic; the tracker
    /// starts at --tracker-start).
    #[arg(long, conflicts_with = "fixture")]
    domain: Option<PathBuf>,
    #[command(flatten)]
    tracker_args: super::TrackerArgs,
    #[command(flatten)]
    read: super::ReadArgs,
    /// A generated environment by name (those `trackability fixtures`
    /// writes, built in memory): the tracker starts at its start, the
    /// target at its first junction; targets u-trap and gadget (trees),
    /// decoy (comb), flee, scripted. lambda defaults to the fixture's, the
    /// horizon to the target's schedule.
    #[arg(long)]
    fixture: Option<String>,
    /// The tracker's start `X,Y` in an obstacle game (--domain).
    #[arg(long, allow_hyphen_values = true)]
    tracker_start: Option<String>,
    /// Tracker: greedy, modified-greedy, predictive, averaging; among
    /// obstacles also delayed-greedy (--wait W; on tree and trap fixtures
    /// the first phase's duration by default), junction-wait and
    /// best-response (tree and trap fixtures only: they read the junctions
    /// and branches).
    #[arg(long)]
    tracker: String,
    /// Target: phase, tangent, flee, random-walk, scripted (with --script);
    /// among obstacles also u-trap, gadget and decoy.
    #[arg(long)]
    target: String,
    /// Sensor: exact, relative, absolute; geodesic among obstacles.
    #[arg(long)]
    sensor: String,
    /// Localization precision lambda >= 1 (relative and geodesic sensors;
    /// default 2, or the fixture's).
    #[arg(long, allow_hyphen_values = true)]
    lambda: Option<f64>,
    /// Absolute error bound eps > 0 (absolute sensor; default 1).
    #[arg(long, allow_hyphen_values = true)]
    eps: Option<f64>,
    /// Tracker speed sigma > 0 (the target's is 1).
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    sigma: f64,
    /// Phase target's alpha (default alpha_max(lambda, sigma)).
    #[arg(long, allow_hyphen_values = true)]
    alpha: Option<f64>,
    /// Initial distance d0 > 0 (the unobstructed game; default 1).
    #[arg(long, allow_hyphen_values = true)]
    d0: Option<f64>,
    /// Horizon T (default 100, or the branch target's schedule on a
    /// fixture).
    #[arg(long, allow_hyphen_values = true)]
    time: Option<f64>,
    /// Time step dt (0 < dt <= T).
    #[arg(long, default_value_t = 0.01, allow_hyphen_values = true)]
    dt: f64,
    /// Seed of the random reports and walks (the unobstructed game, whose
    /// sensors and targets draw; default 0).
    #[arg(long)]
    seed: Option<u64>,
    /// Dimension of the unobstructed game: 2 or 3 (default 2).
    #[arg(long)]
    dim: Option<usize>,
    /// Waypoints of the scripted target: CSV with header x,y (or x,y,z).
    #[arg(long)]
    script: Option<PathBuf>,
    /// Output folder for trajectory.csv and summary.json.
    #[arg(long, default_value = "out/play")]
    out: PathBuf,
    /// Most simulated steps, the target's forward simulations included: a
    /// game that needs more is refused before it starts, or stopped.
    #[arg(long, default_value_t = trackability_game::simulation::DEFAULT_MAX_STEPS)]
    max_steps: u64,
    /// Most rows of trajectory.csv of a game (plane or obstacles): a longer
    /// game is recorded every k-th step (phase ends and the final state
    /// always), k given on stderr and in summary.json as `record_every`.
    #[arg(long, default_value_t = trackability_game::simulation::DEFAULT_MAX_SAMPLES)]
    max_samples: u64,
    /// Print only the summary JSON on stdout.
    #[arg(long)]
    json: bool,
    /// What to write beside summary.json: csv (trajectory.csv) or geojson
    /// (trajectory.csv and game.geojson: the tracker's and the target's
    /// paths as LineStrings and the reports as a MultiPoint, `player` in
    /// their properties, z in three dimensions).
    #[arg(long, value_enum, default_value_t = GameFormat::Csv)]
    format: GameFormat,
    /// Also write replay.html: a self-contained replay of the game.
    #[arg(long)]
    html: bool,
}

impl PlayArgs {
    fn lambda(&self) -> f64 {
        self.lambda.unwrap_or(2.0)
    }

    fn time(&self) -> f64 {
        self.time.unwrap_or(100.0)
    }

    fn eps(&self) -> f64 {
        self.eps.unwrap_or(1.0)
    }

    fn d0(&self) -> f64 {
        self.d0.unwrap_or(1.0)
    }

    fn seed(&self) -> u64 {
        self.seed.unwrap_or(0)
    }
}

pub(crate) fn run(a: PlayArgs) -> Result<Outcome> {
    if a.max_samples == 0 {
        bail!("--max-samples must be at least 1");
    }
    if a.fixture.is_some() || a.domain.is_some() {
        obstacle_game::refuse_plane_options(|option| match option {
            "--d0" => a.d0.is_some(),
            "--seed" => a.seed.is_some(),
            "--dim" => a.dim.is_some(),
            "--eps" => a.eps.is_some(),
            "--alpha" => a.alpha.is_some(),
            _ => false,
        })?;
        return play_obstacles(&a);
    }
    let sensor = plane_game::sensor_by_name(&a.sensor, a.lambda(), a.eps())?;
    // The tracker is built (and its name and parameters checked) before
    // anything runs.
    tracker::by_name::<2>(&a.tracker, &a.tracker_args.params()).context("--tracker")?;
    let cfg = GameConfig {
        sensor,
        sigma: a.sigma,
        d0: a.d0(),
        horizon: a.time(),
        dt: a.dt,
        max_steps: a.max_steps,
        ..GameConfig::default()
    };
    cfg.validate()?;
    let steps = trackability_game::simulation::step_count(cfg.horizon, cfg.dt);
    let stride = trackability_game::simulation::record_stride(steps, a.max_samples);
    let cfg = GameConfig {
        record_every: usize::try_from(stride).unwrap_or(usize::MAX),
        ..cfg
    };
    announce_stride(stride, steps, a.max_samples);
    if let Some(al) = a.alpha {
        if !(al.is_finite() && al > 0.0 && al <= 1.0) {
            bail!("--alpha must be in (0, 1], got {al}");
        }
    }
    match a.dim.unwrap_or(2) {
        2 => play_dim::<2>(&a, &cfg),
        3 => play_dim::<3>(&a, &cfg),
        d => bail!("--dim must be 2 or 3, got {d}"),
    }
}

/// Says on stderr when trajectory.csv keeps one step in `stride`.
fn announce_stride(stride: u64, steps: u64, max_samples: u64) {
    if stride > 1 {
        eprintln!(
            "trajectory.csv: one row every {stride} steps of {steps} (--max-samples {max_samples})"
        );
    }
}

/// The players of a plane game as the command line names them (the
/// script read from its file when the target is scripted).
pub(crate) fn players<const D: usize>(
    tracker: &str,
    params: trackability_game::strategy::TrackerParams,
    target: &str,
    alpha: Option<f64>,
    seed: u64,
    script: Option<&PathBuf>,
) -> Result<plane_game::Players<D>> {
    let script = match (target, script) {
        ("scripted", Some(path)) => Some(read_script::<D>(path)?),
        _ => None,
    };
    Ok(plane_game::Players {
        tracker: tracker.into(),
        params,
        target: target.into(),
        alpha,
        seed,
        script,
    })
}

/// What `play` writes beside summary.json.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum GameFormat {
    /// trajectory.csv.
    Csv,
    /// trajectory.csv and game.geojson.
    Geojson,
}

/// Writes trajectory.csv, and game.geojson with `--format geojson`.
/// game.geojson carries a GeoJSON domain file's `crs` member.
pub(crate) fn write_trajectory(
    run: &RunFolder,
    trajectory: &Trajectory,
    format: GameFormat,
    crs: Option<&serde_json::Value>,
) -> Result<()> {
    run.write("trajectory.csv", game::trajectory_csv(trajectory))?;
    if format == GameFormat::Geojson {
        let doc =
            crate::geojson_out::collection(crate::geojson_out::game_features(trajectory), crs);
        run.write("game.geojson", format!("{doc}\n"))?;
    }
    Ok(())
}

fn play_dim<const D: usize>(a: &PlayArgs, cfg: &GameConfig) -> Result<Outcome> {
    let mut bar = crate::output::StepProgress::default();
    let players = players::<D>(
        &a.tracker,
        a.tracker_args.params(),
        &a.target,
        a.alpha,
        a.seed(),
        a.script.as_ref(),
    )?;
    let (o, alpha_played) =
        plane_game::play_named(&players, cfg, &mut |done, total| bar.update(done, total))?;
    drop(bar);
    let run = RunFolder::create(&a.out)?;
    let trajectory = Trajectory::of_plane(&o);
    write_trajectory(&run, &trajectory, a.format, None)?;
    let summary = plane_game::plane_summary(&players, cfg, &o, alpha_played, Some(a.seed()));
    let (d_end, t_end) = (o.d_end(), o.samples.last().map_or(cfg.horizon, |s| s.t));
    run.write("summary.json", serde_json::to_string_pretty(&summary)?)?;
    write_pictures(&run, a, cfg, &trajectory, alpha_played)?;
    run.commit()?;
    if a.json {
        outln!("{summary}")?;
    } else {
        outln!(
            "{} vs {} ({} sensor): D {} -> {} over t = {}, rate {}; {} phases; {} steps checked; wrote {}",
            a.tracker,
            a.target,
            cfg.sensor.name(),
            num(cfg.d0),
            num(d_end),
            num(t_end),
            num((d_end - cfg.d0) / t_end),
            o.phase_ends.len(),
            o.steps_checked,
            a.out.display()
        )?;
    }
    Ok(Outcome::Ok)
}

/// game.svg (trajectories, reports, error disks), distance.svg (D(t) with
/// the bounds that apply) and, with --html, replay.html.
fn write_pictures(
    run: &RunFolder,
    a: &PlayArgs,
    cfg: &GameConfig,
    trajectory: &Trajectory,
    alpha: Option<f64>,
) -> Result<()> {
    let title = format!(
        "{} vs {}, {} sensor{}",
        a.tracker,
        a.target,
        cfg.sensor.name(),
        cfg.sensor
            .lambda()
            .map_or(String::new(), |l| format!(", lambda {l}"))
    );
    let radius = |d: f64| cfg.sensor.radius(d);
    run.write("game.svg", game::game_svg(trajectory, radius, &title))?;
    let mut lines = Vec::new();
    if let Sensor::Relative { lambda } = cfg.sensor {
        lines.push(game::BoundLine {
            label: "D0 + t (1 - sqrt(1 - 1/lambda^2)): GreedyTrack's upper bound".into(),
            rate: bounds::greedy_rate(lambda),
            color: game::UPPER,
        });
        if let Some(al) = alpha.filter(|_| a.target == "phase") {
            lines.push(game::BoundLine {
                label: format!("D0 + t * per-phase lower bound (alpha {al:.3})"),
                rate: bounds::phase_rate(lambda, al, cfg.sigma),
                color: game::LOWER,
            });
        }
    }
    run.write(
        "distance.svg",
        game::distance_svg(trajectory, "D(t) measured", &lines, &title)?,
    )?;
    if a.html {
        run.write("replay.html", game::replay(trajectory, radius, &title))?;
    }
    Ok(())
}

/// The game among obstacles: a domain file or a fixture.
fn play_obstacles(a: &PlayArgs) -> Result<Outcome> {
    use super::obstacle_game as og;
    let (ground, crs) = match (&a.domain, &a.fixture) {
        (Some(path), _) => og::file_ground(path, &a.read)?,
        (None, Some(name)) => (obstacle_game::Ground::fixture(name)?, None),
        (None, None) => bail!("an obstacle game needs --domain FILE or --fixture NAME"),
    };
    let tracker_start = a
        .tracker_start
        .as_deref()
        .map(|s| crate::format::parse_point(s, "--tracker-start"))
        .transpose()?;
    let spec = ObstacleSpec {
        tracker: a.tracker.clone(),
        target: a.target.clone(),
        sensor: a.sensor.clone(),
        lambda: a.lambda,
        sigma: a.sigma,
        dt: a.dt,
        time: a.time,
        script: og::script(a.script.as_ref())?,
        tracker_start,
        max_steps: a.max_steps,
        params: a.tracker_args.params(),
        max_samples: a.max_samples,
    };
    let game = og::run(&ground, &spec)?;
    let ObstacleGame {
        outcome: o,
        lambda,
        sensor,
        horizon,
        record_every,
        ..
    } = &game;
    let (lambda, sensor) = (*lambda, *sensor);
    let (domain, source) = (ground.domain.clone(), &ground.source);
    announce_stride(
        *record_every,
        trackability_game::simulation::step_count(*horizon, a.dt),
        a.max_samples,
    );
    let run = RunFolder::create(&a.out)?;
    // Phases: the target's where it has them (u-trap, gadget), else
    // ModifiedGreedy's.
    let (phase_ends, _, _) = obstacle_game::phases(o);
    let trajectory = Trajectory::of_obstacles(o, domain.clone(), phase_ends.to_vec());
    write_trajectory(&run, &trajectory, a.format, crs.as_ref())?;
    let summary = game.summary(&ground, &spec);
    let (d0, d_end, t_end) = game.ends();
    run.write("summary.json", serde_json::to_string_pretty(&summary)?)?;
    let title = format!(
        "{} vs {} on {source}, {} sensor, lambda {}",
        a.tracker,
        a.target,
        sensor.name(),
        lambda
    );
    let radius = |d: f64| d / lambda;
    run.write("game.svg", game::game_svg(&trajectory, radius, &title))?;
    let mut lines = Vec::new();
    if a.tracker == "modified-greedy" {
        lines.push(game::BoundLine {
            label: "D0 + 2t/(lambda + 1): ModifiedGreedy's upper bound".into(),
            rate: bounds::modified_greedy_rate(lambda),
            color: game::UPPER,
        });
    }
    match a.target.as_str() {
        "gadget" => lines.push(game::BoundLine {
            label: "D0 + t/(2 + 2 lambda): the gadget target's lower bound".into(),
            rate: bounds::gadget_rate(lambda),
            color: game::LOWER,
        }),
        "u-trap" => lines.push(game::BoundLine {
            label: "D0 + t/2: the U-trap chain's guarantee".into(),
            rate: trackability_gadgets::GUARANTEED_RATE,
            color: game::LOWER,
        }),
        _ => {}
    }
    run.write(
        "distance.svg",
        game::distance_svg(&trajectory, "D(t), geodesic", &lines, &title)?,
    )?;
    if a.html {
        run.write("replay.html", game::replay(&trajectory, radius, &title))?;
    }
    run.commit()?;
    if a.json {
        outln!("{summary}")?;
    } else {
        outln!(
            "{} vs {} on {source}: geodesic D {} -> {} over t = {}; {} steps checked; wrote {}",
            a.tracker,
            a.target,
            num(d0),
            num(d_end),
            num(t_end),
            o.steps_checked,
            a.out.display()
        )?;
    }
    Ok(Outcome::Ok)
}
