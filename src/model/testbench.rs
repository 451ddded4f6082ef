//! Rotary-vibration test bench and ADC plan (paper, second half: eqs. 5-7, Table 2,
//! conclusions). Pure library code: no I/O, no printing.
//!
//! Three parts:
//! 1. [`suspension`]: the bench's elastic suspension (eq. 7) and its linear stiffnesses,
//!    next to the paper's stated figures ([`paper_stated`]).
//! 2. [`table2`]: the ADC modules of Table 2 as data, with the printed and the computed
//!    (2·range/2^bits) resolutions.
//! 3. [`bench_plan`]: for a loop ([`RateSensor`]) and a list of frequencies, the set rate
//!    amplitude (eqs. 5-6 and the bench's 2° limit), the expected main and cross
//!    voltages on the measuring resistor, the ADC resolution they require
//!    (U ≥ 100·U_min for 1 %) and which Table 2 modules qualify.
//!
//! [`paper_cross_voltage_v`] is the paper's closed form of the cross voltage, written
//! independently of [`RateSensor::channels_hz`] as a cross-check.

use crate::model::{Gyro, LoopParams, RateSensor};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

// ---------------------------------------------------------------------------------------
// 1. Suspension (eq. 7)
// ---------------------------------------------------------------------------------------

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

// ---------------------------------------------------------------------------------------
// 1b. Suspension against the paper's stated figures
// ---------------------------------------------------------------------------------------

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

// ---------------------------------------------------------------------------------------
// 2. ADC modules (Table 2)
// ---------------------------------------------------------------------------------------

/// One ADC module of Table 2, values as printed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AdcModule {
    pub name: String,
    /// ADC word length, bits.
    pub bits: u32,
    /// Input ranges, ± full scale, V.
    pub ranges_v: Vec<f64>,
    /// Voltage resolution per range, mV, as printed (same order as `ranges_v`).
    pub resolution_mv: Vec<f64>,
    /// Maximum conversion rate as printed, Hz.
    pub max_sample_rate_hz: f64,
    /// True where the printed value is implausible (USB-1402's 50 000 kHz).
    #[serde(default)]
    pub printed_value_doubtful: bool,
    #[serde(default)]
    pub note: Option<String>,
    /// Sample rate used for qualification where it differs from the printed one, Hz.
    #[serde(default)]
    pub qualification_sample_rate_hz: Option<f64>,
}

impl AdcModule {
    /// One LSB for every range, 2·range/2^bits, mV (to check the printed resolutions).
    pub fn computed_resolution_mv(&self) -> Vec<f64> {
        self.ranges_v
            .iter()
            .map(|&r| lsb_mv(r, self.bits))
            .collect()
    }
    /// The sample rate used to qualify the module, Hz.
    pub fn effective_sample_rate_hz(&self) -> f64 {
        self.qualification_sample_rate_hz
            .unwrap_or(self.max_sample_rate_hz)
    }
    /// Index of the smallest range with range ≥ `peak_v` (None if none does or the
    /// peak is not finite).
    pub fn smallest_range_for(&self, peak_v: f64) -> Option<usize> {
        if !peak_v.is_finite() {
            return None;
        }
        self.ranges_v
            .iter()
            .enumerate()
            .filter(|(_, &r)| r >= peak_v)
            .min_by(|a, b| a.1.total_cmp(b.1))
            .map(|(i, _)| i)
    }
}

/// 2·range/2^bits in mV.
fn lsb_mv(range_v: f64, bits: u32) -> f64 {
    2.0 * range_v / 2f64.powi(bits.min(1023) as i32) * 1e3
}

