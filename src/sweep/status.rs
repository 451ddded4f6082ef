//! `dtg-synth sweep status DIR`: what each shard of a jobs directory (`sweep slurm`,
//! `sweep k8s`) has done, from the files alone (each shard's `sweep.json` and
//! `results.jsonl`), and which tasks to resubmit. Reads only; takes no lock.

use super::jobs::{shard_dir_name, shards_in_script, K8S_SWEEP, SHARDS_JSON, SWEEP_SBATCH};
use super::jsonl::scan_jsonl;
use super::plan::{Manifest, Shard};
use super::progress::{Progress, PROGRESS_JSON, STALE_AFTER_S};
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
    Broken(BrokenShard),
}

/// What is wrong with a shard's folder (`path`: the file or folder at fault).
#[derive(Debug, Clone, PartialEq)]
pub enum BrokenShard {
    /// Its `sweep.json` cannot be read (`error`: the system's reason).
    Unreadable { path: PathBuf, error: String },
    /// Its `sweep.json` is not a sweep manifest (`error`: the parser's reason).
    NotManifest { path: PathBuf, error: String },
    /// Its manifest names another shard (`holds`), or none: a whole sweep.
    WrongShard {
        path: PathBuf,
        holds: Option<String>,
        shard: Shard,
    },
    /// Its results cannot be read (the reader's message, naming the file).
    Results(String),
    /// It holds another sweep than the other shards.
    OtherSweep {
        path: PathBuf,
        sweep: String,
        others: String,
    },
    /// Its manifest holds no number of specs.
    NoShardSpecs { path: PathBuf },
}

impl std::fmt::Display for BrokenShard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BrokenShard::Unreadable { path, error } => {
                write!(f, "{}: cannot read: {error}", path.display())
            }
            BrokenShard::NotManifest { path, error } => {
                write!(f, "{}: not a sweep manifest: {error}", path.display())
            }
            BrokenShard::WrongShard { path, holds, shard } => write!(
                f,
                "{}: holds {} instead of shard {}",
                path.display(),
                holds
                    .as_ref()
                    .map(|x| format!("shard {x}"))
                    .unwrap_or_else(|| "a whole sweep".into()),
                shard.label()
            ),
            BrokenShard::Results(m) => f.write_str(m),
            BrokenShard::OtherSweep {
                path,
                sweep,
                others,
            } => write!(
                f,
                "{}: holds sweep `{sweep}`, another sweep than the other shards' (`{others}`)",
                path.display()
            ),
            BrokenShard::NoShardSpecs { path } => write!(
                f,
                "{}: a shard folder without its number of specs in sweep.json (written by \
                 another version, with another assignment of specs to shards): run the shard \
                 into a new folder",
                path.display()
            ),
        }
    }
}

impl std::error::Error for BrokenShard {}

