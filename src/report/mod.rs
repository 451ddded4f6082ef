//! Reports of a verification: JSON (`metrics_json`, `verify_json`), human-readable text
//! (`verify_text`) and the catalog table (`catalog_table`).
//!
//! Every number goes through [`num`] (JSON: non-finite -> null, never NaN/inf) or the
//! fixed-format helpers [`sig`] / [`fixed`] (text): the output is deterministic.

pub mod figures;
pub mod paper;
pub mod results_index;

use crate::model::catalog;
use crate::model::{Compensator, Gyro, LoopParams, RateSensor};
use crate::spec::{DesignFile, Requirements, DEFAULT_CROSS_ERROR_AT_HZ};
pub use crate::util::fmt::{fixed, hz_key, num, opt, sci, short, sig};
use crate::verify::checks::{self, Check};
use crate::verify::{self, ChannelMetrics, Margins, Metrics};
use serde_json::{json, Map, Value};
use std::f64::consts::PI;
use std::fmt::Write as _;

fn opt_sig(x: Option<f64>, n: usize, none: &str) -> String {
    x.map(|v| sig(v, n)).unwrap_or_else(|| none.to_string())
}

// ---------------------------------------------------------------------------------------
// JSON
// ---------------------------------------------------------------------------------------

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
            v.push((f, 100.0 * verify::outputs_hz(rs, comp, f).1.norm()));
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
    let rs = RateSensor::new(design.gyro.clone(), design.lp);
    let comp = design.compensator.as_ref();
    let freqs = report_freqs(design.requirements.as_ref());
    let mut metrics = metrics_json(&rs, comp, m, &freqs);
    if let Some(band) = design
        .requirements
        .as_ref()
        .and_then(|r| r.cross_error_band_hz)
    {
        let (f, v) = verify::worst_cross_error_pct(&rs, comp, band);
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
            c.kind().as_str(),
            sig(c.limit, 5),
            value,
            c.unit(),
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
                let metrics = verify::verify(&rs, None, &CATALOG_CROSS_HZ);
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

// ---------------------------------------------------------------------------------------
// Documents: one content, two renderings (Markdown, and self-contained HTML)
// ---------------------------------------------------------------------------------------

/// A block of a report. Text may use two inline marks: `code` and **bold**.
#[derive(Debug, Clone, PartialEq)]
pub enum Block {
    Heading(u8, String),
    Para(String),
    List(Vec<String>),
    /// Header, rows; `right[i]`: column i is right-aligned (numbers).
    Table {
        head: Vec<String>,
        right: Vec<bool>,
        rows: Vec<Vec<String>>,
    },
    /// A figure: its SVG file name (beside the report), caption, and the SVG itself
    /// (inlined in the HTML).
    Figure {
        file: String,
        caption: String,
        svg: String,
    },
}

/// A report: a title and blocks, rendered as Markdown ([`Doc::markdown`]) or as one
/// self-contained HTML file with the figures inline ([`Doc::html`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Doc {
    pub title: String,
    pub blocks: Vec<Block>,
}

fn md_cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

fn html_escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            _ => o.push(c),
        }
    }
    o
}

/// Inline marks to HTML: `code` and **bold**; everything else escaped.
fn html_inline(s: &str) -> String {
    let mut o = String::new();
    let mut rest = s;
    while !rest.is_empty() {
        let code = rest.find('`');
        let bold = rest.find("**");
        match (code, bold) {
            (Some(c), b) if b.is_none_or(|b| c < b) => {
                o += &html_escape(&rest[..c]);
                let after = &rest[c + 1..];
                match after.find('`') {
                    Some(e) => {
                        o += "<code>";
                        o += &html_escape(&after[..e]);
                        o += "</code>";
                        rest = &after[e + 1..];
                    }
                    None => {
                        o += &html_escape(&rest[c..]);
                        rest = "";
                    }
                }
            }
            (_, Some(b)) => {
                o += &html_escape(&rest[..b]);
                let after = &rest[b + 2..];
                match after.find("**") {
                    Some(e) => {
                        o += "<strong>";
                        o += &html_inline(&after[..e]);
                        o += "</strong>";
                        rest = &after[e + 2..];
                    }
                    None => {
                        o += &html_escape(&rest[b..]);
                        rest = "";
                    }
                }
            }
            _ => {
                o += &html_escape(rest);
                rest = "";
            }
        }
    }
    o
}

const HTML_STYLE: &str = "body{font-family:sans-serif;max-width:1000px;margin:2em auto;\
padding:0 1em;color:#111;line-height:1.45}\
h1{font-size:1.6em}h2{font-size:1.3em;border-bottom:1px solid #ccc;padding-bottom:2px;\
margin-top:1.6em}h3{font-size:1.1em}\
table{border-collapse:collapse;margin:0.8em 0;font-size:0.9em}\
th,td{border:1px solid #bbb;padding:3px 7px;vertical-align:top}th{background:#eee}\
td.r{text-align:right;white-space:nowrap}\
code{background:#f2f2f2;padding:0 3px;font-size:0.95em}\
figure{margin:1.4em 0;page-break-inside:avoid}figure svg{width:100%;height:auto;\
border:1px solid #ddd}figcaption{font-size:0.9em;color:#333;margin-top:4px}\
@media print{body{max-width:none;margin:0}h2{page-break-after:avoid}}";

impl Doc {
    /// Markdown: figures as images referring to the SVG files beside the report.
    pub fn markdown(&self) -> String {
        let mut o = format!("# {}\n", self.title);
        for b in &self.blocks {
            o.push('\n');
            match b {
                Block::Heading(l, t) => {
                    let _ = writeln!(o, "{} {t}", "#".repeat((*l).clamp(2, 6) as usize));
                }
                Block::Para(t) => {
                    let _ = writeln!(o, "{t}");
                }
                Block::List(items) => {
                    for i in items {
                        let _ = writeln!(o, "- {i}");
                    }
                }
                Block::Table { head, right, rows } => {
                    let h: Vec<String> = head.iter().map(|c| md_cell(c)).collect();
                    let _ = writeln!(o, "| {} |", h.join(" | "));
                    let al: Vec<&str> = (0..head.len())
                        .map(|i| {
                            if right.get(i).copied().unwrap_or(false) {
                                "---:"
                            } else {
                                "---"
                            }
                        })
                        .collect();
                    let _ = writeln!(o, "|{}|", al.join("|"));
                    for r in rows {
                        let cells: Vec<String> = r.iter().map(|c| md_cell(c)).collect();
                        let _ = writeln!(o, "| {} |", cells.join(" | "));
                    }
                }
                Block::Figure { file, caption, .. } => {
                    let _ = writeln!(o, "![{file}]({file})\n\n*{caption}*");
                }
            }
        }
        o
    }

    /// One HTML file, readable offline: no external style, script, font or image; the
    /// figures are inline SVG.
    pub fn html(&self) -> String {
        let mut o = String::new();
        o += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
        let _ = writeln!(o, "<title>{}</title>", html_escape(&self.title));
        let _ = writeln!(o, "<style>{HTML_STYLE}</style>\n</head>\n<body>");
        let _ = writeln!(o, "<h1>{}</h1>", html_inline(&self.title));
        for b in &self.blocks {
            match b {
                Block::Heading(l, t) => {
                    let l = (*l).clamp(2, 6);
                    let _ = writeln!(o, "<h{l}>{}</h{l}>", html_inline(t));
                }
                Block::Para(t) => {
                    let _ = writeln!(o, "<p>{}</p>", html_inline(t));
                }
                Block::List(items) => {
                    o += "<ul>\n";
                    for i in items {
                        let _ = writeln!(o, "<li>{}</li>", html_inline(i));
                    }
                    o += "</ul>\n";
                }
                Block::Table { head, right, rows } => {
                    o += "<table>\n<tr>";
                    for h in head {
                        let _ = write!(o, "<th>{}</th>", html_inline(h));
                    }
                    o += "</tr>\n";
                    for r in rows {
                        o += "<tr>";
                        for (i, c) in r.iter().enumerate() {
                            let cls = if right.get(i).copied().unwrap_or(false) {
                                " class=\"r\""
                            } else {
                                ""
                            };
                            let _ = write!(o, "<td{cls}>{}</td>", html_inline(c));
                        }
                        o += "</tr>\n";
                    }
                    o += "</table>\n";
                }
                Block::Figure { file, caption, svg } => {
                    let id = file.trim_end_matches(".svg");
                    let _ = writeln!(o, "<figure id=\"{}\">", html_escape(id));
                    o += svg.trim_end();
                    let _ = writeln!(
                        o,
                        "\n<figcaption>{} (<code>{}</code>)</figcaption>\n</figure>",
                        html_inline(caption),
                        html_escape(file)
                    );
                }
            }
        }
        o += "</body>\n</html>\n";
        o
    }
}

