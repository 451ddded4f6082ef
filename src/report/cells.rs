//! Table cells shared by the reports: optional values, bandwidth, limits and margins to
//! them, pass/fail, numbers recorded in a design file, polynomials in s.

use crate::spec::Requirement;
use crate::util::fmt::sig;
use crate::verify::checks::{self, Check};
use serde_json::Value;

pub(crate) fn opt_sig(x: Option<f64>, n: usize, none: &str) -> String {
    x.map(|v| sig(v, n)).unwrap_or_else(|| none.to_string())
}

pub(crate) fn bw_text(bw: Option<f64>, above: bool, top: f64) -> String {
    match bw {
        Some(b) => sig(b, 5),
        None if above => format!("> {}", sig(top, 4)),
        None => "not found".into(),
    }
}

pub(crate) fn jnum(v: &Value) -> String {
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

pub(crate) fn value_or_none(v: Option<f64>) -> String {
    match v {
        Some(x) if x.is_finite() => sig(x, 4),
        _ => "none (no crossover)".into(),
    }
}

/// A check's achieved value, or why there is none: a step that does not settle within
/// the horizon, a margin without its crossover.
pub(crate) fn achieved_of(c: &Check) -> String {
    match (c.value, c.requirement) {
        (Some(x), _) if x.is_finite() => sig(x, 4),
        (_, Requirement::SettlingTimeS) => "none (not settled)".into(),
        _ => value_or_none(c.value),
    }
}

pub(crate) fn kind_sign(c: &Check) -> &'static str {
    match c.kind() {
        checks::Kind::Min => ">=",
        checks::Kind::Max => "<=",
    }
}

/// Distance of the achieved value from the limit on the good side (negative: violated),
/// in the requirement's unit.
pub(crate) fn margin_to_limit(c: &Check) -> String {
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

pub(crate) fn pass(met: bool) -> String {
    if met { "pass" } else { "**FAIL**" }.into()
}

/// A polynomial in descending powers of s with signs folded in: "-8.08e-8·s^2 + 3.37e-4·s - 6.45e-6".
pub(crate) fn poly_s(c: &[f64]) -> String {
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

/// A number recorded in the design file (as [`jnum`] on a float): null -> "-".
pub(crate) fn rec_num(x: f64) -> String {
    if x.is_finite() {
        sig(x, 5)
    } else {
        "-".into()
    }
}

/// A count recorded in the design file; absent -> "-".
pub(crate) fn rec_count(n: Option<usize>) -> String {
    n.map(|n| n.to_string()).unwrap_or_else(|| "-".into())
}

/// The robustness figures of the 2×2 loop as (label with unit, value) rows, in the order
/// of the requirements: what the verify text, report.md and `compare` print.
pub(crate) fn robustness_rows(m: &crate::verify::Metrics) -> Vec<(String, String)> {
    use crate::spec::Requirement as R;
    let r = &m.robustness;
    m.robustness_figures()
        .into_iter()
        .map(|(q, v)| {
            let value = match q {
                R::DiskMarginDb => v.map(|x| sig(x, 4)).unwrap_or_else(|| "inf".into()),
                R::DiskMarginDeg => v.map(|x| sig(x, 4)).unwrap_or_default(),
                R::MinDamping => v.map(|x| format!("{x:.4}")).unwrap_or_default(),
                _ => value_or_none(v),
            };
            let at = match q {
                R::DiskMarginDb | R::DiskMarginDeg => Some(r.disk.freq_hz),
                R::SensitivityPeakDb => Some(r.sensitivity.freq_hz),
                R::ComplementaryPeakDb => Some(r.complementary.freq_hz),
                _ => None,
            };
            (q, value, at)
        })
        .map(|(q, value, at)| {
            let label = match at {
                Some(f) => format!("{} (at {} Hz)", q.label_with_unit(), sig(f, 4)),
                None => q.label_with_unit(),
            };
            (label, value)
        })
        .collect()
}

/// A controller's parameters in one line, `K = 0.37393 N·m/rad, T1 = 0.3 s, ...`, and the
/// amplifier gain its loop gain implies where it has one; of C(z) itself, its coefficients
/// and rate, with its integrator's gain.
pub fn controller_params_text(c: &crate::model::Controller, g: &crate::model::Gyro) -> String {
    if let crate::model::Controller::Discrete(cz) = c {
        let list = |v: Vec<f64>| v.iter().map(|&x| sig(x, 8)).collect::<Vec<_>>().join(", ");
        let mut s = format!(
            "C(z) = [{}]/[{}] (descending powers of z) at {} Hz",
            list(cz.tf.num().descending()),
            list(cz.tf.den().descending()),
            sig(cz.rate_hz(), 6)
        );
        if let Some(k) = cz.integrator_gain() {
            s += &format!(", integrator gain {} N·m/(rad·s)", sig(k, 5));
        }
        return s;
    }
    let parts: Vec<String> = c
        .named_params()
        .into_iter()
        .map(|(p, x)| match p.unit {
            "1" | "" => format!("{} = {}", p.name, sig(x, 5)),
            u => format!("{} = {} {u}", p.name, sig(x, 5)),
        })
        .collect();
    let mut s = parts.join(", ");
    if let Some(k) = c.loop_gain() {
        s += &format!(
            " (amplifier gain {} A/V)",
            sig(g.implied_amplifier_gain(k), 4)
        );
    }
    s
}
