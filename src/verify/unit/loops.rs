//! The real 2×2 loop of a unit at one frequency, its loop-at-a-time broken loops and
//! their margins, and the σ_max peaks of S, T and (S − T)/2 (disk margin).
//!
//! Plant and controller (eqs. 1-2, w = 0): [[A s², H s], [−H s, A s²]]·(α, β) = (M_x, M_y),
//! so P = [[A s², H s], [−H s, A s²]]⁻¹ from the moments u = (M_x, M_y) to y = (α, β); the
//! torquers close u = −K y with K = [[0, Q_x], [−Q_y, 0]] (M_x = −Q_x β, M_y = Q_y α).
//! Output loop L = P K, input loop L_u = K P. Nothing here uses the complex loop.

use super::super::channels::band_max;
use super::super::grid::rate_crossover_rad_s;
use super::super::grid::{grid, sample};
use super::super::margins::{
    crossing_seeds, crossings_on, dedup_crossings, on_axis, summarize, with_seeds, Margins,
};
use super::super::poles::Pole;
use super::super::robustness::Robustness;
use crate::model::unit::{Axis, Matrix2, UnitLoop};
use crate::util::poly::Poly;
use num_complex::Complex64;

const ZERO: Complex64 = Complex64::new(0.0, 0.0);
const ONE: Complex64 = Complex64::new(1.0, 0.0);

/// Frequency range of every search, rad/s: three decades beyond the controller's corners
/// (1/T1, 1/T2 of the paper's loop), H/A and both channels' rate-loop crossovers
/// |Q_i(jω)| = H ω (the symmetric verifier's range when K_x = K_y).
pub fn search_range_rad_s(ul: &UnitLoop) -> (f64, f64) {
    let (a, h) = (ul.unit.a, ul.unit.h);
    let mut chars = ul.shape.corner_frequencies_rad_s();
    chars.push(h / a);
    for ch in 0..2 {
        chars.extend(rate_crossover_rad_s(|s| ul.q(ch, s), h));
    }
    let lo = chars.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = chars.iter().copied().fold(0.0, f64::max);
    (lo * 1e-3, hi * 1e3)
}

pub(crate) fn mul(a: &Matrix2, b: &Matrix2) -> Matrix2 {
    let mut m = [[ZERO; 2]; 2];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = a[i][0] * b[0][j] + a[i][1] * b[1][j];
        }
    }
    m
}

pub(crate) fn inv(a: &Matrix2) -> Matrix2 {
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    [
        [a[1][1] / det, -a[0][1] / det],
        [-a[1][0] / det, a[0][0] / det],
    ]
}

/// I + k·a.
fn id_plus(a: &Matrix2, k: f64) -> Matrix2 {
    [
        [ONE + k * a[0][0], k * a[0][1]],
        [k * a[1][0], ONE + k * a[1][1]],
    ]
}

/// Largest singular value of a complex 2×2 matrix, from its Frobenius norm and determinant:
/// σ²_max = (‖M‖²_F + √(‖M‖⁴_F − 4|det M|²))/2.
pub fn sigma_max(m: &Matrix2) -> f64 {
    let fro2: f64 = m.iter().flatten().map(|v| v.norm_sqr()).sum();
    let det = (m[0][0] * m[1][1] - m[0][1] * m[1][0]).norm();
    let disc = (fro2 * fro2 - 4.0 * det * det).max(0.0);
    (0.5 * (fro2 + disc.sqrt())).sqrt()
}

/// P(s): moments (M_x, M_y) to rotor angles (α, β).
fn plant(ul: &UnitLoop, s: Complex64) -> Matrix2 {
    let (a, h) = (ul.unit.a, ul.unit.h);
    let as2 = a * s * s;
    inv(&[[as2, h * s], [-h * s, as2]])
}

/// K(s): u = −K y, K = [[0, Q_x], [−Q_y, 0]].
fn controller(ul: &UnitLoop, s: Complex64) -> Matrix2 {
    [[ZERO, ul.q(0, s)], [-ul.q(1, s), ZERO]]
}

