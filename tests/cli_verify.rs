//! The `dtg-synth verify` command line: exit codes, error messages, JSON output.

use dtg_synth::model::RateSensor;
use dtg_synth::{model::catalog, verify};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn run(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .output()
        .expect("run dtg-synth")
}

fn code(o: &Output) -> i32 {
    o.status.code().expect("exit code (no signal)")
}

const MG4_EASY: &str = "\
name: mg4-catalog
gyro: MG-4
loop:
  K: 0.312
  T1: 0.015
  T2: 0.001
requirements:
  bandwidth_hz: 20
  gain_margin_db: 6
  phase_margin_deg: 30
  cross_error_pct: 10
  peak_db: 6
  overshoot_pct: 50
";

#[test]
fn met_requirements_exit_0_and_text_report() {
    let dir = tempfile::tempdir().unwrap();
    let p = write(dir.path(), "mg4.yaml", MG4_EASY);
    let o = run(&["verify", p.to_str().unwrap()]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert_eq!(
        code(&o),
        0,
        "stdout:\n{out}\nstderr:\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    for needle in [
        "loop-at-a-time (classical, one channel broken",
        "simultaneous",
        "<- minimum",
        "cross error at 20 Hz, % of input rate",
        "PASS",
        "status: met",
    ] {
        assert!(out.contains(needle), "missing {needle:?} in\n{out}");
    }
    assert!(!out.contains("FAIL"));
}

#[test]
fn unmet_requirements_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let text = MG4_EASY.replace("cross_error_pct: 10", "cross_error_pct: 1");
    let p = write(dir.path(), "tight.yaml", &text);
    let o = run(&["verify", p.to_str().unwrap()]);
    assert_eq!(code(&o), 2);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("FAIL") && out.contains("NOT MET"), "{out}");
    // Also with --json: status not_met, same exit code.
    let o = run(&["verify", p.to_str().unwrap(), "--json"]);
    assert_eq!(code(&o), 2);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["status"], "not_met");
}

