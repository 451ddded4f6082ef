//! The 2×2 verifier of a unit (`verify::unit`) against the symmetric verifier (`verify`,
//! complex loop) on units with equal channels: every metric must agree (the simultaneous
//! margins from the 2×2 eigenloci against the complex loop over ±ω). The two share no
//! model code (2×2 matrices and the state matrix against the complex loop and the
//! characteristic polynomial), so this checks both. Catalog loops and random loops around
//! them, with and without the committed MG-4 compensator; the step response of both axes
//! too (eigenvectors of the 2×2 state matrix against partial fractions).

mod common;
use dtg_synth::model::unit::{Axis, Unit, UnitLoop};
use dtg_synth::model::{Compensator, RateSensor};
use dtg_synth::verify::unit::{verify_unit, worst_cross_error_pct, Outputs};
use dtg_synth::verify::{self, Margins};
use num_complex::Complex64 as C;

thread_local! {
    /// The largest relative difference seen with a 1e-9 tolerance.
    static WORST: std::cell::Cell<f64> = const { std::cell::Cell::new(0.0) };
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    let e = (a - b).abs() / b.abs().max(1.0);
    if tol <= 1e-9 {
        WORST.with(|w| w.set(w.get().max(e)));
    }
    assert!(e <= tol, "{what}: {a} vs {b} ({e:e})");
}

fn close_opt(a: Option<f64>, b: Option<f64>, tol: f64, what: &str) {
    match (a, b) {
        (Some(a), Some(b)) => close(a, b, tol, what),
        (None, None) => {}
        _ => panic!("{what}: {a:?} vs {b:?}"),
    }
}

/// Margins and every crossing equal.
fn same_margins(a: &Margins, b: &Margins, what: &str) {
    assert_eq!(a.gain_crossings.len(), b.gain_crossings.len(), "{what}");
    assert_eq!(a.phase_crossings.len(), b.phase_crossings.len(), "{what}");
    for (x, y) in a.gain_crossings.iter().zip(&b.gain_crossings) {
        close(x.freq_hz, y.freq_hz, 1e-9, what);
        close(x.phase_margin_deg, y.phase_margin_deg, 1e-9, what);
    }
    for (x, y) in a.phase_crossings.iter().zip(&b.phase_crossings) {
        close(x.freq_hz, y.freq_hz, 1e-9, what);
        close(x.gain_margin_db, y.gain_margin_db, 1e-9, what);
    }
    close_opt(a.gain_margin_db, b.gain_margin_db, 1e-9, what);
    close_opt(a.phase_margin_deg, b.phase_margin_deg, 1e-9, what);
}

/// Margins equal, crossings compared at |f| with |margin|: the symmetric verifier lists the
/// complex loop's crossings over ±ω (signed), the 2×2 eigenloci over ω > 0.
fn same_margins_abs(a: &Margins, b: &Margins, what: &str) {
    // by margin: two branches may cross at the same frequency
    let key =
        |v: &mut Vec<(f64, f64)>| v.sort_by(|x, y| x.1.total_cmp(&y.1).then(x.0.total_cmp(&y.0)));
    let mut ga: Vec<_> = a
        .gain_crossings
        .iter()
        .map(|c| (c.freq_hz.abs(), c.phase_margin_deg.abs()))
        .collect();
    let mut gb: Vec<_> = b
        .gain_crossings
        .iter()
        .map(|c| (c.freq_hz.abs(), c.phase_margin_deg.abs()))
        .collect();
    let mut pa: Vec<_> = a
        .phase_crossings
        .iter()
        .map(|c| (c.freq_hz.abs(), c.gain_margin_db))
        .collect();
    let mut pb: Vec<_> = b
        .phase_crossings
        .iter()
        .map(|c| (c.freq_hz.abs(), c.gain_margin_db))
        .collect();
    for v in [&mut ga, &mut gb, &mut pa, &mut pb] {
        key(v);
    }
    assert_eq!(ga.len(), gb.len(), "{what}: {ga:?} vs {gb:?}");
    assert_eq!(pa.len(), pb.len(), "{what}: {pa:?} vs {pb:?}");
    for (x, y) in ga.iter().zip(&gb).chain(pa.iter().zip(&pb)) {
        close(x.0, y.0, 1e-9, what);
        close(x.1, y.1, 1e-9, what);
    }
    close_opt(a.gain_margin_db, b.gain_margin_db, 1e-9, what);
    close_opt(a.phase_margin_deg, b.phase_margin_deg, 1e-9, what);
}

fn mg4_comp() -> Compensator {
    // results/mg4_comp/design.yaml's shape: a second-order decoupling compensator
    Compensator {
        num: vec![
            -2.661082623326383e-7,
            3.3803741910938523e-4,
            -2.5094181419735524e-5,
        ],
        den: vec![1.2e-7, 7.0e-4, 1.0],
    }
}

fn cases() -> Vec<(RateSensor, Option<Compensator>)> {
    let mut rs = common::catalog_loops();
    rs.extend(common::random_loops(20, 4242));
    let mut out: Vec<_> = rs.iter().cloned().map(|r| (r, None)).collect();
    out.extend(rs.into_iter().take(8).map(|r| (r, Some(mg4_comp()))));
    out
}

