//! Nichols chart of the loop-at-a-time loop L_x(jω): open-loop gain (dB) against phase
//! (degrees, wrapped into a fixed window [-360°, 0°]), with the critical point
//! (-180°, 0 dB), closed-loop constant-magnitude contours (M-circles) in closed form,
//! frequency ticks along the curve and the verifier's gain and phase crossovers marked.

use super::axes::{ceil_to, finite_extent, floor_to};
use super::grid::{db, grid_hz};
use super::inner_legend::labelled_sampled_curve;
use super::style::dashed_line;
use super::style::{
    curve_entry, legend_box, legend_height, px, pxi, solid, svg_of, Chart, Dash, Entry, Sample,
    FONT,
};
use super::svg_canvas::SvgCanvas;
use super::{distinct_loops, perr, Marks, PlotResult, Trace};
use crate::model::RateSensor;
use crate::util::fmt::{fixed, sig};
use crate::verify;
use num_complex::Complex64;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::f64::consts::TAU;

/// Phase window of the chart, degrees: every phase is wrapped into it.
pub const NICHOLS_PHASE_DEG: (f64, f64) = (-360.0, 0.0);
/// Closed-loop magnitudes |L/(1+L)| of the M-circles drawn, dB.
pub const M_CIRCLES_DB: [f64; 4] = [0.5, 1.0, 3.0, 6.0];
/// Gain axis limits, dB: the curve is clipped to this band (the integrator's gain at low
/// frequency and the roll-off at high frequency leave it).
const GAIN_LIMITS_DB: (f64, f64) = (-60.0, 60.0);

const FIG_W: u32 = 1060;
const FIG_H: u32 = 680;
const PLOT_W: u32 = 740;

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

