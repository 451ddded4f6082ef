//! `dtg-synth report DESIGN [--out DIR] [--adc FILE] ...`: report.md, report.html and the
//! SVG figures of a design file, from the file alone.
use crate::args::{check_option, REPORT_RANGES};
use crate::{guarded, input_error, EXIT_INPUT, EXIT_NOT_MET, EXIT_OK};
use dtg_synth::{format::yaml, report};
use std::path::Path;
use std::process::ExitCode;

pub(crate) fn run_report(
    design: &Path,
    out: Option<&Path>,
    adc: Option<&Path>,
    resistor_ohm: f64,
    rate_dps: f64,
) -> ExitCode {
    for (flag, x) in [("--resistor-ohm", resistor_ohm), ("--rate-dps", rate_dps)] {
        if let Err(m) = check_option(REPORT_RANGES, flag, x) {
            eprintln!("error: {flag}: {m}");
            return ExitCode::from(EXIT_INPUT);
        }
    }
    let mut opts = report::ReportOptions {
        resistor_ohm,
        rate_dps,
        ..Default::default()
    };
    if let Some(f) = adc {
        match yaml::read_adcs(f) {
            Ok(list) => {
                opts.extra_adcs = list;
                opts.adc_source = Some(f.display().to_string());
            }
            Err(e) => return input_error(&e),
        }
    }
    let name = design.display().to_string();
    let d = design.to_path_buf();
    let o = out.map(|p| p.to_path_buf());
    let a = adc.map(|p| p.to_path_buf());
    let r = guarded(&name, move || {
        let extra: Vec<&Path> = a.as_deref().into_iter().collect();
        dtg_synth::output::write_design_report(&d, o.as_deref(), &opts, &extra)
    });
    match r {
        Ok(Ok((files, met))) => {
            for f in files {
                outln!("wrote {}", f.display());
            }
            ExitCode::from(if met { EXIT_OK } else { EXIT_NOT_MET })
        }
        Ok(Err(e)) => {
            eprintln!("error: {e}");
            ExitCode::from(EXIT_INPUT)
        }
        Err(e) => input_error(&e),
    }
}
