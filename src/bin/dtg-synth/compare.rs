//! `dtg-synth compare A B [--out DIR] [--json]`: two designs side by side.
use crate::{guarded, input_error, EXIT_INPUT, EXIT_OK};
use dtg_synth::{format::yaml, report};
use std::path::Path;
use std::process::ExitCode;

pub(crate) fn run_compare(a: &Path, b: &Path, out: Option<&Path>, json: bool) -> ExitCode {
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
    if json && out.is_none() {
        // Only the verification of both: no figures to draw.
        let (da, db, n) = (da.clone(), db.clone(), names.clone());
        return match guarded(&label, move || {
            report::compare_json(&da, &db, [n[0].as_str(), n[1].as_str()])
        }) {
            Ok(v) => {
                print_json(&v);
                ExitCode::from(EXIT_OK)
            }
            Err(e) => input_error(&e),
        };
    }
    let json_v = json.then(|| report::compare_json(&da, &db, [&names[0], &names[1]]));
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
    if let Some(dir) = out {
        let paths: Vec<std::path::PathBuf> = c.files.iter().map(|(n, _)| dir.join(n)).collect();
        if let Err(e) = dtg_synth::output::refuse_overwriting_inputs(&[a, b], &paths) {
            eprintln!("error: {e}");
            return ExitCode::from(EXIT_INPUT);
        }
    }
    match &json_v {
        Some(v) => print_json(v),
        None => out!("{}", c.text()),
    }
    if let Some(dir) = out {
        if let Err(e) = dtg_synth::util::io::create_dir_all(dir) {
            eprintln!("error: {}: cannot write output: {e}", dir.display());
            return ExitCode::from(EXIT_INPUT);
        }
        let files: Vec<(std::path::PathBuf, &[u8])> = c
            .files
            .iter()
            .map(|(name, text)| (dir.join(name), text.as_bytes()))
            .collect();
        if let Err(e) = dtg_synth::util::io::write_all_atomic(&files) {
            eprintln!("error: {}: cannot write output: {e}", e.path.display());
            return ExitCode::from(EXIT_INPUT);
        }
        for (p, _) in &files {
            // With --json, stdout is the JSON alone.
            if json {
                eprintln!("wrote {}", p.display());
            } else {
                outln!("wrote {}", p.display());
            }
        }
    }
    ExitCode::from(EXIT_OK)
}

fn print_json(v: &serde_json::Value) {
    outln!(
        "{}",
        serde_json::to_string_pretty(v).expect("JSON of finite numbers")
    );
}
