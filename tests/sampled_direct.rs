//! `discretization: direct`: C(z)'s own coefficients searched on the sampled loop. On
//! specs/mg4.yaml at 4 kHz with one sample of delay the direct design is never worse than
//! the Tustin and matched sampled designs it starts from; its C(z) is judged as
//! python-control judges it (tests/python/sampled_ref.py, the tolerances of
//! tests/sampled_reference.rs); its design file round-trips through `verify`; and the
//! inputs it cannot take are refused with file, line and field.

mod common;

use common::cli::{run, s, stderr};
use common::sampled::{assert_poles_match, probe_w};
use common::{cplx, floats, run_python_json};
use dtg_synth::format::yaml::{parse_design, parse_spec, read_spec_to_synthesize};
use dtg_synth::model::RateSensor;
use dtg_synth::spec::Spec;
use dtg_synth::synthesis::{synthesize, Synthesis};
use dtg_synth::verify::sampled::{closed_loop, step_samples, verify_sampled, SampledLoop};
use num_complex::Complex64 as C;
use serde_json::{json, Value};
use std::sync::OnceLock;

const STEP_COUNT: usize = 200;

fn mg4_text(discretization: &str) -> String {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/specs/mg4.yaml")).unwrap();
    format!(
        "{text}\nsampling: {{rate_hz: 4000, delay_samples: 1, discretization: {discretization}}}\n"
    )
}

fn mg4(discretization: &str) -> Spec {
    parse_spec("mg4.yaml", &mg4_text(discretization)).unwrap()
}

/// The syntheses of MG-4 at 4 kHz/1: tustin, matched, direct.
fn designs() -> &'static [(Spec, Synthesis); 3] {
    static D: OnceLock<[(Spec, Synthesis); 3]> = OnceLock::new();
    D.get_or_init(|| {
        ["tustin", "matched", "direct"].map(|m| {
            let sp = mg4(m);
            let r = synthesize(&sp);
            (sp, r)
        })
    })
}

#[test]
fn direct_is_never_worse_than_the_mapped_designs() {
    let [(_, t), (_, m), (_, d)] = designs();
    for (name, r) in [("tustin", t), ("matched", m), ("direct", d)] {
        eprintln!(
            "{name}: met {}, objective {:.6} %, {} evaluations",
            r.met, r.objective_value, r.record.evaluations
        );
    }
    assert!(t.met && m.met && d.met);
    let best_mapped = t.objective_value.min(m.objective_value);
    assert!(
        d.objective_value <= best_mapped * (1.0 + 1e-9),
        "direct {} vs mapped {best_mapped}",
        d.objective_value
    );
    assert!(t.controller.as_discrete().is_none() && m.controller.as_discrete().is_none());
    let cz = d
        .controller
        .as_discrete()
        .expect("a direct design's controller is C(z)");
    // Biproper, third order, the integrator's pole at z = 1 (its coefficients' root).
    assert_eq!((cz.tf.num().degree(), cz.tf.den().degree()), (3, 3));
    let nearest = cz
        .shifted
        .poles_minus_one
        .iter()
        .map(|r| r.norm())
        .fold(f64::INFINITY, f64::min);
    assert!(nearest < 1e-12, "{nearest}");
    let den_at_1: f64 = cz.tf.den().ascending().iter().sum();
    assert!(den_at_1.abs() < 1e-12, "{den_at_1}");
}