/// Table 2 of the paper. The printed resolutions agree with 2·range/2^bits rounded
/// (e.g. 20 V/2^14 = 1.22 mV, 14 V/2^16 = 0.214 mV, 20 V/2^18 = 0.076 mV printed 0.08).
/// QMBox17-16: printed 18 bit, and the printed resolutions are 18-bit ones, although the
/// name suggests 16 bit; kept as printed. USB-1402: "50 000 kHz" is implausible for a
/// 14-bit USB module; it is kept as printed but flagged, and 50 kHz is used for
/// qualification (the conservative reading, which also matches the paper's conclusion
/// that recommends only the three other modules, as 50 kHz < 200 kHz).
pub fn table2() -> Vec<AdcModule> {
    let m = |name: &str, bits, ranges: &[f64], res: &[f64], rate_khz: f64| AdcModule {
        name: name.to_string(),
        bits,
        ranges_v: ranges.to_vec(),
        resolution_mv: res.to_vec(),
        max_sample_rate_hz: rate_khz * 1e3,
        printed_value_doubtful: false,
        note: None,
        qualification_sample_rate_hz: None,
    };
    let mut usb = m("USB-1402", 14, &[10.0, 1.0], &[1.2, 0.12], 50_000.0);
    usb.printed_value_doubtful = true;
    usb.note = Some(
        "printed 50 000 kHz: 50 MS/s is implausible for a 14-bit USB module, likely \
         50 kHz; 50 kHz is used for qualification"
            .to_string(),
    );
    usb.qualification_sample_rate_hz = Some(50e3);
    vec![
        m(
            "L-Card E14-440",
            14,
            &[10.0, 2.5, 0.625, 0.156],
            &[1.2, 0.31, 0.076, 0.019],
            400.0,
        ),
        m("ZETLAB 210", 16, &[7.0], &[0.21], 500.0),
        m("QMBox17-16", 18, &[10.0, 5.0], &[0.08, 0.04], 1000.0),
        usb,
    ]
}

// ---------------------------------------------------------------------------------------
// 3. Bench plan
// ---------------------------------------------------------------------------------------

/// Options of [`bench_plan`]; `Default` is the paper's bench.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BenchOptions {
    /// Measuring resistor R_x = R_y, Ω (100 Ω in the paper).
    pub resistor_ohm: f64,
    /// Bench angular amplitude limit, ° (2°).
    pub bench_amplitude_limit_deg: f64,
    /// Highest bench frequency, Hz (20 Hz); points above are computed but flagged.
    pub bench_max_freq_hz: f64,
    /// Wanted rate amplitude, °/s; None: the gyro's range, or 10 °/s without one.
    pub target_rate_dps: Option<f64>,
    /// Relative measurement error, % (1 % ⇒ U ≥ 100·U_min).
    pub relative_error_pct: f64,
    /// The paper's recommended ADC conversion rate, Hz (200 kHz, conclusions);
    /// reported separately, qualification uses 2·f (Nyquist).
    pub recommended_sample_rate_hz: f64,
    /// ADC modules to qualify (Table 2).
    pub adcs: Vec<AdcModule>,
}

impl Default for BenchOptions {
    fn default() -> Self {
        Self {
            resistor_ohm: 100.0,
            bench_amplitude_limit_deg: 2.0,
            bench_max_freq_hz: 20.0,
            target_rate_dps: None,
            relative_error_pct: 1.0,
            recommended_sample_rate_hz: 200e3,
            adcs: table2(),
        }
    }
}

/// Which limit set the rate amplitude w_x0.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RateLimit {
    /// The wanted rate (`target_rate_dps`).
    Target,
    /// The gyro's measuring range (eq. 6: γ ≤ w_max/ω).
    GyroRange,
    /// The bench amplitude (γ ≤ 2°).
    BenchAmplitude,
}

/// How one ADC module fares against a requirement.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModuleQualification {
    pub name: String,
    /// Smallest range holding the peak voltage, ± V (None: the peak exceeds all ranges).
    pub range_v: Option<f64>,
    /// Printed resolution in that range, mV (used for qualification).
    pub resolution_mv: Option<f64>,
    /// 2·range/2^bits in that range, mV.
    pub computed_resolution_mv: Option<f64>,
    /// Sample rate used, Hz (see [`AdcModule::effective_sample_rate_hz`]).
    pub sample_rate_hz: f64,
    /// Printed resolution ≤ U_min.
    pub resolution_ok: bool,
    /// Sample rate ≥ 2·f.
    pub sample_rate_ok: bool,
    /// Sample rate ≥ the paper's recommended 200 kHz.
    pub meets_recommended_sample_rate: bool,
    /// Range found, resolution_ok and sample_rate_ok.
    pub qualifies: bool,
}

