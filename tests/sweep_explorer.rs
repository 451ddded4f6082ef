//! `explorer.html` of a sweep in headless Chromium (Debian's `chromium` package): the page
//! loads with nothing on the console, draws one line per spec, and a brush set through
//! the page's own controls (its brush inputs, filled from the address's `#brush=...`, the
//! page's shareable view) narrows the count to what results.jsonl says. A result line
//! whose gyro label is markup (a hand-edited shard merged) shows as text: no script of it
//! runs. Without a chromium binary the test says so and passes, except in CI (`CI=true`),
//! where it fails: .ci/run installs the package.

mod common;

use common::browser::{chromium, load};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

const SWEEP: &str = "\
name: explore
gyros: [MG-4, GVK-16]
requirements:
  bandwidth_hz: [30, 60, 90]
  cross_error_pct: [4, 16]
  gain_margin_db: 8
  phase_margin_deg: 40
  peak_db: 3.5
";

/// The text of the element with this id (`<span id="count">12</span>` -> `12`).
fn by_id(dom: &str, id: &str) -> String {
    let at = dom
        .find(&format!("id=\"{id}\""))
        .unwrap_or_else(|| panic!("no #{id}"));
    let start = at + dom[at..].find('>').unwrap() + 1;
    let end = start + dom[start..].find('<').unwrap();
    dom[start..end].to_string()
}

/// The value of `attr` on the element with this id.
fn attr(dom: &str, id: &str, attr: &str) -> Option<String> {
    let at = dom.find(&format!("id=\"{id}\""))?;
    let tag_start = dom[..at].rfind('<')?;
    let tag_end = at + dom[at..].find('>')?;
    let tag = &dom[tag_start..tag_end];
    let k = tag.find(&format!("{attr}=\""))? + attr.len() + 2;
    Some(tag[k..k + tag[k..].find('"')?].to_string())
}