#[derive(Debug, Clone, PartialEq)]
pub struct ShardStatus {
    pub shard: Shard,
    pub dir: PathBuf,
    pub state: ShardState,
    /// Its number of specs, where known (its manifest, or the jobs directory's
    /// `shards.json` for a shard not started).
    pub specs: Option<usize>,
    /// Running now (its `progress.json` updated within [`STALE_AFTER_S`]): specs/s of its
    /// run and the estimated time left, s.
    pub rate: Option<(f64, f64)>,
    /// Peak resident memory of its last run, kB (its `progress.json`), where known.
    pub peak_rss_kb: Option<u64>,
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
    /// Specs per second of the shards running now (None: none is).
    pub fn rate(&self) -> Option<f64> {
        let r: Vec<f64> = self
            .shards
            .iter()
            .filter_map(|s| s.rate.map(|r| r.0))
            .collect();
        (!r.is_empty()).then(|| r.iter().sum())
    }
    /// Estimated time left of the whole jobs directory, s: the longest of the shards' times
    /// left, a running shard's from its own rate, a shard not running (not started,
    /// stopped or pending) from its specs left at the mean rate of the running shards
    /// (each shard assumed to get a task slot of its own). None without a running shard or
    /// with a shard of unknown size.
    pub fn eta_s(&self) -> Option<f64> {
        let running: Vec<f64> = self
            .shards
            .iter()
            .filter_map(|s| s.rate.map(|r| r.0))
            .collect();
        if running.is_empty() {
            return None;
        }
        let mean = running.iter().sum::<f64>() / running.len() as f64;
        let mut worst: f64 = 0.0;
        for s in &self.shards {
            let left = match (&s.state, s.rate) {
                (ShardState::Done { .. }, _) => 0.0,
                (_, Some((_, eta))) => eta,
                (ShardState::Partial { done, total }, None) => {
                    total.saturating_sub(*done) as f64 / mean.max(1e-9)
                }
                (_, None) => s.specs? as f64 / mean.max(1e-9),
            };
            worst = worst.max(left);
        }
        Some(worst)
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

/// The number of specs of each shard from the jobs directory's `shards.json` (written by
/// `sweep slurm` / `sweep k8s`), if it is there and has `n` of them.
fn shard_sizes(dir: &Path, n: usize) -> Option<Vec<usize>> {
    let text = fs::read_to_string(dir.join(SHARDS_JSON)).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    let sizes: Vec<usize> = v
        .get("shards")?
        .as_array()?
        .iter()
        .map(|s| s.get("specs").and_then(|x| x.as_u64()).map(|x| x as usize))
        .collect::<Option<_>>()?;
    (sizes.len() == n).then_some(sizes)
}

/// The shard count of a jobs directory: from sweep.sbatch or k8s-sweep.yaml, else from
/// the names of its `shard-i-of-N` folders.
fn shard_count(dir: &Path) -> Result<usize, SweepError> {
    for f in [SWEEP_SBATCH, K8S_SWEEP] {
        if let Ok(text) = fs::read_to_string(dir.join(f)) {
            if let Some(n) = shards_in_script(&text) {
                return n
                    .map_err(|e| SweepError::Output(format!("{}: {e}", dir.join(f).display())));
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
fn read_shard(d: &Path, s: Shard) -> Result<Option<(Manifest, usize)>, BrokenShard> {
    let mp = d.join("sweep.json");
    let text = match fs::read_to_string(&mp) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => {
            return Err(BrokenShard::Unreadable {
                path: mp,
                error: e.to_string(),
            })
        }
    };
    let m: Manifest = match serde_json::from_str(&text) {
        Ok(m) => m,
        Err(e) => {
            return Err(BrokenShard::NotManifest {
                path: mp,
                error: e.to_string(),
            })
        }
    };
    if m.shard.as_deref() != Some(s.label().as_str()) {
        return Err(BrokenShard::WrongShard {
            path: mp,
            holds: m.shard,
            shard: s,
        });
    }
    let mut ids: HashSet<String> = HashSet::new();
    scan_jsonl(&d.join("results.jsonl"), "result", |l| {
        ids.insert(l.id.to_string());
        Ok(())
    })
    .map_err(|e| BrokenShard::Results(e.to_string()))?;
    Ok(Some((m, ids.len())))
}

/// The status of every shard of the jobs directory `dir`.
pub fn status(dir: &Path) -> Result<JobsStatus, SweepError> {
    let n = shard_count(dir)?;
    let sizes = shard_sizes(dir, n);
    let now = super::progress::unix_now_s();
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
                    ShardState::Broken(BrokenShard::OtherSweep {
                        path: dir.clone(),
                        sweep: m.sweep,
                        others: f.sweep.clone(),
                    })
                }
                (Ok(Some((m, done))), _) => match m.shard_specs {
                    Some(total) if done >= total => ShardState::Done { total },
                    Some(total) => ShardState::Partial { done, total },
                    None => ShardState::Broken(BrokenShard::NoShardSpecs { path: dir.clone() }),
                },
            };
            let specs = match &state {
                ShardState::Done { total } | ShardState::Partial { total, .. } => Some(*total),
                _ => sizes.as_ref().map(|v| v[shard.i - 1]),
            };
            let progress = match state {
                ShardState::Partial { .. } | ShardState::Done { .. } => {
                    Progress::read(&dir.join(PROGRESS_JSON))
                }
                _ => None,
            };
            let rate = match state {
                ShardState::Partial { .. } => progress
                    .as_ref()
                    .filter(|p| p.running && now - p.updated_unix_s <= STALE_AFTER_S)
                    .map(|p| (p.specs_per_s, p.eta_s)),
                _ => None,
            };
            let peak_rss_kb = progress.and_then(|p| p.peak_rss_kb);
            ShardStatus {
                shard,
                dir,
                state,
                specs,
                rate,
                peak_rss_kb,
            }
        })
        .collect();
    Ok(JobsStatus {
        dir: dir.to_path_buf(),
        sweep: first.as_ref().map(|m| m.sweep.clone()),
        specs: first.as_ref().map(|m| m.specs),
        shards,
    })
}
