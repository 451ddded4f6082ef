//! `dtg-synth min-rate` through the binary: its refusals (each naming the file and the
//! option or field), and on the MG-4 spec the rate it finds: the design there is met by
//! `dtg-synth verify` at that rate, and the synthesis at 2 % below it and at the bracket's
//! lower end does not meet the spec.

use std::path::{Path, PathBuf};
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

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn tmp() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// specs/mg4.yaml with `extra` appended.
fn mg4_with(dir: &Path, name: &str, extra: &str) -> PathBuf {
    let base = std::fs::read_to_string(Path::new(ROOT).join("specs/mg4.yaml")).unwrap();
    let p = dir.join(format!("{name}.yaml"));
    std::fs::write(&p, format!("{base}{extra}")).unwrap();
    p
}

#[test]
fn bad_options_are_refused_naming_the_option() {
    for (args, flag, says) in [
        (
            vec!["--discretization", "bilinear"],
            "--discretization",
            "unknown discretization",
        ),
        (
            vec!["--delay-samples", "-1"],
            "--delay-samples",
            "whole number",
        ),
        (
            vec!["--delay-samples", "1.5"],
            "--delay-samples",
            "whole number",
        ),
        (
            vec!["--discretization", "tustin_prewarp"],
            "--discretization",
            "prewarp_hz",
        ),
        (
            vec!["--top-hz", "100"],
            "--top-hz",
            "not above the lowest valid rate",
        ),
        (vec!["--top-hz", "nan"], "--top-hz", ""),
        (
            vec!["--resolution-pct", "0"],
            "--resolution-pct",
            "[0.01, 20]",
        ),
    ] {
        let mut a = vec!["min-rate", "specs/mg4.yaml"];
        a.extend(args.iter());
        let o = bin(&a);
        let e = text(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {e}");
        assert!(e.contains("specs/mg4.yaml"), "{args:?}: {e}");
        assert!(e.contains(&format!("field `{flag}`")), "{args:?}: {e}");
        assert!(e.contains(says), "{args:?}: {e}");
        assert!(o.stdout.is_empty(), "{args:?}");
    }
}

#[test]
fn bad_specs_are_refused_naming_field_and_line() {
    let d = tmp();
    // A compensator on a loop discretized by `matched`: the spec's, or the option's.
    let f = mg4_with(
        d.path(),
        "comp",
        "compensator: {order: 2}\nsampling: {rate_hz: 4000, discretization: matched}\n",
    );
    let o = bin(&["min-rate", s(&f)]);
    let e = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("comp.yaml:"), "{e}");
    assert!(e.contains("field `sampling.discretization`"), "{e}");
    assert!(e.contains("`matched`"), "{e}");
    let f = mg4_with(d.path(), "comp2", "compensator: {order: 2}\n");
    let o = bin(&["min-rate", s(&f), "--discretization", "matched"]);
    let e = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("comp2.yaml:"), "{e}");
    assert!(e.contains("field `compensator`"), "{e}");
    // `direct` with `min_gain` (C(z) has no K) and with a fixed loop (nothing to search).
    let base = std::fs::read_to_string(Path::new(ROOT).join("specs/mg4.yaml")).unwrap();
    let f = d.path().join("gain.yaml");
    std::fs::write(
        &f,
        base.replace("objective: min_cross_error", "objective: min_gain"),
    )
    .unwrap();
    let o = bin(&["min-rate", s(&f), "--discretization", "direct"]);
    let e = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("gain.yaml:"), "{e}");
    assert!(e.contains("field `objective`"), "{e}");
    let o = bin(&[
        "min-rate",
        "specs/mg4_vendor.yaml",
        "--discretization",
        "direct",
    ]);
    let e = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("mg4_vendor.yaml:"), "{e}");
    assert!(e.contains("field `controller`"), "{e}");
    // A tolerance box (judged on the analog loop only).
    let f = mg4_with(d.path(), "tol", "tolerances: {A_pct: 5}\n");
    let o = bin(&["min-rate", s(&f)]);
    let e = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("tol.yaml:"), "{e}");
    assert!(e.contains("field `tolerances`"), "{e}");
    // A bad sampling block of the spec.
    let f = mg4_with(
        d.path(),
        "samp",
        "sampling: {rate_hz: 4000, delay_samples: -2}\n",
    );
    let o = bin(&["min-rate", s(&f)]);
    let e = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("field `sampling.delay_samples`"), "{e}");
    let o = bin(&["min-rate", "no/such/spec.yaml"]);
    assert_eq!(o.status.code(), Some(1));
}

