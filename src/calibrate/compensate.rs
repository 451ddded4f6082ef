//! The unit-specific decoupling compensator: the SOCP of
//! [`crate::synthesis::compensator`] on the fitted unit's asymmetric loop (both axes), and
//! the worst compensated cross error of a loop over a band.

use super::Identifiable;
use crate::model::unit::UnitLoop;
use crate::model::{Compensator, Controller};
use crate::spec::CompensatorSpec;
use crate::synthesis::compensator::{
    design_plants_or_reason, CompensatorDesign, CompensatorError, CompensatorSettings, Plant,
};
use num_complex::Complex64;

/// Band of the unit compensator when the caller has no spec of its own, Hz.
pub const UNIT_BAND_HZ: [f64; 2] = [0.1, 20.0];

/// The default spec of a unit compensator: order 2 over [`UNIT_BAND_HZ`], the
/// [`CompensatorSpec`] defaults for the high-frequency gain cap and the main tolerance.
pub fn default_unit_spec() -> CompensatorSpec {
    CompensatorSpec {
        order: CompensatorSpec::DEFAULT_ORDER,
        band_hz: UNIT_BAND_HZ,
        max_gain_db: CompensatorSpec::DEFAULT_MAX_GAIN_DB,
        main_tolerance_pct: CompensatorSpec::DEFAULT_MAIN_TOLERANCE_PCT,
        sample_rate_hz: None,
    }
}

/// Design the compensator for the fitted parameters: the responses depend only on the
/// identifiable ratios, so the representative unit (H = 1) stands for the unit.
pub fn unit_compensator(
    params: &Identifiable,
    controller: &Controller,
    spec: &CompensatorSpec,
) -> Result<CompensatorDesign, CompensatorError> {
    let ul = params.representative(controller);
    design_plants_or_reason(&[Plant::Unit(&ul)], spec, &CompensatorSettings::default())
}

/// Worst compensated cross error of `ul` with compensator `c` (none: the loop's own) over
/// `points` log-spaced frequencies of `band_hz`, both axes, percent of the input rate:
/// max |G_c[other][axis]|·100 of [`UnitLoop::compensated_rate_response`].
pub fn worst_cross_error_pct(
    ul: &UnitLoop,
    c: Option<&Compensator>,
    band_hz: [f64; 2],
    points: usize,
) -> f64 {
    let mut l = ul.clone();
    l.compensator = c.cloned();
    let (lo, hi) = (band_hz[0], band_hz[1]);
    (0..points)
        .map(|i| lo * (hi / lo).powf(i as f64 / (points.max(2) - 1) as f64))
        .map(|f| {
            let g = l.compensated_rate_response(Complex64::new(0.0, std::f64::consts::TAU * f));
            100.0 * g[1][0].norm().max(g[0][1].norm())
        })
        .fold(0.0, f64::max)
}
