//! Margins of the sampled loop on the unit circle, 0 < ω <= Nyquist: loop-at-a-time
//! (channel x broken at the torquer, y closed) and simultaneous (the complex loop on both
//! halves), from the analog verifier's crossing search on the sampled responses.

use super::point::LoopPoint;
use super::sampled_loop::SampledLoop;
use crate::verify::grid::sample_on;
use crate::verify::margins::{
    crossings_on, dedup_crossings, summarize, GainCrossing, Margins, PhaseCrossing,
};
use num_complex::Complex64;
use std::f64::consts::TAU;

/// Crossings of one response `l` on the points `pts` (rad/s, the last one Nyquist), with
/// `vals[i] = l(pts[i])`, on the half `sign`; at Nyquist the response is real, so a
/// negative value there is a phase crossing of its own (the grid cannot bracket it).
fn crossings(
    l: &dyn Fn(f64) -> Complex64,
    pts: &[f64],
    vals: &[Complex64],
    sign: f64,
    g: &mut Vec<GainCrossing>,
    p: &mut Vec<PhaseCrossing>,
) {
    let samples = near_crossings_refined(l, &sample_on(l, pts, vals));
    crossings_on(l, &samples, sign, g, p);
    let wn = *pts.last().expect("a grid");
    let v = *vals.last().expect("a grid");
    let at_nyquist = p
        .iter()
        .any(|c| (c.freq_hz.abs() * TAU - wn).abs() <= 1e-9 * wn);
    if v.re < 0.0 && v.im.abs() <= 1e-9 * v.norm() && !at_nyquist {
        p.push(PhaseCrossing {
            freq_hz: sign * wn / TAU,
            gain_margin_db: -20.0 * v.norm().log10(),
        });
    }
}

/// `samples` of `l` with every interval next to a crossing (an end within 10 % of |L| = 1,
/// or of the negative real axis: |Im L| < 0.1 |L|, Re L < 0) over which L turns by more
/// than 5° or changes by more than 0.5 dB split in two, again and again (depth 10). The
/// analog margins have exact seeds from the crossing polynomials; here a lightly damped
/// resonance can lift |L| above 1 and back between two points of the grid (sampled mg4_comp
/// at 4 kHz: 477.41-478.82 Hz, between points 1.9 Hz apart, the phase turning 28°).
fn near_crossings_refined(
    l: &dyn Fn(f64) -> Complex64,
    samples: &[(f64, Complex64)],
) -> Vec<(f64, Complex64)> {
    fn near(v: Complex64) -> bool {
        let n = v.norm();
        (n.ln().abs() < 0.1) || (v.re < 0.0 && v.im.abs() < 0.1 * n)
    }
    fn turns(v0: Complex64, v1: Complex64) -> bool {
        const TAN_5_DEG: f64 = 0.087_488_663_525_924;
        const DB05_POWER: f64 = 1.122_018_454_301_963_3; // 10^0.05
        let r = v1 * v0.conj();
        let q = v1.norm_sqr() / v0.norm_sqr();
        r.re <= 0.0
            || r.im.abs() > TAN_5_DEG * r.re
            || !(1.0 / DB05_POWER..=DB05_POWER).contains(&q)
    }
    fn push(
        l: &dyn Fn(f64) -> Complex64,
        out: &mut Vec<(f64, Complex64)>,
        (w0, v0): (f64, Complex64),
        (w1, v1): (f64, Complex64),
        depth: u32,
    ) {
        let wm = 0.5 * (w0 + w1);
        let finite = v0.norm_sqr().is_normal() && v1.norm_sqr().is_normal();
        if depth < 10 && finite && wm > w0 && wm < w1 && (near(v0) || near(v1)) && turns(v0, v1) {
            let vm = l(wm);
            push(l, out, (w0, v0), (wm, vm), depth + 1);
            push(l, out, (wm, vm), (w1, v1), depth + 1);
        } else {
            out.push((w1, v1));
        }
    }
    let mut out = Vec::with_capacity(samples.len());
    out.extend(samples.first().copied());
    for pair in samples.windows(2) {
        push(l, &mut out, pair[0], pair[1], 0);
    }
    out
}

/// Loop-at-a-time margins on the points `pts` (rad/s, up to Nyquist), `vals` the loop
/// there.
pub fn loop_at_a_time(l: &SampledLoop, pts: &[f64], vals: &[LoopPoint]) -> Margins {
    let (mut g, mut p) = (Vec::new(), Vec::new());
    let v: Vec<Complex64> = vals.iter().map(|x| x.loop_at_a_time).collect();
    crossings(&|w| l.loop_at_a_time_at(w), pts, &v, 1.0, &mut g, &mut p);
    dedup_crossings(&mut g, &mut p);
    summarize(g, p)
}

/// Simultaneous margins: the complex loop at +ω and at −ω (conj of the second eigen-loop),
/// on the points `pts` with `vals` the loop there.
pub fn simultaneous(l: &SampledLoop, pts: &[f64], vals: &[LoopPoint]) -> Margins {
    let (mut g, mut p) = (Vec::new(), Vec::new());
    let pos: Vec<Complex64> = vals.iter().map(|x| x.complex_pos).collect();
    let neg: Vec<Complex64> = vals.iter().map(|x| x.complex_neg_conj.conj()).collect();
    crossings(&|w| l.eigen_loops_at(w).0, pts, &pos, 1.0, &mut g, &mut p);
    crossings(
        &|w| l.eigen_loops_at(w).1.conj(),
        pts,
        &neg,
        -1.0,
        &mut g,
        &mut p,
    );
    dedup_crossings(&mut g, &mut p);
    summarize(g, p)
}
