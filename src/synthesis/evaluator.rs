//! The optimizer's own gridded evaluator (not the verifier): worst-case figures of a
//! candidate loop over the plant set on a frequency grid, the requirements as normalized
//! constraints g >= 0, and the merit (objective plus weighted violation) the SLP descends.
//! The per-point arithmetic is in `frequency` (one Q value per grid point, every loop form
//! from it, lag factors kept per T2), the step overshoot in `step_fast`, the constraints in
//! `constraints`. Only the figures the spec asks for are computed.

use super::frequency::{self, Gains, Needs, PlantPoint, Shape};
use super::root_figures::RootFigures;
use super::settings::Settings;
use super::sweep_memo::SweepMemo;
use crate::spec::{Objective, Requirement, Requirements, Spec};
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

/// One plant of the set with its grid factors.
#[derive(Clone)]
pub(super) struct PlantGrid {
    pub(super) a: f64,
    pub(super) h: f64,
    /// Factor on K.
    pub(super) kf: f64,
    /// Plant-only factors on the grid.
    pub(super) pts: Vec<PlantPoint>,
    /// ... at the cross-error frequencies.
    pub(super) cross: Vec<PlantPoint>,
}

/// The optimizer's own gridded evaluator (not the verifier).
#[derive(Clone)]
pub(super) struct Evaluator<'a> {
    /// The plant set (`verify::robust::plant_set`: the nominal plant alone without
    /// tolerances) with its grid factors.
    pub(super) plant_grids: Vec<PlantGrid>,
    pub(super) req: &'a Requirements,
    /// The tunables of the grids, the constraints and the merit.
    pub(super) settings: &'a Settings,
    pub(super) objective: Objective,
    /// rad/s, ascending.
    pub(super) grid: Vec<f64>,
    /// rad/s: frequencies of the cross-error requirement (one, or a band grid).
    pub(super) cross_w: Vec<f64>,
    /// Per-requirement tightening learnt from the verifier.
    pub(super) tighten: Tightening,
    pub(super) evaluations: usize,
    /// A compensator will be designed: the cross requirement is not the loop's.
    pub(super) compensated: bool,
    /// The figures the spec asks for beyond the loop-at-a-time ones.
    needs: Needs,
    /// What the structure fixes of Q besides K, T1 and T2.
    pub(super) shape: Shape,
    /// T2 of the lag factors below (NaN: none yet).
    pub(super) lag_t2: f64,
    /// 1/(1 + jT2ω)² and that over jω on the grid, and at the cross frequencies.
    pub(super) lag: Vec<[Complex64; 2]>,
    pub(super) cross_lag: Vec<[Complex64; 2]>,
    /// The lag factors of the last few other T2 values (T2 bits, grid, cross), oldest
    /// first: the basin scan cycles through its T2 axis at every point.
    pub(super) lag_store: Vec<(u64, LagFactors, LagFactors)>,
    /// The last characteristic roots per plant: warm starts of the next evaluation's.
    warm: Vec<super::warm_roots::WarmRoots>,
    /// Whether evaluations start from the last ones' roots (`warm`). Off for the basin
    /// scan: its points are far apart (warm starts rarely converge), three quarters are
    /// unstable (no roots needed then), and without state its points are independent.
    warm_starts: bool,
    /// Constraints at the user's limits, without the back-offs (`polish`).
    pub(super) at_limits: bool,
    /// The last sweeps' figures (`eval` only: its points may repeat).
    memo: SweepMemo,
}

/// Gridded figures of one candidate (worst case over the plant set in `eval`).
#[derive(Debug, Clone, Copy)]
pub(super) struct Fast {
    pub(super) stable: bool,
    pub(super) gm_db: f64,
    pub(super) pm_deg: f64,
    pub(super) bw_hz: f64,
    pub(super) peak_db: f64,
    pub(super) cross_pct: f64,
    pub(super) overshoot_pct: f64,
    /// Settling time of the main step to the spec's band, s (infinite: not settled).
    pub(super) settling_s: f64,
    /// Simultaneous margins of the complex loop over ±ω (infinite: no crossing).
    pub(super) sim_gm_db: f64,
    pub(super) sim_pm_deg: f64,
    /// Balanced disk margin as gain (infinite when α >= 2) and phase margins.
    pub(super) disk_gm_db: f64,
    pub(super) disk_pm_deg: f64,
    /// Grid maxima over ±ω of |1/(1 + L_c)| and |L_c/(1 + L_c)|, dB.
    pub(super) sensitivity_peak_db: f64,
    pub(super) complementary_peak_db: f64,
    /// Least damping −Re p/|p| and decay rate −max Re p (1/s) of the closed-loop poles.
    pub(super) min_damping: f64,
    pub(super) decay_per_s: f64,
}

