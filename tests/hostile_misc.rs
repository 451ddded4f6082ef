//! Hostile inputs through the binary: a calibrated unit file's compensator, a hand-edited
//! jobs directory, gyro labels that look like suffixed ones, messages on big or binary
//! files, bench records too large to hold, a sweep resumed after its file was edited.

use std::fs;

mod common;

use common::cli::{run, s, stderr, MG4_DESIGN as DESIGN};

/// A calibrated unit file (`fitted:` table) with the given compensator lines.
fn fitted_unit(comp: &str) -> String {
    let mut t = String::from("fitted:\n");
    for (n, v) in [
        ("A_over_H", "3.468e-4"),
        ("K_x_over_H", "256.8"),
        ("K_y_over_H", "246.8"),
        ("H_over_K_tq_x", "0.1120"),
        ("H_over_K_tq_y", "0.1166"),
    ] {
        t += &format!("  {n}: {{value: {v}}}\n");
    }
    t + comp
}

#[test]
fn a_unit_files_compensator_is_checked_like_a_designs() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path().join("d.yaml");
    fs::write(&d, DESIGN).unwrap();
    let names = dtg_synth::calibrate::PARAM_NAMES;
    let many = vec!["1"; 1000].join(", ");
    for (comp, line, msg) in [
        (
            "compensator: {num: [1], den: [1, -2]}\n".to_string(),
            7,
            "field `compensator.den`: unstable compensator",
        ),
        (
            "compensator:\n  num: [1, 2, 3]\n  den: [1, 1]\n".to_string(),
            8,
            "field `compensator.num`: improper compensator",
        ),
        (
            format!("compensator:\n  num: [{many}]\n  den: [{many}]\n"),
            8,
            "field `compensator.num`: too many coefficients: 1000",
        ),
        (
            "compensator: {num: [1e-300], den: [1]}\n".to_string(),
            7,
            "a nonzero coefficient must be in [1e-100, 1e100]",
        ),
    ] {
        let text = fitted_unit(&comp);
        for n in names {
            assert!(text.contains(&format!("  {n}: ")), "{n}");
        }
        let u = t.path().join("unit.yaml");
        fs::write(&u, &text).unwrap();
        let o = run(&["verify", s(&d), "--unit", s(&u)]);
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        let e = stderr(&o);
        assert!(
            e.starts_with(&format!("error: {}:{line}: ", u.display())),
            "{e}"
        );
        assert!(e.contains(msg), "{e}");
    }
    // a proper, stable one (with calibrate's note beside it) is used
    let u = t.path().join("ok.yaml");
    fs::write(
        &u,
        fitted_unit(
            "compensator:\n  num: [1e-3]\n  den: [1e-3, 1]\n  \
             predicted_worst_cross_error_pct: 1\n",
        ),
    )
    .unwrap();
    let o = run(&["verify", s(&d), "--unit", s(&u)]);
    assert_ne!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("the unit file's"));
}

