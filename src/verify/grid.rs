//! Where the verifier looks: the frequency range from the loop's own time constants, a
//! log grid made denser near every lightly damped root, and adaptive subdivision where a
//! response turns quickly.

use crate::model::RateSensor;
use num_complex::Complex64;

/// Frequency range for every search, rad/s: three decades beyond the loop's characteristic
/// frequencies on each side: the controller's corners (1/T1, 1/T2 of the paper's loop),
/// H/A (nutation) and the rate-loop crossover (K/H of the paper's loop).
pub fn search_range_rad_s(rs: &RateSensor) -> (f64, f64) {
    let mut chars = rs.controller.corner_frequencies_rad_s();
    chars.push(rs.gyro.h / rs.gyro.a);
    chars.extend(rate_crossover_rad_s(|s| rs.q(s), rs.gyro.h));
    let lo = chars.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = chars.iter().copied().fold(0.0, f64::max);
    (lo * 1e-3, hi * 1e3)
}

/// The rate loop's crossover, where |Q(jω)| = H ω (|L| ≈ 1 below nutation; about K/H for
/// the paper's loop): Brent's method in ln ω over 1e-6..1e12 rad/s, None without a sign
/// change.
pub(crate) fn rate_crossover_rad_s(q: impl Fn(Complex64) -> Complex64, h: f64) -> Option<f64> {
    let g = |lw: f64| {
        let w = lw.exp();
        q(Complex64::new(0.0, w)).norm().ln() - (h * w).ln()
    };
    let (lo, hi) = (1e-6f64.ln(), 1e12f64.ln());
    if !(g(lo) > 0.0 && g(hi) < 0.0) {
        return None;
    }
    Some(crate::util::roots::brent(&g, lo, hi).exp())
}

/// A frequency grid in rad/s: log-spaced (50 points a decade) plus dense clusters around
/// each given lightly damped root (|ζ| < 0.3), sorted, positive.
pub(crate) fn grid(lo: f64, hi: f64, roots: &[Complex64]) -> Vec<f64> {
    let (lo, hi) = grid_range(lo, hi);
    let decades = (hi / lo).log10().min(60.0);
    let n = ((decades * 50.0).ceil() as usize).max(2) + 1;
    let (ln_lo, step) = (lo.ln(), decades * std::f64::consts::LN_10 / (n - 1) as f64);
    // each decade's first point exact, the others by the constant ratio from it
    let ratio = step.exp();
    let log = (0..n).scan(0.0, |w, i| {
        *w = if i % 50 == 0 {
            (ln_lo + step * i as f64).exp()
        } else {
            *w * ratio
        };
        Some(*w)
    });
    // (damped frequency, half-power half-width) of each cluster, a conjugate pair once
    let mut clusters: Vec<(f64, f64)> = Vec::new();
    for r in roots {
        let wn = r.norm();
        if wn <= 0.0 || !wn.is_finite() {
            continue;
        }
        let zeta = (-r.re / wn).abs();
        let wd = r.im.abs();
        if zeta < 0.3 && wd > lo && wd < hi {
            clusters.push((wd, (zeta * wn).max(1e-9 * wn)));
        }
    }
    clusters.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    clusters.dedup();
    let mut extra: Vec<f64> = Vec::with_capacity(81 * clusters.len());
    for (wd, half) in clusters {
        for k in -40..=40 {
            let x = wd + half * k as f64 * 0.25;
            if x > lo && x < hi {
                extra.push(x);
            }
        }
    }
    merge_sorted(&log.collect::<Vec<_>>(), extra)
}

/// Degenerate ranges (parameters spanning hundreds of decades) still get a finite grid.
fn grid_range(lo: f64, hi: f64) -> (f64, f64) {
    if lo > 0.0 && hi > lo && lo.is_finite() && hi.is_finite() {
        (lo, hi)
    } else {
        (1e-3, 1e9)
    }
}

