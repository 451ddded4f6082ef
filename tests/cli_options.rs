//! Numeric command-line options, through the binary: `sweep --jobs` is
//! capped (with a note), and the `bench` and `report` numbers outside their plausible
//! ranges are input errors (exit 1) instead of printing "inf".

use std::fs;
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

fn bin(args: &[&str]) -> Output {
    Command::new(BIN).args(args).output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn has_non_finite(text: &str) -> bool {
    text.split(|c: char| !c.is_ascii_alphanumeric())
        .any(|w| w == "inf" || w == "NaN" || w == "nan" || w == "null")
}

#[test]
fn sweep_jobs_are_capped_with_a_note() {
    let dir = tempfile::tempdir().unwrap();
    let sweep = dir.path().join("s.yaml");
    fs::write(
        &sweep,
        "name: s\ngyros: MG-4\nrequirements:\n  bandwidth_hz: 40\n  peak_db: 3.5\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    let o = Command::new(BIN)
        .args(["sweep", sweep.to_str().unwrap(), "--jobs", "1000", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let cap = (4 * cores).min(256);
    assert!(
        err.contains(&format!("note: --jobs 1000 capped at {cap} worker threads")),
        "{err}"
    );
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains(&format!("on {cap} threads")), "{text}");
    let help = bin(&["sweep", "--help"]);
    assert!(String::from_utf8_lossy(&help.stdout).contains("At most 4 per core and 256"));
}

#[test]
fn bench_numbers_out_of_range_are_input_errors() {
    for (flag, value) in [
        ("--youngs-modulus-pa", "1e308"),
        ("--youngs-modulus-pa", "1e-308"),
        ("--strip-length-m", "1e-308"),
        ("--strip-width-m", "1e308"),
        ("--strip-thickness-m", "1e308"),
        ("--platform-radius-m", "1e308"),
        ("--platform-mass-kg", "1e-308"),
        ("--platform-inertia-kg-m2", "1e308"),
        ("--platform-mass-kg", "nan"),
        ("--strips", "1000000000000"),
    ] {
        let o = bin(&["bench", flag, value]);
        assert_eq!(o.status.code(), Some(1), "{flag} {value}: {}", stderr(&o));
        let err = stderr(&o);
        assert!(err.starts_with(&format!("error: {flag}: must be")), "{err}");
        assert!(o.stdout.is_empty(), "{flag} {value}: nothing printed");
    }
    // Every end of every range at once: finite figures only, text and JSON.
    let hi = [
        "--youngs-modulus-pa",
        "1e13",
        "--strip-length-m",
        "1e-6",
        "--strip-width-m",
        "10",
        "--strip-thickness-m",
        "10",
        "--platform-radius-m",
        "10",
        "--platform-mass-kg",
        "1e-6",
        "--platform-inertia-kg-m2",
        "1e-12",
        "--strips",
        "1000",
    ];
    let lo = [
        "--youngs-modulus-pa",
        "1e6",
        "--strip-length-m",
        "10",
        "--strip-width-m",
        "1e-6",
        "--strip-thickness-m",
        "1e-6",
        "--platform-radius-m",
        "1e-6",
        "--platform-mass-kg",
        "1e4",
        "--platform-inertia-kg-m2",
        "1e4",
        "--strips",
        "1",
    ];
    for args in [&hi, &lo] {
        for json in [false, true] {
            let mut a = vec!["bench"];
            a.extend_from_slice(args);
            if json {
                a.push("--json");
            }
            let o = bin(&a);
            assert!(o.status.success(), "{a:?}: {}", stderr(&o));
            let text = String::from_utf8_lossy(&o.stdout);
            assert!(!has_non_finite(&text), "{a:?}:\n{text}");
        }
    }
}

#[test]
fn report_numbers_out_of_range_are_input_errors() {
    let dir = tempfile::tempdir().unwrap();
    let design = dir.path().join("design.yaml");
    fs::copy(
        concat!(env!("CARGO_MANIFEST_DIR"), "/results/mg4/design.yaml"),
        &design,
    )
    .unwrap();
    let d = design.to_str().unwrap();
    for (flag, value) in [
        ("--resistor-ohm", "1e308"),
        ("--resistor-ohm", "1e-308"),
        ("--resistor-ohm", "inf"),
        ("--rate-dps", "1e308"),
        ("--rate-dps", "1e-308"),
    ] {
        let o = bin(&["report", d, flag, value]);
        assert_eq!(o.status.code(), Some(1), "{flag} {value}: {}", stderr(&o));
        let err = stderr(&o);
        assert!(err.starts_with(&format!("error: {flag}: must be")), "{err}");
        let files: Vec<_> = fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(files.len(), 1, "{flag} {value}: nothing written");
    }
    // The top of the range: a finite resistor that fits.
    let o = bin(&["report", d, "--resistor-ohm", "1e9"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let md = fs::read_to_string(dir.path().join("report.md")).unwrap();
    assert!(md.contains("a measuring resistor of at most"));
    assert!(!has_non_finite(&md), "report.md has a non-finite number");
}
