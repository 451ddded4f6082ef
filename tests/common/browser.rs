//! Headless Chromium (Debian's `chromium` package) for the tests of pages: the binary, and a
//! page as it stands after its script ran with the console lines it logged.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The chromium binary: `$DTG_CHROMIUM`, else `chromium`, `chromium-browser` or
/// `google-chrome` on PATH.
pub fn chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("DTG_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    for name in ["chromium", "chromium-browser", "google-chrome"] {
        for d in std::env::split_paths(&path) {
            let p = d.join(name);
            if p.is_file() {
                return Some(p);
            }
        }
    }
    None
}

/// The page after its script ran (`--dump-dom`), and the console lines Chromium logged.
pub fn load(chrome: &Path, page: &Path, fragment: &str) -> (String, Vec<String>) {
    let url = format!("file://{}{fragment}", page.display());
    let profile = tempfile::tempdir().unwrap();
    let o = Command::new(chrome)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--no-first-run",
            "--enable-logging=stderr",
            "--v=0",
            "--virtual-time-budget=10000",
        ])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .arg("--dump-dom")
        .arg(&url)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "chromium failed on {url}: {err}");
    // The page writes nothing to the console: any console line is an error or a warning
    // (an uncaught exception is logged as one).
    let console = err
        .lines()
        .filter(|l| l.contains(":CONSOLE"))
        .map(str::to_string)
        .collect();
    (String::from_utf8_lossy(&o.stdout).into_owned(), console)
}

/// The chromium binary, or None after saying why the test is skipped; in CI (`CI=true`),
/// where .ci/run installs the package, a missing binary fails the test instead.
pub fn chromium_or_skip(test: &str) -> Option<PathBuf> {
    let c = chromium();
    if c.is_none() {
        assert!(
            !std::env::var("CI").is_ok_and(|v| v == "true"),
            "CI=true but no chromium binary (chromium, chromium-browser, google-chrome on \
             PATH, or DTG_CHROMIUM): .ci/run installs Debian's chromium package"
        );
        eprintln!("SKIPPED {test}: no chromium binary found (install Debian's chromium)");
    }
    c
}
