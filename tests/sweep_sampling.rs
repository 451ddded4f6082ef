//! Sweeps with sampling axes (`sampling: {rate_hz: [...], delay_samples: [...]}`) through
//! the binary: the axes in the manifest, the ids and the summaries, a feasibility map over
//! rate and delay, each point's design judged by `dtg-synth verify` at its own rate
//! (verdict and margins equal to its result line's), shards merged equal to one run, and
//! the errors of bad sampling values (file, line, field, which value).

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

const REQUIREMENTS: &str = "\
requirements:
  bandwidth_hz: 60
  gain_margin_db: 10
  phase_margin_deg: 45
  cross_error_pct: 5
  peak_db: 3
";

fn sweep_text(sampling: &str) -> String {
    format!("name: rates\ngyros: MG-4\n{REQUIREMENTS}{sampling}")
}

const SAMPLING: &str = "\
sampling:
  rate_hz: [1000, 3000, 10000]
  delay_samples: [0, 1]
map: [sampling.rate_hz, sampling.delay_samples]
";

fn bin(args: &[&str]) -> Output {
    Command::new(BIN).args(args).output().unwrap()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn lines(dir: &Path) -> Vec<serde_json::Value> {
    fs::read_to_string(dir.join("results.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

fn run_sweep(dir: &Path, file: &Path, extra: &[&str]) -> PathBuf {
    let out = dir.join(format!("out{}", extra.join("").replace('/', "-")));
    let mut a = vec!["sweep", s(file), "--out", s(&out)];
    a.extend(extra);
    let o = bin(&a);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    out
}

#[test]
fn rate_and_delay_axes_map_and_verdicts() {
    let d = tempfile::tempdir().unwrap();
    let f = d.path().join("rates.yaml");
    fs::write(&f, sweep_text(SAMPLING)).unwrap();
    let out = run_sweep(d.path(), &f, &[]);

    let man: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("sweep.json")).unwrap()).unwrap();
    assert_eq!(man["specs"], 6);
    let axes = man["axes"].as_array().unwrap();
    let n = axes.len();
    assert_eq!(axes[n - 2], serde_json::json!(["sampling.rate_hz", 3]));
    assert_eq!(
        axes[n - 1],
        serde_json::json!(["sampling.delay_samples", 2])
    );
    assert_eq!(
        man["map"],
        serde_json::json!(["sampling.rate_hz", "sampling.delay_samples"])
    );
    assert_eq!(
        man["map_values"],
        serde_json::json!([[1000.0, 3000.0, 10000.0], [0.0, 1.0]])
    );

    let rows = lines(&out);
    assert_eq!(rows.len(), 6);
    let mut verdicts = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        // Product order: the delay varies fastest.
        let rate = [1000.0, 3000.0, 10000.0][i / 2];
        let delay = (i % 2) as u64;
        assert_eq!(row["index"], i);
        assert_eq!(row["inputs"]["sampling"]["rate_hz"], rate);
        assert_eq!(row["inputs"]["sampling"]["delay_samples"], delay);
        assert_eq!(row["inputs"]["sampling"]["discretization"], "tustin");
        // The design judged by `verify` at its rate: the line's verdict and margins.
        let l = &row["loop"];
        let design = d.path().join(format!("d{i}.yaml"));
        fs::write(
            &design,
            format!(
                "name: d{i}\ngyro: MG-4\nloop: {{K: {:?}, T1: {:?}, T2: {:?}}}\n{REQUIREMENTS}",
                l["K"].as_f64().unwrap(),
                l["T1"].as_f64().unwrap(),
                l["T2"].as_f64().unwrap()
            ),
        )
        .unwrap();
        let o = bin(&[
            "verify",
            s(&design),
            "--rate-hz",
            &format!("{rate}"),
            "--delay-samples",
            &format!("{delay}"),
            "--json",
        ]);
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let met = row["status"] == "met";
        assert_eq!(o.status.code(), Some(if met { 0 } else { 2 }), "{i}: {v:#}");
        for k in ["gain_margin_db", "phase_margin_deg", "bandwidth_hz"] {
            let (a, b) = (row["metrics"][k].as_f64(), v["metrics"][k].as_f64());
            match (a, b) {
                (Some(a), Some(b)) => {
                    assert!((a - b).abs() <= 1e-6 * b.abs().max(1.0), "{i} {k}: {a} {b}")
                }
                (a, b) => assert_eq!(a, b, "{i} {k}"),
            }
        }
        verdicts.push(met);
    }
    // At 10 kHz without delay the spec is met; at 1 kHz with one sample of delay it is not.
    assert!(verdicts[4], "{verdicts:?}");
    assert!(!verdicts[1], "{verdicts:?}");

    let csv = fs::read_to_string(out.join("summary.csv")).unwrap();
    let head: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = |k: &str| head.iter().position(|h| *h == k).unwrap();
    let (rc, dc) = (col("sampling_rate_hz"), col("sampling_delay_samples"));
    let r1: Vec<&str> = csv.lines().nth(2).unwrap().split(',').collect();
    assert_eq!((r1[rc], r1[dc]), ("1000.0", "1"));
    let md = fs::read_to_string(out.join("summary.md")).unwrap();
    assert!(md.contains("sampling.rate_hz"), "{md}");

    // Two shards merged: the same results as the one run.
    let s1 = run_sweep(d.path(), &f, &["--shard", "1/2"]);
    let s2 = run_sweep(d.path(), &f, &["--shard", "2/2"]);
    let merged = d.path().join("merged");
    let o = bin(&["sweep", "merge", s(&s1), s(&s2), "--out", s(&merged)]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    for file in ["results.jsonl", "summary.csv", "summary.md"] {
        assert_eq!(
            fs::read(out.join(file)).unwrap(),
            fs::read(merged.join(file)).unwrap(),
            "{file}"
        );
    }
    // Resumed: nothing run again.
    let o = bin(&["sweep", s(&f), "--out", s(&out)]);
    assert_eq!(o.status.code(), Some(0));
    assert!(
        text(&o.stderr).contains("6 done already"),
        "{}",
        text(&o.stderr)
    );
}

/// A range of rates, and the default map: the swept requirement first, then the rate.
#[test]
fn range_of_rates_and_default_map() {
    let d = tempfile::tempdir().unwrap();
    let f = d.path().join("r.yaml");
    let body = "name: r\ngyros: MG-4\nrequirements:\n  bandwidth_hz: [40, 60]\n\
                sampling:\n  rate_hz: {from: 2000, to: 8000, steps: 3, log: true}\n  \
                delay_samples: 1\n  discretization: [tustin, zoh]\n";
    fs::write(&f, body).unwrap();
    let o = bin(&["sweep", s(&f), "--out", s(&d.path().join("o"))]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = d.path().join("o");
    let man: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("sweep.json")).unwrap()).unwrap();
    assert_eq!(man["specs"], 12);
    assert_eq!(
        man["map"],
        serde_json::json!(["bandwidth_hz", "sampling.rate_hz"])
    );
    assert_eq!(
        man["map_values"][1],
        serde_json::json!([2000.0, 4000.0, 8000.0])
    );
    let rows = lines(&out);
    assert_eq!(rows[1]["inputs"]["sampling"]["discretization"], "zoh");
    assert_eq!(rows[2]["inputs"]["sampling"]["rate_hz"], 4000.0);
}

#[test]
fn bad_sampling_values_name_file_line_field_and_value() {
    let d = tempfile::tempdir().unwrap();
    for (sampling, line, field, says) in [
        (
            "sampling:\n  rate_hz: [1000, -5, 3000]\n",
            10,
            "sampling.rate_hz",
            "value 2 of 3",
        ),
        (
            "sampling:\n  rate_hz: 4000\n  delay_samples: [0, -1]\n",
            11,
            "sampling.delay_samples",
            "value 2 of 2",
        ),
        (
            "sampling:\n  rate_hz: [4000, 100]\n",
            10,
            "sampling.rate_hz",
            "Nyquist frequency 50 Hz",
        ),
        (
            "sampling:\n  rate_hz: 4000\n  discretization: [tustin, bilinear]\n",
            11,
            "sampling.discretization",
            "unknown discretization",
        ),
        (
            "sampling:\n  rate_hz: [4000, none]\n",
            10,
            "sampling.rate_hz",
            "value 2 of 2",
        ),
        (
            "sampling:\n  delay_samples: 1\n",
            9,
            "sampling.rate_hz",
            "missing",
        ),
        (
            "sampling:\n  rate_hz: 4000\n  discretization: matched\ncompensator: [none, {order: 2}]\n",
            12,
            "compensator",
            "value 2 of 2: with sampling: a decoupling compensator is not designed on a loop \
             discretized by `matched`",
        ),
        (
            "sampling:\n  rate_hz: 4000\ntolerances: [none, {A_pct: 5}]\n",
            11,
            "tolerances",
            "value 2 of 2: with sampling: a tolerance box",
        ),
        (
            "sampling:\n  rate_hz: 4000\nmap: [sampling.delay_samples]\n",
            11,
            "map",
            "sampling.rate_hz",
        ),
    ] {
        let f = d.path().join("bad.yaml");
        fs::write(&f, sweep_text(sampling)).unwrap();
        let o = bin(&["sweep", s(&f), "--out", s(&d.path().join("never"))]);
        let e = text(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{sampling}: {e}");
        assert!(e.contains(&format!("bad.yaml:{line}:")), "{sampling}: {e}");
        assert!(e.contains(&format!("field `{field}`")), "{sampling}: {e}");
        assert!(e.contains(says), "{sampling}: {e}");
        assert!(!d.path().join("never").exists());
    }
}

/// A sampled sweep with a compensator: each point's verdict is its synthesis's, the
/// compensator designed on the sampled loop (the record of the spec synthesized alone at
/// that rate), and the compensated cross error meets a limit the loop alone misses.
#[test]
fn a_compensator_is_designed_at_each_rate() {
    let d = tempfile::tempdir().unwrap();
    let requirements = "\
requirements:
  bandwidth_hz: 60
  gain_margin_db: 10
  phase_margin_deg: 45
  cross_error_pct: 0.2
  cross_error_band_hz: [0.1, 20]
  peak_db: 3
";
    let compensator = "compensator: {order: 2, band_hz: [0.1, 20], max_gain_db: 20}\n";
    let f = d.path().join("comp.yaml");
    fs::write(
        &f,
        format!(
            "name: comp_rates\ngyros: MG-4\n{requirements}{compensator}\
             sampling:\n  rate_hz: [1000, 4000]\n  delay_samples: 1\n"
        ),
    )
    .unwrap();
    let out = run_sweep(d.path(), &f, &[]);
    let rows = lines(&out);
    assert_eq!(rows.len(), 2);
    for (i, row) in rows.iter().enumerate() {
        let rate = row["inputs"]["sampling"]["rate_hz"].as_f64().unwrap();
        assert_eq!(row["compensator_designed"], true, "{row:#}");
        let bc = &row["metrics"]["band_cross"];
        let compensated = bc["compensated_worst_pct"].as_f64().unwrap();
        let alone = bc["loop_worst_pct"].as_f64().unwrap();
        assert!(alone > 0.2 && compensated < alone, "{bc}");
        // The same spec synthesized alone at this rate: the same verdict and cross error.
        let spec = d.path().join(format!("one{i}.yaml"));
        fs::write(
            &spec,
            format!(
                "name: one\ngyro: MG-4\n{requirements}{compensator}\
                 sampling: {{rate_hz: {rate:?}, delay_samples: 1}}\n"
            ),
        )
        .unwrap();
        let o = bin(&[
            s(&spec),
            "--out",
            s(&d.path().join(format!("one{i}"))),
            "--json",
        ]);
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let met = v["status"] == "met";
        assert_eq!(o.status.code(), Some(if met { 0 } else { 2 }), "{v:#}");
        assert_eq!(
            row["status"],
            if met { "met" } else { "infeasible" },
            "{row:#}"
        );
        let cross = v["checks"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["requirement"] == "cross_error_pct")
            .unwrap()["value"]
            .as_f64()
            .unwrap();
        let rec = row["metrics"]["cross_error_req_pct"].as_f64().unwrap();
        assert!((rec - cross).abs() <= 1e-9 * cross, "{rec} {cross}");
    }
    assert!(rows.iter().any(|r| r["status"] == "met"));
}
