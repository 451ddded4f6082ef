//! A sweep file, parsed and expanded: the specs of a design-space sweep and the labels and
//! axes its summaries need. Running it is `crate::sweep`'s job.

use crate::spec::{InputError, Spec};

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

/// Builds the specs of a sweep one at a time, from their index (a mixed-radix decode over
/// the axes): what lets a shard hold only its own specs.
pub trait PointSource: Send + Sync {
    /// Call `f` on the specs of indices `first`, `first + step`, ... (below the number of
    /// specs), in order, each built and validated by the rules of a spec file; stop at the
    /// first invalid one and return its error.
    fn each(
        &self,
        first: usize,
        step: usize,
        f: &mut dyn FnMut(usize, SweepPoint),
    ) -> Result<(), InputError>;
}

/// A parsed sweep file whose specs are built on demand (the manifest, and a way to build
/// the spec of any index): memory proportional to the axes, not to their product.
#[derive(Clone)]
pub struct SweepPlan {
    pub name: String,
    /// As [`SweepDef::gyros`].
    pub gyros: Vec<String>,
    /// As [`SweepDef::compensators`].
    pub compensators: Vec<String>,
    pub map: Vec<String>,
    pub map_values: Vec<Vec<Option<f64>>>,
    pub axes: Vec<(String, usize)>,
    /// Number of specs (the product of the axes), at most [`MAX_SWEEP_SPECS`].
    pub specs: usize,
    pub source: std::sync::Arc<dyn PointSource>,
}

impl std::fmt::Debug for SweepPlan {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SweepPlan")
            .field("name", &self.name)
            .field("axes", &self.axes)
            .field("specs", &self.specs)
            .finish_non_exhaustive()
    }
}

impl SweepPlan {
    /// Visit the specs `first`, `first + step`, ... in order (see [`PointSource::each`]).
    pub fn each(
        &self,
        first: usize,
        step: usize,
        mut f: impl FnMut(usize, SweepPoint),
    ) -> Result<(), InputError> {
        self.source.each(first, step.max(1), &mut f)
    }

    /// The specs `first`, `first + step`, ... with their indices (only those are built).
    pub fn points(
        &self,
        first: usize,
        step: usize,
    ) -> Result<Vec<(usize, SweepPoint)>, InputError> {
        let mut out = Vec::new();
        self.each(first, step, |i, p| out.push((i, p)))?;
        Ok(out)
    }

    /// Every spec, validated: the expanded sweep.
    pub fn expand(&self) -> Result<SweepDef, InputError> {
        let mut points = Vec::with_capacity(self.specs);
        self.each(0, 1, |_, p| points.push(p))?;
        Ok(SweepDef {
            name: self.name.clone(),
            gyros: self.gyros.clone(),
            compensators: self.compensators.clone(),
            map: self.map.clone(),
            map_values: self.map_values.clone(),
            axes: self.axes.clone(),
            points,
        })
    }
}
