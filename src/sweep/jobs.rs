//! Batch-system job scripts of a sharded sweep: `dtg-synth sweep slurm` (a Slurm
//! job array, its merge, and a submit script) and `dtg-synth sweep k8s` (a Kubernetes
//! indexed Job and its merge Job). Pure functions returning the texts; the binary writes
//! them. Shard `i` of `N` writes `DIR/shard-i-of-N`; the merge writes `DIR/merged`.
//!
//! The number of shards is written once: the line `SHARDS=N` of `sweep.sbatch`. The
//! submit and merge scripts and `dtg-synth sweep status` read it from there
//! ([`shards_in_script`]); `--array` is given by `submit.sh` on the command line.
//! Every program is started with `exec`, so that dtg-synth is the task's process and the
//! SIGTERM of `scancel` or of the time limit reaches it (it then finishes the specs in
//! flight, writes the summaries and exits 130; the shard resumes when run again).

use super::plan::fnv1a64;
use crate::util::quote;
use std::path::{Path, PathBuf};

/// File names in the jobs directory.
pub const SWEEP_SBATCH: &str = "sweep.sbatch";
pub const MERGE_SBATCH: &str = "merge.sbatch";
pub const SUBMIT_SH: &str = "submit.sh";
pub const K8S_SWEEP: &str = "k8s-sweep.yaml";
pub const K8S_MERGE: &str = "k8s-merge.yaml";
/// The copy of the sweep file a Kubernetes job reads (on the shared volume).
pub const K8S_SWEEP_COPY: &str = "sweep.yaml";
/// Where the merge writes, inside the jobs directory.
pub const MERGED: &str = "merged";
/// Slurm's output files (one per task and submission, one per merge).
pub const LOGS: &str = "logs";
/// What each shard holds (its number of specs and estimated cost), for `sweep status`.
pub const SHARDS_JSON: &str = "shards.json";

/// The text of `shards.json`: the sweep, its searches and estimated cost, and per shard
/// its number of specs and estimated cost (in loop searches without compensator).
pub fn shards_json(sweep_name: &str, specs: usize, layout: &super::ShardLayout) -> String {
    let n = layout.specs.len();
    let shards: Vec<serde_json::Value> = layout
        .specs
        .iter()
        .zip(&layout.cost)
        .enumerate()
        .map(|(i, (s, c))| {
            serde_json::json!({"shard": format!("{}/{n}", i + 1), "specs": s,
                               "estimated_cost": (c * 1000.0).round() / 1000.0})
        })
        .collect();
    let v = serde_json::json!({
        "sweep": sweep_name,
        "specs": specs,
        "searches": layout.searches,
        "estimated_cost": (layout.whole_cost * 1000.0).round() / 1000.0,
        "shards": shards,
    });
    let mut t = serde_json::to_string_pretty(&v).unwrap_or_default();
    t.push('\n');
    t
}

/// `shard-i-of-N`.
pub fn shard_dir_name(i: usize, n: usize) -> String {
    format!("shard-{i}-of-{n}")
}

/// What a set of job scripts runs. Every path absolute.
#[derive(Debug, Clone)]
pub struct JobSpec<'a> {
    pub sweep_name: &'a str,
    /// Specs of the whole sweep.
    pub specs: usize,
    pub sweep_file: &'a Path,
    /// The dtg-synth binary (Slurm: an absolute path valid on every node; Kubernetes: the
    /// program name or path inside the image).
    pub bin: &'a Path,
    /// The jobs directory (shards and merge under it).
    pub out: &'a Path,
    pub shards: usize,
    pub cpus_per_task: usize,
}

/// Slurm options of `sweep slurm`.
#[derive(Debug, Clone, Default)]
pub struct SlurmOptions<'a> {
    /// `--time` (e.g. `01:00:00`).
    pub time: Option<&'a str>,
    pub partition: Option<&'a str>,
    /// `--mem` per task (e.g. `500M`).
    pub mem: Option<&'a str>,
}

/// The three files of `sweep slurm`.
#[derive(Debug, Clone)]
pub struct SlurmScripts {
    pub sweep_sbatch: String,
    pub merge_sbatch: String,
    pub submit_sh: String,
}

