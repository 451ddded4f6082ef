//! `sampling:` in specs and design files: valid blocks parse into the typed struct, bad
//! ones are refused with the file, the line and the field; written designs carry
//! `controller_z`.

use dtg_synth::format::yaml::{parse_design, parse_spec};
use dtg_synth::spec::sampling::{Discretization, Sampling};
use dtg_synth::spec::InputError;

const DESIGN: &str = "\
name: mg4-catalog
gyro: MG-4
loop: {K: 0.312, T1: 0.015, T2: 0.001}
";

const SPEC: &str = "\
name: mg4
gyro: MG-4
requirements:
  bandwidth_hz: 100
";

fn design_with(block: &str) -> Result<Option<Sampling>, InputError> {
    parse_design("designs/t.yaml", &format!("{DESIGN}{block}")).map(|d| d.sampling)
}

fn spec_with(block: &str) -> Result<Option<Sampling>, InputError> {
    parse_spec("specs/t.yaml", &format!("{SPEC}{block}")).map(|s| s.sampling)
}

/// The error names `field` at `line` (1-based) and says `phrase`.
#[track_caller]
fn check(r: Result<Option<Sampling>, InputError>, field: &str, line: usize, phrase: &str) {
    let e = r.expect_err("an error");
    assert_eq!(e.field.as_deref(), Some(field), "{e}");
    assert_eq!(e.line, Some(line), "{e}");
    assert!(e.message.contains(phrase), "{e}");
    assert!(e.file.ends_with("t.yaml"), "{e}");
}

#[test]
fn valid_blocks_parse() {
    let s = design_with("sampling:\n  rate_hz: 4000\n  delay_samples: 1\n  discretization: zoh\n")
        .unwrap()
        .unwrap();
    assert_eq!(
        s,
        Sampling {
            rate_hz: 4000.0,
            delay_samples: 1,
            discretization: Discretization::Zoh
        }
    );
    let s =
        spec_with("sampling: {rate_hz: 2e4, discretization: tustin_prewarp, prewarp_hz: 500}\n")
            .unwrap()
            .unwrap();
    assert_eq!(s.delay_samples, 0);
    assert_eq!(
        s.discretization,
        Discretization::TustinPrewarp { prewarp_hz: 500.0 }
    );
    let s = design_with("sampling: {rate_hz: 8000}\n").unwrap().unwrap();
    assert_eq!(s.discretization, Discretization::Tustin);
    for name in ["tustin", "zoh", "matched"] {
        let b = format!("sampling: {{rate_hz: 8000, discretization: {name}}}\n");
        assert_eq!(
            design_with(&b).unwrap().unwrap().discretization.name(),
            name
        );
    }
    assert_eq!(design_with("").unwrap(), None);
}

#[test]
fn bad_blocks_name_file_line_and_field() {
    let b = |body: &str| format!("sampling:\n{body}");
    check(
        design_with(&b("  rate_hz: 0\n")),
        "sampling.rate_hz",
        5,
        "> 0",
    );
    check(
        design_with(&b("  rate_hz: -4000\n")),
        "sampling.rate_hz",
        5,
        "> 0",
    );
    check(
        design_with(&b("  rate_hz: .inf\n")),
        "sampling.rate_hz",
        5,
        "finite",
    );
    check(
        design_with(&b("  rate_hz: .nan\n")),
        "sampling.rate_hz",
        5,
        "finite",
    );
    check(
        design_with(&b("  rate_hz: \"4000\"\n")),
        "sampling.rate_hz",
        5,
        "quotes",
    );
    check(
        design_with(&b("  rate_hz: 4000\n  delay_samples: -1\n")),
        "sampling.delay_samples",
        6,
        "whole number",
    );
    check(
        design_with(&b("  rate_hz: 4000\n  delay_samples: 1.5\n")),
        "sampling.delay_samples",
        6,
        "whole number",
    );
    check(
        design_with(&b("  rate_hz: 4000\n  discretization: bilinear\n")),
        "sampling.discretization",
        6,
        "unknown discretization",
    );
    check(
        design_with(&b("  rate_hz: 4000\n  discretization: direct\n")),
        "sampling.discretization",
        6,
        "the file needs `controller_z",
    );
    check(
        design_with(&b("  rate_hz: 4000\n  discretization: tustin_prewarp\n")),
        "sampling.discretization",
        6,
        "prewarp_hz",
    );
    check(
        design_with(&b(
            "  rate_hz: 4000\n  discretization: zoh\n  prewarp_hz: 100\n",
        )),
        "sampling.prewarp_hz",
        7,
        "only read with tustin_prewarp",
    );
    check(
        design_with(&b(
            "  rate_hz: 4000\n  discretization: tustin_prewarp\n  prewarp_hz: 2500\n",
        )),
        "sampling.prewarp_hz",
        7,
        "below Nyquist",
    );
    check(
        design_with(&b("  rate_hz: 4000\n  rate: 1\n")),
        "sampling.rate",
        6,
        "unknown key",
    );
    // Nyquist at or below the spec's required bandwidth (100 Hz), and below 20 Hz.
    check(
        spec_with(&b("  rate_hz: 150\n")),
        "sampling.rate_hz",
        6,
        "Nyquist frequency 75 Hz",
    );
    check(
        design_with(&b("  rate_hz: 30\n")),
        "sampling.rate_hz",
        5,
        "cross error",
    );
    check(
        design_with("sampling: {}\n"),
        "sampling.rate_hz",
        4,
        "missing",
    );
}
