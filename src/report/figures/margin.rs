//! Open-loop loop-at-a-time L_x(jω) as gain and phase vs frequency, like MATLAB
//! `margin`: 0 dB and -180° references, every gain crossover marked with its phase
//! margin and every phase crossover with its gain margin (the verifier's crossings, not
//! recomputed here), the minimum ones heavier and in the title.

use super::axes::{ceil_to, finite_extent, floor_to, log_axis_labels, tick_label};
use super::grid::{db, freq_range_hz, grid_hz, wrapped_runs, LoopSweep};
use super::nyquist::Marks;
use super::style::dashed_line;
use super::style::{
    curve_markers, figure_width, finite_runs, font, legend_box, legend_height, px, pxi, role_curve,
    role_entry, solid, std_mesh, svg_of, Chart, Dash, Entry, Sample, FONT, LEGEND_GAP, NOTE_FONT,
    TWO_PANEL_H,
};
use super::svg_canvas::SvgCanvas;
use super::{distinct_loops, loop_label, perr, PlotResult, Role, Trace, WIDTH};
use crate::model::RateSensor;
use crate::spec::{Requirement, Requirements};
use crate::util::fmt::{fixed, sig};
use crate::verify::Margins;
use num_complex::Complex64;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::f64::consts::TAU;

pub(super) type BodeChart<'a, 'b> = Chart<'a, 'b, LogCoord<f64>, RangedCoordf64>;

/// What a mark stands for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MarkKind {
    /// A gain crossover (|L_x| = 1), value = phase margin, degrees.
    GainCrossover,
    /// A phase crossover (arg L_x = 180°), value = gain margin, dB.
    PhaseCrossover,
}

/// One marked crossing of the margin figure, straight from the verifier's list.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarginMark {
    pub trace: usize,
    pub kind: MarkKind,
    pub freq_hz: f64,
    /// Phase margin (deg) or gain margin (dB) as the verifier gives it (signed).
    pub value: f64,
    /// The crossing that sets the minimum margin of its kind.
    pub minimum: bool,
}

/// The marks of the figure: every positive-frequency crossing of `marks` (L_x is real,
/// so its negative-frequency half mirrors the positive one).
pub fn margin_marks(marks: &[Marks]) -> Vec<MarginMark> {
    let mut v = Vec::new();
    for &(trace, m) in marks {
        for g in m.gain_crossings.iter().filter(|g| g.freq_hz > 0.0) {
            v.push(MarginMark {
                trace,
                kind: MarkKind::GainCrossover,
                freq_hz: g.freq_hz,
                value: g.phase_margin_deg,
                minimum: m.phase_margin_hz == Some(g.freq_hz),
            });
        }
        for p in m.phase_crossings.iter().filter(|p| p.freq_hz > 0.0) {
            v.push(MarginMark {
                trace,
                kind: MarkKind::PhaseCrossover,
                freq_hz: p.freq_hz,
                value: p.gain_margin_db,
                minimum: m.gain_margin_hz == Some(p.freq_hz),
            });
        }
    }
    v
}

/// The label of a gain-crossover mark: its phase margin unsigned (distance to -180°),
/// a crossing the nutation resonance adds named as such.
fn pm_label(traces: &[Trace], marks: &[MarginMark], m: &MarginMark) -> String {
    use crate::report::crossing::{is_nutation_recrossing, pm_unsigned_deg};
    let first = marks
        .iter()
        .filter(|o| o.trace == m.trace && o.kind == MarkKind::GainCrossover)
        .map(|o| o.freq_hz)
        .fold(f64::INFINITY, f64::min);
    let pm = fixed(pm_unsigned_deg(m.value), 1);
    if is_nutation_recrossing(&traces[m.trace].rs.gyro, m.freq_hz, first) {
        format!("nutation re-crossing, {pm} deg")
    } else {
        format!("PM {pm} deg")
    }
}

/// The title line of one trace: its minimum GM and PM with their frequencies.
fn title_of(traces: &[Trace], i: usize, m: &Margins) -> String {
    let gm = match (m.gain_margin_db, m.gain_margin_hz) {
        (Some(g), Some(f)) => format!("GM = {} dB (at {} Hz)", fixed(g, 2), sig(f, 4)),
        _ => "GM unlimited (no phase crossover)".into(),
    };
    let pm = match (m.phase_margin_deg, m.phase_margin_hz) {
        (Some(p), Some(f)) => format!("PM = {} deg (at {} Hz)", fixed(p, 1), sig(f, 4)),
        _ => "PM unlimited (no gain crossover)".into(),
    };
    format!("{}: {gm}, {pm}", loop_label(traces, i))
}

