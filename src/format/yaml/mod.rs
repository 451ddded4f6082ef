//! YAML parsing of specs and design files (the only module that uses serde_yaml).
//!
//! The text is parsed into a `serde_yaml::Value`, then validated by hand, field by field,
//! so that every error names the field (a dotted path such as `loop.K`) and, where it can
//! be found, the line of that field in the file. `serde_yaml::Value` carries no positions,
//! so the locator reads the text again with a span-aware parser (saphyr-parser) when an
//! error needs a line. It never fails hard: where it cannot find a key, the line is the
//! parent's, or none.
//!
//! Rules common to both kinds of file:
//! - an optional key whose value is null (`key:` or `key: ~`) counts as absent;
//! - numbers must be YAML numbers (a quoted `"0.3"` is a string), finite (no `.nan`,
//!   `.inf`), and in range: every physical parameter has a documented plausible range
//!   (`crate::spec::ranges`, docs/hostile-input.md), wide enough for any real gyro and
//!   narrow enough that the numerics (polynomial coefficients up to A²T1²T2⁴, frequency
//!   ranges from the time constants, H/A and K/H) stay far from overflow and underflow;
//! - unknown keys are errors, naming the key (design files: except the output-only keys
//!   that the synthesis writes, which are ignored).

mod adc;
mod compensator;
mod controller;
mod ctx;
mod electronics;
mod limits;
mod locator;
mod sampling;
mod spec;
mod sweep;
mod sweep_points;
mod sweep_sampling;
mod unit;

pub use adc::{parse_adcs, read_adcs};
pub use limits::{MAX_INPUT_BYTES, MAX_NESTING_DEPTH};
pub use sampling::read_spec_to_sample;
pub use sweep::{parse_sweep, plan_sweep, read_sweep, read_sweep_plan};
pub use unit::{parse_unit, parse_unit_file, read_unit, read_unit_file, UnitFile};

use crate::spec::{
    DesignFile, InputError, Objective, Requirements, SearchBounds, SearchedController, Spec,
};
use crate::util::fmt::yaml_float_text;
use compensator::compensator;
use ctx::{name_or_file_stem, Ctx, Table, R};
use serde_yaml::Value;
use spec::{compensator_spec, gyro, objective, requirements, search, spec_name, tolerances};
use std::path::Path;

// ---------------------------------------------------------------------------------------
// Public API
// ---------------------------------------------------------------------------------------

/// Parse and validate a synthesis spec. `file` is the path as the user wrote it.
pub fn parse_spec(file: &str, text: &str) -> Result<Spec, InputError> {
    let text = limits::strip_bom(text);
    let ctx = Ctx::new(file, text);
    let root = ctx.load(text, SPEC_KEYS)?;
    let top = ctx
        .table(&root, Vec::new(), SPEC_KEYS, &[])
        .map_err(|e| not_a_spec_hint(e, &root))?;

    let name = spec_name(&ctx, &top)?;
    let gyro = gyro(&ctx, ctx.require(&top, "gyro")?, top.path_of("gyro"))?;
    let controller = match top.get("controller") {
        Some(v) => controller::spec_controller(&ctx, v, top.path_of("controller"))?,
        None => SearchedController::PiDoubleLag,
    };
    let electronics = match top.get("electronics") {
        Some(v) => Some(electronics::electronics(
            &ctx,
            v,
            top.path_of("electronics"),
        )?),
        None => None,
    };
    let requirements = match top.get("requirements") {
        Some(v) => requirements(&ctx, v, top.path_of("requirements"))?,
        None => Requirements::default(),
    }
    .with_electronics(electronics);
    let search = match top.get("search") {
        Some(v) => search(
            &ctx,
            v,
            top.path_of("search"),
            &gyro,
            controller.structure(),
        )?,
        None => SearchBounds::default_for_structure(&gyro, controller.structure()),
    };
    let objective = match top.get("objective") {
        Some(v) => objective(&ctx, v, top.path_of("objective"))?,
        None => Objective::DEFAULT,
    };
    let compensator = match top.get("compensator") {
        Some(v) => compensator_spec(
            &ctx,
            v,
            top.path_of("compensator"),
            requirements.cross_error_at_hz,
        )?,
        None => None,
    };
    let tolerances = match top.get("tolerances") {
        Some(v) => tolerances(&ctx, v, top.path_of("tolerances"))?,
        None => None,
    };
    let sampling = match top.get("sampling") {
        Some(v) => Some(sampling::sampling(&ctx, v, top.path_of("sampling"))?),
        None => None,
    };
    let spec = Spec {
        sampling,
        electronics,
        controller,
        name,
        gyro,
        requirements,
        search,
        objective,
        compensator,
        tolerances,
    };
    // The fields passed the same rules one by one; this keeps the two from drifting.
    spec.validate()
        .map_err(|e| ctx.at(&e.path(), e.message()))?;
    Ok(spec)
}

