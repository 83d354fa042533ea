//! `trackability reproduce`: the paper's results, measured.

use crate::format::num;
use crate::output::{outln, RunFolder};
use crate::Outcome;
use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};
use trackability_game::reproduce::{reproduce, Report, Scale};

/// Arguments of `trackability reproduce`.
#[derive(clap::Args, Debug)]
pub(crate) struct ReproduceArgs {
    /// Shorter runs (under a minute), the same rows.
    #[arg(long)]
    quick: bool,
    /// Print only JSON on stdout: an array of rows.
    #[arg(long)]
    json: bool,
    /// Write the runs' trajectories (CSV) and the rows (rows.json) here.
    #[arg(long)]
    out: Option<PathBuf>,
}

pub(crate) fn run(a: ReproduceArgs) -> Result<Outcome> {
    let scale = if a.quick {
        Scale::quick()
    } else {
        Scale::full()
    };
    // On a terminal a bar with the total and an ETA; otherwise (a log, CI)
    // one line per finished run on stderr.
    let total = trackability_game::reproduce::PLANNED_RUNS;
    let terminal = std::io::IsTerminal::is_terminal(&std::io::stderr());
    let bar = ProgressBar::new(total as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} runs, {eta} left; last: {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let mut done = 0usize;
    let report = reproduce(scale, |label| {
        done += 1;
        if terminal {
            bar.inc(1);
            bar.set_message(label.to_string());
        } else {
            eprintln!("reproduce: run {done}/{total} done: {label}");
        }
    })
    .context("a rule of the game was broken")?;
    bar.finish_and_clear();
    if let Some(dir) = &a.out {
        write_out(dir, &report)?;
    }
    let all = report.rows.iter().all(|r| r.holds());
    if a.json {
        outln!("{}", rows_json(&report))?;
    } else {
        outln!(
            "{:<9} {:<16} {:<12} {:>7} {:>9} {:>14} {:>14} {:>11} {:<7} holds",
            "id",
            "tracker",
            "target",
            "lambda",
            "sigma",
            "measured",
            "bound",
            "tolerance",
            "kind"
        )?;
        for r in &report.rows {
            outln!("{}", table_line(r, if r.holds() { "yes" } else { "NO" }))?;
        }
        outln!(
            "{} rows, {}",
            report.rows.len(),
            if all { "all hold" } else { "SOME FAIL" }
        )?;
        if !report.information.is_empty() {
            outln!(
                "\ninformation, not rows (comparisons with no theorem to fail: the measured value \
                 far below the bound, or a bound that is another tracker's; see PAPER-NOTES.md \
                 and the README)"
            )?;
            for r in &report.information {
                outln!(
                    "{}",
                    table_line(r, if r.compares() { "(yes)" } else { "(no)" })
                )?;
            }
        }
    }
    Ok(if all { Outcome::Ok } else { Outcome::Negative })
}

/// One line of the table (rows and information lines alike).
fn table_line(r: &trackability_game::reproduce::Row, holds: &str) -> String {
    format!(
        "{:<9} {:<16} {:<12} {:>7} {:>9.6} {:>14.6e} {:>14.6e} {:>11.3e} {:<7} {}",
        r.id,
        r.tracker,
        r.target,
        r.lambda.map_or("-".to_string(), num),
        r.sigma,
        r.measured,
        r.bound,
        r.tolerance,
        r.kind.name(),
        holds
    )
}

/// The rows as `--json` prints them and rows.json holds them (one array,
/// DESIGN.md's keys, `schema` in each row).
fn rows_json(report: &Report) -> serde_json::Value {
    serde_json::Value::Array(
        report
            .rows
            .iter()
            .map(|r| {
                let mut v = r.to_json();
                v["schema"] = serde_json::json!(1);
                v
            })
            .collect(),
    )
}

/// Writes the run folder whole (see [`RunFolder`]): the runs' trajectories,
/// the pictures and rows.json.
fn write_out(dest: &Path, report: &Report) -> Result<()> {
    let folder = RunFolder::create(dest)?;
    let dir = folder.dir();
    let runs = dir.join("runs");
    std::fs::create_dir_all(&runs).with_context(|| format!("{}: cannot create", runs.display()))?;
    for run in &report.runs {
        let path = runs.join(format!("{}.csv", run.label));
        std::fs::write(
            &path,
            crate::pictures::game::trajectory_csv(&run.trajectory),
        )
        .with_context(|| format!("{}: cannot write", path.display()))?;
    }
    write_pictures(dir, report)?;
    let path = dir.join("rows.json");
    std::fs::write(&path, serde_json::to_string_pretty(&rows_json(report))?)
        .with_context(|| format!("{}: cannot write", path.display()))?;
    folder.commit()?;
    Ok(())
}

/// rates_vs_lambda.svg (T1, T2, T6, T7 and T7-tight measured against
/// their bounds, log-log),
/// sigma_vs_lambda.svg (sigma* and sigma_low), and the T2 greedy run at
/// lambda 2 as game.svg and replay.html.
fn write_pictures(dir: &std::path::Path, report: &Report) -> Result<()> {
    use crate::pictures::{game, palette, plots};
    use plotters::style::RGBColor;
    use trackability_game::bounds;
    let pick = |id: &str, tracker: &str, target: &str| -> Vec<(f64, f64)> {
        report
            .rows
            .iter()
            .filter(|r| r.id == id && r.tracker == tracker && r.target == target)
            .filter_map(|r| r.lambda.map(|l| (l, r.measured)))
            .collect()
    };
    let ls: Vec<f64> = (0..60)
        .map(|i| 1.5 * (16.0f64 / 1.5).powf(i as f64 / 59.0))
        .collect();
    let series = vec![
        plots::Series {
            label: "T1 measured (greedy vs tangent)".into(),
            points: pick("T1", "greedy", "tangent"),
            color: palette::VERMILLION,
            markers: true,
        },
        plots::Series {
            label: "upper bound 1 - sqrt(1 - 1/lambda^2)".into(),
            points: ls.iter().map(|&l| (l, bounds::greedy_rate(l))).collect(),
            color: palette::VERMILLION,
            markers: false,
        },
        plots::Series {
            label: "T2 measured (phase vs greedy)".into(),
            points: pick("T2", "greedy", "phase"),
            color: palette::BLUE,
            markers: true,
        },
        plots::Series {
            label: "lower bound, alpha_max(lambda)".into(),
            points: ls
                .iter()
                .filter(|&&l| l >= 2.0)
                .map(|&l| (l, bounds::phase_rate(l, bounds::alpha_max(l, 1.0), 1.0)))
                .collect(),
            color: palette::BLUE,
            markers: false,
        },
    ];
    let mut series = series;
    // (row, tracker, target, label, bound, colour)
    type Line<'a> = (&'a str, &'a str, &'a str, &'a str, fn(f64) -> f64, RGBColor);
    let obstacle_lines: [Line; 2] = [
        (
            "T6",
            "modified-greedy",
            "decoy",
            "T6 measured (ModifiedGreedy vs decoy, obstacles) / upper bound 2/(lambda+1)",
            bounds::modified_greedy_rate,
            palette::GREEN,
        ),
        (
            "T7",
            "modified-greedy",
            "gadget",
            "T7 measured (gadget target vs ModifiedGreedy) / lower bound 1/(2+2 lambda)",
            bounds::gadget_rate,
            palette::ORANGE,
        ),
    ];
    for (id, tracker, target, label, bound, color) in obstacle_lines {
        let measured = pick(id, tracker, target);
        if measured.is_empty() {
            continue;
        }
        let (lo, hi) = measured
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(lo, hi), p| {
                (lo.min(p.0), hi.max(p.0))
            });
        let (m, b) = label.split_once(" / ").unwrap_or((label, "bound"));
        series.push(plots::Series {
            label: m.into(),
            points: measured,
            color,
            markers: true,
        });
        series.push(plots::Series {
            label: format!("{id} {b}"),
            points: ls
                .iter()
                .filter(|&&l| (lo..=hi).contains(&l))
                .map(|&l| (l, bound(l)))
                .collect(),
            color,
            markers: false,
        });
    }
    // T7-tight: the certified tree's bound is a row's value per lambda
    // (from its certificate), not a formula.
    let tight = |value: fn(&trackability_game::reproduce::Row) -> f64| -> Vec<(f64, f64)> {
        report
            .rows
            .iter()
            .filter(|r| r.id == "T7-tight" && r.tracker == "modified-greedy")
            .filter_map(|r| r.lambda.map(|l| (l, value(r))))
            .collect()
    };
    if !tight(|r| r.measured).is_empty() {
        series.push(plots::Series {
            label: "T7-tight measured (gadget target vs ModifiedGreedy, certified tree)".into(),
            points: tight(|r| r.measured),
            color: palette::PURPLE,
            markers: true,
        });
        series.push(plots::Series {
            label: "T7-tight lower bound, certified min g_i/((1 + 1/lambda) d_i)".into(),
            points: tight(|r| r.bound),
            color: palette::PURPLE,
            markers: false,
        });
    }
    let plot = plots::log_log(
        "Rate of distance growth against lambda",
        "lambda",
        "rate dD/dt",
        &series,
    )
    .map_err(|e| anyhow::anyhow!("plot: {e}"))?;
    std::fs::write(dir.join("rates_vs_lambda.svg"), plot)
        .context("cannot write rates_vs_lambda.svg")?;
    // Both speeds tend to 1 like 1/(2 lambda^2): sigma - 1 on log-log axes
    // shows the large-lambda end, which linear axes flatten onto 1.
    let ls: Vec<f64> = (0..80)
        .map(|i| 1.2 * (100.0f64 / 1.2).powf(i as f64 / 79.0))
        .collect();
    let series = vec![
        plots::Series {
            label: "sigma* - 1, sigma* = (1 - 1/lambda^2)^(-1/2): greedy keeps D <= D0".into(),
            points: ls
                .iter()
                .map(|&l| (l, bounds::sigma_star(l) - 1.0))
                .collect(),
            color: palette::VERMILLION,
            markers: false,
        },
        plots::Series {
            label: "sigma_low - 1 (alpha 0.68): the target keeps D >= D0".into(),
            points: ls
                .iter()
                .filter(|&&l| l >= 2.0)
                .map(|&l| (l, bounds::sigma_low(l, 0.68) - 1.0))
                .collect(),
            color: palette::BLUE,
            markers: false,
        },
    ];
    let plot = plots::log_log(
        "Tracker speed against lambda (sigma - 1)",
        "lambda",
        "sigma - 1",
        &series,
    )
    .map_err(|e| anyhow::anyhow!("plot: {e}"))?;
    std::fs::write(dir.join("sigma_vs_lambda.svg"), plot)
        .context("cannot write sigma_vs_lambda.svg")?;
    gadget_pictures(dir, report)?;
    if let Some(run) = report
        .runs
        .iter()
        .find(|r| r.label == "T2-phase-greedy-lambda2")
    {
        let title = "T2: phase target vs greedy, lambda 2";
        let radius = |d: f64| d / 2.0;
        std::fs::write(
            dir.join("game.svg"),
            game::game_svg(&run.trajectory, radius, title),
        )?;
        std::fs::write(
            dir.join("replay.html"),
            game::replay(&run.trajectory, radius, title),
        )?;
    }
    Ok(())
}

