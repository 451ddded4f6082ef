//! `electronics:` of a spec or design file: the pickoff's noise, the ADC that samples it,
//! the DAC and the torquer's limit. From them the verifier gives the rate noise at the
//! output, the rate resolution and the largest measurable rate (`verify::electronics`).

use super::ranges::{fmt_num, Range, ValueError};
use super::sampling::Sampling;
use super::validate::{RuleError, SpecError};
use super::{Requirement, Requirements};
use crate::model::Gyro;

/// The ± full scale of the ADC, as written: at the pickoff's output in volts (converted
/// to the angle by the gyro's angle-sensor gain K_as) or at the angle itself.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AdcRange {
    Volts(f64),
    Rad(f64),
}

/// The torquer's limit, as written: the largest current (times the torquer gain K_tq)
/// or the largest torque.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TorqueLimit {
    CurrentA(f64),
    TorqueNm(f64),
}

/// The ADC of the angle pickoff: `bits` over ± its range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Adc {
    pub bits: u32,
    pub range: AdcRange,
}

/// The electronics of the rebalance loop (every key optional, checked together by
/// [`Electronics::check`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Electronics {
    /// White noise of the angle pickoff, one-sided density, rad/√Hz (the same on both
    /// axes, independent).
    pub pickoff_noise_rad_per_rthz: Option<f64>,
    pub adc: Option<Adc>,
    /// Bits of the torque DAC over ± the torque limit.
    pub dac_bits: Option<u32>,
    pub torque_limit: Option<TorqueLimit>,
    /// The band [lo, hi] the rate noise is integrated over, Hz (0 < lo < hi).
    pub noise_band_hz: Option<[f64; 2]>,
}

/// Key names of `electronics:`, in file order.
pub const KEYS: &[&str] = &[
    "pickoff_noise_rad_per_rthz",
    "adc_bits",
    "adc_range_v",
    "adc_range_rad",
    "dac_bits",
    "torquer_current_limit_a",
    "torque_limit_nm",
    "noise_band_hz",
];

/// Plausible pickoff noise densities, rad/√Hz (1e-15: far below any pickoff's; 1e-2:
/// half a degree per √Hz).
pub const PICKOFF_NOISE: Range = Range {
    lo: 1e-15,
    hi: 1e-2,
    unit: "rad/√Hz",
};
/// Converter bits.
pub const BITS: Range = Range {
    lo: 1.0,
    hi: 32.0,
    unit: "bits",
};
/// ADC full scale at the pickoff's output, V.
pub const ADC_RANGE_V: Range = Range {
    lo: 1e-6,
    hi: 1e4,
    unit: "V",
};
/// ADC full scale at the angle, rad.
pub const ADC_RANGE_RAD: Range = Range {
    lo: 1e-12,
    hi: 1.0,
    unit: "rad",
};
/// Torquer current limit, A.
pub const CURRENT_LIMIT: Range = Range {
    lo: 1e-9,
    hi: 1e3,
    unit: "A",
};
/// Torque limit, N·m.
pub const TORQUE_LIMIT: Range = Range {
    lo: 1e-12,
    hi: 1e3,
    unit: "N·m",
};
/// Edges of the noise band, Hz.
pub const NOISE_BAND: Range = Range {
    lo: 1e-6,
    hi: 1e7,
    unit: "Hz",
};

impl AdcRange {
    /// ± full scale at the angle, rad.
    pub fn rad(self, gyro: &Gyro) -> f64 {
        match self {
            AdcRange::Volts(v) => v / gyro.angle_sensor_gain,
            AdcRange::Rad(r) => r,
        }
    }
}

impl Adc {
    /// One LSB at the angle, rad: 2·range/2^bits.
    pub fn lsb_rad(&self, gyro: &Gyro) -> f64 {
        2.0 * self.range.rad(gyro) / 2f64.powi(self.bits as i32)
    }
}

impl TorqueLimit {
    /// The largest torque, N·m.
    pub fn torque_nm(self, gyro: &Gyro) -> f64 {
        match self {
            TorqueLimit::CurrentA(i) => i * gyro.torquer_gain,
            TorqueLimit::TorqueNm(t) => t,
        }
    }
}

/// A number of bits as written: a whole number in [1, 32].
pub fn check_bits(x: f64) -> Result<u32, ElectronicsError> {
    if !x.is_finite() || x.fract() != 0.0 || !(BITS.lo..=BITS.hi).contains(&x) {
        return Err(ElectronicsError::Bits(x));
    }
    Ok(x as u32)
}

/// The noise band: finite edges in [`NOISE_BAND`], 0 < lo < hi.
pub fn check_noise_band([lo, hi]: [f64; 2]) -> Result<[f64; 2], ElectronicsError> {
    for x in [lo, hi] {
        NOISE_BAND.check(x).map_err(ElectronicsError::Value)?;
    }
    if lo >= hi {
        return Err(ElectronicsError::BandOrder { lo, hi });
    }
    Ok([lo, hi])
}

