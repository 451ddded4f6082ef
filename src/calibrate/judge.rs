//! Whether a calibration may be reported: the record's voltages carry the signal the design
//! predicts, and the fit converged, determines every parameter, fits within the noise the
//! record states and gives usable intervals. Each refusal names the test or the parameter
//! and why (docs/calibration.md, "When calibrate refuses").

use super::{direction_text, t95, CalibrationFit, Observation, PARAM_NAMES};
use crate::model::unit::{Axis, UnitLoop};
use num_complex::Complex64;

/// The main voltage of every test must be at least this many standard errors.
pub const MIN_SIGNAL_IN_SIGMA: f64 = 10.0;
/// The main voltage of every test must be within this factor of the design's nominal one.
pub const MAX_SCALE_FACTOR: f64 = 2.0;
/// Largest Gauss-Newton step left at the optimum, in standard errors.
pub const MAX_STEP_IN_SIGMA: f64 = 0.01;
/// Largest condition number of the weighted Jacobian: its central differences are good to
/// about 1e-10 relative, so at 1e8 the weakest direction's variance is still good to ~1 %.
pub const MAX_CONDITION: f64 = 1e8;
/// Normal quantile of the χ² test: a fit is refused when P(χ² ≥ observed) < 0.001.
pub const CHI2_Z: f64 = 3.090_232;
/// Largest relative half-width t₀.₉₇₅·σ_ln p of an identified parameter's 95 % interval.
pub const MAX_REL_HALF_WIDTH: f64 = 0.1;

/// Why a calibration is refused.
#[derive(Debug, Clone, PartialEq)]
pub enum Refusal {
    /// A test's main voltage is not above its noise.
    NoSignal {
        test: usize,
        axis: Axis,
        freq_hz: f64,
        channel: &'static str,
        amplitude_v: f64,
        sigma_v: f64,
        nominal_v: f64,
    },
    /// A test's main voltage is far from what the design's nominal gyro gives.
    Scale {
        test: usize,
        axis: Axis,
        freq_hz: f64,
        channel: &'static str,
        measured_v: f64,
        nominal_v: f64,
    },
    /// The iterations stopped with a step of more than [`MAX_STEP_IN_SIGMA`] left.
    NotConverged {
        iterations: usize,
        step_in_sigma: f64,
    },
    /// The weighted Jacobian is (numerically) rank deficient.
    NotIdentifiable {
        param: usize,
        rank: usize,
        condition: f64,
        direction: String,
    },
    /// χ² far above its degrees of freedom for the stated noise.
    PoorFit {
        chi2_per_dof: f64,
        dof: usize,
        limit: f64,
        worst_test: usize,
        worst_axis: Axis,
        worst_freq_hz: f64,
        worst_residual_sigma: f64,
    },
    /// χ² far below its degrees of freedom: the stated noise is not the record's.
    TooGoodFit {
        chi2_per_dof: f64,
        dof: usize,
        limit: f64,
    },
    /// An identified parameter's interval is too wide (or not positive and finite).
    WideInterval {
        param: usize,
        value: f64,
        ci95: [f64; 2],
        rel_half_width: f64,
    },
}

fn channel_name(c: usize) -> &'static str {
    ["U_x", "U_y"][c]
}

