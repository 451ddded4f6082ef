//! `dtg-synth bench-sim` and bench records: determinism from the
//! seed, the record read back to the same bytes, the fitted amplitudes of the noisy,
//! quantised record against the unit's frequency response (eq. 2 solve: an independent
//! method), and bad records and unit files through the binary (exit 1, file:line:column).

use dtg_synth::format::record::{self, Record};
use dtg_synth::format::yaml;
use dtg_synth::model::unit::{Axis, UnitLoop};
use num_complex::Complex64 as C;
use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

fn example(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples")
        .join(name)
}

/// Run bench-sim on the MG-4 catalog design and examples/unit_mg4.yaml at 2 kHz.
fn sim(dir: &Path, name: &str, extra: &[&str]) -> (PathBuf, Vec<u8>) {
    let out = dir.join(name);
    let o = Command::new(BIN)
        .args(["bench-sim", "--design"])
        .arg(example("mg4_catalog.yaml"))
        .arg("--unit")
        .arg(example("unit_mg4.yaml"))
        .args(["--sample-rate-hz", "2000", "--out"])
        .arg(&out)
        .args(extra)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "bench-sim failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let bytes = std::fs::read(&out).unwrap();
    (out, bytes)
}

#[test]
fn same_seed_same_bytes_other_seed_other_noise() {
    let dir = tempfile::tempdir().unwrap();
    let (_, a) = sim(dir.path(), "a.csv", &["--seed", "7"]);
    let (_, b) = sim(dir.path(), "b.csv", &["--seed", "7"]);
    let (pc, c) = sim(dir.path(), "c.csv", &["--seed", "8"]);
    assert_eq!(a, b);
    assert_ne!(a, c);
    let ra = record::parse_record("a", std::str::from_utf8(&a).unwrap()).unwrap();
    let rc = record::read_record(&pc).unwrap();
    let (
        Record::TimeSeries {
            header: ha,
            data: da,
            ..
        },
        Record::TimeSeries { data: dc, .. },
    ) = (&ra, &rc)
    else {
        panic!("form a expected");
    };
    // the noise differs, by a few LSB at most (0.5 LSB rms each)
    let mut n_diff = 0;
    for ((t, x), y) in ha.tests.iter().zip(da).zip(dc) {
        let lsb = t.lsb_v.unwrap();
        assert_eq!(x.t_s, y.t_s);
        for (u, v) in x.u_x_v.iter().zip(&y.u_x_v) {
            let d = (u - v) / lsb;
            assert!((d - d.round()).abs() < 1e-6 && d.abs() <= 6.0, "{d}");
            n_diff += (d != 0.0) as usize;
        }
    }
    assert!(n_diff > 1000, "{n_diff} samples differ");
}

#[test]
fn record_reads_back_to_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    for form in ["time-series", "frequency-response"] {
        let (p, bytes) = sim(dir.path(), &format!("{form}.csv"), &["--form", form]);
        let rec = record::read_record(&p).unwrap();
        assert_eq!(record::write_record(&rec).as_bytes(), &bytes[..], "{form}");
    }
}

#[test]
fn fitted_voltages_match_the_unit_model() {
    let dir = tempfile::tempdir().unwrap();
    let (p, _) = sim(
        dir.path(),
        "b.csv",
        &["--form", "frequency-response", "--periods", "20"],
    );
    let Record::FrequencyResponse { header, rows } = record::read_record(&p).unwrap() else {
        panic!("form b expected");
    };
    assert_eq!(rows.len(), 10); // 1, 2, 5, 10, 20 Hz about x, then about y
    let design = yaml::read_design(&example("mg4_catalog.yaml")).unwrap();
    let unit = yaml::read_unit(&example("unit_mg4.yaml"))
        .unwrap()
        .into_unit(design.gyro.implied_amplifier_gain(design.controller.gain()));
    assert_eq!(unit.torquer_gain, [0.01326, 0.01274]);
    let ul = UnitLoop::new(unit, &design.controller, None);
    let sim_unit = header.simulated_unit.as_ref().unwrap();
    assert_eq!(sim_unit.torquer_gain, ul.unit.torquer_gain);
    for r in &rows {
        let s = C::new(0.0, std::f64::consts::TAU * r.freq_hz);
        let j = ul.current_response(s);
        let i = r.axis.index();
        let w0 = r.rate_amplitude_dps.to_radians() * header.resistor_ohm;
        // main: the voltage measuring the rate about the test axis (U_y for x), cross: other
        let main = j[1 - i][i] * w0;
        let cross = j[i][i] * w0;
        // noise 0.5 LSB + quantisation (0.58 LSB rms), fitted over N = 20 periods at 2 kHz:
        // σ ≈ 0.58·LSB·sqrt(2/N) per component, LSB ≤ 2·10 V/2^14 (the main voltage, 2.7 V,
        // needs the ±10 V range); 5 σ
        let n = 2000.0 * 20.0 / r.freq_hz;
        let tol = 5.0 * 0.58 * (20.0 / 16384.0) * (2.0 / n).sqrt();
        let phasor = |a: f64, d: f64| C::from_polar(a, d.to_radians());
        let got_main = phasor(r.main_amplitude_v, r.main_phase_deg);
        let got_cross = phasor(r.cross_amplitude_v, r.cross_phase_deg);
        assert!(
            (got_main - main).norm() < tol,
            "{:?} {} Hz main: {got_main} vs {main}",
            r.axis,
            r.freq_hz
        );
        assert!(
            (got_cross - cross).norm() < tol,
            "{:?} {} Hz cross",
            r.axis,
            r.freq_hz
        );
        // the asymmetric unit: main voltages differ between x and y by K_tq,x/K_tq,y
        if r.axis == Axis::X {
            let y = rows
                .iter()
                .find(|q| q.axis == Axis::Y && q.freq_hz == r.freq_hz)
                .unwrap();
            let ratio = r.main_amplitude_v / y.main_amplitude_v;
            assert!(ratio > 1.03 && ratio < 1.05, "{ratio}");
        }
    }
}

