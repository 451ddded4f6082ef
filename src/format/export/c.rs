//! `export --to c`: the rebalance controller as a C difference equation, at the design's
//! `sampling:` — C(z) (the continuous controller mapped to z) followed by the computation
//! delay z^-d — in double precision and in fixed point, with a test vector computed by the
//! tool's own discrete simulation (the state-space realization of C(z), not the C code's
//! direct form) and a `main` (under `DTG_TEST_MAIN`) that checks both against it.
//!
//! Direct form II transposed: y = b0 e + w0; w_i = b_(i+1) e − a_(i+1) y + w_(i+1).
//! Fixed point: 32-bit signals in stated units (least significant bits, LSB), the input
//! e_q = e/IN_LSB and the output u_q = u/OUT_LSB; coefficients in Q(FRAC) 32-bit words
//! (b scaled by IN_LSB/OUT_LSB), states and products in 64 bits, the output rounded and
//! saturated to 32 bits.

use super::{num, nums};
use crate::model::lti::StateSpace;
use crate::model::RateSensor;
use crate::spec::sampling::Sampling;
use crate::spec::DesignFile;
use crate::util::quote::c_comment;
use std::f64::consts::PI;
use std::fmt::Write as _;

/// Why a design has no C export.
#[derive(Debug, Clone, PartialEq)]
pub enum CExportError {
    /// The design has no `sampling:`: a difference equation needs a sample rate.
    NoSampling,
    /// The controller has no difference equation at that sampling (its reason).
    Discretization(String),
}

impl std::fmt::Display for CExportError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NoSampling => f.write_str(
                "a C difference equation needs a sample rate: add `sampling: {rate_hz: ..., \
                 delay_samples: ...}` to the design (docs/digital.md)",
            ),
            Self::Discretization(m) => write!(f, "the controller cannot be discretized: {m}"),
        }
    }
}

impl std::error::Error for CExportError {}

/// Samples of the test vector.
pub const TEST_SAMPLES: usize = 2000;

/// Rate range assumed for the fixed-point scaling when the gyro states none, °/s.
pub const DEFAULT_RATE_RANGE_DPS: f64 = 100.0;

/// The fixed-point word of coefficients and signals, bits.
const WORD_BITS: u32 = 32;

/// The discrete controller of a design and what its export states.
#[derive(Debug, Clone)]
pub struct DiscreteController {
    pub sampling: Sampling,
    /// C(z), descending powers of z, `a[0]` = 1 (numerator padded to the same length).
    pub b: Vec<f64>,
    pub a: Vec<f64>,
    /// Output full scale, N·m: the torque that holds twice the rate range (2 H Ω_max).
    pub out_full_scale_nm: f64,
    /// Input full scale, rad: the output full scale over |b0| (or over C's largest
    /// coefficient when b0 = 0).
    pub in_full_scale_rad: f64,
    /// Fractional bits of the fixed-point coefficients.
    pub frac_bits: u32,
    /// The test vector: angle samples, rad, and the torque commands, N·m.
    pub e: Vec<f64>,
    pub u: Vec<f64>,
}

impl DiscreteController {
    /// The fixed-point input's least significant bit, rad: a 32-bit word spans the full
    /// scale.
    pub fn in_lsb_rad(&self) -> f64 {
        self.in_full_scale_rad / 2f64.powi(31)
    }

    /// The fixed-point output's least significant bit, N·m.
    pub fn out_lsb_nm(&self) -> f64 {
        self.out_full_scale_nm / 2f64.powi(31)
    }
}