fn sweep(dir: &Path) -> PathBuf {
    let f = dir.join("explore.yaml");
    fs::write(&f, SWEEP).unwrap();
    let out = dir.join("out");
    let o = Command::new(BIN)
        .args(["sweep", f.to_str().unwrap(), "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    out
}

fn results(out: &Path) -> Vec<serde_json::Value> {
    fs::read_to_string(out.join("results.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

#[test]
fn explorer_page_in_headless_chromium() {
    let Some(chrome) = chromium() else {
        if std::env::var("CI").is_ok_and(|v| v == "true") {
            panic!(
                "CI=true but no chromium binary (chromium, chromium-browser, google-chrome on \
                 PATH, or DTG_CHROMIUM): .ci/run installs Debian's chromium package"
            );
        }
        eprintln!(
            "SKIPPED explorer_page_in_headless_chromium: no chromium binary found (install \
             Debian's chromium package, or set DTG_CHROMIUM); CI fails instead of skipping"
        );
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let out = sweep(dir.path());
    let page = out.join("explorer.html");
    let html = fs::read_to_string(&page).unwrap();
    // Self-contained: no address to fetch anything from.
    for bad in ["http://", "https://", " src=", "<link", "@import"] {
        assert!(!html.contains(bad), "explorer.html holds {bad:?}");
    }
    let rows = results(&out);
    let n = rows.len();
    assert_eq!(n, 12);

    // Loads with nothing on the console; one line per spec; everything selected.
    let (dom, console) = load(&chrome, &page, "");
    assert!(console.is_empty(), "console: {console:#?}");
    assert_eq!(
        attr(&dom, "pc", "data-lines").as_deref(),
        Some("12"),
        "lines drawn"
    );
    assert_eq!(by_id(&dom, "count"), "12");
    assert_eq!(by_id(&dom, "total"), "12");
    let met = rows.iter().filter(|v| v["status"] == "met").count();
    assert_eq!(by_id(&dom, "n-met"), met.to_string());
    assert_eq!(by_id(&dom, "n-infeasible"), (n - met).to_string());

    // A brush on the achieved bandwidth (between the smallest and the median value), and
    // one on a swept requirement with the infeasible hidden: the counts the data gives.
    let mut bw: Vec<f64> = rows
        .iter()
        .filter_map(|v| v["metrics"]["bandwidth_hz"].as_f64())
        .collect();
    bw.sort_by(f64::total_cmp);
    let (lo, hi) = (bw[0], bw[bw.len() / 2]);
    let want = rows
        .iter()
        .filter(|v| {
            v["metrics"]["bandwidth_hz"]
                .as_f64()
                .is_some_and(|b| b >= lo && b <= hi)
        })
        .count();
    assert!(want > 0 && want < n, "{want} of {n}: the brush must narrow");
    let (dom, console) = load(
        &chrome,
        &page,
        &format!("#brush=metric.bandwidth_hz:{lo}:{hi}"),
    );
    assert!(console.is_empty(), "console: {console:#?}");
    assert_eq!(
        by_id(&dom, "count"),
        want.to_string(),
        "bandwidth {lo}..{hi}"
    );
    // Still one line per spec: those outside the brush in grey.
    assert_eq!(attr(&dom, "pc", "data-lines").as_deref(), Some("12"));
    assert!(
        dom.contains(&format!("id=\"brush-min-{}\"", 2)),
        "the brush inputs"
    );

    let want = rows
        .iter()
        .filter(|v| v["status"] == "met" && v["inputs"]["requirements"]["bandwidth_hz"] == 60.0)
        .count();
    let (dom, console) = load(
        &chrome,
        &page,
        "#brush=req.bandwidth_hz:50:70&hide=infeasible,error",
    );
    assert!(console.is_empty(), "console: {console:#?}");
    assert_eq!(by_id(&dom, "count"), want.to_string());
    assert_eq!(by_id(&dom, "n-infeasible"), "0");
    // The Pareto front of the objective against the first swept requirement: the met
    // designs selected are its points.
    assert_eq!(
        attr(&dom, "pareto", "data-points").as_deref(),
        Some(want.to_string().as_str())
    );

    // A result line whose gyro label is markup (a shard's file edited by hand, merged):
    // shown as text, no script of it runs, the data element is not ended by it.
    let evil = "</script><script>document.body.dataset.pwned=1</script>\
                <img src=x onerror=\"document.body.dataset.pwned=1\">\u{2028}<!--";
    let text = fs::read_to_string(out.join("results.jsonl")).unwrap();
    let mut lines: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    lines[0]["gyro"] = serde_json::json!(evil);
    let edited = dir.path().join("edited");
    fs::create_dir(&edited).unwrap();
    fs::copy(out.join("sweep.json"), edited.join("sweep.json")).unwrap();
    let body: String = lines.iter().map(|v| format!("{v}\n")).collect();
    fs::write(edited.join("results.jsonl"), body).unwrap();
    let merged = dir.path().join("merged");
    // A design and report written for the first spec: the page links them.
    let id0 = lines[0]["id"].as_str().unwrap().to_string();
    let design_dir = merged.join("designs").join(&id0);
    fs::create_dir_all(&design_dir).unwrap();
    fs::write(design_dir.join("design.yaml"), "# a design\n").unwrap();
    fs::write(design_dir.join("report.html"), "<p>a report</p>\n").unwrap();
    let o = Command::new(BIN)
        .args(["sweep", "merge"])
        .arg(&edited)
        .arg("--out")
        .arg(&merged)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let html = fs::read_to_string(merged.join("explorer.html")).unwrap();
    assert_eq!(
        html.matches("<script").count(),
        3,
        "only the page's scripts"
    );
    assert_eq!(html.matches("</script").count(), 3);
    assert!(!html.contains('\u{2028}'));
    let (dom, console) = load(&chrome, &merged.join("explorer.html"), "");
    assert!(console.is_empty(), "console: {console:#?}");
    assert!(!dom.contains("data-pwned"), "a script of the data ran");
    assert_eq!(dom.matches("<script").count(), 3);
    assert_eq!(attr(&dom, "pc", "data-lines").as_deref(), Some("12"));
    assert!(dom.contains(&format!("href=\"designs/{id0}/design.yaml\"")));
    assert!(dom.contains(&format!("href=\"designs/{id0}/report.html\"")));
    // Links only where written: every one is to the first spec's folder.
    let links: Vec<&str> = dom.split("href=\"designs/").skip(1).collect();
    assert!(!links.is_empty() && links.iter().all(|l| l.starts_with(&format!("{id0}/"))));
    // The label is in the list of selected specs, as text.
    assert!(dom.contains("&lt;/script&gt;&lt;script&gt;document.body.dataset.pwned=1"));
}
