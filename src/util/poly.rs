//! Real polynomials: the algebra behind the closed-loop polynomial and the transfer
//! functions, and their roots (companion-matrix eigenvalues by the Francis QR iteration,
//! Newton-polished); the roots of complex ones by Laguerre's method (`laguerre`).

use num_complex::Complex64;

mod hqr;
mod laguerre;

pub use laguerre::complex_roots;

/// A real polynomial, coefficients stored in ascending powers of s.
#[derive(Debug, Clone, PartialEq)]
pub struct Poly {
    c: Vec<f64>,
}

impl Poly {
    /// From coefficients in descending powers (the convention of design files and of
    /// MATLAB / python-control). Leading zeros are dropped.
    pub fn from_descending(desc: &[f64]) -> Self {
        let mut c: Vec<f64> = desc.iter().rev().copied().collect();
        while c.len() > 1 && *c.last().unwrap() == 0.0 {
            c.pop();
        }
        if c.is_empty() {
            c.push(0.0);
        }
        Self { c }
    }
    /// From coefficients in ascending powers.
    pub fn from_ascending(asc: &[f64]) -> Self {
        Self::trimmed(asc.to_vec())
    }
    /// From ascending coefficients, the highest zero ones dropped (as [`Poly::from_descending`]
    /// drops leading zeros), in place: one allocation a result of the algebra below.
    fn trimmed(mut c: Vec<f64>) -> Self {
        while c.len() > 1 && *c.last().unwrap() == 0.0 {
            c.pop();
        }
        if c.is_empty() {
            c.push(0.0);
        }
        Self { c }
    }
    /// c · s^n.
    pub fn monomial(n: usize, c: f64) -> Self {
        let mut v = vec![0.0; n + 1];
        v[n] = c;
        Self::trimmed(v)
    }
    pub fn degree(&self) -> usize {
        self.c.len() - 1
    }
    /// Coefficients, ascending powers.
    pub fn ascending(&self) -> &[f64] {
        &self.c
    }
    /// Coefficients, descending powers.
    pub fn descending(&self) -> Vec<f64> {
        self.c.iter().rev().copied().collect()
    }
    pub fn leading(&self) -> f64 {
        *self.c.last().unwrap()
    }
    pub fn add(&self, o: &Poly) -> Poly {
        let n = self.c.len().max(o.c.len());
        let v: Vec<f64> = (0..n)
            .map(|i| self.c.get(i).copied().unwrap_or(0.0) + o.c.get(i).copied().unwrap_or(0.0))
            .collect();
        Poly::trimmed(v)
    }
    pub fn mul(&self, o: &Poly) -> Poly {
        let mut v = vec![0.0; self.c.len() + o.c.len() - 1];
        for (i, a) in self.c.iter().enumerate() {
            for (j, b) in o.c.iter().enumerate() {
                v[i + j] += a * b;
            }
        }
        Poly::trimmed(v)
    }
    pub fn scale(&self, k: f64) -> Poly {
        Poly::trimmed(self.c.iter().map(|x| x * k).collect())
    }
    /// Horner evaluation at a complex point.
    pub fn eval(&self, s: Complex64) -> Complex64 {
        self.c
            .iter()
            .rev()
            .fold(Complex64::new(0.0, 0.0), |acc, &a| acc * s + a)
    }
    /// First derivative.
    pub fn derivative(&self) -> Poly {
        if self.c.len() == 1 {
            return Poly::from_ascending(&[0.0]);
        }
        let v: Vec<f64> = self
            .c
            .iter()
            .enumerate()
            .skip(1)
            .map(|(i, a)| i as f64 * a)
            .collect();
        Poly::trimmed(v)
    }
    /// Value and first derivative at s (Horner).
    pub fn eval_with_derivative(&self, s: Complex64) -> (Complex64, Complex64) {
        let mut p = Complex64::new(0.0, 0.0);
        let mut dp = Complex64::new(0.0, 0.0);
        for &a in self.c.iter().rev() {
            dp = dp * s + p;
            p = p * s + a;
        }
        (p, dp)
    }

