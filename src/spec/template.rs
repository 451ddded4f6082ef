//! What `dtg-synth init` prints (a commented spec, or a small sweep file, that synthesizes
//! as it is) and the key reference of `dtg-synth --help`. Both are generated from the
//! spec's own tables — the [`Requirement`] enum (keys, units, kinds, labels), the ranges
//! of [`crate::spec::ranges`] and the defaults the parser applies — so keys, units and
//! defaults cannot drift from the parser.

use crate::model::{catalog, Gyro};
use crate::spec::ranges::{self, fmt_num, limit_bounds, Range};
use crate::spec::requirement::CROSS_ERROR_PARAMETER_KEYS;
use crate::spec::{
    CompensatorSpec, Objective, Requirement, SearchBounds, DEFAULT_CROSS_ERROR_AT_HZ,
    DEFAULT_SETTLING_BAND_PCT,
};

/// (key, documentation) of the cross-error parameters (`CROSS_ERROR_PARAMETER_KEYS`).
fn cross_error_parameters() -> [(&'static str, String); 2] {
    let [at, band] = CROSS_ERROR_PARAMETER_KEYS;
    [
        (
            at,
            format!(
                "Hz, in {}: frequency of cross_error_pct (default {})",
                interval(ranges::FREQUENCY, false),
                fmt_num(DEFAULT_CROSS_ERROR_AT_HZ)
            ),
        ),
        (
            band,
            "[lo, hi] Hz, 0 <= lo < hi: cross_error_pct must hold over this band \
             (default: none)"
                .to_string(),
        ),
    ]
}

/// The requirements the template states (the others are written commented out): a
/// bandwidth every catalog loop of Table 1 has (53 to 199 Hz), the classical margins and
/// peak, the robustness of the coupled loop, without which the optimizer drives a design
/// to a fragile corner (disk margin ~20°, |S| peaks ~9 dB), and settling to
/// [`TEMPLATE_SETTLING_BAND_PCT`], without which the least cross error ends with a slow
/// integrator (T1 on its bound, or a step creeping to 0.1 % for ~0.6 s).
const TEMPLATE_ACTIVE: [Requirement; 7] = [
    Requirement::BandwidthHz,
    Requirement::SettlingTimeS,
    Requirement::GainMarginDb,
    Requirement::PhaseMarginDeg,
    Requirement::PeakDb,
    Requirement::DiskMarginDeg,
    Requirement::SensitivityPeakDb,
];

/// The settling band the template states with its settling time, % of the final value.
pub const TEMPLATE_SETTLING_BAND_PCT: f64 = 0.1;

/// The value the template writes for a requirement (active or commented out): a moderate
/// level of each, valid all together.
fn example_limit(r: Requirement) -> f64 {
    match r {
        Requirement::Stable => 0.0,
        Requirement::BandwidthHz => 50.0,
        Requirement::GainMarginDb | Requirement::SimultaneousGainMarginDb => 6.0,
        Requirement::PhaseMarginDeg | Requirement::SimultaneousPhaseMarginDeg => 35.0,
        Requirement::CrossErrorPct => 5.0,
        Requirement::PeakDb => 3.5,
        Requirement::OvershootPct => 20.0,
        Requirement::DiskMarginDb => 4.0,
        Requirement::DiskMarginDeg => 30.0,
        Requirement::SensitivityPeakDb | Requirement::ComplementaryPeakDb => 6.0,
        Requirement::MinDamping => 0.3,
        Requirement::MinDecayRatePerS => 5.0,
        Requirement::SettlingTimeS => 0.2,
        Requirement::RateNoiseDpsRms => 0.01,
        Requirement::RateRangeDps => 100.0,
    }
}

/// A number as YAML 1.1 and 1.2 readers read it back as a float (`5.0e-4`, not `5e-4`).
fn yaml_num(x: f64) -> String {
    let s = fmt_num(x);
    if s.contains('e') {
        crate::util::fmt::yaml_float_text(&s)
    } else {
        s
    }
}

fn unit_or(u: &str, none: &str) -> String {
    if u.is_empty() {
        none.to_string()
    } else {
        u.to_string()
    }
}

/// "[lo, hi]" or "[lo, hi)" of a range.
fn interval(r: Range, hi_excluded: bool) -> String {
    format!(
        "[{}, {}{}",
        fmt_num(r.lo),
        fmt_num(r.hi),
        if hi_excluded { ")" } else { "]" }
    )
}

/// One line of documentation per requirement key: "min, dB, in [0, 200]: gain margin
/// (loop-at-a-time)".
pub fn requirement_doc(r: Requirement) -> String {
    let (b, hi_excluded) = limit_bounds(r);
    format!(
        "{}, {}, in {}: {}",
        r.kind().as_str(),
        unit_or(r.unit(), "no unit"),
        interval(b, hi_excluded),
        r.label()
    )
}

/// Name of the spec `init` writes for a gyro: its catalog name in lower case without
/// spaces, '-' or '_' ("MG-4" -> "mg4", "KIND 05-91" -> "kind0591").
pub fn spec_name_of(gyro: &str) -> String {
    gyro.chars()
        .filter(|c| !matches!(c, ' ' | '-' | '_'))
        .flat_map(char::to_lowercase)
        .collect()
}

/// A gyro name the catalog does not hold; its Display lists the catalog.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownGyro {
    pub name: String,
}