// ---------------------------------------------------------------------------------------
// Design report (report.md, report.html and the figures), from a design file alone
// ---------------------------------------------------------------------------------------

/// Settings of a design report that are not in the design file. The defaults are the
/// ones the synthesis uses, so `dtg-synth report DESIGN.yaml` without options regenerates
/// a synthesis's report byte for byte.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportOptions {
    /// ADC modules added to the paper's Table 2 (`--adc FILE.yaml`).
    pub extra_adcs: Vec<crate::model::testbench::AdcModule>,
    /// Where the extra modules came from (named in the report).
    pub adc_source: Option<String>,
    /// Measuring resistor R_x = R_y, Ω (100 Ω in the paper).
    pub resistor_ohm: f64,
    /// Wanted rate amplitude of the bench plan, °/s (10 °/s: the paper's Fig. 4), capped
    /// by the gyro's range (eq. 6) and the bench's 2° amplitude.
    pub rate_dps: f64,
}

impl Default for ReportOptions {
    fn default() -> Self {
        Self {
            extra_adcs: Vec::new(),
            adc_source: None,
            resistor_ohm: 100.0,
            rate_dps: 10.0,
        }
    }
}

/// The files of a report: (file name, contents), and whether every requirement is met.
#[derive(Debug, Clone)]
pub struct ReportFiles {
    pub files: Vec<(String, String)>,
    pub met: bool,
}

/// Names of the figure files, in the order of the report.
pub const FIGURE_FILES: [&str; 4] = ["bode.svg", "nyquist.svg", "cross_error.svg", "step.svg"];

/// One design re-verified: the loop, its compensator, requirements, metrics and checks.
struct Verified {
    rs: RateSensor,
    comp: Option<Compensator>,
    req: Requirements,
    m: Metrics,
    chk: Vec<Check>,
}

fn verified(
    gyro: &Gyro,
    lp: LoopParams,
    comp: Option<&Compensator>,
    req: &Requirements,
) -> Verified {
    let rs = RateSensor::new(gyro.clone(), lp);
    let m = verify::verify(&rs, comp, &crate::spec::cross_report_freqs(req));
    let chk = checks::check(req, &rs, comp, &m);
    Verified {
        rs,
        comp: comp.cloned(),
        req: req.clone(),
        m,
        chk,
    }
}

fn requirements_or_default(design: &DesignFile) -> Requirements {
    design.requirements.clone().unwrap_or_default()
}

/// The catalog loop of a design's gyro when the gyro is a catalog one (same parameters),
/// verified against the design's requirements.
fn catalog_of(design: &DesignFile) -> Option<Verified> {
    catalog::find(&design.gyro.name)
        .filter(|e| e.gyro == design.gyro)
        .map(|e| verified(&e.gyro, e.lp, None, &requirements_or_default(design)))
}

fn jnum(v: &Value) -> String {
    if let Some(i) = v.as_i64() {
        return format!("{i}");
    }
    match v.as_f64() {
        Some(x) => sig(x, 5),
        None => match v {
            Value::Null => "-".into(),
            Value::String(s) => s.clone(),
            other => other.to_string(),
        },
    }
}

fn value_or_none(v: Option<f64>) -> String {
    match v {
        Some(x) if x.is_finite() => sig(x, 4),
        _ => "none (no crossover)".into(),
    }
}

fn kind_sign(c: &Check) -> &'static str {
    match c.kind() {
        checks::Kind::Min => ">=",
        checks::Kind::Max => "<=",
    }
}

/// Distance of the achieved value from the limit on the good side (negative: violated),
/// in the requirement's unit.
fn margin_to_limit(c: &Check) -> String {
    match c.value {
        Some(v) if v.is_finite() => {
            let d = match c.kind() {
                checks::Kind::Min => v - c.limit,
                checks::Kind::Max => c.limit - v,
            };
            let s = sig(d, 4);
            if d > 0.0 {
                format!("+{s}")
            } else {
                s
            }
        }
        _ if c.met => "unbounded".into(),
        _ => "-".into(),
    }
}

fn pass(met: bool) -> String {
    if met { "pass" } else { "**FAIL**" }.into()
}

/// Frequencies of the bench plan: 1, 2, 5, 10, 20, 50 ... Hz up to the requirement's
/// cross-error frequency (or the top of its band), that frequency included.
pub fn bench_freqs(req: &Requirements) -> Vec<f64> {
    let top = req
        .cross_error_band_hz
        .map(|b| b[1])
        .unwrap_or(req.cross_error_at_hz);
    if !(top.is_finite() && top > 0.0) {
        return vec![DEFAULT_CROSS_ERROR_AT_HZ];
    }
    let mut v = Vec::new();
    let mut decade = 1.0;
    'outer: while decade <= top {
        for m in [1.0, 2.0, 5.0] {
            let f = m * decade;
            if f > top * (1.0 + 1e-12) {
                break 'outer;
            }
            v.push(f);
        }
        decade *= 10.0;
    }
    if v.last().is_none_or(|&l| (l / top - 1.0).abs() > 1e-9) {
        v.push(top);
    }
    v
}

fn traces_of<'a>(
    main: &'a Verified,
    label: &str,
    other: Option<(&'a Verified, &str)>,
) -> Vec<crate::report::figures::Trace<'a>> {
    use crate::report::figures::Trace;
    let mut t = Vec::new();
    match &main.comp {
        Some(c) => {
            t.push(Trace {
                label: format!("{label}, compensated outputs"),
                rs: &main.rs,
                comp: Some(c),
            });
            t.push(Trace {
                label: format!("{label}, loop alone"),
                rs: &main.rs,
                comp: None,
            });
        }
        None => t.push(Trace {
            label: label.to_string(),
            rs: &main.rs,
            comp: None,
        }),
    }
    if let Some((o, l)) = other {
        t.push(Trace {
            label: l.to_string(),
            rs: &o.rs,
            comp: o.comp.as_ref(),
        });
    }
    t
}

/// The four figures for `traces`; crossings marked for the traces in `marks`.
fn figures(
    traces: &[crate::report::figures::Trace],
    marks: &[crate::report::figures::Marks],
    req: Option<&Requirements>,
    settling: &[Option<f64>],
) -> Result<Vec<(String, String)>, String> {
    use crate::report::figures;
    Ok(vec![
        ("bode.svg".to_string(), figures::bode_svg(traces)?),
        (
            "nyquist.svg".to_string(),
            figures::nyquist_svg(traces, marks)?,
        ),
        (
            "cross_error.svg".to_string(),
            figures::cross_error_svg(traces, req)?,
        ),
        (
            "step.svg".to_string(),
            figures::step_svg(traces, figures::step_horizon_s(settling))?,
        ),
    ])
}

fn figure_blocks(figs: &[(String, String)], captions: &[String; 4]) -> Vec<Block> {
    figs.iter()
        .zip(captions)
        .map(|((file, svg), cap)| Block::Figure {
            file: file.clone(),
            caption: cap.clone(),
            svg: svg.clone(),
        })
        .collect()
}

