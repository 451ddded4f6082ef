//! The firmware form of a compensator: its Tustin (bilinear) discretization at a sample
//! rate, as design.yaml records it (`compensator_discrete`), and the frequency response of
//! that discrete form.

use super::Compensator;
use crate::util::poly::Poly;
use num_complex::Complex64;
use std::f64::consts::PI;

/// Tustin (bilinear) discretization at `sample_rate_hz`: s = 2 f_s (1 - z⁻¹)/(1 + z⁻¹).
/// Returns (b, a), coefficients of z⁻ᵏ, k = 0..n, normalized so a[0] = 1:
/// y[k] = Σ b_i x[k-i] - Σ_{i>=1} a_i y[k-i].
pub fn tustin(c: &Compensator, sample_rate_hz: f64) -> (Vec<f64>, Vec<f64>) {
    let num = Poly::from_descending(&c.num);
    let den = Poly::from_descending(&c.den);
    let n = num.degree().max(den.degree());
    let k = 2.0 * sample_rate_hz;
    // p(s) → Σ p_i k^i (1 - x)^i (1 + x)^(n-i), x = z⁻¹.
    let map = |p: &Poly| -> Vec<f64> {
        let mut acc = Poly::from_ascending(&[0.0]);
        for (i, &a) in p.ascending().iter().enumerate() {
            let mut term = Poly::from_ascending(&[a * k.powi(i as i32)]);
            for _ in 0..i {
                term = term.mul(&Poly::from_ascending(&[1.0, -1.0]));
            }
            for _ in 0..(n - i) {
                term = term.mul(&Poly::from_ascending(&[1.0, 1.0]));
            }
            acc = acc.add(&term);
        }
        let mut v = acc.ascending().to_vec();
        v.resize(n + 1, 0.0);
        v
    };
    let (b, a) = (map(&num), map(&den));
    let a0 = a[0];
    (
        b.iter().map(|x| x / a0).collect(),
        a.iter().map(|x| x / a0).collect(),
    )
}

/// Evaluate the discrete compensator at frequency f (Hz) for the given sample rate.
pub fn eval_discrete(b: &[f64], a: &[f64], sample_rate_hz: f64, f_hz: f64) -> Complex64 {
    let zinv = Complex64::from_polar(1.0, -2.0 * PI * f_hz / sample_rate_hz);
    let ev = |c: &[f64]| {
        c.iter()
            .rev()
            .fold(Complex64::new(0.0, 0.0), |acc, &x| acc * zinv + x)
    };
    ev(b) / ev(a)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tustin_by_hand_first_order() {
        // C = 1/(τs + 1), τ = 1e-3, f_s = 1 kHz: s = 2000 (1 - x)/(1 + x)
        // → (1 + x) / (τ·2000 (1 - x) + (1 + x)) = (1 + x)/(3 - x) → b = [1/3, 1/3], a = [1, -1/3].
        let c = Compensator {
            num: vec![0.0, 1.0],
            den: vec![1e-3, 1.0],
        };
        let (b, a) = tustin(&c, 1000.0);
        assert!((b[0] - 1.0 / 3.0).abs() < 1e-15 && (b[1] - 1.0 / 3.0).abs() < 1e-15);
        assert!((a[0] - 1.0).abs() < 1e-15 && (a[1] + 1.0 / 3.0).abs() < 1e-15);
    }
}
