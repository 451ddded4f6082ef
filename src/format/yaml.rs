//! YAML parsing of specs and design files (the only module that uses serde_yaml).
//!
//! The text is parsed into a `serde_yaml::Value`, then validated by hand, field by field,
//! so that every error names the field (a dotted path such as `loop.K`) and, where it can
//! be found, the line of that field in the file. `serde_yaml::Value` carries no positions,
//! so a small, forgiving locator ([`Locator`]) finds the line of a dotted key path in the
//! text itself (block style `K: 0.3` under `loop:`, and flow style `loop: {K: 0.3}`).
//! The locator never fails hard: where it cannot find a key, the line is the parent's, or
//! none.
//!
//! Rules common to both kinds of file:
//! - an optional key whose value is null (`key:` or `key: ~`) counts as absent;
//! - numbers must be YAML numbers (a quoted `"0.3"` is a string), finite (no `.nan`,
//!   `.inf`), and in range: every physical parameter has a documented plausible range
//!   (module `ranges` below, README "Robustness and fuzzing"), wide enough for any real gyro and
//!   narrow enough that the numerics (polynomial coefficients up to A²T1²T2⁴, frequency
//!   ranges from the time constants, H/A and K/H) stay far from overflow and underflow;
//! - unknown keys are errors, naming the key (design files: except the output-only keys
//!   that the synthesis writes, which are ignored).

use crate::model::catalog;
use crate::model::testbench::AdcModule;
use crate::model::{Compensator, Gyro, LoopParams};
use crate::spec::{
    CompensatorSpec, DesignFile, InputError, Objective, Requirements, SearchBounds, Spec,
    Tolerances, DEFAULT_CROSS_ERROR_AT_HZ,
};
use crate::util::poly::Poly;
use serde_yaml::Value;
use std::path::Path;

// ---------------------------------------------------------------------------------------
// Public API
// ---------------------------------------------------------------------------------------

/// Parse and validate a synthesis spec. `file` is the path as the user wrote it.
pub fn parse_spec(file: &str, text: &str) -> Result<Spec, InputError> {
    let ctx = Ctx::new(file, text);
    let root = ctx.load(text, SPEC_KEYS)?;
    let top = ctx.table(&root, Vec::new(), SPEC_KEYS, &[])?;

    let name = spec_name(&ctx, &top)?;
    let gyro = gyro(&ctx, ctx.require(&top, "gyro")?, top.path_of("gyro"))?;
    let requirements = match top.get("requirements") {
        Some(v) => requirements(&ctx, v, top.path_of("requirements"))?,
        None => Requirements {
            cross_error_at_hz: DEFAULT_CROSS_ERROR_AT_HZ,
            ..Requirements::default()
        },
    };
    let search = match top.get("search") {
        Some(v) => search(&ctx, v, top.path_of("search"), &gyro)?,
        None => SearchBounds::default_for(&gyro),
    };
    let objective = match top.get("objective") {
        Some(v) => objective(&ctx, v, top.path_of("objective"))?,
        None => Objective::MinCrossError,
    };
    let compensator = match top.get("compensator") {
        Some(v) => compensator_spec(
            &ctx,
            v,
            top.path_of("compensator"),
            requirements.cross_error_at_hz,
        )?,
        None => None,
    };
    let tolerances = match top.get("tolerances") {
        Some(v) => tolerances(&ctx, v, top.path_of("tolerances"))?,
        None => None,
    };
    Ok(Spec {
        name,
        gyro,
        requirements,
        search,
        objective,
        compensator,
        tolerances,
    })
}

/// Parse and validate a design file (hand-written, or written by the synthesis: its
/// output-only keys are accepted and ignored).
pub fn parse_design(file: &str, text: &str) -> Result<DesignFile, InputError> {
    let ctx = Ctx::new(file, text);
    let root = ctx.load(text, DESIGN_KEYS)?;
    let top = ctx.table(&root, Vec::new(), DESIGN_KEYS, DESIGN_OUTPUT_KEYS)?;

    let name = match top.get("name") {
        Some(v) => nonempty_string(&ctx, v, top.path_of("name"))?,
        None => Path::new(file)
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .filter(|s| !s.is_empty())
            .unwrap_or_else(|| "design".to_string()),
    };
    let gyro = gyro(&ctx, ctx.require(&top, "gyro")?, top.path_of("gyro"))?;
    let lp = loop_params(&ctx, ctx.require(&top, "loop")?, top.path_of("loop"))?;
    let compensator = match top.get("compensator") {
        Some(v) => compensator(&ctx, v, top.path_of("compensator"))?,
        None => None,
    };
    let requirements = match top.get("requirements") {
        Some(v) => Some(requirements(&ctx, v, top.path_of("requirements"))?),
        None => None,
    };
    Ok(DesignFile {
        name,
        gyro,
        lp,
        compensator,
        requirements,
    })
}

/// Read and parse a spec file. A missing file, a directory or an unreadable file is an
/// `InputError` with `field` None.
pub fn read_spec(path: &Path) -> Result<Spec, InputError> {
    let text = read_text(path)?;
    parse_spec(&path.display().to_string(), &text)
}

/// Read and parse a design file (errors as [`read_spec`]).
pub fn read_design(path: &Path) -> Result<DesignFile, InputError> {
    let text = read_text(path)?;
    parse_design(&path.display().to_string(), &text)
}

/// Which kind a YAML file is: true if it has a top-level `loop:` key (design file), false
/// otherwise (spec). Errors as parse errors.
pub fn is_design(file: &str, text: &str) -> Result<bool, InputError> {
    let ctx = Ctx::new(file, text);
    let root = ctx.load(
        text,
        &["name", "gyro", "loop (design) or requirements (spec)"],
    )?;
    match &root {
        Value::Mapping(m) => Ok(m
            .iter()
            .any(|(k, _)| matches!(k, Value::String(s) if s == "loop"))),
        _ => Ok(false),
    }
}

/// A YAML file as a generic JSON value (no validation beyond YAML syntax): the design
/// report reads the output-only keys of a design file (`search_record`, `robust`,
/// `status`, ...) with it, after [`read_design`] has validated the rest.
pub fn read_value(path: &Path) -> Result<serde_json::Value, InputError> {
    let text = read_text(path)?;
    parse_value(&path.display().to_string(), &text)
}

/// [`read_value`] of a text.
pub fn parse_value(file: &str, text: &str) -> Result<serde_json::Value, InputError> {
    let ctx = Ctx::new(file, text);
    serde_yaml::from_str::<serde_json::Value>(text).map_err(|e| ctx.yaml_error(&e))
}

/// Parse a file of extra ADC modules for the test-bench plan (added to the paper's
/// Table 2):
///
/// ```yaml
/// adc_modules:
///   - name: NI USB-6211          # required, non-empty
///     bits: 16                   # required, integer 1..=32
///     ranges_v: [10, 5, 1, 0.2]  # required, ± full scale, V, each > 0
///     resolution_mv: [0.31, 0.15, 0.031, 0.0061]  # optional, per range, mV (default 2·range/2^bits)
///     max_sample_rate_hz: 250000 # required, > 0
///     note: "datasheet rev. B"   # optional
/// ```
pub fn parse_adcs(file: &str, text: &str) -> Result<Vec<AdcModule>, InputError> {
    let ctx = Ctx::new(file, text);
    let root = ctx.load(text, &["adc_modules"])?;
    let top = ctx.table(&root, Vec::new(), &["adc_modules"], &[])?;
    let list_path = top.path_of("adc_modules");
    let list = match ctx.require(&top, "adc_modules")? {
        Value::Sequence(s) if !s.is_empty() => s,
        other => {
            return Err(ctx.at(
                &list_path,
                format!(
                    "expected a non-empty list of ADC modules, found {}",
                    describe(other)
                ),
            ))
        }
    };
    let items = block_items(text, "adc_modules");
    let mut out = Vec::with_capacity(list.len());
    for (i, item) in list.iter().enumerate() {
        let m = adc_module(&ctx, item, &list_path, i).map_err(|mut e| {
            // The locator does not index into lists: give the line of the field within
            // the i-th block item (or of the item), where the list is in block style.
            if let Some(&(lo, hi)) = items.get(i) {
                let key = e.field.as_deref().and_then(|f| f.split('.').nth(2));
                e.line = key.and_then(|k| key_line_in(text, lo, hi, k)).or(Some(lo));
            }
            e
        })?;
        out.push(m);
    }
    Ok(out)
}

/// Lines (1-based, [first, end)) of the block-style items `- ...` of the top-level list
/// `key:` (empty for a flow-style list).
fn block_items(text: &str, key: &str) -> Vec<(usize, usize)> {
    let lines: Vec<&str> = text.lines().collect();
    let Some(start) = lines.iter().position(|l| l.starts_with(&format!("{key}:"))) else {
        return Vec::new();
    };
    let mut starts = Vec::new();
    let mut end = lines.len();
    let mut item_indent: Option<usize> = None;
    for (j, l) in lines.iter().enumerate().skip(start + 1) {
        let body = strip_comment(l);
        if body.trim().is_empty() {
            continue;
        }
        let ind = indent(l);
        if ind == 0 && !body.trim_start().starts_with('-') {
            end = j;
            break;
        }
        if body.trim_start().starts_with('-') && item_indent.is_none_or(|i| ind <= i) {
            item_indent = Some(ind);
            starts.push(j + 1);
        }
    }
    let mut v = Vec::new();
    for (k, &s0) in starts.iter().enumerate() {
        let s1 = starts.get(k + 1).copied().unwrap_or(end + 1);
        v.push((s0, s1));
    }
    v
}

/// The first line in [lo, hi) (1-based) where `key:` appears as a key.
fn key_line_in(text: &str, lo: usize, hi: usize, key: &str) -> Option<usize> {
    let pat = format!("{key}:");
    text.lines()
        .enumerate()
        .skip(lo.saturating_sub(1))
        .take(hi.saturating_sub(lo))
        .find(|(_, l)| {
            let b = strip_comment(l);
            b.match_indices(&pat).any(|(at, _)| {
                at == 0
                    || b[..at]
                        .chars()
                        .last()
                        .is_some_and(|c| c == ' ' || c == '{' || c == ',' || c == '-')
            })
        })
        .map(|(j, _)| j + 1)
}

