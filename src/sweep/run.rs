//! Running (or resuming) a sweep into a directory: the lock, the manifest check, the
//! resumption from `results.jsonl`, the worker pool and the appending writer.

use super::jsonl::{
    dedup_sorted, dedup_sorted_lenient, open_append, read_jsonl, truncate, write_json, write_lines,
};
use super::plan::{items, manifest, Item, Manifest, Shard};
use super::record::run_item;
use super::summary::write_summaries;
use super::{io_err, SweepError, PLAIN_PROGRESS_EVERY, SYNC_EVERY, SYNC_EVERY_LINES};
use crate::spec::sweep::SweepDef;
use rayon::prelude::*;
use serde_json::json;
use std::collections::{HashMap, HashSet};
use std::fs::{self, File};
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

/// How the run reports progress.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Progress {
    /// A progress bar if stderr is a terminal, plain periodic lines otherwise.
    Auto,
    Plain,
    Quiet,
}

#[derive(Debug, Clone)]
pub struct RunOptions {
    pub out: PathBuf,
    pub shard: Option<Shard>,
    /// Worker threads (None: one per core).
    pub jobs: Option<usize>,
    pub progress: Progress,
}

/// What a run did.
#[derive(Debug, Clone, PartialEq)]
pub struct RunReport {
    /// Specs of this run (the shard's, or all).
    pub specs: usize,
    /// Found done in results.jsonl at start.
    pub resumed: usize,
    /// Synthesized by this run.
    pub ran: usize,
    pub met: usize,
    pub infeasible: usize,
    pub errors: usize,
    /// Stopped by a signal before every spec was done.
    pub interrupted: bool,
    /// A torn last line was cut off results.jsonl at start.
    pub truncated: bool,
    pub wall_s: f64,
    pub threads: usize,
    pub files: Vec<PathBuf>,
}

impl RunReport {
    pub fn complete(&self) -> bool {
        !self.interrupted && self.resumed + self.ran == self.specs
    }
    /// Syntheses per second of this run.
    pub fn rate(&self) -> f64 {
        if self.wall_s > 0.0 {
            self.ran as f64 / self.wall_s
        } else {
            0.0
        }
    }
}

static STOP: AtomicBool = AtomicBool::new(false);
static SIGNALS: AtomicUsize = AtomicUsize::new(0);
static HANDLER: std::sync::Once = std::sync::Once::new();

/// Install the SIGINT/SIGTERM/SIGHUP handler (once per process): the first signal asks the
/// sweep to stop taking specs, the second exits at once with status 130.
fn install_signal_handler() {
    HANDLER.call_once(|| {
        let _ = ctrlc::set_handler(|| {
            if SIGNALS.fetch_add(1, Ordering::SeqCst) == 0 {
                STOP.store(true, Ordering::SeqCst);
                eprintln!(
                    "\nsweep: interrupted; finishing the specs in flight (signal again to quit \
                     at once; the sweep resumes where it stopped)"
                );
            } else {
                std::process::exit(super::EXIT_INTERRUPTED as i32);
            }
        });
    });
}

/// Ask a running sweep (in this process) to stop as a signal would.
pub fn request_stop() {
    STOP.store(true, Ordering::SeqCst);
}

/// The appending writer of results.jsonl and timings.jsonl.
struct Sink {
    results: File,
    timings: File,
    results_path: PathBuf,
    unsynced: usize,
    last_sync: Instant,
    error: Option<SweepError>,
}

impl Sink {
    /// One result: one `write` of a complete line, then its timing line.
    fn put(&mut self, line: &str, timing: &str) {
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
            STOP.store(true, Ordering::SeqCst);
            return;
        }
        self.unsynced += 1;
        if self.unsynced >= SYNC_EVERY_LINES || self.last_sync.elapsed() >= SYNC_EVERY {
            self.sync();
        }
    }
    fn sync(&mut self) {
        let _ = self.results.sync_data();
        let _ = self.timings.sync_data();
        self.unsynced = 0;
        self.last_sync = Instant::now();
    }
}

/// Counters for the progress display.
#[derive(Default)]
struct Counts {
    done: AtomicUsize,
    met: AtomicUsize,
    infeasible: AtomicUsize,
    errors: AtomicUsize,
}

impl Counts {
    fn add(&self, status: &str) {
        match status {
            "met" => &self.met,
            "infeasible" => &self.infeasible,
            _ => &self.errors,
        }
        .fetch_add(1, Ordering::Relaxed);
        self.done.fetch_add(1, Ordering::Relaxed);
    }
    fn text(&self) -> String {
        let e = self.errors.load(Ordering::Relaxed);
        format!(
            "{} met, {} infeasible{}",
            self.met.load(Ordering::Relaxed),
            self.infeasible.load(Ordering::Relaxed),
            if e > 0 {
                format!(", {e} errors")
            } else {
                String::new()
            }
        )
    }
}

