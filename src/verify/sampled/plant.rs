//! The gyro's two-axis plant sampled through a zero-order hold (DESIGN.md, "The sampled
//! loop"): x = [α, β, α', β'], torques [M_x, M_y] in, angles [α, β] out, with
//! α'' = (−H β' + M_x)/A and β'' = (H α' + M_y)/A (the case at rest; a body rate adds
//! −∫w to the angles, an output disturbance whose samples are exact).

use super::mat2::Mat2;
use crate::model::lti::{StateSpace, Time};
use crate::model::Gyro;
use nalgebra::DMatrix;
use num_complex::Complex64;

/// The continuous plant: torques to angles.
pub fn continuous_plant(g: &Gyro) -> StateSpace {
    let (a, h) = (g.a, g.h);
    #[rustfmt::skip]
    let f = DMatrix::from_row_slice(4, 4, &[
        0.0, 0.0, 1.0, 0.0,
        0.0, 0.0, 0.0, 1.0,
        0.0, 0.0, 0.0, -h / a,
        0.0, 0.0, h / a, 0.0,
    ]);
    #[rustfmt::skip]
    let b = DMatrix::from_row_slice(4, 2, &[
        0.0, 0.0,
        0.0, 0.0,
        1.0 / a, 0.0,
        0.0, 1.0 / a,
    ]);
    #[rustfmt::skip]
    let c = DMatrix::from_row_slice(2, 4, &[
        1.0, 0.0, 0.0, 0.0,
        0.0, 1.0, 0.0, 0.0,
    ]);
    StateSpace {
        a: f,
        b,
        c,
        d: DMatrix::zeros(2, 2),
        time: Time::Continuous,
    }
}

/// The plant's ZOH discretization with period `sample_period_s` (exact for a staircase
/// torque).
pub fn sampled_plant(g: &Gyro, sample_period_s: f64) -> StateSpace {
    continuous_plant(g).zoh(sample_period_s)
}

/// The ZOH plant's 2×2 response in closed form. With γ = α + jβ and M = M_x + jM_y the
/// two axes are one complex system A γ'' = jH γ' + M (DESIGN.md, "The model"), two states
/// [γ, γ'] with an upper-triangular transition: for x = jΩTs (Ω = H/A),
/// Φ = [[1, Ts f1(x)], [0, e^x]], Γ = [Ts² f2(x)/A, Ts f1(x)/A], f1 = (e^x − 1)/x,
/// f2 = (e^x − 1 − x)/x², so G(z) = Γ1/δ + Φ12 Γ2/(δ (δ − (e^x − 1))) at z = 1 + δ. The
/// real axes are (G + G*)/2 on the diagonal and ±j(G − G*)/2 across, G*(δ) = conj G(conj δ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZohPlant {
    gamma1: Complex64,
    phi12_gamma2: Complex64,
    /// e^x − 1: the nutation pole of z, less one.
    nutation_minus_1: Complex64,
}

impl ZohPlant {
    pub fn new(g: &Gyro, sample_period_s: f64) -> Self {
        let ts = sample_period_s;
        let th = g.h / g.a * ts;
        let x = Complex64::new(0.0, th);
        let em1 =
            Complex64::new(0.0, 2.0 * (0.5 * th).sin()) * Complex64::from_polar(1.0, 0.5 * th);
        let (f1, f2) = if th.abs() < 0.5 {
            // Σ x^k/(k+1)! and Σ x^k/(k+2)!: no cancellation for small x.
            let (mut f1, mut f2, mut term) = (
                Complex64::new(0.0, 0.0),
                Complex64::new(0.0, 0.0),
                Complex64::new(1.0, 0.0),
            );
            for k in 0..24 {
                f1 += term / (k as f64 + 1.0);
                f2 += term / ((k as f64 + 1.0) * (k as f64 + 2.0));
                term *= x / (k as f64 + 1.0);
            }
            (f1, f2)
        } else {
            let f1 = em1 / x;
            (f1, (f1 - 1.0) / x)
        };
        ZohPlant {
            gamma1: ts * ts * f2 / g.a,
            phi12_gamma2: ts * f1 * (ts * f1 / g.a),
            nutation_minus_1: em1,
        }
    }

    /// The complex-axis response G at z = 1 + δ.
    fn g(&self, delta: Complex64) -> Complex64 {
        (self.gamma1 * (delta - self.nutation_minus_1) + self.phi12_gamma2)
            / (delta * (delta - self.nutation_minus_1))
    }

    /// The 2×2 response's diagonal and cross term (d, a) at z = 1 + δ: the response is
    /// [[d, a], [−a, d]].
    pub fn parts(&self, delta: Complex64) -> (Complex64, Complex64) {
        let g = self.g(delta);
        let gc = self.g(delta.conj()).conj();
        let diag = 0.5 * (g + gc);
        let across = Complex64::new(0.0, 0.5) * (g - gc);
        (diag, across)
    }

    /// The 2×2 response (torques [M_x, M_y] to angles [α, β]) at z = 1 + δ.
    pub fn at(&self, delta: Complex64) -> Mat2 {
        let (diag, across) = self.parts(delta);
        Mat2([[diag, across], [-across, diag]])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;

    /// The 4-state realization's response by an LU solve: the second method.
    fn by_lu(p: &StateSpace, delta: Complex64) -> Mat2 {
        let n = p.order();
        let m = DMatrix::from_fn(n, n, |i, j| {
            let one = if i == j { 1.0 } else { 0.0 };
            Complex64::new(one, 0.0) * delta - (p.a[(i, j)] - one)
        });
        let b = DMatrix::from_fn(n, 2, |i, j| Complex64::new(p.b[(i, j)], 0.0));
        let v = m.lu().solve(&b).expect("z off the plant's poles");
        Mat2(std::array::from_fn(|i| {
            std::array::from_fn(|j| (0..n).map(|k| v[(k, j)] * p.c[(i, k)]).sum())
        }))
    }

    #[test]
    fn closed_form_matches_the_zoh_realization() {
        let mut worst: f64 = 0.0;
        for e in catalog::all() {
            for rate_hz in [500.0, 2e3, 4e3, 2e4, 1e5] {
                let ts = 1.0 / rate_hz;
                let ss = sampled_plant(&e.gyro, ts);
                let zp = ZohPlant::new(&e.gyro, ts);
                for k in 1..=40 {
                    let th = std::f64::consts::PI * (k as f64 / 40.0).powi(3);
                    let delta = Complex64::from_polar(1.0, th) - 1.0;
                    let (a, b) = (zp.at(delta), by_lu(&ss, delta));
                    for i in 0..2 {
                        for j in 0..2 {
                            let scale = b.0[0][0].norm().max(b.0[0][1].norm());
                            worst = worst.max((a.0[i][j] - b.0[i][j]).norm() / scale);
                        }
                    }
                }
            }
        }
        assert!(worst < 1e-9, "worst relative difference {worst:e}");
    }
}
