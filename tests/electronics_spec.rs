//! `electronics:` in specs and design files: valid blocks parse and round-trip through a
//! written design; bad ones are refused naming the file, the line and the field; the
//! electronics requirements need what they are judged with.

use dtg_synth::format::electronics::ElectronicsRecord;
use dtg_synth::format::yaml::{parse_design, parse_spec, to_yaml};
use dtg_synth::spec::electronics::{Adc, AdcRange, Electronics, TorqueLimit};
use dtg_synth::spec::{InputError, Requirement};

const DESIGN: &str = "\
name: mg4-catalog
gyro: MG-4
loop: {K: 0.312, T1: 0.015, T2: 0.001}
";

const SPEC: &str = "\
name: mg4
gyro: MG-4
requirements:
  bandwidth_hz: 100
";

const GOOD: &str = "\
electronics:
  pickoff_noise_rad_per_rthz: 5.0e-8
  adc_bits: 16
  adc_range_v: 5
  dac_bits: 18
  torque_limit_nm: 2.0e-3
  noise_band_hz: [0.1, 100]
";

fn design_with(block: &str) -> Result<Option<Electronics>, InputError> {
    parse_design("designs/t.yaml", &format!("{DESIGN}{block}")).map(|d| d.electronics)
}

/// The error names `field` at `line` (1-based) and says `phrase`.
#[track_caller]
fn check<T: std::fmt::Debug>(r: Result<T, InputError>, field: &str, line: usize, phrase: &str) {
    let e = r.expect_err("an error");
    assert_eq!(e.field.as_deref(), Some(field), "{e}");
    assert_eq!(e.line, Some(line), "{e}");
    assert!(e.message.contains(phrase), "{e}");
    assert!(e.file.ends_with("t.yaml"), "{e}");
}

#[test]
fn valid_blocks_parse_and_round_trip() {
    let e = design_with(GOOD).unwrap().unwrap();
    assert_eq!(
        e,
        Electronics {
            pickoff_noise_rad_per_rthz: Some(5e-8),
            adc: Some(Adc {
                bits: 16,
                range: AdcRange::Volts(5.0)
            }),
            dac_bits: Some(18),
            torque_limit: Some(TorqueLimit::TorqueNm(2e-3)),
            noise_band_hz: Some([0.1, 100.0]),
        }
    );
    // Written as a design writes it, read back the same.
    let v = serde_json::json!({"electronics": ElectronicsRecord::new(&e)});
    assert_eq!(design_with(&to_yaml(&v)).unwrap(), Some(e));
    // A spec reads it and hands it to its requirements.
    let s = parse_spec(
        "specs/t.yaml",
        &format!("{SPEC}  rate_range_dps: 50\n{GOOD}"),
    )
    .unwrap();
    assert_eq!(s.electronics, Some(e));
    assert_eq!(s.requirements.electronics, Some(e));
    assert_eq!(s.requirements.limit(Requirement::RateRangeDps), Some(50.0));
    assert_eq!(design_with("").unwrap(), None);
}

#[test]
fn bad_values_name_file_field_and_line() {
    let e = "electronics";
    check(
        design_with("electronics:\n  adc_bits: -3\n  adc_range_v: 5\n"),
        "electronics.adc_bits",
        5,
        "whole number of bits in [1, 32], found -3",
    );
    check(
        design_with("electronics:\n  dac_bits: 12.5\n  torque_limit_nm: 1.0e-3\n"),
        "electronics.dac_bits",
        5,
        "found 12.5",
    );
    check(
        design_with("electronics:\n  pickoff_noise_rad_per_rthz: .nan\n"),
        "electronics.pickoff_noise_rad_per_rthz",
        5,
        "finite",
    );
    check(
        design_with("electronics:\n  torquer_current_limit_a: .inf\n"),
        "electronics.torquer_current_limit_a",
        5,
        "finite",
    );
    check(
        design_with(
            "electronics:\n  pickoff_noise_rad_per_rthz: 1.0e-7\n  noise_band_hz: [100, 0.1]\n",
        ),
        "electronics.noise_band_hz",
        6,
        "0 < lo < hi",
    );
    check(
        design_with(
            "electronics:\n  pickoff_noise_rad_per_rthz: 1.0e-7\n  noise_band_hz: [0, 10]\n",
        ),
        "electronics.noise_band_hz",
        6,
        "must be > 0",
    );
    check(
        design_with("electronics:\n  pickoff_noise_rad_per_rthz: 1.0e-7\n"),
        "electronics.noise_band_hz",
        4,
        "needs the band",
    );
    check(
        design_with("electronics:\n  adc_bits: 12\n  adc_range_v: 5\n  adc_range_rad: 1.0e-3\n  noise_band_hz: [1, 10]\n"),
        "electronics.adc_range_rad",
        7,
        "not both",
    );
    check(
        design_with("electronics:\n  adc_bits: 12\n"),
        "electronics.adc_bits",
        5,
        "adc_range_v",
    );
    check(
        design_with("electronics:\n  dac_bits: 12\n"),
        "electronics.dac_bits",
        5,
        "torquer_current_limit_a or torque_limit_nm",
    );
    check(
        design_with("electronics:\n  adc_bit: 12\n"),
        "electronics.adc_bit",
        5,
        "unknown key",
    );
    check(design_with("electronics: 3\n"), e, 4, "expected a mapping");
}

