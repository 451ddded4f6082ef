//! Continuous-to-discrete maps of a controller: Tustin (bilinear), Tustin with prewarping,
//! zero-order hold and matched pole-zero. Each gives N(z)/D(z) in descending powers of z.
//! `direct` is no map: its C(z) is searched itself (`model::controller::ControllerZ`).

use super::{LtiError, StateSpace, TransferFunction};
use crate::util::poly::Poly;
use num_complex::Complex64;
use std::f64::consts::PI;

/// How a continuous controller becomes a difference equation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Discretization {
    /// s = (2/Ts)(z − 1)/(z + 1).
    Tustin,
    /// s = (ω_p / tan(ω_p Ts/2))(z − 1)/(z + 1): exact at ω_p = 2π·`prewarp_hz`.
    TustinPrewarp { prewarp_hz: f64 },
    /// The exact zero-order-hold equivalent of the controller (a staircase input).
    Zoh,
    /// Poles and zeros mapped by z = e^(s Ts), every zero at s = ∞ to z = −1, the gain
    /// matched at s = 0 (after removing the poles and zeros at the origin, with a factor
    /// Ts/(z − 1) for each integrator: an integrator keeps its gain).
    Matched,
    /// No map: the discrete coefficients of the structure are searched on the sampled loop
    /// and the design gives C(z) itself (`controller_z`).
    Direct,
}

impl Discretization {
    /// The names in spec and design files, in the order messages list them.
    pub const NAMES: [&'static str; 5] = ["tustin", "tustin_prewarp", "zoh", "matched", "direct"];

    /// The name in spec and design files.
    pub fn name(&self) -> &'static str {
        match self {
            Discretization::Tustin => "tustin",
            Discretization::TustinPrewarp { .. } => "tustin_prewarp",
            Discretization::Zoh => "zoh",
            Discretization::Matched => "matched",
            Discretization::Direct => "direct",
        }
    }

    /// The map is linear in the system it maps (the map of a sum of systems of one
    /// denominator is the sum of their maps): Tustin, prewarped Tustin and the ZOH; the
    /// matched map places the zeros, which move with the numerator.
    pub fn is_linear(&self) -> bool {
        !matches!(self, Discretization::Matched)
    }

    /// The prewarp frequency, Hz, of `tustin_prewarp`.
    pub fn prewarp_hz(&self) -> Option<f64> {
        match self {
            Discretization::TustinPrewarp { prewarp_hz } => Some(*prewarp_hz),
            _ => None,
        }
    }
}

/// N(s)/D(s) under s = c (z − 1)/(z + 1): both multiplied by (z + 1)^n, n the larger
/// degree, so the result is proper with degree n.
pub fn bilinear(num: &Poly, den: &Poly, c: f64, sample_period_s: f64) -> TransferFunction {
    let n = num.degree().max(den.degree());
    let map = |p: &Poly| {
        let zm1 = Poly::from_descending(&[c, -c]);
        let zp1 = Poly::from_descending(&[1.0, 1.0]);
        let mut acc = Poly::from_ascending(&[0.0]);
        for (i, &a) in p.ascending().iter().enumerate() {
            let mut term = Poly::from_ascending(&[a]);
            for _ in 0..i {
                term = term.mul(&zm1);
            }
            for _ in i..n {
                term = term.mul(&zp1);
            }
            acc = acc.add(&term);
        }
        acc
    };
    normalized(map(num), map(den), sample_period_s)
}

/// The Tustin constant c of s = c (z − 1)/(z + 1): 2/Ts, or ω_p/tan(ω_p Ts/2) prewarped.
pub fn tustin_constant(method: Discretization, sample_period_s: f64) -> f64 {
    match method {
        Discretization::TustinPrewarp { prewarp_hz } => {
            let wp = 2.0 * PI * prewarp_hz;
            wp / (wp * sample_period_s / 2.0).tan()
        }
        _ => 2.0 / sample_period_s,
    }
}

