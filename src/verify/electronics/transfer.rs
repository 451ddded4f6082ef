//! The transfer from angle-measurement noise to the measured rates, through the closed
//! 2×2 loop. With the pickoff's readings y + n, the torques u = −K (P u + n), so
//! u = −(I + K P)⁻¹ K n with K = k [[0, 1], [−1, 0]] (M_x = −k β, M_y = +k α); the
//! measured rates are the torques over H: w_x = −M_y/H, w_y = M_x/H. The same algebra
//! serves s = jω (the analog loop) and z = e^(jωTs) (the sampled loop).

use crate::model::RateSensor;
use crate::verify::sampled::{Mat2, SampledLoop};
use num_complex::Complex64;

/// |w_meas/n|² summed over the two pickoff noises (independent, of equal density), for
/// channel x and channel y: (rad/s per rad)². `p` is the plant (torques to angles), `k`
/// the feedback, `h` the angular momentum.
pub fn noise_power_gain(p: &Mat2, k: Complex64, h: f64) -> [f64; 2] {
    let kk = feedback(k);
    // (I + K P)⁻¹ K: u = −m n
    rates(&Mat2::identity().add(&kk.mul(p)).inv().mul(&kk), h)
}

/// [`noise_power_gain`] from the plant's inverse `d` = P⁻¹, finite where P has a pole
/// (the undamped nutation of the analog plant): (I + K P)⁻¹ K = D (D + K)⁻¹ K.
pub fn noise_power_gain_of_inverse(d: &Mat2, k: Complex64, h: f64) -> [f64; 2] {
    let kk = feedback(k);
    rates(&d.mul(&d.add(&kk).inv()).mul(&kk), h)
}

fn feedback(k: Complex64) -> Mat2 {
    let zero = Complex64::new(0.0, 0.0);
    Mat2([[zero, k], [-k, zero]])
}

/// The power gains of the two measured rates from u = −m n.
fn rates(m: &Mat2, h: f64) -> [f64; 2] {
    let row = |r: [Complex64; 2]| (r[0].norm_sqr() + r[1].norm_sqr()) / (h * h);
    // w_x = −M_y/H = m[1]·n/H; w_y = M_x/H = −m[0]·n/H
    [row(m.0[1]), row(m.0[0])]
}

/// The analog loop's [`noise_power_gain`] at ω (rad/s): P(jω)⁻¹ = [[A s², H s], [−H s,
/// A s²]], k = Q(jω).
pub fn analog(rs: &RateSensor, w_rad_s: f64) -> [f64; 2] {
    let s = Complex64::new(0.0, w_rad_s);
    let (a, h) = (rs.gyro.a, rs.gyro.h);
    let d = Mat2([[a * s * s, h * s], [-h * s, a * s * s]]);
    noise_power_gain_of_inverse(&d, rs.q(s), h)
}

/// The sampled loop's [`noise_power_gain`] at ω (rad/s, 0 < ω <= Nyquist): the plant
/// through the hold and C(z) z^(−d) at z = e^(jωTs).
pub fn sampled(l: &SampledLoop, w_rad_s: f64) -> [f64; 2] {
    let delta = l.delta_of(w_rad_s);
    noise_power_gain(&l.plant_at(delta), l.feedback_at(delta), l.rs.gyro.h)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;

    /// Below the loop's bandwidth the loop holds the rotor at null, the torques cancel
    /// the pickoff's reading and the rate noise is jω·n on the main axis (plus A ω²/H
    /// from the other): |w_x/n|² → ω² (1 + (A ω/H)²).
    #[test]
    fn low_frequency_limit_is_the_derivative() {
        for e in catalog::all() {
            let rs = RateSensor::new(e.gyro.clone(), e.lp);
            let w = 1e-3;
            let [x, y] = analog(&rs, w);
            let want = w * w * (1.0 + (e.gyro.a * w / e.gyro.h).powi(2));
            assert!((x / want - 1.0).abs() < 1e-3, "{}: {x} {want}", e.gyro.name);
            assert!((y / x - 1.0).abs() < 1e-12, "{}: {x} {y}", e.gyro.name);
        }
    }

    /// The two forms agree away from the plant's poles, and the inverse's is finite at
    /// the nutation frequency H/A itself, where P has its undamped pole.
    #[test]
    fn both_forms_agree_and_nutation_is_finite() {
        for e in catalog::all() {
            let rs = RateSensor::new(e.gyro.clone(), e.lp);
            let (a, h) = (e.gyro.a, e.gyro.h);
            for w in [3.0, 250.0, 0.7 * h / a, 1.3 * h / a, 4e4] {
                let s = Complex64::new(0.0, w);
                let p = Mat2([[a * s * s, h * s], [-h * s, a * s * s]]).inv();
                let [x, y] = noise_power_gain(&p, rs.q(s), h);
                let [xi, yi] = analog(&rs, w);
                assert!(
                    (x / xi - 1.0).abs() < 1e-9 && (y / yi - 1.0).abs() < 1e-9,
                    "{w}"
                );
            }
            let [x, _] = analog(&rs, h / a);
            assert!(x.is_finite() && x > 0.0, "{}: {x}", e.gyro.name);
        }
    }

    /// Far above the loop the feedback is open: u = −K n, |w_x/n|² → |Q|²/H².
    #[test]
    fn high_frequency_limit_is_the_open_feedback() {
        for e in catalog::all() {
            let rs = RateSensor::new(e.gyro.clone(), e.lp);
            let w = 1e7;
            let [x, _] = analog(&rs, w);
            let want = rs.q(Complex64::new(0.0, w)).norm_sqr() / e.gyro.h.powi(2);
            assert!((x / want - 1.0).abs() < 1e-3, "{}: {x} {want}", e.gyro.name);
        }
    }
}
