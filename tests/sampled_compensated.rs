//! The compensated sampled loop, the band cross error and the settling to any band
//! (src/verify/sampled: compensator, outputs, step) against python-control
//! (tests/python/sampled_comp_ref.py): C(z), the z-poles and margins of the loop, the
//! compensated main and cross at 20 Hz, the worst compensated cross error over a band,
//! the compensated step and its settling to several bands; a brute-force simulation of
//! the loop's difference equations for the settling; and, as the period tends to 0, the
//! compensated figures tend to the analog ones.

mod common;

use common::sampled::assert_poles_match;
use common::{catalog_loops, cplx, floats, run_python_json};
use dtg_synth::model::{Compensator, RateSensor};
use dtg_synth::spec::sampling::{Discretization, Sampling};
use dtg_synth::verify;
use dtg_synth::verify::sampled::{
    closed_loop, compensated_closed_loop, settling_time_s, step_samples, verify_sampled_with,
    worst_cross_error_pct, SampledCompensator, SampledLoop,
};
use serde_json::{json, Value};

const METHODS: [Discretization; 4] = [
    Discretization::Tustin,
    Discretization::TustinPrewarp { prewarp_hz: 30.0 },
    Discretization::Zoh,
    Discretization::Matched,
];
const BANDS_PCT: [f64; 4] = [5.0, 1.0, 0.5, 0.05];
const BAND_HZ: [f64; 2] = [0.1, 20.0];

/// The compensator of tests/data/mg4_comp_design.yaml (designed for MG-4 over [0.1, 20] Hz).
fn mg4_comp() -> Compensator {
    let d = dtg_synth::format::yaml::read_design(&std::path::PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/mg4_comp_design.yaml"
    )))
    .unwrap();
    d.compensator.unwrap()
}

/// The loop of tests/data/mg4_comp_design.yaml.
fn mg4_comp_loop() -> RateSensor {
    let d = dtg_synth::format::yaml::read_design(&std::path::PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/mg4_comp_design.yaml"
    )))
    .unwrap();
    RateSensor::new(d.gyro, d.controller)
}

/// A first-order lead on the cross channel: C = 0.02 s/(0.01 s + 1).
fn lead() -> Compensator {
    Compensator {
        num: vec![0.02, 0.0],
        den: vec![0.01, 1.0],
    }
}

/// (id, loop, compensator, sampling): tests/data/mg4_comp_design.yaml at 2-20 kHz, every map and delays
/// 0-2; the catalog loops with either compensator.
fn cases() -> Vec<(String, RateSensor, Compensator, Sampling)> {
    let mut v = Vec::new();
    let rs = mg4_comp_loop();
    for (j, &rate_hz) in [2000.0, 4000.0, 10000.0, 20000.0].iter().enumerate() {
        for (k, &m) in METHODS.iter().enumerate() {
            let s = Sampling {
                rate_hz,
                delay_samples: (j + k) % 3,
                discretization: m,
            };
            v.push((
                format!("mg4_comp {rate_hz} Hz {}", m.name()),
                rs.clone(),
                mg4_comp(),
                s,
            ));
        }
    }
    for (i, rs) in catalog_loops().into_iter().enumerate() {
        let s = Sampling {
            rate_hz: [4000.0, 8000.0, 20000.0][i % 3],
            delay_samples: i % 2,
            discretization: METHODS[i % 4],
        };
        let c = if i % 2 == 0 { mg4_comp() } else { lead() };
        v.push((format!("{} {}", rs.gyro.name, s.rate_hz), rs, c, s));
    }
    for m in SYNTHESIZED_METHODS {
        let (spec, syn) = synthesized(m);
        let c = syn.compensator.expect("a compensator").c;
        let rs = RateSensor::new(spec.gyro, syn.controller);
        let s = spec.sampling.unwrap();
        v.push((format!("synthesized mg4_comp 4 kHz {}", m.name()), rs, c, s));
    }
    v
}

/// The maps a compensator is designed for on a sampled loop (linear in C).
const SYNTHESIZED_METHODS: [Discretization; 3] = [
    Discretization::Tustin,
    Discretization::TustinPrewarp { prewarp_hz: 20.0 },
    Discretization::Zoh,
];

