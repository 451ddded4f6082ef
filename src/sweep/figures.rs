//! SVG figures of the summaries (plotters, SVG backend): the feasibility map and the
//! Pareto front of each gyro.
//!
//! Font sizes are given to plotters, whose SVG backend writes 1/1.24 of them as the
//! `font-size` (so 16 here is 12.9 px on screen); every text of these figures is at least
//! 13 px on screen at 100 % zoom.

use super::maps::{FeasMap, MapCell, ParetoPoint};
use super::summary::axis_label;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

const FONT: &str = "sans-serif";
/// plotters font sizes (on screen: 1/1.24 of them): title, panel title, axis names,
/// tick labels and cell values, key.
const TITLE_PT: f64 = 24.0;
const PANEL_PT: f64 = 19.0;
const AXIS_PT: f64 = 18.0;
const TICK_PT: f64 = 17.0;
const CELL_PT: f64 = 19.0;
const KEY_PT: f64 = 17.0;

/// Fill of "not run yet" and of "errors" cells.
const NOT_RUN: RGBColor = RGBColor(225, 225, 225);
const ERROR_FILL: RGBColor = RGBColor(170, 140, 210);

/// Fill of a cell whose share `f` (0..=1) of specs is met: vermillion (none) through a
/// light yellow (half) to bluish green (all), light enough for black text everywhere.
pub(super) fn share_color(f: f64) -> RGBColor {
    let f = f.clamp(0.0, 1.0);
    let (a, b, t) = if f < 0.5 {
        ((235.0, 125.0, 95.0), (245.0, 228.0, 140.0), f / 0.5)
    } else {
        ((245.0, 228.0, 140.0), (95.0, 190.0, 150.0), (f - 0.5) / 0.5)
    };
    let mix = |x: f64, y: f64| (x + (y - x) * t).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Fill of a map cell.
fn cell_fill(c: &MapCell) -> RGBColor {
    if c.present == 0 {
        NOT_RUN
    } else if c.errors > 0 {
        ERROR_FILL
    } else {
        share_color(c.met as f64 / c.expected.max(1) as f64)
    }
}

/// Geometry of one panel of the feasibility figure, px: cell size and the margins
/// around the grid of cells.
#[derive(Debug, Clone, Copy)]
pub(super) struct Layout {
    pub(super) cw: i32,
    pub(super) ch: i32,
    pub(super) left: i32,
    pub(super) top: i32,
    pub(super) bottom: i32,
    pub(super) right: i32,
}

impl Layout {
    pub(super) fn of(nx: usize, ny: usize) -> Self {
        Layout {
            cw: (600 / nx.max(1)).clamp(72, 120) as i32,
            ch: (380 / ny.max(1)).clamp(46, 76) as i32,
            left: 120,
            top: 74,
            bottom: 78,
            right: 30,
        }
    }
    /// Width and height of one panel.
    fn panel(&self, nx: usize, ny: usize) -> (i32, i32) {
        (
            self.left + self.cw * nx as i32 + self.right,
            self.top + self.ch * ny as i32 + self.bottom,
        )
    }
    /// Top-left corner of cell (xi, yi) of the panel at x offset `ox`; the first y
    /// value is the bottom row.
    pub(super) fn cell(&self, ox: i32, ny: usize, xi: usize, yi: usize) -> (i32, i32) {
        (
            ox + self.left + self.cw * xi as i32,
            TITLE_H + self.top + self.ch * (ny - 1 - yi) as i32,
        )
    }
}

/// Height of the figure title band, px; and of the colour key band under the panels.
const TITLE_H: i32 = 44;
const KEY_H: i32 = 86;

fn style(pt: f64, pos: Pos) -> TextStyle<'static> {
    TextStyle::from((FONT, pt).into_font())
        .color(&BLACK)
        .pos(pos)
}

fn centred(pt: f64) -> TextStyle<'static> {
    style(pt, Pos::new(HPos::Center, VPos::Center))
}

fn left_top(pt: f64) -> TextStyle<'static> {
    style(pt, Pos::new(HPos::Left, VPos::Top))
}

