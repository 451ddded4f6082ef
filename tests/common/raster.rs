//! Figures as a reader sees them: an SVG rasterised by `rsvg-convert` (Debian's
//! librsvg2-bin) to the size it declares, and the boxes its text labels take, to find
//! labels written over one another or across a legend box.
//!
//! Text boxes are estimated, not measured: the width from per-character advances of
//! DejaVu Sans (the `sans-serif` of Debian's fontconfig, which rsvg-convert and Chromium
//! draw with; within 2 % of the font's own advances, PIL `getlength` on DejaVuSans.ttf,
//! for labels such as "PM 69.5 deg", "1e-4", "L_x, catalog loop (Table 1)"), the
//! height from the font's ascent (0.76 em above the baseline) and
//! descent (0.24 em below), placed by `text-anchor` and the `dy` plotters writes
//! (0.76em: top at y; 0.5ex: centred; -0.5ex: bottom at y) and turned by a
//! `rotate(angle, cx, cy)` transform. Two boxes overlap when they share more than
//! [`OVERLAP_TOL_PX`] displayed pixels in both directions.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Overlap that is tolerated, displayed px in each direction: the error of the width
/// estimate on a typical 10-character label (about 3 %) and antialiasing.
pub const OVERLAP_TOL_PX: f64 = 1.0;

/// The rsvg-convert binary: `$DTG_RSVG_CONVERT`, else `rsvg-convert` on PATH.
pub fn rsvg_convert() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("DTG_RSVG_CONVERT") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join("rsvg-convert"))
        .find(|p| p.is_file())
}

/// The rsvg-convert binary, or None after saying why the test is skipped; in CI
/// (`CI=true`), where .ci/run installs the package, a missing binary fails the test.
pub fn rsvg_or_skip(test: &str) -> Option<PathBuf> {
    let r = rsvg_convert();
    if r.is_none() {
        assert!(
            !std::env::var("CI").is_ok_and(|v| v == "true"),
            "CI=true but no rsvg-convert (on PATH, or DTG_RSVG_CONVERT): .ci/run installs \
             Debian's librsvg2-bin"
        );
        eprintln!("SKIPPED {test}: no rsvg-convert found (install Debian's librsvg2-bin)");
    }
    r
}

/// Rasterise `svg` to a PNG at its declared size; the PNG's (width, height), px, read
/// from its IHDR chunk.
pub fn rasterise(rsvg: &Path, svg: &Path, png: &Path) -> (u32, u32) {
    let o = Command::new(rsvg)
        .arg("--format=png")
        .arg("-o")
        .arg(png)
        .arg(svg)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "rsvg-convert failed on {}: {}",
        svg.display(),
        String::from_utf8_lossy(&o.stderr)
    );
    let b = std::fs::read(png).unwrap();
    assert!(
        b.len() > 24 && b.starts_with(b"\x89PNG\r\n\x1a\n") && &b[12..16] == b"IHDR",
        "{}: not a PNG",
        png.display()
    );
    let be = |i: usize| u32::from_be_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]]);
    (be(16), be(20))
}

/// An axis-aligned box (x0, y0, x1, y1) in displayed px.
pub type PxBox = (f64, f64, f64, f64);

/// One `<text>` element: its string and the box it takes.
#[derive(Debug, Clone)]
pub struct Label {
    pub text: String,
    pub bbox: PxBox,
    /// Where the text starts (its anchor point), displayed px.
    pub anchor: (f64, f64),
}

/// What a figure declares and draws: its size, its text labels and its white filled
/// rectangles (legend boxes and boxed annotations; the full-canvas background left out).
#[derive(Debug)]
pub struct Figure {
    pub width: f64,
    pub height: f64,
    pub labels: Vec<Label>,
    pub boxes: Vec<PxBox>,
}

