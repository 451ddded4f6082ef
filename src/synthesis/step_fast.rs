//! The optimizer's own step overshoot and settling time (not the verifier's): the
//! main-channel unit step
//! y(t) = y_f + Σ r_i e^{p_i t} by partial fractions over the closed-loop poles p_i (the
//! roots of the characteristic polynomial the evaluator computes anyway for the damping),
//! r_i = num(p_i)/(p_i den'(p_i)).
//!
//! Time grid: piecewise uniform, the step set by the fastest mode still above a tolerance
//! (`StepSettings::samples_per_period` per 2π/|p|), so a fast mode sets the step only while
//! it lasts. The scan stops as soon as the envelope bound y ≤ y_f + Σ |r_i| e^{Re p_i t}
//! shows that no later time can exceed the maximum found (or at `max_samples`); the
//! maximum is refined by a parabola through its neighbours and Newton steps on y'.
//!
//! Settling time to ±b: the envelope bound |y/y_f − 1| ≤ Σ |r_i| e^{Re p_i t} gives a time
//! t_b after which the step stays inside (bisection); the scan runs back from t_b, the step
//! set by the fastest mode visible at each sample, to the first sample outside the band,
//! and the last exit is bisected between it and the sample after.
//!
//! Fallback (residues spoilt by a near-repeated pole: y(0) ≠ 0): exact discretization of
//! a controllable canonical realization in frequency-scaled time (a step input is constant,
//! so the samples are exact), on a uniform grid of `fallback_samples` steps over
//! `horizon_time_constants` of the slowest pole.

use super::settings::StepSettings;
use num_complex::Complex64;
use std::f64::consts::TAU;

/// p(z) for ascending real coefficients.
fn horner(c: &[f64], z: Complex64) -> Complex64 {
    c.iter()
        .rev()
        .fold(Complex64::new(0.0, 0.0), |acc, &a| acc * z + a)
}

/// p'(z) for ascending real coefficients.
fn horner_derivative(c: &[f64], z: Complex64) -> Complex64 {
    c.iter()
        .enumerate()
        .skip(1)
        .rev()
        .fold(Complex64::new(0.0, 0.0), |acc, (i, &a)| {
            acc * z + a * i as f64
        })
}

/// One mode of the normalized response y/y_f: weight r (doubled for a complex pair,
/// whose conjugate is dropped) and pole p.
#[derive(Debug, Clone, Copy)]
struct Mode {
    p: Complex64,
    r: Complex64,
}

/// The modes of the step of num/den (ascending coefficients, num of lower degree) whose
/// poles are `roots`, normalized by the final value; None where the residues fail the
/// check y(0) = 0 (a near-repeated pole: the fallback). The caller has checked that the
/// poles are stable and the final value finite and nonzero.
fn modes_of(num: &[f64], den: &[f64], roots: &[Complex64], st: &StepSettings) -> Option<Vec<Mode>> {
    let y_f = num[0] / den[0];
    let mut modes = Vec::with_capacity(roots.len());
    let mut y0 = 1.0;
    for &p in roots {
        let r = horner(num, p) / (p * horner_derivative(den, p)) / y_f;
        y0 += r.re;
        if p.im.abs() <= 1e-12 * p.norm() {
            modes.push(Mode {
                p: Complex64::new(p.re, 0.0),
                r: Complex64::new(r.re, 0.0),
            });
        } else if p.im > 0.0 {
            modes.push(Mode { p, r: 2.0 * r });
        }
    }
    let ok =
        y0.is_finite() && y0.abs() <= st.residue_check && modes.iter().all(|m| m.r.is_finite());
    ok.then_some(modes)
}

/// The slowest decay rate −max Re p of `roots` when the step has a finite nonzero final
/// value and every pole is in the open left half-plane.
fn stable_decay(num: &[f64], den: &[f64], roots: &[Complex64]) -> Option<f64> {
    let y_f = num[0] / den[0];
    let sigma_min = roots.iter().map(|p| -p.re).fold(f64::INFINITY, f64::min);
    (sigma_min > 0.0 && y_f.is_finite() && y_f != 0.0).then_some(sigma_min)
}