pub(super) fn svg_feasibility(
    gyro: &str,
    xk: Option<&str>,
    yk: Option<&str>,
    maps: &[(String, FeasMap)],
) -> String {
    let nx = maps.first().map(|(_, m)| m.xs.len()).unwrap_or(1).max(1);
    let ny = maps.first().map(|(_, m)| m.ys.len()).unwrap_or(1).max(1);
    let lay = Layout::of(nx, ny);
    let (pw, ph) = lay.panel(nx, ny);
    let w = (pw * maps.len().max(1) as i32).max(760) as u32;
    let h = (TITLE_H + ph + KEY_H) as u32;
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, (w, h)).into_drawing_area();
        let _ = root.fill(&WHITE);
        let _ = root.draw(&Text::new(
            format!("{gyro}: feasibility (share of the specs of each cell met)"),
            (12, 10),
            left_top(TITLE_PT),
        ));
        for (k, (comp, m)) in maps.iter().enumerate() {
            draw_panel(&root, &lay, pw * k as i32, (xk, yk), comp, m);
        }
        draw_key(&root, TITLE_H + ph + 6, maps);
        let _ = root.present();
    }
    s
}

/// One compensator's map at x offset `ox`: cells with their values centred, tick labels
/// centred on the cells they name, axis names.
fn draw_panel(
    root: &DrawingArea<SVGBackend, Shift>,
    lay: &Layout,
    ox: i32,
    keys: (Option<&str>, Option<&str>),
    comp: &str,
    m: &FeasMap,
) {
    let (nx, ny) = (m.xs.len(), m.ys.len());
    let (gx0, gy0) = (ox + lay.left, TITLE_H + lay.top);
    let (gx1, gy1) = (gx0 + lay.cw * nx as i32, gy0 + lay.ch * ny as i32);
    let _ = root.draw(&Text::new(
        format!("compensator: {comp}"),
        ((gx0 + gx1) / 2, TITLE_H + 14),
        style(PANEL_PT, Pos::new(HPos::Center, VPos::Top)),
    ));
    for (yi, row) in m.cells.iter().enumerate() {
        for (xi, c) in row.iter().enumerate() {
            let (x0, y0) = lay.cell(ox, ny, xi, yi);
            let _ = root.draw(&Rectangle::new(
                [(x0 + 1, y0 + 1), (x0 + lay.cw - 1, y0 + lay.ch - 1)],
                cell_fill(c).filled(),
            ));
            let _ = root.draw(&Text::new(
                c.symbol(),
                (x0 + lay.cw / 2, y0 + lay.ch / 2),
                centred(CELL_PT),
            ));
        }
    }
    let _ = root.draw(&Rectangle::new(
        [(gx0, gy0), (gx1, gy1)],
        BLACK.stroke_width(1),
    ));
    for (xi, x) in m.xs.iter().enumerate() {
        let cx = gx0 + lay.cw * xi as i32 + lay.cw / 2;
        let _ = root.draw(&PathElement::new(vec![(cx, gy1), (cx, gy1 + 5)], BLACK));
        let _ = root.draw(&Text::new(
            axis_label(*x),
            (cx, gy1 + 8),
            style(TICK_PT, Pos::new(HPos::Center, VPos::Top)),
        ));
    }
    let _ = root.draw(&Text::new(
        keys.0.unwrap_or("(no swept requirement)").to_string(),
        ((gx0 + gx1) / 2, gy1 + 40),
        style(AXIS_PT, Pos::new(HPos::Center, VPos::Top)),
    ));
    if let Some(yk) = keys.1 {
        for (yi, y) in m.ys.iter().enumerate() {
            let (_, y0) = lay.cell(ox, ny, 0, yi);
            let cy = y0 + lay.ch / 2;
            let _ = root.draw(&PathElement::new(vec![(gx0 - 5, cy), (gx0, cy)], BLACK));
            let _ = root.draw(&Text::new(
                axis_label(*y),
                (gx0 - 8, cy),
                style(TICK_PT, Pos::new(HPos::Right, VPos::Center)),
            ));
        }
        let _ = root.draw(&Text::new(
            yk.to_string(),
            (gx0 - 8, gy0 - 10),
            style(AXIS_PT, Pos::new(HPos::Right, VPos::Bottom)),
        ));
    }
}

