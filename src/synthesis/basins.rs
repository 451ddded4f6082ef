//! Multi-basin seeding: the merit is not convex in (K, T1, T2), not even at fixed T2 —
//! along K the cross error can rise and then fall, so both ends of the feasible K interval
//! are local minima, and an SLP run goes down to the nearer one. So the search scans
//! (ln K, ln T1, ln T2) coarsely with the optimizer's merit, takes the discrete local minima
//! of the scan (the basins), solves each of the best few locally — SLP at the basin's T2
//! from the basin and from the far end of its nearly feasible K run, then Brent in T2
//! around each distinct end of those (`outer::refine_t2`) — and scans again, narrower,
//! around the best point found, for the basins between the first scan's points. The scans' points lie on a lattice of
//! the gyro's default search box, so a search bound that does not bind moves none of them.
//! Deterministic: the scan order and every tie are fixed.

use super::evaluator::{Evaluator, UNSTABLE_MERIT};
use super::outer::{refine_t2, Point};
use super::slp::{solve_inner, Box2};
use super::SearchRecord;
use crate::spec::SearchBounds;

/// The scan: merit and summed violation per point, indexed (i K, j T1, k T2).
struct Scan {
    n: [usize; 3],
    /// ln K, ln T1, ln T2 of each axis' points.
    axes: [Vec<f64>; 3],
    merit: Vec<f64>,
    violation: Vec<f64>,
}

impl Scan {
    fn index(&self, c: [usize; 3]) -> usize {
        (c[0] * self.n[1] + c[1]) * self.n[2] + c[2]
    }

    /// u = (ln kp, ln ki) and ln T2 of a scan point.
    fn point(&self, c: [usize; 3]) -> ([f64; 2], f64) {
        let (lnk, lnt1) = (self.axes[0][c[0]], self.axes[1][c[1]]);
        ([lnk, lnk - lnt1], self.axes[2][c[2]])
    }

    /// (merit, index) orders the points strictly, so a plateau yields one minimum.
    fn key(&self, c: [usize; 3]) -> (f64, usize) {
        let i = self.index(c);
        (self.merit[i], i)
    }

    /// Discrete local minima over the 26 neighbours, stable only, best merit first.
    fn local_minima(&self) -> Vec<[usize; 3]> {
        let mut v = Vec::new();
        for i in 0..self.n[0] {
            for j in 0..self.n[1] {
                for k in 0..self.n[2] {
                    let c = [i, j, k];
                    let kc = self.key(c);
                    if kc.0 < UNSTABLE_MERIT && self.neighbours(c).all(|d| lt(kc, self.key(d))) {
                        v.push(c);
                    }
                }
            }
        }
        v.sort_by(|&a, &b| cmp(self.key(a), self.key(b)));
        v
    }

    fn neighbours(&self, c: [usize; 3]) -> impl Iterator<Item = [usize; 3]> + '_ {
        (0..27).filter_map(move |d| {
            let off = [d / 9, (d / 3) % 3, d % 3];
            if off == [1, 1, 1] {
                return None;
            }
            let mut q = [0; 3];
            for a in 0..3 {
                q[a] = (c[a] + off[a]).checked_sub(1).filter(|&x| x < self.n[a])?;
            }
            Some(q)
        })
    }

    /// The far end of the nearly feasible run along K through `c` (the end farther from
    /// `c`), when the run is longer than one point.
    fn far_end_along_k(&self, c: [usize; 3], near: f64) -> Option<[usize; 3]> {
        let ok = |i: usize| {
            let x = self.index([i, c[1], c[2]]);
            self.merit[x] < UNSTABLE_MERIT && self.violation[x] <= near
        };
        if !ok(c[0]) {
            return None;
        }
        let mut lo = c[0];
        while lo > 0 && ok(lo - 1) {
            lo -= 1;
        }
        let mut hi = c[0];
        while hi + 1 < self.n[0] && ok(hi + 1) {
            hi += 1;
        }
        let far = if c[0] - lo >= hi - c[0] { lo } else { hi };
        (far != c[0]).then_some([far, c[1], c[2]])
    }
}

fn cmp(a: (f64, usize), b: (f64, usize)) -> std::cmp::Ordering {
    a.0.total_cmp(&b.0).then(a.1.cmp(&b.1))
}

fn lt(a: (f64, usize), b: (f64, usize)) -> bool {
    cmp(a, b) == std::cmp::Ordering::Less
}

/// n log-spaced points over [lo, hi] (ln), bounds included; one point for a touching bound.
#[cfg(test)]
fn axis(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    if hi > lo && n > 1 {
        (0..n)
            .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
            .collect()
    } else {
        vec![lo]
    }
}

