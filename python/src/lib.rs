//! `dtg_synth._native`: the library's entry points, called as the command line calls them
//! (src/bin/dtg-synth), for the Python package (python/dtg_synth/__init__.py), which turns
//! the JSON texts returned here into dicts, numpy arrays and python-control systems.
//!
//! Every call releases the GIL while the library works. Bad input raises `ValueError` with
//! the CLI's message (file, field, line); a panic of the library (a numerical failure on an
//! extreme but valid input) raises `ValueError` with the message of the CLI's `guarded`,
//! never crosses into Python. Output errors raise `OSError`.

use dtg_synth::format::{export, yaml};
use dtg_synth::model::RateSensor;
use dtg_synth::output::{self, RunError};
use dtg_synth::spec::{DesignFile, InputError, Spec, DEFAULT_CROSS_ERROR_AT_HZ};
use dtg_synth::synthesis::Synthesis;
use dtg_synth::util::io::{self, Durability};
use dtg_synth::verify::catalog::{compare_catalog, CatalogComparison};
use dtg_synth::verify::checks;
use dtg_synth::{report, sweep};
use num_complex::Complex64;
use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::prelude::*;
use serde_json::Value;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::time::Duration;

/// The name of a spec or design given as YAML text, in messages and `generated_by`.
const TEXT_FILE: &str = "<string>";
/// The name of a spec or design given as a dict.
const DICT_FILE: &str = "<dict>";

/// How the Python layer passes an input: its kind and its text.
#[derive(Clone, Copy)]
enum Kind {
    /// A file path.
    Path,
    /// YAML text.
    Yaml,
    /// A dict, as JSON text (`json.dumps`).
    Json,
}

impl Kind {
    fn parse(kind: &str) -> PyResult<Kind> {
        match kind {
            "path" => Ok(Kind::Path),
            "yaml" => Ok(Kind::Yaml),
            "json" => Ok(Kind::Json),
            _ => Err(PyValueError::new_err(format!(
                "unknown input kind {kind:?} (path, yaml or json)"
            ))),
        }
    }
}

fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

fn run_error(e: RunError) -> PyErr {
    match e {
        RunError::Output { .. } => PyOSError::new_err(e.to_string()),
        RunError::Input(_) | RunError::Overwrite(_) => value_error(e),
    }
}

/// Run `f`, a panic becoming the CLI's input error for `file` (src/bin/dtg-synth/main.rs,
/// `guarded`): "FILE: the design could not be evaluated (...): MESSAGE".
fn guarded<T>(file: &str, f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|p| {
        let msg = p
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| p.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown failure".into());
        Err(value_error(InputError {
            file: file.to_string(),
            field: None,
            line: None,
            message: format!(
                "the design could not be evaluated (parameters out of numerical range?): {msg}"
            ),
        }))
    })
}

/// A dict's JSON as the YAML text the parsers read. Lines of that text mean nothing to
/// the caller, so errors name the field only.
fn dict_yaml(json: &str) -> Result<String, InputError> {
    let v: Value = serde_json::from_str(json).map_err(|e| InputError {
        file: DICT_FILE.into(),
        field: None,
        line: None,
        message: format!("not a JSON-like dict: {e}"),
    })?;
    Ok(yaml::to_yaml(&v))
}

fn without_line(mut e: InputError) -> InputError {
    e.line = None;
    e
}

/// A spec and the name of its file (as `design.yaml`'s `generated_by` gives it), and its
/// path when read from one.
fn load_spec(kind: Kind, source: &str) -> Result<(Spec, String, Option<PathBuf>), InputError> {
    match kind {
        Kind::Path => {
            let p = PathBuf::from(source);
            let spec = yaml::read_spec(&p)?;
            Ok((spec, p.display().to_string(), Some(p)))
        }
        Kind::Yaml => Ok((yaml::parse_spec(TEXT_FILE, source)?, TEXT_FILE.into(), None)),
        Kind::Json => {
            let text = dict_yaml(source)?;
            let spec = yaml::parse_spec(DICT_FILE, &text).map_err(without_line)?;
            Ok((spec, DICT_FILE.into(), None))
        }
    }
}

