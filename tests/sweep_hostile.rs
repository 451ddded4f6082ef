//! Hostile or careless output folders of `dtg-synth sweep` and `dtg-synth sweep merge`,
//! through the binary:
//! - a symbolic link at `.sweep.lock`, `results.jsonl` or `timings.jsonl` is refused
//!   (exit 1, the path named), its target untouched;
//! - a `results.jsonl` (or `timings.jsonl`) whose complete lines are not this sweep's is
//!   refused, the file untouched (only a torn last line may be cut);
//! - a merge into a folder with a running sweep, into another sweep's folder or into one
//!   of its inputs, and a merge of lines that are not the sweep's, are refused;
//! - SIGTERM on a sweep whose specs are slow exits 130 within seconds, and the resumed
//!   sweep equals an uninterrupted run.

use std::fs;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

/// Two specs, a fraction of a second each (every search bound touches).
const QUICK: &str = "\
name: quick
gyros: [MG-4]
requirements:
  bandwidth_hz: [20, 25]
  cross_error_pct: 10
search: {K: [0.312, 0.312], T1: [0.015, 0.015], T2: [0.001, 0.001]}
";

/// Another sweep, also of two specs.
const OTHER: &str = "\
name: other
gyros: [MG-4]
requirements:
  bandwidth_hz: [21, 26]
  cross_error_pct: 10
search: {K: [0.312, 0.312], T1: [0.015, 0.015], T2: [0.001, 0.001]}
";

fn sweep(file: &Path, out: &Path, extra: &[&str]) -> Output {
    Command::new(BIN)
        .arg("sweep")
        .arg(file)
        .arg("--out")
        .arg(out)
        .args(extra)
        .output()
        .unwrap()
}

