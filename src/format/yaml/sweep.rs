//! Sweep files: `dtg-synth sweep SWEEP.yaml`.

use super::ctx::{as_number, describe, fmt_num, is_none, Ctx, Rule, Table, R};
use super::read_text;
use super::spec::{gyro, objective, requirements, spec_name, tolerances, SEARCH_KEYS};
use super::sweep_points::{combos, element_error, mapping_of, Axis, Expansion};
use super::sweep_sampling::{sweep_sampling, SamplingAxes};
use crate::model::catalog;
use crate::model::Gyro;
use crate::spec::requirement::CROSS_ERROR_PARAMETER_KEYS;
use crate::spec::sweep::{SweepDef, SweepPlan, MAX_RANGE_STEPS, MAX_SWEEP_SPECS};
use crate::spec::{requirement_keys, CompensatorSpec, InputError, Objective, Tolerances};
use serde_yaml::Value;
use std::path::Path;
use std::sync::Arc;

//
// A sweep file has the keys of a spec, except that `gyro` becomes `gyros` (a list), and
// that every requirement, search, objective, compensator and tolerances key may give a
// list of values (or, for a scalar requirement, a range `{from, to, steps[, log]}`). The
// product of all the lists is the set of specs, each validated by the same code and rules
// as a spec file (so the errors are the same: file, field, line). The expansion order is
// fixed (see `crate::sweep`): it, and not the order of the keys in the file, defines the
// spec indices.

pub(super) const SWEEP_KEYS: &[&str] = &[
    "name",
    "gyros",
    "requirements",
    "search",
    "objective",
    "compensator",
    "tolerances",
    "sampling",
    "map",
];
pub(super) const RANGE_KEYS: &[&str] = &["from", "to", "steps", "log"];

/// `cross_error_band_hz`: the one requirement key with a [lo, hi] pair as value.
const BAND_KEY: &str = CROSS_ERROR_PARAMETER_KEYS[1];

/// The map's requirement keys (x, then y) and the values of each.
type MapAxes = (Vec<String>, Vec<Vec<Option<f64>>>);

/// Parse, validate and expand a sweep file. `file` is the path as the user wrote it.
pub fn parse_sweep(file: &str, text: &str) -> Result<SweepDef, InputError> {
    plan_sweep(file, text)?.expand()
}

