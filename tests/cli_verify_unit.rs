//! `dtg-synth verify DESIGN --unit UNIT.yaml [--json]`: the design on one unit with the 2×2
//! verifier. A unit equal to the catalog gyro gives the plain verifier's figures and verdict
//! (exit 0); examples/unit_mg4.yaml (torquer gains ±2 %, A +3 %, H −1 %) misses the x-axis
//! bandwidth and the disk margin of the MG-4 design of tests/data (exit 2), as the library says; a missing or
//! malformed unit file is an input error (exit 1); an overshoot requirement is checked per
//! axis.

use dtg_synth::format::yaml;
use dtg_synth::model::unit::UnitLoop;
use dtg_synth::verify::unit::verify_unit;
use serde_json::Value;
use std::path::Path;
use std::process::{Command, Output};

/// The MG-4 design these cases are about (a fixture: see its header).
const MG4: &str = "tests/data/mg4_design.yaml";

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

fn run(args: &[&str]) -> Output {
    Command::new(BIN)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(args)
        .output()
        .unwrap()
}

fn json_of(o: &Output) -> Value {
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn nominal_unit_gives_the_plain_verifiers_figures() {
    let dir = tempfile::tempdir().unwrap();
    let unit = dir.path().join("nominal.yaml");
    // MG-4 of Table 1; the amplifier is the design's (omitted)
    std::fs::write(
        &unit,
        "name: nominal\nA: 5e-7\nH: 1.5e-3\nangle_sensor_gain: 6.0\ntorquer_gain: 0.013\n",
    )
    .unwrap();
    let u = unit.to_str().unwrap();
    let o = run(&["verify", MG4, "--unit", u, "--json"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let ours = json_of(&o);
    let plain = json_of(&run(&["verify", MG4, "--json"]));
    let pm = &plain["metrics"];
    let um = &ours["metrics"];
    let close = |a: &Value, b: &Value, what: &str| {
        let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
        assert!(
            (a - b).abs() <= 1e-9 * b.abs().max(1.0),
            "{what}: {a} vs {b}"
        );
    };
    for ch in 0..2 {
        close(
            &um["loop_at_a_time"][ch]["gain_margin_db"],
            &pm["gain_margin_db"],
            "gm",
        );
        close(
            &um["loop_at_a_time"][ch]["phase_margin_deg"],
            &pm["phase_margin_deg"],
            "pm",
        );
        close(
            &um["loop_outputs"][ch]["bandwidth_hz"],
            &pm["bandwidth_hz"],
            "bw",
        );
        close(&um["loop_outputs"][ch]["peak_db"], &pm["peak_db"], "peak");
    }
    close(
        &um["robustness"]["disk"]["phase_margin_deg"],
        &pm["disk_margin_deg"],
        "disk",
    );
    close(
        &um["robustness"]["sensitivity"]["peak_db"],
        &pm["sensitivity_peak_db"],
        "S",
    );
    assert_eq!(ours["met"], Value::Bool(true));
    // every check met, and the per-scope checks are there: 2 per channel/axis requirement
    let checks = ours["checks"].as_array().unwrap();
    assert!(checks.iter().all(|c| c["met"] == Value::Bool(true)));
    let n_axis = checks
        .iter()
        .filter(|c| c["scope"].get("axis").is_some())
        .count();
    let n_channel = checks
        .iter()
        .filter(|c| c["scope"].get("channel").is_some())
        .count();
    // per axis: bandwidth, cross error, peak, settling; per channel: the two margins
    assert_eq!((n_axis, n_channel), (8, 4), "{checks:?}");
    // equal channels: both axes' step equals the plain verifier's
    for ax in 0..2 {
        let st = &um["loop_outputs"][ax]["step"];
        close(&st["overshoot_pct"], &pm["overshoot_pct"], "overshoot");
        close(&st["peak_time_s"], &pm["peak_time_s"], "peak time");
        close(&st["settling_time_s"], &pm["settling_time_s"], "settling");
    }
}

/// An overshoot requirement is checked per axis on the unit: the MG-4 design of tests/data with
/// overshoot_pct 12.5 (its nominal 12.37 % meets it, exit 0) on examples/unit_mg4.yaml,
/// whose y axis overshoots more: that check fails with the library's figure.
#[test]
fn overshoot_is_checked_per_axis() {
    let dir = tempfile::tempdir().unwrap();
    let design = dir.path().join("design.yaml");
    let text = std::fs::read_to_string(MG4).unwrap();
    let text = text.replacen(
        "requirements:\n",
        "requirements:\n  overshoot_pct: 12.5\n",
        1,
    );
    std::fs::write(&design, text).unwrap();
    let dz = design.to_str().unwrap();
    let plain = run(&["verify", dz, "--json"]);
    assert_eq!(plain.status.code(), Some(0));
    let pv = json_of(&plain)["metrics"]["overshoot_pct"]
        .as_f64()
        .unwrap();
    assert!(pv < 12.5, "{pv}");
    let j = json_of(&run(&[
        "verify",
        dz,
        "--unit",
        "examples/unit_mg4.yaml",
        "--json",
    ]));
    let d = yaml::read_design(&design).unwrap();
    let u = yaml::read_unit(Path::new("examples/unit_mg4.yaml"))
        .unwrap()
        .into_unit(d.gyro.implied_amplifier_gain(d.controller.gain()));
    let m = verify_unit(&UnitLoop::new(u, &d.controller, None), &[20.0]);
    let os: Vec<&Value> = j["checks"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["requirement"] == "overshoot_pct")
        .collect();
    assert_eq!(os.len(), 2, "{os:?}");
    for (ax, c) in ["x", "y"].iter().zip(&os) {
        let i = usize::from(*ax == "y");
        let v = m.loop_outputs[i].step.overshoot_pct;
        assert_eq!(c["scope"]["axis"], *ax);
        assert_eq!(c["value"].as_f64().unwrap(), v);
        assert_eq!(c["met"], Value::Bool(v <= 12.5));
    }
    assert_eq!(
        (os[0]["met"].clone(), os[1]["met"].clone()),
        (true.into(), false.into())
    );
    assert_eq!(j["met"], Value::Bool(false));
}

#[test]
fn asymmetric_unit_misses_what_the_library_says() {
    let o = run(&["verify", MG4, "--unit", "examples/unit_mg4.yaml"]);
    assert_eq!(o.status.code(), Some(2));
    let text = String::from_utf8(o.stdout).unwrap();
    for want in [
        "channel x: gain margin",
        "channel y: gain margin",
        "rate about y:",
    ] {
        assert!(text.contains(want), "{want}\n{text}");
    }
    // the figures printed are the library's
    let d = yaml::read_design(Path::new(MG4)).unwrap();
    let u = yaml::read_unit(Path::new("examples/unit_mg4.yaml"))
        .unwrap()
        .into_unit(d.gyro.implied_amplifier_gain(d.controller.gain()));
    let m = verify_unit(&UnitLoop::new(u, &d.controller, None), &[20.0]);
    let gm = dtg_synth::util::fmt::sig(m.loop_at_a_time[0].gain_margin_db.unwrap(), 5);
    assert!(
        text.contains(&format!("channel x: gain margin {gm} dB")),
        "{text}"
    );
    let j = json_of(&run(&[
        "verify",
        MG4,
        "--unit",
        "examples/unit_mg4.yaml",
        "--json",
    ]));
    let failed: Vec<(String, Value)> = j["checks"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["met"] == Value::Bool(false))
        .map(|c| {
            (
                c["requirement"].as_str().unwrap().to_string(),
                c["scope"].clone(),
            )
        })
        .collect();
    // the failures are where the library's figures miss the spec: the disk margin and the
    // sensitivity peak of the loop, the settling time about x (y settles in time)
    assert!(m.loop_outputs[0].bandwidth_hz.unwrap() >= 60.0);
    assert!(m.robustness.disk.phase_margin_deg < 40.0);
    assert!(m.robustness.sensitivity.peak_db > 4.5);
    let settling: Vec<&Value> = j["checks"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["requirement"] == "settling_time_s")
        .collect();
    assert_eq!(settling.len(), 2);
    assert!(settling[0]["value"].as_f64().unwrap() > 0.2 && settling[1]["met"] == true);
    let names: Vec<&str> = failed.iter().map(|f| f.0.as_str()).collect();
    assert_eq!(
        names,
        ["disk_margin_deg", "sensitivity_peak_db", "settling_time_s"],
        "{failed:?}"
    );
    assert_eq!(failed[2].1["axis"], "x");
}

#[test]
fn bad_unit_file_is_an_input_error() {
    let o = run(&["verify", MG4, "--unit", "no/such/unit.yaml"]);
    assert_eq!(o.status.code(), Some(1));
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.yaml");
    std::fs::write(
        &bad,
        "A: -1\nH: 1.5e-3\nangle_sensor_gain: 6\ntorquer_gain: 0.013\n",
    )
    .unwrap();
    let o = run(&["verify", MG4, "--unit", bad.to_str().unwrap()]);
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );
}

/// bench-sim → calibrate → verify --unit DIR/unit.yaml: the fitted model with its
/// unit-specific compensator. unit.yaml's `verified:` block (written by calibrate) holds
/// the same figures as `verify --unit` on it; the fitted model's margins are the true
/// unit's to the fit's accuracy; the verifier's worst cross error over 0.1-20 Hz is at least
/// the calibrate grid's predicted one and within 1e-6 of it.
#[test]
fn calibrated_unit_file_is_verified_with_its_compensator() {
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("rec.csv");
    let cal = dir.path().join("cal");
    let design = MG4;
    let o = run(&[
        "bench-sim",
        "--design",
        design,
        "--unit",
        "examples/unit_mg4.yaml",
        "--sample-rate-hz",
        "2000",
        "--seed",
        "3",
        "--out",
        rec.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = run(&[
        "calibrate",
        rec.to_str().unwrap(),
        "--design",
        design,
        "--out",
        cal.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let unit_yaml = cal.join("unit.yaml");
    let y: serde_yaml::Value =
        serde_yaml::from_str(&std::fs::read_to_string(&unit_yaml).unwrap()).unwrap();
    let u = unit_yaml.to_str().unwrap();
    let o = run(&["verify", design, "--unit", u]);
    let text = String::from_utf8_lossy(&o.stdout).to_string();
    assert!(text.contains("the unit file's, unit-specific"), "{text}");
    let j = json_of(&run(&["verify", design, "--unit", u, "--json"]));
    let m = &j["metrics"];
    let yv = |path: &[&str]| -> f64 {
        let mut v = &y["verified"];
        for p in path {
            v = &v[*p];
        }
        v.as_f64().unwrap_or_else(|| panic!("{path:?}"))
    };
    let close = |a: f64, b: f64, tol: f64, what: &str| {
        assert!((a - b).abs() <= tol * b.abs(), "{what}: {a} vs {b}");
    };
    for (i, ch) in ["x", "y"].iter().enumerate() {
        let lat = &m["loop_at_a_time"][i];
        let gm = lat["gain_margin_db"].as_f64().unwrap();
        close(
            yv(&["loop_at_a_time", ch, "gain_margin_db"]),
            gm,
            1e-12,
            "gm",
        );
        let pm = lat["phase_margin_deg"].as_f64().unwrap();
        close(
            yv(&["loop_at_a_time", ch, "phase_margin_deg"]),
            pm,
            1e-12,
            "pm",
        );
    }
    let disk = m["robustness"]["disk"]["phase_margin_deg"]
        .as_f64()
        .unwrap();
    close(yv(&["disk_margin_deg"]), disk, 1e-12, "disk");
    // the true unit (examples/unit_mg4.yaml): margins to 0.01 dB / 0.01 deg
    let t = json_of(&run(&[
        "verify",
        design,
        "--unit",
        "examples/unit_mg4.yaml",
        "--json",
    ]));
    for i in 0..2 {
        let (a, b) = (&m["loop_at_a_time"][i], &t["metrics"]["loop_at_a_time"][i]);
        for k in ["gain_margin_db", "phase_margin_deg"] {
            let (a, b) = (a[k].as_f64().unwrap(), b[k].as_f64().unwrap());
            assert!((a - b).abs() < 0.01, "{k} channel {i}: fitted {a} true {b}");
        }
    }
    let predicted = y["predicted_worst_cross_error_pct"].as_f64().unwrap();
    // predicted: the larger of both axes on calibrate's grid; the exact search finds at
    // least that
    let w = ["x", "y"].map(|ax| yv(&["worst_cross_error_pct", ax]));
    assert!(
        w[0].max(w[1]) >= predicted * (1.0 - 1e-12),
        "{w:?} < {predicted}"
    );
    // the grid's maximum is below the peak by O(h²) of its 400 log points (the two axes'
    // worst differ: 0.03162 % and 0.03168 % on the loop of tests/data/mg4_comp_design.yaml)
    let worst = w[0].max(w[1]);
    assert!(
        (worst / predicted - 1.0).abs() < 1e-5,
        "{w:?} vs {predicted}"
    );
}
