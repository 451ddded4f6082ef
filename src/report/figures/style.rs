//! Look of the figures: font, palette, line styles, curves with their legend entries,
//! the legend box and the SVG canvas.

use super::svg_canvas::{apply_extras, MarkerShape, Markers, Polyline, SvgCanvas};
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

/// The grid, axes, ticks and label fonts shared by every Cartesian chart, in display px:
/// a light line between two bold ones on a linear axis (the minor lines of a log axis
/// stay each decade's 2-9).
pub(super) fn std_mesh<'m, 'a, 'b, 'c, X, Y>(
    m: &'m mut MeshStyle<'a, 'b, X, Y, SvgCanvas<'c>>,
) -> &'m mut MeshStyle<'a, 'b, X, Y, SvgCanvas<'c>>
where
    X: Ranged,
    Y: Ranged,
{
    m.label_style(font(14))
        .axis_desc_style(font(16))
        .light_line_style(solid(RGBColor(235, 235, 235), px(1)))
        .bold_line_style(solid(RGBColor(205, 205, 205), px(1)))
        .y_max_light_lines(1)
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
    /// The analog loop beside the design's sampled loop (drawn dashed).
    Analog,
}

impl Role {
    /// The marker along the role's curves, so that the roles stay apart printed in grey:
    /// none for the design, hollow squares for the catalog loop, hollow circles for the
    /// loop alone, hollow triangles for design B.
    pub(super) fn marker(self) -> Option<Marker> {
        match self {
            Role::Design | Role::Requirement | Role::Reference | Role::Analog => None,
            Role::Catalog => Some(Marker::Square),
            Role::LoopAlone => Some(Marker::Circle),
            Role::SecondDesign => Some(Marker::Triangle),
        }
    }

    /// The colour of the role.
    pub fn color(self) -> RGBColor {
        match self {
            Role::Design => RGBColor(0, 114, 178),
            Role::LoopAlone => RGBColor(86, 180, 233),
            Role::Catalog => RGBColor(230, 159, 0),
            Role::SecondDesign => RGBColor(204, 121, 167),
            Role::Requirement => RGBColor(200, 0, 0),
            Role::Reference => RGBColor(120, 120, 120),
            Role::Analog => RGBColor(0, 158, 115),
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
    // most curves are finite throughout: one run, the points themselves (not copied)
    if !pts.is_empty() && pts.iter().all(|p| p.0.is_finite() && p.1.is_finite()) {
        return vec![pts];
    }
    finite_spans(&pts).into_iter().map(<[_]>::to_vec).collect()
}

/// The runs of [`finite_runs`] as slices of `pts`.
fn finite_spans(pts: &[(f64, f64)]) -> Vec<&[(f64, f64)]> {
    pts.split(|p| !(p.0.is_finite() && p.1.is_finite()))
        .filter(|run| !run.is_empty())
        .collect()
}

/// The plotting area of `chart` (its own coordinates stripped) and `run` mapped once to
/// backend coordinates relative to it (the area adds its offset back and clamps into its
/// rectangle, as plotters' coordinate mapping does).
type AreaPoints<'b> = (DrawingArea<SvgCanvas<'b>, Shift>, Vec<(i32, i32)>);

fn area_points<'b, X, Y>(chart: &Chart<'_, 'b, X, Y>, run: &[(f64, f64)]) -> AreaPoints<'b>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let area = chart.plotting_area().strip_coord_spec();
    let (rx, ry) = area.get_pixel_range();
    let points = run
        .iter()
        .map(|p| {
            let (x, y) = chart.backend_coord(p);
            (x - rx.start, y - ry.start)
        })
        .collect();
    (area, points)
}

/// Draw `run` on `chart` as one polyline in `style` ([`area_points`]). No series
/// annotation is made. `dash`: (drawn, left out) canvas units along the line, none for
/// solid; dashed, it is one polyline with a dash pattern laid along its drawn length.
/// `simplify`: written with the points the line needs (a sampled function,
/// [`super::simplify`]); false: through every point (data).
pub(super) fn draw_simplified<X, Y>(
    chart: &Chart<'_, '_, X, Y>,
    run: &[(f64, f64)],
    style: ShapeStyle,
    dash: Option<(u32, u32)>,
    simplify: bool,
) -> PlotResult<()>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let (area, points) = area_points(chart, run);
    draw_points(&area, points, style, dash, simplify)
}

