//! Benchmark of the main job: the MG-4 synthesis of specs/mg4.yaml (search, Clarabel LPs,
//! and the final verification), alone and with an overshoot or robustness requirements.
//! `cargo bench --bench synthesis`. With `DTG_SYNTH_ITERS=N` in the environment the bench
//! binary only runs N syntheses of specs/mg4.yaml and exits, a fixed amount of work for
//! `perf stat -e instructions:u` or `perf record`.

use criterion::{criterion_group, criterion_main, Criterion};
use dtg_synth::spec::Requirement;
use dtg_synth::{format::yaml, synthesis};
use std::hint::black_box;
use std::path::Path;

fn bench_synthesis(c: &mut Criterion) {
    let spec = yaml::read_spec(&Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/mg4.yaml"))
        .expect("specs/mg4.yaml");
    if let Some(n) = std::env::var("DTG_SYNTH_ITERS")
        .ok()
        .and_then(|v| v.parse::<usize>().ok())
    {
        for _ in 0..n {
            black_box(synthesis::synthesize(black_box(&spec)));
        }
        std::process::exit(0);
    }
    let r = synthesis::synthesize(&spec);
    eprintln!(
        "MG-4 synthesis: met = {}, {} convex solves, {} outer iterations, {} evaluations",
        r.met, r.record.convex_solves, r.record.outer_iterations, r.record.evaluations
    );
    let mut g = c.benchmark_group("synthesis");
    g.sample_size(20);
    g.bench_function("MG-4 specs/mg4.yaml", |b| {
        b.iter(|| synthesis::synthesize(black_box(&spec)))
    });
    // The same spec with a step requirement: the optimizer's own step overshoot
    // (partial fractions over the closed-loop poles) at every evaluation.
    let mut with_os = spec.clone();
    with_os
        .requirements
        .set_limit(Requirement::OvershootPct, Some(20.0));
    assert!(synthesis::synthesize(&with_os).met);
    g.bench_function("MG-4 with overshoot", |b| {
        b.iter(|| synthesis::synthesize(black_box(&with_os)))
    });
    // With the robustness requirements (complex loop at ±ω, poles' damping).
    let mut robust = spec.clone();
    robust
        .requirements
        .set_limit(Requirement::DiskMarginDeg, Some(45.0));
    robust
        .requirements
        .set_limit(Requirement::SensitivityPeakDb, Some(6.0));
    robust
        .requirements
        .set_limit(Requirement::MinDamping, Some(0.01));
    assert!(synthesis::synthesize(&robust).met);
    g.bench_function("MG-4 with disk margin, S peak, damping", |b| {
        b.iter(|| synthesis::synthesize(black_box(&robust)))
    });
    g.finish();
}

criterion_group!(benches, bench_synthesis);
criterion_main!(benches);
