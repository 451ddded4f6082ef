//! Real polynomials: the algebra behind the closed-loop polynomial and the transfer
//! functions, and their roots (companion-matrix eigenvalues with faer, Newton-polished).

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
        let mut d: Vec<f64> = asc.to_vec();
        d.reverse();
        Self::from_descending(&d)
    }
    /// c · s^n.
    pub fn monomial(n: usize, c: f64) -> Self {
        let mut v = vec![0.0; n + 1];
        v[n] = c;
        Self::from_ascending(&v)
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
        Poly::from_ascending(&v)
    }
    pub fn mul(&self, o: &Poly) -> Poly {
        let mut v = vec![0.0; self.c.len() + o.c.len() - 1];
        for (i, a) in self.c.iter().enumerate() {
            for (j, b) in o.c.iter().enumerate() {
                v[i + j] += a * b;
            }
        }
        Poly::from_ascending(&v)
    }
    pub fn scale(&self, k: f64) -> Poly {
        Poly::from_ascending(&self.c.iter().map(|x| x * k).collect::<Vec<_>>())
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
        Poly::from_ascending(&v)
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
    /// companion matrix (faer's dense eigensolver), scaled back and polished by Newton steps
    /// on the original polynomial.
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
        let companion = faer::Mat::<f64>::from_fn(n, n, |i, j| {
            if i == 0 {
                -b[n - 1 - j]
            } else if i == j + 1 {
                1.0
            } else {
                0.0
            }
        });
        let eig = companion
            .eigenvalues()
            .unwrap_or_else(|_| vec![Complex64::new(f64::NAN, f64::NAN); n]);
        let p = Poly::from_ascending(c);
        for z in eig {
            let mut r = Complex64::new(z.re, z.im) * scale;
            // Newton polish on the unscaled polynomial; keep a step only if it helps.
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
            roots.push(r);
        }
        roots
    }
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
}
