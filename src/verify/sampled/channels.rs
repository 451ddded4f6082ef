//! The sampled loop's outputs and sensitivities on the unit circle up to Nyquist:
//! bandwidth and peak of the main channel, cross errors, and the peaks of σ_max of S, T
//! and (S − T)/2 of the 2×2 loop (on both halves of the complex loop, the analog
//! convention: a negative frequency is the second eigen-loop's).

use super::point::LoopPoint;
use super::sampled_loop::SampledLoop;
use crate::util::roots::brent;
use crate::verify::channels::band_max_on;
use std::f64::consts::TAU;

/// Lowest frequency (Hz) where |main| falls below 1/√2 on `pts` (refined by Brent).
pub fn bandwidth_hz(l: &SampledLoop, pts: &[f64], vals: &[LoopPoint]) -> Option<f64> {
    let target = std::f64::consts::FRAC_1_SQRT_2;
    let g = |w: f64| l.at(w).main.norm() - target;
    (1..pts.len())
        .find(|&i| vals[i - 1].main.norm() >= target && vals[i].main.norm() < target)
        .map(|i| brent(&g, pts[i - 1], pts[i]) / TAU)
}

/// The largest of |f| on `pts` refined by golden section: (value, ω rad/s).
pub fn peak(
    l: &SampledLoop,
    pts: &[f64],
    vals: &[LoopPoint],
    f: fn(&LoopPoint) -> f64,
) -> (f64, f64) {
    let g = |w: f64| f(&l.at(w));
    let v: Vec<f64> = vals.iter().map(f).collect();
    let (w, m) = band_max_on(&g, pts, &v);
    (m, w)
}

/// The peak of σ_max of one closed-loop matrix over both halves: the eigen-loop a + jb
/// at +ω, a − jb at −ω; `f` maps an eigen-loop to the modulus of the function of it.
pub fn sigma_peak(
    l: &SampledLoop,
    pts: &[f64],
    vals: &[LoopPoint],
    f: fn(num_complex::Complex64) -> f64,
) -> (f64, f64) {
    // The eigen-loops alone (the same values as `at`'s, without its outputs).
    let pos = |w: f64| f(l.eigen_loops_at(w).0);
    let neg = |w: f64| f(l.eigen_loops_at(w).1);
    let vp: Vec<f64> = vals.iter().map(|p| f(p.complex_pos)).collect();
    let vn: Vec<f64> = vals.iter().map(|p| f(p.complex_neg_conj)).collect();
    let (wp, mp) = band_max_on(&pos, pts, &vp);
    let (wn, mn) = band_max_on(&neg, pts, &vn);
    if mp >= mn {
        (mp, wp)
    } else {
        (mn, -wn)
    }
}