/// Output loop L = P K (broken at the angle sensors).
pub fn output_loop(ul: &UnitLoop, s: Complex64) -> Matrix2 {
    mul(&plant(ul, s), &controller(ul, s))
}

/// Input loop L_u = K P (broken at the torquers).
pub fn input_loop(ul: &UnitLoop, s: Complex64) -> Matrix2 {
    mul(&controller(ul, s), &plant(ul, s))
}

/// The loop of channel `ch` (the loop driving that axis's torquer) broken at its torquer
/// input with the other channel closed: l_i = L_u,ii − L_u,ij L_u,ji / (1 + L_u,jj).
pub fn broken_loop(ul: &UnitLoop, ch: Axis, s: Complex64) -> Complex64 {
    let l = input_loop(ul, s);
    let (i, j) = (ch.index(), ch.other().index());
    l[i][i] - l[i][j] * l[j][i] / (1.0 + l[j][j])
}

/// The same broken loop as polynomials (num, den), only to seed the crossing brackets:
/// with Q_i = N_i/D, l_i = N_i (H s D + N_j) / (A² s⁴ D² + H s D (H s D + N_j)).
pub fn broken_loop_tf(ul: &UnitLoop, ch: Axis) -> (Poly, Poly) {
    let k = ul.unit.loop_gains();
    let (w, d) = ul.shape.num_den();
    let n = |i: usize| w.scale(k[i]);
    let (ni, nj) = (n(ch.index()), n(ch.other().index()));
    let hsd = d.mul(&Poly::from_descending(&[ul.unit.h, 0.0]));
    let inner = hsd.add(&nj);
    let a2s4 = Poly::monomial(4, ul.unit.a * ul.unit.a);
    (ni.mul(&inner), a2s4.mul(&d).mul(&d).add(&hsd.mul(&inner)))
}

/// Loop-at-a-time margins of channel `ch` with the other channel closed, every crossing
/// over ω > 0: grid plus seeds from [`broken_loop_tf`], each refined by Brent's method on
/// the 2×2 broken loop itself.
pub fn loop_at_a_time_margins(ul: &UnitLoop, ch: Axis) -> Margins {
    let (lo, hi) = search_range_rad_s(ul);
    let (num, den) = broken_loop_tf(ul, ch);
    let seeds = crossing_seeds(on_axis(&num), on_axis(&den), 1.0);
    let l = |w: f64| broken_loop(ul, ch, Complex64::new(0.0, w));
    let samples = sample(&l, &with_seeds(grid(lo, hi, &[]), &seeds, lo, hi));
    let (mut g, mut p) = (Vec::new(), Vec::new());
    crossings_on(&l, &samples, 1.0, &mut g, &mut p);
    dedup_crossings(&mut g, &mut p);
    summarize(g, p)
}

/// max over ω > 0 of f(L(jω)) (σ_max of a function of the output loop: conjugate-symmetric,
/// so ω > 0 covers all frequencies), at (rad/s, value).
fn peak_of(ul: &UnitLoop, f: &dyn Fn(&Matrix2) -> f64, roots: &[Complex64]) -> (f64, f64) {
    let (lo, hi) = search_range_rad_s(ul);
    let g = |w: f64| f(&output_loop(ul, Complex64::new(0.0, w)));
    band_max(&g, lo, hi, roots).unwrap_or((hi, g(hi)))
}

/// σ_max of S = (I + L)⁻¹.
pub fn sigma_s(l: &Matrix2) -> f64 {
    sigma_max(&inv(&id_plus(l, 1.0)))
}

/// σ_max of T = L (I + L)⁻¹.
pub fn sigma_t(l: &Matrix2) -> f64 {
    sigma_max(&mul(l, &inv(&id_plus(l, 1.0))))
}

