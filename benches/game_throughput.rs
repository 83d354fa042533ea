//! Simulation steps per second with every rule check on (plane game).
//! Goal: at least 10^7 steps/s for GreedyTrack against the tangent
//! adversary on one core (a benchmark figure, not a timed test).

#![allow(missing_docs)] // criterion_group! generates undocumented items

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use std::hint::black_box;
use trackability::game::reproduce::run_game;
use trackability::game::target::{Phase, Tangent};
use trackability::game::tracker::Greedy;
use trackability::game::{GameConfig, Sensor};

fn throughput(c: &mut Criterion) {
    let steps = 100_000u64;
    let cfg = GameConfig {
        sensor: Sensor::Relative { lambda: 4.0 },
        horizon: steps as f64 * 0.01,
        dt: 0.01,
        record_every: 1000,
        ..GameConfig::default()
    };
    let mut g = c.benchmark_group("game_steps");
    g.throughput(Throughput::Elements(steps));
    g.bench_function("greedy_vs_tangent", |b| {
        b.iter(|| {
            let o = run_game::<2>(&cfg, &mut Greedy, &mut Tangent).expect("rules hold");
            black_box(o.steps_checked)
        })
    });
    g.bench_function("greedy_vs_phase", |b| {
        b.iter(|| {
            let o =
                run_game::<2>(&cfg, &mut Greedy, &mut Phase::<2>::new(None)).expect("rules hold");
            black_box(o.steps_checked)
        })
    });
    g.finish();
}

criterion_group!(benches, throughput);
criterion_main!(benches);
