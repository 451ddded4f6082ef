//! The main channel's step response in discrete time: a step of w_x makes the case angle
//! a ramp, whose samples −k·Ts enter the sampled angles exactly; the measured rate is
//! −M_y[k]/H. Overshoot, peak time and the settling to any band read off the samples:
//! the first sample after the last one outside the band.

use super::compensator::{compensated_closed_loop, SampledCompensator};
use super::metrics::MAX_STEP_SAMPLES;
use crate::model::lti::{LtiError, StateSpace};
use crate::verify::StepMetrics;
use nalgebra::DVector;

/// Samples computed per block: the state is stepped [`BLOCK`] samples at a time by A^BLOCK,
/// and the samples inside a block read off it by the rows c A^r.
const BLOCK: usize = 4;
/// Responses longer than this are stepped one sample at a time: they are of rates far above
/// the loop's frequencies, where A is near I and A^BLOCK's rounding, relative to A − I,
/// would move the settling of a long ramp-driven response.
const MAX_BLOCKED_SAMPLES: usize = 50_000;

/// The samples of w_x_meas for a unit step of w_x, k = 0..count. The loop
/// x[k + 1] = A x[k] + b d[k] (d the ramp of the case angle) is stepped a block of r
/// samples at once, x[k + r] = A^r x[k] + Σ_{i<r} A^(r−1−i) b d[k + i], and the samples
/// in between are c A^r x[k] plus the Markov parameters c A^j b on the ramp: one product
/// by A^BLOCK per block instead of one by A per sample (the same samples to rounding), up
/// to [`MAX_BLOCKED_SAMPLES`].
pub fn step_samples(cl: &StateSpace, h: f64, sample_period_s: f64, count: usize) -> Vec<f64> {
    if count > MAX_BLOCKED_SAMPLES {
        return step_samples_one_by_one(cl, h, sample_period_s, count);
    }
    let n = cl.order();
    let (c1, d1) = (cl.c.row(1).transpose().into_owned(), cl.d[(1, 0)]);
    // A^j b and (c A^j)ᵀ for j < BLOCK, c A^j b, and A^BLOCK.
    let mut a_b = vec![cl.b.column(0).into_owned()];
    let mut c_a = vec![c1.clone()];
    let at = cl.a.transpose();
    for j in 1..BLOCK {
        a_b.push(&cl.a * &a_b[j - 1]);
        c_a.push(&at * &c_a[j - 1]);
    }
    let markov: Vec<f64> = a_b.iter().map(|v| c1.dot(v)).collect();
    let a2 = &cl.a * &cl.a;
    let a_block = &a2 * &a2;
    debug_assert_eq!(BLOCK, 4);
    let (mut x, mut next) = (DVector::<f64>::zeros(n), DVector::<f64>::zeros(n));
    let mut y = Vec::with_capacity(count);
    let mut k = 0;
    while k < count {
        let d = |i: usize| -((k + i) as f64) * sample_period_s;
        let m = BLOCK.min(count - k);
        for r in 0..m {
            let v = c_a[r].dot(&x) + (0..r).map(|i| markov[r - 1 - i] * d(i)).sum::<f64>();
            y.push(-(v + d1 * d(r)) / h);
        }
        if m < BLOCK {
            break;
        }
        // x ← A^BLOCK x + Σ A^(BLOCK−1−i) b d[k + i], without allocating
        next.gemv(1.0, &a_block, &x, 0.0);
        for (i, v) in a_b.iter().rev().enumerate() {
            next.axpy(d(i), v, 1.0);
        }
        std::mem::swap(&mut x, &mut next);
        k += BLOCK;
    }
    y
}

/// [`step_samples`] one sample at a time: x ← A x + b d.
fn step_samples_one_by_one(
    cl: &StateSpace,
    h: f64,
    sample_period_s: f64,
    count: usize,
) -> Vec<f64> {
    let n = cl.order();
    let (c1, d1) = (cl.c.row(1).transpose(), cl.d[(1, 0)]);
    let b0 = cl.b.column(0);
    let (mut x, mut next) = (DVector::<f64>::zeros(n), DVector::<f64>::zeros(n));
    let mut y = Vec::with_capacity(count);
    for k in 0..count {
        let d = -(k as f64) * sample_period_s;
        y.push(-(c1.dot(&x) + d1 * d) / h);
        // x ← A x + b d, without allocating
        next.gemv(1.0, &cl.a, &x, 0.0);
        next.axpy(d, &b0, 1.0);
        std::mem::swap(&mut x, &mut next);
    }
    y
}

/// Samples of a step that decays at `decay_per_s` (its slowest mode) long enough to judge
/// its settling to ±`fraction` of the final value: ten time constants, or ln(1/fraction)
/// + 3 for a band narrower than e^−7, at most [`MAX_STEP_SAMPLES`].
pub(super) fn horizon_samples(decay_per_s: f64, ts: f64, fraction: f64) -> usize {
    let constants = 10f64.max((1.0 / fraction).ln() + 3.0);
    let t_end = (constants / decay_per_s).min(MAX_STEP_SAMPLES as f64 * ts);
    (t_end / ts).ceil() as usize + 1
}

/// The samples of the main output (compensated by `comp`, if any) for a unit step of
/// w_x, long enough for the band ±`fraction` ([`horizon_samples`]); `loop_decay_per_s`
/// is the slowest decay of the closed loop `cl` (stable). None: the compensator has a
/// pole on or outside the unit circle.
pub(super) fn main_step(
    cl: &StateSpace,
    comp: Option<&SampledCompensator>,
    h: f64,
    ts: f64,
    loop_decay_per_s: f64,
    fraction: f64,
) -> Result<Option<Vec<f64>>, LtiError> {
    let Some(c) = comp else {
        let count = horizon_samples(loop_decay_per_s, ts, fraction);
        return Ok(Some(step_samples(cl, h, ts, count)));
    };
    let mut decay = loop_decay_per_s;
    for p in c.z_poles() {
        if p.norm() >= 1.0 {
            return Ok(None);
        }
        if p.norm() > 0.0 {
            decay = decay.min(-p.norm().ln() / ts);
        }
    }
    let ccl = compensated_closed_loop(cl, c)?;
    let count = horizon_samples(decay, ts, fraction);
    Ok(Some(step_samples(&ccl, h, ts, count)))
}

/// Overshoot, peak time and settling times of the samples `y` (period `ts`) against the
/// final value: settled from the first sample after the last one outside ±2 % (±0.1 %).
pub fn step_metrics(y: &[f64], ts: f64, final_value: f64) -> StepMetrics {
    let (imax, ymax) =
        y.iter().enumerate().fold(
            (0, f64::NEG_INFINITY),
            |a, (i, &v)| if v > a.1 { (i, v) } else { a },
        );
    StepMetrics {
        overshoot_pct: ((ymax - final_value) / final_value * 100.0).max(0.0),
        peak_time_s: imax as f64 * ts,
        settling_time_s: settled(y, ts, final_value, 0.02),
        settling_time_0p1_pct_s: settled(y, ts, final_value, 0.001),
        final_value,
    }
}

/// The first sample time after the last sample outside ±`fraction`·|final value| (None:
/// the last sample is still outside).
pub(super) fn settled(y: &[f64], ts: f64, final_value: f64, fraction: f64) -> Option<f64> {
    let band = fraction * final_value.abs();
    match y.iter().rposition(|v| (v - final_value).abs() > band) {
        Some(i) if i + 1 < y.len() => Some((i + 1) as f64 * ts),
        Some(_) => None,
        None => Some(0.0),
    }
}
