//! The optimizer's own gridded evaluator (not the verifier): worst-case figures of a
//! candidate loop over the plant set on a frequency grid, the requirements as normalized
//! constraints g >= 0, and the merit (objective plus weighted violation) the SLP descends.

use super::settings::Settings;
use crate::model::{Gyro, LoopParams, RateSensor};
use crate::spec::{Objective, Requirement, Requirements, Spec};
use crate::util::poly::Poly;
use crate::verify;
use crate::verify::robust::plant_set;
use num_complex::Complex64;
use std::f64::consts::TAU;

/// Per-requirement tightening of the limits learnt from the verifier's misses (in the
/// requirement's unit; relative for the bandwidth and the cross error), by the stated
/// requirements' order.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(super) struct Tightening([f64; Requirement::STATED.len()]);

impl Tightening {
    fn index(r: Requirement) -> usize {
        Requirement::STATED
            .iter()
            .position(|&s| s == r)
            .expect("only stated requirements are tightened")
    }

    pub(super) fn get(&self, r: Requirement) -> f64 {
        self.0[Self::index(r)]
    }

    pub(super) fn add(&mut self, r: Requirement, x: f64) {
        self.0[Self::index(r)] += x;
    }
}

/// The optimizer's own gridded evaluator (not the verifier).
pub(super) struct Evaluator<'a> {
    /// The plant set: (gyro, factor on K); the nominal plant alone without tolerances.
    pub(super) plants: Vec<(Gyro, f64)>,
    pub(super) req: &'a Requirements,
    /// The tunables of the grids, the constraints and the merit.
    pub(super) settings: &'a Settings,
    pub(super) objective: Objective,
    /// rad/s, ascending.
    pub(super) grid: Vec<f64>,
    /// ln of the grid frequencies.
    pub(super) grid_ln: Vec<f64>,
    /// rad/s: frequencies of the cross-error requirement (one, or a band grid).
    pub(super) cross_w: Vec<f64>,
    /// Per-requirement tightening learnt from the verifier.
    pub(super) tighten: Tightening,
    pub(super) evaluations: usize,
    /// A compensator will be designed: the cross requirement is not the loop's.
    pub(super) compensated: bool,
}

/// Gridded figures of one candidate.
#[derive(Debug, Clone, Copy)]
pub(super) struct Fast {
    pub(super) stable: bool,
    pub(super) gm_db: f64,
    pub(super) pm_deg: f64,
    pub(super) bw_hz: f64,
    pub(super) peak_db: f64,
    pub(super) cross_pct: f64,
    pub(super) overshoot_pct: f64,
}

/// Routh–Hurwitz test on the frequency-scaled real polynomial: all roots in the open LHP.
pub(super) fn hurwitz(p: &Poly) -> bool {
    let c = p.ascending();
    let n = c.len() - 1;
    if c.iter().any(|x| !x.is_finite()) || n == 0 {
        return n == 0;
    }
    let scale = (c[0].abs() / c[n].abs()).powf(1.0 / n as f64);
    // descending, scaled, monic
    let d: Vec<f64> = (0..=n)
        .rev()
        .map(|i| c[i] * scale.powi(i as i32 - n as i32) / c[n])
        .collect();
    if d.iter().any(|&x| x <= 0.0) {
        return false;
    }
    let mut r0: Vec<f64> = d.iter().step_by(2).copied().collect();
    let mut r1: Vec<f64> = d.iter().skip(1).step_by(2).copied().collect();
    for _ in 0..n {
        if r1.is_empty() {
            break;
        }
        let piv = r1[0];
        if !(piv > 0.0) {
            return false;
        }
        let next: Vec<f64> = (0..r0.len().saturating_sub(1))
            .map(|i| r0[i + 1] - r0[0] / piv * r1.get(i + 1).copied().unwrap_or(0.0))
            .collect();
        r0 = r1;
        r1 = next;
        while r1.last() == Some(&0.0) && r1.len() > 1 {
            r1.pop();
        }
        if r1.len() == 1 && r1[0] == 0.0 {
            return false;
        }
    }
    true
}