/// The discrete controller of `design` at its `sampling:`, with its fixed-point scaling and
/// test vector.
pub fn discrete_controller(design: &DesignFile) -> Result<DiscreteController, CExportError> {
    let sampling = design.sampling.ok_or(CExportError::NoSampling)?;
    let rs = RateSensor::new(design.gyro.clone(), design.controller.clone());
    let ts = sampling.sample_period_s();
    let tf = rs
        .controller
        .discrete(sampling.discretization, ts)
        .map_err(|e| CExportError::Discretization(e.to_string()))?;
    let a = tf.den().descending();
    let lead = a[0];
    let a: Vec<f64> = a.iter().map(|x| x / lead).collect();
    let mut b: Vec<f64> = tf.num().descending().iter().map(|x| x / lead).collect();
    while b.len() < a.len() {
        b.insert(0, 0.0);
    }
    let range_dps = design.gyro.rate_range_dps.unwrap_or(DEFAULT_RATE_RANGE_DPS);
    let out_fs = 2.0 * design.gyro.h * range_dps.to_radians();
    let b_scale = if b[0] != 0.0 {
        b[0].abs()
    } else {
        b.iter().fold(0.0, |m: f64, x| m.max(x.abs()))
    };
    let in_fs = out_fs / b_scale;
    let scaled: Vec<f64> = b
        .iter()
        .map(|x| x * in_fs / out_fs)
        .chain(a.iter().copied())
        .collect();
    let largest = scaled.iter().fold(0.0, |m: f64, x| m.max(x.abs()));
    // integer bits so that every coefficient fits a signed word
    let int_bits = (largest.log2().floor() as i64 + 1).max(0) as u32;
    let frac_bits = WORD_BITS - 1 - int_bits;
    let ss = StateSpace::from_tf(&tf).map_err(|e| CExportError::Discretization(e.to_string()))?;
    let (e, u) = test_vector(&ss, sampling, in_fs, out_fs);
    Ok(DiscreteController {
        sampling,
        b,
        a,
        out_full_scale_nm: out_fs,
        in_full_scale_rad: in_fs,
        frac_bits,
        e,
        u,
    })
}

/// Angle samples of three sines (a tenth, a third and 0.9 of Nyquist, the highest at
/// a quarter of the amplitude) and the delayed controller's commands from rest, by the
/// state-space realization of C(z); scaled so that the commands peak at half the output
/// full scale (and the angles stay within the input full scale).
fn test_vector(ss: &StateSpace, s: Sampling, in_fs: f64, out_fs: f64) -> (Vec<f64>, Vec<f64>) {
    let ts = s.sample_period_s();
    let nyq = s.nyquist_hz();
    let e: Vec<f64> = (0..TEST_SAMPLES)
        .map(|k| {
            let t = k as f64 * ts;
            [(0.1, 1.0), (1.0 / 3.0, 0.5), (0.9, 0.25)]
                .iter()
                .map(|&(f, amp)| amp * (2.0 * PI * f * nyq * t).sin())
                .sum::<f64>()
        })
        .collect();
    let y = ss.response(&e);
    let d = s.delay_samples;
    let u: Vec<f64> = (0..TEST_SAMPLES)
        .map(|k| if k < d { 0.0 } else { y[k - d] })
        .collect();
    let peak_u = u.iter().fold(0.0, |m: f64, x| m.max(x.abs()));
    let peak_e = e.iter().fold(0.0, |m: f64, x| m.max(x.abs()));
    let k = (0.5 * out_fs / peak_u).min(0.5 * in_fs / peak_e);
    (
        e.iter().map(|x| x * k).collect(),
        u.iter().map(|x| x * k).collect(),
    )
}

/// The C source of the design's controller (see the module documentation).
pub fn source(design: &DesignFile) -> Result<String, CExportError> {
    let c = discrete_controller(design)?;
    let mut o = String::new();
    header(&mut o, design, &c);
    coefficients(&mut o, &c);
    o.push_str(C_FUNCTIONS);
    test_data(&mut o, &c);
    o.push_str(C_TEST_MAIN);
    Ok(o)
}

