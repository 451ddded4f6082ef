//! The frequency figures of the last points an evaluator swept, per plant. A local solve
//! evaluates some points again: after a rejected step, when the evaluations carry warm
//! root starts, the differences at the unchanged point are evaluated anew (their pole
//! figures depend on the sequence of evaluations). A sweep is a function of the point
//! (kp, ki, T2) and the evaluator's grids alone, so an evaluation again takes its sweep's
//! figures from here and computes only the pole figures afresh: the same values, the
//! same sequence of root computations.

use super::evaluator::Fast;

/// Points kept: the differences of one linearization and a little more.
const ENTRIES: usize = 8;

/// (kp, ki, T2) as bits and the plant's index: the key of one plant's sweep.
type Key = ([u64; 3], usize);

/// The figures (`Fast` without its pole figures) of the last stable plants swept.
#[derive(Debug, Clone, Default)]
pub(super) struct SweepMemo {
    entries: Vec<(Key, Fast)>,
    /// The slot the next new entry takes (the oldest once full).
    next: usize,
}

impl SweepMemo {
    /// The key of plant `plant` at the point `x` = (kp, ki, T2).
    pub(super) fn key(x: [f64; 3], plant: usize) -> Key {
        (x.map(f64::to_bits), plant)
    }

    /// The figures swept at `key`, if kept.
    pub(super) fn get(&self, key: Key) -> Option<Fast> {
        self.entries.iter().find(|e| e.0 == key).map(|e| e.1)
    }

    /// Keep the figures `f` swept at `key` (not there yet), in place of the oldest.
    pub(super) fn put(&mut self, key: Key, f: Fast) {
        if self.entries.len() < ENTRIES {
            self.entries.push((key, f));
        } else {
            self.entries[self.next] = (key, f);
        }
        self.next = (self.next + 1) % ENTRIES;
    }
}
