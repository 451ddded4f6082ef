//! What sets the design: the constraints active at the returned loop —
//! requirements and search bounds — and what relaxing each one is worth to the objective.
//!
//! At the loop x = (ln K, ln T1, ln T2) the optimizer's evaluator (its grid, worst case over
//! the design plant set) gives the objective φ and every requirement's figure in the
//! requirement's own unit; one-sided differences in x linearize them (where a worst-case
//! figure kinks — two crossovers, plants or frequencies tied — into its two linear pieces,
//! see `pieces`). Active: a requirement whose normalized constraint g (the optimizer's own,
//! back-off included) is within [`ACTIVE_G`] of binding, a search bound within 0.1 % (as [`super::bounds_hit`]). The LP
//!
//!   min t  s.t.  σ∇φ_k·d <= t for each piece k of the objective,
//!                each piece of each active constraint, linearized, relaxed by δ_i,
//!                |d_j| <= TRUST
//!
//! (σ = +1 for a minimized objective, -1 for the maximized phase margin; δ_i in the
//! requirement's unit, in ln of the bound for a bound) is solved by Clarabel at δ = 0: its
//! duals z_i = -∂(LP value)/∂δ_i (summed over a constraint's pieces) are the Lagrange
//! multipliers, so relaxing constraint i by δ_i changes φ by -σ z_i δ_i to first order. The trust region keeps the LP bounded when
//! fewer than three constraints are active and the optimum is stationary in the remaining
//! direction only to the outer search's tolerance.

use super::evaluator::{Evaluator, Fast};
use crate::spec::{Objective, Requirement, Spec};
use crate::util::conic::{self, Cone, ConicLimits, Triplets};
use crate::verify::checks::{Check, Kind};

/// A requirement is active when the optimizer's normalized constraint g is at most this
/// (g is about one unit per "meaningful miss": 0.02 is 0.2 deg of phase margin, 0.06 dB of
/// gain margin, 0.2 % of bandwidth or cross error, 0.02 dB of peak).
pub const ACTIVE_G: f64 = 0.02;

/// A search bound is active within this distance in ln (0.1 %, as `bounds_hit`).
pub const ACTIVE_BOUND_LN: f64 = 1e-3;

/// Central-difference step in x = (ln K, ln T1, ln T2).
const DIFF_STEP: f64 = 1e-4;

/// Trust region of the sensitivity LP in each ln variable (10 %).
const TRUST: f64 = 0.1;

/// The relaxation the summary and the report quote: 10 % of the limit.
pub const RELAXATION: f64 = 0.1;

/// A loop parameter of the search.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LoopParam {
    K,
    T1,
    T2,
}

impl LoopParam {
    pub const ALL: [LoopParam; 3] = [LoopParam::K, LoopParam::T1, LoopParam::T2];

    pub fn name(self) -> &'static str {
        match self {
            LoopParam::K => "K",
            LoopParam::T1 => "T1",
            LoopParam::T2 => "T2",
        }
    }

    pub fn unit(self) -> &'static str {
        match self {
            LoopParam::K => "N·m/rad",
            LoopParam::T1 | LoopParam::T2 => "s",
        }
    }

    /// Its value in (K, T1, T2).
    fn of(self, x: &[f64; 3]) -> f64 {
        x[self.index()]
    }

    fn bounds(self, spec: &Spec) -> [f64; 2] {
        spec.search
            .range(self.name())
            .expect("a searched parameter")
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// Which side of a search range.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BoundSide {
    Lower,
    Upper,
}

/// What is active: a stated requirement, or a search bound.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ActiveKind {
    Requirement(Requirement),
    Bound { param: LoopParam, side: BoundSide },
}

/// One active constraint of the returned design and its sensitivity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActiveConstraint {
    pub constraint: ActiveKind,
    /// The limit: the requirement's, in its unit; the bound, in the parameter's unit.
    pub limit: f64,
    /// The design's value: the verifier's figure (nominal plant) or the loop parameter.
    pub value: f64,
    /// d(objective)/d(limit): objective unit per requirement unit; for a bound, per unit
    /// relative change of the bound (d/d ln bound).
    pub sensitivity: f64,
    /// The limit relaxed by [`RELAXATION`] (10 %): a minimum or a lower bound lowered, a
    /// maximum or an upper bound raised, by 10 % of |limit|.
    pub relaxed_limit: f64,
    /// First-order change of the objective for that relaxation (objective unit).
    pub objective_change: f64,
}

