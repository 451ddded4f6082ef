//! The spec's objective by the verifier, and the search bounds a design sits on.

use crate::model::{Controller, RateSensor};
use crate::spec::{Objective, Spec};
use crate::verify;

/// The spec's objective evaluated by the verifier.
pub fn objective_value(spec: &Spec, m: &verify::Metrics, rs: &RateSensor) -> f64 {
    match spec.objective {
        Objective::MinCrossError => match spec.requirements.cross_error_band_hz {
            Some(band) => verify::worst_cross_error_pct(rs, None, band).1,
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
