//! `dtg-synth export DESIGN.yaml --to python-control|matlab|json-ss|c [--out FILE]`: the
//! design as a python-control script, a MATLAB script, a JSON state-space file or its
//! controller as a C difference equation.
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
    /// C difference equation of the controller at the design's `sampling:` (double and
    /// fixed point, with a test vector: `cc -DDTG_TEST_MAIN FILE.c -lm`).
    C,
}

impl ExportTo {
    /// The export of `design` as text, or why there is none: the field and the message
    /// (for C: no `sampling:`; for the scripts: what the sampled loop is not verified for).
    fn text(self, design: &dtg_synth::spec::DesignFile) -> Result<String, (String, String)> {
        let target = match self {
            ExportTo::PythonControl => export::Target::PythonControl,
            ExportTo::Matlab => export::Target::Matlab,
            ExportTo::JsonSs => export::Target::JsonSs,
            ExportTo::C => {
                return export::c::source(design).map_err(|e| ("sampling".into(), e.to_string()))
            }
        };
        export::export(design, target).map_err(|e| (e.field().to_string(), e.to_string()))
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
    let text = match guarded(&name, move || to.text(&design)) {
        Ok(Ok(t)) => t,
        Ok(Err((field, message))) => {
            return input_error(&dtg_synth::spec::InputError {
                file: name,
                field: Some(field),
                line: None,
                message,
            })
        }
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
