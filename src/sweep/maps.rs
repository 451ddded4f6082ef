//! What the summaries plot: the feasibility map (share of specs met per cell of the two
//! map axes) and the Pareto front (bandwidth vs cross error at 20 Hz) of met designs.

use super::plan::Manifest;
use super::summary::Row;
use crate::spec::Requirement;
use std::collections::HashSet;

/// One cell of a feasibility map.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(super) struct MapCell {
    pub(super) expected: usize,
    pub(super) present: usize,
    pub(super) met: usize,
    pub(super) errors: usize,
}

impl MapCell {
    pub(super) fn symbol(&self) -> String {
        if self.present == 0 {
            "·".into()
        } else if self.errors > 0 {
            format!("{}/{} !", self.met, self.expected)
        } else if self.present == self.expected && self.met == self.expected {
            "✓".into()
        } else if self.present == self.expected && self.met == 0 {
            "✗".into()
        } else {
            format!("{}/{}", self.met, self.expected)
        }
    }
}

/// The feasibility map of one gyro and one compensator option: cells[y][x].
#[derive(Debug, Clone)]
pub(super) struct FeasMap {
    pub(super) xs: Vec<Option<f64>>,
    pub(super) ys: Vec<Option<f64>>,
    pub(super) cells: Vec<Vec<MapCell>>,
}

pub(super) fn same(a: Option<f64>, b: Option<f64>) -> bool {
    match (a, b) {
        (None, None) => true,
        (Some(x), Some(y)) => x == y,
        _ => false,
    }
}

impl FeasMap {
    /// The map of no spec yet: the manifest's axes, every cell expecting its share.
    pub(super) fn empty(man: &Manifest) -> FeasMap {
        let xs = man.map_values.first().cloned().unwrap_or(vec![None]);
        let ys = man.map_values.get(1).cloned().unwrap_or(vec![None]);
        let denom = (man.gyros.len() * man.compensators.len() * xs.len() * ys.len()).max(1);
        let expected = man.specs / denom;
        let cells = vec![
            vec![
                MapCell {
                    expected,
                    ..MapCell::default()
                };
                xs.len()
            ];
            ys.len()
        ];
        FeasMap { xs, ys, cells }
    }

    /// Count one spec (of this map's gyro and compensator option) in its cell.
    pub(super) fn add(&mut self, man: &Manifest, r: &Row) {
        let xi = match man.map.first() {
            Some(k) => self.xs.iter().position(|x| same(*x, r.req(k))),
            None => Some(0),
        };
        let yi = match man.map.get(1) {
            Some(k) => self.ys.iter().position(|y| same(*y, r.req(k))),
            None => Some(0),
        };
        if let (Some(xi), Some(yi)) = (xi, yi) {
            let c = &mut self.cells[yi][xi];
            c.present += 1;
            match r.status.as_str() {
                "met" => c.met += 1,
                "error" => c.errors += 1,
                _ => {}
            }
        }
    }
}

/// A point of a Pareto front: bandwidth (Hz), cross error at 20 Hz (%), and the spec's
/// id and loop for the table.
#[derive(Debug, Clone, Default)]
pub(super) struct ParetoPoint {
    pub(super) bw: f64,
    pub(super) above: bool,
    pub(super) cross: f64,
    pub(super) id: String,
    /// The loop's K, T1, T2 as the result line gives them.
    pub(super) params: [f64; 3],
}

/// The met design of a row, as a (bandwidth, cross error) point.
pub(super) fn met_point(r: &Row) -> Option<ParetoPoint> {
    if r.status != "met" {
        return None;
    }
    let bw = r.f(&["metrics", Requirement::BandwidthHz.key()])?;
    let cross = r.f(&["metrics", "cross_error_20hz_pct"])?;
    let above = r.v["metrics"]["bandwidth_above_range"]
        .as_bool()
        .unwrap_or(false);
    let l = |k: &str| r.f(&["loop", k]).unwrap_or(f64::NAN);
    Some(ParetoPoint {
        bw,
        above,
        cross,
        id: r.id.clone(),
        params: ["K", "T1", "T2"].map(l),
    })
}

