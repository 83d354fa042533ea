//! The named environments: what `trackability fixtures` writes and what
//! `play --fixture NAME` plays on (built in memory from the same builders,
//! so a fixture file is never needed to play).

use anyhow::{bail, Context, Result};
use serde_json::{json, Value};
use std::sync::Arc;
use trackability_gadgets::{
    BranchTree, Channel, ChannelGadget, End, GadgetNetwork, Intersection, IntersectionGadget,
    PhaseGadget, UTrap, UTrapChain,
};
use trackability_gadgets::{Comb, DecoyComb};
use trackability_game::reproduce::gadget_rows::PHASES;
use trackability_geometry::{Domain, MeshEngine, Point, ShortestPathEngine};

/// Every fixture's name, in the order written.
pub(crate) const NAMES: &[&str] = &[
    "channel-span10-length14",
    "channel-span10-length30",
    "intersection-delta0.05",
    "u-trap-lambda2",
    "u-trap-lambda8",
    "phase-gadget-lambda2",
    "phase-gadget-lambda4",
    "phase-gadget-lambda8",
    "gadget-tree-k3-lambda2",
    "gadget-tree-k3-lambda4",
    "gadget-tree-k4-lambda2",
    "decoy-comb-lambda4",
];

/// A built environment.
pub(crate) enum Environment {
    /// A channel of prescribed length.
    Channel(ChannelGadget, [f64; 3], usize),
    /// An intersection.
    Intersection(IntersectionGadget),
    /// A U-trap chain.
    UTrap(UTrapChain),
    /// Phase gadgets (one, or a tree).
    Gadgets(GadgetNetwork),
    /// The decoy comb.
    Comb(Comb, f64),
}

/// A named, built environment.
pub(crate) struct Fixture {
    /// What was built.
    pub env: Environment,
}

fn lambda_of(name: &str, prefix: &str) -> Option<f64> {
    name.strip_prefix(prefix)?.parse().ok()
}

/// Builds the fixture `name`.
pub(crate) fn build(name: &str) -> Result<Fixture> {
    let env = if let Some(rest) = name.strip_prefix("channel-span10-length") {
        let (length, width, teeth) = match rest {
            "14" => (14.0, 0.2, 6),
            "30" => (30.0, 0.1, 12),
            _ => bail!("unknown fixture {name:?}"),
        };
        let g = Channel::new(10.0, length)
            .with_width(width)
            .with_teeth(teeth)
            .build()?;
        Environment::Channel(g, [10.0, length, width], teeth)
    } else if name == "intersection-delta0.05" {
        Environment::Intersection(Intersection::new(0.05).build()?)
    } else if let Some(l) = lambda_of(name, "u-trap-lambda") {
        Environment::UTrap(UTrap::new(1.0, l).with_traps(PHASES).build()?)
    } else if let Some(l) = lambda_of(name, "phase-gadget-lambda") {
        Environment::Gadgets(PhaseGadget::new(l, 1.0).build()?)
    } else if let Some((k, l)) = name
        .strip_prefix("gadget-tree-k")
        .and_then(|r| r.split_once("-lambda"))
        .and_then(|(k, l)| Some((k.parse::<usize>().ok()?, l.parse::<f64>().ok()?)))
    {
        Environment::Gadgets(trackability_gadgets::GadgetTree::new(l, 1.0, k).build()?)
    } else if let Some(l) = lambda_of(name, "decoy-comb-lambda") {
        Environment::Comb(DecoyComb::new(l, 1.0).build()?, l)
    } else {
        bail!(
            "unknown fixture {name:?} (expected one of {})",
            NAMES.join(", ")
        )
    };
    Ok(Fixture { env })
}

