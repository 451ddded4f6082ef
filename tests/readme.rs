//! The README and the guide in docs/ cannot drift from the tool: every example of them is
//! run here, and every relative link of them resolves.
//!
//! - A ```` ```console ```` block is a session: each `$ command` line is run by `sh` in a
//!   fresh copy of `specs/`, `examples/` and `results/` (one copy per block, shared by the
//!   block's commands, so a block may write a file and read it back), with the `dtg-synth`
//!   under test first on PATH and stderr merged into stdout. The lines after it, up to the
//!   next `$`, are its expected output: each must equal an output line (trailing blanks
//!   aside), in order; a line `...` stands for any number of lines, `[..]` in a line for
//!   any text. A command expects exit
//!   status 0 unless its line ends in `# exit N`. `.venv/` of the checkout (the Python
//!   reference) is linked into the copy, and `python3` is its python3. Lines `$ cargo
//!   ...`, `$ bash .ci/run` and the `.venv` set-up are the set-up, which CI and the fresh
//!   clone of the set-up measurement run: they are checked to be one of the documented
//!   set-up commands ([`SETUP`]), not run.
//! - A ```` ```sh ```` block is a synopsis (placeholders such as DIR): every `dtg-synth`
//!   command in it must name a real subcommand, and each of its `--flags` must appear in
//!   that subcommand's `--help`.
//! - A ```` ```yaml ```` block whose first line is `# examples/NAME` must equal that file.
//! - A table row of the README's commands (`| `dtg-synth ...` | ...`) is a synopsis too.

use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A fenced block: its info string, first line number (1-based, of the fence) and lines.
struct Block {
    lang: String,
    line: usize,
    lines: Vec<String>,
}

fn blocks(doc: &str, text: &str) -> Vec<Block> {
    let mut out = Vec::new();
    let mut cur: Option<Block> = None;
    for (i, l) in text.lines().enumerate() {
        if let Some(rest) = l.strip_prefix("```") {
            match cur.take() {
                Some(b) => out.push(b),
                None => {
                    cur = Some(Block {
                        lang: rest.trim().to_string(),
                        line: i + 1,
                        lines: Vec::new(),
                    })
                }
            }
        } else if let Some(b) = cur.as_mut() {
            b.lines.push(l.to_string());
        }
    }
    assert!(cur.is_none(), "{doc}: unclosed code block");
    out
}

/// `$ command` lines with their expected output and exit status.
struct Step {
    line: usize,
    command: String,
    exit: i32,
    expected: Vec<String>,
}

fn steps(doc: &str, b: &Block) -> Vec<Step> {
    let mut out: Vec<Step> = Vec::new();
    for (k, l) in b.lines.iter().enumerate() {
        if let Some(cmd) = l.strip_prefix("$ ") {
            let (command, exit) = match cmd.rsplit_once("# exit ") {
                Some((c, n)) => (c.trim().to_string(), n.trim().parse().expect("exit code")),
                None => (cmd.trim().to_string(), 0),
            };
            out.push(Step {
                line: b.line + 1 + k,
                command,
                exit,
                expected: Vec::new(),
            });
        } else {
            let s = out.last_mut().unwrap_or_else(|| {
                panic!("{doc}:{}: console block does not start with `$ `", b.line)
            });
            s.expected.push(l.trim_end().to_string());
        }
    }
    out
}

/// Whether `got` matches `expected`, where a `...` line matches any run of lines.
fn matches(expected: &[String], got: &[&str]) -> bool {
    match expected.split_first() {
        None => got.is_empty(),
        Some((e, rest)) if e == "..." => (0..=got.len()).any(|k| matches(rest, &got[k..])),
        Some((e, rest)) => !got.is_empty() && line_matches(e, got[0]) && matches(rest, &got[1..]),
    }
}

/// Whether one output line matches an expected line, in which `[..]` stands for any text.
fn line_matches(expected: &str, got: &str) -> bool {
    let got = got.trim_end();
    let parts: Vec<&str> = expected.split("[..]").collect();
    if parts.len() == 1 {
        return got == expected;
    }
    let (first, last) = (parts[0], parts[parts.len() - 1]);
    if !got.starts_with(first) || got.len() < first.len() + last.len() || !got.ends_with(last) {
        return false;
    }
    let mut rest = &got[first.len()..got.len() - last.len()];
    for p in &parts[1..parts.len() - 1] {
        match rest.find(p) {
            Some(i) => rest = &rest[i + p.len()..],
            None => return false,
        }
    }
    true
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let t = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &t);
        } else {
            std::fs::copy(e.path(), &t).unwrap();
        }
    }
}