    /// All complex roots.
    ///
    /// The coefficients of a DTG loop span twenty decades (A² ~ 1e-13 against K² ~ 0.1), so
    /// the polynomial is first rescaled, s = c·σ with c the geometric mean of the root
    /// magnitudes, and normalized to be monic; the roots are the eigenvalues of its
    /// balanced companion matrix (the Francis double-shift QR iteration, `hqr`), scaled
    /// back and polished by Newton steps on the original polynomial.
    pub fn roots(&self) -> Vec<Complex64> {
        // Roots at the origin come out exactly.
        let zeros = self.c.iter().take_while(|&&a| a == 0.0).count();
        let c = &self.c[zeros..];
        let n = c.len() - 1;
        let mut roots = vec![Complex64::new(0.0, 0.0); zeros];
        if n == 0 {
            return roots;
        }
        let scale = (c[0].abs() / c[n].abs()).powf(1.0 / n as f64);
        // Monic scaled coefficients b_i = c_i scale^i / c_n.
        let b: Vec<f64> = (0..=n)
            .map(|i| c[i] * scale.powi(i as i32 - n as i32) / c[n])
            .collect();
        // Balanced (a diagonal similarity by powers of 2, Parlett-Reinsch) so that the small
        // roots of a polynomial whose roots span decades keep their accuracy; only where
        // its norms cannot overflow (its loop needs them finite).
        let balance = b.iter().all(|x| x.abs() < 1e100);
        let start = roots.len();
        roots.resize(start + n, Complex64::new(0.0, 0.0));
        if n > hqr::MAX_DEGREE || !hqr::companion_eigenvalues(&b, balance, &mut roots[start..]) {
            roots.truncate(start);
            roots.extend(schur_eigenvalues(&b, balance));
        }
        for z in &mut roots[start..] {
            *z = polish(c, *z * scale);
        }
        roots
    }
}

/// The eigenvalues of the companion matrix of the monic polynomial of ascending
/// coefficients `b` by nalgebra's real Schur form: the fallback of `hqr` (degrees above
/// its arrays, no convergence). NaN if that does not converge either.
fn schur_eigenvalues(b: &[f64], balance: bool) -> Vec<Complex64> {
    let n = b.len() - 1;
    let mut companion = nalgebra::DMatrix::<f64>::from_fn(n, n, |i, j| {
        if i == 0 {
            -b[n - 1 - j]
        } else if i == j + 1 {
            1.0
        } else {
            0.0
        }
    });
    if balance {
        nalgebra::linalg::balancing::balance_parlett_reinsch(&mut companion);
    }
    nalgebra::linalg::Schur::try_new(companion, f64::EPSILON, 10_000)
        .map(|s| s.complex_eigenvalues().iter().copied().collect())
        .unwrap_or_else(|| vec![Complex64::new(f64::NAN, f64::NAN); n])
}

