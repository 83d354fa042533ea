//! The sweep's rows, typed: each run's parameters and its result or error,
//! in one schema for plane and obstacle sweeps (a column that does not
//! apply to a run is empty), with run ids derived from the parameters; the
//! plane sweep's runs expanded from its lists and played. One place for
//! the command line's `sweep` and the Python package's sweeps.

use crate::plane_game::{play_named, sensor_by_name, Players};
use crate::simulation::{GameConfig, Outcome};
use crate::strategy::TrackerParams;

/// A number as every output writes it: the shortest text that reads back
/// as the same f64.
fn num(x: f64) -> String {
    format!("{x:?}")
}

/// The columns of sweep.csv.
pub const COLUMNS: [&str; 23] = [
    "run",
    "fixture",
    "tracker",
    "target",
    "sensor",
    "lambda",
    "eps",
    "sigma",
    "d0",
    "time",
    "dt",
    "seed",
    "dim",
    "status",
    "d_end",
    "t_end",
    "rate",
    "phases",
    "min_phase_rate",
    "max_phase_rate",
    "max_rate",
    "steps_checked",
    "error",
];

/// A run's parameters (as asked; a finished obstacle run shows the lambda,
/// horizon and D0 its fixture resolved).
#[derive(Clone, Debug, Default)]
pub struct Params {
    /// The fixture (obstacle sweeps).
    pub fixture: Option<String>,
    /// The tracker's name.
    pub tracker: String,
    /// The target's name.
    pub target: String,
    /// The sensor's name.
    pub sensor: String,
    /// lambda (relative sensor; a fixture's own when None).
    pub lambda: Option<f64>,
    /// eps (absolute sensor).
    pub eps: Option<f64>,
    /// The tracker's speed.
    pub sigma: f64,
    /// The initial distance (plane games).
    pub d0: Option<f64>,
    /// The horizon.
    pub time: Option<f64>,
    /// The time step.
    pub dt: f64,
    /// The seed (plane games).
    pub seed: Option<u64>,
    /// The dimension, 2 or 3 (plane games).
    pub dim: Option<usize>,
}

impl Params {
    /// The parameter cells, `fixture` to `dim`.
    pub fn cells(&self) -> Vec<String> {
        let opt = |v: Option<f64>| v.map_or(String::new(), num);
        vec![
            self.fixture.clone().unwrap_or_default(),
            self.tracker.clone(),
            self.target.clone(),
            self.sensor.clone(),
            opt(self.lambda),
            opt(self.eps),
            num(self.sigma),
            opt(self.d0),
            opt(self.time),
            num(self.dt),
            self.seed.map_or(String::new(), |s| s.to_string()),
            self.dim.map_or(String::new(), |d| d.to_string()),
        ]
    }

    /// The run id: 16 hex digits of a 64-bit FNV-1a hash of the parameter
    /// cells as asked, so the same run has the same id in every sweep that
    /// contains it, whatever the lists' order.
    pub fn id(&self) -> String {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for cell in self.cells() {
            for b in cell.bytes().chain(std::iter::once(0x1f)) {
                h ^= u64::from(b);
                h = h.wrapping_mul(0x0000_0100_0000_01b3);
            }
        }
        format!("{h:016x}")
    }

    /// The run named with its parameters, for messages.
    pub fn describe(&self) -> String {
        let named: Vec<String> = COLUMNS[1..13]
            .iter()
            .zip(self.cells())
            .filter(|(_, v)| !v.is_empty())
            .map(|(k, v)| format!("{k} {v}"))
            .collect();
        format!("run {} ({})", self.id(), named.join(", "))
    }
}

/// Every combination of `runs` with `values`, `set` giving each value its
/// place (the lists' product, built one list at a time).
pub fn expand<T>(runs: Vec<Params>, values: &[T], set: impl Fn(&mut Params, &T)) -> Vec<Params> {
    let mut out = Vec::with_capacity(runs.len() * values.len());
    for r in runs {
        for v in values {
            let mut p = r.clone();
            set(&mut p, v);
            out.push(p);
        }
    }
    out
}

