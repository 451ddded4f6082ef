//! `dtg-synth bench [...]`: the rotary-vibration bench suspension calculator (paper, eq. 7).
use crate::args::BenchArgs;
use crate::{EXIT_INPUT, EXIT_OK};
use dtg_synth::report;
use std::process::ExitCode;

pub(crate) fn run_bench(a: &BenchArgs) -> ExitCode {
    use dtg_synth::model::testbench;
    let mut checks: Vec<(&str, f64)> = vec![
        ("--youngs-modulus-pa", a.youngs_modulus_pa),
        ("--strip-length-m", a.strip_length_m),
        ("--strip-width-m", a.strip_width_m),
        ("--strip-thickness-m", a.strip_thickness_m),
        ("--platform-radius-m", a.platform_radius_m),
        ("--platform-mass-kg", a.platform_mass_kg),
    ];
    if let Some(j) = a.platform_inertia_kg_m2 {
        checks.push(("--platform-inertia-kg-m2", j));
    }
    for (flag, x) in checks {
        if !(x.is_finite() && x > 0.0) {
            eprintln!("error: {flag}: must be a finite number > 0, found {x}");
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
    if a.strips == 0 {
        eprintln!("error: --strips: must be at least 1, found 0");
        return ExitCode::from(EXIT_INPUT);
    }
    let p = testbench::SuspensionInputs {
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
    let text = report::bench_text(&p, a.json);
    out!("{text}");
    ExitCode::from(EXIT_OK)
}
