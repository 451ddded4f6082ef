//! The sampled rebalance loop: the ZOH plant, the controller in z (mapped, or given as
//! searched directly), the delay z^(−d).

use super::mat2::Mat2;
use super::plant::{sampled_plant, ZohPlant};
use super::point::{
    eigen_loops, loop_at_a_time, loop_point, symmetric_loop_gains, LoopGains, LoopPoint,
};
use crate::model::controller::ControllerZ;
use crate::model::lti::c2d::ShiftedZpk;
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
    /// C(z) with its roots as r − 1, for evaluation near z = 1.
    controller_shifted: ShiftedZpk,
    /// The plant's response in closed form.
    plant_z: ZohPlant,
}

impl SampledLoop {
    /// The loop with `rs`'s controller mapped to z by `sampling.discretization`, or with
    /// its own C(z) where it is one ([`crate::model::Controller::Discrete`], `direct` at
    /// its rate; refused otherwise): the one place the loop's C(z) comes from.
    pub fn new(rs: &RateSensor, sampling: Sampling) -> Result<Self, LtiError> {
        let ts = sampling.sample_period_s();
        let cz = ControllerZ::mapped(&rs.controller, sampling.discretization, ts)?;
        Ok(Self {
            plant_z: ZohPlant::new(&rs.gyro, ts),
            controller_shifted: cz.shifted,
            plant: sampled_plant(&rs.gyro, ts),
            controller: cz.tf,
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
        1.0 + self.delta_of(w_rad_s)
    }

    /// δ = z − 1 = 2j sin(θ/2) e^(jθ/2), θ = ωTs: accurate near z = 1.
    pub fn delta_of(&self, w_rad_s: f64) -> Complex64 {
        if w_rad_s == self.nyquist_rad_s() {
            return Complex64::new(-2.0, 0.0);
        }
        let th = w_rad_s * self.sample_period_s();
        Complex64::new(0.0, 2.0 * (0.5 * th).sin()) * Complex64::from_polar(1.0, 0.5 * th)
    }

    /// The feedback C(z) z^(−d) at z = 1 + δ.
    pub fn feedback_at(&self, delta: Complex64) -> Complex64 {
        self.controller_shifted.eval_shifted(delta)
            * (1.0 + delta).powi(-(self.sampling.delay_samples as i32))
    }

    /// The plant's 2×2 response at z = 1 + δ: C (δ I − (Φ − I))⁻¹ Γ ([`ZohPlant`]).
    pub fn plant_at(&self, delta: Complex64) -> Mat2 {
        self.plant_z.at(delta)
    }

    /// The return ratios at ω (rad/s, 0 < ω <= Nyquist): [`SampledLoop::at`]'s, without
    /// the outputs, from the plant's symmetric form ([`symmetric_loop_gains`]).
    pub fn gains_at(&self, w_rad_s: f64) -> LoopGains {
        let delta = self.delta_of(w_rad_s);
        let (d, a) = self.plant_z.parts(delta);
        symmetric_loop_gains(d, a, self.feedback_at(delta))
    }

    /// The eigen-loops (`complex_pos`, `complex_neg_conj`) at ω alone: [`SampledLoop::gains_at`]'s,
    /// for the searches that read nothing else.
    pub fn eigen_loops_at(&self, w_rad_s: f64) -> (Complex64, Complex64) {
        let delta = self.delta_of(w_rad_s);
        let (d, a) = self.plant_z.parts(delta);
        eigen_loops(d, a, self.feedback_at(delta))
    }

    /// The loop-at-a-time return ratio at ω alone: [`SampledLoop::gains_at`]'s.
    pub fn loop_at_a_time_at(&self, w_rad_s: f64) -> Complex64 {
        let delta = self.delta_of(w_rad_s);
        let (d, a) = self.plant_z.parts(delta);
        loop_at_a_time(d, a, self.feedback_at(delta))
    }

    /// The loop at ω (rad/s, 0 < ω <= Nyquist).
    pub fn at(&self, w_rad_s: f64) -> LoopPoint {
        let delta = self.delta_of(w_rad_s);
        loop_point(
            &self.plant_at(delta),
            self.feedback_at(delta),
            w_rad_s,
            self.rs.gyro.h,
        )
    }
}
