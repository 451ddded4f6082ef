//! The sweep file format: expansion, ids, and errors that name file, field, line.

use dtg_synth::format::yaml::parse_sweep;
use dtg_synth::spec::Requirement;
use dtg_synth::sweep::{self, Shard};

fn err(text: &str) -> String {
    match parse_sweep("sw.yaml", text) {
        Ok(d) => panic!("expected an error, got {} specs", d.points.len()),
        Err(e) => e.to_string(),
    }
}

#[test]
fn nightly_expands_to_the_documented_grid() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/specs/sweeps/nightly.yaml"
    ))
    .unwrap();
    let d = parse_sweep("nightly.yaml", &text).unwrap();
    assert_eq!(d.points.len(), 5 * 7 * 5 * 2 * 2 * 2);
    assert_eq!(d.gyros, ["GVK-3", "GVK-6", "GVK-16", "MG-4", "KIND 05-91"]);
    assert_eq!(d.compensators, ["none", "order 2, 0.1-20 Hz"]);
    assert_eq!(d.map, ["bandwidth_hz", "cross_error_pct"]);
    // The geometric range, endpoints included, rounded: 1, 2, 4, 8, 16 exactly.
    let cross: Vec<Option<f64>> = [1.0, 2.0, 4.0, 8.0, 16.0].map(Some).to_vec();
    assert_eq!(d.map_values[1], cross);
    let items = sweep::items(&d);
    let ids: std::collections::HashSet<&str> = items.iter().map(|i| i.id.as_str()).collect();
    assert_eq!(ids.len(), items.len(), "ids are unique");
    // Product order: gyro outermost, compensator (then tolerances) fastest.
    assert_eq!(d.points[0].spec.gyro.name, "GVK-3");
    assert!(d.points[0].spec.compensator.is_none());
    assert!(d.points[1].spec.compensator.is_some());
    assert_eq!(d.points[280].spec.gyro.name, "GVK-6");
    assert_eq!(
        d.points[0]
            .spec
            .requirements
            .limit(Requirement::BandwidthHz),
        Some(25.0)
    );
    assert_eq!(
        d.points[0]
            .spec
            .requirements
            .limit(Requirement::GainMarginDb),
        Some(6.0)
    );
    // Requirement keys in their canonical order: ..., phase_margin_deg, cross_error_pct.
    assert_eq!(
        d.points[2]
            .spec
            .requirements
            .limit(Requirement::CrossErrorPct),
        Some(2.0)
    );
    assert_eq!(
        d.points[2]
            .spec
            .requirements
            .limit(Requirement::PhaseMarginDeg),
        Some(35.0)
    );
    assert_eq!(
        d.points[10]
            .spec
            .requirements
            .limit(Requirement::PhaseMarginDeg),
        Some(45.0)
    );
}

#[test]
fn ids_are_stable_and_follow_the_content() {
    let a = "name: s\ngyros: [MG-4]\nrequirements:\n  bandwidth_hz: [40, 60]\n  peak_db: 3\n";
    // Same specs with the keys in another order: same ids.
    let b = "requirements:\n  peak_db: 3\n  bandwidth_hz: [40, 60]\ngyros: MG-4\nname: s\n";
    let da = parse_sweep("a.yaml", a).unwrap();
    let db = parse_sweep("b.yaml", b).unwrap();
    let ia: Vec<String> = sweep::items(&da).into_iter().map(|i| i.id).collect();
    let ib: Vec<String> = sweep::items(&db).into_iter().map(|i| i.id).collect();
    assert_eq!(ia, ib);
    assert!(ia[0].starts_with("000000-") && ia[1].starts_with("000001-"));
    assert_eq!(ia[0].len(), 15);
    // Another value: the hash part changes.
    let c = a.replace("peak_db: 3", "peak_db: 4");
    let ic: Vec<String> = sweep::items(&parse_sweep("c.yaml", &c).unwrap())
        .into_iter()
        .map(|i| i.id)
        .collect();
    assert_ne!(ia[0], ic[0]);
    assert_eq!(ia[0][..7], ic[0][..7]);
}

#[test]
fn ranges_lists_none_and_pairs() {
    let d = parse_sweep(
        "s.yaml",
        "name: s\ngyros: [MG-4, {name: mine, A: 5.0e-7, H: 1.5e-3, angle_sensor_gain: 6, \
         torquer_gain: 1.3e-2, amplifier_gain: 4}]\nrequirements:\n  bandwidth_hz: {from: 20, \
         to: 60, steps: 3}\n  gain_margin_db: [none, 6]\n  cross_error_band_hz: [[0, 20], \
         [0, 50]]\n  cross_error_pct: 10\nsearch:\n  T2: [1.0e-4, 2.0e-3]\nobjective: \
         [min_cross_error, min_gain]\ntolerances: [none, {A_pct: 5}]\n",
    )
    .unwrap();
    assert_eq!(d.points.len(), 2 * 3 * 2 * 2 * 2 * 2);
    assert_eq!(d.gyros, ["MG-4", "mine"]);
    let bws: Vec<f64> = d
        .points
        .iter()
        .filter_map(|p| p.spec.requirements.limit(Requirement::BandwidthHz))
        .collect();
    assert!(bws.contains(&20.0) && bws.contains(&40.0) && bws.contains(&60.0));
    assert!(d.points.iter().any(|p| p
        .spec
        .requirements
        .limit(Requirement::GainMarginDb)
        .is_none()));
    assert!(d
        .points
        .iter()
        .all(|p| p.spec.search.t2 == [1.0e-4, 2.0e-3]));
    assert!(d
        .points
        .iter()
        .any(|p| p.spec.requirements.cross_error_band_hz == Some([0.0, 50.0])));
    // Default map: the first two swept scalar requirements.
    assert_eq!(d.map, ["bandwidth_hz", "gain_margin_db"]);
    assert_eq!(d.map_values[1], vec![None, Some(6.0)]);
}

