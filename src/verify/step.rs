//! Step response of the main output: partial fractions over the closed-loop poles (the
//! exact-discretization simulation, the second, independent method, is `step_sim`).

use super::step_sim::simulate_step;
use crate::model::{Compensator, RateSensor};
use crate::util::poly::Poly;
use crate::util::roots::{brent, golden_max};
use num_complex::Complex64;
use std::f64::consts::TAU;

/// Step response of the main channel (input: a unit step of w_x).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct StepMetrics {
    /// (max y - y_final)/y_final, percent (0 if no overshoot).
    pub overshoot_pct: f64,
    /// Time of the maximum, s.
    pub peak_time_s: f64,
    /// Last time |y - y_final| > 2 % y_final, s (None if not settled within the horizon).
    pub settling_time_s: Option<f64>,
    /// Last time |y - y_final| > 0.1 % y_final, s: the slow creep a 2 % band hides.
    pub settling_time_0p1_pct_s: Option<f64>,
    /// Final value y(∞) = main(0).
    pub final_value: f64,
}

impl StepMetrics {
    /// What an unstable loop (or one without a finite final value) gets: infinite
    /// overshoot, no peak time, never settled.
    pub(crate) fn unstable(final_value: f64) -> Self {
        StepMetrics {
            overshoot_pct: f64::INFINITY,
            peak_time_s: f64::NAN,
            settling_time_s: None,
            settling_time_0p1_pct_s: None,
            final_value,
        }
    }
}

/// Step response of the main output by partial fractions over the closed-loop poles (and
/// the compensator's), checked against y(0) = 0; a near-repeated pole that spoils the
/// residues falls back to exact-discretization simulation (`simulate_step`).
pub(crate) fn step_metrics(
    rs: &RateSensor,
    comp: Option<&Compensator>,
    cl_roots: &[Complex64],
) -> StepMetrics {
    let (final_value, roots, residues) = main_modes(rs, comp, cl_roots);
    let y0 = final_value + residues.iter().sum::<Complex64>().re;
    let sigma_min = roots.iter().map(|p| -p.re).fold(f64::INFINITY, f64::min);
    if !(sigma_min > 0.0) || !final_value.is_finite() {
        return StepMetrics::unstable(final_value);
    }
    if y0.abs() > 1e-6 * final_value.abs().max(1.0) {
        return simulate_step(rs, comp);
    }
    step_from_modes(final_value, &roots, &residues)
}

/// Overshoot and 2 % settling time of a sum of modes y(t) = y_final + Σ r_i e^{p_i t}.
///
/// Sampled on a time grid whose step follows the fastest mode still visible (amplitude
/// above 1e-7 of the final value: a fast, well-damped mode only sets the step while it
/// lasts), over ten time constants of the slowest mode; the maximum is refined by golden
/// section and the last exit from the 2 % band by Brent's method on the exact y(t).
pub(crate) fn step_from_modes(
    final_value: f64,
    poles: &[Complex64],
    residues: &[Complex64],
) -> StepMetrics {
    let samples = sample_modes(final_value, poles, residues, Some(TIGHT_BAND_FRACTION));
    metrics_from_samples(final_value, poles, residues, samples)
}

/// [`step_from_modes`] from the samples (t, y) of the modes on its time grid.
fn metrics_from_samples(
    final_value: f64,
    poles: &[Complex64],
    residues: &[Complex64],
    (ts, ys): (Vec<f64>, Vec<f64>),
) -> StepMetrics {
    let order = carried_modes(&mirrors(poles, residues));
    let y = |t: f64| mode_sum(final_value, poles, residues, &order, t);
    let n = ts.len() - 1;
    let (imax, _) =
        ys.iter().enumerate().fold(
            (0, f64::NEG_INFINITY),
            |acc, (i, &v)| if v > acc.1 { (i, v) } else { acc },
        );
    let (tp, yp) = golden_max(&y, ts[imax.saturating_sub(1)], ts[(imax + 1).min(n)]);
    let (tp, yp) = if yp >= ys[imax] {
        (tp, yp)
    } else {
        (ts[imax], ys[imax])
    };
    StepMetrics {
        overshoot_pct: ((yp - final_value) / final_value * 100.0).max(0.0),
        peak_time_s: tp,
        settling_time_s: settle(&ts, &ys, &y, final_value, BAND_FRACTION),
        settling_time_0p1_pct_s: settle(&ts, &ys, &y, final_value, TIGHT_BAND_FRACTION),
        final_value,
    }
}