impl std::fmt::Display for UnknownGyro {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "unknown gyro {:?} (catalog: {})",
            self.name,
            catalog::names().join(", ")
        )
    }
}

impl std::error::Error for UnknownGyro {}

/// A catalog gyro by name.
pub fn catalog_gyro(name: &str) -> Result<Gyro, UnknownGyro> {
    catalog::find(name)
        .map(|e| e.gyro)
        .ok_or_else(|| UnknownGyro {
            name: name.to_string(),
        })
}

/// Aligned `key: value  # comment` line, commented out if `active` is false (a key of
/// a commented-out section as `#   key: value`, so that deleting every `# ` restores it).
fn line(indent: usize, active: bool, key: &str, value: &str, comment: &str) -> String {
    let body = format!("{}{key}: {value}", if active { "" } else { "# " });
    format!("{}{body:<34} # {comment}\n", " ".repeat(indent))
}

/// A key of a commented-out section: `#   key: value  # comment`.
fn sub_line(key: &str, value: &str, comment: &str) -> String {
    format!("{:<36} # {comment}\n", format!("#   {key}: {value}"))
}

/// The `requirements:` section: every key, the template's requirements active.
fn requirements_section(active: &[Requirement]) -> String {
    let mut s = String::from(
        "requirements:                      # every requirement is optional; a commented-out \
         one is not required\n",
    );
    for r in Requirement::STATED {
        let on = active.contains(&r);
        s += &line(
            2,
            on,
            r.key(),
            &yaml_num(example_limit(r)),
            &requirement_doc(r),
        );
        if r == Requirement::CrossErrorPct {
            let [(at, at_doc), (band, band_doc)] = cross_error_parameters();
            s += &line(2, false, at, &yaml_num(DEFAULT_CROSS_ERROR_AT_HZ), &at_doc);
            s += &line(2, false, band, "[1.0, 30.0]", &band_doc);
        }
        if r == Requirement::SettlingTimeS {
            let (key, doc) = settling_parameter();
            let band = if on {
                TEMPLATE_SETTLING_BAND_PCT
            } else {
                DEFAULT_SETTLING_BAND_PCT
            };
            s += &line(2, on, key, &yaml_num(band), &doc);
        }
    }
    s
}

