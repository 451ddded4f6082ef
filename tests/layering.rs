//! The library's layers import only downward (issue 11). Each top-level module of `src/`
//! has a rank; a file may name (`crate::x`, `use crate::{x, ..}`) only modules of a lower
//! rank or its own. Same-rank siblings (`report`, `sweep`) do not import each other.
//! The binary (`src/bin/`) sits on top and may use everything.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// Lowest first. Keep in step with the table in docs/development.md ("Architecture").
const LAYERS: &[(&str, u32)] = &[
    ("util", 0),
    ("model", 1),
    ("spec", 2),
    ("verify", 3),
    ("synthesis", 4),
    ("calibrate", 5),
    ("format", 6),
    ("report", 7),
    ("sweep", 7),
    ("output", 8),
];

fn rank(module: &str) -> Option<u32> {
    LAYERS.iter().find(|(m, _)| *m == module).map(|(_, r)| *r)
}

fn rs_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rs_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// Top-level modules a source text names through `crate::`.
fn imported_modules(text: &str) -> BTreeSet<String> {
    let code: String = text
        .lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n");
    let text = code.as_str();
    let mut v = BTreeSet::new();
    let ident = |s: &str| -> String {
        s.chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect()
    };
    for (i, _) in text.match_indices("crate::") {
        let rest = &text[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            // use crate::{a, b::c, ..}: the first segment of each item at depth 0
            let mut depth = 0;
            let mut item_start = true;
            for (j, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => break,
                    '}' => depth -= 1,
                    ',' if depth == 0 => item_start = true,
                    c if c.is_whitespace() => {}
                    _ if item_start && depth == 0 => {
                        v.insert(ident(&group[j..]));
                        item_start = false;
                    }
                    _ => {}
                }
            }
        } else {
            v.insert(ident(rest));
        }
    }
    v
}

fn layer_of(src: &Path, file: &Path) -> Option<String> {
    let rel = file.strip_prefix(src).unwrap();
    let first = rel.components().next()?.as_os_str().to_str()?.to_string();
    Some(first.trim_end_matches(".rs").to_string())
}

#[test]
fn imports_only_go_down() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rs_files(&src, &mut files);
    files.sort();
    let mut bad = Vec::new();
    let mut seen_layers = BTreeSet::new();
    for f in &files {
        let own = layer_of(&src, f).unwrap();
        if own == "lib" || own == "bin" {
            continue;
        }
        let own_rank =
            rank(&own).unwrap_or_else(|| panic!("{}: module `{own}` has no layer", f.display()));
        seen_layers.insert(own.clone());
        let text = std::fs::read_to_string(f).unwrap();
        for m in imported_modules(&text) {
            if m == own || m.is_empty() {
                continue;
            }
            let r =
                rank(&m).unwrap_or_else(|| panic!("{}: `crate::{m}` has no layer", f.display()));
            if r >= own_rank {
                bad.push(format!(
                    "{} (layer {own}, rank {own_rank}) imports crate::{m} (rank {r})",
                    f.strip_prefix(&src).unwrap().display()
                ));
            }
        }
    }
    assert!(
        bad.is_empty(),
        "imports that go up or sideways:\n{}",
        bad.join("\n")
    );
    // every layer in the table exists, so the table cannot drift from the tree
    for (m, _) in LAYERS {
        assert!(
            seen_layers.contains(*m),
            "layer `{m}` is in LAYERS but not in src/"
        );
    }
}

#[test]
fn the_length_counter_skips_literals_and_sees_every_visibility() {
    let t = "pub(super) fn a() {\n    let x = '{';\n    let s = \"}}{\";\n    f('\\'');\n}\nfn b() {}\n";
    assert_eq!(
        function_lengths(t),
        [("a".to_string(), 5), ("b".to_string(), 1)]
    );
}

#[test]
fn the_checker_sees_grouped_and_nested_imports() {
    let t =
        "use crate::{model::{Gyro, X}, spec, verify::checks};\nlet x = crate::report::sig(1.0);";
    let got: Vec<String> = imported_modules(t).into_iter().collect();
    assert_eq!(got, ["model", "report", "spec", "verify"]);
}

/// No file over 700 lines and no function over 120 lines in `src/` (issue 11).
#[test]
fn files_and_functions_stay_small() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rs_files(&src, &mut files);
    files.sort();
    let mut bad = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        let rel = f.strip_prefix(&src).unwrap().display().to_string();
        let n = text.lines().count();
        if n > 700 {
            bad.push(format!("{rel}: {n} lines"));
        }
        for (name, len) in function_lengths(&text) {
            if len > 120 {
                bad.push(format!("{rel}: fn {name} has {len} lines"));
            }
        }
    }
    assert!(bad.is_empty(), "too large:\n{}", bad.join("\n"));
}

/// The code characters of a line: without its `//` comment, string literals and char
/// literals (so `'{'` or `"}"` do not count as braces). Strings spanning lines are rare
/// enough here to be ignored.
fn code_chars(line: &str) -> Vec<char> {
    let c: Vec<char> = line.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < c.len() {
        match c[i] {
            '/' if c.get(i + 1) == Some(&'/') => break,
            '"' => {
                i += 1;
                while i < c.len() && c[i] != '"' {
                    i += if c[i] == '\\' { 2 } else { 1 };
                }
                i += 1;
            }
            '\'' if c.get(i + 1) == Some(&'\\') => {
                // an escaped char literal: up to its closing quote
                i += 2;
                while i < c.len() && c[i] != '\'' {
                    i += 1;
                }
                i += 1;
            }
            '\'' if c.get(i + 2) == Some(&'\'') => i += 3,
            ch => {
                out.push(ch);
                i += 1;
            }
        }
    }
    out
}

/// (name, lines) of every `fn` item: from its `fn` line to the line of the brace that
/// closes its body (the body of a `fn` declaration without a body is skipped).
fn function_lengths(text: &str) -> Vec<(String, usize)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        let t = l.trim_start();
        // any visibility: `pub`, `pub(crate)`, `pub(super)`, `pub(in ..)`
        let t = match t.strip_prefix("pub(") {
            Some(r) => r.split_once(") ").map_or(t, |(_, rest)| rest),
            None => t.strip_prefix("pub ").unwrap_or(t),
        };
        let Some(rest) = t.strip_prefix("fn ") else {
            continue;
        };
        let name: String = rest
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        let mut depth = 0i64;
        let mut opened = false;
        'scan: for (j, body) in lines.iter().enumerate().skip(i) {
            for c in code_chars(body) {
                match c {
                    '{' => {
                        depth += 1;
                        opened = true;
                    }
                    '}' => depth -= 1,
                    ';' if !opened && depth == 0 => break 'scan,
                    _ => {}
                }
                if opened && depth == 0 {
                    out.push((name.clone(), j - i + 1));
                    break 'scan;
                }
            }
        }
    }
    out
}