/// A top-level key that only a design file has (`loop`), and one only a sweep file has.
const DESIGN_ONLY_KEY: &str = "loop";
const SWEEP_ONLY_KEY: &str = "gyros";

/// Whether the top level of a YAML document is a mapping with `key`.
fn has_top_key(root: &Value, key: &str) -> bool {
    matches!(root, Value::Mapping(m) if m.iter().any(|(k, _)| k.as_str() == Some(key)))
}

/// Keys a spec (or a sweep file) has and a design file has not, or not without `loop:`.
const SPEC_NOT_DESIGN_KEYS: &[&str] = &["requirements", "search", "objective", "tolerances"];

/// A mapping without `loop:` and with a key of a spec or a sweep file (`name:` and
/// `gyro:` alone say nothing: the error is then the missing `loop`). A design whose
/// controller is C(z) itself (`controller: {structure: discrete}`) has no `loop:` and is
/// no spec.
fn looks_like_spec_or_sweep(root: &Value) -> bool {
    let discrete = root
        .get("controller")
        .and_then(|c| c.get("structure"))
        .and_then(Value::as_str)
        == Some(crate::model::Structure::Discrete.name());
    !has_top_key(root, DESIGN_ONLY_KEY)
        && !discrete
        && (has_top_key(root, SWEEP_ONLY_KEY)
            || SPEC_NOT_DESIGN_KEYS.iter().any(|k| has_top_key(root, k)))
}

/// An unknown-key error of a spec's top level, with what the file is when it is a design
/// file (it has `loop:`) or a sweep file (`gyros:`), and the command that takes it.
fn not_a_spec_hint(mut e: InputError, root: &Value) -> InputError {
    let hint = if has_top_key(root, DESIGN_ONLY_KEY) {
        format!(
            "this is a design file (it has `{DESIGN_ONLY_KEY}:`), not a synthesis spec: use \
             `dtg-synth verify {f}` or `dtg-synth report {f}`",
            f = e.file
        )
    } else if has_top_key(root, SWEEP_ONLY_KEY) {
        format!(
            "this is a sweep file (it has `{SWEEP_ONLY_KEY}:`), not a synthesis spec: use \
             `dtg-synth sweep {}`",
            e.file
        )
    } else {
        return e;
    };
    e.message = format!("{}; {hint}", e.message);
    e
}

/// An unknown-key error of a sweep file's top level, with what the file is when it is a
/// design file (`loop:`) or a spec (`gyro:`, where a sweep has `gyros:`).
pub(super) fn not_a_sweep_hint(mut e: InputError, root: &Value) -> InputError {
    let hint = if has_top_key(root, DESIGN_ONLY_KEY) {
        format!(
            "this is a design file (it has `{DESIGN_ONLY_KEY}:`), not a sweep file: use \
             `dtg-synth verify {f}` or `dtg-synth report {f}`",
            f = e.file
        )
    } else if has_top_key(root, "gyro") && !has_top_key(root, SWEEP_ONLY_KEY) {
        format!(
            "this looks like a synthesis spec (it has `gyro:`; a sweep file has \
             `{SWEEP_ONLY_KEY}:`, a list): run `dtg-synth {}`",
            e.file
        )
    } else {
        return e;
    };
    e.message = format!("{}; {hint}", e.message);
    e
}