#[test]
fn direct_controller_matches_python_control() {
    let (sp, d) = &designs()[2];
    let cz = d.controller.as_discrete().unwrap().clone();
    let samp = sp.sampling.unwrap();
    let rs = RateSensor::new(sp.gyro.clone(), d.controller.clone());
    let sm = verify_sampled(&rs, samp, &[20.0]).unwrap();
    let m = &sm.metrics;
    let w = probe_w(&sm, samp);
    let input = json!([{
        "id": "mg4 direct", "A": rs.gyro.a, "H": rs.gyro.h,
        "num": cz.tf.num().descending(), "den": cz.tf.den().descending(),
        "rate_hz": samp.rate_hz, "delay": samp.delay_samples,
        "method": "direct", "prewarp_hz": null,
        "w": w, "dense": 4000, "step_count": STEP_COUNT,
    }]);
    let refs = run_python_json("sampled_ref.py", &[], &input);
    let r = &refs[0];
    for (a, b) in [
        (&sm.controller_z_num, floats(&r["ctrl_num"])),
        (&sm.controller_z_den, floats(&r["ctrl_den"])),
    ] {
        let scale = b.iter().fold(0.0f64, |x, y| x.max(y.abs()));
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() <= 1e-9 * scale, "C(z) {a:?} vs {b:?}");
        }
    }
    let pp = cplx(&r["poles"]);
    assert_poles_match("mg4 direct", &pp, &sm);
    let max_py = pp.iter().map(|p| p.norm()).fold(0.0, f64::max);
    assert!(m.stable && max_py < 1.0, "{max_py}");
    let close = |a: Option<f64>, b: &Value, what: &str| {
        let (x, y) = (a.unwrap(), b.as_f64().unwrap());
        assert!((x - y).abs() <= 1e-6, "{what} {x} vs {y}");
    };
    close(m.loop_at_a_time.gain_margin_db, &r["gm_db"], "GM dB");
    close(m.loop_at_a_time.phase_margin_deg, &r["pm_deg"], "PM deg");
    let l = SampledLoop::new(&rs, samp).unwrap();
    let (main, cross, lx) = (cplx(&r["main"]), cplx(&r["cross"]), cplx(&r["lx"]));
    for (i, &wi) in w.iter().enumerate() {
        let p = l.at(wi);
        let ok = |a: C, b: C, tol: f64| (a - b).norm() <= tol * b.norm() + 1e-12;
        assert!(
            ok(p.main, main[i], 1e-7),
            "main at {wi}: {} {}",
            p.main,
            main[i]
        );
        assert!(
            ok(p.cross, cross[i], 1e-6),
            "cross at {wi}: {} {}",
            p.cross,
            cross[i]
        );
        assert!(ok(p.loop_at_a_time, lx[i], 1e-7), "L_x at {wi}");
        let sig = floats(&r["sigma_at_w"][i]);
        for (a, b) in [p.sigma_s, p.sigma_t, p.sigma_disk].iter().zip(&sig) {
            assert!((a - b).abs() <= 1e-7 * b.max(1.0), "σ at {wi}: {a} vs {b}");
        }
    }
    let dense = floats(&r["dense_peaks"]);
    let rb = &m.robustness;
    for (k, pk) in [rb.sensitivity.peak_db, rb.complementary.peak_db]
        .into_iter()
        .enumerate()
    {
        let lin = 10f64.powf(pk / 20.0);
        assert!(dense[k] <= lin * (1.0 + 1e-9), "dense peak {k} above ours");
    }
    assert!(dense[2] * rb.disk.alpha <= 1.0 + 1e-9, "dense disk peak");
    let cl = closed_loop(&l).unwrap();
    let y = step_samples(&cl, rs.gyro.h, samp.sample_period_s(), STEP_COUNT);
    let yp = floats(&r["step"]);
    let scale = yp.iter().fold(1.0f64, |x, v| x.max(v.abs()));
    for (k, (a, b)) in y.iter().zip(&yp).enumerate() {
        assert!((a - b).abs() <= 1e-7 * scale, "step[{k}] {a} vs {b}");
    }
}

