use super::*;
use crate::util::poly::Poly;
use num_complex::Complex64;

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1.0)
}

fn tf(num: &[f64], den: &[f64]) -> TransferFunction {
    TransferFunction::from_descending(num, den, Time::Continuous)
}

#[test]
fn state_space_realization_has_the_transfer_functions_response() {
    // Of a DTG loop's orders and scales: Q of the paper's MG-4 loop, a lead-lag, a biproper one.
    for (n, d) in [
        (
            vec![0.312 * 1.5e-2, 0.312],
            vec![1.5e-2 * 1e-6, 2.0 * 1.5e-2 * 1e-3, 1.5e-2, 0.0],
        ),
        (vec![2.0, 3.0, 4.0], vec![5.0, 6.0, 7.0]),
        (vec![1e-3, 1.0], vec![1e-8, 3e-4, 1.0, 10.0]),
    ] {
        let g = tf(&n, &d);
        let ss = StateSpace::from_tf(&g).unwrap();
        for w in [0.1, 3.0, 100.0, 3e3, 1e5] {
            let (a, b) = (g.freq_response(w), ss.freq_response(w));
            assert!(
                (a - b).norm() <= 1e-9 * a.norm(),
                "{n:?}/{d:?} at {w}: {a} vs {b}"
            );
        }
        let mut p1: Vec<Complex64> = g.poles().unwrap();
        let mut p2 = ss.poles();
        let key = |z: &Complex64| (z.re, z.im);
        p1.sort_by(|a, b| key(a).partial_cmp(&key(b)).unwrap());
        p2.sort_by(|a, b| key(a).partial_cmp(&key(b)).unwrap());
        for (a, b) in p1.iter().zip(&p2) {
            assert!((a - b).norm() <= 1e-6 * a.norm().max(1.0), "{a} vs {b}");
        }
    }
}

#[test]
fn improper_and_zero_denominators_are_errors() {
    assert!(matches!(
        StateSpace::from_tf(&tf(&[1.0, 0.0, 0.0], &[1.0, 1.0])),
        Err(LtiError::Improper {
            num_degree: 2,
            den_degree: 1
        })
    ));
    assert_eq!(
        StateSpace::from_tf(&tf(&[1.0], &[0.0])),
        Err(LtiError::ZeroDenominator)
    );
}

#[test]
fn step_of_a_first_order_lag_is_the_exponential() {
    // 1/(τ s + 1): y = 1 − e^(−t/τ); with a delay d: 0 before d, then shifted.
    let tau = 2e-3;
    let (t, y) = tf(&[1.0], &[tau, 1.0]).step_response(1e-2, 100).unwrap();
    for (ti, yi) in t.iter().zip(&y) {
        assert!(close(*yi, 1.0 - (-ti / tau).exp(), 1e-12), "{ti}: {yi}");
    }
    let delay = 1.234e-3;
    let (t, y) = tf(&[1.0], &[tau, 1.0])
        .with_input_delay(delay)
        .step_response(1e-2, 100)
        .unwrap();
    for (ti, yi) in t.iter().zip(&y) {
        let want = if *ti < delay {
            0.0
        } else {
            1.0 - (-(ti - delay) / tau).exp()
        };
        assert!(close(*yi, want, 1e-12), "{ti}: {yi} vs {want}");
    }
}

#[test]
fn step_of_a_damped_second_order_is_its_closed_form() {
    // ω²/(s² + 2ζω s + ω²), ζ = 0.3: y = 1 − e^(−ζωt)(cos ω_d t + ζ/√(1−ζ²) sin ω_d t).
    let (w, z) = (300.0, 0.3);
    let g = tf(&[w * w], &[1.0, 2.0 * z * w, w * w]);
    let wd = w * (1.0 - z * z).sqrt();
    let (t, y) = g.step_response(0.05, 500).unwrap();
    for (ti, yi) in t.iter().zip(&y) {
        let want = 1.0
            - (-z * w * ti).exp() * ((wd * ti).cos() + z / (1.0 - z * z).sqrt() * (wd * ti).sin());
        assert!((yi - want).abs() < 1e-10, "{ti}: {yi} vs {want}");
    }
    assert!(close(g.dc_gain(), 1.0, 1e-15));
}

