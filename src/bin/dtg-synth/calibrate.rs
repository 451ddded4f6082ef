//! `dtg-synth calibrate RECORD --design DESIGN.yaml [--out DIR]`: fit one unit's
//! identifiable parameters to its bench record (docs/calibration.md) and print
//! them beside the design's nominal ones, with each test's measured errors and residuals;
//! a fit the library's judgement (`calibrate::judge`) refuses exits 1 and writes
//! nothing.
use crate::{input_error, EXIT_INPUT, EXIT_OK};
use dtg_synth::calibrate::{calibrate_unit, verified};
use dtg_synth::format::record::{self, Record};
use dtg_synth::format::unit_record::unit_yaml;
use dtg_synth::format::yaml;
use dtg_synth::model::unit::UnitLoop;
use dtg_synth::report::calibration::fit_report::{fit_report, FitLoops};
use dtg_synth::report::calibration::fit_text::calibration_text;
use dtg_synth::util::io::write_files_into;
use std::path::Path;
use std::process::ExitCode;

fn fail(m: impl std::fmt::Display) -> ExitCode {
    eprintln!("error: {m}");
    ExitCode::from(EXIT_INPUT)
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
    match dtg_synth::calibrate::observe::check_setup(header, &design) {
        Ok(warnings) => {
            for w in warnings {
                eprintln!("warning: {rf}: {w}");
            }
        }
        Err(e) => return fail(format!("{rf}: {e} ({df})")),
    }
    let observed = match dtg_synth::calibrate::observe::observations(&rec) {
        Ok(o) => o,
        Err(e) => return fail(format!("{rf}: {e}")),
    };
    let obs = observed.obs;
    let cal = match calibrate_unit(&obs, &observed.volts_per_response, &design) {
        Ok(c) => c,
        Err(e) => return fail(format!("{rf}: {e}; nothing written")),
    };
    out!("{}", calibration_text(&rf, &df, &design, &obs, &cal));
    let Some(dir) = out else {
        return ExitCode::from(EXIT_OK);
    };
    let text = unit_yaml(&cal, &verified(&cal.fitted_loop(&design)), &rf, &df);
    let fitted = cal.fit.params.representative(&design.controller);
    let nominal = UnitLoop::new(cal.nominal.clone(), &design.controller, None);
    let loops = FitLoops {
        fitted: &fitted,
        nominal: &nominal,
        h_over_ktq: cal.h_over_ktq(),
    };
    let title = format!("{rf}, design {} ({})", design.name, design.gyro.name);
    let report = match fit_report(&title, &obs, &cal.fit, &loops) {
        Ok(r) => r,
        Err(m) => return fail(format!("{}: report: {m}", dir.display())),
    };
    let mut files = vec![("unit.yaml".to_string(), text.into_bytes())];
    files.extend(report.into_iter().map(|(n, b)| (n, b.into_bytes())));
    match write_files_into(dir, &[record_path, design_path], &files) {
        Ok(paths) => {
            for p in paths {
                outln!("wrote {}", p.display());
            }
            ExitCode::from(EXIT_OK)
        }
        Err(e) => fail(e),
    }
}
