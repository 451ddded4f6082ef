//! Bode plot of the main and cross channels: magnitude panel above, phase panel below.

use super::axes::{ceil_to, finite_extent, floor_to, log_axis_labels, tick_label};
use super::grid::{db, freq_range_hz, unwrapped_deg, ChannelSweep};
use super::style::dashed_line;
use super::style::{
    figure_width, font, legend_box, px, role_curve, role_entry, solid, std_mesh, svg_of, Chart,
    Dash, Entry, Sample, LEGEND_GAP, TITLE_FONT, TWO_PANEL_H,
};
use super::svg_canvas::SvgCanvas;
use super::{perr, PlotResult, Role, Trace, WIDTH};
use crate::spec::Requirement;
use crate::spec::Requirements;
use crate::util::fmt::{fixed, hz_key};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Frequency response of one trace's outputs on the grid: dB, and degrees unwrapped
/// along the grid (continuous from the lowest frequency's value in (-180°, 180]).
struct Resp {
    mag_main: Vec<f64>,
    mag_cross: Vec<f64>,
    ph_main: Vec<f64>,
    ph_cross: Vec<f64>,
}

fn responses(sweep: &ChannelSweep) -> Vec<Resp> {
    sweep
        .outputs
        .iter()
        .map(|(m, c)| Resp {
            mag_main: m.iter().map(|z| db(z.norm())).collect(),
            mag_cross: c.iter().map(|z| db(z.norm())).collect(),
            ph_main: unwrapped_deg(&m.iter().map(|z| z.arg().to_degrees()).collect::<Vec<_>>()),
            ph_cross: unwrapped_deg(&c.iter().map(|z| z.arg().to_degrees()).collect::<Vec<_>>()),
        })
        .collect()
}

/// Everything both panels draw: traces, grid (Hz), responses and frequency range (Hz).
struct BodeData<'t, 'a> {
    traces: &'t [Trace<'a>],
    req: Option<&'t Requirements>,
    f: Vec<f64>,
    resp: Vec<Resp>,
    lo: f64,
    hi: f64,
}

impl BodeData<'_, '_> {
    /// Points (Hz, value) of one response.
    fn points(&self, v: &[f64], map: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
        self.f.iter().zip(v).map(|(&x, &y)| (x, map(y))).collect()
    }
}

/// Closed-loop Bode plot (magnitude in dB above, phase in degrees unwrapped along
/// frequency below) of the main channel (solid) and the cross channel (dashed) of
/// every trace, with the requirements of `req` drawn on the magnitude: the -3 dB line
/// and the minimum bandwidth (the shaded region the main channel must stay out of), the
/// peak limit, the cross-error limit as a cross magnitude at its frequency or over its
/// band. The frequency axis covers the requirements and the nutation frequency.
pub fn bode_svg(traces: &[Trace], req: Option<&Requirements>) -> PlotResult<String> {
    bode_svg_with(traces, req, &ChannelSweep::new(traces, req))
}

/// [`bode_svg`] on the outputs of `sweep` ([`ChannelSweep::new`] of the same traces and
/// requirements).
pub fn bode_svg_with(
    traces: &[Trace],
    req: Option<&Requirements>,
    sweep: &ChannelSweep,
) -> PlotResult<String> {
    let (lo, hi) = freq_range_hz(traces, req);
    let resp = responses(sweep);
    let data = BodeData {
        traces,
        req,
        f: sweep.f_hz.clone(),
        resp,
        lo,
        hi,
    };
    let mut entries: Vec<Entry> = Vec::new();
    for t in traces {
        entries.push(role_entry(
            format!("main, {}", t.label),
            t.role,
            Dash::Solid,
        ));
        entries.push(role_entry(
            format!("cross, {}", t.label),
            t.role,
            Dash::Dashed,
        ));
    }
    entries.push((
        "-3 dB (bandwidth)".into(),
        Sample::Line(solid(Role::Reference.color(), px(1)), Dash::Dashed),
    ));
    entries.extend(req.map(requirement_entries).unwrap_or_default());
    let width = figure_width(&entries);
    let side = width - WIDTH;
    svg_of((width, TWO_PANEL_H), |root| {
        let (top, bottom) = root.split_vertically(px(TWO_PANEL_H * 53 / 100));
        magnitude_panel(&top, &data, side)?;
        phase_panel(&bottom, &data, side)?;
        legend_box(root, ((WIDTH + LEGEND_GAP) as i32, 40), &entries)
    })
}

