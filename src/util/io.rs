//! Output files are written atomically: a temporary file in the same directory, flushed to
//! disk (fsync), then renamed over the target. A reader never sees a partial file, and an
//! interrupted run leaves either the old file or the new one. [`write_all_atomic_with`]
//! can leave out the fsync calls ([`Durability::Unsynced`]) for outputs a rerun
//! regenerates: still atomic, only not durable across a power loss.

use std::fs::{self, File};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

static COUNTER: AtomicU64 = AtomicU64::new(0);

/// Prefix of every temporary file this tool creates: `<prefix><file name>.<pid>.<random>`.
/// Cleaning up after a killed run removes only names with this prefix.
pub const TEMP_PREFIX: &str = ".dtg-synth-tmp.";

/// A hard-to-guess suffix: the process id, a per-process counter and a hash of the clock,
/// so another user cannot plant a file (or a link) at the name before it is created.
fn temp_suffix() -> String {
    use std::hash::{BuildHasher, Hasher};
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let mut h = std::collections::hash_map::RandomState::new().build_hasher();
    h.write_u64(n);
    if let Ok(t) = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH) {
        h.write_u128(t.as_nanos());
    }
    format!("{}.{}.{:016x}", std::process::id(), n, h.finish())
}

/// Create a new file for writing, never opening an existing one: `create_new` (O_CREAT |
/// O_EXCL) fails on any existing path, a symbolic link included, so nothing is followed.
/// Mode 0644 before the umask.
pub fn create_exclusive(path: &Path) -> std::io::Result<File> {
    let mut o = fs::OpenOptions::new();
    o.write(true).create_new(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        o.mode(0o644);
    }
    o.open(path)
}

/// Write `bytes` to `path` atomically (temp file in the same directory, fsync, rename).
/// The parent directory must exist. The temporary file is created exclusively with an
/// unpredictable name ([`create_exclusive`]); the rename replaces `path` itself, never the
/// target of a link at `path`. On any error the temporary file is removed and the target
/// is left untouched.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let (tmp, dir) = temp_path(path)?;
    let mut f = create_exclusive(&tmp)?;
    let result = (|| {
        f.write_all(bytes)?;
        f.sync_all()?;
        fs::rename(&tmp, path)?;
        // Make the rename itself durable (best effort: not every platform can open a
        // directory for syncing).
        if let Ok(d) = File::open(&dir) {
            let _ = d.sync_all();
        }
        Ok(())
    })();
    drop(f);
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}

/// Whether `a` and `b` name the same existing file: the same (device, inode) after
/// following links, or the same canonical path. A path that does not exist is no file.
pub fn same_file(a: &Path, b: &Path) -> bool {
    let (Ok(ma), Ok(mb)) = (fs::metadata(a), fs::metadata(b)) else {
        return false;
    };
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if (ma.dev(), ma.ino()) == (mb.dev(), mb.ino()) {
            return true;
        }
    }
    let _ = (ma, mb);
    matches!((fs::canonicalize(a), fs::canonicalize(b)), (Ok(x), Ok(y)) if x == y)
}

/// The first output that is one of the inputs ([`same_file`]): (output, input). A run
/// must refuse it before writing anything, or it would replace what it reads.
pub fn output_overwriting_input<'a>(
    inputs: &[&'a Path],
    outputs: &'a [PathBuf],
) -> Option<(&'a Path, &'a Path)> {
    outputs.iter().find_map(|o| {
        inputs
            .iter()
            .find(|i| same_file(o, i))
            .map(|i| (o.as_path(), *i))
    })
}

/// An output file that is one of the command's input files ([`refuse_overwriting_inputs`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OverwriteError {
    pub output: PathBuf,
    pub input: PathBuf,
}

impl std::fmt::Display for OverwriteError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}: refusing to write this output: it is the input file {} (choose another \
             --out)",
            self.output.display(),
            self.input.display()
        )
    }
}

impl std::error::Error for OverwriteError {}

/// The check every command makes before writing anything: no output file may be one of
/// its input files ([`same_file`]: the same inode, through links, or the same canonical
/// path). Outputs that do not exist yet are never inputs.
pub fn refuse_overwriting_inputs(
    inputs: &[&Path],
    outputs: &[PathBuf],
) -> Result<(), OverwriteError> {
    match output_overwriting_input(inputs, outputs) {
        Some((o, i)) => Err(OverwriteError {
            output: o.to_path_buf(),
            input: i.to_path_buf(),
        }),
        None => Ok(()),
    }
}

