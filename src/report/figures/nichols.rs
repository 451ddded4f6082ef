//! Nichols chart of the loop-at-a-time loop L_x(jω): open-loop gain (dB) against phase
//! (degrees, wrapped into a fixed window [-360°, 0°]), with the critical point
//! (-180°, 0 dB), closed-loop constant-magnitude contours (M-circles) in closed form,
//! frequency ticks along the curve and the verifier's gain and phase crossovers marked.

use super::axes::{ceil_to, finite_extent, floor_to};
use super::grid::{db, LoopSweep};
use super::labels::{around, text_size, Placer};
use super::style::dashed_line;
use super::style::{
    figure_width, font, legend_box, legend_height, px, pxi, role_curve_pixels, role_entry, solid,
    std_mesh, svg_of, Chart, Dash, Entry, Sample, LEGEND_GAP, NOTE_FONT, ONE_PANEL_H, TITLE_FONT,
};
use super::svg_canvas::SvgCanvas;
use super::{loop_label, perr, Marks, PlotResult, Role, Trace, WIDTH};
use crate::model::RateSensor;
use crate::util::fmt::{fixed, sig};
use crate::verify;
use num_complex::Complex64;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::f64::consts::TAU;

/// Phase window of the chart, degrees: every phase is wrapped into it.
pub const NICHOLS_PHASE_DEG: (f64, f64) = (-360.0, 0.0);
/// Closed-loop magnitudes |L/(1+L)| of the M-circles drawn, dB.
pub const M_CIRCLES_DB: [f64; 4] = [0.5, 1.0, 3.0, 6.0];
/// Gain axis limits, dB: the curve is clipped to this band (the integrator's gain at low
/// frequency and the roll-off at high frequency leave it).
const GAIN_LIMITS_DB: (f64, f64) = (-60.0, 60.0);

/// Spacing of the phase ticks and gridlines, degrees (MATLAB's Nichols grid).
pub const PHASE_TICK_DEG: f64 = 45.0;

/// The chart's abscissa is the phase in units of [`PHASE_TICK_DEG`], so that the axis's
/// whole-number ticks fall every 45° (labelled in degrees); every point is drawn
/// through [`at`].
type NicholsChart<'a, 'b> = Chart<'a, 'b, RangedCoordf64, RangedCoordf64>;

/// The chart point of Nichols point (phase deg, gain dB).
fn at(p: (f64, f64)) -> (f64, f64) {
    (p.0 / PHASE_TICK_DEG, p.1)
}

/// The phase ticks of the window: every [`PHASE_TICK_DEG`] from its lower to its upper
/// end, both included (-360, -315, ..., -45, 0).
pub fn phase_ticks_deg() -> Vec<f64> {
    let (lo, hi) = NICHOLS_PHASE_DEG;
    let n = ((hi - lo) / PHASE_TICK_DEG).round() as usize;
    (0..=n).map(|i| lo + PHASE_TICK_DEG * i as f64).collect()
}

/// `deg` wrapped into the window [`NICHOLS_PHASE_DEG`] (its upper end excluded).
pub fn wrap_phase_deg(deg: f64) -> f64 {
    let (lo, hi) = NICHOLS_PHASE_DEG;
    let span = hi - lo;
    lo + (deg - lo).rem_euclid(span)
}

/// The Nichols point (phase deg in the window, gain dB) of a complex loop value.
pub fn nichols_point(l: Complex64) -> (f64, f64) {
    if !(l.norm().is_finite() && l.norm() > 0.0) {
        return (f64::NAN, f64::NAN);
    }
    (wrap_phase_deg(l.arg().to_degrees()), db(l.norm()))
}

/// A point of the M-circle of closed-loop magnitude `m_db`: the loop value whose
/// closed loop is T = M e^{jθ}, i.e. L = T/(1 − T) (so L/(1 + L) = T exactly), as a
/// Nichols point. For M > 1 (m_db > 0) θ over a full turn gives the closed contour
/// around the critical point.
pub fn m_circle_point(m_db: f64, theta_rad: f64) -> (f64, f64) {
    let t = Complex64::from_polar(10f64.powf(m_db / 20.0), theta_rad);
    nichols_point(t / (1.0 - t))
}

