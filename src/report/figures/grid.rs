//! Frequency grids and the responses drawn on them.

use super::Trace;
use crate::util::poly::Poly;
use num_complex::Complex64;
use std::f64::consts::TAU;

/// `n` log-spaced frequencies on [lo, hi] plus clusters at the lightly damped roots
/// (damping < 0.3) of `roots` (rad/s), so a narrow resonance is drawn with its peak.
/// Returns Hz, ascending, without duplicates.
pub(super) fn grid_hz(lo: f64, hi: f64, n: usize, roots: &[Complex64]) -> Vec<f64> {
    let (l0, l1) = (lo.log10(), hi.log10());
    let mut v: Vec<f64> = (0..n)
        .map(|i| 10f64.powf(l0 + (l1 - l0) * i as f64 / (n - 1) as f64))
        .collect();
    for r in roots {
        let m = r.norm();
        if !(m.is_finite() && m > 0.0) {
            continue;
        }
        let zeta = (-r.re / m).clamp(1e-6, 1.0);
        if zeta >= 0.3 {
            continue;
        }
        let f0 = r.im.abs().max(1e-12) / TAU;
        for k in -40i32..=40 {
            let f = f0 * (1.0 + zeta * k as f64 / 8.0);
            if f > lo && f < hi {
                v.push(f);
            }
        }
    }
    v.sort_by(f64::total_cmp);
    v.dedup_by(|a, b| (*a / *b - 1.0).abs() < 1e-9);
    v
}

/// Poles of the drawn outputs, rad/s: the closed loop's and the compensator's.
pub(super) fn closed_loop_roots(t: &Trace) -> Vec<Complex64> {
    let mut r = t.rs.characteristic_poly().roots();
    if let Some(c) = t.comp {
        r.extend(Poly::from_descending(&c.den).roots());
    }
    r
}

/// Phase in degrees, unwrapped along the sequence (no jump above 180°).
pub(super) fn unwrap_deg(z: &[Complex64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(z.len());
    let mut prev: Option<f64> = None;
    let mut offset = 0.0;
    for c in z {
        let p = c.arg().to_degrees();
        if let Some(q) = prev {
            let mut d = p + offset - q;
            while d > 180.0 {
                offset -= 360.0;
                d -= 360.0;
            }
            while d < -180.0 {
                offset += 360.0;
                d += 360.0;
            }
        }
        let v = p + offset;
        out.push(v);
        prev = Some(v);
    }
    out
}

/// Magnitude in dB.
pub(super) fn db(x: f64) -> f64 {
    20.0 * x.log10()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unwrap_is_continuous() {
        let z: Vec<Complex64> = (0..100)
            .map(|i| Complex64::from_polar(1.0, -0.1 * i as f64))
            .collect();
        let p = unwrap_deg(&z);
        assert!((p[99] - (-9.9f64).to_degrees()).abs() < 1e-9);
    }
}
