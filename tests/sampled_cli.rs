//! `dtg-synth verify` of a sampled loop through the binary: a design's `sampling:` or the
//! `--rate-hz` options; an unstable loop is said to be, with the mode that goes. The
//! synthesis of a spec with `sampling:` searches the sampled loop, and `verify` of its
//! design agrees; what the sampled loop is not verified for is refused.

use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

fn verify(file: &std::path::Path, args: &[&str]) -> Output {
    Command::new(BIN)
        .arg("verify")
        .arg(file)
        .args(args)
        .output()
        .unwrap()
}

fn design(dir: &std::path::Path, name: &str, extra: &str) -> std::path::PathBuf {
    let p = dir.join(format!("{name}.yaml"));
    std::fs::write(
        &p,
        format!("name: {name}\ngyro: MG-4\nloop: {{K: 0.312, T1: 0.015, T2: 0.001}}\n{extra}"),
    )
    .unwrap();
    p
}

fn tmp(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("dtg-sampled-cli-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn unstable_rate_names_the_mode() {
    let d = tmp("unstable");
    let f = design(&d, "mg4", "");
    let o = verify(&f, &["--rate-hz", "2000", "--delay-samples", "2"]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(2), "{out}");
    assert!(out.contains("UNSTABLE"), "{out}");
    assert!(out.contains("the mode at"), "{out}");
    let o = verify(&f, &["--rate-hz", "2000", "--delay-samples", "2", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["metrics"]["stable"], false);
    assert!(!v["unstable_modes"].as_array().unwrap().is_empty());
    assert_eq!(v["sampling"]["rate_hz"], 2000.0);
    assert_eq!(v["controller_z"]["delay_samples"], 2);
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn design_sampling_block_is_verified_sampled() {
    let d = tmp("block");
    let f = design(&d, "mg4s", "sampling: {rate_hz: 20000, delay_samples: 1}\n");
    let o = verify(&f, &["--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["metrics"]["stable"], true, "{v}");
    assert!(v["stability"].as_str().unwrap().contains("stable"));
    assert!(v["metrics"]["phase_margin_deg"].as_f64().unwrap() > 0.0);
    assert_eq!(v["sampling"]["discretization"], "tustin");
    // The same loop analog has a larger phase margin than sampled with a delay.
    let a = verify(&design(&d, "mg4a", ""), &["--json"]);
    let va: serde_json::Value = serde_json::from_slice(&a.stdout).unwrap();
    let (pm_s, pm_a) = (
        v["metrics"]["phase_margin_deg"].as_f64().unwrap(),
        va["metrics"]["phase_margin_deg"].as_f64().unwrap(),
    );
    assert!(pm_s < pm_a, "{pm_s} vs {pm_a}");
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn bad_options_name_the_option() {
    let d = tmp("bad");
    let f = design(&d, "mg4", "");
    for (args, phrase) in [
        (&["--rate-hz", "0"][..], "--rate-hz"),
        (&["--rate-hz", "30"][..], "Nyquist"),
        (
            &["--rate-hz", "4000", "--delay-samples", "1.5"][..],
            "--delay-samples",
        ),
        (
            &["--rate-hz", "4000", "--discretization", "direct"][..],
            "`direct` maps no continuous controller",
        ),
        (
            &["--rate-hz", "4000", "--discretization", "foo"][..],
            "unknown discretization",
        ),
    ] {
        let o = verify(&f, args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains(phrase), "{args:?}: {err}");
    }
    let _ = std::fs::remove_dir_all(d);
}

/// A spec with `sampling:` is synthesized on its sampled loop: the design carries its
/// sampling, C(z) and the analog optimum, and `verify` of it judges the sampled loop with
/// the synthesis's verdict and figures.
#[test]
fn synthesis_of_a_sampled_spec_is_judged_sampled() {
    let d = tmp("synth");
    let spec = d.join("s.yaml");
    std::fs::write(
        &spec,
        "name: s\ngyro: MG-4\nrequirements: {bandwidth_hz: 60, phase_margin_deg: 45, \
         gain_margin_db: 8, disk_margin_deg: 35}\n\
         sampling: {rate_hz: 2000, delay_samples: 1}\n",
    )
    .unwrap();
    let out = d.join("out");
    let o = Command::new(BIN)
        .arg(&spec)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let so = String::from_utf8_lossy(&o.stdout);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{so}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(so.contains("(sampled loop)"), "{so}");
    assert!(
        so.contains("sampled.svg") && !so.contains("bode.svg"),
        "{so}"
    );
    let design = out.join("design.yaml");
    let text = std::fs::read_to_string(&design).unwrap();
    for key in ["sampling:", "controller_z:", "analog_optimum:"] {
        assert!(text.contains(key), "{key}: {text}");
    }
    let v = verify(&design, &["--json"]);
    assert_eq!(
        v.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&v.stdout)
    );
    let j: serde_json::Value = serde_json::from_slice(&v.stdout).unwrap();
    let y: serde_yaml::Value = serde_yaml::from_str(&text).unwrap();
    for k in [
        "phase_margin_deg",
        "gain_margin_db",
        "disk_margin_deg",
        "bandwidth_hz",
    ] {
        let (a, b) = (
            j["metrics"][k].as_f64().unwrap(),
            y["metrics"][k].as_f64().unwrap(),
        );
        assert!(
            (a - b).abs() <= 1e-9 * b.abs(),
            "{k}: verify {a} vs design {b}"
        );
    }
    assert!(out.join("sampled.svg").exists() && !out.join("bode.svg").exists());
    let _ = std::fs::remove_dir_all(d);
}

/// What the sampled loop is not searched or verified for is refused (exit 1, file, line
/// and field) and nothing is written.
#[test]
fn synthesis_refuses_what_the_sampled_loop_is_not_verified_for() {
    let d = tmp("refuse");
    for (map, extra, line, field) in [
        // a compensator on a loop whose map of C is not linear
        (
            "matched",
            "compensator: {order: 2, band_hz: [0.1, 20]}\n",
            4,
            "`sampling.discretization`",
        ),
        ("tustin", "tolerances: {A_pct: 2}\n", 5, "`tolerances`"),
    ] {
        let spec = d.join("s.yaml");
        std::fs::write(
            &spec,
            format!(
                "name: s\ngyro: MG-4\nrequirements: {{bandwidth_hz: 60, phase_margin_deg: 45}}\n\
                 sampling: {{rate_hz: 2000, delay_samples: 1, discretization: {map}}}\n{extra}"
            ),
        )
        .unwrap();
        let out = d.join("out");
        let o = Command::new(BIN)
            .arg(&spec)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert!(err.contains(&format!("s.yaml:{line}")), "{err}");
        assert!(err.contains(field), "{err}");
        assert!(!out.exists());
    }
    let _ = std::fs::remove_dir_all(d);
}
