//! The controller structures from the CLI: `pi_double_lag` (the paper's), `pi_lead_lag` and
//! `fixed` in design files through verify, report, compare; what a synthesis writes; and
//! the errors a controller table can have.

mod common;

use common::cli::{run, s, stderr};
use serde_json::Value;
use std::path::Path;

fn verify_json(file: &str) -> Value {
    let o = run(&["verify", file, "--json"]);
    assert!(
        matches!(o.status.code(), Some(0 | 2)),
        "{file}: {}",
        stderr(&o)
    );
    serde_json::from_slice(&o.stdout).unwrap()
}

/// Every number of `a` within `rel` of the same place in `b` (NaN/null alike), recursing
/// into objects and arrays; `path` for the message.
fn same_numbers(a: &Value, b: &Value, rel: f64, path: &str) {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            // Where a maximum lies is known only to about the square root of its rounding.
            let argmax = path.ends_with("peak_hz")
                || path.ends_with("disk_margin_hz")
                || path.ends_with("peak_time_s");
            let rel = if argmax { rel.sqrt() } else { rel };
            assert!(
                (x - y).abs() <= rel * x.abs().max(y.abs()).max(1e-300),
                "{path}: {x} vs {y}"
            );
        }
        (Value::Object(x), Value::Object(y)) => {
            for (k, v) in x {
                let w = y.get(k).unwrap_or_else(|| panic!("{path}.{k} missing"));
                same_numbers(v, w, rel, &format!("{path}.{k}"));
            }
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{path}: lengths");
            for (i, (v, w)) in x.iter().zip(y).enumerate() {
                same_numbers(v, w, rel, &format!("{path}[{i}]"));
            }
        }
        _ => assert_eq!(a, b, "{path}"),
    }
}

#[test]
fn fixed_catalog_loop_verifies_as_the_papers_form() {
    let a = verify_json("examples/mg4_catalog.yaml");
    let b = verify_json("examples/mg4_catalog_fixed.yaml");
    assert_eq!(b["controller"]["structure"], "fixed");
    assert!(b["loop"].is_null(), "a fixed loop writes no `loop:`");
    same_numbers(&a["metrics"], &b["metrics"], 1e-9, "metrics");
    same_numbers(&a["checks"], &b["checks"], 1e-9, "checks");
    assert_eq!(a["status"], b["status"]);
    // The paper's form written as num/den by the tool is what the fixed file gives by hand.
    same_numbers(
        &a["controller"]["num"],
        &b["controller"]["num"],
        1e-15,
        "num",
    );
    same_numbers(
        &a["controller"]["den"],
        &b["controller"]["den"],
        1e-15,
        "den",
    );
}

#[test]
fn lead_lag_at_zero_lead_is_the_papers_loop() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("ll.yaml");
    let text = std::fs::read_to_string("examples/mg4_catalog.yaml")
        .unwrap()
        .replace(
            "loop:                         # W(s) = K (T1 s + 1)/(T1 s (T2 s + 1)^2), SI units\n  K: 0.312                    # N·m/rad (K_as·K_amp·K_tq of Table 1)\n  T1: 0.015                   # s\n  T2: 0.001                   # s\n",
            "controller:\n  structure: pi_lead_lag\n  params: {K: 0.312, T1: 0.015, T2: 0.001, T3: 0, T4: 0.001}\n",
        );
    assert!(text.contains("pi_lead_lag"));
    std::fs::write(&f, text).unwrap();
    let a = verify_json("examples/mg4_catalog.yaml");
    let b = verify_json(s(&f));
    assert_eq!(b["controller"]["structure"], "pi_lead_lag");
    same_numbers(&a["metrics"], &b["metrics"], 1e-9, "metrics");
}

