//! `dtg-synth index SPEC... [--results DIR]`: results/README.md, each spec's loop beside the
//! catalog loop.
use crate::{input_error, EXIT_INPUT};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

pub(crate) fn run_index(specs: &[PathBuf], results: &Path) -> ExitCode {
    match dtg_synth::report::results_index::index_markdown(specs, results) {
        Ok(md) => {
            let p = results.join("README.md");
            // The inputs: every spec and the design files the index read.
            let designs: Vec<PathBuf> = specs
                .iter()
                .filter_map(|f| dtg_synth::format::yaml::read_spec(f).ok())
                .map(|s| results.join(&s.name).join("design.yaml"))
                .collect();
            let inputs: Vec<&Path> = specs
                .iter()
                .chain(designs.iter())
                .map(|p| p.as_path())
                .collect();
            let out = [p.clone()];
            if let Err(e) = dtg_synth::output::refuse_overwriting_inputs(&inputs, &out) {
                eprintln!("error: {e}");
                return ExitCode::from(EXIT_INPUT);
            }
            match dtg_synth::util::io::write_atomic(&p, md.as_bytes()) {
                Ok(()) => {
                    outln!("wrote {}", p.display());
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("error: {}: cannot write output: {e}", p.display());
                    ExitCode::from(EXIT_INPUT)
                }
            }
        }
        Err(e) => input_error(&e),
    }
}