/// The job name of a sweep's array (the merge's is this + `-merge`): `dtg-`, the sweep name
/// (characters outside `[A-Za-z0-9_.-]` as `-`, at most 40 of them) and a hash of the jobs
/// directory, so that two directories of one sweep do not meet. Safe in `#SBATCH` lines
/// and, lower-cased, a Kubernetes name of at most 57 characters (63 with `-merge`).
pub fn job_name(sweep_name: &str, out: &Path) -> String {
    let h = fnv1a64(out.as_os_str().as_encoded_bytes());
    let safe: String = sweep_name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "_.-".contains(c) {
                c
            } else {
                '-'
            }
        })
        .take(40)
        .collect();
    format!("dtg-{safe}-{:08x}", (h >> 32) as u32)
}

/// The shard count of a jobs directory's script: the first `SHARDS=N` line (`sweep.sbatch`)
/// or `completions: N` line (`k8s-sweep.yaml`); None without one. A count that is not a
/// whole number from 1 to [`crate::spec::sweep::MAX_SWEEP_SPECS`] (a shard holds at least
/// one spec) is an error naming the line, before anything is sized by it.
pub fn shards_in_script(text: &str) -> Option<Result<usize, ShardCountError>> {
    use crate::spec::sweep::MAX_SWEEP_SPECS;
    text.lines().enumerate().find_map(|(i, l)| {
        let l = l.trim();
        let n = l
            .strip_prefix("SHARDS=")
            .or_else(|| l.strip_prefix("completions: "))?;
        Some(match n.trim().parse::<usize>() {
            Ok(k) if (1..=MAX_SWEEP_SPECS).contains(&k) => Ok(k),
            _ => Err(ShardCountError {
                line: i + 1,
                text: l.to_string(),
            }),
        })
    })
}

/// A jobs script's shard-count line (1-based `line`, trimmed `text`) that holds no count
/// from 1 to [`crate::spec::sweep::MAX_SWEEP_SPECS`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ShardCountError {
    pub line: usize,
    pub text: String,
}

impl std::fmt::Display for ShardCountError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        use crate::spec::sweep::MAX_SWEEP_SPECS;
        let shown: String = self.text.chars().take(40).collect();
        let cut = if shown.len() < self.text.len() {
            "..."
        } else {
            ""
        };
        write!(
            f,
            "line {}: `{shown}{cut}`: the shard count must be a whole number from 1 to \
             {MAX_SWEEP_SPECS} (the largest sweep; a shard holds at least one spec); \
             was the file edited? Write the jobs directory again with `dtg-synth \
             sweep slurm` (or `sweep k8s`)",
            self.line
        )
    }
}

impl std::error::Error for ShardCountError {}

/// Why the job scripts or manifests of a sweep cannot be written.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum JobsError {
    /// `--shards 0`.
    NoShards,
    /// More shards than specs.
    TooManyShards {
        shards: usize,
        sweep_name: String,
        specs: usize,
    },
    /// `--cpus-per-task 0`.
    NoCpus,
    /// A path (`what`: the jobs directory, sweep file, program) that is not UTF-8.
    NotUtf8 { what: &'static str, path: PathBuf },
    /// A value for an `#SBATCH` line or a manifest (`what`: its option) with characters
    /// outside its set.
    UnexpectedCharacters { what: &'static str, value: String },
    /// A Slurm jobs directory with a backslash.
    BackslashInJobsDir(String),
    /// A Kubernetes jobs directory that is not absolute or holds a `:`.
    NotMountPath(String),
}

impl std::fmt::Display for JobsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            JobsError::NoShards => f.write_str("--shards must be at least 1"),
            JobsError::TooManyShards {
                shards,
                sweep_name,
                specs,
            } => write!(
                f,
                "--shards {shards}: the sweep `{sweep_name}` has only {specs} specs"
            ),
            JobsError::NoCpus => f.write_str("--cpus-per-task must be at least 1"),
            JobsError::NotUtf8 { what, path } => write!(
                f,
                "{}: the {what} is not valid UTF-8: it cannot be written into a job script",
                path.display()
            ),
            JobsError::UnexpectedCharacters { what, value } => {
                write!(f, "{what} {value:?}: unexpected characters")
            }
            JobsError::BackslashInJobsDir(out) => write!(
                f,
                "{out}: the jobs directory holds a backslash: sbatch then ignores its \
                 file-name patterns (%a, %A, %j), so the tasks' logs would overwrite each other"
            ),
            JobsError::NotMountPath(dir) => write!(
                f,
                "{dir}: the jobs directory is a volume's mount path in the pods: it must be \
                 absolute and hold no `:`"
            ),
        }
    }
}

