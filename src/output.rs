//! What a synthesis writes: `design.yaml` (the design-file format, so `dtg-synth verify`
//! reads it back), then its report (`report.md`, `report.html`, SVG figures) generated from
//! that design file alone, so `dtg-synth report design.yaml` regenerates it byte for
//! byte; and the terminal summary. Pure functions of the spec and the synthesis result:
//! same input, same bytes.

use crate::format::design::{
    objective_unit, ActiveConstraintRecord, CatalogMetrics, DesignRecord, DiscreteRecord,
    LoopRecord, Num, ObjectiveRecord,
};
use crate::model::RateSensor;
use crate::report;
use crate::spec::Spec;
use crate::synthesis::{self, Synthesis};
use crate::util::io::Durability;
use crate::verify::catalog::{compare_catalog, CatalogComparison};
use crate::verify::checks::{self, Check, Kind};
use serde_json::Value;

pub mod guard;

/// `design.yaml` as a JSON value (emitted as YAML by `crate::format::yaml`): the typed
/// [`DesignRecord`] with the report's metrics filled in.
pub fn design_value(spec: &Spec, spec_file: &str, r: &Synthesis) -> Value {
    design_value_with(spec, spec_file, r, compare_catalog(spec).as_ref())
}

/// [`design_value`] with the catalog comparison `compare_catalog(spec)` given.
pub fn design_value_with(
    spec: &Spec,
    spec_file: &str,
    r: &Synthesis,
    cat: Option<&CatalogComparison>,
) -> Value {
    let rs = RateSensor::new(spec.gyro.clone(), r.controller.clone());
    let mut rec = DesignRecord::new(spec, spec_file, r);
    let comp = r.compensator.as_ref().map(|d| &d.c);
    rec.metrics = report::metrics_json(&rs, comp, &r.metrics, &[]);
    let fs = spec.compensator.as_ref().and_then(|c| c.sample_rate_hz);
    rec.compensator_discrete = comp.zip(fs).map(|(c, fs)| {
        let (b, a) = crate::model::tustin::tustin(c, fs);
        DiscreteRecord::tustin(fs, &b, &a)
    });
    rec.catalog_metrics = cat.map(|c| {
        let crs = RateSensor::new(spec.gyro.clone(), c.lp);
        CatalogMetrics {
            lp: LoopRecord::of(&c.lp.into()).unwrap_or_default(),
            met: checks::all_met(&c.checks),
            metrics: report::metrics_json(&crs, None, &c.metrics, &[]),
        }
    });
    serde_json::to_value(&rec).unwrap_or(Value::Null)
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
    summary_text_with(spec, r, out_dir, compare_catalog(spec).as_ref())
}

