//! The outputs (main and cross, with the compensator if any) over frequency: bandwidth,
//! peak, cross errors and band maxima.

use super::grid::{grid, search_range_rad_s};
use super::metrics::ChannelMetrics;
use super::poles::closed_loop_roots_and_comp;
use super::step::step_metrics;
use crate::model::{Compensator, RateSensor};
use crate::util::poly::Poly;
use crate::util::roots::{brent, golden_max};
use num_complex::Complex64;
use std::f64::consts::TAU;

/// Main and cross of the outputs at ω (rad/s), with the compensator if any:
/// x_c = x + C·y, y_c = y - C·x.
pub fn outputs_at(rs: &RateSensor, comp: Option<&Compensator>, w: f64) -> (Complex64, Complex64) {
    let s = Complex64::new(0.0, w);
    let ch = rs.channels(s);
    match comp {
        None => (ch.main, ch.cross),
        Some(c) => {
            let cv = c.eval(s);
            (ch.main + cv * ch.cross, ch.cross - cv * ch.main)
        }
    }
}

/// `outputs_at` at frequency f (Hz).
pub fn outputs_hz(
    rs: &RateSensor,
    comp: Option<&Compensator>,
    f_hz: f64,
) -> (Complex64, Complex64) {
    outputs_at(rs, comp, TAU * f_hz)
}

/// Worst (largest) |cross| over a band [lo, hi] Hz of the given outputs, percent, and where.
pub fn worst_cross_error_pct(
    rs: &RateSensor,
    comp: Option<&Compensator>,
    band_hz: [f64; 2],
) -> (f64, f64) {
    let lo = band_hz[0].max(1e-6 * band_hz[1].max(1e-9));
    let hi = band_hz[1];
    let f = |fhz: f64| outputs_at(rs, comp, TAU * fhz).1.norm();
    let roots_hz: Vec<Complex64> = closed_loop_roots_and_comp(rs, comp)
        .iter()
        .map(|r| r / TAU)
        .collect();
    band_max(&f, lo, hi, &roots_hz)
        .map(|(fhz, v)| (fhz, 100.0 * v))
        .unwrap_or((hi, 100.0 * f(hi)))
}

/// Global maximum of a real function of frequency over [lo, hi]: dense grid with clusters
/// at lightly damped roots, each local maximum refined by golden section. The roots are in
/// the unit of the frequency (rad/s roots for a function of rad/s, Hz for Hz).
pub(super) fn band_max(
    f: &dyn Fn(f64) -> f64,
    lo: f64,
    hi: f64,
    roots: &[Complex64],
) -> Option<(f64, f64)> {
    if !(hi > lo) {
        return None;
    }
    let mut pts = grid(lo, hi, roots);
    pts.insert(0, lo);
    pts.push(hi);
    pts.sort_by(f64::total_cmp);
    pts.dedup();
    let vals: Vec<f64> = pts.iter().map(|&x| f(x)).collect();
    let mut best = (pts[0], vals[0]);
    for i in 0..pts.len() {
        let left = if i > 0 {
            vals[i - 1]
        } else {
            f64::NEG_INFINITY
        };
        let right = if i + 1 < pts.len() {
            vals[i + 1]
        } else {
            f64::NEG_INFINITY
        };
        if vals[i] >= left && vals[i] >= right {
            let a = pts[i.saturating_sub(1)];
            let b = pts[(i + 1).min(pts.len() - 1)];
            let (x, v) = if a < b {
                golden_max(f, a, b)
            } else {
                (pts[i], vals[i])
            };
            let (x, v) = if v >= vals[i] {
                (x, v)
            } else {
                (pts[i], vals[i])
            };
            if v > best.1 {
                best = (x, v);
            }
        }
    }
    Some(best)
}

/// Bandwidth, peak, cross errors and step response of one pair of outputs.
pub(crate) fn channel_metrics(
    rs: &RateSensor,
    comp: Option<&Compensator>,
    cross_at_hz: &[f64],
    cl_roots: &[Complex64],
) -> ChannelMetrics {
    let (lo, hi) = search_range_rad_s(rs);
    let mut roots: Vec<Complex64> = cl_roots.to_vec();
    if let Some(c) = comp {
        roots.extend(Poly::from_descending(&c.den).roots());
    }
    let main_mag = |w: f64| outputs_at(rs, comp, w).0.norm();
    let base = grid(lo, hi, &roots);

    // Bandwidth: first fall of |main| below 1/√2.
    let target = std::f64::consts::FRAC_1_SQRT_2;
    let mut bandwidth_hz = None;
    let g = |w: f64| main_mag(w) - target;
    let mut prev = (base[0], g(base[0]));
    for &w in &base[1..] {
        let cur = (w, g(w));
        if prev.1 >= 0.0 && cur.1 < 0.0 {
            bandwidth_hz = Some(brent(&g, prev.0, cur.0) / TAU);
            break;
        }
        prev = cur;
    }

    // Peak of |main|, dB; DC value |main(0)| = 1 (0 dB) is the floor.
    let dc = outputs_at(rs, comp, 0.0).0.norm();
    let (mut peak_w, mut peak) = (0.0, if dc.is_finite() { dc } else { 1.0 });
    if let Some((w, v)) = band_max(&main_mag, lo, hi, &roots) {
        if v > peak {
            peak = v;
            peak_w = w;
        }
    }

    let cross_error_pct = cross_at_hz
        .iter()
        .map(|&f| (f, 100.0 * outputs_at(rs, comp, TAU * f).1.norm()))
        .collect();

    ChannelMetrics {
        bandwidth_hz,
        peak_db: 20.0 * peak.log10(),
        peak_hz: peak_w / TAU,
        cross_error_pct,
        step: step_metrics(rs, comp, cl_roots),
    }
}
