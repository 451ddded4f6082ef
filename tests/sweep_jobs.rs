//! Job scripts of sharded sweeps through the binary: `sweep slurm` writes
//! sweep.sbatch, merge.sbatch and submit.sh with `#!`, `exec`, the shard count in one
//! place, absolute paths and a merge dependency that cannot hang; `sweep k8s` its
//! manifests; `sweep status` reads a hand-made jobs directory. (The scripts run on a real
//! Slurm cluster in tests/slurm/run.sh.)

use std::fs;
use std::path::Path;
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

/// 2 gyros × 5 bandwidths = 10 specs.
const SWEEP: &str = "\
name: jobs-test
gyros: [MG-4, GVK-16]
requirements:
  bandwidth_hz: [30, 45, 60, 80, 100]
  peak_db: 3.5
";

fn run(args: &[&str], cwd: &Path) -> Output {
    Command::new(BIN)
        .args(args)
        .current_dir(cwd)
        .output()
        .unwrap()
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

#[test]
fn slurm_scripts() {
    let d = tempfile::tempdir().unwrap();
    fs::write(d.path().join("sw.yaml"), SWEEP).unwrap();
    // Relative paths on the command line: absolute ones in the scripts.
    let o = run(
        &[
            "sweep",
            "slurm",
            "sw.yaml",
            "--shards",
            "3",
            "--out",
            "jobs",
            "--time",
            "00:30:00",
            "--partition",
            "batch",
            "--mem",
            "500M",
            "--cpus-per-task",
            "2",
        ],
        d.path(),
    );
    assert!(o.status.success(), "{}", text(&o));
    let dir = fs::canonicalize(d.path()).unwrap().join("jobs");
    let read = |f: &str| fs::read_to_string(dir.join(f)).unwrap();
    let (sweep, merge, submit) = (
        read("sweep.sbatch"),
        read("merge.sbatch"),
        read("submit.sh"),
    );
    for (name, s) in [("sweep", &sweep), ("merge", &merge), ("submit", &submit)] {
        assert!(s.starts_with("#!/bin/bash\n"), "{name}: no #! line:\n{s}");
        assert!(
            s.contains(&format!("DIR={}\n", dir.display())),
            "{name}:\n{s}"
        );
    }
    // exec: dtg-synth is the task's process (SIGTERM reaches it).
    assert!(sweep.contains("\nexec \"$DTG\" sweep \"$SWEEP\" --shard \"$task/$SHARDS\""));
    assert!(sweep.contains("--out \"$DIR/shard-$task-of-$SHARDS\""));
    assert!(merge.contains("\nexec \"$DTG\" sweep merge "));
    assert!(merge.contains("--out \"$DIR/merged\""));
    // The absolute paths of the binary and of the sweep file.
    let bin = fs::canonicalize(BIN).unwrap();
    assert!(
        sweep.contains(&format!("\nDTG={}\n", bin.display())),
        "{sweep}"
    );
    assert!(merge.contains(&format!("\nDTG={}\n", bin.display())));
    let sw = dir.parent().unwrap().join("sw.yaml");
    assert!(
        sweep.contains(&format!("\nSWEEP={}\n", sw.display())),
        "{sweep}"
    );
    // N in one place: SHARDS=3 in sweep.sbatch; nothing else says 3 shards.
    assert_eq!(sweep.matches("SHARDS=3").count(), 1, "{sweep}");
    for (name, s) in [("sweep", &sweep), ("merge", &merge), ("submit", &submit)] {
        for bad in ["of-3", "/3 ", "/3\"", "1-3"] {
            assert!(
                !s.contains(bad),
                "{name} hard-codes the shard count ({bad}):\n{s}"
            );
        }
    }
    assert!(!sweep.contains("#SBATCH --array"));
    assert!(!merge.contains("SHARDS=3") && !submit.contains("SHARDS=3"));
    assert!(merge.contains("SHARDS=$(sed") && submit.contains("SHARDS=$(sed"));
    // The options.
    for l in [
        "#SBATCH --cpus-per-task=2\n",
        "#SBATCH --time=00:30:00\n",
        "#SBATCH --partition=batch\n",
        "#SBATCH --mem=500M\n",
    ] {
        assert!(sweep.contains(l), "{l}: {sweep}");
    }
    assert!(sweep.contains("--jobs \"${SLURM_CPUS_PER_TASK:-1}\""));
    // A dependency that cannot hang: afterany (never afterok), and the merge checks.
    assert!(
        submit.contains("--dependency=\"afterany:$deps\""),
        "{submit}"
    );
    assert!(!submit.contains("afterok") && !merge.contains("afterok"));
    assert!(merge.contains("if ! \"$DTG\" sweep status \"$DIR\"; then"));
    assert!(
        submit.contains(&format!("\nLOG_PATTERN={}/logs\n", dir.display())),
        "{submit}"
    );
    assert!(submit.contains(
        "sbatch --parsable --array=\"$tasks\" --output=\"$LOG_PATTERN/shard-%a.%A.out\" \"$DIR/sweep.sbatch\""
    ));
    assert!(submit.contains("echo \"array job $array"));
    assert!(submit.contains("echo \"merge job $merge"));
    // submit.sh is executable; the shard folders are not made yet.
    use std::os::unix::fs::PermissionsExt;
    let mode = fs::metadata(dir.join("submit.sh"))
        .unwrap()
        .permissions()
        .mode();
    assert_eq!(mode & 0o111, 0o111, "submit.sh mode {mode:o}");
    assert!(dir.join("logs").is_dir());
    // The scripts are valid bash.
    for f in ["sweep.sbatch", "merge.sbatch", "submit.sh"] {
        let o = Command::new("bash")
            .arg("-n")
            .arg(dir.join(f))
            .output()
            .unwrap();
        assert!(o.status.success(), "{f}: {}", text(&o));
    }
    // The shard count read back as the scripts do (sed), and by `sweep status`.
    let o = Command::new("sed")
        .args(["-n", r"s/^SHARDS=\([0-9][0-9]*\)$/\1/p"])
        .arg(dir.join("sweep.sbatch"))
        .output()
        .unwrap();
    assert_eq!(String::from_utf8_lossy(&o.stdout), "3\n");
    let o = run(&["sweep", "status", "jobs"], d.path());
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("resubmit: 1-3\n"), "{}", text(&o));
}

