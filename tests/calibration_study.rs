//! The closed-loop calibration study: a reduced study checked against
//! independent references (coverage counts recomputed from the per-unit CSV, the binomial
//! band by direct summation, the compensator counts from their CSV, the resolution
//! threshold against the closed form σ = LSB·sqrt(n² + 1/12)·sqrt(2/N) written out here and
//! the cross voltage of `model::bench_plan`), determinism, the README naming every file,
//! and the committed results/calibration/ equal to what the command writes.

use dtg_synth::calibrate::study::{run_study, Study, StudyConfig};
use dtg_synth::calibrate::PARAM_NAMES;
use dtg_synth::format::yaml::read_design;
use dtg_synth::model::testbench::{bench_plan, BenchOptions};
use dtg_synth::model::RateSensor;
use dtg_synth::report::calibration;
use dtg_synth::spec::DesignFile;
use std::path::Path;
use std::sync::OnceLock;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn design(name: &str) -> DesignFile {
    read_design(&Path::new(ROOT).join(format!("results/{name}/design.yaml"))).unwrap()
}

/// The plan of the MG-4 designs: 1, 2, 5, 10, 20 Hz at 10 °/s (γ = w0/ω).
fn points() -> Vec<(f64, f64)> {
    [1.0, 2.0, 5.0, 10.0, 20.0]
        .iter()
        .map(|&f: &f64| (f, 10.0 / (std::f64::consts::TAU * f)))
        .collect()
}

fn small_config() -> StudyConfig {
    StudyConfig {
        coverage_runs: vec![
            ("L-Card E14-440".into(), 2000.0, 40),
            ("USB-1402".into(), 2000.0, 40),
        ],
        comp_units: 3,
        sweep_lsb_mv: vec![0.3, 1.0, 3.0, 10.0],
        sweep_records: vec![(2000.0, 4), (2000.0, 1)],
        sweep_units: 4,
        sweep_comp_units: 1,
        ..StudyConfig::default()
    }
}

/// The reduced study and its files (computed once for all tests).
fn small() -> &'static (Study, Vec<(String, String)>) {
    static S: OnceLock<(Study, Vec<(String, String)>)> = OnceLock::new();
    S.get_or_init(|| {
        let s = run_study(
            &design("mg4_comp"),
            &design("mg4_robust"),
            &points(),
            &small_config(),
        );
        let f = calibration::files(&s, "dtg-synth calibration-study").unwrap();
        (s, f)
    })
}

fn file<'a>(files: &'a [(String, String)], name: &str) -> &'a str {
    &files.iter().find(|f| f.0 == name).unwrap().1
}

/// P(X ≤ k), X ~ Binomial(n, p), the pmf by its product recurrence down from
/// P(X = n) = p^n (no underflow for large n).
fn binom_cdf(n: usize, p: f64, k: i64) -> f64 {
    if k < 0 {
        return 0.0;
    }
    let mut pmf = vec![0.0; n + 1];
    pmf[n] = p.powi(n as i32);
    for j in (1..=n).rev() {
        pmf[j - 1] = pmf[j] * j as f64 / (n - j + 1) as f64 * (1.0 - p) / p;
    }
    pmf[..=(k as usize).min(n)].iter().sum()
}