/// `x` at 4 significant digits: what dominance is judged on (what the tables show).
fn r4(x: f64) -> f64 {
    format!("{x:.3e}").parse().unwrap_or(x)
}

/// The met designs of one gyro and compensator option, fed in id order: their number,
/// the Pareto front so far, and the figure's dots (one per distinct design at 3
/// significant digits: what the figure can show apart).
#[derive(Debug, Clone, Default)]
pub(super) struct Series {
    pub(super) label: String,
    /// Rows of the option (any status).
    pub(super) rows: usize,
    pub(super) met: usize,
    pub(super) dots: Vec<ParetoPoint>,
    dot_keys: HashSet<(u64, u64)>,
    front: Vec<(f64, f64, ParetoPoint)>,
}

impl Series {
    pub(super) fn new(label: &str) -> Series {
        Series {
            label: label.to_string(),
            ..Series::default()
        }
    }

    /// One more row (in id order).
    pub(super) fn add(&mut self, r: &Row) {
        self.rows += 1;
        let Some(p) = met_point(r) else {
            return;
        };
        self.met += 1;
        let r3 = |x: f64| -> u64 { format!("{x:.2e}").parse().unwrap_or(x).to_bits() };
        if self.dot_keys.insert((r3(p.bw), r3(p.cross))) {
            self.dots.push(ParetoPoint {
                bw: p.bw,
                cross: p.cross,
                ..ParetoPoint::default()
            });
        }
        // Non-dominated: no earlier point (lower id) with a bandwidth as high and a cross
        // error as low, at 4 significant digits. A point that dominates is kept; the points
        // it dominates go (equal values: the earlier id stays).
        let (b, c) = (r4(p.bw), r4(p.cross));
        if self.front.iter().any(|(qb, qc, _)| *qb >= b && *qc <= c) {
            return;
        }
        self.front.retain(|(qb, qc, _)| !(b >= *qb && c <= *qc));
        self.front.push((b, c, p));
    }

    /// The front, by ascending bandwidth.
    pub(super) fn front(&self) -> Vec<ParetoPoint> {
        let mut f = self.front.clone();
        f.sort_by(|a, b| a.0.total_cmp(&b.0));
        f.into_iter().map(|(_, _, p)| p).collect()
    }
}

/// The non-dominated points of a set, all at once (the reference of [`Series`]'s).
#[cfg(test)]
pub(super) fn pareto(points: &[ParetoPoint]) -> Vec<ParetoPoint> {
    let mut p: Vec<(f64, f64, &ParetoPoint)> =
        points.iter().map(|q| (r4(q.bw), r4(q.cross), q)).collect();
    p.sort_by(|a, b| {
        b.0.total_cmp(&a.0)
            .then(a.1.total_cmp(&b.1))
            .then(a.2.id.cmp(&b.2.id))
    });
    let mut front: Vec<ParetoPoint> = Vec::new();
    let mut best = f64::INFINITY;
    for (_, cross, q) in p {
        if cross < best {
            best = cross;
            front.push(q.clone());
        }
    }
    front.reverse();
    front
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The streaming front equals the front of all points at once, on points with ties.
    #[test]
    fn streaming_front_is_the_batch_front() {
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 33) % 40) as f64
        };
        for _ in 0..20 {
            let mut s = Series::new("x");
            let mut pts = Vec::new();
            for i in 0..300 {
                let p = ParetoPoint {
                    bw: 10.0 + rnd(),
                    cross: 1.0 + rnd() / 7.0,
                    id: format!("{i:06}-00000000"),
                    ..ParetoPoint::default()
                };
                let row = Row {
                    id: p.id.clone(),
                    gyro: "g".into(),
                    compensator: "x".into(),
                    status: "met".into(),
                    v: serde_json::json!({"metrics": {"bandwidth_hz": p.bw,
                        "cross_error_20hz_pct": p.cross}, "loop": {}}),
                };
                s.add(&row);
                pts.push(p);
            }
            let a: Vec<String> = s.front().iter().map(|p| p.id.clone()).collect();
            let b: Vec<String> = pareto(&pts).iter().map(|p| p.id.clone()).collect();
            assert_eq!(a, b);
            assert_eq!(s.met, 300);
        }
    }
}
