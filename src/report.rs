//! Reports of a verification: JSON (`metrics_json`, `verify_json`), human-readable text
//! (`verify_text`) and the catalog table (`catalog_table`).
//!
//! Every number goes through [`num`] (JSON: non-finite -> null, never NaN/inf) or the
//! fixed-format helpers [`sig`] / [`fixed`] (text): the output is deterministic.

use crate::analysis::{self, ChannelMetrics, Margins, Metrics};
use crate::catalog;
use crate::checks::{self, Check};
use crate::model::{Compensator, Gyro, LoopParams, RateSensor};
use crate::spec::{DesignFile, Requirements, DEFAULT_CROSS_ERROR_AT_HZ};
use num_complex::Complex64;
use serde_json::{json, Map, Value};
use std::f64::consts::PI;
use std::fmt::Write as _;

// ---------------------------------------------------------------------------------------
// Number formatting
// ---------------------------------------------------------------------------------------

/// A JSON number, or null if not finite.
pub fn num(x: f64) -> Value {
    if x.is_finite() {
        // -0.0 -> 0.0 for stable output.
        json!(if x == 0.0 { 0.0 } else { x })
    } else {
        Value::Null
    }
}

/// `num` of an optional value.
pub fn opt(x: Option<f64>) -> Value {
    x.map(num).unwrap_or(Value::Null)
}

/// A frequency as an object key: shortest round-trip decimal, integers without a decimal
/// point ("20", "12.5", "0.5").
pub fn hz_key(f: f64) -> String {
    let f = if f == 0.0 { 0.0 } else { f };
    format!("{f}")
}