impl Electronics {
    /// Whether a noise source is stated (the pickoff's noise or an ADC).
    pub fn has_noise_source(&self) -> bool {
        self.pickoff_noise_rad_per_rthz.is_some() || self.adc.is_some()
    }

    /// Every value in range and the keys consistent with each other, with the
    /// requirements that need them and with the sampling: the field that breaks a rule,
    /// as a key under `electronics` (or `requirements.<key>` for a requirement).
    pub fn check(
        &self,
        req: &Requirements,
        sampling: Option<&Sampling>,
    ) -> Result<(), (String, ElectronicsError)> {
        let at = |k: &str, e| Err((format!("electronics.{k}"), e));
        if let Some(x) = self.pickoff_noise_rad_per_rthz {
            if let Err(e) = PICKOFF_NOISE.check(x) {
                return at("pickoff_noise_rad_per_rthz", ElectronicsError::Value(e));
            }
        }
        if let Some(a) = self.adc {
            if let Err(e) = check_bits(a.bits as f64) {
                return at("adc_bits", e);
            }
            let (key, r, x) = match a.range {
                AdcRange::Volts(v) => ("adc_range_v", ADC_RANGE_V, v),
                AdcRange::Rad(x) => ("adc_range_rad", ADC_RANGE_RAD, x),
            };
            if let Err(e) = r.check(x) {
                return at(key, ElectronicsError::Value(e));
            }
        }
        if let Some(b) = self.dac_bits {
            if let Err(e) = check_bits(b as f64) {
                return at("dac_bits", e);
            }
            if self.torque_limit.is_none() {
                return at("dac_bits", ElectronicsError::DacWithoutLimit);
            }
        }
        if let Some(t) = self.torque_limit {
            let (key, r, x) = match t {
                TorqueLimit::CurrentA(i) => ("torquer_current_limit_a", CURRENT_LIMIT, i),
                TorqueLimit::TorqueNm(x) => ("torque_limit_nm", TORQUE_LIMIT, x),
            };
            if let Err(e) = r.check(x) {
                return at(key, ElectronicsError::Value(e));
            }
        }
        match (self.noise_band_hz, self.has_noise_source()) {
            (None, true) => return at("noise_band_hz", ElectronicsError::BandMissing),
            (Some(_), false) => return at("noise_band_hz", ElectronicsError::BandUnused),
            (Some(b), true) => {
                if let Err(e) = check_noise_band(b) {
                    return at("noise_band_hz", e);
                }
                if let Some(s) = sampling {
                    if b[1] > s.nyquist_hz() {
                        return at(
                            "noise_band_hz",
                            ElectronicsError::BandAboveNyquist {
                                hi_hz: b[1],
                                nyquist_hz: s.nyquist_hz(),
                            },
                        );
                    }
                }
            }
            (None, false) => {}
        }
        check_requirements(Some(self), req)
    }
}

/// The electronics requirements stated in `req` have what they are judged with in `e`:
/// `rate_noise_dps_rms` the pickoff's noise (and the band), `rate_range_dps` the torque
/// limit. The field is `requirements.<key>`.
pub fn check_requirements(
    e: Option<&Electronics>,
    req: &Requirements,
) -> Result<(), (String, ElectronicsError)> {
    let need = |r: Requirement, needs: &'static str| {
        Err((
            format!("requirements.{}", r.key()),
            ElectronicsError::Needs(needs),
        ))
    };
    let e = e.copied().unwrap_or_default();
    if req.limit(Requirement::RateNoiseDpsRms).is_some() && e.pickoff_noise_rad_per_rthz.is_none() {
        return need(
            Requirement::RateNoiseDpsRms,
            "`electronics.pickoff_noise_rad_per_rthz` and `electronics.noise_band_hz`",
        );
    }
    if req.limit(Requirement::RateRangeDps).is_some() && e.torque_limit.is_none() {
        return need(
            Requirement::RateRangeDps,
            "`electronics.torquer_current_limit_a` or `electronics.torque_limit_nm`",
        );
    }
    Ok(())
}

/// [`Electronics::check`] (or, without `electronics:`, [`check_requirements`]) as a
/// [`SpecError`].
pub fn validate(
    e: Option<&Electronics>,
    req: &Requirements,
    sampling: Option<&Sampling>,
) -> Result<(), SpecError> {
    let r = match e {
        Some(e) => e.check(req, sampling),
        None => check_requirements(None, req),
    };
    r.map_err(|(field, e)| SpecError {
        field,
        rule: RuleError::Electronics(e),
    })
}