/// Run `bench-record FILE` on `text`: exit 1 and the stderr.
fn bad(dir: &Path, text: &str) -> (PathBuf, String) {
    let p = dir.join("bad.csv");
    std::fs::write(&p, text).unwrap();
    let o = Command::new(BIN)
        .arg("bench-record")
        .arg(&p)
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );
    (p, String::from_utf8_lossy(&o.stderr).into_owned())
}

/// 1-based column of field `k` of a CSV line.
fn col_of(line: &str, k: usize) -> usize {
    line.split(',')
        .take(k)
        .map(|f| f.chars().count() + 1)
        .sum::<usize>()
        + 1
}

#[test]
fn bad_records_name_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let (_, good) = sim(dir.path(), "good.csv", &[]);
    let good = String::from_utf8(good).unwrap();
    let lines: Vec<&str> = good.lines().collect();
    let hdr = lines.iter().take_while(|l| l.starts_with('#')).count();
    let row = hdr + 5; // 0-based index of a data row
    let with_line = |i: usize, new: &str| {
        let mut v: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
        v[i] = new.to_string();
        v.join("\n") + "\n"
    };
    let fields: Vec<&str> = lines[row].split(',').collect();
    // (text, line, column, message part)
    let mut cases: Vec<(String, usize, Option<usize>, &str)> = Vec::new();
    let mut f = fields.clone();
    f[3] = "1.2.3";
    cases.push((
        with_line(row, &f.join(",")),
        row + 1,
        Some(col_of(lines[row], 3)),
        "column `u_x_v`: expected a finite number, found `1.2.3`",
    ));
    cases.push((
        with_line(row, &fields[..4].join(",")),
        row + 1,
        Some(lines[row].len() - fields[4].len()),
        "expected 5 fields",
    ));
    cases.push((
        with_line(row, &format!("{},9", lines[row])),
        row + 1,
        Some(lines[row].len() + 2),
        "expected 5 fields",
    ));
    let mut f = fields.clone();
    let prev_t = lines[row - 1].split(',').nth(1).unwrap().to_string();
    f[1] = &prev_t;
    cases.push((
        with_line(row, &f.join(",")),
        row + 1,
        Some(col_of(lines[row], 1)),
        "does not increase",
    ));
    let mut f = fields.clone();
    f[0] = "3";
    cases.push((
        with_line(row, &f.join(",")),
        row + 1,
        Some(1),
        "column `test`: test 3 here",
    ));
    cases.push((
        with_line(hdr, "test,t_s,angle_deg,u_x_v"),
        hdr + 1,
        Some(25),
        "missing column `u_y_v`",
    ));
    cases.push((
        with_line(hdr, "test,time_s,angle_deg,u_x_v,u_y_v"),
        hdr + 1,
        Some(6),
        "expected `t_s`, found `time_s`",
    ));
    let seed_line = lines.iter().position(|l| l.contains("\"seed\"")).unwrap();
    cases.push((
        with_line(seed_line, &lines[seed_line].replace("seed", "sede")),
        seed_line + 1,
        None,
        "unknown field `sede`",
    ));
    let r_line = lines
        .iter()
        .position(|l| l.contains("\"resistor_ohm\""))
        .unwrap();
    cases.push((
        with_line(r_line, "#"),
        0,
        None,
        "missing field `resistor_ohm`",
    ));
    cases.push((
        with_line(r_line, &lines[r_line].replace("100.0", "-1.0")),
        r_line + 1,
        None,
        "field `resistor_ohm`: must be > 0",
    ));
    // the samples count of test 1 in the header no longer matches its rows
    let s_line = lines
        .iter()
        .position(|l| l.contains("\"samples\""))
        .unwrap();
    cases.push((
        with_line(s_line, &lines[s_line].replace("2000", "1999")),
        0,
        None,
        "test 1: header says 1999 samples, found 2000",
    ));
    for (text, line, col, msg) in cases {
        let (p, err) = bad(dir.path(), &text);
        let loc = match (line, col) {
            (0, _) => format!("{}:", p.display()),
            (l, None) => format!("{}:{l}:", p.display()),
            (l, Some(c)) => format!("{}:{l}:{c}: ", p.display()),
        };
        assert!(
            err.starts_with(&format!("error: {loc}")),
            "want {loc} {msg}, got {err}"
        );
        assert!(err.contains(msg), "want {msg}, got {err}");
        assert!(err.lines().count() == 1, "{err}");
    }
}

