//! Synthesis of the loop K, T1, T2 for a spec.
//!
//! The search, in the (kp, ki) = (K, K/T1) parametrization of DESIGN.md, for which
//! Q(s) = (kp + ki/s)/(T2 s + 1)² is affine at fixed T2:
//!
//! * **Inner problem (fixed T2), convex subproblems.** A sequential linear programming /
//!   convex-concave procedure: every requirement is a frequency-gridded constraint
//!   (margins from the crossings found on the grid, bandwidth and peak from |main| on the
//!   grid, cross error at its frequency or over its band), linearized around the current
//!   iterate in (ln kp, ln ki); each linearization with a trust region and elastic slacks
//!   is an LP solved by Clarabel. A step is kept only if it lowers the merit (objective plus
//!   weighted violation), as in a trust-region method.
//! * **Outer problem (T2), argmin.** What stays non-convex — T2 and the starting points —
//!   is searched by a coarse log scan of T2 followed by Brent's method (argmin) around the
//!   best scan point.
//! * **Verification.** The best design is verified by `verify::verify` (exact crossings,
//!   roots of the characteristic polynomial), which shares none of this module's grids.
//!   Where the verifier finds a violation the grid missed, the grid is refined, the
//!   violated limit tightened by the miss, and the inner problem solved again.

pub mod compensator;

use crate::model::{Gyro, LoopParams, RateSensor};
use crate::spec::{cross_report_freqs, Objective, Requirement, Requirements, Spec};
use crate::util::poly::Poly;
use crate::verify;
use crate::verify::checks::{self, Check};
use crate::verify::robust::plant_set;
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
};
use num_complex::Complex64;
use std::f64::consts::PI;

const TWO_PI: f64 = 2.0 * PI;

/// Deterministic account of the work done (no wall time here: outputs must be byte for
/// byte reproducible; the CLI prints the wall time).
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct SearchRecord {
    /// LPs solved by Clarabel.
    pub convex_solves: usize,
    /// Clarabel interior-point iterations, summed.
    pub clarabel_iterations: usize,
    /// T2 values the outer search solved the inner problem for.
    pub outer_iterations: usize,
    /// Gridded evaluations of a candidate loop.
    pub evaluations: usize,
    /// Times the verifier found a violation the grid missed and the grid was refined.
    pub grid_refinements: usize,
    /// Frequency points of the final optimizer grid.
    pub grid_points: usize,
}

/// Outcome of a synthesis.
#[derive(Debug, Clone, PartialEq)]
pub struct Synthesis {
    pub lp: LoopParams,
    /// All requirements met, as the verifier says.
    pub met: bool,
    pub metrics: verify::Metrics,
    pub checks: Vec<Check>,
    /// Objective value of the design (the verifier's figure): percent, degrees or K.
    pub objective_value: f64,
    pub record: SearchRecord,
    /// The decoupling compensator, when the spec asks for one.
    pub compensator: Option<crate::synthesis::compensator::CompensatorDesign>,
    /// Worst cross error over the compensator band (Hz, percent) by the verifier: of the
    /// loop alone, and of the compensated outputs.
    pub band_cross: Option<BandCross>,
    /// Worst case over the tolerance box, when the spec gives tolerances.
    pub robust: Option<crate::verify::robust::BoxWorst>,
}

/// Worst cross error over a band, loop alone and compensated: (frequency Hz, percent).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BandCross {
    pub band_hz: [f64; 2],
    pub loop_only: (f64, f64),
    pub compensated: (f64, f64),
}

/// Samples per axis of the tolerance box in the final verification (9×9 for A and H).
pub const BOX_SAMPLES_PER_AXIS: usize = 9;

/// The requirement keys the optimizer constrains, in a fixed order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Req {
    Gm,
    Pm,
    Bw,
    Peak,
    Cross,
    Overshoot,
}