#[test]
fn sweep_status_bounds_an_edited_shard_count() {
    let t = tempfile::tempdir().unwrap();
    let f = t.path().join("s.yaml");
    fs::write(
        &f,
        "name: tiny\ngyros: [MG-4]\nrequirements: {bandwidth_hz: [20, 30], cross_error_pct: 10}\n",
    )
    .unwrap();
    let j = t.path().join("jobs");
    let o = run(&["sweep", "slurm", s(&f), "--shards", "2", "--out", s(&j)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let script = j.join("sweep.sbatch");
    let text = fs::read_to_string(&script).unwrap();
    let line = text.lines().position(|l| l.starts_with("SHARDS=")).unwrap() + 1;
    for bad in ["99999999999", "999999999999999999999999", "0", "-1"] {
        let edited: String = text
            .lines()
            .map(|l| {
                if l.starts_with("SHARDS=") {
                    format!("SHARDS={bad}\n")
                } else {
                    format!("{l}\n")
                }
            })
            .collect();
        fs::write(&script, edited).unwrap();
        let o = run(&["sweep", "status", s(&j)]);
        assert_eq!(o.status.code(), Some(1), "{bad}: {}", stderr(&o));
        let e = stderr(&o);
        assert!(
            e.contains(&format!(
                "{}: line {line}: `SHARDS={bad}`",
                script.display()
            )) && e.contains("from 1 to 1000000"),
            "{e}"
        );
    }
}

#[test]
fn gyro_labels_stay_distinct_in_the_summary() {
    let t = tempfile::tempdir().unwrap();
    let f = t.path().join("s.yaml");
    let g = |name: &str| {
        format!(
            "  - {{name: \"{name}\", A: 5.0e-7, H: 1.5e-3, angle_sensor_gain: 6, \
             torquer_gain: 0.013, amplifier_gain: 4, rate_range_dps: 150}}\n"
        )
    };
    let text = format!(
        "name: labels\ngyros:\n{}{}{}requirements: {{bandwidth_hz: 20, cross_error_pct: 10}}\n\
         search: {{K: [0.312, 0.312], T1: [0.015, 0.015], T2: [0.001, 0.001]}}\n",
        g("MG-4"),
        g("MG-4"),
        g("MG-4 #1")
    );
    fs::write(&f, text).unwrap();
    let out = t.path().join("out");
    let o = run(&["sweep", s(&f), "--out", s(&out), "--jobs", "1"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let man: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("sweep.json")).unwrap()).unwrap();
    let labels: Vec<&str> = man["gyros"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    assert_eq!(labels, ["MG-4 #2", "MG-4 #3", "MG-4 #1"]);
    let md = fs::read_to_string(out.join("summary.md")).unwrap();
    for l in &labels {
        assert!(md.contains(&format!("| {l} | 1 |")), "{l}: {md}");
    }
}

#[test]
fn messages_on_big_or_binary_files_are_short_and_exact() {
    let t = tempfile::tempdir().unwrap();
    // a 470 kB string where a mapping is expected: quoted in part, counted
    let big = t.path().join("big.yaml");
    fs::write(
        &big,
        format!("{DESIGN}requirements: \"{}\"\n", "a".repeat(470_000)),
    )
    .unwrap();
    let o = run(&["verify", s(&big)]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(e.len() < 1000, "{} bytes", e.len());
    assert!(e.contains("(470000 characters)"), "{e}");
    // a NUL byte: named, with its line and column
    let nul = t.path().join("nul.yaml");
    fs::write(
        &nul,
        "name: d\ngyro: MG-4\nloop: {K: 0.312,\0 T1: 0.015, T2: 0.001}\n",
    )
    .unwrap();
    let o = run(&["verify", s(&nul)]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(
        stderr(&o).trim_end(),
        format!(
            "error: {}:3: column 17: a NUL byte (U+0000): YAML text may not hold control \
             characters",
            nul.display()
        )
    );
    let esc = t.path().join("esc.yaml");
    fs::write(&esc, "name: \"d\u{1b}\"\n").unwrap();
    let o = run(&["verify", s(&esc)]);
    assert!(
        stderr(&o).contains(":1: column 9: the control character U+001B"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn bench_sim_bounds_a_records_samples_before_simulating() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path().join("d.yaml");
    fs::write(&d, DESIGN).unwrap();
    let u = t.path().join("u.yaml");
    fs::write(
        &u,
        "A: 5.15e-7\nH: 1.485e-3\nangle_sensor_gain: 6.0\ntorquer_gain: 0.013\n",
    )
    .unwrap();
    let out = t.path().join("rec.txt");
    // every test within 20 million samples, all of them together far beyond
    let o = run(&[
        "bench-sim",
        "--design",
        s(&d),
        "--unit",
        s(&u),
        "--out",
        s(&out),
        "--periods",
        "400",
        "--sample-rate-hz",
        "40000",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("samples in all (more than 20000000"),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists());
}

#[test]
fn a_resumed_sweep_whose_file_was_edited_says_what_differs() {
    let t = tempfile::tempdir().unwrap();
    let f = t.path().join("s.yaml");
    let text = "name: tiny\ngyros: [MG-4]\nrequirements: {bandwidth_hz: [20, 30], \
                cross_error_pct: 10, gain_margin_db: 6}\nmap: [bandwidth_hz]\n\
                search: {K: [0.312, 0.312], T1: [0.015, 0.015], T2: [0.001, 0.001]}\n";
    fs::write(&f, text).unwrap();
    let out = t.path().join("out");
    let o = run(&["sweep", s(&f), "--out", s(&out), "--jobs", "1"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    for (edit, says) in [
        (
            text.replace("[20, 30]", "[20, 40]"),
            "what differs: the values of bandwidth_hz: [20, 30] there, [20, 40] here",
        ),
        (
            text.replace("[20, 30]", "[20, 30, 40]"),
            "what differs: bandwidth_hz: 2 values there, 3 here",
        ),
        (
            text.replace("gain_margin_db: 6", "gain_margin_db: 7"),
            "what differs: the specs themselves",
        ),
    ] {
        fs::write(&f, edit).unwrap();
        let o = run(&["sweep", s(&f), "--out", s(&out), "--jobs", "1"]);
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        assert!(stderr(&o).contains(says), "{}", stderr(&o));
    }
}