/// What a finished run measured.
#[derive(Clone, Debug)]
pub struct Finished {
    /// Whether the tracker caught the target.
    pub captured: bool,
    /// The values the run resolved (a fixture's own lambda, horizon, D0).
    pub lambda: Option<f64>,
    /// The horizon played.
    pub time: f64,
    /// D at the start.
    pub d0: f64,
    /// D at the end.
    pub d_end: f64,
    /// The time at the end.
    pub t_end: f64,
    /// (D(T) - D(0)) / T.
    pub rate: f64,
    /// The per-phase rates.
    pub phase_rates: Vec<f64>,
    /// The largest (D(t) - D(0)) / t (plane games).
    pub max_rate: Option<f64>,
    /// Steps simulated, each with every rule checked.
    pub steps_checked: u64,
}

/// One row: the parameters and what became of the run (its error's
/// message when it failed).
pub struct Row {
    /// The run's parameters.
    pub params: Params,
    /// What it measured, or its error's message.
    pub result: Result<Finished, String>,
}

/// A CSV field, quoted when it holds a comma, a quote or a line break.
pub fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// sweep.csv: the header and a row per run; a failed run's row has
/// `status` = `error`, empty result columns and its message in `error`.
pub fn csv(rows: &[Row]) -> String {
    let mut out = COLUMNS.join(",");
    out.push('\n');
    for row in rows {
        let mut cells = vec![row.params.id()];
        match &row.result {
            Ok(f) => {
                let mut shown = row.params.clone();
                shown.lambda = f.lambda.or(shown.lambda);
                shown.time = Some(f.time);
                shown.d0 = Some(f.d0);
                cells.extend(shown.cells());
                let opt = |v: Option<f64>| v.filter(|x| x.is_finite()).map_or(String::new(), num);
                let lo = f.phase_rates.iter().copied().reduce(f64::min);
                let hi = f.phase_rates.iter().copied().reduce(f64::max);
                cells.extend([
                    if f.captured { "captured" } else { "ok" }.to_string(),
                    num(f.d_end),
                    num(f.t_end),
                    num(f.rate),
                    f.phase_rates.len().to_string(),
                    opt(lo),
                    opt(hi),
                    opt(f.max_rate),
                    f.steps_checked.to_string(),
                    String::new(),
                ]);
            }
            Err(e) => {
                cells.extend(row.params.cells());
                cells.push("error".into());
                cells.extend(std::iter::repeat_n(String::new(), 8));
                cells.push(csv_field(e));
            }
        }
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}

/// A row of an earlier sweep.csv, as written.
pub struct Earlier {
    /// The run id.
    pub id: String,
    /// The row's text (its fields joined again, quoted as needed).
    pub line: String,
    /// Its rate, if it has one.
    pub rate: Option<f64>,
}

/// The records of a CSV text (fields unquoted; a quoted field may hold
/// commas, quotes and line breaks).
fn records(text: &str) -> Result<Vec<Vec<String>>, String> {
    let mut out = Vec::new();
    let mut record = Vec::new();
    let mut field = String::new();
    let mut quoted = false;
    let mut chars = text.chars().peekable();
    let mut line = 1usize;
    while let Some(c) = chars.next() {
        match (quoted, c) {
            (true, '"') if chars.peek() == Some(&'"') => {
                chars.next();
                field.push('"');
            }
            (true, '"') => quoted = false,
            (true, c) => {
                line += usize::from(c == '\n');
                field.push(c);
            }
            (false, '"') if field.is_empty() => quoted = true,
            (false, ',') => record.push(std::mem::take(&mut field)),
            (false, '\r') => {}
            (false, '\n') => {
                line += 1;
                record.push(std::mem::take(&mut field));
                out.push(std::mem::take(&mut record));
            }
            (false, c) => field.push(c),
        }
    }
    if quoted {
        return Err(format!("line {line}: a quoted field is not closed"));
    }
    if !field.is_empty() || !record.is_empty() {
        record.push(field);
        out.push(record);
    }
    Ok(out)
}

/// The finished rows (status `ok` or `captured`) of the sweep.csv at
/// `path`; none when there is no such file. Failed rows are left out: the
/// resumed sweep runs them again.
///
/// # Errors
/// A file that cannot be read or is not a sweep.csv of this schema (its
/// header), or a row with the wrong number of fields, named by its line.
pub fn finished_rows(path: &std::path::Path) -> Result<Vec<Earlier>, String> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(format!("{}: cannot read: {e}", path.display())),
    };
    let rows = records(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let Some((header, body)) = rows.split_first() else {
        return Ok(Vec::new());
    };
    if header
        .iter()
        .map(String::as_str)
        .ne(COLUMNS.iter().copied())
    {
        return Err(format!(
            "{}: not a sweep.csv of this schema (expected the header {})",
            path.display(),
            COLUMNS.join(",")
        ));
    }
    let column = |name: &str| COLUMNS.iter().position(|c| *c == name).unwrap_or(0);
    let (status, rate) = (column("status"), column("rate"));
    let mut out = Vec::new();
    for (i, r) in body.iter().enumerate() {
        if r.len() != COLUMNS.len() {
            return Err(format!(
                "{}: row {}: {} fields, expected {}",
                path.display(),
                i + 1,
                r.len(),
                COLUMNS.len()
            ));
        }
        if matches!(r[status].as_str(), "ok" | "captured") {
            out.push(Earlier {
                id: r[0].clone(),
                line: r.iter().map(|f| csv_field(f)).collect::<Vec<_>>().join(","),
                rate: r[rate].parse().ok(),
            });
        }
    }
    Ok(out)
}

