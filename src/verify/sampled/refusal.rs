//! What a design may carry that the sampled verifier does not verify yet: a decoupling
//! compensator, a band cross-error requirement, a settling band other than 2 % or
//! 0.1 %. `verify` and `report` of a sampled design refuse it alike.

use crate::model::lti::LtiError;
use crate::spec::{InputError, Requirement, Requirements};

/// One thing the sampled loop is not yet verified for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NotSampled {
    Compensator,
    CrossErrorBand,
    /// A settling band (%) other than the two the discrete step reports.
    SettlingBand(f64),
}

impl NotSampled {
    /// The design file's field, a dotted path.
    pub fn field(&self) -> &'static str {
        match self {
            Self::Compensator => "compensator",
            Self::CrossErrorBand => "requirements.cross_error_band_hz",
            Self::SettlingBand(_) => "requirements.settling_band_pct",
        }
    }

    /// What it is, in words.
    pub fn what(&self) -> &'static str {
        match self {
            Self::Compensator => "a decoupling compensator",
            Self::CrossErrorBand => "a band cross-error requirement",
            Self::SettlingBand(_) => "a settling band other than 2 % or 0.1 %",
        }
    }
}

impl std::fmt::Display for NotSampled {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} is not yet verified on a sampled loop (remove it, or verify the analog loop \
             without sampling)",
            self.what()
        )
    }
}

impl std::error::Error for NotSampled {}

/// The settling bands (%) the discrete step response reports.
pub const SAMPLED_SETTLING_BANDS_PCT: [f64; 2] = [2.0, 0.1];

/// The first thing of a design (`has_compensator`, its requirements `req`) that its
/// sampled loop is not verified for, in the order compensator, band, settling band.
pub fn not_sampled(has_compensator: bool, req: &Requirements) -> Option<NotSampled> {
    if has_compensator {
        return Some(NotSampled::Compensator);
    }
    if req.cross_error_band_hz.is_some() {
        return Some(NotSampled::CrossErrorBand);
    }
    let settling = req.limit(Requirement::SettlingTimeS).is_some();
    if settling && !SAMPLED_SETTLING_BANDS_PCT.contains(&req.settling_band_pct) {
        return Some(NotSampled::SettlingBand(req.settling_band_pct));
    }
    None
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
    fn refusals_in_order() {
        let mut r = Requirements::default();
        assert_eq!(not_sampled(false, &r), None);
        r.settling_band_pct = 5.0;
        // a band without a settling-time limit is not read
        assert_eq!(not_sampled(false, &r), None);
        r.set_limit(Requirement::SettlingTimeS, Some(0.1));
        assert_eq!(not_sampled(false, &r), Some(NotSampled::SettlingBand(5.0)));
        r.cross_error_band_hz = Some([1.0, 10.0]);
        assert_eq!(not_sampled(false, &r), Some(NotSampled::CrossErrorBand));
        assert_eq!(not_sampled(true, &r), Some(NotSampled::Compensator));
        r.cross_error_band_hz = None;
        for b in SAMPLED_SETTLING_BANDS_PCT {
            r.settling_band_pct = b;
            assert_eq!(not_sampled(false, &r), None);
        }
        assert!(NotSampled::Compensator
            .to_string()
            .contains("not yet verified on a sampled loop"));
    }
}