/// σ: +1 for a minimized objective, -1 for a maximized one.
pub fn objective_sign(o: Objective) -> f64 {
    match o {
        Objective::MaxPhaseMargin => -1.0,
        Objective::MinCrossError | Objective::MinGain => 1.0,
    }
}

/// The objective in its unit (percent, degrees, N·m/rad), from the evaluator's figures.
fn objective_of(o: Objective, k: f64, f: &Fast) -> f64 {
    match o {
        Objective::MinCrossError => f.cross_pct,
        Objective::MaxPhaseMargin => f.pm_deg,
        Objective::MinGain => k,
    }
}

/// The evaluator's figure of a requirement, in the requirement's unit (None: the optimizer
/// does not compute it).
fn figure(r: Requirement, f: &Fast) -> Option<f64> {
    match r {
        Requirement::GainMarginDb => Some(f.gm_db),
        Requirement::PhaseMarginDeg => Some(f.pm_deg),
        Requirement::BandwidthHz => Some(f.bw_hz),
        Requirement::PeakDb => Some(f.peak_db),
        Requirement::CrossErrorPct => Some(f.cross_pct),
        Requirement::OvershootPct => Some(f.overshoot_pct),
        Requirement::SimultaneousGainMarginDb => Some(f.sim_gm_db),
        Requirement::SimultaneousPhaseMarginDeg => Some(f.sim_pm_deg),
        Requirement::DiskMarginDb => Some(f.disk_gm_db),
        Requirement::DiskMarginDeg => Some(f.disk_pm_deg),
        Requirement::SensitivityPeakDb => Some(f.sensitivity_peak_db),
        Requirement::ComplementaryPeakDb => Some(f.complementary_peak_db),
        Requirement::MinDamping => Some(f.min_damping),
        Requirement::MinDecayRatePerS => Some(f.decay_per_s),
        Requirement::SettlingTimeS => Some(f.settling_s),
        Requirement::Stable | Requirement::RateNoiseDpsRms | Requirement::RateRangeDps => None,
    }
}

/// The row functions at x = (ln K, ln T1, ln T2): σφ, then s_i·figure_i of each active
/// requirement (s = -1 for a minimum, +1 for a maximum), so that every constraint reads
/// h_i <= h_i(x0) + δ_i. None when the loop is unstable there.
fn rows_at(ev: &mut Evaluator, o: Objective, req: &[Requirement], x: [f64; 3]) -> Option<Vec<f64>> {
    let (k, t1, t2) = (x[0].exp(), x[1].exp(), x[2].exp());
    let f = ev.eval(k, k / t1, t2);
    if !f.stable {
        return None;
    }
    let mut v = vec![objective_sign(o) * objective_of(o, k, &f)];
    for &r in req {
        let s = if r.kind() == Kind::Min { -1.0 } else { 1.0 };
        v.push(s * figure(r, &f)?);
    }
    v.iter().all(|x| x.is_finite()).then_some(v)
}

/// A pair of coordinates (i, j), i < j: the direction e_i + e_j.
type DiagKey = (usize, usize);

/// One-sided differences of one row function h: forward and backward, per coordinate.
struct Sided {
    fwd: [f64; 3],
    bwd: [f64; 3],
}

/// A kink in coordinate j: the one-sided differences disagree by more than this fraction of
/// the largest gradient component (curvature over DIFF_STEP is far below it).
const KINK_REL: f64 = 1e-3;

/// The coordinates where the row function kinks (convex kink: forward slope above the
/// backward one by more than KINK_REL of its largest component).
fn kinked(sd: &Sided) -> Vec<usize> {
    let scale = (0..3).fold(0.0f64, |m, j| m.max(sd.fwd[j].abs()).max(sd.bwd[j].abs()));
    (0..3)
        .filter(|&j| sd.fwd[j] - sd.bwd[j] > KINK_REL * scale + 1e-12)
        .collect()
}

