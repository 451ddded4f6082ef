//! Time-domain simulation of a unit's acceptance test on the rotary-vibration bench (paper,
//! second half): the case oscillates as γ·sin ωt about x, then about y, at each
//! test frequency of the bench plan (eq. 5: w = γω·cos ωt); the ADC records the bench
//! angle and the voltages U = R·J on the measuring resistors R_x, R_y.
//!
//! Method: the real 2×2 closed loop of [`UnitLoop::state_space`], augmented by a harmonic
//! oscillator whose state is (cos ωt, sin ωt), so that the sinusoidal input is part of a
//! linear autonomous system and the matrix exponential discretizes it exactly (no
//! hold assumption on the input). From the zero state, the loop is carried through an
//! integer number of periods until its slowest mode has decayed by `settle_decay`, with the
//! one-period transition matrix exp(F·T); then an integer number of periods is recorded at
//! the ADC sample rate with exp(F·Δt). The ADC adds Gaussian noise of a stated rms and
//! quantises to its LSB 2·range/2^bits in the smallest range holding the test's signal
//! (saturating at the range ends when none holds it).

use super::adc::AdcModule;
use super::unit::{Axis, UnitLoop};
use crate::util::rng::SplitMix64;
use nalgebra::{SMatrix, SVector};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// Closed-loop states (10) plus the input oscillator (cos, sin).
const N: usize = 12;
type Mat = SMatrix<f64, N, N>;
type Vec12 = SVector<f64, N>;

/// One test of the plan: oscillation γ·sin(2πf t) about `axis`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PlannedTest {
    pub axis: Axis,
    pub freq_hz: f64,
    /// γ, °.
    pub amplitude_deg: f64,
}

impl PlannedTest {
    pub fn omega_rad_s(&self) -> f64 {
        TAU * self.freq_hz
    }
    /// Rate amplitude w0 = γ·ω, °/s (eq. 5).
    pub fn rate_amplitude_dps(&self) -> f64 {
        self.amplitude_deg * self.omega_rad_s()
    }
}

/// The ADC model of a simulation: which module, its sample rate, and its imperfections.
#[derive(Debug, Clone, PartialEq)]
pub struct AdcModel {
    pub module: AdcModule,
    /// Sample rate, Hz (the module's effective rate, or a lower one given).
    pub sample_rate_hz: f64,
    /// Round to the LSB (false: record the exact voltages, for checks).
    pub quantise: bool,
    /// Rms of the Gaussian noise added before quantisation, in LSB of the chosen range.
    pub noise_rms_lsb: f64,
}

/// Default input noise of the ADC, LSB rms: 0.5 LSB, a usual figure for a good 14-18-bit
/// data-acquisition module (about twice the quantisation noise 1/√12 = 0.29 LSB).
pub const DEFAULT_NOISE_RMS_LSB: f64 = 0.5;

/// Options of [`simulate_bench`].
#[derive(Debug, Clone, PartialEq)]
pub struct BenchSimOptions {
    /// Measuring resistors R_x = R_y, Ω.
    pub resistor_ohm: f64,
    /// Periods recorded per test (≥ 1).
    pub record_periods: u32,
    /// Decay of the slowest closed-loop mode before recording starts (1e-12).
    pub settle_decay: f64,
    /// Seed of the noise generator.
    pub seed: u64,
}

impl Default for BenchSimOptions {
    fn default() -> Self {
        Self {
            resistor_ohm: 100.0,
            record_periods: 1,
            settle_decay: 1e-12,
            seed: 1,
        }
    }
}

/// The ADC range a test was recorded in.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RangeUsed {
    /// ± full scale, V.
    pub range_v: f64,
    /// 2·range/2^bits, V.
    pub lsb_v: f64,
    /// No range of the module holds the signal: the largest is used and samples saturate.
    pub clipped: bool,
}

/// One recorded test: uniformly sampled from `t_start_s` (an integer number of periods
/// after the oscillation started, so the bench angle is γ·sin ωt with t as recorded).
#[derive(Debug, Clone, PartialEq)]
pub struct SimTest {
    pub test: PlannedTest,
    pub sample_rate_hz: f64,
    pub t_start_s: f64,
    /// None where the record is not quantised.
    pub range: Option<RangeUsed>,
    pub t_s: Vec<f64>,
    /// Bench angle γ·sin ωt about the test's axis, ° (the bench's own angle sensor: exact).
    pub angle_deg: Vec<f64>,
    /// Voltage on R_x, U_x = R·J_x, V.
    pub u_x_v: Vec<f64>,
    /// Voltage on R_y, U_y = R·J_y, V.
    pub u_y_v: Vec<f64>,
}

