//! Design reports: regenerated from the design file alone, byte for byte;
//! figures are well-formed SVG with labelled axes; `report`, `compare` and `bench` on the
//! command line.

use dtg_synth::report::{self, ReportOptions};
use dtg_synth::{format::yaml, output};
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_dtg-synth"))
}

const MG4_CATALOG: &str = "name: mg4-catalog\ngyro: MG-4\nloop: {K: 0.312, T1: 0.015, T2: 0.001}\n\
requirements: {bandwidth_hz: 20, gain_margin_db: 6, phase_margin_deg: 30, cross_error_pct: 10}\n";

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Every committed `results/<name>/design.yaml` regenerates its report.md, report.html and
/// figures byte for byte (the same code path as `dtg-synth report`).
#[test]
fn committed_results_regenerate_byte_for_byte() {
    let mut designs: Vec<PathBuf> = std::fs::read_dir(root().join("results"))
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .map(|e| e.path().join("design.yaml"))
                .filter(|p| p.is_file())
                .collect()
        })
        .unwrap_or_default();
    designs.sort();
    assert!(
        !designs.is_empty(),
        "no results/*/design.yaml: regenerate results (docs/development.md, \"Regenerating results\")"
    );
    for d in &designs {
        let text = std::fs::read_to_string(d).unwrap();
        let rep = output::report_files_of_text(
            &d.display().to_string(),
            &text,
            &ReportOptions::default(),
        )
        .unwrap_or_else(|e| panic!("{}: {e}", d.display()));
        let dir = d.parent().unwrap();
        for (name, content) in &rep.files {
            let committed = std::fs::read(dir.join(name))
                .unwrap_or_else(|e| panic!("{}/{name}: {e} (regenerate results)", dir.display()));
            assert!(
                committed == content.as_bytes(),
                "{}/{name} differs from what its design.yaml gives now: regenerate results \
                 (docs/development.md, \"Regenerating results\")",
                dir.display()
            );
        }
    }
}

/// Well-formed XML with an `<svg>` root and a viewBox; returns the text of its `<text>`
/// elements.
fn svg_texts(svg: &str, what: &str) -> Vec<String> {
    let doc = roxmltree::Document::parse(svg).unwrap_or_else(|e| panic!("{what}: {e}"));
    let r = doc.root_element();
    assert_eq!(r.tag_name().name(), "svg", "{what}");
    assert!(r.attribute("viewBox").is_some(), "{what}: no viewBox");
    assert!(
        doc.descendants().any(|n| n.has_tag_name("polyline")),
        "{what}: no curve"
    );
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text().map(|t| t.trim().to_string()))
        .collect()
}

/// The root shows the figure at its displayed size with a viewBox 8 or more times larger
/// in both directions (the same factor): sub-pixel coordinates from whole canvas units.
fn displayed_size_and_view_box(svg: &str, what: &str) {
    let doc = roxmltree::Document::parse(svg).unwrap();
    let r = doc.root_element();
    let num = |a: &str| -> f64 { r.attribute(a).unwrap().parse().unwrap() };
    let vb: Vec<f64> = r
        .attribute("viewBox")
        .unwrap()
        .split_whitespace()
        .map(|v| v.parse().unwrap())
        .collect();
    let (w, h) = (num("width"), num("height"));
    assert_eq!(&vb[..2], &[0.0, 0.0], "{what}");
    let (kx, ky) = (vb[2] / w, vb[3] / h);
    assert!(
        kx >= 8.0 && (kx - ky).abs() < 1e-9,
        "{what}: {w}x{h} vs {vb:?}"
    );
    assert!((400.0..=1400.0).contains(&w), "{what}: displayed width {w}");
    // every stroke is at least one displayed pixel wide and every font at least 8
    // displayed pixels: no size was left in canvas units
    for n in doc.descendants().filter(|n| n.is_element()) {
        // (a filled shape without stroke, `stroke="none"`, draws no line at all)
        if let Some(sw) = n
            .attribute("stroke-width")
            .filter(|_| n.attribute("stroke") != Some("none"))
        {
            let sw: f64 = sw.parse().unwrap();
            assert!(sw >= kx, "{what}: stroke-width {sw} < 1 px in {n:?}");
        }
        if let Some(fs) = n.attribute("font-size") {
            let fs: f64 = fs.parse().unwrap();
            assert!(fs >= 8.0 * kx, "{what}: font-size {fs} < 8 px");
        }
    }
}

