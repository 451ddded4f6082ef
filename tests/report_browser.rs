//! The design reports as a reader opens them: every shipped report.html in headless
//! Chromium draws each of its figures (inline SVG, with a size) and logs nothing on the
//! console. Without a chromium binary the test says so and passes, except in CI.

mod common;

use common::browser::{chromium_or_skip, load};
use std::path::Path;

#[test]
fn every_report_page_draws_its_figures_without_console_errors() {
    let Some(chrome) = chromium_or_skip("every_report_page_draws_its_figures") else {
        return;
    };
    let results = Path::new(env!("CARGO_MANIFEST_DIR")).join("results");
    let mut pages = 0;
    for e in std::fs::read_dir(&results).unwrap() {
        let page = e.unwrap().path().join("report.html");
        if !page.exists() {
            continue;
        }
        let html = std::fs::read_to_string(&page).unwrap();
        let figures = html.matches("<svg").count();
        assert!(figures >= 7, "{}: {figures} figures", page.display());
        let (dom, console) = load(&chrome, &page, "");
        assert!(console.is_empty(), "{}: {console:?}", page.display());
        // The parsed page holds every figure as an SVG element with a displayed size.
        let svgs: Vec<&str> = dom.split("<svg").skip(1).collect();
        assert_eq!(svgs.len(), figures, "{}", page.display());
        for s in svgs {
            let tag = &s[..s.find('>').unwrap()];
            for a in ["width=\"", "height=\""] {
                let v = &tag[tag.find(a).unwrap_or_else(|| panic!("{a} in {tag}")) + a.len()..];
                let v: f64 = v[..v.find('"').unwrap()]
                    .trim_end_matches("px")
                    .parse()
                    .unwrap_or(0.0);
                assert!(v > 100.0, "{}: {a}{v}", page.display());
            }
        }
        pages += 1;
    }
    assert!(pages >= 10, "{pages} report pages");
}
