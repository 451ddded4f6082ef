//! Step response of one axis's main output on the real 2×2 model: a unit step of the rate
//! about `axis` (w_x or w_y), main output the measured rate about the same axis (after the
//! compensator if the outputs are compensated). Same definitions as `verify::step`
//! ([`StepMetrics`]), computed from the modes of the state matrix (eigenvalues and right
//! and left eigenvectors); exact-discretization simulation (matrix exponential) is the
//! fallback where the modes are unreliable and the second method of the tests.

use super::super::step::{
    settling_of_modes, step_from_modes, step_from_uniform_samples, StepMetrics,
};
use super::Outputs;
use crate::model::unit::{Axis, UnitLoop};
use crate::util::poly::Poly;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use std::f64::consts::TAU;

/// Single-input single-output real state space x' = F x + b u, y = c·x (no feedthrough).
#[derive(Debug, Clone, PartialEq)]
pub struct MainOutputModel {
    pub f: DMatrix<f64>,
    pub b: DVector<f64>,
    pub c: DVector<f64>,
}

/// The model from a rate about `axis` to its main output: the unit's 10-state loop
/// (`UnitLoop::state_space`), plus, for compensated outputs, the compensator C = num/den in
/// controllable canonical form driven by the other measured rate (x_c = x + C·y for axis x,
/// y_c = y − C·x for axis y).
pub fn main_output_model(ul: &UnitLoop, which: Outputs, axis: Axis) -> MainOutputModel {
    let ss = ul.state_space();
    let i = axis.index();
    let comp = match which {
        Outputs::Compensated => ul.compensator.as_ref(),
        Outputs::Loop => None,
    };
    // Compensator: denominator (monic, ascending) and numerator (ascending, same length).
    let (dn, nasc) = match comp {
        Some(c) => {
            let den = Poly::from_descending(&c.den);
            let num = Poly::from_descending(&c.num);
            let d = den.ascending();
            let lead = d[d.len() - 1];
            let nasc: Vec<f64> = (0..d.len())
                .map(|k| num.ascending().get(k).copied().unwrap_or(0.0) / lead)
                .collect();
            (d.iter().map(|x| x / lead).collect::<Vec<f64>>(), nasc)
        }
        None => (vec![1.0], vec![0.0]),
    };
    let cdeg = dn.len() - 1;
    let n0 = ss.f.nrows();
    let n = n0 + cdeg;
    let mut f = DMatrix::<f64>::zeros(n, n);
    f.view_mut((0, 0), (n0, n0)).copy_from(&ss.f);
    let b = DVector::<f64>::from_fn(n, |r, _| if r < n0 { ss.b[(r, i)] } else { 0.0 });
    // Sign of the compensator's term in the main output: + for x, − for y.
    let sign = if i == 0 { 1.0 } else { -1.0 };
    let (main_row, other_row) = (ss.c.row(i), ss.c.row(1 - i));
    let mut c = DVector::<f64>::zeros(n);
    for k in 0..n0 {
        c[k] = main_row[k] + sign * nasc[cdeg] * other_row[k];
    }
    if cdeg > 0 {
        for k in 0..cdeg - 1 {
            f[(n0 + k, n0 + k + 1)] = 1.0;
        }
        for k in 0..cdeg {
            f[(n0 + cdeg - 1, n0 + k)] = -dn[k];
            c[n0 + k] = sign * (nasc[k] - nasc[cdeg] * dn[k]);
        }
        // input of the compensator: the other measured rate
        for k in 0..n0 {
            f[(n0 + cdeg - 1, k)] = other_row[k];
        }
    }
    MainOutputModel { f, b, c }
}

/// A right eigenvector of `m` for the eigenvalue `lambda`, by inverse iteration with a
/// shift just off the eigenvalue.
fn eigenvector(m: &DMatrix<Complex64>, lambda: Complex64) -> DVector<Complex64> {
    let n = m.nrows();
    let shift = lambda + Complex64::new(1e-10, 1e-10) * lambda.norm().max(1e-300);
    let lu = (m - DMatrix::<Complex64>::identity(n, n) * shift).lu();
    let mut v = DVector::<Complex64>::from_fn(n, |k, _| Complex64::new(1.0, 0.1 * k as f64));
    for _ in 0..3 {
        match lu.solve(&v) {
            Some(x) => v = x.unscale(x.norm()),
            None => break,
        }
    }
    v
}

