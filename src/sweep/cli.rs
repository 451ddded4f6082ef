//! Command line glue (called by main.rs).

use super::merge::merge;
use super::plan::{default_out, Shard};
use super::run::{run, Progress, RunOptions};
use super::EXIT_INTERRUPTED;
use std::path::{Path, PathBuf};

/// `dtg-synth sweep FILE [--out DIR] [--shard i/N] [--jobs N]`: exit status 0 all specs
/// done, 130 interrupted (resumable), 1 input or output error.
pub fn cli_run(file: &Path, out: Option<&Path>, shard: Option<&str>, jobs: Option<usize>) -> u8 {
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
    let def = match crate::format::yaml::read_sweep(file) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("error: {e}");
            return 1;
        }
    };
    let out = out
        .map(Path::to_path_buf)
        .unwrap_or_else(|| default_out(&def, shard));
    let opts = RunOptions {
        out,
        shard,
        jobs,
        progress: Progress::Auto,
    };
    match run(&def, &opts) {
        Ok(r) => {
            println!(
                "sweep {}: {} of {} specs done ({} resumed, {} run now: {} met, {} infeasible, \
                 {} errors) in {:.1} s, {:.1} syntheses/s on {} threads",
                def.name,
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
                EXIT_INTERRUPTED
            }
        }
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    }
}

/// `dtg-synth sweep merge DIR... --out DIR [--partial]`: exit status 0, or 1 on error.
pub fn cli_merge(dirs: &[PathBuf], out: &Path, partial: bool) -> u8 {
    match merge(dirs, out, partial) {
        Ok(r) => {
            println!(
                "merged {} directories: {} of {} specs",
                dirs.len(),
                r.present,
                r.specs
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
