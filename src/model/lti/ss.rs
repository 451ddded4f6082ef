//! State-space realizations: x' = A x + B u, y = C x + D u (or x[k+1] = A x[k] + B u[k]).

use super::{LtiError, Time, TransferFunction};
use nalgebra::DMatrix;
use num_complex::Complex64;

/// A state-space system with real matrices.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub d: DMatrix<f64>,
    pub time: Time,
}

impl StateSpace {
    /// The controllable canonical form of a proper SISO transfer function (its delay left
    /// out), its states scaled by the powers of the denominator's root scale ω₀:
    /// with D = d_n (x^n + a_{n−1} x^{n−1} + … + a_0) and N/d_n = D_direct·D/d_n + Σ β_i x^i,
    /// the companion form (last row −a_0 … −a_{n−1}, B = e_n, C = β) under the diagonal
    /// similarity x_i = ω₀^i z_i, so that every entry is of the order of ω₀ (a DTG loop's
    /// coefficients span twenty decades).
    pub fn from_tf(tf: &TransferFunction) -> Result<Self, LtiError> {
        let (num, den) = (tf.num(), tf.den());
        if den.ascending().iter().all(|&c| c == 0.0) {
            return Err(LtiError::ZeroDenominator);
        }
        if !tf.is_proper() {
            return Err(LtiError::Improper {
                num_degree: num.degree(),
                den_degree: den.degree(),
            });
        }
        let n = den.degree();
        let lead = den.leading();
        let d_asc: Vec<f64> = den.ascending().iter().map(|x| x / lead).collect();
        let n_asc: Vec<f64> = (0..=n)
            .map(|i| num.ascending().get(i).copied().unwrap_or(0.0) / lead)
            .collect();
        let direct = n_asc[n];
        let w0 = root_scale(&d_asc);
        let pow = |i: usize| w0.powi(i as i32);
        let mut a = DMatrix::zeros(n, n);
        for i in 0..n.saturating_sub(1) {
            a[(i, i + 1)] = w0;
        }
        for j in 0..n {
            a[(n - 1, j)] = -d_asc[j] * pow(j) / pow(n - 1);
        }
        let mut b = DMatrix::zeros(n, 1);
        if n > 0 {
            b[(n - 1, 0)] = 1.0 / pow(n - 1);
        }
        let mut c = DMatrix::from_fn(1, n, |_, j| (n_asc[j] - direct * d_asc[j]) * pow(j));
        // A uniform scaling of the states (B/g, C·g) makes the largest entries of B and C
        // equal: a closed loop built from them keeps its entries within a few decades.
        let (bmax, cmax) = (b.amax(), c.amax());
        if bmax > 0.0 && cmax > 0.0 {
            let g = (bmax / cmax).sqrt();
            if g.is_finite() && g > 0.0 {
                b /= g;
                c *= g;
            }
        }
        Ok(Self {
            a,
            b,
            c,
            d: DMatrix::from_element(1, 1, direct),
            time: tf.time(),
        })
    }

    /// The series of first-order sections of a transfer function with real poles and zeros
    /// given in zero-pole-gain form, gain · Π (s − z)/Π (s − p): the physical blocks of an
    /// analog loop, whose states keep the scales of its signals. Poles and zeros are taken
    /// in order of magnitude; zero i pairs with pole i as (s − z)/(s − p) = 1 + (p − z)/(s − p),
    /// each pole left is a lag −p/(s − p) of unit static gain (an integrator 1/s at p = 0),
    /// and the remaining gain enters at the first lag. For the paper's loop: the PI
    /// 1 + 1/(T1 s), then K/(T2 s + 1), then 1/(T2 s + 1). None where a root is complex or
    /// the zeros outnumber the poles.
    pub fn from_zpk(gain: f64, zeros: &[Complex64], poles: &[Complex64]) -> Option<Self> {
        if zeros.len() > poles.len() || zeros.iter().chain(poles).any(|r| r.im != 0.0) {
            return None;
        }
        let sorted = |v: &[Complex64]| {
            let mut r: Vec<f64> = v.iter().map(|z| z.re).collect();
            r.sort_by(|a, b| a.abs().total_cmp(&b.abs()));
            r
        };
        let (z, p) = (sorted(zeros), sorted(poles));
        let (n, m) = (p.len(), z.len());
        let lag_gain: f64 = p[m..].iter().filter(|x| **x != 0.0).map(|x| -x).product();
        let mut extra = gain / lag_gain;
        // Sections (a, b, c, d): x' = a x + b u, y = c x + d u.
        let mut sections: Vec<[f64; 4]> = (0..n)
            .map(|i| match (z.get(i), p[i]) {
                (Some(&zi), pi) => [pi, 1.0, pi - zi, 1.0],
                (None, 0.0) => [0.0, 1.0, 1.0, 0.0],
                (None, pi) => [pi, -pi, 1.0, 0.0],
            })
            .collect();
        match (m..n).next() {
            Some(first_lag) => sections[first_lag][1] *= extra,
            None => {
                if let Some(last) = sections.last_mut() {
                    last[2] *= extra;
                    last[3] *= extra;
                    extra = 1.0;
                }
            }
        }
        let mut a = DMatrix::zeros(n, n);
        let mut b = DMatrix::zeros(n, 1);
        // The input of section i as (state coefficients, input coefficient).
        let (mut r, mut g) = (vec![0.0; n], if n == 0 { extra } else { 1.0 });
        for (i, &[ai, bi, ci, di]) in sections.iter().enumerate() {
            for j in 0..n {
                a[(i, j)] = bi * r[j];
            }
            a[(i, i)] += ai;
            b[(i, 0)] = bi * g;
            for x in r.iter_mut() {
                *x *= di;
            }
            r[i] += ci;
            g *= di;
        }
        Some(Self {
            a,
            b,
            c: DMatrix::from_row_slice(1, n, &r),
            d: DMatrix::from_element(1, 1, g),
            time: Time::Continuous,
        })
    }