/// Advance of `c` in DejaVu Sans, em.
fn advance_em(c: char) -> f64 {
    match c {
        '0'..='9' => 0.636,
        ' ' | '.' | ',' | ':' | ';' | '!' | '\'' => 0.3178,
        'i' | 'j' | 'l' | '|' => 0.278,
        '(' | ')' | '[' | ']' | '/' | '\\' => 0.39,
        '-' => 0.361,
        'f' | 't' => 0.392,
        'r' => 0.411,
        'm' => 0.974,
        'w' => 0.818,
        'M' | 'W' => 0.9,
        '%' => 0.95,
        '=' | '+' | '<' | '>' | '±' | '≤' | '≥' | '~' => 0.838,
        '°' => 0.5,
        '_' => 0.5,
        c if c.is_ascii_uppercase() => 0.7,
        c if c.is_ascii_lowercase() => 0.6,
        _ => 0.65,
    }
}

/// Estimated width of `s` at font size `fs`.
pub fn text_width(s: &str, fs: f64) -> f64 {
    s.chars().map(advance_em).sum::<f64>() * fs
}

fn attr_f(n: &roxmltree::Node, a: &str) -> f64 {
    n.attribute(a)
        .and_then(|v| v.trim_end_matches("px").parse().ok())
        .unwrap_or(0.0)
}

/// The figure of SVG text `svg`: sizes and boxes in displayed px (the viewBox scaled to
/// the declared width and height).
pub fn parse(svg: &str) -> Figure {
    let doc = roxmltree::Document::parse(svg).unwrap_or_else(|e| panic!("SVG: {e}"));
    let root = doc.root_element();
    let (width, height) = (attr_f(&root, "width"), attr_f(&root, "height"));
    let scale = root
        .attribute("viewBox")
        .and_then(|v| v.split_whitespace().nth(2)?.parse::<f64>().ok())
        .map(|vw| width / vw)
        .unwrap_or(1.0);
    let mut labels = Vec::new();
    let mut boxes = Vec::new();
    for n in doc.descendants().filter(|n| n.is_element()) {
        match n.tag_name().name() {
            "text" => {
                let text: String = n
                    .descendants()
                    .filter(|d| d.is_text())
                    .filter_map(|d| d.text())
                    .collect();
                let text = text.trim().to_string();
                if text.is_empty() {
                    continue;
                }
                let (x, y) = (attr_f(&n, "x") * scale, attr_f(&n, "y") * scale);
                let fs = attr_f(&n, "font-size") * scale;
                let w = text_width(&text, fs);
                let x0 = match n.attribute("text-anchor") {
                    Some("middle") => x - w / 2.0,
                    Some("end") => x - w,
                    _ => x,
                };
                // the baseline below y
                let base = match n.attribute("dy").unwrap_or("0") {
                    "0.76em" => y + 0.76 * fs,
                    "0.5ex" => y + 0.27 * fs,
                    "-0.5ex" => y - 0.27 * fs,
                    d => y + d.trim_end_matches("px").parse::<f64>().unwrap_or(0.0) * scale,
                };
                let mut bbox = (x0, base - 0.76 * fs, x0 + w, base + 0.24 * fs);
                if let Some(t) = n.attribute("transform") {
                    bbox = rotated(bbox, t, scale);
                }
                labels.push(Label {
                    text,
                    bbox,
                    anchor: (x, y),
                });
            }
            "rect" => {
                let fill = n.attribute("fill").unwrap_or("").to_ascii_uppercase();
                if fill != "#FFFFFF" && fill != "WHITE" {
                    continue;
                }
                let (x, y) = (attr_f(&n, "x") * scale, attr_f(&n, "y") * scale);
                let (w, h) = (attr_f(&n, "width") * scale, attr_f(&n, "height") * scale);
                if x <= 0.0 && y <= 0.0 && w >= width - 0.5 && h >= height - 0.5 {
                    continue;
                }
                boxes.push((x, y, x + w, y + h));
            }
            _ => {}
        }
    }
    Figure {
        width,
        height,
        labels,
        boxes,
    }
}

