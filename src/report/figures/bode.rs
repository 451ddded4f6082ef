//! Bode plot of the main and cross channels: magnitude panel above, phase panel below.

use super::axes::{ceil_to, decade_label, finite_extent, floor_to, tick_label};
use super::grid::{closed_loop_roots, db, grid_hz, unwrap_deg};
use super::style::{curve, font, legend, legend_line, px, solid, std_mesh, svg_of, Chart, Dash};
use super::{perr, PlotResult, Role, Trace, WIDTH};
use crate::verify;
use num_complex::Complex64;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::f64::consts::TAU;

/// Frequency range of the Bode plot, Hz: 0.1 Hz to the decade above 5 times the highest
/// nutation frequency H/A of the traces (at least 1 kHz).
fn bode_range_hz(traces: &[Trace]) -> (f64, f64) {
    let nut = traces
        .iter()
        .map(|t| t.rs.gyro.nutation_rad_s() / TAU)
        .fold(0.0, f64::max);
    let hi = 10f64.powf((5.0 * nut).max(1e3).log10().ceil()).min(1e6);
    // a hair beyond the decades, so that both end ticks are drawn
    (0.1 * (1.0 - 1e-9), hi * (1.0 + 1e-9))
}

/// Frequency response of one trace's outputs on the grid: dB and unwrapped degrees.
struct Resp {
    mag_main: Vec<f64>,
    mag_cross: Vec<f64>,
    ph_main: Vec<f64>,
    ph_cross: Vec<f64>,
}

fn responses(traces: &[Trace], f: &[f64]) -> Vec<Resp> {
    traces
        .iter()
        .map(|t| {
            let (m, c): (Vec<Complex64>, Vec<Complex64>) = f
                .iter()
                .map(|&fh| verify::outputs_at(t.rs, t.comp, TAU * fh))
                .unzip();
            Resp {
                mag_main: m.iter().map(|z| db(z.norm())).collect(),
                mag_cross: c.iter().map(|z| db(z.norm())).collect(),
                ph_main: unwrap_deg(&m),
                ph_cross: unwrap_deg(&c),
            }
        })
        .collect()
}

/// Everything both panels draw: traces, grid (Hz), responses and frequency range (Hz).
struct BodeData<'t, 'a> {
    traces: &'t [Trace<'a>],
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

/// Bode plot (magnitude in dB above, phase in degrees below) of the main channel
/// (solid) and the cross channel (dashed) of every trace, 0.1 Hz to the decade above 5×
/// the nutation frequency.
pub fn bode_svg(traces: &[Trace]) -> PlotResult<String> {
    let (lo, hi) = bode_range_hz(traces);
    let mut roots = Vec::new();
    for t in traces {
        roots.extend(closed_loop_roots(t));
    }
    let f = grid_hz(lo, hi, 900, &roots);
    let resp = responses(traces, &f);
    let data = BodeData {
        traces,
        f,
        resp,
        lo,
        hi,
    };
    svg_of((WIDTH, 860), |root| {
        let (top, bottom) = root.split_vertically(px(460));
        magnitude_panel(&top, &data)?;
        phase_panel(&bottom, &data)
    })
}

/// Main (solid) and cross (dashed) curve of trace `i`, labelled with the trace.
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
    let c = t.role.color();
    curve(ch, main, c, Dash::Solid, &format!("main, {}", t.label))?;
    curve(ch, cross, c, Dash::Dashed, &format!("cross, {}", t.label))
}

/// Upper panel: magnitudes in dB (clipped below the axis), with the -3 dB line.
fn magnitude_panel(area: &DrawingArea<SVGBackend, Shift>, d: &BodeData) -> PlotResult<()> {
    let (ymin, ymax) = finite_extent(
        d.resp
            .iter()
            .flat_map(|r| r.mag_main.iter().chain(&r.mag_cross))
            .copied(),
    );
    let ymin = floor_to(ymin.max(-140.0), 20.0).min(-20.0);
    let ymax = ceil_to(ymax, 10.0).max(10.0);
    let clip = |y: f64| if y < ymin { f64::NAN } else { y };
    let xfmt = |v: &f64| decade_label(*v);
    let (lo, hi) = (d.lo, d.hi);
    let mut ch = ChartBuilder::on(area)
        .caption(
            "Bode: magnitude of w_x,meas/w_x (main, solid) and w_y,meas/w_x (cross, dashed)",
            font(18),
        )
        .margin(px(12))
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
    ch.draw_series(DashedLineSeries::new(
        vec![(lo, -3.0), (hi, -3.0)],
        px(3),
        px(4),
        solid(Role::Reference.color(), px(1)),
    ))
    .map_err(perr)?
    .label("-3 dB (bandwidth)")
    .legend(|(x, y)| legend_line(x, y, solid(Role::Reference.color(), px(1))));
    legend(&mut ch, SeriesLabelPosition::LowerLeft)
}

/// Lower panel: unwrapped phases in degrees, ticks every 90° or coarser.
fn phase_panel(area: &DrawingArea<SVGBackend, Shift>, d: &BodeData) -> PlotResult<()> {
    let (pmin, pmax) = finite_extent(
        d.resp
            .iter()
            .flat_map(|r| r.ph_main.iter().chain(&r.ph_cross))
            .copied(),
    );
    let pmin = floor_to(pmin, 90.0);
    let pmax = ceil_to(pmax, 90.0).max(pmin + 90.0);
    let xfmt = |v: &f64| decade_label(*v);
    let mut ch = ChartBuilder::on(area)
        .caption("Bode: phase (unwrapped)", font(18))
        .margin(px(12))
        .x_label_area_size(px(40))
        .y_label_area_size(px(70))
        .build_cartesian_2d((d.lo..d.hi).log_scale(), pmin..pmax)
        .map_err(perr)?;
    let nlab = (((pmax - pmin) / 90.0) as usize + 1).clamp(3, 13);
    std_mesh(&mut ch.configure_mesh())
        .x_desc("frequency, Hz")
        .y_desc("phase, deg")
        .x_label_formatter(&xfmt)
        .y_labels(nlab)
        .y_label_formatter(&|v| tick_label(*v))
        .draw()
        .map_err(perr)?;
    for (t, r) in d.traces.iter().zip(&d.resp).rev() {
        let main = d.points(&r.ph_main, |y| y);
        let cross = d.points(&r.ph_cross, |y| y);
        channel_pair(&mut ch, t, main, cross)?;
    }
    legend(&mut ch, SeriesLabelPosition::LowerLeft)
}
