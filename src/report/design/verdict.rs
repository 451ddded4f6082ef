//! The opening lines of the design report: the verdict and by how much, the worst case
//! over the tolerance box (or, for a compensated design without tolerances, over the
//! default manufacturing box), and one line against the catalog loop.

use super::Ctx;
use crate::report::doc::Block;
use crate::spec::{Requirement, Tolerances};
use crate::util::fmt::{sig, sig_trimmed};
use crate::verify::checks::{Check, Kind};

/// The manufacturing tolerances a compensated design without a `tolerances:` section is
/// checked over (docs/specs-and-requirements.md, "Default manufacturing box"): rotor
/// inertia A ±5 %, angular momentum H ±2 %, loop gain K exact (set by the amplifier).
pub(crate) const DEFAULT_BOX: Tolerances = Tolerances {
    a_pct: 5.0,
    h_pct: 2.0,
    k_pct: 0.0,
};

/// Samples per axis of the default box (3: the corners, the mid-faces and the nominal).
const DEFAULT_BOX_PER_AXIS: usize = 3;

/// Signed distance of a check to its limit, in its unit (negative: violated), and
/// relative to the limit where the limit is not zero.
fn slack(c: &Check) -> Option<(f64, f64)> {
    let v = c.value.filter(|v| v.is_finite())?;
    let d = match c.kind() {
        Kind::Min => v - c.limit,
        Kind::Max => c.limit - v,
    };
    let rel = if c.limit != 0.0 {
        d / c.limit.abs()
    } else {
        f64::INFINITY
    };
    Some((d, rel))
}

/// "cross_error_pct 0.2977 % against <= 0.35 % (0.05233 % to spare)".
fn check_words(c: &Check) -> String {
    let sign = match c.kind() {
        Kind::Min => ">=",
        Kind::Max => "<=",
    };
    let unit = c.unit();
    let val = match c.value {
        Some(v) if v.is_finite() => format!("{} {unit}", sig(v, 4)),
        // An unstable loop's overshoot or peak: unbounded.
        Some(_) => "unbounded".into(),
        None => "no value".into(),
    };
    let tail = match slack(c) {
        Some((d, _)) if d >= 0.0 => format!("{} {unit} to spare", sig(d, 3)),
        Some((d, _)) => format!("**short by {} {unit}**", sig(-d, 3)),
        None if c.met => "met".into(),
        None => "**not met**".into(),
    };
    format!(
        "`{}` {val} against {sign} {} {unit} ({tail})",
        c.requirement,
        sig(c.limit, 4)
    )
}

/// The check closest to its limit (relative), stability aside when others exist.
fn tightest(checks: &[Check]) -> Option<&Check> {
    checks
        .iter()
        .filter(|c| c.requirement != Requirement::Stable)
        .filter_map(|c| slack(c).map(|s| (c, s.1)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(c, _)| c)
}

/// Where the design was checked beyond its nominal plant.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum BoxKind {
    /// The design file's own `tolerances:`, worst case recorded by the synthesis.
    Recorded,
    /// The default manufacturing box ([`DEFAULT_BOX`]), for a compensated design
    /// without tolerances.
    Default,
}

impl BoxKind {
    /// "over the tolerance box" / "over the default manufacturing tolerances".
    fn over(self) -> &'static str {
        match self {
            Self::Recorded => "over the tolerance box",
            Self::Default => "over the default manufacturing tolerances",
        }
    }
}

/// The worst case over a box, as the verdict reads it: which box, the requirements that
/// fail on some plant of it, and whether every plant is stable.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct BoxVerdict {
    pub(crate) kind: BoxKind,
    pub(crate) failing: Vec<String>,
    pub(crate) all_stable: bool,
}

impl BoxVerdict {
    /// Every requirement holds on every plant of the box.
    fn holds(&self) -> bool {
        self.failing.is_empty() && self.all_stable
    }
}

/// The default manufacturing box's worst case of a compensated design without
/// tolerances (None for any other design), computed once per report.
fn default_box<'c>(x: &'c Ctx) -> Option<&'c crate::verify::robust::BoxWorst> {
    if x.rec.robust.is_some() || x.design.compensator.is_none() {
        return None;
    }
    Some(x.default_box.get_or_init(|| {
        crate::verify::robust::box_worst(
            &x.design.gyro,
            &x.design.controller,
            x.design.compensator.as_ref(),
            &x.v.req,
            &DEFAULT_BOX,
            DEFAULT_BOX_PER_AXIS,
            None,
        )
    }))
}