/// Gain (dB) and phase (deg, any branch) of L_x on `f` (Hz).
fn loop_response(rs: &RateSensor, f: &[f64]) -> (Vec<f64>, Vec<f64>) {
    f.iter()
        .map(|&fh| {
            let z = rs.loop_at_a_time(Complex64::new(0.0, TAU * fh));
            (db(z.norm()), z.arg().to_degrees())
        })
        .unzip()
}

/// Open-loop gain and phase of the loop-at-a-time loop L_x of every distinct loop of
/// `traces`, phase wrapped into (-360°, 0], with the crossings of `marks` marked: at a
/// gain crossover a drop line through both panels and the phase margin as a segment
/// from -180° to the phase; at a phase crossover the gain margin as a segment from 0 dB
/// to the gain. The frequency axis is the one of the other figures (requirement bands
/// and the nutation frequency inside).
pub fn margin_svg(
    traces: &[Trace],
    marks: &[Marks],
    req: Option<&Requirements>,
) -> PlotResult<String> {
    let loops = distinct_loops(traces);
    let mut roots = Vec::new();
    for &i in &loops {
        roots.extend(traces[i].rs.loop_at_a_time_tf().1.roots());
    }
    margin_figure(traces, marks, req, &loops, &roots)
}

/// [`margin_svg`] with the roots of L_x's denominators from `sweep` ([`LoopSweep::new`]
/// of the same traces).
pub fn margin_svg_with(
    traces: &[Trace],
    marks: &[Marks],
    req: Option<&Requirements>,
    sweep: &LoopSweep,
) -> PlotResult<String> {
    let loops: Vec<usize> = sweep.loops.iter().map(|l| l.trace).collect();
    let mut roots = Vec::new();
    for l in &sweep.loops {
        roots.extend_from_slice(&l.den_roots);
    }
    margin_figure(traces, marks, req, &loops, &roots)
}

/// [`margin_svg`] of the distinct loops `loops` (the index of each one's first trace)
/// with `roots`, those of their L_x's denominators.
fn margin_figure(
    traces: &[Trace],
    marks: &[Marks],
    req: Option<&Requirements>,
    loops: &[usize],
    roots: &[Complex64],
) -> PlotResult<String> {
    let (lo, hi) = freq_range_hz(traces, req);
    let f = grid_hz(lo, hi, 1200, roots);
    let resp: Vec<(Vec<f64>, Vec<f64>)> = loops
        .iter()
        .map(|&i| loop_response(traces[i].rs, &f))
        .collect();
    let mm = margin_marks(marks);
    let title_h = 16 + 22 * marks.len().max(1) as u32;
    let panel_h = (TWO_PANEL_H - title_h) / 2;
    let gm_req = req.and_then(|r| r.limit(Requirement::GainMarginDb));
    let pm_req = req.and_then(|r| r.limit(Requirement::PhaseMarginDeg));
    // the legend, at the top of the column beside the plots
    let mut entries: Vec<Entry> = vec![(
        "0 dB and -180 deg (references)".into(),
        Sample::Line(solid(Role::Reference.color(), px(1)), Dash::Dashed),
    )];
    for &i in loops {
        entries.push(role_entry(
            format!("L_x, {}", loop_label(traces, i)),
            traces[i].role,
            Dash::Solid,
        ));
    }
    let red = Role::Requirement.color();
    if let Some(g) = gm_req {
        entries.push((
            format!(
                "requirement GM >= {} dB: gain <= -{} dB",
                fixed(g, 1),
                fixed(g, 1)
            ),
            Sample::Line(solid(red, px(2)), Dash::Dashed),
        ));
    }
    if let Some(p) = pm_req {
        entries.push((
            format!(
                "requirement PM >= {} deg: -180 +/- {}",
                fixed(p, 1),
                fixed(p, 1)
            ),
            Sample::Line(solid(red, px(2)), Dash::Dashed),
        ));
    }
    let width = figure_width(&entries);
    svg_of((width, TWO_PANEL_H), |root| {
        let (title, body) = root.split_vertically(px(title_h));
        for (k, &(ti, m)) in marks.iter().enumerate() {
            let Some(t) = traces.get(ti) else { continue };
            title
                .draw(&Text::new(
                    title_of(traces, ti, m),
                    (px(WIDTH / 2) as i32, pxi(8 + 22 * k as i32)),
                    font(16)
                        .into_font()
                        .color(&t.role.color())
                        .pos(Pos::new(HPos::Center, VPos::Top)),
                ))
                .map_err(perr)?;
        }
        let (plots, side) = body.split_horizontally(px(WIDTH));
        let (top, bottom) = plots.split_vertically(px(panel_h));
        let ctx = Panels {
            traces,
            loops,
            f: &f,
            resp: &resp,
            marks: &mm,
            range: (lo, hi),
            gm_req,
            pm_req,
        };
        gain_panel(&top, &ctx)?;
        phase_panel(&bottom, &ctx)?;
        legend_box(&side, (LEGEND_GAP as i32, 10), &entries)?;
        let list_top = 10 + legend_height(entries.len()) as i32 + 24;
        side_list(&side, list_top, traces, &mm)
    })
}

