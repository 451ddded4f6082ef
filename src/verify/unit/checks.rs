//! A design's requirements checked on one unit (2×2 verifier): the loop-wide requirements
//! once, the per-channel ones (loop-at-a-time margins) for channel x and y, the per-axis
//! ones (bandwidth, peak, cross error) for a rate about x and about y. Conventions as in
//! `verify::checks` (no crossover: infinite margin, met; bandwidth above the range: met;
//! an unstable loop meets no robustness requirement, nor the overshoot). The overshoot is
//! per axis: the main output's unit step (`super::step`).

use super::super::checks::Check;
use super::super::margins::Margins;
use super::{worst_cross_error_pct, Outputs, UnitMetrics};
use crate::model::unit::{Axis, UnitLoop};
use crate::spec::{Requirement, Requirements};
use num_complex::Complex64;

/// What one check is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Scope {
    /// The whole 2×2 loop (stability, σ_max peaks, disk margin, poles).
    Loop,
    /// One channel: the loop driving that axis's torquer (loop-at-a-time margins).
    Channel(Axis),
    /// The outputs for a rate about that case axis (bandwidth, peak, cross error).
    Axis(Axis),
}

/// One requirement on one scope.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct UnitCheck {
    pub scope: Scope,
    #[serde(flatten)]
    pub check: Check,
}

/// The checks of every stated requirement on one unit.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct UnitChecks {
    pub checks: Vec<UnitCheck>,
}

impl UnitChecks {
    /// True if every evaluated check is met.
    pub fn all_met(&self) -> bool {
        self.checks.iter().all(|c| c.check.met)
    }
}

fn sig(x: f64) -> String {
    crate::util::fmt::sig(x, 4)
}

/// Checks of every requirement present, in the order of [`Requirement::STATED`] after the
/// implicit stability check.
pub fn check_unit(req: &Requirements, ul: &UnitLoop, m: &UnitMetrics) -> UnitChecks {
    let mut out = UnitChecks { checks: Vec::new() };
    for r in std::iter::once(Requirement::Stable).chain(Requirement::STATED) {
        let Some(limit) = req.limit(r) else { continue };
        match r {
            Requirement::SimultaneousGainMarginDb | Requirement::SimultaneousPhaseMarginDeg => {
                let mut c = margin_check(r, limit, &m.simultaneous);
                c.met &= m.stable;
                c.note = format!(
                    "simultaneous (both channels at once, eigenloci of L); {}",
                    c.note
                );
                out.checks.push(UnitCheck {
                    scope: Scope::Loop,
                    check: c,
                });
            }
            Requirement::GainMarginDb | Requirement::PhaseMarginDeg => {
                for ch in [Axis::X, Axis::Y] {
                    let mut c = margin_check(r, limit, &m.loop_at_a_time[ch.index()]);
                    c.note = format!("loop-at-a-time (other channel closed); {}", c.note);
                    out.checks.push(UnitCheck {
                        scope: Scope::Channel(ch),
                        check: c,
                    });
                }
            }
            Requirement::BandwidthHz
            | Requirement::PeakDb
            | Requirement::CrossErrorPct
            | Requirement::OvershootPct
            | Requirement::SettlingTimeS => {
                for ax in [Axis::X, Axis::Y] {
                    out.checks.push(UnitCheck {
                        scope: Scope::Axis(ax),
                        check: axis_check(r, limit, req, ul, m, ax),
                    });
                }
            }
            Requirement::Stable
            | Requirement::DiskMarginDb
            | Requirement::DiskMarginDeg
            | Requirement::SensitivityPeakDb
            | Requirement::ComplementaryPeakDb
            | Requirement::MinDamping
            | Requirement::MinDecayRatePerS => out.checks.push(UnitCheck {
                scope: Scope::Loop,
                check: loop_check(r, limit, m),
            }),
            // The electronics requirements are the design's (`verify`), not judged per
            // unit here.
            Requirement::RateNoiseDpsRms | Requirement::RateRangeDps => {}
        }
    }
    out
}

/// A loop-at-a-time margin of one channel; no crossover: infinite, met.
fn margin_check(r: Requirement, limit: f64, mg: &Margins) -> Check {
    let gain = matches!(
        r,
        Requirement::GainMarginDb | Requirement::SimultaneousGainMarginDb
    );
    let (value, freq, crossover) = if gain {
        (mg.gain_margin_db, mg.gain_margin_hz, "phase")
    } else {
        (mg.phase_margin_deg, mg.phase_margin_hz, "gain")
    };
    let (met, note) = match (value, freq) {
        (Some(v), Some(f)) => (
            v >= limit,
            format!("minimum over {crossover} crossovers, at {} Hz", sig(f)),
        ),
        (Some(v), None) => (v >= limit, String::new()),
        (None, _) => (true, format!("no {crossover} crossover: infinite")),
    };
    Check {
        requirement: r,
        limit,
        value,
        met,
        note,
    }
}

