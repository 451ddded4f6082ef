//! The sampled search's judge: every point of the search verified on the sampled loop,
//! the designs kept by their parameters' bits (a point judged once), the best kept.
//!
//! The points are verified with only the figures the spec's checks read (the answer with
//! all of them), and independent points a stage asks for together (the starts, a simplex,
//! an SLP linearization's differences) are judged ahead in parallel into the memo: each
//! judgment is a pure function of its point, so the search, judging them one by one in
//! its own order, finds them known and counts and keeps what it would have. The answer
//! does not depend on the number of threads.

use super::objective::{score, UNMET_SCORE};
use super::refine::{judged_by, loop_requirements};
use super::sampled::Space;
use super::{SearchRecord, Synthesis};
use crate::model::{Controller, RateSensor};
use crate::spec::sampling::Sampling;
use crate::spec::Spec;
use crate::verify::sampled::{verify_sampled_figures, OptionalFigures};
use rayon::prelude::*;
use std::cell::RefCell;
use std::collections::HashMap;

/// The designs a search judged, by their parameters' bits (None: no sampled loop).
pub(super) type Judged = HashMap<Vec<u64>, Option<Synthesis>>;

/// The design `controller` judged on its sampled loop at `s` (C(z) `controller` mapped, or
/// itself where it is one): None when that loop cannot be built (the controller has no
/// map to z there).
pub(super) fn judged(
    spec: &Spec,
    controller: Controller,
    s: Sampling,
    cross_hz: &[f64],
    rec: &SearchRecord,
) -> Option<Synthesis> {
    Verdicts::new(spec, s, cross_hz.to_vec(), OptionalFigures::ALL).of(controller, rec)
}

/// What a design is judged by: the spec, the sampling, the cross-error frequencies and
/// the verifier's optional figures computed. Shared by the threads that judge ahead.
struct Verdicts<'a> {
    spec: &'a Spec,
    s: Sampling,
    cross_hz: Vec<f64>,
    optional: OptionalFigures,
}

impl<'a> Verdicts<'a> {
    fn new(spec: &'a Spec, s: Sampling, cross_hz: Vec<f64>, optional: OptionalFigures) -> Self {
        Verdicts {
            spec,
            s,
            cross_hz,
            optional,
        }
    }

    /// The figures the checks of `spec`'s loop requirements read (the objective reads
    /// none of the optional ones): the checks, verdict and objective are those of every
    /// figure.
    fn checked(spec: &'a Spec, s: Sampling) -> Self {
        let needs = super::evaluator::needs_of(&loop_requirements(spec));
        let optional = OptionalFigures {
            sigma_peaks: needs.complex,
            simultaneous: needs.simultaneous,
        };
        Self::new(
            spec,
            s,
            crate::spec::cross_report_freqs(&spec.requirements),
            optional,
        )
    }

    /// The design `controller` judged, with `rec` as its record.
    fn of(&self, controller: Controller, rec: &SearchRecord) -> Option<Synthesis> {
        let rs = RateSensor::new(self.spec.gyro.clone(), controller);
        let sm = verify_sampled_figures(&rs, self.s, None, &self.cross_hz, self.optional).ok()?;
        Some(judged_by(self.spec, &rs, sm.metrics, rec))
    }
}

/// Every point judged, the best kept.
pub(super) struct Judge<'a> {
    verdicts: Verdicts<'a>,
    space: &'a dyn Space,
    best: RefCell<Option<(f64, Synthesis)>>,
    evaluations: RefCell<usize>,
    /// The designs judged, by their parameters' bits: a point the search comes back to,
    /// or one projected onto the box where another was, is judged once.
    seen: RefCell<Judged>,
    /// Stop at the first met design (only "met?" is asked): every later point is refused.
    stop_at_met: bool,
}

impl<'a> Judge<'a> {
    /// The judge of the points of `space` for `spec` at `s`, the designs of `memo` (of the
    /// same space) known.
    pub(super) fn new(
        spec: &'a Spec,
        s: Sampling,
        space: &'a dyn Space,
        stop_at_met: bool,
        memo: Judged,
    ) -> Self {
        Judge {
            verdicts: Verdicts::checked(spec, s),
            space,
            best: RefCell::new(None),
            evaluations: RefCell::new(0),
            seen: RefCell::new(memo),
            stop_at_met,
        }
    }

    /// The design at coordinates `u`, judged; kept if best.
    pub(super) fn judge(&self, u: &[f64]) -> Option<Synthesis> {
        super::cancel::point();
        if self.stopped() {
            return None;
        }
        *self.evaluations.borrow_mut() += 1;
        let (c, key) = self.space.point(u);
        let known = self.seen.borrow().get(&key).cloned();
        let d = match known {
            Some(d) => d,
            None => {
                let d = self.verdicts.of(c, &SearchRecord::default());
                self.seen.borrow_mut().insert(key, d.clone());
                d
            }
        };
        let d = d?;
        // A design seen before is weighed again: that never changes the best (it was
        // weighed when first judged), and a design from an earlier search's memo is
        // weighed here as when this search first judges it.
        let spec = self.verdicts.spec;
        let sc = score(spec, &d);
        let mut best = self.best.borrow_mut();
        if best.as_ref().is_none_or(|(b, _)| sc < *b) {
            *best = Some((sc, d.clone()));
        }
        Some(d)
    }