/// Simulation failures (the unit's loop cannot be tested as given).
#[derive(Debug, Clone, PartialEq)]
pub enum BenchSimError {
    /// Some closed-loop pole has Re p ≥ 0: no steady state to record.
    Unstable { max_re_per_s: f64 },
    /// A test would need more samples than `MAX_SAMPLES_PER_TEST`.
    TooManySamples { freq_hz: f64, samples: f64 },
    /// The tests together would need more samples than `MAX_SAMPLES_PER_RECORD`.
    TooManySamplesInAll { samples: f64 },
}

impl std::fmt::Display for BenchSimError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Unstable { max_re_per_s } => write!(
                f,
                "the unit's closed loop is unstable (a pole with Re p = {max_re_per_s:.6e} 1/s \
                 >= 0): no steady state to record"
            ),
            Self::TooManySamples { freq_hz, samples } => write!(
                f,
                "the {freq_hz} Hz test would record {samples:.3e} samples (more than \
                 {MAX_SAMPLES_PER_TEST}): lower the sample rate or the periods"
            ),
            Self::TooManySamplesInAll { samples } => write!(
                f,
                "the tests would record {samples:.3e} samples in all (more than \
                 {MAX_SAMPLES_PER_RECORD}, a record of about 1 GB): lower the sample rate or \
                 the periods"
            ),
        }
    }
}

/// Largest number of samples of one test (memory guard: 4 columns of 8 bytes).
pub const MAX_SAMPLES_PER_TEST: usize = 20_000_000;

/// Largest number of samples of all the tests of one record together, checked before any
/// is simulated (memory guard: the samples, then the record's text, about 1 GB).
pub const MAX_SAMPLES_PER_RECORD: usize = 20_000_000;

/// Simulate every test in order with one noise generator seeded by `opts.seed`.
pub fn simulate_bench(
    ul: &UnitLoop,
    tests: &[PlannedTest],
    adc: &AdcModel,
    opts: &BenchSimOptions,
) -> Result<Vec<SimTest>, BenchSimError> {
    let poles = ul.poles();
    let max_re = poles.iter().map(|p| p.re).fold(f64::NEG_INFINITY, f64::max);
    if !(max_re < 0.0) {
        return Err(BenchSimError::Unstable {
            max_re_per_s: max_re,
        });
    }
    let all: f64 = tests
        .iter()
        .map(|t| (opts.record_periods.max(1) as f64 / t.freq_hz * adc.sample_rate_hz).round())
        .sum();
    if !(all <= MAX_SAMPLES_PER_RECORD as f64) {
        return Err(BenchSimError::TooManySamplesInAll { samples: all });
    }
    let mut rng = SplitMix64::new(opts.seed);
    let mut out = Vec::with_capacity(tests.len());
    for t in tests {
        let mut rec = simulate_exact(ul, t, -max_re, adc.sample_rate_hz, opts)?;
        digitize(&mut rec, adc, &mut rng);
        out.push(rec);
    }
    Ok(out)
}

/// The augmented system matrix: closed loop, input w = w0·cos ωt on the test's axis from
/// the oscillator states (10 cos, 11 sin; c' = −ω s, s' = ω c).
fn augmented(ul: &UnitLoop, test: &PlannedTest) -> (Mat, SMatrix<f64, 2, N>) {
    let ss = ul.state_space();
    let omega = test.omega_rad_s();
    let w0 = test.rate_amplitude_dps().to_radians();
    let mut f = Mat::zeros();
    for i in 0..10 {
        for j in 0..10 {
            f[(i, j)] = ss.f[(i, j)];
        }
        f[(i, 10)] = ss.b[(i, test.axis.index())] * w0;
    }
    f[(10, 11)] = -omega;
    f[(11, 10)] = omega;
    // outputs: currents J_x, J_y
    let mut c = SMatrix::<f64, 2, N>::zeros();
    for j in 0..10 {
        c[(0, j)] = ss.c[(2, j)];
        c[(1, j)] = ss.c[(3, j)];
    }
    (f, c)
}

