//! results/calibration/: the README, CSV data and SVG figures of the
//! closed-loop calibration study ([`crate::calibrate::study`]), all generated
//! from the study's numbers, deterministically, and written all-or-none with
//! [`crate::util::io::write_all_atomic`].

use crate::calibrate::resolution::{
    closed_form_threshold_v, ResolutionStudy, SweepSeries, DELTA, Z95,
};
use crate::calibrate::study::{
    binomial_band, median, CompRecord, CoverageRun, LoopComparison, Study, BOX_PCT,
};
use crate::calibrate::PARAM_NAMES;
use crate::report::figures::FigureError;
use crate::report::figures::{coverage_svg, loglog_svg, LegendAt, LogLogChart, Mark, Series};
use crate::util::fmt::{fixed, sig};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

pub mod fit_report;
pub mod fit_text;
mod readme;

/// The files of the directory, in the order written (README.md last).
pub const FILES: [&str; 9] = [
    "coverage.csv",
    "coverage.svg",
    "compensators.csv",
    "compensators.svg",
    "resolution.csv",
    "resolution_compensator.csv",
    "resolution.svg",
    "resolution_compensator.svg",
    "README.md",
];

/// Every file of the study as (name, text), in the order of [`FILES`].
pub fn files(s: &Study, command: &str) -> Result<Vec<(String, String)>, FigureError> {
    let texts = [
        coverage_csv(s),
        coverage_figure(s)?,
        compensators_csv(s),
        compensators_figure(s)?,
        resolution_csv(&s.resolution),
        resolution_comp_csv(&s.resolution),
        resolution_figure(s)?,
        resolution_comp_figure(s)?,
        readme::readme(s, command),
    ];
    Ok(FILES
        .iter()
        .zip(texts)
        .map(|(n, t)| (n.to_string(), t))
        .collect())
}

/// Write the files into `out` (created if missing), all or none.
pub fn write(s: &Study, out: &Path, command: &str) -> std::io::Result<Vec<PathBuf>> {
    let f = files(s, command).map_err(std::io::Error::other)?;
    crate::util::io::create_dir_all(out)?;
    let list: Vec<(PathBuf, &[u8])> = f.iter().map(|(n, t)| (out.join(n), t.as_bytes())).collect();
    crate::util::io::write_all_atomic(&list)
        .map_err(|e| std::io::Error::new(e.error.kind(), format!("{}: {e}", e.path.display())))?;
    Ok(list.into_iter().map(|(p, _)| p).collect())
}

/// Counts covered per parameter of a run, and the run's binomial band.
pub fn run_counts(r: &CoverageRun) -> ([usize; 5], (usize, usize)) {
    (
        [0, 1, 2, 3, 4].map(|i| r.covered(i)),
        binomial_band(r.units(), 0.95, 0.95),
    )
}

/// Per unit and parameter: truth, fit, interval, covered.
fn coverage_csv(s: &Study) -> String {
    let mut t = String::from(
        "module,sample_rate_hz,unit,parameter,true,fitted,ci95_lo,ci95_hi,covered,chi2_per_dof\n",
    );
    for r in &s.coverage {
        for u in &r.records {
            for (i, name) in PARAM_NAMES.iter().enumerate() {
                let _ = writeln!(
                    t,
                    "{},{},{},{},{},{},{},{},{},{}",
                    r.module.name,
                    r.sample_rate_hz,
                    u.unit,
                    name,
                    u.truth[i],
                    u.fitted[i],
                    u.ci95[i][0],
                    u.ci95[i][1],
                    u.covers(i) as u8,
                    u.chi2_per_dof
                );
            }
        }
    }
    t
}

/// A coverage run's label: module and, where it is not the first run's, its rate.
fn run_label(r: &CoverageRun) -> String {
    format!("{}, {} kHz", r.module.name, sig(r.sample_rate_hz / 1e3, 3))
}

fn coverage_figure(s: &Study) -> Result<String, FigureError> {
    let groups: Vec<(String, Vec<(usize, usize)>)> = s
        .coverage
        .iter()
        .map(|r| {
            let n = r.units();
            (run_label(r), (0..5).map(|i| (r.covered(i), n)).collect())
        })
        .collect();
    let bands: Vec<(usize, usize)> = s.coverage.iter().map(|r| run_counts(r).1).collect();
    coverage_svg(&PARAM_NAMES, &groups, &bands)
}