/// The key that qualifies `settling_time_s` and its doc line.
fn settling_parameter() -> (&'static str, String) {
    let r = ranges::SETTLING_BAND_PCT;
    (
        crate::spec::requirement::SETTLING_PARAMETER_KEY,
        format!(
            "{}; band of settling_time_s, ± of the final value (default {}; in [{}, {}])",
            r.unit,
            fmt_num(DEFAULT_SETTLING_BAND_PCT),
            fmt_num(r.lo),
            fmt_num(r.hi)
        ),
    )
}

/// The `search:`, `objective:`, `compensator:` and `tolerances:` sections (defaults
/// written out, the optional blocks commented out).
fn other_sections(gyro: &Gyro) -> String {
    let b = SearchBounds::default_for(gyro);
    let pair = |p: [f64; 2]| format!("[{}, {}]", yaml_num(p[0]), yaml_num(p[1]));
    let mut s = String::from(
        "# search:                          # bounds [min, max] of the loop parameters \
         (default as below)\n",
    );
    s += &sub_line(
        "K",
        &pair(b.k.map(|k| crate::util::fmt::sig_trimmed(k, 6).parse().unwrap_or(k))),
        &format!(
            "{}; default 0.1 to 10 times the gyro's catalog gain",
            ranges::LOOP_GAIN.unit
        ),
    );
    for name in ["T1", "T2"] {
        let r = b.range(name).expect("a paper-loop parameter");
        s += &sub_line(name, &pair(r), ranges::TIME_CONSTANT.unit);
    }
    let names: Vec<&str> = Objective::ALL.iter().map(|o| o.name()).collect();
    s += &line(
        0,
        true,
        "objective",
        Objective::DEFAULT.name(),
        &format!(
            "one of {}; default {}",
            names.join(", "),
            Objective::DEFAULT.name()
        ),
    );
    s += "# compensator:                     # decoupling compensator C(s) (default: none)\n";
    s += &sub_line(
        "order",
        &CompensatorSpec::DEFAULT_ORDER.to_string(),
        "degree of C(s), 1 to 4",
    );
    s += &sub_line(
        "band_hz",
        &format!(
            "[{}, {}]",
            yaml_num(CompensatorSpec::DEFAULT_BAND_LO_HZ),
            yaml_num(DEFAULT_CROSS_ERROR_AT_HZ)
        ),
        "Hz; band of the minimized cross error (default [0.1, cross_error_at_hz])",
    );
    s += &sub_line(
        "max_gain_db",
        &yaml_num(CompensatorSpec::DEFAULT_MAX_GAIN_DB),
        &format!(
            "dB, in {}: bound on |C| at high frequency",
            interval(ranges::COMPENSATOR_GAIN_DB, false)
        ),
    );
    s += &sub_line(
        "main_tolerance_pct",
        &yaml_num(CompensatorSpec::DEFAULT_MAIN_TOLERANCE_PCT),
        &format!(
            "%, in {}: allowed change of the main channel in the band",
            interval(ranges::MAIN_TOLERANCE_PCT, false)
        ),
    );
    s += &sub_line(
        "sample_rate_hz",
        "2000",
        "Hz; also write the discrete (Tustin) form (default: none)",
    );
    s += "# tolerances:                      # robust synthesis over a parameter box (default: \
          none)\n";
    for key in ["A_pct", "H_pct", "K_pct"] {
        s += &sub_line(key, "5", "%, in [0, 50): relative spread (default 0)");
    }
    s += "# electronics:                     # pickoff noise, converters, torquer limit \
          (default: none)\n";
    for (key, value, doc) in ELECTRONICS_LINES {
        s += &sub_line(key, value, doc);
    }
    s
}

