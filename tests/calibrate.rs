//! Per-unit calibration: the fit recovers a noise-free unit exactly, its 95 %
//! intervals cover the true parameters at about the stated rate over many noisy simulated
//! units, and `dtg-synth calibrate` end to end on a bench-sim record.

use dtg_synth::calibrate::{
    demodulate, fit, pool_sigma, Demodulated, Identifiable, Observation, PARAM_NAMES,
};
use dtg_synth::model::adc::{table2, AdcModule};
use dtg_synth::model::bench_sim::{simulate_bench, tests_of_plan, AdcModel, BenchSimOptions};
use dtg_synth::model::catalog;
use dtg_synth::model::unit::{Unit, UnitLoop};
use dtg_synth::util::rng::SplitMix64;
use std::time::Instant;

const RESISTOR_OHM: f64 = 100.0;

/// The README's bench plan at 10 °/s: 1, 2, 5, 10, 20 Hz, γ = w0/ω.
fn plan() -> Vec<(f64, f64)> {
    [1.0, 2.0, 5.0, 10.0, 20.0]
        .iter()
        .map(|&f: &f64| (f, 10.0 / (std::f64::consts::TAU * f)))
        .collect()
}

/// Simulate the bench and demodulate every test into an observation (as the binary does).
fn observations(
    ul: &UnitLoop,
    adc: &AdcModel,
    periods: u32,
    seed: u64,
    pool: bool,
) -> Vec<Observation> {
    let opts = BenchSimOptions {
        resistor_ohm: RESISTOR_OHM,
        record_periods: periods,
        seed,
        ..BenchSimOptions::default()
    };
    let recs = simulate_bench(ul, &tests_of_plan(&plan()), adc, &opts).unwrap();
    let mut d: Vec<Demodulated> = recs
        .iter()
        .flat_map(|r| [&r.u_x_v, &r.u_y_v].map(|u| demodulate(&r.t_s, u, r.test.omega_rad_s())))
        .map(Option::unwrap)
        .collect();
    // pooled over the record in LSB (as the binary does for a quantised record)
    let lsb: Vec<f64> = recs
        .iter()
        .flat_map(|r| [r.range.map_or(1.0, |g| g.lsb_v); 2])
        .collect();
    if pool {
        pool_sigma(&mut d, &lsb);
    }
    recs.iter()
        .enumerate()
        .map(|(k, r)| {
            let scale = RESISTOR_OHM * r.test.rate_amplitude_dps().to_radians();
            let d = [d[2 * k], d[2 * k + 1]];
            Observation {
                axis: r.test.axis,
                freq_hz: r.test.freq_hz,
                response: d.map(|x| x.amplitude / scale),
                sigma: d.map(|x| x.sigma.max(1e-300) / scale),
            }
        })
        .collect()
}

fn module(name: &str) -> AdcModule {
    table2().into_iter().find(|m| m.name == name).unwrap()
}

fn nominal() -> (Unit, catalog::CatalogEntry) {
    let e = catalog::find("MG-4").unwrap();
    (Unit::nominal(&e.gyro, e.gyro.amplifier_gain), e)
}

#[test]
fn noise_free_record_returns_the_units_parameters() {
    let (nom, e) = nominal();
    let mut u = nom.clone();
    u.a *= 1.04;
    u.h *= 0.985;
    u.angle_sensor_gain = [u.angle_sensor_gain[0] * 1.02, u.angle_sensor_gain[1] * 0.99];
    u.amplifier_gain[1] *= 1.025;
    u.torquer_gain = [u.torquer_gain[0] * 0.975, u.torquer_gain[1] * 1.03];
    let ul = UnitLoop::new(u.clone(), &e.lp.into(), None);
    let adc = AdcModel {
        module: module("L-Card E14-440"),
        sample_rate_hz: 2000.0,
        quantise: false,
        noise_rms_lsb: 0.0,
    };
    let obs = observations(&ul, &adc, 1, 1, false);
    let f = fit(&obs, &Identifiable::of_unit(&nom), &e.lp.into()).unwrap();
    let want = Identifiable::of_unit(&u).values();
    let got = f.params.values();
    let start = Identifiable::of_unit(&nom).values();
    for i in 0..5 {
        let rel = (got[i] / want[i] - 1.0).abs();
        eprintln!(
            "{}: fitted {:e}, true {:e}, rel {rel:e}",
            PARAM_NAMES[i], got[i], want[i]
        );
        assert!(rel < 1e-6, "{}: {rel:e}", PARAM_NAMES[i]);
        // the start was off by percents: the fit moved
        assert!(
            (start[i] / want[i] - 1.0).abs() > 5e-3,
            "{}",
            PARAM_NAMES[i]
        );
    }
}

