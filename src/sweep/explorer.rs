//! `explorer.html`: one self-contained page (inline script and style, nothing fetched)
//! over a sweep's results: parallel coordinates of the swept requirement levels and the
//! achieved metrics (a canvas, one line per spec), brushing on any axis, the met /
//! infeasible split, the Pareto front of the objective against a chosen requirement, and
//! per spec the links to its design and report where they exist (`designs/<id>/`).
//!
//! Written a row at a time while the summaries read `results.jsonl`. The data sits in two
//! `application/json` script elements, every piece passed through
//! [`quote::json_in_script`] (no value can end the element or start markup); the names in
//! the markup through [`quote::html_text`]. The page's code is `explorer_page.html`.

use super::plan::Manifest;
use super::summary::{Row, EXPLORER_HTML};
use super::{io_err, SweepError};
use crate::spec::Requirement;
use crate::util::io::AtomicFile;
use crate::util::quote;
use serde_json::{json, Value};
use std::collections::HashSet;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Where a spec's design and report are looked for: `designs/<id>/design.yaml` and
/// `designs/<id>/report.html` in the sweep's directory.
pub const DESIGNS_DIR: &str = "designs";

const PAGE: &str = include_str!("explorer_page.html");
const DATA_MARK: &str = "<!--DATA-->";
const TITLE_MARK: &str = "<!--TITLE-->";

/// The achieved metrics on the page's axes: (key in `metrics`, label).
const METRICS: [(&str, &str); 10] = [
    ("bandwidth_hz", "bandwidth, Hz"),
    ("peak_db", "peak, dB"),
    ("gain_margin_db", "gain margin, dB"),
    ("phase_margin_deg", "phase margin, °"),
    ("cross_error_20hz_pct", "cross error 20 Hz, %"),
    ("cross_error_req_pct", "cross error at req., %"),
    ("overshoot_pct", "overshoot, %"),
    ("disk_margin_deg", "disk margin, °"),
    ("sensitivity_peak_db", "|S| peak, dB"),
    ("min_decay_rate_per_s", "decay rate, 1/s"),
];

/// The page being written.
pub(super) struct Explorer {
    path: PathBuf,
    file: AtomicFile,
    /// The swept scalar requirement keys (axes of the page).
    req_axes: Vec<String>,
    /// Ids with a `designs/<id>/` folder: (design.yaml, report.html) present.
    designs: HashSet<String>,
    out: PathBuf,
    rows: usize,
}

fn werr(path: &Path) -> impl Fn(std::io::Error) -> SweepError + '_ {
    move |e| io_err(path, "cannot write", e)
}