fn adc_module(ctx: &Ctx, item: &Value, list_path: &[String], i: usize) -> R<AdcModule> {
    let mut path = list_path.to_vec();
    path.push(format!("{}", i + 1));
    let t = ctx.table(item, path.clone(), ADC_KEYS, &[])?;
    let name = nonempty_string(ctx, ctx.require(&t, "name")?, t.path_of("name"))?;
    let bits_path = t.path_of("bits");
    let bits = ctx.number(ctx.require(&t, "bits")?, &bits_path, Rule::Positive)?;
    if bits.fract() != 0.0 || bits > 32.0 {
        return Err(ctx.at(
            &bits_path,
            format!("must be an integer from 1 to 32, found {}", fmt_num(bits)),
        ));
    }
    let bits = bits as u32;
    let positive_list = |key: &str| -> R<Vec<f64>> {
        let p = t.path_of(key);
        let v = coefficients(ctx, ctx.require(&t, key)?, &p)?;
        for (j, &x) in v.iter().enumerate() {
            if x <= 0.0 {
                return Err(ctx.at(
                    &p,
                    format!("element {}: must be > 0, found {}", j + 1, fmt_num(x)),
                ));
            }
        }
        Ok(v)
    };
    let ranges_v = positive_list("ranges_v")?;
    let resolution_mv = match t.get("resolution_mv") {
        Some(_) => {
            let r = positive_list("resolution_mv")?;
            if r.len() != ranges_v.len() {
                return Err(ctx.at(
                    &t.path_of("resolution_mv"),
                    format!(
                        "expected one resolution per range ({} ranges), found {}",
                        ranges_v.len(),
                        r.len()
                    ),
                ));
            }
            r
        }
        None => ranges_v
            .iter()
            .map(|&r| 2.0 * r / 2f64.powi(bits as i32) * 1e3)
            .collect(),
    };
    let max_sample_rate_hz = ctx.number(
        ctx.require(&t, "max_sample_rate_hz")?,
        &t.path_of("max_sample_rate_hz"),
        Rule::Positive,
    )?;
    let note = match t.get("note") {
        Some(v) => Some(nonempty_string(ctx, v, t.path_of("note"))?),
        None => None,
    };
    Ok(AdcModule {
        name,
        bits,
        ranges_v,
        resolution_mv,
        max_sample_rate_hz,
        printed_value_doubtful: false,
        note,
        qualification_sample_rate_hz: None,
    })
}

/// Read and parse a file of extra ADC modules ([`parse_adcs`]).
pub fn read_adcs(path: &Path) -> Result<Vec<AdcModule>, InputError> {
    let text = read_text(path)?;
    parse_adcs(&path.display().to_string(), &text)
}

const ADC_KEYS: &[&str] = &[
    "name",
    "bits",
    "ranges_v",
    "resolution_mv",
    "max_sample_rate_hz",
    "note",
];

// ---------------------------------------------------------------------------------------
// Plausible ranges
// ---------------------------------------------------------------------------------------

/// Closed ranges [lo, hi] of the physical inputs. Wide on purpose (the catalog gyros of
/// Table 1 sit decades inside every one of them: A 5e-7..1.7e-5 N·m·s², H 1.5e-3..2.8e-2
/// N·m·s, K 0.3..10 N·m/rad, T 6e-4..0.1 s); a value outside is physically absurd, and
/// would drive the model out of the range where its numerics are meaningful.
mod ranges {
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
    /// Frequencies of requirements and bands, Hz.
    pub const FREQUENCY: Range = range(1e-6, 1e7, "Hz");
    /// Lower edges of bands, Hz (0 allowed).
    pub const BAND_LOWER_EDGE: Range = range(0.0, 1e7, "Hz");
    /// Sample rate of the discrete compensator, Hz.
    pub const SAMPLE_RATE: Range = range(1e-6, 1e10, "Hz");
    /// Gain margin and peak requirements, dB.
    pub const DECIBELS: Range = range(0.0, 200.0, "dB");
    /// Bound on the compensator's high-frequency gain, dB.
    pub const COMPENSATOR_GAIN_DB: Range = range(-200.0, 200.0, "dB");
    /// Cross-channel error requirement, percent of the input rate.
    pub const CROSS_ERROR_PCT: Range = range(1e-9, 1e4, "%");
    /// Overshoot requirement, percent.
    pub const OVERSHOOT_PCT: Range = range(0.0, 1e4, "%");
    /// Main-channel tolerance of the compensator design, percent.
    pub const MAIN_TOLERANCE_PCT: Range = range(1e-6, 100.0, "%");
    /// Nonzero coefficients of a design file's compensator C(s), in magnitude.
    pub const COEFFICIENT: Range = range(1e-100, 1e100, "");
}
use ranges::Range;

// ---------------------------------------------------------------------------------------
// Keys
// ---------------------------------------------------------------------------------------

const SPEC_KEYS: &[&str] = &[
    "name",
    "gyro",
    "requirements",
    "search",
    "objective",
    "compensator",
    "tolerances",
];
const DESIGN_KEYS: &[&str] = &["name", "gyro", "loop", "compensator", "requirements"];
/// Keys that the synthesis writes into design files; accepted and ignored on input.
const DESIGN_OUTPUT_KEYS: &[&str] = &[
    "status",
    "metrics",
    "checks",
    "implied_amplifier_gain_a_per_v",
    "search_record",
    "compensator_discrete",
    "robust",
    "catalog_metrics",
    "objective",
    "spec_file",
    "generated_by",
    "notes",
    "infeasibility",
    "band_cross_error",
];
const GYRO_KEYS: &[&str] = &[
    "name",
    "A",
    "H",
    "angle_sensor_gain",
    "torquer_gain",
    "amplifier_gain",
    "rate_range_dps",
];
const LOOP_KEYS: &[&str] = &["K", "T1", "T2"];
const COMPENSATOR_KEYS: &[&str] = &["num", "den"];
use crate::spec::requirement_keys;
const SEARCH_KEYS: &[&str] = &["K", "T1", "T2"];
const OBJECTIVES: &[&str] = &["min_cross_error", "max_phase_margin", "min_gain"];
const COMPENSATOR_SPEC_KEYS: &[&str] = &[
    "order",
    "band_hz",
    "max_gain_db",
    "main_tolerance_pct",
    "sample_rate_hz",
];
const TOLERANCE_KEYS: &[&str] = &["A_pct", "H_pct", "K_pct"];

// ---------------------------------------------------------------------------------------
// Sections
// ---------------------------------------------------------------------------------------

fn spec_name(ctx: &Ctx, top: &Table) -> R<String> {
    let path = top.path_of("name");
    let name = nonempty_string(ctx, ctx.require(top, "name")?, path.clone())?;
    let ok_chars = name
        .chars()
        .all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-'));
    if !ok_chars || name == "." || name == ".." {
        return Err(ctx.at(
            &path,
            format!(
                "invalid name {name:?}: it names the output folder, so only letters, digits, \
                 '.', '_' and '-' are allowed (and not \".\" or \"..\")"
            ),
        ));
    }
    Ok(name)
}

