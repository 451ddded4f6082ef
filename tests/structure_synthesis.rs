//! Synthesis of the `pi_lead_lag` and `fixed` structures against brute force, and the
//! lead-lag's promise: its box holds the paper's loop (T3 = 0, T4 = T2), so on the same
//! spec its optimum is never worse than `pi_double_lag`'s.
//!
//! The brute force judges every candidate by the verifier (exact crossings, polynomial
//! roots) and the requirement checks: a log grid of the structure's box (T3 also at 0),
//! then a coordinate pattern search (step halved down to 1/64 of a cell) from its best
//! few points. 20 specs per structure: the five catalog gyros, four requirement mixes.
//! `--nocapture` prints the table.

use dtg_synth::model::controller::FixedLoop;
use dtg_synth::model::{catalog, Controller, RateSensor, Structure};
use dtg_synth::spec::Requirement;
use dtg_synth::spec::{
    cross_report_freqs, Objective, Requirements, SearchBounds, SearchedController, Spec,
};
use dtg_synth::{synthesis, verify, verify::checks};
use std::sync::Mutex;

/// Relative optimality tolerance against the brute force.
const TOLERANCE: f64 = 0.01;
/// Grid points per log axis of the brute force, by parameter name.
fn grid_points(name: &str, structure: Structure) -> usize {
    match (structure, name) {
        (Structure::Fixed, _) => 400,
        (_, "K") => 9,
        (_, "T1") => 5,
        _ => 5,
    }
}
const REFINE_STARTS: usize = 2;
const REFINE_HALVINGS: u32 = 6;

/// The verifier's objective to minimize (phase margin negated), None when unmet.
fn judged(s: &Spec, c: &Controller) -> Option<f64> {
    let rs = RateSensor::new(s.gyro.clone(), c.clone());
    let m = verify::verify(&rs, None, &cross_report_freqs(&s.requirements));
    if !checks::all_met(&checks::check(&s.requirements, &rs, None, &m)) {
        return None;
    }
    let v = synthesis::objective_value(s, &m, &rs);
    Some(match s.objective {
        Objective::MaxPhaseMargin => -v,
        _ => v,
    })
}

/// The structure's controller searched by the spec, at parameter values `x`.
fn controller_at(s: &Spec, x: &[f64]) -> Controller {
    let template: Controller = match &s.controller {
        SearchedController::Fixed(f) => Controller::Fixed(f.clone()),
        SearchedController::PiLeadLag => {
            Controller::PiLeadLag(dtg_synth::model::controller::PiLeadLag {
                k: 1.0,
                t1: 1.0,
                t2: 1.0,
                t3: 0.0,
                t4: 1.0,
            })
        }
        SearchedController::PiDoubleLag => Controller::PiDoubleLag(dtg_synth::model::LoopParams {
            k: 1.0,
            t1: 1.0,
            t2: 1.0,
        }),
    };
    template.with_params(x)
}

/// Per parameter: ln bounds, and whether 0 is a grid value too (a lower bound of 0).
fn axes(s: &Spec) -> Vec<([f64; 2], bool)> {
    s.controller
        .structure()
        .params()
        .iter()
        .map(|p| {
            let [lo, hi] = s.search.range(p.name).expect("bounds");
            if lo == 0.0 {
                // the log axis of a zero-or-positive parameter starts two decades below hi
                ([(hi * 1e-2).ln(), hi.ln()], true)
            } else {
                ([lo.ln(), hi.ln()], false)
            }
        })
        .collect()
}

/// Value of parameter `a` at grid coordinate: index 0 of a zero axis is 0.
fn value(ax: &([f64; 2], bool), n: usize, i: usize) -> f64 {
    let (b, zero) = *ax;
    let (i, n) = if zero {
        if i == 0 {
            return 0.0;
        }
        (i - 1, n - 1)
    } else {
        (i, n)
    };
    (b[0] + (b[1] - b[0]) * i as f64 / (n - 1).max(1) as f64).exp()
}

