//! What a sampled spec may not carry yet: a decoupling compensator is judged on the
//! sampled loop (`verify`, `report`) but not yet designed for it, so the synthesis, the
//! minimum-rate search and a sampled sweep refuse a spec that asks for one.

use crate::model::lti::LtiError;
use crate::spec::InputError;

/// One thing the sampled synthesis does not do yet.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NotSampled {
    /// A compensator to design on a sampled loop.
    Compensator,
}

impl NotSampled {
    /// The spec's field, a dotted path.
    pub fn field(&self) -> &'static str {
        match self {
            Self::Compensator => "compensator",
        }
    }

    /// What it is, in words.
    pub fn what(&self) -> &'static str {
        match self {
            Self::Compensator => "a decoupling compensator",
        }
    }
}

impl std::fmt::Display for NotSampled {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} is not yet designed for a sampled loop (remove `compensator:` or \
             `sampling:`; `dtg-synth verify` and `report` judge a sampled design that \
             carries one)",
            self.what()
        )
    }
}

impl std::error::Error for NotSampled {}

/// What a spec to synthesize on its sampled loop asks for that the sampled synthesis does
/// not do yet (`has_compensator`: the spec has `compensator:`).
pub fn not_sampled(has_compensator: bool) -> Option<NotSampled> {
    has_compensator.then_some(NotSampled::Compensator)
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
    fn only_a_compensator_is_refused() {
        assert_eq!(not_sampled(false), None);
        assert_eq!(not_sampled(true), Some(NotSampled::Compensator));
        let m = NotSampled::Compensator.to_string();
        assert!(m.contains("not yet designed for a sampled loop"), "{m}");
    }
}
