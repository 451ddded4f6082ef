//! Test bench and ADC plan (src/testbench.rs) against numbers worked out by hand
//! (arithmetic in the comments; the literals were derived with a pocket calculator /
//! python3 scratch computations from the paper's formulas, not from the Rust code).

use dtg_synth::model::catalog;
use dtg_synth::model::testbench::*;
use dtg_synth::model::RateSensor;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn close(a: f64, b: f64, tol: f64) {
    assert!(rel(a, b) < tol, "{a} vs {b} (rel {})", rel(a, b));
}

fn mg4() -> RateSensor {
    let e = catalog::find("MG-4").unwrap();
    RateSensor::new(e.gyro, e.lp)
}

#[test]
fn eq7_with_paper_inputs() {
    let p = paper_example();
    assert_eq!(p.strips, 4);
    assert_eq!(p.platform_inertia_kg_m2, None);
    let r = suspension(&p);
    // J_z = b h³/12: 0.153³ = 0.003581577 -> h³ = 3.581577e-12 m³;
    // × b = 0.015 -> 5.3723655e-14; / 12 -> 4.47697125e-15 m⁴.
    close(r.section_inertia_in_plane_m4, 4.47697125e-15, 1e-12);
    // h b³/12 = 0.153e-3 · 3.375e-6 / 12 = 4.303125e-11 m⁴.
    close(r.section_inertia_out_of_plane_m4, 4.303125e-11, 1e-12);
    // eq. 7: 3RL = 3·0.039·0.045 = 0.005265; 3R² = 3·0.001521 = 0.004563; L² = 0.002025;
    // sum = 0.011853. L³ = 9.1125e-5; ratio = 130.0740741.
    // 16·E·J_z = 16 · 2.1e11 · 4.47697125e-15 = 0.0150426234.
    // k = 0.0150426234 · 130.0740741 = 1.95665531 N·m/rad (paper states 2.9).
    close(r.angular_stiffness_n_m_per_rad, 1.9566553104, 1e-10);
    close(
        r.strip_angular_stiffness_n_m_per_rad,
        1.9566553104 / 4.0,
        1e-10,
    );
    assert!(
        (r.angular_stiffness_n_m_per_rad - paper_stated().angular_stiffness_n_m_per_rad).abs()
            > 0.9
    );
    // 6 strips would give 1.5 · 1.95665531 = 2.93498 (not the paper example; just the ratio).
    let mut six = p.clone();
    six.strips = 6;
    close(
        suspension(&six).angular_stiffness_n_m_per_rad,
        2.9349829656,
        1e-10,
    );
}

#[test]
fn linear_stiffness_and_frequencies() {
    let r = suspension(&paper_example());
    // axial E b h / L = 2.1e11 · 0.015 · 0.153e-3 / 0.045 = 2.1e11 · 2.295e-6 / 0.045 = 1.071e7 N/m.
    close(r.strip_axial_stiffness_n_per_m, 1.071e7, 1e-12);
    // thin bending 12 E J_z / L³ = 12 · 2.1e11 · 4.47697125e-15 / 9.1125e-5 = 123.8076 N/m;
    // radial = 4/2 · (1.071e7 + 123.8076) = 21 420 247.6152 N/m (paper: 2.1e7).
    close(r.radial_stiffness_n_per_m, 21_420_247.615_2, 1e-10);
    // vertical = 4 · 12 E (h b³/12)/L³ = 4 E h (b/L)³ = 4 · 2.1e11 · 0.153e-3 / 27 = 4.76e6 N/m
    // (paper: 4.2e6).
    close(r.vertical_stiffness_n_per_m, 4.76e6, 1e-12);
    // shear: phi = E b²/(κ G L²) = (1/9) · 2(1+0.3) / (5/6) = 0.346667; 4.76e6/1.346667 = 3 534 653.47.
    close(
        r.vertical_stiffness_shear_corrected_n_per_m,
        3_534_653.465_3,
        1e-9,
    );
    // f = sqrt(k/m)/2π with m = 0.5 kg:
    // radial sqrt(4.28404952e7) = 6545.27 -> 1041.711 Hz (paper: 1042);
    close(r.radial_natural_hz, 1041.7112945, 1e-9);
    // vertical sqrt(9.52e6) = 3085.45 -> 491.0646 Hz; shear 423.1638 Hz (paper: 466).
    close(r.vertical_natural_hz, 491.0645753, 1e-9);
    close(r.vertical_natural_shear_corrected_hz, 423.1638411, 1e-9);
    // The paper's stated stiffnesses with 0.5 kg: sqrt(4.2e7)/2π = 1031.44 Hz (not 1042),
    // sqrt(8.4e6)/2π = 461.27 Hz (not 466).
    let s = paper_stated();
    close(
        natural_frequency_hz(s.radial_stiffness_n_per_m, s.platform_mass_kg),
        1031.4419170,
        1e-9,
    );
    close(
        natural_frequency_hz(s.vertical_stiffness_n_per_m, s.platform_mass_kg),
        461.2748483,
        1e-9,
    );
    assert_eq!(
        (s.radial_natural_hz, s.vertical_natural_hz),
        (1042.0, 466.0)
    );
}

