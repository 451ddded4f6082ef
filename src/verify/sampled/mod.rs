//! The sampled (digital) rebalance loop, exactly: the gyro's 4-state two-axis plant
//! through a zero-order hold, the controller mapped to z, the computation delay z^(−d),
//! the measured rates the torque commands over H (DESIGN.md, "The sampled loop").
//!
//! * `plant`: the continuous plant and its ZOH discretization.
//! * `mat2`, `point`: the 2×2 loop at one point (shared with s = jω, checked against the
//!   analog loop).
//! * `sampled_loop`: plant, controller and delay at one sampling.
//! * `poles`: the closed loop in state space, its z-poles and their map to s.
//! * `margins`, `channels`, `step`: margins, outputs and sensitivities on the unit circle
//!   up to Nyquist, and the discrete step response (settling to any band).
//! * `compensator`: the decoupling compensator in z, on the measured-rate samples.
//! * `outputs`: the compensated outputs, the worst cross error over a band, the settling
//!   time to any band.
//! * `metrics`: the entry point.
//! * `refusal`: what the sampled commands do not do yet.

mod channels;
mod compensator;
mod margins;
mod mat2;
mod metrics;
mod outputs;
mod plant;
mod point;
mod poles;
mod refusal;
mod sampled_loop;
mod step;

pub use compensator::{compensated_closed_loop, SampledCompensator};
pub use mat2::Mat2;
pub use metrics::{
    verify_sampled, verify_sampled_figures, verify_sampled_with, OptionalFigures, SampledMetrics,
    MAX_STEP_SAMPLES,
};
pub use outputs::{outputs_hz, settling_time_s, worst_cross_error_pct};
pub use plant::{continuous_plant, sampled_plant};
pub use point::LoopPoint;
pub use poles::{closed_loop, ZPole};
pub use refusal::{not_synthesized, unbuildable, NotSampled};
pub use sampled_loop::SampledLoop;
pub use step::step_samples;
