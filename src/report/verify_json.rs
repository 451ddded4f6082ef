//! The JSON of a verification: metrics, checks, and the whole `dtg-synth verify --json`.

use crate::model::{Compensator, Controller, Gyro, RateSensor};
use crate::spec::{DesignFile, Requirements, DEFAULT_CROSS_ERROR_AT_HZ};
use crate::util::fmt::{hz_key, num, opt};
use crate::verify::checks::{self, Check};
use crate::verify::{self, ChannelMetrics, Margins, Metrics};
use serde_json::{json, Map, Value};
use std::f64::consts::PI;

/// (frequency, percent) of one set of outputs: the verifier's values plus `extra`
/// frequencies evaluated from the model, sorted by frequency, one per key.
pub(crate) fn cross_list(
    rs: &RateSensor,
    comp: Option<&Compensator>,
    ch: &ChannelMetrics,
    extra: &[f64],
) -> Vec<(f64, f64)> {
    let mut v: Vec<(f64, f64)> = ch.cross_error_pct.clone();
    for &f in extra {
        if f.is_finite() && f > 0.0 && !v.iter().any(|(g, _)| *g == f) {
            v.push((f, 100.0 * verify::outputs_hz(rs, comp, f).1.norm()));
        }
    }
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v.dedup_by(|a, b| hz_key(a.0) == hz_key(b.0));
    v
}

pub(crate) fn cross_obj(list: &[(f64, f64)]) -> Value {
    let mut m = Map::new();
    for &(f, p) in list {
        m.insert(hz_key(f), num(p));
    }
    Value::Object(m)
}

pub(crate) fn margins_json(mg: &Margins) -> Value {
    json!({
        "gain_margin_db": opt(mg.gain_margin_db),
        "gain_margin_hz": opt(mg.gain_margin_hz),
        "phase_margin_deg": opt(mg.phase_margin_deg),
        "phase_margin_hz": opt(mg.phase_margin_hz),
        "gain_crossings": mg.gain_crossings.iter().map(|c| json!({
            "freq_hz": num(c.freq_hz),
            "phase_margin_deg": num(c.phase_margin_deg),
        })).collect::<Vec<_>>(),
        "phase_crossings": mg.phase_crossings.iter().map(|c| json!({
            "freq_hz": num(c.freq_hz),
            "gain_margin_db": num(c.gain_margin_db),
        })).collect::<Vec<_>>(),
    })
}

/// Frequencies always reported: 20 Hz (the paper's) and the requirement's.
pub(crate) fn report_freqs(req: Option<&Requirements>) -> Vec<f64> {
    let mut v = vec![DEFAULT_CROSS_ERROR_AT_HZ];
    if let Some(r) = req {
        if r.cross_error_at_hz > 0.0 && r.cross_error_at_hz != DEFAULT_CROSS_ERROR_AT_HZ {
            v.push(r.cross_error_at_hz);
        }
    }
    v
}

/// The metrics of one design as a JSON object. With a compensator the channel figures are
/// of the compensated outputs and `loop_*` keys give the loop alone. `extra_cross_hz`:
/// frequencies to add to `cross_error_pct` beyond those the verifier evaluated.
pub fn metrics_json(
    rs: &RateSensor,
    comp: Option<&Compensator>,
    m: &Metrics,
    extra_cross_hz: &[f64],
) -> Value {
    let outs = m.outputs();
    let (_, above) = checks::bandwidth_value(rs, comp, m);
    let lat = &m.loop_at_a_time;
    let sim = &m.simultaneous;
    let mut o = Map::new();
    o.insert("stable".into(), json!(m.stable));
    o.insert("bandwidth_hz".into(), opt(outs.bandwidth_hz));
    o.insert("bandwidth_above_range".into(), json!(above));
    o.insert("peak_db".into(), num(outs.peak_db));
    o.insert("peak_hz".into(), num(outs.peak_hz));
    o.insert("gain_margin_db".into(), opt(lat.gain_margin_db));
    o.insert("gain_margin_hz".into(), opt(lat.gain_margin_hz));
    o.insert("phase_margin_deg".into(), opt(lat.phase_margin_deg));
    o.insert("phase_margin_hz".into(), opt(lat.phase_margin_hz));
    for (r, v) in m.robustness_figures() {
        o.insert(r.key().into(), opt(v));
    }
    let rb = &m.robustness;
    o.insert(
        "simultaneous_gain_margin_hz".into(),
        opt(sim.gain_margin_hz),
    );
    o.insert(
        "simultaneous_phase_margin_hz".into(),
        opt(sim.phase_margin_hz),
    );
    o.insert("disk_margin_alpha".into(), num(rb.disk.alpha));
    o.insert("disk_margin_hz".into(), num(rb.disk.freq_hz));
    o.insert("sensitivity_peak_hz".into(), num(rb.sensitivity.freq_hz));
    o.insert(
        "complementary_peak_hz".into(),
        num(rb.complementary.freq_hz),
    );
    o.insert(
        "cross_error_pct".into(),
        cross_obj(&cross_list(rs, comp, outs, extra_cross_hz)),
    );
    o.insert("overshoot_pct".into(), num(outs.step.overshoot_pct));
    o.insert("settling_time_s".into(), opt(outs.step.settling_time_s));
    o.insert(
        "settling_time_0p1_pct_s".into(),
        opt(outs.step.settling_time_0p1_pct_s),
    );
    o.insert("peak_time_s".into(), num(outs.step.peak_time_s));
    if comp.is_some() {
        let lc = &m.loop_channels;
        o.insert(
            "loop_cross_error_pct".into(),
            cross_obj(&cross_list(rs, None, lc, extra_cross_hz)),
        );
        o.insert("loop_bandwidth_hz".into(), opt(lc.bandwidth_hz));
        o.insert("loop_peak_db".into(), num(lc.peak_db));
        o.insert("loop_peak_hz".into(), num(lc.peak_hz));
        o.insert("loop_overshoot_pct".into(), num(lc.step.overshoot_pct));
        o.insert("loop_settling_time_s".into(), opt(lc.step.settling_time_s));
        o.insert(
            "loop_settling_time_0p1_pct_s".into(),
            opt(lc.step.settling_time_0p1_pct_s),
        );
    }
    o.insert(
        "poles".into(),
        Value::Array(
            m.poles
                .iter()
                .map(|p| {
                    json!({
                        "re": num(p.re),
                        "im": num(p.im),
                        "freq_hz": num(p.freq_hz),
                        "damping": num(p.damping),
                    })
                })
                .collect(),
        ),
    );
    o.insert("loop_at_a_time".into(), margins_json(lat));
    o.insert("simultaneous".into(), margins_json(sim));
    o.insert(
        "freq_range_hz".into(),
        json!([num(m.freq_range_hz[0]), num(m.freq_range_hz[1])]),
    );
    Value::Object(o)
}