impl Fast {
    /// An unstable loop: no figure computed (NaN).
    fn unstable() -> Fast {
        let x = f64::NAN;
        Fast {
            stable: false,
            gm_db: x,
            pm_deg: x,
            bw_hz: x,
            peak_db: x,
            cross_pct: x,
            overshoot_pct: x,
            settling_s: x,
            sim_gm_db: x,
            sim_pm_deg: x,
            disk_gm_db: x,
            disk_pm_deg: x,
            sensitivity_peak_db: x,
            complementary_peak_db: x,
            min_damping: x,
            decay_per_s: x,
        }
    }

    /// The gridded figure of a requirement (`Stable`: the decay rate, > 0 when stable).
    pub(super) fn figure(&self, r: Requirement) -> f64 {
        match r {
            Requirement::Stable | Requirement::MinDecayRatePerS => self.decay_per_s,
            Requirement::BandwidthHz => self.bw_hz,
            Requirement::GainMarginDb => self.gm_db,
            Requirement::PhaseMarginDeg => self.pm_deg,
            Requirement::CrossErrorPct => self.cross_pct,
            Requirement::PeakDb => self.peak_db,
            Requirement::OvershootPct => self.overshoot_pct,
            Requirement::SimultaneousGainMarginDb => self.sim_gm_db,
            Requirement::SimultaneousPhaseMarginDeg => self.sim_pm_deg,
            Requirement::DiskMarginDb => self.disk_gm_db,
            Requirement::DiskMarginDeg => self.disk_pm_deg,
            Requirement::SensitivityPeakDb => self.sensitivity_peak_db,
            Requirement::ComplementaryPeakDb => self.complementary_peak_db,
            Requirement::MinDamping => self.min_damping,
            Requirement::SettlingTimeS => self.settling_s,
            // Verified only (`Gridded::None`): no gridded figure.
            Requirement::RateNoiseDpsRms | Requirement::RateRangeDps => f64::NAN,
        }
    }

    /// The worse of two candidates' figures, figure by figure.
    fn worst(self, f: Fast) -> Fast {
        Fast {
            stable: self.stable && f.stable,
            gm_db: self.gm_db.min(f.gm_db),
            pm_deg: self.pm_deg.min(f.pm_deg),
            bw_hz: self.bw_hz.min(f.bw_hz),
            peak_db: self.peak_db.max(f.peak_db),
            cross_pct: self.cross_pct.max(f.cross_pct),
            overshoot_pct: self.overshoot_pct.max(f.overshoot_pct),
            settling_s: self.settling_s.max(f.settling_s),
            sim_gm_db: self.sim_gm_db.min(f.sim_gm_db),
            sim_pm_deg: self.sim_pm_deg.min(f.sim_pm_deg),
            disk_gm_db: self.disk_gm_db.min(f.disk_gm_db),
            disk_pm_deg: self.disk_pm_deg.min(f.disk_pm_deg),
            sensitivity_peak_db: self.sensitivity_peak_db.max(f.sensitivity_peak_db),
            complementary_peak_db: self.complementary_peak_db.max(f.complementary_peak_db),
            min_damping: self.min_damping.min(f.min_damping),
            decay_per_s: self.decay_per_s.min(f.decay_per_s),
        }
    }
}