/// Split a polyline in the phase window where it wraps (a phase step above 180°) or
/// leaves the gain band `g` (dB), so no segment is drawn across the chart.
fn nichols_runs(pts: &[(f64, f64)], g: (f64, f64)) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(pts.len());
    let mut prev: Option<(f64, f64)> = None;
    for &p in pts {
        let inside = p.1 >= g.0 && p.1 <= g.1;
        if let Some(q) = prev {
            if (p.0 - q.0).abs() > 180.0 {
                out.push((f64::NAN, f64::NAN));
            }
        }
        out.push(if inside { p } else { (f64::NAN, f64::NAN) });
        prev = Some(p);
    }
    out
}

/// The Nichols points of L_x(j 2π f) for every f (Hz).
pub fn nichols_curve(rs: &RateSensor, f_hz: &[f64]) -> Vec<(f64, f64)> {
    f_hz.iter()
        .map(|&f| nichols_point(rs.loop_at_a_time(Complex64::new(0.0, TAU * f))))
        .collect()
}

/// Gain axis: the curves' extent rounded out to 10 dB, within [`GAIN_LIMITS_DB`], and
/// always including ±20 dB around 0 dB (the crossovers and M-circles).
fn gain_range_db(curves: &[Vec<(f64, f64)>]) -> (f64, f64) {
    let (lo, hi) = finite_extent(curves.iter().flatten().map(|p| p.1));
    let lo = if lo.is_finite() {
        floor_to(lo, 10.0)
    } else {
        -20.0
    };
    let hi = if hi.is_finite() {
        ceil_to(hi, 10.0)
    } else {
        20.0
    };
    (
        lo.clamp(GAIN_LIMITS_DB.0, -20.0),
        hi.clamp(20.0, GAIN_LIMITS_DB.1),
    )
}

/// Nichols chart of the loop-at-a-time loop L_x(jω) of every distinct loop of `traces`,
/// with the M-circles of [`M_CIRCLES_DB`], decade frequency ticks along each curve and
/// the gain crossovers (circles, on 0 dB) and phase crossovers (squares, on -180°) of
/// `marks` numbered and listed beside the chart. The labels on the chart are placed
/// clear of each other and of the marks ([`Placer`]).
pub fn nichols_svg(traces: &[Trace], marks: &[Marks]) -> PlotResult<String> {
    nichols_svg_with(traces, marks, &LoopSweep::new(traces))
}

