//! `parse_design_and_value` (one YAML load for the report's typed design and generic
//! value) against its reference, the two separate parses `parse_design` and
//! `parse_value`: the same design, the same value and the same errors, for every design
//! file under results/ and for texts with what the conversion must get right or leave to
//! the separate parses (integers of every kind, non-finite and huge floats, tags,
//! non-string keys, a byte order mark, invalid designs, duplicate keys, non-mappings).

use dtg_synth::format::yaml::{parse_design, parse_design_and_value, parse_value};

/// The one-load result equals the two separate parses of `text` (errors included: the
/// design's first, as the report path takes them).
#[track_caller]
fn same_as_two_parses(text: &str) {
    let one = parse_design_and_value("d.yaml", text);
    let two = parse_design("d.yaml", text).and_then(|d| Ok((d, parse_value("d.yaml", text)?)));
    match (&one, &two) {
        (Ok((d1, v1)), Ok((d2, v2))) => {
            assert_eq!(d1, d2);
            assert_eq!(v1, v2, "value of {text:?}");
            // the same value also in its serialized form (number kinds: 1 vs 1.0)
            assert_eq!(
                serde_json::to_string(v1).unwrap(),
                serde_json::to_string(v2).unwrap()
            );
        }
        (Err(e1), Err(e2)) => assert_eq!(e1, e2),
        _ => panic!("one load {one:?}, two parses {two:?}, for {text:?}"),
    }
}

const HEAD: &str = "name: t\ngyro: MG-4\nloop: {K: 0.312, T1: 0.015, T2: 0.001}\n";

#[test]
fn design_files_of_the_results_give_what_two_parses_give() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("results");
    let mut n = 0;
    for entry in std::fs::read_dir(&root).unwrap() {
        let p = entry.unwrap().path().join("design.yaml");
        if let Ok(text) = std::fs::read_to_string(&p) {
            same_as_two_parses(&text);
            n += 1;
        }
    }
    assert!(n >= 5, "only {n} design files under results/");
}

#[test]
fn output_keys_of_every_yaml_kind_give_what_two_parses_give() {
    let extras = [
        // integers: positive, negative, beyond i64, beyond u64, hex, octal
        "status: {a: 1, b: -1, c: 18446744073709551615, d: -9223372036854775808}",
        "status: {e: 18446744073709551616, f: 99999999999999999999999, g: 0x1F, h: 0o17}",
        "status: {i: -99999999999999999999999}",
        // floats: plain, exponent, negative zero, integral, huge, tiny, non-finite
        "metrics: {a: 0.1, b: 1e300, c: -0.0, d: 2.0, e: 1.0e19, f: 5e-324}",
        "metrics: {g: .nan, h: .inf, i: -.inf, j: 9.3e18, k: -1.0e30}",
        // strings that look like other things, nulls, booleans, nesting
        "checks: [{x: '1', y: \"true\", z: ~, w: null, v: true, u: False}]",
        "search_record: {a: [1, [2, [3, {b: c}]]], d: {}, e: []}",
        // tags and non-string keys: left to the separate parse
        "robust: !custom 3",
        "robust: {1: a, 2.5: b, true: c, null: d}",
        "objective: !!str 5",
        // anchors and aliases, merge key
        "status: &a {x: 1}\nmetrics: *a",
        "status: {<<: {x: 1}, y: 2}",
    ];
    for e in extras {
        same_as_two_parses(&format!("{HEAD}{e}\n"));
    }
    same_as_two_parses(&format!("\u{feff}{HEAD}status: met\n"));
}

#[test]
fn invalid_texts_give_the_errors_of_two_parses() {
    for text in [
        "",
        "[1, 2]",
        "name: t\ngyro: MG-4\n",
        "name: t\ngyro: MG-4\nloop: {K: -1, T1: 0.015, T2: 0.001}\n",
        "name: t\ngyro: MG-4\nloop: {K: 0.3, T1: 0.015, T2: 0.001}\nname: u\n",
        "name: t\ngyro: MG-4\nloop: {K: 0.3, T1: 0.015, T2: 0.001}\nstatus: {a: 1, a: 2}\n",
        "name: t\ngyro: MG-4\nloop: {K: 0.3, T1: 0.015, T2: 0.001}\nbogus: 1\n",
        "name: t\nrequirements: {}\nsearch: {}\n",
        "name: [unclosed\n",
    ] {
        same_as_two_parses(text);
    }
}