/// The linear pieces of a row function at x0. The optimizer's figures are worst cases
/// (min over crossovers or plants for a margin or the bandwidth, max over the grid, band or
/// plants for a peak or the cross error), so every h is convex where it kinks: h = max of
/// smooth branches, forward difference the largest branch's slope, backward the smallest.
/// Two branches are separated where the one-sided differences disagree; which kinked
/// components go together is settled by the forward differences along e_i + e_j (`diag`).
fn pieces(sd: &Sided, diag: &dyn Fn(usize, usize) -> f64) -> Vec<[f64; 3]> {
    let kinked = kinked(sd);
    let central: [f64; 3] = std::array::from_fn(|j| 0.5 * (sd.fwd[j] + sd.bwd[j]));
    if kinked.is_empty() {
        return vec![central];
    }
    // Branch 1 takes the forward slope on the kinked coordinates in `mask` (the first
    // always), the backward one on the others; branch 2 the opposite.
    let m = kinked.len();
    let branches = |mask: usize| -> [[f64; 3]; 2] {
        let (mut a, mut b) = (central, central);
        for (n, &j) in kinked.iter().enumerate() {
            let first = n == 0 || mask & (1 << (n - 1)) != 0;
            a[j] = if first { sd.fwd[j] } else { sd.bwd[j] };
            b[j] = if first { sd.bwd[j] } else { sd.fwd[j] };
        }
        [a, b]
    };
    let mismatch = |mask: usize| -> f64 {
        let [a, b] = branches(mask);
        let mut e = 0.0;
        for x in 0..m {
            for y in x + 1..m {
                let (i, j) = (kinked[x], kinked[y]);
                let want = diag(i, j);
                e += (want - (a[i] + a[j]).max(b[i] + b[j])).powi(2);
            }
        }
        e
    };
    let best = (0..1usize << (m - 1))
        .min_by(|&p, &q| mismatch(p).total_cmp(&mismatch(q)))
        .unwrap_or(0);
    branches(best).to_vec()
}

/// One row of the LP, a·d (- t for the objective) <= δ, δ = 0 at the design.
struct Row {
    /// None: a piece of the objective.
    kind: Option<ActiveKind>,
    a: [f64; 3],
}

/// The LP rows of the objective's and the active requirements' pieces at x0 (`h0` the
/// row functions there), by one-sided differences; None when a neighbour is unstable.
fn linear_rows(
    ev: &mut Evaluator,
    o: Objective,
    req: &[Requirement],
    x0: [f64; 3],
    h0: &[f64],
) -> Option<Vec<Row>> {
    let at = |ev: &mut Evaluator, d: [f64; 3]| {
        rows_at(ev, o, req, std::array::from_fn(|j| x0[j] + d[j]))
    };
    let n = h0.len();
    let mut sided: Vec<Sided> = (0..n)
        .map(|_| Sided {
            fwd: [0.0; 3],
            bwd: [0.0; 3],
        })
        .collect();
    for j in 0..3 {
        let mut d = [0.0; 3];
        d[j] = DIFF_STEP;
        let hp = at(ev, d)?;
        d[j] = -DIFF_STEP;
        let hm = at(ev, d)?;
        for i in 0..n {
            sided[i].fwd[j] = (hp[i] - h0[i]) / DIFF_STEP;
            sided[i].bwd[j] = (h0[i] - hm[i]) / DIFF_STEP;
        }
    }
    // Forward differences along e_i + e_j, evaluated only where a kink asks for them.
    let mut diag_cache: Vec<(DiagKey, Option<Vec<f64>>)> = Vec::new();
    let mut rows: Vec<Row> = Vec::new();
    for (i, sd) in sided.iter().enumerate() {
        // Fill the cache for the pairs this row may need, then split it.
        let kinked = kinked(sd);
        for x in 0..kinked.len() {
            for y in x + 1..kinked.len() {
                let key = (kinked[x], kinked[y]);
                if !diag_cache.iter().any(|(k, _)| *k == key) {
                    let mut d = [0.0; 3];
                    d[key.0] = DIFF_STEP;
                    d[key.1] = DIFF_STEP;
                    let v = at(ev, d);
                    diag_cache.push((key, v));
                }
            }
        }
        let diag = |a: usize, b: usize| -> f64 {
            match diag_cache
                .iter()
                .find(|(key, _)| *key == (a, b))
                .and_then(|(_, v)| v.as_ref())
            {
                Some(v) => (v[i] - h0[i]) / DIFF_STEP,
                None => f64::NAN,
            }
        };
        let kind = (i > 0).then(|| ActiveKind::Requirement(req[i - 1]));
        for a in pieces(sd, &diag) {
            rows.push(Row { kind, a });
        }
    }
    Some(rows)
}

