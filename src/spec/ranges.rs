//! Closed ranges [lo, hi] of the physical inputs. Wide on purpose (the catalog gyros of
//! Table 1 sit decades inside every one of them: A 5e-7..1.7e-5 N·m·s², H 1.5e-3..2.8e-2
//! N·m·s, K 0.3..10 N·m/rad, T 6e-4..0.1 s); a value outside is physically absurd, and
//! would drive the model out of the range where its numerics are meaningful.
//!
//! The parser (`crate::format::yaml`) reads every number through these ranges and rules,
//! and `Spec::validate` checks a spec built in code against the same ones, so the two
//! cannot drift.

use crate::spec::Requirement;

/// A plausible range and its unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub lo: f64,
    pub hi: f64,
    pub unit: &'static str,
}

const fn range(lo: f64, hi: f64, unit: &'static str) -> Range {
    Range { lo, hi, unit }
}

/// Equatorial moment of inertia of the rotor A, N·m·s².
pub const INERTIA: Range = range(1e-12, 1.0, "N·m·s²");
/// Angular momentum of the rotor H, N·m·s.
pub const MOMENTUM: Range = range(1e-9, 10.0, "N·m·s");
/// Angle-sensor gain, V/rad.
pub const ANGLE_SENSOR_GAIN: Range = range(1e-9, 1e9, "V/rad");
/// Torquer gain, N·m/A.
pub const TORQUER_GAIN: Range = range(1e-9, 1e9, "N·m/A");
/// Amplifier gain, A/V.
pub const AMPLIFIER_GAIN: Range = range(1e-9, 1e9, "A/V");
/// The gyro's catalog loop gain K_as·K_amp·K_tq, N·m/rad: the default K search bounds
/// (0.1..10 times it) then stay inside [`LOOP_GAIN`].
pub const CATALOG_GAIN: Range = range(1e-8, 1e8, "N·m/rad");
/// Measuring range, °/s.
pub const RATE_RANGE: Range = range(1e-6, 1e6, "°/s");
/// Loop gain K, N·m/rad (design files and search bounds).
pub const LOOP_GAIN: Range = range(1e-9, 1e9, "N·m/rad");
/// Time constants T1, T2, s (design files and search bounds).
pub const TIME_CONSTANT: Range = range(1e-9, 1e3, "s");
/// A time constant that may be 0 (a lead-lag without its zero), s.
pub const TIME_CONSTANT_OR_ZERO: Range = range(0.0, 1e3, "s");
/// The gain factor on a fixed loop's num/den (1: the loop as given).
pub const GAIN_FACTOR: Range = range(1e-9, 1e9, "");

/// The range of parameter `name` of a controller structure.
pub fn controller_param(structure: crate::model::Structure, name: &str) -> Range {
    use crate::model::Structure;
    match (structure, name) {
        (Structure::Fixed, _) => GAIN_FACTOR,
        (_, "K") => LOOP_GAIN,
        (Structure::PiLeadLag, "T3") => TIME_CONSTANT_OR_ZERO,
        _ => TIME_CONSTANT,
    }
}
/// Frequencies of requirements and bands, Hz.
pub const FREQUENCY: Range = range(1e-6, 1e7, "Hz");
/// Lower edges of bands, Hz (0 allowed).
pub const BAND_LOWER_EDGE: Range = range(0.0, 1e7, "Hz");
/// Sample rate of the discrete compensator, Hz.
pub const SAMPLE_RATE: Range = range(1e-6, 1e10, "Hz");
/// Bound on the compensator's high-frequency gain, dB.
pub const COMPENSATOR_GAIN_DB: Range = range(-200.0, 200.0, "dB");
/// The band a settling time is taken to, percent of the final value.
pub const SETTLING_BAND_PCT: Range = range(1e-6, 50.0, "%");
/// Main-channel tolerance of the compensator design, percent.
pub const MAIN_TOLERANCE_PCT: Range = range(1e-6, 100.0, "%");
/// Nonzero coefficients of a design file's compensator C(s), in magnitude.
pub const COEFFICIENT: Range = range(1e-100, 1e100, "");

/// Why a number failed its range or rule; the Display text is the message the parser gives
/// (after the field's name).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ValueError {
    /// NaN or infinite.
    NotFinite(f64),
    /// <= 0 where the range starts above 0.
    NotPositive(f64),
    /// < 0 where the range starts at 0.
    Negative(f64),
    /// Outside the plausible range.
    OutsideRange { range: Range, found: f64 },
    /// At or above an excluded upper end (`[0, cap)`, in `unit`).
    AtOrAboveCap {
        cap: f64,
        unit: &'static str,
        found: f64,
    },
}