/// [`summary_text`] with the catalog comparison `compare_catalog(spec)` given.
pub fn summary_text_with(
    spec: &Spec,
    r: &Synthesis,
    out_dir: &str,
    cat: Option<&CatalogComparison>,
) -> String {
    let mut s = String::new();
    s += &format!(
        "{}: {} — {}\n",
        crate::util::quote::terminal(&spec.name),
        if r.met { "met" } else { "INFEASIBLE" },
        report::controller_params_text(&r.controller, &spec.gyro)
    );
    let table = rows(r, cat);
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
    if let Some(why) = &r.compensator_failure {
        s += &format!("INFEASIBLE: the compensator could not be designed: {why}\n");
    }
    s += &format!(
        "objective {}{} = {} {}; {} convex solves (exact LPs, Clarabel SOCPs), {} outer iterations\n",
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
    s += &active_summary(spec, r);
    s += &format!(
        "wrote {out_dir}/design.yaml, {out_dir}/report.md, {out_dir}/report.html and the figures ({})\n",
        report::figure_files(spec.sampling.is_some()).join(", ")
    );
    s
}

/// "What sets the design": one line per active constraint (the report's words); for an
/// infeasible design, what binds and why it is not met (the report's list).
fn active_summary(spec: &Spec, r: &Synthesis) -> String {
    if r.met && r.analog_optimum.is_some() {
        return sampled_binding_summary(r);
    }
    let Some(list) = ActiveConstraintRecord::list(r, spec.objective) else {
        // the compensator's failure has its own line above
        let inf = crate::format::design::Infeasibility {
            compensator: None,
            ..crate::format::design::infeasibility(spec, r)
        };
        let lines = report::why_not_met_lines(&r.checks, Some(&inf), |k| k.to_string(), "");
        let mut s = String::from("why the requirements are not met:\n");
        for l in lines {
            s += &format!("  {}\n", crate::util::quote::terminal(&l));
        }
        return s;
    };
    let obj = ObjectiveRecord {
        name: spec.objective.name().to_string(),
        value: Num(r.objective_value),
        unit: objective_unit(spec.objective).to_string(),
    };
    let lines = report::active_lines(&list, &obj);
    if lines.is_empty() {
        return "what sets the design: no requirement or search bound binds\n".into();
    }
    let mut s = format!(
        "what sets the design{}:\n",
        if r.compensator.is_some() {
            " (the loop's objective; the compensator is designed after it)"
        } else {
            ""
        }
    );
    for l in lines {
        s += &format!("  {l}\n");
    }
    s
}

/// "What sets the design" of a sampled synthesis: the requirements at their limits by
/// the verifier's tolerance (the objective's sensitivities are the analog search's and
/// are not given for the sampled loop).
fn sampled_binding_summary(r: &Synthesis) -> String {
    let at: Vec<String> = checks::shortfalls(&r.checks)
        .iter()
        .filter(|s| s.binding && s.met)
        .map(|s| s.requirement.to_string())
        .collect();
    if at.is_empty() {
        return "what sets the design (sampled loop): no requirement is at its limit\n".into();
    }
    format!(
        "what sets the design (sampled loop): at their limits: {}\n",
        at.join(", ")
    )
}

/// Keys of `design.yaml` the JSON summary repeats, in this order (those present).
const SUMMARY_JSON_KEYS: [&str; 11] = [
    "name",
    "status",
    "gyro",
    "loop",
    "compensator",
    "implied_amplifier_gain_a_per_v",
    "objective",
    "checks",
    "active_constraints",
    "infeasibility",
    "band_cross_error",
];

/// The terminal summary as JSON (`dtg-synth SPEC --json`): the sections of `design.yaml`
/// that the text summary gives (status, loop, checks with limit, value and `met`,
/// objective, active constraints or why infeasible), taken from the design file's own
/// value so the two cannot disagree, and the output folder with the files written there.
/// Deterministic: no timing.
pub fn summary_json(design: &Value, out_dir: &str, files: &[String]) -> Value {
    let mut o = serde_json::Map::new();
    for key in SUMMARY_JSON_KEYS {
        if let Some(v) = design.get(key) {
            o.insert(key.to_string(), v.clone());
        }
    }
    o.insert(
        "output".into(),
        serde_json::json!({ "dir": out_dir, "files": files }),
    );
    Value::Object(o)
}

/// The form of the summary [`run_spec_as`] returns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SummaryFormat {
    /// [`summary_text`].
    Text,
    /// [`summary_json`], pretty-printed, with a final newline.
    Json,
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
    /// The default output folder holds another design or committed results
    /// ([`guard::check_default_dir`]); nothing was written.
    Overwrite(guard::OverwriteRefused),
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RunError::Input(e) => write!(f, "{e}"),
            RunError::Output { path, error } => write!(f, "{path}: cannot write output: {error}"),
            RunError::Overwrite(e) => write!(f, "{e}"),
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
/// (`bode.svg`, `nyquist.svg`, `cross_error.svg`, `step.svg`). The files are written as
/// one ([`crate::util::io::write_all_atomic`]: each to a temporary file, all renamed into
/// place only once every one was written), and nothing is written before the synthesis
/// and the report are done. An output that is the spec itself is refused (exit 1) before
/// the synthesis. Returns the synthesis and the terminal summary.
pub fn run_spec(
    spec_path: &std::path::Path,
    out: Option<&std::path::Path>,
) -> Result<(Synthesis, String), RunError> {
    run_spec_as(spec_path, out, SummaryFormat::Text)
}

/// Whether a run may change files of its default output folder that are not its own.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Overwrite {
    /// Refuse another spec's design or committed results ([`guard::check_default_dir`]).
    Guarded,
    /// `--force`: overwrite them.
    Forced,
}

/// [`run_spec`] with the summary in the given form.
pub fn run_spec_as(
    spec_path: &std::path::Path,
    out: Option<&std::path::Path>,
    format: SummaryFormat,
) -> Result<(Synthesis, String), RunError> {
    run_spec_with(spec_path, out, format, Overwrite::Guarded)
}