/// [`draw_simplified`] of points already on `area`.
fn draw_points(
    area: &DrawingArea<SvgCanvas, Shift>,
    points: Vec<(i32, i32)>,
    style: ShapeStyle,
    dash: Option<(u32, u32)>,
    simplify: bool,
) -> PlotResult<()> {
    area.draw(&Polyline {
        points,
        style,
        dash,
        every_point: !simplify,
    })
    .map_err(perr)
}

/// A dashed line through `pts` (finite), `on` canvas units drawn and `off` left out
/// along it.
pub(super) fn dashed_line<X, Y>(
    chart: &Chart<'_, '_, X, Y>,
    pts: Vec<(f64, f64)>,
    on: u32,
    off: u32,
    style: ShapeStyle,
) -> PlotResult<()>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    draw_simplified(chart, &pts, style, Some((on, off)), true)
}

/// Line style of a series: solid, or dashed (channel "cross", "loop alone").
#[derive(Clone, Copy, PartialEq)]
pub(super) enum Dash {
    Solid,
    Dashed,
}

impl Dash {
    /// Canvas units drawn and left out along a line of this style (none: solid).
    pub(super) fn pattern(self) -> Option<(u32, u32)> {
        match self {
            Dash::Solid => None,
            Dash::Dashed => Some((px(7), px(5))),
        }
    }
}

/// Dashed for the "loop alone" trace (beside its compensated trace), else solid.
pub(super) fn dash_of(t: &Trace) -> Dash {
    if t.role == Role::LoopAlone {
        Dash::Dashed
    } else {
        Dash::Solid
    }
}

pub(super) type Chart<'a, 'b, X, Y> = ChartContext<'a, SvgCanvas<'b>, Cartesian2d<X, Y>>;

/// Draw one curve (split at non-finite points) in colour `c`.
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
    for run in finite_spans(&pts) {
        draw_simplified(chart, run, style, dash.pattern(), true)?;
    }
    Ok(())
}

/// A hollow marker along a curve (white inside, so it reads over other lines).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Marker {
    Square,
    Circle,
    Triangle,
}

/// Arc length between two markers along a curve, displayed px.
const MARKER_EVERY: f64 = 90.0;

/// Half the size of a marker, displayed px.
const MARKER_R: i32 = 4;

/// Draw `marker` centred at each of `centres` (canvas units of `area`) in colour `col`,
/// all as one element.
fn draw_markers(
    area: &DrawingArea<SvgCanvas, Shift>,
    centres: Vec<(i32, i32)>,
    marker: Marker,
    col: RGBColor,
) -> PlotResult<()> {
    let shape = match marker {
        Marker::Square => MarkerShape::Square,
        Marker::Circle => MarkerShape::Circle,
        Marker::Triangle => MarkerShape::Triangle,
    };
    area.draw(&Markers {
        centres,
        shape,
        r: pxi(MARKER_R),
        color: col,
        stroke: px(2),
    })
    .map_err(perr)
}

/// Markers of `role` along `pts` (data coordinates of `chart`), one every
/// [`MARKER_EVERY`] px of drawn length, the first after a role-dependent offset so that
/// the markers of curves lying on one another do not coincide.
pub(super) fn curve_markers<X, Y>(
    chart: &Chart<'_, '_, X, Y>,
    pts: &[(f64, f64)],
    role: Role,
) -> PlotResult<()>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    if role.marker().is_none() {
        return Ok(());
    }
    for run in finite_spans(pts) {
        let (area, points) = area_points(chart, run);
        markers_along(&area, &points, role)?;
    }
    Ok(())
}

