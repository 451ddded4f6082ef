//! The traces of the design report's figures: the design (compensated and loop alone)
//! and the catalog loop of its gyro.

use super::{Ctx, Sampled};
use crate::report::doc::Block;
use crate::report::figures::FigureError;
use crate::report::figures::Role;
use crate::report::svg_set::{figure_blocks_owned, figures};
use crate::report::verified::Verified;
use crate::util::fmt::sig_trimmed;

pub(crate) fn traces_of<'a>(
    main: &'a Verified,
    label: &str,
    other: Option<(&'a Verified, &str)>,
) -> Vec<crate::report::figures::Trace<'a>> {
    use crate::report::figures::Trace;
    let mut t = Vec::new();
    match &main.comp {
        Some(c) => {
            t.push(Trace {
                label: format!("{label}, compensated outputs"),
                role: Role::Design,
                rs: &main.rs,
                comp: Some(c),
            });
            t.push(Trace {
                label: format!("{label}, loop alone"),
                role: Role::LoopAlone,
                rs: &main.rs,
                comp: None,
            });
        }
        None => t.push(Trace {
            label: label.to_string(),
            role: Role::Design,
            rs: &main.rs,
            comp: None,
        }),
    }
    if let Some((o, l)) = other {
        t.push(Trace {
            label: l.to_string(),
            role: Role::Catalog,
            rs: &o.rs,
            comp: o.comp.as_ref(),
        });
    }
    t
}

/// The verifier's step metrics of each of `traces` (of the design `v`, compensated or
/// its loop alone, or of the catalog loop `cat`), and one with no settling time after
/// them when the design is unstable.
fn trace_steps(
    traces: &[crate::report::figures::Trace],
    v: &Verified,
    cat: Option<&Verified>,
) -> Vec<crate::verify::StepMetrics> {
    let mut steps: Vec<crate::verify::StepMetrics> = traces
        .iter()
        .map(|t| match t.role {
            Role::Catalog => cat
                .map(|c| c.m.outputs().step)
                .unwrap_or_else(|| crate::verify::StepMetrics::unstable(f64::NAN)),
            Role::LoopAlone => v.m.loop_channels.step,
            _ => v.m.outputs().step,
        })
        .collect();
    if !v.m.stable {
        steps.push(crate::verify::StepMetrics::unstable(f64::NAN));
    }
    steps
}