/// The colour key: a swatch per share of specs met (0, 25, 50, 75, 100 %), "not run
/// yet", "errors", and what the cell values mean.
fn draw_key(root: &DrawingArea<SVGBackend, Shift>, y: i32, maps: &[(String, FeasMap)]) {
    let expected = maps
        .first()
        .and_then(|(_, m)| m.cells.first()?.first().map(|c| c.expected))
        .unwrap_or(0);
    let (sw, sh) = (34, 20);
    let mut x = 16;
    let _ = root.draw(&Text::new(
        "key:",
        (x, y + sh / 2),
        style(KEY_PT, Pos::new(HPos::Left, VPos::Center)),
    ));
    x += 46;
    let items: Vec<(RGBColor, String)> = [0.0, 0.25, 0.5, 0.75, 1.0]
        .iter()
        .map(|&f| (share_color(f), format!("{:.0} %", 100.0 * f)))
        .chain([
            (NOT_RUN, "not run yet (·)".to_string()),
            (ERROR_FILL, "errors (!)".to_string()),
        ])
        .collect();
    for (c, label) in items {
        let _ = root.draw(&Rectangle::new([(x, y), (x + sw, y + sh)], c.filled()));
        let _ = root.draw(&Rectangle::new(
            [(x, y), (x + sw, y + sh)],
            BLACK.stroke_width(1),
        ));
        let _ = root.draw(&Text::new(
            label.clone(),
            (x + sw + 6, y + sh / 2),
            style(KEY_PT, Pos::new(HPos::Left, VPos::Center)),
        ));
        x += sw + 16 + (label.chars().count() as i32) * 8;
    }
    let cells = if expected > 1 {
        format!("; each cell holds {expected} specs (the other swept axes)")
    } else {
        String::new()
    };
    let _ = root.draw(&Text::new(
        format!("colour: share of the cell's specs met; ✓ all met, ✗ none, k/n: k of n met{cells}"),
        (16, y + sh + 14),
        left_top(KEY_PT),
    ));
}

pub(super) type Series = (String, Vec<ParetoPoint>, Vec<ParetoPoint>);

pub(super) fn svg_pareto(gyro: &str, series: &[Series]) -> String {
    let mut s = String::new();
    draw_pareto(&mut s, gyro, series);
    s
}

/// The decade (or 2-5 key point) label of a log-axis tick, percent.
fn pct_label(v: f64) -> String {
    super::summary::axis_label(Some(v))
}

