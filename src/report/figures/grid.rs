//! Frequency grids and the responses drawn on them.

use super::Trace;
use crate::spec::Requirement;
use crate::spec::Requirements;
use crate::util::poly::Poly;
use num_complex::Complex64;
use std::f64::consts::TAU;

/// `n` log-spaced frequencies on [lo, hi] plus clusters at the lightly damped roots
/// (damping < 0.3) of `roots` (rad/s), so a narrow resonance is drawn with its peak.
/// Returns Hz, ascending, without duplicates.
pub(super) fn grid_hz(lo: f64, hi: f64, n: usize, roots: &[Complex64]) -> Vec<f64> {
    let (l0, l1) = (lo.log10(), hi.log10());
    let mut v: Vec<f64> = (0..n)
        .map(|i| 10f64.powf(l0 + (l1 - l0) * i as f64 / (n - 1) as f64))
        .collect();
    for r in roots {
        let m = r.norm();
        if !(m.is_finite() && m > 0.0) {
            continue;
        }
        let zeta = (-r.re / m).clamp(1e-6, 1.0);
        if zeta >= 0.3 {
            continue;
        }
        let f0 = r.im.abs().max(1e-12) / TAU;
        for k in -40i32..=40 {
            let f = f0 * (1.0 + zeta * k as f64 / 8.0);
            if f > lo && f < hi {
                v.push(f);
            }
        }
    }
    v.sort_by(f64::total_cmp);
    v.dedup_by(|a, b| (*a / *b - 1.0).abs() < 1e-9);
    v
}

/// The loop-at-a-time loop L_x of every distinct loop of some traces on the grid of the
/// Nyquist and Nichols figures, with the roots of its denominator: computed once for
/// the figures that draw or count them.
pub struct LoopSweep {
    /// One entry a distinct loop, in the order of [`super::distinct_loops`], on one grid
    /// (Hz): the verifier's search ranges of all traces, with clusters at the lightly
    /// damped poles of L_x ([`grid_hz`], 2000 points).
    pub(super) loops: Vec<LoopCurve>,
}

/// L_x of one loop on a [`LoopSweep`]'s grid.
pub(super) struct LoopCurve {
    /// The index of the loop's first trace.
    pub(super) trace: usize,
    /// Roots of the denominator of L_x, rad/s.
    pub(super) den_roots: Vec<Complex64>,
    /// L_x(j 2π f) at each f of the sweep's grid.
    pub(super) lx: Vec<Complex64>,
}

impl LoopSweep {
    /// The sweep of the distinct loops of `traces`.
    pub fn new(traces: &[Trace]) -> Self {
        let mut loops: Vec<LoopCurve> = super::distinct_loops(traces)
            .into_iter()
            .map(|i| LoopCurve {
                trace: i,
                den_roots: traces[i].rs.loop_at_a_time_tf().1.roots(),
                lx: Vec::new(),
            })
            .collect();
        let mut roots = Vec::new();
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for t in traces {
            if let Some(l) = loops.iter().find(|l| traces[l.trace].rs == t.rs) {
                roots.extend_from_slice(&l.den_roots);
            }
            let (a, b) = crate::verify::search_range_rad_s(t.rs);
            lo = lo.min(a / TAU);
            hi = hi.max(b / TAU);
        }
        let f_hz = grid_hz(lo.max(1e-4), hi.min(1e7), 2000, &roots);
        for l in &mut loops {
            let rs = traces[l.trace].rs;
            l.lx = f_hz
                .iter()
                .map(|&f| rs.loop_at_a_time(Complex64::new(0.0, TAU * f)))
                .collect();
        }
        LoopSweep { loops }
    }

    /// The curve of the loop of trace `i` of the traces the sweep was made of.
    pub(super) fn of(&self, traces: &[Trace], i: usize) -> Option<&LoopCurve> {
        self.loops
            .iter()
            .find(|l| traces[l.trace].rs == traces[i].rs)
    }
}

