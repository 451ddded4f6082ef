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

/// Metrics the caller already has for a loop (a synthesis's final verification, its
/// catalog comparison), offered to a report so that it does not verify the same loop
/// again. `verify::verify` is a pure function of the loop, the compensator and the
/// report frequencies; a report uses known metrics only for the loop, compensator and
/// frequencies they were computed for, equal bit for bit (their `Debug` texts, which
/// spell every f64 exactly and tell -0 from 0), so its bytes are the same as without.
#[derive(Debug, Clone)]
pub struct KnownMetrics {
    key: String,
    metrics: Metrics,
}

impl KnownMetrics {
    /// `metrics` = `verify::verify(rs, comp, cross_hz)`.
    pub fn new(
        rs: &RateSensor,
        comp: Option<&Compensator>,
        cross_hz: &[f64],
        metrics: Metrics,
    ) -> Self {
        Self {
            key: known_key(rs, comp, cross_hz),
            metrics,
        }
    }
}

fn known_key(rs: &RateSensor, comp: Option<&Compensator>, cross_hz: &[f64]) -> String {
    format!("{:?}", (rs, comp, cross_hz))
}

pub(crate) fn verified(
    gyro: &Gyro,
    controller: Controller,
    comp: Option<&Compensator>,
    req: &Requirements,
) -> Verified {
    verified_known(gyro, controller, comp, req, &[])
}

/// [`verified`], taking the metrics from `known` when they are there for this loop.
pub(crate) fn verified_known(
    gyro: &Gyro,
    controller: Controller,
    comp: Option<&Compensator>,
    req: &Requirements,
    known: &[KnownMetrics],
) -> Verified {
    let rs = RateSensor::new(gyro.clone(), controller);
    let cross_hz = crate::spec::cross_report_freqs(req);
    let key = known_key(&rs, comp, &cross_hz);
    let m = match known.iter().find(|k| k.key == key) {
        Some(k) => k.metrics.clone(),
        None => verify::verify(&rs, comp, &cross_hz),
    };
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
pub(crate) fn catalog_of(design: &DesignFile, known: &[KnownMetrics]) -> Option<Verified> {
    catalog::find(&design.gyro.name)
        .filter(|e| e.gyro == design.gyro)
        .map(|e| {
            let req = requirements_or_default(design);
            verified_known(&e.gyro, e.lp.into(), None, &req, known)
        })
}
