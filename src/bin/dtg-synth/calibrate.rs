//! `dtg-synth calibrate RECORD --design DESIGN.yaml [--out DIR]`: fit one unit's
//! identifiable parameters to its bench record (issue 15; docs/calibration.md) and print
//! them beside the design's nominal ones, with each test's measured errors and residuals;
//! a fit the library's judgement (`calibrate::judge`) refuses exits 1 and writes
//! nothing.
use crate::{input_error, EXIT_INPUT, EXIT_OK};
use dtg_synth::calibrate::{
    check_fit, check_signal, default_unit_spec, fit, test_errors, unit_compensator,
    worst_cross_error_pct, CalibrationFit, Identifiable, Observation, PARAM_NAMES, PARAM_UNITS,
    UNIT_BAND_HZ,
};
use dtg_synth::format::record::{self, Record};
use dtg_synth::format::yaml;
use dtg_synth::model::unit::{Unit, UnitLoop};
use dtg_synth::report::calibration::fit_report::{fit_report, FitLoops};
use dtg_synth::spec::DesignFile;
use dtg_synth::synthesis::compensator::CompensatorDesign;
use dtg_synth::util::fmt::yaml_sci;
use dtg_synth::util::io::{create_dir_all, refuse_overwriting_inputs, write_all_atomic};
use dtg_synth::util::quote::terminal;
use std::path::Path;
use std::process::ExitCode;

fn fail(m: impl std::fmt::Display) -> ExitCode {
    eprintln!("error: {m}");
    ExitCode::from(EXIT_INPUT)
}

/// One quantity of the report: name, value, interval, nominal, unit.
struct Row {
    name: &'static str,
    value: f64,
    ci95: [f64; 2],
    nominal: f64,
    unit: &'static str,
}

/// The identified parameters, then those fixed by taking K_tq,x as the design's (module
/// doc of `calibrate`): ln q = c·ln p + offset.
fn rows(f: &CalibrationFit, nominal: &Unit, ktq_x: f64) -> Vec<Row> {
    let nom = Identifiable::of_unit(nominal).values();
    let mut out: Vec<Row> = (0..5)
        .map(|i| Row {
            name: PARAM_NAMES[i],
            value: f.params.values()[i],
            ci95: f.ci95(i),
            nominal: nom[i],
            unit: PARAM_UNITS[i],
        })
        .collect();
    let k = nominal.loop_gains();
    let g = [0, 1].map(|i| nominal.angle_sensor_gain[i] * nominal.amplifier_gain[i]);
    let l = ktq_x.ln();
    let derived: [(&'static str, [f64; 5], f64, f64, &'static str); 7] = [
        ("K_as_K_amp_x", [0., 1., 0., 1., 0.], 0.0, g[0], "A/rad"),
        ("K_as_K_amp_y", [0., 0., 1., 0., 1.], 0.0, g[1], "A/rad"),
        ("A", [1., 0., 0., 1., 0.], l, nominal.a, "N·m·s²"),
        ("H", [0., 0., 0., 1., 0.], l, nominal.h, "N·m·s"),
        ("K_x", [0., 1., 0., 1., 0.], l, k[0], "N·m/rad"),
        ("K_y", [0., 0., 1., 1., 0.], l, k[1], "N·m/rad"),
        (
            "K_tq_y",
            [0., 0., 0., 1., -1.],
            l,
            nominal.torquer_gain[1],
            "N·m/A",
        ),
    ];
    for (name, c, off, nominal, unit) in derived {
        let (value, ci95) = f.derived(&c, off);
        out.push(Row {
            name,
            value,
            ci95,
            nominal,
            unit,
        });
    }
    out
}

