//! Sweep size and memory: a sweep over the limit is refused
//! from its axis lengths before anything is built; a shard builds only its own specs, so
//! its memory does not grow with the sweep; empty lists are refused.
//!
//! The runs through the binary have their address space limited (`ulimit -v`, 2 GiB): a
//! tool that built the product first runs out of memory and aborts at once instead of
//! taking the machine's memory.

use dtg_synth::format::yaml::{parse_sweep, plan_sweep};
use dtg_synth::spec::Requirement;
use dtg_synth::sweep::{self, Shard};
use std::fs;
use std::path::Path;
use std::process::{Command, Output};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

/// Address space of the child, KiB.
const ULIMIT_KB: u64 = 2 << 20;

/// 1000³ = 10⁹ specs.
const BILLION: &str = "\
name: billion
gyros: [MG-4]
requirements:
  bandwidth_hz: {from: 20, to: 100, steps: 1000}
  cross_error_pct: {from: 1, to: 16, steps: 1000}
  cross_error_at_hz: 20
  peak_db: {from: 2, to: 6, steps: 1000}
";

/// 100³ = 10⁶ specs, the limit: valid.
const MILLION: &str = "\
name: million
gyros: [MG-4]
requirements:
  bandwidth_hz: {from: 20, to: 100, steps: 100}
  cross_error_pct: {from: 1, to: 16, steps: 100}
  cross_error_at_hz: 20
  peak_db: {from: 2, to: 6, steps: 100}
";

/// `dtg-synth sweep FILE --out OUT EXTRA...` in `dir`, address space limited.
fn sweep_limited(dir: &Path, file: &str, out: &str, extra: &[&str]) -> Output {
    let cmd = format!(
        "ulimit -v {ULIMIT_KB} && exec \"$0\" sweep {file} --out {out} {}",
        extra.join(" ")
    );
    Command::new("sh")
        .current_dir(dir)
        .args(["-c", &cmd, BIN])
        .output()
        .unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn sweep_over_the_limit_is_refused_from_the_axis_lengths() {
    let tmp = tempfile::tempdir().unwrap();
    fs::write(tmp.path().join("billion.yaml"), BILLION).unwrap();
    let t0 = Instant::now();
    let o = sweep_limited(tmp.path(), "billion.yaml", "out", &[]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(
        e.contains("error: billion.yaml: the sweep expands to 1000000000 specs"),
        "{e}"
    );
    assert!(e.contains("more than the limit of 1000000"), "{e}");
    assert!(!tmp.path().join("out").exists(), "nothing written");
    assert!(t0.elapsed() < Duration::from_secs(30), "refused at once");
}

#[test]
fn size_limit_names_the_count_even_past_u64() {
    // 10 000^5 steps = 10^20 > u64::MAX: the count is computed without overflow.
    let mut text = "name: s\ngyros: MG-4\nrequirements:\n".to_string();
    for k in [
        "bandwidth_hz",
        "gain_margin_db",
        "phase_margin_deg",
        "cross_error_pct",
        "peak_db",
    ] {
        text += &format!("  {k}: {{from: 1, to: 10, steps: 10000}}\n");
    }
    let e = parse_sweep("s.yaml", &text).unwrap_err().to_string();
    assert!(
        e.starts_with("s.yaml: the sweep expands to 100000000000000000000 specs"),
        "{e}"
    );
}

#[test]
fn a_shard_of_a_million_spec_sweep_holds_only_its_own_specs() {
    let tmp = tempfile::tempdir().unwrap();
    fs::write(tmp.path().join("million.yaml"), MILLION).unwrap();
    let t0 = Instant::now();
    let o = sweep_limited(tmp.path(), "million.yaml", "out", &["--shard", "1/100000"]);
    let took = t0.elapsed();
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(0), "{e}");
    assert!(
        e.contains("10 specs (shard 1/100000 of 1000000 in all)"),
        "{e}"
    );
    let results = fs::read_to_string(tmp.path().join("out/results.jsonl")).unwrap();
    let ids: Vec<String> = results
        .lines()
        .map(|l| {
            let v: serde_json::Value = serde_json::from_str(l).unwrap();
            v["id"].as_str().unwrap().to_string()
        })
        .collect();
    assert_eq!(ids.len(), 10);
    // Every spec its own loop search, all of one cost: shard 1 is the first ten.
    for (k, id) in ids.iter().enumerate() {
        assert!(id.starts_with(&format!("{k:06}-")), "{id}");
    }
    let man: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(tmp.path().join("out/sweep.json")).unwrap())
            .unwrap();
    assert_eq!(man["specs"], 1_000_000);
    // The memory is the real check (building all 10^6 specs at once took 5 GB and aborts
    // within the 2 GiB given here); the time bound is generous for a loaded 2-core machine
    // (every spec is still built once, to validate it and hash its id into the manifest).
    assert!(took < Duration::from_secs(90), "took {took:?}");
}

