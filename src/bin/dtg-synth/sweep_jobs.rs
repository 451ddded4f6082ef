//! `dtg-synth sweep slurm|k8s|status`: writing the batch-system job scripts of a sharded
//! sweep (texts from `dtg_synth::sweep::jobs`), and the status of a jobs directory.

use crate::args::JobsArgs;
use crate::{EXIT_INPUT, EXIT_NOT_MET, EXIT_OK};
use dtg_synth::sweep;
use dtg_synth::sweep::jobs::{self, JobSpec, K8sOptions, SlurmOptions};
use dtg_synth::util::io::{create_dir_all, refuse_overwriting_inputs, write_atomic};
use dtg_synth::util::quote::{shell_word, terminal};
use std::path::{Path, PathBuf};

/// An error of a jobs command: the library's typed errors, or a message naming a path.
type JobsResult<T> = Result<T, Box<dyn std::error::Error>>;

/// What every jobs directory needs: the sweep read (name, size), its absolute path, and the
/// jobs directory created, absolute.
struct Prepared {
    name: String,
    specs: usize,
    file: PathBuf,
    out: PathBuf,
    plan: dtg_synth::sweep::SweepPlan,
}

/// `shards.json` of `n` shards of the sweep (what each holds, for `sweep status`).
fn shards_file(p: &Prepared, n: usize) -> JobsResult<(String, sweep::ShardLayout)> {
    let layout = sweep::shard_layout(&p.plan, n)?;
    Ok((jobs::shards_json(&p.name, p.specs, &layout), layout))
}

fn prepare(a: &JobsArgs) -> JobsResult<Prepared> {
    let def = dtg_synth::format::yaml::read_sweep_plan(&a.file)?;
    let file = std::fs::canonicalize(&a.file).map_err(|e| format!("{}: {e}", a.file.display()))?;
    let out = std::path::absolute(&a.out).map_err(|e| format!("{}: {e}", a.out.display()))?;
    Ok(Prepared {
        name: def.name.clone(),
        specs: def.specs,
        file,
        out,
        plan: def,
    })
}

/// Create the jobs directory (and its logs folder) and write the files atomically, none
/// of them over the sweep file `input`; `executable`: the names to mark executable.
fn write_files(
    out: &Path,
    input: &Path,
    files: &[(&str, &str)],
    executable: &[&str],
) -> JobsResult<()> {
    let paths: Vec<PathBuf> = files.iter().map(|(name, _)| out.join(name)).collect();
    refuse_overwriting_inputs(&[input], &paths)?;
    let logs = out.join(jobs::LOGS);
    create_dir_all(&logs).map_err(|e| format!("{}: cannot create: {e}", logs.display()))?;
    for (name, text) in files {
        let p = out.join(name);
        write_atomic(&p, text.as_bytes())
            .map_err(|e| format!("{}: cannot write: {e}", p.display()))?;
        if executable.contains(name) {
            use std::os::unix::fs::PermissionsExt;
            std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o755))
                .map_err(|e| format!("{}: cannot make executable: {e}", p.display()))?;
        }
        println!("wrote {}", p.display());
    }
    Ok(())
}

fn done(r: JobsResult<()>) -> u8 {
    match r {
        Ok(()) => EXIT_OK,
        Err(m) => {
            eprintln!("error: {m}");
            EXIT_INPUT
        }
    }
}

