//! The optimum as a property of the spec, not of its search: a deterministic family of
//! generated specs across every catalog gyro, requirement mixes and the three objectives,
//! and for each four properties of the synthesized design, every figure judged by the
//! exact verifier on the loop returned:
//!
//! - (a) shrinking the search box around the found optimum (a quarter of each axis's log
//!   width, centred on it, inside the original box) changes the objective by less than
//!   0.1 %, in either direction: a better answer in the smaller box is also a failure,
//!   since the full-box search missed it;
//! - (b) loosening any one stated limit (by [`loosening_step`]) never worsens the objective
//!   by more than 0.05 %, and a spec that is met stays met;
//! - (c) a spec reported infeasible has no feasible point in the dense reference (the
//!   reverse check: tests/common/brute_force.rs, a log grid of the box and pattern searches
//!   judged by the verifier, descending the shortfall where no grid point is feasible);
//! - (d) every met result is within 1 % of that dense reference, or better.
//!
//! "Objective" is `synthesis::objective_value` as a value to minimize (the phase margin
//! negated). Each spec's limits are the catalog loop's own figures scaled by a random
//! factor in [`TIGHTNESS`] (a lower bound times it, an upper bound over it), so that most
//! specs are feasible and some are not. Search bounds: `SearchBounds::default_for`.
//!
//! Size: `DTG_OPTIMUM_FAMILY_SPECS` specs (default [`CI_SPECS`] and [`CI_EXTRA`]; the full
//! run is 60), or only the indices `DTG_OPTIMUM_FAMILY_ONLY` lists (comma-separated:
//! `4,55`). The specs run in parallel threads; `--nocapture` prints a row per spec and the
//! counts.

mod common;

use common::brute_force::{best_of, judged_loop, Dense, DENSE};
use common::XorShift;
use dtg_synth::model::{catalog, LoopParams, RateSensor};
use dtg_synth::spec::requirement::Kind;
use dtg_synth::spec::{cross_report_freqs, Objective, Requirement, Requirements};
use dtg_synth::spec::{SearchBounds, Spec};
use dtg_synth::{synthesis, verify, verify::checks};
use std::time::Instant;

/// Specs of the default (CI) run: every mix and every gyro; 52 s in release on two cores
/// that another build shared (the full 60: 107 s on the two cores alone).
const CI_SPECS: usize = 30;
/// Specs of the full run the CI run adds to its first [`CI_SPECS`]: 53, MG-4 at least gain,
/// whose optimum at the user's limits lies at another T2 than the one the damping's
/// back-off holds the search at (the polish in T2 finds it: K 0.2566 against 0.2630).
const CI_EXTRA: [usize; 1] = [53];
/// Seed of the generator; spec `i` draws from its own stream, so a smaller run is a prefix
/// of a larger one. Chosen among eight for a CI prefix with about the full run's share of
/// infeasible specs (synthesis status only: 4 of 20, 5 of 30, 13 of 60).
const SEED: u64 = 0x9517_D245_3DB3_7474;
/// Range of the factor on the catalog loop's figures (> 1: tighter than the catalog loop).
const TIGHTNESS: [f64; 2] = [0.7, 1.2];
/// Fraction of each axis's log width the shrunk box keeps, centred on the optimum.
const SHRINK: f64 = 0.25;
/// The dense reference: the best of two grids that are not nested (about 2 900 and 9 700
/// points), each refined from its best few distinct points.
const REFERENCE: [Dense; 2] = [
    DENSE,
    Dense {
        grid: [36, 18, 15],
        starts: 5,
        halvings: 7,
    },
];
/// The (spec, property) failures still open, by spec index (of the full 60-spec run): the
/// test fails on any other, and on one of these that passes (so that the list stays the
/// true state). (b) of 40 (GVK-3, maximum phase margin): with its disk margin (inactive)
/// loosened by 0.2 dB the search stops 0.1 % lower on the binding bandwidth, short of the
/// settling limit that binds in the spec's own design; every loop on the line between the
/// two designs meets the spec (the bandwidth to 3e-7) with the phase margin rising.
const KNOWN: [(usize, char); 1] = [(40, 'b')];
/// (a): largest relative change of the objective in the shrunk box.
const TOL_A: f64 = 1e-3;
/// (b): largest relative worsening of the objective when a limit is loosened.
const TOL_B: f64 = 5e-4;
/// (d): largest relative gap above the dense reference.
const TOL_D: f64 = 1e-2;

