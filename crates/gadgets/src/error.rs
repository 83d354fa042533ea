//! Errors of the gadget builders.

use trackability_geometry::DomainError;

/// Why a gadget cannot be built as asked.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum GadgetError {
    /// A parameter out of its range.
    #[error("{name} = {value}: {why}")]
    Parameter {
        /// The parameter.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is required.
        why: &'static str,
    },
    /// The geometry built is not a valid domain (a builder bug or extreme
    /// parameters).
    #[error("the gadget's domain is invalid: {0}")]
    Domain(#[from] DomainError),
    /// The pieces do not fit together in the plane (a tree too deep for its
    /// layout).
    #[error("layout: {0}")]
    Layout(String),
    /// The gadget would have more vertices than the cap allows (counted
    /// before anything is built).
    #[error(
        "the gadget would have about {vertices:.3e} vertices, more than the cap of {cap} \
         (MAX_GADGET_VERTICES): lambda or the depth is too large"
    )]
    TooLarge {
        /// The estimated vertex count.
        vertices: f64,
        /// The cap.
        cap: usize,
    },
    /// A measured property failed.
    #[error("certificate failed: {0}")]
    Certificate(String),
}
