//! Linear time-invariant systems: the algebra every loop of the tool is built from.
//!
//! A [`TransferFunction`] is a ratio of real polynomials in s (continuous time) or z
//! (sampled, with its sample period), with an input delay; a [`StateSpace`] is its
//! realization where the algebra needs matrices (the exact zero-order-hold
//! discretization, the step response). Controllers (`model::controller`) give their
//! transfer function here; the gyro model, the verifier and the reports ask for it.

pub mod c2d;
mod ss;
mod tf;

pub use c2d::Discretization;
pub use ss::StateSpace;
pub use tf::TransferFunction;

/// Continuous time (s-domain) or sampled with period `sample_period_s` (z-domain).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Time {
    Continuous,
    Discrete { sample_period_s: f64 },
}

impl Time {
    /// The sample period, s (None in continuous time).
    pub fn sample_period_s(self) -> Option<f64> {
        match self {
            Time::Continuous => None,
            Time::Discrete { sample_period_s } => Some(sample_period_s),
        }
    }
}

/// Why an operation on LTI systems has no answer.
#[derive(Debug, Clone, PartialEq)]
pub enum LtiError {
    /// The two systems live in different time domains (or sample periods).
    MixedTime { left: Time, right: Time },
    /// The numerator's degree exceeds the denominator's: no state-space realization.
    Improper {
        num_degree: usize,
        den_degree: usize,
    },
    /// The denominator is identically zero.
    ZeroDenominator,
    /// A continuous-time delay inside a feedback loop is not rational.
    DelayInLoop { input_delay_s: f64 },
    /// A discrete-time delay that is not a whole number of samples.
    FractionalDelay {
        input_delay_s: f64,
        sample_period_s: f64,
    },
    /// `direct` maps no continuous system: its C(z) is given (a design's `controller_z`).
    NoMap,
    /// A controller that is C(z) itself (searched with `direct`) asked for the map
    /// `method`: it is judged only as it is, with `direct`.
    NotMapped { method: &'static str },
    /// A controller that is C(z) at `its_rate_hz` asked for its C(z) at another rate.
    OtherRate { rate_hz: f64, its_rate_hz: f64 },
}

impl std::fmt::Display for LtiError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LtiError::MixedTime { left, right } => {
                write!(f, "cannot combine systems of different time domains ({left:?} and {right:?})")
            }
            LtiError::Improper { num_degree, den_degree } => write!(
                f,
                "improper transfer function: numerator degree {num_degree} above denominator degree {den_degree}"
            ),
            LtiError::ZeroDenominator => write!(f, "the denominator is identically zero"),
            LtiError::DelayInLoop { input_delay_s } => write!(
                f,
                "a continuous input delay ({input_delay_s} s) inside a feedback loop is not rational"
            ),
            LtiError::FractionalDelay { input_delay_s, sample_period_s } => write!(
                f,
                "input delay {input_delay_s} s is not a whole number of samples of {sample_period_s} s"
            ),
            LtiError::NoMap => write!(
                f,
                "the discretization `direct` maps no continuous controller: it judges a \
                 design's own C(z) (the `controller_z:` of a design synthesized with direct)"
            ),
            LtiError::NotMapped { method } => write!(
                f,
                "the controller is C(z) itself (searched with discretization direct): it maps \
                 by no `{method}`, and is judged with `direct` only"
            ),
            LtiError::OtherRate { rate_hz, its_rate_hz } => write!(
                f,
                "the controller is C(z) at {its_rate_hz} Hz, and the loop asks for {rate_hz} Hz"
            ),
        }
    }
}

impl std::error::Error for LtiError {}

#[cfg(test)]
mod tests;
