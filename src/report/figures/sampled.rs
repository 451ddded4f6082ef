//! The loop-at-a-time loop L_x of a sampled design beside its analog loop: gain (dB) and
//! phase (deg) up to the Nyquist frequency, where a labelled vertical line ends the axis;
//! the analog loop dashed in its own colour, the sampled loop (hold, controller in z,
//! delay) solid, each gain crossover marked with the verifier's phase margin and each
//! phase crossover with its gain margin.

use super::axes::{ceil_to, finite_extent, floor_to};
use super::grid::{db, grid_hz, requirement_freqs_hz, wrap_window_deg, wrapped_runs};
use super::margin::{
    draw_marks, first_gain_crossing, level, margin_marks, mark_line, panel_chart, phase_chart,
    quarter_turns, requirement_level, to_pixels, BodeChart, MarginMark, MarkPanel,
};
use super::style::{
    figure_width, font, legend_box, legend_height, px, pxi, role_curve, role_entry, solid, svg_of,
    Dash, Entry, Sample, FONT, LEGEND_GAP, NOTE_FONT, TWO_PANEL_H,
};
use super::svg_canvas::SvgCanvas;
use super::{perr, PlotResult, Role, WIDTH};
use crate::report::crossing::{gain_crossing_name, pm_unsigned_deg};
use crate::spec::{Requirement, Requirements};
use crate::util::fmt::{fixed, sig, sig_trimmed};
use crate::verify::sampled::SampledLoop;
use crate::verify::Margins;
use num_complex::Complex64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::f64::consts::TAU;

/// Points of the figure's frequency grid (log-spaced, plus clusters at the nutation).
const POINTS: usize = 1200;

/// L_x of the analog loop and of the sampled loop on one frequency grid.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledCurves {
    /// Ascending, Hz, from `lo_hz` to the Nyquist frequency (the last point, exactly).
    pub freq_hz: Vec<f64>,
    /// L_x(jω) of the analog loop.
    pub analog: Vec<Complex64>,
    /// L_x(e^(jωTs)) of the sampled loop, the response its margins are taken on
    /// ([`SampledLoop::at`]).
    pub sampled: Vec<Complex64>,
}

/// The curves of the figure of `l` from `lo_hz` up to Nyquist.
pub fn sampled_curves(l: &SampledLoop, lo_hz: f64) -> SampledCurves {
    let nyq_hz = l.sampling.nyquist_hz();
    let roots = l.rs.loop_at_a_time_tf().1.roots();
    let mut freq_hz: Vec<f64> = grid_hz(lo_hz, nyq_hz, POINTS, &roots)
        .into_iter()
        .filter(|&f| f < nyq_hz * (1.0 - 1e-9))
        .collect();
    freq_hz.push(nyq_hz);
    let analog = freq_hz
        .iter()
        .map(|&f| l.rs.loop_at_a_time(Complex64::new(0.0, TAU * f)))
        .collect();
    let sampled = freq_hz
        .iter()
        .map(|&f| {
            // Nyquist exactly as the verifier takes it (z = -1)
            let w = if f == nyq_hz {
                l.nyquist_rad_s()
            } else {
                TAU * f
            };
            l.at(w).loop_at_a_time
        })
        .collect();
    SampledCurves {
        freq_hz,
        analog,
        sampled,
    }
}

/// The lower end of the figure's frequency axis, Hz: the other figures' (the decade at
/// or below half the lowest requirement frequency, 0.1 Hz at most).
pub fn sampled_lo_hz(req: Option<&Requirements>) -> f64 {
    let f_lo = requirement_freqs_hz(req)
        .iter()
        .fold(0.2f64, |a, &b| a.min(b))
        / 2.0;
    10f64.powf(f_lo.max(1e-6).log10().floor()) * (1.0 - 1e-9)
}

/// What the figure draws beside the loop: its sampling and both loops' margins.
pub struct SampledFigure<'a> {
    pub l: &'a SampledLoop,
    /// The analog loop's loop-at-a-time margins (the verifier's).
    pub analog: &'a Margins,
    /// The sampled loop's loop-at-a-time margins (`verify_sampled`'s).
    pub sampled: &'a Margins,
    /// "2000 Hz, 1 sample delay, tustin".
    pub sampling_text: String,
    pub req: Option<&'a Requirements>,
}

/// Index of the analog and the sampled loop in the marks.
const ANALOG: usize = 0;
const SAMPLED: usize = 1;

