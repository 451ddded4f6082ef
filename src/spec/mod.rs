//! What users write: synthesis specs and design files, as validated domain values.
//! Parsing (YAML) lives in `crate::format::yaml` only; this module has no serde_yaml in it.

pub mod electronics;
pub mod ranges;
pub mod requirement;
pub mod sampling;
pub mod sweep;
pub mod template;
pub mod validate;

pub use requirement::{requirement_keys, Kind, Requirement};
pub use validate::SpecError;

use crate::model::controller::FixedLoop;
use crate::model::{Compensator, Controller, Gyro, LoopParams, Structure};

/// Requirements on a closed loop: a limit per stated requirement (every one optional, in
/// the order of `Requirement::STATED`), and where the cross error is taken.
#[derive(Debug, Clone, PartialEq)]
pub struct Requirements {
    limits: [Option<f64>; Requirement::STATED.len()],
    /// Frequency of the cross-error requirement, Hz (default 20, as in the paper).
    pub cross_error_at_hz: f64,
    /// Optional band [lo, hi] in Hz over which `cross_error_pct` must hold everywhere
    /// (instead of at the single frequency `cross_error_at_hz`).
    pub cross_error_band_hz: Option<[f64; 2]>,
    /// The band `settling_time_s` settles to, percent of the final value (default 2).
    pub settling_band_pct: f64,
    /// The electronics `rate_noise_dps_rms` and `rate_range_dps` are judged with: the
    /// file's `electronics:` (the parser puts it here; None: not stated).
    pub electronics: Option<electronics::Electronics>,
}

pub const DEFAULT_CROSS_ERROR_AT_HZ: f64 = 20.0;
pub const DEFAULT_SETTLING_BAND_PCT: f64 = 2.0;

impl Requirements {
    /// The limit this spec states for `r` (None: not required; `Stable` is always 0).
    pub fn limit(&self, r: Requirement) -> Option<f64> {
        match r {
            Requirement::Stable => Some(0.0),
            _ => self.limits[r as usize - 1],
        }
    }

    /// Set the limit of `r` (None: not required; `Stable` has no limit to set).
    pub fn set_limit(&mut self, r: Requirement, limit: Option<f64>) {
        if r != Requirement::Stable {
            self.limits[r as usize - 1] = limit;
        }
    }

    /// These requirements judged with `electronics` (a file's `electronics:`).
    pub fn with_electronics(mut self, electronics: Option<electronics::Electronics>) -> Self {
        self.electronics = electronics;
        self
    }

    /// The stated requirements with their limits, in the order of `Requirement::STATED`.
    pub fn stated(&self) -> impl Iterator<Item = (Requirement, f64)> + '_ {
        Requirement::STATED
            .into_iter()
            .filter_map(|r| self.limit(r).map(|v| (r, v)))
    }
}

impl serde::Serialize for Requirements {
    /// The stated limits by key, then the cross-error frequency and band.
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(None)?;
        for r in Requirement::STATED {
            m.serialize_entry(r.key(), &self.limit(r))?;
            if r == Requirement::CrossErrorPct {
                m.serialize_entry("cross_error_at_hz", &self.cross_error_at_hz)?;
                m.serialize_entry("cross_error_band_hz", &self.cross_error_band_hz)?;
            }
            if r == Requirement::SettlingTimeS {
                m.serialize_entry(requirement::SETTLING_PARAMETER_KEY, &self.settling_band_pct)?;
            }
        }
        m.end()
    }
}

impl Default for Requirements {
    /// No requirement; the cross-error frequency at its default, 20 Hz.
    fn default() -> Self {
        Self {
            limits: [None; Requirement::STATED.len()],
            cross_error_at_hz: DEFAULT_CROSS_ERROR_AT_HZ,
            cross_error_band_hz: None,
            settling_band_pct: DEFAULT_SETTLING_BAND_PCT,
            electronics: None,
        }
    }
}

/// Search bounds [min, max] of the controller's parameters (those of its structure; the
/// others keep their defaults and are not read).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SearchBounds {
    /// The loop gain, N·m/rad (for `fixed`: the factor on its num/den, 1).
    #[serde(rename = "K")]
    pub k: [f64; 2],
    #[serde(rename = "T1")]
    pub t1: [f64; 2],
    #[serde(rename = "T2")]
    pub t2: [f64; 2],
    /// `pi_lead_lag`'s zero time constant, s (0: no zero).
    #[serde(rename = "T3")]
    pub t3: [f64; 2],
    /// `pi_lead_lag`'s pole time constant, s.
    #[serde(rename = "T4")]
    pub t4: [f64; 2],
}

impl SearchBounds {
    /// The defaults of the paper's loop (`Param::default_search`): K within [0.1, 10]
    /// times the gyro's catalog gain, T1 in [5e-4, 0.3] s, T2 in [3e-5, 5e-3] s; the
    /// lead-lag's T3 in [0, 5e-3] s and T4 as T2.
    pub fn default_for(gyro: &Gyro) -> Self {
        Self::default_for_structure(gyro, Structure::PiDoubleLag)
    }

