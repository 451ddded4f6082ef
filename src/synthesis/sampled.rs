//! Synthesis on the sampled loop: the structure's parameters searched with the exact
//! sampled verifier (`verify::sampled`) as the judge of every point, so the design is the
//! sampled loop's optimum, not an analog design carried to the rate.
//!
//! The hold and the delay add phase lag roughly in proportion to frequency, so the sampled
//! optimum lies near the analog one with less gain: the analog optimum (the gridded
//! search of the analog loop) and derated copies of it start the search over the
//! parameters in log scale (a parameter whose range starts at 0, T3, on √(T3/max)):
//! Nelder–Mead (argmin) ranking points by `objective::score` (met designs by their
//! objective, the others by their shortfalls), then the SLP of `sampled_slp`, then a small
//! simplex to polish ([`STAGES`]), every point judged by `sampled_judge`. Points outside
//! the search box are projected onto it. The answer is the best point verified. With
//! `discretization: direct` the same stages search C(z)'s own coefficients from the best
//! mapped design (`direct`).

use super::sampled_judge::{Judge, Judged};
use super::search::LoopSearch;
use super::{Settings, Synthesis};
use crate::model::Controller;
use crate::spec::sampling::{Discretization, Sampling};
use crate::spec::Spec;

/// Gain factors of the starts derated from the analog optimum.
const DERATED_GAINS: [f64; 3] = [0.7, 0.5, 0.35];
/// One stage of the local search, each from the best point so far.
#[derive(Debug, Clone, Copy)]
enum Stage {
    /// Nelder–Mead with a simplex of edge `edge` in the coordinates, `iters` iterations.
    Simplex { edge: f64, iters: u64 },
    /// The SLP on the verifier's figures (`sampled_slp`).
    Slp,
}

/// A simplex to reach the region of the optimum (it copes with the settling time's jumps
/// as the step's extrema cross the band), the SLP to reach the vertex of the active
/// constraints, a small simplex to polish. On specs/mg4.yaml and mg4_classic.yaml at
/// 4 kHz/1 this reached the best of the orders tried (simplex alone, SLP first) in about
/// 200 evaluations, where the simplex alone needs about 260.
const STAGES: [Stage; 3] = [
    Stage::Simplex {
        edge: 0.3,
        iters: 40,
    },
    Stage::Slp,
    Stage::Simplex {
        edge: 0.03,
        iters: 30,
    },
];
/// Nelder–Mead stops when its scores' standard deviation falls below this.
const SD_TOLERANCE: f64 = 1e-7;

/// The analog loop's optimum for the same spec, shown beside the sampled one.
#[derive(Debug, Clone, PartialEq)]
pub struct AnalogOptimum {
    pub controller: Controller,
    /// The analog loop meets the spec (judged analog).
    pub met: bool,
    /// The objective of the analog loop.
    pub objective_value: f64,
}

/// How a parameter is searched: its log, or √(x/max) where its range starts at 0.
#[derive(Debug, Clone, Copy)]
enum Coord {
    Log { lo: f64, hi: f64 },
    Root { hi: f64 },
}

impl Coord {
    fn of(x: f64, c: Coord) -> f64 {
        match c {
            Coord::Log { lo, hi } => x.clamp(lo, hi).ln(),
            Coord::Root { hi } => (x.clamp(0.0, hi) / hi).sqrt(),
        }
    }
    fn value(u: f64, c: Coord) -> f64 {
        match c {
            Coord::Log { lo, hi } => u.exp().clamp(lo, hi),
            Coord::Root { hi } => (u.clamp(0.0, 1.0).powi(2) * hi).min(hi),
        }
    }
}

/// The coordinates a search moves in: each point's design, and the point of a design.
pub(super) trait Space {
    /// The controller at coordinates `u` (projected onto the box) and the bits that
    /// identify the design.
    fn point(&self, u: &[f64]) -> (Controller, Vec<u64>);
    /// The coordinates of a design of this space.
    fn coordinates(&self, d: &Synthesis) -> Vec<f64>;
    /// The coordinates' search box.
    fn bounds(&self) -> Vec<[f64; 2]>;
}

/// The structure's parameters, each on its [`Coord`].
struct Params {
    template: Controller,
    coords: Vec<Coord>,
}

impl Params {
    fn of(&self, c: &Controller) -> Vec<f64> {
        c.params()
            .iter()
            .zip(&self.coords)
            .map(|(&x, &c)| Coord::of(x, c))
            .collect()
    }
}

impl Space for Params {
    fn point(&self, u: &[f64]) -> (Controller, Vec<u64>) {
        let v: Vec<f64> = u
            .iter()
            .zip(&self.coords)
            .map(|(&u, &c)| Coord::value(u, c))
            .collect();
        let c = self.template.with_params(&v);
        let key = c.params().iter().map(|x| x.to_bits()).collect();
        (c, key)
    }

    fn coordinates(&self, d: &Synthesis) -> Vec<f64> {
        self.of(&d.controller)
    }

    fn bounds(&self) -> Vec<[f64; 2]> {
        self.coords
            .iter()
            .map(|&c| match c {
                Coord::Log { lo, hi } => [lo.ln(), hi.ln()],
                Coord::Root { .. } => [0.0, 1.0],
            })
            .collect()
    }
}

/// The search box of each parameter of `c`'s structure, as coordinates.
fn coords(spec: &Spec, c: &Controller) -> Vec<Coord> {
    c.named_params()
        .into_iter()
        .map(|(p, x)| {
            let [lo, hi] = spec.search.range(p.name).unwrap_or([x, x]);
            if lo > 0.0 {
                Coord::Log { lo, hi }
            } else {
                Coord::Root { hi: hi.max(x) }
            }
        })
        .collect()
}

