//! The report of `dtg-synth min-rate`: the lowest sample rate found, its bracket, what
//! misses just below it, and the design there (text and JSON).

use super::cells::controller_params_text;
use super::design::why_not_met_lines;
use super::sampled::sampling_text;
use super::verify_json::{checks_json, comp_json};
use crate::spec::sampling::{Discretization, Sampling};
use crate::spec::Spec;
use crate::synthesis::min_rate::{MinRate, MinRateSearch};
use crate::synthesis::Synthesis;
use crate::util::fmt::{num, sig};
use crate::util::quote::terminal;
use crate::verify::checks::{Check, Kind};
use serde_json::{json, Value};
use std::fmt::Write as _;

/// A search's result on the synthesis (`synthesis::min_rate::min_rate_of_spec`), with the
/// delay and discretization it ran at.
pub struct MinRateReport<'a> {
    pub spec: &'a Spec,
    pub delay_samples: usize,
    pub discretization: Discretization,
    pub result: &'a MinRateSearch<Option<Synthesis>>,
}

impl MinRateReport<'_> {
    fn sampling(&self, rate_hz: f64) -> Sampling {
        Sampling {
            rate_hz,
            delay_samples: self.delay_samples,
            discretization: self.discretization,
        }
    }

    /// "1 sample delay, tustin".
    fn timing(&self) -> String {
        let s = sampling_text(&self.sampling(1.0));
        s.split_once(", ")
            .map_or(s.clone(), |(_, rest)| rest.to_string())
    }

    /// Whether the spec is met at some rate of the search.
    pub fn met(&self) -> bool {
        matches!(self.result.outcome, MinRate::Met { .. })
    }
}

fn hz(x: f64) -> String {
    format!("{} Hz", sig(x, 5))
}

/// The requirements at the rates given: requirement, limit, then value and verdict per
/// rate.
fn table(columns: &[(f64, &Synthesis)]) -> String {
    let Some((_, first)) = columns.first() else {
        return String::new();
    };
    let mut rows: Vec<Vec<String>> = vec![{
        let mut h = vec!["requirement".to_string(), "limit".to_string()];
        h.extend(columns.iter().map(|(r, _)| format!("at {}", hz(*r))));
        h
    }];
    for c in &first.checks {
        let name = match c.unit() {
            "" => c.requirement.to_string(),
            u => format!("{} [{u}]", c.requirement),
        };
        let op = if c.kind() == Kind::Min { ">=" } else { "<=" };
        let mut row = vec![name, format!("{op} {}", sig(c.limit, 4))];
        for (_, s) in columns {
            let cell = s
                .checks
                .iter()
                .find(|x| x.requirement == c.requirement)
                .map(check_cell)
                .unwrap_or_else(|| "-".into());
            row.push(cell);
        }
        rows.push(row);
    }
    let n = rows[0].len();
    let w: Vec<usize> = (0..n)
        .map(|i| rows.iter().map(|r| r[i].chars().count()).max().unwrap_or(0))
        .collect();
    let mut out = String::new();
    for r in rows {
        let mut l = String::new();
        for (i, c) in r.iter().enumerate() {
            let _ = write!(l, "{:<width$}  ", c, width = w[i]);
        }
        out += l.trim_end();
        out.push('\n');
    }
    out
}

fn check_cell(c: &Check) -> String {
    let v = match c.value {
        Some(x) if x.is_finite() => sig(x, 4),
        _ => "none".into(),
    };
    format!("{v} {}", if c.met { "pass" } else { "FAIL" })
}

/// The line of the compensator designed on the loop at `rate_hz`, when the spec asks for
/// one.
fn compensator_line(rep: &MinRateReport, rate_hz: f64, r: &Synthesis) -> String {
    if rep.spec.compensator.is_none() {
        return String::new();
    }
    match &r.compensator {
        Some(d) => format!(
            "its compensator at {}: C(s) = ({}) / ({}), designed on the sampled loop\n",
            hz(rate_hz),
            super::verify_text::poly_text(&d.c.num),
            super::verify_text::poly_text(&d.c.den)
        ),
        None => format!("no compensator could be designed at {}\n", hz(rate_hz)),
    }
}

/// The lines saying why `r` misses its spec (the report's words), indented.
fn why_lines(r: &Synthesis) -> String {
    why_not_met_lines(&r.checks, None, |k| k.to_string(), "")
        .into_iter()
        .map(|l| format!("  {}\n", terminal(&l)))
        .collect()
}

