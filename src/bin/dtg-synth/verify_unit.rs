//! `dtg-synth verify DESIGN --unit UNIT [--json]`: the design verified on one unit with the
//! real 2×2 model (`verify::unit`): per-channel loop-at-a-time margins, per-axis outputs,
//! σ_max peaks and disk margin of the 2×2 loop, and the design's requirements on each.
//! UNIT is a true-unit file or the unit.yaml written by `calibrate` (see [`load_unit`]).
use crate::{guarded, input_error, EXIT_INPUT, EXIT_NOT_MET, EXIT_OK};
use dtg_synth::calibrate::Identifiable;
use dtg_synth::format::yaml;
use dtg_synth::model::unit::{Unit, UnitLoop};
use dtg_synth::model::Compensator;
use dtg_synth::report::verify_unit_text::{verify_unit_json, verify_unit_text, CompFrom};
use dtg_synth::spec::{DesignFile, InputError, DEFAULT_CROSS_ERROR_AT_HZ};
use dtg_synth::verify::unit::checks::check_unit;
use dtg_synth::verify::unit::verify_unit;
use std::path::Path;
use std::process::ExitCode;

pub(crate) fn run_verify_unit(file: &Path, unit_file: &Path, json: bool) -> ExitCode {
    let design = match yaml::read_design(file) {
        Ok(d) => d,
        Err(e) => return input_error(&e),
    };
    if let Err(e) = design.paper_loop() {
        eprintln!("error: {}: {e}", file.display());
        return ExitCode::from(EXIT_INPUT);
    }
    let (unit, comp, from) = match load_unit(unit_file, &design) {
        Ok(u) => u,
        Err(e) => return input_error(&e),
    };
    let req = design.requirements.clone().unwrap_or_default();
    let files = (file.display().to_string(), unit_file.display().to_string());
    let d2 = design.clone();
    let result = guarded(&files.0.clone(), move || {
        let ul = UnitLoop::new(unit, &d2.controller, comp);
        let mut freqs = vec![DEFAULT_CROSS_ERROR_AT_HZ];
        if req.cross_error_at_hz != DEFAULT_CROSS_ERROR_AT_HZ {
            freqs.push(req.cross_error_at_hz);
        }
        let m = verify_unit(&ul, &freqs);
        let chk = check_unit(&req, &ul, &m);
        let text = if json {
            let v = verify_unit_json(&d2, &ul, &m, &chk, &files);
            let mut s = serde_json::to_string_pretty(&v).expect("JSON without NaN");
            s.push('\n');
            s
        } else {
            verify_unit_text(&d2, &ul, from, &m, &chk, &files)
        };
        (text, chk.all_met())
    });
    match result {
        Ok((text, met)) => {
            out!("{text}");
            ExitCode::from(if met { EXIT_OK } else { EXIT_NOT_MET })
        }
        Err(e) => input_error(&e),
    }
}

/// The unit and the compensator to verify it with. A true-unit file (examples/unit_mg4.yaml):
/// that unit, the design's compensator. A `unit.yaml` written by `calibrate` (it has a
/// `fitted:` table): the fitted model's representative unit (H = 1: every unit with the
/// fitted A/H, K_x/H, K_y/H has the same poles, margins and rates) with the file's
/// unit-specific compensator, or the design's if the file has none.
fn load_unit(
    path: &Path,
    design: &DesignFile,
) -> Result<(Unit, Option<Compensator>, CompFrom), InputError> {
    let file = path.display().to_string();
    let (log_params, compensator) = match yaml::read_unit_file(path)? {
        yaml::UnitFile::True(u) => {
            let u = u.into_unit(design.gyro.implied_amplifier_gain(design.controller.gain()));
            return Ok((u, design.compensator.clone(), CompFrom::Design));
        }
        yaml::UnitFile::Fitted {
            log_params,
            compensator,
        } => (log_params, compensator),
    };
    let mut ul = Identifiable::from_log(&log_params).representative(&design.controller);
    ul.unit.name = format!("fitted model of {file}");
    let (comp, from) = match compensator {
        None => (design.compensator.clone(), CompFrom::Design),
        Some(c) => (c, CompFrom::UnitFile),
    };
    Ok((ul.unit, comp, from))
}
