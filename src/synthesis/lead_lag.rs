//! `pi_lead_lag`: Q(s) = K (T1 s + 1)(T3 s + 1)/(T1 s (T4 s + 1)(T2 s + 1)).
//!
//! At a fixed lead-lag section (T3, T4), Q = (kp + ki/s) (T3 s + 1)/((T4 s + 1)(T2 s + 1))
//! is affine in (kp, ki) = (K, K/T1) as the paper's loop is, so the paper loop's search
//! (basins, the SLP's convex steps, T2 by Brent) runs unchanged at that section
//! ([`Shape::LeadLag`]). What stays non-convex is the section itself: Nelder–Mead (argmin)
//! over x = (ln T4, √(T3/T4)), so that T3 = 0 (no zero) is an ordinary interior point,
//! started from the paper loop's optimum (T3 = 0, T4 = T2: the same Q) and from a lead and
//! a lag around it. The paper loop's own optimum is a candidate too: on the same spec
//! the answer is never worse than `pi_double_lag`'s.

use super::frequency::Shape;
use super::objective::{score, UNMET_SCORE};
use super::search::{searched_triple, LoopSearch};
use super::Settings;
use crate::model::Controller;
use crate::spec::Spec;
use std::cell::RefCell;

/// Nelder–Mead iterations over the lead-lag section.
const MAX_ITERS: u64 = 60;

/// The section's search: every inner search it ran, the best kept.
struct Sections<'a> {
    spec: &'a Spec,
    settings: &'a Settings,
    best: RefCell<Option<(f64, LoopSearch<'a>)>>,
    solves: RefCell<usize>,
}

impl<'a> Sections<'a> {
    /// (T3, T4) of x, None outside the search box.
    fn section(&self, x: &[f64]) -> Option<(f64, f64)> {
        let b = &self.spec.search;
        let t4 = x[0].exp();
        let t3 = t4 * x[1] * x[1];
        let inside = |v: f64, [lo, hi]: [f64; 2]| v >= lo && v <= hi;
        (inside(t4, b.t4) && inside(t3, b.t3)).then_some((t3, t4))
    }

    fn consider(&self, found: LoopSearch<'a>) -> f64 {
        *self.solves.borrow_mut() += 1;
        let sc = score(self.spec, found.partial());
        let mut best = self.best.borrow_mut();
        if best.as_ref().is_none_or(|(b, _)| sc < *b) {
            *best = Some((sc, found));
        }
        sc
    }

    fn cost(&self, x: &[f64]) -> f64 {
        let Some((t3, t4)) = self.section(x) else {
            return 2.0 * UNMET_SCORE;
        };
        let shape = Shape::LeadLag { t3, t4 };
        self.consider(LoopSearch::run_shape(self.spec, self.settings, shape))
    }
}

struct Outer<'p, 'a>(&'p Sections<'a>);

impl argmin::core::CostFunction for Outer<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, x: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        Ok(self.0.cost(x))
    }
}

/// The loop for a `pi_lead_lag` spec (no compensator yet).
pub(super) fn search<'a>(spec: &'a Spec, settings: &'a Settings) -> LoopSearch<'a> {
    let sections = Sections {
        spec,
        settings,
        best: RefCell::new(None),
        solves: RefCell::new(0),
    };
    let paper = LoopSearch::run_shape(spec, settings, Shape::DoubleLag);
    let t2 = paper.partial().controller.params()[2];
    let b = &spec.search;
    let t4 = t2.clamp(b.t4[0], b.t4[1]);
    if t4 == t2 {
        sections.consider(paper.into_lead_lag());
    }
    let x0 = vec![t4.ln(), 0.0];
    let simplex = vec![x0.clone(), vec![x0[0] + 0.7, 0.0], vec![x0[0], 1.2]];
    let solver = argmin::solver::neldermead::NelderMead::new(simplex)
        .with_sd_tolerance(1e-4)
        .expect("a positive tolerance");
    // The answer is read from `best`, which every cost evaluation updates.
    let _ = argmin::core::Executor::new(Outer(&sections), solver)
        .configure(|s| s.max_iters(MAX_ITERS))
        .run();
    let solves = *sections.solves.borrow();
    let (_, mut found) = sections
        .best
        .into_inner()
        .expect("the paper loop was considered");
    found.add_outer_iterations(solves);
    found
}

impl LoopSearch<'_> {
    /// The paper loop's design as a lead-lag: T3 = 0 and T4 = T2, the same Q (the
    /// verifier's figures are those of the paper loop).
    fn into_lead_lag(mut self) -> Self {
        let c = &self.partial().controller;
        if let (Controller::PiDoubleLag(_), Some([k, t1, t2])) = (c, searched_triple(c)) {
            let c = Shape::LeadLag { t3: 0.0, t4: t2 }.controller(k, t1, t2);
            self.set_controller(c);
        }
        self
    }
}
