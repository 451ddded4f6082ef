//! The bench's elastic suspension (paper, eq. 7, Fig. 6-7): linear stiffnesses and natural
//! frequencies of the platform on its strips, beside the paper's stated figures. Pure
//! library code: no I/O, no printing.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Young's modulus assumed for spring steel 50KhFA (50ХФА), Pa.
///
/// Source: the usual handbook value for spring steels, E ≈ 2.1·10^5 MPa (Russian steel
/// handbooks list 2.0-2.1·10^5 MPa at 20 °C for 50ХФА-class steels). The paper does not
/// print E; this value was NOT verified against a specific handbook in this crate.
pub const STEEL_50KHFA_YOUNGS_PA: f64 = 2.1e11;

/// Poisson's ratio assumed for steel (only used for the shear-corrected vertical stiffness).
pub const STEEL_POISSON: f64 = 0.3;

/// Timoshenko shear coefficient of a rectangular section (5/6).
const SHEAR_COEFF_RECT: f64 = 5.0 / 6.0;

/// Geometry and material of the bench suspension (paper, Fig. 6-7). SI units.
///
/// Model behind the fields (inferred from eq. 7 and Fig. 7): `strips` identical flat
/// strips lie radially, equally spaced around the platform; each is clamped to the base
/// at one end and to the platform rim (radius R) at the other. The strip thickness `h`
/// lies in the plane of the platform's rotation (so in-plane bending uses
/// J_z = b·h³/12), the width `b` lies along the rotation axis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SuspensionInputs {
    /// Young's modulus E of the strip material, Pa.
    pub youngs_modulus_pa: f64,
    /// Poisson's ratio ν (shear modulus G = E/(2(1+ν)) for the shear-corrected figure).
    pub poisson_ratio: f64,
    /// Strip length L, m.
    pub strip_length_m: f64,
    /// Strip width b (along the rotation axis), m.
    pub strip_width_m: f64,
    /// Strip thickness h (in the plane of rotation), m.
    pub strip_thickness_m: f64,
    /// Platform radius R (rotation axis to the strip's platform end), m.
    pub platform_radius_m: f64,
    /// Moment of inertia J_p of the platform with the gyro about its rotation axis,
    /// kg·m². The paper does not give it (None in [`paper_example`]).
    pub platform_inertia_kg_m2: Option<f64>,
    /// Mass of the platform with the gyro, kg (0.5 kg in the paper).
    pub platform_mass_kg: f64,
    /// Number of strips. Eq. 7's factor 16 is 4 strips × 4·E·J_z(...)/L³ per strip.
    pub strips: usize,
}

/// Stiffnesses and natural frequencies of the suspension ([`suspension`]).
///
/// Non-positive or non-finite inputs are not rejected: the formulas then give NaN or
/// infinite values (never a panic); natural frequencies are NaN when the stiffness is
/// negative/NaN or the mass is not positive.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SuspensionResult {
    /// J_z = b·h³/12, m⁴ (eq. 7): in-plane (thin-direction) bending of one strip.
    pub section_inertia_in_plane_m4: f64,
    /// h·b³/12, m⁴: out-of-plane (wide-direction) bending of one strip.
    pub section_inertia_out_of_plane_m4: f64,
    /// Angular stiffness of one strip, 4·E·J_z·(3RL + 3R² + L²)/L³, N·m/rad.
    pub strip_angular_stiffness_n_m_per_rad: f64,
    /// Angular stiffness k = strips · 4·E·J_z·(3RL + 3R² + L²)/L³ (eq. 7 for 4 strips), N·m/rad.
    pub angular_stiffness_n_m_per_rad: f64,
    /// Axial (tension) stiffness of one strip, E·b·h/L, N/m.
    pub strip_axial_stiffness_n_per_m: f64,
    /// Radial (in-plane translational) stiffness, N/m: strips/2 · (E·b·h/L + 12·E·J_z/L³)
    /// for ≥ 3 equally spaced strips (isotropic; for 4 strips, 2 in tension + 2 in thin
    /// bending); 1 or 2 (collinear) strips: along their axis, strips · E·b·h/L.
    pub radial_stiffness_n_per_m: f64,
    /// Vertical (along the rotation axis) stiffness, N/m, Euler-Bernoulli clamped-guided
    /// bending in the wide direction: strips · 12·E·(h·b³/12)/L³.
    pub vertical_stiffness_n_per_m: f64,
    /// The same with Timoshenko shear deflection: divided by 1 + 12·E·I/(κ·G·b·h·L²),
    /// κ = 5/6, G = E/(2(1+ν)) (b/L = 1/3 in the paper, so shear is not negligible).
    pub vertical_stiffness_shear_corrected_n_per_m: f64,
    /// f_p = (1/2π)·sqrt(k/J_p), Hz (after eq. 7); None without a positive J_p.
    pub angular_natural_hz: Option<f64>,
    /// (1/2π)·sqrt(k_radial/m), Hz.
    pub radial_natural_hz: f64,
    /// (1/2π)·sqrt(k_vertical/m), Hz (Euler-Bernoulli stiffness).
    pub vertical_natural_hz: f64,
    /// (1/2π)·sqrt(k_vertical_shear/m), Hz.
    pub vertical_natural_shear_corrected_hz: f64,
}

