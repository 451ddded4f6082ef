//! `dtg-synth paper [--out DIR]`: reproduce the paper's cross-channel figures.
use crate::{EXIT_INPUT, EXIT_OK};
use dtg_synth::report::paper;
use std::path::Path;
use std::process::ExitCode;

pub(crate) fn run_paper(out: &Path) -> ExitCode {
    let p = paper::reproduce();
    match p.write(out) {
        Ok(files) => {
            for f in files {
                outln!("wrote {}", f.display());
            }
            ExitCode::from(EXIT_OK)
        }
        Err(e) => {
            eprintln!("error: {}: {e}", out.display());
            ExitCode::from(EXIT_INPUT)
        }
    }
}
