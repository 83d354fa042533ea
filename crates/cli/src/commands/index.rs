//! `trackability index`: the distance oracle's tables, built once and
//! saved for `--engine oracle --index`.

use crate::output::{outln, write_file_with};
use crate::Outcome;
use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;
use std::time::Instant;
use trackability_geometry::{DistanceOracle, OracleLayout, DEFAULT_MEMORY_BUDGET};

/// Arguments of `trackability index`.
#[derive(clap::Args, Debug)]
pub(crate) struct IndexArgs {
    /// Domain file (.geojson, .json, .wkt, .poly, .mesh, .map, .yaml).
    #[arg(long)]
    domain: PathBuf,
    #[command(flatten)]
    read: super::ReadArgs,
    /// The index file to write (replaced whole, or left as it was).
    #[arg(long)]
    out: PathBuf,
    /// The memory the oracle may take, in bytes (default 1 GiB): the
    /// all-pairs tables where they fit, else hub labels (smaller, slower
    /// queries); a domain whose labels pass it too is refused.
    #[arg(long, default_value_t = DEFAULT_MEMORY_BUDGET)]
    memory_budget: u64,
}

pub(crate) fn run(a: IndexArgs) -> Result<Outcome> {
    let input = super::load_input(&a.domain, &a.read)?;
    let t0 = Instant::now();
    // One row of the tables (or one hub of the labels) per turning
    // vertex; the bar shows on a terminal only.
    let bar = ProgressBar::hidden();
    let oracle = DistanceOracle::build_observed(input.domain, a.memory_budget, &|done, total| {
        if done == 0 {
            bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
            bar.set_length(total as u64);
            bar.set_style(
                ProgressStyle::with_template("{bar:40} {pos}/{len} nodes (eta {eta})")
                    .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
        }
        bar.set_position(done as u64);
    })
    .with_context(|| format!("{}", a.domain.display()))?;
    bar.finish_and_clear();
    let built = t0.elapsed().as_secs_f64();
    write_file_with(&a.out, |w| oracle.write_index(w))?;
    let layout = match oracle.layout() {
        OracleLayout::Tables => "all-pairs tables",
        OracleLayout::HubLabels => "hub labels",
    };
    outln!(
        "{}: {} turning-vertex nodes, {:.1} MiB of {layout}, built in {built:.2} s",
        a.out.display(),
        oracle.graph().num_nodes(),
        oracle.table_bytes() as f64 / f64::from(1u32 << 20),
    )?;
    Ok(Outcome::Ok)
}
