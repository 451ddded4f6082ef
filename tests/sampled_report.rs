//! `dtg-synth report` of a design with `sampling:`: the report of its sampled loop, every
//! check as `dtg-synth verify` gives it; the figure sampled.svg, its curves against
//! python-control (tests/python/sampled_figure_ref.py), its frequency axis ending at the
//! Nyquist frequency, rasterised; and the designs the sampled verifier refuses, refused
//! alike by `verify` and `report` (exit 1, nothing written).

mod common;

use common::cli::{run, s, stderr, MG4_DESIGN};
use common::{catalog_loops, run_python_json};
use dtg_synth::report::figures::{sampled_curves, sampled_lo_hz};
use dtg_synth::spec::sampling::{Discretization, Sampling};
use dtg_synth::verify::sampled::SampledLoop;
use num_complex::Complex64 as C;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

fn tmp(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("dtg-sampled-report-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The synthesized MG-4 design of results/ with `extra` appended.
fn mg4_design(dir: &Path, name: &str, extra: &str) -> PathBuf {
    let src = format!("{}/tests/data/mg4_design.yaml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(src).unwrap();
    let p = dir.join(format!("{name}.yaml"));
    std::fs::write(&p, format!("{text}{extra}")).unwrap();
    p
}

/// The requirements table of a report.md: (requirement, achieved as printed, passed).
fn report_checks(md: &str) -> Vec<(String, String, bool)> {
    let start = md.find("## Requirements").expect("a requirements section");
    md[start..]
        .lines()
        .skip_while(|l| !l.starts_with("| requirement"))
        .skip(2)
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            let c: Vec<&str> = l.split('|').map(str::trim).collect();
            let result = c[6];
            assert!(result == "pass" || result == "**FAIL**", "{l}");
            (
                c[1].trim_matches('`').to_string(),
                c[4].to_string(),
                result == "pass",
            )
        })
        .collect()
}

/// One check of `verify --json`: requirement, value, met.
type VerifyCheck = (String, Option<f64>, bool);

/// `verify --json` of `f`: exit code and checks.
fn verify_checks(f: &Path) -> (Option<i32>, Vec<VerifyCheck>) {
    let o = run(&["verify", s(f), "--json"]);
    let v: Value = serde_json::from_slice(&o.stdout).unwrap_or_else(|e| {
        panic!("verify --json of {}: {e}: {}", f.display(), stderr(&o));
    });
    let checks = v["checks"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            (
                c["requirement"].as_str().unwrap().to_string(),
                c["value"].as_f64(),
                c["met"].as_bool().unwrap(),
            )
        })
        .collect();
    (o.status.code(), checks)
}

/// The report and `verify` of a sampled MG-4 design agree on the exit code, the verdict
/// and every check (its value to the report's four digits). The design's sensitivity
/// limit relaxed to 5 dB (its analog peak binds at 4.49 dB, which any sampling lag
/// raises): not met at 2 kHz with one sample delay, nor at 4 kHz with one (gain margin,
/// disk margin, sensitivity peak 6.4 dB), met at 20 kHz without delay.
#[test]
fn sampled_report_verdict_is_verifys() {
    let d = tmp("verdict");
    for (rate, delay, met) in [(2000, 1, false), (20000, 0, true), (4000, 1, false)] {
        let f = mg4_design(
            &d,
            &format!("mg4_{rate}_{delay}"),
            &format!("sampling:\n  rate_hz: {rate}\n  delay_samples: {delay}\n"),
        );
        let text = std::fs::read_to_string(&f).unwrap();
        let relaxed = text.replacen(
            "  sensitivity_peak_db: 4.5\n",
            "  sensitivity_peak_db: 5.0\n",
            1,
        );
        assert_ne!(relaxed, text, "the design's sensitivity limit");
        std::fs::write(&f, relaxed).unwrap();
        let out = d.join(format!("out_{rate}_{delay}"));
        let o = run(&["report", s(&f), "--out", s(&out)]);
        let (vcode, vchecks) = verify_checks(&f);
        let want = Some(if met { 0 } else { 2 });
        assert_eq!(o.status.code(), want, "{rate} Hz: {}", stderr(&o));
        assert_eq!(vcode, want, "{rate} Hz");
        let md = std::fs::read_to_string(out.join("report.md")).unwrap();
        let title = md.lines().next().unwrap();
        assert_eq!(
            title,
            if met { "# mg4: met" } else { "# mg4: NOT MET" },
            "{rate} Hz"
        );
        assert!(
            md.contains("sampled loop ("),
            "{rate} Hz: no stability line"
        );
        assert!(md.contains("controller_z: num ["), "{rate} Hz: no C(z)");
        let rchecks = report_checks(&md);
        assert_eq!(rchecks.len(), vchecks.len(), "{rate} Hz");
        for ((rr, ra, rm), (vr, vv, vm)) in rchecks.iter().zip(&vchecks) {
            assert_eq!(rr, vr, "{rate} Hz");
            assert_eq!(rm, vm, "{rate} Hz: {rr}");
            // no value (a step not settled within the horizon): the report says why
            let Some(v) = *vv else {
                assert!(ra.starts_with("none ("), "{rate} Hz: {rr}: {ra}");
                continue;
            };
            let printed: f64 = ra.parse().unwrap_or_else(|_| panic!("{rr}: {ra}"));
            assert!(
                (printed - v).abs() <= 5e-4 * v.abs().max(1e-3),
                "{rate} Hz: {rr} report {printed} verify {v}"
            );
        }
        // the sampled report draws only its sampled figure
        let files: Vec<String> = std::fs::read_dir(&out)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".svg"))
            .collect();
        assert_eq!(files, ["sampled.svg"], "{rate} Hz");
        assert!(
            md.contains("](sampled.svg)"),
            "{rate} Hz: figure not referenced"
        );
        let html = std::fs::read_to_string(out.join("report.html")).unwrap();
        assert!(
            html.contains("sampled.svg") || html.contains("<svg"),
            "{rate} Hz"
        );
    }
    let _ = std::fs::remove_dir_all(d);
}