#[test]
fn coverage_table_equals_the_counts_recomputed_from_the_csv() {
    let (s, files) = small();
    let csv = file(files, "coverage.csv");
    let readme = file(files, "README.md");
    for run in &s.coverage {
        let n = run.units();
        let mut counts = [0usize; 5];
        let mut rows = 0;
        for line in csv.lines().skip(1) {
            let c: Vec<&str> = line.split(',').collect();
            if c[0] != run.module.name {
                continue;
            }
            rows += 1;
            let x: Vec<f64> = c[4..8].iter().map(|v| v.parse().unwrap()).collect();
            let i = PARAM_NAMES.iter().position(|p| *p == c[3]).unwrap();
            // covered: the interval [lo, hi] holds the true value (from the numbers)
            counts[i] += (x[2] <= x[0] && x[0] <= x[3]) as usize;
            assert_eq!(c[8], ((x[2] <= x[0] && x[0] <= x[3]) as u8).to_string());
        }
        assert_eq!(rows, 5 * run.records.len());
        let row = readme
            .lines()
            .find(|l| l.starts_with(&format!("| {}, 2.00 kHz |", run.module.name)))
            .unwrap();
        let cells: Vec<String> = row
            .split('|')
            .map(|c| c.trim().trim_matches('*').to_string())
            .collect();
        let table: Vec<usize> = cells[4..9].iter().map(|c| c.parse().unwrap()).collect();
        assert_eq!(table, counts, "{row}");
        assert_eq!(cells[3], n.to_string());
        // the band: P(X < lo) ≤ 2.5 % < P(X ≤ lo), and the same from above
        let (lo, hi) = cells[9].split_once("..=").unwrap();
        let (lo, hi): (i64, i64) = (lo.parse().unwrap(), hi.parse().unwrap());
        assert!(binom_cdf(n, 0.95, lo - 1) <= 0.025 && binom_cdf(n, 0.95, lo) > 0.025);
        assert!(1.0 - binom_cdf(n, 0.95, hi) <= 0.025 + 1e-12);
        assert!(1.0 - binom_cdf(n, 0.95, hi - 1) > 0.025);
        // 95 % intervals on 40 units: every parameter well inside 30..=40
        for (i, k) in counts.iter().enumerate() {
            assert!(*k >= 30, "{} {}: {k}/{n}", run.module.name, PARAM_NAMES[i]);
        }
        assert!((run.mean_chi2_per_dof() - 1.0).abs() < 0.25);
    }
}

#[test]
fn compensator_counts_equal_those_of_the_csv() {
    let (s, files) = small();
    let csv = file(files, "compensators.csv");
    let readme = file(files, "README.md");
    let mut wins = std::collections::BTreeMap::<String, (usize, usize)>::new();
    for line in csv.lines().skip(1) {
        let c: Vec<&str> = line.split(',').collect();
        let v: Vec<f64> = c[2..6].iter().map(|x| x.parse().unwrap()).collect();
        let e = wins.entry(c[0].to_string()).or_default();
        e.0 += (v[2] < v[1]) as usize;
        e.1 += 1;
        // the fitted model predicts the unit's true worst closely (calibrated units)
        assert!((v[3] / v[2] - 1.0).abs() < 0.05, "{line}");
        // the loop alone is far worse than either compensator
        assert!(v[0] > 10.0 * v[1] && v[0] > 10.0 * v[2], "{line}");
    }
    let (n, r) = (&wins["mg4_comp"], &wins["mg4_robust"]);
    let want = format!(
        "Unit compensator below the design's, same loop: {} of {} units on `mg4_comp`, {} of {} on `mg4_robust`.",
        n.0, n.1, r.0, r.1
    );
    assert!(readme.contains(&want), "{want}");
    assert_eq!(n.1, s.config.comp_units);
}

