//! The outputs (main and cross, with the compensator if any) over frequency: bandwidth,
//! peak, cross errors and band maxima.

use super::grid::{grid, merge_sorted, search_range_rad_s};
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
    let pts = with_ends(grid(lo, hi, roots), lo, hi);
    let vals: Vec<f64> = pts.iter().map(|&x| f(x)).collect();
    Some(band_max_on(f, &pts, &vals))
}

/// The points [`band_max`] searches: a grid with both ends of the band added, sorted.
pub(super) fn with_ends(pts: Vec<f64>, lo: f64, hi: f64) -> Vec<f64> {
    merge_sorted(&pts, vec![lo, hi])
}

/// [`band_max`] on given points `pts` (sorted, not empty) with `vals[i] = f(pts[i])`:
/// callers that search several functions of one response share its evaluations.
///
/// A sample equal to both its neighbours and not above the best so far (a plateau: a
/// response at its asymptote to machine precision, |S| = 1 or |(S − T)/2| = 1/2 beyond the
/// loop's frequencies, where most grid points are such "maxima") is not refined: there the
/// search would return its value, which replaces no best that is already as large.
pub(super) fn band_max_on<F: Fn(f64) -> f64 + ?Sized>(
    f: &F,
    pts: &[f64],
    vals: &[f64],
) -> (f64, f64) {
    band_max_refining(f, pts, vals, true, |_, _| f64::INFINITY)
}

/// [`band_max_on`] given `bound(a, b)`, an upper bound of every value f (as computed) takes
/// on [a, b]: a local maximum not above the best so far whose bracket's bound is below it
/// is not refined either (the refinement could only return a value that replaces no best).
pub(super) fn band_max_bounded<F: Fn(f64) -> f64 + ?Sized, B: Fn(f64, f64) -> f64>(
    f: &F,
    pts: &[f64],
    vals: &[f64],
    bound: B,
) -> (f64, f64) {
    band_max_refining(f, pts, vals, true, bound)
}

