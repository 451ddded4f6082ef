//! The 2×2 loop at one point: plant P (torques to angles) and the scalar feedback k
//! (the controller with its delay), M_x = −k β, M_y = +k α, i.e. u = −K y with
//! K = k [[0, 1], [−1, 0]]. The same algebra serves s = jω (the analog loop: the unit
//! tests check it against `RateSensor`) and z = e^(jωTs).

use super::mat2::Mat2;
use num_complex::Complex64;

/// Every figure of the loop at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopPoint {
    /// Channel x broken at the torquer, y closed: the return ratio seen at M_x.
    pub loop_at_a_time: Complex64,
    /// The eigen-loops of L = P K = a I + b J: a + j b is the complex loop L_c at +ω,
    /// a − j b is conj L_c(−ω) (docs/model.md).
    pub complex_pos: Complex64,
    pub complex_neg_conj: Complex64,
    /// w_x_meas/w_x and w_y_meas/w_x for a body rate on x at ω.
    pub main: Complex64,
    pub cross: Complex64,
    /// σ_max of S = (I + L)⁻¹, T = L (I + L)⁻¹ and (S − T)/2, directly on the 2×2.
    pub sigma_s: f64,
    pub sigma_t: f64,
    pub sigma_disk: f64,
}

/// The return ratios of [`LoopPoint`] alone: what the margins' crossing searches read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopGains {
    pub loop_at_a_time: Complex64,
    pub complex_pos: Complex64,
    pub complex_neg_conj: Complex64,
}

/// L = P K and the return ratios of the loop with plant `p` and feedback `k`.
fn loop_gains_of(p: &Mat2, k: Complex64) -> (Mat2, LoopGains) {
    let zero = Complex64::new(0.0, 0.0);
    let kk = Mat2([[zero, k], [-k, zero]]);
    // Broken at the input: L_i = K P; channel x with y closed.
    let li = kk.mul(p).0;
    let lx = li[0][0] - li[0][1] * li[1][0] / (1.0 + li[1][1]);
    let l = p.mul(&kk);
    let a = 0.5 * (l.0[0][0] + l.0[1][1]);
    let b = 0.5 * (l.0[1][0] - l.0[0][1]);
    let j = Complex64::new(0.0, 1.0);
    let g = LoopGains {
        loop_at_a_time: lx,
        complex_pos: a + j * b,
        complex_neg_conj: a - j * b,
    };
    (l, g)
}

/// [`LoopGains`] of the loop with plant `p` and feedback `k`: the reference of the
/// closed forms below.
#[cfg(test)]
pub fn loop_gains(p: &Mat2, k: Complex64) -> LoopGains {
    loop_gains_of(p, k).1
}

/// The products of the feedback `k` with a plant of the two axes' symmetry,
/// P = [[d, a], [−a, d]] (`diag` d, `across` a: the ZOH plant's form, and s = jω's): the
/// entries of L = P K = K P = [[−a k, d k], [−d k, −a k]] are ∓(a k) and ±(d k), which
/// [`loop_gains_of`]'s products give with their exact zeros: (a k, d k).
fn symmetric_products(diag: Complex64, across: Complex64, k: Complex64) -> (Complex64, Complex64) {
    (across * k, diag * k)
}

/// The eigen-loops (`complex_pos`, `complex_neg_conj`) of the plant of diagonal `diag`
/// and cross term `across` ([`symmetric_products`]) with feedback `k`: [`loop_gains`]'s
/// values without its 2×2 products.
pub fn eigen_loops(diag: Complex64, across: Complex64, k: Complex64) -> (Complex64, Complex64) {
    let (ak, dk) = symmetric_products(diag, across, k);
    // a_L = −a k, b_L = −d k; a_L ± j b_L
    (
        Complex64::new(-ak.re + dk.im, -ak.im - dk.re),
        Complex64::new(-ak.re - dk.im, -ak.im + dk.re),
    )
}

/// The loop-at-a-time return ratio of that plant with feedback `k`:
/// L_x = −a k − (d k)(−d k)/(1 − a k), [`loop_gains`]'s value.
pub fn loop_at_a_time(diag: Complex64, across: Complex64, k: Complex64) -> Complex64 {
    let (ak, dk) = symmetric_products(diag, across, k);
    -ak - dk * (-dk) / (1.0 + (-ak))
}

/// [`LoopGains`] of that plant with feedback `k`: [`loop_gains`]'s values.
pub fn symmetric_loop_gains(diag: Complex64, across: Complex64, k: Complex64) -> LoopGains {
    let (complex_pos, complex_neg_conj) = eigen_loops(diag, across, k);
    LoopGains {
        loop_at_a_time: loop_at_a_time(diag, across, k),
        complex_pos,
        complex_neg_conj,
    }
}