/// What both panels draw.
struct Panels<'p, 'a> {
    traces: &'p [Trace<'a>],
    loops: &'p [usize],
    f: &'p [f64],
    resp: &'p [(Vec<f64>, Vec<f64>)],
    marks: &'p [MarginMark],
    range: (f64, f64),
    /// The minimum gain margin required, dB.
    gm_req: Option<f64>,
    /// The minimum phase margin required, deg.
    pm_req: Option<f64>,
}

pub(super) fn panel_chart<'a, 'b>(
    area: &'a DrawingArea<SvgCanvas<'b>, Shift>,
    range: (f64, f64),
    y: (f64, f64),
    y_desc: &str,
    y_labels: usize,
    y_unit: f64,
) -> PlotResult<BodeChart<'a, 'b>> {
    let mut ch = ChartBuilder::on(area)
        .margin(px(10))
        .x_label_area_size(px(40))
        .y_label_area_size(px(70))
        .build_cartesian_2d((range.0..range.1).log_scale(), y.0..y.1)
        .map_err(perr)?;
    std_mesh(&mut ch.configure_mesh())
        .x_desc("frequency, Hz")
        .y_desc(y_desc)
        .x_label_formatter(&log_axis_labels(range.0, range.1))
        .y_labels(y_labels)
        .y_label_formatter(&|v| tick_label(*v * y_unit))
        .draw()
        .map_err(perr)?;
    Ok(ch)
}

/// A reference line at level `y` over the frequency range.
pub(super) fn level(ch: &mut BodeChart, range: (f64, f64), y: f64) -> PlotResult<()> {
    let st = solid(Role::Reference.color(), px(1));
    dashed_line(ch, vec![(range.0, y), (range.1, y)], px(6), px(4), st)?;
    Ok(())
}

/// Upper panel: |L_x| in dB, the 0 dB line, gain margins as segments from 0 dB.
fn gain_panel(area: &DrawingArea<SvgCanvas, Shift>, p: &Panels) -> PlotResult<()> {
    let (gmin, gmax) = finite_extent(p.resp.iter().flat_map(|r| r.0.iter().copied()));
    let ymin = floor_to(gmin.max(-120.0), 20.0).min(-40.0);
    let ymax = ceil_to(gmax.min(120.0), 20.0).max(40.0);
    let mut ch = panel_chart(area, p.range, (ymin, ymax), "gain of L_x, dB", 9, 1.0)?;
    level(&mut ch, p.range, 0.0)?;
    // what the GM labels must not cover: the curves and the 0 dB line
    let mut curves = vec![vec![(p.range.0, 0.0), (p.range.1, 0.0)]];
    curves.extend(
        p.marks
            .iter()
            .map(|m| vec![(m.freq_hz, ymin), (m.freq_hz, ymax)]),
    );
    for (k, &i) in p.loops.iter().enumerate().rev() {
        let t = &p.traces[i];
        let pts: Vec<(f64, f64)> =
            p.f.iter()
                .zip(&p.resp[k].0)
                .map(|(&x, &y)| (x, if y >= ymin && y <= ymax { y } else { f64::NAN }))
                .collect();
        curves.extend(finite_runs(pts.clone()));
        role_curve(&mut ch, pts, t.role, Dash::Solid)?;
    }
    if let Some(g) = p.gm_req {
        requirement_level(
            &mut ch,
            p.range,
            -g,
            &format!("GM limit: -{} dB", fixed(g, 1)),
        )?;
        curves.push(vec![(p.range.0, -g), (p.range.1, -g)]);
    }
    let pix = to_pixels(&ch, &curves);
    draw_marks(
        &mut ch,
        MarkPanel::Gain { bottom: ymin },
        p.marks,
        &pix,
        |i| p.traces[i].role.color(),
        |m| -m.value,
        |m| pm_label(p.traces, p.marks, m),
    )
}

