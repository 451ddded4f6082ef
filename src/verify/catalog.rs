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

/// The catalog loop verified against the spec's requirements: on the sampled loop when
/// the spec has `sampling:` (None also when that loop cannot be built).
pub fn compare_catalog(spec: &Spec) -> Option<CatalogComparison> {
    catalog_loop(spec).and_then(|lp| {
        let rs = RateSensor::new(spec.gyro.clone(), lp);
        let cross_hz = spec::cross_report_freqs(&spec.requirements);
        let metrics = match spec.sampling {
            Some(s) => {
                // Beside C(z) itself (`direct`), the catalog loop carried by Tustin.
                verify::sampled::verify_sampled(&rs, s.mapped(), &cross_hz)
                    .ok()?
                    .metrics
            }
            None => verify::verify(&rs, None, &cross_hz),
        };
        let checks = checks::check(&spec.requirements, &rs, None, &metrics);
        Some(CatalogComparison {
            lp,
            metrics,
            checks,
        })
    })
}
