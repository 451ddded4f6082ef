//! Gain and phase margins with every crossing, loop-at-a-time and simultaneous: brackets
//! from the adaptive grid plus seeds from the crossing polynomials, each refined by Brent's
//! method on the loop itself.

use super::grid::{grid, merge_sorted, sample, search_range_rad_s};
use crate::model::RateSensor;
use crate::util::poly::Poly;
use crate::util::roots::brent;
use num_complex::Complex64;
use std::f64::consts::TAU;

/// A gain crossover (|L| = 1) and the phase margin there.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct GainCrossing {
    /// Frequency, Hz (negative on the negative-frequency half of a complex loop).
    pub freq_hz: f64,
    /// wrap(arg L + 180°) in (-180, 180], degrees.
    pub phase_margin_deg: f64,
}

/// A phase crossover (arg L = ±180°) and the gain margin there.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PhaseCrossing {
    /// Frequency, Hz (negative on the negative-frequency half of a complex loop).
    pub freq_hz: f64,
    /// -20 log10 |L|, dB: positive means the gain may rise by this much, negative that it
    /// may fall by this much, before the crossing reaches -1.
    pub gain_margin_db: f64,
}

/// Classical margins with every crossing listed.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Margins {
    pub gain_crossings: Vec<GainCrossing>,
    pub phase_crossings: Vec<PhaseCrossing>,
    /// min over phase crossings of |gain_margin_db| (None: no phase crossover).
    pub gain_margin_db: Option<f64>,
    /// Frequency of the phase crossing that sets the gain margin, Hz.
    pub gain_margin_hz: Option<f64>,
    /// min over gain crossings of |phase_margin_deg| (None: no gain crossover).
    pub phase_margin_deg: Option<f64>,
    /// Frequency of the gain crossing that sets the phase margin, Hz.
    pub phase_margin_hz: Option<f64>,
}

/// Wrap an angle in degrees into (-180, 180].
fn wrap_deg(x: f64) -> f64 {
    let mut y = x % 360.0;
    if y <= -180.0 {
        y += 360.0;
    } else if y > 180.0 {
        y -= 360.0;
    }
    y
}

/// Crossings of one frequency half of a loop L(sign·jω), ω on the sampled grid.
pub(super) fn crossings_on(
    l: &dyn Fn(f64) -> Complex64,
    samples: &[(f64, Complex64)],
    sign: f64,
    gains: &mut Vec<GainCrossing>,
    phases: &mut Vec<PhaseCrossing>,
) {
    let logmag = |w: f64| l(w).norm().ln();
    // sin(arg L) = Im L / |L|: zero at arg L = 0 or 180°.
    let sin_arg = |w: f64| {
        let v = l(w);
        v.im / v.norm()
    };
    for pair in samples.windows(2) {
        let ((w0, v0), (w1, v1)) = (pair[0], pair[1]);
        let (n0, n1) = (v0.norm_sqr(), v1.norm_sqr());
        if !(n0.is_finite() && n1.is_finite()) {
            continue;
        }
        // A sign change of ln |L| (ln 1 = +0 counting as positive).
        if n0 == 1.0 || (n0 >= 1.0) != (n1 >= 1.0) {
            let w = brent(&logmag, w0, w1);
            let v = l(w);
            if (v.norm() - 1.0).abs() < 1e-6 {
                gains.push(GainCrossing {
                    freq_hz: sign * w / TAU,
                    phase_margin_deg: wrap_deg(v.arg().to_degrees() + 180.0),
                });
            }
        }
        // sin arg L has the sign of Im L.
        let (s0, s1) = (v0.im, v1.im);
        if (s0 == 0.0 || s0.signum() != s1.signum()) && (v0.re < 0.0 || v1.re < 0.0) {
            let w = brent(&sin_arg, w0, w1);
            let v = l(w);
            // A jump of the phase through a pole on the axis is no crossing.
            if v.re < 0.0 && (v.im / v.norm()).abs() < 1e-6 && v.norm().is_finite() {
                phases.push(PhaseCrossing {
                    freq_hz: sign * w / TAU,
                    gain_margin_db: -20.0 * v.norm().log10(),
                });
            }
        }
    }
}

