//! The active constraints of a synthesis and their sensitivities, checked
//! by finite differences: relax one constraint (a requirement's limit or a search bound) by
//! a small step, synthesize again, and compare the change of the objective with the one the
//! Lagrange multiplier predicts.
//!
//! Both syntheses of a comparison use tighter outer-search tolerances than the defaults
//! (`tight`): the default Brent tolerance in ln T2 (1e-3·|ln T2| + 1e-4, about 0.008) leaves
//! the design up to ~0.1 deg inside a binding phase-margin limit, so a 1 % relaxation of it
//! can leave the re-synthesis on the very same loop (measured: mg4, gvk3, gvk16). With the
//! tolerance at 1e-7 the re-synthesis resolves changes far below the predicted ones.

use dtg_synth::format::design::{ActiveConstraintRecord, DesignRecord};
use dtg_synth::spec::{Objective, Requirement, Spec};
use dtg_synth::synthesis::{self, ActiveKind, BoundSide, LoopParam, Settings, Synthesis};
use dtg_synth::verify::checks::Kind;

fn spec(name: &str) -> Spec {
    dtg_synth::format::yaml::read_spec(std::path::Path::new(&format!("specs/{name}.yaml")))
        .expect("a committed spec")
}

/// specs/mg4_classic.yaml with the phase margin as the objective (no committed spec maximizes it).
fn mg4_max_phase_margin() -> Spec {
    let mut s = spec("mg4_classic");
    s.objective = Objective::MaxPhaseMargin;
    s
}

/// Three objectives: min cross error (mg4, gvk3), min gain (kind0591), max phase margin.
fn specs() -> Vec<(&'static str, Spec)> {
    vec![
        ("mg4", spec("mg4_classic")),
        ("gvk3", spec("gvk3_classic")),
        ("kind0591", spec("kind0591_classic")),
        ("mg4 max_phase_margin", mg4_max_phase_margin()),
    ]
}

/// The default settings with the outer search in T2 converged to 1e-7 (see the module doc).
fn tight() -> Settings {
    let mut st = Settings::default();
    st.outer.brent_eps = 1e-7;
    st.outer.brent_t = 1e-7;
    st.outer.brent_max_iters = 60;
    st
}

/// The requirements the optimizer imposes as constraints (the others are only verified).
const IMPOSED: [Requirement; 6] = [
    Requirement::BandwidthHz,
    Requirement::GainMarginDb,
    Requirement::PhaseMarginDeg,
    Requirement::CrossErrorPct,
    Requirement::PeakDb,
    Requirement::OvershootPct,
];

/// `s` with `kind` relaxed by the fraction `frac` of its limit, and the change of the
/// limit's coordinate: in the requirement's unit, or in ln of the bound.
fn relaxed(s: &Spec, kind: ActiveKind, frac: f64) -> (Spec, f64) {
    let mut s2 = s.clone();
    match kind {
        ActiveKind::Requirement(r) => {
            let l = s
                .requirements
                .limit(r)
                .expect("an active requirement is stated");
            let nl = match r.kind() {
                Kind::Min => l - frac * l.abs(),
                Kind::Max => l + frac * l.abs(),
            };
            s2.requirements.set_limit(r, Some(nl));
            (s2, nl - l)
        }
        ActiveKind::Bound { param, side } => {
            let b = match param {
                LoopParam::K => &mut s2.search.k,
                LoopParam::T1 => &mut s2.search.t1,
                LoopParam::T2 => &mut s2.search.t2,
            };
            let (i, f) = match side {
                BoundSide::Lower => (0, 1.0 - frac),
                BoundSide::Upper => (1, 1.0 + frac),
            };
            b[i] *= f;
            (s2, f.ln())
        }
    }
}

fn run(s: &Spec) -> Synthesis {
    let r = synthesis::synthesize_with(s, &tight());
    assert!(r.met, "{}: not met", s.name);
    r
}

