//! The 2×2 verifier of an asymmetric unit (`verify::unit`) against python-control on the
//! real 2×2 system built independently in Python from the parameters alone
//! (tests/python/unit_verify_ref.py): poles of the interconnected closed loop, loop-at-a-time
//! margins of the SISO loop broken at each torquer with the other channel closed
//! (control.stability_margins, every crossing), σ_max peaks of S, T and (S − T)/2 by numpy
//! SVD on a dense grid (refined), the simultaneous margins from numpy's eigenvalues of the
//! 2×2 L(jω) (every eigenlocus crossing), and per axis the bandwidth, main peak, cross error at
//! 20 Hz and worst cross error over 0-50 Hz, and the unit step of each axis's main output
//! (control.step_response: overshoot, peak and settling time, final value).
//!
//! Units: examples/unit_mg4.yaml (torquer gains +2 % / −2 %) closed by results/mg4's design,
//! the same unit with results/mg4_comp's design and compensator, and a unit 10 % apart.
//! DTG_PY_DUMP=prefix keeps the script's input as prefix.unitverify.in.json. Python-control
//! or numpy missing: the test FAILS and says to run `.ci/run`.

mod common;
use dtg_synth::format::yaml;
use dtg_synth::model::unit::{Axis, UnitLoop};
use dtg_synth::verify::unit::{verify_unit, worst_cross_error_pct, Outputs, UnitMetrics};
use num_complex::Complex64 as C;
use serde_json::{json, Value};
use std::path::Path;

const BAND_HZ: [f64; 2] = [0.0, 50.0];
const CROSS_AT_HZ: [f64; 2] = [20.0, 70.0];

