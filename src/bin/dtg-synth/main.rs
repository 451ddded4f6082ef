//! `dtg-synth`: command line. Thin: parsing of arguments, dispatch, exit codes.
//!
//! Exit codes: 0 verified and every requirement met; 1 input error (bad arguments, bad
//! file; message `error: ...` on stderr); 2 some requirement not met (an unstable loop
//! counts as not met).

use clap::{Parser, Subcommand};
use dtg_synth::spec::{DesignFile, InputError, Requirements, DEFAULT_CROSS_ERROR_AT_HZ};
use dtg_synth::{format::yaml, report, report::paper, verify, verify::checks};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

mod sweep;
use sweep::run_sweep;

const EXIT_OK: u8 = 0;
const EXIT_INPUT: u8 = 1;
const EXIT_NOT_MET: u8 = 2;

/// `print!` that ends the program quietly when stdout is closed (`dtg-synth ... | head`)
/// instead of panicking on the broken pipe.
macro_rules! out {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        if let Err(e) = write!(std::io::stdout(), $($arg)*) {
            exit_on_stdout_error(e);
        }
    }};
}

/// `println!` counterpart of `out!`.
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        if let Err(e) = writeln!(std::io::stdout(), $($arg)*) {
            exit_on_stdout_error(e);
        }
    }};
}

fn exit_on_stdout_error(e: std::io::Error) -> ! {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        std::process::exit(0);
    }
    eprintln!("error: cannot write to standard output: {e}");
    std::process::exit(EXIT_INPUT as i32);
}

#[derive(Parser, Debug)]
#[command(
    name = "dtg-synth",
    version,
    about = "Synthesis and verification of rebalance loops of dynamically tuned gyroscopes (rate mode)",
    long_about = "Synthesis and verification of rebalance loops of dynamically tuned gyroscopes \
                  (rate mode).\n\nMain job: `dtg-synth SPEC.yaml [--out DIR]` synthesizes K, T1, T2 \
                  for a spec. Subcommands verify a design, print the catalog, or reproduce the \
                  paper's figures.\n\nExit codes: 0 all requirements met, 1 input error, 2 some \
                  requirement not met.",
    args_conflicts_with_subcommands = true
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,

    /// Synthesis spec (YAML), e.g. specs/mg4.yaml: synthesize a loop that meets it.
    #[arg(value_name = "SPEC")]
    spec: Option<PathBuf>,

    /// Output directory of the synthesis.
    #[arg(long, value_name = "DIR", requires = "spec")]
    out: Option<PathBuf>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Verify a design file (gyro, loop, optional compensator and requirements).
    Verify {
        /// Design file (YAML).
        file: PathBuf,
        /// Print the report as JSON instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Metrics of the five catalog loops of the paper's Table 1.
    Catalog {
        /// Print JSON (an array) instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Write results/README.md: each spec's synthesized loop beside the catalog loop,
    /// requirement by requirement (reads SPEC files and RESULTS/<name>/design.yaml).
    Index {
        /// Spec files.
        #[arg(required = true)]
        specs: Vec<PathBuf>,
        /// Folder holding <name>/design.yaml; the index is written there as README.md.
        #[arg(long, value_name = "DIR", default_value = "results")]
        results: PathBuf,
    },
    /// Design-space sweep: `sweep SWEEP.yaml [--out DIR] [--shard i/N] [--jobs N]`, or
    /// `sweep merge DIR... --out DIR` to join shards. Exit 0 done, 130 interrupted, 1 error.
    Sweep(SweepArgs),
    /// Regenerate report.md, report.html and the SVG figures of a design file, from the
    /// file alone (default: into the design's folder).
    Report {
        /// Design file (YAML), e.g. results/mg4/design.yaml.
        design: PathBuf,
        /// Output directory (default: the design file's folder).
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// Extra ADC modules for the test-bench plan (YAML list `adc_modules:`), added to
        /// the paper's Table 2.
        #[arg(long, value_name = "FILE")]
        adc: Option<PathBuf>,
        /// Measuring resistor of the bench plan, Ω.
        #[arg(long, value_name = "OHM", default_value_t = 100.0)]
        resistor_ohm: f64,
        /// Wanted rate amplitude of the bench plan, °/s (capped by the gyro's range and the
        /// bench's 2°).
        #[arg(long, value_name = "DPS", default_value_t = 10.0)]
        rate_dps: f64,
    },
    /// Two designs side by side: metrics table (printed), and with --out compare.md,
    /// compare.html and overlaid figures.
    Compare {
        /// First design file (A).
        a: PathBuf,
        /// Second design file (B).
        b: PathBuf,
        /// Write compare.md, compare.html and the SVG figures here.
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// Rotary-vibration bench suspension calculator (paper, eq. 7), with the paper's
    /// inputs as defaults and a comparison with its stated figures.
    Bench(BenchArgs),
    /// Reproduce the paper's cross-channel figures (Fig. 4 CSV, comparison README.md).
    Paper {
        /// Output directory.
        #[arg(long, value_name = "DIR", default_value = "results/paper")]
        out: PathBuf,
    },
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            // --help / --version are not errors; usage errors are input errors (exit 1,
            // not clap's default 2, which here means "requirement not met").
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { EXIT_INPUT } else { EXIT_OK });
        }
    };
    match cli.command {
        Some(Command::Verify { file, json }) => run_verify(&file, json),
        Some(Command::Catalog { json }) => run_catalog(json),
        Some(Command::Paper { out }) => run_paper(&out),
        Some(Command::Sweep(a)) => run_sweep(a),
        Some(Command::Index { specs, results }) => run_index(&specs, &results),
        Some(Command::Report {
            design,
            out,
            adc,
            resistor_ohm,
            rate_dps,
        }) => run_report(
            &design,
            out.as_deref(),
            adc.as_deref(),
            resistor_ohm,
            rate_dps,
        ),
        Some(Command::Compare { a, b, out }) => run_compare(&a, &b, out.as_deref()),
        Some(Command::Bench(args)) => run_bench(&args),
        None => match cli.spec {
            Some(spec) => run_synthesis(&spec, cli.out.as_deref()),
            None => {
                eprintln!(
                    "error: no spec file or subcommand given\n\n\
                     usage: dtg-synth SPEC.yaml [--out DIR]\n       \
                     dtg-synth verify FILE [--json]\n       \
                     dtg-synth catalog [--json]\n       \
                     dtg-synth paper [--out DIR]\n\nSee `dtg-synth --help`."
                );
                ExitCode::from(EXIT_INPUT)
            }
        },
    }
}

