//! Step response to a unit step of w_x in three panels: the main channel's transient
//! with the ±2 % settling band, its overshoot and its settling times (the verifier's,
//! at ±2 % and ±0.1 %) marked; the whole horizon to the slowest closed-loop mode (output
//! zoomed around 1, with the ±0.1 % band); and the cross channel w_y,meas for the same
//! step (compensated outputs beside the loop alone where a compensator acts).

use super::axes::{ceil_to, floor_to, tick_label};
use super::style::{
    dash_of, dashed_line, figure_width, font, legend_box, px, role_curve, role_entry, solid,
    std_mesh, svg_of, Chart, Dash, Entry, Sample, LEGEND_GAP,
};
use super::svg_canvas::SvgCanvas;
use super::{perr, PlotResult, Role, Trace, WIDTH};
use crate::util::fmt::{short, sig};
use crate::verify::{self, StepMetrics};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use rayon::prelude::*;

/// Horizon of the transient (top) panel, s: 3 times the longest 2 % settling time, 10 ms
/// at least. None when a trace has not settled.
pub fn transient_horizon_s(settling: &[Option<f64>]) -> Option<f64> {
    let mut h: f64 = 0.0;
    for s in settling {
        match s {
            Some(t) if t.is_finite() && *t > 0.0 => h = h.max(3.0 * t),
            _ => return None,
        }
    }
    Some(h.max(0.01))
}

/// Horizon of the step figure (its whole-horizon, bottom panel), s: long enough for
/// both the settling and the slowest closed-loop mode, i.e. the larger of the transient
/// horizon (3 times the longest 2 % settling time) and 5 time constants 5/σ of the
/// slowest pole (σ = -max Re p, from the verifier's poles; 5 time constants leave
/// e^-5 < 1 % of that mode, so its creep to the final value is seen, as a
/// settling-based horizon alone hides it when its residue is small), capped at 200
/// times the transient horizon (a nearly undamped mode would otherwise stretch it
/// without bound), 10 ms at least. None (the simulator's default, 10 time constants of
/// the slowest pole) when a trace has not settled.
pub fn step_horizon_s(settling: &[Option<f64>], decay_per_s: &[f64]) -> Option<f64> {
    let h = transient_horizon_s(settling)?;
    let slow = slowest_time_constant_s(decay_per_s).map_or(0.0, |tau| 5.0 * tau);
    Some(h.max(slow.min(200.0 * h)))
}

/// 1/σ of the slowest mode, s (the largest of the finite positive decay rates' inverses).
fn slowest_time_constant_s(decay_per_s: &[f64]) -> Option<f64> {
    decay_per_s
        .iter()
        .filter(|d| d.is_finite() && **d > 0.0)
        .map(|d| 1.0 / d)
        .reduce(f64::max)
}

/// Output axis: [0, 1.1] widened to the finite samples (within ±10), in steps of 0.1.
fn output_range(sims: &[(Vec<f64>, Vec<f64>)]) -> (f64, f64) {
    let mut ymax: f64 = 1.1;
    let mut ymin: f64 = 0.0;
    for (_, y) in sims {
        for &v in y {
            if v.is_finite() {
                ymax = ymax.max(v);
                ymin = ymin.min(v);
            }
        }
    }
    let ymax = ceil_to(ymax.min(10.0) + 0.05, 0.1);
    let ymin = floor_to(ymin.max(-10.0), 0.1);
    (ymin, ymax)
}

/// Half-width of the bottom panel's output axis around 1, as a fraction: the largest
/// |y - 1| after `t_from` s, rounded up to a whole percent plus one, 3 % at least (the
/// ±2 % band stays inside). None (no zoom) when that exceeds 10 % (not settled).
fn creep_zoom(sims: &[(Vec<f64>, Vec<f64>)], t_from: f64) -> Option<f64> {
    let dev = sims
        .iter()
        .flat_map(|(t, y)| t.iter().zip(y).filter(|(a, _)| **a >= t_from))
        .map(|(_, v)| (v - 1.0).abs())
        .fold(0.0, f64::max);
    let pct = ((dev * 100.0).ceil() + 1.0).max(3.0);
    (dev.is_finite() && pct <= 10.0).then_some(pct / 100.0)
}

