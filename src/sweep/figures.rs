//! SVG figures of the summaries (plotters, SVG backend): the feasibility map and the
//! Pareto front of each gyro.

use super::maps::{FeasMap, ParetoPoint};
use super::summary::axis_label;

pub(super) fn svg_feasibility(
    gyro: &str,
    xk: Option<&str>,
    yk: Option<&str>,
    maps: &[(String, FeasMap)],
) -> String {
    use plotters::prelude::*;
    let nx = maps.first().map(|(_, m)| m.xs.len()).unwrap_or(1).max(1);
    let ny = maps.first().map(|(_, m)| m.ys.len()).unwrap_or(1).max(1);
    let cw = (520 / nx).clamp(40, 90) as i32;
    let ch = (360 / ny).clamp(28, 60) as i32;
    let (left, top, bottom, right) = (90i32, 60i32, 60i32, 20i32);
    let pw = left + cw * nx as i32 + right;
    let ph = top + ch * ny as i32 + bottom;
    let w = (pw * maps.len().max(1) as i32) as u32;
    let h = ph as u32 + 30;
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, (w, h)).into_drawing_area();
        let _ = root.fill(&WHITE);
        let title = TextStyle::from(("sans-serif", 18).into_font()).color(&BLACK);
        let text = TextStyle::from(("sans-serif", 12).into_font()).color(&BLACK);
        let small = TextStyle::from(("sans-serif", 11).into_font()).color(&BLACK);
        let centered = text.clone().pos(plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Center,
            plotters::style::text_anchor::VPos::Center,
        ));
        let _ = root.draw(&Text::new(
            format!("{gyro}: feasibility (share of specs met)"),
            (10, 8),
            title.clone(),
        ));
        for (k, (comp, m)) in maps.iter().enumerate() {
            let ox = pw * k as i32;
            let oy = 30;
            let _ = root.draw(&Text::new(
                format!("compensator: {comp}"),
                (ox + left, oy + 8),
                text.clone(),
            ));
            for (yi, row) in m.cells.iter().enumerate() {
                for (xi, c) in row.iter().enumerate() {
                    let x0 = ox + left + cw * xi as i32;
                    // y grows upwards: first value at the bottom.
                    let y0 = oy + top + ch * (ny - 1 - yi) as i32;
                    let fill = if c.present == 0 {
                        RGBColor(230, 230, 230)
                    } else if c.errors > 0 {
                        RGBColor(160, 120, 200)
                    } else {
                        let f = c.met as f64 / c.expected.max(1) as f64;
                        // red (none) -> amber -> green (all)
                        let r = (220.0 - 170.0 * f) as u8;
                        let g = (80.0 + 110.0 * f) as u8;
                        RGBColor(r, g, 80)
                    };
                    let _ = root.draw(&Rectangle::new(
                        [(x0, y0), (x0 + cw - 2, y0 + ch - 2)],
                        fill.filled(),
                    ));
                    let _ = root.draw(&Text::new(
                        c.symbol(),
                        (x0 + cw / 2 - 1, y0 + ch / 2 - 1),
                        centered.clone(),
                    ));
                }
            }
            for (xi, x) in m.xs.iter().enumerate() {
                let _ = root.draw(&Text::new(
                    axis_label(*x),
                    (
                        ox + left + cw * xi as i32 + 4,
                        oy + top + ch * ny as i32 + 6,
                    ),
                    small.clone(),
                ));
            }
            if yk.is_some() {
                for (yi, y) in m.ys.iter().enumerate() {
                    let _ = root.draw(&Text::new(
                        axis_label(*y),
                        (ox + 30, oy + top + ch * (ny - 1 - yi) as i32 + ch / 2 - 6),
                        small.clone(),
                    ));
                }
            }
            let _ = root.draw(&Text::new(
                format!("{} →", xk.unwrap_or("(no swept requirement)")),
                (ox + left, oy + top + ch * ny as i32 + 26),
                text.clone(),
            ));
            if let Some(yk) = yk {
                let _ = root.draw(&Text::new(
                    format!("↑ {yk}"),
                    (ox + 4, oy + top - 20),
                    text.clone(),
                ));
            }
        }
        let _ = root.present();
    }
    s
}

pub(super) type Series = (String, Vec<ParetoPoint>, Vec<ParetoPoint>);

pub(super) fn svg_pareto(gyro: &str, series: &[Series]) -> String {
    let mut s = String::new();
    draw_pareto(&mut s, gyro, series);
    s
}

pub(super) fn draw_pareto(s: &mut String, gyro: &str, series: &[Series]) {
    use plotters::prelude::*;
    {
        let root = SVGBackend::with_string(s, (720, 480)).into_drawing_area();
        let _ = root.fill(&WHITE);
        let pts: Vec<&ParetoPoint> = series.iter().flat_map(|(_, p, _)| p.iter()).collect();
        let caption = format!("{gyro}: met designs and Pareto front");
        if pts.is_empty() {
            let _ = root.draw(&Text::new(
                format!("{caption}: no met design"),
                (20, 20),
                ("sans-serif", 18).into_font(),
            ));
            let _ = root.present();
            return;
        }
        let (mut x0, mut x1) = (f64::INFINITY, f64::NEG_INFINITY);
        let (mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY);
        for p in &pts {
            x0 = x0.min(p.bw);
            x1 = x1.max(p.bw);
            let c = p.cross.max(1e-6);
            y0 = y0.min(c);
            y1 = y1.max(c);
        }
        let dx = ((x1 - x0) * 0.05).max(x1.abs() * 0.02).max(1e-9);
        let (x0, x1) = (x0 - dx, x1 + dx);
        let (y0, y1) = (y0 / 1.5, y1 * 6.0); // room for the legend above the points
        let chart = ChartBuilder::on(&root)
            .caption(caption, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, (y0..y1).log_scale());
        let Ok(mut chart) = chart else {
            let _ = root.present();
            return;
        };
        let _ = chart
            .configure_mesh()
            .x_desc("bandwidth (-3 dB, main channel), Hz")
            .y_desc("cross error at 20 Hz, % (log)")
            .draw();
        let colors = [
            RGBColor(31, 119, 180),
            RGBColor(214, 39, 40),
            RGBColor(44, 160, 44),
            RGBColor(148, 103, 189),
        ];
        for (k, (label, all, front)) in series.iter().enumerate() {
            let col = colors[k % colors.len()];
            let _ =
                chart
                    .draw_series(all.iter().map(|p| {
                        Circle::new((p.bw, p.cross.max(1e-6)), 2, col.mix(0.35).filled())
                    }));
            if let Ok(a) = chart.draw_series(LineSeries::new(
                front.iter().map(|p| (p.bw, p.cross.max(1e-6))),
                col.stroke_width(2),
            )) {
                a.label(format!("compensator: {label}"))
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], col.stroke_width(2))
                    });
            }
            let _ = chart.draw_series(
                front
                    .iter()
                    .map(|p| Circle::new((p.bw, p.cross.max(1e-6)), 4, col.filled())),
            );
        }
        let _ = chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperLeft)
            .draw();
        let _ = root.present();
    }
}
