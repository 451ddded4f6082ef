//! Worst case of a design over the parameter-tolerance box, by the verifier on
//! a sample of the box denser than the corner set the design used.

use crate::model::{Compensator, Controller, Gyro, RateSensor};
use crate::spec::{Requirements, Tolerances};
use crate::verify;
use crate::verify::checks::{self, Check, Kind};

/// The worst case over the box.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxWorst {
    /// Samples per axis of A and H (and K when K has a tolerance).
    pub per_axis: usize,
    /// Plants verified.
    pub samples: usize,
    /// Every sample stable.
    pub all_stable: bool,
    /// Per requirement: the worst value over the box against the limit.
    pub checks: Vec<Check>,
    /// Worst cross error over `band_hz` (compensated outputs if any), percent, and where
    /// (A factor, H factor, K factor, frequency Hz).
    pub worst_band_cross_pct: Option<(f64, [f64; 4])>,
    pub band_hz: Option<[f64; 2]>,
    /// Plants the synthesis designs for ([`plant_set`]: the nominal and the box's corners).
    pub design_plants: usize,
}

/// Levels of one axis: `n` points evenly from 1 - pct to 1 + pct (just 1 without tolerance).
fn levels(pct: f64, n: usize) -> Vec<f64> {
    if pct > 0.0 && n > 1 {
        (0..n)
            .map(|i| 1.0 - pct / 100.0 + 2.0 * pct / 100.0 * i as f64 / (n - 1) as f64)
            .collect()
    } else {
        vec![1.0]
    }
}

/// Verify the loop (and compensator) on `per_axis`^d samples of the box, d the number of
/// parameters with a tolerance, and keep the worst of every requirement.
pub fn box_worst(
    gyro: &Gyro,
    controller: &Controller,
    comp: Option<&Compensator>,
    req: &Requirements,
    tol: &Tolerances,
    per_axis: usize,
    band_hz: Option<[f64; 2]>,
) -> BoxWorst {
    let cross_hz = crate::spec::cross_report_freqs(req);
    let mut worst: Vec<Check> = Vec::new();
    let mut samples = 0;
    let mut all_stable = true;
    let mut band_worst: Option<(f64, [f64; 4])> = None;
    for &fa in &levels(tol.a_pct, per_axis) {
        for &fh in &levels(tol.h_pct, per_axis) {
            for &fk in &levels(tol.k_pct, per_axis) {
                // each plant is a full verification: a cancellation point (no-op unless a
                // cancellable run installed a check)
                crate::util::cancel::point();
                let mut g = gyro.clone();
                g.a *= fa;
                g.h *= fh;
                let rs = RateSensor::new(g, controller.with_gain(controller.gain() * fk));
                let m = verify::verify(&rs, comp, &cross_hz);
                samples += 1;
                all_stable &= m.stable;
                let c = checks::check(req, &rs, comp, &m);
                if worst.is_empty() {
                    worst = c;
                } else {
                    for (w, x) in worst.iter_mut().zip(c) {
                        let worse = match (w.value, x.value) {
                            (_, None) => !x.met,
                            (None, Some(_)) => w.met,
                            (Some(a), Some(b)) => match w.kind() {
                                Kind::Min => b < a,
                                Kind::Max => b > a,
                            },
                        };
                        if worse || (!x.met && w.met) {
                            *w = Check {
                                note: format!(
                                    "worst over the box at A×{fa:.4}, H×{fh:.4}, K×{fk:.4}"
                                ),
                                ..x
                            };
                        }
                    }
                }
                if let Some(band) = band_hz {
                    let (f, v) = verify::worst_cross_error_pct(&rs, comp, band);
                    if band_worst.map(|b| v > b.0).unwrap_or(true) {
                        band_worst = Some((v, [fa, fh, fk, f]));
                    }
                }
            }
        }
    }
    BoxWorst {
        per_axis,
        samples,
        all_stable,
        checks: worst,
        worst_band_cross_pct: band_worst,
        band_hz,
        design_plants: plant_set(gyro, Some(tol)).len(),
    }
}

/// The plants a design must hold for: the nominal gyro, and with tolerances every corner
/// of the box A·(1 ± A_pct), H·(1 ± H_pct), K·(1 ± K_pct) (zero tolerances add no corner).
pub fn plant_set(g: &Gyro, tol: Option<&Tolerances>) -> Vec<(Gyro, f64)> {
    let mut v = vec![(g.clone(), 1.0)];
    let Some(t) = tol else { return v };
    let levels = |pct: f64| -> Vec<f64> {
        if pct > 0.0 {
            vec![1.0 - pct / 100.0, 1.0 + pct / 100.0]
        } else {
            vec![1.0]
        }
    };
    for &fa in &levels(t.a_pct) {
        for &fh in &levels(t.h_pct) {
            for &fk in &levels(t.k_pct) {
                if fa == 1.0 && fh == 1.0 && fk == 1.0 {
                    continue;
                }
                let mut c = g.clone();
                c.a *= fa;
                c.h *= fh;
                v.push((c, fk));
            }
        }
    }
    v
}
