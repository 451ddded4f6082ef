//! The asymmetric 2×2 model of a unit (`model::unit`):
//! * equal channels reduce to the symmetric model: `RateSensor::channels` (the paper's
//!   closed forms, eqs. 3-4) to 1e-10 relative at many frequencies, for rates about x and
//!   about y, and the poles (state-matrix eigenvalues) equal the verifier's (roots of the
//!   characteristic polynomial);
//! * unequal channels against python-control on the real 2×2 system built from eqs. 1-2
//!   with diag(Q_x, Q_y) feedback (tests/python/unit2x2_ref.py): rates and torquer
//!   currents for both inputs to 1e-9 relative (to the larger of main and cross of the same
//!   input), poles to 1e-7 relative.
//!   DTG_PY_DUMP=prefix keeps the script's input as prefix.unit.in.json.
//!   Python-control or numpy missing: the test FAILS and says to run `.ci/run`.

mod common;
use dtg_synth::model::unit::{Axis, Unit, UnitLoop};
use dtg_synth::model::RateSensor;
use dtg_synth::verify::closed_loop_poles;
use num_complex::Complex64 as C;
use serde_json::{json, Value};

fn rel(a: C, b: C) -> f64 {
    (a - b).norm() / b.norm()
}

fn freqs_hz() -> Vec<f64> {
    (0..60)
        .map(|i| 10f64.powf(-1.0 + 4.5 * i as f64 / 59.0))
        .collect()
}

/// Catalog loops and random loops around them, as equal-channel units.
fn symmetric_cases() -> Vec<(RateSensor, UnitLoop)> {
    let mut rs = common::catalog_loops();
    rs.extend(common::random_loops(25, 77));
    rs.into_iter()
        .map(|r| {
            let amp = r.gyro.implied_amplifier_gain(r.controller.gain());
            let ul = UnitLoop::new(Unit::nominal(&r.gyro, amp), &r.controller, None);
            (r, ul)
        })
        .collect()
}

#[test]
fn equal_channels_reduce_to_rate_sensor() {
    let mut worst: f64 = 0.0;
    for (rs, ul) in symmetric_cases() {
        for f in freqs_hz() {
            let ch = rs.channels_hz(f);
            let x = ul.channels_hz(Axis::X, f);
            let y = ul.channels_hz(Axis::Y, f);
            // about y, by the symmetry of eq. 1: main the same, cross of opposite sign
            for (got, want) in [
                (x.main, ch.main),
                (x.cross, ch.cross),
                (y.main, ch.main),
                (y.cross, -ch.cross),
            ] {
                let e = rel(got, want);
                worst = worst.max(e);
                assert!(
                    e < 1e-10,
                    "{} at {f} Hz: {got} vs {want} ({e:e})",
                    rs.gyro.name
                );
            }
        }
    }
    eprintln!("worst relative difference from RateSensor::channels: {worst:e}");
}

