//! One design re-verified from its file: the loop, compensator, requirements, metrics
//! and checks every report section reads; for a design with `sampling:`, its sampled
//! loop.

use crate::model::lti::LtiError;
use crate::model::{catalog, Compensator, Controller, Gyro, RateSensor};
use crate::spec::sampling::Sampling;
use crate::spec::{DesignFile, Requirements};
use crate::verify::checks::{self, Check};
use crate::verify::{self, Metrics};

/// One design re-verified: the loop, its compensator, requirements, metrics and checks.
pub(crate) struct Verified {
    pub(crate) rs: RateSensor,
    pub(crate) comp: Option<Compensator>,
    pub(crate) req: Requirements,
    pub(crate) m: Metrics,
    pub(crate) chk: Vec<Check>,
}

pub(crate) fn verified(
    gyro: &Gyro,
    controller: Controller,
    comp: Option<&Compensator>,
    req: &Requirements,
) -> Verified {
    let rs = RateSensor::new(gyro.clone(), controller);
    let cross_hz = crate::spec::cross_report_freqs(req);
    let m = verify::verify(&rs, comp, &cross_hz);
    let chk = checks::check(req, &rs, comp, &m);
    Verified {
        rs,
        comp: comp.cloned(),
        req: req.clone(),
        m,
        chk,
    }
}

pub(crate) fn requirements_or_default(design: &DesignFile) -> Requirements {
    design.requirements.clone().unwrap_or_default()
}

/// The catalog loop of a design's gyro when the gyro is a catalog one (same parameters),
/// verified against the design's requirements.
pub(crate) fn catalog_of(design: &DesignFile) -> Option<Verified> {
    catalog::find(&design.gyro.name)
        .filter(|e| e.gyro == design.gyro)
        .map(|e| {
            let req = requirements_or_default(design);
            verified(&e.gyro, e.lp.into(), None, &req)
        })
}

/// A design's sampled loop as `verify` judges it: the sampled verification
/// ([`verify::sampled::verify_sampled_with`], its compensator in z if any) and its checks
/// ([`checks::check`]), and the analog loop's loop-at-a-time margins (drawn beside it).
pub(crate) struct SampledVerified {
    pub(crate) v: Verified,
    pub(crate) sm: verify::sampled::SampledMetrics,
    pub(crate) sampled_loop: verify::sampled::SampledLoop,
    pub(crate) analog_margins: verify::Margins,
}

/// The sampled loop of `controller` at `s` (its C(z) mapped, or itself where it is one),
/// verified. The analog margins of C(z) itself are those of its Tustin equivalent
/// ([`Controller::Discrete`]).
pub(crate) fn verified_sampled(
    gyro: &Gyro,
    controller: Controller,
    comp: Option<&Compensator>,
    req: &Requirements,
    s: Sampling,
) -> Result<SampledVerified, LtiError> {
    let rs = RateSensor::new(gyro.clone(), controller);
    let cross_hz = crate::spec::cross_report_freqs(req);
    let sm = verify::sampled::verify_sampled_with(&rs, s, comp, &cross_hz)?;
    let sampled_loop = verify::sampled::SampledLoop::new(&rs, s)?;
    let chk = checks::check(req, &rs, comp, &sm.metrics);
    let analog_margins = verify::loop_at_a_time_margins(&rs);
    Ok(SampledVerified {
        v: Verified {
            rs,
            comp: comp.cloned(),
            req: req.clone(),
            m: sm.metrics.clone(),
            chk,
        },
        sm,
        sampled_loop,
        analog_margins,
    })
}

/// [`catalog_of`] on the sampled loop at the design's sampling `s`, mapped
/// ([`Sampling::mapped`]: by Tustin beside a direct design; None also when that loop
/// cannot be built).
pub(crate) fn catalog_of_sampled(design: &DesignFile, s: Sampling) -> Option<Verified> {
    catalog::find(&design.gyro.name)
        .filter(|e| e.gyro == design.gyro)
        .and_then(|e| {
            let req = requirements_or_default(design);
            verified_sampled(&e.gyro, e.lp.into(), None, &req, s.mapped())
                .ok()
                .map(|x| x.v)
        })
}
