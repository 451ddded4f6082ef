//! One physical unit: its true parameters, and the real 2×2 model of its rate sensor with
//! per-channel gains (paper, eqs. 1-2 with K_x ≠ K_y), for acceptance-test simulation and
//! per-unit calibration.
//!
//! One A and one H: eqs. 1-2 have a single equatorial moment of inertia and a single
//! angular momentum, because a DTG rotor is a body of revolution about its spin axis (the
//! same A about x and y). What differs between the channels of a real unit are the gains
//! of the electronics and of the sensors: the paper's own eqs. 1-4 keep K_x^ДУ, K_y^ДУ,
//! K_x^УС, K_y^УС, K_x^ДМ, K_y^ДМ separate before assuming equal channels.
//!
//! Channel naming (per-channel pairs `[x, y]`): channel x is the loop that drives the
//! x torquer, M_x = K_tq,x·J_x, J_x = −K_amp,x·W·K_as,x·β; its angle sensor reads β (the
//! paper's K_y^ДУ). Channel y drives the y torquer, M_y = K_tq,y·J_y,
//! J_y = K_amp,y·W·K_as,y·α (its sensor reads α, the paper's K_x^ДУ). So
//! K_x = K_as,x·K_amp,x·K_tq,x is the paper's K_x = K_y^ДУ·K_x^УС·K_x^ДМ.
//!
//! Nothing here uses the complex loop of [`RateSensor`]: with K_x ≠ K_y the two channels
//! are no longer one complex-coefficient loop.

use super::{Channels, Compensator, Controller, Gyro, RateSensor};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// A case axis: the axis the bench oscillates about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Axis {
    X,
    Y,
}

impl Axis {
    /// 0 for x, 1 for y.
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
        }
    }
    pub fn other(self) -> Axis {
        match self {
            Axis::X => Axis::Y,
            Axis::Y => Axis::X,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Y => "y",
        }
    }
}

/// True parameters of one unit (SI units). Per-channel pairs are `[channel x, channel y]`
/// as defined in the module doc.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Unit {
    pub name: String,
    /// Equatorial moment of inertia of the rotor, N·m·s².
    #[serde(rename = "A")]
    pub a: f64,
    /// Angular momentum of the rotor, N·m·s.
    #[serde(rename = "H")]
    pub h: f64,
    /// Angle-sensor gain of each channel's loop, V/rad.
    pub angle_sensor_gain: [f64; 2],
    /// Amplifier gain of each channel, A/V.
    pub amplifier_gain: [f64; 2],
    /// Torquer gain of each channel, N·m/A.
    pub torquer_gain: [f64; 2],
}

impl Unit {
    /// A unit equal to the nominal gyro in both channels, with amplifier gain `k_amp`.
    pub fn nominal(gyro: &Gyro, k_amp: f64) -> Self {
        Self {
            name: gyro.name.clone(),
            a: gyro.a,
            h: gyro.h,
            angle_sensor_gain: [gyro.angle_sensor_gain; 2],
            amplifier_gain: [k_amp; 2],
            torquer_gain: [gyro.torquer_gain; 2],
        }
    }
    /// Loop gains [K_x, K_y], K_i = K_as,i·K_amp,i·K_tq,i, N·m/rad.
    pub fn loop_gains(&self) -> [f64; 2] {
        [0, 1].map(|i| self.angle_sensor_gain[i] * self.amplifier_gain[i] * self.torquer_gain[i])
    }
}

/// A unit as its file gives it: the amplifier gains may be left to the design (the
/// amplifier built for the design's K, K_amp = K/(K_as·K_tq) of the nominal gyro).
#[derive(Debug, Clone, PartialEq)]
pub struct UnitParams {
    pub name: String,
    pub a: f64,
    pub h: f64,
    pub angle_sensor_gain: [f64; 2],
    pub torquer_gain: [f64; 2],
    pub amplifier_gain: Option<[f64; 2]>,
}

impl UnitParams {
    /// The unit, with `design_amplifier_gain` in both channels where the file gives none.
    pub fn into_unit(self, design_amplifier_gain: f64) -> Unit {
        Unit {
            name: self.name,
            a: self.a,
            h: self.h,
            angle_sensor_gain: self.angle_sensor_gain,
            amplifier_gain: self.amplifier_gain.unwrap_or([design_amplifier_gain; 2]),
            torquer_gain: self.torquer_gain,
        }
    }
}