/// The found rate's design meets the spec by `verify` at that rate; 2 % below it (and at
/// the bracket's lower end) the synthesis does not.
#[test]
fn mg4_min_rate_end_to_end() {
    let o = bin(&["min-rate", "specs/mg4.yaml", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["status"], "met");
    assert_eq!(v["delay_samples"], 1);
    assert_eq!(v["discretization"], "tustin");
    let rate = v["rate_hz"].as_f64().unwrap();
    let lo = v["bracket_hz"][0].as_f64().unwrap();
    assert!(
        lo < rate && rate <= lo * 1.005 * (1.0 + 1e-12),
        "{lo} {rate}"
    );
    assert_eq!(v["at"]["met"], true);
    assert_eq!(v["below"]["met"], false);
    let failing: Vec<&serde_json::Value> = v["below"]["checks"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["met"] == false)
        .collect();
    assert!(!failing.is_empty());
    // The probes: every scan rate below the first met one is not met, and every rate
    // met is at or above the rate found.
    let probes = v["probes"].as_array().unwrap();
    let first = probes.iter().position(|p| p["met"] == true).unwrap();
    assert_eq!(probes[first]["scan"], true);
    assert!(probes[..first].iter().all(|p| p["met"] == false));
    for p in probes {
        let r = p["rate_hz"].as_f64().unwrap();
        if p["met"] == true {
            assert!(r >= rate, "met at {r} below the rate found {rate}");
        }
    }

    let d = tmp();
    let at = |r: f64, tag: &str| {
        let f = mg4_with(
            d.path(),
            tag,
            &format!("sampling: {{rate_hz: {r:?}, delay_samples: 1}}\n"),
        );
        let out = d.path().join(format!("out-{tag}"));
        let o = bin(&[s(&f), "--out", s(&out), "--json"]);
        (o, out)
    };
    // The synthesis at the rate found is the search's: met, the same loop.
    let (o, out) = at(rate, "at");
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stdout));
    let design = out.join("design.yaml");
    let k = v["at"]["controller"]["params"]["K"].as_f64().unwrap();
    let dtext = std::fs::read_to_string(&design).unwrap();
    assert!(dtext.contains("K:"), "{dtext}");
    // `verify` judges that design at the rate found, independently: met.
    let r = format!("{rate:?}");
    let o = bin(&[
        "verify",
        s(&design),
        "--rate-hz",
        &r,
        "--delay-samples",
        "1",
        "--json",
    ]);
    let vj: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(o.status.code(), Some(0), "{vj:#}");
    let vk = vj["loop"]["K"]
        .as_f64()
        .or_else(|| vj["controller"]["params"]["K"].as_f64())
        .expect("K in verify --json");
    assert!((vk / k - 1.0).abs() < 1e-9, "{vk} {k}");
    // 2 % below, and at the bracket's lower end: the synthesis does not meet the spec.
    for (rr, tag) in [(0.98 * rate, "below2"), (lo, "lo")] {
        let (o, _) = at(rr, tag);
        assert_eq!(o.status.code(), Some(2), "{tag}: {}", text(&o.stdout));
    }
    // The text report says the same.
    let o = bin(&["min-rate", "specs/mg4.yaml"]);
    let t = text(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{t}");
    assert!(t.starts_with("mg4: lowest sample rate "), "{t}");
    assert!(t.contains("just below, at "), "{t}");
    assert!(t.contains("is not met: achieved"), "{t}");
}

/// A top below the rate needed: "not met at any rate up to" it, exit 2.
#[test]
fn not_met_up_to_the_top() {
    let o = bin(&[
        "min-rate",
        "specs/mg4.yaml",
        "--top-hz",
        "400",
        "--delay-samples",
        "3",
    ]);
    let t = text(&o.stdout);
    assert_eq!(o.status.code(), Some(2), "{t}{}", text(&o.stderr));
    assert!(t.contains("not met at any rate up to 400.00 Hz"), "{t}");
    let o = bin(&[
        "min-rate",
        "specs/mg4.yaml",
        "--top-hz",
        "400",
        "--delay-samples",
        "3",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["status"], "not_met");
    assert_eq!(v["rate_hz"], serde_json::Value::Null);
    assert_eq!(v["top_hz"], 400.0);
    assert_eq!(v["at_top"]["met"], false);
}

/// Min-rate of `spec` (with `args`) as JSON: the rate found and the bracket's lower end.
fn min_rate_json(spec: &str, args: &[&str]) -> (serde_json::Value, f64, f64) {
    let mut a = vec!["min-rate", spec, "--json"];
    a.extend(args);
    let o = bin(&a);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["status"], "met", "{v:#}");
    let rate = v["rate_hz"].as_f64().unwrap();
    let lo = v["bracket_hz"][0].as_f64().unwrap();
    assert!(
        lo < rate && rate <= lo * 1.02 * (1.0 + 1e-12),
        "{lo} {rate}"
    );
    (v, rate, lo)
}

