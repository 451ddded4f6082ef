//! The final local solve in all three coordinates. The basins' solves move (ln kp, ln ki)
//! by SLP at a fixed T2 and ln T2 by Brent to a tolerance of about 1e-3 of it, so a basin's
//! point stops up to that far from the basin's optimum, and two searches of one basin (in
//! a smaller box, under a looser limit) stop at different points of it. One trust-region
//! SLP in x = (ln kp, ln ki, ln T2) from the best point, each step's LP by Clarabel, goes
//! on to the basin's stationary point of the merit, whatever the route there; it only
//! takes steps that lower the merit, so the point is never worse than its start.

use super::evaluator::{Evaluator, UNSTABLE_MERIT};
use super::outer::Point;
use super::slp::{
    difference_points, differences, elastic_lp, predicted_decrease, step_rows, Box2, Linearization,
    Region,
};
use super::SearchRecord;
use crate::spec::Requirement;

/// x = (ln kp, ln ki, ln T2) of a point.
fn x_of(p: &Point) -> [f64; 3] {
    [p.u[0], p.u[1], p.lt2]
}

/// The merit at x.
fn merit_at(ev: &mut Evaluator, x: [f64; 3]) -> super::evaluator::Merit {
    ev.merit([x[0], x[1]], x[2].exp())
}

/// The box of x: `bx` on (ln kp, ln ki) (ln K, ln T1 = ln kp − ln ki), ln T2 within `lt2`.
struct Box3<'a> {
    bx: &'a Box2,
    lt2: [f64; 2],
}

impl Region<3> for Box3<'_> {
    fn box_rows(&self, x: [f64; 3]) -> Vec<([f64; 3], f64)> {
        let mut v: Vec<_> = self
            .bx
            .box_rows([x[0], x[1]])
            .into_iter()
            .map(|(n, r)| ([n[0], n[1], 0.0], r))
            .collect();
        v.extend([
            ([0.0, 0.0, 1.0], self.lt2[1] - x[2]),
            ([0.0, 0.0, -1.0], x[2] - self.lt2[0]),
        ]);
        v
    }

    fn contains(&self, x: [f64; 3], slack: f64) -> bool {
        self.bx.contains([x[0], x[1]], slack)
            && x[2] >= self.lt2[0] - slack
            && x[2] <= self.lt2[1] + slack
    }
}

/// Forward differences at x of the objective and the constraints (backward where the
/// forward point leaves the box); None when a differenced point is unstable or changes
/// the set of constraints.
fn linearize(
    ev: &mut Evaluator,
    x: [f64; 3],
    obj: f64,
    g: &[(Requirement, f64)],
    region: &Box3,
) -> Option<Linearization<3>> {
    let sl = &ev.settings.slp;
    let ups = difference_points(x, sl.difference_step, sl.box_slack, region);
    // The three points at once (in parallel: `batch`), unless the evaluations carry warm
    // state: then one after the other.
    let values: Vec<_> = if ev.carries_warm_state() {
        ups.iter().map(|&up| merit_at(ev, up)).collect()
    } else {
        ev.merits(&ups.map(|up| ([up[0], up[1]], up[2].exp())))
    };
    let mut values = values.into_iter();
    differences(x, obj, g, &ups, |_| values.next().expect("a merit a point")).ok()
}