/// The sorted, deduplicated union of the sorted points `a` and the points `extra`.
pub(crate) fn merge_sorted(a: &[f64], mut extra: Vec<f64>) -> Vec<f64> {
    extra.sort_by(f64::total_cmp);
    let mut out = Vec::with_capacity(a.len() + extra.len());
    let mut i = 0;
    for x in extra {
        // the run of `a` up to x, copied whole
        let k = i + a[i..].partition_point(|y| y.total_cmp(&x).is_le());
        out.extend_from_slice(&a[i..k]);
        out.push(x);
        i = k;
    }
    out.extend_from_slice(&a[i..]);
    out.dedup();
    out
}

/// Sample a complex frequency function on a grid, subdividing any interval over which its
/// phase turns by more than 30° or its magnitude changes by more than 3 dB (bounded depth):
/// narrow features between grid points are not skipped.
pub(crate) fn sample<F: Fn(f64) -> Complex64 + ?Sized>(
    f: &F,
    base: &[f64],
) -> Vec<(f64, Complex64)> {
    let vals: Vec<Complex64> = base.iter().map(|&w| f(w)).collect();
    sample_on(f, base, &vals)
}

/// [`sample`] given `base_vals[i] = f(base[i])`: callers that sample several functions
/// of one response share its evaluations on the grid.
pub(crate) fn sample_on<F: Fn(f64) -> Complex64 + ?Sized>(
    f: &F,
    base: &[f64],
    base_vals: &[Complex64],
) -> Vec<(f64, Complex64)> {
    let mut out: Vec<(f64, Complex64)> = Vec::with_capacity(base.len() * 2);
    fn push_refined<F: Fn(f64) -> Complex64 + ?Sized>(
        f: &F,
        out: &mut Vec<(f64, Complex64)>,
        (w0, v0): (f64, Complex64),
        (w1, v1): (f64, Complex64),
        depth: u32,
    ) {
        // An interval with no float strictly inside (its midpoint rounds to an end) is not
        // split: its halves would be itself and a point, repeated samples.
        let wm = (w0 * w1).sqrt();
        if depth < 12 && wm > w0 && wm < w1 && turns_quickly(v0, v1) {
            let vm = f(wm);
            push_refined(f, out, (w0, v0), (wm, vm), depth + 1);
            push_refined(f, out, (wm, vm), (w1, v1), depth + 1);
        } else {
            out.push((w1, v1));
        }
    }
    let mut prev = (base[0], base_vals[0]);
    out.push(prev);
    for (&w, &v) in base[1..].iter().zip(&base_vals[1..]) {
        let cur = (w, v);
        push_refined(f, &mut out, prev, cur, 0);
        prev = cur;
    }
    out
}

/// The subdivision test: |arg(v1/v0)| > 30°, |20 log10(|v1|/|v0|)| > 3 dB, or values that
/// are not finite and nonzero. From r = v1 · conj v0 (the argument of v1/v0) and the
/// squared magnitudes: |arg r| > 30° where Re r < 0 or |Im r| > tan 30° Re r, and 3 dB
/// is a ratio of 10^±0.3 in |v|².
fn turns_quickly(v0: Complex64, v1: Complex64) -> bool {
    const TAN_30_DEG: f64 = 0.577_350_269_189_625_8; // 1/√3
    const DB3_POWER: f64 = 1.995_262_314_968_879_5; // 10^0.3
    let (n0, n1) = (v0.norm_sqr(), v1.norm_sqr());
    // v1 · conj v0, v0 scaled by its larger part so that the product does not overflow
    let r = v1 * (v0 / v0.re.abs().max(v0.im.abs())).conj();
    let q = n1 / n0;
    let ok = n0.is_normal() && n1.is_normal() && r.re.is_finite() && r.im.is_finite();
    !ok || r.re <= 0.0
        || r.im.abs() > TAN_30_DEG * r.re
        || !(1.0 / DB3_POWER..=DB3_POWER).contains(&q)
}