/// The scan's points of one axis over [lo, hi] (ln): the points of a lattice fixed by the
/// reference range `r` (the default search range: its n points, bounds included), not by
/// [lo, hi], so that moving a bound moves no point inside the box. Its spacing is the
/// reference's times the power of two that brings [lo, hi] nearest n points; a touching
/// bound, or a range between two lattice points, is its midpoint.
fn lattice(lo: f64, hi: f64, r: [f64; 2], n: usize) -> Vec<f64> {
    let (width, width0) = (hi - lo, r[1] - r[0]);
    if !(width > 0.0 && width0 > 0.0 && n > 1) {
        return vec![0.5 * (lo + hi)];
    }
    let s = width0 / (n - 1) as f64 * (width / width0).log2().round().exp2();
    let eps = 1e-9 * s;
    let first = ((lo - r[0] - eps) / s).ceil() as i64;
    let last = ((hi - r[0] + eps) / s).floor() as i64;
    let v: Vec<f64> = (first..=last)
        .map(|j| (r[0] + j as f64 * s).clamp(lo, hi))
        .collect();
    if v.is_empty() {
        vec![0.5 * (lo + hi)]
    } else {
        v
    }
}

/// The coarse scan by the merit of the ranges (ln K, ln T1, ln T2) `r`, on the lattice of
/// the reference ranges `reference`.
fn scan(ev: &mut Evaluator, r: &[[f64; 2]; 3], reference: &[[f64; 2]; 3]) -> Scan {
    let n = ev.settings.basins.scan_points;
    let axes = [0, 1, 2].map(|a| lattice(r[a][0], r[a][1], reference[a], n[a]));
    let n = [axes[0].len(), axes[1].len(), axes[2].len()];
    let mut s = Scan {
        n,
        axes,
        merit: Vec::with_capacity(n.iter().product()),
        violation: Vec::with_capacity(n.iter().product()),
    };
    // Every point, in index order (in parallel when the evaluator allows it: `batch`).
    let mut points = Vec::with_capacity(n.iter().product());
    for i in 0..n[0] {
        for j in 0..n[1] {
            for k in 0..n[2] {
                let (u, lt2) = s.point([i, j, k]);
                points.push((u, lt2.exp()));
            }
        }
    }
    for (m, _, g) in ev.merits(&points) {
        s.merit.push(m);
        s.violation
            .push(g.iter().map(|(_, v)| (-v).max(0.0)).sum::<f64>());
    }
    s
}

/// The ranges (ln K, ln T1, ln T2) of the bounds `b`.
fn ranges(b: &SearchBounds) -> [[f64; 2]; 3] {
    [b.ln_range("K"), b.ln_range("T1"), b.ln_range("T2")]
}

/// The ranges `full` narrowed `factor` times on each axis around the point `p`, moved
/// inside `full` where they would stick out.
fn zoomed(full: &[[f64; 2]; 3], p: &Point, factor: f64) -> [[f64; 2]; 3] {
    let c = [p.u[0], p.u[0] - p.u[1], p.lt2];
    std::array::from_fn(|a| {
        let [lo, hi] = full[a];
        let half = 0.5 * (hi - lo) / factor;
        let mid = c[a].clamp(lo + half, hi - half);
        [mid - half, mid + half]
    })
}

/// Search the box: every point the basins' local solves led to, best merit first.
/// `scan_ev` is the optimizer's evaluator on the scan's coarser frequency grid (it only ranks
/// the basins; every local solve uses `ev`). The box is scanned, the best few basins are
/// solved; then, with `zoom`, a scan `zoom_factor` times narrower, centred on the best point
/// so far when it is nearly feasible, is solved the same way.
pub(super) fn search(
    ev: &mut Evaluator,
    scan_ev: &mut Evaluator,
    bx: &Box2,
    rec: &mut SearchRecord,
    b: &SearchBounds,
    reference: &SearchBounds,
    zoom: bool,
) -> Vec<Point> {
    let full = ranges(b);
    let reference = ranges(reference);
    let bs = ev.settings.basins.clone();
    let mut seen = Vec::new();
    let mut solved = solve_scan(
        ev,
        scan_ev,
        bx,
        rec,
        [&full, &reference],
        full[2],
        &mut seen,
    );
    let factor = bs.zoom_factor;
    if zoom && factor > 1.0 {
        // Only around a point that is feasible or nearly so: a spec far from feasible in
        // the whole box is not searched again in a corner of it.
        let near = |ev: &mut Evaluator, p: &Point| {
            let (_, _, g) = ev.merit(p.u, p.lt2.exp());
            let violation: f64 = g.iter().map(|(_, v)| (-v).max(0.0)).sum();
            violation <= bs.near_feasible_violation
        };
        let mut f = factor;
        for _ in 0..bs.zoom_levels {
            let Some(best) = solved.first().copied().filter(|p| near(ev, p)) else {
                break;
            };
            let z = zoomed(&full, &best, f);
            solved.extend(solve_scan(
                ev,
                scan_ev,
                bx,
                rec,
                [&z, &reference],
                full[2],
                &mut seen,
            ));
            solved.sort_by(|a, b| a.merit.total_cmp(&b.merit));
            f *= factor;
        }
    }
    solved
}