/// [`run_spec_as`], the default output folder guarded or not (`overwrite`). An explicit
/// `out` is never guarded: the folder was named.
pub fn run_spec_with(
    spec_path: &std::path::Path,
    out: Option<&std::path::Path>,
    format: SummaryFormat,
    overwrite: Overwrite,
) -> Result<(Synthesis, String), RunError> {
    let spec = crate::format::yaml::read_spec_to_synthesize(spec_path).map_err(RunError::Input)?;
    let spec_file = spec_path.display().to_string();
    let dir = out_dir(&spec, out);
    let design_path = dir.join("design.yaml");
    // Refuse before the synthesis: the spec must not be one of the files this run writes.
    let mut planned = vec![design_path.clone()];
    planned.extend(
        ["report.md", "report.html"]
            .iter()
            .chain(report::figure_files(spec.sampling.is_some()).iter())
            .map(|n| dir.join(n)),
    );
    refuse_overwriting_inputs(&[spec_path], &planned)?;
    // The catalog loop's verification does not depend on the synthesis: on another
    // thread meanwhile (the synthesis itself runs on rayon's pool).
    let (r, cat) = std::thread::scope(|sc| {
        let cat = sc.spawn(|| compare_catalog(&spec));
        let r = synthesis::synthesize(&spec);
        (r, cat.join())
    });
    let cat = cat.unwrap_or_else(|p| std::panic::resume_unwind(p));
    let design_v = design_value_with(&spec, &spec_file, &r, cat.as_ref());
    // The report is drawn from design.yaml's text, as `dtg-synth report` draws it.
    let design = crate::format::yaml::to_yaml(&design_v);
    let rep = report_doc_of_text(
        &design_path.display().to_string(),
        &design,
        &report::ReportOptions::default(),
    )?;
    let pieces = rep.file_pieces();
    let mut files: Vec<(std::path::PathBuf, Vec<&[u8]>)> =
        vec![(design_path, vec![design.as_bytes()])];
    files.extend(pieces_in(&dir, &pieces));
    if out.is_none() && overwrite == Overwrite::Guarded {
        guard::check_default_dir(&dir, spec_path, &files).map_err(RunError::Overwrite)?;
    }
    crate::util::io::create_dir_all(&dir).map_err(|e| RunError::Output {
        path: dir.display().to_string(),
        error: e,
    })?;
    let names: Vec<String> = files
        .iter()
        .filter_map(|(p, _)| p.file_name())
        .map(|n| n.to_string_lossy().into_owned())
        .collect();
    write_file_pieces(&[spec_path], &files)?;
    let dir_s = dir.display().to_string();
    let summary = match format {
        SummaryFormat::Text => summary_text_with(&spec, &r, &dir_s, cat.as_ref()),
        SummaryFormat::Json => {
            let v = summary_json(&design_v, &dir_s, &names);
            serde_json::to_string_pretty(&v).unwrap_or_else(|_| "null".into()) + "\n"
        }
    };
    Ok((r, summary))
}

/// The design file a synthesis writes, as reading its `design.yaml` gives it: the spec's
/// name, gyro and requirements, the loop and compensator found.
pub fn design_file_of(spec: &Spec, r: &Synthesis) -> crate::spec::DesignFile {
    crate::spec::DesignFile {
        name: spec.name.clone(),
        gyro: spec.gyro.clone(),
        controller: r.controller.clone(),
        compensator: r.compensator.as_ref().map(|d| d.c.clone()),
        requirements: Some(spec.requirements.clone()),
        sampling: spec.sampling,
        electronics: spec.electronics,
    }
}

/// Exit-1 refusal when an output path is an input file
/// ([`crate::util::io::refuse_overwriting_inputs`], the check of every command).
pub fn refuse_overwriting_inputs(
    inputs: &[&std::path::Path],
    outputs: &[std::path::PathBuf],
) -> Result<(), RunError> {
    crate::util::io::refuse_overwriting_inputs(inputs, outputs).map_err(|e| {
        let text = e.to_string();
        let prefix = format!("{}: ", e.output.display());
        RunError::Input(crate::spec::InputError {
            file: e.output.display().to_string(),
            field: None,
            line: None,
            message: text.strip_prefix(&prefix).unwrap_or(&text).to_string(),
        })
    })
}

/// The report files of a design file's text: parsed ([`crate::format::yaml::parse_design`]) and
/// read as a generic value for its output-only keys (both from one load,
/// [`crate::format::yaml::parse_design_and_value`]), then [`report::design_report`].
/// `file` names the design file in error messages; the report itself names only
/// `design.yaml`'s bare file name, so its bytes do not depend on where it lies.
pub fn report_files_of_text(
    file: &str,
    text: &str,
    opts: &report::ReportOptions,
) -> Result<report::ReportFiles, RunError> {
    report_doc_of_text(file, text, opts).map(report::ReportDoc::into_files)
}