impl std::fmt::Display for Refusal {
    // one arm per refusal: a table of messages
    #[allow(clippy::too_many_lines)]
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NoSignal {
                test,
                axis,
                freq_hz,
                channel,
                amplitude_v,
                sigma_v,
                nominal_v,
            } => {
                write!(
                    f,
                    "test {} (about {}, {freq_hz} Hz): no signal: the main voltage {channel} at \
                     the test frequency is ",
                    test + 1,
                    axis.name()
                )?;
                if *amplitude_v == 0.0 {
                    write!(f, "exactly 0 V (a record of all-zero voltages?)")?;
                } else {
                    write!(
                        f,
                        "{amplitude_v:.3e} V (standard error {sigma_v:.3e} V, fewer than \
                         {MIN_SIGNAL_IN_SIGMA} σ)"
                    )?;
                }
                write!(f, "; the design's nominal gyro gives {nominal_v:.3e} V")
            }
            Self::Scale {
                test,
                axis,
                freq_hz,
                channel,
                measured_v,
                nominal_v,
            } => {
                let r = measured_v / nominal_v;
                let hint = if (300.0..3000.0).contains(&r) {
                    " (voltages in mV? the record's unit is V)"
                } else if (1.0 / 3000.0..1.0 / 300.0).contains(&r) {
                    " (voltages in kV, or V where mV was meant?)"
                } else {
                    ""
                };
                write!(
                    f,
                    "test {} (about {}, {freq_hz} Hz): the main voltage {channel} is \
                     {measured_v:.4e} V, {r:.4} times the {nominal_v:.4e} V of the design's \
                     nominal gyro with the record's resistor_ohm and rate (more than \
                     {MAX_SCALE_FACTOR}× off){hint}: check the voltage unit, resistor_ohm and \
                     rate_amplitude_dps",
                    test + 1,
                    axis.name()
                )
            }
            Self::NotConverged {
                iterations,
                step_in_sigma,
            } => write!(
                f,
                "the fit did not converge: after {iterations} iterations the step left is \
                 {step_in_sigma:.3e} standard errors (at most {MAX_STEP_IN_SIGMA})"
            ),
            Self::NotIdentifiable {
                param,
                rank,
                condition,
                direction,
            } => write!(
                f,
                "{} cannot be identified: the tests hardly determine {direction} (the \
                 Jacobian of the fit has rank {rank} of 5 and condition number \
                 {condition:.3e}, at most {MAX_CONDITION:e}); test frequencies that span the \
                 loop's dynamics, about both axes, are needed",
                PARAM_NAMES[*param]
            ),
            Self::PoorFit {
                chi2_per_dof,
                dof,
                limit,
                worst_test,
                worst_axis,
                worst_freq_hz,
                worst_residual_sigma,
            } => write!(
                f,
                "the model does not fit the record within the noise it states: χ²/dof = \
                 {chi2_per_dof:.4} with {dof} dof (above {limit:.4}, P < 0.001); worst test {} \
                 (about {}, {worst_freq_hz} Hz), residual {worst_residual_sigma:.1} σ; check \
                 the test frequencies and that the record is of this design's loop",
                worst_test + 1,
                worst_axis.name()
            ),
            Self::TooGoodFit {
                chi2_per_dof,
                dof,
                limit,
            } => write!(
                f,
                "the fit is far closer than the noise the record states allows: χ²/dof = \
                 {chi2_per_dof:.4e} with {dof} dof (below {limit:.4}, P < 0.001): the stated \
                 uncertainties are not the record's (overstated, or the values not measured), \
                 and intervals scaled by χ²/dof would be too narrow"
            ),
            Self::WideInterval {
                param,
                value,
                ci95,
                rel_half_width,
            } => write!(
                f,
                "{} is not determined well enough: {value:.4e}, 95 % interval [{:.4e}, \
                 {:.4e}] (relative half-width {rel_half_width:.3e}, at most \
                 {MAX_REL_HALF_WIDTH}, and more than 0)",
                PARAM_NAMES[*param], ci95[0], ci95[1]
            ),
        }
    }
}

impl std::error::Error for Refusal {}

/// Before the fit: each test's main voltage is at least [`MIN_SIGNAL_IN_SIGMA`] standard
/// errors and within [`MAX_SCALE_FACTOR`] of the design's `nominal` loop's. `volts[k]`
/// converts test k's responses to volts (R·w0).
pub fn check_signal(obs: &[Observation], volts: &[f64], nominal: &UnitLoop) -> Result<(), Refusal> {
    for (k, (o, &v)) in obs.iter().zip(volts).enumerate() {
        let (m, _) = o.main_cross();
        let s = Complex64::new(0.0, std::f64::consts::TAU * o.freq_hz);
        let nominal_v = nominal.current_response(s)[m][o.axis.index()].norm() * v;
        let amplitude_v = o.response[m].norm() * v;
        let sigma_v = o.sigma[m] * v;
        if !(amplitude_v > 0.0 && amplitude_v >= MIN_SIGNAL_IN_SIGMA * sigma_v) {
            return Err(Refusal::NoSignal {
                test: k,
                axis: o.axis,
                freq_hz: o.freq_hz,
                channel: channel_name(m),
                amplitude_v,
                sigma_v,
                nominal_v,
            });
        }
        let r = amplitude_v / nominal_v;
        if !(1.0 / MAX_SCALE_FACTOR..=MAX_SCALE_FACTOR).contains(&r) {
            return Err(Refusal::Scale {
                test: k,
                axis: o.axis,
                freq_hz: o.freq_hz,
                channel: channel_name(m),
                measured_v: amplitude_v,
                nominal_v,
            });
        }
    }
    Ok(())
}