fn check_figures(files: &[(String, String)], what: &str) {
    let get = |n: &str| {
        &files
            .iter()
            .find(|(f, _)| f == n)
            .unwrap_or_else(|| panic!("{what}: no {n}"))
            .1
    };
    // every axis has a label with its unit
    let wanted: [(&str, &[&str]); 7] = [
        (
            "nichols.svg",
            &["open-loop phase arg L_x, deg", "open-loop gain |L_x|, dB"],
        ),
        ("sensitivity.svg", &["frequency, Hz", "sigma_max, dB"]),
        (
            "bode.svg",
            &["frequency, Hz", "magnitude, dB", "phase, deg"],
        ),
        (
            "margin.svg",
            &[
                "frequency, Hz",
                "gain of L_x, dB",
                "phase of L_x, deg",
                "GM = ",
                "PM = ",
            ],
        ),
        ("nyquist.svg", &["Re L_x (1;", "Im L_x (1;", "0 dB"]),
        (
            "cross_error.svg",
            &["frequency, Hz", "cross-channel error, % of the input rate"],
        ),
        ("step.svg", &["time, ms", "(°/s)/(°/s)"]),
    ];
    for (name, labels) in wanted {
        displayed_size_and_view_box(get(name), &format!("{what}/{name}"));
        let texts = svg_texts(get(name), &format!("{what}/{name}"));
        for l in labels {
            assert!(
                texts.iter().any(|t| t.contains(l)),
                "{what}/{name}: no label {l:?} in {texts:?}"
            );
        }
        // tick labels are numbers
        assert!(
            texts
                .iter()
                .filter(|t| t.trim_start_matches('-').parse::<f64>().is_ok())
                .count()
                >= 6,
            "{what}/{name}: too few numeric ticks"
        );
    }
}

#[test]
fn figures_are_well_formed_svg_with_units_and_the_html_is_self_contained() {
    let rep = output::report_files_of_text("x/design.yaml", MG4_CATALOG, &ReportOptions::default())
        .unwrap();
    check_figures(&rep.files, "mg4-catalog");
    let names: Vec<&str> = rep.files.iter().map(|f| f.0.as_str()).collect();
    assert_eq!(
        names,
        [
            "report.md",
            "report.html",
            "cross_error.svg",
            "bode.svg",
            "margin.svg",
            "nyquist.svg",
            "step.svg",
            "nichols.svg",
            "sensitivity.svg"
        ]
    );
    let html = &rep.files[1].1;
    assert_eq!(html.matches("<svg ").count(), 7);
    assert_eq!(html.matches("</svg>").count(), 7);
    for external in [
        "<img", "<link", "<script", "src=", "href=", "@import", "url(",
    ] {
        assert!(!html.contains(external), "report.html refers to {external}");
    }
    // each inline figure is the SVG file itself
    for (name, svg) in &rep.files[2..] {
        assert!(html.contains(svg.trim_end()), "{name} not inline");
    }
    // the markdown refers to the four files beside it
    let md = &rep.files[0].1;
    for f in report::FIGURE_FILES {
        assert!(md.contains(&format!("]({f})")), "{f} not in report.md");
    }
    // and every committed SVG of results/ parses too
    for e in std::fs::read_dir(root().join("results"))
        .into_iter()
        .flatten()
        .flatten()
    {
        for f in report::FIGURE_FILES {
            let p = e.path().join(f);
            if p.is_file() {
                svg_texts(
                    &std::fs::read_to_string(&p).unwrap(),
                    &p.display().to_string(),
                );
            }
        }
    }
}

#[test]
fn report_is_deterministic_and_path_independent() {
    let a = output::report_files_of_text("a/design.yaml", MG4_CATALOG, &ReportOptions::default())
        .unwrap();
    let b = output::report_files_of_text(
        "/elsewhere/deep/design.yaml",
        MG4_CATALOG,
        &ReportOptions::default(),
    )
    .unwrap();
    assert_eq!(a.files, b.files);
    assert!(a.met);
    let md = &a.files[0].1;
    // requirement table with limit, achieved, margin and the catalog loop beside
    assert!(md.contains(
        "| requirement | unit | limit | achieved | margin to the limit | result | binds | catalog loop |"
    ));
    assert!(
        md.contains("| `cross_error_pct` | % | <= 10.00 | 7.413 | +2.587 | pass |"),
        "{md}"
    );
    for s in [
        "## Closed-loop poles",
        "## Stability margins",
        "## Test-bench plan",
        "## Search record",
        "This design is the catalog loop itself",
        "None: this design file was not written by the synthesis",
    ] {
        assert!(md.contains(s), "no {s:?}");
    }
}

