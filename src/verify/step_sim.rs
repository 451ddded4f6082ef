//! The step response by direct simulation of eq. (1) in state space, discretized exactly
//! with the matrix exponential: the verifier's second, independent method beside the
//! partial fractions of `step`, and the samples of the report's step figure.

use super::poles::closed_loop_poles;
use super::step::{step_from_uniform_samples, StepMetrics};
use crate::model::{Compensator, RateSensor};
use crate::util::poly::Poly;
use std::f64::consts::TAU;

/// Step response by direct simulation of eq. (1) in state space (states: absolute rotor
/// rates p = α' + w_x, q = β' + w_y, angles α, β, and per channel the integrator and two
/// lags of Q), discretized exactly with the matrix exponential (nalgebra). A second,
/// independent method for the step response; used where partial fractions are unreliable.
pub fn simulate_step(rs: &RateSensor, comp: Option<&Compensator>) -> StepMetrics {
    let (t, y) = simulate_step_samples(rs, comp, None);
    step_from_uniform_samples(t[1] - t[0], &y, 1.0)
}

/// Samples (t, y) of the main-output step response by exact-discretization simulation.
/// `horizon_s` defaults to 10 time constants of the slowest closed-loop pole.
pub fn simulate_step_samples(
    rs: &RateSensor,
    comp: Option<&Compensator>,
    horizon_s: Option<f64>,
) -> (Vec<f64>, Vec<f64>) {
    let sys = step_system(rs, comp, &[StepOutput::Main]);
    let poles = closed_loop_poles(rs);
    let sigma_min = poles.iter().map(|p| -p.re).fold(f64::INFINITY, f64::min);
    let w_max = poles.iter().map(|p| p.freq_hz * TAU).fold(0.0, f64::max);
    // 40 samples a period of the fastest pole; when ten time constants of the slowest pole
    // would need more than 2·10⁶ steps (a nearly undamped mode), the horizon is cut
    // rather than the step widened, and the step metrics say "not settled".
    let t_end = horizon_s.unwrap_or(10.0 / sigma_min.max(1e-9));
    let dt_max = TAU / (40.0 * w_max.max(1e-300));
    let steps = ((t_end / dt_max).ceil() as usize).clamp(2000, 2_000_000);
    let dt = (t_end / steps as f64).min(dt_max);
    let (t, mut y) = step_samples(&sys, dt, steps);
    (t, y.swap_remove(0))
}

/// Which output of a unit step of w_x a simulation gives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepOutput {
    /// The main channel w_x,meas (with the compensator: x_c = x + C·y).
    Main,
    /// The cross channel w_y,meas (with the compensator: y_c = y − C·x).
    Cross,
}

/// The samples t_i = i·`t_end_s`/`steps`, i = 0..=`steps`, of each of `outputs` (in
/// its order) in one simulation, as [`simulate_step_samples`] with that step: the exact
/// discretization is exact at any step length, so a figure asks for the samples it draws
/// (a few per pixel) rather than the 40 a period of the fastest pole that the step
/// metrics use.
pub fn simulate_step_uniform(
    rs: &RateSensor,
    comp: Option<&Compensator>,
    outputs: &[StepOutput],
    t_end_s: f64,
    steps: usize,
) -> (Vec<f64>, Vec<Vec<f64>>) {
    let steps = steps.max(1);
    let sys = step_system(rs, comp, outputs);
    step_samples(&sys, t_end_s / steps as f64, steps)
}

/// The state-space model of a step simulation: x' = F x with the constant input w_x = 1
/// as the last state, and each output asked for as one row over the states.
struct StepSystem {
    f: nalgebra::DMatrix<f64>,
    rows: Vec<Vec<f64>>,
}

