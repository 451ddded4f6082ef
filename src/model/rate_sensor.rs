//! The DTG rate-mode model of the paper (Podchezertsev & Nguyen 2021, eqs. 1-4).
//!
//! Two identical channels; the torquer feedback Q(s) of each comes from its controller
//! (`model::controller`; the paper's is `K (T1 s + 1) / (T1 s (T2 s + 1)^2)` with
//! `K = K_as · K_amp · K_tq`).
//! Everything here is an exact evaluation of the paper's closed forms or of the
//! equivalent complex-loop form (DESIGN.md); nothing is gridded.

use super::Controller;
use crate::util::poly::Poly;
use num_complex::Complex64;

/// Gyro parameters (paper, Table 1). SI units.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Gyro {
    pub name: String,
    /// Equatorial moment of inertia of the rotor, N·m·s².
    #[serde(rename = "A")]
    pub a: f64,
    /// Angular momentum of the rotor, N·m·s.
    #[serde(rename = "H")]
    pub h: f64,
    /// Angle-sensor gain K_as, V/rad.
    pub angle_sensor_gain: f64,
    /// Torquer gain K_tq, N·m/A.
    pub torquer_gain: f64,
    /// Amplifier gain K_amp, A/V (the catalog loop's).
    pub amplifier_gain: f64,
    /// Measuring range, °/s (None where the paper gives none).
    pub rate_range_dps: Option<f64>,
}

impl Gyro {
    /// Nutation frequency H/A, rad/s.
    pub fn nutation_rad_s(&self) -> f64 {
        self.h / self.a
    }
    /// Loop gain of the catalog loop, K = K_as · K_amp · K_tq (paper, after eq. 2).
    pub fn catalog_gain(&self) -> f64 {
        self.angle_sensor_gain * self.amplifier_gain * self.torquer_gain
    }
    /// Amplifier gain that a loop gain K implies: K / (K_as · K_tq), A/V.
    pub fn implied_amplifier_gain(&self, k: f64) -> f64 {
        k / (self.angle_sensor_gain * self.torquer_gain)
    }
}

/// Decoupling compensator C(s) = num/den on the measured rates:
/// `x_c = x + C·y`, `y_c = y - C·x`, i.e. `W_c = (1 - j C) W_meas` (DESIGN.md).
/// Coefficients in descending powers of s.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Compensator {
    pub num: Vec<f64>,
    pub den: Vec<f64>,
}

impl Compensator {
    pub fn eval(&self, s: Complex64) -> Complex64 {
        Poly::from_descending(&self.num).eval(s) / Poly::from_descending(&self.den).eval(s)
    }
}

/// A gyro closed by a loop: the plant of every analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct RateSensor {
    pub gyro: Gyro,
    pub controller: Controller,
}

/// Main and cross channel responses at one complex frequency.
#[derive(Debug, Clone, Copy)]
pub struct Channels {
    /// w_x_meas / w_x (eq. 4, main channel).
    pub main: Complex64,
    /// w_y_meas / w_x (eq. 4, cross channel).
    pub cross: Complex64,
}

impl RateSensor {
    pub fn new(gyro: Gyro, controller: impl Into<Controller>) -> Self {
        Self {
            gyro,
            controller: controller.into(),
        }
    }

    /// Q(s), the controller's value at s.
    pub fn q(&self, s: Complex64) -> Complex64 {
        self.controller.q(s)
    }

    /// Main and cross channels from the paper's closed forms (eqs. 3-4, identical channels):
    /// main = Q (A²s³ + H²s + HQ)/(H Δ0), cross = Q² A s/(H Δ0), Δ0 = A²s⁴ + (Hs + Q)².
    pub fn channels(&self, s: Complex64) -> Channels {
        let (a, h) = (self.gyro.a, self.gyro.h);
        let q = self.q(s);
        let s2 = s * s;
        let hs_q = h * s + q;
        let delta0 = a * a * s2 * s2 + hs_q * hs_q;
        Channels {
            main: q * (a * a * s2 * s + h * h * s + h * q) / (h * delta0),
            cross: q * q * a * s / (h * delta0),
        }
    }

