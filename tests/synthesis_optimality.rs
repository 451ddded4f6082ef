//! Optimality of the synthesis against a brute-force search over (K, T1, T2) inside the
//! same bounds, every candidate judged by the verifier (exact crossings, polynomial roots)
//! and its requirement checks — the optimizer's gridded shortcuts play no part.
//!
//! The brute force (tests/common/brute_force.rs) is a log grid of the box, then a pattern
//! search (all 26 neighbour directions, step halved down to 1/64 of a grid cell) from each
//! of its best few distinct grid points, still judged by the verifier: the optimum of such
//! specs lies on the boundary of the feasible set, which a grid alone only approaches to
//! within a cell. Every returned design must be feasible and within 1 % of the brute-force
//! optimum (or better), and the optimizer must not call "infeasible" a spec the brute force
//! meets. The cases run in parallel threads; `--nocapture` shows the table.

mod common;

use common::brute_force::{brute_force, judged, DENSE};
use dtg_synth::spec::Requirement;
use dtg_synth::spec::{Objective, Requirements, SearchBounds, Spec};
use dtg_synth::{model::catalog, synthesis};

/// Relative optimality tolerance.
const TOLERANCE: f64 = 0.01;

/// One case: a spec, and a label saying what it varies.
struct Case {
    label: String,
    spec: Spec,
}

fn spec(gyro: &str, req: Requirements, objective: Objective) -> Spec {
    let g = catalog::find(gyro).unwrap().gyro;
    Spec {
        controller: Default::default(),
        name: "t".into(),
        search: SearchBounds::default_for(&g),
        gyro: g,
        requirements: req,
        objective,
        compensator: None,
        tolerances: None,
        sampling: None,
        electronics: None,
    }
}

fn case(label: &str, s: Spec) -> Case {
    Case {
        label: label.into(),
        spec: s,
    }
}

/// One row of the table: the case's outcome, and what is wrong with it (if anything).
struct Row {
    label: String,
    objective: Objective,
    optimizer: Option<f64>,
    brute: Option<f64>,
    evaluations: usize,
    failure: Option<String>,
}

fn run_case(c: &Case) -> Row {
    let s = &c.spec;
    let r = synthesis::synthesize(s);
    let bf = brute_force(s, &DENSE);
    let sign = if s.objective == Objective::MaxPhaseMargin {
        -1.0
    } else {
        1.0
    };
    // The verifier, called afresh on the returned loop, judges it.
    let fresh = judged(
        s,
        [
            r.paper_loop().expect("paper loop").k.ln(),
            r.paper_loop().expect("paper loop").t1.ln(),
            r.paper_loop().expect("paper loop").t2.ln(),
        ],
    );
    let failure = match (bf, fresh) {
        (None, _) => Some("brute force found no feasible point: case too hard".to_string()),
        (Some(_), None) => Some(format!(
            "optimizer's design {:?} is infeasible",
            r.paper_loop().expect("paper loop")
        )),
        (Some((b, _)), Some(v)) if v > b + TOLERANCE * b.abs() => Some(format!(
            "objective {} worse than brute force {} by more than 1 % ({:?})",
            sign * v,
            sign * b,
            r.paper_loop().expect("paper loop")
        )),
        _ if !r.met => Some("verified feasible but reported unmet".into()),
        _ => None,
    };
    Row {
        label: c.label.clone(),
        objective: s.objective,
        optimizer: fresh.map(|v| sign * v),
        brute: bf.map(|b| sign * b.0),
        evaluations: r.record.evaluations,
        failure,
    }
}

