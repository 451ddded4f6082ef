//! `dtg-synth verify` of a sampled loop through the binary: a design's `sampling:` or the
//! `--rate-hz` options; an unstable loop is said to be, with the mode that goes. The
//! synthesis refuses a spec with `sampling:` (it would give the analog loop's verdict).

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
            "not available yet",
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

/// A spec with `sampling:` is refused by the synthesis (exit 1, file, line and field), and
/// nothing is written: its verdict would be the analog loop's.
#[test]
fn synthesis_refuses_a_sampled_spec() {
    let d = tmp("synth");
    let spec = d.join("s.yaml");
    std::fs::write(
        &spec,
        "name: s\ngyro: MG-4\nrequirements: {bandwidth_hz: 60, phase_margin_deg: 45}\n\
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
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("s.yaml:4"), "{err}");
    assert!(err.contains("`sampling`"), "{err}");
    assert!(err.contains("dtg-synth verify"), "{err}");
    assert!(!out.exists());
    let _ = std::fs::remove_dir_all(d);
}
