//! Nyquist plot of the loop-at-a-time loop L_x(jω) in a log-polar view, with the gain
//! and phase crossovers marked, numbered and listed beside the plot.

use super::axes::decade_label;
use super::grid::{db, LoopSweep};
use super::labels::{around, text_size, Placer};
use super::style::dashed_line;
use super::style::{
    figure_width, finite_runs, font, legend_box, legend_height, px, pxi, role_curve_pixels,
    role_entry, solid, std_mesh, svg_of, Chart, Dash, Entry, Sample, LEGEND_GAP, NOTE_FONT,
    TITLE_FONT, TWO_PANEL_H,
};
use super::svg_canvas::SvgCanvas;
use super::{distinct_loops, loop_label, perr, PlotResult, Role, Trace, WIDTH};
use crate::model::RateSensor;
use crate::verify::{self, GainCrossing, Margins, PhaseCrossing};
use num_complex::Complex64;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::f64::consts::TAU;

const NYQ_DB_PER_UNIT: f64 = 40.0;
const NYQ_RHO_MAX: f64 = 3.0;

// The plotting area is square so that circles stay circles, as high as a two-panel
// figure allows: no chart caption (the title is drawn on the figure), fixed margins and
// label areas.
const TITLE_H: u32 = 36;
const MARGIN: u32 = 12;
const XLAB: u32 = 56;
const YLAB: u32 = 70;
const INNER: u32 = TWO_PANEL_H - TITLE_H - 2 * MARGIN - XLAB;

type PlaneChart<'a, 'b> = Chart<'a, 'b, RangedCoordf64, RangedCoordf64>;

/// Radius of the log-polar view: rho = 1 + (20 log10 |L|)/40, i.e. |L| = 1 (0 dB) on the
/// unit circle, 40 dB per unit of radius, -40 dB at the origin, +80 dB at radius 3. The
/// phase is kept, so -1 stays at -1, gain crossovers lie on the unit circle and phase
/// crossovers on the negative real axis.
pub fn log_polar_radius(mag: f64) -> f64 {
    (1.0 + db(mag) / NYQ_DB_PER_UNIT).clamp(0.0, NYQ_RHO_MAX)
}

/// The point of `z` in the log-polar view.
fn log_polar(z: Complex64) -> (f64, f64) {
    let m = z.norm();
    if !m.is_finite() {
        return (f64::NAN, f64::NAN);
    }
    let rho = log_polar_radius(m);
    let a = z.arg();
    (rho * a.cos(), rho * a.sin())
}

/// The value of L on the real axis at log-polar abscissa x (tick labels).
fn log_polar_axis_label(x: f64) -> String {
    if x.abs() < 1e-9 {
        return "0".into();
    }
    let m = 10f64.powf((x.abs() - 1.0) * NYQ_DB_PER_UNIT / 20.0);
    let s = decade_label(m);
    if x < 0.0 {
        format!("-{s}")
    } else {
        s
    }
}

/// Marked crossings of one trace: (index of the trace, its loop-at-a-time margins).
pub type Marks<'a> = (usize, &'a Margins);

/// The Nyquist count of a loop L_x: N clockwise encirclements of -1 by L_x(jω), ω from
/// -∞ to ∞ (indented to the right of the open-loop poles on the imaginary axis), equals
/// Z - P, Z the closed-loop poles not in the open left half-plane (the verifier's poles,
/// so Z = 0 exactly when the verifier calls the loop stable) and P the open-loop poles
/// of L_x in the open right half-plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Encirclement {
    /// N = Z - P, clockwise.
    pub clockwise: i64,
    /// Z: closed-loop poles with Re p >= 0.
    pub closed_loop_unstable: usize,
    /// P: open-loop poles of L_x with Re p > 0.
    pub open_loop_unstable: usize,
}

/// Roots with Re p > 0 beyond rounding (relative to |p|): the poles on the imaginary
/// axis (the integrators at the origin, exact) are not counted in P.
fn right_half_plane(roots: &[Complex64]) -> usize {
    roots
        .iter()
        .filter(|r| r.re > 1e-9 * r.norm().max(1e-300))
        .count()
}

