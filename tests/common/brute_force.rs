//! A dense reference optimum of the paper's loop over (K, T1, T2) inside a spec's search
//! box, every candidate judged by the verifier (exact crossings, polynomial roots) and its
//! requirement checks: the optimizer's gridded shortcuts play no part.
//!
//! A log grid of the box, then a pattern search (all 26 neighbour directions, step halved
//! down to a fraction of a grid cell) from each of its best few distinct grid points: the
//! optimum of such specs lies on the boundary of the feasible set, which a grid alone only
//! approaches to within a cell. Where no grid point is feasible, the same pattern search
//! first descends the summed normalized shortfall of the requirements from the least
//! missing grid points, so that a feasible set thinner than a cell is still found.

use dtg_synth::model::{LoopParams, RateSensor};
use dtg_synth::spec::requirement::Gridded;
use dtg_synth::spec::{cross_report_freqs, Objective, Spec};
use dtg_synth::{synthesis, verify, verify::checks};

/// How dense the reference is.
#[derive(Debug, Clone, Copy)]
pub struct Dense {
    /// Points per axis (ln K, ln T1, ln T2) of the grid of the box.
    pub grid: [usize; 3],
    /// Distinct grid points the pattern search starts from.
    pub starts: usize,
    /// Halvings of the pattern-search step (from one grid cell down to 2^-halvings of it).
    pub halvings: u32,
}

/// The density of tests/synthesis_optimality.rs.
pub const DENSE: Dense = Dense {
    grid: [24, 12, 10],
    starts: 3,
    halvings: 6,
};

/// The loop at (ln K, ln T1, ln T2), verified: the sensor, its metrics, its checks.
fn verified(s: &Spec, x: [f64; 3]) -> (RateSensor, verify::Metrics, Vec<checks::Check>) {
    let lp = LoopParams {
        k: x[0].exp(),
        t1: x[1].exp(),
        t2: x[2].exp(),
    };
    let rs = RateSensor::new(s.gyro.clone(), lp);
    let m = verify::verify(&rs, None, &cross_report_freqs(&s.requirements));
    let c = checks::check(&s.requirements, &rs, None, &m);
    (rs, m, c)
}

/// The spec's objective as a value to minimize (the phase margin negated).
pub fn signed(s: &Spec, v: f64) -> f64 {
    match s.objective {
        Objective::MaxPhaseMargin => -v,
        _ => v,
    }
}

/// The verifier's judgement of (ln K, ln T1, ln T2): the objective as a value to minimize
/// when every requirement is met, else the shortfall: the sum over failed checks of the
/// miss in units of the requirement's scale (of ln of the ratio for ratio limits).
pub fn judge(s: &Spec, x: [f64; 3]) -> Result<f64, f64> {
    /// The miss of a failed check without a figure (no bandwidth found, say), and the most
    /// one check counts.
    const NO_FIGURE: f64 = 10.0;
    let (rs, m, c) = verified(s, x);
    if checks::all_met(&c) {
        return Ok(signed(s, synthesis::objective_value(s, &m, &rs)));
    }
    let miss = |c: &checks::Check| {
        let row = c.requirement.row();
        let miss = match (c.value, row.gridded) {
            (Some(v), Gridded::LowerRatio { .. } | Gridded::UpperRatio { .. })
                if v > 0.0 && c.limit > 0.0 =>
            {
                (v / c.limit).ln().abs()
            }
            (Some(v), _) => (v - c.limit).abs(),
            (None, _) => return NO_FIGURE,
        };
        if miss.is_nan() {
            NO_FIGURE
        } else {
            (miss / row.scale).clamp(1e-12, NO_FIGURE)
        }
    };
    Err(c.iter().filter(|c| !c.met).map(miss).sum())
}

/// Verifier's objective at (ln K, ln T1, ln T2), as a value to minimize; None when a
/// requirement fails.
pub fn judged(s: &Spec, x: [f64; 3]) -> Option<f64> {
    judge(s, x).ok()
}

/// `judged` of a loop given by its parameters.
pub fn judged_loop(s: &Spec, lp: LoopParams) -> Option<f64> {
    judged(s, [lp.k.ln(), lp.t1.ln(), lp.t2.ln()])
}

/// The shortfall of `judge` (0 when every requirement is met).
pub fn shortfall(s: &Spec, x: [f64; 3]) -> f64 {
    judge(s, x).err().unwrap_or(0.0)
}

/// ln bounds of the box, per axis.
pub fn ln_box(s: &Spec) -> [[f64; 2]; 3] {
    let b = &s.search;
    [b.k, b.t1, b.t2].map(|a| [a[0].ln(), a[1].ln()])
}