fn role_of(trace: usize) -> Role {
    if trace == ANALOG {
        Role::Analog
    } else {
        Role::Design
    }
}

fn dash_of(trace: usize) -> Dash {
    if trace == ANALOG {
        Dash::Dashed
    } else {
        Dash::Solid
    }
}

/// "analog loop: GM = 12.3 dB (at 84 Hz), PM = 45.1 deg (at 38 Hz)".
fn title_line(name: &str, m: &Margins) -> String {
    let gm = match (m.gain_margin_db, m.gain_margin_hz) {
        (Some(g), Some(f)) => format!("GM = {} dB (at {} Hz)", fixed(g, 2), sig(f, 4)),
        _ => "GM unlimited (no phase crossover)".into(),
    };
    let pm = match (m.phase_margin_deg, m.phase_margin_hz) {
        (Some(p), Some(f)) => format!("PM = {} deg (at {} Hz)", fixed(p, 1), sig(f, 4)),
        _ => "PM unlimited (no gain crossover)".into(),
    };
    format!("{name}: {gm}, {pm}")
}

/// Gain (dB) and phase (deg, any branch) of a response.
fn gain_phase(v: &[Complex64]) -> (Vec<f64>, Vec<f64>) {
    v.iter()
        .map(|z| (db(z.norm()), z.arg().to_degrees()))
        .unzip()
}

/// The figure `sampled.svg` ([`SampledFigure`]).
pub fn sampled_svg(fig: &SampledFigure) -> PlotResult<String> {
    let lo = sampled_lo_hz(fig.req);
    let c = sampled_curves(fig.l, lo);
    let nyq = fig.l.sampling.nyquist_hz();
    let resp = [gain_phase(&c.analog), gain_phase(&c.sampled)];
    let marks: Vec<MarginMark> = margin_marks(&[(ANALOG, fig.analog), (SAMPLED, fig.sampled)])
        .into_iter()
        .filter(|m| m.freq_hz <= nyq * (1.0 + 1e-9))
        .collect();
    let names = [
        "analog loop".to_string(),
        format!("sampled loop ({})", fig.sampling_text),
    ];
    let gm_req = fig.req.and_then(|r| r.limit(Requirement::GainMarginDb));
    let pm_req = fig.req.and_then(|r| r.limit(Requirement::PhaseMarginDeg));
    let mut entries: Vec<Entry> = vec![(
        "0 dB and -180 deg (references)".into(),
        Sample::Line(solid(Role::Reference.color(), px(1)), Dash::Dashed),
    )];
    for (i, n) in names.iter().enumerate() {
        entries.push(role_entry(format!("L_x, {n}"), role_of(i), dash_of(i)));
    }
    entries.push((
        format!(
            "Nyquist frequency {} Hz (end of the axis)",
            sig_trimmed(nyq, 6)
        ),
        Sample::Line(solid(BLACK, px(2)), Dash::Solid),
    ));
    let red = Role::Requirement.color();
    if let Some(g) = gm_req {
        entries.push((
            format!("requirement GM >= {} dB", fixed(g, 1)),
            Sample::Line(solid(red, px(2)), Dash::Dashed),
        ));
    }
    if let Some(p) = pm_req {
        entries.push((
            format!("requirement PM >= {} deg", fixed(p, 1)),
            Sample::Line(solid(red, px(2)), Dash::Dashed),
        ));
    }
    let width = figure_width(&entries);
    let title_h = 16 + 22 * 2;
    let panel_h = (TWO_PANEL_H - title_h) / 2;
    svg_of((width, TWO_PANEL_H), |root| {
        let (title, body) = root.split_vertically(px(title_h));
        for (k, m) in [fig.analog, fig.sampled].into_iter().enumerate() {
            title
                .draw(&Text::new(
                    title_line(&names[k], m),
                    (px(WIDTH / 2) as i32, pxi(8 + 22 * k as i32)),
                    font(16)
                        .into_font()
                        .color(&role_of(k).color())
                        .pos(Pos::new(HPos::Center, VPos::Top)),
                ))
                .map_err(perr)?;
        }
        let (plots, side) = body.split_horizontally(px(WIDTH));
        let (top, bottom) = plots.split_vertically(px(panel_h));
        let p = Panels {
            f: &c.freq_hz,
            resp: &resp,
            marks: &marks,
            range: (lo, nyq),
            gm_req,
            pm_req,
            gyro: &fig.l.rs.gyro,
        };
        gain_panel(&top, &p)?;
        phase_panel(&bottom, &p)?;
        legend_box(&side, (LEGEND_GAP as i32, 10), &entries)?;
        let list_top = 10 + legend_height(entries.len()) as i32 + 24;
        side_list(&side, list_top, &names, &marks, &fig.l.rs.gyro)
    })
}

