//! Sensitivity figure of the coupled 2×2 loop: σ_max of the output sensitivity S, of the
//! complementary sensitivity T and of (S − T)/2 (whose peak is 1/α, the balanced disk
//! margin) vs frequency in dB, with the verifier's peaks marked, the requirements on the
//! peaks drawn when stated, and the disk margin (α, gain and phase margin) annotated.
//!
//! The curves use the closed form of docs/model.md: with identical channels the 2×2 loop
//! is normal, and σ_max f(L)(jω) = max(|f(L_c(jω))|, |f(L_c(−jω))|) of the complex loop
//! L_c = Q/(s(H + jAs)), f = 1/(1 + L), L/(1 + L) or (1 − L)/(2(1 + L)). The peaks and the
//! disk margin are the verifier's ([`verify::robustness`]).

use super::axes::log_axis_labels;
use super::grid::{db, freq_range_hz, grid_hz};
use super::style::{
    curve, curve_markers, figure_width, font, legend_box, legend_height, px, pxi, role_entry,
    solid, std_mesh, svg_of, Chart, Dash, Entry, Sample, LEGEND_GAP, NOTE_FONT, ONE_PANEL_H,
    TITLE_FONT,
};
use super::svg_canvas::SvgCanvas;
use super::{loop_label, perr, PlotResult, Role, Trace, WIDTH};
use crate::model::RateSensor;
use crate::spec::Requirement;
use crate::spec::Requirements;
use crate::util::fmt::{fixed, sig};
use crate::verify::{self, Robustness};
use num_complex::Complex64;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::f64::consts::TAU;

/// Lowest gain drawn, dB (S falls as 40 dB/decade towards DC).
const SENS_FLOOR_DB: f64 = -60.0;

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

/// Top of the dB axis: above the highest peak or limit drawn.
fn axis_top_db(rob: &[Robustness], req: Option<&Requirements>) -> f64 {
    let top = rob
        .iter()
        .flat_map(|r| [r.sensitivity.peak_db, r.complementary.peak_db])
        .chain(req.and_then(|r| r.limit(Requirement::SensitivityPeakDb)))
        .chain(req.and_then(|r| r.limit(Requirement::ComplementaryPeakDb)))
        .chain(disk_limit_db(req))
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max);
    (top / 5.0).ceil() * 5.0 + 10.0
}

/// The smallest α the disk-margin requirements of `req` allow: from the phase limit φ,
/// α = 2 tan(φ/2); from the gain limit g dB with r = 10^(g/20), α = 2 (r − 1)/(r + 1)
/// (the inverses of [`verify::DiskMargin::margins_of_alpha`]); the larger if both.
pub(super) fn disk_alpha_limit(req: Option<&Requirements>) -> Option<f64> {
    let r = req?;
    let from_deg = r
        .limit(Requirement::DiskMarginDeg)
        .map(|phi| 2.0 * (phi.to_radians() / 2.0).tan());
    let from_db = r.limit(Requirement::DiskMarginDb).map(|g| {
        let q = 10f64.powf(g / 20.0);
        2.0 * (q - 1.0) / (q + 1.0)
    });
    match (from_deg, from_db) {
        (Some(a), Some(b)) => Some(a.max(b)),
        (a, b) => a.or(b),
    }
    .filter(|a| a.is_finite() && *a > 0.0)
}

/// The level the peak of σ_max (S − T)/2 must stay below, dB: 20 log10(1/α_min).
fn disk_limit_db(req: Option<&Requirements>) -> Option<f64> {
    disk_alpha_limit(req).map(|a| db(1.0 / a))
}

/// The robustness of each of `loops` (trace index, loop): the one `known` for one of
/// its traces, else computed ([`verify::robustness`]).
fn loop_robustness(
    traces: &[Trace],
    loops: &[(usize, &RateSensor)],
    known: &[(usize, &Robustness)],
) -> Vec<Robustness> {
    loops
        .iter()
        .map(|&(_, rs)| {
            let given = known
                .iter()
                .find(|(j, _)| traces.get(*j).is_some_and(|t| t.rs == rs));
            match given {
                Some((_, r)) => **r,
                None => verify::robustness(rs, &verify::closed_loop_poles(rs)),
            }
        })
        .collect()
}

