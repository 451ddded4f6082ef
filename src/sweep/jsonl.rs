//! `results.jsonl` and `timings.jsonl` on disk: reading back (with torn-tail recovery),
//! cutting a torn tail, sorting and deduplicating by id, writing atomically.

use super::{io_err, SweepError};
use serde::Serialize;
use serde_json::Value;
use std::fs::{self, File, OpenOptions};
use std::path::{Path, PathBuf};

/// Lines of a JSONL file. A torn tail (bytes after the last newline, or trailing lines
/// that are not JSON objects with an `id`: a crash before the data reached the disk) is
/// reported as `torn_at` (byte offset where the valid part ends). An invalid line followed
/// by valid ones is an error.
pub(super) struct Jsonl {
    /// (id, the line without its newline, parsed).
    pub(super) lines: Vec<(String, String, Value)>,
    pub(super) torn_at: Option<u64>,
}

pub(super) fn read_jsonl(path: &Path, strict: bool) -> Result<Jsonl, SweepError> {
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
pub(super) fn truncate(path: &Path, len: u64) -> Result<(), SweepError> {
    let f = OpenOptions::new()
        .write(true)
        .open(path)
        .map_err(|e| io_err(path, "cannot open", e))?;
    f.set_len(len)
        .and_then(|_| f.sync_all())
        .map_err(|e| io_err(path, "cannot truncate the torn last line", e))
}

pub(super) fn open_append(path: &Path) -> Result<File, SweepError> {
    OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
        .map_err(|e| io_err(path, "cannot open for appending", e))
}

pub(super) fn write_json<T: Serialize>(path: &Path, v: &T) -> Result<(), SweepError> {
    let mut s = serde_json::to_string_pretty(v)
        .map_err(|e| SweepError::Output(format!("{}: {e}", path.display())))?;
    s.push('\n');
    crate::util::io::write_atomic(path, s.as_bytes()).map_err(|e| io_err(path, "cannot write", e))
}

pub(super) type Line = (String, String, Value);

/// Sorted by id; an id twice with the same line kept once, with different lines an error.
pub(super) fn dedup_sorted(mut lines: Vec<Line>, path: &Path) -> Result<Vec<Line>, SweepError> {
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

pub(super) fn dedup_sorted_lenient(mut lines: Vec<Line>) -> Vec<Line> {
    lines.sort_by(|a, b| a.0.cmp(&b.0));
    lines.dedup_by(|a, b| a.0 == b.0);
    lines
}

pub(super) fn write_lines(path: &Path, lines: &[Line]) -> Result<(), SweepError> {
    let mut s = String::new();
    for (_, l, _) in lines {
        s.push_str(l);
        s.push('\n');
    }
    crate::util::io::write_atomic(path, s.as_bytes()).map_err(|e| io_err(path, "cannot write", e))
}

pub(super) fn write_text(path: &Path, s: &str) -> Result<PathBuf, SweepError> {
    crate::util::io::write_atomic(path, s.as_bytes())
        .map_err(|e| io_err(path, "cannot write", e))?;
    Ok(path.to_path_buf())
}
