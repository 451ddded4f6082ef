//! What a sweep is made of: its specs with their ids ([`items`]), the manifest
//! (`sweep.json`) that identifies its outputs, shards, and the default output directory.

use super::groups::{self, Grouping};
use super::FORMAT;
use crate::spec::sweep::{SweepDef, SweepPlan, SweepPoint};
use crate::spec::{InputError, Spec};
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

/// `sweep.json`: what identifies a sweep's outputs, and what the summaries need.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    pub format: u32,
    pub sweep: String,
    /// FNV-1a (64-bit, hex) of every id of the sweep, one per line, in order.
    pub sweep_hash: String,
    pub specs: usize,
    /// `i/N` for a shard, None for a whole sweep (and a merge).
    pub shard: Option<String>,
    pub gyros: Vec<String>,
    pub compensators: Vec<String>,
    pub map: Vec<String>,
    pub map_values: Vec<Vec<Option<f64>>>,
    pub axes: Vec<(String, usize)>,
    /// A shard's number of specs (`super::groups`: whole groups of specs that share a
    /// search); None for a whole sweep.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard_specs: Option<usize>,
    /// FNV-1a (64-bit, hex) of a shard's ids, one per line, in order; None for a whole
    /// sweep. A resumed shard must hold the same specs.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard_hash: Option<String>,
}

/// A shard `i/N` (i in 1..=N): the i-th of N contiguous runs of the groups of specs that
/// share a loop search, cut to about equal estimated cost (`super::groups`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub i: usize,
    pub n: usize,
}

impl Shard {
    /// Parse `i/N`, 1 <= i <= N.
    pub fn parse(s: &str) -> Result<Shard, ShardParseError> {
        let (a, b) = s
            .split_once('/')
            .ok_or_else(|| ShardParseError::NotIOverN(s.to_string()))?;
        let whole = |part: &str| {
            part.trim()
                .parse::<usize>()
                .map_err(|_| ShardParseError::NotWholeNumber {
                    shard: s.to_string(),
                    part: part.to_string(),
                })
        };
        let i = whole(a)?;
        let n = whole(b)?;
        if n == 0 || i == 0 || i > n {
            return Err(ShardParseError::OutOfRange(s.to_string()));
        }
        Ok(Shard { i, n })
    }
    pub fn label(&self) -> String {
        format!("{}/{}", self.i, self.n)
    }
}

/// Why a `--shard` argument (the text given) is not `i/N`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ShardParseError {
    /// No `/`.
    NotIOverN(String),
    /// `part` of `shard` is not a whole number.
    NotWholeNumber { shard: String, part: String },
    /// Not 1 <= i <= N.
    OutOfRange(String),
}

impl std::fmt::Display for ShardParseError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ShardParseError::NotIOverN(s) => write!(f, "--shard {s:?}: expected i/N, e.g. 2/8"),
            ShardParseError::NotWholeNumber { shard, part } => {
                write!(f, "--shard {shard:?}: {part:?} is not a whole number")
            }
            ShardParseError::OutOfRange(s) => write!(
                f,
                "--shard {s:?}: need 1 <= i <= N (shards are numbered from 1, as Slurm array \
                 tasks 1-N; for a 0-based index use $((INDEX + 1))/N)"
            ),
        }
    }
}

impl std::error::Error for ShardParseError {}

/// 64-bit FNV-1a: small, stable across platforms and releases (unlike `std`'s hasher).
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The canonical JSON of a spec's inputs (what the id hashes, and `inputs` in results);
/// `sampling` only for a sampled spec, so an analog spec's id is what it was before
/// sampling axes existed.
pub fn inputs_json(spec: &Spec) -> Value {
    let mut v = json!({
        "gyro": spec.gyro,
        "requirements": spec.requirements,
        "search": spec.search,
        "objective": spec.objective.name(),
        "compensator": spec.compensator,
        "tolerances": spec.tolerances,
    });
    if let Some(s) = spec.sampling.map(SamplingInputs::of) {
        v["sampling"] = serde_json::to_value(s).unwrap_or(Value::Null);
    }
    v
}

/// `sampling` of [`inputs_json`]: the keys of a spec's `sampling:`.
#[derive(Serialize)]
struct SamplingInputs {
    rate_hz: f64,
    delay_samples: usize,
    discretization: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    prewarp_hz: Option<f64>,
}

impl SamplingInputs {
    fn of(s: crate::spec::sampling::Sampling) -> SamplingInputs {
        SamplingInputs {
            rate_hz: s.rate_hz,
            delay_samples: s.delay_samples,
            discretization: s.discretization.name(),
            prewarp_hz: s.discretization.prewarp_hz(),
        }
    }
}