use Requirement as R;

/// The requirement mixes, each with the settling band it asks for (when it states a
/// settling time); every spec states a bandwidth.
const MIXES: [(&[Requirement], f64); 12] = [
    (&[R::GainMarginDb, R::PhaseMarginDeg], 2.0),
    (&[R::GainMarginDb, R::PhaseMarginDeg, R::PeakDb], 2.0),
    (&[R::DiskMarginDeg, R::SensitivityPeakDb], 2.0),
    (&[R::GainMarginDb, R::PhaseMarginDeg, R::SettlingTimeS], 2.0),
    (&[R::DiskMarginDb, R::SettlingTimeS], 0.1),
    (&[R::PhaseMarginDeg, R::MinDamping], 2.0),
    (&[R::GainMarginDb, R::OvershootPct], 2.0),
    (
        &[
            R::SensitivityPeakDb,
            R::ComplementaryPeakDb,
            R::SettlingTimeS,
        ],
        2.0,
    ),
    (
        &[R::GainMarginDb, R::PhaseMarginDeg, R::MinDecayRatePerS],
        2.0,
    ),
    (
        &[R::SimultaneousGainMarginDb, R::SimultaneousPhaseMarginDeg],
        2.0,
    ),
    (
        &[
            R::GainMarginDb,
            R::PhaseMarginDeg,
            R::PeakDb,
            R::DiskMarginDeg,
            R::SensitivityPeakDb,
            R::ComplementaryPeakDb,
            R::SettlingTimeS,
        ],
        0.1,
    ),
    (
        &[
            R::PhaseMarginDeg,
            R::SensitivityPeakDb,
            R::MinDamping,
            R::SettlingTimeS,
        ],
        0.1,
    ),
];

/// A generated spec and its label.
struct Case {
    label: String,
    spec: Spec,
}

/// The catalog loop's figure of every requirement that has one (as its check reports it).
fn figures(rs: &RateSensor, band_pct: f64) -> Vec<(Requirement, f64)> {
    let mut req = Requirements::default();
    req.settling_band_pct = band_pct;
    for r in Requirement::STATED {
        if !matches!(r, R::RateNoiseDpsRms | R::RateRangeDps) {
            req.set_limit(r, Some(1.0));
        }
    }
    let m = verify::verify(rs, None, &cross_report_freqs(&req));
    checks::check(&req, rs, None, &m)
        .into_iter()
        .filter_map(|c| Some((c.requirement, c.value.filter(|v| v.is_finite())?)))
        .collect()
}

/// The limit of `r` from the catalog loop's figure `x` and the tightness factor `t`, kept
/// inside what a spec may state.
fn limit_of(r: Requirement, x: f64, t: f64) -> f64 {
    let v = match r.kind() {
        Kind::Min => x * t,
        Kind::Max => x / t,
    };
    match r {
        R::MinDamping => v.min(0.95),
        R::DiskMarginDeg => v.min(85.0),
        R::PhaseMarginDeg | R::SimultaneousPhaseMarginDeg => v.min(170.0),
        R::PeakDb | R::SensitivityPeakDb | R::ComplementaryPeakDb => v.max(0.1),
        R::OvershootPct => v.max(1.0),
        _ => v,
    }
}

