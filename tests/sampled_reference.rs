//! The sampled loop (src/verify/sampled) against python-control (tests/python/sampled_ref.py):
//! the controller maps, the closed-loop z-poles, the loop-at-a-time margins, main and
//! cross on the unit circle, σ_max of S, T and (S − T)/2 (numpy's SVD of the 2×2) and the
//! discrete step, on catalog and random loops across rates 1-20 kHz and delays 0-2, stable
//! and unstable; and, as the period tends to 0, the sampled figures tend to the analog ones.

mod common;

use common::sampled::{assert_poles_match, probe_w};
use common::{catalog_loops, cplx, floats, random_loops, run_python_json};
use dtg_synth::model::RateSensor;
use dtg_synth::spec::sampling::{Discretization, Sampling};
use dtg_synth::verify;
use dtg_synth::verify::sampled::{closed_loop, step_samples, verify_sampled, SampledLoop};
use num_complex::Complex64 as C;
use serde_json::{json, Value};

const METHODS: [Discretization; 4] = [
    Discretization::Tustin,
    Discretization::TustinPrewarp { prewarp_hz: 300.0 },
    Discretization::Zoh,
    Discretization::Matched,
];
const RATES: [f64; 4] = [1000.0, 2500.0, 8000.0, 20000.0];
const STEP_COUNT: usize = 200;

/// The cases: every catalog loop at every rate, delays and maps in turn; random loops.
fn cases() -> Vec<(String, RateSensor, Sampling)> {
    let mut v = Vec::new();
    for (i, rs) in catalog_loops().into_iter().enumerate() {
        for (j, &rate_hz) in RATES.iter().enumerate() {
            let s = Sampling {
                rate_hz,
                delay_samples: (i + j) % 3,
                discretization: METHODS[(i + 2 * j) % 4],
            };
            v.push((format!("{} {rate_hz} Hz", rs.gyro.name), rs.clone(), s));
        }
    }
    for (i, rs) in random_loops(8, 27).into_iter().enumerate() {
        let s = Sampling {
            rate_hz: [1500.0, 4000.0, 12000.0, 20000.0][i % 4],
            delay_samples: i % 3,
            discretization: METHODS[(i + 1) % 4],
        };
        v.push((format!("random {i}"), rs, s));
    }
    v
}

