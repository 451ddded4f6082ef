//! `dtg-synth SPEC [--out DIR]`: synthesize a loop for a spec, verify it, write its outputs.
use crate::{EXIT_INPUT, EXIT_NOT_MET};
use std::path::Path;
use std::process::ExitCode;

pub(crate) fn run_synthesis(spec_path: &Path, out: Option<&Path>) -> ExitCode {
    let t0 = std::time::Instant::now();
    match dtg_synth::output::run_spec(spec_path, out) {
        Ok((r, summary)) => {
            out!("{summary}");
            outln!(
                "synthesis and verification took {:.1} ms",
                t0.elapsed().as_secs_f64() * 1e3
            );
            if r.met {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(EXIT_NOT_MET)
            }
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(EXIT_INPUT)
        }
    }
}
