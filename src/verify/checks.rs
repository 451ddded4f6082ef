//! Requirement checks: each requirement present in a [`Requirements`] compared with the
//! verifier's [`Metrics`], plus the implicit stability check.
//!
//! Conventions (also in README.md):
//! - `stable` (always checked): every closed-loop pole (root of the characteristic
//!   polynomial) has a negative real part; the value is max Re p, 1/s.
//! - `bandwidth_hz` (min): the -3 dB bandwidth of the main channel. If |main| never falls
//!   below 1/√2 within the verifier's search range, the bandwidth is "above range": the
//!   check is met and its value is the upper end of the range.
//! - `gain_margin_db`, `phase_margin_deg` (min): loop-at-a-time (classical) margins, the
//!   minimum over every crossing. No crossover at all means an infinite margin: the check
//!   is met and its value is None (null in JSON).
//! - `cross_error_pct` (max): |cross| in percent of the input rate at `cross_error_at_hz`,
//!   or the worst over `cross_error_band_hz` when a band is given.
//! - `peak_db` (max), `overshoot_pct` (max): main-channel peak and step overshoot.
//! - `simultaneous_gain_margin_db`, `simultaneous_phase_margin_deg` (min): the same gain
//!   (phase) change in both channels, from the complex loop over ±ω.
//! - `disk_margin_db`, `disk_margin_deg` (min): balanced disk margin of the 2×2 loop,
//!   α = 1/max σ_max((S − T)/2); `sensitivity_peak_db`, `complementary_peak_db` (max):
//!   peaks of σ_max of S and T; `min_damping`, `min_decay_rate_per_s` (min): of the
//!   closed-loop poles. An unstable loop meets none of these.
//!
//! With a compensator every channel figure is of the compensated outputs.
//!
//! Each requirement has its own check fn; `check_one` dispatches on [`Requirement`] with an
//! exhaustive match, so a new requirement is a new variant plus its check fn.

use crate::model::{Compensator, RateSensor};
use crate::spec::Requirements;
pub use crate::spec::{Kind, Requirement};
use crate::verify::{self, Metrics};

/// One requirement compared with its metric.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Check {
    /// The requirement (`Stable` for the implicit stability check).
    pub requirement: Requirement,
    pub limit: f64,
    /// The metric; None where it does not exist (no crossover: infinite margin; no
    /// bandwidth found).
    pub value: Option<f64>,
    pub met: bool,
    /// How the value was obtained where that is not obvious (frequency, band, "above range").
    pub note: String,
}

/// Cross error (percent of the input rate) at `f_hz` of the outputs: from the metrics when
/// the verifier evaluated that frequency, else evaluated from the model.
pub fn cross_error_at(rs: &RateSensor, comp: Option<&Compensator>, m: &Metrics, f_hz: f64) -> f64 {
    m.outputs()
        .cross_error_pct
        .iter()
        .find(|(f, _)| *f == f_hz)
        .map(|&(_, v)| v)
        .unwrap_or_else(|| 100.0 * outputs_of(rs, comp, m, f_hz).1.norm())
}

/// The outputs (main, cross) at `f_hz` of the loop `m` is of: the sampled loop's when `m`
/// has a sampling (NaN where that loop cannot be built, which `m` shows it can).
fn outputs_of(
    rs: &RateSensor,
    comp: Option<&Compensator>,
    m: &Metrics,
    f_hz: f64,
) -> (num_complex::Complex64, num_complex::Complex64) {
    match m.sampling {
        None => verify::outputs_hz(rs, comp, f_hz),
        Some(s) => verify::sampled::outputs_hz(rs, s, comp, f_hz).unwrap_or_else(|_| {
            let nan = num_complex::Complex64::new(f64::NAN, f64::NAN);
            (nan, nan)
        }),
    }
}

/// The worst cross error over `band` Hz of the loop `m` is of, percent, and where:
/// (Hz, percent), on the unit circle when `m` has a sampling.
pub fn band_cross_error_of(
    rs: &RateSensor,
    comp: Option<&Compensator>,
    m: &Metrics,
    band: [f64; 2],
) -> (f64, f64) {
    match m.sampling {
        None => verify::worst_cross_error_pct(rs, comp, band),
        Some(s) => {
            verify::sampled::worst_cross_error_pct(rs, s, comp, band).unwrap_or((band[1], f64::NAN))
        }
    }
}

