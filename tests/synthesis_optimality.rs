//! Optimality of the synthesis against a dense brute-force search over (K, T1, T2) inside
//! the same bounds, every candidate judged by the verifier (exact crossings, polynomial
//! roots) and its requirement checks — the optimizer's gridded shortcuts play no part.

use dtg_synth::model::{LoopParams, RateSensor};
use dtg_synth::spec::{Objective, Requirements, SearchBounds, Spec};
use dtg_synth::{model::catalog, synthesis, verify, verify::checks};

fn spec(gyro: &str, req: Requirements, objective: Objective) -> Spec {
    let g = catalog::find(gyro).unwrap().gyro;
    Spec {
        name: "t".into(),
        search: SearchBounds::default_for(&g),
        gyro: g,
        requirements: req,
        objective,
        compensator: None,
        tolerances: None,
    }
}

fn logspace(b: [f64; 2], n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| b[0] * (b[1] / b[0]).powf(i as f64 / (n - 1) as f64))
        .collect()
}

/// Best objective over a dense log grid of (K, T1, T2), feasibility by the verifier.
/// Returns (objective, loop) of the best feasible point, or None.
fn brute_force(s: &Spec, n: [usize; 3]) -> Option<(f64, LoopParams)> {
    let cross_hz = dtg_synth::spec::cross_report_freqs(&s.requirements);
    let mut best: Option<(f64, LoopParams)> = None;
    for &t2 in &logspace(s.search.t2, n[2]) {
        for &t1 in &logspace(s.search.t1, n[1]) {
            for &k in &logspace(s.search.k, n[0]) {
                let lp = LoopParams { k, t1, t2 };
                let rs = RateSensor::new(s.gyro.clone(), lp);
                let m = verify::verify(&rs, None, &cross_hz);
                if !checks::all_met(&checks::check(&s.requirements, &rs, None, &m)) {
                    continue;
                }
                let v = synthesis::objective_value(s, &m, &rs);
                let better = match (s.objective, &best) {
                    (_, None) => true,
                    (Objective::MaxPhaseMargin, Some((b, _))) => v > *b,
                    (_, Some((b, _))) => v < *b,
                };
                if better {
                    best = Some((v, lp));
                }
            }
        }
    }
    best
}

fn assert_not_worse(s: &Spec, n: [usize; 3]) {
    let r = synthesis::synthesize(s);
    let bf = brute_force(s, n).expect("brute force found no feasible point: spec too hard");
    eprintln!(
        "{} {:?}: optimizer {:.6} at {:?} ({} LPs) | brute force {:.6} at {:?}",
        s.gyro.name, s.objective, r.objective_value, r.lp, r.record.convex_solves, bf.0, bf.1
    );
    assert!(
        r.met,
        "optimizer returned a design the verifier rejects: {:?}",
        r.checks
    );
    // The verifier, called afresh on the returned loop, agrees.
    let rs = RateSensor::new(s.gyro.clone(), r.lp);
    let m = verify::verify(
        &rs,
        None,
        &dtg_synth::spec::cross_report_freqs(&s.requirements),
    );
    assert!(checks::all_met(&checks::check(
        &s.requirements,
        &rs,
        None,
        &m
    )));
    match s.objective {
        Objective::MaxPhaseMargin => assert!(
            r.objective_value >= 0.99 * bf.0,
            "phase margin {} < 99 % of brute force {}",
            r.objective_value,
            bf.0
        ),
        _ => assert!(
            r.objective_value <= 1.01 * bf.0,
            "objective {} > 101 % of brute force {}",
            r.objective_value,
            bf.0
        ),
    }
}

fn mg4_req() -> Requirements {
    Requirements {
        bandwidth_hz: Some(60.0),
        gain_margin_db: Some(10.0),
        phase_margin_deg: Some(45.0),
        cross_error_pct: Some(5.0),
        peak_db: Some(3.0),
        cross_error_at_hz: 20.0,
        ..Default::default()
    }
}

#[test]
fn mg4_min_cross_error_vs_brute_force() {
    assert_not_worse(
        &spec("MG-4", mg4_req(), Objective::MinCrossError),
        [30, 22, 12],
    );
}

#[test]
fn mg4_min_gain_vs_brute_force() {
    assert_not_worse(&spec("MG-4", mg4_req(), Objective::MinGain), [30, 22, 12]);
}

#[test]
fn mg4_max_phase_margin_vs_brute_force() {
    assert_not_worse(
        &spec("MG-4", mg4_req(), Objective::MaxPhaseMargin),
        [30, 22, 12],
    );
}

#[test]
fn gvk6_min_cross_error_vs_brute_force() {
    let req = Requirements {
        bandwidth_hz: Some(53.0),
        gain_margin_db: Some(10.0),
        phase_margin_deg: Some(45.0),
        cross_error_pct: Some(6.0),
        cross_error_at_hz: 20.0,
        ..Default::default()
    };
    assert_not_worse(&spec("GVK-6", req, Objective::MinCrossError), [30, 22, 12]);
}

#[test]
fn kind_min_gain_vs_brute_force() {
    let req = Requirements {
        bandwidth_hz: Some(198.0),
        gain_margin_db: Some(10.0),
        phase_margin_deg: Some(45.0),
        cross_error_at_hz: 20.0,
        ..Default::default()
    };
    assert_not_worse(&spec("KIND 05-91", req, Objective::MinGain), [30, 22, 12]);
}
