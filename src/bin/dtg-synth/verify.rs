//! `dtg-synth verify FILE [--json]`: verify a design file against its requirements.
use crate::{guarded, input_error, EXIT_NOT_MET, EXIT_OK};
use dtg_synth::spec::{DesignFile, Requirements, DEFAULT_CROSS_ERROR_AT_HZ};
use dtg_synth::{format::yaml, report, verify, verify::checks};
use std::path::Path;
use std::process::ExitCode;

fn requirements_of(design: &DesignFile) -> Requirements {
    design.requirements.clone().unwrap_or_default()
}

pub(crate) fn run_verify(file: &Path, json: bool) -> ExitCode {
    let design = match yaml::read_design(file) {
        Ok(d) => d,
        // A spec given to `verify` is said to be one (`yaml::parse_design`).
        Err(e) => return input_error(&e),
    };
    let req = requirements_of(&design);
    let name = file.display().to_string();
    let d2 = design.clone();
    let result = guarded(&name, move || {
        let rs = dtg_synth::model::RateSensor::new(d2.gyro.clone(), d2.controller.clone());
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
