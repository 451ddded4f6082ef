//! Benchmark of the whole `dtg-synth specs/mg4.yaml` path through the library
//! call the CLI makes (`output::run_spec`: parse, synthesis, design.yaml, the report's
//! verification, figures, report.md/html, the atomic writes), into a temporary folder;
//! and of the report alone from the written design.yaml (`dtg-synth report`'s path,
//! which re-verifies the design and its catalog loop). `cargo bench --bench process`.

use criterion::{criterion_group, criterion_main, Criterion};
use dtg_synth::{output, report::ReportOptions};
use std::hint::black_box;
use std::path::Path;

fn bench_process(c: &mut Criterion) {
    let spec = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/mg4.yaml");
    let dir = tempfile::tempdir().expect("temporary folder");
    let (r, _) = output::run_spec(&spec, Some(dir.path())).expect("specs/mg4.yaml runs");
    assert!(r.met, "specs/mg4.yaml is met");
    let design_path = dir.path().join("design.yaml");
    let design = std::fs::read_to_string(&design_path).expect("design.yaml written");
    let mut g = c.benchmark_group("process");
    g.sample_size(20);
    g.bench_function("MG-4 synthesize + write outputs", |b| {
        b.iter(|| output::run_spec(black_box(&spec), Some(dir.path())))
    });
    g.bench_function("MG-4 report of design.yaml (no writes)", |b| {
        b.iter(|| {
            output::report_files_of_text(
                &design_path.display().to_string(),
                black_box(&design),
                &ReportOptions::default(),
            )
        })
    });
    g.finish();
}

criterion_group!(benches, bench_process);
criterion_main!(benches);