fn merge(dirs: &[&Path], out: &Path) -> Output {
    Command::new(BIN)
        .args(["sweep", "merge"])
        .args(dirs)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn write_sweep(dir: &Path, name: &str, text: &str) -> std::path::PathBuf {
    let p = dir.join(format!("{name}.yaml"));
    fs::write(&p, text).unwrap();
    p
}

/// A complete run of `text` into `dir/name`.
fn done_run(dir: &Path, name: &str, text: &str) -> std::path::PathBuf {
    let f = write_sweep(dir, name, text);
    let out = dir.join(format!("{name}-out"));
    let o = sweep(&f, &out, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    out
}

/// Every file of a folder (name, bytes), sorted; links as "-> target". Without the
/// (empty) lock file a run creates.
fn snapshot(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = fs::read_dir(dir)
        .unwrap()
        .filter(|e| e.as_ref().unwrap().file_name() != ".sweep.lock")
        .map(|e| {
            let e = e.unwrap();
            let p = e.path();
            let m = fs::symlink_metadata(&p).unwrap();
            let bytes = if m.file_type().is_symlink() {
                format!("-> {}", fs::read_link(&p).unwrap().display()).into_bytes()
            } else if m.is_file() {
                fs::read(&p).unwrap()
            } else {
                b"<dir>".to_vec()
            };
            (e.file_name().to_string_lossy().into_owned(), bytes)
        })
        .collect();
    v.sort();
    v
}

#[cfg(unix)]
#[test]
fn links_at_lock_results_or_timings_are_refused_and_their_targets_untouched() {
    for name in [".sweep.lock", "results.jsonl", "timings.jsonl"] {
        let dir = tempfile::tempdir().unwrap();
        let f = write_sweep(dir.path(), "quick", QUICK);
        let victim = dir.path().join("victim.txt");
        fs::write(&victim, "precious\n").unwrap();
        let out = dir.path().join("out");
        fs::create_dir(&out).unwrap();
        std::os::unix::fs::symlink(&victim, out.join(name)).unwrap();
        let o = sweep(&f, &out, &[]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{name}: {err}");
        assert!(
            err.contains(&out.join(name).display().to_string()) && err.contains("link"),
            "{name}: the message names the link: {err}"
        );
        assert_eq!(fs::read_to_string(&victim).unwrap(), "precious\n", "{name}");

        // A dangling link: its target is not created.
        let dir = tempfile::tempdir().unwrap();
        let f = write_sweep(dir.path(), "quick", QUICK);
        let out = dir.path().join("out");
        fs::create_dir(&out).unwrap();
        let target = dir.path().join("created-through-the-link");
        std::os::unix::fs::symlink(&target, out.join(name)).unwrap();
        let o = sweep(&f, &out, &[]);
        assert_eq!(o.status.code(), Some(1), "{name} dangling: {}", stderr(&o));
        assert!(!target.exists(), "{name}: the link's target was created");
    }
}

#[test]
fn a_directory_as_results_jsonl_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let f = write_sweep(dir.path(), "quick", QUICK);
    let out = dir.path().join("out");
    fs::create_dir_all(out.join("results.jsonl")).unwrap();
    let o = sweep(&f, &out, &[]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("results.jsonl"), "{}", stderr(&o));
}

#[test]
fn foreign_results_or_timings_lines_are_refused_and_the_file_untouched() {
    let cases: &[(&str, &[u8])] = &[
        ("results.jsonl", b"hello\nworld\n"),
        // Complete, then torn: the complete line is not a result, nothing is cut.
        ("results.jsonl", b"hello\n{\"id\":\"0000"),
        ("results.jsonl", b"{\"id\": \"x\"}\n"),
        ("timings.jsonl", b"hello\nworld\n"),
    ];
    for (name, bytes) in cases {
        let dir = tempfile::tempdir().unwrap();
        let f = write_sweep(dir.path(), "quick", QUICK);
        let out = dir.path().join("out");
        fs::create_dir(&out).unwrap();
        fs::write(out.join(name), bytes).unwrap();
        let before = snapshot(&out);
        let o = sweep(&f, &out, &[]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{name} {bytes:?}: {err}");
        assert!(
            err.contains(&format!("{}:1", out.join(name).display())),
            "the message names the file and line: {err}"
        );
        assert_eq!(
            snapshot(&out),
            before,
            "{name} {bytes:?}: the folder was changed"
        );
    }
}

#[test]
fn a_line_with_a_sweep_id_but_not_a_result_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let reference = done_run(dir.path(), "quick", QUICK);
    let first = fs::read_to_string(reference.join("results.jsonl")).unwrap();
    let v: serde_json::Value = serde_json::from_str(first.lines().next().unwrap()).unwrap();
    let id = v["id"].as_str().unwrap();
    let f = write_sweep(dir.path(), "quick", QUICK);
    let out = dir.path().join("out");
    fs::create_dir(&out).unwrap();
    fs::write(out.join("results.jsonl"), format!("{{\"id\":\"{id}\"}}\n")).unwrap();
    let before = snapshot(&out);
    let o = sweep(&f, &out, &[]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(snapshot(&out), before);
}

#[test]
fn a_torn_last_line_alone_is_still_cut() {
    let dir = tempfile::tempdir().unwrap();
    let reference = done_run(dir.path(), "quick", QUICK);
    let f = write_sweep(dir.path(), "quick", QUICK);
    let out = dir.path().join("out");
    fs::create_dir(&out).unwrap();
    fs::write(out.join("results.jsonl"), b"{\"id\":\"0000").unwrap();
    let o = sweep(&f, &out, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("torn"), "{}", stderr(&o));
    assert_eq!(
        fs::read(out.join("results.jsonl")).unwrap(),
        fs::read(reference.join("results.jsonl")).unwrap()
    );
}

#[test]
fn merge_into_a_folder_with_a_running_sweep_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let a = done_run(dir.path(), "quick", QUICK);
    let out = dir.path().join("busy");
    fs::create_dir(&out).unwrap();
    // Hold the lock as a running sweep does.
    let lock = fs::File::create(out.join(".sweep.lock")).unwrap();
    lock.try_lock().unwrap();
    let o = merge(&[&a], &out);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("another sweep is running"),
        "{}",
        stderr(&o)
    );
    assert!(!out.join("results.jsonl").exists());
    drop(lock);
    let o = merge(&[&a], &out);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn merge_into_another_sweeps_folder_or_into_an_input_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let a = done_run(dir.path(), "quick", QUICK);
    let b = done_run(dir.path(), "other", OTHER);
    let before = snapshot(&b);
    let o = merge(&[&a], &b);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("another sweep"), "{}", stderr(&o));
    assert_eq!(snapshot(&b), before, "the other sweep's folder was changed");

    let before = snapshot(&a);
    let o = merge(&[&a], &a);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("one of the directories"),
        "{}",
        stderr(&o)
    );
    assert_eq!(snapshot(&a), before);
    // The same folder by another name.
    let o = merge(&[&a], &a.join("."));
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));

    // A shard's folder of the same sweep is not a merge's either.
    let f = write_sweep(dir.path(), "quick", QUICK);
    let s1 = dir.path().join("s1");
    let s2 = dir.path().join("s2");
    for (s, d) in [("1/2", &s1), ("2/2", &s2)] {
        let o = sweep(&f, d, &["--shard", s]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let elsewhere = dir.path().join("elsewhere");
    fs::create_dir(&elsewhere).unwrap();
    fs::copy(s1.join("sweep.json"), elsewhere.join("sweep.json")).unwrap();
    let o = merge(&[&s1, &s2], &elsewhere);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    // Merging again over a merge (or an unsharded run) of the same sweep is fine.
    let m = dir.path().join("merged");
    for _ in 0..2 {
        let o = merge(&[&s1, &s2], &m);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let o = merge(&[&s1, &s2], &a);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        fs::read(m.join("results.jsonl")).unwrap(),
        fs::read(a.join("results.jsonl")).unwrap()
    );
}

#[test]
fn merge_refuses_result_lines_that_are_not_the_sweeps() {
    let dir = tempfile::tempdir().unwrap();
    let a = done_run(dir.path(), "quick", QUICK);
    let b = done_run(dir.path(), "other", OTHER);
    let foreign = fs::read_to_string(b.join("results.jsonl")).unwrap();
    let first = foreign.lines().next().unwrap().to_string();
    let v: serde_json::Value = serde_json::from_str(&first).unwrap();

    let mut variants: Vec<String> = vec![first.clone()];
    // An id of the sweep's form whose hash is not that of its inputs.
    let mut w = v.clone();
    w["id"] = serde_json::json!("000001-00000000");
    w["index"] = serde_json::json!(1);
    variants.push(w.to_string());
    // An index out of range.
    let mut w = v.clone();
    w["index"] = serde_json::json!(7);
    variants.push(w.to_string());
    for line in variants {
        let d = dir.path().join("mixed");
        let _ = fs::remove_dir_all(&d);
        fs::create_dir(&d).unwrap();
        for f in ["sweep.json", "results.jsonl", "timings.jsonl"] {
            fs::copy(a.join(f), d.join(f)).unwrap();
        }
        let mut text = fs::read_to_string(d.join("results.jsonl")).unwrap();
        text.push_str(&line);
        text.push('\n');
        fs::write(d.join("results.jsonl"), text).unwrap();
        let out = dir.path().join("merged");
        let o = merge(&[&d], &out);
        assert_eq!(o.status.code(), Some(1), "{line}: {}", stderr(&o));
        assert!(!out.join("results.jsonl").exists(), "{line}");
        // Also with --partial.
        let o = Command::new(BIN)
            .args(["sweep", "merge", "--partial"])
            .arg(&d)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(1), "{line} --partial: {}", stderr(&o));
    }
}

