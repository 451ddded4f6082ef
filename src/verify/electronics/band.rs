//! The rms of a one-sided power spectral density over a band: ∫ S(f) df from lo to hi,
//! by adaptive Simpson in ln f (the integrand S(f)·f) over a log grid made denser near
//! every lightly damped closed-loop pole (the verifier's grid), each interval halved
//! until two halves agree with the whole.

use crate::verify::grid::grid;
use num_complex::Complex64;
use std::f64::consts::TAU;

/// Relative tolerance of the integral.
const REL_TOL: f64 = 1e-8;
/// The deepest halving of one grid interval.
const MAX_DEPTH: u32 = 40;

/// ∫ S(f) df over [lo, hi] Hz of the one-sided density `s` (per Hz), with `poles` the
/// closed-loop poles (rad/s) whose resonances the grid is made denser around.
pub fn integral(s: &dyn Fn(f64) -> f64, [lo, hi]: [f64; 2], poles: &[Complex64]) -> f64 {
    let g = |u: f64| {
        let f = u.exp();
        s(f) * f
    };
    let mut pts: Vec<f64> = grid(TAU * lo, TAU * hi, poles)
        .into_iter()
        .map(|w| (w / TAU).ln())
        .filter(|&u| u > lo.ln() && u < hi.ln())
        .collect();
    pts.insert(0, lo.ln());
    pts.push(hi.ln());
    // Simpson on each interval first: the scale the tolerance is relative to.
    let pieces: Vec<[f64; 5]> = pts
        .windows(2)
        .map(|p| {
            let (a, b) = (p[0], p[1]);
            let (fa, fm, fb) = (g(a), g(0.5 * (a + b)), g(b));
            [a, b, fa, fm, fb]
        })
        .collect();
    let rough: f64 = pieces
        .iter()
        .map(|&[a, b, fa, fm, fb]| simpson(a, b, fa, fm, fb))
        .sum();
    let width = hi.ln() - lo.ln();
    let eps = REL_TOL * rough.abs().max(f64::MIN_POSITIVE);
    pieces
        .iter()
        .map(|&[a, b, fa, fm, fb]| {
            let whole = simpson(a, b, fa, fm, fb);
            adapt(&g, [a, b], [fa, fm, fb], whole, eps * (b - a) / width, 0)
        })
        .sum()
}

fn simpson(a: f64, b: f64, fa: f64, fm: f64, fb: f64) -> f64 {
    (b - a) / 6.0 * (fa + 4.0 * fm + fb)
}

/// Adaptive Simpson on [a, b] (with f at a, the middle and b, and its Simpson `whole`)
/// to the absolute tolerance `eps`, Richardson-corrected.
fn adapt(
    g: &dyn Fn(f64) -> f64,
    [a, b]: [f64; 2],
    [fa, fm, fb]: [f64; 3],
    whole: f64,
    eps: f64,
    depth: u32,
) -> f64 {
    let m = 0.5 * (a + b);
    let (l, r) = (0.5 * (a + m), 0.5 * (m + b));
    let (fl, fr) = (g(l), g(r));
    let left = simpson(a, m, fa, fl, fm);
    let right = simpson(m, b, fm, fr, fb);
    let diff = left + right - whole;
    if depth >= MAX_DEPTH || diff.abs() <= 15.0 * eps {
        return left + right + diff / 15.0;
    }
    adapt(g, [a, m], [fa, fl, fm], left, 0.5 * eps, depth + 1)
        + adapt(g, [m, b], [fm, fr, fb], right, 0.5 * eps, depth + 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Closed forms: a white density, one rising as f², and a lightly damped resonance
    /// |1/(1 − (f/f0)² + 2jζ f/f0)|² (∫ over 0..∞ = π f0/(4ζ)).
    #[test]
    fn closed_forms() {
        let white = integral(&|_| 2.0, [0.5, 100.0], &[]);
        assert!((white / (2.0 * 99.5) - 1.0).abs() < 1e-12, "{white}");
        let sq = integral(&|f| f * f, [1.0, 10.0], &[]);
        assert!((sq / 333.0 - 1.0).abs() < 1e-12, "{sq}");
        let (f0, z) = (477.0, 0.002);
        let res = |f: f64| {
            let x = f / f0;
            1.0 / ((1.0 - x * x).powi(2) + (2.0 * z * x).powi(2))
        };
        let w0 = TAU * f0;
        let pole = Complex64::new(-z * w0, w0 * (1.0 - z * z).sqrt());
        let v = integral(&res, [1e-3, 1e7], &[pole, pole.conj()]);
        let want = std::f64::consts::PI * f0 / (4.0 * z);
        assert!((v / want - 1.0).abs() < 1e-6, "{v} {want}");
    }
}
