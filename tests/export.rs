//! `dtg-synth export`: the python-control script's `--check` figures (every metric the design
//! file reports) against `dtg-synth verify --json`; the JSON state space against the
//! verifier's channels and poles; the MATLAB script's numbers parsed back; determinism; bad inputs.
//!
//! Python policy as tests/python_reference.rs: python3 with python-control 0.10.2, numpy and
//! scipy is required (`.ci/run` installs them); missing, the test FAILS and says so.

mod common;
use common::cli::{export_to, run};
use dtg_synth::format::{export, yaml};
use dtg_synth::model::{catalog, Compensator, RateSensor};
use dtg_synth::spec::DesignFile;
use dtg_synth::verify;
use nalgebra::DMatrix;
use num_complex::Complex64;
use serde_json::Value;
use std::f64::consts::TAU;
use std::path::{Path, PathBuf};

fn root(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

/// The catalog MG-4 loop (Table 1) as a design file, without requirements.
fn catalog_design(dir: &Path) -> PathBuf {
    let e = catalog::find("MG-4").unwrap();
    let lp = e.lp;
    let p = dir.join("mg4_catalog.yaml");
    let text = format!(
        "name: mg4-catalog\ngyro: MG-4\nloop:\n  K: {:e}\n  T1: {:e}\n  T2: {:e}\n",
        lp.k, lp.t1, lp.t2
    );
    std::fs::write(&p, text).unwrap();
    p
}

/// The three designs of the acceptance: catalog MG-4, results/mg4, results/mg4_comp.
fn designs(dir: &Path) -> Vec<PathBuf> {
    vec![
        catalog_design(dir),
        root("results/mg4/design.yaml"),
        root("results/mg4_comp/design.yaml"),
    ]
}

fn read(p: &Path) -> DesignFile {
    yaml::read_design(p).unwrap_or_else(|e| panic!("{e}"))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn f(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("no number {key} in {v}"))
}

/// Python --check figures against verify --json: every metric the design file reports
/// (margins, crossings, poles, bandwidth, cross error; tolerances 1e-6 relative, 1e-3° for
/// the loop-at-a-time phase margins; the rest in [`robustness_and_step`]).
fn compare(id: &str, py: &Value, vj: &Value, comp: bool) {
    let m = &vj["metrics"];
    let (pl, vl) = (&py["loop_at_a_time"], &m["loop_at_a_time"]);
    assert_eq!(py["stable"], m["stable"], "{id}: stable");
    assert_eq!(py["n_states"], 10, "{id}");
    for (k, tol) in [
        ("gain_margin_db", 1e-6),
        ("gain_margin_hz", 1e-6),
        ("phase_margin_hz", 1e-6),
    ] {
        if vl[k].is_null() {
            // No phase crossing: no gain margin on either side.
            assert!(pl[k].is_null(), "{id}: {k}: python {} verify none", pl[k]);
            continue;
        }
        let d = rel(f(pl, k), f(vl, k));
        assert!(
            d < tol,
            "{id}: {k}: python {} verify {} ({d:e})",
            pl[k],
            vl[k]
        );
    }
    let dpm = (f(pl, "phase_margin_deg") - f(vl, "phase_margin_deg")).abs();
    assert!(
        dpm < 1e-3,
        "{id}: phase margin: {} vs {}",
        pl["phase_margin_deg"],
        vl["phase_margin_deg"]
    );
    for (key, what, tol_abs) in [
        ("phase_crossings", "gain_margin_db", 1e-6),
        ("gain_crossings", "phase_margin_deg", 1e-3),
    ] {
        let (a, b) = (pl[key].as_array().unwrap(), vl[key].as_array().unwrap());
        assert_eq!(a.len(), b.len(), "{id}: {key}: python {a:?} verify {b:?}");
        for (x, y) in a.iter().zip(b) {
            assert!(
                rel(f(x, "freq_hz"), f(y, "freq_hz")) < 1e-6,
                "{id}: {key} {x} {y}"
            );
            assert!(
                (f(x, what) - f(y, what)).abs() < tol_abs,
                "{id}: {key} {x} {y}"
            );
        }
    }
    assert_eq!(pl["unconfirmed_rad_s"].as_array().unwrap().len(), 0, "{id}");
    let bw = [
        ("bandwidth_hz", "bandwidth_hz"),
        (
            "loop_bandwidth_hz",
            if comp {
                "loop_bandwidth_hz"
            } else {
                "bandwidth_hz"
            },
        ),
    ];
    for (pk, vk) in bw {
        let d = rel(f(py, pk), f(m, vk));
        assert!(
            d < 1e-6,
            "{id}: {pk}: python {} verify {} ({d:e})",
            py[pk],
            m[vk]
        );
    }
    let loop_key = if comp {
        "loop_cross_error_pct"
    } else {
        "cross_error_pct"
    };
    for (pk, vk) in [
        ("cross_error_pct", "cross_error_pct"),
        ("loop_cross_error_pct", loop_key),
    ] {
        let d = rel(f(&py[pk], "20"), f(&m[vk], "20"));
        assert!(
            d < 1e-6,
            "{id}: {pk}: python {} verify {} ({d:e})",
            py[pk],
            m[vk]
        );
    }
    // Poles: every verifier pole has a python eigenvalue within 1e-6 |p| (one to one).
    let ours: Vec<Complex64> = m["poles"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| Complex64::new(f(p, "re"), f(p, "im")))
        .collect();
    let theirs: Vec<Complex64> = py["poles"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| Complex64::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
        .collect();
    assert_poles_match(id, &ours, &theirs, 1e-6);
    let d = rel(f(py, "max_pole_re_per_s"), -f(m, "min_decay_rate_per_s"));
    assert!(d < 1e-6, "{id}: max Re p ({d:e})");
    robustness_and_step(id, py, m, comp);
    for (k, v) in py["deviations_rel"].as_object().unwrap() {
        assert!(
            v.as_f64().unwrap() < 1e-9,
            "{id}: python's {k} deviates by {v}"
        );
    }
}

/// The rest of what the design file reports, python's figures against the verifier's:
/// main-channel peak, simultaneous margins and every crossing, balanced disk margin
/// (python-control's `disk_margins`), the sigma_max peaks of S and T, damping, decay,
/// step overshoot, peak and settling time, with and without the compensator. Values within
/// 1e-6 relative (1e-6 deg for angles); frequencies of sharp peaks and crossings 1e-6
/// relative. The location of a flat maximum is defined only to about the square root of
/// the machine epsilon of its value: the main-channel peak frequency (a maximum of 0.1 dB
/// over decades) within 1e-3, the step's peak time within 1e-4.
fn robustness_and_step(id: &str, py: &Value, m: &Value, comp: bool) {
    let close = |what: &str, a: f64, b: f64, tol: f64| {
        let d = rel(a, b);
        assert!(d < tol, "{id}: {what}: python {a} verify {b} ({d:e})");
    };
    // With a compensator (results/mg4_comp: its four poles at -608/s) the verifier's
    // settling time is 1.2e-5 relative (1.1e-7 s) from python's; python's time is a root
    // of |y - y_f| = 2 % of its exact matrix-exponential response to 4e-15, the verifier's
    // lies 2.5e-6 inside the band there: the verifier's error, bounded here.
    let settling_tol = if comp { 2e-5 } else { 1e-6 };
    // Its overshoot likewise comes from the sampled response (the peak refined between
    // samples): 1.4e-6 relative from python's on the loop of the 0.2 s settling spec.
    let overshoot_tol = if comp { 5e-6 } else { 1e-6 };
    let loop_of = |k: &str| {
        if comp {
            format!("loop_{k}")
        } else {
            k.to_string()
        }
    };
    for (pk, vk, tol) in [
        ("peak_db", "peak_db".to_string(), 1e-6),
        ("peak_hz", "peak_hz".to_string(), 1e-3),
        ("loop_peak_db", loop_of("peak_db"), 1e-6),
        ("loop_peak_hz", loop_of("peak_hz"), 1e-3),
        ("disk_margin_alpha", "disk_margin_alpha".into(), 1e-6),
        ("disk_margin_db", "disk_margin_db".into(), 1e-6),
        ("disk_margin_deg", "disk_margin_deg".into(), 1e-6),
        ("sensitivity_peak_db", "sensitivity_peak_db".into(), 1e-6),
        (
            "complementary_peak_db",
            "complementary_peak_db".into(),
            1e-6,
        ),
        ("min_damping", "min_damping".into(), 1e-6),
        ("min_decay_rate_per_s", "min_decay_rate_per_s".into(), 1e-6),
        ("overshoot_pct", "overshoot_pct".into(), overshoot_tol),
        ("settling_time_s", "settling_time_s".into(), settling_tol),
        ("peak_time_s", "peak_time_s".into(), 1e-4),
        ("loop_overshoot_pct", loop_of("overshoot_pct"), 1e-6),
        ("loop_settling_time_s", loop_of("settling_time_s"), 1e-6),
        (
            "settling_time_0p1_pct_s",
            "settling_time_0p1_pct_s".into(),
            settling_tol,
        ),
        (
            "loop_settling_time_0p1_pct_s",
            loop_of("settling_time_0p1_pct_s"),
            1e-6,
        ),
    ] {
        close(pk, f(py, pk), f(m, &vk), tol);
    }
    for (pk, vk) in [
        ("disk_margin_hz", "disk_margin_hz"),
        ("sensitivity_peak_hz", "sensitivity_peak_hz"),
        ("complementary_peak_hz", "complementary_peak_hz"),
    ] {
        close(pk, f(py, pk), f(m, vk).abs(), 1e-6);
    }
    // Simultaneous margins: python's eigenvalue loci of the 2×2 loop (|Hz|) against the
    // verifier's complex loop over ±ω (signed Hz; a crossing at -ω is the conjugate
    // eigenvalue's, so its phase margin has the other sign): the crossings compared by
    // |margin| and |Hz|.
    let (ps, vs) = (&py["simultaneous"], &m["simultaneous"]);
    close(
        "simultaneous gain margin",
        f(ps, "gain_margin_db"),
        f(vs, "gain_margin_db"),
        1e-6,
    );
    close(
        "simultaneous gain margin hz",
        f(ps, "gain_margin_hz"),
        f(vs, "gain_margin_hz").abs(),
        1e-6,
    );
    close(
        "simultaneous phase margin hz",
        f(ps, "phase_margin_hz"),
        f(vs, "phase_margin_hz").abs(),
        1e-6,
    );
    let dpm = (f(ps, "phase_margin_deg") - f(vs, "phase_margin_deg")).abs();
    assert!(dpm < 1e-6, "{id}: simultaneous phase margin ({dpm:e} deg)");
    for (key, what) in [
        ("phase_crossings", "gain_margin_db"),
        ("gain_crossings", "phase_margin_deg"),
    ] {
        let sorted = |v: &Value| {
            let mut c: Vec<(f64, f64)> = v[key]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| (f(x, what).abs(), f(x, "freq_hz").abs()))
                .collect();
            c.sort_by(|a, b| a.0.total_cmp(&b.0));
            c
        };
        let (a, b) = (sorted(ps), sorted(vs));
        assert_eq!(
            a.len(),
            b.len(),
            "{id}: simultaneous {key}: python {a:?} verify {b:?}"
        );
        for (x, y) in a.iter().zip(&b) {
            assert!(
                (x.0 - y.0).abs() < 1e-6 && rel(x.1, y.1) < 1e-6,
                "{id}: simultaneous {key}: python {x:?} verify {y:?}"
            );
        }
    }
}

/// One-to-one match of two pole sets within `tol`·|p| (greedy, nearest first).
fn assert_poles_match(id: &str, want: &[Complex64], got: &[Complex64], tol: f64) {
    assert_eq!(want.len(), got.len(), "{id}: pole counts {want:?} {got:?}");
    let mut used = vec![false; got.len()];
    for p in want {
        let (j, d) = got
            .iter()
            .enumerate()
            .filter(|(j, _)| !used[*j])
            .map(|(j, q)| (j, (q - p).norm()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        assert!(
            d <= tol * p.norm(),
            "{id}: pole {p} nearest {} (|diff| {d:e})",
            got[j]
        );
        used[j] = true;
    }
}

#[test]
fn python_control_export_agrees_with_verify() {
    let dir = tempfile::tempdir().unwrap();
    // Every controller structure: the scripts rebuild Q from its num/den.
    let structures = [
        root("examples/mg4_lead_lag.yaml"),
        root("examples/mg4_catalog_fixed.yaml"),
    ];
    for design in designs(dir.path()).into_iter().chain(structures) {
        let d = design.to_str().unwrap();
        let script = dir.path().join("out.py");
        let o = export_to(&design, "python-control", &script);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        let py = common::python3()
            .arg(&script)
            .arg("--check")
            .output()
            .unwrap_or_else(|e| panic!("cannot start python3 ({e}): run `bash .ci/run`"));
        assert!(
            py.status.success(),
            "{d}: python3 out.py --check failed: {}\n=> python-control/numpy/scipy missing? \
             run `bash .ci/run`",
            String::from_utf8_lossy(&py.stderr)
        );
        let pj: Value = serde_json::from_slice(&py.stdout).unwrap();
        // Without --check the script only builds the objects: no output.
        let quiet = common::python3().arg(&script).output().unwrap();
        assert!(
            quiet.status.success() && quiet.stdout.is_empty(),
            "{d}: plain run"
        );
        let v = run(&["verify", d, "--json"]);
        assert!(matches!(v.status.code(), Some(0 | 2)), "{d}: verify");
        let vj: Value = serde_json::from_slice(&v.stdout).unwrap();
        let comp = !vj["compensator"].is_null();
        eprintln!(
            "{d}: python gm {} dB pm {} deg bw {} Hz cross {} % (verify {} {} {} {})",
            pj["loop_at_a_time"]["gain_margin_db"],
            pj["loop_at_a_time"]["phase_margin_deg"],
            pj["bandwidth_hz"],
            pj["cross_error_pct"]["20"],
            vj["metrics"]["gain_margin_db"],
            vj["metrics"]["phase_margin_deg"],
            vj["metrics"]["bandwidth_hz"],
            vj["metrics"]["cross_error_pct"]["20"]
        );
        compare(d, &pj, &vj, comp);
    }
}

// ---------------------------------------------------------------------------------------
// JSON state space against the verifier.

fn matrix(v: &Value) -> DMatrix<f64> {
    let rows = v.as_array().unwrap();
    let r = rows.len();
    let c = rows
        .first()
        .map(|x| x.as_array().unwrap().len())
        .unwrap_or(0);
    let data: Vec<f64> = rows
        .iter()
        .flat_map(|row| row.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()))
        .collect();
    DMatrix::from_row_slice(r, c, &data)
}

/// C (sI − A)^-1 B + D of a json-ss system at s.
fn resp(sys: &Value, s: Complex64) -> DMatrix<Complex64> {
    let c64 = |m: DMatrix<f64>| m.map(|x| Complex64::new(x, 0.0));
    let (a, b, c, d) = (
        c64(matrix(&sys["A"])),
        c64(matrix(&sys["B"])),
        c64(matrix(&sys["C"])),
        c64(matrix(&sys["D"])),
    );
    let n = a.nrows();
    let m = DMatrix::<Complex64>::identity(n, n) * s - a;
    let x = m.lu().solve(&b).expect("s is no pole");
    c * x + d
}

fn eigenvalues(sys: &Value) -> Vec<Complex64> {
    matrix(&sys["A"])
        .complex_eigenvalues()
        .iter()
        .copied()
        .collect()
}

const FREQS_HZ: [f64; 12] = [
    0.01, 0.1, 1.0, 5.0, 20.0, 60.0, 200.0, 470.0, 475.0, 477.5, 1000.0, 20000.0,
];

fn check_close(id: &str, what: &str, got: Complex64, want: Complex64, tol: f64) {
    let d = (got - want).norm() / want.norm();
    assert!(d < tol, "{id}: {what}: {got} vs {want} ({d:e})");
}

#[test]
fn json_ss_matches_the_verifier() {
    let dir = tempfile::tempdir().unwrap();
    for design in designs(dir.path()) {
        let id = design.display().to_string();
        let df = read(&design);
        let text = export::export(&df, export::Target::JsonSs).unwrap();
        let v: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(v["format"], "dtg-synth-ss");
        assert_eq!(v["version"], 1);
        let rs = RateSensor::new(df.gyro.clone(), df.controller.clone());
        let comp: Option<&Compensator> = df.compensator.as_ref();
        let ss = &v["ss"];
        let (a, h) = (rs.gyro.a, rs.gyro.h);
        let mut worst: f64 = 0.0;
        for fhz in FREQS_HZ {
            let s = Complex64::new(0.0, TAU * fhz);
            // Closed loop (loop outputs) against the paper's closed forms (verify module).
            let (main, cross) = verify::outputs_hz(&rs, None, fhz);
            let r = resp(&ss["closed_loop"], s);
            check_close(&id, "main", r[(0, 0)], main, 1e-9);
            check_close(&id, "cross", r[(1, 0)], cross, 1e-9);
            // From w_y by symmetry: w_y_meas = main, w_x_meas = -cross.
            check_close(&id, "main from w_y", r[(1, 1)], main, 1e-9);
            check_close(&id, "cross from w_y", r[(0, 1)], -cross, 1e-9);
            worst = worst.max(((r[(1, 0)] - cross) / cross).norm());
            if let Some(c) = comp {
                let (mc, cc) = verify::outputs_hz(&rs, Some(c), fhz);
                let r = resp(&ss["closed_loop_compensated"], s);
                check_close(&id, "compensated main", r[(0, 0)], mc, 1e-9);
                check_close(&id, "compensated cross", r[(1, 0)], cc, 1e-9);
                // The realization's LU solve against the rational function: rounding times
                // the conditioning of (sI - A) (1.1e-12 on results/mg4_comp).
                let rc = resp(&ss["compensator"], s);
                check_close(&id, "compensator", rc[(0, 1)], c.eval(s), 1e-10);
                check_close(&id, "compensator", rc[(1, 0)], -c.eval(s), 1e-10);
            }
            // Plant: [[A s², H s], [−H s, A s²]]^-1 (hand inverse); rate inputs −I/s.
            let p = resp(&ss["plant"], s);
            let det = a * a * s.powi(4) + h * h * s * s;
            check_close(&id, "P11", p[(0, 0)], a * s * s / det, 1e-12);
            check_close(&id, "P12", p[(0, 1)], -h * s / det, 1e-12);
            check_close(&id, "P21", p[(1, 0)], h * s / det, 1e-12);
            check_close(&id, "P alpha/w_x", p[(0, 2)], -1.0 / s, 1e-12);
            // Controller C = Q [[0, 1], [−1, 0]].
            let c = resp(&ss["controller"], s);
            check_close(&id, "C12", c[(0, 1)], rs.q(s), 1e-12);
            check_close(&id, "C21", c[(1, 0)], -rs.q(s), 1e-12);
            assert_eq!(c[(0, 0)], Complex64::new(0.0, 0.0));
            // L_x and Q as transfer functions.
            let tf = |t: &Value| {
                let ev = |k: &str| {
                    t[k].as_array()
                        .unwrap()
                        .iter()
                        .fold(Complex64::new(0.0, 0.0), |acc, x| {
                            acc * s + x.as_f64().unwrap()
                        })
                };
                ev("num") / ev("den")
            };
            check_close(
                &id,
                "L_x tf",
                tf(&v["tf"]["L_x"]),
                rs.loop_at_a_time(s),
                1e-10,
            );
            check_close(&id, "Q tf", tf(&v["tf"]["Q"]), rs.q(s), 1e-12);
        }
        // Eigenvalues of the closed loop: the verifier's poles (and the compensator's).
        let poles: Vec<Complex64> = verify::closed_loop_poles(&rs)
            .iter()
            .map(|p| Complex64::new(p.re, p.im))
            .collect();
        let eig = eigenvalues(&ss["closed_loop"]);
        assert_poles_match(&id, &poles, &eig, 1e-6);
        if let Some(c) = comp {
            let mut all = poles.clone();
            let roots = dtg_synth::util::poly::Poly::from_descending(&c.den).roots();
            all.extend(roots.iter().chain(roots.iter()));
            assert_poles_match(
                &id,
                &all,
                &eigenvalues(&ss["closed_loop_compensated"]),
                1e-6,
            );
        }
        eprintln!("{id}: worst cross relative deviation {worst:e}");
    }
}

// ---------------------------------------------------------------------------------------
// Determinism, MATLAB numbers, bad inputs.

#[test]
fn exports_are_deterministic_and_stdout_equals_out() {
    let dir = tempfile::tempdir().unwrap();
    let d = root("results/mg4_comp/design.yaml");
    let d = d.to_str().unwrap();
    for to in ["python-control", "matlab", "json-ss"] {
        let a = run(&["export", d, "--to", to]);
        let b = run(&["export", d, "--to", to]);
        assert_eq!(
            a.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&a.stderr)
        );
        assert!(!a.stdout.is_empty());
        assert_eq!(a.stdout, b.stdout, "{to}: two runs differ");
        let out = dir.path().join(format!("x.{to}"));
        let o = export_to(Path::new(d), to, &out);
        assert_eq!(o.status.code(), Some(0));
        assert!(o.stdout.is_empty());
        assert_eq!(
            std::fs::read(&out).unwrap(),
            a.stdout,
            "{to}: --out differs from stdout"
        );
    }
}

/// `NAME = [a b c];` or `NAME = x;` of a MATLAB script, parsed.
fn matlab_values(text: &str, name: &str) -> Vec<f64> {
    let prefix = format!("{name} = ");
    let line = text
        .lines()
        .find(|l| l.starts_with(&prefix))
        .unwrap_or_else(|| panic!("no {name} in the MATLAB script"));
    let rhs = line[prefix.len()..].split(';').next().unwrap();
    rhs.trim_matches(|c| c == '[' || c == ']')
        .split_whitespace()
        .map(|x| {
            x.parse::<f64>()
                .unwrap_or_else(|e| panic!("{name}: {x}: {e}"))
        })
        .collect()
}

#[test]
fn matlab_script_has_every_coefficient_to_full_precision() {
    for p in ["results/mg4/design.yaml", "results/mg4_comp/design.yaml"] {
        let df = read(&root(p));
        let text = export::export(&df, export::Target::Matlab).unwrap();
        let m = export::model(&df);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        let scalar = |n: &str| matlab_values(&text, n)[0].to_bits();
        assert_eq!(scalar("A"), df.gyro.a.to_bits());
        assert_eq!(scalar("H"), df.gyro.h.to_bits());
        assert_eq!(scalar("K"), df.paper_loop().unwrap().k.to_bits());
        assert_eq!(scalar("T1"), df.paper_loop().unwrap().t1.to_bits());
        assert_eq!(scalar("T2"), df.paper_loop().unwrap().t2.to_bits());
        // Q's coefficients: K T1, K and T1 T2², 2 T1 T2, T1, 0 (hand expansion).
        let (k, t1, t2) = (
            df.paper_loop().unwrap().k,
            df.paper_loop().unwrap().t1,
            df.paper_loop().unwrap().t2,
        );
        let q_num = matlab_values(&text, "Q_NUM");
        let q_den = matlab_values(&text, "Q_DEN");
        assert_eq!(bits(&q_num), bits(&[k * t1, k]));
        assert_eq!(bits(&q_den), bits(&[t1 * t2 * t2, 2.0 * t1 * t2, t1, 0.0]));
        assert_eq!(bits(&matlab_values(&text, "LX_NUM")), bits(&m.lx_num));
        assert_eq!(bits(&matlab_values(&text, "LX_DEN")), bits(&m.lx_den));
        match &df.compensator {
            Some(c) => {
                assert_eq!(bits(&matlab_values(&text, "COMP_NUM")), bits(&c.num));
                assert_eq!(bits(&matlab_values(&text, "COMP_DEN")), bits(&c.den));
            }
            None => assert!(!text.contains("COMP_NUM")),
        }
        // The closed-loop matrix: rows joined by `; ...` continuation lines.
        let start = text.find("CL_RUST_A = [").unwrap() + "CL_RUST_A = [".len();
        let body = &text[start..start + text[start..].find("];").unwrap()];
        let rows: Vec<Vec<f64>> = body
            .split(';')
            .map(|r| {
                r.replace("...", " ")
                    .split_whitespace()
                    .map(|x| x.parse().unwrap())
                    .collect()
            })
            .collect();
        assert_eq!(rows, m.closed_loop.a);
        for needle in [
            "connect(",
            "getLoopTransfer(CL, 'M_x', -1)",
            "allmargin(Lx)",
            "ss(P_A",
        ] {
            assert!(text.contains(needle), "{p}: no {needle}");
        }
    }
}

#[test]
fn bad_inputs_exit_1_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("nope.yaml");
    let o = run(&["export", missing.to_str().unwrap(), "--to", "json-ss"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("nope.yaml"));
    let spec = root("specs/mg4.yaml");
    let o = run(&["export", spec.to_str().unwrap(), "--to", "matlab"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("mg4.yaml"));
    let d = root("results/mg4/design.yaml");
    let o = run(&["export", d.to_str().unwrap(), "--to", "excel"]);
    assert_eq!(o.status.code(), Some(1));
    // --out the design itself: refused, the design untouched.
    let copy = dir.path().join("d.yaml");
    std::fs::copy(&d, &copy).unwrap();
    let before = std::fs::read(&copy).unwrap();
    let c = copy.to_str().unwrap();
    let o = run(&["export", c, "--to", "json-ss", "--out", c]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("d.yaml"));
    assert_eq!(std::fs::read(&copy).unwrap(), before);
    // Unwritable --out: exit 1 naming it.
    let bad = dir.path().join("no/such/dir/x.json");
    let o = run(&[
        "export",
        c,
        "--to",
        "json-ss",
        "--out",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("x.json"));
}

/// tests/python/json_ss_check.py (numpy + python-control reading the json-ss file) against
/// verify --json: poles, cross error, loop-at-a-time margins.
#[test]
fn json_ss_read_by_python_control_agrees_with_verify() {
    let dir = tempfile::tempdir().unwrap();
    let checker = root("tests/python/json_ss_check.py");
    for design in designs(dir.path()) {
        let d = design.to_str().unwrap();
        let out = dir.path().join("ss.json");
        let o = export_to(&design, "json-ss", &out);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        let py = common::python3()
            .arg(&checker)
            .arg(&out)
            .output()
            .unwrap_or_else(|e| panic!("cannot start python3 ({e}): run `bash .ci/run`"));
        assert!(
            py.status.success(),
            "{d}: json_ss_check.py failed: {}\n=> python-control/numpy missing? run `bash .ci/run`",
            String::from_utf8_lossy(&py.stderr)
        );
        let pj: Value = serde_json::from_slice(&py.stdout).unwrap();
        let vj: Value = serde_json::from_slice(&run(&["verify", d, "--json"]).stdout).unwrap();
        let m = &vj["metrics"];
        let comp = !vj["compensator"].is_null();
        let loop_key = if comp {
            "loop_cross_error_pct"
        } else {
            "cross_error_pct"
        };
        for (pk, vk) in [
            ("cross_error_pct", "cross_error_pct"),
            ("loop_cross_error_pct", loop_key),
        ] {
            let dv = rel(f(&pj[pk], "20"), f(&m[vk], "20"));
            assert!(dv < 1e-6, "{d}: {pk}: {} vs {} ({dv:e})", pj[pk], m[vk]);
        }
        let dg = rel(f(&pj, "gain_margin_db"), f(m, "gain_margin_db"));
        assert!(dg < 1e-6, "{d}: gain margin ({dg:e})");
        let dp = (f(&pj, "phase_margin_deg") - f(m, "phase_margin_deg")).abs();
        assert!(dp < 1e-3, "{d}: phase margin ({dp:e})");
        let c = |p: &Value| Complex64::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
        let got: Vec<Complex64> = pj["poles"].as_array().unwrap().iter().map(c).collect();
        let want: Vec<Complex64> = m["poles"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| Complex64::new(f(p, "re"), f(p, "im")))
            .collect();
        assert_poles_match(d, &want, &got, 1e-6);
    }
}