fn gyro(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<Gyro> {
    match v {
        Value::String(s) => match catalog::find(s) {
            Some(e) => Ok(e.gyro),
            None => Err(ctx.at(
                &path,
                format!(
                    "unknown gyro {s:?} (catalog: {}); or give an inline table with keys \
                     A, H, angle_sensor_gain, torquer_gain, amplifier_gain",
                    catalog::names().join(", ")
                ),
            )),
        },
        Value::Mapping(_) => {
            let t = ctx.table(v, path, GYRO_KEYS, &[])?;
            let name = match t.get("name") {
                Some(n) => nonempty_string(ctx, n, t.path_of("name"))?,
                None => "inline".to_string(),
            };
            let req = |key: &str, range: Range| -> R<f64> {
                ctx.number(ctx.require(&t, key)?, &t.path_of(key), Rule::In(range))
            };
            let a = req("A", ranges::INERTIA)?;
            let h = req("H", ranges::MOMENTUM)?;
            let angle_sensor_gain = req("angle_sensor_gain", ranges::ANGLE_SENSOR_GAIN)?;
            let torquer_gain = req("torquer_gain", ranges::TORQUER_GAIN)?;
            let amplifier_gain = req("amplifier_gain", ranges::AMPLIFIER_GAIN)?;
            let rate_range_dps = match t.get("rate_range_dps") {
                Some(r) => Some(ctx.number(
                    r,
                    &t.path_of("rate_range_dps"),
                    Rule::In(ranges::RATE_RANGE),
                )?),
                None => None,
            };
            let k = angle_sensor_gain * amplifier_gain * torquer_gain;
            if let Err(m) = Rule::In(ranges::CATALOG_GAIN).check(k) {
                return Err(ctx.at(
                    &t.path_of("amplifier_gain"),
                    format!(
                        "the catalog loop gain K_as·K_amp·K_tq = {} · {} · {}: {m}",
                        fmt_num(angle_sensor_gain),
                        fmt_num(amplifier_gain),
                        fmt_num(torquer_gain)
                    ),
                ));
            }
            Ok(Gyro {
                name,
                a,
                h,
                angle_sensor_gain,
                torquer_gain,
                amplifier_gain,
                rate_range_dps,
            })
        }
        other => Err(ctx.at(
            &path,
            format!(
                "expected a catalog gyro name ({}) or an inline table, found {}",
                catalog::names().join(", "),
                describe(other)
            ),
        )),
    }
}

fn loop_params(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<LoopParams> {
    let t = ctx.table(v, path, LOOP_KEYS, &[])?;
    let req = |key: &str, range: Range| -> R<f64> {
        ctx.number(ctx.require(&t, key)?, &t.path_of(key), Rule::In(range))
    };
    Ok(LoopParams {
        k: req("K", ranges::LOOP_GAIN)?,
        t1: req("T1", ranges::TIME_CONSTANT)?,
        t2: req("T2", ranges::TIME_CONSTANT)?,
    })
}

/// `none`, null or absent: no compensator.
fn is_none(v: &Value) -> bool {
    match v {
        Value::Null => true,
        Value::String(s) => s.eq_ignore_ascii_case("none"),
        _ => false,
    }
}

fn compensator(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<Option<Compensator>> {
    if is_none(v) {
        return Ok(None);
    }
    if !matches!(v, Value::Mapping(_)) {
        return Err(ctx.at(
            &path,
            format!(
                "expected a mapping {{num: [...], den: [...]}} or `none`, found {}",
                describe(v)
            ),
        ));
    }
    let t = ctx.table(v, path, COMPENSATOR_KEYS, &[])?;
    let num_path = t.path_of("num");
    let den_path = t.path_of("den");
    let num = coefficients(ctx, ctx.require(&t, "num")?, &num_path)?;
    let den = coefficients(ctx, ctx.require(&t, "den")?, &den_path)?;
    for (c, p) in [(&num, &num_path), (&den, &den_path)] {
        let r = ranges::COEFFICIENT;
        if let Some((i, &x)) = c
            .iter()
            .enumerate()
            .find(|(_, x)| **x != 0.0 && !(r.lo..=r.hi).contains(&x.abs()))
        {
            return Err(ctx.at(
                p,
                format!(
                    "element {}: a nonzero coefficient must be in [{}, {}] in magnitude, found \
                     {} (rescale C(s): num and den may be multiplied by one factor)",
                    i + 1,
                    fmt_num(r.lo),
                    fmt_num(r.hi),
                    fmt_num(x)
                ),
            ));
        }
    }

    let den_trim = strip_leading_zeros(&den);
    if den_trim.is_empty() {
        return Err(ctx.at(&den_path, "denominator is identically zero"));
    }
    if den_trim.len() > MAX_COMPENSATOR_DEGREE + 1 {
        return Err(ctx.at(
            &den_path,
            format!(
                "denominator degree {} is too high (at most {MAX_COMPENSATOR_DEGREE})",
                den_trim.len() - 1
            ),
        ));
    }
    let num_trim = strip_leading_zeros(&num);
    let deg_num = num_trim.len().saturating_sub(1);
    let deg_den = den_trim.len() - 1;
    if deg_num > deg_den {
        return Err(ctx.at(
            &num_path,
            format!(
                "improper compensator: numerator degree {deg_num} > denominator degree \
                 {deg_den} (C(s) must be proper)"
            ),
        ));
    }
    if let Err(msg) = check_hurwitz(den_trim) {
        return Err(ctx.at(&den_path, msg));
    }
    Ok(Some(Compensator { num, den }))
}

/// Highest degree of a design file's compensator (the synthesis designs up to 4).
const MAX_COMPENSATOR_DEGREE: usize = 32;

fn strip_leading_zeros(c: &[f64]) -> &[f64] {
    let first = c.iter().position(|&x| x != 0.0).unwrap_or(c.len());
    &c[first..]
}

/// Strict Hurwitz test of a polynomial given in descending powers, with a nonzero leading
/// coefficient. Degree 0 is fine.
fn check_hurwitz(desc: &[f64]) -> Result<(), String> {
    let n = desc.len().saturating_sub(1);
    if n == 0 {
        return Ok(());
    }
    let lead = desc[0];
    // Monic form: the roots are unchanged; every coefficient must stay finite.
    let monic: Vec<f64> = desc.iter().map(|&c| c / lead).collect();
    let unstable = |r: &str| format!("unstable compensator: denominator root at s = {r} (1/s)");
    if monic[n] == 0.0 {
        return Err(unstable("0"));
    }
    let too_badly_scaled = || {
        "denominator coefficients span too many decades to compute its roots; rescale C(s)"
            .to_string()
    };
    // Check that the root finder's rescaling (s = c·σ) stays finite.
    let scale = monic[n].abs().powf(1.0 / n as f64);
    if !monic.iter().all(|c| c.is_finite()) || !scale.is_finite() || scale == 0.0 {
        return Err(too_badly_scaled());
    }
    for (i, &c) in monic.iter().enumerate() {
        // monic[i] multiplies s^(n-i); scaled coefficient c · scale^(-i).
        if !(c * scale.powi(-(i as i32))).is_finite() {
            return Err(too_badly_scaled());
        }
    }
    let roots = Poly::from_descending(&monic).roots();
    if roots.len() != n || roots.iter().any(|z| !z.re.is_finite() || !z.im.is_finite()) {
        return Err(too_badly_scaled());
    }
    // All coefficients of a Hurwitz polynomial have the leading coefficient's sign
    // (necessary condition, exact): catches marginal cases that rounding might hide.
    let coeffs_ok = monic.iter().all(|&c| c > 0.0);
    let worst =
        roots
            .iter()
            .copied()
            .fold(None, |acc: Option<num_complex::Complex64>, z| match acc {
                Some(w) if w.re >= z.re => Some(w),
                _ => Some(z),
            });
    match worst {
        Some(w) if w.re >= 0.0 || !coeffs_ok => {
            let r = if w.im == 0.0 {
                fmt_num(w.re)
            } else {
                format!("{} ± {}j", fmt_num(w.re), fmt_num(w.im.abs()))
            };
            if w.re >= 0.0 {
                Err(unstable(&r))
            } else {
                Err(format!(
                    "unstable compensator: denominator coefficients {:?} change sign, so it \
                     has a root with re >= 0 (nearest computed root s = {r} 1/s)",
                    desc
                ))
            }
        }
        _ => Ok(()),
    }
}

fn coefficients(ctx: &Ctx, v: &Value, path: &[String]) -> R<Vec<f64>> {
    let seq = match v {
        Value::Sequence(s) => s,
        other => {
            return Err(ctx.at(
                path,
                format!(
                    "expected a list of coefficients in descending powers of s, found {}",
                    describe(other)
                ),
            ))
        }
    };
    if seq.is_empty() {
        return Err(ctx.at(path, "expected a non-empty list of coefficients, found []"));
    }
    seq.iter()
        .enumerate()
        .map(|(i, x)| {
            as_number(x)
                .and_then(|x| Rule::Finite.check(x))
                .map_err(|m| ctx.at(path, format!("element {}: {m}", i + 1)))
        })
        .collect()
}

fn requirements(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<Requirements> {
    let t = ctx.table(v, path, &requirement_keys(), &[])?;
    let opt = |key: &str, rule: Rule| -> R<Option<f64>> {
        match t.get(key) {
            Some(x) => Ok(Some(ctx.number(x, &t.path_of(key), rule)?)),
            None => Ok(None),
        }
    };
    let bandwidth_hz = opt("bandwidth_hz", Rule::In(ranges::FREQUENCY))?;
    let gain_margin_db = opt("gain_margin_db", Rule::In(ranges::DECIBELS))?;
    let phase_margin_deg = opt("phase_margin_deg", Rule::NonNegative)?;
    if let Some(pm) = phase_margin_deg {
        if pm >= 180.0 {
            return Err(ctx.at(
                &t.path_of("phase_margin_deg"),
                format!("must be in [0, 180) degrees, found {}", fmt_num(pm)),
            ));
        }
    }
    let cross_error_pct = opt("cross_error_pct", Rule::In(ranges::CROSS_ERROR_PCT))?;
    let at_given = opt("cross_error_at_hz", Rule::In(ranges::FREQUENCY))?;
    let cross_error_band_hz = match t.get("cross_error_band_hz") {
        Some(x) => {
            let p = t.path_of("cross_error_band_hz");
            Some(ctx.band(x, &p)?)
        }
        None => None,
    };
    if let (Some(at), Some([lo, hi])) = (at_given, cross_error_band_hz) {
        if at < lo || at > hi {
            return Err(ctx.at(
                &t.path_of("cross_error_at_hz"),
                format!(
                    "{} Hz contradicts cross_error_band_hz [{}, {}]: it lies outside the band \
                     (drop one of the two, or move it into the band)",
                    fmt_num(at),
                    fmt_num(lo),
                    fmt_num(hi)
                ),
            ));
        }
    }
    let peak_db = opt("peak_db", Rule::In(ranges::DECIBELS))?;
    let overshoot_pct = opt("overshoot_pct", Rule::In(ranges::OVERSHOOT_PCT))?;
    Ok(Requirements {
        bandwidth_hz,
        gain_margin_db,
        phase_margin_deg,
        cross_error_pct,
        cross_error_at_hz: at_given.unwrap_or(DEFAULT_CROSS_ERROR_AT_HZ),
        cross_error_band_hz,
        peak_db,
        overshoot_pct,
    })
}

fn search(ctx: &Ctx, v: &Value, path: Vec<String>, gyro: &Gyro) -> R<SearchBounds> {
    let t = ctx.table(v, path, SEARCH_KEYS, &[])?;
    let mut b = SearchBounds::default_for(gyro);
    for (key, slot, range) in [
        ("K", &mut b.k, ranges::LOOP_GAIN),
        ("T1", &mut b.t1, ranges::TIME_CONSTANT),
        ("T2", &mut b.t2, ranges::TIME_CONSTANT),
    ] {
        if let Some(x) = t.get(key) {
            let p = t.path_of(key);
            let [lo, hi] = ctx.pair(x, &p)?;
            for (which, val) in [("min", lo), ("max", hi)] {
                if let Err(m) = Rule::In(range).check(val) {
                    return Err(ctx.at(&p, format!("{which} {m}")));
                }
            }
            if lo > hi {
                return Err(ctx.at(&p, format!("min {} > max {}", fmt_num(lo), fmt_num(hi))));
            }
            *slot = [lo, hi];
        }
    }
    Ok(b)
}

fn objective(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<Objective> {
    let expected = OBJECTIVES.join(", ");
    match v {
        Value::String(s) => match s.as_str() {
            "min_cross_error" => Ok(Objective::MinCrossError),
            "max_phase_margin" => Ok(Objective::MaxPhaseMargin),
            "min_gain" => Ok(Objective::MinGain),
            _ => Err(ctx.at(
                &path,
                format!("unknown objective {s:?} (expected one of {expected})"),
            )),
        },
        other => Err(ctx.at(
            &path,
            format!("expected one of {expected}, found {}", describe(other)),
        )),
    }
}

fn compensator_spec(
    ctx: &Ctx,
    v: &Value,
    path: Vec<String>,
    cross_error_at_hz: f64,
) -> R<Option<CompensatorSpec>> {
    if is_none(v) {
        return Ok(None);
    }
    if !matches!(v, Value::Mapping(_)) {
        return Err(ctx.at(
            &path,
            format!(
                "expected a mapping with keys {} or `none`, found {}",
                COMPENSATOR_SPEC_KEYS.join(", "),
                describe(v)
            ),
        ));
    }
    let t = ctx.table(v, path, COMPENSATOR_SPEC_KEYS, &[])?;
    let order = match t.get("order") {
        Some(x) => {
            let p = t.path_of("order");
            let o = ctx.number(x, &p, Rule::Finite)?;
            if o.fract() != 0.0 || !(1.0..=4.0).contains(&o) {
                return Err(ctx.at(
                    &p,
                    format!("must be an integer from 1 to 4, found {}", fmt_num(o)),
                ));
            }
            o as usize
        }
        None => 2,
    };
    let band_hz = match t.get("band_hz") {
        Some(x) => ctx.band(x, &t.path_of("band_hz"))?,
        None => {
            let band = [0.1, cross_error_at_hz];
            if band[0] >= band[1] {
                return Err(ctx.at(
                    &t.path,
                    format!(
                        "the default band_hz [0.1, cross_error_at_hz = {}] is empty; give \
                         band_hz explicitly",
                        fmt_num(cross_error_at_hz)
                    ),
                ));
            }
            band
        }
    };
    let max_gain_db = match t.get("max_gain_db") {
        Some(x) => ctx.number(
            x,
            &t.path_of("max_gain_db"),
            Rule::In(ranges::COMPENSATOR_GAIN_DB),
        )?,
        None => 20.0,
    };
    let main_tolerance_pct = match t.get("main_tolerance_pct") {
        Some(x) => ctx.number(
            x,
            &t.path_of("main_tolerance_pct"),
            Rule::In(ranges::MAIN_TOLERANCE_PCT),
        )?,
        None => 1.0,
    };
    let sample_rate_hz = match t.get("sample_rate_hz") {
        Some(x) => {
            let p = t.path_of("sample_rate_hz");
            let fs = ctx.number(x, &p, Rule::In(ranges::SAMPLE_RATE))?;
            if fs <= 2.0 * band_hz[1] {
                return Err(ctx.at(
                    &p,
                    format!(
                        "{} Hz must exceed twice the upper edge of band_hz (2 × {} = {} Hz)",
                        fmt_num(fs),
                        fmt_num(band_hz[1]),
                        fmt_num(2.0 * band_hz[1])
                    ),
                ));
            }
            Some(fs)
        }
        None => None,
    };
    Ok(Some(CompensatorSpec {
        order,
        band_hz,
        max_gain_db,
        main_tolerance_pct,
        sample_rate_hz,
    }))
}

fn tolerances(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<Option<Tolerances>> {
    if is_none(v) {
        return Ok(None);
    }
    let t = ctx.table(v, path, TOLERANCE_KEYS, &[])?;
    let get = |key: &str| -> R<f64> {
        match t.get(key) {
            Some(x) => {
                let p = t.path_of(key);
                let pct = ctx.number(x, &p, Rule::NonNegative)?;
                if pct >= 50.0 {
                    return Err(ctx.at(
                        &p,
                        format!("must be in [0, 50) percent, found {}", fmt_num(pct)),
                    ));
                }
                Ok(pct)
            }
            None => Ok(0.0),
        }
    };
    Ok(Some(Tolerances {
        a_pct: get("A_pct")?,
        h_pct: get("H_pct")?,
        k_pct: get("K_pct")?,
    }))
}

fn nonempty_string(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<String> {
    match v {
        Value::String(s) if !s.trim().is_empty() => Ok(s.clone()),
        Value::String(_) => Err(ctx.at(&path, "must not be empty")),
        other => Err(ctx.at(
            &path,
            format!("expected a string, found {} (quote it)", describe(other)),
        )),
    }
}

// ---------------------------------------------------------------------------------------
// Validation context
// ---------------------------------------------------------------------------------------

type R<T> = Result<T, InputError>;

struct Ctx<'a> {
    file: &'a str,
    loc: Locator<'a>,
}

/// A validated mapping: its dotted path and its entries with string keys.
struct Table<'v> {
    path: Vec<String>,
    entries: Vec<(String, &'v Value)>,
}

impl<'v> Table<'v> {
    fn path_of(&self, key: &str) -> Vec<String> {
        let mut p = self.path.clone();
        p.push(key.to_string());
        p
    }
    fn entry(&self, key: &str) -> Option<&'v Value> {
        self.entries.iter().find(|(k, _)| k == key).map(|(_, v)| *v)
    }
    /// The value of an optional key; null counts as absent.
    fn get(&self, key: &str) -> Option<&'v Value> {
        self.entry(key).filter(|v| !matches!(v, Value::Null))
    }
}

#[derive(Clone, Copy)]
enum Rule {
    Finite,
    Positive,
    NonNegative,
    /// In a plausible range; a range with lo > 0 reports a value <= 0 as "must be > 0".
    In(Range),
}

impl Rule {
    fn check(self, x: f64) -> Result<f64, String> {
        if !x.is_finite() {
            return Err(format!("must be a finite number, found {}", fmt_num(x)));
        }
        match self {
            Rule::Finite => Ok(x),
            Rule::Positive if x > 0.0 => Ok(x),
            Rule::Positive => Err(format!("must be > 0, found {}", fmt_num(x))),
            Rule::NonNegative if x >= 0.0 => Ok(x),
            Rule::NonNegative => Err(format!("must be >= 0, found {}", fmt_num(x))),
            Rule::In(r) if r.lo > 0.0 && x <= 0.0 => {
                Err(format!("must be > 0, found {}", fmt_num(x)))
            }
            Rule::In(r) if r.lo == 0.0 && x < 0.0 => {
                Err(format!("must be >= 0, found {}", fmt_num(x)))
            }
            Rule::In(r) if x < r.lo || x > r.hi => Err(format!(
                "must be in [{}, {}]{}{} (the plausible range), found {}",
                fmt_num(r.lo),
                fmt_num(r.hi),
                if r.unit.is_empty() { "" } else { " " },
                r.unit,
                fmt_num(x)
            )),
            Rule::In(_) => Ok(x),
        }
    }
}

impl<'a> Ctx<'a> {
    fn new(file: &'a str, text: &'a str) -> Self {
        Self {
            file,
            loc: Locator::new(text),
        }
    }

    fn error(&self, field: Option<String>, line: Option<usize>, message: String) -> InputError {
        InputError {
            file: self.file.to_string(),
            field,
            line,
            message,
        }
    }

    /// An error about the field at `path`, with the line where that field is.
    fn at(&self, path: &[String], message: impl Into<String>) -> InputError {
        self.error(Some(path.join(".")), self.loc.line(path), message.into())
    }

    /// Parse the YAML text; the top level must be a mapping. `keys` are named in messages.
    fn load(&self, text: &str, keys: &[&str]) -> R<Value> {
        let v: Value = serde_yaml::from_str(text).map_err(|e| self.yaml_error(&e))?;
        match v {
            Value::Mapping(_) => Ok(v),
            Value::Null => Err(self.error(
                None,
                None,
                format!(
                    "empty file: expected a YAML mapping with keys such as {}",
                    keys.join(", ")
                ),
            )),
            other => Err(self.error(
                None,
                self.loc.first_content_line(),
                format!(
                    "the top level must be a mapping with keys such as {}, found {}",
                    keys.join(", "),
                    describe(&other)
                ),
            )),
        }
    }

    /// A serde_yaml error: its message and line. For a duplicate key, serde_yaml points at
    /// the mapping; the line is then that of the repeated key, where it can be found.
    fn yaml_error(&self, e: &serde_yaml::Error) -> InputError {
        let mut message = e.to_string();
        let mut line = e.location().map(|l| l.line());
        // A tab in the indentation: say so (YAML indents with spaces only).
        let tab_indent = line
            .and_then(|l| self.loc.lines.get(l.wrapping_sub(1)))
            .is_some_and(|t| {
                t.starts_with([' ', '\t']) && t.trim_start_matches(' ').starts_with('\t')
            });
        if tab_indent {
            message.push_str(" (a tab in the indentation: YAML indents with spaces only)");
        }
        if let Some((parent, key)) = duplicate_key(&message) {
            if let Some(l) = self.loc.second_occurrence(&parent, &key) {
                if line != Some(l) {
                    message.push_str(&format!(" (repeated at line {l})"));
                }
                line = Some(l);
            }
        }
        self.error(None, line, message)
    }

    /// The value of a required key.
    fn require<'v>(&self, t: &Table<'v>, key: &str) -> R<&'v Value> {
        match t.entry(key) {
            Some(Value::Null) => Err(self.at(&t.path_of(key), "has no value (required)")),
            Some(v) => Ok(v),
            None => Err(self.error(
                Some(t.path_of(key).join(".")),
                self.loc.line(&t.path),
                format!("missing required key `{key}`"),
            )),
        }
    }

    /// Check that `v` is a mapping with string keys from `allowed` (keys in `ignored` are
    /// dropped silently), and return its entries.
    fn table<'v>(
        &self,
        v: &'v Value,
        path: Vec<String>,
        allowed: &[&str],
        ignored: &[&str],
    ) -> R<Table<'v>> {
        let m = match v {
            Value::Mapping(m) => m,
            other => {
                return Err(self.at(
                    &path,
                    format!(
                        "expected a mapping with keys {}, found {}",
                        allowed.join(", "),
                        describe(other)
                    ),
                ))
            }
        };
        let mut entries = Vec::with_capacity(m.len());
        for (k, val) in m {
            let key = match k {
                Value::String(s) => s.clone(),
                Value::Number(n) => n.to_string(),
                Value::Bool(b) => b.to_string(),
                Value::Null => "null".to_string(),
                other => {
                    return Err(self.at(
                        &path,
                        format!("keys must be plain names, found {}", describe(other)),
                    ))
                }
            };
            if allowed.contains(&key.as_str()) {
                entries.push((key, val));
            } else if ignored.contains(&key.as_str()) {
                continue;
            } else {
                let mut p = path.clone();
                p.push(key.clone());
                let hint = allowed
                    .iter()
                    .find(|a| a.eq_ignore_ascii_case(&key))
                    .map(|a| format!("; did you mean `{a}`?"))
                    .unwrap_or_default();
                return Err(self.at(
                    &p,
                    format!("unknown key (expected one of {}){hint}", allowed.join(", ")),
                ));
            }
        }
        Ok(Table { path, entries })
    }

    fn number(&self, v: &Value, path: &[String], rule: Rule) -> R<f64> {
        as_number(v)
            .and_then(|x| rule.check(x))
            .map_err(|m| self.at(path, m))
    }

    /// A frequency band [lo, hi], Hz: 0 <= lo < hi, both in the plausible range.
    fn band(&self, v: &Value, path: &[String]) -> R<[f64; 2]> {
        let [lo, hi] = self.pair(v, path)?;
        for (which, x, range) in [
            ("lower", lo, ranges::BAND_LOWER_EDGE),
            ("upper", hi, ranges::FREQUENCY),
        ] {
            if let Err(m) = Rule::In(range).check(x) {
                return Err(self.at(path, format!("{which} edge {m}")));
            }
        }
        if lo >= hi {
            return Err(self.at(
                path,
                format!("empty band: lo {} >= hi {}", fmt_num(lo), fmt_num(hi)),
            ));
        }
        Ok([lo, hi])
    }

    /// A list [a, b] of two finite numbers.
    fn pair(&self, v: &Value, path: &[String]) -> R<[f64; 2]> {
        match v {
            Value::Sequence(s) if s.len() == 2 => {
                let mut out = [0.0; 2];
                for (i, (slot, x)) in out.iter_mut().zip(s).enumerate() {
                    *slot = as_number(x)
                        .and_then(|x| Rule::Finite.check(x))
                        .map_err(|m| {
                            let which = if i == 0 { "min" } else { "max" };
                            self.at(path, format!("{which} (element {}): {m}", i + 1))
                        })?;
                }
                Ok(out)
            }
            Value::Sequence(s) => Err(self.at(
                path,
                format!(
                    "expected a list [min, max] of 2 numbers, found a list of {} item{}",
                    s.len(),
                    if s.len() == 1 { "" } else { "s" }
                ),
            )),
            other => Err(self.at(
                path,
                format!(
                    "expected a list [min, max] of 2 numbers, found {}",
                    describe(other)
                ),
            )),
        }
    }
}

