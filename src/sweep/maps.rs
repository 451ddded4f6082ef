//! What the summaries plot: the feasibility map (share of specs met per cell of the two
//! map axes) and the Pareto front (bandwidth vs cross error at 20 Hz) of met designs.

use super::plan::Manifest;
use super::summary::Row;
use crate::spec::Requirement;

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

pub(super) fn feasibility(man: &Manifest, rows: &[&Row], comp: &str) -> FeasMap {
    let xs = man.map_values.first().cloned().unwrap_or(vec![None]);
    let ys = man.map_values.get(1).cloned().unwrap_or(vec![None]);
    let denom = (man.gyros.len() * man.compensators.len() * xs.len() * ys.len()).max(1);
    let expected = man.specs / denom;
    let mut cells = vec![
        vec![
            MapCell {
                expected,
                ..MapCell::default()
            };
            xs.len()
        ];
        ys.len()
    ];
    for r in rows.iter().filter(|r| r.compensator == comp) {
        let xi = match man.map.first() {
            Some(k) => xs.iter().position(|x| same(*x, r.req(k))),
            None => Some(0),
        };
        let yi = match man.map.get(1) {
            Some(k) => ys.iter().position(|y| same(*y, r.req(k))),
            None => Some(0),
        };
        if let (Some(xi), Some(yi)) = (xi, yi) {
            let c = &mut cells[yi][xi];
            c.present += 1;
            match r.status.as_str() {
                "met" => c.met += 1,
                "error" => c.errors += 1,
                _ => {}
            }
        }
    }
    FeasMap { xs, ys, cells }
}

/// A point of a Pareto front: bandwidth (Hz), cross error at 20 Hz (%).
#[derive(Debug, Clone)]
pub(super) struct ParetoPoint {
    pub(super) bw: f64,
    pub(super) above: bool,
    pub(super) cross: f64,
    pub(super) row: Row,
}

/// Met designs of one gyro and compensator option, as (bandwidth, cross error) points.
pub(super) fn met_points(rows: &[&Row], comp: &str) -> Vec<ParetoPoint> {
    rows.iter()
        .filter(|r| r.compensator == comp && r.status == "met")
        .filter_map(|r| {
            let bw = r.f(&["metrics", Requirement::BandwidthHz.key()])?;
            let cross = r.f(&["metrics", "cross_error_20hz_pct"])?;
            let above = r.v["metrics"]["bandwidth_above_range"]
                .as_bool()
                .unwrap_or(false);
            Some(ParetoPoint {
                bw,
                above,
                cross,
                row: (*r).clone(),
            })
        })
        .collect()
}

/// Non-dominated points (higher bandwidth, lower cross error), by ascending bandwidth.
/// Dominance is judged on the values rounded to 4 significant digits (what the tables
/// show), so the same design reached from several specs, equal but for the last bits, is
/// one point: of equal points the first by id is kept.
pub(super) fn pareto(points: &[ParetoPoint]) -> Vec<ParetoPoint> {
    let r4 = |x: f64| -> f64 { format!("{x:.3e}").parse().unwrap_or(x) };
    let mut p: Vec<(f64, f64, &ParetoPoint)> =
        points.iter().map(|q| (r4(q.bw), r4(q.cross), q)).collect();
    p.sort_by(|a, b| {
        b.0.total_cmp(&a.0)
            .then(a.1.total_cmp(&b.1))
            .then(a.2.row.id.cmp(&b.2.row.id))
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
