//! Figures of the design reports as SVG, drawn with `plotters` (SVG backend): Bode
//! magnitude/phase of the main and cross channels, the loop-at-a-time Nyquist plot in a
//! log-polar view with every crossing marked, the cross-channel error to 100 Hz with the
//! requirement, and the main-channel step response.
//!
//! Everything is a pure function of the traces given: no clock, no randomness, fixed
//! frequency grids and fixed number formats, so the same design gives the same bytes.

use crate::model::{Compensator, RateSensor};
use crate::spec::Requirements;
use crate::util::poly::Poly;
use crate::verify::{self, Margins};
use num_complex::Complex64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::f64::consts::PI;

const TWO_PI: f64 = 2.0 * PI;

/// Figure width, px.
pub const WIDTH: u32 = 960;
/// Width of the Nyquist figure (square plot and the list of crossings beside it), px.
const NYQ_WIDTH: u32 = 1060;
const FONT: &str = "sans-serif";

/// One design to draw: a loop, with or without its decoupling compensator (the outputs
/// drawn are the compensated ones when `comp` is given).
#[derive(Debug, Clone)]
pub struct Trace<'a> {
    /// Legend text, e.g. "synthesized" or "catalog loop (Table 1)".
    pub label: String,
    pub rs: &'a RateSensor,
    pub comp: Option<&'a Compensator>,
}

/// Colors of the traces, in order (colour-blind-safe Okabe-Ito blue, vermillion, green,
/// purple).
const PALETTE: [RGBColor; 4] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
];

fn color(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

type PlotResult<T> = Result<T, String>;

fn perr<E: std::fmt::Debug>(e: E) -> String {
    format!("plot: {e:?}")
}

// ---------------------------------------------------------------------------------------
// Number formats of the tick labels (fixed, locale-free)
// ---------------------------------------------------------------------------------------

/// A decade tick 10^k as "0.01", "0.1", "1", "10", "100", "1000", "1e4"...
fn decade_label(v: f64) -> String {
    if !(v.is_finite() && v > 0.0) {
        return String::new();
    }
    let k = v.log10().round() as i32;
    let mant = v / 10f64.powi(k);
    if (mant - 1.0).abs() > 1e-6 {
        // a light key point between decades
        return tick_label(v);
    }
    match k {
        -3..=-1 => format!("{:.*}", (-k) as usize, 10f64.powi(k)),
        0..=3 => format!("{}", 10i64.pow(k as u32)),
        _ => format!("1e{k}"),
    }
}

/// A linear tick: up to 3 significant decimals, no trailing zeros, never "-0".
fn tick_label(v: f64) -> String {
    if !v.is_finite() {
        return String::new();
    }
    let a = v.abs();
    let s = if a == 0.0 || a >= 100.0 {
        format!("{v:.0}")
    } else if a >= 10.0 {
        format!("{v:.1}")
    } else if a >= 1.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.3}")
    };
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

// ---------------------------------------------------------------------------------------
// Frequency grids and responses
// ---------------------------------------------------------------------------------------

/// `n` log-spaced frequencies on [lo, hi] plus clusters at the lightly damped roots
/// (damping < 0.3) of `roots` (rad/s), so a narrow resonance is drawn with its peak.
/// Returns Hz, ascending, without duplicates.
fn grid_hz(lo: f64, hi: f64, n: usize, roots: &[Complex64]) -> Vec<f64> {
    let (l0, l1) = (lo.log10(), hi.log10());
    let mut v: Vec<f64> = (0..n)
        .map(|i| 10f64.powf(l0 + (l1 - l0) * i as f64 / (n - 1) as f64))
        .collect();
    for r in roots {
        let m = r.norm();
        if !(m.is_finite() && m > 0.0) {
            continue;
        }
        let zeta = (-r.re / m).clamp(1e-6, 1.0);
        if zeta >= 0.3 {
            continue;
        }
        let f0 = r.im.abs().max(1e-12) / TWO_PI;
        for k in -40i32..=40 {
            let f = f0 * (1.0 + zeta * k as f64 / 8.0);
            if f > lo && f < hi {
                v.push(f);
            }
        }
    }
    v.sort_by(f64::total_cmp);
    v.dedup_by(|a, b| (*a / *b - 1.0).abs() < 1e-9);
    v
}

