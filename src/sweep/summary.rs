//! The summaries of a sweep, from `results.jsonl` alone: `summary.csv` (one row per spec),
//! `summary.md` (counts, feasibility maps and Pareto fronts per gyro, with the SVGs) and
//! `explorer.html`. One pass over `results.jsonl`, a line at a time: what is kept is the
//! maps' cells, the fronts and the figures' dots (one per distinct design at 3
//! significant digits), not the rows.

use super::explorer::Explorer;
use super::figures::{svg_feasibility, svg_pareto};
use super::jsonl::{scan_jsonl, write_text};
use super::maps::{FeasMap, Series};
use super::names::figure_stems;
use super::plan::Manifest;
use super::{io_err, SweepError};
use crate::spec::Requirement;
use crate::util::fmt::sig_trimmed as sig;
use crate::util::io::AtomicFile;
use crate::util::quote::{csv_cell, md_code, md_text};
use serde_json::Value;
use std::collections::HashMap;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The explorer page of a sweep, beside summary.md.
pub const EXPLORER_HTML: &str = "explorer.html";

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
    /// A requirement's limit, or a sampling value for an axis `sampling.<key>`.
    pub(super) fn req(&self, key: &str) -> Option<f64> {
        match key.strip_prefix("sampling.") {
            Some(k) => self.f(&["inputs", "sampling", k]),
            None => self.f(&["inputs", "requirements", key]),
        }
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

/// The sampling columns of summary.csv, after `tolerances_pct`: only in a sweep with
/// sampling axes ([`sampled`]).
const SAMPLING_COLUMNS: [&str; 4] = ["rate_hz", "delay_samples", "discretization", "prewarp_hz"];

/// Whether the sweep of `man` has sampling axes (and summary.csv its sampling columns).
pub(super) fn sampled(man: &Manifest) -> bool {
    man.axes.iter().any(|(k, _)| k.starts_with("sampling."))
}

/// The header line of summary.csv (`sampled`: with the sampling columns).
pub(super) fn csv_header(sampled: bool) -> String {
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
        ["search_K", "search_T1", "search_T2", "tolerances_pct"]
            .into_iter()
            .map(|s| s.to_string()),
    );
    if sampled {
        head.extend(SAMPLING_COLUMNS.iter().map(|k| format!("sampling_{k}")));
    }
    head.extend(
        ["status", "K", "T1", "T2"]
            .into_iter()
            .chain(METRIC_COLUMNS)
            .chain(["objective_value", "failed"])
            .map(|s| s.to_string()),
    );
    let mut s = head.join(",");
    s.push('\n');
    s
}

