//! The paper's Fig. 4 redrawn from the model: cross-channel error vs frequency of catalog
//! loops on log-log axes, with the values the paper prints marked beside the curves.

use super::axes::{decade_label, log_ticks};
use super::inner_legend::{labelled_curve, legend};
use super::style::{px, solid, svg_of, Dash, Role, FONT};
use super::{perr, FigureError, PlotResult, WIDTH};
use crate::util::fmt::{fixed, short};
use plotters::prelude::*;

/// A curve of the figure: legend label and (frequency Hz, cross error %) points.
pub type Fig4Curve = (String, Vec<(f64, f64)>);

/// A printed value of the paper: (index of the curve it belongs to, frequency Hz,
/// percent, label).
pub type Fig4Point = (usize, f64, f64, String);

/// Cross error (%) vs frequency (Hz), both axes logarithmic, of every curve, with the
/// paper's printed values (filled diamonds, labelled) in the colour of their curve and
/// the model's value at the same frequency (open circle) for comparison.
pub fn paper_fig4_svg(curves: &[Fig4Curve], points: &[Fig4Point]) -> PlotResult<String> {
    let xs = curves.iter().flat_map(|c| c.1.iter().map(|p| p.0));
    let ys = curves
        .iter()
        .flat_map(|c| c.1.iter().map(|p| p.1))
        .chain(points.iter().map(|p| p.2));
    let (xlo, xhi) = xs.fold((f64::INFINITY, 0.0f64), |a, x| (a.0.min(x), a.1.max(x)));
    let (ylo, yhi) = ys
        .filter(|y| *y > 0.0)
        .fold((f64::INFINITY, 0.0f64), |a, y| (a.0.min(y), a.1.max(y)));
    if !(xlo > 0.0 && xhi > xlo && ylo > 0.0 && yhi >= ylo) {
        return Err(FigureError::NoData("plot: Fig. 4 has no positive data"));
    }
    let ylo = 10f64.powf(ylo.log10().floor()) * (1.0 - 1e-9);
    let yhi = 10f64.powf((yhi * 1.5).log10().ceil()) * (1.0 + 1e-9);
    let (xlo, xhi) = (xlo * (1.0 - 1e-9), xhi * (1.0 + 1e-9));
    let x_ticks = log_ticks(xlo, xhi);
    svg_of((WIDTH, 600), |root| {
        let mut ch = ChartBuilder::on(root)
            .caption(
                "Fig. 4 (paper) from the model: cross-channel error of the catalog loops",
                (FONT, px(18)),
            )
            .margin(px(14))
            .x_label_area_size(px(48))
            .y_label_area_size(px(72))
            .build_cartesian_2d(
                (xlo..xhi).log_scale().with_key_points(x_ticks),
                (ylo..yhi).log_scale(),
            )
            .map_err(perr)?;
        ch.configure_mesh()
            .x_desc("frequency of the case oscillation, Hz (log)")
            .y_desc("cross-channel error |w_y,meas / w_x|, % (log)")
            .x_label_formatter(&|v| decade_label(*v))
            .y_label_formatter(&|v| decade_label(*v))
            .label_style((FONT, px(15)))
            .axis_desc_style((FONT, px(16)))
            .x_labels(log_ticks(xlo, xhi).len())
            .max_light_lines(4)
            .light_line_style(solid(RGBColor(238, 238, 238), px(1)))
            .bold_line_style(solid(RGBColor(212, 212, 212), px(1)))
            .axis_style(solid(BLACK, px(1)))
            .set_all_tick_mark_size(px(5))
            .draw()
            .map_err(perr)?;
        for (i, (label, pts)) in curves.iter().enumerate() {
            labelled_curve(&mut ch, pts.clone(), paper_color(i), Dash::Solid, label)?;
        }
        let mut notes = Vec::new();
        for (k, (ci, f, pct, label)) in points.iter().enumerate() {
            let c = paper_color(*ci);
            let d = px(7) as i32;
            let diamond = move |x: i32, y: i32| {
                Polygon::new(
                    vec![(x, y - d), (x + d, y), (x, y + d), (x - d, y)],
                    c.filled(),
                )
            };
            let anno = ch
                .draw_series(std::iter::once(
                    EmptyElement::at((*f, *pct)) + diamond(0, 0),
                ))
                .map_err(perr)?;
            if k == 0 {
                anno.label("printed in the paper (filled); model (open circle)")
                    .legend(move |(x, y)| diamond(x + px(12) as i32, y));
            }
            let model = model_at(curves.get(*ci), *f);
            if let Some(m) = model {
                ch.draw_series(std::iter::once(Circle::new(
                    (*f, m),
                    px(6),
                    solid(c, px(2)),
                )))
                .map_err(perr)?;
            }
            notes.push((
                c,
                format!(
                    "{label} {} % at {} Hz; model {} %",
                    fixed(*pct, 1),
                    short(*f),
                    model.map(|m| fixed(m, 2)).unwrap_or_else(|| "-".into())
                ),
            ));
        }
        // The printed values and the model's beside them, in the empty lower right.
        let (w, h) = root.dim_in_pixel();
        for (k, (c, s)) in notes.iter().enumerate() {
            root.draw(&Text::new(
                s.clone(),
                (
                    w as i32 - px(420) as i32,
                    h as i32 - px(150) as i32 + k as i32 * px(22) as i32,
                ),
                (FONT, px(16)).into_font().color(c),
            ))
            .map_err(perr)?;
        }
        legend(&mut ch, SeriesLabelPosition::UpperLeft)
    })
}

/// The curve's value at frequency `f` when it has a point there.
fn model_at(c: Option<&Fig4Curve>, f: f64) -> Option<f64> {
    c?.1.iter()
        .find(|p| (p.0 - f).abs() <= 1e-9 * f)
        .map(|p| p.1)
}

/// Colour of curve `i` of the figure (two catalog loops compared: the colours of the
/// report's design A and design B).
fn paper_color(i: usize) -> RGBColor {
    [Role::Design, Role::SecondDesign][i % 2].color()
}
