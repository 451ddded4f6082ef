//! Benchmarks of the verifier: full metrics of the MG-4 catalog loop, and the requirement
//! checks on top of them. `cargo bench --bench metrics`.

use criterion::{criterion_group, criterion_main, Criterion};
use dtg_synth::model::RateSensor;
use dtg_synth::spec::Requirement;
use dtg_synth::spec::Requirements;
use dtg_synth::{model::catalog, report, verify, verify::checks};
use std::hint::black_box;

fn mg4() -> RateSensor {
    let e = catalog::find("MG-4").expect("MG-4 in the catalog");
    RateSensor::new(e.gyro, e.lp)
}

fn requirements() -> Requirements {
    {
        let mut r = Requirements::default();
        r.set_limit(Requirement::BandwidthHz, Some(20.0));
        r.set_limit(Requirement::GainMarginDb, Some(6.0));
        r.set_limit(Requirement::PhaseMarginDeg, Some(30.0));
        r.set_limit(Requirement::CrossErrorPct, Some(10.0));
        r.set_limit(Requirement::PeakDb, Some(6.0));
        r.set_limit(Requirement::OvershootPct, Some(50.0));
        r.cross_error_at_hz = 20.0;
        r.cross_error_band_hz = None;
        r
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
    let mut band = requirements();
    band.cross_error_band_hz = Some([0.0, 20.0]);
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
