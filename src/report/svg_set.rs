//! The seven SVG figures of a report (Bode, margin, Nyquist, cross error, step, Nichols,
//! sensitivity) and their blocks.

use super::doc::Block;
use crate::report::figures::FigureError;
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

/// The figure file of a sampled design's report: its one figure.
pub const SAMPLED_FIGURE_FILES: [&str; 1] = ["sampled.svg"];

/// The figure files of a report: a sampled design's, or an analog one's.
pub fn figure_files(sampled: bool) -> &'static [&'static str] {
    if sampled {
        &SAMPLED_FIGURE_FILES
    } else {
        &FIGURE_FILES
    }
}

/// A figure's drawing: its SVG text, or the plotting error.
type Draw<'a> = Box<dyn Fn() -> Result<String, FigureError> + Send + Sync + 'a>;

/// The seven figures for `traces`; crossings marked for the traces in `marks`; the step
/// horizon and marks from the traces' step metrics and the decay rates -max Re p of their
/// closed-loop poles; the verifier's robustness of the loops in `robustness` (trace
/// index, the robustness of its loop: the sensitivity figure's peaks). Each figure is a pure function of these inputs: they are drawn in
/// parallel (rayon), and returned in the order of [`FIGURE_FILES`], the same bytes as one
/// after the other. The first figure (in that order) that fails gives the error.
pub(crate) fn figures(
    traces: &[crate::report::figures::Trace],
    marks: &[crate::report::figures::Marks],
    req: Option<&Requirements>,
    steps: &[crate::verify::StepMetrics],
    decay_per_s: &[f64],
    robustness: &[(usize, &crate::verify::Robustness)],
) -> Result<Vec<(String, String)>, FigureError> {
    use crate::report::figures;
    use rayon::prelude::*;
    // The step response (the longest to draw: two simulations) first, so that it starts
    // first; the others in their order.
    // L_x of the loops, drawn by the Nyquist and Nichols figures alike, and the outputs
    // the Bode and cross-error figures draw
    let (sweep, outputs) = (
        figures::LoopSweep::new(traces),
        figures::ChannelSweep::new(traces, req),
    );
    let (sweep, outputs) = (&sweep, &outputs);
    let jobs: [(usize, Draw); 7] = [
        (
            4,
            Box::new(|| figures::step_svg(traces, steps, decay_per_s)),
        ),
        (0, Box::new(|| figures::bode_svg_with(traces, req, outputs))),
        (
            1,
            Box::new(|| figures::margin_svg_with(traces, marks, req, sweep)),
        ),
        (
            2,
            Box::new(|| figures::nyquist_svg_with(traces, marks, sweep)),
        ),
        (
            3,
            Box::new(|| figures::cross_error_svg_with(traces, req, outputs)),
        ),
        (
            5,
            Box::new(|| figures::nichols_svg_with(traces, marks, sweep)),
        ),
        (
            6,
            Box::new(|| figures::sensitivity_svg_with(traces, req, robustness)),
        ),
    ];
    let mut drawn: Vec<(usize, Result<String, FigureError>)> =
        jobs.par_iter().map(|(i, draw)| (*i, draw())).collect();
    drawn.sort_by_key(|(i, _)| *i);
    drawn
        .into_iter()
        .map(|(i, svg)| svg.map(|svg| (FIGURE_FILES[i].to_string(), svg)))
        .collect()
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

/// [`figure_blocks`] taking the figures: each SVG moved into its block, not copied (the
/// report's SVGs are most of its bytes); [`take_figures`] gives them back as files once
/// the document is rendered.
pub(crate) fn figure_blocks_owned(figs: SvgFiles, captions: &[String]) -> Vec<Block> {
    figs.into_iter()
        .enumerate()
        .map(|(i, (file, svg))| Block::Figure {
            caption: captions.get(i).cloned().unwrap_or_else(|| file.clone()),
            file,
            svg,
        })
        .collect()
}

/// The figures of `blocks` as files (file name, SVG), in their order, moved out of the
/// blocks (left without their SVG).
pub(crate) fn take_figures(blocks: &mut [Block]) -> SvgFiles {
    blocks
        .iter_mut()
        .filter_map(|b| match b {
            Block::Figure { file, svg, .. } => Some((file.clone(), std::mem::take(svg))),
            _ => None,
        })
        .collect()
}

/// The figures of `blocks` as (file name, SVG), in their order, borrowed.
pub(crate) fn figures_of(blocks: &[Block]) -> impl Iterator<Item = (&str, &str)> {
    blocks.iter().filter_map(|b| match b {
        Block::Figure { file, svg, .. } => Some((file.as_str(), svg.as_str())),
        _ => None,
    })
}

/// The SVG files of a report: (file name, contents), in the order of [`FIGURE_FILES`].
pub(crate) type SvgFiles = Vec<(String, String)>;
