//! `dtg-synth SPEC [--out DIR] [--json] [--force]`: synthesize a loop for a spec, verify it, write its
//! outputs, print the summary (text, or JSON: `dtg_synth::output::summary_json`).
//! A run that lasts (an overshoot requirement on an extreme gyro, a robust box) shows a
//! spinner on stderr when stderr is a terminal: elapsed time and the optimizer's
//! evaluations so far, counted at its cancellation points (`dtg_synth::util::cancel`).
use crate::{EXIT_INPUT, EXIT_NOT_MET};
use std::io::IsTerminal;
use std::path::Path;
use std::process::ExitCode;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

/// Cancellation points passed so far (one per optimizer evaluation, one per box plant).
static POINTS: AtomicU64 = AtomicU64::new(0);

/// The check run at every cancellation point: count it, never cancel.
fn count_point() -> bool {
    POINTS.fetch_add(1, Ordering::Relaxed);
    false
}

/// A spinner on stderr (only when it is a terminal), updated from `POINTS`; None otherwise.
fn spinner(spec_path: &Path) -> Option<(indicatif::ProgressBar, std::thread::JoinHandle<()>)> {
    if !std::io::stderr().is_terminal() {
        return None;
    }
    let pb = indicatif::ProgressBar::new_spinner();
    pb.set_style(
        indicatif::ProgressStyle::with_template("{spinner} {prefix} {msg} [{elapsed}]")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
    );
    pb.set_prefix(format!("synthesizing {}:", spec_path.display()));
    let bar = pb.clone();
    let updater = std::thread::spawn(move || {
        // Quick runs (the usual case, tens of ms) show nothing.
        std::thread::sleep(Duration::from_millis(300));
        while !bar.is_finished() {
            bar.set_message(format!("{} evaluations", POINTS.load(Ordering::Relaxed)));
            bar.tick();
            std::thread::sleep(Duration::from_millis(100));
        }
    });
    Some((pb, updater))
}

pub(crate) fn run_synthesis(
    spec_path: &Path,
    out: Option<&Path>,
    json: bool,
    force: bool,
) -> ExitCode {
    use dtg_synth::output::{Overwrite, SummaryFormat};
    let overwrite = if force {
        Overwrite::Forced
    } else {
        Overwrite::Guarded
    };
    let format = if json {
        SummaryFormat::Json
    } else {
        SummaryFormat::Text
    };
    let t0 = std::time::Instant::now();
    let progress = spinner(spec_path);
    let result = dtg_synth::util::cancel::run_cancellable(count_point, || {
        dtg_synth::output::run_spec_with(spec_path, out, format, overwrite)
    })
    .expect("count_point never cancels");
    if let Some((pb, updater)) = progress {
        pb.finish_and_clear();
        let _ = updater.join();
    }
    match result {
        Ok((r, summary)) => {
            out!("{summary}");
            if !json {
                outln!(
                    "synthesis and verification took {:.1} ms",
                    t0.elapsed().as_secs_f64() * 1e3
                );
            }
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
