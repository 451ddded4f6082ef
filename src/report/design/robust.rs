//! The robustness section: the worst case over the tolerance box, as the synthesis
//! recorded it in the design file.

use crate::format::design::{BoxPoint, DesignRecord, RobustRecord};
use crate::report::cells::{pass, rec_count, rec_num};
use crate::report::doc::Block;

/// What a record of the synthesis is in the report of a sampled design.
pub(crate) const ANALOG_RECORD: &str = "**Of the analog loop**: the synthesis searched and \
     recorded this without the sampling (hold, controller in z, delay); it is not re-verified \
     on the sampled loop and is no part of this report's verdict.";

/// The section; of a sampled design (`sampled`), said to be of its analog loop.
pub(crate) fn robust_blocks(rec: &DesignRecord, sampled: bool) -> Vec<Block> {
    let Some(r) = &rec.robust else {
        return Vec::new();
    };
    let mut b = vec![Block::Heading(
        2,
        "Robustness over the tolerance box".into(),
    )];
    if sampled {
        b.push(Block::Para(ANALOG_RECORD.into()));
    }
    let t = &r.tolerances;
    let pct = |x: Option<f64>| rec_num(x.unwrap_or(f64::NAN));
    b.push(Block::Para(format!(
        "As recorded in the design file by the synthesis (not recomputed here): tolerances \
         A ±{} %, H ±{} %, K ±{} %; designed over {} plants (nominal and corners), verified \
         on {} samples ({} per axis); all stable: {}.",
        pct(t.a_pct),
        pct(t.h_pct),
        pct(t.k_pct),
        rec_count(r.design_plants),
        rec_count(r.samples),
        rec_count(r.samples_per_axis),
        if r.all_stable { "yes" } else { "**NO**" }
    )));
    b.extend(worst_checks_table(r));
    if let Some(w) = r.worst_band_cross_pct {
        let at = r.worst_band_cross_at.clone().unwrap_or_default();
        b.push(worst_band_para(w.0, &at));
    }
    b
}

/// The checks at their worst over the box.
fn worst_checks_table(r: &RobustRecord) -> Option<Block> {
    let list = r.worst_checks.as_ref()?;
    let or = |s: &str, none: &'static str| {
        if s.is_empty() {
            none.to_string()
        } else {
            s.to_string()
        }
    };
    let rows = list
        .iter()
        .map(|c| {
            let sign = if c.kind == "min" { ">=" } else { "<=" };
            vec![
                or(&c.requirement, "-"),
                c.unit.clone(),
                format!("{sign} {}", rec_num(c.limit.0)),
                rec_num(c.value.0),
                pass(c.met),
                c.note.clone(),
            ]
        })
        .collect();
    Some(Block::Table {
        head: [
            "requirement",
            "unit",
            "limit",
            "worst over the box",
            "result",
            "where",
        ]
        .map(String::from)
        .to_vec(),
        right: vec![false, false, true, true, false, false],
        rows,
    })
}

fn worst_band_para(pct: f64, at: &BoxPoint) -> Block {
    Block::Para(format!(
        "Worst cross error over the compensator band on the box: {} % (A×{}, H×{}, K×{}, \
         at {} Hz).",
        rec_num(pct),
        rec_num(at.a_factor.0),
        rec_num(at.h_factor.0),
        rec_num(at.k_factor.0),
        rec_num(at.freq_hz.0)
    ))
}
