//! `dtg-synth bench-sim --design DESIGN.yaml --unit UNIT.yaml [--adc NAME] [--seed N]
//! --out RECORD`: simulate the acceptance test of one unit and write its bench
//! record (docs/bench-record.md).
use crate::{input_error, EXIT_INPUT, EXIT_OK};
use dtg_synth::format::record::{self, HeaderAdc, Record, Setup};
use dtg_synth::format::yaml;
use dtg_synth::model::adc::{table2, AdcModule};
use dtg_synth::model::bench_sim::{
    simulate_bench, tests_of_plan, AdcModel, BenchSimOptions, DEFAULT_NOISE_RMS_LSB,
};
use dtg_synth::model::testbench::{bench_plan, BenchOptions};
use dtg_synth::model::unit::UnitLoop;
use dtg_synth::model::RateSensor;
use dtg_synth::report::design::bench::bench_freqs;
use dtg_synth::report::record_text::record_text;
use dtg_synth::util::io::{refuse_overwriting_inputs, write_atomic};
use std::path::PathBuf;
use std::process::ExitCode;

/// Which form of record to write.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum FormArg {
    /// Form (a): the samples as the ADC records them.
    TimeSeries,
    /// Form (b): one row per test, from a sine fit of each voltage at the test frequency.
    FrequencyResponse,
}

/// Options of `bench-sim`.
#[derive(clap::Args, Debug)]
pub(crate) struct BenchSimArgs {
    /// Design file (YAML): gyro, loop, optional compensator and requirements; its bench
    /// plan (test frequencies 1, 2, 5, 10, 20 Hz ... up to the requirement's, within the
    /// bench's 20 Hz, and eq. 6 amplitudes) is what the bench runs.
    #[arg(long, value_name = "DESIGN.yaml")]
    pub(crate) design: PathBuf,
    /// The unit's true parameters (YAML): A, H, angle_sensor_gain, torquer_gain,
    /// optional amplifier_gain; a gain may be a per-channel pair [x, y].
    #[arg(long, value_name = "UNIT.yaml")]
    pub(crate) unit: PathBuf,
    /// ADC module of the paper's Table 2 (L-Card E14-440, ZETLAB 210, QMBox17-16,
    /// USB-1402).
    #[arg(long, value_name = "NAME", default_value = "L-Card E14-440")]
    pub(crate) adc: String,
    /// Seed of the ADC noise (same seed, same bytes).
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub(crate) seed: u64,
    /// The record to write.
    #[arg(long, value_name = "RECORD")]
    pub(crate) out: PathBuf,
    /// Sample rate, Hz (default: the module's; at most the module's, above 2·f of every
    /// test).
    #[arg(long, value_name = "HZ")]
    pub(crate) sample_rate_hz: Option<f64>,
    /// Whole periods recorded per test (1 to 1000).
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub(crate) periods: u32,
    /// Rms of the ADC noise, LSB of the range used (0 to 100).
    #[arg(long, value_name = "LSB", default_value_t = DEFAULT_NOISE_RMS_LSB)]
    pub(crate) noise_lsb: f64,
    /// Measuring resistor R_x = R_y, Ω (1e-3 to 1e9).
    #[arg(long, value_name = "OHM", default_value_t = 100.0)]
    pub(crate) resistor_ohm: f64,
    /// Wanted rate amplitude of the bench plan, °/s (capped by the gyro's range and the
    /// bench's 2°; 1e-3 to 1e6).
    #[arg(long, value_name = "DPS", default_value_t = 10.0)]
    pub(crate) rate_dps: f64,
    /// Record form.
    #[arg(long, value_enum, default_value_t = FormArg::TimeSeries)]
    pub(crate) form: FormArg,
}

fn fail(m: impl std::fmt::Display) -> ExitCode {
    eprintln!("error: {m}");
    ExitCode::from(EXIT_INPUT)
}

/// The Table 2 module called `name` (case, spaces, '-' and '_' ignored).
fn find_adc(name: &str) -> Option<AdcModule> {
    let key = |s: &str| -> String {
        s.chars()
            .filter(|c| !matches!(c, ' ' | '-' | '_'))
            .flat_map(char::to_lowercase)
            .collect()
    };
    table2().into_iter().find(|m| key(&m.name) == key(name))
}

/// An option value outside [lo, hi] (or not finite).
#[derive(Debug)]
struct OptionOutOfRange {
    flag: &'static str,
    lo: f64,
    hi: f64,
    found: f64,
}

impl std::fmt::Display for OptionOutOfRange {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let Self {
            flag,
            lo,
            hi,
            found,
        } = self;
        write!(f, "{flag}: must be in [{lo}, {hi}], found {found}")
    }
}

/// The option values' ranges (finite, positive where physical).
fn check_options(a: &BenchSimArgs) -> Result<(), OptionOutOfRange> {
    let in_range = |flag: &'static str, x: f64, lo: f64, hi: f64| {
        if x.is_finite() && x >= lo && x <= hi {
            Ok(())
        } else {
            Err(OptionOutOfRange {
                flag,
                lo,
                hi,
                found: x,
            })
        }
    };
    in_range("--resistor-ohm", a.resistor_ohm, 1e-3, 1e9)?;
    in_range("--rate-dps", a.rate_dps, 1e-3, 1e6)?;
    in_range("--noise-lsb", a.noise_lsb, 0.0, 100.0)?;
    in_range("--periods", a.periods as f64, 1.0, 1000.0)?;
    if let Some(r) = a.sample_rate_hz {
        in_range("--sample-rate-hz", r, 1.0, 1e9)?;
    }
    Ok(())
}

