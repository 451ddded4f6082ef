//! Benchmark of the main job: the MG-4 synthesis of specs/mg4.yaml (search, Clarabel LPs,
//! and the final verification). `cargo bench --bench synthesis`.

use criterion::{criterion_group, criterion_main, Criterion};
use dtg_synth::{format::yaml, synthesis};
use std::hint::black_box;
use std::path::Path;

fn bench_synthesis(c: &mut Criterion) {
    let spec = yaml::read_spec(&Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/mg4.yaml"))
        .expect("specs/mg4.yaml");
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
    g.finish();
}

criterion_group!(benches, bench_synthesis);
criterion_main!(benches);
