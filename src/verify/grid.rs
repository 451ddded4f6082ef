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
/// the paper's loop): bisection in ln ω over 1e-6..1e12 rad/s, None without a sign change.
pub(crate) fn rate_crossover_rad_s(q: impl Fn(Complex64) -> Complex64, h: f64) -> Option<f64> {
    let g = |lw: f64| {
        let w = lw.exp();
        q(Complex64::new(0.0, w)).norm().ln() - (h * w).ln()
    };
    let (mut lo, mut hi) = (1e-6f64.ln(), 1e12f64.ln());
    let (glo, ghi) = (g(lo), g(hi));
    if !(glo > 0.0 && ghi < 0.0) {
        return None;
    }
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some((0.5 * (lo + hi)).exp())
}

/// A frequency grid in rad/s: log-spaced (50 points a decade) plus dense clusters around
/// each given lightly damped root (|ζ| < 0.3), sorted, positive.
pub(crate) fn grid(lo: f64, hi: f64, roots: &[Complex64]) -> Vec<f64> {
    grid_on(&log_grid(lo, hi), lo, hi, roots)
}

/// Degenerate ranges (parameters spanning hundreds of decades) still get a finite grid.
fn grid_range(lo: f64, hi: f64) -> (f64, f64) {
    if lo > 0.0 && hi > lo && lo.is_finite() && hi.is_finite() {
        (lo, hi)
    } else {
        (1e-3, 1e9)
    }
}

/// The log-spaced part of [`grid`] over (lo, hi), sorted: computed once by a caller that
/// builds several grids over one range (it is most of their cost, a `powf` a point).
pub(crate) fn log_grid(lo: f64, hi: f64) -> Vec<f64> {
    let (lo, hi) = grid_range(lo, hi);
    let decades = (hi / lo).log10().min(60.0);
    let n = ((decades * 50.0).ceil() as usize).max(2) + 1;
    (0..n)
        .map(|i| lo * 10f64.powf(decades * i as f64 / (n - 1) as f64))
        .collect()
}

/// [`grid`] from its log-spaced part `log` ([`log_grid`] of the same lo, hi): the clusters
/// sorted and merged into it, the same points as sorting them all together.
pub(crate) fn grid_on(log: &[f64], lo: f64, hi: f64, roots: &[Complex64]) -> Vec<f64> {
    let (lo, hi) = grid_range(lo, hi);
    let mut extra: Vec<f64> = Vec::with_capacity(81 * roots.len());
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
                    extra.push(x);
                }
            }
        }
    }
    merge_sorted(log, extra)
}

/// The sorted, deduplicated union of `sorted` (sorted by `total_cmp`) and `extra` (any
/// order): what appending, sorting and `dedup` give, by a merge.
pub(crate) fn merge_sorted(sorted: &[f64], mut extra: Vec<f64>) -> Vec<f64> {
    extra.sort_by(f64::total_cmp);
    let mut out = Vec::with_capacity(sorted.len() + extra.len());
    let mut i = 0;
    for x in extra {
        // The run of `sorted` up to x, found by galloping (x is usually near i: clusters
        // and seeds are close together) and copied whole.
        let rest = &sorted[i..];
        let mut end = 1;
        while end < rest.len() && rest[end - 1].total_cmp(&x).is_le() {
            end *= 2;
        }
        let (from, end) = (end / 2, end.min(rest.len()));
        let k = i + from + rest[from..end].partition_point(|y| y.total_cmp(&x).is_le());
        out.extend_from_slice(&sorted[i..k]);
        out.push(x);
        i = k;
    }
    out.extend_from_slice(&sorted[i..]);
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
    sample_with(f, base, |_, w| f(w))
}

/// [`sample`] given the function's values on the grid, `base_value(i, base[i])` (the same
/// as `f(base[i])`: a caller that has some of them already).
pub(crate) fn sample_with<F: Fn(f64) -> Complex64 + ?Sized, V: Fn(usize, f64) -> Complex64>(
    f: &F,
    base: &[f64],
    base_value: V,
) -> Vec<(f64, Complex64)> {
    let mut out: Vec<(f64, Complex64)> = Vec::with_capacity(base.len() * 2);
    fn push_refined<F: Fn(f64) -> Complex64 + ?Sized>(
        f: &F,
        out: &mut Vec<(f64, Complex64)>,
        (w0, v0): (f64, Complex64),
        (w1, v1): (f64, Complex64),
        depth: u32,
    ) {
        if depth < 12 && turns_quickly(v0, v1) {
            let wm = (w0 * w1).sqrt();
            let vm = f(wm);
            push_refined(f, out, (w0, v0), (wm, vm), depth + 1);
            push_refined(f, out, (wm, vm), (w1, v1), depth + 1);
        } else {
            out.push((w1, v1));
        }
    }
    let mut prev = (base[0], base_value(0, base[0]));
    out.push(prev);
    for (i, &w) in base.iter().enumerate().skip(1) {
        let cur = (w, base_value(i, w));
        push_refined(f, &mut out, prev, cur, 0);
        prev = cur;
    }
    out
}

