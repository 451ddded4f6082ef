//! Look of the figures: font, palette, line styles, curves with their legend entries,
//! the legend box and the SVG canvas.

use super::{perr, PlotResult, Trace};
use plotters::chart::MeshStyle;
use plotters::coord::Shift;
use plotters::prelude::*;

pub(super) const FONT: &str = "sans-serif";

/// Drawing scale: every pixel size of a figure (font sizes, stroke widths, margins, label
/// areas, dash patterns, legend offsets) goes through [`px`], so that the canvas can be
/// drawn at SCALE times its displayed size (plotters' SVG backend writes whole-pixel
/// coordinates) and shown at 1× through the SVG's viewBox.
pub(super) const SCALE: u32 = 10;

/// `n` displayed pixels in canvas units.
pub(super) const fn px(n: u32) -> u32 {
    n * SCALE
}

/// `n` displayed pixels in canvas units, signed (element offsets, text positions).
pub(super) const fn pxi(n: i32) -> i32 {
    n * SCALE as i32
}

/// The font at `size` displayed px.
pub(super) fn font(size: u32) -> (&'static str, u32) {
    (FONT, px(size))
}

/// The grid, axes, ticks and label fonts shared by every Cartesian chart, in display px.
pub(super) fn std_mesh<'m, 'a, 'b, 'c, X, Y>(
    m: &'m mut MeshStyle<'a, 'b, X, Y, SVGBackend<'c>>,
) -> &'m mut MeshStyle<'a, 'b, X, Y, SVGBackend<'c>>
where
    X: Ranged,
    Y: Ranged,
{
    m.label_style(font(14))
        .axis_desc_style(font(16))
        .light_line_style(solid(RGBColor(235, 235, 235), px(1)))
        .bold_line_style(solid(RGBColor(205, 205, 205), px(1)))
        .axis_style(solid(BLACK, px(1)))
        .set_all_tick_mark_size(px(5))
}

/// What a curve or line of a figure stands for; each role has one fixed colour in every
/// figure and report (colour-blind-safe Okabe-Ito hues for the loops), so that e.g. the
/// catalog loop looks the same whatever else is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// The design of the report (compensated outputs when it has a compensator); in a
    /// comparison, design A.
    Design,
    /// The design's loop without its decoupling compensator (drawn dashed).
    LoopAlone,
    /// The catalog loop (Table 1) of the design's gyro.
    Catalog,
    /// Design B of a comparison.
    SecondDesign,
    /// A requirement or limit (red).
    Requirement,
    /// Reference lines: 0 dB, -3 dB, -180°, settling band (grey).
    Reference,
}

impl Role {
    /// The colour of the role.
    pub fn color(self) -> RGBColor {
        match self {
            Role::Design => RGBColor(0, 114, 178),
            Role::LoopAlone => RGBColor(86, 180, 233),
            Role::Catalog => RGBColor(230, 159, 0),
            Role::SecondDesign => RGBColor(204, 121, 167),
            Role::Requirement => RGBColor(200, 0, 0),
            Role::Reference => RGBColor(120, 120, 120),
        }
    }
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

/// Dashed for the "loop alone" trace (beside its compensated trace), else solid.
pub(super) fn dash_of(t: &Trace) -> Dash {
    if t.role == Role::LoopAlone {
        Dash::Dashed
    } else {
        Dash::Solid
    }
}

pub(super) type Chart<'a, 'b, X, Y> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<X, Y>>;

/// Draw one curve (split at non-finite points); its legend entry is [`curve_entry`].
pub(super) fn curve<'a, 'b: 'a, X, Y>(
    chart: &mut Chart<'a, 'b, X, Y>,
    pts: Vec<(f64, f64)>,
    c: RGBColor,
    dash: Dash,
) -> PlotResult<()>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let style = solid(c, px(2));
    for run in finite_runs(pts) {
        match dash {
            Dash::Solid => chart.draw_series(LineSeries::new(run, style)),
            Dash::Dashed => chart.draw_series(DashedLineSeries::new(run, px(7), px(5), style)),
        }
        .map_err(perr)?;
    }
    Ok(())
}

/// The sample drawn before a legend entry's text.
#[derive(Clone, Copy)]
pub(super) enum Sample {
    /// A line of the style, solid or dashed.
    Line(ShapeStyle, Dash),
    /// A filled triangle marker of the colour.
    Triangle(RGBColor),
    /// A cross marker of the colour.
    Cross(RGBColor),
}

/// One legend entry: text and sample.
pub(super) type Entry = (String, Sample);

/// The entry of a curve drawn by [`curve`] in colour `c`.
pub(super) fn curve_entry(label: impl Into<String>, c: RGBColor, dash: Dash) -> Entry {
    (label.into(), Sample::Line(solid(c, px(2)), dash))
}

const LEGEND_FONT: u32 = 14;
const LEGEND_ROW: i32 = 20;
const LEGEND_PAD: i32 = 8;
const LEGEND_SAMPLE: i32 = 24;

/// Width of a legend box holding `entries`, displayed px: the widest text in the legend
/// font, the sample and the paddings.
pub(super) fn legend_width(entries: &[Entry]) -> u32 {
    let f = font(LEGEND_FONT).into_font();
    let text = entries
        .iter()
        .filter_map(|(l, _)| f.box_size(l).ok())
        .map(|(w, _)| w)
        .max()
        .unwrap_or(0);
    text.div_ceil(SCALE) + (3 * LEGEND_PAD + LEGEND_SAMPLE) as u32 + 2
}