/// Parse and validate a design file (hand-written, or written by the synthesis: its
/// output-only keys are accepted and ignored). A file without `loop:` and with keys of a
/// spec (or a sweep file) is said to be one, with the command to use.
pub fn parse_design(file: &str, text: &str) -> Result<DesignFile, InputError> {
    parse_design_fields(file, text).map_err(|e| {
        // Loaded again within the input limits (the error may be one of them).
        let plain = limits::strip_bom(text);
        let root = Ctx::new(file, plain).load(plain, DESIGN_KEYS).ok();
        match root {
            Some(root) if looks_like_spec_or_sweep(&root) => {
                let (what, cmd) = if has_top_key(&root, SWEEP_ONLY_KEY) {
                    ("a sweep file", format!("dtg-synth sweep {file}"))
                } else {
                    ("a synthesis spec", format!("dtg-synth {file}"))
                };
                InputError {
                    file: e.file,
                    field: None,
                    line: None,
                    message: format!(
                        "not a design file (no top-level `{DESIGN_ONLY_KEY}:`): this looks \
                         like {what}; run `{cmd}` to synthesize (a design file gives the \
                         loop: `{DESIGN_ONLY_KEY}: {{K, T1, T2}}`)"
                    ),
                }
            }
            _ => e,
        }
    })
}

fn parse_design_fields(file: &str, text: &str) -> Result<DesignFile, InputError> {
    let text = limits::strip_bom(text);
    let ctx = Ctx::new(file, text);
    let root = ctx.load(text, DESIGN_KEYS)?;
    design_of_root(file, &ctx, &root)
}

/// [`parse_design`] and [`parse_value`] of the same text from one YAML load: the typed
/// design read from the loaded tree, the generic value converted from it
/// ([`json_of_yaml`]). When the design is not valid, or the tree holds what the
/// conversion does not reproduce exactly, the two parses are made as such, so the result
/// and the errors (the design's first) are theirs.
pub fn parse_design_and_value(
    file: &str,
    text: &str,
) -> Result<(DesignFile, serde_json::Value), InputError> {
    let plain = limits::strip_bom(text);
    let ctx = Ctx::new(file, plain);
    let one_load = ctx
        .load(plain, DESIGN_KEYS)
        .ok()
        .and_then(|root| Some((design_of_root(file, &ctx, &root).ok()?, root)));
    match one_load {
        Some((design, root)) => {
            let value = match json_of_yaml(&root) {
                Some(v) => v,
                None => parse_value(file, text)?,
            };
            Ok((design, value))
        }
        None => {
            let design = parse_design(file, text)?;
            Ok((design, parse_value(file, text)?))
        }
    }
}

/// The serde_json value that deserializing the YAML text of `v` into one gives, for the
/// trees where that is sure: null, booleans, strings, integers within u64 or i64,
/// floats (non-finite ones null, as serde_json's own visitor makes them), sequences and
/// mappings with string keys. None for anything else (tags, non-string keys, floats that
/// may stand for integers beyond 64 bits).
fn json_of_yaml(v: &Value) -> Option<serde_json::Value> {
    use serde_json::Value as J;
    Some(match v {
        Value::Null => J::Null,
        Value::Bool(b) => J::Bool(*b),
        Value::Number(n) => {
            if let Some(u) = n.as_u64() {
                J::from(u)
            } else if let Some(i) = n.as_i64() {
                J::from(i)
            } else {
                let f = n.as_f64()?;
                if f.is_finite() && f.fract() == 0.0 && f.abs() >= 9.2e18 {
                    return None;
                }
                serde_json::Number::from_f64(f).map_or(J::Null, J::Number)
            }
        }
        Value::String(s) => J::String(s.clone()),
        Value::Sequence(items) => J::Array(items.iter().map(json_of_yaml).collect::<Option<_>>()?),
        Value::Mapping(m) => {
            let mut o = serde_json::Map::with_capacity(m.len());
            for (k, x) in m {
                let Value::String(k) = k else {
                    return None;
                };
                o.insert(k.clone(), json_of_yaml(x)?);
            }
            J::Object(o)
        }
        Value::Tagged(_) => return None,
    })
}