fn header(o: &mut String, design: &DesignFile, c: &DiscreteController) {
    let s = &c.sampling;
    let lines = [
        format!(
            "dtg-synth export of design `{}` (gyro {}): the rebalance controller as a",
            design.name, design.gyro.name
        ),
        format!(
            "difference equation at {} Hz, {} sample(s) of computation delay, {} map.",
            num(s.rate_hz),
            s.delay_samples,
            s.discretization.name()
        ),
        "Input e[k]: the angle sample, rad (beta for channel x, alpha for channel y).".into(),
        "Output: the torque command u[k], N.m, C(z) z^-d applied to e (M_x = -C beta,".into(),
        "M_y = +C alpha); the DAC holds it for one sample.".into(),
        format!(
            "Fixed point: {WORD_BITS}-bit signals, IN_LSB = {} rad, OUT_LSB = {} N.m",
            num(c.in_lsb_rad()),
            num(c.out_lsb_nm())
        ),
        format!(
            "(full scales {} rad and {} N.m = 2 H x rate range), coefficients in Q{}.",
            num(c.in_full_scale_rad),
            num(c.out_full_scale_nm),
            c.frac_bits
        ),
        "Build the check: cc -DDTG_TEST_MAIN FILE.c -lm && ./a.out".into(),
    ];
    for l in lines {
        o.push_str(&c_comment(&l));
        o.push('\n');
    }
    o.push_str("#include <stdint.h>\n\n");
}

fn coefficients(o: &mut String, c: &DiscreteController) {
    let n = c.a.len() - 1;
    let d = c.sampling.delay_samples;
    let _ = writeln!(o, "#define DTG_ORDER {n}");
    let _ = writeln!(o, "#define DTG_DELAY {d}");
    let _ = writeln!(o, "#define DTG_FRAC_BITS {}", c.frac_bits);
    let _ = writeln!(
        o,
        "static const double DTG_IN_LSB = {};",
        num(c.in_lsb_rad())
    );
    let _ = writeln!(
        o,
        "static const double DTG_OUT_LSB = {};",
        num(c.out_lsb_nm())
    );
    let _ = writeln!(
        o,
        "/* C(z) = (b0 z^n + ... + bn)/(z^n + a1 z^(n-1) + ... + an) */"
    );
    let _ = writeln!(
        o,
        "static const double dtg_b[DTG_ORDER + 1] = {{{}}};",
        nums(&c.b, ", ")
    );
    let _ = writeln!(
        o,
        "static const double dtg_a[DTG_ORDER + 1] = {{{}}};",
        nums(&c.a, ", ")
    );
    let q = |x: f64| (x * 2f64.powi(c.frac_bits as i32)).round() as i64;
    let ratio = c.in_full_scale_rad / c.out_full_scale_nm;
    let qb: Vec<String> = c.b.iter().map(|&x| q(x * ratio).to_string()).collect();
    let qa: Vec<String> = c.a.iter().map(|&x| q(x).to_string()).collect();
    let _ = writeln!(
        o,
        "/* the same in Q{}: b scaled by IN_LSB/OUT_LSB */",
        c.frac_bits
    );
    let _ = writeln!(
        o,
        "static const int64_t dtg_bq[DTG_ORDER + 1] = {{{}}};",
        qb.join(", ")
    );
    let _ = writeln!(
        o,
        "static const int64_t dtg_aq[DTG_ORDER + 1] = {{{}}};\n",
        qa.join(", ")
    );
}

const C_FUNCTIONS: &str = r"#define DTG_RING (DTG_DELAY > 0 ? DTG_DELAY : 1)

typedef struct {
    double w[DTG_ORDER + 1];
    double ring[DTG_RING];
    unsigned head;
} dtg_state;

typedef struct {
    int64_t w[DTG_ORDER + 1];
    int32_t ring[DTG_RING];
    unsigned head;
} dtg_state_q;

/* At rest. */
static void dtg_init(dtg_state *s) {
    for (int i = 0; i <= DTG_ORDER; i++) s->w[i] = 0.0;
    for (int i = 0; i < DTG_RING; i++) s->ring[i] = 0.0;
    s->head = 0;
}

static void dtg_init_q(dtg_state_q *s) {
    for (int i = 0; i <= DTG_ORDER; i++) s->w[i] = 0;
    for (int i = 0; i < DTG_RING; i++) s->ring[i] = 0;
    s->head = 0;
}