/// `create_dir_all`, with an error that names what is in the way when a path component
/// exists and is not a folder (the bare "File exists" / "Not a directory" name neither).
pub fn create_dir_all(dir: &Path) -> std::io::Result<()> {
    fs::create_dir_all(dir).map_err(|e| {
        let blocker = dir
            .ancestors()
            .filter(|a| !a.as_os_str().is_empty())
            .find(|a| fs::metadata(a).is_ok_and(|m| !m.is_dir()));
        match blocker {
            Some(b) => std::io::Error::new(
                e.kind(),
                format!("{} exists and is not a folder ({e})", b.display()),
            ),
            None => e,
        }
    })
}

/// Why [`write_files_into`] wrote nothing (or, for a late rename, not everything).
#[derive(Debug)]
pub enum WriteFilesError {
    /// An output is one of the inputs: nothing written.
    Overwrite(OverwriteError),
    /// The folder could not be created: nothing written.
    CreateDir { dir: PathBuf, error: std::io::Error },
    /// A file could not be written ([`write_all_atomic`]).
    Write(WriteAllError),
}

impl std::fmt::Display for WriteFilesError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Overwrite(e) => e.fmt(f),
            Self::CreateDir { dir, error } => {
                write!(f, "{}: cannot create: {error}", dir.display())
            }
            Self::Write(e) => write!(f, "{}: cannot write: {e}", e.path.display()),
        }
    }
}

impl std::error::Error for WriteFilesError {}

/// Write `files` (name in `dir`, bytes) into `dir`, created if missing, all or none
/// ([`write_all_atomic`]), after checking that none of them is one of `inputs`
/// ([`refuse_overwriting_inputs`]). The paths written, in order.
pub fn write_files_into(
    dir: &Path,
    inputs: &[&Path],
    files: &[(String, Vec<u8>)],
) -> Result<Vec<PathBuf>, WriteFilesError> {
    let list: Vec<(PathBuf, &[u8])> = files
        .iter()
        .map(|(n, b)| (dir.join(n), b.as_slice()))
        .collect();
    let paths: Vec<PathBuf> = list.iter().map(|(p, _)| p.clone()).collect();
    refuse_overwriting_inputs(inputs, &paths).map_err(WriteFilesError::Overwrite)?;
    create_dir_all(dir).map_err(|error| WriteFilesError::CreateDir {
        dir: dir.to_path_buf(),
        error,
    })?;
    write_all_atomic(&list).map_err(WriteFilesError::Write)?;
    Ok(paths)
}

/// Why [`write_all_atomic`] failed: the file, the error, and the files already replaced
/// by new versions (empty unless a rename failed after others succeeded: then those are
/// new and the rest are as before).
#[derive(Debug)]
pub struct WriteAllError {
    pub path: PathBuf,
    pub error: std::io::Error,
    pub replaced: Vec<PathBuf>,
}

impl std::fmt::Display for WriteAllError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.error)?;
        if !self.replaced.is_empty() {
            let names: Vec<String> = self
                .replaced
                .iter()
                .map(|p| p.display().to_string())
                .collect();
            write!(
                f,
                " (already replaced by their new versions: {}; every other output is \
                 the previous run's, stale)",
                names.join(", ")
            )?;
        }
        Ok(())
    }
}

/// How far [`write_all_atomic_with`] goes to make the files it writes survive a crash of
/// the machine. Both are atomic for readers and for the process: a reader never sees a
/// partial file, and a killed or failing run leaves every target either as before or
/// new (see [`write_all_atomic_with`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Durability {
    /// Each temporary file is fsync'd before the renames and each folder after them: once
    /// the call returns the new files are on disk, and a power loss at any time leaves
    /// each target old or new. One device flush per file (milliseconds each on common
    /// disks).
    Synced,
    /// No fsync: the data reaches the disk when the kernel writes it back (seconds later).
    /// A power loss (or kernel crash) before that can leave a target old, new, or empty,
    /// depending on the file system. For outputs that are a pure function of their inputs
    /// (a synthesis's design file and report), which a rerun regenerates byte for byte.
    Unsynced,
}

