//! `trackability sweep`: the options of `play` as lists, every combination
//! run in parallel; one CSV row per run, joined to its parameters by a run id.

use super::play::{make_sensor, play_one, Players};
use crate::format::num;
use crate::output::{outln, RunFolder};
use crate::Outcome;
use anyhow::{anyhow, bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::fmt::Write as _;
use std::path::PathBuf;
use trackability_game::{tracker, GameConfig};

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

#[derive(Clone, Debug)]
struct Spec {
    tracker: String,
    target: String,
    sensor: String,
    lambda: f64,
    eps: f64,
    sigma: f64,
    d0: f64,
    seed: u64,
    dim: usize,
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
    let mut specs = Vec::new();
    for tr in &trackers {
        for tg in &targets {
            for se in &sensors {
                // lambda only matters for the relative sensor, eps for the absolute one.
                let ls: Vec<f64> = if se == "relative" {
                    lambdas.clone()
                } else {
                    vec![f64::NAN]
                };
                let es: Vec<f64> = if se == "absolute" {
                    epss.clone()
                } else {
                    vec![f64::NAN]
                };
                for &l in &ls {
                    for &e in &es {
                        for &s in &sigmas {
                            for &d in &d0s {
                                for &seed in &seeds {
                                    for &dim in &dims {
                                        specs.push(Spec {
                                            tracker: tr.clone(),
                                            target: tg.clone(),
                                            sensor: se.clone(),
                                            lambda: l,
                                            eps: e,
                                            sigma: s,
                                            d0: d,
                                            seed,
                                            dim,
                                        });
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    let bar = progress(specs.len());
    // Each run is checked and played on its own: a bad combination (an
    // out-of-range d0, a rule violation) fails its row, not the sweep.
    let results: Vec<(String, Result<(String, f64)>)> = specs
        .par_iter()
        .enumerate()
        .map(|(id, s)| {
            let lam = if s.lambda.is_nan() {
                String::new()
            } else {
                num(s.lambda)
            };
            let eps = if s.eps.is_nan() {
                String::new()
            } else {
                num(s.eps)
            };
            let params = format!(
                "{id},{},{},{},{lam},{eps},{},{},{},{},{},{}",
                s.tracker,
                s.target,
                s.sensor,
                num(s.sigma),
                num(s.d0),
                num(time),
                num(a.dt),
                s.seed,
                s.dim
            );
            let row = (|| -> Result<(String, f64)> {
                let sensor = make_sensor(&s.sensor, s.lambda, s.eps)?;
                let cfg = GameConfig {
                    sensor,
                    sigma: s.sigma,
                    d0: s.d0,
                    horizon: time,
                    dt: a.dt,
                    max_steps: a.max_steps,
                    ..GameConfig::default()
                };
                cfg.validate()?;
                let players = Players {
                    tracker: &s.tracker,
                    params: a.tracker_args.params(),
                    target: &s.target,
                    alpha: None,
                    seed: s.seed,
                    script: None,
                };
                Ok(match s.dim {
                    2 => summarize(play_one::<2>(&players, &cfg, &mut |_, _| {})?),
                    3 => summarize(play_one::<3>(&players, &cfg, &mut |_, _| {})?),
                    d => bail!("--dim must be 2 or 3, got {d}"),
                })
            })();
            bar.inc(1);
            (params, row)
        })
        .collect();
    bar.finish_and_clear();
    let (csv, rates, failed) = table(
        "run,tracker,target,sensor,lambda,eps,sigma,d0,time,dt,seed,dim,status,d_end,rate,phases,min_phase_rate,max_rate,steps_checked,error",
        results,
    );
    let parameters = serde_json::json!({
        "tracker": trackers, "target": targets, "sensor": sensors, "lambda": lambdas, "eps": epss,
            "sigma": sigmas, "d0": d0s, "seed": seeds, "dim": dims, "time": time, "dt": a.dt,
    });
    write_outputs(&a, &csv, &rates, specs.len(), parameters, &failed)
}

/// A finished plane run's result columns (from `status` on) and its rate.
fn summarize<const D: usize>(
    (o, _alpha): (trackability_game::Outcome<D>, Option<f64>),
) -> (String, f64) {
    let d_end = o.d_end();
    let t_end = o.samples.last().map_or(0.0, |s| s.t);
    let rates = o.phase_rates(o.samples.first().map_or(1.0, |s| s.d));
    let min_phase = rates.iter().copied().fold(f64::INFINITY, f64::min);
    let rate = (d_end - o.samples.first().map_or(d_end, |s| s.d)) / t_end;
    let line = format!(
        "{},{},{},{},{},{},{}",
        if o.captured { "captured" } else { "ok" },
        num(d_end),
        num(rate),
        rates.len(),
        if rates.is_empty() {
            String::new()
        } else {
            num(min_phase)
        },
        num(o.max_rate),
        o.steps_checked
    );
    (line, rate)
}

/// The sweep over fixtures: every fixture built once, the games on it run
/// in parallel.
fn run_obstacles(a: &SweepArgs) -> Result<Outcome> {
    use super::obstacle_game::{self, Ground, ObstacleSpec};
    obstacle_game::refuse_plane_options(|option| match option {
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
    let grounds: Vec<Ground> = fixtures
        .iter()
        .map(|f| Ground::fixture(f))
        .collect::<Result<_>>()?;
    let mut specs = Vec::new();
    for (g, name) in fixtures.iter().enumerate() {
        for tr in &trackers {
            for tg in &targets {
                for se in &sensors {
                    for &l in &lambdas {
                        for &s in &sigmas {
                            specs.push((
                                g,
                                name.clone(),
                                ObstacleSpec {
                                    tracker: tr.clone(),
                                    target: tg.clone(),
                                    sensor: se.clone(),
                                    lambda: l,
                                    sigma: s,
                                    dt: a.dt,
                                    time: a.time,
                                    script: None,
                                    tracker_start: None,
                                    max_steps: a.max_steps,
                                    params: a.tracker_args.params(),
                                },
                            ));
                        }
                    }
                }
            }
        }
    }
    let bar = progress(specs.len());
    let results: Vec<(String, Result<(String, f64)>)> = specs
        .par_iter()
        .enumerate()
        .map(|(id, (g, name, spec))| {
            let game = obstacle_game::run(&grounds[*g], spec);
            // Success rows show the lambda and horizon the game resolved (a
            // fixture's own); failed rows what was asked.
            let (lambda, time) = match &game {
                Ok(game) => (num(game.lambda), num(game.horizon)),
                Err(_) => (
                    spec.lambda.map_or(String::new(), num),
                    spec.time.map_or(String::new(), num),
                ),
            };
            let params = format!(
                "{id},{name},{},{},{},{lambda},{},{},{time}",
                spec.tracker,
                spec.target,
                spec.sensor,
                num(spec.sigma),
                num(spec.dt),
            );
            let row = game.map(|game| {
                let o = &game.outcome;
                let (_, _, rates) = obstacle_game::phases(o);
                let d0 = o.samples.first().map_or(f64::NAN, |s| s.d);
                let (t_end, d_end) = o.samples.last().map_or((0.0, f64::NAN), |s| (s.t, s.d));
                let rate = (d_end - d0) / t_end.max(f64::MIN_POSITIVE);
                let (lo, hi) = rates
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &r| {
                        (lo.min(r), hi.max(r))
                    });
                let opt = |v: f64| if v.is_finite() { num(v) } else { String::new() };
                (
                    format!(
                        "{},{},{},{},{},{},{},{},{}",
                        if o.captured { "captured" } else { "ok" },
                        num(d0),
                        num(d_end),
                        num(t_end),
                        num(rate),
                        rates.len(),
                        opt(lo),
                        opt(hi),
                        o.steps_checked,
                    ),
                    rate,
                )
            });
            bar.inc(1);
            (params, row)
        })
        .collect();
    bar.finish_and_clear();
    let (csv, rates, failed) = table(
        "run,fixture,tracker,target,sensor,lambda,sigma,dt,time,status,d0,d_end,t_end,rate,phases,min_phase_rate,max_phase_rate,steps_checked,error",
        results,
    );
    let parameters = serde_json::json!({
        "fixture": fixtures, "tracker": trackers, "target": targets, "sensor": sensors,
            "lambda": lambdas, "sigma": sigmas, "time": a.time, "dt": a.dt,
    });
    write_outputs(a, &csv, &rates, specs.len(), parameters, &failed)
}

/// The sweep CSV (one schema for plane and obstacle sweeps: the run's
/// parameters, `status`, the result columns, `error`) from each run's
/// parameter columns and its result columns and rate, or its error; also
/// the finished runs' rates and the failed runs named with their
/// parameters. A failed run's row has `status` = `error`, empty result
/// columns and the message in `error`.
fn table(
    header: &str,
    results: Vec<(String, Result<(String, f64)>)>,
) -> (String, Vec<f64>, Vec<String>) {
    let columns: Vec<&str> = header.split(',').collect();
    let status = columns.iter().position(|&c| c == "status").unwrap_or(0);
    let blanks = ",".repeat(columns.len() - status - 2);
    let mut csv = format!("{header}\n");
    let mut rates = Vec::new();
    let mut failed = Vec::new();
    for (params, row) in results {
        match row {
            Ok((line, rate)) => {
                rates.push(rate);
                let _ = writeln!(csv, "{params},{line},");
            }
            Err(e) => {
                let message = crate::message(&e);
                let _ = writeln!(csv, "{params},error,{blanks}{}", csv_field(&message));
                failed.push(format!("{}: {message}", describe(header, &params)));
            }
        }
    }
    (csv, rates, failed)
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

/// A CSV field, quoted when it holds a comma, a quote or a line break.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// A run's parameters as `name value` pairs, for messages: the first
/// columns of `header` beside the fields of `params`.
fn describe(header: &str, params: &str) -> String {
    let mut fields = header.split(',').zip(params.split(','));
    let id = fields.next().map_or("?", |(_, v)| v);
    let rest: Vec<String> = fields
        .filter(|(_, v)| !v.is_empty())
        .map(|(k, v)| format!("{k} {v}"))
        .collect();
    format!("run {id} ({})", rest.join(", "))
}

/// Writes sweep.csv and summary.json (with the rates' range over the runs
/// that finished) and prints the summary or a line; then, if any run
/// failed, names each on stderr and ends with an error (exit 2).
fn write_outputs(
    a: &SweepArgs,
    csv: &str,
    rates: &[f64],
    runs: usize,
    parameters: serde_json::Value,
    failed: &[String],
) -> Result<Outcome> {
    let folder = RunFolder::create(&a.out)?;
    folder.write("sweep.csv", csv)?;
    let path = a.out.join("sweep.csv");
    let finite: Vec<f64> = rates.iter().copied().filter(|r| r.is_finite()).collect();
    let summary = serde_json::json!({
        "schema": 1,
        "version": env!("CARGO_PKG_VERSION"),
        "runs": runs,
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
    for f in failed {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_fields_are_quoted_only_when_needed() {
        assert_eq!(csv_field("plain"), "plain");
        assert_eq!(csv_field("a, b"), "\"a, b\"");
        assert_eq!(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
    }

    #[test]
    fn a_failed_run_is_named_with_its_parameters() {
        assert_eq!(
            describe("run,tracker,lambda,eps,status", "7,greedy,2.0,"),
            "run 7 (tracker greedy, lambda 2.0)"
        );
    }
}
