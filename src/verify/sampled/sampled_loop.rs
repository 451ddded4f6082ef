//! The sampled rebalance loop: the ZOH plant, the controller mapped to z, the delay z^(−d).

use super::mat2::Mat2;
use super::plant::{response_2x2, sampled_plant};
use super::point::{loop_point, LoopPoint};
use crate::model::lti::{LtiError, StateSpace, TransferFunction};
use crate::model::RateSensor;
use crate::spec::sampling::Sampling;
use num_complex::Complex64;
use std::f64::consts::PI;

/// One gyro and controller at one sampling.
#[derive(Debug, Clone)]
pub struct SampledLoop {
    pub rs: RateSensor,
    pub sampling: Sampling,
    /// The plant's ZOH discretization (4 states, torques in, angles out).
    pub plant: StateSpace,
    /// C(z), no delay (den monic).
    pub controller: TransferFunction,
}

impl SampledLoop {
    pub fn new(rs: &RateSensor, sampling: Sampling) -> Result<Self, LtiError> {
        let ts = sampling.sample_period_s();
        Ok(Self {
            plant: sampled_plant(&rs.gyro, ts),
            controller: rs.controller.discrete(sampling.discretization, ts)?,
            rs: rs.clone(),
            sampling,
        })
    }

    pub fn sample_period_s(&self) -> f64 {
        self.sampling.sample_period_s()
    }

    /// The Nyquist frequency, rad/s.
    pub fn nyquist_rad_s(&self) -> f64 {
        PI * self.sampling.rate_hz
    }

    /// z = e^(jωTs), exactly −1 at Nyquist.
    pub fn z_of(&self, w_rad_s: f64) -> Complex64 {
        if w_rad_s == self.nyquist_rad_s() {
            Complex64::new(-1.0, 0.0)
        } else {
            Complex64::from_polar(1.0, w_rad_s * self.sample_period_s())
        }
    }

    /// The feedback C(z) z^(−d) at z.
    pub fn feedback_at(&self, z: Complex64) -> Complex64 {
        self.controller.eval(z) * z.powi(-(self.sampling.delay_samples as i32))
    }

    /// The plant's 2×2 response at z.
    pub fn plant_at(&self, z: Complex64) -> Mat2 {
        response_2x2(&self.plant, z)
    }

    /// The loop at ω (rad/s, 0 < ω <= Nyquist).
    pub fn at(&self, w_rad_s: f64) -> LoopPoint {
        let z = self.z_of(w_rad_s);
        loop_point(
            &self.plant_at(z),
            self.feedback_at(z),
            w_rad_s,
            self.rs.gyro.h,
        )
    }
}
