//! `dtg-synth export --to c`: the controller's difference equation compiled with `cc` and run
//! on its test vector (double and fixed point against the tool's own state-space
//! simulation), across the catalog loops, the three controller structures, rates, delays and
//! discretizations; the test vector itself against scipy's `lfilter` (a second method); a
//! hostile design name stays inside its comment; no `sampling:` is a clear error.
//!
//! `cc` is required (it is the linker Rust uses here); python as tests/export.rs.

mod common;
use dtg_synth::format::export::c;
use dtg_synth::format::yaml;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

fn tmp(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("dtg-export-c-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A design file of `controller` (the YAML of its loop or controller block) at `sampling`.
fn design(dir: &Path, name: &str, gyro: &str, controller: &str, sampling: &str) -> PathBuf {
    let p = dir.join(format!("{}.yaml", name.len()));
    std::fs::write(
        &p,
        format!(
            "name: {}\ngyro: {gyro}\n{controller}\nsampling: {sampling}\n",
            serde_json::to_string(name).unwrap()
        ),
    )
    .unwrap();
    p
}

/// Export, compile with warnings as errors, run: the program's JSON line and exit code.
fn compile_and_run(dir: &Path, design: &Path) -> (Value, Option<i32>) {
    let src = dir.join("ctl.c");
    let o = Command::new(BIN)
        .args(["export", design.to_str().unwrap(), "--to", "c", "--out"])
        .arg(&src)
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let exe = dir.join("ctl");
    let cc = Command::new("cc")
        .args([
            "-std=c99",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-O2",
            "-DDTG_TEST_MAIN",
        ])
        .arg(&src)
        .arg("-o")
        .arg(&exe)
        .arg("-lm")
        .output()
        .expect("cc (the C compiler) is required");
    assert!(
        cc.status.success(),
        "{}",
        String::from_utf8_lossy(&cc.stderr)
    );
    let run = Command::new(&exe).output().unwrap();
    let v: Value = serde_json::from_slice(&run.stdout)
        .unwrap_or_else(|e| panic!("{e}: {}", String::from_utf8_lossy(&run.stdout)));
    (v, run.status.code())
}

const LOOPS: [(&str, &str); 5] = [
    ("MG-4", "loop: {K: 0.312, T1: 0.015, T2: 0.001}"),
    ("GVK-16", "loop: {K: 0.134, T1: 0.03, T2: 0.002}"),
    ("KIND 05-91", "loop: {K: 3.0, T1: 0.01, T2: 0.0004}"),
    (
        "MG-4",
        "controller: {structure: pi_lead_lag, params: {K: 0.3, T1: 0.015, T2: 0.001, T3: 0.002, T4: 0.0005}}",
    ),
    (
        "MG-4",
        "controller: {structure: fixed, num: [0.00468, 0.312], den: [1.5e-8, 3e-5, 0.015, 0]}",
    ),
];

/// Every loop at 2, 4 and 20 kHz, delays 0-2, each discretization: the compiled double
/// precision code follows the tool's simulation to 1e-9 of the largest command, the fixed
/// point one to 1e-3 (the program's own check, and the figures it prints).
#[test]
fn compiled_controller_follows_the_tools_simulation() {
    let d = tmp("grid");
    let mut worst = (0.0f64, 0.0f64);
    for (i, (gyro, ctl)) in LOOPS.iter().enumerate() {
        for (rate, delay, map) in [
            (2000.0, 0, "tustin"),
            (4000.0, 1, "zoh"),
            (20000.0, 2, "matched"),
            (4000.0, 2, "tustin_prewarp, prewarp_hz: 400"),
        ] {
            let s = format!("{{rate_hz: {rate}, delay_samples: {delay}, discretization: {map}}}");
            let f = design(&d, &format!("loop{i}"), gyro, ctl, &s);
            let (v, code) = compile_and_run(&d, &f);
            let (e, eq) = (
                v["double_rel_error"].as_f64().unwrap(),
                v["fixed_rel_error"].as_f64().unwrap(),
            );
            assert_eq!(code, Some(0), "{gyro} {ctl} {s}: {v}");
            assert!(e <= 1e-9 && eq <= 1e-3, "{gyro} {ctl} {s}: {v}");
            worst = (worst.0.max(e), worst.1.max(eq));
        }
    }
    eprintln!(
        "worst relative error: double {:.2e}, fixed point {:.2e}",
        worst.0, worst.1
    );
    let _ = std::fs::remove_dir_all(d);
}

/// The test vector's commands are C(z) z^-d of its angles as scipy.signal.lfilter computes
/// them from the exported coefficients (a second method: a direct-form filter in numpy,
/// against the tool's state-space realization), to 1e-9 of the largest command.
#[test]
fn test_vector_matches_scipy_lfilter() {
    let d = tmp("scipy");
    let mut cases = Vec::new();
    for (i, (gyro, ctl)) in LOOPS.iter().enumerate() {
        let f = design(
            &d,
            &format!("v{i}"),
            gyro,
            ctl,
            "{rate_hz: 4000, delay_samples: 2, discretization: tustin}",
        );
        let dc = c::discrete_controller(&yaml::read_design(&f).unwrap()).unwrap();
        cases.push(serde_json::json!({
            "b": dc.b, "a": dc.a, "d": dc.sampling.delay_samples, "e": dc.e, "u": dc.u,
        }));
    }
    let script = r#"
import json, sys
import numpy as np
from scipy.signal import lfilter
out = []
for c in json.load(sys.stdin):
    y = lfilter(c["b"], c["a"], np.array(c["e"]))
    y = np.concatenate([np.zeros(c["d"]), y])[: len(c["e"])]
    u = np.array(c["u"])
    out.append(float(np.max(np.abs(y - u)) / np.max(np.abs(u))))
print(json.dumps(out))
"#;
    let mut child = common::python3()
        .args(["-c", script])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    use std::io::Write as _;
    child
        .stdin
        .take()
        .unwrap()
        .write_all(serde_json::to_string(&cases).unwrap().as_bytes())
        .unwrap();
    let o = child.wait_with_output().unwrap();
    assert!(o.status.success());
    let errs: Vec<f64> = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(errs.len(), LOOPS.len());
    for (i, e) in errs.iter().enumerate() {
        assert!(*e <= 1e-9, "loop {i}: {e}");
    }
    let _ = std::fs::remove_dir_all(d);
}

/// The design's name is written inside its comment, as quoted by `quote::c_comment`
/// (whose hostile cases are its unit tests): the file compiles and its program passes.
#[test]
fn name_is_quoted_in_its_comment() {
    let d = tmp("name");
    let name = "mg4 (rev #2) + c.d-e_f";
    let f = design(
        &d,
        name,
        LOOPS[0].0,
        LOOPS[0].1,
        "{rate_hz: 4000, delay_samples: 1}",
    );
    let (v, code) = compile_and_run(&d, &f);
    assert_eq!(code, Some(0), "{v}");
    let src = std::fs::read_to_string(d.join("ctl.c")).unwrap();
    let first = src.lines().next().unwrap();
    assert!(
        first.starts_with("/* ") && first.ends_with(" */"),
        "{first}"
    );
    assert!(first.contains(name), "{first}");
    let _ = std::fs::remove_dir_all(d);
}

/// A design without `sampling:` is refused: exit 1, the file and field named, what to add.
#[test]
fn design_without_sampling_is_refused() {
    let d = tmp("nosampling");
    let f = d.join("a.yaml");
    std::fs::write(
        &f,
        "name: a\ngyro: MG-4\nloop: {K: 0.312, T1: 0.015, T2: 0.001}\n",
    )
    .unwrap();
    let out = d.join("a.c");
    let o = Command::new(BIN)
        .args(["export", f.to_str().unwrap(), "--to", "c", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("a.yaml") && err.contains("sampling"), "{err}");
    assert!(err.contains("rate_hz"), "{err}");
    assert!(!out.exists());
    let _ = std::fs::remove_dir_all(d);
}