/// The outputs (main, cross) of every trace on the grid of the Bode and cross-error
/// figures: computed once for both.
pub struct ChannelSweep {
    /// Hz, ascending: the frequency axis of the figures ([`freq_range_hz`]) with
    /// clusters at the lightly damped poles of the drawn outputs ([`grid_hz`], 900
    /// points).
    pub(super) f_hz: Vec<f64>,
    /// Per trace (in their order), the main and the cross output at each f
    /// ([`crate::verify::outputs_at`]).
    pub(super) outputs: Vec<(Vec<Complex64>, Vec<Complex64>)>,
}

impl ChannelSweep {
    /// The sweep of `traces` on the frequency axis the requirements `req` widen.
    pub fn new(traces: &[Trace], req: Option<&Requirements>) -> Self {
        let (lo, hi) = freq_range_hz(traces, req);
        let mut roots = Vec::new();
        for t in traces {
            roots.extend(closed_loop_roots(t));
        }
        let f_hz = grid_hz(lo, hi, 900, &roots);
        let outputs = traces
            .iter()
            .map(|t| {
                f_hz.iter()
                    .map(|&f| crate::verify::outputs_at(t.rs, t.comp, TAU * f))
                    .unzip()
            })
            .collect();
        ChannelSweep { f_hz, outputs }
    }
}

/// Poles of the drawn outputs, rad/s: the closed loop's and the compensator's.
pub(super) fn closed_loop_roots(t: &Trace) -> Vec<Complex64> {
    let mut r = t.rs.characteristic_poly().roots();
    if let Some(c) = t.comp {
        r.extend(Poly::from_descending(&c.den).roots());
    }
    r
}

/// Frequency axis of every figure with one, Hz: decades from the one at or below half
/// the lowest requirement frequency (cross-error band edge or point, minimum bandwidth;
/// 0.1 Hz at most) to the one above 5 times the highest nutation frequency H/A of the
/// traces and twice the highest requirement frequency (1 kHz at least), a hair wider so
/// that both end ticks are drawn.
pub(super) fn freq_range_hz(traces: &[Trace], req: Option<&Requirements>) -> (f64, f64) {
    let nut = traces
        .iter()
        .map(|t| t.rs.gyro.nutation_rad_s() / TAU)
        .fold(0.0, f64::max);
    let req_f = requirement_freqs_hz(req);
    let f_lo = req_f.iter().fold(0.2f64, |a, &b| a.min(b)) / 2.0;
    let f_hi = req_f
        .iter()
        .fold(5.0 * nut, |a, &b| a.max(2.0 * b))
        .max(1e3);
    let lo = 10f64.powf(f_lo.max(1e-6).log10().floor());
    let hi = 10f64.powf(f_hi.min(1e7).log10().ceil());
    (lo * (1.0 - 1e-9), hi * (1.0 + 1e-9))
}

/// The frequencies the requirements name, Hz: the cross-error band edges (or its point
/// when there is a limit) and the minimum bandwidth.
pub(super) fn requirement_freqs_hz(req: Option<&Requirements>) -> Vec<f64> {
    let mut v = Vec::new();
    if let Some(r) = req {
        if r.limit(Requirement::CrossErrorPct).is_some() {
            match r.cross_error_band_hz {
                Some([a, b]) => v.extend([a, b]),
                None => v.push(r.cross_error_at_hz),
            }
        }
        v.extend(r.limit(Requirement::BandwidthHz));
    }
    v.retain(|f| f.is_finite() && *f > 0.0);
    v
}

/// A phase in degrees wrapped into the window (-360°, 0] of the margin figure: -180° is
/// inside, and the phase margin at a gain crossover is this value + 180°.
pub(super) fn wrap_window_deg(p: f64) -> f64 {
    let w = p.rem_euclid(360.0);
    if w == 0.0 {
        0.0
    } else {
        w - 360.0
    }
}