fn load_design(kind: Kind, source: &str) -> Result<(DesignFile, String), InputError> {
    match kind {
        Kind::Path => {
            let p = Path::new(source);
            Ok((yaml::read_design(p)?, p.display().to_string()))
        }
        Kind::Yaml => Ok((yaml::parse_design(TEXT_FILE, source)?, TEXT_FILE.into())),
        Kind::Json => {
            let text = dict_yaml(source)?;
            let d = yaml::parse_design(DICT_FILE, &text).map_err(without_line)?;
            Ok((d, DICT_FILE.into()))
        }
    }
}

/// A design file, read and validated (`Design.design_file()`, or `load_design`).
#[pyclass(frozen, module = "dtg_synth._native")]
struct NativeDesignFile {
    design: DesignFile,
    /// The file it was read from, for messages.
    file: String,
}

#[pymethods]
impl NativeDesignFile {
    #[getter]
    fn name(&self) -> &str {
        &self.design.name
    }
    #[getter]
    fn file(&self) -> &str {
        &self.file
    }

    /// `dtg-synth verify FILE --json`, as JSON text.
    fn verify_json(&self, py: Python<'_>) -> PyResult<String> {
        py.detach(|| guarded(&self.file, || Ok(verify_value(&self.design).to_string())))
    }

    /// Main and cross channel (w_x_meas/w_x, w_y_meas/w_x) at each frequency, Hz, with
    /// the compensator when there is one (as `verify` evaluates them).
    fn main_cross(
        &self,
        py: Python<'_>,
        f_hz: Vec<f64>,
    ) -> PyResult<(Vec<Complex64>, Vec<Complex64>)> {
        if let Some(f) = f_hz.iter().find(|f| !f.is_finite()) {
            return Err(value_error(format!("f_hz: {f} is not a finite frequency")));
        }
        py.detach(|| {
            guarded(&self.file, || {
                let rs = RateSensor::new(self.design.gyro.clone(), self.design.controller.clone());
                let comp = self.design.compensator.as_ref();
                Ok(f_hz
                    .iter()
                    .map(|&f| dtg_synth::verify::outputs_hz(&rs, comp, f))
                    .unzip())
            })
        })
    }

    /// `dtg-synth export FILE --to json-ss`: the state-space matrices and transfer
    /// functions, as JSON text.
    fn export_json_ss(&self, py: Python<'_>) -> PyResult<String> {
        py.detach(|| {
            guarded(&self.file, || {
                export::export(&self.design, export::Target::JsonSs).map_err(value_error)
            })
        })
    }
}

/// `dtg-synth verify FILE --json` of a design file (src/bin/dtg-synth/verify.rs): the
/// requirements it holds (or the defaults), verified at 20 Hz and the requirement's cross
/// frequency.
fn verify_value(design: &DesignFile) -> Value {
    let req = design.requirements.clone().unwrap_or_default();
    let rs = RateSensor::new(design.gyro.clone(), design.controller.clone());
    let comp = design.compensator.as_ref();
    let mut freqs = vec![DEFAULT_CROSS_ERROR_AT_HZ];
    if req.cross_error_at_hz != DEFAULT_CROSS_ERROR_AT_HZ {
        freqs.push(req.cross_error_at_hz);
    }
    let m = dtg_synth::verify::verify(&rs, comp, &freqs);
    let chk = checks::check(&req, &rs, comp, &m);
    report::verify_json(design, &m, &chk)
}

/// A synthesis of a spec: the result of `dtg-synth SPEC` before its files are written.
#[pyclass(frozen, module = "dtg_synth._native")]
struct Synthesized {
    spec: Spec,
    /// The spec's file as `design.yaml` names it.
    spec_file: String,
    /// The spec's path, which `write` must not overwrite.
    spec_path: Option<PathBuf>,
    r: Synthesis,
    /// The catalog loop's verification, computed when first needed.
    cat: OnceLock<Option<CatalogComparison>>,
    /// `design.yaml` as a value, computed when first needed.
    design_v: OnceLock<Value>,
}

impl Synthesized {
    fn cat(&self) -> Option<&CatalogComparison> {
        self.cat
            .get_or_init(|| compare_catalog(&self.spec))
            .as_ref()
    }

    fn design_value(&self) -> &Value {
        self.design_v.get_or_init(|| {
            output::design_value_with(&self.spec, &self.spec_file, &self.r, self.cat())
        })
    }
}