/// The template's `electronics:` lines: key, example value, what it is.
const ELECTRONICS_LINES: [(&str, &str, &str); 6] = [
    (
        "pickoff_noise_rad_per_rthz",
        "5.0e-8",
        "rad/√Hz, white, each axis, in [1e-15, 1e-2]",
    ),
    (
        "adc_bits",
        "16",
        "bits of the pickoff's ADC, 1 to 32 (enters on a sampled loop)",
    ),
    (
        "adc_range_rad",
        "2.0e-3",
        "rad, ± full scale at the angle (or adc_range_v, V at the pickoff)",
    ),
    (
        "dac_bits",
        "16",
        "bits of the torque DAC over ± the torque limit",
    ),
    (
        "torquer_current_limit_a",
        "0.35",
        "A, times torquer_gain (or torque_limit_nm, N·m)",
    ),
    (
        "noise_band_hz",
        "[0.1, 100]",
        "[lo, hi] Hz, 0 < lo < hi: the band of rate_noise_dps_rms",
    ),
];

/// The gyro of a template: a catalog gyro (written by its name) or an inline one
/// (written as a table of its parameters).
#[derive(Debug, Clone, PartialEq)]
pub enum TemplateGyro {
    Catalog(Gyro),
    Inline(Gyro),
}

impl TemplateGyro {
    pub fn gyro(&self) -> &Gyro {
        match self {
            TemplateGyro::Catalog(g) | TemplateGyro::Inline(g) => g,
        }
    }

    /// The spec name when no file names it: the gyro's name as [`spec_name_of`] makes it
    /// ("MG-4" -> "mg4"), other characters than a spec name's as `_`.
    pub fn default_name(&self) -> String {
        spec_name_from(&spec_name_of(&self.gyro().name), "my_gyro")
    }
}

/// A spec name made of any text (`init --out FILE`: the file's stem): other characters
/// than letters, digits, '.', '_' and '-' as `_` ([`crate::spec::validate::name_from`]),
/// `fallback` where that is no valid spec name.
pub fn spec_name_from(text: &str, fallback: &str) -> String {
    let n: String = crate::spec::validate::name_from(text, fallback)
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-') {
                c
            } else {
                '_'
            }
        })
        .collect();
    if crate::spec::validate::check_spec_name(&n).is_ok() {
        n
    } else {
        fallback.to_string()
    }
}

/// The spec name `init --out FILE` writes: FILE's stem ([`spec_name_from`]), so the
/// output folder `results/<name>/` is the file's own and no other spec's.
pub fn spec_name_of_file(file: &std::path::Path, fallback: &str) -> String {
    let stem = file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    spec_name_from(&stem, fallback)
}

/// A number as a template writes a gyro parameter: the shortest text that reads back
/// as the same f64, as a YAML float.
fn exact_num(x: f64) -> String {
    let s = format!("{x:?}");
    if s.contains('e') {
        crate::util::fmt::yaml_float_text(&s)
    } else {
        s
    }
}

/// A gyro name as a YAML double-quoted string (JSON's quoting, which YAML reads alike).
fn yaml_str(s: &str) -> String {
    serde_json::to_string(s).unwrap_or_else(|_| "\"inline\"".into())
}

/// The `gyro:` lines of a spec template.
fn gyro_lines(g: &TemplateGyro) -> String {
    match g {
        TemplateGyro::Catalog(gyro) => line(
            0,
            true,
            "gyro",
            &format!("{:?}", gyro.name),
            &format!(
                "catalog: {}; or an inline table (see `dtg-synth --help`)",
                catalog::names().join(", ")
            ),
        ),
        TemplateGyro::Inline(gyro) => {
            let mut s = line(
                0,
                true,
                "gyro",
                "",
                &format!(
                    "inline; or a catalog name ({})",
                    catalog::names().join(", ")
                ),
            );
            s += &line(
                2,
                true,
                "name",
                &yaml_str(&gyro.name),
                "names the gyro in reports",
            );
            for (key, x, r, what) in [
                (
                    "A",
                    gyro.a,
                    ranges::INERTIA,
                    "equatorial moment of inertia of the rotor",
                ),
                (
                    "H",
                    gyro.h,
                    ranges::MOMENTUM,
                    "angular momentum of the rotor",
                ),
                (
                    "angle_sensor_gain",
                    gyro.angle_sensor_gain,
                    ranges::ANGLE_SENSOR_GAIN,
                    "angle-sensor gain K_as",
                ),
                (
                    "torquer_gain",
                    gyro.torquer_gain,
                    ranges::TORQUER_GAIN,
                    "torquer gain K_tq",
                ),
                (
                    "amplifier_gain",
                    gyro.amplifier_gain,
                    ranges::AMPLIFIER_GAIN,
                    "amplifier gain K_amp of a reference loop (sets the default K search)",
                ),
            ] {
                s += &line(2, true, key, &exact_num(x), &format!("{}, {what}", r.unit));
            }
            match gyro.rate_range_dps {
                Some(w) => {
                    s += &line(
                        2,
                        true,
                        "rate_range_dps",
                        &exact_num(w),
                        &format!("{}, measuring range (optional)", ranges::RATE_RANGE.unit),
                    )
                }
                None => {
                    s += &line(
                        2,
                        false,
                        "rate_range_dps",
                        "150",
                        &format!("{}, measuring range (optional)", ranges::RATE_RANGE.unit),
                    )
                }
            }
            s
        }
    }
}

