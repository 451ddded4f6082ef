//! `dtg-synth export`: a design as a python-control script, a MATLAB script or a JSON file
//! of state-space matrices, each rebuilding the real 2×2 plant (eqs. 1-2), the loop Q(s),
//! the compensator, the closed loop and the loop-at-a-time L_x; or, at the design's
//! sampling, its controller as a C difference equation ([`c`]). A design with `sampling:`
//! has its sampled loop in the python-control and MATLAB scripts too ([`sampled`]), with
//! its compensator in z; of C(z) itself (`direct`) the scripts have the sampled loop only.
//!
//! The realizations are the model's (`model::realization`), not the target tool's, so that every export
//! carries the same matrices; the scripts rebuild the interconnection themselves with the
//! tool's own `feedback`/`connect` and can compare. Numbers are written with Rust's shortest
//! round-trip formatting (`{:e}`): parsing them back gives the same f64. The output is a
//! pure function of the design (deterministic bytes).

pub mod c;
mod json_ss;
mod matlab;
mod python_control;
pub mod sampled;

use crate::model::realization::{self as ss, StateSpace};
use crate::model::{Compensator, RateSensor};
use crate::spec::{cross_report_freqs, DesignFile, Requirements};
pub use sampled::{ExportError, SampledExport};

/// What `dtg-synth export --to` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// A runnable python-control script (`python3 FILE --check` prints JSON metrics).
    PythonControl,
    /// A MATLAB script (Control System Toolbox: tf, ss, connect, getLoopTransfer).
    Matlab,
    /// A JSON file of state-space matrices (format `dtg-synth-ss`).
    JsonSs,
}

/// Everything an export writes, computed once from the design.
#[derive(Debug, Clone)]
pub struct Model {
    pub design: DesignFile,
    pub rs: RateSensor,
    /// Q(s) = K (T1 s + 1)/(T1 s (T2 s + 1)²): numerator and denominator, descending.
    pub q_num: Vec<f64>,
    pub q_den: Vec<f64>,
    /// The compensator with leading zero coefficients removed.
    pub comp: Option<Compensator>,
    /// L_x(s) = Q (Q + H s)/(A² s⁴ + H s (Q + H s)), multiplied through by D_Q², descending.
    pub lx_num: Vec<f64>,
    pub lx_den: Vec<f64>,
    /// Main and cross channel from w_x (eqs. 3-4) as ratios of polynomials, descending.
    pub main_num: Vec<f64>,
    pub main_den: Vec<f64>,
    pub cross_num: Vec<f64>,
    pub cross_den: Vec<f64>,
    pub plant: StateSpace,
    pub controller: StateSpace,
    pub closed_loop: StateSpace,
    pub compensator: Option<StateSpace>,
    /// The closed loop followed by the compensator (outputs w_x_c, w_y_c).
    pub closed_loop_comp: Option<StateSpace>,
    /// Frequencies (Hz) of the cross error `verify` reports: 20 Hz and the requirement's.
    pub cross_at_hz: Vec<f64>,
}

/// Build every transfer function and realization of a design.
pub fn model(design: &DesignFile) -> Model {
    let rs = RateSensor::new(design.gyro.clone(), design.controller.clone());
    let comp = design.compensator.as_ref().map(|c| Compensator {
        num: ss::trim(&c.num),
        den: ss::trim(&c.den),
    });
    let (lx_n, lx_d) = rs.loop_at_a_time_tf();
    let (mn, md) = rs.main_tf();
    let (cn, cd) = rs.cross_tf();
    let closed_loop = ss::closed_loop(&rs);
    let compensator = comp.as_ref().map(ss::compensator);
    let closed_loop_comp = compensator.as_ref().map(|c| ss::series(&closed_loop, c));
    let cross_at_hz = match &design.requirements {
        Some(r) => cross_report_freqs(r),
        None => cross_report_freqs(&Requirements::default()),
    };
    let (q_num, q_den) = rs.controller.num_den();
    Model {
        q_num: q_num.descending(),
        q_den: q_den.descending(),
        lx_num: lx_n.descending(),
        lx_den: lx_d.descending(),
        main_num: mn.descending(),
        main_den: md.descending(),
        cross_num: cn.descending(),
        cross_den: cd.descending(),
        plant: ss::plant(&rs),
        controller: ss::controller(&rs),
        closed_loop,
        compensator,
        closed_loop_comp,
        comp,
        cross_at_hz,
        design: design.clone(),
        rs,
    }
}