/// A synthesized design with a compensator: its report shows the compensated outputs
/// and the loop alone, the discrete form and the search record, from the file alone.
#[test]
fn synthesized_compensated_design_report() {
    let dir = tempfile::tempdir().unwrap();
    let (r, summary) =
        output::run_spec(&root().join("specs/mg4_comp.yaml"), Some(dir.path())).unwrap();
    assert!(r.met);
    assert!(summary.contains("report.html"));
    let mut written: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    written.sort();
    assert_eq!(
        written,
        [
            "bode.svg",
            "cross_error.svg",
            "design.yaml",
            "margin.svg",
            "nichols.svg",
            "nyquist.svg",
            "report.html",
            "report.md",
            "sensitivity.svg",
            "step.svg"
        ]
    );
    let md = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
    for s in [
        "### Decoupling compensator",
        "Discrete form for firmware (tustin, 10000 Hz)",
        "| input: rate on x | compensated outputs | loop alone | catalog loop |",
        "worst cross error over 0.1-20 Hz",
        "convex_solves",
        "Status recorded by the synthesis: `met`",
    ] {
        assert!(md.contains(s), "no {s:?}");
    }
    let rep = output::report_files_of_text(
        &dir.path().join("design.yaml").display().to_string(),
        &std::fs::read_to_string(dir.path().join("design.yaml")).unwrap(),
        &ReportOptions::default(),
    )
    .unwrap();
    check_figures(&rep.files, "mg4_comp");
    // the cross-error figure starts at or below the band's lower edge (0.1 Hz) and goes
    // past the nutation frequency H/A of MG-4 (~477 Hz): decade ticks 0.1 and 1000
    let cross = &rep
        .files
        .iter()
        .find(|f| f.0 == "cross_error.svg")
        .unwrap()
        .1;
    let ticks = svg_texts(cross, "mg4_comp/cross_error.svg");
    for t in ["0.1", "1000"] {
        assert!(ticks.iter().any(|x| x == t), "no tick {t} in {ticks:?}");
    }
    // `dtg-synth report` regenerates the same bytes into another folder
    let out = tempfile::tempdir().unwrap();
    let o = bin()
        .args(["report"])
        .arg(dir.path().join("design.yaml"))
        .arg("--out")
        .arg(out.path())
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    for (name, content) in &rep.files {
        assert_eq!(
            std::fs::read_to_string(out.path().join(name)).unwrap(),
            *content,
            "{name}"
        );
        assert_eq!(
            std::fs::read_to_string(dir.path().join(name)).unwrap(),
            *content,
            "{name}"
        );
    }
}

#[test]
fn report_cli_exit_codes_and_adc_file() {
    let dir = tempfile::tempdir().unwrap();
    let d = write(dir.path(), "d.yaml", MG4_CATALOG);
    let o = bin().args(["report"]).arg(&d).output().unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(dir.path().join("report.html").is_file());
    // not met: exit 2, the report is still written
    let strict = write(
        dir.path(),
        "strict.yaml",
        &MG4_CATALOG.replace("cross_error_pct: 10", "cross_error_pct: 5"),
    );
    let out2 = dir.path().join("strict");
    let o = bin()
        .args(["report"])
        .arg(&strict)
        .arg("--out")
        .arg(&out2)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let md = std::fs::read_to_string(out2.join("report.md")).unwrap();
    assert!(
        md.starts_with("# mg4-catalog: NOT MET\n")
            && md.contains("**Verdict: NOT MET**")
            && md.contains("short by 2.41 %"),
        "{md}"
    );
    // extra ADC modules
    let adc = write(
        dir.path(),
        "adc.yaml",
        "adc_modules:\n  - name: Bench-ADC 24\n    bits: 24\n    ranges_v: [10, 2.5]\n    max_sample_rate_hz: 250000\n",
    );
    let out3 = dir.path().join("adc");
    let o = bin()
        .args(["report"])
        .arg(&d)
        .arg("--out")
        .arg(&out3)
        .arg("--adc")
        .arg(&adc)
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let md = std::fs::read_to_string(out3.join("report.md")).unwrap();
    // 24 bit: ±2.5 V at 1-10 Hz (U main <= 2.4 V); the whole test needs ±10 V (2.678 V
    // at 20 Hz): 2·10/2^24 V = 1.192e-3 mV <= 0.0424 mV.
    assert!(
        md.contains(
            "| 1 | 1.592 | 10.00 | wanted rate | 2.020 | 4.242 | 0.2106 | 0.04242 | 2 | \
             QMBox17-16 (±5 V), Bench-ADC 24 (±2.5 V) |"
        ),
        "{md}"
    );
    assert!(
        md.contains(
            "| Bench-ADC 24 | 24 | ±10 | 0.001192 (0.00119) | 250 | yes | yes | yes | **yes** |"
        ),
        "{md}"
    );
    assert!(md.contains("and 1 from `"), "{md}");
    // a bad ADC file: input error naming file, field and line
    let bad = write(
        dir.path(),
        "bad.yaml",
        "adc_modules:\n  - name: X\n    bits: 12\n    ranges_v: [10, -1]\n    max_sample_rate_hz: 1000\n",
    );
    let o = bin()
        .args(["report"])
        .arg(&d)
        .arg("--adc")
        .arg(&bad)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("bad.yaml:4: field `adc_modules.1.ranges_v`: element 2: must be > 0"),
        "{err}"
    );
    // a missing design file: exit 1
    let o = bin()
        .args(["report", "/no/such/design.yaml"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("file not found"));
}

