//! Builds gadget trees and U-trap chains and prints their certificates,
//! vertex counts and build times, as deep as the layout holds.
//!
//! `cargo run --release -p trackability-gadgets --example gadget_report`

use std::time::Instant;
use trackability_gadgets::{GadgetTree, UTrap};

fn main() {
    // The deepest tree to build (default 6; `-- 7` for the next).
    let deepest: usize = match std::env::args().nth(1).map(|a| a.parse()) {
        None => 6,
        Some(Ok(k)) => k,
        Some(Err(e)) => {
            eprintln!("error: the deepest tree must be a whole number: {e}");
            std::process::exit(2);
        }
    };
    for lambda in [2.0, 4.0, 8.0] {
        for k in 1..=deepest {
            let t = Instant::now();
            match GadgetTree::new(lambda, 1.0, k).build() {
                Ok(g) => println!(
                    "tree lambda {lambda} k {k}: {} gadgets, {} vertices, {:.2} s ({} straight depths, sep d/({} lambda)); P2 max {:.4}, P3 min margin {:.4} d0/lambda sampled, {:.4} certified, P4 min {:.2e}, length error {:.1e}",
                    g.tree.branches.len(),
                    g.tree.vertex_count(),
                    t.elapsed().as_secs_f64(),
                    g.tree.straight_depths,
                    g.sep_divisor,
                    g.report_ratio(),
                    g.growth_margin() * lambda,
                    g.certified_growth_margin() * lambda,
                    g.certificates.iter().map(|c| c.entry_error).fold(f64::INFINITY, f64::min),
                    g.length_error()
                ),
                Err(e) => {
                    println!("tree lambda {lambda} k {k}: {e}");
                    break;
                }
            }
        }
    }
    for lambda in [2.0, 8.0, 32.0] {
        for k in [3, 5] {
            let t = Instant::now();
            match UTrap::new(1.0, lambda).with_traps(k).build() {
                Ok(u) => println!(
                    "u-trap lambda {lambda} k {k}: {} traps, {} vertices, {:.2} s; report offset {:.4} d0/lambda, trap margin {:.2e}, c {:.6}",
                    u.tree.branches.len(),
                    u.tree.vertex_count(),
                    t.elapsed().as_secs_f64(),
                    u.certificate.report_offset * lambda,
                    u.certificate.trap_margin,
                    u.certificate.guaranteed_rate
                ),
                Err(e) => println!("u-trap lambda {lambda} k {k}: {e}"),
            }
        }
    }
}
