//! python-control as the independent reference for the loop-at-a-time margins and (second
//! part, `robustness_agrees_with_python_control`, tests/python/robustness_ref.py) for the
//! robustness metrics of the 2×2 loop.
//!
//! Acceptance: "Loop-at-a-time margins agree with python-control's `stability_margins`
//! within 0.05 dB and 0.1° on the five catalog loops and on at least 30 randomized loops
//! (stable and unstable ones; an unstable loop is reported as such)".
//!
//! The loops (5 catalog + 45 from a deterministic xorshift generator) go to
//! tests/python/margins_ref.py as L_x = num/den (descending coefficients of
//! `RateSensor::loop_at_a_time_tf`); the script calls
//! `control.stability_margins(tf, returnall=True)` and returns every crossing, plus the
//! closed-loop stability from numpy's roots of num + den (the two-channel characteristic
//! polynomial A²s⁴D² + (HsD + N)², checked here to equal `characteristic_poly`).
//!
//! Compared, loop by loop: every python crossing must have one of ours at the same
//! frequency (relative 1e-6) with the same margin (0.05 dB / 0.1°) and vice versa; then the
//! aggregated margins (gm = min |dB| over phase crossings, pm = min |deg| over gain
//! crossings) from python's lists against ours; then stability (ours from
//! `verify::verify`, python's from numpy). Python-control or numpy missing: the test
//! FAILS and says to run `.ci/run`.
//!
//! Diagnostics only (the default run uses none of them): DTG_PY_NO_SCALE=1 hands
//! python-control the raw (unscaled) coefficients instead of the frequency-scaled ones (see
//! the script's docstring); DTG_PY_RANDOM=n and DTG_PY_SEED=s draw other random loops;
//! DTG_PY_DUMP=prefix keeps the script's input and output as prefix.{in,out}.json.

// `!(d <= tol)` also fails on NaN: deliberate.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod common;
use dtg_synth::model::catalog;
use dtg_synth::model::{LoopParams, RateSensor};
use dtg_synth::verify::{self, Margins};
use serde_json::{json, Value};
use std::f64::consts::PI;

const TOL_DB: f64 = 0.05;
const TOL_DEG: f64 = 0.1;
const TOL_FREQ_REL: f64 = 1e-6;
const N_RANDOM: usize = 45;

/// xorshift64* — deterministic, no crate.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in [0, 1).
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.uniform()).exp()
    }
}

/// The 5 catalog loops, then N_RANDOM random ones: random catalog gyro, K log-uniform in
/// [0.05, 20]× its catalog K, T1 log-uniform in [5e-4, 0.5] s, T2 log-uniform in
/// [2e-5, 1e-2] s.
fn test_loops() -> Vec<(String, RateSensor)> {
    let cat = catalog::all();
    let mut out: Vec<(String, RateSensor)> = cat
        .iter()
        .map(|e| (e.gyro.name.clone(), RateSensor::new(e.gyro.clone(), e.lp)))
        .collect();
    // DTG_PY_RANDOM / DTG_PY_SEED: more or other random loops, for exploration only.
    let n_random = env_or("DTG_PY_RANDOM", N_RANDOM as u64) as usize;
    let mut rng = Rng(env_or("DTG_PY_SEED", 0x9E37_79B9_7F4A_7C15).max(1));
    for i in 0..n_random {
        let e = &cat[(rng.next_u64() % cat.len() as u64) as usize];
        let lp = LoopParams {
            k: e.lp.k * rng.log_uniform(0.05, 20.0),
            t1: rng.log_uniform(5e-4, 0.5),
            t2: rng.log_uniform(2e-5, 1e-2),
        };
        out.push((
            format!("rand{i:02}-{}", e.gyro.name),
            RateSensor::new(e.gyro.clone(), lp),
        ));
    }
    out
}

