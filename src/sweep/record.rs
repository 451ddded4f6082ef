//! One line of `results.jsonl`: the synthesis of one spec with its key metrics, or the
//! error that stopped it (no wall time: the line is deterministic).

use super::plan::Item;
use crate::format::design::LoopRecord;
use crate::model::RateSensor;
use crate::spec::Requirement;
use crate::synthesis::{self, Synthesis};
use crate::verify::checks::{self, Check};
use serde_json::{json, Map, Value};

fn num(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::Null
    }
}

fn opt(x: Option<f64>) -> Value {
    x.map(num).unwrap_or(Value::Null)
}

fn check_json(c: &Check) -> Value {
    json!({"requirement": c.requirement, "limit": num(c.limit), "value": opt(c.value)})
}

/// The result line of a synthesis (without wall time).
pub fn result_record(item: &Item, r: &Synthesis) -> Value {
    let spec = &item.point.spec;
    let rs = RateSensor::new(spec.gyro.clone(), r.controller.clone());
    let comp = r.compensator.as_ref().map(|d| &d.c);
    let m = &r.metrics;
    let out = m.outputs();
    let (bw, above) = checks::bandwidth_value(&rs, comp, m);
    let at = spec.requirements.cross_error_at_hz;
    let cross_req = r
        .checks
        .iter()
        .find(|c| c.requirement == Requirement::CrossErrorPct)
        .and_then(|c| c.value)
        .unwrap_or_else(|| checks::cross_error_at(&rs, comp, m, at));
    let loop20 = m
        .loop_channels
        .cross_error_pct
        .iter()
        .find(|(f, _)| *f == crate::spec::DEFAULT_CROSS_ERROR_AT_HZ)
        .map(|x| x.1);
    let mut mm = Map::new();
    mm.insert(Requirement::Stable.key().into(), json!(m.stable));
    mm.insert(Requirement::BandwidthHz.key().into(), opt(bw));
    mm.insert("bandwidth_above_range".into(), json!(above));
    mm.insert(Requirement::PeakDb.key().into(), num(out.peak_db));
    mm.insert(
        Requirement::GainMarginDb.key().into(),
        opt(m.loop_at_a_time.gain_margin_db),
    );
    mm.insert(
        Requirement::PhaseMarginDeg.key().into(),
        opt(m.loop_at_a_time.phase_margin_deg),
    );
    mm.insert(
        "cross_error_20hz_pct".into(),
        num(checks::cross_error_at(&rs, comp, m, 20.0)),
    );
    mm.insert("cross_error_req_pct".into(), num(cross_req));
    mm.insert("loop_cross_error_20hz_pct".into(), opt(loop20));
    mm.insert(
        Requirement::OvershootPct.key().into(),
        num(out.step.overshoot_pct),
    );
    mm.insert("settling_time_s".into(), opt(out.step.settling_time_s));
    for (r, v) in m.robustness_figures() {
        mm.insert(r.key().into(), opt(v));
    }
    if let Some(bc) = &r.band_cross {
        mm.insert(
            "band_cross".into(),
            json!({"band_hz": [num(bc.band_hz[0]), num(bc.band_hz[1])],
                   "loop_worst_pct": num(bc.loop_only.1),
                   "compensated_worst_pct": num(bc.compensated.1)}),
        );
    }
    if let Some(b) = &r.robust {
        mm.insert("robust_met".into(), json!(checks::all_met(&b.checks)));
    }
    let mut failed: Vec<Value> = r.checks.iter().filter(|c| !c.met).map(check_json).collect();
    if let Some(b) = &r.robust {
        failed.extend(b.checks.iter().filter(|c| !c.met).map(|c| {
            let mut v = check_json(c);
            v["requirement"] = json!(format!("robust.{}", c.requirement));
            v
        }));
    }
    let mut o = Map::new();
    o.insert("id".into(), json!(item.id));
    o.insert("index".into(), json!(item.index));
    o.insert("gyro".into(), json!(item.gyro_label));
    o.insert("compensator".into(), json!(item.compensator_label));
    o.insert("inputs".into(), item.inputs());
    o.insert(
        "status".into(),
        json!(if r.met { "met" } else { "infeasible" }),
    );
    o.insert(
        "loop".into(),
        serde_json::to_value(LoopRecord::of(&r.controller)).unwrap_or(Value::Null),
    );
    o.insert(
        "compensator_designed".into(),
        json!(r.compensator.is_some()),
    );
    o.insert(
        "objective".into(),
        json!({"name": spec.objective.name(), "value": num(r.objective_value)}),
    );
    o.insert("metrics".into(), Value::Object(mm));
    o.insert("failed".into(), Value::Array(failed));
    o.insert(
        "work".into(),
        serde_json::to_value(&r.record).unwrap_or(Value::Null),
    );
    Value::Object(o)
}

fn error_record(item: &Item, message: &str) -> Value {
    let mut o = Map::new();
    o.insert("id".into(), json!(item.id));
    o.insert("index".into(), json!(item.index));
    o.insert("gyro".into(), json!(item.gyro_label));
    o.insert("compensator".into(), json!(item.compensator_label));
    o.insert("inputs".into(), item.inputs());
    o.insert("status".into(), json!("error"));
    o.insert("error".into(), json!(message));
    Value::Object(o)
}

/// Synthesize one spec; a panic (numerical failure on an extreme but valid spec) becomes
/// an `error` line instead of ending the sweep.
pub fn run_item(item: &Item) -> Value {
    run_item_cancellable(item, || false).unwrap_or(Value::Null)
}

/// As [`run_item`], but None (no line: the spec is not done) as soon as `cancelled()`
/// returns true: a sweep stopped by a signal does not wait for a slow spec.
pub fn run_item_cancellable(item: &Item, cancelled: fn() -> bool) -> Option<Value> {
    let settings = synthesis::Settings::default();
    run_guarded(item, || {
        synthesis::synthesize_cancellable(&item.point.spec, &settings, cancelled)
    })
}

/// As [`run_item_cancellable`], the loop search shared with the sweep's other specs of the
/// same key (`synthesis::SharedSearches`, built over the items of the run): the same line.
pub fn run_item_shared<'a>(
    item: &'a Item,
    shared: &synthesis::SharedSearches<'a>,
    cancelled: fn() -> bool,
) -> Option<Value> {
    run_guarded(item, || {
        crate::util::cancel::run_cancellable(cancelled, || shared.synthesize(&item.point.spec))
    })
}

/// The result line of `synthesize()` (None: cancelled), or an `error` line if it panics.
fn run_guarded(
    item: &Item,
    synthesize: impl FnOnce() -> Option<synthesis::Synthesis>,
) -> Option<Value> {
    let run = std::panic::AssertUnwindSafe(move || synthesize().map(|r| result_record(item, &r)));
    match std::panic::catch_unwind(run) {
        Ok(v) => v,
        Err(p) => {
            let msg = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown failure".into());
            Some(error_record(item, &format!("synthesis failed: {msg}")))
        }
    }
}
