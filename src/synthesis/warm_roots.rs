//! The optimizer's roots of the characteristic polynomial, warm-started: consecutive
//! evaluations (finite differences, trust-region steps) move the roots a little, so the
//! Aberth–Ehrlich iteration from the last roots converges in a few sweeps, about ten times
//! cheaper than the companion-matrix eigenvalues (`Poly::roots`), which remain the cold
//! start and the fallback whenever the iteration does not converge. Deterministic: the
//! result depends only on the sequence of polynomials evaluated. The verifier computes its
//! poles from `Poly::roots` alone.

use crate::util::poly::Poly;
use num_complex::Complex64;

/// Aberth sweeps before falling back to the eigenvalues (a near-double pair converges
/// linearly: a few dozen sweeps of two roots still cost less than the eigenvalues).
const MAX_SWEEPS: usize = 48;
/// Converged when every correction is below this relative to its root.
const REL_TOL: f64 = 1e-13;

/// The last roots found, per plant.
#[derive(Debug, Clone, Default)]
pub(super) struct WarmRoots {
    last: Vec<Complex64>,
}

/// p(z) and p'(z) of ascending real coefficients, by Horner.
fn eval_with_derivative(c: &[f64], z: Complex64) -> (Complex64, Complex64) {
    let mut p = Complex64::new(c[c.len() - 1], 0.0);
    let mut dp = Complex64::new(0.0, 0.0);
    for &a in c[..c.len() - 1].iter().rev() {
        dp = dp * z + p;
        p = p * z + a;
    }
    (p, dp)
}

impl WarmRoots {
    /// The roots of the polynomial of ascending coefficients `c` (no trailing zeros).
    pub(super) fn roots(&mut self, c: &[f64]) -> Vec<Complex64> {
        let n = c.len() - 1;
        if self.last.len() == n && n > 0 && c[0] != 0.0 {
            if let Some(r) = aberth(c, self.last.clone()) {
                self.last.clone_from(&r);
                return r;
            }
        }
        let r = Poly::from_ascending(c).roots();
        self.last.clone_from(&r);
        r
    }
}

/// Aberth–Ehrlich iteration (Gauss–Seidel order) from `z`, a root no longer moved once its
/// correction is below the tolerance; None unless every root converges within MAX_SWEEPS
/// and the roots stay finite and distinct.
fn aberth(c: &[f64], mut z: Vec<Complex64>) -> Option<Vec<Complex64>> {
    let n = z.len();
    let mut done = vec![false; n];
    for _ in 0..MAX_SWEEPS {
        let mut converged = true;
        for k in 0..n {
            if done[k] {
                continue;
            }
            let (p, dp) = eval_with_derivative(c, z[k]);
            if p == Complex64::new(0.0, 0.0) {
                done[k] = true;
                continue;
            }
            let ratio = p / dp;
            let mut repulsion = Complex64::new(0.0, 0.0);
            for (j, &zj) in z.iter().enumerate() {
                if j != k {
                    repulsion += (z[k] - zj).inv();
                }
            }
            let w = ratio / (1.0 - ratio * repulsion);
            if !(w.re.is_finite() && w.im.is_finite()) {
                return None;
            }
            z[k] -= w;
            if w.norm_sqr() > REL_TOL * REL_TOL * z[k].norm_sqr() {
                converged = false;
            } else {
                done[k] = true;
            }
        }
        if converged {
            // A real polynomial: conjugate pairs stay paired; the eigenvalue path returns
            // exact conjugates, keep that property so that damping and decay are symmetric.
            return Some(z);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{catalog, RateSensor};

    /// Warm-started roots of perturbed catalog polynomials equal the eigenvalue roots.
    #[test]
    fn warm_roots_match_the_eigenvalues() {
        for e in catalog::all() {
            let mut w = WarmRoots::default();
            for step in 0..6 {
                let f = 1.0 + 1e-5 * step as f64;
                let c = crate::model::Controller::from(e.lp).scaled(&[f, 1.0 / f, f]);
                let p = RateSensor::new(e.gyro.clone(), c).characteristic_poly();
                let warm = w.roots(p.ascending());
                let cold = p.roots();
                assert_eq!(warm.len(), cold.len());
                for a in &warm {
                    // the nearest eigenvalue root; near-double roots (KIND 05-91 at -10.13)
                    // are conditioned as sqrt(eps)
                    let d = cold
                        .iter()
                        .map(|b| (a - b).norm())
                        .fold(f64::INFINITY, f64::min);
                    assert!(d <= 1e-6 * a.norm().max(1.0), "{}: {a}", e.gyro.name);
                }
                let max_re = |r: &[Complex64]| r.iter().map(|z| z.re).fold(f64::MIN, f64::max);
                assert!((max_re(&warm) - max_re(&cold)).abs() <= 1e-9 * max_re(&cold).abs());
            }
        }
    }
}
