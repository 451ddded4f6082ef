//! A record as the calibration fit sees it: per test, the torquer currents per unit bench
//! rate U/(R·w0) with their standard errors, and the checks that the voltages are sines at
//! the stated test frequencies within the noise the record states (docs/calibration.md).

use super::{demodulate, pool_sigma, Demodulated, Observation};
use crate::model::bench_record::{
    HeaderLoop, Record, RecordHeader, ResponseRow, SeriesData, RESPONSE_SIGMA_COLUMNS,
};
use crate::model::bench_sim::sine_fit;
use crate::model::unit::Axis;
use num_complex::Complex64;

/// A sine fit whose residual rms exceeds the noise the record states by more than this
/// factor is refused: the voltage is not a sine at the test frequency (a correct record's
/// residual rms is the stated one within a few percent).
pub const MAX_RESIDUAL_OVER_STATED_NOISE: f64 = 3.0;

/// The observations of a record with what the messages need.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordObservations {
    pub obs: Vec<Observation>,
    /// Per test, R·w0: the voltage of a unit response, V per (A·s/rad).
    pub volts_per_response: Vec<f64>,
}

/// Why a record gives no observations the fit may use.
#[derive(Debug, Clone, PartialEq)]
pub enum ObservationError {
    /// Fewer than 4 samples, or samples that do not span a sine at the test frequency.
    TooFewSamples { test: u32 },
    /// The sine fit of a voltage leaves far more than the stated noise.
    NotASine {
        test: u32,
        axis: Axis,
        freq_hz: f64,
        /// "U_x" or "U_y".
        channel: &'static str,
        residual_rms_v: f64,
        stated_rms_v: f64,
        clipped: bool,
    },
    /// A frequency-response record without [`RESPONSE_SIGMA_COLUMNS`].
    NoStatedUncertainty,
}

impl std::fmt::Display for ObservationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::TooFewSamples { test } => {
                write!(f, "test {test}: too few samples for a sine fit")
            }
            Self::NotASine {
                test,
                axis,
                freq_hz,
                channel,
                residual_rms_v,
                stated_rms_v,
                clipped,
            } => {
                let r = residual_rms_v / stated_rms_v;
                let hint = if (300.0..3000.0).contains(&r) {
                    "voltages in mV? the record's unit is V"
                } else {
                    "is the test's freq_hz the bench's?"
                };
                write!(
                    f,
                    "test {test} (about {}, {freq_hz} Hz): {channel} is not a sine at the test \
                     frequency within the noise the record states: the sine fit leaves \
                     {residual_rms_v:.3e} V rms, {r:.0} times the stated {stated_rms_v:.3e} V \
                     rms (adc.noise_rms_lsb with the test's lsb_v; {hint})",
                    axis.name(),
                )?;
                if *clipped {
                    write!(f, " (the header marks the test clipped)")?;
                }
                Ok(())
            }
            Self::NoStatedUncertainty => write!(
                f,
                "a frequency_response record without the columns {} states no uncertainty of \
                 its amplitudes: the fit could not be judged against the noise (χ²/dof taken \
                 from its own residuals is 1 whatever the fit); add the columns, or \
                 calibrate from the time_series record",
                RESPONSE_SIGMA_COLUMNS.join(", ")
            ),
        }
    }
}

impl std::error::Error for ObservationError {}

/// Rms noise per sample the record states for a test, V: noise_rms_lsb LSB plus the
/// rounding (LSB/√12) when quantised. None when the record states none (noise_rms_lsb 0
/// means unknown, and an unquantised test has no LSB to count it in).
fn stated_noise_rms_v(header: &RecordHeader, test: usize) -> Option<f64> {
    let lsb = header.tests[test].lsb_v?;
    let n = header.adc.noise_rms_lsb;
    if !(n > 0.0) {
        return None;
    }
    let q = if header.adc.quantised {
        1.0 / 12.0
    } else {
        0.0
    };
    Some(lsb * (n * n + q).sqrt())
}

