//! The sampled search's local step: sequential linear programming on the exact sampled
//! verifier's figures. At a point u (the parameters' coordinates) the objective and every
//! requirement's normalized constraint (the requirement table's own `Gridded::constraint`,
//! g >= 0 met) are differenced forward in each coordinate; the linearization with a
//! trust region and elastic slacks is an LP (Clarabel), and its step is kept when it
//! lowers the merit φ = objective + MU·Σ violations, as in a trust-region method. A
//! constrained optimum sits on a vertex of its active constraints, which such steps reach
//! in a few iterations where a simplex search creeps along the boundary.

use super::Synthesis;
use crate::spec::{Requirement, Spec};
use crate::util::conic::{self, Cone, ConicLimits, Triplets};
use crate::verify::checks::Kind;

/// Weight of the violations in the merit, per unit normalized constraint, against the
/// objective normalized to 1 at the start.
const MU: f64 = 10.0;
/// Forward-difference step in the coordinates (ln of a parameter): large enough that the
/// discrete step response's settling time, a whole number of samples, moves.
const DIFF_STEP: f64 = 0.01;
/// Trust region: start, largest, and the radius below which the search stops.
const TRUST: [f64; 3] = [0.2, 0.5, 1e-4];
/// Iterations (each n + 1 evaluations).
pub(super) const MAX_ITERS: usize = 30;

/// The figures of one point: the objective (signed to be minimized) and the constraints
/// (g >= 0 met), or None where the sampled loop cannot be judged.
#[derive(Debug, Clone)]
struct Figures {
    objective: f64,
    g: Vec<f64>,
}

/// The constraints of a judged design: one per check, g >= 0 met, scaled by the
/// requirement's row (stability: max Re p per 10 1/s).
fn figures(spec: &Spec, d: &Synthesis) -> Figures {
    let sign = super::sensitivity::objective_sign(spec.objective);
    let g = d
        .checks
        .iter()
        .map(|c| {
            let Some(x) = c.value.filter(|x| x.is_finite()) else {
                return if c.met { 1.0 } else { -1.0 };
            };
            let row = c.requirement.row();
            row.gridded
                .constraint(x, c.limit, 0.0, 0.0, row.scale)
                .unwrap_or_else(|| {
                    let scale = if c.requirement == Requirement::Stable {
                        10.0
                    } else {
                        c.limit.abs().max(1.0)
                    };
                    match c.kind() {
                        Kind::Min => (x - c.limit) / scale,
                        Kind::Max => (c.limit - x) / scale,
                    }
                })
        })
        .collect();
    let objective = sign * d.objective_value;
    Figures {
        objective: if objective.is_finite() {
            objective
        } else {
            1e6
        },
        g,
    }
}

fn merit(f: &Figures, norm: f64) -> f64 {
    f.objective / norm + MU * f.g.iter().map(|g| (-g).max(0.0)).sum::<f64>()
}

/// The LP step d from u: min ∇f·d/norm + MU·Σt s.t. g + ∇g·d + t >= 0, t >= 0, |d| <= r,
/// lo <= u + d <= hi. None when the LP is not solved.
fn lp_step(
    f: &Figures,
    grad: &[Figures],
    norm: f64,
    u: &[f64],
    bounds: &[[f64; 2]],
    r: f64,
) -> Option<Vec<f64>> {
    let (n, m) = (u.len(), f.g.len());
    let mut a = Triplets::zeros(m + m + 2 * n, n + m);
    let mut b = Vec::with_capacity(2 * m + 2 * n);
    let mut q = vec![0.0; n + m];
    for (qj, gj) in q.iter_mut().zip(grad) {
        *qj = (gj.objective - f.objective) / DIFF_STEP / norm;
    }
    // −(∇g·d) − t <= g
    for i in 0..m {
        for (j, gj) in grad.iter().enumerate() {
            let dg = (gj.g[i] - f.g[i]) / DIFF_STEP;
            a.rows.push(i);
            a.cols.push(j);
            a.vals.push(-dg);
        }
        a.rows.push(i);
        a.cols.push(n + i);
        a.vals.push(-1.0);
        b.push(f.g[i]);
        q[n + i] = MU;
    }
    // −t <= 0
    for i in 0..m {
        a.rows.push(m + i);
        a.cols.push(n + i);
        a.vals.push(-1.0);
        b.push(0.0);
    }
    // d <= min(r, hi − u), −d <= min(r, u − lo)
    for j in 0..n {
        for (k, s) in [1.0, -1.0].into_iter().enumerate() {
            a.rows.push(2 * m + 2 * j + k);
            a.cols.push(j);
            a.vals.push(s);
            let room = if s > 0.0 {
                bounds[j][1] - u[j]
            } else {
                u[j] - bounds[j][0]
            };
            b.push(r.min(room.max(0.0)));
        }
    }
    let sol = conic::solve(
        &Triplets::zeros(n + m, n + m),
        &q,
        &a,
        &b,
        &[Cone::Nonnegative(2 * m + 2 * n)],
        &ConicLimits::with_max_iter(100),
    )?;
    sol.status.is_solved().then(|| sol.x[..n].to_vec())
}

/// Trust-region SLP from u0 within `bounds` (per coordinate), every point judged by
/// `judge` (which keeps the best design it has seen); the difference points of each
/// linearization, independent, handed to `prefetch` first (which may judge them ahead, in
/// parallel). Returns the convex solves made.
pub(super) fn refine(
    spec: &Spec,
    u0: &[f64],
    bounds: &[[f64; 2]],
    judge: &dyn Fn(&[f64]) -> Option<Synthesis>,
    prefetch: &dyn Fn(&[Vec<f64>]),
) -> usize {
    let n = u0.len();
    let eval = |u: &[f64]| judge(u).map(|d| figures(spec, &d));
    let Some(mut f) = eval(u0) else {
        return 0;
    };
    let norm = f.objective.abs().max(1e-9);
    let mut u = u0.to_vec();
    let mut r = TRUST[0];
    let mut solves = 0;
    for _ in 0..MAX_ITERS {
        // Difference inward at an upper bound.
        let steps: Vec<(Vec<f64>, f64)> = (0..n)
            .map(|j| {
                let mut v = u.clone();
                let h = if v[j] + DIFF_STEP > bounds[j][1] {
                    -DIFF_STEP
                } else {
                    DIFF_STEP
                };
                v[j] += h;
                (v, h)
            })
            .collect();
        prefetch(&steps.iter().map(|(v, _)| v.clone()).collect::<Vec<_>>());
        let mut grad = Vec::with_capacity(n);
        for (v, h) in steps {
            let Some(mut fj) = eval(&v) else {
                return solves;
            };
            if h < 0.0 {
                // as a forward difference: f + (f − f(u − h))
                fj.objective = 2.0 * f.objective - fj.objective;
                for (gj, g) in fj.g.iter_mut().zip(&f.g) {
                    *gj = 2.0 * g - *gj;
                }
            }
            grad.push(fj);
        }
        solves += 1;
        let Some(d) = lp_step(&f, &grad, norm, &u, bounds, r) else {
            return solves;
        };
        let step: Vec<f64> = u.iter().zip(&d).map(|(a, b)| a + b).collect();
        let accepted = eval(&step).filter(|fs| merit(fs, norm) < merit(&f, norm) - 1e-12);
        match accepted {
            Some(fs) => {
                let big = d.iter().any(|x| x.abs() > 0.5 * r);
                u = step;
                f = fs;
                if big {
                    r = (2.0 * r).min(TRUST[1]);
                }
            }
            None => r *= 0.25,
        }
        if r < TRUST[2] {
            break;
        }
    }
    solves
}
