//! The electronics figures (`verify::electronics`) against independent references:
//! python-control (tests/python/electronics_ref.py builds the plant, the sampled plant
//! and the 2×2 feedback itself and integrates the PSD with scipy's `quad`) for the noise
//! transfer at several frequencies and the rms rate noise, on the five catalog loops
//! analog and on three sampled; closed forms for the ADC density, the ARW equivalent,
//! the DAC's rate resolution and the largest measurable rate; and `verify --json` of
//! examples/mg4_electronics.yaml through the binary. Python-control missing: the test
//! FAILS and says to run `.ci/run`.

mod common;
use dtg_synth::format::yaml;
use dtg_synth::model::{catalog, RateSensor};
use dtg_synth::spec::electronics::{Adc, AdcRange, Electronics, TorqueLimit};
use dtg_synth::spec::sampling::{Discretization, Sampling};
use dtg_synth::verify::electronics::{electronics_figures, transfer};
use dtg_synth::verify::{self, sampled, Metrics};
use serde_json::{json, Value};
use std::f64::consts::TAU;

/// Relative tolerance of the noise power gain against python-control's (its closed loop
/// in state space agrees with itself between the channels to about 1e-9).
const GAIN_TOL: f64 = 1e-6;
/// Relative tolerance of the rms (adaptive Simpson to 1e-8 against `quad` to 1e-11).
const RMS_TOL: f64 = 1e-6;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

struct Case {
    id: String,
    rs: RateSensor,
    sampling: Option<Sampling>,
    e: Electronics,
    f_hz: Vec<f64>,
}

fn electronics(band: [f64; 2]) -> Electronics {
    Electronics {
        pickoff_noise_rad_per_rthz: Some(5e-8),
        adc: Some(Adc {
            bits: 12,
            range: AdcRange::Rad(2e-3),
        }),
        dac_bits: Some(16),
        torque_limit: Some(TorqueLimit::CurrentA(0.2)),
        noise_band_hz: Some(band),
    }
}

fn cases() -> Vec<Case> {
    let mut v = Vec::new();
    for e in catalog::all() {
        let rs = RateSensor::new(e.gyro.clone(), e.lp);
        let nut = e.gyro.nutation_rad_s() / TAU;
        v.push(Case {
            id: format!("{} analog", e.gyro.name),
            rs,
            sampling: None,
            e: electronics([0.05, 2000.0]),
            f_hz: vec![0.05, 1.0, 10.0, 60.0, 200.0, nut, 2000.0, 2e4],
        });
    }
    let sampled = [
        ("MG-4", 4000.0, 1, Discretization::Tustin),
        ("GVK-16", 2000.0, 1, Discretization::Zoh),
        ("KIND 05-91", 4000.0, 1, Discretization::Tustin),
    ];
    for (name, rate_hz, delay_samples, discretization) in sampled {
        let e = catalog::find(name).unwrap();
        let rs = RateSensor::new(e.gyro.clone(), e.lp);
        let s = Sampling {
            rate_hz,
            delay_samples,
            discretization,
        };
        v.push(Case {
            id: format!("{name} at {rate_hz} Hz"),
            rs,
            sampling: Some(s),
            e: electronics([0.05, s.nyquist_hz()]),
            f_hz: vec![
                0.05,
                1.0,
                10.0,
                60.0,
                200.0,
                0.9 * s.nyquist_hz(),
                s.nyquist_hz(),
            ],
        });
    }
    v
}

fn metrics(c: &Case) -> Metrics {
    match c.sampling {
        None => verify::verify(&c.rs, None, &[20.0]),
        Some(s) => sampled::verify_sampled(&c.rs, s, &[20.0]).unwrap().metrics,
    }
}