/// Overshoot, percent, of the step of num/den (ascending coefficients, num of lower
/// degree) whose poles (roots of den) are `roots`; infinite if a pole is not in the open
/// left half-plane or the final value is not finite.
pub(super) fn overshoot_pct(
    num: &[f64],
    den: &[f64],
    roots: &[Complex64],
    st: &StepSettings,
) -> f64 {
    let Some(sigma_min) = stable_decay(num, den, roots) else {
        return f64::INFINITY;
    };
    let peak = match modes_of(num, den, roots, st) {
        Some(modes) => peak_of_modes(&modes, st),
        None => {
            let (_, ys) = discretized_step(num, den, roots, sigma_min, st);
            ys.iter().fold(
                0.0f64,
                |m, &y| if y.is_nan() { f64::INFINITY } else { m.max(y) },
            )
        }
    };
    100.0 * (peak - 1.0).max(0.0)
}

/// Settling time, s, of the step of num/den (as [`overshoot_pct`]) to ±`band` (a fraction
/// of the final value): the last time |y/y_f − 1| > band (see the module doc); infinite
/// for an unstable loop or one not settled within the scan or the fallback's horizon.
pub(super) fn settling_time_s(
    num: &[f64],
    den: &[f64],
    roots: &[Complex64],
    band: f64,
    st: &StepSettings,
) -> f64 {
    let Some(sigma_min) = stable_decay(num, den, roots) else {
        return f64::INFINITY;
    };
    match modes_of(num, den, roots, st) {
        Some(modes) => settling_of_modes(&modes, band, st),
        None => {
            let (dt, ys) = discretized_step(num, den, roots, sigma_min, st);
            match ys.iter().rposition(|y| !((y - 1.0).abs() <= band)) {
                None => 0.0,
                Some(k) if k + 1 == ys.len() => f64::INFINITY,
                // samples are at (k + 1)·dt; the exit between the last outside and the next
                Some(k) => {
                    let (a, b) = ((ys[k] - 1.0).abs() - band, (ys[k + 1] - 1.0).abs() - band);
                    dt * (k as f64 + 1.0 + a / (a - b))
                }
            }
        }
    }
}

