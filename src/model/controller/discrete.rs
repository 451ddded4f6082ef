//! A controller's difference equation at a sample rate: Q(s) mapped to z.

use super::{Controller, ControllerZ};
use crate::model::lti::c2d::{self, Discretization};
use crate::model::lti::{LtiError, TransferFunction};

impl Controller {
    /// [`Controller::discrete`] in shifted zero-pole-gain form (roots as r − 1), the form
    /// that evaluates accurately near z = 1.
    pub fn discrete_shifted(
        &self,
        method: Discretization,
        sample_period_s: f64,
    ) -> Result<c2d::ShiftedZpk, LtiError> {
        if let Controller::Discrete(cz) = self {
            return own(cz, method, sample_period_s).map(|cz| cz.shifted.clone());
        }
        let tf = self.discrete(method, sample_period_s)?;
        let z = self.zpk();
        Ok(c2d::shifted_zpk(
            method,
            z.gain,
            &z.zeros,
            &z.poles,
            &tf,
            sample_period_s,
        ))
    }

    /// Q mapped to z with sample period `sample_period_s` (N/D with D monic, descending
    /// powers of z; no delay): Tustin and prewarped Tustin from num/den, the zero-order
    /// hold from the realization and the exact poles, matched from the zero-pole-gain form;
    /// `direct` maps nothing: [`Controller::Discrete`] gives its own C(z) with `direct` at
    /// its period (and refuses every map and every other period), any other controller is
    /// refused.
    pub fn discrete(
        &self,
        method: Discretization,
        sample_period_s: f64,
    ) -> Result<TransferFunction, LtiError> {
        if let Controller::Discrete(cz) = self {
            return own(cz, method, sample_period_s).map(|cz| cz.tf.clone());
        }
        match method {
            Discretization::Tustin | Discretization::TustinPrewarp { .. } => {
                let (n, d) = self.num_den();
                let c = c2d::tustin_constant(method, sample_period_s);
                Ok(c2d::bilinear(&n, &d, c, sample_period_s))
            }
            Discretization::Zoh => {
                c2d::zoh(&self.state_space()?, &self.zpk().poles, sample_period_s)
            }
            Discretization::Matched => {
                let z = self.zpk();
                Ok(c2d::matched(z.gain, &z.zeros, &z.poles, sample_period_s))
            }
            Discretization::Direct => Err(LtiError::NoMap),
        }
    }
}

/// C(z) itself at `sample_period_s` with `direct` (to 1e-12 relative of the period: a rate
/// written to a file and read back); any map or other period refused.
fn own(
    cz: &ControllerZ,
    method: Discretization,
    sample_period_s: f64,
) -> Result<&ControllerZ, LtiError> {
    if method != Discretization::Direct {
        return Err(LtiError::NotMapped {
            method: method.name(),
        });
    }
    let ts = cz.sample_period_s();
    if (sample_period_s / ts - 1.0).abs() > 1e-12 {
        return Err(LtiError::OtherRate {
            rate_hz: 1.0 / sample_period_s,
            its_rate_hz: 1.0 / ts,
        });
    }
    Ok(cz)
}
