//! Design-space sweeps: `dtg-synth sweep SWEEP.yaml` and `dtg-synth sweep merge`.
//!
//! A sweep file (parsed by `crate::format::yaml::parse_sweep`) expands to a list of specs, the
//! product of its axes in a fixed order: gyro, then the requirement keys in the order
//! `bandwidth_hz, gain_margin_db, phase_margin_deg, cross_error_pct, cross_error_at_hz,
//! cross_error_band_hz, peak_db, overshoot_pct`, then the robustness keys (as
//! `spec::requirement_keys`), then `search` K, T1, T2, `objective`,
//! `compensator`, `tolerances` (the last varies fastest). Spec number `index` (0-based, in
//! that order) has the id `{index:06}-{hash}`, `hash` 8 hex digits of a 64-bit FNV-1a hash
//! of the spec's canonical JSON (`inputs` in the result line): the same file gives the same
//! ids on every run and machine, and an edited file cannot be mistaken for the old one.
//!
//! Specs whose loop search is the same (`synthesis::search_key`: with a compensator, specs
//! that differ only in the cross-error limit, which the loop is not held to) share one
//! search (`synthesis::SharedSearches`), each finished on its own: their lines are what
//! each gives alone, byte for byte; only their `wall_ms` in `timings.jsonl` is shorter.
//!
//! Output directory:
//! - `sweep.json`: the manifest (sweep name, hash of all ids, number of specs, shard, the
//!   axes and the feasibility-map layout). A resumed run or a merge checks it.
//! - `results.jsonl`: one line per spec (id, inputs, status, loop, key metrics), appended
//!   with one `write` per line as each spec finishes, fsync'd every [`SYNC_EVERY_LINES`]
//!   lines or [`SYNC_EVERY`]; when a run ends it is rewritten (atomically) sorted by id.
//!   No wall time in it: it is byte-identical between runs, shardings and resumptions.
//! - `timings.jsonl`: `{id, wall_ms, thread}` per spec (not deterministic, kept apart).
//! - `summary.csv`, `summary.md`, `<gyro>-feasibility.svg`, `<gyro>-pareto.svg`: written
//!   at the end of every run (also an interrupted one) from `results.jsonl` alone, the
//!   figures and sections only for the gyros (and compensator options) with results in the
//!   directory; `<gyro>` is the gyro's slug, or the slug and a hash of its label where
//!   slugs collide or are long (`names`: distinct names of at most 80 bytes).
//!
//! Resumption: on start, `results.jsonl` is read; a torn last line (bytes after the last
//! newline: a run killed in the middle of a write, or a crash before the data reached the
//! disk) is cut off, and every id present is skipped. Any complete line that is not a
//! result line of this sweep stops the run (exit 1), the file untouched. `.sweep.lock`,
//! `results.jsonl` and `timings.jsonl` must be regular files: a symbolic link (or anything
//! else) there is refused, never followed. Ctrl-C (SIGINT), SIGTERM and SIGHUP stop the
//! taking of new specs; the specs in flight that finish within [`CANCEL_AFTER`] are
//! written, the others are cancelled (not written: they run again on resume); the summary
//! is written, and the run exits with status 130. A second signal exits at once (the lines
//! written so far stay valid).
//!
//! A merge takes the lock of its output directory, refuses one holding another sweep's (or
//! a shard's) manifest or named among its inputs, and checks every result line against the
//! sweep: its id is that of its index and inputs, one line per index, and, when every spec
//! is present, the ids hash to the manifest's `sweep_hash`.

mod explorer;
mod figures;
mod groups;
pub mod jobs;
mod jsonl;
mod maps;
mod merge;
mod names;
mod plan;
mod progress;
mod record;
mod run;
mod sink;
mod status;
mod status_text;
mod summary;

pub use crate::spec::sweep::{
    PointSource, SweepDef, SweepPlan, SweepPoint, MAX_RANGE_STEPS, MAX_SWEEP_SPECS,
};
pub use groups::{COMPENSATED_SEARCH_COST, FINISH_COST, LOOP_SEARCH_COST, TOLERANCE_FINISH_COST};
pub use merge::{merge, MergeReport};
pub use names::{figure_stems, MAX_FIGURE_STEM};
pub use plan::{
    default_out, fnv1a64, inputs_json, items, manifest, plan_items, shard_layout, Item, Manifest,
    Shard, ShardLayout, ShardParseError,
};
pub use progress::{peak_rss_kb, Progress, PROGRESS_JSON, STALE_AFTER_S};
pub use record::{result_record, run_item, run_item_cancellable, run_item_shared};
pub use run::{output_files, run, ProgressEvent, RunOptions, RunReport, RunStart, Tally};
pub use sink::{request_stop, stop_requested, CANCEL_AFTER};
pub use status::{status, BrokenShard, JobsStatus, ShardState, ShardStatus};
pub use status_text::status_text;
pub use summary::slug;

use crate::spec::InputError;
use std::path::Path;
use std::time::Duration;

/// `results.jsonl` is fsync'd after this many lines ...
pub const SYNC_EVERY_LINES: usize = 64;
/// ... or this long after the last fsync, whichever comes first.
pub const SYNC_EVERY: Duration = Duration::from_secs(5);
/// Interval of the plain progress lines (when stderr is not a terminal).
pub const PLAIN_PROGRESS_EVERY: Duration = Duration::from_secs(10);
/// Version of the output format (sweep.json, results.jsonl).
pub const FORMAT: u32 = 1;

/// Most worker threads a sweep starts per core ...
pub const MAX_JOBS_PER_CORE: usize = 4;
/// ... and in all: a larger `--jobs` is capped at [`max_jobs`].
pub const MAX_JOBS: usize = 256;

/// The most worker threads worth starting here: [`MAX_JOBS_PER_CORE`] per core (as
/// `std::thread::available_parallelism` counts them), at most [`MAX_JOBS`].
pub fn max_jobs() -> usize {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    cores.saturating_mul(MAX_JOBS_PER_CORE).clamp(1, MAX_JOBS)
}

/// Exit status of a sweep stopped by a signal (128 + SIGINT).
pub const EXIT_INTERRUPTED: u8 = 130;

/// Why a sweep could not run: a bad input file, or a problem with the output directory.
#[derive(Debug)]
pub enum SweepError {
    Input(InputError),
    /// Message naming the path.
    Output(String),
}

impl std::fmt::Display for SweepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SweepError::Input(e) => write!(f, "{e}"),
            SweepError::Output(m) => write!(f, "{m}"),
        }
    }
}

impl std::error::Error for SweepError {}

fn io_err(path: &Path, what: &str, e: std::io::Error) -> SweepError {
    SweepError::Output(format!("{}: {what}: {e}", path.display()))
}
