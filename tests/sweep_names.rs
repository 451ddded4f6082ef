//! File names of a sweep's figures, through the binary: gyros whose
//! slugs collide get distinct figures, a long gyro name gives short file names, a shard
//! writes figures only for the gyros it holds results for, and an ordinary sweep keeps the
//! plain `<slug>-feasibility.svg` names.

use std::collections::BTreeSet;
use std::fs;
use std::path::Path;
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

/// An inline gyro (the parameters of a small DTG) named `name`.
fn gyro(name: &str) -> String {
    format!(
        "{{name: \"{name}\", A: 5.0e-7, H: 1.5e-3, angle_sensor_gain: 6, torquer_gain: 1.3e-2, \
         amplifier_gain: 4}}"
    )
}

/// A sweep of one spec per gyro.
fn sweep_file(dir: &Path, gyros: &[String]) -> std::path::PathBuf {
    let p = dir.join("s.yaml");
    fs::write(
        &p,
        format!(
            "name: s\ngyros: [{}]\nrequirements:\n  bandwidth_hz: 40\n  peak_db: 3.5\n",
            gyros.join(", ")
        ),
    )
    .unwrap();
    p
}

fn run(sweep: &Path, out: &Path, extra: &[&str]) -> Output {
    Command::new(BIN)
        .args(["sweep", sweep.to_str().unwrap(), "--out"])
        .arg(out)
        .args(["--jobs", "2"])
        .args(extra)
        .output()
        .unwrap()
}

fn svgs(dir: &Path) -> BTreeSet<String> {
    fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".svg"))
        .collect()
}

fn ok(o: &Output) {
    assert!(
        o.status.success(),
        "exit {:?}: {}",
        o.status.code(),
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn gyros_with_colliding_slugs_get_distinct_figures() {
    let dir = tempfile::tempdir().unwrap();
    let gyros = [gyro("MG-4"), gyro("mg 4"), "GVK-16".to_string()];
    let sweep = sweep_file(dir.path(), &gyros);
    let out = dir.path().join("out");
    ok(&run(&sweep, &out, &[]));
    let names = svgs(&out);
    // The hashed names are stable: 8 hex digits of the FNV-1a hash of the exact label.
    let want: BTreeSet<String> = [
        "mg-4-93021faf-feasibility.svg",
        "mg-4-93021faf-pareto.svg",
        "mg-4-544a84a2-feasibility.svg",
        "mg-4-544a84a2-pareto.svg",
        "gvk-16-feasibility.svg",
        "gvk-16-pareto.svg",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    assert_eq!(names, want);
    // Each figure is its own gyro's, and summary.md links each one.
    let md = fs::read_to_string(out.join("summary.md")).unwrap();
    for n in &names {
        assert!(md.contains(&format!("]({n})")), "summary.md links {n}");
    }
    let mut titles = BTreeSet::new();
    for n in names.iter().filter(|n| n.ends_with("-feasibility.svg")) {
        let svg = fs::read_to_string(out.join(n)).unwrap();
        roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{n}: {e}"));
        for label in ["MG-4", "mg 4", "GVK-16"] {
            if svg.contains(&format!("{label}: feasibility")) {
                titles.insert(label);
            }
        }
    }
    assert_eq!(titles.len(), 3, "one feasibility map per gyro: {titles:?}");
}

#[test]
fn a_long_gyro_name_gives_short_file_names() {
    let dir = tempfile::tempdir().unwrap();
    let long = format!("G{}", "x".repeat(229));
    let sweep = sweep_file(dir.path(), &[gyro(&long)]);
    let out = dir.path().join("out");
    ok(&run(&sweep, &out, &[]));
    let names = svgs(&out);
    assert_eq!(names.len(), 2, "{names:?}");
    for n in &names {
        assert!(n.len() <= 80, "{n}: {} bytes", n.len());
        assert!(n.starts_with("gxxx"), "{n}");
    }
    let md = fs::read_to_string(out.join("summary.md")).unwrap();
    assert!(
        md.contains(&format!("## {long}")),
        "the section names the gyro"
    );
}

#[test]
fn a_shard_writes_figures_only_for_the_gyros_it_holds() {
    let dir = tempfile::tempdir().unwrap();
    let n = 300;
    let gyros: Vec<String> = (0..n).map(|i| gyro(&format!("g{i}"))).collect();
    let sweep = sweep_file(dir.path(), &gyros);
    let out = dir.path().join("shard");
    // Spec i is gyro i; shard 2/300 holds spec 1 alone.
    ok(&run(&sweep, &out, &["--shard", &format!("2/{n}")]));
    let names = svgs(&out);
    let want: BTreeSet<String> = ["g1-feasibility.svg", "g1-pareto.svg"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(names, want);
    let files = fs::read_dir(&out).unwrap().count();
    assert!(files <= 12, "{files} files for a one-spec shard");
    let md = fs::read_to_string(out.join("summary.md")).unwrap();
    assert!(md.contains("## g1\n"));
    assert!(!md.contains("## g0\n") && !md.contains("| g0 |"));
    assert!(
        md.contains(&format!(
            "{} of the sweep's {n} gyros have no result here",
            n - 1
        )),
        "{md}"
    );
    assert!(md.len() < 20_000, "summary.md of {} bytes", md.len());
}