/// Best verifier-feasible objective (to minimize) and its point (ln K, ln T1, ln T2); None
/// when neither the grid nor the shortfall descent finds a feasible point.
pub fn brute_force(s: &Spec, d: &Dense) -> Option<(f64, [f64; 3])> {
    let bx = ln_box(s);
    let step: [f64; 3] =
        std::array::from_fn(|a| (bx[a][1] - bx[a][0]) / (d.grid[a] - 1).max(1) as f64);
    let n: [usize; 3] = std::array::from_fn(|a| if step[a] > 0.0 { d.grid[a] } else { 1 });
    let at = |c: [usize; 3]| std::array::from_fn(|a| bx[a][0] + step[a] * c[a] as f64);
    let mut pts: Vec<(f64, [usize; 3])> = Vec::new();
    let mut misses: Vec<(f64, [usize; 3])> = Vec::new();
    for i in 0..n[0] {
        for j in 0..n[1] {
            for k in 0..n[2] {
                let c = [i, j, k];
                match judge(s, at(c)) {
                    Ok(v) => pts.push((v, c)),
                    Err(miss) => misses.push((miss, c)),
                }
            }
        }
    }
    if pts.is_empty() {
        let start = distinct_best(misses, d.starts)
            .into_iter()
            .map(|(v, c)| {
                let f = |x| Some(shortfall(s, x));
                pattern_search(&f, &bx, step, (v, at(c)), d, 0.0)
            })
            .find(|p| p.0 <= 0.0)?;
        let v = judged(s, start.1).expect("a point of no shortfall meets the spec");
        let f = |x| judged(s, x);
        return Some(pattern_search(
            &f,
            &bx,
            step,
            (v, start.1),
            d,
            f64::NEG_INFINITY,
        ));
    }
    let f = |x| judged(s, x);
    distinct_best(pts, d.starts)
        .into_iter()
        .map(|(v, c)| pattern_search(&f, &bx, step, (v, at(c)), d, f64::NEG_INFINITY))
        .min_by(|a, b| a.0.total_cmp(&b.0))
}

/// The best [`brute_force`] over several densities: grids that are not nested see basins
/// narrower than a cell that one of them misses.
pub fn best_of(s: &Spec, ds: &[Dense]) -> Option<(f64, [f64; 3])> {
    ds.iter()
        .filter_map(|d| brute_force(s, d))
        .min_by(|a, b| a.0.total_cmp(&b.0))
}

/// The `n` lowest grid points, no two in neighbouring cells.
fn distinct_best(mut pts: Vec<(f64, [usize; 3])>, n: usize) -> Vec<(f64, [usize; 3])> {
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut starts: Vec<(f64, [usize; 3])> = Vec::new();
    for p in &pts {
        let near = |q: &(f64, [usize; 3])| (0..3).all(|a| p.1[a].abs_diff(q.1[a]) <= 1);
        if !starts.iter().any(near) {
            starts.push(*p);
        }
        if starts.len() == n {
            break;
        }
    }
    starts
}

/// Pattern search of `f` (None: not allowed) from an allowed point over all 26 neighbour
/// directions, step halved when no neighbour improves; stops at a value of `stop_at` or
/// less (0 for a shortfall).
pub fn pattern_search(
    f: &dyn Fn([f64; 3]) -> Option<f64>,
    bx: &[[f64; 2]; 3],
    cell: [f64; 3],
    mut best: (f64, [f64; 3]),
    d: &Dense,
    stop_at: f64,
) -> (f64, [f64; 3]) {
    let dirs: Vec<[f64; 3]> = (0..27)
        .map(|d| [d / 9, (d / 3) % 3, d % 3].map(|x| x as f64 - 1.0))
        .filter(|d| d.iter().any(|&x| x != 0.0))
        .collect();
    let mut h = 1.0;
    for _ in 0..=d.halvings {
        loop {
            let mut moved = false;
            for dir in &dirs {
                let x: [f64; 3] = std::array::from_fn(|a| {
                    (best.1[a] + h * cell[a] * dir[a]).clamp(bx[a][0], bx[a][1])
                });
                if let Some(v) = f(x) {
                    if v < best.0 - 1e-12 * best.0.abs() {
                        best = (v, x);
                        moved = true;
                    }
                }
                if best.0 <= stop_at {
                    return best;
                }
            }
            if !moved {
                break;
            }
        }
        h *= 0.5;
    }
    best
}
