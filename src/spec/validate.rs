//! Checks of a spec built in code against the plausible ranges and the cross-field rules
//! (`crate::spec::ranges`). The YAML parser applies the same rules field by field (with file
//! and line) and calls these checks on what it built, so a spec from a file and one from
//! code obey one set of rules.

use super::ranges::{self, check_limit, check_tolerance_pct, fmt_num, Range, ValueError};
use super::DEFAULT_CROSS_ERROR_AT_HZ;
use super::{
    CompensatorSpec, DesignFile, Requirement, Requirements, SearchBounds, Spec, Tolerances,
};
use crate::model::{Controller, Gyro, Structure};

/// A value out of its range or inconsistent with another: which field (dotted path such as
/// `gyro.A`), and the rule it breaks (its Display is the message the parser gives).
#[derive(Debug, Clone, PartialEq)]
pub struct SpecError {
    pub field: String,
    pub rule: RuleError,
}

impl SpecError {
    /// The field as a key path.
    pub fn path(&self) -> Vec<String> {
        self.field.split('.').map(str::to_string).collect()
    }

    /// The message for the field (the rule's Display).
    pub fn message(&self) -> String {
        self.rule.to_string()
    }
}

impl std::fmt::Display for SpecError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "field `{}`: {}", self.field, self.rule)
    }
}

impl std::error::Error for SpecError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.rule)
    }
}

/// The rule a field of a spec breaks.
#[derive(Debug, Clone, PartialEq)]
pub enum RuleError {
    Value(ValueError),
    Name(NameError),
    SpecName(SpecNameError),
    CatalogGain(CatalogGainError),
    Band(BandError),
    Bounds(BoundsError),
    AtOutsideBand(AtOutsideBandError),
    Order(OrderError),
    SampleRate(SampleRateError),
    Sampling(super::sampling::SamplingError),
    Electronics(super::electronics::ElectronicsError),
    /// A fixed loop Q(s) with a zero num or den, or not strictly proper.
    NotStrictlyProper,
}

impl std::fmt::Display for RuleError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RuleError::Value(e) => e.fmt(f),
            RuleError::Name(e) => e.fmt(f),
            RuleError::SpecName(e) => e.fmt(f),
            RuleError::CatalogGain(e) => e.fmt(f),
            RuleError::Band(e) => e.fmt(f),
            RuleError::Bounds(e) => e.fmt(f),
            RuleError::AtOutsideBand(e) => e.fmt(f),
            RuleError::Order(e) => e.fmt(f),
            RuleError::SampleRate(e) => e.fmt(f),
            RuleError::Sampling(e) => e.fmt(f),
            RuleError::Electronics(e) => e.fmt(f),
            RuleError::NotStrictlyProper => {
                f.write_str("Q(s) must be strictly proper with nonzero num and den")
            }
        }
    }
}

impl std::error::Error for RuleError {}

macro_rules! rule_from {
    ($($variant:ident($ty:ty)),*) => {$(
        impl From<$ty> for RuleError {
            fn from(e: $ty) -> Self {
                RuleError::$variant(e)
            }
        }
    )*};
}
rule_from!(
    Value(ValueError),
    Name(NameError),
    SpecName(SpecNameError),
    CatalogGain(CatalogGainError),
    Band(BandError),
    Bounds(BoundsError),
    AtOutsideBand(AtOutsideBandError),
    Order(OrderError),
    SampleRate(SampleRateError),
    Sampling(super::sampling::SamplingError)
);

/// A check's error, put on `prefix.key`.
fn at<T, E: Into<RuleError>>(prefix: &str, key: &str, r: Result<T, E>) -> Result<T, SpecError> {
    r.map_err(|e| SpecError {
        field: format!("{prefix}.{key}"),
        rule: e.into(),
    })
}

/// A name shown in a message: quoted, cut after 40 characters.
fn shown_name(name: &str) -> String {
    match name.char_indices().nth(40) {
        Some((i, _)) => format!("{:?}...", &name[..i]),
        None => format!("{name:?}"),
    }
}

