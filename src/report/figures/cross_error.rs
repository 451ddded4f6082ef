//! Cross-channel error vs frequency, past the nutation frequency, with the requirement
//! marked over its band (or at its frequency) and each trace's value there annotated.

use super::axes::log_axis_labels;
use super::grid::{freq_range_hz, ChannelSweep};
use super::style::{
    dash_of, figure_width, font, legend_box, px, role_curve, role_entry, solid, std_mesh, svg_of,
    Chart, Dash, Entry, Sample, LEGEND_GAP, ONE_PANEL_H, TITLE_FONT,
};
use super::{perr, PlotResult, Role, Trace, WIDTH};
use crate::spec::Requirement;
use crate::spec::Requirements;
use crate::util::fmt::sig;
use crate::verify;
use plotters::prelude::*;

type ErrorChart<'a, 'b> = Chart<'a, 'b, LogCoord<f64>, LogCoord<f64>>;

/// Percent axis: the decades around the curves and the limit, (0.01, 100) if none.
fn percent_range(curves: &[Vec<f64>], limit: Option<f64>) -> (f64, f64) {
    let mut vals: Vec<f64> = curves.iter().flatten().copied().collect();
    if let Some(l) = limit {
        vals.push(l);
    }
    let vals: Vec<f64> = vals
        .into_iter()
        .filter(|v| v.is_finite() && *v > 0.0)
        .collect();
    let vmin = vals.iter().copied().fold(f64::INFINITY, f64::min);
    let vmax = vals.iter().copied().fold(0.0, f64::max);
    if vmin.is_finite() && vmax > 0.0 {
        (
            10f64.powf(vmin.log10().floor()).max(1e-6) * (1.0 - 1e-9),
            10f64
                .powf(vmax.log10().ceil())
                .max(10f64.powf(vmin.log10().floor() + 1.0))
                * (1.0 + 1e-9),
        )
    } else {
        (0.01, 100.0)
    }
}

/// Where the requirement is evaluated for a trace and the value there, (Hz, %): the
/// verifier's worst over the band ([`verify::worst_cross_error_pct`]) or the value at
/// the requirement's frequency ([`verify::outputs_hz`]), as the check takes them.
fn achieved(t: &Trace, r: &Requirements) -> (f64, f64) {
    match r.cross_error_band_hz {
        Some(band) => verify::worst_cross_error_pct(t.rs, t.comp, band),
        None => {
            let f = r.cross_error_at_hz;
            (f, 100.0 * verify::outputs_hz(t.rs, t.comp, f).1.norm())
        }
    }
}

/// Cross-channel error |w_y,meas/w_x| in percent vs frequency (both logarithmic) on the
/// frequency axis of the other figures, with the requirement (limit at its frequency or
/// over its band) marked and each trace's value where the requirement is evaluated
/// marked and given in the legend.
pub fn cross_error_svg(traces: &[Trace], req: Option<&Requirements>) -> PlotResult<String> {
    cross_error_svg_with(traces, req, &ChannelSweep::new(traces, req))
}

