//! The search-record section: the synthesis's deterministic counts.

use crate::format::design::DesignRecord;
use crate::report::cells::jnum;
use crate::report::doc::Block;

pub(crate) const SEARCH_RECORD_KEYS: [(&str, &str); 6] = [
    (
        "convex_solves",
        "convex subproblems solved: the SLP steps' two-variable LPs exactly (vertex enumeration), SOCPs by Clarabel",
    ),
    (
        "clarabel_iterations",
        "Clarabel interior-point iterations, summed",
    ),
    ("outer_iterations", "T2 values of the outer search (argmin)"),
    ("evaluations", "gridded evaluations of candidate loops"),
    (
        "grid_points",
        "frequency points of the final optimizer grid",
    ),
    (
        "grid_refinements",
        "grid refinements after the verifier found a violation the grid missed",
    ),
];

pub(crate) fn search_blocks(record: &DesignRecord) -> Vec<Block> {
    let mut b = vec![Block::Heading(2, "Search record".into())];
    match &record.search_record {
        Some(rec) => {
            let mut rows: Vec<Vec<String>> = Vec::new();
            for (k, what) in SEARCH_RECORD_KEYS {
                if let Some(v) = rec.get(k) {
                    rows.push(vec![k.to_string(), jnum(v), what.to_string()]);
                }
            }
            for (k, v) in rec {
                if !SEARCH_RECORD_KEYS.iter().any(|(n, _)| n == k) {
                    rows.push(vec![k.clone(), jnum(v), String::new()]);
                }
            }
            b.push(Block::Para(
                "As recorded in the design file by the synthesis (deterministic counts; no \
                 wall time):"
                    .into(),
            ));
            b.push(Block::Table {
                head: vec!["item".into(), "count".into(), "meaning".into()],
                right: vec![false, true, false],
                rows,
            });
        }
        None => b.push(Block::Para(
            "None: this design file was not written by the synthesis (no `search_record`).".into(),
        )),
    }
    b
}
