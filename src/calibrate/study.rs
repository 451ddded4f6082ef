//! The closed-loop calibration study: simulated units drawn in the
//! tolerance box are "tested" on the bench ([`simulate_bench`]) with the ADC modules of
//! Table 2, calibrated ([`fit`]) and given their own compensator ([`unit_compensator`]);
//! the study checks the coverage of the fitted intervals, compares the unit's TRUE worst
//! cross error with the nominal and robust designs' compensators, and sweeps the ADC
//! resolution ([`super::resolution`]). Everything is a pure function of the config and its
//! seeds: units and noise come from SplitMix64 streams, per-unit work runs in parallel
//! (rayon) but is collected in order, so a rerun gives the same numbers bit for bit.

use super::{
    default_unit_spec, demodulate, fit, pool_sigma, unit_compensator, worst_cross_error_pct,
    Demodulated, Identifiable, Observation, UNIT_BAND_HZ,
};
use crate::model::adc::{table2, AdcModule};
use crate::model::bench_sim::{
    simulate_bench, tests_of_plan, AdcModel, BenchSimOptions, PlannedTest, SimTest,
};
use crate::model::unit::{Unit, UnitLoop};
use crate::spec::DesignFile;
use crate::util::rng::SplitMix64;
use rayon::prelude::*;

/// Points of the log grid of every worst cross error over [`UNIT_BAND_HZ`].
pub const WORST_POINTS: usize = 400;

/// Sizes and settings of the study; [`StudyConfig::default`] is what
/// `dtg-synth calibration-study` runs.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyConfig {
    /// Seed of the stream that draws the units in the tolerance box.
    pub box_seed: u64,
    /// Coverage runs: (module name, sample rate Hz, units).
    pub coverage_runs: Vec<(String, f64, usize)>,
    /// Whole periods recorded per test.
    pub periods: u32,
    /// ADC noise, LSB rms (added before rounding).
    pub noise_rms_lsb: f64,
    /// Measuring resistors R_x = R_y, Ω.
    pub resistor_ohm: f64,
    /// Units of the compensator comparison (the first ones of the box stream).
    pub comp_units: usize,
    /// ADC module and sample rate of the compensator comparison.
    pub comp_adc: (String, f64),
    /// LSBs of the idealised ADC of the resolution sweep, mV.
    pub sweep_lsb_mv: Vec<f64>,
    /// Record settings of the sweep: (sample rate Hz, periods); the first also runs the
    /// compensator criterion.
    pub sweep_records: Vec<(f64, u32)>,
    /// Units (seeds) per sweep point for the uncertainty criterion.
    pub sweep_units: usize,
    /// Units per sweep point for the compensator criterion (the first sweep record only).
    pub sweep_comp_units: usize,
}

impl Default for StudyConfig {
    fn default() -> Self {
        let mut runs: Vec<(String, f64, usize)> = table2()
            .into_iter()
            .map(|m| (m.name, 2000.0, 200))
            .collect();
        runs.push(("L-Card E14-440".into(), 20_000.0, 50));
        Self {
            box_seed: 2026,
            coverage_runs: runs,
            periods: 4,
            noise_rms_lsb: crate::model::bench_sim::DEFAULT_NOISE_RMS_LSB,
            resistor_ohm: 100.0,
            comp_units: 30,
            comp_adc: ("L-Card E14-440".into(), 2000.0),
            // 0.01 mV to 1 V, 2 points per decade
            sweep_lsb_mv: (0..=10)
                .map(|k| 0.01 * 10f64.powf(k as f64 / 2.0))
                .collect(),
            sweep_records: vec![(2000.0, 4), (20_000.0, 1)],
            sweep_units: 8,
            sweep_comp_units: 4,
        }
    }
}

/// Relative deviations of one unit from the nominal gyro: A, H and, per channel [x, y],
/// angle sensor, amplifier and torquer gains (factors near 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitDeviation {
    pub a: f64,
    pub h: f64,
    pub angle_sensor: [f64; 2],
    pub amplifier: [f64; 2],
    pub torquer: [f64; 2],
}

impl UnitDeviation {
    /// The unit built from a nominal one (amplifier built for the design's K).
    pub fn apply(&self, nominal: &Unit) -> Unit {
        let mut u = nominal.clone();
        u.a *= self.a;
        u.h *= self.h;
        for i in 0..2 {
            u.angle_sensor_gain[i] *= self.angle_sensor[i];
            u.amplifier_gain[i] *= self.amplifier[i];
            u.torquer_gain[i] *= self.torquer[i];
        }
        u
    }
}

