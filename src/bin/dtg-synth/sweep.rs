//! `dtg-synth sweep FILE` and `dtg-synth sweep merge DIR...`: the command line of the
//! library's sweep (`dtg_synth::sweep`), which prints nothing. Here: the progress bar
//! (stderr a terminal) or the plain progress lines every
//! [`sweep::PLAIN_PROGRESS_EVERY`], the summary on stdout, and the signal handling.
//!
//! Signals live here, not in the library: on [`ProgressEvent::Armed`] the handler of
//! SIGINT/SIGTERM/SIGHUP is installed (once per process); the first signal calls
//! [`sweep::request_stop`] and says so on stderr (specs in flight get
//! [`sweep::CANCEL_AFTER`] to finish), the second exits at once with 130.

use crate::args::{SweepArgs, SweepCommand};
use crate::EXIT_INPUT;
use dtg_synth::sweep::{self, ProgressEvent, RunOptions, RunStart, Shard, Tally};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, OnceLock};
use std::time::Instant;

/// `dtg-synth sweep ...`: run or merge.
pub(crate) fn run_sweep(a: SweepArgs) -> ExitCode {
    ExitCode::from(match (a.command, a.file) {
        (Some(SweepCommand::Merge { dirs, out, partial }), _) => cli_merge(&dirs, &out, partial),
        (Some(SweepCommand::Slurm(j)), _) => crate::sweep_jobs::cli_slurm(&j),
        (Some(SweepCommand::K8s(k)), _) => crate::sweep_jobs::cli_k8s(&k.jobs, &k.image, &k.claim),
        (Some(SweepCommand::Status { dirs }), _) => crate::sweep_jobs::cli_status(&dirs),
        (None, Some(f)) => cli_run(&f, a.out.as_deref(), a.shard.as_deref(), a.jobs),
        (None, None) => EXIT_INPUT,
    })
}

static SIGNALS: AtomicUsize = AtomicUsize::new(0);
static HANDLER: std::sync::Once = std::sync::Once::new();

/// Install the SIGINT/SIGTERM/SIGHUP handler (once per process): the first signal asks the
/// sweep to stop taking specs, the second exits at once with status 130.
fn install_signal_handler() {
    SIGNALS.store(0, Ordering::SeqCst);
    HANDLER.call_once(|| {
        let _ = ctrlc::set_handler(|| {
            if SIGNALS.fetch_add(1, Ordering::SeqCst) == 0 {
                sweep::request_stop();
                eprintln!(
                    "\nsweep: interrupted; finishing the specs in flight (those not done in \
                     {} s are cancelled; signal again to quit at once; the sweep resumes \
                     where it stopped)",
                    sweep::CANCEL_AFTER.as_secs()
                );
            } else {
                std::process::exit(sweep::EXIT_INTERRUPTED as i32);
            }
        });
    });
}

/// "3 met, 1 infeasible[, 2 errors]".
fn counts_text(t: &Tally) -> String {
    format!(
        "{} met, {} infeasible{}",
        t.met,
        t.infeasible,
        if t.errors > 0 {
            format!(", {} errors", t.errors)
        } else {
            String::new()
        }
    )
}

/// The progress display on stderr: a bar on a terminal, else a plain line at most every
/// [`sweep::PLAIN_PROGRESS_EVERY`].
struct Display {
    terminal: bool,
    bar: OnceLock<indicatif::ProgressBar>,
    last_line: Mutex<Option<Instant>>,
}

impl Display {
    fn new() -> Display {
        Display {
            terminal: std::io::stderr().is_terminal(),
            bar: OnceLock::new(),
            last_line: Mutex::new(None),
        }
    }

    fn event(&self, e: ProgressEvent<'_>) {
        match e {
            ProgressEvent::Armed => install_signal_handler(),
            ProgressEvent::Started(s) => self.started(s),
            ProgressEvent::SpecDone(t) => self.spec_done(&t),
            ProgressEvent::Finished => {
                if let Some(pb) = self.bar.get() {
                    pb.finish_and_clear();
                }
            }
        }
    }

