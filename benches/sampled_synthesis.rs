//! Benchmark of the sampled-loop synthesis beside the analog one on the same spec:
//! specs/mg4.yaml as it is (analog) and with `sampling: {rate_hz: 4000, delay_samples: 1,
//! discretization: tustin}` (the sampled search judged by the exact sampled verifier).
//! `cargo bench --bench sampled_synthesis`. With `DTG_SYNTH_ITERS=N` in the environment the
//! bench binary only runs N sampled syntheses (N analog ones with `DTG_SYNTH_ANALOG=1`) and
//! exits, a fixed amount of work for `valgrind --tool=callgrind` or `perf stat`.

use criterion::{criterion_group, criterion_main, Criterion};
use dtg_synth::spec::sampling::{Discretization, Sampling};
use dtg_synth::spec::Spec;
use dtg_synth::{format::yaml, synthesis};
use std::hint::black_box;
use std::path::Path;

fn bench_sampled_synthesis(c: &mut Criterion) {
    let analog = yaml::read_spec(&Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/mg4.yaml"))
        .expect("specs/mg4.yaml");
    let sampled = Spec {
        sampling: Some(Sampling {
            rate_hz: 4000.0,
            delay_samples: 1,
            discretization: Discretization::Tustin,
        }),
        ..analog.clone()
    };
    if let Some(n) = std::env::var("DTG_SYNTH_ITERS")
        .ok()
        .and_then(|v| v.parse::<usize>().ok())
    {
        let spec = if std::env::var_os("DTG_SYNTH_ANALOG").is_some() {
            &analog
        } else {
            &sampled
        };
        for _ in 0..n {
            black_box(synthesis::synthesize(black_box(spec)));
        }
        std::process::exit(0);
    }
    for (what, spec) in [("analog", &analog), ("sampled 4 kHz/1", &sampled)] {
        let r = synthesis::synthesize(spec);
        eprintln!(
            "MG-4 {what}: met = {}, objective {:.6}, {} evaluations, {} convex solves",
            r.met, r.objective_value, r.record.evaluations, r.record.convex_solves
        );
    }
    let mut g = c.benchmark_group("sampled_synthesis");
    g.sample_size(10);
    g.bench_function("MG-4 specs/mg4.yaml analog", |b| {
        b.iter(|| synthesis::synthesize(black_box(&analog)))
    });
    g.bench_function("MG-4 specs/mg4.yaml sampled 4 kHz/1 tustin", |b| {
        b.iter(|| synthesis::synthesize(black_box(&sampled)))
    });
    g.finish();
}

criterion_group!(benches, bench_sampled_synthesis);
criterion_main!(benches);