#[pymethods]
impl Synthesized {
    #[getter]
    fn name(&self) -> &str {
        &self.spec.name
    }

    /// `design.yaml`'s status: "met" or "infeasible".
    #[getter]
    fn status(&self) -> &'static str {
        if self.r.met {
            "met"
        } else {
            "infeasible"
        }
    }

    /// The objective's value (the verifier's figure: percent, degrees or K).
    #[getter]
    fn objective(&self) -> f64 {
        self.r.objective_value
    }

    #[getter]
    fn objective_name(&self) -> &'static str {
        self.spec.objective.name()
    }

    /// `design.yaml` as JSON text.
    fn design_json(&self, py: Python<'_>) -> PyResult<String> {
        py.detach(|| guarded(&self.spec_file, || Ok(self.design_value().to_string())))
    }

    /// `design.yaml`'s text.
    fn design_yaml(&self, py: Python<'_>) -> PyResult<String> {
        py.detach(|| guarded(&self.spec_file, || Ok(yaml::to_yaml(self.design_value()))))
    }

    /// The design file the synthesis writes, as `verify` reads it back.
    fn design_file(&self) -> NativeDesignFile {
        NativeDesignFile {
            design: output::design_file_of(&self.spec, &self.r),
            file: self.spec_file.clone(),
        }
    }

    /// Write `design.yaml` and the report (`report.md`, `report.html`, the figures) into
    /// `dir` as `dtg-synth SPEC --out DIR` does: the report generated from the design
    /// file's text, every file written as one (all or none replaced); the spec itself is
    /// never overwritten. Returns the paths written.
    fn write(&self, py: Python<'_>, dir: PathBuf) -> PyResult<Vec<PathBuf>> {
        py.detach(|| guarded(&self.spec_file, || self.write_files(&dir)))
    }
}

impl Synthesized {
    fn write_files(&self, dir: &Path) -> PyResult<Vec<PathBuf>> {
        let design_path = dir.join("design.yaml");
        let text = yaml::to_yaml(self.design_value());
        let rep = output::report_files_of_text(
            &design_path.display().to_string(),
            &text,
            &report::ReportOptions::default(),
        )
        .map_err(run_error)?;
        let mut files: Vec<(PathBuf, &[u8])> = vec![(design_path, text.as_bytes())];
        files.extend(rep.files.iter().map(|(n, t)| (dir.join(n), t.as_bytes())));
        let paths: Vec<PathBuf> = files.iter().map(|(p, _)| p.clone()).collect();
        if let Some(sp) = &self.spec_path {
            output::refuse_overwriting_inputs(&[sp.as_path()], &paths).map_err(run_error)?;
        }
        io::create_dir_all(dir).map_err(|e| {
            PyOSError::new_err(format!("{}: cannot write output: {e}", dir.display()))
        })?;
        io::write_all_atomic_with(&files, Durability::Unsynced)
            .map_err(|e| PyOSError::new_err(e.to_string()))?;
        Ok(paths)
    }
}

/// Read (or parse) a spec and synthesize its loop, as `dtg-synth SPEC` does before it
/// writes anything.
#[pyfunction]
fn synthesize(py: Python<'_>, kind: &str, source: &str) -> PyResult<Synthesized> {
    let kind = Kind::parse(kind)?;
    py.detach(|| {
        let (spec, spec_file, spec_path) = load_spec(kind, source).map_err(value_error)?;
        let r = guarded(&spec_file, || Ok(dtg_synth::synthesis::synthesize(&spec)))?;
        Ok(Synthesized {
            spec,
            spec_file,
            spec_path,
            r,
            cat: OnceLock::new(),
            design_v: OnceLock::new(),
        })
    })
}

/// Read (or parse) a design file, as `dtg-synth verify` does.
#[pyfunction]
fn design_file(py: Python<'_>, kind: &str, source: &str) -> PyResult<NativeDesignFile> {
    let kind = Kind::parse(kind)?;
    py.detach(|| {
        let (design, file) = load_design(kind, source).map_err(value_error)?;
        Ok(NativeDesignFile { design, file })
    })
}

/// `dtg-synth catalog --json`, as JSON text.
#[pyfunction]
fn catalog_json(py: Python<'_>) -> PyResult<String> {
    py.detach(|| guarded("catalog", || Ok(report::catalog_table().json().to_string())))
}

