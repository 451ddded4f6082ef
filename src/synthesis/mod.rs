//! Synthesis of the loop K, T1, T2 for a spec.
//!
//! The search, in the (kp, ki) = (K, K/T1) parametrization of DESIGN.md, for which
//! Q(s) = (kp + ki/s)/(T2 s + 1)² is affine at fixed T2:
//!
//! * **Inner problem (fixed T2), convex subproblems.** A sequential linear programming /
//!   convex-concave procedure: every requirement is a frequency-gridded constraint
//!   (margins from the crossings found on the grid, bandwidth and peak from |main| on the
//!   grid, cross error at its frequency or over its band), linearized around the current
//!   iterate in (ln kp, ln ki); each linearization with a trust region and elastic slacks
//!   is an LP in two variables once the slacks are eliminated, solved exactly by vertex
//!   enumeration (`lp2`; Clarabel with `slp.exact_lp: false`). A step is kept only if it lowers the merit (objective plus
//!   weighted violation), as in a trust-region method.
//! * **Basins, then T2 by argmin.** What stays non-convex — the starting points and T2 — is
//!   searched by a coarse log scan of (ln K, ln T1, ln T2) with the merit, on a lattice
//!   fixed by the gyro's default search box (so that moving a bound moves no scan point
//!   inside the box): each of the best few discrete local minima of the scan (basins,
//!   feasible or nearly so) is solved by the SLP at its T2, from the basin and from the far
//!   end of its K run (both ends of a feasible K interval can be local minima), then by
//!   Brent's method (argmin) in T2 around it; a second scan, three times narrower and
//!   centred on the best point found, and a third, nine times narrower, are solved the
//!   same way (`basins`). The basins of a scan, and the candidates' solves below, are
//!   independent: each runs on its own copy of the evaluator, in parallel (`fork`).
//! * **All three coordinates at once** (`slp3`). The best few distinct points go on by a
//!   trust-region SLP in (ln kp, ln ki, ln T2) to their basins' optima: Brent's tolerance
//!   in T2 would otherwise leave each where its route stopped. The gridded phase margin
//!   is read at its crossing refined on the exact |L| (`frequency::at_gain_crossing`), so
//!   that it does not kink where a crossing passes a grid point: a phase-margin objective
//!   goes on this way too.
//! * **Verification.** The best few distinct points and their moved ones are verified by `verify::verify`
//!   (exact crossings, roots of the characteristic polynomial), which shares none of this
//!   module's grids, and the best verified design is kept. Where the verifier finds a
//!   violation the grid missed, the grid is refined, the violated limit tightened by the
//!   miss, and the inner problem solved again.
//! * **At the user's limits** (`polish`). The gridded constraints keep small back-offs
//!   from the limits; a met design is then moved onto the limits that bind as far as the
//!   exact verifier still meets them, and an unmet one is solved again without the
//!   back-offs before it is called infeasible.
//!
//! * **Two parts** (`search`): what reads only the spec's [`search_key`] (the steps above and
//!   the compensator's design) and what reads the rest (the requirement checks, the
//!   tolerance box, the active constraints). A sweep's specs with one key share the first
//!   ([`SharedSearches`]): with a compensator, the cross-error limits of a sweep axis.
//!
//! Every tunable of these steps (grid density, constraint scalings, the merit's weight MU,
//! trust-region factors, iteration limits, scan sizes) is a documented field of
//! [`Settings`]; `synthesize` uses `Settings::default()`.

mod basins;
mod batch;
mod cancel;
pub mod compensator;
mod direct;
mod evaluator;
mod fork;
mod frequency;
mod gain;
mod lead_lag;
mod lp2;
pub mod min_rate;
mod objective;
mod outer;
mod polish;
mod refine;
mod root_figures;
mod sampled;
mod sampled_judge;
mod sampled_slp;
mod search;
pub mod sensitivity;
pub mod settings;
mod shared;
mod slp;
mod slp3;
mod step_fast;
mod sweep_memo;
#[cfg(test)]
mod tests;
mod verdict;
mod warm_roots;

pub use cancel::synthesize_cancellable;
pub use objective::{bounds_hit, objective_value};
pub use sampled::AnalogOptimum;
pub use search::search_key;
pub use sensitivity::{ActiveConstraint, ActiveKind, BoundSide, LoopParam};
pub use settings::Settings;
pub use shared::SharedSearches;
pub use verdict::{why_not_met, WhyNotMet};

use crate::model::Controller;
use crate::spec::Spec;
use crate::verify;
use crate::verify::checks::Check;

