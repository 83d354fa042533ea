//! The sweep's rows, typed: each run's parameters and its result or error,
//! in one schema for plane and obstacle sweeps (a column that does not
//! apply to a run is empty), with run ids derived from the parameters.

use crate::format::num;

/// The columns of sweep.csv.
pub(crate) const COLUMNS: [&str; 23] = [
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
pub(crate) struct Params {
    pub fixture: Option<String>,
    pub tracker: String,
    pub target: String,
    pub sensor: String,
    pub lambda: Option<f64>,
    pub eps: Option<f64>,
    pub sigma: f64,
    pub d0: Option<f64>,
    pub time: Option<f64>,
    pub dt: f64,
    pub seed: Option<u64>,
    pub dim: Option<usize>,
}

impl Params {
    /// The parameter cells, `fixture` to `dim`.
    pub(crate) fn cells(&self) -> Vec<String> {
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
    pub(crate) fn id(&self) -> String {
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
    pub(crate) fn describe(&self) -> String {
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
pub(crate) fn expand<T>(
    runs: Vec<Params>,
    values: &[T],
    set: impl Fn(&mut Params, &T),
) -> Vec<Params> {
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
pub(crate) struct Finished {
    pub captured: bool,
    /// The values the run resolved (a fixture's own lambda, horizon, D0).
    pub lambda: Option<f64>,
    pub time: f64,
    pub d0: f64,
    pub d_end: f64,
    pub t_end: f64,
    pub rate: f64,
    pub phase_rates: Vec<f64>,
    pub max_rate: Option<f64>,
    pub steps_checked: u64,
}

/// One row: the parameters and what became of the run.
pub(crate) struct Row {
    pub params: Params,
    pub result: anyhow::Result<Finished>,
}

/// A CSV field, quoted when it holds a comma, a quote or a line break.
pub(crate) fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// sweep.csv: the header and a row per run; a failed run's row has
/// `status` = `error`, empty result columns and its message in `error`.
pub(crate) fn csv(rows: &[Row]) -> String {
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
                cells.push(csv_field(&crate::message(e)));
            }
        }
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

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
            result: Err(anyhow::anyhow!("d0 must be positive")),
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