/// The settling bands every step reports: ±2 % and ±0.1 % of the final value.
pub const BAND_FRACTION: f64 = 0.02;
pub const TIGHT_BAND_FRACTION: f64 = 0.001;

/// The last exit of y(t) from ±`fraction`·|y_final| (0 if it never leaves, None if it has
/// not settled by the last sample), from the samples (ts, ys) of y: the last sample out
/// of the band is refined by Brent's method on the exact y(t); a short, shallow exit that
/// falls between samples is found by refining every later local maximum of the deviation
/// that comes near the band.
fn settle(
    ts: &[f64],
    ys: &[f64],
    y: &dyn Fn(f64) -> f64,
    final_value: f64,
    fraction: f64,
) -> Option<f64> {
    let n = ts.len() - 1;
    let band = fraction * final_value.abs();
    let dev = |t: f64| (y(t) - final_value).abs();
    let g = |t: f64| dev(t) - band;
    let last_out = (0..=n).rev().find(|&i| (ys[i] - final_value).abs() > band);
    let start = last_out.map(|i| i + 1).unwrap_or(1);
    for i in (start.max(1)..n).rev() {
        let (d0, d1, d2) = (
            (ys[i - 1] - final_value).abs(),
            (ys[i] - final_value).abs(),
            (ys[i + 1] - final_value).abs(),
        );
        if d1 >= d0 && d1 >= d2 && d1 > 0.8 * band {
            let (tm, dm) = golden_max(&dev, ts[i - 1], ts[i + 1]);
            if dm > band {
                // The exit is after the refined maximum, before the next sample.
                let exit = if tm < ts[i] && g(ts[i]) > 0.0 {
                    ts[i]
                } else {
                    tm
                };
                return Some(brent(&g, exit, ts[i + 1]));
            }
        }
    }
    match last_out {
        None => Some(0.0),
        Some(i) if i == n => None,
        Some(i) => Some(brent(&g, ts[i], ts[i + 1])),
    }
}

/// The time the main step settles to ±`band_pct` % of its final value for good (see
/// [`settle`]); None for an unstable loop or one not settled within the horizon. The
/// modes of [`step_metrics`]; the uniform samples of the simulation where their residues
/// fail.
pub fn settling_time_s(rs: &RateSensor, comp: Option<&Compensator>, band_pct: f64) -> Option<f64> {
    let cl_roots = rs.characteristic_poly().roots();
    let (final_value, roots, residues) = main_modes(rs, comp, &cl_roots);
    let simulate = || super::step_sim::simulate_step_samples(rs, comp, None);
    settling_of_modes(
        final_value,
        &roots,
        &residues,
        band_pct / 100.0,
        simulate,
        1.0,
    )
}

/// The last exit from ±`fraction`·|y_final| of a step given by its modes (None: an
/// unstable mode, no finite final value, or not settled within the horizon): from the
/// modes, or from the uniform samples of `simulate` (whose final value is
/// `simulated_final`) where the residues fail the check y(0) = 0.
pub(crate) fn settling_of_modes(
    final_value: f64,
    poles: &[Complex64],
    residues: &[Complex64],
    fraction: f64,
    simulate: impl FnOnce() -> (Vec<f64>, Vec<f64>),
    simulated_final: f64,
) -> Option<f64> {
    if !poles.iter().all(|p| p.re < 0.0) || !final_value.is_finite() {
        return None;
    }
    let y0 = final_value + residues.iter().sum::<Complex64>().re;
    if !y0.is_finite() || y0.abs() > 1e-6 * final_value.abs().max(1.0) {
        let (t, ys) = simulate();
        return uniform_settle(t[1] - t[0], &ys, simulated_final, fraction);
    }
    settle_modes(final_value, poles, residues, fraction)
}