    fn started(&self, s: &RunStart<'_>) {
        eprintln!(
            "sweep {}: {} specs{}, {} done already, {} to run on {} threads -> {}",
            s.sweep,
            s.specs,
            s.shard
                .map(|sh| format!(" (shard {sh} of {} in all)", s.all_specs))
                .unwrap_or_default(),
            s.resumed,
            s.pending,
            s.threads,
            s.out.display()
        );
        if let Some(p) = s.truncated {
            eprintln!("sweep: cut a torn last line off {}", p.display());
        }
        if self.terminal {
            let pb = indicatif::ProgressBar::new(s.pending as u64);
            pb.set_style(
                indicatif::ProgressStyle::with_template(
                    "{elapsed_precise} [{bar:25}] {pos}/{len} {msg}",
                )
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
                .progress_chars("=> "),
            );
            let _ = self.bar.set(pb);
        }
        *self.last_line.lock().unwrap_or_else(|p| p.into_inner()) = Some(Instant::now());
    }

    fn spec_done(&self, t: &Tally) {
        if let Some(pb) = self.bar.get() {
            pb.inc(1);
            pb.set_message(format!(
                "{:.1} specs/s, about {} left; {}",
                t.rate(),
                dtg_synth::util::fmt::duration(t.eta_s()),
                counts_text(t)
            ));
            return;
        }
        if self.terminal {
            return;
        }
        let mut last = self.last_line.lock().unwrap_or_else(|p| p.into_inner());
        let now = Instant::now();
        if now.duration_since(last.unwrap_or(now)) >= sweep::PLAIN_PROGRESS_EVERY {
            *last = Some(now);
            let d = t.done;
            eprintln!(
                "sweep: {}/{} ({:.0} %), {}, {:.1} specs/s, about {} left",
                d + t.resumed,
                t.specs,
                100.0 * (d + t.resumed) as f64 / t.specs.max(1) as f64,
                counts_text(t),
                t.rate(),
                dtg_synth::util::fmt::duration(t.eta_s())
            );
        }
    }
}

/// `dtg-synth sweep FILE [--out DIR] [--shard i/N] [--jobs N]`: exit status 0 all specs
/// done, 130 interrupted (resumable), 1 input or output error.
fn cli_run(file: &Path, out: Option<&Path>, shard: Option<&str>, jobs: Option<usize>) -> u8 {
    let shard = match shard.map(Shard::parse).transpose() {
        Ok(s) => s,
        Err(m) => {
            eprintln!("error: {m}");
            return 1;
        }
    };
    if jobs == Some(0) {
        eprintln!("error: --jobs must be at least 1");
        return 1;
    }
    let def = match dtg_synth::format::yaml::read_sweep_plan(file) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("error: {e}");
            return 1;
        }
    };
    let out = out
        .map(Path::to_path_buf)
        .unwrap_or_else(|| sweep::default_out(&def.name, shard));
    let outputs = sweep::output_files(&def, &out);
    if let Err(e) = dtg_synth::util::io::refuse_overwriting_inputs(&[file], &outputs) {
        eprintln!("error: {e}");
        return EXIT_INPUT;
    }
    let display = Display::new();
    let progress = |e: ProgressEvent<'_>| display.event(e);
    let opts = RunOptions {
        out: &out,
        shard,
        jobs,
        progress: &progress,
    };
    match sweep::run(&def, &opts) {
        Ok(r) => {
            println!(
                "sweep {}: {} of {} specs done ({} resumed, {} run now: {} met, {} infeasible, \
                 {} errors) in {:.1} s, {:.1} syntheses/s on {} threads",
                dtg_synth::util::quote::terminal(&def.name),
                r.resumed + r.ran,
                r.specs,
                r.resumed,
                r.ran,
                r.met,
                r.infeasible,
                r.errors,
                r.wall_s,
                r.rate(),
                r.threads
            );
            for f in &r.files {
                println!("wrote {}", f.display());
            }
            if r.complete() {
                0
            } else {
                println!("interrupted: run the same command again to resume");
                sweep::EXIT_INTERRUPTED
            }
        }
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    }
}

/// `dtg-synth sweep merge DIR... --out DIR [--partial]`: exit status 0, or 1 on error.
fn cli_merge(dirs: &[PathBuf], out: &Path, partial: bool) -> u8 {
    let mut warn = |w: &str| eprintln!("sweep merge: warning: {w}");
    match sweep::merge(dirs, out, partial, &mut warn) {
        Ok(r) => {
            println!(
                "merged {} directories: {} of {} specs{}",
                dirs.len(),
                r.present,
                r.specs,
                sweep::peak_rss_kb()
                    .map(|k| format!(" (peak memory {:.0} MB)", k as f64 / 1024.0))
                    .unwrap_or_default()
            );
            for f in &r.files {
                println!("wrote {}", f.display());
            }
            0
        }
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    }
}