/// Scan the ranges `r[0]` on the lattice of `r[1]`, solve the best few of its basins
/// (within T2's bounds `lt2`): the solved points, best merit first. `seen` holds the
/// fixed-T2 solves' ends so far, refined in T2 once each.
fn solve_scan(
    ev: &mut Evaluator,
    scan_ev: &mut Evaluator,
    bx: &Box2,
    rec: &mut SearchRecord,
    r: [&[[f64; 2]; 3]; 2],
    lt2: [f64; 2],
    seen: &mut Vec<Point>,
) -> Vec<Point> {
    let bs = ev.settings.basins.clone();
    let evals = scan_ev.evaluations;
    let sc = scan(scan_ev, r[0], r[1]);
    ev.evaluations += scan_ev.evaluations - evals;
    let minima = sc.local_minima();
    let step_lt2 = if sc.n[2] > 1 {
        sc.axes[2][1] - sc.axes[2][0]
    } else {
        0.5 * (r[0][2][1] - r[0][2][0])
    };
    let chosen: Vec<[usize; 3]> = match minima.first() {
        // Every scan point unstable: start from the middle of the ranges all the same.
        None => vec![sc.n.map(|n| n / 2)],
        Some(&c0) => {
            let m0 = sc.key(c0).0;
            minima
                .iter()
                .copied()
                .filter(|&c| sc.key(c).0 <= m0 + bs.merit_window)
                .take(bs.max_basins.max(1))
                .collect()
        }
    };
    // SLP at each basin's T2 from the basin and from the far end of its K run, then Brent
    // in T2 from each: the two ends are two local minima of the merit, and the one the
    // fixed-T2 solve prefers need not be the better once T2 moves. The starts are solved
    // apart from one another (`fork`), each from the evaluator as the scan left it.
    let mut starts: Vec<([usize; 3], [f64; 2])> = Vec::new();
    for &c in &chosen {
        starts.push((c, sc.point(c).0));
        if let Some(e) = sc.far_end_along_k(c, bs.near_feasible_violation) {
            if !chosen.contains(&e) {
                starts.push((c, sc.point(e).0));
            }
        }
    }
    let slp = |ev: &mut Evaluator, rec: &mut SearchRecord, &(c, u): &([usize; 3], [f64; 2])| {
        super::cancel::point();
        let lt2 = sc.point(c).1;
        rec.outer_iterations += 1;
        let (u, merit) = solve_inner(ev, lt2.exp(), u, bx, rec);
        Point { lt2, u, merit }
    };
    let fixed_t2 = super::fork::solve_each(ev, rec, &starts, slp);
    // A fixed-T2 solve that ends where one before it did (in this scan or an earlier one:
    // two scans share lattice points of T2, two starts one basin) is not refined again.
    let mut fresh = Vec::new();
    for p in fixed_t2 {
        if !seen.iter().any(|q| same_point(q, &p)) {
            seen.push(p);
            fresh.push(p);
        }
    }
    let mut solved = super::fork::solve_each(ev, rec, &fresh, |ev, rec, &p| {
        super::cancel::point();
        refine_t2_extending(ev, bx, rec, p.lt2, step_lt2, lt2, p)
    });
    solved.sort_by(|a, b| a.merit.total_cmp(&b.merit));
    solved
}

/// Whether two fixed-T2 solves ended at one point (to 1e-9 in ln T2, ln kp and ln ki).
fn same_point(a: &Point, b: &Point) -> bool {
    let close = |x: f64, y: f64| (x - y).abs() <= SAME_POINT_LN;
    close(a.lt2, b.lt2) && close(a.u[0], b.u[0]) && close(a.u[1], b.u[1])
}

/// [`same_point`]'s tolerance on each log coordinate.
const SAME_POINT_LN: f64 = 1e-9;

