//! Second, independent methods for every number the verifier (src/analysis.rs) prints:
//!
//! 5. loop-at-a-time crossings as real roots of polynomials in ω (|N|² − |D|², Im N·conj D);
//! 6. bandwidth and peak on a brute-force 200 000-point grid; cross error at 20 Hz from the
//!    paper's closed formula written out literally;
//! 7. simultaneous margins of the complex loop by the same polynomial method on ω ∈ ℝ\{0};
//! 8. step response: residues vs state-space simulation; Laplace transform of the sampled
//!    step response vs main(s)/s;
//! 9. an unstable loop is reported unstable;
//! 10. σ_max peaks of S, T, (S − T)/2 from the real 2×2 matrices on a dense grid, closed-loop
//!     poles as eigenvalues of a state-space realization of the 2×2 closed loop.

use dtg_synth::model::catalog;
use dtg_synth::model::{Gyro, LoopParams, RateSensor};
use dtg_synth::verify;
use num_complex::Complex64 as C;

mod common;
use common::*;
use std::f64::consts::PI;

const TWO_PI: f64 = 2.0 * PI;

// ---------------------------------------------------------------------------------------
// Shared helpers: tests/common (loop generator, Aberth root finder).

// ---------------------------------------------------------------------------------------
// Real polynomials (ascending coefficients), written here.

fn rmul(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut v = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            v[i + j] += x * y;
        }
    }
    v
}

fn radd(a: &[f64], b: &[f64], sb: f64) -> Vec<f64> {
    let n = a.len().max(b.len());
    (0..n)
        .map(|i| a.get(i).copied().unwrap_or(0.0) + sb * b.get(i).copied().unwrap_or(0.0))
        .collect()
}

fn reval(c: &[f64], x: f64) -> (f64, f64) {
    let (mut p, mut dp) = (0.0, 0.0);
    for &a in c.iter().rev() {
        dp = dp * x + p;
        p = p * x + a;
    }
    (p, dp)
}

/// Real nonzero roots of a real polynomial: the Aberth roots (frequency-scaled, monic) with
/// |Im| ≤ 1e-7·|z|, Newton-polished on the real line. Sorted.
fn real_roots(c: &[f64]) -> Vec<f64> {
    let cc: Vec<C> = c.iter().map(|&x| C::new(x, 0.0)).collect();
    let mut out = Vec::new();
    for z in aberth_roots(&cc) {
        if z.norm() == 0.0 || z.im.abs() > 1e-7 * z.norm() {
            continue;
        }
        let mut x = z.re;
        for _ in 0..5 {
            let (p, dp) = reval(c, x);
            if dp == 0.0 {
                break;
            }
            let nx = x - p / dp;
            if reval(c, nx).0.abs() < p.abs() {
                x = nx;
            } else {
                break;
            }
        }
        out.push(x);
    }
    out.sort_by(f64::total_cmp);
    out
}

/// Refine polynomial roots (sorted) on the same function evaluated without expanding the
/// squares (F(ω) from N(jω), D(jω) directly): the expanded |N|² − |D|² squares the
/// cancellation A²ω⁴ − H²ω² near the nutation frequency, so near a nutation pole with
/// ζ ~ 1e-8 the polynomial's roots are only good to ~1e-8. Roots are grouped into clusters
/// (neighbours closer than 1e-6 relative); each cluster's span, widened by 1e-7 relative on
/// each side (an isolated root: just that window), is scanned at 2000 points for sign
/// changes of F, each bisected. The cluster is replaced by the sign changes found (a
/// cluster with none, a tangency, disappears).
fn polish_all(f: &dyn Fn(f64) -> f64, roots: &[f64]) -> Vec<f64> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < roots.len() {
        let mut j = i;
        while j + 1 < roots.len() && (roots[j + 1] - roots[j]).abs() < 1e-6 * roots[j].abs() {
            j += 1;
        }
        let (r0, r1) = (roots[i], roots[j]);
        let pad = 1e-7 * r0.abs().max(r1.abs());
        let (lo, hi) = (r0 - pad, r1 + pad);
        let n = 2000;
        let xs: Vec<f64> = (0..=n)
            .map(|k| lo + (hi - lo) * k as f64 / n as f64)
            .collect();
        let fs: Vec<f64> = xs.iter().map(|&x| f(x)).collect();
        for k in 0..n {
            if fs[k] == 0.0 {
                out.push(xs[k]);
                continue;
            }
            if fs[k].signum() == fs[k + 1].signum() || fs[k + 1] == 0.0 {
                continue;
            }
            let (mut a, mut b, fa) = (xs[k], xs[k + 1], fs[k]);
            for _ in 0..200 {
                let mid = 0.5 * (a + b);
                if mid == a || mid == b {
                    break;
                }
                let fm = f(mid);
                if fm == 0.0 {
                    a = mid;
                    b = mid;
                    break;
                }
                if fm.signum() == fa.signum() {
                    a = mid;
                } else {
                    b = mid;
                }
            }
            out.push(0.5 * (a + b));
        }
        i = j + 1;
    }
    out
}

/// P(jω) for a real-coefficient P(s): (Re, Im) as real polynomials in ω (j^k by k mod 4).
fn split_jw(p: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let mut re = vec![0.0; p.len()];
    let mut im = vec![0.0; p.len()];
    for (k, &c) in p.iter().enumerate() {
        match k % 4 {
            0 => re[k] = c,
            1 => im[k] = c,
            2 => re[k] = -c,
            _ => im[k] = -c,
        }
    }
    (re, im)
}

fn wrap_deg(x: f64) -> f64 {
    let mut y = x % 360.0;
    if y <= -180.0 {
        y += 360.0;
    } else if y > 180.0 {
        y -= 360.0;
    }
    y
}

/// Loops whose closed-loop roots (hand Aberth on the complex quintic) are all in the open
/// left half-plane.
fn quintic_roots(rs: &RateSensor) -> Vec<C> {
    let (a, h) = (rs.gyro.a, rs.gyro.h);
    let LoopParams { k, t1, t2 } = lp_of(rs);
    let re = |x: f64| C::new(x, 0.0);
    let nq = vec![re(k), re(k * t1)];
    let dq = vec![re(0.0), re(t1), re(2.0 * t1 * t2), re(t1 * t2 * t2)];
    let p = cpoly_add(
        &cpoly_add(
            &cpoly_mul(&[re(0.0), re(0.0), C::new(0.0, a)], &dq),
            &cpoly_mul(&[re(0.0), re(h)], &dq),
        ),
        &nq,
    );
    let mut r = aberth_roots(&p);
    let conj: Vec<C> = r.iter().map(|z| z.conj()).collect();
    r.extend(conj);
    r
}

fn stable_by_hand(rs: &RateSensor) -> bool {
    quintic_roots(rs).iter().all(|z| z.re < 0.0)
}

/// One crossing found by the polynomial method: ω (rad/s, signed) and margin there.
#[derive(Debug, Clone, Copy)]
struct Crossing {
    w: f64,
    margin: f64,
}

