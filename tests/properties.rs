//! Property test of the synthesis on valid-but-extreme specs (issue 7).
//!
//! Specs are generated inside the plausible ranges that `yaml.rs` accepts (README,
//! "Robustness and fuzzing"): tiny and huge A, H and loop gains, time-constant bounds
//! spanning decades or touching (min == max), requirement values at the ends of their
//! ranges, with and without a decoupling compensator and tolerances. Each spec is written
//! as YAML, parsed by `yaml::parse_spec` and run through `output::run_spec` (the code
//! path of `dtg-synth SPEC --out DIR`). Properties:
//!
//! - never a panic;
//! - the synthesis either meets its spec, as an independent re-run of the verifier
//!   (`verify::verify` + `checks::check` on the returned loop) confirms, or reports
//!   `infeasible` (status in design.yaml, exit status 2 of the CLI);
//! - no NaN or infinity in any output file (design.yaml, report.md, report.html, figures);
//! - design.yaml reads back as a valid design file with the same loop.
//!
//! Case count: `PROPTEST_CASES` (default 64, about 15 s in release on two cores). Overshoot
//! requirements are left to the `#[ignore]`d [`extreme_specs_with_overshoot`] (slow).
//! `DTG_PROP_SURVEY=1` prints the time of every case and every non-finite line instead
//! of failing on it.

use dtg_synth::model::RateSensor;
use dtg_synth::{format::yaml, output, verify, verify::checks};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};
use std::fmt::Write as _;

/// A spec as generated: everything needed to write its YAML.
#[derive(Debug, Clone)]
struct GenSpec {
    a: f64,
    h: f64,
    angle_sensor_gain: f64,
    torquer_gain: f64,
    amplifier_gain: f64,
    search_k: Option<[f64; 2]>,
    search_t1: Option<[f64; 2]>,
    search_t2: Option<[f64; 2]>,
    bandwidth_hz: Option<f64>,
    gain_margin_db: Option<f64>,
    phase_margin_deg: Option<f64>,
    cross_error_pct: Option<f64>,
    cross_error_at_hz: Option<f64>,
    cross_error_band_hz: Option<[f64; 2]>,
    peak_db: Option<f64>,
    overshoot_pct: Option<f64>,
    objective: &'static str,
    compensator: Option<(usize, [f64; 2])>,
    tolerances: Option<[f64; 3]>,
}

fn pow10(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo..=hi).prop_map(|e: f64| 10f64.powf(e))
}

/// A log-scale value: most often anywhere in [lo, hi] (decades), sometimes exactly at an
/// end of the range.
fn extreme(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => pow10(lo, hi),
        1 => Just(10f64.powf(lo)),
        1 => Just(10f64.powf(hi)),
    ]
}

/// Search bounds [min, max] inside [10^lo, 10^hi] (decades): touching (min == max), one
/// decade wide, or spanning up to `span` decades.
fn bounds(lo: f64, hi: f64, span: f64) -> impl Strategy<Value = [f64; 2]> {
    (lo..=hi, prop_oneof![Just(0.0), Just(1.0), 0.0..=span]).prop_map(move |(e, w)| {
        let e0 = e.min(hi - w).max(lo);
        let e1 = (e0 + w).min(hi);
        [10f64.powf(e0), 10f64.powf(e1)]
    })
}

