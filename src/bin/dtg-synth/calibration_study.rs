//! `dtg-synth calibration-study [--out DIR]`: the closed-loop calibration study
//! (coverage of the fitted intervals with the Table 2 modules, unit-specific against fixed
//! compensators, ADC-resolution sweep), written as README.md, CSV and SVG into DIR.
use crate::{input_error, EXIT_INPUT, EXIT_OK};
use dtg_synth::calibrate::study::{run_study, StudyConfig};
use dtg_synth::format::yaml;
use dtg_synth::model::testbench::{bench_plan, BenchOptions};
use dtg_synth::model::RateSensor;
use dtg_synth::report::{bench_freqs, calibration};
use dtg_synth::spec::DesignFile;
use std::path::PathBuf;
use std::process::ExitCode;

/// Default design files of the study.
const NOMINAL_DESIGN: &str = "results/mg4_comp/design.yaml";
const ROBUST_DESIGN: &str = "results/mg4_robust/design.yaml";

/// Options of `calibration-study`.
#[derive(clap::Args, Debug)]
pub(crate) struct CalibrationStudyArgs {
    /// Output directory (created if missing; every file written atomically).
    #[arg(long, value_name = "DIR", default_value = "results/calibration")]
    pub(crate) out: PathBuf,
    /// The design whose compensator was designed on the nominal gyro (its loop is also the
    /// one of the coverage and resolution parts).
    #[arg(long, value_name = "DESIGN.yaml", default_value = NOMINAL_DESIGN)]
    pub(crate) nominal_design: PathBuf,
    /// The design whose loop and compensator were designed over the tolerance box.
    #[arg(long, value_name = "DESIGN.yaml", default_value = ROBUST_DESIGN)]
    pub(crate) robust_design: PathBuf,
}

/// The design's bench plan as bench-sim runs it: (f Hz, γ °) within the bench's range, at
/// the default 10 °/s.
fn plan_points(d: &DesignFile) -> Vec<(f64, f64)> {
    let req = d.requirements.clone().unwrap_or_default();
    let bo = BenchOptions {
        target_rate_dps: Some(10.0),
        ..BenchOptions::default()
    };
    let rs = RateSensor::new(d.gyro.clone(), d.controller.clone());
    bench_plan(&rs, &bench_freqs(&req), &bo)
        .points
        .iter()
        .filter(|p| p.within_bench_range)
        .map(|p| (p.freq_hz, p.amplitude_deg))
        .collect()
}

pub(crate) fn run_calibration_study(a: &CalibrationStudyArgs) -> ExitCode {
    let read = |p: &PathBuf| yaml::read_design(p);
    let (nominal, robust) = match (read(&a.nominal_design), read(&a.robust_design)) {
        (Ok(n), Ok(r)) => (n, r),
        (Err(e), _) | (_, Err(e)) => return input_error(&e),
    };
    for (d, p) in [(&nominal, &a.nominal_design), (&robust, &a.robust_design)] {
        if let Err(e) = d.paper_loop() {
            eprintln!("error: {}: {e}", p.display());
            return ExitCode::from(EXIT_INPUT);
        }
        if d.compensator.is_none() {
            eprintln!(
                "error: {}: the design has no compensator to compare with",
                p.display()
            );
            return ExitCode::from(EXIT_INPUT);
        }
    }
    let outputs: Vec<PathBuf> = calibration::FILES.iter().map(|n| a.out.join(n)).collect();
    let inputs = [a.nominal_design.as_path(), a.robust_design.as_path()];
    if let Err(e) = dtg_synth::util::io::refuse_overwriting_inputs(&inputs, &outputs) {
        eprintln!("error: {e}");
        return ExitCode::from(EXIT_INPUT);
    }
    let points = plan_points(&nominal);
    let study = run_study(&nominal, &robust, &points, &StudyConfig::default());
    let mut command = String::from("dtg-synth calibration-study");
    if a.nominal_design.as_path() != std::path::Path::new(NOMINAL_DESIGN)
        || a.robust_design.as_path() != std::path::Path::new(ROBUST_DESIGN)
    {
        command += &format!(
            " --nominal-design {} --robust-design {}",
            a.nominal_design.display(),
            a.robust_design.display()
        );
    }
    match calibration::write(&study, &a.out, &command) {
        Ok(files) => {
            for f in files {
                outln!("wrote {}", f.display());
            }
            ExitCode::from(EXIT_OK)
        }
        Err(e) => {
            eprintln!("error: {}: {e}", a.out.display());
            ExitCode::from(EXIT_INPUT)
        }
    }
}