/// Bandwidth, peak, overshoot or cross error of the outputs for a rate about `ax`.
fn axis_check(
    r: Requirement,
    limit: f64,
    req: &Requirements,
    ul: &UnitLoop,
    m: &UnitMetrics,
    ax: Axis,
) -> Check {
    let (which, wname) = if ul.compensator.is_some() {
        (Outputs::Compensated, "compensated outputs")
    } else {
        (Outputs::Loop, "loop outputs")
    };
    let am = &m.outputs()[ax.index()];
    let (value, met, note) = match r {
        Requirement::BandwidthHz => match am.bandwidth_hz {
            Some(b) => (
                Some(b),
                b >= limit,
                format!("-3 dB of the main channel ({wname})"),
            ),
            None => {
                let top = m.freq_range_hz[1];
                let main_top = super::outputs_at(ul, which, ax, std::f64::consts::TAU * top).0;
                if main_top.norm() >= std::f64::consts::FRAC_1_SQRT_2 {
                    let n = format!("-3 dB ({wname}); above the search range: value is its top");
                    (Some(top), true, n)
                } else {
                    (None, false, format!("-3 dB ({wname}); not found"))
                }
            }
        },
        Requirement::OvershootPct => {
            let st = &am.step;
            let settled = match st.settling_time_s {
                Some(t) => format!("settled (2 %) at {} s", sig(t)),
                None => "not settled within the horizon".to_string(),
            };
            (
                Some(st.overshoot_pct),
                m.stable && st.overshoot_pct.is_finite() && st.overshoot_pct <= limit,
                format!(
                    "main-output unit step ({wname}), peak at {} s, {settled}",
                    sig(st.peak_time_s)
                ),
            )
        }
        Requirement::SettlingTimeS => {
            let band = req.settling_band_pct;
            let v = super::step::unit_settling_time_s(ul, which, ax, band);
            (
                v,
                m.stable && v.is_some_and(|t| t <= limit),
                format!("main-output unit step ({wname}) to ±{} %", sig(band)),
            )
        }
        Requirement::PeakDb => (
            Some(am.peak_db),
            am.peak_db.is_finite() && am.peak_db <= limit,
            format!("max |main| ({wname}), at {} Hz", sig(am.peak_hz)),
        ),
        _ => {
            let (v, note) = match req.cross_error_band_hz {
                Some(band) => {
                    let roots: Vec<Complex64> =
                        m.poles.iter().map(|p| Complex64::new(p.re, p.im)).collect();
                    let (f, v) = worst_cross_error_pct(ul, which, ax, band, &roots);
                    let n = format!(
                        "worst over [{}, {}] Hz, at {} Hz ({wname})",
                        band[0],
                        band[1],
                        sig(f)
                    );
                    (v, n)
                }
                None => {
                    let f = req.cross_error_at_hz;
                    let v = am
                        .cross_error_pct
                        .iter()
                        .find(|(g, _)| *g == f)
                        .map(|&(_, v)| v)
                        .unwrap_or_else(|| super::cross_error_pct(ul, which, ax, f));
                    (v, format!("at {f} Hz ({wname})"))
                }
            };
            (Some(v), v.is_finite() && v <= limit, note)
        }
    };
    Check {
        requirement: r,
        limit,
        value,
        met,
        note,
    }
}