/// [`curve_markers`] along one run of points already on `area`.
fn markers_along(
    area: &DrawingArea<SvgCanvas, Shift>,
    points: &[(i32, i32)],
    role: Role,
) -> PlotResult<()> {
    let Some(marker) = role.marker() else {
        return Ok(());
    };
    let offset = match marker {
        Marker::Square => 0.25,
        Marker::Circle => 0.5,
        Marker::Triangle => 0.75,
    } * MARKER_EVERY;
    let (w, h) = area.dim_in_pixel();
    let (w, h) = (w as i32, h as i32);
    let step = MARKER_EVERY * SCALE as f64;
    let pix: Vec<(f64, f64)> = points.iter().map(|&(x, y)| (x as f64, y as f64)).collect();
    let mut next = offset * SCALE as f64;
    let mut s = 0.0;
    let mut centres = Vec::new();
    for seg in pix.windows(2) {
        let d = ((seg[1].0 - seg[0].0).powi(2) + (seg[1].1 - seg[0].1).powi(2)).sqrt();
        while d > 0.0 && s + d >= next {
            let t = (next - s) / d;
            let c = (
                (seg[0].0 + t * (seg[1].0 - seg[0].0)).round() as i32,
                (seg[0].1 + t * (seg[1].1 - seg[0].1)).round() as i32,
            );
            let r = pxi(MARKER_R);
            if r <= c.0 && c.0 + r <= w && r <= c.1 && c.1 + r <= h {
                centres.push(c);
            }
            next += step;
        }
        s += d;
    }
    draw_markers(area, centres, marker, role.color())
}

/// Draw one curve of `role` (its colour, `dash`, and its markers along it, drawn over
/// the whole curve); its legend entry is [`role_entry`].
pub(super) fn role_curve<'a, 'b: 'a, X, Y>(
    chart: &mut Chart<'a, 'b, X, Y>,
    pts: Vec<(f64, f64)>,
    role: Role,
    dash: Dash,
) -> PlotResult<()>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    role_curve_pixels(chart, pts, role, dash).map(drop)
}

/// [`role_curve`], returning the curve's runs in backend coordinates (clamped to the
/// plotting area), for labels to keep off it.
pub(super) fn role_curve_pixels<'a, 'b: 'a, X, Y>(
    chart: &mut Chart<'a, 'b, X, Y>,
    pts: Vec<(f64, f64)>,
    role: Role,
    dash: Dash,
) -> PlotResult<Vec<Vec<(i32, i32)>>>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let style = solid(role.color(), px(2));
    let runs: Vec<AreaPoints> = finite_spans(&pts)
        .into_iter()
        .map(|run| area_points(chart, run))
        .collect();
    for (area, points) in &runs {
        draw_points(area, points.clone(), style, dash.pattern(), true)?;
    }
    for (area, points) in &runs {
        markers_along(area, points, role)?;
    }
    Ok(runs
        .into_iter()
        .map(|(area, points)| {
            let (x0, y0) = area.get_base_pixel();
            points.into_iter().map(|(x, y)| (x + x0, y + y0)).collect()
        })
        .collect())
}

/// The entry of a curve drawn by [`role_curve`].
pub(super) fn role_entry(label: impl Into<String>, role: Role, dash: Dash) -> Entry {
    let st = solid(role.color(), px(2));
    match role.marker() {
        Some(m) => (label.into(), Sample::Marked(st, dash, m)),
        None => (label.into(), Sample::Line(st, dash)),
    }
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
    /// A line of the style with a marker on it.
    Marked(ShapeStyle, Dash, Marker),
}

/// One legend entry: text and sample.
pub(super) type Entry = (String, Sample);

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
    area: &DrawingArea<SvgCanvas, Shift>,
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
        let line = |st: ShapeStyle, dash: Dash| match dash {
            Dash::Solid => area.draw(&PathElement::new(vec![(xs, yc), (xe, yc)], st)),
            Dash::Dashed => area.draw(&plotters::element::DashedPathElement::new(
                vec![(xs, yc), (xe, yc)],
                px(7),
                px(5),
                st,
            )),
        };
        match *sample {
            Sample::Line(st, dash) => line(st, dash).map_err(perr)?,
            Sample::Triangle(c) => area
                .draw(&TriangleMarker::new(
                    ((xs + xe) / 2, yc),
                    px(6),
                    solid(c, px(2)).filled(),
                ))
                .map_err(perr)?,
            Sample::Cross(c) => area
                .draw(&Cross::new(((xs + xe) / 2, yc), px(5), solid(c, px(2))))
                .map_err(perr)?,
            Sample::Marked(st, dash, m) => {
                line(st, dash).map_err(perr)?;
                let c = RGBColor(st.color.0, st.color.1, st.color.2);
                draw_markers(area, vec![((xs + xe) / 2, yc)], m, c)?;
            }
        }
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