/// The worst case over the design's box (recorded, or the default box), None when the
/// design has neither.
pub(crate) fn box_verdict(x: &Ctx) -> Option<BoxVerdict> {
    // a recorded box is the analog loop's; a sampled design has no compensator
    if x.sampled.is_some() {
        return None;
    }
    if let Some(r) = &x.rec.robust {
        let list = r.worst_checks.as_ref()?;
        return Some(BoxVerdict {
            kind: BoxKind::Recorded,
            failing: list
                .iter()
                .filter(|c| !c.met)
                .map(|c| c.requirement.clone())
                .collect(),
            all_stable: r.all_stable,
        });
    }
    let bw = default_box(x)?;
    Some(BoxVerdict {
        kind: BoxKind::Default,
        failing: bw
            .checks
            .iter()
            .filter(|c| !c.met)
            .map(|c| c.requirement.to_string())
            .collect(),
        all_stable: bw.all_stable,
    })
}

/// The verdict in a few words, for the report's title: "met", "NOT MET", "infeasible",
/// or, for a design met on its nominal plant that fails somewhere over its box,
/// "NOT MET over the tolerance box (met nominally)". A sampled design's is its sampled
/// loop's, `verify`'s: "met" or "NOT MET".
pub(crate) fn verdict_word(x: &Ctx) -> String {
    if x.sampled.is_some() {
        return if x.met { "met" } else { "NOT MET" }.into();
    }
    if x.rec.status.as_deref() == Some("infeasible") {
        "infeasible".into()
    } else if !x.met {
        "NOT MET".into()
    } else {
        match box_verdict(x) {
            Some(b) if !b.holds() => format!("NOT MET {} (met nominally)", b.kind.over()),
            _ => "met".into(),
        }
    }
}

/// The verdict paragraph: met, not met or infeasible, and by how much; a design met on
/// its nominal plant but failing over its box is not met, and says which requirements
/// fail there.
fn verdict_para(x: &Ctx) -> Block {
    let chk = &x.v.chk;
    let failed: Vec<&Check> = chk.iter().filter(|c| !c.met).collect();
    if let Some(b) = box_verdict(x).filter(|b| x.met && !b.holds()) {
        let mut what: Vec<String> = b.failing.iter().map(|r| format!("`{r}`")).collect();
        if !b.all_stable {
            what.push("stability".into());
        }
        return Block::Para(format!(
            "**Verdict: NOT MET {}** — all {} requirements pass on the nominal plant \
             (re-verified), but {} fail on some unit inside the box: {} (the worst case \
             below).",
            b.kind.over(),
            chk.len(),
            what.len(),
            what.join(", ")
        ));
    }
    let on = if x.sampled.is_some() {
        "re-verified on the sampled loop"
    } else {
        "re-verified"
    };
    let head = match verdict_word(x).as_str() {
        "infeasible" => format!(
            "**Verdict: infeasible** — the synthesis found no loop meeting every \
             requirement; the best loop found fails {} of {}",
            failed.len(),
            chk.len()
        ),
        "met" => format!(
            "**Verdict: met** — all {} requirements pass ({on})",
            chk.len()
        ),
        _ => format!(
            "**Verdict: NOT MET** — {} of {} requirements fail{}",
            failed.len(),
            chk.len(),
            if x.sampled.is_some() {
                format!(" ({on})")
            } else {
                String::new()
            }
        ),
    };
    let detail = if failed.is_empty() {
        tightest(chk)
            .map(|c| format!("; the tightest: {}", check_words(c)))
            .unwrap_or_default()
    } else {
        format!(
            ": {}",
            failed
                .iter()
                .map(|c| check_words(c))
                .collect::<Vec<_>>()
                .join("; ")
        )
    };
    Block::Para(format!("{head}{detail}."))
}

