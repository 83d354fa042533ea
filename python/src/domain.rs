//! Domains and paths: reading, validating, querying.

use std::borrow::Cow;
use std::sync::{Arc, OnceLock};

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use trackability_geometry::io::{self, geojson_format, write_atomically, ReadOptions};
use trackability_geometry::{
    distances_batch, distances_batch_with, DistanceOracle, Domain as RustDomain, MeshEngine, Point,
    ShortestPathEngine, VisibilityEngine, DEFAULT_MEMORY_BUDGET,
};

use crate::arrays::{float_rows, word_array, Words};
use crate::{format_error, inflate_error, load_error, location_name, query_error, QueryError};

/// A shortest path: its length and waypoints.
#[pyclass(module = "trackability", frozen)]
pub(crate) struct Path {
    /// The Euclidean length.
    #[pyo3(get)]
    pub(crate) length: f64,
    pub(crate) points: Vec<Point>,
}

impl Path {
    /// The Python side of a path.
    pub(crate) fn of(p: trackability_geometry::Path) -> Self {
        Self {
            length: p.length,
            points: p.points,
        }
    }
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
pub(crate) struct Domain {
    pub(crate) inner: Arc<RustDomain>,
    /// Where it was read from (a file's path), for games' summaries.
    pub(crate) source: Option<String>,
    mesh: OnceLock<MeshEngine>,
    visibility: OnceLock<VisibilityEngine>,
    oracle: OnceLock<DistanceOracle>,
}

impl Domain {
    pub(crate) fn wrap(d: RustDomain) -> Self {
        Self::of_arc(Arc::new(d))
    }