/// A unit drawn uniformly in the tolerance box: A ±5 %, H ±2 %, every gain ±3 % per channel.
fn unit_in_box(nom: &Unit, rng: &mut SplitMix64) -> Unit {
    let mut d = |tol: f64| 1.0 + tol * (2.0 * rng.uniform_open0() - 1.0);
    let mut u = nom.clone();
    u.a *= d(0.05);
    u.h *= d(0.02);
    for i in 0..2 {
        u.angle_sensor_gain[i] *= d(0.03);
        u.amplifier_gain[i] *= d(0.03);
        u.torquer_gain[i] *= d(0.03);
    }
    u
}

#[test]
fn intervals_cover_the_true_parameters() {
    // 400 units (each its own parameters in the box and its own noise seed), 500 Hz, one
    // period per test (0.3 s in all). The count of 95 % intervals covering is
    // Binomial(400, 0.95): mean 380, sd 4.36; 366..=392 (0.915 to 0.98) holds with
    // probability 0.996 per parameter when the intervals are right (normal approximation,
    // P(< 366) = 7e-4, P(> 392) = 3e-3), and fails for a true coverage of 0.90 or 0.99.
    let t0 = Instant::now();
    let (nom, e) = nominal();
    let adc = AdcModel {
        module: module("L-Card E14-440"),
        sample_rate_hz: 500.0,
        quantise: true,
        noise_rms_lsb: 0.5,
    };
    let n = 400;
    let mut covered = [0usize; 5];
    let mut rel_err_max = [0f64; 5];
    let mut chi2_sum = 0.0;
    let mut box_rng = SplitMix64::new(2026);
    for seed in 1..=n {
        let u = unit_in_box(&nom, &mut box_rng);
        let ul = UnitLoop::new(u.clone(), &e.lp.into(), None);
        let obs = observations(&ul, &adc, 1, seed, true);
        let f = fit(&obs, &Identifiable::of_unit(&nom), &e.lp.into()).unwrap();
        chi2_sum += f.chi2_per_dof();
        let want = Identifiable::of_unit(&u).values();
        for i in 0..5 {
            let ci = f.ci95(i);
            covered[i] += (ci[0] <= want[i] && want[i] <= ci[1]) as usize;
            rel_err_max[i] = rel_err_max[i].max((f.params.values()[i] / want[i] - 1.0).abs());
        }
    }
    let secs = t0.elapsed().as_secs_f64();
    eprintln!(
        "{n} units, {secs:.2} s; mean chi2/dof {:.3}",
        chi2_sum / n as f64
    );
    for i in 0..5 {
        eprintln!(
            "{}: covered {}/{n}, max relative error {:.2e}",
            PARAM_NAMES[i], covered[i], rel_err_max[i]
        );
    }
    for i in 0..5 {
        assert!(
            (366..=392).contains(&covered[i]),
            "{}: {}/{n}",
            PARAM_NAMES[i],
            covered[i]
        );
    }
}

fn bin() -> std::process::Command {
    std::process::Command::new(env!("CARGO_BIN_EXE_dtg-synth"))
}