/// specs/mg4_comp.yaml at 4 kHz with one sample of delay, discretized by `m`.
fn sampled_comp_spec(m: Discretization) -> dtg_synth::spec::Spec {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/specs/mg4_comp.yaml");
    let mut spec = dtg_synth::format::yaml::read_spec(std::path::Path::new(path)).unwrap();
    spec.sampling = Some(Sampling {
        rate_hz: 4000.0,
        delay_samples: 1,
        discretization: m,
    });
    spec
}

/// [`sampled_comp_spec`] and its synthesis.
fn synthesized(m: Discretization) -> (dtg_synth::spec::Spec, dtg_synth::synthesis::Synthesis) {
    let spec = sampled_comp_spec(m);
    let syn = dtg_synth::synthesis::synthesize(&spec);
    (spec, syn)
}

/// The compensated main output's step samples, ours.
fn our_step(rs: &RateSensor, c: &Compensator, s: Sampling, count: usize) -> Vec<f64> {
    let l = SampledLoop::new(rs, s).unwrap();
    let sc = SampledCompensator::new(c, s.discretization, s.sample_period_s()).unwrap();
    let ccl = compensated_closed_loop(&closed_loop(&l).unwrap(), &sc).unwrap();
    step_samples(&ccl, rs.gyro.h, s.sample_period_s(), count)
}

/// Samples enough for the tightest band (ten time constants of the slowest mode and then
/// some: ln(1/5e-4) + 3 ≈ 10.6); 200 for an unstable loop.
fn step_count(rs: &RateSensor, s: Sampling) -> usize {
    let m = verify_sampled_with(rs, s, None, &[20.0]).unwrap().metrics;
    match m.stable {
        true => ((11.0 / m.robustness.min_decay_rate_per_s) * s.rate_hz).ceil() as usize + 1,
        false => 200,
    }
}

