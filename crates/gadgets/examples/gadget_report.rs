//! Builds the gadget trees and U-trap chains of the fixtures and prints
//! their certificates, vertex counts and build times.
//!
//! `cargo run --release -p trackability-gadgets --example gadget_report`

use std::time::Instant;
use trackability_gadgets::{GadgetTree, UTrap};

fn main() {
    for lambda in [2.0, 4.0, 8.0] {
        for k in 1..=3 {
            let t = Instant::now();
            match GadgetTree::new(lambda, 1.0, k).build() {
                Ok(g) => {
                    println!(
                        "tree lambda {lambda} k {k}: {} gadgets, {} vertices, {:.2} s; P2 max {:.4}, P3 min margin {:.5} (d0/lambda {:.4}), length error {:.1e}",
                        g.tree.branches.len(),
                        g.tree.vertex_count(),
                        t.elapsed().as_secs_f64(),
                        g.report_ratio(),
                        g.growth_margin(),
                        1.0 / lambda,
                        g.length_error()
                    );
                    for c in &g.certificates {
                        println!(
                            "   depth {} d {:.4}: P1 {:.1e} P2 {:.4} P3 {:.5} P4 {:.2e}",
                            c.depth,
                            c.d,
                            c.prefix_error,
                            c.report_ratio,
                            c.growth_margin,
                            c.entry_error
                        );
                    }
                }
                Err(e) => println!("tree lambda {lambda} k {k}: {e}"),
            }
        }
    }
    for lambda in [2.0, 8.0, 32.0] {
        let t = Instant::now();
        match UTrap::new(1.0, lambda).build() {
            Ok(u) => println!(
                "u-trap lambda {lambda}: {} traps, {} vertices, {:.2} s; {:?}",
                u.tree.branches.len(),
                u.tree.vertex_count(),
                t.elapsed().as_secs_f64(),
                u.certificate
            ),
            Err(e) => println!("u-trap lambda {lambda}: {e}"),
        }
    }
    match GadgetTree::new(2.0, 1.0, 4).build() {
        Ok(g) => println!("k = 4: {} gadgets", g.tree.branches.len()),
        Err(e) => println!("k = 4: {e}"),
    }
}