/// Channel figures of one set of outputs: (bandwidth, peak dB, peak Hz, cross at the
/// report frequencies, overshoot, settling, peak time).
fn channel_cells(v: &Verified, comp: Option<&Compensator>, ch: &ChannelMetrics) -> Vec<String> {
    let (_, above) = checks::bandwidth_value(&v.rs, comp, &v.m);
    let freqs = crate::spec::cross_report_freqs(&v.req);
    let cross = cross_list(&v.rs, comp, ch, &freqs);
    let mut c = vec![
        bw_text(ch.bandwidth_hz, above, v.m.freq_range_hz[1]),
        fixed(ch.peak_db, 3),
        sig(ch.peak_hz, 4),
    ];
    for f in &freqs {
        c.push(
            cross
                .iter()
                .find(|x| x.0 == *f)
                .map(|x| sig(x.1, 4))
                .unwrap_or_else(|| "-".into()),
        );
    }
    if let Some(band) = v.req.cross_error_band_hz {
        let (f, p) = verify::worst_cross_error_pct(&v.rs, comp, band);
        c.push(format!("{} (at {} Hz)", sig(p, 4), sig(f, 4)));
    }
    let na = |s: String| {
        if s == "inf" || s == "nan" {
            "n/a".to_string()
        } else {
            s
        }
    };
    c.push(na(fixed(ch.step.overshoot_pct, 2)));
    c.push(opt_sig(ch.step.settling_time_s, 4, "not settled"));
    c.push(na(sig(ch.step.peak_time_s, 4)));
    c
}

fn channel_labels(req: &Requirements) -> Vec<String> {
    let mut l = vec![
        "bandwidth (-3 dB of main), Hz".to_string(),
        "peak of main, dB".to_string(),
        "peak frequency, Hz".to_string(),
    ];
    for f in crate::spec::cross_report_freqs(req) {
        l.push(format!(
            "cross error at {} Hz, % of the input rate",
            hz_key(f)
        ));
    }
    if let Some([a, b]) = req.cross_error_band_hz {
        l.push(format!(
            "worst cross error over {}-{} Hz, %",
            short(a),
            short(b)
        ));
    }
    l.push("step overshoot (main), %".into());
    l.push("step settling time (2 %), s".into());
    l.push("step peak time, s".into());
    l
}

fn poles_table(m: &Metrics) -> Block {
    Block::Table {
        head: vec![
            "#".into(),
            "re, 1/s".into(),
            "im, rad/s".into(),
            "frequency |p|/2π, Hz".into(),
            "damping -Re p/|p|".into(),
            "".into(),
        ],
        right: vec![true, true, true, true, true, false],
        rows: m
            .poles
            .iter()
            .enumerate()
            .map(|(i, p)| {
                vec![
                    format!("{}", i + 1),
                    sig(p.re, 5),
                    sig(p.im, 5),
                    sig(p.freq_hz, 5),
                    fixed(p.damping, 4),
                    if p.re >= 0.0 {
                        "**unstable**".into()
                    } else if p.damping < 0.1 {
                        "lightly damped".into()
                    } else {
                        String::new()
                    },
                ]
            })
            .collect(),
    }
}

fn crossings_table(mg: &Margins) -> Block {
    let mut rows = Vec::new();
    for c in &mg.gain_crossings {
        let min = mg.phase_margin_hz == Some(c.freq_hz);
        rows.push(vec![
            "gain crossover (|L_x| = 1)".into(),
            sig(c.freq_hz, 6),
            format!("phase margin {} deg", fixed(c.phase_margin_deg, 2)),
            if min { "minimum".into() } else { String::new() },
        ]);
    }
    for c in &mg.phase_crossings {
        let min = mg.gain_margin_hz == Some(c.freq_hz);
        rows.push(vec![
            "phase crossover (arg L_x = 180°)".into(),
            sig(c.freq_hz, 6),
            format!("gain margin {} dB", fixed(c.gain_margin_db, 2)),
            if min { "minimum".into() } else { String::new() },
        ]);
    }
    Block::Table {
        head: vec![
            "crossing".into(),
            "frequency, Hz".into(),
            "margin there".into(),
            "".into(),
        ],
        right: vec![false, true, false, false],
        rows,
    }
}

/// A polynomial in descending powers of s with signs folded in: "-8.08e-8·s^2 + 3.37e-4·s - 6.45e-6".
fn poly_s(c: &[f64]) -> String {
    let n = c.len();
    let mut o = String::new();
    for (i, &x) in c.iter().enumerate() {
        if x == 0.0 && n > 1 {
            continue;
        }
        let p = n - 1 - i;
        let mag = sig(x.abs(), 6);
        let term = match p {
            0 => mag,
            1 => format!("{mag}·s"),
            _ => format!("{mag}·s^{p}"),
        };
        if o.is_empty() {
            if x < 0.0 {
                o.push('-');
            }
        } else {
            o += if x < 0.0 { " - " } else { " + " };
        }
        o += &term;
    }
    if o.is_empty() {
        "0".into()
    } else {
        o
    }
}