/// The optimizer's own gridded evaluator (not the verifier).
struct Evaluator<'a> {
    /// The plant set: (gyro, factor on K); the nominal plant alone without tolerances.
    plants: Vec<(Gyro, f64)>,
    req: &'a Requirements,
    objective: Objective,
    /// rad/s, ascending.
    grid: Vec<f64>,
    /// ln of the grid frequencies.
    grid_ln: Vec<f64>,
    /// rad/s: frequencies of the cross-error requirement (one, or a band grid).
    cross_w: Vec<f64>,
    /// Per-requirement tightening (in the requirement's unit) learnt from the verifier.
    tighten: [f64; 6],
    evaluations: usize,
    /// A compensator will be designed: the cross requirement is not the loop's.
    compensated: bool,
}

/// Gridded figures of one candidate.
#[derive(Debug, Clone, Copy)]
struct Fast {
    stable: bool,
    gm_db: f64,
    pm_deg: f64,
    bw_hz: f64,
    peak_db: f64,
    cross_pct: f64,
    overshoot_pct: f64,
}

/// Routh–Hurwitz test on the frequency-scaled real polynomial: all roots in the open LHP.
fn hurwitz(p: &Poly) -> bool {
    let c = p.ascending();
    let n = c.len() - 1;
    if c.iter().any(|x| !x.is_finite()) || n == 0 {
        return n == 0;
    }
    let scale = (c[0].abs() / c[n].abs()).powf(1.0 / n as f64);
    // descending, scaled, monic
    let d: Vec<f64> = (0..=n)
        .rev()
        .map(|i| c[i] * scale.powi(i as i32 - n as i32) / c[n])
        .collect();
    if d.iter().any(|&x| x <= 0.0) {
        return false;
    }
    let mut r0: Vec<f64> = d.iter().step_by(2).copied().collect();
    let mut r1: Vec<f64> = d.iter().skip(1).step_by(2).copied().collect();
    for _ in 0..n {
        if r1.is_empty() {
            break;
        }
        let piv = r1[0];
        if !(piv > 0.0) {
            return false;
        }
        let next: Vec<f64> = (0..r0.len().saturating_sub(1))
            .map(|i| r0[i + 1] - r0[0] / piv * r1.get(i + 1).copied().unwrap_or(0.0))
            .collect();
        r0 = r1;
        r1 = next;
        while r1.last() == Some(&0.0) && r1.len() > 1 {
            r1.pop();
        }
        if r1.len() == 1 && r1[0] == 0.0 {
            return false;
        }
    }
    true
}

impl<'a> Evaluator<'a> {
    fn new(spec: &'a Spec, points_per_decade: f64) -> Self {
        let g = &spec.gyro;
        let b = &spec.search;
        let plants = plant_set(g, spec.tolerances.as_ref());
        let nut = g.h / g.a;
        let lo = 0.2 * (1.0 / b.t1[1]).min(b.k[0] / g.h).min(1.0);
        let hi = 20.0 * (1.0 / b.t2[0]).max(nut).max(b.k[1] / g.h);
        let dec = (hi / lo).log10();
        let n = (dec * points_per_decade).ceil() as usize + 1;
        let mut grid: Vec<f64> = (0..n)
            .map(|i| lo * 10f64.powf(dec * i as f64 / (n - 1) as f64))
            .collect();
        // The nutation resonance is narrow: cluster points within ±10 % of each plant's H/A.
        for (pg, _) in &plants {
            let nut = pg.h / pg.a;
            for k in -60..=60 {
                grid.push(nut * (1.0 + k as f64 * 0.1 / 60.0));
            }
        }
        for f in [
            spec.requirements.bandwidth_hz,
            Some(spec.requirements.cross_error_at_hz),
        ]
        .into_iter()
        .flatten()
        {
            grid.push(TWO_PI * f);
        }
        grid.sort_by(f64::total_cmp);
        grid.dedup();
        let r = &spec.requirements;
        let cross_w = match r.cross_error_band_hz {
            Some([a, bb]) => {
                let a = a.max(bb * 1e-3);
                let m = 40;
                (0..=m)
                    .map(|i| TWO_PI * a * (bb / a).powf(i as f64 / m as f64))
                    .collect()
            }
            None => vec![TWO_PI * r.cross_error_at_hz],
        };
        Self {
            grid_ln: grid.iter().map(|w| w.ln()).collect(),
            plants,
            req: &spec.requirements,
            objective: spec.objective,
            grid,
            cross_w,
            tighten: [0.0; 6],
            evaluations: 0,
            compensated: spec.compensator.is_some(),
        }
    }

