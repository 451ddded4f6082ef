//! What the verifier reports about one design, and the `verify` entry point.

use super::channels::channel_metrics;
use super::grid::search_range_rad_s;
use super::margins::{loop_at_a_time_margins, simultaneous_margins, Margins};
use super::poles::{closed_loop_poles, Pole};
use super::robustness::{robustness, Robustness};
use super::step::StepMetrics;
use crate::model::{Compensator, RateSensor};
use crate::spec::Requirement;
use num_complex::Complex64;
use std::f64::consts::TAU;

/// Frequency-domain figures of one pair of outputs (main, cross), either of the loop alone
/// or of the compensated outputs.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ChannelMetrics {
    /// Lowest frequency where |main| falls below 1/√2, Hz (None: not within the range).
    pub bandwidth_hz: Option<f64>,
    /// max |main| over all frequencies, dB (>= 0: |main(0)| = 1).
    pub peak_db: f64,
    /// Frequency of the peak, Hz (0 when the peak is the DC value).
    pub peak_hz: f64,
    /// (frequency Hz, |cross| in percent of the input rate), in the order asked.
    pub cross_error_pct: Vec<(f64, f64)>,
    /// Main-channel step response.
    pub step: StepMetrics,
}

/// Everything the verifier reports about one design.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Metrics {
    pub stable: bool,
    pub poles: Vec<Pole>,
    /// Loop-at-a-time margins (one channel broken, the other closed): what a bench measures.
    pub loop_at_a_time: Margins,
    /// Simultaneous margins: the same gain (phase) change in both channels, from the
    /// complex loop L over negative and positive frequencies.
    pub simultaneous: Margins,
    /// Sensitivity peaks, disk margin, damping and decay of the 2×2 loop.
    pub robustness: Robustness,
    /// Outputs of the loop alone.
    pub loop_channels: ChannelMetrics,
    /// Outputs after the decoupling compensator (None without one).
    pub compensated: Option<ChannelMetrics>,
    /// Frequency range the analysis searched, Hz.
    pub freq_range_hz: [f64; 2],
    /// The sampling of the loop these figures are of (None: the analog loop).
    #[serde(skip)]
    pub sampling: Option<crate::spec::sampling::Sampling>,
}

impl Metrics {
    /// The requirements of [`Metrics::robustness_figures`], in its order.
    pub const ROBUSTNESS_REQUIREMENTS: [Requirement; 8] = [
        Requirement::SimultaneousGainMarginDb,
        Requirement::SimultaneousPhaseMarginDeg,
        Requirement::DiskMarginDb,
        Requirement::DiskMarginDeg,
        Requirement::SensitivityPeakDb,
        Requirement::ComplementaryPeakDb,
        Requirement::MinDamping,
        Requirement::MinDecayRatePerS,
    ];

    /// The robustness requirements' metrics, each under its requirement (None: infinite —
    /// no crossover, or a disk α >= 2), in the order of [`Requirement::STATED`].
    pub fn robustness_figures(&self) -> [(Requirement, Option<f64>); 8] {
        let (sim, r) = (&self.simultaneous, &self.robustness);
        Self::ROBUSTNESS_REQUIREMENTS.map(|q| {
            let v = match q {
                Requirement::SimultaneousGainMarginDb => sim.gain_margin_db,
                Requirement::SimultaneousPhaseMarginDeg => sim.phase_margin_deg,
                Requirement::DiskMarginDb => r.disk.gain_margin_db,
                Requirement::DiskMarginDeg => Some(r.disk.phase_margin_deg),
                Requirement::SensitivityPeakDb => Some(r.sensitivity.peak_db),
                Requirement::ComplementaryPeakDb => Some(r.complementary.peak_db),
                Requirement::MinDamping => Some(r.min_damping),
                Requirement::MinDecayRatePerS => Some(r.min_decay_rate_per_s),
                _ => None,
            };
            (q, v)
        })
    }

    /// The outputs a user reads: compensated if there is a compensator, else the loop's.
    pub fn outputs(&self) -> &ChannelMetrics {
        self.compensated.as_ref().unwrap_or(&self.loop_channels)
    }
}

/// Full verification of one design.
pub fn verify(rs: &RateSensor, comp: Option<&Compensator>, cross_at_hz: &[f64]) -> Metrics {
    let poles = closed_loop_poles(rs);
    let stable = poles.iter().all(|p| p.re < 0.0);
    let cl_roots: Vec<Complex64> = poles.iter().map(|p| Complex64::new(p.re, p.im)).collect();
    let (lo, hi) = search_range_rad_s(rs);
    let loop_channels = channel_metrics(rs, None, cross_at_hz, &cl_roots);
    let compensated = comp.map(|c| channel_metrics(rs, Some(c), cross_at_hz, &cl_roots));
    Metrics {
        stable,
        robustness: robustness(rs, &poles),
        poles,
        loop_at_a_time: loop_at_a_time_margins(rs),
        simultaneous: simultaneous_margins(rs),
        loop_channels,
        compensated,
        freq_range_hz: [lo / TAU, hi / TAU],
        sampling: None,
    }
}
