//! Bench records (docs/bench-record.md): what an acceptance test of one unit leaves
//! behind, in two forms: (a) `time_series`, the samples as the ADC records them (bench
//! angle or rate, the voltages on R_x and R_y); (b) `frequency_response`, one row per test
//! (frequency, main and cross voltage amplitude and phase). The data and its header; the
//! text (CSV under a JSON header) is `format::record`'s.

use crate::model::bench_sim::SimTest;
use crate::model::unit::{Axis, Unit};
use crate::model::{Compensator, Gyro, LoopParams};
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
