//! A synthesis in two parts: [`LoopSearch::run`], everything that reads only the spec's
//! [`search_key`] (the loop search, its exact verification, the compensator's design and
//! the verification of the compensated outputs), and [`LoopSearch::finish`], what reads
//! the rest (the requirement checks, the tolerance box, the active constraints' rows).
//! `synthesize_with` is the one after the other; a sweep runs the first part once for
//! specs with the same key (`shared`).

use super::evaluator::Evaluator;
use super::frequency::Shape;
use super::objective::score;
use super::outer::Point;
use super::sensitivity::{self, ActiveKind};
use super::slp::Box2;
use super::{basins, cancel, refine, BandCross, Settings, Synthesis, BOX_SAMPLES_PER_AXIS};
use crate::model::{Controller, RateSensor};
use crate::spec::Requirement;
use crate::spec::{cross_report_freqs, SearchedController, Spec};
use crate::verify;
use crate::verify::checks;
use crate::verify::robust::plant_set;
use rayon::prelude::*;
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
        let r = Requirement::CrossErrorPct;
        req.set_limit(r, req.limit(r).map(|_| 0.0));
    }
    format!(
        "{:?}",
        (
            &spec.gyro,
            &spec.controller,
            &req,
            &spec.search,
            spec.objective,
            &spec.compensator,
            &spec.tolerances,
            &spec.sampling
        )
    )
}

/// The result of the key's part of a synthesis.
pub(super) struct LoopSearch<'a> {
    /// The design with its verification: the compensated outputs' when there is a
    /// compensator. `checks` and `met` are those of the loop alone without the
    /// cross-error limit when a compensator is designed (`finish` sets them).
    partial: Synthesis,
    /// The evaluator of the final inner solve, for the active constraints (none for a
    /// fixed loop: its one parameter is searched without the gridded problem).
    ev: Option<Evaluator<'a>>,
    /// The active constraints' dφ/dδ (`sensitivity::multipliers_at`), computed at the
    /// first `finish` whose design meets its spec, from a copy of `ev`.
    /// Set without blocking: a spec that finds it unset computes it (the same values).
    multipliers: OnceLock<Vec<(ActiveKind, f64)>>,
}

