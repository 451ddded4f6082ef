//! Controller structures of the rebalance loop: each a vector of named parameters with
//! units, and the torquer feedback Q(s) (paper, eq. 2) it gives. Every analysis asks the
//! controller for Q (its transfer function, or its value at a point) and never rebuilds it.

mod controller_z;
mod discrete;
mod fixed;
mod pi_double_lag;
mod pi_lead_lag;

pub use controller_z::{ControllerZ, ControllerZError};
pub use fixed::FixedLoop;
pub use pi_double_lag::LoopParams;
pub use pi_lead_lag::PiLeadLag;

use super::lti::c2d::poly_of_roots;
use super::lti::{LtiError, StateSpace, TransferFunction};
use crate::util::poly::Poly;
use num_complex::Complex64;

/// The closed set of controller structures a spec or design file can name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Structure {
    /// K (T1 s + 1)/(T1 s (T2 s + 1)²): the paper's loop (eq. 2).
    PiDoubleLag,
    /// K (T1 s + 1)(T3 s + 1)/(T1 s (T4 s + 1)(T2 s + 1)): a lead (T3 > T4) or a second
    /// lag (T3 < T4) in place of one of the two lags; T3 = 0, T4 = T2 is the paper's loop.
    PiLeadLag,
    /// K · num(s)/den(s) as given (a vendor's loop).
    Fixed,
    /// C(z) itself at its sample rate, searched with `discretization: direct`: a design's
    /// controller, never a spec's (not in [`Structure::ALL`]).
    Discrete,
}

/// One parameter of a structure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Param {
    /// Key in design files (`K`, `T1`, ...).
    pub name: &'static str,
    pub unit: &'static str,
    pub meaning: &'static str,
    /// Default search bounds [min, max] in `unit` (times the gyro's catalog gain
    /// K_as·K_amp·K_tq where `per_catalog_gain`): every Table 1 loop by a decade.
    pub default_search: [f64; 2],
    pub per_catalog_gain: bool,
}

const K_LOOP: Param = Param {
    name: "K",
    unit: "N·m/rad",
    meaning: "loop gain K = K_as·K_amp·K_tq",
    default_search: [0.1, 10.0],
    per_catalog_gain: true,
};
const T1: Param = Param {
    name: "T1",
    unit: "s",
    meaning: "integrator / lead time constant",
    default_search: [5e-4, 0.3],
    per_catalog_gain: false,
};
const T2: Param = Param {
    name: "T2",
    unit: "s",
    meaning: "lag time constant",
    default_search: [3e-5, 5e-3],
    per_catalog_gain: false,
};

impl Structure {
    /// The structures a spec names and searches.
    pub const ALL: [Structure; 3] = [
        Structure::PiDoubleLag,
        Structure::PiLeadLag,
        Structure::Fixed,
    ];

    /// The name in spec and design files.
    pub fn name(self) -> &'static str {
        match self {
            Structure::PiDoubleLag => "pi_double_lag",
            Structure::PiLeadLag => "pi_lead_lag",
            Structure::Fixed => "fixed",
            Structure::Discrete => "discrete",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }

    /// The parameters, in the order of [`Controller::params`].
    pub fn params(self) -> &'static [Param] {
        match self {
            Structure::PiDoubleLag => &[K_LOOP, T1, T2],
            Structure::PiLeadLag => &[
                K_LOOP,
                T1,
                T2,
                // T3 from 0 and T4 as T2: the box holds the paper's loop (T3 = 0, T4 = T2)
                Param {
                    name: "T3",
                    unit: "s",
                    meaning: "lead-lag zero time constant (0: none)",
                    default_search: [0.0, 5e-3],
                    per_catalog_gain: false,
                },
                Param {
                    name: "T4",
                    unit: "s",
                    meaning: "lead-lag pole time constant",
                    ..T2
                },
            ],
            Structure::Fixed => &[Param {
                name: "K",
                unit: "1",
                meaning: "gain factor on num/den (1: the loop as given)",
                default_search: [0.1, 10.0],
                per_catalog_gain: false,
            }],
            // Its coefficients are C(z)'s (`controller_z`), not named parameters.
            Structure::Discrete => &[],
        }
    }

    /// The transfer function, ASCII (for reports and exported scripts).
    pub fn formula(self) -> &'static str {
        match self {
            Structure::PiDoubleLag => "K (T1 s + 1)/(T1 s (T2 s + 1)^2)",
            Structure::PiLeadLag => "K (T1 s + 1)(T3 s + 1)/(T1 s (T4 s + 1)(T2 s + 1))",
            Structure::Fixed => "K · num(s)/den(s)",
            Structure::Discrete => "C(z) = num(z)/den(z), at its sample rate",
        }
    }
}