/// The trust-region SLP in (ln kp, ln ki, ln T2) from `start`, within the box `bx` and ln T2
/// in `lt2`: the point it stops at, whose merit is at most `start`'s.
pub(super) fn solve_full(
    ev: &mut Evaluator,
    start: Point,
    bx: &Box2,
    lt2: [f64; 2],
    rec: &mut SearchRecord,
) -> Point {
    let mut x = x_of(&start);
    let (mut merit, mut obj, mut g) = merit_at(ev, x);
    if merit >= UNSTABLE_MERIT {
        return start;
    }
    let s = ev.settings;
    let sl = &s.slp;
    let mu = s.constraints.violation_weight;
    let mut rho = s.refinement.full_trust_radius;
    let region = Box3 { bx, lt2 };
    let mut kept: Option<Linearization<3>> = None;
    for _ in 0..sl.max_steps {
        if rho < sl.min_trust_radius {
            break;
        }
        let lin = match kept.take() {
            Some(lin) => lin,
            None => match linearize(ev, x, obj, &g, &region) {
                Some(lin) => lin,
                None => break,
            },
        };
        let Some(d) = elastic_lp(&lin, &step_rows(x, rho, &region), mu, &sl.lp_limits, rec) else {
            break;
        };
        let pred = predicted_decrease(&lin, d, mu);
        if pred <= sl.min_predicted_decrease {
            break;
        }
        let trial = [x[0] + d[0], x[1] + d[1], x[2] + d[2]];
        let (m1, o1, g1) = merit_at(ev, trial);
        let actual = merit - m1;
        if actual > sl.accept_ratio * pred {
            (x, merit, obj, g) = (trial, m1, o1, g1);
            if actual > sl.expand_ratio * pred {
                rho = (rho * sl.expand_factor).min(sl.max_trust_radius);
            }
        } else {
            rho *= sl.shrink_factor;
            if !ev.carries_warm_state() {
                kept = Some(lin);
            }
        }
    }
    if merit < start.merit {
        Point {
            lt2: x[2],
            u: [x[0], x[1]],
            merit,
        }
    } else {
        start
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::{Requirements, Spec};
    use crate::synthesis::frequency::Shape;
    use crate::synthesis::tests::mg4_with;
    use crate::synthesis::Settings;

    /// specs/mg4.yaml's requirements on MG-4.
    fn mg4() -> Spec {
        let mut r = Requirements::default();
        r.set_limit(Requirement::BandwidthHz, Some(60.0));
        r.set_limit(Requirement::GainMarginDb, Some(10.0));
        r.set_limit(Requirement::PhaseMarginDeg, Some(45.0));
        r.set_limit(Requirement::CrossErrorPct, Some(5.0));
        r.set_limit(Requirement::PeakDb, Some(3.0));
        r.set_limit(Requirement::DiskMarginDeg, Some(40.0));
        r.set_limit(Requirement::SensitivityPeakDb, Some(4.5));
        r.set_limit(Requirement::ComplementaryPeakDb, Some(4.5));
        r.set_limit(Requirement::SettlingTimeS, Some(0.2));
        r.settling_band_pct = 0.1;
        let mut spec = mg4_with("mg4", r);
        spec.search.t1 = [5.0e-4, 0.3];
        spec.search.t2 = [3.0e-5, 5.0e-3];
        spec
    }

    /// Starts a few per cent apart in each coordinate, in one basin, stop at one point:
    /// the same merit to 1e-6 and the same (ln kp, ln ki, ln T2) to 1e-2, each no worse
    /// than its start. Brent and the fixed-T2 SLP alone leave them up to 0.1 % of merit
    /// apart (the checks below fail without the solve: the starts' own spread).
    #[test]
    fn starts_in_one_basin_stop_at_one_point() {
        let spec = mg4();
        let s = Settings::default();
        let mut ev = Evaluator::new(&spec, &s, s.grid.points_per_decade, Shape::DoubleLag);
        let b = &spec.search;
        let bx = Box2 {
            lnk: [b.k[0].ln(), b.k[1].ln()],
            lnt1: b.ln_range("T1"),
        };
        let lt2 = b.ln_range("T2");
        // results/mg4's design: K 0.3605, T1 46.35 ms, T2 0.7189 ms.
        let (k, t1, t2) = (0.3605_f64, 0.04635_f64, 7.189e-4_f64);
        let mut rec = SearchRecord::default();
        let mut ends = Vec::new();
        let mut spread = (f64::INFINITY, f64::NEG_INFINITY);
        for f in [
            [1.04, 1.0, 1.0],
            [1.0, 0.96, 1.0],
            [1.0, 1.0, 1.05],
            [0.97, 1.03, 0.96],
        ] {
            let u = [(k * f[0]).ln(), (k * f[0] / (t1 * f[1])).ln()];
            let x = (t2 * f[2]).ln();
            let merit = ev.merit(u, x.exp()).0;
            spread = (spread.0.min(merit), spread.1.max(merit));
            let start = Point { lt2: x, u, merit };
            let end = solve_full(&mut ev, start, &bx, lt2, &mut rec);
            assert!(end.merit <= start.merit, "{end:?} worse than {start:?}");
            ends.push(end);
        }
        let e0 = ends[0];
        assert!(
            spread.1 - spread.0 > 1e-4 * spread.0.abs(),
            "the starts differ: {spread:?}"
        );
        for e in &ends {
            assert!(
                (e.merit - e0.merit).abs() <= 1e-6 * e0.merit.abs(),
                "{e:?} against {e0:?}"
            );
            let d = [e.u[0] - e0.u[0], e.u[1] - e0.u[1], e.lt2 - e0.lt2];
            assert!(d.iter().all(|v| v.abs() < 1e-2), "{e:?} against {e0:?}");
        }
    }
}