/// A fresh work folder: specs/, examples/, results/ and a bin/ with dtg-synth, and the
/// PATH that finds it first.
fn workspace() -> (tempfile::TempDir, String) {
    let d = tempfile::tempdir().unwrap();
    for sub in ["specs", "examples", "results"] {
        copy_dir(&root().join(sub), &d.path().join(sub));
    }
    let bin = d.path().join("bin");
    std::fs::create_dir_all(&bin).unwrap();
    std::os::unix::fs::symlink(BIN, bin.join("dtg-synth")).unwrap();
    // `target/release/dtg-synth`, as the regeneration commands name it
    let rel = d.path().join("target/release");
    std::fs::create_dir_all(&rel).unwrap();
    std::os::unix::fs::symlink(BIN, rel.join("dtg-synth")).unwrap();
    std::fs::create_dir_all(d.path().join("tmp")).unwrap();
    // `.venv/bin/python3` of the examples: the checkout's venv, through a link to its
    // folder (the interpreter then finds the venv's pyvenv.cfg beside the path it was
    // started by)
    if root().join(".venv").exists() {
        std::os::unix::fs::symlink(root().join(".venv"), d.path().join(".venv")).unwrap();
    }
    // `python3` of the examples: the checkout's .venv (python-control), as in tests/common;
    // run by its path in the venv (a symlink to it elsewhere would start the base Python
    // outside the venv, which finds the venv by the path it was started as)
    let venv = root().join(".venv/bin/python3");
    if venv.is_file() {
        use std::os::unix::fs::PermissionsExt;
        let shim = bin.join("python3");
        let quoted = venv.display().to_string().replace('\'', "'\\''");
        std::fs::write(&shim, format!("#!/bin/sh\nexec '{quoted}' \"$@\"\n")).unwrap();
        std::fs::set_permissions(&shim, std::fs::Permissions::from_mode(0o755)).unwrap();
    }
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    (d, path)
}

/// The set-up lines, which are not run here (CI and the fresh-clone measurement of the
/// set-up run them).
const SETUP: [&str; 5] = [
    "cargo install --locked --path .",
    "python3 -m venv .venv && .venv/bin/pip install -r requirements-test.txt",
    "cargo test --release",
    "bash .ci/run",
    "cargo build --release",
];

fn run_console(doc: &str, b: &Block, failures: &mut Vec<String>) -> usize {
    let (dir, path) = workspace();
    let mut n = 0;
    for s in steps(doc, b) {
        let setup = SETUP.contains(&s.command.as_str());
        if setup || s.command.starts_with("cargo ") || s.command.starts_with("bash .ci/run") {
            if !setup {
                failures.push(format!(
                    "{doc}:{}: `{}` is neither run here nor a known set-up command",
                    s.line, s.command
                ));
            }
            continue;
        }
        n += 1;
        // /tmp/... paths of the examples go to the work folder's tmp/ (nothing is left
        // behind, parallel runs do not meet), and are shown as /tmp/... again
        let tmp = format!("{}/tmp/", dir.path().display());
        let command = s.command.replace("/tmp/", &tmp);
        let out = Command::new("sh")
            .arg("-c")
            .arg(format!("exec 2>&1\n{command}"))
            .current_dir(dir.path())
            .env("PATH", &path)
            .env("TMPDIR", dir.path().join("tmp"))
            .env_remove("CI")
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout).replace(&tmp, "/tmp/");
        let got: Vec<&str> = text.lines().collect();
        let code = out.status.code().unwrap_or(-1);
        if code != s.exit || !matches(&s.expected, &got) {
            failures.push(format!(
                "{doc}:{}: `{}`: exit {code} ({doc}: {})\n--- {doc} shows:\n{}\n--- \
                 the tool prints:\n{}",
                s.line,
                s.command,
                s.exit,
                s.expected.join("\n"),
                text.trim_end()
            ));
        }
    }
    n
}

