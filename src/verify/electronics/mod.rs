//! Quantization and noise: what the electronics of `electronics:` let the loop measure.
//!
//! * `transfer`: angle-measurement noise to the measured rates through the closed 2×2
//!   loop, on s = jω and on the sampled loop.
//! * `band`: the integral of a one-sided density over the noise band.
//! * `torquer`: the largest measurable rate and the DAC's rate resolution.
//!
//! Conventions: densities are one-sided (the variance is the integral over 0 < f < ∞, or
//! up to Nyquist on a sampled loop), in rad/√Hz at the angle and °/s/√Hz at the output;
//! the pickoff's noise is white and independent on the two axes. On a sampled loop the
//! pickoff is read through an anti-alias filter at Nyquist (its density kept up to
//! fs/2), and the ADC adds its quantization, q²/12 per sample with q = 2·range/2^bits,
//! white to Nyquist: a density of q/√(6 fs). The ARW equivalent is 60 × the rate
//! density at the band's lower edge (°/s/√Hz to °/√h): white angle noise gives a rate
//! density rising as f below the loop's bandwidth, so it falls with the edge.

mod band;
mod torquer;
pub mod transfer;

pub use band::integral;
pub use torquer::{torquer_figures, TorquerFigures};

use crate::model::lti::LtiError;
use crate::model::RateSensor;
use crate::spec::electronics::Electronics;
use crate::verify::sampled::SampledLoop;
use crate::verify::Metrics;
use num_complex::Complex64;
use std::f64::consts::TAU;

/// The rate noise at the output over the noise band.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RateNoise {
    pub band_hz: [f64; 2],
    /// The sample rate of the loop (None: the analog loop, no ADC in it).
    pub rate_hz: Option<f64>,
    /// The pickoff's density, rad/√Hz (0: none stated).
    pub pickoff_rad_per_rthz: f64,
    /// One LSB of the ADC at the angle, rad (None: no ADC stated).
    pub adc_lsb_rad: Option<f64>,
    /// The ADC's quantization density q/√(6 fs), rad/√Hz (None: no ADC, or analog).
    pub adc_rad_per_rthz: Option<f64>,
    /// The angle-measurement density the loop sees, rad/√Hz: √(pickoff² + ADC²).
    pub angle_rad_per_rthz: f64,
    /// The rate density at the band's edges, °/s/√Hz (channel x; y is the same).
    pub density_lo_dps_per_rthz: f64,
    pub density_hi_dps_per_rthz: f64,
    /// 60 × the density at the lower edge, °/√h.
    pub arw_deg_per_rt_h: f64,
    /// √∫ of the rate density² over the band, °/s.
    pub rms_dps: f64,
}

/// What `electronics:` gives on one loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElectronicsFigures {
    /// None: no noise source (or no band) stated.
    pub noise: Option<RateNoise>,
    /// None: no torque limit stated.
    pub torquer: Option<TorquerFigures>,
}

/// The electronics figures of the loop `rs` whose metrics are `m` (its sampling and
/// closed-loop poles: the sampled loop's when `m.sampling` is set).
pub fn electronics_figures(
    e: &Electronics,
    rs: &RateSensor,
    m: &Metrics,
) -> Result<ElectronicsFigures, LtiError> {
    let noise = match e.noise_band_hz {
        Some(band) if e.has_noise_source() => Some(rate_noise(e, rs, m, band)?),
        _ => None,
    };
    Ok(ElectronicsFigures {
        noise,
        torquer: torquer_figures(e, &rs.gyro),
    })
}

fn rate_noise(
    e: &Electronics,
    rs: &RateSensor,
    m: &Metrics,
    band: [f64; 2],
) -> Result<RateNoise, LtiError> {
    let pickoff = e.pickoff_noise_rad_per_rthz.unwrap_or(0.0);
    let adc_lsb_rad = e.adc.map(|a| a.lsb_rad(&rs.gyro));
    let rate_hz = m.sampling.map(|s| s.rate_hz);
    let adc_density = match (adc_lsb_rad, rate_hz) {
        (Some(q), Some(fs)) => Some(q / (6.0 * fs).sqrt()),
        _ => None,
    };
    let angle = pickoff.hypot(adc_density.unwrap_or(0.0));
    let sampled = m.sampling.map(|s| SampledLoop::new(rs, s)).transpose()?;
    // A sampled loop's rates have no spectrum above Nyquist (`Electronics::check` refuses
    // a band past it in a file).
    let band = match m.sampling {
        Some(s) => [band[0], band[1].min(s.nyquist_hz())],
        None => band,
    };
    let gain = |f: f64| match &sampled {
        Some(l) => transfer::sampled(l, TAU * f)[0],
        None => transfer::analog(rs, TAU * f)[0],
    };
    let psd = |f: f64| angle * angle * gain(f);
    let poles: Vec<Complex64> = m.poles.iter().map(|p| Complex64::new(p.re, p.im)).collect();
    let density = |f: f64| psd(f).sqrt().to_degrees();
    let lo = density(band[0]);
    Ok(RateNoise {
        band_hz: band,
        rate_hz,
        pickoff_rad_per_rthz: pickoff,
        adc_lsb_rad,
        adc_rad_per_rthz: adc_density,
        angle_rad_per_rthz: angle,
        density_lo_dps_per_rthz: lo,
        density_hi_dps_per_rthz: density(band[1]),
        arw_deg_per_rt_h: 60.0 * lo,
        rms_dps: integral(&psd, band, &poles).sqrt().to_degrees(),
    })
}
