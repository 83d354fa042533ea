//! Sweeps: the runs of a grid, one run played into its sweep.csv row, the
//! resume rule.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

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
pub(crate) fn sweep_specs(grid: &str) -> PyResult<Vec<(String, String)>> {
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
pub(crate) fn sweep_run(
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
pub(crate) fn sweep_finished(path: std::path::PathBuf) -> PyResult<Vec<(String, String)>> {
    trackability_game::sweep_table::finished_rows(&path)
        .map(|rows| rows.into_iter().map(|e| (e.id, e.line)).collect())
        .map_err(PyValueError::new_err)
}

/// The row of a run that could not be played at all (a task lost), with
/// `message` as its error.
#[pyfunction]
pub(crate) fn sweep_error_row(params: &str, message: &str) -> PyResult<String> {
    use trackability_game::sweep_table::{csv, Row};
    let p = params_of(params)?;
    Ok(row_line(&csv(&[Row {
        params: p,
        result: Err(message.to_string()),
    }])))
}

/// sweep.csv's header.
#[pyfunction]
pub(crate) fn sweep_header() -> String {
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