/// The figures the paper states for its bench (text before eq. 7).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SuspensionStated {
    pub angular_stiffness_n_m_per_rad: f64,
    pub radial_stiffness_n_per_m: f64,
    pub vertical_stiffness_n_per_m: f64,
    pub platform_mass_kg: f64,
    pub radial_natural_hz: f64,
    pub vertical_natural_hz: f64,
}

/// The paper's bench: R = 39 mm; steel 50KhFA strips L = 45 mm, b = 15 mm, h = 0.153 mm;
/// 0.5 kg on the platform; 4 strips (eq. 7's factor 16); J_p not given.
pub fn paper_example() -> SuspensionInputs {
    SuspensionInputs {
        youngs_modulus_pa: STEEL_50KHFA_YOUNGS_PA,
        poisson_ratio: STEEL_POISSON,
        strip_length_m: 45e-3,
        strip_width_m: 15e-3,
        strip_thickness_m: 0.153e-3,
        platform_radius_m: 39e-3,
        platform_inertia_kg_m2: None,
        platform_mass_kg: 0.5,
        strips: 4,
    }
}

/// The paper's stated figures: k = 2.9 N·m/rad, radial 2.1e7 N/m, vertical 4.2e6 N/m,
/// with 0.5 kg natural frequencies 1042 Hz (radial) and 466 Hz (vertical).
///
/// How they compare with [`suspension`]`(&`[`paper_example`]`())` (E = 2.1e11 Pa):
/// - Angular: eq. 7 gives k = 1.957 N·m/rad, not 2.9 (ratio 1.482). Not explained by
///   the inputs: 6 strips (factor 24) would give 2.935; h = 0.1744 mm or E = 3.11e11 Pa
///   would give 2.9. The paper's own f_p formula, (1/π)·sqrt(E·b·h³(…)/(3·J_p·L³)), is
///   consistent with the factor 16, i.e. with 1.957 N·m/rad.
/// - Radial: 2·E·b·h/L (two strips in tension per direction, the two others in thin
///   bending add 2·124 N/m) = 2.142e7 N/m: reproduces 2.1e7, and with 0.5 kg gives
///   1041.7 Hz ≈ 1042 Hz. The rounded 2.1e7 gives 1031.4 Hz: the paper's frequencies
///   were evidently computed from unrounded stiffnesses.
/// - Vertical: 466 Hz with 0.5 kg implies 4.29e6 N/m (not the rounded 4.2e6, which gives
///   461.3 Hz); the paper's frequency ratio squared is (1042/466)² = 5.00. Euler-Bernoulli
///   clamped-guided bending of 4 strips in the wide direction gives 4.76e6 N/m (491 Hz),
///   with Timoshenko shear 3.53e6 N/m (423 Hz): the paper's figure lies between; no model
///   here reproduces it (it may come from the ANSYS model the paper mentions).
pub fn paper_stated() -> SuspensionStated {
    SuspensionStated {
        angular_stiffness_n_m_per_rad: 2.9,
        radial_stiffness_n_per_m: 2.1e7,
        vertical_stiffness_n_per_m: 4.2e6,
        platform_mass_kg: 0.5,
        radial_natural_hz: 1042.0,
        vertical_natural_hz: 466.0,
    }
}