/// `n` random STABLE loops near the catalog ones (random catalog gyro, K log-uniform in
/// [0.4, 2.5]×, T1 in [0.3, 5]×, T2 in [0.4, 2]× its catalog values; unstable draws are
/// skipped), so that the disk margin — zero for an unstable loop — is compared on at least
/// 40 random loops besides the catalog ones.
fn near_catalog_stable_loops(n: usize) -> Vec<(String, RateSensor)> {
    let cat = catalog::all();
    let mut rng = Rng(0x51_7CC1_B727_220A);
    let mut out = Vec::new();
    while out.len() < n {
        let e = &cat[(rng.next_u64() % cat.len() as u64) as usize];
        let lp = LoopParams {
            k: e.lp.k * rng.log_uniform(0.4, 2.5),
            t1: e.lp.t1 * rng.log_uniform(0.3, 5.0),
            t2: e.lp.t2 * rng.log_uniform(0.4, 2.0),
        };
        let rs = RateSensor::new(e.gyro.clone(), lp);
        if verify::closed_loop_poles(&rs).iter().all(|p| p.re < 0.0) {
            out.push((format!("near{:02}-{}", out.len(), e.gyro.name), rs));
        }
    }
    out
}

fn env_or(key: &str, default: u64) -> u64 {
    std::env::var(key)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn run_python(input: &Value) -> Value {
    run_script("margins_ref.py", input)
}

/// Run tests/python/`name` with `input` as JSON on stdin; its JSON output.
fn run_script(name: &str, input: &Value) -> Value {
    let no_scale = std::env::var("DTG_PY_NO_SCALE").is_ok_and(|v| v == "1");
    common::run_python_json(name, if no_scale { &["--no-scale"] } else { &[] }, input)
}

fn floats(v: &Value, key: &str) -> Vec<f64> {
    v[key]
        .as_array()
        .unwrap_or_else(|| panic!("missing {key} in {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// Angle difference in degrees wrapped into (-180, 180]: python-control reports
/// mod(arg L, 360) - 180 in [-180, 180), we report wrap(arg L + 180) in (-180, 180].
fn deg_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    if d > 180.0 {
        d - 360.0
    } else {
        d
    }
}

#[derive(Default)]
struct Stats {
    max_db: f64,
    max_deg: f64,
    max_freq_rel: f64,
    /// Where the largest differences were: (id, what, rad/s).
    worst_db: String,
    worst_deg: String,
    crossings: usize,
    failures: Vec<String>,
}

/// Match two lists of (frequency rad/s, margin) crossing by crossing, both ways: every
/// python crossing must have one of ours within TOL_FREQ_REL (the nearest), every one of
/// ours one of python's, and the matching must be one-to-one — the two gain crossings
/// right at the nutation frequency can be less than 1e-6 apart (relative), so "a crossing
/// nearby" alone would not prove both were found.
#[allow(clippy::too_many_arguments)]
fn match_crossings(
    id: &str,
    what: &str,
    py: &[(f64, f64)],
    ours: &[(f64, f64)],
    diff: &dyn Fn(f64, f64) -> f64,
    tol: f64,
    stats: &mut Stats,
    is_deg: bool,
) {
    let nearest = |w: f64, list: &[(f64, f64)]| -> Option<(usize, f64)> {
        list.iter()
            .enumerate()
            .map(|(i, &(w2, _))| (i, (w2 - w).abs() / w))
            .min_by(|a, b| a.1.total_cmp(&b.1))
    };
    let mut used_ours = vec![false; ours.len()];
    for &(w, m) in py {
        match nearest(w, ours) {
            Some((j, rel)) if rel <= TOL_FREQ_REL => {
                if std::mem::replace(&mut used_ours[j], true) {
                    stats.failures.push(format!(
                        "{id}: two python {what}s match our single one at {:.9e} rad/s; \
                         python: {py:?}; ours: {ours:?}",
                        ours[j].0
                    ));
                }
                let m2 = ours[j].1;
                let d = diff(m, m2).abs();
                stats.crossings += 1;
                stats.max_freq_rel = stats.max_freq_rel.max(rel);
                if is_deg && d > stats.max_deg {
                    stats.max_deg = d;
                    stats.worst_deg =
                        format!("{id} at {w:.9e} rad/s (python {m:.6}, ours {m2:.6})");
                } else if !is_deg && d > stats.max_db {
                    stats.max_db = d;
                    stats.worst_db = format!("{id} at {w:.9e} rad/s (python {m:.6}, ours {m2:.6})");
                }
                if !(d <= tol) {
                    stats.failures.push(format!(
                        "{id}: {what} at {w:.9e} rad/s: python {m:.6} vs ours {m2:.6} (|diff| {d:.3e} > {tol})"
                    ));
                }
            }
            other => stats.failures.push(format!(
                "{id}: python {what} at {w:.9e} rad/s (margin {m:.6}) has no match of ours \
                 (nearest: {other:?}); ours: {ours:?}"
            )),
        }
    }
    let mut used_py = vec![false; py.len()];
    for &(w, m) in ours {
        match nearest(w, py) {
            Some((j, rel)) if rel <= TOL_FREQ_REL => {
                if std::mem::replace(&mut used_py[j], true) {
                    stats.failures.push(format!(
                        "{id}: two of our {what}s match python's single one at {:.9e} rad/s; \
                         python: {py:?}; ours: {ours:?}",
                        py[j].0
                    ));
                }
            }
            other => stats.failures.push(format!(
                "{id}: our {what} at {w:.9e} rad/s (margin {m:.6}) has no match in python \
                 (nearest: {other:?}); python: {py:?}"
            )),
        }
    }
}

fn compare_aggregate(
    id: &str,
    what: &str,
    py: Option<f64>,
    ours: Option<f64>,
    tol: f64,
    stats: &mut Stats,
    is_deg: bool,
) {
    match (py, ours) {
        (None, None) => {}
        (Some(p), Some(o)) => {
            let d = (p - o).abs();
            if is_deg {
                stats.max_deg = stats.max_deg.max(d);
            } else {
                stats.max_db = stats.max_db.max(d);
            }
            if !(d <= tol) {
                stats.failures.push(format!(
                    "{id}: aggregated {what}: python {p:.6} vs ours {o:.6} (|diff| {d:.3e})"
                ));
            }
        }
        _ => stats.failures.push(format!(
            "{id}: aggregated {what}: python {py:?} vs ours {ours:?}"
        )),
    }
}

fn compare_loop(id: &str, py: &Value, m: &Margins, stats: &mut Stats) {
    let two_pi = 2.0 * PI;
    // Gain crossings: (w, phase margin deg).
    let py_g: Vec<(f64, f64)> = floats(py, "wgc")
        .into_iter()
        .zip(floats(py, "pm"))
        .collect();
    let our_g: Vec<(f64, f64)> = m
        .gain_crossings
        .iter()
        .map(|c| (c.freq_hz * two_pi, c.phase_margin_deg))
        .collect();
    // Phase crossings: (w, gain margin dB); python gives gain factors 1/|L|.
    let py_p: Vec<(f64, f64)> = floats(py, "wpc")
        .into_iter()
        .zip(floats(py, "gm").into_iter().map(|g| 20.0 * g.log10()))
        .collect();
    let our_p: Vec<(f64, f64)> = m
        .phase_crossings
        .iter()
        .map(|c| (c.freq_hz * two_pi, c.gain_margin_db))
        .collect();
    match_crossings(
        id,
        "gain crossing (pm deg)",
        &py_g,
        &our_g,
        &deg_diff,
        TOL_DEG,
        stats,
        true,
    );
    match_crossings(
        id,
        "phase crossing (gm dB)",
        &py_p,
        &our_p,
        &|a, b| a - b,
        TOL_DB,
        stats,
        false,
    );
    // Aggregated by the DESIGN.md rule, from python's lists.
    let py_pm = py_g.iter().map(|c| c.1.abs()).min_by(f64::total_cmp);
    let py_gm = py_p.iter().map(|c| c.1.abs()).min_by(f64::total_cmp);
    compare_aggregate(
        id,
        "gain margin dB",
        py_gm,
        m.gain_margin_db,
        TOL_DB,
        stats,
        false,
    );
    compare_aggregate(
        id,
        "phase margin deg",
        py_pm,
        m.phase_margin_deg,
        TOL_DEG,
        stats,
        true,
    );
}

/// Compare every loop with python-control; prints one line a loop and the summary.
/// Returns (stats, stable count, unstable count).
fn compare_with_python(loops: &[(String, RateSensor)]) -> (Stats, usize, usize) {
    // Input for the script; check on the way that num + den of L_x is the characteristic
    // polynomial (so numpy's roots of num + den are the closed-loop poles).
    let mut input = Vec::new();
    for (id, rs) in loops {
        let (num, den) = rs.loop_at_a_time_tf();
        let sum = num.add(&den).descending();
        let chr = rs.characteristic_poly().descending();
        assert_eq!(
            sum.len(),
            chr.len(),
            "{id}: degree of num+den vs characteristic_poly"
        );
        let big = chr.iter().fold(0.0f64, |a, &c| a.max(c.abs()));
        for (k, (a, b)) in sum.iter().zip(&chr).enumerate() {
            // Coefficient-wise, relative to the coefficient itself (they span decades).
            assert!(
                (a - b).abs() <= 1e-12 * b.abs().max(1e-30 * big),
                "{id}: coefficient {k} of num+den {a:e} vs characteristic_poly {b:e}"
            );
        }
        input.push(json!({
            "id": id,
            "num": num.descending(),
            "den": den.descending(),
            // Not read by the script; for reproducing a loop by hand (DTG_PY_DUMP).
            "params": {"A": rs.gyro.a, "H": rs.gyro.h, "K": lp_of(rs).k, "T1": lp_of(rs).t1, "T2": lp_of(rs).t2},
        }));
    }
    let input = Value::Array(input);
    let out = run_python(&input);
    // DTG_PY_DUMP=prefix: keep the script's input and output, for diagnostics.
    if let Ok(prefix) = std::env::var("DTG_PY_DUMP") {
        std::fs::write(format!("{prefix}.in.json"), input.to_string()).unwrap();
        std::fs::write(format!("{prefix}.out.json"), out.to_string()).unwrap();
    }
    let versions = &out["versions"];
    eprintln!(
        "python reference: {versions} (frequency-scaled: {})",
        out["scaled"]
    );
    let results = out["loops"]
        .as_array()
        .expect("loops in the script's output");
    assert_eq!(results.len(), loops.len());

    let mut stats = Stats::default();
    let (mut n_stable, mut n_unstable) = (0usize, 0usize);
    for ((id, rs), py) in loops.iter().zip(results) {
        assert_eq!(py["id"].as_str(), Some(id.as_str()));
        let metrics = verify::verify(rs, None, &[20.0]);
        let ours_stable = metrics.stable;
        let py_stable = py["stable"].as_bool().unwrap();
        let our_max_re = metrics
            .poles
            .iter()
            .map(|p| p.re)
            .fold(f64::NEG_INFINITY, f64::max);
        if ours_stable != py_stable {
            stats.failures.push(format!(
                "{id}: stability: ours {ours_stable} (max Re {our_max_re:e}) vs numpy \
                 {py_stable} (max Re {}, rel {})",
                py["cl_max_re"], py["cl_max_re_rel"]
            ));
        }
        if ours_stable {
            n_stable += 1;
        } else {
            n_unstable += 1;
        }
        if let Some(ex) = py["excluded"].as_array() {
            for e in ex {
                eprintln!("{id}: excluded python crossing: {e}");
            }
        }
        let m = &metrics.loop_at_a_time;
        eprintln!(
            "{id:<18} K={:<10.4e} T1={:<10.4e} T2={:<10.4e} stable={ours_stable:<5} \
             gm={:?} dB pm={:?} deg, {} gain / {} phase crossings (python {} / {})",
            lp_of(rs).k,
            lp_of(rs).t1,
            lp_of(rs).t2,
            m.gain_margin_db.map(|x| (x * 1e3).round() / 1e3),
            m.phase_margin_deg.map(|x| (x * 1e3).round() / 1e3),
            m.gain_crossings.len(),
            m.phase_crossings.len(),
            py["wgc"].as_array().map_or(0, |a| a.len()),
            py["wpc"].as_array().map_or(0, |a| a.len()),
        );
        compare_loop(id, py, m, &mut stats);
    }

    eprintln!(
        "SUMMARY python-control {}: {} loops ({} stable, {} unstable), {} crossings matched; \
         max |diff| {:.3e} dB, {:.3e} deg, max relative frequency diff {:.3e}; {} failures",
        versions["control"],
        loops.len(),
        n_stable,
        n_unstable,
        stats.crossings,
        stats.max_db,
        stats.max_deg,
        stats.max_freq_rel,
        stats.failures.len()
    );
    eprintln!("largest dB difference: {}", stats.worst_db);
    eprintln!("largest deg difference: {}", stats.worst_deg);
    (stats, n_stable, n_unstable)
}

#[test]
fn loop_at_a_time_margins_agree_with_python_control() {
    let loops = test_loops();
    assert!(loops.len() - 5 >= 30);
    let (stats, n_stable, n_unstable) = compare_with_python(&loops);
    assert!(
        stats.failures.is_empty(),
        "{} disagreements with python-control:\n{}",
        stats.failures.len(),
        stats.failures.join("\n")
    );
    assert!(
        n_stable >= 5 && n_unstable >= 5,
        "need >= 5 stable and >= 5 unstable loops: {n_stable} / {n_unstable}"
    );
}

/// Loops (from DTG_PY_RANDOM=600 with DTG_PY_SEED=1 and 2) where python-control finds a
/// close pair of gain crossings that `loop_at_a_time_margins` misses: |L_x| only just
/// re-crosses 1 (by 1e-5 .. 5e-4) over 0.5 .. 4 % of frequency, so no grid sample falls
/// on the other side and neither refinement rule (15° of phase, 1 dB of gain) splits the
/// interval. Checked with exact rational evaluation of L_x at python's crossings and
/// between them. Where the missed pair carries the smallest |pm| the reported phase margin
/// is wrong (GVK-3 #1: 128.8° instead of 95.0°; GVK-6: 150.8° vs 79.5°; GVK-3 #3: 173.8°
/// vs 56.0°). A bug of src/analysis.rs, reported, not fixed here; run with --ignored.
#[test]
fn known_missed_close_gain_crossing_pairs() {
    let cases: [(&str, f64, f64, f64); 6] = [
        (
            "GVK-3",
            22.85512439228532,
            0.0037136544104027086,
            9.023115532440831e-05,
        ), // unstable
        (
            "GVK-6",
            38.48974187673553,
            0.0011107483678894695,
            0.0008258087060683175,
        ), // unstable
        (
            "GVK-3",
            25.446897489496518,
            0.056832367729365035,
            0.0007336563666740921,
        ), // unstable
        (
            "GVK-3",
            19.31719046415434,
            0.02562131521960547,
            0.0014037110127470595,
        ), // stable
        (
            "MG-4",
            1.072168112700035,
            0.03492036430517089,
            0.0018230042390716872,
        ), // stable
        (
            "KIND 05-91",
            14.349531424236655,
            0.21053259878490335,
            0.0010186712986357286,
        ), // unstable
    ];
    let loops: Vec<(String, RateSensor)> = cases
        .iter()
        .enumerate()
        .map(|(i, &(name, k, t1, t2))| {
            let e = catalog::find(name).unwrap();
            (
                format!("bug{i}-{name}"),
                RateSensor::new(e.gyro, LoopParams { k, t1, t2 }),
            )
        })
        .collect();
    let (stats, _, _) = compare_with_python(&loops);
    assert!(
        stats.failures.is_empty(),
        "{} disagreements with python-control:\n{}",
        stats.failures.len(),
        stats.failures.join("\n")
    );
}

// ---------------------------------------------------------------------------------------
// Robustness metrics of the 2×2 loop.

const TOL_PEAK_DB: f64 = 1e-3;
const TOL_DISK_DEG: f64 = 0.01;
const TOL_REL: f64 = 1e-6;

/// Largest deviation per metric, where it was, and the failures.
#[derive(Default)]
struct Dev {
    max: std::collections::BTreeMap<&'static str, (f64, String)>,
    failures: Vec<String>,
}

impl Dev {
    /// Record |ours - python| (or the relative difference) of one metric against `tol`.
    fn check(&mut self, id: &str, what: &'static str, py: f64, ours: f64, tol: f64, rel: bool) {
        let d = if rel {
            (ours - py).abs() / py.abs()
        } else {
            (ours - py).abs()
        };
        let e = self.max.entry(what).or_insert((0.0, String::new()));
        if d > e.0 || d.is_nan() {
            *e = (d, format!("{id} (python {py:.9e}, ours {ours:.9e})"));
        }
        if !(d <= tol) {
            self.failures.push(format!(
                "{id}: {what}: python {py:.9e} vs ours {ours:.9e} (|diff| {d:.3e} > {tol:e})"
            ));
        }
    }
    fn fail(&mut self, msg: String) {
        self.failures.push(msg);
    }
}

fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("missing number {key} in {v}"))
}

fn opt_num(v: &Value) -> Option<f64> {
    v.as_f64()
}

fn db(x: f64) -> f64 {
    20.0 * x.log10()
}

/// Both present and equal within `tol` (absolute), or both absent.
fn check_opt(
    dev: &mut Dev,
    id: &str,
    what: &'static str,
    py: Option<f64>,
    ours: Option<f64>,
    tol: f64,
) {
    match (py, ours) {
        (Some(p), Some(o)) => dev.check(id, what, p, o, tol, false),
        (None, None) => {}
        _ => dev.fail(format!("{id}: {what}: python {py:?} vs ours {ours:?}")),
    }
}

/// Crossing lists matched one to one: every python crossing (w rad/s >= 0, margin) must have
/// one of ours at |f|·2π within TOL_FREQ_REL with |margin| within `tol` (python's eigenvalue
/// on the negative half is the conjugate one: the sign of a phase margin flips), and the
/// counts must agree. Two crossings can share a frequency (both eigenvalues of L(jω) are
/// real at the same ω), so among the candidates the closest margin is taken.
fn match_sim_crossings(
    dev: &mut Dev,
    id: &str,
    what: &'static str,
    py: &[(f64, f64)],
    ours: &[(f64, f64)],
    tol: f64,
) {
    if py.len() != ours.len() {
        dev.fail(format!(
            "{id}: {what}: python finds {} crossings, ours {}: python {py:?}, ours {ours:?}",
            py.len(),
            ours.len()
        ));
        return;
    }
    let mut used = vec![false; ours.len()];
    for &(w, m) in py {
        let best = ours
            .iter()
            .enumerate()
            .filter(|(j, (w2, _))| !used[*j] && (w2 - w).abs() <= TOL_FREQ_REL * w)
            .min_by(|a, b| {
                let da = (a.1 .1.abs() - m.abs()).abs();
                let db = (b.1 .1.abs() - m.abs()).abs();
                da.total_cmp(&db)
            });
        match best {
            Some((j, &(_, m2))) => {
                used[j] = true;
                dev.check(id, what, m.abs(), m2.abs(), tol, false);
            }
            None => dev.fail(format!(
                "{id}: {what}: python crossing at {w:.9e} rad/s ({m:.6}) has no match; \
                 ours {ours:?}"
            )),
        }
    }
}

/// One loop: ours (verify::verify) against the script's figures.
fn compare_robustness(id: &str, py: &Value, m: &verify::Metrics, dev: &mut Dev) {
    let r = &m.robustness;
    let peaks = [
        (
            "sens",
            "S peak dB",
            "S peak dB at our frequency",
            r.sensitivity,
        ),
        (
            "comp",
            "T peak dB",
            "T peak dB at our frequency",
            r.complementary,
        ),
    ];
    for (k, (key, what, what_at, ours)) in peaks.into_iter().enumerate() {
        let p = &py[key];
        dev.check(
            id,
            what,
            db(num(p, "peak")),
            ours.peak_db,
            TOL_PEAK_DB,
            false,
        );
        // Python's σ_max at our (|signed|) frequency: our frequency is where the peak is.
        let at = p["at_hints"][k].as_f64().unwrap();
        dev.check(id, what_at, db(num(p, "peak")), db(at), TOL_PEAK_DB, false);
    }
    let stable = py["poles"]["stable"].as_bool().unwrap();
    if stable != m.stable {
        dev.fail(format!(
            "{id}: stable: python {stable} vs ours {}",
            m.stable
        ));
    }
    let d = &r.disk;
    if stable {
        dev.check(
            id,
            "disk alpha (rel)",
            num(py, "disk_alpha"),
            d.alpha,
            TOL_REL,
            true,
        );
        let at = py["disk"]["at_hints"][2].as_f64().unwrap();
        dev.check(
            id,
            "disk peak dB at our frequency",
            db(num(&py["disk"], "peak")),
            db(at),
            TOL_PEAK_DB,
            false,
        );
        check_opt(
            dev,
            id,
            "disk gm dB",
            opt_num(&py["disk_gm_db"]),
            d.gain_margin_db,
            TOL_PEAK_DB,
        );
        dev.check(
            id,
            "disk pm deg",
            num(py, "disk_pm_deg"),
            d.phase_margin_deg,
            TOL_DISK_DEG,
            false,
        );
        if let Some(dm) = py["disk_margins"].as_object() {
            let dm = Value::Object(dm.clone());
            dev.check(
                id,
                "disk_margins alpha (rel)",
                num(&dm, "alpha"),
                d.alpha,
                TOL_REL,
                true,
            );
            check_opt(
                dev,
                id,
                "disk_margins gm dB",
                opt_num(&dm["gm_db"]),
                d.gain_margin_db,
                TOL_PEAK_DB,
            );
            dev.check(
                id,
                "disk_margins pm deg",
                num(&dm, "pm_deg"),
                d.phase_margin_deg,
                TOL_DISK_DEG,
                false,
            );
        }
    } else if d.alpha != 0.0 || d.gain_margin_db != Some(0.0) || d.phase_margin_deg != 0.0 {
        dev.fail(format!(
            "{id}: unstable loop with disk margin {d:?} (expected α = 0)"
        ));
    }
    let poles = &py["poles"];
    dev.check(
        id,
        "min damping (rel)",
        num(poles, "min_damping"),
        r.min_damping,
        TOL_REL,
        true,
    );
    dev.check(
        id,
        "min decay rate 1/s (rel)",
        -num(poles, "max_re"),
        r.min_decay_rate_per_s,
        TOL_REL,
        true,
    );
    // Simultaneous margins.
    let s = &m.simultaneous;
    let sim = &py["sim"];
    let pairs = |key: &str| -> Vec<(f64, f64)> {
        sim[key]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| (c[0].as_f64().unwrap(), c[1].as_f64().unwrap()))
            .collect()
    };
    let two_pi = 2.0 * PI;
    let our_p: Vec<(f64, f64)> = s
        .phase_crossings
        .iter()
        .map(|c| (c.freq_hz.abs() * two_pi, c.gain_margin_db))
        .collect();
    let our_g: Vec<(f64, f64)> = s
        .gain_crossings
        .iter()
        .map(|c| (c.freq_hz.abs() * two_pi, c.phase_margin_deg))
        .collect();
    match_sim_crossings(
        dev,
        id,
        "sim phase crossing gm dB",
        &pairs("phase_crossings"),
        &our_p,
        TOL_PEAK_DB,
    );
    match_sim_crossings(
        dev,
        id,
        "sim gain crossing pm deg",
        &pairs("gain_crossings"),
        &our_g,
        TOL_DISK_DEG,
    );
    check_opt(
        dev,
        id,
        "sim gm dB (eigenvalues)",
        opt_num(&sim["gm_db"]),
        s.gain_margin_db,
        TOL_PEAK_DB,
    );
    check_opt(
        dev,
        id,
        "sim pm deg (eigenvalues)",
        opt_num(&sim["pm_deg"]),
        s.phase_margin_deg,
        TOL_DISK_DEG,
    );
    if let Some(b) = py["bisect"].as_object() {
        let min_of = |a: &str, c: &str| -> Option<f64> {
            [b[a].as_f64(), b[c].as_f64()]
                .into_iter()
                .flatten()
                .min_by(f64::total_cmp)
        };
        check_opt(
            dev,
            id,
            "sim gm dB (closed-loop poles)",
            min_of("gm_up_db", "gm_down_db"),
            s.gain_margin_db,
            TOL_PEAK_DB,
        );
        check_opt(
            dev,
            id,
            "sim pm deg (closed-loop poles)",
            min_of("pm_pos_deg", "pm_neg_deg"),
            s.phase_margin_deg,
            TOL_DISK_DEG,
        );
    }
}