fn closed_loop_roots(t: &Trace) -> Vec<Complex64> {
    let mut r = t.rs.characteristic_poly().roots();
    if let Some(c) = t.comp {
        r.extend(Poly::from_descending(&c.den).roots());
    }
    r
}

/// Phase in degrees, unwrapped along the sequence (no jump above 180°).
fn unwrap_deg(z: &[Complex64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(z.len());
    let mut prev: Option<f64> = None;
    let mut offset = 0.0;
    for c in z {
        let p = c.arg().to_degrees();
        if let Some(q) = prev {
            let mut d = p + offset - q;
            while d > 180.0 {
                offset -= 360.0;
                d -= 360.0;
            }
            while d < -180.0 {
                offset += 360.0;
                d += 360.0;
            }
        }
        let v = p + offset;
        out.push(v);
        prev = Some(v);
    }
    out
}

fn db(x: f64) -> f64 {
    20.0 * x.log10()
}

fn floor_to(x: f64, step: f64) -> f64 {
    (x / step).floor() * step
}

fn ceil_to(x: f64, step: f64) -> f64 {
    (x / step).ceil() * step
}

/// Frequency range of the Bode plot, Hz: 0.1 Hz to the decade above 5 times the highest
/// nutation frequency H/A of the traces (at least 1 kHz).
fn bode_range_hz(traces: &[Trace]) -> (f64, f64) {
    let nut = traces
        .iter()
        .map(|t| t.rs.gyro.nutation_rad_s() / TWO_PI)
        .fold(0.0, f64::max);
    let hi = 10f64.powf((5.0 * nut).max(1e3).log10().ceil()).min(1e6);
    // a hair beyond the decades, so that both end ticks are drawn
    (0.1 * (1.0 - 1e-9), hi * (1.0 + 1e-9))
}

// ---------------------------------------------------------------------------------------
// Drawing helpers
// ---------------------------------------------------------------------------------------

fn solid<C: Color>(c: C, w: u32) -> ShapeStyle {
    ShapeStyle {
        color: c.to_rgba(),
        filled: false,
        stroke_width: w,
    }
}

/// Split a polyline where a value is not finite (so a clipped curve is not joined across).
fn finite_runs(pts: Vec<(f64, f64)>) -> Vec<Vec<(f64, f64)>> {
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
enum Dash {
    Solid,
    Dashed,
}

type Chart<'a, 'b, X, Y> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<X, Y>>;

/// Draw one curve (split at non-finite points) with a legend entry.
fn curve<'a, 'b: 'a, X, Y>(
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

fn legend<'a, 'b: 'a, X, Y>(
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

fn svg_of(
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

// ---------------------------------------------------------------------------------------
// Bode
// ---------------------------------------------------------------------------------------

/// Bode plot (magnitude in dB above, phase in degrees below) of the main channel
/// (solid) and the cross channel (dashed) of every trace, 0.1 Hz to the decade above 5×
/// the nutation frequency.
pub fn bode_svg(traces: &[Trace]) -> PlotResult<String> {
    let (lo, hi) = bode_range_hz(traces);
    let mut roots = Vec::new();
    for t in traces {
        roots.extend(closed_loop_roots(t));
    }
    let f = grid_hz(lo, hi, 900, &roots);
    struct Resp {
        mag_main: Vec<f64>,
        mag_cross: Vec<f64>,
        ph_main: Vec<f64>,
        ph_cross: Vec<f64>,
    }
    let resp: Vec<Resp> = traces
        .iter()
        .map(|t| {
            let (m, c): (Vec<Complex64>, Vec<Complex64>) = f
                .iter()
                .map(|&fh| verify::outputs_at(t.rs, t.comp, TWO_PI * fh))
                .unzip();
            Resp {
                mag_main: m.iter().map(|z| db(z.norm())).collect(),
                mag_cross: c.iter().map(|z| db(z.norm())).collect(),
                ph_main: unwrap_deg(&m),
                ph_cross: unwrap_deg(&c),
            }
        })
        .collect();
    let all_mag = resp
        .iter()
        .flat_map(|r| r.mag_main.iter().chain(&r.mag_cross))
        .copied()
        .filter(|x| x.is_finite());
    let (mut ymin, mut ymax) = (f64::INFINITY, f64::NEG_INFINITY);
    for y in all_mag {
        ymin = ymin.min(y);
        ymax = ymax.max(y);
    }
    let ymin = floor_to(ymin.max(-140.0), 20.0).min(-20.0);
    let ymax = ceil_to(ymax, 10.0).max(10.0);
    let all_ph = resp
        .iter()
        .flat_map(|r| r.ph_main.iter().chain(&r.ph_cross))
        .copied()
        .filter(|x| x.is_finite());
    let (mut pmin, mut pmax) = (f64::INFINITY, f64::NEG_INFINITY);
    for y in all_ph {
        pmin = pmin.min(y);
        pmax = pmax.max(y);
    }
    let pmin = floor_to(pmin, 90.0);
    let pmax = ceil_to(pmax, 90.0).max(pmin + 90.0);
    let clip = |y: f64, a: f64| if y < a { f64::NAN } else { y };

    svg_of((WIDTH, 860), |root| {
        let (top, bottom) = root.split_vertically(460);
        let xfmt = |v: &f64| decade_label(*v);
        // magnitude
        let mut ch = ChartBuilder::on(&top)
            .caption(
                "Bode: magnitude of w_x,meas/w_x (main, solid) and w_y,meas/w_x (cross, dashed)",
                (FONT, 18),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d((lo..hi).log_scale(), ymin..ymax)
            .map_err(perr)?;
        ch.configure_mesh()
            .x_desc("frequency, Hz")
            .y_desc("magnitude, dB")
            .x_label_formatter(&xfmt)
            .y_label_formatter(&|v| tick_label(*v))
            .label_style((FONT, 14))
            .axis_desc_style((FONT, 16))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(perr)?;
        // drawn last to first, so the first trace (the design) lies on top
        for (i, (t, r)) in traces.iter().zip(&resp).enumerate().rev() {
            let c = color(i);
            let pts = |v: &[f64]| -> Vec<(f64, f64)> {
                f.iter().zip(v).map(|(&x, &y)| (x, clip(y, ymin))).collect()
            };
            curve(
                &mut ch,
                pts(&r.mag_main),
                c,
                Dash::Solid,
                &format!("main, {}", t.label),
            )?;
            curve(
                &mut ch,
                pts(&r.mag_cross),
                c,
                Dash::Dashed,
                &format!("cross, {}", t.label),
            )?;
        }
        // -3 dB line (bandwidth)
        ch.draw_series(DashedLineSeries::new(
            vec![(lo, -3.0), (hi, -3.0)],
            3,
            4,
            solid(RGBColor(120, 120, 120), 1),
        ))
        .map_err(perr)?
        .label("-3 dB (bandwidth)")
        .legend(|(x, y)| {
            PathElement::new(vec![(x, y), (x + 24, y)], solid(RGBColor(120, 120, 120), 1))
        });
        legend(&mut ch, SeriesLabelPosition::LowerLeft)?;
        // phase
        let mut ch = ChartBuilder::on(&bottom)
            .caption("Bode: phase (unwrapped)", (FONT, 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d((lo..hi).log_scale(), pmin..pmax)
            .map_err(perr)?;
        let nlab = (((pmax - pmin) / 90.0) as usize + 1).clamp(3, 13);
        ch.configure_mesh()
            .x_desc("frequency, Hz")
            .y_desc("phase, deg")
            .x_label_formatter(&xfmt)
            .y_labels(nlab)
            .y_label_formatter(&|v| tick_label(*v))
            .label_style((FONT, 14))
            .axis_desc_style((FONT, 16))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(perr)?;
        for (i, (t, r)) in traces.iter().zip(&resp).enumerate().rev() {
            let c = color(i);
            let pts =
                |v: &[f64]| -> Vec<(f64, f64)> { f.iter().zip(v).map(|(&x, &y)| (x, y)).collect() };
            curve(
                &mut ch,
                pts(&r.ph_main),
                c,
                Dash::Solid,
                &format!("main, {}", t.label),
            )?;
            curve(
                &mut ch,
                pts(&r.ph_cross),
                c,
                Dash::Dashed,
                &format!("cross, {}", t.label),
            )?;
        }
        legend(&mut ch, SeriesLabelPosition::LowerLeft)?;
        Ok(())
    })
}

// ---------------------------------------------------------------------------------------
// Nyquist (log-polar)
// ---------------------------------------------------------------------------------------

/// Radius of the log-polar view: rho = 1 + (20 log10 |L|)/40, i.e. |L| = 1 (0 dB) on the
/// unit circle, 40 dB per unit of radius, -40 dB at the origin, +80 dB at radius 3. The
/// phase is kept, so -1 stays at -1, gain crossovers lie on the unit circle and phase
/// crossovers on the negative real axis.
pub fn log_polar_radius(mag: f64) -> f64 {
    (1.0 + db(mag) / NYQ_DB_PER_UNIT).clamp(0.0, NYQ_RHO_MAX)
}

const NYQ_DB_PER_UNIT: f64 = 40.0;
const NYQ_RHO_MAX: f64 = 3.0;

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

/// Nyquist plot of the loop-at-a-time loop L_x(jω) of every trace (ω > 0 solid; the
/// mirror image ω < 0 thin), in the log-polar view of [`log_polar_radius`], with the
/// gain crossovers (circles, on the unit circle) and phase crossovers (squares, on the
/// negative real axis) of `marks` numbered and listed.
pub fn nyquist_svg(traces: &[Trace], marks: &[Marks]) -> PlotResult<String> {
    // frequency grid: wide, with clusters at the lightly damped poles of L_x
    let mut roots = Vec::new();
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for t in traces {
        roots.extend(t.rs.loop_at_a_time_tf().1.roots());
        let (a, b) = verify::search_range_rad_s(t.rs);
        lo = lo.min(a / TWO_PI);
        hi = hi.max(b / TWO_PI);
    }
    let f = grid_hz(lo.max(1e-4), hi.min(1e7), 2000, &roots);
    let lim = NYQ_RHO_MAX + 0.15;
    // The plotting area is square (644 × 644 px) so that circles stay circles: no chart
    // caption (the title is drawn on the figure), fixed margins and label areas.
    const TITLE_H: u32 = 36;
    const MARGIN: u32 = 12;
    const XLAB: u32 = 56;
    const YLAB: u32 = 70;
    const INNER: u32 = 644;
    let height = TITLE_H + 2 * MARGIN + XLAB + INNER;
    let plot_w = 2 * MARGIN + YLAB + INNER;
    svg_of((NYQ_WIDTH, height), |root| {
        let (title, body) = root.split_vertically(TITLE_H);
        title
            .draw(&Text::new(
                "Nyquist, loop-at-a-time L_x(jw), log-polar view".to_string(),
                ((plot_w / 2) as i32, 12),
                TextStyle::from((FONT, 18).into_font()).pos(Pos::new(HPos::Center, VPos::Top)),
            ))
            .map_err(perr)?;
        let (plot, side) = body.split_horizontally(plot_w);
        let mut ch = ChartBuilder::on(&plot)
            .margin(MARGIN)
            .x_label_area_size(XLAB)
            .y_label_area_size(YLAB)
            .build_cartesian_2d(-lim..lim, -lim..lim)
            .map_err(perr)?;
        ch.configure_mesh()
            .x_desc("Re L_x (1; log-polar: radius 1 + dB/40, ticks give L on the axis)")
            .y_desc("Im L_x (1; log-polar)")
            .x_labels(13)
            .y_labels(13)
            .x_label_formatter(&|v| log_polar_axis_label(*v))
            .y_label_formatter(&|v| log_polar_axis_label(*v))
            .label_style((FONT, 13))
            .axis_desc_style((FONT, 15))
            .disable_mesh()
            .draw()
            .map_err(perr)?;
        // dB rings
        let grey = RGBColor(170, 170, 170);
        for (dbv, label) in [
            (-20.0, "-20 dB"),
            (0.0, "0 dB"),
            (20.0, "+20 dB"),
            (40.0, "+40 dB"),
            (60.0, "+60 dB"),
            (80.0, "+80 dB"),
        ] {
            let rho = 1.0 + dbv / NYQ_DB_PER_UNIT;
            let ring: Vec<(f64, f64)> = (0..=240)
                .map(|i| {
                    let a = TWO_PI * i as f64 / 240.0;
                    (rho * a.cos(), rho * a.sin())
                })
                .collect();
            let w = if dbv == 0.0 { 2 } else { 1 };
            let c = if dbv == 0.0 {
                RGBColor(90, 90, 90)
            } else {
                grey
            };
            ch.draw_series(LineSeries::new(ring, solid(c, w)))
                .map_err(perr)?;
            let a = 0.62f64; // label angle, rad (upper right quadrant)
            ch.draw_series(std::iter::once(Text::new(
                label.to_string(),
                (rho * a.cos(), rho * a.sin()),
                (FONT, 12).into_font().color(&RGBColor(110, 110, 110)),
            )))
            .map_err(perr)?;
        }
        // axes through the origin
        for seg in [vec![(-lim, 0.0), (lim, 0.0)], vec![(0.0, -lim), (0.0, lim)]] {
            ch.draw_series(LineSeries::new(seg, solid(grey, 1)))
                .map_err(perr)?;
        }
        // curves
        let mut seen: Vec<&RateSensor> = Vec::new();
        for (i, t) in traces.iter().enumerate() {
            if seen.contains(&t.rs) {
                continue;
            }
            seen.push(t.rs);
            let c = color(i);
            let z: Vec<Complex64> = f
                .iter()
                .map(|&fh| t.rs.loop_at_a_time(Complex64::new(0.0, TWO_PI * fh)))
                .collect();
            let pos: Vec<(f64, f64)> = z.iter().map(|&v| log_polar(v)).collect();
            let neg: Vec<(f64, f64)> = pos.iter().map(|&(x, y)| (x, -y)).collect();
            for run in finite_runs(neg) {
                ch.draw_series(DashedLineSeries::new(run, 4, 4, solid(c.mix(0.45), 1)))
                    .map_err(perr)?;
            }
            curve(
                &mut ch,
                pos,
                c,
                Dash::Solid,
                &format!("L_x, {} (w > 0; w < 0 thin dashed)", t.label),
            )?;
        }
        // critical point
        ch.draw_series(std::iter::once(Cross::new(
            (-1.0, 0.0),
            7,
            solid(RGBColor(200, 0, 0), 2),
        )))
        .map_err(perr)?
        .label("-1 (critical point)")
        .legend(|(x, y)| Cross::new((x + 12, y), 5, solid(RGBColor(200, 0, 0), 2)));
        // crossings
        let mut lines: Vec<(RGBColor, String)> = Vec::new();
        let mut n = 0;
        for &(ti, mg) in marks {
            let Some(t) = traces.get(ti) else { continue };
            let c = color(ti);
            lines.push((c, format!("crossings, {}:", t.label)));
            for g in &mg.gain_crossings {
                n += 1;
                let p = log_polar(t.rs.loop_at_a_time(Complex64::new(0.0, TWO_PI * g.freq_hz)));
                ch.draw_series(std::iter::once(Circle::new(p, 6, solid(c, 2))))
                    .map_err(perr)?;
                ch.draw_series(std::iter::once(Text::new(
                    format!("{n}"),
                    (p.0 + 0.07, p.1 + 0.07),
                    (FONT, 14).into_font().color(&c),
                )))
                .map_err(perr)?;
                lines.push((
                    c,
                    format!(
                        "{n} gain crossover {} Hz: PM {} deg",
                        crate::util::fmt::sig(g.freq_hz, 4),
                        crate::util::fmt::fixed(g.phase_margin_deg, 1)
                    ),
                ));
            }
            for pc in &mg.phase_crossings {
                n += 1;
                let p = log_polar(t.rs.loop_at_a_time(Complex64::new(0.0, TWO_PI * pc.freq_hz)));
                let d = 0.05;
                ch.draw_series(std::iter::once(Rectangle::new(
                    [(p.0 - d, p.1 - d), (p.0 + d, p.1 + d)],
                    solid(c, 2),
                )))
                .map_err(perr)?;
                ch.draw_series(std::iter::once(Text::new(
                    format!("{n}"),
                    (p.0 + 0.07, p.1 - 0.09),
                    (FONT, 14).into_font().color(&c),
                )))
                .map_err(perr)?;
                lines.push((
                    c,
                    format!(
                        "{n} phase crossover {} Hz: GM {} dB",
                        crate::util::fmt::sig(pc.freq_hz, 4),
                        crate::util::fmt::fixed(pc.gain_margin_db, 2)
                    ),
                ));
            }
        }
        legend(&mut ch, SeriesLabelPosition::LowerLeft)?;
        // side panel: the crossing list and the scale
        let mut y = 60;
        let text = |s: &str, y: i32, c: RGBColor, size: u32| {
            side.draw(&Text::new(
                s.to_string(),
                (4, y),
                (FONT, size).into_font().color(&c),
            ))
            .map_err(perr)
        };
        text("circles: gain crossovers (|L_x| = 1)", y, BLACK, 13)?;
        y += 18;
        text(
            "squares: phase crossovers (arg L_x = 180 deg)",
            y,
            BLACK,
            13,
        )?;
        y += 18;
        text("PM = |wrap(arg L_x + 180 deg)|", y, BLACK, 13)?;
        y += 18;
        text("GM = |20 log10 |L_x|| at a phase crossover", y, BLACK, 13)?;
        y += 28;
        for (c, s) in &lines {
            text(s, y, *c, 13)?;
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
            text(s, y, RGBColor(60, 60, 60), 13)?;
            y += 17;
        }
        Ok(())
    })
}

// ---------------------------------------------------------------------------------------
// Cross error vs frequency
// ---------------------------------------------------------------------------------------

/// Highest frequency of the cross-error figure, Hz.
pub const CROSS_FIG_MAX_HZ: f64 = 100.0;

/// Cross-channel error |w_y,meas/w_x| in percent vs frequency, 0.5 to 100 Hz (linear
/// frequency, logarithmic percent), with the requirement (limit at its frequency or over
/// its band) marked.
pub fn cross_error_svg(traces: &[Trace], req: Option<&Requirements>) -> PlotResult<String> {
    let f: Vec<f64> = (0..=398)
        .map(|i| 0.5 + (CROSS_FIG_MAX_HZ - 0.5) * i as f64 / 398.0)
        .collect();
    let curves: Vec<Vec<f64>> = traces
        .iter()
        .map(|t| {
            f.iter()
                .map(|&fh| 100.0 * verify::outputs_at(t.rs, t.comp, TWO_PI * fh).1.norm())
                .collect()
        })
        .collect();
    let mut vals: Vec<f64> = curves.iter().flatten().copied().collect();
    let limit = req.and_then(|r| r.cross_error_pct);
    if let Some(l) = limit {
        vals.push(l);
    }
    let vals: Vec<f64> = vals
        .into_iter()
        .filter(|v| v.is_finite() && *v > 0.0)
        .collect();
    let vmin = vals.iter().copied().fold(f64::INFINITY, f64::min);
    let vmax = vals.iter().copied().fold(0.0, f64::max);
    let (ylo, yhi) = if vmin.is_finite() && vmax > 0.0 {
        (
            10f64.powf(vmin.log10().floor()).max(1e-6) * (1.0 - 1e-9),
            10f64
                .powf(vmax.log10().ceil())
                .max(10f64.powf(vmin.log10().floor() + 1.0))
                * (1.0 + 1e-9),
        )
    } else {
        (0.01, 100.0)
    };
    svg_of((WIDTH, 560), |root| {
        let mut ch = ChartBuilder::on(root)
            .caption(
                "Cross-channel error |w_y,meas / w_x| vs frequency of the case oscillation",
                (FONT, 18),
            )
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..CROSS_FIG_MAX_HZ, (ylo..yhi).log_scale())
            .map_err(perr)?;
        ch.configure_mesh()
            .x_desc("frequency, Hz")
            .y_desc("cross-channel error, % of the input rate")
            .x_labels(11)
            .x_label_formatter(&|v| tick_label(*v))
            .y_label_formatter(&|v| decade_label(*v))
            .label_style((FONT, 14))
            .axis_desc_style((FONT, 16))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(perr)?;
        for (i, (t, v)) in traces.iter().zip(&curves).enumerate() {
            let pts: Vec<(f64, f64)> = f
                .iter()
                .zip(v)
                .map(|(&x, &y)| (x, if y > 0.0 { y } else { f64::NAN }))
                .collect();
            let dash = if i > 0 && traces[i - 1].rs == t.rs && t.comp.is_none() {
                Dash::Dashed
            } else {
                Dash::Solid
            };
            curve(&mut ch, pts, color(i), dash, &t.label)?;
        }
        if let (Some(r), Some(l)) = (req, limit) {
            let red = RGBColor(200, 0, 0);
            match r.cross_error_band_hz {
                Some([a, b]) => {
                    let b = b.min(CROSS_FIG_MAX_HZ);
                    ch.draw_series(LineSeries::new(
                        vec![(a.max(0.0), l), (b, l)],
                        solid(red, 3),
                    ))
                    .map_err(perr)?
                    .label(format!(
                        "requirement: <= {} % over {}-{} Hz",
                        crate::util::fmt::short(l),
                        crate::util::fmt::short(a),
                        crate::util::fmt::short(b)
                    ))
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 24, y)], solid(red, 3))
                    });
                    for x in [a.max(0.0), b] {
                        ch.draw_series(LineSeries::new(
                            vec![(x, ylo), (x, l)],
                            solid(red.mix(0.5), 1),
                        ))
                        .map_err(perr)?;
                    }
                }
                None => {
                    let at = r.cross_error_at_hz;
                    ch.draw_series(DashedLineSeries::new(
                        vec![(0.0, l), (CROSS_FIG_MAX_HZ, l)],
                        6,
                        4,
                        solid(red, 1),
                    ))
                    .map_err(perr)?;
                    ch.draw_series(std::iter::once(TriangleMarker::new(
                        (at, l),
                        8,
                        solid(red, 2).filled(),
                    )))
                    .map_err(perr)?
                    .label(format!(
                        "requirement: <= {} % at {} Hz",
                        crate::util::fmt::short(l),
                        crate::util::fmt::hz_key(at)
                    ))
                    .legend(move |(x, y)| {
                        TriangleMarker::new((x + 12, y), 6, solid(red, 2).filled())
                    });
                    ch.draw_series(LineSeries::new(
                        vec![(at, ylo), (at, yhi)],
                        solid(red.mix(0.4), 1),
                    ))
                    .map_err(perr)?;
                }
            }
        }
        legend(&mut ch, SeriesLabelPosition::LowerRight)?;
        Ok(())
    })
}

