//! The ADC modules of Table 2 as data, with the printed and the computed (2·range/2^bits)
//! resolutions.

use serde::{Deserialize, Serialize};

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
pub(crate) fn lsb_mv(range_v: f64, bits: u32) -> f64 {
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

#[cfg(test)]
mod tests {
    use super::*;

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
}