/// One frequency of the plan. Rates are amplitudes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BenchPoint {
    pub freq_hz: f64,
    pub omega_rad_s: f64,
    /// freq_hz ≤ bench_max_freq_hz.
    pub within_bench_range: bool,
    /// Set rate amplitude w_x0 = min(target, w_max, γ_bench·ω), °/s (eq. 5).
    pub rate_amplitude_dps: f64,
    pub rate_limit: RateLimit,
    /// Angular amplitude γ = w_x0/ω, ° (eq. 5-6).
    pub amplitude_deg: f64,
    /// |w_x_meas/w_x| (eq. 4).
    pub main_gain: f64,
    /// |w_y_meas/w_x| (eq. 4).
    pub cross_gain: f64,
    pub main_rate_dps: f64,
    pub cross_rate_dps: f64,
    /// Cross error relative to the set rate, %.
    pub cross_error_pct: f64,
    /// Torquer currents J = H·|w_meas|/K_tq (w in rad/s), A.
    pub main_current_a: f64,
    pub cross_current_a: f64,
    /// U = R·J, V.
    pub main_voltage_v: f64,
    pub cross_voltage_v: f64,
    /// max(U_main, U_cross), V: what the ADC range must hold.
    pub peak_voltage_v: f64,
    /// U_min = U_cross·Δ/100 (Δ = relative_error_pct), mV.
    pub required_resolution_mv: f64,
    /// 2·f, Hz.
    pub required_sample_rate_hz: f64,
    pub modules: Vec<ModuleQualification>,
}

/// Whole-test requirement: one range per module for all frequencies.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BenchSummary {
    /// Frequency of the smallest cross voltage, Hz.
    pub worst_case_freq_hz: Option<f64>,
    /// Smallest cross voltage over the frequencies, V.
    pub min_cross_voltage_v: Option<f64>,
    /// U_min from it, mV.
    pub required_resolution_mv: Option<f64>,
    /// Largest peak voltage over the frequencies, V.
    pub max_peak_voltage_v: Option<f64>,
    /// 2·(highest frequency), Hz.
    pub required_sample_rate_hz: f64,
    /// The paper's 200 kHz recommendation, Hz.
    pub recommended_sample_rate_hz: f64,
    /// Every module: smallest range holding the largest peak, resolution vs the
    /// summary's U_min, sample rate vs 2·f_max.
    pub modules: Vec<ModuleQualification>,
    /// The qualifying modules with their chosen range: (name, ± V).
    pub qualifying: Vec<(String, f64)>,
}

/// The plan of [`bench_plan`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BenchPlan {
    pub gyro: String,
    pub resistor_ohm: f64,
    /// The wanted rate amplitude used, °/s.
    pub target_rate_dps: f64,
    /// The gyro's range w_max, °/s (None: no eq. 6 limit).
    pub rate_range_dps: Option<f64>,
    pub points: Vec<BenchPoint>,
    /// Frequencies skipped: ≤ 0 or not finite (no oscillation to set).
    pub skipped_freqs_hz: Vec<f64>,
    pub summary: BenchSummary,
}

fn qualify(
    adc: &AdcModule,
    peak_v: f64,
    required_mv: f64,
    required_rate_hz: f64,
    recommended_rate_hz: f64,
) -> ModuleQualification {
    let idx = adc.smallest_range_for(peak_v);
    let range_v = idx.map(|i| adc.ranges_v[i]);
    let resolution_mv = idx.and_then(|i| adc.resolution_mv.get(i).copied());
    let computed_resolution_mv = range_v.map(|r| lsb_mv(r, adc.bits));
    let sample_rate_hz = adc.effective_sample_rate_hz();
    let resolution_ok = resolution_mv.is_some_and(|r| r <= required_mv);
    let sample_rate_ok = sample_rate_hz >= required_rate_hz;
    ModuleQualification {
        name: adc.name.clone(),
        range_v,
        resolution_mv,
        computed_resolution_mv,
        sample_rate_hz,
        resolution_ok,
        sample_rate_ok,
        meets_recommended_sample_rate: sample_rate_hz >= recommended_rate_hz,
        qualifies: range_v.is_some() && resolution_ok && sample_rate_ok,
    }
}