impl std::error::Error for JobsError {}

/// `1-3,5,7-8` from sorted task ids.
pub fn task_list(ids: &[usize]) -> String {
    let mut parts: Vec<String> = Vec::new();
    let mut i = 0;
    while i < ids.len() {
        let mut j = i;
        while j + 1 < ids.len() && ids[j + 1] == ids[j] + 1 {
            j += 1;
        }
        parts.push(if j > i {
            format!("{}-{}", ids[i], ids[j])
        } else {
            ids[i].to_string()
        });
        i = j + 1;
    }
    parts.join(",")
}

/// A path as text for a script or manifest: refused unless UTF-8 (a lossy conversion
/// would name another file).
fn path_text<'p>(what: &'static str, p: &'p Path) -> Result<&'p str, JobsError> {
    p.to_str().ok_or_else(|| JobsError::NotUtf8 {
        what,
        path: p.to_path_buf(),
    })
}

/// Values that go into `#SBATCH` lines or YAML unquoted: checked here.
fn check_value(what: &'static str, v: &str, ok: impl Fn(char) -> bool) -> Result<(), JobsError> {
    if v.is_empty() || !v.chars().all(ok) {
        return Err(JobsError::UnexpectedCharacters {
            what,
            value: v.to_string(),
        });
    }
    Ok(())
}

fn check_spec(j: &JobSpec) -> Result<(), JobsError> {
    if j.shards == 0 {
        return Err(JobsError::NoShards);
    }
    if j.shards > j.specs {
        return Err(JobsError::TooManyShards {
            shards: j.shards,
            sweep_name: j.sweep_name.to_string(),
            specs: j.specs,
        });
    }
    if j.cpus_per_task == 0 {
        return Err(JobsError::NoCpus);
    }
    path_text("jobs directory", j.out)?;
    path_text("sweep file", j.sweep_file)?;
    path_text("program (--bin)", j.bin)?;
    Ok(())
}

/// The `#SBATCH` lines common to the array and the merge. Every value here is checked to
/// a small character set (`#SBATCH` lines are not shell: nothing could quote them); the
/// paths of the log files go on `sbatch`'s command line in `submit.sh` instead.
fn sbatch_head(name: &str, cpus: usize, o: &SlurmOptions) -> Result<String, JobsError> {
    let mut s = format!("#!/bin/bash\n#SBATCH --job-name={name}\n#SBATCH --cpus-per-task={cpus}\n");
    if let Some(t) = o.time {
        check_value("--time", t, |c| c.is_ascii_digit() || c == ':' || c == '-')?;
        s += &format!("#SBATCH --time={t}\n");
    }
    if let Some(p) = o.partition {
        check_value("--partition", p, |c| {
            c.is_ascii_alphanumeric() || "_.,-".contains(c)
        })?;
        s += &format!("#SBATCH --partition={p}\n");
    }
    if let Some(m) = o.mem {
        check_value("--mem", m, |c| c.is_ascii_alphanumeric())?;
        s += &format!("#SBATCH --mem={m}\n");
    }
    Ok(s)
}

/// `SHARDS=$(...)`: the shard count read from sweep.sbatch (its one place).
const READ_SHARDS: &str =
    "SHARDS=$(sed -n 's/^SHARDS=\\([0-9][0-9]*\\)$/\\1/p' \"$DIR/sweep.sbatch\")\n\
[ -n \"$SHARDS\" ] || { echo \"no SHARDS=N line in $DIR/sweep.sbatch\" >&2; exit 1; }\n";