/// Drop adjacent pairs of crossings closer than 1e-3 (relative) between which the function
/// only grazes the crossing level (excursion < 1e-6 at the midpoint: |ln|L|| for gain
/// crossings, |sin arg L| for phase crossings) — tangencies that a sampled search may
/// legitimately step over (the verifier itself accepts crossings to 1e-6). Returns the
/// number of crossings dropped.
fn drop_grazing(cs: &mut Vec<Crossing>, excursion: &dyn Fn(f64) -> f64) -> usize {
    let mut dropped = 0;
    let mut i = 0;
    while i + 1 < cs.len() {
        let (a, b) = (cs[i].w, cs[i + 1].w);
        let mid = a.signum() * (a * b).abs().sqrt();
        if a.signum() == b.signum() && (b - a).abs() < 1e-3 * a.abs() && excursion(mid) < 1e-6 {
            cs.drain(i..i + 2);
            dropped += 2;
        } else {
            i += 1;
        }
    }
    dropped
}

/// Compare polynomial-method crossings with the verifier's, crossing by crossing.
/// Returns (max rel freq error, max margin error).
fn compare_crossings(
    name: &str,
    kind: &str,
    mine: &[Crossing],
    theirs: &[(f64, f64)],
    is_phase: bool,
) -> (f64, f64) {
    assert_eq!(
        mine.len(),
        theirs.len(),
        "{name} {kind}: polynomial method {:?} vs verifier {:?}",
        mine.iter()
            .map(|c| (c.w / TWO_PI, c.margin))
            .collect::<Vec<_>>(),
        theirs
    );
    let (mut ef, mut em): (f64, f64) = (0.0, 0.0);
    for (c, &(fhz, m)) in mine.iter().zip(theirs) {
        let f_mine = c.w / TWO_PI;
        let df = (f_mine - fhz).abs() / f_mine.abs();
        let dm = if is_phase {
            wrap_deg(c.margin - m).abs()
        } else {
            (c.margin - m).abs()
        };
        ef = ef.max(df);
        em = em.max(dm);
        assert!(
            df < 1e-7 && dm < 1e-6,
            "{name} {kind}: polynomial ({f_mine} Hz, {}) vs verifier ({fhz} Hz, {m})",
            c.margin
        );
    }
    (ef, em)
}

/// Compare one loop's crossings, polynomial method vs verifier: summary margins on the full
/// lists, then crossing by crossing after removing grazing pairs (see drop_grazing) from
/// both lists alike. Returns (max rel freq error, max PM error, max GM error, crossings
/// dropped as grazing).
fn compare_margins(
    name: &str,
    kind: &str,
    l_at: &dyn Fn(f64) -> C,
    gains: &[Crossing],
    phases: &[Crossing],
    m: &verify::Margins,
) -> (f64, f64, f64, usize) {
    summary_check(name, gains, phases, m);
    let gain_exc = |w: f64| l_at(w).norm().ln().abs();
    let phase_exc = |w: f64| {
        let l = l_at(w);
        (l.im / l.norm()).abs()
    };
    let mut tg: Vec<Crossing> = m
        .gain_crossings
        .iter()
        .map(|c| Crossing {
            w: c.freq_hz * TWO_PI,
            margin: c.phase_margin_deg,
        })
        .collect();
    let mut tp: Vec<Crossing> = m
        .phase_crossings
        .iter()
        .map(|c| Crossing {
            w: c.freq_hz * TWO_PI,
            margin: c.gain_margin_db,
        })
        .collect();
    let (mut g, mut p) = (gains.to_vec(), phases.to_vec());
    let dropped = drop_grazing(&mut g, &gain_exc) + drop_grazing(&mut p, &phase_exc);
    drop_grazing(&mut tg, &gain_exc);
    drop_grazing(&mut tp, &phase_exc);
    let hz = |v: &[Crossing]| -> Vec<(f64, f64)> {
        v.iter().map(|c| (c.w / TWO_PI, c.margin)).collect()
    };
    let (f1, pm) = compare_crossings(name, &format!("{kind} gain crossings"), &g, &hz(&tg), true);
    let (f2, gm) = compare_crossings(
        name,
        &format!("{kind} phase crossings"),
        &p,
        &hz(&tp),
        false,
    );
    (f1.max(f2), pm, gm, dropped)
}

fn summary_check(name: &str, mine_g: &[Crossing], mine_p: &[Crossing], m: &verify::Margins) {
    let pm = mine_g
        .iter()
        .map(|c| c.margin.abs())
        .fold(f64::INFINITY, f64::min);
    let gm = mine_p
        .iter()
        .map(|c| c.margin.abs())
        .fold(f64::INFINITY, f64::min);
    match m.phase_margin_deg {
        Some(v) => assert!((v - pm).abs() < 1e-6, "{name}: PM {v} vs {pm}"),
        None => assert!(mine_g.is_empty(), "{name}: verifier has no PM"),
    }
    match m.gain_margin_db {
        Some(v) => assert!((v - gm).abs() < 1e-6, "{name}: GM {v} vs {gm}"),
        None => assert!(mine_p.is_empty(), "{name}: verifier has no GM"),
    }
}

fn catalog_plus_random(n: usize, seed: u64) -> Vec<RateSensor> {
    let mut v = catalog_loops();
    v.extend(random_loops(n, seed));
    v
}

// ---------------------------------------------------------------------------------------

/// Loop-at-a-time crossings as roots of real polynomials in u = ω²:
/// gain: |N(jω)|² − |D(jω)|² (even in ω); phase: Im(N(jω)·conj D(jω)) / ω (odd / ω = even),
/// with Re(N·conj D) < 0. Returns crossings inside the verifier's search range (sorted), the
/// number of crossings outside it.
fn lat_crossings(rs: &RateSensor) -> (Vec<Crossing>, Vec<Crossing>, usize) {
    let (n, d) = rs.loop_at_a_time_tf();
    let (nr, ni) = split_jw(n.ascending());
    let (dr, di) = split_jw(d.ascending());
    let g = radd(
        &radd(&rmul(&nr, &nr), &rmul(&ni, &ni), 1.0),
        &radd(&rmul(&dr, &dr), &rmul(&di, &di), 1.0),
        -1.0,
    );
    let pim = radd(&rmul(&ni, &dr), &rmul(&nr, &di), -1.0);
    let pre = radd(&rmul(&nr, &dr), &rmul(&ni, &di), 1.0);
    // Parity is exact (products of exact zeros).
    assert!(g.iter().skip(1).step_by(2).all(|&x| x == 0.0));
    assert!(pim.iter().step_by(2).all(|&x| x == 0.0));
    let g_u: Vec<f64> = g.iter().step_by(2).copied().collect();
    let p_u: Vec<f64> = pim.iter().skip(1).step_by(2).copied().collect();
    let (lo, hi) = verify::search_range_rad_s(rs);
    let mut outside = 0;
    let l_at = |w: f64| rs.loop_at_a_time(C::new(0.0, w));
    let jw = |w: f64| (n.eval(C::new(0.0, w)), d.eval(C::new(0.0, w)));
    let f_gain = |w: f64| {
        let (nv, dv) = jw(w);
        nv.norm_sqr() - dv.norm_sqr()
    };
    let f_phase = |w: f64| {
        let (nv, dv) = jw(w);
        (nv * dv.conj()).im
    };
    let mut gains = Vec::new();
    let pos =
        |v: Vec<f64>| -> Vec<f64> { v.into_iter().filter(|&u| u > 0.0).map(f64::sqrt).collect() };
    for w in polish_all(&f_gain, &pos(real_roots(&g_u))) {
        if w < lo || w > hi {
            outside += 1;
            continue;
        }
        let l = l_at(w);
        gains.push(Crossing {
            w,
            margin: wrap_deg(l.arg().to_degrees() + 180.0),
        });
    }
    let mut phases = Vec::new();
    for w in polish_all(&f_phase, &pos(real_roots(&p_u))) {
        if reval(&pre, w).0 >= 0.0 {
            continue;
        }
        if w < lo || w > hi {
            outside += 1;
            continue;
        }
        phases.push(Crossing {
            w,
            margin: -20.0 * l_at(w).norm().log10(),
        });
    }
    (gains, phases, outside)
}

