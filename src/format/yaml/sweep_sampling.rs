//! `sampling:` of a sweep file: `rate_hz`, `delay_samples` and `prewarp_hz` each one
//! number, a list or a range `{from, to, steps[, log]}`, `discretization` one name or a
//! list; the product of the keys is a list of samplings, each checked by the rules of a
//! spec's `sampling:` (`super::sampling`), and against each requirement combination (the
//! Nyquist frequency above the required bandwidth and the cross-error frequencies).

use super::ctx::{is_none, Ctx, Table, R};
use super::sampling::sampling;
use super::sweep::{nonempty_list, sweep_values};
use super::sweep_points::{combo_at, combos, describe_combo, element_error, mapping_of, Axis};
use crate::spec::sampling::{Sampling, KEYS};
use crate::spec::{cross_report_freqs, Requirement, Requirements};
use serde_yaml::Value;

/// The manifest's name of the axis of sampling key `key`.
pub(super) fn axis_name(key: &str) -> String {
    format!("sampling.{key}")
}

/// The sampling axes of a sweep and their product.
pub(super) struct SamplingAxes {
    pub(super) path: Vec<String>,
    /// The keys given, in `KEYS` order, with their values.
    pub(super) axes: Vec<Axis>,
    /// Every combination of the axes, in product order (the last key fastest), once
    /// [`SamplingAxes::expand`] has built them.
    pub(super) samplings: Vec<Sampling>,
}

impl SamplingAxes {
    /// The manifest's axes of `sa` (none without `sampling:`), in product order.
    pub(super) fn dims(sa: Option<&SamplingAxes>) -> Vec<(String, usize)> {
        sa.map_or(&[][..], |sa| &sa.axes)
            .iter()
            .map(|(k, v)| (axis_name(k), v.len()))
            .collect()
    }

    /// The samplings of a spec's index digit (`[None]` without `sampling:`).
    pub(super) fn samplings_of(sa: Option<&SamplingAxes>) -> Vec<Option<Sampling>> {
        match sa {
            Some(sa) => sa.samplings.iter().copied().map(Some).collect(),
            None => vec![None],
        }
    }

    /// The numeric axes (all but `discretization`), named `sampling.<key>`: what a
    /// feasibility map can plot.
    pub(super) fn numeric_axes(sa: Option<&SamplingAxes>) -> Vec<Axis> {
        sa.map_or(&[][..], |sa| &sa.axes)
            .iter()
            .filter(|(k, _)| k != "discretization")
            .map(|(k, v)| (axis_name(k), v.clone()))
            .collect()
    }

    /// Every sampling checked against requirement combination `r` of `req_axes` (`req`):
    /// the Nyquist frequency above its bandwidth, its cross-error frequencies and the top
    /// of its cross-error band.
    pub(super) fn check_with(
        &self,
        ctx: &Ctx,
        req: &Requirements,
        req_axes: &[Axis],
        r: usize,
    ) -> R<()> {
        let with = match combos(req_axes) {
            1 => String::new(),
            _ => describe_combo(&combo_at(req_axes, r)),
        };
        let bw = req.limit(Requirement::BandwidthHz);
        let freqs = cross_report_freqs(req);
        for (k, s) in self.samplings.iter().enumerate() {
            let combo = describe_combo(&combo_at(&self.axes, k));
            let sep = if with.is_empty() { "" } else { ", " };
            if let Err((key, e)) = s.check(bw, &freqs) {
                let mut p = self.path.clone();
                p.push(key.to_string());
                return Err(ctx.at(&p, format!("with {combo}{sep}{with}: {e}")));
            }
            if let Err(e) = crate::spec::check_band_below_nyquist(req, s) {
                let p = [
                    "requirements".to_string(),
                    "cross_error_band_hz".to_string(),
                ];
                return Err(ctx.at(&p, format!("with {combo}{sep}{with}: {e}")));
            }
        }
        Ok(())
    }
}

/// `sampling:` of a sweep file (`top`: its top level): its axes, each value checked
/// alone; None without `sampling:`.
pub(super) fn sweep_sampling(ctx: &Ctx, top: &Table) -> R<Option<SamplingAxes>> {
    let Some(v) = top.get("sampling") else {
        return Ok(None);
    };
    let path = top.path_of("sampling");
    let t = ctx.table(v, path.clone(), KEYS, &[])?;
    ctx.require(&t, "rate_hz")?;
    let mut axes: Vec<Axis> = Vec::new();
    for key in KEYS {
        let Some(x) = t.get(key) else { continue };
        let p = t.path_of(key);
        let vals: Vec<Option<Value>> = if *key == "discretization" {
            nonempty_list(ctx, x, &p)?.into_iter().map(Some).collect()
        } else {
            sweep_values(ctx, x, &p, false)?
        };
        let n = vals.len();
        for (i, val) in vals.iter().enumerate() {
            if val.as_ref().is_none_or(is_none) {
                let e = ctx.at(
                    &p,
                    "`none` is not a sampling value (an analog loop is a sweep without \
                     `sampling:`)",
                );
                return Err(element_error(e, i, n));
            }
        }
        // Each rate and each delay alone (a delay with the first rate), by a spec's rules.
        if matches!(*key, "rate_hz" | "delay_samples") {
            for (i, val) in vals.iter().enumerate() {
                let mut combo = vec![(key.to_string(), val.clone())];
                if let Some((_, rates)) = axes.first() {
                    combo.push(("rate_hz".to_string(), rates[0].clone()));
                }
                sampling(ctx, &mapping_of(&combo), path.clone())
                    .map_err(|e| element_error(e, i, n))?;
            }
        }
        axes.push((key.to_string(), vals));
    }
    Ok(Some(SamplingAxes {
        path,
        axes,
        samplings: Vec::new(),
    }))
}

impl SamplingAxes {
    /// Build and check every combination (once the sweep's size is known to be within
    /// its limit), and refuse a tolerance box among `tolerances` (not judged on a sampled
    /// loop yet) and a compensator among `comp_values` (at `comp_path`) with a sampling
    /// whose loop it is not designed on (`matched`).
    pub(super) fn expand(
        &mut self,
        ctx: &Ctx,
        comp_values: &[Value],
        comp_path: &[String],
        tolerances: &[Option<crate::spec::Tolerances>],
    ) -> R<()> {
        if let Some(i) = tolerances.iter().position(Option::is_some) {
            let e = ctx.at(
                &["tolerances".to_string()],
                "with sampling: a tolerance box is not yet searched on a sampled loop \
                 (remove `tolerances:` or `sampling:`)",
            );
            return Err(element_error(e, i, tolerances.len()));
        }
        let n = combos(&self.axes);
        self.samplings = (0..n)
            .map(|k| {
                let combo = combo_at(&self.axes, k);
                sampling(ctx, &mapping_of(&combo), self.path.clone()).map_err(|mut e| {
                    if n > 1 {
                        e.message = format!("with {}: {}", describe_combo(&combo), e.message);
                    }
                    e
                })
            })
            .collect::<R<Vec<Sampling>>>()?;
        if let Some(i) = comp_values.iter().position(|v| !is_none(v)) {
            let refused = self
                .samplings
                .iter()
                .find_map(|s| crate::verify::sampled::not_synthesized(true, s.discretization));
            if let Some(why) = refused {
                let e = ctx.at(comp_path, format!("with sampling: {why}"));
                return Err(element_error(e, i, comp_values.len()));
            }
        }
        Ok(())
    }
}
