//! Transfer functions: N(x)/D(x) in x = s or z, with an input delay.

use super::{LtiError, StateSpace, Time};
use crate::util::poly::Poly;
use num_complex::Complex64;

/// A SISO transfer function `e^(−s τ) N(s)/D(s)` (continuous) or `z^(−d) N(z)/D(z)`
/// (sampled, τ = d·Ts), coefficients real.
#[derive(Debug, Clone, PartialEq)]
pub struct TransferFunction {
    num: Poly,
    den: Poly,
    time: Time,
    input_delay_s: f64,
}

impl TransferFunction {
    /// N(s)/D(s) in continuous time, no delay.
    pub fn continuous(num: Poly, den: Poly) -> Self {
        Self {
            num,
            den,
            time: Time::Continuous,
            input_delay_s: 0.0,
        }
    }

    /// N(z)/D(z) sampled every `sample_period_s`, no delay.
    pub fn discrete(num: Poly, den: Poly, sample_period_s: f64) -> Self {
        Self {
            num,
            den,
            time: Time::Discrete { sample_period_s },
            input_delay_s: 0.0,
        }
    }

    /// From coefficients in descending powers (MATLAB and python-control order).
    pub fn from_descending(num: &[f64], den: &[f64], time: Time) -> Self {
        Self {
            num: Poly::from_descending(num),
            den: Poly::from_descending(den),
            time,
            input_delay_s: 0.0,
        }
    }

    /// The same system with its input delayed by `seconds` more.
    pub fn with_input_delay(mut self, seconds: f64) -> Self {
        self.input_delay_s += seconds;
        self
    }

    pub fn num(&self) -> &Poly {
        &self.num
    }
    pub fn den(&self) -> &Poly {
        &self.den
    }
    pub fn time(&self) -> Time {
        self.time
    }
    pub fn input_delay_s(&self) -> f64 {
        self.input_delay_s
    }

    /// The rational part N(x)/D(x) at a complex point x (s or z), the delay left out.
    pub fn eval(&self, x: Complex64) -> Complex64 {
        self.num.eval(x) / self.den.eval(x)
    }

    /// Frequency response at ω (rad/s): x = jω, or z = e^(jωTs), times e^(−jωτ).
    pub fn freq_response(&self, w_rad_s: f64) -> Complex64 {
        let x = match self.time {
            Time::Continuous => Complex64::new(0.0, w_rad_s),
            Time::Discrete { sample_period_s } => {
                Complex64::from_polar(1.0, w_rad_s * sample_period_s)
            }
        };
        self.eval(x) * Complex64::from_polar(1.0, -w_rad_s * self.input_delay_s)
    }

    /// Steady-state gain: the rational part at s = 0 (z = 1).
    pub fn dc_gain(&self) -> f64 {
        let x = match self.time {
            Time::Continuous => 0.0,
            Time::Discrete { .. } => 1.0,
        };
        self.eval(Complex64::new(x, 0.0)).re
    }

    /// Poles: the roots of D, and in sampled time d more at z = 0 for a delay of d samples.
    pub fn poles(&self) -> Result<Vec<Complex64>, LtiError> {
        let mut p = self.den.roots();
        if matches!(self.time, Time::Discrete { .. }) {
            p.extend(std::iter::repeat_n(
                Complex64::new(0.0, 0.0),
                self.delay_samples()?,
            ));
        }
        Ok(p)
    }

    /// Zeros: the roots of N.
    pub fn zeros(&self) -> Vec<Complex64> {
        if self.num.ascending().iter().all(|&c| c == 0.0) {
            return Vec::new();
        }
        self.num.roots()
    }

    /// Degree of N over degree of D: proper when it is not above.
    pub fn is_proper(&self) -> bool {
        self.num.degree() <= self.den.degree()
    }

    /// The delay in samples of a sampled system (0 in continuous time, where it is not one).
    pub fn delay_samples(&self) -> Result<usize, LtiError> {
        match self.time {
            Time::Continuous => Ok(0),
            Time::Discrete { sample_period_s } => {
                let d = self.input_delay_s / sample_period_s;
                let r = d.round();
                if (d - r).abs() > 1e-9 * d.abs().max(1.0) || r < 0.0 {
                    return Err(LtiError::FractionalDelay {
                        input_delay_s: self.input_delay_s,
                        sample_period_s,
                    });
                }
                Ok(r as usize)
            }
        }
    }

