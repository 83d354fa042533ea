//! The paper's lower-bound environments: one builder class per gadget,
//! each building (with the GIL released) a `Gadget`, which holds the
//! domain, the named points, the measured paths and the certificate: what
//! the gadgets crate's catalog lists for a fixture file.

use std::sync::Arc;

use pyo3::prelude::*;
use pyo3::types::PyDict;

use trackability_gadgets::catalog::{self, CatalogError, Environment, Feature, Fixture};
use trackability_gadgets::{
    Channel as RustChannel, DecoyComb as RustDecoyComb, GadgetError as RustGadgetError,
    GadgetTree as RustGadgetTree, Intersection as RustIntersection, PhaseGadget as RustPhaseGadget,
    UTrap as RustUTrap,
};

use crate::domain::{Domain, Path};
use crate::GadgetError;

fn gadget_error(e: &dyn std::fmt::Display) -> PyErr {
    GadgetError::new_err(e.to_string())
}

/// A built gadget: its domain, named points, measured paths and
/// certificate.
#[pyclass(module = "trackability", frozen)]
pub(crate) struct Gadget {
    pub(crate) fixture: Arc<Fixture>,
    /// The catalog's name, if it is a named fixture.
    pub(crate) name: Option<String>,
    features: Vec<Feature>,
    domain: Py<Domain>,
}

impl Gadget {
    /// Wraps a built environment, its features listed once.
    fn new(py: Python<'_>, fixture: Fixture, name: Option<String>) -> PyResult<Self> {
        let features = fixture.features().map_err(|e| gadget_error(&e))?;
        let domain = Py::new(py, Domain::of_arc(fixture.domain()))?;
        Ok(Self {
            fixture: Arc::new(fixture),
            name,
            features,
            domain,
        })
    }

    /// Builds `build` with the GIL released and wraps it.
    fn built(
        py: Python<'_>,
        build: impl FnOnce() -> Result<Environment, RustGadgetError> + Send,
    ) -> PyResult<Self> {
        let env = py.allow_threads(build).map_err(|e| gadget_error(&e))?;
        Self::new(py, env.into(), None)
    }
}

#[pymethods]
impl Gadget {
    /// Free space.
    #[getter]
    fn domain(&self, py: Python<'_>) -> Py<Domain> {
        self.domain.clone_ref(py)
    }

    /// The kind of gadget: channel, intersection, u-trap-chain,
    /// phase-gadget, gadget-tree or decoy-comb.
    #[getter]
    fn kind(&self) -> &'static str {
        self.fixture.kind()
    }

    /// The catalog's name (for `fixture(name)`), else None.
    #[getter]
    fn name(&self) -> Option<String> {
        self.name.clone()
    }

    /// The lambda it was built for (None for channels and intersections).
    #[getter]
    fn lambda_(&self) -> Option<f64> {
        self.fixture.lambda()
    }

    /// The tracker's start, where the gadget has one (trees, the comb).
    #[getter]
    fn tracker_start(&self) -> Option<(f64, f64)> {
        self.fixture.tracker_start().map(|p| (p.x, p.y))
    }

    /// The named points: {name: (x, y)} (`start`, `g0.root`, `g0.q_a`,
    /// ..., `a`, `b`, `tooth1`, ...).
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for f in &self.features {
            if let Feature::Point { name, at, .. } = f {
                d.set_item(name, (at.x, at.y))?;
            }
        }
        Ok(d)
    }

    /// The measured shortest paths: {name: Path} (`a-b`, `g0.a`, ...).
    #[getter]
    fn paths<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for f in &self.features {
            if let Feature::Path { name, path, .. } = f {
                d.set_item(name, Py::new(py, Path::of(path.clone()))?)?;
            }
        }
        Ok(d)
    }

    /// What the builder measured, as the fixture file's certificate
    /// feature holds it (a dict).
    #[getter]
    fn certificate<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let text = serde_json::Value::Object(catalog::certificate_of(&self.features)).to_string();
        py.import("json")?.call_method1("loads", (text,))
    }

    /// The fixture file's text: the domain, the named points, the paths and
    /// the certificate as one GeoJSON FeatureCollection (what `trackability
    /// fixtures` writes for a named one).
    fn to_geojson(&self) -> PyResult<String> {
        self.fixture.geojson().map_err(|e| gadget_error(&e))
    }

    fn __repr__(&self) -> String {
        format!(
            "Gadget({}{}, {} vertices)",
            self.fixture.kind(),
            self.name
                .as_ref()
                .map_or(String::new(), |n| format!(" {n:?}")),
            self.fixture.domain().num_vertices()
        )
    }
}

