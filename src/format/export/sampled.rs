//! The sampled loop of a design with `sampling:`, as the python-control and MATLAB scripts
//! rebuild it: the sampling and the discrete controller C(z) with the coefficients
//! `dtg-synth verify` uses (`Controller::discrete`, the `controller_z` of `verify --json`).
//! The scripts discretize the plant themselves (their tool's zero-order hold).
//!
//! A design with a decoupling compensator is refused here: the scripts do not rebuild it,
//! so their cross error would be the loop's, not the compensated outputs' `verify` gives.

use crate::model::RateSensor;
use crate::spec::sampling::Sampling;
use crate::spec::DesignFile;

/// The sampled loop of an export.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledExport {
    pub sampling: Sampling,
    /// C(z) without the delay, descending powers of z (den monic), as `verify` uses it.
    pub controller_z_num: Vec<f64>,
    pub controller_z_den: Vec<f64>,
}

/// Why a design has no script of its sampled loop.
#[derive(Debug, Clone, PartialEq)]
pub enum ExportError {
    /// Something the scripts of the sampled loop do not rebuild (a compensator): the
    /// design file's field and what it holds.
    NotSampled {
        field: &'static str,
        what: &'static str,
    },
    /// The controller has no map to z at the design's sampling (the reason).
    Discretization(String),
    /// The controller is C(z) itself (`direct`): the scripts rebuild the loop from a
    /// continuous Q(s), and its Tustin equivalent is no design (a zero of C(z) near
    /// z = −1 puts one of it near s = ∞, beyond what their analog figures resolve).
    DiscreteController,
}

impl ExportError {
    /// The design file's field the error is about, a dotted path.
    pub fn field(&self) -> &'static str {
        match self {
            Self::NotSampled { field, .. } => field,
            Self::Discretization(_) => "sampling",
            Self::DiscreteController => "controller",
        }
    }
}

impl std::fmt::Display for ExportError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotSampled { what, .. } => write!(
                f,
                "{what} is not yet in the scripts of a sampled loop, so there is no script of \
                 this design's sampled loop (remove it, or remove `sampling:` to export the \
                 analog loop; `dtg-synth verify` judges the sampled loop with it)"
            ),
            Self::Discretization(m) => write!(f, "the sampled loop cannot be built: {m}"),
            Self::DiscreteController => write!(
                f,
                "the controller is C(z) itself (discretization direct), and the scripts \
                 rebuild the loop from a continuous Q(s): `--to c` writes its difference \
                 equation, `dtg-synth verify --json` its figures"
            ),
        }
    }
}

impl std::error::Error for ExportError {}

/// What of `design` the scripts of its sampled loop do not rebuild: its compensator
/// (their cross error would be the loop's, not the compensated outputs' `verify` gives).
fn not_sampled(design: &DesignFile) -> Option<ExportError> {
    crate::verify::sampled::not_sampled(design.compensator.is_some()).map(|n| {
        ExportError::NotSampled {
            field: n.field(),
            what: n.what(),
        }
    })
}

/// The sampled loop of `design` (None: no `sampling:`, an analog export), or why it is
/// refused.
pub fn sampled_export(design: &DesignFile) -> Result<Option<SampledExport>, ExportError> {
    let Some(sampling) = design.sampling else {
        return Ok(None);
    };
    if let Some(e) = not_sampled(design) {
        return Err(e);
    }
    let rs = RateSensor::new(design.gyro.clone(), design.controller.clone());
    let c = rs
        .controller
        .discrete(sampling.discretization, sampling.sample_period_s())
        .map_err(|e| ExportError::Discretization(e.to_string()))?;
    Ok(Some(SampledExport {
        sampling,
        controller_z_num: c.num().descending(),
        controller_z_den: c.den().descending(),
    }))
}

/// The sampling in one line for the scripts' comments: "4000 Hz, 1 sample delay, tustin".
pub(crate) fn sampling_line(s: &Sampling) -> String {
    let d = s.delay_samples;
    let pw = s
        .discretization
        .prewarp_hz()
        .map(|f| format!(" at {} Hz", super::num(f)))
        .unwrap_or_default();
    format!(
        "{} Hz, {d} sample{} delay, {}{pw}",
        super::num(s.rate_hz),
        if d == 1 { "" } else { "s" },
        s.discretization.name()
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Compensator;
    use crate::spec::sampling::Discretization;

    fn design(sampling: Option<Sampling>) -> DesignFile {
        let e = crate::model::catalog::find("MG-4").unwrap();
        DesignFile {
            name: "t".into(),
            gyro: e.gyro.clone(),
            controller: e.lp.into(),
            compensator: None,
            requirements: None,
            sampling,
            electronics: None,
        }
    }

    const S: Sampling = Sampling {
        rate_hz: 4000.0,
        delay_samples: 1,
        discretization: Discretization::Tustin,
    };

    #[test]
    fn analog_designs_have_no_sampled_part() {
        assert_eq!(sampled_export(&design(None)), Ok(None));
    }

    #[test]
    fn the_controller_is_the_verifiers() {
        let d = design(Some(S));
        let got = sampled_export(&d).unwrap().unwrap();
        let rs = RateSensor::new(d.gyro.clone(), d.controller.clone());
        let sm = crate::verify::sampled::verify_sampled(&rs, S, &[20.0]).unwrap();
        assert_eq!(got.controller_z_num, sm.controller_z_num);
        assert_eq!(got.controller_z_den, sm.controller_z_den);
        assert_eq!(sampling_line(&S), "4e3 Hz, 1 sample delay, tustin");
    }

    /// Any settling band and a band cross error are exported; a compensator, which the
    /// scripts do not rebuild, is refused on its field.
    #[test]
    fn only_a_compensator_is_refused() {
        let mut d = design(Some(S));
        let mut r = crate::spec::Requirements::default();
        r.settling_band_pct = 5.0;
        r.set_limit(crate::spec::Requirement::SettlingTimeS, Some(0.1));
        r.cross_error_band_hz = Some([1.0, 10.0]);
        d.requirements = Some(r);
        assert!(sampled_export(&d).unwrap().is_some());
        d.compensator = Some(Compensator {
            num: vec![2e-4],
            den: vec![1.0],
        });
        let e = sampled_export(&d).unwrap_err();
        assert_eq!(e.field(), "compensator");
        assert!(e
            .to_string()
            .contains("not yet in the scripts of a sampled loop"));
        // Without sampling the same design exports its analog loop.
        d.sampling = None;
        assert_eq!(sampled_export(&d), Ok(None));
    }
}
