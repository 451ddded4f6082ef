//! Weighted nonlinear least squares of the identifiable parameters (log scale) to the
//! observed currents: Levenberg-Marquardt on nalgebra with a central-difference Jacobian.
//!
//! Why not argmin: its Gauss-Newton solver has no damping and its trust-region solvers
//! want the problem as gradient/Hessian operators; five parameters and a few dozen
//! residuals make a small LM (Marquardt's diagonal scaling) shorter than the adapter, and
//! the covariance needs the Jacobian at the optimum anyway.

use super::{t95, Identifiable, Observation, PARAM_NAMES};
use crate::model::Controller;
use nalgebra::{DMatrix, DVector, SMatrix};
use num_complex::Complex64;

/// The result of [`fit`].
#[derive(Debug, Clone, PartialEq)]
pub struct CalibrationFit {
    /// The fitted parameters.
    pub params: Identifiable,
    /// Natural logarithms of the parameters (order of `PARAM_NAMES`).
    pub log_params: [f64; 5],
    /// Covariance of `log_params`: (JᵀWJ)⁻¹ scaled by the reduced χ².
    pub cov_log: SMatrix<f64, 5, 5>,
    /// Weighted sum of squared residuals at the optimum.
    pub chi2: f64,
    /// Real residuals (2 per current and test) minus 5.
    pub dof: usize,
    /// Per observation and channel, (measured − model)/σ (real and imaginary parts).
    pub normalized_residuals: Vec<[Complex64; 2]>,
    pub iterations: usize,
    /// Singular values of the weighted Jacobian ∂r/∂ln p at the optimum, descending.
    pub singular_values: [f64; 5],
    /// Unit right singular vector of the smallest one: the combination of `log_params` the
    /// tests determine least (order of `PARAM_NAMES`).
    pub weakest_direction: [f64; 5],
    /// The Gauss-Newton step still left at the optimum, the largest over the parameters of
    /// |δ ln p_i| in standard errors at the stated σ (sqrt((JᵀWJ)⁻¹_ii)): ≈ 0 when the fit
    /// has converged.
    pub step_in_sigma: f64,
}

impl CalibrationFit {
    pub fn chi2_per_dof(&self) -> f64 {
        self.chi2 / self.dof as f64
    }
    /// Standard error of log parameter `i` (= relative standard error of the parameter).
    pub fn sigma_log(&self, i: usize) -> f64 {
        self.cov_log[(i, i)].max(0.0).sqrt()
    }
    /// 95 % interval of parameter `i`: exp(ln p ± t₀.₉₇₅(dof)·σ_ln p).
    pub fn ci95(&self, i: usize) -> [f64; 2] {
        self.ci95_of(&unit_vector(i), self.log_params[i])
    }
    /// 95 % interval of a derived quantity q with ln q = cᵀ·ln p + ln_q_offset (any
    /// product of powers of the parameters times a known constant): its value and interval.
    pub fn derived(&self, c: &[f64; 5], ln_q_offset: f64) -> (f64, [f64; 2]) {
        let ln_q = ln_q_offset + (0..5).map(|i| c[i] * self.log_params[i]).sum::<f64>();
        (ln_q.exp(), self.ci95_of(c, ln_q))
    }
    fn ci95_of(&self, c: &[f64; 5], ln_q: f64) -> [f64; 2] {
        let cv = nalgebra::SVector::<f64, 5>::from_column_slice(c);
        let var = (cv.transpose() * self.cov_log * cv)[(0, 0)].max(0.0);
        let half = t95(self.dof as f64) * var.sqrt();
        [(ln_q - half).exp(), (ln_q + half).exp()]
    }
}

fn unit_vector(i: usize) -> [f64; 5] {
    let mut c = [0.0; 5];
    c[i] = 1.0;
    c
}

/// Why a fit failed.
#[derive(Debug, Clone, PartialEq)]
pub enum FitError {
    /// Fewer real residuals than parameters + 1.
    TooFewTests { residuals: usize },
    /// A response or sigma is not finite, or a sigma is not positive.
    BadData { index: usize },
    /// The Jacobian has a zero singular value at the optimum: the tests do not determine
    /// the combination `direction` of the log parameters (order of `PARAM_NAMES`).
    Singular { direction: [f64; 5] },
}