/// [`nichols_svg`] on the sweep of L_x of `traces` ([`LoopSweep::new`] of the same
/// traces).
pub fn nichols_svg_with(
    traces: &[Trace],
    marks: &[Marks],
    sweep: &LoopSweep,
) -> PlotResult<String> {
    let loops: Vec<(usize, &RateSensor)> = sweep
        .loops
        .iter()
        .map(|l| (l.trace, traces[l.trace].rs))
        .collect();
    let curves: Vec<Vec<(f64, f64)>> = sweep
        .loops
        .iter()
        .map(|l| l.lx.iter().map(|&z| nichols_point(z)).collect())
        .collect();
    let g = gain_range_db(&curves);
    let red = Role::Requirement.color();
    // the legend beside the chart, off the data
    let mut entries: Vec<Entry> = loops
        .iter()
        .map(|&(i, _)| {
            role_entry(
                format!("L_x, {}", loop_label(traces, i)),
                traces[i].role,
                Dash::Solid,
            )
        })
        .collect();
    entries.push(("critical point (-180 deg, 0 dB)".into(), Sample::Cross(red)));
    let width = figure_width(&entries);
    let list_top = LEGEND_TOP + legend_height(entries.len()) as i32 + 24;
    let n_lines: usize = marks
        .iter()
        .map(|(_, m)| 1 + m.gain_crossings.len() + m.phase_crossings.len())
        .sum();
    let side_h = list_top + SIDE_ROW * (KEY.len() + n_lines) as i32 + SIDE_ROW;
    let height = ONE_PANEL_H.max(side_h as u32);
    svg_of((width, height), |root| {
        let (plot, side) = root.split_horizontally(px(WIDTH));
        let mut ch = ChartBuilder::on(&plot)
            .caption("Nichols chart, loop-at-a-time L_x(jw)", font(TITLE_FONT))
            .margin(px(12))
            .x_label_area_size(px(44))
            .y_label_area_size(px(70))
            .build_cartesian_2d(
                NICHOLS_PHASE_DEG.0 / PHASE_TICK_DEG..NICHOLS_PHASE_DEG.1 / PHASE_TICK_DEG,
                g.0..g.1,
            )
            .map_err(perr)?;
        std_mesh(&mut ch.configure_mesh())
            .x_desc("open-loop phase arg L_x, deg (ticks every 45 deg)")
            .y_desc("open-loop gain |L_x|, dB")
            .x_labels(phase_ticks_deg().len())
            .max_light_lines(1)
            .y_labels(((g.1 - g.0) / 10.0) as usize + 1)
            .x_label_formatter(&|v| format!("{:.0}", v * PHASE_TICK_DEG))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .draw()
            .map_err(perr)?;
        let (rx, ry) = ch.plotting_area().get_pixel_range();
        let mut placer = Placer::new((rx.start, ry.start, rx.end, ry.end));
        reference_lines(&mut ch, g, &mut placer)?;
        m_circles(&mut ch, g, &mut placer)?;
        // drawn last to first, so that the first loop (the design) lies on top
        for (k, &(i, _)) in loops.iter().enumerate().rev() {
            let run = nichols_runs(&curves[k], g).into_iter().map(at).collect();
            for pix in role_curve_pixels(&mut ch, run, traces[i].role, Dash::Solid)? {
                placer.take_line(&pix);
            }
        }
        ch.draw_series(std::iter::once(Cross::new(
            at((-180.0, 0.0)),
            px(7),
            solid(red, px(2)),
        )))
        .map_err(perr)?;
        placer.take_around(ch.backend_coord(&at((-180.0, 0.0))), pxi(8));
        // every mark is kept free before any label is placed
        let crossings = crossing_points(traces, marks);
        for c in &crossings {
            placer.take_around(ch.backend_coord(&at(c.p)), pxi(MARK_R + 1));
        }
        let ticks: Vec<Vec<(f64, (f64, f64))>> =
            loops.iter().map(|&(_, rs)| decade_points(rs, g)).collect();
        for p in ticks.iter().flatten() {
            placer.take_around(ch.backend_coord(&at(p.1)), pxi(TICK_R + 1));
        }
        let lines = mark_crossings(&mut ch, traces, marks, &crossings, &mut placer)?;
        for (k, &(i, _)) in loops.iter().enumerate() {
            frequency_ticks(
                &mut ch,
                &ticks[k],
                traces[i].role.color(),
                k % 2 == 1,
                &mut placer,
            )?;
        }
        legend_box(&side, (LEGEND_GAP as i32, LEGEND_TOP), &entries)?;
        side_panel(&side, list_top, &lines)
    })
}

/// Top of the legend box, displayed px.
const LEGEND_TOP: i32 = 40;

/// Line spacing of the side panel, displayed px.
const SIDE_ROW: i32 = 18;

/// Half-size of a crossing mark, displayed px.
const MARK_R: i32 = 6;

/// Radius of a decade-frequency dot, displayed px.
const TICK_R: i32 = 3;

/// Font of the labels on the chart, displayed px.
const LABEL_FONT: u32 = 12;

