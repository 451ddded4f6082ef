//! The outputs of the sampled loop as a user reads them (after the compensator, if any):
//! the compensated channel figures, the outputs at one frequency, the worst cross error
//! over a band and the settling time to any band, the figures `checks` asks of a sampled
//! loop beyond [`super::verify_sampled_with`]'s.

use super::compensator::SampledCompensator;
use super::poles::{closed_loop, s_poles, z_poles};
use super::sampled_loop::SampledLoop;
use super::step::{main_step, settled, step_metrics};
use crate::model::lti::{LtiError, StateSpace};
use crate::model::{Compensator, RateSensor};
use crate::spec::sampling::Sampling;
use crate::util::roots::brent;
use crate::verify::channels::{band_max, band_max_on, with_ends};
use crate::verify::grid::{grid, search_range_rad_s};
use crate::verify::{ChannelMetrics, Pole, StepMetrics};
use num_complex::Complex64;
use std::f64::consts::TAU;

/// (main, cross) of the outputs at ω (rad/s, 0 < ω <= Nyquist), compensated by `c`.
fn outputs_at(l: &SampledLoop, c: Option<&SampledCompensator>, w: f64) -> [Complex64; 2] {
    let p = l.at(w);
    match c {
        None => [p.main, p.cross],
        Some(c) => c.outputs(l.delta_of(w), p.main, p.cross),
    }
}

/// The frequency (rad/s) at which the verifier takes the outputs' DC value: a thousandth
/// of the bottom of its search range ([`super::verify_sampled`]'s).
fn dc_rad_s(rs: &RateSensor, l: &SampledLoop) -> f64 {
    let (lo, _) = search_range_rad_s(rs);
    lo.min(1e-3 * l.nyquist_rad_s()) * 1e-3
}

/// Bandwidth, peak, cross errors at `cross_at_hz` and step of the outputs compensated by
/// `c`, on the grid over `range` (rad/s, up to Nyquist) clustered at the closed-loop
/// `poles` and the compensator's roots; `decay_per_s`: the loop's slowest decay (None:
/// unstable, no step).
pub(super) fn compensated_channels(
    l: &SampledLoop,
    c: &SampledCompensator,
    cl: &StateSpace,
    poles: &[Pole],
    range: [f64; 2],
    cross_at_hz: &[f64],
    decay_per_s: Option<f64>,
) -> Result<ChannelMetrics, LtiError> {
    let [lo, hi] = range;
    let mut roots: Vec<Complex64> = poles.iter().map(|p| Complex64::new(p.re, p.im)).collect();
    roots.extend(c.s_roots.iter().copied());
    let pts: Vec<f64> = with_ends(grid(lo, hi, &roots), lo, hi)
        .into_iter()
        .filter(|&w| w <= hi)
        .collect();
    let main = |w: f64| outputs_at(l, Some(c), w)[0].norm();
    let vals: Vec<f64> = pts.iter().map(|&w| main(w)).collect();
    let target = std::f64::consts::FRAC_1_SQRT_2;
    let bandwidth_hz = (1..pts.len())
        .find(|&i| vals[i - 1] >= target && vals[i] < target)
        .map(|i| brent(&|w| main(w) - target, pts[i - 1], pts[i]) / TAU);
    let dc = outputs_at(l, Some(c), lo * 1e-3)[0];
    let (pk_w, pk) = band_max_on(&main, &pts, &vals);
    let (peak_v, peak_w) = if pk > dc.norm() {
        (pk, pk_w)
    } else {
        (dc.norm(), 0.0)
    };
    let ts = l.sample_period_s();
    let step = match decay_per_s {
        Some(d) => {
            main_step(cl, Some(c), l.rs.gyro.h, ts, d, 0.001)?.map(|y| step_metrics(&y, ts, dc.re))
        }
        None => None,
    }
    .unwrap_or_else(|| StepMetrics::unstable(dc.re));
    Ok(ChannelMetrics {
        bandwidth_hz,
        peak_db: 20.0 * peak_v.log10(),
        peak_hz: peak_w / TAU,
        cross_error_pct: cross_at_hz
            .iter()
            .map(|&f| (f, 100.0 * outputs_at(l, Some(c), TAU * f)[1].norm()))
            .collect(),
        step,
    })
}

