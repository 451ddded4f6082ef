//! The report of a sampled loop's verification: the analog report's sections and JSON
//! keys on the sampled figures, with the sampling, the discrete controller and, for an
//! unstable loop, the modes that go.

use crate::spec::sampling::{Discretization, Sampling};
use crate::spec::DesignFile;
use crate::util::fmt::{num, sig};
use crate::verify::checks::Check;
use crate::verify::sampled::{SampledMetrics, ZPole};
use serde_json::{json, Value};
use std::fmt::Write as _;

/// "4000 Hz, 1 sample delay, tustin".
pub fn sampling_text(s: &Sampling) -> String {
    let d = s.delay_samples;
    let pw = s
        .discretization
        .prewarp_hz()
        .map(|f| format!(" at {} Hz", sig(f, 6)))
        .unwrap_or_default();
    format!(
        "{} Hz, {d} sample{} delay, {}{pw}",
        sig(s.rate_hz, 6),
        if d == 1 { "" } else { "s" },
        s.discretization.name()
    )
}

/// One unstable mode: its frequency, |z| and growth.
fn mode_text(p: &ZPole, rate_hz: f64) -> String {
    let growth_per_s = p.magnitude.ln() * rate_hz;
    let grows = if growth_per_s > 0.0 {
        format!(
            ", amplitude ×2 every {} ms",
            sig(1e3 * 2f64.ln() / growth_per_s, 3)
        )
    } else {
        " (on the unit circle)".to_string()
    };
    format!(
        "the mode at {} Hz (|z| = {}{grows})",
        sig(p.freq_hz, 5),
        sig(p.magnitude, 6)
    )
}

/// The stability verdict in one line: stable, or UNSTABLE and which modes go.
pub fn stability_line(sm: &SampledMetrics) -> String {
    let s = &sm.sampling;
    if sm.unstable_modes.is_empty() {
        let worst = sm.z_poles.iter().map(|p| p.magnitude).fold(0.0, f64::max);
        return format!(
            "sampled loop ({}): stable, largest closed-loop |z| = {}",
            sampling_text(s),
            sig(worst, 6)
        );
    }
    // One line per mode, a conjugate pair once.
    let mut modes: Vec<&ZPole> = sm.unstable_modes.iter().filter(|p| p.im >= 0.0).collect();
    modes.sort_by(|a, b| b.magnitude.total_cmp(&a.magnitude));
    let list: Vec<String> = modes.iter().map(|p| mode_text(p, s.rate_hz)).collect();
    format!(
        "sampled loop ({}): UNSTABLE: {} {}",
        sampling_text(s),
        list.join("; "),
        if list.len() == 1 { "goes" } else { "go" }
    )
}

/// "controller_z: num [..], den [..] (descending powers of z), times z^-1": C(z) exactly
/// (shortest round-trip numbers), with its delay.
pub fn controller_z_text(sm: &SampledMetrics) -> String {
    let fmt = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:e}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    format!(
        "controller_z: num [{}], den [{}] (descending powers of z), times z^-{}",
        fmt(&sm.controller_z_num),
        fmt(&sm.controller_z_den),
        sm.sampling.delay_samples
    )
}

/// With `discretization: direct`, what the design is: C(z) itself, searched, with no
/// continuous parameters; the continuous loops set beside it are carried by Tustin.
pub fn direct_text(sm: &SampledMetrics) -> Option<&'static str> {
    (sm.sampling.discretization == Discretization::Direct).then_some(
        "C(z) searched directly (discretization direct): the design is this C(z) itself, \
         with no K, T1, T2; the catalog loop and the analog optimum beside it are carried to \
         the rate by Tustin, and an analog-loop figure of C(z) is of its Tustin equivalent \
         (the continuous controller whose Tustin map it is)",
    )
}

/// "compensator_z: num [..], den [..] (descending powers of z), on the measured-rate
/// samples": the compensator's C(z) exactly, when the design has one.
pub fn compensator_z_text(sm: &SampledMetrics) -> Option<String> {
    let (n, d) = sm.compensator_z.as_ref()?;
    let fmt = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:e}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    Some(format!(
        "compensator_z: num [{}], den [{}] (descending powers of z, {}), on the measured-rate \
         samples: x_c = x + C·y, y_c = y - C·x",
        fmt(n),
        fmt(d),
        // Beside C(z) itself (`direct`) the continuous compensator is mapped by Tustin.
        sm.sampling.mapped().discretization.name()
    ))
}

/// The text report: the sampling, C(z), the verdict, then the analog report's sections on
/// the sampled figures.
pub fn sampled_verify_text(design: &DesignFile, sm: &SampledMetrics, checks: &[Check]) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "{}", stability_line(sm));
    let _ = writeln!(o, "{}", controller_z_text(sm));
    if let Some(t) = direct_text(sm) {
        let _ = writeln!(o, "{t}");
    }
    if let Some(t) = compensator_z_text(sm) {
        let _ = writeln!(o, "{t}");
    }
    let _ = writeln!(
        o,
        "(the figures below are of the sampled loop, on the unit circle up to Nyquist, {} Hz; \
         poles are the z-poles mapped to s = ln(z)/Ts)",
        sig(sm.sampling.nyquist_hz(), 6)
    );
    o.push_str(&super::verify_text(design, &sm.metrics, checks));
    o
}

/// `sampling:` as JSON.
pub fn sampling_json(s: &Sampling) -> Value {
    json!({
        "rate_hz": num(s.rate_hz),
        "delay_samples": s.delay_samples,
        "discretization": s.discretization.name(),
        "prewarp_hz": s.discretization.prewarp_hz().map(num),
    })
}

fn zpole_json(p: &ZPole) -> Value {
    json!({
        "re": num(p.re),
        "im": num(p.im),
        "magnitude": num(p.magnitude),
        "freq_hz": num(p.freq_hz),
    })
}

/// The analog `verify --json` with the sampled figures under the same keys, and
/// `sampling`, `controller_z`, `z_poles`, `unstable_modes` and `stability` added (and
/// `compensator_z`, the compensator's C(z), with a compensator).
pub fn sampled_verify_json(design: &DesignFile, sm: &SampledMetrics, checks: &[Check]) -> Value {
    let mut v = super::verify_json(design, &sm.metrics, checks);
    let s = &sm.sampling;
    v["metrics"]["bandwidth_above_range"] = json!(sm.metrics.outputs().bandwidth_hz.is_none());
    v["sampling"] = sampling_json(s);
    v["controller_z"] = json!({
        "num": sm.controller_z_num.iter().map(|&x| num(x)).collect::<Vec<_>>(),
        "den": sm.controller_z_den.iter().map(|&x| num(x)).collect::<Vec<_>>(),
        "rate_hz": num(s.rate_hz),
        "delay_samples": s.delay_samples,
    });
    if let Some((n, d)) = &sm.compensator_z {
        v["compensator_z"] = json!({
            "num": n.iter().map(|&x| num(x)).collect::<Vec<_>>(),
            "den": d.iter().map(|&x| num(x)).collect::<Vec<_>>(),
            "rate_hz": num(s.rate_hz),
        });
    }
    v["z_poles"] = Value::Array(sm.z_poles.iter().map(zpole_json).collect());
    v["unstable_modes"] = Value::Array(sm.unstable_modes.iter().map(zpole_json).collect());
    v["stability"] = json!(stability_line(sm));
    v
}