/// The curves of sampled.svg against python-control: L_x of the analog loop and of the
/// sampled loop (ZOH plant, Tustin or ZOH controller, z^-d) on every point of the
/// figure's grid, to 1e-6 relative.
#[test]
fn sampled_figure_curves_match_python_control() {
    let methods = [Discretization::Tustin, Discretization::Zoh];
    let rates = [2000.0, 5000.0, 20000.0];
    let mut input = Vec::new();
    let mut ours = Vec::new();
    for (i, rs) in catalog_loops().into_iter().enumerate() {
        for (j, &rate_hz) in rates.iter().enumerate() {
            let s = Sampling {
                rate_hz,
                delay_samples: (i + j) % 3,
                discretization: methods[(i + j) % 2],
            };
            let l = SampledLoop::new(&rs, s).unwrap();
            let c = sampled_curves(&l, sampled_lo_hz(None));
            let (n, d) = rs.controller.num_den();
            let id = format!("{} {rate_hz} Hz {s:?}", rs.gyro.name);
            input.push(json!({
                "id": id, "A": rs.gyro.a, "H": rs.gyro.h,
                "num": n.descending(), "den": d.descending(),
                "rate_hz": rate_hz, "delay": s.delay_samples,
                "method": s.discretization.name(), "f_hz": c.freq_hz,
            }));
            ours.push((id, c));
        }
    }
    let refs = run_python_json("sampled_figure_ref.py", &[], &Value::Array(input));
    let cplx = |v: &Value| -> Vec<C> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|p| C::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
            .collect()
    };
    let mut worst: f64 = 0.0;
    for ((id, c), r) in ours.iter().zip(refs.as_array().unwrap()) {
        for (what, mine, theirs) in [
            ("analog", &c.analog, cplx(&r["analog"])),
            ("sampled", &c.sampled, cplx(&r["sampled"])),
        ] {
            assert_eq!(mine.len(), theirs.len(), "{id} {what}");
            for (k, (a, b)) in mine.iter().zip(&theirs).enumerate() {
                // relative; an absolute floor where L_x vanishes (Tustin's zero at z = -1)
                let err = (a - b).norm() / b.norm().max(1e-6);
                worst = worst.max(err);
                assert!(
                    (a - b).norm() <= 1e-6 * b.norm() + 1e-12,
                    "{id} {what} at {} Hz: {a} vs {b} ({err:e})",
                    c.freq_hz[k]
                );
            }
        }
    }
    eprintln!("worst relative difference {worst:e}");
}

/// Points (x, y) of every `<polyline>` with `stroke` and `stroke-width`.
fn polylines(svg: &str, stroke: &str, width: &str) -> Vec<Vec<(f64, f64)>> {
    let attr = format!("stroke=\"{stroke}\" stroke-width=\"{width}\" points=\"");
    svg.split("<polyline")
        .skip(1)
        .filter_map(|p| {
            let at = p.find(&attr)? + attr.len();
            let pts = &p[at..at + p[at..].find('"')?];
            Some(
                pts.split_whitespace()
                    .map(|xy| {
                        let (x, y) = xy.split_once(',').unwrap();
                        (x.parse().unwrap(), y.parse().unwrap())
                    })
                    .collect(),
            )
        })
        .collect()
}