fn compensators_csv(s: &Study) -> String {
    let mut t = String::from(
        "design,unit,uncompensated_pct,design_compensator_pct,unit_compensator_pct,\
         unit_compensator_predicted_pct\n",
    );
    for c in &s.comparisons {
        for r in &c.records {
            let _ = writeln!(
                t,
                "{},{},{},{},{},{}",
                c.design, r.unit, r.none_pct, r.design_pct, r.unit_pct, r.predicted_pct
            );
        }
    }
    t
}

fn compensators_figure(s: &Study) -> Result<String, FigureError> {
    // each unit: x = the design's fixed compensator, y = the unit's own (below y = x: the
    // unit compensator wins)
    let pts = |c: &LoopComparison| -> Vec<(f64, f64)> {
        c.records
            .iter()
            .map(|r| (r.design_pct, r.unit_pct))
            .collect()
    };
    let [n, r] = &s.comparisons;
    let all: Vec<f64> = [n, r]
        .iter()
        .flat_map(|c| c.records.iter().flat_map(|x| [x.design_pct, x.unit_pct]))
        .filter(|v| *v > 0.0)
        .collect();
    let lo = all.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = all.iter().copied().fold(0.0, f64::max);
    let series = vec![
        Series {
            label: format!("loop {}, its nominal-designed compensator on x", n.design),
            color: 0,
            mark: Mark::Points,
            points: pts(n),
        },
        Series {
            label: format!("loop {}, its robust compensator on x", r.design),
            color: 2,
            mark: Mark::Points,
            points: pts(r),
        },
        Series {
            label: "y = x (unit compensator as good as the fixed one)".into(),
            color: 6,
            mark: Mark::Dashed,
            points: vec![(lo, lo), (hi, hi)],
        },
    ];
    loglog_svg(&LogLogChart {
        title: format!(
            "True worst cross error 0.1-20 Hz of {} units: unit-specific vs fixed compensator",
            n.records.len()
        ),
        x_desc: "with the design's fixed compensator, % (log)".into(),
        y_desc: "with the unit-specific compensator, % (log)".into(),
        series,
        vlines: Vec::new(),
        hlines: Vec::new(),
        legend: LegendAt::UpperLeft,
    })
}

fn resolution_csv(r: &ResolutionStudy) -> String {
    let mut t = String::from(
        "sample_rate_hz,periods,samples,lsb_mv,unit,rel_u95_pct,rel_error,a_over_h_u95_pct\n",
    );
    for s in &r.series {
        for p in &s.points {
            for u in &p.units {
                let _ = writeln!(
                    t,
                    "{},{},{},{},{},{},{},{}",
                    s.sample_rate_hz,
                    s.periods,
                    s.samples,
                    p.lsb_mv,
                    u.unit,
                    u.rel_u95_pct,
                    u.rel_error,
                    u.a_over_h_u95_pct
                );
            }
        }
    }
    t
}

fn resolution_comp_csv(r: &ResolutionStudy) -> String {
    let mut t = String::from("lsb_mv,unit,unit_compensator_pct,design_compensator_pct\n");
    if let Some(s) = r.series.first() {
        for p in &s.points {
            for (k, (u, d)) in p.comp.iter().enumerate() {
                let _ = writeln!(t, "{},{},{u},{d}", p.lsb_mv, k + 1);
            }
        }
    }
    t
}

/// Label of a sweep series: its record and samples of the smallest-cross test.
fn series_label(s: &SweepSeries) -> String {
    format!(
        "{} kHz, {} period{} (N = {})",
        sig(s.sample_rate_hz / 1e3, 3),
        s.periods,
        if s.periods == 1 { "" } else { "s" },
        s.samples
    )
}

