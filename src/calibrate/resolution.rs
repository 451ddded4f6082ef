//! The ADC-resolution sweep of the calibration study: an idealised ADC
//! (one range holding every signal, LSB set directly, the same noise in LSB as the study)
//! records the bench tests of simulated units; at each LSB the fit's relative 95 %
//! uncertainty of the smallest cross error is measured, and the unit compensator is
//! compared with the nominal one. The closed form of that uncertainty: a sine fit of N
//! uniform samples over whole periods has standard error σ_s·sqrt(2/N) on each part of the
//! amplitude, σ_s the per-sample error, and with n LSB rms of Gaussian noise before rounding
//! σ_s = LSB·sqrt(n² + 1/12) (rounding adds a uniform error of variance LSB²/12, independent
//! of the signal once the noise dithers it). So the relative 95 % uncertainty of an
//! amplitude U is 1.96·LSB·sqrt(n² + 1/12)·sqrt(2/N)/U, and the LSB at which it reaches Δ is
//! [`closed_form_threshold_v`]: it grows as sqrt(N), unlike the paper's rule U ≥ U_min/Δ
//! for a single reading.

use super::study::{
    calibrate, median, nominal_unit, BenchSetup, StudyConfig, UnitDeviation, SEED_STRIDE,
    SWEEP_SEED_BASE, WORST_POINTS,
};
use super::{default_unit_spec, unit_compensator, worst_cross_error_pct, UNIT_BAND_HZ};
use crate::model::adc::AdcModule;
use crate::model::unit::UnitLoop;
use crate::spec::DesignFile;
use num_complex::Complex64;
use rayon::prelude::*;
use std::f64::consts::TAU;

/// Two-sided 95 % quantile of the normal distribution (the pooled σ has thousands of
/// residual degrees of freedom).
pub const Z95: f64 = 1.959_963_984_540_054;

/// The paper's relative measurement error Δ (1 %: U ≥ 100·U_min).
pub const DELTA: f64 = 0.01;

/// Per-sample error of the ADC, V: noise n LSB rms plus rounding, LSB·sqrt(n² + 1/12).
pub fn sample_sigma_v(lsb_v: f64, noise_rms_lsb: f64) -> f64 {
    lsb_v * (noise_rms_lsb * noise_rms_lsb + 1.0 / 12.0).sqrt()
}

/// Standard error of each part of a fitted amplitude from N samples, V.
pub fn amplitude_sigma_v(lsb_v: f64, noise_rms_lsb: f64, samples: usize) -> f64 {
    sample_sigma_v(lsb_v, noise_rms_lsb) * (2.0 / samples as f64).sqrt()
}

/// The LSB (V) at which the relative 95 % uncertainty Z95·σ/U of an amplitude U fitted
/// from N samples reaches `delta`.
pub fn closed_form_threshold_v(u_v: f64, noise_rms_lsb: f64, samples: usize, delta: f64) -> f64 {
    delta * u_v / (Z95 * amplitude_sigma_v(1.0, noise_rms_lsb, samples))
}

/// One unit at one LSB.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepUnit {
    pub unit: usize,
    /// Relative 95 % uncertainty of the smallest-cross test's cross error, Z95·σ/|value|, %.
    pub rel_u95_pct: f64,
    /// (|measured| − |true|)/|true| of that cross amplitude.
    pub rel_error: f64,
    /// Relative 95 % half-width of the fitted A/H, %.
    pub a_over_h_u95_pct: f64,
}

/// One LSB of a sweep series.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    pub lsb_mv: f64,
    pub units: Vec<SweepUnit>,
    pub failures: usize,
    /// Compensator criterion (first series only): per unit (unit-comp %, design-comp %),
    /// true worst cross error over the band.
    pub comp: Vec<(f64, f64)>,
    pub comp_failures: usize,
}

impl SweepPoint {
    pub fn median_rel_u95_pct(&self) -> f64 {
        median(&self.units.iter().map(|u| u.rel_u95_pct).collect::<Vec<_>>())
    }
    /// Rms of the actual relative error of the cross amplitude over the units.
    pub fn rms_rel_error(&self) -> f64 {
        let n = self.units.len().max(1) as f64;
        (self.units.iter().map(|u| u.rel_error.powi(2)).sum::<f64>() / n).sqrt()
    }
    /// Units whose unit compensator beats the design's.
    pub fn comp_wins(&self) -> usize {
        self.comp.iter().filter(|(u, d)| u < d).count()
    }
}

