//! Per-unit calibration from acceptance-test records: demodulation of each test
//! and a weighted nonlinear least-squares fit of the unit's identifiable parameters to the
//! torquer currents of the real 2×2 loop ([`UnitLoop::current_response`]).
//!
//! What the voltages determine: eq. 2 is homogeneous in (A, H, K_x, K_y), so the rotor
//! angles depend only on A/H, K_x/H and K_y/H; the current J_i = M_i/K_tq,i then adds one
//! scale per channel, H/K_tq,i (A per rad/s: the current that balances a unit rate at low
//! frequency). A common factor of A, H, K_tq,x, K_tq,y (with K_as·K_amp fixed) leaves every
//! voltage unchanged: those five combinations are all the record identifies. The fit works
//! on plain data (frequencies, complex responses, sigmas) and the model only; reading a
//! record is the caller's (`format` is a higher layer). docs/calibration.md has the details.

mod compensate;
mod fit;
pub mod judge;
pub mod observe;
pub mod resolution;
pub mod study;
mod unit;

pub use compensate::{default_unit_spec, unit_compensator, worst_cross_error_pct, UNIT_BAND_HZ};
pub use fit::{direction_text, fit, fit_with, CalibrationFit, FitError, MAX_ITERATIONS};
pub use judge::{check_fit, check_signal, Refusal};
pub use unit::{
    calibrate_unit, fitted_rows, predicted_unit_compensator, verified, CalibrationError, FittedRow,
    UnitCalibration, UnitCompensator, Verified, FIRST_SCALED_ROW, PREDICTED_POINTS,
};

use crate::model::bench_sim::sine_normal_equations;
use crate::model::unit::{Axis, Unit, UnitLoop};
use crate::model::{Compensator, Controller};
use num_complex::Complex64;

/// Names of the five identifiable parameters, in the order of [`Identifiable::to_log`].
pub const PARAM_NAMES: [&str; 5] = [
    "A_over_H",
    "K_x_over_H",
    "K_y_over_H",
    "H_over_K_tq_x",
    "H_over_K_tq_y",
];

/// Units of [`PARAM_NAMES`], same order.
pub const PARAM_UNITS: [&str; 5] = ["s", "1/s", "1/s", "A·s/rad", "A·s/rad"];

/// The parameters the bench voltages identify (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Identifiable {
    /// A/H, s (1/nutation frequency).
    pub a_over_h_s: f64,
    /// K_i/H per channel [x, y], 1/s.
    pub k_over_h_per_s: [f64; 2],
    /// H/K_tq,i per channel [x, y], A per rad/s.
    pub h_over_ktq_a_s: [f64; 2],
}

impl Identifiable {
    /// The combinations of a unit's true parameters.
    pub fn of_unit(u: &Unit) -> Self {
        let k = u.loop_gains();
        Self {
            a_over_h_s: u.a / u.h,
            k_over_h_per_s: [k[0] / u.h, k[1] / u.h],
            h_over_ktq_a_s: [u.h / u.torquer_gain[0], u.h / u.torquer_gain[1]],
        }
    }
    /// Natural logarithms in the order of [`PARAM_NAMES`].
    pub fn to_log(&self) -> [f64; 5] {
        [
            self.a_over_h_s.ln(),
            self.k_over_h_per_s[0].ln(),
            self.k_over_h_per_s[1].ln(),
            self.h_over_ktq_a_s[0].ln(),
            self.h_over_ktq_a_s[1].ln(),
        ]
    }
    pub fn from_log(p: &[f64; 5]) -> Self {
        Self {
            a_over_h_s: p[0].exp(),
            k_over_h_per_s: [p[1].exp(), p[2].exp()],
            h_over_ktq_a_s: [p[3].exp(), p[4].exp()],
        }
    }
    /// Values in the order of [`PARAM_NAMES`].
    pub fn values(&self) -> [f64; 5] {
        self.to_log().map(f64::exp)
    }
    /// A representative unit with H = 1 (every unit with these combinations has the same
    /// currents): A = A/H, K_tq,i = K_tq,i/H, K_amp = 1, K_as,i = K_i/K_tq,i.
    pub fn representative(&self, controller: &Controller) -> UnitLoop {
        let ktq = self.h_over_ktq_a_s.map(|s| 1.0 / s);
        let unit = Unit {
            name: "fit".into(),
            a: self.a_over_h_s,
            h: 1.0,
            angle_sensor_gain: [0, 1].map(|i| self.k_over_h_per_s[i] / ktq[i]),
            amplifier_gain: [1.0; 2],
            torquer_gain: ktq,
        };
        UnitLoop::new(unit, controller, None::<Compensator>)
    }
}

