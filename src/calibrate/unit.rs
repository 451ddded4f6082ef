//! One unit's calibration end to end, from its observations to what `calibrate` prints and
//! writes: the fit and its judgement, the table of fitted and derived parameters beside the
//! nominal ones, the unit-specific compensator with its predicted cross error, and the 2×2
//! verifier's figures on the fitted model ([`Verified`], unit.yaml's `verified:` block).

use super::study::nominal_unit;
use super::{
    check_fit, check_signal, default_unit_spec, fit, unit_compensator, worst_cross_error_pct,
    CalibrationFit, FitError, Identifiable, Observation, Refusal, PARAM_NAMES, PARAM_UNITS,
    UNIT_BAND_HZ,
};
use crate::model::unit::{Axis, Unit, UnitLoop};
use crate::spec::{DesignFile, DEFAULT_CROSS_ERROR_AT_HZ};
use crate::synthesis::compensator::{CompensatorDesign, CompensatorError};
use crate::verify::unit::{verify_unit, worst_cross_error_pct as unit_worst, Outputs, UnitMetrics};
use num_complex::Complex64;

/// Points of the log grid of the predicted worst cross error over [`UNIT_BAND_HZ`].
pub const PREDICTED_POINTS: usize = 400;

/// One quantity of the fitted table: name, value, 95 % interval, nominal, unit.
#[derive(Debug, Clone, PartialEq)]
pub struct FittedRow {
    pub name: &'static str,
    pub value: f64,
    pub ci95: [f64; 2],
    pub nominal: f64,
    pub unit: &'static str,
}

/// Index in [`fitted_rows`] of the first row that holds only with K_tq,x taken as the
/// design's (the rows before it are identified by the voltages alone).
pub const FIRST_SCALED_ROW: usize = 7;

/// The identified parameters, then those fixed by taking K_tq,x as the design's (module
/// doc of [`crate::calibrate`]): ln q = c·ln p + offset.
pub fn fitted_rows(f: &CalibrationFit, nominal: &Unit, ktq_x: f64) -> Vec<FittedRow> {
    let nom = Identifiable::of_unit(nominal).values();
    let mut out: Vec<FittedRow> = (0..5)
        .map(|i| FittedRow {
            name: PARAM_NAMES[i],
            value: f.params.values()[i],
            ci95: f.ci95(i),
            nominal: nom[i],
            unit: PARAM_UNITS[i],
        })
        .collect();
    let k = nominal.loop_gains();
    let g = [0, 1].map(|i| nominal.angle_sensor_gain[i] * nominal.amplifier_gain[i]);
    let l = ktq_x.ln();
    let derived: [(&'static str, [f64; 5], f64, f64, &'static str); 7] = [
        ("K_as_K_amp_x", [0., 1., 0., 1., 0.], 0.0, g[0], "A/rad"),
        ("K_as_K_amp_y", [0., 0., 1., 0., 1.], 0.0, g[1], "A/rad"),
        ("A", [1., 0., 0., 1., 0.], l, nominal.a, "N·m·s²"),
        ("H", [0., 0., 0., 1., 0.], l, nominal.h, "N·m·s"),
        ("K_x", [0., 1., 0., 1., 0.], l, k[0], "N·m/rad"),
        ("K_y", [0., 0., 1., 1., 0.], l, k[1], "N·m/rad"),
        (
            "K_tq_y",
            [0., 0., 0., 1., -1.],
            l,
            nominal.torquer_gain[1],
            "N·m/A",
        ),
    ];
    for (name, c, off, nominal, unit) in derived {
        let (value, ci95) = f.derived(&c, off);
        out.push(FittedRow {
            name,
            value,
            ci95,
            nominal,
            unit,
        });
    }
    out
}

/// The unit-specific compensator (default spec, docs/calibration.md) on the fitted model
/// and its predicted worst cross error over [`UNIT_BAND_HZ`], both axes, percent.
#[derive(Debug, Clone)]
pub struct UnitCompensator {
    pub design: CompensatorDesign,
    pub predicted_worst_cross_error_pct: f64,
}

/// [`UnitCompensator`] of a fit under the design's loop; why there is none otherwise.
pub fn predicted_unit_compensator(
    f: &CalibrationFit,
    d: &DesignFile,
) -> Result<UnitCompensator, CompensatorError> {
    let c = unit_compensator(&f.params, &d.controller, &default_unit_spec())?;
    let ul = f.params.representative(&d.controller);
    let worst = worst_cross_error_pct(&ul, Some(&c.c), UNIT_BAND_HZ, PREDICTED_POINTS);
    Ok(UnitCompensator {
        design: c,
        predicted_worst_cross_error_pct: worst,
    })
}