/// DIR/unit.yaml: the fitted parameters with their intervals (units in comments).
fn unit_yaml(rows: &[Row], f: &CalibrationFit, rf: &str, df: &str, ktq_x: f64) -> String {
    let q = |s: &str| serde_json::to_string(s).unwrap_or_default();
    let mut s = String::from(
        "# dtg-synth calibrate: the fitted parameters of one unit, 95 % intervals\n\
         # (docs/calibration.md)\n",
    );
    s += &format!("record: {}\ndesign: {}\n", q(rf), q(df));
    s += &format!(
        "chi2_per_dof: {}\ndof: {}\n",
        yaml_sci(f.chi2_per_dof()),
        f.dof
    );
    s += &format!(
        "torquer_gain_x_assumed: {}   # N·m/A, the design's (see below)\n",
        yaml_sci(ktq_x)
    );
    s += "fitted:\n  # identified by the voltages alone\n";
    for (i, r) in rows.iter().enumerate() {
        if i == 7 {
            s +=
                "  # with K_tq,x = torquer_gain_x_assumed: A, H, K_x, K_y and K_tq,y are known\n  \
                  # only up to the common factor K_tq,x(true)/torquer_gain_x_assumed\n";
        }
        s += &format!(
            "  {}: {{value: {}, ci95: [{}, {}]}}   # {}\n",
            r.name,
            yaml_sci(r.value),
            yaml_sci(r.ci95[0]),
            yaml_sci(r.ci95[1]),
            r.unit
        );
    }
    s
}

/// Points of the log grid of the predicted worst cross error over [`UNIT_BAND_HZ`].
const PREDICTED_POINTS: usize = 400;

/// The unit-specific compensator (default spec, docs/calibration.md) on the fitted model and
/// its predicted worst cross error over [`UNIT_BAND_HZ`], both axes, percent.
fn unit_comp(f: &CalibrationFit, d: &DesignFile) -> Result<(CompensatorDesign, f64), String> {
    let c = unit_compensator(&f.params, &d.controller, &default_unit_spec())?;
    let ul = f.params.representative(&d.controller);
    let worst = worst_cross_error_pct(&ul, Some(&c.c), UNIT_BAND_HZ, PREDICTED_POINTS);
    Ok((c, worst))
}

