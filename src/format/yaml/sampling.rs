//! `sampling: {rate_hz, delay_samples, discretization, prewarp_hz}` of a spec or design
//! file, field by field (the rules are `crate::spec::sampling`'s).

use super::ctx::{as_number, checked_number, describe, fmt_num, Ctx, Rule, R};
use crate::model::controller::ControllerZ;
use crate::spec::sampling::{self, Sampling, KEYS, RATE};
use crate::spec::InputError;
use serde_yaml::Value;

/// The `sampling:` mapping at `path` (null or absent: None, analog).
pub(super) fn sampling(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<Sampling> {
    let t = ctx.table(v, path, KEYS, &[])?;
    let rate_hz = ctx.number(
        ctx.require(&t, "rate_hz")?,
        &t.path_of("rate_hz"),
        Rule::In(RATE),
    )?;
    let delay_path = t.path_of("delay_samples");
    let delay_samples = match t.get("delay_samples") {
        None => 0,
        Some(d) => {
            let x = as_number(d).map_err(|e| ctx.at(&delay_path, e.to_string()))?;
            sampling::check_delay(x).map_err(|e| ctx.at(&delay_path, e.to_string()))?
        }
    };
    let prewarp_hz = match t.get("prewarp_hz") {
        None => None,
        Some(p) => Some(ctx.number(p, &t.path_of("prewarp_hz"), Rule::Positive)?),
    };
    let dpath = t.path_of("discretization");
    let name = match t.get("discretization") {
        None => "tustin".to_string(),
        Some(Value::String(s)) => s.clone(),
        Some(other) => {
            return Err(ctx.at(
                &dpath,
                format!(
                    "expected one of {}, found {}",
                    sampling::Discretization::NAMES.join(", "),
                    describe(other)
                ),
            ))
        }
    };
    let discretization = sampling::discretization(&name, prewarp_hz).map_err(|e| {
        let at = match e {
            sampling::SamplingError::PrewarpUnused { .. } => t.path_of("prewarp_hz"),
            _ => dpath.clone(),
        };
        ctx.at(&at, e.to_string())
    })?;
    Ok(Sampling {
        rate_hz,
        delay_samples,
        discretization,
    })
}

/// Read a spec to be synthesized on sampled loops at rates of the caller's choosing
/// (`dtg-synth min-rate`), discretized by `flag` (else the spec's, else tustin): refused,
/// naming the field and its line, when it carries what the sampled synthesis does not do
/// there ([`crate::verify::sampled::not_synthesized`], a tolerance box, `min_gain` or a
/// `fixed` loop with `direct`).
pub fn read_spec_to_sample(
    path: &std::path::Path,
    flag: Option<sampling::Discretization>,
) -> Result<crate::spec::Spec, InputError> {
    use crate::spec::{Objective, SearchedController};
    let text = super::read_text(path)?;
    let file = path.display().to_string();
    let spec = super::parse_spec(&file, &text)?;
    let d = flag
        .or(spec.sampling.map(|s| s.discretization))
        .unwrap_or(sampling::Discretization::Tustin);
    let direct = d == sampling::Discretization::Direct;
    let not = crate::verify::sampled::not_synthesized(spec.compensator.is_some(), d);
    let refused = match not {
        Some(n) if flag.is_some() => Some(("compensator", n.to_string())),
        Some(n) => Some((n.field(), n.to_string())),
        None if spec.tolerances.is_some() => Some((
            "tolerances",
            "a tolerance box is not yet searched on a sampled loop (remove `tolerances:`)"
                .to_string(),
        )),
        None if direct && matches!(spec.objective, Objective::MinGain) => Some((
            "objective",
            "`min_gain` minimizes the loop gain K, and C(z) searched with discretization \
             direct has none (use a map, or another objective)"
                .to_string(),
        )),
        None if direct && matches!(spec.controller, SearchedController::Fixed(_)) => Some((
            "controller",
            "`direct` searches the discrete coefficients of a structure, and a `fixed` loop \
             has none to search (use pi_double_lag or pi_lead_lag, or a map: tustin, \
             tustin_prewarp, zoh, matched)"
                .to_string(),
        )),
        None => None,
    };
    match refused {
        None => Ok(spec),
        Some((field, why)) => {
            let ctx = Ctx::new(&file, super::limits::strip_bom(&text));
            let p: Vec<String> = field.split('.').map(str::to_string).collect();
            Err(ctx.at(&p, why))
        }
    }
}

/// Keys of `controller_z:`.
const CONTROLLER_Z_KEYS: &[&str] = &["num", "den", "rate_hz", "delay_samples"];
/// The most coefficients of a written C(z) (a structure's is of degree 3).
const MAX_CONTROLLER_Z_COEFFICIENTS: usize = 65;

/// `controller_z: {num, den, rate_hz, delay_samples}` at `path` of a design file judged
/// with it at `s` (`direct`): C(z) as written, its rate and delay the sampling's.
pub(super) fn controller_z(
    ctx: &Ctx,
    v: &Value,
    path: Vec<String>,
    s: &Sampling,
) -> R<ControllerZ> {
    let t = ctx.table(v, path, CONTROLLER_Z_KEYS, &[])?;
    let list = |key: &str| -> R<Vec<f64>> {
        let p = t.path_of(key);
        let seq = match ctx.require(&t, key)? {
            Value::Sequence(q) if !q.is_empty() && q.len() <= MAX_CONTROLLER_Z_COEFFICIENTS => q,
            other => {
                return Err(ctx.at(
                    &p,
                    format!(
                        "expected a list of 1 to {MAX_CONTROLLER_Z_COEFFICIENTS} coefficients \
                         in descending powers of z, found {}",
                        describe(other)
                    ),
                ))
            }
        };
        seq.iter()
            .enumerate()
            .map(|(i, x)| {
                checked_number(x, Rule::Finite)
                    .map_err(|m| ctx.at(&p, format!("element {}: {m}", i + 1)))
            })
            .collect()
    };
    let (num, den) = (list("num")?, list("den")?);
    let rate_path = t.path_of("rate_hz");
    let rate_hz = ctx.number(ctx.require(&t, "rate_hz")?, &rate_path, Rule::In(RATE))?;
    if rate_hz != s.rate_hz {
        return Err(ctx.at(
            &rate_path,
            format!(
                "C(z) is written at {} Hz and the loop is sampled at {} Hz (sampling.rate_hz): \
                 `direct` judges C(z) at its own rate",
                fmt_num(rate_hz),
                fmt_num(s.rate_hz)
            ),
        ));
    }
    let delay_path = t.path_of("delay_samples");
    let delay = as_number(ctx.require(&t, "delay_samples")?)
        .map_err(|e| ctx.at(&delay_path, e.to_string()))?;
    if delay != s.delay_samples as f64 {
        return Err(ctx.at(
            &delay_path,
            format!(
                "must be sampling.delay_samples, {}, found {}",
                s.delay_samples,
                fmt_num(delay)
            ),
        ));
    }
    ControllerZ::from_coefficients(&num, &den, s.sample_period_s())
        .map_err(|e| ctx.at(&t.path_of("num"), e.to_string()))
}
