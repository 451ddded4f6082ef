use super::*;
use crate::model::lti::Time;

fn close(a: Complex64, b: Complex64, rel: f64) -> bool {
    (a - b).norm() <= rel * b.norm().max(1e-300)
}

/// One controller of each kind: the paper's, a lead-lag with and without its zero, fixed
/// loops with real roots (realized by sections) and with a complex pair (canonical form).
fn samples() -> Vec<Controller> {
    let ll = |t3: f64| PiLeadLag {
        k: 0.3,
        t1: 2e-2,
        t2: 7e-4,
        t3,
        t4: 5e-4,
    };
    let fixed = |k: f64, num: Vec<f64>, den: Vec<f64>| FixedLoop { k, num, den };
    vec![
        Controller::PiDoubleLag(MG4),
        Controller::PiLeadLag(ll(2e-3)),
        Controller::PiLeadLag(ll(0.0)),
        Controller::Fixed(fixed(1.7, vec![3.0, 1.0], vec![1e-6, 2e-4, 1.0, 0.0])),
        Controller::Fixed(fixed(1.0, vec![1.0, 5.0], vec![1.0, 0.4, 100.0, 0.0])),
    ]
}

const MG4: LoopParams = LoopParams {
    k: 0.312,
    t1: 1.5e-2,
    t2: 1e-3,
};

#[test]
fn each_structure_evaluates_its_own_polynomials() {
    let controllers = samples();
    for c in controllers {
        let (n, d) = c.num_den();
        for w in [0.3, 10.0, 628.0, 3000.0, 1e5] {
            let s = Complex64::new(0.0, w);
            assert!(close(c.q(s), n.eval(s) / d.eval(s), 1e-12), "{c:?} at {w}");
            assert!(close(c.transfer_function().freq_response(w), c.q(s), 1e-12));
        }
        assert_eq!(c.params().len(), c.structure().params().len());
        assert_eq!(
            Structure::from_name(c.structure().name()),
            Some(c.structure())
        );
    }
}

#[test]
fn lead_lag_at_zero_lead_is_the_papers_loop() {
    let ll = Controller::PiLeadLag(PiLeadLag {
        k: MG4.k,
        t1: MG4.t1,
        t2: MG4.t2,
        t3: 0.0,
        t4: MG4.t2,
    });
    let pd = Controller::PiDoubleLag(MG4);
    for w in [1.0, 100.0, 3000.0, 1e5] {
        let s = Complex64::new(0.0, w);
        assert!(close(ll.q(s), pd.q(s), 1e-14));
    }
}

#[test]
fn fixed_loop_written_from_the_papers_form_is_the_same_q() {
    let (n, d) = Controller::PiDoubleLag(MG4).num_den();
    let f = Controller::Fixed(FixedLoop {
        k: 1.0,
        num: n.descending(),
        den: d.descending(),
    });
    for w in [1.0, 100.0, 3000.0, 1e5] {
        let s = Complex64::new(0.0, w);
        assert!(close(f.q(s), Controller::PiDoubleLag(MG4).q(s), 1e-14));
    }
    // The paper's loop by hand: N = K(T1 s + 1), D = T1 T2² s³ + 2 T1 T2 s² + T1 s.
    assert_eq!(n.descending(), vec![MG4.k * MG4.t1, MG4.k]);
    let (t1, t2) = (MG4.t1, MG4.t2);
    let want = [t1 * t2 * t2, 2.0 * t1 * t2, t1, 0.0];
    for (a, b) in d.descending().iter().zip(want) {
        assert!((a - b).abs() <= 1e-15 * b.abs(), "{a} vs {b}");
    }
    assert_eq!(d.degree(), 3);
    assert_eq!(f.transfer_function().time(), Time::Continuous);
}

#[test]
fn corner_frequencies_are_the_time_constants_inverse() {
    let c = Controller::PiDoubleLag(MG4);
    let v = c.corner_frequencies_rad_s();
    assert_eq!(v.len(), 3);
    assert!((v[0] - 1.0 / MG4.t1).abs() < 1e-9 / MG4.t1);
    assert!((v[1] - 1.0 / MG4.t2).abs() < 1e-6 / MG4.t2);
    assert!((v[2] - 1.0 / MG4.t2).abs() < 1e-6 / MG4.t2);
}

#[test]
fn with_gain_changes_only_the_gain() {
    let c = Controller::PiDoubleLag(MG4).with_gain(0.5);
    assert_eq!(c.params(), vec![0.5, MG4.t1, MG4.t2]);
    assert_eq!(c.loop_gain(), Some(0.5));
}

#[test]
fn zpk_is_q_and_its_bound_holds() {
    let controllers = samples();
    for c in controllers {
        let z = c.zpk();
        let at = |s: Complex64| {
            z.gain * z.zeros.iter().map(|&r| s - r).product::<Complex64>()
                / z.poles.iter().map(|&r| s - r).product::<Complex64>()
        };
        for w in [0.3, 10.0, 628.0, 3000.0, 1e5] {
            let s = Complex64::new(0.0, w);
            assert!(close(at(s), c.q(s), 1e-9), "{c:?} at {w}");
        }
        // The bound over [a, b] is above |Q| on a dense grid of it.
        for (a, b) in [(1.0, 2.0), (50.0, 900.0), (1e3, 1e5), (700.0, 701.0)] {
            let m = z.magnitude_bound(a, b);
            for i in 0..=200 {
                let w = a * (b / a).powf(i as f64 / 200.0);
                assert!(
                    c.q(Complex64::new(0.0, w)).norm() <= m * (1.0 + 1e-12),
                    "{c:?} {a}..{b}"
                );
            }
        }
    }
}

#[test]
fn papers_loop_is_realized_by_its_physical_blocks() {
    // The PI 1 + 1/(T1 s) (state: the integral of the angle), K/(T2 s + 1), 1/(T2 s + 1).
    let (k, t1, t2) = (MG4.k, MG4.t1, MG4.t2);
    let ss = Controller::PiDoubleLag(MG4).state_space().unwrap();
    let want_a = [
        [0.0, 0.0, 0.0],
        [k / (t1 * t2), -1.0 / t2, 0.0],
        [0.0, 1.0 / t2, -1.0 / t2],
    ];
    let want_b = [1.0, k / t2, 0.0];
    for (i, row) in want_a.iter().enumerate() {
        for (j, want) in row.iter().enumerate() {
            assert!(
                (ss.a[(i, j)] - want).abs() <= 1e-12 * want.abs(),
                "A[{i}][{j}]"
            );
        }
        assert!(
            (ss.b[(i, 0)] - want_b[i]).abs() <= 1e-12 * want_b[i].abs(),
            "B[{i}]"
        );
    }
    assert_eq!(
        (ss.c[(0, 0)], ss.c[(0, 1)], ss.c[(0, 2)], ss.d[(0, 0)]),
        (0.0, 0.0, 1.0, 0.0)
    );
}

#[test]
fn every_structures_realization_has_its_response() {
    let controllers = samples();
    for c in controllers {
        let ss = c.state_space().unwrap();
        for w in [0.3, 10.0, 628.0, 3000.0, 1e5] {
            let (a, b) = (ss.freq_response(w), c.q(Complex64::new(0.0, w)));
            assert!(close(a, b, 1e-10), "{c:?} at {w}: {a} vs {b}");
        }
    }
}
