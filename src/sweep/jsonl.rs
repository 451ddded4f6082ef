//! `results.jsonl` and `timings.jsonl` on disk: reading back (with torn-tail recovery),
//! cutting a torn tail, sorting and deduplicating by id, writing atomically.

use super::{io_err, SweepError};
use crate::util::io::AtomicFile;
use serde::Serialize;
use serde_json::Value;
use std::fs::{self, File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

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

/// The sort key of a sweep's id `{index:06}-{8 hex digits}`: index and hash in one
/// number, in the order of the ids as text. None for anything else.
pub(super) fn id_key(id: &str) -> Option<u64> {
    let (i, h) = id.split_once('-')?;
    if i.len() < 6 || h.len() != 8 || !i.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    if !h
        .bytes()
        .all(|b| b.is_ascii_digit() || (b'a'..=b'f').contains(&b))
    {
        return None;
    }
    let index: u64 = i.parse().ok().filter(|&x| x < (1 << 31))?;
    Some(index << 32 | u64::from_str_radix(h, 16).ok()?)
}

/// One complete line of a JSONL file, as [`scan_jsonl`] hands it over.
pub(super) struct Line<'a> {
    /// 1-based.
    pub(super) lineno: usize,
    pub(super) id: &'a str,
    /// Without its newline.
    pub(super) text: &'a str,
    pub(super) value: Value,
    /// Byte offset of the line in the file.
    pub(super) offset: u64,
}

/// Read a JSONL file line by line, handing each complete line to `f`; returns the byte
/// offset where the complete lines end if a torn last line follows (bytes after the last
/// newline: a run killed in the middle of a write, or a crash before the data reached the
/// disk). A complete line that is not a JSON object with an `id` is an error (the file is
/// not this tool's, or is damaged): nothing but a torn last line is ever cut. A missing
/// file has no lines. `what`: "result" or "timing", for the messages. Memory: one line.
pub(super) fn scan_jsonl(
    path: &Path,
    what: &str,
    mut f: impl FnMut(Line<'_>) -> Result<(), SweepError>,
) -> Result<Option<u64>, SweepError> {
    use std::io::BufRead;
    check_regular(path)?;
    let file = match no_follow().read(true).open(path) {
        Ok(f) => f,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(io_err(path, "cannot read", e)),
    };
    let mut r = std::io::BufReader::with_capacity(1 << 16, file);
    let mut buf = Vec::new();
    let mut offset = 0u64;
    let mut lineno = 0usize;
    loop {
        buf.clear();
        let n = r
            .read_until(b'\n', &mut buf)
            .map_err(|e| io_err(path, "cannot read", e))?;
        if n == 0 {
            return Ok(None);
        }
        if buf.last() != Some(&b'\n') {
            return Ok(Some(offset));
        }
        lineno += 1;
        let raw = &buf[..n - 1];
        let parsed = std::str::from_utf8(raw).ok().and_then(|s| {
            let v = serde_json::from_str::<Value>(s).ok()?;
            v.get("id")?.as_str()?;
            Some((s, v))
        });
        let Some((text, value)) = parsed else {
            return Err(SweepError::Output(format!(
                "{}:{lineno}: not a {what} line of a sweep: the file is not this tool's, or \
                 is damaged; it is left as it is (move it away, or use another --out \
                 directory)",
                path.display()
            )));
        };
        let id = value["id"].as_str().unwrap_or_default().to_string();
        f(Line {
            lineno,
            id: &id,
            text,
            value,
            offset,
        })?;
        offset += n as u64;
    }
}

/// Where each line of a JSONL file is (sort key, offset, length with the newline), from
/// [`scan_jsonl`]: 20 bytes a line, not the line.
pub(super) type LineIndex = Vec<(u64, u64, u32)>;

/// Rewrite a JSONL file (atomically) sorted by id, one line per id. `strict`: an id twice
/// with the same line is kept once, with different lines an error (result lines);
/// otherwise the first line of an id is kept and a line whose id is not a sweep's is
/// dropped (timing lines). A torn last line is left out. Memory: [`LineIndex`].
pub(super) fn sort_jsonl(path: &Path, what: &str, strict: bool) -> Result<(), SweepError> {
    let mut index: LineIndex = Vec::new();
    let mut sorted = true;
    let torn = scan_jsonl(path, what, |l| {
        match id_key(l.id) {
            Some(k) => {
                if index.last().is_some_and(|&(p, _, _)| p >= k) {
                    sorted = false;
                }
                index.push((k, l.offset, l.text.len() as u32 + 1));
            }
            None if strict => {
                return Err(SweepError::Output(format!(
                    "{}:{}: id {:?} is not the id of a sweep's spec",
                    path.display(),
                    l.lineno,
                    l.id
                )))
            }
            None => sorted = false,
        }
        Ok(())
    })?;
    if sorted && torn.is_none() && fs::metadata(path).is_ok() {
        return Ok(());
    }
    index.sort_by_key(|&(k, off, _)| (k, off));
    let mut src = match no_follow().read(true).open(path) {
        Ok(f) => f,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(io_err(path, "cannot read", e)),
    };
    let mut out = AtomicFile::create(path).map_err(|e| io_err(path, "cannot write", e))?;
    let mut last: Option<(u64, Vec<u8>)> = None;
    let mut buf = Vec::new();
    for &(k, off, len) in &index {
        read_at(&mut src, off, len, &mut buf).map_err(|e| io_err(path, "cannot read", e))?;
        if let Some((lk, lt)) = &last {
            if *lk == k {
                if strict && *lt != buf {
                    return Err(SweepError::Output(format!(
                        "{}: two different results for spec {} (results of different \
                         versions or machines mixed?)",
                        path.display(),
                        key_id(k)
                    )));
                }
                continue;
            }
        }
        out.write_all(&buf)
            .map_err(|e| io_err(path, "cannot write", e))?;
        last = Some((k, std::mem::take(&mut buf)));
    }
    out.commit().map_err(|e| io_err(path, "cannot write", e))
}

/// The id of a sort key ([`id_key`]).
pub(super) fn key_id(k: u64) -> String {
    format!("{:06}-{:08x}", k >> 32, k as u32)
}

/// Read `len` bytes at `off`.
pub(super) fn read_at(f: &mut File, off: u64, len: u32, buf: &mut Vec<u8>) -> std::io::Result<()> {
    use std::io::{Read, Seek, SeekFrom};
    buf.resize(len as usize, 0);
    f.seek(SeekFrom::Start(off))?;
    f.read_exact(buf)
}

/// Open a file for reading without following a link.
pub(super) fn open_read(path: &Path) -> Result<Option<File>, SweepError> {
    check_regular(path)?;
    match no_follow().read(true).open(path) {
        Ok(f) => Ok(Some(f)),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(io_err(path, "cannot read", e)),
    }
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

pub(super) fn write_text(path: &Path, s: &str) -> Result<PathBuf, SweepError> {
    crate::util::io::write_atomic(path, s.as_bytes())
        .map_err(|e| io_err(path, "cannot write", e))?;
    Ok(path.to_path_buf())
}
