//! The sections of a spec: name, gyro, loop, requirements, search, objective, compensator
//! design and tolerances.

use super::ctx::{
    describe, fmt_num, is_none, name_string, nonempty_string, ranges, Ctx, Range, Rule, Table, R,
};
use crate::model::catalog;
use crate::model::{Gyro, LoopParams, Structure};
use crate::spec::ranges::check_tolerance_pct;
use crate::spec::validate::{
    check_at_in_band, check_bounds, check_catalog_gain, check_order, check_sample_rate,
    check_spec_name,
};
use crate::spec::{
    CompensatorSpec, Objective, Requirement, Requirements, SearchBounds, Tolerances,
    DEFAULT_CROSS_ERROR_AT_HZ,
};
use serde_yaml::Value;

pub(super) const GYRO_KEYS: &[&str] = &[
    "name",
    "A",
    "H",
    "angle_sensor_gain",
    "torquer_gain",
    "amplifier_gain",
    "rate_range_dps",
];
pub(super) const LOOP_KEYS: &[&str] = &["K", "T1", "T2"];
use crate::spec::requirement_keys;
pub(super) const SEARCH_KEYS: &[&str] = &["K", "T1", "T2", "T3", "T4"];
pub(super) const COMPENSATOR_SPEC_KEYS: &[&str] = &[
    "order",
    "band_hz",
    "max_gain_db",
    "main_tolerance_pct",
    "sample_rate_hz",
];
pub(super) const TOLERANCE_KEYS: &[&str] = &["A_pct", "H_pct", "K_pct"];

pub(super) fn spec_name(ctx: &Ctx, top: &Table) -> R<String> {
    let path = top.path_of("name");
    let name = nonempty_string(ctx, ctx.require(top, "name")?, path.clone())?;
    check_spec_name(&name).map_err(|m| ctx.at(&path, m.to_string()))?;
    Ok(name)
}