// ---------------------------------------------------------------------------------------
// Step response
// ---------------------------------------------------------------------------------------

/// Horizon of the step figure, s: 3 times the longest 2 % settling time of the given
/// ones (10 ms at least), or None (the simulator's default, 10 time constants of the
/// slowest pole) when one has not settled.
pub fn step_horizon_s(settling: &[Option<f64>]) -> Option<f64> {
    let mut h: f64 = 0.0;
    for s in settling {
        match s {
            Some(t) if t.is_finite() && *t > 0.0 => h = h.max(3.0 * t),
            _ => return None,
        }
    }
    Some(h.max(0.01))
}

/// Main-channel unit step response of every trace (w_x steps from 0 to 1) by the
/// verifier's exact-discretization simulation, with the ±2 % band around 1.
pub fn step_svg(traces: &[Trace], horizon_s: Option<f64>) -> PlotResult<String> {
    let sims: Vec<(Vec<f64>, Vec<f64>)> = traces
        .iter()
        .map(|t| verify::simulate_step_samples(t.rs, t.comp, horizon_s))
        .collect();
    let t_end = sims
        .iter()
        .filter_map(|(t, _)| t.last().copied())
        .fold(0.0, f64::max)
        .max(1e-6);
    // time unit: ms below 2 s
    let (scale, unit) = if t_end < 2.0 { (1e3, "ms") } else { (1.0, "s") };
    let mut ymax: f64 = 1.1;
    let mut ymin: f64 = 0.0;
    for (_, y) in &sims {
        for &v in y {
            if v.is_finite() {
                ymax = ymax.max(v);
                ymin = ymin.min(v);
            }
        }
    }
    let ymax = ceil_to(ymax.min(10.0) + 0.05, 0.1);
    let ymin = floor_to(ymin.max(-10.0), 0.1);
    svg_of((WIDTH, 520), |root| {
        let mut ch = ChartBuilder::on(root)
            .caption(
                "Main-channel step response: w_x,meas for a unit step of w_x",
                (FONT, 18),
            )
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..t_end * scale, ymin..ymax)
            .map_err(perr)?;
        ch.configure_mesh()
            .x_desc(format!("time, {unit}"))
            .y_desc("w_x,meas / step height of w_x, (°/s)/(°/s)")
            .x_label_formatter(&|v| tick_label(*v))
            .y_label_formatter(&|v| tick_label(*v))
            .label_style((FONT, 14))
            .axis_desc_style((FONT, 16))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(perr)?;
        let grey = RGBColor(130, 130, 130);
        for (k, lvl) in [0.98, 1.02].into_iter().enumerate() {
            let s = ch
                .draw_series(DashedLineSeries::new(
                    vec![(0.0, lvl), (t_end * scale, lvl)],
                    4,
                    4,
                    solid(grey, 1),
                ))
                .map_err(perr)?;
            if k == 0 {
                s.label("±2 % settling band").legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], solid(grey, 1))
                });
            }
        }
        for (i, (t, (ts, ys))) in traces.iter().zip(&sims).enumerate() {
            // at most ~1500 points per curve
            let stride = (ts.len() / 1500).max(1);
            let pts: Vec<(f64, f64)> = ts
                .iter()
                .zip(ys)
                .step_by(stride)
                .map(|(&a, &b)| (a * scale, b.clamp(ymin, ymax)))
                .collect();
            let dash = if i > 0 && traces[i - 1].rs == t.rs && t.comp.is_none() {
                Dash::Dashed
            } else {
                Dash::Solid
            };
            curve(&mut ch, pts, color(i), dash, &t.label)?;
        }
        legend(&mut ch, SeriesLabelPosition::LowerRight)?;
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels() {
        assert_eq!(decade_label(0.1), "0.1");
        assert_eq!(decade_label(1.0000000001), "1");
        assert_eq!(decade_label(1000.0), "1000");
        assert_eq!(decade_label(1e5), "1e5");
        assert_eq!(tick_label(-0.0001), "0");
        assert_eq!(tick_label(12.5), "12.5");
        assert_eq!(tick_label(20.0), "20");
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

    #[test]
    fn unwrap_is_continuous() {
        let z: Vec<Complex64> = (0..100)
            .map(|i| Complex64::from_polar(1.0, -0.1 * i as f64))
            .collect();
        let p = unwrap_deg(&z);
        assert!((p[99] - (-9.9f64).to_degrees()).abs() < 1e-9);
    }
}