#[test]
fn shard_enumeration_builds_only_the_shards_points() {
    let plan = plan_sweep("million.yaml", MILLION).unwrap();
    assert_eq!(plan.specs, 1_000_000);
    let pts = plan.points(0, 100_000).unwrap();
    assert_eq!(pts.len(), 10);
    let idx: Vec<usize> = pts.iter().map(|(i, _)| *i).collect();
    assert_eq!(idx, (0..10).map(|k| k * 100_000).collect::<Vec<_>>());
    // Index 100 000 = (10, 0, 0) in the 100 × 100 × 100 grid (the last varies fastest).
    let r = &pts[1].1.spec.requirements;
    let bw = 20.0 + 80.0 * 10.0 / 99.0;
    assert!(
        (r.limit(Requirement::BandwidthHz).unwrap() - bw).abs() < 1e-9,
        "{r:?}"
    );
    assert_eq!(
        pts[0].1.spec.requirements.limit(Requirement::BandwidthHz),
        Some(20.0)
    );
    assert_eq!(r.limit(Requirement::CrossErrorPct), Some(1.0));
    assert_eq!(r.limit(Requirement::PeakDb), Some(2.0));
    let last = plan.points(999_999, 1).unwrap();
    assert_eq!(last.len(), 1);
    let r = &last[0].1.spec.requirements;
    assert_eq!(
        (
            r.limit(Requirement::BandwidthHz),
            r.limit(Requirement::CrossErrorPct),
            r.limit(Requirement::PeakDb)
        ),
        (Some(100.0), Some(16.0), Some(6.0))
    );
}

#[test]
fn planned_shards_equal_the_expanded_sweep() {
    let text = fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/specs/sweeps/nightly.yaml"
    ))
    .unwrap();
    let def = parse_sweep("nightly.yaml", &text).unwrap();
    let plan = plan_sweep("nightly.yaml", &text).unwrap();
    assert_eq!(plan.specs, def.points.len());
    let all = sweep::items(&def);
    // The whole sweep: every spec, as the expansion has it.
    let (man, mine) = sweep::plan_items(&plan, None).unwrap();
    assert_eq!(man, sweep::manifest(&def, &all, None));
    assert_eq!(mine.len(), all.len());
    // 7 shards: every spec in exactly one, as the expansion has it; the specs of one loop
    // search in one shard; the estimated costs within 10 % of a seventh of the whole.
    let mut shard_of_index = vec![0usize; all.len()];
    let mut shard_of_key: std::collections::HashMap<String, usize> = Default::default();
    for i in 1..=7 {
        let shard = Some(Shard { i, n: 7 });
        let (man, mine) = sweep::plan_items(&plan, shard).unwrap();
        assert_eq!(man.shard_specs, Some(mine.len()));
        assert_eq!(man.sweep_hash, sweep::manifest(&def, &all, None).sweep_hash);
        for a in &mine {
            let b = &all[a.index];
            assert_eq!(shard_of_index[a.index], 0, "spec {} in two shards", a.index);
            shard_of_index[a.index] = i;
            assert_eq!((a.index, &a.id, a.inputs()), (b.index, &b.id, b.inputs()));
            assert_eq!(a.point.spec, b.point.spec);
            assert_eq!(
                (a.gyro_label, a.compensator_label),
                (b.gyro_label, b.compensator_label)
            );
            let key = dtg_synth::synthesis::search_key(&a.point.spec);
            let s = *shard_of_key.entry(key).or_insert(i);
            assert_eq!(s, i, "spec {}: its search is split between shards", a.index);
        }
    }
    assert!(shard_of_index.iter().all(|&s| s > 0), "a spec in no shard");
    let layout = sweep::shard_layout(&plan, 7).unwrap();
    assert_eq!(layout.specs.iter().sum::<usize>(), all.len());
    assert_eq!(layout.searches, shard_of_key.len());
    let spent: f64 = layout.cost.iter().sum();
    assert!(
        (spent - layout.whole_cost).abs() < 1e-6,
        "no search done twice"
    );
    for c in &layout.cost {
        assert!(*c <= 1.1 * layout.whole_cost / 7.0, "{:?}", layout.cost);
    }
}

#[test]
fn errors_of_other_shards_specs_are_still_reported() {
    // Spec 1 (cross_error_at_hz = 30, outside the band) is not in shard 1/2: still refused.
    let tmp = tempfile::tempdir().unwrap();
    fs::write(
        tmp.path().join("sw.yaml"),
        "name: s\ngyros: MG-4\nrequirements:\n  cross_error_at_hz: [10, 30]\n  \
         cross_error_band_hz: [0, 20]\n",
    )
    .unwrap();
    let o = sweep_limited(tmp.path(), "sw.yaml", "out", &["--shard", "1/2"]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(
        e.contains(
            "sw.yaml:4: field `requirements.cross_error_at_hz`: with cross_error_at_hz = 30"
        ),
        "{e}"
    );
    assert!(!tmp.path().join("out").exists());
}

#[test]
fn empty_objective_compensator_tolerances_lists_are_refused() {
    for key in ["objective", "compensator", "tolerances"] {
        let tmp = tempfile::tempdir().unwrap();
        fs::write(
            tmp.path().join("sw.yaml"),
            format!("name: s\ngyros: MG-4\n{key}: []\n"),
        )
        .unwrap();
        let o = sweep_limited(tmp.path(), "sw.yaml", "out", &[]);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{key}: {e}");
        assert!(
            e.contains(&format!(
                "error: sw.yaml:3: field `{key}`: empty list: give at least one value"
            )),
            "{key}: {e}"
        );
        assert!(!tmp.path().join("out").exists(), "{key}");
    }
}