/// One demodulated voltage (or current): the least-squares fit y ≈ Re(P·e^{jωt}) + c.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Demodulated {
    /// Complex amplitude P (phase relative to cos ωt), units of y.
    pub amplitude: Complex64,
    pub offset: f64,
    /// Standard error of Re P and of Im P (their mean variance), units of y:
    /// σ_r·sqrt(diag (XᵀX)⁻¹) with σ_r² = Σ r²/(N − 3); for N uniform samples over whole
    /// periods (XᵀX)⁻¹ has cos and sin diagonals 2/N, so σ ≈ σ_r·sqrt(2/N).
    pub sigma: f64,
    /// Residual rms σ_r.
    pub residual_rms: f64,
    /// Σ r², units of y squared.
    pub residual_ss: f64,
    /// Residual degrees of freedom N − 3.
    pub dof: usize,
    /// Mean of the cos and sin diagonals of (XᵀX)⁻¹ (2/N for whole periods).
    pub var_factor: f64,
}

/// Pool the residual variance of several demodulations that share one noise level in
/// their own units `unit[k]` (e.g. each test's LSB: the ADC noise is a fixed number of
/// LSB rms): σ_pool² = Σ (SS_k/unit_k²)/Σ dof_k, then σ_k = σ_pool·unit_k·sqrt(var_factor_k).
/// A test of one period at a low sample rate has few residual degrees of freedom, and
/// weights from its own noisy σ_r make the intervals too narrow (docs/calibration.md).
/// Returns σ_pool in `unit`.
pub fn pool_sigma(d: &mut [Demodulated], unit: &[f64]) -> f64 {
    let ss: f64 = d
        .iter()
        .zip(unit)
        .map(|(x, u)| x.residual_ss / (u * u))
        .sum();
    let dof: usize = d.iter().map(|x| x.dof).sum();
    let s = (ss / dof.max(1) as f64).sqrt();
    for (x, u) in d.iter_mut().zip(unit) {
        x.sigma = s * u * x.var_factor.sqrt();
    }
    s
}

/// The 3-parameter sine fit at known ω with its standard error (see [`Demodulated`]).
/// Needs at least 4 samples spanning a nonsingular (cos, sin, 1) design.
pub fn demodulate(t: &[f64], y: &[f64], omega: f64) -> Option<Demodulated> {
    let (xtx, xty) = sine_normal_equations(t, y, omega);
    let n = t.len().min(y.len());
    if n < 4 {
        return None;
    }
    let inv = xtx.try_inverse()?;
    let p = inv * xty;
    let ss: f64 = t
        .iter()
        .zip(y)
        .map(|(&ti, &yi)| {
            let r = yi - p[0] * (omega * ti).cos() - p[1] * (omega * ti).sin() - p[2];
            r * r
        })
        .sum();
    let residual_rms = (ss / (n - 3) as f64).sqrt();
    let var_factor = 0.5 * (inv[(0, 0)] + inv[(1, 1)]);
    Some(Demodulated {
        amplitude: Complex64::new(p[0], -p[1]),
        offset: p[2],
        sigma: residual_rms * var_factor.sqrt(),
        residual_rms,
        residual_ss: ss,
        dof: n - 3,
        var_factor,
    })
}

/// One test as the fit sees it: the torquer currents per unit bench rate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Observation {
    pub axis: Axis,
    pub freq_hz: f64,
    /// [J_x, J_y] per unit input rate, A per rad/s (U/(R·w0), w0 in rad/s).
    pub response: [Complex64; 2],
    /// Standard error of the real and of the imaginary part of each response.
    pub sigma: [f64; 2],
}

impl Observation {
    /// Channel index of the main output (the current measuring the rate about the test
    /// axis: J_y for a test about x, as w_x_meas = −K_tq,y·J_y/H) and of the cross one.
    pub fn main_cross(&self) -> (usize, usize) {
        match self.axis {
            Axis::X => (1, 0),
            Axis::Y => (0, 1),
        }
    }
}

/// Main and cross error of one test, percent of the input rate, with standard errors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TestErrors {
    /// (|w_meas,main|/w0 − 1)·100.
    pub main_pct: f64,
    pub main_sigma_pct: f64,
    /// |w_meas,cross|/w0·100 (the paper's cross error).
    pub cross_pct: f64,
    pub cross_sigma_pct: f64,
}

