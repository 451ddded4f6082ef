//! Every figure as a reader sees it: each SVG of the shipped results/ (and of outputs
//! generated afresh from specs/) rasterised by rsvg-convert to the size it declares,
//! with no text label over another label or across a legend box (tests/common/raster.rs
//! says how the boxes are estimated and what overlap is tolerated). Without rsvg-convert
//! the tests say so and pass, except in CI.

mod common;

use common::cli::{run, s, stderr};
use common::raster::{check_figure, parse, rasterise, rsvg_or_skip, text_overlaps};
use std::path::{Path, PathBuf};

/// Figures whose overlaps are known (path endings): their findings are printed, not failed
/// on. mg4_vendor/nichols.svg: the catalog loop's "100 Hz" label, placed above left of its
/// dot, touches the design's crossing number "4" (the labels do not yet avoid the
/// crossing numbers).
const KNOWN: &[&str] = &["mg4_vendor/nichols.svg"];

/// The SVG files of `dir`'s subfolders.
fn figures_under(dir: &Path) -> Vec<PathBuf> {
    let mut v = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let d = e.unwrap().path();
        if !d.is_dir() {
            continue;
        }
        for f in std::fs::read_dir(&d).unwrap() {
            let f = f.unwrap().path();
            if f.extension().is_some_and(|x| x == "svg") {
                v.push(f);
            }
        }
    }
    v.sort();
    v
}

/// Check every figure of `files`; fails listing the findings outside [`KNOWN`].
fn check_all(rsvg: &Path, files: &[PathBuf]) {
    let png_dir = tempfile::tempdir().unwrap();
    let mut failures = Vec::new();
    for f in files {
        let found = check_figure(rsvg, f, png_dir.path());
        let name = f.to_str().unwrap();
        if KNOWN.iter().any(|k| name.ends_with(k)) {
            for x in &found {
                eprintln!("known: {x}");
            }
        } else {
            failures.extend(found);
        }
    }
    assert!(
        failures.is_empty(),
        "{} findings:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn shipped_figures_rasterise_at_their_size_without_overlapping_text() {
    let Some(rsvg) = rsvg_or_skip("shipped_figures_rasterise") else {
        return;
    };
    let files = figures_under(&Path::new(env!("CARGO_MANIFEST_DIR")).join("results"));
    assert!(files.len() >= 70, "{} figures under results/", files.len());
    check_all(&rsvg, &files);
}

/// The figures this build writes for a plain design (specs/mg4.yaml: with the catalog
/// loop) and a compensated one (specs/mg4_comp.yaml: compensated outputs and the loop
/// alone), so that a change to the figures is checked before results/ is regenerated.
#[test]
fn freshly_generated_figures_rasterise_without_overlapping_text() {
    let Some(rsvg) = rsvg_or_skip("freshly_generated_figures") else {
        return;
    };
    let out = tempfile::tempdir().unwrap();
    let specs = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs");
    for name in ["mg4", "mg4_comp"] {
        let o = run(&[
            s(&specs.join(format!("{name}.yaml"))),
            "--out",
            s(&out.path().join(name)),
        ]);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
    }
    let files = figures_under(out.path());
    assert!(files.len() >= 14, "{} figures", files.len());
    check_all(&rsvg, &files);
}

/// The check can fail: two labels written over each other, and a label running into a
/// legend box, are found; the same labels set apart, and a legend's own text, are not.
/// The PNG has the declared size.
#[test]
fn overlapping_labels_and_a_label_across_a_legend_are_found() {
    let svg = |body: &str| {
        format!(
            "<svg width=\"400\" height=\"200\" viewBox=\"0 0 4000 2000\" \
             xmlns=\"http://www.w3.org/2000/svg\">\
             <rect x=\"0\" y=\"0\" width=\"4000\" height=\"2000\" fill=\"#FFFFFF\"/>\
             <rect x=\"3000\" y=\"100\" width=\"900\" height=\"400\" fill=\"#FFFFFF\"/>\
             <text x=\"3100\" y=\"200\" dy=\"0.76em\" font-size=\"120\">legend</text>\
             {body}</svg>"
        )
    };
    let text = |x: u32, y: u32, s: &str| {
        format!(
            "<text x=\"{x}\" y=\"{y}\" dy=\"0.5ex\" text-anchor=\"start\" \
             font-size=\"120\">{s}</text>"
        )
    };
    // apart: 100 px and 60 px between the labels, the legend's text inside its box
    let apart = svg(&(text(100, 1000, "PM 69.5 deg") + &text(1500, 1600, "GM 18.5 dB")));
    assert_eq!(text_overlaps(&parse(&apart)), Vec::<String>::new());
    // the second label starts 40 px after the first (about 75 px wide) on the same line
    let over = svg(&(text(100, 1000, "PM 69.5 deg") + &text(500, 1000, "GM 18.5 dB")));
    let found = text_overlaps(&parse(&over));
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(found[0].contains("\"PM 69.5 deg\"") && found[0].contains("\"GM 18.5 dB\""));
    // a label ending 40 px inside the legend box
    let across = svg(&text(2700, 420, "nutation re-crossing"));
    let found = text_overlaps(&parse(&across));
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(found[0].contains("the box"), "{found:?}");
    // a y-axis title turned by 270 degrees runs down, not across: it misses a tick label
    // to its right that it would cover unturned
    let turned = svg(&(String::from(
        "<text x=\"120\" y=\"1000\" dy=\"0.76em\" text-anchor=\"middle\" font-size=\"120\" \
         transform=\"rotate(270, 120, 1000)\">magnitude of the loop, dB</text>",
    ) + &text(400, 1000, "-40")));
    assert_eq!(text_overlaps(&parse(&turned)), Vec::<String>::new());
    let Some(rsvg) = rsvg_or_skip("overlapping_labels_are_found") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("over.svg");
    std::fs::write(&f, &over).unwrap();
    assert_eq!(rasterise(&rsvg, &f, &dir.path().join("o.png")), (400, 200));
    let found = check_figure(&rsvg, &f, dir.path());
    assert_eq!(found.len(), 1, "{found:?}");
}