/// Routh–Hurwitz test on the frequency-scaled real polynomial of ascending coefficients
/// (degree at most 15), without allocation: all roots in the open LHP.
pub(super) fn hurwitz_ascending(c: &[f64]) -> bool {
    // trailing zero coefficients are no degree
    let c = &c[..c.iter().rposition(|&x| x != 0.0).map_or(1, |i| i + 1)];
    let n = c.len() - 1;
    if c.iter().any(|x| !x.is_finite()) || n == 0 {
        return n == 0;
    }
    let scale = (c[0].abs() / c[n].abs()).powf(1.0 / n as f64);
    // descending, scaled, monic
    let mut d = [0.0; 16];
    for (k, i) in (0..=n).rev().enumerate() {
        d[k] = c[i] * scale.powi(i as i32 - n as i32) / c[n];
    }
    if d[..=n].iter().any(|&x| x <= 0.0) {
        return false;
    }
    // Routh rows r0 (even), r1 (odd) as fixed arrays with lengths.
    let (mut r0, mut r1) = ([0.0; 9], [0.0; 9]);
    let (mut l0, mut l1) = (0, 0);
    for (k, &x) in d[..=n].iter().enumerate() {
        if k % 2 == 0 {
            r0[l0] = x;
            l0 += 1;
        } else {
            r1[l1] = x;
            l1 += 1;
        }
    }
    for _ in 0..n {
        if l1 == 0 {
            break;
        }
        let piv = r1[0];
        if !(piv > 0.0) {
            return false;
        }
        let mut next = [0.0; 9];
        let ln = l0.saturating_sub(1);
        for i in 0..ln {
            let b = if i + 1 < l1 { r1[i + 1] } else { 0.0 };
            next[i] = r0[i + 1] - r0[0] / piv * b;
        }
        r0 = r1;
        l0 = l1;
        r1 = next;
        l1 = ln;
        while l1 > 1 && r1[l1 - 1] == 0.0 {
            l1 -= 1;
        }
        if l1 == 1 && r1[0] == 0.0 {
            return false;
        }
    }
    true
}

impl<'a> Evaluator<'a> {
    pub(super) fn new(
        spec: &'a Spec,
        settings: &'a Settings,
        points_per_decade: f64,
        shape: Shape,
    ) -> Self {
        let gs = &settings.grid;
        let g = &spec.gyro;
        let b = &spec.search;
        let plants = plant_set(g, spec.tolerances.as_ref());
        let nut = g.h / g.a;
        let lo = gs.low_factor
            * (1.0 / b.range("T1").expect("T1")[1])
                .min(b.k[0] / g.h)
                .min(1.0);
        let hi = gs.high_factor
            * (1.0 / b.range("T2").expect("T2")[0])
                .max(nut)
                .max(b.k[1] / g.h)
                .max(shape.corner_rad_s());
        let dec = (hi / lo).log10();
        let n = (dec * points_per_decade).ceil() as usize + 1;
        // (ω, in the nutation cluster)
        let mut grid: Vec<(f64, bool)> = (0..n)
            .map(|i| (lo * 10f64.powf(dec * i as f64 / (n - 1) as f64), false))
            .collect();
        // The nutation resonance is narrow: cluster points within ±10 % of each plant's H/A,
        // as many more as the log grid has when a refinement densifies it (the peaks of S,
        // T and the disk margin's (S - T)/2 sit there).
        let n_side = (gs.nutation_points_per_side as f64 * points_per_decade / gs.points_per_decade)
            .round() as i32;
        for (pg, _) in &plants {
            let nut = pg.h / pg.a;
            for k in -n_side..=n_side {
                let w = nut * (1.0 + k as f64 * gs.nutation_halfwidth / n_side as f64);
                grid.push((w, true));
            }
        }
        for f in [
            spec.requirements.limit(Requirement::BandwidthHz),
            Some(spec.requirements.cross_error_at_hz),
        ]
        .into_iter()
        .flatten()
        {
            grid.push((TAU * f, false));
        }
        grid.sort_by(|x, y| x.0.total_cmp(&y.0));
        grid.dedup_by(|x, y| x.0 == y.0);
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
        let plant_grids = plants
            .iter()
            .map(|(pg, kf)| PlantGrid {
                a: pg.a,
                h: pg.h,
                kf: *kf,
                pts: grid
                    .iter()
                    .map(|&(w, c)| PlantPoint::new(pg.a, pg.h, w, c))
                    .collect(),
                cross: cross_w
                    .iter()
                    .map(|&w| PlantPoint::new(pg.a, pg.h, w, false))
                    .collect(),
            })
            .collect();
        let needs = needs_of(r);
        Self {
            plant_grids,
            req: &spec.requirements,
            settings,
            objective: spec.objective,
            grid: grid.iter().map(|x| x.0).collect(),
            cross_w,
            tighten: Tightening::default(),
            evaluations: 0,
            compensated: spec.compensator.is_some(),
            needs,
            shape,
            lag_t2: f64::NAN,
            lag: Vec::new(),
            cross_lag: Vec::new(),
            lag_store: Vec::new(),
            warm: Vec::new(),
            warm_starts: true,
            at_limits: false,
            memo: SweepMemo::default(),
        }
    }