/// The samples of `sims` up to `t_end` s.
fn up_to(sims: &[(Vec<f64>, Vec<f64>)], t_end: f64) -> Vec<(Vec<f64>, Vec<f64>)> {
    sims.iter()
        .map(|(t, y)| {
            let n = t.partition_point(|&a| a <= t_end * (1.0 + 1e-12));
            (t[..n].to_vec(), y[..n].to_vec())
        })
        .collect()
}

/// Samples a panel of `span_s` s draws: more than one per displayed pixel of its width
/// (1500, the panel is ~870 px wide), more when a closed-loop mode that lasts at least 1 %
/// of the span (time constant 1/σ, so that its oscillation is seen) needs 8 samples a
/// period (its frequency |p|/2π), at most 3000 (a faster oscillation has less than three
/// pixels a period: not resolved on screen whatever the sampling).
fn panel_steps(poles: &[verify::Pole], span_s: f64) -> usize {
    let f_hz = poles
        .iter()
        .filter(|p| -p.re > 0.0 && 1.0 / -p.re >= 0.01 * span_s)
        .map(|p| p.freq_hz)
        .fold(0.0, f64::max);
    ((8.0 * f_hz * span_s).ceil() as usize).clamp(1500, 3000)
}

/// The step responses (each of `outputs`, in one simulation) of a panel over [0,
/// `span_s`] s, one per trace, each on the grid of [`panel_steps`]
/// ([`verify::simulate_step_uniform`]: the exact discretization, exact at any step), in
/// parallel.
/// `poles` holds each trace's closed-loop poles ([`verify::closed_loop_poles`]).
fn panel_sims(
    traces: &[Trace],
    poles: &[Vec<verify::Pole>],
    span_s: f64,
    outputs: &[verify::StepOutput],
) -> Vec<(Vec<f64>, Vec<Vec<f64>>)> {
    traces
        .par_iter()
        .zip(poles)
        .map(|(t, p)| {
            let n = panel_steps(p, span_s);
            verify::simulate_step_uniform(t.rs, t.comp, outputs, span_s, n)
        })
        .collect()
}

/// Each output of `sims` ([`panel_sims`], every simulation with the same outputs), in
/// their order: the samples moved, the times copied only for the outputs before the last.
fn outputs_of(sims: Vec<(Vec<f64>, Vec<Vec<f64>>)>) -> Vec<Sims> {
    let n = sims.first().map_or(0, |(_, ys)| ys.len());
    let mut out: Vec<Sims> = (0..n).map(|_| Vec::with_capacity(sims.len())).collect();
    for (t, ys) in sims {
        let last = ys.len().saturating_sub(1);
        let mut t = Some(t);
        for (i, y) in ys.into_iter().enumerate() {
            let ti = if i == last { t.take() } else { t.clone() };
            out[i].push((ti.unwrap_or_default(), y));
        }
    }
    out
}

/// Output axis of the cross panel: symmetric about 0, the finite samples' largest |y|
/// rounded up (1-2-5 steps), at least 0.001, at most 10.
fn cross_range(sims: &[(Vec<f64>, Vec<f64>)]) -> (f64, f64) {
    let m = sims
        .iter()
        .flat_map(|(_, y)| y.iter().copied())
        .filter(|v| v.is_finite())
        .fold(0.0f64, |a, v| a.max(v.abs()))
        .clamp(1e-3, 10.0);
    let e = 10f64.powf(m.log10().floor());
    let top = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|k| k * e)
        .find(|v| *v >= m * 1.05)
        .unwrap_or(10.0 * e);
    (-top, top)
}

/// The value of a sampled curve at `t` s (linear interpolation; None outside).
fn value_at(ts: &[f64], ys: &[f64], t: f64) -> Option<f64> {
    let i = ts.partition_point(|&a| a < t);
    if i == 0 || i >= ts.len() {
        return (i == 0 && ts.first() == Some(&t)).then(|| ys[0]);
    }
    let (t0, t1) = (ts[i - 1], ts[i]);
    let f = if t1 > t0 { (t - t0) / (t1 - t0) } else { 0.0 };
    Some(ys[i - 1] + f * (ys[i] - ys[i - 1]))
}

/// A time in the unit of a panel: ms below 2 s.
fn time_words(t: f64) -> String {
    if t < 2.0 {
        format!("{} ms", sig(1e3 * t, 3))
    } else {
        format!("{} s", sig(t, 3))
    }
}

