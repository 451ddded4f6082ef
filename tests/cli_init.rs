//! `dtg-synth init` through the binary: the spec it writes for every catalog gyro
//! synthesizes as it is (exit 0 or 2, never 1), states exactly the requirements it shows
//! uncommented, and with every `# ` removed states every key of the parser with the
//! parser's defaults; `init --sweep` runs with `dtg-synth sweep`.

use dtg_synth::format::yaml::parse_spec;
use dtg_synth::model::catalog;
use dtg_synth::spec::{CompensatorSpec, Objective, Requirement, SearchBounds, Tolerances};
use std::fs;
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

fn bin(args: &[&str]) -> Output {
    Command::new(BIN).args(args).output().unwrap()
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// The template with every commented-out key restored: `  # key: v` -> `  key: v`,
/// `#   key: v` and `# section:` -> `  key: v`, `section:` (the header comments, before
/// `name:`, stay).
fn uncomment_all(t: &str) -> String {
    let body = t.find("\nname:").expect("name line") + 1;
    let (head, rest) = t.split_at(body);
    head.to_string()
        + &rest
            .lines()
            .map(|l| {
                let trimmed = l.trim_start();
                let indent = l.len() - trimmed.len();
                match trimmed.strip_prefix("# ") {
                    Some(rest)
                        if rest.trim_start().split_once(':').is_some_and(|(k, _)| {
                            !k.is_empty()
                                && k.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
                        }) =>
                    {
                        format!("{}{rest}", " ".repeat(indent))
                    }
                    _ => l.to_string(),
                }
            })
            .collect::<Vec<_>>()
            .join("\n")
}

#[test]
fn init_spec_synthesizes_as_is_for_every_catalog_gyro() {
    let dir = tempfile::tempdir().unwrap();
    for e in catalog::all() {
        let name = &e.gyro.name;
        let spec = dir.path().join(format!("{}.yaml", name.replace(' ', "_")));
        let o = bin(&["init", "--gyro", name, "--out", spec.to_str().unwrap()]);
        assert!(o.status.success(), "{name}: {}", text(&o.stderr));
        let written = fs::read_to_string(&spec).unwrap();
        // The same text is printed without --out, but for the name (the file's stem, so
        // the output folder is the file's own) and the header line naming the file.
        let printed = text(&bin(&["init", "--gyro", name]).stdout);
        let body = |t: &str| {
            t.lines()
                .filter(|l| !l.starts_with("name:") && !l.starts_with("# Synthesize:"))
                .collect::<Vec<_>>()
                .join("\n")
        };
        assert_eq!(body(&printed), body(&written), "{name}");

        // The stated requirements are the uncommented lines, with the values written.
        let s = parse_spec("t.yaml", &written).unwrap();
        assert_eq!(s.name, name.replace(' ', "_"), "{name}");
        assert_eq!(
            parse_spec("t.yaml", &printed).unwrap().name,
            dtg_synth::spec::template::spec_name_of(name)
        );
        assert_eq!(s.gyro, e.gyro, "{name}");
        let expected = [
            (Requirement::BandwidthHz, 50.0),
            (Requirement::SettlingTimeS, 0.2),
            (Requirement::GainMarginDb, 6.0),
            (Requirement::PhaseMarginDeg, 35.0),
            (Requirement::PeakDb, 3.5),
            (Requirement::DiskMarginDeg, 30.0),
            (Requirement::SensitivityPeakDb, 6.0),
        ];
        for r in Requirement::STATED {
            let want = expected.iter().find(|(q, _)| *q == r).map(|(_, v)| *v);
            assert_eq!(s.requirements.limit(r), want, "{name} {r}");
        }
        assert_eq!(
            s.requirements.settling_band_pct,
            dtg_synth::spec::template::TEMPLATE_SETTLING_BAND_PCT
        );
        assert_eq!(s.search, SearchBounds::default_for(&e.gyro));
        assert_eq!(s.objective, Objective::MinCrossError);
        assert!(s.compensator.is_none() && s.tolerances.is_none());

        // It synthesizes: exit 0 (met) or 2 (not met), not 1.
        let out = dir.path().join(format!("out-{}", s.name));
        let o = Command::new(BIN)
            .arg(&spec)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        let code = o.status.code();
        assert!(
            code == Some(0) || code == Some(2),
            "{name}: {code:?} {}",
            text(&o.stderr)
        );
        assert!(out.join("design.yaml").is_file());
    }
}

#[test]
fn init_spec_uncommented_states_every_key_with_the_parsers_defaults() {
    let t = text(&bin(&["init", "--gyro", "GVK-16"]).stdout);
    let all = uncomment_all(&t);
    let s = parse_spec("all.yaml", &all).unwrap_or_else(|e| panic!("{e}\n{all}"));
    for r in Requirement::STATED {
        assert!(s.requirements.limit(r).is_some(), "{r} missing:\n{all}");
        assert!(t.contains(r.key()), "{r}");
    }
    assert_eq!(s.requirements.cross_error_at_hz, 20.0);
    assert_eq!(s.requirements.cross_error_band_hz, Some([1.0, 30.0]));
    // The search lines show the defaults (K rounded to 6 digits for reading).
    let d = SearchBounds::default_for(&catalog::find("GVK-16").unwrap().gyro);
    assert_eq!((s.search.t1, s.search.t2), (d.t1, d.t2));
    for (got, want) in s.search.k.iter().zip(d.k) {
        assert!((got / want - 1.0).abs() < 1e-5, "{got} vs {want}");
    }
    // The compensator lines are the parser's defaults (hand values: order 2, band [0.1,
    // 20] Hz, 20 dB, 1 %), plus a sample rate.
    let c = s.compensator.expect("compensator");
    assert_eq!(
        (c.order, c.band_hz, c.max_gain_db, c.main_tolerance_pct),
        (2, [0.1, 20.0], 20.0, 1.0)
    );
    assert_eq!(
        (
            CompensatorSpec::DEFAULT_ORDER,
            CompensatorSpec::DEFAULT_MAX_GAIN_DB
        ),
        (2, 20.0)
    );
    assert_eq!(c.sample_rate_hz, Some(2000.0));
    assert_eq!(
        s.tolerances,
        Some(Tolerances {
            a_pct: 5.0,
            h_pct: 5.0,
            k_pct: 5.0
        })
    );
    // A compensator block with only `order` gets the documented defaults from the parser.
    let only_order = "name: x\ngyro: MG-4\ncompensator:\n  order: 2\n";
    let c = parse_spec("x.yaml", only_order)
        .unwrap()
        .compensator
        .unwrap();
    assert_eq!(
        (c.band_hz, c.max_gain_db, c.main_tolerance_pct),
        ([0.1, 20.0], 20.0, 1.0)
    );
}

#[test]
fn init_sweep_runs_with_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("sw.yaml");
    let o = bin(&[
        "init",
        "--sweep",
        "--gyro",
        "GVK-6",
        "--out",
        f.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = dir.path().join("out");
    let o = Command::new(BIN)
        .arg("sweep")
        .arg(&f)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let lines = fs::read_to_string(out.join("results.jsonl")).unwrap();
    // Two specs: gain_margin_db [6, 10].
    assert_eq!(lines.lines().count(), 2, "{lines}");
    // The sweep file is not a spec, and says so.
    let o = Command::new(BIN).arg(&f).output().unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o.stderr).contains("this is a sweep file"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn init_refuses_to_replace_a_file_and_unknown_gyros() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("mine.yaml");
    fs::write(&f, "edited by hand\n").unwrap();
    let o = bin(&["init", "--out", f.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o.stderr).contains("already exists"),
        "{}",
        text(&o.stderr)
    );
    assert_eq!(fs::read_to_string(&f).unwrap(), "edited by hand\n");

    let o = bin(&["init", "--gyro", "XYZ-1"]);
    assert_eq!(o.status.code(), Some(1));
    let e = text(&o.stderr);
    assert!(o.stdout.is_empty());
    for n in catalog::names() {
        assert!(e.contains(n), "{e}");
    }
}

#[test]
fn init_out_names_the_spec_after_its_file() {
    let dir = tempfile::tempdir().unwrap();
    for (file, want) in [
        ("my.yaml", "my"),
        ("my spec.yml", "my_spec"),
        ("x.y.yaml", "x.y"),
        ("ünï.yaml", "n_"),
        ("---.yaml", "mg4"),
    ] {
        let f = dir.path().join(file);
        let o = bin(&["init", "--gyro", "MG-4", "--out", f.to_str().unwrap()]);
        assert!(o.status.success(), "{file}: {}", text(&o.stderr));
        let s = parse_spec(file, &fs::read_to_string(&f).unwrap()).unwrap();
        assert_eq!(s.name, want, "{file}");
        assert!(
            text(&o.stdout).contains(&format!("results/{want}/")),
            "{}",
            text(&o.stdout)
        );
    }
    let f = dir.path().join("grid.yaml");
    let o = bin(&["init", "--sweep", "--out", f.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(fs::read_to_string(&f).unwrap().contains("\nname: grid "));
}

/// The inline gyro of `init --gyro-a ...`: every parameter exactly as given.
fn inline_args(extra: &[&str]) -> Vec<String> {
    let mut v: Vec<String> = [
        "init",
        "--gyro-name",
        "my-dtg",
        "--gyro-a",
        "5.123456789e-7",
        "--gyro-h",
        "1.5e-3",
        "--gyro-angle-sensor-gain",
        "6",
        "--gyro-torquer-gain",
        "0.013",
        "--gyro-amplifier-gain",
        "4",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    v.extend(extra.iter().map(|s| s.to_string()));
    v
}

#[test]
fn init_writes_an_inline_gyro_from_flags_or_a_file() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("own.yaml");
    let args = inline_args(&["--gyro-rate-range-dps", "150", "--out", f.to_str().unwrap()]);
    let o = Command::new(BIN).args(&args).output().unwrap();
    assert!(o.status.success(), "{}", text(&o.stderr));
    let written = fs::read_to_string(&f).unwrap();
    let s = parse_spec("own.yaml", &written).unwrap_or_else(|e| panic!("{e}\n{written}"));
    let want = dtg_synth::model::Gyro {
        name: "my-dtg".into(),
        a: 5.123456789e-7,
        h: 1.5e-3,
        angle_sensor_gain: 6.0,
        torquer_gain: 0.013,
        amplifier_gain: 4.0,
        rate_range_dps: Some(150.0),
    };
    assert_eq!(s.gyro, want);
    assert_eq!(s.name, "own");
    assert_eq!(s.search, SearchBounds::default_for(&want));
    // It synthesizes: exit 0 or 2, never 1.
    let o = Command::new(BIN)
        .arg(&f)
        .arg("--out")
        .arg(dir.path().join("out"))
        .output()
        .unwrap();
    assert!(
        matches!(o.status.code(), Some(0 | 2)),
        "{:?} {}",
        o.status,
        text(&o.stderr)
    );
    // --gyro-file reads that spec's gyro (or a bare gyro table) into a sweep that runs.
    let table = dir.path().join("gyro.yaml");
    fs::write(
        &table,
        "name: my-dtg\nA: 5.123456789e-7\nH: 1.5e-3\nangle_sensor_gain: 6\n\
         torquer_gain: 0.013\namplifier_gain: 4\nrate_range_dps: 150\n",
    )
    .unwrap();
    for src in [&f, &table] {
        let again = dir.path().join("again.yaml");
        let _ = fs::remove_file(&again);
        let o = bin(&[
            "init",
            "--gyro-file",
            src.to_str().unwrap(),
            "--out",
            again.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        let g = parse_spec("again.yaml", &fs::read_to_string(&again).unwrap())
            .unwrap()
            .gyro;
        assert_eq!(g, want);
    }
    let sw = dir.path().join("own_sweep.yaml");
    let o = bin(&[
        "init",
        "--sweep",
        "--gyro-file",
        table.to_str().unwrap(),
        "--out",
        sw.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let o = Command::new(BIN)
        .arg("sweep")
        .arg(&sw)
        .arg("--out")
        .arg(dir.path().join("sw"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let lines = fs::read_to_string(dir.path().join("sw/results.jsonl")).unwrap();
    assert_eq!(lines.lines().count(), 2);
    assert!(lines.contains("\"my-dtg\""), "{lines}");
}

#[test]
fn init_refuses_bad_inline_gyros_naming_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    for (flag, value) in [
        ("--gyro-a", "-5e-7"),
        ("--gyro-h", "inf"),
        ("--gyro-torquer-gain", "0"),
        ("--gyro-amplifier-gain", "1e30"),
        ("--gyro-rate-range-dps", "NaN"),
        ("--gyro-name", "a\nb"),
    ] {
        let mut args = inline_args(&[]);
        match args.iter().position(|a| a == flag) {
            Some(i) => args[i + 1] = value.to_string(),
            None => args.extend([flag.to_string(), value.to_string()]),
        }
        let out = dir.path().join("x.yaml");
        args.extend(["--out".to_string(), out.to_str().unwrap().to_string()]);
        let o = Command::new(BIN).args(&args).output().unwrap();
        let e = text(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{flag} {value}: {e}");
        assert!(e.starts_with(&format!("error: {flag}: ")), "{flag}: {e}");
        assert!(!out.exists(), "{flag}: a file was written");
    }
    // An incomplete inline gyro, or one beside --gyro: usage errors.
    for args in [
        vec!["init", "--gyro-a", "5e-7", "--gyro-h", "1e-3"],
        vec!["init", "--gyro", "MG-4", "--gyro-a", "5e-7"],
    ] {
        let o = bin(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        assert!(o.stdout.is_empty());
    }
    let bad = dir.path().join("bad.yaml");
    fs::write(&bad, "name: g\nA: 1.0e-6\nH: -1\n").unwrap();
    let o = bin(&["init", "--gyro-file", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o.stderr).contains("bad.yaml:3: field `H`"),
        "{}",
        text(&o.stderr)
    );
}
