//! Consistency of the DTG model (src/model.rs, src/poly.rs, src/catalog.rs) against
//! independent references written here by hand:
//!
//! 1. paper eq. 4 closed forms vs the complex-loop form vs the real-polynomial TFs;
//! 2. eq. 3/4 solved directly from eq. 2 (hand-written 2x2 Cramer solve);
//! 3. closed-loop characteristic polynomial vs the complex quintic
//!    p(s) = j A s² D_Q + H s D_Q + N_Q and its conjugate (hand-written Aberth solver);
//! 4. low-frequency limits derived by hand; Table 1 gains K = K_as·K_amp·K_tq by hand.

use dtg_synth::model::catalog;
use dtg_synth::model::{Gyro, LoopParams, RateSensor};
use num_complex::Complex64 as C;

mod common;
use common::*;
use std::f64::consts::PI;

// ---------------------------------------------------------------------------------------
// Shared helpers: tests/common (loop generator, Aberth root finder).

/// Q(s) = K (T1 s + 1) / (T1 s (T2 s + 1)²), written out here (not RateSensor::q).
fn q_by_hand(rs: &RateSensor, s: C) -> C {
    let LoopParams { k, t1, t2 } = lp_of(rs);
    let lag = C::new(1.0, 0.0) + s * t2;
    (C::new(1.0, 0.0) + s * t1) * k / (s * t1 * lag * lag)
}

/// Match two root sets one-to-one (greedy, nearest first): (index in a, index in b,
/// relative distance) for every pair.
fn match_pairs(a: &[C], b: &[C]) -> Vec<(usize, usize, f64)> {
    assert_eq!(a.len(), b.len(), "root counts differ: {a:?} vs {b:?}");
    let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            pairs.push(((x - y).norm() / x.norm().max(y.norm()), i, j));
        }
    }
    pairs.sort_by(|p, q| p.0.total_cmp(&q.0));
    let (mut ua, mut ub) = (vec![false; a.len()], vec![false; b.len()]);
    let mut out = Vec::new();
    for (d, i, j) in pairs {
        if !ua[i] && !ub[j] {
            ua[i] = true;
            ub[j] = true;
            out.push((i, j, d));
        }
    }
    assert_eq!(out.len(), a.len());
    out
}

fn match_roots(a: &[C], b: &[C]) -> f64 {
    match_pairs(a, b).iter().map(|p| p.2).fold(0.0, f64::max)
}

// ---------------------------------------------------------------------------------------

fn all_loops() -> Vec<RateSensor> {
    let mut v = catalog_loops();
    v.extend(random_loops(20, 0x9E37_79B9_7F4A_7C15));
    v
}

/// Points where the three forms are compared: 200 log-spaced frequencies 0.01 Hz..10 kHz
/// on the axis, plus off-axis points s = r·e^{jθ} in both half-planes.
fn test_points() -> Vec<C> {
    let mut pts: Vec<C> = (0..200)
        .map(|i| {
            let f = 0.01 * 10f64.powf(6.0 * i as f64 / 199.0);
            C::new(0.0, 2.0 * PI * f)
        })
        .collect();
    for &r in &[0.7, 30.0, 450.0, 2800.0, 2.1e4] {
        for &deg in &[20.0f64, 70.0, 110.0, 160.0, -45.0, -135.0] {
            pts.push(C::from_polar(r, deg.to_radians()));
        }
    }
    pts
}

