//! Running (or resuming) a sweep into a directory: the lock, the manifest check, the
//! resumption from `results.jsonl`, the worker pool. Progress goes to the caller's
//! callback ([`ProgressEvent`]); the library prints nothing.

use super::groups;
use super::jsonl::{
    check_regular, open_append, open_lock, scan_jsonl, sort_jsonl, truncate, write_json,
};
use super::plan::{plan_items, Item, Manifest, Shard};
use super::progress::{ProgressFile, PROGRESS_JSON};
use super::record::run_item_shared;
use super::sink::{cancel_requested, clear_stop, stop_requested, Counts, Sink};
use super::summary::write_summaries;
use super::{io_err, SweepError};
use crate::spec::sweep::SweepPlan;
use crate::synthesis;
use rayon::prelude::*;
use serde_json::json;
use std::collections::{HashMap, HashSet};
use std::fs::{self, File};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

/// What a run tells its caller, in order: `Armed`, `Started`, one `SpecDone` per spec
/// finished (from the worker threads), `Finished`.
#[derive(Debug, Clone, Copy)]
pub enum ProgressEvent<'a> {
    /// The stop flag is cleared: from now on [`super::request_stop`] (e.g. from a signal
    /// handler installed here) stops the run gracefully.
    Armed,
    /// The specs to run are known and the workers are about to start.
    Started(&'a RunStart<'a>),
    /// One more spec is done.
    SpecDone(Tally),
    /// The workers have stopped (every spec done, or a stop requested).
    Finished,
}

/// The start of a run: what it has to do.
#[derive(Debug, Clone, Copy)]
pub struct RunStart<'a> {
    pub sweep: &'a str,
    /// Specs of this run (the shard's, or all).
    pub specs: usize,
    /// `i/N` of a shard.
    pub shard: Option<&'a str>,
    /// Specs of the whole sweep.
    pub all_specs: usize,
    /// Found done in results.jsonl.
    pub resumed: usize,
    /// To run now.
    pub pending: usize,
    pub threads: usize,
    pub out: &'a Path,
    /// results.jsonl, if a torn last line was cut off it.
    pub truncated: Option<&'a Path>,
}

/// Progress of a run after one more spec.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tally {
    /// Specs finished by this run so far.
    pub done: usize,
    pub met: usize,
    pub infeasible: usize,
    pub errors: usize,
    /// Found done at start.
    pub resumed: usize,
    /// Specs of this run.
    pub specs: usize,
    /// To run at start.
    pub pending: usize,
    /// Since the workers started, s.
    pub elapsed_s: f64,
}

impl Tally {
    /// Specs per second of this run so far (0 before the first).
    pub fn rate(&self) -> f64 {
        if self.done > 0 && self.elapsed_s > 0.0 {
            self.done as f64 / self.elapsed_s
        } else {
            0.0
        }
    }
    /// Estimated time left at [`Tally::rate`], s (infinite before the first spec).
    pub fn eta_s(&self) -> f64 {
        let left = self.pending.saturating_sub(self.done) as f64;
        if left == 0.0 {
            0.0
        } else if self.rate() > 0.0 {
            left / self.rate()
        } else {
            f64::INFINITY
        }
    }
}

/// Where and how to run, and who hears of the progress.
#[derive(Clone, Copy)]
pub struct RunOptions<'a> {
    pub out: &'a Path,
    pub shard: Option<Shard>,
    /// Worker threads (None: one per core).
    pub jobs: Option<usize>,
    /// Called on every [`ProgressEvent`], from the worker threads too.
    pub progress: &'a (dyn Fn(ProgressEvent<'_>) + Sync),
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

/// The result and timing files of a run, opened for appending.
fn open_sink(results_path: &Path, timings_path: &Path) -> Result<Sink, SweepError> {
    Ok(Sink {
        results: open_append(results_path)?,
        timings: open_append(timings_path)?,
        results_path: results_path.to_path_buf(),
        unsynced: 0,
        last_sync: Instant::now(),
        error: None,
    })
}