/// Write several files as one: every file to its own exclusive temporary file in its
/// folder ([`create_exclusive`], fsync), and only when all were written, each renamed
/// into place. A failure while writing (a full disk, a quota) removes every temporary
/// file and leaves every target as before; a target that is a directory is refused before
/// anything is written. Only a rename failing after others succeeded (the folder changed
/// under the run) leaves a mix, which the error lists. [`Durability::Synced`].
pub fn write_all_atomic(files: &[(PathBuf, &[u8])]) -> Result<(), WriteAllError> {
    write_all_atomic_with(files, Durability::Synced)
}

/// [`write_all_atomic`] with the given [`Durability`] (the fsync calls are all it changes).
pub fn write_all_atomic_with(
    files: &[(PathBuf, &[u8])],
    durability: Durability,
) -> Result<(), WriteAllError> {
    let pieces: Vec<(PathBuf, Vec<&[u8]>)> =
        files.iter().map(|(p, b)| (p.clone(), vec![*b])).collect();
    write_pieces_atomic_with(&pieces, durability)
}

/// [`write_all_atomic_with`] of files each given as pieces written one after the other
/// (a file's bytes are their concatenation, never joined in memory).
pub fn write_pieces_atomic_with(
    files: &[(PathBuf, Vec<&[u8]>)],
    durability: Durability,
) -> Result<(), WriteAllError> {
    let synced = durability == Durability::Synced;
    let fail = |path: &Path, error: std::io::Error| WriteAllError {
        path: path.to_path_buf(),
        error,
        replaced: Vec::new(),
    };
    for (path, _) in files {
        if fs::symlink_metadata(path).is_ok_and(|m| m.is_dir()) {
            let e = std::io::Error::new(
                std::io::ErrorKind::IsADirectory,
                "is a directory, not a file",
            );
            return Err(fail(path, e));
        }
    }
    let cleanup = |temps: &[(PathBuf, &Path)]| {
        for (t, _) in temps {
            let _ = fs::remove_file(t);
        }
    };
    // Every temporary file written (in parallel: a report's ten files are written in
    // about half the time on two cores); a temporary file that could not be written whole
    // is removed at once, the others when any failed.
    let written: Vec<std::io::Result<PathBuf>> = {
        use rayon::prelude::*;
        files
            .par_iter()
            .map(|(path, pieces)| {
                let (tmp, _) = temp_path(path)?;
                let mut f = create_exclusive(&tmp)?;
                let w = pieces.iter().try_for_each(|b| f.write_all(b));
                let w = if synced {
                    w.and_then(|_| f.sync_all())
                } else {
                    w
                };
                match w {
                    Ok(()) => Ok(tmp),
                    Err(e) => {
                        let _ = fs::remove_file(&tmp);
                        Err(e)
                    }
                }
            })
            .collect()
    };
    let mut temps: Vec<(PathBuf, &Path)> = Vec::new();
    let mut first_error = None;
    for ((path, _), w) in files.iter().zip(written) {
        match w {
            Ok(tmp) => temps.push((tmp, path.as_path())),
            Err(e) => {
                first_error.get_or_insert((path, e));
            }
        }
    }
    if let Some((path, e)) = first_error {
        cleanup(&temps);
        return Err(fail(path, e));
    }
    let mut replaced = Vec::new();
    for (i, (tmp, path)) in temps.iter().enumerate() {
        if let Err(error) = fs::rename(tmp, path) {
            cleanup(&temps[i..]);
            return Err(WriteAllError {
                path: path.to_path_buf(),
                error,
                replaced,
            });
        }
        replaced.push(path.to_path_buf());
    }
    let mut dirs: Vec<PathBuf> = files.iter().map(|(p, _)| parent_dir(p)).collect();
    dirs.dedup();
    if !synced {
        dirs.clear();
    }
    for d in dirs {
        if let Ok(d) = File::open(&d) {
            let _ = d.sync_all();
        }
    }
    Ok(())
}

fn parent_dir(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// A fresh temporary name beside `path` (and its folder).
fn temp_path(path: &Path) -> std::io::Result<(PathBuf, PathBuf)> {
    let file_name = path.file_name().ok_or_else(|| {
        std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            format!("{}: not a file path", path.display()),
        )
    })?;
    let dir = parent_dir(path);
    let tmp = dir.join(format!(
        "{TEMP_PREFIX}{}.{}",
        file_name.to_string_lossy(),
        temp_suffix()
    ));
    Ok((tmp, dir))
}

