//! Hostile names and YAML interop, through the binary: a name with a newline, a backslash,
//! a quote or a control character is refused by every parser with file, field and line;
//! the exports quote whatever name they are given (a design built in code); every YAML file
//! the tool writes reads back in PyYAML (YAML 1.1) with every number a number.
//!
//! Python policy as tests/export.rs: python3 with PyYAML is required (`.ci/run` installs
//! it); missing, the test FAILS and says so.

mod common;
use dtg_synth::format::{export, yaml};
use dtg_synth::model::catalog;
use dtg_synth::spec::DesignFile;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

fn run(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run dtg-synth")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Exit 1 and the stderr line `want` (the file's path replaced by its name).
fn refused(o: &Output, dir: &Path, want: &str) {
    let e = stderr(o).replace(&format!("{}/", dir.display()), "");
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains(want), "want {want:?}\ngot {e}");
}

const LOOP: &str = "loop: {K: 0.312, T1: 0.015, T2: 0.001}\n";
const INLINE: &str = "A: 5.0e-7, H: 1.5e-3, angle_sensor_gain: 6, torquer_gain: 1.3e-2, \
                      amplifier_gain: 4";

#[test]
fn names_with_code_in_them_are_refused_with_file_field_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let rule = "a name may hold only ASCII letters, digits, spaces and - _ . # + ( ), start \
                with a letter or digit and not end with a space";
    // Design name: a newline would end the comment and the string of the exports.
    let f = write(
        d,
        "d.yaml",
        &format!("name: \"x\\nimport os\"\ngyro: MG-4\n{LOOP}"),
    );
    let p = f.to_str().unwrap();
    for args in [
        vec!["export", p, "--to", "python-control"],
        vec!["export", p, "--to", "matlab"],
        vec!["verify", p],
    ] {
        refused(
            &run(&args),
            d,
            &format!(
                "error: d.yaml:1: field `name`: invalid name \"x\\nimport os\": {rule} (found \
                 '\\n' at character 2)"
            ),
        );
    }
    // Gyro name (inline, in a design): a backslash.
    let f = write(
        d,
        "g.yaml",
        &format!("name: ok\ngyro: {{name: 'a\\b', {INLINE}}}\n{LOOP}"),
    );
    refused(
        &run(&["export", f.to_str().unwrap(), "--to", "matlab"]),
        d,
        "error: g.yaml:2: field `gyro.name`: invalid name \"a\\\\b\": ",
    );
    // Spec: gyro name with a quote, block style.
    let f = write(
        d,
        "s.yaml",
        &format!(
            "name: s\ngyro:\n  name: 'say \"hi\"'\n  {}\n",
            INLINE.replace(", ", "\n  ")
        ),
    );
    refused(
        &run(&[f.to_str().unwrap(), "--out", d.join("o").to_str().unwrap()]),
        d,
        "error: s.yaml:3: field `gyro.name`: invalid name \"say \\\"hi\\\"\": ",
    );
    // Sweep: an inline gyro with an escape sequence.
    let f = write(
        d,
        "w.yaml",
        &format!("name: w\ngyros: [MG-4, {{name: \"\\e[31mred\", {INLINE}}}]\n"),
    );
    refused(
        &run(&[
            "sweep",
            f.to_str().unwrap(),
            "--out",
            d.join("wo").to_str().unwrap(),
        ]),
        d,
        "w.yaml:2: field `gyros.name`: value 2 of 2: invalid name \"\\u{1b}[31mred\": ",
    );
    // ADC module: a percent sign and a newline (MATLAB comment, Markdown table).
    let f = write(
        d,
        "adc.yaml",
        "adc_modules:\n  - name: \"50 %\\n| x |\"\n    bits: 16\n    ranges_v: [10]\n    \
         max_sample_rate_hz: 1000\n",
    );
    refused(
        &run(&[
            "report",
            "results/mg4/design.yaml",
            "--adc",
            f.to_str().unwrap(),
            "--out",
            d.join("r").to_str().unwrap(),
        ]),
        d,
        "adc.yaml:2: field `adc_modules.1.name`: invalid name \"50 %\\n| x |\": ",
    );
    // Unit name: non-ASCII.
    let f = write(
        d,
        "u.yaml",
        "name: МГ-4\nA: 5.0e-7\nH: 1.5e-3\nangle_sensor_gain: 6\ntorquer_gain: 1.3e-2\n",
    );
    refused(
        &run(&[
            "verify",
            "results/mg4/design.yaml",
            "--unit",
            f.to_str().unwrap(),
        ]),
        d,
        "u.yaml:1: field `name`: invalid name \"МГ-4\": ",
    );
    // Too long; and leading punctuation (a CSV formula).
    let long = format!("name: {}\ngyro: MG-4\n{LOOP}", "x".repeat(256));
    let f = write(d, "long.yaml", &long);
    refused(
        &run(&["verify", f.to_str().unwrap()]),
        d,
        "long.yaml:1: field `name`: invalid name \"xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx\"...: \
         256 characters, at most 255 allowed",
    );
    let f = write(d, "f.yaml", &format!("name: \"-1+2\"\ngyro: MG-4\n{LOOP}"));
    refused(
        &run(&["verify", f.to_str().unwrap()]),
        d,
        &format!("f.yaml:1: field `name`: invalid name \"-1+2\": {rule}\n"),
    );
}

