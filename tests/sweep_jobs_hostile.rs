//! The generated job scripts and manifests under hostile paths: a jobs directory, sweep
//! file and program whose names hold every shell metacharacter, quotes, newlines, spaces,
//! leading dashes, `%` (sbatch's file-name patterns), globs and non-ASCII. The Slurm
//! scripts must pass `bash -n` and, run end to end with stand-ins for `sbatch`,
//! `scancel`, `squeue` and dtg-synth, start exactly the expected commands with exactly
//! the expected arguments, and nothing else. The Kubernetes manifests must read back, by
//! a YAML parser, as exactly the keys written, the values byte for byte.

use std::fs;
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

const SWEEP: &str = "\
name: hostile-jobs
gyros: [MG-4]
requirements:
  bandwidth_hz: [30, 45]
  peak_db: 3.5
";

/// Names that would run `touch PWNED` (or break a line, a word or a pattern) if pasted
/// into a script unquoted.
const HOSTILE: &[&str] = &[
    "semi;touch PWNED;x",
    "amp&touch PWNED&x",
    "pipe|touch PWNED",
    "redir>PWNED<x",
    "paren(touch PWNED)",
    "sub$(touch PWNED)",
    "back`touch PWNED`",
    "var$HOME${IFS}x",
    "sq'touch PWNED'",
    "dq\"touch PWNED\"",
    "nl\ntouch PWNED\n",
    "cr\rx",
    "tab\tx",
    "sp ace  two",
    "-leading-dash",
    "--output=PWNED",
    "pct%a%A%j%%x",
    "glob*?[ab]",
    "~tilde",
    "#hash",
    "bang!x",
    "brace{a,b}",
    "Kreisel-Prüfstand-ß-€",
];

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

fn write_exec(p: &Path, script: &str) {
    fs::write(p, script).unwrap();
    fs::set_permissions(p, fs::Permissions::from_mode(0o755)).unwrap();
}

/// Every file named PWNED below `root`.
fn pwned_files(root: &Path, out: &mut Vec<PathBuf>) {
    for e in fs::read_dir(root).unwrap() {
        let p = e.unwrap().path();
        if p.file_name().is_some_and(|n| n == "PWNED") {
            out.push(p.clone());
        }
        if p.is_dir() && !p.is_symlink() {
            pwned_files(&p, out);
        }
    }
}

/// The argument vectors a stand-in recorded (`printf '%s\0' "$@"`, one call a line of
/// records ended by an empty argument).
fn calls(log: &Path) -> Vec<Vec<String>> {
    let Ok(bytes) = fs::read(log) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    let mut cur = Vec::new();
    for part in bytes.split(|&b| b == 0) {
        let s = String::from_utf8(part.to_vec()).unwrap();
        if s == "<end>" {
            out.push(std::mem::take(&mut cur));
        } else {
            cur.push(s);
        }
    }
    out
}

/// A stand-in program recording its arguments, NUL-separated, then `<end>`.
fn recorder(log: &Path, then: &str) -> String {
    format!(
        "#!/bin/bash\nprintf '%s\\0' \"$@\" '<end>' >> {log}\n{then}\n",
        log = dtg_quote(log.to_str().unwrap())
    )
}

/// Test-side shell quoting (independent of the crate's).
fn dtg_quote(s: &str) -> String {
    format!("'{}'", s.replace('\'', "'\"'\"'"))
}