/// The model of `outputs`: eq. (1) with Q on each channel and, with a compensator, one
/// copy of it per output (on y for the main one, on x for the cross one), each output's
/// compensator term folded into its row.
fn step_system(rs: &RateSensor, comp: Option<&Compensator>, outputs: &[StepOutput]) -> StepSystem {
    use nalgebra::DMatrix;
    let (a, h) = (rs.gyro.a, rs.gyro.h);
    // Q per channel, realized from the controller: x_q' = A_q x_q + B_q e, u = C_q x_q + D_q e.
    let q = rs
        .controller
        .state_space()
        .expect("a controller's Q is proper (checked when it is read)");
    let nq = q.order();
    let dq = q.d[(0, 0)];
    // State order: 0 p, 1 q, 2 α, 3 β, the states of Q on α, of Q on β, then one copy of
    // the compensator's states per output (controllable form, driven by the other output).
    // C = num/den, both over den's leading coefficient, ascending (n_i and d_i, d_cdeg = 1).
    let comp: Option<(Vec<f64>, Vec<f64>)> = comp.map(|c| {
        let d = Poly::from_descending(&c.den).ascending().to_vec();
        let num = Poly::from_descending(&c.num);
        let lead = d[d.len() - 1];
        let nasc = (0..d.len())
            .map(|i| num.ascending().get(i).copied().unwrap_or(0.0) / lead)
            .collect();
        (nasc, d.iter().map(|x| x / lead).collect())
    });
    let cdeg = comp.as_ref().map_or(0, |(_, dn)| dn.len() - 1);
    let (qa, qb, s0) = (4, 4 + nq, 4 + 2 * nq);
    let n = s0 + cdeg * outputs.len();
    let mut f = DMatrix::<f64>::zeros(n + 1, n + 1); // last column: input w_x (constant 1)
                                                     // Torque rows: A p' = −H q − u_β, A q' = H p + u_α, u = C_q x_q + D_q e.
    f[(0, 1)] = -h / a;
    f[(1, 0)] = h / a;
    f[(0, 3)] = -dq / a;
    f[(1, 2)] = dq / a;
    for j in 0..nq {
        f[(0, qb + j)] = -q.c[(0, j)] / a;
        f[(1, qa + j)] = q.c[(0, j)] / a;
    }
    // α' = p − w_x; β' = q − w_y (w_y = 0)
    f[(2, 0)] = 1.0;
    f[(2, n)] = -1.0;
    f[(3, 1)] = 1.0;
    for (e, base) in [(2usize, qa), (3, qb)] {
        for i in 0..nq {
            f[(base + i, e)] = q.b[(i, 0)];
            for j in 0..nq {
                f[(base + i, base + j)] = q.a[(i, j)];
            }
        }
    }
    // Loop outputs: main x = −u_α/H, cross y = −u_β/H, as rows over the states.
    let out = |e: usize, base: usize| {
        let mut r = vec![0.0; n + 1];
        r[e] = -dq / h;
        for j in 0..nq {
            r[base + j] = -q.c[(0, j)] / h;
        }
        r
    };
    let (x_row, y_row) = (out(2, qa), out(3, qb));
    let mut rows = Vec::with_capacity(outputs.len());
    for (k, &o) in outputs.iter().enumerate() {
        // x_c = x + C·y; y_c = y − C·x
        let (mut row, drive, sign) = match o {
            StepOutput::Main => (x_row.clone(), &y_row, 1.0),
            StepOutput::Cross => (y_row.clone(), &x_row, -1.0),
        };
        if let Some((nasc, dn)) = &comp {
            let s = s0 + k * cdeg;
            if cdeg > 0 {
                for i in 0..cdeg - 1 {
                    f[(s + i, s + i + 1)] = 1.0;
                }
                for i in 0..cdeg {
                    f[(s + cdeg - 1, s + i)] = -dn[i];
                }
                // input: the other output into the last state
                for (j, v) in drive.iter().enumerate() {
                    f[(s + cdeg - 1, j)] += v;
                }
            }
            // C's output: Σ (b_i − b_n a_i) x_i + b_n (its input)
            for i in 0..cdeg {
                row[s + i] += sign * (nasc[i] - nasc[cdeg] * dn[i]);
            }
            for (r, v) in row.iter_mut().zip(drive) {
                *r += sign * nasc[cdeg] * v;
            }
        }
        rows.push(row);
    }
    StepSystem { f, rows }
}