impl<'a> Evaluator<'a> {
    pub(super) fn new(spec: &'a Spec, settings: &'a Settings, points_per_decade: f64) -> Self {
        let gs = &settings.grid;
        let g = &spec.gyro;
        let b = &spec.search;
        let plants = plant_set(g, spec.tolerances.as_ref());
        let nut = g.h / g.a;
        let lo = gs.low_factor * (1.0 / b.t1[1]).min(b.k[0] / g.h).min(1.0);
        let hi = gs.high_factor * (1.0 / b.t2[0]).max(nut).max(b.k[1] / g.h);
        let dec = (hi / lo).log10();
        let n = (dec * points_per_decade).ceil() as usize + 1;
        let mut grid: Vec<f64> = (0..n)
            .map(|i| lo * 10f64.powf(dec * i as f64 / (n - 1) as f64))
            .collect();
        // The nutation resonance is narrow: cluster points within ±10 % of each plant's H/A.
        for (pg, _) in &plants {
            let nut = pg.h / pg.a;
            let n_side = gs.nutation_points_per_side;
            for k in -n_side..=n_side {
                grid.push(nut * (1.0 + k as f64 * gs.nutation_halfwidth / n_side as f64));
            }
        }
        for f in [
            spec.requirements.bandwidth_hz,
            Some(spec.requirements.cross_error_at_hz),
        ]
        .into_iter()
        .flatten()
        {
            grid.push(TAU * f);
        }
        grid.sort_by(f64::total_cmp);
        grid.dedup();
        let r = &spec.requirements;
        let cross_w = match r.cross_error_band_hz {
            Some([a, bb]) => {
                let a = a.max(bb * gs.cross_band_floor);
                let m = gs.cross_band_intervals;
                (0..=m)
                    .map(|i| TAU * a * (bb / a).powf(i as f64 / m as f64))
                    .collect()
            }
            None => vec![TAU * r.cross_error_at_hz],
        };
        Self {
            grid_ln: grid.iter().map(|w| w.ln()).collect(),
            plants,
            req: &spec.requirements,
            settings,
            objective: spec.objective,
            grid,
            cross_w,
            tighten: Tightening::default(),
            evaluations: 0,
            compensated: spec.compensator.is_some(),
        }
    }

    /// Worst case over the plant set.
    pub(super) fn eval(&mut self, kp: f64, ki: f64, t2: f64) -> Fast {
        super::cancel::point();
        self.evaluations += 1;
        let mut worst: Option<Fast> = None;
        for i in 0..self.plants.len() {
            let (g, kf) = &self.plants[i];
            let rs = RateSensor::new(
                g.clone(),
                LoopParams {
                    k: kp * kf,
                    t1: kp / ki,
                    t2,
                },
            );
            let f = self.eval_one(&rs);
            worst = Some(match worst {
                None => f,
                Some(w) => Fast {
                    stable: w.stable && f.stable,
                    gm_db: w.gm_db.min(f.gm_db),
                    pm_deg: w.pm_deg.min(f.pm_deg),
                    bw_hz: w.bw_hz.min(f.bw_hz),
                    peak_db: w.peak_db.max(f.peak_db),
                    cross_pct: w.cross_pct.max(f.cross_pct),
                    overshoot_pct: w.overshoot_pct.max(f.overshoot_pct),
                },
            });
        }
        worst.expect("the plant set holds the nominal plant")
    }

    fn eval_one(&self, rs: &RateSensor) -> Fast {
        let stable = hurwitz(&rs.characteristic_poly());
        let (mut gm, mut pm) = (f64::INFINITY, f64::INFINITY);
        let mut bw = f64::NAN;
        // Squared magnitudes on the grid (no square roots in the loop).
        let mut peak_sq = 1.0f64;
        let thr_sq = 0.5;
        // (ln ω, L, ln |L|², |main|²) of the previous grid point
        let mut prev: Option<(f64, Complex64, f64, f64)> = None;
        for (&w, &lw) in self.grid.iter().zip(&self.grid_ln) {
            let s = Complex64::new(0.0, w);
            let l = rs.loop_at_a_time(s);
            let a = l.norm_sqr().ln();
            let m = rs.channels(s).main.norm_sqr();
            peak_sq = peak_sq.max(m);
            if let Some((lw0, l0, a0, m0)) = prev {
                if a0.signum() != a.signum() {
                    // secant in ln ω, then the exact value there
                    let x = lw0 + (lw - lw0) * a0 / (a0 - a);
                    let v = rs.loop_at_a_time(Complex64::new(0.0, x.exp()));
                    let ph = (v.arg().to_degrees() + 180.0).rem_euclid(360.0);
                    pm = pm.min(ph.min(360.0 - ph));
                }
                if l0.im.signum() != l.im.signum() && (l0.re < 0.0 || l.re < 0.0) {
                    let x = lw0 + (lw - lw0) * l0.im / (l0.im - l.im);
                    let v = rs.loop_at_a_time(Complex64::new(0.0, x.exp()));
                    if v.re < 0.0 {
                        gm = gm.min((10.0 * v.norm_sqr().log10()).abs());
                    }
                }
                if bw.is_nan() && m0 >= thr_sq && m < thr_sq {
                    // secant on |main| (not its square), as the verifier's -3 dB level
                    let (r0, r1) = (m0.sqrt(), m.sqrt());
                    let thr = thr_sq.sqrt();
                    let x = lw0 + (lw - lw0) * (r0 - thr) / (r0 - r1);
                    bw = x.exp() / TAU;
                }
            }
            prev = Some((lw, l, a, m));
        }
        let peak = peak_sq.sqrt();
        if bw.is_nan() {
            bw = self.grid[self.grid.len() - 1] / TAU;
        }
        let cross = self
            .cross_w
            .iter()
            .map(|&w| rs.channels(Complex64::new(0.0, w)).cross.norm())
            .fold(0.0, f64::max);
        let overshoot = if self.req.overshoot_pct.is_some() && stable {
            verify::simulate_step(rs, None).overshoot_pct
        } else {
            0.0
        };
        Fast {
            stable,
            gm_db: gm,
            pm_deg: pm,
            bw_hz: bw,
            peak_db: 20.0 * peak.log10(),
            cross_pct: 100.0 * cross,
            overshoot_pct: overshoot,
        }
    }