    /// Worst case over the plant set.
    fn eval(&mut self, kp: f64, ki: f64, t2: f64) -> Fast {
        self.evaluations += 1;
        let mut worst: Option<Fast> = None;
        for i in 0..self.plants.len() {
            let (g, kf) = &self.plants[i];
            let rs = RateSensor::new(
                g.clone(),
                LoopParams {
                    k: kp * kf,
                    t1: kp / ki,
                    t2,
                },
            );
            let f = self.eval_one(&rs);
            worst = Some(match worst {
                None => f,
                Some(w) => Fast {
                    stable: w.stable && f.stable,
                    gm_db: w.gm_db.min(f.gm_db),
                    pm_deg: w.pm_deg.min(f.pm_deg),
                    bw_hz: w.bw_hz.min(f.bw_hz),
                    peak_db: w.peak_db.max(f.peak_db),
                    cross_pct: w.cross_pct.max(f.cross_pct),
                    overshoot_pct: w.overshoot_pct.max(f.overshoot_pct),
                },
            });
        }
        worst.expect("the plant set holds the nominal plant")
    }

    fn eval_one(&self, rs: &RateSensor) -> Fast {
        let stable = hurwitz(&rs.characteristic_poly());
        let (mut gm, mut pm) = (f64::INFINITY, f64::INFINITY);
        let mut bw = f64::NAN;
        // Squared magnitudes on the grid (no square roots in the loop).
        let mut peak_sq = 1.0f64;
        let thr_sq = 0.5;
        // (ln ω, L, ln |L|², |main|²) of the previous grid point
        let mut prev: Option<(f64, Complex64, f64, f64)> = None;
        for (&w, &lw) in self.grid.iter().zip(&self.grid_ln) {
            let s = Complex64::new(0.0, w);
            let l = rs.loop_at_a_time(s);
            let a = l.norm_sqr().ln();
            let m = rs.channels(s).main.norm_sqr();
            peak_sq = peak_sq.max(m);
            if let Some((lw0, l0, a0, m0)) = prev {
                if a0.signum() != a.signum() {
                    // secant in ln ω, then the exact value there
                    let x = lw0 + (lw - lw0) * a0 / (a0 - a);
                    let v = rs.loop_at_a_time(Complex64::new(0.0, x.exp()));
                    let ph = (v.arg().to_degrees() + 180.0).rem_euclid(360.0);
                    pm = pm.min(ph.min(360.0 - ph));
                }
                if l0.im.signum() != l.im.signum() && (l0.re < 0.0 || l.re < 0.0) {
                    let x = lw0 + (lw - lw0) * l0.im / (l0.im - l.im);
                    let v = rs.loop_at_a_time(Complex64::new(0.0, x.exp()));
                    if v.re < 0.0 {
                        gm = gm.min((10.0 * v.norm_sqr().log10()).abs());
                    }
                }
                if bw.is_nan() && m0 >= thr_sq && m < thr_sq {
                    // secant on |main| (not its square), as the verifier's -3 dB level
                    let (r0, r1) = (m0.sqrt(), m.sqrt());
                    let thr = thr_sq.sqrt();
                    let x = lw0 + (lw - lw0) * (r0 - thr) / (r0 - r1);
                    bw = x.exp() / TWO_PI;
                }
            }
            prev = Some((lw, l, a, m));
        }
        let peak = peak_sq.sqrt();
        if bw.is_nan() {
            bw = self.grid[self.grid.len() - 1] / TWO_PI;
        }
        let cross = self
            .cross_w
            .iter()
            .map(|&w| rs.channels(Complex64::new(0.0, w)).cross.norm())
            .fold(0.0, f64::max);
        let overshoot = if self.req.overshoot_pct.is_some() && stable {
            verify::simulate_step(rs, None).overshoot_pct
        } else {
            0.0
        };
        Fast {
            stable,
            gm_db: gm,
            pm_deg: pm,
            bw_hz: bw,
            peak_db: 20.0 * peak.log10(),
            cross_pct: 100.0 * cross,
            overshoot_pct: overshoot,
        }
    }

