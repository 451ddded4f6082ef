//! What a sweep is made of: its specs with their ids ([`items`]), the manifest
//! (`sweep.json`) that identifies its outputs, shards, and the default output directory.

use super::FORMAT;
use crate::spec::sweep::{SweepDef, SweepPoint};
use crate::spec::Spec;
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
}

/// A shard `i/N`: the specs whose index mod N is i - 1 (i in 1..=N).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub i: usize,
    pub n: usize,
}

impl Shard {
    /// Parse `i/N`, 1 <= i <= N.
    pub fn parse(s: &str) -> Result<Shard, String> {
        let (a, b) = s
            .split_once('/')
            .ok_or_else(|| format!("--shard {s:?}: expected i/N, e.g. 2/8"))?;
        let i: usize = a
            .trim()
            .parse()
            .map_err(|_| format!("--shard {s:?}: {a:?} is not a whole number"))?;
        let n: usize = b
            .trim()
            .parse()
            .map_err(|_| format!("--shard {s:?}: {b:?} is not a whole number"))?;
        if n == 0 || i == 0 || i > n {
            return Err(format!(
                "--shard {s:?}: need 1 <= i <= N (shards are numbered from 1, as Slurm array \
                 tasks 1-N; for a 0-based index use $((INDEX + 1))/N)"
            ));
        }
        Ok(Shard { i, n })
    }
    pub fn contains(&self, index: usize) -> bool {
        index % self.n == self.i - 1
    }
    pub fn label(&self) -> String {
        format!("{}/{}", self.i, self.n)
    }
}

/// 64-bit FNV-1a: small, stable across platforms and releases (unlike `std`'s hasher).
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The canonical JSON of a spec's inputs (what the id hashes, and `inputs` in results).
pub fn inputs_json(spec: &Spec) -> Value {
    json!({
        "gyro": spec.gyro,
        "requirements": spec.requirements,
        "search": spec.search,
        "objective": spec.objective.name(),
        "compensator": spec.compensator,
        "tolerances": spec.tolerances,
    })
}

/// A spec of the sweep with its id.
#[derive(Debug, Clone)]
pub struct Item<'a> {
    pub index: usize,
    pub id: String,
    pub inputs: Value,
    pub point: &'a SweepPoint,
    pub gyro_label: &'a str,
    pub compensator_label: &'a str,
}

/// Every spec with its id, in order.
pub fn items(def: &SweepDef) -> Vec<Item<'_>> {
    def.points
        .iter()
        .enumerate()
        .map(|(index, point)| {
            let inputs = inputs_json(&point.spec);
            let text = serde_json::to_string(&inputs).unwrap_or_default();
            let h = fnv1a64(text.as_bytes());
            Item {
                index,
                id: format!("{index:06}-{:08x}", (h >> 32) as u32),
                inputs,
                point,
                gyro_label: def.gyros.get(point.gyro).map_or("", |s| s.as_str()),
                compensator_label: def
                    .compensators
                    .get(point.compensator)
                    .map_or("", |s| s.as_str()),
            }
        })
        .collect()
}

/// The manifest of a sweep (or of one shard of it).
pub fn manifest(def: &SweepDef, items: &[Item], shard: Option<Shard>) -> Manifest {
    let ids: Vec<&str> = items.iter().map(|i| i.id.as_str()).collect();
    Manifest {
        format: FORMAT,
        sweep: def.name.clone(),
        sweep_hash: format!("{:016x}", fnv1a64(ids.join("\n").as_bytes())),
        specs: items.len(),
        shard: shard.map(|s| s.label()),
        gyros: def.gyros.clone(),
        compensators: def.compensators.clone(),
        map: def.map.clone(),
        map_values: def.map_values.clone(),
        axes: def.axes.clone(),
    }
}

/// Default output directory: `results/sweeps/<name>` (a shard: `.../shard-<i>-of-<N>`).
pub fn default_out(def: &SweepDef, shard: Option<Shard>) -> PathBuf {
    let base = Path::new("results").join("sweeps").join(&def.name);
    match shard {
        Some(s) => base.join(format!("shard-{}-of-{}", s.i, s.n)),
        None => base,
    }
}
