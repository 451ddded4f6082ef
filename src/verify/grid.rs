//! Where the verifier looks: the frequency range from the loop's own time constants, a
//! log grid made denser near every lightly damped root, and adaptive subdivision where a
//! response turns quickly.

use crate::model::RateSensor;
use num_complex::Complex64;

/// Frequency range for every search, rad/s: three decades beyond the loop's characteristic
/// frequencies 1/T1, 1/T2, H/A (nutation) and K/H (rate-loop crossover) on each side.
pub fn search_range_rad_s(rs: &RateSensor) -> (f64, f64) {
    let chars = [
        1.0 / rs.lp.t1,
        1.0 / rs.lp.t2,
        rs.gyro.h / rs.gyro.a,
        rs.lp.k / rs.gyro.h,
    ];
    let lo = chars.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = chars.iter().copied().fold(0.0, f64::max);
    (lo * 1e-3, hi * 1e3)
}

/// A frequency grid in rad/s: log-spaced (50 points a decade) plus dense clusters around
/// each given lightly damped root (|ζ| < 0.3), sorted, positive.
pub(crate) fn grid(lo: f64, hi: f64, roots: &[Complex64]) -> Vec<f64> {
    // Degenerate ranges (parameters spanning hundreds of decades) still get a finite grid.
    let (lo, hi) = if lo > 0.0 && hi > lo && lo.is_finite() && hi.is_finite() {
        (lo, hi)
    } else {
        (1e-3, 1e9)
    };
    let decades = (hi / lo).log10().min(60.0);
    let n = ((decades * 50.0).ceil() as usize).max(2) + 1;
    let mut w: Vec<f64> = (0..n)
        .map(|i| lo * 10f64.powf(decades * i as f64 / (n - 1) as f64))
        .collect();
    for r in roots {
        let wn = r.norm();
        if wn <= 0.0 || !wn.is_finite() {
            continue;
        }
        let zeta = (-r.re / wn).abs();
        let wd = r.im.abs();
        if zeta < 0.3 && wd > lo && wd < hi {
            let half = (zeta * wn).max(1e-9 * wn);
            for k in -40..=40 {
                let x = wd + half * k as f64 * 0.25;
                if x > lo && x < hi {
                    w.push(x);
                }
            }
        }
    }
    w.sort_by(f64::total_cmp);
    w.dedup();
    w
}

/// Sample a complex frequency function on a grid, subdividing any interval over which its
/// phase turns by more than 30° or its magnitude changes by more than 3 dB (bounded depth):
/// narrow features between grid points are not skipped.
pub(crate) fn sample(f: &dyn Fn(f64) -> Complex64, base: &[f64]) -> Vec<(f64, Complex64)> {
    let mut out: Vec<(f64, Complex64)> = Vec::with_capacity(base.len() * 2);
    fn push_refined(
        f: &dyn Fn(f64) -> Complex64,
        out: &mut Vec<(f64, Complex64)>,
        (w0, v0): (f64, Complex64),
        (w1, v1): (f64, Complex64),
        depth: u32,
    ) {
        let turn = (v1 / v0).arg().abs();
        let dmag = (v1.norm() / v0.norm()).ln().abs() * (20.0 / std::f64::consts::LN_10);
        if depth < 12 && (turn > 30f64.to_radians() || dmag > 3.0 || !turn.is_finite()) {
            let wm = (w0 * w1).sqrt();
            let vm = f(wm);
            push_refined(f, out, (w0, v0), (wm, vm), depth + 1);
            push_refined(f, out, (wm, vm), (w1, v1), depth + 1);
        } else {
            out.push((w1, v1));
        }
    }
    let mut prev = (base[0], f(base[0]));
    out.push(prev);
    for &w in &base[1..] {
        let cur = (w, f(w));
        push_refined(f, &mut out, prev, cur, 0);
        prev = cur;
    }
    out
}