/// The test-bench plan section (paper, second half) for the loop's own outputs.
fn bench_blocks(v: &Verified, opts: &ReportOptions) -> Vec<Block> {
    use crate::model::testbench::{self, BenchOptions, RateLimit};
    let mut adcs = testbench::table2();
    adcs.extend(opts.extra_adcs.iter().cloned());
    let bo = BenchOptions {
        resistor_ohm: opts.resistor_ohm,
        target_rate_dps: Some(opts.rate_dps),
        adcs,
        ..BenchOptions::default()
    };
    let freqs = bench_freqs(&v.req);
    let plan = testbench::bench_plan(&v.rs, &freqs, &bo);
    let g = &v.rs.gyro;
    let mut b = vec![Block::Heading(2, "Test-bench plan".into())];
    b.push(Block::Para(format!(
        "Rotary-vibration bench of the paper (second half): the case oscillates about x as \
         γ·sin ωt, so the set rate amplitude is w_x0 = γ·ω (eq. 5). Wanted amplitude {} °/s \
         (the paper's Fig. 4), capped by the gyro's range (eq. 6: γ <= w_max/ω{}) and by the \
         bench's {}° amplitude. The voltages are those on the measuring resistors \
         R_x = R_y = {} Ω, U = R·J = R·H·|w_meas|/K_tq (H = {} N·m·s, K_tq = {} N·m/A), of \
         the loop's own outputs{}. Resolution for a {} % measurement: U_cross >= 100·U_min; \
         sampling at least 2·f (the paper recommends >= {} kHz). Test frequencies up to the \
         requirement's cross-error frequency.",
        short(opts.rate_dps),
        match plan.rate_range_dps {
            Some(r) => format!(", w_max = {} °/s", short(r)),
            None => ", no range given: no eq. 6 limit".into(),
        },
        short(bo.bench_amplitude_limit_deg),
        short(opts.resistor_ohm),
        short(g.h),
        short(g.torquer_gain),
        if v.comp.is_some() {
            " (the decoupling compensator acts in software after the ADC and does not \
             change them)"
        } else {
            ""
        },
        short(bo.relative_error_pct),
        short(bo.recommended_sample_rate_hz / 1e3),
    )));
    let limit_text = |l: RateLimit| match l {
        RateLimit::Target => "wanted rate",
        RateLimit::GyroRange => "gyro range (eq. 6)",
        RateLimit::BenchAmplitude => "bench 2° limit",
    };
    let mut rows = Vec::new();
    for p in &plan.points {
        let q: Vec<String> = p
            .modules
            .iter()
            .filter(|m| m.qualifies)
            .filter_map(|m| m.range_v.map(|r| format!("{} (±{} V)", m.name, short(r))))
            .collect();
        rows.push(vec![
            format!(
                "{}{}",
                short(p.freq_hz),
                if p.within_bench_range {
                    ""
                } else {
                    " (beyond the bench)"
                }
            ),
            sig(p.amplitude_deg, 4),
            sig(p.rate_amplitude_dps, 4),
            limit_text(p.rate_limit).into(),
            sig(p.main_voltage_v, 4),
            sig(p.cross_voltage_v * 1e3, 4),
            sig(p.cross_error_pct, 4),
            sig(p.required_resolution_mv, 4),
            short(p.required_sample_rate_hz),
            if q.is_empty() {
                "none".into()
            } else {
                q.join(", ")
            },
        ]);
    }
    b.push(Block::Table {
        head: [
            "f, Hz",
            "γ, deg",
            "w_x0, °/s",
            "w_x0 set by",
            "U main, V",
            "U cross, mV",
            "cross, %",
            "U_min needed, mV",
            "sampling >= 2f, Hz",
            "qualifying ADC modules (range)",
        ]
        .map(String::from)
        .to_vec(),
        right: vec![true, true, true, false, true, true, true, true, true, false],
        rows,
    });
    let s = &plan.summary;
    b.push(Block::Para(format!(
        "**One range for the whole test:** the smallest cross voltage, {} mV at {} Hz, asks \
         for a resolution U_min <= {} mV; the largest voltage to hold is {} V; sampling \
         >= {} Hz.",
        s.min_cross_voltage_v
            .map(|x| sig(x * 1e3, 4))
            .unwrap_or_else(|| "-".into()),
        s.worst_case_freq_hz
            .map(short)
            .unwrap_or_else(|| "-".into()),
        s.required_resolution_mv
            .map(|x| sig(x, 4))
            .unwrap_or_else(|| "-".into()),
        s.max_peak_voltage_v
            .map(|x| sig(x, 4))
            .unwrap_or_else(|| "-".into()),
        short(s.required_sample_rate_hz)
    )));
    let yes = |x: bool| if x { "yes" } else { "no" }.to_string();
    let rows: Vec<Vec<String>> = s
        .modules
        .iter()
        .zip(&bo.adcs)
        .map(|(q, a)| {
            vec![
                q.name.clone(),
                format!("{}", a.bits),
                q.range_v
                    .map(|r| format!("±{}", short(r)))
                    .unwrap_or_else(|| "none holds the peak".into()),
                match (q.resolution_mv, q.computed_resolution_mv) {
                    (Some(p), Some(c)) => format!("{} ({})", short(p), sig(c, 3)),
                    _ => "-".into(),
                },
                format!(
                    "{}{}",
                    short(q.sample_rate_hz / 1e3),
                    if a.printed_value_doubtful {
                        format!(" (printed {})", short(a.max_sample_rate_hz / 1e3))
                    } else {
                        String::new()
                    }
                ),
                yes(q.resolution_ok),
                yes(q.sample_rate_ok),
                yes(q.meets_recommended_sample_rate),
                if q.qualifies {
                    "**yes**".into()
                } else {
                    "no".into()
                },
            ]
        })
        .collect();
    b.push(Block::Table {
        head: [
            "ADC module",
            "bits",
            "range to use, V",
            "resolution, mV (2·range/2^bits)",
            "sample rate, kHz",
            "resolution <= U_min",
            "sampling >= 2f",
            ">= 200 kHz (paper)",
            "qualifies",
        ]
        .map(String::from)
        .to_vec(),
        right: vec![false, true, true, true, true, false, false, false, false],
        rows,
    });
    let mut notes = vec![
        "The range is the smallest one holding the largest of the main and cross voltages \
         (one range for both channels, as on a single-range module such as ZETLAB 210); a \
         module with per-channel ranges can put the cross channel on a smaller range."
            .to_string(),
        "The paper's conclusion asks for a resolution of at most 0.3 mV and at least 200 kHz \
         and recommends L-Card E14-440, ZETLAB 210 and QMBox17-16."
            .to_string(),
    ];
    let widest = bo
        .adcs
        .iter()
        .flat_map(|a| a.ranges_v.iter().copied())
        .fold(0.0, f64::max);
    if let Some(peak) = s.max_peak_voltage_v.filter(|&p| p > widest && widest > 0.0) {
        notes.push(format!(
            "The largest voltage, {} V, exceeds every input range (widest ±{} V): a measuring \
             resistor of at most {} Ω keeps it within range (`dtg-synth report DESIGN.yaml \
             --resistor-ohm R`; every voltage scales with R), or a smaller rate amplitude \
             (`--rate-dps`).",
            sig(peak, 4),
            short(widest),
            sig(opts.resistor_ohm * widest / peak, 3)
        ));
    }
    for a in &bo.adcs {
        if let Some(n) = &a.note {
            notes.push(format!("{}: {n}.", a.name));
        }
    }
    notes.push(match &opts.adc_source {
        Some(src) => format!(
            "ADC modules: the paper's Table 2 and {} from `{src}`.",
            opts.extra_adcs.len()
        ),
        None => "ADC modules: the paper's Table 2 (add modules with `dtg-synth report \
                 DESIGN.yaml --adc FILE.yaml`)."
            .to_string(),
    });
    if !plan.skipped_freqs_hz.is_empty() {
        notes.push(format!(
            "skipped frequencies (not > 0): {:?}",
            plan.skipped_freqs_hz
        ));
    }
    b.push(Block::List(notes));
    b
}

fn robust_blocks(doc: &Value) -> Vec<Block> {
    let Some(r) = doc.get("robust").filter(|r| r.is_object()) else {
        return Vec::new();
    };
    let mut b = vec![Block::Heading(
        2,
        "Robustness over the tolerance box".into(),
    )];
    let t = &r["tolerances"];
    b.push(Block::Para(format!(
        "As recorded in the design file by the synthesis (not recomputed here): tolerances \
         A ±{} %, H ±{} %, K ±{} %; designed over {} plants (nominal and corners), verified \
         on {} samples ({} per axis); all stable: {}.",
        jnum(&t["A_pct"]),
        jnum(&t["H_pct"]),
        jnum(&t["K_pct"]),
        jnum(&r["design_plants"]),
        jnum(&r["samples"]),
        jnum(&r["samples_per_axis"]),
        if r["all_stable"].as_bool() == Some(true) {
            "yes"
        } else {
            "**NO**"
        }
    )));
    if let Some(list) = r["worst_checks"].as_array() {
        let rows = list
            .iter()
            .map(|c| {
                let sign = if c["kind"].as_str() == Some("min") {
                    ">="
                } else {
                    "<="
                };
                vec![
                    c["requirement"].as_str().unwrap_or("-").to_string(),
                    c["unit"].as_str().unwrap_or("").to_string(),
                    format!("{sign} {}", jnum(&c["limit"])),
                    jnum(&c["value"]),
                    pass(c["met"].as_bool() == Some(true)),
                    c["note"].as_str().unwrap_or("").to_string(),
                ]
            })
            .collect();
        b.push(Block::Table {
            head: [
                "requirement",
                "unit",
                "limit",
                "worst over the box",
                "result",
                "where",
            ]
            .map(String::from)
            .to_vec(),
            right: vec![false, false, true, true, false, false],
            rows,
        });
    }
    if r.get("worst_band_cross_pct").is_some() {
        let at = &r["worst_band_cross_at"];
        b.push(Block::Para(format!(
            "Worst cross error over the compensator band on the box: {} % (A×{}, H×{}, K×{}, \
             at {} Hz).",
            jnum(&r["worst_band_cross_pct"]),
            jnum(&at["A_factor"]),
            jnum(&at["H_factor"]),
            jnum(&at["K_factor"]),
            jnum(&at["freq_hz"])
        )));
    }
    b
}

const SEARCH_RECORD_KEYS: [(&str, &str); 6] = [
    (
        "convex_solves",
        "convex subproblems (LPs/SOCPs) solved by Clarabel",
    ),
    (
        "clarabel_iterations",
        "Clarabel interior-point iterations, summed",
    ),
    ("outer_iterations", "T2 values of the outer search (argmin)"),
    ("evaluations", "gridded evaluations of candidate loops"),
    (
        "grid_points",
        "frequency points of the final optimizer grid",
    ),
    (
        "grid_refinements",
        "grid refinements after the verifier found a violation the grid missed",
    ),
];