fn python_input(c: &Case) -> Value {
    let (n, d) = c.rs.controller.num_den();
    let Some(Adc {
        bits,
        range: AdcRange::Rad(range),
    }) = c.e.adc
    else {
        unreachable!()
    };
    json!({
        "id": c.id,
        "A": c.rs.gyro.a,
        "H": c.rs.gyro.h,
        "num": n.descending(),
        "den": d.descending(),
        "rate_hz": c.sampling.map(|s| s.rate_hz),
        "delay": c.sampling.map_or(0, |s| s.delay_samples),
        "method": match c.sampling.map(|s| s.discretization) {
            Some(Discretization::Zoh) => "zoh",
            _ => "tustin",
        },
        "pickoff_rad_per_rthz": c.e.pickoff_noise_rad_per_rthz,
        "adc_bits": bits,
        "adc_range_rad": range,
        "f_hz": c.f_hz,
        "band_hz": c.e.noise_band_hz,
    })
}

/// Noise power gain at every frequency (both channels) and the rms over the band, within
/// [`GAIN_TOL`] and [`RMS_TOL`] of python-control's (the gain plus 1e-12 of the case's
/// largest: at Nyquist the Tustin map's zeros at z = −1 make it 0, python-control's
/// rounding 1e-25); the angle density (the ADC's on a sampled loop) to 1e-12.
#[test]
fn rate_noise_against_python_control() {
    let cs = cases();
    let input = Value::Array(cs.iter().map(python_input).collect());
    let out = common::run_python_json("electronics_ref.py", &[], &input);
    let mut worst = [0.0f64; 2];
    for (c, p) in cs.iter().zip(out.as_array().unwrap()) {
        assert_eq!(p["id"], c.id.as_str());
        let sl = c
            .sampling
            .map(|s| sampled::SampledLoop::new(&c.rs, s).unwrap());
        let largest = ["gain_x", "gain_y"]
            .iter()
            .flat_map(|k| {
                p[*k]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_f64().unwrap())
            })
            .fold(0.0, f64::max);
        for (i, &f) in c.f_hz.iter().enumerate() {
            let g = match &sl {
                Some(l) => transfer::sampled(l, TAU * f),
                None => transfer::analog(&c.rs, TAU * f),
            };
            for (ch, key) in [(0, "gain_x"), (1, "gain_y")] {
                let want = p[key][i].as_f64().unwrap();
                let r = (g[ch] - want).abs() / (want.abs() + 1e-12 * largest / GAIN_TOL);
                worst[0] = worst[0].max(r);
                assert!(
                    r < GAIN_TOL,
                    "{} {key} at {f} Hz: {} vs {want} ({r:e})",
                    c.id,
                    g[ch]
                );
            }
        }
        let m = metrics(c);
        let n = electronics_figures(&c.e, &c.rs, &m).unwrap().noise.unwrap();
        let want = p["angle_rad_per_rthz"].as_f64().unwrap();
        assert!(rel(n.angle_rad_per_rthz, want) < 1e-12, "{}", c.id);
        let want = p["rms_dps"].as_f64().unwrap();
        let r = rel(n.rms_dps, want);
        worst[1] = worst[1].max(r);
        assert!(r < RMS_TOL, "{} rms: {} vs {want} ({r:e})", c.id, n.rms_dps);
        eprintln!("{}: rms {} °/s (python {want}), rel {r:e}", c.id, n.rms_dps);
    }
    eprintln!("worst: gain {:e}, rms {:e}", worst[0], worst[1]);
}