/// The lists of a plane sweep (the options of `play` as lists).
#[derive(Clone, Debug)]
pub struct PlaneLists {
    /// Trackers.
    pub trackers: Vec<String>,
    /// Targets.
    pub targets: Vec<String>,
    /// Sensors.
    pub sensors: Vec<String>,
    /// lambda values (relative sensor).
    pub lambdas: Vec<f64>,
    /// eps values (absolute sensor).
    pub epss: Vec<f64>,
    /// Tracker speeds.
    pub sigmas: Vec<f64>,
    /// Initial distances.
    pub d0s: Vec<f64>,
    /// Seeds.
    pub seeds: Vec<u64>,
    /// Dimensions.
    pub dims: Vec<usize>,
    /// The horizon.
    pub time: f64,
    /// The time step.
    pub dt: f64,
}

/// `specs` with each run id once (the first kept): a list naming a value
/// twice runs it once.
fn once_each(mut specs: Vec<Params>) -> Vec<Params> {
    let mut seen = std::collections::HashSet::new();
    specs.retain(|p| seen.insert(p.id()));
    specs
}

/// Every run of a plane sweep, each once: the lists' product, lambda kept
/// only for the relative sensor and eps only for the absolute one.
pub fn plane_specs(l: &PlaneLists) -> Vec<Params> {
    let base = Params {
        time: Some(l.time),
        dt: l.dt,
        ..Params::default()
    };
    let mut specs = expand(vec![base], &l.trackers, |p, v| p.tracker = v.clone());
    specs = expand(specs, &l.targets, |p, v| p.target = v.clone());
    specs = expand(specs, &l.sensors, |p, v| p.sensor = v.clone());
    specs = expand(specs, &l.lambdas, |p, &v| {
        p.lambda = (p.sensor == "relative").then_some(v)
    });
    specs = expand(specs, &l.epss, |p, &v| {
        p.eps = (p.sensor == "absolute").then_some(v)
    });
    specs = expand(specs, &l.sigmas, |p, &v| p.sigma = v);
    specs = expand(specs, &l.d0s, |p, &v| p.d0 = Some(v));
    specs = expand(specs, &l.seeds, |p, &v| p.seed = Some(v));
    specs = expand(specs, &l.dims, |p, &v| p.dim = Some(v));
    once_each(specs)
}

/// The lists of a sweep over fixtures (obstacle games).
#[derive(Clone, Debug)]
pub struct ObstacleLists {
    /// The fixtures' names.
    pub fixtures: Vec<String>,
    /// Trackers.
    pub trackers: Vec<String>,
    /// Targets.
    pub targets: Vec<String>,
    /// Sensors.
    pub sensors: Vec<String>,
    /// lambda values (`None`: each fixture's own).
    pub lambdas: Vec<Option<f64>>,
    /// Tracker speeds.
    pub sigmas: Vec<f64>,
    /// The horizon (`None`: each fixture's schedule).
    pub time: Option<f64>,
    /// The time step.
    pub dt: f64,
}

