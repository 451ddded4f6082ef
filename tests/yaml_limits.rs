//! Bounds on the input files, through the binary:
//! non-regular files (a FIFO, `/dev/zero`), files over `MAX_INPUT_BYTES`, nesting deeper
//! than `MAX_NESTING_DEPTH` (flow brackets and block indentation), overlong coefficient
//! lists are refused fast with exit 1 and a message naming the file and the limit, by
//! every command that reads YAML; a leading BOM is accepted (same outputs as without);
//! the integer 2^64 gives a number message naming the field; a lone-CR file keeps its
//! line numbers.
//!
//! Every child runs under `ulimit -v` (so a reader without a bound fails rather than
//! exhausting the machine) and is killed after a deadline (so one that blocks or is
//! quadratic fails rather than hangs).

use dtg_synth::format::yaml::{MAX_INPUT_BYTES, MAX_NESTING_DEPTH};
use std::fs;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

/// Each refusal must come well within this (generous on a loaded 2-core machine).
const FAST: Duration = Duration::from_secs(5);
/// A child still running after this is killed.
const KILL_AFTER: Duration = Duration::from_secs(20);

const DESIGN: &str = "\
name: d
gyro: MG-4
loop: {K: 0.312, T1: 0.015, T2: 0.001}
";

struct Run {
    code: Option<i32>,
    stdout: String,
    stderr: String,
    took: Duration,
}

/// `dtg-synth ARGS` in `dir`, with at most 2 GB of address space, killed after
/// [`KILL_AFTER`].
fn run(dir: &Path, args: &[&str]) -> Run {
    let mut script = format!("ulimit -v 2000000; exec '{BIN}'");
    for a in args {
        script.push_str(&format!(" '{a}'"));
    }
    let start = Instant::now();
    let mut child = Command::new("sh")
        .arg("-c")
        .arg(&script)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn dtg-synth");
    loop {
        if child.try_wait().expect("wait").is_some() {
            break;
        }
        if start.elapsed() > KILL_AFTER {
            let _ = child.kill();
            break;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    let out = child.wait_with_output().expect("output");
    Run {
        code: out.status.code(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        took: start.elapsed(),
    }
}

/// Exit 1, fast, and stderr says every phrase.
fn refused(r: &Run, what: &str, says: &[&str]) {
    assert!(
        r.took < FAST,
        "{what}: took {:?} (stderr: {})",
        r.took,
        r.stderr
    );
    assert_eq!(r.code, Some(1), "{what}: stderr: {}", r.stderr);
    for s in says {
        assert!(
            r.stderr.contains(s),
            "{what}: {s:?} not in stderr: {}",
            r.stderr
        );
    }
    assert!(!r.stderr.contains("panicked"), "{what}: {}", r.stderr);
}

/// Every command that reads a YAML input, with `file` as that input (`d.yaml` is a valid
/// design in the folder).
fn every_reader(file: &str) -> Vec<Vec<String>> {
    let v = |a: &[&str]| a.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    vec![
        v(&[file, "--out", "out"]),
        v(&["verify", file]),
        v(&["report", file, "--out", "out"]),
        v(&["report", "d.yaml", "--adc", file, "--out", "out"]),
        v(&["compare", file, "d.yaml"]),
        v(&["compare", "d.yaml", file]),
        v(&["sweep", file, "--out", "out"]),
        v(&[
            "bench-sim",
            "--design",
            file,
            "--unit",
            "u.yaml",
            "--out",
            "out",
        ]),
        v(&[
            "bench-sim",
            "--design",
            "d.yaml",
            "--unit",
            file,
            "--out",
            "out",
        ]),
    ]
}

fn refused_by_every_reader(dir: &Path, file: &str, says: &[&str]) {
    fs::write(dir.join("d.yaml"), DESIGN).unwrap();
    for args in every_reader(file) {
        let a: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
        let r = run(dir, &a);
        refused(&r, &args.join(" "), says);
        assert!(!dir.join("out").exists(), "{}: wrote out/", args.join(" "));
    }
}

#[test]
fn a_fifo_is_refused_without_waiting_for_a_writer() {
    let dir = tempfile::tempdir().unwrap();
    let st = Command::new("mkfifo")
        .arg(dir.path().join("f.yaml"))
        .status()
        .expect("mkfifo");
    assert!(st.success());
    refused_by_every_reader(
        dir.path(),
        "f.yaml",
        &["f.yaml: not a regular file (a FIFO)"],
    );
}

#[test]
fn dev_zero_is_refused_without_reading_it() {
    let dir = tempfile::tempdir().unwrap();
    refused_by_every_reader(
        dir.path(),
        "/dev/zero",
        &["/dev/zero: not a regular file (a device)"],
    );
}

#[test]
fn a_symlink_to_a_regular_file_is_read() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("real.yaml"), DESIGN).unwrap();
    std::os::unix::fs::symlink("real.yaml", dir.path().join("link.yaml")).unwrap();
    let direct = run(dir.path(), &["verify", "real.yaml"]);
    let linked = run(dir.path(), &["verify", "link.yaml"]);
    assert_ne!(direct.code, Some(1), "{}", direct.stderr);
    assert_eq!(linked.code, direct.code, "{}", linked.stderr);
    assert_eq!(linked.stdout, direct.stdout);
}

#[test]
fn a_file_over_the_size_limit_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    // A valid design padded with a comment to 5 MiB.
    let mut big = DESIGN.to_string();
    big.push('#');
    big.push_str(&" ".repeat(5 * 1024 * 1024 - big.len()));
    fs::write(dir.path().join("big.yaml"), &big).unwrap();
    refused_by_every_reader(
        dir.path(),
        "big.yaml",
        &["big.yaml: file too large: 5242880 bytes", "4 MiB"],
    );
    // Exactly at the limit: read.
    let mut at = DESIGN.to_string();
    at.push('#');
    at.push_str(&" ".repeat(MAX_INPUT_BYTES - at.len() - 1));
    at.push('\n');
    assert_eq!(at.len(), MAX_INPUT_BYTES);
    fs::write(dir.path().join("at.yaml"), &at).unwrap();
    let r = run(dir.path(), &["verify", "at.yaml"]);
    assert!(r.took < FAST, "took {:?}", r.took);
    assert_ne!(r.code, Some(1), "{}", r.stderr);
}

