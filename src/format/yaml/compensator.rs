//! A design file's compensator C(s): proper, with a strictly Hurwitz denominator.

use super::ctx::{checked_number, describe, fmt_num, is_none, ranges, Ctx, Rule, R};
use crate::model::Compensator;
use crate::util::poly::Poly;
use num_complex::Complex64;
use serde_yaml::Value;

const COMPENSATOR_KEYS: &[&str] = &["num", "den"];

pub(super) fn compensator(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<Option<Compensator>> {
    compensator_with(ctx, v, path, &[])
}

/// [`compensator`] of a mapping that may hold the keys `ignored` beside `num` and `den`
/// (a unit file's notes); the same checks and limits.
pub(super) fn compensator_with(
    ctx: &Ctx,
    v: &Value,
    path: Vec<String>,
    ignored: &[&str],
) -> R<Option<Compensator>> {
    if is_none(v) {
        return Ok(None);
    }
    if !matches!(v, Value::Mapping(_)) {
        return Err(ctx.at(
            &path,
            format!(
                "expected a mapping {{num: [...], den: [...]}} or `none`, found {}",
                describe(v)
            ),
        ));
    }
    let t = ctx.table(v, path, COMPENSATOR_KEYS, ignored)?;
    let num_path = t.path_of("num");
    let den_path = t.path_of("den");
    let num = coefficients(ctx, ctx.require(&t, "num")?, &num_path)?;
    let den = coefficients(ctx, ctx.require(&t, "den")?, &den_path)?;
    for (c, p) in [(&num, &num_path), (&den, &den_path)] {
        check_coefficient_range(ctx, c, p, "C(s)")?;
    }

    let den_trim = strip_leading_zeros(&den);
    if den_trim.is_empty() {
        return Err(ctx.at(&den_path, "denominator is identically zero"));
    }
    if den_trim.len() > MAX_COMPENSATOR_DEGREE + 1 {
        return Err(ctx.at(
            &den_path,
            format!(
                "denominator degree {} is too high (at most {MAX_COMPENSATOR_DEGREE})",
                den_trim.len() - 1
            ),
        ));
    }
    let num_trim = strip_leading_zeros(&num);
    let deg_num = num_trim.len().saturating_sub(1);
    let deg_den = den_trim.len() - 1;
    if deg_num > deg_den {
        return Err(ctx.at(
            &num_path,
            format!(
                "improper compensator: numerator degree {deg_num} > denominator degree \
                 {deg_den} (C(s) must be proper)"
            ),
        ));
    }
    if let Err(e) = check_hurwitz(den_trim) {
        return Err(ctx.at(&den_path, e.to_string()));
    }
    Ok(Some(Compensator { num, den }))
}

/// Every nonzero coefficient of a list of `tf` (`C(s)`, `Q(s)`) in
/// [`ranges::COEFFICIENT`] in magnitude.
pub(super) fn check_coefficient_range(ctx: &Ctx, c: &[f64], path: &[String], tf: &str) -> R<()> {
    let r = ranges::COEFFICIENT;
    match c
        .iter()
        .enumerate()
        .find(|(_, x)| **x != 0.0 && !(r.lo..=r.hi).contains(&x.abs()))
    {
        Some((i, &x)) => Err(ctx.at(
            path,
            format!(
                "element {}: a nonzero coefficient must be in [{}, {}] in magnitude, found \
                 {} (rescale {tf}: num and den may be multiplied by one factor)",
                i + 1,
                fmt_num(r.lo),
                fmt_num(r.hi),
                fmt_num(x)
            ),
        )),
        None => Ok(()),
    }
}

/// Highest degree of a design file's compensator (the synthesis designs up to 4); its
/// `num` and `den` lists hold at most one coefficient more.
pub(super) const MAX_COMPENSATOR_DEGREE: usize = 32;

pub(super) fn strip_leading_zeros(c: &[f64]) -> &[f64] {
    let first = c.iter().position(|&x| x != 0.0).unwrap_or(c.len());
    &c[first..]
}

/// Why a compensator's denominator is not strictly Hurwitz.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum HurwitzError {
    /// A computed root with re >= 0, 1/s.
    UnstableRoot(Complex64),
    /// The coefficients (descending powers) change sign: some root has re >= 0, though the
    /// nearest computed one does not show it.
    SignChange {
        coefficients: Vec<f64>,
        nearest_root: Complex64,
    },
    /// The coefficients span too many decades for the root finder.
    TooBadlyScaled,
}

/// A root as the messages print it: `re` or `re ± |im|j`.
fn fmt_root(z: Complex64) -> String {
    if z.im == 0.0 {
        fmt_num(z.re)
    } else {
        format!("{} ± {}j", fmt_num(z.re), fmt_num(z.im.abs()))
    }
}