/// Lower panel: arg L_x wrapped into (-360°, 0] (no jumps drawn at the wraps), the
/// -180° line, phase margins as segments from -180°.
fn phase_panel(area: &DrawingArea<SvgCanvas, Shift>, p: &Panels) -> PlotResult<()> {
    let q = quarter_turns;
    let (mut ch, mut curves) = phase_chart(area, p.range, p.marks)?;
    for (k, &i) in p.loops.iter().enumerate().rev() {
        let c = p.traces[i].role.color();
        for run in wrapped_runs(p.f, &p.resp[k].1, 0.0) {
            let run: Vec<(f64, f64)> = run.into_iter().map(|(x, y)| (x, q(y))).collect();
            curves.push(run.clone());
            curve_markers(&ch, &run, p.traces[i].role)?;
            ch.draw_series(LineSeries::new(run, solid(c, px(2))))
                .map_err(perr)?;
        }
    }
    if let Some(pm) = p.pm_req {
        for (y, s) in [
            (
                -180.0 + pm,
                format!("PM limit: -180 + {} deg", fixed(pm, 1)),
            ),
            (
                -180.0 - pm,
                format!("PM limit: -180 - {} deg", fixed(pm, 1)),
            ),
        ] {
            requirement_level(&mut ch, p.range, q(y), &s)?;
            curves.push(vec![(p.range.0, q(y)), (p.range.1, q(y))]);
        }
    }
    let pix = to_pixels(&ch, &curves);
    draw_marks(
        &mut ch,
        MarkPanel::Phase,
        p.marks,
        &pix,
        |i| p.traces[i].role.color(),
        |m| q(m.value - 180.0),
        |m| pm_label(p.traces, p.marks, m),
    )
}

/// Polylines in data coordinates (what a panel's labels must not cover).
pub(super) type Curves = Vec<Vec<(f64, f64)>>;

/// Degrees in quarter turns: the phase panels are drawn in deg / 90, so that the ticks
/// fall on multiples of 90°.
pub(super) fn quarter_turns(deg: f64) -> f64 {
    deg / 90.0
}

/// The phase panel's chart over `range` (Hz), wrapped phase in quarter turns, with its
/// -180° line; and what its labels must not cover so far: the -180° line and the drop
/// line of each of `marks`.
pub(super) fn phase_chart<'a, 'b>(
    area: &'a DrawingArea<SvgCanvas<'b>, Shift>,
    range: (f64, f64),
    marks: &[MarginMark],
) -> PlotResult<(BodeChart<'a, 'b>, Curves)> {
    let q = quarter_turns;
    let mut ch = panel_chart(
        area,
        range,
        (-4.0 - 1e-9, 1e-9),
        "phase of L_x, deg (wrapped)",
        5,
        90.0,
    )?;
    level(&mut ch, range, q(-180.0))?;
    let mut curves = vec![vec![(range.0, q(-180.0)), (range.1, q(-180.0))]];
    curves.extend(
        marks
            .iter()
            .map(|m| vec![(m.freq_hz, -4.0), (m.freq_hz, 0.0)]),
    );
    Ok((ch, curves))
}

/// The panel [`draw_marks`] draws on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum MarkPanel {
    /// The gain panel (dB) down to `bottom`: a gain crossover on 0 dB with a drop line
    /// from 0 dB to the bottom; a phase crossover's gain margin as a segment from 0 dB,
    /// labelled.
    Gain { bottom: f64 },
    /// The phase panel (quarter turns, 0 at its top): a phase crossover on -180° with a
    /// drop line from the top; a gain crossover's phase margin as a segment from -180°
    /// with a drop line from the top, labelled.
    Phase,
}