/// [`cross_error_svg`] on the outputs of `sweep` ([`ChannelSweep::new`] of the same
/// traces and requirements).
pub fn cross_error_svg_with(
    traces: &[Trace],
    req: Option<&Requirements>,
    sweep: &ChannelSweep,
) -> PlotResult<String> {
    let (lo, hi) = freq_range_hz(traces, req);
    let f = &sweep.f_hz;
    let curves: Vec<Vec<f64>> = sweep
        .outputs
        .iter()
        .map(|(_, cross)| cross.iter().map(|z| 100.0 * z.norm()).collect())
        .collect();
    let limit = req.and_then(|r| r.limit(Requirement::CrossErrorPct));
    let at: Vec<Option<(f64, f64)>> = traces
        .iter()
        .map(|t| req.filter(|_| limit.is_some()).map(|r| achieved(t, r)))
        .collect();
    // at most 6 decades below the largest value, so the fall past the nutation does not
    // squash the band
    let top = curves.iter().flatten().fold(0.0f64, |a, &b| a.max(b));
    let floor = top * 1e-6;
    let kept: Vec<Vec<f64>> = curves
        .iter()
        .map(|c| c.iter().map(|&v| v.max(floor)).collect())
        .collect();
    let (ylo, yhi) = percent_range(&kept, limit);
    let mut entries: Vec<Entry> = traces
        .iter()
        .zip(&at)
        .map(|(t, a)| {
            let label = match (a, req.and_then(|r| r.cross_error_band_hz)) {
                (Some((_, v)), Some(_)) => format!("{}: max {} %", t.label, sig(*v, 3)),
                (Some((_, v)), None) => format!("{}: {} %", t.label, sig(*v, 3)),
                (None, _) => t.label.clone(),
            };
            role_entry(label, t.role, dash_of(t))
        })
        .collect();
    if let (Some(r), Some(l)) = (req, limit) {
        entries.push(requirement_entry(r, l));
    }
    let width = figure_width(&entries);
    svg_of((width, ONE_PANEL_H), |root| {
        let mut ch = ChartBuilder::on(root)
            .caption(
                "Cross-channel error |w_y,meas / w_x| vs frequency of the case oscillation",
                font(TITLE_FONT),
            )
            .margin(px(12))
            .margin_right(px(width - WIDTH + 12))
            .x_label_area_size(px(44))
            .y_label_area_size(px(70))
            .build_cartesian_2d((lo..hi).log_scale(), (ylo..yhi).log_scale())
            .map_err(perr)?;
        std_mesh(&mut ch.configure_mesh())
            .x_desc("frequency, Hz")
            .y_desc("cross-channel error, % of the input rate")
            .x_label_formatter(&log_axis_labels(lo, hi))
            .y_label_formatter(&log_axis_labels(ylo, yhi))
            .draw()
            .map_err(perr)?;
        // drawn last to first, so the first trace (the design) lies on top
        for (t, v) in traces.iter().zip(&curves).rev() {
            let pts: Vec<(f64, f64)> = f
                .iter()
                .zip(v)
                .map(|(&x, &y)| (x, if y >= ylo { y } else { f64::NAN }))
                .collect();
            role_curve(&mut ch, pts, t.role, dash_of(t))?;
        }
        if let (Some(r), Some(l)) = (req, limit) {
            match r.cross_error_band_hz {
                Some([a, b]) => band_requirement(&mut ch, l, a, b, ylo)?,
                None => point_requirement(&mut ch, l, r.cross_error_at_hz, (ylo, yhi))?,
            }
        }
        for (t, a) in traces.iter().zip(&at) {
            if let Some(p) = a.filter(|p| p.1 >= ylo && p.1 <= yhi) {
                ch.draw_series(std::iter::once(Circle::new(
                    p,
                    px(4),
                    solid(t.role.color(), px(2)).filled(),
                )))
                .map_err(perr)?;
            }
        }
        legend_box(root, ((WIDTH + LEGEND_GAP) as i32, 40), &entries)
    })
}

/// The legend entry of the requirement of `r` with limit `l` (%): over its band or at
/// its frequency.
fn requirement_entry(r: &Requirements, l: f64) -> Entry {
    let red = Role::Requirement.color();
    let short = crate::util::fmt::short;
    match r.cross_error_band_hz {
        Some([a, b]) => (
            format!(
                "requirement: <= {} % over {}-{} Hz (dots: worst)",
                short(l),
                short(a),
                short(b)
            ),
            Sample::Line(solid(red, px(3)), Dash::Solid),
        ),
        None => (
            format!(
                "requirement: <= {} % at {} Hz (dots: values)",
                short(l),
                crate::util::fmt::hz_key(r.cross_error_at_hz)
            ),
            Sample::Triangle(red),
        ),
    }
}

/// The limit `l` (%) over the band [a, b] Hz: a heavy line with thin verticals at its
/// ends down to the axis bottom `ylo`.
fn band_requirement(ch: &mut ErrorChart, l: f64, a: f64, b: f64, ylo: f64) -> PlotResult<()> {
    let red = Role::Requirement.color();
    ch.draw_series(LineSeries::new(vec![(a, l), (b, l)], solid(red, px(3))))
        .map_err(perr)?;
    for x in [a, b] {
        ch.draw_series(LineSeries::new(
            vec![(x, ylo), (x, l)],
            solid(red.mix(0.5), px(1)),
        ))
        .map_err(perr)?;
    }
    Ok(())
}

/// The limit `l` (%) at one frequency `at` (Hz): a triangle at the point on a short
/// level (a fifth of a decade each side) and a thin vertical over the axis range `y`.
fn point_requirement(ch: &mut ErrorChart, l: f64, at: f64, y: (f64, f64)) -> PlotResult<()> {
    let red = Role::Requirement.color();
    let (ylo, yhi) = y;
    ch.draw_series(LineSeries::new(
        vec![(at, ylo), (at, yhi)],
        solid(red.mix(0.4), px(1)),
    ))
    .map_err(perr)?;
    ch.draw_series(LineSeries::new(
        vec![(at / 1.6, l), (at * 1.6, l)],
        solid(red, px(3)),
    ))
    .map_err(perr)?;
    ch.draw_series(std::iter::once(TriangleMarker::new(
        (at, l),
        px(8),
        solid(red, px(2)).filled(),
    )))
    .map_err(perr)?;
    Ok(())
}
