//! Splitting a sweep and taking it up again: `--shard K/N` keeps the runs
//! whose id falls in shard K of N (ids derive from the parameters, so every
//! machine agrees on the split), and `--resume` keeps the finished rows of
//! the sweep.csv already in the output folder and runs only the others
//! (failed runs are run again).

use anyhow::{bail, Context, Result};
use std::path::Path;
use trackability_game::sweep_table::{csv_field, Params, COLUMNS};

/// A shard `K/N`: 1 <= K <= N.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Shard {
    pub k: u64,
    pub n: u64,
}

impl std::str::FromStr for Shard {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        let bad = || format!("{s:?} is not K/N with 1 <= K <= N (e.g. 2/4)");
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let (k, n) = (
            k.trim().parse::<u64>().map_err(|_| bad())?,
            n.trim().parse::<u64>().map_err(|_| bad())?,
        );
        if k == 0 || n == 0 || k > n {
            return Err(bad());
        }
        Ok(Self { k, n })
    }
}

impl Shard {
    /// Whether the run with this id belongs to the shard: its id (16 hex
    /// digits) modulo N is K - 1.
    pub(crate) fn holds(&self, id: &str) -> bool {
        u64::from_str_radix(id, 16).is_ok_and(|h| h % self.n == self.k - 1)
    }
}

/// A row of an earlier sweep.csv, as written.
pub(crate) struct Earlier {
    /// The run id.
    pub id: String,
    /// The row's text (its fields joined again, quoted as needed).
    pub line: String,
    /// Its rate, if it has one.
    pub rate: Option<f64>,
}

/// The records of a CSV text (fields unquoted; a quoted field may hold
/// commas, quotes and line breaks).
fn records(text: &str) -> Result<Vec<Vec<String>>> {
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
        bail!("line {line}: a quoted field is not closed");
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
/// A file that is not a sweep.csv of this schema (its header), or a row
/// with the wrong number of fields, named by its line.
pub(crate) fn finished_rows(path: &Path) -> Result<Vec<Earlier>> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(e).with_context(|| format!("{}: cannot read", path.display())),
    };
    let rows = records(&text).with_context(|| format!("{}", path.display()))?;
    let Some((header, body)) = rows.split_first() else {
        return Ok(Vec::new());
    };
    if header
        .iter()
        .map(String::as_str)
        .ne(COLUMNS.iter().copied())
    {
        bail!(
            "{}: not a sweep.csv of this schema (expected the header {})",
            path.display(),
            COLUMNS.join(",")
        );
    }
    let column = |name: &str| COLUMNS.iter().position(|c| *c == name).unwrap_or(0);
    let (status, rate) = (column("status"), column("rate"));
    let mut out = Vec::new();
    for (i, r) in body.iter().enumerate() {
        if r.len() != COLUMNS.len() {
            bail!(
                "{}: row {}: {} fields, expected {}",
                path.display(),
                i + 1,
                r.len(),
                COLUMNS.len()
            );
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

/// The runs of `specs` to play: those of the shard, less those already
/// finished in `earlier`.
pub(crate) fn to_run(specs: Vec<Params>, shard: Option<Shard>, earlier: &[Earlier]) -> Vec<Params> {
    specs
        .into_iter()
        .filter(|p| {
            let id = p.id();
            shard.is_none_or(|s| s.holds(&id)) && !earlier.iter().any(|e| e.id == id)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_split_the_ids_without_overlap() {
        let ids: Vec<String> = (0..200u64).map(|i| format!("{:016x}", i * 7919)).collect();
        let shards: Vec<Shard> = (1..=3).map(|k| Shard { k, n: 3 }).collect();
        for id in &ids {
            assert_eq!(shards.iter().filter(|s| s.holds(id)).count(), 1, "{id}");
        }
        assert!("0/3".parse::<Shard>().is_err());
        assert!("4/3".parse::<Shard>().is_err());
        assert!("x".parse::<Shard>().is_err());
        assert_eq!("2/5".parse::<Shard>(), Ok(Shard { k: 2, n: 5 }));
    }

    #[test]
    fn quoted_fields_with_commas_and_line_breaks_are_one_field() {
        let r = records("a,b\n1,\"x, \"\"y\"\"\nz\"\n").unwrap();
        assert_eq!(r, vec![vec!["a", "b"], vec!["1", "x, \"y\"\nz"]]);
        assert!(records("a,\"open\n").is_err());
    }
}
