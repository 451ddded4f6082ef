//! The optimizer's frequency sweep of one plant on its grid (not the verifier's).
//!
//! At fixed T2, Q(jω) = kf (kp + ki/(jω))/(1 + jT2ω)² is affine in (kp, ki): the evaluator
//! keeps c(ω) = 1/(1 + jT2ω)² and c(ω)/(jω) per grid point for the current T2, so one
//! point costs Q = kf kp c + kf ki c/(jω) and, from that one Q value, every loop form:
//!
//! * loop-at-a-time L_x = Q (Q + jHω)/(A²ω⁴ + jHω (Q + jHω)) (margins by secant crossings),
//! * the main channel |main|² = |Q|² |jm + HQ|²/(H² |Δ0|²), m = H²ω − A²ω³,
//!   Δ0 = A²ω⁴ + (Q + jHω)² (bandwidth and peak),
//! * the complex loop at ±ω (only when a spec asks for a figure of it):
//!   L_c(jω) = −jQ/(ω(H − Aω)) and L_c(−jω) = j conj(Q)/(ω(H + Aω)), a complex numerator
//!   over a real denominator: its phase crossings are zeros of Im of the numerator (±Re Q),
//!   free of the open-loop pole at +jH/A, and the peaks of |S|, |T| and |(S − T)/2| need
//!   one real division each.
//!
//! Signs of |L|² − 1, Im L and Re L are read from numerators and denominators, and the
//! maxima of ratios compared by cross-multiplication: no division or logarithm per point
//! (the division's latency was a third of the sweep); the exact loop is evaluated only at
//! a bracketed crossing.

use num_complex::Complex64;

/// Plant-only factors at one grid frequency ω.
#[derive(Debug, Clone, Copy)]
pub(super) struct PlantPoint {
    /// ω, rad/s.
    pub(super) w: f64,
    /// ln ω.
    pub(super) lw: f64,
    /// H ω.
    pub(super) hw: f64,
    /// A² ω⁴.
    pub(super) p: f64,
    /// H² ω − A² ω³.
    pub(super) m: f64,
    /// ω (H − A ω): the complex loop's denominator at +ω.
    pub(super) d_pos: f64,
    /// ω (H + A ω): at −ω.
    pub(super) d_neg: f64,
    /// The point is one of the nutation cluster (needed on the +ω side only).
    pub(super) cluster: bool,
}

impl PlantPoint {
    pub(super) fn new(a: f64, h: f64, w: f64, cluster: bool) -> Self {
        Self {
            w,
            lw: w.ln(),
            hw: h * w,
            p: a * a * w * w * w * w,
            m: h * h * w - a * a * w * w * w,
            d_pos: w * (h - a * w),
            d_neg: w * (h + a * w),
            cluster,
        }
    }
}

/// The T2-dependent factors at ω: c = 1/(1 + jT2ω)² and c/(jω).
pub(super) fn lag_factors(t2: f64, w: f64) -> [Complex64; 2] {
    let lag = Complex64::new(1.0, t2 * w);
    let c = (lag * lag).inv();
    [c, Complex64::new(c.im / w, -c.re / w)]
}

/// Q(jω) exactly (away from the grid): kf (kp + ki/(jω))/(1 + jT2ω)².
pub(super) fn q_at(kpk: f64, kik: f64, t2: f64, w: f64) -> Complex64 {
    let [c, d] = lag_factors(t2, w);
    kpk * c + kik * d
}

/// The loop gains of one evaluation: kf·kp, kf·ki and T2.
#[derive(Debug, Clone, Copy)]
pub(super) struct Gains {
    pub(super) kpk: f64,
    pub(super) kik: f64,
    pub(super) t2: f64,
}

/// Which figures the spec asks for beyond the loop-at-a-time ones.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Needs {
    /// Simultaneous margins, disk margin, σ peaks: the complex loop at ±ω.
    pub(super) complex: bool,
    /// Simultaneous margins: the complex loop's crossings too (not only its peaks).
    pub(super) simultaneous: bool,
    /// Damping, decay or overshoot: the roots of the characteristic polynomial.
    pub(super) roots: bool,
    /// Step overshoot.
    pub(super) overshoot: bool,
}

