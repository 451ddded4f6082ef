//! Benchmark of a 100-spec sweep through the library's sweep runner (`sweep::run`, the
//! path of `dtg-synth sweep`): the nightly sweep's requirements (specs/sweeps/nightly.yaml)
//! on MG-4, five bandwidths × five cross errors × two phase margins × compensator off/on,
//! so that half the specs design a compensator and each compensated point's five cross
//! errors share one loop search, as in the nightly sweep. One worker per core, into a
//! fresh temporary folder each time (a folder with results would resume, not rerun).
//! Flat sampling, 10 samples of one sweep each. `cargo bench --bench sweep`.

use criterion::{criterion_group, criterion_main, Criterion, SamplingMode};
use dtg_synth::format::yaml;
use dtg_synth::sweep::{self, RunOptions};
use std::time::{Duration, Instant};

/// The nightly sweep's keys, on one gyro with fewer levels: 5 × 5 × 2 × 2 = 100 specs.
const SWEEP: &str = "\
name: bench100
gyros: [MG-4]
requirements:
  bandwidth_hz: [25, 50, 100, 140, 200]
  cross_error_pct: {from: 1, to: 16, steps: 5, log: true}
  cross_error_at_hz: 20
  gain_margin_db: 6
  phase_margin_deg: [35, 45]
  peak_db: 3.5
  disk_margin_deg: 30
  sensitivity_peak_db: 6
  min_decay_rate_per_s: 5
objective: min_cross_error
compensator: [none, {order: 2, band_hz: [0.1, 20]}]
";

fn bench_sweep(c: &mut Criterion) {
    let plan = yaml::plan_sweep("bench100.yaml", SWEEP).expect("the bench sweep parses");
    let run = || {
        let dir = tempfile::tempdir().expect("temporary folder");
        let opts = RunOptions {
            out: dir.path(),
            shard: None,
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
    // a few seconds a sweep: one sweep per sample, 10 samples
    g.measurement_time(Duration::from_secs(60));
    g.bench_function("nightly keys on MG-4 (100 specs)", |b| {
        b.iter_custom(|iters| (0..iters).map(|_| run().0).sum())
    });
    g.finish();
}

criterion_group!(benches, bench_sweep);
criterion_main!(benches);