#[test]
fn slurm_bad_arguments() {
    let d = tempfile::tempdir().unwrap();
    fs::write(d.path().join("sw.yaml"), SWEEP).unwrap();
    for (args, msg) in [
        (vec!["--shards", "0"], "--shards must be at least 1"),
        (vec!["--shards", "11"], "has only 10 specs"),
        (vec!["--shards", "2", "--time", "1h\n#SBATCH"], "--time"),
        (vec!["--shards", "2", "--partition", "a b"], "--partition"),
        (
            vec!["--shards", "2", "--cpus-per-task", "0"],
            "--cpus-per-task",
        ),
    ] {
        let mut a = vec!["sweep", "slurm", "sw.yaml", "--out", "jobs"];
        a.extend(args.iter());
        let o = run(&a, d.path());
        assert_eq!(o.status.code(), Some(1), "{a:?}: {}", text(&o));
        assert!(text(&o).contains(msg), "{a:?}: {}", text(&o));
        assert!(!d.path().join("jobs").exists(), "{a:?}: wrote files");
    }
    let o = run(
        &[
            "sweep",
            "slurm",
            "nope.yaml",
            "--shards",
            "2",
            "--out",
            "jobs",
        ],
        d.path(),
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).contains("nope.yaml"), "{}", text(&o));
}

