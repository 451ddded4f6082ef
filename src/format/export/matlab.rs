//! `--to matlab`: a MATLAB script (Control System Toolbox): the parameters, tf objects of
//! Q, the compensator and L_x, the plant as ss with signal names, the closed loop by
//! `connect` with an analysis point at the x torquer (`getLoopTransfer` gives L_x), and the
//! dtg-synth realizations for comparison. It prints margins, bandwidth and cross error.
//! With `sampling:` it also rebuilds the sampled loop (`c2d` of the plant, the exported
//! C(z), the delay, `feedback`, the compensator's C(z) on the measured rates) and prints
//! its margins, bandwidth, cross error (compensated and the loop's) and the closed-loop
//! poles' largest |z|; of C(z) itself (`direct`) it has the plant and the sampled loop only.

use super::sampled::{sampling_line, SampledExport};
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

/// The sampled loop rebuilt by the toolbox: c2d of the plant, C(z), the delay, the
/// feedback, the compensator (if any) on the measured rates, and the printed figures.
const SAMPLED_CODE: &str = "Ts = 1 / RATE_HZ;\n\
                            Pd = c2d(ss(P_A, P_B(:, 1:2), P_C, P_D(:, 1:2)), Ts, 'zoh');  % torques to angles\n\
                            Cz = tf(CONTROLLER_Z_NUM, CONTROLLER_Z_DEN, Ts);\n\
                            kz = ss(Cz * tf(1, [1 zeros(1, DELAY_SAMPLES)], Ts));  % C(z) z^-d\n\
                            Kd = append(kz, kz) * [0 1; -1 0];  % u = -Kd y: M_x = -kz beta, M_y = +kz alpha\n\
                            CLd = feedback(Pd, Kd);  % torque disturbance to angles, loop closed\n\
                            zp = pole(CLd);\n\
                            Lid = Kd * Pd;  % the loop broken at the torquers\n\
                            Lxd = Lid(1, 1) - Lid(1, 2) * feedback(tf(1, 1, Ts), Lid(2, 2)) * Lid(2, 1);  % y closed\n\
                            % Torques for a disturbance d on the angles, u = -Kd (Pd u + d): U = -Kd S,\n\
                            % closed by positive feedback so that its states are the closed loop's.\n\
                            Ud = feedback(-Kd, Pd, +1);\n\
                            Wd = ([0 -1; 1 0] / H) * Ud;  % measured rates: w_x_meas = -M_y/H, w_y_meas = +M_x/H\n\
                            % The compensator on the measured-rate samples, outside the loop.\n\
                            if isempty(COMPENSATOR_Z_NUM)\n\
                            \x20   Wcd = [];\n\
                            else\n\
                            \x20   Ccz = tf(COMPENSATOR_Z_NUM, COMPENSATOR_Z_DEN, Ts);\n\
                            \x20   compd = [1 Ccz; -Ccz 1];  % x_c = x + Cc y, y_c = y - Cc x\n\
                            \x20   Wcd = compd * Wd;\n\
                            end\n\
                            wd = logspace(log10(1e-6 * pi / Ts), log10(pi / Ts), 20001);\n\
                            am_d = allmargin(Lxd);  % every crossing on the unit circle up to Nyquist\n\
                            gm_d_db = min(abs(20 * log10(am_d.GainMargin)));\n\
                            pm_d_deg = min(abs(mod(am_d.PhaseMargin + 180, 360) - 180));\n\
                            fprintf('sampled loop: stable %d, max |z| %.9g\\n', all(abs(zp) < 1), max(abs(zp)));\n\
                            fprintf('sampled loop-at-a-time gain margin %.9g dB, phase margin %.9g deg\\n', ...\n\
                            \x20   gm_d_db, pm_d_deg);\n\
                            [gm_m, pm_m, wgm_m, wpm_m] = margin(Lxd);  % the toolbox's smallest margins\n\
                            fprintf('margin(): gain margin %.9g dB at %.9g Hz, phase margin %.9g deg at %.9g Hz\\n', ...\n\
                            \x20   20 * log10(gm_m), wgm_m / (2 * pi), pm_m, wpm_m / (2 * pi));\n\
                            % The same margins by a search of the crossings on the grid wd, each refined by\n\
                            % fzero on Lxd itself (no crossing where |Lxd| < 1e-9: rounding next to z = -1).\n\
                            lx_d = @(w) squeeze(freqresp(Lxd, w));\n\
                            Lv = lx_d(wd); Lv = Lv(:);\n\
                            pm_g = [];\n\
                            for i = find((abs(Lv(1:end-1)) - 1) .* (abs(Lv(2:end)) - 1) < 0)'\n\
                            \x20   w = fzero(@(x) abs(lx_d(x)) - 1, wd(i:i + 1));\n\
                            \x20   pm_g(end + 1) = mod(angle(lx_d(w)) * 180 / pi + 360, 360) - 180;\n\
                            end\n\
                            gm_g = [];\n\
                            for i = find(imag(Lv(1:end-1)) .* imag(Lv(2:end)) < 0 & ...\n\
                            \x20       (real(Lv(1:end-1)) < 0 | real(Lv(2:end)) < 0))'\n\
                            \x20   w = fzero(@(x) imag(lx_d(x)), wd(i:i + 1));\n\
                            \x20   v = lx_d(w);\n\
                            \x20   if real(v) < 0 && abs(imag(v)) <= 1e-6 * abs(v) && abs(v) >= 1e-9\n\
                            \x20       gm_g(end + 1) = -20 * log10(abs(v));\n\
                            \x20   end\n\
                            end\n\
                            fprintf('grid search: gain margin %.9g dB, phase margin %.9g deg\\n', ...\n\
                            \x20   min(abs(gm_g)), min(abs(pm_g)));\n\
                            % Main and cross for a body rate on x: its angle is -1/(j w) per unit rate.\n\
                            wc = 2 * pi * CROSS_ERROR_AT_HZ(:);\n\
                            outs = {Wd, Wcd};\n\
                            out_names = {'loop outputs', 'compensated outputs'};\n\
                            for k = 1:2\n\
                            \x20   W = outs{k};\n\
                            \x20   if isempty(W)\n\
                            \x20       continue\n\
                            \x20   end\n\
                            \x20   main_d = @(w) abs(squeeze(freqresp(W(1, 1), w))) ./ w(:);\n\
                            \x20   mv = main_d(wd);\n\
                            \x20   i_bw = find(mv(1:end-1) >= sqrt(0.5) & mv(2:end) < sqrt(0.5), 1);\n\
                            \x20   if isempty(i_bw)\n\
                            \x20       bw_d_hz = NaN;  % not below Nyquist\n\
                            \x20   else\n\
                            \x20       bw_d_hz = fzero(@(w) main_d(w) - sqrt(0.5), wd(i_bw:i_bw + 1)) / (2 * pi);\n\
                            \x20   end\n\
                            \x20   cross_d_pct = 100 * abs(squeeze(freqresp(W(2, 1), wc))) ./ wc;\n\
                            \x20   fprintf('sampled bandwidth (%s) %.9g Hz\\n', out_names{k}, bw_d_hz);\n\
                            \x20   for j = 1:numel(wc)\n\
                            \x20       fprintf('sampled cross error (%s) at %g Hz: %.9g %%\\n', out_names{k}, ...\n\
                            \x20           CROSS_ERROR_AT_HZ(j), cross_d_pct(j));\n\
                            \x20   end\n\
                            end\n";