/// Parse and validate a sweep file without building its specs: the size is checked from
/// the axis lengths, every value of an axis, every requirement combination (with its
/// compensators) and every gyro's search bounds are validated; each spec is built (and
/// validated as a whole) when [`SweepPlan::each`] comes to it.
pub fn plan_sweep(file: &str, text: &str) -> Result<SweepPlan, InputError> {
    let text = super::limits::strip_bom(text);
    let ctx = Ctx::new(file, text);
    let root = ctx.load(text, SWEEP_KEYS)?;
    let top = ctx
        .table(&root, Vec::new(), SWEEP_KEYS, &[])
        .map_err(|e| super::not_a_sweep_hint(e, &root))?;
    let name = spec_name(&ctx, &top)?;
    let (gyros, gyro_labels) =
        sweep_gyros(&ctx, ctx.require(&top, "gyros")?, top.path_of("gyros"))?;

    // Requirements: the axes (canonical key order), each value checked alone.
    let req_path = top.path_of("requirements");
    let req_axes = match top.get("requirements") {
        Some(v) => sweep_requirement_axes(&ctx, v, req_path.clone())?,
        None => Vec::new(),
    };
    // Search: axes per key (None: the gyro's default bounds).
    let search_path = top.path_of("search");
    let search_axes = sweep_search_axes(&ctx, &top, &search_path)?;
    let objectives = sweep_objectives(&ctx, &top)?;
    let comp_path = top.path_of("compensator");
    let comp_values: Vec<Value> = match top.get("compensator") {
        Some(v) => nonempty_list(&ctx, v, &comp_path)?,
        None => vec![Value::Null],
    };
    let tolerance_values = sweep_tolerances(&ctx, &top)?;
    let mut sampling_axes = sweep_sampling(&ctx, &top)?;

    // Size first, from the axis lengths alone: a typo in `steps` must not allocate a
    // billion specs (nor a billion requirement combinations).
    let dims: Vec<(String, usize)> = std::iter::once(("gyros".to_string(), gyros.len()))
        .chain(req_axes.iter().map(|(k, v)| (k.clone(), v.len())))
        .chain(
            search_axes
                .iter()
                .map(|(k, v)| (format!("search.{k}"), v.len())),
        )
        .chain([
            ("objective".to_string(), objectives.len()),
            ("compensator".to_string(), comp_values.len()),
            ("tolerances".to_string(), tolerance_values.len()),
        ])
        .chain(SamplingAxes::dims(sampling_axes.as_ref()))
        .collect();
    let specs = sweep_size(&ctx, &dims)?;
    if let Some(sa) = sampling_axes.as_mut() {
        sa.expand(&ctx, &comp_values, &comp_path, &tolerance_values)?;
    }

    let ex = Expansion {
        file: file.to_string(),
        text: text.to_string(),
        name: name.clone(),
        gyros,
        req_axes,
        req_path,
        search_axes,
        search_path,
        objectives,
        comp_values,
        comp_path,
        tolerances: tolerance_values,
        samplings: SamplingAxes::samplings_of(sampling_axes.as_ref()),
        specs,
    };
    // Every requirement combination, then (for each) the compensators: the default band
    // ends at the combination's cross_error_at_hz. A requirement error comes first.
    let mut comp_error = None;
    let mut first_comps = Vec::new();
    for r in 0..combos(&ex.req_axes) {
        let req = ex.requirements_at(&ctx, r)?;
        if let Some(sa) = &sampling_axes {
            sa.check_with(&ctx, &req, &ex.req_axes, r)?;
        }
        if comp_error.is_none() {
            match ex.compensators_for(&ctx, &req) {
                Ok(c) if r == 0 => first_comps = c,
                Ok(_) => {}
                Err(e) => comp_error = Some(e),
            }
        }
    }
    if let Some(e) = comp_error {
        return Err(e);
    }
    // Labels from the first resolution.
    let compensator_labels = unique_labels(
        ex.comp_values
            .iter()
            .zip(&first_comps)
            .map(|(v, c)| compensator_label(v, c.as_ref()))
            .collect(),
    );
    let sampling_map_axes = SamplingAxes::numeric_axes(sampling_axes.as_ref());
    let (map, map_values) = sweep_map(&ctx, &top, &ex.req_axes, &sampling_map_axes)?;
    for g in &ex.gyros {
        for b in 0..combos(&ex.search_axes) {
            ex.bounds_at(&ctx, g, b)?;
        }
    }
    Ok(SweepPlan {
        name,
        gyros: gyro_labels,
        compensators: compensator_labels,
        map,
        map_values,
        axes: dims,
        specs,
        source: Arc::new(ex),
    })
}

/// `search:` axes, one per given key, in `SEARCH_KEYS` order.
fn sweep_search_axes(ctx: &Ctx, top: &Table, search_path: &[String]) -> R<Vec<Axis>> {
    let Some(v) = top.get("search") else {
        return Ok(Vec::new());
    };
    let t = ctx.table(v, search_path.to_vec(), SEARCH_KEYS, &[])?;
    let mut axes = Vec::new();
    for key in SEARCH_KEYS {
        if let Some(x) = t.get(key) {
            let vals = sweep_values(ctx, x, &t.path_of(key), true)?;
            axes.push((key.to_string(), vals));
        }
    }
    Ok(axes)
}

/// `objective:` one objective or a list of them.
fn sweep_objectives(ctx: &Ctx, top: &Table) -> R<Vec<Objective>> {
    let path = top.path_of("objective");
    match top.get("objective") {
        Some(v) => {
            let list = nonempty_list(ctx, v, &path)?;
            list.iter()
                .enumerate()
                .map(|(i, x)| {
                    objective(ctx, x, path.clone()).map_err(|e| element_error(e, i, list.len()))
                })
                .collect::<R<_>>()
        }
        None => Ok(vec![Objective::MinCrossError]),
    }
}

/// `tolerances:` one table (or `none`) or a list of them.
fn sweep_tolerances(ctx: &Ctx, top: &Table) -> R<Vec<Option<Tolerances>>> {
    let tol_path = top.path_of("tolerances");
    match top.get("tolerances") {
        Some(v) => {
            let list = nonempty_list(ctx, v, &tol_path)?;
            list.iter()
                .enumerate()
                .map(|(i, x)| {
                    tolerances(ctx, x, tol_path.clone())
                        .map_err(|e| element_error(e, i, list.len()))
                })
                .collect::<R<_>>()
        }
        None => Ok(vec![None]),
    }
}