/// A YAML number as f64 (possibly non-finite: the caller checks).
fn as_number(v: &Value) -> Result<f64, String> {
    match v {
        Value::Number(n) => n
            .as_f64()
            .ok_or_else(|| format!("expected a number, found {n}")),
        Value::String(s) => match s.trim().parse::<f64>() {
            Ok(x) if !x.is_finite() => Err(format!("must be a finite number, found {s:?}")),
            Ok(_) => Err(format!(
                "expected a number, found the string {s:?} (remove the quotes)"
            )),
            Err(_) => Err(format!("expected a number, found the string {s:?}")),
        },
        other => Err(format!("expected a number, found {}", describe(other))),
    }
}

fn describe(v: &Value) -> String {
    match v {
        Value::Null => "nothing (null)".to_string(),
        Value::Bool(b) => format!("a boolean ({b})"),
        Value::Number(n) => format!("a number ({n})"),
        Value::String(s) => format!("the string {s:?}"),
        Value::Sequence(s) => format!(
            "a list of {} item{}",
            s.len(),
            if s.len() == 1 { "" } else { "s" }
        ),
        Value::Mapping(_) => "a mapping".to_string(),
        Value::Tagged(t) => format!("a tagged value ({})", t.tag),
    }
}

/// Numbers in messages: plain where readable, scientific otherwise.
fn fmt_num(x: f64) -> String {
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

fn read_text(path: &Path) -> R<String> {
    let file = path.display().to_string();
    let err = |message: String| InputError {
        file: file.clone(),
        field: None,
        line: None,
        message,
    };
    if path.is_dir() {
        return Err(err("is a directory, expected a YAML file".to_string()));
    }
    let bytes = std::fs::read(path).map_err(|e| {
        err(match e.kind() {
            std::io::ErrorKind::NotFound => "file not found".to_string(),
            std::io::ErrorKind::PermissionDenied => "cannot read: permission denied".to_string(),
            _ => format!("cannot read: {e}"),
        })
    })?;
    String::from_utf8(bytes).map_err(|e| {
        err(format!(
            "not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ))
    })
}

// ---------------------------------------------------------------------------------------
// Locator: the line of a dotted key path in the YAML text
// ---------------------------------------------------------------------------------------

/// Finds the line of a key path in the text: block mappings (`loop:` then indented
/// `K: 0.3`), flow mappings (`loop: {K: 0.3}`, possibly over several lines) and mixtures.
/// Best effort and never panics: anchors, tags and comments are skipped; what it does not
/// understand (keys inside sequences, complex keys) it reports as not found.
struct Locator<'a> {
    lines: Vec<&'a str>,
}

/// Where the value of a key is: an indented block of lines, or a flow collection starting
/// at (line, byte column).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Region {
    Block { start: usize, end: usize },
    Flow { line: usize, col: usize },
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Open(char),
    Close,
    Comma,
    Colon,
    Scalar(String),
}

impl<'a> Locator<'a> {
    fn new(text: &'a str) -> Self {
        let mut lines: Vec<&str> = text.lines().collect();
        if let Some(first) = lines.first_mut() {
            *first = first.strip_prefix('\u{feff}').unwrap_or(first);
        }
        Self { lines }
    }

    /// 1-based line of the key at `path`; if a key on the way is not found, the line of
    /// the deepest ancestor that is; None for an empty path or nothing found.
    fn line(&self, path: &[String]) -> Option<usize> {
        let mut region = self.root_region()?;
        let mut found = None;
        for (i, key) in path.iter().enumerate() {
            let hit = match region {
                Region::Block { start, end } => self.find_in_block(start, end, key, 0),
                Region::Flow { line, col } => self.find_in_flow(line, col, key, 0),
            };
            let Some((line, child)) = hit else { break };
            found = Some(line + 1);
            if i + 1 < path.len() {
                match child {
                    Some(c) => region = c,
                    None => break,
                }
            }
        }
        found
    }

    /// 1-based line of the second occurrence of `key` in the mapping at `parent` (for
    /// duplicate keys).
    fn second_occurrence(&self, parent: &[String], key: &str) -> Option<usize> {
        let mut region = self.root_region()?;
        for k in parent {
            let (_, child) = match region {
                Region::Block { start, end } => self.find_in_block(start, end, k, 0)?,
                Region::Flow { line, col } => self.find_in_flow(line, col, k, 0)?,
            };
            region = child?;
        }
        let (line, _) = match region {
            Region::Block { start, end } => self.find_in_block(start, end, key, 1)?,
            Region::Flow { line, col } => self.find_in_flow(line, col, key, 1)?,
        };
        Some(line + 1)
    }

    /// 1-based line of the first line with content.
    fn first_content_line(&self) -> Option<usize> {
        (0..self.lines.len())
            .find(|&i| self.content(i).is_some())
            .map(|i| i + 1)
    }

    /// The line without its comment and trailing blanks, or None if it has no content
    /// (blank, comment, document marker or directive).
    fn content(&self, i: usize) -> Option<&'a str> {
        let line = *self.lines.get(i)?;
        let c = strip_comment(line).trim_end();
        let t = c.trim_start();
        if t.is_empty() || line.starts_with('%') {
            return None;
        }
        if (c.starts_with("---") || c.starts_with("...")) && c[3..].trim().is_empty() {
            return None;
        }
        Some(c)
    }

    fn root_region(&self) -> Option<Region> {
        let first = (0..self.lines.len()).find(|&i| self.content(i).is_some())?;
        let c = self.content(first)?;
        let body = c.strip_prefix("--- ").unwrap_or(c).trim_start();
        if body.starts_with('{') {
            let line = self.lines.get(first)?;
            return Some(Region::Flow {
                line: first,
                col: offset_in(line, body),
            });
        }
        Some(Region::Block {
            start: first,
            end: self.lines.len(),
        })
    }

    /// A key of the block mapping in lines [start, end): its line and its value's region.
    fn find_in_block(
        &self,
        start: usize,
        end: usize,
        key: &str,
        mut skip: usize,
    ) -> Option<(usize, Option<Region>)> {
        let end = end.min(self.lines.len());
        let first = (start..end).find(|&i| self.content(i).is_some())?;
        let bi = indent(self.content(first)?);
        for i in first..end {
            let Some(c) = self.content(i) else { continue };
            let ind = indent(c);
            if ind < bi {
                break;
            }
            if ind > bi {
                continue;
            }
            let body = c.get(bi..)?;
            let Some((k, rest)) = block_key(body) else {
                continue;
            };
            if k != key {
                continue;
            }
            if skip > 0 {
                skip -= 1;
                continue;
            }
            let rest = skip_properties(rest.trim());
            let child = if rest.is_empty() {
                // The value is the indented block below (or a sequence at the same indent).
                let mut j = i + 1;
                while j < end {
                    if let Some(cj) = self.content(j) {
                        let ij = indent(cj);
                        if ij < bi || (ij == bi && !cj.trim_start().starts_with('-')) {
                            break;
                        }
                    }
                    j += 1;
                }
                Some(Region::Block {
                    start: i + 1,
                    end: j,
                })
            } else if rest.starts_with('{') || rest.starts_with('[') {
                let line = self.lines.get(i)?;
                Some(Region::Flow {
                    line: i,
                    col: offset_in(line, rest),
                })
            } else {
                None
            };
            return Some((i, child));
        }
        None
    }

    /// A key of the flow mapping starting at (line, col): its line and its value's region.
    fn find_in_flow(
        &self,
        line: usize,
        col: usize,
        key: &str,
        mut skip: usize,
    ) -> Option<(usize, Option<Region>)> {
        let toks = self.flow_tokens(line, col);
        if !matches!(toks.first(), Some((Tok::Open('{'), _, _))) {
            return None;
        }
        let mut depth = 0usize;
        let mut expecting_key = false;
        for (t, (tok, tl, _)) in toks.iter().enumerate() {
            match tok {
                Tok::Open(_) => {
                    depth += 1;
                    expecting_key = depth == 1;
                }
                Tok::Close => {
                    depth = depth.saturating_sub(1);
                    if depth == 0 {
                        break;
                    }
                }
                Tok::Comma => {
                    if depth == 1 {
                        expecting_key = true;
                    }
                }
                Tok::Colon => {
                    if depth == 1 {
                        expecting_key = false;
                    }
                }
                Tok::Scalar(s) => {
                    if depth == 1 && expecting_key {
                        expecting_key = false;
                        let colon = matches!(toks.get(t + 1), Some((Tok::Colon, _, _)));
                        if colon && s == key && skip > 0 {
                            skip -= 1;
                        } else if colon && s == key {
                            let child = match toks.get(t + 2) {
                                Some((Tok::Open(_), l, c)) => {
                                    Some(Region::Flow { line: *l, col: *c })
                                }
                                _ => None,
                            };
                            return Some((*tl, child));
                        }
                    }
                }
            }
        }
        None
    }

    /// Tokens of the flow collection starting at (line, col), up to its closing bracket,
    /// each with its line and byte column.
    fn flow_tokens(&self, line: usize, col: usize) -> Vec<(Tok, usize, usize)> {
        let mut toks = Vec::new();
        let mut depth = 0usize;
        for li in line..self.lines.len() {
            let Some(&text) = self.lines.get(li) else {
                break;
            };
            let chars: Vec<(usize, char)> = text.char_indices().collect();
            let mut j = if li == line {
                chars
                    .iter()
                    .position(|&(b, _)| b >= col)
                    .unwrap_or(chars.len())
            } else {
                0
            };
            let at = |k: usize| chars.get(k).map(|&(_, c)| c);
            let flow_end = |c: Option<char>| {
                matches!(c, None | Some(' ' | '\t' | ',' | '[' | ']' | '{' | '}'))
            };
            while j < chars.len() {
                let (b, c) = chars[j];
                match c {
                    ' ' | '\t' => j += 1,
                    '#' if j == 0 || matches!(at(j - 1), Some(' ' | '\t')) => break,
                    '{' | '[' => {
                        toks.push((Tok::Open(c), li, b));
                        depth += 1;
                        j += 1;
                    }
                    '}' | ']' => {
                        toks.push((Tok::Close, li, b));
                        depth = depth.saturating_sub(1);
                        if depth == 0 {
                            return toks;
                        }
                        j += 1;
                    }
                    ',' => {
                        toks.push((Tok::Comma, li, b));
                        j += 1;
                    }
                    ':' if flow_end(at(j + 1)) => {
                        toks.push((Tok::Colon, li, b));
                        j += 1;
                    }
                    '"' | '\'' => {
                        let mut s = String::new();
                        let mut k = j + 1;
                        while let Some(ch) = at(k) {
                            if c == '"' && ch == '\\' {
                                if let Some(e) = at(k + 1) {
                                    s.push(e);
                                }
                                k += 2;
                                continue;
                            }
                            if ch == c {
                                if c == '\'' && at(k + 1) == Some('\'') {
                                    s.push('\'');
                                    k += 2;
                                    continue;
                                }
                                break;
                            }
                            s.push(ch);
                            k += 1;
                        }
                        toks.push((Tok::Scalar(s), li, b));
                        j = k + 1;
                        // A colon right after a quoted key is a value indicator.
                        if at(j) == Some(':') {
                            toks.push((Tok::Colon, li, chars.get(j).map_or(b, |p| p.0)));
                            j += 1;
                        }
                    }
                    _ => {
                        let mut k = j;
                        while let Some(ch) = at(k) {
                            if matches!(ch, ',' | '[' | ']' | '{' | '}') {
                                break;
                            }
                            if ch == ':' && flow_end(at(k + 1)) {
                                break;
                            }
                            if ch == '#' && matches!(at(k.wrapping_sub(1)), Some(' ' | '\t')) {
                                break;
                            }
                            k += 1;
                        }
                        let s: String = chars[j..k].iter().map(|&(_, c)| c).collect();
                        let s = skip_properties(s.trim());
                        toks.push((Tok::Scalar(s.to_string()), li, b));
                        j = k.max(j + 1);
                    }
                }
            }
        }
        toks
    }
}

