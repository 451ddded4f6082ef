//! Decoupling compensator design: `x_c = x + C·y`, `y_c = y - C·x`.
//!
//! With the basis chosen here, C(s) = Σ β_k (τs)^k / (τs + 1)^n, the compensated cross
//! channel `cross - C·main` and the main-channel change `C·cross` are affine in the
//! numerator coefficients β, so for a fixed τ the design is an SOCP:
//!
//!   minimize t  subject to, at every design frequency of the band and for every plant,
//!     |cross - C·main| <= t                         (worst compensated cross error)
//!     |C·cross| <= tol · |main|                       (main channel within tolerance)
//!   and at every frequency above the band          |C(jω)| <= 10^(max_gain_db/20).
//!
//! Why this basis: the denominator (τs + 1)^n is stable by construction and deg num <= n
//! keeps C proper, so no design can be unstable or improper; the coefficients of (τs)^k
//! are all of the order of |C| in the band, which keeps the SOCP well scaled. The leading
//! term of the cross channel is about (A/H)·s (DESIGN.md), which β_1 ≈ A/(Hτ) captures; the
//! higher terms fit the loop's own phase and magnitude through the band. τ, the one
//! non-convex parameter, is searched by Brent's method (argmin) after a log scan.
//!
//! On a sampled loop the compensator runs in z, mapped by the loop's discretization, on
//! the measured-rate samples (`verify::sampled`). Tustin (prewarped or not) and the
//! zero-order hold are linear maps of C, so C(z) = Σ β_k b_k(z) with b_k the mapped basis
//! functions, and the design is the same SOCP with the sampled loop's outputs and b_k on
//! the unit circle up to Nyquist. The matched map places C's zeros, which move with β: it
//! is not linear, and no compensator is designed for it.

use crate::model::unit::{Axis, UnitLoop};
use crate::model::{Channels, Compensator, RateSensor};
use crate::spec::CompensatorSpec;
use crate::util::conic::{self, Cone, ConicLimits, Triplets};
use crate::util::poly::Poly;
use crate::verify::sampled::{SampledCompensator, SampledLoop};
use num_complex::Complex64;
use std::f64::consts::PI;

/// A designed compensator and the design's own account of it.
#[derive(Debug, Clone, PartialEq)]
pub struct CompensatorDesign {
    pub c: Compensator,
    /// τ of the denominator (τs + 1)^n, s.
    pub tau_s: f64,
    /// Worst compensated cross error on the design grid over all plants, percent.
    pub design_worst_pct: f64,
    /// SOCPs solved by Clarabel.
    pub convex_solves: usize,
}

/// The tunables of the compensator search.
#[derive(Debug, Clone, PartialEq)]
pub struct CompensatorSettings {
    /// Log-spaced design frequencies in the band (60).
    pub band_points: usize,
    /// Log intervals of the high-frequency grid where |C| is bounded (40).
    pub high_intervals: usize,
    /// Decades above the band edge the high-frequency grid covers (4).
    pub high_decades: f64,
    /// τ scan from 1/(2π · this · band top) (10⁴: a pole far above the band)...
    pub tau_fast_factor: f64,
    /// ... to 1/(2π · this · band top) (0.1: a pole a decade below the band top).
    pub tau_slow_factor: f64,
    /// Points of the log scan of τ (13).
    pub tau_scan_points: usize,
    /// Brent's relative tolerance eps in ln τ (1e-3).
    pub brent_eps: f64,
    /// Brent's absolute tolerance t in ln τ (1e-5).
    pub brent_t: f64,
    /// Brent's iteration limit (20).
    pub brent_max_iters: u64,
    /// Clarabel's limits for one SOCP (200 iterations, Clarabel's own default, and its
    /// default tolerances).
    pub socp_limits: ConicLimits,
}

impl Default for CompensatorSettings {
    fn default() -> Self {
        Self {
            band_points: 60,
            high_intervals: 40,
            high_decades: 4.0,
            tau_fast_factor: 1e4,
            tau_slow_factor: 0.1,
            tau_scan_points: 13,
            brent_eps: 1e-3,
            brent_t: 1e-5,
            brent_max_iters: 20,
            socp_limits: ConicLimits::with_max_iter(200),
        }
    }
}

