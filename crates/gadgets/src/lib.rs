//! The lower-bound environments of the paper, built procedurally and
//! certified by measurement with the geometry crate: every builder returns
//! what it measured, never the idealized values, and fails with a typed
//! error when a property does not hold.
//!
//! So far: [`channel`] (a corridor between two ports whose shortest path
//! has a prescribed length). The U-trap, intersections, phase gadgets and
//! the gadget tree are to come (issue 4).
#![forbid(unsafe_code)]
#![warn(missing_docs)]
#![deny(rustdoc::broken_intra_doc_links)]

pub mod channel;
mod error;

pub use channel::{Channel, ChannelCertificate, ChannelGadget};
pub use error::GadgetError;