/// Width of the column beside the plots that holds the legend and the notes, displayed
/// px, at least: with the plots' [`super::WIDTH`] every frequency-response figure
/// (Bode, margin, sensitivity, cross error) has one canvas width unless a legend entry
/// is longer.
pub(super) const SIDE_W: u32 = 400;

/// Height of a figure of one panel, displayed px.
pub(super) const ONE_PANEL_H: u32 = 600;

/// Height of a figure of two panels (magnitude or gain above, phase below), displayed px.
pub(super) const TWO_PANEL_H: u32 = 880;

/// Width of a figure whose plots are [`super::WIDTH`] wide with the side column holding
/// `entries`, displayed px.
pub(super) fn figure_width(entries: &[Entry]) -> u32 {
    super::WIDTH + LEGEND_GAP + SIDE_W.max(legend_width(entries) + 12)
}

/// Font sizes of every figure, displayed px: titles, axis titles, tick labels and
/// legend entries, annotations on the data.
pub(super) const TITLE_FONT: u32 = 18;
pub(super) const NOTE_FONT: u32 = 13;

/// The SVG text of a white figure of `size` displayed px on which `draw` draws: the
/// canvas is SCALE times larger (so whole canvas units are sub-pixel positions) and the
/// root element keeps the displayed width and height with the canvas as its viewBox.
pub(super) fn svg_of(
    size: (u32, u32),
    draw: impl FnOnce(&DrawingArea<SvgCanvas, Shift>) -> PlotResult<()>,
) -> PlotResult<String> {
    let canvas = (px(size.0), px(size.1));
    // the figures are 30-150 kB: one allocation for most
    let mut buf = String::with_capacity(1 << 18);
    let (mut dashes, mut inserts) = (Vec::new(), Vec::new());
    {
        // rectangle outlines (legend border) one displayed pixel wide
        let root =
            SvgCanvas::new(&mut buf, &mut dashes, &mut inserts, canvas, px(1)).into_drawing_area();
        root.fill(&WHITE).map_err(perr)?;
        draw(&root)?;
        root.present().map_err(perr)?;
    }
    let mut buf = apply_extras(&buf, &dashes, &inserts);
    // the root element with the displayed size (plotters writes the canvas size there)
    let canvas_root = format!("<svg width=\"{}\" height=\"{}\" ", canvas.0, canvas.1);
    if buf.starts_with(&canvas_root) {
        let shown = format!("<svg width=\"{}\" height=\"{}\" ", size.0, size.1);
        buf.replace_range(..canvas_root.len(), &shown);
    }
    Ok(buf)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Runs split at every non-finite point (no empty run); a finite curve is one run.
    #[test]
    fn finite_runs_split_at_non_finite_points() {
        let n = f64::NAN;
        let p = |x: f64, y: f64| (x, y);
        assert_eq!(finite_runs(vec![]), Vec::<Vec<(f64, f64)>>::new());
        assert_eq!(
            finite_runs(vec![p(n, 1.0), p(2.0, n)]),
            Vec::<Vec<(f64, f64)>>::new()
        );
        assert_eq!(
            finite_runs(vec![p(1.0, 2.0), p(3.0, 4.0)]),
            vec![vec![p(1.0, 2.0), p(3.0, 4.0)]]
        );
        assert_eq!(
            finite_runs(vec![
                p(n, 0.0),
                p(1.0, 1.0),
                p(2.0, f64::INFINITY),
                p(n, n),
                p(3.0, 3.0),
                p(4.0, 4.0),
                p(5.0, n)
            ]),
            vec![vec![p(1.0, 1.0)], vec![p(3.0, 3.0), p(4.0, 4.0)]]
        );
    }

    #[test]
    fn roles_have_distinct_colours() {
        let all = [
            Role::Design,
            Role::LoopAlone,
            Role::Catalog,
            Role::SecondDesign,
            Role::Requirement,
            Role::Reference,
            Role::Analog,
        ];
        for (i, a) in all.iter().enumerate() {
            for b in &all[i + 1..] {
                assert_ne!(a.color(), b.color(), "{a:?} and {b:?}");
            }
        }
        assert_eq!(Role::Requirement.color(), RGBColor(200, 0, 0));
    }
}
