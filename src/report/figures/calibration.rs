//! Figures of the calibration study (results/calibration/): a log-log chart of
//! curves, marked points, reference lines (compensators per unit, the ADC-resolution
//! sweep) and the coverage chart (fraction covered per parameter and module with the
//! binomial acceptance band). Plain data in, SVG out, in the report figures' style.

use super::axes::decade_label;
use super::inner_legend::{labelled_curve, legend};
use super::style::{font, px, solid, std_mesh, svg_of, Dash, Role};
use super::{perr, FigureError, PlotResult, WIDTH};
use plotters::prelude::*;

/// Colour `i` of a figure: the report roles' Okabe-Ito colours, then three more of the set.
pub fn palette(i: usize) -> RGBColor {
    let extra = [
        RGBColor(0, 158, 115),
        RGBColor(213, 94, 0),
        RGBColor(0, 0, 0),
    ];
    let roles = [
        Role::Design,
        Role::Catalog,
        Role::SecondDesign,
        Role::LoopAlone,
    ];
    match i % 7 {
        k if k < 4 => roles[k].color(),
        k => extra[k - 4],
    }
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mark {
    Line,
    Dashed,
    /// Filled circles only.
    Points,
    /// Solid line through filled circles.
    LinePoints,
}

/// One series of [`loglog_svg`].
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub label: String,
    pub color: usize,
    pub mark: Mark,
    pub points: Vec<(f64, f64)>,
}

/// A log-log chart: title, axis descriptions, series, vertical reference lines (x, label)
/// and horizontal ones (y, label), in the reference grey.
#[derive(Debug, Clone, PartialEq)]
pub struct LogLogChart {
    pub title: String,
    pub x_desc: String,
    pub y_desc: String,
    pub series: Vec<Series>,
    pub vlines: Vec<(f64, String)>,
    pub hlines: Vec<(f64, String)>,
    /// Corner of the legend (where the data leave room).
    pub legend: LegendAt,
}

/// Legend corner of a [`LogLogChart`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LegendAt {
    UpperLeft,
    LowerRight,
}

/// Decade bounds around the positive finite values.
fn decades(v: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = v
        .filter(|x| x.is_finite() && *x > 0.0)
        .fold((f64::INFINITY, 0.0f64), |a, x| (a.0.min(x), a.1.max(x)));
    (lo.is_finite() && hi > 0.0).then(|| {
        let lo = 10f64.powf(lo.log10().floor());
        let hi = 10f64.powf(hi.log10().ceil()).max(lo * 10.0);
        (lo * (1.0 - 1e-9), hi * (1.0 + 1e-9))
    })
}

/// Draw a [`LogLogChart`].
pub fn loglog_svg(c: &LogLogChart) -> PlotResult<String> {
    let xs = c.series.iter().flat_map(|s| s.points.iter().map(|p| p.0));
    let ys = c.series.iter().flat_map(|s| s.points.iter().map(|p| p.1));
    let (xlo, xhi) = decades(xs.chain(c.vlines.iter().map(|v| v.0)))
        .ok_or(FigureError::NoData("plot: no positive x data"))?;
    let (ylo, yhi) = decades(ys.chain(c.hlines.iter().map(|h| h.0)))
        .ok_or(FigureError::NoData("plot: no positive y data"))?;
    svg_of((WIDTH, 600), |root| {
        let mut ch = ChartBuilder::on(root)
            .caption(&c.title, font(18))
            .margin(px(14))
            .x_label_area_size(px(48))
            .y_label_area_size(px(72))
            .build_cartesian_2d((xlo..xhi).log_scale(), (ylo..yhi).log_scale())
            .map_err(perr)?;
        std_mesh(
            ch.configure_mesh()
                .x_desc(c.x_desc.as_str())
                .y_desc(c.y_desc.as_str())
                .x_label_formatter(&|v| decade_label(*v))
                .y_label_formatter(&|v| decade_label(*v))
                .max_light_lines(4),
        )
        .draw()
        .map_err(perr)?;
        let grey = Role::Reference.color();
        for (x, label) in &c.vlines {
            labelled_curve(&mut ch, vec![(*x, ylo), (*x, yhi)], grey, Dash::Dashed, "")?;
            ch.draw_series(std::iter::once(Text::new(
                label.clone(),
                (*x * 1.06, ylo * 1.25),
                font(13).into_font().color(&grey),
            )))
            .map_err(perr)?;
        }
        for (y, label) in &c.hlines {
            labelled_curve(&mut ch, vec![(xlo, *y), (xhi, *y)], grey, Dash::Dashed, "")?;
            ch.draw_series(std::iter::once(Text::new(
                label.clone(),
                (xhi / 9.0, *y * 1.12),
                font(13).into_font().color(&grey),
            )))
            .map_err(perr)?;
        }
        for s in &c.series {
            let col = palette(s.color);
            let line = match s.mark {
                Mark::Line | Mark::LinePoints => Some(Dash::Solid),
                Mark::Dashed => Some(Dash::Dashed),
                Mark::Points => None,
            };
            let dots = matches!(s.mark, Mark::Points | Mark::LinePoints);
            if let Some(d) = line {
                labelled_curve(&mut ch, s.points.clone(), col, d, &s.label)?;
            }
            if dots {
                let pts = s.points.iter().filter(|p| p.0 > 0.0 && p.1 > 0.0);
                let a = ch
                    .draw_series(pts.map(|&p| Circle::new(p, px(4), col.filled())))
                    .map_err(perr)?;
                if line.is_none() {
                    a.label(s.label.as_str()).legend(move |(x, y)| {
                        Circle::new((x + px(12) as i32, y), px(4), col.filled())
                    });
                }
            }
        }
        let pos = match c.legend {
            LegendAt::UpperLeft => SeriesLabelPosition::UpperLeft,
            LegendAt::LowerRight => SeriesLabelPosition::LowerRight,
        };
        legend(&mut ch, pos)
    })
}