/// Frequency grid, Hz: the verifier's search ranges with clusters at the lightly damped
/// poles of L_x (as the Nyquist plot).
fn nichols_grid_hz(traces: &[Trace]) -> Vec<f64> {
    let mut roots = Vec::new();
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for t in traces {
        roots.extend(t.rs.loop_at_a_time_tf().1.roots());
        let (a, b) = verify::search_range_rad_s(t.rs);
        lo = lo.min(a / TAU);
        hi = hi.max(b / TAU);
    }
    grid_hz(lo.max(1e-4), hi.min(1e7), 2000, &roots)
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
/// `marks` numbered and listed beside the chart.
pub fn nichols_svg(traces: &[Trace], marks: &[Marks]) -> PlotResult<String> {
    let f = nichols_grid_hz(traces);
    let loops: Vec<(usize, &RateSensor)> = distinct_loops(traces)
        .into_iter()
        .map(|i| (i, traces[i].rs))
        .collect();
    let curves: Vec<Vec<(f64, f64)>> = loops.iter().map(|(_, r)| nichols_curve(r, &f)).collect();
    let g = gain_range_db(&curves);
    svg_of((FIG_W, FIG_H), |root| {
        let (plot, side) = root.split_horizontally(px(PLOT_W));
        let mut ch = ChartBuilder::on(&plot)
            .caption("Nichols chart, loop-at-a-time L_x(jw)", (FONT, px(18)))
            .margin(px(12))
            .x_label_area_size(px(48))
            .y_label_area_size(px(64))
            .build_cartesian_2d(
                NICHOLS_PHASE_DEG.0 / PHASE_TICK_DEG..NICHOLS_PHASE_DEG.1 / PHASE_TICK_DEG,
                g.0..g.1,
            )
            .map_err(perr)?;
        ch.configure_mesh()
            .x_desc("open-loop phase arg L_x, deg (ticks every 45 deg)")
            .y_desc("open-loop gain |L_x|, dB")
            .x_labels(phase_ticks_deg().len())
            .max_light_lines(1)
            .y_labels(((g.1 - g.0) / 10.0) as usize + 1)
            .x_label_formatter(&|v| format!("{:.0}", v * PHASE_TICK_DEG))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .label_style((FONT, px(14)))
            .axis_desc_style((FONT, px(15)))
            .light_line_style(solid(RGBColor(238, 238, 238), px(1)))
            .bold_line_style(solid(RGBColor(212, 212, 212), px(1)))
            .axis_style(solid(BLACK, px(1)))
            .set_all_tick_mark_size(px(5))
            .draw()
            .map_err(perr)?;
        reference_lines(&mut ch, g)?;
        m_circles(&mut ch, g)?;
        for (k, &(i, rs)) in loops.iter().enumerate() {
            let run = nichols_runs(&curves[k], g).into_iter().map(at).collect();
            labelled_sampled_curve(
                &mut ch,
                run,
                traces[i].role.color(),
                Dash::Solid,
                &format!("L_x, {}", traces[i].label),
            )?;
            frequency_ticks(&mut ch, rs, traces[i].role.color(), g, k % 2 == 1)?;
        }
        let red = RGBColor(200, 0, 0);
        ch.draw_series(std::iter::once(Cross::new(
            at((-180.0, 0.0)),
            px(7),
            solid(red, px(2)),
        )))
        .map_err(perr)?;
        let lines = mark_crossings(&mut ch, traces, marks)?;
        // the legend beside the chart, off the data
        let mut entries: Vec<Entry> = loops
            .iter()
            .map(|&(i, _)| {
                curve_entry(
                    format!("L_x, {}", traces[i].label),
                    traces[i].role.color(),
                    Dash::Solid,
                )
            })
            .collect();
        entries.push(("critical point (-180 deg, 0 dB)".into(), Sample::Cross(red)));
        legend_box(&side, (4, 40), &entries)?;
        side_panel(&side, 40 + legend_height(entries.len()) as i32 + 24, &lines)
    })
}

/// The -180° gridline (the phase crossovers lie on it) and the 0 dB line (the gain
/// crossovers), darker than the grid, each labelled.
fn reference_lines(ch: &mut NicholsChart, g: (f64, f64)) -> PlotResult<()> {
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
    ch.draw_series(std::iter::once(Text::new(
        "-180 deg".to_string(),
        at((-180.0, g.0)),
        (FONT, px(12))
            .into_font()
            .color(&c)
            .pos(plotters::style::text_anchor::Pos::new(
                plotters::style::text_anchor::HPos::Left,
                plotters::style::text_anchor::VPos::Bottom,
            )),
    )))
    .map_err(perr)?;
    Ok(())
}

/// The M-circles of [`M_CIRCLES_DB`], thin grey, each labelled at its top.
fn m_circles(ch: &mut NicholsChart, g: (f64, f64)) -> PlotResult<()> {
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
            ch.draw_series(std::iter::once(
                EmptyElement::at(at(top))
                    + Text::new(
                        format!("{} dB", fixed(m, if m < 1.0 { 1 } else { 0 })),
                        (px(3) as i32, -(px(16) as i32)),
                        (FONT, px(12)).into_font().color(&RGBColor(90, 90, 90)),
                    ),
            ))
            .map_err(perr)?;
        }
    }
    Ok(())
}

/// Dots with labels ("10 Hz") at the decade frequencies along the curve of `rs`: below
/// right of the dot, or (`left`, the second loop drawn, whose dots fall near the first's)
/// above left, so that two loops' labels of one decade do not cover each other.
fn frequency_ticks(
    ch: &mut NicholsChart,
    rs: &RateSensor,
    c: RGBColor,
    g: (f64, f64),
    left: bool,
) -> PlotResult<()> {
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let (offset, anchor) = if left {
        ((-pxi(6), -pxi(2)), Pos::new(HPos::Right, VPos::Bottom))
    } else {
        ((pxi(6), pxi(2)), Pos::new(HPos::Left, VPos::Top))
    };
    let (lo, hi) = verify::search_range_rad_s(rs);
    let (k0, k1) = (
        (lo / TAU).log10().ceil() as i32,
        (hi / TAU).log10().floor() as i32,
    );
    for k in k0..=k1 {
        let f = 10f64.powi(k);
        let p = nichols_point(rs.loop_at_a_time(Complex64::new(0.0, TAU * f)));
        if !(p.1 >= g.0 && p.1 <= g.1) {
            continue;
        }
        ch.draw_series(std::iter::once(
            EmptyElement::at(at(p))
                + Circle::new((0, 0), px(3), c.filled())
                + Text::new(
                    format!("{} Hz", super::axes::decade_label(f)),
                    offset,
                    (FONT, px(12)).into_font().color(&c).pos(anchor),
                ),
        ))
        .map_err(perr)?;
    }
    Ok(())
}

