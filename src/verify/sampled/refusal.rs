//! What a sampled spec may not carry yet. A decoupling compensator is designed on the
//! sampled loop (by the synthesis, at each rate of a minimum-rate search, at each point of
//! a sampled sweep) for the linear maps and `direct`, and judged there (`verify`,
//! `report`); a spec that asks for one on a loop discretized by `matched` is refused.

use crate::model::lti::c2d::Discretization;
use crate::model::lti::LtiError;
use crate::spec::InputError;

/// One thing a sampled command does not do yet.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NotSampled {
    /// A compensator to design on a loop discretized by `matched` (not a linear map of C).
    MatchedCompensator,
}

impl NotSampled {
    /// The spec's field, a dotted path.
    pub fn field(&self) -> &'static str {
        match self {
            Self::MatchedCompensator => "sampling.discretization",
        }
    }

    /// What it is, in words.
    pub fn what(&self) -> &'static str {
        "a decoupling compensator"
    }
}

impl std::fmt::Display for NotSampled {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::MatchedCompensator => write!(
                f,
                "{} is not designed on a loop discretized by `matched` (its map of C is not \
                 linear in C's coefficients): use tustin, tustin_prewarp or zoh",
                self.what()
            ),
        }
    }
}

impl std::error::Error for NotSampled {}

/// What a spec to synthesize on its sampled loop, discretized by `d`, asks for that the
/// sampled synthesis does not do yet (`has_compensator`: the spec has `compensator:`).
pub fn not_synthesized(has_compensator: bool, d: Discretization) -> Option<NotSampled> {
    (has_compensator && !d.is_linear()).then_some(NotSampled::MatchedCompensator)
}

/// The error of a design file `file` whose sampled loop cannot be built (the controller
/// has no map to z at its sampling: `e`), on the field `sampling`.
pub fn unbuildable(file: &str, e: &LtiError) -> InputError {
    InputError {
        file: file.to_string(),
        field: Some("sampling".to_string()),
        line: None,
        message: format!("the sampled loop cannot be built: {e}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_a_compensator_on_matched_is_refused() {
        for d in [
            Discretization::Tustin,
            Discretization::TustinPrewarp { prewarp_hz: 50.0 },
            Discretization::Zoh,
            Discretization::Direct,
        ] {
            assert_eq!(not_synthesized(true, d), None);
        }
        assert_eq!(not_synthesized(false, Discretization::Matched), None);
        assert_eq!(
            not_synthesized(true, Discretization::Matched),
            Some(NotSampled::MatchedCompensator)
        );
    }
}