/// Measured errors of a test, the rates read from the currents with the nominal scale
/// factors H/K_tq,i (`nominal_h_over_ktq`, A per rad/s) as the loop's output does (eq. 4).
/// The modulus of a complex value with independent errors σ on each part has standard error
/// σ (first order, for |value| ≫ σ).
pub fn test_errors(obs: &Observation, nominal_h_over_ktq: [f64; 2]) -> TestErrors {
    let (m, c) = obs.main_cross();
    let gm = obs.response[m].norm() / nominal_h_over_ktq[m];
    let gc = obs.response[c].norm() / nominal_h_over_ktq[c];
    TestErrors {
        main_pct: (gm - 1.0) * 100.0,
        main_sigma_pct: obs.sigma[m] / nominal_h_over_ktq[m] * 100.0,
        cross_pct: gc * 100.0,
        cross_sigma_pct: obs.sigma[c] / nominal_h_over_ktq[c] * 100.0,
    }
}

/// Two-sided 95 % quantile of Student's t with `dof` degrees of freedom (Cornish-Fisher
/// expansion about z = 1.959964, to 1/dof³; below the exact value by 2.8e-3 at dof 5,
/// 1.7e-4 at 10, 1.5e-6 at 30; a calibration of 10 tests has dof 35).
pub fn t95(dof: f64) -> f64 {
    let z: f64 = 1.959_963_984_540_054;
    if !(dof > 0.0) || dof.is_infinite() {
        return z;
    }
    let (z3, z5, z7) = (z.powi(3), z.powi(5), z.powi(7));
    z + (z3 + z) / (4.0 * dof)
        + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * dof * dof)
        + (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * dof.powi(3))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;

    #[test]
    fn t95_matches_tables() {
        // Student t 0.975 quantiles (standard tables)
        let table = [
            (5.0, 2.570_582, 3e-3),
            (10.0, 2.228_139, 2e-4),
            (30.0, 2.042_272, 5e-6),
        ];
        for (dof, want, tol) in table {
            assert!(
                (t95(dof) - want).abs() < tol,
                "{dof}: {} vs {want}",
                t95(dof)
            );
        }
        assert!((t95(1e6) - 1.959_964).abs() < 1e-5);
    }

    #[test]
    fn representative_has_the_units_currents() {
        // the scale invariance of the module doc: a unit and its H = 1 representative
        let e = catalog::find("MG-4").unwrap();
        let mut u = Unit::nominal(&e.gyro, e.gyro.amplifier_gain);
        u.a *= 1.04;
        u.torquer_gain = [u.torquer_gain[0] * 1.02, u.torquer_gain[1] * 0.97];
        u.amplifier_gain[1] *= 1.01;
        let ul = UnitLoop::new(u.clone(), &e.lp.into(), None);
        let rep = Identifiable::of_unit(&u).representative(&e.lp.into());
        for f_hz in [0.5, 3.0, 20.0, 200.0] {
            let s = Complex64::new(0.0, std::f64::consts::TAU * f_hz);
            let (a, b) = (ul.current_response(s), rep.current_response(s));
            for i in 0..2 {
                for j in 0..2 {
                    assert!((a[i][j] - b[i][j]).norm() < 1e-12 * a[i][j].norm().max(1e-3));
                }
            }
        }
    }

    #[test]
    fn demodulation_sigma_is_sigma_r_sqrt_2_over_n() {
        // whole periods, uniform: the exact diagonal equals 2/N (the stated formula)
        let n = 400;
        let omega = std::f64::consts::TAU * 2.0;
        let t: Vec<f64> = (0..n).map(|i| i as f64 / 200.0).collect();
        let mut rng = crate::util::rng::SplitMix64::new(7);
        let y: Vec<f64> = t
            .iter()
            .map(|&ti| 1.5 * (omega * ti).cos() - 0.5 * (omega * ti).sin() + 0.01 * rng.normal())
            .collect();
        let d = demodulate(&t, &y, omega).unwrap();
        let want = d.residual_rms * (2.0 / n as f64).sqrt();
        assert!((d.sigma - want).abs() < 1e-9 * want);
        assert!((d.residual_rms - 0.01).abs() < 0.002);
        assert!((d.amplitude - Complex64::new(1.5, 0.5)).norm() < 5.0 * d.sigma);
    }
}
