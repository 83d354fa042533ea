//! Games: in the plane and R^3, and among obstacles; reproduce.

use numpy::ndarray::Array2;
use numpy::IntoPyArray;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use trackability_geometry::Point;

use crate::TrackabilityError;

/// A played game's recorded samples, flattened: t, p, q, o (row-major,
/// `dim` columns), d, and the summary's JSON text.
type Recorded = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, String);

/// Plays one game in the plane (dim 2) or in R^3, named as the command
/// line names it; returns (t, p, q, o, d, summary JSON): the recorded
/// samples as arrays (p, q, o of shape (n, dim)) and `summary.json`'s
/// text. Plays with the GIL released.
#[pyfunction]
#[pyo3(signature = (tracker, target, sensor, lambda_=2.0, eps=1.0, sigma=1.0, d0=1.0, time=100.0, dt=0.01, seed=0, dim=2, alpha=None, window=None, beta=None, wait=None, max_steps=None, max_samples=None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn play_json<'py>(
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
    wait: Option<f64>,
    max_steps: Option<u64>,
    max_samples: Option<u64>,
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
        max_steps: max_steps.unwrap_or(trackability_game::simulation::DEFAULT_MAX_STEPS),
        ..GameConfig::default()
    };
    cfg.validate().map_err(|e| err(&e))?;
    // Samples capped as the command line caps them (every step is checked).
    let stride = trackability_game::simulation::record_stride(
        trackability_game::simulation::step_count(time, dt),
        max_samples_of(max_samples)?,
    );
    let cfg = GameConfig {
        record_every: usize::try_from(stride).unwrap_or(usize::MAX),
        ..cfg
    };
    let params = TrackerParams { window, beta, wait };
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
    // The players of either dimension (no script: the plane's scripted
    // target is not bound).
    fn players<const D: usize>(
        tracker: &str,
        target: &str,
        params: TrackerParams,
        alpha: Option<f64>,
        seed: u64,
    ) -> Players<D> {
        Players {
            tracker: tracker.to_string(),
            params,
            target: target.to_string(),
            alpha,
            seed,
            script: None,
        }
    }
    let result = match dim {
        2 => {
            let p = players::<2>(tracker, target, params, alpha, seed);
            py.allow_threads(|| run::<2>(p, &cfg, seed))
        }
        3 => {
            let p = players::<3>(tracker, target, params, alpha, seed);
            py.allow_threads(|| run::<3>(p, &cfg, seed))
        }
        other => {
            return Err(PyValueError::new_err(format!(
                "dim must be 2 or 3, got {other}"
            )))
        }
    }
    .map_err(TrackabilityError::new_err)?;
    recorded_tuple(py, result, dim)
}

/// The recorded samples as Python gets them: (t, p, q, o, d, summary
/// JSON), p, q, o of shape (n, `dim`).
fn recorded_tuple(
    py: Python<'_>,
    (t, p, q, o, d, summary): Recorded,
    dim: usize,
) -> PyResult<Bound<'_, pyo3::types::PyTuple>> {
    let shape = |v: Vec<f64>| -> PyResult<PyObject> {
        let n = v.len() / dim;
        Array2::from_shape_vec((n, dim), v)
            .map(|a| a.into_pyarray(py).into_any().unbind())
            .map_err(|e| TrackabilityError::new_err(e.to_string()))
    };
    let items: Vec<PyObject> = vec![
        t.into_pyarray(py).into_any().unbind(),
        shape(p)?,
        shape(q)?,
        shape(o)?,
        d.into_pyarray(py).into_any().unbind(),
        summary.into_pyobject(py)?.into_any().unbind(),
    ];
    pyo3::types::PyTuple::new(py, items)
}

/// The rows of `trackability reproduce` (`--quick` when `quick`), as the
/// JSON text of `reproduce --json`: the Python layer parses it into dicts.
/// Runs with the GIL released (about 40 s quick, 90 s full, one core).
#[pyfunction]
#[pyo3(signature = (quick=true))]
pub(crate) fn reproduce_json(py: Python<'_>, quick: bool) -> PyResult<String> {
    use trackability_game::reproduce::{reproduce, Scale};
    let scale = if quick { Scale::quick() } else { Scale::full() };
    let report = py
        .allow_threads(|| reproduce(scale, |_| {}))
        .map_err(|e| TrackabilityError::new_err(e.to_string()))?;
    let rows: Vec<serde_json::Value> = report.rows.iter().map(|r| r.to_json()).collect();
    Ok(serde_json::Value::Array(rows).to_string())
}

/// The cap on recorded samples (None: the command line's default).
fn max_samples_of(m: Option<u64>) -> PyResult<u64> {
    match m {
        Some(0) => Err(PyValueError::new_err("max_samples must be at least 1")),
        Some(m) => Ok(m),
        None => Ok(trackability_game::simulation::DEFAULT_MAX_SAMPLES),
    }
}