/// Check 1: eq. 4 closed forms vs complex-loop form vs real-polynomial TFs.
#[test]
fn main_and_cross_three_forms_agree() {
    let mut worst_cf = [0.0f64; 2]; // complex form vs eq. 4 (main, cross)
    let mut worst_tf = [0.0f64; 2]; // polynomial TFs vs eq. 4
    let mut worst_cf_strict: f64 = 0.0; // cross, complex form, plain relative
    for rs in all_loops() {
        let (mn, md) = rs.main_tf();
        let (cn, cd) = rs.cross_tf();
        for s in test_points() {
            let ch = rs.channels(s);
            // Complex-loop form. For a real input on x, W_meas = G·w_x with G = main + j·cross
            // (main, cross real-coefficient), so main(s) = (G(s) + conj G(conj s))/2 and
            // cross(s) = (G(s) - conj G(conj s))/(2j); on the axis conj s = -jw (DESIGN.md).
            let g = rs.complex_gain(s);
            let gc = rs.complex_gain(s.conj()).conj();
            let main_cf = (g + gc) / 2.0;
            let cross_cf = (g - gc) / (2.0 * C::i());
            let main_tf = mn.eval(s) / md.eval(s);
            let cross_tf = cn.eval(s) / cd.eval(s);
            // The complex form gets cross as a difference of two numbers of size |G|: where
            // |cross| ≪ |G| (high frequency, |cross/main| ~ Q/(A s²) down to 1e-8) its rounding
            // error is ~eps·|G|, so that one comparison is relative to max(|cross|, 1e-5·|G|).
            let cross_cf_err = (cross_cf - ch.cross).norm() / ch.cross.norm().max(1e-5 * g.norm());
            let e = [
                rel(main_cf, ch.main),
                cross_cf_err,
                rel(main_tf, ch.main),
                rel(cross_tf, ch.cross),
            ];
            worst_cf[0] = worst_cf[0].max(e[0]);
            worst_cf[1] = worst_cf[1].max(e[1]);
            worst_cf_strict = worst_cf_strict.max(rel(cross_cf, ch.cross));
            worst_tf[0] = worst_tf[0].max(e[2]);
            worst_tf[1] = worst_tf[1].max(e[3]);
            assert!(
                e.iter().all(|&x| x < 1e-9),
                "{} at s = {s}: rel errors {e:?}; eq4 main {} cross {}, cf {main_cf} {cross_cf}, tf {main_tf} {cross_tf}",
                rs.gyro.name,
                ch.main,
                ch.cross
            );
        }
    }
    eprintln!(
        "check 1: max rel |complex form - eq4|: main {:.2e}, cross {:.2e} (plain relative {:.2e})",
        worst_cf[0], worst_cf[1], worst_cf_strict
    );
    eprintln!(
        "check 1: max rel |poly TF - eq4|:      main {:.2e}, cross {:.2e}",
        worst_tf[0], worst_tf[1]
    );
}

/// Check 2: eq. (3)/(4) directly from eq. (2). With w_x = 1, w_y = 0, eq. (2) reads
///   A s² α + (H s + Q) β = -A s
///  -(H s + Q) α + A s² β =  H
/// Solve by Cramer's rule; w_x_meas = -Q α / H, w_y_meas = -Q β / H (DESIGN.md signs).
#[test]
fn eq2_solved_by_hand_gives_channels() {
    let mut worst = [0.0f64; 2];
    let mut worst_strict: f64 = 0.0;
    for rs in all_loops() {
        let (a, h) = (rs.gyro.a, rs.gyro.h);
        for s in test_points() {
            let q = q_by_hand(&rs, s);
            let (m11, m12, m21, m22) = (a * s * s, h * s + q, -(h * s + q), a * s * s);
            let (r1, r2) = (-a * s, C::new(h, 0.0));
            let det = m11 * m22 - m12 * m21;
            let alpha = (r1 * m22 - m12 * r2) / det;
            let beta = (m11 * r2 - m21 * r1) / det;
            // Residual of the 2x2 system itself.
            let res =
                (m11 * alpha + m12 * beta - r1).norm() + (m21 * alpha + m22 * beta - r2).norm();
            assert!(res <= 1e-9 * (h + (a * s).norm()), "residual {res}");
            let wx_meas = -q * alpha / h;
            let wy_meas = -q * beta / h;
            let ch = rs.channels(s);
            // Cramer's numerator for β, A s² H - (H s + Q) A s, cancels down to -A Q s: where
            // |β| ≪ |α| its rounding error is ~eps·|α|, so β is compared relative to
            // max(|β|, 1e-5·|α|) (the plain relative error is reported too).
            let e = [
                rel(wx_meas, ch.main),
                (wy_meas - ch.cross).norm() / ch.cross.norm().max(1e-5 * wx_meas.norm()),
            ];
            worst[0] = worst[0].max(e[0]);
            worst[1] = worst[1].max(e[1]);
            worst_strict = worst_strict.max(rel(wy_meas, ch.cross));
            assert!(
                e[0] < 1e-9 && e[1] < 1e-9,
                "{} at {s}: eq2 {wx_meas} {wy_meas} vs channels {} {}",
                rs.gyro.name,
                ch.main,
                ch.cross
            );
        }
        // With these signs the main channel tends to +1 at DC (not -1).
        let s0 = C::new(0.0, 1e-6);
        let q = q_by_hand(&rs, s0);
        let det = a * a * s0 * s0 * s0 * s0 + (h * s0 + q) * (h * s0 + q);
        let alpha = (-a * s0 * a * s0 * s0 - (h * s0 + q) * h) / det;
        let main0 = -q * alpha / h;
        assert!(
            (main0 - 1.0).norm() < 1e-9,
            "{}: main(0) from eq. 2 = {main0}",
            rs.gyro.name
        );
    }
    eprintln!(
        "check 2: max rel |eq2 solve - channels()|: main {:.2e}, cross {:.2e} (plain relative {:.2e})",
        worst[0], worst[1], worst_strict
    );
}

