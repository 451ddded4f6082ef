//! Bench records (issue 15; docs/bench-record.md): what an acceptance test of one unit
//! leaves behind, as CSV under a JSON header in `#` comment lines, in two forms:
//! (a) `time_series`, the samples as the ADC records them (bench angle or rate, the
//! voltages on R_x and R_y); (b) `frequency_response`, one row per test (frequency, main and
//! cross voltage amplitude and phase). Writers give the same bytes for the same record;
//! readers name file, line and column of every error.

mod observe;
mod read;

pub use observe::{
    check_setup, demodulate_series, observations, ObservationError, RecordObservations, SetupError,
    SetupWarning, MAX_RESIDUAL_OVER_STATED_NOISE,
};
pub use read::{parse_record, read_record, MAX_RECORD_BYTES};

use crate::model::bench_sim::{sine_fit, SimTest};
use crate::model::unit::{Axis, Unit};
use crate::model::{Compensator, Gyro, LoopParams};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// The `format` value of every record.
pub const FORMAT_NAME: &str = "dtg-synth bench record";
/// The version this crate writes and reads.
pub const FORMAT_VERSION: u32 = 1;
/// Columns of form (a) with the bench angle (or `rate_dps` in place of `angle_deg`).
pub const SERIES_COLUMNS: [&str; 5] = ["test", "t_s", "angle_deg", "u_x_v", "u_y_v"];
/// Columns of form (b).
pub const RESPONSE_COLUMNS: [&str; 7] = [
    "axis",
    "freq_hz",
    "rate_amplitude_dps",
    "main_amplitude_v",
    "main_phase_deg",
    "cross_amplitude_v",
    "cross_phase_deg",
];

/// Optional columns of form (b) after [`RESPONSE_COLUMNS`]: the standard error of the real
/// and of the imaginary part of the main and of the cross complex amplitude, V.
pub const RESPONSE_SIGMA_COLUMNS: [&str; 2] = ["main_sigma_v", "cross_sigma_v"];

/// The two forms of a record.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Form {
    TimeSeries,
    FrequencyResponse,
}

/// The nominal gyro the design was made for (Table 1 fields).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeaderGyro {
    pub name: String,
    #[serde(rename = "A")]
    pub a: f64,
    #[serde(rename = "H")]
    pub h: f64,
    pub angle_sensor_gain: f64,
    pub torquer_gain: f64,
    pub amplifier_gain: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rate_range_dps: Option<f64>,
}

/// The loop K, T1, T2 of the design.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeaderLoop {
    #[serde(rename = "K")]
    pub k: f64,
    #[serde(rename = "T1")]
    pub t1: f64,
    #[serde(rename = "T2")]
    pub t2: f64,
}

impl HeaderLoop {
    /// The paper's loop as the header writes it.
    pub fn of(lp: crate::model::LoopParams) -> Self {
        let p = crate::model::Controller::from(lp).params();
        Self {
            k: p[0],
            t1: p[1],
            t2: p[2],
        }
    }

    /// K, T1, T2.
    pub fn params(&self) -> [f64; 3] {
        let Self { k, t1, t2 } = *self;
        [k, t1, t2]
    }
}

/// The design under test: name, loop and (software) compensator.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeaderDesign {
    pub name: String,
    #[serde(rename = "loop")]
    pub lp: HeaderLoop,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub compensator: Option<HeaderCompensator>,
}

/// C(s) = num/den, descending powers of s.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeaderCompensator {
    pub num: Vec<f64>,
    pub den: Vec<f64>,
}

/// The ADC as used for the record.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeaderAdc {
    pub name: String,
    pub bits: u32,
    pub sample_rate_hz: f64,
    /// Samples rounded to the LSB of the range used.
    pub quantised: bool,
    /// Rms of the added noise, LSB (0 for a real record: unknown, or give an estimate).
    pub noise_rms_lsb: f64,
}

/// The true parameters of a simulated unit (absent in a real record): for checking a
/// calibration against the truth.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeaderUnit {
    pub name: String,
    #[serde(rename = "A")]
    pub a: f64,
    #[serde(rename = "H")]
    pub h: f64,
    pub angle_sensor_gain: [f64; 2],
    pub amplifier_gain: [f64; 2],
    pub torquer_gain: [f64; 2],
}

/// One test of a form (a) record: oscillation γ·sin(2πf t) about `axis`, recorded from
/// `t_start_s` (a whole number of periods after the start) in `samples` rows.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeaderTest {
    /// 1, 2, ... in the order of the rows.
    pub id: u32,
    pub axis: Axis,
    pub freq_hz: f64,
    /// γ, °.
    pub amplitude_deg: f64,
    /// w0 = γ·ω, °/s (eq. 5).
    pub rate_amplitude_dps: f64,
    pub t_start_s: f64,
    pub samples: u64,
    /// ADC range used, ± V (absent: not quantised).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub range_v: Option<f64>,
    /// LSB of that range, 2·range/2^bits, V.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lsb_v: Option<f64>,
    /// No range held the signal: samples saturate at the range ends.
    #[serde(default)]
    pub clipped: bool,
}