/// The last exit of a sum of stable modes y(t) = y_final + Σ r_i e^{p_i t} from
/// ±`fraction`·|y_final| ([`settle`] on the samples of [`step_from_modes`]).
fn settle_modes(
    final_value: f64,
    poles: &[Complex64],
    residues: &[Complex64],
    fraction: f64,
) -> Option<f64> {
    let (ts, ys) = sample_modes(final_value, poles, residues, Some(fraction));
    let order = carried_modes(&mirrors(poles, residues));
    let y = |t: f64| mode_sum(final_value, poles, residues, &order, t);
    settle(&ts, &ys, &y, final_value, fraction)
}

/// y(t) = y_final + Σ Re(r_i e^{p_i t}), each mode of `order` ([`carried_modes`]) evaluated
/// once and a mirror's term (the exact conjugate mode: the same real part, bit for bit)
/// added again: the terms, and their order of addition, of the sum over all modes.
fn mode_sum(
    final_value: f64,
    poles: &[Complex64],
    residues: &[Complex64],
    order: &[(usize, bool)],
    t: f64,
) -> f64 {
    final_value
        + order
            .iter()
            .flat_map(|&(k, twice)| {
                let v = (residues[k] * (poles[k] * t).exp()).re;
                [Some(v), twice.then_some(v)]
            })
            .flatten()
            .sum::<f64>()
}

/// Which modes are mirrors: the exact conjugate (pole and residue) of the mode before,
/// which is not a mirror itself.
fn mirrors(poles: &[Complex64], residues: &[Complex64]) -> Vec<bool> {
    let mut mirror = vec![false; poles.len()];
    for k in 1..poles.len() {
        mirror[k] = !mirror[k - 1]
            && poles[k - 1].im != 0.0
            && poles[k] == poles[k - 1].conj()
            && residues[k] == residues[k - 1].conj();
    }
    mirror
}

/// The modes carried, in order, each with whether a mirror follows it (its real part then
/// counts twice, in the same order of additions).
fn carried_modes(mirror: &[bool]) -> Vec<(usize, bool)> {
    (0..mirror.len())
        .filter(|&k| !mirror[k])
        .map(|k| (k, mirror.get(k + 1) == Some(&true)))
        .collect()
}

/// The horizon of the modal step samples, 10 time constants of the slowest pole, and per
/// mode (time it stays visible above 1e-7 of the final value, the step it needs: 20
/// samples a period or a time constant, whichever is shorter).
fn sampling_horizon(
    final_value: f64,
    poles: &[Complex64],
    residues: &[Complex64],
) -> (f64, Vec<(f64, f64)>) {
    let sigma_min = poles.iter().map(|p| -p.re).fold(f64::INFINITY, f64::min);
    let t_end = 10.0 / sigma_min;
    let floor = 1e-7 * final_value.abs().max(1e-300);
    let modes: Vec<(f64, f64)> = poles
        .iter()
        .zip(residues)
        .map(|(p, r)| {
            let visible = if r.norm() > floor {
                (r.norm() / floor).ln() / (-p.re)
            } else {
                0.0
            };
            (visible, 1.0 / (20.0 * p.norm() / TAU).max(1e-300))
        })
        .collect();
    (t_end, modes)
}