/// Deterministic account of the work done (no wall time here: outputs must be byte for
/// byte reproducible; the CLI prints the wall time).
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct SearchRecord {
    /// Convex subproblems solved: the SLP steps' LPs (exactly by `lp2`, or by Clarabel with
    /// `exact_lp` off) and the compensator's SOCPs.
    pub convex_solves: usize,
    /// Clarabel interior-point iterations, summed (none for the exact LPs).
    pub clarabel_iterations: usize,
    /// T2 values the outer search solved the inner problem for.
    pub outer_iterations: usize,
    /// Gridded evaluations of a candidate loop.
    pub evaluations: usize,
    /// Times the verifier found a violation the grid missed and the grid was refined.
    pub grid_refinements: usize,
    /// Frequency points of the final optimizer grid.
    pub grid_points: usize,
}

impl SearchRecord {
    /// Add the counts of `other` (work done beside this record's: `fork`); the grid's size
    /// stays this record's.
    fn add_counts(&mut self, other: &SearchRecord) {
        self.convex_solves += other.convex_solves;
        self.clarabel_iterations += other.clarabel_iterations;
        self.outer_iterations += other.outer_iterations;
        self.evaluations += other.evaluations;
        self.grid_refinements += other.grid_refinements;
    }
}

/// Outcome of a synthesis.
#[derive(Debug, Clone, PartialEq)]
pub struct Synthesis {
    /// The loop found, in the spec's structure; with `discretization: direct`, C(z)
    /// itself ([`Controller::Discrete`]).
    pub controller: Controller,
    /// All requirements met, as the verifier says.
    pub met: bool,
    pub metrics: verify::Metrics,
    pub checks: Vec<Check>,
    /// Objective value of the design (the verifier's figure): percent, degrees or K.
    pub objective_value: f64,
    pub record: SearchRecord,
    /// The decoupling compensator, when the spec asks for one.
    pub compensator: Option<crate::synthesis::compensator::CompensatorDesign>,
    /// Why the spec's compensator could not be designed (then `met` is false).
    pub compensator_failure: Option<crate::synthesis::compensator::CompensatorError>,
    /// Worst cross error over the compensator band (Hz, percent) by the verifier: of the
    /// loop alone, and of the compensated outputs.
    pub band_cross: Option<BandCross>,
    /// Worst case over the tolerance box, when the spec gives tolerances.
    pub robust: Option<crate::verify::robust::BoxWorst>,
    /// What sets the design: the constraints active at the loop (requirements the
    /// optimizer imposes, search bounds) with the objective's sensitivity to each
    /// (`sensitivity`). Empty when the design is infeasible. With a compensator the
    /// objective is the loop's alone (the compensator is designed after it).
    pub active_constraints: Vec<ActiveConstraint>,
    /// With `sampling:`, the analog loop's optimum the sampled search started from (the
    /// design itself is the sampled loop's optimum, judged sampled).
    pub analog_optimum: Option<AnalogOptimum>,
}

impl Synthesis {
    /// The paper's K, T1, T2, when the design is a `pi_double_lag` loop.
    pub fn paper_loop(&self) -> Option<crate::model::LoopParams> {
        self.controller.as_pi_double_lag()
    }
}

/// Worst cross error over a band, loop alone and compensated: (frequency Hz, percent).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BandCross {
    pub band_hz: [f64; 2],
    pub loop_only: (f64, f64),
    pub compensated: (f64, f64),
}

/// Samples per axis of the tolerance box in the final verification (9×9 for A and H).
pub const BOX_SAMPLES_PER_AXIS: usize = 9;

/// Synthesize the loop for a spec and verify it, with the default settings.
pub fn synthesize(spec: &Spec) -> Synthesis {
    synthesize_with(spec, &Settings::default())
}

/// Synthesize the loop for a spec and verify it, with the given optimizer settings.
pub fn synthesize_with(spec: &Spec, settings: &Settings) -> Synthesis {
    on_pool(|| search::LoopSearch::run(spec, settings).finish(spec))
}

/// `f()` on a thread of rayon's pool: there a pair of independent evaluations (the two
/// forward differences of a linearization, `batch`) is split between the threads at the
/// cost of a join, where from outside the pool each split is a round trip to its threads.
/// Results are the same bits on any thread (`batch`).
pub(crate) fn on_pool<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    if rayon::current_thread_index().is_some() {
        f()
    } else {
        rayon::scope(|_| f())
    }
}
