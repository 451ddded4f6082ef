//! Figures of the design reports as SVG, drawn with `plotters` (SVG backend): Bode
//! magnitude/phase of the main and cross channels, the loop-at-a-time Nyquist plot in a
//! log-polar view with every crossing marked, the open-loop L_x gain and phase with its
//! margins (MATLAB `margin`), the cross-channel error past the nutation frequency with
//! the requirement, and the main-channel step response.
//!
//! Everything is a pure function of the traces given: no clock, no randomness, fixed
//! frequency grids and fixed number formats, so the same design gives the same bytes.

use crate::model::{Compensator, RateSensor};

mod axes;
mod bode;
mod cross_error;
mod grid;
mod margin;
mod nichols;
mod nyquist;
mod paper_fig4;
mod sensitivity;
mod step;
mod style;

pub use bode::bode_svg;
pub use cross_error::cross_error_svg;
pub use margin::{margin_marks, margin_svg, MarginMark, MarkKind};
pub use nichols::{m_circle_point, nichols_curve, nichols_point, nichols_svg, wrap_phase_deg};
pub use nyquist::{log_polar_radius, nyquist_svg, Marks};
pub use paper_fig4::{paper_fig4_svg, Fig4Curve, Fig4Point};
pub use sensitivity::{sensitivity_svg, sigma_max_db};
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

/// Result of drawing a figure: the SVG text, or the plotting backend's error as text.
type PlotResult<T> = Result<T, String>;

fn perr<E: std::fmt::Debug>(e: E) -> String {
    format!("plot: {e:?}")
}
