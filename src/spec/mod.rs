//! What users write: synthesis specs and design files, as validated domain values.
//! Parsing (YAML) lives in `crate::format::yaml` only; this module has no serde_yaml in it.

pub mod ranges;
pub mod requirement;
pub mod sweep;
pub mod template;
pub mod validate;

pub use requirement::{requirement_keys, Kind, Requirement};
pub use validate::SpecError;

use crate::model::{Compensator, Controller, Gyro, LoopParams};

/// Requirements on a closed loop. Every one is optional.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Requirements {
    /// Minimum -3 dB bandwidth of the main channel, Hz.
    pub bandwidth_hz: Option<f64>,
    /// Minimum loop-at-a-time gain margin, dB.
    pub gain_margin_db: Option<f64>,
    /// Minimum loop-at-a-time phase margin, degrees.
    pub phase_margin_deg: Option<f64>,
    /// Maximum cross-channel error at `cross_error_at_hz`, percent of the input rate.
    pub cross_error_pct: Option<f64>,
    /// Frequency of the cross-error requirement, Hz (default 20, as in the paper).
    pub cross_error_at_hz: f64,
    /// Optional band [lo, hi] in Hz over which `cross_error_pct` must hold everywhere
    /// (instead of at the single frequency `cross_error_at_hz`).
    pub cross_error_band_hz: Option<[f64; 2]>,
    /// Maximum main-channel peak, dB.
    pub peak_db: Option<f64>,
    /// Maximum overshoot of the main-channel step response, percent.
    pub overshoot_pct: Option<f64>,
    /// Minimum simultaneous gain margin (both channels at once, complex loop), dB.
    pub simultaneous_gain_margin_db: Option<f64>,
    /// Minimum simultaneous phase margin (both channels at once, complex loop), degrees.
    pub simultaneous_phase_margin_deg: Option<f64>,
    /// Minimum balanced disk margin of the 2×2 loop as a gain margin, dB.
    pub disk_margin_db: Option<f64>,
    /// Minimum balanced disk margin of the 2×2 loop as a phase margin, degrees.
    pub disk_margin_deg: Option<f64>,
    /// Maximum peak of σ_max of the 2×2 output sensitivity, dB.
    pub sensitivity_peak_db: Option<f64>,
    /// Maximum peak of σ_max of the 2×2 complementary sensitivity, dB.
    pub complementary_peak_db: Option<f64>,
    /// Minimum damping ratio of the closed-loop poles.
    pub min_damping: Option<f64>,
    /// Minimum decay rate −max Re p of the closed-loop poles, 1/s.
    pub min_decay_rate_per_s: Option<f64>,
}

pub const DEFAULT_CROSS_ERROR_AT_HZ: f64 = 20.0;

impl Requirements {
    /// The limit this spec states for `r` (None: not required; `Stable` is always 0).
    pub fn limit(&self, r: Requirement) -> Option<f64> {
        match r {
            Requirement::Stable => Some(0.0),
            Requirement::BandwidthHz => self.bandwidth_hz,
            Requirement::GainMarginDb => self.gain_margin_db,
            Requirement::PhaseMarginDeg => self.phase_margin_deg,
            Requirement::CrossErrorPct => self.cross_error_pct,
            Requirement::PeakDb => self.peak_db,
            Requirement::OvershootPct => self.overshoot_pct,
            Requirement::SimultaneousGainMarginDb => self.simultaneous_gain_margin_db,
            Requirement::SimultaneousPhaseMarginDeg => self.simultaneous_phase_margin_deg,
            Requirement::DiskMarginDb => self.disk_margin_db,
            Requirement::DiskMarginDeg => self.disk_margin_deg,
            Requirement::SensitivityPeakDb => self.sensitivity_peak_db,
            Requirement::ComplementaryPeakDb => self.complementary_peak_db,
            Requirement::MinDamping => self.min_damping,
            Requirement::MinDecayRatePerS => self.min_decay_rate_per_s,
        }
    }