/// Why a text is not a valid name ([`check_name`]).
#[derive(Debug, Clone, PartialEq)]
pub enum NameError {
    Empty,
    /// A character outside the safe set, at 1-based character `position`.
    BadCharacter {
        name: String,
        found: char,
        position: usize,
    },
    /// Starts with other than a letter or digit, or ends with a space.
    BadEnds {
        name: String,
    },
    /// Longer than [`MAX_NAME_LEN`] characters.
    TooLong {
        name: String,
        chars: usize,
    },
}

const NAME_RULE: &str = "a name may hold only ASCII letters, digits, spaces and - _ . # + ( ), \
                         start with a letter or digit and not end with a space";

impl std::fmt::Display for NameError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            NameError::Empty => f.write_str("must not be empty"),
            NameError::BadCharacter {
                name,
                found,
                position,
            } => write!(
                f,
                "invalid name {}: {NAME_RULE} (found {found:?} at character {position})",
                shown_name(name)
            ),
            NameError::BadEnds { name } => {
                write!(f, "invalid name {}: {NAME_RULE}", shown_name(name))
            }
            NameError::TooLong { name, chars } => write!(
                f,
                "invalid name {}: {chars} characters, at most {MAX_NAME_LEN} allowed",
                shown_name(name)
            ),
        }
    }
}

impl std::error::Error for NameError {}

/// Why a text is not a valid spec name ([`check_spec_name`]).
#[derive(Debug, Clone, PartialEq)]
pub enum SpecNameError {
    /// Characters other than letters, digits, '.', '_' and '-', or "." or "..".
    NotFolderName(String),
    Name(NameError),
}

impl std::fmt::Display for SpecNameError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SpecNameError::NotFolderName(name) => write!(
                f,
                "invalid name {name:?}: it names the output folder, so only letters, digits, \
                 '.', '_' and '-' are allowed (and not \".\" or \"..\")"
            ),
            SpecNameError::Name(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for SpecNameError {}

/// The catalog loop gain K_as·K_amp·K_tq outside [`ranges::CATALOG_GAIN`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CatalogGainError {
    pub angle_sensor_gain: f64,
    pub amplifier_gain: f64,
    pub torquer_gain: f64,
    pub error: ValueError,
}

impl std::fmt::Display for CatalogGainError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "the catalog loop gain K_as·K_amp·K_tq = {} · {} · {}: {}",
            fmt_num(self.angle_sensor_gain),
            fmt_num(self.amplifier_gain),
            fmt_num(self.torquer_gain),
            self.error
        )
    }
}

impl std::error::Error for CatalogGainError {}

/// Why [lo, hi] is not a frequency band ([`check_band`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BandError {
    LowerEdge(ValueError),
    UpperEdge(ValueError),
    /// lo >= hi.
    Empty {
        lo: f64,
        hi: f64,
    },
}

impl std::fmt::Display for BandError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BandError::LowerEdge(e) => write!(f, "lower edge {e}"),
            BandError::UpperEdge(e) => write!(f, "upper edge {e}"),
            BandError::Empty { lo, hi } => {
                write!(f, "empty band: lo {} >= hi {}", fmt_num(*lo), fmt_num(*hi))
            }
        }
    }
}

impl std::error::Error for BandError {}

/// Why [min, max] are not search bounds ([`check_bounds`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BoundsError {
    Min(ValueError),
    Max(ValueError),
    /// min > max.
    Inverted {
        min: f64,
        max: f64,
    },
}

impl std::fmt::Display for BoundsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BoundsError::Min(e) => write!(f, "min {e}"),
            BoundsError::Max(e) => write!(f, "max {e}"),
            BoundsError::Inverted { min, max } => {
                write!(f, "min {} > max {}", fmt_num(*min), fmt_num(*max))
            }
        }
    }
}

impl std::error::Error for BoundsError {}

/// A cross-error frequency outside the cross-error band.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AtOutsideBandError {
    pub at_hz: f64,
    pub band_hz: [f64; 2],
}

impl std::fmt::Display for AtOutsideBandError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} Hz contradicts cross_error_band_hz [{}, {}]: it lies outside the band \
             (drop one of the two, or move it into the band)",
            fmt_num(self.at_hz),
            fmt_num(self.band_hz[0]),
            fmt_num(self.band_hz[1])
        )
    }
}

impl std::error::Error for AtOutsideBandError {}

/// A compensator order other than an integer from 1 to 4.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrderError {
    pub found: f64,
}

