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
/// on. None: every figure is checked.
const KNOWN: &[&str] = &[];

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

/// The roles' colours (src/report/figures/style.rs, Okabe-Ito).
const DESIGN: &str = "#0072B2";
const LOOP_ALONE: &str = "#56B4E9";
const CATALOG: &str = "#E69F00";

/// How a role's curves are drawn in a figure: the dash patterns of its curves (opaque
/// polylines of 10 points or more, 2 px wide) and where its markers (white-filled
/// outlines, one subpath each) are, displayed px.
#[derive(Debug, Default)]
struct Encoding {
    dashes: Vec<Option<String>>,
    markers: Vec<(f64, f64)>,
}

fn encoding(doc: &roxmltree::Document, color: &str, scale: f64) -> Encoding {
    let mut e = Encoding::default();
    for n in doc.descendants().filter(|n| n.is_element()) {
        if n.attribute("stroke") != Some(color) {
            continue;
        }
        match n.tag_name().name() {
            "polyline" => {
                let pts = n
                    .attribute("points")
                    .unwrap_or("")
                    .split_whitespace()
                    .count();
                let w: f64 = n.attribute("stroke-width").unwrap_or("0").parse().unwrap();
                let opaque = n.attribute("opacity").is_none_or(|o| o == "1");
                if pts >= 10 && opaque && w * scale >= 1.5 {
                    e.dashes
                        .push(n.attribute("stroke-dasharray").map(str::to_string));
                }
            }
            "path" if n.attribute("fill") == Some("#FFFFFF") => {
                for sub in n.attribute("d").unwrap().split('M').skip(1) {
                    let xy: Vec<f64> = sub
                        .split(|c: char| c.is_ascii_alphabetic())
                        .next()
                        .unwrap()
                        .split(',')
                        .map(|v| v.parse().unwrap())
                        .collect();
                    e.markers.push((xy[0] * scale, xy[1] * scale));
                }
            }
            _ => {}
        }
    }
    e
}

/// The legend box of a figure: the white rectangle beside the plots (left edge past
/// `x_min` displayed px).
fn legend_box(doc: &roxmltree::Document, scale: f64, x_min: f64) -> (f64, f64, f64, f64) {
    let f = |n: &roxmltree::Node, a: &str| n.attribute(a).unwrap().parse::<f64>().unwrap() * scale;
    doc.descendants()
        .filter(|n| n.has_tag_name("rect") && n.attribute("fill") == Some("#FFFFFF"))
        .map(|n| {
            let (x, y) = (f(&n, "x"), f(&n, "y"));
            (x, y, x + f(&n, "width"), y + f(&n, "height"))
        })
        .find(|b| b.0 > x_min)
        .expect("a legend box beside the plots")
}

/// A fresh report of a plain design with its catalog loop (mg4, mg4_vendor) and of a
/// compensated one (mg4_comp): its seven figures are one width; in the Nichols, Nyquist
/// and step figures the design, the catalog loop and the loop alone are told apart
/// without colour, by dash pattern or markers, and the legend shows the same encoding
/// (a role's markers in its legend entry too).
#[test]
fn fresh_figures_share_one_width_and_encode_the_roles_without_colour() {
    let out = tempfile::tempdir().unwrap();
    let results = Path::new(env!("CARGO_MANIFEST_DIR")).join("results");
    for name in ["mg4", "mg4_vendor", "mg4_comp"] {
        let dir = out.path().join(name);
        let o = run(&[
            "report",
            s(&results.join(name).join("design.yaml")),
            "--out",
            s(&dir),
        ]);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let mut widths = Vec::new();
        for fig in [
            "bode",
            "margin",
            "nyquist",
            "cross_error",
            "step",
            "nichols",
            "sensitivity",
        ] {
            let text = std::fs::read_to_string(dir.join(format!("{fig}.svg"))).unwrap();
            widths.push((fig, parse(&text).width));
        }
        assert!(
            widths.iter().all(|w| w.1 == widths[0].1),
            "{name}: widths {widths:?}"
        );
        for fig in ["nichols", "nyquist", "step"] {
            let what = format!("{name}/{fig}");
            let text = std::fs::read_to_string(dir.join(format!("{fig}.svg"))).unwrap();
            let doc = roxmltree::Document::parse(&text).unwrap();
            let fig_px = parse(&text);
            let vb: f64 = doc
                .root_element()
                .attribute("viewBox")
                .unwrap()
                .split_whitespace()
                .nth(2)
                .unwrap()
                .parse()
                .unwrap();
            let scale = fig_px.width / vb;
            // the plots are 960 px wide, the legend beside them
            let legend = legend_box(&doc, scale, 900.0);
            let in_legend = |p: &(f64, f64)| {
                legend.0 <= p.0 && p.0 <= legend.2 && legend.1 <= p.1 && p.1 <= legend.3
            };
            let design = encoding(&doc, DESIGN, scale);
            let catalog = encoding(&doc, CATALOG, scale);
            // the design: solid, no markers
            assert!(!design.dashes.is_empty(), "{what}: no design curve");
            assert!(design.markers.is_empty(), "{what}: {design:?}");
            assert!(
                design.dashes.iter().all(Option::is_none),
                "{what}: {design:?}"
            );
            // the catalog loop: markers along its curve and in its legend entry
            assert!(!catalog.dashes.is_empty(), "{what}: no catalog curve");
            let (leg, along): (Vec<(f64, f64)>, Vec<_>) =
                catalog.markers.iter().partition(|p| in_legend(p));
            assert_eq!(
                leg.len(),
                1,
                "{what}: catalog markers in the legend {leg:?}"
            );
            assert!(along.len() >= 3, "{what}: catalog markers {along:?}");
            if name == "mg4_comp" && fig == "step" {
                // the loop alone: dashed, with its own markers, also in the legend
                let alone = encoding(&doc, LOOP_ALONE, scale);
                assert!(
                    !alone.dashes.is_empty() && alone.dashes.iter().all(Option::is_some),
                    "{what}: {alone:?}"
                );
                assert_eq!(alone.markers.iter().filter(|p| in_legend(p)).count(), 1);
                assert!(alone.markers.len() >= 4, "{what}: {alone:?}");
            }
        }
    }
}