/// Check 5.
#[test]
fn loop_at_a_time_crossings_by_polynomial_roots() {
    let (mut ef, mut eg, mut ep) = (0.0f64, 0.0f64, 0.0f64);
    let (mut ng, mut np, mut nout, mut ngraze) = (0, 0, 0, 0);
    for rs in catalog_plus_random(30, 0xD1B5_4A32_D192_ED03) {
        let name = &rs.gyro.name;
        // The polynomial pair itself is L_x.
        let (n, d) = rs.loop_at_a_time_tf();
        for &w in &[0.3, 17.0, 900.0, 4.4e3, 7e4] {
            let s = C::new(0.0, w);
            assert!(rel(n.eval(s) / d.eval(s), rs.loop_at_a_time(s)) < 1e-10);
        }
        let (gains, phases, outside) = lat_crossings(&rs);
        nout += outside;
        let m = verify::loop_at_a_time_margins(&rs);
        let l_at = |w: f64| rs.loop_at_a_time(C::new(0.0, w));
        let (f, pm, gm, dropped) = compare_margins(name, "LAT", &l_at, &gains, &phases, &m);
        ngraze += dropped;
        ef = ef.max(f);
        eg = eg.max(gm);
        ep = ep.max(pm);
        ng += gains.len();
        np += phases.len();
    }
    eprintln!(
        "check 5: {ng} gain / {np} phase crossings matched ({nout} outside the search range, \
         {ngraze} grazing dropped); \
         max rel freq {ef:.2e}, max PM diff {ep:.2e} deg, max GM diff {eg:.2e} dB"
    );
}

/// Check 7: simultaneous margins of L(s) = N_Q / (s D_Q (H + jAs)) by the polynomial method.
/// With s = jω, num(ω) and den(ω) have complex coefficients; |num|² − |den|² and
/// Im(num·conj den) are real polynomials in ω with odd and even powers: roots over ℝ \ {0}.
fn simultaneous_crossings(rs: &RateSensor) -> (Vec<Crossing>, Vec<Crossing>, usize) {
    let (a, h) = (rs.gyro.a, rs.gyro.h);
    let LoopParams { k, t1, t2 } = lp_of(rs);
    let re = |x: f64| C::new(x, 0.0);
    let num_s = vec![re(k), re(k * t1)];
    let dq = vec![re(0.0), re(t1), re(2.0 * t1 * t2), re(t1 * t2 * t2)];
    let den_s = cpoly_mul(
        &cpoly_mul(&[re(0.0), re(1.0)], &dq),
        &[re(h), C::new(0.0, a)],
    );
    let jw = |p: &[C]| -> Vec<C> {
        p.iter()
            .enumerate()
            .map(|(k, &c)| c * C::i().powu(k as u32))
            .collect()
    };
    let conjc = |p: &[C]| -> Vec<C> { p.iter().map(|c| c.conj()).collect() };
    let (nw, dw) = (jw(&num_s), jw(&den_s));
    let nn = cpoly_mul(&nw, &conjc(&nw));
    let dd = cpoly_mul(&dw, &conjc(&dw));
    let r: Vec<C> = cpoly_add(&nn, &dd.iter().map(|c| -c).collect::<Vec<_>>());
    let scale = r.iter().map(|c| c.norm()).fold(0.0, f64::max);
    assert!(
        r.iter().all(|c| c.im.abs() <= 1e-14 * scale),
        "|num|²-|den|² not real"
    );
    let r_re: Vec<f64> = r.iter().map(|c| c.re).collect();
    assert!(
        r_re.iter().skip(1).step_by(2).any(|&x| x != 0.0),
        "expected odd powers too"
    );
    let x = cpoly_mul(&nw, &conjc(&dw));
    let x_im: Vec<f64> = x.iter().map(|c| c.im).collect();
    let x_re: Vec<f64> = x.iter().map(|c| c.re).collect();
    // Real zeros of den(ω) = jω D_Q(jω)(H − Aω) (ω = 0, the nutation pole ω = H/A): a
    // phase jump there, no crossing. Found as the (double) real roots of |den(ω)|².
    let dd_re: Vec<f64> = dd.iter().map(|c| c.re).collect();
    let den_zeros: Vec<f64> = {
        // |den(ω)|² ≥ 0 touches zero at double real roots: take Aberth roots close to the axis.
        let cc: Vec<C> = dd_re.iter().map(|&v| C::new(v, 0.0)).collect();
        aberth_roots(&cc)
            .into_iter()
            .filter(|z| z.norm() > 0.0 && z.im.abs() < 1e-5 * z.norm())
            .map(|z| z.re)
            .collect()
    };
    let (lo, hi) = verify::search_range_rad_s(rs);
    let in_range = |w: f64| w.abs() >= lo && w.abs() <= hi;
    let l_at = |w: f64| rs.complex_loop(C::new(0.0, w));
    let mut outside = 0;
    let ev = |w: f64| {
        let s = C::new(0.0, w);
        (cpoly_eval(&num_s, s).0, cpoly_eval(&den_s, s).0)
    };
    let f_gain = |w: f64| {
        let (nv, dv) = ev(w);
        nv.norm_sqr() - dv.norm_sqr()
    };
    let f_phase = |w: f64| {
        let (nv, dv) = ev(w);
        (nv * dv.conj()).im
    };
    let mut gains = Vec::new();
    for w in polish_all(&f_gain, &real_roots(&r_re)) {
        if !in_range(w) {
            outside += 1;
            continue;
        }
        gains.push(Crossing {
            w,
            margin: wrap_deg(l_at(w).arg().to_degrees() + 180.0),
        });
    }
    let mut phases = Vec::new();
    for w in polish_all(&f_phase, &real_roots(&x_im)) {
        if den_zeros.iter().any(|&z| (z - w).abs() < 1e-6 * w.abs()) {
            continue;
        }
        if reval(&x_re, w).0 >= 0.0 {
            continue;
        }
        if !in_range(w) {
            outside += 1;
            continue;
        }
        phases.push(Crossing {
            w,
            margin: -20.0 * l_at(w).norm().log10(),
        });
    }
    gains.sort_by(|a, b| a.w.total_cmp(&b.w));
    phases.sort_by(|a, b| a.w.total_cmp(&b.w));
    (gains, phases, outside)
}