/// The polyline (Hz, wrapped deg) of phases `p_deg` (any branch) on `f_hz`, cut where
/// the phase leaves the window (top - 360°, top]: each piece is closed at the window
/// edge at the interpolated frequency and the next starts at the opposite edge, so no
/// vertical jump is drawn.
pub(super) fn wrapped_runs(f_hz: &[f64], p_deg: &[f64], top: f64) -> Vec<Vec<(f64, f64)>> {
    wrapped_runs_0(f_hz, &p_deg.iter().map(|p| p - top).collect::<Vec<_>>())
        .into_iter()
        .map(|r| r.into_iter().map(|(f, y)| (f, y + top)).collect())
        .collect()
}

/// [`wrapped_runs`] for the window (-360°, 0].
fn wrapped_runs_0(f_hz: &[f64], p_deg: &[f64]) -> Vec<Vec<(f64, f64)>> {
    let mut runs: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    let mut prev: Option<(f64, f64)> = None;
    for (&f, &p) in f_hz.iter().zip(p_deg) {
        if !(f.is_finite() && p.is_finite()) {
            runs.extend((!cur.is_empty()).then(|| std::mem::take(&mut cur)));
            prev = None;
            continue;
        }
        let w = wrap_window_deg(p);
        if let Some((f0, w0)) = prev {
            // the true change, |d| <= 180°
            let d = wrap_window_deg(w - w0 + 180.0) + 180.0;
            let u = w0 + d;
            let edge = if u > 0.0 {
                Some((0.0, -360.0))
            } else if u <= -360.0 {
                Some((-360.0, 0.0))
            } else {
                None
            };
            if let Some((out, back)) = edge {
                let t = if d != 0.0 { (out - w0) / d } else { 0.0 };
                let ft = f0 * (f / f0).powf(t.clamp(0.0, 1.0));
                cur.push((ft, out));
                runs.push(std::mem::take(&mut cur));
                cur.push((ft, back));
            }
        }
        cur.push((f, w));
        prev = Some((f, w));
    }
    if !cur.is_empty() {
        runs.push(cur);
    }
    runs
}

/// Phases `p_deg` (any branch) made continuous along the grid: each step taken as the
/// change in (-180°, 180], the first finite value in (-180°, 180]. A non-finite value
/// stays non-finite and the next finite one continues from the last finite one.
pub(super) fn unwrapped_deg(p_deg: &[f64]) -> Vec<f64> {
    let mut prev: Option<f64> = None;
    p_deg
        .iter()
        .map(|&p| {
            if !p.is_finite() {
                return p;
            }
            let u = match prev {
                None => wrap_window_deg(p + 180.0) + 180.0,
                Some(q) => q + wrap_window_deg(p - q + 180.0) + 180.0,
            };
            prev = Some(u);
            u
        })
        .collect()
}

