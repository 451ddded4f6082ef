//! The sampled loop in a written design: `sampling:` as the spec gave it, and
//! `controller_z:`, the discrete controller exactly (descending powers of z, its delay
//! apart) so that any tool rebuilds the loop. With a map, `controller_z` is output only (a
//! design is judged from its controller and `sampling:`); with `direct` it is the
//! controller the loop is judged with.

use super::design::Num;
use crate::model::Controller;
use crate::spec::sampling::Sampling;
use serde::{Deserialize, Serialize};

/// `sampling: {rate_hz, delay_samples, discretization, prewarp_hz}`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct SamplingRecord {
    pub rate_hz: Num,
    pub delay_samples: usize,
    pub discretization: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub prewarp_hz: Option<Num>,
}

impl SamplingRecord {
    pub fn new(s: &Sampling) -> Self {
        Self {
            rate_hz: Num(s.rate_hz),
            delay_samples: s.delay_samples,
            discretization: s.discretization.name().to_string(),
            prewarp_hz: s.discretization.prewarp_hz().map(Num),
        }
    }
}

/// `controller_z: {num, den, rate_hz, delay_samples}`: the torque command is
/// z^(−delay_samples)·num(z)/den(z) times the angle samples (den monic).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ControllerZRecord {
    pub num: Vec<Num>,
    pub den: Vec<Num>,
    pub rate_hz: Num,
    pub delay_samples: usize,
}

impl ControllerZRecord {
    /// C(z) at `s`: the controller mapped to z as `s` says, or C(z) itself where the
    /// controller is one (None where the loop has no C(z) there).
    pub fn new(c: &Controller, s: &Sampling) -> Option<Self> {
        let tf = c.discrete(s.discretization, s.sample_period_s()).ok()?;
        let nums = |v: Vec<f64>| v.into_iter().map(Num).collect();
        Some(Self {
            num: nums(tf.num().descending()),
            den: nums(tf.den().descending()),
            rate_hz: Num(s.rate_hz),
            delay_samples: s.delay_samples,
        })
    }
}
