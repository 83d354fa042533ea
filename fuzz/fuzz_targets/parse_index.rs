#![no_main]
//! The distance oracle's index loader: no panic, no allocation beyond its
//! budget, and an index it accepts answers queries (the walk along its
//! hops or toward its hubs ends). The first byte's bit 1 writes the
//! domain's fingerprint into the header and bit 0 makes the checksum
//! right, so that the fuzzer reaches the checks behind them; bit 2 (bit 3)
//! starts from a valid index of the domain in the hub-label (table)
//! layout, the rest of the input XOR-ed onto its first bytes.

use libfuzzer_sys::fuzz_target;
use std::sync::{Arc, OnceLock};
use trackability_geometry::{
    domain_fingerprint, index_checksum, DistanceOracle, Domain, Point, ShortestPathEngine,
};

fn domain() -> Arc<Domain> {
    static D: OnceLock<Arc<Domain>> = OnceLock::new();
    D.get_or_init(|| {
        let rect = |x0: f64, y0: f64, x1: f64, y1: f64| {
            vec![Point::new(x0, y0), Point::new(x1, y0), Point::new(x1, y1), Point::new(x0, y1)]
        };
        Arc::new(
            Domain::new(rect(0.0, 0.0, 10.0, 10.0), vec![rect(2.0, 2.0, 4.0, 8.0), rect(6.0, 1.0, 8.0, 9.0)])
                .expect("a valid domain"),
        )
    })
    .clone()
}

/// A valid index of the domain in the hub-label layout, or in the table one.
fn valid(labels: bool) -> &'static [u8] {
    static L: OnceLock<Vec<u8>> = OnceLock::new();
    static T: OnceLock<Vec<u8>> = OnceLock::new();
    let build = |labels: bool| {
        let o = if labels {
            DistanceOracle::build_labels(domain(), 1 << 20, &|_, _| {})
        } else {
            DistanceOracle::build(domain(), 1 << 20)
        }
        .expect("the domain's oracle");
        let mut bytes = Vec::new();
        o.write_index(&mut bytes).expect("written to memory");
        bytes
    };
    if labels {
        L.get_or_init(|| build(true))
    } else {
        T.get_or_init(|| build(false))
    }
}

fuzz_target!(|data: &[u8]| {
    let Some((&mode, rest)) = data.split_first() else {
        return;
    };
    let mut bytes = if mode & 12 == 0 {
        rest.to_vec()
    } else {
        let mut base = valid(mode & 4 == 4).to_vec();
        for (b, x) in base.iter_mut().zip(rest) {
            *b ^= x;
        }
        base
    };
    if mode & 2 == 2 && bytes.len() >= 24 {
        bytes[16..24].copy_from_slice(&domain_fingerprint(&domain()).to_le_bytes());
    }
    if mode & 1 == 1 && bytes.len() >= 8 {
        let end = bytes.len() - 8;
        let sum = index_checksum(&bytes[..end]);
        bytes[end..].copy_from_slice(&sum.to_le_bytes());
    }
    if let Ok(o) = DistanceOracle::read_index(domain(), bytes.as_slice(), 1 << 20) {
        let _ = o.shortest_path(Point::new(0.5, 0.5), Point::new(9.5, 9.5));
        let _ = o.distance(Point::new(5.0, 9.5), Point::new(1.0, 0.5));
    }
});