/// What both panels draw.
struct Panels<'p> {
    f: &'p [f64],
    /// (gain dB, phase deg) of the analog and the sampled loop.
    resp: &'p [(Vec<f64>, Vec<f64>); 2],
    marks: &'p [MarginMark],
    range: (f64, f64),
    gm_req: Option<f64>,
    pm_req: Option<f64>,
    gyro: &'p crate::model::Gyro,
}

/// The vertical line at Nyquist over the panel's `y` range, labelled at the top.
fn nyquist_line(ch: &mut BodeChart, p: &Panels, y: (f64, f64), label: bool) -> PlotResult<()> {
    let f = p.range.1;
    ch.draw_series(LineSeries::new(
        vec![(f, y.0), (f, y.1)],
        solid(BLACK, px(2)),
    ))
    .map_err(perr)?;
    if label {
        let style = font(13)
            .into_font()
            .color(&BLACK)
            .pos(Pos::new(HPos::Right, VPos::Top));
        ch.draw_series(std::iter::once(
            EmptyElement::at((f, y.1))
                + Text::new(
                    format!("Nyquist {} Hz", sig_trimmed(f, 6)),
                    (-pxi(6), pxi(4)),
                    style,
                ),
        ))
        .map_err(perr)?;
    }
    Ok(())
}

/// Upper panel: |L_x| in dB, the 0 dB line, gain margins as segments from 0 dB.
fn gain_panel(area: &DrawingArea<SvgCanvas, Shift>, p: &Panels) -> PlotResult<()> {
    let (gmin, gmax) = finite_extent(p.resp.iter().flat_map(|r| r.0.iter().copied()));
    let ymin = floor_to(gmin.max(-120.0), 20.0).min(-40.0);
    let ymax = ceil_to(gmax.min(120.0), 20.0).max(40.0);
    let mut ch = panel_chart(area, p.range, (ymin, ymax), "gain of L_x, dB", 9, 1.0)?;
    level(&mut ch, p.range, 0.0)?;
    let mut curves = vec![vec![(p.range.0, 0.0), (p.range.1, 0.0)]];
    curves.extend(
        p.marks
            .iter()
            .map(|m| vec![(m.freq_hz, ymin), (m.freq_hz, ymax)]),
    );
    for (k, r) in p.resp.iter().enumerate() {
        let pts: Vec<(f64, f64)> =
            p.f.iter()
                .zip(&r.0)
                .map(|(&x, &y)| (x, if y >= ymin && y <= ymax { y } else { f64::NAN }))
                .collect();
        curves.push(pts.iter().copied().filter(|q| q.1.is_finite()).collect());
        role_curve(&mut ch, pts, role_of(k), dash_of(k))?;
    }
    if let Some(g) = p.gm_req {
        requirement_level(
            &mut ch,
            p.range,
            -g,
            &format!("GM limit: -{} dB", fixed(g, 1)),
        )?;
        curves.push(vec![(p.range.0, -g), (p.range.1, -g)]);
    }
    nyquist_line(&mut ch, p, (ymin, ymax), true)?;
    // the Nyquist label's corner is not free for the mark labels
    curves.push(vec![
        (p.range.1 / 1.6, ymax),
        (p.range.1, ymax - 0.06 * (ymax - ymin)),
    ]);
    let pix = to_pixels(&ch, &curves);
    // a gain beyond the panel (a zero at z = -1 at Nyquist) at its edge
    draw_marks(
        &mut ch,
        MarkPanel::Gain { bottom: ymin },
        p.marks,
        &pix,
        |i| role_of(i).color(),
        |m| (-m.value).clamp(ymin, ymax),
        |m| pm_label(p, m),
    )
}

/// The label of a gain-crossover mark: its phase margin unsigned, a crossing the
/// nutation resonance adds named as such.
fn pm_label(p: &Panels, m: &MarginMark) -> String {
    let first = first_gain_crossing(p.marks, m.trace);
    let pm = fixed(pm_unsigned_deg(m.value), 1);
    match gain_crossing_name(p.gyro, m.freq_hz, first) {
        "gain crossover" => format!("PM {pm} deg"),
        name => format!("{name}, {pm} deg"),
    }
}