/// The sampled loop's part: data (full precision) and the loop rebuilt by the toolbox.
fn sampled_part(z: &SampledExport) -> String {
    let sm = &z.sampling;
    let mut s = String::from("\n");
    for l in [
        format!(
            "Sampled loop ({}), as `dtg-synth verify` judges it: the angles",
            sampling_line(sm)
        ),
        "sampled every Ts, the torque command C(z) z^-DELAY_SAMPLES times the angle samples".into(),
        "through a zero-order hold (M_x = -C beta, M_y = +C alpha). C(z) as dtg-synth uses it"
            .into(),
        "(controller_z of `verify --json`), descending powers of z, den monic; the plant's".into(),
        "hold is the toolbox's c2d. Margins on the unit circle up to Nyquist.".into(),
    ] {
        let _ = writeln!(s, "{}", matlab_comment(&l));
    }
    let _ = writeln!(s, "RATE_HZ = {};  % sample rate, Hz", num(sm.rate_hz));
    let _ = writeln!(
        s,
        "DELAY_SAMPLES = {};  % computation delay, samples",
        sm.delay_samples
    );
    let _ = writeln!(
        s,
        "CONTROLLER_Z_NUM = {};\nCONTROLLER_Z_DEN = {};",
        row(&z.controller_z_num),
        row(&z.controller_z_den)
    );
    for l in [
        "The compensator's C(z) as `dtg-synth verify` maps Cc(s) (its compensator_z: the",
        "loop's map, Tustin for C(z) itself), on the measured-rate samples ([]: none).",
    ] {
        let _ = writeln!(s, "{}", matlab_comment(l));
    }
    let (cn, cd) = z
        .compensator_z
        .as_ref()
        .map(|(n, d)| (row(n), row(d)))
        .unwrap_or_else(|| ("[]".into(), "[]".into()));
    let _ = writeln!(s, "COMPENSATOR_Z_NUM = {cn};\nCOMPENSATOR_Z_DEN = {cd};");
    s.push_str(SAMPLED_CODE);
    s
}

