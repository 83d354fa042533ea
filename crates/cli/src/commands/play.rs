//! `trackability play`: one game, its trajectory and summary.

use crate::format::num;
use crate::Outcome;
use anyhow::{anyhow, bail, Context, Result};
use std::fmt::Write as _;
use std::path::PathBuf;
use trackability_game::reproduce::run_game;
use trackability_game::sensor::ReportPolicy;
use trackability_game::target::{Flee, Phase, RandomWalk, Scripted, Tangent, Target};
use trackability_game::{bounds, tracker, GameConfig, Sensor, Vector};

/// Arguments of `trackability play`.
#[derive(clap::Args, Debug)]
pub(crate) struct PlayArgs {
    /// Domain file: plays the game among its obstacles (trackers greedy and
    /// modified-greedy, target scripted with --script, sensors relative and
    /// geodesic; the tracker starts at --tracker-start).
    #[arg(long, conflicts_with = "fixture")]
    domain: Option<PathBuf>,
    /// A named fixture for the obstacle game (not available yet: issue 4).
    #[arg(long)]
    fixture: Option<String>,
    /// The tracker's start `X,Y` in an obstacle game (--domain).
    #[arg(long, allow_hyphen_values = true)]
    tracker_start: Option<String>,
    /// Tracker: greedy, modified-greedy, predictive, averaging.
    #[arg(long)]
    tracker: String,
    /// Target: phase, tangent, flee, random-walk, scripted (with --script).
    #[arg(long)]
    target: String,
    /// Sensor: exact, relative, absolute (geodesic: obstacle game only).
    #[arg(long)]
    sensor: String,
    /// Localization precision lambda >= 1 (relative sensor).
    #[arg(long, default_value_t = 2.0, allow_hyphen_values = true)]
    lambda: f64,
    /// Absolute error bound eps > 0 (absolute sensor).
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    eps: f64,
    /// Tracker speed sigma > 0 (the target's is 1).
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    sigma: f64,
    /// Phase target's alpha (default alpha_max(lambda, sigma)).
    #[arg(long, allow_hyphen_values = true)]
    alpha: Option<f64>,
    /// Initial distance d0 > 0.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    d0: f64,
    /// Horizon T.
    #[arg(long, default_value_t = 100.0, allow_hyphen_values = true)]
    time: f64,
    /// Time step dt (0 < dt <= T).
    #[arg(long, default_value_t = 0.01, allow_hyphen_values = true)]
    dt: f64,
    /// Seed of the random reports and walks.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Dimension of the unobstructed game: 2 or 3.
    #[arg(long, default_value_t = 2)]
    dim: usize,
    /// Waypoints of the scripted target: CSV with header x,y (or x,y,z).
    #[arg(long)]
    script: Option<PathBuf>,
    /// Output folder for trajectory.csv and summary.json.
    #[arg(long, default_value = "out/play")]
    out: PathBuf,
    /// Print only the summary JSON on stdout.
    #[arg(long)]
    json: bool,
    /// Also write replay.html: a self-contained replay of the game.
    #[arg(long)]
    html: bool,
}

pub(crate) fn run(a: PlayArgs) -> Result<Outcome> {
    if a.fixture.is_some() {
        bail!("--fixture: the gadget fixtures are not built yet (issue 4); use --domain FILE");
    }
    if let Some(domain) = &a.domain {
        return play_obstacles(&a, domain);
    }
    let sensor = make_sensor(&a.sensor, a.lambda, a.eps)?;
    if !tracker::TRACKERS.contains(&a.tracker.as_str()) {
        bail!(
            "--tracker: unknown tracker {:?} (expected one of {})",
            a.tracker,
            tracker::TRACKERS.join(", ")
        );
    }
    let cfg = GameConfig {
        sensor,
        sigma: a.sigma,
        d0: a.d0,
        horizon: a.time,
        dt: a.dt,
        ..GameConfig::default()
    };
    cfg.validate().map_err(|e| anyhow!("{e}"))?;
    if let Some(al) = a.alpha {
        if !(al.is_finite() && al > 0.0 && al <= 1.0) {
            bail!("--alpha must be in (0, 1], got {al}");
        }
    }
    match a.dim {
        2 => play_dim::<2>(&a, &cfg),
        3 => play_dim::<3>(&a, &cfg),
        d => bail!("--dim must be 2 or 3, got {d}"),
    }
}