/// The torquer feedback Q(s) of both channels, in one of the structures.
#[derive(Debug, Clone, PartialEq)]
pub enum Controller {
    PiDoubleLag(LoopParams),
    PiLeadLag(PiLeadLag),
    Fixed(FixedLoop),
    /// C(z) itself at its sample rate (a `direct` design): the sampled loop is built from
    /// it ([`Controller::discrete`] with `direct` at its rate gives it, any other map or
    /// rate is refused). It has no named parameters. Its s-domain forms ([`Controller::q`],
    /// `num_den`, `zpk`, `state_space`) are those of the continuous controller whose
    /// Tustin map is C(z) ([`ControllerZ::continuous_zpk`]), what an analog-loop figure
    /// of it means.
    Discrete(ControllerZ),
}

impl From<LoopParams> for Controller {
    fn from(lp: LoopParams) -> Self {
        Controller::PiDoubleLag(lp)
    }
}

impl Controller {
    pub fn structure(&self) -> Structure {
        match self {
            Controller::PiDoubleLag(_) => Structure::PiDoubleLag,
            Controller::PiLeadLag(_) => Structure::PiLeadLag,
            Controller::Fixed(_) => Structure::Fixed,
            Controller::Discrete(_) => Structure::Discrete,
        }
    }

    /// The parameter values, in the order of [`Structure::params`].
    pub fn params(&self) -> Vec<f64> {
        match self {
            Controller::PiDoubleLag(p) => vec![p.k, p.t1, p.t2],
            Controller::PiLeadLag(p) => vec![p.k, p.t1, p.t2, p.t3, p.t4],
            Controller::Fixed(f) => vec![f.k],
            Controller::Discrete(_) => Vec::new(),
        }
    }

    /// The same structure with the parameter values `values` (in the order of
    /// [`Structure::params`]; missing ones keep their value). C(z) has none: unchanged.
    pub fn with_params(&self, values: &[f64]) -> Self {
        let mut v = self.params();
        for (slot, x) in v.iter_mut().zip(values) {
            *slot = *x;
        }
        match self {
            Controller::PiDoubleLag(_) => Controller::PiDoubleLag(LoopParams {
                k: v[0],
                t1: v[1],
                t2: v[2],
            }),
            Controller::PiLeadLag(_) => Controller::PiLeadLag(PiLeadLag {
                k: v[0],
                t1: v[1],
                t2: v[2],
                t3: v[3],
                t4: v[4],
            }),
            Controller::Fixed(f) => Controller::Fixed(FixedLoop {
                k: v[0],
                ..f.clone()
            }),
            Controller::Discrete(_) => self.clone(),
        }
    }

    /// The same structure with each parameter multiplied by its factor (in the order of
    /// [`Structure::params`]; missing factors are 1).
    pub fn scaled(&self, factors: &[f64]) -> Self {
        let v: Vec<f64> = self
            .params()
            .iter()
            .enumerate()
            .map(|(i, x)| x * factors.get(i).copied().unwrap_or(1.0))
            .collect();
        self.with_params(&v)
    }

    /// The same controller with the parameter `name` scaled by `factor` (None if the
    /// structure has no such parameter).
    pub fn with_param_scaled(&self, name: &str, factor: f64) -> Option<Self> {
        let i = self
            .structure()
            .params()
            .iter()
            .position(|p| p.name == name)?;
        let mut v = self.params();
        v[i] *= factor;
        Some(self.with_params(&v))
    }

