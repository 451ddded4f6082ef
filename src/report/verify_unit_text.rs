//! The report of `dtg-synth verify DESIGN --unit UNIT`: the design verified on one unit
//! with the real 2×2 model ([`crate::verify::unit`]), as terminal text or JSON.

use crate::model::unit::{Axis, UnitLoop};
use crate::spec::DesignFile;
use crate::util::fmt::{sci, sig};
use crate::util::quote::terminal;
use crate::verify::unit::checks::{Scope, UnitChecks};
use crate::verify::unit::UnitMetrics;
use crate::verify::Margins;
use std::fmt::Write as _;

/// The JSON report: design, files, the 2×2 metrics and the checks. `files`: the design
/// file's and the unit file's names.
pub fn verify_unit_json(
    d: &DesignFile,
    ul: &UnitLoop,
    m: &UnitMetrics,
    chk: &UnitChecks,
    files: &(String, String),
) -> serde_json::Value {
    serde_json::json!({
        "design": d.name, "design_file": files.0, "unit_file": files.1,
        "model": "2x2", "loop_gains_n_m_per_rad": ul.unit.loop_gains(),
        "metrics": m, "checks": chk.checks,
        "met": chk.all_met(),
    })
}

/// Where the compensator verified with the unit comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CompFrom {
    /// The design file's compensator.
    Design,
    /// The unit file's own, unit-specific compensator.
    UnitFile,
}

fn opt(x: Option<f64>, n: usize) -> String {
    x.map(|v| sig(v, n)).unwrap_or_else(|| "none".into())
}

fn freqs(v: &[f64]) -> String {
    v.iter().map(|f| sig(*f, 5)).collect::<Vec<_>>().join(", ")
}

fn margins_line(o: &mut String, ch: Axis, mg: &Margins) {
    let g: Vec<f64> = mg.gain_crossings.iter().map(|c| c.freq_hz).collect();
    let p: Vec<f64> = mg.phase_crossings.iter().map(|c| c.freq_hz).collect();
    let _ = writeln!(
        o,
        "  channel {}: gain margin {} dB at {} Hz, phase margin {} deg at {} Hz \
         (gain crossovers [{}] Hz, phase crossovers [{}] Hz)",
        ch.name(),
        opt(mg.gain_margin_db, 5),
        opt(mg.gain_margin_hz, 5),
        opt(mg.phase_margin_deg, 5),
        opt(mg.phase_margin_hz, 5),
        freqs(&g),
        freqs(&p)
    );
}