    /// This evaluator with cold root starts at every evaluation (see `warm_starts`).
    pub(super) fn without_warm_starts(self) -> Self {
        Self {
            warm_starts: false,
            ..self
        }
    }

    /// This evaluator with its constraints at the user's limits: no back-off (the
    /// settings' nor the rows') and no tightening learnt from the verifier.
    pub(super) fn at_limits(self) -> Self {
        Self {
            at_limits: true,
            tighten: Tightening::default(),
            ..self
        }
    }

    /// The evaluations carry warm root starts from one to the next (damping, decay or
    /// overshoot asked for): then the sequence of evaluations reaches the last digits.
    pub(super) fn carries_warm_state(&self) -> bool {
        self.needs.roots && self.warm_starts
    }

    /// Make the lag factors those of `t2`: from the store when it holds them (the same
    /// values, computed once), else computed; the current ones go to the store.
    fn switch_lag(&mut self, t2: f64) {
        if !self.lag_t2.is_nan() {
            let lag = std::mem::take(&mut self.lag);
            let cross = std::mem::take(&mut self.cross_lag);
            self.lag_store.push((self.lag_t2.to_bits(), lag, cross));
            if self.lag_store.len() > LAG_TABLES {
                self.lag_store.remove(0);
            }
        }
        let bits = t2.to_bits();
        if let Some(i) = self.lag_store.iter().position(|e| e.0 == bits) {
            let (_, lag, cross) = self.lag_store.remove(i);
            self.lag = lag;
            self.cross_lag = cross;
        } else {
            (self.lag, self.cross_lag) = self.lag_tables(t2);
        }
        self.lag_t2 = t2;
    }

    /// The lag factors of `t2` on the grid and at the cross frequencies.
    pub(super) fn lag_tables(&self, t2: f64) -> (LagFactors, LagFactors) {
        let table = |ws: &[f64]| ws.iter().map(|&w| self.shape.factors(t2, w)).collect();
        (table(&self.grid), table(&self.cross_w))
    }

    /// Worst case over the plant set.
    pub(super) fn eval(&mut self, kp: f64, ki: f64, t2: f64) -> Fast {
        super::cancel::point();
        self.evaluations += 1;
        if self.lag_t2.to_bits() != t2.to_bits() {
            self.switch_lag(t2);
        }
        let mut warm = std::mem::take(&mut self.warm);
        if !self.warm_starts {
            warm.clear();
        }
        warm.resize_with(self.plant_grids.len(), Default::default);
        let mut memo = std::mem::take(&mut self.memo);
        let lag = [&self.lag[..], &self.cross_lag[..]];
        let f = self.worst_case([kp, ki, t2], lag, &mut warm, Some(&mut memo));
        self.warm = warm;
        self.memo = memo;
        f
    }

    /// Worst case over the plant set at (kp, ki, T2) with the lag factors of T2 (on the
    /// grid, at the cross frequencies) and the warm roots per plant; no count. With a
    /// `memo`, a plant's sweep kept there is not done again, and a new one is kept.
    pub(super) fn worst_case(
        &self,
        x: [f64; 3],
        lag: [&[[Complex64; 2]]; 2],
        warm: &mut [super::warm_roots::WarmRoots],
        mut memo: Option<&mut SweepMemo>,
    ) -> Fast {
        let [kp, ki, t2] = x;
        let mut worst: Option<Fast> = None;
        let plants = self.plant_grids.iter().zip(warm.iter_mut());
        for (i, (pg, wr)) in plants.enumerate() {
            let g = Gains {
                kpk: kp * pg.kf,
                kik: ki * pg.kf,
                t2,
                shape: self.shape,
            };
            // Once a plant is unstable the worst case is unstable, whose figures no one
            // reads: the later plants only keep their warm roots in step.
            let f = if worst.is_some_and(|w| !w.stable) {
                self.unstable_one(pg, &g, wr)
            } else {
                let key = SweepMemo::key(x, i);
                let known = memo.as_deref().and_then(|m| m.get(key));
                let f = self.eval_one(pg, &g, lag, wr, known);
                if let (None, Some(m), true) = (known, memo.as_deref_mut(), f.stable) {
                    m.put(key, f);
                }
                f
            };
            worst = Some(match worst {
                None => f,
                Some(w) => w.worst(f),
            });
        }
        worst.expect("the plant set holds the nominal plant")
    }