/// `with_overshoot`: whether an overshoot requirement may be generated (see the note on
/// [`extreme_specs_with_overshoot`]).
fn gen_spec(with_overshoot: bool) -> impl Strategy<Value = GenSpec> {
    let gyro = (
        extreme(-12.0, 0.0), // A, N·m·s²
        extreme(-9.0, 1.0),  // H, N·m·s
        -4.0..=4.0f64,       // log10 angle-sensor gain
        -4.0..=4.0f64,       // log10 torquer gain
        extreme(-8.0, 8.0),  // catalog gain K_as·K_amp·K_tq
    )
        .prop_map(|(a, h, xs, xt, k)| {
            let ks = 10f64.powf(xs);
            let kt = 10f64.powf(xt);
            let amp = (k / (ks * kt)).clamp(1e-9, 1e9);
            // Keep the product inside [1e-8, 1e8] after the clamp (with a margin for
            // rounding: the reader checks the product as written).
            let amp = amp.clamp(1.001e-8 / (ks * kt), 0.999e8 / (ks * kt));
            (a, h, ks, kt, amp)
        });
    let search = (
        prop::option::of(bounds(-9.0, 9.0, 6.0)),
        prop::option::of(bounds(-9.0, 3.0, 6.0)),
        prop::option::of(bounds(-9.0, 3.0, 4.0)),
    );
    let reqs = (
        prop::option::of(extreme(-6.0, 7.0)),
        prop::option::of(prop_oneof![Just(0.0), Just(200.0), 0.0..=40.0f64]),
        prop::option::of(prop_oneof![Just(0.0), Just(179.9), 0.0..=90.0f64]),
        prop::option::of(extreme(-9.0, 4.0)),
        prop::option::of(extreme(-6.0, 7.0)),
        prop::option::of(prop_oneof![Just(0.0), Just(200.0), 0.0..=20.0f64]),
        prop::option::weighted(0.5, prop_oneof![Just(0.0), Just(1e4), 0.0..=100.0f64])
            .prop_map(move |x| x.filter(|_| with_overshoot)),
        // A band instead of a single frequency: [0 or 10^lo, 10^hi].
        prop::option::of((prop::bool::ANY, -6.0..=6.0f64, 0.1..=3.0f64)),
    );
    let extras = (
        prop_oneof![
            Just("min_cross_error"),
            Just("max_phase_margin"),
            Just("min_gain")
        ],
        // Rare: a compensator (order, band) and tolerances (they multiply the work).
        prop::option::weighted(0.15, (1usize..=4, -1.0..=2.0f64)),
        prop::option::weighted(0.1, (0.0..=10.0f64, 0.0..=10.0f64, 0.0..=10.0f64)),
    );
    (gyro, search, reqs, extras).prop_map(
        |((a, h, ks, kt, amp), (sk, st1, st2), r, (objective, comp, tol))| {
            let (bw, gm, pm, ce, at, peak, ov, band) = r;
            let band = band.map(|(zero, e, w)| {
                let hi = 10f64.powf((e + w).min(7.0));
                let lo = if zero { 0.0 } else { 10f64.powf(e) };
                [lo, hi]
            });
            // The single frequency must lie inside the band when both are given.
            let at = match (at, band) {
                (Some(f), Some([lo, hi])) if f < lo || f > hi => None,
                (at, _) => at,
            };
            GenSpec {
                a,
                h,
                angle_sensor_gain: ks,
                torquer_gain: kt,
                amplifier_gain: amp,
                search_k: sk,
                search_t1: st1,
                search_t2: st2,
                bandwidth_hz: bw,
                gain_margin_db: gm,
                phase_margin_deg: pm,
                cross_error_pct: ce,
                cross_error_at_hz: at,
                cross_error_band_hz: band,
                peak_db: peak,
                overshoot_pct: ov,
                objective,
                compensator: comp.map(|(order, e)| {
                    let hi = 10f64.powf(e);
                    (order, [0.0, hi])
                }),
                tolerances: tol.map(|(x, y, z)| [x, y, z]),
            }
        },
    )
}

fn yaml_of(g: &GenSpec) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "name: extreme");
    let _ = writeln!(
        s,
        "gyro: {{name: extreme-dtg, A: {:?}, H: {:?}, angle_sensor_gain: {:?}, \
         torquer_gain: {:?}, amplifier_gain: {:?}}}",
        g.a, g.h, g.angle_sensor_gain, g.torquer_gain, g.amplifier_gain
    );
    let mut req = String::new();
    for (k, v) in [
        ("bandwidth_hz", g.bandwidth_hz),
        ("gain_margin_db", g.gain_margin_db),
        ("phase_margin_deg", g.phase_margin_deg),
        ("cross_error_pct", g.cross_error_pct),
        ("cross_error_at_hz", g.cross_error_at_hz),
        ("peak_db", g.peak_db),
        ("overshoot_pct", g.overshoot_pct),
    ] {
        if let Some(x) = v {
            let _ = writeln!(req, "  {k}: {x:?}");
        }
    }
    if let Some([lo, hi]) = g.cross_error_band_hz {
        let _ = writeln!(req, "  cross_error_band_hz: [{lo:?}, {hi:?}]");
    }
    if !req.is_empty() {
        s += "requirements:\n";
        s += &req;
    }
    let mut search = String::new();
    for (k, v) in [("K", g.search_k), ("T1", g.search_t1), ("T2", g.search_t2)] {
        if let Some([lo, hi]) = v {
            let _ = writeln!(search, "  {k}: [{lo:?}, {hi:?}]");
        }
    }
    if !search.is_empty() {
        s += "search:\n";
        s += &search;
    }
    let _ = writeln!(s, "objective: {}", g.objective);
    if let Some((order, [lo, hi])) = g.compensator {
        let _ = writeln!(
            s,
            "compensator: {{order: {order}, band_hz: [{lo:?}, {hi:?}], max_gain_db: 20}}"
        );
    }
    if let Some([a, h, k]) = g.tolerances {
        let _ = writeln!(
            s,
            "tolerances: {{A_pct: {a:?}, H_pct: {h:?}, K_pct: {k:?}}}"
        );
    }
    s
}

