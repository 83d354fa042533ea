//! The walks a forward simulation made, in the order it made them, so that
//! the game, asking the same walks in the same order, is answered without
//! queries.
//!
//! The branch targets (gadget tree, U-trap chain) choose a branch by
//! running a copy of the tracker through the coming phase
//! (`BranchTarget::choose`); the game then plays that phase, and the
//! tracker, given the same reports from the same positions, asks the same
//! walks in the same order. A walk is a function of the engine and of its
//! three inputs (every engine answers the same question the same way each
//! time, to the bit: the distance oracle's per-thread caches are built to
//! give the answers it gives from scratch), so an answer kept under the
//! world's id and the inputs' bits is the answer a query would give.
//!
//! The log is read at a cursor: a walk is answered when it is the next
//! one kept, to the bit (one comparison, memory read in order); any other
//! walk is left to a query and does not move the cursor. Each forward
//! simulation starts a new log (what the last one left unread, such as the
//! rest of a phase a game stopped in, is dropped). Errors are not kept: a
//! failing walk fails in the simulation, which then stops.

use std::cell::RefCell;
use trackability_geometry::Point;

/// The most walks one log keeps: the U-trap chain's longest phase is
/// 80,000 steps at dt 1e-4; a longer simulation's later walks are not kept
/// and the game queries them. 64 bytes a walk: about 7.3 MiB a thread at
/// most.
pub(super) const WALK_LOG_LIMIT: usize = 120_000;

/// What was asked: the world's id, the start's and goal's bits and the
/// length's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct WalkQuestion([u64; 6]);

impl WalkQuestion {
    /// The walk of length `len` from `from` toward `goal` in world `world`.
    pub(super) fn new(world: u64, from: Point, goal: Point, len: f64) -> Self {
        Self([
            world,
            from.x.to_bits(),
            from.y.to_bits(),
            goal.x.to_bits(),
            goal.y.to_bits(),
            len.to_bits(),
        ])
    }
}

/// One forward simulation's walks, in order, and the next one to answer.
#[derive(Default)]
struct WalkLog {
    walks: Vec<(WalkQuestion, Point)>,
    next: usize,
    /// Answers given from the log (for tests).
    #[cfg(test)]
    recalled: usize,
}

thread_local! {
    static LOG: RefCell<WalkLog> = RefCell::new(WalkLog::default());
}

/// Starts a new log: the walks kept from now are answered again, in order.
pub(super) fn begin() {
    LOG.with(|log| {
        let mut log = log.borrow_mut();
        log.walks.clear();
        log.next = 0;
    });
}

/// The answer kept for `question` if it is the next walk of the log (then
/// the log moves on to the one after).
pub(super) fn recall(question: WalkQuestion) -> Option<Point> {
    LOG.with(|log| {
        let mut log = log.borrow_mut();
        let next = log.next;
        let (asked, answer) = *log.walks.get(next)?;
        if asked != question {
            return None;
        }
        log.next = next + 1;
        #[cfg(test)]
        {
            log.recalled += 1;
        }
        Some(answer)
    })
}

/// Keeps `answer` for `question` at the end of the log (unless it holds
/// [`WALK_LOG_LIMIT`] walks).
pub(super) fn keep(question: WalkQuestion, answer: Point) {
    LOG.with(|log| {
        let mut log = log.borrow_mut();
        if log.walks.len() < WALK_LOG_LIMIT {
            log.walks.push((question, answer));
        }
    });
}

/// How many walks this thread's logs have answered (for tests).
#[cfg(test)]
pub(crate) fn recalled() -> usize {
    LOG.with(|log| log.borrow().recalled)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(world: u64, i: usize) -> WalkQuestion {
        WalkQuestion::new(world, Point::new(i as f64, 0.0), Point::new(0.0, 0.0), 1.0)
    }

    #[test]
    fn kept_walks_are_recalled_in_order_by_the_same_bits_only() {
        let (a, b) = (Point::new(1.0, 2.0), Point::new(3.0, 4.0));
        begin();
        let first = WalkQuestion::new(u64::MAX, a, b, 0.5);
        keep(first, Point::new(1.5, 2.5));
        keep(q(u64::MAX, 7), Point::new(7.0, 1.0));
        // Another world, a nudged start or another length is not the next
        // walk, and does not move the log on.
        assert_eq!(recall(WalkQuestion::new(u64::MAX - 1, a, b, 0.5)), None);
        let nudged = Point::new(1.0, f64::from_bits(2.0f64.to_bits() + 1));
        assert_eq!(recall(WalkQuestion::new(u64::MAX, nudged, b, 0.5)), None);
        assert_eq!(recall(WalkQuestion::new(u64::MAX, a, b, 0.25)), None);
        // The second walk is not the next one either.
        assert_eq!(recall(q(u64::MAX, 7)), None);
        assert_eq!(recall(first), Some(Point::new(1.5, 2.5)));
        assert_eq!(recall(q(u64::MAX, 7)), Some(Point::new(7.0, 1.0)));
        // Each answered once.
        assert_eq!(recall(q(u64::MAX, 7)), None);
        assert_eq!(recall(first), None);
    }

    #[test]
    fn a_new_log_drops_what_the_last_one_left_unread() {
        begin();
        keep(q(u64::MAX - 2, 1), Point::new(1.0, 1.0));
        keep(q(u64::MAX - 2, 2), Point::new(2.0, 1.0));
        assert_eq!(recall(q(u64::MAX - 2, 1)), Some(Point::new(1.0, 1.0)));
        begin();
        keep(q(u64::MAX - 2, 3), Point::new(3.0, 1.0));
        assert_eq!(recall(q(u64::MAX - 2, 2)), None);
        assert_eq!(recall(q(u64::MAX - 2, 3)), Some(Point::new(3.0, 1.0)));
    }

    #[test]
    fn the_log_keeps_at_most_its_limit() {
        begin();
        for i in 0..WALK_LOG_LIMIT + 5 {
            keep(q(u64::MAX - 3, i), Point::new(i as f64, 1.0));
        }
        LOG.with(|log| assert_eq!(log.borrow().walks.len(), WALK_LOG_LIMIT));
        for i in 0..WALK_LOG_LIMIT {
            assert_eq!(recall(q(u64::MAX - 3, i)), Some(Point::new(i as f64, 1.0)));
        }
        // The walks past the limit are the game's to query.
        assert_eq!(recall(q(u64::MAX - 3, WALK_LOG_LIMIT)), None);
    }
}
