//! The main job through the binary: `dtg-synth SPEC.yaml --out DIR`. Same spec, same bytes;
//! an infeasible spec is a result (exit 2, `status: infeasible`, the report says which
//! requirement fails and by how much), not a crash.

use std::path::{Path, PathBuf};
use std::process::Command;

fn run(spec: &Path, out: &Path) -> (Option<i32>, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_dtg-synth"))
        .arg(spec)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stdout).into_owned(),
    )
}

fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read(&p).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

fn spec_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("specs")
        .join(name)
}

#[test]
fn same_spec_same_bytes_and_the_design_verifies() {
    let t = tempfile::tempdir().unwrap();
    let (a, b) = (t.path().join("a"), t.path().join("b"));
    let (ca, sa) = run(&spec_path("mg4.yaml"), &a);
    let (cb, _) = run(&spec_path("mg4.yaml"), &b);
    assert_eq!((ca, cb), (Some(0), Some(0)), "{sa}");
    let (fa, fb) = (files(&a), files(&b));
    let names: Vec<&str> = fa.iter().map(|f| f.0.as_str()).collect();
    for n in ["design.yaml", "report.md", "report.html"] {
        assert!(names.contains(&n), "{names:?}");
    }
    assert_eq!(fa, fb, "two runs of the same spec differ");
    assert!(
        sa.contains("mg4: met") && sa.contains("catalog loop"),
        "{sa}"
    );
    // The written design is a design file: verify re-checks it from the file alone.
    let o = Command::new(env!("CARGO_BIN_EXE_dtg-synth"))
        .args(["verify", a.join("design.yaml").to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["status"], "met");
    let d = std::fs::read_to_string(a.join("design.yaml")).unwrap();
    for k in [
        "status: met",
        "implied_amplifier_gain_a_per_v:",
        "search_record:",
        "convex_solves:",
        "checks:",
    ] {
        assert!(d.contains(k), "design.yaml lacks {k}");
    }
}

#[test]
fn infeasible_bandwidth_is_reported_with_its_shortfall() {
    let t = tempfile::tempdir().unwrap();
    // MG-4 cannot reach 400 Hz (its nutation frequency is 477 Hz) with 10 dB / 45°
    // loop-at-a-time margins in the default bounds.
    let spec = t.path().join("wide.yaml");
    std::fs::write(
        &spec,
        "name: mg4_wide\ngyro: MG-4\nrequirements: {bandwidth_hz: 400, gain_margin_db: 10, phase_margin_deg: 45}\n",
    )
    .unwrap();
    let out = t.path().join("out");
    let (code, stdout) = run(&spec, &out);
    assert_eq!(code, Some(2), "{stdout}");
    assert!(stdout.contains("INFEASIBLE"), "{stdout}");
    let d = std::fs::read_to_string(out.join("design.yaml")).unwrap();
    assert!(d.contains("status: infeasible"));
    assert!(d.contains("infeasibility:"));
    let r = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(r.contains("Why the requirements are not met"), "{r}");
    // At least one requirement named as not met, with a shortfall.
    assert!(
        r.contains("is not met: achieved") && r.contains("short by"),
        "{r}"
    );
    // The best-effort design is still a valid design file; verify says "not met" (2).
    let o = Command::new(env!("CARGO_BIN_EXE_dtg-synth"))
        .args(["verify", out.join("design.yaml").to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn committed_infeasible_spec_names_the_gain_margin() {
    let t = tempfile::tempdir().unwrap();
    let (code, stdout) = run(&spec_path("gvk3_10db.yaml"), t.path());
    assert_eq!(code, Some(2), "{stdout}");
    let r = std::fs::read_to_string(t.path().join("report.md")).unwrap();
    assert!(r.contains("`gain_margin_db` is not met"), "{r}");
    // The terminal names what binds as the report's list does, item for item.
    let items: Vec<String> = r
        .split("### Why the requirements are not met")
        .nth(1)
        .expect("report section")
        .lines()
        .skip_while(|l| !l.starts_with("- "))
        .take_while(|l| l.starts_with("- "))
        .map(|l| {
            l[2..]
                .replace('`', "")
                .replace(" (recorded in the file)", "")
        })
        .collect();
    assert!(items.len() >= 3, "{items:?}");
    let shown: Vec<&str> = stdout
        .split("why the requirements are not met:\n")
        .nth(1)
        .unwrap_or_else(|| panic!("no reasons in the summary:\n{stdout}"))
        .lines()
        .take_while(|l| l.starts_with("  "))
        .map(str::trim)
        .collect();
    assert_eq!(shown, items, "{stdout}");
    assert!(stdout.contains("  bandwidth_hz binds: achieved 97.05 at the limit 97.00 Hz\n"));
}

#[test]
fn closed_stdout_is_no_panic() {
    use std::io::Read;
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_dtg-synth"))
        .arg("catalog")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take()); // the reader goes away, as `| head -0` would
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    let status = child.wait().unwrap();
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(status.code(), Some(0), "{err}");
}
