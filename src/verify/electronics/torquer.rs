//! What the torquer and its DAC let the loop measure: the measured rate is the torque
//! over H, so the largest measurable rate is the torque limit over H, and one LSB of the
//! DAC over ± the limit, 2·limit/2^bits, is one step of the measured rate.

use crate::model::Gyro;
use crate::spec::electronics::Electronics;

/// The torquer's figures, in the units engineers quote.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TorquerFigures {
    /// The largest torque, N·m (the current limit times K_tq, or as stated).
    pub torque_limit_nm: f64,
    /// The largest measurable rate, torque limit / H, °/s.
    pub max_rate_dps: f64,
    /// One LSB of the torque DAC, N·m (None: no `dac_bits`).
    pub dac_lsb_nm: Option<f64>,
    /// One LSB of torque over H, °/s.
    pub rate_resolution_dps: Option<f64>,
    /// The gyro's stated range, °/s, and whether the torque limit holds it.
    pub gyro_range_dps: Option<f64>,
}

impl TorquerFigures {
    /// Whether the largest measurable rate reaches the gyro's stated range (None: the
    /// gyro states none).
    pub fn covers_gyro_range(&self) -> Option<bool> {
        self.gyro_range_dps.map(|r| self.max_rate_dps >= r)
    }
}

/// The figures of `e`'s torque limit and DAC on `gyro` (None: no torque limit stated).
pub fn torquer_figures(e: &Electronics, gyro: &Gyro) -> Option<TorquerFigures> {
    let t = e.torque_limit?.torque_nm(gyro);
    let lsb = e.dac_bits.map(|b| 2.0 * t / 2f64.powi(b as i32));
    Some(TorquerFigures {
        torque_limit_nm: t,
        max_rate_dps: (t / gyro.h).to_degrees(),
        dac_lsb_nm: lsb,
        rate_resolution_dps: lsb.map(|q| (q / gyro.h).to_degrees()),
        gyro_range_dps: gyro.rate_range_dps,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::electronics::TorqueLimit;

    /// MG-4: K_tq = 1.3e-2 N·m/A, H = 1.5e-3 N·m·s; 0.1 A gives 1.3e-3 N·m, 0.8667 rad/s
    /// = 49.66 °/s, short of its ±150 °/s; 16 bits give 2·1.3e-3/65536 N·m a step.
    #[test]
    fn mg4_by_hand() {
        let g = crate::model::catalog::find("MG-4").unwrap().gyro.clone();
        let e = Electronics {
            torque_limit: Some(TorqueLimit::CurrentA(0.1)),
            dac_bits: Some(16),
            ..Electronics::default()
        };
        let f = torquer_figures(&e, &g).unwrap();
        assert!((f.torque_limit_nm - 1.3e-3).abs() < 1e-15);
        let max = 1.3e-3 / 1.5e-3 * 180.0 / std::f64::consts::PI;
        assert!((f.max_rate_dps - max).abs() < 1e-12 * max);
        assert!((f.max_rate_dps - 49.6563).abs() < 1e-3);
        assert_eq!(f.covers_gyro_range(), Some(false));
        let res = 2.0 * max / 65536.0;
        assert!((f.rate_resolution_dps.unwrap() - res).abs() < 1e-12 * res);
    }
}
