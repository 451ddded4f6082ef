//! `--to python-control`: a runnable script (python-control, numpy, scipy; slycot for the
//! disk margin). Without arguments it builds the objects; with `--check` it prints JSON:
//! every metric the design file reports (closed-loop poles, damping and decay,
//! loop-at-a-time margins of L_x, simultaneous margins, balanced disk margin, the sigma
//! peaks of S and T, the main channel's bandwidth and peak, cross error, step overshoot,
//! peak and settling time), computed by python-control from its own interconnection of the
//! plant and the controller. With `sampling:` it also rebuilds the sampled loop
//! (python-control's zero-order hold of the plant, the exported C(z), the delay, the
//! compensator's C(z) on the measured rates) and `--check` adds its figures under
//! `"sampled"`; of C(z) itself (`direct`) the script has the plant and the sampled loop
//! only, and `--check` prints `"sampled"` alone.

use super::sampled::{sampling_line, SampledExport};
use super::{header_lines, num, nums, params, Model};
use crate::model::realization::StateSpace;
use crate::util::quote::{python_comment, python_str};
use std::fmt::Write as _;

/// A Python list literal of numbers.
fn list(v: &[f64]) -> String {
    format!("[{}]", nums(v, ", "))
}

fn strings(v: &[String]) -> String {
    let q: Vec<String> = v.iter().map(|s| python_str(s)).collect();
    format!("[{}]", q.join(", "))
}

/// A matrix as `_mat([[...], ...], rows, cols)` (reshape keeps empty matrices 2-D).
fn mat(m: &[Vec<f64>], cols: usize) -> String {
    let rows: Vec<String> = m.iter().map(|r| list(r)).collect();
    format!("_mat([{}], {}, {cols})", rows.join(", "), m.len())
}

fn ss_dict(name: &str, s: &StateSpace) -> String {
    let (n, m) = (s.a.len(), s.inputs.len());
    format!(
        "{name} = dict(\n    A={},\n    B={},\n    C={},\n    D={},\n    states={},\n    \
         inputs={},\n    outputs={},\n)\n",
        mat(&s.a, n),
        mat(&s.b, m),
        mat(&s.c, n),
        mat(&s.d, m),
        strings(&s.states),
        strings(&s.inputs),
        strings(&s.outputs)
    )
}

fn opt_list(v: Option<&Vec<f64>>) -> String {
    v.map(|x| list(x)).unwrap_or_else(|| "None".into())
}

/// The script's data part: parameters, polynomials, matrices.
fn data(m: &Model) -> String {
    let mut s = String::new();
    for (name, v, comment) in params(m) {
        let _ = writeln!(s, "{name} = {}  # {comment}", num(v));
    }
    let _ = writeln!(s, "NAME = {}", python_str(&m.design.name));
    let _ = writeln!(s, "GYRO = {}", python_str(&m.rs.gyro.name));
    let _ = writeln!(
        s,
        "\n# Q(s) = {}, N*m/rad",
        super::q_formula(&m.rs.controller)
    );
    let _ = writeln!(s, "Q_NUM = {}\nQ_DEN = {}", list(&m.q_num), list(&m.q_den));
    let _ = writeln!(
        s,
        "# Compensator Cc(s) on the measured rates (None: no compensator)"
    );
    let _ = writeln!(
        s,
        "COMP_NUM = {}\nCOMP_DEN = {}",
        opt_list(m.comp.as_ref().map(|c| &c.num)),
        opt_list(m.comp.as_ref().map(|c| &c.den))
    );
    let _ = writeln!(
        s,
        "# L_x(s) = Q (Q + H s)/(A^2 s^4 + H s (Q + H s)), times D_Q^2"
    );
    let _ = writeln!(
        s,
        "LX_NUM = {}\nLX_DEN = {}",
        list(&m.lx_num),
        list(&m.lx_den)
    );
    let _ = writeln!(
        s,
        "# Main and cross channel from w_x (eqs. 3-4), times D_Q^2"
    );
    let _ = writeln!(
        s,
        "MAIN_NUM = {}\nMAIN_DEN = {}",
        list(&m.main_num),
        list(&m.main_den)
    );
    let _ = writeln!(
        s,
        "CROSS_NUM = {}\nCROSS_DEN = {}",
        list(&m.cross_num),
        list(&m.cross_den)
    );
    let _ = writeln!(
        s,
        "# Frequencies of the cross error `dtg-synth verify` reports, Hz"
    );
    let _ = writeln!(s, "CROSS_ERROR_AT_HZ = {}\n", list(&m.cross_at_hz));
    let _ = writeln!(
        s,
        "\ndef _mat(rows, r, c):\n    return np.array(rows, dtype=float).reshape(r, c)\n\n"
    );
    let _ = writeln!(
        s,
        "# State space built by dtg-synth. Units: alpha, beta rad; p = alpha' + w_x,"
    );
    let _ = writeln!(
        s,
        "# q = beta' + w_y rad/s; M N*m; w rad/s; q?_int rad*s, q?_lag* N*m."
    );
    s.push_str(&ss_dict("PLANT", &m.plant));
    s.push_str(&ss_dict("CONTROLLER", &m.controller));
    s.push_str(&ss_dict("CLOSED_LOOP", &m.closed_loop));
    match (&m.compensator, &m.closed_loop_comp) {
        (Some(c), Some(cl)) => {
            s.push_str(&ss_dict("COMPENSATOR", c));
            s.push_str(&ss_dict("CLOSED_LOOP_COMP", cl));
        }
        _ => s.push_str("COMPENSATOR = None\nCLOSED_LOOP_COMP = None\n"),
    }
    s
}

