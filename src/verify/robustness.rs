//! Robustness of the coupled two-axis loop: peaks of the 2×2 output sensitivity S, of the
//! complementary sensitivity T and of (S − T)/2 (the balanced disk margin), and the
//! damping and decay rate of the closed-loop poles.
//!
//! The real 2×2 loop of eqs. (1)-(2) is L(s) = P(s) C(s) with
//! P = [[A s², H s], [−H s, A s²]]⁻¹ and C = Q [[0, 1], [−1, 0]], so L = a I + b J with
//! J = [[0, −1], [1, 0]]: a normal matrix whose eigenvalues at s = jω are the complex loop
//! L_c(jω) = Q/(s(H + jAs)) and conj L_c(−jω) (docs/model.md). Every function f of L
//! (S = (I + L)⁻¹, T = L (I + L)⁻¹, (S − T)/2) is normal with the eigenvalues f(L_c(jω))
//! and conj f(L_c(−jω)), so σ_max f(L)(jω) = max(|f(L_c(jω))|, |f(L_c(−jω))|): the peak
//! over ω of σ_max is the peak of |f(L_c)| over negative and positive frequencies.
//! Each half is searched on the verifier's grid (clustered at the lightly damped closed-loop
//! poles) and every local maximum refined by golden section, as the main-channel peak.

use super::channels::{band_max_bounded, with_ends};
use super::grid::{grid, search_range_rad_s};
use super::poles::Pole;
use crate::model::controller::Zpk;
use crate::model::RateSensor;
use num_complex::Complex64;
use std::f64::consts::TAU;

/// The peak over frequency of σ_max of a 2×2 closed-loop transfer matrix.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SigmaPeak {
    /// 20 log10 max_ω σ_max, dB.
    pub peak_db: f64,
    /// Where, Hz: the frequency of the complex loop, negative on its negative half.
    pub freq_hz: f64,
}

/// Balanced (skew 0) disk margin of the 2×2 loop, both channels perturbed at once
/// (Seiler, Packard, Gahinet 2020): α = 1 / max_ω σ_max((S − T)/2).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DiskMargin {
    /// α, the radius of the disk of complex gain perturbations tolerated (0: unstable).
    pub alpha: f64,
    /// 20 log10((2 + α)/(2 − α)), dB (None: α >= 2, any gain increase is tolerated).
    pub gain_margin_db: Option<f64>,
    /// 2 atan(α/2), degrees.
    pub phase_margin_deg: f64,
    /// Frequency of the peak of σ_max((S − T)/2), Hz (complex-loop convention).
    pub freq_hz: f64,
}

impl DiskMargin {
    /// The gain margin (None: α >= 2, any gain increase) and phase margin, degrees, of a
    /// balanced disk of radius α: 20 log10((2 + α)/(2 − α)) and 2 atan(α/2) (Seiler,
    /// Packard, Gahinet 2020). The conversion is the model's, shared with the optimizer.
    pub fn margins_of_alpha(alpha: f64) -> (Option<f64>, f64) {
        (
            (alpha < 2.0).then(|| 20.0 * ((2.0 + alpha) / (2.0 - alpha)).log10()),
            (2.0 * (alpha / 2.0).atan()).to_degrees(),
        )
    }
}

/// Everything this module reports about one loop.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Robustness {
    /// Output sensitivity S = (I + L)⁻¹.
    pub sensitivity: SigmaPeak,
    /// Complementary sensitivity T = L (I + L)⁻¹.
    pub complementary: SigmaPeak,
    pub disk: DiskMargin,
    /// Least damping ratio −Re p/|p| over the closed-loop poles.
    pub min_damping: f64,
    /// −max Re p over the closed-loop poles, 1/s: the decay rate of the slowest mode
    /// (negative when the loop is unstable).
    pub min_decay_rate_per_s: f64,
}

