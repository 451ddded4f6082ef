//! Multi-basin seeding (issue 10 item 3): the merit is not convex in (K, T1, T2), not even
//! at fixed T2 — along K the cross error can rise and then fall, so both ends of the
//! feasible K interval are local minima, and an SLP run goes down to the nearer one. So the
//! search scans (ln K, ln T1, ln T2) coarsely with the optimizer's merit, takes the discrete
//! local minima of the scan (the basins), solves each of the best few locally — SLP at the
//! basin's T2 from the basin and from the far end of its nearly feasible K run, then Brent
//! in T2 around it (`outer::refine_t2`) — and keeps the best by merit. Deterministic: the
//! scan order and every tie are fixed.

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
fn axis(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    if hi > lo && n > 1 {
        (0..n)
            .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
            .collect()
    } else {
        vec![lo]
    }
}

/// The coarse scan of the box by the merit.
fn scan(ev: &mut Evaluator, bx: &Box2, lt2: [f64; 2]) -> Scan {
    let n = ev.settings.basins.scan_points;
    let axes = [
        axis(bx.lnk[0], bx.lnk[1], n[0]),
        axis(bx.lnt1[0], bx.lnt1[1], n[1]),
        axis(lt2[0], lt2[1], n[2]),
    ];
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

/// Search the box: the best (ln T2, u = (ln kp, ln ki)) over the basins solved.
/// `scan_ev` is the optimizer's evaluator on the scan's coarser frequency grid (it only ranks
/// the basins; every local solve uses `ev`).
pub(super) fn search(
    ev: &mut Evaluator,
    scan_ev: &mut Evaluator,
    bx: &Box2,
    rec: &mut SearchRecord,
    b: &SearchBounds,
) -> (f64, [f64; 2]) {
    let lt2 = b.ln_range("T2");
    let bs = ev.settings.basins.clone();
    let sc = scan(scan_ev, bx, lt2);
    ev.evaluations += scan_ev.evaluations;
    let minima = sc.local_minima();
    let step_lt2 = if sc.n[2] > 1 {
        sc.axes[2][1] - sc.axes[2][0]
    } else {
        0.0
    };
    let mut best: Option<Point> = None;
    let chosen: Vec<[usize; 3]> = match minima.first() {
        // Every scan point unstable: start from the middle of the box all the same.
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
    for &c in &chosen {
        super::cancel::point();
        let (u0, seed_lt2) = sc.point(c);
        let t2 = seed_lt2.exp();
        // SLP at the basin's T2, from the basin and from the far end of its K run.
        let mut starts = vec![u0];
        if let Some(e) = sc.far_end_along_k(c, bs.near_feasible_violation) {
            if !chosen.contains(&e) {
                starts.push(sc.point(e).0);
            }
        }
        let mut here: Option<Point> = None;
        for u in starts {
            rec.outer_iterations += 1;
            let (u, merit) = solve_inner(ev, t2, u, bx, rec);
            if here.is_none_or(|h| merit < h.merit) {
                here = Some(Point {
                    lt2: seed_lt2,
                    u,
                    merit,
                });
            }
        }
        let here = here.expect("at least one start");
        let bracket = [
            (seed_lt2 - step_lt2).max(lt2[0]),
            (seed_lt2 + step_lt2).min(lt2[1]),
        ];
        let p = refine_t2(ev, bx, rec, bracket, here);
        if best.is_none_or(|q| p.merit < q.merit) {
            best = Some(p);
        }
    }
    let best = best.expect("at least one basin");
    (best.lt2, best.u)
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