#[test]
fn sampled_loops_match_python_control() {
    let cases = cases();
    let mut input = Vec::new();
    let mut ours = Vec::new();
    for (id, rs, s) in &cases {
        let sm = verify_sampled(rs, *s, &[20.0]).unwrap();
        let w = probe_w(&sm, *s);
        let (n, d) = (rs.controller.num_den().0, rs.controller.num_den().1);
        input.push(json!({
            "id": id, "A": rs.gyro.a, "H": rs.gyro.h,
            "num": n.descending(), "den": d.descending(),
            "rate_hz": s.rate_hz, "delay": s.delay_samples,
            "method": s.discretization.name(), "prewarp_hz": s.discretization.prewarp_hz(),
            "w": w, "dense": 4000, "step_count": STEP_COUNT,
        }));
        ours.push((sm, w));
    }
    let refs = run_python_json("sampled_ref.py", &[], &Value::Array(input));
    let (mut stable, mut unstable) = (0, 0);
    for (((id, rs, s), (sm, w)), r) in cases.iter().zip(&ours).zip(refs.as_array().unwrap()) {
        let m = &sm.metrics;
        // The controller in z.
        for (a, b) in [
            (&sm.controller_z_num, floats(&r["ctrl_num"])),
            (&sm.controller_z_den, floats(&r["ctrl_den"])),
        ] {
            let scale = b.iter().fold(0.0f64, |x, y| x.max(y.abs()));
            assert_eq!(a.len(), b.len(), "{id}: {a:?} vs {b:?}");
            for (x, y) in a.iter().zip(&b) {
                assert!((x - y).abs() <= 1e-9 * scale, "{id}: C(z) {a:?} vs {b:?}");
            }
        }
        // Closed-loop poles: each python pole has one of ours within 1e-6.
        let pp = cplx(&r["poles"]);
        assert_poles_match(id, &pp, sm);
        let max_py = pp.iter().map(|p| p.norm()).fold(0.0, f64::max);
        assert_eq!(m.stable, max_py < 1.0, "{id}: max |z| {max_py}");
        if m.stable {
            stable += 1;
        } else {
            unstable += 1;
            assert!(!sm.unstable_modes.is_empty(), "{id}");
        }
        // Loop-at-a-time margins.
        let close = |a: Option<f64>, b: &Value, tol: f64, what: &str| match (a, b.as_f64()) {
            (Some(x), Some(y)) => assert!((x - y).abs() <= tol, "{id} {s:?}: {what} {x} vs {y}"),
            (None, None) => {}
            (x, _) => panic!("{id}: {what} {x:?} vs {b}"),
        };
        close(m.loop_at_a_time.gain_margin_db, &r["gm_db"], 1e-6, "GM dB");
        close(
            m.loop_at_a_time.phase_margin_deg,
            &r["pm_deg"],
            1e-6,
            "PM deg",
        );
        // Responses on the unit circle.
        let l = SampledLoop::new(rs, *s).unwrap();
        let (main, cross, lx) = (cplx(&r["main"]), cplx(&r["cross"]), cplx(&r["lx"]));
        for (i, &wi) in w.iter().enumerate() {
            let p = l.at(wi);
            // Relative, with an absolute floor where a response vanishes (at Nyquist,
            // Tustin's zero at z = −1).
            let ok = |a: C, b: C| (a - b).norm() <= 1e-7 * b.norm() + 1e-12;
            assert!(
                ok(p.main, main[i]),
                "{id} main at {wi}: {} {}",
                p.main,
                main[i]
            );
            // The cross channel is a small difference of the coupled angles: python's
            // realization evaluated near z = 1 keeps about six digits of it.
            let ok6 = |a: C, b: C| (a - b).norm() <= 1e-6 * b.norm() + 1e-12;
            assert!(
                ok6(p.cross, cross[i]),
                "{id} cross at {wi}: {} {}",
                p.cross,
                cross[i]
            );
            assert!(ok(p.loop_at_a_time, lx[i]), "{id} L_x at {wi}");
            let sig = floats(&r["sigma_at_w"][i]);
            for (a, b) in [p.sigma_s, p.sigma_t, p.sigma_disk].iter().zip(&sig) {
                assert!(
                    (a - b).abs() <= 1e-7 * b.max(1.0),
                    "{id} σ at {wi}: {a} vs {b}"
                );
            }
        }
        // Peaks: ours is the value at our peak frequency (python's SVD there), and no
        // point of python's dense grid is above it.
        let dense = floats(&r["dense_peaks"]);
        let rb = &m.robustness;
        let peaks = [rb.sensitivity.peak_db, rb.complementary.peak_db];
        for (k, (&pk, &dp)) in peaks.iter().zip(&dense).enumerate() {
            let lin = 10f64.powf(pk / 20.0);
            let at_ours = floats(&r["sigma_at_w"][5 + k])[k];
            assert!(
                (lin - at_ours).abs() <= 1e-6 * lin,
                "{id}: peak {k} {lin} vs {at_ours}"
            );
            assert!(
                dp <= lin * (1.0 + 1e-9),
                "{id}: dense peak {k} {dp} above ours {lin}"
            );
        }
        if m.stable {
            let at_ours = floats(&r["sigma_at_w"][7])[2];
            assert!(
                (rb.disk.alpha * at_ours - 1.0).abs() <= 1e-6,
                "{id}: disk α"
            );
            assert!(
                dense[2] * rb.disk.alpha <= 1.0 + 1e-9,
                "{id}: dense disk peak"
            );
        }
        // The discrete step of w_x.
        let cl = closed_loop(&l).unwrap();
        let y = step_samples(&cl, rs.gyro.h, s.sample_period_s(), STEP_COUNT);
        let yp = floats(&r["step"]);
        let scale = yp.iter().fold(1.0f64, |x, v| x.max(v.abs()));
        for (k, (a, b)) in y.iter().zip(&yp).enumerate() {
            assert!((a - b).abs() <= 1e-7 * scale, "{id}: step[{k}] {a} vs {b}");
        }
    }
    assert!(
        stable >= 5 && unstable >= 3,
        "stable {stable}, unstable {unstable}"
    );
}

/// As Ts → 0 (delay 0 and 1, Tustin and ZOH) every figure tends to the analog one: the
/// hold and the delay cost phase in proportion to Ts, so the relative error falls about
/// tenfold from 200 kHz to 2 MHz (at least fivefold, or to rounding), and is below 1 %
/// at 2 MHz. (Between lower rates the error need not fall: where two peaks of |S| are
/// near equal, which one is the larger can switch.)
#[test]
fn sampled_figures_tend_to_the_analog_ones() {
    for rs in catalog_loops() {
        let a = verify::verify(&rs, None, &[20.0]);
        let figures = |m: &verify::Metrics| {
            [
                m.loop_at_a_time.gain_margin_db.unwrap_or(0.0),
                m.loop_at_a_time.phase_margin_deg.unwrap(),
                m.loop_channels.bandwidth_hz.unwrap(),
                m.loop_channels.peak_db,
                m.loop_channels.cross_error_pct[0].1,
                m.robustness.sensitivity.peak_db,
                m.robustness.complementary.peak_db,
                m.robustness.disk.alpha,
                m.robustness.min_damping,
            ]
        };
        let fa = figures(&a);
        for (d, disc) in [(0, Discretization::Tustin), (1, Discretization::Zoh)] {
            let err = |rate_hz: f64| {
                let s = Sampling {
                    rate_hz,
                    delay_samples: d,
                    discretization: disc,
                };
                let m = verify_sampled(&rs, s, &[20.0]).unwrap().metrics;
                assert!(m.stable, "{} at {rate_hz}", rs.gyro.name);
                let f = figures(&m);
                f.iter()
                    .zip(&fa)
                    .map(|(x, y)| (x - y).abs() / y.abs().max(1.0))
                    .collect::<Vec<_>>()
            };
            let (e1, e2) = (err(2e5), err(2e6));
            for i in 0..fa.len() {
                assert!(
                    e2[i] <= 1e-2 && e2[i] <= 0.2 * e1[i] + 1e-7,
                    "{} d={d} figure {i}: errors {} {} (analog {})",
                    rs.gyro.name,
                    e1[i],
                    e2[i],
                    fa[i]
                );
            }
        }
    }
}
