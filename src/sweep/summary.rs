//! The summaries of a sweep, from `results.jsonl` alone: `summary.csv` (one row per spec)
//! and `summary.md` (counts, feasibility maps and Pareto fronts per gyro, with the SVGs).

use super::figures::{svg_feasibility, svg_pareto};
use super::jsonl::{write_text, Line};
use super::maps::{feasibility, met_points, pareto, FeasMap};
use super::names::figure_stems;
use super::plan::Manifest;
use super::SweepError;
use crate::spec::Requirement;
use crate::util::fmt::sig_trimmed as sig;
use crate::util::quote::{csv_cell, md_code, md_text};
use serde_json::Value;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The fields of a result line the summaries use.
#[derive(Debug, Clone)]
pub(super) struct Row {
    pub(super) id: String,
    pub(super) gyro: String,
    pub(super) compensator: String,
    pub(super) status: String,
    pub(super) v: Value,
}

impl Row {
    pub(super) fn f(&self, path: &[&str]) -> Option<f64> {
        let mut x = &self.v;
        for p in path {
            x = x.get(p)?;
        }
        x.as_f64()
    }
    pub(super) fn req(&self, key: &str) -> Option<f64> {
        self.f(&["inputs", "requirements", key])
    }
}

pub(super) fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

pub(super) fn cell(v: Option<&Value>) -> String {
    match v {
        None | Some(Value::Null) => String::new(),
        Some(Value::Number(n)) => n.to_string(),
        Some(Value::Bool(b)) => b.to_string(),
        Some(Value::String(s)) => s.clone(),
        Some(Value::Array(a)) => a
            .iter()
            .map(|x| cell(Some(x)))
            .collect::<Vec<_>>()
            .join(";"),
        Some(o) => o.to_string(),
    }
}

/// The metric columns of `summary.csv`, in order: the header and every row use this list.
const METRIC_COLUMNS: [&str; 17] = [
    Requirement::BandwidthHz.key(),
    "bandwidth_above_range",
    Requirement::PeakDb.key(),
    Requirement::GainMarginDb.key(),
    Requirement::PhaseMarginDeg.key(),
    "cross_error_20hz_pct",
    "cross_error_req_pct",
    "loop_cross_error_20hz_pct",
    Requirement::OvershootPct.key(),
    Requirement::SimultaneousGainMarginDb.key(),
    Requirement::SimultaneousPhaseMarginDeg.key(),
    Requirement::DiskMarginDb.key(),
    Requirement::DiskMarginDeg.key(),
    Requirement::SensitivityPeakDb.key(),
    Requirement::ComplementaryPeakDb.key(),
    Requirement::MinDamping.key(),
    Requirement::MinDecayRatePerS.key(),
];

