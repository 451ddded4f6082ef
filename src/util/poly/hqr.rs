//! Eigenvalues of a monic polynomial's companion matrix by the Francis double-shift QR
//! iteration on the upper Hessenberg matrix, eigenvalues only (EISPACK `hqr`: Martin,
//! Peters & Wilkinson, "The QR algorithm for real Hessenberg matrices", Numer. Math. 14,
//! 1970), after a Parlett–Reinsch balancing by powers of 2 (Numer. Math. 13, 1969). On
//! fixed-size arrays, without allocation.

use num_complex::Complex64;

/// The largest degree handled here.
pub(super) const MAX_DEGREE: usize = 16;
/// QR sweeps allowed per eigenvalue (EISPACK's 30, exceptional shifts at 10 and 20).
const MAX_ITS: usize = 30;

/// The eigenvalues of the companion matrix of the monic polynomial of ascending
/// coefficients `b` (degree n = b.len() - 1 ≤ MAX_DEGREE, b[n] = 1) into `out[..n]`,
/// complex conjugate pairs exact, positive imaginary part first. Balanced first when
/// `balance`. False if the iteration does not converge or an eigenvalue is not finite.
pub(super) fn companion_eigenvalues(b: &[f64], balance: bool, out: &mut [Complex64]) -> bool {
    let n = b.len() - 1;
    debug_assert!((1..=MAX_DEGREE).contains(&n) && out.len() >= n);
    // First row r[j] = -b[n-1-j] and subdiagonal s[j] = a[j+1][j] = 1.
    let mut r = [0.0; MAX_DEGREE];
    let mut s = [1.0; MAX_DEGREE];
    for j in 0..n {
        r[j] = -b[n - 1 - j];
    }
    if balance {
        balance_companion(&mut r[..n], &mut s[..n - 1]);
    }
    let mut a = [[0.0; MAX_DEGREE]; MAX_DEGREE];
    a[0][..n].copy_from_slice(&r[..n]);
    for j in 0..n - 1 {
        a[j + 1][j] = s[j];
    }
    hqr(&mut a, n, out)
        && out[..n]
            .iter()
            .all(|z| z.re.is_finite() && z.im.is_finite())
}

/// Parlett–Reinsch balancing in the 2-norm (as nalgebra's `balance_parlett_reinsch`) of a
/// companion matrix held as its first row `r` and subdiagonal `s`: the diagonal similarity
/// keeps that pattern, so a sweep costs O(n).
fn balance_companion(r: &mut [f64], s: &mut [f64]) {
    let n = r.len();
    let mut converged = false;
    while !converged {
        converged = true;
        for i in 0..n {
            let sub = if i + 1 < n { s[i] } else { 0.0 };
            let c2 = r[i] * r[i] + sub * sub;
            let r2 = if i == 0 {
                r.iter().map(|x| x * x).sum()
            } else {
                s[i - 1] * s[i - 1]
            };
            let total = c2 + r2;
            let (mut nc, mut nr) = (c2.sqrt(), r2.sqrt());
            if nc == 0.0 || nr == 0.0 {
                continue;
            }
            let mut f = 1.0;
            while nc < nr / 2.0 {
                nc *= 2.0;
                nr /= 2.0;
                f *= 2.0;
            }
            while nc >= nr * 2.0 {
                nc /= 2.0;
                nr *= 2.0;
                f /= 2.0;
            }
            if nc * nc + nr * nr < 0.95 * total {
                converged = false;
                // column i times f, row i divided by f
                r[i] *= f;
                if i + 1 < n {
                    s[i] *= f;
                }
                if i == 0 {
                    r.iter_mut().for_each(|x| *x /= f);
                } else {
                    s[i - 1] /= f;
                }
            }
        }
    }
}

/// `hqr`: the eigenvalues of the upper Hessenberg matrix `a[..n][..n]` (destroyed) into
/// `out[..n]`, in the order of the diagonal it deflates to. False after MAX_ITS sweeps
/// without a deflation.
fn hqr(a: &mut [[f64; MAX_DEGREE]; MAX_DEGREE], n: usize, out: &mut [Complex64]) -> bool {
    let mut norm = 0.0;
    for (i, row) in a.iter().enumerate().take(n) {
        norm += row[i.saturating_sub(1)..n]
            .iter()
            .map(|x| x.abs())
            .sum::<f64>();
    }
    // The active block is rows and columns l..end; t the accumulated exceptional shifts.
    let mut end = n;
    let mut t = 0.0;
    let mut its = 0;
    while end > 0 {
        let nn = end - 1;
        // A negligible subdiagonal element splits the matrix.
        let mut l = nn;
        while l > 0 {
            let mut tst = a[l - 1][l - 1].abs() + a[l][l].abs();
            if tst == 0.0 {
                tst = norm;
            }
            if tst + a[l][l - 1].abs() == tst {
                a[l][l - 1] = 0.0;
                break;
            }
            l -= 1;
        }
        let mut x = a[nn][nn];
        if l == nn {
            out[nn] = Complex64::new(x + t, 0.0);
            end -= 1;
            its = 0;
            continue;
        }
        let mut y = a[nn - 1][nn - 1];
        let mut w = a[nn][nn - 1] * a[nn - 1][nn];
        if l + 1 == nn {
            // A 2×2 block: its two eigenvalues.
            let p = 0.5 * (y - x);
            let q = p * p + w;
            let z = q.abs().sqrt();
            x += t;
            if q >= 0.0 {
                let z = p + if p >= 0.0 { z } else { -z };
                out[nn - 1] = Complex64::new(x + z, 0.0);
                out[nn] = Complex64::new(if z != 0.0 { x - w / z } else { x + z }, 0.0);
            } else {
                out[nn - 1] = Complex64::new(x + p, z);
                out[nn] = Complex64::new(x + p, -z);
            }
            end -= 2;
            its = 0;
            continue;
        }
        if its == MAX_ITS {
            return false;
        }
        if its == 10 || its == 20 {
            // Exceptional shift.
            t += x;
            for (i, row) in a.iter_mut().enumerate().take(nn + 1) {
                row[i] -= x;
            }
            let s = a[nn][nn - 1].abs() + a[nn - 1][nn - 2].abs();
            x = 0.75 * s;
            y = x;
            w = -0.4375 * s * s;
        }
        its += 1;
        let (m, first) = sweep_start(a, l, nn, (x, y, w));
        double_step(a, l, m, nn, first);
    }
    true
}