/// Words that mean a non-finite number in YAML, Markdown or Rust formatting (`NaN`, `inf`,
/// `.inf`, `-inf`, `infinity`), as whole words: the line where the first one is.
fn non_finite_token(text: &str) -> Option<String> {
    for (n, line) in text.lines().enumerate() {
        let bad = line
            .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .find(|w| matches!(w.to_ascii_lowercase().as_str(), "nan" | "inf" | "infinity"));
        if let Some(w) = bad {
            return Some(format!("{w:?} at line {}: {line}", n + 1));
        }
    }
    None
}

fn check_spec(g: &GenSpec) -> Result<(), TestCaseError> {
    let text = yaml_of(g);
    let spec = yaml::parse_spec("extreme.yaml", &text)
        .map_err(|e| TestCaseError::fail(format!("generated spec rejected: {e}\n{text}")))?;
    let dir = tempfile::tempdir().map_err(|e| TestCaseError::fail(e.to_string()))?;
    let spec_path = dir.path().join("extreme.yaml");
    std::fs::write(&spec_path, &text).map_err(|e| TestCaseError::fail(e.to_string()))?;
    let out = dir.path().join("out");
    let (r, _summary) = match output::run_spec(&spec_path, Some(&out)) {
        Ok(x) => x,
        Err(e) => return Err(TestCaseError::fail(format!("run_spec failed: {e}\n{text}"))),
    };

    // Met: the verifier, run again on the returned loop, agrees.
    if r.met {
        let rs = RateSensor::new(spec.gyro.clone(), r.lp);
        let comp = r.compensator.as_ref().map(|d| &d.c);
        let m = verify::verify(
            &rs,
            comp,
            &dtg_synth::spec::cross_report_freqs(&spec.requirements),
        );
        let chk = checks::check(&spec.requirements, &rs, comp, &m);
        prop_assert!(
            checks::all_met(&chk),
            "reported met, but the verifier says {chk:?}\n{text}"
        );
        if let Some(rb) = &r.robust {
            prop_assert!(checks::all_met(&rb.checks), "robust checks {:?}", rb.checks);
        }
    }

    // Output files: complete, no NaN/inf, and design.yaml is a valid design file.
    let design = std::fs::read_to_string(out.join("design.yaml"))
        .map_err(|e| TestCaseError::fail(format!("design.yaml: {e}")))?;
    let report = std::fs::read_to_string(out.join("report.md"))
        .map_err(|e| TestCaseError::fail(format!("report.md: {e}")))?;
    let mut names: Vec<String> = std::fs::read_dir(&out)
        .map_err(|e| TestCaseError::fail(e.to_string()))?
        .map(|e| e.map(|e| e.file_name().to_string_lossy().into_owned()))
        .collect::<Result<_, _>>()
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    names.sort();
    prop_assert!(
        names.iter().all(|n| !n.starts_with('.')),
        "no temporary file left: {names:?}"
    );
    let mut others = Vec::new();
    for n in names
        .iter()
        .filter(|n| *n != "design.yaml" && *n != "report.md")
    {
        let body = std::fs::read_to_string(out.join(n))
            .map_err(|e| TestCaseError::fail(format!("{n}: {e}")))?;
        others.push((n.clone(), body));
    }
    // Every non-finite number in any output fails (the earlier exemptions for infinite
    // margins and an unstable loop's overshoot are fixed in report.rs).
    let known = |_line: &str| -> bool { false };
    let strip_known = |body: &str| -> String {
        body.lines()
            .filter(|l| !known(l))
            .map(|l| format!("{l}\n"))
            .collect()
    };
    let mut scanned: Vec<(&str, String)> = vec![
        ("design.yaml", design.clone()),
        ("report.md", report.clone()),
    ];
    scanned.extend(others.iter().map(|(n, b)| (n.as_str(), b.clone())));
    if std::env::var_os("DTG_PROP_SURVEY").is_some() {
        for (name, body) in &scanned {
            for l in body.lines().filter(|l| non_finite_token(l).is_some()) {
                let tag = if known(l) { "known" } else { "NEW" };
                eprintln!("SURVEY {tag} {name}: {l}");
            }
        }
        return Ok(());
    }
    for (name, body) in &scanned {
        if let Some(w) = non_finite_token(&strip_known(body)) {
            return Err(TestCaseError::fail(format!(
                "{name} has a non-finite number: {w}\nspec:\n{text}"
            )));
        }
    }
    let status = if r.met {
        "status: met"
    } else {
        "status: infeasible"
    };
    prop_assert!(design.contains(status), "design.yaml lacks {status:?}");
    let back = yaml::parse_design("design.yaml", &design)
        .map_err(|e| TestCaseError::fail(format!("design.yaml does not read back: {e}")))?;
    prop_assert_eq!(back.lp, r.lp);
    Ok(())
}

fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

fn run_property(cases: u32, with_overshoot: bool) {
    let config = Config {
        cases,
        // Shrinking re-runs whole syntheses: keep it bounded.
        max_shrink_iters: 64,
        failure_persistence: None,
        // Deterministic in CI; `PROPTEST_RNG_SEED=<n>` explores other cases.
        rng_seed: match std::env::var("PROPTEST_RNG_SEED")
            .ok()
            .and_then(|s| s.parse().ok())
        {
            Some(n) => RngSeed::Fixed(n),
            None => RngSeed::Fixed(7),
        },
        ..Config::default()
    };
    let mut runner = TestRunner::new(config);
    let survey = std::env::var_os("DTG_PROP_SURVEY").is_some();
    let result = runner.run(&gen_spec(with_overshoot), |g| {
        let t0 = std::time::Instant::now();
        let r = check_spec(&g);
        if survey {
            eprintln!("TIME {:.2} s {g:?}", t0.elapsed().as_secs_f64());
        }
        r
    });
    if let Err(e) = result {
        panic!("{e}");
    }
}

#[test]
fn extreme_specs_are_met_as_verified_or_reported_infeasible() {
    run_property(cases(64), false);
}

/// The same property with overshoot requirements. Not run by default: the optimizer
/// simulates the step response at every evaluation, and on extreme gyros a single spec
/// takes from seconds to minutes (up to ~190 s seen), too slow for CI. Run it with
/// `cargo test --release --test properties -- --ignored`.
#[test]
#[ignore = "slow: minutes (step simulation inside the optimizer on extreme gyros)"]
fn extreme_specs_with_overshoot() {
    run_property(cases(16), true);
}

/// The corners of the plausible box, deterministic: smallest and largest A, H and K, with
/// touching bounds, and the widest time-constant spans.
#[test]
fn corners_of_the_plausible_box() {
    let base = GenSpec {
        a: 5e-7,
        h: 1.5e-3,
        angle_sensor_gain: 6.0,
        torquer_gain: 1.3e-2,
        amplifier_gain: 4.0,
        search_k: None,
        search_t1: None,
        search_t2: None,
        bandwidth_hz: Some(20.0),
        gain_margin_db: Some(6.0),
        phase_margin_deg: Some(30.0),
        cross_error_pct: Some(10.0),
        cross_error_at_hz: None,
        cross_error_band_hz: None,
        peak_db: Some(6.0),
        overshoot_pct: None,
        objective: "min_cross_error",
        compensator: None,
        tolerances: None,
    };
    let mut cases = Vec::new();
    for a in [1e-12, 1.0] {
        for h in [1e-9, 10.0] {
            for k in [[1e-9, 1e-9], [1e9, 1e9], [1e-9, 1e9]] {
                cases.push(GenSpec {
                    a,
                    h,
                    search_k: Some(k),
                    search_t1: Some([1e-9, 1e3]),
                    search_t2: Some([1e-9, 1e3]),
                    ..base.clone()
                });
            }
        }
    }
    cases.push(GenSpec {
        search_t1: Some([1e3, 1e3]),
        search_t2: Some([1e-9, 1e-9]),
        ..base.clone()
    });
    cases.push(GenSpec {
        angle_sensor_gain: 1e-4,
        torquer_gain: 1e-4,
        amplifier_gain: 1.0,
        ..base.clone()
    });
    let mut failed = Vec::new();
    for (i, g) in cases.iter().enumerate() {
        let t0 = std::time::Instant::now();
        let r = check_spec(g);
        eprintln!("corner case {i}: {:.2} s", t0.elapsed().as_secs_f64());
        if let Err(e) = r {
            failed.push(format!("corner case {i}: {e}"));
        }
    }
    assert!(failed.is_empty(), "{}", failed.join("\n"));
}