/// The χ²/dof above which a fit with `dof` degrees of freedom is refused (Wilson-Hilferty:
/// (χ²/k)^{1/3} is normal with mean 1 − 2/(9k) and variance 2/(9k)).
pub fn chi2_per_dof_limit(dof: usize) -> f64 {
    let v = 2.0 / (9.0 * dof.max(1) as f64);
    (1.0 - v + CHI2_Z * v.sqrt()).powi(3)
}

/// The χ²/dof below which a fit is refused (the lower 0.001 tail, as above).
pub fn chi2_per_dof_lower_limit(dof: usize) -> f64 {
    let v = 2.0 / (9.0 * dof.max(1) as f64);
    (1.0 - v - CHI2_Z * v.sqrt()).max(0.0).powi(3)
}

/// After the fit: identifiability (rank and [`MAX_CONDITION`] of the Jacobian),
/// convergence ([`MAX_STEP_IN_SIGMA`]), χ² against the stated noise, both tails
/// ([`chi2_per_dof_limit`], [`chi2_per_dof_lower_limit`]), and interval widths ([`MAX_REL_HALF_WIDTH`]), in that order.
pub fn check_fit(obs: &[Observation], f: &CalibrationFit) -> Result<(), Refusal> {
    let sv = &f.singular_values;
    let condition = sv[0] / sv[4];
    if !(condition <= MAX_CONDITION) {
        let rank = sv.iter().filter(|&&x| x > sv[0] * 1e-12).count();
        let (param, direction) = direction_text(&f.weakest_direction);
        return Err(Refusal::NotIdentifiable {
            param,
            rank,
            condition,
            direction,
        });
    }
    if !(f.step_in_sigma <= MAX_STEP_IN_SIGMA) {
        return Err(Refusal::NotConverged {
            iterations: f.iterations,
            step_in_sigma: f.step_in_sigma,
        });
    }
    let limit = chi2_per_dof_limit(f.dof);
    if !(f.chi2_per_dof() <= limit) {
        let mut worst = (0, 0.0);
        for (k, r) in f.normalized_residuals.iter().enumerate() {
            let x = r
                .iter()
                .map(|c| c.re.abs().max(c.im.abs()))
                .fold(0.0, f64::max);
            if x > worst.1 {
                worst = (k, x);
            }
        }
        let o = &obs[worst.0];
        return Err(Refusal::PoorFit {
            chi2_per_dof: f.chi2_per_dof(),
            dof: f.dof,
            limit,
            worst_test: worst.0,
            worst_axis: o.axis,
            worst_freq_hz: o.freq_hz,
            worst_residual_sigma: worst.1,
        });
    }
    let lower = chi2_per_dof_lower_limit(f.dof);
    if !(f.chi2_per_dof() >= lower) {
        return Err(Refusal::TooGoodFit {
            chi2_per_dof: f.chi2_per_dof(),
            dof: f.dof,
            limit: lower,
        });
    }
    let t = t95(f.dof as f64);
    for i in 0..5 {
        let half = t * f.sigma_log(i);
        if !(half > 0.0 && half <= MAX_REL_HALF_WIDTH) {
            return Err(Refusal::WideInterval {
                param: i,
                value: f.params.values()[i],
                ci95: f.ci95(i),
                rel_half_width: half,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::calibrate::{fit, fit_with, Identifiable};
    use crate::model::catalog;
    use crate::model::unit::Unit;
    use crate::model::Controller;

    /// Exact observations of `u` at the plan's frequencies, σ = 1e-6 of each amplitude.
    fn exact_obs(u: &Unit) -> (Vec<Observation>, Controller) {
        let e = catalog::find("MG-4").unwrap();
        let ul = UnitLoop::new(u.clone(), &e.lp.into(), None);
        let mut obs = Vec::new();
        for axis in [Axis::X, Axis::Y] {
            for f in [1.0, 2.0, 5.0, 10.0, 20.0] {
                let j = ul.current_response(Complex64::new(0.0, std::f64::consts::TAU * f));
                let response = [j[0][axis.index()], j[1][axis.index()]];
                obs.push(Observation {
                    axis,
                    freq_hz: f,
                    response,
                    sigma: response.map(|r| 1e-6 * r.norm()),
                });
            }
        }
        (obs, Controller::from(e.lp))
    }

    /// Gaussian noise of `k` stated σ on every part.
    fn with_noise(obs: &[Observation], k: f64) -> Vec<Observation> {
        let mut rng = crate::util::rng::SplitMix64::new(5);
        let mut obs = obs.to_vec();
        for o in obs.iter_mut() {
            for c in 0..2 {
                let s = o.sigma[c];
                o.response[c] += Complex64::new(rng.normal(), rng.normal()) * (k * s);
            }
        }
        obs
    }

    fn units() -> (Unit, Unit) {
        let e = catalog::find("MG-4").unwrap();
        let nom = Unit::nominal(&e.gyro, e.gyro.amplifier_gain);
        let mut u = nom.clone();
        u.a *= 1.04;
        u.torquer_gain = [u.torquer_gain[0] * 0.975, u.torquer_gain[1] * 1.03];
        (nom, u)
    }

    #[test]
    fn a_fit_stopped_early_is_refused_as_not_converged() {
        let (nom, u) = units();
        let (obs, shape) = exact_obs(&u);
        let start = Identifiable::of_unit(&nom);
        let f = fit_with(&obs, &start, &shape, 1).unwrap();
        match check_fit(&obs, &f) {
            Err(Refusal::NotConverged {
                iterations: 1,
                step_in_sigma,
            }) => assert!(step_in_sigma > 1.0, "{step_in_sigma}"),
            other => panic!("{other:?}"),
        }
        let f = fit(&obs, &start, &shape).unwrap();
        assert!(f.step_in_sigma < MAX_STEP_IN_SIGMA, "{}", f.step_in_sigma);
        // exact values with a stated σ: χ² ≈ 0, refused as not the record's noise
        let err = check_fit(&obs, &f).unwrap_err();
        assert!(
            matches!(err, Refusal::TooGoodFit { dof: 35, .. }),
            "{err:?}"
        );
        // with noise of the stated σ added, accepted
        let noisy = with_noise(&obs, 1.0);
        let f = fit(&noisy, &start, &shape).unwrap();
        assert_eq!(check_fit(&noisy, &f), Ok(()));
    }

    #[test]
    fn residuals_far_above_the_stated_noise_are_refused() {
        // the record's σ understated 100 times: χ²/dof ≈ 1e4 for a noisy record
        let (nom, u) = units();
        let (obs, shape) = exact_obs(&u);
        let obs = with_noise(&obs, 100.0);
        let f = fit(&obs, &Identifiable::of_unit(&nom), &shape).unwrap();
        let err = check_fit(&obs, &f).unwrap_err();
        assert!(matches!(err, Refusal::PoorFit { dof: 35, .. }), "{err:?}");
        assert!(err.to_string().contains("χ²/dof = "), "{err}");
    }

    #[test]
    fn chi2_limit_is_the_0999_quantile() {
        // χ² 0.999 quantiles (tables): 35 dof 66.619, 15 dof 37.697
        assert!((chi2_per_dof_limit(35) * 35.0 - 66.619).abs() < 0.3);
        assert!((chi2_per_dof_limit(15) * 15.0 - 37.697).abs() < 0.3);
        // lower 0.001 quantile, 35 dof: 14.401
        assert!((chi2_per_dof_lower_limit(35) * 35.0 - 14.401).abs() < 0.3);
    }

    #[test]
    fn a_main_voltage_of_zero_or_far_off_is_refused() {
        let (nom, u) = units();
        let (mut obs, _) = exact_obs(&u);
        let e = catalog::find("MG-4").unwrap();
        let nominal = UnitLoop::new(nom, &e.lp.into(), None);
        let volts = vec![2.0; obs.len()];
        assert_eq!(check_signal(&obs, &volts, &nominal), Ok(()));
        let mut big = obs.clone();
        big[3].response = big[3].response.map(|r| r * 1000.0);
        let err = check_signal(&big, &volts, &nominal).unwrap_err();
        assert!(matches!(err, Refusal::Scale { test: 3, .. }), "{err:?}");
        assert!(err.to_string().contains("mV?"), "{err}");
        obs[0].response = [Complex64::new(0.0, 0.0); 2];
        obs[0].sigma = [0.0; 2];
        let err = check_signal(&obs, &volts, &nominal).unwrap_err();
        assert!(matches!(err, Refusal::NoSignal { test: 0, .. }), "{err:?}");
    }
}
