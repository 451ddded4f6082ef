//! The optimizer's roots of the characteristic polynomial, warm-started: consecutive
//! evaluations (finite differences, trust-region steps) move the roots a little, so the
//! Aberth–Ehrlich iteration from the last roots converges in a few sweeps. The roots are
//! those of the polynomial's complex factor p (`frequency::char_factor`: the product is
//! p·p̄), five where the product has ten, and the ten are them and their conjugates: exact
//! conjugate pairs whatever the iteration. Cold, the roots of p by Laguerre's method
//! (`complex_roots`), and failing that the companion-matrix eigenvalues of the product
//! (`Poly::roots`). Deterministic: the result depends only on the sequence of polynomials
//! evaluated. The verifier computes its poles from `Poly::roots` alone.

use crate::util::poly::{complex_roots, Poly};
use num_complex::Complex64;

/// Aberth sweeps before falling back to the cold roots (a near-double pair converges
/// linearly: a few dozen sweeps of two roots still cost less than the cold roots).
const MAX_SWEEPS: usize = 48;
/// Converged when every correction is below this relative to its root.
const REL_TOL: f64 = 1e-13;

/// The last roots of p found, per plant.
#[derive(Debug, Clone, Default)]
pub(super) struct WarmRoots {
    last: Vec<Complex64>,
}

/// p(z) and p'(z) of ascending complex coefficients, by Horner.
fn eval_with_derivative(c: &[Complex64], z: Complex64) -> (Complex64, Complex64) {
    let mut p = c[c.len() - 1];
    let mut dp = Complex64::new(0.0, 0.0);
    for &a in c[..c.len() - 1].iter().rev() {
        dp = dp * z + p;
        p = p * z + a;
    }
    (p, dp)
}

/// The roots `r` of p and their conjugates: the roots of p·p̄.
fn with_conjugates(r: &[Complex64]) -> Vec<Complex64> {
    r.iter()
        .copied()
        .chain(r.iter().map(|z| z.conj()))
        .collect()
}

/// `p` without its highest zero coefficients.
fn trimmed(p: &[Complex64]) -> &[Complex64] {
    &p[..p
        .iter()
        .rposition(|x| x.norm_sqr() != 0.0)
        .map_or(1, |i| i + 1)]
}

/// The roots of cp = p·p̄ (both ascending), cold.
pub(super) fn cold_roots(p: &[Complex64], cp: &[f64]) -> Vec<Complex64> {
    match complex_roots(trimmed(p)) {
        Some(r) => with_conjugates(&r),
        None => Poly::from_ascending(cp).roots(),
    }
}

impl WarmRoots {
    /// The roots of cp = p·p̄ (both ascending), from the last ones.
    pub(super) fn roots(&mut self, p: &[Complex64], cp: &[f64]) -> Vec<Complex64> {
        let p = trimmed(p);
        let n = p.len() - 1;
        let zero = Complex64::new(0.0, 0.0);
        if self.last.len() == n && n > 0 && p[0] != zero {
            if let Some(r) = aberth(p, self.last.clone()) {
                self.last.clone_from(&r);
                return with_conjugates(&r);
            }
        }
        match complex_roots(p) {
            Some(r) => {
                self.last.clone_from(&r);
                with_conjugates(&r)
            }
            None => {
                self.last.clear();
                Poly::from_ascending(cp).roots()
            }
        }
    }
}

/// Aberth–Ehrlich iteration (Gauss–Seidel order) from `z`, a root no longer moved once its
/// correction is below the tolerance; None unless every root converges within MAX_SWEEPS
/// and the roots stay finite and distinct.
fn aberth(c: &[Complex64], mut z: Vec<Complex64>) -> Option<Vec<Complex64>> {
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
            return Some(z);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::super::frequency::{char_factor, char_poly, Gains, Shape};
    use super::*;
    use crate::model::catalog;

    /// Warm-started roots of perturbed catalog loops, and the cold ones of the factor, equal
    /// the eigenvalue roots of the characteristic polynomial, in exact conjugate pairs.
    #[test]
    fn warm_roots_match_the_eigenvalues() {
        for e in catalog::all() {
            let mut w = WarmRoots::default();
            for step in 0..6 {
                let f = 1.0 + 1e-5 * step as f64;
                let g = Gains {
                    kpk: e.lp.k * f,
                    kik: e.lp.k * f / (e.lp.t1 / f),
                    t2: e.lp.t2 * f,
                    shape: Shape::DoubleLag,
                };
                let pl = (e.gyro.a, e.gyro.h);
                let (p, cp) = (char_factor(pl, &g), char_poly(pl, &g));
                let warm = w.roots(&p, &cp);
                let cold = Poly::from_ascending(&cp).roots();
                for r in [&warm, &cold_roots(&p, &cp)] {
                    assert_eq!(r.len(), 10);
                    let conj: Vec<Complex64> = r.iter().map(|z| z.conj()).collect();
                    assert_eq!(conj[..5], r[5..]);
                }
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