#[test]
fn binary_end_to_end_on_a_bench_sim_record() {
    let dir = tempfile::tempdir().unwrap();
    let rec = sim_record(dir.path(), "time-series", 3);
    let design = DESIGN;
    let cal = dir.path().join("cal");
    let out = bin()
        .arg("calibrate")
        .arg(&rec)
        .args(["--design", design, "--out"])
        .arg(&cal)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert!(
        stdout.contains("main error") && stdout.contains("A_over_H"),
        "{stdout}"
    );
    let text = std::fs::read_to_string(cal.join("unit.yaml")).unwrap();
    let y: serde_yaml::Value = serde_yaml::from_str(&text).unwrap();
    check_fit_report(&cal);
    // the true unit: examples/unit_mg4.yaml with the amplifier built for the design's K
    let d = dtg_synth::format::yaml::read_design(std::path::Path::new(design)).unwrap();
    let u = dtg_synth::format::yaml::read_unit(std::path::Path::new("examples/unit_mg4.yaml"))
        .unwrap()
        .into_unit(d.gyro.implied_amplifier_gain(d.controller.gain()));
    let id = Identifiable::of_unit(&u).values();
    let k_amp = [0, 1].map(|i| u.angle_sensor_gain[i] * u.amplifier_gain[i]);
    // what K_tq,x = the design's makes of A: the true A times K_tq,x(design)/K_tq,x(true)
    let a_scaled = u.a * d.gyro.torquer_gain / u.torquer_gain[0];
    let truth = [
        (PARAM_NAMES[0], id[0]),
        (PARAM_NAMES[1], id[1]),
        (PARAM_NAMES[2], id[2]),
        (PARAM_NAMES[3], id[3]),
        (PARAM_NAMES[4], id[4]),
        ("K_as_K_amp_x", k_amp[0]),
        ("K_as_K_amp_y", k_amp[1]),
        ("A", a_scaled),
    ];
    let ci = |name: &str| -> [f64; 2] {
        let c = &y["fitted"][name]["ci95"];
        [c[0].as_f64().unwrap(), c[1].as_f64().unwrap()]
    };
    for (name, want) in truth {
        let [lo, hi] = ci(name);
        assert!(
            lo <= want && want <= hi,
            "{name}: {want:e} not in [{lo:e}, {hi:e}]"
        );
        let v = y["fitted"][name]["value"].as_f64().unwrap();
        assert!((v / want - 1.0).abs() < 1e-3, "{name}: {v:e} vs {want:e}");
    }
    // the unit's own A is 2 % off K_tq,x: not identifiable, and the interval says so
    let [lo, hi] = ci("A");
    assert!(!(lo <= u.a && u.a <= hi));
    let chi2 = y["chi2_per_dof"].as_f64().unwrap();
    assert!(chi2 > 0.3 && chi2 < 3.0, "{chi2}");
    assert_eq!(y["dof"].as_u64(), Some(35));
    // the unit compensator: order 2 in the design-file convention, and its predicted worst
    // cross error recomputed here from the written coefficients and fitted ratios
    let list = |k: &str| -> Vec<f64> {
        y["compensator"][k]
            .as_sequence()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let c = dtg_synth::model::Compensator {
        num: list("num"),
        den: list("den"),
    };
    assert_eq!((c.num.len(), c.den.len(), c.den[2]), (3, 3, 1.0));
    let v = |n: &str| y["fitted"][n]["value"].as_f64().unwrap();
    let logp = PARAM_NAMES.map(|n| v(n).ln());
    let fitted = Identifiable::from_log(&logp).representative(&d.controller);
    let want = dtg_synth::calibrate::worst_cross_error_pct(&fitted, Some(&c), [0.1, 20.0], 400);
    let got = y["predicted_worst_cross_error_pct"].as_f64().unwrap();
    assert!((got / want - 1.0).abs() < 1e-6, "{got} vs {want}");
    let none = dtg_synth::calibrate::worst_cross_error_pct(&fitted, None, [0.1, 20.0], 400);
    assert!(got < 0.1 * none, "{got} vs uncompensated {none}");
    assert!(stdout.contains("predicted worst cross"), "{stdout}");
}

#[test]
fn binary_bad_input_exits_1_naming_the_file() {
    let out = bin()
        .args([
            "calibrate",
            "/nonexistent/rec.csv",
            "--design",
            "results/mg4/design.yaml",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("/nonexistent/rec.csv"));
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("bad.csv");
    std::fs::write(&rec, "# {\"format\": 1}\n").unwrap();
    let out = bin()
        .arg("calibrate")
        .arg(&rec)
        .args(["--design", "results/mg4/design.yaml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("bad.csv:1"));
}

#[test]
fn frequency_response_record_calibrates_with_its_stated_sigma() {
    // bench-sim's form (b) states the standard errors of form (a)'s demodulation: the fit
    // is judged against them (χ²/dof is form (a)'s, not 1 by construction)
    let dir = tempfile::tempdir().unwrap();
    let rec = sim_record(dir.path(), "frequency-response", 1);
    let design = DESIGN;
    let cal = dir.path().join("cal");
    let out = bin()
        .arg("calibrate")
        .arg(&rec)
        .args(["--design", design, "--out"])
        .arg(&cal)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let y: serde_yaml::Value =
        serde_yaml::from_str(&std::fs::read_to_string(cal.join("unit.yaml")).unwrap()).unwrap();
    let d = dtg_synth::format::yaml::read_design(std::path::Path::new(design)).unwrap();
    let u = dtg_synth::format::yaml::read_unit(std::path::Path::new("examples/unit_mg4.yaml"))
        .unwrap()
        .into_unit(d.gyro.implied_amplifier_gain(d.controller.gain()));
    let want = Identifiable::of_unit(&u).values();
    for (i, name) in PARAM_NAMES.iter().enumerate() {
        let c = &y["fitted"][*name]["ci95"];
        let (lo, hi) = (c[0].as_f64().unwrap(), c[1].as_f64().unwrap());
        assert!(
            lo <= want[i] && want[i] <= hi,
            "{name}: {:e} not in [{lo:e}, {hi:e}]",
            want[i]
        );
    }
    // the same record in form (a) (same seed) gives the same χ²/dof
    let rec_a = sim_record(dir.path(), "time-series", 1);
    let cal_a = dir.path().join("cal_a");
    let out = bin()
        .arg("calibrate")
        .arg(&rec_a)
        .args(["--design", design, "--out"])
        .arg(&cal_a)
        .output()
        .unwrap();
    assert!(out.status.success());
    let ya: serde_yaml::Value =
        serde_yaml::from_str(&std::fs::read_to_string(cal_a.join("unit.yaml")).unwrap()).unwrap();
    let (cb, ca) = (
        y["chi2_per_dof"].as_f64().unwrap(),
        ya["chi2_per_dof"].as_f64().unwrap(),
    );
    assert!((cb / ca - 1.0).abs() < 1e-6, "{cb} vs {ca}");
    assert!((cb - 1.0).abs() > 1e-3, "{cb}");
}

/// calibration.md: a row per test whose fitted main and cross errors lie within 5 standard
/// errors of the measured ones (χ²/dof ≈ 1), and the two figures well-formed SVG.
fn check_fit_report(cal: &std::path::Path) {
    let md = std::fs::read_to_string(cal.join("calibration.md")).unwrap();
    let rows: Vec<Vec<&str>> = md
        .lines()
        .filter(|l| l.starts_with("| x |") || l.starts_with("| y |"))
        .map(|l| l.split('|').map(str::trim).collect())
        .collect();
    assert_eq!(rows.len(), 10, "{md}");
    for r in &rows {
        // cells: "", axis, f, main ± σ, fitted, nominal, cross ± σ, fitted, nominal, residuals
        for (measured, fitted) in [(r[3], r[4]), (r[6], r[7])] {
            let (v, s) = measured.split_once(" ± ").unwrap();
            let (v, s, f): (f64, f64, f64) = (
                v.parse().unwrap(),
                s.parse().unwrap(),
                fitted.parse().unwrap(),
            );
            assert!((f - v).abs() <= 5.0 * s, "{r:?}");
        }
    }
    for name in ["calibration_cross.svg", "calibration_main.svg"] {
        let svg = std::fs::read_to_string(cal.join(name)).unwrap();
        roxmltree::Document::parse(&svg).unwrap();
        assert!(md.contains(name));
    }
}

// ---------------------------------------------------------------------------------------
// Hostile records: calibrate refuses (exit 1), says which test or parameter and why, and
// writes nothing.
// ---------------------------------------------------------------------------------------

const DESIGN: &str = "results/mg4/design.yaml";

/// A bench-sim record of examples/unit_mg4.yaml (2000 Hz, ADC noise seed `seed`) in
/// `dir`, in `form`; its path.
fn sim_record(dir: &std::path::Path, form: &str, seed: u64) -> std::path::PathBuf {
    let p = dir.join(format!("sim-{form}-{seed}.csv"));
    let seed = seed.to_string();
    let out = bin()
        .args([
            "bench-sim",
            "--design",
            DESIGN,
            "--unit",
            "examples/unit_mg4.yaml",
        ])
        .args([
            "--sample-rate-hz",
            "2000",
            "--seed",
            &seed,
            "--form",
            form,
            "--out",
        ])
        .arg(&p)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    p
}

/// [`sim_record`] with seed 3, as text.
fn sim_text(dir: &std::path::Path, form: &str) -> String {
    std::fs::read_to_string(sim_record(dir, form, 3)).unwrap()
}

/// The text with every data row (after the column line) passed through `row`.
fn map_rows(text: &str, row: impl Fn(&str) -> String) -> String {
    let mut out = String::new();
    let mut body = false;
    for l in text.lines() {
        if body && !l.is_empty() {
            out += &row(l);
        } else {
            out += l;
        }
        out.push('\n');
        if !l.starts_with('#') {
            body = true;
        }
    }
    out
}

/// calibrate on `text`: exit code and stderr; asserts that nothing was written.
fn refused(dir: &std::path::Path, name: &str, text: &str) -> String {
    let rec = dir.join(name);
    std::fs::write(&rec, text).unwrap();
    let cal = dir.join(format!("cal-{name}"));
    let out = bin()
        .arg("calibrate")
        .arg(&rec)
        .args(["--design", DESIGN, "--out"])
        .arg(&cal)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(1), "{name}: {err}");
    assert!(!cal.exists(), "{name}: wrote {}", cal.display());
    assert!(
        err.contains(&format!("error: {}: ", rec.display())),
        "{err}"
    );
    eprintln!("{name}: {err}");
    err
}

fn scale_voltages(row: &str, k: f64) -> String {
    let f: Vec<&str> = row.split(',').collect();
    let v = |s: &str| (s.parse::<f64>().unwrap() * k).to_string();
    format!("{},{},{},{},{}", f[0], f[1], f[2], v(f[3]), v(f[4]))
}

#[test]
fn hostile_time_series_records_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let good = sim_text(dir.path(), "time-series");
    // all-zero voltages
    let err = refused(
        dir.path(),
        "zero.csv",
        &map_rows(&good, |r| scale_voltages(r, 0.0)),
    );
    assert!(
        err.contains(
            "test 1 (about x, 1 Hz): no signal: the main voltage U_y at the test frequency is \
             exactly 0 V (a record of all-zero voltages?)"
        ),
        "{err}"
    );
    // voltages in mV
    let err = refused(
        dir.path(),
        "mv.csv",
        &map_rows(&good, |r| scale_voltages(r, 1e3)),
    );
    assert!(
        err.contains("is not a sine") && err.contains("mV?"),
        "{err}"
    );
    // the record's test frequencies are not the bench's: every freq_hz × 1.5
    let wrong = good
        .lines()
        .map(|l| match l.split_once("\"freq_hz\": ") {
            Some((a, b)) => {
                let f: f64 = b.trim_end_matches(',').parse().unwrap();
                format!("{a}\"freq_hz\": {},\n", f * 1.5)
            }
            None => format!("{l}\n"),
        })
        .collect::<String>();
    let err = refused(dir.path(), "wrongf.csv", &wrong);
    assert!(
        err.contains("test 1 (about x, 1.5 Hz): U_x is not a sine at the test frequency"),
        "{err}"
    );
    // the resistor stated 10 Ω, the voltages of 100 Ω
    let r10 = good.replace("\"resistor_ohm\": 100.0", "\"resistor_ohm\": 10.0");
    assert_ne!(r10, good);
    let err = refused(dir.path(), "r10.csv", &r10);
    assert!(
        err.contains("warning: ") && err.contains("`resistor_ohm`: 10 Ω"),
        "{err}"
    );
    assert!(
        err.contains("times the") && err.contains("resistor_ohm"),
        "{err}"
    );
    // another gyro's record
    let h = good.replacen("\"H\": 0.0015", "\"H\": 0.0016", 1);
    assert_ne!(h, good);
    let err = refused(dir.path(), "gyro.csv", &h);
    assert!(err.contains("field `gyro.H`"), "{err}");
}

/// A form (b) record of the design's nominal unit at `freqs_hz` about both axes (10 °/s, R = 100 Ω) straight
/// from the model, with standard error `sigma_v` on every amplitude and Gaussian noise of
/// that σ added to the real and imaginary parts (seeded).
fn model_record(freqs_hz: &[f64], sigma_v: f64) -> String {
    let mut rng = SplitMix64::new(11);
    use dtg_synth::format::record::{self, HeaderAdc, Record, ResponseRow, Setup};
    use dtg_synth::model::unit::Axis;
    let d = dtg_synth::format::yaml::read_design(std::path::Path::new(DESIGN)).unwrap();
    let unit = Unit::nominal(&d.gyro, d.gyro.implied_amplifier_gain(d.controller.gain()));
    let ul = UnitLoop::new(unit, &d.controller, None);
    let setup = Setup {
        gyro: &d.gyro,
        design_name: &d.name,
        lp: &d.paper_loop().unwrap(),
        compensator: None,
        resistor_ohm: RESISTOR_OHM,
        adc: HeaderAdc {
            name: "ideal".into(),
            bits: 24,
            sample_rate_hz: 1e4,
            quantised: false,
            noise_rms_lsb: 0.0,
        },
        seed: None,
        unit: None,
    };
    let mut rows = Vec::new();
    for axis in [Axis::X, Axis::Y] {
        for &f in freqs_hz {
            let j =
                ul.current_response(num_complex::Complex64::new(0.0, std::f64::consts::TAU * f));
            let i = axis.index();
            let scale = RESISTOR_OHM * 10f64.to_radians();
            let mut noise = || num_complex::Complex64::new(rng.normal(), rng.normal()) * sigma_v;
            let (main, cross) = (j[1 - i][i] * scale + noise(), j[i][i] * scale + noise());
            rows.push(ResponseRow {
                axis,
                freq_hz: f,
                rate_amplitude_dps: 10.0,
                main_amplitude_v: main.norm(),
                main_phase_deg: main.arg().to_degrees(),
                cross_amplitude_v: cross.norm(),
                cross_phase_deg: cross.arg().to_degrees(),
                sigma_v: Some([sigma_v; 2]),
            });
        }
    }
    let header = record::header(&setup, record::Form::FrequencyResponse);
    record::write_record(&Record::FrequencyResponse { header, rows })
}

#[test]
fn hostile_frequency_response_records_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let good = sim_text(dir.path(), "frequency-response");
    // no stated uncertainty
    let nosig = map_rows(&good, |r| {
        r.split(',').take(7).collect::<Vec<_>>().join(",")
    });
    let nosig = nosig.replace(",main_sigma_v,cross_sigma_v", "");
    let err = refused(dir.path(), "nosig.csv", &nosig);
    assert!(err.contains("states no uncertainty"), "{err}");
    // frequencies 30 % off: the model does not fit within the stated noise
    let wrong = map_rows(&good, |r| {
        let mut f: Vec<String> = r.split(',').map(String::from).collect();
        f[1] = (f[1].parse::<f64>().unwrap() * 1.3).to_string();
        f.join(",")
    });
    let err = refused(dir.path(), "wrongf.csv", &wrong);
    assert!(
        err.contains("the model does not fit the record within the noise it states"),
        "{err}"
    );
    // one test twice: rank deficient
    let mut lines: Vec<&str> = good.lines().collect();
    let first = lines.iter().position(|l| l.starts_with("x,")).unwrap();
    lines.truncate(first + 1);
    lines.push(lines[first]);
    let err = refused(dir.path(), "dup.csv", &(lines.join("\n") + "\n"));
    assert!(err.contains("cannot be identified"), "{err}");
    // the model's own response at frequencies far below the loop's dynamics
    let low = model_record(&[1e-4, 2e-4, 5e-4], 1e-3);
    let err = refused(dir.path(), "low.csv", &low);
    assert!(
        err.contains("cannot be identified") || err.contains("is not determined well enough"),
        "{err}"
    );
    // the plan's frequencies, but noise of 0.05 V on 2 V: intervals too wide to use
    let noisy = model_record(&[1.0, 2.0, 5.0, 10.0, 20.0], 0.05);
    let err = refused(dir.path(), "noisy.csv", &noisy);
    assert!(err.contains("is not determined well enough"), "{err}");
    // and with 1e-5 V the same model record calibrates
    let ok = model_record(&[1.0, 2.0, 5.0, 10.0, 20.0], 1e-5);
    let p = dir.path().join("ok.csv");
    std::fs::write(&p, ok).unwrap();
    let out = bin()
        .arg("calibrate")
        .arg(&p)
        .args(["--design", DESIGN])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