#[test]
fn slurm_scripts_under_hostile_paths_run_only_what_they_should() {
    let root = tempfile::tempdir().unwrap();
    let root = fs::canonicalize(root.path()).unwrap();
    let tools = root.join("tools");
    fs::create_dir(&tools).unwrap();
    let logs = root.join("recorded");
    fs::create_dir(&logs).unwrap();
    let sbatch_log = logs.join("sbatch");
    let dtg_log = logs.join("dtg");
    // sbatch: record the arguments, then run the script as Slurm would (task 1 of the
    // array, or the merge), printing a job id.
    write_exec(
        &tools.join("sbatch"),
        &recorder(
            &sbatch_log,
            "script=${@: -1}\n\
             case \"$*\" in *--array=*) SLURM_ARRAY_TASK_ID=1 bash \"$script\" ;; \
             *) bash \"$script\" ;; esac >&2\necho 4242",
        ),
    );
    write_exec(&tools.join("scancel"), "#!/bin/bash\nexit 0\n");
    write_exec(&tools.join("squeue"), "#!/bin/bash\nexit 0\n");
    let path = format!("{}:/usr/bin:/bin", tools.display());

    for (k, name) in HOSTILE.iter().enumerate() {
        // The jobs directory, the sweep file and the program each under a hostile folder.
        let base = root.join(format!("case{k}")).join(name);
        fs::create_dir_all(&base).unwrap();
        let sweep = base.join(format!("{name}.yaml"));
        fs::write(&sweep, SWEEP).unwrap();
        let bin = base.join(format!("dtg {name}"));
        write_exec(&bin, &recorder(&dtg_log, "exit 0"));
        let jobs = base.join(format!("jobs {name}"));
        let _ = fs::remove_file(&dtg_log);
        let _ = fs::remove_file(&sbatch_log);
        let o = Command::new(BIN)
            .args(["sweep", "slurm"])
            .arg(&sweep)
            .args(["--shards", "2", "--out"])
            .arg(&jobs)
            .arg("--bin")
            .arg(&bin)
            .current_dir(&root)
            .output()
            .unwrap();
        assert!(o.status.success(), "{name:?}: {}", text(&o));
        // The command it prints to paste names submit.sh as one shell word (exactly,
        // unless the path holds a control character, shown escaped), and runs nothing.
        let out = String::from_utf8_lossy(&o.stdout);
        let hint = out
            .lines()
            .last()
            .unwrap()
            .split("; submit with ")
            .nth(1)
            .unwrap();
        let echoed = Command::new("bash")
            .args(["-c", &format!("printf %s {hint}")])
            .current_dir(&base)
            .output()
            .unwrap();
        if !name.chars().any(char::is_control) {
            assert_eq!(
                String::from_utf8_lossy(&echoed.stdout),
                jobs.join("submit.sh").to_str().unwrap(),
                "{name:?}: {out}"
            );
        }
        for f in ["sweep.sbatch", "merge.sbatch", "submit.sh"] {
            let o = Command::new("bash")
                .arg("-n")
                .arg(jobs.join(f))
                .output()
                .unwrap();
            assert!(o.status.success(), "{name:?}: {f}: {}", text(&o));
        }
        let o = Command::new(jobs.join("submit.sh"))
            .env("PATH", &path)
            .current_dir(&root)
            .output()
            .unwrap();
        assert!(o.status.success(), "{name:?}: submit.sh: {}", text(&o));
        let mut pwned = Vec::new();
        pwned_files(&root, &mut pwned);
        assert!(
            pwned.is_empty(),
            "{name:?}: ran an injected command: {pwned:?}"
        );

        let j = jobs.to_str().unwrap();
        // sbatch's file-name pattern of the logs folder: `%` doubled.
        let logs = format!("{}/logs", j.replace('%', "%%"));
        let sbatch = calls(&sbatch_log);
        assert_eq!(
            sbatch,
            vec![
                vec![
                    "--parsable".to_string(),
                    "--array=1-2".into(),
                    format!("--output={logs}/shard-%a.%A.out"),
                    format!("{j}/sweep.sbatch"),
                ],
                vec![
                    "--parsable".to_string(),
                    "--dependency=afterany:4242".into(),
                    format!("--output={logs}/merge.%j.out"),
                    format!("{j}/merge.sbatch"),
                ],
            ],
            "{name:?}"
        );
        let dtg = calls(&dtg_log);
        let shard1 = format!("{j}/shard-1-of-2");
        let shard2 = format!("{j}/shard-2-of-2");
        let want: Vec<Vec<String>> = vec![
            [
                "sweep",
                sweep.to_str().unwrap(),
                "--shard",
                "1/2",
                "--out",
                &shard1,
                "--jobs",
                "1",
            ]
            .map(String::from)
            .to_vec(),
            ["sweep", "status", j].map(String::from).to_vec(),
            [
                "sweep",
                "merge",
                &shard1,
                &shard2,
                "--out",
                &format!("{j}/merged"),
            ]
            .map(String::from)
            .to_vec(),
        ];
        assert_eq!(dtg, want, "{name:?}");
        assert!(jobs.join("logs").is_dir(), "{name:?}");
    }
}

