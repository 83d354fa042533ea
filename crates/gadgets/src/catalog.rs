//! The named environments: what `trackability fixtures` writes, what
//! `play --fixture NAME` plays on and what the Python package's gadget
//! builders return. An [`Environment`] is a built gadget of any kind; a
//! [`Fixture`] is one with its named points, measured paths and
//! certificate ([`Feature`]s, in the order the fixture files list them).

use crate::{
    BranchTree, Channel, ChannelGadget, Comb, DecoyComb, GadgetError, GadgetNetwork, GadgetTree,
    Intersection, IntersectionGadget, PhaseGadget, UTrap, UTrapChain,
};
use serde_json::{json, Map, Value};
use std::sync::Arc;
use trackability_geometry::{Domain, MeshEngine, Path, Point, QueryError, ShortestPathEngine};

/// The traps of the U-trap chains the catalog names (and `reproduce`
/// plays); `reproduce --quick` also plays gadget trees of this depth (the
/// full run six phases). A gadget tree's name gives its own depth.
pub const PHASES: usize = 3;

/// Every fixture's name, in the order written.
pub const NAMES: &[&str] = &[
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
    "gadget-tree-k6-lambda2",
    "decoy-comb-lambda4",
];

/// Why a fixture could not be had.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CatalogError {
    /// No fixture has the name.
    #[error("unknown fixture {name:?} (expected one of {})", NAMES.join(", "))]
    Unknown {
        /// The name asked for.
        name: String,
    },
    /// The builder failed (parameters out of range, a property not
    /// certified).
    #[error(transparent)]
    Build(#[from] GadgetError),
    /// A channel's ports could not be joined (a builder bug).
    #[error("the channel's ports: {0}")]
    Query(#[from] QueryError),
    /// A channel's ports lie in different components (a builder bug).
    #[error("the channel's ports are not connected")]
    Disconnected,
}

/// A built environment of any kind.
#[derive(Clone, Debug)]
pub enum Environment {
    /// A channel of prescribed length, with the builder that made it.
    Channel(Arc<ChannelGadget>, Channel),
    /// An intersection.
    Intersection(Arc<IntersectionGadget>),
    /// A U-trap chain.
    UTrap(Arc<UTrapChain>),
    /// Phase gadgets (one, or a tree).
    Gadgets(Arc<GadgetNetwork>),
    /// The decoy comb, its lambda and d0.
    Comb(Arc<Comb>, f64, f64),
}

/// A named point, path or certificate of a fixture, with its GeoJSON
/// properties besides `role` and `name`.
#[derive(Clone, Debug)]
pub enum Feature {
    /// A named point (a port, a junction, a start).
    Point {
        /// Its name (`start`, `g0.root`, `tooth1`, ...).
        name: String,
        /// Where it is.
        at: Point,
        /// Further properties (the ribbon's index and depth, a tooth's d).
        properties: Map<String, Value>,
    },
    /// A measured shortest path.
    Path {
        /// Its name (`a-b`, `g0.a`, ...).
        name: String,
        /// The path.
        path: Path,
        /// Further properties (its length, the ribbon's design distance).
        properties: Map<String, Value>,
    },
    /// What the builder measured.
    Certificate(Map<String, Value>),
}

impl Feature {
    /// The feature as GeoJSON (`role` point, path or certificate).
    pub fn to_geojson(&self) -> Value {
        let with = |role: &str, name: Option<&str>, extra: &Map<String, Value>| {
            let mut props = Map::new();
            props.insert("role".into(), role.into());
            if let Some(n) = name {
                props.insert("name".into(), n.into());
            }
            props.extend(extra.clone());
            Value::Object(props)
        };
        match self {
            Feature::Point {
                name,
                at,
                properties,
            } => json!({
                "type": "Feature",
                "properties": with("point", Some(name), properties),
                "geometry": {"type": "Point", "coordinates": [at.x, at.y]},
            }),
            Feature::Path {
                name,
                path,
                properties,
            } => json!({
                "type": "Feature",
                "properties": with("path", Some(name), properties),
                "geometry": {
                    "type": "LineString",
                    "coordinates": path.points.iter().map(|p| [p.x, p.y]).collect::<Vec<_>>(),
                },
            }),
            Feature::Certificate(properties) => json!({
                "type": "Feature",
                "properties": with("certificate", None, properties),
                "geometry": null,
            }),
        }
    }
}

/// A built environment and what it names.
#[derive(Clone, Debug)]
pub struct Fixture {
    /// What was built.
    pub env: Environment,
}

fn lambda_of(name: &str, prefix: &str) -> Option<f64> {
    name.strip_prefix(prefix)?.parse().ok()
}

/// Builds the fixture `name` (one of [`NAMES`], or the same pattern with
/// other numbers: `u-trap-lambda3`, `gadget-tree-k2-lambda4`, ...).
///
/// # Errors
/// An unknown name; a builder's error.
pub fn build(name: &str) -> Result<Fixture, CatalogError> {
    let unknown = || CatalogError::Unknown {
        name: name.to_string(),
    };
    let env = if let Some(rest) = name.strip_prefix("channel-span10-length") {
        let (length, width, teeth) = match rest {
            "14" => (14.0, 0.2, 6),
            "30" => (30.0, 0.1, 12),
            _ => return Err(unknown()),
        };
        Channel::new(10.0, length)
            .with_width(width)
            .with_teeth(teeth)
            .into_environment()?
    } else if name == "intersection-delta0.05" {
        Environment::Intersection(Arc::new(Intersection::new(0.05).build()?))
    } else if let Some(l) = lambda_of(name, "u-trap-lambda") {
        Environment::UTrap(Arc::new(UTrap::new(1.0, l).with_traps(PHASES).build()?))
    } else if let Some(l) = lambda_of(name, "phase-gadget-lambda") {
        Environment::Gadgets(Arc::new(PhaseGadget::new(l, 1.0).build()?))
    } else if let Some((k, l)) = name
        .strip_prefix("gadget-tree-k")
        .and_then(|r| r.split_once("-lambda"))
        .and_then(|(k, l)| Some((k.parse::<usize>().ok()?, l.parse::<f64>().ok()?)))
    {
        Environment::Gadgets(Arc::new(GadgetTree::new(l, 1.0, k).build()?))
    } else if let Some(l) = lambda_of(name, "decoy-comb-lambda") {
        Environment::Comb(Arc::new(DecoyComb::new(l, 1.0).build()?), l, 1.0)
    } else {
        return Err(unknown());
    };
    Ok(Fixture { env })
}

impl Channel {
    /// Builds the channel as an [`Environment`] (which keeps the builder's
    /// parameters for the certificate).
    ///
    /// # Errors
    /// The builder's.
    pub fn into_environment(self) -> Result<Environment, GadgetError> {
        Ok(Environment::Channel(Arc::new(self.build()?), self))
    }
}

impl From<Environment> for Fixture {
    fn from(env: Environment) -> Self {
        Self { env }
    }
}

impl Fixture {
    /// The domain.
    pub fn domain(&self) -> Arc<Domain> {
        match &self.env {
            Environment::Channel(g, _) => g.domain.clone(),
            Environment::Intersection(g) => g.domain.clone(),
            Environment::UTrap(u) => u.tree.domain.clone(),
            Environment::Gadgets(g) => g.tree.domain.clone(),
            Environment::Comb(c, ..) => c.domain.clone(),
        }
    }

    /// The tree of ribbons, if the fixture has one.
    pub fn tree(&self) -> Option<&BranchTree> {
        match &self.env {
            Environment::UTrap(u) => Some(&u.tree),
            Environment::Gadgets(g) => Some(&g.tree),
            _ => None,
        }
    }

    /// The decoy comb, if the fixture is one.
    pub fn comb(&self) -> Option<&Comb> {
        match &self.env {
            Environment::Comb(c, ..) => Some(c),
            _ => None,
        }
    }

    /// The lambda the fixture was built for.
    pub fn lambda(&self) -> Option<f64> {
        match &self.env {
            Environment::UTrap(u) => Some(u.lambda),
            Environment::Gadgets(g) => Some(g.lambda),
            Environment::Comb(_, l, _) => Some(*l),
            _ => None,
        }
    }

    /// The tracker's start, where the fixture has one (trees, the comb).
    pub fn tracker_start(&self) -> Option<Point> {
        self.tree()
            .map(|t| t.start)
            .or(self.comb().map(|c| c.start))
    }

    /// The kind of gadget, as its certificate names it.
    pub fn kind(&self) -> &'static str {
        match &self.env {
            Environment::Channel(..) => "channel",
            Environment::Intersection(_) => "intersection",
            Environment::UTrap(_) => "u-trap-chain",
            Environment::Gadgets(g) if g.tree.phases() == 1 => "phase-gadget",
            Environment::Gadgets(_) => "gadget-tree",
            Environment::Comb(..) => "decoy-comb",
        }
    }

    /// Named points, measured paths and the certificate, in the order of
    /// the fixture files.
    ///
    /// # Errors
    /// A channel whose ports are not connected (a builder bug).
    pub fn features(&self) -> Result<Vec<Feature>, CatalogError> {
        let mut out = Vec::new();
        let obj = |v: Value| match v {
            Value::Object(m) => m,
            _ => Map::new(),
        };
        let kind = self.kind();
        match &self.env {
            Environment::Channel(g, builder) => {
                let path = MeshEngine::new(g.domain.clone())
                    .shortest_path(g.a, g.b)?
                    .ok_or(CatalogError::Disconnected)?;
                let c = g.certificate;
                out.push(point("a", g.a, Map::new()));
                out.push(point("b", g.b, Map::new()));
                out.push(Feature::Path {
                    name: "a-b".into(),
                    path,
                    properties: Map::new(),
                });
                out.push(Feature::Certificate(obj(json!({
                    "gadget": kind,
                    "parameters": {
                        "span": builder.span(), "length": builder.length(),
                        "width": builder.width(), "teeth": builder.teeth(),
                    },
                    "measured": {
                        "length_mesh": c.length_mesh,
                        "length_visibility": c.length_visibility,
                        "width": c.width,
                        "amplitude": c.amplitude,
                        "iterations": c.iterations,
                    },
                }))));
            }
            Environment::Intersection(g) => {
                for (n, p) in ["a", "b", "c"].iter().zip(g.ports) {
                    out.push(point(n, p, Map::new()));
                }
                let c = g.certificate;
                out.push(Feature::Certificate(obj(json!({
                    "gadget": kind,
                    "parameters": {"delta": c.delta},
                    "measured": {
                        "pairwise_mesh": c.pairwise_mesh,
                        "pairwise_visibility": c.pairwise_visibility,
                    },
                }))));
            }
            Environment::UTrap(u) => {
                tree_features(&u.tree, &mut out);
                let c = &u.certificate;
                out.push(Feature::Certificate(obj(json!({
                    "gadget": kind,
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
                }))));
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
                            "p3_growth_margin": c.growth_margin,
                            "p3_certified_margin": c.certified_growth_margin,
                            "p3_covering_radius": c.covering_radius,
                            "p4_entry_error": c.entry_error,
                            "samples": c.samples,
                        })
                    })
                    .collect();
                out.push(Feature::Certificate(obj(json!({
                    "gadget": kind,
                    "parameters": {"lambda": g.lambda, "d0": g.tree.d0, "k": g.tree.phases(), "delta": g.delta},
                    "vertices": g.tree.vertex_count(),
                    "gadgets": g.tree.branches.len(),
                    "narrowest_width": 2.0 * g.delta,
                    "layout": {
                        "straight_depths": g.tree.straight_depths,
                        "sep_divisor": g.sep_divisor,
                    },
                    "measured": per,
                }))));
            }
            Environment::Comb(c, l, d0) => {
                out.push(point("start", c.start, Map::new()));
                for (i, t) in c.teeth.iter().enumerate() {
                    out.push(point(
                        &format!("tooth{i}"),
                        t.base,
                        obj(json!({"d": t.d, "depth": t.depth})),
                    ));
                }
                out.push(Feature::Certificate(obj(json!({
                    "gadget": kind,
                    "parameters": {"lambda": l, "d0": d0, "phases": c.teeth.len() - 1},
                    "half_width": c.half_width,
                    "duration": c.duration,
                }))));
            }
        }
        Ok(out)
    }

    /// The certificate's properties (what the builder measured).
    ///
    /// # Errors
    /// As [`Fixture::features`].
    pub fn certificate(&self) -> Result<Map<String, Value>, CatalogError> {
        Ok(certificate_of(&self.features()?))
    }

    /// The fixture file's text: the domain and the features as one GeoJSON
    /// FeatureCollection.
    ///
    /// # Errors
    /// As [`Fixture::features`].
    pub fn geojson(&self) -> Result<String, CatalogError> {
        let features = self.features()?.iter().map(Feature::to_geojson).collect();
        Ok(trackability_geometry::io::geojson_format::write(
            &self.domain(),
            features,
        ))
    }
}