/// The written design, read back and verified, gives the synthesis's figures; and
/// `dtg-synth` then `dtg-synth verify` on the files agree.
#[test]
fn direct_design_round_trips_through_verify() {
    let (sp, d) = &designs()[2];
    let v = dtg_synth::output::design_value(sp, "mg4.yaml", d);
    let text = serde_yaml::to_string(&v).unwrap();
    let design = parse_design("design.yaml", &text).unwrap();
    let samp = design.sampling.unwrap();
    // The design read back is the synthesis's controller itself: C(z) as its written
    // coefficients give it, the form every point of the search was judged in.
    assert_eq!(design.controller, d.controller);
    let rs = RateSensor::new(design.gyro.clone(), design.controller.clone());
    let sm = verify_sampled(&rs, samp, &[20.0]).unwrap();
    let (a, b) = (&sm.metrics, &d.metrics);
    let near = |x: f64, y: f64, what: &str| {
        assert!(
            (x - y).abs() <= 1e-12 * y.abs().max(1.0),
            "{what}: {x} vs {y}"
        )
    };
    near(
        a.loop_channels.cross_error_pct[0].1,
        b.loop_channels.cross_error_pct[0].1,
        "cross error",
    );
    near(
        a.loop_at_a_time.gain_margin_db.unwrap(),
        b.loop_at_a_time.gain_margin_db.unwrap(),
        "GM",
    );
    near(
        a.loop_at_a_time.phase_margin_deg.unwrap(),
        b.loop_at_a_time.phase_margin_deg.unwrap(),
        "PM",
    );
    near(a.robustness.disk.alpha, b.robustness.disk.alpha, "disk α");
    near(
        a.loop_channels.bandwidth_hz.unwrap(),
        b.loop_channels.bandwidth_hz.unwrap(),
        "bandwidth",
    );

    // The command line: synthesize, then verify the file written.
    let dir = tempfile::tempdir().unwrap();
    let spec_path = dir.path().join("mg4_direct.yaml");
    std::fs::write(&spec_path, mg4_text("direct")).unwrap();
    let out = dir.path().join("out");
    let o = run(&[s(&spec_path), "--out", s(&out)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let dfile = out.join("design.yaml");
    let o = run(&["verify", s(&dfile), "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let j: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(j["sampling"]["discretization"], "direct");
    let written: Value = serde_yaml::from_str(&std::fs::read_to_string(&dfile).unwrap()).unwrap();
    for k in ["num", "den"] {
        let (x, y) = (
            floats(&j["controller_z"][k]),
            floats(&written["controller_z"][k]),
        );
        assert_eq!(x.len(), y.len());
        for (p, q) in x.iter().zip(&y) {
            assert!(
                (p - q).abs() <= 1e-15 * q.abs().max(1e-3),
                "{k}: {x:?} vs {y:?}"
            );
        }
    }
    let o = run(&["verify", s(&dfile)]);
    let first = String::from_utf8_lossy(&o.stdout);
    let first = first.lines().next().unwrap_or("");
    assert!(first.contains("1 sample delay, direct): stable"), "{first}");
    let note = "C(z) searched directly (discretization direct): the design is this C(z) itself, \
                with no K, T1, T2; the catalog loop and the analog optimum beside it are carried \
                to the rate by Tustin, and an analog-loop figure of C(z) is of its Tustin \
                equivalent (the continuous controller whose Tustin map it is)";
    assert!(String::from_utf8_lossy(&o.stdout).contains(note));
    let rep = dir.path().join("rep");
    let o = run(&["report", s(&dfile), "--out", s(&rep)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let md = std::fs::read_to_string(rep.join("report.md")).unwrap();
    assert!(md.contains(&format!("{note}.")), "{md}");
    assert!(md.contains("1 sample delay, direct"), "{md}");
    assert!(
        md.contains("afterwards, by Tustin: direct maps nothing)"),
        "{md}"
    );
    // The report of the synthesis and of `report` agree (the same C(z)).
    let synth_md = std::fs::read_to_string(out.join("report.md")).unwrap();
    let cz_line = |t: &str| {
        t.lines()
            .find(|l| l.starts_with("C(z) with its delay"))
            .map(str::to_string)
    };
    assert_eq!(cz_line(&md), cz_line(&synth_md));
    assert!(cz_line(&md).is_some());
}

/// Refused, naming file, line and field: `direct` on a fixed loop, `prewarp_hz` with
/// `direct`, a direct design without `controller_z` or at another rate.
#[test]
fn refusals_name_file_line_and_field() {
    let dir = tempfile::tempdir().unwrap();
    let vendor = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/specs/mg4_vendor.yaml"
    ))
    .unwrap();
    let p = dir.path().join("fixed.yaml");
    std::fs::write(
        &p,
        format!("{vendor}\nsampling: {{rate_hz: 4000, discretization: direct}}\n"),
    )
    .unwrap();
    let e = read_spec_to_synthesize(&p).unwrap_err();
    assert_eq!(e.field.as_deref(), Some("sampling.discretization"), "{e}");
    assert!(e.line.is_some(), "{e}");
    assert!(e.message.contains("`fixed` loop has none to search"), "{e}");
    let o = run(&[s(&p), "--out", s(&dir.path().join("x"))]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("sampling.discretization"),
        "{}",
        stderr(&o)
    );

    let text = mg4_text("direct").replace(
        "discretization: direct}",
        "discretization: direct, prewarp_hz: 300}",
    );
    let e = parse_spec("mg4.yaml", &text).unwrap_err();
    assert_eq!(e.field.as_deref(), Some("sampling.prewarp_hz"), "{e}");
    assert!(
        e.line.is_some() && e.message.contains("not with direct"),
        "{e}"
    );

    let (sp, d) = &designs()[2];
    let v = dtg_synth::output::design_value(sp, "mg4.yaml", d);
    let text = serde_yaml::to_string(&v).unwrap();
    let mut no_z: Value = serde_yaml::from_str(&text).unwrap();
    no_z.as_object_mut().unwrap().remove("controller_z");
    let e = parse_design("d.yaml", &serde_yaml::to_string(&no_z).unwrap()).unwrap_err();
    assert_eq!(e.field.as_deref(), Some("sampling.discretization"), "{e}");
    assert!(
        e.line.is_some() && e.message.contains("controller_z"),
        "{e}"
    );
    let mut other_rate: Value = serde_yaml::from_str(&text).unwrap();
    other_rate["controller_z"]["rate_hz"] = json!(8000.0);
    let e = parse_design("d.yaml", &serde_yaml::to_string(&other_rate).unwrap()).unwrap_err();
    assert_eq!(e.field.as_deref(), Some("controller_z.rate_hz"), "{e}");
    assert!(e.line.is_some(), "{e}");
    // `verify --rate-hz` on a direct design: its C(z) is of the file's rate only.
    let f = dir.path().join("d.yaml");
    std::fs::write(&f, &text).unwrap();
    let o = run(&[
        "verify",
        s(&f),
        "--rate-hz",
        "8000",
        "--discretization",
        "direct",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("the controller is C(z) at 4000 Hz, and the loop asks for 8000 Hz"),
        "{}",
        stderr(&o)
    );
    // Nor is C(z) itself mapped by another discretization.
    let o = run(&[
        "verify",
        s(&f),
        "--rate-hz",
        "4000",
        "--discretization",
        "tustin",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("it maps by no `tustin`"),
        "{}",
        stderr(&o)
    );
    // The JSON state space is of a continuous loop, which C(z) itself is not; the scripts
    // rebuild its sampled loop (tests/export_sampled.rs), C is its own.
    let o = run(&["export", s(&f), "--to", "json-ss"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("`--to c` writes"), "{}", stderr(&o));
    assert!(stderr(&o).contains("field `controller`"), "{}", stderr(&o));
    for to in ["python-control", "matlab"] {
        let o = run(&["export", s(&f), "--to", to]);
        assert_eq!(o.status.code(), Some(0), "{to}: {}", stderr(&o));
    }
    let o = run(&["export", s(&f), "--to", "c"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // A direct design names no loop beside C(z).
    let mut with_loop: Value = serde_yaml::from_str(&text).unwrap();
    with_loop["loop"] = json!({"K": 0.4, "T1": 0.046, "T2": 2.6e-4});
    let e = parse_design("d.yaml", &serde_yaml::to_string(&with_loop).unwrap()).unwrap_err();
    assert_eq!(e.field.as_deref(), Some("loop"), "{e}");
}

/// specs/mg4.yaml at 4 kHz/1 with `direct` and the cross error judged as the worst over
/// [1, 20] Hz (in place of `cross_error_at_hz`).
fn mg4_band_text() -> String {
    let text = mg4_text("direct");
    let at = text
        .lines()
        .find(|l| l.trim_start().starts_with("cross_error_at_hz:"))
        .unwrap()
        .to_string();
    text.replace(&at, "  cross_error_band_hz: [1, 20]")
}

/// The check named `name` of a checks list as `verify --json` and design files write it.
fn check_value(checks: &Value, name: &str) -> f64 {
    checks
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["requirement"] == name)
        .and_then(|c| c["value"].as_f64())
        .unwrap_or_else(|| panic!("{name} has no value: {checks}"))
}

/// With a band, the cross error of a direct design is the band's worst on its own C(z):
/// a number (not "no crossover"), met, and what `verify` computes for the written design
/// (to 1e-9: the design read back is the C(z) judged). The summary gives the design's
/// C(z), not the mapped start's K, T1, T2, and the catalog loop's column has figures.
#[test]
fn direct_band_cross_error_is_the_written_designs() {
    let sp = parse_spec("mg4_band.yaml", &mg4_band_text()).unwrap();
    let d = synthesize(&sp);
    assert!(d.met, "{:?}", d.checks);
    let c = d
        .checks
        .iter()
        .find(|c| c.requirement == dtg_synth::Requirement::CrossErrorPct)
        .unwrap();
    let value = c.value.expect("a band cross error, not \"no crossover\"");
    assert!(value.is_finite() && c.met, "{c:?}");
    assert!(c.note.contains("worst over [1, 20] Hz"), "{}", c.note);
    let cz = d.controller.as_discrete().expect("the design is C(z)");
    // The band's worst on the design's own loop.
    let rs = RateSensor::new(sp.gyro.clone(), d.controller.clone());
    let (_, band) = dtg_synth::verify::sampled::worst_cross_error_pct(
        &rs,
        sp.sampling.unwrap(),
        None,
        [1.0, 20.0],
    )
    .unwrap();
    assert_eq!(band, value);

    let dir = tempfile::tempdir().unwrap();
    let spec_path = dir.path().join("mg4_band.yaml");
    std::fs::write(&spec_path, mg4_band_text()).unwrap();
    let out = dir.path().join("out");
    let o = run(&[s(&spec_path), "--out", s(&out)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let summary = String::from_utf8_lossy(&o.stdout).to_string();
    let first = summary.lines().next().unwrap();
    let num = cz.tf.num().descending();
    let printed: f64 = first
        .split_once("C(z) = [")
        .and_then(|(_, r)| r.split(',').next())
        .and_then(|x| x.trim().parse().ok())
        .unwrap_or(f64::NAN);
    assert!(
        first.starts_with("mg4: met — C(z) = [")
            && (printed - num[0]).abs() <= 1e-7 * num[0].abs()
            && !first.contains("K = ")
            && !first.contains("T1"),
        "{first}"
    );
    let row = summary
        .lines()
        .find(|l| l.starts_with("cross_error_pct"))
        .unwrap();
    assert!(!row.contains("no crossover"), "{row}");
    // The catalog loop, carried to the rate by Tustin, has its figures in the last column.
    let catalog = dtg_synth::verify::sampled::verify_sampled(
        &RateSensor::new(
            sp.gyro.clone(),
            dtg_synth::model::Controller::from(dtg_synth::model::catalog::find("MG-4").unwrap().lp),
        ),
        sp.sampling.unwrap().mapped(),
        &[20.0],
    )
    .unwrap();
    let cat_bw = format!("{:.2}", catalog.metrics.loop_channels.bandwidth_hz.unwrap());
    let bw_row = summary
        .lines()
        .find(|l| l.starts_with("bandwidth_hz"))
        .unwrap();
    assert!(bw_row.ends_with(&format!("{cat_bw} (pass)")), "{bw_row}");

    let written: Value =
        serde_yaml::from_str(&std::fs::read_to_string(out.join("design.yaml")).unwrap()).unwrap();
    assert_eq!(written["controller"], json!({"structure": "discrete"}));
    assert!(written.get("loop").is_none_or(Value::is_null));
    let o = run(&["verify", s(&out.join("design.yaml")), "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let j: Value = serde_json::from_slice(&o.stdout).unwrap();
    let (v, w) = (
        check_value(&j["checks"], "cross_error_pct"),
        check_value(&written["checks"], "cross_error_pct"),
    );
    assert!((v - value).abs() <= 1e-9 * value, "{v} vs {value}");
    assert!((w - value).abs() <= 1e-9 * value, "{w} vs {value}");
    // Every check of the written design as `verify` gives it.
    for k in written["checks"].as_array().unwrap() {
        let name = k["requirement"].as_str().unwrap();
        let (a, b) = (
            check_value(&j["checks"], name),
            k["value"].as_f64().unwrap(),
        );
        assert!(
            (a - b).abs() <= 1e-9 * b.abs().max(1e-9),
            "{name}: {a} vs {b}"
        );
    }

    // The report gives the design's C(z) and no K, T1, T2 of it; the catalog loop's
    // column has its figures.
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        md.contains("Torquer feedback of each channel: C(z) itself (`discrete`"),
        "{md}"
    );
    let k_row = md.lines().find(|l| l.starts_with("| K, N·m/rad")).unwrap();
    assert_eq!(k_row, "| K, N·m/rad | - | 0.31200 |");
    let bw = md
        .lines()
        .find(|l| l.starts_with("| `bandwidth_hz`"))
        .unwrap();
    assert!(bw.contains(&format!("| {cat_bw} | pass |")), "{bw}");
}

/// specs/mg4_comp.yaml's compensator on a direct loop at 4 kHz/1: designed on the loop of
/// the design's own C(z), met, the compensated band worst far below the loop alone's, and
/// what the verifier gives for that loop and compensator.
#[test]
fn a_compensator_is_designed_on_a_direct_loop() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/specs/mg4_comp.yaml"))
        .unwrap()
        + "sampling: {rate_hz: 4000, delay_samples: 1, discretization: direct}\n";
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("mg4_comp_direct.yaml");
    std::fs::write(&f, &text).unwrap();
    let sp = read_spec_to_synthesize(&f).unwrap();
    let d = synthesize(&sp);
    assert!(d.met, "{:?} {:?}", d.compensator_failure, d.checks);
    assert!(d.controller.as_discrete().is_some());
    let comp = d.compensator.as_ref().expect("a compensator");
    let bc = d.band_cross.unwrap();
    eprintln!(
        "direct + compensator: compensated {:.5} %, loop alone {:.4} %",
        bc.compensated.1, bc.loop_only.1
    );
    assert!(bc.compensated.1 < 0.05 * bc.loop_only.1, "{bc:?}");
    assert!(bc.compensated.1 <= 0.2, "{bc:?}");
    let rs = RateSensor::new(sp.gyro.clone(), d.controller.clone());
    let s = sp.sampling.unwrap();
    let w = |c| {
        dtg_synth::verify::sampled::worst_cross_error_pct(&rs, s, c, [0.1, 20.0])
            .unwrap()
            .1
    };
    assert!((w(Some(&comp.c)) - bc.compensated.1).abs() <= 1e-12 * bc.compensated.1);
    assert!((w(None) - bc.loop_only.1).abs() <= 1e-12 * bc.loop_only.1);
}