/// A label `s` of `size` (displayed px) for the point `p` (chart coordinates), at the
/// first free place ([`Placer::place`]) of the places [`around`] it (`first`, `gap`).
#[allow(clippy::too_many_arguments)]
fn placed_label(
    ch: &mut NicholsChart,
    placer: &mut Placer,
    p: (f64, f64),
    s: String,
    size: u32,
    c: RGBColor,
    first: usize,
    gap: i32,
) -> PlotResult<()> {
    let a = ch.backend_coord(&p);
    let wh = text_size(&s, px(size));
    let tl = placer.place(a, wh, &around(wh, gap, first));
    ch.draw_series(std::iter::once(
        EmptyElement::at(p)
            + Text::new(
                s,
                (tl.0 - a.0, tl.1 - a.1),
                font(size)
                    .into_font()
                    .color(&c)
                    .pos(Pos::new(HPos::Left, VPos::Top)),
            ),
    ))
    .map_err(perr)?;
    Ok(())
}

/// The -180° gridline (the phase crossovers lie on it) and the 0 dB line (the gain
/// crossovers), darker than the grid, the -180° line labelled at its foot.
fn reference_lines(ch: &mut NicholsChart, g: (f64, f64), placer: &mut Placer) -> PlotResult<()> {
    let c = RGBColor(90, 90, 90);
    ch.draw_series(std::iter::once(PathElement::new(
        vec![at((-180.0, g.0)), at((-180.0, g.1))],
        solid(c, px(2)),
    )))
    .map_err(perr)?;
    ch.draw_series(std::iter::once(PathElement::new(
        vec![
            at((NICHOLS_PHASE_DEG.0, 0.0)),
            at((NICHOLS_PHASE_DEG.1, 0.0)),
        ],
        solid(c, px(1)),
    )))
    .map_err(perr)?;
    let ends = |p: [(f64, f64); 2]| [ch.backend_coord(&at(p[0])), ch.backend_coord(&at(p[1]))];
    placer.take_line(&ends([(-180.0, g.0), (-180.0, g.1)]));
    placer.take_line(&ends([
        (NICHOLS_PHASE_DEG.0, 0.0),
        (NICHOLS_PHASE_DEG.1, 0.0),
    ]));
    let s = "-180 deg".to_string();
    let a = ch.backend_coord(&at((-180.0, g.0)));
    let (w, h) = text_size(&s, px(LABEL_FONT));
    let x = a.0 + pxi(3);
    placer.take((x, a.1 - h, x + w, a.1));
    ch.draw_series(std::iter::once(
        EmptyElement::at(at((-180.0, g.0)))
            + Text::new(
                s,
                (pxi(3), -h),
                font(LABEL_FONT)
                    .into_font()
                    .color(&c)
                    .pos(Pos::new(HPos::Left, VPos::Top)),
            ),
    ))
    .map_err(perr)?;
    Ok(())
}

/// The M-circles of [`M_CIRCLES_DB`], thin grey, each labelled at its top.
fn m_circles(ch: &mut NicholsChart, g: (f64, f64), placer: &mut Placer) -> PlotResult<()> {
    let grey = RGBColor(150, 150, 150);
    for m in M_CIRCLES_DB {
        let pts: Vec<(f64, f64)> = (0..=720)
            .map(|i| m_circle_point(m, TAU * i as f64 / 720.0))
            .collect();
        let run = nichols_runs(&pts, g);
        for r in super::style::finite_runs(run.into_iter().map(at).collect()) {
            dashed_line(ch, r, px(5), px(4), solid(grey, px(1)))?;
        }
        // Label at the contour's highest point within the band (its top, near -180°).
        let top = pts.iter().filter(|p| p.1.is_finite() && p.1 <= g.1).fold(
            (f64::NAN, f64::NEG_INFINITY),
            |a, &p| if p.1 > a.1 { p } else { a },
        );
        if top.0.is_finite() {
            let s = format!("{} dB", fixed(m, if m < 1.0 { 1 } else { 0 }));
            let wh = text_size(&s, px(LABEL_FONT));
            let offsets = [(pxi(3), -wh.1 - pxi(3)), (-wh.0 - pxi(3), -wh.1 - pxi(3))];
            let a = ch.backend_coord(&at(top));
            let tl = placer.place(a, wh, &offsets);
            ch.draw_series(std::iter::once(
                EmptyElement::at(at(top))
                    + Text::new(
                        s,
                        (tl.0 - a.0, tl.1 - a.1),
                        font(LABEL_FONT)
                            .into_font()
                            .color(&RGBColor(90, 90, 90))
                            .pos(Pos::new(HPos::Left, VPos::Top)),
                    ),
            ))
            .map_err(perr)?;
        }
    }
    Ok(())
}

