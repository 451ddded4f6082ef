//! Pieces shared by the python-control references of sampled loops
//! (tests/sampled_reference.rs, tests/sampled_direct.rs, tests/sampled_compensated.rs):
//! the probe frequencies of the responses and the check of the closed-loop z-poles.

use dtg_synth::spec::sampling::Sampling;
use dtg_synth::verify::sampled::SampledMetrics;
use num_complex::Complex64 as C;
use std::f64::consts::TAU;

/// The frequencies (rad/s) where a sampled loop's responses are compared with python's:
/// 20 Hz, 0.1, 0.5, 0.93 and 1 times Nyquist, and the frequencies of the loop's
/// sensitivity, complementary-sensitivity and disk-margin peaks (clamped to 1e-3 to 1
/// times Nyquist).
pub fn probe_w(sm: &SampledMetrics, s: Sampling) -> Vec<f64> {
    let r = &sm.metrics.robustness;
    let wn = TAU * s.nyquist_hz();
    let mut w = vec![TAU * 20.0, 0.1 * wn, 0.5 * wn, 0.93 * wn, wn];
    for f in [
        r.sensitivity.freq_hz,
        r.complementary.freq_hz,
        r.disk.freq_hz,
    ] {
        w.push((TAU * f.abs()).clamp(1e-3 * wn, wn));
    }
    w
}

/// As many closed-loop z-poles in `sm` as python's `python`, and each of python's within
/// 1e-6 of one of ours.
pub fn assert_poles_match(id: &str, python: &[C], sm: &SampledMetrics) {
    assert_eq!(python.len(), sm.z_poles.len(), "{id}");
    for p in python {
        let near = sm
            .z_poles
            .iter()
            .map(|q| (C::new(q.re, q.im) - p).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(near <= 1e-6, "{id}: pole {p} nearest {near}");
    }
}