/// Bandwidth of the outputs as checked: (value, above_range). `above_range` is true when
/// |main| stays above 1/√2 up to the top of the search range (value: that top, Hz).
pub fn bandwidth_value(
    rs: &RateSensor,
    comp: Option<&Compensator>,
    m: &Metrics,
) -> (Option<f64>, bool) {
    match m.outputs().bandwidth_hz {
        Some(b) => (Some(b), false),
        None => {
            let top = m.freq_range_hz[1];
            let main_top = outputs_of(rs, comp, m, top).0.norm();
            if main_top.is_finite() && main_top >= std::f64::consts::FRAC_1_SQRT_2 {
                (Some(top), true)
            } else {
                (None, false)
            }
        }
    }
}

fn fmt_hz(f: f64) -> String {
    format!("{f}")
}

/// One check per requirement present, after the implicit `stable` check, in the order of
/// [`Requirement::STATED`].
pub fn check(
    req: &Requirements,
    rs: &RateSensor,
    comp: Option<&Compensator>,
    m: &Metrics,
) -> Vec<Check> {
    let ctx = Context {
        req,
        rs,
        comp,
        m,
        which: if comp.is_some() {
            "compensated outputs"
        } else {
            "loop outputs"
        },
    };
    std::iter::once(Requirement::Stable)
        .chain(Requirement::STATED)
        .filter_map(|r| req.limit(r).map(|limit| check_one(&ctx, r, limit)))
        .collect()
}

/// What every check reads: the spec, the loop, the compensator, the metrics, and which
/// outputs the channel figures are of.
struct Context<'a> {
    req: &'a Requirements,
    rs: &'a RateSensor,
    comp: Option<&'a Compensator>,
    m: &'a Metrics,
    which: &'static str,
}

/// The check of one requirement against its limit.
fn check_one(ctx: &Context, r: Requirement, limit: f64) -> Check {
    match r {
        Requirement::Stable => check_stable(ctx, limit),
        Requirement::BandwidthHz => check_bandwidth(ctx, limit),
        Requirement::GainMarginDb => check_gain_margin(ctx, limit),
        Requirement::PhaseMarginDeg => check_phase_margin(ctx, limit),
        Requirement::CrossErrorPct => check_cross_error(ctx, limit),
        Requirement::PeakDb => check_peak(ctx, limit),
        Requirement::OvershootPct => check_overshoot(ctx, limit),
        Requirement::SimultaneousGainMarginDb => check_simultaneous_gain_margin(ctx, limit),
        Requirement::SimultaneousPhaseMarginDeg => check_simultaneous_phase_margin(ctx, limit),
        Requirement::DiskMarginDb => check_disk_gain_margin(ctx, limit),
        Requirement::DiskMarginDeg => check_disk_phase_margin(ctx, limit),
        Requirement::SensitivityPeakDb => check_sensitivity_peak(ctx, limit),
        Requirement::ComplementaryPeakDb => check_complementary_peak(ctx, limit),
        Requirement::MinDamping => check_min_damping(ctx, limit),
        Requirement::MinDecayRatePerS => check_min_decay_rate(ctx, limit),
        Requirement::SettlingTimeS => check_settling_time(ctx, limit),
        Requirement::RateNoiseDpsRms => check_rate_noise(ctx, limit),
        Requirement::RateRangeDps => check_rate_range(ctx, limit),
    }
}

/// Why an electronics requirement has no figure.
#[derive(Debug, Clone, PartialEq)]
enum NotJudged {
    NoBlock,
    NoNoise,
    NoTorqueLimit,
    /// The sampled loop cannot be built.
    Loop(crate::model::lti::LtiError),
}

impl std::fmt::Display for NotJudged {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NoBlock => f.write_str("no `electronics:` to judge it with"),
            Self::NoNoise => f.write_str("no noise source and band in `electronics:`"),
            Self::NoTorqueLimit => f.write_str("no torque limit in `electronics:`"),
            Self::Loop(e) => write!(f, "{e}"),
        }
    }
}

/// The electronics figures of the loop, or why there are none.
fn electronics_of(ctx: &Context) -> Result<verify::electronics::ElectronicsFigures, NotJudged> {
    let e = ctx.req.electronics.as_ref().ok_or(NotJudged::NoBlock)?;
    verify::electronics::electronics_figures(e, ctx.rs, ctx.m).map_err(NotJudged::Loop)
}

