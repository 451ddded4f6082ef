//! Sensitivity figure of the coupled 2×2 loop: σ_max of the output sensitivity S, of the
//! complementary sensitivity T and of (S − T)/2 (whose peak is 1/α, the balanced disk
//! margin) vs frequency in dB, with the verifier's peaks marked, the requirements on the
//! peaks drawn when stated, and the disk margin (α, gain and phase margin) annotated.
//!
//! The curves use the closed form of docs/model.md: with identical channels the 2×2 loop
//! is normal, and σ_max f(L)(jω) = max(|f(L_c(jω))|, |f(L_c(−jω))|) of the complex loop
//! L_c = Q/(s(H + jAs)), f = 1/(1 + L), L/(1 + L) or (1 − L)/(2(1 + L)). The peaks and the
//! disk margin are the verifier's ([`verify::robustness`]).

use super::axes::decade_label;
use super::grid::{db, grid_hz};
use super::inner_legend::{labelled_sampled_curve, legend};
use super::style::{px, solid, svg_of, Chart, Dash, FONT};
use super::{perr, PlotResult, Trace, WIDTH};
use crate::model::RateSensor;
use crate::spec::Requirement;
use crate::spec::Requirements;
use crate::util::fmt::{fixed, sig};
use crate::verify::{self, Robustness};
use num_complex::Complex64;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::f64::consts::TAU;

/// Lowest gain drawn, dB (S falls as 40 dB/decade towards DC).
const SENS_FLOOR_DB: f64 = -60.0;
const FIG_H: u32 = 660;
const TEXT_H: u32 = 120;

type SensChart<'a, 'b> = Chart<'a, 'b, LogCoord<f64>, RangedCoordf64>;

/// σ_max of S, T and (S − T)/2 of the 2×2 loop at f Hz (f > 0), dB: the larger of the
/// complex loop's values at +f and −f.
pub fn sigma_max_db(rs: &RateSensor, f_hz: f64) -> [f64; 3] {
    let mut out = [f64::NEG_INFINITY; 3];
    for sign in [-1.0, 1.0] {
        let l = rs.complex_loop(Complex64::new(0.0, sign * TAU * f_hz));
        let v = [
            (1.0 + l).inv().norm(),
            (l / (1.0 + l)).norm(),
            ((1.0 - l) / (2.0 * (1.0 + l))).norm(),
        ];
        for k in 0..3 {
            out[k] = out[k].max(db(v[k]));
        }
    }
    out
}

/// Frequency grid, Hz: the verifier's search ranges with clusters at the lightly damped
/// closed-loop poles.
fn sens_grid_hz(loops: &[&RateSensor]) -> Vec<f64> {
    let mut roots = Vec::new();
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for rs in loops {
        roots.extend(rs.characteristic_poly().roots());
        let (a, b) = verify::search_range_rad_s(rs);
        lo = lo.min(a / TAU);
        hi = hi.max(b / TAU);
    }
    grid_hz(lo.max(1e-3), hi.min(1e6), 1500, &roots)
}

/// The curves of [`sigma_max_db`] on the grid `f`, clipped at the floor (NaN below).
fn sigma_curves(rs: &RateSensor, f: &[f64]) -> [Vec<(f64, f64)>; 3] {
    let mut c: [Vec<(f64, f64)>; 3] = Default::default();
    for &fh in f {
        let v = sigma_max_db(rs, fh);
        for k in 0..3 {
            let y = if v[k] >= SENS_FLOOR_DB {
                v[k]
            } else {
                f64::NAN
            };
            c[k].push((fh, y));
        }
    }
    c
}

