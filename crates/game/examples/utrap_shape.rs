//! The Euclidean U-trap's rate as a function of the trap's shape (an open
//! question of PAPER-NOTES.md): chains of growth rho (trap i is rho^(i+1) d0
//! long), measured against every tracker, beside the guaranteed
//! (rho - 1)/rho.
//!
//! `cargo run --release -p trackability-game --example utrap_shape`

use std::sync::Arc;
use trackability_gadgets::guaranteed_rate;
use trackability_gadgets::UTrap;
use trackability_game::obstacle::{ObstacleSensor, OBSTACLE_TRACKERS};
use trackability_game::reproduce::gadget_rows::play_branch;

fn main() {
    let lambda = 8.0;
    print!("{:>6} {:>10}", "rho", "c");
    for t in OBSTACLE_TRACKERS {
        print!(" {t:>16}");
    }
    println!();
    for rho in [1.25, 1.5, 2.0, 3.0, 4.0, 6.0] {
        let chain = UTrap::new(1.0, lambda)
            .with_growth(rho)
            .build()
            .expect("the chain builds");
        let tree = Arc::new(chain.tree);
        print!("{rho:>6} {:>10.4}", guaranteed_rate(rho));
        for t in OBSTACLE_TRACKERS {
            let (o, _) = play_branch(&tree, ObstacleSensor::Euclidean { lambda }, t, true, 2e-3)
                .expect("rules hold");
            let (t_end, d) = *o.target_phase_ends.last().expect("three traps");
            print!(" {:>16.4}", (d - 1.0) / t_end);
        }
        println!();
    }
}
