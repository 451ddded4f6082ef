//! The optimizer's gridded figures (`Evaluator::eval`) beside the verifier's exact ones at
//! returned designs: the grid must be close to what the verifier will judge (within the
//! back-offs and what one refinement absorbs), figure by figure.

use super::evaluator::{Evaluator, Fast};
use super::{synthesize, Settings};
use crate::model::{catalog, LoopParams, RateSensor};
use crate::spec::{Objective, Requirements, SearchBounds, Spec};
use crate::verify;

/// MG-4 of specs/mg4.yaml with every robustness requirement stated (loosely, so that all
/// figures are computed) and an overshoot limit.
fn mg4_spec(extra: impl Fn(&mut Requirements)) -> Spec {
    let gyro = catalog::find("MG-4").unwrap().gyro;
    let mut r = Requirements {
        bandwidth_hz: Some(60.0),
        gain_margin_db: Some(10.0),
        phase_margin_deg: Some(45.0),
        cross_error_pct: Some(5.0),
        peak_db: Some(3.0),
        overshoot_pct: Some(100.0),
        simultaneous_gain_margin_db: Some(0.0),
        simultaneous_phase_margin_deg: Some(0.0),
        disk_margin_db: Some(0.0),
        disk_margin_deg: Some(0.0),
        sensitivity_peak_db: Some(100.0),
        complementary_peak_db: Some(100.0),
        min_damping: Some(0.0),
        min_decay_rate_per_s: Some(0.0),
        ..Requirements::default()
    };
    extra(&mut r);
    Spec {
        name: "mg4_all".into(),
        search: SearchBounds {
            k: [0.03, 6.0],
            ..SearchBounds::default_for(&gyro)
        },
        gyro,
        requirements: r,
        objective: Objective::MinCrossError,
        compensator: None,
        tolerances: None,
    }
}

fn gridded(spec: &Spec, lp: LoopParams) -> Fast {
    let s = Settings::default();
    let mut ev = Evaluator::new(spec, &s, s.grid.points_per_decade);
    ev.eval(lp.k, lp.k / lp.t1, lp.t2)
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
    compare(&spec, r.lp);
    let spec = mg4_spec(|r| {
        r.disk_margin_deg = Some(30.0);
        r.overshoot_pct = Some(20.0);
    });
    let r = synthesize(&spec);
    assert!(r.met, "{:?}", r.checks);
    compare(&spec, r.lp);
}