/// The key line of a trace's step markers: the verifier's overshoot and settling times.
fn marker_line(label: &str, m: &StepMetrics) -> String {
    let t = |v: Option<f64>| v.map_or("never".to_string(), time_words);
    let os = if m.overshoot_pct.is_finite() {
        format!("{} %", sig(m.overshoot_pct, 3))
    } else {
        "unbounded".into()
    };
    format!(
        "{label}: overshoot {os}, ±2 % at {}, ±0.1 % at {}",
        t(m.settling_time_s),
        t(m.settling_time_0p1_pct_s)
    )
}

/// Every `len / 1500`-th sample of each of `sims` (at most ~3000 points a curve), for
/// the simulator's own fine grid.
fn thinned(sims: Vec<(Vec<f64>, Vec<f64>)>) -> Vec<(Vec<f64>, Vec<f64>)> {
    sims.into_iter()
        .map(|(t, y)| {
            let stride = (t.len() / 1500).max(1);
            (
                t.into_iter().step_by(stride).collect(),
                y.into_iter().step_by(stride).collect(),
            )
        })
        .collect()
}

/// Sampled curves (t, y), one per trace.
type Sims = Vec<(Vec<f64>, Vec<f64>)>;

/// The main output's samples of the whole horizon and of the transient panel, and the
/// cross output's over the transient panel. Settled: each panel simulated on its own grid
/// (a few samples a pixel), the transient panel's main and cross outputs in one
/// simulation, one per trace and panel, in parallel (each a pure function of its trace);
/// not settled: the simulator's default horizon, thinned, and the cross output over it.
fn main_sims(
    traces: &[Trace],
    settling: &[Option<f64>],
    long_s: Option<f64>,
) -> (Sims, Sims, Sims) {
    use verify::StepOutput::{Cross, Main};
    let poles: Vec<Vec<verify::Pole>> = traces
        .iter()
        .map(|t| verify::closed_loop_poles(t.rs))
        .collect();
    match (long_s, transient_horizon_s(settling)) {
        (Some(long), Some(h)) => {
            let (top, sims) = rayon::join(
                || panel_sims(traces, &poles, h.min(long), &[Main, Cross]),
                || panel_sims(traces, &poles, long, &[Main]),
            );
            let mut top = outputs_of(top).into_iter();
            let (main_top, cross) = (top.next(), top.next());
            let sims = outputs_of(sims).into_iter().next();
            (
                sims.unwrap_or_default(),
                main_top.unwrap_or_default(),
                cross.unwrap_or_default(),
            )
        }
        _ => {
            let sims: Vec<(Vec<f64>, Vec<f64>)> = traces
                .par_iter()
                .map(|t| verify::simulate_step_samples(t.rs, t.comp, long_s))
                .collect();
            let sims = thinned(sims);
            let t_end = sims
                .iter()
                .filter_map(|(t, _)| t.last().copied())
                .fold(0.0, f64::max)
                .max(1e-6);
            let top = up_to(&sims, t_end);
            let t_top = transient_horizon_s(settling).map_or(t_end, |h| h.min(t_end));
            let cross = outputs_of(panel_sims(traces, &poles, t_top, &[Cross]))
                .into_iter()
                .next()
                .unwrap_or_default();
            (sims, top, cross)
        }
    }
}

