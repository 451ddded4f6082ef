//! What the verifier reports about one design, and the `verify` entry point.

use super::channels::{channel_metrics, channel_metrics_on, with_ends};
use super::grid::{grid_on, log_grid, search_range_rad_s};
use super::margins::{loop_at_a_time_margins_on, simultaneous_margins_on, Margins};
use super::poles::{closed_loop_poles, Pole};
use super::robustness::{robustness_on, Robustness};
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
    // One search grid (clustered at the closed-loop poles) for the loop's outputs and the
    // robustness peaks.
    // The log-spaced part of every search grid, computed once, and the complex loop on it
    // (both halves), which the robustness peaks and the simultaneous margins both search.
    let log = log_grid(lo, hi);
    let log_loop = [-1.0, 1.0].map(|sign: f64| {
        log.iter()
            .map(|&w| rs.complex_loop(Complex64::new(0.0, sign * w)))
            .collect::<Vec<_>>()
    });
    let base = grid_on(&log, lo, hi, &cl_roots);
    let loop_channels = channel_metrics_on(rs, None, cross_at_hz, &cl_roots, &base);
    let compensated = comp.map(|c| channel_metrics(rs, Some(c), cross_at_hz, &cl_roots, &log));
    let pts = if hi > lo {
        with_ends(base, lo, hi)
    } else {
        Vec::new()
    };
    Metrics {
        stable,
        robustness: robustness_on(rs, &poles, &pts, Some((&log, &log_loop))),
        poles,
        loop_at_a_time: loop_at_a_time_margins_on(rs, &log),
        simultaneous: simultaneous_margins_on(rs, &log, Some(&log_loop)),
        loop_channels,
        compensated,
        freq_range_hz: [lo / TAU, hi / TAU],
    }
}
