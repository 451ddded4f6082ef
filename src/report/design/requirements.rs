//! The requirements section: every check re-verified, its margin to the limit, and why
//! the requirements are not met when they are not.

use super::Ctx;
use crate::report::cells::{achieved_of, kind_sign, margin_to_limit, pass, value_or_none};
use crate::report::doc::Block;
use crate::spec::Requirement;
use crate::util::fmt::sig;

/// The requirements table: limit, achieved, margin to the limit, result, catalog loop.
pub(crate) fn requirement_table(x: &Ctx) -> Vec<Block> {
    let design = x.design;
    let v = &x.v;
    let cat = &x.cat;
    let mut b: Vec<Block> = Vec::new();
    b.push(Block::Heading(2, "Requirements".into()));
    let mut head: Vec<String> = [
        "requirement",
        "unit",
        "limit",
        "achieved",
        "margin to the limit",
        "result",
        "binds",
    ]
    .map(String::from)
    .to_vec();
    if cat.is_some() {
        head.push("catalog loop".into());
        head.push("catalog result".into());
    }
    head.push("how".into());
    // binding: within tolerance of its limit at the re-verified design, or recorded as
    // an active constraint of the synthesis
    let short = crate::verify::checks::shortfalls(&v.chk);
    let binds = |r: Requirement| {
        short
            .iter()
            .any(|s| s.requirement == r && s.binding && s.met)
            || x.rec
                .active_constraints
                .as_ref()
                .is_some_and(|l| l.iter().any(|a| a.constraint == r.key()))
    };
    let rows: Vec<Vec<String>> = v
        .chk
        .iter()
        .map(|c| {
            let mut r = vec![
                format!("`{}`", c.requirement),
                c.unit().to_string(),
                format!("{} {}", kind_sign(c), sig(c.limit, 4)),
                achieved_of(c),
                margin_to_limit(c),
                pass(c.met),
                if !c.met {
                    "**violated**".into()
                } else if binds(c.requirement) {
                    "**binds**".into()
                } else {
                    String::new()
                },
            ];
            if let Some(cv) = &cat {
                match cv.chk.iter().find(|x| x.requirement == c.requirement) {
                    Some(x) => {
                        r.push(achieved_of(x));
                        r.push(pass(x.met));
                    }
                    None => {
                        r.push("-".into());
                        r.push("-".into());
                    }
                }
            }
            r.push(c.note.clone());
            r
        })
        .collect();
    let n = head.len();
    let mut right = vec![false; n];
    for i in [2, 3, 4] {
        right[i] = true;
    }
    if cat.is_some() {
        right[7] = true;
    }
    b.push(Block::Table { head, right, rows });
    if let Some(sd) = &x.sampled {
        b.push(Block::Para(format!(
            "Every value is the sampled loop's ({}), as `dtg-synth verify` checks it: \
             margins and channels on the unit circle up to Nyquist, `stable` every \
             closed-loop z-pole inside the unit circle (max Re of the z-poles mapped to \
             s = ln(z)/Ts), the step response the discrete one.",
            crate::report::sampled::sampling_text(&sd.sm.sampling)
        )));
    }
    b.push(Block::Para(
        "Margin to the limit: achieved - limit for a minimum, limit - achieved for a maximum \
         (negative: violated). Binds: within 0.5 % (or 0.05 of its unit) of its limit, or \
         an active constraint of the synthesis. Gain and phase margins are loop-at-a-time (classical: one \
         channel broken, the other closed); `stable` is max Re of the closed-loop poles."
            .into(),
    ));
    if design.requirements.is_none() {
        b.push(Block::Para(
            "The design file has no requirements: only stability is checked; cross errors \
             are reported at 20 Hz (the paper's frequency)."
                .into(),
        ));
    }
    b
}

/// Why the requirements are not met: the binding shortfalls, search bounds hit, instability.
pub(crate) fn why_not_met(x: &Ctx) -> Vec<Block> {
    let mut b: Vec<Block> = Vec::new();
    if !x.met {
        b.push(Block::Heading(3, "Why the requirements are not met".into()));
        b.push(Block::List(why_not_met_lines(
            &x.v.chk,
            x.rec.infeasibility.as_ref(),
            |k| format!("`{k}`"),
            " (recorded in the file)",
        )));
    }
    b
}

/// Why a design is not met, one sentence per reason (the report's list; the terminal
/// summary of an infeasible synthesis prints the same): every binding requirement (met
/// within tolerance of its limit, or missed, and by how much) of `checks`, the spec's
/// compensator that could not be designed and the search bounds the synthesis ended on
/// (from `inf`, each followed by `recorded`), and instability. Requirement keys are
/// written by `key`.
pub fn why_not_met_lines(
    checks: &[crate::verify::checks::Check],
    inf: Option<&crate::format::design::Infeasibility>,
    key: fn(&str) -> String,
    recorded: &str,
) -> Vec<String> {
    let mut items = Vec::new();
    for s in crate::verify::checks::shortfalls(checks)
        .iter()
        .filter(|s| s.binding)
    {
        let k = key(s.requirement.key());
        items.push(if s.met {
            format!(
                "{k} binds: achieved {} at the limit {} {}",
                value_or_none(s.achieved),
                sig(s.limit, 4),
                s.unit()
            )
        } else {
            match s.achieved.filter(|x| x.is_finite()) {
                Some(a) if s.shortfall.is_finite() => format!(
                    "{k} is not met: achieved {} against {} {}, short by {} {}",
                    sig(a, 4),
                    sig(s.limit, 4),
                    s.unit(),
                    sig(s.shortfall, 3),
                    s.unit()
                ),
                _ => format!(
                    "{k} is not met: the metric has no finite value for this loop \
                     (limit {} {})",
                    sig(s.limit, 4),
                    s.unit()
                ),
            }
        });
    }
    if let Some(inf) = inf {
        if let Some(why) = &inf.compensator {
            items.push(format!(
                "the spec's decoupling compensator could not be designed{recorded}: {why}"
            ));
        }
        for h in &inf.search_bounds_hit {
            items.push(format!(
                "the synthesis ended on the search bound {h}{recorded}"
            ));
        }
    }
    if checks
        .iter()
        .any(|c| c.requirement == Requirement::Stable && !c.met)
    {
        items.push(
            "the loop is unstable: the frequency-domain figures describe no steady \
             state and the step response diverges"
                .into(),
        );
    }
    items
}