#[test]
fn simultaneous_margins_by_polynomial_roots() {
    let (mut ef, mut eg, mut ep) = (0.0f64, 0.0f64, 0.0f64);
    let (mut ng, mut np, mut nout, mut nneg, mut ngraze) = (0, 0, 0, 0, 0);
    for rs in catalog_plus_random(30, 0x5851_F42D_4C95_7F2D) {
        let name = &rs.gyro.name;
        let (gains, phases, outside) = simultaneous_crossings(&rs);
        nout += outside;
        nneg += gains.iter().chain(&phases).filter(|c| c.w < 0.0).count();
        let m = verify::simultaneous_margins(&rs);
        let l_at = |w: f64| rs.complex_loop(C::new(0.0, w));
        let (f, pm, gm, dropped) =
            compare_margins(name, "simultaneous", &l_at, &gains, &phases, &m);
        ngraze += dropped;
        ef = ef.max(f);
        eg = eg.max(gm);
        ep = ep.max(pm);
        ng += gains.len();
        np += phases.len();
    }
    eprintln!(
        "check 7: {ng} gain / {np} phase crossings matched ({nneg} at negative ω, {nout} outside range, \
         {ngraze} grazing dropped); \
         max rel freq {ef:.2e}, max PM diff {ep:.2e} deg, max GM diff {eg:.2e} dB"
    );
}

/// The paper's closing formula, literally:
/// w_y_meas(ω) = |K W(jω)/H · j K W(jω) A ω / (A²ω⁴ + (jHω + K W(jω))²)| · w_x0.
fn paper_cross_error(rs: &RateSensor, f_hz: f64) -> f64 {
    let (a, h) = (rs.gyro.a, rs.gyro.h);
    let LoopParams { k, t1, t2 } = lp_of(rs);
    let w = TWO_PI * f_hz;
    let jw = C::new(0.0, w);
    let one = C::new(1.0, 0.0);
    let big_w = (t1 * jw + one) / (t1 * jw * (t2 * jw + one) * (t2 * jw + one));
    let kw = k * big_w;
    let jhw_kw = C::new(0.0, h * w) + kw;
    (kw / h * (C::i() * kw * a * w) / (a * a * w.powi(4) + jhw_kw * jhw_kw)).norm()
}

/// Check 6: bandwidth and peak on a brute-force grid; cross error at 20 Hz from the paper.
#[test]
fn bandwidth_peak_cross_by_brute_force() {
    let (mut e_bw, mut e_pk_lo, mut e_pk_hi, mut e_cross) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let mut loops = catalog_loops();
    loops.extend(
        random_loops(12, 0xA076_1D64_78BD_642F)
            .into_iter()
            .filter(stable_by_hand),
    );
    let n_loops = loops.len();
    for rs in loops {
        let name = rs.gyro.name.clone();
        let m = verify::verify(&rs, None, &[20.0]);
        let (lo, hi) = verify::search_range_rad_s(&rs);
        let n = 200_000;
        let ratio = (hi / lo).ln();
        let ws: Vec<f64> = (0..n)
            .map(|i| lo * (ratio * i as f64 / (n - 1) as f64).exp())
            .collect();
        let mags: Vec<f64> = ws
            .iter()
            .map(|&w| rs.channels(C::new(0.0, w)).main.norm())
            .collect();
        let target = std::f64::consts::FRAC_1_SQRT_2;
        let bw = (0..n - 1).find(|&i| mags[i] >= target && mags[i + 1] < target);
        match (bw, m.loop_channels.bandwidth_hz) {
            (Some(i), Some(b)) => {
                let wb = b * TWO_PI;
                assert!(
                    wb >= ws[i] * (1.0 - 1e-12) && wb <= ws[i + 1] * (1.0 + 1e-12),
                    "{name}: bandwidth {b} Hz outside grid interval [{}, {}] Hz",
                    ws[i] / TWO_PI,
                    ws[i + 1] / TWO_PI
                );
                // |main| at the verifier's bandwidth is 1/√2.
                let v = rs.channels(C::new(0.0, wb)).main.norm();
                assert!((v - target).abs() < 1e-9, "{name}: |main(bw)| = {v}");
                e_bw = e_bw.max((wb - ws[i]).abs().max((ws[i + 1] - wb).abs()) / wb);
            }
            (None, None) => {}
            (g, v) => panic!("{name}: grid bandwidth interval {g:?} vs verifier {v:?}"),
        }
        let grid_max_db = 20.0 * mags.iter().copied().fold(0.0, f64::max).log10();
        let pk = m.loop_channels.peak_db;
        e_pk_lo = e_pk_lo.max(grid_max_db - pk);
        e_pk_hi = e_pk_hi.max(pk - grid_max_db);
        assert!(
            pk >= grid_max_db - 1e-9 && pk <= grid_max_db + 0.01,
            "{name}: verifier peak {pk} dB vs grid max {grid_max_db} dB"
        );
        // The peak's frequency really gives that peak.
        let at = 20.0
            * rs.channels(C::new(0.0, m.loop_channels.peak_hz * TWO_PI))
                .main
                .norm()
                .log10();
        assert!(
            m.loop_channels.peak_hz == 0.0 || (at - pk).abs() < 1e-9,
            "{name}: peak_hz"
        );

        let (f, pct) = m.loop_channels.cross_error_pct[0];
        assert_eq!(f, 20.0);
        let paper = 100.0 * paper_cross_error(&rs, 20.0);
        let e = (pct - paper).abs() / paper;
        e_cross = e_cross.max(e);
        assert!(
            e < 1e-9,
            "{name}: cross error at 20 Hz {pct} % vs paper formula {paper} %"
        );
    }
    eprintln!(
        "check 6 ({n_loops} loops): bandwidth inside grid interval (max rel width {e_bw:.2e}); \
         peak − grid max in [{:.2e}, {e_pk_hi:.2e}] dB; cross@20 Hz rel {e_cross:.2e}",
        -e_pk_lo
    );
}