/// Figures of one plant's sweep (margins in dB/deg, peaks as squared magnitudes).
#[derive(Debug, Clone, Copy)]
pub(super) struct Sweep {
    pub(super) gm_db: f64,
    pub(super) pm_deg: f64,
    /// rad/s (NaN: |main| never fell below −3 dB on the grid).
    pub(super) bw_rad_s: f64,
    pub(super) peak_sq: f64,
    pub(super) sim_gm_db: f64,
    pub(super) sim_pm_deg: f64,
    pub(super) s_peak_sq: f64,
    pub(super) t_peak_sq: f64,
    /// max |(1 − L)/(2(1 + L))|² over ±ω.
    pub(super) disk_peak_sq: f64,
}

/// Phase margin at a gain crossing where the loop is v: |wrap(arg v + 180°)|.
fn pm_of(v: Complex64) -> f64 {
    let ph = (v.arg().to_degrees() + 180.0).rem_euclid(360.0);
    ph.min(360.0 - ph)
}

/// The loop-at-a-time loop from Q at ω (plant a, h).
fn lx_of(a: f64, h: f64, q: Complex64, w: f64) -> Complex64 {
    let hs = Complex64::new(0.0, h * w);
    let qh = q + hs;
    q * qh / (a * a * w * w * w * w + hs * qh)
}

/// The complex loop at sign·ω from Q(jω).
fn lc_of(a: f64, h: f64, q: Complex64, w: f64, positive: bool) -> Complex64 {
    if positive {
        Complex64::new(q.im, -q.re) / (w * (h - a * w))
    } else {
        Complex64::new(q.im, q.re) / (w * (h + a * w))
    }
}

/// Running state of one half of the complex loop: previous point and figures so far.
#[derive(Debug, Clone, Copy)]
struct Half {
    positive: bool,
    /// Look for the crossings (simultaneous margins asked for); else `gm`, `pm` stay ∞.
    margins: bool,
    /// (ln ω, numerator, real denominator, |n|² − d²) of the previous point.
    prev: Option<(f64, Complex64, f64, f64)>,
    gm: f64,
    pm: f64,
    /// Maxima of |S|², |T|², |(S − T)/2|².
    s_sq: RatioMax,
    t_sq: RatioMax,
    k_sq: RatioMax,
}

impl Half {
    fn new(positive: bool, margins: bool) -> Self {
        Self {
            positive,
            margins,
            prev: None,
            gm: f64::INFINITY,
            pm: f64::INFINITY,
            s_sq: RatioMax::new(0.0, 1.0),
            t_sq: RatioMax::new(0.0, 1.0),
            k_sq: RatioMax::new(0.0, 1.0),
        }
    }

    /// The previous point of a run that starts after it ([`sweep_run`]): only kept.
    fn seed(&mut self, lw: f64, n: Complex64, d: f64, nn: f64) {
        if self.margins {
            self.prev = Some((lw, n, d, nn - d * d));
        }
    }

    /// One grid point: L = n/d, n = (Im Q, ∓Re Q); `nn` = |n|² = |Q|² and `im_sq` =
    /// (Im n)² = (Re Q)², shared by the two halves (the same roundings as from n).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn point(
        &mut self,
        pl: (f64, f64),
        g: &Gains,
        lw: f64,
        n: Complex64,
        d: f64,
        nn: f64,
        im_sq: f64,
    ) {
        let (a, h) = pl;
        let dd = d * d;
        let (sp, sm) = (d + n.re, d - n.re);
        let sum = sp * sp + im_sq;
        let diff = sm * sm + im_sq;
        self.s_sq.push(dd, sum);
        self.t_sq.push(nn, sum);
        self.k_sq.push(0.25 * diff, sum);
        if !self.margins {
            return;
        }
        let gain = nn - dd;
        if let Some((lw0, n0, d0, gain0)) = self.prev {
            if sign_change(gain0, gain) {
                let (a0, a1) = ((n0.norm_sqr() / (d0 * d0)).ln(), (nn / dd).ln());
                let x = lw0 + (lw - lw0) * a0 / (a0 - a1);
                let w = x.exp();
                let v = lc_of(a, h, q_at(g.kpk, g.kik, g.t2, w), w, self.positive);
                self.pm = self.pm.min(pm_of(v));
            }
            // Im L = Im n / d, Re L = Re n / d (d real, nonzero off the pole).
            if sign_change(n0.im, n.im) && (n0.re * d0 < 0.0 || n.re * d < 0.0) {
                let x = lw0 + (lw - lw0) * n0.im / (n0.im - n.im);
                let w = x.exp();
                let v = lc_of(a, h, q_at(g.kpk, g.kik, g.t2, w), w, self.positive);
                if v.re < 0.0 {
                    self.gm = self.gm.min((10.0 * v.norm_sqr().log10()).abs());
                }
            }
        }
        self.prev = Some((lw, n, d, gain));
    }
}