/// The crossing marks of a gain or phase panel (heavier and filled for the minimum
/// margins): `color` of a trace's marks; `margin_end` where the segment of a mark's
/// margin ends (a phase crossover's gain on the gain panel, a gain crossover's phase on
/// the phase panel, in the panel's units); `pm_label` the label of a gain crossover (a
/// phase crossover's is its gain margin). The labels are placed clear of `pix`
/// ([`mark_label`]) and of each other.
pub(super) fn draw_marks(
    ch: &mut BodeChart,
    panel: MarkPanel,
    marks: &[MarginMark],
    pix: &[Vec<(i32, i32)>],
    color: impl Fn(usize) -> RGBColor,
    margin_end: impl Fn(&MarginMark) -> f64,
    pm_label: impl Fn(&MarginMark) -> String,
) -> PlotResult<()> {
    // the level a margin is measured from: 0 dB, or -180° in quarter turns
    let (reference, margin_kind) = match panel {
        MarkPanel::Gain { .. } => (0.0, MarkKind::PhaseCrossover),
        MarkPanel::Phase => (-2.0, MarkKind::GainCrossover),
    };
    let mut placed = Vec::new();
    for m in marks {
        let c = color(m.trace);
        let f = m.freq_hz;
        if m.kind != margin_kind {
            let bottom = match panel {
                MarkPanel::Gain { bottom } => (0.0, bottom),
                MarkPanel::Phase => (0.0, reference),
            };
            drop_line(ch, f, bottom, c)?;
            dot(ch, (f, reference), c, m.minimum)?;
            continue;
        }
        let end = margin_end(m);
        if panel == MarkPanel::Phase {
            drop_line(ch, f, (0.0, end), c)?;
        }
        let w = if m.minimum { px(3) } else { px(1) };
        ch.draw_series(LineSeries::new(vec![(f, reference), (f, end)], solid(c, w)))
            .map_err(perr)?;
        dot(ch, (f, end), c, m.minimum)?;
        let label = match m.kind {
            MarkKind::GainCrossover => pm_label(m),
            MarkKind::PhaseCrossover => format!("GM {} dB", fixed(m.value, 1)),
        };
        mark_label(ch, (f, end), pix, &mut placed, label, c)?;
    }
    Ok(())
}

/// A requirement level `y` (red, dashed) over the frequency range, labelled `s` just
/// above it at the left end.
pub(super) fn requirement_level(
    ch: &mut BodeChart,
    range: (f64, f64),
    y: f64,
    s: &str,
) -> PlotResult<()> {
    let red = Role::Requirement.color();
    dashed_line(
        ch,
        vec![(range.0, y), (range.1, y)],
        px(8),
        px(4),
        solid(red, px(2)),
    )?;
    let style = font(12)
        .into_font()
        .color(&red)
        .pos(Pos::new(HPos::Left, VPos::Bottom));
    ch.draw_series(std::iter::once(
        EmptyElement::at((range.0 * 1.15, y)) + Text::new(s.to_string(), (0, -pxi(3)), style),
    ))
    .map_err(perr)?;
    Ok(())
}

/// A thin dotted vertical at `f` between the levels `y`.
pub(super) fn drop_line(ch: &mut BodeChart, f: f64, y: (f64, f64), c: RGBColor) -> PlotResult<()> {
    dashed_line(
        ch,
        vec![(f, y.0), (f, y.1)],
        px(2),
        px(3),
        solid(c.mix(0.7), px(1)),
    )?;
    Ok(())
}

/// A mark at `p`: filled when it sets the minimum margin.
pub(super) fn dot(ch: &mut BodeChart, p: (f64, f64), c: RGBColor, minimum: bool) -> PlotResult<()> {
    let st = if minimum {
        solid(c, px(2)).filled()
    } else {
        solid(c, px(2))
    };
    ch.draw_series(std::iter::once(Circle::new(p, px(4), st)))
        .map_err(perr)?;
    Ok(())
}

/// A pixel box (x0, y0, x1, y1), backend coordinates.
pub(super) type PixBox = (i32, i32, i32, i32);

/// `curves` (data coordinates) in the backend coordinates of `ch`, for [`mark_label`]
/// (mapped once for all the labels of a panel).
pub(super) fn to_pixels(ch: &BodeChart, curves: &[Vec<(f64, f64)>]) -> Vec<Vec<(i32, i32)>> {
    curves
        .iter()
        .map(|cv| cv.iter().map(|q| ch.backend_coord(q)).collect())
        .collect()
}

