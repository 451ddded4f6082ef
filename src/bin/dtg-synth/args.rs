//! The command line's arguments (clap): the top level, the subcommands and their options.
//! Doc comments here are the `--help` text.

use clap::{Parser, Subcommand};
use dtg_synth::spec::ranges::Range;
use std::path::PathBuf;

#[derive(Parser, Debug)]
#[command(
    name = "dtg-synth",
    version,
    about = "Synthesis and verification of rebalance loops of dynamically tuned gyroscopes (rate mode)",
    long_about = "Synthesis and verification of rebalance loops of dynamically tuned gyroscopes \
                  (rate mode).\n\nMain job: `dtg-synth SPEC.yaml [--out DIR] [--json]` \
                  synthesizes K, T1, T2 for a spec, verifies the loop and writes design.yaml \
                  and its report. `dtg-synth init` prints a commented spec to start from.\n\n\
                  Exit codes: 0 all requirements met, 1 input or usage error, 2 some \
                  requirement not met.",
    args_conflicts_with_subcommands = true
)]
pub(crate) struct Cli {
    #[command(subcommand)]
    pub(crate) command: Option<Command>,

    /// Synthesis spec (YAML), e.g. specs/mg4.yaml: synthesize a loop that meets it.
    #[arg(value_name = "SPEC")]
    pub(crate) spec: Option<PathBuf>,

    /// Output directory of the synthesis (default results/<name>).
    #[arg(long, value_name = "DIR", requires = "spec")]
    pub(crate) out: Option<PathBuf>,

    /// Overwrite results/<name>/ even when it holds another spec's design or committed
    /// results (without it such a run is refused, exit 1, nothing written).
    #[arg(long, requires = "spec")]
    pub(crate) force: bool,

    /// Print the synthesis summary as JSON instead of text (the files are written alike).
    #[arg(long, requires = "spec")]
    pub(crate) json: bool,
}

/// `verify --rate-hz R [--delay-samples D] [--discretization M] [--prewarp-hz F]`: judge
/// the design as a sampled loop (in place of the design's own `sampling:`).
#[derive(clap::Args, Debug, Default)]
pub(crate) struct SamplingArgs {
    /// Verify the loop sampled at this rate, Hz (the controller mapped to z, the plant
    /// through a zero-order hold): says plainly when it is unstable and which mode goes.
    #[arg(long, value_name = "HZ", conflicts_with = "unit")]
    pub(crate) rate_hz: Option<f64>,
    /// Computation delay of the sampled loop, whole samples (default 0).
    #[arg(long, value_name = "N", requires = "rate_hz")]
    pub(crate) delay_samples: Option<f64>,
    /// How the controller is mapped to z: tustin (default), tustin_prewarp, zoh, matched.
    #[arg(long, value_name = "METHOD", requires = "rate_hz")]
    pub(crate) discretization: Option<String>,
    /// Prewarp frequency of tustin_prewarp, Hz.
    #[arg(long, value_name = "HZ", requires = "rate_hz")]
    pub(crate) prewarp_hz: Option<f64>,
}

/// Top-level options that take a value: the first other word is the SPEC or a subcommand.
pub(crate) const TOP_LEVEL_VALUE_OPTIONS: &[&str] = &["--out"];