/// A spec of the sweep with its id.
#[derive(Debug, Clone)]
pub struct Item<'a> {
    pub index: usize,
    pub id: String,
    pub point: SweepPoint,
    pub gyro_label: &'a str,
    pub compensator_label: &'a str,
}

/// The text [`inputs_json`] serializes to, written directly (same fields, same order):
/// what an id hashes.
fn inputs_text(spec: &Spec) -> String {
    #[derive(Serialize)]
    struct Inputs<'a> {
        gyro: &'a crate::model::Gyro,
        requirements: &'a crate::spec::Requirements,
        search: &'a crate::spec::SearchBounds,
        objective: &'a str,
        compensator: &'a Option<crate::spec::CompensatorSpec>,
        tolerances: &'a Option<crate::spec::Tolerances>,
        #[serde(skip_serializing_if = "Option::is_none")]
        sampling: Option<SamplingInputs>,
    }
    serde_json::to_string(&Inputs {
        gyro: &spec.gyro,
        requirements: &spec.requirements,
        search: &spec.search,
        objective: spec.objective.name(),
        compensator: &spec.compensator,
        tolerances: &spec.tolerances,
        sampling: spec.sampling.map(SamplingInputs::of),
    })
    .unwrap_or_default()
}

/// The id of spec number `index`.
fn id_of(index: usize, spec: &Spec) -> String {
    let h = fnv1a64(inputs_text(spec).as_bytes());
    format!("{index:06}-{:08x}", (h >> 32) as u32)
}

impl Item<'_> {
    /// The canonical JSON of its spec ([`inputs_json`]): built when its line is written,
    /// not kept (a shard holds many items).
    pub fn inputs(&self) -> Value {
        inputs_json(&self.point.spec)
    }
}

/// Spec number `index` with its id (labels from the sweep's lists).
fn item<'a>(gyros: &'a [String], comps: &'a [String], index: usize, point: SweepPoint) -> Item<'a> {
    Item {
        index,
        id: id_of(index, &point.spec),
        gyro_label: gyros.get(point.gyro).map_or("", |s| s.as_str()),
        compensator_label: comps.get(point.compensator).map_or("", |s| s.as_str()),
        point,
    }
}

/// Every spec with its id, in order.
pub fn items(def: &SweepDef) -> Vec<Item<'_>> {
    def.points
        .iter()
        .enumerate()
        .map(|(index, point)| item(&def.gyros, &def.compensators, index, point.clone()))
        .collect()
}

/// The manifest of a sweep (or of one shard of it).
pub fn manifest(def: &SweepDef, items: &[Item], shard: Option<Shard>) -> Manifest {
    let mut hash = IdHash::default();
    for it in items {
        hash.add(&it.id);
    }
    Manifest {
        format: FORMAT,
        sweep: def.name.clone(),
        sweep_hash: hash.hex(),
        specs: items.len(),
        shard: shard.map(|s| s.label()),
        gyros: def.gyros.clone(),
        compensators: def.compensators.clone(),
        map: def.map.clone(),
        map_values: def.map_values.clone(),
        axes: def.axes.clone(),
        shard_specs: None,
        shard_hash: None,
    }
}

/// The manifest of a planned sweep (or of one shard of it), and the specs of the shard
/// (all without one) with their ids. Every spec of the sweep is built, validated and its
/// id hashed into the manifest, and for a shard its group noted (`super::groups`: one
/// entry per group of specs that share a search), then built again if it is the shard's;
/// only the shard's are kept: the memory is that of the shard and of the groups.
pub fn plan_items(
    plan: &SweepPlan,
    shard: Option<Shard>,
) -> Result<(Manifest, Vec<Item<'_>>), InputError> {
    let mut hash = IdHash::default();
    let mut mine = Vec::new();
    let mut grouping = Grouping::default();
    plan.each(0, 1, |index, point| {
        if shard.is_none() {
            let it = item(&plan.gyros, &plan.compensators, index, point);
            hash.add(&it.id);
            mine.push(it);
        } else {
            hash.add(&id_of(index, &point.spec));
            grouping.add(&point.spec);
        }
    })?;
    let (mut shard_specs, mut shard_hash) = (None, None);
    if let Some(s) = shard {
        let mut cut = grouping.assign(s.n);
        let mut h = IdHash::default();
        plan.each(0, 1, |index, point| {
            if cut.shard_of(&point.spec) == s.i {
                let it = item(&plan.gyros, &plan.compensators, index, point);
                h.add(&it.id);
                mine.push(it);
            }
        })?;
        shard_specs = Some(mine.len());
        shard_hash = Some(h.hex());
    }
    let man = Manifest {
        format: FORMAT,
        sweep: plan.name.clone(),
        sweep_hash: hash.hex(),
        specs: plan.specs,
        shard: shard.map(|s| s.label()),
        gyros: plan.gyros.clone(),
        compensators: plan.compensators.clone(),
        map: plan.map.clone(),
        map_values: plan.map_values.clone(),
        axes: plan.axes.clone(),
        shard_specs,
        shard_hash,
    };
    Ok((man, mine))
}