/// unit.yaml's compensator (design-file convention: descending powers of s) and its
/// predicted worst cross error; a comment when there is none.
fn comp_yaml(comp: &Result<(CompensatorDesign, f64), String>) -> String {
    match comp {
        Ok((d, worst)) => {
            let list = |v: &[f64]| {
                v.iter()
                    .map(|&x| yaml_sci(x))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            format!(
                "compensator:   # unit-specific, on the fitted model; x_c = x + C·y, y_c = y − C·x\n  \
                 num: [{}]\n  den: [{}]\n\
                 predicted_worst_cross_error_pct: {}   # {}-{} Hz, both axes, fitted model\n",
                list(&d.c.num),
                list(&d.c.den),
                yaml_sci(*worst),
                UNIT_BAND_HZ[0],
                UNIT_BAND_HZ[1]
            )
        }
        Err(m) => format!("# no unit compensator: {}\n", m.replace('\n', " ")),
    }
}

fn print_report(rows: &[Row], f: &CalibrationFit, obs: &[Observation], nominal: &Unit) {
    outln!(
        "fit: chi2/dof = {:.4} ({} dof, {} iterations)",
        f.chi2_per_dof(),
        f.dof,
        f.iterations
    );
    outln!(
        "{:<14} {:>13} {:>27} {:>13}  unit",
        "parameter",
        "fitted",
        "95 % interval",
        "nominal"
    );
    for (i, r) in rows.iter().enumerate() {
        if i == 7 {
            outln!(
                "(with K_tq,x = the design's {:e} N·m/A)",
                nominal.torquer_gain[0]
            );
        }
        outln!(
            "{:<14} {:>13.6e} [{:>12.6e}, {:>12.6e}] {:>13.6e}  {}",
            r.name,
            r.value,
            r.ci95[0],
            r.ci95[1],
            r.nominal,
            r.unit
        );
    }
    let scale = [0, 1].map(|i| nominal.h / nominal.torquer_gain[i]);
    outln!("axis  f (Hz)  main error (%)          cross error (%)        residuals/σ (main re, im; cross re, im)");
    for (o, res) in obs.iter().zip(&f.normalized_residuals) {
        let e = test_errors(o, scale);
        let (m, c) = o.main_cross();
        outln!(
            "{:<4} {:>7} {:>+10.5} ± {:<9.2e} {:>9.5} ± {:<9.2e}   {:>+6.2} {:>+6.2}; {:>+6.2} {:>+6.2}",
            o.axis.name(),
            o.freq_hz,
            e.main_pct,
            e.main_sigma_pct,
            e.cross_pct,
            e.cross_sigma_pct,
            res[m].re,
            res[m].im,
            res[c].re,
            res[c].im
        );
    }
}

pub(crate) fn run_calibrate(
    record_path: &Path,
    design_path: &Path,
    out: Option<&Path>,
) -> ExitCode {
    let rf = record_path.display().to_string();
    let df = design_path.display().to_string();
    let rec = match record::read_record(record_path) {
        Ok(r) => r,
        Err(e) => return fail(e),
    };
    let design = match yaml::read_design(design_path) {
        Ok(d) => d,
        Err(e) => return input_error(&e),
    };
    let header = match &rec {
        Record::TimeSeries { header, .. } | Record::FrequencyResponse { header, .. } => header,
    };
    match record::check_setup(header, &design) {
        Ok(warnings) => {
            for w in warnings {
                eprintln!("warning: {rf}: {w}");
            }
        }
        Err(e) => return fail(format!("{rf}: {e} ({df})")),
    }
    let observed = match record::observations(&rec) {
        Ok(o) => o,
        Err(e) => return fail(format!("{rf}: {e}")),
    };
    let obs = observed.obs;
    let nominal = Unit::nominal(
        &design.gyro,
        design.gyro.implied_amplifier_gain(design.controller.gain()),
    );
    let nominal_loop = UnitLoop::new(nominal.clone(), &design.controller, None);
    if let Err(e) = check_signal(&obs, &observed.volts_per_response, &nominal_loop) {
        return fail(format!("{rf}: {e}; nothing written"));
    }
    let start = Identifiable::of_unit(&nominal);
    let f = match fit(&obs, &start, &design.controller) {
        Ok(f) => f,
        Err(e) => return fail(format!("{rf}: {e}; nothing written")),
    };
    if let Err(e) = check_fit(&obs, &f) {
        return fail(format!("{rf}: {e}; nothing written"));
    }
    let rows = rows(&f, &nominal, nominal.torquer_gain[0]);
    outln!(
        "{rf}: {} tests; design {} ({df}), gyro {}",
        obs.len(),
        terminal(&design.name),
        terminal(&design.gyro.name)
    );
    print_report(&rows, &f, &obs, &nominal);
    let comp = unit_comp(&f, &design);
    match &comp {
        Ok((d, worst)) => outln!(
            "unit compensator (order {}, {}-{} Hz): num {:?}, den {:?}; predicted worst cross \
             error {worst:.4} % (fitted model, both axes)",
            d.c.num.len() - 1,
            UNIT_BAND_HZ[0],
            UNIT_BAND_HZ[1],
            d.c.num,
            d.c.den
        ),
        Err(m) => outln!("unit compensator: none ({m})"),
    }
    if let Some(dir) = out {
        let path = dir.join("unit.yaml");
        let mut text = unit_yaml(&rows, &f, &rf, &df, nominal.torquer_gain[0]);
        text += &comp_yaml(&comp);
        let mut ul = f.params.representative(&design.controller);
        ul.compensator = comp.as_ref().ok().map(|(d, _)| d.c.clone());
        text += &crate::verify_unit::verified_yaml(&ul);
        let fitted_loop = f.params.representative(&design.controller);
        let loops = FitLoops {
            fitted: &fitted_loop,
            nominal: &nominal_loop,
            h_over_ktq: [0, 1].map(|i| nominal.h / nominal.torquer_gain[i]),
        };
        let title = format!("{rf}, design {} ({})", design.name, design.gyro.name);
        let report = match fit_report(&title, &obs, &f, &loops) {
            Ok(r) => r,
            Err(m) => return fail(format!("{}: report: {m}", dir.display())),
        };
        let mut files = vec![(path, text.into_bytes())];
        files.extend(
            report
                .into_iter()
                .map(|(name, body)| (dir.join(name), body.into_bytes())),
        );
        let refs: Vec<(std::path::PathBuf, &[u8])> = files
            .iter()
            .map(|(p, b)| (p.clone(), b.as_slice()))
            .collect();
        let paths: Vec<std::path::PathBuf> = files.iter().map(|(p, _)| p.clone()).collect();
        if let Err(e) = refuse_overwriting_inputs(&[record_path, design_path], &paths)
            .map_err(|e| e.to_string())
            .and_then(|_| {
                create_dir_all(dir).map_err(|e| format!("{}: cannot create: {e}", dir.display()))
            })
            .and_then(|_| {
                write_all_atomic(&refs)
                    .map_err(|e| format!("{}: cannot write: {e}", e.path.display()))
            })
        {
            return fail(e);
        }
        for (p, _) in &files {
            outln!("wrote {}", p.display());
        }
    }
    ExitCode::from(EXIT_OK)
}