/// Spec `i` of the family: gyro `i` mod 5 and mix `i` mod 12 (every pair once in 60
/// specs), the objective drawn (3 in 5 the cross error), each limit the catalog loop's
/// figure scaled by a draw in [`TIGHTNESS`]; a cross-error limit always with the other
/// objectives, sometimes with the cross error's own.
fn case(i: usize) -> Case {
    let cat = catalog::all();
    let e = &cat[i % cat.len()];
    let (mix, band) = MIXES[i % MIXES.len()];
    let mut rng = XorShift(SEED ^ (i as u64 + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    for _ in 0..4 {
        rng.next_u64();
    }
    let objective = match rng.unif() {
        u if u < 0.6 => Objective::MinCrossError,
        u if u < 0.8 => Objective::MaxPhaseMargin,
        _ => Objective::MinGain,
    };
    let with_cross = objective != Objective::MinCrossError || rng.unif() < 0.3;
    let figs = figures(&RateSensor::new(e.gyro.clone(), e.lp), band);
    let mut req = Requirements::default();
    req.settling_band_pct = band;
    let mut label = format!("{i:02} {} {}", e.gyro.name, objective.name());
    let stated = std::iter::once(R::BandwidthHz)
        .chain(mix.iter().copied())
        .chain(with_cross.then_some(R::CrossErrorPct));
    for r in stated {
        let Some(&(_, x)) = figs.iter().find(|f| f.0 == r) else {
            continue;
        };
        let t = TIGHTNESS[0] + (TIGHTNESS[1] - TIGHTNESS[0]) * rng.unif();
        let v = limit_of(r, x, t);
        req.set_limit(r, Some(v));
        label += &format!(" {}={v:.4}", short(r, band));
    }
    Case {
        label,
        spec: Spec {
            controller: Default::default(),
            name: format!("family-{i}"),
            search: SearchBounds::default_for(&e.gyro),
            gyro: e.gyro.clone(),
            requirements: req,
            objective,
            compensator: None,
            tolerances: None,
            sampling: None,
            electronics: None,
        },
    }
}

/// A short name of a requirement for the table.
fn short(r: Requirement, band: f64) -> String {
    match r {
        R::BandwidthHz => "bw".into(),
        R::GainMarginDb => "gm".into(),
        R::PhaseMarginDeg => "pm".into(),
        R::CrossErrorPct => "cross".into(),
        R::PeakDb => "peak".into(),
        R::OvershootPct => "os".into(),
        R::SimultaneousGainMarginDb => "sgm".into(),
        R::SimultaneousPhaseMarginDeg => "spm".into(),
        R::DiskMarginDb => "dmdb".into(),
        R::DiskMarginDeg => "dmdeg".into(),
        R::SensitivityPeakDb => "ms".into(),
        R::ComplementaryPeakDb => "mt".into(),
        R::MinDamping => "zeta".into(),
        R::MinDecayRatePerS => "decay".into(),
        R::SettlingTimeS => format!("ts{band}"),
        other => other.key().into(),
    }
}

/// How far (b) loosens a limit: 0.2 dB for a dB limit, 1° for a degree limit (about 2 % of
/// typical margins, and meaningful near 0 dB for the peaks), else 2 % of its value.
fn loosening_step(r: Requirement, v: f64) -> f64 {
    match r.unit() {
        "dB" => 0.2,
        "deg" => 1.0,
        _ => 0.02 * v.abs(),
    }
}

/// `s` with the limit of `r` loosened by [`loosening_step`].
fn loosened(s: &Spec, r: Requirement, v: f64) -> Spec {
    let step = loosening_step(r, v);
    let mut t = s.clone();
    let new = match r.kind() {
        Kind::Min => (v - step).max(0.0),
        Kind::Max => v + step,
    };
    t.requirements.set_limit(r, Some(new));
    t
}

/// `s` with its box shrunk around `lp`: [`SHRINK`] of each axis's log width centred on the
/// parameter, cut to the original box.
fn shrunk(s: &Spec, lp: LoopParams) -> Spec {
    let cut = |b: [f64; 2], x: f64| {
        let w = 0.5 * SHRINK * (b[1] / b[0]).ln();
        [(x.ln() - w).exp().max(b[0]), (x.ln() + w).exp().min(b[1])]
    };
    let mut t = s.clone();
    t.search.k = cut(s.search.k, lp.k);
    t.search.t1 = cut(s.search.t1, lp.t1);
    t.search.t2 = cut(s.search.t2, lp.t2);
    t
}

/// Why a synthesis has no objective to compare.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Unmet {
    /// Reported infeasible, and its loop fails a requirement.
    Infeasible,
    /// Reported met, and its loop fails a requirement.
    FailsVerifier,
    /// Reported infeasible, and its loop meets every requirement.
    MeetsSpec,
}

impl std::fmt::Display for Unmet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Unmet::Infeasible => "infeasible",
            Unmet::FailsVerifier => "reported met, fails the verifier",
            Unmet::MeetsSpec => "reported infeasible, its loop meets the spec",
        })
    }
}