/// Design frequencies of the band, rad/s (log-spaced; a band from 0 starts at hi/1000).
fn band_grid(spec: &CompensatorSpec, n: usize) -> Vec<f64> {
    let hi = spec.band_hz[1];
    let lo = spec.band_hz[0].max(hi * 1e-3);
    (0..n)
        .map(|i| 2.0 * PI * lo * (hi / lo).powf(i as f64 / (n - 1) as f64))
        .collect()
}

/// Frequencies above the band where |C| is bounded, rad/s: from the band edge to
/// 10^decades times it, `n` log intervals.
fn high_grid(spec: &CompensatorSpec, n: usize, decades: f64) -> Vec<f64> {
    let hi = spec.band_hz[1];
    (0..=n)
        .map(|i| 2.0 * PI * hi * 10f64.powf(decades * i as f64 / n as f64))
        .collect()
}

/// C(s) = Σ β_k (τs)^k / (τs + 1)^n as num/den in descending powers of s.
pub fn from_basis(beta: &[f64], tau: f64) -> Compensator {
    let n = beta.len() - 1;
    let num_asc: Vec<f64> = beta
        .iter()
        .enumerate()
        .map(|(k, b)| b * tau.powi(k as i32))
        .collect();
    let mut den = Poly::from_ascending(&[1.0]);
    for _ in 0..n {
        den = den.mul(&Poly::from_ascending(&[1.0, tau]));
    }
    let mut num = Poly::from_ascending(&num_asc).descending();
    // Keep num's length n + 1 so that the coefficient lists line up with den's.
    while num.len() < n + 1 {
        num.insert(0, 0.0);
    }
    Compensator {
        num,
        den: den.descending(),
    }
}

/// Why a compensator cannot be written to a design file: a coefficient that is not finite,
/// or nonzero and outside [`crate::spec::ranges::COEFFICIENT`] in magnitude (the rule of
/// the design-file reader). `None`: usable. Its denominator (τs + 1)^n is stable and
/// deg num <= deg den by construction.
pub fn unusable(c: &Compensator) -> Option<UnusableCoefficient> {
    let r = crate::spec::ranges::COEFFICIENT;
    for (list, coefficients) in [("num", &c.num), ("den", &c.den)] {
        if let Some((index, &value)) = coefficients
            .iter()
            .enumerate()
            .find(|(_, x)| !x.is_finite() || (**x != 0.0 && !(r.lo..=r.hi).contains(&x.abs())))
        {
            return Some(UnusableCoefficient { list, index, value });
        }
    }
    None
}

/// A coefficient of a compensator that a design file cannot hold ([`unusable`]).
#[derive(Debug, Clone, PartialEq)]
pub struct UnusableCoefficient {
    /// `num` or `den`.
    pub list: &'static str,
    /// Index in the list, from 0.
    pub index: usize,
    pub value: f64,
}

impl std::fmt::Display for UnusableCoefficient {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let r = crate::spec::ranges::COEFFICIENT;
        write!(
            f,
            "{} coefficient {} is {}, outside the range a design file can hold (nonzero \
             coefficients {:e} to {:e} in magnitude)",
            self.list,
            self.index + 1,
            crate::util::fmt::sig(self.value, 4),
            r.lo,
            r.hi
        )
    }
}

/// Why no compensator was designed.
#[derive(Debug, Clone, PartialEq)]
pub enum CompensatorError {
    /// The SOCP is infeasible or failed at every τ of the scan.
    Infeasible,
    /// At every τ searched the best compensator was unusable; the last one, at `tau_s`.
    Unusable {
        tau_s: f64,
        why: UnusableCoefficient,
    },
    /// The sampled loop's discretization does not map C linearly (matched).
    NotLinearMap,
    /// The sampled loop, or the compensator's map to z, cannot be built.
    NoSampledLoop(crate::model::lti::LtiError),
}