/// Run (or resume) a sweep into `opts.out`.
pub fn run(def: &SweepPlan, opts: &RunOptions) -> Result<RunReport, SweepError> {
    // Only the shard's specs are kept (every spec is validated and its id hashed).
    let (man, own) = plan_items(def, opts.shard).map_err(SweepError::Input)?;
    let mine: Vec<&Item> = own.iter().collect();
    let out = opts.out;
    let lock = lock_dir(out)?;
    let results_path = out.join("results.jsonl");
    let timings_path = out.join("timings.jsonl");
    check_regular(&results_path)?;
    check_regular(&timings_path)?;
    let new_manifest = check_manifest(out, &man)?;

    // Resume: what is done already (checked before the manifest of a new run is written).
    let (done, truncated) = resume(&results_path, &timings_path, &mine, &man)?;
    let pending: Vec<&Item> = mine
        .iter()
        .copied()
        .filter(|it| !done.contains(&it.id))
        .collect();
    let resumed = done.len();
    if new_manifest {
        write_json(&out.join("sweep.json"), &man)?;
    }

    let sink = Mutex::new(open_sink(&results_path, &timings_path)?);
    clear_stop();
    (opts.progress)(ProgressEvent::Armed);

    let pool = worker_pool(opts.jobs)?;
    let threads = pool.current_num_threads();
    (opts.progress)(ProgressEvent::Started(&RunStart {
        sweep: &def.name,
        specs: mine.len(),
        shard: man.shard.as_deref(),
        all_specs: man.specs,
        resumed,
        pending: pending.len(),
        threads,
        out,
        truncated: truncated.then_some(results_path.as_path()),
    }));

    // Specs that differ only in what the loop search does not read share one search.
    let settings = synthesis::Settings::default();
    let shared = synthesis::SharedSearches::new(&settings, pending.iter().map(|it| &it.point.spec));
    let counts = Counts::default();
    let progress_file = ProgressFile::new(out);
    let t_run = Instant::now();
    let tally = |c: &Counts| {
        let (done, met, infeasible, errors) = c.get();
        Tally {
            done,
            met,
            infeasible,
            errors,
            resumed,
            specs: mine.len(),
            pending: pending.len(),
            elapsed_s: t_run.elapsed().as_secs_f64(),
        }
    };
    progress_file.update(&tally(&counts), true, true);
    // Quiet panics inside syntheses: they become `error` lines.
    let prev_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let one = |it| {
        if stop_requested() {
            return;
        }
        // None: cancelled after a stop request (not written; it runs on resume).
        if let Some(status) = run_one(it, &sink, &shared) {
            counts.add(&status);
            let t = tally(&counts);
            progress_file.update(&t, true, false);
            (opts.progress)(ProgressEvent::SpecDone(t));
        }
    };
    run_units(&pool, threads, &units_of(&pending), one);
    std::panic::set_hook(prev_hook);
    (opts.progress)(ProgressEvent::Finished);
    progress_file.update(&tally(&counts), false, true);
    let wall_run = t_run.elapsed().as_secs_f64();
    let mut sink = sink.into_inner().unwrap_or_else(|p| p.into_inner());
    sink.sync();
    if let Some(e) = sink.error.take() {
        return Err(e);
    }
    drop(sink);

    // Final form: sorted by id, rewritten atomically; then the summaries.
    let files = finish(out, &man)?;
    let (ran, met, infeasible, errors) = counts.get();
    let interrupted = resumed + ran < mine.len();
    drop(lock);
    Ok(RunReport {
        specs: mine.len(),
        resumed,
        ran,
        met,
        infeasible,
        errors,
        interrupted,
        truncated,
        wall_s: wall_run,
        threads,
        files,
    })
}

/// Run `one` on every spec of `units` on `pool`: the groups of specs that share a search,
/// costliest first, taken from one queue by every worker (the last one to end is then
/// short); a group's first spec searches, its others then share the search, in parallel.
fn run_units<'i, 'a: 'i>(
    pool: &rayon::ThreadPool,
    threads: usize,
    units: &[Vec<&'i Item<'a>>],
    one: impl Fn(&'i Item<'a>) + Sync,
) {
    let next = AtomicUsize::new(0);
    pool.install(|| {
        (0..threads).into_par_iter().for_each(|_| {
            while let Some(unit) = units.get(next.fetch_add(1, Ordering::Relaxed)) {
                if stop_requested() {
                    break;
                }
                if let Some((first, rest)) = unit.split_first() {
                    one(first);
                    rest.par_iter().with_max_len(1).for_each(|it| one(it));
                }
            }
        });
    });
}

/// The worker threads (`jobs`, or one per core).
fn worker_pool(jobs: Option<usize>) -> Result<rayon::ThreadPool, SweepError> {
    let mut builder = rayon::ThreadPoolBuilder::new();
    if let Some(j) = jobs {
        builder = builder.num_threads(j.max(1));
    }
    builder
        .build()
        .map_err(|e| SweepError::Output(format!("cannot start worker threads: {e}")))
}

/// The pending specs by group of shared search (`groups::group_key`), each group in index
/// order, the groups by estimated cost, highest first (ties: by first index).
fn units_of<'i, 'a>(pending: &[&'i Item<'a>]) -> Vec<Vec<&'i Item<'a>>> {
    let mut at: HashMap<u64, usize> = HashMap::new();
    let mut units: Vec<(f64, Vec<&Item>)> = Vec::new();
    for &it in pending {
        let spec = &it.point.spec;
        let (search, finish) = groups::estimated_cost(spec);
        let k = *at.entry(groups::group_key(spec)).or_insert_with(|| {
            units.push((search, Vec::new()));
            units.len() - 1
        });
        units[k].0 += finish;
        units[k].1.push(it);
    }
    // A stable sort: equal costs stay in index order.
    units.sort_by(|a, b| b.0.total_cmp(&a.0));
    units.into_iter().map(|(_, u)| u).collect()
}