/// The worst case over the design's tolerance box, as the synthesis recorded it.
fn recorded_worst_para(x: &Ctx) -> Option<Block> {
    let r = x.rec.robust.as_ref()?;
    let list = r.worst_checks.as_ref()?;
    let t = &r.tolerances;
    let pct = |v: Option<f64>| sig_trimmed(v.unwrap_or(0.0), 3);
    let failing: Vec<_> = list.iter().filter(|c| !c.met).collect();
    let cross = list.iter().find(|c| c.requirement == "cross_error_pct");
    let words = |c: &crate::format::design::CheckRecord| {
        let sign = if c.kind == "min" { ">=" } else { "<=" };
        let value = if c.value.0.is_finite() {
            format!("{} {}", sig(c.value.0, 4), c.unit)
        } else {
            "unbounded".into()
        };
        format!(
            "`{}` {value} against {sign} {} {} ({}){}",
            c.requirement,
            sig(c.limit.0, 4),
            c.unit,
            c.note.trim_start_matches("worst over the box "),
            if c.met { "" } else { " **FAIL**" }
        )
    };
    let mut s = format!(
        "**Worst case over the tolerance box** (A ±{} %, H ±{} %, K ±{} %; {} plants \
         verified, recorded by the synthesis): {}",
        pct(t.a_pct),
        pct(t.h_pct),
        pct(t.k_pct),
        r.samples
            .map(|n| n.to_string())
            .unwrap_or_else(|| "-".into()),
        if failing.is_empty() {
            "every requirement holds".to_string()
        } else {
            format!("**{} requirement(s) fail**", failing.len())
        }
    );
    let mut shown: Vec<String> = failing.iter().map(|c| words(c)).collect();
    if let Some(c) = cross.filter(|c| c.met) {
        shown.insert(0, words(c));
    }
    if !shown.is_empty() {
        s += &format!("; {}", shown.join("; "));
    }
    if !r.all_stable {
        s += "; **some plants of the box are unstable**";
    }
    s += ". Nominal values are in the table below.";
    Some(Block::Para(s))
}

/// A compensated design without tolerances: its fixed compensator checked over the
/// default manufacturing box.
fn default_box_para(x: &Ctx) -> Option<Block> {
    let bw = default_box(x)?;
    let t = &DEFAULT_BOX;
    let failing: Vec<&Check> = bw.checks.iter().filter(|c| !c.met).collect();
    let cross = bw
        .checks
        .iter()
        .find(|c| c.requirement == Requirement::CrossErrorPct);
    let place = |c: &Check| c.note.replace("worst over the box ", "");
    let mut shown: Vec<String> = failing
        .iter()
        .map(|c| format!("{} ({})", check_words(c), place(c)))
        .collect();
    if let Some(c) = cross.filter(|c| c.met) {
        shown.insert(0, format!("{} ({})", check_words(c), place(c)));
    }
    let mut s = format!(
        "**Over the default manufacturing tolerances** (the design file states none; A \
         ±{} %, H ±{} %, K ±{} %, {} plants, the compensator fixed): {}",
        sig_trimmed(t.a_pct, 3),
        sig_trimmed(t.h_pct, 3),
        sig_trimmed(t.k_pct, 3),
        bw.samples,
        if failing.is_empty() {
            "every requirement still holds".to_string()
        } else {
            "**the design does not hold on every unit inside these tolerances**".to_string()
        }
    );
    if !shown.is_empty() {
        s += &format!(": {}", shown.join("; "));
    }
    if !bw.all_stable {
        s += "; **some plants of the box are unstable**";
    }
    s += ". State `tolerances:` in the spec to design for them.";
    Some(Block::Para(s))
}

/// One line against the catalog loop of the design's gyro.
fn catalog_para(x: &Ctx) -> Block {
    let Some(cat) = &x.cat else {
        return Block::Para(format!(
            "No catalog loop (Table 1) for the gyro {} to compare with.",
            x.design.gyro.name
        ));
    };
    if x.cat_same {
        return Block::Para("This design is the catalog loop (Table 1) itself.".into());
    }
    let failing: Vec<String> = cat.chk.iter().filter(|c| !c.met).map(check_words).collect();
    let cross = |v: &crate::report::verified::Verified| {
        v.chk
            .iter()
            .find(|c| c.requirement == Requirement::CrossErrorPct)
            .and_then(|c| c.value)
    };
    let mut s = format!(
        "Against the catalog loop (Table 1) of {}{}: it {}",
        x.design.gyro.name,
        if x.sampled.is_some() {
            " at the same sampling"
        } else {
            ""
        },
        if failing.is_empty() {
            format!("meets all {} requirements too", cat.chk.len())
        } else {
            format!(
                "fails {} of {} ({})",
                failing.len(),
                cat.chk.len(),
                failing.join("; ")
            )
        }
    );
    if let (Some(a), Some(b)) = (cross(&x.v), cross(cat)) {
        s += &format!(
            "; cross error {} % here against {} % there",
            sig(a, 4),
            sig(b, 4)
        );
    }
    s += ".";
    Block::Para(s)
}

