//! A synthesis in two parts: [`LoopSearch::run`], everything that reads only the spec's
//! [`search_key`] (the loop search, its exact verification, the compensator's design and
//! the verification of the compensated outputs), and [`LoopSearch::finish`], what reads
//! the rest (the requirement checks, the tolerance box, the active constraints' rows).
//! `synthesize_with` is the one after the other; a sweep runs the first part once for
//! specs with the same key (`shared`).

use super::evaluator::Evaluator;
use super::sensitivity::{self, ActiveKind};
use super::slp::Box2;
use super::{basins, cancel, refine, BandCross, Settings, Synthesis, BOX_SAMPLES_PER_AXIS};
use crate::model::{LoopParams, RateSensor};
use crate::spec::{cross_report_freqs, Spec};
use crate::verify;
use crate::verify::checks;
use crate::verify::robust::plant_set;
use std::sync::OnceLock;

/// What [`LoopSearch::run`] reads of a spec, as exact text (`{:?}` of f64 is its shortest
/// round-trip form): the spec without its name and, when a compensator is designed, without
/// the cross-error limit's value. With a compensator the loop is not held to that limit
/// (the evaluator and the refinement leave it out) and the compensator minimizes the
/// compensated cross error whatever it is: only the final check reads it. Its presence
/// stays in the key.
pub fn search_key(spec: &Spec) -> String {
    let mut req = spec.requirements.clone();
    if spec.compensator.is_some() {
        req.cross_error_pct = req.cross_error_pct.map(|_| 0.0);
    }
    format!(
        "{:?}",
        (
            &spec.gyro,
            &req,
            &spec.search,
            spec.objective,
            &spec.compensator,
            &spec.tolerances
        )
    )
}

/// The result of the key's part of a synthesis.
pub(super) struct LoopSearch<'a> {
    /// The design with its verification: the compensated outputs' when there is a
    /// compensator. `checks` and `met` are those of the loop alone without the
    /// cross-error limit when a compensator is designed (`finish` sets them).
    partial: Synthesis,
    /// The evaluator of the final inner solve, for the active constraints.
    ev: Evaluator<'a>,
    /// The active constraints' dφ/dδ (`sensitivity::multipliers_at`), computed at the
    /// first `finish` whose design meets its spec, from a copy of `ev`.
    /// Set without blocking: a spec that finds it unset computes it (the same values).
    multipliers: OnceLock<Vec<(ActiveKind, f64)>>,
}

impl<'a> LoopSearch<'a> {
    /// Search the loop for `spec`, verify it, design its compensator.
    pub(super) fn run(spec: &'a Spec, settings: &'a Settings) -> LoopSearch<'a> {
        let b = &spec.search;
        let bx = Box2 {
            lnk: [b.k[0].ln(), b.k[1].ln()],
            lnt1: [b.t1[0].ln(), b.t1[1].ln()],
        };
        let mut rec = super::SearchRecord::default();
        let mut ev = Evaluator::new(spec, settings, settings.grid.points_per_decade);
        let cross_hz = cross_report_freqs(&spec.requirements);
        let scan_ppd = settings.grid.points_per_decade * settings.basins.scan_grid_factor;
        let mut scan_ev = Evaluator::new(spec, settings, scan_ppd).without_warm_starts();
        let (best_lt2, best_u) = basins::search(&mut ev, &mut scan_ev, &bx, &mut rec, b);
        let mut partial =
            refine::verify_and_refine(spec, &mut ev, &bx, &mut rec, best_lt2, best_u, &cross_hz);
        cancel::point();
        if let Some(cs) = &spec.compensator {
            add_compensator(spec, cs, settings, &mut partial, &cross_hz);
        }
        LoopSearch {
            partial,
            ev,
            multipliers: OnceLock::new(),
        }
    }

    /// The synthesis of `spec`, a spec with the same [`search_key`] as the one searched.
    pub(super) fn finish(&self, spec: &Spec) -> Synthesis {
        let mut result = self.partial.clone();
        cancel::point();
        if spec.compensator.is_some() {
            let rs = RateSensor::new(spec.gyro.clone(), result.lp);
            let c = result.compensator.as_ref().map(|d| &d.c);
            result.checks = checks::check(&spec.requirements, &rs, c, &result.metrics);
            // No compensator could be designed: the loop alone on every requirement, unmet.
            result.met = c.is_some() && checks::all_met(&result.checks);
        }
        if let Some(tol) = &spec.tolerances {
            let bw = verify::robust::box_worst(
                &spec.gyro,
                result.lp,
                result.compensator.as_ref().map(|d| &d.c),
                &spec.requirements,
                tol,
                BOX_SAMPLES_PER_AXIS,
                spec.compensator.as_ref().map(|c| c.band_hz),
            );
            result.met &= checks::all_met(&bw.checks);
            result.robust = Some(bw);
        }
        if result.met {
            let dphi = self.multipliers(spec, result.lp);
            result.active_constraints =
                sensitivity::describe_all(spec, &result.lp, &result.checks, &dphi);
        }
        result
    }

    /// The active constraints' dφ/dδ at `lp`: once, from a copy of the final evaluator
    /// (its warm root starts are part of the result: every spec sees the same ones).
    fn multipliers(&self, spec: &Spec, lp: LoopParams) -> Vec<(ActiveKind, f64)> {
        if let Some(v) = self.multipliers.get() {
            return v.clone();
        }
        // Not `get_or_init`: it would block, and this thread may be inside rayon's pool,
        // where it can pick up another spec of the same key while it waits.
        let v = sensitivity::multipliers_at(spec, &mut self.ev.clone(), lp);
        let _ = self.multipliers.set(v.clone());
        v
    }
}

/// The compensator for the loop found, over the same plant set; then the verifier on the
/// compensated outputs. The checks against the requirements are `finish`'s.
fn add_compensator(
    spec: &Spec,
    cs: &crate::spec::CompensatorSpec,
    settings: &Settings,
    result: &mut Synthesis,
    cross_hz: &[f64],
) {
    let plants: Vec<RateSensor> = plant_set(&spec.gyro, spec.tolerances.as_ref())
        .into_iter()
        .map(|(g, kf)| {
            RateSensor::new(
                g,
                LoopParams {
                    k: result.lp.k * kf,
                    ..result.lp
                },
            )
        })
        .collect();
    let rs = RateSensor::new(spec.gyro.clone(), result.lp);
    match super::compensator::design_or_reason(&plants, cs, &settings.compensator) {
        Ok(d) => {
            result.record.convex_solves += d.convex_solves;
            result.metrics = verify::verify(&rs, Some(&d.c), cross_hz);
            result.band_cross = Some(BandCross {
                band_hz: cs.band_hz,
                loop_only: verify::worst_cross_error_pct(&rs, None, cs.band_hz),
                compensated: verify::worst_cross_error_pct(&rs, Some(&d.c), cs.band_hz),
            });
            result.compensator = Some(d);
        }
        Err(why) => result.compensator_failure = Some(why),
    }
}