/// Every reported sensitivity against a re-synthesis with that one constraint relaxed by
/// 1 %: same sign, and within 25 % of the predicted change plus a floor of 1e-5 of the
/// objective. 1 %: kind0591's cross-error limit relaxed by 2 % already opens another local
/// optimum (K drops 7.5 %, not the predicted 0.8 %: first order holds only locally); at 1 %
/// the worst measured disagreement is 15 % (that same constraint; curvature), the others
/// within 3 %. The floor is the re-synthesis's own resolution, 15 times below the smallest
/// predicted change (mg4's phase margin: 6e-4 % of 3.91 %).
#[test]
fn sensitivities_agree_with_resynthesis() {
    let mut checked = 0;
    for (name, s) in specs() {
        let base = run(&s);
        assert!(
            !base.active_constraints.is_empty(),
            "{name}: nothing active"
        );
        let floor = 1e-5 * base.objective_value.abs();
        for a in &base.active_constraints {
            let (s2, step) = relaxed(&s, a.constraint, 0.01);
            let predicted = a.sensitivity * step;
            let actual = run(&s2).objective_value - base.objective_value;
            let msg = format!(
                "{name} {:?}: predicted {predicted:.4e}, re-synthesis {actual:.4e}",
                a.constraint
            );
            assert!(predicted.abs() > floor, "{msg}: below the resolution");
            assert_eq!(predicted.signum(), actual.signum(), "{msg}");
            assert!(
                (actual - predicted).abs() <= 0.25 * predicted.abs() + floor,
                "{msg}"
            );
            // Relaxing helps: a minimized objective falls, the phase margin rises.
            let better = if s.objective == Objective::MaxPhaseMargin {
                actual > 0.0
            } else {
                actual < 0.0
            };
            assert!(better, "{msg}");
            checked += 1;
        }
    }
    // mg4 3, gvk3 3, kind0591 2, max phase margin 2.
    assert_eq!(checked, 10);
}

/// The loop meets every requirement of `s` (the verifier's checks, loop outputs).
fn meets(s: &Spec, lp: dtg_synth::model::LoopParams) -> bool {
    let rs = dtg_synth::model::RateSensor::new(s.gyro.clone(), lp);
    let m = dtg_synth::verify::verify(
        &rs,
        None,
        &dtg_synth::spec::cross_report_freqs(&s.requirements),
    );
    dtg_synth::verify::checks::all_met(&dtg_synth::verify::checks::check(
        &s.requirements,
        &rs,
        None,
        &m,
    ))
}

/// A requirement or search bound reported inactive, relaxed by 10 %, does not move the
/// optimum: the objective changes by at most 1e-5 of its value (the resolution above), or,
/// where the re-synthesis lands in another basin, the design it finds needs no relaxation
/// (it meets the unrelaxed spec and lies inside the unrelaxed bounds: the relaxation only
/// changed the path of the search). The second case is measured once: kind0591 with the
/// gain margin relaxed finds K = 2.908 (bandwidth and peak binding), which meets every
/// kind0591 requirement — the committed kind0591 design (K = 3.144) is a local optimum only.
#[test]
fn inactive_constraints_do_not_move_the_optimum() {
    let (mut unchanged, mut elsewhere) = (0, Vec::new());
    for (name, s) in specs() {
        let base = run(&s);
        let active = |k: ActiveKind| base.active_constraints.iter().any(|a| a.constraint == k);
        let mut inactive: Vec<ActiveKind> = IMPOSED
            .into_iter()
            .filter(|&r| s.requirements.limit(r).is_some())
            .map(ActiveKind::Requirement)
            .filter(|&k| !active(k))
            .collect();
        for param in LoopParam::ALL {
            for side in [BoundSide::Lower, BoundSide::Upper] {
                let k = ActiveKind::Bound { param, side };
                if !active(k) {
                    inactive.push(k);
                }
            }
        }
        for k in inactive {
            let (s2, _) = relaxed(&s, k, 0.1);
            let r2 = run(&s2);
            let d = r2.objective_value - base.objective_value;
            if d.abs() <= 1e-5 * base.objective_value.abs() {
                unchanged += 1;
                continue;
            }
            let b = &s.search;
            let inside =
                |x: f64, [lo, hi]: [f64; 2]| x >= lo * (1.0 - 1e-9) && x <= hi * (1.0 + 1e-9);
            assert!(
                meets(&s, r2.paper_loop().expect("paper loop"))
                    && inside(r2.paper_loop().expect("paper loop").k, b.k)
                    && inside(r2.paper_loop().expect("paper loop").t1, b.t1)
                    && inside(r2.paper_loop().expect("paper loop").t2, b.t2),
                "{name} {k:?} reported inactive, yet relaxing it changes the objective by {d:e}"
            );
            elsewhere.push(format!("{name} {k:?}"));
        }
    }
    eprintln!("unchanged: {unchanged}; another basin: {elsewhere:?}");
    assert!(unchanged >= 20, "{unchanged} unchanged");
    assert!(elsewhere.len() <= 2, "{elsewhere:?}");
}

