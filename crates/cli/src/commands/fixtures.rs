//! `trackability fixtures [--out DIR] [--check]`: the generated
//! environments ([`crate::catalog`]), written deterministically: every
//! coordinate is built with + - x / and sqrt only (corridor pieces), then
//! snapped to the integer grid of the polygon union (i_overlay's integer
//! arithmetic) and tuned by secant steps on measured lengths, so every
//! platform writes the same bytes.
//! `--check` regenerates into a temporary folder and compares byte for byte
//! with `fixtures/`, listing changed, missing and extra files.

use crate::catalog;
use crate::output::{outln, write_file};
use crate::pictures::svg::fixture_svg;
use crate::Outcome;
use anyhow::{Context, Result};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use trackability_geometry::io::geojson_format;

/// Arguments of `trackability fixtures`.
#[derive(clap::Args, Debug)]
pub(crate) struct FixturesArgs {
    /// Where to write (default `fixtures/` of the current directory).
    #[arg(long, default_value = "fixtures")]
    out: PathBuf,
    /// Regenerate into a temporary folder and compare with `--out`.
    #[arg(long)]
    check: bool,
}

/// Every fixture: file name -> content.
fn generate() -> Result<BTreeMap<String, String>> {
    let mut files = BTreeMap::new();
    for name in catalog::NAMES {
        let f = catalog::build(name).with_context(|| format!("building fixture {name}"))?;
        let domain = f.domain();
        files.insert(
            format!("{name}.geojson"),
            geojson_format::write(&domain, f.features()?),
        );
        let (paths, points) = f.drawing();
        files.insert(
            format!("{name}.svg"),
            fixture_svg(&domain, &paths, &points, name),
        );
    }
    Ok(files)
}

fn write_all(dir: &Path, files: &BTreeMap<String, String>) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("{}: cannot create", dir.display()))?;
    for (name, text) in files {
        write_file(&dir.join(name), text)?;
    }
    Ok(())
}

pub(crate) fn run(a: FixturesArgs) -> Result<Outcome> {
    let files = generate()?;
    if !a.check {
        write_all(&a.out, &files)?;
        eprintln!("wrote {} files into {}", files.len(), a.out.display());
        return Ok(Outcome::Ok);
    }
    let tmp = std::env::temp_dir().join(format!("trackability-fixtures-{}", std::process::id()));
    write_all(&tmp, &files)?;
    let mut changed = Vec::new();
    let mut missing = Vec::new();
    for name in files.keys() {
        let fresh = std::fs::read(tmp.join(name))?;
        match std::fs::read(a.out.join(name)) {
            Ok(old) if old == fresh => {}
            Ok(_) => changed.push(name.clone()),
            Err(_) => missing.push(name.clone()),
        }
    }
    let mut extra = Vec::new();
    if let Ok(entries) = std::fs::read_dir(&a.out) {
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            if !files.contains_key(&name) {
                extra.push(name);
            }
        }
    }
    extra.sort();
    let _ = std::fs::remove_dir_all(&tmp);
    for (what, list) in [
        ("changed", &changed),
        ("missing", &missing),
        ("extra", &extra),
    ] {
        for n in list {
            outln!("{what}: {}", a.out.join(n).display())?;
        }
    }
    if changed.is_empty() && missing.is_empty() && extra.is_empty() {
        outln!("{} fixtures match {}", files.len(), a.out.display())?;
        Ok(Outcome::Ok)
    } else {
        Ok(Outcome::Negative)
    }
}