// =======================================================================================
// SYNTHESIS ENTRY POINT (lead: fill in).
// `dtg-synth SPEC [--out DIR]`: the positional spec path with no subcommand. The clap
// structure above already routes here; `out` is None when --out was not given (choose
// the default output folder here, e.g. from the spec's name). Keep the exit codes:
// 0 met, 1 input error (`error: <InputError>` on stderr), 2 not met.
// =======================================================================================
fn run_synthesis(spec_path: &Path, out: Option<&Path>) -> ExitCode {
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
// =======================================================================================

fn run_index(specs: &[PathBuf], results: &Path) -> ExitCode {
    match dtg_synth::report::results_index::index_markdown(specs, results) {
        Ok(md) => {
            let p = results.join("README.md");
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

fn input_error(e: &InputError) -> ExitCode {
    eprintln!("error: {e}");
    ExitCode::from(EXIT_INPUT)
}

/// Run `f`, turning a panic (a numerical failure on extreme but valid inputs) into an
/// input-style error naming the file instead of a crash.
fn guarded<T>(file: &str, f: impl FnOnce() -> T + std::panic::UnwindSafe) -> Result<T, InputError> {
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

fn requirements_of(design: &DesignFile) -> Requirements {
    design.requirements.clone().unwrap_or(Requirements {
        cross_error_at_hz: DEFAULT_CROSS_ERROR_AT_HZ,
        ..Requirements::default()
    })
}

fn run_verify(file: &Path, json: bool) -> ExitCode {
    let design = match yaml::read_design(file) {
        Ok(d) => d,
        Err(mut e) => {
            // A spec given to `verify`: say so rather than report its keys as unknown.
            if let Ok(text) = std::fs::read_to_string(file) {
                if let Ok(false) = yaml::is_design(&e.file, &text) {
                    e.field = None;
                    e.line = None;
                    e.message = format!(
                        "not a design file (no top-level `loop:`): this looks like a synthesis \
                         spec; run `dtg-synth {}` to synthesize a loop for it",
                        file.display()
                    );
                }
            }
            return input_error(&e);
        }
    };
    let req = requirements_of(&design);
    let name = file.display().to_string();
    let d2 = design.clone();
    let result = guarded(&name, move || {
        let rs = dtg_synth::model::RateSensor::new(d2.gyro.clone(), d2.lp);
        let comp = d2.compensator.as_ref();
        let mut freqs = vec![DEFAULT_CROSS_ERROR_AT_HZ];
        if req.cross_error_at_hz != DEFAULT_CROSS_ERROR_AT_HZ {
            freqs.push(req.cross_error_at_hz);
        }
        let m = verify::verify(&rs, comp, &freqs);
        let chk = checks::check(&req, &rs, comp, &m);
        let text = if json {
            let v = report::verify_json(&d2, &m, &chk);
            let mut s = serde_json::to_string_pretty(&v).expect("JSON without NaN");
            s.push('\n');
            s
        } else {
            report::verify_text(&d2, &m, &chk)
        };
        (text, checks::all_met(&chk))
    });
    match result {
        Ok((text, met)) => {
            out!("{text}");
            ExitCode::from(if met { EXIT_OK } else { EXIT_NOT_MET })
        }
        Err(e) => input_error(&e),
    }
}

fn run_catalog(json: bool) -> ExitCode {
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

fn run_paper(out: &Path) -> ExitCode {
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

#[derive(clap::Args, Debug)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
struct SweepArgs {
    #[command(subcommand)]
    command: Option<SweepCommand>,
    /// Sweep file (YAML), e.g. specs/sweeps/nightly.yaml.
    #[arg(value_name = "SWEEP", required = true)]
    file: Option<PathBuf>,
    /// Output directory (default results/sweeps/<name>, a shard's .../shard-<i>-of-<N>).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Run the specs whose index mod N is i - 1 (i from 1 to N).
    #[arg(long, value_name = "i/N")]
    shard: Option<String>,
    /// Worker threads (default: one per core).
    #[arg(long, value_name = "N")]
    jobs: Option<usize>,
}

#[derive(Subcommand, Debug)]
enum SweepCommand {
    /// Join the outputs of shards into one results.jsonl, summary.csv and summary.md.
    Merge {
        /// Output directories of the shards.
        #[arg(value_name = "DIR", required = true)]
        dirs: Vec<PathBuf>,
        /// Directory of the merged outputs.
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        /// Merge even if some specs are missing.
        #[arg(long)]
        partial: bool,
    },
}

// ---------------------------------------------------------------------------------------
// report, compare, bench
// ---------------------------------------------------------------------------------------

fn run_report(
    design: &Path,
    out: Option<&Path>,
    adc: Option<&Path>,
    resistor_ohm: f64,
    rate_dps: f64,
) -> ExitCode {
    for (flag, x) in [("--resistor-ohm", resistor_ohm), ("--rate-dps", rate_dps)] {
        if !(x.is_finite() && x > 0.0) {
            eprintln!("error: {flag}: must be a finite number > 0, found {x}");
            return ExitCode::from(EXIT_INPUT);
        }
    }
    let mut opts = report::ReportOptions {
        resistor_ohm,
        rate_dps,
        ..Default::default()
    };
    if let Some(f) = adc {
        match yaml::read_adcs(f) {
            Ok(list) => {
                opts.extra_adcs = list;
                opts.adc_source = Some(f.display().to_string());
            }
            Err(e) => return input_error(&e),
        }
    }
    let name = design.display().to_string();
    let d = design.to_path_buf();
    let o = out.map(|p| p.to_path_buf());
    let r = guarded(&name, move || {
        dtg_synth::output::write_design_report(&d, o.as_deref(), &opts)
    });
    match r {
        Ok(Ok((files, met))) => {
            for f in files {
                outln!("wrote {}", f.display());
            }
            ExitCode::from(if met { EXIT_OK } else { EXIT_NOT_MET })
        }
        Ok(Err(e)) => {
            eprintln!("error: {e}");
            ExitCode::from(EXIT_INPUT)
        }
        Err(e) => input_error(&e),
    }
}

fn run_compare(a: &Path, b: &Path, out: Option<&Path>) -> ExitCode {
    let da = match yaml::read_design(a) {
        Ok(d) => d,
        Err(e) => return input_error(&e),
    };
    let db = match yaml::read_design(b) {
        Ok(d) => d,
        Err(e) => return input_error(&e),
    };
    let names = [a.display().to_string(), b.display().to_string()];
    let label = format!("{} and {}", names[0], names[1]);
    let c = guarded(&label, move || {
        report::compare(&da, &db, [names[0].as_str(), names[1].as_str()])
    });
    let c = match c {
        Ok(Ok(c)) => c,
        Ok(Err(m)) => {
            eprintln!("error: {label}: {m}");
            return ExitCode::from(EXIT_INPUT);
        }
        Err(e) => return input_error(&e),
    };
    out!("{}", c.text());
    if let Some(dir) = out {
        if let Err(e) = std::fs::create_dir_all(dir) {
            eprintln!("error: {}: cannot write output: {e}", dir.display());
            return ExitCode::from(EXIT_INPUT);
        }
        for (name, text) in &c.files {
            let p = dir.join(name);
            if let Err(e) = dtg_synth::util::io::write_atomic(&p, text.as_bytes()) {
                eprintln!("error: {}: cannot write output: {e}", p.display());
                return ExitCode::from(EXIT_INPUT);
            }
            outln!("wrote {}", p.display());
        }
    }
    ExitCode::from(EXIT_OK)
}

/// Inputs of the bench suspension calculator; the defaults are the paper's bench
/// (R = 39 mm; steel 50KhFA strips L = 45 mm, b = 15 mm, h = 0.153 mm; 0.5 kg).
#[derive(clap::Args, Debug)]
struct BenchArgs {
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
    /// Young's modulus E of the strips, Pa (paper: steel 50KhFA; 2.1e11 assumed).
    #[arg(long, value_name = "PA", default_value_t = 2.1e11)]
    youngs_modulus_pa: f64,
    /// Poisson's ratio (shear-corrected vertical stiffness only).
    #[arg(long, value_name = "NU", default_value_t = 0.3)]
    poisson_ratio: f64,
    /// Strip length L, m.
    #[arg(long, value_name = "M", default_value_t = 45e-3)]
    strip_length_m: f64,
    /// Strip width b (along the rotation axis), m.
    #[arg(long, value_name = "M", default_value_t = 15e-3)]
    strip_width_m: f64,
    /// Strip thickness h (in the plane of rotation), m.
    #[arg(long, value_name = "M", default_value_t = 0.153e-3)]
    strip_thickness_m: f64,
    /// Platform radius R, m.
    #[arg(long, value_name = "M", default_value_t = 39e-3)]
    platform_radius_m: f64,
    /// Mass of the platform with the gyro, kg.
    #[arg(long, value_name = "KG", default_value_t = 0.5)]
    platform_mass_kg: f64,
    /// Moment of inertia of the platform with the gyro about its axis, kg·m² (not given
    /// in the paper): gives the angular natural frequency.
    #[arg(long, value_name = "KG_M2")]
    platform_inertia_kg_m2: Option<f64>,
    /// Number of strips (eq. 7's factor 16 is 4 strips).
    #[arg(long, value_name = "N", default_value_t = 4)]
    strips: usize,
}

fn run_bench(a: &BenchArgs) -> ExitCode {
    use dtg_synth::model::testbench;
    let mut checks: Vec<(&str, f64)> = vec![
        ("--youngs-modulus-pa", a.youngs_modulus_pa),
        ("--strip-length-m", a.strip_length_m),
        ("--strip-width-m", a.strip_width_m),
        ("--strip-thickness-m", a.strip_thickness_m),
        ("--platform-radius-m", a.platform_radius_m),
        ("--platform-mass-kg", a.platform_mass_kg),
    ];
    if let Some(j) = a.platform_inertia_kg_m2 {
        checks.push(("--platform-inertia-kg-m2", j));
    }
    for (flag, x) in checks {
        if !(x.is_finite() && x > 0.0) {
            eprintln!("error: {flag}: must be a finite number > 0, found {x}");
            return ExitCode::from(EXIT_INPUT);
        }
    }
    if !(a.poisson_ratio.is_finite() && (0.0..0.5).contains(&a.poisson_ratio)) {
        eprintln!(
            "error: --poisson-ratio: must be in [0, 0.5), found {}",
            a.poisson_ratio
        );
        return ExitCode::from(EXIT_INPUT);
    }
    if a.strips == 0 {
        eprintln!("error: --strips: must be at least 1, found 0");
        return ExitCode::from(EXIT_INPUT);
    }
    let p = testbench::SuspensionInputs {
        youngs_modulus_pa: a.youngs_modulus_pa,
        poisson_ratio: a.poisson_ratio,
        strip_length_m: a.strip_length_m,
        strip_width_m: a.strip_width_m,
        strip_thickness_m: a.strip_thickness_m,
        platform_radius_m: a.platform_radius_m,
        platform_inertia_kg_m2: a.platform_inertia_kg_m2,
        platform_mass_kg: a.platform_mass_kg,
        strips: a.strips,
    };
    let text = report::bench_text(&p, a.json);
    out!("{text}");
    ExitCode::from(EXIT_OK)
}
