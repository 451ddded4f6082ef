//! `results.jsonl` and `timings.jsonl` on disk: reading back (with torn-tail recovery),
//! cutting a torn tail, sorting and deduplicating by id, writing atomically.

use super::{io_err, SweepError};
use serde::Serialize;
use serde_json::Value;
use std::fs::{self, File, OpenOptions};
use std::path::{Path, PathBuf};

/// Lines of a JSONL file. Only a torn last line (bytes after the last newline: a run
/// killed in the middle of a write, or a crash before the data reached the disk) is
/// reported, as `torn_at` (the byte offset where the complete lines end); a complete line
/// that is not a JSON object with an `id` is an error (the file is not this tool's, or is
/// damaged): nothing but a torn last line is ever cut.
pub(super) struct Jsonl {
    /// (id, the line without its newline, parsed).
    pub(super) lines: Vec<(String, String, Value)>,
    pub(super) torn_at: Option<u64>,
}

/// Refuse a path that exists and is not a regular file (a symbolic link, a directory, a
/// FIFO, a device): a lock or result file is never followed, truncated or appended to
/// through a link.
pub(super) fn check_regular(path: &Path) -> Result<(), SweepError> {
    match fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_file() => Ok(()),
        Ok(m) => {
            let kind = if m.file_type().is_symlink() {
                "a symbolic link"
            } else if m.is_dir() {
                "a directory"
            } else {
                "not a regular file"
            };
            Err(SweepError::Output(format!(
                "{}: {kind}, not a regular file: refusing to read, follow or write it (remove \
                 it, or use another --out directory)",
                path.display()
            )))
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(io_err(path, "cannot read", e)),
    }
}

/// Open options that never follow a symbolic link at the last component (O_NOFOLLOW:
/// the open fails with ELOOP), on top of [`check_regular`] (which also refuses a link
/// planted before the check, and FIFOs, whose open would block).
fn no_follow() -> OpenOptions {
    let mut o = OpenOptions::new();
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        o.custom_flags(libc::O_NOFOLLOW);
    }
    o
}

/// Open (creating it) the lock file of an output directory, without truncating it or
/// following a link.
pub(super) fn open_lock(path: &Path) -> Result<File, SweepError> {
    check_regular(path)?;
    no_follow()
        .create(true)
        .truncate(false)
        .write(true)
        .open(path)
        .map_err(|e| io_err(path, "cannot create", e))
}

/// `what`: "result" or "timing", for the messages.
pub(super) fn read_jsonl(path: &Path, what: &str) -> Result<Jsonl, SweepError> {
    check_regular(path)?;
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
    let mut torn_at = None;
    let mut pos = 0usize;
    let mut lineno = 0usize;
    while pos < bytes.len() {
        lineno += 1;
        let Some(nl) = bytes[pos..].iter().position(|&b| b == b'\n') else {
            // No newline: a torn last line.
            torn_at = Some(pos as u64);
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
            Some(entry) => lines.push(entry),
            None => {
                return Err(SweepError::Output(format!(
                    "{}:{lineno}: not a {what} line of a sweep: the file is not this tool's, or \
                     is damaged; it is left as it is (move it away, or use another --out \
                     directory)",
                    path.display()
                )))
            }
        }
        pos += nl + 1;
    }
    Ok(Jsonl { lines, torn_at })
}

/// Cut a torn tail off a JSONL file.
pub(super) fn truncate(path: &Path, len: u64) -> Result<(), SweepError> {
    check_regular(path)?;
    let f = no_follow()
        .write(true)
        .open(path)
        .map_err(|e| io_err(path, "cannot open", e))?;
    f.set_len(len)
        .and_then(|_| f.sync_all())
        .map_err(|e| io_err(path, "cannot truncate the torn last line", e))
}

pub(super) fn open_append(path: &Path) -> Result<File, SweepError> {
    check_regular(path)?;
    no_follow()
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
