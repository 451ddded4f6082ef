//! `--to matlab`: a MATLAB script (Control System Toolbox): the parameters, tf objects of
//! Q, the compensator and L_x, the plant as ss with signal names, the closed loop by
//! `connect` with an analysis point at the x torquer (`getLoopTransfer` gives L_x), and the
//! dtg-synth realizations for comparison. It prints margins, bandwidth and cross error.

use super::{header_lines, num, nums, params, Model};
use crate::model::realization::StateSpace;
use crate::util::quote::{matlab_comment, matlab_str};
use std::fmt::Write as _;

fn row(v: &[f64]) -> String {
    format!("[{}]", nums(v, " "))
}

fn cells(v: &[String]) -> String {
    let q: Vec<String> = v.iter().map(|s| matlab_str(s)).collect();
    format!("{{{}}}", q.join(", "))
}

/// A matrix literal; an empty one as zeros(r, c) so that its shape survives.
fn mat(m: &[Vec<f64>], cols: usize) -> String {
    if m.is_empty() || cols == 0 {
        return format!("zeros({}, {cols})", m.len());
    }
    let rows: Vec<String> = m.iter().map(|r| nums(r, " ")).collect();
    format!("[{}]", rows.join("; ...\n    "))
}

fn ss_lines(s: &mut String, var: &str, x: &StateSpace) {
    let (n, m) = (x.a.len(), x.inputs.len());
    let _ = writeln!(s, "{var}_A = {};", mat(&x.a, n));
    let _ = writeln!(s, "{var}_B = {};", mat(&x.b, m));
    let _ = writeln!(s, "{var}_C = {};", mat(&x.c, n));
    let _ = writeln!(s, "{var}_D = {};", mat(&x.d, m));
    let _ = writeln!(
        s,
        "{var} = ss({var}_A, {var}_B, {var}_C, {var}_D, 'StateName', {}, ...\n    \
         'InputName', {}, 'OutputName', {});",
        cells(&x.states),
        cells(&x.inputs),
        cells(&x.outputs)
    );
}