    /// The defaults of a structure's parameters (`Param::default_search`); the others
    /// as the paper's and the lead-lag's.
    pub fn default_for_structure(gyro: &Gyro, structure: Structure) -> Self {
        let mut b = Self {
            k: [0.0; 2],
            t1: [0.0; 2],
            t2: [0.0; 2],
            t3: [0.0; 2],
            t4: [0.0; 2],
        };
        for s in [Structure::PiLeadLag, structure] {
            for p in s.params() {
                let scale = if p.per_catalog_gain {
                    gyro.catalog_gain()
                } else {
                    1.0
                };
                *b.range_mut(p.name).expect("a structure's parameter") =
                    p.default_search.map(|x| x * scale);
            }
        }
        b
    }

    /// The bounds of the parameter `name` (`K`, `T1`, ...).
    pub fn range(&self, name: &str) -> Option<[f64; 2]> {
        match name {
            "K" => Some(self.k),
            "T1" => Some(self.t1),
            "T2" => Some(self.t2),
            "T3" => Some(self.t3),
            "T4" => Some(self.t4),
            _ => None,
        }
    }

    /// ln of the bounds of the parameter `name` (a bound of 0 is -inf).
    pub fn ln_range(&self, name: &str) -> [f64; 2] {
        self.range(name)
            .expect("a parameter of a structure")
            .map(f64::ln)
    }

    /// The slot of the parameter `name`.
    pub fn range_mut(&mut self, name: &str) -> Option<&mut [f64; 2]> {
        match name {
            "K" => Some(&mut self.k),
            "T1" => Some(&mut self.t1),
            "T2" => Some(&mut self.t2),
            "T3" => Some(&mut self.t3),
            "T4" => Some(&mut self.t4),
            _ => None,
        }
    }
}

/// What a spec's `controller:` asks the synthesis to search: a structure, and for `fixed`
/// the loop whose gain factor K is searched.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum SearchedController {
    #[default]
    PiDoubleLag,
    PiLeadLag,
    Fixed(FixedLoop),
}

impl SearchedController {
    pub fn structure(&self) -> Structure {
        match self {
            SearchedController::PiDoubleLag => Structure::PiDoubleLag,
            SearchedController::PiLeadLag => Structure::PiLeadLag,
            SearchedController::Fixed(_) => Structure::Fixed,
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

/// Spec key `compensator:`, a decoupling compensator to design.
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

/// Spec key `tolerances:`, the relative parameter spread, percent (each >= 0).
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
    /// The structure searched (`controller:`; default `pi_double_lag`).
    pub controller: SearchedController,
    pub requirements: Requirements,
    pub search: SearchBounds,
    pub objective: Objective,
    pub compensator: Option<CompensatorSpec>,
    pub tolerances: Option<Tolerances>,
    /// The loop runs sampled (`sampling:`); None: analog.
    pub sampling: Option<sampling::Sampling>,
    /// Pickoff noise, converters and torquer limit (`electronics:`); None: not stated.
    pub electronics: Option<electronics::Electronics>,
}

/// A design file: a gyro, its loop, an optional compensator and optional requirements.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignFile {
    pub name: String,
    pub gyro: Gyro,
    /// The loop's controller; with `sampling: {discretization: direct}`, C(z) itself as
    /// `controller_z:` gives it ([`Controller::Discrete`]).
    pub controller: Controller,
    pub compensator: Option<Compensator>,
    pub requirements: Option<Requirements>,
    /// The loop runs sampled (`sampling:`): judged as a sampled loop; None: analog.
    pub sampling: Option<sampling::Sampling>,
    /// Pickoff noise, converters and torquer limit (`electronics:`); None: not stated.
    pub electronics: Option<electronics::Electronics>,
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

/// The band cross error of `req` on the loop sampled as `s` is taken on the unit circle:
/// the band's top (`requirements.cross_error_band_hz`) must lie below Nyquist.
pub fn check_band_below_nyquist(
    req: &Requirements,
    s: &sampling::Sampling,
) -> Result<(), sampling::SamplingError> {
    match req.cross_error_band_hz {
        Some([_, top]) if top >= s.nyquist_hz() => Err(sampling::SamplingError::NyquistBelow {
            rate_hz: s.rate_hz,
            what: "the top of the cross-error band (requirements.cross_error_band_hz)",
            freq_hz: top,
        }),
        _ => Ok(()),
    }
}

/// Cross-error frequencies the report gives: 20 Hz and the requirement's.
pub fn cross_report_freqs(req: &Requirements) -> Vec<f64> {
    let mut v = vec![DEFAULT_CROSS_ERROR_AT_HZ];
    if req.cross_error_at_hz != DEFAULT_CROSS_ERROR_AT_HZ {
        v.push(req.cross_error_at_hz);
    }
    v
}