/// One row of summary.csv, with its newline (`sampled`: with the sampling columns).
pub(super) fn csv_row(r: &Row, sampled: bool) -> String {
    let mut s = String::new();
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
    let discretization_at = f.len() + 2;
    if sampled {
        for k in SAMPLING_COLUMNS {
            f.push(cell(inp.get("sampling").and_then(|s| s.get(k))));
        }
    }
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
    let text = |i: usize| {
        i < 4 || i == status_at || i == f.len() - 1 || (sampled && i == discretization_at)
    };
    let cells: Vec<String> = f
        .iter()
        .enumerate()
        .map(|(i, x)| if text(i) { csv_cell(x) } else { csv_field(x) })
        .collect();
    s.push_str(&cells.join(","));
    s.push('\n');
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

/// What the summaries keep of one gyro's rows: counts, and per compensator option (in
/// the manifest's order) its feasibility map and Pareto series.
struct GyroAcc {
    count: [usize; 3],
    maps: Vec<FeasMap>,
    series: Vec<Series>,
}

/// Counts of met, infeasible, error.
fn status_slot(status: &str) -> usize {
    match status {
        "met" => 0,
        "infeasible" => 1,
        _ => 2,
    }
}

/// The summaries of `out/results.jsonl` (sorted by id) into `out`: summary.csv,
/// summary.md, explorer.html and two SVGs per gyro that has results here (named by
/// [`figure_stems`]). Returns the files written. What is written grows with the results
/// present, not with the sweep: a gyro or compensator option without results in this
/// directory (a shard's, or a run not finished) gets no figure and no section.
pub(super) fn write_summaries(out: &Path, man: &Manifest) -> Result<Vec<PathBuf>, SweepError> {
    let csv_path = out.join("summary.csv");
    let mut csv =
        AtomicFile::create(&csv_path).map_err(|e| io_err(&csv_path, "cannot write", e))?;
    let with_sampling = sampled(man);
    csv.write_all(csv_header(with_sampling).as_bytes())
        .map_err(|e| io_err(&csv_path, "cannot write", e))?;
    let mut explorer = Explorer::create(out, man)?;
    let mut acc: HashMap<String, GyroAcc> = HashMap::new();
    let mut total = [0usize; 3];
    let mut rows = 0usize;
    scan_jsonl(&out.join("results.jsonl"), "result", |l| {
        let r = Row::of(l.id, l.value);
        csv.write_all(csv_row(&r, with_sampling).as_bytes())
            .map_err(|e| io_err(&csv_path, "cannot write", e))?;
        explorer.add(&r)?;
        rows += 1;
        total[status_slot(&r.status)] += 1;
        let g = acc.entry(r.gyro.clone()).or_insert_with(|| GyroAcc {
            count: [0; 3],
            maps: man
                .compensators
                .iter()
                .map(|_| FeasMap::empty(man))
                .collect(),
            series: man.compensators.iter().map(|c| Series::new(c)).collect(),
        });
        g.count[status_slot(&r.status)] += 1;
        if let Some(c) = man.compensators.iter().position(|c| *c == r.compensator) {
            g.maps[c].add(man, &r);
            g.series[c].add(&r);
        }
        Ok(())
    })?;
    csv.commit()
        .map_err(|e| io_err(&csv_path, "cannot write", e))?;
    let mut files = vec![csv_path, explorer.finish()?];
    let mut md = md_overview(man, rows, total, &acc);
    let stems = figure_stems(&man.gyros);
    for (g, stem) in man.gyros.iter().zip(&stems) {
        let Some(a) = acc.get_mut(g.as_str()) else {
            continue;
        };
        let present: Vec<usize> = (0..man.compensators.len())
            .filter(|&c| a.series[c].rows > 0)
            .collect();
        let maps: Vec<(String, FeasMap)> = present
            .iter()
            .map(|&c| (man.compensators[c].clone(), a.maps[c].clone()))
            .collect();
        let series: Vec<Series> = present
            .iter()
            .map(|&c| std::mem::replace(&mut a.series[c], Series::new("")))
            .collect();
        md += &format!("## {}\n\n", md_text(g));
        md += &md_feasibility(out, man, g, stem, &maps, &mut files)?;
        md += &md_pareto(out, g, stem, series, &mut files)?;
    }
    files.push(write_text(&out.join("summary.md"), &md)?);
    Ok(files)
}

impl Row {
    /// The summaries' view of a result line.
    pub(super) fn of(id: &str, v: Value) -> Row {
        Row {
            id: id.to_string(),
            gyro: v["gyro"].as_str().unwrap_or("").to_string(),
            compensator: v["compensator"].as_str().unwrap_or("").to_string(),
            status: v["status"].as_str().unwrap_or("error").to_string(),
            v,
        }
    }
}

/// Head of summary.md: the sweep's shape, the counts, and one row of counts per gyro.
fn md_overview(
    man: &Manifest,
    rows: usize,
    total: [usize; 3],
    by_gyro: &HashMap<String, GyroAcc>,
) -> String {
    let mut md = String::new();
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
        rows,
        total[0],
        total[1],
        total[2],
        if man.shard.is_none() && rows < man.specs {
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
        let Some(a) = by_gyro.get(g.as_str()) else {
            absent += 1;
            continue;
        };
        md += &format!(
            "| {} | {} | {} | {} | {} |\n",
            md_text(g),
            a.count.iter().sum::<usize>(),
            a.count[0],
            a.count[1],
            a.count[2]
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
    g: &str,
    stem: &str,
    maps: &[(String, FeasMap)],
    files: &mut Vec<PathBuf>,
) -> Result<String, SweepError> {
    let mut md = String::new();
    let xk = man.map.first().cloned();
    let yk = man.map.get(1).cloned();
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
    for (c, m) in maps {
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
    let fname = format!("{stem}-feasibility.svg");
    files.push(write_text(
        &out.join(&fname),
        &svg_feasibility(g, xk.as_deref(), yk.as_deref(), maps),
    )?);
    md += &format!("![feasibility map of {}]({fname})\n\n", md_text(g));
    Ok(md)
}

/// The Pareto section of one gyro (a table of the front per compensator option, and its SVG).
fn md_pareto(
    out: &Path,
    g: &str,
    stem: &str,
    series: Vec<Series>,
    files: &mut Vec<PathBuf>,
) -> Result<String, SweepError> {
    let mut md = String::new();
    md += "### Pareto front: bandwidth vs cross error at 20 Hz (met designs)\n\n";
    md += "Non-dominated met designs: no other met design has both a higher bandwidth \
           and a lower cross error (main and cross channel of the outputs: compensated \
           where there is a compensator). ≥: bandwidth above the analysed range.\n\n";
    let mut drawn = Vec::new();
    for s in series {
        let front = s.front();
        md += &format!(
            "Compensator: {} ({} met designs, {} on the front)\n\n",
            md_text(&s.label),
            s.met,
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
                    sig(p.params[0], 4),
                    sig(p.params[1], 4),
                    sig(p.params[2], 4),
                    p.id
                );
            }
            md += "\n";
        }
        drawn.push((s.label.clone(), s.dots, front));
    }
    let fname = format!("{stem}-pareto.svg");
    files.push(write_text(&out.join(&fname), &svg_pareto(g, &drawn))?);
    md += &format!("![Pareto front of {}]({fname})\n\n", md_text(g));
    Ok(md)
}
