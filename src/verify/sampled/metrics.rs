//! `verify` of a sampled loop: every figure of the analog `Metrics`, under the same names,
//! on the sampled loop, with its z-poles and the modes that go unstable.

use super::channels::{bandwidth_hz, peak, sigma_peak};
use super::compensator::SampledCompensator;
use super::margins::{loop_at_a_time, simultaneous};
use super::outputs::compensated_channels;
use super::poles::{closed_loop, s_poles, z_poles, ZPole};
use super::sampled_loop::SampledLoop;
use super::step::{main_step, step_metrics};
use crate::model::lti::LtiError;
use crate::model::{Compensator, RateSensor};
use crate::spec::sampling::Sampling;
use crate::verify::channels::with_ends;
use crate::verify::grid::{grid, search_range_rad_s};
use crate::verify::margins::{summarize, Margins};
use crate::verify::Pole;
use crate::verify::{ChannelMetrics, Metrics, Robustness, StepMetrics};
use num_complex::Complex64;
use rayon::prelude::*;
use std::f64::consts::TAU;

/// The most samples of a step response.
pub const MAX_STEP_SAMPLES: usize = 400_000;

/// Everything the verifier reports about a sampled loop.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SampledMetrics {
    /// The analog figures' names, on the sampled loop: `poles` are the z-poles mapped to
    /// s = ln(z)/Ts, every frequency search runs up to Nyquist.
    pub metrics: Metrics,
    #[serde(skip)]
    pub sampling: Sampling,
    /// The closed-loop poles in z.
    pub z_poles: Vec<ZPole>,
    /// The z-poles with |z| >= 1: the modes that go (empty: stable).
    pub unstable_modes: Vec<ZPole>,
    /// C(z), descending powers of z (den monic), without the delay.
    pub controller_z_num: Vec<f64>,
    pub controller_z_den: Vec<f64>,
    /// The compensator's C(z) (num, den: descending powers of z, den monic), if any.
    pub compensator_z: Option<(Vec<f64>, Vec<f64>)>,
}

fn sens(l: Complex64) -> f64 {
    (1.0 / (1.0 + l)).norm()
}
fn comp(l: Complex64) -> f64 {
    (l / (1.0 + l)).norm()
}
fn disk(l: Complex64) -> f64 {
    ((1.0 - l) / (2.0 * (1.0 + l))).norm()
}

/// The figures of the sampled verifier that only some requirements read. A search that
/// judges many points against a spec without those requirements leaves them out (the
/// peaks as NaN, the margins without crossings) and verifies its answer with all of them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OptionalFigures {
    /// The peaks of σ_max of S, T and (S − T)/2: the disk margin and the 2×2 peaks.
    pub sigma_peaks: bool,
    /// The simultaneous margins.
    pub simultaneous: bool,
}

impl OptionalFigures {
    /// Every figure.
    pub const ALL: OptionalFigures = OptionalFigures {
        sigma_peaks: true,
        simultaneous: true,
    };
}

/// The figures of the loop on the unit circle, 0 < ω <= Nyquist.
struct FrequencyFigures {
    bandwidth_hz: Option<f64>,
    /// The main channel's peak (its DC value where that is larger), ω rad/s.
    peak: (f64, f64),
    cross_error_pct: Vec<(f64, f64)>,
    /// The peaks (value, ω rad/s) of σ_max of S, T and (S − T)/2.
    robustness: ((f64, f64), (f64, f64), (f64, f64)),
    loop_at_a_time: Margins,
    simultaneous: Margins,
}

/// [`FrequencyFigures`] of `l` on the grid over `[lo, hi]` (rad/s) placed by the
/// closed-loop `poles`, `dc` the main channel at DC, the `optional` ones where asked. The
/// figures read the same grid values but not each other: the grid values and the figures
/// are computed in parallel, each a pure function of the loop, so they are the same on
/// any number of threads.
fn frequency_figures(
    l: &SampledLoop,
    poles: &[Pole],
    [lo, hi]: [f64; 2],
    dc: Complex64,
    cross_at_hz: &[f64],
    optional: OptionalFigures,
) -> FrequencyFigures {
    let roots: Vec<Complex64> = poles.iter().map(|p| Complex64::new(p.re, p.im)).collect();
    let pts = with_ends(grid(lo, hi, &roots), lo, hi);
    let pts: Vec<f64> = pts.into_iter().filter(|&w| w <= hi).collect();
    let vals: Vec<_> = pts.par_iter().with_min_len(64).map(|&w| l.at(w)).collect();
    let (pts, vals) = (&pts[..], &vals[..]);
    let ((main, robustness), (loop_at_a_time, simultaneous)) = rayon::join(
        || {
            rayon::join(
                || {
                    let (pk, pk_w) = peak(l, pts, vals, |p| p.main.norm());
                    let bandwidth = bandwidth_hz(l, pts, vals);
                    (
                        bandwidth,
                        if pk > dc.norm() {
                            (pk, pk_w)
                        } else {
                            (dc.norm(), 0.0)
                        },
                    )
                },
                || {
                    if !optional.sigma_peaks {
                        let none = (f64::NAN, f64::NAN);
                        return (none, none, none);
                    }
                    let ((s, t), d) = rayon::join(
                        || {
                            rayon::join(
                                || sigma_peak(l, pts, vals, sens),
                                || sigma_peak(l, pts, vals, comp),
                            )
                        },
                        || sigma_peak(l, pts, vals, disk),
                    );
                    (s, t, d)
                },
            )
        },
        || {
            rayon::join(
                || loop_at_a_time(l, pts, vals),
                || match optional.simultaneous {
                    true => simultaneous(l, pts, vals),
                    false => summarize(Vec::new(), Vec::new()),
                },
            )
        },
    );
    FrequencyFigures {
        bandwidth_hz: main.0,
        peak: main.1,
        cross_error_pct: cross_at_hz
            .iter()
            .map(|&f| (f, 100.0 * l.at(TAU * f).cross.norm()))
            .collect(),
        robustness,
        loop_at_a_time,
        simultaneous,
    }
}

