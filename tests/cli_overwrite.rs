//! No silent overwrite: `dtg-synth SPEC` into its default folder results/<name>/ refuses
//! (exit 1, every file untouched) a folder holding another spec's design or committed
//! results it would change, unless --force or --out; a run that changes nothing, or a
//! spec rerun into its own folder, is not refused.

use std::fs;
use std::path::Path;
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn run(dir: &Path, args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// Every file of a folder, by name.
fn snapshot(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            (
                e.file_name().to_string_lossy().into_owned(),
                fs::read(e.path()).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

/// A work folder like a checkout: specs/mg4.yaml and the committed results/mg4/ with
/// the results' marker (no git).
fn checkout() -> tempfile::TempDir {
    let d = tempfile::tempdir().unwrap();
    fs::create_dir_all(d.path().join("specs")).unwrap();
    fs::create_dir_all(d.path().join("results/mg4")).unwrap();
    fs::copy(
        root().join("specs/mg4.yaml"),
        d.path().join("specs/mg4.yaml"),
    )
    .unwrap();
    let marker = dtg_synth::output::guard::COMMITTED_MARKER;
    fs::copy(
        root().join("results").join(marker),
        d.path().join("results").join(marker),
    )
    .unwrap();
    for e in fs::read_dir(root().join("results/mg4")).unwrap() {
        let e = e.unwrap();
        fs::copy(e.path(), d.path().join("results/mg4").join(e.file_name())).unwrap();
    }
    d
}

#[test]
fn the_committed_results_regenerate_as_they_are() {
    let d = checkout();
    let before = snapshot(&d.path().join("results/mg4"));
    let o = run(d.path(), &["specs/mg4.yaml"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert_eq!(snapshot(&d.path().join("results/mg4")), before);
}

#[test]
fn another_spec_with_the_same_name_is_refused() {
    let d = checkout();
    let mine = fs::read_to_string(root().join("specs/mg4_classic.yaml"))
        .unwrap()
        .replace("name: mg4_classic", "name: mg4");
    fs::write(d.path().join("my.yaml"), mine).unwrap();
    let before = snapshot(&d.path().join("results/mg4"));
    let o = run(d.path(), &["my.yaml"]);
    let e = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(
        e.starts_with(
            "error: results/mg4/: holds the design synthesized from another spec, specs/mg4.yaml"
        ) && e.contains("--force")
            && e.contains("--out DIR"),
        "{e}"
    );
    assert!(o.stdout.is_empty(), "{}", text(&o.stdout));
    assert_eq!(snapshot(&d.path().join("results/mg4")), before);
    // --out elsewhere: written there, results/mg4 untouched
    let o = run(d.path(), &["my.yaml", "--out", "mine"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(d.path().join("mine/design.yaml").is_file());
    assert_eq!(snapshot(&d.path().join("results/mg4")), before);
    // --force: overwritten, and the folder is now my.yaml's own (a rerun is not refused)
    let o = run(d.path(), &["my.yaml", "--force"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let design = fs::read_to_string(d.path().join("results/mg4/design.yaml")).unwrap();
    assert!(design.starts_with("generated_by: dtg-synth 0.1.0 from my.yaml;"));
    assert_eq!(
        dtg_synth::output::guard::recorded_spec(&d.path().join("results/mg4/design.yaml"))
            .as_deref(),
        Some("my.yaml")
    );
}

#[test]
fn a_changed_spec_does_not_overwrite_committed_results_without_force() {
    let d = checkout();
    let spec = d.path().join("specs/mg4.yaml");
    let edited = fs::read_to_string(&spec)
        .unwrap()
        .replace("settling_time_s: 0.2 ", "settling_time_s: 0.19");
    assert!(
        edited.contains("settling_time_s: 0.19"),
        "a binding limit edited"
    );
    fs::write(&spec, edited).unwrap();
    let before = snapshot(&d.path().join("results/mg4"));
    let o = run(d.path(), &["specs/mg4.yaml"]);
    let e = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(
        e.starts_with(
            "error: results/mg4/: holds committed results (marked by results/.dtg-synth-committed) \
             that this run would change (design.yaml, report.md, report.html and 7 more)"
        ),
        "{e}"
    );
    assert_eq!(snapshot(&d.path().join("results/mg4")), before);
    let o = run(d.path(), &["specs/mg4.yaml", "--json"]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(snapshot(&d.path().join("results/mg4")), before);
    let o = run(d.path(), &["specs/mg4.yaml", "--force"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let design = fs::read_to_string(d.path().join("results/mg4/design.yaml")).unwrap();
    assert!(design.contains("settling_time_s: 0.19"));
    // Without the marker (and outside git), the spec's own folder takes a changed spec.
    fs::remove_file(d.path().join("results/.dtg-synth-committed")).unwrap();
    let edited = fs::read_to_string(&spec)
        .unwrap()
        .replace("settling_time_s: 0.19", "settling_time_s: 0.18");
    fs::write(&spec, edited).unwrap();
    let o = run(d.path(), &["specs/mg4.yaml"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let design = fs::read_to_string(d.path().join("results/mg4/design.yaml")).unwrap();
    assert!(design.contains("settling_time_s: 0.18"));
}

#[test]
fn git_tracked_results_are_committed_results() {
    let git = |dir: &Path, args: &[&str]| {
        Command::new("git")
            .args(["-c", "user.name=t", "-c", "user.email=t@t"])
            .args(args)
            .current_dir(dir)
            .output()
    };
    let d = checkout();
    fs::remove_file(d.path().join("results/.dtg-synth-committed")).unwrap();
    match git(d.path(), &["init", "-q"]) {
        Ok(o) if o.status.success() => {}
        _ => {
            eprintln!("git is not available: the git case is not checked here");
            return;
        }
    }
    assert!(git(d.path(), &["add", "results"]).unwrap().status.success());
    let spec = d.path().join("specs/mg4.yaml");
    let edited = fs::read_to_string(&spec)
        .unwrap()
        .replace("peak_db: 3 ", "peak_db: 2.9 ");
    fs::write(&spec, edited).unwrap();
    let before = snapshot(&d.path().join("results/mg4"));
    let o = run(d.path(), &["specs/mg4.yaml"]);
    let e = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(
        e.contains("holds committed results (tracked by git)"),
        "{e}"
    );
    assert_eq!(snapshot(&d.path().join("results/mg4")), before);
    // Untracked: the spec's own folder, rewritten.
    assert!(git(d.path(), &["rm", "-q", "-r", "--cached", "results"])
        .unwrap()
        .status
        .success());
    let o = run(d.path(), &["specs/mg4.yaml"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert_ne!(snapshot(&d.path().join("results/mg4")), before);
}