/// The rms rate noise over the noise band (the loop's outputs, before any compensator);
/// an unstable loop has no steady-state noise and never meets it.
fn check_rate_noise(ctx: &Context, limit: f64) -> Check {
    let noise = electronics_of(ctx).and_then(|f| f.noise.ok_or(NotJudged::NoNoise));
    let (value, note) = match noise {
        Ok(n) => {
            let adc = match n.adc_rad_per_rthz {
                Some(_) => " and ADC quantization",
                None => "",
            };
            (
                Some(n.rms_dps),
                format!(
                    "pickoff noise{adc} through the {} loop, rms over [{}, {}] Hz \
                     (one-sided), loop outputs",
                    if n.rate_hz.is_some() {
                        "sampled"
                    } else {
                        "analog"
                    },
                    fmt_hz(n.band_hz[0]),
                    fmt_hz(n.band_hz[1])
                ),
            )
        }
        Err(why) => (None, why.to_string()),
    };
    Check {
        requirement: Requirement::RateNoiseDpsRms,
        limit,
        value,
        met: ctx.m.stable && value.is_some_and(|v| v.is_finite() && v <= limit),
        note,
    }
}

/// The largest measurable rate, torque limit / H (no dependence on the controller).
fn check_rate_range(ctx: &Context, limit: f64) -> Check {
    let t = electronics_of(ctx).and_then(|f| f.torquer.ok_or(NotJudged::NoTorqueLimit));
    let (value, note) = match t {
        Ok(t) => (
            Some(t.max_rate_dps),
            format!("torque limit {} N·m over H", sig(t.torque_limit_nm)),
        ),
        Err(why) => (None, why.to_string()),
    };
    Check {
        requirement: Requirement::RateRangeDps,
        limit,
        value,
        met: value.is_some_and(|v| v >= limit),
        note,
    }
}

/// Stability: the value is the largest real part of the closed-loop poles (None: no pole).
fn check_stable(ctx: &Context, limit: f64) -> Check {
    let m = ctx.m;
    let max_re = m
        .poles
        .iter()
        .map(|p| p.re)
        .fold(f64::NEG_INFINITY, f64::max);
    let max_re = if m.poles.is_empty() {
        None
    } else {
        Some(max_re)
    };
    Check {
        requirement: Requirement::Stable,
        limit,
        value: max_re,
        met: m.stable,
        note: "max real part of the closed-loop poles; stable if < 0".into(),
    }
}

/// -3 dB bandwidth of the main channel; met when above the search range.
fn check_bandwidth(ctx: &Context, limit: f64) -> Check {
    let which = ctx.which;
    let (value, above) = bandwidth_value(ctx.rs, ctx.comp, ctx.m);
    let met = match value {
        Some(v) => above || v >= limit,
        None => false,
    };
    let note = if above {
        format!("-3 dB of the main channel ({which}); above the search range: value is its top")
    } else if value.is_none() {
        format!("-3 dB of the main channel ({which}); not found")
    } else {
        format!("-3 dB of the main channel ({which})")
    };
    Check {
        requirement: Requirement::BandwidthHz,
        limit,
        value,
        met,
        note,
    }
}

/// Loop-at-a-time gain margin, the minimum over phase crossovers.
fn check_gain_margin(ctx: &Context, limit: f64) -> Check {
    let lat = &ctx.m.loop_at_a_time;
    margin_check(
        Requirement::GainMarginDb,
        limit,
        (lat.gain_margin_db, lat.gain_margin_hz),
        "phase",
    )
}

/// Loop-at-a-time phase margin, the minimum over gain crossovers.
fn check_phase_margin(ctx: &Context, limit: f64) -> Check {
    let lat = &ctx.m.loop_at_a_time;
    margin_check(
        Requirement::PhaseMarginDeg,
        limit,
        (lat.phase_margin_deg, lat.phase_margin_hz),
        "gain",
    )
}

/// A loop-at-a-time margin (value, frequency Hz) set by the `crossover` ("gain" or "phase")
/// crossovers; no crossover: infinite, met.
fn margin_check(
    requirement: Requirement,
    limit: f64,
    value_freq: (Option<f64>, Option<f64>),
    crossover: &str,
) -> Check {
    margin_check_of("loop-at-a-time", requirement, limit, value_freq, crossover)
}

