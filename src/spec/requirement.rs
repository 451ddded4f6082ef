//! The closed set of requirements a spec can state, one row each in [`ROWS`]: its key in
//! files, its unit, whether it is a lower or an upper bound, its report label, and how the
//! optimizer grids it. Parsing, checks, synthesis constraints, report rows and sweep
//! columns all iterate the rows, so a new requirement is a new variant and row here, its
//! limit in `spec::Requirements`, its check in `verify::checks` and its gridded figure in
//! the synthesis evaluator (docs/development.md, "A new requirement").

use super::ranges::{Range, ValueError};
use serde::Serialize;

/// Whether a requirement is a lower (`Min`) or an upper (`Max`) bound.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    Min,
    Max,
}

impl Kind {
    pub fn as_str(&self) -> &'static str {
        match self {
            Kind::Min => "min",
            Kind::Max => "max",
        }
    }
}

/// One requirement. `Stable` is implicit (always checked, never written in a spec); the
/// others are the keys of `requirements:` in specs, design files and sweep files.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Requirement {
    /// Every closed-loop pole in the open left half-plane; value: max Re p, 1/s.
    Stable,
    /// Minimum -3 dB bandwidth of the main channel, Hz.
    BandwidthHz,
    /// Minimum loop-at-a-time gain margin, dB.
    GainMarginDb,
    /// Minimum loop-at-a-time phase margin, degrees.
    PhaseMarginDeg,
    /// Maximum cross-channel error, percent of the input rate (at a frequency or over a band).
    CrossErrorPct,
    /// Maximum main-channel peak, dB.
    PeakDb,
    /// Maximum overshoot of the main-channel step response, percent.
    OvershootPct,
    /// Minimum simultaneous gain margin (the same gain change in both channels), dB.
    SimultaneousGainMarginDb,
    /// Minimum simultaneous phase margin (the same phase change in both channels), degrees.
    SimultaneousPhaseMarginDeg,
    /// Minimum balanced disk margin of the 2×2 loop, as a gain margin, dB.
    DiskMarginDb,
    /// Minimum balanced disk margin of the 2×2 loop, as a phase margin, degrees.
    DiskMarginDeg,
    /// Maximum peak of σ_max of the 2×2 output sensitivity (I + L)⁻¹, dB.
    SensitivityPeakDb,
    /// Maximum peak of σ_max of the 2×2 complementary sensitivity L (I + L)⁻¹, dB.
    ComplementaryPeakDb,
    /// Minimum damping ratio over the closed-loop poles.
    MinDamping,
    /// Minimum decay rate −max Re p of the closed-loop poles, 1/s.
    MinDecayRatePerS,
    /// Maximum settling time of the main-channel step to ±`settling_band_pct` % of its final
    /// value (the last exit from the band), s.
    SettlingTimeS,
    /// Maximum rms rate noise at the output over `electronics.noise_band_hz`, °/s.
    RateNoiseDpsRms,
    /// Minimum largest measurable rate, the torque limit over H, °/s.
    RateRangeDps,
}

/// How the optimizer grids a requirement: its constraint g >= 0 from the gridded figure x
/// of a candidate, the limit v, the tightening t learnt from the verifier's misses and the
/// settings' absolute back-off b, per unit `Row::scale` (about one unit per meaningful
/// miss, so that one weight fits all in the merit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Gridded {
    /// (min(x, v + cap) − v − b − t)/scale: a margin past `cap` above its limit is no
    /// better than enough (an infinite margin must not dominate).
    LowerCapped { cap: f64 },
    /// (x − v − back_off − t)/scale, with its own back-off.
    Lower { back_off: f64 },
    /// ln(x/(v (factor + t)))/scale: a ratio above its limit.
    LowerRatio { factor: f64 },
    /// (v − b − t − x)/scale.
    Upper,
    /// ln(v (factor − t)/x)/scale: a ratio below its limit.
    UpperRatio { factor: f64 },
    /// No gridded constraint (stability is the merit's own test).
    None,
}

impl Gridded {
    /// The same constraint with no back-off of its own: at the limit itself.
    pub fn without_back_off(self) -> Self {
        match self {
            Gridded::Lower { .. } => Gridded::Lower { back_off: 0.0 },
            Gridded::LowerRatio { .. } => Gridded::LowerRatio { factor: 1.0 },
            Gridded::UpperRatio { .. } => Gridded::UpperRatio { factor: 1.0 },
            g => g,
        }
    }