/// Magnitude in dB.
pub(super) fn db(x: f64) -> f64 {
    20.0 * x.log10()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{catalog, RateSensor};

    #[test]
    fn frequency_range_covers_the_requirement_band_and_the_nutation() {
        let e = catalog::find("MG-4").unwrap();
        let rs = RateSensor::new(e.gyro, e.lp);
        let t = [Trace {
            label: String::new(),
            role: super::super::Role::Design,
            rs: &rs,
            comp: None,
        }];
        // nutation H/A of MG-4 by hand, Hz
        let nut_hz = rs.gyro.h / rs.gyro.a / TAU;
        let mut req = {
            let mut r = Requirements::default();
            r.set_limit(Requirement::CrossErrorPct, Some(5.0));
            r.set_limit(Requirement::BandwidthHz, Some(60.0));
            r.cross_error_band_hz = Some([0.05, 20.0]);
            r
        };
        let (lo, hi) = freq_range_hz(&t, Some(&req));
        assert!(lo <= 0.05 / 1.5 && hi >= 2.0 * nut_hz, "{lo} {hi} {nut_hz}");
        // decades
        assert!((lo.log10() - lo.log10().round()).abs() < 1e-6);
        req.cross_error_band_hz = Some([0.1, 3000.0]);
        let (lo, hi) = freq_range_hz(&t, Some(&req));
        assert!(lo < 0.1 && hi >= 3000.0 * 1.5, "{lo} {hi}");
        // no requirements: at least 0.1 Hz to past 5x the nutation
        let (lo, hi) = freq_range_hz(&t, None);
        assert!(lo <= 0.1 && hi >= 5.0 * nut_hz);
    }

    #[test]
    fn window_wraps_into_minus_360_to_0() {
        for (p, w) in [
            (-90.0, -90.0),
            (0.0, 0.0),
            (180.0, -180.0),
            (-180.0, -180.0),
            (10.0, -350.0),
            (-360.0, 0.0),
            (-450.0, -90.0),
            (725.0, -355.0),
        ] {
            assert!(
                (wrap_window_deg(p) - w).abs() < 1e-12,
                "{p} -> {}",
                wrap_window_deg(p)
            );
        }
    }

    #[test]
    fn unwrapped_phase_is_continuous_and_on_the_true_branch() {
        // -90° falling to -880° (2.2 turns), given on the branch (-180°, 180]
        let truth: Vec<f64> = (0..301).map(|i| -90.0 - 790.0 * i as f64 / 300.0).collect();
        let given: Vec<f64> = truth
            .iter()
            .map(|p| wrap_window_deg(p + 180.0) + 180.0)
            .collect();
        let u = unwrapped_deg(&given);
        for (a, b) in u.iter().zip(&truth) {
            assert!((a - b).abs() < 1e-9, "{a} vs {b}");
        }
        // a gap keeps its place and the curve continues from the last finite value
        let mut g = given.clone();
        g[150] = f64::NAN;
        let u = unwrapped_deg(&g);
        assert!(u[150].is_nan());
        assert!((u[151] - truth[151]).abs() < 1e-9);
        // the first value is taken in (-180°, 180]
        assert_eq!(unwrapped_deg(&[540.0, 530.0]), vec![180.0, 170.0]);
    }

    #[test]
    fn wrapped_runs_stay_in_the_window_and_close_at_the_edges() {
        // a phase falling linearly from -90° to -880° (2.2 turns) over 3 decades
        let f: Vec<f64> = (0..301).map(|i| 10f64.powf(i as f64 / 100.0)).collect();
        let p: Vec<f64> = (0..301).map(|i| -90.0 - 790.0 * i as f64 / 300.0).collect();
        let runs = wrapped_runs(&f, &p, 0.0);
        // leaves the window through -360° twice (at -360° and -720°)
        assert_eq!(runs.len(), 3);
        for r in &runs {
            assert!(r.iter().all(|&(_, y)| (-360.0..=0.0).contains(&y)));
            // no jump inside a run
            assert!(r.windows(2).all(|w| (w[1].1 - w[0].1).abs() < 10.0));
        }
        // the first run ends at -360° where the line reaches -360°: after 270/790 of the
        // 3 decades (log-frequency interpolation between samples)
        let end = runs[0].last().unwrap();
        assert_eq!(end.1, -360.0);
        let f_edge = 10f64.powf(3.0 * 270.0 / 790.0);
        assert!((end.0 / f_edge - 1.0).abs() < 1e-9, "{} {f_edge}", end.0);
        assert_eq!(runs[1][0].1, 0.0);
        // the same in (-180°, 180]: wraps at -180° and -540°
        let runs = wrapped_runs(&f, &p, 180.0);
        assert_eq!(runs.len(), 3);
        assert!(runs
            .iter()
            .flatten()
            .all(|&(_, y)| (-180.0..=180.0).contains(&y)));
    }
}
