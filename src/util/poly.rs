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
    /// companion matrix (faer's dense eigensolver), scaled back and polished by Newton steps
    /// on the original polynomial.
    pub fn roots(&self) -> Vec<Complex64> {
        self.roots_with(|n, b| {
            let companion = faer::Mat::<f64>::from_fn(n, n, |i, j| {
                if i == 0 {
                    -b[n - 1 - j]
                } else if i == j + 1 {
                    1.0
                } else {
                    0.0
                }
            });
            companion
                .eigenvalues()
                .unwrap_or_else(|_| vec![Complex64::new(f64::NAN, f64::NAN); n])
        })
    }

    /// All complex roots as [`Poly::roots`], the companion eigenvalues found instead by a
    /// small dense solver: the matrix balanced and reduced by the Francis double-shift QR
    /// iteration (EISPACK `balanc`/`hqr`), without the blocking and dispatch that a general
    /// solver spends on a matrix of order 5-20. The same rescaling and Newton polish, so the
    /// roots agree with [`Poly::roots`] to rounding (tests compare the two).
    pub fn roots_qr(&self) -> Vec<Complex64> {
        self.roots_with(|n, b| {
            let mut a = vec![0.0; n * n];
            for j in 0..n {
                a[j] = -b[n - 1 - j];
            }
            for i in 1..n {
                a[i * n + i - 1] = 1.0;
            }
            balance(&mut a, n);
            hqr(&mut a, n).unwrap_or_else(|| vec![Complex64::new(f64::NAN, f64::NAN); n])
        })
    }

    /// The roots from `eig(n, b)`, the eigenvalues of the companion matrix of the monic
    /// rescaled polynomial Σ b_i σ^i (order n): scaled back and Newton-polished.
    fn roots_with(&self, eig: impl FnOnce(usize, &[f64]) -> Vec<Complex64>) -> Vec<Complex64> {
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
        let eig = eig(n, &b);
        let p = Poly::from_ascending(c);
        for z in eig {
            roots.push(polish(&p, Complex64::new(z.re, z.im) * scale));
        }
        roots
    }
}

/// Newton polish of a root r of p (up to 4 steps), a step kept only if it lowers |p|. The
/// value at a kept step is the next step's (`eval_with_derivative`'s value is `eval`'s, bit
/// for bit: the same Horner recurrence); |dv| = 0 exactly when dv is.
fn polish(p: &Poly, mut r: Complex64) -> Complex64 {
    let (mut v, mut dv) = p.eval_with_derivative(r);
    for _ in 0..4 {
        if dv.re == 0.0 && dv.im == 0.0 {
            break;
        }
        let next = r - v / dv;
        if !next.re.is_finite() || !next.im.is_finite() {
            break;
        }
        let (v_next, dv_next) = p.eval_with_derivative(next);
        if norm_at_least(v_next, v) {
            break;
        }
        (r, v, dv) = (next, v_next, dv_next);
    }
    r
}

/// `a.norm() >= b.norm()`, decided from the squared magnitudes where they are normal and
/// differ by more than 1e-10 relative (the hypotenuses are within ulps of their square
/// roots), else by the hypotenuses themselves.
fn norm_at_least(a: Complex64, b: Complex64) -> bool {
    let (qa, qb) = (a.norm_sqr(), b.norm_sqr());
    if qa.is_normal() && qb.is_normal() {
        if qa > qb * (1.0 + 1e-10) {
            return true;
        }
        if qa < qb * (1.0 - 1e-10) {
            return false;
        }
    }
    a.norm() >= b.norm()
}