#[test]
fn lead_lag_design_through_verify_report_and_compare() {
    let v = run(&["verify", "examples/mg4_lead_lag.yaml"]);
    assert!(matches!(v.status.code(), Some(0 | 2)), "{}", stderr(&v));
    let text = String::from_utf8_lossy(&v.stdout);
    assert!(text.contains("controller: pi_lead_lag"), "{text}");
    assert!(
        text.contains("T3 = 0 s") && text.contains("T4 = 8.0000e-4 s"),
        "{text}"
    );
    assert!(text.contains("status: met"), "{text}");
    let j = verify_json("examples/mg4_lead_lag.yaml");
    assert_eq!(j["controller"]["params"]["T4"], 0.0008);
    // Q's written polynomials: K (T1 s + 1)(T3 s + 1) and T1 s (T4 s + 1)(T2 s + 1), T3 = 0.
    let (k, t1, t2, t4) = (0.312, 0.015, 0.001, 0.0008);
    let want_num = [k * t1, k];
    let want_den = [t1 * t4 * t2, t1 * (t4 + t2), t1, 0.0];
    for (key, want) in [("num", &want_num[..]), ("den", &want_den[..])] {
        let got: Vec<f64> = j["controller"][key]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert_eq!(got.len(), want.len(), "{key}");
        for (g, w) in got.iter().zip(want) {
            assert!(
                (g - w).abs() <= 1e-15 * w.abs().max(1e-300),
                "{key}: {g} vs {w}"
            );
        }
    }
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("rep");
    let r = run(&["report", "examples/mg4_lead_lag.yaml", "--out", s(&out)]);
    assert_eq!(r.status.code(), Some(0), "{}", stderr(&r));
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        md.contains("pi_lead_lag") && md.contains("| T3, s |"),
        "{md}"
    );
    let c = run(&[
        "compare",
        "examples/mg4_catalog.yaml",
        "examples/mg4_lead_lag.yaml",
    ]);
    assert!(matches!(c.status.code(), Some(0 | 2)), "{}", stderr(&c));
    let ct = String::from_utf8_lossy(&c.stdout);
    for row in [
        "controller",
        "pi_double_lag",
        "pi_lead_lag",
        "T3, s",
        "T4, s",
    ] {
        assert!(ct.contains(row), "compare lacks {row}: {ct}");
    }
}

