//! The appending writer of `results.jsonl` and `timings.jsonl` (one `write` per line,
//! fsync'd every [`SYNC_EVERY_LINES`] lines or [`SYNC_EVERY`]), the tallies of a run, and
//! the process-wide stop flag the workers poll.
//!
//! Signals: the library installs no handler and prints nothing. The binary installs the
//! SIGINT/SIGTERM/SIGHUP handler (on [`super::ProgressEvent::Armed`]); the handler calls
//! [`request_stop`], which makes the workers stop taking specs; a spec still in flight
//! [`CANCEL_AFTER`] later is cancelled (not written: it runs again on resume).

use super::{io_err, SweepError, SYNC_EVERY, SYNC_EVERY_LINES};
use std::fs::File;
use std::io::Write;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

static STOP: AtomicBool = AtomicBool::new(false);
/// When the stop was requested: ms since [`epoch`].
static STOP_AT_MS: AtomicU64 = AtomicU64::new(0);

/// After a stop request, the specs in flight have this long to finish (and be written);
/// then they are cancelled, and run again on resume.
pub const CANCEL_AFTER: Duration = Duration::from_secs(2);

fn epoch() -> Instant {
    static E: OnceLock<Instant> = OnceLock::new();
    *E.get_or_init(Instant::now)
}

/// Ask a running sweep (in this process) to stop taking specs, as a signal does: the specs
/// in flight that finish within [`CANCEL_AFTER`] are written, the others cancelled; then
/// the summaries.
pub fn request_stop() {
    // The time first, then the flag: a worker that sees the flag sees the time.
    if !STOP.load(Ordering::SeqCst) {
        STOP_AT_MS.store(epoch().elapsed().as_millis() as u64, Ordering::SeqCst);
        STOP.store(true, Ordering::SeqCst);
    }
}

/// Whether a spec in flight is to be cancelled: a stop was requested [`CANCEL_AFTER`] ago.
pub(super) fn cancel_requested() -> bool {
    stop_requested()
        && epoch().elapsed().as_millis() as u64
            >= STOP_AT_MS.load(Ordering::SeqCst) + CANCEL_AFTER.as_millis() as u64
}

/// Whether a stop was requested since the run started.
pub fn stop_requested() -> bool {
    STOP.load(Ordering::SeqCst)
}

/// Clear the stop flag (at the start of a run).
pub(super) fn clear_stop() {
    STOP.store(false, Ordering::SeqCst);
}

/// The appending writer of results.jsonl and timings.jsonl.
pub(super) struct Sink {
    pub(super) results: File,
    pub(super) timings: File,
    pub(super) results_path: PathBuf,
    pub(super) unsynced: usize,
    pub(super) last_sync: Instant,
    pub(super) error: Option<SweepError>,
}

impl Sink {
    /// One result: one `write` of a complete line, then its timing line.
    pub(super) fn put(&mut self, line: &str, timing: &str) {
        if self.error.is_some() {
            return;
        }
        let r = self
            .results
            .write_all(line.as_bytes())
            .and_then(|_| self.results.flush())
            .and_then(|_| self.timings.write_all(timing.as_bytes()));
        if let Err(e) = r {
            self.error = Some(io_err(&self.results_path, "cannot append", e));
            request_stop();
            return;
        }
        self.unsynced += 1;
        if self.unsynced >= SYNC_EVERY_LINES || self.last_sync.elapsed() >= SYNC_EVERY {
            self.sync();
        }
    }
    pub(super) fn sync(&mut self) {
        let _ = self.results.sync_data();
        let _ = self.timings.sync_data();
        self.unsynced = 0;
        self.last_sync = Instant::now();
    }
}

/// Specs finished by this run, by status (shared by the workers).
#[derive(Default)]
pub(super) struct Counts {
    pub(super) done: AtomicUsize,
    pub(super) met: AtomicUsize,
    pub(super) infeasible: AtomicUsize,
    pub(super) errors: AtomicUsize,
}

impl Counts {
    pub(super) fn add(&self, status: &str) {
        match status {
            "met" => &self.met,
            "infeasible" => &self.infeasible,
            _ => &self.errors,
        }
        .fetch_add(1, Ordering::Relaxed);
        self.done.fetch_add(1, Ordering::Relaxed);
    }
    pub(super) fn get(&self) -> (usize, usize, usize, usize) {
        (
            self.done.load(Ordering::Relaxed),
            self.met.load(Ordering::Relaxed),
            self.infeasible.load(Ordering::Relaxed),
            self.errors.load(Ordering::Relaxed),
        )
    }
}
