//! What a run writes, through the binary: every design it
//! writes reads back; no output replaces an input; a run whose files cannot all be written
//! (a full disk) replaces none of the previous run's; `report` does not print a stale
//! `compensator_discrete`.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

mod common;

use common::cli::{run, s, stderr, BIN, MG4_DESIGN as DESIGN};

/// A spec that synthesizes in a fraction of a second (every search bound touches).
const QUICK_SPEC: &str = "\
name: quick
gyro: MG-4
requirements: {bandwidth_hz: 20, cross_error_pct: 10}
search: {K: [0.312, 0.312], T1: [0.015, 0.015], T2: [0.001, 0.001]}
";

/// Every entry of a folder with its bytes (sorted).
fn snapshot(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            let bytes = fs::read(e.path()).unwrap_or_default();
            (e.file_name().to_string_lossy().into_owned(), bytes)
        })
        .collect();
    v.sort();
    v
}

fn assert_refused(o: &Output, output: &Path) {
    assert_eq!(o.status.code(), Some(1), "stderr: {}", stderr(o));
    let e = stderr(o);
    assert!(
        e.contains(&format!("error: {}: refusing to write", output.display()))
            && e.contains("it is the input file"),
        "stderr: {e}"
    );
}

// ---- item 9: outputs never replace inputs -------------------------------------------

#[test]
fn a_spec_named_design_yaml_in_the_output_folder_is_refused() {
    let t = tempfile::tempdir().unwrap();
    let spec = t.path().join("design.yaml");
    fs::write(&spec, QUICK_SPEC).unwrap();
    let before = snapshot(t.path());
    let o = run(&[s(&spec), "--out", s(t.path())]);
    assert_refused(&o, &spec);
    assert_eq!(
        snapshot(t.path()),
        before,
        "the folder is exactly as before"
    );
}

#[cfg(unix)]
#[test]
fn an_output_linked_to_the_spec_is_refused() {
    for hard in [true, false] {
        let t = tempfile::tempdir().unwrap();
        let spec = t.path().join("spec.yaml");
        fs::write(&spec, QUICK_SPEC).unwrap();
        let out = t.path().join("out");
        fs::create_dir(&out).unwrap();
        let link = out.join("report.md");
        if hard {
            fs::hard_link(&spec, &link).unwrap();
        } else {
            std::os::unix::fs::symlink(&spec, &link).unwrap();
        }
        let o = run(&[s(&spec), "--out", s(&out)]);
        assert_refused(&o, &link);
        assert_eq!(fs::read_to_string(&spec).unwrap(), QUICK_SPEC);
        assert_eq!(fs::read_dir(&out).unwrap().count(), 1, "nothing written");
    }
}

#[test]
fn report_of_a_design_named_like_its_output_is_refused() {
    let t = tempfile::tempdir().unwrap();
    let design = t.path().join("report.md");
    fs::write(&design, DESIGN).unwrap();
    let before = snapshot(t.path());
    let o = run(&["report", s(&design)]);
    assert_refused(&o, &design);
    assert_eq!(snapshot(t.path()), before);
    // the ADC file is an input too
    let d2 = t.path().join("d.yaml");
    fs::write(&d2, DESIGN).unwrap();
    let out = t.path().join("o");
    fs::create_dir(&out).unwrap();
    let adc = out.join("report.html");
    let adcs = "adc_modules:\n  - name: Bench-ADC 24\n    bits: 24\n    ranges_v: [10, 2.5]\n    \
                max_sample_rate_hz: 250000\n";
    fs::write(&adc, adcs).unwrap();
    let o = run(&["report", s(&d2), "--out", s(&out), "--adc", s(&adc)]);
    assert_refused(&o, &adc);
    assert_eq!(fs::read_to_string(&adc).unwrap(), adcs);
    assert_eq!(fs::read_dir(&out).unwrap().count(), 1, "nothing written");
}

