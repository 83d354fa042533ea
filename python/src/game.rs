//! Games: in the plane and R^3, and among obstacles; reproduce.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::TrackabilityError;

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

/// The rows of `trackability reproduce` (`--quick` when `quick`), as the
/// JSON text of `reproduce --json`: the Python layer parses it into dicts.
/// Runs with the GIL released (about 30 s quick, 80 s full, one core).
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
