//! The tables of the stability sections: closed-loop poles and every margin crossing.

use super::Ctx;
use crate::report::cells::value_or_none;
use crate::report::doc::Block;
use crate::util::fmt::{fixed, sig};
use crate::verify::{Margins, Metrics};

pub(crate) fn poles_table(m: &Metrics) -> Block {
    Block::Table {
        head: vec![
            "#".into(),
            "re, 1/s".into(),
            "im, rad/s".into(),
            "frequency |p|/2π, Hz".into(),
            "damping -Re p/|p|".into(),
            "".into(),
        ],
        right: vec![true, true, true, true, true, false],
        rows: m
            .poles
            .iter()
            .enumerate()
            .map(|(i, p)| {
                vec![
                    format!("{}", i + 1),
                    sig(p.re, 5),
                    sig(p.im, 5),
                    sig(p.freq_hz, 5),
                    fixed(p.damping, 4),
                    if p.re >= 0.0 {
                        "**unstable**".into()
                    } else if p.damping < 0.1 {
                        "lightly damped".into()
                    } else {
                        String::new()
                    },
                ]
            })
            .collect(),
    }
}

/// The closed-loop z-poles of a sampled loop: |z| and the oscillation frequency.
fn z_poles_table(z: &[crate::verify::sampled::ZPole]) -> Block {
    Block::Table {
        head: vec![
            "#".into(),
            "re z".into(),
            "im z".into(),
            "|z|".into(),
            "frequency |arg z|/(2π Ts), Hz".into(),
            "".into(),
        ],
        right: vec![true, true, true, true, true, false],
        rows: z
            .iter()
            .enumerate()
            .map(|(i, p)| {
                vec![
                    format!("{}", i + 1),
                    sig(p.re, 6),
                    sig(p.im, 6),
                    sig(p.magnitude, 6),
                    sig(p.freq_hz, 5),
                    if p.magnitude >= 1.0 {
                        "**unstable**".into()
                    } else {
                        String::new()
                    },
                ]
            })
            .collect(),
    }
}

/// Every crossing of L_x with its margin, phase margins unsigned (distance to -180°)
/// and the crossings the nutation resonance of `g` adds named as such.
pub(crate) fn crossings_table(mg: &Margins, g: &crate::model::Gyro) -> Block {
    use crate::report::crossing::{gain_crossing_name, pm_unsigned_deg};
    let mut rows = Vec::new();
    let first = mg
        .gain_crossings
        .iter()
        .map(|c| c.freq_hz)
        .fold(f64::INFINITY, f64::min);
    for c in &mg.gain_crossings {
        let min = mg.phase_margin_hz == Some(c.freq_hz);
        rows.push(vec![
            format!("{} (|L_x| = 1)", gain_crossing_name(g, c.freq_hz, first)),
            sig(c.freq_hz, 6),
            format!(
                "phase margin {} deg",
                fixed(pm_unsigned_deg(c.phase_margin_deg), 2)
            ),
            if min { "minimum".into() } else { String::new() },
        ]);
    }
    for c in &mg.phase_crossings {
        let min = mg.gain_margin_hz == Some(c.freq_hz);
        rows.push(vec![
            "phase crossover (arg L_x = 180°)".into(),
            sig(c.freq_hz, 6),
            format!("gain margin {} dB", fixed(c.gain_margin_db, 2)),
            if min { "minimum".into() } else { String::new() },
        ]);
    }
    Block::Table {
        head: vec![
            "crossing".into(),
            "frequency, Hz".into(),
            "margin there".into(),
            "".into(),
        ],
        right: vec![false, true, false, false],
        rows,
    }
}

