//! `dtg-synth completions SHELL`: a shell completion script (clap_complete), generated
//! from the same clap definition the parser uses.
use crate::EXIT_OK;
use std::process::ExitCode;

pub(crate) fn run_completions(shell: clap_complete::Shell) -> ExitCode {
    let mut cmd = crate::parse::command();
    let mut script = Vec::new();
    clap_complete::generate(shell, &mut cmd, "dtg-synth", &mut script);
    out!("{}", String::from_utf8_lossy(&script));
    ExitCode::from(EXIT_OK)
}
