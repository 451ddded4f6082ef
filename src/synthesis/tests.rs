//! The optimizer's gridded figures (`Evaluator::eval`) beside the verifier's exact ones at
//! returned designs: the grid must be close to what the verifier will judge (within the
//! back-offs and what one refinement absorbs), figure by figure.

use super::evaluator::{Evaluator, Fast};
use super::frequency::Shape;
use super::{synthesize, Settings};
use crate::model::{catalog, LoopParams, RateSensor};
use crate::spec::Requirement;
use crate::spec::{Objective, Requirements, SearchBounds, Spec};
use crate::verify;

/// MG-4 of specs/mg4.yaml with every robustness requirement stated (loosely, so that all
/// figures are computed) and an overshoot limit.
fn mg4_spec(extra: impl Fn(&mut Requirements)) -> Spec {
    let mut r = Requirements::default();
    r.set_limit(Requirement::BandwidthHz, Some(60.0));
    r.set_limit(Requirement::GainMarginDb, Some(10.0));
    r.set_limit(Requirement::PhaseMarginDeg, Some(45.0));
    r.set_limit(Requirement::CrossErrorPct, Some(5.0));
    r.set_limit(Requirement::PeakDb, Some(3.0));
    r.set_limit(Requirement::OvershootPct, Some(100.0));
    r.set_limit(Requirement::SimultaneousGainMarginDb, Some(0.0));
    r.set_limit(Requirement::SimultaneousPhaseMarginDeg, Some(0.0));
    r.set_limit(Requirement::DiskMarginDb, Some(0.0));
    r.set_limit(Requirement::DiskMarginDeg, Some(0.0));
    r.set_limit(Requirement::SensitivityPeakDb, Some(100.0));
    r.set_limit(Requirement::ComplementaryPeakDb, Some(100.0));
    r.set_limit(Requirement::MinDamping, Some(0.0));
    r.set_limit(Requirement::MinDecayRatePerS, Some(0.0));
    r.set_limit(Requirement::SettlingTimeS, Some(1e3));
    extra(&mut r);
    mg4_with("mg4_all", r)
}

/// A spec `name` on MG-4 with the requirements `r`, minimizing the cross error over
/// specs/mg4.yaml's gain range (K in [0.03, 6]; T1, T2 the gyro's default ranges).
pub(super) fn mg4_with(name: &str, r: Requirements) -> Spec {
    let gyro = catalog::find("MG-4").unwrap().gyro;
    Spec {
        controller: Default::default(),
        name: name.into(),
        search: SearchBounds {
            k: [0.03, 6.0],
            ..SearchBounds::default_for(&gyro)
        },
        gyro,
        requirements: r,
        objective: Objective::MinCrossError,
        compensator: None,
        tolerances: None,
        sampling: None,
        electronics: None,
    }
}

fn gridded(spec: &Spec, lp: LoopParams) -> Fast {
    let s = Settings::default();
    let mut ev = Evaluator::new(spec, &s, s.grid.points_per_decade, Shape::DoubleLag);
    let p = crate::model::Controller::from(lp).params();
    let (k, t1, t2) = (p[0], p[1], p[2]);
    ev.eval(k, k / t1, t2)
}

/// Assert |a - b| <= tol with a message.
fn close(what: &str, grid: f64, exact: f64, tol: f64) {
    assert!(
        (grid - exact).abs() <= tol,
        "{what}: grid {grid} vs verifier {exact} (tolerance {tol})"
    );
}

fn compare(spec: &Spec, lp: LoopParams) {
    let f = gridded(spec, lp);
    let rs = RateSensor::new(spec.gyro.clone(), lp);
    let m = verify::verify(&rs, None, &[20.0]);
    assert!(f.stable && m.stable);
    let sm = &m.simultaneous;
    close(
        "simultaneous gm",
        f.sim_gm_db,
        sm.gain_margin_db.unwrap(),
        0.02,
    );
    close(
        "simultaneous pm",
        f.sim_pm_deg,
        sm.phase_margin_deg.unwrap(),
        0.05,
    );
    let rb = &m.robustness;
    close(
        "disk gm",
        f.disk_gm_db,
        rb.disk.gain_margin_db.unwrap(),
        0.02,
    );
    close("disk pm", f.disk_pm_deg, rb.disk.phase_margin_deg, 0.05);
    // grid maxima are below the exact peaks, by little
    close(
        "S peak",
        f.sensitivity_peak_db,
        rb.sensitivity.peak_db,
        0.02,
    );
    close(
        "T peak",
        f.complementary_peak_db,
        rb.complementary.peak_db,
        0.02,
    );
    assert!(f.sensitivity_peak_db <= rb.sensitivity.peak_db + 1e-9);
    close(
        "damping",
        f.min_damping,
        rb.min_damping,
        1e-6 * rb.min_damping,
    );
    close(
        "decay",
        f.decay_per_s,
        rb.min_decay_rate_per_s,
        1e-6 * rb.min_decay_rate_per_s,
    );
    let os = m.loop_channels.step.overshoot_pct;
    close("overshoot", f.overshoot_pct, os, 1e-3 * os.max(1.0));
    let ts = m.loop_channels.step.settling_time_s.unwrap();
    close("settling", f.settling_s, ts, 1e-6 * ts);
    // the loop-at-a-time figures, as before
    let lat = &m.loop_at_a_time;
    close("gm", f.gm_db, lat.gain_margin_db.unwrap(), 0.02);
    close("pm", f.pm_deg, lat.phase_margin_deg.unwrap(), 0.05);
}