#[test]
fn bad_frequency_table_and_unit_files() {
    let dir = tempfile::tempdir().unwrap();
    let (_, good) = sim(dir.path(), "b.csv", &["--form", "frequency-response"]);
    let good = String::from_utf8(good).unwrap();
    let i = good.lines().position(|l| l.starts_with("x,")).unwrap();
    let text = good.replacen("\nx,", "\nz,", 1);
    let (p, err) = bad(dir.path(), &text);
    assert!(
        err.contains(&format!("{}:{}:1: column `axis`", p.display(), i + 1)),
        "{err}"
    );
    for (unit, want) in [
        ("A: 5e-7\nH: 1.5e-3\nangle_sensor_gain: 6\ntorquer_gain: [0.013]\n", "unit.yaml:4: field `torquer_gain`: expected a number or a pair [x, y], found a list of 1 item"),
        ("A: 5e-7\nH: 1.5e-3\nangle_sensor_gain: 6\ntorquer_gain: 0.013\ngain: 1\n", "unit.yaml:5: field `gain`: unknown key"),
        ("A: 5e-7\nangle_sensor_gain: 6\ntorquer_gain: 0.013\n", "missing required key `H`"),
        ("A: 5e-7\nH: 1.5e-3\nangle_sensor_gain: [6, -6]\ntorquer_gain: 0.013\n", "unit.yaml:3: field `angle_sensor_gain`: channel y (element 2)"),
    ] {
        let up = dir.path().join("unit.yaml");
        std::fs::write(&up, unit).unwrap();
        let o = Command::new(BIN)
            .args(["bench-sim", "--design"])
            .arg(example("mg4_catalog.yaml"))
            .arg("--unit")
            .arg(&up)
            .arg("--out")
            .arg(dir.path().join("never.csv"))
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(1));
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(want), "want {want}, got {err}");
        assert!(!dir.path().join("never.csv").exists());
    }
}

#[test]
fn special_and_oversized_files_are_refused_as_records() {
    // a FIFO would block the reader, a device would feed it forever: refused before
    // reading, as for every input file
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("rec.fifo");
    assert!(Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    let big = dir.path().join("big.csv");
    let f = std::fs::File::create(&big).unwrap();
    f.set_len(record::MAX_RECORD_BYTES + 1).unwrap(); // sparse: no disk used
    drop(f);
    let cases = [
        (
            fifo.clone(),
            "not a regular file (a FIFO), expected a bench record",
        ),
        (
            "/dev/zero".into(),
            "not a regular file (a device), expected a bench record",
        ),
        (
            dir.path().to_path_buf(),
            "is a directory, expected a bench record",
        ),
        (
            big.clone(),
            "file too large: 2147483649 bytes (the limit is 2 GiB = 2147483648 bytes)",
        ),
    ];
    for (p, want) in cases {
        for cmd in [&["bench-record"][..], &["calibrate"][..]] {
            let mut c = Command::new(BIN);
            c.args(cmd).arg(&p);
            if cmd[0] == "calibrate" {
                c.args(["--design", "results/mg4/design.yaml"]);
            }
            let o = c.output().unwrap();
            let err = String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(1), "{err}");
            assert_eq!(
                err.trim_end(),
                format!("error: {}: {want}", p.display()),
                "{cmd:?}"
            );
        }
    }
}