#[test]
fn compensated_sampled_loops_match_python_control() {
    let cases = cases();
    let mut input = Vec::new();
    for (id, rs, c, s) in &cases {
        let (n, d) = rs.controller.num_den();
        input.push(json!({
            "id": id, "A": rs.gyro.a, "H": rs.gyro.h,
            "num": n.descending(), "den": d.descending(),
            "rate_hz": s.rate_hz, "delay": s.delay_samples,
            "method": s.discretization.name(), "prewarp_hz": s.discretization.prewarp_hz(),
            "comp_num": c.num, "comp_den": c.den,
            "at_hz": [20.0], "band_hz": BAND_HZ,
            "step_count": step_count(rs, *s), "bands_pct": BANDS_PCT,
        }));
    }
    let refs = run_python_json("sampled_comp_ref.py", &[], &Value::Array(input.clone()));
    let (mut stable, mut settled, mut worst_band): (usize, usize, f64) = (0, 0, 0.0);
    for ((id, rs, c, s), (r, inp)) in cases
        .iter()
        .zip(refs.as_array().unwrap().iter().zip(&input))
    {
        let sm = verify_sampled_with(rs, *s, Some(c), &[20.0]).unwrap();
        let m = &sm.metrics;
        // C(z) against python-control's map of C(s) (matched: sampled_ref.py's, from
        // numpy's roots, whose double pole of (τs + 1)² is split by about √ε: 1e-8).
        let tol = match s.discretization {
            Discretization::Matched => 1e-8,
            _ => 1e-9,
        };
        let (zn, zd) = sm.compensator_z.clone().unwrap();
        let (pn, pd) = (floats(&r["comp_num"]), floats(&r["comp_den"]));
        let scale = pn.iter().chain(&pd).fold(0.0f64, |x, y| x.max(y.abs()));
        let pad = |v: &[f64], n: usize| {
            let mut w = vec![0.0; n.saturating_sub(v.len())];
            w.extend_from_slice(v);
            w
        };
        let n = pn.len().max(zn.len());
        for (x, y) in pad(&zn, n).iter().zip(pad(&pn, n).iter()) {
            assert!(
                (x - y).abs() <= tol * scale,
                "{id}: C(z) num {zn:?} vs {pn:?}"
            );
        }
        assert_eq!(zd.len(), pd.len(), "{id}");
        for (x, y) in zd.iter().zip(&pd) {
            assert!(
                (x - y).abs() <= tol * scale,
                "{id}: C(z) den {zd:?} vs {pd:?}"
            );
        }
        // The loop's z-poles and margins (the compensator is outside the loop).
        let pp = cplx(&r["poles"]);
        assert_poles_match(id, &pp, &sm);
        let max_py = pp.iter().map(|p| p.norm()).fold(0.0, f64::max);
        assert_eq!(m.stable, max_py < 1.0, "{id}");
        let close = |a: Option<f64>, b: &Value, what: &str| match (a, b.as_f64()) {
            (Some(x), Some(y)) => assert!((x - y).abs() <= 1e-6, "{id}: {what} {x} vs {y}"),
            (None, None) => {}
            (x, _) => panic!("{id}: {what} {x:?} vs {b}"),
        };
        close(m.loop_at_a_time.gain_margin_db, &r["gm_db"], "GM dB");
        close(m.loop_at_a_time.phase_margin_deg, &r["pm_deg"], "PM deg");
        // Compensated main and cross at 20 Hz. The compensated cross is a small
        // difference, cross − C·main: python's cross keeps about six digits of the loop's
        // (tests/sampled_reference.rs), so the tolerance is 1e-6 of the loop's cross.
        let at = cplx(&r["at"]);
        let co = m.compensated.as_ref().unwrap();
        let (main, cross) = verify::sampled::outputs_hz(rs, *s, Some(c), 20.0).unwrap();
        assert!((main - at[0]).norm() <= 1e-7 * at[0].norm(), "{id}: main");
        let loop_cross_pct = m.loop_channels.cross_error_pct[0].1;
        let tol_pct = 1e-6 * loop_cross_pct;
        assert!(
            100.0 * (cross - at[1]).norm() <= tol_pct,
            "{id}: cross {cross} vs {}",
            at[1]
        );
        let want = 100.0 * at[1].norm();
        let got = co.cross_error_pct[0].1;
        assert!((got - want).abs() <= tol_pct, "{id}: {got} vs {want}");
        // The worst compensated cross error over the band against python's dense, refined
        // maximum, to 1e-6 of the loop's own worst.
        let (f_ours, band_ours) = worst_cross_error_pct(rs, *s, Some(c), BAND_HZ).unwrap();
        let (_, band_loop) = worst_cross_error_pct(rs, *s, None, BAND_HZ).unwrap();
        let band_py = 100.0 * r["band_worst"].as_f64().unwrap();
        let rel = (band_ours - band_py) / band_py;
        worst_band = worst_band.max(rel.abs());
        assert!(
            (band_ours - band_py).abs() <= 1e-6 * band_loop,
            "{id}: band {band_ours} vs {band_py} (at {f_ours} Hz, python {})",
            r["band_at_hz"]
        );
        if !m.stable {
            continue;
        }
        stable += 1;
        // The compensated step, sample by sample.
        let count = inp["step_count"].as_u64().unwrap() as usize;
        let y = our_step(rs, c, *s, count);
        let yp = floats(&r["step"]);
        assert_eq!(y.len(), yp.len(), "{id}");
        let ys = yp.iter().fold(1.0f64, |x, v| x.max(v.abs()));
        for (k, (a, b)) in y.iter().zip(&yp).enumerate() {
            assert!((a - b).abs() <= 1e-7 * ys, "{id}: step[{k}] {a} vs {b}");
        }
        // Settling to each band, ours against the times python's samples give: the same
        // sample, or the next where a sample lies on the band's edge to the rounding of
        // the final value (python takes it at 1 mHz, ours at the search's bottom).
        let one_sample = 1.5 * s.sample_period_s();
        let st = r["settle"].as_array().unwrap();
        for (b, want) in BANDS_PCT.iter().zip(st) {
            let got = settling_time_s(rs, *s, Some(c), *b).unwrap();
            match (got, want.as_f64()) {
                (Some(g), Some(w)) => {
                    settled += 1;
                    assert!(
                        (g - w).abs() <= one_sample,
                        "{id}: settling to {b} %: {g} vs {w}"
                    )
                }
                (None, None) => {}
                (g, _) => panic!("{id}: settling to {b} %: {g:?} vs {want}"),
            }
        }
        // The 2 % and 0.1 % times of the metrics are the same rule's.
        for (b, t) in [
            (2.0, co.step.settling_time_s),
            (0.1, co.step.settling_time_0p1_pct_s),
        ] {
            assert_eq!(settling_time_s(rs, *s, Some(c), b).unwrap(), t, "{id} {b}");
        }
    }
    assert!(
        stable >= 10 && settled >= 30,
        "stable {stable}, settled {settled}"
    );
    eprintln!("band cross error, worst relative difference from python-control: {worst_band:e}");
}

