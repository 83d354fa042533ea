//! `trackability reproduce`: the paper's results, measured.

use crate::format::num;
use crate::Outcome;
use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use std::fmt::Write as _;
use std::path::PathBuf;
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
    let bar = ProgressBar::new_spinner();
    bar.set_style(
        ProgressStyle::with_template("{spinner} {pos} runs, last: {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_spinner()),
    );
    let report = reproduce(scale, |label| {
        bar.inc(1);
        bar.set_message(label.to_string());
    })
    .context("a rule of the game was broken")?;
    bar.finish_and_clear();
    if let Some(dir) = &a.out {
        write_out(dir, &report)?;
    }
    let all = report.rows.iter().all(|r| r.holds());
    if a.json {
        let rows: Vec<serde_json::Value> = report
            .rows
            .iter()
            .map(|r| {
                let mut v = r.to_json();
                v["schema"] = serde_json::json!(1);
                v
            })
            .collect();
        println!("{}", serde_json::Value::Array(rows));
    } else {
        println!(
            "{:<9} {:<16} {:<12} {:>7} {:>9} {:>14} {:>14} {:>11} {:<7} holds",
            "id", "tracker", "target", "lambda", "sigma", "measured", "bound", "tolerance", "kind"
        );
        for r in &report.rows {
            println!(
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
                if r.holds() { "yes" } else { "NO" }
            );
        }
        println!(
            "{} rows, {}",
            report.rows.len(),
            if all { "all hold" } else { "SOME FAIL" }
        );
    }
    Ok(if all { Outcome::Ok } else { Outcome::Negative })
}

fn write_out(dir: &PathBuf, report: &Report) -> Result<()> {
    let runs = dir.join("runs");
    std::fs::create_dir_all(&runs).with_context(|| format!("{}: cannot create", runs.display()))?;
    for run in &report.runs {
        let mut s = String::new();
        let axes: &[&str] = if run.dim == 3 {
            &["x", "y", "z"]
        } else {
            &["x", "y"]
        };
        let mut header = vec!["t".to_string()];
        for who in ["p", "q", "o"] {
            header.extend(axes.iter().map(|a| format!("{who}{a}")));
        }
        header.push("d".into());
        s.push_str(&header.join(","));
        s.push('\n');
        for row in &run.rows {
            let cells: Vec<String> = row.iter().map(|&v| num(v)).collect();
            let _ = writeln!(s, "{}", cells.join(","));
        }
        let path = runs.join(format!("{}.csv", run.label));
        std::fs::write(&path, s).with_context(|| format!("{}: cannot write", path.display()))?;
    }
    let rows: Vec<serde_json::Value> = report.rows.iter().map(|r| r.to_json()).collect();
    let doc = serde_json::json!({"schema": 1, "rows": rows});
    let path = dir.join("rows.json");
    std::fs::write(&path, serde_json::to_string_pretty(&doc)?)
        .with_context(|| format!("{}: cannot write", path.display()))?;
    Ok(())
}
