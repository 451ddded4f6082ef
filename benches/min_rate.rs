//! Benchmark of `dtg-synth min-rate specs/mg4.yaml`: the lowest sample rate at which the
//! synthesis meets the MG-4 spec with one sample of delay (tustin), the whole search (log
//! scan, bisection to 0.5 %, one synthesis of the sampled loop per rate).
//! `cargo bench --bench min_rate`. With `DTG_SYNTH_ITERS=N` in the environment the bench
//! binary only runs N searches and exits, a fixed amount of work for
//! `valgrind --tool=callgrind` or `perf stat`.

use criterion::{criterion_group, criterion_main, Criterion};
use dtg_synth::spec::sampling::Discretization;
use dtg_synth::synthesis::min_rate::{self as mr, MinRate, RateSearch};
use dtg_synth::{format::yaml, synthesis};
use std::hint::black_box;
use std::path::Path;

fn bench_min_rate(c: &mut Criterion) {
    let spec = yaml::read_spec(&Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/mg4.yaml"))
        .expect("specs/mg4.yaml");
    let disc = Discretization::Tustin;
    let search = RateSearch {
        from_hz: mr::first_rate_hz(&spec, disc, mr::DEFAULT_RESOLUTION),
        top_hz: mr::DEFAULT_TOP_HZ,
        scan_per_decade: mr::DEFAULT_SCAN_PER_DECADE,
        resolution: mr::DEFAULT_RESOLUTION,
        per_round: mr::DEFAULT_PER_ROUND,
    };
    let settings = synthesis::Settings::default();
    let run = || mr::min_rate_of_spec(&spec, 1, disc, &search, &settings).expect("search");
    if let Some(n) = std::env::var("DTG_SYNTH_ITERS")
        .ok()
        .and_then(|v| v.parse::<usize>().ok())
    {
        for _ in 0..n {
            black_box(run());
        }
        std::process::exit(0);
    }
    let r = run();
    let found = match &r.outcome {
        MinRate::Met { rate_hz, .. } => format!("met from {rate_hz:.1} Hz"),
        MinRate::NotMet { top_hz, .. } => format!("not met up to {top_hz} Hz"),
    };
    eprintln!(
        "MG-4 min-rate (1 sample delay, tustin): {found}, {} syntheses",
        r.probes.len()
    );
    let mut g = c.benchmark_group("min_rate");
    g.sample_size(10);
    g.bench_function("MG-4 specs/mg4.yaml, 1 sample delay", |b| {
        b.iter(|| black_box(run()))
    });
    g.finish();
}

criterion_group!(benches, bench_min_rate);
criterion_main!(benches);