/// A commented synthesis spec for a catalog gyro: every key, with its unit, range and
/// default; it synthesizes as it is (`dtg-synth FILE`).
pub fn spec_template(gyro_name: &str) -> Result<String, UnknownGyro> {
    let g = TemplateGyro::Catalog(catalog_gyro(gyro_name)?);
    Ok(spec_template_for(&g, &g.default_name(), None))
}

/// [`spec_template`] for any gyro, naming the spec `name` (a valid spec name); `file`:
/// the path it is written to, for its header.
pub fn spec_template_for(g: &TemplateGyro, name: &str, file: Option<&str>) -> String {
    let gyro = g.gyro();
    let run = file
        .map(|f| crate::util::quote::shell_comment(&crate::util::quote::shell_word(f)))
        .unwrap_or_else(|| format!("{name}.yaml"));
    let written_by = match g {
        TemplateGyro::Catalog(_) => format!(
            "`dtg-synth init --gyro {}`",
            crate::util::quote::shell_comment(&crate::util::quote::shell_word(&gyro.name))
        ),
        TemplateGyro::Inline(_) => "`dtg-synth init` with an inline gyro".to_string(),
    };
    let limits_note = match g {
        TemplateGyro::Catalog(_) => "",
        TemplateGyro::Inline(_) => {
            "# The requirements below are levels every catalog gyro meets; a gyro of your own\n\
             # may miss some (exit 2): the summary then says which bind.\n"
        }
    };
    let mut s = format!(
        "# dtg-synth synthesis spec for {g} (written by {written_by}).\n\
         # Synthesize: dtg-synth {run} [--out DIR]   (default output: results/{name}/)\n\
         # Exit codes: 0 every requirement met, 1 input error, 2 some requirement not met.\n\
         # Uncomment a line to state that requirement; `min` keys are lower bounds, `max`\n\
         # keys upper bounds.\n{limits_note}",
        g = crate::util::quote::shell_comment(&gyro.name),
    );
    s += &line(
        0,
        true,
        "name",
        name,
        "names the output folder (letters, digits, '.', '_', '-')",
    );
    s += &gyro_lines(g);
    s += &requirements_section(&TEMPLATE_ACTIVE);
    s += &other_sections(gyro);
    s
}

/// A small sweep file for a catalog gyro (two specs: two gain-margin levels), with the
/// sweep format in comments; `dtg-synth sweep FILE` runs it.
pub fn sweep_template(gyro_name: &str) -> Result<String, UnknownGyro> {
    let g = TemplateGyro::Catalog(catalog_gyro(gyro_name)?);
    let name = format!("{}_sweep", g.default_name());
    Ok(sweep_template_for(&g, &name, None))
}