/// Temporary files in `dir` left by a run of this tool that was killed mid-write: names
/// with [`TEMP_PREFIX`] whose process is gone (checked in `/proc`; where there is no
/// `/proc`, nothing is taken for stale). Regular files only; a user's files, and the temp
/// files of a live process, are never listed.
pub fn stale_temp_files(dir: &Path) -> Vec<PathBuf> {
    let Ok(rd) = fs::read_dir(dir) else {
        return Vec::new();
    };
    let proc_fs = Path::new("/proc/self").exists();
    let mut v: Vec<PathBuf> = rd
        .flatten()
        .filter(|e| e.file_type().is_ok_and(|t| t.is_file()))
        .filter(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            let Some(rest) = name.strip_prefix(TEMP_PREFIX) else {
                return false;
            };
            // <file name>.<pid>.<n>.<hex>
            let parts: Vec<&str> = rest.rsplitn(4, '.').collect();
            let [hex, n, pid, _name] = parts[..] else {
                return false;
            };
            let well_formed = hex.len() == 16
                && hex.chars().all(|c| c.is_ascii_hexdigit())
                && n.parse::<u64>().is_ok();
            match pid.parse::<u32>() {
                Ok(pid) if well_formed && proc_fs && pid != std::process::id() => {
                    !Path::new(&format!("/proc/{pid}")).exists()
                }
                _ => false,
            }
        })
        .map(|e| e.path())
        .collect();
    v.sort();
    v
}

/// A file written piece by piece and put in place atomically, as [`write_atomic`]: the
/// pieces go to an exclusive temporary file beside `path` (buffered), and
/// [`AtomicFile::commit`] flushes it, fsyncs it and renames it over `path`. Dropped
/// without a commit (an error on the way), the temporary file is removed and `path` is
/// untouched. For outputs too large to build in memory.
pub struct AtomicFile {
    tmp: PathBuf,
    path: PathBuf,
    dir: PathBuf,
    out: Option<std::io::BufWriter<File>>,
}

impl AtomicFile {
    pub fn create(path: &Path) -> std::io::Result<AtomicFile> {
        let (tmp, dir) = temp_path(path)?;
        let f = create_exclusive(&tmp)?;
        Ok(AtomicFile {
            tmp,
            path: path.to_path_buf(),
            dir,
            out: Some(std::io::BufWriter::with_capacity(1 << 16, f)),
        })
    }