/// The largest component of a direction in log-parameter space and the direction as text,
/// e.g. `0.71·ln A_over_H − 0.70·ln K_x_over_H` (components below 0.1 left out).
pub fn direction_text(d: &[f64; 5]) -> (usize, String) {
    let mut main = 0;
    for i in 1..5 {
        if d[i].abs() > d[main].abs() {
            main = i;
        }
    }
    let sign = if d[main] < 0.0 { -1.0 } else { 1.0 };
    let mut s = String::new();
    for i in 0..5 {
        let c = sign * d[i];
        if c.abs() < 0.1 {
            continue;
        }
        if s.is_empty() {
            s += &format!("{c:.2}·ln {}", PARAM_NAMES[i]);
        } else {
            let op = if c < 0.0 { '−' } else { '+' };
            s += &format!(" {op} {:.2}·ln {}", c.abs(), PARAM_NAMES[i]);
        }
    }
    (main, s)
}

impl std::fmt::Display for FitError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::TooFewTests { residuals } => write!(
                f,
                "{residuals} real residuals for 5 parameters: at least 2 tests are needed"
            ),
            Self::BadData { index } => {
                write!(
                    f,
                    "test {}: response or uncertainty not finite/positive",
                    index + 1
                )
            }
            Self::Singular { direction } => {
                let (i, text) = direction_text(direction);
                write!(
                    f,
                    "{} cannot be identified: the tests do not determine it (the Jacobian of \
                     the fit is singular; undetermined combination {text})",
                    PARAM_NAMES[i]
                )
            }
        }
    }
}

impl std::error::Error for FitError {}

/// Weighted residuals r = (measured − model)/σ, real and imaginary parts of each channel.
fn residuals(obs: &[Observation], p: &[f64; 5], shape: &Controller) -> DVector<f64> {
    let ul = Identifiable::from_log(p).representative(shape);
    let mut r = DVector::zeros(4 * obs.len());
    for (k, o) in obs.iter().enumerate() {
        let s = Complex64::new(0.0, std::f64::consts::TAU * o.freq_hz);
        let j = ul.current_response(s);
        for ch in 0..2 {
            let d = (o.response[ch] - j[ch][o.axis.index()]) / o.sigma[ch];
            r[4 * k + 2 * ch] = d.re;
            r[4 * k + 2 * ch + 1] = d.im;
        }
    }
    r
}

/// Central-difference Jacobian of [`residuals`] in the log parameters (step 1e-6: the
/// truncation error of a relative step h is O(h²) = 1e-12).
fn jacobian(obs: &[Observation], p: &[f64; 5], shape: &Controller) -> DMatrix<f64> {
    let h = 1e-6;
    let mut jac = DMatrix::zeros(4 * obs.len(), 5);
    for i in 0..5 {
        let (mut a, mut b) = (*p, *p);
        a[i] += h;
        b[i] -= h;
        let d = (residuals(obs, &a, shape) - residuals(obs, &b, shape)) / (2.0 * h);
        jac.set_column(i, &d);
    }
    jac
}

/// Iterations of [`fit`] at most.
pub const MAX_ITERATIONS: usize = 200;

/// Fit the identifiable parameters to `obs` from `initial` (e.g. the nominal unit), the
/// loop's T1, T2 known (the design's). Levenberg-Marquardt: (JᵀJ + λ·diag JᵀJ) δ = −Jᵀr,
/// λ ÷ 10 on a decrease of χ², × 10 otherwise; stops when the relative decrease of χ² is
/// below 1e-14 and the step below 1e-12 in log scale, or after [`MAX_ITERATIONS`]. The
/// covariance and the diagnostics (singular values, step left) come from the SVD of the
/// Jacobian at the optimum; whether they allow a report is `judge`'s.
pub fn fit(
    obs: &[Observation],
    initial: &Identifiable,
    shape: &Controller,
) -> Result<CalibrationFit, FitError> {
    fit_with(obs, initial, shape, MAX_ITERATIONS)
}

/// Enough residuals for the five parameters, and every response, sigma and frequency
/// usable.
fn check_data(obs: &[Observation]) -> Result<(), FitError> {
    let m = 4 * obs.len();
    if m < 6 {
        return Err(FitError::TooFewTests { residuals: m });
    }
    for (i, o) in obs.iter().enumerate() {
        let ok = (0..2).all(|c| {
            o.response[c].re.is_finite()
                && o.response[c].im.is_finite()
                && o.sigma[c].is_finite()
                && o.sigma[c] > 0.0
        });
        if !ok || !(o.freq_hz > 0.0) {
            return Err(FitError::BadData { index: i });
        }
    }
    Ok(())
}