/// Peak of |f(L_c(jω))| over ω in ±[lo, hi] (rad/s): (value, signed frequency rad/s), on
/// the search points `pts` of each half and the loop `ls` there (empty: no range, -∞). Generic
/// over f so that it is inlined into the refinement. `f_bound(m)` bounds f(l) (as
/// computed) over |l| <= m: brackets where [`loop_magnitude_bound`] makes it lower than the
/// peak so far (the tails, where f is at its asymptote to rounding) are not refined.
fn peak_both_halves<F: Fn(Complex64) -> f64, G: Fn(f64) -> f64>(
    rs: &RateSensor,
    f: F,
    f_bound: G,
    pts: &[f64],
    ls: &[Vec<Complex64>; 2],
) -> (f64, f64) {
    let mut best = (f64::NEG_INFINITY, 0.0);
    if pts.is_empty() {
        return best;
    }
    let zpk = rs.controller.zpk();
    for (sign, l) in [-1.0, 1.0].into_iter().zip(ls) {
        let g = |w: f64| f(rs.complex_loop(Complex64::new(0.0, sign * w)));
        let vals: Vec<f64> = l.iter().map(|&l| f(l)).collect();
        let bound = |a: f64, b: f64| f_bound(loop_magnitude_bound(rs, &zpk, sign, a, b));
        let (w, v) = band_max_bounded(&g, pts, &vals, bound);
        if v > best.0 {
            best = (v, sign * w);
        }
    }
    best
}

/// An upper bound of |L_c(j·sign·ω)| over ω in [a, b] (rad/s), ∞ where none is proved:
/// |L_c| = |Q(jω)| / (ω |H − sign·Aω|), |Q| bounded by the controller's zero-pole-gain
/// form (`Zpk::magnitude_bound`), and ω |H − sign·Aω| (A, H > 0) over an interval without
/// its root H/A least at an end (concave on (0, H/A), increasing beyond it and on the
/// negative half). The ends are widened by 1e-12 (the search's points round), the bound by
/// 1e-9 (the loop's evaluation rounds).
fn loop_magnitude_bound(rs: &RateSensor, zpk: &Zpk, sign: f64, a: f64, b: f64) -> f64 {
    let (aa, h) = (rs.gyro.a, rs.gyro.h);
    let (a, b) = (a * (1.0 - 1e-12), b * (1.0 + 1e-12));
    let nut = h / aa;
    let crosses_pole = sign > 0.0 && a <= nut && nut <= b;
    if !(a > 0.0 && b >= a && aa > 0.0 && h > 0.0 && nut.is_finite()) || crosses_pole {
        return f64::INFINITY;
    }
    let g = |w: f64| (w * (h - sign * aa * w)).abs();
    let m = zpk.magnitude_bound(a, b) / g(a).min(g(b)) * (1.0 + 1e-9);
    if m.is_nan() {
        f64::INFINITY
    } else {
        m
    }
}

/// Bounds of |S|, |T| and |(S − T)/2| over |l| <= m < 1/2: 1/(1 − m), m/(1 − m),
/// (1 + m)/(2 (1 − m)), with 1e-9 for rounding; ∞ for larger m.
fn sigma_bound(m: f64, f: fn(f64) -> f64) -> f64 {
    if m < 0.5 {
        f(m) * (1.0 + 1e-9)
    } else {
        f64::INFINITY
    }
}
const SIGMA_BOUNDS: [fn(f64) -> f64; 3] = [
    |m| 1.0 / (1.0 - m),
    |m| m / (1.0 - m),
    |m| (1.0 + m) / (2.0 * (1.0 - m)),
];

/// |S|, |T| and |(S − T)/2| as functions of the complex loop l: |1/(1 + l)|, |l/(1 + l)|,
/// |(1 − l)/(2 (1 + l))|, each as [`ratio_norm`].
#[cfg(test)]
const SIGMA_FUNCTIONS: [fn(Complex64) -> f64; 3] = [sens_mag, comp_mag, disk_mag];

/// |S| = |1/(1 + l)| (see [`SIGMA_FUNCTIONS`]).
fn sens_mag(l: Complex64) -> f64 {
    ratio_norm(Complex64::new(1.0, 0.0), 1.0 + l)
}

/// |T| = |l/(1 + l)|.
fn comp_mag(l: Complex64) -> f64 {
    ratio_norm(l, 1.0 + l)
}

