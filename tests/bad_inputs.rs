//! Catalogue of bad inputs through the binary: for `dtg-synth SPEC.yaml` and
//! `dtg-synth verify FILE`, each hostile input with the exit status it must give (1: input
//! error, 2: requirement not met) and what its message must say (file, line, field and the
//! reason). After every failure, nothing is left behind: the output folder has no
//! design.yaml, report or temporary file (the folder is exactly as before the run).

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

/// A spec that synthesizes in a fraction of a second (every search bound touches).
const QUICK_SPEC: &str = "\
name: quick
gyro: MG-4
requirements: {bandwidth_hz: 20, cross_error_pct: 10}
search: {K: [0.312, 0.312], T1: [0.015, 0.015], T2: [0.001, 0.001]}
";

const DESIGN: &str = "\
name: d
gyro: MG-4
loop: {K: 0.312, T1: 0.015, T2: 0.001}
";

#[derive(Clone, Copy, Debug, PartialEq)]
enum Cmd {
    /// `dtg-synth FILE --out OUT`
    Synth,
    /// `dtg-synth verify FILE`
    Verify,
}

/// What the input path is.
#[derive(Clone, Copy, Debug)]
enum Input {
    Text(&'static str),
    Bytes(&'static [u8]),
    Missing,
    Directory,
}

/// Where `--out` points (synthesis only).
#[derive(Clone, Copy, Debug)]
enum Out {
    /// A fresh folder that does not exist yet.
    Fresh,
    /// A folder under a regular file.
    UnderRegularFile,
    /// A regular file.
    RegularFile,
    /// An existing folder in which `design.yaml` is a directory (the rename must fail).
    DesignIsDirectory,
}

struct Case {
    name: &'static str,
    cmd: Cmd,
    input: Input,
    out: Out,
    code: i32,
    /// Substrings of stderr (of stdout when `code` is 2).
    says: &'static [&'static str],
}

const fn case(
    name: &'static str,
    cmd: Cmd,
    text: &'static str,
    code: i32,
    says: &'static [&'static str],
) -> Case {
    Case {
        name,
        cmd,
        input: Input::Text(text),
        out: Out::Fresh,
        code,
        says,
    }
}

use Cmd::{Synth, Verify};