#[test]
fn unstable_loop_counts_as_not_met() {
    // Integral time constant far too short: the MG-4 loop goes unstable.
    let dir = tempfile::tempdir().unwrap();
    let p = write(
        dir.path(),
        "unstable.yaml",
        "gyro: MG-4\nloop: {K: 0.312, T1: 0.00002, T2: 0.001}\n",
    );
    let o = run(&["verify", p.to_str().unwrap(), "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let stable = v["metrics"]["stable"].as_bool().unwrap();
    assert_eq!(code(&o), if stable { 0 } else { 2 });
    assert!(!stable, "expected an unstable loop for this test");
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(!s.contains("NaN") && !s.contains("Infinity"));
}

#[test]
fn bad_input_exit_1_names_file_field_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let p = write(
        dir.path(),
        "bad.yaml",
        "gyro: MG-4\nloop:\n  K: -0.312\n  T1: 0.015\n  T2: 0.001\n",
    );
    let o = run(&["verify", p.to_str().unwrap()]);
    assert_eq!(code(&o), 1);
    let err = String::from_utf8_lossy(&o.stderr);
    let expect = format!("error: {}:3: field `loop.K`", p.display());
    assert!(err.starts_with(&expect), "stderr: {err}");
    assert!(o.stdout.is_empty());
}

#[test]
fn missing_file_and_usage_errors_exit_1() {
    let o = run(&["verify", "/no/such/design.yaml"]);
    assert_eq!(code(&o), 1);
    assert!(String::from_utf8_lossy(&o.stderr).starts_with("error: /no/such/design.yaml"));
    let o = run(&["verify"]);
    assert_eq!(code(&o), 1);
    let o = run(&["frobnicate", "--bogus"]);
    assert_eq!(code(&o), 1);
    let o = run(&[]);
    assert_eq!(code(&o), 1);
    let o = run(&["--help"]);
    assert_eq!(code(&o), 0);
}

#[test]
fn json_has_metrics_equal_to_library() {
    let dir = tempfile::tempdir().unwrap();
    let text = format!("{MG4_EASY}  cross_error_at_hz: 12.5\n");
    let p = write(dir.path(), "mg4.yaml", &text);
    let o = run(&["verify", p.to_str().unwrap(), "--json"]);
    assert_eq!(code(&o), 0, "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("valid JSON");
    assert_eq!(v["status"], "met");
    assert_eq!(v["name"], "mg4-catalog");
    assert_eq!(v["loop"]["K"], 0.312);
    let m = &v["metrics"];
    assert_eq!(m["stable"], true);

    let e = catalog::find("MG-4").unwrap();
    let rs = RateSensor::new(e.gyro, e.lp);
    let lib = verify::verify(&rs, None, &[20.0, 12.5]);
    let close = |a: &serde_json::Value, b: f64| {
        let a = a.as_f64().unwrap_or_else(|| panic!("not a number: {a}"));
        assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{a} vs {b}");
    };
    close(
        &m["cross_error_pct"]["20"],
        lib.loop_channels.cross_error_pct[0].1,
    );
    close(
        &m["cross_error_pct"]["12.5"],
        lib.loop_channels.cross_error_pct[1].1,
    );
    close(&m["bandwidth_hz"], lib.loop_channels.bandwidth_hz.unwrap());
    close(&m["peak_db"], lib.loop_channels.peak_db);
    close(
        &m["gain_margin_db"],
        lib.loop_at_a_time.gain_margin_db.unwrap(),
    );
    close(
        &m["phase_margin_deg"],
        lib.loop_at_a_time.phase_margin_deg.unwrap(),
    );
    close(
        &m["simultaneous_phase_margin_deg"],
        lib.simultaneous.phase_margin_deg.unwrap(),
    );
    close(&m["overshoot_pct"], lib.loop_channels.step.overshoot_pct);
    assert_eq!(m["poles"].as_array().unwrap().len(), lib.poles.len());
    assert_eq!(
        m["loop_at_a_time"]["gain_crossings"]
            .as_array()
            .unwrap()
            .len(),
        lib.loop_at_a_time.gain_crossings.len()
    );
    // Every requirement has a check, plus `stable`.
    let checks = v["checks"].as_array().unwrap();
    assert_eq!(checks.len(), 7);
    assert_eq!(checks[0]["requirement"], "stable");
    assert!(checks.iter().all(|c| c["met"] == true));
}

#[test]
fn compensated_design_reports_both_columns() {
    let dir = tempfile::tempdir().unwrap();
    // C(s) ≈ (A/H) s with a fast pole: the leading term of the cross channel.
    let text = "\
gyro: MG-4
loop: {K: 0.312, T1: 0.015, T2: 0.001}
compensator:
  num: [3.3333e-4, 0]
  den: [1.0e-4, 1]
requirements:
  cross_error_pct: 100
";
    let p = write(dir.path(), "comp.yaml", text);
    let o = run(&["verify", p.to_str().unwrap(), "--json"]);
    assert_eq!(code(&o), 0, "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let m = &v["metrics"];
    assert!(m["loop_cross_error_pct"]["20"].is_number());
    assert!(m["cross_error_pct"]["20"].is_number());
    let o = run(&["verify", p.to_str().unwrap()]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("compensated") && out.contains("loop alone"),
        "{out}"
    );
}

#[test]
fn catalog_json_parses() {
    let o = run(&["catalog", "--json"]);
    assert_eq!(code(&o), 0);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v.as_array().unwrap().len(), 5);
}

#[test]
fn spec_given_to_verify_is_named_as_a_spec() {
    let dir = tempfile::tempdir().unwrap();
    let p = write(
        dir.path(),
        "spec.yaml",
        "name: s\ngyro: MG-4\nrequirements: {bandwidth_hz: 10}\n",
    );
    let o = run(&["verify", p.to_str().unwrap()]);
    assert_eq!(code(&o), 1);
    assert!(String::from_utf8_lossy(&o.stderr).contains("synthesis spec"));
}

#[test]
fn paper_writes_csv_svg_and_readme() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("paper");
    let o = run(&["paper", "--out", out.to_str().unwrap()]);
    assert_eq!(code(&o), 0, "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("fig4_cross_error.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "freq_hz,mg4_pct,gvk16_pct");
    assert_eq!(lines.len(), 41);
    assert!(lines[40].starts_with("20.0,"));
    let readme = std::fs::read_to_string(out.join("README.md")).unwrap();
    assert!(readme.contains("MG-4") && readme.contains("GVK-16") && readme.contains("41.7"));
    assert!(readme.contains("fig4_cross_error.svg"));
    let svg = std::fs::read_to_string(out.join("fig4_cross_error.svg")).unwrap();
    roxmltree::Document::parse(&svg).unwrap();
    // Only the three files: no temporary leftovers.
    assert_eq!(std::fs::read_dir(&out).unwrap().count(), 3);
}

/// The crossings tables print one phase-margin definition, the distance of arg L to
/// -180° in [0°, 180°], and name the gain crossings the nutation resonance adds: the MG-4
/// catalog loop's 475.5 and 477.5 Hz crossings (verifier's signed margins -108.5° and
/// -179.4°) read 108.54 and 179.35, named, beside its 48.99° minimum.
#[test]
fn crossing_tables_print_unsigned_margins_and_name_recrossings() {
    let dir = tempfile::tempdir().unwrap();
    let p = write(dir.path(), "mg4.yaml", MG4_EASY);
    let o = run(&["verify", p.to_str().unwrap()]);
    let out = String::from_utf8_lossy(&o.stdout);
    let rows: Vec<&str> = out
        .lines()
        .skip_while(|l| !l.contains("gain crossovers (|L| = 1)"))
        .skip(2)
        .take_while(|l| !l.contains("phase crossovers"))
        .collect();
    assert_eq!(rows.len(), 3, "{out}");
    let e = catalog::find("MG-4").unwrap();
    let m = verify::verify(&RateSensor::new(e.gyro, e.lp), None, &[20.0]);
    for (row, c) in rows.iter().zip(&m.loop_at_a_time.gain_crossings) {
        let pm: f64 = row.split_whitespace().nth(1).unwrap().parse().unwrap();
        let signed = c.phase_margin_deg;
        assert!((0.0..=180.0).contains(&pm), "{row}");
        assert!((pm - signed.abs()).abs() < 0.006, "{row} vs {signed}");
        let recrossing = c.freq_hz > 400.0;
        assert_eq!(row.contains("nutation re-crossing"), recrossing, "{row}");
        assert_eq!(row.contains("<- minimum"), !recrossing, "{row}");
    }
    // the simultaneous table: every margin unsigned too
    let sim: Vec<f64> = out
        .lines()
        .skip_while(|l| !l.contains("margins, simultaneous"))
        .skip_while(|l| !l.contains("gain crossovers (|L| = 1)"))
        .skip(2)
        .take_while(|l| !l.contains("phase crossovers"))
        .map(|l| l.split_whitespace().nth(1).unwrap().parse().unwrap())
        .collect();
    assert!(
        !sim.is_empty() && sim.iter().all(|v| (0.0..=180.0).contains(v)),
        "{out}"
    );
}
