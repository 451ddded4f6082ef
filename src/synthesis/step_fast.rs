//! The optimizer's own step overshoot (not the verifier's): the main-channel unit step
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

/// Overshoot, percent, of the step of num/den (ascending coefficients, num of lower
/// degree) whose poles (roots of den) are `roots`; infinite if a pole is not in the open
/// left half-plane or the final value is not finite.
pub(super) fn overshoot_pct(
    num: &[f64],
    den: &[f64],
    roots: &[Complex64],
    st: &StepSettings,
) -> f64 {
    let y_f = num[0] / den[0];
    let sigma_min = roots.iter().map(|p| -p.re).fold(f64::INFINITY, f64::min);
    if !(sigma_min > 0.0) || !y_f.is_finite() || y_f == 0.0 {
        return f64::INFINITY;
    }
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
    let peak = if ok {
        peak_of_modes(&modes, st)
    } else {
        peak_by_discretization(num, den, roots, sigma_min, st)
    };
    100.0 * (peak - 1.0).max(0.0)
}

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

/// Maximum of y/y_f by exact discretization of a controllable canonical realization in
/// frequency-scaled time (the fallback of the module doc).
fn peak_by_discretization(
    num: &[f64],
    den: &[f64],
    roots: &[Complex64],
    sigma_min: f64,
    st: &StepSettings,
) -> f64 {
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
    let mut peak = 0.0f64;
    for _ in 0..steps {
        x = &phi * &x + &gamma;
        let y: f64 = a.iter().zip(x.iter()).map(|(ai, xi)| ai * xi).sum();
        let y = y / y_f;
        if !y.is_finite() {
            return f64::INFINITY;
        }
        peak = peak.max(y);
    }
    peak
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
            let fb = 100.0 * (peak_by_discretization(&num, &den, &roots, zeta * w, &st) - 1.0);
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

    /// Unstable or marginal poles: infinite.
    #[test]
    fn unstable_is_infinite() {
        let st = StepSettings::default();
        let roots = [Complex64::new(1.0, 0.0)];
        assert!(overshoot_pct(&[1.0], &[-1.0, 1.0], &roots, &st).is_infinite());
    }
}
