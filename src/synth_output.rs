//! What a synthesis writes: `design.yaml` (the design-file format, so `dtg-synth verify`
//! reads it back), `report.md`, and the terminal summary. Pure functions of the spec and
//! the synthesis result: same input, same bytes.

use crate::analysis::{self, Metrics};
use crate::catalog;
use crate::checks::{self, Check, Kind};
use crate::model::{LoopParams, RateSensor};
use crate::report;
use crate::spec::{Objective, Requirements, Spec};
use crate::synthesis::{self, Synthesis};
use serde_json::{json, Map, Value};

/// The catalog loop of the spec's gyro, when the gyro is a catalog one (same parameters).
pub fn catalog_loop(spec: &Spec) -> Option<LoopParams> {
    catalog::find(&spec.gyro.name)
        .filter(|e| e.gyro == spec.gyro)
        .map(|e| e.lp)
}

/// The catalog loop verified against the same requirements.
pub struct CatalogComparison {
    pub lp: LoopParams,
    pub metrics: Metrics,
    pub checks: Vec<Check>,
}

pub fn compare_catalog(spec: &Spec) -> Option<CatalogComparison> {
    catalog_loop(spec).map(|lp| {
        let rs = RateSensor::new(spec.gyro.clone(), lp);
        let metrics = analysis::verify(
            &rs,
            None,
            &synthesis::cross_report_freqs(&spec.requirements),
        );
        let checks = checks::check(&spec.requirements, &rs, None, &metrics);
        CatalogComparison {
            lp,
            metrics,
            checks,
        }
    })
}

/// A requirement that is not met, or that binds (met, within 0.5 % of its limit or 0.05 of
/// its unit): what the report's infeasibility section lists.
#[derive(Debug, Clone, PartialEq)]
pub struct Shortfall {
    pub requirement: String,
    pub limit: f64,
    pub achieved: Option<f64>,
    /// How far the achieved value is on the wrong side of the limit (0 when met), in the
    /// requirement's unit.
    pub shortfall: f64,
    pub unit: String,
    pub met: bool,
    pub binding: bool,
}

pub fn shortfalls(checks: &[Check]) -> Vec<Shortfall> {
    checks
        .iter()
        .filter(|c| c.requirement != "stable" || !c.met)
        .map(|c| {
            let gap = match (c.value, c.kind) {
                (Some(v), Kind::Min) => v - c.limit,
                (Some(v), Kind::Max) => c.limit - v,
                (None, _) => {
                    if c.met {
                        f64::INFINITY
                    } else {
                        f64::NEG_INFINITY
                    }
                }
            };
            let tol = (0.005 * c.limit.abs()).max(0.05);
            Shortfall {
                requirement: c.requirement.clone(),
                limit: c.limit,
                achieved: c.value,
                shortfall: (-gap).max(0.0),
                unit: c.unit.clone(),
                met: c.met,
                binding: !c.met || gap.abs() <= tol,
            }
        })
        .collect()
}

/// Search bounds the design sits on (within 0.1 %): a binding bound is a reason too.
pub fn bounds_hit(spec: &Spec, lp: &LoopParams) -> Vec<String> {
    let b = &spec.search;
    let mut v = Vec::new();
    for (name, x, [lo, hi]) in [("K", lp.k, b.k), ("T1", lp.t1, b.t1), ("T2", lp.t2, b.t2)] {
        if (x / lo).ln().abs() < 1e-3 {
            v.push(format!("search.{name} min {}", report::sig(lo, 4)));
        } else if (x / hi).ln().abs() < 1e-3 {
            v.push(format!("search.{name} max {}", report::sig(hi, 4)));
        }
    }
    v
}

fn requirements_json(r: &Requirements) -> Value {
    let mut o = Map::new();
    let mut put = |k: &str, v: Option<f64>| {
        if let Some(x) = v {
            o.insert(k.into(), report::num(x));
        }
    };
    put("bandwidth_hz", r.bandwidth_hz);
    put("gain_margin_db", r.gain_margin_db);
    put("phase_margin_deg", r.phase_margin_deg);
    put("cross_error_pct", r.cross_error_pct);
    put("cross_error_at_hz", Some(r.cross_error_at_hz));
    put("peak_db", r.peak_db);
    put("overshoot_pct", r.overshoot_pct);
    if let Some([a, b]) = r.cross_error_band_hz {
        o.insert(
            "cross_error_band_hz".into(),
            json!([report::num(a), report::num(b)]),
        );
    }
    Value::Object(o)
}