/// [`settling_time_s`] from the modes.
fn settling_of_modes(modes: &[Mode], band: f64, st: &StepSettings) -> f64 {
    // |r| of each mode and the step its period sets, once (not per bisection or sample)
    let weights: Vec<f64> = modes.iter().map(|m| m.r.norm()).collect();
    let steps: Vec<f64> = modes
        .iter()
        .map(|m| TAU / (st.samples_per_period * m.p.norm()))
        .collect();
    let envelope = |t: f64| {
        modes
            .iter()
            .zip(&weights)
            .map(|(m, w)| w * (m.p.re * t).exp())
            .sum::<f64>()
    };
    // t_b: the envelope is within the band from there on (any such time bounds the last
    // exit; a closer one only saves samples of the scan).
    let slowest = modes.iter().map(|m| -m.p.re).fold(f64::INFINITY, f64::min);
    let mut hi = 1.0 / slowest;
    while envelope(hi) > band {
        hi *= 2.0;
        if !hi.is_finite() {
            return f64::INFINITY;
        }
    }
    let mut lo = 0.0;
    for _ in 0..ENVELOPE_BISECTIONS {
        let mid = 0.5 * (lo + hi);
        if envelope(mid) > band {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    // Back from t_b, the modes advanced by e^{-p h}: a mode below a hundredth of the band
    // no longer sets the step h.
    let visible_sq = (0.01 * band).powi(2);
    let mut z: Vec<Complex64> = modes.iter().map(|m| m.r * (m.p * hi).exp()).collect();
    let mut back = vec![Complex64::new(0.0, 0.0); modes.len()];
    let mut h_back = f64::NAN;
    let (mut t, mut inside_at) = (hi, hi);
    for _ in 0..st.max_samples {
        let h = steps
            .iter()
            .zip(&z)
            .filter(|(_, z)| z.norm_sqr() > visible_sq)
            .map(|(&h, _)| h)
            .fold(f64::INFINITY, f64::min)
            .min(t);
        if !(h > 0.0) {
            return 0.0;
        }
        if h != h_back {
            for (b, m) in back.iter_mut().zip(modes) {
                *b = (-m.p * h).exp();
            }
            h_back = h;
        }
        let mut y = 1.0;
        for (z, b) in z.iter_mut().zip(&back) {
            *z *= b;
            y += z.re;
        }
        t = if h == t { 0.0 } else { t - h };
        if (y - 1.0).abs() > band {
            return last_exit(modes, band, t, inside_at);
        }
        if t == 0.0 {
            return 0.0;
        }
        inside_at = t;
    }
    // not resolved within the scan: the envelope's bound
    hi
}

/// The time in [a, b] where |y/y_f − 1| falls to `band` (outside at a, inside at b), by
/// the Illinois variant of regula falsi on the exact modes.
fn last_exit(modes: &[Mode], band: f64, a: f64, b: f64) -> f64 {
    let g = |t: f64| (y_at(modes, t) - 1.0).abs() - band;
    let (mut a, mut b) = (a, b);
    let (mut ga, mut gb) = (g(a), g(b));
    let mut side = 0;
    for _ in 0..EXIT_STEPS {
        if !(ga > 0.0 && gb <= 0.0) || b - a <= 1e-13 * b {
            break;
        }
        let c = (b - gb * (b - a) / (gb - ga)).clamp(a, b);
        let gc = g(c);
        if gc > 0.0 {
            (a, ga) = (c, gc);
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        } else {
            (b, gb) = (c, gc);
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
        }
        if gc.abs() <= 1e-12 * band {
            break;
        }
    }
    b
}

/// Bisections of the envelope's bound (a 2^-12 bracket: it only starts the scan).
const ENVELOPE_BISECTIONS: usize = 12;

/// At most this many steps of [`last_exit`] (it converges in a few).
const EXIT_STEPS: usize = 60;

/// y/y_f at t from the modes.
fn y_at(modes: &[Mode], t: f64) -> f64 {
    1.0 + modes
        .iter()
        .map(|m| (m.r * (m.p * t).exp()).re)
        .sum::<f64>()
}

/// Maximum of y/y_f over t >= 0 from the modes (see the module doc).
fn peak_of_modes(modes: &[Mode], st: &StepSettings) -> f64 {
    let tol = st.mode_tolerance;
    let seg = st.segment_steps;
    let mut t = 0.0;
    let mut samples = 0usize;
    // (t, y) of the sample before the maximum, the maximum, and the one after.
    let mut best: [(f64, f64); 3] = [(0.0, 0.0); 3];
    let mut need_next = false;
    let mut prev: (f64, f64) = (0.0, 0.0);
    let mut z = vec![Complex64::new(0.0, 0.0); modes.len()];
    let mut f = vec![Complex64::new(0.0, 0.0); modes.len()];
    let mut active = vec![false; modes.len()];
    while samples < st.max_samples {
        // Envelope and step from the modes still visible at t.
        let mut env = 0.0;
        let mut h = f64::INFINITY;
        for (i, m) in modes.iter().enumerate() {
            let e = m.r.norm() * (m.p.re * t).exp();
            env += e;
            active[i] = e > tol;
            if active[i] {
                h = h.min(TAU / (st.samples_per_period * m.p.norm()));
            }
        }
        if env <= (best[1].1 - 1.0).max(0.0) + tol || !h.is_finite() {
            break;
        }
        for (i, m) in modes.iter().enumerate() {
            if active[i] {
                z[i] = m.r * (m.p * t).exp();
                f[i] = (m.p * h).exp();
            }
        }
        for k in 1..=seg {
            let tk = t + k as f64 * h;
            let mut y = 1.0;
            for i in 0..modes.len() {
                if active[i] {
                    z[i] *= f[i];
                    y += z[i].re;
                }
            }
            if need_next {
                best[2] = (tk, y);
                need_next = false;
            }
            if y > best[1].1 {
                best = [prev, (tk, y), (tk, y)];
                need_next = true;
            }
            prev = (tk, y);
        }
        t += seg as f64 * h;
        samples += seg;
    }
    refine_parabola(modes, best)
}

/// The vertex of the parabola through the maximum and its neighbours, polished by Newton
/// steps on y'(t) = Σ Re(r p e^{pt}) (exact derivatives of the modes) inside the bracket;
/// the best of it and the sampled maximum.
fn refine_parabola(modes: &[Mode], [(t0, y0), (t1, y1), (t2, y2)]: [(f64, f64); 3]) -> f64 {
    let (d0, d2) = (t1 - t0, t2 - t1);
    if !(d0 > 0.0 && d2 > 0.0) {
        return y1;
    }
    // Divided differences: y ≈ y1 + b (t − t1) + c (t − t1)².
    let s0 = (y1 - y0) / d0;
    let s2 = (y2 - y1) / d2;
    let c = (s2 - s0) / (d0 + d2);
    if !(c < 0.0) {
        return y1;
    }
    let b = s0 + c * d0;
    let mut t = (t1 - b / (2.0 * c)).clamp(t0, t2);
    for _ in 0..NEWTON_STEPS {
        let (mut d1, mut dd) = (0.0, 0.0);
        for m in modes {
            let e = m.r * m.p * (m.p * t).exp();
            d1 += e.re;
            dd += (e * m.p).re;
        }
        if !(dd < 0.0) {
            break;
        }
        t = (t - d1 / dd).clamp(t0, t2);
    }
    y1.max(y_at(modes, t))
}

/// Newton steps of the peak refinement (quadratic convergence from the parabola's vertex).
const NEWTON_STEPS: usize = 3;

/// Samples of y/y_f at k·dt, k = 1..=`fallback_samples` (dt returned, s), by exact
/// discretization of a controllable canonical realization in frequency-scaled time (the
/// fallback of the module doc); a non-finite sample is NaN.
fn discretized_step(
    num: &[f64],
    den: &[f64],
    roots: &[Complex64],
    sigma_min: f64,
    st: &StepSettings,
) -> (f64, Vec<f64>) {
    use nalgebra::{DMatrix, DVector};
    let n = den.len() - 1;
    let y_f = num[0] / den[0];
    // s = c σ, c the geometric mean of the pole magnitudes; monic in σ.
    let c = (roots.iter().map(|p| p.norm().ln()).sum::<f64>() / roots.len() as f64).exp();
    let lead = den[n] * c.powi(n as i32);
    let b: Vec<f64> = (0..n).map(|i| den[i] * c.powi(i as i32) / lead).collect();
    let a: Vec<f64> = (0..n)
        .map(|i| num.get(i).copied().unwrap_or(0.0) * c.powi(i as i32) / lead)
        .collect();
    let tau_end = c * st.horizon_time_constants / sigma_min;
    let steps = st.fallback_samples;
    let dtau = tau_end / steps as f64;
    // [[A, B], [0, 0]] dτ, A companion (last row −b), B = e_n.
    let mut m = DMatrix::<f64>::zeros(n + 1, n + 1);
    for i in 0..n - 1 {
        m[(i, i + 1)] = dtau;
    }
    for j in 0..n {
        m[(n - 1, j)] = -b[j] * dtau;
    }
    m[(n - 1, n)] = dtau;
    let e = m.exp();
    let phi = e.view((0, 0), (n, n)).into_owned();
    let gamma: DVector<f64> = e.view((0, n), (n, 1)).column(0).into_owned();
    let mut x = DVector::<f64>::zeros(n);
    let ys = (0..steps)
        .map(|_| {
            x = &phi * &x + &gamma;
            let y = a.iter().zip(x.iter()).map(|(ai, xi)| ai * xi).sum::<f64>() / y_f;
            if y.is_finite() {
                y
            } else {
                f64::NAN
            }
        })
        .collect();
    (dtau / c, ys)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Second order ω²/(s² + 2ζω s + ω²): overshoot exp(−πζ/√(1−ζ²)), closed form.
    #[test]
    fn second_order_overshoot_by_closed_form() {
        let st = StepSettings::default();
        for (zeta, w) in [(0.1, 10.0), (0.5, 1e4), (0.8, 3.0)] {
            let num = [w * w];
            let den = [w * w, 2.0 * zeta * w, 1.0];
            let wd = w * (1.0f64 - zeta * zeta).sqrt();
            let roots = [
                Complex64::new(-zeta * w, wd),
                Complex64::new(-zeta * w, -wd),
            ];
            let want = 100.0 * (-std::f64::consts::PI * zeta / (1.0f64 - zeta * zeta).sqrt()).exp();
            let got = overshoot_pct(&num, &den, &roots, &st);
            assert!((got - want).abs() < 1e-9 * want, "{zeta}: {got} vs {want}");
            let (_, ys) = discretized_step(&num, &den, &roots, zeta * w, &st);
            let fb = 100.0 * (ys.iter().fold(0.0f64, |m, &y| m.max(y)) - 1.0);
            assert!((fb - want).abs() < 0.05, "fallback {zeta}: {fb} vs {want}");
        }
    }

    /// A double pole (residues undefined, the fallback): (2s + 1)/(s + 1)² has the step
    /// y = 1 + (t − 1) e^{−t}, by hand, whose maximum is 1 + e^{−2} at t = 2.
    #[test]
    fn double_pole_falls_back() {
        let st = StepSettings::default();
        let roots = [Complex64::new(-1.0, 0.0), Complex64::new(-1.0, 0.0)];
        let got = overshoot_pct(&[1.0, 2.0], &[1.0, 2.0, 1.0], &roots, &st);
        let want = 100.0 * (-2.0f64).exp();
        assert!((got - want).abs() < 0.05, "{got} vs {want}");
    }

    /// First order 1/(1 + τs): y = 1 − e^{−t/τ} settles to ±b at τ ln(1/b); the double
    /// pole of [`double_pole_falls_back`] (the fallback) at the root of (1 + t) e^{−t} = b.
    #[test]
    fn settling_by_closed_forms() {
        let st = StepSettings::default();
        for (tau, b) in [(0.01, 0.02), (2.0, 0.001)] {
            let roots = [Complex64::new(-1.0 / tau, 0.0)];
            let got = settling_time_s(&[1.0], &[1.0, tau], &roots, b, &st);
            let want = tau * (1.0 / b).ln();
            assert!(
                (got - want).abs() < 1e-9 * want,
                "{tau} {b}: {got} vs {want}"
            );
        }
        let roots = [Complex64::new(-1.0, 0.0), Complex64::new(-1.0, 0.0)];
        let g = |t: f64| (1.0 + t) * (-t).exp();
        for b in [0.02, 0.001] {
            let (mut lo, mut hi) = (1.0, 100.0);
            for _ in 0..100 {
                let m = 0.5 * (lo + hi);
                if g(m) > b {
                    lo = m;
                } else {
                    hi = m;
                }
            }
            let got = settling_time_s(&[1.0], &[1.0, 2.0, 1.0], &roots, b, &st);
            assert!((got - hi).abs() < 0.01 * hi, "{b}: {got} vs {hi}");
        }
        assert!(
            settling_time_s(&[1.0], &[-1.0, 1.0], &[Complex64::new(1.0, 0.0)], 0.02, &st)
                .is_infinite()
        );
    }

    /// An underdamped second order re-enters the band several times: the last exit is
    /// where |y − 1| = b for the last time, checked on a dense grid.
    #[test]
    fn settling_is_the_last_exit() {
        let st = StepSettings::default();
        let (zeta, w) = (0.05, 100.0);
        let wd = w * (1.0f64 - zeta * zeta).sqrt();
        let roots = [
            Complex64::new(-zeta * w, wd),
            Complex64::new(-zeta * w, -wd),
        ];
        let (num, den) = ([w * w], [w * w, 2.0 * zeta * w, 1.0]);
        let y = |t: f64| {
            1.0 - (-zeta * w * t).exp() * ((wd * t).cos() + zeta * w / wd * (wd * t).sin())
        };
        let b = 0.02;
        let got = settling_time_s(&num, &den, &roots, b, &st);
        let dt = 1e-6;
        let last = (0..2_000_000)
            .rev()
            .map(|k| k as f64 * dt)
            .find(|&t| (y(t) - 1.0).abs() > b)
            .unwrap();
        assert!((got - last).abs() < 2.0 * dt, "{got} vs {last}");
    }

    /// Unstable or marginal poles: infinite.
    #[test]
    fn unstable_is_infinite() {
        let st = StepSettings::default();
        let roots = [Complex64::new(1.0, 0.0)];
        assert!(overshoot_pct(&[1.0], &[-1.0, 1.0], &roots, &st).is_infinite());
    }
}