/// The design of a loaded design file's tree `root` (after [`Ctx::load`]).
fn design_of_root(file: &str, ctx: &Ctx, root: &Value) -> Result<DesignFile, InputError> {
    let top = ctx.table(root, Vec::new(), DESIGN_KEYS, DESIGN_OUTPUT_KEYS)?;

    let name = name_or_file_stem(ctx, &top, file, "design")?;
    let gyro = gyro(ctx, ctx.require(&top, "gyro")?, top.path_of("gyro"))?;
    let sampling = match top.get("sampling") {
        Some(v) => Some(sampling::sampling(ctx, v, top.path_of("sampling"))?),
        None => None,
    };
    let controller = match sampling {
        Some(s) if s.discretization == crate::spec::sampling::Discretization::Direct => {
            direct_controller(ctx, root, &top, &s)?
        }
        _ => controller::design_controller(ctx, &top)?,
    };
    let compensator = match top.get("compensator") {
        Some(v) => compensator(ctx, v, top.path_of("compensator"))?,
        None => None,
    };
    let electronics = match top.get("electronics") {
        Some(v) => Some(electronics::electronics(
            ctx,
            v,
            top.path_of("electronics"),
        )?),
        None => None,
    };
    let requirements = match top.get("requirements") {
        Some(v) => {
            Some(requirements(ctx, v, top.path_of("requirements"))?.with_electronics(electronics))
        }
        None => None,
    };
    let design = DesignFile {
        sampling,
        electronics,
        name,
        gyro,
        controller,
        compensator,
        requirements,
    };
    design
        .validate()
        .map_err(|e| ctx.at(&e.path(), e.message()))?;
    Ok(design)
}

/// The controller of a design file sampled with `direct` at `s`: C(z) as `controller_z:`
/// writes it (an output key of mapped designs, read here: C(z) is the design). The file's
/// `controller:`, where given, must say `structure: discrete` (what a direct synthesis
/// writes), and `loop:` is refused: no K, T1, T2 stands beside C(z).
fn direct_controller(
    ctx: &Ctx,
    root: &Value,
    top: &Table,
    s: &crate::spec::sampling::Sampling,
) -> Result<crate::model::Controller, InputError> {
    let discrete = crate::model::Structure::Discrete.name();
    let not_beside = |field: &str| {
        ctx.at(
            &[field.to_string()],
            format!(
                "with discretization direct the design's controller is C(z) itself \
                 (`controller_z:`): `{field}` gives no loop beside it (omit it, or give \
                 `controller: {{structure: {discrete}}}`)"
            ),
        )
    };
    let v = root
        .get("controller_z")
        .filter(|v| !v.is_null())
        .ok_or_else(|| {
            ctx.at(
                &["sampling".to_string(), "discretization".to_string()],
                "`direct` judges the design's own C(z): the file needs \
                 `controller_z: {num, den, rate_hz, delay_samples}`",
            )
        })?;
    let cz = sampling::controller_z(ctx, v, vec!["controller_z".to_string()], s)?;
    if top.get("loop").is_some_and(|v| !v.is_null()) {
        return Err(not_beside("loop"));
    }
    if let Some(v) = top.get("controller").filter(|v| !v.is_null()) {
        let structure = v.get("structure").and_then(Value::as_str);
        if structure != Some(discrete) {
            return Err(not_beside("controller"));
        }
    }
    Ok(crate::model::Controller::Discrete(cz))
}

/// Read and parse a spec file. A missing file, a directory or an unreadable file is an
/// `InputError` with `field` None.
pub fn read_spec(path: &Path) -> Result<Spec, InputError> {
    let text = read_text(path)?;
    parse_spec(&path.display().to_string(), &text)
}