/// The paper's figures at 20 Hz vs the model (reported, not tuned to): printed only, but the
/// model values are pinned by the literal formula above.
#[test]
fn paper_cross_error_figures_reported() {
    for (name, paper) in [("MG-4", 8.3), ("GVK-16", 13.0)] {
        let e = catalog::find(name).unwrap();
        let rs = RateSensor::new(e.gyro, e.lp);
        let model = 100.0 * paper_cross_error(&rs, 20.0);
        let verifier = verify::verify(&rs, None, &[20.0])
            .loop_channels
            .cross_error_pct[0]
            .1;
        assert!((model - verifier).abs() < 1e-9 * model);
        eprintln!("cross error at 20 Hz, {name}: model {model:.3} % (paper Fig. 4: {paper} %)");
    }
}

/// Check 8a: step response by residues (verify) vs matrix-exponential simulation.
/// Check 8b: Laplace transform of the simulated samples vs main(s)/s.
#[test]
fn step_response_two_methods_and_laplace() {
    let (mut e_os, mut e_ts, mut e_lap, mut e_fin) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let mut loops = catalog_loops();
    loops.extend(
        random_loops(8, 0x0BAD_5EED_1234_4321)
            .into_iter()
            .filter(stable_by_hand),
    );
    let n_loops = loops.len();
    for rs in loops {
        let name = rs.gyro.name.clone();
        let m = verify::verify(&rs, None, &[]);
        assert!(m.stable, "{name}");
        let st = m.loop_channels.step;
        let sim = verify::simulate_step(&rs, None);
        assert!(
            (st.final_value - 1.0).abs() < 1e-12,
            "{name}: final value {}",
            st.final_value
        );
        let dos = (st.overshoot_pct - sim.overshoot_pct).abs();
        let (ts, ts2) = (st.settling_time_s.unwrap(), sim.settling_time_s.unwrap());
        let dts = (ts - ts2).abs() / ts2;
        e_os = e_os.max(dos);
        e_ts = e_ts.max(dts);
        assert!(
            dos < 0.05 && dts < 0.005,
            "{name}: residues {st:?} vs simulation {sim:?}"
        );

        // Laplace transform of the simulated step response.
        // Horizon: 30 time constants of the slowest pole that shows in the response
        // (residue > 1e-9; a nearly undamped nutation mode with a negligible residue would
        // make 10/σ_min huge and the samples too coarse), and at least 40 settling times:
        // e^{−(σ/2)·T} ≤ e^{−40} for the smallest real s used.
        let sigma = 2.0 / ts;
        let (num, den) = rs.main_tf();
        let dden = den.derivative();
        let sigma_eff = quintic_roots(&rs)
            .into_iter()
            .filter(|&p| (num.eval(p) / (p * dden.eval(p))).norm() > 1e-9)
            .map(|p| -p.re)
            .fold(f64::INFINITY, f64::min);
        let horizon = (40.0 * ts).max(30.0 / sigma_eff);
        let (t, y) = verify::simulate_step_samples(&rs, None, Some(horizon));
        let t_end = *t.last().unwrap();
        let y_end = *y.last().unwrap();
        e_fin = e_fin.max((y_end - 1.0).abs());
        assert!((y_end - 1.0).abs() < 1e-6, "{name}: y(T) = {y_end}");
        assert!(y[0].abs() < 1e-12, "{name}: y(0) = {}", y[0]);
        for s in [
            C::new(sigma, 0.0),
            C::new(0.5 * sigma, 0.0),
            C::new(5.0 * sigma, 0.0),
            C::new(sigma, 2.0 * sigma),
            C::new(sigma, -7.0 * sigma),
        ] {
            let f = |i: usize| y[i] * (-s * t[i]).exp();
            let mut integral = (f(0) + f(t.len() - 1)) * 0.5;
            for i in 1..t.len() - 1 {
                integral += f(i);
            }
            integral *= t[1] - t[0];
            integral += (-s * t_end).exp() / s; // tail, y ≈ 1 beyond the horizon
            let expect = rs.channels(s).main / s;
            let e = rel(integral, expect);
            e_lap = e_lap.max(e);
            assert!(
                e < 1e-4,
                "{name}: ∫ y e^(-st) at s = {s}: {integral} vs main(s)/s {expect}"
            );
        }
    }
    eprintln!(
        "check 8 ({n_loops} loops): max |Δovershoot| {e_os:.2e} pp, max rel Δsettling {e_ts:.2e}; \
         Laplace rel {e_lap:.2e}; |y(T) - 1| {e_fin:.1e}"
    );
}

/// Check 9: an unstable loop is reported unstable (and stable ones stable), with stability
/// decided independently by the hand Aberth roots of the complex quintic.
#[test]
fn unstable_loop_is_reported_unstable() {
    for rs in catalog_loops() {
        assert!(stable_by_hand(&rs), "{}", rs.gyro.name);
        assert!(verify::verify(&rs, None, &[]).stable, "{}", rs.gyro.name);
    }
    let e = catalog::find("MG-4").unwrap();
    let mut found = 0;
    for (dk, dt2) in [(50.0, 1.0), (1.0, 30.0)] {
        let lp = LoopParams {
            k: e.lp.k * dk,
            t1: e.lp.t1,
            t2: e.lp.t2 * dt2,
        };
        let rs = RateSensor::new(e.gyro.clone(), lp);
        let poles = verify::closed_loop_poles(&rs);
        let rhp_src = poles.iter().filter(|p| p.re > 0.0).count();
        let rhp_hand = quintic_roots(&rs).iter().filter(|z| z.re > 0.0).count();
        assert_eq!(rhp_src, rhp_hand, "K×{dk} T2×{dt2}: RHP pole counts");
        if rhp_hand > 0 {
            found += 1;
            let m = verify::verify(&rs, None, &[20.0]);
            assert!(
                !m.stable,
                "MG-4 K×{dk} T2×{dt2} has {rhp_hand} RHP poles but stable = true"
            );
            assert!(
                m.loop_channels.step.overshoot_pct.is_infinite()
                    || m.loop_channels.step.settling_time_s.is_none()
            );
            eprintln!(
                "check 9: MG-4 K×{dk} T2×{dt2}: {rhp_hand} RHP poles, verify stable = {}",
                m.stable
            );
        }
    }
    assert!(found >= 1, "no unstable variant found");
}

// ---------------------------------------------------------------------------------------
// Regression tests for two step-response faults found by these checks (fixed in src/analysis.rs:
// the simulation cuts its horizon rather than widening its step; settling refines late
// local maxima of the deviation near the band).