/// Everything `calibrate` reports of one unit.
#[derive(Debug, Clone)]
pub struct UnitCalibration {
    /// The design's nominal unit (the fit's start and the table's nominal column).
    pub nominal: Unit,
    pub fit: CalibrationFit,
    /// [`fitted_rows`] with K_tq,x the design's.
    pub rows: Vec<FittedRow>,
    pub compensator: Result<UnitCompensator, CompensatorError>,
}

impl UnitCalibration {
    /// K_tq,x taken as the design's, N·m/A.
    pub fn torquer_gain_x_assumed(&self) -> f64 {
        self.nominal.torquer_gain[0]
    }

    /// The design's H/K_tq,i, A per rad/s (the loop's output scale, eq. 4).
    pub fn h_over_ktq(&self) -> [f64; 2] {
        [0, 1].map(|i| self.nominal.h / self.nominal.torquer_gain[i])
    }

    /// The fitted model's representative loop (H = 1) under the design's loop, with the
    /// unit compensator if there is one.
    pub fn fitted_loop(&self, d: &DesignFile) -> UnitLoop {
        let mut ul = self.fit.params.representative(&d.controller);
        ul.compensator = self.compensator.as_ref().ok().map(|c| c.design.c.clone());
        ul
    }
}

/// Why [`calibrate_unit`] gives no calibration.
#[derive(Debug, Clone, PartialEq)]
pub enum CalibrationError {
    /// The fit itself failed.
    Fit(FitError),
    /// The signal or the fit was judged unusable.
    Refused(Refusal),
}

impl std::fmt::Display for CalibrationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Fit(e) => e.fmt(f),
            Self::Refused(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for CalibrationError {}

impl From<Refusal> for CalibrationError {
    fn from(e: Refusal) -> Self {
        Self::Refused(e)
    }
}

/// Calibrate one unit from its observations (`volts_per_response`: the record's volts per
/// unit response of each test, for the signal check): refused when the signal is too weak
/// to fit, when the fit fails, or when the judgement refuses it.
pub fn calibrate_unit(
    obs: &[Observation],
    volts_per_response: &[f64],
    d: &DesignFile,
) -> Result<UnitCalibration, CalibrationError> {
    let nominal = nominal_unit(d);
    let nominal_loop = UnitLoop::new(nominal.clone(), &d.controller, None);
    check_signal(obs, volts_per_response, &nominal_loop)?;
    let start = Identifiable::of_unit(&nominal);
    let f = fit(obs, &start, &d.controller).map_err(CalibrationError::Fit)?;
    check_fit(obs, &f)?;
    let rows = fitted_rows(&f, &nominal, nominal.torquer_gain[0]);
    let compensator = predicted_unit_compensator(&f, d);
    Ok(UnitCalibration {
        nominal,
        fit: f,
        rows,
        compensator,
    })
}

/// The 2×2 verifier's figures on a fitted loop (with its compensator if any), as unit.yaml
/// records them.
#[derive(Debug, Clone)]
pub struct Verified {
    pub metrics: UnitMetrics,
    /// Largest real part of the closed-loop poles, 1/s.
    pub max_real_pole_per_s: f64,
    /// Worst cross error over [`UNIT_BAND_HZ`] of a rate about x and about y, percent.
    pub worst_cross_error_pct: [f64; 2],
    /// Whether the outputs are the compensated ones (else the loop's).
    pub compensated: bool,
}

/// [`Verified`] of `ul`.
pub fn verified(ul: &UnitLoop) -> Verified {
    let m = verify_unit(ul, &[DEFAULT_CROSS_ERROR_AT_HZ]);
    let max_re = m
        .poles
        .iter()
        .map(|p| p.re)
        .fold(f64::NEG_INFINITY, f64::max);
    let roots: Vec<Complex64> = m.poles.iter().map(|p| Complex64::new(p.re, p.im)).collect();
    let compensated = ul.compensator.is_some();
    let which = if compensated {
        Outputs::Compensated
    } else {
        Outputs::Loop
    };
    let w = [Axis::X, Axis::Y].map(|a| unit_worst(ul, which, a, UNIT_BAND_HZ, &roots).1);
    Verified {
        metrics: m,
        max_real_pole_per_s: max_re,
        worst_cross_error_pct: w,
        compensated,
    }
}