/// Read a spec to synthesize ([`read_spec`]). A spec with `sampling:` is synthesized on
/// its sampled loop; it is refused, naming the field and its line, when it asks for what
/// the sampled synthesis does not do yet ([`crate::verify::sampled::not_synthesized`]), for
/// a tolerance box (judged on the analog loop), for `min_gain` with `direct` (C(z) has no
/// K), or when its fixed loop has no map to z.
pub fn read_spec_to_synthesize(path: &Path) -> Result<Spec, InputError> {
    let text = read_text(path)?;
    let file = path.display().to_string();
    let spec = parse_spec(&file, &text)?;
    let Some(s) = spec.sampling else {
        return Ok(spec);
    };
    let ctx = Ctx::new(&file, limits::strip_bom(&text));
    let refuse = |field: &str, why: String| {
        let path: Vec<String> = field.split('.').map(str::to_string).collect();
        Err(ctx.at(&path, why))
    };
    if let Some(n) =
        crate::verify::sampled::not_synthesized(spec.compensator.is_some(), s.discretization)
    {
        return refuse(n.field(), n.to_string());
    }
    if spec.tolerances.is_some() {
        return refuse(
            "tolerances",
            "a tolerance box is not yet searched on a sampled loop (remove `tolerances:` \
             or `sampling:`)"
                .to_string(),
        );
    }
    if s.discretization == crate::spec::sampling::Discretization::Direct
        && matches!(spec.objective, crate::spec::Objective::MinGain)
    {
        return refuse(
            "objective",
            "`min_gain` minimizes the loop gain K, and C(z) searched with discretization \
             direct has none (use a map, or another objective)"
                .to_string(),
        );
    }
    if let crate::spec::SearchedController::Fixed(f) = &spec.controller {
        if s.discretization == crate::spec::sampling::Discretization::Direct {
            return refuse(
                "sampling.discretization",
                "`direct` searches the discrete coefficients of a structure, and a `fixed` \
                 loop has none to search (use pi_double_lag or pi_lead_lag, or a map: tustin, \
                 tustin_prewarp, zoh, matched)"
                    .to_string(),
            );
        }
        let c = crate::model::Controller::Fixed(f.clone());
        let rs = crate::model::RateSensor::new(spec.gyro.clone(), c);
        if let Err(e) = crate::verify::sampled::SampledLoop::new(&rs, s) {
            return refuse("sampling", format!("the sampled loop cannot be built: {e}"));
        }
    }
    Ok(spec)
}

/// Read a gyro from a YAML file (`dtg-synth init --gyro-file`): the inline gyro table
/// itself (`name`, `A`, `H`, `angle_sensor_gain`, `torquer_gain`, `amplifier_gain`,
/// `rate_range_dps`), or any file with a top-level `gyro:` (a spec or design file), whose
/// gyro is read and whose other keys are ignored. Errors name the file, field and line.
pub fn read_gyro(path: &Path) -> Result<crate::model::Gyro, InputError> {
    let text = read_text(path)?;
    let file = path.display().to_string();
    let text = limits::strip_bom(&text);
    let ctx = Ctx::new(&file, text);
    let root = ctx.load(text, spec::GYRO_KEYS)?;
    let inner = match &root {
        Value::Mapping(m) => m.get(Value::String("gyro".into())),
        _ => None,
    };
    match inner {
        Some(g) => spec::gyro(&ctx, g, vec!["gyro".to_string()]),
        None => spec::gyro(&ctx, &root, Vec::new()),
    }
}

/// Read and parse a design file (errors as [`read_spec`]).
pub fn read_design(path: &Path) -> Result<DesignFile, InputError> {
    let text = read_text(path)?;
    parse_design(&path.display().to_string(), &text)
}

/// Which kind a YAML file is: true if it has a top-level `loop:` key (design file), false
/// otherwise (spec). Errors as parse errors.
pub fn is_design(file: &str, text: &str) -> Result<bool, InputError> {
    let text = limits::strip_bom(text);
    let ctx = Ctx::new(file, text);
    let root = ctx.load(
        text,
        &["name", "gyro", "loop (design) or requirements (spec)"],
    )?;
    match &root {
        Value::Mapping(m) => Ok(m
            .iter()
            .any(|(k, _)| matches!(k, Value::String(s) if s == "loop"))),
        _ => Ok(false),
    }
}

/// A YAML file as a generic JSON value (no validation beyond YAML syntax): the design
/// report reads the output-only keys of a design file (`search_record`, `robust`,
/// `status`, ...) with it, after [`read_design`] has validated the rest.
pub fn read_value(path: &Path) -> Result<serde_json::Value, InputError> {
    let text = read_text(path)?;
    parse_value(&path.display().to_string(), &text)
}

/// [`read_value`] of a text.
pub fn parse_value(file: &str, text: &str) -> Result<serde_json::Value, InputError> {
    let text = limits::strip_bom(text);
    let ctx = Ctx::new(file, text);
    ctx.parse(text)
}

// ---------------------------------------------------------------------------------------
// Keys
// ---------------------------------------------------------------------------------------