/// The frequency axis of sampled.svg ends at Nyquist: the curves of both loops end on the
/// labelled vertical Nyquist line, which is the right end of the x axis; the grid's last
/// point is the Nyquist frequency itself. The figure rasterises to its declared size,
/// the canvas of the other frequency-response figures.
#[test]
fn sampled_figure_ends_at_nyquist_and_rasterises() {
    use common::raster::{rasterise, rsvg_or_skip};
    let d = tmp("axis");
    // 3 kHz: Nyquist 1500 Hz is no decade, the analog figures would run to 1e4 Hz
    let f = mg4_design(
        &d,
        "mg4_3k",
        "sampling:\n  rate_hz: 3000\n  delay_samples: 0\n",
    );
    let out = d.join("out");
    let o = run(&["report", s(&f), "--out", s(&out)]);
    assert!(matches!(o.status.code(), Some(0 | 2)), "{}", stderr(&o));
    let svg_path = out.join("sampled.svg");
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    assert!(svg.contains("Nyquist 1500 Hz"), "no Nyquist label");
    // the Nyquist lines: vertical, black, 2 px (20 canvas units)
    let nyq: Vec<f64> = polylines(&svg, "#000000", "20")
        .into_iter()
        .filter(|p| p.len() == 2 && p[0].0 == p[1].0)
        .map(|p| p[0].0)
        .collect();
    assert_eq!(nyq.len(), 2, "one Nyquist line per panel: {nyq:?}");
    assert_eq!(nyq[0], nyq[1]);
    let x_n = nyq[0];
    // the x axes (black, 1 px, horizontal) end there
    let axis_ends: Vec<f64> = polylines(&svg, "#000000", "10")
        .into_iter()
        .filter(|p| p.len() == 2 && p[0].1 == p[1].1 && (p[1].0 - p[0].0).abs() > 5000.0)
        .map(|p| p[0].0.max(p[1].0))
        .collect();
    assert_eq!(axis_ends.len(), 2, "{axis_ends:?}");
    for e in axis_ends {
        assert!(
            (e - x_n).abs() <= 2.0,
            "axis ends at {e}, Nyquist line at {x_n}"
        );
    }
    // both loops' curves (sampled blue, analog green) reach it and go no further (the
    // legend's samples lie in the side column, right of the 960 px of plots)
    for colour in ["#0072B2", "#009E73"] {
        let max_x = polylines(&svg, colour, "20")
            .iter()
            .flatten()
            .map(|p| p.0)
            .filter(|&x| x < 9600.0)
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(
            (max_x - x_n).abs() <= 2.0,
            "{colour} ends at {max_x}, Nyquist {x_n}"
        );
    }
    let rs = catalog_loops().remove(0);
    let s3k = Sampling {
        rate_hz: 3000.0,
        delay_samples: 0,
        discretization: Discretization::Tustin,
    };
    let c = sampled_curves(&SampledLoop::new(&rs, s3k).unwrap(), 0.1);
    assert_eq!(c.freq_hz.last(), Some(&1500.0));
    assert!(c.freq_hz.iter().all(|&f| f <= 1500.0));

    let Some(rsvg) = rsvg_or_skip("sampled_figure_ends_at_nyquist_and_rasterises") else {
        return;
    };
    let declared = |t: &str| -> u32 {
        let at = svg.find(&format!(" {t}=\"")).unwrap() + t.len() + 3;
        svg[at..at + svg[at..].find('"').unwrap()].parse().unwrap()
    };
    let (w, h) = rasterise(&rsvg, &svg_path, &d.join("sampled.png"));
    assert_eq!((w, h), (declared("width"), declared("height")));
    // plots 960 px wide, a side column of at least 400 px, two panels (880 px)
    assert_eq!(h, 880);
    assert!((960 + 14 + 400..2400).contains(&w), "width {w}");
    // the analog report's margin figure of the same design has the same canvas height
    let analog = tmp("axis-analog");
    let fa = mg4_design(&analog, "mg4", "");
    let oa = run(&["report", s(&fa), "--out", s(&analog.join("out"))]);
    assert_eq!(oa.status.code(), Some(0), "{}", stderr(&oa));
    let (_, ha) = rasterise(
        &rsvg,
        &analog.join("out/margin.svg"),
        &analog.join("margin.png"),
    );
    assert_eq!(ha, h);
    let _ = std::fs::remove_dir_all(d);
    let _ = std::fs::remove_dir_all(analog);
}