/// σ_max of (S − T)/2 = (I − L)(I + L)⁻¹/2.
pub fn sigma_disk(l: &Matrix2) -> f64 {
    0.5 * sigma_max(&mul(&id_plus(l, -1.0), &inv(&id_plus(l, 1.0))))
}

/// Sensitivity and complementary peaks and the balanced disk margin of the 2×2 loop
/// (definitions of `verify::robustness`), damping and decay of `poles`.
pub fn unit_robustness(ul: &UnitLoop, poles: &[Pole]) -> Robustness {
    let roots: Vec<Complex64> = poles.iter().map(|p| Complex64::new(p.re, p.im)).collect();
    // peak_of gives (ω, value); from_peaks takes (value, ω)
    let peak = |f: &dyn Fn(&Matrix2) -> f64| {
        let (w, v) = peak_of(ul, f, &roots);
        (v, w)
    };
    Robustness::from_peaks(peak(&sigma_s), peak(&sigma_t), peak(&sigma_disk), poles)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;
    use crate::model::unit::Unit;
    use std::f64::consts::TAU;

    fn unit(sx: f64, sy: f64) -> UnitLoop {
        let e = catalog::find("MG-4").unwrap();
        let mut u = Unit::nominal(&e.gyro, e.gyro.amplifier_gain);
        u.torquer_gain = [u.torquer_gain[0] * sx, u.torquer_gain[1] * sy];
        UnitLoop::new(u, &e.lp.into(), None)
    }

    /// The broken loop from the 2×2 matrices equals its closed form (derived by hand from
    /// eq. 2 with the other channel closed), for both channels of an asymmetric unit.
    #[test]
    fn broken_loop_equals_its_closed_form() {
        let ul = unit(1.1, 0.85);
        for ch in [Axis::X, Axis::Y] {
            let (n, d) = broken_loop_tf(&ul, ch);
            for f_hz in [0.5, 3.0, 40.0, 300.0, 477.0, 5000.0] {
                let s = Complex64::new(0.0, TAU * f_hz);
                let want = n.eval(s) / d.eval(s);
                let got = broken_loop(&ul, ch, s);
                assert!(
                    (got - want).norm() < 1e-10 * want.norm(),
                    "{f_hz} Hz {ch:?}"
                );
            }
        }
    }

    /// σ_max against a second method: power iteration on Mᴴ M (its largest eigenvalue is
    /// σ²_max), and the bound ‖M v‖ <= σ_max ‖v‖ on many unit vectors.
    #[test]
    fn sigma_max_equals_power_iteration() {
        let m: Matrix2 = [
            [Complex64::new(1.0, 2.0), Complex64::new(-0.5, 0.3)],
            [Complex64::new(0.2, -1.0), Complex64::new(3.0, 0.1)],
        ];
        let s = sigma_max(&m);
        let apply = |v: [Complex64; 2]| {
            [
                m[0][0] * v[0] + m[0][1] * v[1],
                m[1][0] * v[0] + m[1][1] * v[1],
            ]
        };
        let apply_h = |v: [Complex64; 2]| {
            [
                m[0][0].conj() * v[0] + m[1][0].conj() * v[1],
                m[0][1].conj() * v[0] + m[1][1].conj() * v[1],
            ]
        };
        let norm = |v: [Complex64; 2]| (v[0].norm_sqr() + v[1].norm_sqr()).sqrt();
        let mut v = [ONE, Complex64::new(0.3, 0.7)];
        for _ in 0..200 {
            let w = apply_h(apply(v));
            let n = norm(w);
            v = [w[0] / n, w[1] / n];
        }
        let power = norm(apply(v)) / norm(v);
        assert!((power - s).abs() < 1e-12 * s, "{power} vs {s}");
        for i in 0..500 {
            let th = i as f64 * 0.0127;
            let v = [
                Complex64::new(th.cos(), 0.0),
                Complex64::from_polar(th.sin(), 0.37 * i as f64),
            ];
            assert!(norm(apply(v)) <= s * (1.0 + 1e-12));
        }
    }
}