    /// An unstable plant's figures: none computed (NaN; every reader of `Fast` checks
    /// `stable` first: the merit is `UNSTABLE_MERIT`, the search never steps there), only
    /// the warm roots kept in step when the spec needs roots, so that the sequence of
    /// root computations, and with it every later evaluation's last digits, is unchanged.
    /// Three quarters of the basin scan's points are unstable: their sweep was its cost.
    fn unstable_one(
        &self,
        pg: &PlantGrid,
        g: &Gains,
        warm: &mut super::warm_roots::WarmRoots,
    ) -> Fast {
        if self.carries_warm_state() {
            let cp = frequency::char_poly((pg.a, pg.h), g);
            let n = cp.iter().rposition(|&x| x != 0.0).map_or(0, |i| i + 1);
            warm.roots(&frequency::char_factor((pg.a, pg.h), g), &cp[..n]);
        }
        Fast::unstable()
    }

    /// One plant's figures: its frequency sweep and, when the spec needs them, its pole
    /// figures, which read the characteristic polynomial only. Inside rayon's pool the two
    /// run at once (`rayon::join`): the same computations, so the same values, with the
    /// pole figures on the pool's other thread whenever it is idle (a basin's local solve
    /// is one chain of evaluations). Outside the pool, one after the other (a join from
    /// there is a round trip to the pool).
    ///
    /// `known`: this plant's figures at this point from an earlier evaluation (its sweep
    /// then), whose pole figures alone are computed again.
    fn eval_one(
        &self,
        pg: &PlantGrid,
        g: &Gains,
        lag: [&[[Complex64; 2]]; 2],
        warm: &mut super::warm_roots::WarmRoots,
        known: Option<Fast>,
    ) -> Fast {
        let cp = frequency::char_poly((pg.a, pg.h), g);
        if !hurwitz_ascending(&cp) {
            return self.unstable_one(pg, g, warm);
        }
        let sweep = || self.swept(pg, g, lag);
        let poles = || {
            self.needs.roots.then(|| {
                let warm = self.warm_starts.then_some(warm);
                RootFigures::of(pg, g, &cp, self.needs, &self.settings.step, warm)
            })
        };
        let (mut f, poles) = if let Some(f) = known {
            (f, poles())
        } else if self.needs.roots && rayon::current_thread_index().is_some() {
            rayon::join(sweep, poles)
        } else {
            (sweep(), poles())
        };
        if let Some(p) = poles {
            f.min_damping = p.min_damping;
            f.decay_per_s = p.decay_per_s;
            f.overshoot_pct = p.overshoot_pct;
            f.settling_s = p.settling_s;
        }
        f
    }

    /// The figures of a stable plant's frequency sweep (the pole figures at their values
    /// without roots: none asked for).
    fn swept(&self, pg: &PlantGrid, g: &Gains, lag: [&[[Complex64; 2]]; 2]) -> Fast {
        let pl = (pg.a, pg.h);
        let sw = frequency::sweep(pl, &pg.pts, lag[0], g, self.needs);
        let bw = if sw.bw_rad_s.is_nan() {
            self.grid[self.grid.len() - 1] / TAU
        } else {
            sw.bw_rad_s / TAU
        };
        let cross = pg
            .cross
            .iter()
            .zip(lag[1])
            .map(|(pt, lag)| frequency::cross_abs(pl, pt, lag, g))
            .fold(0.0, f64::max);
        // Balanced disk margin from the peak of |(1 - L)/(2(1 + L))|.
        let alpha = if sw.disk_peak_sq > 0.0 {
            1.0 / sw.disk_peak_sq.sqrt()
        } else {
            0.0
        };
        let (disk_gm, disk_pm) = crate::verify::DiskMargin::margins_of_alpha(alpha);
        Fast {
            stable: true,
            gm_db: sw.gm_db,
            pm_deg: sw.pm_deg,
            bw_hz: bw,
            peak_db: 10.0 * sw.peak_sq.log10(),
            cross_pct: 100.0 * cross,
            overshoot_pct: 0.0,
            settling_s: 0.0,
            sim_gm_db: sw.sim_gm_db,
            sim_pm_deg: sw.sim_pm_deg,
            disk_gm_db: disk_gm.unwrap_or(f64::INFINITY),
            disk_pm_deg: disk_pm,
            sensitivity_peak_db: 10.0 * sw.s_peak_sq.log10(),
            complementary_peak_db: 10.0 * sw.t_peak_sq.log10(),
            min_damping: f64::INFINITY,
            decay_per_s: f64::INFINITY,
        }
    }