/// `n` significant digits: fixed notation for 1e-3 <= |x| < 1e6, else scientific
/// (`1.500e-7`). Non-finite: "inf", "-inf", "nan".
pub fn sig(x: f64, n: usize) -> String {
    let n = n.max(1);
    if x.is_nan() {
        return "nan".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    if x == 0.0 {
        return "0".into();
    }
    // Decide the exponent after rounding to n digits (9.9996 -> 10.00).
    let sci = format!("{:.*e}", n - 1, x);
    let e: i32 = sci
        .split('e')
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    if (-3..6).contains(&e) {
        let decimals = (n as i32 - 1 - e).max(0) as usize;
        clean_zero(format!("{:.*}", decimals, x))
    } else {
        sci
    }
}

/// Fixed decimals; non-finite as in [`sig`]; never "-0.00".
pub fn fixed(x: f64, decimals: usize) -> String {
    if !x.is_finite() {
        return sig(x, 1);
    }
    clean_zero(format!("{:.*}", decimals, x))
}

/// Scientific notation with `n` significant digits (`1.50e-2`); non-finite as in [`sig`].
pub fn sci(x: f64, n: usize) -> String {
    if !x.is_finite() {
        return sig(x, 1);
    }
    if x == 0.0 {
        return "0".into();
    }
    format!("{:.*e}", n.max(1) - 1, x)
}

fn clean_zero(s: String) -> String {
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

fn opt_sig(x: Option<f64>, n: usize, none: &str) -> String {
    x.map(|v| sig(v, n)).unwrap_or_else(|| none.to_string())
}

// ---------------------------------------------------------------------------------------
// JSON
// ---------------------------------------------------------------------------------------

/// Main and cross of the outputs at f (Hz), compensated if `comp` is given.
fn outputs_hz(rs: &RateSensor, comp: Option<&Compensator>, f_hz: f64) -> (Complex64, Complex64) {
    let s = Complex64::new(0.0, 2.0 * PI * f_hz);
    let ch = rs.channels(s);
    match comp {
        None => (ch.main, ch.cross),
        Some(c) => {
            let cv = c.eval(s);
            (ch.main + cv * ch.cross, ch.cross - cv * ch.main)
        }
    }
}

/// (frequency, percent) of one set of outputs: the verifier's values plus `extra`
/// frequencies evaluated from the model, sorted by frequency, one per key.
fn cross_list(
    rs: &RateSensor,
    comp: Option<&Compensator>,
    ch: &ChannelMetrics,
    extra: &[f64],
) -> Vec<(f64, f64)> {
    let mut v: Vec<(f64, f64)> = ch.cross_error_pct.clone();
    for &f in extra {
        if f.is_finite() && f > 0.0 && !v.iter().any(|(g, _)| *g == f) {
            v.push((f, 100.0 * outputs_hz(rs, comp, f).1.norm()));
        }
    }
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v.dedup_by(|a, b| hz_key(a.0) == hz_key(b.0));
    v
}

fn cross_obj(list: &[(f64, f64)]) -> Value {
    let mut m = Map::new();
    for &(f, p) in list {
        m.insert(hz_key(f), num(p));
    }
    Value::Object(m)
}

fn margins_json(mg: &Margins) -> Value {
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
fn report_freqs(req: Option<&Requirements>) -> Vec<f64> {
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
    o.insert(
        "simultaneous_gain_margin_db".into(),
        opt(sim.gain_margin_db),
    );
    o.insert(
        "simultaneous_gain_margin_hz".into(),
        opt(sim.gain_margin_hz),
    );
    o.insert(
        "simultaneous_phase_margin_deg".into(),
        opt(sim.phase_margin_deg),
    );
    o.insert(
        "simultaneous_phase_margin_hz".into(),
        opt(sim.phase_margin_hz),
    );
    o.insert(
        "cross_error_pct".into(),
        cross_obj(&cross_list(rs, comp, outs, extra_cross_hz)),
    );
    o.insert("overshoot_pct".into(), num(outs.step.overshoot_pct));
    o.insert("settling_time_s".into(), opt(outs.step.settling_time_s));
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

fn gyro_json(g: &Gyro) -> Value {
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

fn loop_json(g: &Gyro, lp: &LoopParams) -> Value {
    json!({
        "K": num(lp.k),
        "T1": num(lp.t1),
        "T2": num(lp.t2),
        "implied_amplifier_gain_a_per_v": num(g.implied_amplifier_gain(lp.k)),
    })
}

fn comp_json(c: Option<&Compensator>) -> Value {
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
                    "kind": c.kind.as_str(),
                    "limit": num(c.limit),
                    "value": opt(c.value),
                    "unit": c.unit,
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
    let rs = RateSensor::new(design.gyro.clone(), design.lp);
    let comp = design.compensator.as_ref();
    let freqs = report_freqs(design.requirements.as_ref());
    let mut metrics = metrics_json(&rs, comp, m, &freqs);
    if let Some(band) = design
        .requirements
        .as_ref()
        .and_then(|r| r.cross_error_band_hz)
    {
        let (f, v) = analysis::worst_cross_error_pct(&rs, comp, band);
        metrics["cross_error_band"] = json!({
            "band_hz": [num(band[0]), num(band[1])],
            "worst_pct": num(v),
            "at_hz": num(f),
        });
    }
    json!({
        "name": design.name,
        "gyro": gyro_json(&design.gyro),
        "loop": loop_json(&design.gyro, &design.lp),
        "compensator": comp_json(comp),
        "metrics": metrics,
        "checks": checks_json(checks),
        "status": status(checks),
    })
}

// ---------------------------------------------------------------------------------------
// Text
// ---------------------------------------------------------------------------------------

fn poly_text(c: &[f64]) -> String {
    let n = c.len();
    let mut terms = Vec::new();
    for (i, &x) in c.iter().enumerate() {
        let p = n - 1 - i;
        let coef = sig(x, 6);
        terms.push(match p {
            0 => coef,
            1 => format!("{coef}·s"),
            _ => format!("{coef}·s^{p}"),
        });
    }
    terms.join(" + ")
}

fn margins_text(out: &mut String, mg: &Margins, neg_freqs: bool) {
    let freq_hdr = if neg_freqs {
        "freq (Hz, signed)"
    } else {
        "freq (Hz)"
    };
    let _ = writeln!(
        out,
        "  gain crossovers (|L| = 1): {}",
        mg.gain_crossings.len()
    );
    if !mg.gain_crossings.is_empty() {
        let _ = writeln!(out, "    {:>18}  {:>18}", freq_hdr, "phase margin (deg)");
        let min_f = mg.phase_margin_hz;
        for c in &mg.gain_crossings {
            let mark = if Some(c.freq_hz) == min_f {
                "  <- minimum"
            } else {
                ""
            };
            let _ = writeln!(
                out,
                "    {:>18}  {:>18}{}",
                sig(c.freq_hz, 5),
                fixed(c.phase_margin_deg, 2),
                mark
            );
        }
    }
    let _ = writeln!(
        out,
        "  phase crossovers (arg L = 180 deg): {}",
        mg.phase_crossings.len()
    );
    if !mg.phase_crossings.is_empty() {
        let _ = writeln!(out, "    {:>18}  {:>18}", freq_hdr, "gain margin (dB)");
        let min_f = mg.gain_margin_hz;
        for c in &mg.phase_crossings {
            let mark = if Some(c.freq_hz) == min_f {
                "  <- minimum"
            } else {
                ""
            };
            let _ = writeln!(
                out,
                "    {:>18}  {:>18}{}",
                sig(c.freq_hz, 5),
                fixed(c.gain_margin_db, 2),
                mark
            );
        }
    }
    let gm = match (mg.gain_margin_db, mg.gain_margin_hz) {
        (Some(v), Some(f)) => format!("{} dB at {} Hz", fixed(v, 2), sig(f, 5)),
        (Some(v), None) => format!("{} dB", fixed(v, 2)),
        (None, _) => "infinite (no phase crossover)".into(),
    };
    let pm = match (mg.phase_margin_deg, mg.phase_margin_hz) {
        (Some(v), Some(f)) => format!("{} deg at {} Hz", fixed(v, 2), sig(f, 5)),
        (Some(v), None) => format!("{} deg", fixed(v, 2)),
        (None, _) => "infinite (no gain crossover)".into(),
    };
    let _ = writeln!(out, "  gain margin:  {gm}");
    let _ = writeln!(out, "  phase margin: {pm}");
}

fn bw_text(bw: Option<f64>, above: bool, top: f64) -> String {
    match bw {
        Some(b) => sig(b, 5),
        None if above => format!("> {}", sig(top, 4)),
        None => "not found".into(),
    }
}

/// Human-readable verification report.
pub fn verify_text(design: &DesignFile, m: &Metrics, checks: &[Check]) -> String {
    let rs = RateSensor::new(design.gyro.clone(), design.lp);
    let comp = design.compensator.as_ref();
    let g = &design.gyro;
    let lp = &design.lp;
    let mut o = String::new();
    let _ = writeln!(o, "design: {}", design.name);
    let _ = writeln!(
        o,
        "gyro: {}  A = {} N·m·s², H = {} N·m·s, nutation H/A = {} Hz{}",
        g.name,
        sci(g.a, 4),
        sci(g.h, 4),
        sig(g.nutation_rad_s() / (2.0 * PI), 5),
        g.rate_range_dps
            .map(|r| format!(", range ±{} °/s", sig(r, 4)))
            .unwrap_or_default()
    );
    let _ = writeln!(
        o,
        "loop: W(s) = K (T1 s + 1)/(T1 s (T2 s + 1)²), K = {} N·m/rad, T1 = {} s, T2 = {} s \
         (implied amplifier gain {} A/V)",
        sig(lp.k, 5),
        sci(lp.t1, 4),
        sci(lp.t2, 4),
        sig(g.implied_amplifier_gain(lp.k), 5)
    );
    match comp {
        None => {
            let _ = writeln!(o, "compensator: none");
        }
        Some(c) => {
            let _ = writeln!(
                o,
                "compensator: C(s) = ({}) / ({})  [x_c = x + C·y, y_c = y - C·x]",
                poly_text(&c.num),
                poly_text(&c.den)
            );
        }
    }
    let _ = writeln!(o);

    // Poles.
    let _ = writeln!(
        o,
        "closed-loop poles (roots of A²s⁴D_Q² + (H s D_Q + N_Q)²): {}",
        m.poles.len()
    );
    let _ = writeln!(
        o,
        "  {:>3}  {:>14}  {:>14}  {:>12}  {:>11}",
        "#", "re (1/s)", "im (rad/s)", "freq (Hz)", "damping (-)"
    );
    for (i, p) in m.poles.iter().enumerate() {
        let _ = writeln!(
            o,
            "  {:>3}  {:>14}  {:>14}  {:>12}  {:>11}",
            i + 1,
            sig(p.re, 6),
            sig(p.im, 6),
            sig(p.freq_hz, 5),
            fixed(p.damping, 4)
        );
    }
    let max_re = m
        .poles
        .iter()
        .map(|p| p.re)
        .fold(f64::NEG_INFINITY, f64::max);
    let _ = writeln!(
        o,
        "stability: {} (max Re p = {} 1/s)",
        if m.stable {
            "STABLE, all poles in the open left half-plane"
        } else {
            "UNSTABLE, a pole has Re p >= 0"
        },
        sig(max_re, 5)
    );
    let _ = writeln!(o);

    let _ = writeln!(
        o,
        "margins, loop-at-a-time (classical, one channel broken, the other closed; what a \
         bench measures):"
    );
    let _ = writeln!(
        o,
        "  L_x(s) = Q (Q + H s)/(A² s⁴ + H s (Q + H s)), omega > 0; every crossing listed, \
         the margin is the minimum"
    );
    margins_text(&mut o, &m.loop_at_a_time, false);
    let _ = writeln!(o);
    let _ = writeln!(
        o,
        "margins, simultaneous (same gain/phase change in both channels at once):"
    );
    let _ = writeln!(
        o,
        "  complex loop L(s) = Q/(s (H + j A s)), both frequency halves (negative frequencies \
         signed)"
    );
    margins_text(&mut o, &m.simultaneous, true);
    let _ = writeln!(o);

    // Channel figures.
    let freqs = report_freqs(design.requirements.as_ref());
    let top = m.freq_range_hz[1];
    let outs = m.outputs();
    let out_cross = cross_list(&rs, comp, outs, &freqs);
    let (_, above) = checks::bandwidth_value(&rs, comp, m);
    let mut rows: Vec<(String, String, String)> = Vec::new();
    let lc = &m.loop_channels;
    let loop_cross = cross_list(&rs, None, lc, &freqs);
    let (_, loop_above) = checks::bandwidth_value(&rs, None, m);
    rows.push((
        "bandwidth (-3 dB of main), Hz".into(),
        bw_text(outs.bandwidth_hz, above, top),
        bw_text(lc.bandwidth_hz, loop_above, top),
    ));
    rows.push((
        "peak |main|, dB".into(),
        fixed(outs.peak_db, 3),
        fixed(lc.peak_db, 3),
    ));
    rows.push((
        "peak frequency, Hz".into(),
        sig(outs.peak_hz, 5),
        sig(lc.peak_hz, 5),
    ));
    for (i, &(f, p)) in out_cross.iter().enumerate() {
        rows.push((
            format!("cross error at {} Hz, % of input rate", hz_key(f)),
            fixed(p, 3),
            fixed(loop_cross.get(i).map(|x| x.1).unwrap_or(f64::NAN), 3),
        ));
    }
    let na = |s: String| {
        if s == "inf" || s == "nan" {
            "n/a".to_string()
        } else {
            s
        }
    };
    rows.push((
        "step overshoot (main), %".into(),
        na(fixed(outs.step.overshoot_pct, 2)),
        na(fixed(lc.step.overshoot_pct, 2)),
    ));
    rows.push((
        "step settling time (2 %), s".into(),
        opt_sig(outs.step.settling_time_s, 4, "not settled"),
        opt_sig(lc.step.settling_time_s, 4, "not settled"),
    ));
    rows.push((
        "step peak time, s".into(),
        na(sig(outs.step.peak_time_s, 4)),
        na(sig(lc.step.peak_time_s, 4)),
    ));
    if comp.is_some() {
        let _ = writeln!(o, "channels (input: rate on x):");
        let _ = writeln!(
            o,
            "  {:<42}  {:>14}  {:>14}",
            "", "compensated", "loop alone"
        );
        for (l, a, b) in &rows {
            let _ = writeln!(o, "  {:<42}  {:>14}  {:>14}", l, a, b);
        }
    } else {
        let _ = writeln!(o, "channels (input: rate on x):");
        for (l, a, _) in &rows {
            let _ = writeln!(o, "  {:<42}  {:>14}", l, a);
        }
    }
    if !m.stable {
        let _ = writeln!(
            o,
            "  (UNSTABLE loop: the frequency-domain figures describe no steady state and the \
             step response diverges)"
        );
    }
    let _ = writeln!(
        o,
        "  (search range {} .. {} Hz)",
        sig(m.freq_range_hz[0], 4),
        sig(top, 4)
    );
    let _ = writeln!(o);

    // Requirements.
    let _ = writeln!(o, "requirements:");
    let _ = writeln!(
        o,
        "  {:<18} {:>4} {:>12} {:>12} {:<5} {:<6} note",
        "requirement", "kind", "limit", "value", "unit", "result"
    );
    for c in checks {
        let value = match c.value {
            Some(v) => sig(v, 5),
            None => "inf/none".into(),
        };
        let _ = writeln!(
            o,
            "  {:<18} {:>4} {:>12} {:>12} {:<5} {:<6} {}",
            c.requirement,
            c.kind.as_str(),
            sig(c.limit, 5),
            value,
            c.unit,
            if c.met { "PASS" } else { "FAIL" },
            c.note
        );
    }
    let failed: Vec<&str> = checks
        .iter()
        .filter(|c| !c.met)
        .map(|c| c.requirement.as_str())
        .collect();
    if failed.is_empty() {
        let _ = writeln!(o, "status: met (all {} checks pass)", checks.len());
    } else {
        let _ = writeln!(o, "status: NOT MET ({})", failed.join(", "));
    }
    o
}

// ---------------------------------------------------------------------------------------
// Catalog table
// ---------------------------------------------------------------------------------------

/// Frequencies of the catalog table's cross errors, Hz: the paper's 20 Hz (Fig. 4) and
/// 70 Hz (Fig. 2).
pub const CATALOG_CROSS_HZ: [f64; 2] = [20.0, 70.0];

/// One catalog loop and its metrics.
#[derive(Debug, Clone)]
pub struct CatalogRow {
    pub rs: RateSensor,
    pub metrics: Metrics,
}

/// The five catalog loops of Table 1 with their metrics.
#[derive(Debug, Clone)]
pub struct CatalogTable {
    pub rows: Vec<CatalogRow>,
}

/// Verify the five catalog loops (catalog::all()).
pub fn catalog_table() -> CatalogTable {
    CatalogTable {
        rows: catalog::all()
            .into_iter()
            .map(|e| {
                let rs = RateSensor::new(e.gyro, e.lp);
                let metrics = analysis::verify(&rs, None, &CATALOG_CROSS_HZ);
                CatalogRow { rs, metrics }
            })
            .collect(),
    }
}

const CATALOG_HEADERS: [&str; 15] = [
    "gyro",
    "K, N·m/rad",
    "T1, s",
    "T2, s",
    "stable",
    "BW, Hz",
    "peak, dB",
    "GM lat, dB",
    "PM lat, deg",
    "GM sim, dB",
    "PM sim, deg",
    "cross 20 Hz, %",
    "cross 70 Hz, %",
    "overshoot, %",
    "settling, s",
];

fn margin_cell(x: Option<f64>) -> String {
    x.map(|v| fixed(v, 2)).unwrap_or_else(|| "inf".into())
}

impl CatalogTable {
    fn cells(&self) -> Vec<Vec<String>> {
        self.rows
            .iter()
            .map(|r| {
                let m = &r.metrics;
                let ch = &m.loop_channels;
                let (_, above) = checks::bandwidth_value(&r.rs, None, m);
                let cross = |f: f64| {
                    ch.cross_error_pct
                        .iter()
                        .find(|x| x.0 == f)
                        .map(|x| fixed(x.1, 3))
                        .unwrap_or_else(|| "-".into())
                };
                vec![
                    r.rs.gyro.name.clone(),
                    sig(r.rs.lp.k, 4),
                    sci(r.rs.lp.t1, 3),
                    sci(r.rs.lp.t2, 3),
                    if m.stable { "yes".into() } else { "NO".into() },
                    bw_text(ch.bandwidth_hz, above, m.freq_range_hz[1]),
                    fixed(ch.peak_db, 2),
                    margin_cell(m.loop_at_a_time.gain_margin_db),
                    margin_cell(m.loop_at_a_time.phase_margin_deg),
                    margin_cell(m.simultaneous.gain_margin_db),
                    margin_cell(m.simultaneous.phase_margin_deg),
                    cross(20.0),
                    cross(70.0),
                    fixed(ch.step.overshoot_pct, 1),
                    opt_sig(ch.step.settling_time_s, 3, "-"),
                ]
            })
            .collect()
    }

    /// Aligned plain-text table.
    pub fn text(&self) -> String {
        let cells = self.cells();
        let ncol = CATALOG_HEADERS.len();
        let mut w = vec![0usize; ncol];
        for (i, h) in CATALOG_HEADERS.iter().enumerate() {
            w[i] = h.chars().count();
        }
        for row in &cells {
            for (i, c) in row.iter().enumerate() {
                w[i] = w[i].max(c.chars().count());
            }
        }
        let pad = |s: &str, width: usize, left: bool| {
            let n = width.saturating_sub(s.chars().count());
            if left {
                format!("{s}{}", " ".repeat(n))
            } else {
                format!("{}{s}", " ".repeat(n))
            }
        };
        let mut o = String::new();
        let line = |o: &mut String, row: &[String]| {
            let parts: Vec<String> = row
                .iter()
                .enumerate()
                .map(|(i, c)| pad(c, w[i], i == 0))
                .collect();
            let _ = writeln!(o, "{}", parts.join("  ").trim_end());
        };
        let hdr: Vec<String> = CATALOG_HEADERS.iter().map(|s| s.to_string()).collect();
        line(&mut o, &hdr);
        for row in &cells {
            line(&mut o, row);
        }
        let _ = writeln!(o);
        let _ = writeln!(o, "{}", CATALOG_LEGEND);
        o
    }

    /// Markdown table (with the legend below).
    pub fn markdown(&self) -> String {
        let mut o = String::new();
        let _ = writeln!(o, "| {} |", CATALOG_HEADERS.join(" | "));
        let aligns: Vec<&str> = (0..CATALOG_HEADERS.len())
            .map(|i| if i == 0 { "---" } else { "---:" })
            .collect();
        let _ = writeln!(o, "|{}|", aligns.join("|"));
        for row in self.cells() {
            let _ = writeln!(o, "| {} |", row.join(" | "));
        }
        let _ = writeln!(o);
        let _ = writeln!(o, "{}", CATALOG_LEGEND);
        o
    }

    /// JSON array: one object per gyro with its gyro, loop and metrics.
    pub fn json(&self) -> Value {
        Value::Array(
            self.rows
                .iter()
                .map(|r| {
                    json!({
                        "gyro": gyro_json(&r.rs.gyro),
                        "loop": loop_json(&r.rs.gyro, &r.rs.lp),
                        "metrics": metrics_json(&r.rs, None, &r.metrics, &[]),
                    })
                })
                .collect(),
        )
    }
}

const CATALOG_LEGEND: &str =
    "Catalog loops of Table 1 (K = K_as·K_amp·K_tq). BW: -3 dB bandwidth of \
the main channel. GM/PM lat: loop-at-a-time (classical, one channel broken) gain and phase \
margins, minimum over every crossing; GM/PM sim: simultaneous margins of the complex loop \
(both frequency halves); inf: no crossover. cross: |w_y_meas/w_x| in percent of the input \
rate. overshoot/settling (2 %): unit step of the main channel.";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn number_formats() {
        assert_eq!(sig(33.1234, 4), "33.12");
        assert_eq!(sig(9.99996, 4), "10.00");
        assert_eq!(sig(1.5e-7, 4), "1.500e-7");
        assert_eq!(sig(-0.0001, 2), "-1.0e-4");
        assert_eq!(sig(f64::INFINITY, 3), "inf");
        assert_eq!(fixed(-0.0001, 2), "0.00");
        assert_eq!(hz_key(20.0), "20");
        assert_eq!(hz_key(12.5), "12.5");
        assert_eq!(hz_key(0.5), "0.5");
        assert_eq!(num(f64::NAN), Value::Null);
        assert_eq!(num(f64::INFINITY), Value::Null);
    }

    #[test]
    fn catalog_json_has_no_nan_and_all_five() {
        let t = catalog_table();
        let j = t.json();
        assert_eq!(j.as_array().unwrap().len(), 5);
        let s = serde_json::to_string(&j).unwrap();
        assert!(!s.contains("NaN") && !s.contains("inf"));
        assert!(j[3]["metrics"]["cross_error_pct"]["20"].is_number());
        let text = t.text();
        assert!(text.contains("MG-4") && text.contains("KIND 05-91"));
    }
}