/// From serde_yaml's message `[path: ]duplicate entry with key "K"[ at ...]`: the path of
/// the mapping and the key (None for paths through sequences or unusual keys).
fn duplicate_key(message: &str) -> Option<(Vec<String>, String)> {
    const MARK: &str = "duplicate entry with key \"";
    let at = message.find(MARK)?;
    let prefix = message.get(..at)?;
    let rest = message.get(at + MARK.len()..)?;
    let key = rest.get(..rest.find('"')?)?;
    if key.contains('\\') {
        return None;
    }
    let path = match prefix.strip_suffix(": ") {
        Some(p) if !p.is_empty() => {
            if p.contains(['[', ']']) {
                return None;
            }
            p.split('.').map(str::to_string).collect()
        }
        _ if prefix.is_empty() => Vec::new(),
        _ => return None,
    };
    Some((path, key.to_string()))
}

/// Byte offset of `inner` (a subslice of `outer`) in `outer`; 0 if it is not one.
fn offset_in(outer: &str, inner: &str) -> usize {
    let (o, i) = (outer.as_ptr() as usize, inner.as_ptr() as usize);
    if i >= o && i <= o + outer.len() {
        i - o
    } else {
        0
    }
}

fn indent(line: &str) -> usize {
    line.len() - line.trim_start_matches(' ').len()
}