/// Check 3: characteristic polynomial = p(s)·p̄(s), p(s) = jA s² D_Q + H s D_Q + N_Q, p̄ with
/// conjugated coefficients; its roots (Poly::roots) = roots of p ∪ roots of p̄ (Aberth here).
#[test]
fn characteristic_poly_factors_into_complex_quintics() {
    let mut worst_coef: f64 = 0.0;
    let mut worst_root: f64 = 0.0;
    let mut worst_conj: f64 = 0.0;
    let (mut worst_cluster, mut worst_centroid): (f64, f64) = (0.0, 0.0);
    let mut rng = XorShift(0x1234_5678_9ABC_DEF1);
    let mut loops = all_loops();
    // A few more random loops with wider parameter spread.
    let cat = catalog::all();
    for i in 0..10 {
        let e = &cat[i % 5];
        let gyro = Gyro {
            a: e.gyro.a * rng.factor(1.0),
            h: e.gyro.h * rng.factor(1.0),
            ..e.gyro.clone()
        };
        let lp = LoopParams {
            k: e.lp.k * rng.factor(1.0),
            t1: e.lp.t1 * rng.factor(1.0),
            t2: e.lp.t2 * rng.factor(0.7),
        };
        loops.push(RateSensor::new(gyro, lp));
    }
    for rs in &loops {
        let (a, h) = (rs.gyro.a, rs.gyro.h);
        let LoopParams { k, t1, t2 } = lp_of(rs);
        let re = |x: f64| C::new(x, 0.0);
        // By hand, ascending powers: N_Q = K + K T1 s; D_Q = T1 s + 2 T1 T2 s² + T1 T2² s³.
        let nq = vec![re(k), re(k * t1)];
        let dq = vec![re(0.0), re(t1), re(2.0 * t1 * t2), re(t1 * t2 * t2)];
        let ja_s2 = vec![re(0.0), re(0.0), C::new(0.0, a)];
        let h_s = vec![re(0.0), re(h)];
        let p = cpoly_add(
            &cpoly_add(&cpoly_mul(&ja_s2, &dq), &cpoly_mul(&h_s, &dq)),
            &nq,
        );
        let pbar: Vec<C> = p.iter().map(|c| c.conj()).collect();
        assert_eq!(p.len(), 6, "p is a quintic");
        let prod = cpoly_mul(&p, &pbar);
        let char_poly = rs.characteristic_poly();
        let cc = char_poly.ascending();
        assert_eq!(cc.len(), prod.len(), "{}: degree", rs.gyro.name);
        // Coefficient by coefficient, relative to the coefficient's scale of terms.
        for (i, (&x, y)) in cc.iter().zip(&prod).enumerate() {
            let scale = (0..=i)
                .map(|m| {
                    p.get(m).map_or(0.0, |u| u.norm()) * pbar.get(i - m).map_or(0.0, |u| u.norm())
                })
                .sum::<f64>();
            let e = ((x - y.re).abs() + y.im.abs()) / scale;
            worst_coef = worst_coef.max(e);
            assert!(
                e < 1e-12,
                "{} coefficient s^{i}: char {x} vs p·p̄ {y}",
                rs.gyro.name
            );
        }
        let rp = aberth_roots(&p);
        let rpbar = aberth_roots(&pbar);
        // Sanity of the hand solver: residuals and p̄'s roots = conj of p's.
        for z in &rp {
            let (v, _) = cpoly_eval(&p, *z);
            let mag: f64 = p
                .iter()
                .enumerate()
                .map(|(i, c)| c.norm() * z.norm().powi(i as i32))
                .sum();
            assert!(
                v.norm() <= 1e-12 * mag,
                "aberth residual {} at {z}",
                v.norm() / mag
            );
        }
        let conj: Vec<C> = rp.iter().map(|z| z.conj()).collect();
        worst_conj = worst_conj.max(match_roots(&conj, &rpbar));
        let mut mine = rp.clone();
        mine.extend(rpbar);
        let theirs = char_poly.roots();
        let pairs = match_pairs(&mine, &theirs);
        for &(i, j, d) in &pairs {
            if d < 1e-7 {
                worst_root = worst_root.max(d);
                continue;
            }
            // Only allowed for a near-double root of the real decic: a root of p close to
            // the real axis and its conjugate (root of p̄), separation < 1e-4 relative. Such
            // a pair is ill-conditioned in the expanded polynomial (error ~ sqrt(eps)), but
            // its mean (the cluster's centroid) is well-conditioned.
            let partner = (0..mine.len())
                .filter(|&m| m != i)
                .min_by(|&x, &y| {
                    (mine[x] - mine[i])
                        .norm()
                        .total_cmp(&(mine[y] - mine[i]).norm())
                })
                .unwrap();
            let sep = (mine[partner] - mine[i]).norm() / mine[i].norm();
            let jp = pairs.iter().find(|p| p.0 == partner).unwrap().1;
            let centroid_err = rel(
                (mine[i] + mine[partner]) / 2.0,
                (theirs[j] + theirs[jp]) / 2.0,
            );
            worst_cluster = worst_cluster.max(d);
            worst_centroid = worst_centroid.max(centroid_err);
            assert!(
                sep < 1e-4 && d < 1e-5 && centroid_err < 1e-9,
                "{} K={k} T1={t1} T2={t2}: root {} vs {} differ by {d:.2e} (cluster sep {sep:.1e}, centroid {centroid_err:.1e})\n quintic {mine:?}\n Poly::roots {theirs:?}",
                rs.gyro.name, mine[i], theirs[j]
            );
        }
    }
    eprintln!(
        "check 3: max coefficient rel diff {worst_coef:.2e}; max root rel diff {worst_root:.2e} (isolated); \
         near-double pairs: {worst_cluster:.2e} (centroid {worst_centroid:.2e}); conj check {worst_conj:.2e}"
    );
}

