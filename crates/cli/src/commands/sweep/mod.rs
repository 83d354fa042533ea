//! `trackability sweep`: the options of `play` as lists, every combination
//! run in parallel; one CSV row per run, joined to its parameters by a run id.

mod resume;

use crate::output::{outln, RunFolder};
use crate::Outcome;
use anyhow::{anyhow, bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::path::PathBuf;
use trackability_game::sweep_table::{self as table, PlaneLists, Row};
use trackability_game::tracker;

/// Arguments of `trackability sweep` (comma-separated lists).
#[derive(clap::Args, Debug)]
pub(crate) struct SweepArgs {
    #[command(flatten)]
    tracker_args: super::TrackerArgs,
    /// Fixtures (obstacle games on generated environments), e.g.
    /// gadget-tree-k3-lambda2,gadget-tree-k3-lambda4; with them the targets
    /// are u-trap, gadget, decoy and the sensors relative and geodesic.
    #[arg(long)]
    fixture: Option<String>,
    /// Trackers, e.g. greedy,predictive.
    #[arg(long, default_value = "greedy")]
    tracker: String,
    /// Targets, e.g. phase,tangent.
    #[arg(long, default_value = "phase")]
    target: String,
    /// Sensors.
    #[arg(long, default_value = "relative")]
    sensor: String,
    /// lambda values (default 2; on fixtures, each fixture's own).
    #[arg(long, allow_hyphen_values = true)]
    lambda: Option<String>,
    /// eps values (absolute sensor; default 1; not for fixtures).
    #[arg(long, allow_hyphen_values = true)]
    eps: Option<String>,
    /// Tracker speeds.
    #[arg(long, default_value = "1", allow_hyphen_values = true)]
    sigma: String,
    /// Initial distances (default 1; not for fixtures, whose starts set D0).
    #[arg(long, allow_hyphen_values = true)]
    d0: Option<String>,
    /// Horizon (default 100; on fixtures, the branch target's schedule).
    #[arg(long, allow_hyphen_values = true)]
    time: Option<f64>,
    /// Time step.
    #[arg(long, default_value_t = 0.01, allow_hyphen_values = true)]
    dt: f64,
    /// Seeds (default 0; not for fixtures: the obstacle game draws nothing).
    #[arg(long)]
    seed: Option<String>,
    /// Dimensions, 2 or 3 (default 2; not for fixtures).
    #[arg(long)]
    dim: Option<String>,
    /// Output folder for sweep.csv and summary.json.
    #[arg(long, default_value = "out/sweep")]
    out: PathBuf,
    /// Most simulated steps per run, forward simulations included.
    #[arg(long, default_value_t = trackability_game::simulation::DEFAULT_MAX_STEPS)]
    max_steps: u64,
    /// Print only the summary JSON on stdout.
    #[arg(long)]
    json: bool,
    /// Run only shard K of N (`K/N`): the runs whose id modulo N is K - 1.
    /// Ids derive from the parameters, so N machines given the same lists
    /// and shards 1/N to N/N run every run once.
    #[arg(long)]
    shard: Option<resume::Shard>,
    /// Keep the finished rows of the sweep.csv already in --out and run
    /// only the others (failed runs are run again).
    #[arg(long)]
    resume: bool,
}

impl SweepArgs {
    /// The finished rows kept by `--resume` (none without it).
    fn earlier(&self) -> Result<Vec<table::Earlier>> {
        if !self.resume {
            return Ok(Vec::new());
        }
        let rows = resume::finished_rows(&self.out.join("sweep.csv"))?;
        eprintln!(
            "resuming: {} finished runs kept from {}",
            rows.len(),
            self.out.join("sweep.csv").display()
        );
        Ok(rows)
    }
}

fn list<T: std::str::FromStr>(s: &str, what: &str) -> Result<Vec<T>> {
    let v: Vec<T> = s
        .split(',')
        .map(|x| {
            x.trim()
                .parse::<T>()
                .map_err(|_| anyhow!("--{what}: {x:?} is not valid"))
        })
        .collect::<Result<_>>()?;
    if v.is_empty() {
        bail!("--{what}: empty list");
    }
    Ok(v)
}

pub(crate) fn run(a: SweepArgs) -> Result<Outcome> {
    if a.fixture.is_some() {
        return run_obstacles(&a);
    }
    let time = a.time.unwrap_or(100.0);
    let trackers: Vec<String> = list(&a.tracker, "tracker")?;
    let targets: Vec<String> = list(&a.target, "target")?;
    let sensors: Vec<String> = list(&a.sensor, "sensor")?;
    let lambdas: Vec<f64> = list(a.lambda.as_deref().unwrap_or("2"), "lambda")?;
    let epss: Vec<f64> = list(a.eps.as_deref().unwrap_or("1"), "eps")?;
    let sigmas: Vec<f64> = list(&a.sigma, "sigma")?;
    let d0s: Vec<f64> = list(a.d0.as_deref().unwrap_or("1"), "d0")?;
    let seeds: Vec<u64> = list(a.seed.as_deref().unwrap_or("0"), "seed")?;
    let dims: Vec<usize> = list(a.dim.as_deref().unwrap_or("2"), "dim")?;
    for t in &trackers {
        tracker::by_name::<2>(t, &a.tracker_args.params()).context("--tracker")?;
    }
    let lists = PlaneLists {
        trackers: trackers.clone(),
        targets: targets.clone(),
        sensors: sensors.clone(),
        lambdas: lambdas.clone(),
        epss: epss.clone(),
        sigmas: sigmas.clone(),
        d0s: d0s.clone(),
        seeds: seeds.clone(),
        dims: dims.clone(),
        time,
        dt: a.dt,
    };
    let specs = table::plane_specs(&lists);
    let earlier = a.earlier()?;
    let specs = resume::to_run(specs, a.shard, &earlier);
    let bar = progress(specs.len());
    // Each run is checked and played on its own: a bad combination (an
    // out-of-range d0, a rule violation) fails its row, not the sweep.
    let rows: Vec<Row> = specs
        .into_par_iter()
        .map(|params| {
            let result = table::play_plane(&params, a.tracker_args.params(), a.max_steps);
            bar.inc(1);
            Row { params, result }
        })
        .collect();
    bar.finish_and_clear();
    let parameters = serde_json::json!({
        "tracker": trackers, "target": targets, "sensor": sensors, "lambda": lambdas, "eps": epss,
            "sigma": sigmas, "d0": d0s, "seed": seeds, "dim": dims, "time": time, "dt": a.dt,
    });
    write_outputs(&a, &earlier, &rows, parameters)
}

/// The sweep over fixtures: every fixture built once, the games on it run
/// in parallel.
fn run_obstacles(a: &SweepArgs) -> Result<Outcome> {
    use trackability_game::obstacle_game::{play_run, refuse_plane_options, Ground};
    refuse_plane_options(|option| match option {
        "--d0" => a.d0.is_some(),
        "--seed" => a.seed.is_some(),
        "--dim" => a.dim.is_some(),
        "--eps" => a.eps.is_some(),
        _ => false,
    })?;
    let fixtures: Vec<String> = list(a.fixture.as_deref().unwrap_or(""), "fixture")?;
    let trackers: Vec<String> = list(&a.tracker, "tracker")?;
    let targets: Vec<String> = list(&a.target, "target")?;
    let sensors: Vec<String> = list(&a.sensor, "sensor")?;
    let lambdas: Vec<Option<f64>> = match &a.lambda {
        Some(l) => list::<f64>(l, "lambda")?.into_iter().map(Some).collect(),
        None => vec![None],
    };
    let sigmas: Vec<f64> = list(&a.sigma, "sigma")?;
    let grounds: std::collections::HashMap<String, Ground> = fixtures
        .iter()
        .map(|f| Ok((f.clone(), Ground::fixture(f)?)))
        .collect::<Result<_>>()?;
    let specs = table::obstacle_specs(&table::ObstacleLists {
        fixtures: fixtures.clone(),
        trackers: trackers.clone(),
        targets: targets.clone(),
        sensors: sensors.clone(),
        lambdas: lambdas.clone(),
        sigmas: sigmas.clone(),
        time: a.time,
        dt: a.dt,
    });
    let earlier = a.earlier()?;
    let specs = resume::to_run(specs, a.shard, &earlier);
    let bar = progress(specs.len());
    let rows: Vec<Row> = specs
        .into_par_iter()
        .map(|params| {
            let result = match params.fixture.as_ref().and_then(|f| grounds.get(f)) {
                Some(g) => play_run(&params, g, a.tracker_args.params(), a.max_steps),
                None => Err("no fixture named for the run".to_string()),
            };
            bar.inc(1);
            Row { params, result }
        })
        .collect();
    bar.finish_and_clear();
    let parameters = serde_json::json!({
        "fixture": fixtures, "tracker": trackers, "target": targets, "sensor": sensors,
            "lambda": lambdas, "sigma": sigmas, "time": a.time, "dt": a.dt,
    });
    write_outputs(a, &earlier, &rows, parameters)
}

/// The progress bar of a sweep of `runs` runs.
fn progress(runs: usize) -> ProgressBar {
    let bar = ProgressBar::new(runs as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} runs (eta {eta})")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar
}

/// Writes sweep.csv (the rows kept by `--resume` first, then this run's)
/// and summary.json (with the rates' range over the runs that finished)
/// and prints the summary or a line; then, if any run failed, names each
/// on stderr and ends with an error (exit 2).
fn write_outputs(
    a: &SweepArgs,
    earlier: &[table::Earlier],
    rows: &[Row],
    parameters: serde_json::Value,
) -> Result<Outcome> {
    let runs = earlier.len() + rows.len();
    let rates: Vec<f64> = earlier
        .iter()
        .filter_map(|e| e.rate)
        .chain(
            rows.iter()
                .filter_map(|r| r.result.as_ref().ok().map(|f| f.rate)),
        )
        .collect();
    let failed: Vec<String> = rows
        .iter()
        .filter_map(|r| {
            r.result
                .as_ref()
                .err()
                .map(|e| format!("{}: {e}", r.params.describe()))
        })
        .collect();
    let fresh = table::csv(rows);
    let (header, body) = fresh.split_once('\n').unwrap_or((&fresh, ""));
    let mut csv = format!("{header}\n");
    for e in earlier {
        csv.push_str(&e.line);
        csv.push('\n');
    }
    csv.push_str(body);
    let folder = RunFolder::create(&a.out)?;
    folder.write("sweep.csv", &csv)?;
    let path = a.out.join("sweep.csv");
    let finite: Vec<f64> = rates.iter().copied().filter(|r| r.is_finite()).collect();
    let summary = serde_json::json!({
        "schema": 1,
        "version": env!("CARGO_PKG_VERSION"),
        "runs": runs,
        "kept": earlier.len(),
        "shard": a.shard.map(|s| format!("{}/{}", s.k, s.n)),
        "failed": failed.len(),
        "csv": path.display().to_string(),
        "parameters": parameters,
        "rate": {
            "min": finite.iter().copied().fold(f64::INFINITY, f64::min),
            "max": finite.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            "mean": finite.iter().sum::<f64>() / finite.len().max(1) as f64,
        },
    });
    folder.write("summary.json", serde_json::to_string_pretty(&summary)?)?;
    folder.commit()?;
    if a.json {
        outln!("{summary}")?;
    } else {
        outln!("{runs} runs; wrote {} and summary.json", path.display())?;
    }
    for f in &failed {
        eprintln!("failed: {f}");
    }
    if !failed.is_empty() {
        bail!(
            "{} of {runs} runs failed (their rows in {} have status error and the message in error)",
            failed.len(),
            path.display()
        );
    }
    Ok(Outcome::Ok)
}
