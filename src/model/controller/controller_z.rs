//! The controller as a DSP runs it: C(z) itself, mapped from the continuous structure
//! (`Controller::discrete`) or searched directly (`discretization: direct`), with its roots
//! as r − 1 for evaluation near z = 1 (DESIGN.md, "The sampled loop").

use super::Controller;
use crate::model::lti::c2d::{poly_of_roots, Discretization, ShiftedZpk};
use crate::model::lti::{LtiError, TransferFunction};
use crate::util::poly::Poly;
use num_complex::Complex64;

/// C(z) at one sample period: the coefficients and the roots of one controller.
#[derive(Debug, Clone, PartialEq)]
pub struct ControllerZ {
    /// C(z) = N(z)/D(z), descending powers of z, D monic, without the delay.
    pub tf: TransferFunction,
    /// C(z) in zero-pole-gain form with its roots as r − 1.
    pub shifted: ShiftedZpk,
}

impl ControllerZ {
    /// The continuous controller `c` mapped to z by `method` with period `sample_period_s`
    /// (`direct` is refused: it maps nothing).
    pub fn mapped(
        c: &Controller,
        method: Discretization,
        sample_period_s: f64,
    ) -> Result<Self, LtiError> {
        Ok(Self {
            shifted: c.discrete_shifted(method, sample_period_s)?,
            tf: c.discrete(method, sample_period_s)?,
        })
    }

    /// C(z) of its shifted zero-pole-gain form (roots closed under conjugation): N and D
    /// expanded from the roots, D monic.
    pub fn from_shifted(shifted: ShiftedZpk, sample_period_s: f64) -> Self {
        let one = Complex64::new(1.0, 0.0);
        let num = poly_of_roots(shifted.zeros_minus_one.iter().map(|r| r + one));
        let den = poly_of_roots(shifted.poles_minus_one.iter().map(|r| r + one));
        Self {
            tf: TransferFunction::discrete(num.scale(shifted.gain), den, sample_period_s),
            shifted,
        }
    }

    /// C(z) = num/den as a file writes it (descending powers of z): D made monic, the
    /// roots computed from the coefficients.
    pub fn from_coefficients(
        num: &[f64],
        den: &[f64],
        sample_period_s: f64,
    ) -> Result<Self, ControllerZError> {
        if num.iter().chain(den).any(|x| !x.is_finite()) {
            return Err(ControllerZError::NotFinite);
        }
        let (n, d) = (Poly::from_descending(num), Poly::from_descending(den));
        if d.leading() == 0.0 {
            return Err(ControllerZError::ZeroDenominator);
        }
        if n.leading() != 0.0 && n.degree() > d.degree() {
            return Err(ControllerZError::Improper {
                num_degree: n.degree(),
                den_degree: d.degree(),
            });
        }
        let lead = d.leading();
        let (n, d) = (n.scale(1.0 / lead), d.scale(1.0 / lead));
        let minus_one = |p: &Poly| -> Vec<Complex64> {
            match p.ascending().iter().all(|&c| c == 0.0) {
                true => Vec::new(),
                false => p.roots().into_iter().map(|r| r - 1.0).collect(),
            }
        };
        let shifted = ShiftedZpk {
            gain: n.leading(),
            zeros_minus_one: minus_one(&n),
            poles_minus_one: minus_one(&d),
        };
        Ok(Self {
            tf: TransferFunction::discrete(n, d, sample_period_s),
            shifted,
        })
    }
}

/// Why written coefficients are no C(z).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ControllerZError {
    NotFinite,
    ZeroDenominator,
    /// More zeros than poles: C(z) would need future samples.
    Improper {
        num_degree: usize,
        den_degree: usize,
    },
}

impl std::fmt::Display for ControllerZError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ControllerZError::NotFinite => f.write_str("every coefficient must be finite"),
            ControllerZError::ZeroDenominator => f.write_str("the denominator is zero"),
            ControllerZError::Improper {
                num_degree,
                den_degree,
            } => write!(
                f,
                "num has degree {num_degree}, above den's {den_degree}: C(z) would need \
                 future samples"
            ),
        }
    }
}

impl std::error::Error for ControllerZError {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::LoopParams;

    /// The mapped C(z), rebuilt from its roots and from its coefficients, agrees with
    /// itself on the unit circle.
    #[test]
    fn three_forms_agree() {
        let c: Controller = LoopParams {
            k: 0.4,
            t1: 0.046,
            t2: 2.6e-4,
        }
        .into();
        let ts = 2.5e-4;
        let m = ControllerZ::mapped(&c, Discretization::Tustin, ts).unwrap();
        let r = ControllerZ::from_shifted(m.shifted.clone(), ts);
        let (num, den) = (m.tf.num().descending(), m.tf.den().descending());
        let w = ControllerZ::from_coefficients(&num, &den, ts).unwrap();
        for th in [1e-3, 0.1, 1.0, 3.0] {
            let d = Complex64::from_polar(1.0, th) - 1.0;
            let want = m.tf.eval(1.0 + d);
            // The roots of written coefficients split Tustin's double zero at z = −1 by
            // about √ε: near Nyquist, seven digits.
            for (got, tol) in [
                (r.shifted.eval_shifted(d), 1e-9),
                (r.tf.eval(1.0 + d), 1e-9),
                (w.shifted.eval_shifted(d), 1e-7),
            ] {
                assert!(
                    (got - want).norm() < tol * want.norm(),
                    "{th}: {got} {want}"
                );
            }
        }
        assert_eq!(
            ControllerZ::mapped(&c, Discretization::Direct, ts),
            Err(LtiError::NoMap)
        );
        assert!(matches!(
            ControllerZ::from_coefficients(&[1.0, 0.0, 0.0], &[1.0, 0.5], ts),
            Err(ControllerZError::Improper { .. })
        ));
        assert_eq!(
            ControllerZ::from_coefficients(&[1.0], &[0.0], ts),
            Err(ControllerZError::ZeroDenominator)
        );
    }
}