/// One group of the coverage chart: a module, its colour and per parameter (covered, n).
pub type CoverageGroup = (String, Vec<(usize, usize)>);

/// Fraction of the 95 % intervals covering the truth, per parameter (x) and module
/// (colour, side by side), with each count's binomial acceptance band (`bands`, per
/// module, as counts) as a vertical bar and the nominal 0.95 as a dashed line.
pub fn coverage_svg(
    params: &[&str],
    groups: &[CoverageGroup],
    bands: &[(usize, usize)],
) -> PlotResult<String> {
    let frac = |k: usize, n: usize| k as f64 / n.max(1) as f64;
    let lo = groups
        .iter()
        .zip(bands)
        .flat_map(|(g, b)| g.1.iter().map(move |&(k, n)| frac(k, n).min(frac(b.0, n))))
        .fold(0.95f64, f64::min);
    // room below the lowest band for the legend
    let ylo = ((lo - 0.05) * 50.0).floor() / 50.0;
    let ng = groups.len().max(1) as f64;
    svg_of((WIDTH, 520), |root| {
        let mut ch = ChartBuilder::on(root)
            .caption(
                "Coverage of the fitted 95 % intervals (binomial acceptance band as bars)",
                font(18),
            )
            .margin(px(14))
            .x_label_area_size(px(48))
            .y_label_area_size(px(72))
            .build_cartesian_2d(-0.5f64..params.len() as f64 - 0.5, ylo..1.0f64)
            .map_err(perr)?;
        let names: Vec<String> = params.iter().map(|s| s.to_string()).collect();
        std_mesh(
            ch.configure_mesh()
                .x_desc("identified parameter")
                .y_desc("fraction of units whose interval holds the true value")
                .x_labels(params.len())
                .x_label_formatter(&|v| {
                    let k = v.round();
                    if (v - k).abs() < 1e-6 && k >= 0.0 {
                        names.get(k as usize).cloned().unwrap_or_default()
                    } else {
                        String::new()
                    }
                })
                .disable_x_mesh(),
        )
        .draw()
        .map_err(perr)?;
        let grey = Role::Reference.color();
        let nominal = vec![(-0.5, 0.95), (params.len() as f64 - 0.5, 0.95)];
        labelled_curve(
            &mut ch,
            nominal,
            grey,
            Dash::Dashed,
            "stated confidence 0.95",
        )?;
        for (gi, ((name, counts), band)) in groups.iter().zip(bands).enumerate() {
            let col = palette(gi);
            let off = (gi as f64 - (ng - 1.0) / 2.0) * 0.7 / ng;
            for (pi, &(_, n)) in counts.iter().enumerate() {
                let x = pi as f64 + off;
                ch.draw_series(std::iter::once(PathElement::new(
                    vec![(x, frac(band.0, n)), (x, frac(band.1, n))],
                    solid(col.mix(0.45), px(6)),
                )))
                .map_err(perr)?;
            }
            let pts: Vec<(f64, f64)> = counts
                .iter()
                .enumerate()
                .map(|(pi, &(k, n))| (pi as f64 + off, frac(k, n)))
                .collect();
            ch.draw_series(pts.iter().map(|&p| Circle::new(p, px(5), col.filled())))
                .map_err(perr)?
                .label(name.as_str())
                .legend(move |(x, y)| Circle::new((x + px(12) as i32, y), px(5), col.filled()));
        }
        legend(&mut ch, SeriesLabelPosition::LowerRight)
    })
}