/// Step response from the hand-computed poles (Aberth on the complex quintic) and residues
/// y(t) = 1 + Σ r_i e^{p_i t}, r_i = num(p_i)/(p_i den'(p_i)) of main_tf, sampled at n + 1
/// uniform points on [0, t_end]: (overshoot %, last sample time outside the 2 % band).
fn step_truth(rs: &RateSensor, t_end: f64, n: usize) -> (f64, f64) {
    let roots = quintic_roots(rs);
    let (num, den) = rs.main_tf();
    let dden = den.derivative();
    let res: Vec<C> = roots
        .iter()
        .map(|&p| num.eval(p) / (p * dden.eval(p)))
        .collect();
    let y = |t: f64| {
        1.0 + roots
            .iter()
            .zip(&res)
            .map(|(p, r)| (r * (p * t).exp()).re)
            .sum::<f64>()
    };
    let ts: Vec<f64> = (0..=n).map(|i| t_end * i as f64 / n as f64).collect();
    let ys: Vec<f64> = ts.iter().map(|&t| y(t)).collect();
    let ymax = ys.iter().copied().fold(f64::MIN, f64::max);
    let last = (0..=n)
        .rev()
        .find(|&i| (ys[i] - 1.0).abs() > 0.02)
        .map_or(0.0, |i| ts[i]);
    (100.0 * (ymax - 1.0).max(0.0), last)
}

/// Check 5 on a stable loop (MG-4 rotor, H and the loop changed): |L_x| = 1.015 at 32 Hz,
/// dips to 0.99960 at 33.26 Hz, is back at 1.0014 at 34 Hz and crosses 1 again at 34.81 Hz.
/// The true gain crossings are 33.004 Hz (PM 20.456°), 33.524 Hz (PM 21.017°) and 34.814 Hz
/// (PM 20.571°). Regression test: the verifier's sampled search (grid steps of a few
/// percent, refined only on > 15° phase turn or > 1 dB change) once stepped over the narrow
/// dip and reported PM = 20.571°; the crossing seeds from polynomial roots added to
/// src/analysis.rs meanwhile find all three (PM = 20.456°).
#[test]
fn lat_margins_find_narrow_pair_of_gain_crossings() {
    let e = catalog::find("MG-4").unwrap();
    let gyro = Gyro {
        a: 5.066675132458411e-7,
        h: 0.0005853457878476642,
        ..e.gyro.clone()
    };
    let lp = LoopParams {
        k: 0.0787061111808124,
        t1: 0.003678681592372661,
        t2: 0.00116262980803484,
    };
    let rs = RateSensor::new(gyro, lp);
    assert!(stable_by_hand(&rs));
    let (gains, phases, _) = lat_crossings(&rs);
    // The polynomial method sees five gain crossings; the two narrow ones are real.
    assert_eq!(gains.len(), 5);
    let l_mid = rs.loop_at_a_time(C::new(0.0, TWO_PI * 33.26)).norm();
    let l_before = rs.loop_at_a_time(C::new(0.0, TWO_PI * 32.0)).norm();
    let l_after = rs.loop_at_a_time(C::new(0.0, TWO_PI * 34.0)).norm();
    assert!(l_before > 1.0 && l_mid < 1.0 && l_after > 1.0);
    let m = verify::loop_at_a_time_margins(&rs);
    let theirs: Vec<(f64, f64)> = m
        .gain_crossings
        .iter()
        .map(|c| (c.freq_hz, c.phase_margin_deg))
        .collect();
    compare_crossings("PM-narrow", "gain crossings", &gains, &theirs, true);
    summary_check("PM-narrow", &gains, &phases, &m);
    assert!((m.phase_margin_deg.unwrap() - 20.456192428861584).abs() < 1e-6);
}

/// simulate_step (the "second, independent method") samples 10/σ_min with at most 400 000
/// steps. Near the stability boundary in T2 the nutation pole is almost undamped (its
/// residue in the main channel is negligible), σ_min → 0, and the step dt grows beyond the
/// 40 ms transient. MG-4 with T2 = 3.38188e-4 s (catalog K, T1; stable, σ_min = 1.4e-4):
/// dt = 0.175 s; simulate_step gives overshoot 0.15 % and settling 0.172 s, the truth (hand
/// residues, 1e6 samples over 0.2 s; also the simulation itself on a 0.13 s horizon) is
/// 18.06 % and 0.0421 s; verify's residue path is right.
#[test]
fn simulate_step_resolves_lightly_damped_nutation() {
    let e = catalog::find("MG-4").unwrap();
    let rs = RateSensor::new(
        e.gyro.clone(),
        LoopParams {
            t2: 3.38188e-4,
            ..e.lp
        },
    );
    assert!(stable_by_hand(&rs));
    let (os, ts) = step_truth(&rs, 0.2, 1_000_000);
    let st = verify::verify(&rs, None, &[]).loop_channels.step;
    assert!(
        (st.overshoot_pct - os).abs() < 0.05,
        "verify {st:?} vs truth {os} {ts}"
    );
    let sim = verify::simulate_step(&rs, None);
    assert!(
        (sim.overshoot_pct - os).abs() < 0.05
            && (sim.settling_time_s.unwrap() - ts).abs() < 0.005 * ts,
        "simulate_step {sim:?} vs truth overshoot {os} %, settling {ts} s"
    );
}

/// verify's step grid takes 20 samples a period of the fastest visible mode; a late exit
/// from the 2 % band shallower than ~2.5e-4 lasts less than one step and is missed. Loop
/// below: y dips to 0.979814 (1.9e-4 below the band) over t ∈ [0.0790, 0.0823] s; the true
/// 2 % settling time is 0.0823 s (hand residues; the state-space simulation with 1.5 µs steps
/// agrees to 1e-12 in y), verify reports 0.0614 s.
#[test]
fn settling_time_catches_shallow_late_excursion() {
    let e = catalog::find("MG-4").unwrap();
    let gyro = Gyro {
        a: 9.303418669434166e-8,
        h: 0.009698026593847936,
        ..e.gyro.clone()
    };
    let lp = LoopParams {
        k: 0.9180089051134518,
        t1: 0.01821975964819409,
        t2: 0.0008883006636366236,
    };
    let rs = RateSensor::new(gyro, lp);
    assert!(stable_by_hand(&rs));
    let (os, ts) = step_truth(&rs, 0.3, 600_000);
    let st = verify::verify(&rs, None, &[]).loop_channels.step;
    assert!((st.overshoot_pct - os).abs() < 0.05, "{st:?} vs {os}");
    let got = st.settling_time_s.unwrap();
    assert!(
        (got - ts).abs() < 0.005 * ts,
        "verify settling {got} s vs truth {ts} s"
    );
}

// ---------------------------------------------------------------------------------------
// Check 10: robustness of the 2×2 loop from the real matrices, by hand.

type M2 = [[C; 2]; 2];

fn m2_mul(a: &M2, b: &M2) -> M2 {
    let mut r = [[C::new(0.0, 0.0); 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j];
        }
    }
    r
}

fn m2_inv(a: &M2) -> M2 {
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    [
        [a[1][1] / det, -a[0][1] / det],
        [-a[1][0] / det, a[0][0] / det],
    ]
}

/// x·a + y·b.
fn m2_lin(x: f64, a: &M2, y: f64, b: &M2) -> M2 {
    let mut r = *a;
    for i in 0..2 {
        for j in 0..2 {
            r[i][j] = x * a[i][j] + y * b[i][j];
        }
    }
    r
}