fn search_blocks(doc: &Value) -> Vec<Block> {
    let mut b = vec![Block::Heading(2, "Search record".into())];
    match doc.get("search_record").and_then(|v| v.as_object()) {
        Some(rec) => {
            let mut rows: Vec<Vec<String>> = Vec::new();
            for (k, what) in SEARCH_RECORD_KEYS {
                if let Some(v) = rec.get(k) {
                    rows.push(vec![k.to_string(), jnum(v), what.to_string()]);
                }
            }
            for (k, v) in rec {
                if !SEARCH_RECORD_KEYS.iter().any(|(n, _)| n == k) {
                    rows.push(vec![k.clone(), jnum(v), String::new()]);
                }
            }
            b.push(Block::Para(
                "As recorded in the design file by the synthesis (deterministic counts; no \
                 wall time):"
                    .into(),
            ));
            b.push(Block::Table {
                head: vec!["item".into(), "count".into(), "meaning".into()],
                right: vec![false, true, false],
                rows,
            });
        }
        None => b.push(Block::Para(
            "None: this design file was not written by the synthesis (no `search_record`).".into(),
        )),
    }
    b
}

/// The whole report of a design file: `design` is the parsed file, `doc` the same file as
/// a generic value (for the output-only keys the synthesis writes: status, objective,
/// search record, robust worst case), `source` the file name shown in the report (the
/// bare name keeps the bytes independent of where the file lies).
pub fn design_report(
    design: &DesignFile,
    doc: &Value,
    source: &str,
    opts: &ReportOptions,
) -> Result<ReportFiles, String> {
    let req = requirements_or_default(design);
    let v = verified(&design.gyro, design.lp, design.compensator.as_ref(), &req);
    let cat = catalog_of(design);
    let cat_same = cat
        .as_ref()
        .is_some_and(|c| c.rs.lp == design.lp && design.compensator.is_none());
    let met = checks::all_met(&v.chk);
    let g = &design.gyro;
    let mut b: Vec<Block> = Vec::new();

    // Header
    let mut head = format!(
        "Generated by dtg-synth {} from `{source}` alone (gyro, loop, compensator and \
         requirements; every figure below is re-verified from them). Regenerate: \
         `dtg-synth report {source}`.",
        env!("CARGO_PKG_VERSION")
    );
    if let Some(gb) = doc.get("generated_by").and_then(|x| x.as_str()) {
        head += &format!(" The design file says: \"{gb}\".");
    }
    b.push(Block::Para(head));
    let failed: Vec<&str> = v
        .chk
        .iter()
        .filter(|c| !c.met)
        .map(|c| c.requirement.as_str())
        .collect();
    let mut status = if met {
        format!(
            "**Status: met** — all {} checks pass (re-verified).",
            v.chk.len()
        )
    } else {
        format!("**Status: NOT MET** — failing: {}.", failed.join(", "))
    };
    if let Some(s) = doc.get("status").and_then(|x| x.as_str()) {
        status += &format!(" Status recorded by the synthesis: `{s}`.");
    }
    b.push(Block::Para(status));
    b.push(Block::Para(format!(
        "Gyro {}: A = {} N·m·s², H = {} N·m·s, nutation H/A = {} Hz{}; K_as = {} V/rad, \
         K_tq = {} N·m/A, catalog K_amp = {} A/V.",
        g.name,
        sci(g.a, 4),
        sci(g.h, 4),
        sig(g.nutation_rad_s() / (2.0 * PI), 5),
        g.rate_range_dps
            .map(|r| format!(", range ±{} °/s", sig(r, 4)))
            .unwrap_or_default(),
        sig(g.angle_sensor_gain, 4),
        sig(g.torquer_gain, 4),
        sig(g.amplifier_gain, 4)
    )));

    // Loop
    b.push(Block::Heading(2, "Loop".into()));
    b.push(Block::Para(
        "Torquer feedback of each channel Q(s) = K (T1 s + 1)/(T1 s (T2 s + 1)²), \
         K = K_as·K_amp·K_tq."
            .into(),
    ));
    let amp = |k: f64| g.implied_amplifier_gain(k);
    let mut head = vec!["parameter".to_string(), "this design".to_string()];
    if cat.is_some() {
        head.push("catalog loop (Table 1)".into());
    }
    let mut rows = Vec::new();
    for (name, a, c) in [
        ("K, N·m/rad", design.lp.k, cat.as_ref().map(|c| c.rs.lp.k)),
        ("T1, s", design.lp.t1, cat.as_ref().map(|c| c.rs.lp.t1)),
        ("T2, s", design.lp.t2, cat.as_ref().map(|c| c.rs.lp.t2)),
        (
            "amplifier gain K/(K_as·K_tq), A/V",
            amp(design.lp.k),
            cat.as_ref().map(|c| amp(c.rs.lp.k)),
        ),
    ] {
        let mut r = vec![name.to_string(), sig(a, 5)];
        if let Some(c) = c {
            r.push(sig(c, 5));
        }
        rows.push(r);
    }
    let n = head.len();
    b.push(Block::Table {
        head,
        right: (0..n).map(|i| i > 0).collect(),
        rows,
    });
    if cat_same {
        b.push(Block::Para(
            "This design is the catalog loop itself: the catalog columns repeat it.".into(),
        ));
    }
    if let Some(o) = doc.get("objective").filter(|o| o.is_object()) {
        b.push(Block::Para(format!(
            "Objective of the synthesis `{}`: {} {}{}.",
            o["name"].as_str().unwrap_or("-"),
            jnum(&o["value"]),
            o["unit"].as_str().unwrap_or(""),
            if design.compensator.is_some() {
                " (of the loop alone; the compensator is designed for it afterwards)"
            } else {
                ""
            }
        )));
    }
    if let Some(c) = &design.compensator {
        b.push(Block::Heading(3, "Decoupling compensator".into()));
        b.push(Block::Para(format!(
            "C(s) = ({}) / ({}), on the measured rates: x_c = x + C·y, y_c = y - C·x.",
            poly_s(&c.num),
            poly_s(&c.den)
        )));
        if let Some(d) = doc.get("compensator_discrete").filter(|d| d.is_object()) {
            let list = |k: &str| -> String {
                d[k].as_array()
                    .map(|a| a.iter().map(jnum).collect::<Vec<_>>().join(", "))
                    .unwrap_or_else(|| "-".into())
            };
            b.push(Block::Para(format!(
                "Discrete form for firmware ({}, {} Hz), as recorded in the design file: \
                 b = [{}], a = [{}]; {}.",
                d["method"].as_str().unwrap_or("-"),
                jnum(&d["sample_rate_hz"]),
                list("b"),
                list("a"),
                d["form"].as_str().unwrap_or("")
            )));
        }
    }

    // Requirements
    b.push(Block::Heading(2, "Requirements".into()));
    let mut head: Vec<String> = [
        "requirement",
        "unit",
        "limit",
        "achieved",
        "margin to the limit",
        "result",
    ]
    .map(String::from)
    .to_vec();
    if cat.is_some() {
        head.push("catalog loop".into());
        head.push("catalog result".into());
    }
    head.push("how".into());
    let rows: Vec<Vec<String>> = v
        .chk
        .iter()
        .map(|c| {
            let mut r = vec![
                format!("`{}`", c.requirement),
                c.unit().to_string(),
                format!("{} {}", kind_sign(c), sig(c.limit, 4)),
                value_or_none(c.value),
                margin_to_limit(c),
                pass(c.met),
            ];
            if let Some(cv) = &cat {
                match cv.chk.iter().find(|x| x.requirement == c.requirement) {
                    Some(x) => {
                        r.push(value_or_none(x.value));
                        r.push(pass(x.met));
                    }
                    None => {
                        r.push("-".into());
                        r.push("-".into());
                    }
                }
            }
            r.push(c.note.clone());
            r
        })
        .collect();
    let n = head.len();
    let mut right = vec![false; n];
    for i in [2, 3, 4] {
        right[i] = true;
    }
    if cat.is_some() {
        right[6] = true;
    }
    b.push(Block::Table { head, right, rows });
    b.push(Block::Para(
        "Margin to the limit: achieved - limit for a minimum, limit - achieved for a maximum \
         (negative: violated). Gain and phase margins are loop-at-a-time (classical: one \
         channel broken, the other closed); `stable` is max Re of the closed-loop poles."
            .into(),
    ));
    if design.requirements.is_none() {
        b.push(Block::Para(
            "The design file has no requirements: only stability is checked; cross errors \
             are reported at 20 Hz (the paper's frequency)."
                .into(),
        ));
    }
    if !met {
        b.push(Block::Heading(3, "Why the requirements are not met".into()));
        let mut items = Vec::new();
        for s in crate::verify::checks::shortfalls(&v.chk)
            .iter()
            .filter(|s| s.binding)
        {
            items.push(if s.met {
                format!(
                    "`{}` binds: achieved {} at the limit {} {}",
                    s.requirement,
                    value_or_none(s.achieved),
                    sig(s.limit, 4),
                    s.unit()
                )
            } else {
                match s.achieved.filter(|x| x.is_finite()) {
                    Some(a) if s.shortfall.is_finite() => format!(
                        "`{}` is not met: achieved {} against {} {}, short by {} {}",
                        s.requirement,
                        sig(a, 4),
                        sig(s.limit, 4),
                        s.unit(),
                        sig(s.shortfall, 3),
                        s.unit()
                    ),
                    _ => format!(
                        "`{}` is not met: the metric has no finite value for this loop \
                         (limit {} {})",
                        s.requirement,
                        sig(s.limit, 4),
                        s.unit()
                    ),
                }
            });
        }
        if let Some(hits) = doc
            .pointer("/infeasibility/search_bounds_hit")
            .and_then(|h| h.as_array())
        {
            for h in hits.iter().filter_map(|h| h.as_str()) {
                items.push(format!(
                    "the synthesis ended on the search bound {h} (recorded in the file)"
                ));
            }
        }
        if v.chk
            .iter()
            .any(|c| c.requirement == crate::spec::Requirement::Stable && !c.met)
        {
            items.push(
                "the loop is unstable: the frequency-domain figures describe no steady \
                 state and the step response diverges"
                    .into(),
            );
        }
        b.push(Block::List(items));
    }

    // Figures
    b.push(Block::Heading(2, "Figures".into()));
    let label = "this design";
    let traces = traces_of(
        &v,
        label,
        cat.as_ref()
            .filter(|_| !cat_same)
            .map(|c| (c, "catalog loop (Table 1)")),
    );
    let mut settling: Vec<Option<f64>> = traces
        .iter()
        .map(|t| {
            if t.comp.is_some() {
                v.m.outputs().step.settling_time_s
            } else if std::ptr::eq(t.rs, &v.rs) {
                v.m.loop_channels.step.settling_time_s
            } else {
                cat.as_ref()
                    .and_then(|c| c.m.loop_channels.step.settling_time_s)
            }
        })
        .collect();
    if !v.m.stable {
        settling.push(None);
    }
    let figs = figures(&traces, &[(0, &v.m.loop_at_a_time)], Some(&req), &settling)?;
    let beside = if traces.len() > 1 + usize::from(design.compensator.is_some()) {
        " beside the catalog loop of the same gyro"
    } else {
        ""
    };
    let captions = [
        format!(
            "Bode plot of the main channel w_x,meas/w_x (solid) and the cross channel \
             w_y,meas/w_x (dashed){beside}{}.",
            if design.compensator.is_some() {
                "; compensated outputs and the loop alone"
            } else {
                ""
            }
        ),
        "Nyquist plot of the loop-at-a-time loop L_x = Q (Q + H s)/(A² s⁴ + H s (Q + H s)) in \
         a log-polar view (radius 1 + dB/40: the unit circle is 0 dB, the origin -40 dB; the \
         phase is true, so -1 stays at -1), with every gain crossover (circle) and phase \
         crossover (square) numbered and listed with its margin."
            .into(),
        format!(
            "Cross-channel error |w_y,meas/w_x| in % of the input rate, 0.5 to 100 Hz, with the \
             requirement in red{beside}."
        ),
        format!(
            "Main-channel response to a unit step of w_x (exact-discretization simulation of \
             eq. 1), with the ±2 % settling band{beside}."
        ),
    ];
    b.extend(figure_blocks(&figs, &captions));

    // Channels
    b.push(Block::Heading(2, "Channels".into()));
    let mut head = vec!["input: rate on x".to_string()];
    let mut cols: Vec<Vec<String>> = Vec::new();
    match &v.comp {
        Some(c) => {
            head.push("compensated outputs".into());
            cols.push(channel_cells(&v, Some(c), v.m.outputs()));
            head.push("loop alone".into());
            cols.push(channel_cells(&v, None, &v.m.loop_channels));
        }
        None => {
            head.push("this design".into());
            cols.push(channel_cells(&v, None, &v.m.loop_channels));
        }
    }
    if let Some(c) = &cat {
        head.push("catalog loop".into());
        cols.push(channel_cells(c, None, &c.m.loop_channels));
    }
    let labels = channel_labels(&req);
    let rows: Vec<Vec<String>> = labels
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let mut r = vec![l.clone()];
            for c in &cols {
                r.push(c.get(i).cloned().unwrap_or_default());
            }
            r
        })
        .collect();
    let n = head.len();
    b.push(Block::Table {
        head,
        right: (0..n).map(|i| i > 0).collect(),
        rows,
    });
    b.push(Block::Para(format!(
        "The model is linear: percentages do not depend on the input amplitude. Search \
         range of the verifier {} to {} Hz.",
        sig(v.m.freq_range_hz[0], 3),
        sig(v.m.freq_range_hz[1], 4)
    )));

    // Stability and margins
    b.push(Block::Heading(2, "Closed-loop poles".into()));
    let max_re =
        v.m.poles
            .iter()
            .map(|p| p.re)
            .fold(f64::NEG_INFINITY, f64::max);
    let least =
        v.m.poles
            .iter()
            .min_by(|a, b| a.damping.total_cmp(&b.damping));
    b.push(Block::Para(format!(
        "Roots of the characteristic polynomial A²s⁴D_Q² + (H s D_Q + N_Q)²: {} ({} poles, \
         max Re p = {} 1/s{}).",
        if v.m.stable {
            "**stable**, all in the open left half-plane"
        } else {
            "**UNSTABLE**"
        },
        v.m.poles.len(),
        sig(max_re, 5),
        least
            .map(|p| format!(
                "; least damped ζ = {} at {} Hz",
                fixed(p.damping, 4),
                sig(p.freq_hz, 5)
            ))
            .unwrap_or_default()
    )));
    b.push(poles_table(&v.m));
    b.push(Block::Heading(2, "Stability margins".into()));
    b.push(Block::Para(
        "Loop-at-a-time (classical; what a bench measures by breaking one channel while the \
         other stays closed), L_x(s) = Q (Q + H s)/(A² s⁴ + H s (Q + H s)), ω > 0. Every \
         crossing counts; the margin is the minimum."
            .into(),
    ));
    b.push(crossings_table(&v.m.loop_at_a_time));
    let mg = |m: &Margins| {
        format!(
            "gain {} dB, phase {} deg",
            value_or_none(m.gain_margin_db),
            value_or_none(m.phase_margin_deg)
        )
    };
    let mut items = vec![
        format!("loop-at-a-time: {}", mg(&v.m.loop_at_a_time)),
        format!(
            "simultaneous (the same gain/phase change in both channels; complex loop \
             L = Q/(s (H + j A s)) over both frequency halves): {}",
            mg(&v.m.simultaneous)
        ),
    ];
    if let Some(c) = &cat {
        items.push(format!(
            "catalog loop: loop-at-a-time {}; simultaneous {}",
            mg(&c.m.loop_at_a_time),
            mg(&c.m.simultaneous)
        ));
    }
    b.push(Block::List(items));

    b.extend(robust_blocks(doc));
    b.extend(bench_blocks(&v, opts));
    b.extend(search_blocks(doc));

    let d = Doc {
        title: format!("Design report: {}", design.name),
        blocks: b,
    };
    let mut files = vec![
        ("report.md".to_string(), d.markdown()),
        ("report.html".to_string(), d.html()),
    ];
    files.extend(figs);
    Ok(ReportFiles { files, met })
}

