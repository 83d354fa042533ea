//! The native part of the `trackability` Python package: a thin front on
//! the Rust crates. Domains are read and validated by the geometry crate,
//! queries answered by its engines (batches in parallel on rayon's
//! threads, with the GIL released), and every Rust error becomes one of
//! the package's exceptions with the message the command line prints.
//! The Python layer (`trackability/__init__.py`) adds shapely and
//! `__geo_interface__` input.

use std::sync::{Arc, OnceLock};

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray2};
use pyo3::exceptions::{PyException, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use trackability_geometry::io::{
    self, geojson_format, FormatError as RustFormatError, LoadError, ReadOptions,
};
use trackability_geometry::{
    distances_batch, Domain as RustDomain, DomainError as RustDomainError, MeshEngine, Point,
    PointLocation, QueryError as RustQueryError, RingRole, ShortestPathEngine, VisibilityEngine,
};

pyo3::create_exception!(
    _native,
    TrackabilityError,
    PyException,
    "The base of the package's errors."
);
pyo3::create_exception!(
    _native,
    DomainError,
    TrackabilityError,
    "Geometry that is not a valid domain; attributes ring, polygon, hole, vertex, edge and near \
     (x, y) say where, None where they do not apply."
);
pyo3::create_exception!(
    _native,
    FormatError,
    TrackabilityError,
    "A file or text that cannot be read as a domain."
);
pyo3::create_exception!(
    _native,
    QueryError,
    TrackabilityError,
    "A query endpoint outside free space or with a coordinate the predicates cannot handle."
);

/// A DomainError with its place as attributes.
fn domain_error(py: Python<'_>, e: &RustDomainError) -> PyErr {
    let err = DomainError::new_err(e.to_string());
    let (mut ring, mut vertex, mut edge, mut near) = (None, None, None, None);
    match e {
        RustDomainError::BadCoordinate {
            ring: r, vertex: v, ..
        } => {
            ring = Some(*r);
            vertex = Some(*v);
        }
        RustDomainError::TooFewVertices { ring: r, .. }
        | RustDomainError::ZeroArea { ring: r, .. }
        | RustDomainError::HoleOutside { ring: r, .. } => ring = Some(*r),
        RustDomainError::SelfIntersection {
            ring: r,
            edge_a,
            x,
            y,
            ..
        } => {
            ring = Some(*r);
            edge = Some(*edge_a);
            near = Some((*x, *y));
        }
        _ => {}
    }
    let value = err.value(py);
    // Each place an int, a str or (x, y), or None where it does not apply.
    fn opt<'py, T: IntoPyObject<'py>>(py: Python<'py>, v: Option<T>) -> PyObject {
        use pyo3::IntoPyObjectExt;
        v.and_then(|v| v.into_py_any(py).ok())
            .unwrap_or_else(|| py.None())
    }
    let hole = ring.and_then(|r| match r.role {
        RingRole::Hole(h) => Some(h),
        RingRole::Outer => None,
    });
    let ok = [
        ("ring", opt(py, ring.map(|r| r.to_string()))),
        ("polygon", opt(py, ring.map(|r| r.polygon))),
        ("hole", opt(py, hole)),
        ("vertex", opt(py, vertex)),
        ("edge", opt(py, edge)),
        ("near", opt(py, near)),
    ]
    .into_iter()
    .all(|(name, v)| value.setattr(name, v).is_ok());
    if ok {
        err
    } else {
        DomainError::new_err(e.to_string())
    }
}

/// A format error: a DomainError when the geometry was read but is not a
/// valid domain, else a FormatError.
fn format_error(py: Python<'_>, e: &RustFormatError, context: &str) -> PyErr {
    match e {
        RustFormatError::Domain(d) => domain_error(py, d),
        other => FormatError::new_err(format!("{context}{other}")),
    }
}

fn load_error(py: Python<'_>, e: &LoadError) -> PyErr {
    match e {
        LoadError::Format {
            path,
            source: RustFormatError::Domain(d),
        } => {
            let err = domain_error(py, d);
            let _ = err
                .value(py)
                .setattr("args", (format!("{}: {e}", path.display()),));
            err
        }
        other => FormatError::new_err(other.to_string()),
    }
}

/// A bad radius is a ValueError; no room left or a failed overlay, a
/// DomainError.
fn inflate_error(radius: f64, e: &trackability_geometry::InflateError) -> PyErr {
    match e {
        trackability_geometry::InflateError::BadRadius(_) => PyValueError::new_err(e.to_string()),
        other => DomainError::new_err(format!("radius {radius}: {other}")),
    }
}

fn query_error(e: &RustQueryError) -> PyErr {
    QueryError::new_err(e.to_string())
}

fn location_name(l: PointLocation) -> &'static str {
    match l {
        PointLocation::Free => "free",
        PointLocation::Boundary => "boundary",
        PointLocation::Blocked => "blocked",
        PointLocation::Outside => "outside",
    }
}