/// Tolerance box: A ±5 %, H ±2 %, every gain ±3 % per channel.
pub const BOX_PCT: [f64; 3] = [5.0, 2.0, 3.0];

/// `n` units drawn uniformly and independently in the box, in the order of
/// tests/calibrate.rs (A, H, then per channel K_as, K_amp, K_tq).
pub fn draw_units(n: usize, seed: u64) -> Vec<UnitDeviation> {
    let mut rng = SplitMix64::new(seed);
    let mut d = |pct: f64| 1.0 + pct / 100.0 * (2.0 * rng.uniform_open0() - 1.0);
    (0..n)
        .map(|_| {
            let a = d(BOX_PCT[0]);
            let h = d(BOX_PCT[1]);
            let mut g = [[1.0; 2]; 3];
            for i in 0..2 {
                for row in g.iter_mut() {
                    row[i] = d(BOX_PCT[2]);
                }
            }
            UnitDeviation {
                a,
                h,
                angle_sensor: g[0],
                amplifier: g[1],
                torquer: g[2],
            }
        })
        .collect()
}

/// The design's nominal unit: the catalog gyro with the amplifier built for its K.
pub fn nominal_unit(d: &DesignFile) -> Unit {
    Unit::nominal(&d.gyro, d.gyro.implied_amplifier_gain(d.controller.gain()))
}

/// The Table 2 module called `name`.
pub fn module(name: &str) -> Option<AdcModule> {
    table2().into_iter().find(|m| m.name == name)
}

/// The bench run of one unit: plan, ADC, record settings.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchSetup {
    pub plan: Vec<PlannedTest>,
    pub adc: AdcModel,
    pub periods: u32,
    pub resistor_ohm: f64,
}

impl BenchSetup {
    /// The tests of plan points (f Hz, γ °), both axes, on `module` at `rate_hz`,
    /// quantised with the config's noise.
    pub fn new(points: &[(f64, f64)], module: AdcModule, rate_hz: f64, cfg: &StudyConfig) -> Self {
        Self::with_periods(points, module, rate_hz, cfg.periods, cfg)
    }
    pub fn with_periods(
        points: &[(f64, f64)],
        module: AdcModule,
        rate_hz: f64,
        periods: u32,
        cfg: &StudyConfig,
    ) -> Self {
        Self {
            plan: tests_of_plan(points),
            adc: AdcModel {
                module,
                sample_rate_hz: rate_hz,
                quantise: true,
                noise_rms_lsb: cfg.noise_rms_lsb,
            },
            periods,
            resistor_ohm: cfg.resistor_ohm,
        }
    }
}

/// Demodulated tests as `dtg-synth calibrate` makes them from a time-series record: the
/// sine fit of each voltage, residual variance pooled over the record in LSB, currents per
/// unit rate U/(R·w0).
pub fn observations(recs: &[SimTest], resistor_ohm: f64) -> Option<Vec<Observation>> {
    let mut d: Vec<Demodulated> = Vec::with_capacity(2 * recs.len());
    for r in recs {
        for u in [&r.u_x_v, &r.u_y_v] {
            d.push(demodulate(&r.t_s, u, r.test.omega_rad_s())?);
        }
    }
    let lsb: Vec<f64> = recs
        .iter()
        .flat_map(|r| [r.range.map_or(1.0, |g| g.lsb_v); 2])
        .collect();
    pool_sigma(&mut d, &lsb);
    Some(
        recs.iter()
            .enumerate()
            .map(|(k, r)| {
                let scale = resistor_ohm * r.test.rate_amplitude_dps().to_radians();
                let pair = [d[2 * k], d[2 * k + 1]];
                let peak = pair.iter().map(|x| x.amplitude.norm()).fold(0.0, f64::max);
                Observation {
                    axis: r.test.axis,
                    freq_hz: r.test.freq_hz,
                    response: pair.map(|x| x.amplitude / scale),
                    sigma: pair.map(|x| x.sigma.max(1e-12 * peak).max(1e-300) / scale),
                }
            })
            .collect(),
    )
}

/// One unit calibrated: its observations and the fit (None: simulation or fit failed).
pub struct Calibrated {
    pub obs: Vec<Observation>,
    pub fit: super::CalibrationFit,
    /// Distinct ranges used (± V) and their LSBs (V), in test order, deduplicated.
    pub ranges: Vec<(f64, f64)>,
}