/// A label in a white box beside the mark at `p`: at the first of a few places around
/// it (right or left, above or below, nearer first) where the box stays inside the
/// plotting area, crosses none of the curves `pix` (backend coordinates,
/// [`to_pixels`]) and none of the labels already `placed`; the nearest place if none is
/// free.
pub(super) fn mark_label(
    ch: &mut BodeChart,
    p: (f64, f64),
    pix: &[Vec<(i32, i32)>],
    placed: &mut Vec<PixBox>,
    s: String,
    c: RGBColor,
) -> PlotResult<()> {
    let style = font(12).into_font().color(&c);
    let (w, h) = ch
        .plotting_area()
        .estimate_text_size(&s, &style)
        .map_err(perr)?;
    let (pad, w, h) = (pxi(3), w as i32, h as i32);
    let (bw, bh) = (w + 2 * pad, h + 2 * pad);
    let a = ch.backend_coord(&p);
    let (rx, ry) = ch.plotting_area().get_pixel_range();
    let g = pxi(8);
    let mut cands: Vec<(i32, i32)> = Vec::new();
    for d in [g, pxi(30), pxi(56)] {
        for (dx, dy) in [(g, -d - bh), (g, d), (-g - bw, -d - bh), (-g - bw, d)] {
            cands.push((a.0 + dx, a.1 + dy));
        }
    }
    let boxes = cands.iter().map(|&(x, y)| (x, y, x + bw, y + bh));
    let inside = |b: &PixBox| rx.start <= b.0 && b.2 <= rx.end && ry.start <= b.1 && b.3 <= ry.end;
    let free = |b: &PixBox| {
        inside(b)
            && !placed.iter().any(|o| overlap(b, o))
            && !pix.iter().any(|cv| polyline_hits(cv, b))
    };
    let chosen = boxes
        .clone()
        .find(|b| free(b))
        .or_else(|| boxes.clone().find(|b| inside(b)))
        .unwrap_or((a.0 + g, a.1 + g, a.0 + g + bw, a.1 + g + bh));
    placed.push(chosen);
    let rel = (chosen.0 - a.0, chosen.1 - a.1);
    ch.draw_series(std::iter::once(
        EmptyElement::at(p)
            + Rectangle::new([rel, (rel.0 + bw, rel.1 + bh)], WHITE.mix(0.9).filled())
            + Rectangle::new([rel, (rel.0 + bw, rel.1 + bh)], solid(c, px(1)))
            + Text::new(s, (rel.0 + pad, rel.1 + pad), style),
    ))
    .map_err(perr)?;
    Ok(())
}

/// Whether two pixel boxes overlap.
fn overlap(a: &PixBox, b: &PixBox) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

/// Whether the polyline `pts` (pixels) enters the box `b`: tested at its vertices and at
/// 8 points along every segment.
fn polyline_hits(pts: &[(i32, i32)], b: &PixBox) -> bool {
    let inb =
        |x: f64, y: f64| b.0 as f64 <= x && x <= b.2 as f64 && b.1 as f64 <= y && y <= b.3 as f64;
    pts.windows(2).any(|w| {
        // the points tested lie on the segment (exactly: small integers and eighths), so
        // a segment whose bounding box misses the box has none inside
        if w[0].0.max(w[1].0) < b.0
            || w[0].0.min(w[1].0) > b.2
            || w[0].1.max(w[1].1) < b.1
            || w[0].1.min(w[1].1) > b.3
        {
            return false;
        }
        let (p, q) = (
            (w[0].0 as f64, w[0].1 as f64),
            (w[1].0 as f64, w[1].1 as f64),
        );
        (0..=8).any(|k| {
            let t = k as f64 / 8.0;
            inb(p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1))
        })
    })
}