/// Brent in ln T2 over one scan step `step` either side of `seed` (within T2's bounds
/// `lt2`); while the best point lies on an edge of the bracket that is no bound, again
/// over the next step past that edge (`bracket_extensions` times at most).
pub(super) fn refine_t2_extending(
    ev: &mut Evaluator,
    bx: &Box2,
    rec: &mut SearchRecord,
    seed: f64,
    step: f64,
    lt2: [f64; 2],
    start: Point,
) -> Point {
    let mut bracket = [(seed - step).max(lt2[0]), (seed + step).min(lt2[1])];
    let mut p = refine_t2(ev, bx, rec, bracket, start);
    let os = &ev.settings.outer;
    for _ in 0..os.bracket_extensions {
        let tol = os.brent_eps * p.lt2.abs() + os.brent_t;
        bracket = if p.lt2 - bracket[0] <= 2.0 * tol && bracket[0] > lt2[0] {
            [(bracket[0] - step).max(lt2[0]), bracket[0]]
        } else if bracket[1] - p.lt2 <= 2.0 * tol && bracket[1] < lt2[1] {
            [bracket[1], (bracket[1] + step).min(lt2[1])]
        } else {
            break;
        };
        p = refine_t2(ev, bx, rec, bracket, p);
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 5×1×1 scan along K with merits m and violations v.
    fn line(m: &[f64], v: &[f64]) -> Scan {
        Scan {
            n: [m.len(), 1, 1],
            axes: [axis(0.0, 1.0, m.len()), vec![0.0], vec![0.0]],
            merit: m.to_vec(),
            violation: v.to_vec(),
        }
    }

    #[test]
    fn both_ends_of_a_hump_are_minima() {
        // Rises then falls along K: the two ends are the local minima, the lower first.
        let s = line(&[2.0, 3.0, 4.0, 3.5, 1.0], &[0.0; 5]);
        assert_eq!(s.local_minima(), vec![[4, 0, 0], [0, 0, 0]]);
        // From either end, the far end of the feasible run is the other end.
        assert_eq!(s.far_end_along_k([4, 0, 0], 0.05), Some([0, 0, 0]));
        assert_eq!(s.far_end_along_k([0, 0, 0], 0.05), Some([4, 0, 0]));
    }

    #[test]
    fn runs_stop_at_infeasible_points_and_plateaus_give_one_minimum() {
        let s = line(&[5.0, 1.0, 1.0, 1.0, 5.0], &[1.0, 0.0, 0.0, 0.01, 1.0]);
        // The plateau of equal merits: the first index only.
        assert_eq!(s.local_minima(), vec![[1, 0, 0]]);
        assert_eq!(s.far_end_along_k([1, 0, 0], 0.05), Some([3, 0, 0]));
        // A tighter "nearly feasible" cuts the run at index 2.
        assert_eq!(s.far_end_along_k([1, 0, 0], 0.001), Some([2, 0, 0]));
        assert_eq!(s.far_end_along_k([0, 0, 0], 0.05), None);
        // Unstable points are never minima.
        let u = line(&[UNSTABLE_MERIT; 3], &[0.0; 3]);
        assert!(u.local_minima().is_empty());
    }

    #[test]
    fn lattice_points_do_not_move_with_a_bound() {
        let r = [0.0, 8.0];
        let ints = |n: i32| (0..n).map(f64::from).collect::<Vec<_>>();
        assert_eq!(lattice(0.0, 8.0, r, 9), ints(9));
        // an upper bound moved to 7.3 drops the point 8 and moves none
        assert_eq!(lattice(0.0, 7.3, r, 9), ints(8));
        // a range a quarter as wide: the spacing a quarter, on the same lattice
        let q = lattice(2.1, 4.1, r, 9);
        assert_eq!(q.len(), 8, "{q:?}");
        assert!(
            q.iter().all(|x| (4.0 * x - (4.0 * x).round()).abs() < 1e-9),
            "{q:?}"
        );
        assert_eq!((q[0], q[7]), (2.25, 4.0));
        // a touching bound, or no lattice point inside: the midpoint
        assert_eq!(lattice(3.3, 3.3, r, 9), vec![3.3]);
        assert_eq!(lattice(3.01, 3.1, r, 2), vec![0.5 * (3.01 + 3.1)]);
    }

    #[test]
    fn minima_in_three_dimensions_see_all_26_neighbours() {
        // 3×3×3 with the centre lowest except for one diagonal corner even lower.
        let mut m = vec![10.0; 27];
        m[13] = 1.0; // centre (1,1,1)
        m[26] = 0.5; // corner (2,2,2), a diagonal neighbour of the centre
        let s = Scan {
            n: [3, 3, 3],
            axes: [axis(0.0, 1.0, 3), axis(0.0, 1.0, 3), axis(0.0, 1.0, 3)],
            merit: m,
            violation: vec![0.0; 27],
        };
        assert_eq!(s.local_minima(), vec![[2, 2, 2]]);
        assert_eq!(s.neighbours([1, 1, 1]).count(), 26);
        assert_eq!(s.neighbours([0, 0, 0]).count(), 7);
        // Points of the axis: bounds included, a touching bound gives one point.
        assert_eq!(axis(0.0, 1.0, 3), vec![0.0, 0.5, 1.0]);
        assert_eq!(axis(2.0, 2.0, 7), vec![2.0]);
    }
}
