//! Sweeps end to end through the binary: a sweep killed with SIGKILL and resumed,
//! one stopped by SIGINT and resumed, and three shards merged, each equal to an
//! uninterrupted, unsharded run. Small sweep: 2 gyros × 3 bandwidths × 2 cross errors ×
//! compensator off/on = 24 specs, a few seconds.

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

const SWEEP: &str = "\
name: small
gyros: [MG-4, GVK-16]
requirements:
  bandwidth_hz: [40, 60, 80]
  cross_error_pct: [5, 10]
  gain_margin_db: 8
  phase_margin_deg: 40
  peak_db: 3.5
compensator: [none, {order: 2, band_hz: [0.1, 20]}]
";
const SPECS: usize = 24;

/// Files that must be byte-identical between runs (timings.jsonl is not).
const DETERMINISTIC: &[&str] = &[
    "results.jsonl",
    "summary.csv",
    "summary.md",
    "explorer.html",
    "mg-4-feasibility.svg",
    "mg-4-pareto.svg",
    "gvk-16-feasibility.svg",
    "gvk-16-pareto.svg",
];

struct Fixture {
    _dir: tempfile::TempDir,
    sweep: PathBuf,
    reference: PathBuf,
}

/// The sweep file and one uninterrupted, unsharded run of it (shared by the tests).
fn fixture() -> &'static Fixture {
    static F: OnceLock<Fixture> = OnceLock::new();
    F.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let sweep = dir.path().join("small.yaml");
        fs::write(&sweep, SWEEP).unwrap();
        let reference = dir.path().join("reference");
        let out = Command::new(BIN)
            .args(["sweep", sweep.to_str().unwrap(), "--out"])
            .arg(&reference)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "reference run failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        Fixture {
            _dir: dir,
            sweep,
            reference,
        }
    })
}

fn spawn(sweep: &Path, out: &Path, extra: &[&str]) -> Child {
    Command::new(BIN)
        .args(["sweep", sweep.to_str().unwrap(), "--out"])
        .arg(out)
        .args(extra)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

fn run(sweep: &Path, out: &Path, extra: &[&str]) -> std::process::Output {
    Command::new(BIN)
        .args(["sweep", sweep.to_str().unwrap(), "--out"])
        .arg(out)
        .args(extra)
        .output()
        .unwrap()
}

fn complete_lines(p: &Path) -> usize {
    fs::read(p)
        .map(|b| b.iter().filter(|&&c| c == b'\n').count())
        .unwrap_or(0)
}

/// Wait until results.jsonl has at least `n` complete lines (or the child exits).
fn wait_for_lines(child: &mut Child, results: &Path, n: usize) {
    let t0 = Instant::now();
    while complete_lines(results) < n {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the sweep ended before it could be interrupted"
        );
        assert!(t0.elapsed() < Duration::from_secs(60), "no progress");
        std::thread::sleep(Duration::from_millis(5));
    }
}

fn ids(results: &Path) -> Vec<String> {
    fs::read_to_string(results)
        .unwrap()
        .lines()
        .map(|l| {
            let v: serde_json::Value = serde_json::from_str(l).unwrap();
            v["id"].as_str().unwrap().to_string()
        })
        .collect()
}

fn assert_same_outputs(dir: &Path, reference: &Path) {
    for f in DETERMINISTIC {
        let a = fs::read(dir.join(f)).unwrap_or_else(|e| panic!("{}: {e}", dir.join(f).display()));
        let b = fs::read(reference.join(f)).unwrap();
        assert!(a == b, "{f} differs from the uninterrupted run's");
    }
}