/// `f` on the sorted points `pts`, read from `known` (`f` on the sorted points `known_pts`)
/// where a point is one of those (the same bits), else evaluated.
pub(crate) fn values_reusing<F: Fn(f64) -> Complex64>(
    pts: &[f64],
    known_pts: &[f64],
    known: &[Complex64],
    f: F,
) -> Vec<Complex64> {
    let mut j = 0;
    pts.iter()
        .map(|&w| {
            while j < known_pts.len() && known_pts[j] < w {
                j += 1;
            }
            if j < known_pts.len() && known_pts[j].to_bits() == w.to_bits() {
                known[j]
            } else {
                f(w)
            }
        })
        .collect()
}

/// Whether the response turns by more than 30° or changes by more than 3 dB from v0 to v1
/// (or either is not finite): [`turns_quickly_exact`], decided without the arctangent, the
/// hypotenuses and the logarithm wherever the ratio is clearly on one side of both limits
/// (a margin of 1e-3 relative against rounding errors of order 1e-16), else by it.
fn turns_quickly(v0: Complex64, v1: Complex64) -> bool {
    let (n0, n1) = (v0.norm_sqr(), v1.norm_sqr());
    // v1 · conj v0, the numerator of v1 / v0 (its argument, without the division; finite
    // and of a normal magnitude √(|v0|²|v1|²) where that product is normal).
    let r = Complex64::new(v1.re * v0.re + v1.im * v0.im, v1.im * v0.re - v1.re * v0.im);
    if !(n0.is_normal() && n1.is_normal() && (n0 * n1).is_normal()) {
        return turns_quickly_exact(v0, v1);
    }
    // tan 30° = 0.57735…: |arg r| < 30° well inside, > 30° well outside.
    if r.re < 0.0 || r.im.abs() > 0.578 * r.re {
        return true;
    }
    if !(r.re > 0.0 && r.im.abs() < 0.577 * r.re) {
        return turns_quickly_exact(v0, v1);
    }
    // 3 dB: |v1|²/|v0|² against 10^±0.3 = 1.99526…, 0.50119….
    let q = n1 / n0;
    if !(0.5007..=1.9972).contains(&q) {
        true
    } else if q < 1.9933 && q > 0.5017 {
        false
    } else {
        turns_quickly_exact(v0, v1)
    }
}

/// The subdivision test itself: |arg(v1/v0)| > 30°, |20 log10(|v1|/|v0|)| > 3 dB, or a
/// phase that is not finite.
#[cold]
fn turns_quickly_exact(v0: Complex64, v1: Complex64) -> bool {
    let turn = (v1 / v0).arg().abs();
    let dmag = (v1.norm() / v0.norm()).ln().abs() * (20.0 / std::f64::consts::LN_10);
    turn > 30f64.to_radians() || dmag > 3.0 || !turn.is_finite()
}

/// |a|/|b| as √(|a|²/|b|²): one square root instead of a complex division and `hypot`
/// (libm's correctly scaled hypotenuse), within a few ulps of `(a / b).norm()`; that,
/// exactly, wherever a square or the quotient is not a normal number (overflow, underflow,
/// zero, infinity, NaN).
pub(crate) fn ratio_norm(a: Complex64, b: Complex64) -> f64 {
    let (na, nb) = (a.norm_sqr(), b.norm_sqr());
    let q = na / nb;
    if na.is_normal() && nb.is_normal() && q.is_normal() {
        q.sqrt()
    } else {
        (a / b).norm()
    }
}