    /// Judge those of the points `us` not judged yet, in parallel, into the memo in the
    /// points' order (the search then finds them known). Not when the search stops at its
    /// first met design, which it may reach before some of them.
    pub(super) fn prefetch(&self, us: &[Vec<f64>]) {
        if self.stop_at_met {
            return;
        }
        let mut fresh: Vec<(Vec<u64>, Controller)> = Vec::new();
        {
            let seen = self.seen.borrow();
            for u in us {
                let (c, key) = self.space.point(u);
                if !seen.contains_key(&key) && fresh.iter().all(|(k, _)| *k != key) {
                    fresh.push((key, c));
                }
            }
        }
        if fresh.len() < 2 {
            return;
        }
        let check = crate::util::cancel::installed();
        let verdicts = &self.verdicts;
        let done: Vec<Option<Synthesis>> = fresh
            .par_iter()
            .map(|(_, c)| {
                crate::util::cancel::with_check(check, || {
                    verdicts.of(c.clone(), &SearchRecord::default())
                })
            })
            .collect();
        let keys = fresh.into_iter().map(|(k, _)| k);
        self.seen.borrow_mut().extend(keys.zip(done));
    }

    /// The best design judged, verified with every figure (None: no point has a sampled
    /// loop).
    pub(super) fn answer(&self) -> Option<Synthesis> {
        let (_, d) = self.best.borrow().clone()?;
        let v = &self.verdicts;
        if v.optional == OptionalFigures::ALL {
            return Some(d);
        }
        judged(v.spec, d.controller, v.s, &v.cross_hz, &d.record)
    }

    /// The score of the design at `u` (above every judged one where it has no sampled
    /// loop).
    pub(super) fn cost(&self, u: &[f64]) -> f64 {
        self.judge(u)
            .map_or(2.0 * UNMET_SCORE, |d| score(self.verdicts.spec, &d))
    }

    /// A met design was found and the search stops there.
    pub(super) fn stopped(&self) -> bool {
        self.stop_at_met && self.best.borrow().as_ref().is_some_and(|(_, d)| d.met)
    }

    pub(super) fn best_coordinates(&self) -> Option<Vec<f64>> {
        let best = self.best.borrow();
        best.as_ref().map(|(_, d)| self.space.coordinates(d))
    }

    /// The points judged so far (a known one counted each time).
    pub(super) fn evaluations(&self) -> usize {
        *self.evaluations.borrow()
    }

    /// The designs judged, for a later search of the same space.
    pub(super) fn into_memo(self) -> Judged {
        self.seen.into_inner()
    }
}

impl argmin::core::CostFunction for &Judge<'_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, u: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        if self.stopped() {
            return Err(argmin::core::Error::msg("a met design was found"));
        }
        Ok(Judge::cost(self, u))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;
    use crate::spec::sampling::Discretization;
    use crate::spec::{Requirement, Requirements};

    /// A design judged with only the figures its checks read has the checks, verdict,
    /// objective and channel figures of one judged with every figure, on specs with and
    /// without the optional figures' requirements.
    #[test]
    fn the_checked_figures_judge_as_all_of_them() {
        let s = Sampling {
            rate_hz: 4000.0,
            delay_samples: 1,
            discretization: Discretization::Tustin,
        };
        let classic = [
            (Requirement::BandwidthHz, 60.0),
            (Requirement::GainMarginDb, 10.0),
            (Requirement::PhaseMarginDeg, 45.0),
            (Requirement::CrossErrorPct, 5.0),
            (Requirement::SettlingTimeS, 0.2),
        ];
        let peaks = [
            (Requirement::DiskMarginDeg, 40.0),
            (Requirement::SensitivityPeakDb, 4.5),
        ];
        let simultaneous = [(Requirement::SimultaneousPhaseMarginDeg, 40.0)];
        let lp = catalog::find("MG-4").unwrap().lp;
        for (name, extra) in [
            ("classic", &[][..]),
            ("peaks", &peaks[..]),
            ("simultaneous", &simultaneous[..]),
        ] {
            let mut r = Requirements::default();
            for (q, limit) in classic.iter().chain(extra) {
                r.set_limit(*q, Some(*limit));
            }
            let spec = super::super::tests::mg4_with(name, r);
            let lean = Verdicts::checked(&spec, s);
            assert_eq!(lean.optional.sigma_peaks, name != "classic", "{name}");
            assert_eq!(lean.optional.simultaneous, name == "simultaneous", "{name}");
            let rec = SearchRecord::default();
            let a = lean.of(Controller::from(lp), &rec).unwrap();
            let cross_hz = crate::spec::cross_report_freqs(&spec.requirements);
            let b = judged(&spec, Controller::from(lp), s, &cross_hz, &rec).unwrap();
            assert_eq!(a.checks, b.checks, "{name}");
            assert_eq!(
                (a.met, a.objective_value),
                (b.met, b.objective_value),
                "{name}"
            );
            assert_eq!(a.metrics.loop_channels, b.metrics.loop_channels, "{name}");
        }
    }
}
