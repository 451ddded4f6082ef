//! The Nichols and sensitivity figures against independent references: the 2×2 loop
//! L = P C of eqs. (1)-(2) built and inverted here by hand (not through the model's
//! closed forms), the M-circle property |L/(1 + L)| = M, and the verifier's peaks.

use dtg_synth::model::{catalog, RateSensor};
use dtg_synth::report::figures::{
    m_circle_point, nichols_curve, nichols_svg, sensitivity_svg, sigma_max_db, Role, Trace,
};
use dtg_synth::verify;
use num_complex::Complex64;
use std::f64::consts::TAU;

type M2 = [[Complex64; 2]; 2];

fn sensor(name: &str) -> RateSensor {
    let e = catalog::find(name).unwrap();
    RateSensor::new(e.gyro, e.lp)
}

fn mul(a: &M2, b: &M2) -> M2 {
    let mut c = [[Complex64::new(0.0, 0.0); 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j];
        }
    }
    c
}

fn inv(a: &M2) -> M2 {
    let d = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    [[a[1][1] / d, -a[0][1] / d], [-a[1][0] / d, a[0][0] / d]]
}

/// The real 2×2 loop L = P C at s: P = [[A s², H s], [−H s, A s²]]⁻¹, C = Q [[0, 1],
/// [−1, 0]], Q = K (T1 s + 1)/(T1 s (T2 s + 1)²), all from the gyro's and loop's numbers.
fn loop_2x2(rs: &RateSensor, s: Complex64) -> M2 {
    let (a, h) = (rs.gyro.a, rs.gyro.h);
    let lp = rs.controller.as_pi_double_lag().expect("the paper's loop");
    let (k, t1, t2) = (lp.k, lp.t1, lp.t2);
    let q = k * (t1 * s + 1.0) / (t1 * s * (t2 * s + 1.0) * (t2 * s + 1.0));
    let z = Complex64::new(0.0, 0.0);
    let p = inv(&[[a * s * s, h * s], [-h * s, a * s * s]]);
    mul(&p, &[[z, q], [-q, z]])
}

/// Loop-at-a-time: channel 1 broken, channel 2 closed, L_x = L11 − L12 L21/(1 + L22).
fn loop_x(rs: &RateSensor, f_hz: f64) -> Complex64 {
    let l = loop_2x2(rs, Complex64::new(0.0, TAU * f_hz));
    l[0][0] - l[0][1] * l[1][0] / (1.0 + l[1][1])
}

/// Largest singular value of a 2×2 complex matrix, from ‖M‖_F and |det M|.
fn sigma_max(m: &M2) -> f64 {
    let fro2: f64 = m.iter().flatten().map(|z| z.norm_sqr()).sum();
    let det = (m[0][0] * m[1][1] - m[0][1] * m[1][0]).norm();
    ((fro2 + (fro2 * fro2 - 4.0 * det * det).max(0.0).sqrt()) / 2.0).sqrt()
}

fn eye_plus(l: &M2) -> M2 {
    let one = Complex64::new(1.0, 0.0);
    [[one + l[0][0], l[0][1]], [l[1][0], one + l[1][1]]]
}

#[test]
fn nichols_points_are_gain_and_phase_of_the_loop() {
    for name in ["MG-4", "GVK-16"] {
        let rs = sensor(name);
        let f = [0.7, 5.0, 38.0, 150.0, 900.0];
        let pts = nichols_curve(&rs, &f);
        for (&fh, &(ph, g)) in f.iter().zip(&pts) {
            let l = loop_x(&rs, fh);
            let g_ref = 20.0 * l.norm().log10();
            // arg L in (-180, 180], moved into the chart's window [-360, 0).
            let mut ph_ref = l.arg().to_degrees();
            if ph_ref >= 0.0 {
                ph_ref -= 360.0;
            }
            assert!(
                (g - g_ref).abs() < 1e-9,
                "{name} {fh} Hz: {g} vs {g_ref} dB"
            );
            assert!(
                (ph - ph_ref).abs() < 1e-9,
                "{name} {fh} Hz: {ph} vs {ph_ref} deg"
            );
            assert!((-360.0..0.0).contains(&ph));
        }
    }
}

