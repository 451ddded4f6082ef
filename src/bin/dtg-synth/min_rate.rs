//! `dtg-synth min-rate SPEC [--delay-samples D] [--discretization M] [--top-hz F]
//! [--resolution-pct P] [--json]`: the lowest sample rate at which the synthesis meets the
//! spec (`dtg_synth::synthesis::min_rate`), reported by `dtg_synth::report::min_rate`.
use crate::{guarded, input_error, EXIT_NOT_MET, EXIT_OK};
use dtg_synth::report::min_rate::{min_rate_json, min_rate_text, MinRateReport};
use dtg_synth::spec::sampling::{self, Discretization, RATE};
use dtg_synth::spec::InputError;
use dtg_synth::synthesis::min_rate::{self as mr, RateSearch};
use dtg_synth::{format::yaml, synthesis};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args, Debug)]
pub(crate) struct MinRateArgs {
    /// Synthesis spec (YAML), e.g. specs/mg4.yaml; its `sampling:` (if any) gives the
    /// default delay and discretization, its rate is not read.
    pub(crate) spec: PathBuf,
    /// Computation delay, whole samples (default: the spec's, else 1).
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub(crate) delay_samples: Option<f64>,
    /// How the controller is mapped to z: tustin, tustin_prewarp, zoh, matched, or direct
    /// (C(z) searched at each rate) (default: the spec's, else tustin).
    #[arg(long, value_name = "METHOD")]
    pub(crate) discretization: Option<String>,
    /// Prewarp frequency of tustin_prewarp, Hz.
    #[arg(long, value_name = "HZ", requires = "discretization")]
    pub(crate) prewarp_hz: Option<f64>,
    /// Highest rate scanned, Hz: above it the answer is "not met at any rate up to it".
    #[arg(long, allow_negative_numbers = true, value_name = "HZ", default_value_t = mr::DEFAULT_TOP_HZ)]
    pub(crate) top_hz: f64,
    /// Resolution of the bisection, percent of the rate (0.01 to 20).
    #[arg(long, allow_negative_numbers = true, value_name = "PCT", default_value_t = 100.0 * mr::DEFAULT_RESOLUTION)]
    pub(crate) resolution_pct: f64,
    /// Print the result as JSON instead of text.
    #[arg(long)]
    pub(crate) json: bool,
}

/// The error of option `flag` of the run on `file`.
fn option_error(file: &str, flag: &str, message: String) -> InputError {
    InputError {
        file: file.to_string(),
        field: Some(flag.to_string()),
        line: None,
        message,
    }
}

/// The discretization of `--discretization` (and `--prewarp-hz`), if given.
fn flag_discretization(file: &str, a: &MinRateArgs) -> Result<Option<Discretization>, InputError> {
    let Some(name) = &a.discretization else {
        return Ok(None);
    };
    sampling::discretization(name, a.prewarp_hz)
        .map(Some)
        .map_err(|e| {
            let flag = match e {
                sampling::SamplingError::PrewarpUnused { .. } => "--prewarp-hz",
                _ => "--discretization",
            };
            option_error(file, flag, e.to_string())
        })
}

/// The delay and discretization asked for (else the spec's, else 1 sample and tustin), and
/// the search; errors name the option.
fn resolve(
    file: &str,
    a: &MinRateArgs,
    spec: &dtg_synth::spec::Spec,
    flag: Option<Discretization>,
) -> Result<(usize, Discretization, RateSearch), InputError> {
    let err = |field: &str, message: String| option_error(file, field, message);
    let delay_samples = match (a.delay_samples, spec.sampling) {
        (Some(d), _) => {
            sampling::check_delay(d).map_err(|e| err("--delay-samples", e.to_string()))?
        }
        (None, Some(s)) => s.delay_samples,
        (None, None) => 1,
    };
    let discretization = match (flag, spec.sampling) {
        (Some(d), _) => d,
        (None, Some(s)) => s.discretization,
        (None, None) => Discretization::Tustin,
    };
    if let Some(p) = discretization.prewarp_hz() {
        if !(p.is_finite() && p > 0.0) {
            return Err(err("--prewarp-hz", format!("must be > 0 Hz, found {p}")));
        }
    }
    let r = a.resolution_pct;
    if !(r.is_finite() && (0.01..=20.0).contains(&r)) {
        return Err(err(
            "--resolution-pct",
            format!("must be in [0.01, 20] %, found {r}"),
        ));
    }
    RATE.check(a.top_hz)
        .map_err(|e| err("--top-hz", e.to_string()))?;
    let search = RateSearch {
        from_hz: mr::first_rate_hz(spec, discretization, r / 100.0),
        top_hz: a.top_hz,
        scan_per_decade: mr::DEFAULT_SCAN_PER_DECADE,
        resolution: r / 100.0,
        per_round: mr::DEFAULT_PER_ROUND,
    };
    if search.top_hz <= search.from_hz {
        let e = mr::RateSearchError::TopTooLow {
            from_hz: search.from_hz,
            top_hz: search.top_hz,
        };
        return Err(err("--top-hz", e.to_string()));
    }
    Ok((delay_samples, discretization, search))
}

pub(crate) fn run_min_rate(a: &MinRateArgs) -> ExitCode {
    let name = a.spec.display().to_string();
    let flag = match flag_discretization(&name, a) {
        Ok(f) => f,
        Err(e) => return input_error(&e),
    };
    let spec = match yaml::read_spec_to_sample(&a.spec, flag) {
        Ok(s) => s,
        Err(e) => return input_error(&e),
    };
    let (delay, disc, search) = match resolve(&name, a, &spec, flag) {
        Ok(x) => x,
        Err(e) => return input_error(&e),
    };
    let json = a.json;
    let result = guarded(&name, move || {
        let settings = synthesis::Settings::default();
        mr::min_rate_of_spec(&spec, delay, disc, &search, &settings).map(|res| {
            let rep = MinRateReport {
                spec: &spec,
                delay_samples: delay,
                discretization: disc,
                result: &res,
            };
            let text = if json {
                let mut t =
                    serde_json::to_string_pretty(&min_rate_json(&rep)).expect("JSON without NaN");
                t.push('\n');
                t
            } else {
                min_rate_text(&rep)
            };
            (text, rep.met())
        })
    });
    match result {
        Ok(Ok((text, met))) => {
            out!("{text}");
            ExitCode::from(if met { EXIT_OK } else { EXIT_NOT_MET })
        }
        Ok(Err(e)) => input_error(&InputError {
            file: name,
            field: None,
            line: None,
            message: e.to_string(),
        }),
        Err(e) => input_error(&e),
    }
}