/// The row m ≥ l where the double-shift sweep of the active block l..=nn starts (two
/// consecutive small subdiagonal elements), and the first column of the shifted matrix
/// there, (p, q, r) normalized; the shifts are the eigenvalues of [[y, ·], [·, x]] with
/// product of the off-diagonal pair w.
fn sweep_start(
    a: &[[f64; MAX_DEGREE]; MAX_DEGREE],
    l: usize,
    nn: usize,
    (x, y, w): (f64, f64, f64),
) -> (usize, [f64; 3]) {
    let mut m = nn - 2;
    let (mut p, mut q, mut r);
    loop {
        let z = a[m][m];
        let rr = x - z;
        let ss = y - z;
        p = (rr * ss - w) / a[m + 1][m] + a[m][m + 1];
        q = a[m + 1][m + 1] - z - rr - ss;
        r = a[m + 2][m + 1];
        let s = p.abs() + q.abs() + r.abs();
        p /= s;
        q /= s;
        r /= s;
        if m == l {
            break;
        }
        let u = a[m][m - 1].abs() * (q.abs() + r.abs());
        let v = p.abs() * (a[m - 1][m - 1].abs() + z.abs() + a[m + 1][m + 1].abs());
        if u + v == v {
            break;
        }
        m -= 1;
    }
    (m, [p, q, r])
}

/// One double QR step on rows and columns m..=nn of the active block l..=nn, from the first
/// column (p, q, r): the bulge chased down by 3×3 Householder reflections.
fn double_step(
    a: &mut [[f64; MAX_DEGREE]; MAX_DEGREE],
    l: usize,
    m: usize,
    nn: usize,
    [mut p, mut q, mut r]: [f64; 3],
) {
    for i in m + 2..=nn {
        a[i][i - 2] = 0.0;
        if i != m + 2 {
            a[i][i - 3] = 0.0;
        }
    }
    for k in m..nn {
        let last = k == nn - 1;
        let mut size = 0.0;
        if k != m {
            p = a[k][k - 1];
            q = a[k + 1][k - 1];
            r = if last { 0.0 } else { a[k + 2][k - 1] };
            size = p.abs() + q.abs() + r.abs();
            if size == 0.0 {
                continue;
            }
            p /= size;
            q /= size;
            r /= size;
        }
        let norm3 = (p * p + q * q + r * r).sqrt();
        let s = if p >= 0.0 { norm3 } else { -norm3 };
        if s == 0.0 {
            continue;
        }
        if k == m {
            if l != m {
                a[k][k - 1] = -a[k][k - 1];
            }
        } else {
            a[k][k - 1] = -s * size;
        }
        p += s;
        let (x, y, z) = (p / s, q / s, r / s);
        q /= p;
        r /= p;
        // rows k, k+1, k+2
        if last {
            let (rk, rk1) = a.split_at_mut(k + 1);
            let (rk, rk1) = (&mut rk[k], &mut rk1[0]);
            for j in k..=nn {
                let pp = rk[j] + q * rk1[j];
                rk1[j] -= pp * y;
                rk[j] -= pp * x;
            }
        } else {
            let (rk, rest) = a.split_at_mut(k + 1);
            let (rk1, rk2) = rest.split_at_mut(1);
            let (rk, rk1, rk2) = (&mut rk[k], &mut rk1[0], &mut rk2[0]);
            for j in k..=nn {
                let pp = rk[j] + q * rk1[j] + r * rk2[j];
                rk2[j] -= pp * z;
                rk1[j] -= pp * y;
                rk[j] -= pp * x;
            }
        }
        // columns k, k+1, k+2
        let top = nn.min(k + 3);
        for row in a.iter_mut().take(top + 1).skip(l) {
            let mut pp = x * row[k] + y * row[k + 1];
            if !last {
                pp += z * row[k + 2];
                row[k + 2] -= pp * r;
            }
            row[k + 1] -= pp * q;
            row[k] -= pp;
        }
    }
}