/// [`band_max_bounded`], with (`skip_plateaus`) or without the plateau rule: without it and
/// with an infinite bound every local maximum is refined (the tests' reference).
fn band_max_refining<F: Fn(f64) -> f64 + ?Sized, B: Fn(f64, f64) -> f64>(
    f: &F,
    pts: &[f64],
    vals: &[f64],
    skip_plateaus: bool,
    bound: B,
) -> (f64, f64) {
    let mut best = (pts[0], vals[0]);
    for i in 0..pts.len() {
        let plateau =
            i > 0 && i + 1 < pts.len() && vals[i - 1] == vals[i] && vals[i + 1] == vals[i];
        if skip_plateaus && plateau && vals[i] <= best.1 {
            continue;
        }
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
            if vals[i] <= best.1 && bound(a, b) < best.1 {
                continue;
            }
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
    best
}

/// Bandwidth, peak, cross errors and step response of one pair of outputs (`cl_roots`: the
/// closed-loop roots, where the search grid is clustered with the compensator's poles).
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
    let base = &grid(lo, hi, &roots);
    // |main| from its square (it neither overflows nor matters where it underflows)
    let main_mag = |w: f64| outputs_at(rs, comp, w).0.norm_sqr().sqrt();
    // |main| on the grid, once: the bandwidth scan and the peak search both read it.
    let base_vals: Vec<f64> = base.iter().map(|&w| main_mag(w)).collect();

    // Bandwidth: first fall of |main| below 1/√2.
    let target = std::f64::consts::FRAC_1_SQRT_2;
    let mut bandwidth_hz = None;
    let g = |w: f64| main_mag(w) - target;
    for i in 1..base.len() {
        if base_vals[i - 1] - target >= 0.0 && base_vals[i] - target < 0.0 {
            bandwidth_hz = Some(brent(&g, base[i - 1], base[i]) / TAU);
            break;
        }
    }

    // Peak of |main|, dB; DC value |main(0)| = 1 (0 dB) is the floor.
    let dc = outputs_at(rs, comp, 0.0).0.norm();
    let (mut peak_w, mut peak) = (0.0, if dc.is_finite() { dc } else { 1.0 });
    if hi > lo {
        let (pts, vals) = with_ends_vals(base, &base_vals, lo, hi, &main_mag);
        let (w, v) = band_max_on(&main_mag, &pts, &vals);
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

/// [`with_ends`] of a sorted, deduplicated grid together with the values `f` takes there,
/// given on the grid: only the added ends are evaluated.
fn with_ends_vals(
    base: &[f64],
    base_vals: &[f64],
    lo: f64,
    hi: f64,
    f: &dyn Fn(f64) -> f64,
) -> (Vec<f64>, Vec<f64>) {
    let mut pv: Vec<(f64, f64)> = base
        .iter()
        .copied()
        .zip(base_vals.iter().copied())
        .collect();
    for e in [lo, hi] {
        if !pv.iter().any(|p| p.0 == e) {
            pv.push((e, f(e)));
        }
    }
    pv.sort_by(|a, b| a.0.total_cmp(&b.0));
    pv.into_iter().unzip()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;

    /// [`band_max_on`] as it was, every local maximum refined (plateaus too): the reference.
    fn band_max_on_reference<F: Fn(f64) -> f64 + ?Sized>(
        f: &F,
        pts: &[f64],
        vals: &[f64],
    ) -> (f64, f64) {
        band_max_refining(f, pts, vals, false, |_, _| f64::INFINITY)
    }

    /// The search that skips plateaus finds the peaks of the reference, bit for bit, on
    /// |main|, |cross|, |S|, |T| and |(S − T)/2| (both halves) of catalog loops with the
    /// gain and time constants scaled, and on a function with plateaus at both ends.
    #[test]
    fn plateau_skip_equals_full_refinement() {
        let one = Complex64::new(1.0, 0.0);
        let mut plateaus = 0;
        for e in catalog::all() {
            for (fk, f1, f2) in [
                (1.0, 1.0, 1.0),
                (2.5, 0.3, 1.7),
                (0.4, 3.0, 0.5),
                (6.0, 1.0, 3.0),
            ] {
                let lp = crate::model::Controller::from(e.lp).scaled(&[fk, f1, f2]);
                let rs = RateSensor::new(e.gyro.clone(), lp);
                let roots = closed_loop_roots_and_comp(&rs, None);
                let (lo, hi) = search_range_rad_s(&rs);
                let pts = with_ends(grid(lo, hi, &roots), lo, hi);
                let fs: Vec<Box<dyn Fn(f64) -> f64 + '_>> = vec![
                    Box::new(|w| outputs_at(&rs, None, w).0.norm()),
                    Box::new(|w| outputs_at(&rs, None, w).1.norm()),
                    Box::new(|w| (one / (1.0 + rs.complex_loop(Complex64::new(0.0, w)))).norm()),
                    Box::new(|w| (one / (1.0 + rs.complex_loop(Complex64::new(0.0, -w)))).norm()),
                    Box::new(|w| {
                        let l = rs.complex_loop(Complex64::new(0.0, w));
                        (l / (1.0 + l)).norm()
                    }),
                    Box::new(|w| {
                        let l = rs.complex_loop(Complex64::new(0.0, -w));
                        ((1.0 - l) / (2.0 * (1.0 + l))).norm()
                    }),
                ];
                for f in &fs {
                    let vals: Vec<f64> = pts.iter().map(|&x| f(x)).collect();
                    plateaus += (1..vals.len() - 1)
                        .filter(|&i| vals[i - 1] == vals[i] && vals[i + 1] == vals[i])
                        .count();
                    assert_eq!(
                        band_max_on(f, &pts, &vals),
                        band_max_on_reference(f, &pts, &vals)
                    );
                }
            }
        }
        assert!(plateaus > 100, "{plateaus}");
        let f = |x: f64| {
            if x < 1.0 {
                2.0
            } else if x > 5.0 {
                1.0
            } else {
                2.0 + (x - 1.0) * (5.0 - x)
            }
        };
        let pts: Vec<f64> = (0..200).map(|i| 0.05 * i as f64).collect();
        let vals: Vec<f64> = pts.iter().map(|&x| f(x)).collect();
        assert_eq!(
            band_max_on(&f, &pts, &vals),
            band_max_on_reference(&f, &pts, &vals)
        );
    }

    /// The shared-evaluation peak search is the plain one, bit for bit, and so are the
    /// points: `with_ends_vals` equals `with_ends` with `f` evaluated everywhere.
    #[test]
    fn shared_grid_search_equals_the_plain_one() {
        let f = |x: f64| (1.0 / ((x - 3.0).powi(2) + 0.01)).sqrt() + (x * 0.7).sin();
        let roots = [Complex64::new(-0.05, 3.0), Complex64::new(-0.4, 11.0)];
        for (lo, hi) in [(0.1, 100.0), (0.37, 2.9), (1e-3, 1e3)] {
            let base = grid(lo, hi, &roots);
            let vals: Vec<f64> = base.iter().map(|&x| f(x)).collect();
            let (pts, pv) = with_ends_vals(&base, &vals, lo, hi, &f);
            assert_eq!(pts, with_ends(base.clone(), lo, hi));
            let direct: Vec<f64> = pts.iter().map(|&x| f(x)).collect();
            assert_eq!(pv, direct);
            assert_eq!(
                Some(band_max_on(&f, &pts, &pv)),
                band_max(&f, lo, hi, &roots)
            );
        }
    }
}