fn brute_force(s: &Spec) -> Option<(f64, Vec<f64>)> {
    let st = s.controller.structure();
    let ax = axes(s);
    let n: Vec<usize> = st
        .params()
        .iter()
        .zip(&ax)
        .map(|(p, a)| grid_points(p.name, st) + usize::from(a.1))
        .collect();
    let total: usize = n.iter().product();
    let mut pts: Vec<(f64, Vec<f64>)> = Vec::new();
    for mut idx in 0..total {
        let x: Vec<f64> = (0..n.len())
            .map(|a| {
                let i = idx % n[a];
                idx /= n[a];
                value(&ax[a], n[a], i)
            })
            .collect();
        if let Some(v) = judged(s, &controller_at(s, &x)) {
            pts.push((v, x));
        }
    }
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    pts.truncate(REFINE_STARTS);
    let cells: Vec<f64> = ax
        .iter()
        .zip(&n)
        .map(|(a, &k)| (a.0[1] - a.0[0]) / (k - 1).max(1) as f64)
        .collect();
    pts.into_iter()
        .map(|p| pattern_search(s, &ax, &cells, p))
        .min_by(|a, b| a.0.total_cmp(&b.0))
}

/// Coordinate pattern search in ln of each parameter (a parameter at 0 stays there).
fn pattern_search(
    s: &Spec,
    ax: &[([f64; 2], bool)],
    cells: &[f64],
    mut best: (f64, Vec<f64>),
) -> (f64, Vec<f64>) {
    let mut h = 1.0;
    for _ in 0..=REFINE_HALVINGS {
        loop {
            let mut moved = false;
            for a in 0..ax.len() {
                for sign in [-1.0, 1.0] {
                    if best.1[a] == 0.0 {
                        continue;
                    }
                    let mut x = best.1.clone();
                    let lx = (x[a].ln() + sign * h * cells[a]).clamp(ax[a].0[0], ax[a].0[1]);
                    x[a] = lx.exp();
                    if let Some(v) = judged(s, &controller_at(s, &x)) {
                        if v < best.0 - 1e-12 * best.0.abs() {
                            best = (v, x);
                            moved = true;
                        }
                    }
                }
            }
            if !moved {
                break;
            }
        }
        h *= 0.5;
    }
    best
}

/// The four requirement mixes on a catalog gyro, relative to its catalog loop.
fn mixes(gyro: &str) -> Vec<(String, Requirements, Objective)> {
    let e = catalog::find(gyro).expect("catalog gyro");
    let rs = RateSensor::new(e.gyro.clone(), e.lp);
    let m = verify::verify(&rs, None, &[20.0]);
    let bw = m.loop_channels.bandwidth_hz.expect("catalog bandwidth");
    let cross = m.outputs().cross_error_pct[0].1;
    let classic = {
        let mut r = Requirements::default();
        r.set_limit(Requirement::BandwidthHz, Some(0.9 * bw));
        r.set_limit(Requirement::GainMarginDb, Some(10.0));
        r.set_limit(Requirement::PhaseMarginDeg, Some(45.0));
        r.set_limit(Requirement::PeakDb, Some(3.0));
        r
    };
    let robust = {
        let mut r = classic.clone();
        r.set_limit(Requirement::DiskMarginDeg, Some(35.0));
        r.set_limit(Requirement::SensitivityPeakDb, Some(5.0));
        r.set_limit(Requirement::ComplementaryPeakDb, Some(5.0));
        r
    };
    vec![
        (
            format!("{gyro} classic"),
            classic.clone(),
            Objective::MinCrossError,
        ),
        (format!("{gyro} robust"), robust, Objective::MinCrossError),
        (
            format!("{gyro} max PM"),
            {
                let mut r = classic.clone();
                r.set_limit(Requirement::CrossErrorPct, Some(1.2 * cross));
                r
            },
            Objective::MaxPhaseMargin,
        ),
        (
            format!("{gyro} min K"),
            {
                let mut r = classic;
                r.set_limit(Requirement::CrossErrorPct, Some(cross));
                r
            },
            Objective::MinGain,
        ),
    ]
}

