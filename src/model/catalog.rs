//! The catalog of the paper's Table 1: five DTGs and their catalog loops.

use crate::model::{Gyro, LoopParams};

/// One Table 1 entry: the gyro and its catalog loop (K = K_as · K_amp · K_tq).
#[derive(Debug, Clone, PartialEq)]
pub struct CatalogEntry {
    pub gyro: Gyro,
    pub lp: LoopParams,
}

/// One row of Table 1: (name, A, H, range °/s, K_as, K_tq, K_amp, T1, T2).
type Row = (&'static str, f64, f64, Option<f64>, f64, f64, f64, f64, f64);

/// Table 1 as printed.
const TABLE1: [Row; 5] = [
    ("GVK-3", 16.9e-6, 280e-4, None, 8.6, 2.5e-1, 4.5, 2e-2, 1e-3),
    (
        "GVK-6",
        9.5e-6,
        200e-4,
        Some(6.0),
        15.5,
        9.2e-3,
        30.0,
        5e-2,
        8e-4,
    ),
    (
        "GVK-16",
        10.65e-7,
        15e-4,
        Some(300.0),
        8.6,
        1.3e-2,
        5.0,
        3e-2,
        15e-4,
    ),
    (
        "MG-4",
        5e-7,
        15e-4,
        Some(150.0),
        6.0,
        1.3e-2,
        4.0,
        1.5e-2,
        1e-3,
    ),
    (
        "KIND 05-91",
        8.75e-7,
        43.6e-4,
        Some(10.0),
        8.3,
        1.2e-2,
        35.0,
        1e-1,
        6e-4,
    ),
];

/// All five catalog entries, in Table 1 order.
pub fn all() -> Vec<CatalogEntry> {
    TABLE1
        .iter()
        .map(|&(name, a, h, range, k_as, k_tq, k_amp, t1, t2)| {
            let gyro = Gyro {
                name: name.to_string(),
                a,
                h,
                angle_sensor_gain: k_as,
                torquer_gain: k_tq,
                amplifier_gain: k_amp,
                rate_range_dps: range,
            };
            let lp = LoopParams {
                k: gyro.catalog_gain(),
                t1,
                t2,
            };
            CatalogEntry { gyro, lp }
        })
        .collect()
}

/// Normalized name for matching: case-insensitive, spaces, '-' and '_' ignored
/// ("mg4", "MG-4", "mg_4" all match MG-4; "kind 05-91", "KIND0591" match KIND 05-91).
fn key(name: &str) -> String {
    name.chars()
        .filter(|c| !matches!(c, ' ' | '-' | '_'))
        .flat_map(char::to_lowercase)
        .collect()
}

/// Look a gyro up by name.
pub fn find(name: &str) -> Option<CatalogEntry> {
    all().into_iter().find(|e| key(&e.gyro.name) == key(name))
}

/// The catalog loop of `gyro` when it is a catalog gyro (its name and the same parameters).
pub fn loop_of(gyro: &Gyro) -> Option<LoopParams> {
    find(&gyro.name).filter(|e| e.gyro == *gyro).map(|e| e.lp)
}

/// The catalog names, for error messages.
pub fn names() -> Vec<&'static str> {
    TABLE1.iter().map(|t| t.0).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gains_as_products_of_table1() {
        // K = K_as · K_amp · K_tq by hand: MG-4 6.0·4.0·0.013 = 0.312.
        assert!((find("mg-4").unwrap().lp.k - 0.312).abs() < 1e-15);
        assert!((find("GVK-3").unwrap().lp.k - 9.675).abs() < 1e-12);
        assert!((find("kind 05-91").unwrap().lp.k - 3.486).abs() < 1e-12);
        assert!(find("MG4").is_some() && find("gvk16").is_some());
        assert!(find("MG-5").is_none());
        assert_eq!(all().len(), 5);
    }

    /// On the catalog's characteristic polynomials, at nominal and scaled gains, the roots
    /// (`Poly::roots`, a Francis QR) are nalgebra's Schur roots: to 1e-11 relative (as
    /// `roots_equal_known_roots`), but for the near-double roots (conditioned as
    /// sqrt(eps)), which agree to 1e-7.
    #[test]
    fn roots_equal_schur_roots_on_the_catalog() {
        use crate::model::{Controller, RateSensor};
        use crate::util::poly::tests::{conjugates_exact, schur_roots};
        use num_complex::Complex64;
        let mut worst: f64 = 0.0;
        for e in all() {
            for f in [0.3, 1.0, 3.0] {
                let c = Controller::from(e.lp).scaled(&[f, 1.0 / f, f]);
                let p = RateSensor::new(e.gyro.clone(), c).characteristic_poly();
                let (new, old) = (p.roots(), schur_roots(&p));
                assert!(conjugates_exact(&new), "{}: {new:?}", e.gyro.name);
                for z in &new {
                    let d = old
                        .iter()
                        .map(|y| (z - y).norm() / z.norm())
                        .fold(f64::INFINITY, f64::min);
                    let sep = new
                        .iter()
                        .filter(|y| *y != z && **y != z.conj())
                        .map(|y| (z - y).norm() / z.norm())
                        .fold(f64::INFINITY, f64::min);
                    let tol = if sep < 1e-3 { 1e-7 } else { 1e-11 };
                    assert!(d <= tol, "{}: {z} {d:e} {old:?}", e.gyro.name);
                    if sep >= 1e-3 {
                        worst = worst.max(d);
                    }
                }
                let max_re = |r: &[Complex64]| r.iter().map(|z| z.re).fold(f64::MIN, f64::max);
                assert!((max_re(&new) - max_re(&old)).abs() <= 1e-12 * max_re(&old).abs());
            }
        }
        eprintln!("worst relative difference of separated roots {worst:e}");
    }
}