/// The line without a trailing `# comment` (a `#` at the start or after a blank, outside
/// quotes).
fn strip_comment(line: &str) -> &str {
    let mut quote: Option<char> = None;
    let mut prev: Option<char> = None;
    let mut iter = line.char_indices().peekable();
    while let Some((b, c)) = iter.next() {
        match quote {
            Some('"') => {
                if c == '\\' {
                    iter.next();
                } else if c == '"' {
                    quote = None;
                }
            }
            Some(_) => {
                if c == '\'' {
                    if matches!(iter.peek(), Some((_, '\''))) {
                        iter.next();
                    } else {
                        quote = None;
                    }
                }
            }
            None => {
                let token_start = matches!(prev, None | Some(' ' | '\t' | '{' | '[' | ',' | ':'));
                if (c == '"' || c == '\'') && token_start {
                    quote = Some(c);
                } else if c == '#' && matches!(prev, None | Some(' ' | '\t')) {
                    return &line[..b];
                }
            }
        }
        prev = Some(c);
    }
    line
}

/// Skip anchors (`&a`) and tags (`!t`) in front of a value.
fn skip_properties(mut s: &str) -> &str {
    while s.starts_with('&') || s.starts_with('!') {
        s = match s.find([' ', '\t']) {
            Some(p) => s[p..].trim_start(),
            None => "",
        };
    }
    s
}

/// A block mapping key at the start of `body`: the key and the text after its colon.
fn block_key(body: &str) -> Option<(String, &str)> {
    if body.starts_with("- ") || body == "-" || body.starts_with('?') {
        return None;
    }
    let colon_ok = |rest: &str| rest.is_empty() || rest.starts_with([' ', '\t']);
    if let Some(q) = body.chars().next().filter(|&c| c == '"' || c == '\'') {
        let mut key = String::new();
        let mut iter = body.char_indices().skip(1).peekable();
        while let Some((b, c)) = iter.next() {
            if q == '"' && c == '\\' {
                if let Some((_, e)) = iter.next() {
                    key.push(e);
                }
                continue;
            }
            if c == q {
                if q == '\'' && matches!(iter.peek(), Some((_, '\''))) {
                    iter.next();
                    key.push('\'');
                    continue;
                }
                let after = body.get(b + 1..)?.trim_start();
                let rest = after.strip_prefix(':')?;
                return colon_ok(rest).then_some((key, rest));
            }
            key.push(c);
        }
        return None;
    }
    if body.starts_with(['{', '[']) {
        return None;
    }
    let mut search = 0;
    while let Some(p) = body.get(search..).and_then(|s| s.find(':')) {
        let pos = search + p;
        let rest = body.get(pos + 1..)?;
        if colon_ok(rest) {
            let key = skip_properties(body.get(..pos)?.trim_end());
            return Some((key.to_string(), rest));
        }
        search = pos + 1;
    }
    None
}

// ---------------------------------------------------------------------------------------
// Sweep files (issue 6): `dtg-synth sweep SWEEP.yaml`
// ---------------------------------------------------------------------------------------
//
// A sweep file has the keys of a spec, except that `gyro` becomes `gyros` (a list), and
// that every requirement, search, objective, compensator and tolerances key may give a
// list of values (or, for a scalar requirement, a range `{from, to, steps[, log]}`). The
// product of all the lists is the set of specs, each validated by the same code and rules
// as a spec file (so the errors are the same: file, field, line). The expansion order is
// fixed (see `crate::sweep`): it, and not the order of the keys in the file, defines the
// spec indices.

const SWEEP_KEYS: &[&str] = &[
    "name",
    "gyros",
    "requirements",
    "search",
    "objective",
    "compensator",
    "tolerances",
    "map",
];
const RANGE_KEYS: &[&str] = &["from", "to", "steps", "log"];

