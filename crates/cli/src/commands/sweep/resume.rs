//! Splitting a sweep and taking it up again: `--shard K/N` keeps the runs
//! whose id falls in shard K of N (ids derive from the parameters, so every
//! machine agrees on the split), and `--resume` keeps the finished rows of
//! the sweep.csv already in the output folder and runs only the others
//! (failed runs are run again).

use anyhow::Result;
use std::path::Path;
use trackability_game::sweep_table::{self, Earlier, Params};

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

/// The finished rows kept by `--resume` (the rule is
/// `sweep_table::finished_rows`, which the Python sweeps share).
pub(crate) fn finished_rows(path: &Path) -> Result<Vec<Earlier>> {
    sweep_table::finished_rows(path).map_err(anyhow::Error::msg)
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
}
