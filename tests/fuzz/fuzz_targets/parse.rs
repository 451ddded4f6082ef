//! Fuzz target: arbitrary bytes -> text (lossy UTF-8) -> both YAML parsers (`parse_spec`,
//! `parse_design`, `is_design`) and the validation behind them.
//!
//! Properties: never a panic (libFuzzer reports one as a crash), and whatever passes
//! validation lies inside the documented plausible ranges (docs/hostile-input.md, "Plausible
//! ranges"), so no NaN, infinity or absurd magnitude reaches the numerics.
#![no_main]

use dtg_synth::model::{Gyro, LoopParams};
use dtg_synth::spec::{Requirement, Requirements};
use dtg_synth::format::yaml::{is_design, parse_design, parse_spec};
use libfuzzer_sys::fuzz_target;

/// x in [lo, hi] (so finite).
#[track_caller]
fn within(x: f64, lo: f64, hi: f64, what: &str) {
    assert!(
        x.is_finite() && lo <= x && x <= hi,
        "{what} = {x} passed validation (range [{lo}, {hi}])"
    );
}

fn check_gyro(g: &Gyro) {
    within(g.a, 1e-12, 1.0, "A");
    within(g.h, 1e-9, 10.0, "H");
    within(g.angle_sensor_gain, 1e-9, 1e9, "angle_sensor_gain");
    within(g.torquer_gain, 1e-9, 1e9, "torquer_gain");
    within(g.amplifier_gain, 1e-9, 1e9, "amplifier_gain");
    if let Some(r) = g.rate_range_dps {
        within(r, 1e-6, 1e6, "rate_range_dps");
    }
    within(g.catalog_gain(), 1e-8, 1e8, "K_as·K_amp·K_tq");
}

fn check_loop(lp: &LoopParams) {
    within(lp.k, 1e-9, 1e9, "K");
    within(lp.t1, 1e-9, 1e3, "T1");
    within(lp.t2, 1e-9, 1e3, "T2");
}

fn check_requirements(r: &Requirements) {
    let opt = |v: Option<f64>, lo, hi, what| {
        if let Some(x) = v {
            within(x, lo, hi, what);
        }
    };
    opt(r.limit(Requirement::BandwidthHz), 1e-6, 1e7, "bandwidth_hz");
    opt(r.limit(Requirement::GainMarginDb), 0.0, 200.0, "gain_margin_db");
    opt(r.limit(Requirement::PhaseMarginDeg), 0.0, 180.0, "phase_margin_deg");
    assert!(r.limit(Requirement::PhaseMarginDeg).is_none_or(|x| x < 180.0));
    opt(r.limit(Requirement::CrossErrorPct), 1e-9, 1e4, "cross_error_pct");
    opt(r.limit(Requirement::PeakDb), 0.0, 200.0, "peak_db");
    opt(r.limit(Requirement::OvershootPct), 0.0, 1e4, "overshoot_pct");
    within(r.cross_error_at_hz, 1e-6, 1e7, "cross_error_at_hz");
    if let Some([lo, hi]) = r.cross_error_band_hz {
        within(lo, 0.0, 1e7, "cross_error_band_hz lo");
        within(hi, 1e-6, 1e7, "cross_error_band_hz hi");
        assert!(lo < hi, "empty band [{lo}, {hi}] passed validation");
    }
}

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok(s) = parse_spec("fuzz.yaml", &text) {
        check_gyro(&s.gyro);
        check_requirements(&s.requirements);
        let b = &s.search;
        for ([lo, hi], range, what) in [
            (b.k, (1e-9, 1e9), "search.K"),
            (b.t1, (1e-9, 1e3), "search.T1"),
            (b.t2, (1e-9, 1e3), "search.T2"),
        ] {
            within(lo, range.0, range.1, what);
            within(hi, range.0, range.1, what);
            assert!(lo <= hi, "{what} [{lo}, {hi}] passed validation");
        }
        if let Some(c) = &s.compensator {
            assert!((1..=4).contains(&c.order));
            within(c.band_hz[0], 0.0, 1e7, "compensator.band_hz lo");
            within(c.band_hz[1], 1e-6, 1e7, "compensator.band_hz hi");
            assert!(c.band_hz[0] < c.band_hz[1]);
            within(c.max_gain_db, -200.0, 200.0, "max_gain_db");
            within(c.main_tolerance_pct, 1e-6, 100.0, "main_tolerance_pct");
            if let Some(fs) = c.sample_rate_hz {
                within(fs, 1e-6, 1e10, "sample_rate_hz");
                assert!(fs > 2.0 * c.band_hz[1]);
            }
        }
        if let Some(t) = &s.tolerances {
            for x in [t.a_pct, t.h_pct, t.k_pct] {
                assert!((0.0..50.0).contains(&x), "tolerance {x} passed validation");
            }
        }
    }
    if let Ok(d) = parse_design("fuzz.yaml", &text) {
        check_gyro(&d.gyro);
        check_loop(&d.lp);
        if let Some(r) = &d.requirements {
            check_requirements(r);
        }
        if let Some(c) = &d.compensator {
            for &x in c.num.iter().chain(&c.den) {
                assert!(
                    x == 0.0 || (1e-100..=1e100).contains(&x.abs()),
                    "compensator coefficient {x} passed validation"
                );
            }
            assert!(c.den.iter().any(|&x| x != 0.0));
        }
    }
    let _ = is_design("fuzz.yaml", &text);
});