/// Per test of a form (a) record, the sine fits of U_x and U_y at the test frequency, the
/// residual variance pooled over the record in LSB (in V when not quantised:
/// [`pool_sigma`]), each fit checked against the stated noise
/// ([`MAX_RESIDUAL_OVER_STATED_NOISE`]).
pub fn demodulate_series(
    header: &RecordHeader,
    data: &[SeriesData],
) -> Result<Vec<[Demodulated; 2]>, ObservationError> {
    let mut d: Vec<Demodulated> = Vec::new();
    let mut unit = Vec::new();
    for (k, (t, s)) in header.tests.iter().zip(data).enumerate() {
        let omega = std::f64::consts::TAU * t.freq_hz;
        for (u, channel) in [(&s.u_x_v, "U_x"), (&s.u_y_v, "U_y")] {
            let x = demodulate(&s.t_s, u, omega)
                .ok_or(ObservationError::TooFewSamples { test: t.id })?;
            if let Some(stated) = stated_noise_rms_v(header, k) {
                if x.residual_rms > MAX_RESIDUAL_OVER_STATED_NOISE * stated {
                    return Err(ObservationError::NotASine {
                        test: t.id,
                        axis: t.axis,
                        freq_hz: t.freq_hz,
                        channel,
                        residual_rms_v: x.residual_rms,
                        stated_rms_v: stated,
                        clipped: t.clipped,
                    });
                }
            }
            d.push(x);
            unit.push(t.lsb_v.unwrap_or(1.0));
        }
    }
    pool_sigma(&mut d, &unit);
    Ok(d.chunks(2).map(|p| [p[0], p[1]]).collect())
}

/// Standard errors of a test's two amplitudes with a floor for exact records: 1e-12 of the
/// larger amplitude (and 1e-300), V.
fn floored_sigma(pair: &[Demodulated; 2]) -> [f64; 2] {
    let peak = pair.iter().map(|x| x.amplitude.norm()).fold(0.0, f64::max);
    pair.map(|x| x.sigma.max(1e-12 * peak).max(1e-300))
}

/// [`response_rows`]'s standard errors: per test [main, cross], V.
fn series_sigma_v(header: &RecordHeader, data: &[SeriesData]) -> Option<Vec<[f64; 2]>> {
    let d = demodulate_series(header, data).ok()?;
    Some(
        header
            .tests
            .iter()
            .zip(&d)
            .map(|(t, pair)| {
                let s = floored_sigma(pair);
                match t.axis {
                    Axis::X => [s[1], s[0]],
                    Axis::Y => [s[0], s[1]],
                }
            })
            .collect(),
    )
}

/// The observations of a record: per test, the currents per unit bench rate U/(R·w0) and
/// their standard errors. Form (a): [`demodulate_series`]; form (b): its amplitudes and
/// the standard errors of its [`RESPONSE_SIGMA_COLUMNS`] (required: without them there is
/// no noise to judge the fit by).
pub fn observations(rec: &Record) -> Result<RecordObservations, ObservationError> {
    match rec {
        Record::TimeSeries { header, data, .. } => {
            let d = demodulate_series(header, data)?;
            let mut obs = Vec::new();
            let mut volts = Vec::new();
            for (t, pair) in header.tests.iter().zip(&d) {
                let scale = header.resistor_ohm * t.rate_amplitude_dps.to_radians();
                let sigma = floored_sigma(pair);
                obs.push(Observation {
                    axis: t.axis,
                    freq_hz: t.freq_hz,
                    response: pair.map(|x| x.amplitude / scale),
                    sigma: sigma.map(|s| s / scale),
                });
                volts.push(scale);
            }
            Ok(RecordObservations {
                obs,
                volts_per_response: volts,
            })
        }
        Record::FrequencyResponse { header, rows } => {
            let mut obs = Vec::new();
            let mut volts = Vec::new();
            for r in rows {
                let sigma_v = r.sigma_v.ok_or(ObservationError::NoStatedUncertainty)?;
                let scale = header.resistor_ohm * r.rate_amplitude_dps.to_radians();
                let (response, sigma) = row_channels(r, sigma_v);
                obs.push(Observation {
                    axis: r.axis,
                    freq_hz: r.freq_hz,
                    response: response.map(|v| v / scale),
                    sigma: sigma.map(|s| s / scale),
                });
                volts.push(scale);
            }
            Ok(RecordObservations {
                obs,
                volts_per_response: volts,
            })
        }
    }
}

/// A row's complex amplitudes and standard errors in channel order [U_x, U_y], V.
fn row_channels(r: &ResponseRow, sigma_v: [f64; 2]) -> ([Complex64; 2], [f64; 2]) {
    let main = Complex64::from_polar(r.main_amplitude_v, r.main_phase_deg.to_radians());
    let cross = Complex64::from_polar(r.cross_amplitude_v, r.cross_phase_deg.to_radians());
    match r.axis {
        Axis::X => ([cross, main], [sigma_v[1], sigma_v[0]]),
        Axis::Y => ([main, cross], sigma_v),
    }
}

