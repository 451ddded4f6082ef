//! The verifier: exact metrics of a closed rebalance loop.
//!
//! Stability comes from the roots of the closed-loop characteristic polynomial. Every
//! frequency-domain figure (crossings, bandwidth, peak, band maxima) is found by bracketing
//! on a frequency range chosen from the loop's own time constants, H/A and K/H, made denser
//! near every lightly damped pole and subdivided where the response turns quickly, and then
//! refined by root-finding (Brent) or golden-section search — never read off grid points.
//! This module shares no code with the synthesis (whose searches use gridded shortcuts): it
//! only reads the model, so it is an independent check of every design.
//!
//! * `poles`: closed-loop poles (stability).
//! * `grid`: the search range and the adaptive frequency sampling.
//! * `margins`: gain and phase crossings, loop-at-a-time and simultaneous.
//! * `channels`: the outputs over frequency (bandwidth, peak, cross errors, band maxima).
//! * `robustness`: σ_max peaks of S, T and (S − T)/2 of the 2×2 loop (disk margin),
//!   damping and decay rate of the closed-loop poles.
//! * `step`: the step response by partial fractions; `step_sim`: by simulation.
//! * `metrics`: the `verify` entry point and what it reports.
//! * `electronics`: rate noise, resolution and range from `electronics:`.
//! * `sampled`: the same figures of the loop sampled through a hold, with a delay.
//! * `checks`, `robust`, `catalog`: requirements against metrics, tolerance boxes, Table 1.

pub mod catalog;
mod channels;
pub mod checks;
pub mod electronics;
mod grid;
mod margins;
mod metrics;
mod poles;
pub mod robust;
mod robustness;
pub mod sampled;
mod step;
mod step_sim;
pub mod unit;

pub use channels::{outputs_at, outputs_hz, worst_cross_error_pct};
pub use grid::search_range_rad_s;
pub use margins::{
    loop_at_a_time_margins, simultaneous_margins, GainCrossing, Margins, PhaseCrossing,
};
pub use metrics::{verify, ChannelMetrics, Metrics};
pub use poles::{closed_loop_poles, Pole};
pub use robustness::{robustness, DiskMargin, Robustness, SigmaPeak};
pub use step::{settling_time_s, StepMetrics};
pub use step_sim::{simulate_step, simulate_step_samples, simulate_step_uniform, StepOutput};
