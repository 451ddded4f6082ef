//! The report of one calibration (`dtg-synth calibrate --out DIR`): the
//! measured main and cross errors of every bench test beside the curves of the fitted model
//! and of the design's nominal gyro, as `DIR/calibration.md` with two figures.
//!
//! The curves are the torquer currents of the real 2×2 loop (`UnitLoop::current_response`),
//! read as rates with the design's scale factors H/K_tq,i, exactly as the measured points
//! are (`calibrate::test_errors`): the fitted curve passes through the points as well as
//! the fit does, and the nominal one shows what the unit changes.

use crate::calibrate::{test_errors, CalibrationFit, Observation};
use crate::model::unit::{Axis, UnitLoop};
use crate::report::figures::FigureError;
use crate::report::figures::{loglog_svg, LegendAt, LogLogChart, Mark, Series};
use crate::util::fmt::sig;
use num_complex::Complex64;
use std::f64::consts::TAU;
use std::fmt::Write as _;

/// Main error (|w_main|/w0 − 1)·100 and cross error |w_cross|/w0·100, percent, of a loop's
/// response about `axis` at `f_hz`, the rates read with the scale factors `h_over_ktq`.
pub fn model_errors_pct(ul: &UnitLoop, axis: Axis, f_hz: f64, h_over_ktq: [f64; 2]) -> [f64; 2] {
    let j = ul.current_response(Complex64::new(0.0, TAU * f_hz));
    let a = axis.index();
    // the main current is the other channel's (see `Observation::main_cross`)
    let (m, c) = (1 - a, a);
    [
        (j[m][a].norm() / h_over_ktq[m] - 1.0) * 100.0,
        j[c][a].norm() / h_over_ktq[c] * 100.0,
    ]
}

/// Log-spaced frequencies from a decade below the lowest test to a decade above the highest.
fn curve_grid(obs: &[Observation]) -> Vec<f64> {
    let lo = obs.iter().map(|o| o.freq_hz).fold(f64::INFINITY, f64::min);
    let hi = obs.iter().map(|o| o.freq_hz).fold(0.0, f64::max);
    let (a, b) = ((lo / 2.0).log10(), (hi * 2.0).log10());
    (0..=200)
        .map(|i| 10f64.powf(a + (b - a) * i as f64 / 200.0))
        .collect()
}

/// The two loops drawn: the fitted unit's (representative, H = 1: the same currents) and
/// the nominal gyro's under the design's loop.
pub struct FitLoops<'a> {
    pub fitted: &'a UnitLoop,
    pub nominal: &'a UnitLoop,
    /// The design's H/K_tq,i, A per rad/s (the loop's output scale, eq. 4).
    pub h_over_ktq: [f64; 2],
}

/// One figure: error `which` (0 main, 1 cross; the main error as |error| so that the log
/// axis can hold it) against frequency, points and curves for both axes.
fn figure(obs: &[Observation], loops: &FitLoops, which: usize) -> Result<String, FigureError> {
    let grid = curve_grid(obs);
    let mut series = Vec::new();
    for (k, axis) in [Axis::X, Axis::Y].into_iter().enumerate() {
        let pts = obs
            .iter()
            .filter(|o| o.axis == axis)
            .map(|o| {
                let e = test_errors(o, loops.h_over_ktq);
                (o.freq_hz, [e.main_pct, e.cross_pct][which].abs())
            })
            .collect();
        let curve = |ul: &UnitLoop| {
            grid.iter()
                .map(|&f| {
                    (
                        f,
                        model_errors_pct(ul, axis, f, loops.h_over_ktq)[which].abs(),
                    )
                })
                .collect()
        };
        let name = axis.name();
        series.push(Series {
            label: format!("measured, rate about {name}"),
            color: 2 * k,
            mark: Mark::Points,
            points: pts,
        });
        series.push(Series {
            label: format!("fitted model, about {name}"),
            color: 2 * k,
            mark: Mark::Line,
            points: curve(loops.fitted),
        });
        series.push(Series {
            label: format!("nominal gyro, about {name}"),
            color: 2 * k + 1,
            mark: Mark::Dashed,
            points: curve(loops.nominal),
        });
    }
    let (title, y) = match which {
        0 => (
            "Main-channel error |(|w_meas|/w0 - 1)|: bench tests, fitted and nominal model",
            "|main error|, % (log)",
        ),
        _ => (
            "Cross-channel error |w_cross|/w0: bench tests, fitted and nominal model",
            "cross error, % (log)",
        ),
    };
    loglog_svg(&LogLogChart {
        title: title.into(),
        x_desc: "frequency, Hz (log)".into(),
        y_desc: y.into(),
        series,
        vlines: vec![],
        hlines: vec![],
        legend: LegendAt::UpperLeft,
    })
}