/// Samples (t, y) of a sum of modes on the time grid of [`step_from_modes`].
///
/// With `stop_band` (a fraction of the final value), the samples end at the first (checked
/// every 32 samples) where the envelope E(t) = Σ |r_i| e^{Re p_i t} of the modes, which
/// only decreases (all poles stable), bounds every later sample below 0.8 of that band
/// around the final value and below the largest sample so far (a margin of 1e-6 relative covers the
/// rounding of the recurrence): no later sample can be the maximum, outside the band, or
/// a local maximum of the deviation that [`step_from_modes`] refines, so its metrics are
/// those of the full samples, bit for bit, from a prefix of them.
fn sample_modes(
    final_value: f64,
    poles: &[Complex64],
    residues: &[Complex64],
    stop_band: Option<f64>,
) -> (Vec<f64>, Vec<f64>) {
    let (t_end, modes) = sampling_horizon(final_value, poles, residues);
    // The times t_0 = 0, t_{i+1} = min(t_i + dt, t_end) (at most 400 000), generated as the
    // samples go (the samples may stop long before the horizon). The step changes only when
    // a mode stops being visible: recomputed then (`until`).
    let mut ts = Vec::with_capacity(2048);
    ts.push(0.0);
    let mut t = 0.0;
    let (mut dt, mut until) = (0.0, f64::NEG_INFINITY);
    // Samples by the recurrence z_i(t + dt) = z_i(t) e^{p_i dt} (one complex product a mode
    // and step; e^{p_i dt} recomputed only where the step changes); y(t) itself, exact, is
    // what the refinements evaluate.
    // A mode that is the exact conjugate of the one before it (pole, residue and step
    // factor) stays the exact conjugate, z̄ · f̄ = conj(z · f) in floating point: its real
    // part is the previous mode's, read instead of multiplied (`mirrors`).
    let mut z: Vec<Complex64> = residues.to_vec();
    let mut step_factor: Vec<Complex64> = vec![Complex64::new(1.0, 0.0); poles.len()];
    let mut mirror = mirrors(poles, residues);
    let mut order = carried_modes(&mirror);
    let mut last_dt = f64::NAN;
    let mut ys: Vec<f64> = Vec::with_capacity(2048);
    ys.push(final_value + z.iter().map(|v| v.re).sum::<f64>());
    let stable = poles.iter().all(|p| p.re < 0.0);
    let amplitudes: Vec<f64> = residues.iter().map(|r| r.norm()).collect();
    let limit = 0.8 * (stop_band.unwrap_or(0.0) * final_value.abs());
    let mut y_max = ys[0];
    while t < t_end && ts.len() < 400_000 {
        let (i, t0) = (ts.len() - 1, t);
        if !(t < until) {
            dt = modes
                .iter()
                .filter(|m| m.0 > t)
                .map(|m| m.1)
                .fold(t_end / 2000.0, f64::min);
            until = modes
                .iter()
                .map(|m| m.0)
                .filter(|&v| v > t)
                .fold(f64::INFINITY, f64::min);
        }
        t = (t + dt).min(t_end);
        if stop_band.is_some() && stable && i > 0 && i % 32 == 0 {
            let e: f64 = poles
                .iter()
                .zip(&amplitudes)
                .map(|(p, a)| a * (p.re * t0).exp())
                .sum();
            let bound = (1.0 + 1e-6) * e + 1e-13 * (final_value.abs() + e);
            if bound < limit && final_value + bound < y_max {
                break;
            }
        }
        ts.push(t);
        let dt = t - t0;
        if dt != last_dt {
            for (f, p) in step_factor.iter_mut().zip(poles) {
                *f = (p * dt).exp();
            }
            for k in 0..poles.len() {
                if mirror[k] && step_factor[k] != step_factor[k - 1].conj() {
                    // No longer provably conjugate: carry the mode itself from here.
                    z[k] = z[k - 1].conj();
                    mirror[k] = false;
                    order = carried_modes(&mirror);
                }
            }
            last_dt = dt;
        }
        let mut acc = final_value;
        for &(k, twice) in &order {
            let v = z[k] * step_factor[k];
            z[k] = v;
            acc += v.re;
            if twice {
                acc += v.re;
            }
        }
        y_max = y_max.max(acc);
        ys.push(acc);
    }
    (ts, ys)
}

