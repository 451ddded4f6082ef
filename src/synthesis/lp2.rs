//! The SLP step's LP solved exactly: two variables d, the elastic slacks eliminated. With
//! s_i = max(0, -(g_i + ∇g_i·d)) the LP min ∇f·d + MU Σ s is the convex piecewise-linear
//! φ(d) = ∇f·d + MU Σ max(0, -(g_i + ∇g_i·d)) over the polygon P of the trust region and
//! the search box. φ is linear on each cell of P cut by the lines g_i + ∇g_i·d = 0, so its
//! minimum over P is at a vertex of that subdivision: the intersection of two lines (edges
//! of P, breakpoint lines) inside P. Enumerating them (a few dozen 2×2 solves) replaces an
//! interior-point solve that costs a thousand times more; `tests` checks the optimal value
//! against Clarabel's.

/// A line n·d = r, as an edge of P (n·d <= r) or a breakpoint of φ.
#[derive(Debug, Clone, Copy)]
struct Line {
    n: [f64; 2],
    r: f64,
}

/// The data of the step's LP: objective gradient, constraint values and gradients, and the
/// rows n·d <= r of the polygon P.
pub(super) struct StepLp<'a> {
    pub(super) grad_f: [f64; 2],
    pub(super) g: &'a [f64],
    pub(super) grad_g: &'a [[f64; 2]],
    pub(super) mu: f64,
    pub(super) rows: &'a [([f64; 2], f64)],
}

impl StepLp<'_> {
    /// φ(d).
    pub(super) fn value(&self, d: [f64; 2]) -> f64 {
        let pen: f64 = self
            .g
            .iter()
            .zip(self.grad_g)
            .map(|(&g, a)| (-(g + a[0] * d[0] + a[1] * d[1])).max(0.0))
            .sum();
        self.grad_f[0] * d[0] + self.grad_f[1] * d[1] + self.mu * pen
    }

    /// In P, with a relative rounding allowance.
    fn inside(&self, d: [f64; 2]) -> bool {
        self.rows.iter().all(|&(n, r)| {
            let lhs = n[0] * d[0] + n[1] * d[1];
            lhs <= r + INSIDE_TOL * (1.0 + r.abs() + (n[0] * d[0]).abs() + (n[1] * d[1]).abs())
        })
    }

    /// The minimizer of φ over P (among values equal to rounding, the shortest step); None when P is empty.
    pub(super) fn solve(&self) -> Option<[f64; 2]> {
        let mut lines: Vec<Line> = self.rows.iter().map(|&(n, r)| Line { n, r }).collect();
        for (&g, a) in self.g.iter().zip(self.grad_g) {
            if a[0] != 0.0 || a[1] != 0.0 {
                lines.push(Line { n: *a, r: -g });
            }
        }
        let mut best: Option<([f64; 2], f64)> = None;
        for (i, l1) in lines.iter().enumerate() {
            for l2 in &lines[i + 1..] {
                let Some(d) = intersect(l1, l2) else {
                    continue;
                };
                if !self.inside(d) {
                    continue;
                }
                let v = self.value(d);
                let better = match best {
                    None => true,
                    Some((b, bv)) => {
                        let tie = TIE_TOL * (1.0 + bv.abs());
                        v < bv - tie
                            || (v <= bv + tie
                                && d[0] * d[0] + d[1] * d[1] < b[0] * b[0] + b[1] * b[1])
                    }
                };
                if better {
                    best = Some((d, v));
                }
            }
        }
        best.map(|b| b.0)
    }
}

/// Below this |det| relative to the rows' norms, two lines are parallel.
const PARALLEL_TOL: f64 = 1e-12;
/// Values of φ this close (relative) are a tie, broken by the shorter step.
const TIE_TOL: f64 = 1e-12;
/// Rounding allowance of a vertex on P's edges.
const INSIDE_TOL: f64 = 1e-12;

