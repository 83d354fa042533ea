//! Simulation steps per second with every rule check on: the plane game
//! (goal: at least 10^7 steps/s for GreedyTrack against the tangent
//! adversary on one core) and the game among obstacles on the gadget tree
//! and the U-trap chain, where every step costs shortest-path questions
//! (the tracker's walk, the target's move, the points' free-space checks;
//! D(t) and the report's geodesic error where the geodesic sensor's bound
//! or a recorded row needs them) and the branch adversary forward-simulates
//! the tracker once per phase. Benchmark figures, not timed tests.

#![allow(missing_docs)] // criterion_group! generates undocumented items

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use std::hint::black_box;
use trackability::game::reproduce::run_game;
use trackability::game::target::{Phase, Tangent};
use trackability::game::tracker::Greedy;
use trackability::game::{sensor::Sensor, simulation::GameConfig};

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

fn obstacle_throughput(c: &mut Criterion) {
    use std::sync::Arc;
    use trackability::gadgets::catalog;
    use trackability::game::obstacle::{ObstacleConfig, ObstacleSensor};
    use trackability::game::reproduce::gadget_rows::{branch_config, play_branch_with, tree_world};
    // The two fixtures, built as `trackability play --fixture` builds them.
    let tree_of = |name: &str| {
        let fixture = catalog::build(name).expect("a certified fixture");
        Arc::new(fixture.tree().expect("a branch tree").clone())
    };
    let gadgets = tree_of("gadget-tree-k3-lambda4");
    let traps = tree_of("u-trap-lambda8");
    let mut g = c.benchmark_group("obstacle_game_steps");
    g.sample_size(10);
    for (name, tree, sensor, u_trap) in [
        (
            "modified_greedy_vs_gadget_tree_k3_lambda4",
            &gadgets,
            ObstacleSensor::PathProportional { lambda: 4.0 },
            false,
        ),
        (
            "greedy_vs_u_trap_lambda8",
            &traps,
            ObstacleSensor::Euclidean { lambda: 8.0 },
            true,
        ),
    ] {
        let tracker = if u_trap { "greedy" } else { "modified-greedy" };
        // The world (its distance oracle) built once, outside the timing,
        // as reproduce builds it once per tree for every tracker.
        let world = tree_world(tree).expect("tables within the budget");
        // Whole games at two step sizes: at dt 1e-3 a phase's set-up (its
        // forward simulation's first expansions, the records later steps
        // reuse) weighs ten times what it does at dt 1e-4, whose rate is
        // near the marginal one the command line's difference measures.
        for (label, dt) in [("dt_1e-3", 1e-3), ("dt_1e-4", 1e-4)] {
            let steps = (tree.horizon(dt) / dt).round() as u64;
            g.throughput(Throughput::Elements(steps));
            // Every 1000th step recorded, as in the plane games above (a
            // recorded step measures the players' distance; the others
            // need it only where a rule does: the geodesic sensor's bound).
            let cfg = ObstacleConfig {
                record_every: 1000,
                ..branch_config(tree, sensor, dt, 1.0)
            };
            g.bench_function(format!("{name}/{label}"), |b| {
                b.iter(|| {
                    // (Each phase's forward simulation starts a new log of
                    // walks: nothing carries over from the last game.)
                    let (o, _) =
                        play_branch_with(&world, tree, &cfg, tracker, u_trap).expect("rules hold");
                    black_box(o.steps_checked)
                })
            });
        }
    }
    g.finish();
}

criterion_group!(benches, throughput, obstacle_throughput);
criterion_main!(benches);