#[test]
fn adc_file_parsing() {
    let m = yaml::parse_adcs(
        "a.yaml",
        "adc_modules:\n- {name: A, bits: 16, ranges_v: [5], resolution_mv: [0.2], max_sample_rate_hz: 1e6, note: n}\n",
    )
    .unwrap();
    assert_eq!(m.len(), 1);
    assert_eq!(m[0].resolution_mv, [0.2]);
    assert_eq!(m[0].note.as_deref(), Some("n"));
    for (text, msg) in [
        ("adc_modules: []\n", "non-empty list"),
        ("adc_modules:\n- {name: A, bits: 16.5, ranges_v: [5], max_sample_rate_hz: 1}\n", "integer from 1 to 32"),
        ("adc_modules:\n- {name: A, bits: 16, ranges_v: [5], resolution_mv: [1, 2], max_sample_rate_hz: 1}\n", "one resolution per range"),
        ("adc_modules:\n- {name: A, bits: 16, ranges_v: [5]}\n", "missing required key `max_sample_rate_hz`"),
        ("adc_modules:\n- {name: A, bits: 16, ranges_v: [5], max_sample_rate_hz: 1, rate: 2}\n", "unknown key"),
        ("adcs: []\n", "unknown key"),
    ] {
        let e = yaml::parse_adcs("a.yaml", text).unwrap_err();
        assert!(e.to_string().contains(msg), "{text}: {e}");
    }
}