pub(super) fn draw_pareto(s: &mut String, gyro: &str, series: &[Series]) {
    let full = SVGBackend::with_string(s, (900, 610)).into_drawing_area();
    let _ = full.fill(&WHITE);
    let (root, foot) = full.split_vertically(576);
    let pts: Vec<&ParetoPoint> = series.iter().flat_map(|(_, p, _)| p.iter()).collect();
    let caption = format!("{gyro}: met designs and Pareto front");
    if pts.is_empty() {
        let _ = root.draw(&Text::new(
            format!("{caption}: no met design"),
            (20, 20),
            left_top(TITLE_PT),
        ));
        let _ = full.present();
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
        .caption(caption, (FONT, TITLE_PT))
        .margin(14)
        .x_label_area_size(58)
        .y_label_area_size(84)
        .build_cartesian_2d(x0..x1, (y0..y1).log_scale());
    let Ok(mut chart) = chart else {
        let _ = full.present();
        return;
    };
    let _ = chart
        .configure_mesh()
        .x_desc("bandwidth (-3 dB, main channel), Hz")
        .y_desc("cross error at 20 Hz, % (log)")
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| pct_label(*v))
        .label_style((FONT, TICK_PT))
        .axis_desc_style((FONT, AXIS_PT))
        .light_line_style(RGBColor(238, 238, 238))
        .draw();
    // Okabe-Ito, as the report figures.
    let colors = [
        RGBColor(0, 114, 178),
        RGBColor(213, 94, 0),
        RGBColor(0, 158, 115),
        RGBColor(204, 121, 167),
    ];
    for (k, (label, all, front)) in series.iter().enumerate() {
        let col = colors[k % colors.len()];
        let _ = chart.draw_series(
            all.iter()
                .map(|p| Circle::new((p.bw, p.cross.max(1e-6)), 3, col.mix(0.35).filled())),
        );
        if let Ok(a) = chart.draw_series(LineSeries::new(
            front.iter().map(|p| (p.bw, p.cross.max(1e-6))),
            col.stroke_width(2),
        )) {
            a.label(format!("front, compensator: {label}"))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], col.stroke_width(2))
                });
        }
        let _ = chart.draw_series(
            front
                .iter()
                .map(|p| Circle::new((p.bw, p.cross.max(1e-6)), 5, col.filled())),
        );
    }
    let _ = chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FONT, KEY_PT))
        .position(SeriesLabelPosition::UpperLeft)
        .draw();
    let _ = foot.draw(&Text::new(
        "small light dots: every met design; large dots joined: the Pareto front".to_string(),
        (98, 4),
        left_top(KEY_PT),
    ));
    let _ = full.present();
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map() -> FeasMap {
        let cell = |met, present, errors| MapCell {
            expected: 4,
            present,
            met,
            errors,
        };
        FeasMap {
            xs: vec![Some(25.0), Some(50.0), Some(100.0)],
            ys: vec![Some(1.0), Some(4.0)],
            cells: vec![
                vec![cell(4, 4, 0), cell(2, 4, 0), cell(0, 4, 0)],
                vec![cell(0, 0, 0), cell(1, 4, 1), cell(3, 3, 0)],
            ],
        }
    }

    fn num(n: roxmltree::Node, a: &str) -> f64 {
        n.attribute(a).unwrap().parse().unwrap()
    }

    /// Every cell value is centred in its cell, every tick label on its cell's centre
    /// line, and no text is below 12.5 px on screen.
    #[test]
    fn feasibility_labels_are_centred_and_legible() {
        let maps = vec![("none".to_string(), map()), ("order 2".to_string(), map())];
        let svg = svg_feasibility("MG-4", Some("bandwidth_hz"), Some("cross_error_pct"), &maps);
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let lay = Layout::of(3, 2);
        let texts: Vec<(String, roxmltree::Node)> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .map(|n| (n.text().unwrap_or("").trim().to_string(), n))
            .collect();
        for (_, n) in &texts {
            assert!(
                num(*n, "font-size") >= 12.5,
                "{:?}",
                n.attribute("font-size")
            );
        }
        let (pw, _) = lay.panel(3, 2);
        for (k, (_, m)) in maps.iter().enumerate() {
            for (yi, row) in m.cells.iter().enumerate() {
                for (xi, c) in row.iter().enumerate() {
                    let (x0, y0) = lay.cell(pw * k as i32, 2, xi, yi);
                    let (cx, cy) = ((x0 + lay.cw / 2) as f64, (y0 + lay.ch / 2) as f64);
                    let hit = texts.iter().find(|(t, n)| {
                        *t == c.symbol()
                            && (num(*n, "x") - cx).abs() < 0.5
                            && (num(*n, "y") - cy).abs() < 0.5
                    });
                    let (_, n) = hit.unwrap_or_else(|| panic!("cell ({xi}, {yi}) of map {k}"));
                    assert_eq!(n.attribute("text-anchor"), Some("middle"));
                }
            }
            for (xi, x) in m.xs.iter().enumerate() {
                let (x0, _) = lay.cell(pw * k as i32, 2, xi, 0);
                let cx = (x0 + lay.cw / 2) as f64;
                assert!(
                    texts.iter().any(|(t, n)| *t == axis_label(*x)
                        && (num(*n, "x") - cx).abs() < 0.5
                        && n.attribute("text-anchor") == Some("middle")),
                    "x tick {xi}"
                );
            }
            for (yi, y) in m.ys.iter().enumerate() {
                let (_, y0) = lay.cell(pw * k as i32, 2, 0, yi);
                let cy = (y0 + lay.ch / 2) as f64;
                assert!(
                    texts
                        .iter()
                        .any(|(t, n)| *t == axis_label(*y) && (num(*n, "y") - cy).abs() < 0.5),
                    "y tick {yi}"
                );
            }
        }
        // The colour key names every fill used.
        for label in ["0 %", "50 %", "100 %", "not run yet (·)", "errors (!)"] {
            assert!(texts.iter().any(|(t, _)| t == label), "key {label}");
        }
    }

    /// Every text of the Pareto figure is at least 12.5 px on screen.
    #[test]
    fn pareto_text_is_legible() {
        let pt = |i: usize, bw: f64, cross: f64| ParetoPoint {
            bw,
            above: false,
            cross,
            id: format!("{i}-x"),
            ..ParetoPoint::default()
        };
        let all = vec![pt(0, 30.0, 2.0), pt(1, 60.0, 3.0), pt(2, 50.0, 5.0)];
        let front = vec![all[0].clone(), all[1].clone()];
        let svg = svg_pareto("MG-4", &[("none".into(), all, front)]);
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let sizes: Vec<f64> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .map(|n| num(n, "font-size"))
            .collect();
        assert!(sizes.len() > 8);
        assert!(sizes.iter().all(|&s| s >= 12.5), "{sizes:?}");
    }

    #[test]
    fn share_colors_run_from_vermillion_to_green() {
        assert_eq!(share_color(0.0), RGBColor(235, 125, 95));
        assert_eq!(share_color(0.5), RGBColor(245, 228, 140));
        assert_eq!(share_color(1.0), RGBColor(95, 190, 150));
        assert_eq!(share_color(2.0), share_color(1.0));
    }
}
