//! Figures of the design reports as SVG, drawn with `plotters` (SVG backend): Bode
//! magnitude/phase of the main and cross channels, the loop-at-a-time Nyquist plot in a
//! log-polar view with every crossing marked, the open-loop L_x gain and phase with its
//! margins (MATLAB `margin`), the cross-channel error past the nutation frequency with
//! the requirement, and the main-channel step response; for a design with `sampling:`,
//! L_x of its analog and its sampled loop up to the Nyquist frequency (`sampled`).
//!
//! Everything is a pure function of the traces given: no clock, no randomness, fixed
//! frequency grids and fixed number formats, so the same design gives the same bytes.

use crate::model::{Compensator, RateSensor};

mod axes;
mod bode;
mod calibration;
mod cross_error;
mod grid;
mod inner_legend;
mod labels;
mod margin;
mod nichols;
mod nyquist;
mod paper_fig4;
mod sampled;
mod sensitivity;
mod simplify;
mod step;
mod style;
mod svg_canvas;

pub use bode::{bode_svg, bode_svg_with};
pub use calibration::{
    coverage_svg, loglog_svg, palette, CoverageGroup, LegendAt, LogLogChart, Mark, Series,
};
pub use cross_error::{cross_error_svg, cross_error_svg_with};
pub use grid::{ChannelSweep, LoopSweep};
pub use margin::{margin_marks, margin_svg, margin_svg_with, MarginMark, MarkKind};
pub use nichols::{
    m_circle_point, nichols_curve, nichols_point, nichols_svg, nichols_svg_with, wrap_phase_deg,
};
pub use nyquist::{log_polar_radius, nyquist_svg, nyquist_svg_with, Marks};
pub use paper_fig4::{paper_fig4_svg, Fig4Curve, Fig4Point};
pub use sampled::{sampled_curves, sampled_lo_hz, sampled_svg, SampledCurves, SampledFigure};
pub use sensitivity::{sensitivity_svg, sensitivity_svg_with, sigma_max_db};
pub use step::{step_horizon_s, step_svg};
pub use style::Role;

/// Figure width, px.
pub const WIDTH: u32 = 960;

/// One design to draw: a loop, with or without its decoupling compensator (the outputs
/// drawn are the compensated ones when `comp` is given).
#[derive(Debug, Clone)]
pub struct Trace<'a> {
    /// Legend text, e.g. "synthesized" or "catalog loop (Table 1)".
    pub label: String,
    /// What the trace stands for: fixes its colour.
    pub role: Role,
    pub rs: &'a RateSensor,
    pub comp: Option<&'a Compensator>,
}

/// Why a figure could not be drawn.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum FigureError {
    /// The plotting backend failed (its error as plotters describes it).
    Plot(String),
    /// The figure has nothing to draw (what is missing).
    NoData(&'static str),
}

impl std::fmt::Display for FigureError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Plot(m) => write!(f, "plot: {m}"),
            Self::NoData(what) => f.write_str(what),
        }
    }
}

impl std::error::Error for FigureError {}

/// Result of drawing a figure: the SVG text, or why it could not be drawn.
type PlotResult<T> = Result<T, FigureError>;

/// The label of the loop of trace `i` (for the open-loop L_x figures): the leading
/// comma-separated parts of its label that every trace with the same loop shares, so
/// "this design, compensated outputs" and "this design, loop alone" give "this design"
/// (L_x does not depend on the decoupling compensator, which acts on the measured rates
/// after the loop); a loop drawn by one trace keeps its whole label.
fn loop_label(traces: &[Trace], i: usize) -> String {
    let mut parts: Vec<&str> = traces[i].label.split(", ").collect();
    for t in traces.iter().filter(|t| t.rs == traces[i].rs) {
        let n = parts
            .iter()
            .zip(t.label.split(", "))
            .take_while(|(a, b)| *a == b)
            .count();
        parts.truncate(n);
    }
    if parts.is_empty() {
        traces[i].label.clone()
    } else {
        parts.join(", ")
    }
}

/// The distinct loops of `traces` (index of the first trace of each).
pub(super) fn distinct_loops(traces: &[Trace]) -> Vec<usize> {
    let mut v: Vec<usize> = Vec::new();
    for (i, t) in traces.iter().enumerate() {
        if !v.iter().any(|&j| traces[j].rs == t.rs) {
            v.push(i);
        }
    }
    v
}

fn perr<E: std::fmt::Debug>(e: E) -> FigureError {
    FigureError::Plot(format!("{e:?}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;

    #[test]
    fn loop_label_drops_what_only_the_outputs_differ_by() {
        let e = catalog::find("MG-4").unwrap();
        let a = RateSensor::new(e.gyro.clone(), e.lp);
        let mut lp = e.lp;
        lp.k *= 2.0;
        let b = RateSensor::new(e.gyro, lp);
        let t = |label: &str, rs| Trace {
            label: label.into(),
            role: Role::Design,
            rs,
            comp: None,
        };
        let tr = [
            t("this design, compensated outputs", &a),
            t("this design, loop alone", &a),
            t("catalog loop (Table 1)", &b),
        ];
        assert_eq!(loop_label(&tr, 0), "this design");
        assert_eq!(loop_label(&tr, 1), "this design");
        assert_eq!(loop_label(&tr, 2), "catalog loop (Table 1)");
        // same loop, nothing in common: the trace's own label
        let tr = [t("A: x", &a), t("B: y", &a)];
        assert_eq!(loop_label(&tr, 0), "A: x");
    }
}
