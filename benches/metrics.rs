//! Benchmarks of the verifier: full metrics of the MG-4 catalog loop, and the requirement
//! checks on top of them. `cargo bench --bench metrics`.

use criterion::{criterion_group, criterion_main, Criterion};
use dtg_synth::model::RateSensor;
use dtg_synth::spec::Requirements;
use dtg_synth::{model::catalog, report, verify, verify::checks};
use std::hint::black_box;

fn mg4() -> RateSensor {
    let e = catalog::find("MG-4").expect("MG-4 in the catalog");
    RateSensor::new(e.gyro, e.lp)
}

fn requirements() -> Requirements {
    Requirements {
        bandwidth_hz: Some(20.0),
        gain_margin_db: Some(6.0),
        phase_margin_deg: Some(30.0),
        cross_error_pct: Some(10.0),
        cross_error_at_hz: 20.0,
        cross_error_band_hz: None,
        peak_db: Some(6.0),
        overshoot_pct: Some(50.0),
        ..Default::default()
    }
}

fn bench_verify(c: &mut Criterion) {
    let rs = mg4();
    c.bench_function("verify MG-4 catalog loop (full metrics)", |b| {
        b.iter(|| verify::verify(black_box(&rs), None, black_box(&[20.0, 70.0])))
    });
    let m = verify::verify(&rs, None, &[20.0, 70.0]);
    let req = requirements();
    c.bench_function("checks MG-4 (point requirements)", |b| {
        b.iter(|| checks::check(black_box(&req), black_box(&rs), None, black_box(&m)))
    });
    let band = Requirements {
        cross_error_band_hz: Some([0.0, 20.0]),
        ..requirements()
    };
    c.bench_function("checks MG-4 (cross error over a band)", |b| {
        b.iter(|| checks::check(black_box(&band), black_box(&rs), None, black_box(&m)))
    });
    c.bench_function("verify + checks + JSON report MG-4", |b| {
        b.iter(|| {
            let m = verify::verify(black_box(&rs), None, &[20.0]);
            let chk = checks::check(&req, &rs, None, &m);
            black_box(report::metrics_json(&rs, None, &m, &[]));
            black_box(checks::all_met(&chk))
        })
    });
}

criterion_group!(benches, bench_verify);
criterion_main!(benches);