    /// The normalized constraint g of figure x against limit v (see the variants).
    pub fn constraint(self, x: f64, v: f64, t: f64, back_off: f64, scale: f64) -> Option<f64> {
        Some(match self {
            Gridded::LowerCapped { cap } => (x.min(v + cap) - v - back_off - t) / scale,
            Gridded::Lower { back_off } => (x - v - back_off - t) / scale,
            Gridded::LowerRatio { factor } => {
                (x.max(f64::MIN_POSITIVE) / (v * (factor + t))).ln() / scale
            }
            Gridded::Upper => (v - back_off - t - x) / scale,
            Gridded::UpperRatio { factor } => (v * (factor - t) / x).ln() / scale,
            Gridded::None => return None,
        })
    }
}

/// A requirement's row: everything every layer needs to know of it. The metric that
/// measures it is `verify::checks`' check of it, its gridded figure the synthesis
/// evaluator's `Fast::figure`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Row {
    pub requirement: Requirement,
    /// Key in specs, design files, sweep files, JSON and reports.
    pub key: &'static str,
    /// Unit of the limit and of the metric ("" for the damping ratio).
    pub unit: &'static str,
    pub kind: Kind,
    /// What it bounds, in words (reports print it with the unit).
    pub label: &'static str,
    pub gridded: Gridded,
    /// Figure units (or ln of the ratio) per unit of the gridded constraint.
    pub scale: f64,
    /// The limits a spec may state (in the row's unit).
    pub plausible: Plausible,
}

/// The limits a spec may state for a requirement: a plausible range, its upper end
/// excluded for the phase margins ([0, 180) and the disk phase margin's [0, 90)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plausible {
    pub lo: f64,
    pub hi: f64,
    pub hi_excluded: bool,
}

impl Plausible {
    const fn closed(lo: f64, hi: f64) -> Self {
        Self {
            lo,
            hi,
            hi_excluded: false,
        }
    }

    const fn below(hi: f64) -> Self {
        Self {
            lo: 0.0,
            hi,
            hi_excluded: true,
        }
    }
}

impl Row {
    /// The plausible range of the limit, in the row's unit.
    pub fn range(&self) -> Range {
        Range {
            lo: self.plausible.lo,
            hi: self.plausible.hi,
            unit: self.unit,
        }
    }

    /// `x` if it is a limit a spec may state ([`Plausible`]).
    pub fn check_limit(&self, x: f64) -> Result<f64, ValueError> {
        if !x.is_finite() {
            return Err(ValueError::NotFinite(x));
        }
        if self.plausible.hi_excluded {
            if x < 0.0 {
                return Err(ValueError::Negative(x));
            }
            if x >= self.plausible.hi {
                return Err(ValueError::AtOrAboveCap {
                    cap: self.plausible.hi,
                    unit: self.unit,
                    found: x,
                });
            }
            return Ok(x);
        }
        self.range().check(x)
    }
}

/// Gain and phase margins count up to this much above their limits (dB, degrees).
const GAIN_CAP_DB: f64 = 30.0;
const PHASE_CAP_DEG: f64 = 90.0;

#[allow(clippy::too_many_arguments)] // one argument per column of the table
const fn row(
    requirement: Requirement,
    key: &'static str,
    unit: &'static str,
    kind: Kind,
    label: &'static str,
    gridded: Gridded,
    scale: f64,
    plausible: Plausible,
) -> Row {
    Row {
        requirement,
        key,
        unit,
        kind,
        label,
        gridded,
        scale,
        plausible,
    }
}

