//! Exact re-verification of the optimizer's best loop and grid refinement: the verifier
//! (exact crossings, characteristic-polynomial roots) judges the design; where it finds a
//! violation the optimizer's grid missed, the violated limits are tightened by the miss,
//! the grid densified, and the inner problem solved again from the same point.

use super::evaluator::Evaluator;
use super::frequency::Shape;
use super::objective::objective_value;
use super::slp::{solve_inner, Box2};
use super::{SearchRecord, Synthesis};
use crate::model::{Controller, RateSensor};
use crate::spec::{Requirement, Requirements, Spec};
use crate::verify;
use crate::verify::checks::{self, Check};

/// Verify the design (best_lt2, best_u); refine and re-solve while the verifier rejects a
/// point the grid believed feasible. `ev` ends as the last evaluator used.
#[allow(clippy::too_many_arguments)]
pub(super) fn verify_and_refine<'a>(
    spec: &'a Spec,
    ev: &mut Evaluator<'a>,
    bx: &Box2,
    rec: &mut SearchRecord,
    best_lt2: f64,
    mut best_u: [f64; 2],
    cross_hz: &[f64],
) -> Synthesis {
    let settings = ev.settings;
    let refine = &settings.refinement;
    let mut ppd = settings.grid.points_per_decade;
    let mut result;
    loop {
        super::cancel::point();
        let t2 = best_lt2.exp();
        let (controller, [k, t1, _]) = controller_at(spec, ev.shape, best_u, best_lt2);
        result = verified(spec, controller, cross_hz, rec);
        // Did the optimizer believe this point feasible?
        let fast = ev.eval(k, k / t1, t2);
        let believed: bool = fast.stable
            && ev
                .constraints(&fast)
                .iter()
                .all(|(_, v)| *v >= -refine.believed_tolerance);
        // A verified-only row (no gridded constraint) that fails is no miss of the grid.
        let grid_missed = result.checks.iter().any(|c| {
            !c.met
                && (c.requirement == Requirement::Stable
                    || c.requirement.row().gridded != crate::spec::requirement::Gridded::None)
        });
        if result.met || !believed || !grid_missed || rec.grid_refinements >= refine.max_refinements
        {
            break;
        }
        // The grid missed a violation: tighten the violated limits by the miss, densify.
        rec.grid_refinements += 1;
        tighten_by_misses(ev, &result.checks);
        ppd *= refine.density_factor;
        let (tighten, evals, at_limits) = (ev.tighten, ev.evaluations, ev.at_limits);
        *ev = Evaluator::new(spec, settings, ppd, ev.shape);
        (ev.tighten, ev.evaluations, ev.at_limits) = (tighten, evals, at_limits);
        best_u = solve_inner(ev, best_lt2.exp(), best_u, bx, rec).0;
    }
    result.record = SearchRecord {
        evaluations: ev.evaluations,
        grid_points: ev.grid.len(),
        ..rec.clone()
    };
    result
}

/// The loop of u = (ln kp, ln ki) and ln T2 in `shape`, and its (K, T1, T2), clamped to
/// the search bounds: exp(ln x) can land a rounding error outside them (a touching bound
/// min == max, or a design on a bound, read back as out of range).
pub(super) fn controller_at(
    spec: &Spec,
    shape: Shape,
    u: [f64; 2],
    lt2: f64,
) -> (Controller, [f64; 3]) {
    let b = &spec.search;
    let clamp = |x: f64, name: &str| {
        let [lo, hi] = b.range(name).expect("a searched parameter");
        x.clamp(lo, hi)
    };
    let k = clamp(u[0].exp(), "K");
    let t1 = clamp((u[0] - u[1]).exp(), "T1");
    let t2 = clamp(lt2.exp(), "T2");
    (shape.controller(k, t1, t2), [k, t1, t2])
}

/// The design of `controller` for `spec` as the verifier judges it: the loop alone,
/// against the loop's requirements ([`loop_requirements`]), with the search record `rec`.
pub(super) fn verified(
    spec: &Spec,
    controller: Controller,
    cross_hz: &[f64],
    rec: &SearchRecord,
) -> Synthesis {
    let rs = RateSensor::new(spec.gyro.clone(), controller);
    let metrics = verify::verify(&rs, None, cross_hz);
    judged_by(spec, &rs, metrics, rec)
}

/// The design of `rs`'s controller for `spec` with the verifier's `metrics` of its loop
/// alone (analog or sampled), checked against the loop's requirements
/// ([`loop_requirements`]), with the search record `rec`.
pub(super) fn judged_by(
    spec: &Spec,
    rs: &RateSensor,
    metrics: verify::Metrics,
    rec: &SearchRecord,
) -> Synthesis {
    let chk = checks::check(&loop_requirements(spec), rs, None, &metrics);
    Synthesis {
        controller: rs.controller.clone(),
        met: checks::all_met(&chk),
        objective_value: objective_value(spec, &metrics, rs),
        metrics,
        checks: chk,
        record: rec.clone(),
        compensator: None,
        compensator_failure: None,
        band_cross: None,
        robust: None,
        active_constraints: Vec::new(),
        analog_optimum: None,
    }
}

/// The requirements of the loop alone: with a compensator the cross-error requirement is
/// the compensated outputs', checked after its design.
pub(super) fn loop_requirements(spec: &Spec) -> Requirements {
    let mut r = spec.requirements.clone();
    if spec.compensator.is_some() {
        r.set_limit(Requirement::CrossErrorPct, None);
    }
    r
}

/// Tighten every violated limit by twice the verifier's miss (relative for the bandwidth,
/// the cross error, the settling time and the decay rate, absolute for the others), plus
/// a small floor.
fn tighten_by_misses(ev: &mut Evaluator, checks: &[Check]) {
    let rs = &ev.settings.refinement;
    for c in checks.iter().filter(|c| !c.met) {
        if c.requirement == Requirement::Stable {
            continue;
        }
        let miss = c.value.map(|v| (v - c.limit).abs()).unwrap_or(0.0);
        // Relative for the figures constrained as ratios (bandwidth, cross error, settling
        // time, decay rate), absolute for those in dB, degrees, percent or the damping ratio.
        let rel = match c.requirement {
            Requirement::BandwidthHz | Requirement::CrossErrorPct | Requirement::SettlingTimeS => {
                miss / c.limit
            }
            Requirement::MinDecayRatePerS if c.limit > 0.0 => miss / c.limit,
            // a zero decay-rate limit is no constraint of the optimizer's (stability is)
            Requirement::MinDecayRatePerS => continue,
            _ => miss,
        };
        ev.tighten
            .add(c.requirement, rs.miss_factor * rel + rs.tighten_floor);
    }
}
