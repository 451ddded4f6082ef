//! Benchmark of a 100-spec sweep through the library's sweep runner (`sweep::run`, the
//! path of `dtg-synth sweep`): shard 1/14 of specs/sweeps/nightly.yaml (every 14th of its
//! 1400 specs: all five gyros, with and without compensator), one worker per core, into a
//! fresh temporary folder each time (a folder with results would resume, not rerun).
//! Flat sampling, 10 samples of one sweep each. `cargo bench --bench sweep`.

use criterion::{criterion_group, criterion_main, Criterion, SamplingMode};
use dtg_synth::format::yaml;
use dtg_synth::sweep::{self, RunOptions, Shard};
use std::path::Path;
use std::time::{Duration, Instant};

fn bench_sweep(c: &mut Criterion) {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/sweeps/nightly.yaml");
    let plan = yaml::read_sweep_plan(&file).expect("specs/sweeps/nightly.yaml");
    let shard = Shard { i: 1, n: 14 };
    let run = || {
        let dir = tempfile::tempdir().expect("temporary folder");
        let opts = RunOptions {
            out: dir.path(),
            shard: Some(shard),
            jobs: None,
            progress: &|_| {},
        };
        let t = Instant::now();
        let rep = sweep::run(&plan, &opts).expect("sweep runs");
        let wall = t.elapsed();
        assert!(rep.complete() && rep.ran == 100, "{rep:?}");
        (wall, rep)
    };
    let (_, rep) = run();
    eprintln!(
        "100-spec sweep: {} met, {} infeasible, {} errors, {:.1} syntheses/s on {} threads",
        rep.met,
        rep.infeasible,
        rep.errors,
        rep.rate(),
        rep.threads
    );
    let mut g = c.benchmark_group("sweep");
    g.sampling_mode(SamplingMode::Flat);
    g.sample_size(10);
    g.warm_up_time(Duration::from_millis(1));
    // about 6 s a sweep: one sweep per sample, 10 samples
    g.measurement_time(Duration::from_secs(60));
    g.bench_function("nightly shard 1/14 (100 specs)", |b| {
        b.iter_custom(|iters| (0..iters).map(|_| run().0).sum())
    });
    g.finish();
}

criterion_group!(benches, bench_sweep);
criterion_main!(benches);