fn objective_unit(o: Objective) -> &'static str {
    match o {
        Objective::MinCrossError => "%",
        Objective::MaxPhaseMargin => "deg",
        Objective::MinGain => "N·m/rad",
    }
}

/// `design.yaml` as a JSON value (emitted as YAML by `crate::yaml`).
pub fn design_value(spec: &Spec, spec_file: &str, r: &Synthesis) -> Value {
    let rs = RateSensor::new(spec.gyro.clone(), r.lp);
    let mut o = Map::new();
    o.insert(
        "generated_by".into(),
        json!(format!(
            "dtg-synth {} from {}; regenerate with `dtg-synth {}`",
            env!("CARGO_PKG_VERSION"),
            spec_file,
            spec_file
        )),
    );
    o.insert("name".into(), json!(spec.name));
    if catalog_loop(spec).is_some() {
        o.insert("gyro".into(), json!(spec.gyro.name));
    } else {
        let g = &spec.gyro;
        let mut gm = Map::new();
        gm.insert("name".into(), json!(g.name));
        gm.insert("A".into(), report::num(g.a));
        gm.insert("H".into(), report::num(g.h));
        gm.insert("angle_sensor_gain".into(), report::num(g.angle_sensor_gain));
        gm.insert("torquer_gain".into(), report::num(g.torquer_gain));
        gm.insert("amplifier_gain".into(), report::num(g.amplifier_gain));
        if let Some(x) = g.rate_range_dps {
            gm.insert("rate_range_dps".into(), report::num(x));
        }
        o.insert("gyro".into(), Value::Object(gm));
    }
    o.insert(
        "loop".into(),
        json!({"K": report::num(r.lp.k), "T1": report::num(r.lp.t1), "T2": report::num(r.lp.t2)}),
    );
    if let Some(d) = &r.compensator {
        let nums: Vec<Value> = d.c.num.iter().map(|&x| report::num(x)).collect();
        let dens: Vec<Value> = d.c.den.iter().map(|&x| report::num(x)).collect();
        o.insert("compensator".into(), json!({"num": nums, "den": dens}));
        if let Some(fs) = spec.compensator.as_ref().and_then(|c| c.sample_rate_hz) {
            let (bz, az) = crate::compensator::tustin(&d.c, fs);
            o.insert(
                "compensator_discrete".into(),
                json!({"method": "tustin", "sample_rate_hz": report::num(fs),
                       "form": "C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]",
                       "b": bz.iter().map(|&x| report::num(x)).collect::<Vec<_>>(),
                       "a": az.iter().map(|&x| report::num(x)).collect::<Vec<_>>()}),
            );
        }
    }
    o.insert("requirements".into(), requirements_json(&spec.requirements));
    o.insert(
        "status".into(),
        json!(if r.met { "met" } else { "infeasible" }),
    );
    o.insert(
        "objective".into(),
        json!({"name": spec.objective.name(), "value": report::num(r.objective_value),
               "unit": objective_unit(spec.objective)}),
    );
    o.insert(
        "implied_amplifier_gain_a_per_v".into(),
        report::num(spec.gyro.implied_amplifier_gain(r.lp.k)),
    );
    o.insert("checks".into(), report::checks_json(&r.checks));
    if !r.met {
        let sf: Vec<Value> = shortfalls(&r.checks)
            .iter()
            .filter(|s| s.binding)
            .map(|s| {
                json!({"requirement": s.requirement, "limit": report::num(s.limit),
                       "achieved": report::opt(s.achieved), "shortfall": report::num(s.shortfall),
                       "unit": s.unit, "met": s.met})
            })
            .collect();
        o.insert(
            "infeasibility".into(),
            json!({"binding": sf, "search_bounds_hit": bounds_hit(spec, &r.lp)}),
        );
    }
    let comp = r.compensator.as_ref().map(|d| &d.c);
    o.insert(
        "metrics".into(),
        report::metrics_json(&rs, comp, &r.metrics, &[]),
    );
    if let Some(bc) = &r.band_cross {
        o.insert(
            "band_cross_error".into(),
            json!({"band_hz": [report::num(bc.band_hz[0]), report::num(bc.band_hz[1])],
                   "loop_worst_pct": report::num(bc.loop_only.1), "loop_worst_at_hz": report::num(bc.loop_only.0),
                   "compensated_worst_pct": report::num(bc.compensated.1),
                   "compensated_worst_at_hz": report::num(bc.compensated.0)}),
        );
    }
    if let Some(rb) = &r.robust {
        let mut ro = Map::new();
        ro.insert(
            "tolerances".into(),
            serde_json::to_value(spec.tolerances.unwrap_or_default()).unwrap_or(Value::Null),
        );
        ro.insert(
            "design_plants".into(),
            json!(crate::synthesis::plant_set(&spec.gyro, spec.tolerances.as_ref()).len()),
        );
        ro.insert("samples_per_axis".into(), json!(rb.per_axis));
        ro.insert("samples".into(), json!(rb.samples));
        ro.insert("all_stable".into(), json!(rb.all_stable));
        ro.insert("worst_checks".into(), report::checks_json(&rb.checks));
        if let Some((v, at)) = rb.worst_band_cross_pct {
            ro.insert("worst_band_cross_pct".into(), report::num(v));
            ro.insert(
                "worst_band_cross_at".into(),
                json!({"A_factor": report::num(at[0]), "H_factor": report::num(at[1]),
                       "K_factor": report::num(at[2]), "freq_hz": report::num(at[3])}),
            );
        }
        o.insert("robust".into(), Value::Object(ro));
    }
    if let Some(c) = compare_catalog(spec) {
        let crs = RateSensor::new(spec.gyro.clone(), c.lp);
        o.insert(
            "catalog_metrics".into(),
            json!({"loop": {"K": report::num(c.lp.k), "T1": report::num(c.lp.t1), "T2": report::num(c.lp.t2)},
                   "met": checks::all_met(&c.checks),
                   "metrics": report::metrics_json(&crs, None, &c.metrics, &[])}),
        );
    }
    o.insert(
        "search_record".into(),
        serde_json::to_value(&r.record).unwrap_or(Value::Null),
    );
    Value::Object(o)
}