/// Figure file names of the calibration report.
pub const FIT_FIGURES: [&str; 2] = ["calibration_cross.svg", "calibration_main.svg"];

/// `calibration.md` and its figures (name, text): per test the measured errors ± standard
/// error, the fitted and the nominal model's, and the normalized residuals.
pub fn fit_report(
    title: &str,
    obs: &[Observation],
    fit: &CalibrationFit,
    loops: &FitLoops,
) -> Result<Vec<(String, String)>, FigureError> {
    let mut md = format!("# Calibration: {title}\n\n");
    let _ = writeln!(
        md,
        "Generated by `dtg-synth calibrate`. Fit: χ²/dof = {} ({} dof, {} iterations). The \
         rates are read from the torquer currents with the design's scale factors H/K_tq \
         (eq. 4), for the points and for both models alike.\n",
        sig(fit.chi2_per_dof(), 5),
        fit.dof,
        fit.iterations
    );
    md += "| axis | f, Hz | main error, % | fitted | nominal | cross error, % | fitted | nominal | residuals/σ (main re, im; cross re, im) |\n";
    md += "|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for (o, res) in obs.iter().zip(&fit.normalized_residuals) {
        let e = test_errors(o, loops.h_over_ktq);
        let fm = model_errors_pct(loops.fitted, o.axis, o.freq_hz, loops.h_over_ktq);
        let nm = model_errors_pct(loops.nominal, o.axis, o.freq_hz, loops.h_over_ktq);
        let (m, c) = o.main_cross();
        let _ = writeln!(
            md,
            "| {} | {} | {} ± {} | {} | {} | {} ± {} | {} | {} | {:+.2}, {:+.2}; {:+.2}, {:+.2} |",
            o.axis.name(),
            sig(o.freq_hz, 4),
            sig(e.main_pct, 5),
            sig(e.main_sigma_pct, 2),
            sig(fm[0], 5),
            sig(nm[0], 5),
            sig(e.cross_pct, 5),
            sig(e.cross_sigma_pct, 2),
            sig(fm[1], 5),
            sig(nm[1], 5),
            res[m].re,
            res[m].im,
            res[c].re,
            res[c].im
        );
    }
    let cross = figure(obs, loops, 1)?;
    let main = figure(obs, loops, 0)?;
    let _ = write!(
        md,
        "\n![cross error]({})\n\n![main error]({})\n",
        FIT_FIGURES[0], FIT_FIGURES[1]
    );
    Ok(vec![
        ("calibration.md".into(), md),
        (FIT_FIGURES[0].into(), cross),
        (FIT_FIGURES[1].into(), main),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;
    use crate::model::unit::Unit;

    #[test]
    fn errors_from_currents_equal_the_loop_outputs_of_a_nominal_unit() {
        // Read with its own scale factors, a nominal unit's currents are its rate outputs
        // (eq. 4): a second path through the model (`channels`: the rate response).
        let e = catalog::find("MG-4").unwrap();
        let u = Unit::nominal(&e.gyro, e.gyro.amplifier_gain);
        let scale = [0, 1].map(|i| u.h / u.torquer_gain[i]);
        let ul = UnitLoop::new(u, &e.lp.into(), None);
        for axis in [Axis::X, Axis::Y] {
            for f_hz in [0.3, 1.0, 7.0, 20.0, 150.0] {
                let got = model_errors_pct(&ul, axis, f_hz, scale);
                let ch = ul.channels_hz(axis, f_hz);
                let want = [(ch.main.norm() - 1.0) * 100.0, ch.cross.norm() * 100.0];
                for k in 0..2 {
                    assert!(
                        (got[k] - want[k]).abs() <= 1e-9 * want[k].abs().max(1e-3),
                        "{axis:?} {f_hz} Hz: {got:?} vs {want:?}"
                    );
                }
            }
        }
    }
}
