//! `dtg-synth sweep merge`: the outputs of shards (or of any runs of one sweep) joined
//! into the outputs of an unsharded run.

use super::jsonl::{
    check_regular, dedup_sorted, dedup_sorted_lenient, read_jsonl, write_json, write_lines, Line,
};
use super::plan::{fnv1a64, Manifest, Shard};
use super::run::{check_manifest, lock_dir};
use super::summary::write_summaries;
use super::{io_err, SweepError};
use std::collections::{BTreeMap, HashSet};
use std::fs;
use std::path::{Path, PathBuf};

/// What a merge did.
#[derive(Debug, Clone, PartialEq)]
pub struct MergeReport {
    pub specs: usize,
    pub present: usize,
    pub files: Vec<PathBuf>,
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
    let out_real = fs::canonicalize(out).ok();
    let mut man: Option<(Manifest, PathBuf)> = None;
    let mut lines: Vec<Line> = Vec::new();
    let mut timings: Vec<Line> = Vec::new();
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
        let r = read_jsonl(&rp, "result")?;
        if r.torn_at.is_some() {
            warn(&format!(
                "{}: ignoring a torn last line (run the shard again to finish it)",
                rp.display()
            ));
        }
        check_lines(&rp, &r.lines, &m)?;
        lines.extend(r.lines);
        timings.extend(read_jsonl(&d.join("timings.jsonl"), "timing")?.lines);
    }
    let (mut man, _) = man.expect("at least one directory");
    man.shard = None;
    let lines = dedup_sorted(lines, Path::new("merged results"))?;
    check_ids(&lines, &man)?;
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
    // The output directory as a run takes it: its lock (no sweep running there), no link
    // for a result file, and no other sweep's results in it.
    let lock = lock_dir(out)?;
    let rp = out.join("results.jsonl");
    let tp = out.join("timings.jsonl");
    check_regular(&rp)?;
    check_regular(&tp)?;
    check_manifest(out, &man)?;
    write_json(&out.join("sweep.json"), &man)?;
    write_lines(&rp, &lines)?;
    write_lines(&tp, &dedup_sorted_lenient(timings))?;
    let mut files = vec![out.join("sweep.json"), rp, tp];
    files.extend(write_summaries(out, &man, &lines)?);
    drop(lock);
    Ok(MergeReport {
        specs: man.specs,
        present,
        files,
    })
}

/// A result line's id against the sweep: `{index:06}-{hash}` with `index` the line's own,
/// below the number of specs (and in the shard of its directory), and `hash` that of its
/// inputs (as `plan::items` computes it).
fn check_line(
    id: &str,
    v: &serde_json::Value,
    specs: usize,
    shard: Option<Shard>,
) -> Result<(), String> {
    let index = v.get("index").and_then(|i| i.as_u64()).ok_or("no index")? as usize;
    if index >= specs {
        return Err(format!("index {index} out of range"));
    }
    if let Some(s) = shard.filter(|s| !s.contains(index)) {
        return Err(format!("index {index} is not in shard {}", s.label()));
    }
    let inputs = v.get("inputs").ok_or("no inputs")?;
    let text = serde_json::to_string(inputs).unwrap_or_default();
    let h = fnv1a64(text.as_bytes());
    if id != format!("{index:06}-{:08x}", (h >> 32) as u32) {
        return Err("the id is not that of its index and inputs".into());
    }
    Ok(())
}

/// Every line of `path` (of the directory of manifest `m`) against the sweep ([`check_line`]).
fn check_lines(path: &Path, lines: &[Line], m: &Manifest) -> Result<(), SweepError> {
    let shard = m.shard.as_deref().and_then(|s| Shard::parse(s).ok());
    for (n, (id, _, v)) in lines.iter().enumerate() {
        if let Err(what) = check_line(id, v, m.specs, shard) {
            return Err(SweepError::Output(format!(
                "{}:{}: spec {id} is not one of the sweep `{}` ({} specs{}): {what}",
                path.display(),
                n + 1,
                m.sweep,
                m.specs,
                m.shard
                    .as_ref()
                    .map(|s| format!(", shard {s}"))
                    .unwrap_or_default()
            )));
        }
    }
    Ok(())
}

/// The merged lines (sorted by id) against the sweep: one per index, and when every spec
/// is present, the hash of all the ids is the manifest's `sweep_hash`.
fn check_ids(lines: &[Line], man: &Manifest) -> Result<(), SweepError> {
    // One line per spec: two different ids for one index are two sweeps mixed.
    for w in lines.windows(2) {
        let (a, b) = (&w[0].0, &w[1].0);
        if a.split('-').next() == b.split('-').next() {
            return Err(SweepError::Output(format!(
                "sweep merge: specs {a} and {b} have the same index: the directories hold \
                 results of different sweeps"
            )));
        }
    }
    let ids: Vec<&str> = lines.iter().map(|(id, _, _)| id.as_str()).collect();
    if ids.len() == man.specs
        && format!("{:016x}", fnv1a64(ids.join("\n").as_bytes())) != man.sweep_hash
    {
        return Err(SweepError::Output(format!(
            "sweep merge: the ids of the results are not those of the sweep `{}` (its \
             sweep.json's sweep_hash {}): results of another sweep mixed in",
            man.sweep, man.sweep_hash
        )));
    }
    Ok(())
}