#[test]
fn slurm_refuses_a_jobs_directory_with_a_backslash() {
    let root = tempfile::tempdir().unwrap();
    fs::write(root.path().join("sw.yaml"), SWEEP).unwrap();
    let o = Command::new(BIN)
        .args([
            "sweep", "slurm", "sw.yaml", "--shards", "2", "--out", "jobs\\x",
        ])
        .current_dir(root.path())
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("holds a backslash"), "{}", text(&o));
    assert!(!root.path().join("jobs\\x").exists());
}

#[test]
fn slurm_refuses_a_path_that_is_not_utf8() {
    use std::ffi::OsStr;
    use std::os::unix::ffi::OsStrExt;
    let root = tempfile::tempdir().unwrap();
    fs::write(root.path().join("sw.yaml"), SWEEP).unwrap();
    let o = Command::new(BIN)
        .args(["sweep", "slurm", "sw.yaml", "--shards", "2", "--out"])
        .arg(OsStr::from_bytes(b"jobs-\xff"))
        .current_dir(root.path())
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("not valid UTF-8"), "{}", text(&o));
}

/// The container of a Job manifest, read back by a YAML parser.
fn container(doc: &serde_yaml::Value) -> &serde_yaml::Mapping {
    doc["spec"]["template"]["spec"]["containers"][0]
        .as_mapping()
        .unwrap()
}

fn run_k8s(dir: &Path, out: &Path, bin: &str, sweep_name_dir: &Path) -> Output {
    Command::new(BIN)
        .args(["sweep", "k8s"])
        .arg(sweep_name_dir)
        .args(["--shards", "2", "--out"])
        .arg(out)
        .args([
            "--bin",
            bin,
            "--image",
            "reg.example/dtg:1",
            "--claim",
            "pvc-1",
        ])
        .current_dir(dir)
        .output()
        .unwrap()
}