/// The certificate among `features` (empty if there is none).
pub fn certificate_of(features: &[Feature]) -> Map<String, Value> {
    features
        .iter()
        .find_map(|f| match f {
            Feature::Certificate(c) => Some(c.clone()),
            _ => None,
        })
        .unwrap_or_default()
}

fn point(name: &str, at: Point, properties: Map<String, Value>) -> Feature {
    Feature::Point {
        name: name.to_string(),
        at,
        properties,
    }
}

/// The start, each ribbon's named points (`g<i>.root`, `.q_a`, `.q_b`,
/// `.q_c`) and measured paths (`g<i>.a`, `.b`, `.c`).
fn tree_features(tree: &BranchTree, out: &mut Vec<Feature>) {
    let mut start = Map::new();
    start.insert("d0".into(), tree.d0.into());
    out.push(point("start", tree.start, start));
    for (i, b) in tree.branches.iter().enumerate() {
        let mut info = Map::new();
        info.insert("gadget".into(), i.into());
        info.insert("depth".into(), b.depth.into());
        out.push(point(&format!("g{i}.root"), b.root, info.clone()));
        for (k, n) in ["q_a", "q_b", "q_c"].iter().enumerate() {
            out.push(point(&format!("g{i}.{n}"), b.ends[k], info.clone()));
        }
        for (k, n) in ["a", "b", "c"].iter().enumerate() {
            let mut props = info.clone();
            props.insert("length".into(), b.paths[k].length.into());
            props.insert("d".into(), b.d.into());
            out.push(Feature::Path {
                name: format!("g{i}.{n}"),
                path: b.paths[k].clone(),
                properties: props,
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_fixture_names_the_known_ones() {
        let e = build("u-trap").unwrap_err();
        assert!(matches!(e, CatalogError::Unknown { .. }));
        assert!(e.to_string().contains("gadget-tree-k3-lambda2"), "{e}");
        assert!(matches!(
            build("channel-span10-length15"),
            Err(CatalogError::Unknown { .. })
        ));
    }

    #[test]
    fn a_channels_features_are_its_ports_path_and_certificate() {
        let f: Fixture = Channel::new(10.0, 12.0).into_environment().unwrap().into();
        let features = f.features().unwrap();
        assert_eq!(features.len(), 4);
        let Feature::Path { path, .. } = &features[2] else {
            panic!("the third feature is the path")
        };
        assert!((path.length - 12.0).abs() < 1e-6, "{}", path.length);
        let c = f.certificate().unwrap();
        assert_eq!(c["gadget"], "channel");
        assert_eq!(c["parameters"]["teeth"], 8);
        assert_eq!(c["parameters"]["width"], 10.0 / 50.0);
        let text = f.geojson().unwrap();
        assert!(text.contains("\"role\":\"certificate\"") || text.contains("\"certificate\""));
    }

    #[test]
    fn a_trees_start_is_the_trackers_start() {
        let f = build("phase-gadget-lambda2").unwrap();
        assert_eq!(f.kind(), "phase-gadget");
        assert_eq!(f.tracker_start(), f.tree().map(|t| t.start));
        assert_eq!(f.lambda(), Some(2.0));
    }

    #[test]
    fn a_trees_certificate_names_its_layout() {
        // Straight depths and the ribbons' separation, as built.
        for (name, straight, divisor) in [
            ("gadget-tree-k2-lambda2", 0, 12.0),
            ("gadget-tree-k5-lambda2", 1, 12.0),
        ] {
            let c = build(name).unwrap().certificate().unwrap();
            assert_eq!(c["layout"]["straight_depths"], straight, "{name}");
            assert_eq!(c["layout"]["sep_divisor"], divisor, "{name}");
        }
    }
}