    /// Normalized constraint values g_i >= 0 when met, with the optimizer's back-off.
    fn constraints(&self, f: &Fast) -> Vec<(Req, f64)> {
        let r = self.req;
        let t = &self.tighten;
        let mut g = Vec::new();
        if let Some(v) = r.gain_margin_db {
            g.push((Req::Gm, ((f.gm_db.min(v + 30.0)) - v - 0.01 - t[0]) / 3.0));
        }
        if let Some(v) = r.phase_margin_deg {
            g.push((Req::Pm, ((f.pm_deg.min(v + 90.0)) - v - 0.01 - t[1]) / 10.0));
        }
        if let Some(v) = r.bandwidth_hz {
            g.push((Req::Bw, (f.bw_hz / (v * (1.0005 + t[2]))).ln() / 0.1));
        }
        if let Some(v) = r.peak_db {
            g.push((Req::Peak, (v - 0.01 - t[3] - f.peak_db) / 1.0));
        }
        // With a compensator the cross-error requirement is on the compensated outputs,
        // designed after the loop; the loop itself is not held to it.
        if let (Some(v), false) = (r.cross_error_pct, self.compensated) {
            g.push((Req::Cross, (v * (0.9995 - t[4]) / f.cross_pct).ln() / 0.1));
        }
        if let Some(v) = r.overshoot_pct {
            g.push((Req::Overshoot, (v - 0.01 - t[5] - f.overshoot_pct) / 5.0));
        }
        g
    }

    fn objective(&self, kp: f64, f: &Fast) -> f64 {
        match self.objective {
            Objective::MinCrossError => f.cross_pct.ln(),
            Objective::MaxPhaseMargin => -f.pm_deg.min(180.0) / 10.0,
            Objective::MinGain => kp.ln(),
        }
    }

    /// Merit: objective plus weighted violation; unstable loops are out of the running.
    fn merit(&mut self, u: [f64; 2], t2: f64) -> (f64, f64, Vec<(Req, f64)>) {
        let (kp, ki) = (u[0].exp(), u[1].exp());
        let f = self.eval(kp, ki, t2);
        let g = self.constraints(&f);
        let obj = self.objective(kp, &f);
        if !f.stable || !obj.is_finite() {
            return (1e6, obj, g);
        }
        let viol: f64 = g.iter().map(|(_, v)| (-v).max(0.0)).sum();
        (obj + MU * viol, obj, g)
    }
}

/// Penalty weight of constraint violation in the merit.
const MU: f64 = 100.0;

/// Bounds of u = (ln kp, ln ki) as linear constraints: ln K in [..], ln T1 = u0 - u1 in [..].
struct Box2 {
    lnk: [f64; 2],
    lnt1: [f64; 2],
}

impl Box2 {
    fn contains(&self, u: [f64; 2]) -> bool {
        let t1 = u[0] - u[1];
        u[0] >= self.lnk[0] - 1e-12
            && u[0] <= self.lnk[1] + 1e-12
            && t1 >= self.lnt1[0] - 1e-12
            && t1 <= self.lnt1[1] + 1e-12
    }
}