pub(super) fn summarize(mut gains: Vec<GainCrossing>, mut phases: Vec<PhaseCrossing>) -> Margins {
    gains.sort_by(|a, b| a.freq_hz.total_cmp(&b.freq_hz));
    phases.sort_by(|a, b| a.freq_hz.total_cmp(&b.freq_hz));
    let pm = gains.iter().min_by(|a, b| {
        a.phase_margin_deg
            .abs()
            .total_cmp(&b.phase_margin_deg.abs())
    });
    let gm = phases
        .iter()
        .min_by(|a, b| a.gain_margin_db.abs().total_cmp(&b.gain_margin_db.abs()));
    Margins {
        gain_margin_db: gm.map(|c| c.gain_margin_db.abs()),
        gain_margin_hz: gm.map(|c| c.freq_hz),
        phase_margin_deg: pm.map(|c| c.phase_margin_deg.abs()),
        phase_margin_hz: pm.map(|c| c.freq_hz),
        gain_crossings: gains,
        phase_crossings: phases,
    }
}

/// A polynomial p(s) on the imaginary axis, p(jω) = re(ω) + j·im(ω), as two real
/// polynomials in ω.
pub(super) fn on_axis(p: &Poly) -> (Poly, Poly) {
    let c = p.ascending();
    let mut re = vec![0.0; c.len()];
    let mut im = vec![0.0; c.len()];
    for (k, &a) in c.iter().enumerate() {
        // j^k = 1, j, -1, -j
        match k % 4 {
            0 => re[k] = a,
            1 => im[k] = a,
            2 => re[k] = -a,
            _ => im[k] = -a,
        }
    }
    (Poly::from_ascending(&re), Poly::from_ascending(&im))
}

/// Seeds for the crossing brackets of L(jω) = (nr + j ni)/(dr + j di): the real roots ω of
/// |num|² - |den|² (gain crossings) and of Im(num · conj den) (phase crossings), with the
/// given sign of ω. A grazing crossing pair (|L| touching 1 over a fraction of a percent of
/// frequency, next to the nutation resonance) can slip between grid points; with the seeds
/// and their immediate neighbours in the grid, every crossing is bracketed, and each is
/// still found by Brent's method on L itself.
pub(super) fn crossing_seeds(num: (Poly, Poly), den: (Poly, Poly), sign: f64) -> Vec<f64> {
    bracket_points(&crossing_seed_roots(num, den), sign)
}

/// Each seed root on the half `sign` (as a positive frequency) and its near neighbours.
fn bracket_points(roots: &[f64], sign: f64) -> Vec<f64> {
    roots
        .iter()
        .filter_map(|&w| (sign * w > 0.0).then_some(sign * w))
        .flat_map(|w| [1.0 - 1e-7, 1.0 - 1e-9, 1.0, 1.0 + 1e-9, 1.0 + 1e-7].map(|f| w * f))
        .collect()
}

/// The real roots ω (either sign) of |num(jω)|² - |den(jω)|² and Im(num · conj den).
fn crossing_seed_roots(num: (Poly, Poly), den: (Poly, Poly)) -> Vec<f64> {
    let mut seeds = Vec::new();
    for p in crossing_polys(num, den) {
        if p.degree() == 0 {
            continue;
        }
        for r in roots_by_parity(&p) {
            if r.re != 0.0 && r.re.is_finite() && r.im.abs() <= 1e-3 * r.re.abs() {
                seeds.push(r.re);
            }
        }
    }
    seeds
}

/// All roots of p, from the polynomial in ω² where p is even or odd (its coefficients of
/// one parity exactly zero, as the loop-at-a-time crossing polynomials: |num(jω)|² -
/// |den(jω)|² is even, Im(num · conj den) odd): a root x of q(ω²) = p(ω) (or p(ω)/ω)
/// gives ω = ±√x. Half the degree, an eighth of the eigenvalue work.
fn roots_by_parity(p: &Poly) -> Vec<Complex64> {
    let c = p.ascending();
    let zero_at = |parity: usize| c.iter().skip(parity).step_by(2).all(|&a| a == 0.0);
    let parity = match c.len() {
        0..3 => return p.roots(),
        _ if zero_at(1) => 0,
        _ if zero_at(0) => 1,
        _ => return p.roots(),
    };
    let q: Vec<f64> = c.iter().skip(parity).step_by(2).copied().collect();
    let mut roots: Vec<Complex64> = vec![Complex64::new(0.0, 0.0); parity];
    for x in Poly::from_ascending(&q).roots() {
        let w = x.sqrt();
        roots.extend([w, -w]);
    }
    roots
}