/// The synthesis of `spec` with `sampling` appended: its exit code, its JSON and its design.
fn synthesize_with(
    dir: &Path,
    spec: &str,
    tag: &str,
    sampling: &str,
) -> (Option<i32>, String, dtg_synth::spec::DesignFile) {
    let base = std::fs::read_to_string(Path::new(ROOT).join(spec)).unwrap();
    let f = dir.join(format!("{tag}.yaml"));
    std::fs::write(&f, format!("{base}sampling: {sampling}\n")).unwrap();
    let out = dir.join(format!("out-{tag}"));
    let o = bin(&[s(&f), "--out", s(&out), "--json"]);
    let design = dtg_synth::format::yaml::read_design(&out.join("design.yaml")).unwrap();
    (o.status.code(), text(&o.stdout), design)
}

/// The numbers of a JSON array.
fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn close(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| (x - y).abs() <= 1e-9 * y.abs().max(1e-12))
}

/// With `direct` each rate is a direct synthesis: the one at the rate found meets the
/// spec with the search's C(z), the one at the bracket's lower end does not.
#[test]
fn mg4_min_rate_with_direct() {
    let quick = ["--top-hz", "20000", "--resolution-pct", "2"];
    let mut args = vec!["--discretization", "direct"];
    args.extend(quick);
    let (v, rate, lo) = min_rate_json("specs/mg4.yaml", &args);
    assert_eq!(v["discretization"], "direct");
    assert_eq!(v["at"]["controller"]["structure"], "discrete");
    let num = numbers(&v["at"]["controller"]["num"]);
    assert_eq!(num.len(), 4, "{v:#}");
    let d = tmp();
    let sampling = |r: f64| format!("{{rate_hz: {r:?}, delay_samples: 1, discretization: direct}}");
    let (code, out, design) = synthesize_with(d.path(), "specs/mg4.yaml", "at", &sampling(rate));
    assert_eq!(code, Some(0), "{out}");
    let cz = design.controller.as_discrete().expect("C(z) in the design");
    let written = cz.tf.num().descending();
    assert!(close(&written, &num), "{written:?} {num:?}");
    let (code, out, _) = synthesize_with(d.path(), "specs/mg4.yaml", "lo", &sampling(lo));
    assert_eq!(code, Some(2), "{out}");
}

/// With a compensator each rate's verdict is the synthesis's, the compensator designed on
/// the sampled loop: met at the rate found (with a compensator, and the cross error the
/// loop alone misses), not at the bracket's lower end.
#[test]
fn mg4_comp_min_rate_is_judged_with_its_compensator() {
    let d = tmp();
    let spec = d.path().join("mg4_comp_s.yaml");
    let base = std::fs::read_to_string(Path::new(ROOT).join("specs/mg4_comp.yaml")).unwrap();
    std::fs::write(
        &spec,
        format!("{base}sampling: {{rate_hz: 4000, delay_samples: 1}}\n"),
    )
    .unwrap();
    let (v, rate, lo) = min_rate_json(s(&spec), &["--top-hz", "20000", "--resolution-pct", "2"]);
    assert!(v["at"]["compensator"]["num"].is_array(), "{v:#}");
    let cross = v["at"]["checks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["requirement"] == "cross_error_pct")
        .unwrap()
        .clone();
    assert_eq!(cross["met"], true, "{cross}");
    let sampling = |r: f64| format!("{{rate_hz: {r:?}, delay_samples: 1}}");
    let (code, out, design) =
        synthesize_with(d.path(), "specs/mg4_comp.yaml", "at", &sampling(rate));
    assert_eq!(code, Some(0), "{out}");
    let c = design.compensator.expect("a compensator in the design");
    let found = numbers(&v["at"]["compensator"]["num"]);
    assert!(close(&c.num, &found), "{:?} {found:?}", c.num);
    let (code, out, _) = synthesize_with(d.path(), "specs/mg4_comp.yaml", "lo", &sampling(lo));
    assert_eq!(code, Some(2), "{out}");
}
