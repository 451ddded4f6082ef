//! The settling requirement: `settling_time_s` with its band `settling_band_pct`. The time
//! to any band agrees with the step metrics' 2 % and 0.1 % figures (which tests/export.rs
//! holds to python-control's exact response), shrinks as the band widens, and the
//! requirement reads, checks and refuses bad input as the others do.

mod common;

use dtg_synth::model::catalog;
use dtg_synth::verify;
use std::path::Path;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

#[test]
fn time_to_a_band_is_the_step_metrics_figure_and_monotone() {
    let mut loops = common::catalog_loops();
    loops.extend(common::random_loops(30, 7));
    let mut checked = 0;
    for rs in &loops {
        let m = verify::verify(rs, None, &[20.0]);
        if !m.stable {
            assert_eq!(verify::settling_time_s(rs, None, 2.0), None);
            continue;
        }
        let st = m.loop_channels.step;
        for (band, want) in [(2.0, st.settling_time_s), (0.1, st.settling_time_0p1_pct_s)] {
            let got = verify::settling_time_s(rs, None, band);
            match (got, want) {
                (Some(a), Some(b)) => assert!((a - b).abs() <= 1e-9 * b.max(1e-6), "{a} {b}"),
                (a, b) => assert_eq!(a, b, "band {band} %"),
            }
        }
        let times: Vec<f64> = [10.0, 5.0, 2.0, 1.0, 0.5, 0.1, 0.01]
            .iter()
            .filter_map(|&b| verify::settling_time_s(rs, None, b))
            .collect();
        assert!(
            times.windows(2).all(|w| w[0] <= w[1] * (1.0 + 1e-12)),
            "{times:?}"
        );
        checked += 1;
    }
    assert!(checked >= 20, "{checked}");
}

fn design(dir: &Path, requirements: &str) -> std::path::PathBuf {
    let e = catalog::find("MG-4").unwrap();
    let p = dir.join("d.yaml");
    let text = format!(
        "name: t\ngyro: MG-4\nloop:\n  K: {:e}\n  T1: {:e}\n  T2: {:e}\nrequirements:\n{requirements}",
        e.lp.k, e.lp.t1, e.lp.t2
    );
    std::fs::write(&p, text).unwrap();
    p
}

fn verify_json(p: &Path) -> (i32, serde_json::Value, String) {
    let o = Command::new(BIN)
        .args(["verify", p.to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    let v = serde_json::from_slice(&o.stdout).unwrap_or(serde_json::Value::Null);
    (
        o.status.code().unwrap(),
        v,
        String::from_utf8_lossy(&o.stderr).into(),
    )
}

/// The check of the catalog MG-4 loop against a settling limit just above and just below
/// its own time to ±0.1 %.
#[test]
fn verify_checks_the_stated_band() {
    let dir = tempfile::tempdir().unwrap();
    let e = catalog::find("MG-4").unwrap();
    let rs = dtg_synth::model::RateSensor::new(e.gyro.clone(), e.lp);
    let t = verify::settling_time_s(&rs, None, 0.1).unwrap();
    for (limit, met) in [(t * 1.01, true), (t * 0.99, false)] {
        let p = design(
            dir.path(),
            &format!("  settling_time_s: {limit}\n  settling_band_pct: 0.1\n"),
        );
        let (code, v, err) = verify_json(&p);
        assert_eq!(code, if met { 0 } else { 2 }, "{err}");
        let checks = v["checks"].as_array().expect("checks");
        let c = checks
            .iter()
            .find(|c| c["requirement"] == "settling_time_s")
            .expect("the settling check");
        assert_eq!(c["met"], met, "{c}");
        let value = c["value"].as_f64().unwrap();
        assert!((value - t).abs() < 1e-9 * t, "{value} vs {t}");
    }
}

#[test]
fn bad_band_names_file_line_and_field() {
    let dir = tempfile::tempdir().unwrap();
    for bad in ["0", "-1", "80", ".nan"] {
        let p = design(
            dir.path(),
            &format!("  settling_time_s: 0.1\n  settling_band_pct: {bad}\n"),
        );
        let (code, _, err) = verify_json(&p);
        assert_eq!(code, 1, "{bad}: {err}");
        assert!(
            err.contains("d.yaml:9:") && err.contains("requirements.settling_band_pct"),
            "{bad}: {err}"
        );
    }
}