/// |(S − T)/2| = |(1 − l)/(2 (1 + l))|.
fn disk_mag(l: Complex64) -> f64 {
    0.5 * ratio_norm(1.0 - l, 1.0 + l)
}

/// |a|/|b| as √(|a|²/|b|²), one square root in place of the complex quotient's `hypot`
/// (within a few ulps of it); the quotient's magnitude itself where a square or their
/// ratio is not a normal number (overflow, underflow, zero, infinity, NaN).
fn ratio_norm(a: Complex64, b: Complex64) -> f64 {
    let (na, nb) = (a.norm_sqr(), b.norm_sqr());
    let q = na / nb;
    if na.is_normal() && nb.is_normal() && q.is_normal() {
        q.sqrt()
    } else {
        (a / b).norm()
    }
}

/// Sensitivity and complementary peaks, disk margin, damping and decay of a loop whose
/// closed-loop poles are `poles`.
pub fn robustness(rs: &RateSensor, poles: &[Pole]) -> Robustness {
    let roots: Vec<Complex64> = poles.iter().map(|p| Complex64::new(p.re, p.im)).collect();
    let (lo, hi) = search_range_rad_s(rs);
    let pts = if hi > lo {
        with_ends(grid(lo, hi, &roots), lo, hi)
    } else {
        Vec::new()
    };
    // The loop on each half, once for the three functions searched.
    let ls = [-1.0, 1.0].map(|sign: f64| {
        pts.iter()
            .map(|&w| rs.complex_loop(Complex64::new(0.0, sign * w)))
            .collect::<Vec<_>>()
    });
    // Each function passed as itself (not through the array of pointers), so that it is
    // inlined into the search.
    let [bs, bt, bd] = SIGMA_BOUNDS;
    let s = peak_both_halves(rs, sens_mag, |m| sigma_bound(m, bs), &pts, &ls);
    let t = peak_both_halves(rs, comp_mag, |m| sigma_bound(m, bt), &pts, &ls);
    let d = peak_both_halves(rs, disk_mag, |m| sigma_bound(m, bd), &pts, &ls);
    Robustness::from_peaks(s, t, d, poles)
}