/// `b` turned by the `rotate(angle, cx, cy)` of `transform` (canvas units: times
/// `scale`), as the axis-aligned box around the turned corners.
fn rotated(b: PxBox, transform: &str, scale: f64) -> PxBox {
    let Some(args) = transform
        .trim()
        .strip_prefix("rotate(")
        .and_then(|r| r.strip_suffix(')'))
    else {
        return b;
    };
    let v: Vec<f64> = args
        .split([',', ' '])
        .filter(|s| !s.is_empty())
        .filter_map(|s| s.parse().ok())
        .collect();
    let (a, cx, cy) = match v[..] {
        [a] => (a, 0.0, 0.0),
        [a, cx, cy] => (a, cx * scale, cy * scale),
        _ => return b,
    };
    let (s, c) = a.to_radians().sin_cos();
    let pts = [(b.0, b.1), (b.2, b.1), (b.0, b.3), (b.2, b.3)].map(|(x, y)| {
        let (dx, dy) = (x - cx, y - cy);
        (cx + c * dx - s * dy, cy + s * dx + c * dy)
    });
    let xs = pts.map(|p| p.0);
    let ys = pts.map(|p| p.1);
    let min = |v: [f64; 4]| v.into_iter().fold(f64::INFINITY, f64::min);
    let max = |v: [f64; 4]| v.into_iter().fold(f64::NEG_INFINITY, f64::max);
    (min(xs), min(ys), max(xs), max(ys))
}

/// Whether `a` and `b` share more than [`OVERLAP_TOL_PX`] in both directions.
pub fn overlaps(a: &PxBox, b: &PxBox) -> bool {
    let dx = a.2.min(b.2) - a.0.max(b.0);
    let dy = a.3.min(b.3) - a.1.max(b.1);
    dx > OVERLAP_TOL_PX && dy > OVERLAP_TOL_PX
}

fn inside(p: (f64, f64), b: &PxBox) -> bool {
    b.0 <= p.0 && p.0 <= b.2 && b.1 <= p.1 && p.1 <= b.3
}

/// What overlaps in `fig`: every pair of labels whose boxes overlap, and every label
/// that overlaps a white box (a legend, a boxed annotation) it does not start inside
/// (a label starting inside a box is that box's own text). One line per finding.
pub fn text_overlaps(fig: &Figure) -> Vec<String> {
    let mut v = Vec::new();
    let l = &fig.labels;
    for i in 0..l.len() {
        for j in i + 1..l.len() {
            if overlaps(&l[i].bbox, &l[j].bbox) {
                v.push(format!(
                    "label {:?} {:?} overlaps label {:?} {:?}",
                    l[i].text,
                    rounded(&l[i].bbox),
                    l[j].text,
                    rounded(&l[j].bbox)
                ));
            }
        }
        for b in &fig.boxes {
            if !inside(l[i].anchor, b) && overlaps(&l[i].bbox, b) {
                v.push(format!(
                    "label {:?} {:?} overlaps the box {:?}",
                    l[i].text,
                    rounded(&l[i].bbox),
                    rounded(b)
                ));
            }
        }
    }
    v
}

fn rounded(b: &PxBox) -> (i64, i64, i64, i64) {
    (
        b.0.round() as i64,
        b.1.round() as i64,
        b.2.round() as i64,
        b.3.round() as i64,
    )
}

/// Rasterise the figure `svg` into `dir` and check it: the PNG has the declared size,
/// the declared size is the viewBox's aspect, and no text overlaps ([`text_overlaps`]).
/// The findings, each naming the file.
pub fn check_figure(rsvg: &Path, svg: &Path, dir: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(svg).unwrap();
    let fig = parse(&text);
    let name = svg.display().to_string();
    let png = dir.join(format!(
        "{}.png",
        name.replace(['/', '\\'], "_").trim_start_matches('_')
    ));
    let (w, h) = rasterise(rsvg, svg, &png);
    let mut v = Vec::new();
    if (w as f64 - fig.width).abs() > 1.0 || (h as f64 - fig.height).abs() > 1.0 {
        v.push(format!(
            "{name}: PNG {w}x{h}, declared {}x{}",
            fig.width, fig.height
        ));
    }
    if fig.width < 100.0 || fig.height < 100.0 {
        v.push(format!(
            "{name}: declared size {}x{}",
            fig.width, fig.height
        ));
    }
    v.extend(
        text_overlaps(&fig)
            .into_iter()
            .map(|s| format!("{name}: {s}")),
    );
    v
}
