//! `dtg-synth sweep merge`: the outputs of shards (or of any runs of one sweep) joined
//! into the outputs of an unsharded run.

use super::jsonl::{dedup_sorted, dedup_sorted_lenient, read_jsonl, write_json, write_lines, Line};
use super::plan::Manifest;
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
                warn(&format!(
                    "shard {s} given twice ({} and {})",
                    other.display(),
                    d.display()
                ));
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
            warn(&format!(
                "{}: ignoring a torn last line (run the shard again to finish it)",
                rp.display()
            ));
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