impl std::fmt::Display for OrderError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "must be an integer from 1 to 4, found {}",
            fmt_num(self.found)
        )
    }
}

impl std::error::Error for OrderError {}

/// A sample rate at or below twice the band's upper edge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampleRateError {
    pub sample_rate_hz: f64,
    pub band_hi_hz: f64,
}

impl std::fmt::Display for SampleRateError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} Hz must exceed twice the upper edge of band_hz (2 × {} = {} Hz)",
            fmt_num(self.sample_rate_hz),
            fmt_num(self.band_hi_hz),
            fmt_num(2.0 * self.band_hi_hz)
        )
    }
}

impl std::error::Error for SampleRateError {}

// ---------------------------------------------------------------------------------------
// Cross-field rules, shared with the parser
// ---------------------------------------------------------------------------------------

/// Longest name (of a spec, design, gyro, unit or ADC module), in characters.
pub const MAX_NAME_LEN: usize = 255;

/// The characters a name may hold besides ASCII letters and digits.
pub const NAME_PUNCTUATION: &str = " -_.#+()";

/// A name pasted into reports, scripts, tables and file names: ASCII letters, digits and
/// [`NAME_PUNCTUATION`], starting with a letter or digit, not ending with a space, at most
/// [`MAX_NAME_LEN`] characters.
pub fn check_name(name: &str) -> Result<(), NameError> {
    if name.trim().is_empty() {
        return Err(NameError::Empty);
    }
    let bad = name
        .char_indices()
        .find(|&(_, c)| !(c.is_ascii_alphanumeric() || NAME_PUNCTUATION.contains(c)));
    if let Some((i, c)) = bad {
        return Err(NameError::BadCharacter {
            name: name.to_string(),
            found: c,
            position: name[..i].chars().count() + 1,
        });
    }
    if !name.starts_with(|c: char| c.is_ascii_alphanumeric()) || name.ends_with(' ') {
        return Err(NameError::BadEnds {
            name: name.to_string(),
        });
    }
    let n = name.chars().count();
    if n > MAX_NAME_LEN {
        return Err(NameError::TooLong {
            name: name.to_string(),
            chars: n,
        });
    }
    Ok(())
}

/// A valid name made of any text (a file's stem, when a file names no `name`): characters
/// outside the safe set as `_`, leading characters other than letters and digits and
/// trailing spaces dropped, cut to [`MAX_NAME_LEN`]; `fallback` if nothing is left.
pub fn name_from(text: &str, fallback: &str) -> String {
    let s: String = text
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || NAME_PUNCTUATION.contains(c) {
                c
            } else {
                '_'
            }
        })
        .skip_while(|c| !c.is_ascii_alphanumeric())
        .take(MAX_NAME_LEN)
        .collect();
    let s = s.trim_end();
    if s.is_empty() {
        fallback.to_string()
    } else {
        s.to_string()
    }
}

/// A spec name names the output folder: a name ([`check_name`]) of letters, digits, '.',
/// '_' and '-' only.
pub fn check_spec_name(name: &str) -> Result<(), SpecNameError> {
    if name.trim().is_empty() {
        return Err(SpecNameError::Name(NameError::Empty));
    }
    let ok_chars = name
        .chars()
        .all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-'));
    if !ok_chars || name == "." || name == ".." {
        return Err(SpecNameError::NotFolderName(name.to_string()));
    }
    check_name(name).map_err(SpecNameError::Name)
}

/// The catalog loop gain K_as·K_amp·K_tq in its plausible range.
pub fn check_catalog_gain(
    angle_sensor_gain: f64,
    amplifier_gain: f64,
    torquer_gain: f64,
) -> Result<(), CatalogGainError> {
    let k = angle_sensor_gain * amplifier_gain * torquer_gain;
    ranges::CATALOG_GAIN
        .check(k)
        .map(|_| ())
        .map_err(|error| CatalogGainError {
            angle_sensor_gain,
            amplifier_gain,
            torquer_gain,
            error,
        })
}

