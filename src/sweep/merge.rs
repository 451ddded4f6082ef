//! `dtg-synth sweep merge`: the outputs of shards (or of any runs of one sweep) joined
//! into the outputs of an unsharded run.
//!
//! Streaming: every input's `results.jsonl` is read line by line (a run leaves it sorted
//! by id; one that is not, e.g. of a run killed by SIGKILL, is read through an index of
//! its lines), the inputs are merged by id as sorted streams, twice (once to check, once
//! to write), and the summaries are written from the merged file as a run writes them.
//! Memory: a line per input, not the sweep.

use super::jsonl::{
    check_regular, id_key, key_id, open_read, read_at, scan_jsonl, write_json, LineIndex,
};
use super::plan::{fnv1a64, IdHash, Manifest};
use super::run::{check_manifest, lock_dir};
use super::summary::write_summaries;
use super::{io_err, SweepError};
use crate::util::io::AtomicFile;
use std::collections::{BTreeMap, BinaryHeap};
use std::fs::{self, File};
use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};

/// What a merge did.
#[derive(Debug, Clone, PartialEq)]
pub struct MergeReport {
    pub specs: usize,
    pub present: usize,
    pub files: Vec<PathBuf>,
}

/// One input file, read in id order: as it is when it is sorted (the usual case), else
/// through the sorted index of its lines.
struct Input {
    path: PathBuf,
    /// Complete lines end here (a torn last line is left out).
    end: u64,
    index: Option<LineIndex>,
}

/// A reader of an [`Input`] in id order: (key, line with its newline).
struct Reader<'a> {
    input: &'a Input,
    file: Option<std::io::BufReader<File>>,
    pos: u64,
    next_in_index: usize,
}