/// What the loop-at-a-time sweep keeps of a grid point for the next one.
#[derive(Debug, Clone, Copy)]
struct Point {
    lw: f64,
    /// Numerator and denominator of L_x.
    num: Complex64,
    den: Complex64,
    /// |num|² − |den|²: the sign of ln |L_x|.
    gain: f64,
    /// Im (num · conj(den)): the sign of Im L_x (that of Re L_x is read at a sign change
    /// of this only).
    nd_im: f64,
    /// |main|² = m_num / m_den.
    m_num: f64,
    m_den: f64,
}

/// Re (num · conj(den)), as `Complex64` multiplication rounds it: the sign of Re L_x.
fn nd_re(num: Complex64, den: Complex64) -> f64 {
    num.re * den.re + num.im * den.im
}

/// `a.signum() != b.signum()` by the sign bits (signum keeps the sign of a zero; a NaN
/// is always a change), without signum's selects.
#[inline]
fn sign_change(a: f64, b: f64) -> bool {
    (a.to_bits() ^ b.to_bits()) >> 63 != 0 || a.is_nan() || b.is_nan()
}

/// A running maximum of ratios a/b (b > 0) kept as the pair: no division per point.
#[derive(Debug, Clone, Copy)]
struct RatioMax {
    a: f64,
    b: f64,
}

impl RatioMax {
    fn new(a: f64, b: f64) -> Self {
        Self { a, b }
    }

    /// Take a/b if it is larger (NaN never is).
    fn push(&mut self, a: f64, b: f64) {
        if a * self.b > self.a * b {
            *self = Self { a, b };
        }
    }

    fn value(&self) -> f64 {
        self.a / self.b
    }

    /// The running maximum after `self` then a run whose own maximum (from the same
    /// start) is `next`: `next` if larger, as `push` takes it. None when the two are
    /// within [`NEAR_TIE`] and not the same pair: a pass through both runs might then
    /// have kept another point of the tie.
    fn then(self, next: RatioMax) -> Option<RatioMax> {
        if self.a.to_bits() == next.a.to_bits() && self.b.to_bits() == next.b.to_bits() {
            return Some(self);
        }
        let (x, y) = (next.a * self.b, self.a * next.b);
        let tie = (x - y).abs() <= NEAR_TIE * x.abs().max(y.abs());
        (x.is_finite() && y.is_finite() && !tie).then_some(if x > y { next } else { self })
    }
}

/// Smallest grid whose sweep is split in two halves run on two threads.
const SPLIT_MIN_POINTS: usize = 256;

/// Half-maxima this close (relative) are redone in one pass: see [`Part::joined`].
const NEAR_TIE: f64 = 1e-12;

/// The sweep of one plant (A = a, H = h) over its points, with the lag factors of the
/// current T2: on a large grid and inside rayon's pool, its two halves on two threads
/// ([`Part::joined`]: the same bits as one pass), else in one pass.
pub(super) fn sweep(
    pl: (f64, f64),
    pts: &[PlantPoint],
    lag: &[[Complex64; 2]],
    g: &Gains,
    needs: Needs,
) -> Sweep {
    if pts.len() >= SPLIT_MIN_POINTS && rayon::current_thread_index().is_some() {
        // the second half starts after a point outside the nutation cluster, which it
        // reads first (as both halves of the complex loop's previous point)
        let m = (1..pts.len() / 2).rev().find(|&i| !pts[i - 1].cluster);
        if let Some(m) = m {
            let (lo, hi) = rayon::join(
                || sweep_run(pl, &pts[..m], &lag[..m], g, needs, false),
                || sweep_run(pl, &pts[m - 1..], &lag[m - 1..], g, needs, true),
            );
            if let Some(p) = lo.joined(&hi) {
                return p.sweep();
            }
        }
    }
    sweep_run(pl, pts, lag, g, needs, false).sweep()
}

