//! The design report of a design file (report.md, report.html and the figures), a
//! sequence of sections, one file each.

mod active;
pub mod bench;
mod channels;
mod graphs;
mod requirements;
mod robust;
mod search;
mod stability;
mod summary;

use super::doc::Doc;
use super::verified::{catalog_of, requirements_or_default, verified, Verified};
use crate::format::design::DesignRecord;
use crate::report::figures::FigureError;
use crate::spec::DesignFile;
use crate::verify::checks;
use active::active_blocks;
pub use active::active_lines;
use bench::bench_blocks;
use channels::channel_section;
use graphs::figure_section;
pub use requirements::why_not_met_lines;
use requirements::{requirement_table, why_not_met};
use robust::robust_blocks;
use search::search_blocks;
use serde_json::Value;
use stability::stability_section;
use summary::{header, loop_section};

/// Settings of a design report that are not in the design file. The defaults are the
/// ones the synthesis uses, so `dtg-synth report DESIGN.yaml` without options regenerates
/// a synthesis's report byte for byte.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportOptions {
    /// ADC modules added to the paper's Table 2 (`--adc FILE.yaml`).
    pub extra_adcs: Vec<crate::model::testbench::AdcModule>,
    /// Where the extra modules came from (named in the report).
    pub adc_source: Option<String>,
    /// Measuring resistor R_x = R_y, Ω (100 Ω in the paper).
    pub resistor_ohm: f64,
    /// Wanted rate amplitude of the bench plan, °/s (10 °/s: the paper's Fig. 4), capped
    /// by the gyro's range (eq. 6) and the bench's 2° amplitude.
    pub rate_dps: f64,
}

impl Default for ReportOptions {
    fn default() -> Self {
        Self {
            extra_adcs: Vec::new(),
            adc_source: None,
            resistor_ohm: 100.0,
            rate_dps: 10.0,
        }
    }
}

/// The files of a report: (file name, contents), and whether every requirement is met.
#[derive(Debug, Clone)]
pub struct ReportFiles {
    pub files: Vec<(String, String)>,
    pub met: bool,
}

/// What every section reads: the design file, the same file as a generic value, the
/// design re-verified, and the catalog loop of its gyro when it is a catalog gyro.
pub(crate) struct Ctx<'a> {
    pub(crate) design: &'a DesignFile,
    pub(crate) doc: &'a Value,
    /// The same file read as the synthesis's record (its optional sections).
    pub(crate) rec: DesignRecord,
    pub(crate) v: Verified,
    pub(crate) cat: Option<Verified>,
    /// The design is the catalog loop itself (no compensator).
    pub(crate) cat_same: bool,
    pub(crate) met: bool,
}

/// The whole report of a design file: `design` is the parsed file, `doc` the same file as
/// a generic value (for the output-only keys the synthesis writes: status, objective,
/// search record, robust worst case), `source` the file name shown in the report (the
/// bare name keeps the bytes independent of where the file lies).
pub fn design_report(
    design: &DesignFile,
    doc: &Value,
    source: &str,
    opts: &ReportOptions,
) -> Result<ReportFiles, FigureError> {
    design_report_doc(design, doc, source, opts).map(ReportDoc::into_files)
}

/// A design report before its files are made: the document (its figure blocks holding
/// the SVGs), its Markdown, and whether every requirement is met.
#[derive(Debug, Clone)]
pub struct ReportDoc {
    pub doc: Doc,
    pub markdown: String,
    pub met: bool,
}

impl ReportDoc {
    /// The files (`report.md`, `report.html`, the figures), each as its pieces in order
    /// (the HTML's text between its figures and the figures' SVGs borrowed:
    /// [`Doc::html_pieces`]); [`ReportDoc::into_files`] joins them, the same bytes.
    pub fn file_pieces(&self) -> Vec<(String, Vec<std::borrow::Cow<'_, str>>)> {
        use std::borrow::Cow;
        let mut files = vec![
            (
                "report.md".to_string(),
                vec![Cow::Borrowed(&self.markdown[..])],
            ),
            ("report.html".to_string(), self.doc.html_pieces()),
        ];
        files.extend(
            crate::report::svg_set::figures_of(&self.doc.blocks)
                .map(|(file, svg)| (file.to_string(), vec![Cow::Borrowed(svg)])),
        );
        files
    }

    /// The files: `report.md`, `report.html` and the figures, each whole.
    pub fn into_files(mut self) -> ReportFiles {
        let mut files = vec![
            ("report.md".to_string(), self.markdown),
            ("report.html".to_string(), self.doc.html()),
        ];
        // the SVGs, held by the figure blocks for the HTML, moved out as the figure files
        files.extend(crate::report::svg_set::take_figures(&mut self.doc.blocks));
        ReportFiles {
            files,
            met: self.met,
        }
    }
}

/// [`design_report`] before its files are made. The design and its catalog loop are
/// verified in parallel.
pub fn design_report_doc(
    design: &DesignFile,
    doc: &Value,
    source: &str,
    opts: &ReportOptions,
) -> Result<ReportDoc, FigureError> {
    let req = requirements_or_default(design);
    let (v, cat) = rayon::join(
        || {
            verified(
                &design.gyro,
                design.controller.clone(),
                design.compensator.as_ref(),
                &req,
            )
        },
        || catalog_of(design),
    );
    let cat_same = cat
        .as_ref()
        .is_some_and(|c| c.rs.controller == design.controller && design.compensator.is_none());
    let met = checks::all_met(&v.chk);
    let x = Ctx {
        design,
        doc,
        rec: DesignRecord::from_value(doc),
        v,
        cat,
        cat_same,
        met,
    };
    // The figures (most of the time, drawn in parallel) beside the other sections, each a
    // pure function of the context: the blocks in the same order whatever the timing.
    let (figures, (mut b, after)) = rayon::join(
        || figure_section(&x),
        || {
            let mut b = header(&x, source);
            b.extend(loop_section(&x));
            b.extend(requirement_table(&x));
            b.extend(why_not_met(&x));
            b.extend(active_blocks(&x));
            let mut after = channel_section(&x);
            after.extend(stability_section(&x));
            after.extend(robust_blocks(&x.rec));
            after.extend(bench_blocks(&x.v, opts));
            after.extend(search_blocks(&x.rec));
            (b, after)
        },
    );
    b.extend(figures?);
    b.extend(after);

    let d = Doc {
        title: format!("Design report: {}", design.name),
        blocks: b,
    };
    Ok(ReportDoc {
        markdown: d.markdown(),
        doc: d,
        met,
    })
}
