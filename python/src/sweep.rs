//! Sweeps: the runs of a grid, one run played into its sweep.csv row, the
//! resume rule.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use trackability_game::obstacle_game::Ground;

/// A sweep run's parameters as JSON (the Python layer passes them to Ray
/// tasks as text).
fn params_json(p: &trackability_game::sweep_table::Params) -> String {
    serde_json::json!({
        "fixture": p.fixture, "tracker": p.tracker, "target": p.target, "sensor": p.sensor, "lambda": p.lambda,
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
        fixture: v["fixture"].as_str().map(String::from),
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

/// The keys of a grid: `trackability sweep`'s options.
const GRID_KEYS: [&str; 12] = [
    "fixture", "tracker", "target", "sensor", "lambda", "eps", "sigma", "d0", "seed", "dim",
    "time", "dt",
];

/// The runs of a plane sweep: the grid's lists (JSON: tracker, target,
/// sensor, lambda, eps, sigma, d0, seed, dim as lists; time and dt as
/// numbers; the command line's defaults for what is missing), expanded as
/// `trackability sweep` expands them. Returns [(run id, parameters JSON)].
#[pyfunction]
pub(crate) fn sweep_specs(grid: &str) -> PyResult<Vec<(String, String)>> {
    let v: serde_json::Value =
        serde_json::from_str(grid).map_err(|e| PyValueError::new_err(format!("grid: {e}")))?;
    let Some(keys) = v.as_object() else {
        return Err(PyValueError::new_err("grid: expected a dict of lists"));
    };
    for (k, value) in keys {
        if !GRID_KEYS.contains(&k.as_str()) {
            return Err(PyValueError::new_err(format!(
                "grid[{k:?}]: not an option of a sweep (expected {})",
                GRID_KEYS.join(", ")
            )));
        }
        if value.as_array().is_some_and(|a| a.is_empty()) {
            return Err(PyValueError::new_err(format!("grid[{k:?}]: empty list")));
        }
    }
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
    let time = |d: Option<f64>| -> PyResult<Option<f64>> {
        match &v["time"] {
            serde_json::Value::Null => Ok(d),
            t => t.as_f64().map(Some).ok_or_else(|| {
                PyValueError::new_err(format!("grid[\"time\"]: expected a number, got {t}"))
            }),
        }
    };
    let dt = match &v["dt"] {
        serde_json::Value::Null => 0.01,
        t => t.as_f64().ok_or_else(|| {
            PyValueError::new_err(format!("grid[\"dt\"]: expected a number, got {t}"))
        })?,
    };
    let given = |k: &str| !v[k].is_null();
    let specs = if given("fixture") {
        // The command line's rule: the plane's options have no use here.
        trackability_game::obstacle_game::refuse_plane_options(|option| {
            given(option.trim_start_matches("--"))
        })
        .map_err(|e| PyValueError::new_err(format!("grid: {e}")))?;
        let lambdas = if given("lambda") {
            numbers("lambda", 2.0)?.into_iter().map(Some).collect()
        } else {
            vec![None]
        };
        trackability_game::sweep_table::obstacle_specs(
            &trackability_game::sweep_table::ObstacleLists {
                fixtures: strings("fixture", "")?,
                trackers: strings("tracker", "greedy")?,
                targets: strings("target", "phase")?,
                sensors: strings("sensor", "relative")?,
                lambdas,
                sigmas: numbers("sigma", 1.0)?,
                time: time(None)?,
                dt,
            },
        )
    } else {
        trackability_game::sweep_table::plane_specs(&trackability_game::sweep_table::PlaneLists {
            trackers: strings("tracker", "greedy")?,
            targets: strings("target", "phase")?,
            sensors: strings("sensor", "relative")?,
            lambdas: numbers("lambda", 2.0)?,
            epss: numbers("eps", 1.0)?,
            sigmas: numbers("sigma", 1.0)?,
            d0s: numbers("d0", 1.0)?,
            seeds: whole("seed", 0.0)?,
            dims: whole("dim", 2.0)?.into_iter().map(|d| d as usize).collect(),
            time: time(Some(100.0))?.unwrap_or(100.0),
            dt,
        })
    };
    Ok(specs.iter().map(|p| (p.id(), params_json(p))).collect())
}

/// Plays one sweep run (parameters as `sweep_specs` gives them) and
/// returns its sweep.csv row, `status` = `error` with the message when it
/// fails. Plays with the GIL released.
#[pyfunction]
#[pyo3(signature = (params, window=None, beta=None, wait=None, max_steps=None))]
pub(crate) fn sweep_run(
    py: Python<'_>,
    params: &str,
    window: Option<usize>,
    beta: Option<f64>,
    wait: Option<f64>,
    max_steps: Option<u64>,
) -> PyResult<String> {
    use trackability_game::sweep_table::{csv, play_plane, Row};
    let p = params_of(params)?;
    let tracker_params = trackability_game::strategy::TrackerParams { window, beta, wait };
    let cap = max_steps.unwrap_or(trackability_game::simulation::DEFAULT_MAX_STEPS);
    let result = match p.fixture.clone() {
        Some(name) => py.allow_threads(|| {
            fixture_ground(&name).and_then(|g| {
                trackability_game::obstacle_game::play_run(&p, &g, tracker_params, cap)
            })
        }),
        None => py.allow_threads(|| play_plane(&p, tracker_params, cap)),
    };
    Ok(row_line(&csv(&[Row { params: p, result }])))
}

/// The catalog's fixture `name`, built once per process and shared by
/// every run on it (threads of the local backend, tasks of one Ray
/// worker); a fixture that fails to build fails each run on it.
fn fixture_ground(name: &str) -> Result<Arc<Ground>, String> {
    type Cell = Arc<OnceLock<Result<Arc<Ground>, String>>>;
    static BUILT: OnceLock<Mutex<HashMap<String, Cell>>> = OnceLock::new();
    let cell = {
        let mut map = BUILT
            .get_or_init(Default::default)
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        map.entry(name.to_string()).or_default().clone()
    };
    cell.get_or_init(|| {
        Ground::fixture(name)
            .map(Arc::new)
            .map_err(|e| e.to_string())
    })
    .clone()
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