    /// Set the limit of `r` (None: not required; `Stable` has no limit to set).
    pub fn set_limit(&mut self, r: Requirement, limit: Option<f64>) {
        let slot = match r {
            Requirement::Stable => return,
            Requirement::BandwidthHz => &mut self.bandwidth_hz,
            Requirement::GainMarginDb => &mut self.gain_margin_db,
            Requirement::PhaseMarginDeg => &mut self.phase_margin_deg,
            Requirement::CrossErrorPct => &mut self.cross_error_pct,
            Requirement::PeakDb => &mut self.peak_db,
            Requirement::OvershootPct => &mut self.overshoot_pct,
            Requirement::SimultaneousGainMarginDb => &mut self.simultaneous_gain_margin_db,
            Requirement::SimultaneousPhaseMarginDeg => &mut self.simultaneous_phase_margin_deg,
            Requirement::DiskMarginDb => &mut self.disk_margin_db,
            Requirement::DiskMarginDeg => &mut self.disk_margin_deg,
            Requirement::SensitivityPeakDb => &mut self.sensitivity_peak_db,
            Requirement::ComplementaryPeakDb => &mut self.complementary_peak_db,
            Requirement::MinDamping => &mut self.min_damping,
            Requirement::MinDecayRatePerS => &mut self.min_decay_rate_per_s,
        };
        *slot = limit;
    }
}

impl Default for Requirements {
    /// No requirement; the cross-error frequency at its default, 20 Hz.
    fn default() -> Self {
        Self {
            bandwidth_hz: None,
            gain_margin_db: None,
            phase_margin_deg: None,
            cross_error_pct: None,
            cross_error_at_hz: DEFAULT_CROSS_ERROR_AT_HZ,
            cross_error_band_hz: None,
            peak_db: None,
            overshoot_pct: None,
            simultaneous_gain_margin_db: None,
            simultaneous_phase_margin_deg: None,
            disk_margin_db: None,
            disk_margin_deg: None,
            sensitivity_peak_db: None,
            complementary_peak_db: None,
            min_damping: None,
            min_decay_rate_per_s: None,
        }
    }
}

/// Search bounds [min, max] for the loop parameters.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SearchBounds {
    #[serde(rename = "K")]
    pub k: [f64; 2],
    #[serde(rename = "T1")]
    pub t1: [f64; 2],
    #[serde(rename = "T2")]
    pub t2: [f64; 2],
}

impl SearchBounds {
    /// Defaults: K within [0.1, 10] times the gyro's catalog gain K_as·K_amp·K_tq,
    /// T1 in [5e-4, 0.3] s, T2 in [3e-5, 5e-3] s (covers every Table 1 loop by a decade).
    pub fn default_for(gyro: &Gyro) -> Self {
        let k = gyro.catalog_gain();
        Self {
            k: [0.1 * k, 10.0 * k],
            t1: [5e-4, 0.3],
            t2: [3e-5, 5e-3],
        }
    }
}

/// What the synthesis optimizes among the designs that meet the requirements.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Objective {
    /// Minimize the cross-channel error at `cross_error_at_hz` (or the worst over the band).
    MinCrossError,
    /// Maximize the loop-at-a-time phase margin.
    MaxPhaseMargin,
    /// Minimize the loop gain K: the least aggressive loop (lowest noise, torquer current).
    MinGain,
}

impl Objective {
    /// Every objective, in the order messages list them.
    pub const ALL: [Objective; 3] = [
        Objective::MinCrossError,
        Objective::MaxPhaseMargin,
        Objective::MinGain,
    ];

    /// The objective of a spec that names none.
    pub const DEFAULT: Objective = Objective::MinCrossError;

    pub fn name(&self) -> &'static str {
        match self {
            Objective::MinCrossError => "min_cross_error",
            Objective::MaxPhaseMargin => "max_phase_margin",
            Objective::MinGain => "min_gain",
        }
    }
}