/// The requirements, one row each, in the order of [`Requirement`]: key, unit, kind,
/// report label, gridded constraint, scale, plausible limits. The plausible ranges are
/// wide on purpose: a limit outside one is absurd (a bandwidth of 1e8 Hz, a gain margin of
/// 300 dB), not merely hard.
#[rustfmt::skip]
pub const ROWS: [Row; 18] = {
    use Gridded::*;
    use Kind::{Max, Min};
    use Requirement as R;
    const GM: Gridded = LowerCapped { cap: GAIN_CAP_DB };
    const PM: Gridded = LowerCapped { cap: PHASE_CAP_DEG };
    const ANY: Plausible = Plausible::closed(f64::NEG_INFINITY, f64::INFINITY);
    const HZ: Plausible = Plausible::closed(1e-6, 1e7);
    const DB: Plausible = Plausible::closed(0.0, 200.0);
    const DEG: Plausible = Plausible::below(180.0);
    const PCT: Plausible = Plausible::closed(0.0, 1e4);
    [
        row(R::Stable, "stable", "1/s", Max, "max Re of the poles", None, 1.0, ANY),
        row(R::BandwidthHz, "bandwidth_hz", "Hz", Min, "bandwidth", LowerRatio { factor: 1.0005 }, 0.1, HZ),
        row(R::GainMarginDb, "gain_margin_db", "dB", Min, "gain margin (loop-at-a-time)", GM, 3.0, DB),
        row(R::PhaseMarginDeg, "phase_margin_deg", "deg", Min, "phase margin (loop-at-a-time)", PM, 10.0, DEG),
        row(R::CrossErrorPct, "cross_error_pct", "%", Max, "cross error", UpperRatio { factor: 0.9995 }, 0.1, Plausible::closed(1e-9, 1e4)),
        row(R::PeakDb, "peak_db", "dB", Max, "peak of main", Upper, 1.0, DB),
        row(R::OvershootPct, "overshoot_pct", "%", Max, "step overshoot", Upper, 5.0, PCT),
        row(R::SimultaneousGainMarginDb, "simultaneous_gain_margin_db", "dB", Min, "gain margin (simultaneous)", GM, 3.0, DB),
        row(R::SimultaneousPhaseMarginDeg, "simultaneous_phase_margin_deg", "deg", Min, "phase margin (simultaneous)", PM, 10.0, DEG),
        row(R::DiskMarginDb, "disk_margin_db", "dB", Min, "disk margin (balanced), gain", GM, 3.0, DB),
        // 2 atan(α/2) < 90° for every α a loop with a finite sensitivity peak can have.
        row(R::DiskMarginDeg, "disk_margin_deg", "deg", Min, "disk margin (balanced), phase", PM, 10.0, Plausible::below(90.0)),
        row(R::SensitivityPeakDb, "sensitivity_peak_db", "dB", Max, "sensitivity peak σ_max(S)", Upper, 1.0, DB),
        row(R::ComplementaryPeakDb, "complementary_peak_db", "dB", Max, "complementary peak σ_max(T)", Upper, 1.0, DB),
        row(R::MinDamping, "min_damping", "", Min, "least damping ratio of the poles", Lower { back_off: 0.002 }, 0.05, Plausible::closed(0.0, 1.0)),
        row(R::MinDecayRatePerS, "min_decay_rate_per_s", "1/s", Min, "decay rate of the slowest mode", LowerRatio { factor: 1.0005 }, 0.1, Plausible::closed(0.0, 1e9)),
        row(R::SettlingTimeS, "settling_time_s", "s", Max, "settling time of the step", UpperRatio { factor: 0.9995 }, 0.1, Plausible::closed(1e-6, 1e4)),
        // Verified only: the optimizer grids no noise integral, and the range does not
        // depend on the controller.
        row(R::RateNoiseDpsRms, "rate_noise_dps_rms", "°/s", Max, "rms rate noise over the noise band", None, 1.0, Plausible::closed(1e-12, 1e6)),
        row(R::RateRangeDps, "rate_range_dps", "°/s", Min, "largest measurable rate (torque limit / H)", None, 1.0, Plausible::closed(1e-6, 1e7)),
    ]
};

/// Spec keys that qualify a requirement rather than bound a metric: where the cross error
/// is taken (`cross_error_at_hz`, `cross_error_band_hz`). Listed after `cross_error_pct`.
pub const CROSS_ERROR_PARAMETER_KEYS: [&str; 2] = ["cross_error_at_hz", "cross_error_band_hz"];

/// The spec key that qualifies `settling_time_s`: the band it settles to, percent of the
/// final value (default [`super::DEFAULT_SETTLING_BAND_PCT`]). Listed after it.
pub const SETTLING_PARAMETER_KEY: &str = "settling_band_pct";

