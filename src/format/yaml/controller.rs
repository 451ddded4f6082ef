//! A design file's loop: `controller: {structure, params, num, den}` and/or the paper's
//! `loop: {K, T1, T2}`; a spec's `controller: {structure}`.

use super::compensator::{check_coefficient_range, coefficients, strip_leading_zeros};
use super::ctx::{describe, ranges, Ctx, Rule, Table, R};
use super::spec::loop_params;
use crate::model::controller::{FixedLoop, PiLeadLag};
use crate::model::{Controller, LoopParams, Structure};
use crate::spec::{InputError, SearchedController};
use serde_yaml::Value;

const CONTROLLER_KEYS: &[&str] = &["structure", "params", "num", "den"];
const SPEC_CONTROLLER_KEYS: &[&str] = &["structure", "num", "den"];
/// Written by the tool beside the controller; accepted and ignored on input.
const CONTROLLER_OUTPUT_KEYS: &[&str] = &["implied_amplifier_gain_a_per_v"];

/// `structure:` of a controller table: one of the closed set [`Structure::ALL`] (default
/// `pi_double_lag`); `discrete` is C(z) itself, which only `controller_z:` of a `direct`
/// design gives.
fn structure(ctx: &Ctx, t: &Table) -> R<Structure> {
    let Some(v) = t.get("structure") else {
        return Ok(Structure::PiDoubleLag);
    };
    let names = Structure::ALL.map(|s| s.name()).join(", ");
    match v {
        Value::String(s) if s == Structure::Discrete.name() => Err(ctx.at(
            &t.path_of("structure"),
            format!(
                "`{s}` is C(z) itself: a design file gives it as `controller_z:` with \
                 `sampling: {{discretization: direct}}` (a spec names one of {names})"
            ),
        )),
        Value::String(s) => Structure::from_name(s).ok_or_else(|| {
            ctx.at(
                &t.path_of("structure"),
                format!("unknown controller structure `{s}` (expected one of {names})"),
            )
        }),
        other => Err(ctx.at(
            &t.path_of("structure"),
            format!("expected one of {names}, found {}", describe(other)),
        )),
    }
}