/// Unit step response of every trace (w_x steps from 0 to 1) by the verifier's
/// exact-discretization simulation over [`step_horizon_s`], in three panels: the main
/// channel's transient over [`transient_horizon_s`] (3 settling times) with the ±2 %
/// band around 1; its whole horizon (5 time constants of the slowest closed-loop mode),
/// the output axis zoomed to 1 ± a few % so that the slow creep is seen, with the ±0.1 %
/// band; the cross channel over the transient's span. `steps` holds the verifier's step
/// metrics of each trace (in the order of `traces`; an extra one with no settling time
/// stands for an unstable loop): its overshoot (a triangle at the peak) and settling
/// times (a circle where the curve last leaves ±2 %, a square ±0.1 %) are marked, not
/// recomputed from the samples drawn.
pub fn step_svg(
    traces: &[Trace],
    steps: &[StepMetrics],
    decay_per_s: &[f64],
) -> PlotResult<String> {
    let settling: Vec<Option<f64>> = steps.iter().map(|m| m.settling_time_s).collect();
    let settling = &settling[..];
    let long_s = step_horizon_s(settling, decay_per_s);
    let (sims, top, cross) = main_sims(traces, settling, long_s);
    let t_end = sims
        .iter()
        .filter_map(|(t, _)| t.last().copied())
        .fold(0.0, f64::max)
        .max(1e-6);
    let t_top = transient_horizon_s(settling).map_or(t_end, |h| h.min(t_end));
    let zoom = creep_zoom(&sims, t_top);
    let bottom_y = zoom.map_or_else(|| output_range(&sims), |z| (1.0 - z, 1.0 + z));
    let zoom_text = zoom.map_or("output not zoomed".to_string(), |z| {
        format!("output zoomed to 1 ± {} %", short(100.0 * z))
    });
    let reach = match (long_s, slowest_time_constant_s(decay_per_s)) {
        (Some(h), Some(tau)) if (h - 5.0 * tau).abs() <= 1e-9 * h => {
            format!(
                "5 time constants of the slowest mode (1/σ = {} s)",
                sig(tau, 3)
            )
        }
        (Some(_), Some(tau)) if 5.0 * tau > t_top => {
            format!("200 × the top panel (slowest mode 1/σ = {} s)", sig(tau, 3))
        }
        (Some(_), _) => "3 settling times (longer than 5/σ of the slowest mode)".into(),
        (None, _) => "10 time constants of the slowest mode (not settled)".into(),
    };
    let mut entries: Vec<Entry> = traces
        .iter()
        .map(|t| role_entry(t.label.clone(), t.role, dash_of(t)))
        .collect();
    entries.push((
        "±2 % settling band".into(),
        Sample::Line(solid(Role::Reference.color(), px(1)), Dash::Dashed),
    ));
    entries.push((
        "±0.1 % band (bottom panel)".into(),
        Sample::Line(solid(Role::Reference.color().mix(0.6), px(1)), Dash::Solid),
    ));
    let key: Vec<(RGBColor, String)> = traces
        .iter()
        .zip(steps)
        .map(|(t, m)| (t.role.color(), marker_line(&t.label, m)))
        .collect();
    let width = figure_width(&entries);
    // every panel's plot WIDTH wide, the legend's column beside them
    let right = width - WIDTH;
    let cross_y = cross_range(&cross);
    let marks: Vec<Option<&StepMetrics>> = (0..traces.len()).map(|i| steps.get(i)).collect();
    svg_of((width, 1420), |root| {
        let (a, rest) = root.split_vertically(px(470));
        let (b, rest) = rest.split_vertically(px(430));
        let (c, k) = rest.split_vertically(px(430));
        let cap = "Main-channel step response: w_x,meas for a unit step of w_x (transient, 3 \
                   settling times)";
        let top_y = output_range(&top);
        let ch = panel(
            &a,
            traces,
            &top,
            t_top,
            top_y,
            cap,
            "",
            right,
            Bands::Settling,
        )?;
        step_markers(ch, traces, &top, &marks, t_top, top_y)?;
        let cap = format!("Whole horizon, to {reach}; {zoom_text}");
        let ch = panel(
            &b,
            traces,
            &sims,
            t_end,
            bottom_y,
            &cap,
            &zoom_text,
            right,
            Bands::Both,
        )?;
        step_markers(ch, traces, &sims, &marks, t_end, bottom_y)?;
        let cap = "Cross channel: w_y,meas for the same unit step of w_x (transient span)";
        panel(
            &c,
            traces,
            &cross,
            t_top,
            cross_y,
            cap,
            "cross",
            right,
            Bands::None,
        )?;
        legend_box(root, ((WIDTH + LEGEND_GAP) as i32, 40), &entries)?;
        marker_key(&k, &key)
    })
}

/// The reference bands a panel draws.
#[derive(Clone, Copy, PartialEq)]
enum Bands {
    /// ±2 % around 1.
    Settling,
    /// ±2 % and ±0.1 % around 1.
    Both,
    /// None (the cross channel, around 0).
    None,
}

type StepChart<'a, 'b> = Chart<'a, 'b, RangedCoordf64, RangedCoordf64>;