/// The closed-loop poles and the stability margins.
/// The stability margins and robustness sections, and the closed-loop poles section
/// (for the appendix).
pub(crate) fn stability_section(x: &Ctx) -> (Vec<Block>, Vec<Block>) {
    let v = &x.v;
    let cat = &x.cat;
    let mut poles: Vec<Block> = Vec::new();
    poles.push(Block::Heading(2, "Closed-loop poles".into()));
    let max_re =
        v.m.poles
            .iter()
            .map(|p| p.re)
            .fold(f64::NEG_INFINITY, f64::max);
    let least =
        v.m.poles
            .iter()
            .min_by(|a, b| a.damping.total_cmp(&b.damping));
    let what = if x.sampled.is_some() {
        "Closed-loop z-poles of the sampled loop mapped to s = ln(z)/Ts (a pole at z = 0 \
         left out; the z-poles follow)"
    } else {
        "Roots of the characteristic polynomial A²s⁴D_Q² + (H s D_Q + N_Q)²"
    };
    poles.push(Block::Para(format!(
        "{what}: {} ({} poles, max Re p = {} 1/s{}).",
        if v.m.stable {
            "**stable**, all in the open left half-plane"
        } else {
            "**UNSTABLE**"
        },
        v.m.poles.len(),
        sig(max_re, 5),
        least
            .map(|p| format!(
                "; least damped ζ = {} at {} Hz",
                fixed(p.damping, 4),
                sig(p.freq_hz, 5)
            ))
            .unwrap_or_default()
    )));
    poles.push(poles_table(&v.m));
    if let Some(sd) = &x.sampled {
        poles.push(z_poles_table(&sd.sm.z_poles));
    }
    let mut b: Vec<Block> = vec![Block::Heading(2, "Stability margins".into())];
    let lx = match &x.sampled {
        Some(sd) => format!(
            "L_x(e^(jωTs)) of the sampled loop (the plant through the hold, C(z) z^-{}), \
             0 < ω <= Nyquist",
            sd.sm.sampling.delay_samples
        ),
        None => "L_x(s) = Q (Q + H s)/(A² s⁴ + H s (Q + H s)), ω > 0".into(),
    };
    b.push(Block::Para(format!(
        "Loop-at-a-time (classical; what a bench measures by breaking one channel while the \
         other stays closed), {lx}. Every crossing counts; the margin is the minimum. A \
         phase margin is the distance of arg L_x to -180° (mod 360°), unsigned; a nutation \
         re-crossing is a gain crossover the nutation resonance adds near H/(2πA)."
    )));
    b.push(crossings_table(&v.m.loop_at_a_time, &x.design.gyro));
    let mg = |m: &Margins| {
        format!(
            "gain {} dB, phase {} deg",
            value_or_none(m.gain_margin_db),
            value_or_none(m.phase_margin_deg)
        )
    };
    let mut items = vec![
        format!("loop-at-a-time: {}", mg(&v.m.loop_at_a_time)),
        format!(
            "simultaneous (the same gain/phase change in both channels; complex loop \
             {} over both frequency halves): {}",
            if x.sampled.is_some() {
                "of the sampled 2×2 loop"
            } else {
                "L = Q/(s (H + j A s))"
            },
            mg(&v.m.simultaneous)
        ),
    ];
    if let Some(c) = &cat {
        items.push(format!(
            "catalog loop: loop-at-a-time {}; simultaneous {}",
            mg(&c.m.loop_at_a_time),
            mg(&c.m.simultaneous)
        ));
    }
    b.push(Block::List(items));
    b.push(Block::Heading(2, "Robustness of the 2×2 loop".into()));
    b.push(Block::Para(
        "Both channels perturbed at once: S = (I + L)⁻¹ and T = L (I + L)⁻¹ of the real 2×2 \
         loop, σ_max over frequency (from the complex loop at +ω and −ω, which are its two \
         singular values); balanced disk margin α = 1/max σ_max((S − T)/2), gain margin \
         20 log10((2 + α)/(2 − α)), phase margin 2 atan(α/2)."
            .into(),
    ));
    b.push(robustness_table(&v.m, cat.as_ref().map(|c| &c.m)));
    (b, poles)
}

/// This design's robustness figures, beside the catalog loop's where there is one.
fn robustness_table(m: &crate::verify::Metrics, cat: Option<&crate::verify::Metrics>) -> Block {
    let rows = crate::report::cells::robustness_rows(m);
    let cat_rows = cat.map(crate::report::cells::robustness_rows);
    let mut head = vec!["figure".to_string(), "this design".to_string()];
    if cat_rows.is_some() {
        head.push("catalog loop".to_string());
    }
    let body = rows
        .into_iter()
        .enumerate()
        .map(|(i, (label, value))| {
            let mut r = vec![label, value];
            if let Some(c) = &cat_rows {
                r.push(c[i].1.clone());
            }
            r
        })
        .collect();
    let right = (0..head.len()).map(|i| i > 0).collect();
    Block::Table {
        head,
        right,
        rows: body,
    }
}