#[test]
fn synthesis_writes_the_controller_and_the_papers_loop() {
    let text = std::fs::read_to_string("results/mg4/design.yaml").unwrap();
    let v: Value =
        serde_json::to_value(serde_yaml::from_str::<serde_yaml::Value>(&text).unwrap()).unwrap();
    let c = &v["controller"];
    assert_eq!(c["structure"], "pi_double_lag");
    for key in ["K", "T1", "T2"] {
        assert_eq!(c["params"][key], v["loop"][key], "{key}");
    }
    let (k, t1, t2) = (
        v["loop"]["K"].as_f64().unwrap(),
        v["loop"]["T1"].as_f64().unwrap(),
        v["loop"]["T2"].as_f64().unwrap(),
    );
    let num: Vec<f64> = c["num"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let den: Vec<f64> = c["den"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-15 * b.abs().max(1e-300);
    assert!(close(num[0], k * t1) && close(num[1], k), "{num:?}");
    assert!(close(den[0], t1 * t2 * t2) && close(den[1], 2.0 * t1 * t2) && close(den[2], t1));
    assert_eq!(den[3], 0.0);
}

/// A design file with `body` after its name and gyro; the error message.
fn design_error(dir: &Path, body: &str) -> String {
    let f = dir.join("d.yaml");
    std::fs::write(&f, format!("name: d\ngyro: MG-4\n{body}")).unwrap();
    let o = run(&["verify", s(&f)]);
    assert_eq!(o.status.code(), Some(1), "{body}: {}", stderr(&o));
    stderr(&o)
}

#[test]
fn controller_tables_with_mistakes_are_refused_with_field_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let e = design_error(d, "controller:\n  structure: pid\n  params: {K: 1}\n");
    assert!(
        e.contains("d.yaml:4: field `controller.structure`") && e.contains("pi_lead_lag"),
        "{e}"
    );
    let e = design_error(
        d,
        "controller:\n  structure: fixed\n  num: [1, 0, 0]\n  den: [1, 1]\n",
    );
    assert!(
        e.contains("controller.num") && e.contains("strictly proper"),
        "{e}"
    );
    let e = design_error(d, "controller:\n  structure: pi_lead_lag\n  params: {K: 0.3, T1: 0.01, T2: 0.001, T3: 0.001}\n");
    assert!(
        e.contains("controller.params.T4") && e.contains("missing"),
        "{e}"
    );
    let e = design_error(d, "controller:\n  structure: pi_lead_lag\n  params: {K: 0.3, T1: 0.01, T2: 0.001, T3: -1, T4: 1e-3}\n");
    assert!(e.contains("controller.params.T3"), "{e}");
    let e = design_error(
        d,
        "loop: {K: 0.312, T1: 0.015, T2: 0.001}\ncontroller:\n  params: {K: 0.4, T1: 0.015, T2: 0.001}\n",
    );
    assert!(
        e.contains("`loop`") && e.contains("is not the loop of `controller`"),
        "{e}"
    );
    let e = design_error(
        d,
        "controller:\n  params: {K: 0.312, T1: 0.015, T2: 0.001}\n  num: [1, 2]\n",
    );
    assert!(
        e.contains("controller.num") && e.contains("pi_double_lag"),
        "{e}"
    );
    let e = design_error(d, "requirements: {bandwidth_hz: 50}\n");
    assert!(e.contains("loop"), "{e}");
}

/// `dtg-synth SPEC` with `controller: {structure: pi_lead_lag}` and with a fixed loop:
/// the design file names the structure, its parameters and Q, and reads back as that
/// controller; the report and summary name the parameters.
#[test]
fn specs_of_every_structure_synthesize_from_the_cli() {
    let dir = tempfile::tempdir().unwrap();
    let req = "requirements: {bandwidth_hz: 50, gain_margin_db: 10, phase_margin_deg: 45}\n";
    for (name, controller, structure, params) in [
        (
            "ll",
            "controller: {structure: pi_lead_lag}\n",
            "pi_lead_lag",
            &["K", "T1", "T2", "T3", "T4"][..],
        ),
        (
            "fx",
            "controller:\n  structure: fixed\n  num: [0.00468, 0.312]\n  den: [1.5e-8, 3.0e-5, 0.015, 0]\n",
            "fixed",
            &["K"][..],
        ),
    ] {
        let f = dir.path().join(format!("{name}.yaml"));
        std::fs::write(&f, format!("name: {name}\ngyro: MG-4\n{controller}{req}")).unwrap();
        let out = dir.path().join(name);
        let o = run(&[s(&f), "--out", s(&out)]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let summary = String::from_utf8_lossy(&o.stdout).to_string();
        assert!(summary.contains(": met"), "{summary}");
        let d = dtg_synth::format::yaml::read_design(&out.join("design.yaml")).unwrap();
        assert_eq!(d.controller.structure().name(), structure);
        let text = std::fs::read_to_string(out.join("design.yaml")).unwrap();
        assert!(text.contains(&format!("structure: {structure}")), "{text}");
        let report = std::fs::read_to_string(out.join("report.md")).unwrap();
        for p in params {
            assert!(summary.contains(&format!("{p} = ")), "{p}: {summary}");
            assert!(report.contains(p), "{p} not in the report");
        }
        // The written design verifies as met, the same loop.
        let o = run(&["verify", s(&out.join("design.yaml"))]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    }
}

#[test]
fn a_spec_controller_names_only_what_its_structure_has() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("s.yaml");
    for (body, want) in [
        (
            "controller: {structure: pi_lead_lag, num: [1, 2]}\n",
            "s.yaml:3: field `controller.num`",
        ),
        (
            "search: {T3: [0, 0.001]}\n",
            "field `search.T3`: `pi_double_lag` has no parameter T3",
        ),
        (
            "controller: {structure: fixed, num: [1], den: [1, 0]}\nsearch: {T1: [0.001, 0.1]}\n",
            "`fixed` has no parameter T1",
        ),
        (
            "controller: {structure: fixed, den: [1, 0]}\n",
            "controller.num",
        ),
    ] {
        std::fs::write(
            &f,
            format!("name: s\ngyro: MG-4\n{body}requirements: {{bandwidth_hz: 50}}\n"),
        )
        .unwrap();
        let o = run(&[s(&f), "--out", s(&dir.path().join("out"))]);
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        let e = stderr(&o);
        assert!(e.contains(want), "{want}: {e}");
    }
    assert!(
        !dir.path().join("out").exists(),
        "nothing written on bad input"
    );
    // The default is written out as it is understood.
    std::fs::write(
        &f,
        "name: s\ngyro: MG-4\ncontroller: {structure: pi_double_lag}\nrequirements: {bandwidth_hz: 50}\n",
    )
    .unwrap();
    let o = run(&[s(&f), "--out", s(&dir.path().join("out"))]);
    assert!(matches!(o.status.code(), Some(0 | 2)), "{}", stderr(&o));
}

#[test]
fn bench_commands_refuse_a_structure_they_do_not_model() {
    let o = run(&[
        "verify",
        "examples/mg4_catalog_fixed.yaml",
        "--unit",
        "examples/unit_mg4.yaml",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("`fixed`") && e.contains("pi_double_lag"), "{e}");
}