#[test]
fn compare_cli() {
    let dir = tempfile::tempdir().unwrap();
    let a = write(dir.path(), "a.yaml", MG4_CATALOG);
    let b = write(
        dir.path(),
        "b.yaml",
        "name: gvk16-catalog\ngyro: GVK-16\nloop: {K: 0.559, T1: 0.03, T2: 0.0015}\n",
    );
    let out = dir.path().join("cmp");
    let o = bin()
        .arg("compare")
        .arg(&a)
        .arg(&b)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("A: mg4-catalog") && text.contains("B: gvk16-catalog"));
    assert!(text.contains("cross error at 20 Hz, %"));
    let line = text
        .lines()
        .find(|l| l.starts_with("cross error at 20 Hz"))
        .unwrap();
    assert!(line.contains("7.413"), "{line}");
    let md = std::fs::read_to_string(out.join("compare.md")).unwrap();
    assert!(md.contains("## Requirements of A (mg4-catalog), checked on both"));
    let mut files = Vec::new();
    for f in report::FIGURE_FILES {
        files.push((f.to_string(), std::fs::read_to_string(out.join(f)).unwrap()));
    }
    check_figures(&files, "compare");
    assert!(std::fs::read_to_string(out.join("compare.html"))
        .unwrap()
        .contains("<svg "));
    // a bad file: exit 1
    let o = bin()
        .arg("compare")
        .arg(&a)
        .arg(dir.path().join("none.yaml"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
}

#[test]
fn bench_cli_paper_example_and_overrides() {
    let o = bin().args(["bench", "--json"]).output().unwrap();
    assert_eq!(o.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["inputs_are_the_papers"], true);
    let r = &v["results"];
    // hand values (tests/testbench.rs): k = 1.9566553104 N·m/rad; 1041.7112945 Hz radial;
    // 491.0645753 Hz vertical (Euler-Bernoulli), 423.1638411 Hz with shear.
    let close = |x: &serde_json::Value, want: f64| {
        let x = x.as_f64().unwrap();
        assert!((x - want).abs() < 1e-8 * want, "{x} vs {want}");
    };
    close(&r["angular_stiffness_n_m_per_rad"], 1.9566553104);
    close(&r["radial_natural_hz"], 1041.7112945);
    close(&r["vertical_natural_hz"], 491.0645753);
    close(&r["vertical_natural_shear_corrected_hz"], 423.1638411);
    assert!(r["angular_natural_hz"].is_null());
    // J_p = k/(2π·20)² = 1.9566553104/15791.367042 = 1.239066450e-4 kg·m²
    close(&r["platform_inertia_for_20_hz_kg_m2"], 1.239066450e-4);
    let cmp = v["comparison"].as_array().unwrap();
    assert_eq!(cmp[0]["paper"], 2.9);
    // 2.9/1.9566553104 = 1.48212 → 2.9/(1.9566553104/4) = 5.928 strips
    assert!(cmp[0]["note"].as_str().unwrap().contains("5.928 strips"));
    assert_eq!(cmp[3]["paper"], 1042.0);
    assert_eq!(cmp[4]["paper"], 466.0);
    // text form, with an inertia: f = 7.0400751422 Hz for J_p = 1e-3 kg·m²
    let o = bin()
        .args(["bench", "--platform-inertia-kg-m2", "1e-3"])
        .output()
        .unwrap();
    let t = String::from_utf8_lossy(&o.stdout);
    assert!(t.contains("inputs differ from the paper's example"));
    assert!(
        t.contains("angular natural frequency") && t.contains("7.0401 Hz"),
        "{t}"
    );
    // thicker strip: k ∝ h³
    let o = bin()
        .args(["bench", "--json", "--strip-thickness-m", "0.306e-3"])
        .output()
        .unwrap();
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    close(
        &v["results"]["angular_stiffness_n_m_per_rad"],
        8.0 * 1.9566553104,
    );
    // bad input: exit 1
    let o = bin()
        .args(["bench", "--platform-mass-kg", "0"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--platform-mass-kg: must be"));
}

/// The margin figure lists exactly the verifier's loop-at-a-time crossings of the design
/// (positive frequencies), and its title gives the verifier's minimum margins.
#[test]
fn margin_figure_lists_the_verifiers_crossings() {
    use dtg_synth::util::fmt::{fixed, sig};
    let rep = output::report_files_of_text("x/design.yaml", MG4_CATALOG, &ReportOptions::default())
        .unwrap();
    let svg = &rep.files.iter().find(|f| f.0 == "margin.svg").unwrap().1;
    let texts = svg_texts(svg, "margin.svg");
    let e = dtg_synth::model::catalog::find("MG-4").unwrap();
    let rs = dtg_synth::model::RateSensor::new(e.gyro, e.lp);
    let m = dtg_synth::verify::loop_at_a_time_margins(&rs);
    let mut want: Vec<String> = Vec::new();
    // phase margins unsigned (distance to -180° mod 360), the crossings within 10 % of
    // the nutation frequency H/(2πA) above the first one named re-crossings
    let nut_hz = rs.gyro.h / rs.gyro.a / std::f64::consts::TAU;
    let first = m.gain_crossings[0].freq_hz;
    for g in m.gain_crossings.iter().filter(|g| g.freq_hz > 0.0) {
        let near = g.freq_hz > first && (g.freq_hz / nut_hz - 1.0).abs() <= 0.1;
        want.push(format!(
            "{} {} Hz: PM {} deg",
            if near {
                "nutation re-crossing"
            } else {
                "gain crossover"
            },
            sig(g.freq_hz, 4),
            fixed(
                ((g.phase_margin_deg + 180.0).rem_euclid(360.0) - 180.0).abs(),
                1
            )
        ));
    }
    assert_eq!(
        want.len(),
        3,
        "MG-4's catalog loop: crossover and two re-crossings"
    );
    for p in m.phase_crossings.iter().filter(|p| p.freq_hz > 0.0) {
        want.push(format!(
            "phase crossover {} Hz: GM {} dB",
            sig(p.freq_hz, 4),
            fixed(p.gain_margin_db, 2)
        ));
    }
    let listed: Vec<&String> = texts
        .iter()
        .filter(|t| {
            [
                "gain crossover ",
                "nutation re-crossing ",
                "phase crossover ",
            ]
            .iter()
            .any(|p| t.starts_with(p))
        })
        .collect();
    assert_eq!(listed, want.iter().collect::<Vec<_>>());
    let title = format!(
        "GM = {} dB (at {} Hz), PM = {} deg (at {} Hz)",
        fixed(m.gain_margin_db.unwrap(), 2),
        sig(m.gain_margin_hz.unwrap(), 4),
        fixed(m.phase_margin_deg.unwrap(), 1),
        sig(m.phase_margin_hz.unwrap(), 4)
    );
    assert!(
        texts.iter().any(|t| t.contains(&title)),
        "{title} not in {texts:?}"
    );
}

/// The report reads verdict first: the title and first paragraph give the verdict, then
/// the catalog line, the requirements (binding rows flagged), the cross-error figure;
/// the search record, poles, bench plan and provenance sit in the appendix at the end.
/// Phase margins are unsigned, nutation re-crossings named, the nutation frequency
/// written H/(2πA).
#[test]
fn report_reads_verdict_first_with_one_margin_definition() {
    let dir = root().join("results/mg4");
    let text = std::fs::read_to_string(dir.join("design.yaml")).unwrap();
    let rep =
        output::report_files_of_text("design.yaml", &text, &ReportOptions::default()).unwrap();
    let md = &rep.files[0].1;
    assert!(md.starts_with("# mg4: met\n\n**Verdict: met**"), "{md}");
    let at = |s: &str| md.find(s).unwrap_or_else(|| panic!("no {s:?}"));
    assert!(at("**Verdict: met**") < at("Against the catalog loop (Table 1) of MG-4"));
    assert!(at("Against the catalog loop") < at("## Requirements"));
    assert!(at("## Requirements") < at("![cross_error.svg]"));
    assert!(at("![cross_error.svg]") < at("## Loop"));
    assert!(at("## Loop") < at("![bode.svg]"));
    let appendix = at("## Appendix");
    for s in [
        "### Search record",
        "### Closed-loop poles",
        "### Test-bench plan",
        "### Provenance",
    ] {
        assert!(at(s) > appendix, "{s} before the appendix");
    }
    // binding rows flagged: mg4's bandwidth, disk margin and settling time bind (the first
    // and last polished onto their limits, to a margin of rounding size)
    let row = |key: &str| {
        md.lines()
            .find(|l| l.starts_with(&format!("| `{key}` |")))
            .unwrap_or_else(|| panic!("no row {key}"))
    };
    for key in ["bandwidth_hz", "disk_margin_deg", "settling_time_s"] {
        assert!(row(key).contains("| pass | **binds** |"), "{}", row(key));
    }
    assert!(row("bandwidth_hz").starts_with("| `bandwidth_hz` | Hz | >= 60.00 | 60.00 | +"));
    assert!(row("settling_time_s").starts_with("| `settling_time_s` | s | <= 0.2000 | 0.2000 | +"));
    assert!(md
        .contains("| `disk_margin_deg` | deg | >= 40.00 | 40.01 | +0.008841 | pass | **binds** |"));
    assert!(md.contains("| `phase_margin_deg` | deg | >= 45.00 | 65.83 | +20.83 | pass |  |"));
    // one phase-margin definition: unsigned, nutation re-crossings named
    assert!(
        !md.contains("phase margin -") && !md.contains("H/A ="),
        "{md}"
    );
    assert!(md.contains("nutation H/(2πA) = 477.46 Hz"));
    assert!(
        md.contains("| nutation re-crossing (\\|L_x\\| = 1) | 472.159 | phase margin 80.35 deg |")
    );
    let margin = &rep.files.iter().find(|f| f.0 == "margin.svg").unwrap().1;
    assert!(
        margin.contains("nutation re-crossing, 80.3 deg"),
        "margin.svg"
    );
    assert!(!margin.contains("PM -"));
}

/// A design with tolerances leads with its worst case over the box; a compensated design
/// without tolerances says how its fixed compensator holds over the default manufacturing
/// box (MG-4's does not: the cross error exceeds 0.2 % at A +5 %, H -2 %).
#[test]
fn worst_case_comes_first() {
    let rep_of = |d: &str| {
        let text =
            std::fs::read_to_string(root().join("results").join(d).join("design.yaml")).unwrap();
        output::report_files_of_text("design.yaml", &text, &ReportOptions::default())
            .unwrap()
            .files[0]
            .1
            .clone()
    };
    let md = rep_of("mg4_robust");
    let w = md
        .find("**Worst case over the tolerance box** (A ±5 %, H ±2 %")
        .unwrap();
    assert!(w < md.find("## Requirements").unwrap());
    assert!(
        md[w..].starts_with(
            "**Worst case over the tolerance box** (A ±5 %, H ±2 %, K ±0 %; 81 plants"
        ),
        "{}",
        &md[w..w + 300]
    );
    assert!(md[w..].contains("`cross_error_pct` 0.3340 % against <= 0.3500 %"));
    let md = rep_of("mg4_comp");
    let w = md
        .find("**Over the default manufacturing tolerances**")
        .unwrap();
    assert!(w < md.find("## Requirements").unwrap());
    let line = &md[w..md[w..].find('\n').unwrap() + w];
    assert!(
        line.contains("**the design does not hold on every unit"),
        "{line}"
    );
    assert!(
        line.contains("`cross_error_pct` 0.3365 % against <= 0.2000 %"),
        "{line}"
    );
    // the first line is the honest verdict: not met over the box, met only nominally
    assert!(
        md.starts_with(
            "# mg4_comp: NOT MET over the default manufacturing tolerances (met nominally)\n\n\
             **Verdict: NOT MET over the default manufacturing tolerances** — all 10 \
             requirements pass on the nominal plant (re-verified), but 4 fail on some unit \
             inside the box: `cross_error_pct`, `disk_margin_deg`, `sensitivity_peak_db`, \
             `settling_time_s`"
        ),
        "{}",
        &md[..400.min(md.len())]
    );
    let md = rep_of("mg4_robust");
    assert!(
        md.starts_with("# mg4_robust: met\n\n**Verdict: met**"),
        "{}",
        &md[..300]
    );
}

/// Every committed design's title says "met" only when its report shows no failure:
/// neither nominal nor over a tolerance box (recorded or the default manufacturing box).
#[test]
fn no_title_says_met_over_a_failing_box() {
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(root().join("results"))
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.join("design.yaml").is_file())
        .collect();
    dirs.sort();
    assert!(dirs.len() >= 10, "{dirs:?}");
    for d in &dirs {
        let text = std::fs::read_to_string(d.join("design.yaml")).unwrap();
        let md = output::report_files_of_text("design.yaml", &text, &ReportOptions::default())
            .unwrap()
            .files[0]
            .1
            .clone();
        let title = md.lines().next().unwrap();
        let opening: String = md.split("## Requirements").next().unwrap().into();
        let box_fails = opening.contains("**the design does not hold on every unit")
            || opening.contains("requirement(s) fail**")
            || opening.contains("**some plants of the box are unstable**");
        let nominal_fails =
            opening.contains("**Verdict: NOT MET**") || opening.contains("**Verdict: infeasible**");
        let says_met = title.ends_with(": met");
        assert_eq!(
            says_met,
            !box_fails && !nominal_fails,
            "{}: {title}\n{opening}",
            d.display()
        );
        if box_fails && !nominal_fails {
            assert!(
                title.contains("NOT MET over the"),
                "{}: {title}",
                d.display()
            );
        }
    }
}

/// A design on a search bound, or whose slowest mode is far slower than the catalog
/// loop's, is flagged before the requirements with its times to ±2 % and ±0.1 % (the
/// design file's own figures); a design without either is not.
#[test]
fn slow_creep_is_flagged_first() {
    let rep_of = |d: &str| {
        let text =
            std::fs::read_to_string(root().join("results").join(d).join("design.yaml")).unwrap();
        let doc: serde_yaml::Value = serde_yaml::from_str(&text).unwrap();
        let md = output::report_files_of_text("design.yaml", &text, &ReportOptions::default())
            .unwrap()
            .files[0]
            .1
            .clone();
        (doc, md)
    };
    let sig3 = |x: f64| dtg_synth::util::fmt::sig(x, 3);
    // mg4_classic: classical requirements only, no settling limit
    let (doc, md) = rep_of("mg4_classic");
    let step = &doc["metrics"];
    let t01 = step["settling_time_0p1_pct_s"].as_f64().unwrap();
    let t2 = step["settling_time_s"].as_f64().unwrap();
    assert!(
        t01 > 10.0 * t2,
        "the mg4_classic design creeps: {t2} s, {t01} s"
    );
    let at = md
        .find("Slow creep:")
        .expect("mg4_classic sits on search.T1: flagged");
    assert!(at < md.find("## Requirements").unwrap());
    let para = &md[at..at + md[at..].find('\n').unwrap()];
    assert!(
        para.contains(&format!("±2 % at {} s", sig3(t2)))
            && para.contains(&format!("±0.1 % only at {} s", sig3(t01)))
            && para.contains("search bound search.T1"),
        "{para}"
    );
    // Every shipped design: flagged exactly when it sits on a search bound or its slowest
    // mode (design.yaml's poles) decays 3 times slower than the catalog loop's.
    let slowest = |poles: &serde_yaml::Value| {
        -poles
            .as_sequence()
            .unwrap()
            .iter()
            .map(|p| p["re"].as_f64().unwrap())
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let mut flagged = 0;
    for e in std::fs::read_dir(root().join("results")).unwrap() {
        let d = e.unwrap().file_name().to_string_lossy().to_string();
        if !root().join("results").join(&d).join("design.yaml").exists() {
            continue;
        }
        let (doc, md) = rep_of(&d);
        if doc["status"].as_str() != Some("met") {
            continue;
        }
        let bounded = doc["active_constraints"]
            .as_sequence()
            .into_iter()
            .flatten()
            .any(|a| {
                a["constraint"]
                    .as_str()
                    .unwrap_or("")
                    .starts_with("search.")
            });
        let cat = &doc["catalog_metrics"]["metrics"]["poles"];
        let slower = !cat.is_null() && 3.0 * slowest(&doc["metrics"]["poles"]) < slowest(cat);
        assert_eq!(md.contains("Slow creep:"), bounded || slower, "{d}");
        flagged += usize::from(bounded || slower);
    }
    assert!(flagged >= 1, "{flagged}");
}

/// The step figure marks the verifier's step metrics (as the design file records them:
/// overshoot, settling to ±2 % and ±0.1 %) and draws the cross channel; the Nyquist figure
/// states the encirclement count of each loop, zero for the stable mg4_comp and its
/// catalog loop; the Nichols chart's phase ticks are every 45°.
#[test]
fn step_nyquist_nichols_state_the_verifiers_figures() {
    let text = std::fs::read_to_string(root().join("results/mg4_comp/design.yaml")).unwrap();
    let doc: serde_yaml::Value = serde_yaml::from_str(&text).unwrap();
    let rep =
        output::report_files_of_text("design.yaml", &text, &ReportOptions::default()).unwrap();
    let file = |n: &str| &rep.files.iter().find(|f| f.0 == n).unwrap().1;
    let step = svg_texts(file("step.svg"), "step.svg");
    let m = &doc["metrics"];
    let ms = |k: &str| m[k].as_f64().unwrap() * 1e3;
    // the compensated outputs' overshoot and settling times, as design.yaml records them
    let sig3 = |x: f64| dtg_synth::util::fmt::sig(x, 3);
    let line = format!(
        "this design, compensated outputs: overshoot {} %, ±2 % at {} ms, ±0.1 % at {} ms",
        sig3(m["overshoot_pct"].as_f64().unwrap()),
        sig3(ms("settling_time_s")),
        sig3(ms("settling_time_0p1_pct_s"))
    );
    assert!(step.contains(&line), "{line:?} not in {step:?}");
    assert!(
        step.iter()
            .any(|t| t.starts_with("Cross channel: w_y,meas")),
        "{step:?}"
    );
    assert!(step
        .iter()
        .any(|t| t.starts_with("this design, loop alone: overshoot")));
    let nyq = svg_texts(file("nyquist.svg"), "nyquist.svg");
    assert!(
        nyq.contains(&"this design: N = 0 - 0 = 0, stable".to_string()),
        "{nyq:?}"
    );
    assert!(nyq.contains(&"catalog loop (Table 1): N = 0 - 0 = 0, stable".to_string()));
    let nic = svg_texts(file("nichols.svg"), "nichols.svg");
    for t in [
        "-360", "-315", "-270", "-225", "-180", "-135", "-90", "-45", "0",
    ] {
        assert!(nic.iter().any(|s| s == t), "no phase tick {t} in {nic:?}");
    }
    assert!(!nic.iter().any(|s| s == "-350" || s == "-300"), "{nic:?}");
}
