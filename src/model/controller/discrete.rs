//! A controller's difference equation at a sample rate: Q(s) mapped to z.

use super::Controller;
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
    /// `direct` is refused (no map: [`super::ControllerZ`] is given).
    pub fn discrete(
        &self,
        method: Discretization,
        sample_period_s: f64,
    ) -> Result<TransferFunction, LtiError> {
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