/// The subcommand names in `dtg-synth --help`.
fn help_of(args: &[&str]) -> String {
    let out = Command::new(BIN).args(args).arg("--help").output().unwrap();
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn check_synopsis(doc: &str, b: &Block, failures: &mut Vec<String>) -> usize {
    let mut n = 0;
    for (k, l) in b.lines.iter().enumerate() {
        let l = l.split('#').next().unwrap_or("");
        n += check_synopsis_line(doc, b.line + 1 + k, l, failures);
    }
    n
}

/// One synopsis line (see the module doc); 1 if it names `dtg-synth`, else 0.
fn check_synopsis_line(doc: &str, line: usize, l: &str, failures: &mut Vec<String>) -> usize {
    let Some(i) = l.find("dtg-synth ") else {
        return 0;
    };
    let words: Vec<&str> = l[i + "dtg-synth ".len()..].split_whitespace().collect();
    // the subcommand path: leading lower-case words that are subcommands
    let mut sub: Vec<&str> = Vec::new();
    for w in &words {
        let mut probe = sub.clone();
        probe.push(w);
        let ok = w
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
            && Command::new(BIN)
                .args(&probe)
                .arg("--help")
                .output()
                .map(|o| o.status.success())
                .unwrap_or(false)
            && help_of(&probe) != help_of(&sub);
        if ok {
            sub.push(w);
        } else {
            break;
        }
    }
    let help = help_of(&sub);
    for w in &words {
        let flag = w.trim_start_matches('[').split(['=', ']']).next().unwrap();
        if flag.starts_with("--") && !help.contains(flag) {
            failures.push(format!(
                "{doc}:{line}: `dtg-synth {}`: no option {flag} in its --help",
                sub.join(" ")
            ));
        }
    }
    1
}

/// The README's table of commands: each row's command a synopsis line.
fn check_command_table(doc: &str, text: &str, failures: &mut Vec<String>) -> usize {
    let mut n = 0;
    for (k, l) in text.lines().enumerate() {
        if let Some(rest) = l.strip_prefix("| `dtg-synth ") {
            let cmd = rest.split("` |").next().unwrap_or("").replace("\\|", "|");
            n += check_synopsis_line(doc, k + 1, &format!("dtg-synth {cmd}"), failures);
        }
    }
    n
}

fn check_yaml(doc: &str, b: &Block, failures: &mut Vec<String>) -> usize {
    let Some(name) = b.lines.first().and_then(|l| l.strip_prefix("# examples/")) else {
        return 0;
    };
    let name = name.split_whitespace().next().unwrap_or("");
    let file: PathBuf = root().join("examples").join(name);
    let on_disk = std::fs::read_to_string(&file).unwrap_or_default();
    let shown = b.lines.join("\n") + "\n";
    if on_disk != shown {
        failures.push(format!(
            "{doc}:{}: the block differs from examples/{name}",
            b.line
        ));
    }
    1
}

/// Examples run or checked in one Markdown file of the repository (`doc`, relative to the
/// root): (commands run, synopsis lines, example files shown).
fn check_doc(doc: &str, failures: &mut Vec<String>) -> (usize, usize, usize) {
    let text = std::fs::read_to_string(root().join(doc)).unwrap();
    let (mut run, mut synopses, mut files) = (0, 0, 0);
    for b in blocks(doc, &text) {
        match b.lang.as_str() {
            "console" => run += run_console(doc, &b, failures),
            "sh" => synopses += check_synopsis(doc, &b, failures),
            "yaml" => files += check_yaml(doc, &b, failures),
            _ => {}
        }
    }
    (run, synopses, files)
}

/// The Markdown files of docs/, relative to the root.
fn docs() -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(root().join("docs"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".md"))
        .map(|n| format!("docs/{n}"))
        .collect();
    v.sort();
    v
}

#[test]
fn every_readme_example_runs_as_shown() {
    let mut failures = Vec::new();
    let (run, _, _) = check_doc("README.md", &mut failures);
    let text = std::fs::read_to_string(root().join("README.md")).unwrap();
    let commands = check_command_table("README.md", &text, &mut failures);
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    // the README has examples and a table of commands (so this cannot pass by finding none)
    assert!(run >= 3, "only {run} commands run");
    assert!(commands >= 10, "only {commands} commands in the table");
    // a newcomer's page, the rest in docs/
    let lines = text.lines().count();
    assert!(
        lines <= 200,
        "README.md has {lines} lines: move detail into docs/"
    );
}