#[test]
fn k8s_manifests_under_hostile_values_hold_exactly_their_keys() {
    let root = tempfile::tempdir().unwrap();
    let root = fs::canonicalize(root.path()).unwrap();
    let sweep = root.join("sw.yaml");
    fs::write(&sweep, SWEEP).unwrap();
    let log = root.join("dtg.log");
    let fake = root.join("fake-dtg");
    write_exec(&fake, &recorder(&log, "exit 0"));
    let bins = [
        "dtg\"\n          securityContext: {privileged: true}\n#",
        "x'\n- privileged: true",
        "${IFS}$(touch PWNED)`touch PWNED`",
        "back\\slash\\n\\",
    ];
    for (k, name) in HOSTILE.iter().enumerate() {
        let out = root.join(format!("k{k}")).join(name);
        let bin = bins[k % bins.len()];
        let o = run_k8s(&root, &out, bin, &sweep);
        assert!(o.status.success(), "{name:?}: {}", text(&o));
        let j = out.to_str().unwrap();
        for (f, container_name, cpu) in [
            ("k8s-sweep.yaml", "sweep", "1"),
            ("k8s-merge.yaml", "merge", "1"),
        ] {
            let t = fs::read_to_string(out.join(f)).unwrap();
            let doc: serde_yaml::Value = serde_yaml::from_str(&t).unwrap();
            let keys: Vec<&str> = doc
                .as_mapping()
                .unwrap()
                .keys()
                .map(|k| k.as_str().unwrap())
                .collect();
            assert_eq!(
                keys,
                ["apiVersion", "kind", "metadata", "spec"],
                "{name:?}: {f}"
            );
            let c = container(&doc);
            let ckeys: Vec<&str> = c.keys().map(|k| k.as_str().unwrap()).collect();
            assert_eq!(
                ckeys,
                [
                    "name",
                    "image",
                    "resources",
                    "env",
                    "command",
                    "args",
                    "volumeMounts"
                ],
                "{name:?}: {f}"
            );
            assert_eq!(c["name"].as_str(), Some(container_name));
            assert_eq!(c["resources"]["requests"]["cpu"].as_str(), Some(cpu));
            assert_eq!(c["env"][0]["name"].as_str(), Some("DIR"));
            assert_eq!(c["env"][0]["value"].as_str(), Some(j), "{name:?}: {f}");
            assert_eq!(c["env"][1]["name"].as_str(), Some("DTG"));
            assert_eq!(c["env"][1]["value"].as_str(), Some(bin), "{name:?}: {f}");
            assert_eq!(c["volumeMounts"][0]["mountPath"].as_str(), Some(j));
            assert!(
                !t.contains("\nsecurityContext")
                    && doc["spec"]["template"]["spec"]
                        .get("securityContext")
                        .is_none()
            );
            let job = doc["metadata"]["name"].as_str().unwrap();
            assert!(
                dtg_synth::sweep::jobs::is_k8s_name(job),
                "{name:?}: {f}: Job name {job:?}"
            );
            // The pod's script, run as the pod's /bin/sh would, with the values from the
            // environment: exactly the expected dtg-synth commands.
            let script = c["args"][0].as_str().unwrap();
            let _ = fs::remove_file(&log);
            let o = Command::new("sh")
                .args(["-c", script])
                .env("DIR", j)
                .env("DTG", &fake)
                .env("JOB_COMPLETION_INDEX", "1")
                .current_dir(&root)
                .output()
                .unwrap();
            assert!(o.status.success(), "{name:?}: {f}: {}", text(&o));
            let s1 = format!("{j}/shard-1-of-2");
            let s2 = format!("{j}/shard-2-of-2");
            let want: Vec<Vec<String>> = if f == "k8s-sweep.yaml" {
                vec![[
                    "sweep",
                    &format!("{j}/sweep.yaml"),
                    "--shard",
                    "2/2",
                    "--out",
                    &s2,
                    "--jobs",
                    "1",
                ]
                .map(String::from)
                .to_vec()]
            } else {
                vec![
                    ["sweep", "status", j].map(String::from).to_vec(),
                    ["sweep", "merge", &s1, &s2, "--out", &format!("{j}/merged")]
                        .map(String::from)
                        .to_vec(),
                ]
            };
            assert_eq!(calls(&log), want, "{name:?}: {f}");
        }
    }
    let mut pwned = Vec::new();
    pwned_files(&root, &mut pwned);
    assert!(pwned.is_empty(), "ran an injected command: {pwned:?}");
}

#[test]
fn k8s_job_names_are_valid_and_distinct_per_jobs_directory() {
    let root = tempfile::tempdir().unwrap();
    let long = format!(
        "name: {}\ngyros: [MG-4]\nrequirements:\n  bandwidth_hz: [30, 45]\n",
        "Very_Long.Sweep-Name".repeat(3)
    );
    fs::write(root.path().join("long.yaml"), long).unwrap();
    let mut names = Vec::new();
    for out in ["a/jobs", "b/jobs"] {
        let o = run_k8s(
            root.path(),
            Path::new(out),
            "dtg-synth",
            Path::new("long.yaml"),
        );
        assert!(o.status.success(), "{}", text(&o));
        for f in ["k8s-sweep.yaml", "k8s-merge.yaml"] {
            let t = fs::read_to_string(root.path().join(out).join(f)).unwrap();
            let doc: serde_yaml::Value = serde_yaml::from_str(&t).unwrap();
            let n = doc["metadata"]["name"].as_str().unwrap().to_string();
            assert!(dtg_synth::sweep::jobs::is_k8s_name(&n), "{n:?}");
            names.push(n);
        }
    }
    let distinct: std::collections::BTreeSet<_> = names.iter().collect();
    assert_eq!(distinct.len(), 4, "{names:?}");
}