/// The terminal report: unit, loop, poles, margins per channel, 2×2 robustness, outputs per
/// axis, checks. `files`: the design file's and the unit file's names.
pub fn verify_unit_text(
    d: &DesignFile,
    ul: &UnitLoop,
    from: CompFrom,
    m: &UnitMetrics,
    chk: &UnitChecks,
    files: &(String, String),
) -> String {
    let mut o = String::new();
    let u = &ul.unit;
    let k = u.loop_gains();
    let _ = writeln!(o, "design: {} ({})", terminal(&d.name), terminal(&files.0));
    let _ = writeln!(
        o,
        "unit: {} ({}), real 2×2 model",
        terminal(&u.name),
        terminal(&files.1)
    );
    let _ = writeln!(
        o,
        "  A = {} N·m·s², H = {} N·m·s, K_x = {} N·m/rad, K_y = {} N·m/rad \
         (K_y/K_x − 1 = {} %), {}",
        sci(u.a, 4),
        sci(u.h, 4),
        sig(k[0], 5),
        sig(k[1], 5),
        sig(100.0 * (k[1] / k[0] - 1.0), 3),
        ul.shape
            .named_params()
            .into_iter()
            .skip(1)
            .map(|(p, x)| format!("{} = {} {}", p.name, sci(x, 4), p.unit))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let _ = writeln!(
        o,
        "  compensator: {}",
        match (&ul.compensator, from) {
            (None, _) => "none",
            (Some(_), CompFrom::Design) => "the design's (x_c = x + C·y, y_c = y − C·x)",
            (Some(_), CompFrom::UnitFile) => {
                "the unit file's, unit-specific (x_c = x + C·y, y_c = y − C·x)"
            }
        }
    );
    let r = &m.robustness;
    let max_re = m
        .poles
        .iter()
        .map(|p| p.re)
        .fold(f64::NEG_INFINITY, f64::max);
    let _ = writeln!(
        o,
        "\nclosed-loop poles (eigenvalues of the 10-state F): {}, {} (max Re p = {} 1/s); \
         least damping {}, decay rate {} 1/s",
        m.poles.len(),
        if m.stable { "stable" } else { "UNSTABLE" },
        sig(max_re, 5),
        sig(r.min_damping, 4),
        sig(r.min_decay_rate_per_s, 5)
    );
    for p in &m.poles {
        let _ = writeln!(
            o,
            "  {} {} {} j rad/s   {} Hz, damping {}",
            sig(p.re, 6),
            if p.im < 0.0 { "-" } else { "+" },
            sig(p.im.abs(), 6),
            sig(p.freq_hz, 5),
            sig(p.damping, 4)
        );
    }
    let _ = writeln!(
        o,
        "\nloop-at-a-time margins (one channel broken at its torquer, the other closed):"
    );
    for ch in [Axis::X, Axis::Y] {
        margins_line(&mut o, ch, &m.loop_at_a_time[ch.index()]);
    }
    let sm = &m.simultaneous;
    let _ = writeln!(
        o,
        "simultaneous margins (the same change in both channels, eigenloci of L(jω)): gain \
         margin {} dB at {} Hz, phase margin {} deg at {} Hz",
        opt(sm.gain_margin_db, 5),
        opt(sm.gain_margin_hz, 5),
        opt(sm.phase_margin_deg, 5),
        opt(sm.phase_margin_hz, 5)
    );
    let _ = writeln!(
        o,
        "\n2×2 loop: sigma_max(S) peak {} dB at {} Hz, sigma_max(T) peak {} dB at {} Hz; \
         balanced disk margin alpha = {} ({} dB, {} deg) at {} Hz",
        sig(r.sensitivity.peak_db, 5),
        sig(r.sensitivity.freq_hz, 5),
        sig(r.complementary.peak_db, 5),
        sig(r.complementary.freq_hz, 5),
        sig(r.disk.alpha, 5),
        opt(r.disk.gain_margin_db, 5),
        sig(r.disk.phase_margin_deg, 5),
        sig(r.disk.freq_hz, 5)
    );
    outputs_text(&mut o, m);
    checks_text(&mut o, chk);
    o
}

/// Per input axis: bandwidth, peak, cross errors and the main output's unit step.
fn outputs_text(o: &mut String, m: &UnitMetrics) {
    let which = if m.compensated.is_some() {
        "compensated outputs"
    } else {
        "loop outputs"
    };
    let _ = writeln!(o, "\noutputs per input axis ({which}):");
    for am in m.outputs() {
        let cross: Vec<String> = am
            .cross_error_pct
            .iter()
            .map(|(f, v)| format!("{} % at {} Hz", sig(*v, 5), sig(*f, 5)))
            .collect();
        let _ = writeln!(
            o,
            "  rate about {}: bandwidth {} Hz, peak {} dB at {} Hz, cross error {}",
            am.axis.name(),
            opt(am.bandwidth_hz, 5),
            sig(am.peak_db, 4),
            sig(am.peak_hz, 4),
            cross.join(", ")
        );
        let st = &am.step;
        let _ = writeln!(
            o,
            "    unit step: overshoot {} % at {} s, settling (2 %) {} s, final value {}",
            sig(st.overshoot_pct, 5),
            sig(st.peak_time_s, 5),
            opt(st.settling_time_s, 5),
            sig(st.final_value, 6)
        );
    }
}

fn checks_text(o: &mut String, chk: &UnitChecks) {
    let _ = writeln!(o, "\nrequirements on this unit:");
    for c in &chk.checks {
        let scope = match c.scope {
            Scope::Loop => "2×2 loop".to_string(),
            Scope::Channel(a) => format!("channel {}", a.name()),
            Scope::Axis(a) => format!("rate about {}", a.name()),
        };
        let ch = &c.check;
        let rel = match ch.kind() {
            crate::spec::Kind::Min => ">=",
            crate::spec::Kind::Max => "<=",
        };
        let _ = writeln!(
            o,
            "  {:<9} {:<22} {:<14} {} {} (required {} {} {}); {}",
            if ch.met { "[met]" } else { "[NOT MET]" },
            ch.requirement.as_str(),
            scope,
            opt(ch.value, 5),
            ch.unit(),
            rel,
            sig(ch.limit, 5),
            ch.unit(),
            ch.note
        );
    }
    let _ = writeln!(
        o,
        "\nresult: {}",
        if chk.all_met() {
            "every requirement met on this unit"
        } else {
            "NOT MET on this unit"
        }
    );
}
