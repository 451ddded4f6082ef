//! The design report of a design file (report.md, report.html and the figures), a
//! sequence of sections, one file each.

mod active;
mod analog_optimum;
pub mod bench;
mod channels;
mod electronics;
mod graphs;
mod requirements;
mod robust;
mod search;
mod stability;
mod summary;
mod verdict;

use super::doc::{Block, Doc};
use super::verified::{
    catalog_of, catalog_of_sampled, requirements_or_default, verified, verified_sampled, Verified,
};
use crate::format::design::DesignRecord;
use crate::report::figures::FigureError;
use crate::spec::DesignFile;
use crate::verify::checks;
use active::active_blocks;
pub use active::active_lines;
use analog_optimum::analog_optimum_blocks;
use bench::bench_blocks;
use channels::channel_section;
use graphs::figure_section;
pub use requirements::why_not_met_lines;
use requirements::{requirement_table, why_not_met};
use robust::robust_blocks;
use search::search_blocks;
use serde_json::Value;
use stability::stability_section;
use summary::{gyro_para, loop_section, provenance};
use verdict::{verdict_blocks, verdict_word};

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

/// Why a design report could not be made.
#[derive(Debug, Clone, PartialEq)]
pub enum ReportError {
    /// A figure could not be drawn.
    Figure(FigureError),
    /// The design's sampled loop cannot be built (its controller has no map to z).
    Sampled(crate::model::lti::LtiError),
}

impl std::fmt::Display for ReportError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Figure(e) => e.fmt(f),
            Self::Sampled(e) => write!(f, "the sampled loop cannot be built: {e}"),
        }
    }
}

impl std::error::Error for ReportError {}

impl From<FigureError> for ReportError {
    fn from(e: FigureError) -> Self {
        Self::Figure(e)
    }
}

/// The sampled loop of a design with `sampling:`, which its report is the report of.
pub(crate) struct Sampled {
    pub(crate) sm: crate::verify::sampled::SampledMetrics,
    pub(crate) sampled_loop: crate::verify::sampled::SampledLoop,
    /// The analog loop's loop-at-a-time margins, drawn beside the sampled loop's.
    pub(crate) analog_margins: crate::verify::Margins,
}

/// The files of a report: (file name, contents), and whether every requirement is met.
#[derive(Debug, Clone)]
pub struct ReportFiles {
    pub files: Vec<(String, String)>,
    pub met: bool,
}

/// A block one heading level lower (a section moved into the appendix).
fn demoted(b: Block) -> Block {
    match b {
        Block::Heading(l, t) => Block::Heading(l + 1, t),
        b => b,
    }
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
    /// The default manufacturing box's worst case, computed once when a section asks.
    pub(crate) default_box: std::sync::OnceLock<crate::verify::robust::BoxWorst>,
    /// The design's sampled loop (`sampling:`): `v` and `cat` are then the sampled
    /// loops' verifications.
    pub(crate) sampled: Option<Sampled>,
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
) -> Result<ReportFiles, ReportError> {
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
/// verified in parallel; a design with `sampling:` on its sampled loop (with its
/// compensator in z, if any), as `verify` does.
pub fn design_report_doc(
    design: &DesignFile,
    doc: &Value,
    source: &str,
    opts: &ReportOptions,
) -> Result<ReportDoc, ReportError> {
    let req = requirements_or_default(design);
    let (v, cat, sampled) = match design.sampling {
        None => {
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
            (v, cat, None)
        }
        Some(s) => {
            let comp = design.compensator.as_ref();
            let (sv, cat) = rayon::join(
                || verified_sampled(&design.gyro, design.controller.clone(), comp, &req, s),
                || catalog_of_sampled(design, s),
            );
            let sv = sv.map_err(ReportError::Sampled)?;
            let sampled = Sampled {
                sm: sv.sm,
                sampled_loop: sv.sampled_loop,
                analog_margins: sv.analog_margins,
            };
            (sv.v, cat, Some(sampled))
        }
    };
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
        default_box: std::sync::OnceLock::new(),
        sampled,
    };
    // The figures (most of the time, drawn in parallel) beside the other sections, each a
    // pure function of the context: the blocks in the same order whatever the timing.
    // Read first: the verdict, the worst case, the catalog line, the requirements, the
    // cross-error figure; last, an appendix (search record, poles, bench plan,
    // provenance).
    let (figures, (mut b, middle, after, appendix)) = rayon::join(
        || figure_section(&x),
        || {
            let mut b = verdict_blocks(&x);
            b.extend(requirement_table(&x));
            b.extend(why_not_met(&x));
            let mut middle = loop_section(&x);
            middle.insert(1, gyro_para(&x));
            middle.extend(active_blocks(&x));
            middle.extend(analog_optimum_blocks(&x));
            let mut after = channel_section(&x);
            after.extend(electronics::electronics_blocks(&x));
            let (stability, poles) = stability_section(&x);
            after.extend(stability);
            after.extend(robust_blocks(&x.rec, x.sampled.is_some()));
            let mut appendix = vec![
                Block::Heading(2, "Appendix".into()),
                Block::Para(
                    "Search record, closed-loop poles, test-bench plan and provenance.".into(),
                ),
            ];
            let mut sub = search_blocks(&x.rec);
            sub.extend(poles);
            sub.extend(bench_blocks(&x.v, opts, x.sampled.is_some()));
            sub.extend(provenance(&x, source));
            appendix.extend(sub.into_iter().map(demoted));
            (b, middle, after, appendix)
        },
    );
    let mut figures = figures?;
    // the cross-error figure right after the requirements, the others after the loop
    if let Some(i) = figures
        .iter()
        .position(|f| matches!(f, Block::Figure { file, .. } if file == "cross_error.svg"))
    {
        b.push(figures.remove(i));
    }
    b.extend(middle);
    b.extend(figures);
    b.extend(after);
    b.extend(appendix);

    let d = Doc {
        title: format!("{}: {}", design.name, verdict_word(&x)),
        blocks: b,
    };
    Ok(ReportDoc {
        markdown: d.markdown(),
        doc: d,
        met,
    })
}