/// A synthesis judged afresh by the verifier: the objective to minimize, or why there is
/// none; and the loop.
fn synthesized(s: &Spec) -> (Result<f64, Unmet>, LoopParams) {
    let r = synthesis::synthesize(s);
    let lp = r.paper_loop().expect("the paper's loop");
    let out = match (r.met, judged_loop(s, lp)) {
        (true, Some(v)) => Ok(v),
        (true, None) => Err(Unmet::FailsVerifier),
        (false, Some(_)) => Err(Unmet::MeetsSpec),
        (false, None) => Err(Unmet::Infeasible),
    };
    (out, lp)
}

/// Relative change from `v0` to `v` (of values to minimize: > 0 is worse).
fn rel(v0: f64, v: f64) -> f64 {
    (v - v0) / v0.abs().max(1e-300)
}

/// What happened to one spec.
struct Row {
    label: String,
    /// met, infeasible, or met!fails (reported met, fails the verifier) or infeas!meets
    /// (reported infeasible, meets the spec).
    status: &'static str,
    objective: Option<f64>,
    reference: Option<f64>,
    /// What failed, per property (a)-(d).
    fails: [Option<String>; 4],
    /// Relative change in the shrunk box; worst relative change over the loosenings.
    a: Option<f64>,
    b: Option<(f64, String)>,
    seconds: f64,
}

/// (a) and (b) of a met spec: the relative change in the shrunk box, the worst relative
/// change over the loosenings (and which limit), and what failed.
#[derive(Default)]
struct MetProperties {
    shrink: Option<f64>,
    loosen: Option<(f64, String)>,
    fail_a: Option<String>,
    fail_b: Option<String>,
}

/// [`MetProperties`] of a spec met with objective `v` (to minimize) at `lp`.
fn met_properties(s: &Spec, v: f64, lp: LoopParams) -> MetProperties {
    let mut p = MetProperties::default();
    match synthesized(&shrunk(s, lp)).0 {
        Ok(w) => {
            p.shrink = Some(rel(v, w));
            if rel(v, w).abs() >= TOL_A {
                p.fail_a = Some(format!("shrunk box {:+.3} %", 100.0 * rel(v, w)));
            }
        }
        Err(why) => p.fail_a = Some(format!("shrunk box: {why}")),
    }
    let mut worse: Vec<String> = Vec::new();
    for (r, lim) in s.requirements.stated().collect::<Vec<_>>() {
        let key = short(r, s.requirements.settling_band_pct);
        match synthesized(&loosened(s, r, lim)).0 {
            Ok(w) => {
                let d = rel(v, w);
                if p.loosen.as_ref().is_none_or(|(x, _)| d > *x) {
                    p.loosen = Some((d, key.clone()));
                }
                if d > TOL_B {
                    worse.push(format!("{key} {:+.3} %", 100.0 * d));
                }
            }
            Err(why) => worse.push(format!("{key}: {why}")),
        }
    }
    if !worse.is_empty() {
        p.fail_b = Some(format!("loosened {}", worse.join(", ")));
    }
    p
}

fn run_case(c: &Case) -> Row {
    let t0 = Instant::now();
    let s = &c.spec;
    let sign = |v: f64| common::brute_force::signed(s, v);
    let (out, lp) = synthesized(s);
    let best = best_of(s, &REFERENCE);
    let reference = best.map(|b| b.0);
    let mut fails: [Option<String>; 4] = Default::default();
    match (out, best) {
        (Ok(v), Some((r, x))) if rel(r, v) > TOL_D => {
            fails[3] = Some(format!(
                "{:+.3} % off the reference, at K {:.6}, T1 {:.6} s, T2 {:.4e} s (here K {:.6}, T1 {:.6} s, T2 {:.4e} s)",
                100.0 * rel(r, v),
                x[0].exp(),
                x[1].exp(),
                x[2].exp(),
                lp.k,
                lp.t1,
                lp.t2
            ));
        }
        (Err(Unmet::FailsVerifier), _) => fails[3] = Some(Unmet::FailsVerifier.to_string()),
        (Err(Unmet::MeetsSpec), _) => fails[2] = Some(Unmet::MeetsSpec.to_string()),
        (Err(Unmet::Infeasible), Some((r, _))) => {
            fails[2] = Some(format!("the reference meets it at {:.6}", sign(r)));
        }
        _ => {}
    }
    let p = match out {
        Ok(v) => met_properties(s, v, lp),
        Err(_) => MetProperties::default(),
    };
    (fails[0], fails[1]) = (p.fail_a, p.fail_b);
    Row {
        label: c.label.clone(),
        status: match out {
            Ok(_) => "met",
            Err(Unmet::Infeasible) => "infeasible",
            Err(Unmet::FailsVerifier) => "met!fails",
            Err(Unmet::MeetsSpec) => "infeas!meets",
        },
        objective: out.ok().map(sign),
        reference: reference.map(sign),
        fails,
        a: p.shrink,
        b: p.loosen,
        seconds: t0.elapsed().as_secs_f64(),
    }
}