impl std::fmt::Display for CompensatorError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Infeasible => f.write_str(
                "no compensator: the SOCP is infeasible or failed at every τ of the scan",
            ),
            Self::Unusable { tau_s, why } => write!(
                f,
                "no compensator a design file can hold: at every τ searched the best one was \
                 unusable (last, at τ = {} s: {why})",
                crate::util::fmt::sig(*tau_s, 4)
            ),
            Self::NotLinearMap => f.write_str(
                "no compensator is designed for a loop discretized by `matched` (its map of \
                 C is not linear in C's coefficients): use tustin, tustin_prewarp or zoh",
            ),
            Self::NoSampledLoop(e) => {
                write!(f, "no compensator: the sampled loop cannot be built: {e}")
            }
        }
    }
}

impl std::error::Error for CompensatorError {}

/// A plant as the SOCP sees it: one or more response sets (main, cross), each of which
/// must satisfy the cross-error and main-tolerance constraints.
#[derive(Debug, Clone, Copy)]
pub enum Plant<'a> {
    /// The symmetric model: one set (a rate about x; about y it is the same up to signs).
    Symmetric(&'a RateSensor),
    /// A unit's asymmetric 2×2 loop: two sets, a rate about x and a rate about y.
    Unit(&'a UnitLoop),
    /// The sampled loop (one set): its outputs at z = e^(jωTs), ω = Im s <= Nyquist.
    Sampled(&'a SampledLoop),
}

impl Plant<'_> {
    /// Number of response sets.
    pub fn sets(&self) -> usize {
        match self {
            Plant::Symmetric(_) | Plant::Sampled(_) => 1,
            Plant::Unit(_) => 2,
        }
    }
    /// Response set `k` at s, in the SOCP's form: compensated cross = cross − C·main and
    /// main change = C·cross (up to a sign). For a rate about y, x_c = x + C·y gives the
    /// compensated cross output cross_y + C·main_y = −((−cross_y) − C·main_y) and
    /// y_c = y − C·x the main change −C·cross_y: the set is (main_y, −cross_y).
    pub fn response(&self, k: usize, s: Complex64) -> Channels {
        match self {
            Plant::Symmetric(rs) => rs.channels(s),
            Plant::Sampled(l) => {
                let p = l.at(s.im);
                Channels {
                    main: p.main,
                    cross: p.cross,
                }
            }
            Plant::Unit(ul) if k == 0 => ul.channels(Axis::X, s),
            Plant::Unit(ul) => {
                let c = ul.channels(Axis::Y, s);
                Channels {
                    main: c.main,
                    cross: -c.cross,
                }
            }
        }
    }
}

/// The basis functions b_k of one τ as the outputs see them at ω: (τs)^k/(τs + 1)^n at
/// s = jω, or on the sampled loop `l` the b_k mapped to z by its discretization, at
/// e^(jωTs).
enum Basis<'a> {
    Analog {
        tau: f64,
        n: usize,
    },
    Sampled {
        l: &'a SampledLoop,
        mapped: Vec<SampledCompensator>,
    },
}