/// A compensator, a band cross error and any settling band are judged on the sampled
/// loop by `verify` and `report` alike (the same checks, the same exit code); a band
/// whose top is not below Nyquist is refused by both, naming the file, line and field,
/// exit 1, nothing written, and by `verify --rate-hz` on the option.
#[test]
fn verify_and_report_judge_alike() {
    let d = tmp("judge");
    let cases = [
        (
            "comp",
            "compensator:\n  num: [0.0, 1.0e-3]\n  den: [1.0e-3, 1.0]\nrequirements:\n  cross_error_pct: 5.0\nsampling:\n  rate_hz: 20000\n",
            "cross_error_pct",
        ),
        (
            "band",
            "requirements:\n  cross_error_band_hz: [1.0, 10.0]\n  cross_error_pct: 5.0\nsampling:\n  rate_hz: 20000\n",
            "cross_error_pct",
        ),
        (
            "settle",
            "requirements:\n  settling_time_s: 0.5\n  settling_band_pct: 5.0\nsampling:\n  rate_hz: 20000\n",
            "settling_time_s",
        ),
        (
            "band4k",
            "requirements:\n  cross_error_band_hz: [1.0, 20.0]\n  cross_error_pct: 5.0\nsampling:\n  rate_hz: 4000\n  delay_samples: 1\n",
            "cross_error_pct",
        ),
    ];
    for (tag, extra, key) in cases {
        let f = d.join(format!("{tag}.yaml"));
        std::fs::write(&f, format!("{MG4_DESIGN}{extra}")).unwrap();
        let v = run(&["verify", s(&f), "--json"]);
        let out = d.join(format!("out_{tag}"));
        let r = run(&["report", s(&f), "--out", s(&out)]);
        let code = v.status.code();
        assert!(matches!(code, Some(0 | 2)), "{tag}: {}", stderr(&v));
        assert_eq!(r.status.code(), code, "{tag}: {}", stderr(&r));
        let j: serde_json::Value = serde_json::from_slice(&v.stdout).unwrap();
        let check = j["checks"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["requirement"] == key)
            .unwrap_or_else(|| panic!("{tag}: no {key} check"))
            .clone();
        let value = check["value"].as_f64().unwrap();
        assert!(value.is_finite() && value > 0.0, "{tag}: {check}");
        let md = std::fs::read_to_string(out.join("report.md")).unwrap();
        assert!(md.contains(key), "{tag}: the report has no {key}");
        if tag == "comp" {
            // The report gives the compensator's C(z) the figures are of, verify's.
            let num: Vec<String> = j["compensator_z"]["num"]
                .as_array()
                .unwrap_or_else(|| panic!("{tag}: no compensator_z in {}", j["compensator_z"]))
                .iter()
                .map(|x| format!("{:e}", x.as_f64().unwrap()))
                .collect();
            let want = format!("compensator_z: num [{}]", num.join(", "));
            assert!(md.contains(&want), "{tag}: the report has no {want}");
        }
        if tag.starts_with("band") {
            // The channels table's band row is the checked figure, on the unit circle.
            let row = md
                .lines()
                .find(|l| l.starts_with("| worst cross error over"))
                .unwrap_or_else(|| panic!("{tag}: no band row"));
            let cell: f64 = row
                .split('|')
                .nth(2)
                .unwrap()
                .split_whitespace()
                .next()
                .unwrap()
                .parse()
                .unwrap();
            assert!(
                (cell - value).abs() <= 5e-4 * value,
                "{tag}: {row} vs {value}"
            );
        }
    }
    // the band's top at or above Nyquist (20 kHz: 10 kHz)
    let band = "requirements:\n  cross_error_band_hz: [1.0, 12000.0]\n  cross_error_pct: 5.0\n";
    let f = d.join("nyquist.yaml");
    std::fs::write(
        &f,
        format!("{MG4_DESIGN}{band}sampling:\n  rate_hz: 20000\n"),
    )
    .unwrap();
    let v = run(&["verify", s(&f)]);
    let out = d.join("out_nyquist");
    let r = run(&["report", s(&f), "--out", s(&out)]);
    assert_eq!(v.status.code(), Some(1), "{}", stderr(&v));
    assert_eq!(r.status.code(), Some(1), "{}", stderr(&r));
    let want = format!(
        "{}:5: field `requirements.cross_error_band_hz`: ",
        f.display()
    );
    assert!(stderr(&v).contains(&want), "{}", stderr(&v));
    assert!(stderr(&v).contains("Nyquist"), "{}", stderr(&v));
    assert_eq!(stderr(&v), stderr(&r));
    assert!(!out.exists());
    let f = d.join("nyquist_analog.yaml");
    std::fs::write(&f, format!("{MG4_DESIGN}{band}")).unwrap();
    let a = run(&["verify", s(&f)]);
    assert!(matches!(a.status.code(), Some(0 | 2)), "{}", stderr(&a));
    let v = run(&["verify", s(&f), "--rate-hz", "20000"]);
    assert_eq!(v.status.code(), Some(1), "{}", stderr(&v));
    assert!(stderr(&v).contains("--rate-hz"), "{}", stderr(&v));
    assert!(stderr(&v).contains("cross_error_band_hz"), "{}", stderr(&v));
    let _ = std::fs::remove_dir_all(d);
}
