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

/// The part of Q that the structure fixes besides (kp + ki/s) and the lag 1/(T2 s + 1):
/// Q(s) = (kp + ki/s) E(s)/(T2 s + 1), with E = 1/(T2 s + 1) (`pi_double_lag`, eq. 2) or
/// the lead-lag (T3 s + 1)/(T4 s + 1) held fixed (`pi_lead_lag`, searched outside). At
/// fixed shape and T2, Q is affine in (kp, ki) = (K, K/T1) for both.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Shape {
    DoubleLag,
    LeadLag { t3: f64, t4: f64 },
}

impl Shape {
    /// F(jω) = E(jω)/(1 + jT2ω) and F/(jω): the factors of kp and ki in Q(jω).
    pub(super) fn factors(self, t2: f64, w: f64) -> [Complex64; 2] {
        let lag = Complex64::new(1.0, t2 * w);
        let c = match self {
            Shape::DoubleLag => (lag * lag).inv(),
            Shape::LeadLag { t3, t4 } => {
                Complex64::new(1.0, t3 * w) / (Complex64::new(1.0, t4 * w) * lag)
            }
        };
        [c, Complex64::new(c.im / w, -c.re / w)]
    }

    /// The highest corner frequency of E, rad/s (0: none besides T2's): the grid must
    /// reach past it.
    pub(super) fn corner_rad_s(self) -> f64 {
        match self {
            Shape::DoubleLag => 0.0,
            Shape::LeadLag { t3, t4 } => (1.0 / t4).max(if t3 > 0.0 { 1.0 / t3 } else { 0.0 }),
        }
    }

    /// D_Q = s (T2 s + 1) E_d(s), ascending.
    fn den(self, t2: f64) -> [f64; 4] {
        match self {
            Shape::DoubleLag => [0.0, 1.0, 2.0 * t2, t2 * t2],
            Shape::LeadLag { t4, .. } => [0.0, 1.0, t2 + t4, t2 * t4],
        }
    }

    /// N_Q = (kp s + ki) E_n(s) over kf, ascending.
    fn num(self, kpk: f64, kik: f64) -> [f64; 3] {
        match self {
            Shape::DoubleLag => [kik, kpk, 0.0],
            Shape::LeadLag { t3, .. } => [kik, kpk + kik * t3, kpk * t3],
        }
    }

    /// The controller of this shape with gain K, integrator T1 and lag T2.
    pub(crate) fn controller(self, k: f64, t1: f64, t2: f64) -> crate::model::Controller {
        use crate::model::controller::PiLeadLag;
        use crate::model::{Controller, LoopParams};
        match self {
            Shape::DoubleLag => Controller::PiDoubleLag(LoopParams { k, t1, t2 }),
            Shape::LeadLag { t3, t4 } => Controller::PiLeadLag(PiLeadLag { k, t1, t2, t3, t4 }),
        }
    }
}

/// Q(jω) exactly (away from the grid): kf (kp + ki/(jω)) F(jω).
pub(super) fn q_at(g: &Gains, w: f64) -> Complex64 {
    let [c, d] = g.shape.factors(g.t2, w);
    g.kpk * c + g.kik * d
}

/// The loop gains of one evaluation: kf·kp, kf·ki, T2 and the shape.
#[derive(Debug, Clone, Copy)]
pub(super) struct Gains {
    pub(super) kpk: f64,
    pub(super) kik: f64,
    pub(super) t2: f64,
    pub(super) shape: Shape,
}

/// Which figures the spec asks for beyond the loop-at-a-time ones.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Needs {
    /// Simultaneous margins, disk margin, σ peaks: the complex loop at ±ω.
    pub(super) complex: bool,
    /// Simultaneous margins: the complex loop's crossings too (not only its peaks).
    pub(super) simultaneous: bool,
    /// Damping, decay, overshoot or settling: the roots of the characteristic polynomial.
    pub(super) roots: bool,
    /// Step overshoot.
    pub(super) overshoot: bool,
    /// Settling time of the step to ± this fraction of its final value.
    pub(super) settling_band: Option<f64>,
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

