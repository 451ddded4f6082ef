//! A sweep file, parsed and expanded: the specs of a design-space sweep and the labels and
//! axes its summaries need. Running it is `crate::sweep`'s job.

use crate::spec::Spec;

/// Largest number of specs one sweep file may expand to.
pub const MAX_SWEEP_SPECS: usize = 1_000_000;
/// Largest `steps` of a range.
pub const MAX_RANGE_STEPS: usize = 10_000;
/// A parsed and expanded sweep file.
#[derive(Debug, Clone)]
pub struct SweepDef {
    pub name: String,
    /// Gyro labels (catalog or inline names, `#k` added where they repeat), in order.
    pub gyros: Vec<String>,
    /// Compensator labels (`none`, `order 2, 0.1-20 Hz`, ...), in order.
    pub compensators: Vec<String>,
    /// Requirement keys of the feasibility maps: x, then y (0, 1 or 2 keys).
    pub map: Vec<String>,
    /// Values of each map axis, in sweep order (None: no requirement).
    pub map_values: Vec<Vec<Option<f64>>>,
    /// Every axis and its number of values, in product order.
    pub axes: Vec<(String, usize)>,
    /// The specs, in product order.
    pub points: Vec<SweepPoint>,
}

/// One spec of a sweep.
#[derive(Debug, Clone)]
pub struct SweepPoint {
    /// Index into [`SweepDef::gyros`].
    pub gyro: usize,
    /// Index into [`SweepDef::compensators`].
    pub compensator: usize,
    pub spec: Spec,
}