    /// A domain shared with a gadget or a game.
    pub(crate) fn of_arc(inner: Arc<RustDomain>) -> Self {
        Self {
            inner,
            source: None,
            mesh: OnceLock::new(),
            visibility: OnceLock::new(),
            oracle: OnceLock::new(),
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
            // Built on first use, within the default memory budget (a
            // failed build is said, and tried again on the next call).
            "oracle" => match self.oracle.get() {
                Some(o) => Ok(o),
                None => {
                    let o = DistanceOracle::build(self.inner.clone(), DEFAULT_MEMORY_BUDGET)
                        .map_err(|e| QueryError::new_err(e.to_string()))?;
                    Ok(self.oracle.get_or_init(|| o))
                }
            },
            other => Err(PyValueError::new_err(format!(
                "engine {other:?}: expected \"mesh\", \"visibility\" or \"oracle\""
            ))),
        }
    }
}

/// The rows (sx, sy, tx, ty) of a validated (n, 4) array as `distances_batch`
/// reads them: a C-contiguous array (numpy's default) in place, another
/// copied.
fn query_rows(q: numpy::ndarray::ArrayView2<'_, f64>) -> Cow<'_, [[f64; 4]]> {
    match q.to_slice().and_then(|f| bytemuck::try_cast_slice(f).ok()) {
        Some(rows) => Cow::Borrowed(rows),
        None => Cow::Owned(
            q.rows()
                .into_iter()
                .map(|r| [r[0], r[1], r[2], r[3]])
                .collect(),
        ),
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
        Ok(Self {
            source: Some(path.display().to_string()),
            ..Self::wrap(domain)
        })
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

    /// Writes the distance oracle's index file to `path`, as the command
    /// `trackability index` does: the oracle this domain built for
    /// `engine="oracle"` if it fits `memory_budget`, else one built now
    /// within it (all-pairs tables where they fit, else hub labels). The
    /// file is written whole or not at all. Raises QueryError when the
    /// oracle does not fit the budget, OSError when the file cannot be
    /// written.
    #[pyo3(signature = (path, *, memory_budget=DEFAULT_MEMORY_BUDGET))]
    fn write_index(
        &self,
        py: Python<'_>,
        path: std::path::PathBuf,
        memory_budget: u64,
    ) -> PyResult<()> {
        py.allow_threads(|| {
            let built;
            let oracle = match self.oracle.get() {
                Some(o) if o.table_bytes() <= memory_budget => o,
                _ => {
                    built = DistanceOracle::build(self.inner.clone(), memory_budget)
                        .map_err(|e| QueryError::new_err(e.to_string()))?;
                    &built
                }
            };
            write_atomically(&path, |w| oracle.write_index(w))
                .map_err(|e| PyOSError::new_err(format!("{}: cannot write: {e}", path.display())))
        })
    }

    /// This domain with the distance oracle read from the index file at
    /// `path` (written by `write_index` or `trackability index` for this
    /// domain), within `memory_budget` bytes: `engine="oracle"` then
    /// answers from it. Raises QueryError for an index of another domain,
    /// version or layout, over the budget, truncated or corrupt (the
    /// message says which), OSError when the file cannot be read.
    #[pyo3(signature = (path, *, memory_budget=DEFAULT_MEMORY_BUDGET))]
    fn with_index(
        &self,
        py: Python<'_>,
        path: std::path::PathBuf,
        memory_budget: u64,
    ) -> PyResult<Self> {
        let oracle = py.allow_threads(|| {
            let file = std::fs::File::open(&path)
                .map_err(|e| PyOSError::new_err(format!("{}: cannot read: {e}", path.display())))?;
            DistanceOracle::read_index(
                self.inner.clone(),
                std::io::BufReader::new(file),
                memory_budget,
            )
            .map_err(|e| QueryError::new_err(format!("{}: {e}", path.display())))
        })?;
        let out = Self {
            source: self.source.clone(),
            ..Self::of_arc(self.inner.clone())
        };
        let _ = out.oracle.set(oracle);
        Ok(out)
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
        Ok(found.map(Path::of))
    }

    /// The distances of the rows (sx, sy, tx, ty) of an (n, 4) float64
    /// array, in parallel with the GIL released: (lengths, statuses), the
    /// lengths a float64 array (NaN unless the status is "ok"), the
    /// statuses a string array (dtype `<U11`) of "ok", "unreachable",
    /// "blocked" or "outside" as the command line's `distances` writes them.
    #[pyo3(signature = (queries, engine="mesh"))]
    fn distances<'py>(
        &self,
        py: Python<'py>,
        queries: &Bound<'py, PyAny>,
        engine: &str,
    ) -> PyResult<(Bound<'py, PyArray1<f64>>, Words<'py>)> {
        let queries = float_rows(queries, "queries", 4, "sx, sy, tx, ty")?;
        let q = queries.as_array();
        let e = self.engine(engine)?;
        // Without the GIL, on rayon's threads, in one pass: each row read
        // (`query_rows`), answered, and kept as a length and a status word.
        let answer = |r: Result<Option<f64>, _>| match r {
            Ok(Some(l)) => (l, "ok"),
            Ok(None) => (f64::NAN, "unreachable"),
            Err(e) => (f64::NAN, trackability_geometry::QueryError::status(&e)),
        };
        let rows = query_rows(q);
        let answers = py.allow_threads(|| distances_batch_with(e, &rows, answer));
        let lengths: Vec<f64> = answers.iter().map(|&(l, _)| l).collect();
        let statuses = word_array(py, answers.iter().map(|&(_, w)| w));
        Ok((lengths.into_pyarray(py), statuses))
    }

    /// For `python/benchmarks/bench.py`: the seconds of each of `rounds`
    /// calls of the Rust `distances_batch` on the rows of `queries` (read
    /// once, before the clock runs), timed inside this process, so that
    /// the binding's own cost is `distances`' time less these.
    #[pyo3(signature = (queries, rounds, engine="mesh"))]
    fn _batch_seconds(
        &self,
        py: Python<'_>,
        queries: &Bound<'_, PyAny>,
        rounds: usize,
        engine: &str,
    ) -> PyResult<Vec<f64>> {
        let queries = float_rows(queries, "queries", 4, "sx, sy, tx, ty")?;
        let pairs = query_rows(queries.as_array());
        let e = self.engine(engine)?;
        Ok(py.allow_threads(|| {
            (0..rounds)
                .map(|_| {
                    let t0 = std::time::Instant::now();
                    std::hint::black_box(distances_batch(e, &pairs));
                    t0.elapsed().as_secs_f64()
                })
                .collect()
        }))
    }

    /// Where each row (x, y) of an (n, 2) float64 array lies, as a string
    /// array (dtype `<U11`): "free", "boundary", "blocked" (inside an
    /// obstacle) or "outside".
    fn locate<'py>(&self, py: Python<'py>, points: &Bound<'py, PyAny>) -> PyResult<Words<'py>> {
        let points = float_rows(points, "points", 2, "x, y")?;
        let p = points.as_array();
        let names = p
            .rows()
            .into_iter()
            .map(|r| {
                self.inner
                    .try_locate(Point::new(r[0], r[1]))
                    .map(location_name)
                    .map_err(|e| QueryError::new_err(format!("({}, {}): {e}", r[0], r[1])))
            })
            .collect::<PyResult<Vec<_>>>()?;
        Ok(word_array(py, names.into_iter()))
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