impl Explorer {
    pub(super) fn create(out: &Path, man: &Manifest) -> Result<Explorer, SweepError> {
        let path = out.join(EXPLORER_HTML);
        let mut file = AtomicFile::create(&path).map_err(werr(&path))?;
        // Swept requirement levels with one number each (a band [lo, hi] is no axis), and
        // swept numeric sampling keys (`sampling.rate_hz`: a lower rate is harder, as a
        // lower "max" limit).
        let numeric_sampling =
            |k: &str| k.starts_with("sampling.") && k != "sampling.discretization";
        let req_axes: Vec<String> = man
            .axes
            .iter()
            .filter(|(k, n)| *n > 1 && (Requirement::from_key(k).is_some() || numeric_sampling(k)))
            .map(|(k, _)| k.clone())
            .collect();
        let mut axes: Vec<Value> = req_axes
            .iter()
            .map(|k| {
                let r = Requirement::from_key(k);
                let bound = match (r, k.as_str()) {
                    (Some(r), _) => r.kind().as_str(),
                    (None, "sampling.rate_hz") => "max",
                    (None, _) => "min",
                };
                let label = match k.strip_prefix("sampling.") {
                    Some(s) => format!("sampling {s}"),
                    None => format!("required {k}"),
                };
                json!({"key": format!("req.{k}"), "label": label,
                       "kind": "requirement", "bound": bound})
            })
            .collect();
        axes.extend(
            METRICS
                .iter()
                .map(|(k, l)| json!({"key": format!("metric.{k}"), "label": l, "kind": "metric"})),
        );
        axes.push(json!({"key": "objective", "label": "objective value", "kind": "objective"}));
        let meta = json!({
            "sweep": man.sweep,
            "shard": man.shard,
            "specs": man.specs,
            "gyros": man.gyros,
            "compensators": man.compensators,
            "statuses": ["met", "infeasible", "error"],
            "axes": axes,
            "designs_dir": DESIGNS_DIR,
        });
        let (head, rest) = PAGE.split_once(DATA_MARK).unwrap_or((PAGE, ""));
        let title = quote::html_text(&format!("Sweep {} — explorer", man.sweep));
        let head = head.replace(TITLE_MARK, &title);
        let meta_text = quote::json_in_script(&meta.to_string());
        write!(
            file,
            "{head}<script type=\"application/json\" id=\"dtg-meta\">{meta_text}</script>\n\
             <script type=\"application/json\" id=\"dtg-rows\">["
        )
        .map_err(werr(&path))?;
        let designs = list_designs(&out.join(DESIGNS_DIR));
        debug_assert!(!rest.is_empty(), "the page has its data mark");
        Ok(Explorer {
            path,
            file,
            req_axes,
            designs,
            out: out.to_path_buf(),
            rows: 0,
        })
    }

    /// One spec: `[id, gyro, compensator, status, objective name, axis values..., links]`
    /// (gyro and compensator labels; status an index into the meta's `statuses`; links:
    /// 1 design, 2 report, 3 both).
    pub(super) fn add(&mut self, r: &Row) -> Result<(), SweepError> {
        let gyro = r.v["gyro"].as_str().unwrap_or("");
        let status = match r.status.as_str() {
            "met" => 0,
            "infeasible" => 1,
            _ => 2,
        };
        let mut cells: Vec<Value> = vec![
            json!(r.id),
            json!(gyro),
            json!(r.compensator),
            json!(status),
            r.v["inputs"]["objective"].clone(),
        ];
        for k in &self.req_axes {
            cells.push(num(r.req(k)));
        }
        for (k, _) in METRICS {
            cells.push(num(r.f(&["metrics", k])));
        }
        cells.push(num(r.f(&["objective", "value"])));
        let mut links = 0;
        if self.designs.contains(&r.id) {
            let d = self.out.join(DESIGNS_DIR).join(&r.id);
            if d.join("design.yaml").is_file() {
                links |= 1;
            }
            if d.join("report.html").is_file() {
                links |= 2;
            }
        }
        cells.push(json!(links));
        let text = quote::json_in_script(&Value::Array(cells).to_string());
        let sep = if self.rows == 0 { "\n" } else { ",\n" };
        write!(self.file, "{sep}{text}").map_err(werr(&self.path))?;
        self.rows += 1;
        Ok(())
    }

    pub(super) fn finish(mut self) -> Result<PathBuf, SweepError> {
        let (_, rest) = PAGE.split_once(DATA_MARK).unwrap_or((PAGE, ""));
        write!(self.file, "\n]</script>\n{rest}").map_err(werr(&self.path))?;
        self.file.commit().map_err(werr(&self.path))?;
        Ok(self.path)
    }
}

fn num(x: Option<f64>) -> Value {
    match x {
        Some(v) if v.is_finite() => json!(v),
        _ => Value::Null,
    }
}

/// The names of the folders in `dir` (none if it is absent).
fn list_designs(dir: &Path) -> HashSet<String> {
    std::fs::read_dir(dir)
        .map(|rd| {
            rd.flatten()
                .filter(|e| e.file_type().is_ok_and(|t| t.is_dir()))
                .filter_map(|e| e.file_name().to_str().map(str::to_string))
                .collect()
        })
        .unwrap_or_default()
}