/// The bench plan of the paper's second half for a loop `rs` at `freqs_hz`.
///
/// Per frequency f (ω = 2πf): w_x0 = min(target, w_max, γ_bench·ω) (eqs. 5-6 and the
/// bench's 2°), γ = w_x0/ω; main and cross rates |main|·w_x0, |cross|·w_x0 from
/// [`RateSensor::channels_hz`] (eq. 4); currents J = H·|w_meas|/K_tq; U = R·J;
/// U_min = U_cross·Δ/100; ADC qualification as in [`ModuleQualification`].
/// Frequencies ≤ 0 or non-finite are skipped and listed in `skipped_freqs_hz`.
/// A gyro without range (or a non-positive one) has no eq. 6 limit.
pub fn bench_plan(rs: &RateSensor, freqs_hz: &[f64], opts: &BenchOptions) -> BenchPlan {
    let gyro = &rs.gyro;
    let range = gyro.rate_range_dps.filter(|r| *r > 0.0 && r.is_finite());
    let target = opts.target_rate_dps.or(gyro.rate_range_dps).unwrap_or(10.0);
    let w_max = range.unwrap_or(f64::INFINITY);
    let r_ohm = opts.resistor_ohm;
    let h_over_ktq = gyro.h / gyro.torquer_gain;
    let mut points = Vec::new();
    let mut skipped = Vec::new();
    for &f in freqs_hz {
        if !(f.is_finite() && f > 0.0) {
            skipped.push(f);
            continue;
        }
        let omega = 2.0 * PI * f;
        let bench_dps = opts.bench_amplitude_limit_deg * omega;
        let (mut w0, mut limit) = (target, RateLimit::Target);
        if w_max < w0 {
            (w0, limit) = (w_max, RateLimit::GyroRange);
        }
        if bench_dps < w0 {
            (w0, limit) = (bench_dps, RateLimit::BenchAmplitude);
        }
        let ch = rs.channels_hz(f);
        let (main_gain, cross_gain) = (ch.main.norm(), ch.cross.norm());
        let w0_rad = w0.to_radians();
        let main_current_a = h_over_ktq * main_gain * w0_rad;
        let cross_current_a = h_over_ktq * cross_gain * w0_rad;
        let main_voltage_v = r_ohm * main_current_a;
        let cross_voltage_v = r_ohm * cross_current_a;
        let peak_voltage_v = main_voltage_v.max(cross_voltage_v);
        let required_resolution_mv = cross_voltage_v * opts.relative_error_pct / 100.0 * 1e3;
        let required_sample_rate_hz = 2.0 * f;
        let modules = opts
            .adcs
            .iter()
            .map(|a| {
                qualify(
                    a,
                    peak_voltage_v,
                    required_resolution_mv,
                    required_sample_rate_hz,
                    opts.recommended_sample_rate_hz,
                )
            })
            .collect();
        points.push(BenchPoint {
            freq_hz: f,
            omega_rad_s: omega,
            within_bench_range: f <= opts.bench_max_freq_hz,
            rate_amplitude_dps: w0,
            rate_limit: limit,
            amplitude_deg: w0 / omega,
            main_gain,
            cross_gain,
            main_rate_dps: main_gain * w0,
            cross_rate_dps: cross_gain * w0,
            cross_error_pct: cross_gain * 100.0,
            main_current_a,
            cross_current_a,
            main_voltage_v,
            cross_voltage_v,
            peak_voltage_v,
            required_resolution_mv,
            required_sample_rate_hz,
            modules,
        });
    }
    let worst = points
        .iter()
        .filter(|p| p.cross_voltage_v.is_finite())
        .min_by(|a, b| a.cross_voltage_v.total_cmp(&b.cross_voltage_v));
    let max_peak = points
        .iter()
        .map(|p| p.peak_voltage_v)
        .filter(|v| v.is_finite())
        .max_by(f64::total_cmp);
    let required_sample_rate_hz = points
        .iter()
        .map(|p| p.required_sample_rate_hz)
        .fold(0.0, f64::max);
    let required_mv = worst.map(|p| p.required_resolution_mv);
    let modules: Vec<ModuleQualification> = match (required_mv, max_peak) {
        (Some(req), Some(peak)) => opts
            .adcs
            .iter()
            .map(|a| {
                qualify(
                    a,
                    peak,
                    req,
                    required_sample_rate_hz,
                    opts.recommended_sample_rate_hz,
                )
            })
            .collect(),
        _ => Vec::new(),
    };
    let qualifying = modules
        .iter()
        .filter(|m| m.qualifies)
        .filter_map(|m| m.range_v.map(|r| (m.name.clone(), r)))
        .collect();
    BenchPlan {
        gyro: gyro.name.clone(),
        resistor_ohm: r_ohm,
        target_rate_dps: target,
        rate_range_dps: range,
        summary: BenchSummary {
            worst_case_freq_hz: worst.map(|p| p.freq_hz),
            min_cross_voltage_v: worst.map(|p| p.cross_voltage_v),
            required_resolution_mv: required_mv,
            max_peak_voltage_v: max_peak,
            required_sample_rate_hz,
            recommended_sample_rate_hz: opts.recommended_sample_rate_hz,
            modules,
            qualifying,
        },
        points,
        skipped_freqs_hz: skipped,
    }
}

