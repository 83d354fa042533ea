//! A game in R^D named as a user names it: tracker, target and sensor by
//! their command-line names, played from P(0) = 0 and Q(0) = (d0, 0, ...),
//! and its summary with the keys of `summary.json`. One place for the
//! command line's `play` and `sweep` and for the Python package's `play`.

use crate::bounds;
use crate::sensor::{ReportPolicy, Sensor};
use crate::simulation::{play_observed, GameConfig, Outcome, RuleViolation};
use crate::strategy::{TrackerError, TrackerParams};
use crate::target::{Flee, Phase, RandomWalk, Scripted, Tangent, Target};
use crate::{tracker, Vector};

/// The names of the plane game's targets.
pub const PLANE_TARGETS: [&str; 5] = ["phase", "tangent", "flee", "random-walk", "scripted"];

/// Why a plane game could not be set up or played.
#[derive(Debug, thiserror::Error)]
pub enum PlaneGameError {
    /// A name no target, sensor or tracker has, or one of another game.
    #[error("{0}")]
    Name(String),
    /// The tracker's name or parameters (said as the option that names it).
    #[error("--tracker: {0}")]
    Tracker(#[from] TrackerError),
    /// A rule broken while playing (or the work cap).
    #[error("rule violation: {0}")]
    Rule(#[from] RuleViolation),
}

/// The target named `name`: `alpha` for the phase target (None: its
/// largest), `seed` for the random ones, `script` the waypoints of
/// `scripted`.
///
/// # Errors
/// An unknown name, an obstacle game's target, `scripted` without a
/// script.
pub fn target_by_name<const D: usize>(
    name: &str,
    alpha: Option<f64>,
    seed: u64,
    script: Option<Vec<Vector<D>>>,
) -> Result<Box<dyn Target<D>>, PlaneGameError> {
    Ok(match name {
        "phase" => Box::new(Phase::<D>::new(alpha)),
        "tangent" => Box::new(Tangent),
        "flee" => Box::new(Flee::new(ReportPolicy::Uniform, seed)),
        "random-walk" => Box::new(RandomWalk::<D>::new(ReportPolicy::Uniform, seed)),
        "scripted" => {
            let w = script.ok_or_else(|| {
                PlaneGameError::Name("--target scripted needs --script FILE".into())
            })?;
            Box::new(Scripted::<D>::new(w, ReportPolicy::Uniform, seed))
        }
        "u-trap" | "gadget" | "decoy" => {
            return Err(PlaneGameError::Name(format!(
                "--target {name}: a target of the obstacle game (use --fixture NAME)"
            )))
        }
        other => {
            return Err(PlaneGameError::Name(format!(
                "--target: unknown target {other:?} (expected phase, tangent, flee, random-walk, scripted, u-trap or gadget)"
            )))
        }
    })
}

/// The sensor named `name` (`lambda` for relative, `eps` for absolute).
///
/// # Errors
/// An unknown name, or `geodesic`, which needs obstacles.
pub fn sensor_by_name(name: &str, lambda: f64, eps: f64) -> Result<Sensor, PlaneGameError> {
    Ok(match name {
        "exact" => Sensor::Exact,
        "relative" => Sensor::Relative { lambda },
        "absolute" => Sensor::Absolute { eps },
        "geodesic" => {
            return Err(PlaneGameError::Name(
                "--sensor geodesic needs obstacles (--domain FILE or --fixture NAME)".into(),
            ))
        }
        other => {
            return Err(PlaneGameError::Name(format!(
            "--sensor: unknown sensor {other:?} (expected exact, relative, geodesic or absolute)"
        )))
        }
    })
}

/// Who plays a game in the plane: the tracker with its parameters and the
/// target with its own.
#[derive(Clone, Debug)]
pub struct Players<const D: usize> {
    /// The tracker's name.
    pub tracker: String,
    /// The tracker's parameters.
    pub params: TrackerParams,
    /// The target's name.
    pub target: String,
    /// The phase target's alpha (None: its largest).
    pub alpha: Option<f64>,
    /// The random targets' seed.
    pub seed: u64,
    /// The scripted target's waypoints.
    pub script: Option<Vec<Vector<D>>>,
}

/// Plays one game in R^D from P(0) = 0, Q(0) = (d0, 0, ...): the outcome
/// and the alpha the target played (phase target).
///
/// # Errors
/// A bad name, a tracker parameter, a rule violation.
pub fn play_named<const D: usize>(
    players: &Players<D>,
    cfg: &GameConfig,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<(Outcome<D>, Option<f64>), PlaneGameError> {
    let mut target = target_by_name::<D>(
        &players.target,
        players.alpha,
        players.seed,
        players.script.clone(),
    )?;
    let mut tr = tracker::by_name::<D>(&players.tracker, &players.params)?;
    let p0 = Vector::<D>::zeros();
    let mut q0 = Vector::<D>::zeros();
    q0[0] = cfg.d0;
    let o = play_observed(cfg, &mut *tr, &mut *target, p0, q0, progress)?;
    Ok((o, target.alpha()))
}

/// The summary of a plane game with the keys of `summary.json`: every
/// parameter, the seed (`None` for targets that draw nothing), the
/// version, `d0`, `d_end`, `rate`, `phase_ends`, `phase_rates`,
/// `steps_checked`, `record_every` and the bounds that apply.
pub fn plane_summary<const D: usize>(
    players: &Players<D>,
    cfg: &GameConfig,
    outcome: &Outcome<D>,
    alpha_played: Option<f64>,
    seed: Option<u64>,
) -> serde_json::Value {
    let d_end = outcome.d_end();
    let t_end = outcome.samples.last().map_or(cfg.horizon, |s| s.t);
    let mut applicable = serde_json::Map::new();
    if let Sensor::Relative { lambda } = cfg.sensor {
        applicable.insert("greedy_rate".into(), bounds::greedy_rate(lambda).into());
        applicable.insert("sigma_star".into(), bounds::sigma_star(lambda).into());
        if players.target == "phase" {
            let alpha = alpha_played.unwrap_or(0.0);
            applicable.insert("alpha".into(), alpha.into());
            applicable.insert(
                "phase_rate".into(),
                bounds::phase_rate(lambda, alpha, cfg.sigma).into(),
            );
        }
    }
    serde_json::json!({
        "schema": 1,
        "version": env!("CARGO_PKG_VERSION"),
        "status": if outcome.captured { "captured" } else { "ok" },
        "tracker": players.tracker,
        "target": players.target,
        "sensor": cfg.sensor.name(),
        "lambda": cfg.sensor.lambda(),
        "eps": match cfg.sensor { Sensor::Absolute { eps } => Some(eps), _ => None },
        "sigma": cfg.sigma,
        "alpha": alpha_played,
        "d0": cfg.d0,
        "time": cfg.horizon,
        "dt": cfg.dt,
        "seed": seed,
        "dim": D,
        "d_end": d_end,
        "t_end": t_end,
        "rate": (d_end - cfg.d0) / t_end,
        "phase_ends": outcome.phase_ends.iter().map(|&(t, d)| serde_json::json!({"t": t, "d": d})).collect::<Vec<_>>(),
        "phase_rates": outcome.phase_rates(cfg.d0),
        "steps_checked": outcome.steps_checked,
        "record_every": cfg.record_every,
        "bounds": applicable,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_of_other_games_and_unknown_names_are_refused() {
        assert!(target_by_name::<2>("u-trap", None, 0, None)
            .err()
            .is_some_and(|e| e.to_string().contains("obstacle game")));
        assert!(target_by_name::<2>("scripted", None, 0, None).is_err());
        assert!(sensor_by_name("geodesic", 2.0, 1.0).is_err());
        assert!(sensor_by_name("nope", 2.0, 1.0).is_err());
        for t in PLANE_TARGETS.iter().filter(|&&t| t != "scripted") {
            assert!(target_by_name::<3>(t, None, 0, None).is_ok(), "{t}");
        }
    }

    #[test]
    fn a_named_game_and_its_summary_agree() {
        let players = Players::<2> {
            tracker: "greedy".into(),
            params: TrackerParams::default(),
            target: "tangent".into(),
            alpha: None,
            seed: 0,
            script: None,
        };
        let cfg = GameConfig {
            horizon: 2.0,
            ..GameConfig::default()
        };
        let (o, alpha) = play_named(&players, &cfg, &mut |_, _| {}).unwrap();
        let s = plane_summary(&players, &cfg, &o, alpha, None);
        assert_eq!(s["tracker"], "greedy");
        assert_eq!(s["steps_checked"], o.steps_checked);
        assert_eq!(s["d_end"], o.d_end());
        assert!(s["bounds"]["greedy_rate"].is_number());
    }
}