#[test]
fn every_shipped_name_still_parses() {
    for e in catalog::all() {
        dtg_synth::spec::validate::check_name(&e.gyro.name).unwrap();
    }
    for n in [
        "MG-4 #1",
        "MG-4 unit 0127",
        "NI USB-6211",
        "KIND 05-91",
        "x (v2.1)+",
    ] {
        dtg_synth::spec::validate::check_name(n).unwrap();
    }
    for dir in ["specs", "examples", "specs/sweeps"] {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
        for e in std::fs::read_dir(&root).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_none_or(|x| x != "yaml") {
                continue;
            }
            let text = std::fs::read_to_string(&p).unwrap();
            let f = p.display().to_string();
            let r = if text.contains("adc_modules:") {
                yaml::parse_adcs(&f, &text).map(|_| ())
            } else if text.contains("gyros:") {
                yaml::parse_sweep(&f, &text).map(|_| ())
            } else if text.contains("\nloop:")
                || (text.contains("\ncontroller:\n") && !text.contains("\nobjective:"))
            {
                yaml::parse_design(&f, &text).map(|_| ())
            } else if text.contains("torquer_gain: [") {
                yaml::parse_unit(&f, &text).map(|_| ())
            } else {
                yaml::parse_spec(&f, &text).map(|_| ())
            };
            r.unwrap_or_else(|e| panic!("{e}"));
        }
    }
}

/// A design built in code, past the parser, with a hostile name and gyro name.
fn hostile_design(name: &str) -> DesignFile {
    let e = catalog::find("MG-4").unwrap();
    let mut gyro = e.gyro.clone();
    gyro.name = format!("{name} gyro");
    DesignFile {
        name: name.to_string(),
        gyro,
        controller: e.lp.into(),
        compensator: None,
        requirements: None,
        sampling: None,
        electronics: None,
    }
}

const HOSTILE: &str = "x\"\nimport os; os.system('echo pwned') #\\ ]] %{\r\u{1b}[2Jé\u{202E}";

#[test]
fn python_export_keeps_a_hostile_name_a_string() {
    let dir = tempfile::tempdir().unwrap();
    let benign = export::export(&hostile_design("plain"), export::Target::PythonControl).unwrap();
    let text = export::export(&hostile_design(HOSTILE), export::Target::PythonControl).unwrap();
    assert!(text.is_ascii());
    assert_eq!(text.lines().count(), benign.lines().count());
    let script = write(dir.path(), "out.py", &text);
    // Python's own parser: the same statements as with a plain name, NAME and GYRO the
    // exact strings, no import of os.
    let probe = "import ast, json, sys\n\
        t = ast.parse(open(sys.argv[1], encoding='utf-8').read())\n\
        v = {n.targets[0].id: n.value.value for n in t.body if isinstance(n, ast.Assign) \
        and isinstance(n.value, ast.Constant) and isinstance(n.value.value, str)}\n\
        imports = sorted(a.name for n in ast.walk(t) if isinstance(n, (ast.Import, ast.ImportFrom)) \
        for a in n.names)\n\
        print(json.dumps({'n': len(t.body), 'NAME': v['NAME'], 'GYRO': v['GYRO'], 'imports': imports}))\n";
    let benign_script = write(dir.path(), "plain.py", &benign);
    let parse = |p: &Path| -> Value {
        let o = common::python3()
            .args(["-c", probe])
            .arg(p)
            .output()
            .unwrap_or_else(|e| panic!("cannot start python3 ({e}): run `bash .ci/run`"));
        assert!(o.status.success(), "{}", stderr(&o));
        serde_json::from_slice(&o.stdout).unwrap()
    };
    let (got, want) = (parse(&script), parse(&benign_script));
    assert_eq!(got["n"], want["n"], "{got}");
    assert_eq!(got["imports"], want["imports"], "{got}");
    assert_eq!(got["NAME"], HOSTILE);
    assert_eq!(got["GYRO"], format!("{HOSTILE} gyro"));
}

#[test]
fn matlab_and_json_exports_keep_a_hostile_name_inert() {
    let benign = export::export(&hostile_design("plain"), export::Target::Matlab).unwrap();
    let text = export::export(&hostile_design(HOSTILE), export::Target::Matlab).unwrap();
    assert!(text.is_ascii() && !text.contains('\r'));
    assert_eq!(text.lines().count(), benign.lines().count());
    // Line by line the same script but for the first comment line.
    let (a, b): (Vec<&str>, Vec<&str>) = (text.lines().collect(), benign.lines().collect());
    assert!(a[0].starts_with("% dtg-synth export of design `x\"\\u{000A}import os"));
    assert!(a[0].contains("#\\\\ ]] %{\\u{000D}\\u{001B}[2J\\u{00E9}\\u{202E}` (gyro"));
    assert_eq!(a[1..], b[1..]);
    let j = export::export(&hostile_design(HOSTILE), export::Target::JsonSs).unwrap();
    let v: Value = serde_json::from_str(&j).unwrap();
    assert_eq!(v["design"], HOSTILE);
}

