//! `dtg-synth`: command line. Thin: parsing of arguments, dispatch, exit codes.
//!
//! Exit codes: 0 verified and every requirement met; 1 input error (bad arguments, bad
//! file; message `error: ...` on stderr); 2 some requirement not met (an unstable loop
//! counts as not met).

// Functions stay short (default limit, 100 lines); `.ci/run` denies warnings.
#![warn(clippy::too_many_lines)]

use dtg_synth::spec::InputError;
use std::process::ExitCode;

pub(crate) const EXIT_OK: u8 = 0;
pub(crate) const EXIT_INPUT: u8 = 1;
pub(crate) const EXIT_NOT_MET: u8 = 2;

/// `print!` that ends the program quietly when stdout is closed (`dtg-synth ... | head`)
/// instead of panicking on the broken pipe.
macro_rules! out {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        if let Err(e) = write!(std::io::stdout(), $($arg)*) {
            $crate::exit_on_stdout_error(e);
        }
    }};
}

/// `println!` counterpart of `out!`.
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        if let Err(e) = writeln!(std::io::stdout(), $($arg)*) {
            $crate::exit_on_stdout_error(e);
        }
    }};
}

pub(crate) fn exit_on_stdout_error(e: std::io::Error) -> ! {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        std::process::exit(0);
    }
    eprintln!("error: cannot write to standard output: {e}");
    std::process::exit(EXIT_INPUT as i32);
}

mod args;
mod bench;
mod bench_sim;
mod calibrate;
mod calibration_study;
mod catalog;
mod compare;
mod completions;
mod export;
mod index;
mod init;
mod min_rate;
mod paper;
mod parse;
mod report;
mod sweep;
mod sweep_jobs;
mod synthesize;
mod verify;
mod verify_unit;

use args::Command;

fn main() -> ExitCode {
    let cli = match parse::parse() {
        Ok(c) => c,
        Err(e) => {
            // --help / --version are not errors; usage errors are input errors (exit 1,
            // not clap's default 2, which here means "requirement not met").
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { EXIT_INPUT } else { EXIT_OK });
        }
    };
    match cli.command {
        Some(Command::Verify {
            file,
            json,
            unit,
            sampling,
        }) => match unit {
            None => verify::run_verify(&file, json, &sampling),
            Some(u) => verify_unit::run_verify_unit(&file, &u, json),
        },
        Some(Command::Catalog { json }) => catalog::run_catalog(json),
        Some(Command::CalibrationStudy(a)) => calibration_study::run_calibration_study(&a),
        Some(Command::Paper { out }) => paper::run_paper(&out),
        Some(Command::Sweep(a)) => sweep::run_sweep(a.with_capped_jobs()),
        Some(Command::MinRate(a)) => min_rate::run_min_rate(&a),
        Some(Command::Index { specs, results }) => index::run_index(&specs, &results),
        Some(Command::Report {
            design,
            out,
            adc,
            resistor_ohm,
            rate_dps,
        }) => report::run_report(
            &design,
            out.as_deref(),
            adc.as_deref(),
            resistor_ohm,
            rate_dps,
        ),
        Some(Command::Compare { a, b, out, json }) => {
            compare::run_compare(&a, &b, out.as_deref(), json)
        }
        Some(Command::Bench(args)) => bench::run_bench(&args),
        Some(Command::Init(a)) => init::run_init(&a),
        Some(Command::Completions { shell }) => completions::run_completions(shell),
        Some(Command::Export { design, to, out }) => {
            export::run_export(&design, to, out.as_deref())
        }
        Some(Command::BenchSim(args)) => bench_sim::run_bench_sim(&args),
        Some(Command::BenchRecord { record }) => bench_sim::run_bench_record(&record),
        Some(Command::Calibrate {
            record,
            design,
            out,
        }) => calibrate::run_calibrate(&record, &design, out.as_deref()),
        None => match cli.spec {
            Some(spec) => synthesize::run_synthesis(&spec, cli.out.as_deref(), cli.json, cli.force),
            None => {
                // The short help: every subcommand, one line each.
                eprintln!(
                    "error: no spec file or subcommand given\n\n{}",
                    parse::command().render_help()
                );
                ExitCode::from(EXIT_INPUT)
            }
        },
    }
}

pub(crate) fn input_error(e: &InputError) -> ExitCode {
    eprintln!("error: {e}");
    ExitCode::from(EXIT_INPUT)
}

/// Run `f`, turning a panic (a numerical failure on extreme but valid inputs) into an
/// input-style error naming the file instead of a crash.
pub(crate) fn guarded<T>(
    file: &str,
    f: impl FnOnce() -> T + std::panic::UnwindSafe,
) -> Result<T, InputError> {
    let prev = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let r = std::panic::catch_unwind(f);
    std::panic::set_hook(prev);
    r.map_err(|p| {
        let msg = p
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| p.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown failure".into());
        InputError {
            file: file.to_string(),
            field: None,
            line: None,
            message: format!(
                "the design could not be evaluated (parameters out of numerical range?): {msg}"
            ),
        }
    })
}