impl std::fmt::Display for ValueError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            ValueError::NotFinite(x) => write!(f, "must be a finite number, found {}", fmt_num(x)),
            ValueError::NotPositive(x) => write!(f, "must be > 0, found {}", fmt_num(x)),
            ValueError::Negative(x) => write!(f, "must be >= 0, found {}", fmt_num(x)),
            ValueError::OutsideRange { range, found } => write!(
                f,
                "must be in [{}, {}]{}{} (the plausible range), found {}",
                fmt_num(range.lo),
                fmt_num(range.hi),
                if range.unit.is_empty() { "" } else { " " },
                range.unit,
                fmt_num(found)
            ),
            ValueError::AtOrAboveCap { cap, unit, found } => write!(
                f,
                "must be in [0, {}) {unit}, found {}",
                fmt_num(cap),
                fmt_num(found)
            ),
        }
    }
}

impl std::error::Error for ValueError {}

impl Range {
    /// `x` if finite and in the range (a range with lo > 0 reports a value <= 0 as
    /// [`ValueError::NotPositive`], one with lo = 0 a negative value as
    /// [`ValueError::Negative`]).
    pub fn check(self, x: f64) -> Result<f64, ValueError> {
        check_finite(x)?;
        if self.lo > 0.0 && x <= 0.0 {
            Err(ValueError::NotPositive(x))
        } else if self.lo == 0.0 && x < 0.0 {
            Err(ValueError::Negative(x))
        } else if x < self.lo || x > self.hi {
            Err(ValueError::OutsideRange {
                range: self,
                found: x,
            })
        } else {
            Ok(x)
        }
    }
}

/// `x` if finite.
pub fn check_finite(x: f64) -> Result<f64, ValueError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(ValueError::NotFinite(x))
    }
}

/// `x` if finite and > 0.
pub fn check_positive(x: f64) -> Result<f64, ValueError> {
    check_finite(x)?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(ValueError::NotPositive(x))
    }
}

/// `x` if finite and >= 0.
pub fn check_non_negative(x: f64) -> Result<f64, ValueError> {
    check_finite(x)?;
    if x >= 0.0 {
        Ok(x)
    } else {
        Err(ValueError::Negative(x))
    }
}

/// `x` if finite and in [0, cap).
fn check_below_cap(x: f64, cap: f64, unit: &'static str) -> Result<f64, ValueError> {
    check_non_negative(x)?;
    if x >= cap {
        return Err(ValueError::AtOrAboveCap {
            cap,
            unit,
            found: x,
        });
    }
    Ok(x)
}

/// A parameter tolerance, percent: in [0, 50).
pub fn check_tolerance_pct(x: f64) -> Result<f64, ValueError> {
    check_below_cap(x, 50.0, "percent")
}

/// The limit of a stated requirement: in its row's plausible range
/// ([`super::requirement::Plausible`]).
pub fn check_limit(r: Requirement, x: f64) -> Result<f64, ValueError> {
    r.row().check_limit(x)
}

/// The bounds [lo, hi] that [`check_limit`] accepts for a stated requirement, its unit, and
/// whether hi itself is excluded (the phase margins): what `dtg-synth init` and `--help`
/// print (a unit test holds the two together).
pub fn limit_bounds(r: Requirement) -> (Range, bool) {
    (r.row().range(), r.row().plausible.hi_excluded)
}

/// Numbers in messages: plain where readable, scientific otherwise.
pub fn fmt_num(x: f64) -> String {
    if x.is_nan() {
        "NaN".to_string()
    } else if x.is_infinite() {
        if x > 0.0 { "inf" } else { "-inf" }.to_string()
    } else if x == 0.0 || (x.abs() >= 1e-3 && x.abs() < 1e7) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `limit_bounds` says what `check_limit` does: both ends accepted (hi rejected where
    /// it is excluded), and a step beyond either end rejected.
    #[test]
    fn limit_bounds_agree_with_check_limit() {
        for r in Requirement::STATED {
            let (b, hi_excluded) = limit_bounds(r);
            assert_eq!(b.unit, r.unit(), "{r}");
            assert!(check_limit(r, b.lo).is_ok(), "{r} lo");
            assert!(
                check_limit(r, b.lo - b.lo.abs().max(1.0) * 1e-6).is_err(),
                "{r}"
            );
            assert_eq!(check_limit(r, b.hi).is_err(), hi_excluded, "{r} hi");
            let below_hi = b.hi * (1.0 - 1e-9);
            assert!(check_limit(r, below_hi).is_ok(), "{r} below hi");
            assert!(check_limit(r, b.hi * (1.0 + 1e-6)).is_err(), "{r} above hi");
        }
    }
}
