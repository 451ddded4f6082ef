//! The catalog loop (Table 1) of a spec's gyro, verified against the same requirements:
//! what reports and summaries set beside a synthesized design.

use crate::model::catalog;
use crate::model::{LoopParams, RateSensor};
use crate::spec::{self, Spec};
use crate::verify::checks::{self, Check};
use crate::verify::{self, Metrics};

/// The catalog loop of the spec's gyro, when the gyro is a catalog one (same parameters).
pub fn catalog_loop(spec: &Spec) -> Option<LoopParams> {
    catalog::loop_of(&spec.gyro)
}

/// The catalog loop verified against the same requirements.
pub struct CatalogComparison {
    pub lp: LoopParams,
    pub metrics: Metrics,
    pub checks: Vec<Check>,
}

pub fn compare_catalog(spec: &Spec) -> Option<CatalogComparison> {
    catalog_loop(spec).map(|lp| {
        let rs = RateSensor::new(spec.gyro.clone(), lp);
        let metrics = verify::verify(&rs, None, &spec::cross_report_freqs(&spec.requirements));
        let checks = checks::check(&spec.requirements, &rs, None, &metrics);
        CatalogComparison {
            lp,
            metrics,
            checks,
        }
    })
}
