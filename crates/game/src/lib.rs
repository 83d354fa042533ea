//! The tracking game (to come: see issue 3).
