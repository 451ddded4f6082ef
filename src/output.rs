//! What a synthesis writes: `design.yaml` (the design-file format, so `dtg-synth verify`
//! reads it back), then its report (`report.md`, `report.html`, SVG figures) generated from
//! that design file alone, so `dtg-synth report design.yaml` regenerates it byte for
//! byte; and the terminal summary. Pure functions of the spec and the synthesis result:
//! same input, same bytes.

use crate::model::RateSensor;
use crate::report;
use crate::spec::{Objective, Requirements, Spec};
use crate::synthesis::bounds_hit;
use crate::synthesis::{self, Synthesis};
use crate::verify::catalog::{catalog_loop, compare_catalog, CatalogComparison};
use crate::verify::checks::shortfalls;
use crate::verify::checks::{self, Check, Kind};
use serde_json::{json, Map, Value};

fn requirements_json(r: &Requirements) -> Value {
    let mut o = Map::new();
    let mut put = |k: &str, v: Option<f64>| {
        if let Some(x) = v {
            o.insert(k.into(), report::num(x));
        }
    };
    put("bandwidth_hz", r.bandwidth_hz);
    put("gain_margin_db", r.gain_margin_db);
    put("phase_margin_deg", r.phase_margin_deg);
    put("cross_error_pct", r.cross_error_pct);
    // With a band the frequency is written only where it lies in the band (the parser
    // rejects a frequency outside it as a contradiction).
    let at_in_band = r
        .cross_error_band_hz
        .map(|[a, b]| r.cross_error_at_hz >= a && r.cross_error_at_hz <= b)
        .unwrap_or(true);
    if at_in_band {
        put("cross_error_at_hz", Some(r.cross_error_at_hz));
    }
    put("peak_db", r.peak_db);
    put("overshoot_pct", r.overshoot_pct);
    if let Some([a, b]) = r.cross_error_band_hz {
        o.insert(
            "cross_error_band_hz".into(),
            json!([report::num(a), report::num(b)]),
        );
    }
    Value::Object(o)
}

fn objective_unit(o: Objective) -> &'static str {
    match o {
        Objective::MinCrossError => "%",
        Objective::MaxPhaseMargin => "deg",
        Objective::MinGain => "N·m/rad",
    }
}