/// σ_max of a complex 2×2 in closed form: √ of the largest eigenvalue of MᴴM = [[p, q],
/// [q̄, r]], (p + r)/2 + √(((p − r)/2)² + |q|²).
fn sigma_max2(m: &M2) -> f64 {
    let col = |j: usize| [m[0][j], m[1][j]];
    let (c0, c1) = (col(0), col(1));
    let p = c0[0].norm_sqr() + c0[1].norm_sqr();
    let r = c1[0].norm_sqr() + c1[1].norm_sqr();
    let q = c0[0].conj() * c1[0] + c0[1].conj() * c1[1];
    let half = 0.5 * (p - r);
    (0.5 * (p + r) + (half * half + q.norm_sqr()).sqrt()).sqrt()
}

/// (S, T, (S − T)/2) at s = jω from the real 2×2 matrices of eqs. (1)-(2), w = 0:
/// P = M⁻¹, M = [[A s², H s], [−H s, A s²]] (torques → angles), C = Q [[0, 1], [−1, 0]]
/// (M_x_tq = −Q β, M_y_tq = +Q α, u = −C y), L = P C, S = (I + L)⁻¹, T = L (I + L)⁻¹.
/// Written as S = (M + C)⁻¹ M and T = (M + C)⁻¹ C: M itself is singular at the nutation
/// frequency H/A (det M = s²(A² s² + H²)), and inverting it there loses every digit.
fn sens_2x2(rs: &RateSensor, w: f64) -> (M2, M2, M2) {
    let (a, h) = (rs.gyro.a, rs.gyro.h);
    let LoopParams { k, t1, t2 } = lp_of(rs);
    let s = C::new(0.0, w);
    let one = C::new(1.0, 0.0);
    let q = k * (t1 * s + one) / (t1 * s * (t2 * s + one) * (t2 * s + one));
    let z = C::new(0.0, 0.0);
    let mm = [[a * s * s, h * s], [-h * s, a * s * s]];
    let c = [[z, q], [-q, z]];
    let inv = m2_inv(&m2_lin(1.0, &mm, 1.0, &c));
    let sm = m2_mul(&inv, &mm);
    let tm = m2_mul(&inv, &c);
    let dm = m2_lin(0.5, &sm, -0.5, &tm);
    (sm, tm, dm)
}

/// The real 10-state closed loop: plant states α, β, α', β'; one controllable-canonical
/// realization of Q per channel (input β for M_x = −Q β, α for M_y = +Q α).
fn closed_loop_matrix(rs: &RateSensor) -> nalgebra::DMatrix<f64> {
    let (a, h) = (rs.gyro.a, rs.gyro.h);
    let LoopParams { k, t1, t2 } = lp_of(rs);
    // Q = (b1 s + b0)/(s³ + a2 s² + a1 s): b1 = K/T2², b0 = K/(T1 T2²), a2 = 2/T2, a1 = 1/T2².
    let (b1, b0, a2, a1) = (k / (t2 * t2), k / (t1 * t2 * t2), 2.0 / t2, 1.0 / (t2 * t2));
    let mut m = nalgebra::DMatrix::<f64>::zeros(10, 10);
    m[(0, 2)] = 1.0;
    m[(1, 3)] = 1.0;
    // Controllers: x-channel states 4..7 driven by β (state 1), y-channel 7..10 by α (0).
    for (base, input) in [(4usize, 1usize), (7, 0)] {
        m[(base, base + 1)] = 1.0;
        m[(base + 1, base + 2)] = 1.0;
        m[(base + 2, base + 1)] = -a1;
        m[(base + 2, base + 2)] = -a2;
        m[(base + 2, input)] = 1.0;
    }
    // Q outputs: b0 z0 + b1 z1 of each controller.
    // A α'' = M_x − H β' = −Q_x − H β';  A β'' = M_y + H α' = +Q_y + H α'.
    m[(2, 3)] = -h / a;
    m[(2, 4)] = -b0 / a;
    m[(2, 5)] = -b1 / a;
    m[(3, 2)] = h / a;
    m[(3, 7)] = b0 / a;
    m[(3, 8)] = b1 / a;
    m
}

/// Parlett–Reinsch balancing by powers of 2 (exact similarity D⁻¹ M D): the closed-loop
/// matrix mixes entries from 1 to 1e13 (K/(T1 T2² A)), and unbalanced its eigenvalues come out
/// with errors of 1e-2 relative.
fn balanced(mut m: nalgebra::DMatrix<f64>) -> nalgebra::DMatrix<f64> {
    let n = m.nrows();
    loop {
        let mut done = true;
        for i in 0..n {
            let c: f64 = (0..n).filter(|&j| j != i).map(|j| m[(j, i)].abs()).sum();
            let r: f64 = (0..n).filter(|&j| j != i).map(|j| m[(i, j)].abs()).sum();
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let mut f = 1.0;
            let (mut cc, rr) = (c, r);
            while cc < rr / 2.0 {
                cc *= 4.0;
                f *= 2.0;
            }
            while cc > rr * 2.0 {
                cc /= 4.0;
                f /= 2.0;
            }
            if (c * f + r / f) < 0.95 * (c + r) {
                done = false;
                for j in 0..n {
                    m[(i, j)] /= f;
                    m[(j, i)] *= f;
                }
            }
        }
        if done {
            return m;
        }
    }
}