    /// Flush, fsync, rename into place.
    pub fn commit(mut self) -> std::io::Result<()> {
        let Some(w) = self.out.take() else {
            return Ok(());
        };
        let f = w.into_inner().map_err(|e| e.into_error())?;
        f.sync_all()?;
        drop(f);
        fs::rename(&self.tmp, &self.path)?;
        if let Ok(d) = File::open(&self.dir) {
            let _ = d.sync_all();
        }
        Ok(())
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match &mut self.out {
            Some(w) => w.write(buf),
            None => Err(std::io::Error::other("already committed")),
        }
    }
    fn write_all(&mut self, buf: &[u8]) -> std::io::Result<()> {
        match &mut self.out {
            Some(w) => w.write_all(buf),
            None => Err(std::io::Error::other("already committed")),
        }
    }
    fn flush(&mut self) -> std::io::Result<()> {
        match &mut self.out {
            Some(w) => w.flush(),
            None => Ok(()),
        }
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.out.take().is_some() {
            let _ = fs::remove_file(&self.tmp);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_and_replaces_without_leftovers() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.txt");
        write_atomic(&p, b"one").unwrap();
        write_atomic(&p, b"two").unwrap();
        assert_eq!(fs::read_to_string(&p).unwrap(), "two");
        let names: Vec<_> = fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(names.len(), 1, "no temporary files left behind");
    }

    #[cfg(unix)]
    #[test]
    fn a_link_is_never_followed() {
        let dir = tempfile::tempdir().unwrap();
        let victim = dir.path().join("victim");
        fs::write(&victim, "keep").unwrap();
        // a link planted where a temp file would go is refused, not opened
        let planted = dir.path().join("planted");
        std::os::unix::fs::symlink(&victim, &planted).unwrap();
        let e = create_exclusive(&planted).unwrap_err();
        assert_eq!(e.kind(), std::io::ErrorKind::AlreadyExists);
        // a link at the target itself is replaced, its target untouched
        let out = dir.path().join("out.txt");
        std::os::unix::fs::symlink(&victim, &out).unwrap();
        write_atomic(&out, b"new").unwrap();
        assert_eq!(fs::read_to_string(&victim).unwrap(), "keep");
        assert_eq!(fs::read_to_string(&out).unwrap(), "new");
        assert!(!fs::symlink_metadata(&out).unwrap().file_type().is_symlink());
    }

    #[cfg(target_os = "linux")]
    #[test]
    fn only_own_temp_files_of_dead_processes_are_stale() {
        let dir = tempfile::tempdir().unwrap();
        // pid 2^22 + 1 is above Linux's pid_max limit: never a live process
        let dead = format!("{TEMP_PREFIX}design.yaml.4194305.0.00000000000000ab");
        let live = format!(
            "{TEMP_PREFIX}design.yaml.{}.0.00000000000000ab",
            std::process::id()
        );
        for n in [
            dead.as_str(),
            live.as_str(),
            ".design.yaml.tmp.1.0",
            ".notes.tmp.x",
        ] {
            fs::write(dir.path().join(n), "x").unwrap();
        }
        assert_eq!(stale_temp_files(dir.path()), [dir.path().join(&dead)]);
    }

    #[test]
    fn several_files_all_or_none() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b) = (dir.path().join("a"), dir.path().join("b"));
        write_all_atomic(&[(a.clone(), b"1"), (b.clone(), b"2")]).unwrap();
        // a directory among the targets: refused before anything is replaced
        let d = dir.path().join("d");
        fs::create_dir(&d).unwrap();
        let e = write_all_atomic(&[(a.clone(), b"x"), (d.clone(), b"y")]).unwrap_err();
        assert_eq!(e.path, d);
        assert!(e.replaced.is_empty());
        assert_eq!(fs::read_to_string(&a).unwrap(), "1");
        assert_eq!(
            fs::read_dir(dir.path()).unwrap().count(),
            3,
            "no temp file left"
        );
        assert!(same_file(&a, &dir.path().join(".").join("a")));
        assert!(!same_file(&a, &b) && !same_file(&a, &dir.path().join("none")));
    }

    #[test]
    fn unsynced_is_as_atomic() {
        // Durability changes only the fsync calls: the same files, the same refusal, no
        // temp file left either way.
        for d in [Durability::Synced, Durability::Unsynced] {
            let dir = tempfile::tempdir().unwrap();
            let (a, b) = (dir.path().join("a"), dir.path().join("b"));
            write_all_atomic_with(&[(a.clone(), b"1"), (b.clone(), b"22")], d).unwrap();
            write_all_atomic_with(&[(a.clone(), b"333")], d).unwrap();
            assert_eq!(fs::read_to_string(&a).unwrap(), "333");
            assert_eq!(fs::read_to_string(&b).unwrap(), "22");
            let sub = dir.path().join("d");
            fs::create_dir(&sub).unwrap();
            let e = write_all_atomic_with(&[(a.clone(), b"x"), (sub.clone(), b"y")], d);
            assert_eq!(e.unwrap_err().path, sub);
            assert_eq!(fs::read_to_string(&a).unwrap(), "333");
            assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 3, "{d:?}");
        }
    }

    #[test]
    fn pieces_are_written_one_after_the_other() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b) = (dir.path().join("a"), dir.path().join("b"));
        let pieces: Vec<(PathBuf, Vec<&[u8]>)> = vec![
            (a.clone(), vec![b"ab", b"", b"cde"]),
            (b.clone(), Vec::new()),
        ];
        write_pieces_atomic_with(&pieces, Durability::Unsynced).unwrap();
        assert_eq!(fs::read_to_string(&a).unwrap(), "abcde");
        assert_eq!(fs::read_to_string(&b).unwrap(), "");
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 2);
    }

    #[test]
    fn temp_names_are_unpredictable() {
        let (a, b) = (temp_suffix(), temp_suffix());
        assert_ne!(a, b);
        assert!(a.starts_with(&format!("{}.", std::process::id())));
    }

    #[test]
    fn missing_directory_is_an_error_and_leaves_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("no/such/dir/a.txt");
        assert!(write_atomic(&p, b"x").is_err());
        assert!(!p.exists());
    }
}