/// A shortest path: its length and waypoints.
#[pyclass(module = "trackability", frozen)]
struct Path {
    /// The Euclidean length.
    #[pyo3(get)]
    length: f64,
    points: Vec<Point>,
}

#[pymethods]
impl Path {
    /// The waypoints, start and goal included, as an (n, 2) float64 array.
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let mut a = Array2::<f64>::zeros((self.points.len(), 2));
        for (i, p) in self.points.iter().enumerate() {
            a[[i, 0]] = p.x;
            a[[i, 1]] = p.y;
        }
        a.into_pyarray(py)
    }

    /// The path as a GeoJSON LineString (the geo interface shapely reads).
    #[getter]
    fn __geo_interface__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("type", "LineString")?;
        let coords: Vec<(f64, f64)> = self.points.iter().map(|p| (p.x, p.y)).collect();
        d.set_item("coordinates", coords)?;
        Ok(d)
    }

    fn __len__(&self) -> usize {
        self.points.len()
    }

    fn __repr__(&self) -> String {
        format!(
            "Path(length={:?}, {} waypoints)",
            self.length,
            self.points.len()
        )
    }
}

/// A validated polygonal domain with its shortest-path engines (built on
/// first use and kept).
#[pyclass(module = "trackability", frozen)]
struct Domain {
    inner: Arc<RustDomain>,
    mesh: OnceLock<MeshEngine>,
    visibility: OnceLock<VisibilityEngine>,
}

impl Domain {
    fn wrap(d: RustDomain) -> Self {
        Self {
            inner: Arc::new(d),
            mesh: OnceLock::new(),
            visibility: OnceLock::new(),
        }
    }

    fn engine(&self, name: &str) -> PyResult<&(dyn ShortestPathEngine + Sync)> {
        match name {
            "mesh" => Ok(self
                .mesh
                .get_or_init(|| MeshEngine::new(self.inner.clone()))),
            "visibility" => Ok(self
                .visibility
                .get_or_init(|| VisibilityEngine::new(self.inner.clone()))),
            other => Err(PyValueError::new_err(format!(
                "engine {other:?}: expected \"mesh\" or \"visibility\""
            ))),
        }
    }
}

fn point(p: (f64, f64)) -> Point {
    Point::new(p.0, p.1)
}

#[pymethods]
impl Domain {
    /// Reads a domain file, the format by its extension (.geojson, .json,
    /// .wkt, .poly, .mesh, .map, .yaml). `max_vertices` caps its size;
    /// `unknown` says what a ROS map's unknown cells are ("blocked" or
    /// "free"); `radius` grows the obstacles by a robot's radius.
    #[staticmethod]
    #[pyo3(signature = (path, *, max_vertices=None, unknown="blocked", radius=None))]
    fn from_file(
        py: Python<'_>,
        path: std::path::PathBuf,
        max_vertices: Option<usize>,
        unknown: &str,
        radius: Option<f64>,
    ) -> PyResult<Self> {
        let mut options = ReadOptions::default();
        if let Some(m) = max_vertices {
            options.limits.max_vertices = m;
        }
        options.unknown = match unknown {
            "blocked" => io::ros_map::UnknownCells::Blocked,
            "free" => io::ros_map::UnknownCells::Free,
            other => {
                return Err(PyValueError::new_err(format!(
                    "unknown={other:?}: expected \"blocked\" or \"free\""
                )))
            }
        };
        let loaded = py
            .allow_threads(|| io::load_domain_with(&path, &options))
            .map_err(|e| load_error(py, &e))?;
        let domain = match radius {
            Some(r) => py
                .allow_threads(|| loaded.domain.inflate(r))
                .map_err(|e| inflate_error(r, &e))?,
            None => loaded.domain,
        };
        Ok(Self::wrap(domain))
    }

