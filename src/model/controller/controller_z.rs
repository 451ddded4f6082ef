//! The controller as a DSP runs it: C(z) itself, mapped from the continuous structure
//! (`Controller::discrete`) or searched directly (`discretization: direct`, then the
//! design's controller is [`Controller::Discrete`]), with its roots as r − 1 for
//! evaluation near z = 1 (DESIGN.md, "The sampled loop").

use super::{Controller, Zpk};
use crate::model::lti::c2d::{poly_of_roots, Discretization, ShiftedZpk};
use crate::model::lti::{LtiError, TransferFunction};
use crate::util::poly::Poly;
use num_complex::Complex64;

/// How near z = 1 (as |r − 1|) a pole of C(z) counts as the integrator's.
const INTEGRATOR_TOLERANCE: f64 = 1e-8;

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
    /// (`direct` maps nothing and is refused; C(z) itself, [`Controller::Discrete`], is
    /// its own with `direct` at its period, and refuses any map or other period).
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

    /// The sample period C(z) runs at, s.
    pub fn sample_period_s(&self) -> f64 {
        self.tf.time().sample_period_s().unwrap_or(f64::NAN)
    }

    /// The sample rate C(z) runs at, Hz.
    pub fn rate_hz(&self) -> f64 {
        1.0 / self.sample_period_s()
    }

    /// The integrator's gain lim_{z→1} (z − 1)/Ts · C(z), N·m/(rad·s), where C(z) has one
    /// pole at z = 1 (within 1e-8: a root computed from written coefficients carries
    /// rounding), else None: lim s·Q(s) of [`ControllerZ::continuous_zpk`], and of a PI
    /// structure mapped by Tustin or matched its K/T1.
    pub fn integrator_gain(&self) -> Option<f64> {
        let at_one = |r: &&Complex64| r.norm() <= INTEGRATOR_TOLERANCE;
        let poles = &self.shifted.poles_minus_one;
        if poles.iter().filter(at_one).count() != 1 {
            return None;
        }
        let num: Complex64 = self.shifted.zeros_minus_one.iter().map(|r| -r).product();
        let den: Complex64 = poles.iter().filter(|r| !at_one(r)).map(|r| -r).product();
        Some((self.shifted.gain * num / den).re / self.sample_period_s())
    }

    /// The gain that [`Controller::gain`] reads and [`ControllerZ::with_gain`] sets: the
    /// integrator's gain where C(z) has one, else C(1).
    pub fn gain(&self) -> f64 {
        self.integrator_gain()
            .unwrap_or_else(|| self.shifted.eval_shifted(Complex64::new(0.0, 0.0)).re)
    }

    /// C(z) scaled so that [`ControllerZ::gain`] is `k` (its roots kept).
    pub fn with_gain(&self, k: f64) -> Self {
        let f = k / self.gain();
        let mut shifted = self.shifted.clone();
        shifted.gain *= f;
        Self {
            tf: TransferFunction::discrete(
                self.tf.num().scale(f),
                self.tf.den().clone(),
                self.sample_period_s(),
            ),
            shifted,
        }
    }

    /// The continuous controller whose Tustin map at C(z)'s period is C(z): s = c (z − 1)/
    /// (z + 1), c = 2/Ts, inverted, each root r to s = c (r − 1)/(r + 1) (a root at z = −1
    /// to s = ∞; the integrator's pole to s = 0), and a zero at s = c for each pole C(z) has
    /// above its zeros. This is what
    /// the s-domain forms of a [`Controller::Discrete`] are: on s = jω below Nyquist it is
    /// C(z) at the frequency Tustin warps ω to, 2/Ts·atan(ωTs/2).
    pub fn continuous_zpk(&self) -> Zpk {
        let c = 2.0 / self.sample_period_s();
        // Each (z − r) is ((1 + r) s + c (1 − r))/(c − s): its factor and its s-root.
        let factor = |d: &Complex64| -> (Complex64, Option<Complex64>) {
            let one_plus = 2.0 + d;
            if one_plus.norm() == 0.0 {
                (Complex64::new(2.0 * c, 0.0), None)
            } else {
                (one_plus, Some(c * d / one_plus))
            }
        };
        let z: Vec<_> = self.shifted.zeros_minus_one.iter().map(factor).collect();
        // The integrator's pole (within rounding of z = 1, as `integrator_gain` counts it)
        // at s = 0 exactly.
        let origin = Complex64::new(0.0, 0.0);
        let p: Vec<_> = self
            .shifted
            .poles_minus_one
            .iter()
            .map(|d| match d.norm() <= INTEGRATOR_TOLERANCE {
                true => factor(&origin),
                false => factor(d),
            })
            .collect();
        let excess = p.len().saturating_sub(z.len());
        let k: Complex64 = z.iter().map(|f| f.0).product::<Complex64>()
            / p.iter().map(|f| f.0).product::<Complex64>();
        let sign = if excess % 2 == 0 { 1.0 } else { -1.0 };
        let mut zeros: Vec<Complex64> = z.iter().filter_map(|f| f.1).collect();
        zeros.extend(std::iter::repeat_n(Complex64::new(c, 0.0), excess));
        Zpk {
            gain: sign * self.shifted.gain * k.re,
            zeros,
            poles: p.iter().filter_map(|f| f.1).collect(),
            rounding: 1e-6,
        }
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

    /// C(z) itself as a controller: its own C(z) with `direct` at its period, every map
    /// and other period refused; its s-domain form is the controller whose Tustin map it
    /// is (so the paper's loop mapped by Tustin gives back its Q(s)), and its integrator's
    /// gain is K/T1.
    #[test]
    fn discrete_controller_is_its_own_c_of_z() {
        let lp = LoopParams {
            k: 0.4,
            t1: 0.046,
            t2: 2.6e-4,
        };
        let c: Controller = lp.into();
        let ts = 2.5e-4;
        let cz = ControllerZ::mapped(&c, Discretization::Tustin, ts).unwrap();
        let d = Controller::Discrete(cz.clone());
        assert_eq!(d.discrete(Discretization::Direct, ts).unwrap(), cz.tf);
        assert_eq!(
            ControllerZ::mapped(&d, Discretization::Direct, ts).unwrap(),
            cz
        );
        assert_eq!(
            d.discrete(Discretization::Tustin, ts),
            Err(LtiError::NotMapped { method: "tustin" })
        );
        assert!(matches!(
            d.discrete_shifted(Discretization::Direct, ts / 2.0),
            Err(LtiError::OtherRate { .. })
        ));
        assert_eq!(c.discrete(Discretization::Direct, ts), Err(LtiError::NoMap));
        for w in [1.0, 100.0, 3000.0, 10000.0] {
            let s = Complex64::new(0.0, w);
            let (a, b) = (d.q(s), c.q(s));
            assert!((a - b).norm() <= 1e-9 * b.norm(), "{w}: {a} vs {b}");
            let (n, den) = d.num_den();
            let q = n.eval(s) / den.eval(s);
            assert!((q - b).norm() <= 1e-9 * b.norm(), "{w}: {q} vs {b}");
        }
        let ki = cz.integrator_gain().unwrap();
        assert!((ki - lp.k / lp.t1).abs() <= 1e-9 * ki, "{ki}");
        assert_eq!(d.loop_gain(), None);
        assert!(d.params().is_empty() && d.as_pi_double_lag().is_none());
        let half = d.with_gain(0.5 * d.gain());
        assert!((half.gain() - 0.5 * d.gain()).abs() <= 1e-12 * d.gain());
    }
}
