//! Main-channel step response, with the ±2 % settling band.

use super::axes::{ceil_to, floor_to, tick_label};
use super::style::{curve, dash_of, font, legend, legend_line, px, solid, std_mesh, svg_of, Chart};
use super::{perr, PlotResult, Role, Trace, WIDTH};
use crate::verify;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

/// Horizon of the step figure, s: long enough for both the settling and the slowest
/// closed-loop mode, i.e. the larger of 3 times the longest 2 % settling time and 5 time
/// constants 5/σ of the slowest pole (σ = -max Re p, from the verifier's poles; 5 time
/// constants leave e^-5 < 1 % of that mode, so its creep to the final value is seen, as
/// a settling-based horizon alone hides it when its residue is small), capped at 200
/// times the settling-based horizon (a nearly undamped mode would otherwise flatten the
/// transient into the first pixels), 10 ms at least. None (the simulator's default, 10
/// time constants of the slowest pole) when a trace has not settled.
pub fn step_horizon_s(settling: &[Option<f64>], decay_per_s: &[f64]) -> Option<f64> {
    let mut h: f64 = 0.0;
    for s in settling {
        match s {
            Some(t) if t.is_finite() && *t > 0.0 => h = h.max(3.0 * t),
            _ => return None,
        }
    }
    let h = h.max(0.01);
    let slow = decay_per_s
        .iter()
        .filter(|d| d.is_finite() && **d > 0.0)
        .map(|d| 5.0 / d)
        .fold(0.0, f64::max);
    Some(h.max(slow.min(200.0 * h)))
}

/// Output axis: [0, 1.1] widened to the finite samples (within ±10), in steps of 0.1.
fn output_range(sims: &[(Vec<f64>, Vec<f64>)]) -> (f64, f64) {
    let mut ymax: f64 = 1.1;
    let mut ymin: f64 = 0.0;
    for (_, y) in sims {
        for &v in y {
            if v.is_finite() {
                ymax = ymax.max(v);
                ymin = ymin.min(v);
            }
        }
    }
    let ymax = ceil_to(ymax.min(10.0) + 0.05, 0.1);
    let ymin = floor_to(ymin.max(-10.0), 0.1);
    (ymin, ymax)
}

/// Main-channel unit step response of every trace (w_x steps from 0 to 1) by the
/// verifier's exact-discretization simulation, with the ±2 % band around 1.
pub fn step_svg(traces: &[Trace], horizon_s: Option<f64>) -> PlotResult<String> {
    let sims: Vec<(Vec<f64>, Vec<f64>)> = traces
        .iter()
        .map(|t| verify::simulate_step_samples(t.rs, t.comp, horizon_s))
        .collect();
    let t_end = sims
        .iter()
        .filter_map(|(t, _)| t.last().copied())
        .fold(0.0, f64::max)
        .max(1e-6);
    // time unit: ms below 2 s
    let (scale, unit) = if t_end < 2.0 { (1e3, "ms") } else { (1.0, "s") };
    let (ymin, ymax) = output_range(&sims);
    svg_of((WIDTH, 520), |root| {
        let mut ch = ChartBuilder::on(root)
            .caption(
                "Main-channel step response: w_x,meas for a unit step of w_x",
                font(18),
            )
            .margin(px(12))
            .x_label_area_size(px(44))
            .y_label_area_size(px(70))
            .build_cartesian_2d(0.0..t_end * scale, ymin..ymax)
            .map_err(perr)?;
        std_mesh(&mut ch.configure_mesh())
            .x_desc(format!("time, {unit}"))
            .y_desc("w_x,meas / step height of w_x, (°/s)/(°/s)")
            .x_label_formatter(&|v| tick_label(*v))
            .y_label_formatter(&|v| tick_label(*v))
            .draw()
            .map_err(perr)?;
        settling_band(&mut ch, t_end * scale)?;
        for (t, (ts, ys)) in traces.iter().zip(&sims) {
            // at most ~1500 points per curve
            let stride = (ts.len() / 1500).max(1);
            let pts: Vec<(f64, f64)> = ts
                .iter()
                .zip(ys)
                .step_by(stride)
                .map(|(&a, &b)| (a * scale, b.clamp(ymin, ymax)))
                .collect();
            curve(&mut ch, pts, t.role.color(), dash_of(t), &t.label)?;
        }
        legend(&mut ch, SeriesLabelPosition::LowerRight)
    })
}

/// Dashed levels 0.98 and 1.02 from 0 to `x_end` (one legend entry).
fn settling_band(
    ch: &mut Chart<'_, '_, RangedCoordf64, RangedCoordf64>,
    x_end: f64,
) -> PlotResult<()> {
    let grey = Role::Reference.color();
    for (k, lvl) in [0.98, 1.02].into_iter().enumerate() {
        let s = ch
            .draw_series(DashedLineSeries::new(
                vec![(0.0, lvl), (x_end, lvl)],
                px(4),
                px(4),
                solid(grey, px(1)),
            ))
            .map_err(perr)?;
        if k == 0 {
            s.label("±2 % settling band")
                .legend(move |(x, y)| legend_line(x, y, solid(grey, px(1))));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{catalog, RateSensor};

    /// The horizon covers 5 time constants of the slowest closed-loop pole (from the
    /// roots of the characteristic polynomial, not the verifier's pole list) and 3
    /// settling times; not settled: the simulator's default.
    #[test]
    fn horizon_covers_the_slowest_mode() {
        let e = catalog::find("MG-4").unwrap();
        let rs = RateSensor::new(e.gyro, e.lp);
        let sigma = -rs
            .characteristic_poly()
            .roots()
            .iter()
            .map(|r| r.re)
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(sigma > 0.0);
        let m = verify::simulate_step(&rs, None);
        let ts = m.settling_time_s.unwrap();
        let decay = -verify::closed_loop_poles(&rs)
            .iter()
            .map(|p| p.re)
            .fold(f64::NEG_INFINITY, f64::max);
        let h = step_horizon_s(&[Some(ts)], &[decay]).unwrap();
        assert!(h >= 5.0 / sigma * (1.0 - 1e-9), "{h} {sigma}");
        assert!(h >= 3.0 * ts);
        // the cap: a nearly undamped mode does not stretch it without bound
        let h2 = step_horizon_s(&[Some(0.001)], &[1e-6]).unwrap();
        assert!((h2 - 200.0 * 0.01).abs() < 1e-12, "{h2}");
        assert_eq!(step_horizon_s(&[None], &[decay]), None);
    }
}