/// At the MG-4 catalog loop and at two synthesized designs (one pushed to a high disk
/// margin), the grid's figures are within a few hundredths of the verifier's.
#[test]
fn gridded_figures_close_to_the_verifier() {
    let spec = mg4_spec(|_| {});
    compare(&spec, catalog::find("MG-4").unwrap().lp);
    let r = synthesize(&spec);
    assert!(r.met, "{:?}", r.checks);
    compare(&spec, r.paper_loop().unwrap());
    let spec = mg4_spec(|r| {
        r.set_limit(Requirement::DiskMarginDeg, Some(30.0));
        r.set_limit(Requirement::OvershootPct, Some(20.0));
    });
    let r = synthesize(&spec);
    assert!(r.met, "{:?}", r.checks);
    compare(&spec, r.paper_loop().unwrap());
}

/// A settling requirement the search bounds alone would miss: MG-4 to ±0.1 % within
/// 0.1 s (the design without it creeps, T1 on its bound, to 0.78 s) is met, the
/// verifier's settling time within the limit.
#[test]
fn tight_settling_limit_is_met() {
    let spec = mg4_spec(|r| {
        r.set_limit(Requirement::SettlingTimeS, Some(0.1));
        r.settling_band_pct = 0.1;
    });
    let r = synthesize(&spec);
    assert!(r.met, "{:?}", r.checks);
    let c = r
        .checks
        .iter()
        .find(|c| c.requirement == Requirement::SettlingTimeS)
        .unwrap();
    assert!(c.met && c.value.unwrap() <= 0.1, "{c:?}");
}

/// No margin hidden in the design: in `tight_settling_limit_is_met` the gain margin and
/// the settling time bind. The gridded problem alone keeps 0.01 dB and 0.05 % from them;
/// polished, the gain margin binds at the user's 10 dB to 1e-5 dB, and the settling time,
/// whose exact figure the step onto both limits reaches second, within 2e-4 of 0.1 s.
#[test]
fn a_binding_limit_binds_at_the_users_number() {
    let spec = mg4_spec(|r| {
        r.set_limit(Requirement::SettlingTimeS, Some(0.1));
        r.settling_band_pct = 0.1;
    });
    let r = synthesize(&spec);
    let value = |req: Requirement| {
        let c = r.checks.iter().find(|c| c.requirement == req).unwrap();
        assert!(c.met, "{c:?}");
        c.value.unwrap()
    };
    assert!(r.met);
    let gm = value(Requirement::GainMarginDb);
    assert!((10.0..10.0 + 1e-5).contains(&gm), "{gm}");
    let ts = value(Requirement::SettlingTimeS);
    assert!((0.1 * (1.0 - 2e-4)..=0.1).contains(&ts), "{ts}");
}

/// MG-4 without the requirements that need roots: no warm state, so `merits` runs in
/// parallel.
fn mg4_without_roots() -> Spec {
    mg4_spec(|r| {
        r.set_limit(Requirement::OvershootPct, None);
        r.set_limit(Requirement::MinDamping, None);
        r.set_limit(Requirement::MinDecayRatePerS, None);
        r.set_limit(Requirement::SettlingTimeS, None);
    })
}

/// Points (u = (ln kp, ln ki), T2) over the search box, stable and unstable ones.
fn box_points(spec: &Spec) -> Vec<([f64; 2], f64)> {
    let b = &spec.search;
    let mut v = Vec::new();
    for &k in &[b.k[0], 0.06, 0.1, 0.2, 0.4, 1.5, b.k[1]] {
        let [t1_lo, t1_hi] = b.range("T1").unwrap();
        let [t2_lo, t2_hi] = b.range("T2").unwrap();
        for &t1 in &[t1_lo, 0.02, t1_hi] {
            for &t2 in &[t2_lo, 3e-4, t2_hi] {
                v.push(([k.ln(), (k / t1).ln()], t2));
            }
        }
    }
    v
}

