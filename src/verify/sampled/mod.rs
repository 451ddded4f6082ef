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
//!   up to Nyquist, and the discrete step response.
//! * `metrics`: the entry point.
//! * `refusal`: what a design may carry that the sampled loop is not verified for yet.

mod channels;
mod margins;
mod mat2;
mod metrics;
mod plant;
mod point;
mod poles;
mod refusal;
mod sampled_loop;
mod step;

pub use mat2::Mat2;
pub use metrics::{verify_sampled, SampledMetrics, MAX_STEP_SAMPLES};
pub use plant::{continuous_plant, sampled_plant};
pub use point::LoopPoint;
pub use poles::{closed_loop, ZPole};
pub use refusal::{not_sampled, unbuildable, NotSampled, SAMPLED_SETTLING_BANDS_PCT};
pub use sampled_loop::SampledLoop;
pub use step::step_samples;