// ---------------------------------------------------------------------------------------
// Comparison of two designs (`dtg-synth compare A.yaml B.yaml`)
// ---------------------------------------------------------------------------------------

/// Two designs side by side: the metrics table (also for the terminal), and with the
/// figures overlaid, `compare.md`, `compare.html` and the SVGs.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// Header and rows of the metrics table.
    pub head: Vec<String>,
    pub rows: Vec<Vec<String>>,
    /// compare.md, compare.html and the figures.
    pub files: Vec<(String, String)>,
}

impl Comparison {
    /// The metrics table as aligned plain text.
    pub fn text(&self) -> String {
        let mut w: Vec<usize> = self.head.iter().map(|h| h.chars().count()).collect();
        for r in &self.rows {
            for (i, c) in r.iter().enumerate() {
                w[i] = w[i].max(c.chars().count());
            }
        }
        let line = |cells: &[String]| {
            let parts: Vec<String> = cells
                .iter()
                .enumerate()
                .map(|(i, c)| {
                    let pad = " ".repeat(w[i].saturating_sub(c.chars().count()));
                    if i == 0 {
                        format!("{c}{pad}")
                    } else {
                        format!("{pad}{c}")
                    }
                })
                .collect();
            parts.join("  ").trim_end().to_string() + "\n"
        };
        let mut o = line(&self.head);
        for r in &self.rows {
            o += &line(r);
        }
        o
    }
}

