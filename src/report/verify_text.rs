//! The terminal report of `dtg-synth verify`: loop, poles, margins, channels, checks.

use super::cells::{bw_text, opt_sig};
use super::verify_json::{cross_list, report_freqs};
use crate::model::{Gyro, RateSensor};
use crate::spec::DesignFile;
use crate::util::fmt::{fixed, hz_key, sci, sig};
use crate::verify::checks::{self, Check};
use crate::verify::{Margins, Metrics};
use std::f64::consts::PI;
use std::fmt::Write as _;

/// A polynomial's coefficients (descending powers of s) as "a·s^2 + b·s + c".
pub(super) fn poly_text(c: &[f64]) -> String {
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

/// One table of crossings, (frequency, margin, what it is) each, the minimum (at `min_f`)
/// marked.
fn crossings_rows(
    out: &mut String,
    [title, freq_hdr, margin_hdr]: [&str; 3],
    rows: &[(f64, f64, &str)],
    min_f: Option<f64>,
) {
    let _ = writeln!(out, "  {title}: {}", rows.len());
    if rows.is_empty() {
        return;
    }
    let _ = writeln!(out, "    {:>18}  {:>18}", freq_hdr, margin_hdr);
    for &(f, margin, what) in rows {
        let mark = if Some(f) == min_f { "  <- minimum" } else { "" };
        let what = if what.is_empty() {
            String::new()
        } else {
            format!("  ({what})")
        };
        let _ = writeln!(
            out,
            "    {:>18}  {:>18}{mark}{what}",
            sig(f, 5),
            fixed(margin, 2),
        );
    }
}

/// The crossings of `mg` and its margins. Phase margins unsigned (the distance of arg L
/// to -180°, [`super::crossing::pm_unsigned_deg`]); with `gyro` (the loop-at-a-time loop)
/// the gain crossings the nutation resonance adds are named.
fn margins_text(out: &mut String, mg: &Margins, neg_freqs: bool, gyro: Option<&Gyro>) {
    let freq_hdr = if neg_freqs {
        "freq (Hz, signed)"
    } else {
        "freq (Hz)"
    };
    let first_hz = mg
        .gain_crossings
        .iter()
        .map(|c| c.freq_hz)
        .fold(f64::INFINITY, f64::min);
    let gains: Vec<(f64, f64, &str)> = mg
        .gain_crossings
        .iter()
        .map(|c| {
            let what = gyro
                .filter(|g| super::crossing::is_nutation_recrossing(g, c.freq_hz, first_hz))
                .map_or("", |_| "nutation re-crossing");
            (
                c.freq_hz,
                super::crossing::pm_unsigned_deg(c.phase_margin_deg),
                what,
            )
        })
        .collect();
    crossings_rows(
        out,
        ["gain crossovers (|L| = 1)", freq_hdr, "phase margin (deg)"],
        &gains,
        mg.phase_margin_hz,
    );
    let phases: Vec<(f64, f64, &str)> = mg
        .phase_crossings
        .iter()
        .map(|c| (c.freq_hz, c.gain_margin_db, ""))
        .collect();
    crossings_rows(
        out,
        [
            "phase crossovers (arg L = 180 deg)",
            freq_hdr,
            "gain margin (dB)",
        ],
        &phases,
        mg.gain_margin_hz,
    );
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

/// Human-readable verification report.
pub fn verify_text(design: &DesignFile, m: &Metrics, checks: &[Check]) -> String {
    let mut o = String::new();
    loop_text(&mut o, design);
    poles_text(&mut o, m);
    margins_sections_text(&mut o, &design.gyro, m);
    channels_text(&mut o, design, m);
    super::electronics::electronics_text(&mut o, design, m);
    requirements_text(&mut o, checks);
    o
}

/// The design's gyro, loop and compensator.
fn loop_text(o: &mut String, design: &DesignFile) {
    let comp = design.compensator.as_ref();
    let g = &design.gyro;
    let c = &design.controller;
    let _ = writeln!(o, "design: {}", design.name);
    let _ = writeln!(
        o,
        "gyro: {}  A = {} N·m·s², H = {} N·m·s, nutation H/(2πA) = {} Hz{}",
        g.name,
        sci(g.a, 4),
        sci(g.h, 4),
        sig(g.nutation_rad_s() / (2.0 * PI), 5),
        g.rate_range_dps
            .map(|r| format!(", range ±{} °/s", sig(r, 4)))
            .unwrap_or_default()
    );
    let _ = match c {
        // C(z) itself: no Q(s) of its own (the analog figures are of its Tustin equivalent).
        crate::model::Controller::Discrete(_) => writeln!(
            o,
            "controller: {} {}",
            c.structure().name(),
            super::controller_params_text(c, g)
        ),
        _ => writeln!(
            o,
            "controller: {} Q(s) = {}, {}",
            c.structure().name(),
            c.structure().formula(),
            super::controller_params_text(c, g)
        ),
    };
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
}

/// The closed-loop poles and the stability verdict.
fn poles_text(o: &mut String, m: &Metrics) {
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
}

/// Loop-at-a-time and simultaneous margins, every crossing.
fn margins_sections_text(o: &mut String, gyro: &Gyro, m: &Metrics) {
    let _ = writeln!(
        o,
        "margins, loop-at-a-time (classical, one channel broken, the other closed; what a \
         bench measures):"
    );
    let _ = writeln!(
        o,
        "  L_x(s) = Q (Q + H s)/(A² s⁴ + H s (Q + H s)), omega > 0; every crossing listed, \
         the margin is the minimum; phase margins are the distance of arg L to -180 deg"
    );
    margins_text(o, &m.loop_at_a_time, false, Some(gyro));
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
    margins_text(o, &m.simultaneous, true, None);
    let _ = writeln!(o);
    let _ = writeln!(
        o,
        "robustness of the 2×2 loop (both channels perturbed at once; S = (I + L)^-1, \
         T = L (I + L)^-1, sigma_max over both frequency halves):"
    );
    for (label, value) in super::cells::robustness_rows(m) {
        let _ = writeln!(o, "  {label:<50} {value:>10}");
    }
    let _ = writeln!(o);
}

/// The channel figures of the outputs (and of the loop alone with a compensator).
fn channels_text(o: &mut String, design: &DesignFile, m: &Metrics) {
    let rs = RateSensor::new(design.gyro.clone(), design.controller.clone());
    let comp = design.compensator.as_ref();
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
        "step settling time (0.1 %), s".into(),
        opt_sig(outs.step.settling_time_0p1_pct_s, 4, "not settled"),
        opt_sig(lc.step.settling_time_0p1_pct_s, 4, "not settled"),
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
}

/// The checks and the status line.
fn requirements_text(o: &mut String, checks: &[Check]) {
    let _ = writeln!(o, "requirements:");
    // The key column fits the longest key checked (at least 18 wide).
    let w = checks
        .iter()
        .map(|c| c.requirement.key().len())
        .fold(18, usize::max);
    let _ = writeln!(
        o,
        "  {:<w$} {:>4} {:>12} {:>12} {:<5} {:<6} note",
        "requirement", "kind", "limit", "value", "unit", "result"
    );
    for c in checks {
        let value = match c.value {
            Some(v) => sig(v, 5),
            None => "inf/none".into(),
        };
        let _ = writeln!(
            o,
            "  {:<w$} {:>4} {:>12} {:>12} {:<5} {:<6} {}",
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
}
