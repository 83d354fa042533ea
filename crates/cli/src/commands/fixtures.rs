//! `trackability fixtures [--out DIR] [--check]`: the generated
//! environments, written deterministically (coordinates built with
//! + - x / and sqrt only, so every platform writes the same bytes).
//! `--check` regenerates into a temporary folder and compares byte for byte
//! with `fixtures/`, listing changed, missing and extra files.

use crate::pictures::svg::domain_svg;
use crate::Outcome;
use anyhow::{Context, Result};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use trackability_gadgets::Channel;
use trackability_geometry::io::geojson_format;
use trackability_geometry::{MeshEngine, Point, ShortestPathEngine};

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

fn point_feature(name: &str, p: Point) -> serde_json::Value {
    serde_json::json!({
        "type": "Feature",
        "properties": {"role": "point", "name": name},
        "geometry": {"type": "Point", "coordinates": [p.x, p.y]},
    })
}

fn path_feature(name: &str, pts: &[Point]) -> serde_json::Value {
    serde_json::json!({
        "type": "Feature",
        "properties": {"role": "path", "name": name},
        "geometry": {"type": "LineString", "coordinates": pts.iter().map(|p| [p.x, p.y]).collect::<Vec<_>>()},
    })
}

/// Every fixture: file name -> content.
fn generate() -> Result<BTreeMap<String, String>> {
    let mut files = BTreeMap::new();
    // Channels of prescribed length (the building block of the gadgets).
    for (span, length, width, teeth) in [(10.0, 14.0, 0.2, 6), (10.0, 30.0, 0.1, 12)] {
        let g = Channel::new(span, length)
            .with_width(width)
            .with_teeth(teeth)
            .build()?;
        let path = MeshEngine::new(g.domain.clone())
            .shortest_path(g.a, g.b)?
            .context("a channel's ports are connected")?;
        let c = g.certificate;
        let cert = serde_json::json!({
            "type": "Feature",
            "properties": {
                "role": "certificate",
                "gadget": "channel",
                "parameters": {"span": span, "length": length, "width": width, "teeth": teeth},
                "measured": {
                    "length_mesh": c.length_mesh,
                    "length_visibility": c.length_visibility,
                    "width": c.width,
                    "amplitude": c.amplitude,
                    "iterations": c.iterations,
                },
            },
            "geometry": null,
        });
        let name = format!("channel-span{span}-length{length}");
        let extra = vec![
            point_feature("a", g.a),
            point_feature("b", g.b),
            path_feature("a-b", &path.points),
            cert,
        ];
        files.insert(
            format!("{name}.geojson"),
            geojson_format::write(&g.domain, extra),
        );
        files.insert(
            format!("{name}.svg"),
            domain_svg(&g.domain, false, None, &[path.points], &name),
        );
    }
    Ok(files)
}

fn write_all(dir: &Path, files: &BTreeMap<String, String>) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("{}: cannot create", dir.display()))?;
    for (name, text) in files {
        let p = dir.join(name);
        std::fs::write(&p, text).with_context(|| format!("{}: cannot write", p.display()))?;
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
            println!("{what}: {}", a.out.join(n).display());
        }
    }
    if changed.is_empty() && missing.is_empty() && extra.is_empty() {
        println!("{} fixtures match {}", files.len(), a.out.display());
        Ok(Outcome::Ok)
    } else {
        Ok(Outcome::Negative)
    }
}