/// The unit closed by a design's loop: per channel Q_i(s) = K_i·(T1 s + 1)/(T1 s (T2 s + 1)²)
/// with the design's T1, T2 and the unit's own K_i; the optional decoupling compensator acts
/// in software on the measured rates (x_c = x + C·y, y_c = y − C·x).
#[derive(Debug, Clone, PartialEq)]
pub struct UnitLoop {
    pub unit: Unit,
    /// The design's controller with its gain set to 1: W(s) = Q(s)/K; channel i closes
    /// Q_i = K_i W with the unit's own loop gain K_i.
    pub shape: Controller,
    pub compensator: Option<Compensator>,
}

/// A 2×2 transfer matrix at one frequency: `m[out][input]`, inputs (w_x, w_y).
pub type Matrix2 = [[Complex64; 2]; 2];

/// Real state-space model x' = F x + B w, y = C x (no feedthrough) of the closed loop.
///
/// States: 0 p = α' + w_x, 1 q = β' + w_y (absolute rotor rates), 2 α, 3 β, then per channel
/// the n states of W's realization (channel x, fed by β; then channel y, fed by α). Inputs: w_x, w_y (rad/s). Outputs: 0 w_x_meas, 1 w_y_meas (rad/s, the loop's own
/// outputs, eq. 4), 2 J_x, 3 J_y (torquer currents, A).
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    pub f: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub c: DMatrix<f64>,
}

impl UnitLoop {
    /// The unit closed by the design's controller (its K is the unit's own, per channel).
    pub fn new(unit: Unit, controller: &Controller, compensator: Option<Compensator>) -> Self {
        Self {
            unit,
            shape: controller.with_gain(1.0),
            compensator,
        }
    }

    /// Q_i(s) = K_i W(s) of channel `ch` (0 x, 1 y).
    pub fn q(&self, ch: usize, s: Complex64) -> Complex64 {
        self.unit.loop_gains()[ch] * self.shape.q(s)
    }

    /// Rotor angles (α, β) per unit input, `[angle][input]`, by solving eq. 2 at s:
    /// [[A s², H s + Q_x], [−(H s + Q_y), A s²]]·(α, β) = (−A s w_x − H w_y, H w_x − A s w_y).
    pub fn angle_response(&self, s: Complex64) -> Matrix2 {
        let (a, h) = (self.unit.a, self.unit.h);
        let (qx, qy) = (self.q(0, s), self.q(1, s));
        let as2 = a * s * s;
        let (m01, m10) = (h * s + qx, -(h * s + qy));
        let det = as2 * as2 - m01 * m10;
        // right-hand sides per input: w_x = 1 and w_y = 1
        let rhs = [[-a * s, Complex64::from(h)], [Complex64::from(-h), -a * s]];
        let mut out = [[Complex64::new(0.0, 0.0); 2]; 2];
        for (j, r) in rhs.iter().enumerate() {
            out[0][j] = (r[0] * as2 - m01 * r[1]) / det;
            out[1][j] = (as2 * r[1] - m10 * r[0]) / det;
        }
        out
    }

    /// Torquer moments (M_x, M_y) per unit input: M_x = −Q_x β, M_y = Q_y α (eq. 1).
    fn moment_response(&self, s: Complex64) -> Matrix2 {
        let ang = self.angle_response(s);
        let (qx, qy) = (self.q(0, s), self.q(1, s));
        [
            [-qx * ang[1][0], -qx * ang[1][1]],
            [qy * ang[0][0], qy * ang[0][1]],
        ]
    }

    /// The loop's measured rates per unit input (eq. 4): w_x_meas = −M_y/H,
    /// w_y_meas = M_x/H; `[measured][input]`.
    pub fn rate_response(&self, s: Complex64) -> Matrix2 {
        let m = self.moment_response(s);
        let h = self.unit.h;
        [[-m[1][0] / h, -m[1][1] / h], [m[0][0] / h, m[0][1] / h]]
    }

    /// Measured rates after the compensator (x_c = x + C·y, y_c = y − C·x); the loop's own
    /// rates without one.
    pub fn compensated_rate_response(&self, s: Complex64) -> Matrix2 {
        let g = self.rate_response(s);
        match &self.compensator {
            None => g,
            Some(c) => {
                let cs = c.eval(s);
                [
                    [g[0][0] + cs * g[1][0], g[0][1] + cs * g[1][1]],
                    [g[1][0] - cs * g[0][0], g[1][1] - cs * g[0][1]],
                ]
            }
        }
    }