/// The sampled loop's data: the sampling and C(z), full precision.
fn sampled_data(z: &SampledExport) -> String {
    let sm = &z.sampling;
    let mut s = String::from("\n");
    for l in [
        format!(
            "Sampled loop ({}): the angles sampled every 1/RATE_HZ s,",
            sampling_line(sm)
        ),
        "the torque command C(z) z^-DELAY_SAMPLES times the angle samples through a".into(),
        "zero-order hold (M_x = -C beta, M_y = +C alpha). C(z) as `dtg-synth verify` uses".into(),
        "it (its controller_z), descending powers of z, den monic. The plant's hold is".into(),
        "python-control's (sample_system).".into(),
    ] {
        let _ = writeln!(s, "{}", python_comment(&l));
    }
    let _ = writeln!(s, "RATE_HZ = {}  # sample rate, Hz", num(sm.rate_hz));
    let _ = writeln!(
        s,
        "DELAY_SAMPLES = {}  # computation delay, samples",
        sm.delay_samples
    );
    let _ = writeln!(
        s,
        "DISCRETIZATION = {}",
        python_str(sm.discretization.name())
    );
    let prewarp = sm.discretization.prewarp_hz().map(num);
    let _ = writeln!(
        s,
        "PREWARP_HZ = {}",
        prewarp.unwrap_or_else(|| "None".into())
    );
    let _ = writeln!(
        s,
        "CONTROLLER_Z_NUM = {}\nCONTROLLER_Z_DEN = {}",
        list(&z.controller_z_num),
        list(&z.controller_z_den)
    );
    for l in [
        "The compensator's C(z) as `dtg-synth verify` maps Cc(s) (its compensator_z: the",
        "loop's map, Tustin for C(z) itself), on the measured-rate samples (None: none).",
    ] {
        let _ = writeln!(s, "{}", python_comment(l));
    }
    let _ = writeln!(
        s,
        "COMPENSATOR_Z_NUM = {}\nCOMPENSATOR_Z_DEN = {}",
        opt_list(z.compensator_z.as_ref().map(|c| &c.0)),
        opt_list(z.compensator_z.as_ref().map(|c| &c.1))
    );
    s
}

/// The data part of C(z) itself (`direct`): the gyro's parameters, the compensator, the
/// plant; no Q(s), so none of the analog loop.
fn direct_data(m: &Model) -> String {
    let mut s = String::new();
    for (name, v, comment) in params(m) {
        let _ = writeln!(s, "{name} = {}  # {comment}", num(v));
    }
    let _ = writeln!(s, "NAME = {}", python_str(&m.design.name));
    let _ = writeln!(s, "GYRO = {}", python_str(&m.rs.gyro.name));
    s.push('\n');
    for l in DIRECT_LEFT_OUT {
        let _ = writeln!(s, "{}", python_comment(l));
    }
    let _ = writeln!(
        s,
        "# Compensator Cc(s) on the measured rates (None: no compensator)"
    );
    let _ = writeln!(
        s,
        "COMP_NUM = {}\nCOMP_DEN = {}",
        opt_list(m.comp.as_ref().map(|c| &c.num)),
        opt_list(m.comp.as_ref().map(|c| &c.den))
    );
    let _ = writeln!(
        s,
        "# Frequencies of the cross error `dtg-synth verify` reports, Hz"
    );
    let _ = writeln!(s, "CROSS_ERROR_AT_HZ = {}\n", list(&m.cross_at_hz));
    let _ = writeln!(
        s,
        "\ndef _mat(rows, r, c):\n    return np.array(rows, dtype=float).reshape(r, c)\n\n"
    );
    let _ = writeln!(
        s,
        "# The plant built by dtg-synth. Units: alpha, beta rad; p = alpha' + w_x,"
    );
    let _ = writeln!(s, "# q = beta' + w_y rad/s; M N*m; w rad/s.");
    s.push_str(&ss_dict("PLANT", &m.plant));
    s
}

/// What a script of C(z) itself leaves out, as comment lines.
pub(crate) const DIRECT_LEFT_OUT: [&str; 3] = [
    "The controller is C(z) itself (discretization direct): there is no continuous Q(s),",
    "so the analog loop (Q, L_x, the continuous closed loop and its figures) is left out;",
    "the sampled loop is rebuilt below.",
];

/// The code every script has: the plant from its dict, the phase wrap.
const BASE_CODE: &str = include_str!("python_control_base.py");

/// The script's code part of the analog loop (no design data in it).
const CODE: &str = include_str!("python_control_code.py");