/// `design.yaml` as a JSON value (emitted as YAML by `crate::format::yaml`).
pub fn design_value(spec: &Spec, spec_file: &str, r: &Synthesis) -> Value {
    let rs = RateSensor::new(spec.gyro.clone(), r.lp);
    let mut o = Map::new();
    o.insert(
        "generated_by".into(),
        json!(format!(
            "dtg-synth {} from {}; regenerate with `dtg-synth {}`",
            env!("CARGO_PKG_VERSION"),
            spec_file,
            spec_file
        )),
    );
    o.insert("name".into(), json!(spec.name));
    if catalog_loop(spec).is_some() {
        o.insert("gyro".into(), json!(spec.gyro.name));
    } else {
        let g = &spec.gyro;
        let mut gm = Map::new();
        gm.insert("name".into(), json!(g.name));
        gm.insert("A".into(), report::num(g.a));
        gm.insert("H".into(), report::num(g.h));
        gm.insert("angle_sensor_gain".into(), report::num(g.angle_sensor_gain));
        gm.insert("torquer_gain".into(), report::num(g.torquer_gain));
        gm.insert("amplifier_gain".into(), report::num(g.amplifier_gain));
        if let Some(x) = g.rate_range_dps {
            gm.insert("rate_range_dps".into(), report::num(x));
        }
        o.insert("gyro".into(), Value::Object(gm));
    }
    o.insert(
        "loop".into(),
        json!({"K": report::num(r.lp.k), "T1": report::num(r.lp.t1), "T2": report::num(r.lp.t2)}),
    );
    if let Some(d) = &r.compensator {
        let nums: Vec<Value> = d.c.num.iter().map(|&x| report::num(x)).collect();
        let dens: Vec<Value> = d.c.den.iter().map(|&x| report::num(x)).collect();
        o.insert("compensator".into(), json!({"num": nums, "den": dens}));
        if let Some(fs) = spec.compensator.as_ref().and_then(|c| c.sample_rate_hz) {
            let (bz, az) = crate::synthesis::compensator::tustin(&d.c, fs);
            o.insert(
                "compensator_discrete".into(),
                json!({"method": "tustin", "sample_rate_hz": report::num(fs),
                       "form": "C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]",
                       "b": bz.iter().map(|&x| report::num(x)).collect::<Vec<_>>(),
                       "a": az.iter().map(|&x| report::num(x)).collect::<Vec<_>>()}),
            );
        }
    }
    o.insert("requirements".into(), requirements_json(&spec.requirements));
    o.insert(
        "status".into(),
        json!(if r.met { "met" } else { "infeasible" }),
    );
    o.insert(
        "objective".into(),
        json!({"name": spec.objective.name(), "value": report::num(r.objective_value),
               "unit": objective_unit(spec.objective)}),
    );
    o.insert(
        "implied_amplifier_gain_a_per_v".into(),
        report::num(spec.gyro.implied_amplifier_gain(r.lp.k)),
    );
    o.insert("checks".into(), report::checks_json(&r.checks));
    if !r.met {
        let sf: Vec<Value> = shortfalls(&r.checks)
            .iter()
            .filter(|s| s.binding)
            .map(|s| {
                json!({"requirement": s.requirement, "limit": report::num(s.limit),
                       "achieved": report::opt(s.achieved), "shortfall": report::num(s.shortfall),
                       "unit": s.unit(), "met": s.met})
            })
            .collect();
        o.insert(
            "infeasibility".into(),
            json!({"binding": sf, "search_bounds_hit": bounds_hit(spec, &r.lp)}),
        );
    }
    let comp = r.compensator.as_ref().map(|d| &d.c);
    o.insert(
        "metrics".into(),
        report::metrics_json(&rs, comp, &r.metrics, &[]),
    );
    if let Some(bc) = &r.band_cross {
        o.insert(
            "band_cross_error".into(),
            json!({"band_hz": [report::num(bc.band_hz[0]), report::num(bc.band_hz[1])],
                   "loop_worst_pct": report::num(bc.loop_only.1), "loop_worst_at_hz": report::num(bc.loop_only.0),
                   "compensated_worst_pct": report::num(bc.compensated.1),
                   "compensated_worst_at_hz": report::num(bc.compensated.0)}),
        );
    }
    if let Some(rb) = &r.robust {
        let mut ro = Map::new();
        ro.insert(
            "tolerances".into(),
            serde_json::to_value(spec.tolerances.unwrap_or_default()).unwrap_or(Value::Null),
        );
        ro.insert(
            "design_plants".into(),
            json!(crate::verify::robust::plant_set(&spec.gyro, spec.tolerances.as_ref()).len()),
        );
        ro.insert("samples_per_axis".into(), json!(rb.per_axis));
        ro.insert("samples".into(), json!(rb.samples));
        ro.insert("all_stable".into(), json!(rb.all_stable));
        ro.insert("worst_checks".into(), report::checks_json(&rb.checks));
        if let Some((v, at)) = rb.worst_band_cross_pct {
            ro.insert("worst_band_cross_pct".into(), report::num(v));
            ro.insert(
                "worst_band_cross_at".into(),
                json!({"A_factor": report::num(at[0]), "H_factor": report::num(at[1]),
                       "K_factor": report::num(at[2]), "freq_hz": report::num(at[3])}),
            );
        }
        o.insert("robust".into(), Value::Object(ro));
    }
    if let Some(c) = compare_catalog(spec) {
        let crs = RateSensor::new(spec.gyro.clone(), c.lp);
        o.insert(
            "catalog_metrics".into(),
            json!({"loop": {"K": report::num(c.lp.k), "T1": report::num(c.lp.t1), "T2": report::num(c.lp.t2)},
                   "met": checks::all_met(&c.checks),
                   "metrics": report::metrics_json(&crs, None, &c.metrics, &[])}),
        );
    }
    o.insert(
        "search_record".into(),
        serde_json::to_value(&r.record).unwrap_or(Value::Null),
    );
    Value::Object(o)
}