/* One sample: the angle e (rad) in, the torque command (N.m) out. */
static double dtg_step(dtg_state *s, double e) {
    double y = dtg_b[0] * e + s->w[0];
    for (int i = 0; i < DTG_ORDER; i++)
        s->w[i] = dtg_b[i + 1] * e - dtg_a[i + 1] * y + s->w[i + 1];
    if (DTG_DELAY == 0) return y;
    double out = s->ring[s->head];
    s->ring[s->head] = y;
    s->head = (s->head + 1) % DTG_RING;
    return out;
}

/* One sample in fixed point: e_q = e/DTG_IN_LSB in, u_q = u/DTG_OUT_LSB out. */
static int32_t dtg_step_q(dtg_state_q *s, int32_t e_q) {
    int64_t acc = dtg_bq[0] * (int64_t)e_q + s->w[0];
    int64_t r = (acc + ((int64_t)1 << (DTG_FRAC_BITS - 1))) >> DTG_FRAC_BITS;
    int32_t y = r > INT32_MAX ? INT32_MAX : r < INT32_MIN ? INT32_MIN : (int32_t)r;
    for (int i = 0; i < DTG_ORDER; i++)
        s->w[i] = dtg_bq[i + 1] * (int64_t)e_q - dtg_aq[i + 1] * (int64_t)y + s->w[i + 1];
    if (DTG_DELAY == 0) return y;
    int32_t out = s->ring[s->head];
    s->ring[s->head] = y;
    s->head = (s->head + 1) % DTG_RING;
    return out;
}

";

fn test_data(o: &mut String, c: &DiscreteController) {
    let _ = writeln!(o, "#ifdef DTG_TEST_MAIN");
    let _ = writeln!(
        o,
        "/* Test vector: angle samples (rad) and the commands (N.m) of the tool's own"
    );
    let _ = writeln!(
        o,
        "   simulation (state-space realization of C(z), then the delay). */"
    );
    let _ = writeln!(o, "#define DTG_TEST_N {}", c.e.len());
    let rows = |v: &[f64]| {
        v.chunks(4)
            .map(|ch| nums(ch, ", "))
            .collect::<Vec<_>>()
            .join(",\n    ")
    };
    let _ = writeln!(
        o,
        "static const double dtg_test_e[DTG_TEST_N] = {{\n    {}}};",
        rows(&c.e)
    );
    let _ = writeln!(
        o,
        "static const double dtg_test_u[DTG_TEST_N] = {{\n    {}}};",
        rows(&c.u)
    );
}

const C_TEST_MAIN: &str = r#"#include <math.h>
#include <stdio.h>
/* Prints the largest error of each variant over the test vector, relative to the largest
   command, and exits 1 if the double one exceeds 1e-9 or the fixed-point one 1e-3 (the
   Q-format coefficients' rounding moves poles near z = 1, most at high rates). */
int main(void) {
    dtg_state s;
    dtg_state_q sq;
    dtg_init(&s);
    dtg_init_q(&sq);
    double peak = 0.0, err = 0.0, err_q = 0.0;
    for (int k = 0; k < DTG_TEST_N; k++) {
        double u = dtg_step(&s, dtg_test_e[k]);
        int32_t e_q = (int32_t)lround(dtg_test_e[k] / DTG_IN_LSB);
        double u_q = dtg_step_q(&sq, e_q) * DTG_OUT_LSB;
        peak = fmax(peak, fabs(dtg_test_u[k]));
        err = fmax(err, fabs(u - dtg_test_u[k]));
        err_q = fmax(err_q, fabs(u_q - dtg_test_u[k]));
    }
    printf("{\"samples\": %d, \"double_rel_error\": %.3e, \"fixed_rel_error\": %.3e}\n",
           DTG_TEST_N, err / peak, err_q / peak);
    return (err / peak <= 1e-9 && err_q / peak <= 1e-3) ? 0 : 1;
}
#endif
"#;