/// Simulate the bench for the true unit loop `truth` (noise seed `seed`) and fit it,
/// starting from the design's nominal unit.
pub fn calibrate(
    truth: &UnitLoop,
    nominal: &Unit,
    setup: &BenchSetup,
    seed: u64,
) -> Option<Calibrated> {
    let opts = BenchSimOptions {
        resistor_ohm: setup.resistor_ohm,
        record_periods: setup.periods,
        seed,
        ..BenchSimOptions::default()
    };
    let recs = simulate_bench(truth, &setup.plan, &setup.adc, &opts).ok()?;
    let mut ranges: Vec<(f64, f64)> = Vec::new();
    for g in recs.iter().filter_map(|r| r.range) {
        if !ranges.iter().any(|r| r.0 == g.range_v) {
            ranges.push((g.range_v, g.lsb_v));
        }
    }
    let obs = observations(&recs, setup.resistor_ohm)?;
    let f = fit(&obs, &Identifiable::of_unit(nominal), &truth.shape).ok()?;
    Some(Calibrated {
        obs,
        fit: f,
        ranges,
    })
}

/// One unit of a coverage run.
#[derive(Debug, Clone, PartialEq)]
pub struct CoverageRecord {
    /// Index of the unit in the box stream (1-based).
    pub unit: usize,
    /// True identifiable parameters (order of `PARAM_NAMES`).
    pub truth: [f64; 5],
    pub fitted: [f64; 5],
    pub ci95: [[f64; 2]; 5],
    pub chi2_per_dof: f64,
    pub dof: usize,
}

impl CoverageRecord {
    pub fn covers(&self, i: usize) -> bool {
        self.ci95[i][0] <= self.truth[i] && self.truth[i] <= self.ci95[i][1]
    }
}

/// One module's coverage run.
#[derive(Debug, Clone, PartialEq)]
pub struct CoverageRun {
    pub module: AdcModule,
    pub sample_rate_hz: f64,
    /// Ranges used (± V, LSB V), over all units.
    pub ranges: Vec<(f64, f64)>,
    pub records: Vec<CoverageRecord>,
    /// Units whose simulation or fit failed (counted as not covered).
    pub failures: usize,
}

impl CoverageRun {
    /// Units attempted.
    pub fn units(&self) -> usize {
        self.records.len() + self.failures
    }
    pub fn covered(&self, i: usize) -> usize {
        self.records.iter().filter(|r| r.covers(i)).count()
    }
    pub fn mean_chi2_per_dof(&self) -> f64 {
        let n = self.records.len().max(1) as f64;
        self.records.iter().map(|r| r.chi2_per_dof).sum::<f64>() / n
    }
}

/// Noise seeds of the parts of the study: unit k (1-based) of coverage run i has noise
/// seed (i + 1)·SEED_STRIDE + k, of the compensator comparison on loop j
/// COMP_SEED_BASE + j·SEED_STRIDE + k, of sweep series i SWEEP_SEED_BASE + i·SEED_STRIDE + k
/// (every run independent of every other in its noise; one sweep series shares its seeds
/// over the LSBs, so its curve is smooth).
pub const SEED_STRIDE: u64 = 1_000_000;
pub const COMP_SEED_BASE: u64 = 100 * SEED_STRIDE;
pub const SWEEP_SEED_BASE: u64 = 200 * SEED_STRIDE;

/// The coverage run of one module on `units` (noise seed of unit k: `seed_base` + k).
pub fn coverage_run(
    design: &DesignFile,
    points: &[(f64, f64)],
    units: &[UnitDeviation],
    (module, rate_hz): (AdcModule, f64),
    seed_base: u64,
    cfg: &StudyConfig,
) -> CoverageRun {
    let nominal = nominal_unit(design);
    let setup = BenchSetup::new(points, module.clone(), rate_hz, cfg);
    type Ranged = (CoverageRecord, Vec<(f64, f64)>);
    let out: Vec<Option<Ranged>> = units
        .par_iter()
        .enumerate()
        .map(|(k, dev)| {
            let u = dev.apply(&nominal);
            let truth = UnitLoop::new(u.clone(), &design.controller, None);
            let c = calibrate(&truth, &nominal, &setup, seed_base + k as u64 + 1)?;
            let rec = CoverageRecord {
                unit: k + 1,
                truth: Identifiable::of_unit(&u).values(),
                fitted: c.fit.params.values(),
                ci95: [0, 1, 2, 3, 4].map(|i| c.fit.ci95(i)),
                chi2_per_dof: c.fit.chi2_per_dof(),
                dof: c.fit.dof,
            };
            Some((rec, c.ranges))
        })
        .collect();
    let mut run = CoverageRun {
        module,
        sample_rate_hz: rate_hz,
        ranges: Vec::new(),
        records: Vec::new(),
        failures: 0,
    };
    for o in out {
        match o {
            Some((rec, ranges)) => {
                for r in ranges {
                    if !run.ranges.contains(&r) {
                        run.ranges.push(r);
                    }
                }
                run.records.push(rec);
            }
            None => run.failures += 1,
        }
    }
    run.ranges.sort_by(|a, b| a.0.total_cmp(&b.0));
    run
}