impl<'a> Reader<'a> {
    fn open(input: &'a Input) -> Result<Reader<'a>, SweepError> {
        let file = open_read(&input.path)?.map(|f| std::io::BufReader::with_capacity(1 << 16, f));
        Ok(Reader {
            input,
            file,
            pos: 0,
            next_in_index: 0,
        })
    }

    fn next(&mut self) -> Result<Option<(u64, Vec<u8>)>, SweepError> {
        let path = &self.input.path;
        let Some(f) = self.file.as_mut() else {
            return Ok(None);
        };
        let mut buf = Vec::new();
        if let Some(index) = &self.input.index {
            let Some(&(k, off, len)) = index.get(self.next_in_index) else {
                return Ok(None);
            };
            self.next_in_index += 1;
            read_at(f.get_mut(), off, len, &mut buf).map_err(|e| io_err(path, "cannot read", e))?;
            return Ok(Some((k, buf)));
        }
        loop {
            if self.pos >= self.input.end {
                return Ok(None);
            }
            buf.clear();
            let n = f
                .read_until(b'\n', &mut buf)
                .map_err(|e| io_err(path, "cannot read", e))?;
            if n == 0 || buf.last() != Some(&b'\n') {
                return Ok(None);
            }
            self.pos += n as u64;
            // The lines were checked in the first pass; a timing line without a sweep's id
            // is left out.
            let id = serde_json::from_slice::<serde_json::Value>(&buf[..n - 1])
                .ok()
                .and_then(|v| v.get("id").and_then(|i| i.as_str()).and_then(id_key));
            if let Some(k) = id {
                return Ok(Some((k, std::mem::take(&mut buf))));
            }
        }
    }
}

/// The inputs merged by id: `f(key, line, input)` in id order, every line of every input
/// (equal ids one after the other).
fn merge_sorted(
    inputs: &[Input],
    mut f: impl FnMut(u64, &[u8], usize) -> Result<(), SweepError>,
) -> Result<(), SweepError> {
    let mut readers: Vec<Reader> = inputs.iter().map(Reader::open).collect::<Result<_, _>>()?;
    let mut heap = BinaryHeap::new();
    let mut heads: Vec<Option<Vec<u8>>> = vec![None; readers.len()];
    for (i, r) in readers.iter_mut().enumerate() {
        if let Some((k, line)) = r.next()? {
            heap.push(std::cmp::Reverse((k, i)));
            heads[i] = Some(line);
        }
    }
    while let Some(std::cmp::Reverse((k, i))) = heap.pop() {
        let line = heads[i].take().unwrap_or_default();
        f(k, &line, i)?;
        if let Some((k2, l2)) = readers[i].next()? {
            heap.push(std::cmp::Reverse((k2, i)));
            heads[i] = Some(l2);
        }
    }
    Ok(())
}

/// Scan one input: `check` on every complete line; it becomes an [`Input`] (indexed if
/// its lines are not in id order). Returns the input and whether it had a torn tail.
fn input(
    path: &Path,
    what: &str,
    mut check: impl FnMut(&super::jsonl::Line<'_>) -> Result<(), SweepError>,
) -> Result<(Input, bool), SweepError> {
    let mut index: LineIndex = Vec::new();
    let mut sorted = true;
    let mut end = 0u64;
    let torn = scan_jsonl(path, what, |l| {
        check(&l)?;
        if let Some(k) = id_key(l.id) {
            if index.last().is_some_and(|&(p, _, _)| p > k) {
                sorted = false;
            }
            index.push((k, l.offset, l.text.len() as u32 + 1));
        } else {
            sorted = false;
        }
        end = l.offset + l.text.len() as u64 + 1;
        // Only an unsorted file keeps its index; a sorted one needs the last key alone.
        if sorted && index.len() > 1 {
            index.swap_remove(0);
        }
        Ok(())
    })?;
    let index = if sorted {
        None
    } else {
        // The index lost its first entries while the file looked sorted: rebuild it.
        let mut full: LineIndex = Vec::new();
        scan_jsonl(path, what, |l| {
            if let Some(k) = id_key(l.id) {
                full.push((k, l.offset, l.text.len() as u32 + 1));
            }
            Ok(())
        })?;
        full.sort_by_key(|&(k, off, _)| (k, off));
        Some(full)
    };
    Ok((
        Input {
            path: path.to_path_buf(),
            end,
            index,
        },
        torn.is_some(),
    ))
}

/// Join the outputs of the shards (or of any runs of the same sweep) in `dirs` into `out`:
/// results.jsonl, timings.jsonl, sweep.json and the summaries, identical to those of an
/// unsharded run. Every spec must be present unless `partial`. Problems that do not stop
/// the merge (a shard given twice, a torn last line) go to `warn`, as they are met.
pub fn merge(
    dirs: &[PathBuf],
    out: &Path,
    partial: bool,
    warn: &mut dyn FnMut(&str),
) -> Result<MergeReport, SweepError> {
    if dirs.is_empty() {
        return Err(SweepError::Output(
            "sweep merge: name at least one directory".into(),
        ));
    }
    let (mut man, results, timings) = read_inputs(dirs, out, warn)?;
    man.shard = None;
    man.shard_specs = None;
    man.shard_hash = None;

    let present = check_merged(&results, &man, partial)?;
    // The output directory as a run takes it: its lock (no sweep running there), no link
    // for a result file, and no other sweep's results in it.
    let lock = lock_dir(out)?;
    let rp = out.join("results.jsonl");
    let tp = out.join("timings.jsonl");
    check_regular(&rp)?;
    check_regular(&tp)?;
    check_manifest(out, &man)?;
    write_json(&out.join("sweep.json"), &man)?;
    write_merged(&results, &rp)?;
    write_merged(&timings, &tp)?;
    let mut files = vec![out.join("sweep.json"), rp, tp];
    files.extend(write_summaries(out, &man)?);
    drop(lock);
    Ok(MergeReport {
        specs: man.specs,
        present,
        files,
    })
}

/// The inputs of a merge: the manifest of the first directory (every other one of the same
/// sweep), and each directory's results.jsonl (every line checked) and timings.jsonl.
#[allow(clippy::type_complexity)]
fn read_inputs(
    dirs: &[PathBuf],
    out: &Path,
    warn: &mut dyn FnMut(&str),
) -> Result<(Manifest, Vec<Input>, Vec<Input>), SweepError> {
    let out_real = fs::canonicalize(out).ok();
    let mut man: Option<(Manifest, PathBuf)> = None;
    let mut results: Vec<Input> = Vec::new();
    let mut timings: Vec<Input> = Vec::new();
    let mut shards_seen: BTreeMap<String, PathBuf> = BTreeMap::new();
    for d in dirs {
        if out_real.is_some() && fs::canonicalize(d).ok() == out_real {
            return Err(SweepError::Output(format!(
                "sweep merge: --out {} is one of the directories to merge ({}): merge into \
                 another directory",
                out.display(),
                d.display()
            )));
        }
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
                warn(&format!(
                    "shard {s} given twice ({} and {})",
                    other.display(),
                    d.display()
                ));
            }
        }
        match &man {
            None => man = Some((m.clone(), d.clone())),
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
        let mut ids = IdHash::default();
        let mut lines = 0usize;
        let (inp, torn) = input(&rp, "result", |l| {
            check_line(l.id, &l.value, m.specs).map_err(|what| {
                SweepError::Output(format!(
                    "{}:{}: spec {} is not one of the sweep `{}` ({} specs{}): {what}",
                    rp.display(),
                    l.lineno,
                    l.id,
                    m.sweep,
                    m.specs,
                    m.shard
                        .as_ref()
                        .map(|s| format!(", shard {s}"))
                        .unwrap_or_default()
                ))
            })?;
            ids.add(l.id);
            lines += 1;
            Ok(())
        })?;
        if torn {
            warn(&format!(
                "{}: ignoring a torn last line (run the shard again to finish it)",
                rp.display()
            ));
        }
        // A complete shard holds the specs of its shard: the hash of its ids says so.
        if let (Some(n), Some(h), None) = (m.shard_specs, &m.shard_hash, &inp.index) {
            if lines == n && &ids.hex() != h {
                return Err(SweepError::Output(format!(
                    "{}: its {n} specs are not those of shard {} of the sweep `{}` (the hash \
                     of their ids is not its sweep.json's shard_hash)",
                    rp.display(),
                    m.shard.as_deref().unwrap_or("?"),
                    m.sweep
                )));
            }
        }
        results.push(inp);
        timings.push(input(&d.join("timings.jsonl"), "timing", |_| Ok(()))?.0);
    }
    let (man, _) = man.expect("at least one directory");
    Ok((man, results, timings))
}

/// First pass over the merged inputs: one line per spec, the same for every input that has
/// it; every spec present unless `partial`, and then the ids those of the sweep. Returns
/// the number of specs present.
fn check_merged(results: &[Input], man: &Manifest, partial: bool) -> Result<usize, SweepError> {
    let mut last: Option<(u64, Vec<u8>)> = None;
    let mut present = 0usize;
    let mut ids = IdHash::default();
    let mut missing: Vec<u64> = Vec::new();
    let mut missing_count = 0usize;
    let mut expect = 0u64; // next index
    merge_sorted(results, |k, line, _| {
        if let Some((lk, lt)) = &last {
            if *lk == k {
                if lt.as_slice() != line {
                    return Err(SweepError::Output(format!(
                        "merged results: two different results for spec {} (results of \
                         different versions or machines mixed?)",
                        key_id(k)
                    )));
                }
                return Ok(());
            }
            if lk >> 32 == k >> 32 {
                return Err(SweepError::Output(format!(
                    "sweep merge: specs {} and {} have the same index: the directories hold \
                     results of different sweeps",
                    key_id(*lk),
                    key_id(k)
                )));
            }
        }
        let index = k >> 32;
        for i in expect..index {
            missing_count += 1;
            if missing.len() < 5 {
                missing.push(i);
            }
        }
        expect = index + 1;
        present += 1;
        ids.add(&key_id(k));
        last = Some((k, line.to_vec()));
        Ok(())
    })?;
    for i in expect..man.specs as u64 {
        missing_count += 1;
        if missing.len() < 5 {
            missing.push(i);
        }
    }
    if present == man.specs && ids.hex() != man.sweep_hash {
        return Err(SweepError::Output(format!(
            "sweep merge: the ids of the results are not those of the sweep `{}` (its \
             sweep.json's sweep_hash {}): results of another sweep mixed in",
            man.sweep, man.sweep_hash
        )));
    }
    if present < man.specs && !partial {
        let list: Vec<String> = missing.iter().map(|i| i.to_string()).collect();
        return Err(SweepError::Output(format!(
            "sweep merge: {} of {} specs missing (indices {}{}): a shard is missing or \
             unfinished; run it (again: it resumes), or merge with --partial",
            missing_count,
            man.specs,
            list.join(", "),
            if missing_count > 5 { ", ..." } else { "" }
        )));
    }
    Ok(present)
}

/// Second pass: the inputs merged into `path`, one line per id (the first).
fn write_merged(inputs: &[Input], path: &Path) -> Result<(), SweepError> {
    let mut out = AtomicFile::create(path).map_err(|e| io_err(path, "cannot write", e))?;
    let mut last: Option<u64> = None;
    merge_sorted(inputs, |k, line, _| {
        if last != Some(k) {
            out.write_all(line)
                .map_err(|e| io_err(path, "cannot write", e))?;
            last = Some(k);
        }
        Ok(())
    })?;
    out.commit().map_err(|e| io_err(path, "cannot write", e))
}

/// A result line's id against the sweep: `{index:06}-{hash}` with `index` the line's own,
/// below the number of specs, and `hash` that of its inputs (as `plan::items` computes
/// it). That a complete shard holds its own specs is checked on the hash of its ids.
fn check_line(id: &str, v: &serde_json::Value, specs: usize) -> Result<(), LineError> {
    let index = v
        .get("index")
        .and_then(|i| i.as_u64())
        .ok_or(LineError::NoIndex)? as usize;
    if index >= specs {
        return Err(LineError::IndexOutOfRange(index));
    }
    let inputs = v.get("inputs").ok_or(LineError::NoInputs)?;
    let text = serde_json::to_string(inputs).unwrap_or_default();
    let h = fnv1a64(text.as_bytes());
    if id != format!("{index:06}-{:08x}", (h >> 32) as u32) {
        return Err(LineError::IdMismatch);
    }
    Ok(())
}

/// Why a result line is not one of the sweep's specs ([`check_line`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum LineError {
    NoIndex,
    IndexOutOfRange(usize),
    NoInputs,
    /// The id is not that of the line's index and inputs.
    IdMismatch,
}

impl std::fmt::Display for LineError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LineError::NoIndex => f.write_str("no index"),
            LineError::IndexOutOfRange(i) => write!(f, "index {i} out of range"),
            LineError::NoInputs => f.write_str("no inputs"),
            LineError::IdMismatch => f.write_str("the id is not that of its index and inputs"),
        }
    }
}
