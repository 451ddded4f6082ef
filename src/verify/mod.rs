//! The verifier: exact metrics of a closed rebalance loop.
//!
//! Stability comes from the roots of the closed-loop characteristic polynomial. Every
//! frequency-domain figure (crossings, bandwidth, peak, band maxima) is found by bracketing
//! on a frequency range chosen from the loop's own time constants, H/A and K/H, made denser
//! near every lightly damped pole and subdivided where the response turns quickly, and then
//! refined by root-finding (Brent) or golden-section search — never read off grid points.
//! This module shares no code with the synthesis: it only reads the model.

pub mod catalog;
pub mod checks;
pub mod robust;

use crate::model::{Compensator, RateSensor};
use crate::util::poly::Poly;
use num_complex::Complex64;
use std::f64::consts::PI;

const TWO_PI: f64 = 2.0 * PI;

/// One closed-loop pole.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Pole {
    pub re: f64,
    pub im: f64,
    /// |p| / 2π, Hz.
    pub freq_hz: f64,
    /// -Re p / |p|.
    pub damping: f64,
}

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

/// Step response of the main channel (input: a unit step of w_x).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct StepMetrics {
    /// (max y - y_final)/y_final, percent (0 if no overshoot).
    pub overshoot_pct: f64,
    /// Time of the maximum, s.
    pub peak_time_s: f64,
    /// Last time |y - y_final| > 2 % y_final, s (None if not settled within the horizon).
    pub settling_time_s: Option<f64>,
    /// Final value y(∞) = main(0).
    pub final_value: f64,
}

/// Frequency-domain figures of one pair of outputs (main, cross), either of the loop alone
/// or of the compensated outputs.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ChannelMetrics {
    /// Lowest frequency where |main| falls below 1/√2, Hz (None: not within the range).
    pub bandwidth_hz: Option<f64>,
    /// max |main| over all frequencies, dB (>= 0: |main(0)| = 1).
    pub peak_db: f64,
    /// Frequency of the peak, Hz (0 when the peak is the DC value).
    pub peak_hz: f64,
    /// (frequency Hz, |cross| in percent of the input rate), in the order asked.
    pub cross_error_pct: Vec<(f64, f64)>,
    /// Main-channel step response.
    pub step: StepMetrics,
}

/// Everything the verifier reports about one design.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Metrics {
    pub stable: bool,
    pub poles: Vec<Pole>,
    /// Loop-at-a-time margins (one channel broken, the other closed): what a bench measures.
    pub loop_at_a_time: Margins,
    /// Simultaneous margins: the same gain (phase) change in both channels, from the
    /// complex loop L over negative and positive frequencies.
    pub simultaneous: Margins,
    /// Outputs of the loop alone.
    pub loop_channels: ChannelMetrics,
    /// Outputs after the decoupling compensator (None without one).
    pub compensated: Option<ChannelMetrics>,
    /// Frequency range the analysis searched, Hz.
    pub freq_range_hz: [f64; 2],
}

impl Metrics {
    /// The outputs a user reads: compensated if there is a compensator, else the loop's.
    pub fn outputs(&self) -> &ChannelMetrics {
        self.compensated.as_ref().unwrap_or(&self.loop_channels)
    }
}

/// Closed-loop poles, sorted by frequency then imaginary part.
pub fn closed_loop_poles(rs: &RateSensor) -> Vec<Pole> {
    let mut poles: Vec<Pole> = rs
        .characteristic_poly()
        .roots()
        .into_iter()
        .map(|p| {
            let m = p.norm();
            Pole {
                re: p.re,
                im: p.im,
                freq_hz: m / TWO_PI,
                damping: if m > 0.0 { -p.re / m } else { 1.0 },
            }
        })
        .collect();
    poles.sort_by(|a, b| a.freq_hz.total_cmp(&b.freq_hz).then(a.im.total_cmp(&b.im)));
    poles
}

/// Frequency range for every search, rad/s: three decades beyond the loop's characteristic
/// frequencies 1/T1, 1/T2, H/A (nutation) and K/H (rate-loop crossover) on each side.
pub fn search_range_rad_s(rs: &RateSensor) -> (f64, f64) {
    let chars = [
        1.0 / rs.lp.t1,
        1.0 / rs.lp.t2,
        rs.gyro.h / rs.gyro.a,
        rs.lp.k / rs.gyro.h,
    ];
    let lo = chars.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = chars.iter().copied().fold(0.0, f64::max);
    (lo * 1e-3, hi * 1e3)
}

