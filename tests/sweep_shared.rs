//! A sweep's shared loop searches (`synthesis::SharedSearches`): specs that differ only in
//! the cross-error limit, with a compensator, are one search, finished per spec. Every
//! result line must be the one the spec gives synthesized on its own (`sweep::run_item`),
//! byte for byte, through the library and through `sweep::run` on two threads.

use dtg_synth::format::yaml;
use dtg_synth::spec::Requirement;
use dtg_synth::sweep::{self, plan_items, run_item, run_item_shared, RunOptions};
use dtg_synth::synthesis::{search_key, Settings, SharedSearches};
use std::collections::BTreeMap;

// 2 bandwidths × 3 cross errors × compensator off/on = 12 specs. The decay rate makes the
// optimizer carry warm root starts from evaluation to evaluation (the sensitivity step
// included): the shared search must hand every spec the same ones.
const SWEEP: &str = "\
name: shared
gyros: [MG-4]
requirements:
  bandwidth_hz: [40, 70]
  cross_error_pct: [0.0001, 0.5, 12]
  gain_margin_db: 8
  phase_margin_deg: 40
  peak_db: 3.5
  min_decay_rate_per_s: 5
compensator: [none, {order: 2, band_hz: [0.1, 20]}]
";

fn plan() -> dtg_synth::sweep::SweepPlan {
    yaml::plan_sweep("shared.yaml", SWEEP).expect("the test sweep parses")
}

#[test]
fn keys_group_only_compensated_specs_differing_in_the_cross_limit() {
    let plan = plan();
    let (_, items) = plan_items(&plan, None).expect("items");
    assert_eq!(items.len(), 12);
    let mut groups: BTreeMap<String, Vec<usize>> = BTreeMap::new();
    for it in &items {
        groups
            .entry(search_key(&it.point.spec))
            .or_default()
            .push(it.index);
    }
    // Without a compensator every spec is its own search (6 keys); with one, the three
    // cross-error limits of each bandwidth share theirs (2 keys of 3 specs).
    let mut sizes: Vec<usize> = groups.values().map(Vec::len).collect();
    sizes.sort();
    assert_eq!(sizes, vec![1, 1, 1, 1, 1, 1, 3, 3]);
    for members in groups.values().filter(|m| m.len() == 3) {
        let specs: Vec<_> = members.iter().map(|&i| &items[i].point.spec).collect();
        assert!(specs.iter().all(|s| s.compensator.is_some()));
        assert!(specs
            .iter()
            .all(|s| s.requirements.limit(Requirement::BandwidthHz)
                == specs[0].requirements.limit(Requirement::BandwidthHz)));
    }
    let settings = Settings::default();
    let shared = SharedSearches::new(&settings, items.iter().map(|it| &it.point.spec));
    assert_eq!(shared.shared_keys(), 2);
}

#[test]
fn shared_lines_equal_the_specs_own_byte_for_byte() {
    let plan = plan();
    let (_, items) = plan_items(&plan, None).expect("items");
    let own: Vec<String> = items.iter().map(|it| run_item(it).to_string()).collect();
    // The three limits must give different lines (checks, status): a finish that kept the
    // first spec's checks would be caught.
    let compensated_40: Vec<&String> = items
        .iter()
        .zip(&own)
        .filter(|(it, _)| {
            it.point.spec.compensator.is_some()
                && it.point.spec.requirements.limit(Requirement::BandwidthHz) == Some(40.0)
        })
        .map(|(_, l)| l)
        .collect();
    assert_eq!(compensated_40.len(), 3);
    let statuses: Vec<bool> = compensated_40
        .iter()
        .map(|l| l.contains("\"status\":\"met\""))
        .collect();
    assert!(
        statuses.contains(&true) && statuses.contains(&false),
        "the test needs a met and an unmet limit: {statuses:?}"
    );

    let settings = Settings::default();
    let shared = SharedSearches::new(&settings, items.iter().map(|it| &it.point.spec));
    for (it, line) in items.iter().zip(&own) {
        let s = run_item_shared(it, &shared, || false).expect("not cancelled");
        assert_eq!(&s.to_string(), line, "spec {}", it.id);
    }
    // Every key's last spec frees it.
    assert_eq!(shared.shared_keys(), 0);

    // The runner on two threads (shared searches, in any order) writes the same lines.
    let dir = tempfile::tempdir().expect("temporary folder");
    let opts = RunOptions {
        out: dir.path(),
        shard: None,
        jobs: Some(2),
        progress: &|_| {},
    };
    let rep = sweep::run(&plan, &opts).expect("sweep runs");
    assert!(rep.complete(), "{rep:?}");
    let written = std::fs::read_to_string(dir.path().join("results.jsonl")).expect("results");
    let mut expected: Vec<(&str, &String)> =
        items.iter().map(|it| it.id.as_str()).zip(&own).collect();
    expected.sort();
    let expected: Vec<&str> = expected.iter().map(|(_, l)| l.as_str()).collect();
    assert_eq!(written.lines().collect::<Vec<_>>(), expected);
}