/// The grid and axes of the figure: decades from 0.1 Hz (or the grid's start) to a decade
/// above the highest peak, and dB up to above the highest peak or limit. (grid, lowest and
/// highest frequency, top of the dB axis).
fn axes(f: Vec<f64>, rob: &[Robustness], req: Option<&Requirements>) -> (Vec<f64>, f64, f64, f64) {
    let fpk = rob
        .iter()
        .flat_map(|r| {
            [
                r.sensitivity.freq_hz,
                r.complementary.freq_hz,
                r.disk.freq_hz,
            ]
        })
        .map(f64::abs)
        .fold(1.0f64, f64::max);
    let flo = f[0].max(0.1);
    let fhi = f[f.len() - 1]
        .min(10f64.powf((10.0 * fpk).log10().ceil()))
        .max(10.0 * flo);
    let f: Vec<f64> = f.into_iter().filter(|&x| x >= flo && x <= fhi).collect();
    let top = rob
        .iter()
        .flat_map(|r| [r.sensitivity.peak_db, r.complementary.peak_db])
        .chain(req.and_then(|r| r.limit(Requirement::SensitivityPeakDb)))
        .chain(req.and_then(|r| r.limit(Requirement::ComplementaryPeakDb)))
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max);
    let ytop = (top / 5.0).ceil() * 5.0 + 10.0;
    (f, flo, fhi, ytop)
}

/// σ_max of S (solid), T (dashed) and (S − T)/2 (thin) of every distinct loop of
/// `traces` vs frequency, with the verifier's peaks (S: triangle, T: diamond, disk:
/// circle), the requirements on the S and T peaks of `req` (red, when stated) and the
/// disk margins listed under the chart.
pub fn sensitivity_svg(traces: &[Trace], req: Option<&Requirements>) -> PlotResult<String> {
    let mut loops: Vec<(usize, &RateSensor)> = Vec::new();
    for (i, t) in traces.iter().enumerate() {
        if !loops.iter().any(|(_, r)| *r == t.rs) {
            loops.push((i, t.rs));
        }
    }
    let rob: Vec<Robustness> = loops
        .iter()
        .map(|(_, rs)| verify::robustness(rs, &verify::closed_loop_poles(rs)))
        .collect();
    let rss: Vec<&RateSensor> = loops.iter().map(|l| l.1).collect();
    let f = sens_grid_hz(&rss);
    let (f, flo, fhi, ytop) = axes(f, &rob, req);
    svg_of((WIDTH, FIG_H), |root| {
        let (upper, lower) = root.split_vertically(px(FIG_H - TEXT_H));
        let mut ch = ChartBuilder::on(&upper)
            .caption(
                "Sensitivity of the 2x2 loop: sigma_max of S, T and (S - T)/2",
                (FONT, px(18)),
            )
            .margin(px(12))
            .x_label_area_size(px(44))
            .y_label_area_size(px(64))
            .build_cartesian_2d((flo..fhi).log_scale(), SENS_FLOOR_DB..ytop)
            .map_err(perr)?;
        ch.configure_mesh()
            .x_desc("frequency, Hz")
            .y_desc("sigma_max, dB")
            .x_label_formatter(&|v| decade_label(*v))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .label_style((FONT, px(14)))
            .axis_desc_style((FONT, px(15)))
            .light_line_style(solid(RGBColor(238, 238, 238), px(1)))
            .bold_line_style(solid(RGBColor(212, 212, 212), px(1)))
            .axis_style(solid(BLACK, px(1)))
            .set_all_tick_mark_size(px(5))
            .draw()
            .map_err(perr)?;
        requirement_lines(&mut ch, req, (flo, fhi))?;
        let mut notes = Vec::new();
        for (k, &(i, rs)) in loops.iter().enumerate() {
            let c = traces[i].role.color();
            let [s, t, d] = sigma_curves(rs, &f);
            let label = &traces[i].label;
            labelled_sampled_curve(&mut ch, s, c, Dash::Solid, &format!("S, {label}"))?;
            labelled_sampled_curve(&mut ch, t, c, Dash::Dashed, &format!("T, {label}"))?;
            for run in super::style::finite_runs(d) {
                ch.draw_series(LineSeries::new(run, solid(c.mix(0.6), px(1))))
                    .map_err(perr)?;
            }
            peak_marks(&mut ch, &rob[k], c)?;
            notes.extend(note_of(label, &rob[k], c));
        }
        legend(&mut ch, SeriesLabelPosition::LowerRight)?;
        let mut y = px(8) as i32;
        for line in [
            "thin: sigma_max (S - T)/2, whose peak is 1/alpha (balanced disk margin alpha); \
             marks at the verifier's peaks: triangle S, diamond T, circle disk"
                .to_string(),
        ]
        .into_iter()
        .map(|s| (RGBColor(60, 60, 60), s))
        .chain(notes)
        {
            lower
                .draw(&Text::new(
                    line.1,
                    (px(16) as i32, y),
                    (FONT, px(13)).into_font().color(&line.0),
                ))
                .map_err(perr)?;
            y += px(19) as i32;
        }
        Ok(())
    })
}