/// The catalog's fixture `name` (`trackability fixtures` lists them:
/// u-trap-lambda8, gadget-tree-k3-lambda4, ...), built.
#[pyfunction]
pub(crate) fn fixture(py: Python<'_>, name: &str) -> PyResult<Gadget> {
    let built = py
        .allow_threads(|| catalog::build(name))
        .map_err(|e: CatalogError| gadget_error(&e))?;
    Gadget::new(py, built, Some(name.to_string()))
}

/// A channel between two ports `span` apart whose shortest path has
/// length `length` (a zigzag corridor of `width`, `teeth` bends).
#[pyclass(module = "trackability", frozen)]
pub(crate) struct Channel {
    #[pyo3(get)]
    span: f64,
    #[pyo3(get)]
    length: f64,
    #[pyo3(get)]
    width: Option<f64>,
    #[pyo3(get)]
    teeth: Option<usize>,
}

#[pymethods]
impl Channel {
    #[new]
    #[pyo3(signature = (span, length, *, width=None, teeth=None))]
    fn new(span: f64, length: f64, width: Option<f64>, teeth: Option<usize>) -> Self {
        Self {
            span,
            length,
            width,
            teeth,
        }
    }

    /// Builds and certifies the channel.
    fn build(&self, py: Python<'_>) -> PyResult<Gadget> {
        let mut b = RustChannel::new(self.span, self.length);
        if let Some(w) = self.width {
            b = b.with_width(w);
        }
        if let Some(t) = self.teeth {
            b = b.with_teeth(t);
        }
        Gadget::built(py, move || b.into_environment())
    }
}

/// Three ports at pairwise distance 2 `delta`.
#[pyclass(module = "trackability", frozen)]
pub(crate) struct Intersection {
    #[pyo3(get)]
    delta: f64,
    #[pyo3(get)]
    arm: Option<f64>,
}

#[pymethods]
impl Intersection {
    #[new]
    #[pyo3(signature = (delta, *, arm=None))]
    fn new(delta: f64, arm: Option<f64>) -> Self {
        Self { delta, arm }
    }

    /// Builds and certifies the intersection.
    fn build(&self, py: Python<'_>) -> PyResult<Gadget> {
        let mut b = RustIntersection::new(self.delta);
        if let Some(a) = self.arm {
            b = b.with_arm(a);
        }
        Gadget::built(py, move || {
            Ok(Environment::Intersection(Arc::new(b.build()?)))
        })
    }
}

/// The U-trap chain of the Euclidean-error lower bound (Theorem 6) for
/// precision `lambda_`, start distance `d0`, `traps` traps.
#[pyclass(module = "trackability", frozen)]
pub(crate) struct UTrap {
    #[pyo3(get)]
    lambda_: f64,
    #[pyo3(get)]
    d0: f64,
    #[pyo3(get)]
    traps: Option<usize>,
    #[pyo3(get)]
    growth: Option<f64>,
    #[pyo3(get)]
    width: Option<f64>,
}

#[pymethods]
impl UTrap {
    #[new]
    #[pyo3(signature = (lambda_, *, d0=1.0, traps=None, growth=None, width=None))]
    fn new(
        lambda_: f64,
        d0: f64,
        traps: Option<usize>,
        growth: Option<f64>,
        width: Option<f64>,
    ) -> Self {
        Self {
            lambda_,
            d0,
            traps,
            growth,
            width,
        }
    }

    /// Builds and certifies the chain.
    fn build(&self, py: Python<'_>) -> PyResult<Gadget> {
        let mut b = RustUTrap::new(self.d0, self.lambda_);
        if let Some(k) = self.traps {
            b = b.with_traps(k);
        }
        if let Some(r) = self.growth {
            b = b.with_growth(r);
        }
        if let Some(w) = self.width {
            b = b.with_width(w);
        }
        Gadget::built(py, move || Ok(Environment::UTrap(Arc::new(b.build()?))))
    }
}