/// Check 4a: main(0) → 1, and the leading low-frequency cross term cross ≈ A s / H.
/// By hand from eq. 4: cross = Q² A s / (H Δ0) with Δ0 = A² s⁴ + (H s + Q)² → Q² when
/// |Q| ≫ |H s|, A|s|² ≪ |Q|, so cross → A s / H (positive imaginary on the axis).
#[test]
fn low_frequency_limits_by_hand() {
    let mut worst_main: f64 = 0.0;
    let mut worst_cross: f64 = 0.0;
    for rs in all_loops() {
        let (a, h) = (rs.gyro.a, rs.gyro.h);
        let main0 = rs.channels(C::new(0.0, 1e-6)).main;
        worst_main = worst_main.max((main0 - 1.0).norm());
        assert!(
            (main0 - 1.0).norm() < 1e-9,
            "{}: main(j1e-6) = {main0}",
            rs.gyro.name
        );
        // Exactly at s = 0 from the real polynomials: K · H K / (H K²) = 1.
        let (mn, md) = rs.main_tf();
        let dc = mn.ascending()[0] / md.ascending()[0];
        assert!(
            (dc - 1.0).abs() < 1e-12,
            "{}: main_tf(0) = {dc}",
            rs.gyro.name
        );
        // cross(0) = 0 exactly (the s factor).
        assert_eq!(rs.cross_tf().0.ascending()[0], 0.0);

        let w = 1e-3 * (1.0 / lp_of(&rs).t1).min(lp_of(&rs).k / h);
        let s = C::new(0.0, w);
        let cross = rs.channels(s).cross;
        let e_mag = (cross.norm() / (a * w / h) - 1.0).abs();
        let e_cplx = rel(cross / s, C::new(a / h, 0.0));
        worst_cross = worst_cross.max(e_mag.max(e_cplx));
        assert!(
            e_mag < 1e-3 && e_cplx < 1e-3,
            "{}: |cross(j{w})| = {} vs A w/H = {}",
            rs.gyro.name,
            cross.norm(),
            a * w / h
        );
    }
    eprintln!("check 4: max |main(j1e-6) - 1| {worst_main:.2e}; max rel |cross - A s/H| {worst_cross:.2e}");
}