/// A polyline to draw and its CSS class.
pub(crate) type ClassedPath = (Vec<Point>, &'static str);

impl Fixture {
    /// The domain.
    pub(crate) fn domain(&self) -> Arc<Domain> {
        match &self.env {
            Environment::Channel(g, ..) => g.domain.clone(),
            Environment::Intersection(g) => g.domain.clone(),
            Environment::UTrap(u) => u.tree.domain.clone(),
            Environment::Gadgets(g) => g.tree.domain.clone(),
            Environment::Comb(c, _) => c.domain.clone(),
        }
    }

    /// The tree of ribbons, if the fixture has one.
    pub(crate) fn tree(&self) -> Option<&BranchTree> {
        match &self.env {
            Environment::UTrap(u) => Some(&u.tree),
            Environment::Gadgets(g) => Some(&g.tree),
            _ => None,
        }
    }

    /// The lambda the fixture was built for.
    pub(crate) fn lambda(&self) -> Option<f64> {
        match &self.env {
            Environment::UTrap(u) => Some(u.lambda),
            Environment::Gadgets(g) => Some(g.lambda),
            Environment::Comb(_, l) => Some(*l),
            _ => None,
        }
    }

    /// Named points, paths and the certificate as GeoJSON features.
    pub(crate) fn features(&self) -> Result<Vec<Value>> {
        let mut out = Vec::new();
        match &self.env {
            Environment::Channel(g, [span, length, width], teeth) => {
                let path = MeshEngine::new(g.domain.clone())
                    .shortest_path(g.a, g.b)?
                    .context("a channel's ports are connected")?;
                let c = g.certificate;
                out.push(point_feature("a", g.a, json!({})));
                out.push(point_feature("b", g.b, json!({})));
                out.push(path_feature("a-b", &path.points, json!({})));
                out.push(certificate(json!({
                    "gadget": "channel",
                    "parameters": {"span": span, "length": length, "width": width, "teeth": teeth},
                    "measured": {
                        "length_mesh": c.length_mesh,
                        "length_visibility": c.length_visibility,
                        "width": c.width,
                        "amplitude": c.amplitude,
                        "iterations": c.iterations,
                    },
                })));
            }
            Environment::Intersection(g) => {
                for (n, p) in ["a", "b", "c"].iter().zip(g.ports) {
                    out.push(point_feature(n, p, json!({})));
                }
                let c = g.certificate;
                out.push(certificate(json!({
                    "gadget": "intersection",
                    "parameters": {"delta": c.delta},
                    "measured": {
                        "pairwise_mesh": c.pairwise_mesh,
                        "pairwise_visibility": c.pairwise_visibility,
                    },
                })));
            }
            Environment::UTrap(u) => {
                tree_features(&u.tree, &mut out);
                let c = &u.certificate;
                out.push(certificate(json!({
                    "gadget": "u-trap-chain",
                    "parameters": {"lambda": u.lambda, "d0": c.d0, "traps": u.tree.phases(), "width": c.width},
                    "vertices": u.tree.vertex_count(),
                    "measured": {
                        "report_offset": c.report_offset,
                        "report_offset_limit": c.d0 / (2.0 * u.lambda),
                        "prefix_error": c.prefix_error,
                        "trap_margin": c.trap_margin,
                        "guaranteed_rate": c.guaranteed_rate,
                        "half_width": c.half_width,
                    },
                })));
            }
            Environment::Gadgets(g) => {
                tree_features(&g.tree, &mut out);
                let per: Vec<Value> = g
                    .certificates
                    .iter()
                    .enumerate()
                    .map(|(i, c)| {
                        json!({
                            "gadget": i, "depth": c.depth, "d": c.d, "length": c.length,
                            "lengths_mesh": c.lengths_mesh, "lengths_visibility": c.lengths_visibility,
                            "p1_prefix_error": c.prefix_error, "p2_report_ratio": c.report_ratio,
                            "p3_growth_margin": c.growth_margin, "p4_entry_error": c.entry_error,
                            "samples": c.samples,
                        })
                    })
                    .collect();
                out.push(certificate(json!({
                    "gadget": if g.tree.phases() == 1 { "phase-gadget" } else { "gadget-tree" },
                    "parameters": {"lambda": g.lambda, "d0": g.tree.d0, "k": g.tree.phases(), "delta": g.delta},
                    "vertices": g.tree.vertex_count(),
                    "gadgets": g.tree.branches.len(),
                    "narrowest_width": 2.0 * g.delta,
                    "measured": per,
                })));
            }
            Environment::Comb(c, l) => {
                out.push(point_feature("start", c.start, json!({})));
                for (i, t) in c.teeth.iter().enumerate() {
                    out.push(point_feature(
                        &format!("tooth{i}"),
                        t.base,
                        json!({"d": t.d, "depth": t.depth}),
                    ));
                }
                out.push(certificate(json!({
                    "gadget": "decoy-comb",
                    "parameters": {"lambda": l, "d0": 1.0, "phases": c.teeth.len() - 1},
                    "half_width": c.half_width,
                    "duration": c.duration,
                })));
            }
        }
        Ok(out)
    }

    /// The paths to draw (with a class each) and the points to mark.
    pub(crate) fn drawing(&self) -> (Vec<ClassedPath>, Vec<(Point, String)>) {
        let mut paths = Vec::new();
        let mut points = Vec::new();
        if let Some(tree) = self.tree() {
            points.push((tree.start, "start".to_string()));
            for (i, b) in tree.branches.iter().enumerate() {
                for (end, class) in [(End::A, "path-a"), (End::B, "path-b"), (End::C, "path-c")] {
                    paths.push((b.path(end).points.clone(), class));
                }
                points.push((b.root, format!("g{i}")));
            }
        } else if let Environment::Channel(g, ..) = &self.env {
            if let Ok(Some(p)) = MeshEngine::new(g.domain.clone()).shortest_path(g.a, g.b) {
                paths.push((p.points, "path"));
            }
        } else if let Environment::Intersection(g) = &self.env {
            for (n, p) in ["a", "b", "c"].iter().zip(g.ports) {
                points.push((p, n.to_string()));
            }
        } else if let Environment::Comb(c, _) = &self.env {
            points.push((c.start, "start".into()));
            points.push((c.target_start, "target".into()));
        }
        (paths, points)
    }
}

fn point_feature(name: &str, p: Point, extra: Value) -> Value {
    let mut props = json!({"role": "point", "name": name});
    if let (Some(m), Some(e)) = (props.as_object_mut(), extra.as_object()) {
        m.extend(e.clone());
    }
    json!({"type": "Feature", "properties": props, "geometry": {"type": "Point", "coordinates": [p.x, p.y]}})
}

fn path_feature(name: &str, pts: &[Point], extra: Value) -> Value {
    let mut props = json!({"role": "path", "name": name});
    if let (Some(m), Some(e)) = (props.as_object_mut(), extra.as_object()) {
        m.extend(e.clone());
    }
    json!({
        "type": "Feature",
        "properties": props,
        "geometry": {"type": "LineString", "coordinates": pts.iter().map(|p| [p.x, p.y]).collect::<Vec<_>>()},
    })
}

fn certificate(mut props: Value) -> Value {
    if let Some(m) = props.as_object_mut() {
        m.insert("role".into(), json!("certificate"));
    }
    json!({"type": "Feature", "properties": props, "geometry": null})
}

/// The start, each ribbon's named points (`g<i>.root`, `.q_a`, `.q_b`, `.q_c`) and
/// measured paths (`g<i>.a`, `.b`, `.c`).
fn tree_features(tree: &BranchTree, out: &mut Vec<Value>) {
    out.push(point_feature("start", tree.start, json!({"d0": tree.d0})));
    for (i, b) in tree.branches.iter().enumerate() {
        let info = json!({"gadget": i, "depth": b.depth});
        out.push(point_feature(&format!("g{i}.root"), b.root, info.clone()));
        for (k, n) in ["q_a", "q_b", "q_c"].iter().enumerate() {
            out.push(point_feature(&format!("g{i}.{n}"), b.ends[k], info.clone()));
        }
        for (k, n) in ["a", "b", "c"].iter().enumerate() {
            let mut props = info.clone();
            if let Some(m) = props.as_object_mut() {
                m.insert("length".into(), json!(b.paths[k].length));
                m.insert("d".into(), json!(b.d));
            }
            out.push(path_feature(
                &format!("g{i}.{n}"),
                &b.paths[k].points,
                props,
            ));
        }
    }
}
