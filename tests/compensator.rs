//! Decoupling compensator and robust synthesis, end to end: the spec files in
//! specs/, the synthesis, design.yaml, and `dtg-synth verify` reading C from num/den alone.

use dtg_synth::model::{Compensator, RateSensor};
use dtg_synth::util::poly::Poly;
use dtg_synth::verify::checks;
use dtg_synth::{format::yaml, output, synthesis, synthesis::compensator, verify, verify::robust};
use std::path::Path;
use std::process::Command;

fn spec(name: &str) -> dtg_synth::spec::Spec {
    yaml::read_spec(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("specs")
            .join(name),
    )
    .unwrap()
}

#[test]
fn mg4_order2_compensator_below_0_2_pct_verified_from_num_den() {
    let dir = tempfile::tempdir().unwrap();
    let spec_path = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/mg4_comp.yaml");
    let (r, _) = output::run_spec(&spec_path, Some(dir.path())).unwrap();
    assert!(r.met, "{:?}", r.checks);
    let design = dir.path().join("design.yaml");
    // verify reads only the design file: gyro, loop, compensator num/den, requirements.
    let out = Command::new(env!("CARGO_BIN_EXE_dtg-synth"))
        .args(["verify", design.to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let band = &v["metrics"]["cross_error_band"];
    let worst = band["worst_pct"].as_f64().unwrap();
    assert_eq!(band["band_hz"], serde_json::json!([0.1, 20.0]));
    // The same loop without the compensator, by the verifier.
    let d = yaml::read_design(&design).unwrap();
    let rs = RateSensor::new(d.gyro.clone(), d.controller.clone());
    let (f0, without) = verify::worst_cross_error_pct(&rs, None, [0.1, 20.0]);
    eprintln!(
        "MG-4 order-2 compensator: worst cross error over 0.1-20 Hz {worst:.6} % \
         (without: {without:.4} % at {f0:.2} Hz)"
    );
    assert!(worst < 0.2, "compensated worst {worst} %");
    assert!(
        without > 3.0,
        "the loop alone has the physics' cross error: {without} %"
    );
    // An independent brute-force look over the band (10 000 points) agrees with the
    // verifier's refined maximum.
    let c = d.compensator.clone().unwrap();
    let brute = (0..=10_000)
        .map(|i| {
            let f = 0.1 * (200f64).powf(i as f64 / 10_000.0);
            let (_, cross) = verify::outputs_at(&rs, Some(&c), 2.0 * std::f64::consts::PI * f);
            100.0 * cross.norm()
        })
        .fold(0.0, f64::max);
    assert!(
        brute <= worst * (1.0 + 1e-9) && brute >= 0.99 * worst,
        "{brute} vs {worst}"
    );
}

fn proper_and_stable(c: &Compensator) -> bool {
    let den = Poly::from_descending(&c.den);
    Poly::from_descending(&c.num).degree() <= den.degree() && den.roots().iter().all(|r| r.re < 0.0)
}

#[test]
fn compensators_are_proper_stable_and_tustin_matches() {
    let s = spec("mg4_comp.yaml");
    let r = synthesis::synthesize(&s);
    let d = r.compensator.expect("compensator designed");
    assert!(proper_and_stable(&d.c));
    // Tustin at 10 kHz: C(e^{jωT}) = C(j (2/T) tan(ωT/2)) exactly (frequency warping).
    let fs = 10_000.0;
    let (b, a) = dtg_synth::model::tustin::tustin(&d.c, fs);
    assert!((a[0] - 1.0).abs() < 1e-15);
    for f in [0.1, 1.0, 20.0, 500.0, 3000.0] {
        let zd = dtg_synth::model::tustin::eval_discrete(&b, &a, fs, f);
        let warped = 2.0 * fs * (std::f64::consts::PI * f / fs).tan();
        let zc = d.c.eval(num_complex::Complex64::new(0.0, warped));
        assert!(
            (zd - zc).norm() <= 1e-9 * zc.norm().max(1e-12),
            "{f} Hz: {zd} vs {zc}"
        );
    }
    // Any coefficients in the basis give a proper, stable C.
    for (beta, tau) in [
        (vec![1.0, -3.0, 2.0], 1e-3),
        (vec![0.0, 0.0, 0.0, 5.0], 2e-5),
    ] {
        assert!(proper_and_stable(&compensator::from_basis(&beta, tau)));
    }
}

/// The tolerance box is worth its cost: the design synthesized over the box meets every
/// requirement on its 9×9 sample, where the design synthesized for the nominal plant alone
/// (the same spec without `tolerances:`) does not. (Neither search minimizes the
/// compensated worst cross error over the box: the figures are printed, not ranked.)
#[test]
fn robust_design_holds_over_the_box_where_the_nominal_one_fails() {
    let rspec = spec("mg4_robust.yaml");
    let tol = rspec.tolerances.unwrap();
    let mut nspec = rspec.clone();
    nspec.tolerances = None;
    let robust_design = synthesis::synthesize(&rspec);
    let nominal_design = synthesis::synthesize(&nspec);
    let rb = robust_design.robust.clone().expect("robust report");
    assert!(rb.samples >= 81 && rb.per_axis >= 9);
    // The nominal design on the same 9×9 box.
    let nb = robust::box_worst(
        &nspec.gyro,
        &nominal_design.controller,
        nominal_design.compensator.as_ref().map(|d| &d.c),
        &nspec.requirements,
        &tol,
        9,
        Some([0.1, 20.0]),
    );
    let (rw, nw) = (
        rb.worst_band_cross_pct.unwrap().0,
        nb.worst_band_cross_pct.unwrap().0,
    );
    eprintln!(
        "worst cross error over the box (0.1-20 Hz, {} samples): robust {rw:.4} %, nominal {nw:.4} % \
         (nominal design at the nominal plant: {:.4} %)",
        rb.samples,
        nominal_design.band_cross.unwrap().compensated.1
    );
    assert!(robust_design.met, "{:?}", rb.checks);
    assert!(checks::all_met(&rb.checks), "{:?}", rb.checks);
    let failing: Vec<_> = nb.checks.iter().filter(|c| !c.met).collect();
    assert!(nominal_design.met && !failing.is_empty(), "{:?}", nb.checks);
}