impl Robustness {
    /// From the peaks (value, ω in rad/s) of σ_max of S, T and (S − T)/2 and the closed-loop
    /// poles: the peaks in dB, the balanced disk margin α = 1/peak of (S − T)/2 (an unstable
    /// loop has none: α = 0), the least damping and the decay rate −max Re p. Shared by the
    /// complex-loop verifier and the 2×2 one (`verify::unit`), which find the peaks apart.
    pub(crate) fn from_peaks(
        (vs, ws): (f64, f64),
        (vt, wt): (f64, f64),
        (sd, wd): (f64, f64),
        poles: &[Pole],
    ) -> Self {
        let stable = !poles.is_empty() && poles.iter().all(|p| p.re < 0.0);
        let peak = |v: f64, w: f64| SigmaPeak {
            peak_db: 20.0 * v.log10(),
            freq_hz: w / TAU,
        };
        let alpha = if stable && sd > 0.0 { 1.0 / sd } else { 0.0 };
        let (gain_margin_db, phase_margin_deg) = DiskMargin::margins_of_alpha(alpha);
        Robustness {
            sensitivity: peak(vs, ws),
            complementary: peak(vt, wt),
            disk: DiskMargin {
                alpha,
                gain_margin_db,
                phase_margin_deg,
                freq_hz: wd / TAU,
            },
            min_damping: poles
                .iter()
                .map(|p| p.damping)
                .fold(f64::INFINITY, f64::min),
            min_decay_rate_per_s: -poles.iter().map(|p| p.re).fold(f64::NEG_INFINITY, f64::max),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;

    /// [`ratio_norm`] is within 4 ulps of the complex quotient's magnitude on values spread
    /// over 300 decades, and equal to it at zeros, infinities, NaN and underflow.
    #[test]
    fn ratio_norm_is_the_quotient_magnitude() {
        let mut rng = crate::util::rng::SplitMix64::new(9);
        let mut u = || rng.uniform_open0();
        let mut z = || Complex64::from_polar(10f64.powf(300.0 * u() - 150.0), 7.0 * u() - 3.5);
        for _ in 0..100_000 {
            let (a, b) = (z(), z());
            let (fast, exact) = (ratio_norm(a, b), (a / b).norm());
            assert!(
                (fast - exact).abs() <= 4.0 * f64::EPSILON * exact,
                "{a} {b}"
            );
        }
        let one = Complex64::new(1.0, 0.0);
        for x in [
            Complex64::new(0.0, 0.0),
            Complex64::new(f64::INFINITY, 1.0),
            Complex64::new(f64::NAN, 1.0),
            Complex64::new(1e-200, 1e-200),
        ] {
            for (a, b) in [(x, one), (one, x), (x, x)] {
                let (fast, exact) = (ratio_norm(a, b), (a / b).norm());
                assert!(fast.to_bits() == exact.to_bits() || (fast.is_nan() && exact.is_nan()));
            }
        }
    }

    /// The disk-margin conversion against the disk itself: a gain f is in the balanced disk
    /// of radius α when |δ| <= α, δ = 2 (f − 1)/(f + 1). The real gain 10^(gm/20) and the
    /// unit phase e^(j pm) that the conversion gives must lie on its boundary, |δ| = α.
    #[test]
    fn disk_margins_lie_on_the_disk() {
        for alpha in [0.05, 0.5, 0.8685, 1.0, 1.9] {
            let (gm, pm) = DiskMargin::margins_of_alpha(alpha);
            let delta = |f: Complex64| (2.0 * (f - 1.0) / (f + 1.0)).norm();
            let f_gain = Complex64::new(10f64.powf(gm.unwrap() / 20.0), 0.0);
            assert!((delta(f_gain) - alpha).abs() < 1e-12, "gain, α = {alpha}");
            let f_phase = Complex64::from_polar(1.0, pm.to_radians());
            assert!((delta(f_phase) - alpha).abs() < 1e-12, "phase, α = {alpha}");
        }
        assert_eq!(DiskMargin::margins_of_alpha(2.0).0, None);
        // By hand: α = 1 gives 20 log10 3 dB and 2 atan(1/2).
        let (gm, pm) = DiskMargin::margins_of_alpha(1.0);
        assert!((gm.unwrap() - 9.542_425_094).abs() < 1e-9);
        assert!((pm - 53.130_102_354).abs() < 1e-9);
    }

    /// Catalog loops with the gain and time constants scaled, with their closed-loop poles
    /// (and as complex numbers).
    fn scaled_catalog_loops() -> Vec<(RateSensor, Vec<Pole>, Vec<Complex64>)> {
        let mut v = Vec::new();
        for e in catalog::all() {
            for (fk, f1, f2) in [(1.0, 1.0, 1.0), (2.5, 0.3, 1.7), (0.4, 3.0, 0.5)] {
                let lp = crate::model::Controller::from(e.lp).scaled(&[fk, f1, f2]);
                let rs = RateSensor::new(e.gyro.clone(), lp);
                let poles = super::super::poles::closed_loop_poles(&rs);
                let roots = poles.iter().map(|p| Complex64::new(p.re, p.im)).collect();
                v.push((rs, poles, roots));
            }
        }
        v
    }

    /// The bounded peak search equals one unbounded [`band_max`] per function and half, on
    /// catalog loops with the gain and time constants scaled.
    #[test]
    fn bounded_peaks_equal_one_search_per_function() {
        use super::super::channels::band_max;
        for (rs, poles, roots) in scaled_catalog_loops() {
            let (lo, hi) = search_range_rad_s(&rs);
            let reference = |f: &dyn Fn(Complex64) -> f64| {
                let mut best = (f64::NEG_INFINITY, 0.0);
                for sign in [-1.0, 1.0] {
                    let g = |w: f64| f(rs.complex_loop(Complex64::new(0.0, sign * w)));
                    let (w, v) = band_max(&g, lo, hi, &roots).unwrap();
                    if v > best.0 {
                        best = (v, sign * w);
                    }
                }
                (20.0 * best.0.log10(), best.1 / TAU)
            };
            let r = robustness(&rs, &poles);
            let [fs, ft, fd] = SIGMA_FUNCTIONS;
            let s = reference(&fs);
            assert_eq!((r.sensitivity.peak_db, r.sensitivity.freq_hz), s);
            let t = reference(&ft);
            assert_eq!((r.complementary.peak_db, r.complementary.freq_hz), t);
            let d = reference(&fd);
            assert_eq!(r.disk.freq_hz, d.1);
            let sd = 10f64.powf(d.0 / 20.0);
            assert!((r.disk.alpha * sd - 1.0).abs() < 1e-12 || r.disk.alpha == 0.0);
        }
    }

    /// The bounds of the loop's magnitude and of |S|, |T|, |(S − T)/2| hold at random points
    /// of random grid brackets of catalog loops with scaled gain and time constants, both
    /// halves; and they are tight enough to skip the tails (|S| within 1e-6 of 1 over the
    /// last decade of the MG-4 range).
    #[test]
    fn loop_and_sigma_bounds_hold() {
        let mut rng = crate::util::rng::SplitMix64::new(21);
        let mut u = || rng.uniform_open0();
        let mut finite = 0;
        for e in catalog::all() {
            for _ in 0..20 {
                let mut f = |s: f64| (s * (2.0 * u() - 1.0)).exp();
                let lp = crate::model::Controller::from(e.lp).scaled(&[f(1.5), f(1.5), f(1.5)]);
                let rs = RateSensor::new(e.gyro.clone(), lp);
                let (lo, hi) = search_range_rad_s(&rs);
                let pts = with_ends(grid(lo, hi, &[]), lo, hi);
                for i in (1..pts.len() - 1).step_by(3) {
                    let (a, b) = (pts[i - 1], pts[i + 1]);
                    for sign in [-1.0, 1.0] {
                        let m = loop_magnitude_bound(&rs, &rs.controller.zpk(), sign, a, b);
                        finite += usize::from(m.is_finite());
                        for x in [a, b, a + (b - a) * u(), a + (b - a) * u()] {
                            let l = rs.complex_loop(Complex64::new(0.0, sign * x));
                            assert!(l.norm() <= m, "{x} {l} {m}");
                            for (g, bound) in SIGMA_FUNCTIONS.iter().zip(SIGMA_BOUNDS) {
                                assert!(g(l) <= sigma_bound(m, bound));
                            }
                        }
                    }
                }
            }
        }
        assert!(finite > 10_000, "{finite}");
        let e = catalog::find("MG-4").unwrap();
        let rs = RateSensor::new(e.gyro.clone(), e.lp);
        let (_, hi) = search_range_rad_s(&rs);
        for sign in [-1.0, 1.0] {
            let m = loop_magnitude_bound(&rs, &rs.controller.zpk(), sign, 0.1 * hi, hi);
            assert!(sigma_bound(m, SIGMA_BOUNDS[0]) < 1.0 + 1e-6, "{m}");
        }
    }

    /// S + T = I and (S − T)/2 → ±1/2 at both ends, on the MG-4 catalog loop.
    #[test]
    fn peaks_of_the_catalog_loop_are_consistent() {
        let e = catalog::find("MG-4").unwrap();
        let rs = RateSensor::new(e.gyro.clone(), e.lp);
        let poles = super::super::poles::closed_loop_poles(&rs);
        let r = robustness(&rs, &poles);
        let a = r.disk.alpha;
        // S + T = I: |S| and |T| differ by at most 1 at every frequency, so the peaks
        // (linear) differ by at most 1.
        let s = 10f64.powf(r.sensitivity.peak_db / 20.0);
        let t = 10f64.powf(r.complementary.peak_db / 20.0);
        assert!((s - t).abs() <= 1.0 + 1e-9);
        // The disk peak is at least 1/2 (its high-frequency value): α <= 2; and
        // σ((S − T)/2) <= (σ(S) + σ(T))/2 bounds it: α >= 2/(M_s + M_t) (docs/model.md).
        assert!(a <= 2.0);
        assert!(a >= 2.0 / (s + t) - 1e-12, "α {a}, M_s {s}, M_t {t}");
    }
}