/// Final value −c F⁻¹ b, poles and step residues: y(t) = y_∞ + Σ r_k e^{p_k t} with
/// r_k = (c v_k)(w_k b) / ((w_k v_k) p_k) (v_k, w_k right and left eigenvectors).
fn modes(model: &MainOutputModel) -> (f64, Vec<Complex64>, Vec<Complex64>) {
    let final_value = match model.f.clone().lu().solve(&model.b) {
        Some(x) => -model.c.dot(&x),
        None => f64::NAN,
    };
    let poles: Vec<Complex64> = model.f.complex_eigenvalues().iter().copied().collect();
    let fc = model.f.map(Complex64::from);
    let fct = fc.transpose();
    let bc = model.b.map(Complex64::from);
    let cc = model.c.map(Complex64::from);
    let residues = poles
        .iter()
        .map(|&p| {
            let v = eigenvector(&fc, p);
            let w = eigenvector(&fct, p);
            cc.dot(&v) * w.dot(&bc) / (w.dot(&v) * p)
        })
        .collect();
    (final_value, poles, residues)
}

/// Step metrics of the main output for a unit step of the rate about `axis`, from the
/// modes; an unstable loop has infinite overshoot and no settling; where the residues fail
/// the check y(0) = 0 (near-repeated poles), from [`simulate_unit_step`].
pub fn unit_step_metrics(ul: &UnitLoop, which: Outputs, axis: Axis) -> StepMetrics {
    let model = main_output_model(ul, which, axis);
    let (final_value, poles, residues) = modes(&model);
    let sigma_min = poles.iter().map(|p| -p.re).fold(f64::INFINITY, f64::min);
    if !(sigma_min > 0.0) || !final_value.is_finite() {
        return StepMetrics::unstable(final_value);
    }
    let y0 = final_value + residues.iter().sum::<Complex64>().re;
    if !y0.is_finite() || y0.abs() > 1e-6 * final_value.abs().max(1.0) {
        return simulate_unit_step(ul, which, axis);
    }
    step_from_modes(final_value, &poles, &residues)
}

/// The time the main output's step about `axis` settles to ±`band_pct` % of its final value
/// for good (None: unstable, or not settled within the horizon): from the modes, or from
/// the simulation where their residues fail, as [`unit_step_metrics`].
pub fn unit_settling_time_s(
    ul: &UnitLoop,
    which: Outputs,
    axis: Axis,
    band_pct: f64,
) -> Option<f64> {
    let model = main_output_model(ul, which, axis);
    let (final_value, poles, residues) = modes(&model);
    let simulate = || simulate_unit_step_samples(ul, which, axis, None);
    settling_of_modes(
        final_value,
        &poles,
        &residues,
        band_pct / 100.0,
        simulate,
        final_value,
    )
}

/// Samples (t, y) of the step response by exact discretization, x_{k+1} = e^{F dt} x_k
/// (b u in the augmented matrix exponential): 40 samples a period of the fastest pole over
/// ten time constants of the slowest (at least 2000, at most 2·10⁶ steps), or `horizon_s`.
pub fn simulate_unit_step_samples(
    ul: &UnitLoop,
    which: Outputs,
    axis: Axis,
    horizon_s: Option<f64>,
) -> (Vec<f64>, Vec<f64>) {
    let model = main_output_model(ul, which, axis);
    let n = model.f.nrows();
    let poles = model.f.complex_eigenvalues();
    let sigma_min = poles.iter().map(|p| -p.re).fold(f64::INFINITY, f64::min);
    let w_max = poles.iter().map(|p| p.norm()).fold(0.0, f64::max);
    let t_end = horizon_s.unwrap_or(10.0 / sigma_min.max(1e-9));
    let dt_max = TAU / (40.0 * w_max.max(1e-300));
    let steps = ((t_end / dt_max).ceil() as usize).clamp(2000, 2_000_000);
    let dt = (t_end / steps as f64).min(dt_max);
    let mut aug = DMatrix::<f64>::zeros(n + 1, n + 1);
    aug.view_mut((0, 0), (n, n)).copy_from(&model.f);
    aug.view_mut((0, n), (n, 1)).copy_from(&model.b);
    let phi = (aug * dt).exp();
    let mut x = DVector::<f64>::zeros(n + 1);
    x[n] = 1.0;
    let (mut t, mut y) = (Vec::with_capacity(steps + 1), Vec::with_capacity(steps + 1));
    for k in 0..=steps {
        t.push(k as f64 * dt);
        y.push(model.c.dot(&x.rows(0, n)));
        x = &phi * &x;
    }
    (t, y)
}

