//! The bench suspension calculator (`dtg-synth bench`, eq. 7).

use crate::model::testbench::{self as tb, SuspensionInputs};
use crate::util::fmt::{fixed, num, opt, sci, sig};
use serde_json::{json, Value};
use std::fmt::Write as _;

/// `dtg-synth bench`: the suspension of the rotary-vibration bench (eq. 7 and the linear
/// stiffnesses, [`crate::model::testbench::suspension`]) for `p`, beside the paper's stated
/// figures; text, or JSON when `json`.
pub fn bench_text(p: &SuspensionInputs, json: bool) -> String {
    if json {
        bench_json(p)
    } else {
        bench_plain(p)
    }
}

/// `dtg-synth bench --json`: inputs, results, the paper's figures and the comparison.
fn bench_json(p: &SuspensionInputs) -> String {
    let r = tb::suspension(p);
    let cmp = tb::compare_with_paper(p, &r);
    let is_paper = *p == tb::paper_example();
    let k = r.angular_stiffness_n_m_per_rad;
    let j2 = tb::inertia_for_frequency(k, 2.0);
    let j20 = tb::inertia_for_frequency(k, 20.0);
    let v = json!({
        "inputs": serde_json::to_value(p).unwrap_or(Value::Null),
        "inputs_are_the_papers": is_paper,
        "results": {
            "section_inertia_in_plane_m4": num(r.section_inertia_in_plane_m4),
            "section_inertia_out_of_plane_m4": num(r.section_inertia_out_of_plane_m4),
            "strip_angular_stiffness_n_m_per_rad": num(r.strip_angular_stiffness_n_m_per_rad),
            "angular_stiffness_n_m_per_rad": num(k),
            "strip_axial_stiffness_n_per_m": num(r.strip_axial_stiffness_n_per_m),
            "radial_stiffness_n_per_m": num(r.radial_stiffness_n_per_m),
            "vertical_stiffness_n_per_m": num(r.vertical_stiffness_n_per_m),
            "vertical_stiffness_shear_corrected_n_per_m": num(r.vertical_stiffness_shear_corrected_n_per_m),
            "angular_natural_hz": opt(r.angular_natural_hz),
            "radial_natural_hz": num(r.radial_natural_hz),
            "vertical_natural_hz": num(r.vertical_natural_hz),
            "vertical_natural_shear_corrected_hz": num(r.vertical_natural_shear_corrected_hz),
            "platform_inertia_for_2_hz_kg_m2": num(j2),
            "platform_inertia_for_20_hz_kg_m2": num(j20),
        },
        "paper_stated": serde_json::to_value(tb::paper_stated()).unwrap_or(Value::Null),
        "comparison": cmp.iter().map(|c| json!({
            "quantity": c.quantity, "unit": c.unit, "computed": num(c.computed),
            "paper": num(c.paper), "ratio": num(c.ratio), "note": c.note,
        })).collect::<Vec<_>>(),
    });
    let mut s = serde_json::to_string_pretty(&v).unwrap_or_else(|_| "null".into());
    s.push('\n');
    s
}

/// `dtg-synth bench`: inputs, results and the comparison with the paper, as text.
fn bench_plain(p: &SuspensionInputs) -> String {
    let r = tb::suspension(p);
    let cmp = tb::compare_with_paper(p, &r);
    let is_paper = *p == tb::paper_example();
    let k = r.angular_stiffness_n_m_per_rad;
    let j2 = tb::inertia_for_frequency(k, 2.0);
    let j20 = tb::inertia_for_frequency(k, 20.0);
    let mut o = String::new();
    let _ = writeln!(
        o,
        "rotary-vibration bench suspension (paper, eq. 7 and Fig. 6-7): {} strips clamped \
         between the base and the platform rim{}",
        p.strips,
        if is_paper {
            "; the paper's inputs"
        } else {
            "; inputs differ from the paper's example"
        }
    );
    inputs_text(&mut o, p);
    let _ = writeln!(o, "results:");
    let res = [
        ("J_z = b·h³/12", sci(r.section_inertia_in_plane_m4, 4), "m⁴"),
        ("angular stiffness k (eq. 7)", sig(k, 4), "N·m/rad"),
        (
            "radial stiffness",
            sci(r.radial_stiffness_n_per_m, 4),
            "N/m",
        ),
        (
            "vertical stiffness",
            sci(r.vertical_stiffness_n_per_m, 4),
            "N/m (Euler-Bernoulli)",
        ),
        (
            "  with shear (Timoshenko)",
            sci(r.vertical_stiffness_shear_corrected_n_per_m, 4),
            "N/m",
        ),
        (
            "radial natural frequency",
            sig(r.radial_natural_hz, 5),
            "Hz",
        ),
        (
            "vertical natural frequency",
            sig(r.vertical_natural_hz, 5),
            "Hz (Euler-Bernoulli)",
        ),
        (
            "  with shear (Timoshenko)",
            sig(r.vertical_natural_shear_corrected_hz, 5),
            "Hz",
        ),
        (
            "angular natural frequency",
            r.angular_natural_hz
                .map(|f| sig(f, 5))
                .unwrap_or_else(|| "-".into()),
            if r.angular_natural_hz.is_some() {
                "Hz"
            } else {
                "(give --platform-inertia-kg-m2)"
            },
        ),
        ("J_p for 2 Hz", sci(j2, 4), "kg·m²"),
        (
            "J_p for 20 Hz",
            sci(j20, 4),
            "kg·m² (the paper tunes 2-20 Hz with rings)",
        ),
    ];
    for (l, v, u) in res {
        let _ = writeln!(o, "  {l:<28} {v:>12} {u}");
    }
    let _ = writeln!(
        o,
        "comparison with the paper's stated figures (computed / paper):"
    );
    for c in &cmp {
        let _ = writeln!(
            o,
            "  {:<28} {:>12} {:>12} {:<8} ratio {}",
            c.quantity,
            sig(c.computed, 4),
            sig(c.paper, 4),
            c.unit,
            fixed(c.ratio, 3)
        );
        let _ = writeln!(o, "      {}", c.note);
    }
    o
}

/// The inputs of the suspension, one per line.
fn inputs_text(o: &mut String, p: &SuspensionInputs) {
    let _ = writeln!(o, "inputs:");
    let inputs = [
        ("Young's modulus E", sci(p.youngs_modulus_pa, 4), "Pa"),
        ("Poisson's ratio", sig(p.poisson_ratio, 3), ""),
        ("strip length L", sig(p.strip_length_m * 1e3, 4), "mm"),
        ("strip width b", sig(p.strip_width_m * 1e3, 4), "mm"),
        ("strip thickness h", sig(p.strip_thickness_m * 1e3, 4), "mm"),
        ("platform radius R", sig(p.platform_radius_m * 1e3, 4), "mm"),
        (
            "platform mass (with gyro)",
            sig(p.platform_mass_kg, 4),
            "kg",
        ),
        (
            "platform inertia J_p",
            p.platform_inertia_kg_m2
                .map(|j| sci(j, 4))
                .unwrap_or_else(|| "not given".into()),
            if p.platform_inertia_kg_m2.is_some() {
                "kg·m²"
            } else {
                ""
            },
        ),
    ];
    for (l, v, u) in inputs {
        let _ = writeln!(o, "  {l:<28} {v:>12} {u}");
    }
}