#[test]
fn equal_channels_poles_equal_the_verifiers() {
    for (rs, ul) in symmetric_cases() {
        let ours = ul.poles();
        let theirs = closed_loop_poles(&rs);
        assert_eq!(ours.len(), theirs.len());
        for p in &theirs {
            let p = C::new(p.re, p.im);
            let best = ours
                .iter()
                .map(|q| (q - p).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(
                best <= 1e-7 * p.norm(),
                "{}: pole {p} off by {best:e}",
                rs.gyro.name
            );
        }
    }
}

/// Unequal channels: per-channel gains perturbed by up to ±15 %, torquer gains apart.
fn asymmetric_units() -> Vec<UnitLoop> {
    let mut rng = common::XorShift(2026);
    let mut rs = common::catalog_loops();
    rs.extend(common::random_loops(15, 99));
    rs.into_iter()
        .filter(|r| closed_loop_poles(r).iter().all(|p| p.re < 0.0))
        .map(|r| {
            let mut u = Unit::nominal(&r.gyro, r.gyro.implied_amplifier_gain(r.controller.gain()));
            for g in [
                &mut u.angle_sensor_gain,
                &mut u.amplifier_gain,
                &mut u.torquer_gain,
            ] {
                for v in g.iter_mut() {
                    *v *= 0.85 + 0.3 * rng.unif();
                }
            }
            UnitLoop::new(u, &r.controller, None)
        })
        .collect()
}

#[test]
fn asymmetric_unit_agrees_with_python_control() {
    let units = asymmetric_units();
    assert!(units.len() >= 10, "{} stable units", units.len());
    let f = freqs_hz();
    let input = Value::Array(
        units
            .iter()
            .enumerate()
            .map(|(i, ul)| {
                let k = ul.unit.loop_gains();
                json!({"id": i.to_string(), "A": ul.unit.a, "H": ul.unit.h, "Kx": k[0],
                       "Ky": k[1], "ktq_x": ul.unit.torquer_gain[0],
                       "ktq_y": ul.unit.torquer_gain[1], "T1": paper(ul).t1, "T2": paper(ul).t2,
                       "f_hz": f})
            })
            .collect(),
    );
    if let Ok(prefix) = std::env::var("DTG_PY_DUMP") {
        std::fs::write(format!("{prefix}.unit.in.json"), input.to_string()).unwrap();
    }
    let v: Value = common::run_python_json("unit2x2_ref.py", &[], &input);
    let cx = |z: &Value| C::new(z[0].as_f64().unwrap(), z[1].as_f64().unwrap());
    let mut worst: f64 = 0.0;
    for (ul, py) in units.iter().zip(v["units"].as_array().unwrap()) {
        // the channels really differ
        let k = ul.unit.loop_gains();
        assert!((k[0] / k[1] - 1.0).abs() > 1e-3);
        for (fi, &fh) in f.iter().enumerate() {
            let s = C::new(0.0, std::f64::consts::TAU * fh);
            let (g, j) = (ul.rate_response(s), ul.current_response(s));
            let ours = [g[0], g[1], j[0], j[1]];
            let rows = &py["resp"][fi];
            for (o, row) in ours.iter().enumerate() {
                for inp in 0..2 {
                    let want = cx(&rows[o][inp]);
                    // relative to the larger entry of the same input column and kind (rates
                    // 0-1, currents 2-3): far above nutation the cross entries are decades
                    // below the main ones and no state-space evaluation keeps their own
                    // relative accuracy (python-control's is ~1e-7 there entry-wise, 5e-13
                    // column-wise, against a 40-digit mpmath solve of eq. 2)
                    let pair = 2 * (o / 2);
                    let norm = cx(&rows[pair][inp])
                        .norm()
                        .max(cx(&rows[pair + 1][inp]).norm());
                    let e = (row[inp] - want).norm() / norm;
                    worst = worst.max(e);
                    assert!(
                        e < 1e-9,
                        "unit {} {fh} Hz out {o} in {inp}: {e:e}",
                        py["id"]
                    );
                }
            }
        }
        let pp: Vec<C> = py["poles"].as_array().unwrap().iter().map(cx).collect();
        let ours = ul.poles();
        assert_eq!(pp.len(), ours.len());
        for p in &pp {
            let best = ours
                .iter()
                .map(|q| (q - p).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(best <= 1e-7 * p.norm(), "pole {p} off by {best:e}");
        }
    }
    eprintln!("worst relative difference from python-control: {worst:e}");
}

#[test]
fn equal_channels_compensated_outputs_equal_the_verifiers() {
    use dtg_synth::model::Compensator;
    use dtg_synth::verify::outputs_hz;
    // a first-order decoupling compensator C = 2e-4 s/(1e-3 s + 1), the shape of eq. 4's
    // cross channel at low frequency
    let comp = Compensator {
        num: vec![2e-4, 0.0],
        den: vec![1e-3, 1.0],
    };
    for (rs, ul) in symmetric_cases().into_iter().take(5) {
        let ul = UnitLoop::new(ul.unit, &rs.controller, Some(comp.clone()));
        for f in freqs_hz() {
            let s = C::new(0.0, std::f64::consts::TAU * f);
            let g = ul.compensated_rate_response(s);
            let (main, cross) = outputs_hz(&rs, Some(&comp), f);
            assert!(rel(g[0][0], main) < 1e-10, "{} {f} Hz main", rs.gyro.name);
            assert!(rel(g[1][0], cross) < 1e-9, "{} {f} Hz cross", rs.gyro.name);
            // without the compensator the outputs differ (it does act)
            assert!(rel(ul.rate_response(s)[1][0], cross) > 1e-6);
        }
    }
}

#[test]
fn an_unstable_unit_is_refused_by_the_bench_simulation() {
    use dtg_synth::model::adc::table2;
    use dtg_synth::model::bench_sim::{simulate_bench, tests_of_plan, AdcModel, BenchSimError};
    let rs = &common::catalog_loops()[1];
    let mut u = Unit::nominal(
        &rs.gyro,
        rs.gyro.implied_amplifier_gain(rs.controller.gain()),
    );
    // a loop gain 1000 times the design's in one channel
    u.amplifier_gain[0] *= 1000.0;
    let ul = UnitLoop::new(u, &rs.controller, None);
    let max_re = ul
        .poles()
        .iter()
        .map(|p| p.re)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(max_re > 0.0, "{max_re}");
    let adc = AdcModel {
        module: table2()[0].clone(),
        sample_rate_hz: 2000.0,
        quantise: true,
        noise_rms_lsb: 0.5,
    };
    let r = simulate_bench(
        &ul,
        &tests_of_plan(&[(1.0, 1.0)]),
        &adc,
        &Default::default(),
    );
    assert!(matches!(r, Err(BenchSimError::Unstable { .. })), "{r:?}");
}

/// The paper's W(s) of a unit loop: the python reference rebuilds it from T1, T2.
fn paper(ul: &UnitLoop) -> dtg_synth::model::LoopParams {
    ul.shape.as_pi_double_lag().expect("the paper's loop")
}
