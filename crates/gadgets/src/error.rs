//! The gadget builders' error.

use trackability_geometry::overlay::OverlayError;
use trackability_geometry::{DomainError, QueryError};

/// What a gadget builder could not do.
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
    /// The subtrees of a tree need longer legs than their ribbons have.
    #[error(
        "layout: the ribbons at depth {depth} need a leg of {leg_needed} before their bend to keep \
         their subtrees apart, but at most {leg_available} of them can be leg: the tree is too \
         deep for this layout at these parameters"
    )]
    Layout {
        /// The depth of the ribbons.
        depth: usize,
        /// The leg their subtrees need.
        leg_needed: f64,
        /// The longest leg they can have.
        leg_available: f64,
    },
    /// Two pieces of a tree come too close (the layout's collision check).
    #[error(
        "layout: {} and the ribbon at depth {b} come within {gap} of each other: the tree does not \
         fit this layout at these parameters",
        a.map_or("the start corridor".to_string(), |d| format!("the ribbon at depth {d}"))
    )]
    Crowded {
        /// The depth of the first piece (`None`: the start corridor).
        a: Option<usize>,
        /// The depth of the second.
        b: usize,
        /// The gap they must keep.
        gap: f64,
    },
    /// The union of the corridors failed.
    #[error("the union of the corridors: {0}")]
    Union(#[source] OverlayError),
    /// The corridors form several regions instead of one.
    #[error("the corridors form {0} separate regions instead of one")]
    Regions(usize),
    /// A measured property failed.
    #[error(
        "certificate failed at depth {depth}: {property} (measured {measured}, limit {limit})"
    )]
    Certificate {
        /// The depth of the gadget (0 for gadgets without a tree).
        depth: usize,
        /// The property.
        property: Property,
        /// What was measured.
        measured: f64,
        /// The limit it broke.
        limit: f64,
    },
    /// A measurement could not be made: the engines failed, or two points
    /// that must be connected are not.
    #[error("a measurement failed: {what}")]
    Measurement {
        /// What was measured.
        what: &'static str,
        /// The engine's error, if it gave one.
        #[source]
        source: Option<QueryError>,
    },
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
}

/// The certified properties a builder checks by measurement.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Property {
    /// P1: every prefix of a branch path is a shortest path (the excess of
    /// a prefix over its arc length).
    P1Prefix,
    /// P2: reports within d/lambda of the target (the report ratio).
    P2Reports,
    /// P3: no point within d/lambda of Q(t_i) is close to both q_a and q_b
    /// (the distance to the farther end against the goal).
    P3Growth,
    /// P4: the gadget is entered only through Q(t_i) (how much shorter).
    P4Entry,
    /// A branch path's length against its design length.
    BranchLength,
    /// The two engines on one certified length.
    EnginesAgree,
    /// An end point tuned to its length.
    Tuning,
    /// A U-trap's report offset, below d0/(2 lambda).
    ReportOffset,
    /// A U-trap's prefix excess over the arc length.
    TrapPrefix,
    /// A U-trap's points farther from one end than the trap's length.
    TrapMargin,
    /// An intersection's ports 2 delta apart.
    PortDistance,
    /// A channel's length reached by the bisection.
    ChannelLength,
}

impl std::fmt::Display for Property {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::P1Prefix => "P1 fails: a prefix is longer than its arc length",
            Self::P2Reports => {
                "P2 fails: a report may be farther than d/lambda from the target (the sampled \
                 maximum plus what the distance can rise between samples)"
            }
            Self::P3Growth => {
                "P3 fails: a point within d/lambda of Q(t_i) is close to both q_a and q_b"
            }
            Self::P4Entry => "P4 fails: the gadget can be entered shorter than through Q(t_i)",
            Self::BranchLength => "a branch path is not its design length",
            Self::EnginesAgree => "the engines disagree on a certified length",
            Self::Tuning => "an end point could not be tuned to its length",
            Self::ReportOffset => "a report is not below d0/(2 lambda) from the target",
            Self::TrapPrefix => "a prefix of a trap's path is longer than its arc length",
            Self::TrapMargin => "a point of a trap is closer to both ends than the trap's length",
            Self::PortDistance => "two ports are not 2 delta apart",
            Self::ChannelLength => "the bisection did not reach the channel's length",
        })
    }
}

impl GadgetError {
    /// A failed measurement with the engine's error.
    pub(crate) fn query(what: &'static str) -> impl FnOnce(QueryError) -> Self {
        move |e| Self::Measurement {
            what,
            source: Some(e),
        }
    }

    /// Two points that must be connected are not.
    pub(crate) fn unreachable(what: &'static str) -> Self {
        Self::Measurement { what, source: None }
    }
}
