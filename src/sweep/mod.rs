//! Design-space sweeps (issue 6): `dtg-synth sweep SWEEP.yaml` and `dtg-synth sweep merge`.
//!
//! A sweep file (parsed by `crate::format::yaml::parse_sweep`) expands to a list of specs, the
//! product of its axes in a fixed order: gyro, then the requirement keys in the order
//! `bandwidth_hz, gain_margin_db, phase_margin_deg, cross_error_pct, cross_error_at_hz,
//! cross_error_band_hz, peak_db, overshoot_pct`, then `search` K, T1, T2, `objective`,
//! `compensator`, `tolerances` (the last varies fastest). Spec number `index` (0-based, in
//! that order) has the id `{index:06}-{hash}`, `hash` 8 hex digits of a 64-bit FNV-1a hash
//! of the spec's canonical JSON (`inputs` in the result line): the same file gives the same
//! ids on every run and machine, and an edited file cannot be mistaken for the old one.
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
//!   at the end of every run (also an interrupted one) from `results.jsonl` alone.
//!
//! Resumption: on start, `results.jsonl` is read; a torn last line (a run killed in the
//! middle of a write, or a crash before the data reached the disk) is cut off, and every id
//! present is skipped. Ctrl-C (SIGINT), SIGTERM and SIGHUP stop the taking of new specs; the
//! specs in flight finish and are written, the summary is written, and the run exits with
//! status 130. A second signal exits at once (the lines written so far stay valid).

use crate::model::RateSensor;
pub use crate::spec::sweep::{SweepDef, SweepPoint, MAX_RANGE_STEPS, MAX_SWEEP_SPECS};
use crate::spec::{InputError, Spec};
use crate::synthesis::{self, Synthesis};
use crate::verify::checks::{self, Check};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use serde_json::{json, Map, Value};
use std::collections::{BTreeMap, HashMap, HashSet};
use std::fs::{self, File, OpenOptions};
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// `results.jsonl` is fsync'd after this many lines ...
pub const SYNC_EVERY_LINES: usize = 64;
/// ... or this long after the last fsync, whichever comes first.
pub const SYNC_EVERY: Duration = Duration::from_secs(5);
/// Interval of the plain progress lines (when stderr is not a terminal).
pub const PLAIN_PROGRESS_EVERY: Duration = Duration::from_secs(10);
/// Version of the output format (sweep.json, results.jsonl).
pub const FORMAT: u32 = 1;

/// Exit status of a sweep stopped by a signal (128 + SIGINT).
pub const EXIT_INTERRUPTED: u8 = 130;

/// `sweep.json`: what identifies a sweep's outputs, and what the summaries need.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    pub format: u32,
    pub sweep: String,
    /// FNV-1a (64-bit, hex) of every id of the sweep, one per line, in order.
    pub sweep_hash: String,
    pub specs: usize,
    /// `i/N` for a shard, None for a whole sweep (and a merge).
    pub shard: Option<String>,
    pub gyros: Vec<String>,
    pub compensators: Vec<String>,
    pub map: Vec<String>,
    pub map_values: Vec<Vec<Option<f64>>>,
    pub axes: Vec<(String, usize)>,
}

/// A shard `i/N`: the specs whose index mod N is i - 1 (i in 1..=N).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub i: usize,
    pub n: usize,
}

impl Shard {
    /// Parse `i/N`, 1 <= i <= N.
    pub fn parse(s: &str) -> Result<Shard, String> {
        let (a, b) = s
            .split_once('/')
            .ok_or_else(|| format!("--shard {s:?}: expected i/N, e.g. 2/8"))?;
        let i: usize = a
            .trim()
            .parse()
            .map_err(|_| format!("--shard {s:?}: {a:?} is not a whole number"))?;
        let n: usize = b
            .trim()
            .parse()
            .map_err(|_| format!("--shard {s:?}: {b:?} is not a whole number"))?;
        if n == 0 || i == 0 || i > n {
            return Err(format!(
                "--shard {s:?}: need 1 <= i <= N (shards are numbered from 1, as Slurm array \
                 tasks 1-N; for a 0-based index use $((INDEX + 1))/N)"
            ));
        }
        Ok(Shard { i, n })
    }
    pub fn contains(&self, index: usize) -> bool {
        index % self.n == self.i - 1
    }
    pub fn label(&self) -> String {
        format!("{}/{}", self.i, self.n)
    }
}

/// 64-bit FNV-1a: small, stable across platforms and releases (unlike `std`'s hasher).
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The canonical JSON of a spec's inputs (what the id hashes, and `inputs` in results).
pub fn inputs_json(spec: &Spec) -> Value {
    json!({
        "gyro": spec.gyro,
        "requirements": spec.requirements,
        "search": spec.search,
        "objective": spec.objective.name(),
        "compensator": spec.compensator,
        "tolerances": spec.tolerances,
    })
}

/// A spec of the sweep with its id.
#[derive(Debug, Clone)]
pub struct Item<'a> {
    pub index: usize,
    pub id: String,
    pub inputs: Value,
    pub point: &'a SweepPoint,
    pub gyro_label: &'a str,
    pub compensator_label: &'a str,
}

/// Every spec with its id, in order.
pub fn items(def: &SweepDef) -> Vec<Item<'_>> {
    def.points
        .iter()
        .enumerate()
        .map(|(index, point)| {
            let inputs = inputs_json(&point.spec);
            let text = serde_json::to_string(&inputs).unwrap_or_default();
            let h = fnv1a64(text.as_bytes());
            Item {
                index,
                id: format!("{index:06}-{:08x}", (h >> 32) as u32),
                inputs,
                point,
                gyro_label: def.gyros.get(point.gyro).map_or("", |s| s.as_str()),
                compensator_label: def
                    .compensators
                    .get(point.compensator)
                    .map_or("", |s| s.as_str()),
            }
        })
        .collect()
}

