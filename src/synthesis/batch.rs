//! Independent evaluations in parallel (rayon): the basin scan's points, the two forward
//! differences of a linearization. Only when the evaluations carry no warm state (no
//! roots asked for, or cold root starts as in the basin scan): each merit is then a pure function of its point and of the
//! evaluator's grids, so the results, in order, are bit for bit those of `merit` called
//! one after the other, whatever the number of threads or their timing. With warm root
//! starts the sequence of evaluations is part of the result, and they stay sequential.

use super::evaluator::{Evaluator, LagFactors, Merit};
use super::warm_roots::WarmRoots;
use rayon::prelude::*;
use std::borrow::Cow;

/// Smallest batch evaluated in parallel from a thread outside rayon's pool.
const MIN_BATCH_OUTSIDE_POOL: usize = 16;

impl Evaluator<'_> {
    /// The merits of `points` (u = (ln kp, ln ki), T2), in order, each counted as one
    /// evaluation: in parallel without warm state, else by `merit` one after the other.
    pub(super) fn merits(&mut self, points: &[([f64; 2], f64)]) -> Vec<Merit> {
        // From outside the thread pool every parallel call is a round trip to its threads
        // (tens of µs): worth it for the scan's hundreds of points, not for a pair.
        let handoff_pays = points.len() >= MIN_BATCH_OUTSIDE_POOL;
        let in_pool = rayon::current_thread_index().is_some();
        if self.carries_warm_state() || points.len() < 2 || !(in_pool || handoff_pays) {
            return points.iter().map(|&(u, t2)| self.merit(u, t2)).collect();
        }
        super::cancel::point();
        self.evaluations += points.len();
        let this = &*self;
        // The lag factors of each distinct T2: the current or a stored table, else computed
        // (the same values: `lag_tables` is what filled them).
        let mut tables: Vec<(u64, Cow<[_]>, Cow<[_]>)> = Vec::new();
        for &(_, t2) in points {
            let bits = t2.to_bits();
            if tables.iter().any(|t| t.0 == bits) {
                continue;
            }
            tables.push(if this.lag_t2.to_bits() == bits {
                (
                    bits,
                    Cow::Borrowed(&this.lag[..]),
                    Cow::Borrowed(&this.cross_lag[..]),
                )
            } else if let Some(e) = this.lag_store.iter().find(|e| e.0 == bits) {
                (bits, Cow::Borrowed(&e.1[..]), Cow::Borrowed(&e.2[..]))
            } else {
                let (grid, cross): (LagFactors, LagFactors) = this.lag_tables(t2);
                (bits, Cow::Owned(grid), Cow::Owned(cross))
            });
        }
        points
            .par_iter()
            .map(|&(u, t2)| {
                let t = tables
                    .iter()
                    .find(|t| t.0 == t2.to_bits())
                    .expect("a table per T2");
                let kp = u[0].exp();
                // no warm state: each point's roots, if asked for, start cold
                let mut warm = vec![WarmRoots::default(); this.plant_grids.len()];
                let f = this.worst_case([kp, u[1].exp(), t2], [&t.1, &t.2], &mut warm, None);
                this.merit_of(kp, &f)
            })
            .collect()
    }
}
