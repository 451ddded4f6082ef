//! Cross-channel error vs frequency, to 100 Hz, with the requirement marked.

use super::axes::{decade_label, tick_label};
use super::style::{
    curve, dash_of, font, legend, legend_line, px, pxi, solid, std_mesh, svg_of, Chart,
};
use super::{perr, PlotResult, Role, Trace, WIDTH};
use crate::spec::Requirements;
use crate::verify;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::f64::consts::TAU;

/// Highest frequency of the cross-error figure, Hz.
pub const CROSS_FIG_MAX_HZ: f64 = 100.0;

type ErrorChart<'a, 'b> = Chart<'a, 'b, RangedCoordf64, LogCoord<f64>>;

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
                .map(|&fh| 100.0 * verify::outputs_at(t.rs, t.comp, TAU * fh).1.norm())
                .collect()
        })
        .collect();
    let limit = req.and_then(|r| r.cross_error_pct);
    let (ylo, yhi) = percent_range(&curves, limit);
    svg_of((WIDTH, 560), |root| {
        let mut ch = ChartBuilder::on(root)
            .caption(
                "Cross-channel error |w_y,meas / w_x| vs frequency of the case oscillation",
                font(18),
            )
            .margin(px(12))
            .x_label_area_size(px(44))
            .y_label_area_size(px(70))
            .build_cartesian_2d(0.0..CROSS_FIG_MAX_HZ, (ylo..yhi).log_scale())
            .map_err(perr)?;
        std_mesh(&mut ch.configure_mesh())
            .x_desc("frequency, Hz")
            .y_desc("cross-channel error, % of the input rate")
            .x_labels(11)
            .x_label_formatter(&|v| tick_label(*v))
            .y_label_formatter(&|v| decade_label(*v))
            .draw()
            .map_err(perr)?;
        for (t, v) in traces.iter().zip(&curves) {
            let pts: Vec<(f64, f64)> = f
                .iter()
                .zip(v)
                .map(|(&x, &y)| (x, if y > 0.0 { y } else { f64::NAN }))
                .collect();
            curve(&mut ch, pts, t.role.color(), dash_of(t), &t.label)?;
        }
        if let (Some(r), Some(l)) = (req, limit) {
            match r.cross_error_band_hz {
                Some([a, b]) => band_requirement(&mut ch, l, a, b, ylo)?,
                None => point_requirement(&mut ch, l, r.cross_error_at_hz, (ylo, yhi))?,
            }
        }
        legend(&mut ch, SeriesLabelPosition::LowerRight)
    })
}

/// The limit `l` (%) over the band [a, b] Hz: a heavy line with thin verticals at its
/// ends down to the axis bottom `ylo`.
fn band_requirement(ch: &mut ErrorChart, l: f64, a: f64, b: f64, ylo: f64) -> PlotResult<()> {
    let red = Role::Requirement.color();
    let b = b.min(CROSS_FIG_MAX_HZ);
    ch.draw_series(LineSeries::new(
        vec![(a.max(0.0), l), (b, l)],
        solid(red, px(3)),
    ))
    .map_err(perr)?
    .label(format!(
        "requirement: <= {} % over {}-{} Hz",
        crate::util::fmt::short(l),
        crate::util::fmt::short(a),
        crate::util::fmt::short(b)
    ))
    .legend(move |(x, y)| legend_line(x, y, solid(red, px(3))));
    for x in [a.max(0.0), b] {
        ch.draw_series(LineSeries::new(
            vec![(x, ylo), (x, l)],
            solid(red.mix(0.5), px(1)),
        ))
        .map_err(perr)?;
    }
    Ok(())
}

/// The limit `l` (%) at one frequency `at` (Hz): a dashed level, a triangle at the
/// point and a thin vertical over the axis range `y`.
fn point_requirement(ch: &mut ErrorChart, l: f64, at: f64, y: (f64, f64)) -> PlotResult<()> {
    let red = Role::Requirement.color();
    let (ylo, yhi) = y;
    ch.draw_series(DashedLineSeries::new(
        vec![(0.0, l), (CROSS_FIG_MAX_HZ, l)],
        px(6),
        px(4),
        solid(red, px(1)),
    ))
    .map_err(perr)?;
    ch.draw_series(std::iter::once(TriangleMarker::new(
        (at, l),
        px(8),
        solid(red, px(2)).filled(),
    )))
    .map_err(perr)?
    .label(format!(
        "requirement: <= {} % at {} Hz",
        crate::util::fmt::short(l),
        crate::util::fmt::hz_key(at)
    ))
    .legend(move |(x, y)| TriangleMarker::new((x + pxi(12), y), px(6), solid(red, px(2)).filled()));
    ch.draw_series(LineSeries::new(
        vec![(at, ylo), (at, yhi)],
        solid(red.mix(0.4), px(1)),
    ))
    .map_err(perr)?;
    Ok(())
}