fn value_str(v: Option<f64>) -> String {
    match v {
        Some(x) if x.is_finite() => report::sig(x, 4),
        Some(_) | None => "none (no crossover)".into(),
    }
}

fn limit_str(c: &Check) -> String {
    format!(
        "{} {}",
        if c.kind() == Kind::Min { ">=" } else { "<=" },
        report::sig(c.limit, 4)
    )
}

/// Requirement rows: (requirement with unit, limit, achieved, pass, catalog achieved).
fn rows(r: &Synthesis, cat: Option<&CatalogComparison>) -> Vec<[String; 5]> {
    r.checks
        .iter()
        .map(|c| {
            let cat_v = cat
                .and_then(|cc| cc.checks.iter().find(|x| x.requirement == c.requirement))
                .map(|x| {
                    format!(
                        "{} ({})",
                        value_str(x.value),
                        if x.met { "pass" } else { "FAIL" }
                    )
                })
                .unwrap_or_else(|| "-".into());
            let name = if c.unit().is_empty() {
                c.requirement.to_string()
            } else {
                format!("{} [{}]", c.requirement, c.unit())
            };
            [
                name,
                limit_str(c),
                value_str(c.value),
                if c.met { "pass".into() } else { "FAIL".into() },
                cat_v,
            ]
        })
        .collect()
}

/// The short terminal summary.
pub fn summary_text(spec: &Spec, r: &Synthesis, out_dir: &str) -> String {
    let cat = compare_catalog(spec);
    let mut s = String::new();
    s += &format!(
        "{}: {} — K = {} N·m/rad, T1 = {} s, T2 = {} s (amplifier gain {} A/V)\n",
        spec.name,
        if r.met { "met" } else { "INFEASIBLE" },
        report::sig(r.lp.k, 5),
        report::sig(r.lp.t1, 5),
        report::sig(r.lp.t2, 5),
        report::sig(spec.gyro.implied_amplifier_gain(r.lp.k), 4)
    );
    let table = rows(r, cat.as_ref());
    let head = ["requirement", "limit", "achieved", "", "catalog loop"];
    let mut w = head.map(|h| h.chars().count());
    for row in &table {
        for (i, c) in row.iter().enumerate() {
            w[i] = w[i].max(c.chars().count());
        }
    }
    let line = |cells: [&str; 5]| {
        let mut l = String::new();
        for (i, c) in cells.iter().enumerate() {
            l += &format!("{:<width$}  ", c, width = w[i]);
        }
        l.trim_end().to_string() + "\n"
    };
    s += &line(head);
    for row in &table {
        s += &line([&row[0], &row[1], &row[2], &row[3], &row[4]]);
    }
    s += &format!(
        "objective {}{} = {} {}; {} convex solves (Clarabel), {} outer iterations\n",
        spec.objective.name(),
        if r.compensator.is_some() {
            " (loop alone)"
        } else {
            ""
        },
        report::sig(r.objective_value, 5),
        objective_unit(spec.objective),
        r.record.convex_solves,
        r.record.outer_iterations
    );
    s += &format!(
        "wrote {out_dir}/design.yaml, {out_dir}/report.md, {out_dir}/report.html and the figures ({})\n",
        report::FIGURE_FILES.join(", ")
    );
    s
}

/// Why a run could not produce its outputs.
#[derive(Debug)]
pub enum RunError {
    Input(crate::spec::InputError),
    /// The output folder or a file in it could not be written.
    Output {
        path: String,
        error: std::io::Error,
    },
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RunError::Input(e) => write!(f, "{e}"),
            RunError::Output { path, error } => write!(f, "{path}: cannot write output: {error}"),
        }
    }
}

/// Output folder of a spec: `--out DIR` or `results/<name>/`.
pub fn out_dir(spec: &Spec, out: Option<&std::path::Path>) -> std::path::PathBuf {
    out.map(|p| p.to_path_buf())
        .unwrap_or_else(|| std::path::Path::new("results").join(&spec.name))
}