pub(super) fn summary_csv(rows: &[Row]) -> String {
    let mut head: Vec<String> = ["id", "gyro", "compensator", "objective"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    head.extend(
        crate::spec::requirement_keys()
            .iter()
            .map(|k| format!("req_{k}")),
    );
    head.extend(
        [
            "search_K",
            "search_T1",
            "search_T2",
            "tolerances_pct",
            "status",
            "K",
            "T1",
            "T2",
        ]
        .into_iter()
        .chain(METRIC_COLUMNS)
        .chain(["objective_value", "failed"])
        .map(|s| s.to_string()),
    );
    let mut s = head.join(",");
    s.push('\n');
    for r in rows {
        let v = &r.v;
        let inp = &v["inputs"];
        let mut f: Vec<String> = vec![
            r.id.clone(),
            r.gyro.clone(),
            r.compensator.clone(),
            cell(inp.get("objective")),
        ];
        for k in crate::spec::requirement_keys() {
            f.push(cell(inp["requirements"].get(k)));
        }
        for k in ["K", "T1", "T2"] {
            f.push(cell(inp["search"].get(k)));
        }
        f.push(match inp.get("tolerances") {
            Some(Value::Object(t)) => ["A_pct", "H_pct", "K_pct"]
                .iter()
                .map(|k| cell(t.get(*k)))
                .collect::<Vec<_>>()
                .join(";"),
            _ => String::new(),
        });
        let status_at = f.len();
        f.push(r.status.clone());
        for k in ["K", "T1", "T2"] {
            f.push(cell(v.get("loop").and_then(|l| l.get(k))));
        }
        let m = v.get("metrics");
        for k in METRIC_COLUMNS {
            f.push(cell(m.and_then(|m| m.get(k))));
        }
        f.push(cell(v.get("objective").and_then(|o| o.get("value"))));
        let failed: Vec<String> = v
            .get("failed")
            .and_then(|x| x.as_array())
            .map(|a| {
                a.iter()
                    .filter_map(|c| c.get("requirement").and_then(|r| r.as_str()))
                    .map(|s| s.to_string())
                    .collect()
            })
            .unwrap_or_default();
        let failed = if r.status == "error" {
            cell(v.get("error"))
        } else {
            failed.join(";")
        };
        f.push(failed);
        // Text cells (names, labels, status, messages) guarded against formulas; the
        // others are numbers.
        let text = |i: usize| i < 4 || i == status_at || i == f.len() - 1;
        let cells: Vec<String> = f
            .iter()
            .enumerate()
            .map(|(i, x)| if text(i) { csv_cell(x) } else { csv_field(x) })
            .collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s
}

pub(super) fn axis_label(v: Option<f64>) -> String {
    v.map(|x| sig(x, 4)).unwrap_or_else(|| "none".into())
}

/// File-name form of a gyro label: `KIND 05-91` -> `kind-05-91`.
pub fn slug(label: &str) -> String {
    let mut s = String::new();
    for c in label.chars() {
        if c.is_ascii_alphanumeric() {
            s.push(c.to_ascii_lowercase());
        } else if !s.ends_with('-') && !s.is_empty() {
            s.push('-');
        }
    }
    let s = s.trim_end_matches('-').to_string();
    if s.is_empty() {
        "gyro".into()
    } else {
        s
    }
}

/// The summaries of `lines` (sorted by id) into `out`: summary.csv, summary.md and two
/// SVGs per gyro that has results here (named by [`figure_stems`]). Returns the files
/// written. What is written grows with the results present, not with the sweep: a gyro or
/// compensator option without results in this directory (a shard's, or a run not
/// finished) gets no figure and no section.
pub(super) fn write_summaries(
    out: &Path,
    man: &Manifest,
    lines: &[Line],
) -> Result<Vec<PathBuf>, SweepError> {
    let rows = rows_of(lines);
    let mut files = vec![write_text(&out.join("summary.csv"), &summary_csv(&rows))?];
    let by_gyro = rows_by_gyro(&rows);
    let mut md = md_overview(man, &rows, &by_gyro);
    let stems = figure_stems(&man.gyros);
    for (g, stem) in man.gyros.iter().zip(&stems) {
        let Some(rs) = by_gyro.get(g.as_str()) else {
            continue;
        };
        let comps: Vec<&String> = man
            .compensators
            .iter()
            .filter(|c| rs.iter().any(|r| &r.compensator == *c))
            .collect();
        let sec = Section { g, stem, rs, comps };
        md += &format!("## {}\n\n", md_text(g));
        md += &md_feasibility(out, man, &sec, &mut files)?;
        md += &md_pareto(out, &sec, &mut files)?;
    }
    files.push(write_text(&out.join("summary.md"), &md)?);
    Ok(files)
}

/// The results of one gyro, for its sections: its label, the stem of its figures, its rows
/// and the compensator options (in the manifest's order) that have rows.
struct Section<'a> {
    g: &'a str,
    stem: &'a str,
    rs: &'a [&'a Row],
    comps: Vec<&'a String>,
}

/// The rows of each gyro label.
fn rows_by_gyro(rows: &[Row]) -> HashMap<&str, Vec<&Row>> {
    let mut m: HashMap<&str, Vec<&Row>> = HashMap::new();
    for r in rows {
        m.entry(r.gyro.as_str()).or_default().push(r);
    }
    m
}

/// The summaries' view of result lines.
fn rows_of(lines: &[Line]) -> Vec<Row> {
    lines
        .iter()
        .map(|(id, _, v)| Row {
            id: id.clone(),
            gyro: v["gyro"].as_str().unwrap_or("").to_string(),
            compensator: v["compensator"].as_str().unwrap_or("").to_string(),
            status: v["status"].as_str().unwrap_or("error").to_string(),
            v: v.clone(),
        })
        .collect()
}

/// Head of summary.md: the sweep's shape, the counts, and one row of counts per gyro.
fn md_overview(man: &Manifest, rows: &[Row], by_gyro: &HashMap<&str, Vec<&Row>>) -> String {
    let mut md = String::new();
    let count = |rs: &[&Row], s: &str| rs.iter().filter(|r| r.status == s).count();
    let all: Vec<&Row> = rows.iter().collect();
    md += &format!("# Sweep {}\n\n", md_code(&man.sweep));
    let shape: Vec<String> = man
        .axes
        .iter()
        .filter(|(_, n)| *n > 1)
        .map(|(k, n)| format!("{k} {n}"))
        .collect();
    md += &format!(
        "{} specs ({}){}; {} present here: {} met, {} infeasible, {} errors.{}\n\n",
        man.specs,
        if shape.is_empty() {
            "one of each".to_string()
        } else {
            shape.join(" × ")
        },
        man.shard
            .as_ref()
            .map(|s| format!(", shard {s} of them"))
            .unwrap_or_default(),
        rows.len(),
        count(&all, "met"),
        count(&all, "infeasible"),
        count(&all, "error"),
        if man.shard.is_none() && rows.len() < man.specs {
            " **Partial: the sweep is not finished (run it again to resume).**"
        } else {
            ""
        }
    );
    md += "Status `met`: the verifier (exact metrics, closed-loop roots) confirms every \
           requirement of the spec; `infeasible`: the synthesis found no loop within the \
           search bounds that meets them all (the line lists the ones that fail). Full \
           results: `results.jsonl` (one line per spec) and `summary.csv`.\n\n";
    md += "| gyro | specs | met | infeasible | errors |\n|---|---|---|---|---|\n";
    let mut absent = 0;
    for g in &man.gyros {
        let Some(rs) = by_gyro.get(g.as_str()) else {
            absent += 1;
            continue;
        };
        md += &format!(
            "| {} | {} | {} | {} | {} |\n",
            md_text(g),
            rs.len(),
            count(rs, "met"),
            count(rs, "infeasible"),
            count(rs, "error")
        );
    }
    md += "\n";
    if absent > 0 {
        md += &format!(
            "{absent} of the sweep's {} gyros have no result here ({}): no table, map or \
             figure for them.\n\n",
            man.gyros.len(),
            if man.shard.is_some() {
                "in other shards, or not run yet"
            } else {
                "not run yet"
            }
        );
    }

    md
}