/// Compare two design files (parsed; `names` as shown, e.g. the paths given).
pub fn compare(a: &DesignFile, b: &DesignFile, names: [&str; 2]) -> Result<Comparison, String> {
    let va = verified(
        &a.gyro,
        a.lp,
        a.compensator.as_ref(),
        &requirements_or_default(a),
    );
    let vb = verified(
        &b.gyro,
        b.lp,
        b.compensator.as_ref(),
        &requirements_or_default(b),
    );
    let vs = [&va, &vb];
    let mut freqs = vec![DEFAULT_CROSS_ERROR_AT_HZ];
    for v in vs {
        let f = v.req.cross_error_at_hz;
        if !freqs.contains(&f) {
            freqs.push(f);
        }
    }
    let head = vec![
        "metric".to_string(),
        format!("A: {}", a.name),
        format!("B: {}", b.name),
    ];
    let mut rows: Vec<Vec<String>> = Vec::new();
    let mut row = |label: &str, f: &dyn Fn(&Verified) -> String| {
        rows.push(vec![label.to_string(), f(&va), f(&vb)]);
    };
    row("file", &|v| {
        if std::ptr::eq(v, &va) {
            names[0].to_string()
        } else {
            names[1].to_string()
        }
    });
    row("gyro", &|v| v.rs.gyro.name.clone());
    row("K, N·m/rad", &|v| sig(v.rs.lp.k, 5));
    row("T1, s", &|v| sig(v.rs.lp.t1, 5));
    row("T2, s", &|v| sig(v.rs.lp.t2, 5));
    row("amplifier gain, A/V", &|v| {
        sig(v.rs.gyro.implied_amplifier_gain(v.rs.lp.k), 5)
    });
    row("compensator", &|v| {
        v.comp
            .as_ref()
            .map(|c| format!("order {}", c.den.len().saturating_sub(1)))
            .unwrap_or_else(|| "none".into())
    });
    row("stable", &|v| if v.m.stable { "yes" } else { "NO" }.into());
    row("max Re of the poles, 1/s", &|v| {
        sig(
            v.m.poles
                .iter()
                .map(|p| p.re)
                .fold(f64::NEG_INFINITY, f64::max),
            4,
        )
    });
    row("least damping of the poles", &|v| {
        v.m.poles
            .iter()
            .map(|p| p.damping)
            .min_by(f64::total_cmp)
            .map(|d| fixed(d, 4))
            .unwrap_or_else(|| "-".into())
    });
    row("bandwidth, Hz", &|v| {
        let (_, above) = checks::bandwidth_value(&v.rs, v.comp.as_ref(), &v.m);
        bw_text(v.m.outputs().bandwidth_hz, above, v.m.freq_range_hz[1])
    });
    row("peak of main, dB", &|v| fixed(v.m.outputs().peak_db, 3));
    row("gain margin (loop-at-a-time), dB", &|v| {
        value_or_none(v.m.loop_at_a_time.gain_margin_db)
    });
    row("phase margin (loop-at-a-time), deg", &|v| {
        value_or_none(v.m.loop_at_a_time.phase_margin_deg)
    });
    row("gain margin (simultaneous), dB", &|v| {
        value_or_none(v.m.simultaneous.gain_margin_db)
    });
    row("phase margin (simultaneous), deg", &|v| {
        value_or_none(v.m.simultaneous.phase_margin_deg)
    });
    for &f in &freqs {
        row(&format!("cross error at {} Hz, %", hz_key(f)), &|v| {
            sig(checks::cross_error_at(&v.rs, v.comp.as_ref(), &v.m, f), 4)
        });
    }
    let bands: Vec<[f64; 2]> = vs
        .iter()
        .filter_map(|v| v.req.cross_error_band_hz)
        .collect();
    for band in bands {
        row(
            &format!(
                "worst cross error {}-{} Hz, %",
                sig(band[0], 3),
                sig(band[1], 3)
            ),
            &|v| {
                sig(
                    verify::worst_cross_error_pct(&v.rs, v.comp.as_ref(), band).1,
                    4,
                )
            },
        );
    }
    row("step overshoot, %", &|v| {
        fixed(v.m.outputs().step.overshoot_pct, 2)
    });
    row("step settling (2 %), s", &|v| {
        opt_sig(v.m.outputs().step.settling_time_s, 4, "not settled")
    });
    row("own requirements", &|v| {
        if checks::all_met(&v.chk) {
            format!("met ({} checks)", v.chk.len())
        } else {
            let f: Vec<&str> = v
                .chk
                .iter()
                .filter(|c| !c.met)
                .map(|c| c.requirement.as_str())
                .collect();
            format!("NOT MET: {}", f.join(", "))
        }
    });

    // Requirements of each design, checked on both.
    let mut blocks = vec![Block::Para(format!(
        "Generated by dtg-synth {} from A = `{}` and B = `{}` (each re-verified from its \
         design file; channel figures are of the compensated outputs where a design has a \
         compensator). Margins are loop-at-a-time unless marked simultaneous.",
        env!("CARGO_PKG_VERSION"),
        names[0],
        names[1]
    ))];
    blocks.push(Block::Heading(2, "Metrics".into()));
    blocks.push(Block::Table {
        head: head.clone(),
        right: vec![false, true, true],
        rows: rows.clone(),
    });
    for (who, d, v) in [("A", a, &va), ("B", b, &vb)] {
        if d.requirements.is_none() {
            continue;
        }
        let other = if who == "A" { &vb } else { &va };
        let ochk = checks::check(&v.req, &other.rs, other.comp.as_ref(), &other.m);
        blocks.push(Block::Heading(
            2,
            format!("Requirements of {who} ({}), checked on both", d.name),
        ));
        let rows: Vec<Vec<String>> = v
            .chk
            .iter()
            .map(|c| {
                let o = ochk.iter().find(|x| x.requirement == c.requirement);
                let cell = |x: Option<&Check>| match x {
                    Some(x) => format!(
                        "{} ({})",
                        value_or_none(x.value),
                        if x.met { "pass" } else { "**FAIL**" }
                    ),
                    None => "-".into(),
                };
                let (ca, cb) = if who == "A" {
                    (cell(Some(c)), cell(o))
                } else {
                    (cell(o), cell(Some(c)))
                };
                vec![
                    format!("`{}` [{}]", c.requirement, c.unit()),
                    format!("{} {}", kind_sign(c), sig(c.limit, 4)),
                    ca,
                    cb,
                ]
            })
            .collect();
        blocks.push(Block::Table {
            head: vec![
                "requirement".into(),
                "limit".into(),
                format!("A: {}", a.name),
                format!("B: {}", b.name),
            ],
            right: vec![false, true, true, true],
            rows,
        });
    }
    // Figures
    let la = format!("A: {}", a.name);
    let lb = format!("B: {}", b.name);
    let traces = vec![
        crate::report::figures::Trace {
            label: la,
            rs: &va.rs,
            comp: va.comp.as_ref(),
        },
        crate::report::figures::Trace {
            label: lb,
            rs: &vb.rs,
            comp: vb.comp.as_ref(),
        },
    ];
    let settling = [
        va.m.outputs().step.settling_time_s,
        vb.m.outputs().step.settling_time_s,
    ];
    let req = a.requirements.as_ref().or(b.requirements.as_ref());
    let figs = figures(
        &traces,
        &[(0, &va.m.loop_at_a_time), (1, &vb.m.loop_at_a_time)],
        req,
        &settling,
    )?;
    blocks.push(Block::Heading(2, "Figures".into()));
    let which = if a.requirements.is_some() { "A" } else { "B" };
    let captions = [
        "Bode plot of the main channel (solid) and the cross channel (dashed), A and B \
         overlaid."
            .to_string(),
        "Nyquist plot of the loop-at-a-time loop L_x in the log-polar view (radius \
         1 + dB/40, true phase), every crossing of A and B numbered and listed."
            .to_string(),
        format!(
            "Cross-channel error in % of the input rate, 0.5 to 100 Hz{}.",
            if req.is_some() {
                format!("; requirement of {which} in red")
            } else {
                String::new()
            }
        ),
        "Main-channel unit-step response, A and B, with the ±2 % band.".to_string(),
    ];
    blocks.extend(figure_blocks(&figs, &captions));
    let d = Doc {
        title: format!("Comparison: {} vs {}", a.name, b.name),
        blocks,
    };
    let mut files = vec![
        ("compare.md".to_string(), d.markdown()),
        ("compare.html".to_string(), d.html()),
    ];
    files.extend(figs);
    Ok(Comparison { head, rows, files })
}