fn read_script<const D: usize>(path: &PathBuf) -> Result<Vec<Vector<D>>> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("{}: cannot read", path.display()))?;
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || (i == 0 && line.starts_with('x')) {
            continue;
        }
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != D {
            bail!(
                "{}: line {}: expected {D} comma-separated coordinates, found {}",
                path.display(),
                i + 1,
                f.len()
            );
        }
        let mut v = Vector::<D>::zeros();
        for (k, s) in f.iter().enumerate() {
            v[k] = s
                .trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    anyhow!(
                        "{}: line {}: {:?} is not a finite number",
                        path.display(),
                        i + 1,
                        s
                    )
                })?;
        }
        out.push(v);
    }
    if out.is_empty() {
        bail!("{}: no waypoints", path.display());
    }
    Ok(out)
}

/// The target named on the command line, in R^D.
pub(crate) fn make_target<const D: usize>(
    name: &str,
    alpha: Option<f64>,
    seed: u64,
    script: Option<&PathBuf>,
) -> Result<Box<dyn Target<D>>> {
    Ok(match name {
        "phase" => Box::new(Phase::<D>::new(alpha)),
        "tangent" => Box::new(Tangent),
        "flee" => Box::new(Flee::new(ReportPolicy::Uniform, seed)),
        "random-walk" => Box::new(RandomWalk::<D>::new(ReportPolicy::Uniform, seed)),
        "scripted" => {
            let path = script.ok_or_else(|| anyhow!("--target scripted needs --script FILE"))?;
            Box::new(Scripted::<D>::new(read_script::<D>(path)?, ReportPolicy::Uniform, seed))
        }
        "u-trap" | "gadget" => bail!("--target {name}: an obstacle-game target (issue 4)"),
        other => bail!("--target: unknown target {other:?} (expected phase, tangent, flee, random-walk, scripted, u-trap or gadget)"),
    })
}

/// The sensor named on the command line.
pub(crate) fn make_sensor(name: &str, lambda: f64, eps: f64) -> Result<Sensor> {
    Ok(match name {
        "exact" => Sensor::Exact,
        "relative" => Sensor::Relative { lambda },
        "absolute" => Sensor::Absolute { eps },
        "geodesic" => {
            bail!("--sensor geodesic needs obstacles (--domain), which come with issue 4")
        }
        other => bail!(
            "--sensor: unknown sensor {other:?} (expected exact, relative, geodesic or absolute)"
        ),
    })
}

/// Plays one game in R^D: the outcome and the alpha played.
pub(crate) fn play_one<const D: usize>(
    tracker_name: &str,
    target_name: &str,
    alpha: Option<f64>,
    seed: u64,
    script: Option<&PathBuf>,
    cfg: &GameConfig,
) -> Result<(trackability_game::Outcome<D>, Option<f64>)> {
    let mut target = make_target::<D>(target_name, alpha, seed, script)?;
    let mut tr = tracker::by_name::<D>(tracker_name).ok_or_else(|| {
        anyhow!(
            "--tracker: unknown tracker {tracker_name:?} (expected one of {})",
            tracker::TRACKERS.join(", ")
        )
    })?;
    let o =
        run_game::<D>(cfg, &mut *tr, &mut *target).map_err(|e| anyhow!("rule violation: {e}"))?;
    Ok((o, target.alpha()))
}

