//! The LTI core (`model::lti`) against python-control (tests/python/lti_ref.py): frequency
//! response, poles, step response, the zero-order-hold discretization and feedback, on
//! systems of a DTG loop's orders and scales and on the published examples of DESIGN.md.

mod common;

use common::{cplx, floats};

use dtg_synth::model::lti::{StateSpace, Time, TransferFunction};
use dtg_synth::model::{catalog, Controller};
use num_complex::Complex64;
use serde_json::{json, Value};

/// Each reference pole has one of ours within `rel` of its magnitude (or 1e-9 absolute).
fn same_poles(ours: &[Complex64], theirs: &[Complex64], rel: f64, id: &str) {
    assert_eq!(ours.len(), theirs.len(), "{id}: pole count");
    for p in theirs {
        let d = ours
            .iter()
            .map(|q| (q - p).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            d <= rel * p.norm().max(1e-9 / rel),
            "{id}: python pole {p} not among {ours:?}"
        );
    }
}

struct Case {
    id: &'static str,
    tf: TransferFunction,
    zoh_ts: Option<f64>,
    t_end: f64,
    steps: usize,
    feedback: Option<(Vec<f64>, Vec<f64>)>,
}

fn cases() -> Vec<Case> {
    let c =
        |num: &[f64], den: &[f64]| TransferFunction::from_descending(num, den, Time::Continuous);
    let e = catalog::find("MG-4").unwrap();
    let q = Controller::from(e.lp).transfer_function();
    vec![
        // python-control margin_test.py: L = 2/(s³ + 3s² + 2s), ZOH at Ts = 0.01 s.
        Case {
            id: "pc_margin_test",
            tf: c(&[2.0], &[1.0, 3.0, 2.0, 0.0]),
            zoh_ts: Some(0.01),
            t_end: 5.0,
            steps: 500,
            feedback: Some((vec![1.0], vec![1.0])),
        },
        // MATLAB allmargin / diskmargin docs: L = 25/(s³ + 10s² + 10s + 10).
        Case {
            id: "matlab_allmargin",
            tf: c(&[25.0], &[1.0, 10.0, 10.0, 10.0]),
            zoh_ts: Some(0.05),
            t_end: 10.0,
            steps: 1000,
            feedback: Some((vec![1.0], vec![1.0])),
        },
        // The MG-4 catalog controller Q(s) (its integrator makes the step a ramp).
        Case {
            id: "mg4_q",
            tf: q.clone(),
            zoh_ts: Some(1e-4),
            t_end: 0.02,
            steps: 400,
            feedback: None,
        },
        // A lightly damped lead-lag of the nutation band, proper with a direct term.
        Case {
            id: "lead_lag_resonance",
            tf: c(&[1e-3, 0.5, 1e4], &[1e-4, 0.2, 1e4]),
            zoh_ts: Some(2e-4),
            t_end: 0.05,
            steps: 500,
            feedback: Some((vec![3.0], vec![1e-3, 1.0])),
        },
        // A sampled loop: 0.2 (z + 0.5)/(z² − 1.2 z + 0.5), Ts = 1 ms.
        Case {
            id: "discrete",
            tf: TransferFunction::from_descending(
                &[0.2, 0.1],
                &[1.0, -1.2, 0.5],
                Time::Discrete {
                    sample_period_s: 1e-3,
                },
            ),
            zoh_ts: None,
            t_end: 0.0,
            steps: 60,
            feedback: Some((vec![0.5], vec![1.0])),
        },
    ]
}

#[test]
fn lti_core_matches_python_control() {
    let cases = cases();
    let w = [0.05, 0.7, 3.0, 40.0, 300.0, 1100.0, 2900.0];
    let input: Vec<Value> = cases
        .iter()
        .map(|c| {
            json!({
                "id": c.id,
                "num": c.tf.num().descending(),
                "den": c.tf.den().descending(),
                "ts": c.tf.time().sample_period_s(),
                "zoh_ts": c.zoh_ts,
                "w": w,
                "t_end": c.t_end,
                "steps": c.steps,
                "feedback": c.feedback.as_ref().map(|(n, d)| json!([n, d])),
            })
        })
        .collect();
    let out = common::run_python_json("lti_ref.py", &[], &Value::Array(input));
    eprintln!("python-control: {}", out["versions"]);
    let systems = out["systems"].as_array().unwrap();
    for (c, py) in cases.iter().zip(systems) {
        let id = c.id;
        let ts = c.tf.time().sample_period_s();
        // Frequency response below Nyquist (python evaluates the same rational at the same point).
        for (wi, want) in w.iter().zip(cplx(&py["freq"])) {
            if ts.is_some_and(|t| *wi >= std::f64::consts::PI / t) {
                continue;
            }
            let got = c.tf.freq_response(*wi);
            assert!(
                (got - want).norm() <= 1e-10 * want.norm(),
                "{id} at {wi}: {got} vs {want}"
            );
        }
        same_poles(&c.tf.poles().unwrap(), &cplx(&py["poles"]), 1e-7, id);
        // Step response: python-control simulates its own realization (scipy lsim / dlsim).
        let (_, y) = c.tf.step_response(c.t_end, c.steps).unwrap();
        let want = floats(&py["step"]);
        assert_eq!(y.len(), want.len(), "{id}: step samples");
        let scale = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        for (k, (a, b)) in y.iter().zip(&want).enumerate() {
            assert!((a - b).abs() <= 1e-7 * scale, "{id}: step[{k}] {a} vs {b}");
        }
        if let Some(zts) = c.zoh_ts {
            let d = StateSpace::from_tf(&c.tf).unwrap().zoh(zts);
            for (wi, want) in w.iter().zip(cplx(&py["zoh_freq"])) {
                if *wi >= std::f64::consts::PI / zts {
                    continue;
                }
                let got = d.freq_response(*wi);
                assert!(
                    (got - want).norm() <= 1e-8 * want.norm(),
                    "{id} ZOH at {wi}: {got} vs {want}"
                );
            }
        }
        if let Some((n, dd)) = &c.feedback {
            let k = TransferFunction::from_descending(n, dd, c.tf.time());
            let cl = c.tf.feedback(&k).unwrap();
            // Same polynomial up to a common factor: compare normalized by the leading term.
            for (ours, key) in [(cl.den(), "feedback_den"), (cl.num(), "feedback_num")] {
                let theirs = floats(&py[key]);
                let a = ours.descending();
                let (la, lb) = (a[0], theirs[0]);
                assert_eq!(a.len(), theirs.len(), "{id}: {key} degree");
                for (x, y) in a.iter().zip(&theirs) {
                    assert!(
                        (x / la - y / lb).abs() <= 1e-12 * (y / lb).abs().max(1.0),
                        "{id}: {key}"
                    );
                }
            }
        }
    }
}