fn value_str(v: Option<f64>) -> String {
    match v {
        Some(x) if x.is_finite() => report::sig(x, 4),
        Some(_) | None => "none (no crossover)".into(),
    }
}

fn limit_str(c: &Check) -> String {
    format!(
        "{} {}",
        if c.kind == Kind::Min { ">=" } else { "<=" },
        report::sig(c.limit, 4)
    )
}

/// Requirement rows: (requirement with unit, limit, achieved, pass, catalog achieved).
fn rows(r: &Synthesis, cat: Option<&CatalogComparison>) -> Vec<[String; 5]> {
    r.checks
        .iter()
        .map(|c| {
            let cat_v = cat
                .and_then(|cc| cc.checks.iter().find(|x| x.requirement == c.requirement))
                .map(|x| {
                    format!(
                        "{} ({})",
                        value_str(x.value),
                        if x.met { "pass" } else { "FAIL" }
                    )
                })
                .unwrap_or_else(|| "-".into());
            let name = if c.unit.is_empty() {
                c.requirement.clone()
            } else {
                format!("{} [{}]", c.requirement, c.unit)
            };
            [
                name,
                limit_str(c),
                value_str(c.value),
                if c.met { "pass".into() } else { "FAIL".into() },
                cat_v,
            ]
        })
        .collect()
}

