//! The bench plan (paper, eqs. 5-6, conclusions): for a loop and a list of frequencies, the
//! set rate amplitude (eqs. 5-6 and the bench's 2° limit), the expected main and cross
//! voltages on the measuring resistor, the ADC resolution they require (U ≥ 100·U_min for
//! 1 %) and which Table 2 modules qualify. [`paper_cross_voltage_v`] is the paper's closed
//! form of the cross voltage, written independently of [`RateSensor::channels_hz`].

use super::adc::{lsb_mv, table2, AdcModule};
use crate::model::{Controller, Gyro, RateSensor};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Options of [`bench_plan`]; `Default` is the paper's bench.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BenchOptions {
    /// Measuring resistor R_x = R_y, Ω (100 Ω in the paper).
    pub resistor_ohm: f64,
    /// Bench angular amplitude limit, ° (2°).
    pub bench_amplitude_limit_deg: f64,
    /// Highest bench frequency, Hz (20 Hz); points above are computed but flagged.
    pub bench_max_freq_hz: f64,
    /// Wanted rate amplitude, °/s; None: the gyro's range, or 10 °/s without one.
    pub target_rate_dps: Option<f64>,
    /// Relative measurement error, % (1 % ⇒ U ≥ 100·U_min).
    pub relative_error_pct: f64,
    /// The paper's recommended ADC conversion rate, Hz (200 kHz, conclusions);
    /// reported separately, qualification uses 2·f (Nyquist).
    pub recommended_sample_rate_hz: f64,
    /// ADC modules to qualify (Table 2).
    pub adcs: Vec<AdcModule>,
}

impl Default for BenchOptions {
    fn default() -> Self {
        Self {
            resistor_ohm: 100.0,
            bench_amplitude_limit_deg: 2.0,
            bench_max_freq_hz: 20.0,
            target_rate_dps: None,
            relative_error_pct: 1.0,
            recommended_sample_rate_hz: 200e3,
            adcs: table2(),
        }
    }
}

/// Which limit set the rate amplitude w_x0.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RateLimit {
    /// The wanted rate (`target_rate_dps`).
    Target,
    /// The gyro's measuring range (eq. 6: γ ≤ w_max/ω).
    GyroRange,
    /// The bench amplitude (γ ≤ 2°).
    BenchAmplitude,
}

/// How one ADC module fares against a requirement.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModuleQualification {
    pub name: String,
    /// Smallest range holding the peak voltage, ± V (None: the peak exceeds all ranges).
    pub range_v: Option<f64>,
    /// Printed resolution in that range, mV (used for qualification).
    pub resolution_mv: Option<f64>,
    /// 2·range/2^bits in that range, mV.
    pub computed_resolution_mv: Option<f64>,
    /// Sample rate used, Hz (see [`AdcModule::effective_sample_rate_hz`]).
    pub sample_rate_hz: f64,
    /// Printed resolution ≤ U_min.
    pub resolution_ok: bool,
    /// Sample rate ≥ 2·f.
    pub sample_rate_ok: bool,
    /// Sample rate ≥ the paper's recommended 200 kHz.
    pub meets_recommended_sample_rate: bool,
    /// Range found, resolution_ok and sample_rate_ok.
    pub qualifies: bool,
}

/// One frequency of the plan. Rates are amplitudes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BenchPoint {
    pub freq_hz: f64,
    pub omega_rad_s: f64,
    /// freq_hz ≤ bench_max_freq_hz.
    pub within_bench_range: bool,
    /// Set rate amplitude w_x0 = min(target, w_max, γ_bench·ω), °/s (eq. 5).
    pub rate_amplitude_dps: f64,
    pub rate_limit: RateLimit,
    /// Angular amplitude γ = w_x0/ω, ° (eq. 5-6).
    pub amplitude_deg: f64,
    /// |w_x_meas/w_x| (eq. 4).
    pub main_gain: f64,
    /// |w_y_meas/w_x| (eq. 4).
    pub cross_gain: f64,
    pub main_rate_dps: f64,
    pub cross_rate_dps: f64,
    /// Cross error relative to the set rate, %.
    pub cross_error_pct: f64,
    /// Torquer currents J = H·|w_meas|/K_tq (w in rad/s), A.
    pub main_current_a: f64,
    pub cross_current_a: f64,
    /// U = R·J, V.
    pub main_voltage_v: f64,
    pub cross_voltage_v: f64,
    /// max(U_main, U_cross), V: what the ADC range must hold.
    pub peak_voltage_v: f64,
    /// U_min = U_cross·Δ/100 (Δ = relative_error_pct), mV.
    pub required_resolution_mv: f64,
    /// 2·f, Hz.
    pub required_sample_rate_hz: f64,
    pub modules: Vec<ModuleQualification>,
}