/// The list of crossings beside the plots, from `y` px down.
fn side_list(
    side: &DrawingArea<SvgCanvas, Shift>,
    mut y: i32,
    traces: &[Trace],
    marks: &[MarginMark],
) -> PlotResult<()> {
    let text = |s: &str, y: i32, c: RGBColor| {
        side.draw(&Text::new(
            s.to_string(),
            (pxi(LEGEND_GAP as i32 + 4), pxi(y)),
            (FONT, px(NOTE_FONT)).into_font().color(&c),
        ))
        .map_err(perr)
    };
    for s in [
        "filled: the minimum margin",
        "PM = |wrap(arg L_x + 180 deg)|",
        "GM = -20 log10 |L_x| at arg L_x = 180 deg",
    ] {
        text(s, y, BLACK)?;
        y += 18;
    }
    y += 10;
    let mut last = usize::MAX;
    for m in marks {
        let t = &traces[m.trace];
        let c = t.role.color();
        if m.trace != last {
            y += 8;
            text(
                &format!("crossings, {}:", loop_label(traces, m.trace)),
                y,
                c,
            )?;
            y += 18;
            last = m.trace;
        }
        let s = mark_line(&t.rs.gyro, m, first_gain_crossing(marks, m.trace));
        text(&s, y, c)?;
        y += 18;
    }
    Ok(())
}

/// The lowest gain crossover of trace `trace` among `marks`, Hz (infinite: none).
pub(super) fn first_gain_crossing(marks: &[MarginMark], trace: usize) -> f64 {
    marks
        .iter()
        .filter(|o| o.trace == trace && o.kind == MarkKind::GainCrossover)
        .map(|o| o.freq_hz)
        .fold(f64::INFINITY, f64::min)
}

/// A crossing's line in a figure's list, e.g. "gain crossover 60.38 Hz: PM 57.0 deg" (a
/// nutation re-crossing named as such, `first_hz` its trace's lowest gain crossover) or
/// "phase crossover 214.2 Hz: GM 13.98 dB".
pub(super) fn mark_line(gyro: &crate::model::Gyro, m: &MarginMark, first_hz: f64) -> String {
    match m.kind {
        MarkKind::GainCrossover => format!(
            "{} {} Hz: PM {} deg",
            crate::report::crossing::gain_crossing_name(gyro, m.freq_hz, first_hz),
            sig(m.freq_hz, 4),
            fixed(crate::report::crossing::pm_unsigned_deg(m.value), 1)
        ),
        MarkKind::PhaseCrossover => format!(
            "phase crossover {} Hz: GM {} dB",
            sig(m.freq_hz, 4),
            fixed(m.value, 2)
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;
    use crate::verify::loop_at_a_time_margins;

    /// The marks are the verifier's positive-frequency crossings, each a true crossing
    /// of L_x (|L_x| = 1 or arg L_x = 180°, checked on the model), with the minima the
    /// verifier reports flagged.
    #[test]
    fn marks_are_the_verifiers_crossings() {
        let e = catalog::find("MG-4").unwrap();
        let rs = RateSensor::new(e.gyro, e.lp);
        let m = loop_at_a_time_margins(&rs);
        let mm = margin_marks(&[(0, &m)]);
        let n_pos = m.gain_crossings.iter().filter(|g| g.freq_hz > 0.0).count()
            + m.phase_crossings.iter().filter(|p| p.freq_hz > 0.0).count();
        assert_eq!(mm.len(), n_pos);
        assert!(mm.len() >= 2);
        for k in &mm {
            let z = rs.loop_at_a_time(Complex64::new(0.0, TAU * k.freq_hz));
            match k.kind {
                MarkKind::GainCrossover => {
                    assert!((z.norm() - 1.0).abs() < 1e-4, "{k:?} {}", z.norm());
                    // PM = wrap(arg L + 180°), the mark's phase in the window is PM - 180°
                    let ph = super::super::grid::wrap_window_deg(z.arg().to_degrees());
                    assert!((ph - (k.value - 180.0)).abs() < 1e-3, "{k:?} {ph}");
                }
                MarkKind::PhaseCrossover => {
                    assert!(z.im.abs() < 1e-4 * z.norm() && z.re < 0.0, "{k:?} {z}");
                    assert!((-db(z.norm()) - k.value).abs() < 1e-3, "{k:?}");
                }
            }
        }
        let min_pm = mm
            .iter()
            .filter(|k| k.kind == MarkKind::GainCrossover)
            .min_by(|a, b| a.value.abs().total_cmp(&b.value.abs()))
            .unwrap();
        assert!(min_pm.minimum);
        assert_eq!(Some(min_pm.value.abs()), m.phase_margin_deg);
        assert_eq!(mm.iter().filter(|k| k.minimum).count(), 2);
    }
}
