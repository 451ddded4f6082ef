//! A loop given as a transfer function: Q(s) = K · num(s)/den(s).

use crate::util::poly::Poly;
use num_complex::Complex64;

/// Q(s) = K · num(s)/den(s), coefficients in descending powers of s (N·m/rad with K = 1).
#[derive(Debug, Clone, PartialEq)]
pub struct FixedLoop {
    /// Gain factor on num/den (1: the loop as given).
    pub k: f64,
    pub num: Vec<f64>,
    pub den: Vec<f64>,
}

impl FixedLoop {
    pub(super) fn q(&self, s: Complex64) -> Complex64 {
        let horner = |c: &[f64]| {
            c.iter()
                .fold(Complex64::new(0.0, 0.0), |acc, &a| acc * s + a)
        };
        self.k * horner(&self.num) / horner(&self.den)
    }

    pub(super) fn num_den(&self) -> (Poly, Poly) {
        (
            Poly::from_descending(&self.num).scale(self.k),
            Poly::from_descending(&self.den),
        )
    }
}