fn play_dim<const D: usize>(a: &PlayArgs, cfg: &GameConfig) -> Result<Outcome> {
    let (o, alpha_played) = play_one::<D>(
        &a.tracker,
        &a.target,
        a.alpha,
        a.seed,
        a.script.as_ref(),
        cfg,
    )?;
    // Trajectory.
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("{}: cannot create", a.out.display()))?;
    let mut csv = String::from(if D == 3 {
        "t,px,py,qx,qy,ox,oy,d,pz,qz,oz\n"
    } else {
        "t,px,py,qx,qy,ox,oy,d\n"
    });
    for s in &o.samples {
        let _ = write!(
            csv,
            "{},{},{},{},{},{},{},{}",
            num(s.t),
            num(s.p[0]),
            num(s.p[1]),
            num(s.q[0]),
            num(s.q[1]),
            num(s.o[0]),
            num(s.o[1]),
            num(s.d)
        );
        if D == 3 {
            let _ = write!(csv, ",{},{},{}", num(s.p[2]), num(s.q[2]), num(s.o[2]));
        }
        csv.push('\n');
    }
    let traj = a.out.join("trajectory.csv");
    std::fs::write(&traj, csv).with_context(|| format!("{}: cannot write", traj.display()))?;
    // Summary.
    let d_end = o.d_end();
    let t_end = o.samples.last().map_or(cfg.horizon, |s| s.t);
    let mut applicable = serde_json::Map::new();
    if let Sensor::Relative { lambda } = cfg.sensor {
        applicable.insert("greedy_rate".into(), bounds::greedy_rate(lambda).into());
        applicable.insert("sigma_star".into(), bounds::sigma_star(lambda).into());
        if a.target == "phase" {
            let alpha = alpha_played.unwrap_or(0.0);
            applicable.insert("alpha".into(), alpha.into());
            applicable.insert(
                "phase_rate".into(),
                bounds::phase_rate(lambda, alpha, cfg.sigma).into(),
            );
        }
    }
    let summary = serde_json::json!({
        "schema": 1,
        "version": env!("CARGO_PKG_VERSION"),
        "status": if o.captured { "captured" } else { "ok" },
        "tracker": a.tracker,
        "target": a.target,
        "sensor": cfg.sensor.name(),
        "lambda": cfg.sensor.lambda(),
        "eps": match cfg.sensor { Sensor::Absolute { eps } => Some(eps), _ => None },
        "sigma": cfg.sigma,
        "alpha": alpha_played,
        "d0": cfg.d0,
        "time": cfg.horizon,
        "dt": cfg.dt,
        "seed": a.seed,
        "dim": D,
        "d_end": d_end,
        "t_end": t_end,
        "rate": (d_end - cfg.d0) / t_end,
        "phase_ends": o.phase_ends.iter().map(|&(t, d)| serde_json::json!({"t": t, "d": d})).collect::<Vec<_>>(),
        "phase_rates": o.phase_rates(cfg.d0),
        "steps_checked": o.steps_checked,
        "bounds": applicable,
    });
    let path = a.out.join("summary.json");
    std::fs::write(&path, serde_json::to_string_pretty(&summary)?)
        .with_context(|| format!("{}: cannot write", path.display()))?;
    write_pictures(a, cfg, &o, alpha_played)?;
    if a.json {
        println!("{summary}");
    } else {
        println!(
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
        );
    }
    Ok(Outcome::Ok)
}

/// game.svg (trajectories, reports, error disks), distance.svg (D(t) with
/// the bounds that apply) and, with --html, replay.html.
fn write_pictures<const D: usize>(
    a: &PlayArgs,
    cfg: &GameConfig,
    o: &trackability_game::Outcome<D>,
    alpha: Option<f64>,
) -> Result<()> {
    use crate::pictures::{html, plots, svg};
    use trackability_geometry::Point;
    let pt = |v: &Vector<D>| Point::new(v[0], v[1]);
    let ps: Vec<Point> = o.samples.iter().map(|s| pt(&s.p)).collect();
    let qs: Vec<Point> = o.samples.iter().map(|s| pt(&s.q)).collect();
    let os: Vec<Point> = o.samples.iter().map(|s| pt(&s.o)).collect();
    let radii: Vec<f64> = o.samples.iter().map(|s| cfg.sensor.radius(s.d)).collect();
    let title = format!(
        "{} vs {}, {} sensor{}",
        a.tracker,
        a.target,
        cfg.sensor.name(),
        cfg.sensor
            .lambda()
            .map_or(String::new(), |l| format!(", lambda {l}"))
    );
    let game = svg::game_svg(&ps, &qs, &os, &radii, &title);
    std::fs::write(a.out.join("game.svg"), game).context("cannot write game.svg")?;
    let t_end = o.samples.last().map_or(cfg.horizon, |s| s.t);
    let mut series = vec![plots::Series {
        label: "D(t) measured".into(),
        points: o.samples.iter().map(|s| (s.t, s.d)).collect(),
        color: plotters::style::RGBColor(31, 95, 191),
        markers: false,
    }];
    if let Sensor::Relative { lambda } = cfg.sensor {
        let up = bounds::greedy_rate(lambda);
        series.push(plots::Series {
            label: format!("D0 + t (1 - sqrt(1 - 1/lambda^2)): GreedyTrack's upper bound"),
            points: vec![(0.0, cfg.d0), (t_end, cfg.d0 + up * t_end)],
            color: plotters::style::RGBColor(208, 2, 27),
            markers: false,
        });
        if let Some(al) = alpha.filter(|_| a.target == "phase") {
            let low = bounds::phase_rate(lambda, al, cfg.sigma);
            series.push(plots::Series {
                label: format!("D0 + t * per-phase lower bound (alpha {al:.3})"),
                points: vec![(0.0, cfg.d0), (t_end, cfg.d0 + low * t_end)],
                color: plotters::style::RGBColor(42, 122, 42),
                markers: false,
            });
        }
    }
    if !o.phase_ends.is_empty() {
        series.push(plots::Series {
            label: "phase ends".into(),
            points: o.phase_ends.clone(),
            color: plotters::style::RGBColor(245, 166, 35),
            markers: true,
        });
    }
    let plot = plots::linear(&format!("D(t): {title}"), "t", "D(t)", &series)
        .map_err(|e| anyhow!("plot: {e}"))?;
    std::fs::write(a.out.join("distance.svg"), plot).context("cannot write distance.svg")?;
    if a.html {
        let frames: Vec<html::Frame> = o
            .samples
            .iter()
            .zip(&radii)
            .map(|(s, &r)| html::Frame {
                t: s.t,
                p: [s.p[0], s.p[1]],
                q: [s.q[0], s.q[1]],
                o: [s.o[0], s.o[1]],
                d: s.d,
                radius: r,
            })
            .collect();
        let page = html::replay(&title, &frames, &[], 5000);
        std::fs::write(a.out.join("replay.html"), page).context("cannot write replay.html")?;
    }
    Ok(())
}

