//! The inner problem at fixed T2: sequential linear programming in u = (ln kp, ln ki),
//! each step an LP (linearized constraints, elastic slacks, trust region) solved by
//! Clarabel, kept only if the merit drops as predicted (a trust-region method).

use super::evaluator::{Evaluator, Merit, UNSTABLE_MERIT};
use super::settings::Settings;
use super::SearchRecord;
use crate::util::conic::{self, Cone, Triplets};

/// Bounds of u = (ln kp, ln ki) as linear constraints: ln K in [..], ln T1 = u0 - u1 in [..].
pub(super) struct Box2 {
    pub(super) lnk: [f64; 2],
    pub(super) lnt1: [f64; 2],
}

/// A search box in N coordinates, as the SLP of those coordinates sees it.
pub(super) trait Region<const N: usize> {
    /// The rows n·d <= r of the box on x + d.
    fn box_rows(&self, x: [f64; N]) -> Vec<([f64; N], f64)>;
    /// x inside the box, with a rounding `slack`.
    fn contains(&self, x: [f64; N], slack: f64) -> bool;
}

impl Region<2> for Box2 {
    fn box_rows(&self, u: [f64; 2]) -> Vec<([f64; 2], f64)> {
        let t1 = u[0] - u[1];
        vec![
            ([1.0, 0.0], self.lnk[1] - u[0]),
            ([-1.0, 0.0], u[0] - self.lnk[0]),
            ([1.0, -1.0], self.lnt1[1] - t1),
            ([-1.0, 1.0], t1 - self.lnt1[0]),
        ]
    }

    fn contains(&self, u: [f64; 2], slack: f64) -> bool {
        let t1 = u[0] - u[1];
        u[0] >= self.lnk[0] - slack
            && u[0] <= self.lnk[1] + slack
            && t1 >= self.lnt1[0] - slack
            && t1 <= self.lnt1[1] + slack
    }
}

/// The linear model at a point of N coordinates: gradient of the objective, constraint
/// values and gradients.
pub(super) struct Linearization<const N: usize = 2> {
    pub(super) grad_f: [f64; N],
    pub(super) g: Vec<f64>,
    pub(super) grad_g: Vec<[f64; N]>,
}

/// One LP of the sequential-linear-programming step (exactly by `lp2`, or by Clarabel):
/// min ∇f·d + MU Σ s (MU the merit's violation weight)  s.t.  g_i + ∇g_i·d + s_i >= 0, s >= 0, |d_j| <= rho, u + d in the box.
/// Returns d and the predicted merit decrease.
fn lp_step(
    lin: &Linearization,
    u: [f64; 2],
    rho: f64,
    bx: &Box2,
    s: &Settings,
    rec: &mut SearchRecord,
) -> Option<([f64; 2], f64)> {
    let mu = s.constraints.violation_weight;
    let rows = step_rows(u, rho, bx);
    let d = if s.slp.exact_lp {
        let lp = super::lp2::StepLp {
            grad_f: lin.grad_f,
            g: &lin.g,
            grad_g: &lin.grad_g,
            mu,
            rows: &rows,
        };
        rec.convex_solves += 1;
        lp.solve()?
    } else {
        elastic_lp(lin, &rows, mu, &s.slp.lp_limits, rec)?
    };
    Some((d, predicted_decrease(lin, d, mu)))
}

/// The merit decrease the linear model `lin` predicts for the step d (violation weight mu).
pub(super) fn predicted_decrease<const N: usize>(
    lin: &Linearization<N>,
    d: [f64; N],
    mu: f64,
) -> f64 {
    let dot = |a: &[f64; N]| a.iter().zip(&d).map(|(x, y)| x * y).sum::<f64>();
    let viol0: f64 = lin.g.iter().map(|v| (-v).max(0.0)).sum();
    let viol1: f64 = lin
        .g
        .iter()
        .zip(&lin.grad_g)
        .map(|(g, a)| (-(g + dot(a))).max(0.0))
        .sum();
    -dot(&lin.grad_f) + mu * (viol0 - viol1)
}

/// The rows n·d <= r of a step from x: the trust region |d_j| <= rho (+d_j, then -d_j,
/// coordinate by coordinate) and the box on x + d.
pub(super) fn step_rows<const N: usize>(
    x: [f64; N],
    rho: f64,
    region: &impl Region<N>,
) -> Vec<([f64; N], f64)> {
    let mut v = Vec::with_capacity(2 * N + 6);
    for j in 0..N {
        for side in [1.0, -1.0] {
            let mut e = [0.0; N];
            e[j] = side;
            v.push((e, rho));
        }
    }
    v.extend(region.box_rows(x));
    v
}

/// The points of the differences at x: a step h up in each coordinate, down instead where
/// the point up leaves `region` by more than `slack`.
pub(super) fn difference_points<const N: usize>(
    x: [f64; N],
    h: f64,
    slack: f64,
    region: &impl Region<N>,
) -> [[f64; N]; N] {
    std::array::from_fn(|j| {
        let mut up = x;
        up[j] += h;
        if !region.contains(up, slack) {
            up[j] -= 2.0 * h;
        }
        up
    })
}