/// The running figures of a sweep over a run of points.
#[derive(Debug, Clone, Copy)]
struct Part {
    gm: f64,
    pm: f64,
    bw: f64,
    peak: RatioMax,
    pos: Half,
    neg: Half,
}

impl Part {
    /// The figures of two consecutive runs, the second seeded with the first's last point:
    /// minima and the first bandwidth crossing as one pass finds them; a maximum the
    /// second run's unless it is not larger, as one pass takes it. Why a maximum joins
    /// exactly: one pass enters the second run holding the first's maximum m1 and takes
    /// a point only when larger than what it holds; the second run alone ends at m2. The
    /// two end apart only if a comparison on the way goes against the exact order of the
    /// ratios, which takes two ratios within a few roundings (about 1e-16 relative) of
    /// each other, one of them m1, and m2 then within such a chain of near ties of m1
    /// (a chain of a thousand grid points spans under 1e-12). So where the two maxima are
    /// within [`NEAR_TIE`] of each other: None, one pass decides.
    fn joined(&self, next: &Part) -> Option<Part> {
        let half = |a: &Half, b: &Half| {
            Some(Half {
                gm: a.gm.min(b.gm),
                pm: a.pm.min(b.pm),
                s_sq: a.s_sq.then(b.s_sq)?,
                t_sq: a.t_sq.then(b.t_sq)?,
                k_sq: a.k_sq.then(b.k_sq)?,
                ..*b
            })
        };
        Some(Part {
            gm: self.gm.min(next.gm),
            pm: self.pm.min(next.pm),
            bw: if self.bw.is_nan() { next.bw } else { self.bw },
            peak: self.peak.then(next.peak)?,
            pos: half(&self.pos, &next.pos)?,
            neg: half(&self.neg, &next.neg)?,
        })
    }

    fn sweep(&self) -> Sweep {
        let (pos, neg) = (&self.pos, &self.neg);
        Sweep {
            gm_db: self.gm,
            pm_deg: self.pm,
            bw_rad_s: self.bw,
            peak_sq: self.peak.value(),
            sim_gm_db: pos.gm.min(neg.gm),
            sim_pm_deg: pos.pm.min(neg.pm),
            s_peak_sq: pos.s_sq.value().max(neg.s_sq.value()),
            t_peak_sq: pos.t_sq.value().max(neg.t_sq.value()),
            disk_peak_sq: pos.k_sq.value().max(neg.k_sq.value()),
        }
    }
}

/// Q at one grid point and what the loop-at-a-time sweep keeps of it.
#[inline(always)]
fn point_of(pt: PlantPoint, lag: [Complex64; 2], g: &Gains, h: f64, hh: f64) -> (Complex64, Point) {
    let [c, d] = lag;
    let q = g.kpk * c + g.kik * d;
    let qh = Complex64::new(q.re, q.im + pt.hw);
    let num = q * qh;
    let den = Complex64::new(pt.p - pt.hw * qh.im, pt.hw * qh.re);
    let delta = Complex64::new(pt.p, 0.0) + qh * qh;
    let inner = Complex64::new(h * q.re, h * q.im + pt.m);
    // |main|² = m_num / m_den; no division per point (maxima by cross-multiplication)
    let m_num = q.norm_sqr() * inner.norm_sqr() * hh;
    let cur = Point {
        lw: pt.lw,
        num,
        den,
        gain: num.norm_sqr() - den.norm_sqr(),
        // sign of Im L: that of Im (num · conj(den)), as in `Complex64` multiplication
        nd_im: num.im * den.re - num.re * den.im,
        m_num,
        m_den: delta.norm_sqr(),
    };
    (q, cur)
}