/// The game among the obstacles of a domain file.
fn play_obstacles(a: &PlayArgs, path: &std::path::Path) -> Result<Outcome> {
    use crate::pictures::{html, svg};
    use trackability_game::obstacle::{self, ObstacleConfig, ObstacleSensor, World};
    use trackability_geometry::Point;
    let domain = super::load(path)?;
    let sensor = match a.sensor.as_str() {
        "relative" => ObstacleSensor::Euclidean { lambda: a.lambda },
        "geodesic" => ObstacleSensor::Geodesic { lambda: a.lambda },
        other => bail!("--sensor {other:?}: among obstacles the sensors are relative (Euclidean error) and geodesic"),
    };
    // The same parameter checks as the plane game.
    GameConfig {
        sensor: Sensor::Relative { lambda: a.lambda },
        sigma: a.sigma,
        d0: a.d0,
        horizon: a.time,
        dt: a.dt,
        ..GameConfig::default()
    }
    .validate()
    .map_err(|e| anyhow!("{e}"))?;
    let mut tracker: Box<dyn obstacle::ObstacleTracker> = match a.tracker.as_str() {
        "greedy" => Box::new(obstacle::GeodesicGreedy),
        "modified-greedy" => Box::new(obstacle::ModifiedGreedy::default()),
        other => bail!("--tracker {other:?}: among obstacles the trackers are greedy and modified-greedy (so far)"),
    };
    if a.target != "scripted" {
        bail!("--target {:?}: among obstacles only the scripted target exists so far (u-trap and gadget: issue 4)", a.target);
    }
    let script = a
        .script
        .as_ref()
        .ok_or_else(|| anyhow!("--target scripted needs --script FILE"))?;
    let waypoints: Vec<Point> = read_script::<2>(script)?
        .iter()
        .map(|v| Point::new(v[0], v[1]))
        .collect();
    let p0 = crate::format::parse_point(
        a.tracker_start
            .as_deref()
            .ok_or_else(|| anyhow!("--domain games need --tracker-start X,Y"))?,
        "--tracker-start",
    )?;
    let q0 = waypoints[0];
    for (what, p) in [("--tracker-start", p0), ("the script's first waypoint", q0)] {
        if !domain.contains(p) {
            bail!(
                "{what} ({}, {}) is not in free space of {}",
                p.x,
                p.y,
                path.display()
            );
        }
    }
    let world = World::new(domain.clone());
    let cfg = ObstacleConfig {
        sensor,
        sigma: a.sigma,
        horizon: a.time,
        dt: a.dt,
        capture_radius: 1e-9,
    };
    let mut target = obstacle::Waypoints::new(waypoints);
    let o = obstacle::play_obstacles(&world, &cfg, &mut *tracker, &mut target, p0, q0)
        .map_err(|e| anyhow!("rule violation: {e}"))?;
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("{}: cannot create", a.out.display()))?;
    let mut csv = String::from("t,px,py,qx,qy,ox,oy,d\n");
    for s in &o.samples {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{}",
            num(s.t),
            num(s.p.x),
            num(s.p.y),
            num(s.q.x),
            num(s.q.y),
            num(s.o.x),
            num(s.o.y),
            num(s.d)
        );
    }
    std::fs::write(a.out.join("trajectory.csv"), csv).context("cannot write trajectory.csv")?;
    let d0 = o.samples.first().map_or(f64::NAN, |s| s.d);
    let (t_end, d_end) = o.samples.last().map_or((0.0, f64::NAN), |s| (s.t, s.d));
    let phase_ends = if a.tracker == "modified-greedy" {
        &o.tracker_phase_starts
    } else {
        &o.target_phase_ends
    };
    let mut prev = (0.0, d0);
    let phase_rates: Vec<f64> = phase_ends
        .iter()
        .filter(|(t, _)| *t > 0.0)
        .map(|&(t, d)| {
            let r = (d - prev.1) / (t - prev.0);
            prev = (t, d);
            r
        })
        .collect();
    let summary = serde_json::json!({
        "schema": 1,
        "version": env!("CARGO_PKG_VERSION"),
        "status": if o.captured { "captured" } else { "ok" },
        "domain": path.display().to_string(),
        "tracker": a.tracker, "target": a.target, "sensor": sensor.name(), "lambda": a.lambda, "sigma": a.sigma,
        "time": a.time, "dt": a.dt, "seed": a.seed, "dim": 2,
        "d0": d0, "d_end": d_end, "t_end": t_end, "rate": (d_end - d0) / t_end.max(f64::MIN_POSITIVE),
        "phase_ends": phase_ends.iter().map(|&(t, d)| serde_json::json!({"t": t, "d": d})).collect::<Vec<_>>(),
        "phase_rates": phase_rates,
        "steps_checked": o.steps_checked,
        "bounds": { "modified_greedy_rate": bounds::modified_greedy_rate(a.lambda), "gadget_rate": bounds::gadget_rate(a.lambda) },
    });
    std::fs::write(
        a.out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?,
    )
    .context("cannot write summary.json")?;
    let ps: Vec<Point> = o.samples.iter().map(|s| s.p).collect();
    let qs: Vec<Point> = o.samples.iter().map(|s| s.q).collect();
    let os: Vec<Point> = o.samples.iter().map(|s| s.o).collect();
    let radii: Vec<f64> = o.samples.iter().map(|s| s.d / a.lambda).collect();
    let title = format!(
        "{} vs scripted among obstacles, {} sensor, lambda {}",
        a.tracker,
        sensor.name(),
        a.lambda
    );
    std::fs::write(
        a.out.join("game.svg"),
        svg::game_svg_in(Some(&domain), &ps, &qs, &os, &radii, &title),
    )
    .context("cannot write game.svg")?;
    if a.html {
        let frames: Vec<html::Frame> = o
            .samples
            .iter()
            .zip(&radii)
            .map(|(s, &r)| html::Frame {
                t: s.t,
                p: [s.p.x, s.p.y],
                q: [s.q.x, s.q.y],
                o: [s.o.x, s.o.y],
                d: s.d,
                radius: r,
            })
            .collect();
        let rings: Vec<Vec<[f64; 2]>> = domain
            .polygons()
            .iter()
            .flat_map(|p| p.holes.iter())
            .map(|h| h.iter().map(|q| [q.x, q.y]).collect())
            .collect();
        std::fs::write(
            a.out.join("replay.html"),
            html::replay(&title, &frames, &rings, 5000),
        )
        .context("cannot write replay.html")?;
    }
    if a.json {
        println!("{summary}");
    } else {
        println!("{} vs scripted among obstacles: geodesic D {} -> {} over t = {}; {} steps checked; wrote {}", a.tracker, num(d0), num(d_end), num(t_end), o.steps_checked, a.out.display());
    }
    Ok(Outcome::Ok)
}
