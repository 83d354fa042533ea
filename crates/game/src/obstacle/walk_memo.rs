//! The walks a thread's worlds made lately, by the exact bits of what was
//! asked, so that a walk asked again is answered without a query.
//!
//! The branch targets (gadget tree, U-trap chain) choose a branch by
//! running a copy of the tracker through the coming phase
//! (`BranchTarget::choose`); the game then plays that phase, and the
//! tracker, given the same reports from the same positions, asks the same
//! walks. A walk is a function of the engine and of its three inputs (every
//! engine answers the same question the same way each time, to the bit:
//! the distance oracle's per-thread caches are built to give the answers
//! it gives from scratch), so an answer kept under the world's id and the
//! inputs' bits is the answer a query would give. Errors are not kept: a
//! failing walk is asked again and fails again.

use std::cell::RefCell;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use trackability_geometry::Point;

/// How many walks one generation of a thread's memo holds. When the newer
/// generation is full the older is dropped and the newer becomes the older,
/// so the memo keeps between one and two generations of the latest walks:
/// a phase of up to this many steps is answered whole from its forward
/// simulation (the U-trap chain's longest, 80,000 steps at dt 1e-4; a
/// longer phase is answered in part). 7/8 of 2^17, the most a table of
/// 2^17 slots holds: about 8.5 MiB a generation, 17 MiB a thread at most.
pub(super) const WALK_MEMO_GENERATION: usize = (1 << 17) / 8 * 7;

/// What was asked: the world's id, the start's and goal's bits and the
/// length's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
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

/// A multiply-and-rotate hash of 64-bit words (the keys are exact bits,
/// not chosen by an adversary: a collision costs a comparison, never a
/// wrong answer).
#[derive(Default)]
struct WordHasher(u64);

impl Hasher for WordHasher {
    fn finish(&self) -> u64 {
        self.0
    }

    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut word = [0u8; 8];
            word[..chunk.len()].copy_from_slice(chunk);
            self.write_u64(u64::from_le_bytes(word));
        }
    }

    fn write_u64(&mut self, word: u64) {
        self.0 = (self.0.rotate_left(5) ^ word).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }

    fn write_usize(&mut self, word: usize) {
        self.write_u64(word as u64);
    }
}

type Generation = HashMap<WalkQuestion, Point, BuildHasherDefault<WordHasher>>;

/// Two generations of answers, the newer first asked.
#[derive(Default)]
struct WalkMemo {
    newer: Generation,
    older: Generation,
    /// Answers given from the memo (for tests).
    #[cfg(test)]
    recalled: usize,
}

thread_local! {
    static MEMO: RefCell<WalkMemo> = RefCell::new(WalkMemo::default());
}

/// The answer kept for `question`, if any.
pub(super) fn recall(question: WalkQuestion) -> Option<Point> {
    let found = MEMO.with(|memo| {
        let memo = memo.borrow();
        memo.newer
            .get(&question)
            .or_else(|| memo.older.get(&question))
            .copied()
    });
    #[cfg(test)]
    if found.is_some() {
        MEMO.with(|memo| memo.borrow_mut().recalled += 1);
    }
    found
}

/// Keeps `answer` for `question`.
pub(super) fn keep(question: WalkQuestion, answer: Point) {
    MEMO.with(|memo| {
        let mut memo = memo.borrow_mut();
        if memo.newer.len() >= WALK_MEMO_GENERATION {
            memo.older = std::mem::take(&mut memo.newer);
        }
        memo.newer.insert(question, answer);
    });
}

/// How many walks this thread's memo has answered (for tests).
#[cfg(test)]
pub(crate) fn recalled() -> usize {
    MEMO.with(|memo| memo.borrow().recalled)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_kept_walk_is_recalled_by_the_same_bits_only() {
        let (a, b) = (Point::new(1.0, 2.0), Point::new(3.0, 4.0));
        let q = WalkQuestion::new(u64::MAX, a, b, 0.5);
        keep(q, Point::new(1.5, 2.5));
        assert_eq!(recall(q), Some(Point::new(1.5, 2.5)));
        let other_world = WalkQuestion::new(u64::MAX - 1, a, b, 0.5);
        assert_eq!(recall(other_world), None);
        let nudged = WalkQuestion::new(
            u64::MAX,
            Point::new(1.0, f64::from_bits(2.0f64.to_bits() + 1)),
            b,
            0.5,
        );
        assert_eq!(recall(nudged), None);
        assert_eq!(recall(WalkQuestion::new(u64::MAX, a, b, 0.25)), None);
    }

    #[test]
    fn the_memo_keeps_the_latest_generations_only() {
        let q = |i: usize| {
            WalkQuestion::new(
                u64::MAX - 2,
                Point::new(i as f64, 0.0),
                Point::new(0.0, 0.0),
                1.0,
            )
        };
        for i in 0..2 * WALK_MEMO_GENERATION + 1 {
            keep(q(i), Point::new(i as f64, 1.0));
        }
        // The first generation was dropped, the second and the newest kept.
        assert_eq!(recall(q(0)), None);
        assert_eq!(recall(q(WALK_MEMO_GENERATION - 1)), None);
        assert_eq!(
            recall(q(WALK_MEMO_GENERATION)),
            Some(Point::new(WALK_MEMO_GENERATION as f64, 1.0))
        );
        assert_eq!(
            recall(q(2 * WALK_MEMO_GENERATION)),
            Some(Point::new(2.0 * WALK_MEMO_GENERATION as f64, 1.0))
        );
        MEMO.with(|m| {
            assert!(m.borrow().newer.len() + m.borrow().older.len() <= 2 * WALK_MEMO_GENERATION)
        });
    }
}