/// The design's bench plan at the options' resistor, rate and module: (f Hz, γ °) of the
/// points within the bench's range.
fn plan_points(
    design: &dtg_synth::spec::DesignFile,
    a: &BenchSimArgs,
    module: &AdcModule,
) -> Vec<(f64, f64)> {
    let req = design.requirements.clone().unwrap_or_default();
    let bo = BenchOptions {
        resistor_ohm: a.resistor_ohm,
        target_rate_dps: Some(a.rate_dps),
        adcs: vec![module.clone()],
        ..BenchOptions::default()
    };
    let rs = RateSensor::new(design.gyro.clone(), design.controller.clone());
    let plan = bench_plan(&rs, &bench_freqs(&req), &bo);
    plan.points
        .iter()
        .filter(|p| p.within_bench_range)
        .map(|p| (p.freq_hz, p.amplitude_deg))
        .collect()
}

/// A time-series record as form b: its rows, the sine fit of each test.
fn frequency_response_form(rec: Record) -> Record {
    match &rec {
        Record::TimeSeries { header, data, .. } => {
            let rows = dtg_synth::calibrate::observe::response_rows(header, data);
            let mut h = header.clone();
            h.form = record::Form::FrequencyResponse;
            h.tests.clear();
            Record::FrequencyResponse { header: h, rows }
        }
        Record::FrequencyResponse { .. } => rec,
    }
}

pub(crate) fn run_bench_sim(a: &BenchSimArgs) -> ExitCode {
    if let Err(m) = check_options(a) {
        return fail(m);
    }
    if let Err(e) = refuse_overwriting_inputs(&[&a.design, &a.unit], std::slice::from_ref(&a.out)) {
        return fail(e);
    }
    let Some(module) = find_adc(&a.adc) else {
        let names: Vec<String> = table2().into_iter().map(|m| m.name).collect();
        return fail(format!(
            "--adc: unknown module {:?} (Table 2: {})",
            a.adc,
            names.join(", ")
        ));
    };
    let design = match yaml::read_design(&a.design) {
        Ok(d) => d,
        Err(e) => return input_error(&e),
    };
    let lp = match design.paper_loop() {
        Ok(lp) => lp,
        Err(e) => return fail(format!("{}: {e}", a.design.display())),
    };
    let unit = match yaml::read_unit(&a.unit) {
        Ok(u) => u.into_unit(design.gyro.implied_amplifier_gain(lp.k)),
        Err(e) => return input_error(&e),
    };
    let points = plan_points(&design, a, &module);
    let f_max = points.iter().map(|p| p.0).fold(0.0, f64::max);
    let rate = a
        .sample_rate_hz
        .unwrap_or(module.effective_sample_rate_hz());
    if rate > module.effective_sample_rate_hz() || rate <= 2.0 * f_max {
        return fail(format!(
            "--sample-rate-hz: {rate} Hz must be above 2·f = {} Hz and at most the module's \
             {} Hz",
            2.0 * f_max,
            module.effective_sample_rate_hz()
        ));
    }
    let ul = UnitLoop::new(unit.clone(), &design.controller, design.compensator.clone());
    let adc = AdcModel {
        module: module.clone(),
        sample_rate_hz: rate,
        quantise: true,
        noise_rms_lsb: a.noise_lsb,
    };
    let opts = BenchSimOptions {
        resistor_ohm: a.resistor_ohm,
        record_periods: a.periods,
        seed: a.seed,
        ..BenchSimOptions::default()
    };
    let tests = match simulate_bench(&ul, &tests_of_plan(&points), &adc, &opts) {
        Ok(t) => t,
        Err(e) => return fail(format!("{}: {e}", a.unit.display())),
    };
    let setup = Setup {
        gyro: &design.gyro,
        design_name: &design.name,
        lp: &lp,
        compensator: design.compensator.as_ref(),
        resistor_ohm: a.resistor_ohm,
        adc: HeaderAdc {
            name: module.name.clone(),
            bits: module.bits,
            sample_rate_hz: rate,
            quantised: true,
            noise_rms_lsb: a.noise_lsb,
        },
        seed: Some(a.seed),
        unit: Some(&unit),
    };
    let mut rec = record::time_series_record(&setup, &tests);
    if a.form == FormArg::FrequencyResponse {
        rec = frequency_response_form(rec);
    }
    let text = record::write_record(&rec);
    if let Err(e) = write_atomic(&a.out, text.as_bytes()) {
        return fail(format!("{}: cannot write: {e}", a.out.display()));
    }
    let samples: usize = tests.iter().map(|t| t.t_s.len()).sum();
    outln!(
        "wrote {} ({} tests about x and y at {} Hz, {samples} samples at {rate} Hz)",
        a.out.display(),
        tests.len(),
        points
            .iter()
            .map(|p| p.0.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );
    ExitCode::from(EXIT_OK)
}

/// `dtg-synth bench-record RECORD`: read and check a bench record; print one line per test
/// (form a: the sine fit of each voltage at the test frequency; form b: its rows).
pub(crate) fn run_bench_record(path: &std::path::Path) -> ExitCode {
    let rec = match record::read_record(path) {
        Ok(r) => r,
        Err(e) => return fail(e),
    };
    out!("{}", record_text(&path.display().to_string(), &rec));
    ExitCode::from(EXIT_OK)
}