/// The verifier's step marks of each trace inside the panel's span and output range,
/// filled (the markers of a curve's role are hollow): a triangle at the overshoot's
/// peak, a circle at the ±2 % settling time, a square at the ±0.1 % one (on the curve,
/// from its samples at those times).
fn step_markers(
    mut ch: StepChart,
    traces: &[Trace],
    sims: &[(Vec<f64>, Vec<f64>)],
    marks: &[Option<&StepMetrics>],
    t_end: f64,
    (ymin, ymax): (f64, f64),
) -> PlotResult<()> {
    let scale = if t_end < 2.0 { 1e3 } else { 1.0 };
    let r = px(6) as i32;
    for ((t, (ts, ys)), m) in traces.iter().zip(sims).zip(marks) {
        let Some(m) = m else { continue };
        let c = t.role.color();
        let inside = |tt: f64, y: f64| tt <= t_end && (ymin..=ymax).contains(&y);
        if m.overshoot_pct.is_finite() && m.overshoot_pct > 0.0 && m.peak_time_s.is_finite() {
            let y = m.final_value * (1.0 + m.overshoot_pct / 100.0);
            if inside(m.peak_time_s, y) {
                ch.draw_series(std::iter::once(
                    EmptyElement::at((m.peak_time_s * scale, y))
                        + Polygon::new(vec![(0, 0), (-r, -2 * r), (r, -2 * r)], c.filled()),
                ))
                .map_err(perr)?;
            }
        }
        for (ts_at, square) in [
            (m.settling_time_s, false),
            (m.settling_time_0p1_pct_s, true),
        ] {
            let Some(tt) = ts_at else { continue };
            let Some(y) = value_at(ts, ys, tt) else {
                continue;
            };
            if !inside(tt, y) {
                continue;
            }
            let p = (tt * scale, y);
            if square {
                ch.draw_series(std::iter::once(
                    EmptyElement::at(p) + Rectangle::new([(-r, -r), (r, r)], c.filled()),
                ))
                .map_err(perr)?;
            } else {
                ch.draw_series(std::iter::once(
                    EmptyElement::at(p) + Circle::new((0, 0), r as u32, c.filled()),
                ))
                .map_err(perr)?;
            }
        }
    }
    Ok(())
}

/// The key to the step marks under the panels: the shapes, then one line a trace with
/// the verifier's values.
fn marker_key(area: &DrawingArea<SvgCanvas, Shift>, key: &[(RGBColor, String)]) -> PlotResult<()> {
    let text = |s: &str, y: i32, c: RGBColor| {
        area.draw(&Text::new(
            s.to_string(),
            (px(82) as i32, y),
            font(14).into_font().color(&c),
        ))
        .map_err(perr)
    };
    let mut y = px(6) as i32;
    text(
        "Filled marks (the verifier's step metrics): triangle = overshoot peak, circle = last \
         exit from ±2 %, square = from ±0.1 %; hollow marks along a curve: its legend entry",
        y,
        BLACK,
    )?;
    for (c, s) in key {
        y += px(20) as i32;
        text(s, y, *c)?;
    }
    Ok(())
}

/// One panel over [0, `t_end`] s and outputs `y`; samples outside `y` are not drawn.
/// Every panel leaves the `right` px beside its plot for the figure's legend, so that
/// their time axes line up.
#[allow(clippy::too_many_arguments)]
fn panel<'a, 'b>(
    area: &'a DrawingArea<SvgCanvas<'b>, Shift>,
    traces: &[Trace],
    sims: &[(Vec<f64>, Vec<f64>)],
    t_end: f64,
    (ymin, ymax): (f64, f64),
    caption: &str,
    y_note: &str,
    right: u32,
    bands: Bands,
) -> PlotResult<StepChart<'a, 'b>> {
    // time unit: ms below 2 s
    let (scale, unit) = if t_end < 2.0 { (1e3, "ms") } else { (1.0, "s") };
    let mut ch = ChartBuilder::on(area)
        .caption(caption, font(16))
        .margin(px(12))
        .margin_right(px(12 + right))
        .x_label_area_size(px(44))
        .y_label_area_size(px(70))
        .build_cartesian_2d(0.0..t_end * scale, ymin..ymax)
        .map_err(perr)?;
    let y_desc = match (bands, y_note) {
        (Bands::None, _) => "w_y,meas / step of w_x, (°/s)/(°/s)".to_string(),
        (_, "") => "w_x,meas / step of w_x, (°/s)/(°/s)".to_string(),
        _ => format!("w_x,meas / step, {y_note}"),
    };
    // linear time: one light line between bold ones, as on the linear y axes
    std_mesh(&mut ch.configure_mesh())
        .x_max_light_lines(1)
        .x_desc(format!("time, {unit}"))
        .y_desc(y_desc)
        .x_label_formatter(&|v| tick_label(*v))
        .y_label_formatter(&|v| tick_label(*v))
        .draw()
        .map_err(perr)?;
    if bands != Bands::None {
        settling_band(&mut ch, t_end * scale)?;
    }
    if bands == Bands::Both {
        fine_band(&mut ch, t_end * scale)?;
    }
    // drawn last to first, so that the first trace (the design) lies on top
    for (t, (ts, ys)) in traces.iter().zip(sims).rev() {
        let pts = clipped(ts, ys, (ymin, ymax), scale);
        role_curve(&mut ch, pts, t.role, dash_of(t))?;
    }
    Ok(ch)
}