/// A frequency band [lo, hi], Hz: 0 <= lo < hi, both in the plausible range.
pub fn check_band([lo, hi]: [f64; 2]) -> Result<(), BandError> {
    ranges::BAND_LOWER_EDGE
        .check(lo)
        .map_err(BandError::LowerEdge)?;
    ranges::FREQUENCY.check(hi).map_err(BandError::UpperEdge)?;
    if lo >= hi {
        return Err(BandError::Empty { lo, hi });
    }
    Ok(())
}

/// Search bounds [min, max]: both in `range`, min <= max.
pub fn check_bounds(range: Range, [lo, hi]: [f64; 2]) -> Result<(), BoundsError> {
    range.check(lo).map_err(BoundsError::Min)?;
    range.check(hi).map_err(BoundsError::Max)?;
    if lo > hi {
        return Err(BoundsError::Inverted { min: lo, max: hi });
    }
    Ok(())
}

/// A cross-error frequency given together with a band must lie in it.
pub fn check_at_in_band(at: f64, [lo, hi]: [f64; 2]) -> Result<(), AtOutsideBandError> {
    if at < lo || at > hi {
        return Err(AtOutsideBandError {
            at_hz: at,
            band_hz: [lo, hi],
        });
    }
    Ok(())
}

/// The order of a compensator to design: an integer from 1 to 4.
pub fn check_order(o: f64) -> Result<usize, OrderError> {
    if o.fract() != 0.0 || !(1.0..=4.0).contains(&o) {
        return Err(OrderError { found: o });
    }
    Ok(o as usize)
}