/// The legend entries of the requirements [`requirements`] draws, in its order.
fn requirement_entries(r: &Requirements) -> Vec<Entry> {
    let red = Role::Requirement.color();
    let short = crate::util::fmt::short;
    let mut v = Vec::new();
    if let Some(bw) = r.limit(Requirement::BandwidthHz) {
        v.push((
            format!(
                "min bandwidth {} Hz (main stays out of the shade)",
                short(bw)
            ),
            Sample::Line(solid(red, px(2)), Dash::Solid),
        ));
    }
    if let Some(pk) = r.limit(Requirement::PeakDb) {
        v.push((
            format!("peak limit {} dB (main)", short(pk)),
            Sample::Line(solid(red, px(2)), Dash::Dashed),
        ));
    }
    if let Some(pct) = r.limit(Requirement::CrossErrorPct) {
        let what = format!(
            "cross limit {} % = {} dB",
            short(pct),
            fixed(db(pct / 100.0), 1)
        );
        v.push(match r.cross_error_band_hz {
            Some([a, b]) => (
                format!("{what} over {}-{} Hz (cross)", short(a), short(b)),
                Sample::Line(solid(red, px(3)), Dash::Solid),
            ),
            None => (
                format!("{what} at {} Hz (cross)", hz_key(r.cross_error_at_hz)),
                Sample::Triangle(red),
            ),
        });
    }
    v
}

/// Main (solid) and cross (dashed) curve of trace `t`, with the markers of its role.
fn channel_pair<'a, 'b: 'a, X, Y>(
    ch: &mut Chart<'a, 'b, X, Y>,
    t: &Trace,
    main: Vec<(f64, f64)>,
    cross: Vec<(f64, f64)>,
) -> PlotResult<()>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    role_curve(ch, main, t.role, Dash::Solid)?;
    role_curve(ch, cross, t.role, Dash::Dashed)
}

/// Upper panel: magnitudes in dB (clipped below the axis), with the -3 dB line.
/// Both panels leave a right margin of `side_w` px for the figure's legend.
fn magnitude_panel(
    area: &DrawingArea<SvgCanvas, Shift>,
    d: &BodeData,
    side_w: u32,
) -> PlotResult<()> {
    let (ymin, ymax) = finite_extent(
        d.resp
            .iter()
            .flat_map(|r| r.mag_main.iter().chain(&r.mag_cross))
            .copied(),
    );
    let (rmin, rmax) = finite_extent(requirement_levels_db(d.req).into_iter());
    let ymin = floor_to(ymin.max(-140.0).min(rmin - 10.0), 20.0).min(-20.0);
    let ymax = ceil_to(ymax.max(rmax + 2.0), 10.0).max(10.0);
    let clip = |y: f64| if y < ymin { f64::NAN } else { y };
    let (lo, hi) = (d.lo, d.hi);
    let xfmt = log_axis_labels(lo, hi);
    let mut ch = ChartBuilder::on(area)
        .caption(
            "Bode: magnitude of w_x,meas/w_x (main, solid) and w_y,meas/w_x (cross, dashed)",
            font(TITLE_FONT),
        )
        .margin(px(12))
        .margin_right(px(12 + side_w))
        .x_label_area_size(px(40))
        .y_label_area_size(px(70))
        .build_cartesian_2d((lo..hi).log_scale(), ymin..ymax)
        .map_err(perr)?;
    std_mesh(&mut ch.configure_mesh())
        .x_desc("frequency, Hz")
        .y_desc("magnitude, dB")
        .x_label_formatter(&xfmt)
        .y_label_formatter(&|v| tick_label(*v))
        .draw()
        .map_err(perr)?;
    // drawn last to first, so the first trace (the design) lies on top
    for (t, r) in d.traces.iter().zip(&d.resp).rev() {
        let main = d.points(&r.mag_main, clip);
        let cross = d.points(&r.mag_cross, clip);
        channel_pair(&mut ch, t, main, cross)?;
    }
    // -3 dB line (bandwidth)
    dashed_line(
        &ch,
        vec![(lo, -3.0), (hi, -3.0)],
        px(3),
        px(4),
        solid(Role::Reference.color(), px(1)),
    )?;
    if let Some(r) = d.req {
        requirements(&mut ch, r, (lo, hi), ymin)?;
    }
    Ok(())
}