/// One LP of the sequential-linear-programming step, solved by Clarabel:
/// min ∇f·d + MU Σ s  s.t.  g_i + ∇g_i·d + s_i >= 0, s >= 0, |d_j| <= rho, u + d in the box.
/// Returns d and the predicted merit decrease.
fn lp_step(
    grad_f: [f64; 2],
    g: &[f64],
    grad_g: &[[f64; 2]],
    u: [f64; 2],
    rho: f64,
    bx: &Box2,
    rec: &mut SearchRecord,
) -> Option<([f64; 2], f64)> {
    let m = g.len();
    let n = 2 + m;
    let mut q = vec![0.0; n];
    q[0] = grad_f[0];
    q[1] = grad_f[1];
    for qi in q.iter_mut().skip(2) {
        *qi = MU;
    }
    // Rows of A x <= b.
    let (mut ri, mut ci, mut vv, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut row = 0;
    let mut push = |entries: &[(usize, f64)], rhs: f64| {
        for &(c, v) in entries {
            ri.push(row);
            ci.push(c);
            vv.push(v);
        }
        b.push(rhs);
        row += 1;
    };
    for i in 0..m {
        // -(∇g_i·d) - s_i <= g_i
        push(
            &[(0, -grad_g[i][0]), (1, -grad_g[i][1]), (2 + i, -1.0)],
            g[i],
        );
        push(&[(2 + i, -1.0)], 0.0);
    }
    for j in 0..2 {
        push(&[(j, 1.0)], rho);
        push(&[(j, -1.0)], rho);
    }
    // ln K bounds on u0 + d0, ln T1 bounds on (u0 + d0) - (u1 + d1).
    push(&[(0, 1.0)], bx.lnk[1] - u[0]);
    push(&[(0, -1.0)], u[0] - bx.lnk[0]);
    let t1 = u[0] - u[1];
    push(&[(0, 1.0), (1, -1.0)], bx.lnt1[1] - t1);
    push(&[(0, -1.0), (1, 1.0)], t1 - bx.lnt1[0]);
    let rows = b.len();
    let a = CscMatrix::new_from_triplets(rows, n, ri, ci, vv);
    let p = CscMatrix::<f64>::zeros((n, n));
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .max_iter(100)
        .build()
        .ok()?;
    let cones = [NonnegativeConeT(rows)];
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings).ok()?;
    solver.solve();
    rec.convex_solves += 1;
    rec.clarabel_iterations += solver.solution.iterations as usize;
    if !matches!(
        solver.solution.status,
        SolverStatus::Solved | SolverStatus::AlmostSolved
    ) {
        return None;
    }
    let x = &solver.solution.x;
    let d = [x[0], x[1]];
    // Predicted merit decrease of the linear model.
    let viol0: f64 = g.iter().map(|v| (-v).max(0.0)).sum();
    let viol1: f64 = (0..m)
        .map(|i| (-(g[i] + grad_g[i][0] * d[0] + grad_g[i][1] * d[1])).max(0.0))
        .sum();
    let pred = -(grad_f[0] * d[0] + grad_f[1] * d[1]) + MU * (viol0 - viol1);
    Some((d, pred))
}

/// Inner problem at fixed T2 from a start u: trust-region SLP with Clarabel LPs.
fn solve_inner(
    ev: &mut Evaluator,
    t2: f64,
    start: [f64; 2],
    bx: &Box2,
    rec: &mut SearchRecord,
) -> ([f64; 2], f64) {
    let mut u = start;
    let (mut merit, mut obj, mut g) = ev.merit(u, t2);
    let mut rho = 0.5;
    let h = 1e-5;
    for _ in 0..60 {
        if rho < 1e-5 {
            break;
        }
        // Forward differences in u (the constraints are piecewise smooth).
        let mut grad_f = [0.0; 2];
        let mut grad_g = vec![[0.0; 2]; g.len()];
        let mut ok = true;
        for j in 0..2 {
            let mut up = u;
            up[j] += h;
            if !bx.contains(up) {
                up[j] -= 2.0 * h;
            }
            let step = up[j] - u[j];
            let (m2, o2, g2) = ev.merit(up, t2);
            if m2 >= 1e6 || g2.len() != g.len() {
                ok = false;
                break;
            }
            grad_f[j] = (o2 - obj) / step;
            for i in 0..g.len() {
                grad_g[i][j] = (g2[i].1 - g[i].1) / step;
            }
        }
        if !ok || merit >= 1e6 {
            break;
        }
        let gv: Vec<f64> = g.iter().map(|x| x.1).collect();
        let Some((d, pred)) = lp_step(grad_f, &gv, &grad_g, u, rho, bx, rec) else {
            break;
        };
        if pred <= 1e-9 {
            break;
        }
        let trial = [u[0] + d[0], u[1] + d[1]];
        let (m1, o1, g1) = ev.merit(trial, t2);
        let actual = merit - m1;
        if actual > 0.1 * pred {
            u = trial;
            merit = m1;
            obj = o1;
            g = g1;
            if actual > 0.75 * pred {
                rho = (rho * 2.0).min(1.0);
            }
        } else {
            rho *= 0.25;
        }
    }
    (u, merit)
}