/// The Nyquist count of `rs`'s loop-at-a-time loop from its poles: Z from the verifier's
/// closed-loop poles, P from the denominator of L_x.
pub fn encirclement(rs: &RateSensor) -> Encirclement {
    encirclement_with(rs, &rs.loop_at_a_time_tf().1.roots())
}

/// [`encirclement`] with the roots of L_x's denominator given.
fn encirclement_with(rs: &RateSensor, lx_den_roots: &[Complex64]) -> Encirclement {
    let z = verify::closed_loop_poles(rs)
        .iter()
        .filter(|p| !(p.re < 0.0))
        .count();
    let p = right_half_plane(lx_den_roots);
    Encirclement {
        clockwise: z as i64 - p as i64,
        closed_loop_unstable: z,
        open_loop_unstable: p,
    }
}

/// The line the figure states for a loop's count.
fn encirclement_line(label: &str, e: Encirclement) -> String {
    format!(
        "{label}: N = {} - {} = {}, {}",
        e.closed_loop_unstable,
        e.open_loop_unstable,
        e.clockwise,
        if e.closed_loop_unstable == 0 {
            "stable".to_string()
        } else {
            format!("UNSTABLE ({} poles)", e.closed_loop_unstable)
        }
    )
}

/// Nyquist plot of the loop-at-a-time loop L_x(jω) of every trace (ω > 0 solid; the
/// mirror image ω < 0 thin), in the log-polar view of [`log_polar_radius`], with the
/// gain crossovers (circles, on the unit circle) and phase crossovers (squares, on the
/// negative real axis) of `marks` numbered and listed.
pub fn nyquist_svg(traces: &[Trace], marks: &[Marks]) -> PlotResult<String> {
    nyquist_svg_with(traces, marks, &LoopSweep::new(traces))
}

/// [`nyquist_svg`] on the sweep of L_x of `traces` ([`LoopSweep::new`] of the same
/// traces).
pub fn nyquist_svg_with(
    traces: &[Trace],
    marks: &[Marks],
    sweep: &LoopSweep,
) -> PlotResult<String> {
    let lim = NYQ_RHO_MAX + 0.15;
    let plot_w = 2 * MARGIN + YLAB + INNER;
    // the legend, at the top of the column beside the plot
    let loops = distinct_loops(traces);
    let mut entries: Vec<Entry> = loops
        .iter()
        .map(|&i| {
            let label = format!("L_x, {}", loop_label(traces, i));
            role_entry(label, traces[i].role, Dash::Solid)
        })
        .collect();
    entries.push((
        "-1 (critical point)".into(),
        Sample::Cross(Role::Requirement.color()),
    ));
    let width = figure_width(&entries);
    let n_lines: usize = marks
        .iter()
        .map(|(_, m)| 1 + m.gain_crossings.len() + m.phase_crossings.len())
        .sum();
    let list_top = MARGIN as i32 + legend_height(entries.len()) as i32 + 28;
    let side_h = list_top as u32 + SIDE_FIXED_H + 18 * n_lines as u32 + 18 * loops.len() as u32;
    let height = TWO_PANEL_H.max(side_h);
    svg_of((width, height), |root| {
        let (title, body) = root.split_vertically(px(TITLE_H));
        title
            .draw(&Text::new(
                "Nyquist, loop-at-a-time L_x(jw), log-polar view".to_string(),
                (px(plot_w / 2) as i32, pxi(12)),
                TextStyle::from(font(TITLE_FONT).into_font())
                    .pos(Pos::new(HPos::Center, VPos::Top)),
            ))
            .map_err(perr)?;
        let (plot, side) = body.split_horizontally(px(WIDTH));
        let (plot, _) = plot.split_vertically(px(INNER + 2 * MARGIN + XLAB));
        let mut ch = ChartBuilder::on(&plot)
            .margin(px(MARGIN))
            .margin_right(px(MARGIN + WIDTH - plot_w))
            .x_label_area_size(px(XLAB))
            .y_label_area_size(px(YLAB))
            .build_cartesian_2d(-lim..lim, -lim..lim)
            .map_err(perr)?;
        std_mesh(&mut ch.configure_mesh())
            .x_desc("Re L_x (1; log-polar: radius 1 + dB/40, ticks give L on the axis)")
            .y_desc("Im L_x (1; log-polar)")
            .x_labels(13)
            .y_labels(13)
            .x_label_formatter(&|v| log_polar_axis_label(*v))
            .y_label_formatter(&|v| log_polar_axis_label(*v))
            .disable_mesh()
            .draw()
            .map_err(perr)?;
        let (rx, ry) = ch.plotting_area().get_pixel_range();
        let mut placer = Placer::new((rx.start, ry.start, rx.end, ry.end));
        db_rings_and_axes(&mut ch, lim)?;
        loop_curves(&mut ch, traces, sweep, &mut placer)?;
        // critical point
        ch.draw_series(std::iter::once(Cross::new(
            (-1.0, 0.0),
            px(7),
            solid(Role::Requirement.color(), px(2)),
        )))
        .map_err(perr)?;
        placer.take_around(ch.backend_coord(&(-1.0, 0.0)), pxi(8));
        // every mark is kept free before any label is placed
        for &(ti, mg) in marks {
            let Some(t) = traces.get(ti) else { continue };
            let freqs = mg.gain_crossings.iter().map(|g| g.freq_hz);
            for f in freqs.chain(mg.phase_crossings.iter().map(|p| p.freq_hz)) {
                placer.take_around(ch.backend_coord(&at_hz(t.rs, f)), pxi(MARK_R + 1));
            }
        }
        ring_labels(&mut ch, &mut placer)?;
        let lines = mark_crossings(&mut ch, traces, marks, &mut placer)?;
        let counts: Vec<(RGBColor, String)> = loops
            .iter()
            .map(|&i| {
                let e = match sweep.of(traces, i) {
                    Some(l) => encirclement_with(traces[i].rs, &l.den_roots),
                    None => encirclement(traces[i].rs),
                };
                let line = encirclement_line(&loop_label(traces, i), e);
                (traces[i].role.color(), line)
            })
            .collect();
        legend_box(&side, (LEGEND_GAP as i32, MARGIN as i32), &entries)?;
        side_panel(&side, list_top, &counts, &lines)
    })
}

