//! The T2 refinement of one basin: what stays non-convex once T2 is fixed. Brent's method
//! (argmin) over ln T2 in a bracket around the basin's seed; every inner solve warm starts
//! from the best point of the basin so far, so the LP iterations stay in that basin.

use super::evaluator::Evaluator;
use super::slp::{solve_inner, Box2};
use super::SearchRecord;

/// A point of the search: ln T2, u = (ln kp, ln ki), and its merit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Point {
    pub(super) lt2: f64,
    pub(super) u: [f64; 2],
    pub(super) merit: f64,
}

/// argmin problem: the inner optimum as a function of ln T2.
struct OuterProblem<'e, 'a> {
    ev: std::cell::RefCell<&'e mut Evaluator<'a>>,
    bx: &'e Box2,
    rec: std::cell::RefCell<&'e mut SearchRecord>,
    /// Best point seen, for warm starts and the answer.
    best: std::cell::RefCell<Point>,
}

impl OuterProblem<'_, '_> {
    fn inner(&self, ln_t2: f64) -> f64 {
        let mut ev = self.ev.borrow_mut();
        let mut rec = self.rec.borrow_mut();
        rec.outer_iterations += 1;
        let start = self.best.borrow().u;
        let (u, merit) = solve_inner(&mut ev, ln_t2.exp(), start, self.bx, &mut rec);
        let mut best = self.best.borrow_mut();
        if merit < best.merit {
            *best = Point {
                lt2: ln_t2,
                u,
                merit,
            };
        }
        merit
    }
}

/// The outer problem as argmin sees it (argmin's executor owns its problem: lend it by
/// reference so the best point stays readable afterwards).
struct Outer<'p, 'e, 'a>(&'p OuterProblem<'e, 'a>);

impl argmin::core::CostFunction for Outer<'_, '_, '_> {
    type Param = f64;
    type Output = f64;
    fn cost(&self, p: &f64) -> Result<f64, argmin::core::Error> {
        Ok(self.0.inner(*p))
    }
}

/// Brent over ln T2 in `bracket` from the basin's solved point `start` (its inner optimum
/// at its own T2): the best point found, never worse than `start`.
pub(super) fn refine_t2(
    ev: &mut Evaluator,
    bx: &Box2,
    rec: &mut SearchRecord,
    bracket: [f64; 2],
    start: Point,
) -> Point {
    let os = &ev.settings.outer;
    let (eps, t, iters) = (os.brent_eps, os.brent_t, os.brent_max_iters);
    let prob = OuterProblem {
        ev: std::cell::RefCell::new(ev),
        bx,
        rec: std::cell::RefCell::new(rec),
        best: std::cell::RefCell::new(start),
    };
    let [lo, hi] = bracket;
    if hi > lo {
        let solver = argmin::solver::brent::BrentOpt::new(lo, hi).set_tolerance(eps, t);
        // The result is read from `prob.best`, which every cost evaluation updates
        // (a failed or early-stopped Brent run still leaves its best point there).
        let _ = argmin::core::Executor::new(Outer(&prob), solver)
            .configure(|s| s.max_iters(iters))
            .run();
    }
    let best = *prob.best.borrow();
    best
}
