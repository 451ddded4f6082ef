//! `dtg-synth sweep status DIR`: what each shard of a jobs directory (`sweep slurm`,
//! `sweep k8s`) has done, from the files alone (each shard's `sweep.json` and
//! `results.jsonl`), and which tasks to resubmit. Reads only; takes no lock.

use super::jobs::{shard_dir_name, shards_in_script, K8S_SWEEP, SWEEP_SBATCH};
use super::jsonl::read_jsonl;
use super::plan::{Manifest, Shard};
use super::SweepError;
use std::collections::HashSet;
use std::fs;
use std::path::{Path, PathBuf};

/// The state of one shard.
#[derive(Debug, Clone, PartialEq)]
pub enum ShardState {
    /// No output directory, or no manifest in it yet.
    NotStarted,
    /// `done` of `total` specs in results.jsonl.
    Partial {
        done: usize,
        total: usize,
    },
    Done {
        total: usize,
    },
    /// The directory holds something else (another sweep or shard, a damaged file).
    Broken(String),
}

#[derive(Debug, Clone, PartialEq)]
pub struct ShardStatus {
    pub shard: Shard,
    pub dir: PathBuf,
    pub state: ShardState,
}

/// The status of a jobs directory.
#[derive(Debug, Clone, PartialEq)]
pub struct JobsStatus {
    pub dir: PathBuf,
    /// From the first shard's manifest found.
    pub sweep: Option<String>,
    pub specs: Option<usize>,
    pub shards: Vec<ShardStatus>,
}

impl JobsStatus {
    /// Task ids (= shard numbers, 1-based) of the shards not done.
    pub fn resubmit(&self) -> Vec<usize> {
        self.shards
            .iter()
            .filter(|s| !matches!(s.state, ShardState::Done { .. }))
            .map(|s| s.shard.i)
            .collect()
    }
    pub fn complete(&self) -> bool {
        self.resubmit().is_empty()
    }
    /// Specs done in all shards.
    pub fn done(&self) -> usize {
        self.shards
            .iter()
            .map(|s| match s.state {
                ShardState::Done { total } => total,
                ShardState::Partial { done, .. } => done,
                _ => 0,
            })
            .sum()
    }
}

/// Specs of shard `s` in a sweep of `specs` specs (indices `i - 1`, `i - 1 + N`, ...).
pub fn shard_size(s: Shard, specs: usize) -> usize {
    if specs >= s.i {
        (specs - s.i) / s.n + 1
    } else {
        0
    }
}

/// The shard count of a jobs directory: from sweep.sbatch or k8s-sweep.yaml, else from
/// the names of its `shard-i-of-N` folders.
fn shard_count(dir: &Path) -> Result<usize, SweepError> {
    for f in [SWEEP_SBATCH, K8S_SWEEP] {
        if let Ok(text) = fs::read_to_string(dir.join(f)) {
            if let Some(n) = shards_in_script(&text) {
                return n
                    .map_err(|m| SweepError::Output(format!("{}: {m}", dir.join(f).display())));
            }
        }
    }
    let mut ns: Vec<usize> = fs::read_dir(dir)
        .map_err(|e| super::io_err(dir, "cannot read the jobs directory", e))?
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            let (_, n) = name.strip_prefix("shard-")?.split_once("-of-")?;
            n.parse().ok()
        })
        .filter(|n| (1..=crate::spec::sweep::MAX_SWEEP_SPECS).contains(n))
        .collect();
    ns.sort_unstable();
    ns.dedup();
    match ns.as_slice() {
        [n] => Ok(*n),
        [] => Err(SweepError::Output(format!(
            "{}: no {SWEEP_SBATCH}, {K8S_SWEEP} or shard-i-of-N folder: not the jobs directory \
             of a sharded sweep (see `dtg-synth sweep slurm`)",
            dir.display()
        ))),
        _ => Err(SweepError::Output(format!(
            "{}: shard folders of several shard counts ({}) and no {SWEEP_SBATCH} or \
             {K8S_SWEEP} to say which is meant",
            dir.display(),
            ns.iter()
                .map(|n| n.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ))),
    }
}

/// Read one shard's folder: its manifest (None: not started) and its distinct ids.
fn read_shard(d: &Path, s: Shard) -> Result<Option<(Manifest, usize)>, String> {
    let mp = d.join("sweep.json");
    let text = match fs::read_to_string(&mp) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(format!("{}: cannot read: {e}", mp.display())),
    };
    let m: Manifest = serde_json::from_str(&text)
        .map_err(|e| format!("{}: not a sweep manifest: {e}", mp.display()))?;
    if m.shard.as_deref() != Some(s.label().as_str()) {
        return Err(format!(
            "{}: holds {} instead of shard {}",
            mp.display(),
            m.shard
                .map(|x| format!("shard {x}"))
                .unwrap_or_else(|| "a whole sweep".into()),
            s.label()
        ));
    }
    let r = read_jsonl(&d.join("results.jsonl"), "result").map_err(|e| e.to_string())?;
    let ids: HashSet<&str> = r.lines.iter().map(|(id, _, _)| id.as_str()).collect();
    Ok(Some((m, ids.len())))
}

/// The status of every shard of the jobs directory `dir`.
pub fn status(dir: &Path) -> Result<JobsStatus, SweepError> {
    let n = shard_count(dir)?;
    let mut read = Vec::with_capacity(n);
    for i in 1..=n {
        let s = Shard { i, n };
        let d = dir.join(shard_dir_name(i, n));
        read.push((s, d.clone(), read_shard(&d, s)));
    }
    let first = read.iter().find_map(|(_, _, r)| match r {
        Ok(Some((m, _))) => Some(m.clone()),
        _ => None,
    });
    let shards = read
        .into_iter()
        .map(|(shard, dir, r)| {
            let state = match (r, &first) {
                (Err(m), _) => ShardState::Broken(m),
                (Ok(None), _) => ShardState::NotStarted,
                (Ok(Some((m, _))), Some(f)) if m.sweep_hash != f.sweep_hash => {
                    ShardState::Broken(format!(
                        "{}: holds sweep `{}`, another sweep than the other shards' (`{}`)",
                        dir.display(),
                        m.sweep,
                        f.sweep
                    ))
                }
                (Ok(Some((m, done))), _) => {
                    let total = shard_size(shard, m.specs);
                    if done >= total {
                        ShardState::Done { total }
                    } else {
                        ShardState::Partial { done, total }
                    }
                }
            };
            ShardStatus { shard, dir, state }
        })
        .collect();
    Ok(JobsStatus {
        dir: dir.to_path_buf(),
        sweep: first.as_ref().map(|m| m.sweep.clone()),
        specs: first.as_ref().map(|m| m.specs),
        shards,
    })
}