/// Newton polish of a root r of the polynomial of ascending coefficients `c` (up to 4
/// steps), a step kept only if it lowers |p|.
fn polish(c: &[f64], mut r: Complex64) -> Complex64 {
    // p and p' at z by Horner; the value at a step's end is the next step's start.
    let eval = |z: Complex64| {
        let mut v = Complex64::new(0.0, 0.0);
        let mut dv = Complex64::new(0.0, 0.0);
        for &a in c.iter().rev() {
            dv = dv * z + v;
            v = v * z + a;
        }
        (v, dv)
    };
    let (mut v, mut dv) = eval(r);
    for _ in 0..4 {
        if dv == Complex64::new(0.0, 0.0) {
            break;
        }
        let next = r - v / dv;
        if !next.re.is_finite() || !next.im.is_finite() {
            break;
        }
        let (nv, ndv) = eval(next);
        if nv.norm() >= v.norm() {
            break;
        }
        (r, v, dv) = (next, nv, ndv);
    }
    r
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    #[test]
    fn roots_of_badly_scaled_polynomial() {
        // (s + 1e-2)(s + 1e2)(s^2 + 2·0.1·1e4 s + 1e8), coefficients spanning 20 decades.
        let p = Poly::from_descending(&[1.0, 1e-2 + 1e2])
            .add(&Poly::monomial(0, 0.0))
            .mul(&Poly::from_descending(&[1.0, 0.0]))
            .add(&Poly::from_descending(&[1.0]));
        // p = s^2 + (100.01) s + 1 ; roots by hand
        let r = p.roots();
        let disc = (100.01f64 * 100.01 - 4.0).sqrt();
        let mut got: Vec<f64> = r.iter().map(|z| z.re).collect();
        got.sort_by(|a, b| a.partial_cmp(b).unwrap());
        assert!((got[0] - (-100.01 - disc) / 2.0).abs() < 1e-9);
        assert!((got[1] - (-100.01 + disc) / 2.0).abs() / got[1].abs() < 1e-12);

        let q = Poly::from_descending(&[1.0, 1e-2])
            .mul(&Poly::from_descending(&[1.0, 1e2]))
            .mul(&Poly::from_descending(&[1.0, 2e3, 1e8]))
            .scale(1e-13);
        let mut r = q.roots();
        r.sort_by(|a, b| a.norm().partial_cmp(&b.norm()).unwrap());
        assert!((r[0] + 1e-2).norm() < 1e-12);
        assert!((r[1] + 1e2).norm() < 1e-8);
        let w = Complex64::new(-1e3, 1e8f64.sqrt() * (1.0 - 0.01f64).sqrt());
        assert!(r[2..].iter().any(|z| (z - w).norm() / w.norm() < 1e-10));
        assert!(r[2..]
            .iter()
            .any(|z| (z - w.conj()).norm() / w.norm() < 1e-10));
    }

    #[test]
    fn algebra() {
        let a = Poly::from_descending(&[1.0, 2.0]); // s + 2
        let b = Poly::from_descending(&[3.0, 0.0, -1.0]); // 3s^2 - 1
        assert_eq!(a.mul(&b).descending(), vec![3.0, 6.0, -1.0, -2.0]);
        assert_eq!(a.add(&b).descending(), vec![3.0, 1.0, 1.0]);
        let s = Complex64::new(0.5, -2.0);
        let v = a.mul(&b).eval(s);
        let w = (s + 2.0) * (3.0 * s * s - 1.0);
        assert!((v - w).norm() < 1e-14);
        assert_eq!(Poly::from_descending(&[0.0, 0.0, 1.0, 0.0]).degree(), 1);
    }

    /// Each root of `a` paired with the nearest of `b` (both sets the same size): the
    /// largest distance relative to the root's magnitude.
    pub(crate) fn worst_relative_mismatch(a: &[Complex64], b: &[Complex64]) -> f64 {
        assert_eq!(a.len(), b.len());
        let mut used = vec![false; b.len()];
        let mut worst: f64 = 0.0;
        for x in a {
            let (k, d) = b
                .iter()
                .enumerate()
                .filter(|(k, _)| !used[*k])
                .map(|(k, y)| (k, (x - y).norm()))
                .fold((usize::MAX, f64::INFINITY), |acc, v| {
                    if v.1 < acc.1 {
                        v
                    } else {
                        acc
                    }
                });
            used[k] = true;
            worst = worst.max(d / x.norm().max(1e-300));
        }
        worst
    }

    /// The roots are the known roots, on random products of real and complex factors whose
    /// roots span eight decades (damping from 0.001 to 1), degrees 1 to 16, with and
    /// without roots at 0, the coefficients scaled over twenty decades.
    #[test]
    fn roots_equal_known_roots() {
        let mut rng = crate::util::rng::SplitMix64::new(11);
        let mut u = || rng.uniform_open0();
        for case in 0..3000 {
            let mut known: Vec<Complex64> = Vec::new();
            let mut p = Poly::from_descending(&[1.0]);
            let degree = 1 + case % 16;
            while known.len() < degree {
                let w = 10f64.powf(8.0 * u() - 4.0);
                if known.len() + 2 <= degree && u() < 0.5 {
                    let zeta = 10f64.powf(-3.0 * u());
                    let r = Complex64::new(-zeta * w, w * (1.0 - zeta * zeta).sqrt());
                    p = p.mul(&Poly::from_descending(&[1.0, -2.0 * r.re, r.norm_sqr()]));
                    known.extend([r, r.conj()]);
                } else {
                    let r = if u() < 0.5 { -w } else { w };
                    p = p.mul(&Poly::from_descending(&[1.0, -r]));
                    known.push(Complex64::new(r, 0.0));
                }
            }
            if case % 5 == 0 {
                p = p.mul(&Poly::from_descending(&[1.0, 0.0]));
                known.push(Complex64::new(0.0, 0.0));
            }
            let p = p.scale(10f64.powf(20.0 * u() - 10.0));
            let found = p.roots();
            let worst = worst_relative_mismatch(&known, &found);
            assert!(worst <= 1e-11, "case {case}: {worst} {found:?} {known:?}");
        }
    }

    /// The roots by nalgebra's real Schur form, the rest of [`Poly::roots`] unchanged.
    pub(crate) fn schur_roots(p: &Poly) -> Vec<Complex64> {
        let zeros = p.c.iter().take_while(|&&a| a == 0.0).count();
        let c = &p.c[zeros..];
        let n = c.len() - 1;
        let scale = (c[0].abs() / c[n].abs()).powf(1.0 / n as f64);
        let b: Vec<f64> = (0..=n)
            .map(|i| c[i] * scale.powi(i as i32 - n as i32) / c[n])
            .collect();
        let balance = b.iter().all(|x| x.abs() < 1e100);
        let mut r = vec![Complex64::new(0.0, 0.0); zeros];
        r.extend(
            schur_eigenvalues(&b, balance)
                .into_iter()
                .map(|z| polish(c, z * scale)),
        );
        r
    }

    /// The largest componentwise backward error |p(z)| / Σ|c_i||z|^i of the roots z.
    fn backward_error(p: &Poly, roots: &[Complex64]) -> f64 {
        roots
            .iter()
            .map(|&z| {
                let m =
                    p.c.iter()
                        .rev()
                        .fold(0.0, |acc, a| acc * z.norm() + a.abs());
                p.eval(z).norm() / m
            })
            .fold(0.0, f64::max)
    }

    /// Every non-real root's conjugate is a root too, exactly.
    pub(crate) fn conjugates_exact(r: &[Complex64]) -> bool {
        r.iter().all(|z| z.im == 0.0 || r.contains(&z.conj()))
    }

    /// On random polynomials with clusters of close and near-double roots (relative
    /// separations 1e-8 to 1e-2), degrees 2 to 16, coefficients scaled over twenty decades:
    /// the QR roots are backward stable (every root an exact root of the polynomial with
    /// coefficients perturbed by 1e-15 relative) and as close to the known roots as the
    /// Schur roots are, at worst and on average.
    #[test]
    fn roots_as_accurate_as_schur_on_clusters() {
        let mut rng = crate::util::rng::SplitMix64::new(29);
        let mut u = || rng.uniform_open0();
        let (mut worst_new, mut worst_old): (f64, f64) = (0.0, 0.0);
        let (mut worst_b_new, mut worst_b_old): (f64, f64) = (0.0, 0.0);
        let (mut log_new, mut log_old) = (0.0, 0.0);
        for case in 0..2000 {
            let degree = 2 + case % 15;
            let mut known: Vec<Complex64> = Vec::new();
            let mut p = Poly::from_descending(&[1.0]);
            let w0 = 10f64.powf(6.0 * u() - 3.0);
            let zeta0 = 10f64.powf(-3.0 * u());
            while known.len() < degree {
                // around one centre: a cluster of real roots or of complex pairs
                let w = w0 * (1.0 + 10f64.powf(-8.0 + 6.0 * u()) * (2.0 * u() - 1.0));
                if known.len() + 2 <= degree && u() < 0.5 {
                    let zeta = zeta0 * (1.0 + 10f64.powf(-8.0 + 6.0 * u()) * (u() - 0.5));
                    let r = Complex64::new(-zeta * w, w * (1.0 - zeta * zeta).abs().sqrt());
                    p = p.mul(&Poly::from_descending(&[1.0, -2.0 * r.re, r.norm_sqr()]));
                    known.extend([r, r.conj()]);
                } else {
                    p = p.mul(&Poly::from_descending(&[1.0, w]));
                    known.push(Complex64::new(-w, 0.0));
                }
            }
            let p = p.scale(10f64.powf(20.0 * u() - 10.0));
            let (new, old) = (p.roots(), schur_roots(&p));
            assert!(conjugates_exact(&new), "case {case}: {new:?}");
            let e_new = worst_relative_mismatch(&known, &new);
            let e_old = worst_relative_mismatch(&known, &old);
            let (b_new, b_old) = (backward_error(&p, &new), backward_error(&p, &old));
            assert!(
                b_new <= 1e-15,
                "case {case}: backward error {b_new:e} ({b_old:e})"
            );
            worst_new = worst_new.max(e_new);
            worst_old = worst_old.max(e_old);
            worst_b_new = worst_b_new.max(b_new);
            worst_b_old = worst_b_old.max(b_old);
            log_new += e_new.max(1e-17).log10();
            log_old += e_old.max(1e-17).log10();
        }
        eprintln!("worst relative error: QR {worst_new:e}, Schur {worst_old:e}");
        eprintln!("worst backward error: QR {worst_b_new:e}, Schur {worst_b_old:e}");
        eprintln!(
            "mean log10 error: QR {}, Schur {}",
            log_new / 2000.0,
            log_old / 2000.0
        );
        assert!(worst_new <= 2.0 * worst_old && log_new <= log_old + 0.1 * 2000.0);
    }
}