/// Synthesize one spec and append its result and timing lines. Returns its status, or None
/// if it was cancelled (nothing written).
fn run_one<'a>(
    it: &'a Item,
    sink: &Mutex<Sink>,
    shared: &synthesis::SharedSearches<'a>,
) -> Option<String> {
    let t = Instant::now();
    let rec = run_item_shared(it, shared, cancel_requested)?;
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
    Some(status)
}

/// Every file a run (or a merge) of the sweep `plan` may write into `out`: the lock, the
/// manifest, the results and timings, the summaries and each gyro's figures.
pub fn output_files(plan: &SweepPlan, out: &Path) -> Vec<std::path::PathBuf> {
    let mut v: Vec<std::path::PathBuf> = [
        ".sweep.lock",
        "sweep.json",
        "results.jsonl",
        "timings.jsonl",
        "summary.md",
        "summary.csv",
        super::summary::EXPLORER_HTML,
        PROGRESS_JSON,
    ]
    .iter()
    .map(|n| out.join(n))
    .collect();
    for stem in super::names::figure_stems(&plan.gyros) {
        v.push(out.join(format!("{stem}-feasibility.svg")));
        v.push(out.join(format!("{stem}-pareto.svg")));
    }
    v
}

/// Create the output directory and take its lock (one run per directory at a time; the
/// lock goes with the process, even on SIGKILL); remove temporary files of an atomic write
/// a SIGKILL interrupted.
pub(super) fn lock_dir(out: &Path) -> Result<File, SweepError> {
    crate::util::io::create_dir_all(out)
        .map_err(|e| io_err(out, "cannot create the output directory", e))?;

    let lock_path = out.join(".sweep.lock");
    let lock = open_lock(&lock_path)?;
    if lock.try_lock().is_err() {
        return Err(SweepError::Output(format!(
            "{}: another sweep is running in this directory",
            out.display()
        )));
    }
    // Temporary files of an atomic write a SIGKILL interrupted (this tool's own, of a
    // process that is gone; nothing else in the folder is touched).
    for p in crate::util::io::stale_temp_files(out) {
        let _ = fs::remove_file(p);
    }
    Ok(lock)
}

