//! The sampled loop of a design with `sampling:`, as the python-control and MATLAB scripts
//! rebuild it: the sampling, the discrete controller C(z) with the coefficients
//! `dtg-synth verify` uses (`Controller::discrete`, the `controller_z` of `verify --json`;
//! of a `direct` design C(z) itself) and the decoupling compensator's C(z), mapped as the
//! verifier maps it (`SampledCompensator`, the `compensator_z` of `verify --json`). The
//! scripts discretize the plant themselves (their tool's zero-order hold).

use crate::model::RateSensor;
use crate::spec::sampling::{Discretization, Sampling};
use crate::spec::DesignFile;
use crate::verify::sampled::SampledCompensator;

/// The sampled loop of an export.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledExport {
    pub sampling: Sampling,
    /// C(z) without the delay, descending powers of z (den monic), as `verify` uses it.
    pub controller_z_num: Vec<f64>,
    pub controller_z_den: Vec<f64>,
    /// The compensator's C(z) (num, den: descending powers of z, den monic), if any.
    pub compensator_z: Option<(Vec<f64>, Vec<f64>)>,
}

impl SampledExport {
    /// The controller is C(z) itself (`direct`): there is no continuous loop to rebuild.
    pub fn is_direct(&self) -> bool {
        matches!(self.sampling.discretization, Discretization::Direct)
    }
}

/// Why a design has no export.
#[derive(Debug, Clone, PartialEq)]
pub enum ExportError {
    /// The controller has no map to z at the design's sampling (the reason).
    Discretization(String),
    /// The compensator has no map to z at the design's sampling (the reason).
    CompensatorZ(String),
    /// The controller is C(z) itself (`direct`) and the export is of the continuous loop
    /// (the JSON state space): its Tustin equivalent is no design (a zero of C(z) near
    /// z = −1 puts one of it near s = ∞).
    DiscreteController,
}

impl ExportError {
    /// The design file's field the error is about, a dotted path.
    pub fn field(&self) -> &'static str {
        match self {
            Self::Discretization(_) => "sampling",
            Self::CompensatorZ(_) => "compensator",
            Self::DiscreteController => "controller",
        }
    }
}

impl std::fmt::Display for ExportError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Discretization(m) => write!(f, "the sampled loop cannot be built: {m}"),
            Self::CompensatorZ(m) => {
                write!(f, "the compensator cannot be mapped to z: {m}")
            }
            Self::DiscreteController => write!(
                f,
                "the controller is C(z) itself (discretization direct), and the JSON state \
                 space is of a continuous loop: `--to python-control` and `--to matlab` \
                 rebuild its sampled loop, `--to c` writes its difference equation"
            ),
        }
    }
}

impl std::error::Error for ExportError {}

/// The sampled loop of `design` (None: no `sampling:`, an analog export), or why it cannot
/// be built.
pub fn sampled_export(design: &DesignFile) -> Result<Option<SampledExport>, ExportError> {
    let Some(sampling) = design.sampling else {
        return Ok(None);
    };
    let rs = RateSensor::new(design.gyro.clone(), design.controller.clone());
    let ts = sampling.sample_period_s();
    let c = rs
        .controller
        .discrete(sampling.discretization, ts)
        .map_err(|e| ExportError::Discretization(e.to_string()))?;
    let compensator_z = match &design.compensator {
        Some(comp) => {
            let sc = SampledCompensator::new(comp, sampling.discretization, ts)
                .map_err(|e| ExportError::CompensatorZ(e.to_string()))?;
            Some((sc.tf.num().descending(), sc.tf.den().descending()))
        }
        None => None,
    };
    Ok(Some(SampledExport {
        sampling,
        controller_z_num: c.num().descending(),
        controller_z_den: c.den().descending(),
        compensator_z,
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

    /// Any settling band, a band cross error and a compensator are exported; the
    /// compensator's C(z) is the verifier's.
    #[test]
    fn a_compensator_is_mapped_as_the_verifier_maps_it() {
        let mut d = design(Some(S));
        let mut r = crate::spec::Requirements::default();
        r.settling_band_pct = 5.0;
        r.set_limit(crate::spec::Requirement::SettlingTimeS, Some(0.1));
        r.cross_error_band_hz = Some([1.0, 10.0]);
        d.requirements = Some(r);
        assert_eq!(sampled_export(&d).unwrap().unwrap().compensator_z, None);
        let comp = Compensator {
            num: vec![1e-6, 2e-4],
            den: vec![1e-3, 1.0],
        };
        d.compensator = Some(comp.clone());
        let got = sampled_export(&d).unwrap().unwrap();
        let rs = RateSensor::new(d.gyro.clone(), d.controller.clone());
        let sm = crate::verify::sampled::verify_sampled_with(&rs, S, Some(&comp), &[20.0]).unwrap();
        assert_eq!(got.compensator_z, sm.compensator_z);
        assert!(got.compensator_z.is_some() && !got.is_direct());
        // Without sampling the same design exports its analog loop.
        d.sampling = None;
        assert_eq!(sampled_export(&d), Ok(None));
    }
}
