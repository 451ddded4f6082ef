//! Polylines written with the points their line needs: a point within a quarter of a
//! displayed pixel of the line through the points kept around it is dropped
//! (Douglas-Peucker), so that a curve sampled for its sharpest bend is written with a
//! fraction of its points (writing the points is most of a figure's time).

use super::style::SCALE;

/// Largest distance, canvas units, of a dropped point from the polyline written: a
/// quarter of a displayed pixel, an eighth of a curve's width.
const TOLERANCE: f64 = 0.25 * SCALE as f64;

/// The points of the polyline `path` (backend coordinates) that [`TOLERANCE`] keeps;
/// the kept points are where they were.
pub(super) fn simplified(path: Vec<(i32, i32)>) -> Vec<(i32, i32)> {
    if path.len() < 3 {
        return path;
    }
    let xy: Vec<(f64, f64)> = path.iter().map(|&(x, y)| (x as f64, y as f64)).collect();
    let keep = douglas_peucker(&xy, TOLERANCE);
    path.into_iter()
        .zip(keep)
        .filter_map(|(p, k)| k.then_some(p))
        .collect()
}

/// Which points of the polyline `xy` to keep so that every dropped one lies within
/// `tol` of the segment between the kept points around it (the ends always kept). In
/// pieces of [`DP_PIECE`] segments, each end kept: the recursion's cost grows with the
/// square of a piece's length where a long stretch is nearly straight.
fn douglas_peucker(xy: &[(f64, f64)], tol: f64) -> Vec<bool> {
    let n = xy.len();
    let mut keep = vec![false; n];
    if n == 0 {
        return keep;
    }
    keep[0] = true;
    keep[n - 1] = true;
    let mut stack: Vec<(usize, usize)> = (0..n - 1)
        .step_by(DP_PIECE)
        .map(|a| (a, (a + DP_PIECE).min(n - 1)))
        .collect();
    for &(a, _) in &stack {
        keep[a] = true;
    }
    while let Some((a, b)) = stack.pop() {
        let (mut worst, mut at) = (tol * tol, None);
        for (i, &p) in xy.iter().enumerate().take(b).skip(a + 1) {
            let d = segment_distance2(p, xy[a], xy[b]);
            if d > worst {
                (worst, at) = (d, Some(i));
            }
        }
        if let Some(i) = at {
            keep[i] = true;
            stack.push((a, i));
            stack.push((i, b));
        }
    }
    keep
}

/// Segments of a piece of [`douglas_peucker`].
const DP_PIECE: usize = 64;

/// Squared distance from `p` to the segment from `a` to `b`.
fn segment_distance2(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (ex, ey) = (p.0 - a.0 - t * dx, p.1 - a.1 - t * dy);
    ex * ex + ey * ey
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Douglas-Peucker keeps the ends and a bend, drops collinear and repeated points,
    /// and every dropped point of a random walk lies within the tolerance of the polyline
    /// kept (the distance to the segment between its kept neighbours, recomputed here).
    #[test]
    fn simplification_stays_within_the_tolerance() {
        let line: Vec<(f64, f64)> = (0..50).map(|i| (i as f64, 2.0 * i as f64)).collect();
        let k = douglas_peucker(&line, 0.5);
        assert_eq!(k.iter().filter(|&&b| b).count(), 2);
        assert!(k[0] && k[49]);
        let bend = [(0.0, 0.0), (5.0, 0.0), (5.0, 0.0), (10.0, 0.0), (10.0, 7.0)];
        assert_eq!(
            douglas_peucker(&bend, 0.5),
            [true, false, false, true, true]
        );
        let mut rng = crate::util::rng::SplitMix64::new(7);
        let (mut x, mut y) = (0.0, 0.0);
        let walk: Vec<(f64, f64)> = (0..3000)
            .map(|_| {
                x += (rng.uniform_open0() * 4.0).round();
                y += (rng.normal() * 2.0).round();
                (x, y)
            })
            .collect();
        let keep = douglas_peucker(&walk, 0.5);
        let kept: Vec<usize> = (0..walk.len()).filter(|&i| keep[i]).collect();
        assert!(kept.len() < walk.len() && kept.len() > 10, "{}", kept.len());
        for w in kept.windows(2) {
            for p in &walk[w[0] + 1..w[1]] {
                let (a, b) = (walk[w[0]], walk[w[1]]);
                let (dx, dy) = (b.0 - a.0, b.1 - a.1);
                let t = (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / (dx * dx + dy * dy).max(1e-300))
                    .clamp(0.0, 1.0);
                let d = ((p.0 - a.0 - t * dx).powi(2) + (p.1 - a.1 - t * dy).powi(2)).sqrt();
                assert!(d <= 0.5, "{d}");
            }
        }
    }

    /// The canvas-level simplification keeps both ends and, of a straight run, only
    /// the ends of its pieces.
    #[test]
    fn simplified_keeps_ends() {
        let line: Vec<(i32, i32)> = (0..100).map(|i| (i * 10, i * 3)).collect();
        assert_eq!(simplified(line), vec![(0, 0), (640, 192), (990, 297)]);
        assert_eq!(simplified(vec![(1, 2), (3, 4)]), vec![(1, 2), (3, 4)]);
    }
}
