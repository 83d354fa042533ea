//! The tracking game under imprecise localization (Klein and Suri).
//!
//! A tracker P (speed `sigma`) follows a target Q (speed 1) that it sees
//! only through a sensor: the observed position Q~ lies within an error
//! bound of the truth, relative to the distance (`d(Q, Q~) <= D/lambda`) or
//! absolute (`<= eps`, Rote's model). The target chooses the reports
//! (adversarially) within that bound. The [`simulation`] steps the game
//! with time step `dt`, checks every rule at every step and records `D(t)`.
//! [`bounds`] holds the paper's formulas exactly; [`reproduce`] measures
//! its results.
//!
//! The unobstructed game runs in R^D for any `D >= 2` (const generic).
//!
//! Each type has one path, in the module that defines it (the modules are
//! the crate's namespaces: `simulation::GameConfig`, `sensor::Sensor`,
//! `obstacle::World`, ...); only [`Vector`] lives at the root.
#![forbid(unsafe_code)]
#![warn(missing_docs)]
#![deny(rustdoc::broken_intra_doc_links)]

pub mod bounds;
pub mod branch_target;
pub mod decoy_target;
pub mod obstacle;
pub mod obstacle_game;
pub mod plane_game;
pub mod reproduce;
pub mod rules;
pub mod sensor;
pub mod simulation;
pub mod strategy;
pub mod sweep_table;
pub mod target;
pub mod tracker;
pub mod trajectory;

/// A point or vector of R^D.
pub type Vector<const D: usize> = nalgebra::SVector<f64, D>;

/// A unit vector perpendicular to `u` (deterministic), for `D >= 2`.
pub(crate) fn perpendicular<const D: usize>(u: &Vector<D>) -> Vector<D> {
    // Gram-Schmidt on the basis vector least aligned with u.
    let mut k = 0;
    for i in 0..D {
        if u[i].abs() < u[k].abs() {
            k = i;
        }
    }
    let mut e = Vector::<D>::zeros();
    e[k] = 1.0;
    let w = e - u * u.dot(&e);
    w / w.norm()
}

/// Unit vector from `a` to `b`, or None if they coincide.
pub(crate) fn unit<const D: usize>(a: &Vector<D>, b: &Vector<D>) -> Option<Vector<D>> {
    let d = b - a;
    let n = d.norm();
    (n > 0.0).then(|| d / n)
}