#[test]
fn k8s_manifests() {
    let d = tempfile::tempdir().unwrap();
    fs::write(d.path().join("sw.yaml"), SWEEP).unwrap();
    let o = run(
        &[
            "sweep",
            "k8s",
            "sw.yaml",
            "--shards",
            "4",
            "--out",
            "jobs",
            "--image",
            "registry.example/dtg-synth:1",
            "--claim",
            "dtg-results",
        ],
        d.path(),
    );
    assert!(o.status.success(), "{}", text(&o));
    let dir = d.path().join("jobs");
    let job = fs::read_to_string(dir.join("k8s-sweep.yaml")).unwrap();
    let merge = fs::read_to_string(dir.join("k8s-merge.yaml")).unwrap();
    assert_eq!(fs::read_to_string(dir.join("sweep.yaml")).unwrap(), SWEEP);
    assert!(job.contains("UNTESTED"), "{job}");
    let yaml = |t: &str| serde_yaml::from_str::<serde_yaml::Value>(t).unwrap();
    let (job_v, merge_v) = (yaml(&job), yaml(&merge));
    assert_eq!(job_v["spec"]["completionMode"].as_str(), Some("Indexed"));
    assert!(job.contains("  completions: 4\n"));
    let script = |v: &serde_yaml::Value| {
        let c = &v["spec"]["template"]["spec"]["containers"][0];
        assert_eq!(c["volumeMounts"][0]["name"].as_str(), Some("sweep"));
        c["args"][0].as_str().unwrap().to_string()
    };
    let (js, ms) = (script(&job_v), script(&merge_v));
    assert!(js.contains("i=$((JOB_COMPLETION_INDEX + 1))\n"), "{js}");
    assert!(
        js.contains("exec \"$DTG\" sweep \"$DIR/sweep.yaml\" --shard \"$i/4\""),
        "{js}"
    );
    assert_eq!(
        job_v["spec"]["template"]["spec"]["volumes"][0]["persistentVolumeClaim"]["claimName"]
            .as_str(),
        Some("dtg-results")
    );
    assert!(ms.contains("exec \"$DTG\" sweep merge \"$@\""), "{ms}");
    assert!(
        ms.starts_with("\"$DTG\" sweep status \"$DIR\" || exit 1\n"),
        "{ms}"
    );
    // `sweep status` finds the shard count in k8s-sweep.yaml.
    let o = run(&["sweep", "status", "jobs"], d.path());
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("resubmit: 1-4\n"), "{}", text(&o));
}