/// Best start at fixed T2 from a coarse scan of (ln K, ln T1) inside the bounds.
fn scan_start(ev: &mut Evaluator, t2: f64, bx: &Box2, n: usize) -> ([f64; 2], f64) {
    let mut best = ([0.0; 2], f64::INFINITY);
    for i in 0..n {
        for j in 0..n {
            let lnk = bx.lnk[0] + (bx.lnk[1] - bx.lnk[0]) * (i as f64 + 0.5) / n as f64;
            let lnt1 = bx.lnt1[0] + (bx.lnt1[1] - bx.lnt1[0]) * (j as f64 + 0.5) / n as f64;
            let u = [lnk, lnk - lnt1];
            let (m, _, _) = ev.merit(u, t2);
            if m < best.1 {
                best = (u, m);
            }
        }
    }
    best
}

/// argmin problem: the inner optimum as a function of ln T2.
struct OuterProblem<'e, 'a> {
    ev: std::cell::RefCell<&'e mut Evaluator<'a>>,
    bx: &'e Box2,
    rec: std::cell::RefCell<&'e mut SearchRecord>,
    /// Best (ln T2, u, merit) seen, for warm starts and the answer.
    best: std::cell::RefCell<(f64, [f64; 2], f64)>,
}

impl OuterProblem<'_, '_> {
    fn inner(&self, ln_t2: f64) -> f64 {
        let t2 = ln_t2.exp();
        let mut ev = self.ev.borrow_mut();
        let mut rec = self.rec.borrow_mut();
        rec.outer_iterations += 1;
        // Start from the best of a coarse (K, T1) scan and the best point found so far.
        let (mut start, m0) = scan_start(&mut ev, t2, self.bx, 6);
        let warm = self.best.borrow().1;
        if self.best.borrow().2.is_finite() && ev.merit(warm, t2).0 < m0 {
            start = warm;
        }
        let (u, merit) = solve_inner(&mut ev, t2, start, self.bx, &mut rec);
        let mut best = self.best.borrow_mut();
        if merit < best.2 {
            *best = (ln_t2, u, merit);
        }
        merit
    }
}

/// The outer problem as argmin sees it (argmin's executor owns its problem: lend it by
/// reference so the best point stays readable afterwards).
struct Outer<'p, 'e, 'a>(&'p OuterProblem<'e, 'a>);

impl argmin::core::CostFunction for Outer<'_, '_, '_> {
    type Param = f64;
    type Output = f64;
    fn cost(&self, p: &f64) -> Result<f64, argmin::core::Error> {
        Ok(self.0.inner(*p))
    }
}