/// Noise-free, unquantised samples of one test in steady state.
fn simulate_exact(
    ul: &UnitLoop,
    test: &PlannedTest,
    decay_per_s: f64,
    sample_rate_hz: f64,
    opts: &BenchSimOptions,
) -> Result<SimTest, BenchSimError> {
    let period_s = 1.0 / test.freq_hz;
    let settle_s = (1.0 / opts.settle_decay).ln() / decay_per_s;
    let settle_periods = (settle_s / period_s).ceil().max(1.0);
    let record_s = opts.record_periods.max(1) as f64 * period_s;
    let samples = (record_s * sample_rate_hz).round();
    if !(samples <= MAX_SAMPLES_PER_TEST as f64) {
        return Err(BenchSimError::TooManySamples {
            freq_hz: test.freq_hz,
            samples,
        });
    }
    let n = (samples as usize).max(2);
    let (f, c) = augmented(ul, test);
    let phi_period = (f * period_s).exp();
    let mut x = Vec12::zeros();
    x[10] = 1.0; // cos 0 = 1, sin 0 = 0
    for _ in 0..settle_periods as u64 {
        x = phi_period * x;
    }
    let dt = 1.0 / sample_rate_hz;
    let phi = (f * dt).exp();
    let t_start_s = settle_periods * period_s;
    let omega = test.omega_rad_s();
    let r = opts.resistor_ohm;
    let mut rec = SimTest {
        test: *test,
        sample_rate_hz,
        t_start_s,
        range: None,
        t_s: Vec::with_capacity(n),
        angle_deg: Vec::with_capacity(n),
        u_x_v: Vec::with_capacity(n),
        u_y_v: Vec::with_capacity(n),
    };
    for i in 0..n {
        let tau = i as f64 * dt;
        let j = c * x;
        rec.t_s.push(t_start_s + tau);
        // t_start is a whole number of periods: sin ω(t_start + τ) = sin ωτ
        rec.angle_deg.push(test.amplitude_deg * (omega * tau).sin());
        rec.u_x_v.push(r * j[0]);
        rec.u_y_v.push(r * j[1]);
        x = phi * x;
    }
    Ok(rec)
}

/// The ADC: smallest range holding the test's peak voltage, noise, quantisation,
/// saturation. Leaves the record exact when `adc.quantise` is false and the noise is 0.
fn digitize(rec: &mut SimTest, adc: &AdcModel, rng: &mut SplitMix64) {
    let m = &adc.module;
    let peak = rec
        .u_x_v
        .iter()
        .chain(&rec.u_y_v)
        .fold(0.0f64, |a, v| a.max(v.abs()));
    let (idx, clipped) = match m.smallest_range_for(peak) {
        Some(i) => (i, false),
        None => {
            let i = (0..m.ranges_v.len())
                .max_by(|&a, &b| m.ranges_v[a].total_cmp(&m.ranges_v[b]))
                .unwrap_or(0);
            (i, true)
        }
    };
    let range_v = m.ranges_v[idx];
    let lsb_v = 2.0 * range_v / 2f64.powi(m.bits as i32);
    let sigma = adc.noise_rms_lsb * lsb_v;
    let half = 2f64.powi(m.bits as i32 - 1);
    for v in rec.u_x_v.iter_mut().chain(rec.u_y_v.iter_mut()) {
        let noisy = if sigma > 0.0 {
            *v + sigma * rng.normal()
        } else {
            *v
        };
        *v = if adc.quantise {
            // + 0.0: a code of zero is written 0, not -0
            (noisy / lsb_v).round().clamp(-half, half - 1.0) * lsb_v + 0.0
        } else {
            noisy
        };
    }
    if adc.quantise {
        rec.range = Some(RangeUsed {
            range_v,
            lsb_v,
            clipped,
        });
    }
}

/// Least-squares fit y ≈ Re(P·e^{jωt}) + c = Re P·cos ωt − Im P·sin ωt + c at a known ω:
/// returns (P, c). For a response to w0·cos ωt, P/w0 is the frequency response at jω.
pub fn sine_fit(t: &[f64], y: &[f64], omega: f64) -> (Complex64, f64) {
    // solved by nalgebra's LU
    let (ata, aty) = sine_normal_equations(t, y, omega);
    let p = ata.lu().solve(&aty).unwrap_or_else(SVector::zeros);
    (Complex64::new(p[0], -p[1]), p[2])
}

/// Normal equations (XᵀX, Xᵀy) of the 3-parameter sine fit at known ω, rows
/// (cos ωt, sin ωt, 1): shared by [`sine_fit`] and the calibration's demodulation.
pub fn sine_normal_equations(
    t: &[f64],
    y: &[f64],
    omega: f64,
) -> (SMatrix<f64, 3, 3>, SVector<f64, 3>) {
    let mut ata = SMatrix::<f64, 3, 3>::zeros();
    let mut aty = SVector::<f64, 3>::zeros();
    for (&ti, &yi) in t.iter().zip(y) {
        let row = SVector::<f64, 3>::new((omega * ti).cos(), (omega * ti).sin(), 1.0);
        ata += row * row.transpose();
        aty += row * yi;
    }
    (ata, aty)
}