/// The discrete compensator's sample rate must exceed twice the band's upper edge.
pub fn check_sample_rate(fs: f64, band_hi: f64) -> Result<(), SampleRateError> {
    if fs <= 2.0 * band_hi {
        return Err(SampleRateError {
            sample_rate_hz: fs,
            band_hi_hz: band_hi,
        });
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// Whole values
// ---------------------------------------------------------------------------------------

/// A gyro's parameters in their plausible ranges (fields under `prefix`, e.g. `gyro`).
pub fn validate_gyro(g: &Gyro, prefix: &str) -> Result<(), SpecError> {
    at(prefix, "name", check_name(&g.name))?;
    at(prefix, "A", ranges::INERTIA.check(g.a))?;
    at(prefix, "H", ranges::MOMENTUM.check(g.h))?;
    let asg = at(
        prefix,
        "angle_sensor_gain",
        ranges::ANGLE_SENSOR_GAIN.check(g.angle_sensor_gain),
    )?;
    let tq = at(
        prefix,
        "torquer_gain",
        ranges::TORQUER_GAIN.check(g.torquer_gain),
    )?;
    let amp = at(
        prefix,
        "amplifier_gain",
        ranges::AMPLIFIER_GAIN.check(g.amplifier_gain),
    )?;
    if let Some(r) = g.rate_range_dps {
        at(prefix, "rate_range_dps", ranges::RATE_RANGE.check(r))?;
    }
    at(prefix, "amplifier_gain", check_catalog_gain(asg, amp, tq))
}

/// Every parameter of a controller in its plausible range (`ranges::controller_param`);
/// a fixed loop strictly proper.
pub fn validate_controller(c: &Controller, prefix: &str) -> Result<(), SpecError> {
    let s = c.structure();
    for (p, x) in c.named_params() {
        at(
            prefix,
            &format!("params.{}", p.name),
            ranges::controller_param(s, p.name).check(x),
        )?;
    }
    if let Controller::Fixed(f) = c {
        let (n, d) = c.num_den();
        let zero = |v: &[f64]| v.iter().all(|&x| x == 0.0);
        if zero(&f.den) || zero(&f.num) || n.degree() >= d.degree() {
            return Err(SpecError {
                field: format!("{prefix}.num"),
                rule: RuleError::NotStrictlyProper,
            });
        }
    }
    Ok(())
}

impl Requirements {
    /// Every stated limit in its range; the cross-error frequency and band consistent (a
    /// frequency at its default, 20 Hz, counts as not given, as in files).
    pub fn validate(&self, prefix: &str) -> Result<(), SpecError> {
        for r in Requirement::STATED {
            if let Some(x) = self.limit(r) {
                at(prefix, r.key(), check_limit(r, x))?;
            }
            if r == Requirement::SettlingTimeS {
                let key = super::requirement::SETTLING_PARAMETER_KEY;
                at(
                    prefix,
                    key,
                    ranges::SETTLING_BAND_PCT.check(self.settling_band_pct),
                )?;
            }
            if r == Requirement::CrossErrorPct {
                let at_hz = self.cross_error_at_hz;
                at(prefix, "cross_error_at_hz", ranges::FREQUENCY.check(at_hz))?;
                if let Some(band) = self.cross_error_band_hz {
                    at(prefix, "cross_error_band_hz", check_band(band))?;
                    if at_hz != DEFAULT_CROSS_ERROR_AT_HZ {
                        at(prefix, "cross_error_at_hz", check_at_in_band(at_hz, band))?;
                    }
                }
            }
        }
        Ok(())
    }
}

impl SearchBounds {
    /// Every [min, max] of the structure's parameters in the range of its parameter,
    /// min <= max.
    pub fn validate(&self, prefix: &str, structure: Structure) -> Result<(), SpecError> {
        for p in structure.params() {
            let b = self.range(p.name).expect("every parameter has bounds");
            let range = ranges::controller_param(structure, p.name);
            at(prefix, p.name, check_bounds(range, b))?;
        }
        Ok(())
    }
}

impl CompensatorSpec {
    /// Order 1..=4, a non-empty band, gains and tolerance in range, a sample rate above
    /// twice the band.
    pub fn validate(&self, prefix: &str) -> Result<(), SpecError> {
        at(prefix, "order", check_order(self.order as f64))?;
        at(prefix, "band_hz", check_band(self.band_hz))?;
        at(
            prefix,
            "max_gain_db",
            ranges::COMPENSATOR_GAIN_DB.check(self.max_gain_db),
        )?;
        let tol = ranges::MAIN_TOLERANCE_PCT.check(self.main_tolerance_pct);
        at(prefix, "main_tolerance_pct", tol)?;
        if let Some(fs) = self.sample_rate_hz {
            at(prefix, "sample_rate_hz", ranges::SAMPLE_RATE.check(fs))?;
            at(
                prefix,
                "sample_rate_hz",
                check_sample_rate(fs, self.band_hz[1]),
            )?;
        }
        Ok(())
    }
}

impl Tolerances {
    /// Every spread in [0, 50) percent.
    pub fn validate(&self, prefix: &str) -> Result<(), SpecError> {
        at(prefix, "A_pct", check_tolerance_pct(self.a_pct))?;
        at(prefix, "H_pct", check_tolerance_pct(self.h_pct))?;
        at(prefix, "K_pct", check_tolerance_pct(self.k_pct))?;
        Ok(())
    }
}

impl Spec {
    /// Check a spec (from a file or built in code) against the plausible ranges and the
    /// cross-field rules; the error names the field.
    pub fn validate(&self) -> Result<(), SpecError> {
        check_spec_name(&self.name).map_err(|e| SpecError {
            field: "name".to_string(),
            rule: e.into(),
        })?;
        validate_gyro(&self.gyro, "gyro")?;
        self.requirements.validate("requirements")?;
        self.search
            .validate("search", self.controller.structure())?;
        if let Some(c) = &self.compensator {
            c.validate("compensator")?;
        }
        if let Some(t) = &self.tolerances {
            t.validate("tolerances")?;
        }
        if let Some(s) = &self.sampling {
            let bw = self.requirements.limit(Requirement::BandwidthHz);
            let freqs = super::cross_report_freqs(&self.requirements);
            s.validate("sampling", bw, &freqs)?;
            band_below_nyquist(&self.requirements, s)?;
        }
        super::electronics::validate(
            self.electronics.as_ref(),
            &self.requirements,
            self.sampling.as_ref(),
        )?;
        Ok(())
    }
}

/// [`super::check_band_below_nyquist`] as a [`SpecError`] on the band's field.
fn band_below_nyquist(req: &Requirements, s: &super::sampling::Sampling) -> Result<(), SpecError> {
    super::check_band_below_nyquist(req, s).map_err(|e| SpecError {
        field: "requirements.cross_error_band_hz".to_string(),
        rule: RuleError::Sampling(e),
    })
}

impl DesignFile {
    /// Check the gyro, the loop and the requirements (the compensator's stability is the
    /// parser's check).
    pub fn validate(&self) -> Result<(), SpecError> {
        check_name(&self.name).map_err(|e| SpecError {
            field: "name".to_string(),
            rule: e.into(),
        })?;
        validate_gyro(&self.gyro, "gyro")?;
        validate_controller(&self.controller, "controller")?;
        if let Some(r) = &self.requirements {
            r.validate("requirements")?;
        }
        if let Some(s) = &self.sampling {
            let req = self.requirements.clone().unwrap_or_default();
            let bw = req.limit(Requirement::BandwidthHz);
            s.validate("sampling", bw, &super::cross_report_freqs(&req))?;
            band_below_nyquist(&req, s)?;
        }
        super::electronics::validate(
            self.electronics.as_ref(),
            &self.requirements.clone().unwrap_or_default(),
            self.sampling.as_ref(),
        )?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;
    use crate::spec::Objective;

    fn catalog_spec(gyro: Gyro) -> Spec {
        Spec {
            controller: Default::default(),
            name: "mg4".to_string(),
            search: SearchBounds::default_for(&gyro),
            gyro,
            requirements: {
                let mut r = Requirements::default();
                r.set_limit(Requirement::BandwidthHz, Some(50.0));
                r.set_limit(Requirement::PhaseMarginDeg, Some(45.0));
                r.set_limit(Requirement::CrossErrorPct, Some(1.0));
                r.cross_error_band_hz = Some([0.1, 20.0]);
                r
            },
            objective: Objective::MinCrossError,
            compensator: Some(CompensatorSpec {
                order: 2,
                band_hz: [0.1, 20.0],
                max_gain_db: 20.0,
                main_tolerance_pct: 1.0,
                sample_rate_hz: Some(1000.0),
            }),
            tolerances: Some(Tolerances {
                a_pct: 5.0,
                h_pct: 5.0,
                k_pct: 10.0,
            }),
            sampling: None,
            electronics: None,
        }
    }

    fn mg4() -> Spec {
        catalog_spec(catalog::find("MG-4").expect("MG-4").gyro)
    }

    #[test]
    fn catalog_specs_pass() {
        for e in catalog::all() {
            assert_eq!(catalog_spec(e.gyro).validate(), Ok(()));
        }
    }

    #[test]
    fn out_of_range_inertia_names_the_field() {
        let mut s = mg4();
        s.gyro.a = 10.0;
        let e = s.validate().unwrap_err();
        assert_eq!(e.field, "gyro.A");
        assert!(e.message().contains("plausible range"), "{e}");
    }

    #[test]
    fn nan_names_the_field() {
        let mut s = mg4();
        s.requirements
            .set_limit(Requirement::BandwidthHz, Some(f64::NAN));
        let e = s.validate().unwrap_err();
        assert_eq!(e.field, "requirements.bandwidth_hz");
        assert!(matches!(e.rule, RuleError::Value(ValueError::NotFinite(x)) if x.is_nan()));
        assert_eq!(e.message(), "must be a finite number, found NaN");
    }

    #[test]
    fn inverted_search_bound_names_the_field() {
        let mut s = mg4();
        *s.search.range_mut("T1").unwrap() = [0.1, 0.01];
        let e = s.validate().unwrap_err();
        assert_eq!(e.field, "search.T1");
        assert_eq!(
            e.rule,
            RuleError::Bounds(BoundsError::Inverted {
                min: 0.1,
                max: 0.01
            })
        );
        assert_eq!(e.to_string(), "field `search.T1`: min 0.1 > max 0.01");
    }

    #[test]
    fn cross_field_rules() {
        let mut s = mg4();
        s.requirements.cross_error_band_hz = Some([30.0, 10.0]);
        assert_eq!(
            s.validate().unwrap_err().field,
            "requirements.cross_error_band_hz"
        );
        let mut s = mg4();
        s.requirements.cross_error_at_hz = 50.0;
        assert_eq!(
            s.validate().unwrap_err().field,
            "requirements.cross_error_at_hz"
        );
        let mut s = mg4();
        s.compensator.as_mut().unwrap().sample_rate_hz = Some(30.0);
        assert_eq!(
            s.validate().unwrap_err().field,
            "compensator.sample_rate_hz"
        );
        let mut s = mg4();
        s.name = "a/b".to_string();
        assert_eq!(s.validate().unwrap_err().field, "name");
    }
}
