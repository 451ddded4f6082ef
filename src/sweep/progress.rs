//! `progress.json` of a running sweep (or shard): how far it is, its rate and its time
//! left, rewritten (atomically) every [`PROGRESS_EVERY`] while it runs and once at its end,
//! so that `dtg-synth sweep status` can tell the rate of each shard of a jobs directory
//! from the files alone. Not a result: nothing else reads it.

use super::run::Tally;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, Instant};

pub const PROGRESS_JSON: &str = "progress.json";
/// Interval of the rewrites of `progress.json`.
pub const PROGRESS_EVERY: Duration = Duration::from_secs(2);
/// A `progress.json` not rewritten for this long belongs to a run that is gone (killed,
/// or its node lost): its shard is not counted as running.
pub const STALE_AFTER_S: f64 = 60.0;

/// The content of `progress.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Progress {
    /// Specs of the run (the shard's, or all).
    pub specs: usize,
    /// Done, those found done at its start included.
    pub done: usize,
    /// Specs per second of this run so far.
    pub specs_per_s: f64,
    /// Estimated time left at that rate, s.
    pub eta_s: f64,
    /// When it was written, s since the Unix epoch.
    pub updated_unix_s: f64,
    /// False once the run has ended (finished or stopped).
    pub running: bool,
    /// Peak resident memory of the process so far, kB (`VmHWM`), where known: what a
    /// task's memory limit (`--mem`) must allow.
    #[serde(default)]
    pub peak_rss_kb: Option<u64>,
}

impl Progress {
    pub fn of(t: &Tally, running: bool) -> Progress {
        let rate = t.rate();
        Progress {
            specs: t.specs,
            done: t.done + t.resumed,
            specs_per_s: rate,
            eta_s: t.eta_s(),
            updated_unix_s: unix_now_s(),
            running,
            peak_rss_kb: peak_rss_kb(),
        }
    }
    /// None if absent or not a progress file.
    pub fn read(path: &Path) -> Option<Progress> {
        serde_json::from_str(&std::fs::read_to_string(path).ok()?).ok()
    }
}

/// Peak resident memory of this process, kB: `VmHWM` of `/proc/self/status` (Linux;
/// None elsewhere).
pub fn peak_rss_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Seconds since the Unix epoch.
pub fn unix_now_s() -> f64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64())
}

/// The writer of a run's `progress.json`: at most one write per [`PROGRESS_EVERY`], never
/// waiting for another thread's (a busy writer skips).
pub(super) struct ProgressFile {
    path: PathBuf,
    last: Mutex<Option<Instant>>,
}

impl ProgressFile {
    pub(super) fn new(out: &Path) -> ProgressFile {
        ProgressFile {
            path: out.join(PROGRESS_JSON),
            last: Mutex::new(None),
        }
    }
    /// Write if [`PROGRESS_EVERY`] has passed since the last write (or `force`).
    pub(super) fn update(&self, t: &Tally, running: bool, force: bool) {
        let Ok(mut last) = (if force {
            Ok(self.last.lock().unwrap_or_else(|p| p.into_inner()))
        } else {
            self.last.try_lock().map_err(|_| ())
        }) else {
            return;
        };
        if !force && last.is_some_and(|l| l.elapsed() < PROGRESS_EVERY) {
            return;
        }
        *last = Some(Instant::now());
        if let Ok(mut s) = serde_json::to_string_pretty(&Progress::of(t, running)) {
            s.push('\n');
            // Best effort: a status file that cannot be written does not stop the sweep.
            let _ = crate::util::io::write_atomic(&self.path, s.as_bytes());
        }
    }
}