impl<'a> LoopSearch<'a> {
    /// Search the loop for `spec` in its structure, verify it, design its compensator.
    pub(super) fn run(spec: &'a Spec, settings: &'a Settings) -> LoopSearch<'a> {
        Self::run_from(spec, settings, None, false)
    }

    /// [`LoopSearch::run`], the sampled search from `analog` (the analog search's design of
    /// the spec) when given, stopped at its first met design with `stop_at_met`
    /// (`sampled::search`).
    pub(super) fn run_from(
        spec: &'a Spec,
        settings: &'a Settings,
        analog: Option<&Synthesis>,
        stop_at_met: bool,
    ) -> LoopSearch<'a> {
        let mut found = match spec.sampling {
            Some(s) => super::sampled::search(spec, settings, s, analog, stop_at_met),
            None => Self::run_analog(spec, settings),
        };
        cancel::point();
        if let Some(cs) = &spec.compensator {
            let cross_hz = cross_report_freqs(&spec.requirements);
            add_compensator(spec, cs, settings, &mut found.partial, &cross_hz);
        }
        found
    }

    /// The analog loop's search in the spec's structure (no compensator yet), judged on
    /// the analog loop whatever the spec's sampling.
    pub(super) fn run_analog(spec: &'a Spec, settings: &'a Settings) -> LoopSearch<'a> {
        match &spec.controller {
            SearchedController::PiDoubleLag => Self::run_shape(spec, settings, Shape::DoubleLag),
            SearchedController::PiLeadLag => super::lead_lag::search(spec, settings),
            SearchedController::Fixed(f) => LoopSearch {
                partial: super::gain::search(spec, f),
                ev: None,
                multipliers: OnceLock::new(),
            },
        }
    }

    /// A search's result without a gridded problem behind it (no active constraints).
    pub(super) fn sampled(partial: Synthesis) -> Self {
        LoopSearch {
            partial,
            ev: None,
            multipliers: OnceLock::new(),
        }
    }

    /// The loop alone (no compensator yet): K, T1 and T2 searched at a fixed shape.
    pub(super) fn run_shape(spec: &'a Spec, settings: &'a Settings, shape: Shape) -> Self {
        let b = &spec.search;
        let bx = Box2 {
            lnk: [b.k[0].ln(), b.k[1].ln()],
            lnt1: b.ln_range("T1"),
        };
        let mut rec = super::SearchRecord::default();
        let mut ev = Evaluator::new(spec, settings, settings.grid.points_per_decade, shape);
        let cross_hz = cross_report_freqs(&spec.requirements);
        let scan_ppd = settings.grid.points_per_decade * settings.basins.scan_grid_factor;
        let mut scan_ev = Evaluator::new(spec, settings, scan_ppd, shape).without_warm_starts();
        // A compensator or a tolerance box judges the loop by more than the loop alone's
        // verification: there the gridded merit's best basin of one scan is kept, with its
        // back-offs (the final checks are of the compensated outputs, or over the box).
        let judged_alone = spec.compensator.is_none() && spec.tolerances.is_none();
        let reference = crate::spec::SearchBounds::default_for(&spec.gyro);
        let solved = basins::search(
            &mut ev,
            &mut scan_ev,
            &bx,
            &mut rec,
            b,
            &reference,
            judged_alone,
        );
        let n = if !judged_alone {
            1
        } else {
            settings.basins.verified_candidates.max(1)
        };
        // The candidates, and each one moved on to its basin's optimum in all three
        // coordinates (the verifier may still prefer the first: the grid's back-offs),
        // are ranked by the verifier; the best is then refined where the grid missed.
        let lt2 = b.ln_range("T2");
        let mut candidates: Vec<Point> = distinct(&solved, n);
        if judged_alone {
            let moved = super::fork::solve_each(&mut ev, &mut rec, &candidates, |ev, rec, &p| {
                super::slp3::solve_full(ev, p, &bx, lt2, rec)
            });
            for (i, q) in moved.into_iter().enumerate() {
                if q != candidates[i] {
                    candidates.push(q);
                }
            }
        }
        let scores: Vec<f64> = candidates
            .par_iter()
            .map(|p| {
                let c = refine::controller_at(spec, shape, p.u, p.lt2).0;
                score(spec, &refine::verified(spec, c, &cross_hz, &rec))
            })
            .collect();
        let best = candidates
            .iter()
            .zip(scores)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(&p, _)| p)
            .expect("at least one solved point");
        let mut partial =
            refine::verify_and_refine(spec, &mut ev, &bx, &mut rec, best.lt2, best.u, &cross_hz);
        if !partial.met && judged_alone && near_miss(spec, &partial) {
            if let Some(found) = super::polish::rescue(spec, &ev, &bx, &partial, &cross_hz) {
                (partial, ev) = found;
            }
        }
        if judged_alone {
            partial = super::polish::polish(spec, &ev, &bx, partial, &cross_hz);
        }
        LoopSearch {
            partial,
            ev: Some(ev),
            multipliers: OnceLock::new(),
        }
    }

    /// The design of the loop alone (before any compensator).
    pub(super) fn partial(&self) -> &Synthesis {
        &self.partial
    }

    /// The same loop written in another structure (the same Q).
    pub(super) fn set_controller(&mut self, c: Controller) {
        self.partial.controller = c;
    }

    /// Count `n` more outer iterations (the searches of an outer level above this one).
    pub(super) fn add_outer_iterations(&mut self, n: usize) {
        self.partial.record.outer_iterations += n;
    }

    /// The synthesis of `spec`, a spec with the same [`search_key`] as the one searched.
    pub(super) fn finish(&self, spec: &Spec) -> Synthesis {
        let mut result = self.partial.clone();
        cancel::point();
        if spec.compensator.is_some() {
            let rs = RateSensor::new(spec.gyro.clone(), result.controller.clone());
            let c = result.compensator.as_ref().map(|d| &d.c);
            result.checks = checks::check(&spec.requirements, &rs, c, &result.metrics);
            // No compensator could be designed: the loop alone on every requirement, unmet.
            result.met = c.is_some() && checks::all_met(&result.checks);
        }
        if let Some(tol) = &spec.tolerances {
            let bw = verify::robust::box_worst(
                &spec.gyro,
                &result.controller,
                result.compensator.as_ref().map(|d| &d.c),
                &spec.requirements,
                tol,
                BOX_SAMPLES_PER_AXIS,
                spec.compensator.as_ref().map(|c| c.band_hz),
            );
            result.met &= checks::all_met(&bw.checks);
            result.robust = Some(bw);
        }
        if let (true, Some(lp)) = (result.met, searched_triple(&result.controller)) {
            let dphi = self.multipliers(spec, lp);
            result.active_constraints = sensitivity::describe_all(spec, &lp, &result.checks, &dphi);
        }
        result
    }

    /// The active constraints' dφ/dδ at `lp`: once, from a copy of the final evaluator
    /// (its warm root starts are part of the result: every spec sees the same ones).
    fn multipliers(&self, spec: &Spec, lp: [f64; 3]) -> Vec<(ActiveKind, f64)> {
        if let Some(v) = self.multipliers.get() {
            return v.clone();
        }
        let Some(ev) = &self.ev else {
            return Vec::new();
        };
        // Not `get_or_init`: it would block, and this thread may be inside rayon's pool,
        // where it can pick up another spec of the same key while it waits.
        let v = sensitivity::multipliers_at(spec, &mut ev.clone(), lp);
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
    if let Some(s) = spec.sampling {
        return add_sampled_compensator(spec, cs, s, settings, result, cross_hz);
    }
    let c = &result.controller;
    let plants: Vec<RateSensor> = plant_set(&spec.gyro, spec.tolerances.as_ref())
        .into_iter()
        .map(|(g, kf)| RateSensor::new(g, c.with_gain(c.gain() * kf)))
        .collect();
    let rs = RateSensor::new(spec.gyro.clone(), c.clone());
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

/// [`add_compensator`] on the sampled loop at `s` (no tolerance box there): the compensator
/// designed in z on the loop's outputs on the unit circle, then the sampled verifier on
/// the compensated outputs.
fn add_sampled_compensator(
    spec: &Spec,
    cs: &crate::spec::CompensatorSpec,
    s: crate::spec::sampling::Sampling,
    settings: &Settings,
    result: &mut Synthesis,
    cross_hz: &[f64],
) {
    use super::compensator::{design_plants_or_reason, CompensatorError, Plant};
    let rs = RateSensor::new(spec.gyro.clone(), result.controller.clone());
    let l = match verify::sampled::SampledLoop::new(&rs, s) {
        Ok(l) => l,
        Err(e) => {
            result.compensator_failure = Some(CompensatorError::NoSampledLoop(e));
            return;
        }
    };
    let d = match design_plants_or_reason(&[Plant::Sampled(&l)], cs, &settings.compensator) {
        Ok(d) => d,
        Err(why) => {
            result.compensator_failure = Some(why);
            return;
        }
    };
    result.record.convex_solves += d.convex_solves;
    match verify::sampled::verify_sampled_with(&rs, s, Some(&d.c), cross_hz) {
        Ok(m) => result.metrics = m.metrics,
        Err(e) => {
            result.compensator_failure = Some(CompensatorError::NoSampledLoop(e));
            return;
        }
    }
    let band = |c| checks::band_cross_error_of(&rs, c, &result.metrics, cs.band_hz);
    result.band_cross = Some(BandCross {
        band_hz: cs.band_hz,
        loop_only: band(None),
        compensated: band(Some(&d.c)),
    });
    result.compensator = Some(d);
}

/// The design misses its spec by little: the relative shortfalls of its failing checks sum
/// to at most 1 % (`score`), so that the back-offs may be what stands between it and the
/// spec. A grossly infeasible spec is not searched again.
fn near_miss(spec: &Spec, s: &Synthesis) -> bool {
    score(spec, s) - super::objective::UNMET_SCORE <= 0.01
}

/// The first `n` of the points `solved` (best merit first) that are not the same point as
/// one before them (within 1e-6 in every log coordinate).
fn distinct(solved: &[Point], n: usize) -> Vec<Point> {
    let mut v: Vec<Point> = Vec::with_capacity(n);
    for p in solved {
        let same = |q: &Point| {
            (p.lt2 - q.lt2).abs() < 1e-6
                && (p.u[0] - q.u[0]).abs() < 1e-6
                && (p.u[1] - q.u[1]).abs() < 1e-6
        };
        if v.len() < n && !v.iter().any(same) {
            v.push(*p);
        }
    }
    v
}

/// The K, T1, T2 the gridded search varies (the shape held fixed), where the structure
/// has them (its first three parameters).
pub(super) fn searched_triple(c: &Controller) -> Option<[f64; 3]> {
    match c {
        Controller::Fixed(_) | Controller::Discrete(_) => None,
        _ => {
            let p = c.params();
            Some([p[0], p[1], p[2]])
        }
    }
}