impl<'a> Basis<'a> {
    /// The basis of order `n` at `tau` for `plants` (sampled when one of them is; they are
    /// then all of the one sampling).
    fn new(plants: &[Plant<'a>], n: usize, tau: f64) -> Result<Self, CompensatorError> {
        let Some(l) = plants.iter().find_map(|p| match p {
            Plant::Sampled(l) => Some(*l),
            _ => None,
        }) else {
            return Ok(Basis::Analog { tau, n });
        };
        let method = l.sampling.discretization;
        if !method.is_linear() {
            return Err(CompensatorError::NotLinearMap);
        }
        let mapped = (0..=n)
            .map(|k| {
                let mut e = vec![0.0; n + 1];
                e[k] = 1.0;
                SampledCompensator::new(&from_basis(&e, tau), method, l.sample_period_s())
            })
            .collect::<Result<Vec<_>, _>>()
            .map_err(CompensatorError::NoSampledLoop)?;
        Ok(Basis::Sampled { l, mapped })
    }

    /// b_0 .. b_n at ω (rad/s).
    fn at(&self, w: f64) -> Vec<Complex64> {
        match self {
            Basis::Analog { tau, n } => {
                let ts = Complex64::new(0.0, tau * w);
                let den = (ts + 1.0).powi(*n as i32);
                (0..=*n).map(|k| ts.powi(k as i32) / den).collect()
            }
            Basis::Sampled { l, mapped } => {
                let delta = l.delta_of(w);
                mapped.iter().map(|b| b.at(delta)).collect()
            }
        }
    }

    /// The frequencies above the band where |C| is bounded: `high`, and on a sampled
    /// loop only those below Nyquist, then Nyquist itself.
    fn high(&self, high: Vec<f64>) -> Vec<f64> {
        match self {
            Basis::Analog { .. } => high,
            Basis::Sampled { l, .. } => {
                let top = l.nyquist_rad_s();
                let mut v: Vec<f64> = high.into_iter().filter(|&w| w < top).collect();
                v.push(top);
                v
            }
        }
    }
}

/// The SOCP at fixed τ. Returns (β, worst |cross - C main| on the grid in percent).
fn solve_fixed_tau(
    plants: &[Plant],
    spec: &CompensatorSpec,
    tau: f64,
    settings: &CompensatorSettings,
    convex_solves: &mut usize,
) -> Option<(Vec<f64>, f64)> {
    super::cancel::point();
    let n = spec.order;
    let nv = n + 2; // β_0..β_n, t
    let it = n + 1;
    let band = band_grid(spec, settings.band_points);
    let basis_at = Basis::new(plants, n, tau).ok()?;
    let high = basis_at.high(high_grid(
        spec,
        settings.high_intervals,
        settings.high_decades,
    ));
    let g_max = 10f64.powf(spec.max_gain_db / 20.0);
    let tol = spec.main_tolerance_pct / 100.0;
    let (mut ri, mut ci, mut vv, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut cones: Vec<Cone> = Vec::new();
    let mut row = 0usize;
    // One SOC(3): s = b - A x with s0 >= |(s1, s2)|.
    let mut soc =
        |s0: (f64, &[(usize, f64)]), s1: (f64, Vec<(usize, f64)>), s2: (f64, Vec<(usize, f64)>)| {
            for (k, (rhs, entries)) in [(s0.0, s0.1.to_vec()), s1, s2].into_iter().enumerate() {
                for (c, v) in entries {
                    ri.push(row + k);
                    ci.push(c);
                    vv.push(-v);
                }
                b.push(rhs);
            }
            row += 3;
            cones.push(Cone::SecondOrder(3));
        };
    for (p, k) in plants
        .iter()
        .flat_map(|p| (0..p.sets()).map(move |k| (p, k)))
    {
        for &w in &band {
            let ch = p.response(k, Complex64::new(0.0, w));
            let basis = basis_at.at(w);
            // r = cross - Σ β_k basis_k main
            let re: Vec<(usize, f64)> = (0..=n).map(|k| (k, -(basis[k] * ch.main).re)).collect();
            let im: Vec<(usize, f64)> = (0..=n).map(|k| (k, -(basis[k] * ch.main).im)).collect();
            soc((0.0, &[(it, 1.0)]), (ch.cross.re, re), (ch.cross.im, im));
            // |Σ β_k basis_k cross| <= tol |main|
            let re: Vec<(usize, f64)> = (0..=n).map(|k| (k, (basis[k] * ch.cross).re)).collect();
            let im: Vec<(usize, f64)> = (0..=n).map(|k| (k, (basis[k] * ch.cross).im)).collect();
            soc((tol * ch.main.norm(), &[]), (0.0, re), (0.0, im));
        }
    }
    for &w in &high {
        let basis = basis_at.at(w);
        let re: Vec<(usize, f64)> = (0..=n).map(|k| (k, basis[k].re)).collect();
        let im: Vec<(usize, f64)> = (0..=n).map(|k| (k, basis[k].im)).collect();
        soc((g_max, &[]), (0.0, re), (0.0, im));
    }
    // |C(∞)| = |β_n| <= g_max
    soc((g_max, &[]), (0.0, vec![(n, 1.0)]), (0.0, vec![]));
    let a = Triplets {
        nrows: row,
        ncols: nv,
        rows: ri,
        cols: ci,
        vals: vv,
    };
    let mut q = vec![0.0; nv];
    q[it] = 1.0;
    let sol = conic::solve(
        &Triplets::zeros(nv, nv),
        &q,
        &a,
        &b,
        &cones,
        &settings.socp_limits,
    )?;
    *convex_solves += 1;
    if !sol.status.is_solved() {
        return None;
    }
    let x = &sol.x;
    Some((x[..=n].to_vec(), 100.0 * x[it]))
}

/// Design C for a set of plants (the nominal one first), with the default settings.
pub fn design(plants: &[RateSensor], spec: &CompensatorSpec) -> Option<CompensatorDesign> {
    design_with(plants, spec, &CompensatorSettings::default())
}

/// Design C for a set of plants (the nominal one first). τ is scanned over
/// [1/(2π·10⁴·hi), 1/(2π·0.1·hi)] (by default) and refined by Brent's method (argmin).
pub fn design_with(
    plants: &[RateSensor],
    spec: &CompensatorSpec,
    settings: &CompensatorSettings,
) -> Option<CompensatorDesign> {
    design_or_reason(plants, spec, settings).ok()
}

/// [`design_with`], or why there is no compensator. A τ whose solution a design file
/// could not hold ([`unusable`]) counts as a failed solve: the search keeps the best usable
/// design; when there is none, the reason names the last unusable one.
pub fn design_or_reason(
    plants: &[RateSensor],
    spec: &CompensatorSpec,
    settings: &CompensatorSettings,
) -> Result<CompensatorDesign, CompensatorError> {
    let p: Vec<Plant> = plants.iter().map(Plant::Symmetric).collect();
    design_plants_or_reason(&p, spec, settings)
}

/// [`design_or_reason`] for any [`Plant`]s (e.g. a unit's asymmetric loop: both axes).
pub fn design_plants_or_reason(
    plants: &[Plant],
    spec: &CompensatorSpec,
    settings: &CompensatorSettings,
) -> Result<CompensatorDesign, CompensatorError> {
    // A map that is not linear is refused before any solve.
    Basis::new(plants, spec.order, 1.0)?;
    let hi = spec.band_hz[1];
    let (lt_lo, lt_hi) = (
        (1.0 / (2.0 * PI * settings.tau_fast_factor * hi)).ln(),
        (1.0 / (2.0 * PI * settings.tau_slow_factor * hi)).ln(),
    );
    let solves = std::cell::Cell::new(0usize);
    // Best (ln τ, β, worst) over every SOCP solved: no final re-solve needed.
    let best: std::cell::RefCell<Option<(f64, Vec<f64>, f64)>> = std::cell::RefCell::new(None);
    let rejected: std::cell::RefCell<Option<CompensatorError>> = std::cell::RefCell::new(None);
    let eval = |lt: f64| -> f64 {
        let mut c = solves.get();
        let r = solve_fixed_tau(plants, spec, lt.exp(), settings, &mut c);
        solves.set(c);
        let why = r
            .as_ref()
            .and_then(|(beta, _)| unusable(&from_basis(beta, lt.exp())));
        if let Some(why) = why {
            *rejected.borrow_mut() = Some(CompensatorError::Unusable {
                tau_s: lt.exp(),
                why,
            });
            return f64::INFINITY;
        }
        match r {
            Some((beta, worst)) => {
                let mut b = best.borrow_mut();
                if b.as_ref().map(|x| worst < x.2).unwrap_or(true) {
                    *b = Some((lt, beta, worst));
                }
                worst
            }
            None => f64::INFINITY,
        }
    };
    let n_scan = settings.tau_scan_points;
    let pts: Vec<f64> = (0..n_scan)
        .map(|i| lt_lo + (lt_hi - lt_lo) * i as f64 / (n_scan - 1) as f64)
        .collect();
    let vals: Vec<f64> = pts.iter().map(|&p| eval(p)).collect();
    let no_design = || {
        rejected
            .borrow()
            .clone()
            .unwrap_or(CompensatorError::Infeasible)
    };
    let Some(ib) = (0..n_scan).min_by(|&i, &j| vals[i].total_cmp(&vals[j])) else {
        return Err(no_design());
    };
    if !vals[ib].is_finite() {
        return Err(no_design());
    }
    struct Tau<'f>(&'f dyn Fn(f64) -> f64);
    impl argmin::core::CostFunction for Tau<'_> {
        type Param = f64;
        type Output = f64;
        fn cost(&self, p: &f64) -> Result<f64, argmin::core::Error> {
            Ok((self.0)(*p))
        }
    }
    let (lo, hi_b) = (pts[ib.saturating_sub(1)], pts[(ib + 1).min(n_scan - 1)]);
    if hi_b > lo {
        // The best point is kept by `eval` itself; the run's own result adds nothing.
        let solver = argmin::solver::brent::BrentOpt::new(lo, hi_b)
            .set_tolerance(settings.brent_eps, settings.brent_t);
        let _ = argmin::core::Executor::new(Tau(&eval), solver)
            .configure(|s| s.max_iters(settings.brent_max_iters))
            .run();
    }
    let Some((lt, beta, worst)) = best.into_inner() else {
        return Err(no_design());
    };
    Ok(CompensatorDesign {
        c: from_basis(&beta, lt.exp()),
        tau_s: lt.exp(),
        design_worst_pct: worst,
        convex_solves: solves.get(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On a sampled loop the mapped basis is linear: Σ β_k b_k(z) is C(z) of the map of
    /// C(s) = Σ β_k b_k(s) itself, for Tustin, prewarped Tustin and the ZOH, up to Nyquist.
    #[test]
    fn the_mapped_basis_sums_to_the_mapped_compensator() {
        use crate::model::lti::c2d::Discretization;
        use crate::spec::sampling::Sampling;
        let e = &crate::model::catalog::all()[0];
        let rs = RateSensor::new(e.gyro.clone(), crate::model::Controller::from(e.lp));
        let (beta, tau) = ([-2.2e-4, 0.1, -0.03], 1.8e-3);
        for method in [
            Discretization::Tustin,
            Discretization::TustinPrewarp { prewarp_hz: 20.0 },
            Discretization::Zoh,
        ] {
            let s = Sampling {
                rate_hz: 4000.0,
                delay_samples: 1,
                discretization: method,
            };
            let l = SampledLoop::new(&rs, s).unwrap();
            let basis = Basis::new(&[Plant::Sampled(&l)], 2, tau).unwrap();
            let whole = SampledCompensator::new(&from_basis(&beta, tau), method, 2.5e-4).unwrap();
            for w in [0.6, 60.0, 600.0, 6000.0, l.nyquist_rad_s()] {
                let sum: Complex64 = basis.at(w).iter().zip(beta).map(|(b, x)| b * x).sum();
                let want = whole.at(l.delta_of(w));
                assert!(
                    (sum - want).norm() <= 1e-9 * want.norm(),
                    "{}: {w} rad/s: {sum} vs {want}",
                    method.name()
                );
            }
        }
        let s = Sampling {
            rate_hz: 4000.0,
            delay_samples: 1,
            discretization: Discretization::Matched,
        };
        let l = SampledLoop::new(&rs, s).unwrap();
        assert!(matches!(
            Basis::new(&[Plant::Sampled(&l)], 2, tau),
            Err(CompensatorError::NotLinearMap)
        ));
    }

    #[test]
    fn basis_is_proper_and_stable() {
        let c = from_basis(&[0.0, 0.2, -0.05], 1e-3);
        assert_eq!(c.num.len(), 3);
        assert_eq!(c.den, vec![1e-6, 2e-3, 1.0]);
        assert!((c.num[0] + 0.05e-6).abs() < 1e-20 && (c.num[1] - 0.2e-3).abs() < 1e-18);
    }
}