/// `sweep.sbatch`, `merge.sbatch` and `submit.sh` of a sweep. Every path and name is
/// pasted through [`quote::shell_word`] (values) or [`quote::shell_comment`] (comments), so any
/// jobs directory, sweep file or program path works and none can add a command.
pub fn slurm_scripts(j: &JobSpec, o: &SlurmOptions) -> Result<SlurmScripts, JobsError> {
    check_spec(j)?;
    let name = job_name(j.sweep_name, j.out);
    let out = path_text("jobs directory", j.out)?;
    if out.contains('\\') {
        return Err(JobsError::BackslashInJobsDir(out.to_string()));
    }
    let dir = quote::shell_word(out);
    let bin = quote::shell_word(path_text("program (--bin)", j.bin)?);
    let sweep = quote::shell_word(path_text("sweep file", j.sweep_file)?);
    let sn = quote::shell_comment(j.sweep_name);
    let n = j.shards;
    let mut sweep_sbatch = sbatch_head(&name, j.cpus_per_task, o)?;
    sweep_sbatch += &format!(
        "#
# Sweep `{sn}` ({specs} specs) in shards, one per task of a Slurm job array: task i runs
# shard i/$SHARDS into $DIR/shard-i-of-$SHARDS. Written by `dtg-synth sweep slurm`.
# Submit with $DIR/submit.sh (it adds --array=1-$SHARDS, the log files and the merge job);
# resubmit tasks with $DIR/submit.sh 2,5 (what `dtg-synth sweep status $DIR` says). A task
# resumes: the specs done are skipped. dtg-synth is exec'd, so it is the task's process and
# gets the SIGTERM of scancel or of the time limit: it finishes the specs in flight and
# exits 130. Needs a filesystem shared by all nodes (binary, sweep file, $DIR).
set -euo pipefail
SHARDS={n}
DTG={bin}
SWEEP={sweep}
DIR={dir}
task=${{SLURM_ARRAY_TASK_ID:-}}
case $task in
  '' | *[!0-9]*)
    echo \"sweep.sbatch: not a job array task: submit with $DIR/submit.sh\" >&2
    exit 1 ;;
esac
if [ \"$task\" -lt 1 ] || [ \"$task\" -gt \"$SHARDS\" ]; then
  echo \"sweep.sbatch: task $task is not a shard (1-$SHARDS)\" >&2
  exit 1
fi
exec \"$DTG\" sweep \"$SWEEP\" --shard \"$task/$SHARDS\" --out \"$DIR/shard-$task-of-$SHARDS\" \\
  --jobs \"${{SLURM_CPUS_PER_TASK:-1}}\"
",
        specs = j.specs,
    );
    let mut merge_sbatch = sbatch_head(&format!("{name}-merge"), 1, o)?;
    merge_sbatch += &format!(
        "#
# Merge of the shards of sweep `{sn}` into $DIR/{MERGED}. Written by `dtg-synth sweep slurm`;
# $DIR/submit.sh submits it with --dependency=afterany on the array: it runs once every
# task has ended in whatever state (so a cancelled or failed task cannot leave it pending
# forever), and first checks that every shard is done. If one is not, it fails and its
# output says which tasks to resubmit ($DIR/submit.sh TASKS, which submits a new merge).
set -euo pipefail
DTG={bin}
DIR={dir}
{READ_SHARDS}if ! \"$DTG\" sweep status \"$DIR\"; then
  echo \"merge.sbatch: not every shard is done: resubmit the tasks above with $DIR/submit.sh TASKS\" >&2
  exit 1
fi
dirs=()
for ((i = 1; i <= SHARDS; i++)); do dirs+=(\"$DIR/shard-$i-of-$SHARDS\"); done
exec \"$DTG\" sweep merge \"${{dirs[@]}}\" --out \"$DIR/{MERGED}\"
",
    );
    let submit_sh = format!(
        "#!/bin/bash
# Submit sweep `{sn}` to Slurm: the job array of $DIR/sweep.sbatch (every task, or the
# tasks given, e.g. `submit.sh 2,5` as `dtg-synth sweep status $DIR` prints them) and
# $DIR/merge.sbatch with --dependency=afterany on it; prints both job ids. Written by
# `dtg-synth sweep slurm`. Run it from any directory where sbatch works (paths are
# absolute). The logs go to $DIR/{LOGS}; LOG_PATTERN is that folder as an sbatch file-name
# pattern (a `%` of the path doubled, so that sbatch does not take it for one of its own).
set -euo pipefail
DIR={dir}
LOG_PATTERN={logs}
NAME={qname}
{READ_SHARDS}tasks=${{1:-1-$SHARDS}}
mkdir -p -- \"$DIR/{LOGS}\"
# A merge of an earlier submission that is still waiting would run before the tasks
# submitted now: cancel it, the merge submitted below replaces it.
scancel --name=\"$NAME-merge\" --state=PENDING || true
array=$(sbatch --parsable --array=\"$tasks\" --output=\"$LOG_PATTERN/shard-%a.%A.out\" \"$DIR/sweep.sbatch\")
array=${{array%%;*}}
# The merge waits for this array and for any earlier array of this sweep still queued.
deps=$({{ echo \"$array\"; squeue -h --name=\"$NAME\" -o %F || true; }} | sort -un | paste -sd: -)
merge=$(sbatch --parsable --dependency=\"afterany:$deps\" --output=\"$LOG_PATTERN/merge.%j.out\" \"$DIR/merge.sbatch\")
merge=${{merge%%;*}}
echo \"array job $array: tasks $tasks of 1-$SHARDS -> $DIR/shard-<task>-of-$SHARDS (logs in $DIR/{LOGS})\"
echo \"merge job $merge: after job(s) $deps end -> $DIR/{MERGED}\"
",
        qname = quote::shell_word(&name),
        logs = quote::shell_word(&format!("{}/{LOGS}", out.replace('%', "%%"))),
    );
    Ok(SlurmScripts {
        sweep_sbatch,
        merge_sbatch,
        submit_sh,
    })
}

/// Kubernetes options of `sweep k8s`.
#[derive(Debug, Clone)]
pub struct K8sOptions<'a> {
    pub image: &'a str,
    /// PersistentVolumeClaim holding the jobs directory, mounted at its path in the pods.
    pub claim: &'a str,
    /// Memory request per pod (e.g. `500Mi`).
    pub memory: Option<&'a str>,
}

/// The two manifests of `sweep k8s`.
#[derive(Debug, Clone)]
pub struct K8sManifests {
    pub sweep_job: String,
    pub merge_job: String,
}

/// A Kubernetes object name (RFC 1123 label: lower-case letters, digits and `-`, starting
/// and ending alphanumeric, at most 63 characters) from a [`job_name`].
fn k8s_name(s: &str) -> String {
    let n: String = s
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '-'
            }
        })
        .take(63)
        .collect();
    n.trim_matches('-').to_string()
}

/// Whether `s` is a valid Kubernetes object name (RFC 1123 label).
pub fn is_k8s_name(s: &str) -> bool {
    (1..=63).contains(&s.len())
        && s.bytes()
            .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'-')
        && !s.starts_with('-')
        && !s.ends_with('-')
}

/// The shell script of the shards' pods: shard `JOB_COMPLETION_INDEX + 1` of `n`. The
/// paths come from the environment (`DIR`, `DTG`), always double-quoted.
fn k8s_shard_script(n: usize, cpus: usize) -> String {
    format!(
        "i=$((JOB_COMPLETION_INDEX + 1))\n\
         exec \"$DTG\" sweep \"$DIR/{K8S_SWEEP_COPY}\" --shard \"$i/{n}\" \\\n  \
         --out \"$DIR/shard-$i-of-{n}\" --jobs {cpus}\n"
    )
}

/// The shell script of the merge pod: every shard's folder as one quoted word each.
fn k8s_merge_script(n: usize) -> String {
    format!(
        "\"$DTG\" sweep status \"$DIR\" || exit 1\n\
         set --\n\
         i=1\n\
         while [ \"$i\" -le {n} ]; do set -- \"$@\" \"$DIR/shard-$i-of-{n}\"; i=$((i + 1)); done\n\
         exec \"$DTG\" sweep merge \"$@\" --out \"$DIR/{MERGED}\"\n"
    )
}

/// The indexed Job of the shards and the Job of the merge. The pods read the sweep file
/// at `DIR/sweep.yaml` (the binary copies it there) and write under DIR, a volume
/// (`claim`) mounted at DIR's path. The manifests are built as values and emitted by the
/// YAML serializer ([`crate::format::yaml::to_yaml`]), so no value can add a key; only the
/// comments above them are text. Untested on a real cluster.
pub fn k8s_manifests(j: &JobSpec, o: &K8sOptions) -> Result<K8sManifests, JobsError> {
    check_spec(j)?;
    check_value("--image", o.image, |c| {
        c.is_ascii_alphanumeric() || "/._-:@".contains(c)
    })?;
    check_value("--claim", o.claim, |c| {
        c.is_ascii_alphanumeric() || "._-".contains(c)
    })?;
    if let Some(m) = o.memory {
        check_value("--memory", m, |c| c.is_ascii_alphanumeric())?;
    }
    let dir = path_text("jobs directory", j.out)?;
    let bin = path_text("program (--bin)", j.bin)?;
    if !dir.starts_with('/') || dir.contains(':') {
        return Err(JobsError::NotMountPath(dir.to_string()));
    }
    let name = k8s_name(&job_name(j.sweep_name, j.out));
    let merge_name = format!("{name}-merge");
    debug_assert!(is_k8s_name(&name) && is_k8s_name(&merge_name));
    let (n, cpus) = (j.shards, j.cpus_per_task);
    let pod = |container: &str, cpus: usize, script: String| {
        let mut requests = serde_json::Map::new();
        requests.insert("cpu".into(), cpus.to_string().into());
        if let Some(m) = o.memory {
            requests.insert("memory".into(), m.into());
        }
        serde_json::json!({
            "spec": {
                "restartPolicy": "Never",
                "terminationGracePeriodSeconds": 60,
                "containers": [{
                    "name": container,
                    "image": o.image,
                    "resources": {"requests": requests},
                    "env": [{"name": "DIR", "value": dir}, {"name": "DTG", "value": bin}],
                    "command": ["/bin/sh", "-c"],
                    "args": [script],
                    "volumeMounts": [{"name": "sweep", "mountPath": dir}],
                }],
                "volumes": [{"name": "sweep", "persistentVolumeClaim": {"claimName": o.claim}}],
            }
        })
    };
    let head = |what: &str| {
        format!(
            "# {what} of sweep `{sn}` ({specs} specs), written by `dtg-synth sweep k8s`.
# UNTESTED: no Kubernetes cluster in this project's CI (the Slurm scripts are tested).
# The volume of claim `{claim}` is mounted in every pod at DIR = {d}
# It holds the sweep file (DIR/{K8S_SWEEP_COPY}), the shards (DIR/shard-i-of-N) and the
# merge (DIR/{MERGED}).
",
            sn = quote::shell_comment(j.sweep_name),
            specs = j.specs,
            claim = o.claim,
            d = quote::shell_comment(dir),
        )
    };
    let sweep_job = serde_json::json!({
        "apiVersion": "batch/v1",
        "kind": "Job",
        "metadata": {"name": name},
        "spec": {
            "completions": n,
            "parallelism": n,
            "completionMode": "Indexed",
            "backoffLimitPerIndex": 3,
            "template": pod("sweep", cpus, k8s_shard_script(n, cpus)),
        }
    });
    let merge_job = serde_json::json!({
        "apiVersion": "batch/v1",
        "kind": "Job",
        "metadata": {"name": merge_name},
        "spec": {
            "backoffLimit": 0,
            "template": pod("merge", 1, k8s_merge_script(n)),
        }
    });
    Ok(K8sManifests {
        sweep_job: format!(
            "{h}# kubectl apply -f {K8S_SWEEP}
# kubectl wait --for=condition=complete --timeout=-1s job/{name}
# kubectl apply -f {K8S_MERGE}
# backoffLimitPerIndex needs Kubernetes 1.29+. A shard is resumable: delete the Job and
# apply it again to rerun failed indexes (the shards done finish at once). JOB_COMPLETION_INDEX is 0-based, shards 1-based.
{y}",
            h = head("Indexed Job of the shards"),
            y = crate::format::yaml::to_yaml(&sweep_job),
        ),
        merge_job: format!(
            "{h}# Apply once the shards' Job is complete (the merge runs `dtg-synth sweep status` first).
{y}",
            h = head("Merge Job"),
            y = crate::format::yaml::to_yaml(&merge_job),
        ),
    })
}