/// The figures section, its blocks holding the SVGs
/// ([`crate::report::svg_set::take_figures`] gives the files).
pub(crate) fn figure_section(x: &Ctx) -> Result<Vec<Block>, FigureError> {
    if let Some(sd) = &x.sampled {
        return sampled_figure_section(x, sd);
    }
    let design = x.design;
    let v = &x.v;
    let cat = &x.cat;
    let cat_same = x.cat_same;
    let req = &x.v.req;
    let mut b: Vec<Block> = Vec::new();
    b.push(Block::Heading(2, "Figures".into()));
    let label = "this design";
    let traces = traces_of(
        v,
        label,
        cat.as_ref()
            .filter(|_| !cat_same)
            .map(|c| (c, "catalog loop (Table 1)")),
    );
    let steps = trace_steps(&traces, v, cat.as_ref());
    let mut decay: Vec<f64> = vec![v.m.robustness.min_decay_rate_per_s];
    decay.extend(cat.as_ref().map(|c| c.m.robustness.min_decay_rate_per_s));
    // the verifier's robustness of the design's loop and the catalog loop
    let mut robustness = vec![(0, &v.m.robustness)];
    if let (Some(c), Some(i)) = (cat, traces.iter().position(|t| t.role == Role::Catalog)) {
        robustness.push((i, &c.m.robustness));
    }
    let figs = figures(
        &traces,
        &[(0, &v.m.loop_at_a_time)],
        Some(req),
        &steps,
        &decay,
        &robustness,
    )?;
    let beside = if traces.len() > 1 + usize::from(design.compensator.is_some()) {
        " beside the catalog loop of the same gyro"
    } else {
        ""
    };
    let captions = [
        format!(
            "Closed-loop Bode plot of the main channel w_x,meas/w_x (solid) and the cross \
             channel w_y,meas/w_x (dashed){beside}{}, phase unwrapped along frequency; the \
             requirements in red: minimum bandwidth (the main channel stays out of the shade \
             below -3 dB), peak limit, cross-error limit as a cross magnitude.",
            if design.compensator.is_some() {
                "; compensated outputs and the loop alone"
            } else {
                ""
            }
        ),
        format!(
            "Open loop, loop at a time: gain and phase of L_x (the phase wrapped into \
             (-360°, 0], with the 0 dB and -180° references){beside}, like MATLAB `margin`: \
             at every gain crossover a drop line and the phase margin as a segment from \
             -180°, at every phase crossover the gain margin as a segment from 0 dB (the \
             verifier's crossings; filled marks set the minimum margins, given in the title)."
        ),
        "Nyquist plot of the loop-at-a-time loop L_x = Q (Q + H s)/(A² s⁴ + H s (Q + H s)) in \
         a log-polar view (radius 1 + dB/40: the unit circle is 0 dB, the origin -40 dB; the \
         phase is true, so -1 stays at -1), with every gain crossover (circle) and phase \
         crossover (square) numbered and listed with its margin."
            .into(),
        format!(
            "Cross-channel error |w_y,meas/w_x| in % of the input rate, from below the requirement band to past the nutation \
             frequency (both axes logarithmic), with the \
             requirement in red{beside}."
        ),
        format!(
            "Main-channel response to a unit step of w_x (exact-discretization simulation of \
             eq. 1), with the ±2 % settling band, the overshoot and the verifier's settling \
             times to ±2 % and ±0.1 % marked, the whole horizon with the ±0.1 % band, and \
             the cross channel w_y,meas for the same step{beside}{}.",
            if design.compensator.is_some() {
                " (compensated outputs beside the loop alone: what the compensator does)"
            } else {
                ""
            }
        ),
        "Nichols chart of the loop-at-a-time loop L_x: gain (dB) against phase (wrapped into \
         [-360°, 0°)), with the critical point (-180°, 0 dB), the M-circles |L_x/(1 + L_x)| = \
         0.5, 1, 3 and 6 dB, decade frequencies along the curve and the same numbered \
         crossovers as the Nyquist plot."
            .into(),
        format!(
            "σ_max of the 2×2 output sensitivity S (solid), complementary sensitivity T \
             (dashed) and (S − T)/2 (thin, its peak is 1/α){beside}, with the verifier's peaks \
             marked, the peak requirements in red when stated and the balanced disk margins \
             listed under the chart."
        ),
    ];
    b.extend(figure_blocks_owned(figs, &captions));

    Ok(b)
}

/// The figures section of a sampled design: the sampled loop beside the analog one, its
/// frequency axis ending at Nyquist; the analog loop's own figures are not drawn.
fn sampled_figure_section(x: &Ctx, sd: &Sampled) -> Result<Vec<Block>, FigureError> {
    use crate::report::figures::{sampled_svg, SampledFigure};
    let s = &sd.sm.sampling;
    let svg = sampled_svg(&SampledFigure {
        l: &sd.sampled_loop,
        analog: &sd.analog_margins,
        sampled: &sd.sm.metrics.loop_at_a_time,
        sampling_text: crate::report::sampled::sampling_text(s),
        req: Some(&x.v.req),
    })?;
    let nyq = sig_trimmed(s.nyquist_hz(), 6);
    Ok(vec![
        Block::Heading(2, "Figures".into()),
        Block::Para(format!(
            "The figures of the analog loop (Bode, margin, Nyquist, cross error, step, \
             Nichols, sensitivity) are not drawn for a sampled design: they show the loop \
             without its hold and delay, and their frequency axes run past the Nyquist \
             frequency, {nyq} Hz. `dtg-synth report` of the design without `sampling:` \
             draws them for the analog loop."
        )),
        Block::Figure {
            file: SAMPLED_SVG.into(),
            caption: format!(
                "Open loop, loop at a time: gain and phase of L_x of the sampled loop \
                 ({}; solid, blue) and of the analog loop (dashed, green), the phase \
                 wrapped into (-360°, 0], up to the Nyquist frequency {nyq} Hz (the \
                 vertical line, the end of the axis): the sampled loop's L_x is the \
                 response its margins are taken on. At every gain crossover a drop line \
                 and the phase margin as a segment from -180°, at every phase crossover \
                 the gain margin as a segment from 0 dB (the verifier's crossings of each \
                 loop; filled marks set the minimum margins, given in the title).",
                crate::report::sampled::sampling_text(s)
            ),
            svg,
        },
    ])
}

/// The figure file of a sampled design's report.
pub(crate) const SAMPLED_SVG: &str = crate::report::svg_set::SAMPLED_FIGURE_FILES[0];
