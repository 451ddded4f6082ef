//! The gyro's two-axis plant sampled through a zero-order hold (DESIGN.md, "The sampled
//! loop"): x = [α, β, α', β'], torques [M_x, M_y] in, angles [α, β] out, with
//! α'' = (−H β' + M_x)/A and β'' = (H α' + M_y)/A (the case at rest; a body rate adds
//! −∫w to the angles, an output disturbance whose samples are exact).

use super::mat2::Mat2;
use crate::model::lti::{StateSpace, Time};
use crate::model::Gyro;
use nalgebra::DMatrix;
use num_complex::Complex64;

/// The continuous plant: torques to angles.
pub fn continuous_plant(g: &Gyro) -> StateSpace {
    let (a, h) = (g.a, g.h);
    #[rustfmt::skip]
    let f = DMatrix::from_row_slice(4, 4, &[
        0.0, 0.0, 1.0, 0.0,
        0.0, 0.0, 0.0, 1.0,
        0.0, 0.0, 0.0, -h / a,
        0.0, 0.0, h / a, 0.0,
    ]);
    #[rustfmt::skip]
    let b = DMatrix::from_row_slice(4, 2, &[
        0.0, 0.0,
        0.0, 0.0,
        1.0 / a, 0.0,
        0.0, 1.0 / a,
    ]);
    #[rustfmt::skip]
    let c = DMatrix::from_row_slice(2, 4, &[
        1.0, 0.0, 0.0, 0.0,
        0.0, 1.0, 0.0, 0.0,
    ]);
    StateSpace {
        a: f,
        b,
        c,
        d: DMatrix::zeros(2, 2),
        time: Time::Continuous,
    }
}

/// The plant's ZOH discretization with period `sample_period_s` (exact for a staircase
/// torque).
pub fn sampled_plant(g: &Gyro, sample_period_s: f64) -> StateSpace {
    continuous_plant(g).zoh(sample_period_s)
}

/// C (δ I − (A − I))⁻¹ B + D of a sampled two-input, two-output realization at z = 1 + δ
/// (`a_minus_i` = A − I: near z = 1 the difference keeps its precision).
pub fn response_2x2_shifted(p: &StateSpace, a_minus_i: &DMatrix<f64>, delta: Complex64) -> Mat2 {
    let n = p.order();
    let m = DMatrix::from_fn(n, n, |i, j| {
        let diag = if i == j {
            delta
        } else {
            Complex64::new(0.0, 0.0)
        };
        diag - a_minus_i[(i, j)]
    });
    let b = DMatrix::from_fn(n, 2, |i, j| Complex64::new(p.b[(i, j)], 0.0));
    let inf = Complex64::new(f64::INFINITY, 0.0);
    let v = match m.lu().solve(&b) {
        Some(v) => v,
        None => return Mat2([[inf; 2]; 2]),
    };
    Mat2(std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            (0..n).map(|k| v[(k, j)] * p.c[(i, k)]).sum::<Complex64>()
                + Complex64::new(p.d[(i, j)], 0.0)
        })
    }))
}