/// σ_max of S (solid), T (dashed) and (S − T)/2 (thin) of every distinct loop of
/// `traces` vs frequency on the frequency axis of the other figures, with the
/// verifier's peaks marked (S: triangle, T: diamond, disk: circle) and given in the
/// legend, the requirements on the S and T peaks as separate labelled red lines, the
/// disk-margin requirement as its limit 1/α on (S − T)/2, and the disk margins listed
/// beside the chart.
pub fn sensitivity_svg(traces: &[Trace], req: Option<&Requirements>) -> PlotResult<String> {
    sensitivity_svg_with(traces, req, &[])
}

/// [`sensitivity_svg`] with the verifier's robustness of some traces' loops already
/// known: (trace index, its loop's robustness); a loop none of whose traces is in
/// `known` has its robustness computed here.
pub fn sensitivity_svg_with(
    traces: &[Trace],
    req: Option<&Requirements>,
    known: &[(usize, &Robustness)],
) -> PlotResult<String> {
    let mut loops: Vec<(usize, &RateSensor)> = Vec::new();
    for (i, t) in traces.iter().enumerate() {
        if !loops.iter().any(|(_, r)| *r == t.rs) {
            loops.push((i, t.rs));
        }
    }
    let rob = loop_robustness(traces, &loops, known);
    let (flo, fhi) = freq_range_hz(traces, req);
    let mut roots = Vec::new();
    for (_, rs) in &loops {
        roots.extend(rs.characteristic_poly().roots());
    }
    let f = grid_hz(flo, fhi, 1500, &roots);
    let ytop = axis_top_db(&rob, req);
    let mut entries: Vec<Entry> = Vec::new();
    for (k, &(i, _)) in loops.iter().enumerate() {
        // S and T are of the loop: the compensator acts after it
        let (role, label) = (traces[i].role, loop_label(traces, i));
        let r = &rob[k];
        entries.push(role_entry(
            format!("S, {label}: peak {} dB", fixed(r.sensitivity.peak_db, 2)),
            role,
            Dash::Solid,
        ));
        entries.push(role_entry(
            format!("T, {label}: peak {} dB", fixed(r.complementary.peak_db, 2)),
            role,
            Dash::Dashed,
        ));
        // an unstable loop has no disk margin (alpha = 0)
        let disk = if r.disk.alpha > 0.0 {
            format!("1/alpha {} dB", fixed(db(1.0 / r.disk.alpha), 2))
        } else {
            "no disk margin (unstable)".to_string()
        };
        entries.push((
            format!("(S-T)/2, {label}: {disk}"),
            Sample::Line(solid(role.color().mix(0.7), px(1)), Dash::Solid),
        ));
    }
    entries.extend(requirement_entries(req));
    let width = figure_width(&entries);
    svg_of((width, ONE_PANEL_H), |root| {
        let mut ch = ChartBuilder::on(root)
            .caption(
                "Sensitivity of the 2x2 loop: sigma_max of S, T and (S - T)/2",
                font(TITLE_FONT),
            )
            .margin(px(12))
            .margin_right(px(width - WIDTH + 12))
            .x_label_area_size(px(44))
            .y_label_area_size(px(70))
            .build_cartesian_2d((flo..fhi).log_scale(), SENS_FLOOR_DB..ytop)
            .map_err(perr)?;
        std_mesh(&mut ch.configure_mesh())
            .x_desc("frequency, Hz")
            .y_desc("sigma_max, dB")
            .x_label_formatter(&log_axis_labels(flo, fhi))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .draw()
            .map_err(perr)?;
        // drawn last to first, so the first trace (the design) lies on top
        for (k, &(i, rs)) in loops.iter().enumerate().rev() {
            let role = traces[i].role;
            let c = role.color();
            let [s, t, d] = sigma_curves(rs, &f);
            for run in super::style::finite_runs(d) {
                ch.draw_series(LineSeries::new(run, solid(c.mix(0.7), px(1))))
                    .map_err(perr)?;
            }
            curve_markers(&ch, &s, role)?;
            curve_markers(&ch, &t, role)?;
            curve(&mut ch, s, c, Dash::Solid)?;
            curve(&mut ch, t, c, Dash::Dashed)?;
            peak_marks(&mut ch, &rob[k], c)?;
        }
        requirement_lines(&mut ch, req, (flo, fhi))?;
        let side_x = (WIDTH + LEGEND_GAP) as i32;
        legend_box(root, (side_x, 40), &entries)?;
        let mut y = 40 + legend_height(entries.len()) as i32 + 20;
        let mut lines = vec![(
            RGBColor(60, 60, 60),
            "marks at the verifier's peaks:".to_string(),
        )];
        lines.push((
            RGBColor(60, 60, 60),
            "triangle S, diamond T, circle (S - T)/2".to_string(),
        ));
        for (k, &(i, _)) in loops.iter().enumerate() {
            lines.extend(note_of(&traces[i].label, &rob[k], traces[i].role.color()));
        }
        for (c, line) in lines {
            side_text(root, (side_x + 4, y), &line, c)?;
            y += 19;
        }
        Ok(())
    })
}