/// A classical margin of the loop `which` ("loop-at-a-time" or "simultaneous"); no
/// crossover: infinite, met.
fn margin_check_of(
    which: &str,
    requirement: Requirement,
    limit: f64,
    (value, freq_hz): (Option<f64>, Option<f64>),
    crossover: &str,
) -> Check {
    let (met, note) = match (value, freq_hz) {
        (Some(v), Some(f)) => (
            v >= limit,
            format!(
                "{which}, minimum over {crossover} crossovers, at {} Hz",
                sig(f)
            ),
        ),
        (Some(v), None) => (v >= limit, which.to_string()),
        (None, _) => (true, format!("{which}; no {crossover} crossover: infinite")),
    };
    Check {
        requirement,
        limit,
        value,
        met,
        note,
    }
}

/// Cross error at `cross_error_at_hz`, or the worst over `cross_error_band_hz`.
fn check_cross_error(ctx: &Context, limit: f64) -> Check {
    let (req, rs, comp, which) = (ctx.req, ctx.rs, ctx.comp, ctx.which);
    let (value, note) = match req.cross_error_band_hz {
        Some(band) => {
            let (f, v) = band_cross_error_of(rs, comp, ctx.m, band);
            (
                v,
                format!(
                    "worst over [{}, {}] Hz, at {} Hz ({which})",
                    fmt_hz(band[0]),
                    fmt_hz(band[1]),
                    sig(f)
                ),
            )
        }
        None => (
            cross_error_at(rs, comp, ctx.m, req.cross_error_at_hz),
            format!("at {} Hz ({which})", fmt_hz(req.cross_error_at_hz)),
        ),
    };
    Check {
        requirement: Requirement::CrossErrorPct,
        limit,
        value: Some(value),
        met: value.is_finite() && value <= limit,
        note,
    }
}

/// Peak of |main| over all frequencies.
fn check_peak(ctx: &Context, limit: f64) -> Check {
    let outs = ctx.m.outputs();
    let v = outs.peak_db;
    Check {
        requirement: Requirement::PeakDb,
        limit,
        value: Some(v),
        met: v.is_finite() && v <= limit,
        note: format!("max |main| ({}), at {} Hz", ctx.which, sig(outs.peak_hz)),
    }
}

/// Overshoot of the main-channel unit step; an unstable loop never meets it.
fn check_overshoot(ctx: &Context, limit: f64) -> Check {
    let v = ctx.m.outputs().step.overshoot_pct;
    Check {
        requirement: Requirement::OvershootPct,
        limit,
        value: Some(v),
        met: ctx.m.stable && v.is_finite() && v <= limit,
        note: format!("main-channel unit step ({})", ctx.which),
    }
}

/// Settling of the main-channel unit step to ±`settling_band_pct` % of its final value (the
/// last exit from the band, exact modes): an unstable or unsettled loop has none.
fn check_settling_time(ctx: &Context, limit: f64) -> Check {
    let band = ctx.req.settling_band_pct;
    // The 2 % and 0.1 % times are the verified step's own (analog or sampled); another
    // band from the exact modes of the analog loop, or the samples of the sampled one.
    let step = &ctx.m.outputs().step;
    let v = if band == 2.0 {
        step.settling_time_s
    } else if band == 0.1 {
        step.settling_time_0p1_pct_s
    } else if let Some(s) = ctx.m.sampling {
        verify::sampled::settling_time_s(ctx.rs, s, ctx.comp, band)
            .ok()
            .flatten()
    } else {
        super::step::settling_time_s(ctx.rs, ctx.comp, band)
    };
    Check {
        requirement: Requirement::SettlingTimeS,
        limit,
        value: v,
        met: ctx.m.stable && v.is_some_and(|t| t <= limit),
        note: match v {
            Some(_) => format!("main-channel unit step ({}) to ±{} %", ctx.which, sig(band)),
            None => format!(
                "main-channel unit step ({}) not settled to ±{} %",
                ctx.which,
                sig(band)
            ),
        },
    }
}

/// Simultaneous gain margin: the same gain change in both channels (complex loop, ±ω).
/// An unstable loop has none.
fn check_simultaneous_gain_margin(ctx: &Context, limit: f64) -> Check {
    let sm = &ctx.m.simultaneous;
    let mut c = margin_check_of(
        "simultaneous",
        Requirement::SimultaneousGainMarginDb,
        limit,
        (sm.gain_margin_db, sm.gain_margin_hz),
        "phase",
    );
    c.met &= ctx.m.stable;
    c
}

