//! The decoupling compensator on the sampled loop, as a DSP runs it: C(s) mapped to z by
//! the loop's own discretization, acting on the measured-rate samples (the torque commands
//! over H) as the analog one acts on the measured rates, x_c = x + C·y, y_c = y − C·x.
//! It is outside the loop: stability, margins and sensitivities are the loop's; the
//! channel figures and the step are of the compensated outputs.

use crate::model::lti::c2d::{self, Discretization};
use crate::model::lti::{LtiError, StateSpace, TransferFunction};
use crate::model::Compensator;
use crate::util::poly::Poly;
use num_complex::Complex64;

/// C(z) of a compensator at one sampling.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledCompensator {
    /// C(z), descending powers of z, den monic.
    pub tf: TransferFunction,
    /// The continuous compensator's poles and zeros (rad/s): where the searches cluster.
    pub s_roots: Vec<Complex64>,
}

/// Roots with each cluster of near-equal ones (within 10⁻⁶ relative) replaced by its
/// mean: a multiple root, such as the (τs + 1)^n of a designed compensator, is computed
/// split by about √ε, its mean to rounding.
fn merged(mut roots: Vec<Complex64>) -> Vec<Complex64> {
    let n = roots.len();
    let mut done = vec![false; n];
    for i in 0..n {
        if done[i] {
            continue;
        }
        let near: Vec<usize> = (i..n)
            .filter(|&j| !done[j] && (roots[j] - roots[i]).norm() <= 1e-6 * roots[i].norm())
            .collect();
        let mean = near.iter().map(|&j| roots[j]).sum::<Complex64>() / near.len() as f64;
        for &j in &near {
            roots[j] = mean;
            done[j] = true;
        }
    }
    roots
}

/// The ZOH equivalent of num/den: D + C (zI − Φ)⁻¹ Γ of its realization's hold matrices,
/// N(z) and D(z) = det(zI − Φ) both from the Faddeev–LeVerrier recursion on Φ (no roots:
/// a designed compensator's (τs + 1)^n is a multiple root, and its direct term nearly
/// cancels its DC gain, so N and D must be of one Φ to keep C(1) = C(0)).
fn zoh(num: &Poly, den: &Poly, ts: f64) -> Result<TransferFunction, LtiError> {
    let ss = StateSpace::from_tf(&TransferFunction::continuous(num.clone(), den.clone()))?.zoh(ts);
    let n = ss.order();
    let (phi, gam, c, d) = (&ss.a, &ss.b, &ss.c, ss.d[(0, 0)]);
    // det(zI − Φ) = Σ a_k z^k (a_n = 1), adj(zI − Φ) = Σ_{k=1..n} M_k z^(n−k).
    let mut a = vec![0.0; n + 1];
    a[n] = 1.0;
    let mut m = nalgebra::DMatrix::<f64>::zeros(n, n);
    let mut adj_terms = Vec::with_capacity(n);
    for k in 1..=n {
        m = phi * &m + nalgebra::DMatrix::<f64>::identity(n, n) * a[n + 1 - k];
        adj_terms.push((c * &m * gam)[(0, 0)]);
        a[n - k] = -(phi * &m).trace() / k as f64;
    }
    // N(z) = Σ_k (C M_k Γ) z^(n−k) + d det(zI − Φ), ascending.
    let mut nz: Vec<f64> = a.iter().map(|x| d * x).collect();
    for (k, v) in adj_terms.iter().enumerate() {
        nz[n - 1 - k] += v;
    }
    Ok(TransferFunction::discrete(
        Poly::from_ascending(&nz),
        Poly::from_ascending(&a),
        ts,
    ))
}

impl SampledCompensator {
    /// C(s) = num/den mapped to z by `method` with period `sample_period_s` (the maps of
    /// the loop's controller: `model::lti::c2d`), from num/den (Tustin) or from its
    /// realization and poles (ZOH) or its poles and zeros (matched). With `direct` (the
    /// loop's C(z) searched, not mapped) the compensator, a continuous design, is mapped by
    /// Tustin.
    pub fn new(
        c: &Compensator,
        method: Discretization,
        sample_period_s: f64,
    ) -> Result<Self, LtiError> {
        let ts = sample_period_s;
        let (num, den) = (Poly::from_descending(&c.num), Poly::from_descending(&c.den));
        let poles = merged(den.roots());
        let zeros = match num.ascending().iter().all(|&x| x == 0.0) {
            true => Vec::new(),
            false => merged(num.roots()),
        };
        let tf = match method {
            Discretization::Tustin
            | Discretization::TustinPrewarp { .. }
            | Discretization::Direct => {
                c2d::bilinear(&num, &den, c2d::tustin_constant(method, ts), ts)
            }
            Discretization::Zoh => zoh(&num, &den, ts)?,
            Discretization::Matched => {
                c2d::matched(num.leading() / den.leading(), &zeros, &poles, ts)
            }
        };
        let mut s_roots = poles;
        s_roots.extend(zeros);
        Ok(Self { tf, s_roots })
    }

    /// C at z = 1 + δ (its poles are off z = 1: the expanded coefficients keep their
    /// digits there).
    pub fn at(&self, delta: Complex64) -> Complex64 {
        self.tf.eval(1.0 + delta)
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

    /// Tustin by hand: C = 1/(τs + 1), τ = 1e-3 at 1 kHz is (z + 1)/(3z − 1).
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
        }
    }

    /// A double pole, (τs + 1)², keeps the ZOH's DC gain to rounding: C(1) = C(0).
    #[test]
    fn zoh_of_a_double_pole_keeps_the_dc_gain() {
        let c = Compensator {
            num: vec![
                -5.123064386694982e-7,
                3.4828145322776606e-4,
                -1.4406497746691834e-4,
            ],
            den: vec![2.7427756847640824e-7, 1.0474303193557235e-3, 1.0],
        };
        for rate_hz in [2e3, 1e4, 1e5] {
            let sc = SampledCompensator::new(&c, Discretization::Zoh, 1.0 / rate_hz).unwrap();
            let dc = sc.at(Complex64::new(0.0, 0.0)).re;
            let want = -1.4406497746691834e-4;
            assert!((dc - want).abs() <= 1e-9 * want.abs(), "{rate_hz}: {dc}");
        }
    }
}