/// The report document of a design file's text, before its files are made: the text
/// parsed ([`crate::format::yaml::parse_design_and_value`]), then [`design_report_doc_of`].
fn report_doc_of_text(
    file: &str,
    text: &str,
    opts: &report::ReportOptions,
) -> Result<report::ReportDoc, RunError> {
    // the typed design and the generic value, from one load of the text
    let (design, doc) =
        crate::format::yaml::parse_design_and_value(file, text).map_err(RunError::Input)?;
    design_report_doc_of(file, &design, &doc, opts)
}

/// [`report::design_report_doc`] of the design file `file` read as `design` and `doc`.
fn design_report_doc_of(
    file: &str,
    design: &crate::spec::DesignFile,
    doc: &Value,
    opts: &report::ReportOptions,
) -> Result<report::ReportDoc, RunError> {
    let source = std::path::Path::new(file)
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "design.yaml".into());
    report::design_report_doc(design, doc, &source, opts).map_err(|e| match e {
        report::ReportError::Sampled(e) => {
            RunError::Input(crate::verify::sampled::unbuildable(file, &e))
        }
        m @ report::ReportError::Figure(_) => RunError::Output {
            path: file.to_string(),
            error: std::io::Error::other(m),
        },
    })
}

/// A report's files ([`report::ReportDoc::file_pieces`]) as paths in `dir`, each with its
/// pieces' bytes, for [`write_file_pieces`].
fn pieces_in<'a>(
    dir: &'a std::path::Path,
    pieces: &'a [(String, Vec<std::borrow::Cow<'a, str>>)],
) -> impl Iterator<Item = (std::path::PathBuf, Vec<&'a [u8]>)> + 'a {
    pieces
        .iter()
        .map(move |(name, p)| (dir.join(name), p.iter().map(|x| x.as_bytes()).collect()))
}

/// Write the files of one run as one ([`crate::util::io::write_pieces_atomic_with`], each
/// file given as its pieces): nothing is replaced unless every file could be written, and
/// no output may be an input. Without fsync ([`Durability::Unsynced`]): the files are a
/// pure function of the spec or design file, which a rerun regenerates byte for byte, and
/// the ten device flushes would be most of a run's time (about 4 ms each here); the
/// renames keep every file whole for readers and against an interrupted run, but a power
/// loss within seconds of a run can leave a file old or empty.
fn write_file_pieces(
    inputs: &[&std::path::Path],
    files: &[(std::path::PathBuf, Vec<&[u8]>)],
) -> Result<Vec<std::path::PathBuf>, RunError> {
    let paths: Vec<std::path::PathBuf> = files.iter().map(|(p, _)| p.clone()).collect();
    refuse_overwriting_inputs(inputs, &paths)?;
    crate::util::io::write_pieces_atomic_with(files, Durability::Unsynced).map_err(|e| {
        RunError::Output {
            path: e.path.display().to_string(),
            error: std::io::Error::new(e.error.kind(), e.to_string()),
        }
    })?;
    Ok(paths)
}

/// `dtg-synth report DESIGN.yaml [--out DIR]`: regenerate `report.md`, `report.html` and
/// the figures of a design file into `out` (default: the design's folder), each written
/// as one run ([`write_file_pieces`]); none of them may be the design or one of
/// `extra_inputs` (an ADC file). Returns the files written and whether every requirement
/// is met.
pub fn write_design_report(
    design_path: &std::path::Path,
    out: Option<&std::path::Path>,
    opts: &report::ReportOptions,
    extra_inputs: &[&std::path::Path],
) -> Result<(Vec<std::path::PathBuf>, bool), RunError> {
    let file = design_path.display().to_string();
    // read_text gives the same messages as `verify` (missing file, directory, size, UTF-8).
    let text = crate::format::yaml::read_text(design_path).map_err(RunError::Input)?;
    let rep = report_doc_of_text(&file, &text, opts)?;
    let dir = match out {
        Some(d) => d.to_path_buf(),
        None => match design_path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => std::path::PathBuf::from("."),
        },
    };
    crate::util::io::create_dir_all(&dir).map_err(|e| RunError::Output {
        path: dir.display().to_string(),
        error: e,
    })?;
    let pieces = rep.file_pieces();
    let files: Vec<(std::path::PathBuf, Vec<&[u8]>)> = pieces_in(&dir, &pieces).collect();
    let mut inputs = vec![design_path];
    inputs.extend(extra_inputs);
    let written = write_file_pieces(&inputs, &files)?;
    Ok((written, rep.met))
}