/// One line of text at `at` (displayed px) of the figure.
fn side_text(
    root: &DrawingArea<SvgCanvas, Shift>,
    at: (i32, i32),
    s: &str,
    c: RGBColor,
) -> PlotResult<()> {
    root.draw(&Text::new(
        s.to_string(),
        (pxi(at.0), pxi(at.1)),
        font(NOTE_FONT).into_font().color(&c),
    ))
    .map_err(perr)
}

/// "Hz" of a verifier frequency, with the half of the complex loop it lies on.
fn at_hz(f_hz: f64) -> String {
    let half = if f_hz < 0.0 {
        " (negative half of L_c)"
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
        (c, format!("{label}:")),
        (
            c,
            format!(
                "  peak S {} dB at {}",
                fixed(r.sensitivity.peak_db, 2),
                at_hz(r.sensitivity.freq_hz)
            ),
        ),
        (
            c,
            format!(
                "  peak T {} dB at {}",
                fixed(r.complementary.peak_db, 2),
                at_hz(r.complementary.freq_hz)
            ),
        ),
        (
            c,
            format!(
                "  disk margin alpha = {} at {}",
                fixed(r.disk.alpha, 3),
                at_hz(r.disk.freq_hz)
            ),
        ),
        (
            c,
            format!("    ({gm}, ±{} deg)", fixed(r.disk.phase_margin_deg, 1)),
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

/// The legend entries of the limits [`requirement_lines`] draws, in its order.
fn requirement_entries(req: Option<&Requirements>) -> Vec<Entry> {
    let red = Role::Requirement.color();
    let mut v = Vec::new();
    let Some(r) = req else { return v };
    if let Some(l) = r.limit(Requirement::SensitivityPeakDb) {
        v.push((
            format!("requirement: peak S <= {} dB", fixed(l, 1)),
            Sample::Line(solid(red, px(2)), Dash::Solid),
        ));
    }
    if let Some(l) = r.limit(Requirement::ComplementaryPeakDb) {
        v.push((
            format!("requirement: peak T <= {} dB", fixed(l, 1)),
            Sample::Line(solid(red, px(2)), Dash::Dashed),
        ));
    }
    if let (Some(a), Some(l)) = (disk_alpha_limit(req), disk_limit_db(req)) {
        v.push((
            format!(
                "requirement: (S-T)/2 <= {} dB (alpha >= {})",
                fixed(l, 2),
                fixed(a, 3)
            ),
            Sample::Line(solid(red, px(1)), Dash::Dashed),
        ));
    }
    v
}

/// Red horizontal limits of the stated requirements, each labelled on the chart: the S
/// peak (solid, label at the left end), the T peak (dashed, label at the right end: the
/// two stay apart where the limits are equal) and 1/α_min of the disk margin on
/// (S − T)/2 (thin dashed, label in the middle).
fn requirement_lines(
    ch: &mut SensChart,
    req: Option<&Requirements>,
    f: (f64, f64),
) -> PlotResult<()> {
    let red = Role::Requirement.color();
    let Some(r) = req else { return Ok(()) };
    // the label positions along the axis, as fractions of its decades
    let at = |frac: f64| f.0 * (f.1 / f.0).powf(frac);
    if let Some(l) = r.limit(Requirement::SensitivityPeakDb) {
        ch.draw_series(LineSeries::new(vec![(f.0, l), (f.1, l)], solid(red, px(2))))
            .map_err(perr)?;
        line_label(
            ch,
            (at(0.01), l),
            HPos::Left,
            false,
            &format!("S limit {} dB", fixed(l, 1)),
        )?;
    }
    if let Some(l) = r.limit(Requirement::ComplementaryPeakDb) {
        super::style::dashed_line(
            ch,
            vec![(f.0, l), (f.1, l)],
            px(7),
            px(5),
            solid(red, px(2)),
        )?;
        line_label(
            ch,
            (at(0.99), l),
            HPos::Right,
            false,
            &format!("T limit {} dB", fixed(l, 1)),
        )?;
    }
    if let Some(l) = disk_limit_db(req) {
        super::style::dashed_line(
            ch,
            vec![(f.0, l), (f.1, l)],
            px(3),
            px(3),
            solid(red, px(1)),
        )?;
        line_label(
            ch,
            (at(0.3), l),
            HPos::Left,
            true,
            &format!("disk limit 1/alpha {} dB", fixed(l, 2)),
        )?;
    }
    Ok(())
}

/// A red label just above (or, `below`, just under) the level `p` (data), anchored at
/// its `h` side: the disk limit's label goes under its line, so that it stays off the
/// peak limits above it.
fn line_label(ch: &mut SensChart, p: (f64, f64), h: HPos, below: bool, s: &str) -> PlotResult<()> {
    let (v, dy) = if below {
        (VPos::Top, pxi(3))
    } else {
        (VPos::Bottom, -pxi(3))
    };
    let style = font(12)
        .into_font()
        .color(&Role::Requirement.color())
        .pos(Pos::new(h, v));
    ch.draw_series(std::iter::once(
        EmptyElement::at(p) + Text::new(s.to_string(), (0, dy), style),
    ))
    .map_err(perr)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The limit on α inverts the verifier's margins of α, for a phase limit and for a
    /// gain limit; with both the stricter one is kept.
    #[test]
    fn disk_alpha_limit_inverts_the_margins_of_alpha() {
        let mut r = Requirements::default();
        r.set_limit(Requirement::DiskMarginDeg, Some(40.0));
        let a = disk_alpha_limit(Some(&r)).unwrap();
        let (g, p) = verify::DiskMargin::margins_of_alpha(a);
        assert!((p - 40.0).abs() < 1e-9, "{p}");
        r.set_limit(Requirement::DiskMarginDb, Some(8.0));
        let b = disk_alpha_limit(Some(&r)).unwrap();
        let (g8, _) = verify::DiskMargin::margins_of_alpha(b);
        // 8 dB asks for more than 40 deg (about 4.7 dB at alpha 0.728)
        assert!(
            g.unwrap() < 8.0 && (g8.unwrap() - 8.0).abs() < 1e-9,
            "{g:?} {g8:?}"
        );
        assert!(b > a);
        assert_eq!(disk_alpha_limit(None), None);
    }
}