/// Thin solid levels 0.999 and 1.001 from 0 to `x_end` (the ±0.1 % band).
fn fine_band(ch: &mut StepChart, x_end: f64) -> PlotResult<()> {
    let c = Role::Reference.color().mix(0.6);
    for lvl in [0.999, 1.001] {
        ch.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, lvl), (x_end, lvl)],
            solid(c, px(1)),
        )))
        .map_err(perr)?;
    }
    Ok(())
}

/// The points (t·`scale`, y) of a curve inside the output range [ymin, ymax], a NaN
/// point (a break) for each sample outside it, and where the curve crosses the range's
/// edge between two samples the crossing on that edge (linear interpolation): a steep
/// passage through a zoomed range is drawn from the edge, not from whichever sample
/// happens to fall inside.
fn clipped(ts: &[f64], ys: &[f64], (ymin, ymax): (f64, f64), scale: f64) -> Vec<(f64, f64)> {
    let inside = |y: f64| (ymin..=ymax).contains(&y);
    let mut pts = Vec::with_capacity(ts.len() + 8);
    for i in 0..ts.len() {
        let (t, y) = (ts[i], ys[i]);
        if i > 0 {
            let (t0, y0) = (ts[i - 1], ys[i - 1]);
            if y0.is_finite() && y.is_finite() && inside(y0) != inside(y) {
                // the edge crossed: the one beyond the outside sample
                let out = if inside(y0) { y } else { y0 };
                let edge = if out > ymax { ymax } else { ymin };
                let tc = t0 + (t - t0) * (edge - y0) / (y - y0);
                pts.push((tc * scale, edge));
            }
        }
        pts.push((t * scale, if inside(y) { y } else { f64::NAN }));
    }
    pts
}

