//! A `fixed` loop K·num(s)/den(s) with its gain factor K searched: one parameter, so no
//! gridded problem. The exact verifier judges a log scan of K over its bounds; Brent's
//! method (argmin) in ln K then refines between the best scanned point's neighbours (the
//! optimum of a one-parameter family sits where a requirement binds or the objective
//! turns, and Brent's bracket closes on either). Every point is a full verification: the
//! answer is the best verified point.

use super::objective::score;
use super::refine::verified;
use super::{SearchRecord, Synthesis};
use crate::model::controller::FixedLoop;
use crate::model::Controller;
use crate::spec::Spec;
use std::cell::RefCell;

/// Points of the log scan of K over its bounds.
const SCAN_POINTS: usize = 121;

/// Brent's tolerance in ln K and its iteration limit.
const BRENT_EPS: f64 = 1e-10;
const BRENT_MAX_ITERS: u64 = 80;

/// The scan, then Brent; every evaluation kept if best.
struct GainSearch<'a> {
    spec: &'a Spec,
    f: &'a FixedLoop,
    /// The verifier's cross-error frequencies of the spec.
    cross_hz: Vec<f64>,
    best: RefCell<Option<(f64, Synthesis)>>,
    evaluations: RefCell<usize>,
}

impl GainSearch<'_> {
    fn cost(&self, ln_k: f64) -> f64 {
        let [lo, hi] = self.spec.search.k;
        let k = ln_k.exp().clamp(lo, hi);
        *self.evaluations.borrow_mut() += 1;
        super::cancel::point();
        let c = Controller::Fixed(FixedLoop {
            k,
            ..self.f.clone()
        });
        let d = verified(self.spec, c, &self.cross_hz, &SearchRecord::default());
        let sc = score(self.spec, &d);
        let mut best = self.best.borrow_mut();
        if best.as_ref().is_none_or(|(b, _)| sc < *b) {
            *best = Some((sc, d));
        }
        sc
    }
}

impl argmin::core::CostFunction for &GainSearch<'_> {
    type Param = f64;
    type Output = f64;
    fn cost(&self, p: &f64) -> Result<f64, argmin::core::Error> {
        Ok(GainSearch::cost(self, *p))
    }
}

/// The best verified gain factor of the fixed loop `f` for `spec` (no compensator yet).
pub(super) fn search(spec: &Spec, f: &FixedLoop) -> Synthesis {
    let [lo, hi] = spec.search.k.map(f64::ln);
    let gs = GainSearch {
        spec,
        f,
        cross_hz: crate::spec::cross_report_freqs(&spec.requirements),
        best: RefCell::new(None),
        evaluations: RefCell::new(0),
    };
    let n = if hi > lo { SCAN_POINTS } else { 1 };
    let xs: Vec<f64> = (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1).max(1) as f64)
        .collect();
    let scores: Vec<f64> = xs.iter().map(|&x| gs.cost(x)).collect();
    let i = (0..n)
        .min_by(|&a, &b| scores[a].total_cmp(&scores[b]))
        .expect("at least one point");
    let (a, b) = (xs[i.saturating_sub(1)], xs[(i + 1).min(n - 1)]);
    if b > a {
        let solver = argmin::solver::brent::BrentOpt::new(a, b).set_tolerance(BRENT_EPS, 1e-14);
        // The answer is read from `best`, which every cost evaluation updates.
        let _ = argmin::core::Executor::new(&gs, solver)
            .configure(|s| s.max_iters(BRENT_MAX_ITERS))
            .run();
    }
    let evaluations = *gs.evaluations.borrow();
    let (_, mut d) = gs.best.into_inner().expect("the scan evaluated a point");
    d.record.evaluations = evaluations;
    d
}