#[test]
fn two_hundred_thousand_brackets_are_refused_fast() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("b.yaml"), "[".repeat(200_000)).unwrap();
    refused_by_every_reader(
        dir.path(),
        "b.yaml",
        &[&format!(
            "b.yaml:1: nested too deeply: more than {MAX_NESTING_DEPTH} levels"
        )],
    );
}

#[test]
fn deep_block_nesting_is_refused_with_its_line() {
    let dir = tempfile::tempdir().unwrap();
    // 2 000 block levels: 2 MB of indentation.
    let deep: String = (0..2000)
        .map(|i| format!("{}k{i}:\n", " ".repeat(i)))
        .collect();
    fs::write(dir.path().join("deep.yaml"), &deep).unwrap();
    let line = MAX_NESTING_DEPTH + 1;
    for args in [
        vec!["deep.yaml", "--out", "out"],
        vec!["verify", "deep.yaml"],
    ] {
        let r = run(dir.path(), &args);
        refused(
            &r,
            &args.join(" "),
            &[
                &format!("deep.yaml:{line}: nested too deeply"),
                "at most 64",
            ],
        );
    }
    // Within the limit, nesting is not what is reported (a key is unknown).
    let ok: String = (0..MAX_NESTING_DEPTH)
        .map(|i| format!("{}k{i}:\n", " ".repeat(i)))
        .collect();
    fs::write(dir.path().join("ok.yaml"), format!("{DESIGN}{ok}")).unwrap();
    let r = run(dir.path(), &["verify", "ok.yaml"]);
    refused(&r, "64 levels", &["ok.yaml:4: field `k0`: unknown key"]);
    assert!(!r.stderr.contains("nested"), "{}", r.stderr);
}

#[test]
fn an_overlong_coefficient_list_is_refused_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    // 100 000 coefficients (the size limit bounds the parse itself: serde_yaml takes about
    // a microsecond per item, a few seconds for a 4 MiB list).
    let n = 100_000;
    let num = vec!["1"; n].join(",");
    let text = format!("{DESIGN}compensator: {{num: [{num}], den: [1, 1]}}\n");
    assert!(text.len() <= MAX_INPUT_BYTES);
    fs::write(dir.path().join("c.yaml"), text).unwrap();
    let r = run(dir.path(), &["verify", "c.yaml"]);
    refused(
        &r,
        "long num",
        &[
            &format!("c.yaml:4: field `compensator.num`: too many coefficients: {n}"),
            "at most 33 coefficients",
        ],
    );
    let den = vec!["1"; 40].join(", ");
    fs::write(
        dir.path().join("d40.yaml"),
        format!("{DESIGN}compensator: {{num: [1], den: [{den}]}}\n"),
    )
    .unwrap();
    let r = run(dir.path(), &["verify", "d40.yaml"]);
    refused(
        &r,
        "den of 40",
        &["d40.yaml:4: field `compensator.den`: too many coefficients: 40"],
    );
}