    /// The named parameters with their values.
    pub fn named_params(&self) -> Vec<(Param, f64)> {
        self.structure()
            .params()
            .iter()
            .copied()
            .zip(self.params())
            .collect()
    }

    /// The gain parameter K (the loop gain, or the factor on a fixed loop; of C(z), its
    /// integrator's gain, [`ControllerZ::gain`], K/T1 of a mapped PI loop).
    pub fn gain(&self) -> f64 {
        match self {
            Controller::Discrete(cz) => cz.gain(),
            _ => self.params()[0],
        }
    }

    /// The same controller with its gain parameter set to `k` (every structure's first; C(z)
    /// scaled).
    pub fn with_gain(&self, k: f64) -> Self {
        match self {
            Controller::Discrete(cz) => Controller::Discrete(cz.with_gain(k)),
            _ => self.with_params(&[k]),
        }
    }

    /// The loop gain K = K_as·K_amp·K_tq where the structure has one (a fixed loop's K is
    /// a factor on a gain the file does not separate; C(z) itself has no K: its mid-band
    /// gain is no single coefficient).
    pub fn loop_gain(&self) -> Option<f64> {
        match self {
            Controller::PiDoubleLag(p) => Some(p.k),
            Controller::PiLeadLag(p) => Some(p.k),
            Controller::Fixed(_) => None,
            Controller::Discrete(_) => None,
        }
    }

    /// C(z) itself, where the controller is one ([`Controller::Discrete`]).
    pub fn as_discrete(&self) -> Option<&ControllerZ> {
        match self {
            Controller::Discrete(cz) => Some(cz),
            _ => None,
        }
    }

    /// The paper's parameters, when the loop is in the paper's form.
    pub fn as_pi_double_lag(&self) -> Option<LoopParams> {
        match self {
            Controller::PiDoubleLag(p) => Some(*p),
            _ => None,
        }
    }

    /// Q(s) at a complex point, evaluated from its factors.
    pub fn q(&self, s: Complex64) -> Complex64 {
        match self {
            Controller::PiDoubleLag(p) => p.q(s),
            Controller::PiLeadLag(p) => p.q(s),
            Controller::Fixed(f) => f.q(s),
            Controller::Discrete(_) => self.zpk().eval(s),
        }
    }

    /// Numerator and denominator of Q = N_Q/D_Q (real, ascending storage).
    pub fn num_den(&self) -> (Poly, Poly) {
        match self {
            Controller::PiDoubleLag(p) => p.num_den(),
            Controller::PiLeadLag(p) => p.num_den(),
            Controller::Fixed(f) => f.num_den(),
            Controller::Discrete(cz) => {
                let z = cz.continuous_zpk();
                let n = poly_of_roots(z.zeros.iter().copied()).scale(z.gain);
                (n, poly_of_roots(z.poles.iter().copied()))
            }
        }
    }

    /// Q(s) as a continuous transfer function.
    pub fn transfer_function(&self) -> TransferFunction {
        let (n, d) = self.num_den();
        TransferFunction::continuous(n, d)
    }