/// The central acceptance band [lo, hi] of a count covered of `n` when each interval
/// covers with probability `p`: the largest lo with P(X < lo) ≤ (1 − level)/2 and the
/// smallest hi with P(X > hi) ≤ (1 − level)/2, X ~ Binomial(n, p) (exact, log-space pmf).
pub fn binomial_band(n: usize, p: f64, level: f64) -> (usize, usize) {
    let tail = (1.0 - level) / 2.0;
    let ln_pmf = |k: usize| ln_choose(n, k) + k as f64 * p.ln() + (n - k) as f64 * (1.0 - p).ln();
    let pmf: Vec<f64> = (0..=n).map(|k| ln_pmf(k).exp()).collect();
    let mut lo = 0;
    let mut below = 0.0;
    while lo < n && below + pmf[lo] <= tail {
        below += pmf[lo];
        lo += 1;
    }
    let mut hi = n;
    let mut above = 0.0;
    while hi > 0 && above + pmf[hi] <= tail {
        above += pmf[hi];
        hi -= 1;
    }
    (lo, hi)
}

/// ln C(n, k) as a sum of logs (exact enough for n up to 10⁵).
fn ln_choose(n: usize, k: usize) -> f64 {
    let k = k.min(n - k);
    (0..k).map(|i| ((n - i) as f64 / (i + 1) as f64).ln()).sum()
}

/// One unit of the compensator comparison on one loop design: TRUE worst cross error over
/// [`UNIT_BAND_HZ`] (both axes, percent) of the unit's real loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CompRecord {
    pub unit: usize,
    /// The loop alone.
    pub none_pct: f64,
    /// The design's own (fixed) compensator.
    pub design_pct: f64,
    /// The unit-specific compensator designed on the fitted model.
    pub unit_pct: f64,
    /// The unit compensator's worst on the fitted model (what calibrate predicts).
    pub predicted_pct: f64,
}

/// The comparison on one loop design.
#[derive(Debug, Clone, PartialEq)]
pub struct LoopComparison {
    pub design: String,
    pub records: Vec<CompRecord>,
    /// Units whose simulation, fit or compensator design failed.
    pub failures: Vec<usize>,
}

/// The unit compensator against the design's compensator, unit by unit, on `design`'s loop.
pub fn compare_compensators(
    design: &DesignFile,
    points: &[(f64, f64)],
    units: &[UnitDeviation],
    seed_base: u64,
    cfg: &StudyConfig,
) -> LoopComparison {
    let nominal = nominal_unit(design);
    let module = module(&cfg.comp_adc.0).unwrap_or_else(|| table2()[0].clone());
    let setup = BenchSetup::new(points, module, cfg.comp_adc.1, cfg);
    let spec = default_unit_spec();
    let lp = &design.controller;
    let out: Vec<Result<CompRecord, usize>> = units
        .par_iter()
        .enumerate()
        .map(|(k, dev)| {
            let truth = UnitLoop::new(dev.apply(&nominal), lp, None);
            let seed = seed_base + k as u64 + 1;
            let c = calibrate(&truth, &nominal, &setup, seed).ok_or(k + 1)?;
            let des = unit_compensator(&c.fit.params, lp, &spec).map_err(|_| k + 1)?;
            let fitted = c.fit.params.representative(lp);
            let w =
                |ul: &UnitLoop, comp| worst_cross_error_pct(ul, comp, UNIT_BAND_HZ, WORST_POINTS);
            Ok(CompRecord {
                unit: k + 1,
                none_pct: w(&truth, None),
                design_pct: w(&truth, design.compensator.as_ref()),
                unit_pct: w(&truth, Some(&des.c)),
                predicted_pct: w(&fitted, Some(&des.c)),
            })
        })
        .collect();
    let mut cmp = LoopComparison {
        design: design.name.clone(),
        records: Vec::new(),
        failures: Vec::new(),
    };
    for o in out {
        match o {
            Ok(r) => cmp.records.push(r),
            Err(k) => cmp.failures.push(k),
        }
    }
    cmp
}

/// Median of values (mean of the middle two for an even count; NaN when empty).
pub fn median(v: &[f64]) -> f64 {
    let mut s: Vec<f64> = v.iter().copied().filter(|x| !x.is_nan()).collect();
    s.sort_by(f64::total_cmp);
    match s.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => s[n / 2],
        n => 0.5 * (s[n / 2 - 1] + s[n / 2]),
    }
}