/// The dB rings: level and label.
const RINGS: [(f64, &str); 6] = [
    (-20.0, "-20 dB"),
    (0.0, "0 dB"),
    (20.0, "+20 dB"),
    (40.0, "+40 dB"),
    (60.0, "+60 dB"),
    (80.0, "+80 dB"),
];

/// Rings at -20 to +80 dB (0 dB, the unit circle, heavier) and the axes through the
/// origin.
fn db_rings_and_axes(ch: &mut PlaneChart, lim: f64) -> PlotResult<()> {
    let grey = RGBColor(170, 170, 170);
    for (dbv, _) in RINGS {
        let rho = 1.0 + dbv / NYQ_DB_PER_UNIT;
        let ring: Vec<(f64, f64)> = (0..=240)
            .map(|i| {
                let a = TAU * i as f64 / 240.0;
                (rho * a.cos(), rho * a.sin())
            })
            .collect();
        let w = if dbv == 0.0 { px(2) } else { px(1) };
        let c = if dbv == 0.0 {
            RGBColor(90, 90, 90)
        } else {
            grey
        };
        ch.draw_series(LineSeries::new(ring, solid(c, w)))
            .map_err(perr)?;
    }
    for seg in [vec![(-lim, 0.0), (lim, 0.0)], vec![(0.0, -lim), (0.0, lim)]] {
        ch.draw_series(LineSeries::new(seg, solid(grey, px(1))))
            .map_err(perr)?;
    }
    Ok(())
}