/// Whole-test requirement: one range per module for all frequencies.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BenchSummary {
    /// Frequency of the smallest cross voltage, Hz.
    pub worst_case_freq_hz: Option<f64>,
    /// Smallest cross voltage over the frequencies, V.
    pub min_cross_voltage_v: Option<f64>,
    /// U_min from it, mV.
    pub required_resolution_mv: Option<f64>,
    /// Largest peak voltage over the frequencies, V.
    pub max_peak_voltage_v: Option<f64>,
    /// 2·(highest frequency), Hz.
    pub required_sample_rate_hz: f64,
    /// The paper's 200 kHz recommendation, Hz.
    pub recommended_sample_rate_hz: f64,
    /// Every module: smallest range holding the largest peak, resolution vs the
    /// summary's U_min, sample rate vs 2·f_max.
    pub modules: Vec<ModuleQualification>,
    /// The qualifying modules with their chosen range: (name, ± V).
    pub qualifying: Vec<(String, f64)>,
}

/// The plan of [`bench_plan`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BenchPlan {
    pub gyro: String,
    pub resistor_ohm: f64,
    /// The wanted rate amplitude used, °/s.
    pub target_rate_dps: f64,
    /// The gyro's range w_max, °/s (None: no eq. 6 limit).
    pub rate_range_dps: Option<f64>,
    pub points: Vec<BenchPoint>,
    /// Frequencies skipped: ≤ 0 or not finite (no oscillation to set).
    pub skipped_freqs_hz: Vec<f64>,
    pub summary: BenchSummary,
}

/// One module against one requirement: the smallest range holding `peak_v`, its printed
/// resolution against `required_mv`, its sample rate against `required_rate_hz`.
fn qualify(
    adc: &AdcModule,
    peak_v: f64,
    required_mv: f64,
    required_rate_hz: f64,
    recommended_rate_hz: f64,
) -> ModuleQualification {
    let idx = adc.smallest_range_for(peak_v);
    let range_v = idx.map(|i| adc.ranges_v[i]);
    let resolution_mv = idx.and_then(|i| adc.resolution_mv.get(i).copied());
    let computed_resolution_mv = range_v.map(|r| lsb_mv(r, adc.bits));
    let sample_rate_hz = adc.effective_sample_rate_hz();
    let resolution_ok = resolution_mv.is_some_and(|r| r <= required_mv);
    let sample_rate_ok = sample_rate_hz >= required_rate_hz;
    ModuleQualification {
        name: adc.name.clone(),
        range_v,
        resolution_mv,
        computed_resolution_mv,
        sample_rate_hz,
        resolution_ok,
        sample_rate_ok,
        meets_recommended_sample_rate: sample_rate_hz >= recommended_rate_hz,
        qualifies: range_v.is_some() && resolution_ok && sample_rate_ok,
    }
}

/// The bench plan of the paper's second half for a loop `rs` at `freqs_hz`.
///
/// Per frequency f (ω = 2πf): w_x0 = min(target, w_max, γ_bench·ω) (eqs. 5-6 and the
/// bench's 2°), γ = w_x0/ω; main and cross rates |main|·w_x0, |cross|·w_x0 from
/// [`RateSensor::channels_hz`] (eq. 4); currents J = H·|w_meas|/K_tq; U = R·J;
/// U_min = U_cross·Δ/100; ADC qualification as in [`ModuleQualification`].
/// Frequencies ≤ 0 or non-finite are skipped and listed in `skipped_freqs_hz`.
/// A gyro without range (or a non-positive one) has no eq. 6 limit.
pub fn bench_plan(rs: &RateSensor, freqs_hz: &[f64], opts: &BenchOptions) -> BenchPlan {
    let gyro = &rs.gyro;
    let range = gyro.rate_range_dps.filter(|r| *r > 0.0 && r.is_finite());
    let target = opts.target_rate_dps.or(gyro.rate_range_dps).unwrap_or(10.0);
    let w_max = range.unwrap_or(f64::INFINITY);
    let mut points = Vec::new();
    let mut skipped = Vec::new();
    for &f in freqs_hz {
        if !(f.is_finite() && f > 0.0) {
            skipped.push(f);
            continue;
        }
        points.push(bench_point(rs, f, target, w_max, opts));
    }
    BenchPlan {
        gyro: gyro.name.clone(),
        resistor_ohm: opts.resistor_ohm,
        target_rate_dps: target,
        rate_range_dps: range,
        summary: summarize(&points, opts),
        points,
        skipped_freqs_hz: skipped,
    }
}