#[test]
fn every_docs_example_runs_as_shown() {
    let mut failures = Vec::new();
    let (mut run, mut synopses, mut files) = (0, 0, 0);
    for doc in docs() {
        let (r, s, f) = check_doc(&doc, &mut failures);
        (run, synopses, files) = (run + r, synopses + s, files + f);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    assert!(run >= 30, "only {run} commands run");
    assert!(synopses >= 5, "only {synopses} synopsis lines");
    assert!(files >= 2, "only {files} example files shown");
}

#[test]
fn every_example_file_is_used_by_the_docs() {
    let mut text = std::fs::read_to_string(root().join("README.md")).unwrap();
    for doc in docs() {
        text += &std::fs::read_to_string(root().join(doc)).unwrap();
    }
    for e in std::fs::read_dir(root().join("examples")).unwrap() {
        let name = e.unwrap().file_name().into_string().unwrap();
        assert!(
            text.contains(&format!("examples/{name}")),
            "examples/{name} is not used by README.md or docs/"
        );
    }
}

/// GitHub's anchor of a heading: lower case, spaces as '-', other punctuation than '-'
/// and '_' dropped.
fn anchor(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// The anchors of a Markdown file's headings (outside code blocks).
fn anchors(text: &str) -> Vec<String> {
    let mut fenced = false;
    let mut v = Vec::new();
    for l in text.lines() {
        if l.starts_with("```") {
            fenced = !fenced;
        } else if !fenced && l.starts_with('#') {
            v.push(anchor(l.trim_start_matches('#')));
        }
    }
    v
}

#[test]
fn every_relative_link_resolves() {
    let mut failures = Vec::new();
    let mut all = vec!["README.md".to_string()];
    all.extend(docs());
    let mut linked = Vec::new();
    for doc in &all {
        let text = std::fs::read_to_string(root().join(doc)).unwrap();
        let base = root().join(doc).parent().unwrap().to_path_buf();
        for (i, _) in text.match_indices("](") {
            let target = &text[i + 2..];
            let Some(end) = target.find(')') else {
                continue;
            };
            let target = &target[..end];
            if target.contains("://") || target.starts_with("mailto:") {
                continue;
            }
            let (path, frag) = target.split_once('#').unwrap_or((target, ""));
            let file = if path.is_empty() {
                root().join(doc)
            } else {
                base.join(path)
            };
            if !file.exists() {
                failures.push(format!("{doc}: link to {target}: no such file"));
                continue;
            }
            linked.push(file.canonicalize().unwrap());
            if !frag.is_empty() {
                let t = std::fs::read_to_string(&file).unwrap_or_default();
                if !anchors(&t).iter().any(|a| a == frag) {
                    failures.push(format!("{doc}: link to {target}: no such heading"));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // every page of the guide is reachable from the README or another page
    for doc in docs() {
        let p = root().join(&doc).canonicalize().unwrap();
        assert!(linked.contains(&p), "{doc} is linked from nowhere");
    }
}

/// The README shows at least one figure: an image link `![...](results/.../NAME.svg)` to a
/// shipped figure that is an SVG document with text in it.
#[test]
fn readme_shows_a_shipped_figure() {
    let text = std::fs::read_to_string(root().join("README.md")).unwrap();
    let images: Vec<&str> = text
        .match_indices("![")
        .filter_map(|(i, _)| {
            let rest = &text[i..];
            let open = rest.find("](")?;
            let close = rest[open..].find(')')? + open;
            Some(&rest[open + 2..close])
        })
        .filter(|t| t.starts_with("results/") && t.ends_with(".svg"))
        .collect();
    assert!(
        !images.is_empty(),
        "README.md shows no results/**/*.svg figure"
    );
    for t in images {
        let svg = std::fs::read_to_string(root().join(t)).unwrap_or_else(|e| panic!("{t}: {e}"));
        assert!(
            svg.contains("<svg") && svg.contains("</svg>") && svg.contains("<text"),
            "{t} is not a figure"
        );
    }
}

#[test]
fn matcher() {
    let e = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    assert!(matches(&e(&["a", "...", "c"]), &["a", "b", "b", "c"]));
    assert!(matches(&e(&["a", "...", "c"]), &["a", "c"]));
    assert!(!matches(&e(&["a", "c"]), &["a", "b", "c"]));
    assert!(!matches(&e(&["a", "...", "c"]), &["a", "b"]));
    assert!(matches(&e(&["..."]), &[]));
    assert!(matches(
        &e(&["in [..] s, [..]/s"]),
        &["in 0.2 s, 51.4 syntheses/s"]
    ));
    assert!(!matches(&e(&["in [..] s"]), &["in 0.2 ms"]));
    assert!(matches(&e(&["[..]"]), &[""]));
    assert!(!matches(&e(&[]), &["x"]));
    assert_eq!(anchor(" Design reports"), "design-reports");
    assert_eq!(
        anchor(" Outputs (`--out DIR`, default `results/sweeps/<name>`; a shard: `.../shard-<i>-of-<N>`)"),
        "outputs---out-dir-default-resultssweepsname-a-shard-shard-i-of-n"
    );
}
