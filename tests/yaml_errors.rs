//! Parsing of specs and design files through the public API: valid inputs, defaults, and
//! bad inputs whose errors must name the field, the line and what is wrong.

use dtg_synth::format::yaml::{is_design, parse_design, parse_spec, read_design, read_spec};
use dtg_synth::spec::Requirement;
use dtg_synth::spec::{InputError, Objective, DEFAULT_CROSS_ERROR_AT_HZ};

const DESIGN: &str = "\
name: mg4-catalog
gyro: MG-4
loop: {K: 0.312, T1: 0.015, T2: 0.001}
";

fn spec_err(text: &str) -> InputError {
    match parse_spec("specs/t.yaml", text) {
        Ok(s) => panic!("expected an error, parsed {s:?}"),
        Err(e) => e,
    }
}

fn design_err(text: &str) -> InputError {
    match parse_design("designs/t.yaml", text) {
        Ok(d) => panic!("expected an error, parsed {d:?}"),
        Err(e) => e,
    }
}

/// The error names `field` (None: no field) at `line` and its message contains `phrase`.
#[track_caller]
fn check(e: &InputError, field: Option<&str>, line: Option<usize>, phrase: &str) {
    assert_eq!(e.field.as_deref(), field, "field of: {e}");
    assert_eq!(e.line, line, "line of: {e}");
    assert!(
        e.message.contains(phrase),
        "message {:?} lacks {phrase:?}",
        e.message
    );
    assert!(e.file.ends_with("t.yaml"), "file of: {e}");
}

// ---------------------------------------------------------------------------------------
// Valid inputs
// ---------------------------------------------------------------------------------------

#[test]
fn valid_design_with_catalog_gyro() {
    let d = parse_design("d.yaml", DESIGN).unwrap();
    assert_eq!(d.name, "mg4-catalog");
    assert_eq!(d.gyro.name, "MG-4");
    assert_eq!(d.gyro.a, 5e-7);
    assert_eq!(d.controller.params(), vec![0.312, 0.015, 0.001]);
    assert!(d.compensator.is_none() && d.requirements.is_none());
    // Case-insensitive catalog names.
    let d = parse_design("d.yaml", &DESIGN.replace("MG-4", "gvk-16")).unwrap();
    assert_eq!(d.gyro.name, "GVK-16");
}