    pub fn order(&self) -> usize {
        self.a.nrows()
    }

    /// Φ = e^(A t) and Γ = ∫₀ᵗ e^(A τ) dτ B, from the exponential of [[A, B], [0, 0]]·t.
    fn hold_matrices(&self, t: f64) -> (DMatrix<f64>, DMatrix<f64>) {
        let (n, m) = (self.order(), self.b.ncols());
        let mut aug = DMatrix::zeros(n + m, n + m);
        aug.view_mut((0, 0), (n, n)).copy_from(&(&self.a * t));
        aug.view_mut((0, n), (n, m)).copy_from(&(&self.b * t));
        let e = aug.exp();
        (
            e.view((0, 0), (n, n)).into_owned(),
            e.view((0, n), (n, m)).into_owned(),
        )
    }

    /// The exact discretization with a zero-order hold on the input, period `sample_period_s`
    /// (DESIGN.md, "The sampled loop"). A sampled system is returned as it is.
    pub fn zoh(&self, sample_period_s: f64) -> Self {
        if let Time::Discrete { .. } = self.time {
            return self.clone();
        }
        let (phi, gamma) = self.hold_matrices(sample_period_s);
        Self {
            a: phi,
            b: gamma,
            c: self.c.clone(),
            d: self.d.clone(),
            time: Time::Discrete { sample_period_s },
        }
    }

    /// Eigenvalues of A (faer's dense eigensolver).
    pub fn poles(&self) -> Vec<Complex64> {
        let n = self.order();
        if n == 0 {
            return Vec::new();
        }
        let m = faer::Mat::<f64>::from_fn(n, n, |i, j| self.a[(i, j)]);
        m.eigenvalues()
            .unwrap_or_else(|_| vec![Complex64::new(f64::NAN, f64::NAN); n])
    }

    /// C (xI − A)⁻¹ B + D of input 0 to output 0 at x = jω (or z = e^(jωTs)).
    pub fn freq_response(&self, w_rad_s: f64) -> Complex64 {
        let x = match self.time {
            Time::Continuous => Complex64::new(0.0, w_rad_s),
            Time::Discrete { sample_period_s } => {
                Complex64::from_polar(1.0, w_rad_s * sample_period_s)
            }
        };
        self.response_at(x)
    }

    /// C (x I − A)⁻¹ B + D of input 0 to output 0 at a complex point x (s or z).
    pub fn response_at(&self, x: Complex64) -> Complex64 {
        let n = self.order();
        let d = Complex64::new(self.d[(0, 0)], 0.0);
        if n == 0 {
            return d;
        }
        let m = DMatrix::from_fn(n, n, |i, j| {
            let diag = if i == j { x } else { Complex64::new(0.0, 0.0) };
            diag - self.a[(i, j)]
        });
        let b = DMatrix::from_fn(n, 1, |i, _| Complex64::new(self.b[(i, 0)], 0.0));
        match m.lu().solve(&b) {
            Some(v) => {
                (0..n)
                    .map(|i| v[(i, 0)] * self.c[(0, i)])
                    .sum::<Complex64>()
                    + d
            }
            None => Complex64::new(f64::INFINITY, 0.0),
        }
    }

    /// Unit-step response (input 0, output 0) of a continuous system from rest, at
    /// t_0 + i·dt, i < count (t_0 ≥ 0): exact at any dt.
    pub(super) fn step_uniform(&self, t0: f64, dt: f64, count: usize) -> Vec<f64> {
        let n = self.order();
        let d = self.d[(0, 0)];
        if n == 0 {
            return vec![d; count];
        }
        let (_, gamma0) = self.hold_matrices(t0);
        let (phi, gamma) = self.hold_matrices(dt);
        let mut x = gamma0.column(0).into_owned();
        let g = gamma.column(0).into_owned();
        let mut y = Vec::with_capacity(count);
        for _ in 0..count {
            y.push((&self.c * &x)[(0, 0)] + d);
            x = &phi * &x + &g;
        }
        y
    }

    /// Unit-step response of a sampled system from rest: y[0..count].
    pub(super) fn step_samples(&self, count: usize) -> Vec<f64> {
        self.response(&vec![1.0; count])
    }

    /// The outputs y[k] of a discrete system from rest for the inputs `u` (input 0 to
    /// output 0): x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k].
    pub fn response(&self, u: &[f64]) -> Vec<f64> {
        let n = self.order();
        let d = self.d[(0, 0)];
        let mut x = nalgebra::DVector::<f64>::zeros(n);
        let b = self.b.column(0).into_owned();
        let mut y = Vec::with_capacity(u.len());
        for &uk in u {
            y.push(if n == 0 {
                d * uk
            } else {
                (&self.c * &x)[(0, 0)] + d * uk
            });
            if n > 0 {
                x = &self.a * &x + &b * uk;
            }
        }
        y
    }
}

/// The geometric mean of the magnitudes of the nonzero roots of a monic polynomial
/// (ascending coefficients): (|a_z|)^(1/(n−z)), z the number of roots at 0; 1 if none.
fn root_scale(monic_asc: &[f64]) -> f64 {
    let n = monic_asc.len() - 1;
    let z = monic_asc.iter().take_while(|&&c| c == 0.0).count();
    if n == 0 || z >= n {
        return 1.0;
    }
    let w = monic_asc[z].abs().powf(1.0 / (n - z) as f64);
    if w.is_finite() && w > 0.0 {
        w
    } else {
        1.0
    }
}