/// The linear model at x (objective `obj`, constraints `g`) by differences to the points
/// `ups` (`difference_points`), whose merits `value(j)` gives, taken in order; Err(j) at
/// the first point j that is unstable or changes the set of constraints (the constraints
/// are piecewise smooth), the later ones not taken.
pub(super) fn differences<const N: usize>(
    x: [f64; N],
    obj: f64,
    g: &[(crate::spec::Requirement, f64)],
    ups: &[[f64; N]; N],
    mut value: impl FnMut(usize) -> Merit,
) -> Result<Linearization<N>, usize> {
    let mut lin = Linearization {
        grad_f: [0.0; N],
        g: g.iter().map(|x| x.1).collect(),
        grad_g: vec![[0.0; N]; g.len()],
    };
    for (j, up) in ups.iter().enumerate() {
        let (m2, o2, g2) = value(j);
        if m2 >= UNSTABLE_MERIT || g2.len() != g.len() {
            return Err(j);
        }
        let step = up[j] - x[j];
        lin.grad_f[j] = (o2 - obj) / step;
        for i in 0..g.len() {
            lin.grad_g[i][j] = (g2[i].1 - g[i].1) / step;
        }
    }
    Ok(lin)
}

/// The step's LP over the polytope `rows` (n·d <= r) with the elastic slacks as
/// variables, by Clarabel: min ∇f·d + mu Σ s, g_i + ∇g_i·d + s_i >= 0, s >= 0.
pub(super) fn elastic_lp<const N: usize>(
    lin: &Linearization<N>,
    rows: &[([f64; N], f64)],
    mu: f64,
    limits: &crate::util::conic::ConicLimits,
    rec: &mut SearchRecord,
) -> Option<[f64; N]> {
    let m = lin.g.len();
    let n = N + m;
    let mut q = vec![mu; n];
    q[..N].copy_from_slice(&lin.grad_f);
    // Rows of A x <= b.
    let (mut ri, mut ci, mut vv, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut row = 0;
    let mut push = |entries: &mut dyn Iterator<Item = (usize, f64)>, rhs: f64| {
        for (c, v) in entries {
            ri.push(row);
            ci.push(c);
            vv.push(v);
        }
        b.push(rhs);
        row += 1;
    };
    for i in 0..m {
        // -(∇g_i·d) - s_i <= g_i
        let a = lin.grad_g[i];
        push(
            &mut (0..N).map(|j| (j, -a[j])).chain([(N + i, -1.0)]),
            lin.g[i],
        );
        push(&mut [(N + i, -1.0)].into_iter(), 0.0);
    }
    for (a, r) in rows {
        push(&mut (0..N).map(|j| (j, a[j])), *r);
    }
    let a = Triplets {
        nrows: b.len(),
        ncols: n,
        rows: ri,
        cols: ci,
        vals: vv,
    };
    let cones = [Cone::Nonnegative(a.nrows)];
    let sol = conic::solve(&Triplets::zeros(n, n), &q, &a, &b, &cones, limits)?;
    rec.convex_solves += 1;
    rec.clarabel_iterations += sol.iterations as usize;
    if !sol.status.is_solved() {
        return None;
    }
    Some(std::array::from_fn(|j| sol.x[j]))
}

/// Inner problem at fixed T2 from a start u: trust-region SLP with Clarabel LPs.
pub(super) fn solve_inner(
    ev: &mut Evaluator,
    t2: f64,
    start: [f64; 2],
    bx: &Box2,
    rec: &mut SearchRecord,
) -> ([f64; 2], f64) {
    let mut u = start;
    let (mut merit, mut obj, mut g) = ev.merit(u, t2);
    let s = ev.settings;
    let sl = &s.slp;
    let mut rho = sl.initial_trust_radius;
    // The linearization at u, kept across a rejected step (u unchanged): the finite
    // differences would recompute the same values. Not when the evaluator carries warm
    // root starts from one evaluation to the next (damping, decay, overshoot): there the
    // sequence of evaluations is part of the result's last digits.
    let reuse = !ev.carries_warm_state();
    let mut kept: Option<Linearization> = None;
    for _ in 0..sl.max_steps {
        if rho < sl.min_trust_radius {
            break;
        }
        let lin = match kept.take() {
            Some(lin) => lin,
            None => match linearize(ev, u, t2, obj, &g, bx) {
                Some(lin) if merit < UNSTABLE_MERIT => lin,
                _ => break,
            },
        };
        let Some((d, pred)) = lp_step(&lin, u, rho, bx, s, rec) else {
            break;
        };
        if pred <= sl.min_predicted_decrease {
            break;
        }
        let trial = [u[0] + d[0], u[1] + d[1]];
        let (m1, o1, g1) = ev.merit(trial, t2);
        let actual = merit - m1;
        if actual > sl.accept_ratio * pred {
            u = trial;
            merit = m1;
            obj = o1;
            g = g1;
            if actual > sl.expand_ratio * pred {
                rho = (rho * sl.expand_factor).min(sl.max_trust_radius);
            }
        } else {
            rho *= sl.shrink_factor;
            if reuse {
                kept = Some(lin);
            }
        }
    }
    (u, merit)
}

/// Forward differences in u of the objective and the constraints at u (backward where the
/// forward point leaves the box); None when a differenced point is unstable or changes the
/// set of constraints.
fn linearize(
    ev: &mut Evaluator,
    u: [f64; 2],
    t2: f64,
    obj: f64,
    g: &[(crate::spec::Requirement, f64)],
    bx: &Box2,
) -> Option<Linearization> {
    let sl = &ev.settings.slp;
    let ups = difference_points(u, sl.difference_step, sl.box_slack, bx);
    // Both differenced points at once (in parallel: `batch`), unless the evaluations carry
    // warm state: then one after the other, the second only if the first is usable.
    let mut both = if ev.carries_warm_state() {
        Vec::new()
    } else {
        ev.merits(&ups.map(|up| (up, t2)))
    }
    .into_iter();
    let lin = differences(u, obj, g, &ups, |j| {
        both.next().unwrap_or_else(|| ev.merit(ups[j], t2))
    });
    if lin.is_err() {
        // The record counts the evaluations the method needs: not the second point's,
        // evaluated alongside the first but unused.
        ev.evaluations -= both.len();
    }
    lin.ok()
}