/// Rate amplitude w_x0 = min(target, w_max, γ_bench·ω), °/s, and which limit set it
/// (eqs. 5-6; on a tie the earlier limit stays).
fn rate_amplitude(target_dps: f64, w_max_dps: f64, bench_dps: f64) -> (f64, RateLimit) {
    let (mut w0, mut limit) = (target_dps, RateLimit::Target);
    if w_max_dps < w0 {
        (w0, limit) = (w_max_dps, RateLimit::GyroRange);
    }
    if bench_dps < w0 {
        (w0, limit) = (bench_dps, RateLimit::BenchAmplitude);
    }
    (w0, limit)
}

/// One frequency f > 0 of the plan: rate amplitude, channel gains (eq. 4), torquer
/// currents, voltages on the resistor, the ADC requirement and every module's fit.
fn bench_point(
    rs: &RateSensor,
    f: f64,
    target: f64,
    w_max: f64,
    opts: &BenchOptions,
) -> BenchPoint {
    let r_ohm = opts.resistor_ohm;
    let h_over_ktq = rs.gyro.h / rs.gyro.torquer_gain;
    let omega = 2.0 * PI * f;
    let bench_dps = opts.bench_amplitude_limit_deg * omega;
    let (w0, limit) = rate_amplitude(target, w_max, bench_dps);
    let ch = rs.channels_hz(f);
    let (main_gain, cross_gain) = (ch.main.norm(), ch.cross.norm());
    let w0_rad = w0.to_radians();
    let main_current_a = h_over_ktq * main_gain * w0_rad;
    let cross_current_a = h_over_ktq * cross_gain * w0_rad;
    let main_voltage_v = r_ohm * main_current_a;
    let cross_voltage_v = r_ohm * cross_current_a;
    let peak_voltage_v = main_voltage_v.max(cross_voltage_v);
    let required_resolution_mv = cross_voltage_v * opts.relative_error_pct / 100.0 * 1e3;
    let required_sample_rate_hz = 2.0 * f;
    let modules = qualify_all(
        opts,
        peak_voltage_v,
        required_resolution_mv,
        required_sample_rate_hz,
    );
    BenchPoint {
        freq_hz: f,
        omega_rad_s: omega,
        within_bench_range: f <= opts.bench_max_freq_hz,
        rate_amplitude_dps: w0,
        rate_limit: limit,
        amplitude_deg: w0 / omega,
        main_gain,
        cross_gain,
        main_rate_dps: main_gain * w0,
        cross_rate_dps: cross_gain * w0,
        cross_error_pct: cross_gain * 100.0,
        main_current_a,
        cross_current_a,
        main_voltage_v,
        cross_voltage_v,
        peak_voltage_v,
        required_resolution_mv,
        required_sample_rate_hz,
        modules,
    }
}

/// Every module of `opts.adcs` against one requirement.
fn qualify_all(
    opts: &BenchOptions,
    peak_v: f64,
    required_mv: f64,
    required_rate_hz: f64,
) -> Vec<ModuleQualification> {
    opts.adcs
        .iter()
        .map(|a| {
            qualify(
                a,
                peak_v,
                required_mv,
                required_rate_hz,
                opts.recommended_sample_rate_hz,
            )
        })
        .collect()
}