fn catalogue() -> Vec<Case> {
    vec![
        // ------------------------------------------------------------ malformed YAML
        case(
            "unclosed flow sequence",
            Synth,
            "name: a\ngyro: [MG-4\n",
            1,
            &["t.yaml:", "did not find expected ',' or ']'"],
        ),
        case(
            "unclosed flow mapping",
            Verify,
            "name: d\ngyro: MG-4\nloop: {K: 0.3, T1: 0.015\n",
            1,
            &["t.yaml:", "did not find expected ',' or '}'"],
        ),
        case(
            "tab indentation",
            Verify,
            "name: d\ngyro: MG-4\nloop:\n\tK: 0.3\n",
            1,
            &["t.yaml:4: found character that cannot start any token", "(a tab in the indentation: YAML indents with spaces only)"],
        ),
        case(
            "duplicate key",
            Synth,
            "name: a\ngyro: MG-4\nname: b\n",
            1,
            &["t.yaml:3:", "duplicate entry with key \"name\""],
        ),
        case("empty file", Verify, "", 1, &["t.yaml: empty file"]),
        case(
            "top level is a list",
            Synth,
            "- name: a\n- gyro: MG-4\n",
            1,
            &["t.yaml:1:", "the top level must be a mapping"],
        ),
        Case {
            name: "not UTF-8",
            cmd: Verify,
            input: Input::Bytes(b"name: d\ngyro: MG-4\nloop: {K: \xff}\n"),
            out: Out::Fresh,
            code: 1,
            says: &["t.yaml: not UTF-8 text (invalid byte at offset 29)"],
        },
        // ------------------------------------------------------------ wrong types
        case(
            "quoted number",
            Verify,
            "name: d\ngyro: MG-4\nloop: {K: \"0.3\", T1: 0.015, T2: 0.001}\n",
            1,
            &["t.yaml:3: field `loop.K`: expected a number, found the string \"0.3\" (remove the quotes)"],
        ),
        case(
            "loop is a list",
            Verify,
            "name: d\ngyro: MG-4\nloop: [0.3, 0.015, 0.001]\n",
            1,
            &["t.yaml:3: field `loop`: expected a mapping with keys K, T1, T2, found a list of 3 items"],
        ),
        case(
            "search bound is a number",
            Synth,
            "name: a\ngyro: MG-4\nsearch:\n  K: 5\n",
            1,
            &["t.yaml:4: field `search.K`: expected a list [min, max] of 2 numbers, found a number (5)"],
        ),
        case(
            "requirement is a boolean",
            Synth,
            "name: a\ngyro: MG-4\nrequirements:\n  bandwidth_hz: true\n",
            1,
            &["t.yaml:4: field `requirements.bandwidth_hz`: expected a number, found a boolean (true)"],
        ),
        case(
            "objective is a number",
            Synth,
            "name: a\ngyro: MG-4\nobjective: 3\n",
            1,
            &["t.yaml:3: field `objective`: expected one of min_cross_error, max_phase_margin, min_gain"],
        ),
        case(
            "compensator coefficients are a string",
            Verify,
            "name: d\ngyro: MG-4\nloop: {K: 0.312, T1: 0.015, T2: 0.001}\ncompensator: {num: abc, den: [1, 1]}\n",
            1,
            &["t.yaml:4: field `compensator.num`: expected a list of coefficients"],
        ),
        // ------------------------------------------------------------ unknown keys
        case(
            "unknown top-level key",
            Synth,
            "name: a\ngyro: MG-4\nrequirement:\n  bandwidth_hz: 20\n",
            1,
            &["t.yaml:3: field `requirement`: unknown key (expected one of name, gyro, requirements"],
        ),
        case(
            "wrong case of a loop key",
            Verify,
            "name: d\ngyro: MG-4\nloop: {k: 0.312, T1: 0.015, T2: 0.001}\n",
            1,
            &["t.yaml:3: field `loop.k`: unknown key", "did you mean `K`?"],
        ),
        case(
            "unknown gyro key",
            Synth,
            "name: a\ngyro:\n  A: 5.0e-7\n  H: 1.5e-3\n  B: 1\n",
            1,
            &["t.yaml:5: field `gyro.B`: unknown key"],
        ),
        // ------------------------------------------------------------ negative or zero
        case(
            "negative loop gain",
            Verify,
            "name: d\ngyro: MG-4\nloop: {K: -0.312, T1: 0.015, T2: 0.001}\n",
            1,
            &["t.yaml:3: field `loop.K`: must be > 0, found -0.312"],
        ),
        case(
            "zero inertia",
            Verify,
            "name: d\ngyro: {A: 0, H: 1.5e-3, angle_sensor_gain: 6, torquer_gain: 1.3e-2, amplifier_gain: 4}\nloop: {K: 0.312, T1: 0.015, T2: 0.001}\n",
            1,
            &["t.yaml:2: field `gyro.A`: must be > 0, found 0"],
        ),
        case(
            "zero search bound",
            Synth,
            "name: a\ngyro: MG-4\nsearch:\n  T2: [0, 1.0e-3]\n",
            1,
            &["t.yaml:4: field `search.T2`: min must be > 0, found 0"],
        ),
        case(
            "negative peak",
            Synth,
            "name: a\ngyro: MG-4\nrequirements: {peak_db: -1}\n",
            1,
            &["t.yaml:3: field `requirements.peak_db`: must be >= 0, found -1"],
        ),
        // ------------------------------------------------------------ NaN / inf
        case(
            ".nan time constant",
            Verify,
            "name: d\ngyro: MG-4\nloop:\n  K: 0.312\n  T1: .nan\n  T2: 0.001\n",
            1,
            &["t.yaml:5: field `loop.T1`: must be a finite number, found NaN"],
        ),
        case(
            ".inf momentum",
            Verify,
            "name: d\ngyro: {A: 5.0e-7, H: .inf, angle_sensor_gain: 6, torquer_gain: 1.3e-2, amplifier_gain: 4}\nloop: {K: 0.312, T1: 0.015, T2: 0.001}\n",
            1,
            &["t.yaml:2: field `gyro.H`: must be a finite number, found inf"],
        ),
        case(
            "-.inf requirement",
            Synth,
            "name: a\ngyro: MG-4\nrequirements:\n  cross_error_pct: -.inf\n",
            1,
            &["t.yaml:4: field `requirements.cross_error_pct`: must be a finite number, found -inf"],
        ),
        case(
            ".nan search bound",
            Synth,
            "name: a\ngyro: MG-4\nsearch: {K: [.nan, 1]}\n",
            1,
            &["t.yaml:3: field `search.K`: min (element 1): must be a finite number, found NaN"],
        ),
        case(
            "overflowing literal",
            Verify,
            "name: d\ngyro: MG-4\nloop: {K: 1e400, T1: 0.015, T2: 0.001}\n",
            1,
            &["t.yaml:3: field `loop.K`: must be a finite number, found \"1e400\""],
        ),
        // ------------------------------------------------------------ absurd but finite
        case(
            "time constants of 1e300 s",
            Verify,
            "name: d\ngyro: MG-4\nloop: {K: 0.3, T1: 1e300, T2: 1e300}\n",
            1,
            &["t.yaml:3: field `loop.T1`: must be in [1e-9, 1000] s (the plausible range), found 1e300"],
        ),
        case(
            "tiny loop gain",
            Verify,
            "name: d\ngyro: MG-4\nloop: {K: 1e-300, T1: 0.015, T2: 0.001}\n",
            1,
            &["t.yaml:3: field `loop.K`: must be in [1e-9, 1e9] N·m/rad (the plausible range), found 1e-300"],
        ),
        case(
            "rotor inertia of a flywheel",
            Synth,
            "name: a\ngyro:\n  A: 1.0e3\n  H: 1.5e-3\n  angle_sensor_gain: 6\n  torquer_gain: 1.3e-2\n  amplifier_gain: 4\n",
            1,
            &["t.yaml:3: field `gyro.A`: must be in [1e-12, 1] N·m·s² (the plausible range), found 1000"],
        ),
        case(
            "catalog loop gain out of range",
            Synth,
            "name: a\ngyro: {A: 5.0e-7, H: 1.5e-3, angle_sensor_gain: 1e-9, torquer_gain: 1e-9, amplifier_gain: 1}\n",
            1,
            &["t.yaml:2: field `gyro.amplifier_gain`: the catalog loop gain K_as·K_amp·K_tq", "must be in [1e-8, 1e8] N·m/rad"],
        ),
        case(
            "bandwidth of a terahertz",
            Synth,
            "name: a\ngyro: MG-4\nrequirements: {bandwidth_hz: 1.0e12}\n",
            1,
            &["t.yaml:3: field `requirements.bandwidth_hz`: must be in [1e-6, 1e7] Hz (the plausible range), found 1e12"],
        ),
        case(
            "search bound of 1e30 N·m/rad",
            Synth,
            "name: a\ngyro: MG-4\nsearch: {K: [0.1, 1.0e30]}\n",
            1,
            &["t.yaml:3: field `search.K`: max must be in [1e-9, 1e9] N·m/rad (the plausible range), found 1e30"],
        ),
        case(
            "compensator coefficient of 1e200",
            Verify,
            "name: d\ngyro: MG-4\nloop: {K: 0.312, T1: 0.015, T2: 0.001}\ncompensator:\n  num: [1.0e200, 0]\n  den: [1.0e-4, 1]\n",
            1,
            &["t.yaml:5: field `compensator.num`: element 1: a nonzero coefficient must be in [1e-100, 1e100] in magnitude, found 1e200"],
        ),
        // ------------------------------------------------------------ min > max
        case(
            "search min > max",
            Synth,
            "name: a\ngyro: MG-4\nsearch:\n  K: [6.0, 0.03]\n",
            1,
            &["t.yaml:4: field `search.K`: min 6 > max 0.03"],
        ),
        case(
            "empty cross-error band",
            Synth,
            "name: a\ngyro: MG-4\nrequirements:\n  cross_error_pct: 5\n  cross_error_band_hz: [20, 0.1]\n",
            1,
            &["t.yaml:5: field `requirements.cross_error_band_hz`: empty band: lo 20 >= hi 0.1"],
        ),
        case(
            "empty compensator band",
            Synth,
            "name: a\ngyro: MG-4\ncompensator: {band_hz: [5, 2]}\n",
            1,
            &["t.yaml:3: field `compensator.band_hz`: empty band: lo 5 >= hi 2"],
        ),
        // ------------------------------------------------------------ impossible combinations
        case(
            "cross-error frequency outside its band",
            Synth,
            "name: a\ngyro: MG-4\nrequirements:\n  cross_error_pct: 5\n  cross_error_at_hz: 30\n  cross_error_band_hz: [0.1, 20]\n",
            1,
            &["t.yaml:5: field `requirements.cross_error_at_hz`: 30 Hz contradicts cross_error_band_hz [0.1, 20]"],
        ),
        case(
            "sample rate below Nyquist of the band",
            Synth,
            "name: a\ngyro: MG-4\ncompensator:\n  band_hz: [0, 20]\n  sample_rate_hz: 30\n",
            1,
            &["t.yaml:5: field `compensator.sample_rate_hz`: 30 Hz must exceed twice the upper edge of band_hz"],
        ),
        case(
            "phase margin of 180 degrees",
            Synth,
            "name: a\ngyro: MG-4\nrequirements: {phase_margin_deg: 180}\n",
            1,
            &["t.yaml:3: field `requirements.phase_margin_deg`: must be in [0, 180) deg, found 180"],
        ),
        case(
            "tolerance of 50 %",
            Synth,
            "name: a\ngyro: MG-4\ntolerances: {A_pct: 50}\n",
            1,
            &["t.yaml:3: field `tolerances.A_pct`: must be in [0, 50) percent, found 50"],
        ),
        case(
            "requirements no loop can meet: infeasible, exit 2",
            Synth,
            "name: hopeless\ngyro: MG-4\nrequirements: {bandwidth_hz: 1.0e6, phase_margin_deg: 80}\nsearch: {K: [0.312, 0.312], T1: [0.015, 0.015], T2: [0.001, 0.001]}\n",
            2,
            &["hopeless: INFEASIBLE", "bandwidth_hz [Hz]", "FAIL"],
        ),
        case(
            "design that misses its requirement: exit 2",
            Verify,
            "name: d\ngyro: MG-4\nloop: {K: 0.312, T1: 0.015, T2: 0.001}\nrequirements: {cross_error_pct: 1}\n",
            2,
            &["cross_error_pct     max       1.0000       7.4129 %     FAIL", "status: NOT MET (cross_error_pct)"],
        ),
        // ------------------------------------------------------------ wrong kind of file
        case(
            "a spec given to verify",
            Verify,
            QUICK_SPEC,
            1,
            &["t.yaml: not a design file (no top-level `loop:`)"],
        ),
        case(
            "a design given as a spec",
            Synth,
            DESIGN,
            1,
            &["t.yaml:3: field `loop`: unknown key"],
        ),
        case(
            "spec name that escapes the results folder",
            Synth,
            "name: ../x\ngyro: MG-4\n",
            1,
            &["t.yaml:1: field `name`: invalid name \"../x\""],
        ),
        // ------------------------------------------------------------ missing files, folders
        Case {
            name: "missing spec",
            cmd: Synth,
            input: Input::Missing,
            out: Out::Fresh,
            code: 1,
            says: &["t.yaml: file not found"],
        },
        Case {
            name: "missing design",
            cmd: Verify,
            input: Input::Missing,
            out: Out::Fresh,
            code: 1,
            says: &["t.yaml: file not found"],
        },
        Case {
            name: "spec is a directory",
            cmd: Synth,
            input: Input::Directory,
            out: Out::Fresh,
            code: 1,
            says: &["t.yaml: is a directory, expected a YAML file"],
        },
        Case {
            name: "design is a directory",
            cmd: Verify,
            input: Input::Directory,
            out: Out::Fresh,
            code: 1,
            says: &["t.yaml: is a directory, expected a YAML file"],
        },
        // ------------------------------------------------------------ output folder
        Case {
            name: "output folder under a regular file",
            cmd: Synth,
            input: Input::Text(QUICK_SPEC),
            out: Out::UnderRegularFile,
            code: 1,
            says: &["plain-file/out: cannot write output:"],
        },
        Case {
            name: "output folder is a regular file",
            cmd: Synth,
            input: Input::Text(QUICK_SPEC),
            out: Out::RegularFile,
            code: 1,
            says: &["plain-file: cannot write output:"],
        },
        Case {
            name: "design.yaml in the output folder is a directory",
            cmd: Synth,
            input: Input::Text(QUICK_SPEC),
            out: Out::DesignIsDirectory,
            code: 1,
            says: &["out/design.yaml: cannot write output:"],
        },
    ]
}

