//! Roots of a polynomial with complex coefficients by Laguerre's method: each root from the
//! origin of the deflated polynomial (the smallest first, so that forward deflation stays
//! stable), then polished on the undeflated one. Laguerre's iteration converges from any
//! start for all but contrived polynomials, cubically to a simple root; a limit cycle is
//! broken by a fractional step every [`CYCLE_BREAK`] iterations (Numerical Recipes'
//! `laguer`). The polynomial is first rescaled (s = c·σ, c the geometric mean of the root
//! magnitudes) and made monic, as `Poly::roots` does for real ones.

use num_complex::Complex64;

/// Iterations of one root before giving up.
const MAX_ITERS: usize = 80;
/// Every this many iterations, a fractional step breaks a limit cycle.
const CYCLE_BREAK: usize = 10;
/// The fractions of those steps.
const FRACTIONS: [f64; 8] = [0.5, 0.25, 0.75, 0.13, 0.38, 0.62, 0.88, 1.0];

/// The roots of Σ c_i s^i (ascending, complex coefficients); None where an iteration does
/// not converge or a root is not finite (the caller's fallback).
pub fn complex_roots(c: &[Complex64]) -> Option<Vec<Complex64>> {
    let zero = Complex64::new(0.0, 0.0);
    let top = c.iter().rposition(|&a| a != zero)?;
    let zeros = c.iter().take_while(|&&a| a == zero).count();
    let c = &c[zeros..=top];
    let n = c.len() - 1;
    let mut roots = vec![zero; zeros];
    if n == 0 {
        return Some(roots);
    }
    let scale = (c[0].norm() / c[n].norm()).powf(1.0 / n as f64);
    if !(scale.is_finite() && scale > 0.0) {
        return None;
    }
    let b: Vec<Complex64> = (0..=n)
        .map(|i| c[i] * scale.powi(i as i32 - n as i32) / c[n])
        .collect();
    let mut a = b.clone();
    for m in (1..=n).rev() {
        let x = laguerre(&a[..=m], zero)?;
        // a / (σ − x), in place: the quotient in a[..m]
        let mut carry = a[m];
        for j in (0..m).rev() {
            let aj = a[j];
            a[j] = carry;
            carry = x * carry + aj;
        }
        let x = laguerre(&b, x)?;
        roots.push(x * scale);
    }
    roots
        .iter()
        .all(|z| z.re.is_finite() && z.im.is_finite())
        .then_some(roots)
}

/// A root of Σ a_i σ^i (ascending, degree ≥ 1) from `x`.
fn laguerre(a: &[Complex64], mut x: Complex64) -> Option<Complex64> {
    let m = a.len() - 1;
    let mf = m as f64;
    for iter in 1..=MAX_ITERS {
        // p, p' and p''/2 at x by Horner, with a bound on p's rounding error (in the
        // 1-norm |re| + |im|, which bounds the modulus within a factor √2)
        let l1 = |z: Complex64| z.re.abs() + z.im.abs();
        let mut p = a[m];
        let mut err = l1(p);
        let (mut d, mut f) = (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0));
        let abx = l1(x);
        for j in (0..m).rev() {
            f = x * f + d;
            d = x * d + p;
            p = x * p + a[j];
            err = l1(p) + abx * err;
        }
        if l1(p) <= err * f64::EPSILON {
            return Some(x);
        }
        let g = d / p;
        let g2 = g * g;
        let h = g2 - 2.0 * f / p;
        let sq = ((mf - 1.0) * (mf * h - g2)).sqrt();
        let (gp, gm) = (g + sq, g - sq);
        let den = if gp.norm_sqr() >= gm.norm_sqr() {
            gp
        } else {
            gm
        };
        let dx = if den.norm_sqr() > 0.0 {
            mf / den
        } else {
            (1.0 + abx) * Complex64::from_polar(1.0, iter as f64)
        };
        let x1 = x - dx;
        if !(x1.re.is_finite() && x1.im.is_finite()) {
            return None;
        }
        if x1 == x {
            return Some(x);
        }
        x = if iter % CYCLE_BREAK != 0 {
            x1
        } else {
            x - FRACTIONS[(iter / CYCLE_BREAK - 1) % FRACTIONS.len()] * dx
        };
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Ascending coefficients of Π (s − r_i).
    fn from_roots(r: &[Complex64]) -> Vec<Complex64> {
        let mut c = vec![Complex64::new(1.0, 0.0)];
        for &z in r {
            let mut next = vec![Complex64::new(0.0, 0.0); c.len() + 1];
            for (i, &a) in c.iter().enumerate() {
                next[i + 1] += a;
                next[i] -= z * a;
            }
            c = next;
        }
        c
    }

    fn assert_same_roots(found: &[Complex64], want: &[Complex64], rel: f64) {
        assert_eq!(found.len(), want.len());
        for w in want {
            let d = found
                .iter()
                .map(|z| (z - w).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(d <= rel * w.norm().max(1e-300), "{w} not in {found:?}");
        }
    }

    #[test]
    fn roots_spanning_decades_come_back() {
        // the spread of a DTG loop's poles: 3 1/s to 8e4 rad/s, off the real axis
        let want = [
            Complex64::new(-3.4, 1e-3),
            Complex64::new(-40.0, 310.0),
            Complex64::new(-900.0, -2.0e3),
            Complex64::new(-1.1e4, 8.0e4),
            Complex64::new(-2.5e3, 0.0),
        ];
        let c: Vec<Complex64> = from_roots(&want).iter().map(|a| a * 7.5e-9).collect();
        assert_same_roots(&complex_roots(&c).expect("converges"), &want, 1e-12);
    }

    #[test]
    fn zeros_at_the_origin_and_a_double_root() {
        let want = [
            Complex64::new(0.0, 0.0),
            Complex64::new(-1.0, 2.0),
            Complex64::new(-1.0, 2.0),
            Complex64::new(5.0, -0.5),
        ];
        let found = complex_roots(&from_roots(&want)).expect("converges");
        // a double root is conditioned as sqrt(eps)
        assert_same_roots(&found, &want, 1e-7);
        assert_eq!(found[0], Complex64::new(0.0, 0.0));
        // a constant has none; all-zero coefficients are refused
        assert_eq!(complex_roots(&[Complex64::new(2.0, 1.0)]), Some(vec![]));
        assert_eq!(complex_roots(&[Complex64::new(0.0, 0.0); 3]), None);
    }
}