fn resolution_figure(s: &Study) -> Result<String, FigureError> {
    let r = &s.resolution;
    let n = s.config.noise_rms_lsb;
    let mut series = Vec::new();
    for (k, se) in r.series.iter().enumerate() {
        let label = series_label(se);
        series.push(Series {
            label: format!("fit, median over units: {label}"),
            color: 2 * k,
            mark: Mark::Points,
            points: se
                .points
                .iter()
                .map(|p| (p.lsb_mv, p.median_rel_u95_pct()))
                .collect(),
        });
        let cf = |lsb_mv: f64| {
            100.0 * DELTA * lsb_mv * 1e-3
                / closed_form_threshold_v(r.min_cross_voltage_v, n, se.samples, DELTA)
        };
        series.push(Series {
            label: format!(
                "closed form 1.96·LSB·sqrt(n² + 1/12)·sqrt(2/N)/U, N = {}",
                se.samples
            ),
            color: 2 * k,
            mark: Mark::Line,
            points: se.points.iter().map(|p| (p.lsb_mv, cf(p.lsb_mv))).collect(),
        });
    }
    // the paper's single reading: relative error LSB/U
    let u_mv = r.min_cross_voltage_v * 1e3;
    series.push(Series {
        label: "paper's rule, one reading: LSB/U".into(),
        color: 1,
        mark: Mark::Dashed,
        points: s
            .config
            .sweep_lsb_mv
            .iter()
            .map(|&l| (l, 100.0 * l / u_mv))
            .collect(),
    });
    loglog_svg(&LogLogChart {
        title: format!(
            "Relative 95 % uncertainty of the smallest cross error ({} Hz test, U = {} mV)",
            sig(r.min_cross_freq_hz, 3),
            sig(u_mv, 4)
        ),
        x_desc: "ADC resolution (LSB), mV (log)".into(),
        y_desc: "relative 95 % uncertainty, % (log)".into(),
        series,
        vlines: vec![(0.3, "paper: 0.3 mV".into())],
        hlines: vec![(DELTA * 100.0, "Δ = 1 %".into())],
        legend: LegendAt::LowerRight,
    })
}

fn resolution_comp_figure(s: &Study) -> Result<String, FigureError> {
    let r = &s.resolution;
    let Some(se) = r.series.first() else {
        return Err(FigureError::NoData("no sweep series"));
    };
    let units = se.points.iter().map(|p| p.comp.len()).max().unwrap_or(0);
    let mut series = Vec::new();
    for k in 0..units {
        let pick = |f: fn(&(f64, f64)) -> f64| -> Vec<(f64, f64)> {
            se.points
                .iter()
                .filter_map(|p| p.comp.get(k).map(|c| (p.lsb_mv, f(c))))
                .collect()
        };
        series.push(Series {
            label: format!("unit {}: unit-specific compensator", k + 1),
            color: k,
            mark: Mark::LinePoints,
            points: pick(|c| c.0),
        });
        series.push(Series {
            label: format!("unit {}: nominal compensator ({})", k + 1, s.nominal_design),
            color: k,
            mark: Mark::Dashed,
            points: pick(|c| c.1),
        });
    }
    loglog_svg(&LogLogChart {
        title: format!(
            "True worst cross error 0.1-20 Hz vs ADC resolution ({})",
            series_label(se)
        ),
        x_desc: "ADC resolution (LSB) of the calibration record, mV (log)".into(),
        y_desc: "worst cross error, % (log)".into(),
        series,
        vlines: vec![(0.3, "paper: 0.3 mV".into())],
        hlines: Vec::new(),
        legend: LegendAt::UpperLeft,
    })
}

/// Median and max of a column of comparison records.
pub fn median_max(c: &LoopComparison, f: fn(&CompRecord) -> f64) -> (f64, f64) {
    let v: Vec<f64> = c.records.iter().map(f).collect();
    (median(&v), v.iter().copied().fold(f64::NAN, f64::max))
}

/// Shared number formats of the README: percent to 4 significant digits.
fn pct(x: f64) -> String {
    sig(x, 4)
}

/// The box as text.
fn box_text() -> String {
    format!(
        "A ±{} %, H ±{} %, K_as, K_amp and K_tq each ±{} % per channel",
        fixed(BOX_PCT[0], 0),
        fixed(BOX_PCT[1], 0),
        fixed(BOX_PCT[2], 0)
    )
}

/// The single-reading threshold with the study's noise: Δ·U/(Z95·sqrt(n² + 1/12)), V.
fn single_reading_threshold_v(u_v: f64, noise_rms_lsb: f64) -> f64 {
    DELTA * u_v / (Z95 * (noise_rms_lsb * noise_rms_lsb + 1.0 / 12.0).sqrt())
}