impl Requirement {
    /// The requirements a spec can state, in the order files and tables list them.
    pub const STATED: [Requirement; 17] = [
        Requirement::BandwidthHz,
        Requirement::GainMarginDb,
        Requirement::PhaseMarginDeg,
        Requirement::CrossErrorPct,
        Requirement::PeakDb,
        Requirement::OvershootPct,
        Requirement::SimultaneousGainMarginDb,
        Requirement::SimultaneousPhaseMarginDeg,
        Requirement::DiskMarginDb,
        Requirement::DiskMarginDeg,
        Requirement::SensitivityPeakDb,
        Requirement::ComplementaryPeakDb,
        Requirement::MinDamping,
        Requirement::MinDecayRatePerS,
        Requirement::SettlingTimeS,
        Requirement::RateNoiseDpsRms,
        Requirement::RateRangeDps,
    ];

    /// Its row of [`ROWS`].
    pub fn row(self) -> &'static Row {
        &ROWS[self as usize]
    }

    /// Key in specs, design files, sweep files, JSON and reports.
    pub const fn key(self) -> &'static str {
        ROWS[self as usize].key
    }

    /// What the requirement bounds, in words (reports print it with the unit).
    pub fn label(self) -> &'static str {
        self.row().label
    }

    /// The label with the unit, e.g. "bandwidth, Hz" (no unit: the label alone).
    pub fn label_with_unit(self) -> String {
        match self.unit() {
            "" => self.label().to_string(),
            u => format!("{}, {u}", self.label()),
        }
    }

    /// Same as [`Requirement::key`].
    pub fn as_str(self) -> &'static str {
        self.key()
    }

    /// Unit of the limit and of the metric, as reports print it ("" for the damping ratio).
    pub fn unit(self) -> &'static str {
        self.row().unit
    }

    /// Lower or upper bound.
    pub fn kind(self) -> Kind {
        self.row().kind
    }

    /// The requirement of a spec key, if the key names one.
    pub fn from_key(key: &str) -> Option<Requirement> {
        std::iter::once(Requirement::Stable)
            .chain(Requirement::STATED)
            .find(|r| r.key() == key)
    }
}

impl std::fmt::Display for Requirement {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.pad(self.key())
    }
}

/// Every key of a `requirements:` mapping, in file order: the stated requirements with the
/// cross-error parameters after `cross_error_pct` and the settling band after
/// `settling_time_s`.
pub fn requirement_keys() -> Vec<&'static str> {
    let mut v = Vec::new();
    for r in Requirement::STATED {
        v.push(r.key());
        if r == Requirement::CrossErrorPct {
            v.extend(CROSS_ERROR_PARAMETER_KEYS);
        }
        if r == Requirement::SettlingTimeS {
            v.push(SETTLING_PARAMETER_KEY);
        }
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_in_the_order_of_the_enum() {
        for (i, row) in ROWS.iter().enumerate() {
            assert_eq!(row.requirement as usize, i, "{}", row.key);
        }
        assert_eq!(Requirement::STATED.len() + 1, ROWS.len());
    }

    #[test]
    fn keys_round_trip_and_serialize_as_keys() {
        for r in std::iter::once(Requirement::Stable).chain(Requirement::STATED) {
            assert_eq!(Requirement::from_key(r.key()), Some(r));
            assert_eq!(serde_json::to_value(r).unwrap(), r.key());
            assert_eq!(r.to_string(), r.key());
        }
        assert_eq!(Requirement::from_key("cross_error_at_hz"), None);
    }

    #[test]
    fn file_order_of_keys() {
        assert_eq!(
            requirement_keys(),
            [
                "bandwidth_hz",
                "gain_margin_db",
                "phase_margin_deg",
                "cross_error_pct",
                "cross_error_at_hz",
                "cross_error_band_hz",
                "peak_db",
                "overshoot_pct",
                "simultaneous_gain_margin_db",
                "simultaneous_phase_margin_deg",
                "disk_margin_db",
                "disk_margin_deg",
                "sensitivity_peak_db",
                "complementary_peak_db",
                "min_damping",
                "min_decay_rate_per_s",
                "settling_time_s",
                "settling_band_pct",
                "rate_noise_dps_rms",
                "rate_range_dps",
            ]
        );
    }
}
