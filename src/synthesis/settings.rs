//! The optimizer's tunables, one named field each. `Settings::default()` is what
//! `synthesize` uses and what every committed result was computed with; tests and benches
//! may pass others through `synthesize_with`.

use super::compensator::CompensatorSettings;
use crate::util::conic::ConicLimits;

/// Every tunable of the synthesis, grouped by the step that uses it.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Settings {
    pub grid: GridSettings,
    pub constraints: ConstraintSettings,
    pub slp: SlpSettings,
    pub basins: BasinSettings,
    pub outer: OuterSettings,
    pub refinement: RefinementSettings,
    /// The optimizer's step overshoot (`step_fast`).
    pub step: StepSettings,
    /// The decoupling compensator's SOCP search (when the spec asks for one).
    pub compensator: CompensatorSettings,
}

/// The optimizer's frequency grids (`Evaluator`): dense enough that the crossings and the
/// -3 dB point found by secant between grid points are close to the verifier's.
#[derive(Debug, Clone, PartialEq)]
pub struct GridSettings {
    /// Log-spaced points per decade of the first grid (40: crossings within a few 0.1 %).
    pub points_per_decade: f64,
    /// The grid starts this factor below the lowest corner (1/T1 max, K min/H, 1 rad/s).
    pub low_factor: f64,
    /// The grid ends this factor above the highest corner (1/T2 min, H/A, K max/H).
    pub high_factor: f64,
    /// Extra points cluster within ± this fraction of each plant's nutation H/A (0.1:
    /// ±10 %, the resonance is narrow).
    pub nutation_halfwidth: f64,
    /// Extra points on each side of the nutation frequency (60 per side).
    pub nutation_points_per_side: i32,
    /// Log intervals of the cross-error band grid (40: 41 frequencies).
    pub cross_band_intervals: usize,
    /// A band starting at 0 Hz starts at this fraction of its upper edge instead (1e-3).
    pub cross_band_floor: f64,
}

/// Constraints as normalized values g >= 0 (`Evaluator::constraints`): a back-off keeps
/// the grid's design off the limit the verifier will judge exactly; the scales bring every
/// g to about one unit per "meaningful miss", so one weight MU fits all in the merit.
#[derive(Debug, Clone, PartialEq)]
pub struct ConstraintSettings {
    /// Weight MU of the summed violation in the merit (100: feasibility first).
    pub violation_weight: f64,
    /// Absolute back-off from the limits of the requirements gridded with it (margins,
    /// peaks, overshoot: `spec::requirement::Gridded`), in each one's unit (0.01). The
    /// other back-off factors and every constraint's scale are in the requirement's row.
    pub back_off: f64,
    /// The phase-margin objective counts phase up to this, degrees (180), in units of
    /// the phase margin's constraint scale.
    pub phase_objective_cap_deg: f64,
}

/// The optimizer's own step overshoot (`step_fast`): partial fractions over the
/// closed-loop poles on a time grid set by the modes still visible.
#[derive(Debug, Clone, PartialEq)]
pub struct StepSettings {
    /// Samples per 2π/|p| of the fastest visible mode (16: enough to bracket every
    /// maximum of the oscillation, which Newton steps then refine).
    pub samples_per_period: f64,
    /// A mode whose envelope |r| e^{Re p t} is below this (relative to the final value) no
    /// longer sets the step, and the scan stops once the summed envelope is below the
    /// overshoot found plus this (1e-6).
    pub mode_tolerance: f64,
    /// Steps between re-evaluations of the visible modes (32).
    pub segment_steps: usize,
    /// At most this many samples (200 000).
    pub max_samples: usize,
    /// The residues are trusted when |y(0)| (relative) is below this (1e-6); else the
    /// fallback.
    pub residue_check: f64,
    /// Fallback horizon, in time constants of the slowest pole (10).
    pub horizon_time_constants: f64,
    /// Fallback uniform steps (4000).
    pub fallback_samples: usize,
}