    /// A domain from GeoJSON text (a Polygon, MultiPolygon, Feature or
    /// FeatureCollection with roles, as the command line reads it).
    #[staticmethod]
    fn from_geojson_text(py: Python<'_>, text: &str) -> PyResult<Self> {
        let d = py
            .allow_threads(|| geojson_format::parse(text))
            .map_err(|e| format_error(py, &e, "GeoJSON: "))?;
        Ok(Self::wrap(d))
    }

    /// A domain from WKT (`POLYGON` or `MULTIPOLYGON`).
    #[staticmethod]
    fn from_wkt(py: Python<'_>, text: &str) -> PyResult<Self> {
        let d = py
            .allow_threads(|| io::parse_domain(text, io::Format::Wkt))
            .map_err(|e| format_error(py, &e, "WKT: "))?;
        Ok(Self::wrap(d))
    }

    /// The domain as GeoJSON text (a FeatureCollection with the domain's
    /// feature, which reads back as the same domain).
    fn to_geojson(&self) -> String {
        geojson_format::write(&self.inner, Vec::new())
    }

    /// The domain grown by a robot's radius (obstacles grown, outer
    /// boundary shrunk; every path keeps clearance >= radius).
    fn inflate(&self, py: Python<'_>, radius: f64) -> PyResult<Self> {
        let d = py
            .allow_threads(|| self.inner.inflate(radius))
            .map_err(|e| inflate_error(radius, &e))?;
        Ok(Self::wrap(d))
    }

    /// The number of vertices.
    #[getter]
    fn num_vertices(&self) -> usize {
        self.inner.num_vertices()
    }

    /// ((xmin, ymin), (xmax, ymax)).
    #[getter]
    fn bounds(&self) -> ((f64, f64), (f64, f64)) {
        let (lo, hi) = self.inner.bounding_box();
        ((lo.x, lo.y), (hi.x, hi.y))
    }

    /// The shortest path from `a` to `b` ((x, y) pairs), or None when they
    /// lie in different components. Raises QueryError for an endpoint
    /// outside free space.
    #[pyo3(signature = (a, b, engine="mesh"))]
    fn shortest_path(
        &self,
        py: Python<'_>,
        a: (f64, f64),
        b: (f64, f64),
        engine: &str,
    ) -> PyResult<Option<Path>> {
        let e = self.engine(engine)?;
        let found = py
            .allow_threads(|| e.shortest_path(point(a), point(b)))
            .map_err(|err| query_error(&err))?;
        Ok(found.map(|p| Path {
            length: p.length,
            points: p.points,
        }))
    }

    /// The distances of the rows (sx, sy, tx, ty) of an (n, 4) float64
    /// array, in parallel with the GIL released: (lengths, statuses), the
    /// lengths a float64 array (NaN unless the status is "ok"), the
    /// statuses "ok", "unreachable", "blocked" or "outside" as the command
    /// line's `distances` writes them.
    #[pyo3(signature = (queries, engine="mesh"))]
    fn distances<'py>(
        &self,
        py: Python<'py>,
        queries: PyReadonlyArray2<'py, f64>,
        engine: &str,
    ) -> PyResult<(Bound<'py, PyArray1<f64>>, Vec<&'static str>)> {
        let q = queries.as_array();
        if q.ncols() != 4 {
            return Err(PyValueError::new_err(format!(
                "queries: expected an (n, 4) array of sx, sy, tx, ty, got {} columns",
                q.ncols()
            )));
        }
        let pairs: Vec<(Point, Point)> = q
            .rows()
            .into_iter()
            .map(|r| (Point::new(r[0], r[1]), Point::new(r[2], r[3])))
            .collect();
        let e = self.engine(engine)?;
        let results = py.allow_threads(|| distances_batch(e, &pairs));
        let mut lengths = Vec::with_capacity(results.len());
        let mut statuses = Vec::with_capacity(results.len());
        for r in results {
            let (l, s) = match r {
                Ok(Some(l)) => (l, "ok"),
                Ok(None) => (f64::NAN, "unreachable"),
                Err(e) => (f64::NAN, e.status()),
            };
            lengths.push(l);
            statuses.push(s);
        }
        Ok((lengths.into_pyarray(py), statuses))
    }

    /// Where each row (x, y) of an (n, 2) float64 array lies: "free",
    /// "boundary", "blocked" (inside an obstacle) or "outside".
    fn locate(&self, points: PyReadonlyArray2<'_, f64>) -> PyResult<Vec<&'static str>> {
        let p = points.as_array();
        if p.ncols() != 2 {
            return Err(PyValueError::new_err(format!(
                "points: expected an (n, 2) array, got {} columns",
                p.ncols()
            )));
        }
        p.rows()
            .into_iter()
            .map(|r| {
                self.inner
                    .try_locate(Point::new(r[0], r[1]))
                    .map(location_name)
                    .map_err(|e| QueryError::new_err(format!("({}, {}): {e}", r[0], r[1])))
            })
            .collect()
    }

    /// The free point nearest to `p` and its distance: ((x, y), distance).
    fn nearest_free_point(&self, p: (f64, f64)) -> PyResult<((f64, f64), f64)> {
        let s = self
            .inner
            .nearest_free_point(point(p))
            .map_err(|e| QueryError::new_err(e.to_string()))?;
        Ok(((s.point.x, s.point.y), s.distance))
    }

    fn __repr__(&self) -> String {
        let holes: usize = self.inner.polygons().iter().map(|p| p.holes.len()).sum();
        format!(
            "Domain({} vertices, {} polygons, {holes} holes)",
            self.inner.num_vertices(),
            self.inner.polygons().len()
        )
    }
}