/// A shard folder by hand: its manifest (as a shard run writes it) and `done` result lines.
fn fake_shard(jobs: &Path, sweep: &Path, i: usize, n: usize, done: usize) {
    let d = jobs.join(format!("shard-{i}-of-{n}"));
    // The manifest as a real shard run writes it: run the shard with nothing to do...
    let o = Command::new(BIN)
        .args([
            "sweep",
            sweep.to_str().unwrap(),
            "--shard",
            &format!("{i}/{n}"),
        ])
        .arg("--out")
        .arg(&d)
        .args(["--jobs", "1"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", text(&o));
    // ... then keep `done` of its result lines.
    let r = d.join("results.jsonl");
    let lines: Vec<String> = fs::read_to_string(&r)
        .unwrap()
        .lines()
        .take(done)
        .map(|l| format!("{l}\n"))
        .collect();
    fs::write(&r, lines.concat()).unwrap();
}

#[test]
fn status_of_a_jobs_directory() {
    let d = tempfile::tempdir().unwrap();
    // 3 specs only: fast.
    let sweep = d.path().join("sw.yaml");
    fs::write(
        &sweep,
        "name: tiny\ngyros: [MG-4]\nrequirements: {bandwidth_hz: [40, 60, 80], peak_db: 3.5}\n",
    )
    .unwrap();
    let jobs = d.path().join("jobs");
    // No sweep.sbatch: the shard count from the folder names. 3 specs in 2 shards: shard
    // 1 has indices 0 and 2, shard 2 index 1.
    fake_shard(&jobs, &sweep, 1, 2, 1); // 1 of 2 done
    let o = run(&["sweep", "status", jobs.to_str().unwrap()], d.path());
    let t = text(&o);
    assert_eq!(o.status.code(), Some(2), "{t}");
    assert!(t.contains("sweep tiny, 3 specs in 2 shards: 1 done"), "{t}");
    assert!(
        t.contains("shard 1/2 (task 1): 1/2 specs: unfinished"),
        "{t}"
    );
    // Without the jobs directory's shards.json (written by `sweep slurm`), the size of
    // a shard not started is not known.
    assert!(
        t.contains("shard 2/2 (task 2): not started (pending"),
        "{t}"
    );
    assert!(t.contains("resubmit: 1-2\n"), "{t}");
    // A shard running now (its progress.json fresh): its rate and time left, and the
    // whole directory's.
    let now = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .as_secs_f64();
    let progress = jobs.join("shard-1-of-2/progress.json");
    fs::write(
        &progress,
        format!(
            "{{\"specs\": 2, \"done\": 1, \"specs_per_s\": 0.5, \"eta_s\": 2.0, \
             \"updated_unix_s\": {now}, \"running\": true}}"
        ),
    )
    .unwrap();
    fs::write(
        jobs.join("shards.json"),
        "{\"shards\": [{\"specs\": 2}, {\"specs\": 1}]}",
    )
    .unwrap();
    let t = text(&run(&["sweep", "status", jobs.to_str().unwrap()], d.path()));
    assert!(
        t.contains("shard 1/2 (task 1): 1/2 specs: running, 0.5 specs/s, about 2 s left"),
        "{t}"
    );
    assert!(
        t.contains("shard 2/2 (task 2): 0/1 specs: not started"),
        "{t}"
    );
    // The directory: the running shards' rate; time left the longest of the shards' (the
    // one not started: 1 spec at the mean rate of the running shards, 2 s).
    assert!(
        t.contains("1 done, 0.5 specs/s in all, about 2 s left"),
        "{t}"
    );
    // Stale (not rewritten for over a minute): not running.
    fs::write(
        &progress,
        format!(
            "{{\"specs\": 2, \"done\": 1, \"specs_per_s\": 0.5, \"eta_s\": 2.0, \
             \"updated_unix_s\": {}, \"running\": true}}",
            now - 120.0
        ),
    )
    .unwrap();
    let t = text(&run(&["sweep", "status", jobs.to_str().unwrap()], d.path()));
    assert!(t.contains("1/2 specs: unfinished"), "{t}");
    fs::remove_file(jobs.join("shards.json")).unwrap();
    fake_shard(&jobs, &sweep, 2, 2, 1);
    let o = run(&["sweep", "status", jobs.to_str().unwrap()], d.path());
    let t = text(&o);
    assert!(t.contains("shard 2/2 (task 2): done (1/1 specs"), "{t}");
    assert!(t.contains("specs, peak memory "), "{t}");
    assert!(t.contains("resubmit: 1\n"), "{t}");
    fake_shard(&jobs, &sweep, 1, 2, 2);
    let o = run(&["sweep", "status", jobs.to_str().unwrap()], d.path());
    let t = text(&o);
    assert_eq!(o.status.code(), Some(0), "{t}");
    assert!(t.contains("3 specs in 2 shards: 3 done"), "{t}");
    assert!(t.contains("all shards done\n"), "{t}");
    // A shard folder of another shard: broken, to resubmit.
    fs::rename(jobs.join("shard-2-of-2"), d.path().join("x")).unwrap();
    fs::rename(jobs.join("shard-1-of-2"), jobs.join("shard-2-of-2")).unwrap();
    let o = run(&["sweep", "status", jobs.to_str().unwrap()], d.path());
    let t = text(&o);
    assert_eq!(o.status.code(), Some(2), "{t}");
    assert!(t.contains("holds shard 1/2 instead of shard 2/2"), "{t}");
    // Not a jobs directory.
    let o = run(&["sweep", "status", d.path().to_str().unwrap()], d.path());
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).contains("not the jobs directory"), "{}", text(&o));
}
