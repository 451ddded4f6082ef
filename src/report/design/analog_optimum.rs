//! A sampled synthesis's analog optimum beside the sampled design: the analog loop's
//! optimum for the same spec on the analog loop, and the same parameters carried to the
//! design's rate unchanged (what an analog design discretized afterwards would give).

use super::{verified, verified_sampled, Ctx};
use crate::report::cells::{achieved_of, kind_sign, pass};
use crate::report::doc::Block;
use crate::report::sampled::{sampling_text, stability_line};
use crate::util::fmt::sig;
use crate::verify::checks::{self, Check};

/// The section; nothing for a design without `sampling:` or without `analog_optimum`.
pub(crate) fn analog_optimum_blocks(x: &Ctx) -> Vec<Block> {
    let (Some(rec), Some(s)) = (&x.rec.analog_optimum, x.design.sampling) else {
        return Vec::new();
    };
    let Some(analog_c) = analog_controller(&x.design.controller, &rec.controller) else {
        return Vec::new();
    };
    let req = &x.v.req;
    let analog = verified(&x.design.gyro, analog_c.clone(), None, req);
    let at_rate = verified_sampled(&x.design.gyro, analog_c.clone(), None, req, s.mapped());
    let mut b = vec![
        Block::Heading(2, "The analog optimum beside the sampled design".into()),
        Block::Para(format!(
            "This design was searched on the sampled loop ({}), every point judged by the \
             sampled verifier. The search started from the analog loop's optimum for the \
             same spec, set beside it here: on the analog loop, and with the same \
             parameters carried to this rate unchanged (an analog design discretized \
             afterwards{}). Every figure is recomputed from the parameters.",
            sampling_text(&s),
            if s.mapped() == s {
                ""
            } else {
                ", by Tustin: direct maps nothing"
            }
        )),
    ];
    if x.design.compensator.is_some() {
        b.push(Block::Para(
            "The two analog-optimum columns are of the loop alone: no compensator is \
             designed for them here, so their output figures (cross error, bandwidth, \
             peak, step) are of an uncompensated loop, where the sampled design's are of \
             its compensated outputs."
                .into(),
        ));
    }
    let rows = comparison_rows(
        x,
        &analog_c,
        &analog.chk,
        at_rate.as_ref().ok().map(|a| &a.v.chk[..]),
    );
    b.push(Block::Table {
        head: [
            "",
            "unit",
            "limit",
            "sampled design",
            "analog optimum, analog loop",
            "analog optimum at this rate",
        ]
        .map(String::from)
        .to_vec(),
        right: vec![false, false, true, true, true, true],
        rows,
    });
    b.push(Block::Para(match &at_rate {
        Ok(a) => format!(
            "The analog optimum at this rate: {}.{}",
            stability_line(&a.sm),
            if checks::all_met(&a.v.chk) {
                ""
            } else {
                " Carried to the rate unchanged, it does not meet the spec."
            }
        ),
        Err(e) => format!("The analog optimum has no sampled loop at this rate: {e}."),
    }));
    b
}

/// The analog optimum of the record `rec`: its structure's parameters as written, those it
/// omits the design's (the design is in its structure, or is C(z) itself searched from it);
/// None for a structure a record cannot rebuild that way (a fixed loop beside C(z)).
fn analog_controller(
    design: &crate::model::Controller,
    rec: &crate::format::controller::ControllerRecord,
) -> Option<crate::model::Controller> {
    use crate::model::controller::{LoopParams, PiLeadLag};
    use crate::model::{Controller, Structure};
    let structure = Structure::from_name(&rec.structure)?;
    let template = match structure {
        _ if design.structure() == structure => design.clone(),
        Structure::PiDoubleLag => Controller::PiDoubleLag(LoopParams {
            k: 1.0,
            t1: 1.0,
            t2: 1.0,
        }),
        Structure::PiLeadLag => Controller::PiLeadLag(PiLeadLag {
            k: 1.0,
            t1: 1.0,
            t2: 1.0,
            t3: 0.0,
            t4: 1.0,
        }),
        Structure::Fixed | Structure::Discrete => return None,
    };
    let values: Vec<f64> = template
        .named_params()
        .iter()
        .map(|(p, v)| {
            rec.params
                .get(p.name)
                .and_then(|x| x.as_f64())
                .unwrap_or(*v)
        })
        .collect();
    Some(template.with_params(&values))
}

/// The rows of the comparison: the parameters, then every requirement of the design's
/// checks, then the verdicts: the sampled design, the analog optimum on the analog loop
/// (`analog_chk`) and at the rate (`at_rate_chk`, None when it has no sampled loop).
fn comparison_rows(
    x: &Ctx,
    analog_c: &crate::model::Controller,
    analog_chk: &[Check],
    at_rate_chk: Option<&[Check]>,
) -> Vec<Vec<String>> {
    let design = x.design.controller.named_params();
    let mut rows: Vec<Vec<String>> = analog_c
        .named_params()
        .iter()
        .map(|(p, a)| {
            let v = design.iter().find(|(q, _)| q.name == p.name);
            vec![
                format!("`{}`", p.name),
                p.unit.to_string(),
                String::new(),
                // C(z) itself has no parameters: its coefficients are given above.
                v.map_or_else(|| "-".into(), |(_, v)| sig(*v, 5)),
                sig(*a, 5),
                sig(*a, 5),
            ]
        })
        .collect();
    for c in &x.v.chk {
        let of = |chk: Option<&[Check]>| {
            chk.and_then(|l| l.iter().find(|o| o.requirement == c.requirement))
                .map(|o| format!("{} ({})", achieved_of(o), pass(o.met)))
                .unwrap_or_else(|| "-".into())
        };
        rows.push(vec![
            format!("`{}`", c.requirement),
            c.unit().to_string(),
            format!("{} {}", kind_sign(c), sig(c.limit, 4)),
            of(Some(&x.v.chk)),
            of(Some(analog_chk)),
            of(at_rate_chk),
        ]);
    }
    let verdict = |chk: &[Check]| {
        let fails = chk.iter().filter(|c| !c.met).count();
        if fails == 0 {
            "met".to_string()
        } else {
            format!("not met ({fails} of {} fail)", chk.len())
        }
    };
    rows.push(vec![
        "verdict".into(),
        String::new(),
        String::new(),
        verdict(&x.v.chk),
        verdict(analog_chk),
        at_rate_chk.map_or_else(|| "-".into(), verdict),
    ]);
    rows
}