/// A played game's recorded samples, flattened: t, p, q, o (row-major,
/// `dim` columns), d, and the summary's JSON text.
type Recorded = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, String);

/// Plays one game in the plane (dim 2) or in R^3, named as the command
/// line names it; returns (t, p, q, o, d, summary JSON): the recorded
/// samples as arrays (p, q, o of shape (n, dim)) and `summary.json`'s
/// text. Plays with the GIL released.
#[pyfunction]
#[pyo3(signature = (tracker, target, sensor, lambda_=2.0, eps=1.0, sigma=1.0, d0=1.0, time=100.0, dt=0.01, seed=0, dim=2, alpha=None, window=None, beta=None))]
#[allow(clippy::too_many_arguments)]
fn play_json<'py>(
    py: Python<'py>,
    tracker: &str,
    target: &str,
    sensor: &str,
    lambda_: f64,
    eps: f64,
    sigma: f64,
    d0: f64,
    time: f64,
    dt: f64,
    seed: u64,
    dim: usize,
    alpha: Option<f64>,
    window: Option<usize>,
    beta: Option<f64>,
) -> PyResult<Bound<'py, pyo3::types::PyTuple>> {
    use trackability_game::plane_game::{plane_summary, play_named, sensor_by_name, Players};
    use trackability_game::simulation::GameConfig;
    use trackability_game::strategy::TrackerParams;
    let err = |e: &dyn std::fmt::Display| TrackabilityError::new_err(e.to_string());
    let cfg = GameConfig {
        sensor: sensor_by_name(sensor, lambda_, eps).map_err(|e| err(&e))?,
        sigma,
        d0,
        horizon: time,
        dt,
        ..GameConfig::default()
    };
    cfg.validate().map_err(|e| err(&e))?;
    let params = TrackerParams {
        window,
        beta,
        ..TrackerParams::default()
    };
    fn run<const D: usize>(
        players: Players<D>,
        cfg: &GameConfig,
        seed: u64,
    ) -> Result<Recorded, String> {
        let (o, alpha) = play_named(&players, cfg, &mut |_, _| {}).map_err(|e| e.to_string())?;
        let summary = plane_summary(&players, cfg, &o, alpha, Some(seed)).to_string();
        let flat =
            |f: fn(&trackability_game::simulation::Sample<D>) -> &trackability_game::Vector<D>| {
                o.samples
                    .iter()
                    .flat_map(|s| f(s).iter().copied())
                    .collect::<Vec<f64>>()
            };
        Ok((
            o.samples.iter().map(|s| s.t).collect(),
            flat(|s| &s.p),
            flat(|s| &s.q),
            flat(|s| &s.o),
            o.samples.iter().map(|s| s.d).collect(),
            summary,
        ))
    }
    let (tracker, target) = (tracker.to_string(), target.to_string());
    let result = match dim {
        2 => py.allow_threads(|| {
            let players = Players {
                tracker,
                params,
                target,
                alpha,
                seed,
                script: None,
            };
            run::<2>(players, &cfg, seed)
        }),
        3 => py.allow_threads(|| {
            let players = Players {
                tracker,
                params,
                target,
                alpha,
                seed,
                script: None,
            };
            run::<3>(players, &cfg, seed)
        }),
        other => {
            return Err(PyValueError::new_err(format!(
                "dim must be 2 or 3, got {other}"
            )))
        }
    }
    .map_err(TrackabilityError::new_err)?;
    let (t, p, q, o, d, summary) = result;
    let shape = |v: Vec<f64>| -> PyResult<Bound<'py, PyArray2<f64>>> {
        let n = v.len() / dim;
        Array2::from_shape_vec((n, dim), v)
            .map(|a| a.into_pyarray(py))
            .map_err(|e| TrackabilityError::new_err(e.to_string()))
    };
    let items: Vec<PyObject> = vec![
        t.into_pyarray(py).into_any().unbind(),
        shape(p)?.into_any().unbind(),
        shape(q)?.into_any().unbind(),
        shape(o)?.into_any().unbind(),
        d.into_pyarray(py).into_any().unbind(),
        summary.into_pyobject(py)?.into_any().unbind(),
    ];
    pyo3::types::PyTuple::new(py, items)
}