/// The export of a design for a target, as text (a script or JSON, ending in a newline).
/// With `sampling:` the scripts rebuild the sampled loop too ([`sampled::sampled_export`]);
/// of C(z) itself (`direct`) only the sampled loop, there being no continuous Q(s). The
/// JSON state space is the analog loop's, and refuses C(z) itself.
pub fn export(design: &DesignFile, target: Target) -> Result<String, ExportError> {
    let continuous = target == Target::JsonSs || design.sampling.is_none();
    if continuous && design.controller.as_discrete().is_some() {
        return Err(ExportError::DiscreteController);
    }
    let m = model(design);
    Ok(match target {
        Target::PythonControl => {
            python_control::script(&m, sampled::sampled_export(design)?.as_ref())
        }
        Target::Matlab => matlab::script(&m, sampled::sampled_export(design)?.as_ref()),
        Target::JsonSs => json_ss::document(&m),
    })
}

/// A number with full round-trip precision (shortest `{:e}` form; parses back exactly).
pub(crate) fn num(x: f64) -> String {
    format!("{x:e}")
}

/// Numbers joined by `sep`.
pub(crate) fn nums(v: &[f64], sep: &str) -> String {
    v.iter().map(|&x| num(x)).collect::<Vec<_>>().join(sep)
}

/// The lines of the parameter comment block shared by the scripts, each made a comment
/// line by `comment` (which quotes the names in them).
pub(crate) fn header_lines(m: &Model, comment: fn(&str) -> String) -> Vec<String> {
    let g = &m.rs.gyro;
    let mut v = vec![
        format!(
            "dtg-synth export of design `{}` (gyro {}).",
            m.design.name, g.name
        ),
        "Model: paper eqs. 1-4 (Podchezertsev & Nguyen 2021); see docs/model.md.".to_string(),
    ];
    let direct = m.rs.controller.as_discrete().is_some();
    v.extend(
        match direct {
            false => [
                "Feedback u = -C y with C(s) = Q(s) [[0, 1], [-1, 0]] (M_x_tq = -Q beta,",
                "M_y_tq = +Q alpha); measured rates w_x_meas = -Q alpha/H, w_y_meas = -Q beta/H;",
            ],
            true => [
                "Feedback u = -C y on the angle samples, C = C(z) z^-d [[0, 1], [-1, 0]]",
                "(M_x_tq = -C beta, M_y_tq = +C alpha); w_x_meas = -M_y/H, w_y_meas = +M_x/H;",
            ],
        }
        .map(String::from),
    );
    v.extend(
        [
            "compensator: x_c = x + Cc y, y_c = y - Cc x. Main = w_x_meas/w_x,",
            "cross = w_y_meas/w_x. L_x: loop-at-a-time loop (channel x broken at the",
            match direct {
                false => "torquer, channel y closed). Polynomials in descending powers of s.",
                true => "torquer, channel y closed). Polynomials in descending powers of s or z.",
            },
        ]
        .map(String::from),
    );
    if let Some(r) = g.rate_range_dps {
        v.push(format!("Measuring range of the gyro: +-{} deg/s.", num(r)));
    }
    v.iter().map(|l| comment(l)).collect()
}

/// The scalar parameters of the scripts: (name, value, comment with the unit), ASCII: the
/// gyro's, then the controller's (`model::controller`), then the amplifier gain its loop
/// gain implies.
pub(crate) fn params(m: &Model) -> Vec<(String, f64, String)> {
    let g = &m.rs.gyro;
    let mut v: Vec<(String, f64, String)> = [
        (
            "A",
            g.a,
            "equatorial moment of inertia of the rotor, N*m*s^2",
        ),
        ("H", g.h, "angular momentum of the rotor, N*m*s"),
        ("K_AS", g.angle_sensor_gain, "angle-sensor gain, V/rad"),
        ("K_TQ", g.torquer_gain, "torquer gain, N*m/A"),
        (
            "K_AMP_CATALOG",
            g.amplifier_gain,
            "amplifier gain of the catalog loop (Table 1), A/V",
        ),
    ]
    .into_iter()
    .map(|(n, x, c)| (n.to_string(), x, c.to_string()))
    .collect();
    for (p, x) in m.rs.controller.named_params() {
        let unit = p.unit.replace('·', "*");
        let meaning = p.meaning.replace('·', "*");
        v.push((p.name.to_string(), x, format!("{meaning}, {unit}")));
    }
    if let Some(k) = m.rs.controller.loop_gain() {
        v.push((
            "K_AMP".to_string(),
            g.implied_amplifier_gain(k),
            "amplifier gain this K implies, K/(K_as*K_tq), A/V".to_string(),
        ));
    }
    v
}