/// Parse, validate and expand a sweep file. `file` is the path as the user wrote it.
pub fn parse_sweep(file: &str, text: &str) -> Result<crate::spec::sweep::SweepDef, InputError> {
    use crate::spec::sweep::{SweepDef, SweepPoint, MAX_SWEEP_SPECS};
    let ctx = Ctx::new(file, text);
    let root = ctx.load(text, SWEEP_KEYS)?;
    let top = ctx.table(&root, Vec::new(), SWEEP_KEYS, &[])?;
    let name = spec_name(&ctx, &top)?;
    let (gyros, gyro_labels) =
        sweep_gyros(&ctx, ctx.require(&top, "gyros")?, top.path_of("gyros"))?;

    // Requirements: the axes (canonical key order), then every combination validated.
    let req_path = top.path_of("requirements");
    let req_axes = match top.get("requirements") {
        Some(v) => sweep_requirement_axes(&ctx, v, req_path.clone())?,
        None => Vec::new(),
    };
    let req_combos: Vec<Vec<(String, Option<Value>)>> = product(&req_axes);
    // Search: axes per key (None: the gyro's default bounds).
    let search_path = top.path_of("search");
    let search_axes = match top.get("search") {
        Some(v) => {
            let t = ctx.table(v, search_path.clone(), SEARCH_KEYS, &[])?;
            let mut axes = Vec::new();
            for key in SEARCH_KEYS {
                if let Some(x) = t.get(key) {
                    let vals = sweep_values(&ctx, x, &t.path_of(key), true)?;
                    axes.push((key.to_string(), vals));
                }
            }
            axes
        }
        None => Vec::new(),
    };
    let search_combos = product(&search_axes);
    let objectives: Vec<Objective> = match top.get("objective") {
        Some(v) => sweep_list(v)
            .iter()
            .enumerate()
            .map(|(i, x)| {
                objective(&ctx, x, top.path_of("objective"))
                    .map_err(|e| element_error(e, i, sweep_list(v).len()))
            })
            .collect::<R<_>>()?,
        None => vec![Objective::MinCrossError],
    };
    let comp_values: Vec<Value> = match top.get("compensator") {
        Some(v) => sweep_list(v),
        None => vec![Value::Null],
    };
    let tol_path = top.path_of("tolerances");
    let tolerance_values: Vec<Option<Tolerances>> = match top.get("tolerances") {
        Some(v) => {
            let list = sweep_list(v);
            list.iter()
                .enumerate()
                .map(|(i, x)| {
                    tolerances(&ctx, x, tol_path.clone())
                        .map_err(|e| element_error(e, i, list.len()))
                })
                .collect::<R<_>>()?
        }
        None => vec![None],
    };

    // Size first: a typo in `steps` must not allocate a billion specs.
    let dims: Vec<(String, usize)> = std::iter::once(("gyros".to_string(), gyros.len()))
        .chain(req_axes.iter().map(|(k, v)| (k.clone(), v.len())))
        .chain(
            search_axes
                .iter()
                .map(|(k, v)| (format!("search.{k}"), v.len())),
        )
        .chain([
            ("objective".to_string(), objectives.len()),
            ("compensator".to_string(), comp_values.len()),
            ("tolerances".to_string(), tolerance_values.len()),
        ])
        .collect();
    let total = dims
        .iter()
        .try_fold(1usize, |acc, (_, n)| acc.checked_mul(*n))
        .unwrap_or(usize::MAX);
    if total > MAX_SWEEP_SPECS {
        let shape: Vec<String> = dims
            .iter()
            .filter(|(_, n)| *n > 1)
            .map(|(k, n)| format!("{k} {n}"))
            .collect();
        return Err(ctx.error(
            None,
            None,
            format!(
                "the sweep expands to {total} specs ({}), more than the limit of \
                 {MAX_SWEEP_SPECS}; split it into several sweep files",
                shape.join(" × ")
            ),
        ));
    }

    // Every requirement combination, validated as a spec's `requirements:` section.
    let mut reqs = Vec::with_capacity(req_combos.len());
    for combo in &req_combos {
        let m = mapping_of(combo);
        let r = requirements(&ctx, &m, req_path.clone()).map_err(|mut e| {
            e.message = format!("with {}: {}", describe_combo(combo), e.message);
            e
        })?;
        reqs.push(r);
    }
    // Compensators: resolved per requirement combination (the default band ends at the
    // requirement's cross_error_at_hz); labels from the first resolution.
    let comp_path = top.path_of("compensator");
    let mut comps: Vec<Vec<Option<CompensatorSpec>>> = Vec::with_capacity(reqs.len());
    for r in &reqs {
        let row = comp_values
            .iter()
            .enumerate()
            .map(|(i, x)| {
                compensator_spec(&ctx, x, comp_path.clone(), r.cross_error_at_hz)
                    .map_err(|e| element_error(e, i, comp_values.len()))
            })
            .collect::<R<Vec<_>>>()?;
        comps.push(row);
    }
    let compensator_labels = unique_labels(
        comp_values
            .iter()
            .zip(&comps[0])
            .map(|(v, c)| compensator_label(v, c.as_ref()))
            .collect(),
    );

    // The map axes: given, or the first two swept scalar requirements.
    let scalar_axes: Vec<&(String, Vec<Option<Value>>)> = req_axes
        .iter()
        .filter(|(k, _)| k != "cross_error_band_hz")
        .collect();
    let map_path = top.path_of("map");
    let map: Vec<String> = match top.get("map") {
        Some(v) => {
            let list = sweep_list(v);
            if list.is_empty() || list.len() > 2 {
                return Err(ctx.at(
                    &map_path,
                    format!(
                        "expected one or two requirement keys (x, then y), found {}",
                        describe(v)
                    ),
                ));
            }
            let mut keys = Vec::new();
            for x in &list {
                let Value::String(s) = x else {
                    return Err(ctx.at(
                        &map_path,
                        format!("expected a requirement key, found {}", describe(x)),
                    ));
                };
                if !scalar_axes.iter().any(|(k, _)| k == s) {
                    let given: Vec<&str> = scalar_axes.iter().map(|(k, _)| k.as_str()).collect();
                    return Err(ctx.at(
                        &map_path,
                        format!(
                            "{s:?} is not a (scalar) requirement of this sweep (given: {})",
                            if given.is_empty() {
                                "none".to_string()
                            } else {
                                given.join(", ")
                            }
                        ),
                    ));
                }
                if keys.contains(s) {
                    return Err(ctx.at(&map_path, format!("{s:?} is given twice")));
                }
                keys.push(s.clone());
            }
            keys
        }
        None => scalar_axes
            .iter()
            .filter(|(_, v)| v.len() > 1)
            .take(2)
            .map(|(k, _)| k.clone())
            .collect(),
    };
    let map_values: Vec<Vec<Option<f64>>> = map
        .iter()
        .map(|k| {
            let (_, vals) = req_axes.iter().find(|(kk, _)| kk == k).expect("map key");
            vals.iter()
                .map(|v| v.as_ref().and_then(|x| as_number(x).ok()))
                .collect()
        })
        .collect();

    // The product, in the fixed order: gyro, requirements, search, objective,
    // compensator, tolerances (the last varies fastest).
    let mut points = Vec::with_capacity(total);
    for (gi, g) in gyros.iter().enumerate() {
        let mut bounds = Vec::with_capacity(search_combos.len());
        for combo in &search_combos {
            let m = mapping_of(combo);
            let b = search(&ctx, &m, search_path.clone(), g).map_err(|mut e| {
                if search_combos.len() > 1 {
                    e.message = format!("with {}: {}", describe_combo(combo), e.message);
                }
                e
            })?;
            bounds.push(b);
        }
        for (ri, r) in reqs.iter().enumerate() {
            for b in &bounds {
                for &o in &objectives {
                    for (ci, c) in comps[ri].iter().enumerate() {
                        for t in &tolerance_values {
                            points.push(SweepPoint {
                                gyro: gi,
                                compensator: ci,
                                spec: Spec {
                                    name: name.clone(),
                                    gyro: g.clone(),
                                    requirements: r.clone(),
                                    search: *b,
                                    objective: o,
                                    compensator: c.clone(),
                                    tolerances: *t,
                                },
                            });
                        }
                    }
                }
            }
        }
    }
    Ok(SweepDef {
        name,
        gyros: gyro_labels,
        compensators: compensator_labels,
        map,
        map_values,
        axes: dims,
        points,
    })
}

/// Read and parse a sweep file (errors as [`read_spec`]).
pub fn read_sweep(path: &Path) -> Result<crate::spec::sweep::SweepDef, InputError> {
    let text = read_text(path)?;
    parse_sweep(&path.display().to_string(), &text)
}