/// One pass over `pts`; with `seeded`, the first point is only the previous point of the
/// second (its crossings with the point before and its maxima belong to the run before).
fn sweep_run(
    pl: (f64, f64),
    pts: &[PlantPoint],
    lag: &[[Complex64; 2]],
    g: &Gains,
    needs: Needs,
    seeded: bool,
) -> Part {
    let complex = needs.complex;
    let (a, h) = pl;
    let (mut gm, mut pm) = (f64::INFINITY, f64::INFINITY);
    let mut bw = f64::NAN;
    let mut peak = RatioMax::new(1.0, 1.0);
    let thr_sq = 0.5;
    let (mut pos, mut neg) = (
        Half::new(true, needs.simultaneous),
        Half::new(false, needs.simultaneous),
    );
    let mut prev: Option<Point> = None;
    let hh = 1.0 / (h * h);
    let first = usize::from(seeded && !pts.is_empty());
    if first == 1 {
        let (q, cur) = point_of(pts[0], lag[0], g, h, hh);
        if complex {
            let nn = q.norm_sqr();
            pos.seed(cur.lw, Complex64::new(q.im, -q.re), pts[0].d_pos, nn);
            neg.seed(cur.lw, Complex64::new(q.im, q.re), pts[0].d_neg, nn);
        }
        prev = Some(cur);
    }
    for (pt, &lag) in pts[first..].iter().zip(&lag[first..]) {
        let (q, cur) = point_of(*pt, lag, g, h, hh);
        let (num, den, m_num, m_den) = (cur.num, cur.den, cur.m_num, cur.m_den);
        peak.push(m_num, m_den);
        if let Some(p0) = prev {
            let lw = cur.lw;
            let lw0 = p0.lw;
            if sign_change(p0.gain, cur.gain) {
                // secant in ln ω on ln |L|², then the exact value there
                let a0 = (p0.num.norm_sqr() / p0.den.norm_sqr()).ln();
                let a1 = (num.norm_sqr() / den.norm_sqr()).ln();
                let x = lw0 + (lw - lw0) * a0 / (a0 - a1);
                let w = x.exp();
                pm = pm.min(pm_of(lx_of(a, h, q_at(g.kpk, g.kik, g.t2, w), w)));
            }
            if sign_change(p0.nd_im, cur.nd_im)
                && (nd_re(p0.num, p0.den) < 0.0 || nd_re(num, den) < 0.0)
            {
                let (l0, l1) = (p0.num / p0.den, num / den);
                let x = lw0 + (lw - lw0) * l0.im / (l0.im - l1.im);
                let w = x.exp();
                let v = lx_of(a, h, q_at(g.kpk, g.kik, g.t2, w), w);
                if v.re < 0.0 {
                    gm = gm.min((10.0 * v.norm_sqr().log10()).abs());
                }
            }
            if bw.is_nan() && p0.m_num >= thr_sq * p0.m_den && m_num < thr_sq * m_den {
                // secant on |main| (not its square), as the verifier's -3 dB level
                let (r0, r1) = ((p0.m_num / p0.m_den).sqrt(), (m_num / m_den).sqrt());
                let thr = thr_sq.sqrt();
                bw = (lw0 + (lw - lw0) * (r0 - thr) / (r0 - r1)).exp();
            }
        }
        let lw = cur.lw;
        prev = Some(cur);
        if complex {
            // |n|² = Im Q² + Re Q², the same sum as |Q|² (addition commutes exactly)
            let (nn, im_sq) = (q.norm_sqr(), q.re * q.re);
            pos.point(pl, g, lw, Complex64::new(q.im, -q.re), pt.d_pos, nn, im_sq);
            if !pt.cluster {
                neg.point(pl, g, lw, Complex64::new(q.im, q.re), pt.d_neg, nn, im_sq);
            }
        }
    }
    Part {
        gm,
        pm,
        bw,
        peak,
        pos,
        neg,
    }
}

/// |cross(jω)| = |Q|² A ω/(H |Δ0|) at one point.
pub(super) fn cross_abs(pl: (f64, f64), pt: &PlantPoint, lag: &[Complex64; 2], g: &Gains) -> f64 {
    let (a, h) = pl;
    let q = g.kpk * lag[0] + g.kik * lag[1];
    let qh = Complex64::new(q.re, q.im + pt.hw);
    let delta = Complex64::new(pt.p, 0.0) + qh * qh;
    q.norm_sqr() * a * pt.w / (h * delta.norm())
}

/// Characteristic polynomial divided by T1², ascending: A² s⁴ D² + (H s D + N)², with
/// D = s (T2 s + 1)², N = kf (kp s + ki). Degree 10, no allocation.
pub(super) fn char_poly(pl: (f64, f64), g: &Gains) -> [f64; 11] {
    let (a, h) = pl;
    let t2 = g.t2;
    let d = [0.0, 1.0, 2.0 * t2, t2 * t2];
    let e = [g.kik, g.kpk, h, 2.0 * h * t2, h * t2 * t2];
    let mut c = [0.0; 11];
    for i in 0..4 {
        for j in 0..4 {
            c[i + j + 4] += a * a * d[i] * d[j];
        }
    }
    for i in 0..5 {
        for j in 0..5 {
            c[i + j] += e[i] * e[j];
        }
    }
    c
}