/// The decade frequencies (Hz) within the verifier's search range of `rs` and their
/// Nichols points inside the gain band `g`.
fn decade_points(rs: &RateSensor, g: (f64, f64)) -> Vec<(f64, (f64, f64))> {
    let (lo, hi) = verify::search_range_rad_s(rs);
    let (k0, k1) = (
        (lo / TAU).log10().ceil() as i32,
        (hi / TAU).log10().floor() as i32,
    );
    (k0..=k1)
        .map(|k| {
            let f = 10f64.powi(k);
            (
                f,
                nichols_point(rs.loop_at_a_time(Complex64::new(0.0, TAU * f))),
            )
        })
        .filter(|(_, p)| p.1 >= g.0 && p.1 <= g.1)
        .collect()
}

/// Dots with labels ("10 Hz") at the decade frequencies `ticks` along a curve: below
/// right of the dot first, or (`left`, the second loop drawn, whose dots fall near the
/// first's) above left first, else the next free place around it.
fn frequency_ticks(
    ch: &mut NicholsChart,
    ticks: &[(f64, (f64, f64))],
    c: RGBColor,
    left: bool,
    placer: &mut Placer,
) -> PlotResult<()> {
    for &(f, p) in ticks {
        ch.draw_series(std::iter::once(Circle::new(
            at(p),
            px(TICK_R as u32),
            c.filled(),
        )))
        .map_err(perr)?;
        let s = format!("{} Hz", super::axes::decade_label(f));
        let first = if left { 1 } else { 0 };
        placed_label(ch, placer, at(p), s, LABEL_FONT, c, first, pxi(TICK_R + 3))?;
    }
    Ok(())
}

/// One crossing to mark: the trace, its Nichols point, gain (true) or phase crossover,
/// and its line in the list.
struct Crossing {
    trace: usize,
    p: (f64, f64),
    gain: bool,
    line: String,
}

/// The crossings of `marks`, numbered from 1 in the verifier's order (gain crossovers,
/// then phase crossovers, as the Nyquist plot), each with its list line.
fn crossing_points(traces: &[Trace], marks: &[Marks]) -> Vec<Crossing> {
    let mut v = Vec::new();
    let mut n = 0;
    for &(ti, mg) in marks {
        let Some(t) = traces.get(ti) else { continue };
        let first_gc = mg
            .gain_crossings
            .iter()
            .map(|c| c.freq_hz)
            .fold(f64::INFINITY, f64::min);
        let at_hz = |f: f64| nichols_point(t.rs.loop_at_a_time(Complex64::new(0.0, TAU * f)));
        for gc in &mg.gain_crossings {
            n += 1;
            v.push(Crossing {
                trace: ti,
                p: at_hz(gc.freq_hz),
                gain: true,
                line: format!(
                    "{n} {} {} Hz: PM {} deg",
                    crate::report::crossing::gain_crossing_name(&t.rs.gyro, gc.freq_hz, first_gc),
                    sig(gc.freq_hz, 4),
                    fixed(
                        crate::report::crossing::pm_unsigned_deg(gc.phase_margin_deg),
                        1
                    )
                ),
            });
        }
        for pc in &mg.phase_crossings {
            n += 1;
            v.push(Crossing {
                trace: ti,
                p: at_hz(pc.freq_hz),
                gain: false,
                line: format!(
                    "{n} phase crossover {} Hz: GM {} dB",
                    sig(pc.freq_hz, 4),
                    fixed(pc.gain_margin_db, 2)
                ),
            });
        }
    }
    v
}