/// Simultaneous phase margin: the same phase change in both channels. An unstable loop has
/// none.
fn check_simultaneous_phase_margin(ctx: &Context, limit: f64) -> Check {
    let sm = &ctx.m.simultaneous;
    let mut c = margin_check_of(
        "simultaneous",
        Requirement::SimultaneousPhaseMarginDeg,
        limit,
        (sm.phase_margin_deg, sm.phase_margin_hz),
        "gain",
    );
    c.met &= ctx.m.stable;
    c
}

/// Balanced disk margin as a gain margin; α >= 2 means every gain increase is tolerated
/// (value None, met).
fn check_disk_gain_margin(ctx: &Context, limit: f64) -> Check {
    let d = &ctx.m.robustness.disk;
    Check {
        requirement: Requirement::DiskMarginDb,
        limit,
        value: d.gain_margin_db,
        met: ctx.m.stable && d.gain_margin_db.is_none_or(|v| v >= limit),
        note: disk_note(ctx),
    }
}

/// Balanced disk margin as a phase margin.
fn check_disk_phase_margin(ctx: &Context, limit: f64) -> Check {
    let d = &ctx.m.robustness.disk;
    Check {
        requirement: Requirement::DiskMarginDeg,
        limit,
        value: Some(d.phase_margin_deg),
        met: ctx.m.stable && d.phase_margin_deg >= limit,
        note: disk_note(ctx),
    }
}

fn disk_note(ctx: &Context) -> String {
    let d = &ctx.m.robustness.disk;
    format!(
        "balanced disk margin of the 2×2 loop, alpha = {}, at {} Hz",
        sig(d.alpha),
        sig(d.freq_hz)
    )
}

/// Peak of σ_max of the 2×2 output sensitivity.
fn check_sensitivity_peak(ctx: &Context, limit: f64) -> Check {
    let p = &ctx.m.robustness.sensitivity;
    peak_check(ctx, Requirement::SensitivityPeakDb, limit, p, "(I + L)^-1")
}

/// Peak of σ_max of the 2×2 complementary sensitivity.
fn check_complementary_peak(ctx: &Context, limit: f64) -> Check {
    let p = &ctx.m.robustness.complementary;
    peak_check(
        ctx,
        Requirement::ComplementaryPeakDb,
        limit,
        p,
        "L (I + L)^-1",
    )
}

/// A σ_max peak against its limit; an unstable loop never meets it.
fn peak_check(
    ctx: &Context,
    requirement: Requirement,
    limit: f64,
    p: &verify::SigmaPeak,
    what: &str,
) -> Check {
    Check {
        requirement,
        limit,
        value: Some(p.peak_db),
        met: ctx.m.stable && p.peak_db.is_finite() && p.peak_db <= limit,
        note: format!(
            "max sigma_max of {what}, 2×2 loop, at {} Hz",
            sig(p.freq_hz)
        ),
    }
}

/// Least damping ratio over the closed-loop poles.
fn check_min_damping(ctx: &Context, limit: f64) -> Check {
    let v = ctx.m.robustness.min_damping;
    Check {
        requirement: Requirement::MinDamping,
        limit,
        value: Some(v),
        met: ctx.m.stable && v >= limit,
        note: "least -Re p/|p| over the closed-loop poles".to_string(),
    }
}

/// Decay rate of the slowest closed-loop mode.
fn check_min_decay_rate(ctx: &Context, limit: f64) -> Check {
    let v = ctx.m.robustness.min_decay_rate_per_s;
    Check {
        requirement: Requirement::MinDecayRatePerS,
        limit,
        value: Some(v),
        met: ctx.m.stable && v >= limit,
        note: "-max Re p over the closed-loop poles (slowest mode)".to_string(),
    }
}

impl Check {
    /// Lower or upper bound (from the requirement).
    pub fn kind(&self) -> Kind {
        self.requirement.kind()
    }

    /// Unit of the limit and value (from the requirement).
    pub fn unit(&self) -> &'static str {
        self.requirement.unit()
    }
}

impl Shortfall {
    /// Unit of the limit, value and shortfall (from the requirement).
    pub fn unit(&self) -> &'static str {
        self.requirement.unit()
    }
}