    /// Torquer currents (J_x, J_y) per unit input rate, A per rad/s: J_i = M_i/K_tq,i.
    pub fn current_response(&self, s: Complex64) -> Matrix2 {
        let m = self.moment_response(s);
        let k = self.unit.torquer_gain;
        [
            [m[0][0] / k[0], m[0][1] / k[0]],
            [m[1][0] / k[1], m[1][1] / k[1]],
        ]
    }

    /// Main and cross outputs of the loop for a rate about `axis` (main: the measured rate
    /// about the same axis; cross: about the other one), per unit input.
    pub fn channels(&self, axis: Axis, s: Complex64) -> Channels {
        let g = self.rate_response(s);
        let i = axis.index();
        Channels {
            main: g[i][i],
            cross: g[1 - i][i],
        }
    }

    /// [`Self::channels`] at f (Hz) on the imaginary axis.
    pub fn channels_hz(&self, axis: Axis, f_hz: f64) -> Channels {
        self.channels(axis, Complex64::new(0.0, std::f64::consts::TAU * f_hz))
    }

    /// The real state-space model of the closed loop (see [`StateSpace`]), from eq. 1:
    /// A p' = −H q + M_x, A q' = H p + M_y, α' = p − w_x, β' = q − w_y, M_x = −u_x, M_y = u_y
    /// with u_i = K_i W e_i, W realized as x_w' = A_w x_w + B_w e, W = C_w x_w (strictly proper).
    pub fn state_space(&self) -> StateSpace {
        let (a, h) = (self.unit.a, self.unit.h);
        let k = self.unit.loop_gains();
        let w = self
            .shape
            .state_space()
            .expect("a controller's Q is proper (checked when it is read)");
        let nw = w.order();
        let n = 4 + 2 * nw;
        let mut f = DMatrix::<f64>::zeros(n, n);
        let mut b = DMatrix::<f64>::zeros(n, 2);
        let mut c = DMatrix::<f64>::zeros(4, n);
        f[(0, 1)] = -h / a;
        f[(1, 0)] = h / a;
        f[(2, 0)] = 1.0;
        f[(3, 1)] = 1.0;
        b[(2, 0)] = -1.0;
        b[(3, 1)] = -1.0;
        // channel x fed by β (state 3), channel y fed by α (state 2); u_i = K_i (C_w x + D_w e)
        let (bx, by) = (4, 4 + nw);
        let dw = w.d[(0, 0)];
        for (ch, e, base) in [(0usize, 3usize, bx), (1, 2, by)] {
            for i in 0..nw {
                f[(base + i, e)] = w.b[(i, 0)];
                for j in 0..nw {
                    f[(base + i, base + j)] = w.a[(i, j)];
                }
            }
            // A p' = −H q − u_x;  A q' = H p + u_y
            let (row, sign) = if ch == 0 { (0, -1.0) } else { (1, 1.0) };
            f[(row, e)] += sign * k[ch] * dw / a;
            for j in 0..nw {
                f[(row, base + j)] += sign * k[ch] * w.c[(0, j)] / a;
            }
            // w_x_meas = −u_y/H; w_y_meas = −u_x/H; J_x = −u_x/K_tq,x; J_y = u_y/K_tq,y
            let (meas_row, cur_row, cur_sign) = if ch == 0 { (1, 2, -1.0) } else { (0, 3, 1.0) };
            let tq = self.unit.torquer_gain[ch];
            c[(meas_row, e)] += -k[ch] * dw / h;
            c[(cur_row, e)] += cur_sign * k[ch] * dw / tq;
            for j in 0..nw {
                c[(meas_row, base + j)] += -k[ch] * w.c[(0, j)] / h;
                c[(cur_row, base + j)] += cur_sign * k[ch] * w.c[(0, j)] / tq;
            }
        }
        StateSpace { f, b, c }
    }

    /// Closed-loop poles: the eigenvalues of the state matrix (nalgebra, real Schur form),
    /// sorted by modulus then imaginary part.
    pub fn poles(&self) -> Vec<Complex64> {
        let mut p: Vec<Complex64> = self
            .state_space()
            .f
            .complex_eigenvalues()
            .iter()
            .copied()
            .collect();
        p.sort_by(|a, b| a.norm().total_cmp(&b.norm()).then(a.im.total_cmp(&b.im)));
        p
    }
}

