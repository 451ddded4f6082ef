//! A PI with a lead-lag: Q(s) = K (T1 s + 1)(T3 s + 1)/(T1 s (T4 s + 1)(T2 s + 1)).

use super::first_order;
use crate::util::poly::Poly;
use num_complex::Complex64;

/// Parameters of K (T1 s + 1)(T3 s + 1)/(T1 s (T4 s + 1)(T2 s + 1)); T3 ≥ 0, T2, T4 > 0.
/// A lead against the nutation mode where T3 > T4; the paper's loop where T3 = 0, T4 = T2.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PiLeadLag {
    /// Loop gain K = K_as · K_amp · K_tq, N·m/rad.
    #[serde(rename = "K")]
    pub k: f64,
    /// Integrator time constant T1, s.
    #[serde(rename = "T1")]
    pub t1: f64,
    /// Lag time constant T2, s.
    #[serde(rename = "T2")]
    pub t2: f64,
    /// Lead-lag zero time constant T3, s (0: no zero).
    #[serde(rename = "T3")]
    pub t3: f64,
    /// Lead-lag pole time constant T4, s.
    #[serde(rename = "T4")]
    pub t4: f64,
}

impl PiLeadLag {
    pub(super) fn q(&self, s: Complex64) -> Complex64 {
        self.k * (self.t1 * s + 1.0) * (self.t3 * s + 1.0)
            / (self.t1 * s * (self.t4 * s + 1.0) * (self.t2 * s + 1.0))
    }

    pub(super) fn num_den(&self) -> (Poly, Poly) {
        (
            first_order(self.t1)
                .mul(&first_order(self.t3))
                .scale(self.k),
            Poly::from_descending(&[self.t1, 0.0])
                .mul(&first_order(self.t4))
                .mul(&first_order(self.t2)),
        )
    }
}
