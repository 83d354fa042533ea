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
    /// A measured property failed.
    #[error("certificate failed: {0}")]
    Certificate(String),
}
