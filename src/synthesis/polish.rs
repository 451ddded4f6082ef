//! The polish onto the user's limits. The gridded problem keeps small back-offs from every
//! limit, and the refinement may have tightened some further, so that the verifier's exact
//! figures still meet them; the design it finds therefore stops short of the limits that
//! bind. Once the verifier meets the design, the inner problem at its T2 is solved again
//! at the limits themselves, and the step towards that solution is taken as far as the
//! exact verifier still meets the spec (bisection): the limit the step meets first binds
//! at the user's number, to the bisection's resolution, and no back-off is left hidden in
//! the design. A second or third limit that binds is reached as far as that step allows
//! (the step does not move T2): on results/mg4 the bandwidth and the settling time bind to 4e-11,
//! the disk margin 0.009° above its 40°.
//!
//! Before that step, the optimum at the limits is looked for in T2 as well
//! ([`onto_limits_in_t2`]): where a back-off held the design at another T2 (the damping's
//! 0.002 on a limit of 0.006), the fixed-T2 step alone stops 2 % short of it in K.
//!
//! A design the verifier does not meet is solved again at the limits too (`rescue`): where
//! the feasible set is thinner than the back-offs, the gridded problem with them has no
//! feasible point though the spec has one.

use super::evaluator::Evaluator;
use super::objective::score;
use super::outer::Point;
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
    let Some(_) = searched_triple(&design.controller).filter(|_| design.met) else {
        return design;
    };
    let design = onto_limits_in_t2(spec, ev, bx, design, cross_hz);
    let [k, t1, t2] = searched_triple(&design.controller).expect("a searched triple");
    let x0 = [k.ln(), (k / t1).ln(), t2.ln()];
    let mut e = ev.clone().at_limits();
    let mut rec = design.record.clone();
    let (u1, _) = solve_inner(&mut e, t2, [x0[0], x0[1]], bx, &mut rec);
    rec.evaluations += e.evaluations - ev.evaluations;
    let mut best = design;
    let x1 = [u1[0], u1[1], x0[2]];
    step_towards(spec, ev, e.shape, [x0, x1], cross_hz, &rec, &mut best);
    best.record = rec;
    best
}

/// The design `design` (met) moved in all three coordinates towards the optimum at the
/// user's limits: the inner solve at the limits, Brent in ln T2 around the design's T2
/// (`basins::refine_t2_extending`, [`T2_STEP`] either side), that point's misses of the
/// verifier refined away (`verify_and_refine`: at the limits it may miss them by the last
/// digits), and failing that, the straight step towards it as far as the verifier still
/// meets the spec (bisection). Where a limit binds only after T2 moves (a back-off held
/// the design at another T2), the fixed-T2 step of [`polish`] cannot reach it. `design`
/// itself when nothing is better.
fn onto_limits_in_t2(
    spec: &Spec,
    ev: &Evaluator,
    bx: &Box2,
    design: Synthesis,
    cross_hz: &[f64],
) -> Synthesis {
    let Some([k, t1, t2]) = searched_triple(&design.controller) else {
        return design;
    };
    let x0 = [k.ln(), (k / t1).ln(), t2.ln()];
    let mut e = ev.clone().at_limits();
    let shape = e.shape;
    let mut rec = design.record.clone();
    let (u, merit) = solve_inner(&mut e, t2, [x0[0], x0[1]], bx, &mut rec);
    let start = Point {
        lt2: x0[2],
        u,
        merit,
    };
    let lt2 = spec.search.ln_range("T2");
    let p = super::basins::refine_t2_extending(&mut e, bx, &mut rec, x0[2], T2_STEP, lt2, start);
    if p.lt2 == x0[2] {
        return design;
    }
    let refined = verify_and_refine(spec, &mut e, bx, &mut rec, p.lt2, p.u, cross_hz);
    rec.evaluations = design.record.evaluations + e.evaluations - ev.evaluations;
    let mut best = design;
    if refined.met && score(spec, &refined) < score(spec, &best) {
        best = refined;
    } else {
        let x1 = [p.u[0], p.u[1], p.lt2];
        step_towards(spec, ev, shape, [x0, x1], cross_hz, &rec, &mut best);
    }
    best.record = rec;
    best
}

/// The design at x1 = (ln kp, ln ki, ln T2) when the verifier meets it, else the largest
/// met step from x0 (met) towards it, to 2^-n of the whole by bisection: into `best` where
/// better by the objective.
fn step_towards(
    spec: &Spec,
    ev: &Evaluator,
    shape: super::frequency::Shape,
    [x0, x1]: [[f64; 3]; 2],
    cross_hz: &[f64],
    rec: &super::SearchRecord,
    best: &mut Synthesis,
) {
    let at = |t: f64| {
        let x: [f64; 3] = std::array::from_fn(|i| x0[i] + t * (x1[i] - x0[i]));
        verified(
            spec,
            controller_at(spec, shape, [x[0], x[1]], x[2]).0,
            cross_hz,
            rec,
        )
    };
    let better = |s: &Synthesis, than: &Synthesis| s.met && score(spec, s) < score(spec, than);
    let whole = at(1.0);
    if better(&whole, best) {
        *best = whole;
    } else if !whole.met {
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..ev.settings.refinement.polish_bisections {
            let mid = 0.5 * (lo + hi);
            let s = at(mid);
            if s.met {
                lo = mid;
                if better(&s, best) {
                    *best = s;
                }
            } else {
                hi = mid;
            }
        }
    }
}

/// How far the Brent bracket of [`onto_limits_in_t2`] reaches either side of the design's
/// ln T2 at first (a factor 1.3 in T2), before its extensions.
const T2_STEP: f64 = 0.25;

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
