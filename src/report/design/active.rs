//! "What sets the design": the constraints active at the synthesized loop and what relaxing
//! each is worth to the objective, as the synthesis recorded them in the design file
//! (`active_constraints`; not recomputed here). The terminal summary prints the same lines.

use super::Ctx;
use crate::format::design::{ActiveConstraintRecord, ObjectiveRecord};
use crate::report::doc::Block;
use crate::util::fmt::{sig, sig_trimmed};

/// The objective in words: what it is called, and whether lower is better.
fn objective_words(name: &str) -> (&'static str, bool) {
    match name {
        "max_phase_margin" => ("phase margin", false),
        "min_gain" => ("K", true),
        _ => ("cross error", true),
    }
}

/// " unit", or nothing for a unitless figure.
fn with_unit(x: &str, unit: &str) -> String {
    if unit.is_empty() {
        x.to_string()
    } else {
        format!("{x} {unit}")
    }
}

/// "lowers cross error by 0.0077 %", from a signed change of the objective.
fn effect(change: f64, what: &str, unit: &str) -> String {
    if !change.is_finite() {
        return format!("changes {what} by an unknown amount");
    }
    if change == 0.0 {
        return format!("does not change {what}");
    }
    let verb = if change < 0.0 { "lowers" } else { "raises" };
    format!(
        "{verb} {what} by {}",
        with_unit(&sig(change.abs(), 3), unit)
    )
}

/// Whether the requirement of key `key` is constrained as a ratio of its limit.
fn constrained_as_ratio(key: &str) -> bool {
    use crate::spec::requirement::Gridded;
    crate::spec::Requirement::from_key(key).is_some_and(|r| {
        matches!(
            r.row().gridded,
            Gridded::LowerRatio { .. } | Gridded::UpperRatio { .. }
        )
    })
}

/// One line per active constraint, e.g. "T1 ends on its upper bound 0.3 s: raising it 10 %
/// (to 0.33 s) lowers cross error by 0.0077 % (3.912 % -> 3.904 %)".
pub fn active_lines(list: &[ActiveConstraintRecord], objective: &ObjectiveRecord) -> Vec<String> {
    let (what, _) = objective_words(&objective.name);
    let ou = objective.unit.as_str();
    let v0 = objective.value.0;
    let before_after = |change: f64| {
        format!(
            "{} -> {}",
            with_unit(&sig_trimmed(v0, 5), ou),
            with_unit(&sig_trimmed(v0 + change, 5), ou)
        )
    };
    list.iter()
        .map(|a| {
            let limit = with_unit(&sig_trimmed(a.limit.0, 4), &a.unit);
            let relaxed = with_unit(&sig_trimmed(a.relaxed_limit.0, 4), &a.unit);
            let change = a.objective_change.0;
            if let Some(p) = a.constraint.strip_prefix("search.") {
                let (side, verb) = if a.kind == "min" {
                    ("lower", "lowering")
                } else {
                    ("upper", "raising")
                };
                format!(
                    "{p} ends on its {side} bound {limit}: {verb} it 10 % (to {relaxed}) {} \
                     ({})",
                    effect(change, what, ou),
                    before_after(change)
                )
            } else {
                // Relaxing by one unit: a minimum lowered, a maximum raised.
                let per_unit = if a.kind == "min" {
                    -a.sensitivity.0
                } else {
                    a.sensitivity.0
                };
                // A limit the optimizer holds as a ratio (bandwidth, cross error,
                // settling time, decay rate) by 1 % of itself: one unit can be several
                // times the limit (1 s against 0.2 s), past any first-order reading.
                let (step, by) = if constrained_as_ratio(&a.constraint) {
                    let step = 0.01 * a.limit.0.abs();
                    (
                        step,
                        format!("1 % ({})", with_unit(&sig_trimmed(step, 3), &a.unit)),
                    )
                } else {
                    (1.0, with_unit("1", &a.unit))
                };
                format!(
                    "{} binds at {limit} (achieved {}): relaxing it by {by} {}; relaxing it \
                     10 % (to {relaxed}): {}",
                    a.constraint,
                    sig_trimmed(a.value.0, 5),
                    effect(per_unit * step, what, ou),
                    before_after(change)
                )
            }
        })
        .collect()
}