/// Robustness metrics of `verify::verify` against tests/python/robustness_ref.py
/// (python-control 0.10.2 on the real 2×2 MIMO loop of eqs. 1-4: P from eqs. 1-2 with
/// w = 0 as a 4-state system, C = Q·[[0, 1], [−1, 0]], L = P C, S = feedback(I, L),
/// T = feedback(L, I); see the script's docstring). Compared, on
/// 5 catalog + 45 random loops (`test_loops`, most of them unstable) + 40 random stable
/// loops near the catalog ones (`near_catalog_stable_loops`), per loop:
///
/// * σ_max peaks of S and T (numpy SVD on python's own dense grid, refined by scipy's
///   bounded minimisation on the 2×2 SVD): ours within 1e-3 dB, and python's σ_max at our
///   reported |frequency| within 1e-3 dB of python's peak (ours is where the peak is);
/// * balanced disk margin α = 1/max σ_max((S − T)/2): 1e-6 relative, its gain and phase
///   margins from python-control's disk_margins formulas, 1e-3 dB / 0.01°, stable loops;
///   an unstable loop must report α = 0 (0 dB, 0°). python-control's `control.disk_margins`
///   itself needs slycot for a MIMO loop (ab13md, μ for independent complex perturbations of
///   both channels; equal to σ_max here, L being normal): .ci/run installs slycot 0.7.1 and
///   the test requires it, so α is checked against both;
/// * least damping and decay rate −max Re p of the closed-loop poles (eigenvalues of the
///   10-state python-control closed loop): 1e-6 relative;
/// * simultaneous margins: python's crossings from the eigenvalues of the real L(jω) on a
///   dense grid (numpy eig, tracked by eigenvectors, brentq), matched one to one with ours
///   (1e-6 relative frequency, 1e-3 dB / 0.01°), the aggregated gm/pm likewise, and for
///   stable loops also the first gain change k·I and input rotation R(±φ) that destabilise
///   the state-space closed loop (scan + bisection on its eigenvalues).
///
/// Python-control, numpy or scipy missing: the test FAILS and says to run `.ci/run`.
/// DTG_PY_DUMP=prefix keeps the script's input and output as prefix.rob.{in,out}.json.
#[test]
fn robustness_agrees_with_python_control() {
    let mut loops = test_loops();
    loops.extend(near_catalog_stable_loops(40));
    assert!(loops.len() - 5 >= 80);
    let metrics: Vec<verify::Metrics> = loops
        .iter()
        .map(|(_, rs)| verify::verify(rs, None, &[20.0]))
        .collect();
    let input = Value::Array(
        loops
            .iter()
            .zip(&metrics)
            .map(|((id, rs), m)| {
                let r = &m.robustness;
                let hints: Vec<f64> = [
                    r.sensitivity.freq_hz,
                    r.complementary.freq_hz,
                    r.disk.freq_hz,
                ]
                .iter()
                .map(|f| f.abs() * 2.0 * PI)
                .collect();
                json!({"id": id, "A": rs.gyro.a, "H": rs.gyro.h, "K": lp_of(rs).k, "T1": lp_of(rs).t1,
                       "T2": lp_of(rs).t2, "hints_rad_s": hints})
            })
            .collect(),
    );
    let out = run_script("robustness_ref.py", &input);
    if let Ok(prefix) = std::env::var("DTG_PY_DUMP") {
        std::fs::write(format!("{prefix}.rob.in.json"), input.to_string()).unwrap();
        std::fs::write(format!("{prefix}.rob.out.json"), out.to_string()).unwrap();
    }
    let results = out["loops"]
        .as_array()
        .expect("loops in the script's output");
    assert_eq!(results.len(), loops.len());
    let mut dev = Dev::default();
    let (mut n_stable, mut n_unstable) = (0, 0);
    for (((id, _), m), py) in loops.iter().zip(&metrics).zip(results) {
        assert_eq!(py["id"].as_str(), Some(id.as_str()));
        if m.stable {
            n_stable += 1;
        } else {
            n_unstable += 1;
        }
        let r = &m.robustness;
        eprintln!(
            "{id:<18} stable={:<5} S {:.4} dB @ {:.3} Hz, T {:.4} dB, α {:.6}, ζmin {:.3e}, \
             sim gm {:?} pm {:?}",
            m.stable,
            r.sensitivity.peak_db,
            r.sensitivity.freq_hz,
            r.complementary.peak_db,
            r.disk.alpha,
            r.min_damping,
            m.simultaneous.gain_margin_db,
            m.simultaneous.phase_margin_deg
        );
        compare_robustness(id, py, m, &mut dev);
    }
    eprintln!(
        "SUMMARY robustness vs python {}: {} loops ({n_stable} stable, {n_unstable} unstable), \
         control.disk_margins used: {}",
        out["versions"],
        loops.len(),
        out["slycot"]
    );
    for (what, (d, at)) in &dev.max {
        eprintln!("  max |diff| {what:<36} {d:.3e}  at {at}");
    }
    assert!(
        dev.failures.is_empty(),
        "{} disagreements with python-control:\n{}",
        dev.failures.len(),
        dev.failures.join("\n")
    );
    assert!(
        n_stable >= 45 && n_unstable >= 5,
        "need >= 45 stable and >= 5 unstable loops: {n_stable} / {n_unstable}"
    );
    // .ci/run installs slycot: python-control's own MIMO `disk_margins` is then a
    // reference of α besides the SVD.
    assert_eq!(
        out["slycot"],
        Value::Bool(true),
        "slycot missing: python-control's disk_margins was not checked; run .ci/run"
    );
}

/// The paper's K, T1, T2 of a loop built from them (every loop of this file).
fn lp_of(rs: &RateSensor) -> dtg_synth::model::LoopParams {
    rs.controller
        .as_pi_double_lag()
        .expect("the loops of these tests are the paper's")
}