/// Every entry of a folder, recursively (relative paths, sorted).
fn tree(dir: &Path) -> Vec<String> {
    let mut v = Vec::new();
    fn walk(root: &Path, d: &Path, v: &mut Vec<String>) {
        let Ok(rd) = fs::read_dir(d) else { return };
        for e in rd.flatten() {
            let p = e.path();
            v.push(p.strip_prefix(root).unwrap().display().to_string());
            if p.is_dir() {
                walk(root, &p, v);
            }
        }
    }
    walk(dir, dir, &mut v);
    v.sort();
    v
}

/// Run one case in a fresh folder; return a description of what is wrong, if anything.
fn run_case(c: &Case) -> Result<(), String> {
    let tmp = tempfile::tempdir().map_err(|e| e.to_string())?;
    let root = tmp.path();
    let input = root.join("t.yaml");
    match c.input {
        Input::Text(t) => fs::write(&input, t).map_err(|e| e.to_string())?,
        Input::Bytes(b) => fs::write(&input, b).map_err(|e| e.to_string())?,
        Input::Missing => {}
        Input::Directory => fs::create_dir(&input).map_err(|e| e.to_string())?,
    }
    let out: PathBuf = match c.out {
        Out::Fresh => root.join("out"),
        Out::UnderRegularFile => {
            fs::write(root.join("plain-file"), "x").map_err(|e| e.to_string())?;
            root.join("plain-file").join("out")
        }
        Out::RegularFile => {
            fs::write(root.join("plain-file"), "x").map_err(|e| e.to_string())?;
            root.join("plain-file")
        }
        Out::DesignIsDirectory => {
            fs::create_dir_all(root.join("out/design.yaml")).map_err(|e| e.to_string())?;
            root.join("out")
        }
    };
    let before = tree(root);
    let mut cmd = Command::new(BIN);
    // The default output folder is relative (results/<name>): run where it is harmless.
    cmd.current_dir(root);
    match c.cmd {
        Cmd::Synth => cmd.arg(&input).arg("--out").arg(&out),
        Cmd::Verify => cmd.arg("verify").arg(&input),
    };
    let o: Output = cmd.output().map_err(|e| e.to_string())?;
    let (stdout, stderr) = (
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    );
    let code = o.status.code();
    if code != Some(c.code) {
        return Err(format!(
            "exit status {code:?}, expected {}\nstdout:\n{stdout}\nstderr:\n{stderr}",
            c.code
        ));
    }
    let (stream, text) = if c.code == 1 {
        ("stderr", &stderr)
    } else {
        ("stdout", &stdout)
    };
    for s in c.says {
        if !text.contains(s) {
            return Err(format!("{stream} lacks {s:?}:\n{text}"));
        }
    }
    if c.code == 1 {
        if !stderr.starts_with("error: ") {
            return Err(format!("stderr does not start with `error: `:\n{stderr}"));
        }
        if stderr.contains("panicked") || stderr.contains("RUST_BACKTRACE") {
            return Err(format!("a panic:\n{stderr}"));
        }
        // Nothing written: the folder is exactly as before (no design.yaml, report.md,
        // temporary file, or output folder).
        let after = tree(root);
        if after != before {
            return Err(format!(
                "files left behind: before {before:?}, after {after:?}"
            ));
        }
    } else if c.cmd == Cmd::Synth {
        // Not met is not a failure to write: both files are there, complete.
        let design = fs::read_to_string(out.join("design.yaml")).map_err(|e| e.to_string())?;
        if !design.contains("status: infeasible") {
            return Err(format!("design.yaml lacks `status: infeasible`:\n{design}"));
        }
        if !out.join("report.md").is_file() {
            return Err("report.md missing".into());
        }
        let names = tree(&out);
        if names.iter().any(|n| n.starts_with('.')) {
            return Err(format!("temporary file left: {names:?}"));
        }
    }
    Ok(())
}