/// The active constraints of the loop `lp` of `spec` with the objective's derivative dφ/dδ
/// with respect to each, from the optimizer's evaluator `ev` (the one the final inner solve
/// used): what [`describe_all`] turns into the report's rows with the spec's limits and
/// the verifier's checks. Empty when the loop or a neighbour is unstable or the LP fails.
pub(super) fn multipliers_at(
    spec: &Spec,
    ev: &mut Evaluator,
    lp: [f64; 3],
) -> Vec<(ActiveKind, f64)> {
    let o = spec.objective;
    let x0 = lp.map(f64::ln);
    let [k0, t10, t20] = lp;
    let f0 = ev.eval(k0, k0 / t10, t20);
    if !f0.stable {
        return Vec::new();
    }
    let req: Vec<Requirement> = ev
        .constraints(&f0)
        .into_iter()
        .filter(|&(r, g)| g <= ACTIVE_G && figure(r, &f0).is_some())
        .map(|(r, _)| r)
        .collect();
    let Some(h0) = rows_at(ev, o, &req, x0) else {
        return Vec::new();
    };
    let Some(mut rows) = linear_rows(ev, o, &req, x0, &h0) else {
        return Vec::new();
    };
    for p in LoopParam::ALL {
        let [lo, hi] = p.bounds(spec);
        let x = x0[p.index()];
        for (side, b, s) in [(BoundSide::Lower, lo, -1.0), (BoundSide::Upper, hi, 1.0)] {
            if (x - b.ln()).abs() < ACTIVE_BOUND_LN {
                let mut a = [0.0; 3];
                a[p.index()] = s;
                rows.push(Row {
                    kind: Some(ActiveKind::Bound { param: p, side }),
                    a,
                });
            }
        }
    }
    let Some(z) = multipliers(&rows) else {
        return Vec::new();
    };
    let sigma = objective_sign(o);
    // Each constraint once, in order; its multiplier the sum over its pieces' rows.
    let mut out: Vec<(ActiveKind, f64)> = Vec::new();
    for (row, zi) in rows.iter().zip(z) {
        let Some(kind) = row.kind else { continue };
        match out.iter_mut().find(|(k, _)| *k == kind) {
            Some(e) => e.1 += zi,
            None => out.push((kind, zi)),
        }
    }
    // dφ/dδ_i = -σ z_i.
    out.into_iter()
        .map(|(kind, zi)| (kind, -sigma * zi))
        .collect()
}

/// The report's rows of [`multipliers_at`]'s constraints: limits from `spec`, values from
/// the verifier's `checks`.
pub(super) fn describe_all(
    spec: &Spec,
    lp: &[f64; 3],
    checks: &[Check],
    dphi: &[(ActiveKind, f64)],
) -> Vec<ActiveConstraint> {
    dphi.iter()
        .map(|&(kind, d)| describe(spec, lp, checks, kind, d))
        .collect()
}

/// The duals of the constraint rows of the LP in (d, t): min t s.t. a·d - t <= 0 for each
/// piece of the objective, a·d <= 0 for each constraint row, |d_j| <= TRUST.
fn multipliers(rows: &[Row]) -> Option<Vec<f64>> {
    let mut t = Triplets {
        nrows: rows.len() + 6,
        ncols: 4,
        ..Triplets::default()
    };
    let mut b = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        for (j, &v) in row.a.iter().enumerate() {
            t.rows.push(i);
            t.cols.push(j);
            t.vals.push(v);
        }
        if row.kind.is_none() {
            t.rows.push(i);
            t.cols.push(3);
            t.vals.push(-1.0);
        }
        b.push(0.0);
    }
    for j in 0..3 {
        for (k, s) in [1.0, -1.0].into_iter().enumerate() {
            t.rows.push(rows.len() + 2 * j + k);
            t.cols.push(j);
            t.vals.push(s);
            b.push(TRUST);
        }
    }
    let q = [0.0, 0.0, 0.0, 1.0];
    let cones = [Cone::Nonnegative(t.nrows)];
    let limits = ConicLimits::with_max_iter(200);
    let sol = conic::solve(&Triplets::zeros(4, 4), &q, &t, &b, &cones, &limits)?;
    sol.status
        .is_solved()
        .then(|| sol.z[..rows.len()].iter().map(|z| z.max(0.0)).collect())
}