/// The manifest of a sweep (or of one shard of it).
pub fn manifest(def: &SweepDef, items: &[Item], shard: Option<Shard>) -> Manifest {
    let ids: Vec<&str> = items.iter().map(|i| i.id.as_str()).collect();
    Manifest {
        format: FORMAT,
        sweep: def.name.clone(),
        sweep_hash: format!("{:016x}", fnv1a64(ids.join("\n").as_bytes())),
        specs: items.len(),
        shard: shard.map(|s| s.label()),
        gyros: def.gyros.clone(),
        compensators: def.compensators.clone(),
        map: def.map.clone(),
        map_values: def.map_values.clone(),
        axes: def.axes.clone(),
    }
}

// ---------------------------------------------------------------------------------------
// Errors
// ---------------------------------------------------------------------------------------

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

// ---------------------------------------------------------------------------------------
// One spec
// ---------------------------------------------------------------------------------------

fn num(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::Null
    }
}

fn opt(x: Option<f64>) -> Value {
    x.map(num).unwrap_or(Value::Null)
}

fn check_json(c: &Check) -> Value {
    json!({"requirement": c.requirement, "limit": num(c.limit), "value": opt(c.value)})
}

/// The result line of a synthesis (without wall time).
pub fn result_record(item: &Item, r: &Synthesis) -> Value {
    let spec = &item.point.spec;
    let rs = RateSensor::new(spec.gyro.clone(), r.lp);
    let comp = r.compensator.as_ref().map(|d| &d.c);
    let m = &r.metrics;
    let out = m.outputs();
    let (bw, above) = checks::bandwidth_value(&rs, comp, m);
    let at = spec.requirements.cross_error_at_hz;
    let cross_req = r
        .checks
        .iter()
        .find(|c| c.requirement == crate::spec::Requirement::CrossErrorPct)
        .and_then(|c| c.value)
        .unwrap_or_else(|| checks::cross_error_at(&rs, comp, m, at));
    let loop20 = m
        .loop_channels
        .cross_error_pct
        .iter()
        .find(|(f, _)| *f == crate::spec::DEFAULT_CROSS_ERROR_AT_HZ)
        .map(|x| x.1);
    let mut mm = Map::new();
    mm.insert("stable".into(), json!(m.stable));
    mm.insert("bandwidth_hz".into(), opt(bw));
    mm.insert("bandwidth_above_range".into(), json!(above));
    mm.insert("peak_db".into(), num(out.peak_db));
    mm.insert(
        "gain_margin_db".into(),
        opt(m.loop_at_a_time.gain_margin_db),
    );
    mm.insert(
        "phase_margin_deg".into(),
        opt(m.loop_at_a_time.phase_margin_deg),
    );
    mm.insert(
        "cross_error_20hz_pct".into(),
        num(checks::cross_error_at(&rs, comp, m, 20.0)),
    );
    mm.insert("cross_error_req_pct".into(), num(cross_req));
    mm.insert("loop_cross_error_20hz_pct".into(), opt(loop20));
    mm.insert("overshoot_pct".into(), num(out.step.overshoot_pct));
    mm.insert("settling_time_s".into(), opt(out.step.settling_time_s));
    if let Some(bc) = &r.band_cross {
        mm.insert(
            "band_cross".into(),
            json!({"band_hz": [num(bc.band_hz[0]), num(bc.band_hz[1])],
                   "loop_worst_pct": num(bc.loop_only.1),
                   "compensated_worst_pct": num(bc.compensated.1)}),
        );
    }
    if let Some(b) = &r.robust {
        mm.insert("robust_met".into(), json!(checks::all_met(&b.checks)));
    }
    let mut failed: Vec<Value> = r.checks.iter().filter(|c| !c.met).map(check_json).collect();
    if let Some(b) = &r.robust {
        failed.extend(b.checks.iter().filter(|c| !c.met).map(|c| {
            let mut v = check_json(c);
            v["requirement"] = json!(format!("robust.{}", c.requirement));
            v
        }));
    }
    let mut o = Map::new();
    o.insert("id".into(), json!(item.id));
    o.insert("index".into(), json!(item.index));
    o.insert("gyro".into(), json!(item.gyro_label));
    o.insert("compensator".into(), json!(item.compensator_label));
    o.insert("inputs".into(), item.inputs.clone());
    o.insert(
        "status".into(),
        json!(if r.met { "met" } else { "infeasible" }),
    );
    o.insert(
        "loop".into(),
        json!({"K": num(r.lp.k), "T1": num(r.lp.t1), "T2": num(r.lp.t2)}),
    );
    o.insert(
        "compensator_designed".into(),
        json!(r.compensator.is_some()),
    );
    o.insert(
        "objective".into(),
        json!({"name": spec.objective.name(), "value": num(r.objective_value)}),
    );
    o.insert("metrics".into(), Value::Object(mm));
    o.insert("failed".into(), Value::Array(failed));
    o.insert(
        "work".into(),
        serde_json::to_value(&r.record).unwrap_or(Value::Null),
    );
    Value::Object(o)
}

fn error_record(item: &Item, message: &str) -> Value {
    let mut o = Map::new();
    o.insert("id".into(), json!(item.id));
    o.insert("index".into(), json!(item.index));
    o.insert("gyro".into(), json!(item.gyro_label));
    o.insert("compensator".into(), json!(item.compensator_label));
    o.insert("inputs".into(), item.inputs.clone());
    o.insert("status".into(), json!("error"));
    o.insert("error".into(), json!(message));
    Value::Object(o)
}

/// Synthesize one spec; a panic (numerical failure on an extreme but valid spec) becomes
/// an `error` line instead of ending the sweep.
pub fn run_item(item: &Item) -> Value {
    let spec = item.point.spec.clone();
    let run =
        std::panic::AssertUnwindSafe(move || result_record(item, &synthesis::synthesize(&spec)));
    match std::panic::catch_unwind(run) {
        Ok(v) => v,
        Err(p) => {
            let msg = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown failure".into());
            error_record(item, &format!("synthesis failed: {msg}"))
        }
    }
}

