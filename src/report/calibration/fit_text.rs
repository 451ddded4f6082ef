//! The terminal report of one calibration (`dtg-synth calibrate`): the fitted parameters
//! beside the design's nominal ones, each test's measured errors and normalized residuals,
//! and the unit compensator.

use crate::calibrate::{test_errors, Observation, UnitCalibration, FIRST_SCALED_ROW, UNIT_BAND_HZ};
use crate::spec::DesignFile;
use crate::util::quote::terminal;
use std::fmt::Write as _;

/// The report of the calibration `cal` of `record_file` (its tests `obs`) under the design
/// `d` read from `design_file`.
pub fn calibration_text(
    record_file: &str,
    design_file: &str,
    d: &DesignFile,
    obs: &[Observation],
    cal: &UnitCalibration,
) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "{record_file}: {} tests; design {} ({design_file}), gyro {}",
        obs.len(),
        terminal(&d.name),
        terminal(&d.gyro.name)
    );
    params_text(&mut o, cal);
    tests_text(&mut o, cal, obs);
    match &cal.compensator {
        Ok(c) => {
            let _ = writeln!(
                o,
                "unit compensator (order {}, {}-{} Hz): num {:?}, den {:?}; predicted worst cross \
                 error {:.4} % (fitted model, both axes)",
                c.design.c.num.len() - 1,
                UNIT_BAND_HZ[0],
                UNIT_BAND_HZ[1],
                c.design.c.num,
                c.design.c.den,
                c.predicted_worst_cross_error_pct
            );
        }
        Err(m) => {
            let _ = writeln!(o, "unit compensator: none ({m})");
        }
    }
    o
}

/// The fit's χ² and the table of fitted parameters.
fn params_text(o: &mut String, cal: &UnitCalibration) {
    let f = &cal.fit;
    let _ = writeln!(
        o,
        "fit: chi2/dof = {:.4} ({} dof, {} iterations)",
        f.chi2_per_dof(),
        f.dof,
        f.iterations
    );
    let _ = writeln!(
        o,
        "{:<14} {:>13} {:>27} {:>13}  unit",
        "parameter", "fitted", "95 % interval", "nominal"
    );
    for (i, r) in cal.rows.iter().enumerate() {
        if i == FIRST_SCALED_ROW {
            let _ = writeln!(
                o,
                "(with K_tq,x = the design's {:e} N·m/A)",
                cal.torquer_gain_x_assumed()
            );
        }
        let _ = writeln!(
            o,
            "{:<14} {:>13.6e} [{:>12.6e}, {:>12.6e}] {:>13.6e}  {}",
            r.name, r.value, r.ci95[0], r.ci95[1], r.nominal, r.unit
        );
    }
}

/// Each test's measured main and cross errors and its normalized residuals.
fn tests_text(o: &mut String, cal: &UnitCalibration, obs: &[Observation]) {
    let scale = cal.h_over_ktq();
    let _ = writeln!(
        o,
        "axis  f (Hz)  main error (%)          cross error (%)        residuals/σ (main re, im; cross re, im)"
    );
    for (t, res) in obs.iter().zip(&cal.fit.normalized_residuals) {
        let e = test_errors(t, scale);
        let (m, c) = t.main_cross();
        let _ = writeln!(
            o,
            "{:<4} {:>7} {:>+10.5} ± {:<9.2e} {:>9.5} ± {:<9.2e}   {:>+6.2} {:>+6.2}; {:>+6.2} {:>+6.2}",
            t.axis.name(),
            t.freq_hz,
            e.main_pct,
            e.main_sigma_pct,
            e.cross_pct,
            e.cross_sigma_pct,
            res[m].re,
            res[m].im,
            res[c].re,
            res[c].im
        );
    }
}