/// The zero-order-hold equivalent of a continuous SISO realization `ss` whose poles are
/// `poles` (exact ones, e.g. from time constants): D(z) = Π (z − e^(p Ts)), and N(z) =
/// D(z)·G_d(z) interpolated at n + 1 points of the unit circle turned half a step off
/// z = 1 (an inverse DFT: perfectly conditioned), G_d from the discretized realization.
pub fn zoh(
    ss: &StateSpace,
    poles: &[Complex64],
    sample_period_s: f64,
) -> Result<TransferFunction, LtiError> {
    let d = ss.zoh(sample_period_s);
    let n = poles.len();
    if n != ss.order() {
        return Err(LtiError::Improper {
            num_degree: ss.order(),
            den_degree: n,
        });
    }
    let den = poly_of_roots(poles.iter().map(|p| (p * sample_period_s).exp()));
    let m = n + 1;
    let pts: Vec<Complex64> = (0..m)
        .map(|k| Complex64::from_polar(1.0, 2.0 * PI * (k as f64 + 0.5) / m as f64))
        .collect();
    let vals: Vec<Complex64> = pts
        .iter()
        .map(|&z| den.eval(z) * d.response_at(z))
        .collect();
    // Inverse DFT: c_j = (1/m) Σ_k v_k z_k^(−j).
    let asc: Vec<f64> = (0..m)
        .map(|j| {
            pts.iter()
                .zip(&vals)
                .map(|(z, v)| v * z.powi(-(j as i32)))
                .sum::<Complex64>()
                .re
                / m as f64
        })
        .collect::<Vec<f64>>();
    // D monic: N's coefficient of z^n is the direct term exactly (0 when strictly proper).
    let mut asc = asc;
    asc[n] = d.d[(0, 0)];
    Ok(normalized(Poly::from_ascending(&asc), den, sample_period_s))
}

/// The matched pole-zero equivalent of gain·Π(s − z)/Π(s − p) ([`Discretization::Matched`]).
pub fn matched(
    gain: f64,
    zeros: &[Complex64],
    poles: &[Complex64],
    sample_period_s: f64,
) -> TransferFunction {
    let ts = sample_period_s;
    let at_origin = |r: &Complex64| r.norm() == 0.0;
    let zz: Vec<Complex64> = zeros.iter().map(|z| (z * ts).exp()).collect();
    let zp: Vec<Complex64> = poles.iter().map(|p| (p * ts).exp()).collect();
    let infinite = poles.len().saturating_sub(zeros.len());
    let mut num = poly_of_roots(zz.iter().copied());
    for _ in 0..infinite {
        num = num.mul(&Poly::from_descending(&[1.0, 1.0]));
    }
    let den = poly_of_roots(zp.iter().copied());
    // s^m G(s) at s = 0 against ((z − 1)/Ts)^m G_d(z) at z = 1, m = #poles − #zeros at 0.
    let cont: Complex64 = zeros
        .iter()
        .filter(|r| !at_origin(r))
        .map(|z| -z)
        .product::<Complex64>()
        / poles
            .iter()
            .filter(|r| !at_origin(r))
            .map(|p| -p)
            .product::<Complex64>()
        * gain;
    let disc: Complex64 = zeros
        .iter()
        .zip(&zz)
        .filter(|(r, _)| !at_origin(r))
        .map(|(_, z)| 1.0 - z)
        .product::<Complex64>()
        * 2f64.powi(infinite as i32)
        / poles
            .iter()
            .zip(&zp)
            .filter(|(r, _)| !at_origin(r))
            .map(|(_, p)| 1.0 - p)
            .product::<Complex64>();
    let m = poles.iter().filter(|r| at_origin(r)).count() as i32
        - zeros.iter().filter(|r| at_origin(r)).count() as i32;
    let k = (cont / disc).re * ts.powi(m);
    normalized(num.scale(k), den, sample_period_s)
}

/// A discrete controller as gain·Π(z − z_i)/Π(z − p_i) with its roots given as r − 1:
/// near z = 1 (a fast sample rate puts every root there) the product of
/// (δ − (r − 1)), δ = z − 1, keeps its precision where the expanded coefficients lose it.
#[derive(Debug, Clone, PartialEq)]
pub struct ShiftedZpk {
    pub gain: f64,
    pub zeros_minus_one: Vec<Complex64>,
    pub poles_minus_one: Vec<Complex64>,
}