/// The loop at one point: `p` the plant, `k` the feedback, `w_rad_s` the frequency of
/// the body rate (its angle is −1/(jω) per unit rate), `h` the angular momentum.
pub fn loop_point(p: &Mat2, k: Complex64, w_rad_s: f64, h: f64) -> LoopPoint {
    let (l, g) = loop_gains_of(p, k);
    let s = Mat2::identity().add(&l).inv();
    let t = Mat2::identity().add(&s.scale(Complex64::new(-1.0, 0.0)));
    let disk = s
        .add(&t.scale(Complex64::new(-1.0, 0.0)))
        .scale(Complex64::new(0.5, 0.0));
    // Angles y = S d with d = [−1/(jω), 0]; u = −K y; w_x_meas = −M_y/H, w_y_meas = M_x/H.
    let d0 = -1.0 / Complex64::new(0.0, w_rad_s);
    let y = [s.0[0][0] * d0, s.0[1][0] * d0];
    let (ux, uy) = (-k * y[1], k * y[0]);
    LoopPoint {
        loop_at_a_time: g.loop_at_a_time,
        complex_pos: g.complex_pos,
        complex_neg_conj: g.complex_neg_conj,
        main: -uy / h,
        cross: ux / h,
        sigma_s: s.sigma_max(),
        sigma_t: t.sigma_max(),
        sigma_disk: disk.sigma_max(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{catalog, RateSensor};

    /// The closed forms of a plant of the axes' symmetry are the 2×2 products' values,
    /// to the bit: on the ZOH plants of the catalog over the unit circle.
    #[test]
    fn symmetric_gains_are_the_products_to_the_bit() {
        let mut tried = 0;
        for e in catalog::all() {
            let rs = RateSensor::new(e.gyro.clone(), e.lp);
            for rate_hz in [500.0, 4e3, 1e5] {
                let zp = super::super::plant::ZohPlant::new(&e.gyro, 1.0 / rate_hz);
                for i in 1..=60 {
                    let th = std::f64::consts::PI * (i as f64 / 60.0).powi(3);
                    let delta = Complex64::from_polar(1.0, th) - 1.0;
                    let p = zp.at(delta);
                    let k = rs.q(Complex64::new(0.0, th * rate_hz)) * (1.0 + delta).powi(-1);
                    let [[d, a], [m, d2]] = p.0;
                    assert_eq!((d, -a), (d2, m), "the plant's symmetry");
                    assert_eq!(symmetric_loop_gains(d, a, k), loop_gains(&p, k));
                    tried += 1;
                }
            }
        }
        assert!(tried > 0);
    }

    /// At s = jω with the continuous plant and Q, the point is the analog loop of
    /// `RateSensor`: loop-at-a-time, complex loop on both halves, main and cross.
    #[test]
    fn at_s_the_point_is_the_analog_loop() {
        for e in catalog::all() {
            let rs = RateSensor::new(e.gyro.clone(), e.lp);
            let (aa, h) = (e.gyro.a, e.gyro.h);
            for w in [1.0, 30.0, 125.0, 900.0, 2e3, 7e3, 4e4] {
                let s = Complex64::new(0.0, w);
                let pm = Mat2([[aa * s * s, h * s], [-h * s, aa * s * s]]).inv();
                let pt = loop_point(&pm, rs.q(s), w, h);
                let close = |a: Complex64, b: Complex64| (a - b).norm() <= 1e-9 * b.norm();
                assert!(close(pt.loop_at_a_time, rs.loop_at_a_time(s)), "{w}");
                assert!(close(pt.complex_pos, rs.complex_loop(s)), "{w}");
                assert!(
                    close(pt.complex_neg_conj, rs.complex_loop(-s).conj()),
                    "{w}"
                );
                let ch = rs.channels(s);
                assert!(close(pt.main, ch.main), "{w}: {} {}", pt.main, ch.main);
                assert!(close(pt.cross, ch.cross), "{w}: {} {}", pt.cross, ch.cross);
                let lc = [rs.complex_loop(s), rs.complex_loop(-s)];
                let sm = lc
                    .map(|l| (1.0 / (1.0 + l)).norm())
                    .into_iter()
                    .fold(0.0, f64::max);
                assert!((pt.sigma_s - sm).abs() <= 1e-9 * sm, "{w}");
            }
        }
    }
}