/// A slowest mode this many times slower than the catalog loop's is a creep to flag.
const CREEP_RATIO: f64 = 3.0;

/// The slowest decay rate −max Re p of a verified loop, 1/s.
fn slowest_decay_per_s(v: &crate::report::verified::Verified) -> f64 {
    -v.m.poles
        .iter()
        .map(|p| p.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The slow creep of the step, flagged when the loop sits on a search bound or its slowest
/// mode decays [`CREEP_RATIO`] times slower than the catalog loop's: the times to ±2 % and
/// ±0.1 % beside the catalog loop's, and the bound.
fn creep_para(x: &Ctx) -> Option<Block> {
    if !x.v.m.stable {
        return None;
    }
    let bounds: Vec<String> = x
        .rec
        .active_constraints
        .iter()
        .flatten()
        .filter(|a| a.constraint.starts_with("search."))
        .map(|a| format!("{} {}", a.constraint, a.kind))
        .collect();
    let sigma = slowest_decay_per_s(&x.v);
    let cat = x.cat.as_ref().filter(|_| !x.cat_same);
    let slower = cat.is_some_and(|c| sigma * CREEP_RATIO < slowest_decay_per_s(c));
    if bounds.is_empty() && !slower {
        return None;
    }
    let times = |st: &crate::verify::StepMetrics| {
        let t = |v: Option<f64>| v.map_or("never".to_string(), |t| format!("{} s", sig(t, 3)));
        (t(st.settling_time_s), t(st.settling_time_0p1_pct_s))
    };
    let (t2, t01) = times(&x.v.m.outputs().step);
    let mut s = format!(
        "Slow creep: the step is within ±2 % at {t2} but within ±0.1 % only at {t01}; its \
         slowest mode decays at {} 1/s",
        sig(sigma, 3)
    );
    if let Some(c) = cat {
        let (c2, c01) = times(&c.m.loop_channels.step);
        s += &format!(
            " (the catalog loop: {c2} and {c01}, slowest mode {} 1/s)",
            sig(slowest_decay_per_s(c), 3)
        );
    }
    if !bounds.is_empty() {
        s += &format!("; the loop sits on its search bound {}", bounds.join(", "));
    }
    s += ". Bound it with `settling_time_s` and `settling_band_pct` in the spec.";
    Some(Block::Para(s))
}

/// The sampling of a sampled design, right under its verdict: the sampled loop's
/// stability line, C(z) with its delay, and what every figure of the report is.
fn sampling_blocks(x: &Ctx) -> Vec<Block> {
    use crate::report::sampled::{controller_z_text, direct_text, stability_line};
    let Some(sd) = &x.sampled else {
        return Vec::new();
    };
    let sm = &sd.sm;
    let mut b = vec![
        Block::Para(format!("Sampling: {}.", stability_line(sm))),
        Block::Para(format!("C(z) with its delay: `{}`.", controller_z_text(sm))),
    ];
    b.extend(direct_text(sm).map(|t| Block::Para(format!("{t}."))));
    b.push(Block::Para(format!(
        "This is the report of the sampled loop (`sampling:` of the design file): the \
             plant through a zero-order hold, the controller mapped to z, the delay; every \
             requirement, margin, channel and pole below is the sampled loop's, on the unit \
             circle up to Nyquist, {} Hz, the poles the z-poles mapped to s = ln(z)/Ts \
             (`dtg-synth verify` gives the same figures). Sections of the analog loop say \
             so.",
        sig(sm.sampling.nyquist_hz(), 6)
    )));
    b
}

/// The opening blocks: verdict, the sampling of a sampled design, worst case, catalog
/// line, a slow creep.
pub(crate) fn verdict_blocks(x: &Ctx) -> Vec<Block> {
    let mut b = vec![verdict_para(x)];
    b.extend(sampling_blocks(x));
    b.extend(recorded_worst_para(x));
    b.extend(default_box_para(x));
    b.push(catalog_para(x));
    b.extend(creep_para(x));
    b
}