/// One record setting swept over the LSBs.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSeries {
    pub sample_rate_hz: f64,
    pub periods: u32,
    /// Samples of the smallest-cross test.
    pub samples: usize,
    pub points: Vec<SweepPoint>,
    /// LSB where the median relative 95 % uncertainty crosses Δ (log-log interpolation
    /// between sweep points), mV; None if it does not within the sweep.
    pub threshold_mv: Option<f64>,
    /// [`closed_form_threshold_v`] for the nominal unit's smallest cross voltage, mV.
    pub closed_form_mv: f64,
}

/// The resolution part of the study.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolutionStudy {
    /// The test with the smallest cross voltage (index into the plan's tests) and its
    /// frequency, Hz.
    pub min_cross_test: usize,
    pub min_cross_freq_hz: f64,
    /// The nominal unit's cross voltage in that test, V.
    pub min_cross_voltage_v: f64,
    /// Frequency where the nominal unit's cross voltage (rate amplitude of the plan)
    /// reaches 30 mV, the "tens of mV" behind the paper's 0.3 mV (None: not in 0.1-20 Hz).
    pub freq_of_30_mv_hz: Option<f64>,
    pub series: Vec<SweepSeries>,
}

impl ResolutionStudy {
    /// First LSB (mV) of the compensator series at which some unit's own compensator no
    /// longer beats the design's (None: it beats it at every LSB of the sweep).
    pub fn comp_first_loss_mv(&self) -> Option<f64> {
        let s = self.series.first()?;
        s.points
            .iter()
            .find(|p| !p.comp.is_empty() && (p.comp_wins() < p.comp.len() || p.comp_failures > 0))
            .map(|p| p.lsb_mv)
    }
}

/// An idealised ADC: one range holding every signal (32 bits), LSB `lsb_v`.
pub fn ideal_adc(lsb_v: f64) -> AdcModule {
    AdcModule {
        name: "idealised ADC".into(),
        bits: 32,
        ranges_v: vec![lsb_v * 2f64.powi(31)],
        resolution_mv: vec![lsb_v * 1e3],
        max_sample_rate_hz: 1e9,
        printed_value_doubtful: false,
        note: None,
        qualification_sample_rate_hz: None,
    }
}

/// Cross amplitude (V) of test `k` of the plan for the loop `ul`, and its channel index.
fn cross_voltage(ul: &UnitLoop, setup: &BenchSetup, k: usize) -> (f64, usize) {
    let t = &setup.plan[k];
    let j = ul.current_response(Complex64::new(0.0, t.omega_rad_s()));
    // the cross current of a test about axis i is J_i (Observation::main_cross)
    let (i, c) = (t.axis.index(), t.axis.index());
    let w0 = t.rate_amplitude_dps().to_radians();
    (j[c][i].norm() * w0 * setup.resistor_ohm, c)
}

/// The LSB (mV) where `y` (increasing with LSB) crosses `level`, log-log interpolated.
pub fn crossing_mv(xy: &[(f64, f64)], level: f64) -> Option<f64> {
    xy.windows(2).find_map(|w| {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        (y0 < level && y1 >= level).then(|| {
            let t = (level.ln() - y0.ln()) / (y1.ln() - y0.ln());
            (x0.ln() + t * (x1.ln() - x0.ln())).exp()
        })
    })
}