/// The short terminal summary.
pub fn summary_text(spec: &Spec, r: &Synthesis, out_dir: &str) -> String {
    let cat = compare_catalog(spec);
    let mut s = String::new();
    s += &format!(
        "{}: {} — K = {} N·m/rad, T1 = {} s, T2 = {} s (amplifier gain {} A/V)\n",
        spec.name,
        if r.met { "met" } else { "INFEASIBLE" },
        report::sig(r.lp.k, 5),
        report::sig(r.lp.t1, 5),
        report::sig(r.lp.t2, 5),
        report::sig(spec.gyro.implied_amplifier_gain(r.lp.k), 4)
    );
    let table = rows(r, cat.as_ref());
    let head = ["requirement", "limit", "achieved", "", "catalog loop"];
    let mut w = head.map(|h| h.chars().count());
    for row in &table {
        for (i, c) in row.iter().enumerate() {
            w[i] = w[i].max(c.chars().count());
        }
    }
    let line = |cells: [&str; 5]| {
        let mut l = String::new();
        for (i, c) in cells.iter().enumerate() {
            l += &format!("{:<width$}  ", c, width = w[i]);
        }
        l.trim_end().to_string() + "\n"
    };
    s += &line(head);
    for row in &table {
        s += &line([&row[0], &row[1], &row[2], &row[3], &row[4]]);
    }
    s += &format!(
        "objective {}{} = {} {}; {} convex solves (Clarabel), {} outer iterations\n",
        spec.objective.name(),
        if r.compensator.is_some() {
            " (loop alone)"
        } else {
            ""
        },
        report::sig(r.objective_value, 5),
        objective_unit(spec.objective),
        r.record.convex_solves,
        r.record.outer_iterations
    );
    s += &format!("wrote {out_dir}/design.yaml and {out_dir}/report.md\n");
    s
}

