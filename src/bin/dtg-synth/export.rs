//! `dtg-synth export DESIGN.yaml --to python-control|matlab|json-ss [--out FILE]`: the
//! design as a python-control script, a MATLAB script or a JSON state-space file.
use crate::{guarded, input_error, EXIT_INPUT, EXIT_OK};
use dtg_synth::format::{export, yaml};
use dtg_synth::util::io::{refuse_overwriting_inputs, write_atomic};
use std::path::Path;
use std::process::ExitCode;

/// `--to` of the command line (clap), mapped onto the library's closed enum.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum ExportTo {
    /// Runnable python-control script (`python3 FILE --check` prints JSON metrics).
    PythonControl,
    /// MATLAB script (Control System Toolbox: tf, ss, connect, getLoopTransfer).
    Matlab,
    /// JSON file of the state-space matrices (format dtg-synth-ss, version 1).
    JsonSs,
}

impl From<ExportTo> for export::Target {
    fn from(t: ExportTo) -> Self {
        match t {
            ExportTo::PythonControl => export::Target::PythonControl,
            ExportTo::Matlab => export::Target::Matlab,
            ExportTo::JsonSs => export::Target::JsonSs,
        }
    }
}

pub(crate) fn run_export(file: &Path, to: ExportTo, out: Option<&Path>) -> ExitCode {
    let outs: Vec<std::path::PathBuf> = out.into_iter().map(Path::to_path_buf).collect();
    if let Err(e) = refuse_overwriting_inputs(&[file], &outs) {
        eprintln!("error: {e}");
        return ExitCode::from(EXIT_INPUT);
    }
    let design = match yaml::read_design(file) {
        Ok(d) => d,
        Err(e) => return input_error(&e),
    };
    let name = file.display().to_string();
    let text = match guarded(&name, move || export::export(&design, to.into())) {
        Ok(t) => t,
        Err(e) => return input_error(&e),
    };
    match out {
        None => {
            out!("{text}");
            ExitCode::from(EXIT_OK)
        }
        Some(path) => match write_atomic(path, text.as_bytes()) {
            Ok(()) => ExitCode::from(EXIT_OK),
            Err(e) => {
                eprintln!("error: cannot write {}: {e}", path.display());
                ExitCode::from(EXIT_INPUT)
            }
        },
    }
}