/// The section; nothing when the design file has no `active_constraints` (an infeasible
/// synthesis, or a file not written by the synthesis).
pub(crate) fn active_blocks(x: &Ctx) -> Vec<Block> {
    let (Some(list), Some(obj)) = (&x.rec.active_constraints, &x.rec.objective) else {
        return Vec::new();
    };
    let mut b = vec![Block::Heading(2, "What sets the design".into())];
    if x.sampled.is_some() {
        b.push(Block::Para(super::robust::ANALOG_RECORD.into()));
    }
    let (what, lower) = objective_words(&obj.name);
    let mut intro = format!(
        "As recorded in the design file by the synthesis (not recomputed here): the \
         constraints within tolerance of binding at the synthesized loop — requirements the \
         optimizer imposes and search bounds — and the first-order change of the objective \
         ({what}, {} is better) when each alone is relaxed, from the Lagrange multipliers \
         (Clarabel's duals) of the optimizer's constraints linearized in (ln K, ln T1, ln T2). \
         A larger relaxation can also open another local optimum.",
        if lower { "lower" } else { "higher" }
    );
    if x.design.compensator.is_some() {
        intro += " The objective is the loop's alone: the compensator is designed after it, \
                  and the cross-error requirement, on the compensated outputs, is not a \
                  constraint of the loop's synthesis.";
    }
    // a compensated design's bandwidth constraint is the loop's own (the compensator is
    // designed after the loop): its value re-verified on the loop alone
    let mut list = list.clone();
    if x.design.compensator.is_some() {
        let own = x.v.m.loop_channels.bandwidth_hz;
        let comp = x.v.m.compensated.as_ref().and_then(|c| c.bandwidth_hz);
        let mut relabelled = false;
        for a in list.iter_mut().filter(|a| a.constraint == "bandwidth_hz") {
            if let Some(bw) = own {
                a.value = crate::format::design::Num(bw);
                relabelled = true;
            }
        }
        if relabelled {
            intro += &format!(
                " The bandwidth values are the loop's own (re-verified on the loop alone); \
                 the compensated outputs reach {} Hz.",
                comp.map(|c| sig_trimmed(c, 5))
                    .unwrap_or_else(|| "no finite".into())
            );
        }
    }
    let list = &list;
    if x.rec.robust.is_some() {
        intro += " Constraints bind for the worst plant of the design set (nominal and \
                   corners); the values shown are the nominal plant's.";
    }
    b.push(Block::Para(intro));
    let lines = active_lines(list, obj);
    if lines.is_empty() {
        b.push(Block::Para(
            "None: no requirement and no search bound binds; the loop is a local optimum \
             of the objective alone."
                .into(),
        ));
    } else {
        b.push(Block::List(lines));
        let rows = list
            .iter()
            .map(|a| {
                vec![
                    a.constraint.clone(),
                    a.kind.clone(),
                    with_unit(&sig_trimmed(a.limit.0, 4), &a.unit),
                    with_unit(&sig_trimmed(a.value.0, 5), &a.unit),
                    format!("{} {}", sig(a.sensitivity.0, 4), a.sensitivity_unit),
                    with_unit(&sig(a.objective_change.0, 3), &obj.unit),
                ]
            })
            .collect();
        b.push(Block::Table {
            head: [
                "constraint",
                "kind",
                "limit",
                "value",
                "d(objective)/d(limit)",
                "change for 10 % relaxation",
            ]
            .map(String::from)
            .to_vec(),
            right: vec![false, false, true, true, true, true],
            rows,
        });
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::format::design::Num;

    fn record(
        constraint: &str,
        unit: &str,
        limit: f64,
        sensitivity: f64,
    ) -> ActiveConstraintRecord {
        ActiveConstraintRecord {
            constraint: constraint.into(),
            kind: "max".into(),
            limit: Num(limit),
            value: Num(limit),
            unit: unit.into(),
            sensitivity: Num(sensitivity),
            sensitivity_unit: format!("%/{unit}"),
            relaxed_limit: Num(1.1 * limit),
            objective_change: Num(-0.1 * limit * sensitivity),
        }
    }

    /// A limit held as a ratio is relaxed by 1 % of itself (settling: 0.002 s of 0.2 s,
    /// the first-order change sensitivity × 0.002 s), an absolute one by one unit.
    #[test]
    fn ratio_limits_are_relaxed_by_one_percent() {
        let obj = ObjectiveRecord {
            name: "min_cross_error".into(),
            value: Num(4.6863),
            unit: "%".into(),
        };
        let lines = active_lines(
            &[
                record("settling_time_s", "s", 0.2, -2.97),
                record("sensitivity_peak_db", "dB", 4.5, -0.0427),
            ],
            &obj,
        );
        assert!(
            lines[0].contains("relaxing it by 1 % (0.002 s) lowers cross error by 0.00594 %"),
            "{}",
            lines[0]
        );
        assert!(
            lines[1].contains("relaxing it by 1 dB lowers cross error by 0.0427 %"),
            "{}",
            lines[1]
        );
    }
}