/// Frequency (Hz, in 0.1-20 Hz) where the cross voltage of `ul` at rate amplitude
/// `rate_dps` reaches `u_v`, by bisection (the cross voltage grows with f there).
fn freq_of_cross_voltage(ul: &UnitLoop, rate_dps: f64, r_ohm: f64, u_v: f64) -> Option<f64> {
    let u = |f: f64| {
        let j = ul.current_response(Complex64::new(0.0, TAU * f));
        j[0][0].norm() * rate_dps.to_radians() * r_ohm
    };
    let (mut lo, mut hi) = (0.1f64, 20.0f64);
    if !(u(lo) < u_v && u(hi) >= u_v) {
        return None;
    }
    for _ in 0..60 {
        let mid = (lo * hi).sqrt();
        if u(mid) < u_v {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// One unit at one LSB: calibrate and read the smallest-cross test; with `comp`, design the
/// unit compensator and return its true worst cross error.
fn sweep_unit(
    design: &DesignFile,
    setup: &BenchSetup,
    dev: &UnitDeviation,
    (k_unit, seed): (usize, u64),
    min_test: usize,
    comp: bool,
) -> (Option<SweepUnit>, Option<Option<f64>>) {
    let nominal = nominal_unit(design);
    let lp = &design.controller;
    let truth = UnitLoop::new(dev.apply(&nominal), lp, None);
    let Some(c) = calibrate(&truth, &nominal, setup, seed) else {
        return (None, comp.then_some(None));
    };
    let (u_true, ch) = cross_voltage(&truth, setup, min_test);
    let o = &c.obs[min_test];
    let scale = setup.resistor_ohm * setup.plan[min_test].rate_amplitude_dps().to_radians();
    let measured = o.response[ch].norm();
    let su = SweepUnit {
        unit: k_unit,
        rel_u95_pct: Z95 * o.sigma[ch] / measured * 100.0,
        rel_error: measured * scale / u_true - 1.0,
        a_over_h_u95_pct: (c.fit.ci95(0)[1] / c.fit.ci95(0)[0]).ln() / 2.0 * 100.0,
    };
    let worst = comp.then(|| {
        let des = unit_compensator(&c.fit.params, lp, &default_unit_spec()).ok()?;
        Some(worst_cross_error_pct(
            &truth,
            Some(&des.c),
            UNIT_BAND_HZ,
            WORST_POINTS,
        ))
    });
    (Some(su), worst)
}

/// One sweep unit's outcome at LSB index p: (p, unit, its fit if measured and usable,
/// whether it is measured, its unit compensator's worst cross error if compared).
type UnitOutcome = (usize, usize, Option<SweepUnit>, bool, Option<Option<f64>>);

/// The sweep points of one series from its units' outcomes (`design_worst`: the design
/// compensator's worst cross error per unit).
fn tally(lsb_mv: &[f64], out: Vec<UnitOutcome>, design_worst: &[f64]) -> Vec<SweepPoint> {
    let mut pts: Vec<SweepPoint> = lsb_mv
        .iter()
        .map(|&lsb_mv| SweepPoint {
            lsb_mv,
            units: Vec::new(),
            failures: 0,
            comp: Vec::new(),
            comp_failures: 0,
        })
        .collect();
    for (p, u, su, meas, worst) in out {
        match (su, meas) {
            (Some(s), _) => pts[p].units.push(s),
            (None, true) => pts[p].failures += 1,
            _ => {}
        }
        match worst {
            Some(Some(w)) => pts[p].comp.push((w, design_worst[u])),
            Some(None) => pts[p].comp_failures += 1,
            None => {}
        }
    }
    pts
}

/// The resolution sweep on `design`'s loop (its compensator is the one the unit
/// compensator must beat) with the first units of `units`.
pub fn resolution_study(
    design: &DesignFile,
    points: &[(f64, f64)],
    units: &[UnitDeviation],
    cfg: &StudyConfig,
) -> ResolutionStudy {
    let nominal = nominal_unit(design);
    let nominal_loop = UnitLoop::new(nominal.clone(), &design.controller, None);
    let probe = BenchSetup::new(points, ideal_adc(1e-3), 2000.0, cfg);
    let (min_cross_test, min_cross_voltage_v) = (0..probe.plan.len())
        .map(|k| (k, cross_voltage(&nominal_loop, &probe, k).0))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or((0, f64::NAN));
    let rate_dps = probe.plan.first().map_or(10.0, |t| t.rate_amplitude_dps());
    let freq_of_30_mv_hz = freq_of_cross_voltage(&nominal_loop, rate_dps, cfg.resistor_ohm, 30e-3);
    let n_units = cfg.sweep_units.max(cfg.sweep_comp_units).min(units.len());
    // the design compensator's worst per unit does not depend on the LSB
    let design_worst: Vec<f64> = units[..cfg.sweep_comp_units.min(units.len())]
        .iter()
        .map(|d| {
            let truth = UnitLoop::new(d.apply(&nominal), &design.controller, None);
            worst_cross_error_pct(
                &truth,
                design.compensator.as_ref(),
                UNIT_BAND_HZ,
                WORST_POINTS,
            )
        })
        .collect();
    let series = cfg
        .sweep_records
        .iter()
        .enumerate()
        .map(|(si, &(rate, periods))| {
            let jobs: Vec<(usize, usize)> = (0..cfg.sweep_lsb_mv.len())
                .flat_map(|p| (0..n_units).map(move |u| (p, u)))
                .collect();
            let out: Vec<_> = jobs
                .par_iter()
                .map(|&(p, u)| {
                    let lsb_v = cfg.sweep_lsb_mv[p] * 1e-3;
                    let setup =
                        BenchSetup::with_periods(points, ideal_adc(lsb_v), rate, periods, cfg);
                    let comp = si == 0 && u < design_worst.len();
                    let meas = u < cfg.sweep_units;
                    let seed = SWEEP_SEED_BASE + si as u64 * SEED_STRIDE + u as u64 + 1;
                    let (su, worst) = sweep_unit(
                        design,
                        &setup,
                        &units[u],
                        (u + 1, seed),
                        min_cross_test,
                        comp,
                    );
                    (p, u, su.filter(|_| meas), meas, worst)
                })
                .collect();
            let pts = tally(&cfg.sweep_lsb_mv, out, &design_worst);
            let samples =
                (periods as f64 * rate / probe.plan[min_cross_test].freq_hz).round() as usize;
            let xy: Vec<(f64, f64)> = pts
                .iter()
                .map(|p| (p.lsb_mv, p.median_rel_u95_pct()))
                .collect();
            SweepSeries {
                sample_rate_hz: rate,
                periods,
                samples,
                threshold_mv: crossing_mv(&xy, DELTA * 100.0),
                closed_form_mv: closed_form_threshold_v(
                    min_cross_voltage_v,
                    cfg.noise_rms_lsb,
                    samples,
                    DELTA,
                ) * 1e3,
                points: pts,
            }
        })
        .collect();
    ResolutionStudy {
        min_cross_test,
        min_cross_freq_hz: probe
            .plan
            .get(min_cross_test)
            .map_or(f64::NAN, |t| t.freq_hz),
        min_cross_voltage_v,
        freq_of_30_mv_hz,
        series,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_form_inverts_the_uncertainty() {
        // at the threshold LSB, Z95·σ/U = Δ exactly; it scales with sqrt(N)
        let (u, n) = (4.3e-3, 8000);
        let lsb = closed_form_threshold_v(u, 0.5, n, DELTA);
        let rel = Z95 * amplitude_sigma_v(lsb, 0.5, n) / u;
        assert!((rel - DELTA).abs() < 1e-15);
        let r = closed_form_threshold_v(u, 0.5, 4 * n, DELTA) / lsb;
        assert!((r - 2.0).abs() < 1e-12);
        // 0.5 LSB noise plus rounding: sqrt(0.25 + 1/12) = 1/sqrt(3) LSB per sample
        assert!((sample_sigma_v(1.0, 0.5) - 1.0 / 3f64.sqrt()).abs() < 1e-15);
        // hand value: 0.01·4.3 mV/(1.959964·0.57735·sqrt(2/8000)) = 0.043/0.0178923 = 2.4033 mV
        assert!((lsb * 1e3 - 2.4033).abs() < 1e-3, "{}", lsb * 1e3);
    }

    #[test]
    fn crossing_interpolates_log_log() {
        // y = x²: crosses 1 at x = 1 between 0.5 and 2
        let xy = [(0.25, 0.0625), (0.5, 0.25), (2.0, 4.0), (4.0, 16.0)];
        assert!((crossing_mv(&xy, 1.0).unwrap() - 1.0).abs() < 1e-12);
        assert_eq!(crossing_mv(&xy, 100.0), None);
        let a = ideal_adc(3e-4);
        assert!((2.0 * a.ranges_v[0] / 2f64.powi(32) - 3e-4).abs() < 1e-18);
    }
}