/// `dtg-synth sweep slurm SWEEP --shards N --out DIR ...`.
pub(crate) fn cli_slurm(a: &JobsArgs) -> u8 {
    done((|| {
        let p = prepare(a)?;
        let bin = match &a.bin {
            // A bare name is looked up on PATH by the job's shell (documented).
            Some(b) if b.components().count() == 1 => b.clone(),
            Some(b) => std::path::absolute(b).map_err(|e| format!("{}: {e}", b.display()))?,
            None => std::env::current_exe()
                .and_then(std::fs::canonicalize)
                .map_err(|e| format!("cannot find the path of this dtg-synth: {e}"))?,
        };
        let spec = JobSpec {
            sweep_name: &p.name,
            specs: p.specs,
            sweep_file: &p.file,
            bin: &bin,
            out: &p.out,
            shards: a.shards,
            cpus_per_task: a.cpus_per_task,
        };
        let o = SlurmOptions {
            time: a.time.as_deref(),
            partition: a.partition.as_deref(),
            mem: a.mem.as_deref(),
        };
        let s = jobs::slurm_scripts(&spec, &o)?;
        let (shards, layout) = shards_file(&p, a.shards)?;
        write_files(
            &p.out,
            &p.file,
            &[
                (jobs::SWEEP_SBATCH, &s.sweep_sbatch),
                (jobs::MERGE_SBATCH, &s.merge_sbatch),
                (jobs::SUBMIT_SH, &s.submit_sh),
                (jobs::SHARDS_JSON, &shards),
            ],
            &[jobs::SUBMIT_SH],
        )?;
        // The command to paste: the path as one shell word; one holding a control
        // character (which no terminal line can show as is) shown escaped instead.
        let submit = p.out.join(jobs::SUBMIT_SH).to_string_lossy().into_owned();
        let submit = if submit.chars().any(char::is_control) {
            terminal(&submit)
        } else {
            shell_word(&submit)
        };
        println!(
            "sweep {}: {} specs in {} shards ({}; {} loop searches); submit with {submit}",
            terminal(&p.name),
            p.specs,
            a.shards,
            layout_text(&layout),
            layout.searches,
        );
        Ok(())
    })())
}

/// `dtg-synth sweep k8s SWEEP --shards N --out DIR --image IMAGE --claim PVC ...`.
pub(crate) fn cli_k8s(a: &JobsArgs, image: &str, claim: &str) -> u8 {
    done((|| {
        let p = prepare(a)?;
        if a.time.is_some() || a.partition.is_some() {
            return Err("--time and --partition are Slurm options (not for sweep k8s)".into());
        }
        let bin = a.bin.clone().unwrap_or_else(|| PathBuf::from("dtg-synth"));
        let copy = p.out.join(jobs::K8S_SWEEP_COPY);
        let spec = JobSpec {
            sweep_name: &p.name,
            specs: p.specs,
            sweep_file: &copy,
            bin: &bin,
            out: &p.out,
            shards: a.shards,
            cpus_per_task: a.cpus_per_task,
        };
        let o = K8sOptions {
            image,
            claim,
            memory: a.mem.as_deref(),
        };
        let m = jobs::k8s_manifests(&spec, &o)?;
        let (shards, _) = shards_file(&p, a.shards)?;
        let text = std::fs::read_to_string(&p.file)
            .map_err(|e| format!("{}: cannot read: {e}", p.file.display()))?;
        write_files(
            &p.out,
            &p.file,
            &[
                (jobs::K8S_SWEEP_COPY, &text),
                (jobs::K8S_SWEEP, &m.sweep_job),
                (jobs::K8S_MERGE, &m.merge_job),
                (jobs::SHARDS_JSON, &shards),
            ],
            &[],
        )?;
        Ok(())
    })())
}

/// `dtg-synth sweep status DIR...`: exit 0 every shard done, 2 some not, 1 error.
pub(crate) fn cli_status(dirs: &[PathBuf]) -> u8 {
    let mut code = EXIT_OK;
    for d in dirs {
        let st = match sweep::status(d) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("error: {e}");
                code = EXIT_INPUT;
                continue;
            }
        };
        print!("{}", sweep::status_text(&d.display().to_string(), &st));
        if !st.resubmit().is_empty() && code == EXIT_OK {
            code = EXIT_NOT_MET;
        }
    }
    code
}

/// The spread of the shards' estimated costs: `slowest shard 1.02 x the mean`.
fn layout_text(l: &sweep::ShardLayout) -> String {
    let n = l.cost.len().max(1) as f64;
    let max = l.cost.iter().cloned().fold(0.0, f64::max);
    let mean = l.whole_cost / n;
    format!(
        "estimated cost of the slowest shard {:.2} x (whole run)/{}",
        if mean > 0.0 { max / mean } else { 1.0 },
        l.cost.len()
    )
}