#[test]
fn zero_order_hold_of_a_lag_is_exact() {
    // a/(s + a) held for Ts: x[k+1] = e^(−a Ts) x[k] + (1 − e^(−a Ts)) u[k].
    let (a, ts) = (50.0, 1e-3);
    let d = StateSpace::from_tf(&tf(&[a], &[1.0, a])).unwrap().zoh(ts);
    assert_eq!(
        d.time,
        Time::Discrete {
            sample_period_s: ts
        }
    );
    let p = d.poles();
    assert!(close(p[0].re, (-a * ts).exp(), 1e-13) && p[0].im == 0.0);
    // Its frequency response at ω: (1 − e^(−aTs)) / (z − e^(−aTs)), z = e^(jωTs).
    for w in [1.0, 100.0, 2000.0] {
        let zz = Complex64::from_polar(1.0, w * ts);
        let e = (-a * ts).exp();
        let want = (1.0 - e) / (zz - e);
        assert!((d.freq_response(w) - want).norm() < 1e-12 * want.norm());
    }
}

#[test]
fn sampled_transfer_function_with_a_delay() {
    // 0.5/(z − 0.5) delayed two samples: poles 0.5, 0, 0; step y[k] = 1 − 0.5^(k−2) for k ≥ 2.
    let ts = 1e-3;
    let g = TransferFunction::discrete(
        Poly::from_descending(&[0.5]),
        Poly::from_descending(&[1.0, -0.5]),
        ts,
    )
    .with_input_delay(2.0 * ts);
    let mut p = g.poles().unwrap();
    p.sort_by(|a, b| b.re.total_cmp(&a.re));
    assert!(close(p[0].re, 0.5, 1e-14) && p[1].norm() == 0.0 && p[2].norm() == 0.0);
    let (t, y) = g.step_response(0.0, 10).unwrap();
    assert_eq!(t.len(), 11);
    for (k, yk) in y.iter().enumerate() {
        let want = if k < 3 {
            0.0
        } else {
            1.0 - 0.5f64.powi(k as i32 - 2)
        };
        assert!(close(*yk, want, 1e-14), "{k}: {yk} vs {want}");
        assert!(close(t[k], k as f64 * ts, 1e-15));
    }
    // e^(−jωτ) and z^(−2) agree on the unit circle.
    let w = 700.0;
    let zz = Complex64::from_polar(1.0, w * ts);
    let want = 0.5 / (zz - 0.5) / (zz * zz);
    assert!((g.freq_response(w) - want).norm() < 1e-13);
    assert!(matches!(
        g.clone().with_input_delay(0.3 * ts).poles(),
        Err(LtiError::FractionalDelay { .. })
    ));
}

#[test]
fn series_parallel_feedback_by_hand() {
    // G = 1/(s (s + 1)), K = 2: series 2/(s² + s); G/(1 + 2G) = 1/(s² + s + 2).
    let g = tf(&[1.0], &[1.0, 1.0, 0.0]);
    let k = tf(&[2.0], &[1.0]);
    assert_eq!(g.series(&k).unwrap().num().descending(), vec![2.0]);
    let cl = g.feedback(&k).unwrap();
    assert_eq!(cl.den().descending(), vec![1.0, 1.0, 2.0]);
    assert_eq!(cl.num().descending(), vec![1.0]);
    let sum = g.parallel(&k).unwrap();
    for w in [0.3, 2.0, 40.0] {
        let s = Complex64::new(0.0, w);
        let want = 1.0 / (s * (s + 1.0)) + 2.0;
        assert!((sum.freq_response(w) - want).norm() < 1e-14 * want.norm());
    }
    let d = TransferFunction::discrete(
        Poly::from_descending(&[1.0]),
        Poly::from_descending(&[1.0]),
        0.1,
    );
    assert!(matches!(g.series(&d), Err(LtiError::MixedTime { .. })));
    assert!(matches!(
        g.clone().with_input_delay(1e-3).feedback(&k),
        Err(LtiError::DelayInLoop { .. })
    ));
}
