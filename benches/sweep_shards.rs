//! Sharding of the nightly sweep (specs/sweeps/nightly.yaml, 1400 specs): the whole run,
//! and 7 shards (`--shard i/7`, each holding whole groups of specs that share a loop
//! search) run one after the other, the time of the slowest shard taken. The shards keep
//! the shared work when the slowest is close to (whole run)/7; the target is within 1.6x.
//! Before the criterion samples, three rounds of (whole run, 7 shards) print the ratio
//! slowest shard / (whole run / 7) of each round. One worker per core, into fresh
//! temporary folders. `cargo bench --bench sweep_shards` (about 10 minutes).

use criterion::{criterion_group, criterion_main, Criterion, SamplingMode};
use dtg_synth::format::yaml;
use dtg_synth::spec::sweep::SweepPlan;
use dtg_synth::sweep::{self, RunOptions, Shard};
use std::time::{Duration, Instant};

const SHARDS: usize = 7;

/// One run of the sweep (or of a shard), its wall time.
fn run(plan: &SweepPlan, shard: Option<Shard>) -> Duration {
    let dir = tempfile::tempdir().expect("temporary folder");
    let opts = RunOptions {
        out: dir.path(),
        shard,
        jobs: None,
        progress: &|_| {},
    };
    let t = Instant::now();
    let rep = sweep::run(plan, &opts).expect("sweep runs");
    let wall = t.elapsed();
    assert!(rep.complete(), "{rep:?}");
    wall
}

/// The wall time of each of the 7 shards.
fn shards(plan: &SweepPlan) -> Vec<Duration> {
    (1..=SHARDS)
        .map(|i| run(plan, Some(Shard { i, n: SHARDS })))
        .collect()
}

fn bench_shards(c: &mut Criterion) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/specs/sweeps/nightly.yaml");
    let plan = yaml::read_sweep_plan(std::path::Path::new(path)).expect("the nightly sweep");
    let layout = sweep::shard_layout(&plan, SHARDS).expect("layout");
    eprintln!(
        "nightly sweep in {SHARDS} shards: {:?} specs, {} loop searches",
        layout.specs, layout.searches
    );
    for round in 1..=3 {
        let whole = run(&plan, None);
        let t = shards(&plan);
        let slowest = t.iter().max().copied().unwrap_or_default();
        let secs: Vec<String> = t
            .iter()
            .map(|d| format!("{:.2}", d.as_secs_f64()))
            .collect();
        eprintln!(
            "round {round}: whole run {:.2} s; shards [{}] s; slowest / (whole/{SHARDS}) = {:.2}",
            whole.as_secs_f64(),
            secs.join(", "),
            slowest.as_secs_f64() / (whole.as_secs_f64() / SHARDS as f64)
        );
    }
    let mut g = c.benchmark_group("sweep shards");
    g.sampling_mode(SamplingMode::Flat);
    g.sample_size(10);
    g.warm_up_time(Duration::from_millis(1));
    g.measurement_time(Duration::from_secs(120));
    g.bench_function("nightly whole run (1400 specs)", |b| {
        b.iter_custom(|iters| (0..iters).map(|_| run(&plan, None)).sum())
    });
    g.bench_function("nightly slowest of 7 shards", |b| {
        b.iter_custom(|iters| {
            (0..iters)
                .map(|_| shards(&plan).into_iter().max().unwrap_or_default())
                .sum()
        })
    });
    g.finish();
}

criterion_group!(benches, bench_shards);
criterion_main!(benches);