#[test]
fn rules_across_blocks() {
    // A requirement without what it is judged with.
    check(
        design_with("requirements:\n  rate_noise_dps_rms: 0.01\n"),
        "requirements.rate_noise_dps_rms",
        5,
        "pickoff_noise_rad_per_rthz",
    );
    check(
        parse_spec("specs/t.yaml", &format!("{SPEC}  rate_range_dps: 100\n")),
        "requirements.rate_range_dps",
        5,
        "torque_limit_nm",
    );
    // The band past the sampled loop's Nyquist frequency.
    check(
        design_with(&format!("sampling: {{rate_hz: 150}}\n{GOOD}")),
        "electronics.noise_band_hz",
        11,
        "above the sampled loop's Nyquist frequency 75 Hz",
    );
    // Limits of the requirements in their plausible ranges.
    check(
        design_with(&format!("requirements:\n  rate_noise_dps_rms: -1\n{GOOD}")),
        "requirements.rate_noise_dps_rms",
        5,
        "must be > 0",
    );
}

/// `verify --rate-hz` puts the file's band against the rate asked for.
#[test]
fn verify_rate_option_against_the_band() {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/mg4_electronics.yaml");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_dtg-synth"))
        .args(["verify", file, "--rate-hz", "150"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("--rate-hz (with electronics.noise_band_hz)"),
        "{err}"
    );
    assert!(err.contains("Nyquist frequency 75 Hz"), "{err}");
}

/// A synthesis of a spec with `electronics:` writes it into design.yaml; `verify` and
/// `report` of that design read it back: the same block, both requirement rows checked,
/// the report's section with the rms `verify --json` gives.
#[test]
fn synthesis_writes_and_report_reads_electronics() {
    let dir = tempfile::tempdir().unwrap();
    let spec = dir.path().join("q.yaml");
    std::fs::write(
        &spec,
        format!(
            "name: q\ngyro: MG-4\nrequirements:\n  bandwidth_hz: 50\n  \
             rate_noise_dps_rms: 1.0\n  rate_range_dps: 50\n{GOOD}"
        ),
    )
    .unwrap();
    let bin = env!("CARGO_BIN_EXE_dtg-synth");
    let out = dir.path().join("out");
    let o = std::process::Command::new(bin)
        .arg(&spec)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let design = out.join("design.yaml");
    let text = std::fs::read_to_string(&design).unwrap();
    let d = parse_design("design.yaml", &text).unwrap();
    assert_eq!(d.electronics, design_with(GOOD).unwrap());
    let o = std::process::Command::new(bin)
        .args(["verify", "--json"])
        .arg(&design)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let keys: Vec<&str> = v["checks"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["requirement"].as_str().unwrap())
        .collect();
    assert!(keys.contains(&"rate_noise_dps_rms") && keys.contains(&"rate_range_dps"));
    let rms = v["electronics"]["rate_noise"]["rate_noise_dps_rms"]
        .as_f64()
        .unwrap();
    // 2e-3 N·m of torque over H = 1.5e-3 N·m·s: 76.4 °/s.
    let max = v["electronics"]["torquer"]["max_rate_dps"]
        .as_f64()
        .unwrap();
    assert!((max - (2e-3 / 1.5e-3f64).to_degrees()).abs() < 1e-12);
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains("## Electronics: rate noise, resolution and range"));
    let row = md
        .lines()
        .find(|l| l.starts_with("| rate noise rms over [0.1, 100] Hz"))
        .unwrap();
    let shown: f64 = row.split('|').nth(2).unwrap().trim().parse().unwrap();
    assert!((shown / rms - 1.0).abs() < 1e-3, "{row} vs {rms}");
}

/// A verified-only row the design misses makes the synthesis infeasible (exit 2), the
/// row named with its shortfall: 2e-3 N·m over H is 76.4 °/s, short of 150. The grid is
/// not refined for it.
#[test]
fn a_missed_rate_range_is_infeasible() {
    let dir = tempfile::tempdir().unwrap();
    let spec = dir.path().join("q.yaml");
    std::fs::write(
        &spec,
        format!("name: q\ngyro: MG-4\nrequirements:\n  rate_range_dps: 150\n{GOOD}"),
    )
    .unwrap();
    let out = dir.path().join("out");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_dtg-synth"))
        .arg(&spec)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let text = std::fs::read_to_string(out.join("design.yaml")).unwrap();
    assert!(text.contains("status: infeasible"), "{text}");
    let v = dtg_synth::format::yaml::parse_value("design.yaml", &text).unwrap();
    let binding = v["infeasibility"]["binding"].as_array().unwrap();
    let b = binding
        .iter()
        .find(|b| b["requirement"] == "rate_range_dps")
        .expect("rate_range_dps among the binding rows");
    let max = (2e-3 / 1.5e-3f64).to_degrees();
    assert!((b["achieved"].as_f64().unwrap() - max).abs() < 1e-9);
    assert!((b["shortfall"].as_f64().unwrap() - (150.0 - max)).abs() < 1e-9);
    // The grid missed nothing: no refinement for a row the optimizer does not grid.
    assert_eq!(v["search_record"]["grid_refinements"], 0);
}