/// The label of each ring at the first angle (from 0.62 rad, 35°, in the upper right
/// quarter, then the others) where it covers no curve, mark or label ([`Placer`]).
fn ring_labels(ch: &mut PlaneChart, placer: &mut Placer) -> PlotResult<()> {
    const ANGLES_RAD: [f64; 12] = [
        0.62, 0.45, 0.8, 0.3, 1.0, 0.15, 1.2, -0.62, -0.3, -1.0, 2.52, -2.52,
    ];
    for (dbv, label) in RINGS {
        let rho = 1.0 + dbv / NYQ_DB_PER_UNIT;
        let at = |a: f64| (rho * a.cos(), rho * a.sin());
        let a0 = ch.backend_coord(&at(ANGLES_RAD[0]));
        let offsets: Vec<(i32, i32)> = ANGLES_RAD
            .iter()
            .map(|&a| {
                let p = ch.backend_coord(&at(a));
                (p.0 - a0.0, p.1 - a0.1)
            })
            .collect();
        let tl = placer.place(a0, text_size(label, px(LABEL_FONT)), &offsets);
        ch.draw_series(std::iter::once(
            EmptyElement::at(at(ANGLES_RAD[0]))
                + Text::new(
                    label.to_string(),
                    (tl.0 - a0.0, tl.1 - a0.1),
                    font(LABEL_FONT)
                        .into_font()
                        .color(&RGBColor(110, 110, 110))
                        .pos(Pos::new(HPos::Left, VPos::Top)),
                ),
        ))
        .map_err(perr)?;
    }
    Ok(())
}

/// L_x(jω) of every distinct loop on the grid of `sweep`: ω > 0 solid with the markers
/// of its role, ω < 0 thin dashed; the ω > 0 curves are kept clear of labels in
/// `placer`. Drawn last to first, so that the first loop (the design) lies on top.
fn loop_curves<'a, 'b: 'a>(
    ch: &mut PlaneChart<'a, 'b>,
    traces: &[Trace],
    sweep: &LoopSweep,
    placer: &mut Placer,
) -> PlotResult<()> {
    for l in sweep.loops.iter().rev() {
        let t = &traces[l.trace];
        let c = t.role.color();
        let pos: Vec<(f64, f64)> = l.lx.iter().map(|&v| log_polar(v)).collect();
        let neg: Vec<(f64, f64)> = pos.iter().map(|&(x, y)| (x, -y)).collect();
        for run in finite_runs(neg) {
            dashed_line(ch, run, px(4), px(4), solid(c.mix(0.45), px(1)))?;
        }
        let arrows = direction_arrows(&pos, ARROWS);
        for pix in role_curve_pixels(ch, pos, t.role, Dash::Solid)? {
            placer.take_line(&pix);
        }
        for (p, u) in arrows {
            arrowhead(ch, p, u, c)?;
        }
    }
    Ok(())
}

/// Arrowheads drawn along each ω > 0 curve, at equal arc lengths.
const ARROWS: usize = 5;

/// Where to draw `n` arrows along a curve (log-polar points, in order of increasing
/// frequency): at arc lengths k/(n + 1) of its drawn length (the parts on the outer ring
/// or at the origin, where the view clamps the radius, and the breaks not counted),
/// each with the unit direction of the curve there (towards higher frequency).
fn direction_arrows(pts: &[(f64, f64)], n: usize) -> Vec<((f64, f64), (f64, f64))> {
    let drawn = |p: &(f64, f64)| {
        let r = p.0.hypot(p.1);
        r.is_finite() && r > 1e-9 && r < NYQ_RHO_MAX - 1e-9
    };
    // segments (i, i + 1) with both ends drawn, and their lengths
    let segs: Vec<(usize, f64)> = (1..pts.len())
        .filter(|&i| drawn(&pts[i - 1]) && drawn(&pts[i]))
        .map(|i| {
            let (a, b) = (pts[i - 1], pts[i]);
            (i, (b.0 - a.0).hypot(b.1 - a.1))
        })
        .filter(|(_, l)| *l > 0.0)
        .collect();
    let total: f64 = segs.iter().map(|s| s.1).sum();
    if !(total > 0.0) {
        return Vec::new();
    }
    let mut out = Vec::with_capacity(n);
    let (mut k, mut acc) = (1, 0.0);
    for &(i, l) in &segs {
        while k <= n && acc + l >= total * k as f64 / (n + 1) as f64 {
            let f = (total * k as f64 / (n + 1) as f64 - acc) / l;
            let (a, b) = (pts[i - 1], pts[i]);
            let p = (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1));
            out.push((p, ((b.0 - a.0) / l, (b.1 - a.1) / l)));
            k += 1;
        }
        acc += l;
    }
    out
}