/// The manifest: a resumed run must be the same sweep (and shard). Returns whether there is
/// none yet (a new run writes it).
pub(super) fn check_manifest(out: &Path, man: &Manifest) -> Result<bool, SweepError> {
    let man_path = out.join("sweep.json");
    match fs::read_to_string(&man_path) {
        Ok(text) => {
            let old: Manifest = serde_json::from_str(&text).map_err(|e| {
                SweepError::Output(format!("{}: not a sweep manifest: {e}", man_path.display()))
            })?;
            if old.sweep_hash != man.sweep_hash
                || old.shard != man.shard
                || old.shard_hash != man.shard_hash
            {
                return Err(SweepError::Output(format!(
                    "{} holds the results of another sweep (`{}`, {} specs{}); this one is `{}`, \
                     {} specs{}; {}. Use another --out directory, or remove that one to start \
                     over",
                    out.display(),
                    old.sweep,
                    old.specs,
                    old.shard
                        .as_ref()
                        .map(|s| format!(", shard {s}"))
                        .unwrap_or_default(),
                    man.sweep,
                    man.specs,
                    man.shard
                        .as_ref()
                        .map(|s| format!(", shard {s}"))
                        .unwrap_or_default(),
                    manifest_differences(&old, man),
                )));
            }
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(true),
        Err(e) => return Err(io_err(&man_path, "cannot read", e)),
    }
    Ok(false)
}

/// What differs between the manifest of a directory (`old`) and this run's, in words:
/// `what differs: ...`, as far as the manifests tell.
fn manifest_differences(old: &Manifest, new: &Manifest) -> String {
    let list = |v: &[String]| format!("[{}]", v.join(", "));
    let values = |v: &[Option<f64>]| {
        let s: Vec<String> = v
            .iter()
            .map(|x| x.map_or("none".to_string(), |x| x.to_string()))
            .collect();
        format!("[{}]", s.join(", "))
    };
    let mut d: Vec<String> = Vec::new();
    let mut was_now = |what: &str, a: String, b: String| {
        if a != b {
            d.push(format!("{what} {a} there, {b} here"));
        }
    };
    was_now(
        "the name",
        format!("`{}`", old.sweep),
        format!("`{}`", new.sweep),
    );
    let shard = |s: &Option<String>| s.clone().unwrap_or_else(|| "none (whole sweep)".into());
    was_now("the shard", shard(&old.shard), shard(&new.shard));
    was_now("the gyros", list(&old.gyros), list(&new.gyros));
    was_now(
        "the compensators",
        list(&old.compensators),
        list(&new.compensators),
    );
    was_now("the map axes", list(&old.map), list(&new.map));
    for (name, n) in &new.axes {
        match old.axes.iter().find(|(k, _)| k == name) {
            Some((_, m)) if m != n => d.push(format!("{name}: {m} values there, {n} here")),
            None => d.push(format!("{name}: not an axis there, {n} values here")),
            _ => {}
        }
    }
    for (name, _) in old
        .axes
        .iter()
        .filter(|(k, _)| !new.axes.iter().any(|(j, _)| j == k))
    {
        d.push(format!("{name}: an axis there, not here"));
    }
    if old.map == new.map {
        for ((name, a), b) in new.map.iter().zip(&old.map_values).zip(&new.map_values) {
            if a != b && a.len() == b.len() {
                d.push(format!(
                    "the values of {name}: {} there, {} here",
                    values(a),
                    values(b)
                ));
            }
        }
    }
    if d.is_empty() && old.sweep_hash == new.sweep_hash {
        return "what differs: the specs of the shard (shards hold whole groups of specs \
                that share a loop search, cut by estimated cost: a shard folder written \
                with another assignment of specs to shards cannot be resumed as this one; \
                run the shard into a new folder)"
            .to_string();
    }
    if d.is_empty() {
        "what differs: the specs themselves, though the name, size, gyros, compensators and \
         axes are the same (a value was edited: a requirement, a range's bounds, a gyro's \
         parameters, a search bound, an option)"
            .to_string()
    } else {
        format!("what differs: {}", d.join("; "))
    }
}

/// The ids done already in results.jsonl (each must be a spec of this run), after cutting
/// a torn last line off results.jsonl and timings.jsonl; and whether results.jsonl was cut.
fn resume(
    results_path: &Path,
    timings_path: &Path,
    mine: &[&Item],
    man: &Manifest,
) -> Result<(HashSet<String>, bool), SweepError> {
    // Every complete line is checked before anything is cut.
    let wanted: HashMap<&str, usize> = mine.iter().map(|it| (it.id.as_str(), it.index)).collect();
    let mut done: HashSet<String> = HashSet::new();
    let torn_results = scan_jsonl(results_path, "result", |l| {
        let Some(&index) = wanted.get(l.id) else {
            return Err(SweepError::Output(format!(
                "{}:{}: id {} is not a spec of this sweep{}: the directory holds another \
                 sweep's results (use another --out directory)",
                results_path.display(),
                l.lineno,
                l.id,
                man.shard
                    .as_ref()
                    .map(|s| format!(" (shard {s})"))
                    .unwrap_or_default()
            )));
        };
        if let Some(what) = bad_result_line(&l.value, index) {
            return Err(SweepError::Output(format!(
                "{}:{}: not a result line of this sweep ({what}); the file is left as it is \
                 (move it away, or use another --out directory)",
                results_path.display(),
                l.lineno,
            )));
        }
        done.insert(l.id.to_string());
        Ok(())
    })?;
    let torn_timings = scan_jsonl(timings_path, "timing", |_| Ok(()))?;
    let truncated = torn_results.is_some();
    if let Some(len) = torn_results {
        truncate(results_path, len)?;
    }
    if let Some(len) = torn_timings {
        truncate(timings_path, len)?;
    }
    Ok((done, truncated))
}

/// What is wrong with a result line of spec `index` (its id is one of the sweep's), if
/// anything: the fields every line has (see `record.rs`).
fn bad_result_line(v: &serde_json::Value, index: usize) -> Option<&'static str> {
    if v.get("index").and_then(|i| i.as_u64()) != Some(index as u64) {
        return Some("its index does not match its id");
    }
    match v.get("status").and_then(|s| s.as_str()) {
        Some("met" | "infeasible" | "error") => {}
        _ => return Some("no status met, infeasible or error"),
    }
    if v.get("inputs").is_none_or(|i| !i.is_object()) {
        return Some("no inputs");
    }
    None
}

/// Sort results.jsonl and timings.jsonl by id, write the summaries. Returns the files.
fn finish(out: &Path, man: &Manifest) -> Result<Vec<PathBuf>, SweepError> {
    let results_path = out.join("results.jsonl");
    let timings_path = out.join("timings.jsonl");
    sort_jsonl(&results_path, "result", true)?;
    sort_jsonl(&timings_path, "timing", false)?;
    let mut files = vec![results_path, timings_path];
    files.extend(write_summaries(out, man)?);
    Ok(files)
}
