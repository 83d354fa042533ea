//! The lower-bound environments of the paper, built procedurally and
//! certified by measurement with the geometry crate: every builder returns
//! what it measured, never the idealized values, and fails with a typed
//! error when a property does not hold.
//!
//! - [`channel`]: a corridor between two ports whose shortest path has a
//!   prescribed length (skinny zigzag bends);
//! - [`ribbon`]: three corridors a, c, b leaving one junction, with or
//!   without rungs between them;
//! - [`branching`]: trees of ribbons laid out in one domain, tuned;
//! - [`phase`]: the phase gadget of the Lemma and the gadget tree, certified
//!   (P1 to P4);
//! - [`utrap`]: the U-trap chain of the Euclidean-error lower bound;
//! - [`intersection`]: three ports at pairwise distance 2 delta;
//! - [`comb`]: the decoy comb, on which ModifiedGreedy's upper bound is
//!   attained.
#![forbid(unsafe_code)]
#![warn(missing_docs)]
#![deny(rustdoc::broken_intra_doc_links)]

pub mod branching;
pub mod channel;
pub mod comb;
mod error;
pub mod intersection;
pub mod phase;
pub mod ribbon;
pub mod utrap;

pub use branching::{Branch, BranchTree, End};
pub use channel::{Channel, ChannelCertificate, ChannelGadget};
pub use error::{GadgetError, Property};
pub use intersection::{Intersection, IntersectionGadget};
pub use phase::{GadgetNetwork, GadgetTree, PhaseCertificate, PhaseGadget};
pub use utrap::{UTrap, UTrapCertificate, UTrapChain};
