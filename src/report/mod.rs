//! Reports of a design: what a verification found, as JSON, text, Markdown and HTML.
//!
//! Every number goes through [`num`] (JSON: non-finite -> null, never NaN/inf) or the
//! fixed-format helpers [`sig`] / [`fixed`] (text): the output is deterministic.
//!
//! Files, one idea each:
//! - `verify_json`: `metrics_json`, `checks_json`, `verify_json` (the JSON of a verification);
//! - `verify_text`: `verify_text`, the terminal report of `dtg-synth verify`;
//! - `catalog_table`: the five catalog loops of Table 1 with their metrics;
//! - `doc`: the document model ([`Block`], [`Doc`]) and its Markdown / HTML rendering;
//! - `cells`: table cells shared by the reports (margins, pass/fail, polynomials);
//! - `verified`: a design re-verified (loop, compensator, requirements, metrics, checks);
//! - `svg_set`: the four SVG figures of a report and their blocks;
//! - `design`: the design report (report.md, report.html, figures), one file per section;
//! - `compare`: two designs side by side (`dtg-synth compare`);
//! - `bench_text`: the bench suspension calculator (`dtg-synth bench`, eq. 7);
//! - `figures`, `paper`, `results_index`: the SVG plots, the paper reproduction, the
//!   index of results/.

pub mod bench_text;
pub mod calibration;
pub mod catalog_table;
mod cells;
pub mod compare;
mod crossing;
pub mod design;
pub mod doc;
mod electronics;
pub mod figures;
pub mod min_rate;
pub mod paper;
pub mod record_text;
pub mod results_index;
pub mod sampled;
mod svg_set;
mod verified;
pub mod verify_json;
pub mod verify_text;
pub mod verify_unit_text;

pub use crate::util::fmt::{fixed, hz_key, num, opt, sci, short, sig};
pub use bench_text::bench_text;
pub use catalog_table::{catalog_table, CatalogRow, CatalogTable, CATALOG_CROSS_HZ};
pub use cells::controller_params_text;
pub use compare::{compare, compare_json, Comparison};
pub use design::bench::bench_freqs;
pub use design::{
    active_lines, design_report, design_report_doc, why_not_met_lines, ReportDoc, ReportError,
    ReportFiles, ReportOptions,
};
pub use doc::{Block, Doc};
pub use svg_set::{figure_files, FIGURE_FILES};
pub use verify_json::{checks_json, metrics_json, status, verify_json};
pub use verify_text::verify_text;

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::Value;

    #[test]
    fn number_formats() {
        assert_eq!(sig(33.1234, 4), "33.12");
        assert_eq!(sig(9.99996, 4), "10.00");
        assert_eq!(sig(1.5e-7, 4), "1.500e-7");
        assert_eq!(sig(-0.0001, 2), "-1.0e-4");
        assert_eq!(sig(f64::INFINITY, 3), "inf");
        assert_eq!(fixed(-0.0001, 2), "0.00");
        assert_eq!(hz_key(20.0), "20");
        assert_eq!(hz_key(12.5), "12.5");
        assert_eq!(hz_key(0.5), "0.5");
        assert_eq!(num(f64::NAN), Value::Null);
        assert_eq!(num(f64::INFINITY), Value::Null);
    }
}