/// The feasibility section of one gyro (a table per compensator option, and its SVG).
fn md_feasibility(
    out: &Path,
    man: &Manifest,
    sec: &Section<'_>,
    files: &mut Vec<PathBuf>,
) -> Result<String, SweepError> {
    let (g, rs) = (sec.g, sec.rs);
    let mut md = String::new();
    let xk = man.map.first().cloned();
    let yk = man.map.get(1).cloned();
    let maps: Vec<(String, FeasMap)> = sec
        .comps
        .iter()
        .map(|c| (c.to_string(), feasibility(man, rs, c)))
        .collect();
    let expected = maps
        .first()
        .and_then(|(_, m)| m.cells.first()?.first().map(|c| c.expected))
        .unwrap_or(0);
    md += &format!(
        "### Feasibility: {} × {}\n\n",
        xk.as_deref().unwrap_or("(no swept requirement)"),
        yk.as_deref().unwrap_or("-")
    );
    md += &format!(
        "✓ every spec of the cell met, ✗ none, k/n: k of n met{}; · not run yet; ! errors.\n\n",
        if expected > 1 {
            format!(" (each cell holds {expected} specs: the other axes)")
        } else {
            String::new()
        }
    );
    for (c, m) in &maps {
        md += &format!("Compensator: {}\n\n", md_text(c));
        md += &format!(
            "| {} ↓ \\ {} → |",
            yk.as_deref().unwrap_or(""),
            xk.as_deref().unwrap_or("")
        );
        for x in &m.xs {
            md += &format!(" {} |", axis_label(*x));
        }
        md += "\n|---|";
        md += &"---|".repeat(m.xs.len());
        md += "\n";
        for (yi, y) in m.ys.iter().enumerate() {
            md += &format!(
                "| {} |",
                if yk.is_some() {
                    axis_label(*y)
                } else {
                    "".into()
                }
            );
            for c in &m.cells[yi] {
                md += &format!(" {} |", c.symbol());
            }
            md += "\n";
        }
        md += "\n";
    }
    let fname = format!("{}-feasibility.svg", sec.stem);
    files.push(write_text(
        &out.join(&fname),
        &svg_feasibility(g, xk.as_deref(), yk.as_deref(), &maps),
    )?);
    md += &format!("![feasibility map of {}]({fname})\n\n", md_text(g));
    Ok(md)
}

/// The Pareto section of one gyro (a table of the front per compensator option, and its SVG).
fn md_pareto(
    out: &Path,
    sec: &Section<'_>,
    files: &mut Vec<PathBuf>,
) -> Result<String, SweepError> {
    let (g, rs) = (sec.g, sec.rs);
    let mut md = String::new();
    md += "### Pareto front: bandwidth vs cross error at 20 Hz (met designs)\n\n";
    md += "Non-dominated met designs: no other met design has both a higher bandwidth \
           and a lower cross error (main and cross channel of the outputs: compensated \
           where there is a compensator). ≥: bandwidth above the analysed range.\n\n";
    let mut series = Vec::new();
    for &c in &sec.comps {
        let pts = met_points(rs, c);
        let front = pareto(&pts);
        md += &format!(
            "Compensator: {} ({} met designs, {} on the front)\n\n",
            md_text(c),
            pts.len(),
            front.len()
        );
        if !front.is_empty() {
            md += "| bandwidth, Hz | cross error 20 Hz, % | K, N·m/rad | T1, s | T2, s | spec |\n";
            md += "|---|---|---|---|---|---|\n";
            for p in &front {
                md += &format!(
                    "| {}{} | {} | {} | {} | {} | `{}` |\n",
                    if p.above { "≥ " } else { "" },
                    sig(p.bw, 4),
                    sig(p.cross, 4),
                    sig(p.row.f(&["loop", "K"]).unwrap_or(f64::NAN), 4),
                    sig(p.row.f(&["loop", "T1"]).unwrap_or(f64::NAN), 4),
                    sig(p.row.f(&["loop", "T2"]).unwrap_or(f64::NAN), 4),
                    p.row.id
                );
            }
            md += "\n";
        }
        series.push((c.clone(), pts, front));
    }
    let fname = format!("{}-pareto.svg", sec.stem);
    files.push(write_text(&out.join(&fname), &svg_pareto(g, &series))?);
    md += &format!("![Pareto front of {}]({fname})\n\n", md_text(g));
    Ok(md)
}
