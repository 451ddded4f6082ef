//! Real state-space realizations of the 2×2 gyro loop, built here from the model's
//! parameters by series and feedback connections of small blocks (no numerical library):
//! the plant of eqs. 1-2, the controller C = Q·[[0, 1], [−1, 0]], the closed loop from the
//! case rates to the measured rates, and the decoupling compensator.
//!
//! Conventions (as tests/python/robustness_ref.py and the verifier): the torquer feedback is
//! u = −C·y (M_x_tq = −Q·β, M_y_tq = +Q·α); the measured rates are w_x_meas = −Q·α/H,
//! w_y_meas = −Q·β/H; the compensator gives x_c = x + C_c·y, y_c = y − C_c·x.

use crate::model::{Compensator, RateSensor};

/// A dense matrix, row-major.
pub type Mat = Vec<Vec<f64>>;

/// x' = A x + B u, y = C x + D u, with the names of states, inputs and outputs.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    pub a: Mat,
    pub b: Mat,
    pub c: Mat,
    pub d: Mat,
    pub states: Vec<String>,
    pub inputs: Vec<String>,
    pub outputs: Vec<String>,
}

fn zeros(r: usize, c: usize) -> Mat {
    vec![vec![0.0; c]; r]
}

fn names(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

/// Matrix product; `inner` is the shared dimension (needed when a side has no rows).
fn mul(x: &Mat, y: &Mat, inner: usize, cols: usize) -> Mat {
    x.iter()
        .map(|row| {
            (0..cols)
                .map(|j| (0..inner).map(|k| row[k] * y[k][j]).sum())
                .collect()
        })
        .collect()
}

/// Block matrix [[x11, x12], [x21, x22]] (x11 and x21 of width `w1`, x12 and x22 of `w2`).
fn block2(x11: &Mat, x12: &Mat, x21: &Mat, x22: &Mat, w1: usize, w2: usize) -> Mat {
    let row = |l: Option<&Vec<f64>>, r: Option<&Vec<f64>>| -> Vec<f64> {
        let mut v = l.cloned().unwrap_or_else(|| vec![0.0; w1]);
        v.extend(r.cloned().unwrap_or_else(|| vec![0.0; w2]));
        v
    };
    let top = x11.len().max(x12.len());
    let bottom = x21.len().max(x22.len());
    (0..top)
        .map(|i| row(x11.get(i), x12.get(i)))
        .chain((0..bottom).map(|i| row(x21.get(i), x22.get(i))))
        .collect()
}

/// Leading zeros removed (descending coefficients); an all-zero list becomes [0].
pub fn trim(desc: &[f64]) -> Vec<f64> {
    let first = desc.iter().position(|&x| x != 0.0).unwrap_or(desc.len());
    let v = desc[first..].to_vec();
    if v.is_empty() {
        vec![0.0]
    } else {
        v
    }
}

/// SISO controllable canonical form of a proper num/den (descending powers of s):
/// with den = d0 (s^n + a_{n−1} s^{n−1} + … + a0), the last row of A is (−a0 … −a_{n−1}),
/// B = e_n, D = num_n/d0 (the direct term), C the remainder's coefficients, ascending.
pub fn ccf(num: &[f64], den: &[f64], prefix: &str) -> StateSpace {
    let den = trim(den);
    let n = den.len() - 1;
    let d0 = den[0];
    let num = trim(num);
    assert!(num.len() <= n + 1, "improper transfer function");
    let mut nm = vec![0.0; n + 1 - num.len()];
    nm.extend(num.iter().map(|x| x / d0));
    let dn: Vec<f64> = den.iter().map(|x| x / d0).collect();
    let direct = nm[0];
    // Ascending: a[i] = coefficient of s^i of the monic den, beta[i] of the remainder.
    let a: Vec<f64> = (0..n).map(|i| dn[n - i]).collect();
    let beta: Vec<f64> = (0..n).map(|i| nm[n - i] - direct * dn[n - i]).collect();
    let mut am = zeros(n, n);
    for (i, row) in am.iter_mut().enumerate().take(n.saturating_sub(1)) {
        row[i + 1] = 1.0;
    }
    if n > 0 {
        am[n - 1] = a.iter().map(|x| -x).collect();
    }
    let mut bm = zeros(n, 1);
    if n > 0 {
        bm[n - 1][0] = 1.0;
    }
    StateSpace {
        a: am,
        b: bm,
        c: vec![beta],
        d: vec![vec![direct]],
        states: (1..=n).map(|i| format!("{prefix}{i}")).collect(),
        inputs: names(&["u"]),
        outputs: names(&["y"]),
    }
}

/// Q(s), the controller's realization (`Controller::state_space`: for the paper's loop
/// the PI 1 + 1/(T1 s), then K/(T2 s + 1) and 1/(T2 s + 1)), states `q{tag}_1..n`. Input:
/// an angle (rad); output: a torque (N·m). Q is strictly proper (checked when it is read).
pub fn q_block(rs: &RateSensor, tag: &str) -> StateSpace {
    let q = rs
        .controller
        .state_space()
        .expect("a controller's Q is proper (checked when it is read)");
    let n = q.order();
    let rows = |m: &nalgebra::DMatrix<f64>| -> Mat {
        (0..m.nrows())
            .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
            .collect()
    };
    StateSpace {
        a: rows(&q.a),
        b: rows(&q.b),
        c: rows(&q.c),
        d: rows(&q.d),
        states: (1..=n).map(|i| format!("q{tag}_{i}")).collect(),
        inputs: names(&["e"]),
        outputs: names(&["u"]),
    }
}

/// The plant of eqs. 1-2: inputs (M_x, M_y, N·m; w_x, w_y, rad/s), outputs (α, β, rad).
/// States α, β and the rotor rates p = α' + w_x, q = β' + w_y (rad/s), which take the case
/// rates without their derivative: α' = p − w_x, β' = q − w_y, A p' = M_x − H q,
/// A q' = M_y + H p.
pub fn plant(rs: &RateSensor) -> StateSpace {
    let (a, h) = (rs.gyro.a, rs.gyro.h);
    StateSpace {
        a: vec![
            vec![0.0, 0.0, 1.0, 0.0],
            vec![0.0, 0.0, 0.0, 1.0],
            vec![0.0, 0.0, 0.0, -h / a],
            vec![0.0, 0.0, h / a, 0.0],
        ],
        b: vec![
            vec![0.0, 0.0, -1.0, 0.0],
            vec![0.0, 0.0, 0.0, -1.0],
            vec![1.0 / a, 0.0, 0.0, 0.0],
            vec![0.0, 1.0 / a, 0.0, 0.0],
        ],
        c: vec![vec![1.0, 0.0, 0.0, 0.0], vec![0.0, 1.0, 0.0, 0.0]],
        d: zeros(2, 4),
        states: names(&["alpha", "beta", "p", "q"]),
        inputs: names(&["M_x", "M_y", "w_x", "w_y"]),
        outputs: names(&["alpha", "beta"]),
    }
}

/// Two SISO blocks side by side (block-diagonal).
fn append(x: &StateSpace, y: &StateSpace) -> StateSpace {
    let (nx, ny) = (x.a.len(), y.a.len());
    let (mx, my) = (x.d[0].len(), y.d[0].len());
    let mut states = x.states.clone();
    states.extend(y.states.iter().cloned());
    StateSpace {
        a: block2(&x.a, &zeros(nx, ny), &zeros(ny, nx), &y.a, nx, ny),
        b: block2(&x.b, &zeros(nx, my), &zeros(ny, mx), &y.b, mx, my),
        c: block2(&x.c, &zeros(1, ny), &zeros(1, nx), &y.c, nx, ny),
        d: block2(&x.d, &zeros(1, my), &zeros(1, mx), &y.d, mx, my),
        states,
        inputs: Vec::new(),
        outputs: Vec::new(),
    }
}

/// The 2×2 block diag(G, G)·M with a constant 2×2 M on the inputs.
fn diag_times(g: &StateSpace, m: [[f64; 2]; 2], tags: [&str; 2]) -> StateSpace {
    let rename = |t: &str| {
        let mut s = g.clone();
        s.states = g.states.iter().map(|n| format!("{n}_{t}")).collect();
        s
    };
    let mut s = append(&rename(tags[0]), &rename(tags[1]));
    let mm: Mat = m.iter().map(|r| r.to_vec()).collect();
    s.b = mul(&s.b, &mm, 2, 2);
    s.d = mul(&s.d, &mm, 2, 2);
    s
}

/// The controller C(s) = Q(s)·[[0, 1], [−1, 0]] (negative feedback u = −C y): inputs α, β;
/// outputs Q·β = −M_x_tq and −Q·α = −M_y_tq (N·m). States: the Q block of the x torquer
/// (input β, `qx_*`) and of the y torquer (input α, `qy_*`).
pub fn controller(rs: &RateSensor) -> StateSpace {
    let q = |tag: &str| q_block(rs, tag);
    let mut s = append(&q("x"), &q("y"));
    // Block x reads β, block y reads α; outputs (Q β, −Q α).
    s.b = mul(&s.b, &vec![vec![0.0, 1.0], vec![1.0, 0.0]], 2, 2);
    s.c[1] = s.c[1].iter().map(|x| -x).collect();
    s.d = zeros(2, 2);
    s.inputs = names(&["alpha", "beta"]);
    s.outputs = names(&["neg_M_x_tq", "neg_M_y_tq"]);
    s
}

/// Closed loop of plant and controller (u = −C y), inputs (w_x, w_y, rad/s), outputs the
/// measured rates (w_x_meas, w_y_meas, rad/s) = (1/H)·[[0, 1], [−1, 0]]·(C y). From w_x,
/// output 1 is the main channel (eq. 3) and output 2 the cross channel (eq. 4). States: the
/// plant's, then the controller's (10 in all).
pub fn closed_loop(rs: &RateSensor) -> StateSpace {
    let p = plant(rs);
    let c = controller(rs);
    let (np, nc) = (p.a.len(), c.a.len());
    let bu: Mat = p.b.iter().map(|r| r[0..2].to_vec()).collect();
    let bw: Mat = p.b.iter().map(|r| r[2..4].to_vec()).collect();
    let neg_bu_cc: Mat = mul(&bu, &c.c, 2, nc)
        .into_iter()
        .map(|r| r.into_iter().map(|x| -x).collect())
        .collect();
    let bc_cp = mul(&c.b, &p.c, 2, np);
    let a = block2(&p.a, &neg_bu_cc, &bc_cp, &c.a, np, nc);
    let b = block2(&bw, &Vec::new(), &zeros(nc, 2), &Vec::new(), 2, 0);
    let h = rs.gyro.h;
    let meas = vec![vec![0.0, 1.0 / h], vec![-1.0 / h, 0.0]];
    let c_out = block2(
        &zeros(2, np),
        &mul(&meas, &c.c, 2, nc),
        &Vec::new(),
        &Vec::new(),
        np,
        nc,
    );
    let mut states = p.states.clone();
    states.extend(c.states.iter().cloned());
    StateSpace {
        a,
        b,
        c: c_out,
        d: zeros(2, 2),
        states,
        inputs: names(&["w_x", "w_y"]),
        outputs: names(&["w_x_meas", "w_y_meas"]),
    }
}

/// The compensator on the measured rates, x_c = x + C_c·y, y_c = y − C_c·x: two copies of
/// C_c(s) in controllable canonical form (`ca*` reads y, `cb*` reads x).
pub fn compensator(comp: &Compensator) -> StateSpace {
    let g = ccf(&comp.num, &comp.den, "c");
    let mut s = diag_times(&g, [[0.0, 1.0], [1.0, 0.0]], ["a", "b"]);
    let dc = g.d[0][0];
    s.c[1] = s.c[1].iter().map(|x| -x).collect();
    s.d = vec![vec![1.0, dc], vec![-dc, 1.0]];
    s.inputs = names(&["w_x_meas", "w_y_meas"]);
    s.outputs = names(&["w_x_c", "w_y_c"]);
    s
}

/// Series connection: `second` driven by the outputs of `first`.
/// A = [[A1, 0], [B2 C1, A2]], B = [B1; B2 D1], C = [D2 C1, C2], D = D2 D1.
pub fn series(first: &StateSpace, second: &StateSpace) -> StateSpace {
    let (n1, n2) = (first.a.len(), second.a.len());
    let (m, k, p) = (
        first.inputs.len(),
        first.outputs.len(),
        second.outputs.len(),
    );
    assert_eq!(second.inputs.len(), k, "series: dimensions");
    let a = block2(
        &first.a,
        &zeros(n1, n2),
        &mul(&second.b, &first.c, k, n1),
        &second.a,
        n1,
        n2,
    );
    let b = block2(
        &first.b,
        &Vec::new(),
        &mul(&second.b, &first.d, k, m),
        &Vec::new(),
        m,
        0,
    );
    let c = block2(
        &mul(&second.d, &first.c, k, n1),
        &second.c,
        &Vec::new(),
        &Vec::new(),
        n1,
        n2,
    );
    let d = mul(&second.d, &first.d, k, m);
    let mut states = first.states.clone();
    states.extend(second.states.iter().cloned());
    StateSpace {
        a,
        b,
        c: if c.is_empty() { vec![Vec::new(); p] } else { c },
        d,
        states,
        inputs: first.inputs.clone(),
        outputs: second.outputs.clone(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ccf_matches_the_transfer_function() {
        // C(s) = (2 s² + 3 s + 4)/(5 s² + 6 s + 7): D = 2/5, at s = j: hand value.
        let g = ccf(&[2.0, 3.0, 4.0], &[5.0, 6.0, 7.0], "c");
        let s = num_complex::Complex64::new(0.0, 1.0);
        let want = (2.0 * s * s + 3.0 * s + 4.0) / (5.0 * s * s + 6.0 * s + 7.0);
        // (sI − A)^-1 B for the 2-state companion: [1, s]ᵀ / (s² + a1 s + a0).
        let (a0, a1) = (-g.a[1][0], -g.a[1][1]);
        let den = s * s + a1 * s + a0;
        let got = (g.c[0][0] + g.c[0][1] * s) / den + g.d[0][0];
        assert!((got - want).norm() < 1e-15 * want.norm(), "{got} vs {want}");
    }
}