#[test]
fn catalogue_of_bad_inputs() {
    let cases = catalogue();
    assert!(cases.len() >= 30, "{} cases", cases.len());
    for cmd in [Synth, Verify] {
        assert!(
            cases.iter().filter(|c| c.cmd == cmd).count() >= 10,
            "both commands are exercised"
        );
    }
    let failures: Vec<String> = cases
        .iter()
        .filter_map(|c| run_case(c).err().map(|e| format!("[{}] {e}", c.name)))
        .collect();
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n\n")
    );
}

#[test]
fn usage_errors_exit_1() {
    for args in [&[][..], &["--no-such-flag"][..], &["verify"][..]] {
        let o = Command::new(BIN).args(args).output().unwrap();
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        assert!(
            String::from_utf8_lossy(&o.stderr).contains("error"),
            "{args:?}"
        );
    }
}

/// A run that fails to write leaves no temporary file, and the design.yaml it renamed into
/// place before the failure is complete.
#[test]
fn failed_write_keeps_earlier_outputs() {
    let tmp = tempfile::tempdir().unwrap();
    let spec = tmp.path().join("quick.yaml");
    fs::write(&spec, QUICK_SPEC).unwrap();
    let out = tmp.path().join("out");
    let ok = Command::new(BIN)
        .arg(&spec)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(ok.status.code(), Some(0), "{ok:?}");
    let design = fs::read(out.join("design.yaml")).unwrap();
    // report.md is replaced by a directory: writing it must fail, after design.yaml was
    // renamed into place (complete), and leave no temporary file.
    fs::remove_file(out.join("report.md")).unwrap();
    fs::create_dir(out.join("report.md")).unwrap();
    let o = Command::new(BIN)
        .arg(&spec)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{o:?}");
    assert!(String::from_utf8_lossy(&o.stderr).contains("report.md: cannot write output"));
    assert_eq!(fs::read(out.join("design.yaml")).unwrap(), design);
    let names = tree(&out);
    assert!(names.contains(&"report.md".to_string()), "{names:?}");
    assert!(
        !names.iter().any(|n| n.starts_with('.')),
        "temporary file left: {names:?}"
    );
}
