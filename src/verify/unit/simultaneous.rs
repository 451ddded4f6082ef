//! Simultaneous margins of the 2×2 loop: the same gain (phase) change g in both channels at
//! once, det(I + g L(jω)) = 0, i.e. an eigenvalue λ of L(jω) at −1/g. The crossings are
//! those of the two eigenloci λ₁,₂(jω) (roots of λ² − tλ + d, t = tr L, d = det L; the
//! eigenvalues of P K and K P are the same). With equal channels the eigenvalues are
//! L_c(jω) and conj L_c(−jω), so these are the symmetric verifier's simultaneous margins
//! over ±ω (reported here at |ω|).
//!
//! The two branches are the eigenvalues sorted by modulus (λ_big, λ_small): continuous
//! except where the moduli are equal, isolated points where a branch may jump. Each branch
//! is sampled and searched as one loop of `verify::margins` (brackets on the verifier's grid
//! clustered at the open-loop nutation pole and 1/T2, subdivided where the branch turns
//! fast, each crossing refined by Brent's method and checked on the branch itself: a jump
//! of the phase is no crossing, ln|λ| is continuous). Below nutation both eigenvalues of a
//! symmetric loop have the same phase, so both cross −180° at the same ω: one crossing per
//! branch, as the complex loop has one at +ω and one at −ω.

use super::super::grid::{grid, sample};
use super::super::margins::{crossings_on, dedup_crossings, summarize, Margins};
use super::loops::{output_loop, search_range_rad_s};
use crate::model::unit::{Matrix2, UnitLoop};
use num_complex::Complex64;

/// Eigenvalues of a 2×2 complex matrix.
pub fn eigenvalues(l: &Matrix2) -> [Complex64; 2] {
    let t = l[0][0] + l[1][1];
    let d = l[0][0] * l[1][1] - l[0][1] * l[1][0];
    let r = (t * t - 4.0 * d).sqrt();
    // the larger root first, the other from the product (no cancellation)
    let big = if (t + r).norm() >= (t - r).norm() {
        0.5 * (t + r)
    } else {
        0.5 * (t - r)
    };
    let small = if big.norm() > 0.0 { d / big } else { big };
    [big, small]
}

/// Simultaneous gain and phase margins of the unit's 2×2 loop, every crossing over ω > 0.
pub fn simultaneous_margins(ul: &UnitLoop) -> Margins {
    let (lo, hi) = search_range_rad_s(ul);
    let nut = ul.unit.h / ul.unit.a;
    let mut special = vec![Complex64::new(-1e-6 * nut, nut)];
    special.extend(ul.shape.zpk().poles.into_iter().filter(|p| p.norm() > 0.0));
    let base = grid(lo, hi, &special);
    let (mut g, mut p) = (Vec::new(), Vec::new());
    for branch in 0..2 {
        let l = move |w: f64| eigenvalues(&output_loop(ul, Complex64::new(0.0, w)))[branch];
        let samples = sample(&l, &base);
        let (mut gb, mut pb) = (Vec::new(), Vec::new());
        crossings_on(&l, &samples, 1.0, &mut gb, &mut pb);
        // repeated roots within a branch only: the two branches may cross at the same ω
        dedup_crossings(&mut gb, &mut pb);
        g.extend(gb);
        p.extend(pb);
    }
    summarize(g, p)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The eigenvalues solve det(λI − M) = 0, sum to the trace and multiply to det.
    #[test]
    fn eigenvalues_solve_the_characteristic_equation() {
        let m: Matrix2 = [
            [Complex64::new(1e3, 2.0), Complex64::new(-0.5, 3e2)],
            [Complex64::new(0.2, -1.0), Complex64::new(1e-3, 0.1)],
        ];
        let e = eigenvalues(&m);
        for v in e {
            let c = (m[0][0] - v) * (m[1][1] - v) - m[0][1] * m[1][0];
            assert!(c.norm() < 1e-12 * 1e3 * 1e3, "{c}");
        }
        let t = m[0][0] + m[1][1];
        assert!((e[0] + e[1] - t).norm() < 1e-12 * t.norm());
    }
}
