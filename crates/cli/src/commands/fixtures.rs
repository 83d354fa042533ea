//! `trackability fixtures [--out DIR] [--check]`: the generated
//! environments ([`trackability_gadgets::catalog`]), written deterministically: every
//! coordinate is built with + - x / and sqrt only (corridor pieces), then
//! snapped to the integer grid of the polygon union (i_overlay's integer
//! arithmetic) and tuned by secant steps on measured lengths, so every
//! platform writes the same bytes.
//! `--check` regenerates into a temporary folder and compares byte for byte
//! with `fixtures/`, listing changed, missing and extra files.

use crate::output::{outln, write_file};
use crate::pictures::svg::fixture_svg;
use crate::Outcome;
use anyhow::{Context, Result};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use trackability_gadgets::catalog::{self, Environment, Feature, Fixture};
use trackability_gadgets::End;
use trackability_geometry::Point;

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
        files.insert(format!("{name}.geojson"), f.geojson()?);
        let (paths, points) = drawing(&f, &f.features()?);
        files.insert(
            format!("{name}.svg"),
            fixture_svg(&domain, &paths, &points, name),
        );
    }
    Ok(files)
}

/// A polyline to draw and its CSS class.
type ClassedPath = (Vec<Point>, &'static str);

/// The paths to draw of a fixture (with a class each) and the points to
/// mark.
fn drawing(f: &Fixture, features: &[Feature]) -> (Vec<ClassedPath>, Vec<(Point, String)>) {
    let mut paths = Vec::new();
    let mut points = Vec::new();
    if let Some(tree) = f.tree() {
        points.push((tree.start, "start".to_string()));
        for (i, b) in tree.branches.iter().enumerate() {
            for (end, class) in [(End::A, "path-a"), (End::B, "path-b"), (End::C, "path-c")] {
                paths.push((b.path(end).points.clone(), class));
            }
            points.push((b.root, format!("g{i}")));
        }
    } else if let Environment::Channel(..) = &f.env {
        // The certified path A -> B, as the fixture file lists it.
        for feature in features {
            if let Feature::Path { path, .. } = feature {
                paths.push((path.points.clone(), "path"));
            }
        }
    } else if let Environment::Intersection(g) = &f.env {
        for (n, p) in ["a", "b", "c"].iter().zip(g.ports) {
            points.push((p, n.to_string()));
        }
    } else if let Some(c) = f.comb() {
        points.push((c.start, "start".into()));
        points.push((c.target_start, "target".into()));
    }
    (paths, points)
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