    /// Q in zero-pole-gain form: from the time constants where the structure has them,
    /// C(z)'s from its roots ([`ControllerZ::continuous_zpk`]), else from the roots of num
    /// and den.
    pub fn zpk(&self) -> Zpk {
        let real = |t: f64| Complex64::new(-1.0 / t, 0.0);
        let origin = Complex64::new(0.0, 0.0);
        match self {
            Controller::PiDoubleLag(p) => Zpk {
                gain: p.k / (p.t2 * p.t2),
                zeros: vec![real(p.t1)],
                poles: vec![origin, real(p.t2), real(p.t2)],
                rounding: 0.0,
            },
            Controller::PiLeadLag(p) => {
                let (gain, zeros) = if p.t3 == 0.0 {
                    (p.k / (p.t4 * p.t2), vec![real(p.t1)])
                } else {
                    (p.k * p.t3 / (p.t4 * p.t2), vec![real(p.t1), real(p.t3)])
                };
                Zpk {
                    gain,
                    zeros,
                    poles: vec![origin, real(p.t4), real(p.t2)],
                    rounding: 0.0,
                }
            }
            Controller::Fixed(_) => {
                let (n, d) = self.num_den();
                let zeros = if n.ascending().iter().all(|&c| c == 0.0) {
                    Vec::new()
                } else {
                    n.roots()
                };
                Zpk {
                    gain: n.leading() / d.leading(),
                    zeros,
                    poles: d.roots(),
                    rounding: 1e-6,
                }
            }
            Controller::Discrete(cz) => cz.continuous_zpk(),
        }
    }

    /// A state-space realization of Q: the first-order sections of a structure with time
    /// constants (`StateSpace::from_zpk`: the states keep the scales of an analog loop's
    /// signals); the scaled controllable canonical form of a fixed loop's num/den (its
    /// computed roots would carry the rounding of a double root, ~1e-8).
    pub fn state_space(&self) -> Result<StateSpace, LtiError> {
        let z = self.zpk();
        match self {
            Controller::Fixed(_) | Controller::Discrete(_) => {
                StateSpace::from_tf(&self.transfer_function())
            }
            _ => match StateSpace::from_zpk(z.gain, &z.zeros, &z.poles) {
                Some(ss) => Ok(ss),
                None => StateSpace::from_tf(&self.transfer_function()),
            },
        }
    }

    /// The controller's corner frequencies, rad/s: magnitudes of its nonzero poles and
    /// zeros (the time scales an analysis of the loop must resolve).
    pub fn corner_frequencies_rad_s(&self) -> Vec<f64> {
        let z = self.zpk();
        let mut v: Vec<f64> = z
            .zeros
            .iter()
            .chain(&z.poles)
            .map(|r| r.norm())
            .filter(|x| *x > 0.0 && x.is_finite())
            .collect();
        v.sort_by(f64::total_cmp);
        v
    }
}

/// Q(s) = gain · Π (s − z) / Π (s − p).
#[derive(Debug, Clone, PartialEq)]
pub struct Zpk {
    pub gain: f64,
    pub zeros: Vec<Complex64>,
    pub poles: Vec<Complex64>,
    /// Relative error of the roots (0 where they come from time constants; a fixed loop's
    /// are computed, a double root to about the square root of the rounding).
    pub rounding: f64,
}

impl Zpk {
    /// The value at s.
    pub fn eval(&self, s: Complex64) -> Complex64 {
        let num: Complex64 = self.zeros.iter().map(|z| s - z).product();
        let den: Complex64 = self.poles.iter().map(|p| s - p).product();
        self.gain * num / den
    }

    /// An upper bound of |Q(jω)| over ω in [a, b] (0 ≤ a ≤ b, rad/s): each |jω − z| is
    /// convex in ω, so at most its larger end value; each |jω − p| is at least the distance
    /// of p to the segment j[a, b]. ∞ where a pole lies on the segment.
    pub fn magnitude_bound(&self, a: f64, b: f64) -> f64 {
        let at = |w: f64, r: Complex64| (Complex64::new(0.0, w) - r).norm();
        let num: f64 = self.zeros.iter().map(|&z| at(a, z).max(at(b, z))).product();
        let den: f64 = self
            .poles
            .iter()
            .map(|&p| {
                let y = p.im.clamp(a, b);
                at(y, p)
            })
            .product();
        let m =
            self.gain.abs() * num / den * (1.0 + self.rounding).powi(self.poles.len() as i32 + 1);
        if m.is_nan() {
            f64::INFINITY
        } else {
            m
        }
    }
}

/// (T s + 1) as a polynomial.
fn first_order(t: f64) -> Poly {
    Poly::from_descending(&[t, 1.0])
}

#[cfg(test)]
mod tests;