/// Main-channel numerator over T1² (ascending): N (A² s³ D + H² s D + H N), with D, N as
/// in [`char_poly`]; the denominator is H times the characteristic polynomial.
pub(super) fn main_num(pl: (f64, f64), g: &Gains) -> [f64; 11] {
    let (a, h) = pl;
    let t2 = g.t2;
    let d = [0.0, 1.0, 2.0 * t2, t2 * t2];
    let n = [g.kik, g.kpk];
    // inner = A² s³ D + H² s D + H N
    let mut inner = [0.0; 7];
    for (i, &di) in d.iter().enumerate() {
        inner[i + 3] += a * a * di;
        inner[i + 1] += h * h * di;
    }
    inner[0] += h * n[0];
    inner[1] += h * n[1];
    let mut c = [0.0; 11];
    for (i, &ni) in n.iter().enumerate() {
        for (j, &ij) in inner.iter().enumerate() {
            c[i + j] += ni * ij;
        }
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two runs joined give the bits of one pass, at every split point where they join
    /// (all but near ties), with and without the complex loop's figures, for the catalog
    /// gyros and gains around their catalog loops.
    #[test]
    fn joined_runs_are_one_pass() {
        let mut rng = crate::util::rng::SplitMix64::new(7);
        let (mut joined, mut cases) = (0, 0);
        for e in crate::model::catalog::all() {
            let (a, h) = (e.gyro.a, e.gyro.h);
            let nut = h / a;
            // a log grid over five decades around the nutation, with a cluster at it
            let mut w: Vec<(f64, bool)> = (0..300)
                .map(|i| (nut * 10f64.powf(-4.0 + 5.0 * i as f64 / 299.0), false))
                .collect();
            w.extend((-20..=20).map(|k| (nut * (1.0 + 0.005 * k as f64), true)));
            w.sort_by(|x, y| x.0.total_cmp(&y.0));
            let pts: Vec<PlantPoint> = w
                .iter()
                .map(|&(w, c)| PlantPoint::new(a, h, w, c))
                .collect();
            for _ in 0..6 {
                let mut f = |s: f64| (s * (2.0 * rng.uniform_open0() - 1.0)).exp();
                let (k, t1, t2) = (e.lp.k * f(1.0), e.lp.t1 * f(1.0), e.lp.t2 * f(1.0));
                let g = Gains {
                    kpk: k,
                    kik: k / t1,
                    t2,
                };
                let lag: Vec<[Complex64; 2]> = pts.iter().map(|p| lag_factors(t2, p.w)).collect();
                for complex in [false, true] {
                    let needs = Needs {
                        complex,
                        simultaneous: complex,
                        ..Needs::default()
                    };
                    let one = format!(
                        "{:?}",
                        sweep_run((a, h), &pts, &lag, &g, needs, false).sweep()
                    );
                    for m in (1..pts.len()).step_by(7).filter(|&m| !pts[m - 1].cluster) {
                        let lo = sweep_run((a, h), &pts[..m], &lag[..m], &g, needs, false);
                        let hi = sweep_run((a, h), &pts[m - 1..], &lag[m - 1..], &g, needs, true);
                        cases += 1;
                        if let Some(p) = lo.joined(&hi) {
                            joined += 1;
                            assert_eq!(
                                format!("{:?}", p.sweep()),
                                one,
                                "{} split at {m}",
                                e.gyro.name
                            );
                        }
                    }
                }
            }
        }
        assert!(joined * 10 > cases * 9, "{joined} of {cases} splits joined");
    }

    #[test]
    fn sign_change_is_signum_inequality() {
        let xs = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::MIN_POSITIVE,
            -5e-324,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            -f64::NAN,
        ];
        for &a in &xs {
            for &b in &xs {
                assert_eq!(sign_change(a, b), a.signum() != b.signum(), "{a} {b}");
            }
        }
        // by hand: a zero's sign counts, a NaN is always a change
        assert!(sign_change(0.0, -0.0));
        assert!(!sign_change(-2.0, -0.0));
        assert!(sign_change(f64::NAN, f64::NAN));
    }
}