/// Check 4b: Table 1 as printed, and the catalog gains K = K_as·K_amp·K_tq by hand.
#[test]
fn catalog_table1_and_gains_by_hand() {
    // (name, A, H, K_as, K_tq, K_amp, T1, T2, K = K_as·K_amp·K_tq computed by hand)
    let table = [
        ("GVK-3", 16.9e-6, 280e-4, 8.6, 0.25, 4.5, 2e-2, 1e-3, 9.675), // 8.6·4.5·0.25
        (
            "GVK-6", 9.5e-6, 200e-4, 15.5, 9.2e-3, 30.0, 5e-2, 8e-4, 4.278,
        ), // 15.5·30·0.0092
        (
            "GVK-16", 10.65e-7, 15e-4, 8.6, 1.3e-2, 5.0, 3e-2, 15e-4, 0.559,
        ), // 8.6·5·0.013
        ("MG-4", 5e-7, 15e-4, 6.0, 1.3e-2, 4.0, 1.5e-2, 1e-3, 0.312),  // 6·4·0.013
        (
            "KIND 05-91",
            8.75e-7,
            43.6e-4,
            8.3,
            1.2e-2,
            35.0,
            1e-1,
            6e-4,
            3.486,
        ), // 8.3·35·0.012
    ];
    let all = catalog::all();
    assert_eq!(all.len(), 5);
    for (e, t) in all.iter().zip(table.iter()) {
        let (name, a, h, kas, ktq, kamp, t1, t2, k) = *t;
        assert_eq!(e.gyro.name, name);
        let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * y.abs();
        assert!(close(e.gyro.a, a) && close(e.gyro.h, h), "{name} A/H");
        assert!(close(e.gyro.angle_sensor_gain, kas), "{name} K_as");
        assert!(close(e.gyro.torquer_gain, ktq), "{name} K_tq");
        assert!(close(e.gyro.amplifier_gain, kamp), "{name} K_amp");
        assert!(close(e.lp.t1, t1) && close(e.lp.t2, t2), "{name} T1/T2");
        assert!(close(e.lp.k, k), "{name}: K = {} vs by hand {k}", e.lp.k);
        assert!(close(e.gyro.catalog_gain(), k));
        assert!(close(e.gyro.implied_amplifier_gain(k), kamp));
    }
}

/// The paper's K, T1, T2 of a loop built from them: the closed forms here use them.
fn lp_of(rs: &RateSensor) -> LoopParams {
    rs.controller
        .as_pi_double_lag()
        .expect("the loops of these tests are the paper's")
}
