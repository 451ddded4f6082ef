//! The synthesis of a sampled spec, as properties: its design meets the spec on the
//! sampled loop whenever the analog optimum carried to the rate does, and is never worse;
//! no point of a dense grid around it, nor of a coarse grid over the whole box, judged by
//! the exact sampled verifier, is a better met design; as the period tends to 0 its
//! objective approaches the analog optimum's.

use dtg_synth::format::yaml::parse_spec;
use dtg_synth::model::{Controller, RateSensor};
use dtg_synth::spec::Spec;
use dtg_synth::synthesis::{objective_value, synthesize};
use dtg_synth::verify::checks;
use dtg_synth::verify::sampled::verify_sampled;

/// An MG-4 spec of classical requirements plus robustness, at `rate_hz` and `delay`.
fn spec(extra: &str, rate_hz: f64, delay: usize) -> Spec {
    let text = format!(
        "name: s\ngyro: MG-4\nrequirements:\n  bandwidth_hz: 60\n  gain_margin_db: 10\n  \
         phase_margin_deg: 45\n  cross_error_at_hz: 20\n  peak_db: 3\n  disk_margin_deg: 40\n\
         {extra}search: {{K: [0.03, 6.0], T1: [5.0e-4, 0.3], T2: [3.0e-5, 5.0e-3]}}\n\
         sampling: {{rate_hz: {rate_hz}, delay_samples: {delay}}}\n"
    );
    parse_spec("s.yaml", &text).unwrap()
}

/// (met, objective) of `c` on the sampled loop of `spec`.
fn judge(spec: &Spec, c: Controller) -> (bool, f64) {
    let rs = RateSensor::new(spec.gyro.clone(), c);
    let s = spec.sampling.unwrap();
    let m = verify_sampled(&rs, s, &[20.0]).unwrap().metrics;
    let chk = checks::check(&spec.requirements, &rs, None, &m);
    (checks::all_met(&chk), objective_value(spec, &m, &rs))
}

#[test]
fn never_worse_than_the_analog_optimum_carried_to_the_rate() {
    for (rate, delay) in [(2000.0, 0), (4000.0, 1), (8000.0, 2)] {
        let sp = spec("", rate, delay);
        let r = synthesize(&sp);
        let a = r.analog_optimum.as_ref().expect("a sampled synthesis");
        let (met_a, obj_a) = judge(&sp, a.controller.clone());
        let (met, obj) = judge(&sp, r.controller.clone());
        assert_eq!((met, obj), (r.met, r.objective_value), "{rate} Hz/{delay}");
        assert!(
            met || !met_a,
            "{rate} Hz/{delay}: analog optimum met at the rate"
        );
        if met_a {
            assert!(obj <= obj_a, "{rate} Hz/{delay}: {obj} vs analog {obj_a}");
        }
        assert!(met, "{rate} Hz/{delay}: not met");
    }
}

#[test]
fn no_better_point_on_dense_and_coarse_grids() {
    let sp = spec("", 4000.0, 1);
    let r = synthesize(&sp);
    assert!(r.met);
    let p = r.controller.params();
    let mut better = Vec::new();
    // ±4 % around the optimum in each parameter, 7 points per axis
    let f = |i: usize| (0.04 * (i as f64 - 3.0) / 3.0).exp();
    for i in 0..7 {
        for j in 0..7 {
            for k in 0..7 {
                let c = r
                    .controller
                    .with_params(&[p[0] * f(i), p[1] * f(j), p[2] * f(k)]);
                let (met, obj) = judge(&sp, c);
                if met && obj < r.objective_value * (1.0 - 1e-3) {
                    better.push((i, j, k, obj));
                }
            }
        }
    }
    // the whole box, 9 points per axis in log scale
    let g = |lo: f64, hi: f64, i: usize| lo * (hi / lo).powf(i as f64 / 8.0);
    for i in 0..9 {
        for j in 0..9 {
            for k in 0..9 {
                let c =
                    r.controller
                        .with_params(&[g(0.03, 6.0, i), g(5e-4, 0.3, j), g(3e-5, 5e-3, k)]);
                let (met, obj) = judge(&sp, c);
                if met && obj < r.objective_value * (1.0 - 1e-3) {
                    better.push((i + 100, j, k, obj));
                }
            }
        }
    }
    assert!(
        better.is_empty(),
        "design {} %, better met points {better:?}",
        r.objective_value
    );
}

#[test]
fn a_vanishing_period_approaches_the_analog_optimum() {
    let sp = spec("", 1e6, 0);
    let r = synthesize(&sp);
    let a = r.analog_optimum.as_ref().unwrap();
    assert!(r.met && a.met);
    let rel = (r.objective_value - a.objective_value).abs() / a.objective_value;
    assert!(
        rel < 2e-3,
        "{} vs analog {}",
        r.objective_value,
        a.objective_value
    );
}