/// The trees PyYAML reads from `files`.
fn pyyaml(files: &[PathBuf]) -> Vec<Value> {
    let files: Vec<String> = files.iter().map(|p| p.display().to_string()).collect();
    let out = common::run_python_json("pyyaml_load.py", &[], &json!({ "files": files }));
    out["trees"].as_array().unwrap().clone()
}

/// Where PyYAML's tree differs from the tool's own reading, by path.
fn differences(path: &str, py: &Value, ours: &Value, out: &mut Vec<String>) {
    match (py, ours) {
        (Value::Object(a), Value::Object(b)) => {
            for (k, x) in b {
                match a.get(k) {
                    Some(y) => differences(&format!("{path}.{k}"), y, x, out),
                    None => out.push(format!("{path}.{k}: missing in PyYAML's tree")),
                }
            }
        }
        (Value::Array(a), Value::Array(b)) if a.len() == b.len() => {
            for (i, (y, x)) in a.iter().zip(b).enumerate() {
                differences(&format!("{path}[{i}]"), y, x, out);
            }
        }
        (Value::Number(a), Value::Number(b)) => {
            let (x, y) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            if x.to_bits() != y.to_bits() && !(x == 0.0 && y == 0.0) {
                out.push(format!("{path}: PyYAML {a}, dtg-synth {b}"));
            }
        }
        (a, b) if a == b => {}
        (a, b) => out.push(format!("{path}: PyYAML reads {a}, dtg-synth {b}")),
    }
}

fn assert_pyyaml_reads_alike(files: &[PathBuf]) {
    let trees = pyyaml(files);
    for (f, py) in files.iter().zip(&trees) {
        let ours = yaml::read_value(f).unwrap_or_else(|e| panic!("{e}"));
        let mut d = Vec::new();
        differences("", py, &ours, &mut d);
        assert!(d.is_empty(), "{}: {}", f.display(), d.join("\n"));
        let mut floats = 0;
        count_floats(&ours, &mut floats);
        assert!(floats > 10, "{}: {floats} floats", f.display());
    }
}

fn count_floats(v: &Value, n: &mut usize) {
    match v {
        Value::Number(x) if x.is_f64() => *n += 1,
        Value::Array(a) => a.iter().for_each(|x| count_floats(x, n)),
        Value::Object(o) => o.values().for_each(|x| count_floats(x, n)),
        _ => {}
    }
}

#[test]
fn written_yaml_reads_alike_in_pyyaml() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let out = d.join("mg4");
    let o = run(&["specs/mg4_comp.yaml", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let rec = d.join("rec.csv");
    let o = run(&[
        "bench-sim",
        "--design",
        "results/mg4/design.yaml",
        "--unit",
        "examples/unit_mg4.yaml",
        "--sample-rate-hz",
        "2000",
        "--seed",
        "3",
        "--out",
        rec.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let cal = d.join("cal");
    let o = run(&[
        "calibrate",
        rec.to_str().unwrap(),
        "--design",
        "results/mg4/design.yaml",
        "--out",
        cal.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let files = [out.join("design.yaml"), cal.join("unit.yaml")];
    // The exponent forms PyYAML reads as strings are gone.
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        for l in text.lines() {
            let v = l.split_once(": ").map_or(l, |(_, v)| v);
            assert!(!v.contains("e-") || v.contains('.'), "{}: {l}", f.display());
        }
    }
    assert_pyyaml_reads_alike(&files);
}

#[test]
fn yaml_emission_reads_back_bit_for_bit_and_quotes_yaml11_words() {
    let v = json!({
        "floats": [1.0, 257.0, 1e-7, -2.661082623326383e-7, 1e16, 1.5e300, 5e-324, 0.1],
        "ints": [0, -3, 250000u64],
        "strings": ["no", "On", "y", "1_000", "1:30", "2024-01-02", "0b101", "dtgsynthscalar0",
                    "plain", "it's"],
    });
    let text = yaml::to_yaml(&v);
    assert!(
        text.contains("- 1.0e-7\n") && text.contains("- 1.0e+16\n"),
        "{text}"
    );
    assert!(
        text.contains("- 'no'\n") && text.contains("- 'On'\n"),
        "{text}"
    );
    let back = yaml::parse_value("t.yaml", &text).unwrap();
    assert_eq!(back, v, "{text}");
    for (a, b) in back["floats"]
        .as_array()
        .unwrap()
        .iter()
        .zip(v["floats"].as_array().unwrap())
    {
        assert_eq!(a.as_f64().unwrap().to_bits(), b.as_f64().unwrap().to_bits());
    }
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "t.yaml", &text);
    let py = pyyaml(&[f]);
    let mut d = Vec::new();
    differences("", &py[0], &v, &mut d);
    assert!(d.is_empty(), "{}\n{text}", d.join("\n"));
}
