//! The verifier of one real (possibly asymmetric) unit, on the real 2×2 model only
//! (`model::unit::UnitLoop`). With K_x ≠ K_y the two channels are no
//! longer one complex-coefficient loop, so nothing here uses `RateSensor` or its complex
//! loop: every figure comes from the 2×2 matrices at s = jω or from the state matrix F.
//!
//! * poles: eigenvalues of F (stability, least damping, decay rate);
//! * loop-at-a-time margins per channel: the 2×2 loop broken at the torquer input of one
//!   channel with the other closed; every crossing, bracketed on the verifier's grid (with
//!   polynomial seeds) and refined by Brent's method on the broken loop;
//! * σ_max peaks of S, T and (S − T)/2 of the 2×2 output loop L = P K (balanced disk
//!   margin α = 1/max σ_max((S − T)/2), as `verify::robustness` defines it), golden-section
//!   refined;
//! * simultaneous margins: the same gain (phase) change in both channels, from the
//!   eigenloci of L(jω) (`simultaneous`);
//! * per input axis: bandwidth, main peak, cross errors (compensated if the unit loop has a
//!   compensator), worst cross error over a band, and the main output's unit-step response
//!   (overshoot, peak and 2 % settling time) from the modes of the state matrix (`step`).
//!
//! Naming: *channel* x is the loop that drives the x torquer (its sensor reads β); *axis* x
//! is the case axis of the input rate (its main output w_x_meas = −M_y/H comes from channel
//! y's torquer). See `model::unit`.

pub mod checks;
mod loops;
mod outputs;
mod simultaneous;
mod step;

pub use loops::{
    broken_loop, broken_loop_tf, input_loop, loop_at_a_time_margins, output_loop,
    search_range_rad_s, sigma_disk, sigma_max, sigma_s, sigma_t, unit_robustness,
};
pub use outputs::{
    axis_metrics, cross_error_pct, outputs_at, worst_cross_error_pct, AxisMetrics, Outputs,
};
pub use simultaneous::{eigenvalues, simultaneous_margins};
pub use step::{
    main_output_model, simulate_unit_step, simulate_unit_step_samples, unit_step_metrics,
    MainOutputModel,
};

use super::margins::Margins;
use super::poles::Pole;
use super::robustness::Robustness;
use crate::model::unit::{Axis, UnitLoop};
use num_complex::Complex64;
use std::f64::consts::TAU;

/// Everything the 2×2 verifier reports about one unit closed by a design's loop.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct UnitMetrics {
    /// The unit's name.
    pub unit: String,
    pub stable: bool,
    /// Eigenvalues of the closed-loop state matrix, sorted by frequency then imaginary part.
    pub poles: Vec<Pole>,
    /// Loop-at-a-time margins of channel x and channel y, the other channel closed.
    pub loop_at_a_time: [Margins; 2],
    /// Simultaneous margins: the same gain (phase) change in both channels, from the
    /// eigenloci of L(jω), ω > 0.
    pub simultaneous: Margins,
    /// σ_max peaks of S and T, disk margin, damping and decay of the 2×2 loop.
    pub robustness: Robustness,
    /// Outputs of the loop alone, for a rate about x and about y.
    pub loop_outputs: [AxisMetrics; 2],
    /// Outputs after the compensator (None without one).
    pub compensated: Option<[AxisMetrics; 2]>,
    /// Frequency range the analysis searched, Hz.
    pub freq_range_hz: [f64; 2],
}

impl UnitMetrics {
    /// The outputs a user reads: compensated if there is a compensator, else the loop's.
    pub fn outputs(&self) -> &[AxisMetrics; 2] {
        self.compensated.as_ref().unwrap_or(&self.loop_outputs)
    }
}

/// Closed-loop poles of the unit: the eigenvalues of its state matrix.
pub fn unit_poles(ul: &UnitLoop) -> Vec<Pole> {
    super::poles::sorted_poles(ul.poles())
}

/// Full verification of a unit loop on the 2×2 model; cross errors at `cross_at_hz`.
pub fn verify_unit(ul: &UnitLoop, cross_at_hz: &[f64]) -> UnitMetrics {
    let poles = unit_poles(ul);
    let stable = !poles.is_empty() && poles.iter().all(|p| p.re < 0.0);
    let roots: Vec<Complex64> = poles.iter().map(|p| Complex64::new(p.re, p.im)).collect();
    let per_axis =
        |which| [Axis::X, Axis::Y].map(|a| axis_metrics(ul, which, a, cross_at_hz, &roots));
    let (lo, hi) = search_range_rad_s(ul);
    UnitMetrics {
        unit: ul.unit.name.clone(),
        stable,
        robustness: unit_robustness(ul, &poles),
        poles,
        loop_at_a_time: [Axis::X, Axis::Y].map(|c| loop_at_a_time_margins(ul, c)),
        simultaneous: simultaneous_margins(ul),
        loop_outputs: per_axis(Outputs::Loop),
        compensated: ul
            .compensator
            .as_ref()
            .map(|_| per_axis(Outputs::Compensated)),
        freq_range_hz: [lo / TAU, hi / TAU],
    }
}