/// [`sweep_list`], refusing an empty list (it would make a sweep of no specs).
pub(super) fn nonempty_list(ctx: &Ctx, v: &Value, path: &[String]) -> R<Vec<Value>> {
    let list = sweep_list(v);
    if list.is_empty() {
        return Err(ctx.at(
            path,
            "empty list: give at least one value (or remove the key)",
        ));
    }
    Ok(list)
}

/// The number of specs of the product of `dims` (from the lengths alone, nothing built),
/// at most `MAX_SWEEP_SPECS`.
fn sweep_size(ctx: &Ctx, dims: &[(String, usize)]) -> R<usize> {
    let total = dims
        .iter()
        .try_fold(1u128, |acc, (_, n)| acc.checked_mul(*n as u128));
    match total {
        Some(t) if t <= MAX_SWEEP_SPECS as u128 => Ok(t as usize),
        _ => {
            let shape: Vec<String> = dims
                .iter()
                .filter(|(_, n)| *n > 1)
                .map(|(k, n)| format!("{k} {n}"))
                .collect();
            let count = total.map_or_else(|| "more than 10^38".to_string(), |t| t.to_string());
            Err(ctx.error(
                None,
                None,
                format!(
                    "the sweep expands to {count} specs ({}), more than the limit of \
                     {MAX_SWEEP_SPECS}; split it into several sweep files",
                    shape.join(" × ")
                ),
            ))
        }
    }
}

/// The map axes (given, or the first two swept scalar requirements, then numeric sampling
/// axes `sampling.<key>`) and their values.
fn sweep_map(ctx: &Ctx, top: &Table, req_axes: &[Axis], sampling_axes: &[Axis]) -> R<MapAxes> {
    let scalar_axes: Vec<&Axis> = req_axes
        .iter()
        .filter(|(k, _)| k != BAND_KEY)
        .chain(sampling_axes)
        .collect();
    let map: Vec<String> = match top.get("map") {
        Some(v) => map_keys(ctx, v, &top.path_of("map"), &scalar_axes)?,
        None => scalar_axes
            .iter()
            .filter(|(_, v)| v.len() > 1)
            .take(2)
            .map(|(k, _)| k.clone())
            .collect(),
    };
    let map_values: Vec<Vec<Option<f64>>> = map
        .iter()
        .map(|k| {
            let (_, vals) = scalar_axes.iter().find(|(kk, _)| kk == k).expect("map key");
            vals.iter()
                .map(|v| v.as_ref().and_then(|x| as_number(x).ok()))
                .collect()
        })
        .collect();
    Ok((map, map_values))
}

/// `map:` one or two distinct keys of swept scalar requirements or sampling axes.
fn map_keys(ctx: &Ctx, v: &Value, map_path: &[String], scalar_axes: &[&Axis]) -> R<Vec<String>> {
    let list = sweep_list(v);
    if list.is_empty() || list.len() > 2 {
        return Err(ctx.at(
            map_path,
            format!(
                "expected one or two requirement keys (x, then y), found {}",
                describe(v)
            ),
        ));
    }
    let mut keys = Vec::new();
    for x in &list {
        let Value::String(s) = x else {
            return Err(ctx.at(
                map_path,
                format!("expected a requirement key, found {}", describe(x)),
            ));
        };
        if !scalar_axes.iter().any(|(k, _)| k == s) {
            let given: Vec<&str> = scalar_axes.iter().map(|(k, _)| k.as_str()).collect();
            return Err(ctx.at(
                map_path,
                format!(
                    "{s:?} is not a (scalar) requirement or sampling axis of this sweep \
                     (given: {})",
                    if given.is_empty() {
                        "none".to_string()
                    } else {
                        given.join(", ")
                    }
                ),
            ));
        }
        if keys.contains(s) {
            return Err(ctx.at(map_path, format!("{s:?} is given twice")));
        }
        keys.push(s.clone());
    }
    Ok(keys)
}

/// Read and parse a sweep file (errors as [`read_spec`]).
pub fn read_sweep(path: &Path) -> Result<SweepDef, InputError> {
    read_sweep_plan(path)?.expand()
}