/// Run (or resume) a sweep into `opts.out`.
pub fn run(def: &SweepDef, opts: &RunOptions) -> Result<RunReport, SweepError> {
    let all = items(def);
    let man = manifest(def, &all, opts.shard);
    let mine: Vec<&Item> = all
        .iter()
        .filter(|it| opts.shard.is_none_or(|s| s.contains(it.index)))
        .collect();
    let out = &opts.out;
    fs::create_dir_all(out).map_err(|e| io_err(out, "cannot create the output directory", e))?;

    // One run per directory at a time (the lock goes with the process, even on SIGKILL).
    let lock_path = out.join(".sweep.lock");
    let lock = File::create(&lock_path).map_err(|e| io_err(&lock_path, "cannot create", e))?;
    if lock.try_lock().is_err() {
        return Err(SweepError::Output(format!(
            "{}: another sweep is running in this directory",
            out.display()
        )));
    }
    // Temporary files of an atomic write a SIGKILL interrupted.
    if let Ok(rd) = fs::read_dir(out) {
        for e in rd.flatten() {
            let n = e.file_name().to_string_lossy().into_owned();
            if n.starts_with('.') && n.contains(".tmp.") {
                let _ = fs::remove_file(e.path());
            }
        }
    }

    // The manifest: a resumed run must be the same sweep (and shard).
    let man_path = out.join("sweep.json");
    match fs::read_to_string(&man_path) {
        Ok(text) => {
            let old: Manifest = serde_json::from_str(&text).map_err(|e| {
                SweepError::Output(format!("{}: not a sweep manifest: {e}", man_path.display()))
            })?;
            if old.sweep_hash != man.sweep_hash || old.shard != man.shard {
                return Err(SweepError::Output(format!(
                    "{} holds the results of another sweep (`{}`, {} specs{}); this one is `{}`, \
                     {} specs{}. Use another --out directory, or remove that one to start over",
                    out.display(),
                    old.sweep,
                    old.specs,
                    old.shard
                        .map(|s| format!(", shard {s}"))
                        .unwrap_or_default(),
                    man.sweep,
                    man.specs,
                    man.shard
                        .as_ref()
                        .map(|s| format!(", shard {s}"))
                        .unwrap_or_default(),
                )));
            }
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            write_json(&man_path, &man)?;
        }
        Err(e) => return Err(io_err(&man_path, "cannot read", e)),
    }

    // Resume: what is done already.
    let results_path = out.join("results.jsonl");
    let timings_path = out.join("timings.jsonl");
    let existing = read_jsonl(&results_path, true)?;
    let mut truncated = false;
    if let Some(len) = existing.torn_at {
        truncate(&results_path, len)?;
        truncated = true;
    }
    let timings = read_jsonl(&timings_path, false)?;
    if let Some(len) = timings.torn_at {
        truncate(&timings_path, len)?;
    }
    let wanted: HashMap<&str, usize> = mine.iter().map(|it| (it.id.as_str(), it.index)).collect();
    let mut done: HashSet<String> = HashSet::new();
    for (n, (id, _, _)) in existing.lines.iter().enumerate() {
        if !wanted.contains_key(id.as_str()) {
            return Err(SweepError::Output(format!(
                "{}:{}: id {id} is not a spec of this sweep{}: the directory holds another \
                 sweep's results (use another --out directory)",
                results_path.display(),
                n + 1,
                man.shard
                    .as_ref()
                    .map(|s| format!(" (shard {s})"))
                    .unwrap_or_default()
            )));
        }
        done.insert(id.clone());
    }
    let pending: Vec<&Item> = mine
        .iter()
        .copied()
        .filter(|it| !done.contains(&it.id))
        .collect();
    let resumed = done.len();

    let sink = Mutex::new(Sink {
        results: open_append(&results_path)?,
        timings: open_append(&timings_path)?,
        results_path: results_path.clone(),
        unsynced: 0,
        last_sync: Instant::now(),
        error: None,
    });
    STOP.store(false, Ordering::SeqCst);
    SIGNALS.store(0, Ordering::SeqCst);
    install_signal_handler();

    let mut builder = rayon::ThreadPoolBuilder::new();
    if let Some(j) = opts.jobs {
        builder = builder.num_threads(j.max(1));
    }
    let pool = builder
        .build()
        .map_err(|e| SweepError::Output(format!("cannot start worker threads: {e}")))?;
    let threads = pool.current_num_threads();

    let counts = Counts::default();
    let mode = match opts.progress {
        Progress::Auto if std::io::stderr().is_terminal() => Progress::Auto,
        Progress::Auto => Progress::Plain,
        p => p,
    };
    eprintln!(
        "sweep {}: {} specs{}, {} done already, {} to run on {} threads -> {}",
        def.name,
        mine.len(),
        man.shard
            .as_ref()
            .map(|s| format!(" (shard {s} of {} in all)", all.len()))
            .unwrap_or_default(),
        resumed,
        pending.len(),
        threads,
        out.display()
    );
    if truncated {
        eprintln!("sweep: cut a torn last line off {}", results_path.display());
    }
    let bar = (mode == Progress::Auto).then(|| {
        let pb = indicatif::ProgressBar::new(pending.len() as u64);
        pb.set_style(
            indicatif::ProgressStyle::with_template(
                "{elapsed_precise} [{bar:25}] {pos}/{len} eta {eta} {msg}",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
            .progress_chars("=> "),
        );
        pb
    });
    let last_line = Mutex::new(Instant::now());
    let t_run = Instant::now();

    // Quiet panics inside syntheses: they become `error` lines.
    let prev_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    pool.install(|| {
        pending.par_iter().with_max_len(1).for_each(|it| {
            if STOP.load(Ordering::SeqCst) {
                return;
            }
            let t = Instant::now();
            let rec = run_item(it);
            let ms = t.elapsed().as_secs_f64() * 1e3;
            let status = rec
                .get("status")
                .and_then(|s| s.as_str())
                .unwrap_or("error")
                .to_string();
            let mut line = serde_json::to_string(&rec).unwrap_or_default();
            line.push('\n');
            let timing = format!(
                "{}\n",
                json!({"id": it.id, "wall_ms": (ms * 1000.0).round() / 1000.0,
                       "thread": rayon::current_thread_index()})
            );
            if let Ok(mut s) = sink.lock() {
                s.put(&line, &timing);
            }
            counts.add(&status);
            if let Some(pb) = &bar {
                pb.inc(1);
                pb.set_message(counts.text());
            } else if mode == Progress::Plain {
                let mut last = last_line.lock().unwrap_or_else(|p| p.into_inner());
                if last.elapsed() >= PLAIN_PROGRESS_EVERY {
                    *last = Instant::now();
                    let d = counts.done.load(Ordering::Relaxed);
                    let rate = d as f64 / t_run.elapsed().as_secs_f64().max(1e-9);
                    let left = pending.len().saturating_sub(d);
                    eprintln!(
                        "sweep: {}/{} ({:.0} %), {}, {:.1} specs/s, eta {:.0} s",
                        d + resumed,
                        mine.len(),
                        100.0 * (d + resumed) as f64 / mine.len().max(1) as f64,
                        counts.text(),
                        rate,
                        left as f64 / rate.max(1e-9)
                    );
                }
            }
        });
    });
    std::panic::set_hook(prev_hook);
    if let Some(pb) = &bar {
        pb.finish_and_clear();
    }
    let wall_run = t_run.elapsed().as_secs_f64();
    let mut sink = sink.into_inner().unwrap_or_else(|p| p.into_inner());
    sink.sync();
    if let Some(e) = sink.error.take() {
        return Err(e);
    }
    drop(sink);

    // Final form: sorted by id, rewritten atomically; then the summaries.
    let files = finish(out, &man)?;
    let ran = counts.done.load(Ordering::Relaxed);
    let interrupted = resumed + ran < mine.len();
    drop(lock);
    Ok(RunReport {
        specs: mine.len(),
        resumed,
        ran,
        met: counts.met.load(Ordering::Relaxed),
        infeasible: counts.infeasible.load(Ordering::Relaxed),
        errors: counts.errors.load(Ordering::Relaxed),
        interrupted,
        truncated,
        wall_s: wall_run,
        threads,
        files,
    })
}

/// Sort results.jsonl and timings.jsonl by id, write the summaries. Returns the files.
fn finish(out: &Path, man: &Manifest) -> Result<Vec<PathBuf>, SweepError> {
    let results_path = out.join("results.jsonl");
    let timings_path = out.join("timings.jsonl");
    let results = read_jsonl(&results_path, true)?;
    let timings = read_jsonl(&timings_path, false)?;
    let lines = dedup_sorted(results.lines, &results_path)?;
    write_lines(&results_path, &lines)?;
    let tl = dedup_sorted_lenient(timings.lines);
    write_lines(&timings_path, &tl)?;
    let mut files = vec![results_path, timings_path];
    files.extend(write_summaries(out, man, &lines)?);
    Ok(files)
}