/// Natural frequency (1/2π)·sqrt(stiffness/inertia), Hz: linear (N/m, kg) or angular
/// (N·m/rad, kg·m²). NaN unless stiffness ≥ 0 and inertia > 0 (both finite).
pub fn natural_frequency_hz(stiffness: f64, inertia: f64) -> f64 {
    if stiffness.is_finite() && inertia.is_finite() && stiffness >= 0.0 && inertia > 0.0 {
        (stiffness / inertia).sqrt() / (2.0 * PI)
    } else {
        f64::NAN
    }
}

/// Stiffnesses of the suspension: eq. 7 for the angular one (generalized to `strips`
/// strips, eq. 7 being 4 of them) and the linear models documented on
/// [`SuspensionResult`]. See [`paper_stated`] for the comparison with the paper.
pub fn suspension(p: &SuspensionInputs) -> SuspensionResult {
    let e = p.youngs_modulus_pa;
    let (l, b, h, r) = (
        p.strip_length_m,
        p.strip_width_m,
        p.strip_thickness_m,
        p.platform_radius_m,
    );
    let n = p.strips as f64;
    let l3 = l * l * l;
    let jz = b * h * h * h / 12.0;
    let jw = h * b * b * b / 12.0;
    // One strip clamped at the base, its other end moving with the platform rim:
    // tip displacement R·α and tip slope α; the clamped-clamped beam's strain energy
    // ½·(E·J/L³)·(12δ² - 12Lδθ + 4L²θ²) with δ = -R·α, θ = α gives
    // k_1 = 4·E·J_z·(3R² + 3RL + L²)/L³; eq. 7 = 4·k_1.
    let strip_k = 4.0 * e * jz * (3.0 * r * l + 3.0 * r * r + l * l) / l3;
    let angular = n * strip_k;
    let axial = e * b * h / l;
    let thin_bending = 12.0 * e * jz / l3;
    let radial = match p.strips {
        0 => 0.0,
        1 | 2 => n * axial,
        _ => 0.5 * n * (axial + thin_bending),
    };
    let vertical = n * 12.0 * e * jw / l3;
    let g = e / (2.0 * (1.0 + p.poisson_ratio));
    let phi = 12.0 * e * jw / (SHEAR_COEFF_RECT * g * b * h * l * l);
    let vertical_shear = vertical / (1.0 + phi);
    let m = p.platform_mass_kg;
    let angular_natural_hz = p
        .platform_inertia_kg_m2
        .map(|jp| natural_frequency_hz(angular, jp))
        .filter(|f| f.is_finite());
    SuspensionResult {
        section_inertia_in_plane_m4: jz,
        section_inertia_out_of_plane_m4: jw,
        strip_angular_stiffness_n_m_per_rad: strip_k,
        angular_stiffness_n_m_per_rad: angular,
        strip_axial_stiffness_n_per_m: axial,
        radial_stiffness_n_per_m: radial,
        vertical_stiffness_n_per_m: vertical,
        vertical_stiffness_shear_corrected_n_per_m: vertical_shear,
        angular_natural_hz,
        radial_natural_hz: natural_frequency_hz(radial, m),
        vertical_natural_hz: natural_frequency_hz(vertical, m),
        vertical_natural_shear_corrected_hz: natural_frequency_hz(vertical_shear, m),
    }
}

/// One computed figure of the suspension beside the paper's stated one.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StatedComparison {
    pub quantity: String,
    pub unit: String,
    pub computed: f64,
    pub paper: f64,
    /// computed / paper.
    pub ratio: f64,
    /// What the difference means, with the numbers that test the obvious explanations.
    pub note: String,
}

/// Moment of inertia J_p that gives the platform the angular natural frequency `f_hz`
/// with stiffness `k`: J_p = k/(2π f)², kg·m² (NaN unless both are positive).
pub fn inertia_for_frequency(k: f64, f_hz: f64) -> f64 {
    if k > 0.0 && f_hz > 0.0 && k.is_finite() && f_hz.is_finite() {
        k / (2.0 * PI * f_hz).powi(2)
    } else {
        f64::NAN
    }
}

/// Stiffness that gives `f_hz` with `inertia` (kg or kg·m²): (2π f)²·inertia.
fn stiffness_for_frequency(f_hz: f64, inertia: f64) -> f64 {
    (2.0 * PI * f_hz).powi(2) * inertia
}