// ---------------------------------------------------------------------------------------
// results.jsonl: reading back, recovery
// ---------------------------------------------------------------------------------------

/// Lines of a JSONL file. A torn tail (bytes after the last newline, or trailing lines
/// that are not JSON objects with an `id`: a crash before the data reached the disk) is
/// reported as `torn_at` (byte offset where the valid part ends). An invalid line followed
/// by valid ones is an error.
struct Jsonl {
    /// (id, the line without its newline, parsed).
    lines: Vec<(String, String, Value)>,
    torn_at: Option<u64>,
}

fn read_jsonl(path: &Path, strict: bool) -> Result<Jsonl, SweepError> {
    let bytes = match fs::read(path) {
        Ok(b) => b,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Ok(Jsonl {
                lines: Vec::new(),
                torn_at: None,
            })
        }
        Err(e) => return Err(io_err(path, "cannot read", e)),
    };
    let mut lines = Vec::new();
    let mut valid_end = 0usize;
    let mut first_bad: Option<(usize, usize)> = None; // (line number, byte offset)
    let mut pos = 0usize;
    let mut lineno = 0usize;
    while pos < bytes.len() {
        lineno += 1;
        let Some(nl) = bytes[pos..].iter().position(|&b| b == b'\n') else {
            // No newline: a torn last line.
            if first_bad.is_none() {
                first_bad = Some((lineno, pos));
            }
            break;
        };
        let raw = &bytes[pos..pos + nl];
        let parsed = std::str::from_utf8(raw)
            .ok()
            .and_then(|s| serde_json::from_str::<Value>(s).ok().map(|v| (s, v)))
            .and_then(|(s, v)| {
                let id = v.get("id")?.as_str()?.to_string();
                Some((id, s.to_string(), v))
            });
        match parsed {
            Some(entry) => {
                if let Some((bad_line, _)) = first_bad {
                    if strict {
                        return Err(SweepError::Output(format!(
                            "{}:{bad_line}: not a result line, and valid lines follow it: the \
                             file is damaged (move it away to start the sweep again)",
                            path.display()
                        )));
                    }
                    first_bad = None;
                }
                lines.push(entry);
                valid_end = pos + nl + 1;
            }
            None => {
                if first_bad.is_none() {
                    first_bad = Some((lineno, pos));
                }
            }
        }
        pos += nl + 1;
    }
    let torn_at = first_bad.map(|_| valid_end as u64);
    Ok(Jsonl { lines, torn_at })
}

/// Cut a torn tail off a JSONL file.
fn truncate(path: &Path, len: u64) -> Result<(), SweepError> {
    let f = OpenOptions::new()
        .write(true)
        .open(path)
        .map_err(|e| io_err(path, "cannot open", e))?;
    f.set_len(len)
        .and_then(|_| f.sync_all())
        .map_err(|e| io_err(path, "cannot truncate the torn last line", e))
}

// ---------------------------------------------------------------------------------------
// Running
// ---------------------------------------------------------------------------------------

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
                std::process::exit(EXIT_INTERRUPTED as i32);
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

