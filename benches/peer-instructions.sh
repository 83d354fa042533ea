#!/usr/bin/env bash
# Instruction counts against the polyanya crate (README, "Benchmarks"):
# builds both sides in release mode, then runs each under callgrind with
# PEER_SMALL (200) and PEER_BIG (2000) seeded queries per map. Needs
# valgrind; PEER_ONLY=NAME keeps the maps whose name contains NAME;
# PEER_ENGINE=oracle [PEER_BUDGET=BYTES] counts the distance oracle.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v valgrind >/dev/null || { echo "valgrind not found (Debian: apt-get install valgrind)" >&2; exit 1; }
cargo build --release --example bench_side --example peer_instructions
cargo build --release --manifest-path benches/peers/polyanya/Cargo.toml
./target/release/examples/peer_instructions
