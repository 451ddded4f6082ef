//! Look of the figures: font, palette, line styles, curves with their legend entries,
//! the legend box and the SVG canvas.

use super::{perr, PlotResult, Trace};
use plotters::coord::Shift;
use plotters::prelude::*;

pub(super) const FONT: &str = "sans-serif";

/// Drawing scale: every pixel size of a figure (font sizes, stroke widths, margins, label
/// areas, dash patterns, legend offsets) goes through [`px`], so that the canvas can be
/// drawn at SCALE times its displayed size (plotters' SVG backend writes whole-pixel
/// coordinates) and shown at 1× through the SVG's viewBox.
pub(super) const SCALE: u32 = 1;

/// `n` displayed pixels in canvas units.
pub(super) const fn px(n: u32) -> u32 {
    n * SCALE
}

/// Colors of the traces, in order (colour-blind-safe Okabe-Ito blue, vermillion, green,
/// purple).
const PALETTE: [RGBColor; 4] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
];

/// Color of trace `i`.
pub(super) fn color(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// An unfilled stroke of color `c` and width `w`, px.
pub(super) fn solid<C: Color>(c: C, w: u32) -> ShapeStyle {
    ShapeStyle {
        color: c.to_rgba(),
        filled: false,
        stroke_width: w,
    }
}

/// Split a polyline where a value is not finite (so a clipped curve is not joined across).
pub(super) fn finite_runs(pts: Vec<(f64, f64)>) -> Vec<Vec<(f64, f64)>> {
    let mut runs = Vec::new();
    let mut cur = Vec::new();
    for p in pts {
        if p.0.is_finite() && p.1.is_finite() {
            cur.push(p);
        } else if !cur.is_empty() {
            runs.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        runs.push(cur);
    }
    runs
}

/// Line style of a series: solid, or dashed (channel "cross", "loop alone").
#[derive(Clone, Copy, PartialEq)]
pub(super) enum Dash {
    Solid,
    Dashed,
}

/// Dashed for the "loop alone" trace that follows its compensated trace, else solid.
pub(super) fn dash_of(traces: &[Trace], i: usize) -> Dash {
    let t = &traces[i];
    if i > 0 && traces[i - 1].rs == t.rs && t.comp.is_none() {
        Dash::Dashed
    } else {
        Dash::Solid
    }
}

pub(super) type Chart<'a, 'b, X, Y> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<X, Y>>;

/// Draw one curve (split at non-finite points) with a legend entry.
pub(super) fn curve<'a, 'b: 'a, X, Y>(
    chart: &mut Chart<'a, 'b, X, Y>,
    pts: Vec<(f64, f64)>,
    c: RGBColor,
    dash: Dash,
    label: &str,
) -> PlotResult<()>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let style = solid(c, 2);
    let mut first = true;
    for run in finite_runs(pts) {
        let ann = match dash {
            Dash::Solid => chart
                .draw_series(LineSeries::new(run, style))
                .map_err(perr)?,
            Dash::Dashed => chart
                .draw_series(DashedLineSeries::new(run, 7, 5, style))
                .map_err(perr)?,
        };
        if first && !label.is_empty() {
            ann.label(label).legend(move |(x, y)| match dash {
                Dash::Solid => PathElement::new(vec![(x, y), (x + 24, y)], style).into_dyn(),
                Dash::Dashed => plotters::element::DashedPathElement::new(
                    vec![(x, y), (x + 24, y)],
                    7,
                    5,
                    style,
                )
                .into_dyn(),
            });
        }
        first = false;
    }
    Ok(())
}

/// The legend box of the chart's labelled series at `pos`.
pub(super) fn legend<'a, 'b: 'a, X, Y>(
    chart: &mut Chart<'a, 'b, X, Y>,
    pos: SeriesLabelPosition,
) -> PlotResult<()>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    chart
        .configure_series_labels()
        .position(pos)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font((FONT, 14))
        .draw()
        .map_err(perr)
}

/// The SVG text of a white canvas of `size` px on which `draw` draws.
pub(super) fn svg_of(
    size: (u32, u32),
    draw: impl FnOnce(&DrawingArea<SVGBackend, Shift>) -> PlotResult<()>,
) -> PlotResult<String> {
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, size).into_drawing_area();
        root.fill(&WHITE).map_err(perr)?;
        draw(&root)?;
        root.present().map_err(perr)?;
    }
    Ok(buf)
}