/// What `n` shards of a sweep hold: the number of specs of each (shard 1 first), the
/// number of loop searches of the whole run (groups) and the estimated cost of each
/// shard and of the whole run (`super::groups`, in loop searches without compensator).
#[derive(Debug, Clone, PartialEq)]
pub struct ShardLayout {
    pub specs: Vec<usize>,
    pub searches: usize,
    pub cost: Vec<f64>,
    pub whole_cost: f64,
}

/// The [`ShardLayout`] of `n` shards of `plan` (every spec built once, nothing kept).
pub fn shard_layout(plan: &SweepPlan, n: usize) -> Result<ShardLayout, InputError> {
    let mut grouping = Grouping::default();
    plan.each(0, 1, |_, point| grouping.add(&point.spec))?;
    let searches = grouping.groups();
    let mut cut = grouping.assign(n);
    let shards = cut.shards();
    let mut cost = vec![0.0; shards];
    let mut keys: Vec<std::collections::HashSet<u64>> = vec![Default::default(); shards];
    let mut whole_keys = std::collections::HashSet::new();
    let mut whole_cost = 0.0;
    plan.each(0, 1, |_, point| {
        let s = cut.shard_of(&point.spec) - 1;
        let (search, finish) = groups::estimated_cost(&point.spec);
        let k = groups::group_key(&point.spec);
        cost[s] += finish + if keys[s].insert(k) { search } else { 0.0 };
        whole_cost += finish + if whole_keys.insert(k) { search } else { 0.0 };
    })?;
    Ok(ShardLayout {
        specs: (1..=shards).map(|i| cut.shard_specs(i)).collect(),
        searches,
        cost,
        whole_cost,
    })
}

/// [`fnv1a64`] of the ids joined by newlines, fed one id at a time.
pub(super) struct IdHash {
    h: u64,
    first: bool,
}

impl Default for IdHash {
    fn default() -> Self {
        IdHash {
            h: fnv1a64(b""),
            first: true,
        }
    }
}

impl IdHash {
    fn feed(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.h ^= b as u64;
            self.h = self.h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    pub(super) fn add(&mut self, id: &str) {
        if !self.first {
            self.feed(b"\n");
        }
        self.first = false;
        self.feed(id.as_bytes());
    }
    pub(super) fn hex(&self) -> String {
        format!("{:016x}", self.h)
    }
}

/// Default output directory of sweep `name`: `results/sweeps/<name>` (a shard:
/// `.../shard-<i>-of-<N>`).
pub fn default_out(name: &str, shard: Option<Shard>) -> PathBuf {
    let base = Path::new("results").join("sweeps").join(name);
    match shard {
        Some(s) => base.join(format!("shard-{}-of-{}", s.i, s.n)),
        None => base,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::{
        CompensatorSpec, Objective, Requirement, Requirements, SearchBounds, Tolerances,
    };

    /// The id hashes the text of `inputs` (written without building it).
    #[test]
    fn inputs_text_is_the_text_of_inputs_json() {
        let gyro = crate::model::catalog::all()[0].gyro.clone();
        let requirements = {
            let mut r = Requirements::default();
            r.set_limit(Requirement::BandwidthHz, Some(40.0));
            r.cross_error_band_hz = Some([0.1, 20.0]);
            r
        };
        let search = SearchBounds::default_for(&gyro);
        let sampled = crate::spec::sampling::Sampling {
            rate_hz: 4000.0,
            delay_samples: 1,
            discretization: crate::spec::sampling::Discretization::TustinPrewarp {
                prewarp_hz: 400.0,
            },
        };
        for (compensator, tolerances, sampling) in [
            (None, None, None),
            (None, None, Some(sampled)),
            (
                Some(CompensatorSpec {
                    order: 2,
                    band_hz: [0.1, 20.0],
                    max_gain_db: 20.0,
                    main_tolerance_pct: 1.0,
                    sample_rate_hz: Some(1000.0),
                }),
                Some(Tolerances {
                    a_pct: 5.0,
                    h_pct: 0.0,
                    k_pct: 2.5,
                }),
                None,
            ),
        ] {
            let spec = Spec {
                controller: Default::default(),
                name: "s".into(),
                gyro: gyro.clone(),
                requirements: requirements.clone(),
                search,
                objective: Objective::MinCrossError,
                compensator,
                tolerances,
                sampling,
                electronics: None,
            };
            let via_value = serde_json::to_string(&inputs_json(&spec)).unwrap();
            assert_eq!(inputs_text(&spec), via_value);
        }
    }
}