/// The whole study.
#[derive(Debug, Clone, PartialEq)]
pub struct Study {
    pub config: StudyConfig,
    /// Bench plan points (f Hz, γ °) and rate amplitude, °/s.
    pub points: Vec<(f64, f64)>,
    pub coverage: Vec<CoverageRun>,
    /// [nominal-designed loop, robust loop].
    pub comparisons: [LoopComparison; 2],
    pub resolution: super::resolution::ResolutionStudy,
    pub nominal_design: String,
    pub robust_design: String,
}

/// Run the study: `nominal` (a loop with its nominal-designed compensator, e.g.
/// results/mg4_comp/design.yaml) and `robust` (results/mg4_robust/design.yaml) on the
/// bench plan `points` (f Hz, γ °).
pub fn run_study(
    nominal: &DesignFile,
    robust: &DesignFile,
    points: &[(f64, f64)],
    cfg: &StudyConfig,
) -> Study {
    let n_max = cfg
        .coverage_runs
        .iter()
        .map(|r| r.2)
        .chain([cfg.comp_units, cfg.sweep_units, cfg.sweep_comp_units])
        .max()
        .unwrap_or(0);
    let units = draw_units(n_max, cfg.box_seed);
    let coverage = cfg
        .coverage_runs
        .iter()
        .enumerate()
        .filter_map(|(i, (name, rate, n))| {
            let m = module(name)?;
            let base = (i as u64 + 1) * SEED_STRIDE;
            Some(coverage_run(
                nominal,
                points,
                &units[..*n],
                (m, *rate),
                base,
                cfg,
            ))
        })
        .collect();
    let comp = &units[..cfg.comp_units];
    let comparisons = [
        compare_compensators(nominal, points, comp, COMP_SEED_BASE, cfg),
        compare_compensators(robust, points, comp, COMP_SEED_BASE + SEED_STRIDE, cfg),
    ];
    let resolution = super::resolution::resolution_study(nominal, points, &units, cfg);
    Study {
        config: cfg.clone(),
        points: points.to_vec(),
        coverage,
        comparisons,
        resolution,
        nominal_design: nominal.name.clone(),
        robust_design: robust.name.clone(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// P(X ≤ k) of Binomial(n, p) by direct products (independent of the log-space pmf),
    /// the pmf built down from P(X = n) = p^n (P(X = 0) = 0.05^n underflows for n = 400).
    fn cdf(n: usize, p: f64, k: usize) -> f64 {
        let mut pmf = vec![0.0; n + 1];
        pmf[n] = p.powi(n as i32);
        for j in (1..=n).rev() {
            pmf[j - 1] = pmf[j] * j as f64 / (n - j + 1) as f64 * (1.0 - p) / p;
        }
        pmf[..=k.min(n)].iter().sum()
    }

    #[test]
    fn binomial_band_tails_are_at_most_2_5_percent_and_maximal() {
        for n in [50usize, 200, 400] {
            let (lo, hi) = binomial_band(n, 0.95, 0.95);
            // P(X < lo) ≤ 0.025 < P(X < lo + 1); P(X > hi) ≤ 0.025 < P(X > hi − 1)
            assert!(
                cdf(n, 0.95, lo - 1) <= 0.025 && cdf(n, 0.95, lo) > 0.025,
                "{n}"
            );
            assert!(1.0 - cdf(n, 0.95, hi) <= 0.025 + 1e-12, "{n}");
            assert!(1.0 - cdf(n, 0.95, hi - 1) > 0.025, "{n}");
        }
        // n = 400: mean 380, sd 4.36; the normal approximation gives 371.5..388.5
        let (lo, hi) = binomial_band(400, 0.95, 0.95);
        assert!(
            (371..=373).contains(&lo) && (387..=389).contains(&hi),
            "{lo} {hi}"
        );
    }

    #[test]
    fn units_stay_in_the_box_and_follow_the_seed() {
        let u = draw_units(300, 9);
        assert_eq!(u, draw_units(300, 9));
        let within = |x: f64, pct: f64| (x - 1.0).abs() <= pct / 100.0;
        for d in &u {
            assert!(within(d.a, 5.0) && within(d.h, 2.0));
            for i in 0..2 {
                assert!(within(d.angle_sensor[i], 3.0) && within(d.amplifier[i], 3.0));
                assert!(within(d.torquer[i], 3.0));
            }
        }
        // spread over the box: some A beyond ±4 %
        assert!(u.iter().any(|d| d.a > 1.04) && u.iter().any(|d| d.a < 0.96));
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), 2.5);
    }
}