/// Lower panel: the phases unwrapped along frequency (no wrap, so no jump), the axis
/// on multiples of 90° (of 180° when the phases span more than two turns); drawn in
/// units of that step so that the ticks fall on its multiples.
fn phase_panel(area: &DrawingArea<SvgCanvas, Shift>, d: &BodeData, side_w: u32) -> PlotResult<()> {
    let (lo, hi, step) = phase_axis_deg(
        d.resp
            .iter()
            .flat_map(|r| r.ph_main.iter().chain(&r.ph_cross))
            .copied(),
    );
    let q = |v: f64| v / step;
    let xfmt = log_axis_labels(d.lo, d.hi);
    let mut ch = ChartBuilder::on(area)
        .caption("Bode: phase (unwrapped), deg", font(TITLE_FONT))
        .margin(px(12))
        .margin_right(px(12 + side_w))
        .x_label_area_size(px(40))
        .y_label_area_size(px(70))
        .build_cartesian_2d((d.lo..d.hi).log_scale(), q(lo) - 1e-9..q(hi) + 1e-9)
        .map_err(perr)?;
    std_mesh(&mut ch.configure_mesh())
        .x_desc("frequency, Hz")
        .y_desc("phase, deg")
        .x_label_formatter(&xfmt)
        .y_labels(((hi - lo) / step).round() as usize + 1)
        .y_label_formatter(&|v| tick_label(*v * step))
        .draw()
        .map_err(perr)?;
    for (t, r) in d.traces.iter().zip(&d.resp).rev() {
        for (ph, dash) in [(&r.ph_main, Dash::Solid), (&r.ph_cross, Dash::Dashed)] {
            role_curve(&mut ch, d.points(ph, q), t.role, dash)?;
        }
    }
    Ok(())
}

/// Phase axis of `phases_deg`, deg: bounds on multiples of the tick step (90°, or 180°
/// past two turns), at least one step apart, and the step.
fn phase_axis_deg(phases_deg: impl Iterator<Item = f64>) -> (f64, f64, f64) {
    let (pmin, pmax) = finite_extent(phases_deg);
    let (pmin, pmax) = if pmin <= pmax {
        (pmin, pmax)
    } else {
        (-180.0, 180.0)
    };
    let step = if pmax - pmin > 720.0 { 180.0 } else { 90.0 };
    let lo = floor_to(pmin, step);
    (lo, ceil_to(pmax, step).max(lo + step), step)
}

/// Magnitude levels the requirements draw, dB: the peak limit and the cross-error limit.
fn requirement_levels_db(req: Option<&Requirements>) -> Vec<f64> {
    let mut v = Vec::new();
    if let Some(r) = req {
        v.extend(r.limit(Requirement::PeakDb));
        v.extend(r.limit(Requirement::CrossErrorPct).map(|p| db(p / 100.0)));
    }
    v
}

