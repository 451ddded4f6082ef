//! Which specs go to which shard: whole groups of specs that share a loop search
//! (`synthesis::search_key`), contiguous in the order of their first spec, cut into
//! shards of about equal estimated cost. A shard then searches each of its groups once,
//! as the whole run does, and N shards cost about 1/N of the whole run each.
//!
//! The *shard order* lists the specs group by group (groups by their first index, the
//! specs of a group by index); shard i of N is one contiguous run of it, between two cuts.
//! A cut falls between groups unless that leaves a shard more than half a shard's cost
//! off its share, or a shard empty (fewer groups than shards): then it splits a group,
//! whose two parts each search once. The cuts depend on the sweep and N alone, so every
//! shard, `sweep status` and `sweep slurm` compute the same ones.
//!
//! Memory: one entry per group (the 64-bit FNV-1a hash of its key, its size and cost),
//! never one per spec held beyond it.

use super::plan::fnv1a64;
use crate::spec::Spec;
use std::collections::HashMap;

/// Estimated cost of a loop search without compensator, the unit of the estimates (about
/// 7 ms on one core: the median of the nightly sweep's uncompensated specs).
pub const LOOP_SEARCH_COST: f64 = 1.0;
/// Estimated cost of a loop search with the compensator's design (about 85 ms on one
/// core in the nightly sweep: a search and its compensator over five specs).
pub const COMPENSATED_SEARCH_COST: f64 = 12.0;
/// Estimated cost of finishing one spec from its group's search (the checks against its
/// own limits: about 0.04 ms).
pub const FINISH_COST: f64 = 0.01;
/// Extra cost of a spec with tolerances, without compensator: the worst case over the
/// tolerance box, verified per spec in its finish (about 130 ms on one core,
/// tests/slurm/sweep.yaml).
pub const TOLERANCE_FINISH_COST: f64 = 18.0;
/// The same with a compensator (every plant of the box verified with it: about 0.9 s).
pub const COMPENSATED_TOLERANCE_FINISH_COST: f64 = 130.0;

/// The estimated cost of the search of `spec`'s group, and of finishing `spec` from it.
pub fn estimated_cost(spec: &Spec) -> (f64, f64) {
    let search = if spec.compensator.is_some() {
        COMPENSATED_SEARCH_COST
    } else {
        LOOP_SEARCH_COST
    };
    let finish = FINISH_COST
        + match (&spec.tolerances, &spec.compensator) {
            (None, _) => 0.0,
            (Some(_), None) => TOLERANCE_FINISH_COST,
            (Some(_), Some(_)) => COMPENSATED_TOLERANCE_FINISH_COST,
        };
    (search, finish)
}

/// The 64-bit key of a spec's group (FNV-1a of its search key). Two keys meeting by a
/// hash collision only put two groups in one shard: nothing else reads it.
pub fn group_key(spec: &Spec) -> u64 {
    fnv1a64(crate::synthesis::search_key(spec).as_bytes())
}

#[derive(Debug, Clone, Copy)]
struct Group {
    specs: u64,
    search_cost: f64,
    finish_cost: f64,
}

/// The groups of a sweep, fed its specs in index order ([`Grouping::add`]).
#[derive(Debug, Default)]
pub struct Grouping {
    number: HashMap<u64, u32>,
    groups: Vec<Group>,
}

impl Grouping {
    /// Spec after spec, in index order.
    pub fn add(&mut self, spec: &Spec) {
        let (search_cost, finish_cost) = estimated_cost(spec);
        let next = self.groups.len() as u32;
        let g = *self.number.entry(group_key(spec)).or_insert(next);
        if g == next {
            self.groups.push(Group {
                specs: 0,
                search_cost,
                finish_cost: 0.0,
            });
        }
        let gr = &mut self.groups[g as usize];
        gr.specs += 1;
        gr.finish_cost += finish_cost;
    }

    /// Number of groups (searches of a whole run).
    pub fn groups(&self) -> usize {
        self.groups.len()
    }