/// True if every check is met.
pub fn all_met(checks: &[Check]) -> bool {
    checks.iter().all(|c| c.met)
}

/// Four significant digits, deterministic (used in notes).
fn sig(x: f64) -> String {
    crate::util::fmt::sig(x, 4)
}

/// A requirement that is not met, or that binds (met, within 0.5 % of its limit or 0.05 of
/// its unit): what the report's infeasibility section lists.
#[derive(Debug, Clone, PartialEq)]
pub struct Shortfall {
    pub requirement: Requirement,
    pub limit: f64,
    pub achieved: Option<f64>,
    /// How far the achieved value is on the wrong side of the limit (0 when met), in the
    /// requirement's unit.
    pub shortfall: f64,
    pub met: bool,
    pub binding: bool,
}

pub fn shortfalls(checks: &[Check]) -> Vec<Shortfall> {
    checks
        .iter()
        .filter(|c| c.requirement != Requirement::Stable || !c.met)
        .map(|c| {
            let gap = match (c.value, c.kind()) {
                (Some(v), Kind::Min) => v - c.limit,
                (Some(v), Kind::Max) => c.limit - v,
                (None, _) => {
                    if c.met {
                        f64::INFINITY
                    } else {
                        f64::NEG_INFINITY
                    }
                }
            };
            // The electronics figures span decades of °/s: 0.5 % of the limit alone.
            let floor = match c.requirement {
                Requirement::RateNoiseDpsRms | Requirement::RateRangeDps => 0.0,
                _ => 0.05,
            };
            let tol = (0.005 * c.limit.abs()).max(floor);
            Shortfall {
                requirement: c.requirement,
                limit: c.limit,
                achieved: c.value,
                shortfall: (-gap).max(0.0),
                met: c.met,
                binding: !c.met || gap.abs() <= tol,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;

    fn mg4() -> RateSensor {
        let e = catalog::find("MG-4").unwrap();
        RateSensor::new(e.gyro, e.lp)
    }

    #[test]
    fn stable_check_always_present_and_requirements_in_order() {
        let rs = mg4();
        let m = verify::verify(&rs, None, &[20.0]);
        let req = Requirements::default();
        let c = check(&req, &rs, None, &m);
        assert_eq!(c.len(), 1);
        assert_eq!(c[0].requirement, Requirement::Stable);
        assert!(c[0].met);
        let req = {
            let mut r = Requirements::default();
            r.set_limit(Requirement::BandwidthHz, Some(1.0));
            r.set_limit(Requirement::GainMarginDb, Some(1.0));
            r.set_limit(Requirement::PhaseMarginDeg, Some(1.0));
            r.set_limit(Requirement::CrossErrorPct, Some(50.0));
            r.set_limit(Requirement::PeakDb, Some(20.0));
            r.set_limit(Requirement::OvershootPct, Some(500.0));
            r.cross_error_at_hz = 20.0;
            r.cross_error_band_hz = None;
            r
        };
        let c = check(&req, &rs, None, &m);
        let names: Vec<_> = c.iter().map(|c| c.requirement.as_str()).collect();
        assert_eq!(
            names,
            [
                "stable",
                "bandwidth_hz",
                "gain_margin_db",
                "phase_margin_deg",
                "cross_error_pct",
                "peak_db",
                "overshoot_pct"
            ]
        );
        assert!(all_met(&c));
        // Cross error at 20 Hz comes from the metrics.
        assert_eq!(c[4].value.unwrap(), m.loop_channels.cross_error_pct[0].1);
    }

    #[test]
    fn tight_requirements_fail_and_band_is_worse_than_point() {
        let rs = mg4();
        let m = verify::verify(&rs, None, &[20.0]);
        let req = {
            let mut r = Requirements::default();
            r.set_limit(Requirement::CrossErrorPct, Some(1.0));
            r.set_limit(Requirement::PeakDb, Some(0.1));
            r.cross_error_at_hz = 20.0;
            r.cross_error_band_hz = Some([0.0, 20.0]);
            r
        };
        let c = check(&req, &rs, None, &m);
        assert!(!all_met(&c));
        assert!(!c[1].met && !c[2].met);
        // Worst over [0, 20] Hz >= the value at 20 Hz.
        assert!(c[1].value.unwrap() >= m.loop_channels.cross_error_pct[0].1 - 1e-9);
    }
}