/// Run the specs on every core, in order of their index in the table.
fn run_all(cases: &[Case]) -> Vec<Row> {
    common::parallel_map(cases, run_case)
}

fn print_table(rows: &[Row]) {
    let f = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{v:.6}"));
    let pct = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{:+.3}", 100.0 * v));
    eprintln!(
        "{:<12} {:>12} {:>12} {:>9} {:>15} {:>6}  failed  spec",
        "status", "objective", "reference", "(a) %", "(b) worst %", "s"
    );
    for r in rows {
        let failed: String = ["a", "b", "c", "d"]
            .iter()
            .zip(&r.fails)
            .map(|(n, f)| if f.is_some() { *n } else { "." })
            .collect();
        let b =
            r.b.as_ref()
                .map_or("-".into(), |(d, k)| format!("{:+.3} {k}", 100.0 * d));
        eprintln!(
            "{:<12} {:>12} {:>12} {:>9} {:>15} {:>6.1}  {failed:<6}  {}",
            r.status,
            f(r.objective),
            f(r.reference),
            pct(r.a),
            b,
            r.seconds,
            r.label
        );
        for (n, why) in ["a", "b", "c", "d"].iter().zip(&r.fails) {
            if let Some(why) = why {
                eprintln!("    ({n}) {why}");
            }
        }
    }
}

#[test]
fn optimum_is_a_property_of_the_spec() {
    let n = std::env::var("DTG_OPTIMUM_FAMILY_SPECS")
        .ok()
        .map_or(CI_SPECS, |v| {
            v.parse().expect("DTG_OPTIMUM_FAMILY_SPECS: a count")
        });
    let only: Option<Vec<usize>> = std::env::var("DTG_OPTIMUM_FAMILY_ONLY").ok().map(|v| {
        v.split(',')
            .map(|i| i.trim().parse().expect("DTG_OPTIMUM_FAMILY_ONLY: indices"))
            .collect()
    });
    let ci = std::env::var("DTG_OPTIMUM_FAMILY_SPECS").is_err();
    let indices: Vec<usize> = only.clone().unwrap_or_else(|| {
        let extra = CI_EXTRA.iter().copied().filter(|&i| ci && i >= n);
        (0..n).chain(extra).collect()
    });
    let n = indices.len();
    let t0 = Instant::now();
    let cases: Vec<Case> = indices.iter().map(|&i| case(i)).collect();
    let rows = run_all(&cases);
    print_table(&rows);
    let counts: [usize; 4] =
        std::array::from_fn(|p| rows.iter().filter(|r| r.fails[p].is_some()).count());
    let infeasible = rows.iter().filter(|r| r.objective.is_none()).count();
    eprintln!(
        "reported infeasible: {infeasible} of {n}; reference infeasible: {} of {n}; {:.1} s",
        rows.iter().filter(|r| r.reference.is_none()).count(),
        t0.elapsed().as_secs_f64()
    );
    eprintln!("counts (a) (b) (c) (d): {counts:?} of {n} specs");
    let failed: Vec<(usize, char)> = rows
        .iter()
        .zip(&indices)
        .flat_map(|(r, &i)| {
            "abcd"
                .chars()
                .zip(&r.fails)
                .filter(|(_, f)| f.is_some())
                .map(move |(p, _)| (i, p))
        })
        .collect();
    let known: Vec<(usize, char)> = KNOWN
        .iter()
        .copied()
        .filter(|k| indices.contains(&k.0))
        .collect();
    let new: Vec<_> = failed.iter().filter(|f| !known.contains(f)).collect();
    let fixed: Vec<_> = known.iter().filter(|k| !failed.contains(k)).collect();
    assert!(
        new.is_empty() && fixed.is_empty(),
        "counts (a) (b) (c) (d) {counts:?} of {n} specs; failures not in KNOWN: {new:?}; \
         KNOWN that now pass (take them out): {fixed:?}"
    );
}