/// Synthesize the loop for a spec and verify it.
pub fn synthesize(spec: &Spec) -> Synthesis {
    let b = &spec.search;
    let bx = Box2 {
        lnk: [b.k[0].ln(), b.k[1].ln()],
        lnt1: [b.t1[0].ln(), b.t1[1].ln()],
    };
    let mut rec = SearchRecord::default();
    let mut ppd = 40.0;
    let mut ev = Evaluator::new(spec, ppd);
    let cross_hz = cross_report_freqs(&spec.requirements);
    let (lt2_lo, lt2_hi) = (b.t2[0].ln(), b.t2[1].ln());

    // Outer scan of ln T2, then Brent (argmin) around the best scan point.
    let n_scan = 7;
    let (best_lt2, mut best_u);
    {
        let prob = OuterProblem {
            ev: std::cell::RefCell::new(&mut ev),
            bx: &bx,
            rec: std::cell::RefCell::new(&mut rec),
            best: std::cell::RefCell::new((0.0, [0.0; 2], f64::INFINITY)),
        };
        let pts: Vec<f64> = (0..n_scan)
            .map(|i| {
                if lt2_hi > lt2_lo {
                    lt2_lo + (lt2_hi - lt2_lo) * i as f64 / (n_scan - 1) as f64
                } else {
                    lt2_lo
                }
            })
            .collect();
        let vals: Vec<f64> = pts.iter().map(|&p| prob.inner(p)).collect();
        let ib = (0..pts.len())
            .min_by(|&i, &j| vals[i].total_cmp(&vals[j]))
            .unwrap_or(0);
        if lt2_hi > lt2_lo {
            let lo = pts[ib.saturating_sub(1)];
            let hi = pts[(ib + 1).min(pts.len() - 1)];
            if hi > lo {
                let solver = argmin::solver::brent::BrentOpt::new(lo, hi).set_tolerance(1e-3, 1e-4);
                // The result is read from `prob.best`, which every cost evaluation updates
                // (a failed or early-stopped Brent run still leaves its best point there).
                let _ = argmin::core::Executor::new(Outer(&prob), solver)
                    .configure(|s| s.max_iters(12))
                    .run();
            }
        }
        let best = *prob.best.borrow();
        best_lt2 = best.0;
        best_u = best.1;
    }

    // Verify; refine the grid and tighten what the grid missed. With a compensator the
    // cross-error requirement is the compensated outputs', checked after its design: the
    // loop alone is verified against the others.
    let loop_req = Requirements {
        cross_error_pct: if spec.compensator.is_some() {
            None
        } else {
            spec.requirements.cross_error_pct
        },
        ..spec.requirements.clone()
    };
    let mut result;
    loop {
        let t2 = best_lt2.exp();
        // exp(ln x) can land a rounding error outside the search bounds (a touching bound
        // min == max, or a design on a bound, read back as out of range): clamp.
        let lp = LoopParams {
            k: best_u[0].exp().clamp(b.k[0], b.k[1]),
            t1: (best_u[0] - best_u[1]).exp().clamp(b.t1[0], b.t1[1]),
            t2: t2.clamp(b.t2[0], b.t2[1]),
        };
        let rs = RateSensor::new(spec.gyro.clone(), lp);
        let metrics = verify::verify(&rs, None, &cross_hz);
        let chk = checks::check(&loop_req, &rs, None, &metrics);
        let met = checks::all_met(&chk);
        // Did the optimizer believe this point feasible?
        let fast = ev.eval(lp.k, lp.k / lp.t1, t2);
        let believed: bool = fast.stable && ev.constraints(&fast).iter().all(|(_, v)| *v >= -1e-9);
        result = Synthesis {
            lp,
            met,
            objective_value: objective_value(spec, &metrics, &rs),
            metrics,
            checks: chk,
            record: rec.clone(),
            compensator: None,
            band_cross: None,
            robust: None,
        };
        if met || !believed || rec.grid_refinements >= 4 {
            break;
        }
        // The grid missed a violation: tighten the violated limits by the miss, densify.
        rec.grid_refinements += 1;
        for c in result.checks.iter().filter(|c| !c.met) {
            let idx = match c.requirement {
                Requirement::GainMarginDb => 0,
                Requirement::PhaseMarginDeg => 1,
                Requirement::BandwidthHz => 2,
                Requirement::PeakDb => 3,
                Requirement::CrossErrorPct => 4,
                Requirement::OvershootPct => 5,
                Requirement::Stable => continue,
            };
            let miss = c.value.map(|v| (v - c.limit).abs()).unwrap_or(0.0);
            let rel = if matches!(idx, 2 | 4) {
                miss / c.limit
            } else {
                miss
            };
            ev.tighten[idx] += 2.0 * rel + 1e-4;
        }
        ppd *= 2.0;
        let tighten = ev.tighten;
        let evals = ev.evaluations;
        ev = Evaluator::new(spec, ppd);
        ev.tighten = tighten;
        ev.evaluations = evals;
        best_u = solve_inner(&mut ev, best_lt2.exp(), best_u, &bx, &mut rec).0;
    }
    result.record = SearchRecord {
        evaluations: ev.evaluations,
        grid_points: ev.grid.len(),
        ..rec
    };
    let plants: Vec<RateSensor> = plant_set(&spec.gyro, spec.tolerances.as_ref())
        .into_iter()
        .map(|(g, kf)| {
            RateSensor::new(
                g,
                LoopParams {
                    k: result.lp.k * kf,
                    ..result.lp
                },
            )
        })
        .collect();
    let rs = RateSensor::new(spec.gyro.clone(), result.lp);
    if let Some(cs) = &spec.compensator {
        // The compensator for the loop found, over the same plant set; then the verifier
        // on the compensated outputs.
        if let Some(d) = crate::synthesis::compensator::design(&plants, cs) {
            result.record.convex_solves += d.convex_solves;
            let metrics = verify::verify(&rs, Some(&d.c), &cross_hz);
            result.checks = checks::check(&spec.requirements, &rs, Some(&d.c), &metrics);
            result.met = checks::all_met(&result.checks);
            result.band_cross = Some(BandCross {
                band_hz: cs.band_hz,
                loop_only: verify::worst_cross_error_pct(&rs, None, cs.band_hz),
                compensated: verify::worst_cross_error_pct(&rs, Some(&d.c), cs.band_hz),
            });
            result.metrics = metrics;
            result.compensator = Some(d);
        } else {
            // No compensator could be designed: report the loop alone on every requirement.
            result.checks = checks::check(&spec.requirements, &rs, None, &result.metrics);
            result.met = false;
        }
    }
    if let Some(tol) = &spec.tolerances {
        let bw = crate::verify::robust::box_worst(
            &spec.gyro,
            result.lp,
            result.compensator.as_ref().map(|d| &d.c),
            &spec.requirements,
            tol,
            BOX_SAMPLES_PER_AXIS,
            spec.compensator.as_ref().map(|c| c.band_hz),
        );
        result.met &= checks::all_met(&bw.checks);
        result.robust = Some(bw);
    }
    result
}