/// Samples (i·dt, y_i), i = 0..=steps, of each output of [`StepSystem`] from rest.
fn step_samples(sys: &StepSystem, dt: f64, steps: usize) -> (Vec<f64>, Vec<Vec<f64>>) {
    let n = sys.f.nrows();
    let phi = RowBlocks::new(&(&sys.f * dt).exp());
    let mut x = vec![0.0; n];
    x[n - 1] = 1.0;
    let mut next = x.clone();
    let t = (0..=steps).map(|i| i as f64 * dt).collect();
    let mut ys: Vec<Vec<f64>> = sys
        .rows
        .iter()
        .map(|_| Vec::with_capacity(steps + 1))
        .collect();
    for _ in 0..=steps {
        for (y, r) in ys.iter_mut().zip(&sys.rows) {
            y.push(r.iter().zip(&x).map(|(a, b)| a * b).sum::<f64>());
        }
        phi.mul_into(&x, &mut next);
        std::mem::swap(&mut x, &mut next);
    }
    (t, ys)
}

/// A matrix stored for [`RowBlocks::mul_into`]: its rows in blocks of four (the last
/// block padded with zero rows), each block column by column, so that one step of a
/// simulation keeps four sums in registers and reads the matrix in order.
struct RowBlocks {
    rows: usize,
    cols: usize,
    data: Vec<f64>,
}

impl RowBlocks {
    fn new(m: &nalgebra::DMatrix<f64>) -> Self {
        let (rows, cols) = m.shape();
        let blocks = rows.div_ceil(4);
        let mut data = vec![0.0; blocks * 4 * cols];
        for b in 0..blocks {
            for j in 0..cols {
                for r in 0..4 {
                    if 4 * b + r < rows {
                        data[(b * cols + j) * 4 + r] = m[(4 * b + r, j)];
                    }
                }
            }
        }
        Self { rows, cols, data }
    }

