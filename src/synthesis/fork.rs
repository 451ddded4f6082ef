//! Independent local solves in parallel (rayon): the basins of one scan, the candidates'
//! solves in all three coordinates. Each solve runs on its own copy of the evaluator as it
//! stands before any of them, with its own search record, so its result is a function of
//! that state and its start alone: the same whatever the number of threads or their
//! timing. The copies' counts are added to the evaluator and the record in order; their
//! caches and warm root starts are dropped (the evaluator goes on as it was).

use super::evaluator::Evaluator;
use super::SearchRecord;
use rayon::prelude::*;

/// `solve(ev, rec, item)` for every item, each from a copy of `ev`, in the items' order.
pub(super) fn solve_each<T: Sync, R: Send>(
    ev: &mut Evaluator,
    rec: &mut SearchRecord,
    items: &[T],
    solve: impl Fn(&mut Evaluator, &mut SearchRecord, &T) -> R + Sync,
) -> Vec<R> {
    let check = crate::util::cancel::installed();
    let start = &*ev;
    let done: Vec<(R, SearchRecord, usize)> = items
        .par_iter()
        .map(|item| {
            crate::util::cancel::with_check(check, || {
                let mut own = start.clone();
                let mut r = SearchRecord::default();
                let out = solve(&mut own, &mut r, item);
                (out, r, own.evaluations - start.evaluations)
            })
        })
        .collect();
    done.into_iter()
        .map(|(out, r, evaluations)| {
            ev.evaluations += evaluations;
            rec.add_counts(&r);
            out
        })
        .collect()
}