/// The default synthesis (what `dtg-synth SPEC` writes) reports the same active set as the
/// converged one, with sensitivities within 25 % (its design lies up to the default outer
/// tolerance away from the converged one; measured: at most 17 %, the T1 bound of the
/// phase-margin objective).
#[test]
fn default_synthesis_reports_the_same_active_set() {
    for (name, s) in specs() {
        let conv = run(&s);
        let def = synthesis::synthesize(&s);
        let kinds = |r: &Synthesis| -> Vec<ActiveKind> {
            r.active_constraints.iter().map(|a| a.constraint).collect()
        };
        assert_eq!(kinds(&def), kinds(&conv), "{name}");
        for (a, b) in def.active_constraints.iter().zip(&conv.active_constraints) {
            assert!(
                (a.sensitivity - b.sensitivity).abs() <= 0.25 * b.sensitivity.abs(),
                "{name} {:?}: default {} vs converged {}",
                a.constraint,
                a.sensitivity,
                b.sensitivity
            );
            // The 10 % figures are the sensitivity times the relaxation.
            let step = match a.constraint {
                ActiveKind::Requirement(_) => a.relaxed_limit - a.limit,
                ActiveKind::Bound { .. } => (a.relaxed_limit / a.limit).ln(),
            };
            assert!((a.objective_change - a.sensitivity * step).abs() <= 1e-12);
            assert!((a.relaxed_limit - a.limit).abs() > 0.0999 * a.limit.abs());
        }
    }
}

/// design.yaml keeps them under `active_constraints` (read back through DesignRecord);
/// an infeasible synthesis has none.
#[test]
fn design_file_keeps_them() {
    let s = spec("mg4_classic");
    let r = synthesis::synthesize(&s);
    let v = dtg_synth::output::design_value(&s, "specs/mg4_classic.yaml", &r);
    let back = DesignRecord::from_value(&v)
        .active_constraints
        .expect("written");
    assert_eq!(
        Some(back.clone()),
        ActiveConstraintRecord::list(&r, s.objective)
    );
    let names: Vec<&str> = back.iter().map(|a| a.constraint.as_str()).collect();
    // the requirements in the order of their rows, then the search bounds
    assert_eq!(names, ["bandwidth_hz", "phase_margin_deg", "search.T1"]);
    assert_eq!(back[2].kind, "max");
    assert_eq!(back[1].sensitivity_unit, "% per deg");

    let bad = spec("gvk3_10db");
    let r = synthesis::synthesize(&bad);
    assert!(!r.met && r.active_constraints.is_empty());
    let v = dtg_synth::output::design_value(&bad, "specs/gvk3_10db.yaml", &r);
    assert!(v.get("active_constraints").is_none());
}