#[test]
fn angular_natural_frequency_for_chosen_inertia() {
    let mut p = paper_example();
    p.platform_inertia_kg_m2 = Some(1e-3);
    // f = sqrt(1.95665531 / 1e-3)/2π = sqrt(1956.65531)/6.2831853 = 44.23410/6.2831853
    //   = 7.040075 Hz; the paper's (1/π) sqrt(E b h³ (…)/(3 J_p L³)) gives the same.
    let f = suspension(&p).angular_natural_hz.unwrap();
    close(f, 7.0400751422, 1e-9);
}

#[test]
fn table2_as_printed() {
    let t = table2();
    let names: Vec<&str> = t.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(
        names,
        ["L-Card E14-440", "ZETLAB 210", "QMBox17-16", "USB-1402"]
    );
    assert_eq!(t[0].ranges_v, [10.0, 2.5, 0.625, 0.156]);
    assert_eq!(t[0].resolution_mv, [1.2, 0.31, 0.076, 0.019]);
    // 2·10/2^14 = 20/16384 V = 1.220703125 mV; 2·7/2^16 = 14/65536 V = 0.213623046875 mV;
    // 2·5/2^18 = 10/262144 V = 0.03814697265625 mV.
    close(t[0].computed_resolution_mv()[0], 1.220703125, 1e-12);
    close(t[1].computed_resolution_mv()[0], 0.213623046875, 1e-12);
    close(t[2].computed_resolution_mv()[1], 0.03814697265625, 1e-12);
    assert_eq!(t[3].max_sample_rate_hz, 50e6);
    assert!(t[3].printed_value_doubtful && t[3].note.is_some());
    // serde round trip
    let js = serde_json::to_string(&t).unwrap();
    let back: Vec<AdcModule> = serde_json::from_str(&js).unwrap();
    assert_eq!(back, t);
}

