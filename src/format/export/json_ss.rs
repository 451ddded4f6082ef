//! `--to json-ss`: the design's transfer functions and state-space matrices as JSON
//! (format `dtg-synth-ss`, version 1). Matrices are arrays of rows; numbers are serde_json's
//! shortest round-trip form.

use super::{params, Model};
use crate::model::realization::StateSpace;
use serde_json::{json, Value};

/// Format name and version of the document.
pub const FORMAT: &str = "dtg-synth-ss";
pub const VERSION: u32 = 1;

/// Unit of a state, input or output, from its name.
fn unit(name: &str) -> &'static str {
    match name {
        "alpha" | "beta" => "rad",
        "p" | "q" => "rad/s",
        "M_x" | "M_y" | "neg_M_x_tq" | "neg_M_y_tq" => "N*m",
        "w_x" | "w_y" | "w_x_meas" | "w_y_meas" | "w_x_c" | "w_y_c" => "rad/s",
        n if n.starts_with("qx_") || n.starts_with("qy_") => {
            "state of Q's realization (input rad, output N*m; see the note)"
        }
        _ => "controllable canonical form of C_c (input rad/s)",
    }
}

fn ss_json(s: &StateSpace, note: &str) -> Value {
    let units = |v: &[String]| v.iter().map(|n| unit(n)).collect::<Vec<_>>();
    json!({
        "note": note,
        "states": s.states,
        "state_units": units(&s.states),
        "inputs": s.inputs,
        "input_units": units(&s.inputs),
        "outputs": s.outputs,
        "output_units": units(&s.outputs),
        "A": s.a,
        "B": s.b,
        "C": s.c,
        "D": s.d,
    })
}

fn tf_json(num: &[f64], den: &[f64], unit: &str) -> Value {
    json!({"num": num, "den": den, "unit": unit})
}

/// The JSON document, pretty-printed, ending in a newline.
pub fn document(m: &Model) -> String {
    let (a, h) = (m.rs.gyro.a, m.rs.gyro.h);
    let mut par = serde_json::Map::new();
    for (name, v, comment) in params(m) {
        par.insert(name.to_string(), json!({"value": v, "note": comment}));
    }
    let p_den = vec![a * a, 0.0, h * h, 0.0];
    let plant_tf = json!([
        [
            tf_json(&[a, 0.0], &p_den, "rad/(N*m)"),
            tf_json(&[-h], &p_den, "rad/(N*m)")
        ],
        [
            tf_json(&[h], &p_den, "rad/(N*m)"),
            tf_json(&[a, 0.0], &p_den, "rad/(N*m)")
        ],
    ]);
    let comp_tf = m
        .comp
        .as_ref()
        .map(|c| tf_json(&c.num, &c.den, "1"))
        .unwrap_or(Value::Null);
    let v = json!({
        "format": FORMAT,
        "version": VERSION,
        "design": m.design.name,
        "gyro": m.rs.gyro.name,
        "conventions": "u = -C y, C(s) = Q(s) [[0, 1], [-1, 0]] (M_x_tq = -Q beta, M_y_tq = +Q alpha); \
            w_x_meas = -Q alpha/H, w_y_meas = -Q beta/H; compensator x_c = x + Cc y, \
            y_c = y - Cc x; main = output 1 / input w_x, cross = output 2 / input w_x; \
            polynomials in descending powers of s; x' = A x + B u, y = C x + D u",
        "parameters": par,
        "cross_error_at_hz": m.cross_at_hz,
        "tf": {
            "Q": tf_json(&m.q_num, &m.q_den, "N*m/rad"),
            "compensator": comp_tf,
            "L_x": tf_json(&m.lx_num, &m.lx_den, "1"),
            "main": tf_json(&m.main_num, &m.main_den, "1"),
            "cross": tf_json(&m.cross_num, &m.cross_den, "1"),
            "plant_torque_to_angle": plant_tf,
            "plant_rate_to_angle": "-1/s on the diagonal (alpha = -w_x/s, beta = -w_y/s), 0 off it",
        },
        "ss": {
            "plant": ss_json(&m.plant, "eqs. 1-2; p = alpha' + w_x, q = beta' + w_y"),
            "controller": ss_json(&m.controller, "C(s) = Q(s) [[0, 1], [-1, 0]], u = -C y"),
            "closed_loop": ss_json(&m.closed_loop, "from the case rates to the measured rates"),
            "compensator": m.compensator.as_ref().map(|c| ss_json(c, "x_c = x + Cc y, y_c = y - Cc x")),
            "closed_loop_compensated": m.closed_loop_comp.as_ref()
                .map(|c| ss_json(c, "closed_loop followed by the compensator")),
        },
    });
    let mut s = serde_json::to_string_pretty(&v).expect("finite numbers");
    s.push('\n');
    s
}
