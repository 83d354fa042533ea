#!/usr/bin/env bash
# The benchmark table against the polyanya crate (README, "Benchmarks").
# Builds both sides in release mode, then runs them alternately on every
# public map of TRACKABILITY_DATA (default ../shared/data) with the same
# seeded queries. PEER_QUERIES (default 200) sets the number of queries,
# PEER_ALTERNATIONS (default 7) how many times the two sides take turns;
# PEER_ENGINE=oracle [PEER_BUDGET=BYTES] compares the distance oracle.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --example bench_side --example peer_table
cargo build --release --manifest-path benches/peers/polyanya/Cargo.toml
./target/release/examples/peer_table