/// `report.md`.
pub fn report_md(spec: &Spec, spec_file: &str, r: &Synthesis) -> String {
    let cat = compare_catalog(spec);
    let m = &r.metrics;
    let mut s = String::new();
    s += &format!("# Synthesis report: {}\n\n", spec.name);
    s += &format!(
        "Generated by dtg-synth {} from `{}` (regenerate: `dtg-synth {}`).\n\n",
        env!("CARGO_PKG_VERSION"),
        spec_file,
        spec_file
    );
    s += &format!(
        "**Status: {}.** Gyro {} (A = {} N·m·s², H = {} N·m·s, nutation H/A = {} Hz).\n\n",
        if r.met {
            "all requirements met, as verified"
        } else {
            "infeasible: the best-effort design below misses at least one requirement"
        },
        spec.gyro.name,
        report::sig(spec.gyro.a, 4),
        report::sig(spec.gyro.h, 4),
        report::sig(spec.gyro.nutation_rad_s() / (2.0 * std::f64::consts::PI), 4)
    );
    s += "## Loop\n\n| parameter | synthesized |";
    if cat.is_some() {
        s += " catalog (Table 1) |";
    }
    s += "\n|---|---|";
    if cat.is_some() {
        s += "---|";
    }
    s += "\n";
    let amp = |k: f64| spec.gyro.implied_amplifier_gain(k);
    for (name, a, b) in [
        ("K, N·m/rad", r.lp.k, cat.as_ref().map(|c| c.lp.k)),
        ("T1, s", r.lp.t1, cat.as_ref().map(|c| c.lp.t1)),
        ("T2, s", r.lp.t2, cat.as_ref().map(|c| c.lp.t2)),
        (
            "amplifier gain K/(K_as·K_tq), A/V",
            amp(r.lp.k),
            cat.as_ref().map(|c| amp(c.lp.k)),
        ),
    ] {
        s += &format!("| {name} | {} |", report::sig(a, 5));
        if let Some(b) = b {
            s += &format!(" {} |", report::sig(b, 5));
        }
        s += "\n";
    }
    s += &format!(
        "\nObjective `{}`{}: {} {}.\n\n",
        spec.objective.name(),
        if r.compensator.is_some() {
            " (of the loop alone; the compensator is designed for it afterwards)"
        } else {
            ""
        },
        report::sig(r.objective_value, 5),
        objective_unit(spec.objective)
    );
    s += "## Requirements\n\n| requirement | limit | achieved | | catalog loop |\n|---|---|---|---|---|\n";
    for row in rows(r, cat.as_ref()) {
        s += &format!(
            "| {} | {} | {} | {} | {} |\n",
            row[0], row[1], row[2], row[3], row[4]
        );
    }
    s += "\nGain and phase margins are loop-at-a-time (classical: one channel broken, the other closed).\n";
    if !r.met {
        s += "\n## Why the spec cannot be met\n\n";
        s += "The best-effort design minimizes the weighted sum of violations. Requirements that are \
               missed (by how much) or that bind at their limits:\n\n";
        for sf in shortfalls(&r.checks).iter().filter(|x| x.binding) {
            if sf.met {
                s += &format!(
                    "- `{}` binds: achieved {} at the limit {} {}\n",
                    sf.requirement,
                    value_str(sf.achieved),
                    report::sig(sf.limit, 4),
                    sf.unit
                );
            } else {
                s += &format!(
                    "- `{}` cannot be met: achieved {} against {} {} — short by {} {}\n",
                    sf.requirement,
                    value_str(sf.achieved),
                    report::sig(sf.limit, 4),
                    sf.unit,
                    report::sig(sf.shortfall, 3),
                    sf.unit
                );
            }
        }
        for b in bounds_hit(spec, &r.lp) {
            s += &format!("- the design sits on the search bound {b}\n");
        }
    }
    if let Some(d) = &r.compensator {
        s += "\n## Decoupling compensator\n\n";
        s += &format!(
            "C(s) = num/den, descending powers of s, with x_c = x + C·y, y_c = y - C·x:\n\n- num = {:?}\n- den = {:?} (τ = {} s; den = (τs + 1)^n: stable and proper by construction)\n",
            d.c.num, d.c.den, report::sig(d.tau_s, 5)
        );
        if let Some(bc) = &r.band_cross {
            s +=
                &format!(
                "\nWorst cross-channel error over {}-{} Hz (verifier, dense grid and refinement): \
                 **{} % compensated** (at {} Hz) against {} % for the loop alone (at {} Hz).\n",
                report::sig(bc.band_hz[0], 3), report::sig(bc.band_hz[1], 3),
                report::sig(bc.compensated.1, 4), report::sig(bc.compensated.0, 4),
                report::sig(bc.loop_only.1, 4), report::sig(bc.loop_only.0, 4)
            );
        }
        if let Some(fs) = spec.compensator.as_ref().and_then(|c| c.sample_rate_hz) {
            let (bz, az) = crate::compensator::tustin(&d.c, fs);
            s += &format!(
                "\nDiscrete form (Tustin, {} Hz): b = {:?}, a = {:?}; y[k] = Σ b_i x[k-i] - Σ_(i>=1) a_i y[k-i].\n",
                report::sig(fs, 6), bz, az
            );
        }
    }
    if let Some(rb) = &r.robust {
        let t = spec.tolerances.unwrap_or_default();
        s += &format!(
            "\n## Robustness over the tolerance box\n\nTolerances A ±{} %, H ±{} %, K ±{} %. Designed over {} plants \
             (nominal and corners); verified on {} samples ({} per axis): all stable: {}.\n\n\
             | requirement | limit | worst over the box | | where |\n|---|---|---|---|---|\n",
            t.a_pct, t.h_pct, t.k_pct,
            crate::synthesis::plant_set(&spec.gyro, spec.tolerances.as_ref()).len(),
            rb.samples, rb.per_axis, if rb.all_stable { "yes" } else { "NO" }
        );
        for c in &rb.checks {
            s += &format!(
                "| {} | {} | {} | {} | {} |\n",
                c.requirement,
                limit_str(c),
                value_str(c.value),
                if c.met { "pass" } else { "FAIL" },
                c.note
            );
        }
        if let Some((v, at)) = rb.worst_band_cross_pct {
            s += &format!(
                "\nWorst cross error over the compensator band on the box: {} % (A×{:.4}, H×{:.4}, K×{:.4}, {} Hz).\n",
                report::sig(v, 4), at[0], at[1], at[2], report::sig(at[3], 4)
            );
        }
    }
    s += "\n## Verification\n\n";
    s += &format!(
        "Closed loop {} (roots of the characteristic polynomial A²s⁴D² + (HsD + N)²).\n\n",
        if m.stable { "stable" } else { "UNSTABLE" }
    );
    s += "| pole re, 1/s | pole im, rad/s | frequency, Hz | damping |\n|---|---|---|---|\n";
    for p in &m.poles {
        s += &format!(
            "| {} | {} | {} | {} |\n",
            report::sig(p.re, 5),
            report::sig(p.im, 5),
            report::sig(p.freq_hz, 5),
            report::fixed(p.damping, 4)
        );
    }
    s += "\nLoop-at-a-time crossings (every one counts):\n\n| kind | frequency, Hz | margin |\n|---|---|---|\n";
    for c in &m.loop_at_a_time.gain_crossings {
        s += &format!(
            "| gain crossover | {} | phase margin {} deg |\n",
            report::sig(c.freq_hz, 6),
            report::fixed(c.phase_margin_deg, 3)
        );
    }
    for c in &m.loop_at_a_time.phase_crossings {
        s += &format!(
            "| phase crossover | {} | gain margin {} dB |\n",
            report::sig(c.freq_hz, 6),
            report::fixed(c.gain_margin_db, 3)
        );
    }
    s += &format!(
        "\nSimultaneous margins (complex loop, both frequency halves): gain {} dB, phase {} deg.\n",
        value_str(m.simultaneous.gain_margin_db),
        value_str(m.simultaneous.phase_margin_deg)
    );
    let o = m.outputs();
    s += &format!(
        "\nMain channel: bandwidth {} Hz, peak {} dB at {} Hz; step overshoot {} %, 2 % settling {} s.\n",
        value_str(o.bandwidth_hz),
        report::fixed(o.peak_db, 3),
        report::sig(o.peak_hz, 4),
        report::fixed(o.step.overshoot_pct, 2),
        value_str(o.step.settling_time_s)
    );
    for (f, v) in &o.cross_error_pct {
        s += &format!(
            "Cross-channel error at {} Hz: {} % of the input rate.\n",
            report::hz_key(*f),
            report::sig(*v, 4)
        );
    }
    let rec = &r.record;
    s += &format!(
        "\n## Search record\n\n{} convex solves (Clarabel LPs, {} interior-point iterations), {} outer \
         iterations over T2 (argmin Brent after a log scan), {} gridded evaluations on {} frequency \
         points, {} grid refinements after verification.\n",
        rec.convex_solves,
        rec.clarabel_iterations,
        rec.outer_iterations,
        rec.evaluations,
        rec.grid_points,
        rec.grid_refinements
    );
    s
}