impl std::fmt::Display for HurwitzError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            HurwitzError::UnstableRoot(z) => write!(
                f,
                "unstable compensator: denominator root at s = {} (1/s)",
                fmt_root(*z)
            ),
            HurwitzError::SignChange {
                coefficients,
                nearest_root,
            } => write!(
                f,
                "unstable compensator: denominator coefficients {coefficients:?} change sign, \
                 so it has a root with re >= 0 (nearest computed root s = {} 1/s)",
                fmt_root(*nearest_root)
            ),
            HurwitzError::TooBadlyScaled => f.write_str(
                "denominator coefficients span too many decades to compute its roots; rescale \
                 C(s)",
            ),
        }
    }
}

impl std::error::Error for HurwitzError {}

/// Strict Hurwitz test of a polynomial given in descending powers, with a nonzero leading
/// coefficient. Degree 0 is fine.
pub(super) fn check_hurwitz(desc: &[f64]) -> Result<(), HurwitzError> {
    let n = desc.len().saturating_sub(1);
    if n == 0 {
        return Ok(());
    }
    let lead = desc[0];
    // Monic form: the roots are unchanged; every coefficient must stay finite.
    let monic: Vec<f64> = desc.iter().map(|&c| c / lead).collect();
    if monic[n] == 0.0 {
        return Err(HurwitzError::UnstableRoot(Complex64::new(0.0, 0.0)));
    }
    // Check that the root finder's rescaling (s = c·σ) stays finite.
    let scale = monic[n].abs().powf(1.0 / n as f64);
    if !monic.iter().all(|c| c.is_finite()) || !scale.is_finite() || scale == 0.0 {
        return Err(HurwitzError::TooBadlyScaled);
    }
    for (i, &c) in monic.iter().enumerate() {
        // monic[i] multiplies s^(n-i); scaled coefficient c · scale^(-i).
        if !(c * scale.powi(-(i as i32))).is_finite() {
            return Err(HurwitzError::TooBadlyScaled);
        }
    }
    let roots = Poly::from_descending(&monic).roots();
    if roots.len() != n || roots.iter().any(|z| !z.re.is_finite() || !z.im.is_finite()) {
        return Err(HurwitzError::TooBadlyScaled);
    }
    // All coefficients of a Hurwitz polynomial have the leading coefficient's sign
    // (necessary condition, exact): catches marginal cases that rounding might hide.
    let coeffs_ok = monic.iter().all(|&c| c > 0.0);
    let worst = roots
        .iter()
        .copied()
        .fold(None, |acc: Option<Complex64>, z| match acc {
            Some(w) if w.re >= z.re => Some(w),
            _ => Some(z),
        });
    match worst {
        Some(w) if w.re >= 0.0 => Err(HurwitzError::UnstableRoot(w)),
        Some(w) if !coeffs_ok => Err(HurwitzError::SignChange {
            coefficients: desc.to_vec(),
            nearest_root: w,
        }),
        _ => Ok(()),
    }
}

pub(super) fn coefficients(ctx: &Ctx, v: &Value, path: &[String]) -> R<Vec<f64>> {
    let seq = match v {
        Value::Sequence(s) => s,
        other => {
            return Err(ctx.at(
                path,
                format!(
                    "expected a list of coefficients in descending powers of s, found {}",
                    describe(other)
                ),
            ))
        }
    };
    if seq.is_empty() {
        return Err(ctx.at(path, "expected a non-empty list of coefficients, found []"));
    }
    // Before any work per coefficient (and long before the roots of the denominator).
    if seq.len() > MAX_COMPENSATOR_DEGREE + 1 {
        return Err(ctx.at(
            path,
            format!(
                "too many coefficients: {} (the degree is at most {MAX_COMPENSATOR_DEGREE}: at \
                 most {} coefficients, leading zeros included)",
                seq.len(),
                MAX_COMPENSATOR_DEGREE + 1
            ),
        ));
    }
    seq.iter()
        .enumerate()
        .map(|(i, x)| {
            checked_number(x, Rule::Finite)
                .map_err(|m| ctx.at(path, format!("element {}: {m}", i + 1)))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hurwitz() {
        assert!(check_hurwitz(&[1.0]).is_ok());
        assert!(check_hurwitz(&[5.3e-4, 1.0]).is_ok());
        assert!(check_hurwitz(&[1.0, 2.0, 1.0]).is_ok());
        assert!(check_hurwitz(&[1.0, -1.0]).is_err());
        assert!(check_hurwitz(&[1.0, 0.0, 1.0]).is_err());
        assert!(check_hurwitz(&[1.0, 1.0, 0.0]).is_err());
        assert!(check_hurwitz(&[1e-300, 1e300]).is_err());
    }
}