/// MG-4 (A = 5e-7, H = 1.5e-3, K_as = 6, K_amp = 4, K_tq = 0.013, K = 0.312,
/// T1 = 0.015, T2 = 0.001) at 20 Hz, w_x0 = 10 °/s, R = 100 Ω.
///
/// s = j·125.6637061 (ω = 2π·20).
/// T1 s + 1 = 1 + 1.8849556j; T2 s + 1 = 1 + 0.1256637j; (T2 s + 1)² = 0.9842086 + 0.2513274j;
/// T1 s (T2 s + 1)² = -0.4737410 + 1.8551896j;
/// W = (1 + 1.8849556j)/(-0.4737410 + 1.8551896j) = 0.8246257 - 0.7496048j;
/// K W = 0.312 W = 0.2572832 - 0.2338767j.
/// A² s⁴ = 2.5e-13 · 2.4936727e8 = 6.2341818e-5; H s = 0.1884956j;
/// H s + K W = 0.2572832 - 0.0453811j; squared = 0.0641352 - 0.0233516j;
/// Δ = 0.0641976 - 0.0233516j (|Δ| = 0.0683127).
/// cross = (KW)² A s / (H Δ) = 0.0669381 + 0.0318497j, |cross| = 0.07412902;
/// main = KW (A²s³ + H²s + H KW)/(H Δ) = 1.1235028 - 0.7118316j, |main| = 1.3300236.
/// γ = 10/125.6637061 = 0.07957747°.
/// cross rate = 0.07412902 · 10 = 0.7412902 °/s = 0.01293796 rad/s (7.41 %; the paper
/// reads 8.3 % off its Fig. 4).
/// J_cross = H · 0.01293796 / K_tq = 1.5e-3 · 0.01293796 / 0.013 = 1.4928410e-3 A;
/// U_cross = 100 · J = 0.1492841 V; U_min = U/100 = 1.492841 mV.
/// J_main = 1.5e-3 · 1.3300236 · 0.17453293 / 0.013 = 0.02678457 A; U_main = 2.678457 V.
/// Peak 2.678 V: ranges E14-440 ±10 V (1.2 mV ≤ 1.49 ✓), ZETLAB ±7 (0.21 ✓),
/// QMBox ±5 (0.04 ✓), USB-1402 ±10 (1.2 ✓); all sample ≥ 40 Hz; USB-1402 (50 kHz as
/// used) misses the paper's 200 kHz.
#[test]
fn mg4_at_20_hz_by_hand() {
    let rs = mg4();
    let opts = BenchOptions {
        target_rate_dps: Some(10.0),
        ..Default::default()
    };
    let plan = bench_plan(&rs, &[20.0], &opts);
    assert_eq!(plan.gyro, "MG-4");
    assert_eq!(plan.rate_range_dps, Some(150.0));
    let p = &plan.points[0];
    assert!(p.within_bench_range);
    assert_eq!(p.rate_limit, RateLimit::Target);
    assert_eq!(p.rate_amplitude_dps, 10.0);
    close(p.amplitude_deg, 0.0795774715, 1e-9);
    close(p.cross_gain, 0.0741290219, 1e-9);
    close(p.main_gain, 1.3300236363, 1e-9);
    close(p.cross_rate_dps, 0.741290219, 1e-9);
    close(p.cross_error_pct, 7.41290219, 1e-9);
    close(p.cross_current_a, 1.492840965e-3, 1e-9);
    close(p.cross_voltage_v, 0.1492840965, 1e-9);
    close(p.main_voltage_v, 2.678456721, 1e-9);
    close(p.peak_voltage_v, 2.678456721, 1e-9);
    close(p.required_resolution_mv, 1.492840965, 1e-9);
    assert_eq!(p.required_sample_rate_hz, 40.0);
    let ranges: Vec<(String, Option<f64>, bool)> = p
        .modules
        .iter()
        .map(|m| (m.name.clone(), m.range_v, m.qualifies))
        .collect();
    assert_eq!(
        ranges,
        [
            ("L-Card E14-440".to_string(), Some(10.0), true),
            ("ZETLAB 210".to_string(), Some(7.0), true),
            ("QMBox17-16".to_string(), Some(5.0), true),
            ("USB-1402".to_string(), Some(10.0), true),
        ]
    );
    let rec: Vec<bool> = p
        .modules
        .iter()
        .map(|m| m.meets_recommended_sample_rate)
        .collect();
    assert_eq!(rec, [true, true, true, false]);
    // paper's closed form, independent of channels_hz
    let e = catalog::find("MG-4").unwrap();
    let u = paper_cross_voltage_v(&e.gyro, &e.lp.into(), 20.0, 10f64.to_radians(), 100.0);
    close(u, 0.1492840965, 1e-9);
    assert!(rel(u, p.cross_voltage_v) < 1e-12);
}