/// The gain and phase crossing polynomials in ω, |num(jω)|² - |den(jω)|² and
/// Im(num · conj den).
fn crossing_polys(num: (Poly, Poly), den: (Poly, Poly)) -> [Poly; 2] {
    let (nr, ni) = num;
    let (dr, di) = den;
    let gain = nr
        .mul(&nr)
        .add(&ni.mul(&ni))
        .add(&dr.mul(&dr).scale(-1.0))
        .add(&di.mul(&di).scale(-1.0));
    let phase = ni.mul(&dr).add(&nr.mul(&di).scale(-1.0));
    [gain, phase]
}

/// Merge seeds inside (lo, hi) into a sorted grid (deduplicated).
pub(super) fn with_seeds(base: Vec<f64>, seeds: &[f64], lo: f64, hi: f64) -> Vec<f64> {
    let inside = seeds.iter().copied().filter(|&w| w > lo && w < hi);
    merge_sorted(&base, inside.collect())
}

/// Drop repeated crossings (the same root reached from two brackets).
pub(super) fn dedup_crossings(g: &mut Vec<GainCrossing>, p: &mut Vec<PhaseCrossing>) {
    g.sort_by(|a, b| a.freq_hz.total_cmp(&b.freq_hz));
    g.dedup_by(|a, b| (a.freq_hz - b.freq_hz).abs() <= 1e-12 * b.freq_hz.abs());
    p.sort_by(|a, b| a.freq_hz.total_cmp(&b.freq_hz));
    p.dedup_by(|a, b| (a.freq_hz - b.freq_hz).abs() <= 1e-12 * b.freq_hz.abs());
}

/// Loop-at-a-time margins: L_x = Q (Q + Hs)/(A²s⁴ + Hs(Q + Hs)) over ω > 0.
pub fn loop_at_a_time_margins(rs: &RateSensor) -> Margins {
    let (lo, hi) = search_range_rad_s(rs);
    let (num, den) = rs.loop_at_a_time_tf();
    // The seeds bracket every crossing; the adaptive sampling between them is the check
    // that no crossing is lost where the seeds are ill-conditioned.
    let seeds = crossing_seeds(on_axis(&num), on_axis(&den), 1.0);
    let l = |w: f64| rs.loop_at_a_time(Complex64::new(0.0, w));
    let samples = sample(&l, &with_seeds(grid(lo, hi, &[]), &seeds, lo, hi));
    let (mut g, mut p) = (Vec::new(), Vec::new());
    crossings_on(&l, &samples, 1.0, &mut g, &mut p);
    dedup_crossings(&mut g, &mut p);
    summarize(g, p)
}

/// Simultaneous margins from the complex loop L(s) = Q/(s(H + jAs)) over ω < 0 and ω > 0.
pub fn simultaneous_margins(rs: &RateSensor) -> Margins {
    let (lo, hi) = search_range_rad_s(rs);
    let nut = rs.gyro.h / rs.gyro.a;
    // The open loop has an undamped pole at s = jH/A; cluster the grid there too, and at
    // the controller's poles.
    let mut special = vec![Complex64::new(-1e-6 * nut, nut)];
    special.extend(
        rs.controller
            .zpk()
            .poles
            .into_iter()
            .filter(|p| p.norm() > 0.0),
    );
    let base = grid(lo, hi, &special);
    // On the axis, s D(s) (H + jAs) at s = jω is (jω D(jω)) · (H - Aω): a real factor.
    let (n, d) = rs.controller.num_den();
    let (sdr, sdi) = on_axis(&d.mul(&Poly::from_descending(&[1.0, 0.0])));
    let f = Poly::from_descending(&[-rs.gyro.a, rs.gyro.h]);
    let den = (sdr.mul(&f), sdi.mul(&f));
    let (mut g, mut p) = (Vec::new(), Vec::new());
    let roots = crossing_seed_roots(on_axis(&n), den);
    // Both halves: the complex loop is not conjugate-symmetric.
    for sign in [-1.0, 1.0] {
        let seeds = bracket_points(&roots, sign);
        let l = move |w: f64| rs.complex_loop(Complex64::new(0.0, sign * w));
        let samples = sample(&l, &with_seeds(base.clone(), &seeds, lo, hi));
        crossings_on(&l, &samples, sign, &mut g, &mut p);
    }
    dedup_crossings(&mut g, &mut p);
    summarize(g, p)
}