/// The spec's objective evaluated by the verifier.
pub fn objective_value(spec: &Spec, m: &verify::Metrics, rs: &RateSensor) -> f64 {
    match spec.objective {
        Objective::MinCrossError => match spec.requirements.cross_error_band_hz {
            Some(band) => verify::worst_cross_error_pct(rs, None, band).1,
            None => m
                .outputs()
                .cross_error_pct
                .iter()
                .find(|(f, _)| *f == spec.requirements.cross_error_at_hz)
                .map(|x| x.1)
                .unwrap_or(f64::NAN),
        },
        Objective::MaxPhaseMargin => m.loop_at_a_time.phase_margin_deg.unwrap_or(f64::INFINITY),
        Objective::MinGain => rs.lp.k,
    }
}

/// Search bounds the design sits on (within 0.1 %): a binding bound is a reason too.
pub fn bounds_hit(spec: &Spec, lp: &LoopParams) -> Vec<String> {
    let b = &spec.search;
    let mut v = Vec::new();
    for (name, x, [lo, hi]) in [("K", lp.k, b.k), ("T1", lp.t1, b.t1), ("T2", lp.t2, b.t2)] {
        if (x / lo).ln().abs() < 1e-3 {
            v.push(format!(
                "search.{name} min {}",
                crate::util::fmt::sig(lo, 4)
            ));
        } else if (x / hi).ln().abs() < 1e-3 {
            v.push(format!(
                "search.{name} max {}",
                crate::util::fmt::sig(hi, 4)
            ));
        }
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hurwitz_by_hand() {
        // (s+1)(s+2)(s+3): stable; s^3 + s^2 + s + 10: Routh 1·1 < 10 -> unstable.
        let p = Poly::from_descending(&[1.0, 6.0, 11.0, 6.0]);
        assert!(hurwitz(&p));
        assert!(!hurwitz(&Poly::from_descending(&[1.0, 1.0, 1.0, 10.0])));
        assert!(hurwitz(&Poly::from_descending(&[1.0, 1.0, 1.0, 0.9])));
        assert!(!hurwitz(&Poly::from_descending(&[1.0, -1.0, 1.0])));
    }
}
