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
    let samples = sample_on(l, pts, vals);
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