/// A brute-force simulation of the loop's difference equations (the ZOH plant stepped by
/// its matrices, C(z) z^-d on each axis as a direct-form difference equation, the
/// compensator on the measured rates) gives the settling times of `settling_time_s`.
#[test]
fn settling_matches_a_brute_force_simulation() {
    let rs = mg4_comp_loop();
    let c = mg4_comp();
    for (rate_hz, d, m) in [
        (4000.0, 1, Discretization::Tustin),
        (10000.0, 0, Discretization::Zoh),
        (4000.0, 2, Discretization::Matched),
        (2000.0, 0, Discretization::Zoh),
    ] {
        let s = Sampling {
            rate_hz,
            delay_samples: d,
            discretization: m,
        };
        let ts = s.sample_period_s();
        let l = SampledLoop::new(&rs, s).unwrap();
        let sc = SampledCompensator::new(&c, m, ts).unwrap();
        assert!(
            verify_sampled_with(&rs, s, None, &[20.0])
                .unwrap()
                .metrics
                .stable
        );
        let n = step_count(&rs, s);
        for comp in [false, true] {
            let y = brute_step(&l, comp.then_some(&sc), n);
            let (main, _) = verify::sampled::outputs_hz(&rs, s, comp.then_some(&c), 1e-6).unwrap();
            let fv = main.re;
            for b in [5.0, 2.0, 1.0, 0.3, 0.1, 0.05] {
                let band = b / 100.0 * fv.abs();
                let last = y.iter().rposition(|v| (v - fv).abs() > band);
                let want = last.map(|i| (i + 1) as f64 * ts);
                let got = settling_time_s(&rs, s, comp.then_some(&c), b).unwrap();
                match (got, want) {
                    (Some(g), Some(w)) => assert!(
                        (g - w).abs() <= 0.5 * ts,
                        "{rate_hz} {comp} {b} %: {g} vs {w}"
                    ),
                    _ => panic!("{rate_hz} {comp} {b} %: {got:?} vs {want:?}"),
                }
            }
        }
    }
}