pub(crate) fn gyro_json(g: &Gyro) -> Value {
    json!({
        "name": g.name,
        "A": num(g.a),
        "H": num(g.h),
        "angle_sensor_gain": num(g.angle_sensor_gain),
        "torquer_gain": num(g.torquer_gain),
        "amplifier_gain": num(g.amplifier_gain),
        "rate_range_dps": opt(g.rate_range_dps),
        "nutation_hz": num(g.nutation_rad_s() / (2.0 * PI)),
    })
}

/// The paper's `loop: {K, T1, T2}` of a `pi_double_lag` controller (null for another
/// structure: its `controller` says it all).
pub(crate) fn loop_json(g: &Gyro, c: &Controller) -> Value {
    match c.structure() {
        crate::model::Structure::PiDoubleLag => {
            let mut o: serde_json::Map<String, Value> = c
                .named_params()
                .into_iter()
                .map(|(p, x)| (p.name.to_string(), num(x)))
                .collect();
            let gain = num(g.implied_amplifier_gain(c.gain()));
            o.insert("implied_amplifier_gain_a_per_v".into(), gain);
            Value::Object(o)
        }
        _ => Value::Null,
    }
}

/// The controller as design files write it (`format::design::ControllerRecord`).
pub(crate) fn controller_json(g: &Gyro, c: &Controller) -> Value {
    serde_json::to_value(crate::format::design::ControllerRecord::new(g, c)).unwrap_or(Value::Null)
}

pub(crate) fn comp_json(c: Option<&Compensator>) -> Value {
    match c {
        None => Value::Null,
        Some(c) => json!({
            "num": c.num.iter().map(|&x| num(x)).collect::<Vec<_>>(),
            "den": c.den.iter().map(|&x| num(x)).collect::<Vec<_>>(),
        }),
    }
}

/// The checks as a JSON array.
pub fn checks_json(checks: &[Check]) -> Value {
    Value::Array(
        checks
            .iter()
            .map(|c| {
                json!({
                    "requirement": c.requirement,
                    "kind": c.kind().as_str(),
                    "limit": num(c.limit),
                    "value": opt(c.value),
                    "unit": c.unit(),
                    "met": c.met,
                    "note": c.note,
                })
            })
            .collect(),
    )
}

/// "met" or "not_met".
pub fn status(checks: &[Check]) -> &'static str {
    if checks::all_met(checks) {
        "met"
    } else {
        "not_met"
    }
}

/// The full verification report of a design file as JSON.
pub fn verify_json(design: &DesignFile, m: &Metrics, checks: &[Check]) -> Value {
    let rs = RateSensor::new(design.gyro.clone(), design.controller.clone());
    let comp = design.compensator.as_ref();
    let freqs = report_freqs(design.requirements.as_ref());
    let mut metrics = metrics_json(&rs, comp, m, &freqs);
    if let Some(band) = design
        .requirements
        .as_ref()
        .and_then(|r| r.cross_error_band_hz)
    {
        let (f, v) = checks::band_cross_error_of(&rs, comp, m, band);
        metrics["cross_error_band"] = json!({
            "band_hz": [num(band[0]), num(band[1])],
            "worst_pct": num(v),
            "at_hz": num(f),
        });
    }
    let mut v = json!({
        "name": design.name,
        "gyro": gyro_json(&design.gyro),
        "controller": controller_json(&design.gyro, &design.controller),
        "loop": loop_json(&design.gyro, &design.controller),
        "compensator": comp_json(comp),
        "metrics": metrics,
        "checks": checks_json(checks),
        "status": status(checks),
    });
    if design.electronics.is_some() {
        v["electronics"] = super::electronics::electronics_json(design, m);
    }
    v
}