/// [`sweep_template`] for any gyro, naming the sweep `name`; `file`: where it is written.
pub fn sweep_template_for(g: &TemplateGyro, name: &str, file: Option<&str>) -> String {
    let gyro = g.gyro();
    let run = file
        .map(|f| crate::util::quote::shell_comment(&crate::util::quote::shell_word(f)))
        .unwrap_or_else(|| format!("{name}.yaml"));
    let mut s = format!(
        "# dtg-synth sweep file for {g} (written by `dtg-synth init --sweep`).\n\
         # Run: dtg-synth sweep {run} [--out DIR] [--jobs N]   (default output:\n\
         # results/sweeps/{name}/). The keys of a spec (`dtg-synth init` prints one), with\n\
         # `gyros` (a list, or `all`) instead of `gyro`; any requirement, search, objective,\n\
         # compensator or tolerances key may give a list of values, and the specs are the\n\
         # product of all the lists:\n\
         #   a list:              gain_margin_db: [6, 10]      (`none`: no requirement)\n\
         #   a linear range:      bandwidth_hz: {{from: 20, to: 100, steps: 5}}\n\
         #   a geometric range:   cross_error_pct: {{from: 1, to: 16, steps: 5, log: true}}\n\
         #   pairs [min, max]:    search: {{T2: [[3.0e-5, 5.0e-3], [1.0e-4, 2.0e-3]]}}\n",
        g = crate::util::quote::shell_comment(&gyro.name),
    );
    s += &line(0, true, "name", name, "names the output folder");
    let gyros = match g {
        TemplateGyro::Catalog(_) => format!("[{:?}]", gyro.name),
        TemplateGyro::Inline(_) => {
            let mut t = format!(
                "[{{name: {}, A: {}, H: {}, angle_sensor_gain: {}, torquer_gain: {}, \
                 amplifier_gain: {}",
                yaml_str(&gyro.name),
                exact_num(gyro.a),
                exact_num(gyro.h),
                exact_num(gyro.angle_sensor_gain),
                exact_num(gyro.torquer_gain),
                exact_num(gyro.amplifier_gain)
            );
            if let Some(w) = gyro.rate_range_dps {
                t += &format!(", rate_range_dps: {}", exact_num(w));
            }
            t + "}]"
        }
    };
    s += &line(
        0,
        true,
        "gyros",
        &gyros,
        &format!("a list, or `all` ({})", catalog::names().join(", ")),
    );
    s += "requirements:\n";
    for r in TEMPLATE_ACTIVE {
        let v = if r == Requirement::GainMarginDb {
            format!("[{}, {}]", yaml_num(example_limit(r)), yaml_num(10.0))
        } else {
            yaml_num(example_limit(r))
        };
        s += &line(2, true, r.key(), &v, &requirement_doc(r));
        if r == Requirement::SettlingTimeS {
            let (key, doc) = settling_parameter();
            s += &line(2, true, key, &yaml_num(TEMPLATE_SETTLING_BAND_PCT), &doc);
        }
    }
    s += &line(
        0,
        true,
        "objective",
        Objective::DEFAULT.name(),
        "one value or a list",
    );
    s
}