/// Dashed levels 0.98 and 1.02 from 0 to `x_end`.
fn settling_band(
    ch: &mut Chart<'_, '_, RangedCoordf64, RangedCoordf64>,
    x_end: f64,
) -> PlotResult<()> {
    let grey = Role::Reference.color();
    for lvl in [0.98, 1.02] {
        dashed_line(
            ch,
            vec![(0.0, lvl), (x_end, lvl)],
            px(4),
            px(4),
            solid(grey, px(1)),
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{catalog, RateSensor};

    /// The horizon covers 5 time constants of the slowest closed-loop pole (from the
    /// roots of the characteristic polynomial, not the verifier's pole list) and 3
    /// settling times; not settled: the simulator's default.
    #[test]
    fn horizon_covers_the_slowest_mode() {
        let e = catalog::find("MG-4").unwrap();
        let rs = RateSensor::new(e.gyro, e.lp);
        let sigma = -rs
            .characteristic_poly()
            .roots()
            .iter()
            .map(|r| r.re)
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(sigma > 0.0);
        let m = verify::simulate_step(&rs, None);
        let ts = m.settling_time_s.unwrap();
        let decay = verify::verify(&rs, None, &[])
            .robustness
            .min_decay_rate_per_s;
        let h = step_horizon_s(&[Some(ts)], &[decay]).unwrap();
        assert!(h >= 5.0 / sigma * (1.0 - 1e-9), "{h} {sigma}");
        assert!(h >= 3.0 * ts);
        // the cap: a nearly undamped mode does not stretch it without bound
        let h2 = step_horizon_s(&[Some(0.001)], &[1e-6]).unwrap();
        assert!((h2 - 200.0 * 0.01).abs() < 1e-12, "{h2}");
        assert_eq!(step_horizon_s(&[None], &[decay]), None);
    }

    /// The top panel spans 3 settling times (the verifier's settling time, times 3), the
    /// bottom one 5 time constants of the slowest pole (roots of the characteristic
    /// polynomial): for MG-4 these differ (0.11 s, 0.29 s), the bottom one not capped.
    #[test]
    fn top_panel_from_settling_bottom_from_poles() {
        let e = catalog::find("MG-4").unwrap();
        let rs = RateSensor::new(e.gyro, e.lp);
        let sigma = -rs
            .characteristic_poly()
            .roots()
            .iter()
            .map(|r| r.re)
            .fold(f64::NEG_INFINITY, f64::max);
        let ts = verify::simulate_step(&rs, None).settling_time_s.unwrap();
        let decay = [verify::verify(&rs, None, &[])
            .robustness
            .min_decay_rate_per_s];
        let top = transient_horizon_s(&[Some(ts)]).unwrap();
        let bottom = step_horizon_s(&[Some(ts)], &decay).unwrap();
        assert!((top - 3.0 * ts.max(0.01 / 3.0)).abs() < 1e-12, "{top} {ts}");
        assert!(
            (bottom / (5.0 / sigma) - 1.0).abs() < 1e-6,
            "{bottom} {sigma}"
        );
        assert!(bottom > 2.0 * top, "{top} {bottom}");
        // the longest settling time sets the top panel
        let top2 = transient_horizon_s(&[Some(0.02), Some(0.05)]).unwrap();
        assert!((top2 - 0.15).abs() < 1e-12);
        assert_eq!(transient_horizon_s(&[Some(0.02), None]), None);
    }

    /// A ramp y = t through the range [0.5, 1.5], sampled every 0.3: the drawn points
    /// are the samples inside, a break for each outside, and the two crossings of the
    /// edges at t = 0.5 and 1.5 (scaled by 1000).
    #[test]
    fn clipping_draws_to_the_range_edge() {
        let ts: Vec<f64> = (0..8).map(|i| 0.3 * i as f64).collect();
        let pts = clipped(&ts, &ts, (0.5, 1.5), 1e3);
        let finite: Vec<(f64, f64)> = pts.iter().copied().filter(|p| p.1.is_finite()).collect();
        assert_eq!(finite.len(), 6, "{pts:?}");
        let (first, last) = (finite[0], finite[5]);
        assert!(
            (first.0 - 500.0).abs() < 1e-9 && first.1 == 0.5,
            "{first:?}"
        );
        assert!((last.0 - 1500.0).abs() < 1e-9 && last.1 == 1.5, "{last:?}");
        for (&(t, y), &s) in finite[1..5].iter().zip(&ts[2..6]) {
            assert!((t - 1e3 * s).abs() < 1e-9 && y == s);
        }
        // samples 0, 0.3 and 1.8, 2.1 outside: breaks
        assert_eq!(pts.len() - finite.len(), 4, "{pts:?}");
    }

    /// The bottom panel's zoom: the largest |y - 1| after the top panel's end, in whole
    /// percent plus one, at least 3 %, none past 10 %.
    #[test]
    fn creep_zoom_bounds_the_tail() {
        let t: Vec<f64> = (0..=100).map(|i| i as f64 * 0.01).collect();
        // 2 (out of range) until 0.1 s, then a creep 1 + 0.042 e^-t
        let y: Vec<f64> = t
            .iter()
            .map(|&a| {
                if a < 0.1 {
                    2.0
                } else {
                    1.0 + 0.042 * (-a).exp()
                }
            })
            .collect();
        let z = creep_zoom(&[(t.clone(), y.clone())], 0.1).unwrap();
        // max deviation 0.042 e^-0.1 = 3.80 %: 4 + 1 = 5 %
        assert!((z - 0.05).abs() < 1e-12, "{z}");
        let flat = vec![1.0; t.len()];
        assert_eq!(creep_zoom(&[(t.clone(), flat)], 0.1), Some(0.03));
        assert_eq!(creep_zoom(&[(t, y)], 0.0), None);
    }
}