    /// A sampled system's delay moved into its denominator (z^−d N/D = N/(z^d D)); a
    /// continuous system without delay as it is.
    pub fn rational(&self) -> Result<Self, LtiError> {
        match self.time {
            Time::Continuous if self.input_delay_s != 0.0 => Err(LtiError::DelayInLoop {
                input_delay_s: self.input_delay_s,
            }),
            Time::Continuous => Ok(self.clone()),
            Time::Discrete { .. } => {
                let d = self.delay_samples()?;
                Ok(Self {
                    num: self.num.clone(),
                    den: self.den.mul(&Poly::monomial(d, 1.0)),
                    time: self.time,
                    input_delay_s: 0.0,
                })
            }
        }
    }

    fn same_time(&self, o: &Self) -> Result<(), LtiError> {
        if self.time == o.time {
            Ok(())
        } else {
            Err(LtiError::MixedTime {
                left: self.time,
                right: o.time,
            })
        }
    }

    /// `self` then `o`: the product, delays added.
    pub fn series(&self, o: &Self) -> Result<Self, LtiError> {
        self.same_time(o)?;
        Ok(Self {
            num: self.num.mul(&o.num),
            den: self.den.mul(&o.den),
            time: self.time,
            input_delay_s: self.input_delay_s + o.input_delay_s,
        })
    }

    /// The sum `self + o` (equal delays in continuous time; sampled delays are absorbed).
    pub fn parallel(&self, o: &Self) -> Result<Self, LtiError> {
        self.same_time(o)?;
        let (a, b, delay) = match self.time {
            Time::Continuous if self.input_delay_s == o.input_delay_s => {
                (self.clone(), o.clone(), self.input_delay_s)
            }
            _ => (self.rational()?, o.rational()?, 0.0),
        };
        Ok(Self {
            num: a.num.mul(&b.den).add(&b.num.mul(&a.den)),
            den: a.den.mul(&b.den),
            time: self.time,
            input_delay_s: delay,
        })
    }

    /// Negative feedback of `self` by `o`: self / (1 + self·o).
    pub fn feedback(&self, o: &Self) -> Result<Self, LtiError> {
        self.same_time(o)?;
        let (g, k) = (self.rational()?, o.rational()?);
        Ok(Self {
            num: g.num.mul(&k.den),
            den: g.den.mul(&k.den).add(&g.num.mul(&k.num)),
            time: self.time,
            input_delay_s: 0.0,
        })
    }

    /// Samples (t, y) of the unit-step response at t_i = i·`t_end_s`/`steps` (continuous)
    /// or at the sampling instants i·Ts, i = 0..=`steps` (sampled): exact, by the
    /// zero-order-hold discretization of the realization (a step is a staircase input).
    pub fn step_response(
        &self,
        t_end_s: f64,
        steps: usize,
    ) -> Result<(Vec<f64>, Vec<f64>), LtiError> {
        let steps = steps.max(1);
        let delay = self.input_delay_s;
        let undelayed = Self {
            input_delay_s: 0.0,
            ..self.clone()
        };
        let ss = StateSpace::from_tf(&undelayed)?;
        match self.time {
            Time::Continuous => {
                let dt = t_end_s / steps as f64;
                let t: Vec<f64> = (0..=steps).map(|i| i as f64 * dt).collect();
                // Zero until the delay has passed, then the undelayed response from t − τ.
                let first = t.iter().position(|&ti| ti >= delay).unwrap_or(t.len());
                let mut y = vec![0.0; first];
                if first < t.len() {
                    y.extend(ss.step_uniform(t[first] - delay, dt, t.len() - first));
                }
                Ok((t, y))
            }
            Time::Discrete { sample_period_s } => {
                let d = self.delay_samples()?;
                let y0 = ss.step_samples(steps + 1);
                let y = (0..=steps)
                    .map(|i| if i < d { 0.0 } else { y0[i - d] })
                    .collect();
                let t = (0..=steps).map(|i| i as f64 * sample_period_s).collect();
                Ok((t, y))
            }
        }
    }
}