/// "Hz" of a verifier frequency, with the half of the complex loop it lies on.
fn at_hz(f_hz: f64) -> String {
    let half = if f_hz < 0.0 {
        ", negative half of L_c"
    } else {
        ""
    };
    format!("{} Hz{half}", sig(f_hz.abs(), 4))
}

/// The lines listing the verifier's peaks and disk margin of one loop.
fn note_of(label: &str, r: &Robustness, c: RGBColor) -> Vec<(RGBColor, String)> {
    let gm = match r.disk.gain_margin_db {
        Some(g) => format!("±{} dB", fixed(g, 2)),
        None => "any gain increase".into(),
    };
    vec![
        (
            c,
            format!(
                "{label}: peak S {} dB at {}, peak T {} dB at {}",
                fixed(r.sensitivity.peak_db, 2),
                at_hz(r.sensitivity.freq_hz),
                fixed(r.complementary.peak_db, 2),
                at_hz(r.complementary.freq_hz)
            ),
        ),
        (
            c,
            format!(
                "{label}: disk margin alpha = {} ({gm}, ±{} deg) at {}",
                fixed(r.disk.alpha, 3),
                fixed(r.disk.phase_margin_deg, 1),
                at_hz(r.disk.freq_hz)
            ),
        ),
    ]
}

/// Markers at the verifier's peaks of S, T and (S − T)/2 (the latter at 20 log10(1/α)).
fn peak_marks(ch: &mut SensChart, r: &Robustness, c: RGBColor) -> PlotResult<()> {
    let s = (r.sensitivity.freq_hz.abs(), r.sensitivity.peak_db);
    let t = (r.complementary.freq_hz.abs(), r.complementary.peak_db);
    ch.draw_series(std::iter::once(TriangleMarker::new(
        s,
        px(7),
        solid(c, px(2)),
    )))
    .map_err(perr)?;
    let d = px(6) as i32;
    ch.draw_series(std::iter::once(
        EmptyElement::at(t) + Polygon::new(vec![(0, -d), (d, 0), (0, d), (-d, 0)], solid(c, px(2))),
    ))
    .map_err(perr)?;
    if r.disk.alpha > 0.0 {
        let p = (r.disk.freq_hz.abs(), db(1.0 / r.disk.alpha));
        ch.draw_series(std::iter::once(Circle::new(p, px(5), solid(c, px(2)))))
            .map_err(perr)?;
    }
    Ok(())
}

/// Red horizontal limits of the stated peak requirements: S solid, T dashed.
fn requirement_lines(
    ch: &mut SensChart,
    req: Option<&Requirements>,
    f: (f64, f64),
) -> PlotResult<()> {
    let red = RGBColor(200, 0, 0);
    let Some(r) = req else { return Ok(()) };
    if let Some(l) = r.limit(Requirement::SensitivityPeakDb) {
        ch.draw_series(LineSeries::new(vec![(f.0, l), (f.1, l)], solid(red, px(2))))
            .map_err(perr)?
            .label(format!("requirement: peak S <= {} dB", fixed(l, 1)))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + px(24) as i32, y)], solid(red, px(2)))
            });
    }
    if let Some(l) = r.limit(Requirement::ComplementaryPeakDb) {
        ch.draw_series(DashedLineSeries::new(
            vec![(f.0, l), (f.1, l)],
            px(7),
            px(5),
            solid(red, px(2)),
        ))
        .map_err(perr)?
        .label(format!("requirement: peak T <= {} dB", fixed(l, 1)))
        .legend(move |(x, y)| {
            plotters::element::DashedPathElement::new(
                vec![(x, y), (x + px(24) as i32, y)],
                px(7),
                px(5),
                solid(red, px(2)),
            )
        });
    }
    Ok(())
}
