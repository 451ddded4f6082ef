//! One design re-verified from its file: the loop, compensator, requirements, metrics
//! and checks every report section reads.

use crate::model::{catalog, Compensator, Controller, Gyro, RateSensor};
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
