//! Why a design is not met, as its design file and report say it: the requirements it
//! misses or sits on (by how much, in their units), the search bounds its loop ended on,
//! and the compensator that could not be designed.

use super::{bounds_hit, compensator::CompensatorError, Synthesis};
use crate::spec::Spec;
use crate::verify::checks::{shortfalls, Shortfall};

/// The facts behind "not met".
#[derive(Debug, Clone, PartialEq)]
pub struct WhyNotMet {
    /// The requirements missed or binding (met within 0.5 % of the limit).
    pub binding: Vec<Shortfall>,
    /// The search bounds the loop sits on, as `search.T1 max 0.3`.
    pub search_bounds_hit: Vec<String>,
    pub compensator: Option<CompensatorError>,
}

/// Why `r`, the synthesis of `spec`, is not met (the same facts for a met design list
/// its binding requirements and bounds).
pub fn why_not_met(spec: &Spec, r: &Synthesis) -> WhyNotMet {
    WhyNotMet {
        binding: shortfalls(&r.checks)
            .into_iter()
            .filter(|s| s.binding)
            .collect(),
        search_bounds_hit: bounds_hit(spec, &r.controller),
        compensator: r.compensator_failure.clone(),
    }
}