/// Twelve specs of about a second of CPU each (a tolerance box: the design over 5 plants
/// and the verification over 9 × 9 × 9 samples of A, H and K).
const SLOW: &str = "\
name: slow
gyros: [MG-4]
requirements:
  bandwidth_hz: [50, 55, 60, 65, 70, 75]
  gain_margin_db: 10
  phase_margin_deg: 45
  peak_db: 3
  overshoot_pct: [20, 25]
tolerances: {A_pct: 5, H_pct: 2, K_pct: 10}
search:
  K: [0.03, 6.0]
  T1: [5.0e-4, 0.3]
  T2: [3.0e-5, 5.0e-3]
";

#[cfg(unix)]
#[test]
fn sigterm_on_slow_specs_exits_130_within_seconds_and_resumes_to_the_same_results() {
    let dir = tempfile::tempdir().unwrap();
    let f = write_sweep(dir.path(), "slow", SLOW);
    // The uninterrupted run, beside the interrupted one (it also keeps the cores busy: the
    // specs in flight at the signal would need several more seconds to finish).
    let reference = dir.path().join("reference");
    let reference_run = {
        let (f, r) = (f.clone(), reference.clone());
        std::thread::spawn(move || sweep(&f, &r, &["--jobs", "2"]))
    };
    let out = dir.path().join("out");
    let mut child = Command::new(BIN)
        .arg("sweep")
        .arg(&f)
        .arg("--out")
        .arg(&out)
        .args(["--jobs", "2"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_secs(1));
    let t = Instant::now();
    let ok = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(ok.success());
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if t.elapsed() > Duration::from_secs(20) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("SIGTERM did not stop the sweep within 20 s");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let took = t.elapsed();
    assert_eq!(status.code(), Some(130));
    assert!(
        took < Duration::from_secs(5),
        "exit 130 came {took:?} after SIGTERM (at most 5 s)"
    );
    // Resumed: the same results as the uninterrupted run.
    let o = sweep(&f, &out, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r = reference_run.join().unwrap();
    assert!(r.status.success(), "{}", stderr(&r));
    for name in ["results.jsonl", "summary.csv", "summary.md"] {
        assert_eq!(
            fs::read(out.join(name)).unwrap(),
            fs::read(reference.join(name)).unwrap(),
            "{name}"
        );
    }
}

/// Item 4: a user's files that look like temporary files (`.x.tmp.y`), and this tool's own
/// temporary file of a live process, survive a sweep run and its resumption; a stale one of
/// a dead process is removed.
#[test]
fn only_own_temp_files_of_dead_runs_are_removed_from_a_sweep_folder() {
    let dir = tempfile::tempdir().unwrap();
    let f = write_sweep(dir.path(), "quick", QUICK);
    let out = dir.path().join("out");
    fs::create_dir(&out).unwrap();
    let user = [".results.jsonl.tmp.1.0", ".notes.tmp.draft", "notes.tmp"];
    for n in user {
        fs::write(out.join(n), "mine").unwrap();
    }
    // pid 2^22 + 1 is above Linux's pid_max: never a live process
    let stale = format!(
        "{}summary.md.4194305.0.00000000000000ab",
        dtg_synth::util::io::TEMP_PREFIX
    );
    let live = format!(
        "{}summary.md.{}.0.00000000000000ab",
        dtg_synth::util::io::TEMP_PREFIX,
        std::process::id()
    );
    fs::write(out.join(&stale), "torn").unwrap();
    fs::write(out.join(&live), "in flight").unwrap();
    for _ in 0..2 {
        let o = sweep(&f, &out, &[]);
        assert!(o.status.success(), "{}", stderr(&o));
        for n in user {
            assert_eq!(fs::read_to_string(out.join(n)).unwrap(), "mine", "{n}");
        }
        assert_eq!(fs::read_to_string(out.join(&live)).unwrap(), "in flight");
        assert!(
            !out.join(&stale).exists(),
            "the dead run's temp file is removed"
        );
    }
}
