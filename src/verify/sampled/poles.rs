//! The closed sampled loop as one state-space system: its z-poles (stability), and its
//! response to a body-rate disturbance on the angles (the step response).

use super::sampled_loop::SampledLoop;
use crate::model::lti::{LtiError, StateSpace, Time};
use crate::verify::poles::{sorted_poles, Pole};
use nalgebra::DMatrix;
use num_complex::Complex64;
use std::f64::consts::TAU;

/// One closed-loop pole in z.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ZPole {
    pub re: f64,
    pub im: f64,
    /// |z|: the mode decays where it is below 1.
    pub magnitude: f64,
    /// |arg z|/(2π Ts), Hz, in [0, Nyquist]: the mode's oscillation frequency.
    pub freq_hz: f64,
}

/// The closed loop x[k+1] = A x + B d, [M_x, M_y] = C x + D d, with d the disturbance
/// added to the sampled angles [α, β]. States: plant (4), controller on α (giving M_y),
/// controller on β (giving −M_x), each controller z^(−d) C(z) realized with its delay.
pub fn closed_loop(l: &SampledLoop) -> Result<StateSpace, LtiError> {
    let delayed = l
        .controller
        .clone()
        .with_input_delay(l.sampling.delay_samples as f64 * l.sample_period_s())
        .rational()?;
    let c = StateSpace::from_tf(&delayed)?;
    let (np, nc) = (l.plant.order(), c.order());
    let n = np + 2 * nc;
    let (phi, gam, cp) = (&l.plant.a, &l.plant.b, &l.plant.c);
    let dc = c.d[(0, 0)];
    let mut a = DMatrix::zeros(n, n);
    let mut b = DMatrix::zeros(n, 2);
    let mut out_c = DMatrix::zeros(2, n);
    let mut out_d = DMatrix::zeros(2, 2);
    // M_x = −(Cc x_c2 + Dc (β + d_β)), M_y = Cc x_c1 + Dc (α + d_α).
    for j in 0..np {
        out_c[(0, j)] = -dc * cp[(1, j)];
        out_c[(1, j)] = dc * cp[(0, j)];
    }
    for j in 0..nc {
        out_c[(0, np + nc + j)] = -c.c[(0, j)];
        out_c[(1, np + j)] = c.c[(0, j)];
    }
    out_d[(0, 1)] = -dc;
    out_d[(1, 0)] = dc;
    // Plant: x_p' = Φ x_p + Γ u.
    for i in 0..np {
        for j in 0..np {
            a[(i, j)] = phi[(i, j)];
        }
        for j in 0..n {
            a[(i, j)] += gam[(i, 0)] * out_c[(0, j)] + gam[(i, 1)] * out_c[(1, j)];
        }
        for j in 0..2 {
            b[(i, j)] = gam[(i, 0)] * out_d[(0, j)] + gam[(i, 1)] * out_d[(1, j)];
        }
    }
    // Controllers: x_c1' = Ac x_c1 + Bc (α + d_α); x_c2' = Ac x_c2 + Bc (β + d_β).
    for (off, ch) in [(np, 0), (np + nc, 1)] {
        for i in 0..nc {
            for j in 0..nc {
                a[(off + i, off + j)] = c.a[(i, j)];
            }
            for j in 0..np {
                a[(off + i, j)] = c.b[(i, 0)] * cp[(ch, j)];
            }
            b[(off + i, ch)] = c.b[(i, 0)];
        }
    }
    Ok(StateSpace {
        a,
        b,
        c: out_c,
        d: out_d,
        time: Time::Discrete {
            sample_period_s: l.sample_period_s(),
        },
    })
}

/// The z-poles, sorted by frequency then imaginary part.
pub fn z_poles(cl: &StateSpace, sample_period_s: f64) -> Vec<ZPole> {
    let mut v: Vec<ZPole> = cl
        .poles()
        .into_iter()
        .map(|z| ZPole {
            re: z.re,
            im: z.im,
            magnitude: z.norm(),
            freq_hz: z.arg().abs() / (TAU * sample_period_s),
        })
        .collect();
    v.sort_by(|a, b| a.freq_hz.total_cmp(&b.freq_hz).then(a.im.total_cmp(&b.im)));
    v
}

/// The z-poles mapped to s = ln(z)/Ts (a pole at z = 0, infinitely fast, is left out):
/// damping and decay read as for the analog loop.
pub fn s_poles(z: &[ZPole], sample_period_s: f64) -> Vec<Pole> {
    sorted_poles(
        z.iter()
            .filter(|p| p.magnitude > 0.0)
            .map(|p| Complex64::new(p.re, p.im).ln() / sample_period_s),
    )
}