/// Lower panel: arg L_x wrapped into (-360°, 0], the -180° line, phase margins as
/// segments from -180°.
fn phase_panel(area: &DrawingArea<SvgCanvas, Shift>, p: &Panels) -> PlotResult<()> {
    let q = quarter_turns;
    let (mut ch, mut curves) = phase_chart(area, p.range, p.marks)?;
    for (k, r) in p.resp.iter().enumerate() {
        for run in wrapped_runs(p.f, &r.1, 0.0) {
            let run: Vec<(f64, f64)> = run.into_iter().map(|(x, y)| (x, q(y))).collect();
            curves.push(run.clone());
            role_curve(&mut ch, run, role_of(k), dash_of(k))?;
        }
    }
    if let Some(pm) = p.pm_req {
        for (y, s) in [
            (
                -180.0 + pm,
                format!("PM limit: -180 + {} deg", fixed(pm, 1)),
            ),
            (
                -180.0 - pm,
                format!("PM limit: -180 - {} deg", fixed(pm, 1)),
            ),
        ] {
            requirement_level(&mut ch, p.range, q(y), &s)?;
            curves.push(vec![(p.range.0, q(y)), (p.range.1, q(y))]);
        }
    }
    nyquist_line(&mut ch, p, (-4.0, 0.0), false)?;
    let pix = to_pixels(&ch, &curves);
    draw_marks(
        &mut ch,
        MarkPanel::Phase,
        p.marks,
        &pix,
        |i| role_of(i).color(),
        |m| q(wrap_window_deg(m.value - 180.0)),
        |m| pm_label(p, m),
    )
}

/// The list of crossings beside the plots, from `y` px down.
fn side_list(
    side: &DrawingArea<SvgCanvas, Shift>,
    mut y: i32,
    names: &[String; 2],
    marks: &[MarginMark],
    gyro: &crate::model::Gyro,
) -> PlotResult<()> {
    let text = |s: &str, y: i32, c: RGBColor| {
        side.draw(&Text::new(
            s.to_string(),
            (pxi(LEGEND_GAP as i32 + 4), pxi(y)),
            (FONT, px(NOTE_FONT)).into_font().color(&c),
        ))
        .map_err(perr)
    };
    for s in [
        "filled: the minimum margin (the verifier's)",
        "PM = |wrap(arg L_x + 180 deg)|",
        "GM = -20 log10 |L_x| at arg L_x = 180 deg",
    ] {
        text(s, y, BLACK)?;
        y += 18;
    }
    y += 10;
    for (trace, name) in names.iter().enumerate() {
        let c = role_of(trace).color();
        y += 8;
        text(&format!("crossings, {name}:"), y, c)?;
        y += 18;
        let first = first_gain_crossing(marks, trace);
        for m in marks.iter().filter(|m| m.trace == trace) {
            let s = mark_line(gyro, m, first);
            text(&s, y, c)?;
            y += 18;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{catalog, RateSensor};
    use crate::spec::sampling::{Discretization, Sampling};

    /// The grid ends at Nyquist exactly, the sampled curve is the verifier's response and
    /// the analog curve the analog loop's.
    #[test]
    fn curves_end_at_nyquist_and_are_the_loops() {
        let e = catalog::find("MG-4").unwrap();
        let rs = RateSensor::new(e.gyro, e.lp);
        let s = Sampling {
            rate_hz: 2000.0,
            delay_samples: 1,
            discretization: Discretization::Tustin,
        };
        let l = SampledLoop::new(&rs, s).unwrap();
        let c = sampled_curves(&l, 0.1);
        assert_eq!(*c.freq_hz.last().unwrap(), 1000.0);
        assert!(c.freq_hz.windows(2).all(|w| w[0] < w[1]));
        assert!(c.freq_hz[0] >= 0.1 * (1.0 - 1e-9));
        assert_eq!(
            c.sampled.last(),
            Some(&l.at(l.nyquist_rad_s()).loop_at_a_time)
        );
        let k = c.freq_hz.len() / 2;
        let w = TAU * c.freq_hz[k];
        assert_eq!(c.sampled[k], l.at(w).loop_at_a_time);
        assert_eq!(c.analog[k], rs.loop_at_a_time(Complex64::new(0.0, w)));
    }
}