fn repo(p: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

/// The unit file closed by a design file's loop (and its compensator, if any).
fn unit_loop(unit: &str, design: &str, scale_y: f64) -> UnitLoop {
    let d = yaml::read_design(&repo(design)).unwrap();
    let mut u = yaml::read_unit(&repo(unit))
        .unwrap()
        .into_unit(d.gyro.implied_amplifier_gain(d.controller.gain()));
    u.amplifier_gain[1] *= scale_y;
    UnitLoop::new(u, &d.controller, d.compensator.clone())
}

fn cases() -> Vec<(&'static str, UnitLoop)> {
    vec![
        (
            "mg4",
            unit_loop("examples/unit_mg4.yaml", "results/mg4/design.yaml", 1.0),
        ),
        (
            "mg4_comp",
            unit_loop(
                "examples/unit_mg4.yaml",
                "results/mg4_comp/design.yaml",
                1.0,
            ),
        ),
        (
            "mg4_10pct",
            unit_loop("examples/unit_mg4.yaml", "results/mg4/design.yaml", 0.9),
        ),
    ]
}

fn input_of(id: &str, ul: &UnitLoop, m: &UnitMetrics) -> Value {
    let k = ul.unit.loop_gains();
    let comp = ul
        .compensator
        .as_ref()
        .map(|c| json!({"num": c.num, "den": c.den}));
    let tau = std::f64::consts::TAU;
    // The python side rebuilds the paper's W(s) from T1, T2 on its own.
    let w = ul.shape.as_pi_double_lag().expect("the paper's loop");
    json!({"id": id, "A": ul.unit.a, "H": ul.unit.h, "Kx": k[0], "Ky": k[1], "T1": w.t1,
           "T2": w.t2, "comp": comp, "cross_at_hz": CROSS_AT_HZ, "band_hz": BAND_HZ,
           "range_rad_s": [m.freq_range_hz[0] * tau, m.freq_range_hz[1] * tau]})
}

/// Relative difference, and the largest seen per kind of figure.
struct Worst(Vec<(&'static str, f64)>);

impl Worst {
    fn check(&mut self, kind: &'static str, got: f64, want: f64, tol: f64, what: &str) {
        let e = (got - want).abs() / want.abs().max(1e-300);
        assert!(e <= tol, "{what} {kind}: {got} vs {want} ({e:e})");
        match self.0.iter_mut().find(|(k, _)| *k == kind) {
            Some(w) => w.1 = w.1.max(e),
            None => self.0.push((kind, e)),
        }
    }
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

#[test]
fn asymmetric_unit_agrees_with_python_control() {
    let cases = cases();
    let metrics: Vec<UnitMetrics> = cases
        .iter()
        .map(|(_, ul)| verify_unit(ul, &CROSS_AT_HZ))
        .collect();
    let input = Value::Array(
        cases
            .iter()
            .zip(&metrics)
            .map(|((id, ul), m)| input_of(id, ul, m))
            .collect(),
    );
    if let Ok(prefix) = std::env::var("DTG_PY_DUMP") {
        std::fs::write(format!("{prefix}.unitverify.in.json"), input.to_string()).unwrap();
    }
    let v = common::run_python_json("unit_verify_ref.py", &[], &input);
    let mut w = Worst(Vec::new());
    let mut step_worst = [0.0f64; 4];
    for (((id, ul), m), py) in cases
        .iter()
        .zip(&metrics)
        .zip(v["units"].as_array().unwrap())
    {
        assert!(m.stable, "{id}");
        // the channels really differ
        let k = ul.unit.loop_gains();
        assert!((k[0] / k[1] - 1.0).abs() > 0.03, "{id}: {k:?}");
        // poles
        let pp: Vec<C> = py["poles"]
            .as_array()
            .unwrap()
            .iter()
            .map(|z| C::new(f(&z[0]), f(&z[1])))
            .collect();
        assert_eq!(pp.len(), m.poles.len(), "{id}");
        for p in &pp {
            let d = m
                .poles
                .iter()
                .map(|q| (C::new(q.re, q.im) - p).norm())
                .fold(f64::INFINITY, f64::min);
            w.check("pole", p.norm() + d, p.norm(), 1e-8, id);
        }
        for ch in [Axis::X, Axis::Y] {
            let (ours, theirs) = (&m.loop_at_a_time[ch.index()], &py["margins"][ch.index()]);
            let what = format!("{id} channel {ch:?}");
            // every crossing python-control finds within the verifier's range, and no other
            // (past it, |L| ~ 1e-30: python finds a phase crossing of the new MG-4 loop at
            // 1.05e11 Hz there)
            let [lo, hi] = m.freq_range_hz;
            let in_range = |key: &str| -> Vec<f64> {
                theirs[key]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(f)
                    .filter(|&x| x > lo && x < hi)
                    .collect()
            };
            let (pg, pp) = (
                in_range("gain_crossings_hz"),
                in_range("phase_crossings_hz"),
            );
            assert_eq!(
                ours.gain_crossings.len(),
                pg.len(),
                "{what}: {ours:?} {theirs}"
            );
            assert_eq!(
                ours.phase_crossings.len(),
                pp.len(),
                "{what}: {ours:?} {theirs}"
            );
            for (c, x) in ours.gain_crossings.iter().zip(&pg) {
                w.check("crossing Hz", c.freq_hz, *x, 1e-8, &what);
            }
            for (c, x) in ours.phase_crossings.iter().zip(&pp) {
                w.check("crossing Hz", c.freq_hz, *x, 1e-8, &what);
            }
            w.check(
                "gm dB",
                ours.gain_margin_db.unwrap(),
                f(&theirs["gm_db"]),
                1e-8,
                &what,
            );
            w.check(
                "pm deg",
                ours.phase_margin_deg.unwrap(),
                f(&theirs["pm_deg"]),
                1e-8,
                &what,
            );
        }
        // simultaneous margins: every eigenlocus crossing numpy finds, and no other
        let (ours, theirs) = (&m.simultaneous, &py["simultaneous"]);
        let list = |key: &str| -> Vec<f64> {
            let lo = m.freq_range_hz[0];
            theirs[key]
                .as_array()
                .unwrap()
                .iter()
                .map(f)
                .filter(|&x| x > lo)
                .collect()
        };
        let mut og: Vec<f64> = ours.gain_crossings.iter().map(|c| c.freq_hz).collect();
        let mut op: Vec<f64> = ours.phase_crossings.iter().map(|c| c.freq_hz).collect();
        og.sort_by(f64::total_cmp);
        op.sort_by(f64::total_cmp);
        let (tg, tp) = (list("gain_crossings_hz"), list("phase_crossings_hz"));
        assert_eq!(og.len(), tg.len(), "{id} simultaneous: {og:?} {tg:?}");
        assert_eq!(op.len(), tp.len(), "{id} simultaneous: {op:?} {tp:?}");
        for (a, b) in og.iter().zip(&tg).chain(op.iter().zip(&tp)) {
            w.check("simultaneous crossing Hz", *a, *b, 1e-8, id);
        }
        w.check(
            "simultaneous gm dB",
            ours.gain_margin_db.unwrap(),
            f(&theirs["gm_db"]),
            1e-8,
            id,
        );
        w.check(
            "simultaneous pm deg",
            ours.phase_margin_deg.unwrap(),
            f(&theirs["pm_deg"]),
            1e-8,
            id,
        );
        // the asymmetry shows in the margins
        let (gx, gy) = (
            m.loop_at_a_time[0].gain_margin_db.unwrap(),
            m.loop_at_a_time[1].gain_margin_db.unwrap(),
        );
        assert!((gx - gy).abs() > 0.1, "{id}: {gx} {gy}");
        let r = &m.robustness;
        let lin = |db: f64| 10f64.powf(db / 20.0);
        let sg = &py["sigma"];
        w.check(
            "sigma peak",
            lin(r.sensitivity.peak_db),
            f(&sg["S"]["peak"]),
            1e-9,
            id,
        );
        w.check(
            "sigma peak",
            lin(r.complementary.peak_db),
            f(&sg["T"]["peak"]),
            1e-9,
            id,
        );
        w.check(
            "sigma peak",
            1.0 / r.disk.alpha,
            f(&sg["D"]["peak"]),
            1e-9,
            id,
        );
        w.check(
            "sigma Hz",
            r.sensitivity.freq_hz,
            f(&sg["S"]["hz"]),
            1e-5,
            id,
        );
        let which = if ul.compensator.is_some() {
            Outputs::Compensated
        } else {
            Outputs::Loop
        };
        let roots: Vec<C> = m.poles.iter().map(|p| C::new(p.re, p.im)).collect();
        for ax in [Axis::X, Axis::Y] {
            let (am, pa) = (&m.outputs()[ax.index()], &py["axes"][ax.index()]);
            let what = format!("{id} axis {ax:?}");
            let bw = am.bandwidth_hz.unwrap();
            w.check("bandwidth", bw, f(&pa["bandwidth_hz"]), 1e-10, &what);
            w.check("peak dB", am.peak_db, f(&pa["peak_db"]), 1e-8, &what);
            for (i, (fz, v)) in am.cross_error_pct.iter().enumerate() {
                assert_eq!(*fz, CROSS_AT_HZ[i]);
                w.check("cross", *v, f(&pa["cross_pct"][i]), 1e-10, &what);
            }
            let (_, worst) = worst_cross_error_pct(ul, which, ax, BAND_HZ, &roots);
            w.check("worst cross", worst, f(&pa["worst_cross_pct"]), 1e-9, &what);
            // step: python-control's sampled response (N_STEP points over ten time constants,
            // parabola at the peak, linear interpolation at the band) against the exact modes.
            // Both interpolations err by O(dt²): times within half a sample dt, overshoot
            // within 1e-4 points (measured: 1.0e-6 points, 0.04 dt), final value 1e-9
            let (st, ps) = (&am.step, &pa["step"]);
            let dt = f(&ps["dt_s"]);
            let d_os = (st.overshoot_pct - f(&ps["overshoot_pct"])).abs();
            let d_tp = (st.peak_time_s - f(&ps["peak_time_s"])).abs();
            let d_ts = (st.settling_time_s.unwrap() - f(&ps["settling_time_s"])).abs();
            assert!(d_os <= 1e-4, "{what} overshoot: {st:?} vs {ps}");
            assert!(
                d_tp <= 0.5 * dt && d_ts <= 0.5 * dt,
                "{what} times: {st:?} vs {ps}"
            );
            assert!(st.overshoot_pct > 1.0, "{what}: an overshoot to compare");
            w.check(
                "step final value",
                st.final_value,
                f(&ps["final_value"]),
                1e-9,
                &what,
            );
            step_worst = [
                step_worst[0].max(d_os),
                step_worst[1].max(d_tp / dt),
                step_worst[2].max(d_ts / dt),
                step_worst[3].max(dt),
            ];
        }
    }
    eprintln!("python-control {}", v["versions"]);
    eprintln!(
        "step vs control.step_response: overshoot {:e} points, peak time {:e} dt, settling {:e} dt (dt <= {:e} s)",
        step_worst[0], step_worst[1], step_worst[2], step_worst[3]
    );
    for (k, e) in &w.0 {
        eprintln!("worst relative difference, {k}: {e:e}");
    }
}