fn open_append(path: &Path) -> Result<File, SweepError> {
    OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
        .map_err(|e| io_err(path, "cannot open for appending", e))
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

fn write_json<T: Serialize>(path: &Path, v: &T) -> Result<(), SweepError> {
    let mut s = serde_json::to_string_pretty(v)
        .map_err(|e| SweepError::Output(format!("{}: {e}", path.display())))?;
    s.push('\n');
    crate::util::io::write_atomic(path, s.as_bytes()).map_err(|e| io_err(path, "cannot write", e))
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

type Line = (String, String, Value);

/// Sorted by id; an id twice with the same line kept once, with different lines an error.
fn dedup_sorted(mut lines: Vec<Line>, path: &Path) -> Result<Vec<Line>, SweepError> {
    lines.sort_by(|a, b| a.0.cmp(&b.0));
    let mut out: Vec<Line> = Vec::with_capacity(lines.len());
    for l in lines {
        if let Some(last) = out.last() {
            if last.0 == l.0 {
                if last.1 != l.1 {
                    return Err(SweepError::Output(format!(
                        "{}: two different results for spec {} (results of different \
                         versions or machines mixed?)",
                        path.display(),
                        l.0
                    )));
                }
                continue;
            }
        }
        out.push(l);
    }
    Ok(out)
}

fn dedup_sorted_lenient(mut lines: Vec<Line>) -> Vec<Line> {
    lines.sort_by(|a, b| a.0.cmp(&b.0));
    lines.dedup_by(|a, b| a.0 == b.0);
    lines
}

fn write_lines(path: &Path, lines: &[Line]) -> Result<(), SweepError> {
    let mut s = String::new();
    for (_, l, _) in lines {
        s.push_str(l);
        s.push('\n');
    }
    crate::util::io::write_atomic(path, s.as_bytes()).map_err(|e| io_err(path, "cannot write", e))
}

// ---------------------------------------------------------------------------------------
// Merge
// ---------------------------------------------------------------------------------------

/// What a merge did.
#[derive(Debug, Clone, PartialEq)]
pub struct MergeReport {
    pub specs: usize,
    pub present: usize,
    pub files: Vec<PathBuf>,
}

/// Join the outputs of the shards (or of any runs of the same sweep) in `dirs` into `out`:
/// results.jsonl, timings.jsonl, sweep.json and the summaries, identical to those of an
/// unsharded run. Every spec must be present unless `partial`.
pub fn merge(dirs: &[PathBuf], out: &Path, partial: bool) -> Result<MergeReport, SweepError> {
    if dirs.is_empty() {
        return Err(SweepError::Output(
            "sweep merge: name at least one directory".into(),
        ));
    }
    let mut man: Option<(Manifest, PathBuf)> = None;
    let mut lines: Vec<Line> = Vec::new();
    let mut timings: Vec<Line> = Vec::new();
    let mut shards_seen: BTreeMap<String, PathBuf> = BTreeMap::new();
    for d in dirs {
        let mp = d.join("sweep.json");
        let text = fs::read_to_string(&mp).map_err(|e| {
            io_err(
                &mp,
                "cannot read the manifest (is this a sweep output directory?)",
                e,
            )
        })?;
        let m: Manifest = serde_json::from_str(&text).map_err(|e| {
            SweepError::Output(format!("{}: not a sweep manifest: {e}", mp.display()))
        })?;
        if let Some(s) = &m.shard {
            if let Some(other) = shards_seen.insert(s.clone(), d.clone()) {
                eprintln!(
                    "sweep merge: warning: shard {s} given twice ({} and {})",
                    other.display(),
                    d.display()
                );
            }
        }
        match &man {
            None => man = Some((m, d.clone())),
            Some((m0, d0)) => {
                if m0.sweep_hash != m.sweep_hash {
                    return Err(SweepError::Output(format!(
                        "{} and {} hold different sweeps (`{}` and `{}`, or the same file \
                         edited in between): they cannot be merged",
                        d0.display(),
                        d.display(),
                        m0.sweep,
                        m.sweep
                    )));
                }
            }
        }
        // Read only: a torn tail in an input directory is ignored here, not cut.
        let rp = d.join("results.jsonl");
        let r = read_jsonl(&rp, true)?;
        if r.torn_at.is_some() {
            eprintln!(
                "sweep merge: warning: {}: ignoring a torn last line (run the shard again to \
                 finish it)",
                rp.display()
            );
        }
        lines.extend(r.lines);
        timings.extend(read_jsonl(&d.join("timings.jsonl"), false)?.lines);
    }
    let (mut man, _) = man.expect("at least one directory");
    man.shard = None;
    let lines = dedup_sorted(lines, Path::new("merged results"))?;
    if let Some((id, _, _)) = lines.iter().find(|(_, _, v)| {
        v.get("index")
            .and_then(|i| i.as_u64())
            .is_none_or(|i| i as usize >= man.specs)
    }) {
        return Err(SweepError::Output(format!(
            "spec {id} is not in the sweep `{}` ({} specs)",
            man.sweep, man.specs
        )));
    }
    let present = lines.len();
    if present < man.specs && !partial {
        let have: HashSet<u64> = lines
            .iter()
            .filter_map(|(_, _, v)| v.get("index").and_then(|i| i.as_u64()))
            .collect();
        let missing: Vec<String> = (0..man.specs as u64)
            .filter(|i| !have.contains(i))
            .take(5)
            .map(|i| i.to_string())
            .collect();
        return Err(SweepError::Output(format!(
            "sweep merge: {} of {} specs missing (indices {}{}): a shard is missing or \
             unfinished; run it (again: it resumes), or merge with --partial",
            man.specs - present,
            man.specs,
            missing.join(", "),
            if man.specs - present > 5 { ", ..." } else { "" }
        )));
    }
    fs::create_dir_all(out).map_err(|e| io_err(out, "cannot create the output directory", e))?;
    write_json(&out.join("sweep.json"), &man)?;
    let rp = out.join("results.jsonl");
    let tp = out.join("timings.jsonl");
    write_lines(&rp, &lines)?;
    write_lines(&tp, &dedup_sorted_lenient(timings))?;
    let mut files = vec![out.join("sweep.json"), rp, tp];
    files.extend(write_summaries(out, &man, &lines)?);
    Ok(MergeReport {
        specs: man.specs,
        present,
        files,
    })
}

// ---------------------------------------------------------------------------------------
// Summaries: summary.csv, summary.md, SVG maps and Pareto fronts per gyro
// ---------------------------------------------------------------------------------------

/// The fields of a result line the summaries use.
#[derive(Debug, Clone)]
struct Row {
    id: String,
    gyro: String,
    compensator: String,
    status: String,
    v: Value,
}

impl Row {
    fn f(&self, path: &[&str]) -> Option<f64> {
        let mut x = &self.v;
        for p in path {
            x = x.get(p)?;
        }
        x.as_f64()
    }
    fn req(&self, key: &str) -> Option<f64> {
        self.f(&["inputs", "requirements", key])
    }
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn cell(v: Option<&Value>) -> String {
    match v {
        None | Some(Value::Null) => String::new(),
        Some(Value::Number(n)) => n.to_string(),
        Some(Value::Bool(b)) => b.to_string(),
        Some(Value::String(s)) => s.clone(),
        Some(Value::Array(a)) => a
            .iter()
            .map(|x| cell(Some(x)))
            .collect::<Vec<_>>()
            .join(";"),
        Some(o) => o.to_string(),
    }
}

fn summary_csv(rows: &[Row]) -> String {
    let mut head: Vec<String> = ["id", "gyro", "compensator", "objective"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    head.extend(
        crate::spec::requirement_keys()
            .iter()
            .map(|k| format!("req_{k}")),
    );
    head.extend(
        [
            "search_K",
            "search_T1",
            "search_T2",
            "tolerances_pct",
            "status",
            "K",
            "T1",
            "T2",
            "bandwidth_hz",
            "bandwidth_above_range",
            "peak_db",
            "gain_margin_db",
            "phase_margin_deg",
            "cross_error_20hz_pct",
            "cross_error_req_pct",
            "loop_cross_error_20hz_pct",
            "overshoot_pct",
            "objective_value",
            "failed",
        ]
        .iter()
        .map(|s| s.to_string()),
    );
    let mut s = head.join(",");
    s.push('\n');
    for r in rows {
        let v = &r.v;
        let inp = &v["inputs"];
        let mut f: Vec<String> = vec![
            r.id.clone(),
            r.gyro.clone(),
            r.compensator.clone(),
            cell(inp.get("objective")),
        ];
        for k in crate::spec::requirement_keys() {
            f.push(cell(inp["requirements"].get(k)));
        }
        for k in ["K", "T1", "T2"] {
            f.push(cell(inp["search"].get(k)));
        }
        f.push(match inp.get("tolerances") {
            Some(Value::Object(t)) => ["A_pct", "H_pct", "K_pct"]
                .iter()
                .map(|k| cell(t.get(*k)))
                .collect::<Vec<_>>()
                .join(";"),
            _ => String::new(),
        });
        f.push(r.status.clone());
        for k in ["K", "T1", "T2"] {
            f.push(cell(v.get("loop").and_then(|l| l.get(k))));
        }
        let m = v.get("metrics");
        for k in [
            "bandwidth_hz",
            "bandwidth_above_range",
            "peak_db",
            "gain_margin_db",
            "phase_margin_deg",
            "cross_error_20hz_pct",
            "cross_error_req_pct",
            "loop_cross_error_20hz_pct",
            "overshoot_pct",
        ] {
            f.push(cell(m.and_then(|m| m.get(k))));
        }
        f.push(cell(v.get("objective").and_then(|o| o.get("value"))));
        let failed: Vec<String> = v
            .get("failed")
            .and_then(|x| x.as_array())
            .map(|a| {
                a.iter()
                    .filter_map(|c| c.get("requirement").and_then(|r| r.as_str()))
                    .map(|s| s.to_string())
                    .collect()
            })
            .unwrap_or_default();
        let failed = if r.status == "error" {
            cell(v.get("error"))
        } else {
            failed.join(";")
        };
        f.push(failed);
        s.push_str(&f.iter().map(|x| csv_field(x)).collect::<Vec<_>>().join(","));
        s.push('\n');
    }
    s
}

/// Significant-digit formatting for tables.
fn sig(x: f64, n: usize) -> String {
    if !x.is_finite() {
        return "-".into();
    }
    if x == 0.0 {
        return "0".into();
    }
    let e = x.abs().log10().floor() as i32;
    if !(-3..6).contains(&e) {
        return format!("{:.*e}", n.saturating_sub(1), x);
    }
    let dec = (n as i32 - 1 - e).max(0) as usize;
    let s = format!("{x:.dec$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

fn axis_label(v: Option<f64>) -> String {
    v.map(|x| sig(x, 4)).unwrap_or_else(|| "none".into())
}

/// File-name form of a gyro label: `KIND 05-91` -> `kind-05-91`.
pub fn slug(label: &str) -> String {
    let mut s = String::new();
    for c in label.chars() {
        if c.is_ascii_alphanumeric() {
            s.push(c.to_ascii_lowercase());
        } else if !s.ends_with('-') && !s.is_empty() {
            s.push('-');
        }
    }
    let s = s.trim_end_matches('-').to_string();
    if s.is_empty() {
        "gyro".into()
    } else {
        s
    }
}

/// One cell of a feasibility map.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct MapCell {
    expected: usize,
    present: usize,
    met: usize,
    errors: usize,
}

impl MapCell {
    fn symbol(&self) -> String {
        if self.present == 0 {
            "·".into()
        } else if self.errors > 0 {
            format!("{}/{} !", self.met, self.expected)
        } else if self.present == self.expected && self.met == self.expected {
            "✓".into()
        } else if self.present == self.expected && self.met == 0 {
            "✗".into()
        } else {
            format!("{}/{}", self.met, self.expected)
        }
    }
}

/// The feasibility map of one gyro and one compensator option: cells[y][x].
struct FeasMap {
    xs: Vec<Option<f64>>,
    ys: Vec<Option<f64>>,
    cells: Vec<Vec<MapCell>>,
}

fn same(a: Option<f64>, b: Option<f64>) -> bool {
    match (a, b) {
        (None, None) => true,
        (Some(x), Some(y)) => x == y,
        _ => false,
    }
}

fn feasibility(man: &Manifest, rows: &[&Row], comp: &str) -> FeasMap {
    let xs = man.map_values.first().cloned().unwrap_or(vec![None]);
    let ys = man.map_values.get(1).cloned().unwrap_or(vec![None]);
    let denom = (man.gyros.len() * man.compensators.len() * xs.len() * ys.len()).max(1);
    let expected = man.specs / denom;
    let mut cells = vec![
        vec![
            MapCell {
                expected,
                ..MapCell::default()
            };
            xs.len()
        ];
        ys.len()
    ];
    for r in rows.iter().filter(|r| r.compensator == comp) {
        let xi = match man.map.first() {
            Some(k) => xs.iter().position(|x| same(*x, r.req(k))),
            None => Some(0),
        };
        let yi = match man.map.get(1) {
            Some(k) => ys.iter().position(|y| same(*y, r.req(k))),
            None => Some(0),
        };
        if let (Some(xi), Some(yi)) = (xi, yi) {
            let c = &mut cells[yi][xi];
            c.present += 1;
            match r.status.as_str() {
                "met" => c.met += 1,
                "error" => c.errors += 1,
                _ => {}
            }
        }
    }
    FeasMap { xs, ys, cells }
}

/// A point of a Pareto front: bandwidth (Hz), cross error at 20 Hz (%).
#[derive(Debug, Clone)]
struct ParetoPoint {
    bw: f64,
    above: bool,
    cross: f64,
    row: Row,
}

/// Met designs of one gyro and compensator option, as (bandwidth, cross error) points.
fn met_points(rows: &[&Row], comp: &str) -> Vec<ParetoPoint> {
    rows.iter()
        .filter(|r| r.compensator == comp && r.status == "met")
        .filter_map(|r| {
            let bw = r.f(&["metrics", "bandwidth_hz"])?;
            let cross = r.f(&["metrics", "cross_error_20hz_pct"])?;
            let above = r.v["metrics"]["bandwidth_above_range"]
                .as_bool()
                .unwrap_or(false);
            Some(ParetoPoint {
                bw,
                above,
                cross,
                row: (*r).clone(),
            })
        })
        .collect()
}

/// Non-dominated points (higher bandwidth, lower cross error), by ascending bandwidth.
/// Dominance is judged on the values rounded to 4 significant digits (what the tables
/// show), so the same design reached from several specs, equal but for the last bits, is
/// one point: of equal points the first by id is kept.
fn pareto(points: &[ParetoPoint]) -> Vec<ParetoPoint> {
    let r4 = |x: f64| -> f64 { format!("{x:.3e}").parse().unwrap_or(x) };
    let mut p: Vec<(f64, f64, &ParetoPoint)> =
        points.iter().map(|q| (r4(q.bw), r4(q.cross), q)).collect();
    p.sort_by(|a, b| {
        b.0.total_cmp(&a.0)
            .then(a.1.total_cmp(&b.1))
            .then(a.2.row.id.cmp(&b.2.row.id))
    });
    let mut front: Vec<ParetoPoint> = Vec::new();
    let mut best = f64::INFINITY;
    for (_, cross, q) in p {
        if cross < best {
            best = cross;
            front.push(q.clone());
        }
    }
    front.reverse();
    front
}

fn write_text(path: &Path, s: &str) -> Result<PathBuf, SweepError> {
    crate::util::io::write_atomic(path, s.as_bytes())
        .map_err(|e| io_err(path, "cannot write", e))?;
    Ok(path.to_path_buf())
}

fn write_summaries(out: &Path, man: &Manifest, lines: &[Line]) -> Result<Vec<PathBuf>, SweepError> {
    let rows: Vec<Row> = lines
        .iter()
        .map(|(id, _, v)| Row {
            id: id.clone(),
            gyro: v["gyro"].as_str().unwrap_or("").to_string(),
            compensator: v["compensator"].as_str().unwrap_or("").to_string(),
            status: v["status"].as_str().unwrap_or("error").to_string(),
            v: v.clone(),
        })
        .collect();
    let mut files = vec![write_text(&out.join("summary.csv"), &summary_csv(&rows))?];

    let mut md = String::new();
    let count = |rs: &[&Row], s: &str| rs.iter().filter(|r| r.status == s).count();
    let all: Vec<&Row> = rows.iter().collect();
    md += &format!("# Sweep `{}`\n\n", man.sweep);
    let shape: Vec<String> = man
        .axes
        .iter()
        .filter(|(_, n)| *n > 1)
        .map(|(k, n)| format!("{k} {n}"))
        .collect();
    md += &format!(
        "{} specs ({}){}; {} present here: {} met, {} infeasible, {} errors.{}\n\n",
        man.specs,
        if shape.is_empty() {
            "one of each".to_string()
        } else {
            shape.join(" × ")
        },
        man.shard
            .as_ref()
            .map(|s| format!(", shard {s} of them"))
            .unwrap_or_default(),
        rows.len(),
        count(&all, "met"),
        count(&all, "infeasible"),
        count(&all, "error"),
        if man.shard.is_none() && rows.len() < man.specs {
            " **Partial: the sweep is not finished (run it again to resume).**"
        } else {
            ""
        }
    );
    md += "Status `met`: the verifier (exact metrics, closed-loop roots) confirms every \
           requirement of the spec; `infeasible`: the synthesis found no loop within the \
           search bounds that meets them all (the line lists the ones that fail). Full \
           results: `results.jsonl` (one line per spec) and `summary.csv`.\n\n";
    md += "| gyro | specs | met | infeasible | errors |\n|---|---|---|---|---|\n";
    for g in &man.gyros {
        let rs: Vec<&Row> = rows.iter().filter(|r| &r.gyro == g).collect();
        md += &format!(
            "| {g} | {} | {} | {} | {} |\n",
            rs.len(),
            count(&rs, "met"),
            count(&rs, "infeasible"),
            count(&rs, "error")
        );
    }
    md += "\n";

    let xk = man.map.first().cloned();
    let yk = man.map.get(1).cloned();
    for g in &man.gyros {
        let rs: Vec<&Row> = rows.iter().filter(|r| &r.gyro == g).collect();
        let slug = slug(g);
        md += &format!("## {g}\n\n");
        // Feasibility maps.
        let maps: Vec<(String, FeasMap)> = man
            .compensators
            .iter()
            .map(|c| (c.clone(), feasibility(man, &rs, c)))
            .collect();
        let expected = maps
            .first()
            .and_then(|(_, m)| m.cells.first()?.first().map(|c| c.expected))
            .unwrap_or(0);
        md += &format!(
            "### Feasibility: {} × {}\n\n",
            xk.as_deref().unwrap_or("(no swept requirement)"),
            yk.as_deref().unwrap_or("-")
        );
        md += &format!(
            "✓ every spec of the cell met, ✗ none, k/n: k of n met{}; · not run yet; ! errors.\n\n",
            if expected > 1 {
                format!(" (each cell holds {expected} specs: the other axes)")
            } else {
                String::new()
            }
        );
        for (c, m) in &maps {
            md += &format!("Compensator: {c}\n\n");
            md += &format!(
                "| {} ↓ \\ {} → |",
                yk.as_deref().unwrap_or(""),
                xk.as_deref().unwrap_or("")
            );
            for x in &m.xs {
                md += &format!(" {} |", axis_label(*x));
            }
            md += "\n|---|";
            md += &"---|".repeat(m.xs.len());
            md += "\n";
            for (yi, y) in m.ys.iter().enumerate() {
                md += &format!(
                    "| {} |",
                    if yk.is_some() {
                        axis_label(*y)
                    } else {
                        "".into()
                    }
                );
                for c in &m.cells[yi] {
                    md += &format!(" {} |", c.symbol());
                }
                md += "\n";
            }
            md += "\n";
        }
        let fname = format!("{slug}-feasibility.svg");
        files.push(write_text(
            &out.join(&fname),
            &svg_feasibility(g, xk.as_deref(), yk.as_deref(), &maps),
        )?);
        md += &format!("![feasibility map of {g}]({fname})\n\n");

        // Pareto fronts.
        md += "### Pareto front: bandwidth vs cross error at 20 Hz (met designs)\n\n";
        md += "Non-dominated met designs: no other met design has both a higher bandwidth \
               and a lower cross error (main and cross channel of the outputs: compensated \
               where there is a compensator). ≥: bandwidth above the analysed range.\n\n";
        let mut series = Vec::new();
        for c in &man.compensators {
            let pts = met_points(&rs, c);
            let front = pareto(&pts);
            md += &format!(
                "Compensator: {c} ({} met designs, {} on the front)\n\n",
                pts.len(),
                front.len()
            );
            if !front.is_empty() {
                md += "| bandwidth, Hz | cross error 20 Hz, % | K, N·m/rad | T1, s | T2, s | spec |\n";
                md += "|---|---|---|---|---|---|\n";
                for p in &front {
                    md += &format!(
                        "| {}{} | {} | {} | {} | {} | `{}` |\n",
                        if p.above { "≥ " } else { "" },
                        sig(p.bw, 4),
                        sig(p.cross, 4),
                        sig(p.row.f(&["loop", "K"]).unwrap_or(f64::NAN), 4),
                        sig(p.row.f(&["loop", "T1"]).unwrap_or(f64::NAN), 4),
                        sig(p.row.f(&["loop", "T2"]).unwrap_or(f64::NAN), 4),
                        p.row.id
                    );
                }
                md += "\n";
            }
            series.push((c.clone(), pts, front));
        }
        let fname = format!("{slug}-pareto.svg");
        files.push(write_text(&out.join(&fname), &svg_pareto(g, &series))?);
        md += &format!("![Pareto front of {g}]({fname})\n\n");
    }
    files.push(write_text(&out.join("summary.md"), &md)?);
    Ok(files)
}

// ---------------------------------------------------------------------------------------
// SVG (plotters, SVG backend)
// ---------------------------------------------------------------------------------------

fn svg_feasibility(
    gyro: &str,
    xk: Option<&str>,
    yk: Option<&str>,
    maps: &[(String, FeasMap)],
) -> String {
    use plotters::prelude::*;
    let nx = maps.first().map(|(_, m)| m.xs.len()).unwrap_or(1).max(1);
    let ny = maps.first().map(|(_, m)| m.ys.len()).unwrap_or(1).max(1);
    let cw = (520 / nx).clamp(40, 90) as i32;
    let ch = (360 / ny).clamp(28, 60) as i32;
    let (left, top, bottom, right) = (90i32, 60i32, 60i32, 20i32);
    let pw = left + cw * nx as i32 + right;
    let ph = top + ch * ny as i32 + bottom;
    let w = (pw * maps.len().max(1) as i32) as u32;
    let h = ph as u32 + 30;
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, (w, h)).into_drawing_area();
        let _ = root.fill(&WHITE);
        let title = TextStyle::from(("sans-serif", 18).into_font()).color(&BLACK);
        let text = TextStyle::from(("sans-serif", 12).into_font()).color(&BLACK);
        let small = TextStyle::from(("sans-serif", 11).into_font()).color(&BLACK);
        let centered = text.clone().pos(plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Center,
            plotters::style::text_anchor::VPos::Center,
        ));
        let _ = root.draw(&Text::new(
            format!("{gyro}: feasibility (share of specs met)"),
            (10, 8),
            title.clone(),
        ));
        for (k, (comp, m)) in maps.iter().enumerate() {
            let ox = pw * k as i32;
            let oy = 30;
            let _ = root.draw(&Text::new(
                format!("compensator: {comp}"),
                (ox + left, oy + 8),
                text.clone(),
            ));
            for (yi, row) in m.cells.iter().enumerate() {
                for (xi, c) in row.iter().enumerate() {
                    let x0 = ox + left + cw * xi as i32;
                    // y grows upwards: first value at the bottom.
                    let y0 = oy + top + ch * (ny - 1 - yi) as i32;
                    let fill = if c.present == 0 {
                        RGBColor(230, 230, 230)
                    } else if c.errors > 0 {
                        RGBColor(160, 120, 200)
                    } else {
                        let f = c.met as f64 / c.expected.max(1) as f64;
                        // red (none) -> amber -> green (all)
                        let r = (220.0 - 170.0 * f) as u8;
                        let g = (80.0 + 110.0 * f) as u8;
                        RGBColor(r, g, 80)
                    };
                    let _ = root.draw(&Rectangle::new(
                        [(x0, y0), (x0 + cw - 2, y0 + ch - 2)],
                        fill.filled(),
                    ));
                    let _ = root.draw(&Text::new(
                        c.symbol(),
                        (x0 + cw / 2 - 1, y0 + ch / 2 - 1),
                        centered.clone(),
                    ));
                }
            }
            for (xi, x) in m.xs.iter().enumerate() {
                let _ = root.draw(&Text::new(
                    axis_label(*x),
                    (
                        ox + left + cw * xi as i32 + 4,
                        oy + top + ch * ny as i32 + 6,
                    ),
                    small.clone(),
                ));
            }
            if yk.is_some() {
                for (yi, y) in m.ys.iter().enumerate() {
                    let _ = root.draw(&Text::new(
                        axis_label(*y),
                        (ox + 30, oy + top + ch * (ny - 1 - yi) as i32 + ch / 2 - 6),
                        small.clone(),
                    ));
                }
            }
            let _ = root.draw(&Text::new(
                format!("{} →", xk.unwrap_or("(no swept requirement)")),
                (ox + left, oy + top + ch * ny as i32 + 26),
                text.clone(),
            ));
            if let Some(yk) = yk {
                let _ = root.draw(&Text::new(
                    format!("↑ {yk}"),
                    (ox + 4, oy + top - 20),
                    text.clone(),
                ));
            }
        }
        let _ = root.present();
    }
    s
}

type Series = (String, Vec<ParetoPoint>, Vec<ParetoPoint>);

fn svg_pareto(gyro: &str, series: &[Series]) -> String {
    let mut s = String::new();
    draw_pareto(&mut s, gyro, series);
    s
}

fn draw_pareto(s: &mut String, gyro: &str, series: &[Series]) {
    use plotters::prelude::*;
    {
        let root = SVGBackend::with_string(s, (720, 480)).into_drawing_area();
        let _ = root.fill(&WHITE);
        let pts: Vec<&ParetoPoint> = series.iter().flat_map(|(_, p, _)| p.iter()).collect();
        let caption = format!("{gyro}: met designs and Pareto front");
        if pts.is_empty() {
            let _ = root.draw(&Text::new(
                format!("{caption}: no met design"),
                (20, 20),
                ("sans-serif", 18).into_font(),
            ));
            let _ = root.present();
            return;
        }
        let (mut x0, mut x1) = (f64::INFINITY, f64::NEG_INFINITY);
        let (mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY);
        for p in &pts {
            x0 = x0.min(p.bw);
            x1 = x1.max(p.bw);
            let c = p.cross.max(1e-6);
            y0 = y0.min(c);
            y1 = y1.max(c);
        }
        let dx = ((x1 - x0) * 0.05).max(x1.abs() * 0.02).max(1e-9);
        let (x0, x1) = (x0 - dx, x1 + dx);
        let (y0, y1) = (y0 / 1.5, y1 * 6.0); // room for the legend above the points
        let chart = ChartBuilder::on(&root)
            .caption(caption, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, (y0..y1).log_scale());
        let Ok(mut chart) = chart else {
            let _ = root.present();
            return;
        };
        let _ = chart
            .configure_mesh()
            .x_desc("bandwidth (-3 dB, main channel), Hz")
            .y_desc("cross error at 20 Hz, % (log)")
            .draw();
        let colors = [
            RGBColor(31, 119, 180),
            RGBColor(214, 39, 40),
            RGBColor(44, 160, 44),
            RGBColor(148, 103, 189),
        ];
        for (k, (label, all, front)) in series.iter().enumerate() {
            let col = colors[k % colors.len()];
            let _ =
                chart
                    .draw_series(all.iter().map(|p| {
                        Circle::new((p.bw, p.cross.max(1e-6)), 2, col.mix(0.35).filled())
                    }));
            if let Ok(a) = chart.draw_series(LineSeries::new(
                front.iter().map(|p| (p.bw, p.cross.max(1e-6))),
                col.stroke_width(2),
            )) {
                a.label(format!("compensator: {label}"))
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], col.stroke_width(2))
                    });
            }
            let _ = chart.draw_series(
                front
                    .iter()
                    .map(|p| Circle::new((p.bw, p.cross.max(1e-6)), 4, col.filled())),
            );
        }
        let _ = chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperLeft)
            .draw();
        let _ = root.present();
    }
}

