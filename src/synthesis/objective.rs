//! The spec's objective by the verifier, the score outer searches rank designs by, and
//! the search bounds a design sits on.

use super::sensitivity::objective_sign;
use super::Synthesis;
use crate::model::{Controller, RateSensor};
use crate::spec::{Objective, Spec};
use crate::verify;
use crate::verify::checks;

/// The spec's objective evaluated by the verifier.
pub fn objective_value(spec: &Spec, m: &verify::Metrics, rs: &RateSensor) -> f64 {
    match spec.objective {
        Objective::MinCrossError => match spec.requirements.cross_error_band_hz {
            // on the unit circle when `m` is of a sampled loop
            Some(band) => checks::band_cross_error_of(rs, None, m, band).1,
            None => m
                .outputs()
                .cross_error_pct
                .iter()
                .find(|(f, _)| *f == spec.requirements.cross_error_at_hz)
                .map(|x| x.1)
                .unwrap_or(f64::NAN),
        },
        Objective::MaxPhaseMargin => m.loop_at_a_time.phase_margin_deg.unwrap_or(f64::INFINITY),
        Objective::MinGain => rs.controller.gain(),
    }
}

/// Search bounds the design sits on (within 0.1 %): a binding bound is a reason too.
pub fn bounds_hit(spec: &Spec, c: &Controller) -> Vec<String> {
    let mut v = Vec::new();
    for (p, x) in c.named_params() {
        let Some([lo, hi]) = spec.search.range(p.name) else {
            continue;
        };
        let name = p.name;
        let near = |b: f64| {
            if b == 0.0 {
                x.abs() <= 1e-3 * hi.abs()
            } else {
                (x / b).ln().abs() < 1e-3
            }
        };
        if near(lo) {
            v.push(format!(
                "search.{name} min {}",
                crate::util::fmt::sig(lo, 4)
            ));
        } else if near(hi) {
            v.push(format!(
                "search.{name} max {}",
                crate::util::fmt::sig(hi, 4)
            ));
        }
    }
    v
}

/// Score of a design for the outer search, lower is better: the objective (signed to be
/// minimized) when the loop meets its requirements, else above every met design by the
/// sum of the relative shortfalls.
pub(super) fn score(spec: &Spec, s: &Synthesis) -> f64 {
    if s.met {
        return objective_sign(spec.objective) * s.objective_value;
    }
    let miss: f64 = checks::shortfalls(&s.checks)
        .iter()
        .filter(|m| !m.met)
        .map(|m| (m.shortfall / m.limit.abs().max(1.0)).min(1e3))
        .sum();
    UNMET_SCORE + miss
}

/// Above the score of any design that meets its spec.
pub(super) const UNMET_SCORE: f64 = 1e9;