/// The inner trust-region SLP at fixed T2 (`slp::solve_inner`).
#[derive(Debug, Clone, PartialEq)]
pub struct SlpSettings {
    /// At most this many LP steps per inner solve (60).
    pub max_steps: usize,
    /// First trust radius in (ln kp, ln ki) (0.5: a factor 1.65 on K or 1/T1).
    pub initial_trust_radius: f64,
    /// Largest trust radius (1: a factor e).
    pub max_trust_radius: f64,
    /// Stop once the trust radius falls below this (1e-4: steps below a factor 1.0001 on K
    /// or 1/T1 no longer pay their LP).
    pub min_trust_radius: f64,
    /// Forward-difference step in u for the gradients (1e-5).
    pub difference_step: f64,
    /// Accept a step whose actual merit decrease exceeds this fraction of the predicted
    /// one (0.1).
    pub accept_ratio: f64,
    /// Grow the trust radius when the actual decrease exceeds this fraction (0.75).
    pub expand_ratio: f64,
    /// Factor the trust radius grows by (2).
    pub expand_factor: f64,
    /// Factor the trust radius shrinks by after a rejected step (0.25).
    pub shrink_factor: f64,
    /// Stop when the LP predicts no more than this merit decrease (1e-9).
    pub min_predicted_decrease: f64,
    /// Rounding slack of the (ln K, ln T1) box test (1e-12).
    pub box_slack: f64,
    /// Clarabel's limits for one LP (100 iterations; Clarabel's default tolerances).
    pub lp_limits: ConicLimits,
    /// Solve each step's LP exactly by vertex enumeration (`lp2`, two variables, slacks
    /// eliminated) instead of by Clarabel: the same optimum, about a thousand times cheaper.
    pub exact_lp: bool,
}

/// The starting points (`basins::search`): a coarse log scan of (ln K, ln T1, ln T2) by
/// the optimizer's merit, whose discrete local minima are the basins a local solve starts
/// from. The merit is not convex even at fixed T2 (along K the cross error can rise and
/// fall, so both ends of the feasible K interval are local minima): one start is not enough.
#[derive(Debug, Clone, PartialEq)]
pub struct BasinSettings {
    /// Points of the scan along ln K, ln T1 and ln T2, bounds included (9, 8, 7: with 6
    /// along T1, a factor 3.6 apart on MG-4's box, an optimum between two T1 points that
    /// both fail a settling limit, or a looser limit's basin, was missed).
    pub scan_points: [usize; 3],
    /// At most this many basins get a local solve, best merit first (3).
    pub max_basins: usize,
    /// Only basins whose scan merit is within this of the best one's are solved (3: the
    /// merit's violation weight makes that a summed violation of 0.03, or a factor e³ on a
    /// logarithmic objective).
    pub merit_window: f64,
    /// A scan point is "nearly feasible" when its summed violation is at most this (0.05);
    /// the far end of a basin's nearly feasible run along K is a second start at its T2.
    pub near_feasible_violation: f64,
    /// The scan's frequency grid is the first grid's density times this (0.5: 20 points a
    /// decade, half the nutation cluster): it only ranks the basins, the local solves use
    /// the full grid.
    pub scan_grid_factor: f64,
    /// A second scan, this many times narrower on each log axis, is centred on the best
    /// point the first scan's basins led to, and its basins are solved too (3; 1: none);
    /// `zoom_levels` such scans, each narrower again.
    /// The first scan's points move with the search bounds, so one scan alone ties the
    /// basin it finds to bounds that do not bind; the zoomed scan is placed by the optimum.
    pub zoom_factor: f64,
    /// Zoomed scans, each `zoom_factor` times narrower than the one before and centred on
    /// the best point so far (2: a third and a ninth of the box's log widths; the second
    /// finds the thin feasible pockets between the first one's points).
    pub zoom_levels: usize,
    /// The exact verifier judges this many of the best distinct solved points, and the
    /// best verified design is kept (3): the gridded merit alone can rank two basins
    /// within its back-offs the wrong way round.
    pub verified_candidates: usize,
}

