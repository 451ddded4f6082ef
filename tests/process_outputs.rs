//! The whole-process path of `dtg-synth SPEC` (issue 16): the report a run writes with
//! the metrics it already has (the synthesis's final verification, the catalog
//! comparison) is byte for byte the report of its design file alone, and those metrics
//! are really the ones used; the files a run writes are the ones `dtg-synth report`
//! regenerates from its design.yaml.

use dtg_synth::report::{KnownMetrics, ReportOptions};
use dtg_synth::verify::catalog::compare_catalog;
use dtg_synth::{format::yaml, model::RateSensor, output, spec, synthesis};
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// design.yaml of a spec's synthesis, with the synthesis and its known metrics.
fn run(name: &str) -> (String, Vec<KnownMetrics>, synthesis::Synthesis) {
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
    let known = output::known_metrics(&s, &r, cat.as_ref());
    (yaml::to_yaml(&v), known, r)
}

/// With or without the known metrics, the same bytes: for a catalog gyro without and with
/// a compensator, an infeasible spec, and a robust (tolerance box) spec.
#[test]
fn known_metrics_give_the_report_of_the_design_file_alone() {
    for name in [
        "mg4.yaml",
        "mg4_comp.yaml",
        "gvk3_10db.yaml",
        "mg4_robust.yaml",
    ] {
        let (text, known, _) = run(name);
        assert_eq!(known.len(), 2, "{name}: the design and the catalog loop");
        let o = ReportOptions::default();
        let plain = output::report_files_of_text("x/design.yaml", &text, &o).unwrap();
        let with = output::report_files_of_text_known("x/design.yaml", &text, &o, &known).unwrap();
        assert_eq!(plain.met, with.met, "{name}");
        assert_eq!(plain.files.len(), with.files.len(), "{name}");
        for ((na, a), (nb, b)) in plain.files.iter().zip(&with.files) {
            assert_eq!(na, nb);
            assert!(a == b, "{name}: {na} differs with the known metrics");
        }
    }
}

/// A run draws its report from the design it synthesized (`output::design_file_of`) and
/// design.yaml's value while the text is emitted and parsed, and keeps it only when the
/// text reads as the same design and value (else draws it again): they are the same here,
/// bit for bit, so that the report is not drawn twice (catalog gyros, with and without a
/// compensator, an infeasible spec, an inline gyro with and without its optional keys);
/// and the report of the design is that of the text.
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
        assert_eq!(format!("{design:?}"), format!("{read:?}"), "{name}");
        assert_eq!(format!("{v:?}"), format!("{doc:?}"), "{name}: the value");
        let known = output::known_metrics(&s, &r, cat.as_ref());
        let o = ReportOptions::default();
        let rep = dtg_synth::report::design_report_doc(&design, &v, "design.yaml", &o, &known)
            .unwrap()
            .into_files();
        let of_text = output::report_files_of_text_known(file, &text, &o, &known).unwrap();
        assert!(rep.files == of_text.files, "{name}");
    }
}

/// A report's files in pieces (the HTML's text between its SVGs, the SVGs borrowed), as
/// a run writes them, join into the report's whole files.
#[test]
fn report_pieces_join_into_the_report_files() {
    let (text, known, _) = run("mg4.yaml");
    let (d, doc) = yaml::parse_design_and_value("x/design.yaml", &text).unwrap();
    let o = ReportOptions::default();
    let rd = dtg_synth::report::design_report_doc(&d, &doc, "design.yaml", &o, &known).unwrap();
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

/// The known metrics are used (not recomputed): given wrong metrics under the design's
/// own loop, the report changes.
#[test]
fn known_metrics_are_used_for_their_loop_only() {
    let (text, _, r) = run("mg4.yaml");
    let s = yaml::read_spec(&root().join("specs/mg4.yaml")).unwrap();
    let cross_hz = spec::cross_report_freqs(&s.requirements);
    let rs = RateSensor::new(s.gyro.clone(), r.controller.clone());
    let mut wrong = r.metrics.clone();
    wrong.loop_at_a_time.phase_margin_deg = Some(12.345);
    let o = ReportOptions::default();
    let plain = output::report_files_of_text("x/design.yaml", &text, &o).unwrap();
    let md = |f: &dtg_synth::report::ReportFiles| f.files[0].1.clone();
    let bad = [KnownMetrics::new(&rs, None, &cross_hz, wrong.clone())];
    let with_bad = output::report_files_of_text_known("x/design.yaml", &text, &o, &bad).unwrap();
    assert!(md(&with_bad).contains("12.3"), "the known metrics are used");
    assert_ne!(md(&plain), md(&with_bad));
    // the same wrong metrics under another loop (K one ulp larger) are not used
    let mut lp = r.paper_loop().expect("paper loop");
    lp.k = f64::from_bits(lp.k.to_bits() + 1);
    let other = [KnownMetrics::new(
        &RateSensor::new(s.gyro.clone(), lp),
        None,
        &cross_hz,
        wrong,
    )];
    let with_other =
        output::report_files_of_text_known("x/design.yaml", &text, &o, &other).unwrap();
    assert_eq!(md(&plain), md(&with_other));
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