#[test]
fn reference_run_is_complete_and_sorted() {
    let f = fixture();
    let ids = ids(&f.reference.join("results.jsonl"));
    assert_eq!(ids.len(), SPECS);
    let mut sorted = ids.clone();
    sorted.sort();
    sorted.dedup();
    assert_eq!(ids, sorted, "results.jsonl sorted by id, no duplicate");
    assert_eq!(
        fs::read_to_string(f.reference.join("summary.csv"))
            .unwrap()
            .lines()
            .count(),
        SPECS + 1
    );
    assert_eq!(complete_lines(&f.reference.join("timings.jsonl")), SPECS);
    // Wall time is kept out of results.jsonl.
    let text = fs::read_to_string(f.reference.join("results.jsonl")).unwrap();
    assert!(!text.contains("wall_ms"));
    // The SVGs are well-formed XML.
    for name in ["mg-4-feasibility.svg", "gvk-16-pareto.svg"] {
        let svg = fs::read_to_string(f.reference.join(name)).unwrap();
        roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}

#[test]
fn sigkill_then_resume_gives_every_spec_once_identical_to_an_uninterrupted_run() {
    let f = fixture();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("killed");
    let results = out.join("results.jsonl");
    // One worker: slow enough to be killed part-way.
    let mut child = spawn(&f.sweep, &out, &["--jobs", "1"]);
    wait_for_lines(&mut child, &results, 3);
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    let done = complete_lines(&results);
    assert!(done < SPECS, "killed after {done} of {SPECS}: not part-way");
    // As if the kill had landed in the middle of a write: a torn last line.
    let mut bytes = fs::read(&results).unwrap();
    bytes.extend_from_slice(b"{\"id\":\"000023-");
    fs::write(&results, bytes).unwrap();

    let r = run(&f.sweep, &out, &[]);
    let stderr = String::from_utf8_lossy(&r.stderr);
    assert!(r.status.success(), "resume failed: {stderr}");
    assert!(
        stderr.contains("torn"),
        "the torn line is reported: {stderr}"
    );
    assert!(
        stderr.contains(&format!("{done} done already")),
        "resumed from {done}: {stderr}"
    );
    let got = ids(&results);
    assert_eq!(got.len(), SPECS, "every spec exactly once");
    assert_eq!(got.iter().collect::<BTreeSet<_>>().len(), SPECS);
    assert_same_outputs(&out, &f.reference);
    assert_eq!(complete_lines(&out.join("timings.jsonl")), SPECS);

    // A third run has nothing left to do and changes nothing.
    let r = run(&f.sweep, &out, &[]);
    assert!(r.status.success());
    assert!(String::from_utf8_lossy(&r.stderr).contains("0 to run"));
    assert_same_outputs(&out, &f.reference);
}

#[test]
fn sigint_finishes_lines_in_flight_writes_summary_exits_130_and_resumes() {
    let f = fixture();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("interrupted");
    let results = out.join("results.jsonl");
    let mut child = spawn(&f.sweep, &out, &["--jobs", "1"]);
    wait_for_lines(&mut child, &results, 2);
    let st = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(st.success());
    let status = child.wait().unwrap();
    let done = complete_lines(&results);
    if done < SPECS {
        assert_eq!(status.code(), Some(130), "interrupted: exit status 130");
        let md = fs::read_to_string(out.join("summary.md")).unwrap();
        assert!(md.contains("Partial"), "the summary says it is partial");
    }
    // Every line complete (nothing torn: the specs in flight were finished).
    let text = fs::read_to_string(&results).unwrap();
    assert!(text.ends_with('\n'));
    for l in text.lines() {
        serde_json::from_str::<serde_json::Value>(l).unwrap();
    }
    let r = run(&f.sweep, &out, &[]);
    assert!(r.status.success());
    assert_same_outputs(&out, &f.reference);
}

#[test]
fn three_shards_merged_equal_the_unsharded_run() {
    let f = fixture();
    let dir = tempfile::tempdir().unwrap();
    let mut shard_dirs = Vec::new();
    for i in 1..=3 {
        let d = dir.path().join(format!("shard{i}"));
        let r = run(&f.sweep, &d, &["--shard", &format!("{i}/3")]);
        assert!(
            r.status.success(),
            "shard {i}: {}",
            String::from_utf8_lossy(&r.stderr)
        );
        // Whole groups of specs that share a search: a compensated spec (odd index) and
        // the one of the other cross-error limit (2 indices apart) go to the same shard.
        let mine: BTreeSet<usize> = ids(&d.join("results.jsonl"))
            .iter()
            .map(|id| id[..6].parse().unwrap())
            .collect();
        for &index in &mine {
            if index % 2 == 1 {
                let partner = if (index / 2) % 2 == 0 {
                    index + 2
                } else {
                    index - 2
                };
                assert!(mine.contains(&partner), "{index} and {partner} split");
            }
        }
        shard_dirs.push(d);
    }
    let total: usize = shard_dirs
        .iter()
        .map(|d| complete_lines(&d.join("results.jsonl")))
        .sum();
    assert_eq!(total, SPECS);

    let merged = dir.path().join("merged");
    let r = Command::new(BIN)
        .args(["sweep", "merge"])
        .args(&shard_dirs)
        .arg("--out")
        .arg(&merged)
        .output()
        .unwrap();
    assert!(
        r.status.success(),
        "merge: {}",
        String::from_utf8_lossy(&r.stderr)
    );
    assert_same_outputs(&merged, &f.reference);
    assert_eq!(
        fs::read(merged.join("sweep.json")).unwrap(),
        fs::read(f.reference.join("sweep.json")).unwrap(),
        "the merged manifest is the unsharded run's"
    );

    // A missing shard is an error, unless --partial.
    let r = Command::new(BIN)
        .args(["sweep", "merge"])
        .args(&shard_dirs[..2])
        .arg("--out")
        .arg(dir.path().join("partial"))
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(1));
    let third = complete_lines(&shard_dirs[2].join("results.jsonl"));
    assert!(third > 0);
    assert!(String::from_utf8_lossy(&r.stderr).contains(&format!("{third} of 24 specs missing")));
    let r = Command::new(BIN)
        .args(["sweep", "merge", "--partial"])
        .args(&shard_dirs[..2])
        .arg("--out")
        .arg(dir.path().join("partial"))
        .output()
        .unwrap();
    assert!(r.status.success());
    assert_eq!(
        complete_lines(&dir.path().join("partial/results.jsonl")),
        SPECS - third
    );

    // A shard directory cannot be resumed as another shard or as the whole sweep.
    let r = run(&f.sweep, &shard_dirs[0], &["--shard", "2/3"]);
    assert_eq!(r.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&r.stderr).contains("another sweep"));
}

#[test]
fn bad_shard_and_jobs_are_input_errors() {
    let f = fixture();
    let dir = tempfile::tempdir().unwrap();
    for args in [
        &["--shard", "0/3"][..],
        &["--shard", "4/3"],
        &["--shard", "1-3"],
        &["--jobs", "0"],
    ] {
        let r = run(&f.sweep, &dir.path().join("x"), args);
        assert_eq!(r.status.code(), Some(1), "{args:?}");
        assert!(String::from_utf8_lossy(&r.stderr).starts_with("error: "));
    }
}