/// MG-4 at 1 Hz with the default target (its range, 150 °/s): the bench's 2° limit
/// binds, w_x0 = 2° · 2π · 1 = 12.5663706 °/s (γ = 2°).
/// s = j·6.2831853: W = 0.8665588 - 10.6216384j, K W = 0.2703663 - 3.3139512j,
/// Δ = -10.8467967 - 1.7868654j; |cross| = 0.002106279, |main| = 1.0028332.
/// U_cross = 100 · 1.5e-3 · 0.002106279 · 0.2193245 (12.566 °/s in rad/s) / 0.013
///         = 5.330293e-3 V -> U_min = 0.05330293 mV;
/// U_main = 100 · 1.5e-3 · 1.0028332 · 0.2193245 / 0.013 = 2.5378376 V.
/// Ranges: E14-440 ±10 (1.2 > 0.053 ✗), ZETLAB ±7 (0.21 ✗), QMBox ±5 (0.04 ✓),
/// USB-1402 ±10 (1.2 ✗). At 20 Hz w_x0 = 150 °/s (2°·2π·20 = 251.3 °/s does not bind;
/// the range does, equal to the target): U_main = 15 · 2.678457 = 40.18 V > every range.
#[test]
fn mg4_low_frequency_bench_limit() {
    let rs = mg4();
    let plan = bench_plan(&rs, &[1.0, 20.0], &BenchOptions::default());
    assert_eq!(plan.target_rate_dps, 150.0);
    let p = &plan.points[0];
    assert_eq!(p.rate_limit, RateLimit::BenchAmplitude);
    close(p.rate_amplitude_dps, 12.566370614, 1e-9);
    close(p.amplitude_deg, 2.0, 1e-12);
    close(p.cross_gain, 0.002106279356, 1e-9);
    close(p.cross_voltage_v, 5.330293334e-3, 1e-9);
    close(p.main_voltage_v, 2.537837571, 1e-9);
    let q: Vec<bool> = p.modules.iter().map(|m| m.qualifies).collect();
    assert_eq!(q, [false, false, true, false]);
    let p20 = &plan.points[1];
    assert_eq!(p20.rate_amplitude_dps, 150.0);
    close(p20.main_voltage_v, 40.17685082, 1e-9);
    assert!(p20
        .modules
        .iter()
        .all(|m| m.range_v.is_none() && !m.qualifies));
    // summary: worst cross at 1 Hz; no module holds 40 V.
    assert_eq!(plan.summary.worst_case_freq_hz, Some(1.0));
    close(
        plan.summary.required_resolution_mv.unwrap(),
        0.05330293334,
        1e-9,
    );
    assert!(plan.summary.qualifying.is_empty());
}

/// Whole-test summary for MG-4 at 1 and 20 Hz with w_x0 = 10 °/s:
/// at 1 Hz 10 < 12.566 so the target binds; U_cross = 5.330293e-3 · 10/12.5663706
/// = 4.241713e-3 V -> U_min = 0.04241713 mV; the largest peak is 2.678457 V (20 Hz).
/// Only QMBox17-16 (±5 V, 0.04 mV ≤ 0.0424 mV) qualifies.
#[test]
fn mg4_summary_one_range_for_all() {
    let rs = mg4();
    let opts = BenchOptions {
        target_rate_dps: Some(10.0),
        ..Default::default()
    };
    let plan = bench_plan(&rs, &[1.0, 20.0, 0.0], &opts);
    assert_eq!(plan.skipped_freqs_hz, [0.0]);
    assert_eq!(plan.points[0].rate_limit, RateLimit::Target);
    let s = &plan.summary;
    assert_eq!(s.worst_case_freq_hz, Some(1.0));
    close(s.min_cross_voltage_v.unwrap(), 4.241712661e-3, 1e-9);
    close(s.required_resolution_mv.unwrap(), 0.04241712661, 1e-9);
    close(s.max_peak_voltage_v.unwrap(), 2.678456721, 1e-9);
    assert_eq!(s.required_sample_rate_hz, 40.0);
    assert_eq!(s.recommended_sample_rate_hz, 200e3);
    assert_eq!(s.qualifying, [("QMBox17-16".to_string(), 5.0)]);
    // serializable
    assert!(serde_json::to_string(&plan).is_ok());
}