/// The tests of a bench plan: about x at every frequency, then about y, with the plan's
/// amplitudes γ (eq. 6).
pub fn tests_of_plan(points: &[(f64, f64)]) -> Vec<PlannedTest> {
    [Axis::X, Axis::Y]
        .iter()
        .flat_map(|&axis| {
            points
                .iter()
                .map(move |&(freq_hz, amplitude_deg)| PlannedTest {
                    axis,
                    freq_hz,
                    amplitude_deg,
                })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::adc::table2;
    use crate::model::catalog;
    use crate::model::unit::Unit;

    fn unit_loop() -> UnitLoop {
        let e = catalog::find("MG-4").unwrap();
        let mut u = Unit::nominal(&e.gyro, e.gyro.amplifier_gain);
        u.a *= 1.03;
        u.h *= 0.99;
        u.torquer_gain = [u.torquer_gain[0] * 1.02, u.torquer_gain[1] * 0.98];
        u.amplifier_gain[1] *= 1.01;
        UnitLoop::new(u, &e.lp.into(), None)
    }

    fn exact_adc(rate_hz: f64) -> AdcModel {
        AdcModel {
            module: table2()[0].clone(),
            sample_rate_hz: rate_hz,
            quantise: false,
            noise_rms_lsb: 0.0,
        }
    }

    #[test]
    fn steady_state_sine_fit_equals_frequency_response() {
        // time domain (exact discretization) against frequency domain (eq. 2 solve)
        let ul = unit_loop();
        let tests = tests_of_plan(&[(1.0, 1.5), (5.0, 0.3), (20.0, 0.08)]);
        let opts = BenchSimOptions {
            record_periods: 2,
            ..Default::default()
        };
        let recs = simulate_bench(&ul, &tests, &exact_adc(20_000.0), &opts).unwrap();
        let mut worst: f64 = 0.0;
        for r in &recs {
            let w = Complex64::new(0.0, r.test.omega_rad_s());
            let j = ul.current_response(w);
            let w0 = r.test.rate_amplitude_dps().to_radians();
            let i = r.test.axis.index();
            for (k, u) in [&r.u_x_v, &r.u_y_v].into_iter().enumerate() {
                let (p, c) = sine_fit(&r.t_s, u, r.test.omega_rad_s());
                let want = j[k][i] * w0 * opts.resistor_ohm;
                let err = (p - want).norm() / want.norm();
                worst = worst.max(err);
                assert!(err < 1e-9, "{:?} U{k}: {p} vs {want} ({err:e})", r.test);
                assert!(c.abs() < 1e-6 * want.norm(), "offset {c}");
            }
            let (pa, _) = sine_fit(&r.t_s, &r.angle_deg, r.test.omega_rad_s());
            // γ sin ωt = Re(−jγ e^{jωt})
            assert!((pa - Complex64::new(0.0, -r.test.amplitude_deg)).norm() < 1e-12);
        }
        eprintln!("worst relative difference, sine fit vs frequency response: {worst:e}");
    }

    #[test]
    fn quantised_samples_are_multiples_of_the_lsb_and_noise_is_seeded() {
        let ul = unit_loop();
        let tests = tests_of_plan(&[(10.0, 0.16)]);
        let mut adc = exact_adc(20_000.0);
        adc.quantise = true;
        adc.noise_rms_lsb = 0.5;
        let opts = BenchSimOptions::default();
        let a = simulate_bench(&ul, &tests, &adc, &opts).unwrap();
        let b = simulate_bench(&ul, &tests, &adc, &opts).unwrap();
        assert_eq!(a, b);
        let other = BenchSimOptions {
            seed: 2,
            ..opts.clone()
        };
        let c = simulate_bench(&ul, &tests, &adc, &other).unwrap();
        assert_ne!(a[0].u_x_v, c[0].u_x_v);
        let exact = simulate_bench(&ul, &tests, &exact_adc(20_000.0), &opts).unwrap();
        for (r, e) in a.iter().zip(&exact) {
            let rg = r.range.unwrap();
            // smallest range holding the peak: the next smaller one would not
            let peak = e
                .u_x_v
                .iter()
                .chain(&e.u_y_v)
                .fold(0.0f64, |m, v| m.max(v.abs()));
            assert!(rg.range_v >= peak && !rg.clipped);
            let smaller = adc.module.ranges_v.iter().filter(|&&x| x < rg.range_v);
            assert!(smaller.clone().all(|&x| x < peak));
            assert_eq!(rg.lsb_v, 2.0 * rg.range_v / 2f64.powi(14));
            let mut d2 = 0.0;
            for (v, ve) in r.u_x_v.iter().zip(&e.u_x_v) {
                let code = v / rg.lsb_v;
                assert!((code - code.round()).abs() < 1e-9);
                d2 += ((v - ve) / rg.lsb_v).powi(2);
            }
            // noise 0.5 LSB and quantisation 1/√12 LSB: rms sqrt(0.25 + 1/12) = 0.577 LSB
            let rms = (d2 / r.u_x_v.len() as f64).sqrt();
            assert!((rms - 0.577).abs() < 0.03, "rms {rms}");
        }
    }
}
