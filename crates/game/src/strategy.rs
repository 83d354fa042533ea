//! How trackers are named and parametrised, for both games: a name plus
//! [`TrackerParams`], and the typed errors of building one.

/// Parameters of the built-in trackers; a parameter given to a tracker
/// that does not take it is an error, not ignored.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TrackerParams {
    /// Observations averaged by `averaging` (default 8 in the plane, 10
    /// among obstacles).
    pub window: Option<usize>,
    /// Smoothing weight of `predictive`'s velocity estimate, in (0, 1]
    /// (default 0.1).
    pub beta: Option<f64>,
    /// How long `delayed-greedy` stands still before it chases (default on
    /// tree and trap fixtures: the first phase's duration, (1 + 1/lambda) d0
    /// on a gadget tree and 2 d0 on a trap chain).
    pub wait: Option<f64>,
}

/// Why a tracker cannot be built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TrackerError {
    /// No tracker has this name.
    #[error("unknown tracker {name:?} (expected one of {})", known.join(", "))]
    Unknown {
        /// The name asked for.
        name: String,
        /// The names there are.
        known: &'static [&'static str],
    },
    /// A tracker that needs what the environment does not tell (a
    /// default that only a tree or trap fixture provides).
    #[error("tracker {tracker}: {what}")]
    NeedsKnowledge {
        /// The tracker.
        tracker: &'static str,
        /// What it needs, and how to give it.
        what: &'static str,
    },
    /// A parameter the tracker does not take, or out of its range.
    #[error("tracker {tracker}: {parameter} {why}")]
    Parameter {
        /// The tracker.
        tracker: &'static str,
        /// The parameter.
        parameter: &'static str,
        /// What is wrong.
        why: &'static str,
    },
}

impl TrackerParams {
    /// Refuses every parameter that `tracker` does not take (`takes` lists
    /// the ones it does) and checks the ranges of those it takes.
    ///
    /// # Errors
    /// The first parameter given but not taken, or out of range.
    pub fn check(&self, tracker: &'static str, takes: &[&str]) -> Result<(), TrackerError> {
        let given = [
            ("window", self.window.is_some()),
            ("beta", self.beta.is_some()),
            ("wait", self.wait.is_some()),
        ];
        for (parameter, is_given) in given {
            if is_given && !takes.contains(&parameter) {
                return Err(TrackerError::Parameter {
                    tracker,
                    parameter,
                    why: "is not a parameter of this tracker",
                });
            }
        }
        if self.window == Some(0) {
            return Err(TrackerError::Parameter {
                tracker,
                parameter: "window",
                why: "must be at least 1",
            });
        }
        if let Some(w) = self.wait {
            if !(w.is_finite() && w >= 0.0) {
                return Err(TrackerError::Parameter {
                    tracker,
                    parameter: "wait",
                    why: "must be a finite time >= 0",
                });
            }
        }
        if let Some(b) = self.beta {
            if !(b > 0.0 && b <= 1.0) {
                return Err(TrackerError::Parameter {
                    tracker,
                    parameter: "beta",
                    why: "must be in (0, 1]",
                });
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_a_tracker_does_not_take_are_refused() {
        let p = TrackerParams {
            window: Some(3),
            ..TrackerParams::default()
        };
        assert!(p.check("averaging", &["window"]).is_ok());
        assert!(matches!(
            p.check("greedy", &[]),
            Err(TrackerError::Parameter {
                parameter: "window",
                ..
            })
        ));
        let bad = TrackerParams {
            beta: Some(1.5),
            ..TrackerParams::default()
        };
        assert!(bad.check("predictive", &["beta"]).is_err());
    }
}