/// A frequency grid in rad/s: log-spaced (50 points a decade) plus dense clusters around
/// each given lightly damped root (|ζ| < 0.3), sorted, positive.
fn grid(lo: f64, hi: f64, roots: &[Complex64]) -> Vec<f64> {
    // Degenerate ranges (parameters spanning hundreds of decades) still get a finite grid.
    let (lo, hi) = if lo > 0.0 && hi > lo && lo.is_finite() && hi.is_finite() {
        (lo, hi)
    } else {
        (1e-3, 1e9)
    };
    let decades = (hi / lo).log10().min(60.0);
    let n = ((decades * 50.0).ceil() as usize).max(2) + 1;
    let mut w: Vec<f64> = (0..n)
        .map(|i| lo * 10f64.powf(decades * i as f64 / (n - 1) as f64))
        .collect();
    for r in roots {
        let wn = r.norm();
        if wn <= 0.0 || !wn.is_finite() {
            continue;
        }
        let zeta = (-r.re / wn).abs();
        let wd = r.im.abs();
        if zeta < 0.3 && wd > lo && wd < hi {
            let half = (zeta * wn).max(1e-9 * wn);
            for k in -40..=40 {
                let x = wd + half * k as f64 * 0.25;
                if x > lo && x < hi {
                    w.push(x);
                }
            }
        }
    }
    w.sort_by(f64::total_cmp);
    w.dedup();
    w
}

/// Brent's method for a root of f in [a, b], f(a), f(b) of opposite signs.
fn brent(f: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let (mut fa, mut fb) = (f(a), f(b));
    if fa == 0.0 {
        return a;
    }
    if fb == 0.0 {
        return b;
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 1e-300;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return b;
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol * m.signum() };
        fb = f(b);
    }
    b
}

/// Golden-section search for a maximum of f on [a, b].
fn golden_max(f: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64) -> (f64, f64) {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let mut x1 = b - g * (b - a);
    let mut x2 = a + g * (b - a);
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..200 {
        if (b - a).abs() <= 1e-13 * (a.abs() + b.abs()) {
            break;
        }
        if f1 < f2 {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = f(x2);
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = f(x1);
        }
    }
    if f1 > f2 {
        (x1, f1)
    } else {
        (x2, f2)
    }
}

/// Sample a complex frequency function on a grid, subdividing any interval over which its
/// phase turns by more than 30° or its magnitude changes by more than 3 dB (bounded depth):
/// narrow features between grid points are not skipped.
fn sample(f: &dyn Fn(f64) -> Complex64, base: &[f64]) -> Vec<(f64, Complex64)> {
    let mut out: Vec<(f64, Complex64)> = Vec::with_capacity(base.len() * 2);
    fn push_refined(
        f: &dyn Fn(f64) -> Complex64,
        out: &mut Vec<(f64, Complex64)>,
        (w0, v0): (f64, Complex64),
        (w1, v1): (f64, Complex64),
        depth: u32,
    ) {
        let turn = (v1 / v0).arg().abs();
        let dmag = (v1.norm() / v0.norm()).ln().abs() * (20.0 / std::f64::consts::LN_10);
        if depth < 12 && (turn > 30f64.to_radians() || dmag > 3.0 || !turn.is_finite()) {
            let wm = (w0 * w1).sqrt();
            let vm = f(wm);
            push_refined(f, out, (w0, v0), (wm, vm), depth + 1);
            push_refined(f, out, (wm, vm), (w1, v1), depth + 1);
        } else {
            out.push((w1, v1));
        }
    }
    let mut prev = (base[0], f(base[0]));
    out.push(prev);
    for &w in &base[1..] {
        let cur = (w, f(w));
        push_refined(f, &mut out, prev, cur, 0);
        prev = cur;
    }
    out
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
fn crossings_on(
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
        if !(v0.norm().is_finite() && v1.norm().is_finite()) {
            continue;
        }
        let (m0, m1) = (v0.norm().ln(), v1.norm().ln());
        if m0 == 0.0 || m0.signum() != m1.signum() {
            let w = brent(&logmag, w0, w1);
            let v = l(w);
            if (v.norm() - 1.0).abs() < 1e-6 {
                gains.push(GainCrossing {
                    freq_hz: sign * w / TWO_PI,
                    phase_margin_deg: wrap_deg(v.arg().to_degrees() + 180.0),
                });
            }
        }
        let (s0, s1) = (v0.im / v0.norm(), v1.im / v1.norm());
        if (s0 == 0.0 || s0.signum() != s1.signum()) && (v0.re < 0.0 || v1.re < 0.0) {
            let w = brent(&sin_arg, w0, w1);
            let v = l(w);
            // A jump of the phase through a pole on the axis is no crossing.
            if v.re < 0.0 && (v.im / v.norm()).abs() < 1e-6 && v.norm().is_finite() {
                phases.push(PhaseCrossing {
                    freq_hz: sign * w / TWO_PI,
                    gain_margin_db: -20.0 * v.norm().log10(),
                });
            }
        }
    }
}

