//! `sampling:` of a spec or design file: the loop runs in a DSP at `rate_hz`, the torque
//! command leaves through a zero-order hold `delay_samples` after the angle sample, and
//! the controller is the continuous structure mapped to z by `discretization`, or C(z)
//! searched itself (`direct`).

use super::ranges::{fmt_num, Range, ValueError};
use super::validate::{RuleError, SpecError};
pub use crate::model::lti::Discretization;

/// A sampled rebalance loop's timing and controller map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampling {
    /// Sample rate of the angle pickoff and of the torque command, Hz.
    pub rate_hz: f64,
    /// Computation delay, whole samples (0: the command leaves at the sample instant).
    pub delay_samples: usize,
    pub discretization: Discretization,
}

/// Plausible sample rates, Hz: a DSP loop runs at kHz; beyond 100 MHz the hold's matrices
/// are the identity to rounding.
pub const RATE: Range = Range {
    lo: 1.0,
    hi: 1e8,
    unit: "Hz",
};

/// The largest computation delay, samples.
pub const MAX_DELAY_SAMPLES: usize = 64;

/// Key names of `sampling:`.
pub const KEYS: &[&str] = &["rate_hz", "delay_samples", "discretization", "prewarp_hz"];

impl Sampling {
    /// The sample period, s.
    pub fn sample_period_s(&self) -> f64 {
        1.0 / self.rate_hz
    }

    /// The Nyquist frequency, Hz.
    pub fn nyquist_hz(&self) -> f64 {
        0.5 * self.rate_hz
    }

    /// The sampling a continuous loop is carried to this rate at (a catalog loop, an
    /// analog optimum beside a design): `direct` maps nothing, so Tustin there.
    pub fn mapped(&self) -> Sampling {
        match self.discretization {
            Discretization::Direct => Sampling {
                discretization: Discretization::Tustin,
                ..*self
            },
            _ => *self,
        }
    }

    /// [`Sampling::check`] as a [`SpecError`] on a field under `prefix`.
    pub fn validate(
        &self,
        prefix: &str,
        bandwidth_hz: Option<f64>,
        report_hz: &[f64],
    ) -> Result<(), SpecError> {
        self.check(bandwidth_hz, report_hz)
            .map_err(|(key, e)| SpecError {
                field: format!("{prefix}.{key}"),
                rule: RuleError::Sampling(e),
            })
    }

    /// Rate in range, delay within [`MAX_DELAY_SAMPLES`], a prewarp frequency in (0,
    /// Nyquist), and a Nyquist frequency above `bandwidth_hz` (the spec's required
    /// bandwidth, if any) and above every frequency in `report_hz` (where cross errors
    /// are taken): the field that breaks a rule, as a key under `sampling`.
    pub fn check(
        &self,
        bandwidth_hz: Option<f64>,
        report_hz: &[f64],
    ) -> Result<(), (&'static str, SamplingError)> {
        RATE.check(self.rate_hz)
            .map_err(|e| ("rate_hz", SamplingError::Rate(e)))?;
        check_delay(self.delay_samples as f64).map_err(|e| ("delay_samples", e))?;
        if let Some(fp) = self.discretization.prewarp_hz() {
            if !(fp.is_finite() && fp > 0.0 && fp < self.nyquist_hz()) {
                return Err((
                    "prewarp_hz",
                    SamplingError::Prewarp {
                        prewarp_hz: fp,
                        nyquist_hz: self.nyquist_hz(),
                    },
                ));
            }
        }
        if let Some(bw) = bandwidth_hz {
            if self.nyquist_hz() <= bw {
                return Err((
                    "rate_hz",
                    SamplingError::NyquistBelow {
                        rate_hz: self.rate_hz,
                        what: "the required bandwidth (requirements.bandwidth_hz)",
                        freq_hz: bw,
                    },
                ));
            }
        }
        if let Some(&f) = report_hz.iter().find(|&&f| self.nyquist_hz() <= f) {
            return Err((
                "rate_hz",
                SamplingError::NyquistBelow {
                    rate_hz: self.rate_hz,
                    what: "a frequency where the cross error is reported",
                    freq_hz: f,
                },
            ));
        }
        Ok(())
    }
}

/// A delay as written: a whole number of samples in [0, [`MAX_DELAY_SAMPLES`]].
pub fn check_delay(d: f64) -> Result<usize, SamplingError> {
    if !d.is_finite() || d < 0.0 || d.fract() != 0.0 || d > MAX_DELAY_SAMPLES as f64 {
        return Err(SamplingError::Delay(d));
    }
    Ok(d as usize)
}