/// The spec-key reference of `dtg-synth --help`: every key with its unit, range and
/// default.
pub fn keys_help() -> String {
    let mut s = String::from(
        "Spec keys (`dtg-synth init [--gyro NAME]` prints a commented spec with all of them):\n\
         \x20 name                     names the output folder results/<name>/ (required)\n",
    );
    s += &format!(
        "  gyro                     catalog name ({}) or an inline table: A [{}], H [{}], \
         angle_sensor_gain [{}], torquer_gain [{}], amplifier_gain [{}], optional \
         rate_range_dps [{}] (required)\n",
        catalog::names().join(", "),
        ranges::INERTIA.unit,
        ranges::MOMENTUM.unit,
        ranges::ANGLE_SENSOR_GAIN.unit,
        ranges::TORQUER_GAIN.unit,
        ranges::AMPLIFIER_GAIN.unit,
        ranges::RATE_RANGE.unit,
    );
    s += "  requirements.<key>       each optional (default: not required):\n";
    for r in Requirement::STATED {
        s += &format!("    {:<30} {}\n", r.key(), requirement_doc(r));
        if r == Requirement::CrossErrorPct {
            for (k, doc) in cross_error_parameters() {
                s += &format!("    {k:<30} {doc}\n");
            }
        }
        if r == Requirement::SettlingTimeS {
            let (k, doc) = settling_parameter();
            s += &format!("    {k:<30} {doc}\n");
        }
    }
    let names: Vec<&str> = Objective::ALL.iter().map(|o| o.name()).collect();
    // T1 and T2 bounds do not depend on the gyro.
    let b = SearchBounds::default_for(&catalog::all()[0].gyro);
    let [t1, t2] = ["T1", "T2"].map(|n| b.range(n).expect("a paper-loop parameter"));
    s += &format!(
        "  search.K, .T1, .T2       [min, max] in {}, {}, {}; default K 0.1 to 10 times the \
         catalog gain, T1 [{}, {}], T2 [{}, {}]\n\
         \x20 objective                {} (default {})\n\
         \x20 compensator              order (default {}), band_hz (default [{}, \
         cross_error_at_hz]), max_gain_db (default {}), main_tolerance_pct (default {}), \
         sample_rate_hz (default none); default: no compensator\n\
         \x20 tolerances               A_pct, H_pct, K_pct, each % in [0, 50) (default 0); \
         default: none\n\
         \x20 electronics              pickoff_noise_rad_per_rthz, adc_bits with adc_range_v \
         or adc_range_rad, dac_bits, torquer_current_limit_a or torque_limit_nm, \
         noise_band_hz; default: none (docs/specs-and-requirements.md)\n",
        ranges::LOOP_GAIN.unit,
        ranges::TIME_CONSTANT.unit,
        ranges::TIME_CONSTANT.unit,
        fmt_num(t1[0]),
        fmt_num(t1[1]),
        fmt_num(t2[0]),
        fmt_num(t2[1]),
        names.join(" | "),
        Objective::DEFAULT.name(),
        CompensatorSpec::DEFAULT_ORDER,
        fmt_num(CompensatorSpec::DEFAULT_BAND_LO_HZ),
        fmt_num(CompensatorSpec::DEFAULT_MAX_GAIN_DB),
        fmt_num(CompensatorSpec::DEFAULT_MAIN_TOLERANCE_PCT),
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_back_as_floats_and_names_are_folder_names() {
        assert_eq!(yaml_num(5e-4), "5.0e-4");
        assert_eq!(yaml_num(3.5e-5), "3.5e-5");
        assert_eq!(yaml_num(0.3), "0.3");
        assert_eq!(yaml_num(20.0), "20");
        assert_eq!(spec_name_of("MG-4"), "mg4");
        assert_eq!(spec_name_of("KIND 05-91"), "kind0591");
        for n in catalog::names() {
            assert!(crate::spec::validate::check_spec_name(&spec_name_of(n)).is_ok());
        }
        assert!(catalog_gyro("nope")
            .unwrap_err()
            .to_string()
            .contains("MG-4"));
    }

    #[test]
    fn every_requirement_key_is_in_the_template_and_the_help_with_its_doc() {
        let t = spec_template("MG-4").unwrap();
        let h = keys_help();
        for r in Requirement::STATED {
            let doc = requirement_doc(r);
            assert!(
                t.contains(&format!("{}: ", r.key())) && t.contains(&doc),
                "{r}"
            );
            assert!(h.contains(r.key()) && h.contains(&doc), "{r}");
            // The example limit of each passes the parser's check for it.
            assert!(ranges::check_limit(r, example_limit(r)).is_ok(), "{r}");
        }
        for k in CROSS_ERROR_PARAMETER_KEYS {
            assert!(t.contains(k) && h.contains(k), "{k}");
        }
    }
}