/// A filled arrowhead at `p` pointing along the unit vector `u` (the plot is square, so
/// the data direction is the drawn one).
fn arrowhead(ch: &mut PlaneChart, p: (f64, f64), u: (f64, f64), c: RGBColor) -> PlotResult<()> {
    let d = 0.075;
    let nrm = (-u.1, u.0);
    let tip = (p.0 + d * u.0, p.1 + d * u.1);
    let b1 = (
        p.0 - d * u.0 + 0.6 * d * nrm.0,
        p.1 - d * u.1 + 0.6 * d * nrm.1,
    );
    let b2 = (
        p.0 - d * u.0 - 0.6 * d * nrm.0,
        p.1 - d * u.1 - 0.6 * d * nrm.1,
    );
    ch.draw_series(std::iter::once(Polygon::new(vec![tip, b1, b2], c.filled())))
        .map_err(perr)?;
    Ok(())
}

/// Font of the labels on the plot, displayed px.
const LABEL_FONT: u32 = 12;

/// The log-polar point of L_x of `rs` at `f` Hz.
fn at_hz(rs: &RateSensor, f: f64) -> (f64, f64) {
    log_polar(rs.loop_at_a_time(Complex64::new(0.0, TAU * f)))
}

/// Half-size of a crossing mark, displayed px.
const MARK_R: i32 = 6;

/// Height of the side panel's fixed lines (the count's heading, the key and the note on
/// the view), displayed px.
const SIDE_FIXED_H: u32 = 2 * 19 + 26 + 6 * 18 + 28 + 10 + 6 * 17 + 18;

/// Mark the crossings of `marks` on the plot, numbered from 1 (each number placed clear
/// of the other labels, the marks and the curves, [`Placer`]); returns the lines of the crossing
/// list (color, text).
fn mark_crossings(
    ch: &mut PlaneChart,
    traces: &[Trace],
    marks: &[Marks],
    placer: &mut Placer,
) -> PlotResult<Vec<(RGBColor, String)>> {
    let mut lines: Vec<(RGBColor, String)> = Vec::new();
    let mut n = 0;
    for &(ti, mg) in marks {
        let Some(t) = traces.get(ti) else { continue };
        let c = t.role.color();
        lines.push((c, format!("crossings, {}:", loop_label(traces, ti))));
        let first = mg
            .gain_crossings
            .iter()
            .map(|c| c.freq_hz)
            .fold(f64::INFINITY, f64::min);
        for g in &mg.gain_crossings {
            n += 1;
            lines.push((c, mark_gain_crossing(ch, t.rs, c, n, g, first)?));
            number(ch, placer, at_hz(t.rs, g.freq_hz), n, c)?;
        }
        for pc in &mg.phase_crossings {
            n += 1;
            lines.push((c, mark_phase_crossing(ch, t.rs, c, n, pc)?));
            number(ch, placer, at_hz(t.rs, pc.freq_hz), n, c)?;
        }
    }
    Ok(lines)
}

/// A numbered circle at gain crossover `n` (|L_x| = 1); returns its list line.
fn mark_gain_crossing(
    ch: &mut PlaneChart,
    rs: &RateSensor,
    c: RGBColor,
    n: usize,
    g: &GainCrossing,
    first_hz: f64,
) -> PlotResult<String> {
    let p = log_polar(rs.loop_at_a_time(Complex64::new(0.0, TAU * g.freq_hz)));
    ch.draw_series(std::iter::once(Circle::new(
        p,
        px(MARK_R as u32),
        solid(c, px(2)),
    )))
    .map_err(perr)?;
    Ok(format!(
        "{n} {} {} Hz: PM {} deg",
        crate::report::crossing::gain_crossing_name(&rs.gyro, g.freq_hz, first_hz),
        crate::util::fmt::sig(g.freq_hz, 4),
        crate::util::fmt::fixed(
            crate::report::crossing::pm_unsigned_deg(g.phase_margin_deg),
            1
        )
    ))
}