/// The record of one active constraint from dφ/dδ (δ its relaxation: in its unit for a
/// requirement, in ln of the bound for a bound).
fn describe(
    spec: &Spec,
    lp: &[f64; 3],
    checks: &[Check],
    kind: ActiveKind,
    dphi_ddelta: f64,
) -> ActiveConstraint {
    match kind {
        ActiveKind::Requirement(r) => {
            let limit = spec.requirements.limit(r).unwrap_or(f64::NAN);
            let value = checks
                .iter()
                .find(|c| c.requirement == r)
                .and_then(|c| c.value)
                .unwrap_or(f64::NAN);
            let step = RELAXATION * limit.abs();
            let (sensitivity, relaxed_limit) = match r.kind() {
                Kind::Min => (-dphi_ddelta, limit - step),
                Kind::Max => (dphi_ddelta, limit + step),
            };
            ActiveConstraint {
                constraint: kind,
                limit,
                value,
                sensitivity,
                relaxed_limit,
                objective_change: dphi_ddelta * step,
            }
        }
        ActiveKind::Bound { param, side } => {
            let [lo, hi] = param.bounds(spec);
            let (limit, relaxed_limit, sensitivity) = match side {
                BoundSide::Lower => (lo, lo * (1.0 - RELAXATION), -dphi_ddelta),
                BoundSide::Upper => (hi, hi * (1.0 + RELAXATION), dphi_ddelta),
            };
            let delta_ln = (relaxed_limit / limit).ln().abs();
            ActiveConstraint {
                constraint: kind,
                limit,
                value: param.of(lp),
                sensitivity,
                relaxed_limit,
                objective_change: dphi_ddelta * delta_ln,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// h = max(a·x, b·x) at x = 0: the one-sided differences and the diagonal ones of
    /// that function, worked out by hand, give back the two branches a and b.
    #[test]
    fn pieces_recover_two_branches() {
        for (a, b) in [
            ([1.0, 2.0, 3.0], [-1.0, 0.5, 4.0]),
            ([1.0, -2.0, 3.0], [2.0, 0.5, 4.0]),
            ([0.3, 2.0, -7.0], [0.3, 1.0, 4.0]),
        ] {
            let sd = Sided {
                fwd: std::array::from_fn(|j| f64::max(a[j], b[j])),
                bwd: std::array::from_fn(|j| f64::min(a[j], b[j])),
            };
            let diag = |i: usize, j: usize| f64::max(a[i] + a[j], b[i] + b[j]);
            let mut got = pieces(&sd, &diag);
            got.sort_by(|p, q| p[0].total_cmp(&q[0]).then(p[1].total_cmp(&q[1])));
            let mut want = vec![a, b];
            want.sort_by(|p, q| p[0].total_cmp(&q[0]).then(p[1].total_cmp(&q[1])));
            assert_eq!(got, want);
        }
        // A smooth function: one piece, the central difference.
        let sd = Sided {
            fwd: [1.0, 2.0, 3.0],
            bwd: [1.0, 2.0, 3.0],
        };
        assert_eq!(pieces(&sd, &|_, _| f64::NAN), vec![[1.0, 2.0, 3.0]]);
    }

    /// The epigraph LP by hand: φ = max(d0 + d1, d0 - d1) (a kink in d1), the constraint
    /// -d0 <= δ (d0 >= -δ). The optimum is d = (-δ, 0) with value -δ: the multiplier of the
    /// constraint is 1, the two objective pieces share 1/2 each.
    #[test]
    fn epigraph_multipliers_by_hand() {
        let rows = [
            Row {
                kind: None,
                a: [1.0, 1.0, 0.0],
            },
            Row {
                kind: None,
                a: [1.0, -1.0, 0.0],
            },
            Row {
                kind: Some(ActiveKind::Requirement(Requirement::PhaseMarginDeg)),
                a: [-1.0, 0.0, 0.0],
            },
        ];
        let z = multipliers(&rows).expect("solved");
        for (got, want) in z.iter().zip([0.5, 0.5, 1.0]) {
            assert!((got - want).abs() < 1e-6, "{z:?}");
        }
    }
}
