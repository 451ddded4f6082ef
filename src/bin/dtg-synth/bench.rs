//! `dtg-synth bench [...]`: the rotary-vibration bench suspension calculator (paper, eq. 7).
use crate::args::{check_option, BenchArgs, BENCH_RANGES};
use crate::{EXIT_INPUT, EXIT_OK};
use dtg_synth::model::testbench::{self, SuspensionInputs};
use dtg_synth::report;
use std::process::ExitCode;

pub(crate) fn run_bench(a: &BenchArgs) -> ExitCode {
    let mut checks: Vec<(&str, f64)> = vec![
        ("--youngs-modulus-pa", a.youngs_modulus_pa),
        ("--strip-length-m", a.strip_length_m),
        ("--strip-width-m", a.strip_width_m),
        ("--strip-thickness-m", a.strip_thickness_m),
        ("--platform-radius-m", a.platform_radius_m),
        ("--platform-mass-kg", a.platform_mass_kg),
        ("--strips", a.strips as f64),
    ];
    if let Some(j) = a.platform_inertia_kg_m2 {
        checks.push(("--platform-inertia-kg-m2", j));
    }
    for (flag, x) in checks {
        if let Err(m) = check_option(BENCH_RANGES, flag, x) {
            eprintln!("error: {flag}: {m}");
            return ExitCode::from(EXIT_INPUT);
        }
    }
    if !(a.poisson_ratio.is_finite() && (0.0..0.5).contains(&a.poisson_ratio)) {
        eprintln!(
            "error: --poisson-ratio: must be in [0, 0.5), found {}",
            a.poisson_ratio
        );
        return ExitCode::from(EXIT_INPUT);
    }
    let p = SuspensionInputs {
        youngs_modulus_pa: a.youngs_modulus_pa,
        poisson_ratio: a.poisson_ratio,
        strip_length_m: a.strip_length_m,
        strip_width_m: a.strip_width_m,
        strip_thickness_m: a.strip_thickness_m,
        platform_radius_m: a.platform_radius_m,
        platform_inertia_kg_m2: a.platform_inertia_kg_m2,
        platform_mass_kg: a.platform_mass_kg,
        strips: a.strips,
    };
    if let Some((what, x)) = unusable_result(&p) {
        eprintln!(
            "error: these inputs give a {what} of {x}: not a usable figure (choose inputs \
             nearer the paper's bench)"
        );
        return ExitCode::from(EXIT_INPUT);
    }
    let text = report::bench_text(&p, a.json);
    out!("{text}");
    ExitCode::from(EXIT_OK)
}

/// The first figure of the calculation that is not a finite number > 0 (the option ranges
/// keep every one finite; this is the guard that nothing like "inf" is ever printed).
fn unusable_result(p: &SuspensionInputs) -> Option<(String, f64)> {
    let r = testbench::suspension(p);
    let k = r.angular_stiffness_n_m_per_rad;
    let mut v: Vec<(String, f64)> = vec![
        ("section inertia J_z".into(), r.section_inertia_in_plane_m4),
        (
            "section inertia h·b³/12".into(),
            r.section_inertia_out_of_plane_m4,
        ),
        (
            "strip angular stiffness".into(),
            r.strip_angular_stiffness_n_m_per_rad,
        ),
        ("angular stiffness".into(), k),
        (
            "strip axial stiffness".into(),
            r.strip_axial_stiffness_n_per_m,
        ),
        ("radial stiffness".into(), r.radial_stiffness_n_per_m),
        ("vertical stiffness".into(), r.vertical_stiffness_n_per_m),
        (
            "shear-corrected vertical stiffness".into(),
            r.vertical_stiffness_shear_corrected_n_per_m,
        ),
        ("radial natural frequency".into(), r.radial_natural_hz),
        ("vertical natural frequency".into(), r.vertical_natural_hz),
        (
            "shear-corrected vertical natural frequency".into(),
            r.vertical_natural_shear_corrected_hz,
        ),
        (
            "platform inertia for 2 Hz".into(),
            testbench::inertia_for_frequency(k, 2.0),
        ),
        (
            "platform inertia for 20 Hz".into(),
            testbench::inertia_for_frequency(k, 20.0),
        ),
    ];
    if let Some(f) = r.angular_natural_hz {
        v.push(("angular natural frequency".into(), f));
    }
    for c in testbench::compare_with_paper(p, &r) {
        v.push((c.quantity.clone(), c.computed));
        v.push((format!("ratio to the paper of the {}", c.quantity), c.ratio));
    }
    v.into_iter().find(|(_, x)| !(x.is_finite() && *x > 0.0))
}