const SPEC_KEYS: &[&str] = &[
    "name",
    "gyro",
    "requirements",
    "search",
    "objective",
    "compensator",
    "tolerances",
    "controller",
    "sampling",
    "electronics",
];
const DESIGN_KEYS: &[&str] = &[
    "name",
    "gyro",
    "loop",
    "controller",
    "compensator",
    "requirements",
    "sampling",
    "electronics",
];
/// Keys that the synthesis writes into design files; accepted and ignored on input.
const DESIGN_OUTPUT_KEYS: &[&str] = &[
    "status",
    "metrics",
    "checks",
    "implied_amplifier_gain_a_per_v",
    "search_record",
    "compensator_discrete",
    "robust",
    "catalog_metrics",
    "objective",
    "spec_file",
    "generated_by",
    "notes",
    "infeasibility",
    "band_cross_error",
    "active_constraints",
    "controller_z",
    "analog_optimum",
];

/// The text of an input file: every reader of the tool's input files (spec, design, sweep,
/// ADC files; `verify`, `report`, `compare`) goes through here: [`read_regular_file`]
/// within [`MAX_INPUT_BYTES`], then text that is not UTF-8 is refused and a leading byte
/// order mark dropped. Errors are `InputError`s with `field` None.
pub fn read_text(path: &Path) -> R<String> {
    let bytes = read_regular_file(path, MAX_INPUT_BYTES as u64, "a YAML file")?;
    let text = String::from_utf8(bytes).map_err(|e| InputError {
        file: path.display().to_string(),
        field: None,
        line: None,
        message: format!(
            "not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ),
    })?;
    Ok(match limits::strip_bom(&text).len() {
        n if n == text.len() => text,
        _ => text[3..].to_string(),
    })
}

/// The bytes of an input file of at most `max_bytes` (every input the tool reads: the YAML
/// files through [`read_text`], bench records). Refused before reading: a missing or
/// unreadable file, anything but a regular file (a symlink to one is fine; a directory,
/// FIFO or device such as `/dev/zero` is not: checked on the path and again on the opened
/// file), a file over `max_bytes` (from its size, and by reading at most one byte more, so
/// a file growing meanwhile cannot exceed it). `expected` names the kind of file in
/// messages ("a YAML file"). Errors are `InputError`s with `field` and `line` None.
pub fn read_regular_file(path: &Path, max_bytes: u64, expected: &str) -> R<Vec<u8>> {
    use std::io::Read;
    let file = path.display().to_string();
    let err = |message: String| InputError {
        file: file.clone(),
        field: None,
        line: None,
        message,
    };
    let io_err = |e: std::io::Error| {
        err(match e.kind() {
            std::io::ErrorKind::NotFound => "file not found".to_string(),
            std::io::ErrorKind::PermissionDenied => "cannot read: permission denied".to_string(),
            _ => format!("cannot read: {e}"),
        })
    };
    let regular = |meta: &std::fs::Metadata| {
        if meta.is_dir() {
            Err(err(format!("is a directory, expected {expected}")))
        } else if !meta.is_file() {
            Err(err(format!(
                "not a regular file ({}), expected {expected}",
                file_kind(meta)
            )))
        } else if meta.len() > max_bytes {
            Err(err(limits::too_large(Some(meta.len()), max_bytes)))
        } else {
            Ok(())
        }
    };
    // The path first: opening a FIFO would wait for a writer.
    regular(&std::fs::metadata(path).map_err(io_err)?)?;
    let mut f = std::fs::File::open(path).map_err(io_err)?;
    regular(&f.metadata().map_err(io_err)?)?;
    let mut bytes = Vec::new();
    (&mut f)
        .take(max_bytes + 1)
        .read_to_end(&mut bytes)
        .map_err(io_err)?;
    if bytes.len() as u64 > max_bytes {
        return Err(err(limits::too_large(None, max_bytes)));
    }
    Ok(bytes)
}

/// What a file that is not a regular file or a directory is, for messages.
fn file_kind(meta: &std::fs::Metadata) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        let t = meta.file_type();
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_char_device() || t.is_block_device() {
            return "a device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    let _ = meta;
    "a special file"
}

/// Emit a JSON value as YAML (the format of `design.yaml`). Key order is the value's own
/// (serde_json with `preserve_order`), numbers in shortest round-trip form: deterministic,
/// and read back exactly by `parse_design`. The file reads alike in YAML 1.1 readers
/// (PyYAML): floats have a `.` and a signed exponent (`1.0e-7`, not `1e-7`, which YAML 1.1
/// reads as a string), and strings that YAML 1.1 reads as booleans, numbers or dates
/// (`no`, `on`, `1_000`, `2024-01-02`) are quoted.
///
/// serde_yaml chooses the scalars' forms itself; each float and each such string is
/// emitted as a placeholder (a plain word that no string of the value contains) and then
/// replaced by its text.
pub fn to_yaml(v: &serde_json::Value) -> String {
    let tag = unused_tag(v);
    let mut texts = Vec::new();
    let marked = mark_scalars(v, &tag, &mut texts);
    let emitted = match serde_yaml::to_string(&marked) {
        Ok(t) => t,
        Err(e) => return format!("# could not emit YAML: {e}\n"),
    };
    let mut out = String::with_capacity(emitted.len() + 4 * texts.len());
    let mut rest = emitted.as_str();
    while let Some(at) = rest.find(&tag) {
        out.push_str(&rest[..at]);
        let after = &rest[at + tag.len()..];
        let n = after.bytes().take_while(u8::is_ascii_digit).count();
        match after[..n].parse::<usize>().ok().and_then(|i| texts.get(i)) {
            Some(t) => out.push_str(t),
            None => out.push_str(&tag),
        }
        rest = &after[n..];
    }
    out.push_str(rest);
    out
}

/// A placeholder prefix found in no string (key or value) of `v`.
fn unused_tag(v: &serde_json::Value) -> String {
    fn any_contains(v: &serde_json::Value, tag: &str) -> bool {
        use serde_json::Value as J;
        match v {
            J::String(s) => s.contains(tag),
            J::Array(a) => a.iter().any(|x| any_contains(x, tag)),
            J::Object(o) => o
                .iter()
                .any(|(k, x)| k.contains(tag) || any_contains(x, tag)),
            _ => false,
        }
    }
    let mut tag = String::from("dtgsynthscalar");
    while any_contains(v, &tag) {
        tag.push('z');
    }
    tag
}

/// `v` with each float and each string that YAML 1.1 misreads replaced by `tag` and the
/// index of its text in `texts`.
fn mark_scalars(v: &serde_json::Value, tag: &str, texts: &mut Vec<String>) -> serde_json::Value {
    use serde_json::Value as J;
    let mut place = |text: String| {
        texts.push(text);
        J::String(format!("{tag}{}", texts.len() - 1))
    };
    match v {
        J::Number(n) if n.is_f64() => match n.as_f64() {
            Some(x) => place(yaml_float_text(ryu::Buffer::new().format(x))),
            None => v.clone(),
        },
        J::String(s) if yaml11_reads_as_non_string(s) => {
            place(format!("'{}'", s.replace('\'', "''")))
        }
        J::Array(a) => J::Array(a.iter().map(|x| mark_scalars(x, tag, texts)).collect()),
        J::Object(o) => J::Object(
            o.iter()
                .map(|(k, x)| (k.clone(), mark_scalars(x, tag, texts)))
                .collect(),
        ),
        _ => v.clone(),
    }
}

/// Whether a plain scalar `s` may be read by a YAML 1.1 reader as something other than a
/// string, where YAML 1.2 (serde_yaml) reads a string: the booleans `yes`, `no`, `on`,
/// `off`, `y`, `n` (any case), `=` and `<<`, and text starting like a number (a digit,
/// or a sign or `.` and a digit) with `_` or `:` in it (1.1 ints and floats: `1_000`,
/// `1:30`), a `0b` prefix or the shape of a date (`2024-01-02`). Erring on the side of
/// quoting: a quoted string reads as a string everywhere.
fn yaml11_reads_as_non_string(s: &str) -> bool {
    const WORDS: &[&str] = &[
        "y", "n", "yes", "no", "on", "off", "true", "false", "=", "<<",
    ];
    if WORDS.iter().any(|w| w.eq_ignore_ascii_case(s)) {
        return true;
    }
    let body = s.strip_prefix(['-', '+']).unwrap_or(s);
    let body = body.strip_prefix('.').unwrap_or(body);
    if !body.starts_with(|c: char| c.is_ascii_digit()) {
        return false;
    }
    let b = s.as_bytes();
    let date = b.len() >= 8 && b[..4].iter().all(u8::is_ascii_digit) && b[4] == b'-';
    s.contains(['_', ':']) || body.starts_with("0b") || date
}