impl StateSpace {
    /// C (s I − F)⁻¹ B at s: `[output][input]` (outputs as in [`StateSpace`]).
    pub fn response(&self, s: Complex64) -> Vec<[Complex64; 2]> {
        let n = self.f.nrows();
        let m = DMatrix::<Complex64>::from_fn(n, n, |i, j| {
            let d = if i == j { s } else { Complex64::new(0.0, 0.0) };
            d - self.f[(i, j)]
        });
        let lu = m.lu();
        let mut out = vec![[Complex64::new(0.0, 0.0); 2]; self.c.nrows()];
        for j in 0..2 {
            let rhs = DVector::<Complex64>::from_fn(n, |i, _| Complex64::from(self.b[(i, j)]));
            let x = lu.solve(&rhs).expect("s is not a pole");
            for (r, row) in out.iter_mut().enumerate() {
                row[j] = (0..n).map(|i| x[i] * self.c[(r, i)]).sum();
            }
        }
        out
    }
}

/// The symmetric model of a unit with equal channels, for comparison: the design's
/// [`RateSensor`] with the unit's A, H and K_x.
pub fn symmetric_equivalent(ul: &UnitLoop) -> RateSensor {
    let u = &ul.unit;
    let gyro = Gyro {
        name: u.name.clone(),
        a: u.a,
        h: u.h,
        angle_sensor_gain: u.angle_sensor_gain[0],
        torquer_gain: u.torquer_gain[0],
        amplifier_gain: u.amplifier_gain[0],
        rate_range_dps: None,
    };
    RateSensor::new(gyro, ul.shape.with_gain(u.loop_gains()[0]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;

    fn rel(a: Complex64, b: Complex64) -> f64 {
        (a - b).norm() / b.norm()
    }

    fn mg4_unit(scale_x: f64, scale_y: f64) -> UnitLoop {
        let e = catalog::find("MG-4").unwrap();
        let mut u = Unit::nominal(&e.gyro, e.gyro.amplifier_gain);
        u.torquer_gain = [u.torquer_gain[0] * scale_x, u.torquer_gain[1] * scale_y];
        UnitLoop::new(u, &e.lp.into(), None)
    }

    #[test]
    fn state_space_equals_eq2_solve() {
        // second method: C (sI − F)⁻¹ B against the Cramer solve of eq. 2, asymmetric unit
        let ul = mg4_unit(1.05, 0.9);
        let ss = ul.state_space();
        for f_hz in [0.3, 1.0, 7.0, 20.0, 150.0, 470.0, 2000.0] {
            let s = Complex64::new(0.0, std::f64::consts::TAU * f_hz);
            let (g, j, r) = (ul.rate_response(s), ul.current_response(s), ss.response(s));
            for inp in 0..2 {
                for out in 0..2 {
                    assert!(rel(r[out][inp], g[out][inp]) < 1e-9, "{f_hz} {out} {inp}");
                    assert!(
                        rel(r[2 + out][inp], j[out][inp]) < 1e-9,
                        "{f_hz} {out} {inp}"
                    );
                }
            }
        }
    }

    /// With equal channels the 2×2 loop's poles are the symmetric model's: the roots of
    /// A² s⁴ D_Q² + (H s D_Q + N_Q)² (a second method, by polynomial roots), for every
    /// catalog gyro.
    #[test]
    fn equal_channels_have_the_symmetric_models_poles() {
        for e in catalog::all() {
            let u = Unit::nominal(&e.gyro, e.gyro.amplifier_gain);
            let ul = UnitLoop::new(u, &e.lp.into(), None);
            let ours = ul.poles();
            let theirs = symmetric_equivalent(&ul).characteristic_poly().roots();
            assert_eq!(ours.len(), theirs.len(), "{}", e.gyro.name);
            for p in &theirs {
                let d = ours
                    .iter()
                    .map(|q| (q - p).norm())
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    d <= 1e-6 * p.norm(),
                    "{}: root {p} not among {ours:?}",
                    e.gyro.name
                );
            }
        }
    }

    #[test]
    fn loop_gains_are_products() {
        let ul = mg4_unit(1.02, 0.98);
        // MG-4: K_as 6.0, K_amp 4.0, K_tq 0.013 (Table 1), by hand
        let k = ul.unit.loop_gains();
        assert!((k[0] - 6.0 * 4.0 * 0.013 * 1.02).abs() < 1e-15);
        assert!((k[1] - 6.0 * 4.0 * 0.013 * 0.98).abs() < 1e-15);
    }
}
