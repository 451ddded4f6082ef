//! An in-plot legend (plotters' series labels) for the figures whose data leave a known
//! corner free (paper Fig. 4: upper left; sensitivity: lower right
//! below the curves' floor). The other figures put their legend beside the plot
//! (`style::legend_box`).

use super::style::{font, px, pxi, solid, Chart, Dash};
use super::{perr, PlotResult};
use plotters::prelude::*;

/// Draw one curve (split at non-finite points) with a legend entry `label`, through
/// every one of its points (data: measured or printed values).
pub(super) fn labelled_curve<'a, 'b: 'a, X, Y>(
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
    labelled_curve_with(chart, pts, c, dash, label, false)
}

fn labelled_curve_with<'a, 'b: 'a, X, Y>(
    chart: &mut Chart<'a, 'b, X, Y>,
    pts: Vec<(f64, f64)>,
    c: RGBColor,
    dash: Dash,
    label: &str,
    simplify: bool,
) -> PlotResult<()>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let style = solid(c, px(2));
    let mut first = true;
    for run in super::style::finite_runs(pts) {
        // one polyline (dashed: one element with its dash pattern); the legend entry
        // from an empty series
        super::style::draw_simplified(chart, &run, style, dash.pattern(), simplify)?;
        let ann = chart
            .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())
            .map_err(perr)?;
        if first && !label.is_empty() {
            ann.label(label).legend(move |(x, y)| match dash {
                Dash::Solid => legend_line(x, y, style).into_dyn(),
                Dash::Dashed => plotters::element::DashedPathElement::new(
                    vec![(x, y), (x + pxi(24), y)],
                    px(7),
                    px(5),
                    style,
                )
                .into_dyn(),
            });
        }
        first = false;
    }
    Ok(())
}

/// The legend box of the chart's labelled series at `pos`.
pub(super) fn legend<'a, 'b: 'a, X, Y>(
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
        .border_style(solid(BLACK, px(1)))
        .margin(px(10))
        .legend_area_size(px(30))
        .label_font(font(14))
        .draw()
        .map_err(perr)
}

/// A legend sample line of `style` starting at (x, y), 24 displayed px long.
pub(super) fn legend_line(x: i32, y: i32, style: ShapeStyle) -> PathElement<(i32, i32)> {
    PathElement::new(vec![(x, y), (x + pxi(24), y)], style)
}