/// The `controller:` of a spec: the structure to synthesize, and a fixed loop's num/den
/// (only a fixed loop gives them).
pub(super) fn spec_controller(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<SearchedController> {
    let t = ctx.table(v, path, SPEC_CONTROLLER_KEYS, &[])?;
    let s = structure(ctx, &t)?;
    if s != Structure::Fixed {
        if let Some(key) = ["num", "den"].into_iter().find(|k| t.get(k).is_some()) {
            return Err(ctx.at(
                &t.path_of(key),
                format!(
                    "a `{}` spec searches its parameters: `{key}` belongs to `structure: fixed`",
                    s.name()
                ),
            ));
        }
    }
    Ok(match s {
        Structure::PiDoubleLag => SearchedController::PiDoubleLag,
        Structure::PiLeadLag => SearchedController::PiLeadLag,
        Structure::Fixed => match fixed(ctx, &t, 1.0)? {
            Controller::Fixed(f) => SearchedController::Fixed(f),
            _ => unreachable!("`fixed` builds a fixed loop"),
        },
        Structure::Discrete => unreachable!("`structure` refuses `discrete`"),
    })
}

/// The design's controller from `controller:` and `loop:` (at least one; where both are
/// given they must be one loop).
pub(super) fn design_controller(ctx: &Ctx, top: &Table) -> R<Controller> {
    let lp = match top.get("loop") {
        Some(v) => Some(loop_params(ctx, v, top.path_of("loop"))?),
        None => None,
    };
    let Some(v) = top.get("controller") else {
        return match lp {
            Some(lp) => Ok(Controller::PiDoubleLag(lp)),
            None => {
                let mut e = missing(ctx, top, "loop");
                e.message += " (the paper's K, T1, T2), or `controller`";
                Err(e)
            }
        };
    };
    let path = top.path_of("controller");
    let c = controller(ctx, v, path.clone())?;
    if let Some(lp) = lp {
        if !same_loop(&c, &lp) {
            return Err(ctx.at(
                &top.path_of("loop"),
                format!(
                    "`loop` (K {}, T1 {}, T2 {}) is not the loop of `controller` ({}): give one, \
                     or make them agree",
                    lp.k,
                    lp.t1,
                    lp.t2,
                    c.structure().name()
                ),
            ));
        }
    }
    Ok(c)
}

/// The error of a key that `get` found absent (or null): what `require` says of it.
fn missing(ctx: &Ctx, t: &Table, key: &str) -> InputError {
    match ctx.require(t, key) {
        Err(e) => e,
        Ok(_) => ctx.at(&t.path_of(key), "has no value (required)"),
    }
}

/// A `pi_double_lag` controller with the parameters of `loop` (relative 1e-12).
fn same_loop(c: &Controller, lp: &LoopParams) -> bool {
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * x.abs().max(y.abs());
    c.as_pi_double_lag()
        .is_some_and(|p| close(p.k, lp.k) && close(p.t1, lp.t1) && close(p.t2, lp.t2))
}

fn controller(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<Controller> {
    let t = ctx.table(v, path, CONTROLLER_KEYS, CONTROLLER_OUTPUT_KEYS)?;
    let s = structure(ctx, &t)?;
    let names: Vec<&str> = s.params().iter().map(|p| p.name).collect();
    let mut values = Vec::with_capacity(names.len());
    let params = match t.get("params") {
        Some(v) => Some(ctx.table(v, t.path_of("params"), &names, &[])?),
        None => None,
    };
    for name in &names {
        let x = match &params {
            Some(p) => match p.get(name) {
                Some(x) => Some(ctx.number(
                    x,
                    &p.path_of(name),
                    Rule::In(ranges::controller_param(s, name)),
                )?),
                None => None,
            },
            None => None,
        };
        match (x, s) {
            (Some(x), _) => values.push(x),
            // A fixed loop's gain factor defaults to 1 (the loop as given).
            (None, Structure::Fixed) => values.push(1.0),
            (None, _) => {
                return Err(match &params {
                    Some(p) => missing(ctx, p, name),
                    None => missing(ctx, &t, "params"),
                })
            }
        }
    }
    let c = match s {
        Structure::PiDoubleLag => Controller::PiDoubleLag(LoopParams {
            k: values[0],
            t1: values[1],
            t2: values[2],
        }),
        Structure::PiLeadLag => Controller::PiLeadLag(PiLeadLag {
            k: values[0],
            t1: values[1],
            t2: values[2],
            t3: values[3],
            t4: values[4],
        }),
        Structure::Fixed => fixed(ctx, &t, values[0])?,
        Structure::Discrete => unreachable!("`structure` refuses `discrete`"),
    };
    if s != Structure::Fixed {
        check_written_polynomials(ctx, &t, &c)?;
    }
    Ok(c)
}

/// A fixed loop K·num/den: strictly proper (a torquer loop rolls off), den not zero.
fn fixed(ctx: &Ctx, t: &Table, k: f64) -> R<Controller> {
    let (num_path, den_path) = (t.path_of("num"), t.path_of("den"));
    let num = coefficients(ctx, ctx.require(t, "num")?, &num_path)?;
    let den = coefficients(ctx, ctx.require(t, "den")?, &den_path)?;
    for (c, p) in [(&num, &num_path), (&den, &den_path)] {
        check_coefficient_range(ctx, c, p, "Q(s)")?;
    }
    let (n, d) = (strip_leading_zeros(&num), strip_leading_zeros(&den));
    if d.is_empty() {
        return Err(ctx.at(&den_path, "denominator is identically zero"));
    }
    if n.is_empty() {
        return Err(ctx.at(&num_path, "numerator is identically zero: there is no loop"));
    }
    if n.len() >= d.len() {
        return Err(ctx.at(
            &num_path,
            format!(
                "numerator degree {} must be below the denominator degree {} (Q(s) must be \
                 strictly proper: a torquer loop rolls off)",
                n.len() - 1,
                d.len() - 1
            ),
        ));
    }
    Ok(Controller::Fixed(FixedLoop {
        k,
        num: n.to_vec(),
        den: d.to_vec(),
    }))
}

/// `num`/`den` written beside a structure's parameters must be its Q (relative 1e-9 of
/// the largest coefficient): a hand edit of one and not the other is refused.
fn check_written_polynomials(ctx: &Ctx, t: &Table, c: &Controller) -> R<()> {
    let (n, d) = c.num_den();
    for (key, want) in [("num", n.descending()), ("den", d.descending())] {
        let Some(v) = t.get(key) else { continue };
        let p = t.path_of(key);
        let got = coefficients(ctx, v, &p)?;
        let got = strip_leading_zeros(&got);
        let scale = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let agree = got.len() == want.len()
            && got
                .iter()
                .zip(&want)
                .all(|(a, b)| (a - b).abs() <= 1e-9 * scale);
        if !agree {
            return Err(ctx.at(
                &p,
                format!(
                    "{got:?} is not the {key} of the {} parameters ({want:?}); remove it or make \
                     it agree",
                    c.structure().name()
                ),
            ));
        }
    }
    Ok(())
}
