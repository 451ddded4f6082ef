//! The five SVG figures of a report (Bode, margin, Nyquist, cross error, step) and their
//! blocks.

use super::doc::Block;
use crate::spec::Requirements;

/// Names of the figure files, in the order of the report.
pub const FIGURE_FILES: [&str; 5] = [
    "bode.svg",
    "margin.svg",
    "nyquist.svg",
    "cross_error.svg",
    "step.svg",
];

/// The five figures for `traces`; crossings marked for the traces in `marks`; the step
/// horizon from the traces' settling times and the decay rates -max Re p of their
/// closed-loop poles.
pub(crate) fn figures(
    traces: &[crate::report::figures::Trace],
    marks: &[crate::report::figures::Marks],
    req: Option<&Requirements>,
    settling: &[Option<f64>],
    decay_per_s: &[f64],
) -> Result<Vec<(String, String)>, String> {
    use crate::report::figures;
    Ok(vec![
        ("bode.svg".to_string(), figures::bode_svg(traces, req)?),
        (
            "margin.svg".to_string(),
            figures::margin_svg(traces, marks, req)?,
        ),
        (
            "nyquist.svg".to_string(),
            figures::nyquist_svg(traces, marks)?,
        ),
        (
            "cross_error.svg".to_string(),
            figures::cross_error_svg(traces, req)?,
        ),
        (
            "step.svg".to_string(),
            figures::step_svg(traces, settling, decay_per_s)?,
        ),
    ])
}

/// -max Re p of the verifier's closed-loop poles, 1/s: the decay rate of the slowest mode.
pub(crate) fn slowest_decay_per_s(poles: &[crate::verify::Pole]) -> f64 {
    -poles.iter().map(|p| p.re).fold(f64::NEG_INFINITY, f64::max)
}

pub(crate) fn figure_blocks(figs: &[(String, String)], captions: &[String; 5]) -> Vec<Block> {
    figs.iter()
        .zip(captions)
        .map(|((file, svg), cap)| Block::Figure {
            file: file.clone(),
            caption: cap.clone(),
            svg: svg.clone(),
        })
        .collect()
}

/// The SVG files of a report: (file name, contents), in the order of [`FIGURE_FILES`].
pub(crate) type SvgFiles = Vec<(String, String)>;
