//! Write your own tracker: a strategy is a type implementing
//! `game::tracker::Tracker` (its name, one step from what it sees, a copy
//! of itself for an adversary's forward simulations). This one, "lagging
//! greedy", heads for the mean of its last two observations. It is played
//! against the paper's phase target under the relative sensor and compared
//! with greedy and with greedy's bound; every rule of the game (speed,
//! sensor, target speed) is checked at every step.
//!
//! ```text
//! cargo run --release --example own_tracker
//! ```

use trackability::game::bounds;
use trackability::game::sensor::Sensor;
use trackability::game::simulation::{play, GameConfig};
use trackability::game::target::Phase;
use trackability::game::tracker::{Greedy, Tracker, TrackerView};
use trackability::game::Vector;

/// Heads at full speed for the mean of the last two observations.
#[derive(Clone, Debug, Default)]
struct LaggingGreedy {
    last: Option<Vector<2>>,
}

impl Tracker<2> for LaggingGreedy {
    fn name(&self) -> &'static str {
        "lagging-greedy"
    }

    fn step(&mut self, view: &TrackerView<'_, 2>) -> Vector<2> {
        let goal = match self.last {
            Some(last) => (last + view.observed) / 2.0,
            None => *view.observed,
        };
        self.last = Some(*view.observed);
        let to_goal = goal - view.p;
        let step = view.sigma * view.dt;
        if to_goal.norm() <= step {
            goal
        } else {
            view.p + to_goal * (step / to_goal.norm())
        }
    }

    fn box_clone(&self) -> Box<dyn Tracker<2>> {
        Box::new(self.clone())
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let lambda = 2.0;
    let cfg = GameConfig {
        sensor: Sensor::Relative { lambda },
        horizon: 50.0,
        ..GameConfig::default()
    };
    let (p0, q0) = (Vector::<2>::zeros(), Vector::<2>::new(cfg.d0, 0.0));
    let mut trackers: Vec<Box<dyn Tracker<2>>> =
        vec![Box::new(LaggingGreedy::default()), Box::new(Greedy)];
    println!("tracker,rate,steps_checked");
    for tracker in &mut trackers {
        let mut target = Phase::<2>::new(None);
        let outcome = play(&cfg, tracker.as_mut(), &mut target, p0, q0)?;
        let rate = (outcome.d_end() - cfg.d0) / cfg.horizon;
        println!("{},{rate:.6},{}", tracker.name(), outcome.steps_checked);
    }
    println!(
        "the upper bound on greedy's rate at lambda {lambda} (T1): {:.6}",
        bounds::greedy_rate(lambda)
    );
    Ok(())
}
