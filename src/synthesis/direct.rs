//! `discretization: direct`: the structure's C(z) searched coefficient by coefficient on
//! the sampled loop (DESIGN.md, "The sampled loop"), from the best mapped design.
//!
//! The direct controller of a structure is its z-domain zero-pole-gain form with the
//! integrator's pole fixed at z = 1 and every other pole and zero a free real root, plus
//! the gain. It is biproper, as Tustin's and the matched map of the structure are (their
//! zeros at s = ∞ go to z = −1; here they are free): the computation delay is
//! `delay_samples`, apart, and every mapped design is a point of the direct space, so the
//! search starts at the better of the Tustin and matched sampled optima and can only
//! improve on it. `pi_double_lag` and `pi_lead_lag` both give three zeros and two free
//! poles (the double lag's two poles free apart: more freedom than any map). A fixed loop
//! has no coefficients to search: a spec is refused (`format::yaml`); called here, its
//! mapped optimum is the answer.
//!
//! A root r is searched on ln(1 − r): near z = 1, where a fast sample rate puts the slow
//! roots, that is ln(Ts/T) of the time constant T it stands for (r = e^(−Ts/T)), so the
//! search is in log scale there as for the analog parameters; the box is r in [−1, 1 − δ],
//! δ a tenth of 1 − e^(−Ts/T_max), T_max the largest time constant of the search box. The
//! gain is searched on its log within three decades of the start's.

use super::objective::score;
use super::sampled::{descend, Space};
use super::search::LoopSearch;
use super::{Settings, Synthesis};
use crate::model::controller::ControllerZ;
use crate::model::lti::c2d::ShiftedZpk;
use crate::model::Controller;
use crate::spec::sampling::{Discretization, Sampling};
use crate::spec::Spec;
use num_complex::Complex64;

/// The maps whose sampled optima start the direct search (both biproper with the direct
/// form's roots: real, the integrator at z = 1).
const STARTS: [Discretization; 2] = [Discretization::Tustin, Discretization::Matched];
/// How far the gain may leave the start's, as a factor either way.
const GAIN_SPAN: f64 = 1e3;

/// C(z) = g·Π(z − z_i)/((z − 1)^m Π(z − p_j)): coordinates [ln g, ln(1 − z_i)…,
/// ln(1 − p_j)…].
struct DirectSpace {
    /// Poles fixed at z = 1 (integrators).
    integrators: usize,
    zeros: usize,
    bounds: Vec<[f64; 2]>,
    sample_period_s: f64,
}

impl DirectSpace {
    /// The space around the mapped C(z) `start` of `template`; None where a root of it is
    /// complex or outside [−1, 1] (no real coordinate holds it).
    fn new(spec: &Spec, template: &Controller, start: &ShiftedZpk, ts: f64) -> Option<Self> {
        let real = |r: &Complex64| r.im == 0.0 && (-2.0..=0.0).contains(&r.re);
        let all_real =
            start.zeros_minus_one.iter().all(real) && start.poles_minus_one.iter().all(real);
        if !(start.gain > 0.0 && all_real) {
            return None;
        }
        let integrators = start.poles_minus_one.iter().filter(|r| r.re == 0.0).count();
        let t_max = template
            .structure()
            .params()
            .iter()
            .filter(|p| p.unit == "s")
            .filter_map(|p| spec.search.range(p.name).map(|r| r[1]))
            .fold(0.0, f64::max);
        let mut lo = 0.1 * -(-ts / t_max).exp_m1();
        let roots = start
            .zeros_minus_one
            .iter()
            .chain(start.poles_minus_one.iter().filter(|r| r.re != 0.0));
        for r in roots.clone() {
            lo = lo.min(-r.re);
        }
        let g = start.gain.ln();
        let mut bounds = vec![[g - GAIN_SPAN.ln(), g + GAIN_SPAN.ln()]];
        bounds.extend(roots.map(|_| [lo.ln(), 2f64.ln()]));
        Some(Self {
            integrators,
            zeros: start.zeros_minus_one.len(),
            bounds,
            sample_period_s: ts,
        })
    }

    /// The coordinates of C(z) `z`: its integrators are the poles nearest z = 1 (of a
    /// point's C(z), computed from its coefficients, within rounding of it).
    fn of(&self, z: &ShiftedZpk) -> Vec<f64> {
        let mut poles = z.poles_minus_one.clone();
        poles.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
        let free = poles.iter().skip(self.integrators);
        let mut u = vec![z.gain.ln()];
        u.extend(
            z.zeros_minus_one
                .iter()
                .chain(free)
                .map(|r| (-r.re).max(f64::MIN_POSITIVE).ln()),
        );
        u
    }
}