/// The whole-test requirement: U_min from the smallest cross voltage, the range from the
/// largest peak, the sample rate from the highest frequency; the modules that meet all.
fn summarize(points: &[BenchPoint], opts: &BenchOptions) -> BenchSummary {
    let worst = points
        .iter()
        .filter(|p| p.cross_voltage_v.is_finite())
        .min_by(|a, b| a.cross_voltage_v.total_cmp(&b.cross_voltage_v));
    let max_peak = points
        .iter()
        .map(|p| p.peak_voltage_v)
        .filter(|v| v.is_finite())
        .max_by(f64::total_cmp);
    let required_sample_rate_hz = points
        .iter()
        .map(|p| p.required_sample_rate_hz)
        .fold(0.0, f64::max);
    let required_mv = worst.map(|p| p.required_resolution_mv);
    let modules: Vec<ModuleQualification> = match (required_mv, max_peak) {
        (Some(req), Some(peak)) => qualify_all(opts, peak, req, required_sample_rate_hz),
        _ => Vec::new(),
    };
    let qualifying = modules
        .iter()
        .filter(|m| m.qualifies)
        .filter_map(|m| m.range_v.map(|r| (m.name.clone(), r)))
        .collect();
    BenchSummary {
        worst_case_freq_hz: worst.map(|p| p.freq_hz),
        min_cross_voltage_v: worst.map(|p| p.cross_voltage_v),
        required_resolution_mv: required_mv,
        max_peak_voltage_v: max_peak,
        required_sample_rate_hz,
        recommended_sample_rate_hz: opts.recommended_sample_rate_hz,
        modules,
        qualifying,
    }
}

/// The paper's closed form of the cross-channel voltage (after eq. 6):
/// U = |K_as·K_amp·W(s) · K·W(s)·A·s / (A²s⁴ + (H·s + K·W(s))²)| · w_x0 · R, s = j·2πf,
/// with K·W(s) = Q(s) the controller's (W = (T1 s + 1)/(T1 s (T2 s + 1)²) for the
/// paper's loop) and K its gain. Uses the gyro's printed K_as and K_amp, so it equals
/// R·H·|cross|·w_x0/K_tq only when K = K_as·K_amp·K_tq (the catalog loops).
/// Written independently of [`RateSensor::channels_hz`] as a cross-check.
pub fn paper_cross_voltage_v(
    gyro: &Gyro,
    controller: &Controller,
    f_hz: f64,
    rate_amplitude_rad_s: f64,
    resistor_ohm: f64,
) -> f64 {
    let s = Complex64::new(0.0, 2.0 * PI * f_hz);
    let kw = controller.q(s);
    let w = kw / controller.gain();
    let hs_kw = s * gyro.h + kw;
    let a2s4 = s.powi(4) * (gyro.a * gyro.a);
    let expr = w * (gyro.angle_sensor_gain * gyro.amplifier_gain) * kw * gyro.a * s
        / (a2s4 + hs_kw * hs_kw);
    expr.norm() * rate_amplitude_rad_s * resistor_ohm
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn closed_form_agrees_with_channels_for_catalog() {
        for e in catalog::all() {
            let rs = RateSensor::new(e.gyro.clone(), e.lp);
            let opts = BenchOptions {
                target_rate_dps: Some(1.0),
                ..Default::default()
            };
            let freqs = [0.5, 1.0, 3.0, 10.0, 20.0, 70.0];
            let plan = bench_plan(&rs, &freqs, &opts);
            for p in &plan.points {
                let u = paper_cross_voltage_v(
                    &e.gyro,
                    &e.lp.into(),
                    p.freq_hz,
                    p.rate_amplitude_dps.to_radians(),
                    100.0,
                );
                assert!(rel(u, p.cross_voltage_v) < 1e-12, "{}", e.gyro.name);
            }
        }
    }

    #[test]
    fn odd_frequencies_are_skipped() {
        let e = catalog::find("MG-4").unwrap();
        let rs = RateSensor::new(e.gyro, e.lp);
        let plan = bench_plan(&rs, &[0.0, -1.0, f64::NAN], &BenchOptions::default());
        assert!(plan.points.is_empty());
        assert_eq!(plan.skipped_freqs_hz.len(), 3);
        assert!(plan.summary.required_resolution_mv.is_none());
        assert!(plan.summary.qualifying.is_empty());
    }
}