/// The whole script.
// the script's lines in order: a template, read top to bottom
#[allow(clippy::too_many_lines)]
pub fn script(m: &Model) -> String {
    let mut s = String::new();
    for l in header_lines(m, matlab_comment) {
        let _ = writeln!(s, "{l}");
    }
    s.push_str(
        "% Needs the Control System Toolbox. Run: the objects are left in the workspace.\n\n",
    );
    for (name, v, comment) in params(m) {
        let _ = writeln!(s, "{name} = {};  % {comment}", num(v));
    }
    let _ = writeln!(
        s,
        "\n% Q(s) = {} ({}), N*m/rad",
        m.rs.controller.structure().formula(),
        m.rs.controller.structure().name()
    );
    let _ = writeln!(s, "Q_NUM = {};\nQ_DEN = {};", row(&m.q_num), row(&m.q_den));
    let _ = writeln!(s, "Q = tf(Q_NUM, Q_DEN);");
    let _ = writeln!(
        s,
        "% L_x(s) = Q (Q + H s)/(A^2 s^4 + H s (Q + H s)), times D_Q^2"
    );
    let _ = writeln!(
        s,
        "LX_NUM = {};\nLX_DEN = {};",
        row(&m.lx_num),
        row(&m.lx_den)
    );
    let _ = writeln!(s, "Lx_tf = tf(LX_NUM, LX_DEN);");
    let _ = writeln!(
        s,
        "% Main and cross channel from w_x (eqs. 3-4), times D_Q^2"
    );
    let _ = writeln!(
        s,
        "MAIN_NUM = {};\nMAIN_DEN = {};",
        row(&m.main_num),
        row(&m.main_den)
    );
    let _ = writeln!(
        s,
        "CROSS_NUM = {};\nCROSS_DEN = {};",
        row(&m.cross_num),
        row(&m.cross_den)
    );
    let _ = writeln!(
        s,
        "main_tf = tf(MAIN_NUM, MAIN_DEN);\ncross_tf = tf(CROSS_NUM, CROSS_DEN);"
    );
    let _ = writeln!(s, "CROSS_ERROR_AT_HZ = {};\n", row(&m.cross_at_hz));
    let _ = writeln!(
        s,
        "% Plant, eqs. 1-2 (states alpha, beta rad; p = alpha' + w_x, q = beta' + w_y rad/s)"
    );
    ss_lines(&mut s, "P", &m.plant);
    s.push_str(
        "P_tf = tf({[A 0], -H; H, [A 0]}, {[A^2 0 H^2 0], [A^2 0 H^2 0]; [A^2 0 H^2 0], [A^2 0 H^2 0]});\n\
         P_tf.InputName = {'M_x', 'M_y'}; P_tf.OutputName = {'alpha', 'beta'};\n\n\
         % Controller C = Q [[0, 1], [-1, 0]], torquers M_tq = -C y\n\
         C = [0 Q; -Q 0];\n\
         ctrl = -C; ctrl.InputName = {'alpha', 'beta'}; ctrl.OutputName = {'M_x', 'M_y'};\n\
         % Measured rates: w_x_meas = -M_y_tq/H, w_y_meas = +M_x_tq/H\n\
         meas = ss([0 -1; 1 0] / H); meas.InputName = {'M_x', 'M_y'};\n\
         meas.OutputName = {'w_x_meas', 'w_y_meas'};\n\
         % Closed loop, analysis point at the x torquer for the loop-at-a-time loop\n\
         CL = connect(P, ctrl, meas, {'w_x', 'w_y'}, {'w_x_meas', 'w_y_meas'}, {'M_x'});\n\
         main = CL('w_x_meas', 'w_x'); cross = CL('w_y_meas', 'w_x');\n\
         Lx = getLoopTransfer(CL, 'M_x', -1);  % channel x broken, channel y closed\n",
    );
    match (&m.comp, &m.compensator, &m.closed_loop_comp) {
        (Some(c), Some(cs), Some(cl)) => {
            let _ = writeln!(s, "\n% Compensator: x_c = x + Cc y, y_c = y - Cc x");
            let _ = writeln!(
                s,
                "COMP_NUM = {};\nCOMP_DEN = {};",
                row(&c.num),
                row(&c.den)
            );
            s.push_str(
                "Cc = tf(COMP_NUM, COMP_DEN);\n\
                 comp = [1 Cc; -Cc 1]; comp.InputName = {'w_x_meas', 'w_y_meas'};\n\
                 comp.OutputName = {'w_x_c', 'w_y_c'};\n\
                 CLc = connect(P, ctrl, meas, comp, {'w_x', 'w_y'}, {'w_x_c', 'w_y_c'});\n\
                 main_c = CLc('w_x_c', 'w_x'); cross_c = CLc('w_y_c', 'w_x');\n",
            );
            let _ = writeln!(s, "\n% dtg-synth's realizations, for comparison");
            ss_lines(&mut s, "COMP_RUST", cs);
            ss_lines(&mut s, "CLC_RUST", cl);
        }
        _ => s.push_str("\n% No compensator.\nmain_c = main; cross_c = cross;\n"),
    }
    let _ = writeln!(s, "\n% dtg-synth's realizations, for comparison");
    ss_lines(&mut s, "C_RUST", &m.controller);
    ss_lines(&mut s, "CL_RUST", &m.closed_loop);
    s.push_str(
        "\n% Figures as `dtg-synth verify` reports them\n\
         poles = eig(CL);\n\
         stable = all(real(poles) < 0);\n\
         am = allmargin(Lx);  % every crossing: GainMargin, PhaseMargin at all crossovers\n\
         gm_db = min(abs(20 * log10(am.GainMargin)));\n\
         pm_deg = min(abs(mod(am.PhaseMargin + 180, 360) - 180));\n\
         bw_hz = bandwidth(main_c, 20 * log10(sqrt(0.5))) / (2 * pi);\n\
         cross_pct = 100 * abs(squeeze(freqresp(cross_c, 2 * pi * CROSS_ERROR_AT_HZ)));\n\
         fprintf('stable %d, max Re p %.9g 1/s\\n', stable, max(real(poles)));\n\
         fprintf('loop-at-a-time gain margin %.9g dB, phase margin %.9g deg\\n', gm_db, pm_deg);\n\
         fprintf('bandwidth %.9g Hz\\n', bw_hz);\n\
         fprintf('cross error at %g Hz: %.9g %%\\n', [CROSS_ERROR_AT_HZ(:)'; cross_pct(:)']);\n\
         fprintf('max |CL - CL_RUST| at 20 Hz: %.3g\\n', ...\n    \
         max(max(abs(freqresp(CL, 2 * pi * 20) - freqresp(CL_RUST, 2 * pi * 20)))));\n",
    );
    s
}
