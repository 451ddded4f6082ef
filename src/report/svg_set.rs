//! The seven SVG figures of a report (Bode, margin, Nyquist, cross error, step, Nichols,
//! sensitivity) and their blocks.

use super::doc::Block;
use crate::spec::Requirements;

/// Names of the figure files, in the order of the report.
pub const FIGURE_FILES: [&str; 7] = [
    "bode.svg",
    "margin.svg",
    "nyquist.svg",
    "cross_error.svg",
    "step.svg",
    "nichols.svg",
    "sensitivity.svg",
];

/// The seven figures for `traces`; crossings marked for the traces in `marks`; the step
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
        (
            "nichols.svg".to_string(),
            figures::nichols_svg(traces, marks)?,
        ),
        (
            "sensitivity.svg".to_string(),
            figures::sensitivity_svg(traces, req)?,
        ),
    ])
}

/// One block per figure; a figure without a caption in `captions` is captioned by its
/// file name.
pub(crate) fn figure_blocks(figs: &[(String, String)], captions: &[String]) -> Vec<Block> {
    figs.iter()
        .enumerate()
        .map(|(i, (file, svg))| Block::Figure {
            file: file.clone(),
            caption: captions.get(i).cloned().unwrap_or_else(|| file.clone()),
            svg: svg.clone(),
        })
        .collect()
}

/// The SVG files of a report: (file name, contents), in the order of [`FIGURE_FILES`].
pub(crate) type SvgFiles = Vec<(String, String)>;
