//! Lower-bound environments of the paper (to come: see issue 4).