    /// Normalized constraint values g_i >= 0 when met, with the optimizer's back-off.
    pub(super) fn constraints(&self, f: &Fast) -> Vec<(Requirement, f64)> {
        let r = self.req;
        let t = &self.tighten;
        let c = &self.settings.constraints;
        let mut g = Vec::new();
        if let Some(v) = r.gain_margin_db {
            g.push((
                Requirement::GainMarginDb,
                ((f.gm_db.min(v + c.gain_margin_cap_db))
                    - v
                    - c.back_off
                    - t.get(Requirement::GainMarginDb))
                    / c.gain_margin_scale_db,
            ));
        }
        if let Some(v) = r.phase_margin_deg {
            g.push((
                Requirement::PhaseMarginDeg,
                ((f.pm_deg.min(v + c.phase_margin_cap_deg))
                    - v
                    - c.back_off
                    - t.get(Requirement::PhaseMarginDeg))
                    / c.phase_margin_scale_deg,
            ));
        }
        if let Some(v) = r.bandwidth_hz {
            g.push((
                Requirement::BandwidthHz,
                (f.bw_hz / (v * (c.bandwidth_back_off_factor + t.get(Requirement::BandwidthHz))))
                    .ln()
                    / c.bandwidth_scale_ln,
            ));
        }
        if let Some(v) = r.peak_db {
            g.push((
                Requirement::PeakDb,
                (v - c.back_off - t.get(Requirement::PeakDb) - f.peak_db) / c.peak_scale_db,
            ));
        }
        // With a compensator the cross-error requirement is on the compensated outputs,
        // designed after the loop; the loop itself is not held to it.
        if let (Some(v), false) = (r.cross_error_pct, self.compensated) {
            g.push((
                Requirement::CrossErrorPct,
                (v * (c.cross_back_off_factor - t.get(Requirement::CrossErrorPct)) / f.cross_pct)
                    .ln()
                    / c.cross_scale_ln,
            ));
        }
        if let Some(v) = r.overshoot_pct {
            g.push((
                Requirement::OvershootPct,
                (v - c.back_off - t.get(Requirement::OvershootPct) - f.overshoot_pct)
                    / c.overshoot_scale_pct,
            ));
        }
        g
    }

    fn objective(&self, kp: f64, f: &Fast) -> f64 {
        let c = &self.settings.constraints;
        match self.objective {
            Objective::MinCrossError => f.cross_pct.ln(),
            Objective::MaxPhaseMargin => {
                -f.pm_deg.min(c.phase_objective_cap_deg) / c.phase_margin_scale_deg
            }
            Objective::MinGain => kp.ln(),
        }
    }

    /// Merit: objective plus weighted violation; unstable loops are out of the running.
    pub(super) fn merit(&mut self, u: [f64; 2], t2: f64) -> (f64, f64, Vec<(Requirement, f64)>) {
        let (kp, ki) = (u[0].exp(), u[1].exp());
        let f = self.eval(kp, ki, t2);
        let g = self.constraints(&f);
        let obj = self.objective(kp, &f);
        if !f.stable || !obj.is_finite() {
            return (UNSTABLE_MERIT, obj, g);
        }
        let viol: f64 = g.iter().map(|(_, v)| (-v).max(0.0)).sum();
        (
            obj + self.settings.constraints.violation_weight * viol,
            obj,
            g,
        )
    }
}

/// Merit of an unstable loop (or one whose objective is not finite): above any merit a
/// stable loop reaches, and the SLP's marker of a point it must not step to.
pub(super) const UNSTABLE_MERIT: f64 = 1e6;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hurwitz_by_hand() {
        // (s+1)(s+2)(s+3): stable; s^3 + s^2 + s + 10: Routh 1·1 < 10 -> unstable.
        let p = Poly::from_descending(&[1.0, 6.0, 11.0, 6.0]);
        assert!(hurwitz(&p));
        assert!(!hurwitz(&Poly::from_descending(&[1.0, 1.0, 1.0, 10.0])));
        assert!(hurwitz(&Poly::from_descending(&[1.0, 1.0, 1.0, 0.9])));
        assert!(!hurwitz(&Poly::from_descending(&[1.0, -1.0, 1.0])));
    }
}