pub(super) fn gyro(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<Gyro> {
    match v {
        Value::String(s) => match catalog::find(s) {
            Some(e) => Ok(e.gyro),
            None => Err(ctx.at(
                &path,
                format!(
                    "unknown gyro {s:?} (catalog: {}); or give an inline table with keys \
                     A, H, angle_sensor_gain, torquer_gain, amplifier_gain",
                    catalog::names().join(", ")
                ),
            )),
        },
        Value::Mapping(_) => {
            let t = ctx.table(v, path, GYRO_KEYS, &[])?;
            let name = match t.get("name") {
                Some(n) => name_string(ctx, n, t.path_of("name"))?,
                None => "inline".to_string(),
            };
            let req = |key: &str, range: Range| -> R<f64> {
                ctx.number(ctx.require(&t, key)?, &t.path_of(key), Rule::In(range))
            };
            let a = req("A", ranges::INERTIA)?;
            let h = req("H", ranges::MOMENTUM)?;
            let angle_sensor_gain = req("angle_sensor_gain", ranges::ANGLE_SENSOR_GAIN)?;
            let torquer_gain = req("torquer_gain", ranges::TORQUER_GAIN)?;
            let amplifier_gain = req("amplifier_gain", ranges::AMPLIFIER_GAIN)?;
            let rate_range_dps = match t.get("rate_range_dps") {
                Some(r) => Some(ctx.number(
                    r,
                    &t.path_of("rate_range_dps"),
                    Rule::In(ranges::RATE_RANGE),
                )?),
                None => None,
            };
            check_catalog_gain(angle_sensor_gain, amplifier_gain, torquer_gain)
                .map_err(|m| ctx.at(&t.path_of("amplifier_gain"), m.to_string()))?;
            Ok(Gyro {
                name,
                a,
                h,
                angle_sensor_gain,
                torquer_gain,
                amplifier_gain,
                rate_range_dps,
            })
        }
        other => Err(ctx.at(
            &path,
            format!(
                "expected a catalog gyro name ({}) or an inline table, found {}",
                catalog::names().join(", "),
                describe(other)
            ),
        )),
    }
}

pub(super) fn loop_params(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<LoopParams> {
    let t = ctx.table(v, path, LOOP_KEYS, &[])?;
    let req = |key: &str, range: Range| -> R<f64> {
        ctx.number(ctx.require(&t, key)?, &t.path_of(key), Rule::In(range))
    };
    Ok(LoopParams {
        k: req("K", ranges::LOOP_GAIN)?,
        t1: req("T1", ranges::TIME_CONSTANT)?,
        t2: req("T2", ranges::TIME_CONSTANT)?,
    })
}

pub(super) fn requirements(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<Requirements> {
    let t = ctx.table(v, path, &requirement_keys(), &[])?;
    let opt = |key: &str, rule: Rule| -> R<Option<f64>> {
        match t.get(key) {
            Some(x) => Ok(Some(ctx.number(x, &t.path_of(key), rule)?)),
            None => Ok(None),
        }
    };
    // The stated requirements in file order, the cross-error parameters after
    // `cross_error_pct` (so the first error is the same as in key order).
    let mut req = Requirements::default();
    for r in Requirement::STATED {
        req.set_limit(r, opt(r.key(), Rule::Limit(r))?);
        if r == Requirement::SettlingTimeS {
            let key = crate::spec::requirement::SETTLING_PARAMETER_KEY;
            if let Some(b) = opt(key, Rule::In(ranges::SETTLING_BAND_PCT))? {
                req.settling_band_pct = b;
            }
        }
        if r != Requirement::CrossErrorPct {
            continue;
        }
        let at_given = opt("cross_error_at_hz", Rule::In(ranges::FREQUENCY))?;
        let cross_error_band_hz = match t.get("cross_error_band_hz") {
            Some(x) => Some(ctx.band(x, &t.path_of("cross_error_band_hz"))?),
            None => None,
        };
        if let (Some(at), Some(band)) = (at_given, cross_error_band_hz) {
            check_at_in_band(at, band)
                .map_err(|m| ctx.at(&t.path_of("cross_error_at_hz"), m.to_string()))?;
        }
        req.cross_error_at_hz = at_given.unwrap_or(DEFAULT_CROSS_ERROR_AT_HZ);
        req.cross_error_band_hz = cross_error_band_hz;
    }
    Ok(req)
}

pub(super) fn search(
    ctx: &Ctx,
    v: &Value,
    path: Vec<String>,
    gyro: &Gyro,
    structure: Structure,
) -> R<SearchBounds> {
    let t = ctx.table(v, path, SEARCH_KEYS, &[])?;
    let mut b = SearchBounds::default_for_structure(gyro, structure);
    let params = structure.params();
    for key in SEARCH_KEYS {
        let Some(x) = t.get(key) else { continue };
        let p = t.path_of(key);
        if !params.iter().any(|q| q.name == *key) {
            let names: Vec<&str> = params.iter().map(|q| q.name).collect();
            return Err(ctx.at(
                &p,
                format!(
                    "`{}` has no parameter {key} (its parameters: {})",
                    structure.name(),
                    names.join(", ")
                ),
            ));
        }
        let [lo, hi] = ctx.pair(x, &p)?;
        check_bounds(ranges::controller_param(structure, key), [lo, hi])
            .map_err(|m| ctx.at(&p, m.to_string()))?;
        *b.range_mut(key).expect("a search key is a parameter") = [lo, hi];
    }
    Ok(b)
}

pub(super) fn objective(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<Objective> {
    let expected = Objective::ALL.map(|o| o.name()).join(", ");
    match v {
        Value::String(s) => Objective::ALL
            .into_iter()
            .find(|o| o.name() == s)
            .ok_or_else(|| {
                ctx.at(
                    &path,
                    format!("unknown objective {s:?} (expected one of {expected})"),
                )
            }),
        other => Err(ctx.at(
            &path,
            format!("expected one of {expected}, found {}", describe(other)),
        )),
    }
}

pub(super) fn compensator_spec(
    ctx: &Ctx,
    v: &Value,
    path: Vec<String>,
    cross_error_at_hz: f64,
) -> R<Option<CompensatorSpec>> {
    if is_none(v) {
        return Ok(None);
    }
    if !matches!(v, Value::Mapping(_)) {
        return Err(ctx.at(
            &path,
            format!(
                "expected a mapping with keys {} or `none`, found {}",
                COMPENSATOR_SPEC_KEYS.join(", "),
                describe(v)
            ),
        ));
    }
    let t = ctx.table(v, path, COMPENSATOR_SPEC_KEYS, &[])?;
    let order = match t.get("order") {
        Some(x) => {
            let p = t.path_of("order");
            let o = ctx.number(x, &p, Rule::Finite)?;
            check_order(o).map_err(|m| ctx.at(&p, m.to_string()))?
        }
        None => CompensatorSpec::DEFAULT_ORDER,
    };
    let band_hz = match t.get("band_hz") {
        Some(x) => ctx.band(x, &t.path_of("band_hz"))?,
        None => {
            let band = [CompensatorSpec::DEFAULT_BAND_LO_HZ, cross_error_at_hz];
            if band[0] >= band[1] {
                return Err(ctx.at(
                    &t.path,
                    format!(
                        "the default band_hz [0.1, cross_error_at_hz = {}] is empty; give \
                         band_hz explicitly",
                        fmt_num(cross_error_at_hz)
                    ),
                ));
            }
            band
        }
    };
    let max_gain_db = match t.get("max_gain_db") {
        Some(x) => ctx.number(
            x,
            &t.path_of("max_gain_db"),
            Rule::In(ranges::COMPENSATOR_GAIN_DB),
        )?,
        None => CompensatorSpec::DEFAULT_MAX_GAIN_DB,
    };
    let main_tolerance_pct = match t.get("main_tolerance_pct") {
        Some(x) => ctx.number(
            x,
            &t.path_of("main_tolerance_pct"),
            Rule::In(ranges::MAIN_TOLERANCE_PCT),
        )?,
        None => CompensatorSpec::DEFAULT_MAIN_TOLERANCE_PCT,
    };
    let sample_rate_hz = match t.get("sample_rate_hz") {
        Some(x) => {
            let p = t.path_of("sample_rate_hz");
            let fs = ctx.number(x, &p, Rule::In(ranges::SAMPLE_RATE))?;
            check_sample_rate(fs, band_hz[1]).map_err(|m| ctx.at(&p, m.to_string()))?;
            Some(fs)
        }
        None => None,
    };
    Ok(Some(CompensatorSpec {
        order,
        band_hz,
        max_gain_db,
        main_tolerance_pct,
        sample_rate_hz,
    }))
}

pub(super) fn tolerances(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<Option<Tolerances>> {
    if is_none(v) {
        return Ok(None);
    }
    let t = ctx.table(v, path, TOLERANCE_KEYS, &[])?;
    let get = |key: &str| -> R<f64> {
        match t.get(key) {
            Some(x) => {
                let p = t.path_of(key);
                ctx.number(x, &p, Rule::With(check_tolerance_pct))
            }
            None => Ok(0.0),
        }
    };
    Ok(Some(Tolerances {
        a_pct: get("A_pct")?,
        h_pct: get("H_pct")?,
        k_pct: get("K_pct")?,
    }))
}