fn cases(structure: Structure) -> Vec<(String, Spec)> {
    let mut v = Vec::new();
    for e in catalog::all() {
        for (label, req, objective) in mixes(&e.gyro.name) {
            let controller = match structure {
                Structure::PiLeadLag => SearchedController::PiLeadLag,
                Structure::Fixed => {
                    let (n, d) = Controller::from(e.lp).num_den();
                    SearchedController::Fixed(FixedLoop {
                        k: 1.0,
                        num: n.descending(),
                        den: d.descending(),
                    })
                }
                Structure::PiDoubleLag => SearchedController::PiDoubleLag,
                Structure::Discrete => unreachable!("no spec searches C(z) as a structure"),
            };
            let spec = Spec {
                name: "t".into(),
                search: SearchBounds::default_for_structure(&e.gyro, structure),
                gyro: e.gyro.clone(),
                controller,
                requirements: req,
                objective,
                compensator: None,
                tolerances: None,
                sampling: None,
                electronics: None,
            };
            v.push((label, spec));
        }
    }
    v
}

/// Synthesis vs brute force on every case; the failures, with the table printed.
fn against_brute_force(structure: Structure) {
    let cases = cases(structure);
    assert!(cases.len() >= 20, "{} cases", cases.len());
    let failures = Mutex::new(Vec::new());
    let rows = Mutex::new(Vec::new());
    let next = std::sync::atomic::AtomicUsize::new(0);
    std::thread::scope(|sc| {
        for _ in 0..std::thread::available_parallelism().map_or(2, |n| n.get()) {
            sc.spawn(|| loop {
                let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some((label, s)) = cases.get(i) else {
                    break;
                };
                let r = synthesis::synthesize(s);
                assert_eq!(r.controller.structure(), structure, "{label}");
                let got = judged(s, &r.controller);
                if r.met != got.is_some() {
                    failures.lock().unwrap().push(format!(
                        "{label}: synthesis says met = {}, the verifier {}",
                        r.met,
                        got.is_some()
                    ));
                }
                let bf = brute_force(s);
                let bad = match (got, &bf) {
                    (None, Some((b, _))) => Some(format!("infeasible, brute force {b:.5}")),
                    (Some(g), Some((b, _))) if g > b + TOLERANCE * b.abs() => {
                        Some(format!("{g:.5} worse than brute force {b:.5}"))
                    }
                    _ => None,
                };
                rows.lock().unwrap().push(format!(
                    "{label:<22} synthesis {:>12} brute {:>12}",
                    got.map_or("infeasible".into(), |g| format!("{g:.5}")),
                    bf.as_ref()
                        .map_or("infeasible".into(), |b| format!("{:.5}", b.0)),
                ));
                if let Some(b) = bad {
                    failures.lock().unwrap().push(format!("{label}: {b}"));
                }
            });
        }
    });
    for r in rows.into_inner().unwrap() {
        println!("{r}");
    }
    let f = failures.into_inner().unwrap();
    assert!(f.is_empty(), "{}", f.join("\n"));
}

#[test]
fn lead_lag_synthesis_matches_brute_force() {
    against_brute_force(Structure::PiLeadLag);
}

#[test]
fn fixed_gain_synthesis_matches_brute_force() {
    against_brute_force(Structure::Fixed);
}

/// Every spec in specs/, searched as `pi_lead_lag`: never worse than as `pi_double_lag`
/// (the same met flag or better, and the objective no worse than 1e-6 relative).
#[test]
fn lead_lag_is_never_worse_than_the_paper_loop_on_specs() {
    let mut paths: Vec<_> = std::fs::read_dir("specs")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .collect();
    paths.sort();
    assert!(paths.len() >= 10);
    let mut failures = Vec::new();
    for p in &paths {
        let paper = dtg_synth::format::yaml::read_spec(p).unwrap();
        if paper.controller != SearchedController::PiDoubleLag {
            continue;
        }
        let lead_lag = Spec {
            controller: SearchedController::PiLeadLag,
            ..paper.clone()
        };
        let (a, b) = (
            synthesis::synthesize(&paper),
            synthesis::synthesize(&lead_lag),
        );
        let sign = synthesis::sensitivity::objective_sign(paper.objective);
        let (x, y) = (sign * a.objective_value, sign * b.objective_value);
        println!(
            "{:<28} paper {:>10.5} ({}) lead-lag {:>10.5} ({})",
            p.display(),
            a.objective_value,
            a.met,
            b.objective_value,
            b.met
        );
        if (a.met && !b.met) || (a.met == b.met && y > x + 1e-6 * x.abs()) {
            failures.push(format!(
                "{}: lead-lag {} (met {}) against {} (met {})",
                p.display(),
                b.objective_value,
                b.met,
                a.objective_value,
                a.met
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
