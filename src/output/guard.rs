//! No silent overwrite of another design's folder: a synthesis writing into its default
//! folder `results/<name>/` refuses (exit 1, nothing written) when that would change files
//! that are not its own, unless `--force` (or an explicit `--out DIR`) says so. A folder is
//! not its own when its `design.yaml` was synthesized from another spec file (two specs
//! with one `name:`), or when its files are committed results: a file
//! [`COMMITTED_MARKER`] in the folder or its parent, or git (when it is on PATH) tracking
//! them. A run whose files come out byte for byte as they are changes nothing and is
//! never refused, so the committed results regenerate as they are.

use std::path::{Path, PathBuf};

/// A file whose presence in an output folder, or in the folder above it, marks the
/// results there as committed (`results/` of the repository holds one).
pub const COMMITTED_MARKER: &str = ".dtg-synth-committed";

/// Why a run's default output folder is not its own to overwrite.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Refusal {
    /// `design.yaml` there was synthesized from another spec file (`None`: the folder has
    /// files of this run's names but no design.yaml this tool wrote from a spec).
    OtherSpec { recorded: Option<String> },
    /// The files there are committed results (`by`: the marker file, or git).
    Committed { by: CommittedBy },
}

/// How committed results were recognized.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CommittedBy {
    Marker(PathBuf),
    Git,
}

/// A refused overwrite: the folder, the files the run would change, and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OverwriteRefused {
    pub dir: PathBuf,
    pub changed: Vec<String>,
    pub reason: Refusal,
}

impl std::fmt::Display for OverwriteRefused {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let dir = self.dir.display();
        let changed = match self.changed.len() {
            n if n > 3 => format!("{} and {} more", self.changed[..3].join(", "), n - 3),
            _ => self.changed.join(", "),
        };
        match &self.reason {
            Refusal::OtherSpec { recorded: Some(r) } => write!(
                f,
                "{dir}/: holds the design synthesized from another spec, {r}; this run would \
                 overwrite it ({changed}). Give this spec its own `name:`, write elsewhere \
                 with --out DIR, or pass --force to overwrite"
            ),
            Refusal::OtherSpec { recorded: None } => write!(
                f,
                "{dir}/: holds files this spec did not write ({changed}); this run would \
                 overwrite them. Write elsewhere with --out DIR, or pass --force to overwrite"
            ),
            Refusal::Committed { by } => {
                let how = match by {
                    CommittedBy::Marker(p) => format!("marked by {}", p.display()),
                    CommittedBy::Git => "tracked by git".to_string(),
                };
                write!(
                    f,
                    "{dir}/: holds committed results ({how}) that this run would change \
                     ({changed}). Write your run elsewhere with --out DIR, or pass --force \
                     to regenerate them"
                )
            }
        }
    }
}

impl std::error::Error for OverwriteRefused {}

/// Whether `files` (path and the pieces of its new bytes) may be written into `dir`, the
/// default output folder of the spec `spec_path` ([`super::out_dir`]).
pub fn check_default_dir(
    dir: &Path,
    spec_path: &Path,
    files: &[(PathBuf, Vec<&[u8]>)],
) -> Result<(), OverwriteRefused> {
    let changed: Vec<String> = files
        .iter()
        .filter(|(p, pieces)| would_change(p, pieces))
        .filter_map(|(p, _)| p.file_name())
        .map(|n| n.to_string_lossy().into_owned())
        .collect();
    if changed.is_empty() {
        return Ok(());
    }
    let refuse = |reason| {
        Err(OverwriteRefused {
            dir: dir.to_path_buf(),
            changed: changed.clone(),
            reason,
        })
    };
    let recorded = recorded_spec(&dir.join("design.yaml"));
    match &recorded {
        Some(r) if same_spec(r, spec_path) => {}
        _ => return refuse(Refusal::OtherSpec { recorded }),
    }
    if let Some(by) = committed(dir, &changed) {
        return refuse(Refusal::Committed { by });
    }
    Ok(())
}

/// The file exists and its bytes are not the new ones (or it cannot be read as a file).
fn would_change(path: &Path, pieces: &[&[u8]]) -> bool {
    match std::fs::symlink_metadata(path) {
        Err(_) => false,
        Ok(m) if !m.is_file() => true,
        Ok(_) => match std::fs::read(path) {
            Ok(old) => {
                old.len() != pieces.iter().map(|p| p.len()).sum::<usize>() || old != pieces.concat()
            }
            Err(_) => true,
        },
    }
}

