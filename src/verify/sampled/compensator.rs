//! The decoupling compensator on the sampled loop, as a DSP runs it: C(s) mapped to z by
//! the loop's own discretization, acting on the measured-rate samples (the torque commands
//! over H) as the analog one acts on the measured rates, x_c = x + C·y, y_c = y − C·x.
//! It is outside the loop: stability, margins and sensitivities are the loop's; the
//! channel figures and the step are of the compensated outputs.

use crate::model::controller::FixedLoop;
use crate::model::lti::c2d::ShiftedZpk;
use crate::model::lti::{Discretization, LtiError, StateSpace, TransferFunction};
use crate::model::{Compensator, Controller};
use crate::util::poly::Poly;
use num_complex::Complex64;

/// C(z) of a compensator at one sampling.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledCompensator {
    /// C(z), descending powers of z, den monic.
    pub tf: TransferFunction,
    /// C(z) with its roots as r − 1, for evaluation near z = 1.
    shifted: ShiftedZpk,
    /// The continuous compensator's poles and zeros (rad/s): where the searches cluster.
    pub s_roots: Vec<Complex64>,
}

impl SampledCompensator {
    /// C(s) = num/den mapped to z by `method` with period `sample_period_s` (the maps of
    /// the loop's controller, `Controller::discrete`).
    pub fn new(
        c: &Compensator,
        method: Discretization,
        sample_period_s: f64,
    ) -> Result<Self, LtiError> {
        let as_loop = Controller::Fixed(FixedLoop {
            k: 1.0,
            num: c.num.clone(),
            den: c.den.clone(),
        });
        let mut s_roots = Poly::from_descending(&c.den).roots();
        let num = Poly::from_descending(&c.num);
        if num.ascending().iter().any(|&x| x != 0.0) {
            s_roots.extend(num.roots());
        }
        Ok(Self {
            tf: as_loop.discrete(method, sample_period_s)?,
            shifted: as_loop.discrete_shifted(method, sample_period_s)?,
            s_roots,
        })
    }

    /// C at z = 1 + δ.
    pub fn at(&self, delta: Complex64) -> Complex64 {
        self.shifted.eval_shifted(delta)
    }

    /// The compensated (main, cross) of the loop's (main, cross) at z = 1 + δ.
    pub fn outputs(&self, delta: Complex64, main: Complex64, cross: Complex64) -> [Complex64; 2] {
        let c = self.at(delta);
        [main + c * cross, cross - c * main]
    }

    /// The poles of C(z).
    pub fn z_poles(&self) -> Vec<Complex64> {
        self.tf.den().roots()
    }
}

/// The closed loop `cl` ([`super::closed_loop`]: outputs [M_x, M_y]) with its second
/// output replaced by M_y − C·M_x: the compensated main output is −that/H, as the loop's
/// is −M_y/H (x_c = x + C·y with x = −M_y/H, y = M_x/H). States: the loop's, then C's.
pub fn compensated_closed_loop(
    cl: &StateSpace,
    c: &SampledCompensator,
) -> Result<StateSpace, LtiError> {
    let k = StateSpace::from_tf(&c.tf)?;
    let (n, m) = (cl.order(), k.order());
    let nin = cl.b.ncols();
    let mut a = nalgebra::DMatrix::zeros(n + m, n + m);
    let mut b = nalgebra::DMatrix::zeros(n + m, nin);
    let mut cc = nalgebra::DMatrix::zeros(2, n + m);
    let mut d = cl.d.clone();
    let (kd, kc) = (k.d[(0, 0)], &k.c);
    a.view_mut((0, 0), (n, n)).copy_from(&cl.a);
    b.view_mut((0, 0), (n, nin)).copy_from(&cl.b);
    // C's input is −M_x = −(C_x x + D_x u).
    for i in 0..m {
        for j in 0..n {
            a[(n + i, j)] = -k.b[(i, 0)] * cl.c[(0, j)];
        }
        for j in 0..m {
            a[(n + i, n + j)] = k.a[(i, j)];
        }
        for j in 0..nin {
            b[(n + i, j)] = -k.b[(i, 0)] * cl.d[(0, j)];
        }
    }
    for j in 0..n {
        cc[(0, j)] = cl.c[(0, j)];
        cc[(1, j)] = cl.c[(1, j)] - kd * cl.c[(0, j)];
    }
    for j in 0..m {
        cc[(1, n + j)] = kc[(0, j)];
    }
    for j in 0..nin {
        d[(1, j)] = cl.d[(1, j)] - kd * cl.d[(0, j)];
    }
    Ok(StateSpace {
        a,
        b,
        c: cc,
        d,
        time: cl.time,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Tustin by hand: C = 1/(τs + 1), τ = 1e-3 at 1 kHz is (z + 1)/(3z − 1); the
    /// shifted form and the expanded one agree on the unit circle.
    #[test]
    fn first_order_by_hand() {
        let c = Compensator {
            num: vec![0.0, 1.0],
            den: vec![1e-3, 1.0],
        };
        let sc = SampledCompensator::new(&c, Discretization::Tustin, 1e-3).unwrap();
        for th in [0.01, 0.5, 2.0, 3.1] {
            let z = Complex64::from_polar(1.0, th);
            let want = (z + 1.0) / (3.0 * z - 1.0);
            assert!((sc.at(z - 1.0) - want).norm() < 1e-13 * want.norm(), "{th}");
            assert!((sc.tf.eval(z) - want).norm() < 1e-13 * want.norm(), "{th}");
        }
    }
}