/// The phase gadget of the Lemma for precision `lambda_` and design
/// distance `d` (P1 to P4 certified).
#[pyclass(module = "trackability", frozen)]
pub(crate) struct PhaseGadget {
    #[pyo3(get)]
    lambda_: f64,
    #[pyo3(get)]
    d: f64,
    #[pyo3(get)]
    rung: Option<f64>,
    #[pyo3(get)]
    delta: Option<f64>,
}

#[pymethods]
impl PhaseGadget {
    #[new]
    #[pyo3(signature = (lambda_, *, d=1.0, rung=None, delta=None))]
    fn new(lambda_: f64, d: f64, rung: Option<f64>, delta: Option<f64>) -> Self {
        Self {
            lambda_,
            d,
            rung,
            delta,
        }
    }

    /// Builds and certifies the gadget.
    fn build(&self, py: Python<'_>) -> PyResult<Gadget> {
        let mut b = RustPhaseGadget::new(self.lambda_, self.d);
        if let Some(r) = self.rung {
            b = b.with_rung(r);
        }
        if let Some(dl) = self.delta {
            b = b.with_delta(dl);
        }
        Gadget::built(py, move || Ok(Environment::Gadgets(Arc::new(b.build()?))))
    }
}

/// The gadget tree of Theorem 7: `k` phases of phase gadgets for
/// precision `lambda_` from start distance `d0`. Deeper trees run their
/// first depths straight and, where that is not enough, narrow their
/// ribbons (six phases fit at lambda 2, 4 and 8); the certificate's
/// `layout` says which (`straight_depths`, `sep_divisor`). A tree no
/// layout holds raises GadgetError.
#[pyclass(module = "trackability", frozen)]
pub(crate) struct GadgetTree {
    #[pyo3(get)]
    lambda_: f64,
    #[pyo3(get)]
    k: usize,
    #[pyo3(get)]
    d0: f64,
    #[pyo3(get)]
    rung: Option<f64>,
    #[pyo3(get)]
    delta: Option<f64>,
}

#[pymethods]
impl GadgetTree {
    #[new]
    #[pyo3(signature = (lambda_, k, *, d0=1.0, rung=None, delta=None))]
    fn new(lambda_: f64, k: usize, d0: f64, rung: Option<f64>, delta: Option<f64>) -> Self {
        Self {
            lambda_,
            k,
            d0,
            rung,
            delta,
        }
    }

    /// Builds and certifies the tree.
    fn build(&self, py: Python<'_>) -> PyResult<Gadget> {
        let mut b = RustGadgetTree::new(self.lambda_, self.d0, self.k);
        if let Some(r) = self.rung {
            b = b.with_rung(r);
        }
        if let Some(dl) = self.delta {
            b = b.with_delta(dl);
        }
        Gadget::built(py, move || Ok(Environment::Gadgets(Arc::new(b.build()?))))
    }
}

/// The decoy comb, on which ModifiedGreedy's upper bound is attained,
/// for precision `lambda_` and start distance `d0`.
#[pyclass(module = "trackability", frozen)]
pub(crate) struct DecoyComb {
    #[pyo3(get)]
    lambda_: f64,
    #[pyo3(get)]
    d0: f64,
    #[pyo3(get)]
    phases: Option<usize>,
}

#[pymethods]
impl DecoyComb {
    #[new]
    #[pyo3(signature = (lambda_, *, d0=1.0, phases=None))]
    fn new(lambda_: f64, d0: f64, phases: Option<usize>) -> Self {
        Self {
            lambda_,
            d0,
            phases,
        }
    }

    /// Builds the comb.
    fn build(&self, py: Python<'_>) -> PyResult<Gadget> {
        let mut b = RustDecoyComb::new(self.lambda_, self.d0);
        if let Some(n) = self.phases {
            b = b.with_phases(n);
        }
        let (l, d0) = (self.lambda_, self.d0);
        Gadget::built(py, move || {
            Ok(Environment::Comb(Arc::new(b.build()?), l, d0))
        })
    }
}