/// The sampled loop's code part, appended for a design with `sampling:`.
const SAMPLED_CODE: &str = include_str!("python_control_sampled.py");

/// The entry point of an analog design's script.
const MAIN: &str = "\nif __name__ == \"__main__\":\n    objects = build()\n    \
                    if \"--check\" in sys.argv[1:]:\n        \
                    print(json.dumps(check(objects), indent=2))\n";

/// The entry point of a sampled design's script: the analog figures, and the sampled
/// loop's under "sampled".
const SAMPLED_MAIN: &str = "\nif __name__ == \"__main__\":\n    objects = build()\n    \
                            objects.update(build_sampled(objects))\n    \
                            if \"--check\" in sys.argv[1:]:\n        \
                            out = check(objects)\n        \
                            out[\"sampled\"] = sampled_check(objects)\n        \
                            print(json.dumps(out, indent=2))\n";

/// The entry point of a script of C(z) itself: the sampled loop's figures only.
const DIRECT_MAIN: &str = "\nif __name__ == \"__main__\":\n    \
                           objects = {\"P\": ss_of(PLANT, \"P\")}\n    \
                           objects.update(build_sampled(objects))\n    \
                           if \"--check\" in sys.argv[1:]:\n        \
                           print(json.dumps({\"sampled\": sampled_check(objects)}, indent=2))\n";

/// The imports of every script.
const IMPORTS: &str =
    "import json\nimport math\nimport sys\n\nimport numpy as np\nimport control\n\n";

/// The script of C(z) itself (`direct`): the plant, the sampled loop and its figures.
fn direct_script(m: &Model, z: &SampledExport) -> String {
    let mut s = String::from("#!/usr/bin/env python3\n");
    for l in header_lines(m, python_comment) {
        let _ = writeln!(s, "{l}");
    }
    for l in [
        format!(
            "The design has sampling: {}. --check prints the sampled loop's",
            sampling_line(&z.sampling)
        ),
        "figures (the loop `dtg-synth verify` judges) under \"sampled\".".into(),
    ] {
        let _ = writeln!(s, "{}", python_comment(&l));
    }
    s.push_str(
        "\"\"\"python-control model of a dtg-synth design whose controller is C(z) itself.\n\n\
         python3 FILE          builds the objects (import it to use them: build_sampled())\n\
         python3 FILE --check  prints JSON: the sampled loop's figures (z-poles, stability,\n\
         \x20                     loop-at-a-time margins, bandwidth, cross error)\n\n\
         Needs python-control 0.10.2 with numpy and scipy:\n\
         \x20   python3 -m venv .venv && .venv/bin/pip install -r requirements-test.txt\n\
         (requirements-test.txt of the dtg-synth repository), then run .venv/bin/python3 FILE.\n\
         \"\"\"\n\n",
    );
    s.push_str(IMPORTS);
    s.push_str(&direct_data(m));
    s.push_str(&sampled_data(z));
    s.push('\n');
    s.push_str(BASE_CODE);
    s.push_str(SAMPLED_CODE);
    s.push_str(DIRECT_MAIN);
    s
}

/// The whole script; `sampled`: the design's sampled loop, if it has `sampling:` (of C(z)
/// itself, the sampled loop only).
pub fn script(m: &Model, sampled: Option<&SampledExport>) -> String {
    if let Some(z) = sampled.filter(|z| z.is_direct()) {
        return direct_script(m, z);
    }
    let mut s = String::from("#!/usr/bin/env python3\n");
    for l in header_lines(m, python_comment) {
        let _ = writeln!(s, "{l}");
    }
    if let Some(z) = sampled {
        for l in [
            format!(
                "The design has sampling: {}. --check prints the analog loop's",
                sampling_line(&z.sampling)
            ),
            "figures at the top level and the sampled loop's (the loop `dtg-synth verify`".into(),
            "judges) under \"sampled\".".into(),
        ] {
            let _ = writeln!(s, "{}", python_comment(&l));
        }
    }
    s.push_str(
        "\"\"\"python-control model of a dtg-synth design.\n\n\
         python3 FILE          builds the objects (import it to use them: build())\n\
         python3 FILE --check  prints JSON: every metric of the design file (poles, damping,\n\
         \x20                     decay, loop-at-a-time and simultaneous margins, disk margin,\n\
         \x20                     S and T peaks, bandwidth, peak, cross error, step response)\n\n\
         Needs python-control 0.10.2 with numpy, scipy and slycot (the disk margin):\n\
         \x20   python3 -m venv .venv && .venv/bin/pip install -r requirements-test.txt\n\
         (requirements-test.txt of the dtg-synth repository), then run .venv/bin/python3 FILE.\n\
         \"\"\"\n\n",
    );
    s.push_str(IMPORTS);
    s.push_str(&data(m));
    if let Some(z) = sampled {
        s.push_str(&sampled_data(z));
    }
    s.push('\n');
    s.push_str(BASE_CODE);
    s.push('\n');
    s.push_str(CODE);
    match sampled {
        None => s.push_str(MAIN),
        Some(_) => {
            s.push_str(SAMPLED_CODE);
            s.push_str(SAMPLED_MAIN);
        }
    }
    s
}
