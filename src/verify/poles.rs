//! Closed-loop poles: the roots of the characteristic polynomial (stability).

use crate::model::{Compensator, RateSensor};
use crate::util::poly::Poly;
use num_complex::Complex64;
use std::f64::consts::TAU;

/// One closed-loop pole.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Pole {
    pub re: f64,
    pub im: f64,
    /// |p| / 2π, Hz.
    pub freq_hz: f64,
    /// -Re p / |p|.
    pub damping: f64,
}

/// Closed-loop poles, sorted by frequency then imaginary part.
pub fn closed_loop_poles(rs: &RateSensor) -> Vec<Pole> {
    sorted_poles(rs.characteristic_poly().roots())
}

/// Poles from roots (frequency |p|/2π, damping −Re p/|p|, 1 at the origin), sorted by
/// frequency then imaginary part: the order every report lists them in.
pub fn sorted_poles(roots: impl IntoIterator<Item = Complex64>) -> Vec<Pole> {
    let mut poles: Vec<Pole> = roots
        .into_iter()
        .map(|p| {
            let m = p.norm();
            Pole {
                re: p.re,
                im: p.im,
                freq_hz: m / TAU,
                damping: if m > 0.0 { -p.re / m } else { 1.0 },
            }
        })
        .collect();
    poles.sort_by(|a, b| a.freq_hz.total_cmp(&b.freq_hz).then(a.im.total_cmp(&b.im)));
    poles
}

/// Closed-loop roots plus the compensator's poles and zeros: where band searches cluster.
pub(crate) fn closed_loop_roots_and_comp(
    rs: &RateSensor,
    comp: Option<&Compensator>,
) -> Vec<Complex64> {
    let mut r = rs.characteristic_poly().roots();
    if let Some(c) = comp {
        r.extend(Poly::from_descending(&c.den).roots());
        r.extend(Poly::from_descending(&c.num).roots());
    }
    r
}
