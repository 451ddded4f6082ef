//! The paper's loop: Q(s) = K (T1 s + 1)/(T1 s (T2 s + 1)²) (eq. 2).

use super::first_order;
use crate::util::poly::Poly;
use num_complex::Complex64;

/// Parameters of the paper's loop K (T1 s + 1)/(T1 s (T2 s + 1)²).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct LoopParams {
    /// Loop gain K = K_as · K_amp · K_tq, N·m/rad.
    #[serde(rename = "K")]
    pub k: f64,
    /// Integrator / lead time constant T1, s.
    #[serde(rename = "T1")]
    pub t1: f64,
    /// Double-lag time constant T2, s.
    #[serde(rename = "T2")]
    pub t2: f64,
}

impl LoopParams {
    pub(super) fn q(&self, s: Complex64) -> Complex64 {
        let lag = self.t2 * s + 1.0;
        self.k * (self.t1 * s + 1.0) / (self.t1 * s * lag * lag)
    }

    /// N_Q = K (T1 s + 1), D_Q = T1 s (T2 s + 1)².
    pub(super) fn num_den(&self) -> (Poly, Poly) {
        let lag = first_order(self.t2);
        (
            first_order(self.t1).scale(self.k),
            Poly::from_descending(&[self.t1, 0.0]).mul(&lag).mul(&lag),
        )
    }
}
