//! Helpers shared by tests/model_consistency.rs and tests/verifier_second_methods.rs:
//! a deterministic generator of loops and a hand-written complex polynomial root finder
//! (Aberth), independent of src/poly.rs; the dense reference optimum of
//! tests/synthesis_optimality.rs and tests/optimum_family.rs (`brute_force`); the probe
//! frequencies and pole check of the sampled references (`sampled`).
#![allow(dead_code)]

pub mod browser;
pub mod brute_force;
pub mod cli;
pub mod raster;
pub mod sampled;

use dtg_synth::model::catalog;
use dtg_synth::model::{Gyro, LoopParams, RateSensor};
use num_complex::Complex64 as C;
use std::f64::consts::PI;

/// Deterministic xorshift64* generator.
pub struct XorShift(pub u64);
impl XorShift {
    pub fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in [0, 1).
    pub fn unif(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Log-uniform factor 10^U(-d, d).
    pub fn factor(&mut self, decades: f64) -> f64 {
        10f64.powf(decades * (2.0 * self.unif() - 1.0))
    }
}

pub fn catalog_loops() -> Vec<RateSensor> {
    catalog::all()
        .into_iter()
        .map(|e| RateSensor::new(e.gyro, e.lp))
        .collect()
}

/// Random loops around the catalog: every parameter perturbed log-uniformly.
pub fn random_loops(n: usize, seed: u64) -> Vec<RateSensor> {
    let cat = catalog::all();
    let mut rng = XorShift(seed);
    (0..n)
        .map(|i| {
            let e = &cat[i % cat.len()];
            let gyro = Gyro {
                name: format!("rand-{i}"),
                a: e.gyro.a * rng.factor(0.4),
                h: e.gyro.h * rng.factor(0.4),
                ..e.gyro.clone()
            };
            let lp = LoopParams {
                k: e.lp.k * rng.factor(0.6),
                t1: e.lp.t1 * rng.factor(0.5),
                t2: e.lp.t2 * rng.factor(0.4),
            };
            RateSensor::new(gyro, lp)
        })
        .collect()
}

pub fn rel(a: C, b: C) -> f64 {
    (a - b).norm() / a.norm().max(b.norm()).max(1e-300)
}

/// Evaluate a complex polynomial (ascending coefficients) and its derivative (Horner).
pub fn cpoly_eval(c: &[C], z: C) -> (C, C) {
    let mut p = C::new(0.0, 0.0);
    let mut dp = C::new(0.0, 0.0);
    for &a in c.iter().rev() {
        dp = dp * z + p;
        p = p * z + a;
    }
    (p, dp)
}

pub fn cpoly_mul(a: &[C], b: &[C]) -> Vec<C> {
    let mut v = vec![C::new(0.0, 0.0); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            v[i + j] += x * y;
        }
    }
    v
}

pub fn cpoly_add(a: &[C], b: &[C]) -> Vec<C> {
    let n = a.len().max(b.len());
    (0..n)
        .map(|i| a.get(i).copied().unwrap_or_default() + b.get(i).copied().unwrap_or_default())
        .collect()
}