/// Why an `electronics:` field (or an electronics requirement) is refused.
#[derive(Debug, Clone, PartialEq)]
pub enum ElectronicsError {
    Value(ValueError),
    /// Not a whole number of bits in [1, 32].
    Bits(f64),
    /// The band's edges not in increasing order.
    BandOrder {
        lo: f64,
        hi: f64,
    },
    /// A noise source without the band to integrate over.
    BandMissing,
    /// A band without a noise source.
    BandUnused,
    /// The band's upper edge above the sampled loop's Nyquist frequency.
    BandAboveNyquist {
        hi_hz: f64,
        nyquist_hz: f64,
    },
    /// `dac_bits` without a torque limit to scale them.
    DacWithoutLimit,
    /// Both alternatives of one quantity given (`adc_range_v` and `adc_range_rad`, ...).
    Both(&'static str, &'static str),
    /// `adc_bits` without a range, or a range without bits.
    AdcIncomplete(&'static str),
    /// A requirement stated without what it is judged with.
    Needs(&'static str),
}

impl std::fmt::Display for ElectronicsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Value(e) => e.fmt(f),
            Self::Bits(x) => write!(
                f,
                "must be a whole number of bits in [1, 32], found {}",
                fmt_num(*x)
            ),
            Self::BandOrder { lo, hi } => write!(
                f,
                "the band [{}, {}] Hz must have 0 < lo < hi",
                fmt_num(*lo),
                fmt_num(*hi)
            ),
            Self::BandMissing => f.write_str(
                "missing: a noise source (pickoff_noise_rad_per_rthz or adc_bits) needs the \
                 band [lo, hi] Hz its rate noise is integrated over",
            ),
            Self::BandUnused => {
                f.write_str("given without a noise source (pickoff_noise_rad_per_rthz or adc_bits)")
            }
            Self::BandAboveNyquist { hi_hz, nyquist_hz } => write!(
                f,
                "the upper edge {} Hz is above the sampled loop's Nyquist frequency {} Hz",
                fmt_num(*hi_hz),
                fmt_num(*nyquist_hz)
            ),
            Self::DacWithoutLimit => f.write_str(
                "needs the full scale it spans: torquer_current_limit_a or torque_limit_nm",
            ),
            Self::Both(a, b) => write!(f, "give one of `{a}` and `{b}`, not both"),
            Self::AdcIncomplete(missing) => write!(f, "needs `{missing}` too"),
            Self::Needs(what) => write!(f, "is judged with {what}: state them"),
        }
    }
}

impl std::error::Error for ElectronicsError {}

#[cfg(test)]
mod tests {
    use super::*;

    fn full() -> Electronics {
        Electronics {
            pickoff_noise_rad_per_rthz: Some(1e-7),
            adc: Some(Adc {
                bits: 16,
                range: AdcRange::Volts(5.0),
            }),
            dac_bits: Some(16),
            torque_limit: Some(TorqueLimit::CurrentA(0.1)),
            noise_band_hz: Some([0.1, 100.0]),
        }
    }

    #[test]
    fn rules_name_the_field() {
        let req = Requirements::default();
        assert_eq!(full().check(&req, None), Ok(()));
        let field = |e: Electronics| e.check(&req, None).unwrap_err().0;
        let mut e = full();
        e.pickoff_noise_rad_per_rthz = Some(f64::NAN);
        assert_eq!(field(e), "electronics.pickoff_noise_rad_per_rthz");
        let mut e = full();
        e.noise_band_hz = Some([100.0, 0.1]);
        assert_eq!(field(e), "electronics.noise_band_hz");
        let mut e = full();
        e.noise_band_hz = None;
        assert_eq!(field(e), "electronics.noise_band_hz");
        let mut e = full();
        e.torque_limit = None;
        assert_eq!(field(e), "electronics.dac_bits");
        let s = Sampling {
            rate_hz: 100.0,
            delay_samples: 0,
            discretization: crate::model::lti::Discretization::Tustin,
        };
        let (f, m) = full().check(&req, Some(&s)).unwrap_err();
        assert_eq!(f, "electronics.noise_band_hz");
        assert!(m.to_string().contains("Nyquist frequency 50 Hz"), "{m}");
        assert_eq!(check_bits(-3.0), Err(ElectronicsError::Bits(-3.0)));
        assert_eq!(check_bits(12.5), Err(ElectronicsError::Bits(12.5)));
        assert_eq!(check_bits(12.0), Ok(12));
    }

    #[test]
    fn requirements_need_their_inputs() {
        let mut req = Requirements::default();
        req.set_limit(Requirement::RateNoiseDpsRms, Some(0.01));
        let (f, _) = check_requirements(None, &req).unwrap_err();
        assert_eq!(f, "requirements.rate_noise_dps_rms");
        assert_eq!(full().check(&req, None), Ok(()));
        let mut req = Requirements::default();
        req.set_limit(Requirement::RateRangeDps, Some(100.0));
        let mut e = full();
        e.torque_limit = None;
        e.dac_bits = None;
        assert_eq!(
            e.check(&req, None).unwrap_err().0,
            "requirements.rate_range_dps"
        );
    }
}