#[test]
fn equal_channels_every_metric_equals_the_symmetric_verifiers() {
    let freqs = [20.0, 70.0];
    let mut n_stable = 0;
    let mut worst_peak: f64 = 0.0;
    let (mut worst_step, mut n_steps): (f64, usize) = (0.0, 0);
    for (rs, comp) in cases() {
        let name = rs.gyro.name.clone();
        let amp = rs.gyro.implied_amplifier_gain(rs.controller.gain());
        let ul = UnitLoop::new(Unit::nominal(&rs.gyro, amp), &rs.controller, comp.clone());
        let sym = verify::verify(&rs, comp.as_ref(), &freqs);
        let m = verify_unit(&ul, &freqs);
        assert_eq!(m.stable, sym.stable, "{name}");
        // poles: each of the symmetric verifier's has its twin
        assert_eq!(m.poles.len(), sym.poles.len());
        for p in &sym.poles {
            let d = m
                .poles
                .iter()
                .map(|q| (C::new(q.re, q.im) - C::new(p.re, p.im)).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(
                d <= 1e-8 * (p.re * p.re + p.im * p.im).sqrt(),
                "{name}: pole {p:?}"
            );
        }
        close(m.freq_range_hz[0], sym.freq_range_hz[0], 1e-15, "range");
        close(m.freq_range_hz[1], sym.freq_range_hz[1], 1e-15, "range");
        same_margins_abs(
            &m.simultaneous,
            &sym.simultaneous,
            &format!("{name} simultaneous"),
        );
        for ch in 0..2 {
            same_margins(
                &m.loop_at_a_time[ch],
                &sym.loop_at_a_time,
                &format!("{name} ch {ch}"),
            );
        }
        if sym.stable {
            n_stable += 1;
            let (a, b) = (&m.robustness, &sym.robustness);
            for (x, y, what) in [
                (&a.sensitivity, &b.sensitivity, "S"),
                (&a.complementary, &b.complementary, "T"),
            ] {
                worst_peak = worst_peak.max((x.peak_db - y.peak_db).abs());
                close(x.peak_db, y.peak_db, 1e-9, &format!("{name} {what}"));
                close(
                    x.freq_hz,
                    y.freq_hz.abs(),
                    1e-5,
                    &format!("{name} {what} Hz"),
                );
            }
            close(a.disk.alpha, b.disk.alpha, 1e-9, &format!("{name} disk"));
            close(a.min_damping, b.min_damping, 1e-9, &name);
            close(a.min_decay_rate_per_s, b.min_decay_rate_per_s, 1e-9, &name);
        }
        let sym_outs = [Some(&sym.loop_channels), sym.compensated.as_ref()];
        let outs = [Some(&m.loop_outputs), m.compensated.as_ref()];
        for (o, so) in outs.iter().zip(sym_outs) {
            let (Some(o), Some(so)) = (o, so) else {
                assert!(o.is_none() && so.is_none());
                continue;
            };
            for am in o.iter() {
                let what = format!("{name} axis {:?}", am.axis);
                close_opt(am.bandwidth_hz, so.bandwidth_hz, 1e-9, &what);
                close(am.peak_db, so.peak_db, 1e-9, &what);
                for ((f, v), (g, w)) in am.cross_error_pct.iter().zip(&so.cross_error_pct) {
                    assert_eq!(f, g);
                    close(*v, *w, 1e-9, &what);
                }
                // step: modes of the 2×2 state matrix against partial fractions over the
                // characteristic polynomial's roots, both refined on the exact y(t)
                let (a, b) = (&am.step, &so.step);
                if !sym.stable {
                    assert!(a.overshoot_pct.is_infinite() && b.overshoot_pct.is_infinite());
                    continue;
                }
                for (x, y, q) in [
                    (a.overshoot_pct, b.overshoot_pct, "overshoot"),
                    (a.peak_time_s, b.peak_time_s, "peak time"),
                    (a.final_value, b.final_value, "final value"),
                ] {
                    let e = (x - y).abs() / y.abs().max(1e-300);
                    worst_step = worst_step.max(e);
                    assert!(e < 1e-6, "{what} {q}: {x} vs {y}");
                }
                match (a.settling_time_s, b.settling_time_s) {
                    (Some(x), Some(y)) => {
                        let e = (x - y).abs() / y;
                        worst_step = worst_step.max(e);
                        assert!(e < 1e-6, "{what} settling: {x} vs {y}");
                    }
                    (x, y) => assert_eq!(x.is_some(), y.is_some(), "{what} settling"),
                }
                n_steps += 1;
            }
        }
        // worst cross over a band, both axes
        let roots: Vec<C> = m.poles.iter().map(|p| C::new(p.re, p.im)).collect();
        let which = if comp.is_some() {
            Outputs::Compensated
        } else {
            Outputs::Loop
        };
        let (_, want) = verify::worst_cross_error_pct(&rs, comp.as_ref(), [0.0, 50.0]);
        for ax in [Axis::X, Axis::Y] {
            let (_, got) = worst_cross_error_pct(&ul, which, ax, [0.0, 50.0], &roots);
            close(got, want, 1e-9, &format!("{name} worst cross {ax:?}"));
        }
    }
    assert!(n_stable >= 20, "{n_stable} stable cases");
    eprintln!("worst |Δ peak| S/T vs symmetric verifier: {worst_peak:e} dB");
    eprintln!("step metrics of {n_steps} axes, worst relative difference: {worst_step:e}");
    eprintln!(
        "worst relative difference of any metric: {:e}",
        WORST.with(|w| w.get())
    );
}