impl ShiftedZpk {
    /// The value at z = 1 + δ.
    pub fn eval_shifted(&self, delta: Complex64) -> Complex64 {
        let num: Complex64 = self.zeros_minus_one.iter().map(|r| delta - r).product();
        let den: Complex64 = self.poles_minus_one.iter().map(|r| delta - r).product();
        self.gain * num / den
    }
}

/// e^w − 1 without cancellation for small w.
pub fn expm1(w: Complex64) -> Complex64 {
    let (a, b) = (w.re, w.im);
    let half = (0.5 * b).sin();
    Complex64::new(a.exp_m1() * b.cos() - 2.0 * half * half, a.exp() * b.sin())
}

/// The roots (as r − 1) and gain of a continuous gain·Π(s − z)/Π(s − p) mapped to z by
/// `method`; `discrete` is its map as [`bilinear`], [`zoh`] or [`matched`] gave it (the
/// ZOH's zeros are the roots of its numerator; with `direct`, C(z) given as `discrete`,
/// every root is its own).
pub fn shifted_zpk(
    method: Discretization,
    gain: f64,
    zeros: &[Complex64],
    poles: &[Complex64],
    discrete: &TransferFunction,
    sample_period_s: f64,
) -> ShiftedZpk {
    let ts = sample_period_s;
    let infinite = poles.len().saturating_sub(zeros.len());
    let minus_two = || std::iter::repeat_n(Complex64::new(-2.0, 0.0), infinite);
    match method {
        Discretization::Tustin | Discretization::TustinPrewarp { .. } => {
            let c = tustin_constant(method, ts);
            let m1 = |r: &Complex64| 2.0 * r / (c - r);
            let g: Complex64 = zeros.iter().map(|z| c - z).product::<Complex64>()
                / poles.iter().map(|p| c - p).product::<Complex64>();
            ShiftedZpk {
                gain: gain * g.re,
                zeros_minus_one: zeros.iter().map(m1).chain(minus_two()).collect(),
                poles_minus_one: poles.iter().map(m1).collect(),
            }
        }
        Discretization::Matched => ShiftedZpk {
            gain: discrete.num().leading(),
            zeros_minus_one: zeros
                .iter()
                .map(|z| expm1(z * ts))
                .chain(minus_two())
                .collect(),
            poles_minus_one: poles.iter().map(|p| expm1(p * ts)).collect(),
        },
        Discretization::Zoh | Discretization::Direct => {
            let n = discrete.num();
            let zeros_minus_one = if n.ascending().iter().all(|&c| c == 0.0) {
                Vec::new()
            } else {
                n.roots().into_iter().map(|r| r - 1.0).collect()
            };
            ShiftedZpk {
                gain: n.leading(),
                zeros_minus_one,
                poles_minus_one: match method {
                    Discretization::Zoh => poles.iter().map(|p| expm1(p * ts)).collect(),
                    _ => discrete
                        .den()
                        .roots()
                        .into_iter()
                        .map(|r| r - 1.0)
                        .collect(),
                },
            }
        }
    }
}

/// Π (z − r) of roots closed under conjugation: the real parts of the complex product.
pub fn poly_of_roots(roots: impl IntoIterator<Item = Complex64>) -> Poly {
    let mut c = vec![Complex64::new(1.0, 0.0)];
    for r in roots {
        let mut next = vec![Complex64::new(0.0, 0.0); c.len() + 1];
        for (i, &a) in c.iter().enumerate() {
            next[i + 1] += a;
            next[i] -= a * r;
        }
        c = next;
    }
    Poly::from_ascending(&c.iter().map(|x| x.re).collect::<Vec<_>>())
}

/// N/D with D monic (its leading coefficient 1), sampled every `sample_period_s`.
fn normalized(num: Poly, den: Poly, sample_period_s: f64) -> TransferFunction {
    let lead = den.leading();
    TransferFunction::discrete(
        num.scale(1.0 / lead),
        den.scale(1.0 / lead),
        sample_period_s,
    )
}
