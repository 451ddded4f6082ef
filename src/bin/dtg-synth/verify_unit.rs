//! `dtg-synth verify DESIGN --unit UNIT [--json]`: the design verified on one unit with the
//! real 2×2 model (`verify::unit`): per-channel loop-at-a-time margins, per-axis outputs,
//! σ_max peaks and disk margin of the 2×2 loop, and the design's requirements on each.
//! UNIT is a true-unit file or the unit.yaml written by `calibrate` (see [`load_unit`]).
use crate::{guarded, input_error, EXIT_INPUT, EXIT_NOT_MET, EXIT_OK};
use dtg_synth::calibrate::{Identifiable, UNIT_BAND_HZ};
use dtg_synth::format::yaml;
use dtg_synth::model::unit::{Axis, Unit, UnitLoop};
use dtg_synth::model::Compensator;
use dtg_synth::spec::{DesignFile, InputError, Requirements, DEFAULT_CROSS_ERROR_AT_HZ};
use dtg_synth::util::fmt::{sci, sig, yaml_sci};
use dtg_synth::util::quote::terminal;
use dtg_synth::verify::unit::checks::{check_unit, Scope, UnitChecks};
use dtg_synth::verify::unit::{verify_unit, worst_cross_error_pct, Outputs, UnitMetrics};
use dtg_synth::verify::Margins;
use num_complex::Complex64;
use std::fmt::Write as _;
use std::path::Path;
use std::process::ExitCode;

pub(crate) fn run_verify_unit(file: &Path, unit_file: &Path, json: bool) -> ExitCode {
    let design = match yaml::read_design(file) {
        Ok(d) => d,
        Err(e) => return input_error(&e),
    };
    if let Err(e) = design.paper_loop() {
        eprintln!("error: {}: {e}", file.display());
        return ExitCode::from(EXIT_INPUT);
    }
    let (unit, comp, from) = match load_unit(unit_file, &design) {
        Ok(u) => u,
        Err(e) => return input_error(&e),
    };
    let req = design.requirements.clone().unwrap_or(Requirements {
        cross_error_at_hz: DEFAULT_CROSS_ERROR_AT_HZ,
        ..Requirements::default()
    });
    let files = (file.display().to_string(), unit_file.display().to_string());
    let d2 = design.clone();
    let result = guarded(&files.0.clone(), move || {
        let ul = UnitLoop::new(unit, &d2.controller, comp);
        let mut freqs = vec![DEFAULT_CROSS_ERROR_AT_HZ];
        if req.cross_error_at_hz != DEFAULT_CROSS_ERROR_AT_HZ {
            freqs.push(req.cross_error_at_hz);
        }
        let m = verify_unit(&ul, &freqs);
        let chk = check_unit(&req, &ul, &m);
        let text = if json {
            let v = serde_json::json!({
                "design": d2.name, "design_file": files.0, "unit_file": files.1,
                "model": "2x2", "loop_gains_n_m_per_rad": ul.unit.loop_gains(),
                "metrics": m, "checks": chk.checks,
                "met": chk.all_met(),
            });
            let mut s = serde_json::to_string_pretty(&v).expect("JSON without NaN");
            s.push('\n');
            s
        } else {
            text_report(&d2, &ul, from, &m, &chk, &files)
        };
        (text, chk.all_met())
    });
    match result {
        Ok((text, met)) => {
            out!("{text}");
            ExitCode::from(if met { EXIT_OK } else { EXIT_NOT_MET })
        }
        Err(e) => input_error(&e),
    }
}

/// The unit and the compensator to verify it with. A true-unit file (examples/unit_mg4.yaml):
/// that unit, the design's compensator. A `unit.yaml` written by `calibrate` (it has a
/// `fitted:` table): the fitted model's representative unit (H = 1: every unit with the
/// fitted A/H, K_x/H, K_y/H has the same poles, margins and rates) with the file's
/// unit-specific compensator, or the design's if the file has none.
fn load_unit(
    path: &Path,
    design: &DesignFile,
) -> Result<(Unit, Option<Compensator>, CompFrom), InputError> {
    let file = path.display().to_string();
    let (log_params, compensator) = match yaml::read_unit_file(path)? {
        yaml::UnitFile::True(u) => {
            let u = u.into_unit(design.gyro.implied_amplifier_gain(design.controller.gain()));
            return Ok((u, design.compensator.clone(), CompFrom::Design));
        }
        yaml::UnitFile::Fitted {
            log_params,
            compensator,
        } => (log_params, compensator),
    };
    let mut ul = Identifiable::from_log(&log_params).representative(&design.controller);
    ul.unit.name = format!("fitted model of {file}");
    let (comp, from) = match compensator {
        None => (design.compensator.clone(), CompFrom::Design),
        Some(c) => (c, CompFrom::UnitFile),
    };
    Ok((ul.unit, comp, from))
}

/// unit.yaml's `verified:` block (calibrate): the 2×2 verifier's figures on the fitted
/// model closed by the design's loop, with the unit compensator if any.
pub(crate) fn verified_yaml(ul: &UnitLoop) -> String {
    let m = verify_unit(ul, &[DEFAULT_CROSS_ERROR_AT_HZ]);
    let o = |x: Option<f64>| x.map(yaml_sci).unwrap_or_else(|| "null".into());
    let max_re = m
        .poles
        .iter()
        .map(|p| p.re)
        .fold(f64::NEG_INFINITY, f64::max);
    let mut s = String::from(
        "verified:   # 2×2 verifier (verify::unit) on the fitted model, design's T1, T2, with the \
         unit compensator above if any\n",
    );
    s += &format!(
        "  stable: {}\n  max_real_pole_per_s: {}\n",
        m.stable,
        yaml_sci(max_re)
    );
    s += "  loop_at_a_time:   # one channel broken at its torquer, the other closed\n";
    for ch in [Axis::X, Axis::Y] {
        let g = &m.loop_at_a_time[ch.index()];
        s += &format!(
            "    {}: {{gain_margin_db: {}, gain_margin_hz: {}, phase_margin_deg: {}, phase_margin_hz: {}}}\n",
            ch.name(),
            o(g.gain_margin_db),
            o(g.gain_margin_hz),
            o(g.phase_margin_deg),
            o(g.phase_margin_hz)
        );
    }
    let r = &m.robustness;
    s += &format!(
        "  disk_margin_deg: {}\n  sensitivity_peak_db: {}\n  complementary_peak_db: {}\n",
        yaml_sci(r.disk.phase_margin_deg),
        yaml_sci(r.sensitivity.peak_db),
        yaml_sci(r.complementary.peak_db)
    );
    let roots: Vec<Complex64> = m.poles.iter().map(|p| Complex64::new(p.re, p.im)).collect();
    let which = if ul.compensator.is_some() {
        Outputs::Compensated
    } else {
        Outputs::Loop
    };
    let w = [Axis::X, Axis::Y].map(|a| worst_cross_error_pct(ul, which, a, UNIT_BAND_HZ, &roots).1);
    s += &format!(
        "  worst_cross_error_pct: {{x: {}, y: {}}}   # {}-{} Hz, {} outputs\n",
        yaml_sci(w[0]),
        yaml_sci(w[1]),
        UNIT_BAND_HZ[0],
        UNIT_BAND_HZ[1],
        if ul.compensator.is_some() {
            "compensated"
        } else {
            "loop"
        }
    );
    s
}

/// Where the compensator verified with the unit comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum CompFrom {
    Design,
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
/// axis, checks.
fn text_report(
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
            dtg_synth::spec::Kind::Min => ">=",
            dtg_synth::spec::Kind::Max => "<=",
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
