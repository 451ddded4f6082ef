//! The outer problem in T2: what stays non-convex once T2 is fixed. A coarse log scan of
//! ln T2, then Brent's method (argmin) around the best scan point; every inner solve warm
//! starts from the best point so far.

use super::evaluator::Evaluator;
use super::slp::{scan_start, solve_inner, Box2};
use super::SearchRecord;
use crate::spec::SearchBounds;

/// argmin problem: the inner optimum as a function of ln T2.
struct OuterProblem<'e, 'a> {
    ev: std::cell::RefCell<&'e mut Evaluator<'a>>,
    bx: &'e Box2,
    rec: std::cell::RefCell<&'e mut SearchRecord>,
    /// Best (ln T2, u, merit) seen, for warm starts and the answer.
    best: std::cell::RefCell<(f64, [f64; 2], f64)>,
}

impl OuterProblem<'_, '_> {
    fn inner(&self, ln_t2: f64) -> f64 {
        let t2 = ln_t2.exp();
        let mut ev = self.ev.borrow_mut();
        let mut rec = self.rec.borrow_mut();
        rec.outer_iterations += 1;
        // Start from the best of a coarse (K, T1) scan and the best point found so far.
        let n = ev.settings.slp.start_scan_per_axis;
        let (mut start, m0) = scan_start(&mut ev, t2, self.bx, n);
        let warm = self.best.borrow().1;
        if self.best.borrow().2.is_finite() && ev.merit(warm, t2).0 < m0 {
            start = warm;
        }
        let (u, merit) = solve_inner(&mut ev, t2, start, self.bx, &mut rec);
        let mut best = self.best.borrow_mut();
        if merit < best.2 {
            *best = (ln_t2, u, merit);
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

/// Search ln T2 over the bounds: the best (ln T2, u = (ln kp, ln ki)) found.
pub(super) fn search_t2(
    ev: &mut Evaluator,
    bx: &Box2,
    rec: &mut SearchRecord,
    b: &SearchBounds,
) -> (f64, [f64; 2]) {
    let (lt2_lo, lt2_hi) = (b.t2[0].ln(), b.t2[1].ln());
    let os = &ev.settings.outer;
    // Outer scan of ln T2, then Brent (argmin) around the best scan point.
    let n_scan = os.scan_points;
    let prob = OuterProblem {
        ev: std::cell::RefCell::new(ev),
        bx,
        rec: std::cell::RefCell::new(rec),
        best: std::cell::RefCell::new((0.0, [0.0; 2], f64::INFINITY)),
    };
    let pts: Vec<f64> = (0..n_scan)
        .map(|i| {
            if lt2_hi > lt2_lo {
                lt2_lo + (lt2_hi - lt2_lo) * i as f64 / (n_scan - 1) as f64
            } else {
                lt2_lo
            }
        })
        .collect();
    let vals: Vec<f64> = pts.iter().map(|&p| prob.inner(p)).collect();
    let ib = (0..pts.len())
        .min_by(|&i, &j| vals[i].total_cmp(&vals[j]))
        .unwrap_or(0);
    if lt2_hi > lt2_lo {
        let lo = pts[ib.saturating_sub(1)];
        let hi = pts[(ib + 1).min(pts.len() - 1)];
        if hi > lo {
            let solver = argmin::solver::brent::BrentOpt::new(lo, hi)
                .set_tolerance(os.brent_eps, os.brent_t);
            // The result is read from `prob.best`, which every cost evaluation updates
            // (a failed or early-stopped Brent run still leaves its best point there).
            let _ = argmin::core::Executor::new(Outer(&prob), solver)
                .configure(|s| s.max_iters(os.brent_max_iters))
                .run();
        }
    }
    let best = *prob.best.borrow();
    (best.0, best.1)
}