/// The intersection of two lines by Cramer's rule; None when (nearly) parallel.
fn intersect(a: &Line, b: &Line) -> Option<[f64; 2]> {
    let det = a.n[0] * b.n[1] - a.n[1] * b.n[0];
    let scale_sq = (a.n[0] * a.n[0] + a.n[1] * a.n[1]) * (b.n[0] * b.n[0] + b.n[1] * b.n[1]);
    if !(det * det > PARALLEL_TOL * PARALLEL_TOL * scale_sq) {
        return None;
    }
    Some([
        (a.r * b.n[1] - a.n[1] * b.r) / det,
        (a.n[0] * b.r - a.r * b.n[0]) / det,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synthesis::slp::{elastic_lp, Linearization};
    use crate::synthesis::SearchRecord;
    use crate::util::conic::ConicLimits;
    use crate::util::rng::SplitMix64;

    /// Random step LPs (trust region and a box corner, 1 to 7 constraints, some violated):
    /// the enumerated vertex is in P and its value equals that of the same LP with the
    /// slacks as variables, by Clarabel (`slp::elastic_lp`, the step's LP with `exact_lp`
    /// off).
    #[test]
    fn vertex_enumeration_matches_clarabel() {
        let mut rng = SplitMix64::new(7);
        let mut u = |lo: f64, hi: f64| lo + (hi - lo) * rng.uniform_open0();
        for case in 0..300 {
            let rho = u(1e-3, 1.0);
            let m = 1 + case % 7;
            let g: Vec<f64> = (0..m).map(|_| u(-1.0, 1.0)).collect();
            let grad_g: Vec<[f64; 2]> = (0..m).map(|_| [u(-5.0, 5.0), u(-5.0, 5.0)]).collect();
            let rows = vec![
                ([1.0, 0.0], rho),
                ([-1.0, 0.0], rho),
                ([0.0, 1.0], rho),
                ([0.0, -1.0], rho),
                ([1.0, 0.0], u(0.0, 2.0)),
                ([-1.0, 0.0], u(0.0, 2.0)),
                ([1.0, -1.0], u(0.0, 2.0)),
                ([-1.0, 1.0], u(0.0, 2.0)),
            ];
            let lp = StepLp {
                grad_f: [u(-2.0, 2.0), u(-2.0, 2.0)],
                g: &g,
                grad_g: &grad_g,
                mu: 100.0,
                rows: &rows,
            };
            let d = lp.solve().expect("P holds d = 0");
            assert!(lp.inside(d));
            let lin = Linearization {
                grad_f: lp.grad_f,
                g: g.clone(),
                grad_g: grad_g.clone(),
            };
            let lim = ConicLimits::with_max_iter(200);
            let mut rec = SearchRecord::default();
            let dc = elastic_lp(&lin, &rows, lp.mu, &lim, &mut rec).expect("solved");
            let want = lp.value(dc);
            let got = lp.value(d);
            assert!(
                (got - want).abs() <= 1e-6 * (1.0 + want.abs()),
                "case {case}: {got} vs {want}"
            );
        }
    }

    /// By hand: min -d0 - d1 over |d| <= 1 with the constraint 0.5 - d0 >= 0 (weight 100):
    /// the optimum is d = (0.5, 1), value -1.5; an empty P gives None.
    #[test]
    fn by_hand() {
        let rows = [
            ([1.0, 0.0], 1.0),
            ([-1.0, 0.0], 1.0),
            ([0.0, 1.0], 1.0),
            ([0.0, -1.0], 1.0),
        ];
        let lp = StepLp {
            grad_f: [-1.0, -1.0],
            g: &[0.5],
            grad_g: &[[-1.0, 0.0]],
            mu: 100.0,
            rows: &rows,
        };
        let d = lp.solve().unwrap();
        assert!(
            (d[0] - 0.5).abs() < 1e-15 && (d[1] - 1.0).abs() < 1e-15,
            "{d:?}"
        );
        let empty = [([1.0, 0.0], -1.0), ([-1.0, 0.0], -1.0)];
        let lp = StepLp { rows: &empty, ..lp };
        assert_eq!(lp.solve(), None);
    }
}