#[test]
fn errors_name_file_field_and_line() {
    let e = err("name: s\ngyros: [MG-4, MG-5]\n");
    assert!(
        e.starts_with("sw.yaml:2: field `gyros`: value 2 of 2: unknown gyro"),
        "{e}"
    );

    let e = err("name: s\ngyros: MG-4\nrequirements:\n  bandwidth_hz: [40, -1]\n");
    assert!(
        e.starts_with("sw.yaml:4: field `requirements.bandwidth_hz`: value 2 of 2: must be > 0"),
        "{e}"
    );

    let e = err(
        "name: s\ngyros: MG-4\nrequirements:\n  bandwidth_hz: {from: 10, to: 50, steps: 2.5}\n",
    );
    assert!(
        e.starts_with("sw.yaml:4: field `requirements.bandwidth_hz.steps`: must be a whole number"),
        "{e}"
    );

    let e = err(
        "name: s\ngyros: MG-4\nrequirements:\n  cross_error_pct:\n    from: 0\n    to: 8\n    \
         steps: 3\n    log: true\n",
    );
    assert!(
        e.starts_with("sw.yaml:8: field `requirements.cross_error_pct.log`: a log range needs"),
        "{e}"
    );

    let e = err("name: s\ngyros: MG-4\nrequirements:\n  bandwith_hz: [40]\n");
    assert!(
        e.contains("sw.yaml:4: field `requirements.bandwith_hz`: unknown key"),
        "{e}"
    );

    let e = err("name: s\ngyros: MG-4\nrequirements:\n  peak_db: []\n");
    assert!(
        e.contains("sw.yaml:4: field `requirements.peak_db`: empty list"),
        "{e}"
    );

    let e = err(
        "name: s\ngyros: MG-4\nrequirements:\n  cross_error_band_hz: {from: 1, to: 2, steps: 2}\n",
    );
    assert!(
        e.contains("a range {from, to, steps} is for single numbers"),
        "{e}"
    );

    // A contradiction only some combinations have.
    let e = err(
        "name: s\ngyros: MG-4\nrequirements:\n  cross_error_at_hz: [10, 30]\n  \
         cross_error_band_hz: [0, 20]\n",
    );
    assert!(
        e.starts_with(
            "sw.yaml:4: field `requirements.cross_error_at_hz`: with cross_error_at_hz = 30"
        ),
        "{e}"
    );

    let e = err("name: s\ngyros: MG-4\ncompensator: [none, {order: 7}]\n");
    assert!(
        e.starts_with(
            "sw.yaml:3: field `compensator.order`: value 2 of 2: must be an integer from 1 to 4"
        ),
        "{e}"
    );

    let e = err("name: s\ngyros: MG-4\nobjective: [min_cross_error, fastest]\n");
    assert!(
        e.contains("sw.yaml:3: field `objective`: value 2 of 2: unknown objective"),
        "{e}"
    );

    let e = err("name: s\ngyros: MG-4\nrequirements:\n  peak_db: [3, 4]\nmap: [bandwidth_hz]\n");
    assert!(
        e.contains("sw.yaml:5: field `map`: \"bandwidth_hz\" is not a"),
        "{e}"
    );

    let e = err("name: s\ngyro: MG-4\n");
    assert!(e.contains("field `gyro`: unknown key"), "{e}");

    let e = err(
        "name: s\ngyros: all\nrequirements:\n  bandwidth_hz: {from: 1, to: 100, steps: 10000}\n  \
         peak_db: {from: 1, to: 4, steps: 100}\n",
    );
    assert!(e.contains("expands to 5000000 specs"), "{e}");

    let e = err("name: a/b\ngyros: MG-4\n");
    assert!(e.starts_with("sw.yaml:1: field `name`"), "{e}");
}

#[test]
fn shard_parsing() {
    assert_eq!(Shard::parse("2/8"), Ok(Shard { i: 2, n: 8 }));
    for bad in ["0/8", "9/8", "1/0", "8", "a/b", ""] {
        assert!(Shard::parse(bad).is_err(), "{bad}");
    }
    assert_eq!(Shard { i: 2, n: 3 }.label(), "2/3");
}