/// A numbered square at phase crossover `n` (arg L_x = 180°); returns its list line.
fn mark_phase_crossing(
    ch: &mut PlaneChart,
    rs: &RateSensor,
    c: RGBColor,
    n: usize,
    pc: &PhaseCrossing,
) -> PlotResult<String> {
    let p = log_polar(rs.loop_at_a_time(Complex64::new(0.0, TAU * pc.freq_hz)));
    let r = pxi(MARK_R);
    // a closed path, not a Rectangle: the SVG backend writes no stroke width for rects
    ch.draw_series(std::iter::once(
        EmptyElement::at(p)
            + PathElement::new(
                vec![(-r, -r), (r, -r), (r, r), (-r, r), (-r, -r)],
                solid(c, px(2)),
            ),
    ))
    .map_err(perr)?;
    Ok(format!(
        "{n} phase crossover {} Hz: GM {} dB",
        crate::util::fmt::sig(pc.freq_hz, 4),
        crate::util::fmt::fixed(pc.gain_margin_db, 2)
    ))
}

/// The number `n` of the crossing at `p` (plot coordinates), at the first free place
/// around its mark (above right first).
fn number(
    ch: &mut PlaneChart,
    placer: &mut Placer,
    p: (f64, f64),
    n: usize,
    c: RGBColor,
) -> PlotResult<()> {
    let s = format!("{n}");
    let a = ch.backend_coord(&p);
    let wh = text_size(&s, px(14));
    let tl = placer.place(a, wh, &around(wh, pxi(MARK_R + 2), 2));
    ch.draw_series(std::iter::once(
        EmptyElement::at(p)
            + Text::new(
                s,
                (tl.0 - a.0, tl.1 - a.1),
                font(14)
                    .into_font()
                    .color(&c)
                    .pos(Pos::new(HPos::Left, VPos::Top)),
            ),
    ))
    .map_err(perr)?;
    Ok(())
}

