//! The library's layers import only downward. Each top-level module of `src/`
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
fn the_checker_sees_grouped_and_nested_imports() {
    let t =
        "use crate::{model::{Gyro, X}, spec, verify::checks};\nlet x = crate::report::sig(1.0);";
    let got: Vec<String> = imported_modules(t).into_iter().collect();
    assert_eq!(got, ["model", "report", "spec", "verify"]);
}