/// Nelder–Mead from `u0` with edge `edge`, at most `iters` iterations.
fn nelder_mead(judge: &Judge, u0: &[f64], edge: f64, iters: u64) {
    let mut simplex = vec![u0.to_vec()];
    for i in 0..u0.len() {
        let mut v = u0.to_vec();
        // Toward less gain first: the sampled loop's lag asks for it.
        v[i] += if i == 0 { -edge } else { edge };
        simplex.push(v);
    }
    judge.prefetch(&simplex);
    let Ok(solver) =
        argmin::solver::neldermead::NelderMead::new(simplex).with_sd_tolerance(SD_TOLERANCE)
    else {
        return;
    };
    // The answer is read from `best`, which every evaluation updates.
    let _ = argmin::core::Executor::new(judge, solver)
        .configure(|st| st.max_iters(iters))
        .run();
}

/// The loop for a spec with `sampling` `s` (no compensator: refused on sampled loops),
/// from `analog`, the analog search's design of the spec (it does not read the sampling),
/// or from that search run here. With `stop_at_met` the search stops at the first design
/// that meets the spec: its verdict is the whole search's (the search is deterministic and
/// its best is met once a met point is judged), not its design.
pub(super) fn search<'a>(
    spec: &'a Spec,
    settings: &'a Settings,
    s: Sampling,
    analog: Option<&Synthesis>,
    stop_at_met: bool,
) -> LoopSearch<'a> {
    search_with_memo(spec, settings, s, analog, stop_at_met, Judged::new()).0
}

/// [`search`] starting from `memo`, the designs an earlier search of the same spec,
/// sampling and analog optimum judged, and what this one judged. The search is
/// deterministic, so a full search after one stopped at its first met design passes
/// through the same points up to there: with that search's memo it judges only the rest,
/// the same result. With `discretization: direct` the memo is not used (empty).
pub(super) fn search_with_memo<'a>(
    spec: &'a Spec,
    settings: &'a Settings,
    s: Sampling,
    analog: Option<&Synthesis>,
    stop_at_met: bool,
    memo: Judged,
) -> (LoopSearch<'a>, Judged) {
    if s.discretization == Discretization::Direct {
        let found = super::direct::search(spec, settings, s, analog, stop_at_met);
        return (found, Judged::new());
    }
    let run;
    let a = match analog {
        Some(a) => a,
        None => {
            run = LoopSearch::run_analog(spec, settings);
            run.partial()
        }
    };
    let params = Params {
        template: a.controller.clone(),
        coords: coords(spec, &a.controller),
    };
    let u0 = params.of(&a.controller);
    let mut starts = vec![u0.clone()];
    for g in DERATED_GAINS {
        let mut u = u0.clone();
        u[0] = params.of(&a.controller.scaled(&[g]))[0];
        starts.push(u);
    }
    let (found, memo) = descend_with_memo(spec, s, &params, &starts, stop_at_met, memo);
    let mut record = a.record.clone();
    record.evaluations += found.evaluations;
    record.convex_solves += found.convex_solves;
    record.outer_iterations += 1;
    let analog_optimum = AnalogOptimum {
        controller: a.controller.clone(),
        met: a.met,
        objective_value: a.objective_value,
    };
    let mut partial = match found.best {
        Some(d) => d,
        // No point of the box has a sampled loop: the analog optimum, unmet.
        None => Synthesis {
            met: false,
            ..a.clone()
        },
    };
    partial.record = record;
    partial.analog_optimum = Some(analog_optimum);
    (LoopSearch::sampled(partial), memo)
}

/// What [`descend`] found.
pub(super) struct Descent {
    /// The best design judged (None: no point has a sampled loop).
    pub best: Option<Synthesis>,
    pub evaluations: usize,
    pub convex_solves: usize,
}

/// The search over `space` on the sampled loop at `s`: every start judged, then the
/// [`STAGES`] from the best point so far; with `stop_at_met`, up to the first met design.
pub(super) fn descend(
    spec: &Spec,
    s: Sampling,
    space: &dyn Space,
    starts: &[Vec<f64>],
    stop_at_met: bool,
) -> Descent {
    descend_with_memo(spec, s, space, starts, stop_at_met, Judged::new()).0
}

/// [`descend`] with the designs of `memo` (of the same space) known, and every design
/// judged.
fn descend_with_memo(
    spec: &Spec,
    s: Sampling,
    space: &dyn Space,
    starts: &[Vec<f64>],
    stop_at_met: bool,
    memo: Judged,
) -> (Descent, Judged) {
    let judge = Judge::new(spec, s, space, stop_at_met, memo);
    judge.prefetch(starts);
    for u in starts {
        judge.cost(u);
    }
    let mut solves = 0;
    for stage in STAGES {
        let Some(u) = judge.best_coordinates() else {
            break;
        };
        if judge.stopped() {
            break;
        }
        match stage {
            Stage::Simplex { edge, iters } => nelder_mead(&judge, &u, edge, iters),
            Stage::Slp => {
                solves += super::sampled_slp::refine(
                    spec,
                    &u,
                    &space.bounds(),
                    &|u| judge.judge(u),
                    &|us| judge.prefetch(us),
                )
            }
        }
    }
    let evaluations = judge.evaluations();
    let descent = Descent {
        best: judge.answer(),
        evaluations,
        convex_solves: solves,
    };
    (descent, judge.into_memo())
}