/// All roots of a complex polynomial (ascending coefficients) by Aberth–Ehrlich iteration
/// on the monic, frequency-scaled polynomial (s = c·x, c = |a0/an|^(1/n)), started from
/// the Newton polygon of log|b_i| (Bini), then Newton-polished and scaled back.
/// Independent of Poly::roots (which uses companion-matrix eigenvalues).
pub fn aberth_roots(coeffs: &[C]) -> Vec<C> {
    let zeros = coeffs.iter().take_while(|z| z.norm() == 0.0).count();
    let mut a: Vec<C> = coeffs[zeros..].to_vec();
    while a.len() > 1 && a.last().unwrap().norm() == 0.0 {
        a.pop();
    }
    let mut roots = vec![C::new(0.0, 0.0); zeros];
    let n = a.len() - 1;
    if n == 0 {
        return roots;
    }
    let scale = (a[0].norm() / a[n].norm()).powf(1.0 / n as f64);
    let b: Vec<C> = (0..=n)
        .map(|i| a[i] * scale.powi(i as i32 - n as i32) / a[n])
        .collect();
    // Newton polygon: upper convex hull of (i, ln|b_i|).
    let lg: Vec<f64> = b
        .iter()
        .map(|x| {
            if x.norm() > 0.0 {
                x.norm().ln()
            } else {
                f64::NEG_INFINITY
            }
        })
        .collect();
    let mut hull: Vec<usize> = vec![0];
    for i in 1..=n {
        if !lg[i].is_finite() {
            continue;
        }
        while hull.len() >= 2 {
            let (i1, i2) = (hull[hull.len() - 2], hull[hull.len() - 1]);
            let cross = (i2 - i1) as f64 * (lg[i] - lg[i1]) - (i - i1) as f64 * (lg[i2] - lg[i1]);
            if cross >= 0.0 {
                hull.pop();
            } else {
                break;
            }
        }
        hull.push(i);
    }
    let mut z: Vec<C> = Vec::with_capacity(n);
    for w in hull.windows(2) {
        let (i, k) = (w[0], w[1]);
        let m = k - i;
        let r = ((lg[i] - lg[k]) / m as f64).exp();
        for q in 0..m {
            let ang = 2.0 * PI * q as f64 / m as f64 + 2.0 * PI * i as f64 / n as f64 + 0.4;
            z.push(C::from_polar(r, ang));
        }
    }
    assert_eq!(z.len(), n);
    for _ in 0..2000 {
        let mut max_step: f64 = 0.0;
        for k in 0..n {
            let (p, dp) = cpoly_eval(&b, z[k]);
            if p.norm() == 0.0 {
                continue;
            }
            let ratio = p / dp;
            let sum: C = (0..n)
                .filter(|&j| j != k)
                .map(|j| C::new(1.0, 0.0) / (z[k] - z[j]))
                .sum();
            let step = ratio / (C::new(1.0, 0.0) - ratio * sum);
            if step.re.is_finite() && step.im.is_finite() {
                z[k] -= step;
                max_step = max_step.max(step.norm() / z[k].norm().max(1e-300));
            }
        }
        if max_step < 1e-15 {
            break;
        }
    }
    for zk in z.iter_mut() {
        for _ in 0..3 {
            let (p, dp) = cpoly_eval(&b, *zk);
            if dp.norm() == 0.0 {
                break;
            }
            let next = *zk - p / dp;
            if cpoly_eval(&b, next).0.norm() < p.norm() {
                *zk = next;
            } else {
                break;
            }
        }
        roots.push(*zk * scale);
    }
    roots
}

/// The python interpreter of the independent references: the checkout's virtual
/// environment (`.venv/`, made by `.ci/run`) if there is one, else `python3` on PATH.
pub fn python3() -> std::process::Command {
    let venv = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(".venv/bin/python3");
    if venv.is_file() {
        std::process::Command::new(venv)
    } else {
        std::process::Command::new("python3")
    }
}

/// Run tests/python/`name` (extra arguments `args`) with `input` as JSON on stdin; its
/// JSON output. Fails, naming the script and its stderr, where python or python-control
/// is missing (CI installs them: `bash .ci/run`).
pub fn run_python_json(name: &str, args: &[&str], input: &serde_json::Value) -> serde_json::Value {
    use std::io::Write as _;
    use std::process::Stdio;
    let script = format!("{}/tests/python/{name}", env!("CARGO_MANIFEST_DIR"));
    let mut child = python3()
        .arg(&script)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| {
            panic!("cannot start python3 ({e}): run `bash .ci/run` (installs python-control into .venv/)")
        });
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.to_string().as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "{script} failed ({}): {}\n=> python-control/numpy/scipy missing? run `bash .ci/run`",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("JSON from {name}: {e}"))
}

/// A JSON array of [re, im] pairs (a python script's complex numbers).
pub fn cplx(v: &serde_json::Value) -> Vec<C> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|p| C::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
        .collect()
}

/// A JSON array of numbers.
pub fn floats(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// `f` of every item on every core, in the items' order (each thread takes the next item
/// left): for test families whose cases take seconds each.
pub fn parallel_map<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    let next = AtomicUsize::new(0);
    let out: std::sync::Mutex<Vec<(usize, R)>> = std::sync::Mutex::new(Vec::new());
    let workers = std::thread::available_parallelism().map_or(2, |n| n.get());
    std::thread::scope(|sc| {
        for _ in 0..workers {
            sc.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(x) = items.get(i) else { break };
                let r = f(x);
                out.lock().unwrap().push((i, r));
            });
        }
    });
    let mut out = out.into_inner().unwrap();
    out.sort_by_key(|r| r.0);
    out.into_iter().map(|r| r.1).collect()
}