/// The script of C(z) itself (`direct`): the parameters, the plant and the sampled loop.
fn direct_script(m: &Model, z: &SampledExport) -> String {
    let mut s = String::new();
    for l in header_lines(m, matlab_comment) {
        let _ = writeln!(s, "{l}");
    }
    let l = format!(
        "The design has sampling: {}; the sampled loop is at the end.",
        sampling_line(&z.sampling)
    );
    let _ = writeln!(s, "{}", matlab_comment(&l));
    s.push_str(
        "% Needs the Control System Toolbox. Run: the objects are left in the workspace.\n\n",
    );
    for (name, v, comment) in params(m) {
        let _ = writeln!(s, "{name} = {};  % {comment}", num(v));
    }
    s.push('\n');
    for l in super::python_control::DIRECT_LEFT_OUT {
        let _ = writeln!(s, "{}", matlab_comment(l));
    }
    let _ = writeln!(s, "CROSS_ERROR_AT_HZ = {};\n", row(&m.cross_at_hz));
    let _ = writeln!(
        s,
        "% Plant, eqs. 1-2 (states alpha, beta rad; p = alpha' + w_x, q = beta' + w_y rad/s)"
    );
    ss_lines(&mut s, "P", &m.plant);
    s.push_str(&sampled_part(z));
    s
}

/// The whole script; `sampled`: the design's sampled loop, if it has `sampling:` (of C(z)
/// itself, the sampled loop only).
// the script's lines in order: a template, read top to bottom
#[allow(clippy::too_many_lines)]
pub fn script(m: &Model, sampled: Option<&SampledExport>) -> String {
    if let Some(z) = sampled.filter(|z| z.is_direct()) {
        return direct_script(m, z);
    }
    let mut s = String::new();
    for l in header_lines(m, matlab_comment) {
        let _ = writeln!(s, "{l}");
    }
    if let Some(z) = sampled {
        let l = format!(
            "The design has sampling: {}; the sampled loop is at the end.",
            sampling_line(&z.sampling)
        );
        let _ = writeln!(s, "{}", matlab_comment(&l));
    }
    s.push_str(
        "% Needs the Control System Toolbox. Run: the objects are left in the workspace.\n\n",
    );
    for (name, v, comment) in params(m) {
        let _ = writeln!(s, "{name} = {};  % {comment}", num(v));
    }
    let _ = writeln!(
        s,
        "\n% Q(s) = {}, N*m/rad",
        super::q_formula(&m.rs.controller)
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
    if let Some(z) = sampled {
        s.push_str(&sampled_part(z));
    }
    s
}