/// Balance a real n×n matrix (row-major) in place by powers of 2 (EISPACK `balanc`): a
/// diagonal similarity, so the eigenvalues and an upper Hessenberg form are kept, making
/// each row and column norm alike for an accurate QR iteration.
fn balance(a: &mut [f64], n: usize) {
    const RADIX: f64 = 2.0;
    let mut done = false;
    let mut sweeps = 0;
    while !done && sweeps < 100 {
        done = true;
        sweeps += 1;
        for i in 0..n {
            let (mut c, mut r) = (0.0f64, 0.0f64);
            for j in 0..n {
                if j != i {
                    c += a[j * n + i].abs();
                    r += a[i * n + j].abs();
                }
            }
            if c == 0.0 || r == 0.0 || !(c + r).is_finite() {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            let mut g = r / RADIX;
            while c < g {
                f *= RADIX;
                c *= RADIX * RADIX;
            }
            g = r * RADIX;
            while c > g {
                f /= RADIX;
                c /= RADIX * RADIX;
            }
            if (c + r) / f < 0.95 * s {
                done = false;
                for j in 0..n {
                    a[i * n + j] /= f;
                    a[j * n + i] *= f;
                }
            }
        }
    }
}

/// Eigenvalues of a real upper Hessenberg n×n matrix (row-major, destroyed) by the Francis
/// double-shift QR iteration with deflation (EISPACK `hqr`, as in Numerical Recipes);
/// None if an eigenvalue takes more than 60 iterations.
fn hqr(a: &mut [f64], n: usize) -> Option<Vec<Complex64>> {
    // 1-based indices as in the reference algorithm: at(i, j) = a[(i-1)n + j-1].
    let ix = |i: usize, j: usize| (i - 1) * n + (j - 1);
    let mut wr = vec![0.0; n + 1];
    let mut wi = vec![0.0; n + 1];
    let mut anorm = 0.0;
    for i in 1..=n {
        for j in i.saturating_sub(1).max(1)..=n {
            anorm += a[ix(i, j)].abs();
        }
    }
    let mut nn = n;
    let mut t = 0.0;
    while nn >= 1 {
        let mut its = 0;
        loop {
            let mut l = nn;
            while l >= 2 {
                let mut s = a[ix(l - 1, l - 1)].abs() + a[ix(l, l)].abs();
                if s == 0.0 {
                    s = anorm;
                }
                if a[ix(l, l - 1)].abs() + s == s {
                    a[ix(l, l - 1)] = 0.0;
                    break;
                }
                l -= 1;
            }
            let mut x = a[ix(nn, nn)];
            if l == nn {
                wr[nn] = x + t;
                wi[nn] = 0.0;
                nn -= 1;
            } else {
                let mut y = a[ix(nn - 1, nn - 1)];
                let mut w = a[ix(nn, nn - 1)] * a[ix(nn - 1, nn)];
                if l == nn - 1 {
                    let p = 0.5 * (y - x);
                    let q = p * p + w;
                    let z = q.abs().sqrt();
                    x += t;
                    if q >= 0.0 {
                        let z = p + if p >= 0.0 { z } else { -z };
                        wr[nn - 1] = x + z;
                        wr[nn] = if z != 0.0 { x - w / z } else { x + z };
                        wi[nn - 1] = 0.0;
                        wi[nn] = 0.0;
                    } else {
                        wr[nn - 1] = x + p;
                        wr[nn] = x + p;
                        wi[nn - 1] = -z;
                        wi[nn] = z;
                    }
                    nn -= 2;
                } else {
                    if its == 60 {
                        return None;
                    }
                    if its == 10 || its == 20 {
                        // Exceptional shift.
                        t += x;
                        for i in 1..=nn {
                            a[ix(i, i)] -= x;
                        }
                        let s = a[ix(nn, nn - 1)].abs() + a[ix(nn - 1, nn - 2)].abs();
                        x = 0.75 * s;
                        y = x;
                        w = -0.4375 * s * s;
                    }
                    its += 1;
                    francis_step(a, n, l, nn, x, y, w);
                }
            }
            if nn < 2 || l + 1 >= nn {
                break;
            }
        }
    }
    Some((1..=n).map(|i| Complex64::new(wr[i], wi[i])).collect())
}

/// One double-shift QR step on rows and columns l..=nn (1-based) of the Hessenberg matrix,
/// shifts from x, y, w (the trailing 2×2 block): part of [`hqr`].
fn francis_step(a: &mut [f64], n: usize, l: usize, nn: usize, x: f64, y: f64, w: f64) {
    let ix = |i: usize, j: usize| (i - 1) * n + (j - 1);
    let (mut p, mut q, mut r): (f64, f64, f64);
    let mut m = nn - 2;
    loop {
        let z = a[ix(m, m)];
        let rr = x - z;
        let s = y - z;
        p = (rr * s - w) / a[ix(m + 1, m)] + a[ix(m, m + 1)];
        q = a[ix(m + 1, m + 1)] - z - rr - s;
        r = a[ix(m + 2, m + 1)];
        let s = p.abs() + q.abs() + r.abs();
        p /= s;
        q /= s;
        r /= s;
        if m == l {
            break;
        }
        let u = a[ix(m, m - 1)].abs() * (q.abs() + r.abs());
        let v = p.abs() * (a[ix(m - 1, m - 1)].abs() + z.abs() + a[ix(m + 1, m + 1)].abs());
        if u + v == v {
            break;
        }
        m -= 1;
    }
    for i in m + 2..=nn {
        a[ix(i, i - 2)] = 0.0;
        if i != m + 2 {
            a[ix(i, i - 3)] = 0.0;
        }
    }
    for k in m..nn {
        let mut xk = 0.0;
        if k != m {
            p = a[ix(k, k - 1)];
            q = a[ix(k + 1, k - 1)];
            r = if k != nn - 1 {
                a[ix(k + 2, k - 1)]
            } else {
                0.0
            };
            xk = p.abs() + q.abs() + r.abs();
            if xk != 0.0 {
                p /= xk;
                q /= xk;
                r /= xk;
            }
        }
        let s = (p * p + q * q + r * r).sqrt();
        let s = if p >= 0.0 { s } else { -s };
        if s == 0.0 {
            continue;
        }
        if k == m {
            if l != m {
                a[ix(k, k - 1)] = -a[ix(k, k - 1)];
            }
        } else {
            a[ix(k, k - 1)] = -s * xk;
        }
        p += s;
        let (xx, yy, zz) = (p / s, q / s, r / s);
        q /= p;
        r /= p;
        for j in k..=nn {
            let mut pp = a[ix(k, j)] + q * a[ix(k + 1, j)];
            if k != nn - 1 {
                pp += r * a[ix(k + 2, j)];
                a[ix(k + 2, j)] -= pp * zz;
            }
            a[ix(k + 1, j)] -= pp * yy;
            a[ix(k, j)] -= pp * xx;
        }
        let mmin = nn.min(k + 3);
        for i in l..=mmin {
            let mut pp = xx * a[ix(i, k)] + yy * a[ix(i, k + 1)];
            if k != nn - 1 {
                pp += zz * a[ix(i, k + 2)];
                a[ix(i, k + 2)] -= pp * r;
            }
            a[ix(i, k + 1)] -= pp * q;
            a[ix(i, k)] -= pp;
        }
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

    /// The polish as it was (every step's value evaluated again, magnitudes by `hypot`):
    /// the reference of the test that the two agree bit for bit.
    fn polish_reference(p: &Poly, mut r: Complex64) -> Complex64 {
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

    /// The polish equals the reference bit for bit on random polynomials and starting
    /// points near and far from their roots, and at zero and a double root; the magnitude
    /// comparison equals the hypotenuses' one on values spread over 600 decades and close
    /// pairs.
    #[test]
    fn polish_equals_the_reference() {
        let mut rng = crate::util::rng::SplitMix64::new(17);
        let mut u = || rng.uniform_open0();
        for case in 0..4000 {
            let c: Vec<f64> = (0..2 + case % 9)
                .map(|_| 10f64.powf(6.0 * u() - 3.0) * (u() - 0.5))
                .collect();
            let p = Poly::from_ascending(&c);
            let z = Complex64::from_polar(10f64.powf(4.0 * u() - 2.0), 7.0 * u() - 3.5);
            let same = |p: &Poly, r: Complex64| {
                let (a, b) = (polish(p, r), polish_reference(p, r));
                assert_eq!(
                    (a.re.to_bits(), a.im.to_bits()),
                    (b.re.to_bits(), b.im.to_bits())
                );
            };
            same(&p, z);
            same(&p, z * (1.0 + 1e-9 * u()));
            for root in p.roots_qr() {
                same(&p, root * (1.0 + 1e-7 * (u() - 0.5)));
            }
            let double = Poly::from_descending(&[1.0, -2.0, 1.0]);
            same(&double, Complex64::new(case as f64 * 1e-3, 0.0));
            same(&double, Complex64::new(1.0, 0.0));
        }
        for i in 0..200_000 {
            let a = Complex64::from_polar(10f64.powf(600.0 * u() - 300.0), 7.0 * u());
            let b = if i % 2 == 0 {
                Complex64::from_polar(a.norm() * (1.0 + 1e-9 * (u() - 0.5)), 7.0 * u())
            } else {
                Complex64::from_polar(10f64.powf(600.0 * u() - 300.0), 7.0 * u())
            };
            assert_eq!(norm_at_least(a, b), a.norm() >= b.norm(), "{a} {b}");
        }
    }

    /// The small dense QR solver finds the roots faer's eigensolver finds, and both the
    /// known roots, on random products of real and complex factors whose roots span eight
    /// decades (damping from 0.001 to 1), degrees 1 to 16, with and without roots at 0.
    #[test]
    fn qr_roots_equal_faer_roots_and_known_roots() {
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
            let (qr, fa) = (p.roots_qr(), p.roots());
            // A double-precision root of a polynomial whose roots span 8 decades carries
            // about cond · 1e-16 of error: the QR roots must be as close to the known roots
            // as faer's (balancing makes them closer where faer's unbalanced companion
            // matrix loses the small roots).
            let agree = worst_relative_mismatch(&qr, &fa);
            let exact_qr = worst_relative_mismatch(&known, &qr);
            let exact_fa = worst_relative_mismatch(&known, &fa);
            assert!(
                exact_qr <= (10.0 * exact_fa).max(1e-9),
                "case {case}: {exact_qr} vs faer {exact_fa}, {p:?}"
            );
            // Where faer is accurate, the two agree as closely.
            if exact_fa <= 1e-9 {
                assert!(agree <= 1e-8, "case {case}: {agree} {qr:?} {fa:?}");
            }
        }
    }
}
