//! Simulation steps per second with every rule check on: the plane game
//! (goal: at least 10^7 steps/s for GreedyTrack against the tangent
//! adversary on one core) and the game among obstacles on the gadget tree
//! and the U-trap chain, where every step costs shortest-path queries
//! (D(t), the geodesic error of the report, the tracker's walk, the
//! target's move) and the branch adversary forward-simulates the tracker
//! once per phase. Benchmark figures, not timed tests.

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
    use trackability::game::obstacle::{ObstacleSensor, World};
    use trackability::game::reproduce::gadget_rows::{play_branch_on, tree_world};
    let dt = 1e-3;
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
        let steps = (tree.horizon(dt) / dt).round() as u64;
        g.throughput(Throughput::Elements(steps));
        // The world (its distance oracle) built once, outside the timing,
        // as reproduce builds it once per tree for every tracker.
        let world = tree_world(tree).expect("tables within the budget");
        g.bench_function(name, |b| {
            b.iter(|| {
                // A new world on the same engine each game: the walks a
                // world remembers (its key in the thread's walk memo) must
                // not carry over from the last iteration's game.
                let fresh = World::with_shared_engine(world.domain.clone(), world.engine().clone());
                let fresh = match &world.knowledge {
                    Some(k) => fresh.with_knowledge(k.clone()),
                    None => fresh,
                };
                let (o, _) = play_branch_on(&fresh, tree, sensor, tracker, u_trap, dt, 1.0)
                    .expect("rules hold");
                black_box(o.steps_checked)
            })
        });
    }
    g.finish();
}

criterion_group!(benches, throughput, obstacle_throughput);
criterion_main!(benches);