/// |a| as √|a|² (see [`ratio_norm`]); `a.norm()` where |a|² is not a normal number.
pub(crate) fn fast_norm(a: Complex64) -> f64 {
    let n = a.norm_sqr();
    if n.is_normal() {
        n.sqrt()
    } else {
        a.norm()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::util::rng::SplitMix64;

    /// The square-root magnitudes are within 4 ulps of the hypotenuse ones on values spread
    /// over 600 decades, and equal to them at zeros, infinities, NaN and underflow.
    #[test]
    fn fast_magnitudes_equal_hypot_ones() {
        let mut rng = SplitMix64::new(9);
        let mut u = || rng.uniform_open0();
        let mut z = || Complex64::from_polar(10f64.powf(300.0 * u() - 150.0), 7.0 * u() - 3.5);
        for _ in 0..200_000 {
            let (a, b) = (z(), z());
            let (fast, exact) = (ratio_norm(a, b), (a / b).norm());
            assert!(
                (fast - exact).abs() <= 4.0 * f64::EPSILON * exact,
                "{a} {b}"
            );
            let (fast, exact) = (fast_norm(a), a.norm());
            assert!((fast - exact).abs() <= 2.0 * f64::EPSILON * exact, "{a}");
        }
        let one = Complex64::new(1.0, 0.0);
        for x in [
            Complex64::new(0.0, 0.0),
            Complex64::new(f64::INFINITY, 1.0),
            Complex64::new(f64::NAN, 1.0),
            Complex64::new(1e-200, 1e-200),
            Complex64::new(1e200, -1e200),
        ] {
            for (a, b) in [(x, one), (one, x), (x, x)] {
                let (fast, exact) = (ratio_norm(a, b), (a / b).norm());
                assert!(fast.to_bits() == exact.to_bits() || (fast.is_nan() && exact.is_nan()));
            }
            let (fast, exact) = (fast_norm(x), x.norm());
            assert!(fast.to_bits() == exact.to_bits() || (fast.is_nan() && exact.is_nan()));
        }
    }

    /// The merged grid equals all its points sorted together and deduplicated, and so does
    /// [`merge_sorted`] on points with repeats, both signs of zero and infinities.
    #[test]
    fn merged_grid_equals_the_sorted_one() {
        let sorted_all = |mut w: Vec<f64>| {
            w.sort_by(f64::total_cmp);
            w.dedup();
            w
        };
        let mut rng = SplitMix64::new(11);
        for case in 0..300 {
            let mut u = || rng.uniform_open0();
            let lo = 10f64.powf(8.0 * u() - 6.0);
            let hi = if case % 50 == 0 {
                lo
            } else {
                lo * 10f64.powf(12.0 * u())
            };
            let roots: Vec<Complex64> = (0..(case % 6))
                .map(|_| {
                    let w = lo * (hi / lo).powf(1.2 * u() - 0.1);
                    Complex64::from_polar(w, std::f64::consts::FRAC_PI_2 + 0.4 * u() - 0.02)
                })
                .collect();
            let (l, h) = grid_range(lo, hi);
            let mut all = log_grid(lo, hi);
            for r in &roots {
                let (wn, wd) = (r.norm(), r.im.abs());
                let zeta = (-r.re / wn).abs();
                if zeta < 0.3 && wd > l && wd < h {
                    let half = (zeta * wn).max(1e-9 * wn);
                    let xs = (-40..=40).map(|k| wd + half * k as f64 * 0.25);
                    all.extend(xs.filter(|&x| x > l && x < h));
                }
            }
            assert_eq!(grid(lo, hi, &roots), sorted_all(all));
        }
        let a = [
            -f64::INFINITY,
            -1.0,
            -0.0,
            0.0,
            0.0,
            2.0,
            3.0,
            f64::INFINITY,
        ];
        let b = vec![3.0, -0.0, 0.0, 7.0, -1.0, -5.0, 3.0, f64::INFINITY, 2.5];
        let mut both = a.to_vec();
        both.extend(&b);
        assert_eq!(merge_sorted(&a, b), sorted_all(both));
    }

    /// The fast subdivision test decides as the exact one, on random pairs spread over
    /// magnitudes and phases, on pairs placed within rounding of both limits, and on zeros,
    /// infinities and NaN.
    #[test]
    fn fast_subdivision_test_decides_as_the_exact_one() {
        let mut rng = SplitMix64::new(7);
        let mut u = || rng.uniform_open0();
        let lim_arg = 30f64.to_radians();
        let lim_mag = 10f64.powf(3.0 / 20.0);
        for i in 0..400_000 {
            let v0 = Complex64::from_polar(10f64.powf(40.0 * u() - 20.0), 7.0 * u() - 3.5);
            let (mag, arg) = match i % 4 {
                0 => (10f64.powf(4.0 * u() - 2.0), 7.0 * u() - 3.5),
                // near the phase limit
                1 => (
                    10f64.powf(0.2 * u() - 0.1),
                    (lim_arg + 1e-9 * (u() - 0.5)) * if u() < 0.5 { -1.0 } else { 1.0 },
                ),
                // near the magnitude limit
                2 => (
                    lim_mag.powf(if u() < 0.5 { -1.0 } else { 1.0 }) * (1.0 + 1e-12 * (u() - 0.5)),
                    0.8 * u() - 0.4,
                ),
                _ => (1.0 + 1e-3 * (u() - 0.5), 1.0 * u() - 0.5),
            };
            let v1 = v0 * Complex64::from_polar(mag, arg);
            assert_eq!(
                turns_quickly(v0, v1),
                turns_quickly_exact(v0, v1),
                "{v0} {v1}"
            );
        }
        let z = Complex64::new(0.0, 0.0);
        let one = Complex64::new(1.0, 0.0);
        let inf = Complex64::new(f64::INFINITY, 0.0);
        let nan = Complex64::new(f64::NAN, 1.0);
        let tiny = Complex64::new(1e-200, 1e-200);
        for (a, b) in [
            (z, one),
            (one, z),
            (z, z),
            (inf, one),
            (one, inf),
            (nan, one),
        ] {
            assert_eq!(turns_quickly(a, b), turns_quickly_exact(a, b));
        }
        for (a, b) in [(one, nan), (tiny, tiny * 1.1), (tiny * 1e100, tiny * 1e100)] {
            assert_eq!(turns_quickly(a, b), turns_quickly_exact(a, b));
        }
    }
}