/// Every run of a sweep over fixtures, each once: the lists' product.
pub fn obstacle_specs(l: &ObstacleLists) -> Vec<Params> {
    let base = Params {
        time: l.time,
        dt: l.dt,
        ..Params::default()
    };
    let mut specs = expand(vec![base], &l.fixtures, |p, v| p.fixture = Some(v.clone()));
    specs = expand(specs, &l.trackers, |p, v| p.tracker = v.clone());
    specs = expand(specs, &l.targets, |p, v| p.target = v.clone());
    specs = expand(specs, &l.sensors, |p, v| p.sensor = v.clone());
    specs = expand(specs, &l.lambdas, |p, &v| p.lambda = v);
    specs = expand(specs, &l.sigmas, |p, &v| p.sigma = v);
    once_each(specs)
}

/// Plays one run of a plane sweep (each run checked and played on its
/// own: a bad combination fails its row, not the sweep).
///
/// # Errors
/// The run's error message: a bad parameter, a name, a rule violation.
pub fn play_plane(p: &Params, params: TrackerParams, max_steps: u64) -> Result<Finished, String> {
    let sensor = sensor_by_name(&p.sensor, p.lambda.unwrap_or(2.0), p.eps.unwrap_or(1.0))
        .map_err(|e| e.to_string())?;
    let cfg = GameConfig {
        sensor,
        sigma: p.sigma,
        d0: p.d0.unwrap_or(1.0),
        horizon: p.time.unwrap_or(100.0),
        dt: p.dt,
        max_steps,
        ..GameConfig::default()
    };
    cfg.validate().map_err(|e| e.to_string())?;
    fn run<const D: usize>(
        p: &Params,
        params: TrackerParams,
        cfg: &GameConfig,
    ) -> Result<Finished, String> {
        let players = Players::<D> {
            tracker: p.tracker.clone(),
            params,
            target: p.target.clone(),
            alpha: None,
            seed: p.seed.unwrap_or(0),
            script: None,
        };
        let (o, _) = play_named(&players, cfg, &mut |_, _| {}).map_err(|e| e.to_string())?;
        Ok(finished(o, cfg))
    }
    match p.dim.unwrap_or(2) {
        2 => run::<2>(p, params, &cfg),
        3 => run::<3>(p, params, &cfg),
        d => Err(format!("--dim must be 2 or 3, got {d}")),
    }
}

/// A finished plane run's measurements.
fn finished<const D: usize>(o: Outcome<D>, cfg: &GameConfig) -> Finished {
    let d0 = o.samples.first().map_or(cfg.d0, |s| s.d);
    let d_end = o.d_end();
    let t_end = o.samples.last().map_or(0.0, |s| s.t);
    Finished {
        captured: o.captured,
        lambda: None,
        time: cfg.horizon,
        d0,
        d_end,
        t_end,
        rate: (d_end - d0) / t_end,
        phase_rates: o.phase_rates(d0),
        max_rate: Some(o.max_rate),
        steps_checked: o.steps_checked,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoted_fields_with_commas_and_line_breaks_are_one_field() {
        let r = records("a,b\n1,\"x, \"\"y\"\"\nz\"\n").unwrap();
        assert_eq!(r, vec![vec!["a", "b"], vec!["1", "x, \"y\"\nz"]]);
        assert!(records("a,\"open\n").is_err());
    }

    #[test]
    fn csv_fields_are_quoted_only_when_needed() {
        assert_eq!(csv_field("plain"), "plain");
        assert_eq!(csv_field("a, b"), "\"a, b\"");
        assert_eq!(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
    }

    #[test]
    fn run_ids_follow_the_parameters_not_the_order() {
        let p = Params {
            tracker: "greedy".into(),
            lambda: Some(2.0),
            ..Params::default()
        };
        let mut q = p.clone();
        assert_eq!(p.id(), q.id());
        q.lambda = Some(4.0);
        assert_ne!(p.id(), q.id());
        assert_eq!(p.id().len(), 16);
        assert!(p.describe().contains("tracker greedy, lambda 2.0"));
    }

    #[test]
    fn every_row_has_every_column() {
        let rows = [Row {
            params: Params::default(),
            result: Err("d0 must be positive".to_string()),
        }];
        let text = csv(&rows);
        let line = text.lines().nth(1).unwrap();
        assert_eq!(line.split(',').count(), COLUMNS.len());
        assert!(
            line.ends_with(",error,,,,,,,,,d0 must be positive"),
            "{line}"
        );
    }
}
