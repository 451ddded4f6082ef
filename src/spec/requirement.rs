//! The closed set of requirements a spec can state, with what every layer needs to know of
//! each: its key in files, its unit, and whether it is a lower or an upper bound. Parsing,
//! checks, synthesis constraints, report rows and sweep columns all iterate this enum, so
//! a new requirement is a new variant here (plus its check in `verify::checks`).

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
}

/// Spec keys that qualify a requirement rather than bound a metric: where the cross error
/// is taken (`cross_error_at_hz`, `cross_error_band_hz`). Listed after `cross_error_pct`.
pub const CROSS_ERROR_PARAMETER_KEYS: [&str; 2] = ["cross_error_at_hz", "cross_error_band_hz"];

impl Requirement {
    /// The requirements a spec can state, in the order files and tables list them.
    pub const STATED: [Requirement; 14] = [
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
    ];

    /// Key in specs, design files, sweep files, JSON and reports.
    pub const fn key(self) -> &'static str {
        match self {
            Requirement::Stable => "stable",
            Requirement::BandwidthHz => "bandwidth_hz",
            Requirement::GainMarginDb => "gain_margin_db",
            Requirement::PhaseMarginDeg => "phase_margin_deg",
            Requirement::CrossErrorPct => "cross_error_pct",
            Requirement::PeakDb => "peak_db",
            Requirement::OvershootPct => "overshoot_pct",
            Requirement::SimultaneousGainMarginDb => "simultaneous_gain_margin_db",
            Requirement::SimultaneousPhaseMarginDeg => "simultaneous_phase_margin_deg",
            Requirement::DiskMarginDb => "disk_margin_db",
            Requirement::DiskMarginDeg => "disk_margin_deg",
            Requirement::SensitivityPeakDb => "sensitivity_peak_db",
            Requirement::ComplementaryPeakDb => "complementary_peak_db",
            Requirement::MinDamping => "min_damping",
            Requirement::MinDecayRatePerS => "min_decay_rate_per_s",
        }
    }

    /// What the requirement bounds, in words (reports print it with the unit).
    pub fn label(self) -> &'static str {
        match self {
            Requirement::Stable => "max Re of the poles",
            Requirement::BandwidthHz => "bandwidth",
            Requirement::GainMarginDb => "gain margin (loop-at-a-time)",
            Requirement::PhaseMarginDeg => "phase margin (loop-at-a-time)",
            Requirement::CrossErrorPct => "cross error",
            Requirement::PeakDb => "peak of main",
            Requirement::OvershootPct => "step overshoot",
            Requirement::SimultaneousGainMarginDb => "gain margin (simultaneous)",
            Requirement::SimultaneousPhaseMarginDeg => "phase margin (simultaneous)",
            Requirement::DiskMarginDb => "disk margin (balanced), gain",
            Requirement::DiskMarginDeg => "disk margin (balanced), phase",
            Requirement::SensitivityPeakDb => "sensitivity peak σ_max(S)",
            Requirement::ComplementaryPeakDb => "complementary peak σ_max(T)",
            Requirement::MinDamping => "least damping ratio of the poles",
            Requirement::MinDecayRatePerS => "decay rate of the slowest mode",
        }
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
        match self {
            Requirement::Stable | Requirement::MinDecayRatePerS => "1/s",
            Requirement::BandwidthHz => "Hz",
            Requirement::GainMarginDb
            | Requirement::PeakDb
            | Requirement::SimultaneousGainMarginDb
            | Requirement::DiskMarginDb
            | Requirement::SensitivityPeakDb
            | Requirement::ComplementaryPeakDb => "dB",
            Requirement::PhaseMarginDeg
            | Requirement::SimultaneousPhaseMarginDeg
            | Requirement::DiskMarginDeg => "deg",
            Requirement::CrossErrorPct | Requirement::OvershootPct => "%",
            Requirement::MinDamping => "",
        }
    }

    /// Lower or upper bound.
    pub fn kind(self) -> Kind {
        match self {
            Requirement::BandwidthHz
            | Requirement::GainMarginDb
            | Requirement::PhaseMarginDeg
            | Requirement::SimultaneousGainMarginDb
            | Requirement::SimultaneousPhaseMarginDeg
            | Requirement::DiskMarginDb
            | Requirement::DiskMarginDeg
            | Requirement::MinDamping
            | Requirement::MinDecayRatePerS => Kind::Min,
            Requirement::Stable
            | Requirement::CrossErrorPct
            | Requirement::PeakDb
            | Requirement::OvershootPct
            | Requirement::SensitivityPeakDb
            | Requirement::ComplementaryPeakDb => Kind::Max,
        }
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
/// cross-error parameters after `cross_error_pct`.
pub fn requirement_keys() -> Vec<&'static str> {
    let mut v = Vec::new();
    for r in Requirement::STATED {
        v.push(r.key());
        if r == Requirement::CrossErrorPct {
            v.extend(CROSS_ERROR_PARAMETER_KEYS);
        }
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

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
            ]
        );
    }
}