/// The paper's closed form of the cross-channel voltage (after eq. 6):
/// U = |K_as·K_amp·W(s) · K·W(s)·A·s / (A²s⁴ + (H·s + K·W(s))²)| · w_x0 · R, s = j·2πf,
/// with W(s) = (T1 s + 1)/(T1 s (T2 s + 1)²) (the K-free part of the loop) and
/// K = `lp.k`. Uses the gyro's printed K_as and K_amp, so it equals
/// R·H·|cross|·w_x0/K_tq only when K = K_as·K_amp·K_tq (the catalog loops).
/// Written independently of [`RateSensor::channels_hz`] as a cross-check.
pub fn paper_cross_voltage_v(
    gyro: &Gyro,
    lp: &LoopParams,
    f_hz: f64,
    rate_amplitude_rad_s: f64,
    resistor_ohm: f64,
) -> f64 {
    let s = Complex64::new(0.0, 2.0 * PI * f_hz);
    let lag = Complex64::new(1.0, 0.0) + s * lp.t2;
    let w = (s * lp.t1 + 1.0) / (s * lp.t1 * lag * lag);
    let kw = w * lp.k;
    let hs_kw = s * gyro.h + kw;
    let a2s4 = s.powi(4) * (gyro.a * gyro.a);
    let expr = w * (gyro.angle_sensor_gain * gyro.amplifier_gain) * kw * gyro.a * s
        / (a2s4 + hs_kw * hs_kw);
    expr.norm() * rate_amplitude_rad_s * resistor_ohm
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::catalog;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn table2_printed_resolutions_match_lsb() {
        // every printed resolution within 5 % of 2·range/2^bits (0.08 vs 0.0763 is the worst)
        for m in table2() {
            assert_eq!(m.ranges_v.len(), m.resolution_mv.len());
            for (p, c) in m.resolution_mv.iter().zip(m.computed_resolution_mv()) {
                assert!(rel(*p, c) < 0.05, "{}: {p} vs {c}", m.name);
            }
        }
        let usb = table2().pop().unwrap();
        assert!(usb.printed_value_doubtful && usb.max_sample_rate_hz == 50e6);
        assert_eq!(usb.effective_sample_rate_hz(), 50e3);
    }

    #[test]
    fn closed_form_agrees_with_channels_for_catalog() {
        for e in catalog::all() {
            let rs = RateSensor::new(e.gyro.clone(), e.lp);
            let opts = BenchOptions {
                target_rate_dps: Some(1.0),
                ..Default::default()
            };
            let freqs = [0.5, 1.0, 3.0, 10.0, 20.0, 70.0];
            let plan = bench_plan(&rs, &freqs, &opts);
            for p in &plan.points {
                let u = paper_cross_voltage_v(
                    &e.gyro,
                    &e.lp,
                    p.freq_hz,
                    p.rate_amplitude_dps.to_radians(),
                    100.0,
                );
                assert!(rel(u, p.cross_voltage_v) < 1e-12, "{}", e.gyro.name);
            }
        }
    }

    #[test]
    fn odd_frequencies_are_skipped() {
        let e = catalog::find("MG-4").unwrap();
        let rs = RateSensor::new(e.gyro, e.lp);
        let plan = bench_plan(&rs, &[0.0, -1.0, f64::NAN], &BenchOptions::default());
        assert!(plan.points.is_empty());
        assert_eq!(plan.skipped_freqs_hz.len(), 3);
        assert!(plan.summary.required_resolution_mv.is_none());
        assert!(plan.summary.qualifying.is_empty());
    }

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