/// The T2 refinement of each basin (`outer::refine_t2`).
#[derive(Debug, Clone, PartialEq)]
pub struct OuterSettings {
    /// Brent's relative tolerance eps (tol = eps·|x| + t, in ln T2) (1e-3).
    pub brent_eps: f64,
    /// Brent's absolute tolerance t, in ln T2 (1e-4).
    pub brent_t: f64,
    /// Brent's iteration limit (12).
    pub brent_max_iters: u64,
    /// When Brent's best T2 lies on an edge of its bracket that is not a search bound,
    /// the bracket moves one width past that edge, at most this many times (2).
    pub bracket_extensions: usize,
}

/// Exact re-verification and grid refinement (`refine::verify_and_refine`).
#[derive(Debug, Clone, PartialEq)]
pub struct RefinementSettings {
    /// At most this many refinements (4).
    pub max_refinements: usize,
    /// The grid density grows by this factor per refinement (2).
    pub density_factor: f64,
    /// A violated limit tightens by this many times the verifier's miss (2).
    pub miss_factor: f64,
    /// ... plus this floor (1e-4), so that every refinement tightens.
    pub tighten_floor: f64,
    /// The grid "believed" a point feasible when every g >= -this (1e-9).
    pub believed_tolerance: f64,
    /// Bisections of the polish's step back onto the user's limits (`polish`) (10).
    pub polish_bisections: usize,
    /// First trust radius of the final SLP in (ln kp, ln ki, ln T2) (`slp3`) (0.1: a
    /// factor 1.1 on each; the point is already in its basin).
    pub full_trust_radius: f64,
}

impl Default for GridSettings {
    fn default() -> Self {
        Self {
            points_per_decade: 40.0,
            low_factor: 0.2,
            high_factor: 20.0,
            nutation_halfwidth: 0.1,
            nutation_points_per_side: 60,
            cross_band_intervals: 40,
            cross_band_floor: 1e-3,
        }
    }
}

impl Default for ConstraintSettings {
    fn default() -> Self {
        Self {
            violation_weight: 100.0,
            back_off: 0.01,
            phase_objective_cap_deg: 180.0,
        }
    }
}

impl Default for StepSettings {
    fn default() -> Self {
        Self {
            samples_per_period: 16.0,
            mode_tolerance: 1e-6,
            segment_steps: 32,
            max_samples: 200_000,
            residue_check: 1e-6,
            horizon_time_constants: 10.0,
            fallback_samples: 4000,
        }
    }
}

impl Default for SlpSettings {
    fn default() -> Self {
        Self {
            max_steps: 60,
            initial_trust_radius: 0.5,
            max_trust_radius: 1.0,
            min_trust_radius: 1e-4,
            difference_step: 1e-5,
            accept_ratio: 0.1,
            expand_ratio: 0.75,
            expand_factor: 2.0,
            shrink_factor: 0.25,
            min_predicted_decrease: 1e-9,
            box_slack: 1e-12,
            lp_limits: ConicLimits::with_max_iter(100),
            exact_lp: true,
        }
    }
}

impl Default for BasinSettings {
    fn default() -> Self {
        Self {
            scan_points: [9, 8, 7],
            max_basins: 3,
            merit_window: 3.0,
            near_feasible_violation: 0.05,
            scan_grid_factor: 0.5,
            zoom_factor: 3.0,
            zoom_levels: 2,
            verified_candidates: 3,
        }
    }
}

impl Default for OuterSettings {
    fn default() -> Self {
        Self {
            brent_eps: 1e-3,
            brent_t: 1e-4,
            brent_max_iters: 12,
            bracket_extensions: 2,
        }
    }
}

impl Default for RefinementSettings {
    fn default() -> Self {
        Self {
            max_refinements: 4,
            density_factor: 2.0,
            miss_factor: 2.0,
            tighten_floor: 1e-4,
            believed_tolerance: 1e-9,
            polish_bisections: 10,
            full_trust_radius: 0.1,
        }
    }
}