#[test]
fn closed_form_matches_channels_all_catalog() {
    for e in catalog::all() {
        let rs = RateSensor::new(e.gyro.clone(), e.lp);
        let opts = BenchOptions {
            target_rate_dps: Some(10.0),
            ..Default::default()
        };
        let freqs = [0.3, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0];
        for p in bench_plan(&rs, &freqs, &opts).points {
            let u = paper_cross_voltage_v(
                &e.gyro,
                &e.lp.into(),
                p.freq_hz,
                p.rate_amplitude_dps.to_radians(),
                100.0,
            );
            assert!(
                rel(u, p.cross_voltage_v) < 1e-12,
                "{} at {} Hz",
                e.gyro.name,
                p.freq_hz
            );
        }
    }
}

/// The plan in the design report (ReportOptions defaults: 10 °/s, R = 100 Ω, Table 2) for
/// the MG-4 catalog loop with the paper's 20 Hz requirement frequency: 1, 2, 5, 10, 20 Hz.
/// Hand values (python3 scratch, eq. 4 and the paper's U formula, w_x0 = 10 °/s =
/// 0.174533 rad/s, γ = 10/(2πf) deg, all below 2° and the 150 °/s range):
///
/// | f, Hz | γ, deg | U main, V | U cross, V | U_min, mV |
/// | 1 | 1.591549431 | 2.019546971 | 0.004241712661 | 0.04241712661 |
/// | 2 | 0.7957747155 | 2.036335195 | 0.008625051538 | 0.08625051538 |
/// | 5 | 0.3183098862 | 2.141507835 | 0.02384715193 | 0.2384715193 |
/// | 10 | 0.1591549431 | 2.39491234 | 0.059641033 | 0.59641033 |
/// | 20 | 0.07957747155 | 2.678456721 | 0.1492840965 | 1.492840965 |
///
/// Qualification (range: the smallest holding U main; resolution ≤ U_min):
/// 1 and 2 Hz: E14-440 ±2.5 V has 0.31 mV ✗, ZETLAB 0.21 ✗, QMBox ±5 V 0.04 ✓, USB ±10 V
/// 1.2 ✗; 5 Hz: ZETLAB 0.21 ≤ 0.238 ✓ too; 10 Hz: E14-440 ±2.5 V 0.31 ≤ 0.596 ✓ too;
/// 20 Hz: U main 2.678 V > 2.5 so E14-440 ±10 V, 1.2 ≤ 1.49 ✓, USB-1402 1.2 ✓: all four.
/// One range for the test: U_min 0.0424 mV (1 Hz), peak 2.678 V: QMBox17-16 ±5 V only.
#[test]
fn mg4_plan_as_in_the_design_report() {
    use dtg_synth::report::{self, ReportOptions};
    use dtg_synth::spec::Requirements;
    let freqs = report::bench_freqs(&Requirements::default());
    assert_eq!(freqs, [1.0, 2.0, 5.0, 10.0, 20.0]);
    let o = ReportOptions::default();
    assert_eq!((o.rate_dps, o.resistor_ohm), (10.0, 100.0));
    let opts = BenchOptions {
        resistor_ohm: o.resistor_ohm,
        target_rate_dps: Some(o.rate_dps),
        ..Default::default()
    };
    let plan = bench_plan(&mg4(), &freqs, &opts);
    let hand = [
        (1.591549431, 2.019546971, 0.004241712661),
        (0.7957747155, 2.036335195, 0.008625051538),
        // γ = 10/(2π·5) = 1/π deg
        (std::f64::consts::FRAC_1_PI, 2.141507835, 0.02384715193),
        (0.1591549431, 2.39491234, 0.059641033),
        (0.07957747155, 2.678456721, 0.1492840965),
    ];
    let qualifying: [&[&str]; 5] = [
        &["QMBox17-16"],
        &["QMBox17-16"],
        &["ZETLAB 210", "QMBox17-16"],
        &["L-Card E14-440", "ZETLAB 210", "QMBox17-16"],
        &["L-Card E14-440", "ZETLAB 210", "QMBox17-16", "USB-1402"],
    ];
    for ((p, (g, um, uc)), q) in plan.points.iter().zip(hand).zip(qualifying) {
        assert_eq!(p.rate_limit, RateLimit::Target);
        close(p.amplitude_deg, g, 1e-9);
        close(p.main_voltage_v, um, 1e-9);
        close(p.cross_voltage_v, uc, 1e-9);
        close(p.required_resolution_mv, uc * 10.0, 1e-9);
        let names: Vec<&str> = p
            .modules
            .iter()
            .filter(|m| m.qualifies)
            .map(|m| m.name.as_str())
            .collect();
        assert_eq!(names, q, "{} Hz", p.freq_hz);
    }
    assert_eq!(plan.points[2].modules[1].range_v, Some(7.0));
    assert_eq!(plan.points[3].modules[0].range_v, Some(2.5));
    assert_eq!(plan.points[4].modules[0].range_v, Some(10.0));
    assert_eq!(plan.summary.qualifying, [("QMBox17-16".to_string(), 5.0)]);
    close(plan.summary.max_peak_voltage_v.unwrap(), 2.678456721, 1e-9);

    // The same numbers in the report of the MG-4 catalog design file.
    let text = "name: mg4-catalog\ngyro: MG-4\nloop: {K: 0.312, T1: 0.015, T2: 0.001}\n";
    let rep = dtg_synth::output::report_files_of_text("design.yaml", text, &o).unwrap();
    let md = &rep.files[0].1;
    for row in [
        "| 1 | 1.592 | 10.00 | wanted rate | 2.020 | 4.242 | 0.2106 | 0.04242 | 2 | QMBox17-16 (±5 V) |",
        "| 5 | 0.3183 | 10.00 | wanted rate | 2.142 | 23.85 | 1.184 | 0.2385 | 10 | ZETLAB 210 (±7 V), QMBox17-16 (±5 V) |",
        "| 20 | 0.07958 | 10.00 | wanted rate | 2.678 | 149.3 | 7.413 | 1.493 | 40 | L-Card E14-440 (±10 V), ZETLAB 210 (±7 V), QMBox17-16 (±5 V), USB-1402 (±10 V) |",
        "the smallest cross voltage, 4.242 mV at 1 Hz, asks for a resolution U_min <= 0.04242 mV; the largest voltage to hold is 2.678 V; sampling >= 40 Hz.",
        "| QMBox17-16 | 18 | ±5 | 0.04 (0.0381) | 1000 | yes | yes | yes | **yes** |",
    ] {
        assert!(md.contains(row), "no {row:?} in\n{md}");
    }
}

/// Bench frequencies: 1-2-5 up to the requirement's frequency (or band top), included.
#[test]
fn bench_frequencies_follow_the_requirement() {
    use dtg_synth::report::bench_freqs;
    use dtg_synth::spec::Requirements;
    let at = |f: f64| {
        let mut r = Requirements::default();
        r.cross_error_at_hz = f;
        r
    };
    assert_eq!(bench_freqs(&at(12.5)), [1.0, 2.0, 5.0, 10.0, 12.5]);
    assert_eq!(bench_freqs(&at(0.5)), [0.5]);
    assert_eq!(bench_freqs(&at(50.0)), [1.0, 2.0, 5.0, 10.0, 20.0, 50.0]);
    let mut band = Requirements::default();
    band.cross_error_band_hz = Some([0.1, 20.0]);
    assert_eq!(bench_freqs(&band), [1.0, 2.0, 5.0, 10.0, 20.0]);
}
