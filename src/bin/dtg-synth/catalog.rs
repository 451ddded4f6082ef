//! `dtg-synth catalog [--json]`: metrics of the five catalog loops of the paper's Table 1.
use crate::{EXIT_INPUT, EXIT_OK};
use dtg_synth::report;
use std::process::ExitCode;

pub(crate) fn run_catalog(json: bool) -> ExitCode {
    let t = report::catalog_table();
    if json {
        match serde_json::to_string_pretty(&t.json()) {
            Ok(s) => outln!("{s}"),
            Err(e) => {
                eprintln!("error: {e}");
                return ExitCode::from(EXIT_INPUT);
            }
        }
    } else {
        out!("{}", t.text());
    }
    ExitCode::from(EXIT_OK)
}