/// The spec file a `design.yaml` records in its `generated_by` line
/// (`dtg-synth VERSION from SPEC; regenerate with `dtg-synth SPEC``, SPEC twice), or None.
pub fn recorded_spec(design: &Path) -> Option<String> {
    let text = std::fs::read_to_string(design).ok()?;
    let line = text.lines().find(|l| l.starts_with("generated_by:"))?;
    let map: serde_yaml::Mapping = serde_yaml::from_str(line).ok()?;
    let v = map.get("generated_by")?.as_str()?;
    let (_, rest) = v.split_once(" from ")?;
    // rest = SPEC + SEP + SPEC + "`": SPEC's length follows from the whole, whatever it holds
    const SEP: &str = "; regenerate with `dtg-synth ";
    let n = rest.len().checked_sub(SEP.len() + 1)?;
    let spec = rest.get(..n / 2)?;
    (n % 2 == 0 && rest == format!("{spec}{SEP}{spec}`")).then(|| spec.to_string())
}

/// Whether the recorded spec path (relative to the working folder, as the run that wrote
/// it was given it) names the file `spec_path`: the same file if both exist, else the same
/// path.
fn same_spec(recorded: &str, spec_path: &Path) -> bool {
    let r = Path::new(recorded);
    if crate::util::io::same_file(r, spec_path) {
        return true;
    }
    let norm = |p: &Path| -> PathBuf {
        p.components()
            .filter(|c| !matches!(c, std::path::Component::CurDir))
            .collect()
    };
    !r.exists() && norm(r) == norm(spec_path)
}

/// How the files `changed` of `dir` are known to be committed results, if they are.
fn committed(dir: &Path, changed: &[String]) -> Option<CommittedBy> {
    let parent = dir.parent().filter(|p| !p.as_os_str().is_empty());
    for d in std::iter::once(dir).chain(parent) {
        let m = d.join(COMMITTED_MARKER);
        if m.is_file() {
            return Some(CommittedBy::Marker(m));
        }
    }
    git_tracks(dir, changed).then_some(CommittedBy::Git)
}

/// Whether git, run in `dir`, lists one of the files `names` as tracked. False where git
/// is missing or `dir` is not in a work tree.
fn git_tracks(dir: &Path, names: &[String]) -> bool {
    let out = std::process::Command::new("git")
        .arg("-C")
        .arg(dir)
        .args(["ls-files", "-z", "--"])
        .args(names)
        .stdin(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .output();
    matches!(out, Ok(o) if o.status.success() && !o.stdout.is_empty())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn files<'a>(dir: &Path, text: &'a [u8]) -> Vec<(PathBuf, Vec<&'a [u8]>)> {
        vec![(dir.join("report.md"), vec![&text[..2], &text[2..]])]
    }

    #[test]
    fn unchanged_files_and_new_folders_are_never_refused() {
        let d = tempfile::tempdir().unwrap();
        let dir = d.path().join("results/x");
        let spec = d.path().join("x.yaml");
        assert!(check_default_dir(&dir, &spec, &files(&dir, b"abcd")).is_ok());
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(d.path().join("results").join(COMMITTED_MARKER), "").unwrap();
        std::fs::write(dir.join("report.md"), "abcd").unwrap();
        assert!(check_default_dir(&dir, &spec, &files(&dir, b"abcd")).is_ok());
        // changed, no design.yaml of this spec: another spec's
        let e = check_default_dir(&dir, &spec, &files(&dir, b"abce")).unwrap_err();
        assert_eq!(e.reason, Refusal::OtherSpec { recorded: None });
        assert_eq!(e.changed, ["report.md"]);
    }

    #[test]
    fn another_spec_and_committed_results_are_refused() {
        let d = tempfile::tempdir().unwrap();
        let dir = d.path().join("results/x");
        std::fs::create_dir_all(&dir).unwrap();
        let spec = d.path().join("x.yaml");
        std::fs::write(&spec, "name: x\n").unwrap();
        std::fs::write(dir.join("report.md"), "old").unwrap();
        let design = |from: &Path| {
            let line = format!(
                "generated_by: dtg-synth 0.1.0 from {}; regenerate with `dtg-synth {}`\nname: x\n",
                from.display(),
                from.display()
            );
            std::fs::write(dir.join("design.yaml"), line).unwrap();
        };
        let other = d.path().join("o; regenerate with `y.yaml");
        design(&other);
        assert_eq!(
            recorded_spec(&dir.join("design.yaml")).as_deref(),
            Some(other.to_str().unwrap())
        );
        let e = check_default_dir(&dir, &spec, &files(&dir, b"new")).unwrap_err();
        assert!(matches!(e.reason, Refusal::OtherSpec { recorded: Some(_) }));
        assert!(e.to_string().contains("--force"), "{e}");
        // the same spec, not committed: its own folder
        design(&spec);
        assert!(check_default_dir(&dir, &spec, &files(&dir, b"new")).is_ok());
        // committed (marker in the parent)
        let marker = d.path().join("results").join(COMMITTED_MARKER);
        std::fs::write(&marker, "").unwrap();
        let e = check_default_dir(&dir, &spec, &files(&dir, b"new")).unwrap_err();
        assert_eq!(
            e.reason,
            Refusal::Committed {
                by: CommittedBy::Marker(marker)
            }
        );
        assert!(e.to_string().contains("committed results"), "{e}");
    }
}