/// Spec key `compensator:` (issue 4): a decoupling compensator to design.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CompensatorSpec {
    /// Order of C(s) (numerator and denominator degree), 1..=4.
    pub order: usize,
    /// Band [lo, hi] in Hz over which the compensated cross error is minimized.
    pub band_hz: [f64; 2],
    /// Bound on |C(jw)| at high frequency (noise), dB.
    pub max_gain_db: f64,
    /// Allowed deviation of the compensated main channel from the uncompensated one in the
    /// band, percent.
    pub main_tolerance_pct: f64,
    /// Sample rate of the discrete (Tustin) form written for firmware, Hz.
    pub sample_rate_hz: Option<f64>,
}

impl CompensatorSpec {
    /// Defaults of the keys a `compensator:` mapping leaves out (the band's upper edge
    /// defaults to the requirements' `cross_error_at_hz`).
    pub const DEFAULT_ORDER: usize = 2;
    pub const DEFAULT_BAND_LO_HZ: f64 = 0.1;
    pub const DEFAULT_MAX_GAIN_DB: f64 = 20.0;
    pub const DEFAULT_MAIN_TOLERANCE_PCT: f64 = 1.0;
}

/// Spec key `tolerances:` (issue 4): relative parameter spread, percent (each >= 0).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Tolerances {
    #[serde(rename = "A_pct")]
    pub a_pct: f64,
    #[serde(rename = "H_pct")]
    pub h_pct: f64,
    #[serde(rename = "K_pct")]
    pub k_pct: f64,
}

/// A synthesis spec (`specs/*.yaml`).
#[derive(Debug, Clone, PartialEq)]
pub struct Spec {
    pub name: String,
    pub gyro: Gyro,
    pub requirements: Requirements,
    pub search: SearchBounds,
    pub objective: Objective,
    pub compensator: Option<CompensatorSpec>,
    pub tolerances: Option<Tolerances>,
}

/// A design file: a gyro, its loop, an optional compensator and optional requirements.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignFile {
    pub name: String,
    pub gyro: Gyro,
    pub controller: Controller,
    pub compensator: Option<Compensator>,
    pub requirements: Option<Requirements>,
}

impl DesignFile {
    /// The paper's loop K, T1, T2 of the design: what bench records carry and what the
    /// unit, bench and calibration models close each channel with.
    pub fn paper_loop(&self) -> Result<LoopParams, NotPaperLoop> {
        self.controller.as_pi_double_lag().ok_or(NotPaperLoop {
            design: self.name.clone(),
            structure: self.controller.structure().name(),
        })
    }
}

/// A design whose controller is not the paper's `pi_double_lag`, given to a command that
/// needs K, T1, T2.
#[derive(Debug, Clone, PartialEq)]
pub struct NotPaperLoop {
    pub design: String,
    pub structure: &'static str,
}

impl std::fmt::Display for NotPaperLoop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "design `{}`: its controller is `{}`; bench records, unit verification and \
             calibration take the paper's loop K, T1, T2 (`pi_double_lag`) in this version",
            self.design, self.structure
        )
    }
}

impl std::error::Error for NotPaperLoop {}

/// An input error: which file, which field, which line (1-based) where known, and what.
#[derive(Debug, Clone, PartialEq)]
pub struct InputError {
    pub file: String,
    pub field: Option<String>,
    pub line: Option<usize>,
    pub message: String,
}

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(l) = self.line {
            write!(f, ":{l}")?;
        }
        write!(f, ": ")?;
        if let Some(field) = &self.field {
            write!(f, "field `{field}`: ")?;
        }
        write!(f, "{}", crate::util::fmt::bounded(&self.message))
    }
}

impl std::error::Error for InputError {}

/// Cross-error frequencies the report gives: 20 Hz and the requirement's.
pub fn cross_report_freqs(req: &Requirements) -> Vec<f64> {
    let mut v = vec![DEFAULT_CROSS_ERROR_AT_HZ];
    if req.cross_error_at_hz != DEFAULT_CROSS_ERROR_AT_HZ {
        v.push(req.cross_error_at_hz);
    }
    v
}