/// Run the cases on every core, print the table, fail on any bad row.
fn run_all(cases: &[Case]) {
    let rows = common::parallel_map(cases, run_case);
    let f = |x: Option<f64>| x.map_or("infeasible".to_string(), |v| format!("{v:.5}"));
    eprintln!(
        "{:<44} {:<15} {:>12} {:>12} {:>8} {:>6}",
        "spec", "objective", "optimizer", "brute force", "gap %", "evals"
    );
    let mut bad = Vec::new();
    for r in &rows {
        let gap = match (r.optimizer, r.brute) {
            (Some(o), Some(b)) if r.objective == Objective::MaxPhaseMargin => {
                format!("{:+.2}", 100.0 * (b - o) / b)
            }
            (Some(o), Some(b)) => format!("{:+.2}", 100.0 * (o - b) / b),
            _ => "-".into(),
        };
        eprintln!(
            "{:<44} {:<15} {:>12} {:>12} {:>8} {:>6}{}",
            r.label,
            r.objective.name(),
            f(r.optimizer),
            f(r.brute),
            gap,
            r.evaluations,
            if r.failure.is_some() { "  FAIL" } else { "" }
        );
        if let Some(why) = &r.failure {
            bad.push(format!("{}: {why}", r.label));
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

fn mg4_req() -> Requirements {
    {
        let mut r = Requirements::default();
        r.set_limit(Requirement::BandwidthHz, Some(60.0));
        r.set_limit(Requirement::GainMarginDb, Some(10.0));
        r.set_limit(Requirement::PhaseMarginDeg, Some(45.0));
        r.set_limit(Requirement::CrossErrorPct, Some(5.0));
        r.set_limit(Requirement::PeakDb, Some(3.0));
        r.cross_error_at_hz = 20.0;
        r
    }
}

/// Classical margins and a bandwidth (the family where T1's upper bound binds).
fn margins_bw(bw_hz: f64, gm_db: f64, pm_deg: f64) -> Requirements {
    {
        let mut r = Requirements::default();
        r.set_limit(Requirement::BandwidthHz, Some(bw_hz));
        r.set_limit(Requirement::GainMarginDb, Some(gm_db));
        r.set_limit(Requirement::PhaseMarginDeg, Some(pm_deg));
        r
    }
}

fn with_t1_max(mut s: Spec, t1_max: f64) -> Spec {
    s.search.t1[1] = t1_max;
    s
}

fn with_bounds(mut s: Spec, k: [f64; 2], t1: [f64; 2], t2: [f64; 2]) -> Spec {
    s.search = SearchBounds {
        k,
        t1,
        t2,
        ..s.search
    };
    s
}

/// A family where T1's upper bound binds at 0.04-0.06 s, with a
/// gain margin of 10 dB or less and the bandwidth binding; MG-4 and KIND 05-91.
fn issue_family() -> Vec<Case> {
    let cross = Objective::MinCrossError;
    let mg4 = |t1_max: f64, gm_db: f64, pm_deg: f64, bw_hz: f64| {
        case(
            &format!("MG-4 T1<={t1_max} gm{gm_db} pm{pm_deg} bw{bw_hz}"),
            with_t1_max(
                spec("MG-4", margins_bw(bw_hz, gm_db, pm_deg), cross),
                t1_max,
            ),
        )
    };
    let kind = |t1_max: f64, gm_db: f64, pm_deg: f64, bw_hz: f64| {
        case(
            &format!("KIND T1<={t1_max} gm{gm_db} pm{pm_deg} bw{bw_hz}"),
            with_t1_max(
                spec("KIND 05-91", margins_bw(bw_hz, gm_db, pm_deg), cross),
                t1_max,
            ),
        )
    };
    vec![
        mg4(0.04, 6.0, 60.0, 60.0),
        mg4(0.04, 8.0, 60.0, 60.0),
        mg4(0.05, 10.0, 60.0, 60.0),
        mg4(0.06, 10.0, 55.0, 80.0),
        mg4(0.05, 10.0, 45.0, 100.0),
        kind(0.05, 10.0, 45.0, 198.0),
        kind(0.04, 8.0, 60.0, 120.0),
        kind(0.04, 9.0, 50.0, 150.0),
    ]
}

/// Every gyro, the three objectives, wide and narrow boxes, classical requirements only.
fn classical() -> Vec<Case> {
    let (cross, gain, phase) = (
        Objective::MinCrossError,
        Objective::MinGain,
        Objective::MaxPhaseMargin,
    );
    let gvk6 = {
        let mut r = Requirements::default();
        r.set_limit(Requirement::BandwidthHz, Some(53.0));
        r.set_limit(Requirement::GainMarginDb, Some(10.0));
        r.set_limit(Requirement::PhaseMarginDeg, Some(45.0));
        r.set_limit(Requirement::CrossErrorPct, Some(6.0));
        r
    };
    let kind = margins_bw(198.0, 10.0, 45.0);
    vec![
        case("MG-4 wide mg4.yaml", spec("MG-4", mg4_req(), cross)),
        case("MG-4 wide mg4.yaml", spec("MG-4", mg4_req(), gain)),
        case("MG-4 wide mg4.yaml", spec("MG-4", mg4_req(), phase)),
        case("GVK-6 wide bw53 cross6", spec("GVK-6", gvk6.clone(), cross)),
        case("KIND wide gm10 pm45 bw198", spec("KIND 05-91", kind, gain)),
        case(
            "GVK-3 wide gm10 pm45 bw30",
            spec("GVK-3", margins_bw(30.0, 10.0, 45.0), cross),
        ),
        case(
            "GVK-3 narrow-K gm12 pm50 bw25",
            with_bounds(
                spec("GVK-3", margins_bw(25.0, 12.0, 50.0), phase),
                [5.0, 20.0],
                [5e-4, 0.3],
                [3e-5, 5e-3],
            ),
        ),
        case(
            "GVK-16 wide gm10 pm45 bw60",
            spec("GVK-16", margins_bw(60.0, 10.0, 45.0), cross),
        ),
        case(
            "GVK-16 narrow-T1 gm10 pm45 bw60",
            with_bounds(
                spec("GVK-16", margins_bw(60.0, 10.0, 45.0), gain),
                [0.056, 5.6],
                [0.01, 0.04],
                [3e-5, 5e-3],
            ),
        ),
        case(
            "GVK-6 narrow-T2 gm10 pm45 cross6",
            with_bounds(
                spec("GVK-6", gvk6.clone(), phase),
                [0.43, 43.0],
                [5e-4, 0.3],
                [5e-4, 1.5e-3],
            ),
        ),
        case(
            "MG-4 narrow-all mg4.yaml",
            with_bounds(
                spec("MG-4", mg4_req(), cross),
                [0.2, 0.6],
                [0.01, 0.1],
                [4e-4, 1.5e-3],
            ),
        ),
        case(
            "KIND narrow-K gm10 pm45 bw198",
            with_bounds(
                spec("KIND 05-91", margins_bw(198.0, 10.0, 45.0), cross),
                [2.0, 6.0],
                [5e-4, 0.3],
                [3e-5, 5e-3],
            ),
        ),
        case(
            "GVK-3 band cross 5-20 Hz gm10 pm45 bw30",
            spec(
                "GVK-3",
                {
                    let mut r = margins_bw(30.0, 10.0, 45.0);
                    r.cross_error_band_hz = Some([5.0, 20.0]);
                    r
                },
                cross,
            ),
        ),
        case(
            "MG-4 overshoot20 gm10 pm45 bw60",
            spec(
                "MG-4",
                {
                    let mut r = margins_bw(60.0, 10.0, 45.0);
                    r.set_limit(Requirement::OvershootPct, Some(20.0));
                    r
                },
                gain,
            ),
        ),
        case(
            "GVK-16 narrow-all gm6 pm40 bw60",
            with_bounds(
                spec("GVK-16", margins_bw(60.0, 6.0, 40.0), phase),
                [0.2, 2.0],
                [0.005, 0.05],
                [5e-4, 3e-3],
            ),
        ),
    ]
}

/// Cases with the issue-10 robustness requirements, which the optimizer does not enforce
/// yet: the verifier rejects its designs until it does.
fn robust_requirements() -> Vec<Case> {
    let (cross, gain, phase) = (
        Objective::MinCrossError,
        Objective::MinGain,
        Objective::MaxPhaseMargin,
    );
    vec![
        case(
            "MG-4 wide mg4.yaml + disk40 + S6",
            spec(
                "MG-4",
                {
                    let mut r = mg4_req();
                    r.set_limit(Requirement::DiskMarginDeg, Some(40.0));
                    r.set_limit(Requirement::SensitivityPeakDb, Some(6.0));
                    r
                },
                cross,
            ),
        ),
        case(
            "KIND wide bw198 + simultaneous pm40",
            spec(
                "KIND 05-91",
                {
                    let mut r = margins_bw(198.0, 10.0, 45.0);
                    r.set_limit(Requirement::SimultaneousPhaseMarginDeg, Some(40.0));
                    r
                },
                gain,
            ),
        ),
        case(
            "GVK-16 wide bw60 + decay 20/s",
            spec(
                "GVK-16",
                {
                    let mut r = margins_bw(60.0, 10.0, 45.0);
                    r.set_limit(Requirement::MinDecayRatePerS, Some(20.0));
                    r
                },
                phase,
            ),
        ),
        case(
            "GVK-6 narrow-T1 bw53 + simultaneous gm6",
            with_bounds(
                spec(
                    "GVK-6",
                    {
                        let mut r = margins_bw(53.0, 10.0, 45.0);
                        r.set_limit(Requirement::SimultaneousGainMarginDb, Some(6.0));
                        r
                    },
                    cross,
                ),
                [0.43, 43.0],
                [0.01, 0.1],
                [3e-5, 5e-3],
            ),
        ),
    ]
}

#[test]
fn issue_family_reaches_the_best_basin() {
    run_all(&issue_family());
}

#[test]
fn classical_requirements_vs_brute_force() {
    run_all(&classical());
}

#[test]
fn robustness_requirements_vs_brute_force() {
    run_all(&robust_requirements());
}