impl Space for DirectSpace {
    fn point(&self, u: &[f64]) -> (Controller, Vec<u64>) {
        let v: Vec<f64> = u
            .iter()
            .zip(&self.bounds)
            .map(|(&x, b)| x.clamp(b[0], b[1]))
            .collect();
        let root = |x: f64| Complex64::new(-x.exp(), 0.0);
        let origin = Complex64::new(0.0, 0.0);
        let z = ShiftedZpk {
            gain: v[0].exp(),
            zeros_minus_one: v[1..=self.zeros].iter().map(|&x| root(x)).collect(),
            poles_minus_one: std::iter::repeat_n(origin, self.integrators)
                .chain(v[1 + self.zeros..].iter().map(|&x| root(x)))
                .collect(),
        };
        let key = v.iter().map(|x| x.to_bits()).collect();
        let cz = coefficient_form(ControllerZ::from_shifted(z, self.sample_period_s));
        (Controller::Discrete(cz), key)
    }

    fn coordinates(&self, d: &Synthesis) -> Vec<f64> {
        match d.controller.as_discrete() {
            Some(cz) => self.of(&cz.shifted),
            None => vec![0.0; self.bounds.len()],
        }
    }

    fn bounds(&self) -> Vec<[f64; 2]> {
        self.bounds.clone()
    }
}

/// C(z) as its coefficients give it, the roots computed from them: what a design file
/// writes and reads back (`controller_z:`) and what a DSP runs, so that every figure of a
/// point judged is the written design's exactly. Expanding roots into coefficients rounds
/// them; a pair of close roots recomputed moves by about the square root of that.
fn coefficient_form(cz: ControllerZ) -> ControllerZ {
    let (num, den) = (cz.tf.num().descending(), cz.tf.den().descending());
    ControllerZ::from_coefficients(&num, &den, cz.sample_period_s()).unwrap_or(cz)
}

/// The direct search of `spec` at `s` (`s.discretization` is `direct`): the sampled
/// searches with each of [`STARTS`] from `analog` (or from the analog search run here),
/// then the sampled search's stages over the direct coefficients from the better of them.
/// `stop_at_met` as `sampled::search`.
pub(super) fn search<'a>(
    spec: &'a Spec,
    settings: &'a Settings,
    s: Sampling,
    analog: Option<&Synthesis>,
    stop_at_met: bool,
) -> LoopSearch<'a> {
    let run;
    let a = match analog {
        Some(a) => a,
        None => {
            run = LoopSearch::run_analog(spec, settings);
            run.partial()
        }
    };
    let mut record = a.record.clone();
    let mut best: Option<(f64, Discretization, Synthesis)> = None;
    for m in STARTS {
        let at = Sampling {
            discretization: m,
            ..s
        };
        let found = super::sampled::search(spec, settings, at, Some(a), stop_at_met);
        let d = found.partial().clone();
        record.evaluations += d.record.evaluations - a.record.evaluations;
        record.convex_solves += d.record.convex_solves - a.record.convex_solves;
        record.outer_iterations += 1;
        let sc = score(spec, &d);
        if best.as_ref().is_none_or(|(b, _, _)| sc < *b) {
            best = Some((sc, m, d));
        }
    }
    let (_, method, start) = best.expect("one start at least");
    let ts = s.sample_period_s();
    let mut partial = match ControllerZ::mapped(&start.controller, method, ts) {
        Err(_) => Synthesis {
            met: false,
            ..start.clone()
        },
        Ok(cz) => {
            let space = DirectSpace::new(spec, &start.controller, &cz.shifted, ts);
            let found = space.map(|sp| {
                let u0 = sp.of(&cz.shifted);
                descend(spec, s, &sp, &[u0], stop_at_met)
            });
            if let Some(f) = &found {
                record.evaluations += f.evaluations;
                record.convex_solves += f.convex_solves;
            }
            match found.and_then(|f| f.best) {
                Some(d) => d,
                // No direct coordinates: the mapped optimum's C(z) as the design's, in its
                // coefficient form and judged as such (what its design file gives).
                None => {
                    let cross_hz = crate::spec::cross_report_freqs(&spec.requirements);
                    let c = Controller::Discrete(coefficient_form(cz));
                    match super::sampled_judge::judged(spec, c, s, &cross_hz, &start.record) {
                        Some(d) => Synthesis {
                            band_cross: start.band_cross,
                            ..d
                        },
                        None => Synthesis {
                            met: false,
                            ..start.clone()
                        },
                    }
                }
            }
        }
    };
    record.outer_iterations += 1;
    partial.record = record;
    partial.analog_optimum = start.analog_optimum.clone();
    LoopSearch::sampled(partial)
}
