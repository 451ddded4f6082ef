//! The robustness section: the worst case over the tolerance box, as the synthesis
//! recorded it in the design file.

use crate::report::cells::{jnum, pass};
use crate::report::doc::Block;
use serde_json::Value;

pub(crate) fn robust_blocks(doc: &Value) -> Vec<Block> {
    let Some(r) = doc.get("robust").filter(|r| r.is_object()) else {
        return Vec::new();
    };
    let mut b = vec![Block::Heading(
        2,
        "Robustness over the tolerance box".into(),
    )];
    let t = &r["tolerances"];
    b.push(Block::Para(format!(
        "As recorded in the design file by the synthesis (not recomputed here): tolerances \
         A ±{} %, H ±{} %, K ±{} %; designed over {} plants (nominal and corners), verified \
         on {} samples ({} per axis); all stable: {}.",
        jnum(&t["A_pct"]),
        jnum(&t["H_pct"]),
        jnum(&t["K_pct"]),
        jnum(&r["design_plants"]),
        jnum(&r["samples"]),
        jnum(&r["samples_per_axis"]),
        if r["all_stable"].as_bool() == Some(true) {
            "yes"
        } else {
            "**NO**"
        }
    )));
    if let Some(list) = r["worst_checks"].as_array() {
        let rows = list
            .iter()
            .map(|c| {
                let sign = if c["kind"].as_str() == Some("min") {
                    ">="
                } else {
                    "<="
                };
                vec![
                    c["requirement"].as_str().unwrap_or("-").to_string(),
                    c["unit"].as_str().unwrap_or("").to_string(),
                    format!("{sign} {}", jnum(&c["limit"])),
                    jnum(&c["value"]),
                    pass(c["met"].as_bool() == Some(true)),
                    c["note"].as_str().unwrap_or("").to_string(),
                ]
            })
            .collect();
        b.push(Block::Table {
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
        });
    }
    if r.get("worst_band_cross_pct").is_some() {
        let at = &r["worst_band_cross_at"];
        b.push(Block::Para(format!(
            "Worst cross error over the compensator band on the box: {} % (A×{}, H×{}, K×{}, \
             at {} Hz).",
            jnum(&r["worst_band_cross_pct"]),
            jnum(&at["A_factor"]),
            jnum(&at["H_factor"]),
            jnum(&at["K_factor"]),
            jnum(&at["freq_hz"])
        )));
    }
    b
}
