//! The lower-bound environments of the paper, built procedurally and
//! certified by measurement with the geometry crate: every builder returns
//! what it measured, never the idealized values, and fails with a typed
//! error when a property does not hold.
//!
//! - [`Channel`]: a corridor between two ports whose shortest path has a
//!   prescribed length (skinny zigzag bends);
//! - [`ribbon`]: the building blocks, three corridors a, c, b leaving one
//!   junction, with or without rungs between them;
//! - [`BranchTree`]: trees of ribbons laid out in one domain, tuned;
//! - [`PhaseGadget`] and [`GadgetTree`]: the phase gadget of the Lemma and
//!   the gadget tree, certified (P1 to P4); [`CertifiedTree`]: the tree
//!   whose design follows its certified growth (T7-tight);
//! - [`UTrap`]: the U-trap chain of the Euclidean-error lower bound;
//! - [`Intersection`]: three ports at pairwise distance 2 delta;
//! - [`DecoyComb`]: the decoy comb, on which ModifiedGreedy's upper bound
//!   is attained;
//! - [`catalog`]: the named fixtures, and any built gadget's named points,
//!   measured paths and certificate as GeoJSON features.
#![forbid(unsafe_code)]
#![warn(missing_docs)]
#![deny(rustdoc::broken_intra_doc_links)]

// One path per public type: the builders' modules are private and their
// items re-exported here; `ribbon`, the building blocks, stays a module.
mod branching;
pub mod catalog;
mod channel;
mod comb;
mod error;
mod intersection;
mod phase;
pub mod ribbon;
mod tight;
mod utrap;

pub use branching::{
    phase_steps, Branch, BranchTree, End, COVER_PIECES, COVER_SAMPLES, LENGTH_TOLERANCE,
    MAX_GADGET_VERTICES, MAX_RIBBONS, MAX_STRAIGHT_DEPTHS,
};
pub use channel::{Channel, ChannelCertificate, ChannelGadget};
pub use comb::{Comb, DecoyComb, Tooth};
pub use error::{GadgetError, Property};
pub use intersection::{Intersection, IntersectionCertificate, IntersectionGadget};
pub use phase::{
    max_delta, max_delta_for, GadgetNetwork, GadgetTree, Growth, PhaseCertificate, PhaseGadget,
    DEFAULT_DELTA_FRACTION, DEFAULT_RUNG, JUNCTION_SLACK, MEASURE_TOLERANCE, P2_SAMPLES,
    SEP_DIVISORS,
};
pub use tight::{CertifiedTree, DESIGN_PASSES, RUNG_STEP};
pub use utrap::{guaranteed_rate, UTrap, UTrapCertificate, UTrapChain, GUARANTEED_RATE};
