//! Output is written atomically: a run killed while writing leaves the earlier
//! files intact, and `io::write_atomic` leaves no temporary file when it fails.

use dtg_synth::util::io::{write_atomic, TEMP_PREFIX};
use std::collections::BTreeMap;
use std::fs;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

/// Two versions of one spec (same path, so `generated_by` is the same): their design.yaml
/// and report.md differ in the requirements only. Every search bound touches: fast.
const SPEC_OLD: &str = "\
name: atomic
gyro: MG-4
requirements: {bandwidth_hz: 20, cross_error_pct: 10}
search: {K: [0.312, 0.312], T1: [0.015, 0.015], T2: [0.001, 0.001]}
";
const SPEC_NEW: &str = "\
name: atomic
gyro: MG-4
requirements: {bandwidth_hz: 25, cross_error_pct: 9, gain_margin_db: 6, phase_margin_deg: 30}
search: {K: [0.2, 0.5], T1: [0.01, 0.02], T2: [0.0008, 0.0012]}
";

fn names_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// The output files of a run (every regular file of the folder), by name.
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    names_in(dir)
        .into_iter()
        .map(|n| {
            let body = fs::read(dir.join(&n)).unwrap();
            (n, body)
        })
        .collect()
}

fn synth(spec: &Path, out: &Path) -> Duration {
    let t0 = Instant::now();
    let o = Command::new(BIN)
        .arg(spec)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    assert!(
        matches!(o.status.code(), Some(0 | 2)),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    t0.elapsed()
}

/// xorshift64*: reproducible kill moments without a dependency.
struct Rng(u64);
impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Pre-populate the output folder with a previous run, start a new run that writes
/// different files, SIGKILL it at a random moment (most of them near the end, where the
/// files are written), and check that each file is the old complete version or the new
/// complete version (design.yaml, report.md, report.html and the figures) — never missing
/// or truncated.
#[test]
fn killed_runs_leave_old_or_new_complete_files() {
    let tmp = tempfile::tempdir().unwrap();
    let spec = tmp.path().join("atomic.yaml");
    let out = tmp.path().join("out");
    fs::write(&spec, SPEC_OLD).unwrap();
    synth(&spec, &out);
    let old_files = files(&out);

    // The new version, from a run in another folder (outputs are deterministic).
    fs::write(&spec, SPEC_NEW).unwrap();
    let reference = tmp.path().join("reference");
    let mut t_run = synth(&spec, &reference);
    let new_files = files(&reference);
    t_run = t_run.max(synth(&spec, &reference));
    assert_eq!(files(&reference), new_files, "deterministic outputs");
    let names: Vec<&String> = new_files.keys().collect();
    assert_eq!(names, old_files.keys().collect::<Vec<_>>());
    assert!(
        names.contains(&&"design.yaml".to_string()) && names.contains(&&"report.md".to_string())
    );
    for n in ["design.yaml", "report.md"] {
        assert_ne!(
            old_files[n], new_files[n],
            "{n}: old and new versions differ"
        );
    }

    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut saw_old, mut saw_new, mut saw_tmp) = (0, 0, 0);
    let runs = 40;
    for i in 0..runs {
        // Back to the previous run's files.
        fs::remove_dir_all(&out).unwrap();
        fs::create_dir(&out).unwrap();
        for (n, body) in &old_files {
            fs::write(out.join(n), body).unwrap();
        }

        // Kill moments: a quarter uniform over the run, the rest in its last 40 %
        // (synthesis first, then the files are written).
        let u = rng.unit();
        let frac = if i % 4 == 0 { 1.2 * u } else { 0.6 + 0.6 * u };
        let at = t_run.mul_f64(frac);
        let mut child = Command::new(BIN)
            .arg(&spec)
            .arg("--out")
            .arg(&out)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(at);
        let _ = child.kill(); // SIGKILL; an error means it had already finished
        let _ = child.wait();

        for name in &names {
            let (old, new) = (&old_files[*name], &new_files[*name]);
            let now = fs::read(out.join(name))
                .unwrap_or_else(|e| panic!("run {i} killed at {at:?}: {name} is gone: {e}"));
            if now == *old {
                saw_old += 1;
            } else if now == *new {
                saw_new += 1;
            } else {
                panic!(
                    "run {i} killed at {at:?}: {name} is neither the old nor the new version \
                     ({} bytes; old {}, new {})",
                    now.len(),
                    old.len(),
                    new.len()
                );
            }
        }
        // A kill between creating a temporary file and renaming it leaves that temporary
        // file (nothing can clean up after SIGKILL); it is hidden, named after its target,
        // and never mistaken for an output.
        for n in names_in(&out) {
            if !new_files.contains_key(&n) {
                assert!(
                    new_files
                        .keys()
                        .any(|f| n.starts_with(&format!("{TEMP_PREFIX}{f}."))),
                    "run {i}: unexpected file {n:?}"
                );
                saw_tmp += 1;
            }
        }
    }
    eprintln!(
        "{runs} killed runs (run time {t_run:?}): files seen old {saw_old}, new {saw_new}; \
         temporary files left by a kill mid-write: {saw_tmp}"
    );
}

#[test]
fn failed_write_leaves_no_temporary_file_and_the_target_untouched() {
    let dir = tempfile::tempdir().unwrap();
    // The target is a directory: the rename fails after the temporary file was written.
    let target = dir.path().join("design.yaml");
    fs::create_dir(&target).unwrap();
    fs::write(target.join("keep"), "x").unwrap();
    let e = write_atomic(&target, b"new contents").unwrap_err();
    assert!(!e.to_string().is_empty());
    assert_eq!(
        names_in(dir.path()),
        ["design.yaml"],
        "no temporary file left"
    );
    assert_eq!(names_in(&target), ["keep"], "target untouched");

    // The parent does not exist: nothing is created anywhere.
    let missing = dir.path().join("no/such/dir/report.md");
    assert!(write_atomic(&missing, b"x").is_err());
    assert_eq!(names_in(dir.path()), ["design.yaml"]);

    // A path without a file name.
    assert!(write_atomic(Path::new("/"), b"x").is_err());
}

#[test]
fn replacing_keeps_exactly_one_complete_file() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("report.md");
    fs::write(&p, "old complete version\n").unwrap();
    let big = "line of a report\n".repeat(100_000);
    for text in ["new\n", big.as_str(), ""] {
        write_atomic(&p, text.as_bytes()).unwrap();
        assert_eq!(fs::read_to_string(&p).unwrap(), text);
        assert_eq!(names_in(dir.path()), ["report.md"]);
    }
    // A stale temporary file of a killed run does not stop the next write.
    fs::write(
        dir.path().join(format!("{TEMP_PREFIX}report.md.1.0.0")),
        "partial",
    )
    .unwrap();
    write_atomic(&p, b"after a kill\n").unwrap();
    assert_eq!(fs::read_to_string(&p).unwrap(), "after a kill\n");
}