// ---------------------------------------------------------------------------------------
// Bench suspension calculator (`dtg-synth bench`)
// ---------------------------------------------------------------------------------------

/// `dtg-synth bench`: the suspension of the rotary-vibration bench (eq. 7 and the linear
/// stiffnesses, [`crate::model::testbench::suspension`]) for `p`, beside the paper's stated
/// figures; text, or JSON when `json`.
pub fn bench_text(p: &crate::model::testbench::SuspensionInputs, json: bool) -> String {
    use crate::model::testbench as tb;
    let r = tb::suspension(p);
    let cmp = tb::compare_with_paper(p, &r);
    let is_paper = *p == tb::paper_example();
    let k = r.angular_stiffness_n_m_per_rad;
    let j2 = tb::inertia_for_frequency(k, 2.0);
    let j20 = tb::inertia_for_frequency(k, 20.0);
    if json {
        let v = json!({
            "inputs": serde_json::to_value(p).unwrap_or(Value::Null),
            "inputs_are_the_papers": is_paper,
            "results": {
                "section_inertia_in_plane_m4": num(r.section_inertia_in_plane_m4),
                "section_inertia_out_of_plane_m4": num(r.section_inertia_out_of_plane_m4),
                "strip_angular_stiffness_n_m_per_rad": num(r.strip_angular_stiffness_n_m_per_rad),
                "angular_stiffness_n_m_per_rad": num(k),
                "strip_axial_stiffness_n_per_m": num(r.strip_axial_stiffness_n_per_m),
                "radial_stiffness_n_per_m": num(r.radial_stiffness_n_per_m),
                "vertical_stiffness_n_per_m": num(r.vertical_stiffness_n_per_m),
                "vertical_stiffness_shear_corrected_n_per_m": num(r.vertical_stiffness_shear_corrected_n_per_m),
                "angular_natural_hz": opt(r.angular_natural_hz),
                "radial_natural_hz": num(r.radial_natural_hz),
                "vertical_natural_hz": num(r.vertical_natural_hz),
                "vertical_natural_shear_corrected_hz": num(r.vertical_natural_shear_corrected_hz),
                "platform_inertia_for_2_hz_kg_m2": num(j2),
                "platform_inertia_for_20_hz_kg_m2": num(j20),
            },
            "paper_stated": serde_json::to_value(tb::paper_stated()).unwrap_or(Value::Null),
            "comparison": cmp.iter().map(|c| json!({
                "quantity": c.quantity, "unit": c.unit, "computed": num(c.computed),
                "paper": num(c.paper), "ratio": num(c.ratio), "note": c.note,
            })).collect::<Vec<_>>(),
        });
        let mut s = serde_json::to_string_pretty(&v).unwrap_or_else(|_| "null".into());
        s.push('\n');
        return s;
    }
    let mut o = String::new();
    let _ = writeln!(
        o,
        "rotary-vibration bench suspension (paper, eq. 7 and Fig. 6-7): {} strips clamped \
         between the base and the platform rim{}",
        p.strips,
        if is_paper {
            "; the paper's inputs"
        } else {
            "; inputs differ from the paper's example"
        }
    );
    let _ = writeln!(o, "inputs:");
    let inputs = [
        ("Young's modulus E", sci(p.youngs_modulus_pa, 4), "Pa"),
        ("Poisson's ratio", sig(p.poisson_ratio, 3), ""),
        ("strip length L", sig(p.strip_length_m * 1e3, 4), "mm"),
        ("strip width b", sig(p.strip_width_m * 1e3, 4), "mm"),
        ("strip thickness h", sig(p.strip_thickness_m * 1e3, 4), "mm"),
        ("platform radius R", sig(p.platform_radius_m * 1e3, 4), "mm"),
        (
            "platform mass (with gyro)",
            sig(p.platform_mass_kg, 4),
            "kg",
        ),
        (
            "platform inertia J_p",
            p.platform_inertia_kg_m2
                .map(|j| sci(j, 4))
                .unwrap_or_else(|| "not given".into()),
            if p.platform_inertia_kg_m2.is_some() {
                "kg·m²"
            } else {
                ""
            },
        ),
    ];
    for (l, v, u) in inputs {
        let _ = writeln!(o, "  {l:<28} {v:>12} {u}");
    }
    let _ = writeln!(o, "results:");
    let res = [
        ("J_z = b·h³/12", sci(r.section_inertia_in_plane_m4, 4), "m⁴"),
        ("angular stiffness k (eq. 7)", sig(k, 4), "N·m/rad"),
        (
            "radial stiffness",
            sci(r.radial_stiffness_n_per_m, 4),
            "N/m",
        ),
        (
            "vertical stiffness",
            sci(r.vertical_stiffness_n_per_m, 4),
            "N/m (Euler-Bernoulli)",
        ),
        (
            "  with shear (Timoshenko)",
            sci(r.vertical_stiffness_shear_corrected_n_per_m, 4),
            "N/m",
        ),
        (
            "radial natural frequency",
            sig(r.radial_natural_hz, 5),
            "Hz",
        ),
        (
            "vertical natural frequency",
            sig(r.vertical_natural_hz, 5),
            "Hz (Euler-Bernoulli)",
        ),
        (
            "  with shear (Timoshenko)",
            sig(r.vertical_natural_shear_corrected_hz, 5),
            "Hz",
        ),
        (
            "angular natural frequency",
            r.angular_natural_hz
                .map(|f| sig(f, 5))
                .unwrap_or_else(|| "-".into()),
            if r.angular_natural_hz.is_some() {
                "Hz"
            } else {
                "(give --platform-inertia-kg-m2)"
            },
        ),
        ("J_p for 2 Hz", sci(j2, 4), "kg·m²"),
        (
            "J_p for 20 Hz",
            sci(j20, 4),
            "kg·m² (the paper tunes 2-20 Hz with rings)",
        ),
    ];
    for (l, v, u) in res {
        let _ = writeln!(o, "  {l:<28} {v:>12} {u}");
    }
    let _ = writeln!(
        o,
        "comparison with the paper's stated figures (computed / paper):"
    );
    for c in &cmp {
        let _ = writeln!(
            o,
            "  {:<28} {:>12} {:>12} {:<8} ratio {}",
            c.quantity,
            sig(c.computed, 4),
            sig(c.paper, 4),
            c.unit,
            fixed(c.ratio, 3)
        );
        let _ = writeln!(o, "      {}", c.note);
    }
    o
}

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