/// Read a spec, synthesize, and write `design.yaml` and, generated from that design file
/// alone ([`report_files_of_text`]), `report.md`, `report.html` and the figures
/// (`bode.svg`, `nyquist.svg`, `cross_error.svg`, `step.svg`). Every file is written
/// atomically (a temporary file renamed into place) and nothing is written before the
/// synthesis and the report are done. Returns the synthesis and the terminal summary.
pub fn run_spec(
    spec_path: &std::path::Path,
    out: Option<&std::path::Path>,
) -> Result<(Synthesis, String), RunError> {
    let spec = crate::format::yaml::read_spec(spec_path).map_err(RunError::Input)?;
    let spec_file = spec_path.display().to_string();
    let r = synthesis::synthesize(&spec);
    let dir = out_dir(&spec, out);
    let design = crate::format::yaml::to_yaml(&design_value(&spec, &spec_file, &r));
    let design_path = dir.join("design.yaml");
    let rep = report_files_of_text(
        &design_path.display().to_string(),
        &design,
        &report::ReportOptions::default(),
    )?;
    let err = |p: &std::path::Path, e| RunError::Output {
        path: p.display().to_string(),
        error: e,
    };
    std::fs::create_dir_all(&dir).map_err(|e| err(&dir, e))?;
    crate::util::io::write_atomic(&design_path, design.as_bytes())
        .map_err(|e| err(&design_path, e))?;
    write_files(&dir, &rep.files)?;
    let summary = summary_text(&spec, &r, &dir.display().to_string());
    Ok((r, summary))
}

/// The report files of a design file's text: parsed ([`crate::format::yaml::parse_design`]) and
/// read as a generic value for its output-only keys, then [`report::design_report`].
/// `file` names the design file in error messages; the report itself names only
/// `design.yaml`'s bare file name, so its bytes do not depend on where it lies.
pub fn report_files_of_text(
    file: &str,
    text: &str,
    opts: &report::ReportOptions,
) -> Result<report::ReportFiles, RunError> {
    let design = crate::format::yaml::parse_design(file, text).map_err(RunError::Input)?;
    let doc = crate::format::yaml::parse_value(file, text).map_err(RunError::Input)?;
    let source = std::path::Path::new(file)
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "design.yaml".into());
    report::design_report(&design, &doc, &source, opts).map_err(|m| RunError::Output {
        path: file.to_string(),
        error: std::io::Error::other(m),
    })
}

fn write_files(
    dir: &std::path::Path,
    files: &[(String, String)],
) -> Result<Vec<std::path::PathBuf>, RunError> {
    let mut written = Vec::new();
    for (name, text) in files {
        let p = dir.join(name);
        crate::util::io::write_atomic(&p, text.as_bytes()).map_err(|e| RunError::Output {
            path: p.display().to_string(),
            error: e,
        })?;
        written.push(p);
    }
    Ok(written)
}

/// `dtg-synth report DESIGN.yaml [--out DIR]`: regenerate `report.md`, `report.html` and
/// the figures of a design file into `out` (default: the design's folder), each written
/// atomically. Returns the files written and whether every requirement is met.
pub fn write_design_report(
    design_path: &std::path::Path,
    out: Option<&std::path::Path>,
    opts: &report::ReportOptions,
) -> Result<(Vec<std::path::PathBuf>, bool), RunError> {
    let file = design_path.display().to_string();
    // read_design gives the same messages as `verify` (missing file, directory, UTF-8).
    crate::format::yaml::read_design(design_path).map_err(RunError::Input)?;
    let text = std::fs::read_to_string(design_path).map_err(|e| RunError::Output {
        path: file.clone(),
        error: e,
    })?;
    let rep = report_files_of_text(&file, &text, opts)?;
    let dir = match out {
        Some(d) => d.to_path_buf(),
        None => match design_path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => std::path::PathBuf::from("."),
        },
    };
    std::fs::create_dir_all(&dir).map_err(|e| RunError::Output {
        path: dir.display().to_string(),
        error: e,
    })?;
    let written = write_files(&dir, &rep.files)?;
    Ok((written, rep.met))
}