/// L at the gain crossing between ln ω = x0 and x1, where ln |L|² changes sign: the
/// crossing to machine precision on the exact ln |L|² (`util::roots::brent`, as the
/// verifier's), so that the phase margin read there follows the loop smoothly rather than
/// kinking where a crossing passes a grid point (a secant's error changes slope there).
fn at_gain_crossing(pl: (f64, f64), g: &Gains, x0: f64, x1: f64) -> Complex64 {
    let (a, h) = pl;
    let l_at = |x: f64| {
        let w = x.exp();
        lx_of(a, h, q_at(g, w), w)
    };
    l_at(crate::util::roots::brent(
        &|x| l_at(x).norm_sqr().ln(),
        x0,
        x1,
    ))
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
                let v = lc_of(a, h, q_at(g, w), w, self.positive);
                self.pm = self.pm.min(pm_of(v));
            }
            // Im L = Im n / d, Re L = Re n / d (d real, nonzero off the pole).
            if sign_change(n0.im, n.im) && (n0.re * d0 < 0.0 || n.re * d < 0.0) {
                let x = lw0 + (lw - lw0) * n0.im / (n0.im - n.im);
                let w = x.exp();
                let v = lc_of(a, h, q_at(g, w), w, self.positive);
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
}

/// The sweep of one plant (A = a, H = h) over its points, with the factors of Q's
/// affine coefficients there (`Shape::factors`).
pub(super) fn sweep(
    pl: (f64, f64),
    pts: &[PlantPoint],
    lag: &[[Complex64; 2]],
    g: &Gains,
    needs: Needs,
) -> Sweep {
    sweep_run(pl, pts, lag, g, needs).sweep()
}

/// The running figures of a sweep.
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