/// Verify the loop of `rs` sampled as `sampling`; cross errors at `cross_at_hz` (each
/// below Nyquist: `Sampling::check`).
pub fn verify_sampled(
    rs: &RateSensor,
    sampling: Sampling,
    cross_at_hz: &[f64],
) -> Result<SampledMetrics, LtiError> {
    verify_sampled_with(rs, sampling, None, cross_at_hz)
}

/// [`verify_sampled`] with the decoupling compensator `compensator` (if any) on the measured-rate
/// samples, mapped to z by the loop's discretization ([`SampledCompensator`]): the
/// figures of the compensated outputs in `metrics.compensated`.
pub fn verify_sampled_with(
    rs: &RateSensor,
    sampling: Sampling,
    compensator: Option<&Compensator>,
    cross_at_hz: &[f64],
) -> Result<SampledMetrics, LtiError> {
    verify_sampled_figures(rs, sampling, compensator, cross_at_hz, OptionalFigures::ALL)
}

/// [`verify_sampled_with`] with only the [`OptionalFigures`] that `optional` asks for.
pub fn verify_sampled_figures(
    rs: &RateSensor,
    sampling: Sampling,
    compensator: Option<&Compensator>,
    cross_at_hz: &[f64],
    optional: OptionalFigures,
) -> Result<SampledMetrics, LtiError> {
    let l = SampledLoop::new(rs, sampling)?;
    let sc = compensator
        .map(|c| SampledCompensator::new(c, sampling.discretization, l.sample_period_s()))
        .transpose()?;
    let ts = l.sample_period_s();
    let cl = closed_loop(&l)?;
    let zp = z_poles(&cl, ts);
    let poles = s_poles(&zp, ts);
    let stable = zp.iter().all(|p| p.magnitude < 1.0);
    let unstable_modes: Vec<ZPole> = zp.iter().copied().filter(|p| p.magnitude >= 1.0).collect();

    let (lo, _) = search_range_rad_s(rs);
    let hi = l.nyquist_rad_s();
    let lo = lo.min(1e-3 * hi);
    let dc = l.at(lo * 1e-3).main;
    let decay = poles.iter().map(|p| -p.re).fold(f64::INFINITY, f64::min);
    // The step response and the frequency figures are independent: on two threads where
    // there are (pure functions of the loop, the same figures whatever the threads).
    let (step, freq) = rayon::join(
        || match stable {
            true => main_step(&cl, None, rs.gyro.h, ts, decay, 0.001)
                .map(|y| y.map(|y| step_metrics(&y, ts, dc.re))),
            false => Ok(None),
        },
        || frequency_figures(&l, &poles, [lo, hi], dc, cross_at_hz, optional),
    );
    let step = step?.unwrap_or_else(|| StepMetrics::unstable(dc.re));
    let FrequencyFigures {
        bandwidth_hz,
        peak: (peak_v, peak_w),
        cross_error_pct,
        robustness: (sens_peak, comp_peak, disk_peak),
        loop_at_a_time,
        simultaneous,
    } = freq;
    let loop_channels = ChannelMetrics {
        bandwidth_hz,
        peak_db: 20.0 * peak_v.log10(),
        peak_hz: peak_w / TAU,
        cross_error_pct,
        step,
    };
    let robustness = Robustness::from_peaks(sens_peak, comp_peak, disk_peak, &poles);
    let compensated = match &sc {
        Some(c) => Some(compensated_channels(
            &l,
            c,
            &cl,
            &poles,
            [lo, hi],
            cross_at_hz,
            stable.then_some(decay),
        )?),
        None => None,
    };
    let metrics = Metrics {
        stable,
        poles,
        loop_at_a_time,
        simultaneous,
        robustness,
        loop_channels,
        compensated,
        freq_range_hz: [lo / TAU, hi / TAU],
        sampling: Some(sampling),
    };
    Ok(SampledMetrics {
        metrics,
        sampling,
        z_poles: zp,
        unstable_modes,
        controller_z_num: l.controller.num().descending(),
        controller_z_den: l.controller.den().descending(),
        compensator_z: sc.map(|c| (c.tf.num().descending(), c.tf.den().descending())),
    })
}