/// Side panel below the legend, from `y` px down: the key to the marks, the crossing
/// list and the scale of the view.
fn side_panel(
    side: &DrawingArea<SvgCanvas, Shift>,
    mut y: i32,
    counts: &[(RGBColor, String)],
    lines: &[(RGBColor, String)],
) -> PlotResult<()> {
    let text = |s: &str, y: i32, c: RGBColor, size: u32| {
        side.draw(&Text::new(
            s.to_string(),
            (pxi(LEGEND_GAP as i32 + 4), pxi(y)),
            font(size).into_font().color(&c),
        ))
        .map_err(perr)
    };
    text("Encirclements of -1, N = Z - P (clockwise,", y, BLACK, 14)?;
    y += 19;
    text("w from -∞ to +∞):", y, BLACK, 14)?;
    y += 19;
    for (c, s) in counts {
        text(s, y, *c, 14)?;
        y += 19;
    }
    text(
        "(Z closed-loop unstable poles, P open-loop RHP poles)",
        y,
        RGBColor(60, 60, 60),
        12,
    )?;
    y += 26;
    text(
        "solid: w > 0, arrows towards higher w;",
        y,
        BLACK,
        NOTE_FONT,
    )?;
    y += 18;
    text("thin dashed: w < 0 (mirror image)", y, BLACK, NOTE_FONT)?;
    y += 18;
    text("circles: gain crossovers (|L_x| = 1)", y, BLACK, NOTE_FONT)?;
    y += 18;
    text(
        "squares: phase crossovers (arg L_x = 180 deg)",
        y,
        BLACK,
        NOTE_FONT,
    )?;
    y += 18;
    text("PM = |wrap(arg L_x + 180 deg)|", y, BLACK, NOTE_FONT)?;
    y += 18;
    text(
        "GM = |20 log10 |L_x|| at a phase crossover",
        y,
        BLACK,
        NOTE_FONT,
    )?;
    y += 28;
    for (c, s) in lines {
        text(s, y, *c, NOTE_FONT)?;
        y += 18;
    }
    y += 10;
    for s in [
        "log-polar view: the phase is true; the",
        "radius is 1 + (20 log10 |L_x|)/40, so 0 dB",
        "is the unit circle, -40 dB the origin and",
        "+80 dB the outer ring (larger |L_x|, at low",
        "frequency, is drawn on that ring). The",
        "nutation loops near 0 dB stay readable.",
    ] {
        text(s, y, RGBColor(60, 60, 60), NOTE_FONT)?;
        y += 17;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    use super::super::grid::grid_hz;
    use crate::model::catalog;

    /// The winding of L_x(jω) around -1 from the frequency response alone (the argument
    /// principle): clockwise turns of 1 + L_x over ω > 0 on a dense grid, doubled (ω < 0
    /// is the mirror image), and the indentation of the contour to the right of the
    /// poles at the origin (each turning 1 + L_x by -π/2 at each end: -mπ in all).
    fn winding_from_frequency_response(rs: &RateSensor) -> f64 {
        let f = grid_hz(1e-6, 1e7, 40000, &rs.loop_at_a_time_tf().1.roots());
        let mut turn = 0.0;
        let mut prev: Option<Complex64> = None;
        for &fh in &f {
            let v = 1.0 + rs.loop_at_a_time(Complex64::new(0.0, TAU * fh));
            if let Some(p) = prev {
                turn += (v / p).arg();
            }
            prev = Some(v);
        }
        let m = rs
            .loop_at_a_time_tf()
            .1
            .ascending()
            .iter()
            .take_while(|&&c| c == 0.0)
            .count();
        let total = 2.0 * turn - m as f64 * std::f64::consts::PI;
        -total / TAU
    }

    /// The stated count N = Z - P agrees with the winding of the frequency response and
    /// with the verifier's verdict: the MG-4 catalog loop is stable (N = 0, Z = 0); at 30
    /// times its gain it is unstable (Z > 0, the verifier says unstable) and N counts
    /// the encirclements.
    #[test]
    fn encirclement_count_agrees_with_the_verdict_and_the_curve() {
        let e = catalog::find("MG-4").unwrap();
        let stable = RateSensor::new(e.gyro.clone(), e.lp);
        let mut lp = e.lp;
        lp.k *= 30.0;
        let unstable = RateSensor::new(e.gyro, lp);
        for (rs, is_stable) in [(&stable, true), (&unstable, false)] {
            let n = encirclement(rs);
            let m = verify::verify(rs, None, &[]);
            assert_eq!(m.stable, is_stable);
            assert_eq!(n.closed_loop_unstable == 0, m.stable, "{n:?}");
            let w = winding_from_frequency_response(rs);
            assert!((w - n.clockwise as f64).abs() < 0.05, "{w} vs {n:?}");
        }
        let n = encirclement(&unstable);
        assert!(n.closed_loop_unstable > 0 && n.clockwise != 0, "{n:?}");
        assert_eq!(encirclement(&stable).clockwise, 0);
    }

    /// Arrows along a quarter circle traversed counter-clockwise point along it, at equal
    /// arc lengths.
    #[test]
    fn arrows_follow_the_curve() {
        let pts: Vec<(f64, f64)> = (0..=900)
            .map(|i| {
                let a = std::f64::consts::FRAC_PI_2 * i as f64 / 900.0;
                (a.cos(), a.sin())
            })
            .collect();
        let arr = direction_arrows(&pts, 3);
        assert_eq!(arr.len(), 3);
        for (k, (p, u)) in arr.iter().enumerate() {
            let a = std::f64::consts::FRAC_PI_2 * (k + 1) as f64 / 4.0;
            assert!((p.0 - a.cos()).abs() < 1e-3 && (p.1 - a.sin()).abs() < 1e-3);
            // tangent of a counter-clockwise circle: (-sin, cos)
            assert!(
                (u.0 + a.sin()).abs() < 1e-2 && (u.1 - a.cos()).abs() < 1e-2,
                "{u:?}"
            );
        }
    }

    #[test]
    fn log_polar_axis_labels() {
        assert_eq!(log_polar_axis_label(-1.0), "-1");
        assert_eq!(log_polar_axis_label(2.0), "100");
        assert_eq!(log_polar_axis_label(0.5), "0.1");
    }

    #[test]
    fn log_polar_keeps_unit_circle() {
        assert_eq!(log_polar_radius(1.0), 1.0);
        assert_eq!(log_polar_radius(100.0), 2.0);
        assert_eq!(log_polar_radius(1e-9), 0.0);
        assert_eq!(log_polar_radius(1e9), NYQ_RHO_MAX);
        let (x, y) = log_polar(Complex64::new(-1.0, 0.0));
        assert!((x + 1.0).abs() < 1e-12 && y.abs() < 1e-12);
    }
}