/// A record made for another setup than the design it is calibrated against.
#[derive(Debug, Clone, PartialEq)]
pub enum SetupError {
    /// The loop K, T1, T2 differ (T1, T2 enter the fit).
    Loop { record: [f64; 3], design: [f64; 3] },
    /// The design's controller is not the paper's loop that records carry.
    Structure { design: &'static str },
    /// A value of the nominal gyro differs.
    Gyro {
        field: &'static str,
        record_name: String,
        record: f64,
        design_name: String,
        design: f64,
    },
}

impl std::fmt::Display for SetupError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Loop {
                record: a,
                design: b,
            } => write!(
                f,
                "recorded with the loop K = {}, T1 = {}, T2 = {}; the design has K = {}, \
                 T1 = {}, T2 = {}",
                a[0], a[1], a[2], b[0], b[1], b[2]
            ),
            Self::Structure { design } => write!(
                f,
                "bench records carry the paper's loop K, T1, T2 (pi_double_lag); the design's \
                 controller is {design}"
            ),
            Self::Gyro {
                field,
                record_name,
                record,
                design_name,
                design,
            } => write!(
                f,
                "header: field `gyro.{field}`: the record's gyro {record_name} has {record}, \
                 the design's gyro {design_name} {design}: the record is of another gyro"
            ),
        }
    }
}

impl std::error::Error for SetupError {}

/// A difference that does not stop a calibration but is worth saying.
#[derive(Debug, Clone, PartialEq)]
pub enum SetupWarning {
    /// Same gyro values under another name.
    GyroName { record: String, design: String },
    /// A measuring resistor other than the bench plan's (the design states none).
    Resistor { record_ohm: f64, plan_ohm: f64 },
}

impl std::fmt::Display for SetupWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::GyroName { record, design } => write!(
                f,
                "header: field `gyro.name`: the record's gyro is named {record:?}, the \
                 design's {design:?} (same values)"
            ),
            Self::Resistor {
                record_ohm,
                plan_ohm,
            } => write!(
                f,
                "header: field `resistor_ohm`: {record_ohm} Ω, the bench plan's is \
                 {plan_ohm} Ω (the voltages are read with the record's)"
            ),
        }
    }
}

/// The record's loop and nominal gyro must be the design's (relative 1e-9); a gyro name
/// or a resistor other than the bench plan's only warns.
pub fn check_setup(
    header: &RecordHeader,
    design: &crate::spec::DesignFile,
) -> Result<Vec<SetupWarning>, SetupError> {
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * x.abs().max(y.abs());
    let Some(b) = design.controller.as_pi_double_lag() else {
        return Err(SetupError::Structure {
            design: design.controller.structure().name(),
        });
    };
    let (a, b) = (header.design.lp.params(), HeaderLoop::of(b).params());
    if !a.iter().zip(&b).all(|(&x, &y)| close(x, y)) {
        return Err(SetupError::Loop {
            record: a,
            design: b,
        });
    }
    let (g, d) = (&header.gyro, &design.gyro);
    for (field, x, y) in [
        ("A", g.a, d.a),
        ("H", g.h, d.h),
        (
            "angle_sensor_gain",
            g.angle_sensor_gain,
            d.angle_sensor_gain,
        ),
        ("torquer_gain", g.torquer_gain, d.torquer_gain),
        ("amplifier_gain", g.amplifier_gain, d.amplifier_gain),
    ] {
        if !close(x, y) {
            return Err(SetupError::Gyro {
                field,
                record_name: g.name.clone(),
                record: x,
                design_name: d.name.clone(),
                design: y,
            });
        }
    }
    let mut w = Vec::new();
    if g.name != d.name {
        w.push(SetupWarning::GyroName {
            record: g.name.clone(),
            design: d.name.clone(),
        });
    }
    let plan_ohm = crate::model::bench_plan::BenchOptions::default().resistor_ohm;
    if !close(header.resistor_ohm, plan_ohm) {
        w.push(SetupWarning::Resistor {
            record_ohm: header.resistor_ohm,
            plan_ohm,
        });
    }
    Ok(w)
}

/// Form (b) from form (a): per test, a least-squares sine fit at the test frequency of
/// each voltage ([`sine_fit`]); phases relative to the bench rate w0·cos ωt. The standard
/// errors are those the calibration takes from form (a) ([`demodulate_series`]); none
/// when it refuses the record (then the rows state no uncertainty).
pub fn response_rows(header: &RecordHeader, data: &[SeriesData]) -> Vec<ResponseRow> {
    let sigma = series_sigma_v(header, data);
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
