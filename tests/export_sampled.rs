//! `dtg-synth export` of a design with `sampling:`: the python-control script rebuilds the
//! sampled loop itself (python-control's zero-order hold of the plant, the exported C(z),
//! the delay, `control.feedback`, the compensator's C(z) on the measured rates) and its
//! `--check` figures under "sampled" (z-poles and stability, loop-at-a-time margins and
//! crossings up to Nyquist, bandwidth, cross error, of the compensated outputs and of the
//! loop's) agree with `dtg-synth verify --json`'s sampled figures; so do those of C(z)
//! itself (`direct`), whose scripts have the sampled loop only. The MATLAB script carries
//! every coefficient to full precision, the same as the python script's.
//!
//! Python policy as tests/export.rs: .venv's python3 with python-control 0.10.2, numpy and
//! scipy is required (`.ci/run` installs them); missing, the test FAILS and says so.

mod common;
use common::cli::{export_to, run};
use dtg_synth::format::{export, yaml};
use dtg_synth::model::{catalog, RateSensor};
use dtg_synth::spec::DesignFile;
use dtg_synth::verify::sampled::{verify_sampled_with, SampledMetrics};
use num_complex::Complex64;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn root(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

/// The catalog MG-4 loop (Table 1) as a design file text, without requirements.
fn catalog_text() -> String {
    let lp = catalog::find("MG-4").unwrap().lp;
    format!(
        "name: mg4-catalog\ngyro: MG-4\nloop:\n  K: {:e}\n  T1: {:e}\n  T2: {:e}\n",
        lp.k, lp.t1, lp.t2
    )
}

/// `text` with a `sampling:` block appended, written to `dir/name`.
fn with_sampling(dir: &Path, name: &str, text: &str, sampling: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, format!("{text}sampling:\n{sampling}")).unwrap();
    p
}

