//! The outputs of a unit for a rate about one axis (main: the measured rate about the same
//! axis; cross: about the other one), from the 2×2 rate response: bandwidth, peak, cross
//! errors at given frequencies and the worst over a band, and the main output's step
//! response (`super::step`).

use super::super::channels::band_max;
use super::super::grid::grid;
use super::super::step::StepMetrics;
use super::loops::search_range_rad_s;
use super::step::unit_step_metrics;
use crate::model::unit::{Axis, UnitLoop};
use crate::util::poly::Poly;
use crate::util::roots::brent;
use num_complex::Complex64;
use std::f64::consts::TAU;

/// Which outputs: the loop's own measured rates, or after the unit's compensator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Outputs {
    Loop,
    Compensated,
}

/// Frequency-domain figures of the outputs for a rate about one axis.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AxisMetrics {
    /// The axis of the input rate.
    pub axis: Axis,
    /// Lowest frequency where |main| falls below 1/√2, Hz (None: not within the range).
    pub bandwidth_hz: Option<f64>,
    /// max |main| over all frequencies, dB (>= 0: |main(0)| = 1).
    pub peak_db: f64,
    /// Frequency of the peak, Hz (0 when the peak is the DC value).
    pub peak_hz: f64,
    /// (frequency Hz, |cross| in percent of the input rate), in the order asked.
    pub cross_error_pct: Vec<(f64, f64)>,
    /// Unit step of the rate about `axis`: the main output's response.
    pub step: StepMetrics,
}

/// (main, cross) for a unit rate about `axis` at ω (rad/s).
pub fn outputs_at(ul: &UnitLoop, which: Outputs, axis: Axis, w: f64) -> (Complex64, Complex64) {
    let s = Complex64::new(0.0, w);
    let g = match which {
        Outputs::Loop => ul.rate_response(s),
        Outputs::Compensated => ul.compensated_rate_response(s),
    };
    let i = axis.index();
    (g[i][i], g[1 - i][i])
}

/// The compensator's poles (and zeros with `zeros`) when the outputs are compensated.
fn comp_roots(ul: &UnitLoop, which: Outputs, zeros: bool) -> Vec<Complex64> {
    match (&ul.compensator, which) {
        (Some(c), Outputs::Compensated) => {
            let mut r = Poly::from_descending(&c.den).roots();
            if zeros {
                r.extend(Poly::from_descending(&c.num).roots());
            }
            r
        }
        _ => Vec::new(),
    }
}

/// Bandwidth, peak and cross errors at `cross_at_hz` of the outputs for a rate about
/// `axis`; `cl_roots` (rad/s, the closed-loop poles) cluster the searches.
pub fn axis_metrics(
    ul: &UnitLoop,
    which: Outputs,
    axis: Axis,
    cross_at_hz: &[f64],
    cl_roots: &[Complex64],
) -> AxisMetrics {
    let (lo, hi) = search_range_rad_s(ul);
    let mut roots = cl_roots.to_vec();
    roots.extend(comp_roots(ul, which, false));
    let main_mag = |w: f64| outputs_at(ul, which, axis, w).0.norm();
    let base = grid(lo, hi, &roots);

    // Bandwidth: first fall of |main| below 1/√2 on the grid, refined by Brent.
    let g = |w: f64| main_mag(w) - std::f64::consts::FRAC_1_SQRT_2;
    let mut bandwidth_hz = None;
    let mut prev = (base[0], g(base[0]));
    for &w in &base[1..] {
        let cur = (w, g(w));
        if prev.1 >= 0.0 && cur.1 < 0.0 {
            bandwidth_hz = Some(brent(&g, prev.0, cur.0) / TAU);
            break;
        }
        prev = cur;
    }

    // Peak of |main|; the DC value |main(0)| = 1 (0 dB) is the floor.
    let dc = main_mag(0.0);
    let (mut peak_w, mut peak) = (0.0, if dc.is_finite() { dc } else { 1.0 });
    if let Some((w, v)) = band_max(&main_mag, lo, hi, &roots) {
        if v > peak {
            (peak_w, peak) = (w, v);
        }
    }
    AxisMetrics {
        axis,
        bandwidth_hz,
        peak_db: 20.0 * peak.log10(),
        peak_hz: peak_w / TAU,
        cross_error_pct: cross_at_hz
            .iter()
            .map(|&f| (f, cross_error_pct(ul, which, axis, f)))
            .collect(),
        step: unit_step_metrics(ul, which, axis),
    }
}

/// |cross| at f (Hz) for a rate about `axis`, percent of the input rate.
pub fn cross_error_pct(ul: &UnitLoop, which: Outputs, axis: Axis, f_hz: f64) -> f64 {
    100.0 * outputs_at(ul, which, axis, TAU * f_hz).1.norm()
}

/// Worst |cross| over the band [lo, hi] Hz for a rate about `axis`: (frequency Hz, percent).
/// Grid clustered at the closed-loop poles `cl_roots` (rad/s) and the compensator's poles and
/// zeros, each local maximum refined by golden section.
pub fn worst_cross_error_pct(
    ul: &UnitLoop,
    which: Outputs,
    axis: Axis,
    band_hz: [f64; 2],
    cl_roots: &[Complex64],
) -> (f64, f64) {
    let lo = band_hz[0].max(1e-6 * band_hz[1].max(1e-9));
    let hi = band_hz[1];
    let f = |fhz: f64| outputs_at(ul, which, axis, TAU * fhz).1.norm();
    let mut roots = cl_roots.to_vec();
    roots.extend(comp_roots(ul, which, true));
    let roots_hz: Vec<Complex64> = roots.iter().map(|r| r / TAU).collect();
    band_max(&f, lo, hi, &roots_hz)
        .map(|(fhz, v)| (fhz, 100.0 * v))
        .unwrap_or((hi, 100.0 * f(hi)))
}