/// `gyros:` `all` (the whole catalog), one catalog name or inline table, or a list of them.
fn sweep_gyros(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<(Vec<Gyro>, Vec<String>)> {
    let gyros: Vec<Gyro> = match v {
        Value::String(s) if s.eq_ignore_ascii_case("all") => {
            catalog::all().into_iter().map(|e| e.gyro).collect()
        }
        Value::Sequence(list) => {
            if list.is_empty() {
                return Err(ctx.at(&path, "empty list: name at least one gyro"));
            }
            list.iter()
                .enumerate()
                .map(|(i, x)| {
                    gyro(ctx, x, path.clone()).map_err(|e| element_error(e, i, list.len()))
                })
                .collect::<R<_>>()?
        }
        other => vec![gyro(ctx, other, path)?],
    };
    let labels = unique_labels(gyros.iter().map(|g| g.name.clone()).collect());
    Ok((gyros, labels))
}

/// The requirement axes: (key, values; None = no requirement), in `requirement_keys()` order,
/// each value checked alone by the spec's rules.
fn sweep_requirement_axes(
    ctx: &Ctx,
    v: &Value,
    path: Vec<String>,
) -> R<Vec<(String, Vec<Option<Value>>)>> {
    let keys = requirement_keys();
    let t = ctx.table(v, path.clone(), &keys, &[])?;
    let mut axes = Vec::new();
    for key in &keys {
        let Some(x) = t.get(key) else { continue };
        let p = t.path_of(key);
        let vals = sweep_values(ctx, x, &p, *key == "cross_error_band_hz")?;
        for (i, val) in vals.iter().enumerate() {
            let combo = vec![(key.to_string(), val.clone())];
            requirements(ctx, &mapping_of(&combo), path.clone())
                .map_err(|e| element_error(e, i, vals.len()))?;
        }
        axes.push((key.to_string(), vals));
    }
    Ok(axes)
}

/// The values of one swept key: a scalar, `none`, a list (of scalars / `none`), or a range
/// `{from, to, steps, log}`. For a pair-valued key (`[lo, hi]`): one pair, or a list of
/// pairs / `none`.
fn sweep_values(ctx: &Ctx, v: &Value, path: &[String], pair: bool) -> R<Vec<Option<Value>>> {
    let item = |x: &Value| -> Option<Value> {
        if is_none(x) {
            None
        } else {
            Some(x.clone())
        }
    };
    match v {
        Value::Mapping(_) if pair => Err(ctx.at(
            path,
            "a range {from, to, steps} is for single numbers; for [min, max] pairs give one \
             pair or a list of pairs, e.g. [[0.1, 20], [0.1, 50]]",
        )),
        Value::Mapping(_) => sweep_range(ctx, v, path.to_vec()),
        Value::Sequence(list) if list.is_empty() => Err(ctx.at(
            path,
            "empty list: give at least one value (or remove the key)",
        )),
        Value::Sequence(list) if pair => {
            let is_list_of_pairs = list
                .iter()
                .any(|x| matches!(x, Value::Sequence(_)) || is_none(x));
            if is_list_of_pairs {
                Ok(list.iter().map(item).collect())
            } else {
                Ok(vec![Some(v.clone())])
            }
        }
        Value::Sequence(list) => {
            for (i, x) in list.iter().enumerate() {
                if matches!(x, Value::Sequence(_) | Value::Mapping(_)) {
                    return Err(ctx.at(
                        path,
                        format!(
                            "value {} of {}: expected a number or `none`, found {}",
                            i + 1,
                            list.len(),
                            describe(x)
                        ),
                    ));
                }
            }
            Ok(list.iter().map(item).collect())
        }
        other => Ok(vec![item(other)]),
    }
}

/// A range `{from, to, steps}` (linear) or `{from, to, steps, log: true}` (geometric),
/// endpoints included. Values are rounded to 12 significant digits, so that the specs (and
/// their ids) do not depend on the last bit of a platform's `exp`/`ln`.
fn sweep_range(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<Vec<Option<Value>>> {
    use crate::spec::sweep::MAX_RANGE_STEPS;
    let t = ctx.table(v, path, RANGE_KEYS, &[])?;
    let from = ctx.number(ctx.require(&t, "from")?, &t.path_of("from"), Rule::Finite)?;
    let to = ctx.number(ctx.require(&t, "to")?, &t.path_of("to"), Rule::Finite)?;
    let sp = t.path_of("steps");
    let steps = ctx.number(ctx.require(&t, "steps")?, &sp, Rule::Positive)?;
    if steps.fract() != 0.0 || steps > MAX_RANGE_STEPS as f64 {
        return Err(ctx.at(
            &sp,
            format!(
                "must be a whole number from 1 to {MAX_RANGE_STEPS}, found {}",
                fmt_num(steps)
            ),
        ));
    }
    let steps = steps as usize;
    let log = match t.get("log") {
        Some(Value::Bool(b)) => *b,
        Some(other) => {
            return Err(ctx.at(
                &t.path_of("log"),
                format!("expected true or false, found {}", describe(other)),
            ))
        }
        None => false,
    };
    if log && (from <= 0.0 || to <= 0.0) {
        return Err(ctx.at(
            &t.path_of("log"),
            format!(
                "a log range needs from > 0 and to > 0, found from {} to {}",
                fmt_num(from),
                fmt_num(to)
            ),
        ));
    }
    if steps == 1 && from != to {
        return Err(ctx.at(
            &sp,
            format!(
                "1 step cannot span from {} to {}: give steps >= 2, or a single value",
                fmt_num(from),
                fmt_num(to)
            ),
        ));
    }
    Ok((0..steps)
        .map(|i| {
            let x = if i == 0 {
                from
            } else if i + 1 == steps {
                to
            } else {
                let u = i as f64 / (steps - 1) as f64;
                if log {
                    (from.ln() + (to.ln() - from.ln()) * u).exp()
                } else {
                    from + (to - from) * u
                }
            };
            let x: f64 = format!("{x:.11e}").parse().unwrap_or(x);
            Some(Value::Number(serde_yaml::Number::from(x)))
        })
        .collect())
}

/// A value given as a list is its elements; anything else is a list of one.
fn sweep_list(v: &Value) -> Vec<Value> {
    match v {
        Value::Sequence(s) => s.clone(),
        other => vec![other.clone()],
    }
}

/// The cartesian product of the axes (the last varies fastest); one empty combination if
/// there is no axis.
fn product(axes: &[(String, Vec<Option<Value>>)]) -> Vec<Vec<(String, Option<Value>)>> {
    let mut out: Vec<Vec<(String, Option<Value>)>> = vec![Vec::new()];
    for (key, vals) in axes {
        out = out
            .into_iter()
            .flat_map(|c| {
                vals.iter().map(move |v| {
                    let mut c = c.clone();
                    c.push((key.clone(), v.clone()));
                    c
                })
            })
            .collect();
    }
    out
}

/// A mapping with the combination's present values.
fn mapping_of(combo: &[(String, Option<Value>)]) -> Value {
    let mut m = serde_yaml::Mapping::new();
    for (k, v) in combo {
        if let Some(v) = v {
            m.insert(Value::String(k.clone()), v.clone());
        }
    }
    Value::Mapping(m)
}

fn describe_value(v: &Value) -> String {
    match v {
        Value::Number(n) => n.to_string(),
        Value::String(s) => s.clone(),
        Value::Sequence(s) => format!(
            "[{}]",
            s.iter().map(describe_value).collect::<Vec<_>>().join(", ")
        ),
        other => describe(other),
    }
}

fn describe_combo(combo: &[(String, Option<Value>)]) -> String {
    combo
        .iter()
        .map(|(k, v)| match v {
            Some(v) => format!("{k} = {}", describe_value(v)),
            None => format!("{k} = none"),
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// Name the element of a list an error is about (when there is more than one).
fn element_error(mut e: InputError, i: usize, n: usize) -> InputError {
    if n > 1 {
        e.message = format!("value {} of {}: {}", i + 1, n, e.message);
    }
    e
}

fn compensator_label(v: &Value, c: Option<&CompensatorSpec>) -> String {
    let Some(c) = c else {
        return "none".to_string();
    };
    let band_given = matches!(v, Value::Mapping(m) if m.contains_key("band_hz"));
    if band_given {
        format!(
            "order {}, {}-{} Hz",
            c.order,
            fmt_num(c.band_hz[0]),
            fmt_num(c.band_hz[1])
        )
    } else {
        format!("order {}", c.order)
    }
}

/// Labels made unique by a `#k` suffix (k: 1-based position) where they repeat.
fn unique_labels(labels: Vec<String>) -> Vec<String> {
    labels
        .iter()
        .enumerate()
        .map(|(i, l)| {
            if labels.iter().filter(|x| *x == l).count() > 1 {
                format!("{l} #{}", i + 1)
            } else {
                l.clone()
            }
        })
        .collect()
}

/// Emit a JSON value as YAML (the format of `design.yaml`). Key order is the value's own
/// (serde_json with `preserve_order`), numbers in shortest round-trip form: deterministic,
/// and read back exactly by `parse_design`.
pub fn to_yaml(v: &serde_json::Value) -> String {
    serde_yaml::to_string(v).unwrap_or_else(|e| format!("# could not emit YAML: {e}\n"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(text: &str, path: &str) -> Option<usize> {
        let p: Vec<String> = path.split('.').map(str::to_string).collect();
        Locator::new(text).line(&p)
    }

    #[test]
    fn locates_block_and_flow_keys() {
        let text = "# comment\nname: x   # a comment\ngyro:\n  A: 1 # c\n  \"H\": 2\nloop: {K: 1, T1: 2,\n   T2: 3}\nsearch:\n  K: [1, 2]\n  T1:\n    - 1\n    - 2\n";
        assert_eq!(line(text, "name"), Some(2));
        assert_eq!(line(text, "gyro"), Some(3));
        assert_eq!(line(text, "gyro.A"), Some(4));
        assert_eq!(line(text, "gyro.H"), Some(5));
        assert_eq!(line(text, "loop.K"), Some(6));
        assert_eq!(line(text, "loop.T2"), Some(7));
        assert_eq!(line(text, "search.T1"), Some(10));
        // Not found: the deepest ancestor's line, or None.
        assert_eq!(line(text, "loop.T3"), Some(6));
        assert_eq!(line(text, "nothing"), None);
        assert_eq!(line("", "a.b"), None);
        let flow = "---\n{name: x, loop: {K: 1,\n  T1: 2}}\n";
        assert_eq!(line(flow, "loop.T1"), Some(3));
        let nested = "a:\n  b: {c: {d: 1}}\n  e:\n    f: 1\ng: 2\n";
        assert_eq!(line(nested, "a.b.c.d"), Some(2));
        assert_eq!(line(nested, "a.e.f"), Some(4));
        assert_eq!(line(nested, "g"), Some(5));
    }

    #[test]
    fn locator_never_panics_on_odd_text() {
        for text in [
            "{",
            "}",
            "a: {",
            "a: [",
            "'",
            "\"",
            "a: 'x",
            ": :",
            "- a\n- b",
            "\u{feff}a: 1",
            "a: \"é#\" #ü",
            "k: &x !t {b: 1}",
            "a:\n\tb: 1",
            "? a\n: b",
            "\"a\\",
            "a: {\"b\"",
        ] {
            for p in ["a", "a.b", "k.b", "b"] {
                let _ = line(text, p);
            }
        }
        assert_eq!(line("k: &x !t {b: 1}", "k.b"), Some(1));
    }

    #[test]
    fn hurwitz() {
        assert!(check_hurwitz(&[1.0]).is_ok());
        assert!(check_hurwitz(&[5.3e-4, 1.0]).is_ok());
        assert!(check_hurwitz(&[1.0, 2.0, 1.0]).is_ok());
        assert!(check_hurwitz(&[1.0, -1.0]).is_err());
        assert!(check_hurwitz(&[1.0, 0.0, 1.0]).is_err());
        assert!(check_hurwitz(&[1.0, 1.0, 0.0]).is_err());
        assert!(check_hurwitz(&[1e-300, 1e300]).is_err());
    }
}