#[test]
fn compare_and_index_refuse_to_overwrite_their_inputs() {
    let t = tempfile::tempdir().unwrap();
    // compare: first see what it writes, then make one of those files an input
    let a = t.path().join("a.yaml");
    fs::write(&a, DESIGN).unwrap();
    let probe = t.path().join("probe");
    let o = run(&["compare", s(&a), s(&a), "--out", s(&probe)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let name: PathBuf = fs::read_dir(&probe)
        .unwrap()
        .map(|e| e.unwrap().file_name().into())
        .min()
        .unwrap();
    let dir = t.path().join("cmp");
    fs::create_dir(&dir).unwrap();
    let b = dir.join(&name);
    fs::write(&b, DESIGN).unwrap();
    let o = run(&["compare", s(&a), s(&b), "--out", s(&dir)]);
    assert_refused(&o, &b);
    assert_eq!(fs::read_to_string(&b).unwrap(), DESIGN);
    assert_eq!(fs::read_dir(&dir).unwrap().count(), 1, "nothing written");

    // index: a spec at results/README.md
    let results = t.path().join("results");
    let spec = t.path().join("quick.yaml");
    fs::write(&spec, QUICK_SPEC).unwrap();
    let o = run(&[s(&spec), "--out", s(&results.join("quick"))]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let readme = results.join("README.md");
    fs::write(&readme, QUICK_SPEC).unwrap();
    let o = run(&["index", s(&readme), "--results", s(&results)]);
    assert_refused(&o, &readme);
    assert_eq!(fs::read_to_string(&readme).unwrap(), QUICK_SPEC);
}

// ---- item 12: all of a run's files or none ------------------------------------------

/// `dtg-synth SPEC --out DIR` with a file-size limit (RLIMIT_FSIZE, `ulimit -f`): writing
/// past it fails with EFBIG (SIGXFSZ ignored), as on a full disk.
#[cfg(unix)]
fn run_with_file_limit(spec: &Path, out: &Path, blocks: u32) -> Output {
    Command::new("bash")
        .arg("-c")
        .arg(format!(
            "trap '' XFSZ; ulimit -f {blocks} && exec \"$0\" \"$1\" --out \"$2\""
        ))
        .arg(BIN)
        .arg(spec)
        .arg(out)
        .output()
        .expect("run bash")
}

#[cfg(unix)]
#[test]
fn a_run_that_cannot_write_every_file_replaces_none() {
    let t = tempfile::tempdir().unwrap();
    let spec = t.path().join("quick.yaml");
    let out = t.path().join("out");
    fs::write(&spec, QUICK_SPEC).unwrap();
    let o = run(&[s(&spec), "--out", s(&out)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let before = snapshot(&out);
    let small = before.iter().map(|(_, b)| b.len()).min().unwrap();
    let large = before.iter().map(|(_, b)| b.len()).max().unwrap();
    // design.yaml and report.md (a few kB) fit under the limit, the figures do not
    assert!(small < 12 * 1024 && large > 48 * 1024, "{small} {large}");
    // a different design, so that every file would change
    fs::write(&spec, QUICK_SPEC.replace("0.312, 0.312", "0.3, 0.3")).unwrap();
    let o = run_with_file_limit(&spec, &out, 40);
    assert_eq!(o.status.code(), Some(1), "stderr: {}", stderr(&o));
    assert!(stderr(&o).contains("cannot write output"), "{}", stderr(&o));
    assert_eq!(
        snapshot(&out),
        before,
        "every file is the previous run's; no temporary file is left"
    );
    // without the limit the new run replaces them all
    let o = run(&[s(&spec), "--out", s(&out)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let after = snapshot(&out);
    assert_eq!(after.len(), before.len());
    for ((n, a), (_, b)) in after.iter().zip(&before) {
        assert_ne!(a, b, "{n} replaced");
    }
}

// ---- item 12: compensator_discrete recomputed from num/den ---------------------------

#[test]
fn report_recomputes_a_stale_discrete_compensator() {
    let t = tempfile::tempdir().unwrap();
    let design = t.path().join("d.yaml");
    // C = 0.5/(1e-3 s + 1) at 1 kHz, Tustin: b = [1/6, 1/6], a = [1, -1/3]; the recorded
    // form is of another C (num edited after the synthesis).
    let text = format!(
        "{DESIGN}compensator: {{num: [0.0, 0.5], den: [0.001, 1.0]}}\n\
         compensator_discrete: {{method: tustin, sample_rate_hz: 1000, form: f, \
         b: [0.3333333333333333, 0.3333333333333333], a: [1.0, -0.3333333333333333]}}\n"
    );
    fs::write(&design, &text).unwrap();
    let o = run(&["report", s(&design)]);
    assert!(matches!(o.status.code(), Some(0 | 2)), "{}", stderr(&o));
    let md = fs::read_to_string(t.path().join("report.md")).unwrap();
    assert!(
        md.contains("recomputed from num/den: b = [0.16667, 0.16667], a = [1.0000, -0.33333]"),
        "{md}"
    );
    assert!(md.contains("is not the Tustin form of num/den"), "{md}");
    // the form of this very C is printed as recorded
    let fresh = text.replace("[0.0, 0.5]", "[0.0, 1.0]");
    fs::write(&design, fresh).unwrap();
    let o = run(&["report", s(&design)]);
    assert!(matches!(o.status.code(), Some(0 | 2)), "{}", stderr(&o));
    let md = fs::read_to_string(t.path().join("report.md")).unwrap();
    assert!(md.contains("as recorded in the design file: b = ["), "{md}");
    assert!(!md.contains("recomputed"), "{md}");
}

// ---- item 8: every design the tool writes reads back ---------------------------------

fn extreme_spec(a: &str, h: &str, k: &str, t1: &str, t2: &str, comp: &str) -> String {
    format!(
        "name: x\n\
         gyro: {{name: ex, A: {a}, H: {h}, angle_sensor_gain: 1, torquer_gain: 1, \
         amplifier_gain: 1}}\n\
         requirements: {{cross_error_pct: 10}}\n\
         search: {{K: [{k}, {k}], T1: [{t1}, {t1}], T2: [{t2}, {t2}]}}\n\
         compensator: {comp}\n"
    )
}

#[test]
fn every_written_design_reads_back() {
    // (A, H, K, T1, T2, compensator, whether a compensator is written). The first three
    // wrote num coefficients of 1e-106 .. 1e-130 before (the reader takes 1e-100 ..
    // 1e100 in magnitude): now the τ search keeps a usable design (the first), or there is
    // none and the run is infeasible with the reason.
    let big = "{order: 4, band_hz: [0, 1e7], max_gain_db: 200}";
    let cases = [
        ("1", "10", "1e-8", "1e-9", "1e3", big, true),
        ("1e-12", "10", "1e-8", "1e3", "1e3", big, false),
        (
            "1",
            "10",
            "1e-8",
            "1e-9",
            "1e3",
            "{order: 4, band_hz: [0, 1e7], max_gain_db: -200}",
            false,
        ),
        (
            "5e-7",
            "1.5e-3",
            "0.312",
            "0.015",
            "0.001",
            "{order: 2, band_hz: [0, 20], max_gain_db: 20, sample_rate_hz: 1000}",
            true,
        ),
    ];
    let t = tempfile::tempdir().unwrap();
    for (i, (a, h, k, t1, t2, comp, written)) in cases.iter().enumerate() {
        let text = extreme_spec(a, h, k, t1, t2, comp);
        let spec = t.path().join(format!("s{i}.yaml"));
        fs::write(&spec, &text).unwrap();
        let out = t.path().join(format!("o{i}"));
        let o = run(&[s(&spec), "--out", s(&out)]);
        let code = o.status.code();
        assert!(
            matches!(code, Some(0 | 2)),
            "exit {code:?}: {}\n{text}",
            stderr(&o)
        );
        let dp = out.join("design.yaml");
        let design = fs::read_to_string(&dp).unwrap();
        let back = dtg_synth::format::yaml::parse_design("design.yaml", &design);
        assert!(back.is_ok(), "{:?}\n{text}", back.err());
        let v = run(&["verify", s(&dp)]);
        assert!(
            matches!(v.status.code(), Some(0 | 2)),
            "verify: {}\n{text}",
            stderr(&v)
        );
        assert_eq!(design.contains("\ncompensator:\n"), *written, "{design}");
        if !written {
            // no compensator written: the reason names it, in the file and on the terminal
            assert_eq!(code, Some(2));
            assert!(design.contains("status: infeasible"), "{design}");
            assert!(
                design.contains("infeasibility:")
                    && design.contains("  compensator: 'no compensator a design file can hold"),
                "{design}"
            );
            let md = fs::read_to_string(out.join("report.md")).unwrap();
            assert!(md.contains("compensator could not be designed"), "{md}");
            assert!(
                String::from_utf8_lossy(&o.stdout)
                    .contains("the compensator could not be designed"),
                "{}",
                String::from_utf8_lossy(&o.stdout)
            );
        }
    }
}

/// Item 3: a link planted at an output name is replaced by the new file, never followed:
/// its target stays as it was.
#[test]
fn links_at_output_names_are_replaced_not_followed() {
    let dir = tempfile::tempdir().unwrap();
    let spec = dir.path().join("quick.yaml");
    fs::write(&spec, QUICK_SPEC).unwrap();
    let out = dir.path().join("out");
    fs::create_dir(&out).unwrap();
    let victims: Vec<PathBuf> = ["design.yaml", "report.md", "bode.svg"]
        .iter()
        .map(|n| {
            let v = dir.path().join(format!("victim-{n}"));
            fs::write(&v, "precious").unwrap();
            std::os::unix::fs::symlink(&v, out.join(n)).unwrap();
            v
        })
        .collect();
    let o = run(&[s(&spec), "--out", s(&out)]);
    assert!(o.status.success(), "{}", stderr(&o));
    for (n, v) in ["design.yaml", "report.md", "bode.svg"]
        .iter()
        .zip(&victims)
    {
        assert_eq!(
            fs::read_to_string(v).unwrap(),
            "precious",
            "{n}'s link target"
        );
        let m = fs::symlink_metadata(out.join(n)).unwrap();
        assert!(m.file_type().is_file(), "{n} is now a regular file");
    }
}

// ---- every command: no output over one of its inputs ---------------------------------

const UNIT: &str = "\
name: u
A: 5.15e-7
H: 1.485e-3
angle_sensor_gain: 6.0
torquer_gain: [0.01326, 0.01274]
";

const SWEEP: &str = "\
name: tiny
gyros: [MG-4]
requirements: {bandwidth_hz: [20, 30], cross_error_pct: 10}
search: {K: [0.312, 0.312], T1: [0.015, 0.015], T2: [0.001, 0.001]}
";

#[test]
fn bench_sim_refuses_its_design_or_unit_as_out() {
    let t = tempfile::tempdir().unwrap();
    let (d, u) = (t.path().join("d.yaml"), t.path().join("u.yaml"));
    fs::write(&d, DESIGN).unwrap();
    fs::write(&u, UNIT).unwrap();
    for (out, shown) in [
        (d.clone(), d.clone()),
        (t.path().join(".").join("u.yaml"), u.clone()),
    ] {
        let o = run(&[
            "bench-sim",
            "--design",
            s(&d),
            "--unit",
            s(&u),
            "--out",
            s(&out),
        ]);
        assert_refused(&o, &out);
        assert!(stderr(&o).contains(&format!("input file {}", shown.display())));
    }
    assert_eq!(fs::read_to_string(&d).unwrap(), DESIGN);
    assert_eq!(fs::read_to_string(&u).unwrap(), UNIT);
}

#[test]
fn calibrate_refuses_a_record_named_like_its_output() {
    let t = tempfile::tempdir().unwrap();
    let (d, u) = (t.path().join("d.yaml"), t.path().join("u.yaml"));
    fs::write(&d, DESIGN).unwrap();
    fs::write(&u, UNIT).unwrap();
    let dir = t.path().join("cal");
    fs::create_dir(&dir).unwrap();
    let rec = dir.join("unit.yaml");
    let o = run(&[
        "bench-sim",
        "--design",
        s(&d),
        "--unit",
        s(&u),
        "--out",
        s(&rec),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let before = snapshot(&dir);
    let o = run(&["calibrate", s(&rec), "--design", s(&d), "--out", s(&dir)]);
    assert_refused(&o, &rec);
    assert_eq!(snapshot(&dir), before, "nothing written");
    // the design as an output of the report
    let d2 = dir.join("calibration.md");
    fs::write(&d2, DESIGN).unwrap();
    let r2 = t.path().join("rec.txt");
    fs::rename(&rec, &r2).unwrap();
    let o = run(&["calibrate", s(&r2), "--design", s(&d2), "--out", s(&dir)]);
    assert_refused(&o, &d2);
    assert_eq!(fs::read_to_string(&d2).unwrap(), DESIGN);
}

#[test]
fn sweep_commands_refuse_to_write_over_the_sweep_file() {
    let t = tempfile::tempdir().unwrap();
    // slurm: the sweep file is the jobs directory's sweep.sbatch
    let j = t.path().join("jobs");
    fs::create_dir(&j).unwrap();
    let f = j.join("sweep.sbatch");
    fs::write(&f, SWEEP).unwrap();
    let o = run(&["sweep", "slurm", s(&f), "--shards", "2", "--out", s(&j)]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("refusing to write") && stderr(&o).contains("sweep.sbatch"));
    assert_eq!(fs::read_to_string(&f).unwrap(), SWEEP);
    assert_eq!(fs::read_dir(&j).unwrap().count(), 1, "nothing written");
    // k8s: the sweep file is the copy's name, sweep.yaml
    let k = t.path().join("k8s");
    fs::create_dir(&k).unwrap();
    let f = k.join("sweep.yaml");
    fs::write(&f, SWEEP).unwrap();
    let o = run(&[
        "sweep",
        "k8s",
        s(&f),
        "--shards",
        "2",
        "--out",
        s(&k),
        "--image",
        "i",
        "--claim",
        "c",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("refusing to write"), "{}", stderr(&o));
    assert_eq!(fs::read_dir(&k).unwrap().count(), 1, "nothing written");
    // a run: the sweep file named like a summary in its output folder
    let r = t.path().join("run");
    fs::create_dir(&r).unwrap();
    let f = r.join("summary.md");
    fs::write(&f, SWEEP).unwrap();
    let o = run(&["sweep", s(&f), "--out", s(&r)]);
    assert_refused(&o, &f);
    assert_eq!(fs::read_to_string(&f).unwrap(), SWEEP);
    assert_eq!(fs::read_dir(&r).unwrap().count(), 1, "nothing written");
}

#[test]
fn export_refuses_its_design_through_a_link() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path().join("d.yaml");
    fs::write(&d, DESIGN).unwrap();
    let link = t.path().join("d.m");
    fs::hard_link(&d, &link).unwrap();
    let o = run(&["export", s(&d), "--to", "matlab", "--out", s(&link)]);
    assert_refused(&o, &link);
    assert_eq!(fs::read_to_string(&d).unwrap(), DESIGN);
}

#[test]
fn a_file_in_the_way_of_an_output_folder_is_named() {
    let t = tempfile::tempdir().unwrap();
    let spec = t.path().join("quick.yaml");
    fs::write(&spec, QUICK_SPEC).unwrap();
    let blocker = t.path().join("f");
    fs::write(&blocker, "x").unwrap();
    for out in [blocker.clone(), blocker.join("sub")] {
        let o = run(&[s(&spec), "--out", s(&out)]);
        assert_eq!(o.status.code(), Some(1));
        let e = stderr(&o);
        assert!(
            e.contains(&format!("{} exists and is not a folder", blocker.display())),
            "{e}"
        );
    }
}
