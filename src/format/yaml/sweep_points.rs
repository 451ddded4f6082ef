//! The specs of a sweep file, built one at a time from their index: a mixed-radix decode
//! over the axes (gyro, requirements, search, objective, compensator, tolerances, sampling;
//! the last varies fastest). Nothing of the size of the product is ever held: a shard builds only
//! its own specs, and a whole pass keeps only the last requirement combination and search
//! bounds it built.

use super::ctx::{describe, Ctx, R};
use super::spec::{compensator_spec, requirements, search};
use crate::model::Gyro;
use crate::spec::sampling::Sampling;
use crate::spec::sweep::{PointSource, SweepPoint};
use crate::spec::{
    CompensatorSpec, InputError, Objective, Requirements, SearchBounds, Spec, Tolerances,
};
use serde_yaml::Value;

/// One swept axis: a key and its values (None: no value, e.g. no requirement).
pub(super) type Axis = (String, Vec<Option<Value>>);
/// One combination of axis values.
pub(super) type Combo = Vec<(String, Option<Value>)>;

/// Everything a spec of the sweep is built from: the parsed axes and the file's text (for
/// the lines of the errors).
pub(super) struct Expansion {
    pub(super) file: String,
    pub(super) text: String,
    pub(super) name: String,
    pub(super) gyros: Vec<Gyro>,
    pub(super) req_axes: Vec<Axis>,
    pub(super) req_path: Vec<String>,
    pub(super) search_axes: Vec<Axis>,
    pub(super) search_path: Vec<String>,
    pub(super) objectives: Vec<Objective>,
    pub(super) comp_values: Vec<Value>,
    pub(super) comp_path: Vec<String>,
    pub(super) tolerances: Vec<Option<Tolerances>>,
    /// The samplings, in product order (`[None]`: an analog sweep).
    pub(super) samplings: Vec<Option<Sampling>>,
    /// Number of specs (checked against the limit before this is built).
    pub(super) specs: usize,
}

/// Number of combinations of `axes` (1 without axes); the caller has bounded the product.
pub(super) fn combos(axes: &[Axis]) -> usize {
    axes.iter().map(|(_, v)| v.len()).product()
}

/// Combination number `k` of `axes` (the last axis varies fastest).
pub(super) fn combo_at(axes: &[Axis], mut k: usize) -> Combo {
    let mut out: Combo = axes
        .iter()
        .rev()
        .map(|(key, vals)| {
            let v = vals[k % vals.len()].clone();
            k /= vals.len();
            (key.clone(), v)
        })
        .collect();
    out.reverse();
    out
}

/// A mapping with the combination's present values.
pub(super) fn mapping_of(combo: &[(String, Option<Value>)]) -> Value {
    let mut m = serde_yaml::Mapping::new();
    for (k, v) in combo {
        if let Some(v) = v {
            m.insert(Value::String(k.clone()), v.clone());
        }
    }
    Value::Mapping(m)
}

fn describe_value(v: &Value) -> String {
    match v {
        Value::Number(n) => n.to_string(),
        Value::String(s) => s.clone(),
        Value::Sequence(s) => format!(
            "[{}]",
            s.iter().map(describe_value).collect::<Vec<_>>().join(", ")
        ),
        other => describe(other),
    }
}