fn summarize(mut gains: Vec<GainCrossing>, mut phases: Vec<PhaseCrossing>) -> Margins {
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
fn on_axis(p: &Poly) -> (Poly, Poly) {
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
fn crossing_seeds(num: (Poly, Poly), den: (Poly, Poly), sign: f64) -> Vec<f64> {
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
    let (nr, ni) = num;
    let (dr, di) = den;
    let gain = nr
        .mul(&nr)
        .add(&ni.mul(&ni))
        .add(&dr.mul(&dr).scale(-1.0))
        .add(&di.mul(&di).scale(-1.0));
    let phase = ni.mul(&dr).add(&nr.mul(&di).scale(-1.0));
    let mut seeds = Vec::new();
    for p in [gain, phase] {
        if p.degree() == 0 {
            continue;
        }
        for r in p.roots() {
            if r.re != 0.0 && r.re.is_finite() && r.im.abs() <= 1e-3 * r.re.abs() {
                seeds.push(r.re);
            }
        }
    }
    seeds
}

/// Merge seeds inside (lo, hi) into a sorted grid.
fn with_seeds(mut base: Vec<f64>, seeds: &[f64], lo: f64, hi: f64) -> Vec<f64> {
    base.extend(seeds.iter().copied().filter(|&w| w > lo && w < hi));
    base.sort_by(f64::total_cmp);
    base.dedup();
    base
}

/// Drop repeated crossings (the same root reached from two brackets).
fn dedup_crossings(g: &mut Vec<GainCrossing>, p: &mut Vec<PhaseCrossing>) {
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
    // The open loop has an undamped pole at s = jH/A; cluster the grid there too.
    let special = [
        Complex64::new(-1e-6 * nut, nut),
        Complex64::new(-1.0 / rs.lp.t2, 0.0),
    ];
    let base = grid(lo, hi, &special);
    // On the axis, s D(s) (H + jAs) at s = jω is (jω D(jω)) · (H - Aω): a real factor.
    let (n, d) = (rs.q_num(), rs.q_den());
    let (sdr, sdi) = on_axis(&d.mul(&Poly::from_descending(&[1.0, 0.0])));
    let f = Poly::from_descending(&[-rs.gyro.a, rs.gyro.h]);
    let den = (sdr.mul(&f), sdi.mul(&f));
    let (mut g, mut p) = (Vec::new(), Vec::new());
    let roots = crossing_seed_roots(on_axis(&n), den);
    for sign in [-1.0, 1.0] {
        let seeds = bracket_points(&roots, sign);
        let l = move |w: f64| rs.complex_loop(Complex64::new(0.0, sign * w));
        let samples = sample(&l, &with_seeds(base.clone(), &seeds, lo, hi));
        crossings_on(&l, &samples, sign, &mut g, &mut p);
    }
    dedup_crossings(&mut g, &mut p);
    summarize(g, p)
}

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
    outputs_at(rs, comp, TWO_PI * f_hz)
}

/// Worst (largest) |cross| over a band [lo, hi] Hz of the given outputs, percent, and where.
pub fn worst_cross_error_pct(
    rs: &RateSensor,
    comp: Option<&Compensator>,
    band_hz: [f64; 2],
) -> (f64, f64) {
    let lo = band_hz[0].max(1e-6 * band_hz[1].max(1e-9));
    let hi = band_hz[1];
    let f = |fhz: f64| outputs_at(rs, comp, TWO_PI * fhz).1.norm();
    band_max(&f, lo, hi, &closed_loop_roots_and_comp(rs, comp))
        .map(|(fhz, v)| (fhz, 100.0 * v))
        .unwrap_or((hi, 100.0 * f(hi)))
}

fn closed_loop_roots_and_comp(rs: &RateSensor, comp: Option<&Compensator>) -> Vec<Complex64> {
    let mut r = rs.characteristic_poly().roots();
    if let Some(c) = comp {
        r.extend(Poly::from_descending(&c.den).roots());
        r.extend(Poly::from_descending(&c.num).roots());
    }
    r
}

/// Global maximum of a real function of frequency (Hz) over [lo, hi]: dense grid with
/// clusters at lightly damped roots, each local maximum refined by golden section.
fn band_max(f: &dyn Fn(f64) -> f64, lo: f64, hi: f64, roots: &[Complex64]) -> Option<(f64, f64)> {
    if !(hi > lo) {
        return None;
    }
    let roots_hz: Vec<Complex64> = roots.iter().map(|r| r / TWO_PI).collect();
    let mut pts = grid(lo, hi, &roots_hz);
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
fn channel_metrics(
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
            bandwidth_hz = Some(brent(&g, prev.0, cur.0) / TWO_PI);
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
        .map(|&f| (f, 100.0 * outputs_at(rs, comp, TWO_PI * f).1.norm()))
        .collect();

    ChannelMetrics {
        bandwidth_hz,
        peak_db: 20.0 * peak.log10(),
        peak_hz: peak_w / TWO_PI,
        cross_error_pct,
        step: step_metrics(rs, comp, cl_roots),
    }
}

/// Step response of the main output by partial fractions over the closed-loop poles (and
/// the compensator's), checked against y(0) = 0; a near-repeated pole that spoils the
/// residues falls back to exact-discretization simulation (`simulate_step`).
fn step_metrics(
    rs: &RateSensor,
    comp: Option<&Compensator>,
    cl_roots: &[Complex64],
) -> StepMetrics {
    let (num, den, roots) = main_output_tf(rs, comp, cl_roots);
    let dden = den.derivative();
    // y(t) = y_final + Σ r_i e^{p_i t},  r_i = num(p_i) / (p_i den'(p_i)).
    let final_value = num.ascending()[0] / den.ascending()[0];
    let residues: Vec<Complex64> = roots
        .iter()
        .map(|&p| num.eval(p) / (p * dden.eval(p)))
        .collect();
    let y0 = final_value + residues.iter().sum::<Complex64>().re;
    let sigma_min = roots.iter().map(|p| -p.re).fold(f64::INFINITY, f64::min);
    if !(sigma_min > 0.0) || !final_value.is_finite() {
        return StepMetrics {
            overshoot_pct: f64::INFINITY,
            peak_time_s: f64::NAN,
            settling_time_s: None,
            final_value,
        };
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
fn step_from_modes(final_value: f64, poles: &[Complex64], residues: &[Complex64]) -> StepMetrics {
    let y = |t: f64| -> f64 {
        final_value
            + poles
                .iter()
                .zip(residues)
                .map(|(p, r)| (r * (p * t).exp()).re)
                .sum::<f64>()
    };
    let sigma_min = poles.iter().map(|p| -p.re).fold(f64::INFINITY, f64::min);
    let t_end = 10.0 / sigma_min;
    let floor = 1e-7 * final_value.abs().max(1e-300);
    // Time each mode stays visible, and the step it needs (20 samples a period or a time
    // constant, whichever is shorter).
    let modes: Vec<(f64, f64)> = poles
        .iter()
        .zip(residues)
        .map(|(p, r)| {
            let visible = if r.norm() > floor {
                (r.norm() / floor).ln() / (-p.re)
            } else {
                0.0
            };
            (visible, 1.0 / (20.0 * p.norm() / TWO_PI).max(1e-300))
        })
        .collect();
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
    // Samples by the recurrence z_i(t + dt) = z_i(t) e^{p_i dt} (one complex product a mode
    // and step; e^{p_i dt} recomputed only where the step changes); y(t) itself, exact, is
    // what the refinements below evaluate.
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
    let overshoot_pct = ((yp - final_value) / final_value * 100.0).max(0.0);
    let band = 0.02 * final_value.abs();
    let dev = |t: f64| (y(t) - final_value).abs();
    let last_out = (0..=n).rev().find(|&i| (ys[i] - final_value).abs() > band);
    // A short, shallow exit from the band can fall between samples: refine every later
    // local maximum of the deviation that comes near the band.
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
                let g = |t: f64| dev(t) - band;
                let exit = if tm < ts[i] && g(ts[i]) > 0.0 {
                    ts[i]
                } else {
                    tm
                };
                return StepMetrics {
                    overshoot_pct,
                    peak_time_s: tp,
                    settling_time_s: Some(brent(&g, exit, ts[i + 1])),
                    final_value,
                };
            }
        }
    }
    let settling_time_s = match last_out {
        None => Some(0.0),
        Some(i) if i == n => None,
        Some(i) => {
            let g = |t: f64| dev(t) - band;
            Some(brent(&g, ts[i], ts[i + 1]))
        }
    };
    StepMetrics {
        overshoot_pct,
        peak_time_s: tp,
        settling_time_s,
        final_value,
    }
}

/// Overshoot and settling of uniformly sampled data (the simulation), linear interpolation
/// between samples.
fn step_from_uniform_samples(dt: f64, ys: &[f64], final_value: f64) -> StepMetrics {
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
    let band = 0.02 * final_value.abs();
    let settling_time_s = match (0..=n).rev().find(|&i| (ys[i] - final_value).abs() > band) {
        None => Some(0.0),
        Some(i) if i == n => None,
        Some(i) => {
            let (e0, e1) = (
                (ys[i] - final_value).abs() - band,
                (ys[i + 1] - final_value).abs() - band,
            );
            Some((i as f64 + e0 / (e0 - e1)) * dt)
        }
    };
    StepMetrics {
        overshoot_pct: ((yp - final_value) / final_value * 100.0).max(0.0),
        peak_time_s: tp,
        settling_time_s,
        final_value,
    }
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

/// Step response by direct simulation of eq. (1) in state space (states: absolute rotor
/// rates p = α' + w_x, q = β' + w_y, angles α, β, and per channel the integrator and two
/// lags of Q), discretized exactly with the matrix exponential (nalgebra). A second,
/// independent method for the step response; used where partial fractions are unreliable.
pub fn simulate_step(rs: &RateSensor, comp: Option<&Compensator>) -> StepMetrics {
    let (t, y) = simulate_step_samples(rs, comp, None);
    step_from_uniform_samples(t[1] - t[0], &y, 1.0)
}

/// Samples (t, y) of the main-output step response by exact-discretization simulation.
/// `horizon_s` defaults to 10 time constants of the slowest closed-loop pole.
pub fn simulate_step_samples(
    rs: &RateSensor,
    comp: Option<&Compensator>,
    horizon_s: Option<f64>,
) -> (Vec<f64>, Vec<f64>) {
    use nalgebra::DMatrix;
    let (a, h) = (rs.gyro.a, rs.gyro.h);
    let (k, t1, t2) = (rs.lp.k, rs.lp.t1, rs.lp.t2);
    // Controller realization of Q = K (T1 s + 1)/(T1 s) · 1/(T2 s + 1)^2 per channel:
    // i' = e; v = K e + (K/T1) i; T2 l' = v - l; T2 u' = l - u.
    // State order: 0 p, 1 q, 2 α, 3 β, 4 iα, 5 lα, 6 uα, 7 iβ, 8 lβ, 9 uβ, then the
    // compensator's states (controllable form, driven by the loop's outputs).
    let cdeg = comp
        .map(|c| Poly::from_descending(&c.den).degree())
        .unwrap_or(0);
    let n = 10 + 2 * cdeg;
    let mut f = DMatrix::<f64>::zeros(n + 1, n + 1); // last column: input w_x (constant 1)
                                                     // A p' = -H q - uβ;  A q' = H p + uα
    f[(0, 1)] = -h / a;
    f[(0, 9)] = -1.0 / a;
    f[(1, 0)] = h / a;
    f[(1, 6)] = 1.0 / a;
    // α' = p - w_x; β' = q - w_y (w_y = 0)
    f[(2, 0)] = 1.0;
    f[(2, n)] = -1.0;
    f[(3, 1)] = 1.0;
    for (e, base) in [(2usize, 4usize), (3, 7)] {
        f[(base, e)] = 1.0;
        // l' = (K e + K/T1 i - l)/T2
        f[(base + 1, e)] = k / t2;
        f[(base + 1, base)] = k / (t1 * t2);
        f[(base + 1, base + 1)] = -1.0 / t2;
        f[(base + 2, base + 1)] = 1.0 / t2;
        f[(base + 2, base + 2)] = -1.0 / t2;
    }
    // Outputs: main x = -uα/H, cross y = -uβ/H.
    let out_main = |x: &nalgebra::DVector<f64>| -x[6] / h;
    let out_cross = |x: &nalgebra::DVector<f64>| -x[9] / h;
    // Compensator C = num/den in controllable canonical form, one copy on y (for x_c).
    let mut c_out: Option<(Vec<f64>, f64)> = None;
    if let Some(c) = comp {
        let den = Poly::from_descending(&c.den);
        let num = Poly::from_descending(&c.num);
        let d = den.ascending();
        let lead = d[cdeg];
        let nasc: Vec<f64> = (0..=cdeg)
            .map(|i| num.ascending().get(i).copied().unwrap_or(0.0) / lead)
            .collect();
        let dn: Vec<f64> = d.iter().map(|x| x / lead).collect();
        if cdeg > 0 {
            let s0 = 10;
            for i in 0..cdeg - 1 {
                f[(s0 + i, s0 + i + 1)] = 1.0;
            }
            for i in 0..cdeg {
                f[(s0 + cdeg - 1, s0 + i)] = -dn[i];
            }
            // input: cross output y = -uβ/H into the last state
            f[(s0 + cdeg - 1, 9)] = -1.0 / h;
        }
        // y_C = Σ (b_i - b_n a_i) x_i + b_n u
        let cvec: Vec<f64> = (0..cdeg).map(|i| nasc[i] - nasc[cdeg] * dn[i]).collect();
        c_out = Some((cvec, nasc[cdeg]));
    }
    let poles = closed_loop_poles(rs);
    let sigma_min = poles.iter().map(|p| -p.re).fold(f64::INFINITY, f64::min);
    let w_max = poles.iter().map(|p| p.freq_hz * TWO_PI).fold(0.0, f64::max);
    // 40 samples a period of the fastest pole; when ten time constants of the slowest pole
    // would need more than 2·10⁶ steps (a nearly undamped mode), the horizon is cut
    // rather than the step widened, and the step metrics say "not settled".
    let t_end = horizon_s.unwrap_or(10.0 / sigma_min.max(1e-9));
    let dt_max = TWO_PI / (40.0 * w_max.max(1e-300));
    let steps = ((t_end / dt_max).ceil() as usize).clamp(2000, 2_000_000);
    let dt = (t_end / steps as f64).min(dt_max);
    let phi = (&f * dt).exp();
    let mut x = nalgebra::DVector::<f64>::zeros(n + 1);
    x[n] = 1.0;
    let mut t = Vec::with_capacity(steps + 1);
    let mut y = Vec::with_capacity(steps + 1);
    for i in 0..=steps {
        let mut v = out_main(&x);
        if let Some((cv, d)) = &c_out {
            let mut cy = d * out_cross(&x);
            for (j, cj) in cv.iter().enumerate() {
                cy += cj * x[10 + j];
            }
            v += cy;
        }
        t.push(i as f64 * dt);
        y.push(v);
        x = &phi * &x;
    }
    (t, y)
}

/// Full verification of one design.
pub fn verify(rs: &RateSensor, comp: Option<&Compensator>, cross_at_hz: &[f64]) -> Metrics {
    let poles = closed_loop_poles(rs);
    let stable = poles.iter().all(|p| p.re < 0.0);
    let cl_roots: Vec<Complex64> = poles.iter().map(|p| Complex64::new(p.re, p.im)).collect();
    let loop_channels = channel_metrics(rs, None, cross_at_hz, &cl_roots);
    let compensated = comp.map(|c| channel_metrics(rs, Some(c), cross_at_hz, &cl_roots));
    let (lo, hi) = search_range_rad_s(rs);
    Metrics {
        stable,
        poles,
        loop_at_a_time: loop_at_a_time_margins(rs),
        simultaneous: simultaneous_margins(rs),
        loop_channels,
        compensated,
        freq_range_hz: [lo / TWO_PI, hi / TWO_PI],
    }
}