    /// Normalized constraint values g_i >= 0 when met, with the optimizer's back-off: each
    /// stated requirement's row (`Row::gridded`, `Row::scale`) on its gridded figure.
    pub(super) fn constraints(&self, f: &Fast) -> Vec<(Requirement, f64)> {
        let r = self.req;
        let back_off = if self.at_limits {
            0.0
        } else {
            self.settings.constraints.back_off
        };
        r.stated()
            .filter_map(|(req, v)| {
                // With a compensator the cross-error requirement is on the compensated
                // outputs, designed after the loop; the loop itself is not held to it.
                // A decay-rate limit of 0 is stability itself: no constraint beyond it.
                let skip = (req == Requirement::CrossErrorPct && self.compensated)
                    || (req == Requirement::MinDecayRatePerS && v <= 0.0);
                if skip {
                    return None;
                }
                let row = req.row();
                let gridded = if self.at_limits {
                    row.gridded.without_back_off()
                } else {
                    row.gridded
                };
                let g = gridded.constraint(
                    f.figure(req),
                    v,
                    self.tighten.get(req),
                    back_off,
                    row.scale,
                )?;
                Some((req, g))
            })
            .collect()
    }

    fn objective(&self, kp: f64, f: &Fast) -> f64 {
        let c = &self.settings.constraints;
        match self.objective {
            Objective::MinCrossError => f.cross_pct.ln(),
            Objective::MaxPhaseMargin => {
                let scale = Requirement::PhaseMarginDeg.row().scale;
                -f.pm_deg.min(c.phase_objective_cap_deg) / scale
            }
            Objective::MinGain => kp.ln(),
        }
    }

    /// Merit: objective plus weighted violation; unstable loops are out of the running.
    pub(super) fn merit(&mut self, u: [f64; 2], t2: f64) -> Merit {
        let (kp, ki) = (u[0].exp(), u[1].exp());
        let f = self.eval(kp, ki, t2);
        self.merit_of(kp, &f)
    }

    /// The merit of the figures `f` of a loop of gain kp.
    pub(super) fn merit_of(&self, kp: f64, f: &Fast) -> Merit {
        let f = *f;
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

/// The figures the requirements `r` need beyond the loop-at-a-time ones.
pub(super) fn needs_of(r: &Requirements) -> Needs {
    use Requirement as R;
    let has = |q: R| r.limit(q).is_some();
    let simultaneous = has(R::SimultaneousGainMarginDb) || has(R::SimultaneousPhaseMarginDeg);
    Needs {
        complex: simultaneous
            || [
                R::DiskMarginDb,
                R::DiskMarginDeg,
                R::SensitivityPeakDb,
                R::ComplementaryPeakDb,
            ]
            .into_iter()
            .any(has),
        simultaneous,
        roots: has(R::MinDamping)
            || has(R::MinDecayRatePerS)
            || has(R::OvershootPct)
            || has(R::SettlingTimeS),
        overshoot: has(R::OvershootPct),
        settling_band: has(R::SettlingTimeS).then_some(r.settling_band_pct / 100.0),
    }
}

/// A merit, the objective, and the normalized constraints (`Evaluator::merit`).
pub(super) type Merit = (f64, f64, Vec<(Requirement, f64)>);

/// Lag factors 1/(1 + jT2ω)² and that over jω, per frequency.
pub(super) type LagFactors = Vec<[Complex64; 2]>;

/// T2 values whose lag factors the evaluator keeps besides the current one (the basin
/// scan's T2 axis has 7 points by default).
const LAG_TABLES: usize = 8;

/// Merit of an unstable loop (or one whose objective is not finite): above any merit a
/// stable loop reaches, and the SLP's marker of a point it must not step to.
pub(super) const UNSTABLE_MERIT: f64 = 1e6;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hurwitz_by_hand() {
        // (s+1)(s+2)(s+3): stable; s^3 + s^2 + s + 10: Routh 1·1 < 10 -> unstable.
        let hurwitz =
            |d: &[f64]| hurwitz_ascending(crate::util::poly::Poly::from_descending(d).ascending());
        assert!(hurwitz(&[1.0, 6.0, 11.0, 6.0]));
        assert!(!hurwitz(&[1.0, 1.0, 1.0, 10.0]));
        assert!(hurwitz(&[1.0, 1.0, 1.0, 0.9]));
        assert!(!hurwitz(&[1.0, -1.0, 1.0]));
    }
}