/// Height of a legend box of `n` entries, displayed px.
pub(super) fn legend_height(n: usize) -> u32 {
    (LEGEND_ROW * n as i32 + 2 * LEGEND_PAD) as u32
}

/// A legend box of `entries` with its top-left corner at `at` (displayed px) of `area`:
/// drawn in its own area beside the plots, so it cannot cover data.
pub(super) fn legend_box(
    area: &DrawingArea<SVGBackend, Shift>,
    at: (i32, i32),
    entries: &[Entry],
) -> PlotResult<()> {
    if entries.is_empty() {
        return Ok(());
    }
    let (x0, y0) = (pxi(at.0), pxi(at.1));
    let w = pxi(legend_width(entries) as i32);
    let h = pxi(legend_height(entries.len()) as i32);
    area.draw(&Rectangle::new(
        [(x0, y0), (x0 + w, y0 + h)],
        WHITE.filled(),
    ))
    .map_err(perr)?;
    // the border as a closed path: the SVG backend writes no stroke width for rects
    area.draw(&PathElement::new(
        vec![
            (x0, y0),
            (x0 + w, y0),
            (x0 + w, y0 + h),
            (x0, y0 + h),
            (x0, y0),
        ],
        solid(BLACK, px(1)),
    ))
    .map_err(perr)?;
    for (k, (label, sample)) in entries.iter().enumerate() {
        let yc = y0 + pxi(LEGEND_PAD + LEGEND_ROW * k as i32 + LEGEND_ROW / 2);
        let xs = x0 + pxi(LEGEND_PAD);
        let xe = xs + pxi(LEGEND_SAMPLE);
        match *sample {
            Sample::Line(st, Dash::Solid) => {
                area.draw(&PathElement::new(vec![(xs, yc), (xe, yc)], st))
            }
            Sample::Line(st, Dash::Dashed) => {
                area.draw(&plotters::element::DashedPathElement::new(
                    vec![(xs, yc), (xe, yc)],
                    px(7),
                    px(5),
                    st,
                ))
            }
            Sample::Triangle(c) => area.draw(&TriangleMarker::new(
                ((xs + xe) / 2, yc),
                px(6),
                solid(c, px(2)).filled(),
            )),
            Sample::Cross(c) => area.draw(&Cross::new(((xs + xe) / 2, yc), px(5), solid(c, px(2)))),
        }
        .map_err(perr)?;
        area.draw(&Text::new(
            label.clone(),
            (xe + pxi(LEGEND_PAD), yc),
            TextStyle::from(font(LEGEND_FONT).into_font()).pos(
                plotters::style::text_anchor::Pos::new(
                    plotters::style::text_anchor::HPos::Left,
                    plotters::style::text_anchor::VPos::Center,
                ),
            ),
        ))
        .map_err(perr)?;
    }
    Ok(())
}

/// Gap between a plotting area and the legend beside it, displayed px.
pub(super) const LEGEND_GAP: u32 = 14;

/// The SVG text of a white figure of `size` displayed px on which `draw` draws: the
/// canvas is SCALE times larger (so whole canvas units are sub-pixel positions) and the
/// root element keeps the displayed width and height with the canvas as its viewBox.
pub(super) fn svg_of(
    size: (u32, u32),
    draw: impl FnOnce(&DrawingArea<SVGBackend, Shift>) -> PlotResult<()>,
) -> PlotResult<String> {
    let canvas = (px(size.0), px(size.1));
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, canvas).into_drawing_area();
        root.fill(&WHITE).map_err(perr)?;
        draw(&root)?;
        root.present().map_err(perr)?;
    }
    let head = format!(
        "<svg width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\"",
        canvas.0, canvas.1, canvas.0, canvas.1
    );
    let shown = format!(
        "<svg width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\"",
        size.0, size.1, canvas.0, canvas.1
    );
    if !buf.starts_with(&head) {
        return Err(format!(
            "plot: unexpected SVG root {:?}",
            &buf[..buf.len().min(80)]
        ));
    }
    // the backend writes rectangle outlines (legend border) without a stroke width,
    // i.e. one canvas unit: give them one displayed pixel
    let outline = format!("fill=\"none\" stroke-width=\"{}\" stroke=", px(1));
    let mut out = String::with_capacity(buf.len() + 64);
    for line in buf.replacen(&head, &shown, 1).split_inclusive('\n') {
        if line.starts_with("<rect ") && !line.contains("stroke-width") {
            out.push_str(&line.replace("fill=\"none\" stroke=", &outline));
        } else {
            out.push_str(line);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roles_have_distinct_colours() {
        let all = [
            Role::Design,
            Role::LoopAlone,
            Role::Catalog,
            Role::SecondDesign,
            Role::Requirement,
            Role::Reference,
        ];
        for (i, a) in all.iter().enumerate() {
            for b in &all[i + 1..] {
                assert_ne!(a.color(), b.color(), "{a:?} and {b:?}");
            }
        }
        assert_eq!(Role::Requirement.color(), RGBColor(200, 0, 0));
    }
}