#[test]
fn a_bom_spec_synthesizes_exactly_as_without() {
    let spec = fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/specs/mg4.yaml")).unwrap();
    let plain = tempfile::tempdir().unwrap();
    let bom = tempfile::tempdir().unwrap();
    fs::write(plain.path().join("mg4.yaml"), &spec).unwrap();
    fs::write(bom.path().join("mg4.yaml"), format!("\u{feff}{spec}")).unwrap();
    let a = run(plain.path(), &["mg4.yaml", "--out", "out"]);
    let b = run(bom.path(), &["mg4.yaml", "--out", "out"]);
    assert_eq!(a.code, Some(0), "{}", a.stderr);
    assert_eq!(b.code, Some(0), "{}", b.stderr);
    let mut names: Vec<_> = fs::read_dir(plain.path().join("out"))
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    names.sort();
    assert!(names.iter().any(|n| n == "design.yaml"));
    for n in &names {
        let x = fs::read(plain.path().join("out").join(n)).unwrap();
        let y = fs::read(bom.path().join("out").join(n)).unwrap();
        assert!(x == y, "{n:?} differs with a BOM");
    }
    // A BOM'd design verifies as without, and `report` and `compare` read it.
    let design = fs::read_to_string(plain.path().join("out/design.yaml")).unwrap();
    fs::write(bom.path().join("d.yaml"), format!("\u{feff}{design}")).unwrap();
    let v0 = run(plain.path(), &["verify", "out/design.yaml"]);
    let v1 = run(bom.path(), &["verify", "d.yaml"]);
    assert_eq!(v0.code, Some(0), "{}", v0.stderr);
    assert_eq!(v1.code, Some(0), "{}", v1.stderr);
    assert_eq!(v0.stdout, v1.stdout);
    let r = run(bom.path(), &["report", "d.yaml", "--out", "rep"]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let r = run(bom.path(), &["compare", "d.yaml", "out/design.yaml"]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    // Line numbers are unchanged by the BOM (on the first line of a spec too).
    fs::write(
        bom.path().join("e.yaml"),
        "\u{feff}name: e\ngyro: MG-4\nrequirements:\n  bandwidth_hz: -1\n",
    )
    .unwrap();
    let r = run(bom.path(), &["e.yaml", "--out", "o"]);
    refused(
        &r,
        "BOM error",
        &["e.yaml:4: field `requirements.bandwidth_hz`: must be > 0"],
    );
    fs::write(bom.path().join("f.yaml"), "\u{feff}name: e\nname: f\n").unwrap();
    let r = run(bom.path(), &["verify", "f.yaml"]);
    refused(
        &r,
        "BOM duplicate",
        &["f.yaml:2:", "duplicate entry with key \"name\""],
    );
}

#[test]
fn the_integer_two_to_the_64_names_its_field() {
    let dir = tempfile::tempdir().unwrap();
    for (text, says) in [
        (
            "name: a\ngyro: MG-4\nrequirements:\n  bandwidth_hz: 18446744073709551616\n",
            "t.yaml:4: field `requirements.bandwidth_hz`: expected a number in range, found \
             the integer 18446744073709551616",
        ),
        (
            "name: a\ngyro: MG-4\nrequirements: {bandwidth_hz: -18446744073709551616}\n",
            "t.yaml:3: field `requirements.bandwidth_hz`: expected a number in range, found \
             the integer -18446744073709551616",
        ),
        (
            "name: d\ngyro: MG-4\nloop: {K: 0.312, T1: 0.015, T2: 0.001}\n\
             compensator:\n  num: [1, 18446744073709551616]\n  den: [1, 1]\n",
            "t.yaml:5: field `compensator.num`: element 2: expected a number in range, found \
             the integer 18446744073709551616",
        ),
    ] {
        fs::write(dir.path().join("t.yaml"), text).unwrap();
        for cmd in [vec!["t.yaml", "--out", "out"], vec!["verify", "t.yaml"]] {
            if cmd[0] == "verify" && text.starts_with("name: a") {
                continue; // a spec given to verify: said so
            }
            let r = run(dir.path(), &cmd);
            refused(&r, text, &[says, "1.8446744073709552e19"]);
            assert!(
                !r.stderr.contains("u128") && !r.stderr.contains("i128"),
                "{}",
                r.stderr
            );
        }
    }
}

#[test]
fn a_lone_cr_file_keeps_its_line_numbers() {
    let dir = tempfile::tempdir().unwrap();
    let cr = |s: &str| s.replace('\n', "\r");
    fs::write(
        dir.path().join("s.yaml"),
        cr("name: a\ngyro: MG-4\nrequirements:\n  bandwidth_hz: \"x\"\n"),
    )
    .unwrap();
    let r = run(dir.path(), &["s.yaml", "--out", "out"]);
    refused(
        &r,
        "CR spec",
        &["s.yaml:4: field `requirements.bandwidth_hz`: expected a number"],
    );
    fs::write(
        dir.path().join("d.yaml"),
        cr("name: d\ngyro: MG-4\n\nloop: {K: 0.312, T1: 1e300, T2: 0.001}\n"),
    )
    .unwrap();
    let r = run(dir.path(), &["verify", "d.yaml"]);
    refused(&r, "CR design", &["d.yaml:4: field `loop.T1`: must be in"]);
    // A valid lone-CR design verifies as its LF twin.
    fs::write(dir.path().join("lf.yaml"), DESIGN).unwrap();
    fs::write(dir.path().join("cr.yaml"), cr(DESIGN)).unwrap();
    let a = run(dir.path(), &["verify", "lf.yaml"]);
    let b = run(dir.path(), &["verify", "cr.yaml"]);
    assert_ne!(a.code, Some(1), "{}", a.stderr);
    assert_eq!(a.code, b.code, "{}", b.stderr);
    assert_eq!(
        a.stdout.replace("lf.yaml", "X"),
        b.stdout.replace("cr.yaml", "X")
    );
}
