//! How the reports name a gain crossover and its phase margin: one definition
//! everywhere, the unsigned distance of arg L to -180° (mod 360°), and the crossings the
//! nutation resonance adds named as such.

use crate::model::Gyro;

/// The phase margin at a gain crossover as the reports print it: the distance of arg L
/// to -180° modulo 360°, in [0°, 180°], from the verifier's signed wrap(arg L + 180°).
pub(crate) fn pm_unsigned_deg(signed_deg: f64) -> f64 {
    ((signed_deg + 180.0).rem_euclid(360.0) - 180.0).abs()
}

/// Relative distance to the nutation frequency within which a gain crossover above the
/// first one is the resonance re-crossing |L| = 1 rather than a crossover of the loop.
const NUTATION_BAND: f64 = 0.1;

/// Whether the gain crossover at `freq_hz` is one the nutation resonance adds: not the
/// lowest of the loop's gain crossovers (`first_hz`) and within 10 % of the gyro's
/// nutation frequency H/(2πA).
pub(crate) fn is_nutation_recrossing(g: &Gyro, freq_hz: f64, first_hz: f64) -> bool {
    let nut_hz = g.nutation_rad_s() / std::f64::consts::TAU;
    freq_hz > first_hz && (freq_hz / nut_hz - 1.0).abs() <= NUTATION_BAND
}

/// The name of a gain crossover: "gain crossover" or "nutation re-crossing".
pub(crate) fn gain_crossing_name(g: &Gyro, freq_hz: f64, first_hz: f64) -> &'static str {
    if is_nutation_recrossing(g, freq_hz, first_hz) {
        "nutation re-crossing"
    } else {
        "gain crossover"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The unsigned margin is the distance to -180° whichever branch the phase was on.
    #[test]
    fn unsigned_margin_is_the_distance_to_minus_180() {
        for (signed, want) in [
            (69.5, 69.5),
            (-80.54, 80.54),
            (-178.91, 178.91),
            (180.0, 180.0),
            (200.0, 160.0),
            (-200.0, 160.0),
            (0.0, 0.0),
        ] {
            assert!((pm_unsigned_deg(signed) - want).abs() < 1e-9, "{signed}");
        }
    }

    /// The MG-4's crossings at 472 and 477 Hz (nutation 477.5 Hz) are re-crossings; its
    /// first crossover at 38.6 Hz, and a crossover far from nutation, are not.
    #[test]
    fn nutation_recrossings_are_named() {
        let g = crate::model::catalog::find("MG-4")
            .expect("catalog gyro")
            .gyro;
        assert_eq!(gain_crossing_name(&g, 38.61, 38.61), "gain crossover");
        assert_eq!(
            gain_crossing_name(&g, 472.06, 38.61),
            "nutation re-crossing"
        );
        assert_eq!(gain_crossing_name(&g, 477.4, 38.61), "nutation re-crossing");
        assert_eq!(gain_crossing_name(&g, 200.0, 38.61), "gain crossover");
        // the first crossover itself is never a re-crossing, even near nutation
        assert_eq!(gain_crossing_name(&g, 470.0, 470.0), "gain crossover");
    }
}