/// The T7 game at lambda 2 (ModifiedGreedy against the gadget target):
/// drawn over the gadget tree it was played on, its D(t) against the lower
/// bound, and a replay.
fn gadget_pictures(dir: &std::path::Path, report: &Report) -> Result<()> {
    use crate::pictures::game;
    let Some(run) = report
        .runs
        .iter()
        .find(|r| r.label == "T7-gadget-modified-greedy-lambda2")
    else {
        return Ok(());
    };
    let lambda = 2.0;
    let radius = |d: f64| d / lambda;
    let title = "T7: gadget target vs ModifiedGreedy on the gadget tree, lambda 2";
    std::fs::write(
        dir.join("gadget_game.svg"),
        game::game_svg(&run.trajectory, radius, title),
    )
    .context("cannot write gadget_game.svg")?;
    let bound = game::BoundLine {
        label: "D0 + t/(2 + 2 lambda): the lower bound at phase ends".into(),
        rate: trackability_game::bounds::gadget_rate(lambda),
        color: game::LOWER,
    };
    let plot = game::distance_svg(&run.trajectory, "D(t), geodesic", &[bound], title)?;
    std::fs::write(dir.join("gadget_distance.svg"), plot)
        .context("cannot write gadget_distance.svg")?;
    std::fs::write(
        dir.join("gadget_replay.html"),
        game::replay(&run.trajectory, radius, title),
    )
    .context("cannot write gadget_replay.html")?;
    Ok(())
}