    /// Channels at frequency f (Hz) on the imaginary axis.
    pub fn channels_hz(&self, f_hz: f64) -> Channels {
        self.channels(Complex64::new(0.0, 2.0 * std::f64::consts::PI * f_hz))
    }

    /// Complex loop L(s) = Q(s) / (s (H + j A s)) (DESIGN.md): the two real channels as one
    /// complex-coefficient loop in z = alpha + j beta.
    pub fn complex_loop(&self, s: Complex64) -> Complex64 {
        let j = Complex64::i();
        self.q(s) / (s * (self.gyro.h + j * self.gyro.a * s))
    }

    /// G(s) = W_meas / w = (1 + j A s / H) L / (1 + L): the complex-signal transfer function.
    pub fn complex_gain(&self, s: Complex64) -> Complex64 {
        let j = Complex64::i();
        let l = self.complex_loop(s);
        (1.0 + j * self.gyro.a * s / self.gyro.h) * l / (1.0 + l)
    }

    /// Loop-at-a-time loop (one channel broken, the other closed):
    /// L_x(s) = Q (Q + H s) / (A² s⁴ + H s (Q + H s)).
    pub fn loop_at_a_time(&self, s: Complex64) -> Complex64 {
        let (a, h) = (self.gyro.a, self.gyro.h);
        let q = self.q(s);
        let s2 = s * s;
        q * (q + h * s) / (a * a * s2 * s2 + h * s * (q + h * s))
    }

    /// L_x as a ratio of real polynomials (num, den), multiplied through by D_Q².
    pub fn loop_at_a_time_tf(&self) -> (Poly, Poly) {
        let (a, h) = (self.gyro.a, self.gyro.h);
        let (n, d) = self.controller.num_den();
        let hsd = d.mul(&Poly::from_descending(&[h, 0.0]));
        let n_plus_hsd = n.add(&hsd);
        let num = n.mul(&n_plus_hsd);
        let s4 = Poly::monomial(4, a * a);
        let den = s4.mul(&d).mul(&d).add(&hsd.mul(&n_plus_hsd));
        (num, den)
    }

    /// Closed-loop characteristic polynomial A² s⁴ D_Q² + (H s D_Q + N_Q)² (eq. 3's Δ0 · D_Q²).
    pub fn characteristic_poly(&self) -> Poly {
        let (a, h) = (self.gyro.a, self.gyro.h);
        let (n, d) = self.controller.num_den();
        let hsd_n = d.mul(&Poly::from_descending(&[h, 0.0])).add(&n);
        Poly::monomial(4, a * a)
            .mul(&d)
            .mul(&d)
            .add(&hsd_n.mul(&hsd_n))
    }

    /// Main channel w_x_meas/w_x as real polynomials: N_Q (A²s³ D_Q + H² s D_Q + H N_Q) / (H · char).
    pub fn main_tf(&self) -> (Poly, Poly) {
        let (a, h) = (self.gyro.a, self.gyro.h);
        let (n, d) = self.controller.num_den();
        let inner = Poly::from_descending(&[a * a, 0.0, h * h, 0.0])
            .mul(&d)
            .add(&n.scale(h));
        (n.mul(&inner), self.characteristic_poly().scale(h))
    }

    /// Cross channel w_y_meas/w_x as real polynomials: N_Q² A s / (H · char).
    pub fn cross_tf(&self) -> (Poly, Poly) {
        let (a, h) = (self.gyro.a, self.gyro.h);
        let (n, _) = self.controller.num_den();
        (
            n.mul(&n).mul(&Poly::from_descending(&[a, 0.0])),
            self.characteristic_poly().scale(h),
        )
    }
}