/// Mark the crossings of `marks`, numbered from 1 in the verifier's order (gain
/// crossovers, then phase crossovers, as the Nyquist plot); returns the list lines.
fn mark_crossings(
    ch: &mut NicholsChart,
    traces: &[Trace],
    marks: &[Marks],
) -> PlotResult<Vec<(RGBColor, String)>> {
    let mut lines = Vec::new();
    let mut n = 0;
    for &(ti, mg) in marks {
        let Some(t) = traces.get(ti) else { continue };
        let c = t.role.color();
        lines.push((c, format!("crossings, {}:", t.label)));
        let first_gc = mg
            .gain_crossings
            .iter()
            .map(|c| c.freq_hz)
            .fold(f64::INFINITY, f64::min);
        for gc in &mg.gain_crossings {
            n += 1;
            let p = nichols_point(t.rs.loop_at_a_time(Complex64::new(0.0, TAU * gc.freq_hz)));
            marker(ch, p, c, n, true)?;
            lines.push((
                c,
                format!(
                    "{n} {} {} Hz: PM {} deg",
                    crate::report::crossing::gain_crossing_name(&t.rs.gyro, gc.freq_hz, first_gc),
                    sig(gc.freq_hz, 4),
                    fixed(
                        crate::report::crossing::pm_unsigned_deg(gc.phase_margin_deg),
                        1
                    )
                ),
            ));
        }
        for pc in &mg.phase_crossings {
            n += 1;
            let p = nichols_point(t.rs.loop_at_a_time(Complex64::new(0.0, TAU * pc.freq_hz)));
            marker(ch, p, c, n, false)?;
            lines.push((
                c,
                format!(
                    "{n} phase crossover {} Hz: GM {} dB",
                    sig(pc.freq_hz, 4),
                    fixed(pc.gain_margin_db, 2)
                ),
            ));
        }
    }
    Ok(lines)
}

/// A numbered circle (gain crossover) or square (phase crossover) at Nichols point `p`.
fn marker(
    ch: &mut NicholsChart,
    p: (f64, f64),
    c: RGBColor,
    n: usize,
    gain: bool,
) -> PlotResult<()> {
    let r = px(6) as i32;
    let num = Text::new(
        format!("{n}"),
        (r + px(2) as i32, -(r + px(14) as i32)),
        (FONT, px(14)).into_font().color(&c),
    );
    if gain {
        ch.draw_series(std::iter::once(
            EmptyElement::at(at(p)) + Circle::new((0, 0), r as u32, solid(c, px(2))) + num,
        ))
        .map_err(perr)?;
    } else {
        ch.draw_series(std::iter::once(
            EmptyElement::at(at(p)) + Rectangle::new([(-r, -r), (r, r)], solid(c, px(2))) + num,
        ))
        .map_err(perr)?;
    }
    Ok(())
}

/// Side panel: the key to the marks and contours and the crossing list.
fn side_panel(
    side: &DrawingArea<SvgCanvas, Shift>,
    top: i32,
    lines: &[(RGBColor, String)],
) -> PlotResult<()> {
    let step = px(18) as i32;
    let mut y = px(top as u32) as i32;
    let text = |s: &str, y: i32, c: RGBColor| {
        side.draw(&Text::new(
            s.to_string(),
            (px(4) as i32, y),
            (FONT, px(13)).into_font().color(&c),
        ))
        .map_err(perr)
    };
    let grey = RGBColor(60, 60, 60);
    for s in [
        "circles: gain crossovers (|L_x| = 1, 0 dB)",
        "squares: phase crossovers (arg L_x = -180 deg)",
        "PM = |wrap(arg L_x + 180 deg)|",
        "GM = |20 log10 |L_x|| at a phase crossover",
        "dots: decade frequencies along the curve",
        "grey dashed: M-circles |L_x/(1 + L_x)| =",
        "  0.5, 1, 3, 6 dB (closed-loop magnitude)",
        "phase wrapped into [-360, 0) deg",
        "dark lines: -180 deg and 0 dB",
    ] {
        text(s, y, grey)?;
        y += step;
    }
    y += step / 2;
    for (c, s) in lines {
        text(s, y, *c)?;
        y += step;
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