/// The most sweep worker threads worth starting here (`--jobs` is capped at it).
#[pyfunction]
fn max_jobs() -> usize {
    sweep::max_jobs()
}

/// Poll for Python signals (Ctrl-C) this often while a sweep runs.
const SIGNAL_POLL: Duration = Duration::from_millis(100);

/// `dtg-synth sweep FILE [--out DIR] [--jobs N]` (src/bin/dtg-synth/sweep.rs) without its
/// display: the run's report as JSON text, `out` the output folder. A KeyboardInterrupt
/// (Ctrl-C) stops the taking of new specs as the CLI's first signal does; the specs in
/// flight finish, the summary is written, and the interrupt is raised (the sweep resumes
/// where it stopped on the next call).
#[pyfunction]
#[pyo3(signature = (file, out=None, jobs=None))]
fn run_sweep(
    py: Python<'_>,
    file: PathBuf,
    out: Option<PathBuf>,
    jobs: Option<usize>,
) -> PyResult<String> {
    if jobs == Some(0) {
        return Err(value_error("jobs must be at least 1"));
    }
    let plan = py
        .detach(|| yaml::read_sweep_plan(&file))
        .map_err(value_error)?;
    let out = out.unwrap_or_else(|| sweep::default_out(&plan.name, None));
    let outputs = sweep::output_files(&plan, &out);
    io::refuse_overwriting_inputs(&[file.as_path()], &outputs).map_err(value_error)?;
    let mut interrupt: Option<PyErr> = None;
    let result = py.detach(|| {
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::scope(|sc| {
            sc.spawn(|| {
                let progress = |_: sweep::ProgressEvent<'_>| {};
                let opts = sweep::RunOptions {
                    out: &out,
                    shard: None,
                    jobs,
                    progress: &progress,
                };
                let r = catch_unwind(AssertUnwindSafe(|| sweep::run(&plan, &opts)));
                let _ = tx.send(r);
            });
            loop {
                match rx.recv_timeout(SIGNAL_POLL) {
                    Ok(r) => return r,
                    Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {
                        if interrupt.is_none() {
                            interrupt = Python::attach(|py| py.check_signals().err());
                        }
                        if interrupt.is_some() {
                            sweep::request_stop();
                        }
                    }
                    Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => {
                        return Err(Box::new("the sweep thread ended without a result")
                            as Box<dyn std::any::Any + Send>)
                    }
                }
            }
        })
    });
    let r = match result {
        Ok(r) => r.map_err(|e| match e {
            sweep::SweepError::Input(_) => value_error(e),
            sweep::SweepError::Output(_) => PyOSError::new_err(e.to_string()),
        })?,
        Err(p) => {
            let msg = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown failure".into());
            return Err(value_error(format!(
                "{}: the sweep failed: {msg}",
                file.display()
            )));
        }
    };
    if let Some(e) = interrupt {
        return Err(e);
    }
    let files: Vec<String> = r.files.iter().map(|p| p.display().to_string()).collect();
    Ok(serde_json::json!({
        "sweep": plan.name,
        "out": out.display().to_string(),
        "specs": r.specs,
        "resumed": r.resumed,
        "ran": r.ran,
        "met": r.met,
        "infeasible": r.infeasible,
        "errors": r.errors,
        "interrupted": r.interrupted,
        "complete": r.complete(),
        "wall_s": r.wall_s,
        "threads": r.threads,
        "files": files,
    })
    .to_string())
}

/// A panic inside the guard, for the tests: what any panic of the library becomes in
/// Python (`ValueError` naming `file`).
#[pyfunction]
fn _panic_in_guard(file: &str, message: &str) -> PyResult<()> {
    guarded(file, || std::panic::panic_any(message.to_string()))
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<Synthesized>()?;
    m.add_class::<NativeDesignFile>()?;
    m.add_function(wrap_pyfunction!(synthesize, m)?)?;
    m.add_function(wrap_pyfunction!(design_file, m)?)?;
    m.add_function(wrap_pyfunction!(catalog_json, m)?)?;
    m.add_function(wrap_pyfunction!(max_jobs, m)?)?;
    m.add_function(wrap_pyfunction!(run_sweep, m)?)?;
    m.add_function(wrap_pyfunction!(_panic_in_guard, m)?)?;
    Ok(())
}