/// The discretization named `name` (`prewarp_hz` for `tustin_prewarp` only): any other
/// name is refused as unknown.
pub fn discretization(
    name: &str,
    prewarp_hz: Option<f64>,
) -> Result<Discretization, SamplingError> {
    match (name, prewarp_hz) {
        ("tustin", None) => Ok(Discretization::Tustin),
        ("zoh", None) => Ok(Discretization::Zoh),
        ("matched", None) => Ok(Discretization::Matched),
        ("direct", None) => Ok(Discretization::Direct),
        ("tustin_prewarp", Some(prewarp_hz)) => Ok(Discretization::TustinPrewarp { prewarp_hz }),
        ("tustin_prewarp", None) => Err(SamplingError::PrewarpMissing),
        ("tustin" | "zoh" | "matched" | "direct", Some(_)) => Err(SamplingError::PrewarpUnused {
            discretization: name.to_string(),
        }),
        _ => Err(SamplingError::UnknownDiscretization(name.to_string())),
    }
}

/// Why a `sampling:` field is refused.
#[derive(Debug, Clone, PartialEq)]
pub enum SamplingError {
    Rate(ValueError),
    /// Not a whole number of samples in [0, MAX_DELAY_SAMPLES].
    Delay(f64),
    /// Nyquist (rate/2) at or below a frequency the loop must pass.
    NyquistBelow {
        rate_hz: f64,
        what: &'static str,
        freq_hz: f64,
    },
    UnknownDiscretization(String),
    PrewarpMissing,
    PrewarpUnused {
        discretization: String,
    },
    Prewarp {
        prewarp_hz: f64,
        nyquist_hz: f64,
    },
}

impl std::fmt::Display for SamplingError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SamplingError::Rate(e) => e.fmt(f),
            SamplingError::Delay(d) => write!(
                f,
                "must be a whole number of samples in [0, {MAX_DELAY_SAMPLES}], found {}",
                fmt_num(*d)
            ),
            SamplingError::NyquistBelow {
                rate_hz,
                what,
                freq_hz,
            } => write!(
                f,
                "the Nyquist frequency {} Hz (half of {} Hz) is not above {what}, {} Hz: \
                 raise the sample rate above {} Hz",
                fmt_num(rate_hz / 2.0),
                fmt_num(*rate_hz),
                fmt_num(*freq_hz),
                fmt_num(2.0 * freq_hz)
            ),
            SamplingError::UnknownDiscretization(s) => write!(
                f,
                "unknown discretization {} (expected one of {})",
                crate::util::fmt::quoted(s),
                Discretization::NAMES.join(", ")
            ),
            SamplingError::PrewarpMissing => {
                f.write_str("tustin_prewarp needs `prewarp_hz` (the frequency kept exact)")
            }
            SamplingError::PrewarpUnused { discretization } => write!(
                f,
                "`prewarp_hz` is only read with tustin_prewarp, not with {discretization}"
            ),
            SamplingError::Prewarp {
                prewarp_hz,
                nyquist_hz,
            } => write!(
                f,
                "prewarp_hz must be in (0, {}) Hz (below Nyquist), found {}",
                fmt_num(*nyquist_hz),
                fmt_num(*prewarp_hz)
            ),
        }
    }
}

impl std::error::Error for SamplingError {}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(rate_hz: f64, delay_samples: usize) -> Sampling {
        Sampling {
            rate_hz,
            delay_samples,
            discretization: Discretization::Tustin,
        }
    }

    #[test]
    fn rules_name_the_field() {
        assert_eq!(s(4000.0, 1).check(Some(100.0), &[20.0]), Ok(()));
        assert_eq!(s(0.0, 1).check(None, &[]).unwrap_err().0, "rate_hz");
        assert_eq!(s(f64::NAN, 1).check(None, &[]).unwrap_err().0, "rate_hz");
        let (field, e) = s(150.0, 0).check(Some(100.0), &[]).unwrap_err();
        assert_eq!(field, "rate_hz");
        assert!(e.to_string().contains("Nyquist frequency 75 Hz"), "{e}");
        assert_eq!(s(30.0, 0).check(None, &[20.0]).unwrap_err().0, "rate_hz");
        assert_eq!(check_delay(-1.0), Err(SamplingError::Delay(-1.0)));
        assert_eq!(check_delay(1.5), Err(SamplingError::Delay(1.5)));
        assert_eq!(check_delay(2.0), Ok(2));
        let p = Sampling {
            discretization: Discretization::TustinPrewarp { prewarp_hz: 3000.0 },
            ..s(4000.0, 0)
        };
        assert_eq!(p.check(None, &[]).unwrap_err().0, "prewarp_hz");
    }

    #[test]
    fn names_and_refusals() {
        for n in Discretization::NAMES {
            let pw = (n == "tustin_prewarp").then_some(100.0);
            assert_eq!(discretization(n, pw).unwrap().name(), n);
        }
        assert!(matches!(
            discretization("direct", Some(100.0)),
            Err(SamplingError::PrewarpUnused { .. })
        ));
        assert!(matches!(
            discretization("bilinear", None),
            Err(SamplingError::UnknownDiscretization(_))
        ));
        assert_eq!(
            discretization("tustin_prewarp", None),
            Err(SamplingError::PrewarpMissing)
        );
    }
}
