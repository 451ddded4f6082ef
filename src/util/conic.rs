//! The one call into Clarabel: minimize ½xᵀPx + qᵀx subject to b - Ax in a product of
//! cones. The synthesis LPs and the compensator SOCPs state their problems as triplets and
//! cones here, each with its own limits, and read back a typed status.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT,
    SecondOrderConeT, SolverStatus, SupportedConeT,
};

/// A sparse matrix as (row, column, value) triplets; repeated entries add up.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Triplets {
    pub nrows: usize,
    pub ncols: usize,
    pub rows: Vec<usize>,
    pub cols: Vec<usize>,
    pub vals: Vec<f64>,
}

impl Triplets {
    /// The all-zero nrows × ncols matrix (a linear objective: P = 0).
    pub fn zeros(nrows: usize, ncols: usize) -> Self {
        Self {
            nrows,
            ncols,
            ..Self::default()
        }
    }

    fn to_csc(&self) -> CscMatrix<f64> {
        if self.vals.is_empty() {
            CscMatrix::zeros((self.nrows, self.ncols))
        } else {
            CscMatrix::new_from_triplets(
                self.nrows,
                self.ncols,
                self.rows.clone(),
                self.cols.clone(),
                self.vals.clone(),
            )
        }
    }
}

/// One cone of the constraint s = b - Ax, over the next `n` rows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cone {
    /// s >= 0 elementwise.
    Nonnegative(usize),
    /// s₀ >= |(s₁, …, s_{n-1})|.
    SecondOrder(usize),
}

/// The interior-point method's limits. Tolerances left at Clarabel's defaults unless a
/// caller has a reason to change them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConicLimits {
    pub max_iter: u32,
    /// Absolute duality-gap tolerance.
    pub tol_gap_abs: f64,
    /// Relative duality-gap tolerance.
    pub tol_gap_rel: f64,
    /// Primal and dual feasibility tolerance.
    pub tol_feas: f64,
}

impl ConicLimits {
    /// `max_iter` iterations, Clarabel's default tolerances.
    pub fn with_max_iter(max_iter: u32) -> Self {
        let d = DefaultSettings::<f64>::default();
        Self {
            max_iter,
            tol_gap_abs: d.tol_gap_abs,
            tol_gap_rel: d.tol_gap_rel,
            tol_feas: d.tol_feas,
        }
    }
}

/// How the solve ended (Clarabel's statuses).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConicStatus {
    Solved,
    /// Solved to reduced accuracy.
    AlmostSolved,
    PrimalInfeasible,
    DualInfeasible,
    AlmostPrimalInfeasible,
    AlmostDualInfeasible,
    MaxIterations,
    MaxTime,
    NumericalError,
    InsufficientProgress,
    /// Not solved, or ended by a callback.
    Unsolved,
}

impl ConicStatus {
    /// A usable solution: solved, to full or reduced accuracy.
    pub fn is_solved(self) -> bool {
        matches!(self, ConicStatus::Solved | ConicStatus::AlmostSolved)
    }

    fn from_clarabel(s: SolverStatus) -> Self {
        match s {
            SolverStatus::Solved => ConicStatus::Solved,
            SolverStatus::AlmostSolved => ConicStatus::AlmostSolved,
            SolverStatus::PrimalInfeasible => ConicStatus::PrimalInfeasible,
            SolverStatus::DualInfeasible => ConicStatus::DualInfeasible,
            SolverStatus::AlmostPrimalInfeasible => ConicStatus::AlmostPrimalInfeasible,
            SolverStatus::AlmostDualInfeasible => ConicStatus::AlmostDualInfeasible,
            SolverStatus::MaxIterations => ConicStatus::MaxIterations,
            SolverStatus::MaxTime => ConicStatus::MaxTime,
            SolverStatus::NumericalError => ConicStatus::NumericalError,
            SolverStatus::InsufficientProgress => ConicStatus::InsufficientProgress,
            SolverStatus::Unsolved | SolverStatus::CallbackTerminated => ConicStatus::Unsolved,
        }
    }
}

/// The end of one solve.
#[derive(Debug, Clone, PartialEq)]
pub struct ConicSolution {
    pub status: ConicStatus,
    /// The primal solution x (meaningful when `status.is_solved()`).
    pub x: Vec<f64>,
    /// The dual z of the cone rows (meaningful when solved): Px + q + Aᵀz = 0, so for an
    /// LP z_i = -∂(optimal value)/∂b_i, the Lagrange multiplier of row i (what relaxing
    /// that row's right-hand side is worth).
    pub z: Vec<f64>,
    /// Interior-point iterations taken.
    pub iterations: u32,
}

/// Solve min ½xᵀPx + qᵀx s.t. b - Ax ∈ cones. None when Clarabel rejects the problem data
/// or the settings (no solve was run).
pub fn solve(
    p: &Triplets,
    q: &[f64],
    a: &Triplets,
    b: &[f64],
    cones: &[Cone],
    limits: &ConicLimits,
) -> Option<ConicSolution> {
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .max_iter(limits.max_iter)
        .tol_gap_abs(limits.tol_gap_abs)
        .tol_gap_rel(limits.tol_gap_rel)
        .tol_feas(limits.tol_feas)
        .build()
        .ok()?;
    let cones: Vec<SupportedConeT<f64>> = cones
        .iter()
        .map(|c| match *c {
            Cone::Nonnegative(n) => NonnegativeConeT(n),
            Cone::SecondOrder(n) => SecondOrderConeT(n),
        })
        .collect();
    let mut solver = DefaultSolver::new(&p.to_csc(), q, &a.to_csc(), b, &cones, settings).ok()?;
    solver.solve();
    Some(ConicSolution {
        status: ConicStatus::from_clarabel(solver.solution.status),
        x: solver.solution.x.clone(),
        z: solver.solution.z.clone(),
        iterations: solver.solution.iterations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// min -x0 - 2 x1 s.t. x0 + x1 <= 4, x1 <= 3, x >= 0: optimum (1, 3), value -7. By hand
    /// the multipliers are 1 on x0 + x1 <= 4 and 1 on x1 <= 3 (−q = 1·(1,1) + 1·(0,1)), 0
    /// on x >= 0; and relaxing the first row by 0.5 lowers the value by 0.5.
    #[test]
    fn duals_are_the_multipliers() {
        let a = Triplets {
            nrows: 4,
            ncols: 2,
            rows: vec![0, 0, 1, 2, 3],
            cols: vec![0, 1, 1, 0, 1],
            vals: vec![1.0, 1.0, 1.0, -1.0, -1.0],
        };
        let lim = ConicLimits::with_max_iter(100);
        let q = [-1.0, -2.0];
        let solve_b = |b: &[f64]| {
            solve(
                &Triplets::zeros(2, 2),
                &q,
                &a,
                b,
                &[Cone::Nonnegative(4)],
                &lim,
            )
            .unwrap()
        };
        let s = solve_b(&[4.0, 3.0, 0.0, 0.0]);
        assert!(s.status.is_solved());
        for (got, want) in s.z.iter().zip([1.0, 1.0, 0.0, 0.0]) {
            assert!((got - want).abs() < 1e-6, "{:?}", s.z);
        }
        let value = |s: &ConicSolution| q[0] * s.x[0] + q[1] * s.x[1];
        let relaxed = solve_b(&[4.5, 3.0, 0.0, 0.0]);
        assert!((value(&relaxed) - value(&s) + 0.5 * s.z[0]).abs() < 1e-6);
    }
}