/// Mark the `crossings` of `marks`, numbered from 1 (the number placed clear of the
/// other labels); returns the list lines, a heading per trace.
fn mark_crossings(
    ch: &mut NicholsChart,
    traces: &[Trace],
    marks: &[Marks],
    crossings: &[Crossing],
    placer: &mut Placer,
) -> PlotResult<Vec<(RGBColor, String)>> {
    let mut lines = Vec::new();
    for &(ti, _) in marks {
        let Some(t) = traces.get(ti) else { continue };
        let c = t.role.color();
        lines.push((c, format!("crossings, {}:", loop_label(traces, ti))));
        for (k, x) in crossings.iter().enumerate().filter(|(_, x)| x.trace == ti) {
            marker(ch, x.p, c, x.gain)?;
            let n = format!("{}", k + 1);
            placed_label(ch, placer, at(x.p), n, 14, c, 2, pxi(MARK_R + 2))?;
            lines.push((c, x.line.clone()));
        }
    }
    Ok(lines)
}

/// A circle (gain crossover) or square (phase crossover) at Nichols point `p`.
fn marker(ch: &mut NicholsChart, p: (f64, f64), c: RGBColor, gain: bool) -> PlotResult<()> {
    let r = pxi(MARK_R);
    if gain {
        ch.draw_series(std::iter::once(
            EmptyElement::at(at(p)) + Circle::new((0, 0), r as u32, solid(c, px(2))),
        ))
        .map_err(perr)?;
    } else {
        // a closed path, not a Rectangle: the SVG backend writes no stroke width for rects
        ch.draw_series(std::iter::once(
            EmptyElement::at(at(p))
                + PathElement::new(
                    vec![(-r, -r), (r, -r), (r, r), (-r, r), (-r, -r)],
                    solid(c, px(2)),
                ),
        ))
        .map_err(perr)?;
    }
    Ok(())
}

/// The key to the marks and contours, beside the chart.
const KEY: [&str; 9] = [
    "circles: gain crossovers (|L_x| = 1, 0 dB)",
    "squares: phase crossovers (arg L_x = -180 deg)",
    "PM = |wrap(arg L_x + 180 deg)|",
    "GM = |20 log10 |L_x|| at a phase crossover",
    "dots: decade frequencies along the curve",
    "grey dashed: M-circles |L_x/(1 + L_x)| =",
    "  0.5, 1, 3, 6 dB (closed-loop magnitude)",
    "phase wrapped into [-360, 0) deg",
    "dark lines: -180 deg and 0 dB",
];

/// Side panel from `top` px down: the key to the marks and contours and the crossing
/// list.
fn side_panel(
    side: &DrawingArea<SvgCanvas, Shift>,
    top: i32,
    lines: &[(RGBColor, String)],
) -> PlotResult<()> {
    let mut y = top;
    let text = |s: &str, y: i32, c: RGBColor| {
        side.draw(&Text::new(
            s.to_string(),
            (pxi(LEGEND_GAP as i32 + 4), pxi(y)),
            font(NOTE_FONT).into_font().color(&c),
        ))
        .map_err(perr)
    };
    let grey = RGBColor(60, 60, 60);
    for s in KEY {
        text(s, y, grey)?;
        y += SIDE_ROW;
    }
    y += SIDE_ROW / 2;
    for (c, s) in lines {
        text(s, y, *c)?;
        y += SIDE_ROW;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phase_ticks_every_45_deg_with_minus_180() {
        let t = phase_ticks_deg();
        assert_eq!(t.len(), 9);
        assert_eq!(t[0], -360.0);
        assert_eq!(t[8], 0.0);
        assert!(t.contains(&-180.0));
        for w in t.windows(2) {
            assert_eq!(w[1] - w[0], 45.0);
        }
    }

    #[test]
    fn wrap_into_window() {
        assert_eq!(wrap_phase_deg(-90.0), -90.0);
        assert_eq!(wrap_phase_deg(90.0), -270.0);
        assert_eq!(wrap_phase_deg(-450.0), -90.0);
        assert_eq!(wrap_phase_deg(0.0), -360.0);
        assert_eq!(wrap_phase_deg(-180.0), -180.0);
    }
}