pub(super) fn describe_combo(combo: &[(String, Option<Value>)]) -> String {
    combo
        .iter()
        .map(|(k, v)| match v {
            Some(v) => format!("{k} = {}", describe_value(v)),
            None => format!("{k} = none"),
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// Name the element of a list an error is about (when there is more than one).
pub(super) fn element_error(mut e: InputError, i: usize, n: usize) -> InputError {
    if n > 1 {
        e.message = format!("value {} of {}: {}", i + 1, n, e.message);
    }
    e
}

impl Expansion {
    /// Requirement combination `r`, validated as a spec's `requirements:` section.
    pub(super) fn requirements_at(&self, ctx: &Ctx, r: usize) -> R<Requirements> {
        let combo = combo_at(&self.req_axes, r);
        requirements(ctx, &mapping_of(&combo), self.req_path.clone()).map_err(|mut e| {
            e.message = format!("with {}: {}", describe_combo(&combo), e.message);
            e
        })
    }

    /// The compensator values, resolved for one requirement combination (the default band
    /// ends at its cross_error_at_hz).
    pub(super) fn compensators_for(
        &self,
        ctx: &Ctx,
        req: &Requirements,
    ) -> R<Vec<Option<CompensatorSpec>>> {
        let n = self.comp_values.len();
        self.comp_values
            .iter()
            .enumerate()
            .map(|(i, x)| {
                compensator_spec(ctx, x, self.comp_path.clone(), req.cross_error_at_hz)
                    .map_err(|e| element_error(e, i, n))
            })
            .collect()
    }

    /// The search bounds of search combination `b` for gyro `g`.
    pub(super) fn bounds_at(&self, ctx: &Ctx, g: &Gyro, b: usize) -> R<SearchBounds> {
        let combo = combo_at(&self.search_axes, b);
        let s = crate::model::Structure::PiDoubleLag;
        search(ctx, &mapping_of(&combo), self.search_path.clone(), g, s).map_err(|mut e| {
            if combos(&self.search_axes) > 1 {
                e.message = format!("with {}: {}", describe_combo(&combo), e.message);
            }
            e
        })
    }
}

/// What a pass over the specs built last (consecutive specs share most of it).
#[derive(Default)]
struct Memo {
    req: Option<(usize, Requirements, Vec<Option<CompensatorSpec>>)>,
    bounds: Option<((usize, usize), SearchBounds)>,
}

impl PointSource for Expansion {
    fn each(
        &self,
        first: usize,
        step: usize,
        f: &mut dyn FnMut(usize, SweepPoint),
    ) -> Result<(), InputError> {
        let ctx = Ctx::new(&self.file, &self.text);
        let (n_tol, n_comp, n_obj) = (
            self.tolerances.len(),
            self.comp_values.len(),
            self.objectives.len(),
        );
        let (n_search, n_req) = (combos(&self.search_axes), combos(&self.req_axes));
        let mut memo = Memo::default();
        for index in (first..self.specs).step_by(step.max(1)) {
            let mut k = index;
            let mut digit = |n: usize| {
                let d = k % n;
                k /= n;
                d
            };
            let s = digit(self.samplings.len());
            let (t, c, o) = (digit(n_tol), digit(n_comp), digit(n_obj));
            let (b, r) = (digit(n_search), digit(n_req));
            let g = k;
            let (req, comps) = match memo.req.take() {
                Some((rr, req, comps)) if rr == r => (req, comps),
                _ => {
                    let req = self.requirements_at(&ctx, r)?;
                    let comps = self.compensators_for(&ctx, &req)?;
                    (req, comps)
                }
            };
            let bounds = match memo.bounds {
                Some((gb, bounds)) if gb == (g, b) => bounds,
                _ => self.bounds_at(&ctx, &self.gyros[g], b)?,
            };
            let spec = Spec {
                controller: Default::default(),
                name: self.name.clone(),
                gyro: self.gyros[g].clone(),
                requirements: req.clone(),
                search: bounds,
                objective: self.objectives[o],
                compensator: comps[c].clone(),
                tolerances: self.tolerances[t],
                sampling: self.samplings[s],
                electronics: None,
            };
            memo.req = Some((r, req, comps));
            memo.bounds = Some(((g, b), bounds));
            spec.validate()
                .map_err(|e| ctx.at(&e.path(), e.message()))?;
            f(
                index,
                SweepPoint {
                    gyro: g,
                    compensator: c,
                    spec,
                },
            );
        }
        Ok(())
    }
}