/// The JSON header of a record (both forms; `tests` only in form (a)).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RecordHeader {
    pub format: String,
    pub version: u32,
    pub form: Form,
    pub gyro: HeaderGyro,
    pub design: HeaderDesign,
    /// Measuring resistors R_x = R_y, Ω.
    pub resistor_ohm: f64,
    pub adc: HeaderAdc,
    /// Seed of a simulated record's noise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub simulated_unit: Option<HeaderUnit>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub tests: Vec<HeaderTest>,
}

/// The bench quantity of form (a)'s third column.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BenchColumn {
    /// `angle_deg`: the bench angle γ·sin ωt, °.
    AngleDeg,
    /// `rate_dps`: the bench rate γω·cos ωt, °/s.
    RateDps,
}

/// Samples of one test of form (a).
#[derive(Debug, Clone, PartialEq)]
pub struct SeriesData {
    pub t_s: Vec<f64>,
    /// The bench column (angle or rate, see [`BenchColumn`]).
    pub bench: Vec<f64>,
    pub u_x_v: Vec<f64>,
    pub u_y_v: Vec<f64>,
}

/// One row of form (b): voltage amplitudes and phases (relative to the bench rate
/// w0·cos ωt) on the resistor of the main channel (the one measuring the rate about the
/// test axis: U_y for a test about x, as w_x_meas = −K_tq,y·J_y/H) and of the cross one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResponseRow {
    pub axis: Axis,
    pub freq_hz: f64,
    pub rate_amplitude_dps: f64,
    pub main_amplitude_v: f64,
    pub main_phase_deg: f64,
    pub cross_amplitude_v: f64,
    pub cross_phase_deg: f64,
    /// [main, cross]: standard error of the real and of the imaginary part of each complex
    /// amplitude, V ([`RESPONSE_SIGMA_COLUMNS`]; None: the record states none).
    pub sigma_v: Option<[f64; 2]>,
}

/// A record read or to be written.
#[derive(Debug, Clone, PartialEq)]
pub enum Record {
    TimeSeries {
        header: RecordHeader,
        bench_column: BenchColumn,
        /// Same order and length as `header.tests`.
        data: Vec<SeriesData>,
    },
    FrequencyResponse {
        header: RecordHeader,
        rows: Vec<ResponseRow>,
    },
}

/// An error in a record: file, 1-based line and column where known, and what.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordError {
    pub file: String,
    pub line: Option<usize>,
    pub column: Option<usize>,
    pub message: String,
}

impl std::fmt::Display for RecordError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(l) = self.line {
            write!(f, ":{l}")?;
            if let Some(c) = self.column {
                write!(f, ":{c}")?;
            }
        }
        write!(f, ": {}", self.message)
    }
}

impl std::error::Error for RecordError {}

/// The header fields that describe the setup, from the model's values.
pub struct Setup<'a> {
    pub gyro: &'a Gyro,
    pub design_name: &'a str,
    pub lp: &'a LoopParams,
    pub compensator: Option<&'a Compensator>,
    pub resistor_ohm: f64,
    pub adc: HeaderAdc,
    pub seed: Option<u64>,
    pub unit: Option<&'a Unit>,
}

/// A header for `form` from the setup (no tests yet).
pub fn header(setup: &Setup, form: Form) -> RecordHeader {
    let g = setup.gyro;
    RecordHeader {
        format: FORMAT_NAME.to_string(),
        version: FORMAT_VERSION,
        form,
        gyro: HeaderGyro {
            name: g.name.clone(),
            a: g.a,
            h: g.h,
            angle_sensor_gain: g.angle_sensor_gain,
            torquer_gain: g.torquer_gain,
            amplifier_gain: g.amplifier_gain,
            rate_range_dps: g.rate_range_dps,
        },
        design: HeaderDesign {
            name: setup.design_name.to_string(),
            lp: HeaderLoop::of(*setup.lp),
            compensator: setup.compensator.map(|c| HeaderCompensator {
                num: c.num.clone(),
                den: c.den.clone(),
            }),
        },
        resistor_ohm: setup.resistor_ohm,
        adc: setup.adc.clone(),
        seed: setup.seed,
        simulated_unit: setup.unit.map(|u| HeaderUnit {
            name: u.name.clone(),
            a: u.a,
            h: u.h,
            angle_sensor_gain: u.angle_sensor_gain,
            amplifier_gain: u.amplifier_gain,
            torquer_gain: u.torquer_gain,
        }),
        tests: Vec::new(),
    }
}

