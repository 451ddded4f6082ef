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
        iterations: solver.solution.iterations,
    })
}