/// Step metrics by exact-discretization simulation (final value −c F⁻¹ b), the second,
/// independent method.
pub fn simulate_unit_step(ul: &UnitLoop, which: Outputs, axis: Axis) -> StepMetrics {
    let model = main_output_model(ul, which, axis);
    let final_value = match model.f.clone().lu().solve(&model.b) {
        Some(x) => -model.c.dot(&x),
        None => f64::NAN,
    };
    let (t, y) = simulate_unit_step_samples(ul, which, axis, None);
    step_from_uniform_samples(t[1] - t[0], &y, final_value)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;
    use crate::model::unit::Unit;
    use crate::model::Compensator;

    fn unit(sx: f64, sy: f64, comp: bool) -> UnitLoop {
        let e = catalog::find("MG-4").unwrap();
        let mut u = Unit::nominal(&e.gyro, e.gyro.amplifier_gain);
        u.torquer_gain = [u.torquer_gain[0] * sx, u.torquer_gain[1] * sy];
        // a first-order lag compensator, C = 0.02/(0.01 s + 1)
        let c = comp.then(|| Compensator {
            num: vec![0.02],
            den: vec![0.01, 1.0],
        });
        UnitLoop::new(u, &e.lp.into(), c)
    }

    #[test]
    fn model_equals_rate_response() {
        // second method: c (sI − F)⁻¹ b against the 2×2 (compensated) rate response
        for (ul, which) in [
            (unit(1.05, 0.9, false), Outputs::Loop),
            (unit(1.05, 0.9, true), Outputs::Compensated),
        ] {
            for axis in [Axis::X, Axis::Y] {
                let m = main_output_model(&ul, which, axis);
                let n = m.f.nrows();
                for f_hz in [0.5, 7.0, 60.0, 900.0] {
                    let s = Complex64::new(0.0, TAU * f_hz);
                    let a = DMatrix::<Complex64>::identity(n, n) * s - m.f.map(Complex64::from);
                    let x = a.lu().solve(&m.b.map(Complex64::from)).unwrap();
                    let h = m.c.map(Complex64::from).dot(&x);
                    let g = super::super::outputs_at(&ul, which, axis, TAU * f_hz).0;
                    assert!((h - g).norm() < 1e-9 * g.norm(), "{axis:?} {f_hz}: {h} {g}");
                }
            }
        }
    }

    #[test]
    fn modes_equal_simulation() {
        // the sampled simulation (40 samples a period of the fastest pole, linear/parabolic
        // interpolation, errors O(dt²) at the peak) against the exact modes: overshoot within
        // 1e-3 points, times within a tenth of a step (measured: 1.4e-6 points, 1/400 step)
        for (ul, which) in [
            (unit(1.05, 0.9, false), Outputs::Loop),
            (unit(0.95, 1.1, true), Outputs::Compensated),
        ] {
            for axis in [Axis::X, Axis::Y] {
                // the modes themselves are used: y(0) = y_∞ + Σ r_k = 0
                let (fv, _, r) = modes(&main_output_model(&ul, which, axis));
                let y0 = fv + r.iter().sum::<Complex64>().re;
                assert!(y0.abs() < 1e-9, "{axis:?}: y(0) = {y0}");
                let a = unit_step_metrics(&ul, which, axis);
                let b = simulate_unit_step(&ul, which, axis);
                let (t, _) = simulate_unit_step_samples(&ul, which, axis, None);
                let dt = t[1] - t[0];
                assert!((a.final_value - 1.0).abs() < 1e-9, "{a:?}");
                assert!((a.final_value - b.final_value).abs() < 1e-9);
                assert!(
                    (a.overshoot_pct - b.overshoot_pct).abs() < 1e-3,
                    "{a:?} {b:?}"
                );
                assert!(
                    (a.peak_time_s - b.peak_time_s).abs() < 0.1 * dt,
                    "{a:?} {b:?}"
                );
                let (sa, sb) = (a.settling_time_s.unwrap(), b.settling_time_s.unwrap());
                assert!((sa - sb).abs() < 0.1 * dt, "{a:?} {b:?}");
            }
        }
    }

    #[test]
    fn unstable_loop_has_infinite_overshoot() {
        // ten times the loop gain: the MG-4 loop is then unstable (poles of the 2×2 model)
        let ul = unit(10.0, 10.0, false);
        assert!(ul.poles().iter().any(|p| p.re > 0.0));
        let s = unit_step_metrics(&ul, Outputs::Loop, Axis::X);
        assert!(s.overshoot_pct.is_infinite() && s.settling_time_s.is_none());
    }
}