/// Overshoot and settling of uniformly sampled data (the simulation), linear interpolation
/// between samples.
pub(super) fn step_from_uniform_samples(dt: f64, ys: &[f64], final_value: f64) -> StepMetrics {
    let n = ys.len() - 1;
    let (imax, ymax) =
        ys.iter().enumerate().fold(
            (0, f64::NEG_INFINITY),
            |acc, (i, &v)| if v > acc.1 { (i, v) } else { acc },
        );
    // Parabola through the three samples around the maximum.
    let (tp, yp) = if imax > 0 && imax < n {
        let (a, b, c) = (ys[imax - 1], ys[imax], ys[imax + 1]);
        let den = a - 2.0 * b + c;
        let off = if den != 0.0 { 0.5 * (a - c) / den } else { 0.0 };
        ((imax as f64 + off) * dt, b - 0.25 * (a - c) * off)
    } else {
        (imax as f64 * dt, ymax)
    };
    StepMetrics {
        overshoot_pct: ((yp - final_value) / final_value * 100.0).max(0.0),
        peak_time_s: tp,
        settling_time_s: uniform_settle(dt, ys, final_value, BAND_FRACTION),
        settling_time_0p1_pct_s: uniform_settle(dt, ys, final_value, TIGHT_BAND_FRACTION),
        final_value,
    }
}

/// The last exit from ±`fraction`·|y_final| of uniform samples, interpolated linearly.
fn uniform_settle(dt: f64, ys: &[f64], final_value: f64, fraction: f64) -> Option<f64> {
    let n = ys.len() - 1;
    let band = fraction * final_value.abs();
    match (0..=n).rev().find(|&i| (ys[i] - final_value).abs() > band) {
        None => Some(0.0),
        Some(i) if i == n => None,
        Some(i) => {
            let (e0, e1) = (
                (ys[i] - final_value).abs() - band,
                (ys[i + 1] - final_value).abs() - band,
            );
            Some((i as f64 + e0 / (e0 - e1)) * dt)
        }
    }
}

/// The main output's step as modes, y(t) = y_final + Σ r_i e^{p_i t} with
/// r_i = num(p_i)/(p_i den'(p_i)): (y_final, the poles p_i, the residues r_i).
fn main_modes(
    rs: &RateSensor,
    comp: Option<&Compensator>,
    cl_roots: &[Complex64],
) -> (f64, Vec<Complex64>, Vec<Complex64>) {
    let (num, den, roots) = main_output_tf(rs, comp, cl_roots);
    let dden = den.derivative();
    let final_value = num.ascending()[0] / den.ascending()[0];
    let residues = roots
        .iter()
        .map(|&p| num.eval(p) / (p * dden.eval(p)))
        .collect();
    (final_value, roots, residues)
}

/// The main output as one rational function num/den with den's roots: H·char for the loop
/// alone; (N_main·D_C + N_C·N_cross)/(H·char·D_C) with a compensator.
fn main_output_tf(
    rs: &RateSensor,
    comp: Option<&Compensator>,
    cl_roots: &[Complex64],
) -> (Poly, Poly, Vec<Complex64>) {
    let (nm, den) = rs.main_tf();
    match comp {
        None => (nm, den, cl_roots.to_vec()),
        Some(c) => {
            let (nc, _) = rs.cross_tf();
            let cn = Poly::from_descending(&c.num);
            let cd = Poly::from_descending(&c.den);
            let mut roots = cl_roots.to_vec();
            roots.extend(cd.roots());
            (nm.mul(&cd).add(&cn.mul(&nc)), den.mul(&cd), roots)
        }
    }
}