#[derive(Subcommand, Debug)]
pub(crate) enum Command {
    /// Verify a design file (gyro, loop, optional compensator and requirements).
    Verify {
        /// Design file (YAML).
        file: PathBuf,
        /// Print the report as JSON instead of text.
        #[arg(long)]
        json: bool,
        /// Verify the design on this unit (true-unit file, as examples/unit_mg4.yaml) with
        /// the real 2×2 model: per-channel margins and per-axis outputs.
        #[arg(long, value_name = "UNIT.yaml")]
        unit: Option<PathBuf>,
        #[command(flatten)]
        sampling: SamplingArgs,
    },
    /// Metrics of the five catalog loops of the paper's Table 1.
    Catalog {
        /// Print JSON (an array) instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Write results/README.md: each spec's loop beside the catalog loop.
    ///
    /// Requirement by requirement; reads the SPEC files and RESULTS/<name>/design.yaml.
    Index {
        /// Spec files.
        #[arg(required = true)]
        specs: Vec<PathBuf>,
        /// Folder holding <name>/design.yaml; the index is written there as README.md.
        #[arg(long, value_name = "DIR", default_value = "results")]
        results: PathBuf,
    },
    /// Design-space sweep: many specs from one sweep file, sharded, merged, on a cluster.
    ///
    /// `sweep SWEEP.yaml [--out DIR] [--shard i/N] [--jobs N]`, or `sweep merge DIR...
    /// --out DIR` to join shards, `sweep slurm|k8s SWEEP --shards N --out DIR` to write job
    /// scripts, `sweep status DIR...` to see what they did. `dtg-synth init --sweep` prints
    /// a small sweep file. Exit 0 done, 130 interrupted, 1 error.
    Sweep(SweepArgs),
    /// The lowest sample rate at which the synthesis still meets a spec, for a delay.
    ///
    /// A log scan of rates from just above the lowest valid one (the Nyquist frequency
    /// above the required bandwidth and the cross-error frequencies) up to --top-hz, then a
    /// bisection to --resolution-pct; the spec synthesized on the sampled loop at each
    /// (docs/digital.md). Exit 0 met at some rate, 2 not met up to the top, 1 error.
    MinRate(crate::min_rate::MinRateArgs),
    /// Regenerate report.md, report.html and the figures of a design file.
    ///
    /// From the design file alone (default: into the design's folder).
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
        /// Measuring resistor of the bench plan, Ω (1e-3 to 1e9).
        #[arg(long, value_name = "OHM", default_value_t = 100.0)]
        resistor_ohm: f64,
        /// Wanted rate amplitude of the bench plan, °/s (capped by the gyro's range and the
        /// bench's 2°; 1e-3 to 1e6).
        #[arg(long, value_name = "DPS", default_value_t = 10.0)]
        rate_dps: f64,
    },
    /// Two designs side by side: metrics, checks, and with --out overlaid figures.
    ///
    /// Prints the metrics table (or with --json both designs' metrics and checks); with
    /// --out also writes compare.md, compare.html and the overlaid figures.
    Compare {
        /// First design file (A).
        a: PathBuf,
        /// Second design file (B).
        b: PathBuf,
        /// Write compare.md, compare.html and the SVG figures here.
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// Print both designs' metrics and checks as JSON instead of the table.
        #[arg(long)]
        json: bool,
    },
    /// Rotary-vibration bench suspension calculator (paper, eq. 7).
    ///
    /// The paper's inputs are the defaults; the output compares with its stated figures.
    Bench(BenchArgs),
    /// Write a design as a python-control or MATLAB script, or as state-space JSON.
    ///
    /// The script or file rebuilds the 2×2 plant, the loop, the compensator, the closed loop
    /// and L_x (transfer functions and state space); stdout without --out.
    Export {
        /// Design file (YAML), e.g. results/mg4/design.yaml.
        design: PathBuf,
        /// Target format.
        #[arg(long, value_enum)]
        to: crate::export::ExportTo,
        /// Output file (written atomically).
        #[arg(long, value_name = "FILE")]
        out: Option<PathBuf>,
    },
    /// Simulate a unit's acceptance test on the bench and write its bench record.
    ///
    /// The unit's true parameters (per-channel gains), a design's loop, its bench plan and a
    /// Table 2 ADC (quantisation and noise, from a seed).
    BenchSim(crate::bench_sim::BenchSimArgs),
    /// Read and check a bench record; print each test's main and cross amplitude and phase.
    ///
    /// The record format is docs/bench-record.md (CSV under a JSON header).
    BenchRecord {
        /// The record (CSV under a JSON header).
        record: PathBuf,
    },
    /// Fit a unit's parameters to its bench record, with 95 % intervals and residuals.
    ///
    /// Demodulates each test, fits A/H, K_x/H, K_y/H and H/K_tq per channel (all the
    /// voltages identify; docs/calibration.md) and prints them beside the design's nominal
    /// ones with each test's main and cross error; --out writes DIR/unit.yaml.
    Calibrate {
        /// The bench record (docs/bench-record.md).
        record: PathBuf,
        /// The design the unit was tested with (its loop T1, T2 and nominal gyro).
        #[arg(long, value_name = "DESIGN.yaml")]
        design: PathBuf,
        /// Directory for unit.yaml (created if missing; written atomically).
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// Closed-loop calibration study: coverage, unit vs fixed compensators, ADC resolution.
    ///
    /// Simulated units in the tolerance box, tested with the Table 2 ADC modules and
    /// calibrated; writes README.md, CSV data and SVG figures (docs/calibration.md).
    CalibrationStudy(crate::calibration_study::CalibrationStudyArgs),
    /// Reproduce the paper's cross-channel figures (Fig. 4 CSV and SVG, comparison README.md).
    Paper {
        /// Output directory.
        #[arg(long, value_name = "DIR", default_value = "results/paper")]
        out: PathBuf,
    },
    /// Print (or write) a commented spec, or a small sweep file, to start from.
    ///
    /// Every spec key with its unit, range and default; the file synthesizes as it is:
    /// `dtg-synth init --gyro MG-4 --out my.yaml && dtg-synth my.yaml` (the spec is named
    /// after its file: results/my/). The gyro is a catalog one (--gyro), or your own:
    /// all of --gyro-a, --gyro-h, --gyro-angle-sensor-gain, --gyro-torquer-gain,
    /// --gyro-amplifier-gain, or --gyro-file.
    Init(InitArgs),
    /// Print a shell completion script (bash, zsh, fish, powershell, elvish).
    ///
    /// E.g. `dtg-synth completions bash > ~/.local/share/bash-completion/completions/dtg-synth`.
    Completions {
        /// The shell.
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
}

#[derive(clap::Args, Debug)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub(crate) struct SweepArgs {
    #[command(subcommand)]
    pub(crate) command: Option<SweepCommand>,
    /// Sweep file (YAML), e.g. specs/sweeps/nightly.yaml.
    #[arg(value_name = "SWEEP", required = true)]
    pub(crate) file: Option<PathBuf>,
    /// Output directory (default results/sweeps/<name>, a shard's .../shard-<i>-of-<N>).
    #[arg(long, value_name = "DIR")]
    pub(crate) out: Option<PathBuf>,
    /// Run the specs whose index mod N is i - 1 (i from 1 to N).
    #[arg(long, value_name = "i/N")]
    pub(crate) shard: Option<String>,
    /// Worker threads (default: one per core). At most 4 per core and 256 in all: a larger
    /// N is capped, with a note on stderr.
    #[arg(long, value_name = "N")]
    pub(crate) jobs: Option<usize>,
}

impl SweepArgs {
    /// `--jobs` capped at `dtg_synth::sweep::max_jobs()`, saying so on stderr when it is.
    pub(crate) fn with_capped_jobs(mut self) -> SweepArgs {
        let cap = dtg_synth::sweep::max_jobs();
        if let Some(j) = self.jobs.filter(|&j| j > cap) {
            eprintln!(
                "note: --jobs {j} capped at {cap} worker threads (at most {} per core and {} \
                 in all)",
                dtg_synth::sweep::MAX_JOBS_PER_CORE,
                dtg_synth::sweep::MAX_JOBS
            );
            self.jobs = Some(cap);
        }
        self
    }
}

#[derive(Subcommand, Debug)]
pub(crate) enum SweepCommand {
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
    /// Write Slurm job scripts of a sharded sweep into DIR: sweep.sbatch (a job array,
    /// shard i -> DIR/shard-i-of-N), merge.sbatch (-> DIR/merged) and submit.sh (submits
    /// both, the merge with --dependency=afterany; prints the job ids).
    Slurm(Box<JobsArgs>),
    /// Write Kubernetes manifests of a sharded sweep into DIR (untested): k8s-sweep.yaml
    /// (an indexed Job), k8s-merge.yaml, and the sweep file copied to DIR/sweep.yaml.
    K8s(Box<K8sArgs>),
    /// Per shard of jobs directories (`sweep slurm`, `sweep k8s`): specs done, and the
    /// tasks to resubmit. Exit 0 every shard done, 2 some not done, 1 error.
    Status {
        /// Jobs directories.
        #[arg(value_name = "DIR", required = true)]
        dirs: Vec<PathBuf>,
    },
}

/// Options of `sweep k8s`.
#[derive(clap::Args, Debug)]
pub(crate) struct K8sArgs {
    #[command(flatten)]
    pub(crate) jobs: JobsArgs,
    /// Container image with dtg-synth on its PATH.
    #[arg(long, value_name = "IMAGE")]
    pub(crate) image: String,
    /// PersistentVolumeClaim mounted at DIR's path in every pod (DIR must be on it).
    #[arg(long, value_name = "NAME")]
    pub(crate) claim: String,
}

/// Options of `sweep slurm` and `sweep k8s`.
#[derive(clap::Args, Debug)]
pub(crate) struct JobsArgs {
    /// Sweep file (YAML).
    #[arg(value_name = "SWEEP")]
    pub(crate) file: PathBuf,
    /// Number of shards N (array tasks 1-N).
    #[arg(long, value_name = "N")]
    pub(crate) shards: usize,
    /// Jobs directory: scripts, shards, merge and logs.
    #[arg(long, value_name = "DIR")]
    pub(crate) out: PathBuf,
    /// CPUs per task (dtg-synth's worker threads).
    #[arg(long, value_name = "C", default_value_t = 1)]
    pub(crate) cpus_per_task: usize,
    /// Slurm time limit per task (e.g. 01:00:00).
    #[arg(long, value_name = "HH:MM:SS")]
    pub(crate) time: Option<String>,
    /// Slurm partition.
    #[arg(long, value_name = "P")]
    pub(crate) partition: Option<String>,
    /// Memory per task (Slurm --mem, e.g. 500M; Kubernetes request, e.g. 500Mi).
    #[arg(long, value_name = "M")]
    pub(crate) mem: Option<String>,
    /// The dtg-synth the jobs run (default: this one's absolute path; Kubernetes:
    /// `dtg-synth` on the image's PATH). Must exist at that path on every node.
    #[arg(long, value_name = "PATH")]
    pub(crate) bin: Option<PathBuf>,
}

/// Inputs of the bench suspension calculator; the defaults are the paper's bench
/// (R = 39 mm; steel 50KhFA strips L = 45 mm, b = 15 mm, h = 0.153 mm; 0.5 kg). Each
/// number must lie in its plausible range ([`BENCH_RANGES`], given in the help).
#[derive(clap::Args, Debug)]
pub(crate) struct BenchArgs {
    /// Print JSON instead of text.
    #[arg(long)]
    pub(crate) json: bool,
    /// Young's modulus E of the strips, Pa (paper: steel 50KhFA; 2.1e11 assumed; 1e6 to
    /// 1e13).
    #[arg(long, value_name = "PA", default_value_t = 2.1e11)]
    pub(crate) youngs_modulus_pa: f64,
    /// Poisson's ratio (shear-corrected vertical stiffness only; 0 to 0.5, excluded).
    #[arg(long, value_name = "NU", default_value_t = 0.3)]
    pub(crate) poisson_ratio: f64,
    /// Strip length L, m (1e-6 to 10).
    #[arg(long, value_name = "M", default_value_t = 45e-3)]
    pub(crate) strip_length_m: f64,
    /// Strip width b (along the rotation axis), m (1e-6 to 10).
    #[arg(long, value_name = "M", default_value_t = 15e-3)]
    pub(crate) strip_width_m: f64,
    /// Strip thickness h (in the plane of rotation), m (1e-6 to 10).
    #[arg(long, value_name = "M", default_value_t = 0.153e-3)]
    pub(crate) strip_thickness_m: f64,
    /// Platform radius R, m (1e-6 to 10).
    #[arg(long, value_name = "M", default_value_t = 39e-3)]
    pub(crate) platform_radius_m: f64,
    /// Mass of the platform with the gyro, kg (1e-6 to 1e4).
    #[arg(long, value_name = "KG", default_value_t = 0.5)]
    pub(crate) platform_mass_kg: f64,
    /// Moment of inertia of the platform with the gyro about its axis, kg·m² (not given
    /// in the paper): gives the angular natural frequency (1e-12 to 1e4).
    #[arg(long, value_name = "KG_M2")]
    pub(crate) platform_inertia_kg_m2: Option<f64>,
    /// Number of strips (eq. 7's factor 16 is 4 strips; 1 to 1000).
    #[arg(long, value_name = "N", default_value_t = 4)]
    pub(crate) strips: usize,
}

/// Plausible ranges of the `bench` options (flag, range): wide, and narrow enough that no
/// figure of the calculation overflows or underflows.
pub(crate) const BENCH_RANGES: &[(&str, Range)] = &[
    ("--youngs-modulus-pa", range(1e6, 1e13, "Pa")),
    ("--strip-length-m", range(1e-6, 10.0, "m")),
    ("--strip-width-m", range(1e-6, 10.0, "m")),
    ("--strip-thickness-m", range(1e-6, 10.0, "m")),
    ("--platform-radius-m", range(1e-6, 10.0, "m")),
    ("--platform-mass-kg", range(1e-6, 1e4, "kg")),
    ("--platform-inertia-kg-m2", range(1e-12, 1e4, "kg·m²")),
    ("--strips", range(1.0, 1000.0, "")),
];

/// Plausible ranges of the `report` options: every voltage of the bench plan is
/// proportional to both, and stays finite and nonzero.
pub(crate) const REPORT_RANGES: &[(&str, Range)] = &[
    ("--resistor-ohm", range(1e-3, 1e9, "Ω")),
    ("--rate-dps", range(1e-3, 1e6, "°/s")),
];

const fn range(lo: f64, hi: f64, unit: &'static str) -> Range {
    Range { lo, hi, unit }
}

/// `x` if it lies in the range of `flag` in `ranges` (the caller names the flag).
pub(crate) fn check_option(
    ranges: &[(&str, Range)],
    flag: &str,
    x: f64,
) -> Result<f64, dtg_synth::spec::ranges::ValueError> {
    match ranges.iter().find(|(f, _)| *f == flag) {
        Some((_, r)) => r.check(x),
        None => Ok(x),
    }
}

/// `dtg-synth init`: the file to write and its gyro.
#[derive(clap::Args, Debug)]
pub(crate) struct InitArgs {
    /// Catalog gyro of the spec (its name as `dtg-synth catalog` prints it); default MG-4.
    #[arg(long, value_name = "NAME", conflicts_with_all = ["gyro_file", "gyro_a"])]
    pub(crate) gyro: Option<String>,
    /// A gyro of your own from a YAML file: the inline gyro table (name, A, H,
    /// angle_sensor_gain, torquer_gain, amplifier_gain, rate_range_dps), or a spec or
    /// design file whose `gyro:` is read.
    #[arg(long, value_name = "FILE", conflicts_with = "gyro_a")]
    pub(crate) gyro_file: Option<PathBuf>,
    /// Inline gyro: name (default "inline").
    #[arg(long, value_name = "NAME", requires = "gyro_a")]
    pub(crate) gyro_name: Option<String>,
    /// Inline gyro: equatorial moment of inertia of the rotor A, N·m·s².
    #[arg(long, value_name = "A", allow_hyphen_values = true, requires_all = ["gyro_h", "gyro_angle_sensor_gain", "gyro_torquer_gain", "gyro_amplifier_gain"])]
    pub(crate) gyro_a: Option<f64>,
    /// Inline gyro: angular momentum of the rotor H, N·m·s.
    #[arg(
        long,
        value_name = "H",
        allow_hyphen_values = true,
        requires = "gyro_a"
    )]
    pub(crate) gyro_h: Option<f64>,
    /// Inline gyro: angle-sensor gain K_as, V/rad.
    #[arg(
        long,
        value_name = "V_PER_RAD",
        allow_hyphen_values = true,
        requires = "gyro_a"
    )]
    pub(crate) gyro_angle_sensor_gain: Option<f64>,
    /// Inline gyro: torquer gain K_tq, N·m/A.
    #[arg(
        long,
        value_name = "NM_PER_A",
        allow_hyphen_values = true,
        requires = "gyro_a"
    )]
    pub(crate) gyro_torquer_gain: Option<f64>,
    /// Inline gyro: amplifier gain K_amp of a reference loop, A/V (sets the default K
    /// search range, 0.1 to 10 times K_as·K_amp·K_tq).
    #[arg(
        long,
        value_name = "A_PER_V",
        allow_hyphen_values = true,
        requires = "gyro_a"
    )]
    pub(crate) gyro_amplifier_gain: Option<f64>,
    /// Inline gyro: measuring range, °/s (optional).
    #[arg(
        long,
        value_name = "DPS",
        allow_hyphen_values = true,
        requires = "gyro_a"
    )]
    pub(crate) gyro_rate_range_dps: Option<f64>,
    /// A sweep file (two specs) instead of a spec: run it with `dtg-synth sweep FILE`.
    #[arg(long)]
    pub(crate) sweep: bool,
    /// Write the file here instead of printing it (an existing file is not replaced); the
    /// spec (or sweep) is named after the file, so its output folder is its own.
    #[arg(long, value_name = "FILE")]
    pub(crate) out: Option<PathBuf>,
}