/// Check 10: σ_max of S, T and (S − T)/2 of the real 2×2 loop on a dense grid (20 000 log
/// points over the verifier's range, 10 001 points at 1e-5 relative spacing within ±5 % of
/// the nutation H/A): no grid value above the verifier's peak (+1e-9 relative), the grid
/// maximum within 0.05 dB below it; the disk α = 1/peak for stable loops. Closed-loop poles:
/// the roots of the characteristic polynomial (verifier) against the eigenvalues of a
/// 10-state realization of the real 2×2 closed loop, and the damping and decay figures.
#[test]
fn robustness_peaks_and_poles_from_real_2x2() {
    let mut loops = catalog_loops();
    loops.extend(random_loops(40, 0x5851_F42D_4C95_7F2D));
    let (mut e_hi, mut e_lo, mut e_pole, mut e_alpha) = (f64::NEG_INFINITY, 0.0f64, 0.0f64, 0.0f64);
    let (mut e_at, mut e_pole_mean) = (0.0f64, 0.0f64);
    let n_loops = loops.len();
    let mut n_unstable = 0;
    for rs in loops {
        let name = rs.gyro.name.clone();
        let m = verify::verify(&rs, None, &[20.0]);
        n_unstable += usize::from(!m.stable);
        let r = &m.robustness;
        let (lo, hi) = verify::search_range_rad_s(&rs);
        let n = 20_000;
        let ratio = (hi / lo).ln();
        let nut = rs.gyro.h / rs.gyro.a;
        let mut ws: Vec<f64> = (0..n)
            .map(|i| lo * (ratio * i as f64 / (n - 1) as f64).exp())
            .collect();
        ws.extend((-5000..=5000).map(|i| nut * (1.0 + 1e-5 * i as f64)));
        // The closed-loop poles, as eigenvalues of the state-space closed loop (checked
        // against the verifier's below): 201 points across each lightly damped resonance.
        let eig = balanced(closed_loop_matrix(&rs)).complex_eigenvalues();
        for e in eig.iter().filter(|e| -e.re < 0.3 * e.norm() && e.im != 0.0) {
            let half = e.re.abs().max(1e-9 * e.norm());
            ws.extend((-100..=100).map(|k| e.im.abs() + half * 0.05 * k as f64));
        }
        ws.retain(|&w| w > 0.0);
        let mut max = [0.0f64; 3];
        let mut argmax = [0.0f64; 3];
        for &w in &ws {
            let (s, t, d) = sens_2x2(&rs, w);
            for ((mx, am), mat) in max.iter_mut().zip(argmax.iter_mut()).zip([s, t, d]) {
                let v = sigma_max2(&mat);
                if v > *mx {
                    (*mx, *am) = (v, w);
                }
            }
        }
        let sd_verifier = if r.disk.alpha > 0.0 {
            Some(1.0 / r.disk.alpha)
        } else {
            None
        };
        let ours = [
            ("S", Some(10f64.powf(r.sensitivity.peak_db / 20.0))),
            ("T", Some(10f64.powf(r.complementary.peak_db / 20.0))),
            ("(S-T)/2", sd_verifier),
        ];
        let freqs = [
            r.sensitivity.freq_hz,
            r.complementary.freq_hz,
            r.disk.freq_hz,
        ];
        for (k, (((what, v), g), f)) in ours.into_iter().zip(max).zip(freqs).enumerate() {
            let Some(v) = v else { continue };
            // σ_max of the 2×2 at the verifier's |frequency| is its peak.
            let (s, t, d) = sens_2x2(&rs, f.abs() * TWO_PI);
            let at = sigma_max2(&[s, t, d][k]);
            e_at = e_at.max((at / v - 1.0).abs());
            assert!(
                (at / v - 1.0).abs() < 1e-9,
                "{name}: {what}: σ_max {at:.12e} at the verifier's {f} Hz vs its peak {v:.12e}"
            );
            let below_db = 20.0 * (v / g).log10();
            e_hi = e_hi.max(g / v - 1.0);
            e_lo = e_lo.max(below_db);
            assert!(
                g <= v * (1.0 + 1e-9),
                "{name}: {what}: grid σ_max {g:.12e} above the verifier's peak {v:.12e} \
                 at {} rad/s (A {:e} H {:e} K {:e} T1 {:e} T2 {:e}; verifier at {f} Hz)",
                argmax[k],
                rs.gyro.a,
                rs.gyro.h,
                lp_of(&rs).k,
                lp_of(&rs).t1,
                lp_of(&rs).t2
            );
            assert!(
                below_db <= 0.05,
                "{name}: {what}: grid max {g:.12e} is {below_db:.4} dB below the verifier's peak"
            );
        }
        if m.stable {
            e_alpha = e_alpha.max((r.disk.alpha * max[2] - 1.0).abs());
        } else {
            assert_eq!(
                r.disk.alpha, 0.0,
                "{name}: unstable loop with a disk margin"
            );
        }
        // Poles: eigenvalues of the state-space closed loop vs the verifier's. A pole with
        // another within 1e-3 of its magnitude (a near-double root: a quintic root z with a
        // tiny imaginary part next to its conjugate) is conditioned like √ε in both methods:
        // 1e-5 relative for it, and 1e-8 for the mean of the pair, which is well conditioned.
        assert_eq!(eig.len(), m.poles.len(), "{name}: pole count");
        let pz: Vec<C> = m.poles.iter().map(|p| C::new(p.re, p.im)).collect();
        let mut used = vec![false; eig.len()];
        let mut matched = vec![0usize; pz.len()];
        let mut d_loop = 0.0f64;
        for (i, &p) in pz.iter().enumerate() {
            let (j, d) = eig
                .iter()
                .enumerate()
                .filter(|(j, _)| !used[*j])
                .map(|(j, e)| (j, (e - p).norm() / p.norm()))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap();
            used[j] = true;
            matched[i] = j;
            d_loop = d_loop.max(d);
            let partner = (0..pz.len())
                .filter(|&k| k != i)
                .min_by(|&a, &b| (pz[a] - p).norm().total_cmp(&(pz[b] - p).norm()))
                .filter(|&k| (pz[k] - p).norm() < 1e-3 * p.norm());
            let tol = if partner.is_some() { 1e-5 } else { 1e-8 };
            e_pole = e_pole.max(d);
            assert!(
                d < tol,
                "{name}: pole {p} vs eigenvalue {} (rel {d:e})",
                eig[j]
            );
            if let Some(k) = partner.filter(|&k| k < i) {
                let mean_p = (p + pz[k]) / 2.0;
                let mean_e = (eig[j] + eig[matched[k]]) / 2.0;
                let dm = (mean_p - mean_e).norm() / mean_p.norm();
                e_pole_mean = e_pole_mean.max(dm);
                assert!(dm < 1e-8, "{name}: pole pair mean {mean_p} vs {mean_e}");
            }
        }
        // Damping and decay from the eigenvalues, as accurate as the eigenvalues themselves.
        let tol = 1e-7f64.max(2.0 * d_loop);
        let zeta = eig
            .iter()
            .map(|e| -e.re / e.norm())
            .fold(f64::INFINITY, f64::min);
        let decay = -eig.iter().map(|e| e.re).fold(f64::NEG_INFINITY, f64::max);
        let fastest = eig.iter().map(|e| e.norm()).fold(0.0, f64::max);
        assert!(
            (zeta - r.min_damping).abs() <= tol * zeta.abs(),
            "{name}: min damping {} vs eigenvalues {zeta}",
            r.min_damping
        );
        assert!(
            (decay - r.min_decay_rate_per_s).abs() <= tol * decay.abs().max(1e-3 * fastest),
            "{name}: decay rate {} vs eigenvalues {decay}",
            r.min_decay_rate_per_s
        );
    }
    eprintln!(
        "check 10 ({n_loops} loops, {n_unstable} unstable): max of grid σ_max / verifier peak − 1: {e_hi:.2e} \
         (relative), below by at most {e_lo:.2e} dB; σ_max at the verifier's frequencies vs its peaks \
         {e_at:.2e} (relative); α·grid max − 1: {e_alpha:.2e}; poles vs \
         state-space eigenvalues {e_pole:.2e} (relative; pair means {e_pole_mean:.2e})"
    );
}

/// The paper's K, T1, T2 of a loop built from them (every loop of this file): the second
/// methods here rebuild Q from them on their own.
fn lp_of(rs: &RateSensor) -> LoopParams {
    rs.controller
        .as_pi_double_lag()
        .expect("the loops of these tests are the paper's")
}