/// [`sample_modes`] as it was before the cached step and the conjugate modes: the reference
/// of the test that the two give the same samples, bit for bit.
#[cfg(test)]
fn sample_modes_reference(
    final_value: f64,
    poles: &[Complex64],
    residues: &[Complex64],
) -> (Vec<f64>, Vec<f64>) {
    let (t_end, modes) = sampling_horizon(final_value, poles, residues);
    let mut ts = vec![0.0];
    let mut t = 0.0;
    while t < t_end && ts.len() < 400_000 {
        let dt = modes
            .iter()
            .filter(|m| m.0 > t)
            .map(|m| m.1)
            .fold(t_end / 2000.0, f64::min);
        t = (t + dt).min(t_end);
        ts.push(t);
    }
    let mut z: Vec<Complex64> = residues.to_vec();
    let mut step_factor: Vec<Complex64> = vec![Complex64::new(1.0, 0.0); poles.len()];
    let mut last_dt = f64::NAN;
    let mut ys: Vec<f64> = Vec::with_capacity(ts.len());
    ys.push(final_value + z.iter().map(|v| v.re).sum::<f64>());
    for w in ts.windows(2) {
        let dt = w[1] - w[0];
        if dt != last_dt {
            for (f, p) in step_factor.iter_mut().zip(poles) {
                *f = (p * dt).exp();
            }
            last_dt = dt;
        }
        let mut acc = final_value;
        for (zi, f) in z.iter_mut().zip(&step_factor) {
            *zi *= f;
            acc += zi.re;
        }
        ys.push(acc);
    }
    (ts, ys)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;
    use crate::util::rng::SplitMix64;

    /// The samples of the step response equal those of the method before (step recomputed
    /// every sample, every mode multiplied), bit for bit, on catalog loops with random gain
    /// and time constants, with and without a compensator, and on modes with a conjugate
    /// pair whose residues are not conjugate.
    #[test]
    fn step_samples_equal_the_reference() {
        let comp = Compensator {
            num: vec![-2.66e-7, 3.38e-4, -2.51e-5],
            den: vec![2.71e-6, 3.29e-3, 1.0],
        };
        let mut rng = SplitMix64::new(3);
        let (mut cases, mut shortened) = (0, 0);
        for e in catalog::all() {
            for i in 0..16 {
                let mut f = |s: f64| (s * (2.0 * rng.uniform_open0() - 1.0)).exp();
                let lp = crate::model::Controller::from(e.lp).scaled(&[f(1.0), f(1.5), f(1.5)]);
                let rs = RateSensor::new(e.gyro.clone(), lp);
                let c = (i % 2 == 1).then_some(&comp);
                let cl: Vec<Complex64> = rs.characteristic_poly().roots();
                let (num, den, roots) = main_output_tf(&rs, c, &cl);
                let dden = den.derivative();
                let fv = num.ascending()[0] / den.ascending()[0];
                let res: Vec<Complex64> = roots
                    .iter()
                    .map(|&p| num.eval(p) / (p * dden.eval(p)))
                    .collect();
                if roots.iter().any(|p| p.re >= 0.0) {
                    continue;
                }
                let full = sample_modes(fv, &roots, &res, None);
                assert_eq!(full, sample_modes_reference(fv, &roots, &res));
                // The samples that stop when settled are a prefix of them, and the metrics
                // from it are those from all the samples.
                let (ts, ys) = sample_modes(fv, &roots, &res, Some(TIGHT_BAND_FRACTION));
                assert_eq!(
                    (&full.0[..ts.len()], &full.1[..ys.len()]),
                    (&ts[..], &ys[..])
                );
                shortened += usize::from(ts.len() < full.0.len());
                let fast = step_from_modes(fv, &roots, &res);
                assert_eq!(fast, metrics_from_samples(fv, &roots, &res, full));
                // y(t) with the mirrors' terms read twice is the sum over all modes.
                let order = carried_modes(&mirrors(&roots, &res));
                assert!(order.len() < roots.len());
                for t in [0.0, 1e-4, 3.7e-3, 0.02, 0.5] {
                    let direct = roots.iter().zip(&res).map(|(p, r)| (r * (p * t).exp()).re);
                    let y = mode_sum(fv, &roots, &res, &order, t);
                    assert_eq!(y.to_bits(), (fv + direct.sum::<f64>()).to_bits());
                }
                cases += 1;
            }
        }
        assert!(cases > 40, "{cases}");
        assert!(shortened > cases / 2, "{shortened} of {cases}");
        let p = [Complex64::new(-3.0, 40.0), Complex64::new(-3.0, -40.0)];
        for r in [
            [Complex64::new(0.2, 0.1), Complex64::new(0.2, -0.1)],
            [Complex64::new(0.2, 0.1), Complex64::new(0.2, 0.1)],
        ] {
            let full = sample_modes(1.0, &p, &r, None);
            assert_eq!(full, sample_modes_reference(1.0, &p, &r));
            assert_eq!(
                step_from_modes(1.0, &p, &r),
                metrics_from_samples(1.0, &p, &r, full)
            );
        }
    }
}