/// A form (a) record of simulated tests (ids 1, 2, ... in order).
pub fn time_series_record(setup: &Setup, tests: &[SimTest]) -> Record {
    let mut h = header(setup, Form::TimeSeries);
    h.tests = tests
        .iter()
        .enumerate()
        .map(|(i, t)| HeaderTest {
            id: i as u32 + 1,
            axis: t.test.axis,
            freq_hz: t.test.freq_hz,
            amplitude_deg: t.test.amplitude_deg,
            rate_amplitude_dps: t.test.rate_amplitude_dps(),
            t_start_s: t.t_start_s,
            samples: t.t_s.len() as u64,
            range_v: t.range.map(|r| r.range_v),
            lsb_v: t.range.map(|r| r.lsb_v),
            clipped: t.range.is_some_and(|r| r.clipped),
        })
        .collect();
    let data = tests
        .iter()
        .map(|t| SeriesData {
            t_s: t.t_s.clone(),
            bench: t.angle_deg.clone(),
            u_x_v: t.u_x_v.clone(),
            u_y_v: t.u_y_v.clone(),
        })
        .collect();
    Record::TimeSeries {
        header: h,
        bench_column: BenchColumn::AngleDeg,
        data,
    }
}

/// Form (b) from form (a): per test, a least-squares sine fit at the test frequency of
/// each voltage ([`sine_fit`]); phases relative to the bench rate w0·cos ωt. The standard
/// errors are those the calibration takes from form (a) ([`demodulate_series`]); none
/// when it refuses the record (then the rows state no uncertainty).
pub fn response_rows(header: &RecordHeader, data: &[SeriesData]) -> Vec<ResponseRow> {
    let sigma = observe::series_sigma_v(header, data);
    header
        .tests
        .iter()
        .zip(data)
        .enumerate()
        .map(|(k, (t, d))| {
            let omega = std::f64::consts::TAU * t.freq_hz;
            let (px, _) = sine_fit(&d.t_s, &d.u_x_v, omega);
            let (py, _) = sine_fit(&d.t_s, &d.u_y_v, omega);
            let (main, cross) = match t.axis {
                Axis::X => (py, px),
                Axis::Y => (px, py),
            };
            let deg = |p: Complex64| p.arg().to_degrees();
            ResponseRow {
                axis: t.axis,
                freq_hz: t.freq_hz,
                rate_amplitude_dps: t.rate_amplitude_dps,
                main_amplitude_v: main.norm(),
                main_phase_deg: deg(main),
                cross_amplitude_v: cross.norm(),
                cross_phase_deg: deg(cross),
                sigma_v: sigma.as_ref().map(|s| s[k]),
            }
        })
        .collect()
}

/// The text of a record: the header as pretty JSON in `# ` lines, the column line, rows.
/// Numbers are written in Rust's shortest round-trip form, so reading gives the same values.
pub fn write_record(rec: &Record) -> String {
    let (h, body) = match rec {
        Record::TimeSeries {
            header,
            bench_column,
            data,
        } => (header, series_body(header, *bench_column, data)),
        Record::FrequencyResponse { header, rows } => (header, response_body(rows)),
    };
    let json = serde_json::to_string_pretty(h).expect("header is plain data");
    let mut out = String::with_capacity(json.len() + body.len() + 64);
    for l in json.lines() {
        out.push_str("# ");
        out.push_str(l);
        out.push('\n');
    }
    out.push_str(&body);
    out
}

fn series_body(h: &RecordHeader, col: BenchColumn, data: &[SeriesData]) -> String {
    use std::fmt::Write;
    let mut cols = SERIES_COLUMNS;
    if col == BenchColumn::RateDps {
        cols[2] = "rate_dps";
    }
    let rows: usize = data.iter().map(|d| d.t_s.len()).sum();
    let mut s = String::with_capacity(64 + rows * 64);
    s.push_str(&cols.join(","));
    s.push('\n');
    for (t, d) in h.tests.iter().zip(data) {
        for i in 0..d.t_s.len() {
            let _ = writeln!(
                s,
                "{},{},{},{},{}",
                t.id, d.t_s[i], d.bench[i], d.u_x_v[i], d.u_y_v[i]
            );
        }
    }
    s
}

/// Form (b)'s rows; with [`RESPONSE_SIGMA_COLUMNS`] when every row has its standard errors.
fn response_body(rows: &[ResponseRow]) -> String {
    use std::fmt::Write;
    let with_sigma = rows.iter().all(|r| r.sigma_v.is_some());
    let mut cols = RESPONSE_COLUMNS.to_vec();
    if with_sigma {
        cols.extend(RESPONSE_SIGMA_COLUMNS);
    }
    let mut s = cols.join(",");
    s.push('\n');
    for r in rows {
        let _ = write!(
            s,
            "{},{},{},{},{},{},{}",
            r.axis.name(),
            r.freq_hz,
            r.rate_amplitude_dps,
            r.main_amplitude_v,
            r.main_phase_deg,
            r.cross_amplitude_v,
            r.cross_phase_deg
        );
        if let (true, Some([m, c])) = (with_sigma, r.sigma_v) {
            let _ = write!(s, ",{m},{c}");
        }
        s.push('\n');
    }
    s
}
