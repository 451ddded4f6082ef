//! The polish onto the user's limits. The gridded problem keeps small back-offs from every
//! limit, and the refinement may have tightened some further, so that the verifier's exact
//! figures still meet them; the design it finds therefore stops short of the limits that
//! bind. Once the verifier meets the design, the inner problem at its T2 is solved again
//! at the limits themselves, and the step towards that solution is taken as far as the
//! exact verifier still meets the spec (bisection): the limit the step meets first binds
//! at the user's number, to the bisection's resolution, and no back-off is left hidden in
//! the design. A second or third limit that binds is reached as far as that step allows
//! (T2 is not moved): on results/mg4 the bandwidth and the settling time bind to 4e-11,
//! the disk margin 0.009° above its 40°.
//!
//! A design the verifier does not meet is solved again at the limits too (`rescue`): where
//! the feasible set is thinner than the back-offs, the gridded problem with them has no
//! feasible point though the spec has one.

use super::evaluator::Evaluator;
use super::objective::score;
use super::refine::{controller_at, verified, verify_and_refine};
use super::search::searched_triple;
use super::slp::{solve_inner, Box2};
use super::Synthesis;
use crate::spec::Spec;

/// The design `design` (met by the verifier) moved onto the limits that bind, never worse
/// by the spec's objective and always met; `ev` is the evaluator it was found with.
pub(super) fn polish(
    spec: &Spec,
    ev: &Evaluator,
    bx: &Box2,
    design: Synthesis,
    cross_hz: &[f64],
) -> Synthesis {
    let Some([k, t1, t2]) = searched_triple(&design.controller).filter(|_| design.met) else {
        return design;
    };
    let u0 = [k.ln(), (k / t1).ln()];
    let lt2 = t2.ln();
    let mut e = ev.clone().at_limits();
    let mut rec = design.record.clone();
    let (u1, _) = solve_inner(&mut e, t2, u0, bx, &mut rec);
    rec.evaluations += e.evaluations - ev.evaluations;
    let at = |t: f64| {
        let u = [u0[0] + t * (u1[0] - u0[0]), u0[1] + t * (u1[1] - u0[1])];
        verified(spec, controller_at(spec, e.shape, u, lt2).0, cross_hz, &rec)
    };
    let better = |s: &Synthesis, than: &Synthesis| s.met && score(spec, s) < score(spec, than);
    let mut best = design;
    let whole = at(1.0);
    if better(&whole, &best) {
        best = whole;
    } else if !whole.met {
        // Met at 0, not at 1: the largest met step, to 2^-n of the whole.
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..ev.settings.refinement.polish_bisections {
            let mid = 0.5 * (lo + hi);
            let s = at(mid);
            if s.met {
                lo = mid;
                if better(&s, &best) {
                    best = s;
                }
            } else {
                hi = mid;
            }
        }
    }
    best.record = rec;
    best
}

/// The design `design`, which the verifier does not meet, solved again from its point at
/// the user's limits and refined by the verifier's misses (`verify_and_refine`): the
/// design met this way with its evaluator, or None.
pub(super) fn rescue<'a>(
    spec: &'a Spec,
    ev: &Evaluator<'a>,
    bx: &Box2,
    design: &Synthesis,
    cross_hz: &[f64],
) -> Option<(Synthesis, Evaluator<'a>)> {
    let [k, t1, t2] = searched_triple(&design.controller)?;
    let mut e = ev.clone().at_limits();
    let mut rec = design.record.clone();
    let (u, _) = solve_inner(&mut e, t2, [k.ln(), (k / t1).ln()], bx, &mut rec);
    let mut s = verify_and_refine(spec, &mut e, bx, &mut rec, t2.ln(), u, cross_hz);
    s.record.evaluations = design.record.evaluations + e.evaluations - ev.evaluations;
    s.met.then_some((s, e))
}
