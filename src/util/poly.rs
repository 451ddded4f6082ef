//! Real polynomials: the algebra behind the closed-loop polynomial and the transfer
//! functions, and their roots (companion-matrix eigenvalues with nalgebra, Newton-polished).

use num_complex::Complex64;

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
    /// balanced companion matrix (nalgebra's real Schur form), scaled back and polished by
    /// Newton steps on the original polynomial.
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
        let mut companion = nalgebra::DMatrix::<f64>::from_fn(n, n, |i, j| {
            if i == 0 {
                -b[n - 1 - j]
            } else if i == j + 1 {
                1.0
            } else {
                0.0
            }
        });
        // Balanced (a diagonal similarity by powers of 2, nalgebra's Parlett-Reinsch) so
        // that the small roots of a polynomial whose roots span decades keep their
        // accuracy; only where its norms cannot overflow (its loop needs them finite).
        if b.iter().all(|x| x.abs() < 1e100) {
            nalgebra::linalg::balancing::balance_parlett_reinsch(&mut companion);
        }
        let eig: Vec<Complex64> = nalgebra::linalg::Schur::try_new(companion, f64::EPSILON, 10_000)
            .map(|s| s.complex_eigenvalues().iter().copied().collect())
            .unwrap_or_else(|| vec![Complex64::new(f64::NAN, f64::NAN); n]);
        let p = Poly::from_ascending(c);
        roots.extend(eig.into_iter().map(|z| polish(&p, z * scale)));
        roots
    }
}

/// Newton polish of a root r of p (up to 4 steps), a step kept only if it lowers |p|.
fn polish(p: &Poly, mut r: Complex64) -> Complex64 {
    for _ in 0..4 {
        let (v, dv) = p.eval_with_derivative(r);
        if dv.norm() == 0.0 {
            break;
        }
        let next = r - v / dv;
        if !next.re.is_finite() || !next.im.is_finite() || p.eval(next).norm() >= v.norm() {
            break;
        }
        r = next;
    }
    r
}

#[cfg(test)]
mod tests {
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
}