// ---------------------------------------------------------------------------------------
// Command line glue (called by main.rs)
// ---------------------------------------------------------------------------------------

/// Default output directory: `results/sweeps/<name>` (a shard: `.../shard-<i>-of-<N>`).
pub fn default_out(def: &SweepDef, shard: Option<Shard>) -> PathBuf {
    let base = Path::new("results").join("sweeps").join(&def.name);
    match shard {
        Some(s) => base.join(format!("shard-{}-of-{}", s.i, s.n)),
        None => base,
    }
}

/// `dtg-synth sweep FILE [--out DIR] [--shard i/N] [--jobs N]`: exit status 0 all specs
/// done, 130 interrupted (resumable), 1 input or output error.
pub fn cli_run(file: &Path, out: Option<&Path>, shard: Option<&str>, jobs: Option<usize>) -> u8 {
    let shard = match shard.map(Shard::parse).transpose() {
        Ok(s) => s,
        Err(m) => {
            eprintln!("error: {m}");
            return 1;
        }
    };
    if jobs == Some(0) {
        eprintln!("error: --jobs must be at least 1");
        return 1;
    }
    let def = match crate::format::yaml::read_sweep(file) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("error: {e}");
            return 1;
        }
    };
    let out = out
        .map(Path::to_path_buf)
        .unwrap_or_else(|| default_out(&def, shard));
    let opts = RunOptions {
        out,
        shard,
        jobs,
        progress: Progress::Auto,
    };
    match run(&def, &opts) {
        Ok(r) => {
            println!(
                "sweep {}: {} of {} specs done ({} resumed, {} run now: {} met, {} infeasible, \
                 {} errors) in {:.1} s, {:.1} syntheses/s on {} threads",
                def.name,
                r.resumed + r.ran,
                r.specs,
                r.resumed,
                r.ran,
                r.met,
                r.infeasible,
                r.errors,
                r.wall_s,
                r.rate(),
                r.threads
            );
            for f in &r.files {
                println!("wrote {}", f.display());
            }
            if r.complete() {
                0
            } else {
                println!("interrupted: run the same command again to resume");
                EXIT_INTERRUPTED
            }
        }
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    }
}

/// `dtg-synth sweep merge DIR... --out DIR [--partial]`: exit status 0, or 1 on error.
pub fn cli_merge(dirs: &[PathBuf], out: &Path, partial: bool) -> u8 {
    match merge(dirs, out, partial) {
        Ok(r) => {
            println!(
                "merged {} directories: {} of {} specs",
                dirs.len(),
                r.present,
                r.specs
            );
            for f in &r.files {
                println!("wrote {}", f.display());
            }
            0
        }
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    }
}