#[test]
fn resolution_threshold_follows_the_closed_form() {
    let (s, _) = small();
    let r = &s.resolution;
    // the smallest cross voltage from the bench plan (RateSensor channels, eq. 4), an
    // independent path from the study's UnitLoop currents
    let d = design("mg4_comp");
    let plan = bench_plan(
        &RateSensor::new(d.gyro.clone(), d.controller.clone()),
        &[1.0, 2.0, 5.0, 10.0, 20.0],
        &BenchOptions {
            target_rate_dps: Some(10.0),
            ..BenchOptions::default()
        },
    );
    let u_min = plan
        .points
        .iter()
        .map(|p| p.cross_voltage_v)
        .fold(f64::INFINITY, f64::min);
    assert!((r.min_cross_voltage_v / u_min - 1.0).abs() < 1e-9);
    assert_eq!(r.min_cross_freq_hz, 1.0);
    let n_lsb: f64 = 0.5;
    for se in &r.series {
        let n = (se.periods as f64 * se.sample_rate_hz) as usize; // 1 Hz test
        assert_eq!(se.samples, n);
        // Δ·U/(1.96·sqrt(n² + 1/12)·sqrt(2/N)), Δ = 1 %
        let hand =
            0.01 * u_min / (1.96 * (n_lsb * n_lsb + 1.0 / 12.0).sqrt() * (2.0 / n as f64).sqrt());
        assert!((se.closed_form_mv / (hand * 1e3) - 1.0).abs() < 1e-4);
        // the simulated and calibrated units cross 1 % within 8 % of it (the units' own
        // cross voltages differ from the nominal one by a few percent)
        let got = se.threshold_mv.expect("threshold within the sweep");
        assert!(
            (got / se.closed_form_mv - 1.0).abs() < 0.08,
            "{got} vs {}",
            se.closed_form_mv
        );
    }
    // sqrt(N) scaling: 8000 against 2000 samples, a factor 2
    let ratio = r.series[0].threshold_mv.unwrap() / r.series[1].threshold_mv.unwrap();
    assert!((ratio - 2.0).abs() < 0.15, "{ratio}");
    // the paper's 0.3 mV corresponds to the 30 mV cross voltage at about 7 Hz
    let f30 = r.freq_of_30_mv_hz.unwrap();
    let at = bench_plan(
        &RateSensor::new(d.gyro.clone(), d.controller.clone()),
        &[f30],
        &BenchOptions {
            target_rate_dps: Some(10.0),
            ..BenchOptions::default()
        },
    );
    assert!((at.points[0].cross_voltage_v / 30e-3 - 1.0).abs() < 1e-6);
}

#[test]
fn files_are_deterministic_and_the_readme_names_every_one() {
    let (s, files) = small();
    let again = calibration::files(s, "dtg-synth calibration-study").unwrap();
    assert_eq!(files, &again);
    let rerun = run_study(
        &design("mg4_comp"),
        &design("mg4_robust"),
        &points(),
        &small_config(),
    );
    assert!(rerun == *s, "a second run of the study differs");
    let names: Vec<&str> = files.iter().map(|f| f.0.as_str()).collect();
    assert_eq!(names, calibration::FILES);
    let readme = file(files, "README.md");
    for n in &names {
        assert!(
            readme.contains(&format!("]({n})")),
            "{n} not linked in README.md"
        );
    }
    for (n, t) in files {
        if n.ends_with(".svg") {
            roxmltree::Document::parse(t).unwrap_or_else(|e| panic!("{n}: {e}"));
            // shown as an image, not only listed
            assert!(
                readme
                    .lines()
                    .any(|l| l.starts_with("![") && l.contains(&format!("({n})"))),
                "{n} not shown in README.md"
            );
        }
    }
    let dir = tempfile::tempdir().unwrap();
    let written = calibration::write(s, dir.path(), "dtg-synth calibration-study").unwrap();
    assert_eq!(written.len(), files.len());
    for (n, t) in files {
        assert_eq!(&std::fs::read_to_string(dir.path().join(n)).unwrap(), t);
    }
}

/// The committed results/calibration/ is what `dtg-synth calibration-study` writes now
/// (about 30-50 s in release on a loaded 2-core machine).
#[test]
fn committed_results_equal_the_commands_output() {
    let dir = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_dtg-synth"))
        .args(["calibration-study", "--out"])
        .arg(dir.path())
        .current_dir(ROOT)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for name in calibration::FILES {
        let got = std::fs::read(dir.path().join(name)).unwrap();
        let committed = std::fs::read(Path::new(ROOT).join("results/calibration").join(name))
            .unwrap_or_else(|e| panic!("results/calibration/{name}: {e} (regenerate)"));
        assert!(
            got == committed,
            "results/calibration/{name} differs from what `dtg-synth calibration-study` \
             writes now: regenerate it"
        );
    }
}