/// Why a run could not produce its outputs.
#[derive(Debug)]
pub enum RunError {
    Input(crate::spec::InputError),
    /// The output folder or a file in it could not be written.
    Output {
        path: String,
        error: std::io::Error,
    },
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RunError::Input(e) => write!(f, "{e}"),
            RunError::Output { path, error } => write!(f, "{path}: cannot write output: {error}"),
        }
    }
}

/// Output folder of a spec: `--out DIR` or `results/<name>/`.
pub fn out_dir(spec: &Spec, out: Option<&std::path::Path>) -> std::path::PathBuf {
    out.map(|p| p.to_path_buf())
        .unwrap_or_else(|| std::path::Path::new("results").join(&spec.name))
}

/// Read a spec, synthesize, write `design.yaml` and `report.md` atomically (each to a
/// temporary file renamed into place; nothing is written before the synthesis is done).
/// Returns the synthesis and the terminal summary.
pub fn run_spec(
    spec_path: &std::path::Path,
    out: Option<&std::path::Path>,
) -> Result<(Synthesis, String), RunError> {
    let spec = crate::yaml::read_spec(spec_path).map_err(RunError::Input)?;
    let spec_file = spec_path.display().to_string();
    let r = synthesis::synthesize(&spec);
    let dir = out_dir(&spec, out);
    let design = crate::yaml::to_yaml(&design_value(&spec, &spec_file, &r));
    let report = report_md(&spec, &spec_file, &r);
    let err = |p: &std::path::Path, e| RunError::Output {
        path: p.display().to_string(),
        error: e,
    };
    std::fs::create_dir_all(&dir).map_err(|e| err(&dir, e))?;
    for (name, text) in [("design.yaml", &design), ("report.md", &report)] {
        let p = dir.join(name);
        crate::io::write_atomic(&p, text.as_bytes()).map_err(|e| err(&p, e))?;
    }
    let summary = summary_text(&spec, &r, &dir.display().to_string());
    Ok((r, summary))
}
