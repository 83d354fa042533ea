//! The `trackability` command line tool.
//!
//! Exit codes: 0 success; 1 a well-formed question with a negative answer
//! (no path); 2 bad input, with a message naming the file, the place and the
//! problem. `--json` puts only JSON on stdout; every JSON document carries
//! `"schema": 1`.

mod commands;
mod format;
mod geojson_out;
mod output;
mod pictures;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// The version `--version` prints: the crate's and the git commit it was
/// built from (build.rs).
const VERSION: &str = concat!(
    env!("CARGO_PKG_VERSION"),
    " (commit ",
    env!("TRACKABILITY_COMMIT"),
    ")"
);

/// Exact geodesic geometry in polygonal domains and the tracking game under
/// imprecise localization.
#[derive(Parser, Debug)]
#[command(name = "trackability", version = VERSION, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// The shortest path between two points of a domain.
    Path(commands::path::PathArgs),
    /// Shortest-path lengths for a file of queries (CSV or .scen).
    Distances(commands::distances::DistancesArgs),
    /// A shortest path in an embedded domain, computed by both engines,
    /// which must agree.
    Demo(commands::demo::DemoArgs),
    /// One game of tracker against target: trajectory.csv and summary.json.
    Play(Box<commands::play::PlayArgs>),
    /// Write (or --check) the generated environments in fixtures/.
    Fixtures(commands::fixtures::FixturesArgs),
    /// Draw a domain (triangulation, visibility graph, query paths) as SVG.
    Render(commands::render::RenderArgs),
    /// The distance oracle's tables for a domain, saved for `--engine
    /// oracle --index F.idx` on path and distances.
    Index(commands::index::IndexArgs),
    /// Many games: the options of `play` as comma-separated lists, run in
    /// parallel; one CSV row per run.
    Sweep(Box<commands::sweep::SweepArgs>),
    /// The main job: the paper's results, measured (rows of PAPER-NOTES.md).
    Reproduce(commands::reproduce::ReproduceArgs),
}

/// How a command ended, mapped to the exit code.
pub(crate) enum Outcome {
    /// Exit 0.
    Ok,
    /// Exit 1: a well-formed question with a negative answer.
    Negative,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Path(a) => commands::path::run(a),
        Command::Distances(a) => commands::distances::run(a),
        Command::Demo(a) => commands::demo::run(a),
        Command::Reproduce(a) => commands::reproduce::run(a),
        Command::Play(a) => commands::play::run(*a),
        Command::Sweep(a) => commands::sweep::run(*a),
        Command::Render(a) => commands::render::run(a),
        Command::Fixtures(a) => commands::fixtures::run(a),
        Command::Index(a) => commands::index::run(a),
    };
    match result {
        Ok(Outcome::Ok) => ExitCode::SUCCESS,
        Ok(Outcome::Negative) => ExitCode::from(1),
        Err(e) if e.is::<output::ClosedPipe>() => ExitCode::from(2),
        Err(e) => {
            eprintln!("error: {}", message(&e));
            ExitCode::from(2)
        }
    }
}

/// One message for an error and its causes: each layer is printed once.
/// Typed errors often say their cause in their own text (a file error
/// names the line and what is wrong there); a cause whose text the message
/// already holds adds nothing and is left out.
pub(crate) fn message(e: &anyhow::Error) -> String {
    let mut text = String::new();
    for cause in e.chain() {
        let part = cause.to_string();
        if text.contains(&part) {
            continue;
        }
        if !text.is_empty() {
            text.push_str(": ");
        }
        text.push_str(&part);
    }
    text
}

#[cfg(test)]
mod tests {
    #[test]
    fn an_error_chain_prints_each_layer_once() {
        #[derive(Debug, thiserror::Error)]
        #[error("line 3: bad number")]
        struct Inner;
        #[derive(Debug, thiserror::Error)]
        #[error("map.poly: {0}")]
        struct Outer(#[source] Inner);
        let e = anyhow::Error::new(Outer(Inner)).context("loading the domain");
        assert_eq!(
            super::message(&e),
            "loading the domain: map.poly: line 3: bad number"
        );
    }
}
