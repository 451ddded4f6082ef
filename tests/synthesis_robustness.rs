//! The robustness requirements (simultaneous and disk margins, σ peaks of S
//! and T, least damping, decay rate) and the step overshoot as constraints of the
//! synthesis: on MG-4 (specs/mg4_classic.yaml plus one requirement), each limit is violated by the
//! plain mg4 design, binds the new one, and the verifier (an independent, exact judge)
//! passes it; an impossible limit is reported infeasible with its shortfall.

use dtg_synth::spec::{Requirement, Spec};
use dtg_synth::verify::checks;
use dtg_synth::{format::yaml, synthesis};
use std::path::Path;

fn mg4_with(extra: &str) -> Spec {
    let base = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/mg4_classic.yaml"),
    )
    .unwrap();
    let text = base.replace("  peak_db: 3 ", &format!("{extra}\n  peak_db: 3 "));
    assert_ne!(text, base, "the requirement was inserted");
    yaml::parse_spec("mg4_extra.yaml", &text).unwrap()
}

/// The check of `r` in a list of checks.
fn check_of(chk: &[checks::Check], r: Requirement) -> checks::Check {
    chk.iter().find(|c| c.requirement == r).unwrap().clone()
}

/// (requirement, limit, window): the limit violated by the plain mg4 design and met within
/// `window` (in the requirement's unit) by the design synthesized for it.
const CASES: [(Requirement, f64, f64); 8] = [
    (Requirement::SimultaneousGainMarginDb, 15.0, 0.3),
    (Requirement::SimultaneousPhaseMarginDeg, 30.0, 1.0),
    (Requirement::DiskMarginDb, 6.0, 0.3),
    (Requirement::DiskMarginDeg, 30.0, 1.0),
    (Requirement::SensitivityPeakDb, 6.0, 0.3),
    (Requirement::ComplementaryPeakDb, 6.0, 0.3),
    (Requirement::MinDamping, 0.03, 0.003),
    (Requirement::MinDecayRatePerS, 10.0, 0.1),
];

#[test]
fn each_robustness_requirement_binds_and_is_met_as_verified() {
    let plain = synthesis::synthesize(&mg4_with(""));
    assert!(plain.met);
    for (r, limit, window) in CASES {
        let spec = mg4_with(&format!("  {}: {limit}", r.key()));
        // The plain design, checked against the new requirement, fails it.
        let rs = dtg_synth::model::RateSensor::new(spec.gyro.clone(), plain.controller.clone());
        let chk0 = checks::check(&spec.requirements, &rs, None, &plain.metrics);
        let c0 = check_of(&chk0, r);
        assert!(
            !c0.met,
            "{r}: the plain mg4 design meets {limit} already: {c0:?}"
        );
        let s = synthesis::synthesize(&spec);
        assert!(s.met, "{r} {limit}: {:?}", s.checks);
        // The verifier, run again on the returned loop, agrees, and the limit binds.
        let rs = dtg_synth::model::RateSensor::new(spec.gyro.clone(), s.controller.clone());
        let m = dtg_synth::verify::verify(&rs, None, &[20.0]);
        let chk = checks::check(&spec.requirements, &rs, None, &m);
        assert!(checks::all_met(&chk), "{r}: {chk:?}");
        let c = check_of(&chk, r);
        let v = c.value.unwrap();
        assert!(
            (v - limit).abs() <= window,
            "{r}: {v} not within {window} of {limit}"
        );
    }
}

/// The brief's example: disk phase margin 45° and a sensitivity peak of 6 dB together.
#[test]
fn disk_margin_45_deg_with_sensitivity_6_db_is_met() {
    let spec = mg4_with("  disk_margin_deg: 45\n  sensitivity_peak_db: 6");
    let s = synthesis::synthesize(&spec);
    assert!(s.met, "{:?}", s.checks);
    let d = check_of(&s.checks, Requirement::DiskMarginDeg);
    assert!(d.value.unwrap() >= 45.0 && d.value.unwrap() < 46.0, "{d:?}");
}

/// An impossible limit: infeasible, with the requirement's shortfall (limit − achieved).
#[test]
fn impossible_disk_margin_is_infeasible_with_its_shortfall() {
    let spec = mg4_with("  disk_margin_deg: 85");
    let s = synthesis::synthesize(&spec);
    assert!(!s.met);
    let sf = checks::shortfalls(&s.checks);
    let d = sf
        .iter()
        .find(|x| x.requirement == Requirement::DiskMarginDeg)
        .unwrap();
    let achieved = d.achieved.unwrap();
    assert!(!d.met && achieved < 85.0, "{d:?}");
    assert!((d.shortfall - (85.0 - achieved)).abs() < 1e-12, "{d:?}");
}

/// MG-4 with an overshoot limit of 20 %: met. A limit just below the
/// plain design's overshoot binds: with T1 at its upper bound (0.3 s), the slow pole-zero
/// pair near 1/T1 leaves little room, so the limit is taken 0.0125 % below.
#[test]
fn overshoot_requirement_is_met_and_binds() {
    let plain = synthesis::synthesize(&mg4_with(""));
    let os0 = plain.metrics.loop_channels.step.overshoot_pct;
    let s = synthesis::synthesize(&mg4_with("  overshoot_pct: 20"));
    assert!(s.met, "{:?}", s.checks);
    let limit = os0 - 0.0125;
    let s = synthesis::synthesize(&mg4_with(&format!("  overshoot_pct: {limit}")));
    assert!(s.met, "{:?}", s.checks);
    let v = check_of(&s.checks, Requirement::OvershootPct)
        .value
        .unwrap();
    assert!(
        v <= limit && v > limit - 0.05,
        "{v} vs {limit} (plain {os0})"
    );
}
