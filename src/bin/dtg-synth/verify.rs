//! `dtg-synth verify FILE [--json] [--rate-hz R ...]`: verify a design file against its
//! requirements, as an analog loop or, with `sampling:` or `--rate-hz`, as a sampled one.
use crate::args::SamplingArgs;
use crate::{guarded, input_error, EXIT_NOT_MET, EXIT_OK};
use dtg_synth::spec::sampling::{self, Sampling};
use dtg_synth::spec::{
    DesignFile, InputError, Requirement, Requirements, DEFAULT_CROSS_ERROR_AT_HZ,
};
use dtg_synth::{format::yaml, report, verify, verify::checks};
use std::path::Path;
use std::process::ExitCode;

fn requirements_of(design: &DesignFile) -> Requirements {
    design.requirements.clone().unwrap_or_default()
}

/// The sampling the command line asks for (None: none asked), checked as the design's
/// `sampling:` would be; errors name the option.
fn sampling_of_args(
    file: &str,
    a: &SamplingArgs,
    req: &Requirements,
    electronics: Option<&dtg_synth::spec::electronics::Electronics>,
) -> Result<Option<Sampling>, InputError> {
    let Some(rate_hz) = a.rate_hz else {
        return Ok(None);
    };
    let err = |field: &str, message: String| InputError {
        file: file.to_string(),
        field: Some(field.to_string()),
        line: None,
        message,
    };
    let delay_samples = match a.delay_samples {
        None => 0,
        Some(d) => sampling::check_delay(d).map_err(|e| err("--delay-samples", e.to_string()))?,
    };
    let name = a.discretization.as_deref().unwrap_or("tustin");
    let discretization = sampling::discretization(name, a.prewarp_hz).map_err(|e| {
        let flag = match e {
            sampling::SamplingError::PrewarpUnused { .. } => "--prewarp-hz",
            _ => "--discretization",
        };
        err(flag, e.to_string())
    })?;
    let s = Sampling {
        rate_hz,
        delay_samples,
        discretization,
    };
    let freqs = dtg_synth::spec::cross_report_freqs(req);
    s.check(req.limit(Requirement::BandwidthHz), &freqs)
        .map_err(|(key, e)| err(&format!("--{}", key.replace('_', "-")), e.to_string()))?;
    dtg_synth::spec::check_band_below_nyquist(req, &s).map_err(|e| {
        err(
            "--rate-hz (with requirements.cross_error_band_hz)",
            e.to_string(),
        )
    })?;
    if let Some(e) = electronics {
        // The file's noise band, at the rate asked for.
        e.check(req, Some(&s))
            .map_err(|(field, e)| err(&format!("--rate-hz (with {field})"), e.to_string()))?;
    }
    Ok(Some(s))
}

pub(crate) fn run_verify(file: &Path, json: bool, sampling_args: &SamplingArgs) -> ExitCode {
    let name = file.display().to_string();
    // A spec given to `verify` is said to be one (`yaml::parse_design`).
    let read = yaml::read_text(file).and_then(|t| Ok((yaml::parse_design(&name, &t)?, t)));
    let (design, _text) = match read {
        Ok(d) => d,
        Err(e) => return input_error(&e),
    };
    let req = requirements_of(&design);
    let sampling = match sampling_of_args(&name, sampling_args, &req, design.electronics.as_ref()) {
        Ok(Some(s)) => Some(s),
        Ok(None) => design.sampling,
        Err(e) => return input_error(&e),
    };
    if let Some(s) = sampling {
        return run_verify_sampled(&name, design, s, json);
    }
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
    print_result(result)
}

fn print_result(result: Result<(String, bool), InputError>) -> ExitCode {
    match result {
        Ok((text, met)) => {
            out!("{text}");
            ExitCode::from(if met { EXIT_OK } else { EXIT_NOT_MET })
        }
        Err(e) => input_error(&e),
    }
}

/// The sampled loop's verification, with the design's compensator in z if it has one.
fn run_verify_sampled(name: &str, design: DesignFile, s: Sampling, json: bool) -> ExitCode {
    let req = requirements_of(&design);
    let result = guarded(name, move || {
        let rs = dtg_synth::model::RateSensor::new(design.gyro.clone(), design.controller.clone());
        let freqs = dtg_synth::spec::cross_report_freqs(&req);
        let comp = design.compensator.as_ref();
        let sm = verify::sampled::verify_sampled_with(&rs, s, comp, &freqs);
        sm.map(|sm| {
            let chk = checks::check(&req, &rs, comp, &sm.metrics);
            let text = if json {
                let v = report::sampled::sampled_verify_json(&design, &sm, &chk);
                let mut t = serde_json::to_string_pretty(&v).expect("JSON without NaN");
                t.push('\n');
                t
            } else {
                report::sampled::sampled_verify_text(&design, &sm, &chk)
            };
            (text, checks::all_met(&chk))
        })
    });
    match result {
        Ok(Ok(r)) => print_result(Ok(r)),
        Ok(Err(e)) => input_error(&verify::sampled::unbuildable(name, &e)),
        Err(e) => input_error(&e),
    }
}