/// What an exported Q(s) is: the structure's formula and name; of C(z) itself its Tustin
/// equivalent (`Controller::Discrete`), the design being the C(z) exported beside it.
fn q_formula(c: &crate::model::Controller) -> String {
    match c {
        crate::model::Controller::Discrete(_) => "the Tustin equivalent of C(z) (discrete: the \
             design is C(z) itself, CONTROLLER_Z_NUM/DEN)"
            .to_string(),
        _ => format!("{} ({})", c.structure().formula(), c.structure().name()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip() {
        for x in [
            0.37392885950032045,
            -2.661082623326383e-7,
            1.0,
            0.0,
            5e-7,
            1e300,
        ] {
            assert_eq!(num(x).parse::<f64>().unwrap().to_bits(), x.to_bits());
        }
    }

    /// C (sI − A)^-1 B + D, entry (i, j), by nalgebra's LU.
    fn resp(
        x: &StateSpace,
        s: num_complex::Complex64,
        i: usize,
        j: usize,
    ) -> num_complex::Complex64 {
        use nalgebra::DMatrix;
        let m = |v: &ss::Mat, r: usize, c: usize| {
            DMatrix::from_fn(r, c, |a, b| num_complex::Complex64::new(v[a][b], 0.0))
        };
        let (n, ni, no) = (x.a.len(), x.inputs.len(), x.outputs.len());
        let lhs = DMatrix::identity(n, n) * s - m(&x.a, n, n);
        let sol = lhs.lu().solve(&m(&x.b, n, ni)).unwrap();
        (m(&x.c, no, n) * sol + m(&x.d, no, ni))[(i, j)]
    }

    #[test]
    fn constant_and_zero_padded_compensators() {
        // C_c = 2e-4 written as (0 s + 2e-4)/(0 s + 1): no compensator state; and a
        // first-order one with a leading zero: (0 s² + 1e-3 s + 2e-5)/(0 s² + 1e-3 s + 1).
        let e = crate::model::catalog::find("MG-4").unwrap();
        for (num, den, states) in [
            (vec![0.0, 2e-4], vec![0.0, 1.0], 10),
            (vec![0.0, 1e-3, 2e-5], vec![0.0, 1e-3, 1.0], 12),
        ] {
            let c = Compensator { num, den };
            let d = DesignFile {
                name: "t".into(),
                gyro: e.gyro.clone(),
                controller: e.lp.into(),
                compensator: Some(c.clone()),
                requirements: None,
                sampling: None,
                electronics: None,
            };
            let m = model(&d);
            let cl = m.closed_loop_comp.as_ref().unwrap();
            assert_eq!(cl.states.len(), states);
            for f_hz in [1.0, 20.0, 300.0] {
                let (main, cross) = crate::verify::outputs_hz(&m.rs, Some(&c), f_hz);
                let s = num_complex::Complex64::new(0.0, std::f64::consts::TAU * f_hz);
                let (gm, gc) = (resp(cl, s, 0, 0), resp(cl, s, 1, 0));
                assert!((gm - main).norm() < 1e-10 * main.norm(), "{gm} vs {main}");
                assert!(
                    (gc - cross).norm() < 1e-10 * cross.norm(),
                    "{gc} vs {cross}"
                );
            }
            for t in [Target::PythonControl, Target::Matlab, Target::JsonSs] {
                assert!(export(&d, t).unwrap().contains("COMP_NUM") || t == Target::JsonSs);
            }
        }
    }
}