/// The main output (compensated by `comp`) for a unit step of w_x, by stepping the
/// plant's ZOH matrices and the difference equations of C(z) z^-d and of the compensator.
fn brute_step(l: &SampledLoop, comp: Option<&SampledCompensator>, n: usize) -> Vec<f64> {
    let ts = l.sample_period_s();
    let h = l.rs.gyro.h;
    let (phi, gam) = (&l.plant.a, &l.plant.b);
    let b = l.controller.num().descending();
    let a = l.controller.den().descending();
    let d = l.sampling.delay_samples;
    // Difference equation of N(z)/D(z) (descending, D monic) on a history: y[k] =
    // Σ b_i u[k − i + (deg D − deg N)] − Σ a_i y[k − i].
    let filter = |b: &[f64], a: &[f64], u: &[f64], y: &[f64]| -> f64 {
        let (na, nb) = (a.len() - 1, b.len() - 1);
        let lag = na - nb;
        let k = u.len() - 1;
        let mut v = 0.0;
        for (i, bi) in b.iter().enumerate() {
            let j = i + lag;
            if j <= k {
                v += bi * u[k - j];
            }
        }
        for (i, ai) in a.iter().enumerate().skip(1) {
            if i <= y.len() {
                v -= ai * y[y.len() - i];
            }
        }
        v
    };
    let mut x = nalgebra::DVector::<f64>::zeros(4);
    let (mut ea, mut eb, mut qa, mut qb) = (vec![], vec![], vec![], vec![]);
    let (mut xs, mut ys, mut cy) = (vec![], vec![], vec![]);
    let mut out = Vec::with_capacity(n);
    let (cb, ca) = match comp {
        Some(c) => (c.tf.num().descending(), c.tf.den().descending()),
        None => (vec![0.0], vec![1.0]),
    };
    for k in 0..n {
        // the sampled angles, the case angle −k Ts added to α
        let alpha = x[0] - k as f64 * ts;
        let beta = x[1];
        ea.push(alpha);
        eb.push(beta);
        let va = filter(&b, &a, &ea, &qa);
        let vb = filter(&b, &a, &eb, &qb);
        qa.push(va);
        qb.push(vb);
        // the delay: the commands of d samples ago
        let (ca_d, cb_d) = if k >= d {
            (qa[k - d], qb[k - d])
        } else {
            (0.0, 0.0)
        };
        let (mx, my) = (-cb_d, ca_d);
        let (wx, wy) = (-my / h, mx / h);
        xs.push(wx);
        ys.push(wy);
        let cv = filter(&cb, &ca, &ys, &cy);
        cy.push(cv);
        out.push(wx + cv);
        let u = nalgebra::DVector::from_vec(vec![mx, my]);
        x = phi * &x + gam * u;
    }
    let _ = xs;
    out
}

/// As Ts → 0 (Tustin, no delay) the compensated figures tend to the analog ones: the
/// compensated cross error at 20 Hz, the worst over [0.1, 20] Hz, the compensated
/// bandwidth and peak, whose relative error falls at least fivefold from 200 kHz to
/// 2 MHz and is below 0.1 % there; and the settling times to 5 %, 2 % and 0.5 %, a last
/// crossing of the band read off the samples, within 0.1 % at 200 kHz and 0.01 % at
/// 2 MHz (measured: 3.3 µs and 1.3 µs off 48.7 ms at 2 %).
#[test]
fn compensated_figures_tend_to_the_analog_ones() {
    let rs = mg4_comp_loop();
    let c = mg4_comp();
    let a = verify::verify(&rs, Some(&c), &[20.0]);
    let ao = a.compensated.as_ref().unwrap();
    let fa = [
        ao.cross_error_pct[0].1,
        verify::worst_cross_error_pct(&rs, Some(&c), BAND_HZ).1,
        ao.bandwidth_hz.unwrap(),
        ao.peak_db,
        verify::settling_time_s(&rs, Some(&c), 5.0).unwrap(),
        ao.step.settling_time_s.unwrap(),
        verify::settling_time_s(&rs, Some(&c), 0.5).unwrap(),
    ];
    let err = |rate_hz: f64| {
        let s = Sampling {
            rate_hz,
            delay_samples: 0,
            discretization: Discretization::Tustin,
        };
        let m = verify_sampled_with(&rs, s, Some(&c), &[20.0])
            .unwrap()
            .metrics;
        let o = m.compensated.unwrap();
        let f = [
            o.cross_error_pct[0].1,
            worst_cross_error_pct(&rs, s, Some(&c), BAND_HZ).unwrap().1,
            o.bandwidth_hz.unwrap(),
            o.peak_db,
            settling_time_s(&rs, s, Some(&c), 5.0).unwrap().unwrap(),
            o.step.settling_time_s.unwrap(),
            settling_time_s(&rs, s, Some(&c), 0.5).unwrap().unwrap(),
        ];
        f.iter()
            .zip(&fa)
            .map(|(x, y)| (x - y).abs() / y.abs())
            .collect::<Vec<_>>()
    };
    let (e1, e2) = (err(2e5), err(2e6));
    for i in 0..fa.len() {
        eprintln!(
            "figure {i}: analog {}, errors {:e} {:e}",
            fa[i], e1[i], e2[i]
        );
        let met = match i >= 4 {
            false => e2[i] <= 1e-3 && e2[i] <= 0.2 * e1[i] + 1e-6,
            true => e1[i] <= 1e-3 && e2[i] <= 1e-4,
        };
        assert!(
            met,
            "figure {i}: errors {} {} (analog {})",
            e1[i], e2[i], fa[i]
        );
    }
}