/// The requirements on the magnitude panel (red): the minimum bandwidth as the shaded
/// region below -3 dB up to it, the peak limit, the cross limit at its frequency or band.
fn requirements<'a, 'b: 'a>(
    ch: &mut Chart<'a, 'b, LogCoord<f64>, RangedCoordf64>,
    r: &Requirements,
    (lo, hi): (f64, f64),
    ymin: f64,
) -> PlotResult<()> {
    let red = Role::Requirement.color();
    if let Some(bw) = r.limit(Requirement::BandwidthHz) {
        ch.draw_series(std::iter::once(Rectangle::new(
            [(lo, -3.0), (bw, ymin)],
            red.mix(0.10).filled(),
        )))
        .map_err(perr)?;
        ch.draw_series(LineSeries::new(
            vec![(bw, ymin), (bw, -3.0)],
            solid(red, px(2)),
        ))
        .map_err(perr)?;
    }
    if let Some(pk) = r.limit(Requirement::PeakDb) {
        let st = solid(red, px(2));
        dashed_line(ch, vec![(lo, pk), (hi, pk)], px(8), px(4), st)?;
    }
    if let Some(pct) = r.limit(Requirement::CrossErrorPct) {
        let l = db(pct / 100.0);
        match r.cross_error_band_hz {
            Some([a, b]) => {
                let st = solid(red, px(3));
                ch.draw_series(LineSeries::new(vec![(a, l), (b, l)], st))
                    .map_err(perr)?;
                for x in [a, b] {
                    ch.draw_series(LineSeries::new(
                        vec![(x, l - 6.0), (x, l + 6.0)],
                        solid(red, px(2)),
                    ))
                    .map_err(perr)?;
                }
            }
            None => {
                let at = r.cross_error_at_hz;
                let st = solid(red, px(2)).filled();
                ch.draw_series(std::iter::once(TriangleMarker::new((at, l), px(8), st)))
                    .map_err(perr)?;
                ch.draw_series(LineSeries::new(
                    vec![(at / 1.25, l), (at * 1.25, l)],
                    solid(red, px(2)),
                ))
                .map_err(perr)?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{catalog, RateSensor};
    use crate::verify;
    use std::f64::consts::TAU;

    /// The drawn phase is the response's argument on a continuous branch: equal to
    /// arg of the output mod 360°, with no step over 45° between grid points, and the
    /// main channel's starting at 0° (w_x,meas/w_x -> 1 at DC).
    #[test]
    fn phase_is_unwrapped_on_the_responses_branch() {
        let e = catalog::find("MG-4").unwrap();
        let rs = RateSensor::new(e.gyro, e.lp);
        let t = [Trace {
            label: String::new(),
            role: Role::Design,
            rs: &rs,
            comp: None,
        }];
        let sweep = ChannelSweep::new(&t, None);
        let f = &sweep.f_hz;
        let r = &responses(&sweep)[0];
        assert!(r.ph_main[0].abs() < 1.0, "{}", r.ph_main[0]);
        let mut turned = 0.0f64;
        for (i, &fh) in f.iter().enumerate() {
            let (m, c) = verify::outputs_at(&rs, None, TAU * fh);
            for (u, z) in [(r.ph_main[i], m), (r.ph_cross[i], c)] {
                let d = (u - z.arg().to_degrees()).rem_euclid(360.0);
                assert!(d.min(360.0 - d) < 1e-9, "{fh} Hz: {u} vs {}", z.arg());
            }
            if i > 0 {
                for ph in [&r.ph_main, &r.ph_cross] {
                    assert!((ph[i] - ph[i - 1]).abs() < 45.0, "{fh} Hz");
                }
            }
            turned = turned.max(-r.ph_main[i]);
        }
        // the main channel rolls off past -180°: a wrapped phase would have jumped
        assert!(turned > 180.0, "{turned}");
    }

    #[test]
    fn phase_axis_is_on_quarter_turns() {
        assert_eq!(
            phase_axis_deg([-10.0, -250.0, 80.0].into_iter()),
            (-270.0, 90.0, 90.0)
        );
        assert_eq!(
            phase_axis_deg([0.0, -800.0].into_iter()),
            (-900.0, 0.0, 180.0)
        );
        let (lo, hi, _) = phase_axis_deg([0.0].into_iter());
        assert_eq!((lo, hi), (0.0, 90.0));
        assert_eq!(phase_axis_deg(std::iter::empty()).0, -180.0);
    }
}