/// What an obstacle game is played on: a `Domain` or a `Gadget`.
fn ground_of(on: &Bound<'_, PyAny>) -> PyResult<trackability_game::obstacle_game::Ground> {
    use trackability_game::obstacle_game::Ground;
    if let Ok(g) = on.downcast::<crate::gadgets::Gadget>() {
        let g = g.get();
        let label = g
            .name
            .clone()
            .unwrap_or_else(|| g.fixture.kind().to_string());
        return Ground::of_fixture(label, g.fixture.clone())
            .map_err(|e| TrackabilityError::new_err(e.to_string()));
    }
    if let Ok(d) = on.downcast::<crate::domain::Domain>() {
        let d = d.get();
        let source = d.source.clone().unwrap_or_else(|| "the domain".to_string());
        return Ok(Ground::domain(d.inner.clone(), source));
    }
    Err(pyo3::exceptions::PyTypeError::new_err(format!(
        "an obstacle game is played on a Domain or a Gadget, got {}",
        on.get_type().name()?
    )))
}

/// The waypoints of an (n, 2) float64 array, n >= 1.
fn waypoints(obj: &Bound<'_, PyAny>) -> PyResult<Vec<Point>> {
    let a = crate::arrays::float_rows(obj, "script", 2, "waypoints x, y")?;
    let v = a.as_array();
    if v.nrows() == 0 {
        return Err(PyValueError::new_err(
            "script: expected an (n, 2) float64 array of waypoints x, y, got no rows",
        ));
    }
    Ok(v.rows()
        .into_iter()
        .map(|r| Point::new(r[0], r[1]))
        .collect())
}

/// Plays one game among obstacles on `on` (a Domain or a Gadget), named
/// as the command line names it; returns (t, p, q, o, d, summary JSON) as
/// `play_json` does. The fixture's lambda, starts and schedule where None;
/// `plane_options` names the plane's options the caller gave, each an
/// error here. Plays with the GIL released.
#[pyfunction]
#[pyo3(signature = (on, tracker, target, sensor, lambda_=None, sigma=1.0, dt=0.01, time=None, tracker_start=None, script=None, window=None, beta=None, wait=None, max_steps=None, max_samples=None, plane_options=Vec::new()))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn play_obstacle_json<'py>(
    py: Python<'py>,
    on: &Bound<'py, PyAny>,
    tracker: &str,
    target: &str,
    sensor: &str,
    lambda_: Option<f64>,
    sigma: f64,
    dt: f64,
    time: Option<f64>,
    tracker_start: Option<(f64, f64)>,
    script: Option<Bound<'py, PyAny>>,
    window: Option<usize>,
    beta: Option<f64>,
    wait: Option<f64>,
    max_steps: Option<u64>,
    max_samples: Option<u64>,
    plane_options: Vec<String>,
) -> PyResult<Bound<'py, pyo3::types::PyTuple>> {
    use trackability_game::obstacle_game::{play, refuse_plane_options, ObstacleSpec, Script};
    // The plane's options the caller gave (eps, d0, seed, dim, alpha):
    // refused by the game crate's rule, as on the command line.
    refuse_plane_options(|option| {
        plane_options
            .iter()
            .any(|o| o == option.trim_start_matches("--"))
    })
    .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let ground = ground_of(on)?;
    let script = script
        .map(|a| waypoints(&a))
        .transpose()?
        .map(|points| Script {
            points,
            source: "script".into(),
        });
    let mut spec = ObstacleSpec::new(tracker, target);
    spec.sensor = sensor.to_string();
    spec.lambda = lambda_;
    spec.sigma = sigma;
    spec.dt = dt;
    spec.time = time;
    spec.tracker_start = tracker_start.map(|(x, y)| Point::new(x, y));
    spec.script = script;
    spec.params = trackability_game::strategy::TrackerParams { window, beta, wait };
    if let Some(m) = max_steps {
        spec.max_steps = m;
    }
    spec.max_samples = max_samples_of(max_samples)?;
    let game = py
        .allow_threads(|| play(&ground, &spec, &mut |_, _| {}))
        .map_err(|e| TrackabilityError::new_err(e.to_string()))?;
    let summary = game.summary(&ground, &spec).to_string();
    let s = &game.outcome.samples;
    let xy = |f: fn(&trackability_game::obstacle::ObstacleSample) -> Point| -> Vec<f64> {
        s.iter().flat_map(|x| [f(x).x, f(x).y]).collect()
    };
    let recorded = (
        s.iter().map(|x| x.t).collect(),
        xy(|x| x.p),
        xy(|x| x.q),
        xy(|x| x.o),
        s.iter().map(|x| x.d).collect(),
        summary,
    );
    recorded_tuple(py, recorded, 2)
}