/// Read and parse a sweep file without building its specs (see [`plan_sweep`]).
pub fn read_sweep_plan(path: &Path) -> Result<SweepPlan, InputError> {
    let text = read_text(path)?;
    plan_sweep(&path.display().to_string(), &text)
}

/// `gyros:` `all` (the whole catalog), one catalog name or inline table, or a list of them.
fn sweep_gyros(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<(Vec<Gyro>, Vec<String>)> {
    let gyros: Vec<Gyro> = match v {
        Value::String(s) if s.eq_ignore_ascii_case("all") => {
            catalog::all().into_iter().map(|e| e.gyro).collect()
        }
        Value::Sequence(list) => {
            if list.is_empty() {
                return Err(ctx.at(&path, "empty list: name at least one gyro"));
            }
            list.iter()
                .enumerate()
                .map(|(i, x)| {
                    gyro(ctx, x, path.clone()).map_err(|e| element_error(e, i, list.len()))
                })
                .collect::<R<_>>()?
        }
        other => vec![gyro(ctx, other, path)?],
    };
    let labels = unique_labels(gyros.iter().map(|g| g.name.clone()).collect());
    Ok((gyros, labels))
}

/// The requirement axes: (key, values; None = no requirement), in `requirement_keys()` order,
/// each value checked alone by the spec's rules.
fn sweep_requirement_axes(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<Vec<Axis>> {
    let keys = requirement_keys();
    let t = ctx.table(v, path.clone(), &keys, &[])?;
    let mut axes = Vec::new();
    for key in &keys {
        let Some(x) = t.get(key) else { continue };
        let p = t.path_of(key);
        let vals = sweep_values(ctx, x, &p, *key == BAND_KEY)?;
        for (i, val) in vals.iter().enumerate() {
            let combo = vec![(key.to_string(), val.clone())];
            requirements(ctx, &mapping_of(&combo), path.clone())
                .map_err(|e| element_error(e, i, vals.len()))?;
        }
        axes.push((key.to_string(), vals));
    }
    Ok(axes)
}

/// The values of one swept key: a scalar, `none`, a list (of scalars / `none`), or a range
/// `{from, to, steps, log}`. For a pair-valued key (`[lo, hi]`): one pair, or a list of
/// pairs / `none`.
pub(super) fn sweep_values(
    ctx: &Ctx,
    v: &Value,
    path: &[String],
    pair: bool,
) -> R<Vec<Option<Value>>> {
    let item = |x: &Value| -> Option<Value> {
        if is_none(x) {
            None
        } else {
            Some(x.clone())
        }
    };
    match v {
        Value::Mapping(_) if pair => Err(ctx.at(
            path,
            "a range {from, to, steps} is for single numbers; for [min, max] pairs give one \
             pair or a list of pairs, e.g. [[0.1, 20], [0.1, 50]]",
        )),
        Value::Mapping(_) => sweep_range(ctx, v, path.to_vec()),
        Value::Sequence(list) if list.is_empty() => Err(ctx.at(
            path,
            "empty list: give at least one value (or remove the key)",
        )),
        Value::Sequence(list) if pair => {
            let is_list_of_pairs = list
                .iter()
                .any(|x| matches!(x, Value::Sequence(_)) || is_none(x));
            if is_list_of_pairs {
                Ok(list.iter().map(item).collect())
            } else {
                Ok(vec![Some(v.clone())])
            }
        }
        Value::Sequence(list) => {
            for (i, x) in list.iter().enumerate() {
                if matches!(x, Value::Sequence(_) | Value::Mapping(_)) {
                    return Err(ctx.at(
                        path,
                        format!(
                            "value {} of {}: expected a number or `none`, found {}",
                            i + 1,
                            list.len(),
                            describe(x)
                        ),
                    ));
                }
            }
            Ok(list.iter().map(item).collect())
        }
        other => Ok(vec![item(other)]),
    }
}

/// A range `{from, to, steps}` (linear) or `{from, to, steps, log: true}` (geometric),
/// endpoints included. Values are rounded to 12 significant digits, so that the specs (and
/// their ids) do not depend on the last bit of a platform's `exp`/`ln`.
fn sweep_range(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<Vec<Option<Value>>> {
    let t = ctx.table(v, path, RANGE_KEYS, &[])?;
    let from = ctx.number(ctx.require(&t, "from")?, &t.path_of("from"), Rule::Finite)?;
    let to = ctx.number(ctx.require(&t, "to")?, &t.path_of("to"), Rule::Finite)?;
    let sp = t.path_of("steps");
    let steps = ctx.number(ctx.require(&t, "steps")?, &sp, Rule::Positive)?;
    if steps.fract() != 0.0 || steps > MAX_RANGE_STEPS as f64 {
        return Err(ctx.at(
            &sp,
            format!(
                "must be a whole number from 1 to {MAX_RANGE_STEPS}, found {}",
                fmt_num(steps)
            ),
        ));
    }
    let steps = steps as usize;
    let log = match t.get("log") {
        Some(Value::Bool(b)) => *b,
        Some(other) => {
            return Err(ctx.at(
                &t.path_of("log"),
                format!("expected true or false, found {}", describe(other)),
            ))
        }
        None => false,
    };
    if log && (from <= 0.0 || to <= 0.0) {
        return Err(ctx.at(
            &t.path_of("log"),
            format!(
                "a log range needs from > 0 and to > 0, found from {} to {}",
                fmt_num(from),
                fmt_num(to)
            ),
        ));
    }
    if steps == 1 && from != to {
        return Err(ctx.at(
            &sp,
            format!(
                "1 step cannot span from {} to {}: give steps >= 2, or a single value",
                fmt_num(from),
                fmt_num(to)
            ),
        ));
    }
    Ok((0..steps)
        .map(|i| {
            let x = if i == 0 {
                from
            } else if i + 1 == steps {
                to
            } else {
                let u = i as f64 / (steps - 1) as f64;
                if log {
                    (from.ln() + (to.ln() - from.ln()) * u).exp()
                } else {
                    from + (to - from) * u
                }
            };
            let x: f64 = format!("{x:.11e}").parse().unwrap_or(x);
            Some(Value::Number(serde_yaml::Number::from(x)))
        })
        .collect())
}

/// A value given as a list is its elements; anything else is a list of one.
fn sweep_list(v: &Value) -> Vec<Value> {
    match v {
        Value::Sequence(s) => s.clone(),
        other => vec![other.clone()],
    }
}

fn compensator_label(v: &Value, c: Option<&CompensatorSpec>) -> String {
    let Some(c) = c else {
        return "none".to_string();
    };
    let band_given = matches!(v, Value::Mapping(m) if m.contains_key("band_hz"));
    if band_given {
        format!(
            "order {}, {}-{} Hz",
            c.order,
            fmt_num(c.band_hz[0]),
            fmt_num(c.band_hz[1])
        )
    } else {
        format!("order {}", c.order)
    }
}

/// Labels made unique by a `#k` suffix where they repeat (k: the 1-based position, or the
/// next number free when another label already reads `<label> #k`).
fn unique_labels(labels: Vec<String>) -> Vec<String> {
    let once = |l: &String| labels.iter().filter(|x| *x == l).count() == 1;
    let mut taken: std::collections::HashSet<String> =
        labels.iter().filter(|l| once(l)).cloned().collect();
    labels
        .iter()
        .enumerate()
        .map(|(i, l)| {
            if once(l) {
                return l.clone();
            }
            let mut k = i + 1;
            while taken.contains(&format!("{l} #{k}")) {
                k += 1;
            }
            let label = format!("{l} #{k}");
            taken.insert(label.clone());
            label
        })
        .collect()
}

#[cfg(test)]
mod label_tests {
    use super::unique_labels;

    #[test]
    fn suffixed_labels_never_meet_a_given_one() {
        let v = |x: &[&str]| x.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        assert_eq!(unique_labels(v(&["a", "b"])), v(&["a", "b"]));
        assert_eq!(unique_labels(v(&["a", "a"])), v(&["a #1", "a #2"]));
        assert_eq!(
            unique_labels(v(&["MG-4", "MG-4", "MG-4 #1"])),
            v(&["MG-4 #2", "MG-4 #3", "MG-4 #1"])
        );
        assert_eq!(
            unique_labels(v(&["MG-4 #1", "MG-4", "MG-4"])),
            v(&["MG-4 #1", "MG-4 #2", "MG-4 #3"])
        );
    }
}