/// A spec to synthesize on its sampled loop with a band whose top is not below Nyquist is
/// refused on the band's field and line; below Nyquist it is read.
#[test]
fn a_band_above_nyquist_is_refused_on_its_line() {
    let text = |top: f64| {
        format!(
            "name: s\ngyro: MG-4\nrequirements:\n  cross_error_pct: 5\n  cross_error_band_hz: \
             [0.1, {top}]\nsampling:\n  rate_hz: 2000\n"
        )
    };
    let e = dtg_synth::format::yaml::parse_spec("s.yaml", &text(1000.0)).unwrap_err();
    assert_eq!(e.field.as_deref(), Some("requirements.cross_error_band_hz"));
    assert_eq!(e.line, Some(5), "{e}");
    assert!(e.message.contains("Nyquist"), "{e}");
    let s = dtg_synth::format::yaml::parse_spec("s.yaml", &text(999.0)).unwrap();
    assert_eq!(s.requirements.cross_error_band_hz, Some([0.1, 999.0]));
}

/// The compensator designed on the sampled loop: the spec is met on the compensated
/// outputs; the SOCP's worst cross error over its band grid is what the exact verifier
/// finds at those frequencies (C(z) of the mapped basis is C(z) of the map: the maps are
/// linear), so the verifier's worst over the whole band is at least it and, between the
/// grid's points, within 2 % above it; and it beats the loop alone by far.
#[test]
fn a_compensator_is_designed_on_the_sampled_loop() {
    for m in SYNTHESIZED_METHODS {
        let (spec, syn) = synthesized(m);
        assert!(syn.met, "{}: {:?}", m.name(), syn.checks);
        let d = syn.compensator.as_ref().unwrap();
        let bc = syn.band_cross.as_ref().unwrap();
        let exact = bc.compensated.1;
        assert!(
            exact >= d.design_worst_pct * (1.0 - 1e-6) && exact <= 1.02 * d.design_worst_pct,
            "{}: verifier {exact} vs SOCP {}",
            m.name(),
            d.design_worst_pct
        );
        assert!(exact < 0.05 * bc.loop_only.1, "{}: {bc:?}", m.name());
        // The figures the synthesis reports are the sampled verifier's of its design.
        let s = spec.sampling.unwrap();
        let rs = RateSensor::new(spec.gyro.clone(), syn.controller.clone());
        let (_, band) = worst_cross_error_pct(&rs, s, Some(&d.c), BAND_HZ).unwrap();
        assert!((band - exact).abs() <= 1e-12 * exact, "{}", m.name());
        eprintln!(
            "{}: compensated band worst {exact:.5} % (SOCP {:.5} %), loop alone {:.4} %",
            m.name(),
            d.design_worst_pct,
            bc.loop_only.1
        );
    }
}

/// The matched map is not linear in C: no compensator is designed for it, and the spec
/// is refused on its line.
#[test]
fn a_compensator_on_a_matched_loop_is_refused_on_its_line() {
    let d = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/specs/mg4_comp.yaml"))
        .unwrap()
        + "sampling:\n  rate_hz: 4000\n  discretization: matched\n";
    let f = d.path().join("m.yaml");
    std::fs::write(&f, &text).unwrap();
    let e = dtg_synth::format::yaml::read_spec_to_synthesize(&f)
        .unwrap_err()
        .to_string();
    let line = text
        .lines()
        .position(|l| l.contains("discretization"))
        .unwrap()
        + 1;
    assert!(
        e.contains(&format!("m.yaml:{line}: field `sampling.discretization`"))
            && e.contains("matched"),
        "{e}"
    );
}
