//! The unit-specific decoupling compensator: designed by the SOCP on the unit's
//! fitted asymmetric loop (from a simulated bench record), it lowers the unit's TRUE worst
//! cross error over 0.1-20 Hz (true UnitLoop, both axes, 400 log points) below what the
//! nominal design's compensator (results/mg4_comp/design.yaml) gives, for every unit.

use dtg_synth::calibrate::{
    default_unit_spec, demodulate, fit, pool_sigma, unit_compensator, worst_cross_error_pct,
    Demodulated, Identifiable, Observation, UNIT_BAND_HZ,
};
use dtg_synth::model::adc::table2;
use dtg_synth::model::bench_sim::{simulate_bench, tests_of_plan, AdcModel, BenchSimOptions};
use dtg_synth::model::unit::{Unit, UnitLoop};
use dtg_synth::util::rng::SplitMix64;

const RESISTOR_OHM: f64 = 100.0;

/// Simulate the bench (1, 2, 5, 10, 20 Hz at 10 °/s, both axes; 2 kHz, quantised, 0.5 LSB
/// noise, 4 periods) and demodulate every test as the binary does.
fn observations(ul: &UnitLoop, seed: u64) -> Vec<Observation> {
    let plan: Vec<(f64, f64)> = [1.0, 2.0, 5.0, 10.0, 20.0]
        .iter()
        .map(|&f: &f64| (f, 10.0 / (std::f64::consts::TAU * f)))
        .collect();
    let adc = AdcModel {
        module: table2()
            .into_iter()
            .find(|m| m.name == "L-Card E14-440")
            .unwrap(),
        sample_rate_hz: 2000.0,
        quantise: true,
        noise_rms_lsb: 0.5,
    };
    let opts = BenchSimOptions {
        resistor_ohm: RESISTOR_OHM,
        record_periods: 4,
        seed,
        ..BenchSimOptions::default()
    };
    let recs = simulate_bench(ul, &tests_of_plan(&plan), &adc, &opts).unwrap();
    let mut d: Vec<Demodulated> = recs
        .iter()
        .flat_map(|r| [&r.u_x_v, &r.u_y_v].map(|u| demodulate(&r.t_s, u, r.test.omega_rad_s())))
        .map(Option::unwrap)
        .collect();
    let lsb: Vec<f64> = recs
        .iter()
        .flat_map(|r| [r.range.map_or(1.0, |g| g.lsb_v); 2])
        .collect();
    pool_sigma(&mut d, &lsb);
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

/// A unit in the tolerance box: A ±5 %, H ±2 %, every gain ±3 % per channel (uniform).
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

fn mg4_comp() -> (dtg_synth::spec::DesignFile, dtg_synth::model::Controller) {
    let d =
        dtg_synth::format::yaml::read_design(std::path::Path::new("results/mg4_comp/design.yaml"))
            .unwrap();
    let lp = d.controller.clone();
    (d, lp)
}

#[test]
fn unit_compensator_beats_the_nominal_one_on_every_unit() {
    let (d, lp) = mg4_comp();
    let nominal_c = d.compensator.clone().expect("mg4_comp has a compensator");
    let nom = Unit::nominal(&d.gyro, d.gyro.implied_amplifier_gain(lp.gain()));
    let spec = default_unit_spec();
    let mut rng = SplitMix64::new(15);
    eprintln!("unit  uncompensated %  nominal-comp %  unit-comp %  predicted %");
    for seed in 1..=6u64 {
        let u = unit_in_box(&nom, &mut rng);
        let truth = UnitLoop::new(u.clone(), &lp, None);
        let obs = observations(&truth, seed);
        let f = fit(&obs, &Identifiable::of_unit(&nom), &lp).unwrap();
        let des = unit_compensator(&f.params, &lp, &spec).unwrap();
        // the SOCP's own worst (its 60-point band grid, response sets of both axes) against
        // the compensated 2×2 response of the fitted model on the same grid: this checks
        // the sign convention of the y set (x_c = x + C·y, y_c = y − C·x)
        let fitted = f.params.representative(&lp);
        let on_grid = worst_cross_error_pct(&fitted, Some(&des.c), spec.band_hz, 60);
        assert!(
            (on_grid - des.design_worst_pct).abs() < 1e-3 * des.design_worst_pct + 1e-6,
            "unit {seed}: SOCP {} % vs response {on_grid} %",
            des.design_worst_pct
        );
        let predicted = worst_cross_error_pct(&fitted, Some(&des.c), UNIT_BAND_HZ, 400);
        let none = worst_cross_error_pct(&truth, None, UNIT_BAND_HZ, 400);
        let with_nom = worst_cross_error_pct(&truth, Some(&nominal_c), UNIT_BAND_HZ, 400);
        let with_unit = worst_cross_error_pct(&truth, Some(&des.c), UNIT_BAND_HZ, 400);
        eprintln!(
            "{seed:>4}  {none:>15.4}  {with_nom:>14.4}  {with_unit:>11.4}  {predicted:>11.4}"
        );
        assert!(
            with_unit < with_nom,
            "unit {seed}: unit-comp {with_unit} % >= nominal-comp {with_nom} %"
        );
        assert!(with_nom < none, "unit {seed}: nominal comp does not help");
    }
}

#[test]
fn symmetric_unit_as_plant_matches_the_symmetric_design() {
    // A unit equal to the nominal gyro in both channels: its two response sets coincide
    // with the symmetric model's one (cross_y = −cross_x), so the unit design equals the
    // design for the RateSensor plant.
    let (d, lp) = mg4_comp();
    let nom = Unit::nominal(&d.gyro, d.gyro.implied_amplifier_gain(lp.gain()));
    let spec = default_unit_spec();
    let unit = unit_compensator(&Identifiable::of_unit(&nom), &lp, &spec).unwrap();
    let rs = dtg_synth::model::RateSensor::new(d.gyro.clone(), lp.clone());
    let sym = dtg_synth::synthesis::compensator::design(&[rs], &spec).unwrap();
    let rel = (unit.design_worst_pct / sym.design_worst_pct - 1.0).abs();
    assert!(
        rel < 1e-3,
        "{} vs {}",
        unit.design_worst_pct,
        sym.design_worst_pct
    );
}