fn g4(x: f64) -> String {
    crate::util::fmt::sig(x, 4)
}

/// The suspension of `p` beside the paper's stated figures ([`paper_stated`]), each with a
/// note that checks the obvious explanations numerically (never tuned to the paper).
pub fn compare_with_paper(p: &SuspensionInputs, r: &SuspensionResult) -> Vec<StatedComparison> {
    let s = paper_stated();
    let row = |q: &str, unit: &str, computed: f64, paper: f64, note: String| StatedComparison {
        quantity: q.to_string(),
        unit: unit.to_string(),
        computed,
        paper,
        ratio: computed / paper,
        note,
    };
    let k = r.angular_stiffness_n_m_per_rad;
    let want = s.angular_stiffness_n_m_per_rad;
    let strips_needed = want / r.strip_angular_stiffness_n_m_per_rad;
    let h_needed_mm = p.strip_thickness_m * (want / k).cbrt() * 1e3;
    let e_needed = p.youngs_modulus_pa * want / k;
    let m = p.platform_mass_kg;
    vec![
        row(
            "angular stiffness k (eq. 7)",
            "N·m/rad",
            k,
            want,
            format!(
                "eq. 7 as printed (factor 16 = {} strips × 4·E·J_z(3RL + 3R² + L²)/L³). The \
                 paper's 2.9 would need {} strips, or h = {} mm, or E = {} Pa; the paper's own \
                 f_p formula, (1/π)·sqrt(E·b·h³(…)/(3·J_p·L³)), has the same factor 16, so it \
                 agrees with the computed value, not with 2.9",
                p.strips,
                g4(strips_needed),
                g4(h_needed_mm),
                g4(e_needed)
            ),
        ),
        row(
            "radial stiffness",
            "N/m",
            r.radial_stiffness_n_per_m,
            s.radial_stiffness_n_per_m,
            format!(
                "strips/2·(E·b·h/L + 12·E·J_z/L³): two strips in tension per direction ({} N/m \
                 each), the two others in thin bending",
                g4(r.strip_axial_stiffness_n_per_m)
            ),
        ),
        row(
            "vertical stiffness",
            "N/m",
            r.vertical_stiffness_n_per_m,
            s.vertical_stiffness_n_per_m,
            format!(
                "Euler-Bernoulli clamped-guided bending of the strips in the wide direction; \
                 with Timoshenko shear {} N/m. The paper's figure lies between (the paper \
                 mentions an ANSYS model); the 466 Hz it states with {} kg implies {} N/m",
                g4(r.vertical_stiffness_shear_corrected_n_per_m),
                g4(s.platform_mass_kg),
                g4(stiffness_for_frequency(
                    s.vertical_natural_hz,
                    s.platform_mass_kg
                ))
            ),
        ),
        row(
            "radial natural frequency",
            "Hz",
            r.radial_natural_hz,
            s.radial_natural_hz,
            format!(
                "(1/2π)·sqrt(k_radial/m), m = {} kg. The paper's rounded 2.1e7 N/m would give {} \
                 Hz: its frequencies were computed from unrounded stiffnesses",
                g4(m),
                g4(natural_frequency_hz(
                    s.radial_stiffness_n_per_m,
                    s.platform_mass_kg
                ))
            ),
        ),
        row(
            "vertical natural frequency",
            "Hz",
            r.vertical_natural_hz,
            s.vertical_natural_hz,
            format!(
                "(1/2π)·sqrt(k_vertical/m), Euler-Bernoulli; with shear {} Hz. The paper's \
                 rounded 4.2e6 N/m would give {} Hz",
                g4(r.vertical_natural_shear_corrected_hz),
                g4(natural_frequency_hz(
                    s.vertical_stiffness_n_per_m,
                    s.platform_mass_kg
                ))
            ),
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn degenerate_suspension_does_not_panic() {
        let mut p = paper_example();
        p.strip_length_m = 0.0;
        p.platform_mass_kg = 0.0;
        p.platform_inertia_kg_m2 = Some(-1.0);
        p.strips = 0;
        let r = suspension(&p);
        assert!(r.angular_natural_hz.is_none());
        assert!(r.radial_natural_hz.is_nan());
    }
}