/// A loop-wide requirement: stability, disk margin, σ_max peaks, damping, decay rate.
fn loop_check(r: Requirement, limit: f64, m: &UnitMetrics) -> Check {
    let rb = &m.robustness;
    let d = &rb.disk;
    let disk_note = format!(
        "balanced disk margin of the 2×2 loop, alpha = {}, at {} Hz",
        sig(d.alpha),
        sig(d.freq_hz)
    );
    let peak = |p: &super::super::SigmaPeak, what: &str| {
        (
            Some(p.peak_db),
            m.stable && p.peak_db.is_finite() && p.peak_db <= limit,
            format!(
                "max sigma_max of {what}, 2×2 loop, at {} Hz",
                sig(p.freq_hz)
            ),
        )
    };
    let (value, met, note) = match r {
        Requirement::Stable => (
            m.poles.iter().map(|p| p.re).reduce(f64::max),
            m.stable,
            "max real part of the 2×2 closed-loop poles (eigenvalues of F); stable if < 0".into(),
        ),
        Requirement::DiskMarginDb => (
            d.gain_margin_db,
            m.stable && d.gain_margin_db.is_none_or(|v| v >= limit),
            disk_note,
        ),
        Requirement::DiskMarginDeg => (
            Some(d.phase_margin_deg),
            m.stable && d.phase_margin_deg >= limit,
            disk_note,
        ),
        Requirement::SensitivityPeakDb => peak(&rb.sensitivity, "(I + L)^-1"),
        Requirement::ComplementaryPeakDb => peak(&rb.complementary, "L (I + L)^-1"),
        Requirement::MinDamping => (
            Some(rb.min_damping),
            m.stable && rb.min_damping >= limit,
            "least -Re p/|p| over the closed-loop poles".into(),
        ),
        _ => (
            Some(rb.min_decay_rate_per_s),
            m.stable && rb.min_decay_rate_per_s >= limit,
            "-max Re p over the closed-loop poles (slowest mode)".into(),
        ),
    };
    Check {
        requirement: r,
        limit,
        value,
        met,
        note,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;
    use crate::model::unit::Unit;
    use crate::verify::unit::verify_unit;

    fn unit() -> UnitLoop {
        let e = catalog::find("MG-4").unwrap();
        let mut u = Unit::nominal(&e.gyro, e.gyro.amplifier_gain);
        u.torquer_gain = [u.torquer_gain[0] * 1.02, u.torquer_gain[1] * 0.98];
        UnitLoop::new(u, &e.lp.into(), None)
    }

    #[test]
    fn scopes_and_values() {
        let ul = unit();
        let m = verify_unit(&ul, &[20.0]);
        let req = {
            let mut r = Requirements::default();
            r.set_limit(Requirement::GainMarginDb, Some(1000.0));
            r.set_limit(Requirement::CrossErrorPct, Some(100.0));
            r.set_limit(Requirement::OvershootPct, Some(50.0));
            r.cross_error_band_hz = Some([0.0, 20.0]);
            r.set_limit(Requirement::SimultaneousGainMarginDb, Some(1.0));
            r.set_limit(Requirement::MinDamping, Some(0.0));
            r
        };
        let c = check_unit(&req, &ul, &m);
        let scopes: Vec<(Requirement, Scope)> = c
            .checks
            .iter()
            .map(|c| (c.check.requirement, c.scope))
            .collect();
        assert_eq!(
            scopes,
            [
                (Requirement::Stable, Scope::Loop),
                (Requirement::GainMarginDb, Scope::Channel(Axis::X)),
                (Requirement::GainMarginDb, Scope::Channel(Axis::Y)),
                (Requirement::CrossErrorPct, Scope::Axis(Axis::X)),
                (Requirement::CrossErrorPct, Scope::Axis(Axis::Y)),
                (Requirement::OvershootPct, Scope::Axis(Axis::X)),
                (Requirement::OvershootPct, Scope::Axis(Axis::Y)),
                (Requirement::SimultaneousGainMarginDb, Scope::Loop),
                (Requirement::MinDamping, Scope::Loop),
            ]
        );
        // values are the metrics'; 1000 dB is not met on either channel
        for (i, k) in [1, 2].into_iter().enumerate() {
            assert_eq!(c.checks[k].check.value, m.loop_at_a_time[i].gain_margin_db);
            assert!(!c.checks[k].check.met);
        }
        assert_eq!(c.checks[7].check.value, m.simultaneous.gain_margin_db);
        assert!(c.checks[7].check.met);
        // overshoot per axis: the axis's main-output step (about 28 %, under 50 %)
        for (i, k) in [5, 6].into_iter().enumerate() {
            let v = m.loop_outputs[i].step.overshoot_pct;
            assert_eq!(c.checks[k].check.value, Some(v));
            assert!(v > 1.0 && c.checks[k].check.met);
        }
        // the worst over [0, 20] Hz is at least the value at 20 Hz, per axis
        for (i, k) in [3, 4].into_iter().enumerate() {
            let at20 = m.loop_outputs[i].cross_error_pct[0].1;
            assert!(c.checks[k].check.value.unwrap() >= at20 * (1.0 - 1e-12));
        }
        assert!(!c.all_met());
    }
}