/// Levenberg-Marquardt from the log parameters `p0`: (log parameters, weighted residuals,
/// χ², iterations) where no step lowers χ² or the step left is negligible.
fn minimize(
    obs: &[Observation],
    p0: [f64; 5],
    shape: &Controller,
    max_iterations: usize,
) -> ([f64; 5], DVector<f64>, f64, usize) {
    let mut p = p0;
    let mut r = residuals(obs, &p, shape);
    let mut chi2 = r.norm_squared();
    let mut lambda = 1e-3;
    let mut iterations = 0;
    while iterations < max_iterations {
        iterations += 1;
        let jac = jacobian(obs, &p, shape);
        let jtj = jac.transpose() * &jac;
        let g = jac.transpose() * &r;
        let mut improved = false;
        let mut small_step = false;
        for _ in 0..30 {
            let mut a = jtj.clone();
            for i in 0..5 {
                a[(i, i)] += lambda * jtj[(i, i)].max(1e-300);
            }
            let Some(delta) = a.lu().solve(&(-&g)) else {
                lambda *= 10.0;
                continue;
            };
            let mut q = p;
            for i in 0..5 {
                q[i] += delta[i];
            }
            let rq = residuals(obs, &q, shape);
            let chi2_q = rq.norm_squared();
            if chi2_q.is_finite() && chi2_q <= chi2 {
                let rel = (chi2 - chi2_q) / chi2.max(1e-300);
                small_step = delta.amax() < 1e-12 || rel < 1e-14;
                p = q;
                r = rq;
                chi2 = chi2_q;
                lambda = (lambda / 10.0).max(1e-12);
                improved = true;
                break;
            }
            lambda *= 10.0;
        }
        if !improved || small_step {
            break;
        }
    }
    (p, r, chi2, iterations)
}

/// [`fit`] with at most `max_iterations` iterations.
pub fn fit_with(
    obs: &[Observation],
    initial: &Identifiable,
    shape: &Controller,
    max_iterations: usize,
) -> Result<CalibrationFit, FitError> {
    check_data(obs)?;
    let m = 4 * obs.len();
    let (p, r, chi2, iterations) = minimize(obs, initial.to_log(), shape, max_iterations);
    let jac = jacobian(obs, &p, shape);
    let dof = m - 5;
    let s2 = chi2 / dof as f64;
    let jtj = jac.transpose() * &jac;
    let svd = jac.svd(true, true);
    let (Some(u), Some(v_t)) = (svd.u.as_ref(), svd.v_t.as_ref()) else {
        return Err(FitError::Singular {
            direction: [0.0; 5],
        });
    };
    let mut order: Vec<usize> = (0..5).collect();
    order.sort_by(|&a, &b| svd.singular_values[b].total_cmp(&svd.singular_values[a]));
    let singular_values = [0, 1, 2, 3, 4].map(|k| svd.singular_values[order[k]]);
    let weakest = order[4];
    let weakest_direction = [0, 1, 2, 3, 4].map(|i| v_t[(weakest, i)]);
    if !(singular_values[4] > 0.0 && singular_values.iter().all(|x| x.is_finite())) {
        return Err(FitError::Singular {
            direction: weakest_direction,
        });
    }
    // the covariance from JᵀJ by LU (the SVD's V diag(1/s²) Vᵀ differs in the last bits)
    let Some(inv) = jtj.try_inverse() else {
        return Err(FitError::Singular {
            direction: weakest_direction,
        });
    };
    let inv = SMatrix::<f64, 5, 5>::from_fn(|i, j| inv[(i, j)]);
    // the Gauss-Newton step −V diag(1/s) Uᵀ r
    let utr = u.transpose() * &r;
    let step = [0, 1, 2, 3, 4].map(|i| {
        -(0..5)
            .map(|k| v_t[(k, i)] * utr[k] / svd.singular_values[k])
            .sum::<f64>()
    });
    let step_in_sigma = (0..5)
        .map(|i| step[i].abs() / inv[(i, i)].sqrt())
        .fold(0.0, f64::max);
    let cov_log = inv * s2;
    let normalized_residuals = (0..obs.len())
        .map(|k| [0, 1].map(|c| Complex64::new(r[4 * k + 2 * c], r[4 * k + 2 * c + 1])))
        .collect();
    Ok(CalibrationFit {
        params: Identifiable::from_log(&p),
        log_params: p,
        cov_log,
        chi2,
        dof,
        normalized_residuals,
        iterations,
        singular_values,
        weakest_direction,
        step_in_sigma,
    })
}