/// One pass over `pts`.
fn sweep_run(
    pl: (f64, f64),
    pts: &[PlantPoint],
    lag: &[[Complex64; 2]],
    g: &Gains,
    needs: Needs,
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
    for (pt, &lag) in pts.iter().zip(lag) {
        let (q, cur) = point_of(*pt, lag, g, h, hh);
        let (num, den, m_num, m_den) = (cur.num, cur.den, cur.m_num, cur.m_den);
        peak.push(m_num, m_den);
        if let Some(p0) = prev {
            let lw = cur.lw;
            let lw0 = p0.lw;
            if sign_change(p0.gain, cur.gain) {
                pm = pm.min(pm_of(at_gain_crossing(pl, g, lw0, lw)));
            }
            if sign_change(p0.nd_im, cur.nd_im)
                && (nd_re(p0.num, p0.den) < 0.0 || nd_re(num, den) < 0.0)
            {
                let (l0, l1) = (p0.num / p0.den, num / den);
                let x = lw0 + (lw - lw0) * l0.im / (l0.im - l1.im);
                let w = x.exp();
                let v = lx_of(a, h, q_at(g, w), w);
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
/// D = D_Q and N = kf N_Q of [`Shape`]. Degree 10, no allocation.
pub(super) fn char_poly(pl: (f64, f64), g: &Gains) -> [f64; 11] {
    let (a, h) = pl;
    let d = g.shape.den(g.t2);
    let n = g.shape.num(g.kpk, g.kik);
    let mut e = [0.0; 5];
    for (i, &di) in d.iter().enumerate() {
        e[i + 1] += h * di;
    }
    for (i, &ni) in n.iter().enumerate() {
        e[i] += ni;
    }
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

/// The factor p of [`char_poly`] = p·p̄ (ascending, complex coefficients), with
/// p = H s D + N + j A s² D: the two axes' coupling makes the polynomial a sum of two
/// squares, (H s D + N)² + (A s² D)². Its 5 roots and their conjugates are the loop's 10
/// poles: half the degree, and a pole pair near the real axis (a near-double root of the
/// product) is two well-separated roots of p and p̄.
pub(super) fn char_factor(pl: (f64, f64), g: &Gains) -> [Complex64; 6] {
    let (a, h) = pl;
    let d = g.shape.den(g.t2);
    let n = g.shape.num(g.kpk, g.kik);
    let mut p = [Complex64::new(0.0, 0.0); 6];
    for (i, &di) in d.iter().enumerate() {
        p[i + 1].re += h * di;
        p[i + 2].im += a * di;
    }
    for (i, &ni) in n.iter().enumerate() {
        p[i].re += ni;
    }
    p
}

/// Main-channel numerator over T1² (ascending): N (A² s³ D + H² s D + H N), with D, N as
/// in [`char_poly`]; the denominator is H times the characteristic polynomial.
pub(super) fn main_num(pl: (f64, f64), g: &Gains) -> [f64; 11] {
    let (a, h) = pl;
    let d = g.shape.den(g.t2);
    let n = g.shape.num(g.kpk, g.kik);
    // inner = A² s³ D + H² s D + H N
    let mut inner = [0.0; 7];
    for (i, &di) in d.iter().enumerate() {
        inner[i + 3] += a * a * di;
        inner[i + 1] += h * h * di;
    }
    for (i, &ni) in n.iter().enumerate() {
        inner[i] += h * ni;
    }
    let mut c = [0.0; 11];
    for (i, &ni) in n.iter().enumerate() {
        for (j, &ij) in inner.iter().enumerate() {
            if i + j < 11 {
                c[i + j] += ni * ij;
            }
        }
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{catalog, RateSensor};

    /// Q and the characteristic and main-channel polynomials of each shape are those of
    /// its controller (`Controller::q`, `RateSensor`), up to the factor T1² of both.
    #[test]
    fn shapes_are_their_controllers() {
        let e = catalog::find("MG-4").expect("MG-4 in the catalog");
        let (k, t1, t2) = (e.lp.k, e.lp.t1, e.lp.t2);
        for shape in [
            Shape::DoubleLag,
            Shape::LeadLag { t3: 0.0, t4: t2 },
            Shape::LeadLag {
                t3: 3.0 * t2,
                t4: 0.7 * t2,
            },
        ] {
            let c = shape.controller(k, t1, t2);
            let g = Gains {
                kpk: k,
                kik: k / t1,
                t2,
                shape,
            };
            for w in [0.3, 40.0, 2.0e3, 9.0e4] {
                let (q, want) = (q_at(&g, w), c.q(Complex64::new(0.0, w)));
                assert!((q - want).norm() <= 1e-12 * want.norm(), "{shape:?} at {w}");
            }
            let rs = RateSensor::new(e.gyro.clone(), c);
            let pl = (e.gyro.a, e.gyro.h);
            let (main_n, main_d) = rs.main_tf();
            for (got, want) in [
                (char_poly(pl, &g).to_vec(), rs.characteristic_poly()),
                (main_num(pl, &g).to_vec(), main_n),
                (char_poly(pl, &g).map(|x| x * e.gyro.h).to_vec(), main_d),
            ] {
                let want: Vec<f64> = want.ascending().iter().map(|x| x / (t1 * t1)).collect();
                let scale = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                for (i, x) in got.iter().enumerate() {
                    let y = want.get(i).copied().unwrap_or(0.0);
                    assert!((x - y).abs() <= 1e-12 * scale, "{shape:?} coefficient {i}");
                }
            }
        }
    }

    /// p·p̄ of `char_factor` is `char_poly`, coefficient by coefficient, for every shape.
    #[test]
    fn char_factor_times_its_conjugate_is_char_poly() {
        for e in catalog::all() {
            let (k, t1, t2) = (e.lp.k, e.lp.t1, e.lp.t2);
            let shapes = [
                Shape::DoubleLag,
                Shape::LeadLag {
                    t3: 3.0 * t2,
                    t4: 0.7 * t2,
                },
            ];
            for shape in shapes {
                let g = Gains {
                    kpk: k,
                    kik: k / t1,
                    t2,
                    shape,
                };
                let pl = (e.gyro.a, e.gyro.h);
                let p = char_factor(pl, &g);
                let mut prod = [Complex64::new(0.0, 0.0); 11];
                for (i, a) in p.iter().enumerate() {
                    for (j, b) in p.iter().enumerate() {
                        prod[i + j] += a * b.conj();
                    }
                }
                let want = char_poly(pl, &g);
                let scale = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                for (i, (x, y)) in prod.iter().zip(want).enumerate() {
                    let what = format!("{} {shape:?} coefficient {i}", e.gyro.name);
                    assert!((x.re - y).abs() <= 1e-14 * scale, "{what}");
                    assert!(x.im.abs() <= 1e-14 * scale, "{what}");
                }
            }
        }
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
