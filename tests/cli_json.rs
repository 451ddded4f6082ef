//! `--json` through the binary: the synthesis summary (it parses, is deterministic, agrees
//! with the design.yaml it wrote, with the text summary, and with `verify --json` of that
//! file, a second computation of every check), `compare --json` (each side is `verify
//! --json` of its file), and the `--json` of `catalog` and `bench`.

use dtg_synth::format::yaml::read_value;
use serde_json::Value;
use std::path::Path;
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");
const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn bin(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .current_dir(ROOT)
        .output()
        .unwrap()
}

fn json_of(o: &Output) -> Value {
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| {
        panic!(
            "not JSON ({e}): {}\n{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        )
    })
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-300)
}

#[test]
fn synthesis_json_agrees_with_design_yaml_text_and_verify() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let spec = "specs/mg4_classic.yaml";
    let o = bin(&[spec, "--out", out, "--json"]);
    assert!(matches!(o.status.code(), Some(0 | 2)));
    let j = json_of(&o);
    // Deterministic: the same bytes on a second run.
    let again = bin(&[spec, "--out", out, "--json"]);
    assert_eq!(o.stdout, again.stdout);

    let design_path = dir.path().join("design.yaml");
    let d = read_value(&design_path).unwrap();
    for key in ["name", "status", "gyro", "loop", "objective", "checks"] {
        assert_eq!(j[key], d[key], "{key}");
        assert!(!j[key].is_null(), "{key}");
    }
    assert_eq!(j["active_constraints"], d["active_constraints"]);
    assert_eq!(
        j["status"],
        if o.status.code() == Some(0) {
            "met"
        } else {
            "infeasible"
        }
    );
    assert_eq!(j["output"]["dir"], out);
    let files = j["output"]["files"].as_array().unwrap();
    assert!(files.iter().any(|f| f == "design.yaml"), "{files:?}");
    for f in files {
        assert!(Path::new(out).join(f.as_str().unwrap()).is_file(), "{f}");
    }
    // Every check: limit, value, met; the same as `verify --json` computes from the file.
    let v = json_of(&bin(&["verify", design_path.to_str().unwrap(), "--json"]));
    let (jc, vc) = (
        j["checks"].as_array().unwrap(),
        v["checks"].as_array().unwrap(),
    );
    assert_eq!(jc.len(), vc.len());
    assert!(jc.len() > 5);
    for (a, b) in jc.iter().zip(vc) {
        assert_eq!(a["requirement"], b["requirement"]);
        assert_eq!(a["met"], b["met"], "{}", a["requirement"]);
        assert_eq!(a["limit"], b["limit"]);
        let (x, y) = (a["value"].as_f64().unwrap(), b["value"].as_f64().unwrap());
        assert!(close(x, y, 1e-9), "{}: {x} vs {y}", a["requirement"]);
    }
    // The text summary gives the same loop (5 significant digits).
    let t = String::from_utf8_lossy(&bin(&[spec, "--out", out]).stdout).into_owned();
    let k_text: f64 = t
        .split("K = ")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("{t}"));
    assert!(close(k_text, j["loop"]["K"].as_f64().unwrap(), 1e-4), "{t}");
    assert!(!t.trim_start().starts_with('{'));
}

#[test]
fn compare_json_is_verify_json_of_each_design() {
    let a = "results/mg4/design.yaml";
    let b = "results/mg4_classic/design.yaml";
    let o = bin(&["compare", a, b, "--json"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let j = json_of(&o);
    for (side, file) in [("a", a), ("b", b)] {
        let mut got = j[side].clone();
        assert_eq!(got["file"], file);
        got.as_object_mut().unwrap().remove("file");
        let want = json_of(&bin(&["verify", file, "--json"]));
        assert_eq!(got, want, "{side}");
        assert!(got["metrics"].is_object() && got["checks"].is_array());
    }
    // With --out: the files are written, stdout is the same JSON alone.
    let dir = tempfile::tempdir().unwrap();
    let o2 = bin(&[
        "compare",
        a,
        b,
        "--json",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert_eq!(o2.status.code(), Some(0));
    assert_eq!(json_of(&o2), j);
    assert!(dir.path().join("compare.md").is_file());
}

#[test]
fn catalog_and_bench_have_json() {
    let c = json_of(&bin(&["catalog", "--json"]));
    assert_eq!(c.as_array().map(Vec::len), Some(5));
    let b = json_of(&bin(&["bench", "--json"]));
    assert!(b.is_object());
}