#[test]
fn m_circle_points_have_the_closed_loop_magnitude() {
    for m_db in [0.5, 1.0, 3.0, 6.0, -3.0] {
        for theta in [0.3, 1.7, 3.0, 4.4, 6.0] {
            let (ph, g) = m_circle_point(m_db, theta);
            let l = Complex64::from_polar(10f64.powf(g / 20.0), ph.to_radians());
            let m = (l / (1.0 + l)).norm();
            assert!(
                (20.0 * m.log10() - m_db).abs() < 1e-9,
                "M {m_db} dB, θ {theta}: |L/(1+L)| = {m}"
            );
        }
    }
    // By hand: M = 2 (6.02 dB) at θ = π gives T = -2, L = -2/3: phase -180°, -3.52 dB.
    let (ph, g) = m_circle_point(20.0 * 2f64.log10(), std::f64::consts::PI);
    assert!((ph + 180.0).abs() < 1e-9);
    assert!((g - 20.0 * (2.0f64 / 3.0).log10()).abs() < 1e-9);
}

#[test]
fn sensitivity_curves_are_the_2x2_singular_values_and_peak_at_the_verifier() {
    for name in ["MG-4", "GVK-16", "GVK-3"] {
        let rs = sensor(name);
        let r = verify::robustness(&rs, &verify::closed_loop_poles(&rs));
        // The closed form against σ_max of S and T of the 2×2 loop built here.
        for fh in [0.5, 10.0, 60.0, 200.0, 470.0, 3000.0] {
            let l = loop_2x2(&rs, Complex64::new(0.0, TAU * fh));
            let s = inv(&eye_plus(&l));
            let t = mul(&l, &s);
            let v = sigma_max_db(&rs, fh);
            let s_ref = 20.0 * sigma_max(&s).log10();
            let t_ref = 20.0 * sigma_max(&t).log10();
            assert!(
                (v[0] - s_ref).abs() < 1e-7,
                "{name} S at {fh}: {} vs {s_ref}",
                v[0]
            );
            assert!(
                (v[1] - t_ref).abs() < 1e-7,
                "{name} T at {fh}: {} vs {t_ref}",
                v[1]
            );
        }
        // The curve's maximum on a fine grid around the verifier's peak is its peak.
        let fp = r.sensitivity.freq_hz.abs();
        let best = (0..=4000)
            .map(|i| fp * 10f64.powf(-0.3 + 0.6 * i as f64 / 4000.0))
            .map(|fh| sigma_max_db(&rs, fh)[0])
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(
            (best - r.sensitivity.peak_db).abs() < 2e-3,
            "{name}: curve peak {best} dB, verifier {} dB",
            r.sensitivity.peak_db
        );
        let ft = r.complementary.freq_hz.abs();
        let best_t = (0..=4000)
            .map(|i| ft * 10f64.powf(-0.3 + 0.6 * i as f64 / 4000.0))
            .map(|fh| sigma_max_db(&rs, fh)[1])
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(
            (best_t - r.complementary.peak_db).abs() < 2e-3,
            "{name} T peak"
        );
    }
}

#[test]
fn figures_parse_and_are_deterministic() {
    let rs = sensor("MG-4");
    let cat = sensor("GVK-16");
    let traces = [
        Trace {
            label: "MG-4".into(),
            rs: &rs,
            comp: None,
            role: Role::Design,
        },
        Trace {
            label: "GVK-16".into(),
            rs: &cat,
            comp: None,
            role: Role::Catalog,
        },
    ];
    let m = verify::loop_at_a_time_margins(&rs);
    let a = nichols_svg(&traces, &[(0, &m)]).unwrap();
    assert_eq!(a, nichols_svg(&traces, &[(0, &m)]).unwrap());
    let doc = roxmltree::Document::parse(&a).unwrap();
    let texts: Vec<&str> = doc
        .descendants()
        .filter_map(|n| n.text())
        .map(str::trim)
        .collect();
    // One list line per crossing of the verifier, numbered in its order.
    let n = m.gain_crossings.len() + m.phase_crossings.len();
    assert!(n > 0);
    for k in 1..=n {
        assert!(
            texts
                .iter()
                .any(|t| t.starts_with(&format!("{k} gain crossover"))
                    || t.starts_with(&format!("{k} nutation re-crossing"))
                    || t.starts_with(&format!("{k} phase crossover"))),
            "crossing {k} missing"
        );
    }
    let s = sensitivity_svg(&traces, None).unwrap();
    assert_eq!(s, sensitivity_svg(&traces, None).unwrap());
    let doc = roxmltree::Document::parse(&s).unwrap();
    let r = verify::robustness(&rs, &verify::closed_loop_poles(&rs));
    let alpha = format!("alpha = {:.3}", r.disk.alpha);
    assert!(
        doc.descendants()
            .filter_map(|n| n.text())
            .any(|t| t.contains(&alpha)),
        "{alpha} not annotated"
    );
}
