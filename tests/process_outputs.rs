//! The whole-process path of `dtg-synth SPEC`: a synthesized design reads back from its
//! design.yaml as itself, and the files a run writes are the ones `dtg-synth report`
//! regenerates from its design.yaml.

use dtg_synth::report::ReportOptions;
use dtg_synth::verify::catalog::compare_catalog;
use dtg_synth::{format::yaml, output, spec, synthesis};
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// design.yaml of a spec's synthesis.
fn run(name: &str) -> String {
    let path = root().join("specs").join(name);
    let s = yaml::read_spec(&path).unwrap();
    let r = synthesis::synthesize(&s);
    let cat = compare_catalog(&s);
    let v = output::design_value_with(&s, name, &r, cat.as_ref());
    assert_eq!(
        v,
        output::design_value(&s, name, &r),
        "{name}: the catalog comparison given or computed"
    );
    yaml::to_yaml(&v)
}

/// design.yaml's text reads as the design synthesized (`output::design_file_of`) and as
/// the value emitted (catalog gyros, with and without a compensator, an infeasible spec,
/// an inline gyro with and without its optional keys).
#[test]
fn a_synthesized_design_reads_back_as_itself() {
    let inline = "name: inline\ngyro:\n  A: 1.8e-5\n  H: 0.03\n  angle_sensor_gain: 8.0\n  \
                  torquer_gain: 0.3\n  amplifier_gain: 4.0\nrequirements:\n  bandwidth_hz: 80\n  \
                  phase_margin_deg: 40\n";
    let named = inline.replace("gyro:\n", "gyro:\n  name: my-gyro\n  rate_range_dps: 120\n");
    let mut specs: Vec<(String, spec::Spec)> = ["mg4.yaml", "mg4_comp.yaml", "gvk3_10db.yaml"]
        .iter()
        .map(|n| {
            (
                n.to_string(),
                yaml::read_spec(&root().join("specs").join(n)).unwrap(),
            )
        })
        .collect();
    for (n, t) in [("inline.yaml", inline.to_string()), ("named.yaml", named)] {
        specs.push((n.to_string(), yaml::parse_spec(n, &t).unwrap()));
    }
    for (name, s) in specs {
        let r = synthesis::synthesize(&s);
        let cat = compare_catalog(&s);
        let v = output::design_value_with(&s, &name, &r, cat.as_ref());
        let text = yaml::to_yaml(&v);
        let file = "x/design.yaml";
        let (read, doc) = yaml::parse_design_and_value(file, &text).unwrap();
        let design = output::design_file_of(&s, &r);
        assert_eq!(design, read, "{name}");
        assert_eq!(v, doc, "{name}: the value");
    }
}

/// A report's files in pieces (the HTML's text between its SVGs, the SVGs borrowed), as
/// a run writes them, join into the report's whole files.
#[test]
fn report_pieces_join_into_the_report_files() {
    let text = run("mg4.yaml");
    let (d, doc) = yaml::parse_design_and_value("x/design.yaml", &text).unwrap();
    let o = ReportOptions::default();
    let rd = dtg_synth::report::design_report_doc(&d, &doc, "design.yaml", &o).unwrap();
    let pieces: Vec<(String, String)> = rd
        .file_pieces()
        .into_iter()
        .map(|(n, p)| (n, p.concat()))
        .collect();
    let html_parts = rd.file_pieces()[1].1.len();
    assert!(
        html_parts > 7,
        "the HTML around its seven figures: {html_parts} pieces"
    );
    assert!(pieces == rd.into_files().files);
}

/// `run_spec` writes design.yaml and the report files that `dtg-synth report` gives for
/// that design.yaml, and leaves no temporary file.
#[test]
fn a_run_writes_what_its_design_file_regenerates() {
    let dir = tempfile::tempdir().unwrap();
    let (r, summary) = output::run_spec(&root().join("specs/mg4_comp.yaml"), Some(dir.path()))
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(r.met && summary.contains("mg4_comp: met"), "{summary}");
    let d = dir.path().join("design.yaml");
    let text = std::fs::read_to_string(&d).unwrap();
    let rep =
        output::report_files_of_text(&d.display().to_string(), &text, &ReportOptions::default())
            .unwrap();
    let mut names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    let mut want: Vec<String> = rep.files.iter().map(|(n, _)| n.clone()).collect();
    want.push("design.yaml".into());
    want.sort();
    assert_eq!(names, want, "exactly the outputs, no temporary file");
    for (name, content) in &rep.files {
        let written = std::fs::read(dir.path().join(name)).unwrap();
        assert!(written == content.as_bytes(), "{name}");
    }
}