/// The loop of `rs` at `sampling` and its compensator `comp` in z.
fn build(
    rs: &RateSensor,
    sampling: Sampling,
    comp: Option<&Compensator>,
) -> Result<(SampledLoop, Option<SampledCompensator>), LtiError> {
    let l = SampledLoop::new(rs, sampling)?;
    let c = comp
        .map(|c| SampledCompensator::new(c, sampling.discretization, l.sample_period_s()))
        .transpose()?;
    Ok((l, c))
}

/// (main, cross) of the outputs (compensated by `comp`, if any) of the loop of `rs` at
/// `sampling`, at `f_hz` (0 < f <= Nyquist).
pub fn outputs_hz(
    rs: &RateSensor,
    sampling: Sampling,
    comp: Option<&Compensator>,
    f_hz: f64,
) -> Result<(Complex64, Complex64), LtiError> {
    let (l, c) = build(rs, sampling, comp)?;
    let [m, x] = outputs_at(&l, c.as_ref(), TAU * f_hz);
    Ok((m, x))
}

/// The worst (largest) |cross| of the outputs (compensated by `comp`, if any) over the
/// band [lo, hi] Hz on the unit circle, percent, and where: (Hz, percent). The band's top
/// is below Nyquist (the spec's rule); a band from 0 starts at 10⁻⁶ of its top (as the
/// analog verifier's). The grid is clustered at the closed loop's poles and the
/// compensator's roots; each local maximum is refined by golden section.
pub fn worst_cross_error_pct(
    rs: &RateSensor,
    sampling: Sampling,
    comp: Option<&Compensator>,
    band_hz: [f64; 2],
) -> Result<(f64, f64), LtiError> {
    let (l, c) = build(rs, sampling, comp)?;
    let hi = band_hz[1].min(sampling.nyquist_hz());
    let lo = band_hz[0].max(1e-6 * hi.max(1e-9));
    let ts = l.sample_period_s();
    let mut roots: Vec<Complex64> = s_poles(&z_poles(&closed_loop(&l)?, ts), ts)
        .iter()
        .map(|p| Complex64::new(p.re, p.im))
        .collect();
    if let Some(c) = &c {
        roots.extend(c.s_roots.iter().copied());
    }
    let f = |w: f64| outputs_at(&l, c.as_ref(), w)[1].norm();
    let (w, v) = band_max(&f, TAU * lo, TAU * hi, &roots).unwrap_or((TAU * hi, f(TAU * hi)));
    Ok((w / TAU, 100.0 * v))
}

/// The settling time of the main output's unit step (compensated by `comp`, if any) to
/// ±`band_pct` % of its final value: the first sample after the last one outside the band
/// (None: unstable, or not settled within the horizon).
pub fn settling_time_s(
    rs: &RateSensor,
    sampling: Sampling,
    comp: Option<&Compensator>,
    band_pct: f64,
) -> Result<Option<f64>, LtiError> {
    let (l, c) = build(rs, sampling, comp)?;
    let ts = l.sample_period_s();
    let cl = closed_loop(&l)?;
    let zp = z_poles(&cl, ts);
    if zp.iter().any(|p| p.magnitude >= 1.0) {
        return Ok(None);
    }
    let decay = s_poles(&zp, ts)
        .iter()
        .map(|p| -p.re)
        .fold(f64::INFINITY, f64::min);
    let dc = outputs_at(&l, c.as_ref(), dc_rad_s(rs, &l))[0].re;
    let fraction = band_pct / 100.0;
    let y = main_step(&cl, c.as_ref(), rs.gyro.h, ts, decay, fraction)?;
    Ok(y.and_then(|y| settled(&y, ts, dc, fraction)))
}