/// A sweep run's parameters as JSON (the Python layer passes them to Ray
/// tasks as text).
fn params_json(p: &trackability_game::sweep_table::Params) -> String {
    serde_json::json!({
        "tracker": p.tracker, "target": p.target, "sensor": p.sensor, "lambda": p.lambda,
        "eps": p.eps, "sigma": p.sigma, "d0": p.d0, "time": p.time, "dt": p.dt,
        "seed": p.seed, "dim": p.dim,
    })
    .to_string()
}

fn params_of(text: &str) -> PyResult<trackability_game::sweep_table::Params> {
    let v: serde_json::Value = serde_json::from_str(text)
        .map_err(|e| PyValueError::new_err(format!("run parameters: {e}")))?;
    let s = |k: &str| v[k].as_str().unwrap_or_default().to_string();
    let f = |k: &str| v[k].as_f64();
    Ok(trackability_game::sweep_table::Params {
        fixture: None,
        tracker: s("tracker"),
        target: s("target"),
        sensor: s("sensor"),
        lambda: f("lambda"),
        eps: f("eps"),
        sigma: f("sigma").unwrap_or(1.0),
        d0: f("d0"),
        time: f("time"),
        dt: f("dt").unwrap_or(0.01),
        seed: v["seed"].as_u64(),
        dim: v["dim"].as_u64().and_then(|d| usize::try_from(d).ok()),
    })
}

/// The runs of a plane sweep: the grid's lists (JSON: tracker, target,
/// sensor, lambda, eps, sigma, d0, seed, dim as lists; time and dt as
/// numbers; the command line's defaults for what is missing), expanded as
/// `trackability sweep` expands them. Returns [(run id, parameters JSON)].
#[pyfunction]
fn sweep_specs(grid: &str) -> PyResult<Vec<(String, String)>> {
    let v: serde_json::Value =
        serde_json::from_str(grid).map_err(|e| PyValueError::new_err(format!("grid: {e}")))?;
    let strings = |k: &str, d: &str| -> PyResult<Vec<String>> {
        match &v[k] {
            serde_json::Value::Null => Ok(vec![d.to_string()]),
            serde_json::Value::Array(a) => a
                .iter()
                .map(|x| {
                    x.as_str().map(String::from).ok_or_else(|| {
                        PyValueError::new_err(format!("grid[{k:?}]: expected names, got {x}"))
                    })
                })
                .collect(),
            other => Err(PyValueError::new_err(format!(
                "grid[{k:?}]: expected a list, got {other}"
            ))),
        }
    };
    let numbers = |k: &str, d: f64| -> PyResult<Vec<f64>> {
        match &v[k] {
            serde_json::Value::Null => Ok(vec![d]),
            serde_json::Value::Array(a) => a
                .iter()
                .map(|x| {
                    x.as_f64().ok_or_else(|| {
                        PyValueError::new_err(format!("grid[{k:?}]: expected numbers, got {x}"))
                    })
                })
                .collect(),
            other => Err(PyValueError::new_err(format!(
                "grid[{k:?}]: expected a list, got {other}"
            ))),
        }
    };
    let whole = |k: &str, d: f64| -> PyResult<Vec<u64>> {
        numbers(k, d)?
            .into_iter()
            .map(|x| {
                if x >= 0.0 && x.fract() == 0.0 && x < 2f64.powi(53) {
                    Ok(x as u64)
                } else {
                    Err(PyValueError::new_err(format!(
                        "grid[{k:?}]: {x} is not a whole number >= 0"
                    )))
                }
            })
            .collect()
    };
    let lists = trackability_game::sweep_table::PlaneLists {
        trackers: strings("tracker", "greedy")?,
        targets: strings("target", "phase")?,
        sensors: strings("sensor", "relative")?,
        lambdas: numbers("lambda", 2.0)?,
        epss: numbers("eps", 1.0)?,
        sigmas: numbers("sigma", 1.0)?,
        d0s: numbers("d0", 1.0)?,
        seeds: whole("seed", 0.0)?,
        dims: whole("dim", 2.0)?.into_iter().map(|d| d as usize).collect(),
        time: v["time"].as_f64().unwrap_or(100.0),
        dt: v["dt"].as_f64().unwrap_or(0.01),
    };
    Ok(trackability_game::sweep_table::plane_specs(&lists)
        .iter()
        .map(|p| (p.id(), params_json(p)))
        .collect())
}