/// `spec` (a path under the repository) with `sampling` (a flow mapping) appended,
/// synthesized by `dtg-synth` into `dir/name`: its design file.
fn synthesized(dir: &Path, spec: &str, name: &str, sampling: &str) -> PathBuf {
    let text = std::fs::read_to_string(root(spec)).unwrap();
    let sp = dir.join(format!("{name}.yaml"));
    std::fs::write(&sp, format!("{text}\nsampling: {sampling}\n")).unwrap();
    let out = dir.join(name);
    let o = run(&[sp.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(
        matches!(o.status.code(), Some(0 | 2)),
        "{name}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    out.join("design.yaml")
}

/// The cases: (id, design file, stable on the sampled loop per docs/digital.md).
fn cases(dir: &Path) -> Vec<(String, PathBuf, bool)> {
    let cat = catalog_text();
    let mg4 = std::fs::read_to_string(root("results/mg4/design.yaml")).unwrap();
    let comp = std::fs::read_to_string(root("results/mg4_comp/design.yaml")).unwrap();
    let s = |rate: &str, d: u32, m: &str| {
        format!("  rate_hz: {rate}\n  delay_samples: {d}\n  discretization: {m}\n")
    };
    let v = [
        (
            "catalog 4 kHz d1 tustin",
            &cat,
            s("4000", 1, "tustin"),
            true,
        ),
        ("mg4 4 kHz d1 tustin", &mg4, s("4000", 1, "tustin"), true),
        ("mg4 2 kHz d0 zoh", &mg4, s("2000", 0, "zoh"), true),
        (
            "mg4 20 kHz d2 matched",
            &mg4,
            s("20000", 2, "matched"),
            true,
        ),
        (
            "mg4 4 kHz d0 prewarp",
            &mg4,
            s("4000", 0, "tustin_prewarp") + "  prewarp_hz: 400\n",
            true,
        ),
        // docs/digital.md: the catalog MG-4 loop at 2 kHz with one sample goes (479 Hz).
        (
            "catalog 2 kHz d1 tustin",
            &cat,
            s("2000", 1, "tustin"),
            false,
        ),
        // The analog mg4_comp design, its compensator mapped by the hold.
        ("mg4_comp 4 kHz d1 zoh", &comp, s("4000", 1, "zoh"), true),
    ];
    let mut out: Vec<(String, PathBuf, bool)> = v
        .into_iter()
        .enumerate()
        .map(|(i, (id, text, samp, stable))| {
            let p = with_sampling(dir, &format!("case{i}.yaml"), text, &samp);
            (id.to_string(), p, stable)
        })
        .collect();
    // Designed on the sampled loop: C(z) itself, a compensator, and both.
    let at = |m: &str| format!("{{rate_hz: 4000, delay_samples: 1, discretization: {m}}}");
    for (id, spec, name, m) in [
        (
            "mg4 synthesized 4 kHz d1 direct",
            "specs/mg4.yaml",
            "direct",
            "direct",
        ),
        (
            "mg4_comp synthesized 4 kHz d1 tustin",
            "specs/mg4_comp.yaml",
            "comp_tustin",
            "tustin",
        ),
        (
            "mg4_comp synthesized 4 kHz d1 direct",
            "specs/mg4_comp.yaml",
            "comp_direct",
            "direct",
        ),
    ] {
        out.push((id.to_string(), synthesized(dir, spec, name, &at(m)), true));
    }
    out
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

/// The numbers of a Python list literal `NAME = [a, b]` (or a scalar `NAME = x`).
fn python_values(text: &str, name: &str) -> Vec<f64> {
    let prefix = format!("{name} = ");
    let line = text
        .lines()
        .find(|l| l.starts_with(&prefix))
        .unwrap_or_else(|| panic!("no {name} in the script"));
    let rhs = line[prefix.len()..].split('#').next().unwrap();
    rhs.trim()
        .trim_matches(|c| c == '[' || c == ']')
        .split(',')
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .unwrap_or_else(|e| panic!("{name}: {x}: {e}"))
        })
        .collect()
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

/// A matrix `NAME = [a b; ...\n c d];` of a MATLAB script (rows on continuation lines).
fn matlab_matrix(text: &str, name: &str) -> Vec<Vec<f64>> {
    let head = format!("\n{name} = [");
    let start = text.find(&head).unwrap_or_else(|| panic!("no {name}")) + head.len();
    let body = &text[start..start + text[start..].find("];").unwrap()];
    body.split(';')
        .map(|r| {
            r.replace("...", " ")
                .split_whitespace()
                .map(|x| x.parse().unwrap())
                .collect()
        })
        .collect()
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// The library's sampled verification of a design (with its compensator, if any).
fn sampled_of(df: &DesignFile) -> SampledMetrics {
    let rs = RateSensor::new(df.gyro.clone(), df.controller.clone());
    let freqs = dtg_synth::spec::cross_report_freqs(&df.requirements.clone().unwrap_or_default());
    verify_sampled_with(&rs, df.sampling.unwrap(), df.compensator.as_ref(), &freqs).unwrap()
}

/// The library's sampled verification of a design: its C(z).
fn controller_z(df: &DesignFile) -> (Vec<f64>, Vec<f64>) {
    let sm = sampled_of(df);
    (sm.controller_z_num, sm.controller_z_den)
}

/// The `controller_z` num and den of a design file of C(z) itself, as its text has them.
fn file_controller_z(p: &Path) -> (Vec<f64>, Vec<f64>) {
    let v: serde_yaml::Value = serde_yaml::from_str(&std::fs::read_to_string(p).unwrap()).unwrap();
    let list = |k: &str| -> Vec<f64> {
        v["controller_z"][k]
            .as_sequence()
            .unwrap_or_else(|| panic!("no controller_z.{k} in {}", p.display()))
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    (list("num"), list("den"))
}

/// `NAME = [...]` of a Python script, or None for `NAME = None`.
fn python_opt_values(text: &str, name: &str) -> Option<Vec<f64>> {
    let none = format!("{name} = None");
    match text.lines().any(|l| l == none) {
        true => None,
        false => Some(python_values(text, name)),
    }
}

/// One-to-one match of two z-pole sets within `tol` (absolute: |z| is about 1; a
/// multiple pole at z = 0 of the delay is defined only to about the root of epsilon).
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
            d <= tol,
            "{id}: z-pole {p} nearest {} (|diff| {d:e})",
            got[j]
        );
        used[j] = true;
    }
}

/// The gain margin of |L| = 1e-9, dB: the python script's floor (NOISE_FLOOR).
const NOISE_FLOOR_DB: f64 = 180.0;

/// Python's sampled figures against verify --json's: stability and max |z| (1e-9), every
/// z-pole (1e-6), loop-at-a-time margins (1e-6 relative or 1e-4 dB; 1e-4 deg) and every
/// crossing above python's noise floor, bandwidth and cross error (1e-6 relative) of the
/// outputs (compensated, if any) and, with a compensator, of the loop's.
fn compare(id: &str, ps: &Value, vj: &Value, stable: bool) {
    let m = &vj["metrics"];
    assert_eq!(ps["stable"], m["stable"], "{id}: stable");
    assert_eq!(
        ps["stable"].as_bool(),
        Some(stable),
        "{id}: the case's verdict"
    );
    let zp: Vec<Complex64> = vj["z_poles"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| Complex64::new(f(p, "re"), f(p, "im")))
        .collect();
    let max_z = zp.iter().map(|p| p.norm()).fold(0.0, f64::max);
    let dz = (f(ps, "max_abs_z") - max_z).abs();
    assert!(
        dz < 1e-9,
        "{id}: max |z| python {} verify {max_z} ({dz:e})",
        ps["max_abs_z"]
    );
    let theirs: Vec<Complex64> = ps["z_poles"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| Complex64::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
        .collect();
    assert_poles_match(id, &zp, &theirs, 1e-6);
    let (pl, vl) = (&ps["loop_at_a_time"], &m["loop_at_a_time"]);
    for k in ["gain_margin_db", "gain_margin_hz", "phase_margin_hz"] {
        if vl[k].is_null() {
            assert!(pl[k].is_null(), "{id}: {k}: python {} verify none", pl[k]);
            continue;
        }
        let (a, b) = (f(pl, k), f(vl, k));
        let ok = rel(a, b) < 1e-6 || (k == "gain_margin_db" && (a - b).abs() < 1e-4);
        assert!(ok, "{id}: {k}: python {a} verify {b} ({:e})", rel(a, b));
    }
    let dpm = (f(pl, "phase_margin_deg") - f(vl, "phase_margin_deg")).abs();
    assert!(
        dpm < 1e-4,
        "{id}: phase margin: python {} verify {} ({dpm:e} deg)",
        pl["phase_margin_deg"],
        vl["phase_margin_deg"]
    );
    for (key, what, tol_abs) in [
        ("phase_crossings", "gain_margin_db", 1e-4),
        ("gain_crossings", "phase_margin_deg", 1e-4),
    ] {
        // A phase crossing at |L| < 1e-9 (the zero of the hold at z = -1: the verifier's
        // evaluation from the roots has it, python-control's value there is rounding) is
        // in the verifier's list only.
        let real = |v: &Value| {
            v[key]
                .as_array()
                .unwrap()
                .iter()
                .filter(|c| key == "gain_crossings" || f(c, what).abs() < NOISE_FLOOR_DB)
                .cloned()
                .collect::<Vec<_>>()
        };
        let (a, b) = (real(pl), real(vl));
        assert_eq!(a.len(), b.len(), "{id}: {key}: python {a:?} verify {b:?}");
        for (x, y) in a.iter().zip(&b) {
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
    match (ps["bandwidth_hz"].as_f64(), m["bandwidth_hz"].as_f64()) {
        (Some(a), Some(b)) => assert!(rel(a, b) < 1e-6, "{id}: bandwidth {a} vs {b}"),
        (a, b) => assert_eq!(a, b, "{id}: bandwidth"),
    }
    let (a, b) = (
        f(&ps["cross_error_pct"], "20"),
        f(&m["cross_error_pct"], "20"),
    );
    assert!(rel(a, b) < 1e-6, "{id}: cross error {a} vs {b}");
    // With a compensator, the loop's own figures beside the compensated ones.
    assert_eq!(
        ps["loop_cross_error_pct"].is_null(),
        m["loop_cross_error_pct"].is_null(),
        "{id}: loop_cross_error_pct"
    );
    if !m["loop_cross_error_pct"].is_null() {
        let (a, b) = (
            f(&ps["loop_cross_error_pct"], "20"),
            f(&m["loop_cross_error_pct"], "20"),
        );
        assert!(rel(a, b) < 1e-6, "{id}: loop cross error {a} vs {b}");
        let (a, b) = (f(ps, "loop_bandwidth_hz"), f(m, "loop_bandwidth_hz"));
        assert!(rel(a, b) < 1e-6, "{id}: loop bandwidth {a} vs {b}");
    }
}

#[test]
fn python_control_script_rebuilds_the_sampled_loop_as_verify() {
    let dir = tempfile::tempdir().unwrap();
    let mut verdicts = Vec::new();
    for (id, design, stable) in cases(dir.path()) {
        let d = design.to_str().unwrap();
        let script = dir.path().join("out.py");
        let o = export_to(&design, "python-control", &script);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{id}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        // The script's C(z) and compensator C(z) are the verifier's, bit for bit; C(z)
        // itself is the design file's.
        let text = std::fs::read_to_string(&script).unwrap();
        let df = read(&design);
        let (num, den) = controller_z(&df);
        assert_eq!(bits(&python_values(&text, "CONTROLLER_Z_NUM")), bits(&num));
        assert_eq!(bits(&python_values(&text, "CONTROLLER_Z_DEN")), bits(&den));
        let direct = df.controller.as_discrete().is_some();
        if direct {
            let (n, d) = file_controller_z(&design);
            assert_eq!(bits(&python_values(&text, "CONTROLLER_Z_NUM")), bits(&n));
            assert_eq!(bits(&python_values(&text, "CONTROLLER_Z_DEN")), bits(&d));
        }
        let cz = sampled_of(&df).compensator_z;
        assert_eq!(cz.is_some(), df.compensator.is_some(), "{id}");
        assert_eq!(
            python_opt_values(&text, "COMPENSATOR_Z_NUM").map(|v| bits(&v)),
            cz.as_ref().map(|c| bits(&c.0)),
            "{id}"
        );
        assert_eq!(
            python_opt_values(&text, "COMPENSATOR_Z_DEN").map(|v| bits(&v)),
            cz.as_ref().map(|c| bits(&c.1)),
            "{id}"
        );
        let s = df.sampling.unwrap();
        assert_eq!(
            python_values(&text, "RATE_HZ")[0].to_bits(),
            s.rate_hz.to_bits()
        );
        assert_eq!(
            python_values(&text, "DELAY_SAMPLES")[0],
            s.delay_samples as f64
        );
        let py = common::python3()
            .arg(&script)
            .arg("--check")
            .output()
            .unwrap_or_else(|e| panic!("cannot start python3 ({e}): run `bash .ci/run`"));
        assert!(
            py.status.success(),
            "{id}: python3 out.py --check failed: {}\n=> python-control/numpy/scipy missing? \
             run `bash .ci/run`",
            String::from_utf8_lossy(&py.stderr)
        );
        let pj: Value = serde_json::from_slice(&py.stdout).unwrap();
        let ps = &pj["sampled"];
        let v = run(&["verify", d, "--json"]);
        assert!(matches!(v.status.code(), Some(0 | 2)), "{id}: verify");
        let vj: Value = serde_json::from_slice(&v.stdout).unwrap();
        let vm = &vj["metrics"];
        eprintln!(
            "{id}: python max|z| {} gm {} dB pm {} deg bw {} Hz cross {} % loop bw {} cross {} \
             (verify stable {} gm {} pm {} bw {} cross {} loop bw {} cross {})",
            ps["max_abs_z"],
            ps["loop_at_a_time"]["gain_margin_db"],
            ps["loop_at_a_time"]["phase_margin_deg"],
            ps["bandwidth_hz"],
            ps["cross_error_pct"]["20"],
            ps["loop_bandwidth_hz"],
            ps["loop_cross_error_pct"]["20"],
            vm["stable"],
            vm["gain_margin_db"],
            vm["phase_margin_deg"],
            vm["bandwidth_hz"],
            vm["cross_error_pct"]["20"],
            vm["loop_bandwidth_hz"],
            vm["loop_cross_error_pct"]["20"]
        );
        compare(&id, ps, &vj, stable);
        // python-control's own map of Q(s) gives the same C(z), and of Cc(s) the same
        // compensator C(z) (no matched map there; C(z) itself has no Q(s)).
        let devs = &ps["deviations_rel"];
        let (dev, cdev) = (
            &devs["controller_z_vs_sample_system"],
            &devs["compensator_z_vs_sample_system"],
        );
        let matched = s.discretization.name() == "matched";
        match matched || direct {
            true => assert!(dev.is_null(), "{id}: {dev}"),
            false => assert!(dev.as_f64().unwrap() < 1e-9, "{id}: C(z) deviates by {dev}"),
        }
        match matched || cz.is_none() {
            true => assert!(cdev.is_null(), "{id}: {cdev}"),
            false => assert!(
                cdev.as_f64().unwrap() < 1e-9,
                "{id}: Cc(z) deviates by {cdev}"
            ),
        }
        // The top level is the analog loop's figures; C(z) itself has none.
        assert_eq!(
            pj["loop_at_a_time"]["phase_margin_deg"].is_number(),
            !direct,
            "{id}"
        );
        assert_eq!(text.contains("\nQ_NUM = "), !direct, "{id}");
        assert_eq!(
            text.contains("# The controller is C(z) itself"),
            direct,
            "{id}"
        );
        verdicts.push((stable, direct, cz.is_some()));
    }
    assert!(verdicts.iter().any(|v| v.0), "no stable case");
    assert!(verdicts.iter().any(|v| !v.0), "no unstable case");
    assert!(
        verdicts.iter().any(|v| v.1 && v.2),
        "no C(z) itself with a compensator"
    );
    assert!(
        verdicts.iter().any(|v| !v.1 && v.2),
        "no mapped C(z) with a compensator"
    );
}

#[test]
fn analog_scripts_have_no_sampled_part() {
    let df = read(&root("results/mg4/design.yaml"));
    assert!(df.sampling.is_none());
    let py = export::export(&df, export::Target::PythonControl).unwrap();
    let m = export::export(&df, export::Target::Matlab).unwrap();
    for (t, needle) in [
        (&py, "RATE_HZ"),
        (&py, "build_sampled"),
        (&py, "sample_system"),
        (&m, "RATE_HZ"),
        (&m, "c2d("),
    ] {
        assert!(!t.contains(needle), "{needle} in an analog script");
    }
}

#[test]
fn matlab_script_has_the_sampled_loop_to_full_precision() {
    let dir = tempfile::tempdir().unwrap();
    for (id, design, _) in cases(dir.path()) {
        let df = read(&design);
        let text = export::export(&df, export::Target::Matlab).unwrap();
        let py = export::export(&df, export::Target::PythonControl).unwrap();
        let (num, den) = controller_z(&df);
        // C(z) itself as the design file has it, and the compensator's C(z).
        let direct = df.controller.as_discrete().is_some();
        if direct {
            let (n, d) = file_controller_z(&design);
            assert_eq!(bits(&matlab_values(&text, "CONTROLLER_Z_NUM")), bits(&n));
            assert_eq!(bits(&matlab_values(&text, "CONTROLLER_Z_DEN")), bits(&d));
        }
        let cz = sampled_of(&df).compensator_z.unwrap_or_default();
        assert_eq!(
            bits(&matlab_values(&text, "COMPENSATOR_Z_NUM")),
            bits(&cz.0),
            "{id}"
        );
        assert_eq!(
            bits(&matlab_values(&text, "COMPENSATOR_Z_DEN")),
            bits(&cz.1),
            "{id}"
        );
        // The same data as the python script's, name for name.
        for name in [
            "RATE_HZ",
            "DELAY_SAMPLES",
            "CONTROLLER_Z_NUM",
            "CONTROLLER_Z_DEN",
            "COMPENSATOR_Z_NUM",
            "COMPENSATOR_Z_DEN",
            "CROSS_ERROR_AT_HZ",
        ] {
            let p = python_opt_values(&py, name).unwrap_or_default();
            assert_eq!(bits(&matlab_values(&text, name)), bits(&p), "{id}: {name}");
        }
        assert_eq!(text.contains("\nQ_NUM = "), !direct, "{id}");
        assert_eq!(text.contains("connect("), !direct, "{id}");
        assert_eq!(
            text.contains("% The controller is C(z) itself"),
            direct,
            "{id}"
        );
        assert_eq!(
            bits(&matlab_values(&text, "CONTROLLER_Z_NUM")),
            bits(&num),
            "{id}"
        );
        assert_eq!(
            bits(&matlab_values(&text, "CONTROLLER_Z_DEN")),
            bits(&den),
            "{id}"
        );
        let s = df.sampling.unwrap();
        assert_eq!(
            matlab_values(&text, "RATE_HZ")[0].to_bits(),
            s.rate_hz.to_bits()
        );
        assert_eq!(
            matlab_values(&text, "DELAY_SAMPLES")[0],
            s.delay_samples as f64
        );
        // The plant the hold discretizes is the exported one, to full precision.
        let m = export::model(&df);
        assert_eq!(matlab_matrix(&text, "P_A"), m.plant.a, "{id}");
        assert_eq!(matlab_matrix(&text, "P_B"), m.plant.b, "{id}");
        for needle in [
            "Pd = c2d(ss(P_A, P_B(:, 1:2), P_C, P_D(:, 1:2)), Ts, 'zoh');",
            "Cz = tf(CONTROLLER_Z_NUM, CONTROLLER_Z_DEN, Ts);",
            "kz = ss(Cz * tf(1, [1 zeros(1, DELAY_SAMPLES)], Ts));",
            "Kd = append(kz, kz) * [0 1; -1 0];",
            "CLd = feedback(Pd, Kd);",
            "Wd = ([0 -1; 1 0] / H) * Ud;",
            "compd = [1 Ccz; -Ccz 1];",
            "Wcd = compd * Wd;",
            "outs = {Wd, Wcd};",
            "allmargin(Lxd)",
            "margin(Lxd)",
            "max(abs(zp))",
        ] {
            assert!(text.contains(needle), "{id}: no {needle}");
        }
    }
}

/// A compensated sampled design and one with a band cross error are exported (exit 0, the
/// file written); the JSON state space, of a continuous loop, refuses C(z) itself on its
/// field, nothing written.
#[test]
fn compensated_designs_export_and_json_refuses_c_z_itself() {
    let dir = tempfile::tempdir().unwrap();
    let samp = "  rate_hz: 4000\n  delay_samples: 1\n";
    let comp = std::fs::read_to_string(root("results/mg4_comp/design.yaml")).unwrap();
    let band = format!(
        "{}requirements:\n  cross_error_pct: 5\n  cross_error_band_hz: [1, 20]\n",
        catalog_text()
    );
    for (name, text) in [("comp.yaml", &comp), ("band.yaml", &band)] {
        let p = with_sampling(dir.path(), name, text, samp);
        for to in ["python-control", "matlab"] {
            let out = dir.path().join(format!("{name}.{to}"));
            let o = export_to(&p, to, &out);
            let err = String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(0), "{name} {to}: {err}");
            let t = std::fs::read_to_string(&out).unwrap();
            let has = t.contains("COMPENSATOR_Z_NUM = [") && !t.contains("COMPENSATOR_Z_NUM = [];");
            assert_eq!(has, name == "comp.yaml", "{name} {to}");
        }
    }
    let direct = synthesized(
        dir.path(),
        "specs/mg4.yaml",
        "direct",
        "{rate_hz: 4000, delay_samples: 1, discretization: direct}",
    );
    let out = dir.path().join("direct.json");
    let o = export_to(&direct, "json-ss", &out);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("design.yaml") && err.contains("field `controller`"),
        "{err}"
    );
    assert!(
        err.contains("`--to python-control` and `--to matlab`"),
        "{err}"
    );
    assert!(!out.exists(), "a file was written");
}