    /// out = m·x with every element summed as nalgebra's product for a column right-hand
    /// side does (out = m[:,0]·x_0, then out += m[:,j]·x_j in order of j), so the samples
    /// are the same bits; without its allocation and dispatch per step (a step simulation
    /// takes 10⁴-10⁶ steps).
    fn mul_into(&self, x: &[f64], out: &mut [f64]) {
        let (x0, rest) = (x[0], &x[1..self.cols]);
        for (b, blk) in self.data.chunks_exact(4 * self.cols).enumerate() {
            let mut acc = [blk[0] * x0, blk[1] * x0, blk[2] * x0, blk[3] * x0];
            for (m4, &xj) in blk[4..].chunks_exact(4).zip(rest) {
                for r in 0..4 {
                    acc[r] += m4[r] * xj;
                }
            }
            // the padded rows' sums are dropped
            for (o, a) in out[4 * b..self.rows].iter_mut().zip(acc) {
                *o = a;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::model::{catalog, Compensator, RateSensor};
    use num_complex::Complex64;

    /// The cross output's step response by simulation against partial fractions of the
    /// cross channel N_Q² A s / (H char): the step's transform N_Q² A / (H char) has the
    /// residue N_Q(p)² A / (H char'(p)) at each (simple) closed-loop pole p.
    #[test]
    fn cross_step_matches_partial_fractions() {
        let e = catalog::find("MG-4").unwrap();
        let rs = RateSensor::new(e.gyro.clone(), e.lp);
        let (n, _) = rs.controller.num_den();
        let ch = rs.characteristic_poly();
        let d = ch.derivative();
        let roots = ch.roots();
        let (a, h) = (e.gyro.a, e.gyro.h);
        let y = |t: f64| {
            roots
                .iter()
                .map(|&p| {
                    let np = n.eval(p);
                    np * np * a / (h * d.eval(p)) * (p * t).exp()
                })
                .sum::<Complex64>()
                .re
        };
        let (ts, ys) =
            super::simulate_step_uniform(&rs, None, &[super::StepOutput::Cross], 0.2, 2000);
        let ys = &ys[0];
        let peak = ys.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(peak > 1e-3, "{peak}");
        for i in (0..=2000).step_by(50) {
            assert!(
                (ys[i] - y(ts[i])).abs() < 1e-6 * peak.max(1.0),
                "t {}: {} vs {}",
                ts[i],
                ys[i],
                y(ts[i])
            );
        }
        // With a compensator C: y_c = y - C·x; a constant C = c gives y - c·x exactly.
        let c = 0.01;
        let comp = Compensator {
            num: vec![c],
            den: vec![1.0],
        };
        let (_, xs) =
            super::simulate_step_uniform(&rs, None, &[super::StepOutput::Main], 0.2, 2000);
        let (_, yc) =
            super::simulate_step_uniform(&rs, Some(&comp), &[super::StepOutput::Cross], 0.2, 2000);
        for i in (0..=2000).step_by(50) {
            assert!((yc[0][i] - (ys[i] - c * xs[0][i])).abs() < 1e-9, "{i}");
        }
    }

    /// Both outputs of one simulation are each output's own simulation: with a dynamic
    /// compensator (one copy per output, driven by the other output), in either order.
    #[test]
    fn outputs_of_one_simulation_are_their_own_simulations() {
        use super::StepOutput::{Cross, Main};
        let e = catalog::find("MG-4").unwrap();
        let rs = RateSensor::new(e.gyro.clone(), e.lp);
        let comp = Compensator {
            num: vec![0.002, 0.05],
            den: vec![0.01, 1.0],
        };
        for c in [None, Some(&comp)] {
            let (t, both) = super::simulate_step_uniform(&rs, c, &[Cross, Main], 0.1, 1500);
            let (t1, main) = super::simulate_step_uniform(&rs, c, &[Main], 0.1, 1500);
            let (_, cross) = super::simulate_step_uniform(&rs, c, &[Cross], 0.1, 1500);
            assert_eq!(t, t1);
            let peak = main[0].iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for i in 0..t.len() {
                assert!((both[1][i] - main[0][i]).abs() < 1e-12 * peak, "{i}");
                assert!((both[0][i] - cross[0][i]).abs() < 1e-12 * peak, "{i}");
            }
            // the compensator acts: its cross output differs from the loop's own
            if c.is_some() {
                let (_, plain) = super::simulate_step_uniform(&rs, None, &[Cross], 0.1, 1500);
                assert!((0..t.len()).any(|i| (plain[0][i] - cross[0][i]).abs() > 1e-6));
            }
        }
    }

    #[test]
    fn mat_vec_is_nalgebras_product_bit_for_bit() {
        // Wide-ranging entries (10^-6..10^6, both signs) so rounding differs with any other
        // summation order.
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let u = (state >> 11) as f64 / (1u64 << 53) as f64;
            let e = ((state >> 3) % 13) as i32 - 6;
            (u - 0.5) * 10f64.powi(e)
        };
        for n in [1, 2, 3, 4, 5, 8, 11, 15] {
            for _ in 0..200 {
                let m = nalgebra::DMatrix::<f64>::from_fn(n, n, |_, _| next());
                let x = nalgebra::DVector::<f64>::from_fn(n, |_, _| next());
                let mut out = nalgebra::DVector::<f64>::zeros(n);
                super::RowBlocks::new(&m).mul_into(x.as_slice(), out.as_mut_slice());
                let reference = &m * &x;
                for i in 0..n {
                    assert_eq!(out[i].to_bits(), reference[i].to_bits(), "n = {n}, row {i}");
                }
            }
        }
    }
}