/// Plays one sweep run (parameters as `sweep_specs` gives them) and
/// returns its sweep.csv row, `status` = `error` with the message when it
/// fails. Plays with the GIL released.
#[pyfunction]
#[pyo3(signature = (params, window=None, beta=None, max_steps=None))]
fn sweep_run(
    py: Python<'_>,
    params: &str,
    window: Option<usize>,
    beta: Option<f64>,
    max_steps: Option<u64>,
) -> PyResult<String> {
    use trackability_game::sweep_table::{csv, play_plane, Row};
    let p = params_of(params)?;
    let tracker_params = trackability_game::strategy::TrackerParams {
        window,
        beta,
        ..Default::default()
    };
    let cap = max_steps.unwrap_or(trackability_game::simulation::DEFAULT_MAX_STEPS);
    let result = py.allow_threads(|| play_plane(&p, tracker_params, cap));
    Ok(row_line(&csv(&[Row { params: p, result }])))
}

/// The finished rows (status ok or captured) of the sweep.csv at `path`
/// as [(run id, CSV line)], none if there is no file: the resume rule the
/// command line's `sweep --resume` uses.
#[pyfunction]
fn sweep_finished(path: std::path::PathBuf) -> PyResult<Vec<(String, String)>> {
    trackability_game::sweep_table::finished_rows(&path)
        .map(|rows| rows.into_iter().map(|e| (e.id, e.line)).collect())
        .map_err(PyValueError::new_err)
}

/// The row of a run that could not be played at all (a task lost), with
/// `message` as its error.
#[pyfunction]
fn sweep_error_row(params: &str, message: &str) -> PyResult<String> {
    use trackability_game::sweep_table::{csv, Row};
    let p = params_of(params)?;
    Ok(row_line(&csv(&[Row {
        params: p,
        result: Err(message.to_string()),
    }])))
}

/// sweep.csv's header.
#[pyfunction]
fn sweep_header() -> String {
    trackability_game::sweep_table::COLUMNS.join(",")
}

/// The one row of a one-row sweep.csv, without the header and the final
/// line break.
fn row_line(table: &str) -> String {
    table
        .split_once('\n')
        .map_or("", |(_, row)| row)
        .trim_end_matches('\n')
        .to_string()
}

/// The rows of `trackability reproduce` (`--quick` when `quick`), as the
/// JSON text of `reproduce --json`: the Python layer parses it into dicts.
/// Runs with the GIL released (about 30 s quick, 80 s full, one core).
#[pyfunction]
#[pyo3(signature = (quick=true))]
fn reproduce_json(py: Python<'_>, quick: bool) -> PyResult<String> {
    use trackability_game::reproduce::{reproduce, Scale};
    let scale = if quick { Scale::quick() } else { Scale::full() };
    let report = py
        .allow_threads(|| reproduce(scale, |_| {}))
        .map_err(|e| TrackabilityError::new_err(e.to_string()))?;
    let rows: Vec<serde_json::Value> = report.rows.iter().map(|r| r.to_json()).collect();
    Ok(serde_json::Value::Array(rows).to_string())
}

/// The crate version the package was built from.
#[pyfunction]
fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<Domain>()?;
    m.add_class::<Path>()?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    m.add_function(wrap_pyfunction!(reproduce_json, m)?)?;
    m.add_function(wrap_pyfunction!(play_json, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_specs, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_run, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_error_row, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_header, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_finished, m)?)?;
    m.add("TrackabilityError", py.get_type::<TrackabilityError>())?;
    m.add("DomainError", py.get_type::<DomainError>())?;
    m.add("FormatError", py.get_type::<FormatError>())?;
    m.add("QueryError", py.get_type::<QueryError>())?;
    Ok(())
}