    /// Cut into `n` shards (n >= 1, at most the number of specs).
    pub fn assign(self, n: usize) -> Assignment {
        let specs: u64 = self.groups.iter().map(|g| g.specs).sum();
        let n = n.clamp(1, specs.max(1) as usize);
        let cost = |g: &Group| g.search_cost + g.finish_cost;
        let total: f64 = self.groups.iter().map(cost).sum();
        let share = total / n as f64;
        // Position (in the shard order) and cost before each group.
        let mut start = Vec::with_capacity(self.groups.len() + 1);
        let mut before = Vec::with_capacity(self.groups.len() + 1);
        let (mut p, mut c) = (0u64, 0.0f64);
        for g in &self.groups {
            start.push(p);
            before.push(c);
            p += g.specs;
            c += cost(g);
        }
        start.push(p);
        before.push(c);
        let mut cuts = vec![0u64];
        let mut gi = 0usize; // first group boundary not yet passed
        for k in 1..n {
            let target = share * k as f64;
            let prev = *cuts.last().unwrap_or(&0);
            // Leave at least one spec for each shard after this one.
            let latest = specs - (n - k) as u64;
            while gi + 1 < before.len() && before[gi + 1] <= target {
                gi += 1;
            }
            // The group boundaries either side of the target; the nearer, if allowed.
            let mut best: Option<(f64, u64)> = None;
            for b in [gi, gi + 1] {
                if let (Some(&pos), Some(&cb)) = (start.get(b), before.get(b)) {
                    if pos > prev && pos <= latest {
                        let err = (cb - target).abs();
                        if best.is_none_or(|(e, _)| err < e) {
                            best = Some((err, pos));
                        }
                    }
                }
            }
            // Splitting the group the target falls in: at the spec where its cost (its
            // search first) reaches the target; the right part searches again.
            let g = gi.min(self.groups.len() - 1);
            let gr = &self.groups[g];
            let per = gr.finish_cost / gr.specs as f64;
            let into = ((target - before[g] - gr.search_cost) / per.max(1e-12))
                .ceil()
                .clamp(1.0, gr.specs as f64) as u64;
            let split = (start[g] + into).clamp(prev + 1, latest);
            let split_err =
                (before[g] + gr.search_cost + per * (split - start[g]) as f64 - target).abs();
            let cut = match best {
                Some((err, pos)) if err <= share / 2.0 || split_err >= err / 2.0 => pos,
                _ => split,
            };
            cuts.push(cut);
        }
        cuts.push(specs);
        Assignment {
            number: self.number,
            start,
            cuts,
            seen: Vec::new(),
        }
    }
}

/// The cut of a sweep into shards; [`Assignment::shard_of`] places its specs, fed in index
/// order.
#[derive(Debug)]
pub struct Assignment {
    number: HashMap<u64, u32>,
    /// Position of each group's first spec in the shard order (and the total at the end).
    start: Vec<u64>,
    /// Positions where shards begin (`cuts[i - 1]` for shard i) and the total.
    cuts: Vec<u64>,
    /// Specs of each group placed so far.
    seen: Vec<u32>,
}

impl Assignment {
    /// Number of shards.
    pub fn shards(&self) -> usize {
        self.cuts.len() - 1
    }

    /// Number of specs of shard `i` (1-based).
    pub fn shard_specs(&self, i: usize) -> usize {
        (self.cuts[i] - self.cuts[i - 1]) as usize
    }

    /// The shard (1-based) of the next spec, `spec` (specs fed in index order, each once).
    pub fn shard_of(&mut self, spec: &Spec) -> usize {
        if self.seen.is_empty() {
            self.seen = vec![0; self.start.len() - 1];
        }
        let g = self.number.get(&group_key(spec)).copied().unwrap_or(0) as usize;
        let pos = self.start[g] + self.seen[g] as u64;
        self.seen[g] += 1;
        // The last cut at or before pos.
        self.cuts
            .partition_point(|&c| c <= pos)
            .clamp(1, self.shards())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grouping(groups: &[(u64, f64, f64)]) -> Grouping {
        let mut g = Grouping::default();
        for (k, &(specs, search_cost, finish)) in groups.iter().enumerate() {
            g.number.insert(k as u64, k as u32);
            g.groups.push(Group {
                specs,
                search_cost,
                finish_cost: finish * specs as f64,
            });
        }
        g
    }

    #[test]
    fn cuts_fall_between_groups_and_balance_the_cost() {
        // 8 groups of equal cost in 4 shards: two groups each.
        let a = grouping(&[(5, 12.0, 0.01); 8]).assign(4);
        assert_eq!(a.cuts, vec![0, 10, 20, 30, 40]);
        // One expensive group among cheap ones gets a shard of its own.
        let a = grouping(&[(1, 1.0, 0.0), (5, 12.0, 0.0), (1, 1.0, 0.0), (1, 1.0, 0.0)]).assign(2);
        assert_eq!(a.cuts, vec![0, 6, 8]);
    }

    #[test]
    fn fewer_groups_than_shards_split_a_group() {
        // One group of 10 specs in 3 shards: every shard gets some.
        let a = grouping(&[(10, 1.0, 1.0)]).assign(3);
        assert_eq!(a.cuts.len(), 4);
        for w in a.cuts.windows(2) {
            assert!(w[1] > w[0], "{:?}", a.cuts);
        }
        assert_eq!(*a.cuts.last().unwrap(), 10);
        // As many shards as specs: one each.
        let a = grouping(&[(2, 1.0, 0.0), (1, 1.0, 0.0)]).assign(3);
        assert_eq!(a.cuts, vec![0, 1, 2, 3]);
    }
}