/// The terminal report.
pub fn min_rate_text(rep: &MinRateReport) -> String {
    let res = rep.result;
    let se = &res.search;
    let name = terminal(&rep.spec.name);
    let scans = res.probes.iter().filter(|p| p.scan).count();
    let steps = res.probes.len() - scans;
    let mut s = String::new();
    match &res.outcome {
        MinRate::NotMet { top_hz, at_top } => {
            let _ = writeln!(
                s,
                "{name}: not met at any rate up to {} ({})",
                hz(*top_hz),
                rep.timing()
            );
            let _ = writeln!(
                s,
                "searched: {scans} rates from {} to {} ({} per decade, log): {} syntheses",
                hz(se.from_hz),
                hz(*top_hz),
                sig(se.scan_per_decade, 3),
                res.probes.len()
            );
            if let Some(r) = at_top {
                let _ = writeln!(s, "at {} it misses:", hz(*top_hz));
                s += &why_lines(r);
                s += &format!(
                    "the design at {}: {}\n",
                    hz(*top_hz),
                    controller_params_text(&r.controller, &rep.spec.gyro)
                );
                s += &compensator_line(rep, *top_hz, r);
                s += &table(&[(*top_hz, r)]);
            }
        }
        MinRate::Met { rate_hz, at, below } => {
            let _ = writeln!(
                s,
                "{name}: lowest sample rate {} ({}), to {} %",
                hz(*rate_hz),
                rep.timing(),
                sig(100.0 * se.resolution, 3)
            );
            match below {
                Some((lo, _)) => {
                    let _ = writeln!(
                        s,
                        "bracket: not met at {}, met at {}",
                        hz(*lo),
                        hz(*rate_hz)
                    );
                }
                None => {
                    let _ = writeln!(
                        s,
                        "met at the lowest valid rate (the Nyquist frequency just above the \
                         required bandwidth and the cross-error frequencies)"
                    );
                }
            }
            let _ = writeln!(
                s,
                "searched: {scans} scan rates from {} up ({} per decade, log, to at most {}), \
                 then {steps} rates in the bracket ({} per round): {} syntheses",
                hz(se.from_hz),
                sig(se.scan_per_decade, 3),
                hz(se.top_hz),
                se.per_round,
                res.probes.len()
            );
            s += "feasibility need not be monotone in the rate: a window met below a scan \
                  step's width can be missed\n";
            if let Some((lo, Some(b))) = below {
                let _ = writeln!(s, "just below, at {}, it misses:", hz(*lo));
                s += &why_lines(b);
            }
            if let Some(r) = at {
                let _ = writeln!(
                    s,
                    "the design at {}: {}",
                    hz(*rate_hz),
                    controller_params_text(&r.controller, &rep.spec.gyro)
                );
                s += &compensator_line(rep, *rate_hz, r);
                let mut cols = vec![(*rate_hz, r)];
                if let Some((lo, Some(b))) = below {
                    cols.push((*lo, b));
                }
                s += &table(&cols);
            }
        }
    }
    s
}

fn synthesis_json(rate_hz: f64, r: Option<&Synthesis>) -> Value {
    match r {
        None => json!({"rate_hz": num(rate_hz), "met": false, "valid_rate": false}),
        Some(r) => {
            let params: serde_json::Map<String, Value> = r
                .controller
                .named_params()
                .into_iter()
                .map(|(p, x)| (p.name.to_string(), num(x)))
                .collect();
            let mut controller =
                json!({"structure": r.controller.structure().name(), "params": params});
            if let Some(cz) = r.controller.as_discrete() {
                let list = |v: Vec<f64>| v.into_iter().map(num).collect::<Vec<_>>();
                controller["num"] = json!(list(cz.tf.num().descending()));
                controller["den"] = json!(list(cz.tf.den().descending()));
            }
            json!({
                "rate_hz": num(rate_hz),
                "met": r.met,
                "controller": controller,
                "compensator": comp_json(r.compensator.as_ref().map(|d| &d.c)),
                "checks": checks_json(&r.checks),
            })
        }
    }
}

/// The JSON report: the search, its answer (`status` `met` or `not_met`), the bracket,
/// every rate tried, and the synthesis at the rate found and just below it.
pub fn min_rate_json(rep: &MinRateReport) -> Value {
    let res = rep.result;
    let se = &res.search;
    let probes: Vec<Value> = res
        .probes
        .iter()
        .map(|p| json!({"rate_hz": num(p.rate_hz), "met": p.met, "scan": p.scan}))
        .collect();
    let mut v = json!({
        "spec": rep.spec.name,
        "delay_samples": rep.delay_samples,
        "discretization": rep.discretization.name(),
        "prewarp_hz": rep.discretization.prewarp_hz().map(num),
        "search": {
            "per_round": se.per_round,
            "from_hz": num(se.from_hz),
            "top_hz": num(se.top_hz),
            "scan_per_decade": num(se.scan_per_decade),
            "resolution": num(se.resolution),
        },
        "probes": probes,
    });
    match &res.outcome {
        MinRate::Met { rate_hz, at, below } => {
            v["status"] = json!("met");
            v["rate_hz"] = num(*rate_hz);
            v["bracket_hz"] = json!([below.as_ref().map(|b| num(b.0)), num(*rate_hz)]);
            v["at"] = synthesis_json(*rate_hz, at.as_ref());
            v["below"] = below
                .as_ref()
                .map_or(Value::Null, |(lo, b)| synthesis_json(*lo, b.as_ref()));
        }
        MinRate::NotMet { top_hz, at_top } => {
            v["status"] = json!("not_met");
            v["rate_hz"] = Value::Null;
            v["top_hz"] = num(*top_hz);
            v["at_top"] = synthesis_json(*top_hz, at_top.as_ref());
        }
    }
    v
}