#[test]
fn valid_inline_gyro_design_with_compensator_and_output_keys() {
    let text = "\
name: inline-demo
gyro: {A: 5.0e-7, H: 1.5e-3, angle_sensor_gain: 6.0,
       torquer_gain: 1.3e-2, amplifier_gain: 4.0}
loop:
  K: 0.312
  T1: 0.015
  T2: 0.001
compensator:
  num: [4.0e-4, 0.0]
  den: [5.3e-4, 1.0]
requirements: {bandwidth_hz: 60, cross_error_pct: 5}
status: feasible
metrics: {bandwidth_hz: 71.2, cross_error_pct: 3.1}
checks: [{name: pm, ok: true}]
implied_amplifier_gain_a_per_v: 4.0
search_record: {evaluations: 100}
compensator_discrete: {num: [1, 2], den: [1, 3], sample_rate_hz: 10000}
robust: null
catalog_metrics: {}
objective: min_cross_error
spec_file: specs/mg4.yaml
generated_by: dtg-synth 0.1.0
notes: [\"it's fine\"]
infeasibility: none
";
    let d = parse_design("d.yaml", text).unwrap();
    assert_eq!(d.gyro.name, "inline");
    assert_eq!(d.gyro.h, 1.5e-3);
    assert_eq!(d.gyro.rate_range_dps, None);
    assert!((d.gyro.catalog_gain() - 0.312).abs() < 1e-12);
    let c = d.compensator.unwrap();
    assert_eq!((c.num, c.den), (vec![4.0e-4, 0.0], vec![5.3e-4, 1.0]));
    let r = d.requirements.unwrap();
    assert_eq!(r.limit(Requirement::BandwidthHz), Some(60.0));
    assert_eq!(r.cross_error_at_hz, DEFAULT_CROSS_ERROR_AT_HZ);
    assert_eq!(is_design("d.yaml", text), Ok(true));

    // `compensator: none` and a constant C are fine; inline name and range are kept.
    let d = parse_design(
        "d.yaml",
        "gyro: {name: x1, A: 1, H: 2, angle_sensor_gain: 3, torquer_gain: 4, \
         amplifier_gain: 5, rate_range_dps: 150}\nloop: {K: 1, T1: 1, T2: 1}\ncompensator: none\n",
    )
    .unwrap();
    assert!(d.compensator.is_none());
    assert_eq!(
        (d.gyro.name.as_str(), d.gyro.rate_range_dps),
        ("x1", Some(150.0))
    );
    assert_eq!(d.name, "d", "name defaults to the file stem");
    let d = parse_design(
        "d.yaml",
        &format!("{DESIGN}compensator: {{num: [0.5], den: [2]}}\n"),
    );
    assert!(d.unwrap().compensator.is_some());
}

#[test]
fn valid_spec_with_all_keys() {
    let text = "\
name: mg4_full-1.0
gyro: MG-4
requirements:
  bandwidth_hz: 60
  gain_margin_db: 10
  phase_margin_deg: 45
  cross_error_pct: 5
  cross_error_at_hz: 10
  cross_error_band_hz: [0.1, 20]
  peak_db: 3
  overshoot_pct: 25
search:
  K: [0.03, 6.0]
  T1: [5.0e-4, 0.3]
  T2: [3.0e-5, 5.0e-3]
objective: max_phase_margin
compensator: {order: 3, band_hz: [0, 20], max_gain_db: 26, main_tolerance_pct: 2, sample_rate_hz: 10000}
tolerances: {A_pct: 5, H_pct: 2, K_pct: 10}
";
    let s = parse_spec("s.yaml", text).unwrap();
    assert_eq!(s.name, "mg4_full-1.0");
    assert_eq!(s.gyro.name, "MG-4");
    let r = &s.requirements;
    assert_eq!(r.limit(Requirement::BandwidthHz), Some(60.0));
    assert_eq!(r.limit(Requirement::GainMarginDb), Some(10.0));
    assert_eq!(r.limit(Requirement::PhaseMarginDeg), Some(45.0));
    assert_eq!(r.limit(Requirement::CrossErrorPct), Some(5.0));
    assert_eq!(r.cross_error_at_hz, 10.0);
    assert_eq!(r.cross_error_band_hz, Some([0.1, 20.0]));
    assert_eq!(r.limit(Requirement::PeakDb), Some(3.0));
    assert_eq!(r.limit(Requirement::OvershootPct), Some(25.0));
    assert_eq!(s.search.k, [0.03, 6.0]);
    assert_eq!(s.search.t1, [5.0e-4, 0.3]);
    assert_eq!(s.search.t2, [3.0e-5, 5.0e-3]);
    assert_eq!(s.objective, Objective::MaxPhaseMargin);
    let c = s.compensator.unwrap();
    assert_eq!(c.order, 3);
    assert_eq!(c.band_hz, [0.0, 20.0]);
    assert_eq!(c.max_gain_db, 26.0);
    assert_eq!(c.main_tolerance_pct, 2.0);
    assert_eq!(c.sample_rate_hz, Some(10000.0));
    let t = s.tolerances.unwrap();
    assert_eq!((t.a_pct, t.h_pct, t.k_pct), (5.0, 2.0, 10.0));
    assert_eq!(is_design("s.yaml", text), Ok(false));
}

#[test]
fn spec_defaults() {
    let s = parse_spec("s.yaml", "name: mg4\ngyro: MG-4\n").unwrap();
    let k = 0.312;
    assert!((s.search.k[0] - 0.1 * k).abs() < 1e-12 && (s.search.k[1] - 10.0 * k).abs() < 1e-12);
    assert_eq!(s.search.t1, [5e-4, 0.3]);
    assert_eq!(s.search.t2, [3e-5, 5e-3]);
    assert_eq!(s.requirements.cross_error_at_hz, 20.0);
    assert_eq!(s.requirements.limit(Requirement::BandwidthHz), None);
    assert_eq!(s.objective, Objective::MinCrossError);
    assert!(s.compensator.is_none() && s.tolerances.is_none());

    // Per-key search defaults; compensator and tolerance defaults.
    let s = parse_spec(
        "s.yaml",
        "name: a\ngyro: MG-4\nrequirements: {cross_error_at_hz: 30}\nsearch:\n  T2: [1.0e-4, 1.0e-3]\n\
         compensator: {}\ntolerances: {K_pct: 3}\nobjective: min_gain\n",
    )
    .unwrap();
    assert!((s.search.k[1] - 3.12).abs() < 1e-12);
    assert_eq!(s.search.t1, [5e-4, 0.3]);
    assert_eq!(s.search.t2, [1e-4, 1e-3]);
    assert_eq!(s.objective, Objective::MinGain);
    let c = s.compensator.unwrap();
    assert_eq!((c.order, c.band_hz, c.max_gain_db), (2, [0.1, 30.0], 20.0));
    assert_eq!((c.main_tolerance_pct, c.sample_rate_hz), (1.0, None));
    let t = s.tolerances.unwrap();
    assert_eq!((t.a_pct, t.h_pct, t.k_pct), (0.0, 0.0, 3.0));
    let s = parse_spec("s.yaml", "name: a\ngyro: MG-4\ncompensator: none\n").unwrap();
    assert!(s.compensator.is_none());
}

// ---------------------------------------------------------------------------------------
// Malformed YAML and the top level
// ---------------------------------------------------------------------------------------

#[test]
fn malformed_yaml_keeps_serde_yaml_message_and_line() {
    let e = design_err("name: x\ngyro: MG-4\nloop: {K: 0.3, T1: 0.01\nfoo: 1\n");
    check(&e, None, Some(4), "while parsing a flow mapping");
    let e = spec_err("name: x\ngyro: MG-4\n  search: 1\n");
    check(&e, None, Some(3), "mapping values are not allowed");
}

#[test]
fn duplicate_key_is_reported() {
    let e = design_err("name: x\ngyro: MG-4\nloop:\n  K: 0.3\n  K: 0.4\n  T1: 1\n  T2: 1\n");
    check(&e, None, Some(5), "duplicate entry with key \"K\"");
    assert!(e.message.contains("repeated at line 5"), "{e}");
    let e = design_err("name: x\ngyro: MG-4\nloop: {K: 1, T1: 1, T2: 1}\nname: y\n");
    check(&e, None, Some(4), "duplicate entry with key \"name\"");
    let e = design_err("name: x\ngyro: MG-4\nloop: {K: 1, T1: 1,\n  T1: 2, T2: 1}\n");
    check(&e, None, Some(4), "duplicate entry with key \"T1\"");
}

#[test]
fn empty_and_non_mapping_top_level() {
    check(&spec_err(""), None, None, "empty file");
    check(&design_err("# only a comment\n"), None, None, "empty file");
    check(
        &spec_err("# c\n- a\n- b\n"),
        None,
        Some(2),
        "top level must be a mapping",
    );
    check(
        &design_err("42\n"),
        None,
        Some(1),
        "top level must be a mapping",
    );
    assert!(is_design("x.yaml", "").is_err());
    assert!(is_design("x.yaml", "a: [").is_err());
}

// ---------------------------------------------------------------------------------------
// Unknown keys at every level
// ---------------------------------------------------------------------------------------

#[test]
fn unknown_keys_are_named_at_each_level() {
    let e = design_err(&format!("{DESIGN}colour: red\n"));
    check(
        &e,
        Some("colour"),
        Some(4),
        "unknown key (expected one of name, gyro, loop",
    );
    let e = design_err("name: x\ngyro: MG-4\nloop: {K: 0.3, T1: 0.015, T2: 0.001, T3: 1}\n");
    check(
        &e,
        Some("loop.T3"),
        Some(3),
        "unknown key (expected one of K, T1, T2)",
    );
    let e = design_err(
        "gyro:\n  A: 1\n  H: 1\n  B: 2\n  angle_sensor_gain: 1\nloop: {K: 1, T1: 1, T2: 1}\n",
    );
    check(&e, Some("gyro.B"), Some(4), "unknown key");
    let e = design_err(&format!(
        "{DESIGN}compensator:\n  num: [1]\n  den: [1]\n  zeros: []\n"
    ));
    check(
        &e,
        Some("compensator.zeros"),
        Some(7),
        "expected one of num, den",
    );
    let e = spec_err("name: a\ngyro: MG-4\nrequirements:\n  bandwidth: 60\n");
    check(&e, Some("requirements.bandwidth"), Some(4), "unknown key");
    let e = spec_err("name: a\ngyro: MG-4\nsearch: {K: [1, 2], t1: [1, 2]}\n");
    check(&e, Some("search.t1"), Some(3), "did you mean `T1`?");
    let e = spec_err("name: a\ngyro: MG-4\ntolerances:\n  A_pct: 1\n  B_pct: 2\n");
    check(
        &e,
        Some("tolerances.B_pct"),
        Some(5),
        "expected one of A_pct, H_pct, K_pct",
    );
    let e = spec_err("name: a\ngyro: MG-4\ncompensator: {order: 2, bands: [0, 1]}\n");
    check(&e, Some("compensator.bands"), Some(3), "unknown key");
    // Output-only keys of design files are not accepted in a spec.
    let e = spec_err("name: a\ngyro: MG-4\nstatus: ok\n");
    check(&e, Some("status"), Some(3), "unknown key");
    let e = design_err(&format!("{DESIGN}requirements: {{peak: 3}}\n"));
    check(&e, Some("requirements.peak"), Some(4), "unknown key");
}

// ---------------------------------------------------------------------------------------
// Missing fields and wrong types
// ---------------------------------------------------------------------------------------

#[test]
fn missing_fields_give_the_parent_line() {
    let e = design_err("name: x\ngyro: MG-4\nloop:\n  T1: 0.015\n  T2: 0.001\n");
    check(&e, Some("loop.K"), Some(3), "missing required key `K`");
    let e = design_err("name: x\ngyro: MG-4\n");
    check(&e, Some("loop"), None, "missing required key `loop`");
    let e = spec_err("gyro: MG-4\n");
    check(&e, Some("name"), None, "missing");
    let e = design_err(
        "gyro: {A: 1, H: 1, angle_sensor_gain: 1, torquer_gain: 1}\nloop: {K: 1, T1: 1, T2: 1}\n",
    );
    check(
        &e,
        Some("gyro.amplifier_gain"),
        Some(1),
        "missing required key",
    );
    let e = design_err("name: x\ngyro: MG-4\nloop:\n  K:\n  T1: 1\n  T2: 1\n");
    check(&e, Some("loop.K"), Some(4), "has no value");
    let e = design_err(&format!("{DESIGN}compensator: {{num: [1]}}\n"));
    check(
        &e,
        Some("compensator.den"),
        Some(4),
        "missing required key `den`",
    );
}

#[test]
fn wrong_types_name_field_and_line() {
    let e = design_err("name: x\ngyro: MG-4\nloop:\n  K: abc\n  T1: 1\n  T2: 1\n");
    check(
        &e,
        Some("loop.K"),
        Some(4),
        "expected a number, found the string \"abc\"",
    );
    let e = design_err("name: x\ngyro: MG-4\nloop: {K: 1, T1: \"0.3\", T2: 1}\n");
    check(&e, Some("loop.T1"), Some(3), "remove the quotes");
    let e = spec_err("name: a\ngyro: MG-4\nsearch:\n  T2: [1, 2]\n  K: [0.1, 1, 2]\n");
    check(&e, Some("search.K"), Some(5), "found a list of 3 items");
    let e = spec_err("name: a\ngyro: MG-4\nsearch:\n  T1: {min: 1, max: 2}\n");
    check(
        &e,
        Some("search.T1"),
        Some(4),
        "expected a list [min, max] of 2 numbers, found a mapping",
    );
    let e = spec_err("name: a\ngyro: MG-4\nsearch:\n  T1: [1, x]\n");
    check(
        &e,
        Some("search.T1"),
        Some(4),
        "max (element 2): expected a number",
    );
    let e = design_err("name: x\ngyro: MG-4\nloop: [0.3, 0.01, 0.001]\n");
    check(
        &e,
        Some("loop"),
        Some(3),
        "expected a mapping with keys K, T1, T2, found a list",
    );
    let e = design_err("name: x\ngyro: 5\nloop: {K: 1, T1: 1, T2: 1}\n");
    check(&e, Some("gyro"), Some(2), "expected a catalog gyro name");
    let e = spec_err("name: a\ngyro: MG-4\nrequirements:\n  bandwidth_hz: true\n");
    check(
        &e,
        Some("requirements.bandwidth_hz"),
        Some(4),
        "found a boolean",
    );
    let e = spec_err("name: 12\ngyro: MG-4\n");
    check(&e, Some("name"), Some(1), "expected a string");
    let e = design_err(&format!(
        "{DESIGN}compensator:\n  num: [1, zero]\n  den: [1, 1]\n"
    ));
    check(
        &e,
        Some("compensator.num"),
        Some(5),
        "element 2: expected a number",
    );
    let e = design_err(&format!("{DESIGN}compensator: {{num: 1, den: [1]}}\n"));
    check(
        &e,
        Some("compensator.num"),
        Some(4),
        "expected a list of coefficients",
    );
    let e = spec_err("name: a\ngyro: MG-4\ncompensator: {order: 2.5}\n");
    check(
        &e,
        Some("compensator.order"),
        Some(3),
        "integer from 1 to 4",
    );
}

// ---------------------------------------------------------------------------------------
// Values out of range
// ---------------------------------------------------------------------------------------

#[test]
fn non_positive_and_non_finite_values() {
    let inline = |a: &str, h: &str| {
        format!(
            "name: x\ngyro:\n  A: {a}\n  H: {h}\n  angle_sensor_gain: 6\n  torquer_gain: 1.3e-2\n  \
             amplifier_gain: 4\nloop: {{K: 0.3, T1: 0.01, T2: 0.001}}\n"
        )
    };
    check(
        &design_err(&inline("-5.0e-7", "1.5e-3")),
        Some("gyro.A"),
        Some(3),
        "must be > 0, found -5e-7",
    );
    check(
        &design_err(&inline("5.0e-7", "0")),
        Some("gyro.H"),
        Some(4),
        "must be > 0, found 0",
    );
    check(
        &design_err(&inline(".nan", "1")),
        Some("gyro.A"),
        Some(3),
        "finite",
    );
    check(
        &design_err(&inline("1", ".inf")),
        Some("gyro.H"),
        Some(4),
        "must be a finite number, found inf",
    );
    let e = design_err("name: x\ngyro: MG-4\nloop: {K: 0.3, T1: .nan, T2: 0.001}\n");
    check(
        &e,
        Some("loop.T1"),
        Some(3),
        "must be a finite number, found NaN",
    );
    let e = design_err("name: x\ngyro: MG-4\nloop:\n  K: 0.3\n  T1: 0.01\n  T2: -.inf\n");
    check(&e, Some("loop.T2"), Some(6), "finite");
    // A flow mapping over several lines: the line of the key itself.
    let e = design_err(
        "name: x\ngyro: {A: 5.0e-7, H: 1.5e-3, angle_sensor_gain: 6.0,\n       \
         torquer_gain: -1.3e-2, amplifier_gain: 4.0}\nloop: {K: 1, T1: 1, T2: 1}\n",
    );
    check(
        &e,
        Some("gyro.torquer_gain"),
        Some(3),
        "must be > 0, found -0.013",
    );
    let e = design_err("name: x\ngyro: MG-4\nloop: {K: 0, T1: 0.01, T2: 0.001}\n");
    check(&e, Some("loop.K"), Some(3), "must be > 0");
    let e = spec_err("name: a\ngyro: MG-4\nsearch:\n  K: [6.0, 0.03]\n");
    check(&e, Some("search.K"), Some(4), "min 6 > max 0.03");
    let e = spec_err("name: a\ngyro: MG-4\nsearch: {T2: [0, 1.0e-3]}\n");
    check(&e, Some("search.T2"), Some(3), "min must be > 0");
    let e = spec_err("name: a\ngyro: MG-4\nsearch: {T1: [1.0e-3, .inf]}\n");
    check(&e, Some("search.T1"), Some(3), "finite");
}

#[test]
fn requirement_ranges_and_contradictions() {
    let req = |body: &str| spec_err(&format!("name: a\ngyro: MG-4\nrequirements:\n{body}"));
    check(
        &req("  peak_db: -1\n"),
        Some("requirements.peak_db"),
        Some(4),
        "must be >= 0",
    );
    check(
        &req("  phase_margin_deg: 180\n"),
        Some("requirements.phase_margin_deg"),
        Some(4),
        "[0, 180)",
    );
    check(
        &req("  bandwidth_hz: 0\n"),
        Some("requirements.bandwidth_hz"),
        Some(4),
        "> 0",
    );
    check(
        &req("  gain_margin_db: -3\n"),
        Some("requirements.gain_margin_db"),
        Some(4),
        ">= 0",
    );
    check(
        &req("  cross_error_pct: .nan\n"),
        Some("requirements.cross_error_pct"),
        Some(4),
        "finite",
    );
    check(
        &req("  overshoot_pct: -5\n"),
        Some("requirements.overshoot_pct"),
        Some(4),
        ">= 0",
    );
    let e =
        req("  cross_error_pct: 5\n  cross_error_at_hz: 30\n  cross_error_band_hz: [0.1, 20]\n");
    check(
        &e,
        Some("requirements.cross_error_at_hz"),
        Some(5),
        "outside the band",
    );
    let e = req("  cross_error_band_hz: [20, 0.1]\n");
    check(
        &e,
        Some("requirements.cross_error_band_hz"),
        Some(4),
        "empty band",
    );
    let e = req("  cross_error_band_hz: [-1, 10]\n");
    check(
        &e,
        Some("requirements.cross_error_band_hz"),
        Some(4),
        "lower edge must be >= 0",
    );
}

#[test]
fn bad_objective_name_and_gyro() {
    let e = spec_err("name: a\ngyro: MG-4\nobjective: fastest\n");
    check(&e, Some("objective"), Some(3), "unknown objective \"fastest\" (expected one of min_cross_error, max_phase_margin, min_gain)");
    let e = spec_err("name: out/mg4\ngyro: MG-4\n");
    check(&e, Some("name"), Some(1), "invalid name");
    check(
        &spec_err("name: ..\ngyro: MG-4\n"),
        Some("name"),
        Some(1),
        "invalid name",
    );
    check(
        &spec_err("name: \"\"\ngyro: MG-4\n"),
        Some("name"),
        Some(1),
        "must not be empty",
    );
    let e = spec_err("# spec\nname: a\ngyro: MG-5\n");
    check(&e, Some("gyro"), Some(3), "unknown gyro \"MG-5\"");
    assert!(
        e.message.contains("GVK-3, GVK-6, GVK-16, MG-4, KIND 05-91"),
        "{e}"
    );
}

#[test]
fn compensator_validation() {
    let comp = |num: &str, den: &str| {
        design_err(&format!(
            "{DESIGN}compensator:\n  num: {num}\n  den: {den}\n"
        ))
    };
    check(
        &comp("[1, 0, 0]", "[1, 1]"),
        Some("compensator.num"),
        Some(5),
        "improper",
    );
    let e = comp("[1]", "[1, -1]");
    check(
        &e,
        Some("compensator.den"),
        Some(6),
        "unstable compensator: denominator root at s = 1 (1/s)",
    );
    check(
        &comp("[1]", "[1, 0, 4]"),
        Some("compensator.den"),
        Some(6),
        "unstable compensator",
    );
    check(
        &comp("[1]", "[1, 0]"),
        Some("compensator.den"),
        Some(6),
        "root at s = 0",
    );
    check(
        &comp("[1]", "[0, 0]"),
        Some("compensator.den"),
        Some(6),
        "identically zero",
    );
    check(
        &comp("[1]", "[]"),
        Some("compensator.den"),
        Some(6),
        "non-empty",
    );
    check(
        &comp("[1]", "[1, .inf]"),
        Some("compensator.den"),
        Some(6),
        "finite",
    );
    // Leading zeros are dropped before the degree test.
    assert!(parse_design(
        "d.yaml",
        &format!("{DESIGN}compensator: {{num: [0, 0, 1, 0], den: [0, 1, 2]}}\n")
    )
    .is_ok());
    let e = design_err(&format!("{DESIGN}compensator: [1, 2]\n"));
    check(&e, Some("compensator"), Some(4), "or `none`");
}

#[test]
fn compensator_spec_and_tolerance_ranges() {
    let sp = |body: &str| spec_err(&format!("name: a\ngyro: MG-4\n{body}"));
    check(
        &sp("compensator: {order: 5}\n"),
        Some("compensator.order"),
        Some(3),
        "integer from 1 to 4",
    );
    check(
        &sp("compensator: {order: 0}\n"),
        Some("compensator.order"),
        Some(3),
        "integer from 1 to 4",
    );
    let e = sp("compensator:\n  band_hz: [0, 20]\n  sample_rate_hz: 30\n");
    check(
        &e,
        Some("compensator.sample_rate_hz"),
        Some(5),
        "twice the upper edge",
    );
    check(
        &sp("compensator: {band_hz: [0, 0]}\n"),
        Some("compensator.band_hz"),
        Some(3),
        "upper edge must be > 0",
    );
    check(
        &sp("compensator: {band_hz: [5, 2]}\n"),
        Some("compensator.band_hz"),
        Some(3),
        "empty band",
    );
    check(
        &sp("compensator: {main_tolerance_pct: 0}\n"),
        Some("compensator.main_tolerance_pct"),
        Some(3),
        "> 0",
    );
    check(
        &sp("compensator: {max_gain_db: .inf}\n"),
        Some("compensator.max_gain_db"),
        Some(3),
        "finite",
    );
    let e = sp("requirements: {cross_error_at_hz: 0.05}\ncompensator: {order: 1}\n");
    check(&e, Some("compensator"), Some(4), "give band_hz explicitly");
    check(
        &sp("tolerances: {A_pct: 50}\n"),
        Some("tolerances.A_pct"),
        Some(3),
        "[0, 50)",
    );
    check(
        &sp("tolerances:\n  H_pct: -1\n"),
        Some("tolerances.H_pct"),
        Some(4),
        ">= 0",
    );
}

#[test]
fn read_errors_have_no_field() {
    let e = read_spec(std::path::Path::new("/nonexistent/dir/t.yaml")).unwrap_err();
    check(&e, None, None, "not found");
    let e = read_design(std::path::Path::new(env!("CARGO_MANIFEST_DIR"))).unwrap_err();
    assert_eq!((e.field.as_deref(), e.line), (None, None));
    assert!(e.message.contains("directory"), "{e}");
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("t.yaml");
    std::fs::write(&p, DESIGN).unwrap();
    assert_eq!(read_design(&p).unwrap().name, "mg4-catalog");
    std::fs::write(&p, "name: a\ngyro: MG-4\nobjective: x\n").unwrap();
    let e = read_spec(&p).unwrap_err();
    check(&e, Some("objective"), Some(3), "unknown objective");
    assert_eq!(e.file, p.display().to_string());
}

#[test]
fn display_shows_file_line_and_field() {
    let e = design_err("name: x\ngyro: MG-4\nloop: {K: 0.3, T1: 0.015, T2: 0.001, T3: 1}\n");
    assert_eq!(
        e.to_string(),
        "designs/t.yaml:3: field `loop.T3`: unknown key (expected one of K, T1, T2)"
    );
}

#[test]
fn never_panics_on_odd_inputs() {
    let odd = [
        "", "~", "[]", "{}", "a", "- 1", "!!map {}", "&a {b: *a}", "{? [1]: 2}", "name: [1",
        "gyro: {A: !tag 1}", "loop: {K: 1e400, T1: 1, T2: 1}\ngyro: MG-4",
        "gyro: MG-4\nloop: {K: 1, T1: 1, T2: 1}\ncompensator: {num: [1], den: [1e-300, 1e300]}",
        "gyro: MG-4\nloop: {K: 1, T1: 1, T2: 1}\ncompensator: {num: [1], den: [1e300, 1e-300, 1e300]}",
        "gyro: MG-4\nloop: {K: 1, T1: 1, T2: 1}\ncompensator: {num: [1], den: [5e-324, 1]}",
        "---\na: 1\n---\nb: 2\n", "\u{feff}name: a\ngyro: MG-4\n", "1: 2\n", "null: 1\n",
        "[1, 2]: 3\n", "name: a\ngyro: MG-4\nrequirements: 3\n", "\t", "name: 'x\n",
    ];
    for text in odd {
        let _ = parse_spec("t.yaml", text);
        let _ = parse_design("t.yaml", text);
        let _ = is_design("t.yaml", text);
    }
    let e = design_err("loop: {K: 1e400, T1: 1, T2: 1}\ngyro: MG-4\n");
    check(&e, Some("loop.K"), Some(1), "finite");
}