/// `merits` (in parallel, the lag factors of each T2 looked up or computed) gives bit for
/// bit the merits and constraints of `merit` called one after the other, with the same
/// evaluation count; and a merit is `UNSTABLE_MERIT` exactly where the verifier's own
/// stability test (the roots of the characteristic polynomial) says unstable.
#[test]
fn batch_merits_equal_sequential_merits_and_unstable_points_are_the_verifiers() {
    batch_equals_sequential(&mg4_without_roots(), false);
}

/// The same with roots asked for (decay rate, damping, overshoot) and cold root starts,
/// as in the basin scan: each point's merit is that of a fresh evaluator's first
/// evaluation, in parallel or not.
#[test]
fn cold_started_batch_merits_equal_fresh_evaluators() {
    let spec = mg4_spec(|_| {});
    assert!(spec
        .requirements
        .limit(Requirement::MinDecayRatePerS)
        .is_some());
    let s = Settings::default();
    assert!(
        Evaluator::new(&spec, &s, s.grid.points_per_decade, Shape::DoubleLag).carries_warm_state()
    );
    batch_equals_sequential(&spec, true);
    let points = box_points(&spec);
    let got = Evaluator::new(&spec, &s, s.grid.points_per_decade, Shape::DoubleLag)
        .without_warm_starts()
        .merits(&points);
    for (&(u, t2), (m, _, _)) in points.iter().zip(got) {
        let fresh =
            Evaluator::new(&spec, &s, s.grid.points_per_decade, Shape::DoubleLag).merit(u, t2);
        assert_eq!(m.to_bits(), fresh.0.to_bits(), "merit at {u:?}, {t2}");
    }
}

fn batch_equals_sequential(spec: &Spec, cold: bool) {
    let spec = spec.clone();
    let s = Settings::default();
    let points = box_points(&spec);
    let new = || {
        let ev = Evaluator::new(&spec, &s, s.grid.points_per_decade, Shape::DoubleLag);
        if cold {
            ev.without_warm_starts()
        } else {
            ev
        }
    };
    let (mut par, mut seq) = (new(), new());
    assert!(!par.carries_warm_state());
    // a current lag table for one T2 first, as in a linearization
    par.merit(points[1].0, points[1].1);
    seq.merit(points[1].0, points[1].1);
    let got = par.merits(&points);
    assert_eq!(got.len(), points.len());
    let (mut stable, mut unstable) = (0, 0);
    for (&(u, t2), (m, o, g)) in points.iter().zip(got) {
        let (m1, o1, g1) = seq.merit(u, t2);
        assert_eq!(m.to_bits(), m1.to_bits(), "merit at {u:?}, {t2}");
        let lp = LoopParams {
            k: u[0].exp(),
            t1: (u[0] - u[1]).exp(),
            t2,
        };
        let exact = verify::verify(&RateSensor::new(spec.gyro.clone(), lp), None, &[20.0]);
        assert_eq!(
            m >= super::evaluator::UNSTABLE_MERIT,
            !exact.stable,
            "{lp:?}"
        );
        if exact.stable {
            stable += 1;
            assert_eq!(o.to_bits(), o1.to_bits());
            assert_eq!(g.len(), g1.len());
            for (a, b) in g.iter().zip(&g1) {
                assert_eq!((a.0, a.1.to_bits()), (b.0, b.1.to_bits()));
            }
        } else {
            unstable += 1;
        }
    }
    assert!(
        stable >= 5 && unstable >= 5,
        "{stable} stable, {unstable} unstable"
    );
    assert_eq!(par.evaluations, seq.evaluations);
}

/// The complex loop's crossings are looked for only when a simultaneous margin is asked
/// for; its peaks (disk margin, σ peaks) are the same bits either way.
#[test]
fn complex_peaks_do_not_depend_on_the_simultaneous_margins() {
    let with = mg4_without_roots();
    let mut without = with.clone();
    without
        .requirements
        .set_limit(Requirement::SimultaneousGainMarginDb, None);
    without
        .requirements
        .set_limit(Requirement::SimultaneousPhaseMarginDeg, None);
    let lp = catalog::find("MG-4").unwrap().lp;
    let (a, b) = (gridded(&with, lp), gridded(&without, lp));
    assert!(a.sim_gm_db.is_finite() && a.sim_pm_deg.is_finite());
    assert_eq!((b.sim_gm_db, b.sim_pm_deg), (f64::INFINITY, f64::INFINITY));
    for (x, y) in [
        (a.disk_gm_db, b.disk_gm_db),
        (a.disk_pm_deg, b.disk_pm_deg),
        (a.sensitivity_peak_db, b.sensitivity_peak_db),
        (a.complementary_peak_db, b.complementary_peak_db),
        (a.pm_deg, b.pm_deg),
        (a.cross_pct, b.cross_pct),
    ] {
        assert_eq!(x.to_bits(), y.to_bits());
    }
}