/// The closed forms: q = 2 range/2^bits and its density q/√(6 fs); the ARW equivalent
/// 60 × the rate density at the lower edge, which tends to 2π f·n (in °/s/√Hz) at low
/// frequency; the largest rate I·K_tq/H and the resolution 2 I K_tq/2^bits/H in °/s.
#[test]
fn closed_forms() {
    let e = catalog::find("MG-4").unwrap();
    let rs = RateSensor::new(e.gyro.clone(), e.lp);
    let s = Sampling {
        rate_hz: 4000.0,
        delay_samples: 1,
        discretization: Discretization::Tustin,
    };
    let el = electronics([0.01, 100.0]);
    let m = sampled::verify_sampled(&rs, s, &[20.0]).unwrap().metrics;
    let f = electronics_figures(&el, &rs, &m).unwrap();
    let n = f.noise.unwrap();
    let q = 2.0 * 2e-3 / 4096.0;
    assert!(rel(n.adc_lsb_rad.unwrap(), q) < 1e-15);
    assert!(rel(n.adc_rad_per_rthz.unwrap(), q / (6.0 * 4000.0f64).sqrt()) < 1e-14);
    assert!(rel(n.arw_deg_per_rt_h, 60.0 * n.density_lo_dps_per_rthz) < 1e-15);
    let low = (TAU * 0.01 * n.angle_rad_per_rthz).to_degrees();
    assert!(
        rel(n.density_lo_dps_per_rthz, low) < 1e-6,
        "{} {low}",
        n.density_lo_dps_per_rthz
    );
    // Analog: no ADC in the loop.
    let ma = verify::verify(&rs, None, &[20.0]);
    let na = electronics_figures(&el, &rs, &ma).unwrap().noise.unwrap();
    assert_eq!(na.adc_rad_per_rthz, None);
    assert_eq!(na.angle_rad_per_rthz, 5e-8);
    let t = f.torquer.unwrap();
    let (k_tq, h) = (e.gyro.torquer_gain, e.gyro.h);
    assert!(rel(t.torque_limit_nm, 0.2 * k_tq) < 1e-15);
    assert!(rel(t.max_rate_dps, (0.2 * k_tq / h).to_degrees()) < 1e-15);
    let res = (2.0 * 0.2 * k_tq / 65536.0 / h).to_degrees();
    assert!(rel(t.rate_resolution_dps.unwrap(), res) < 1e-15);
    assert_eq!(t.covers_gyro_range(), Some(false)); // 99.3 °/s < 150 °/s
}

/// `verify --json` of the example: the figures and the two requirement rows as the
/// library computes them, the rms against python-control; the exit code 0 (met).
#[test]
fn verify_json_of_the_example() {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/mg4_electronics.yaml");
    let o = common::cli::run(&["verify", file, "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", common::cli::stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let d = yaml::read_design(std::path::Path::new(file)).unwrap();
    let rs = RateSensor::new(d.gyro.clone(), d.controller.clone());
    let py = common::run_python_json(
        "electronics_ref.py",
        &[],
        &json!([{
            "id": "example",
            "A": rs.gyro.a, "H": rs.gyro.h,
            "num": rs.controller.num_den().0.descending(),
            "den": rs.controller.num_den().1.descending(),
            "rate_hz": null, "delay": 0, "method": "tustin",
            "pickoff_rad_per_rthz": 5e-8, "adc_bits": 16, "adc_range_rad": 2e-3,
            "f_hz": [1.0], "band_hz": [0.1, 100.0],
        }]),
    );
    let rms = v["electronics"]["rate_noise"]["rate_noise_dps_rms"]
        .as_f64()
        .unwrap();
    let want = py[0]["rms_dps"].as_f64().unwrap();
    assert!(rel(rms, want) < RMS_TOL, "{rms} {want}");
    let checks = v["checks"].as_array().unwrap();
    let row = |k: &str| {
        checks
            .iter()
            .find(|c| c["requirement"] == k)
            .unwrap()
            .clone()
    };
    assert_eq!(row("rate_noise_dps_rms")["value"].as_f64(), Some(rms));
    assert_eq!(row("rate_noise_dps_rms")["unit"], "°/s");
    let max = (0.35 * 1.3e-2 / 1.5e-3f64).to_degrees();
    assert!(rel(row("rate_range_dps")["value"].as_f64().unwrap(), max) < 1e-14);
    assert_eq!(v["electronics"]["torquer"]["covers_gyro_range"], true);
    // At 2 kHz the band [0.1, 100] Hz is still below Nyquist; the ADC enters.
    let o = common::cli::run(&[
        "verify",
        file,
        "--json",
        "--rate-hz",
        "2000",
        "--delay-samples",
        "1",
    ]);
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let n = &v["electronics"]["rate_noise"];
    assert_eq!(n["sampled_rate_hz"].as_f64(), Some(2000.0));
    let q = 2.0 * 2e-3 / 65536.0;
    assert!(
        rel(
            n["adc_quantization_rad_per_rthz"].as_f64().unwrap(),
            q / 12000f64.sqrt()
        ) < 1e-14
    );
}
