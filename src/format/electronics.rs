//! `electronics:` in a written design, keys as the spec gave them (the parser reads them
//! back: `yaml::electronics`).

use super::design::Num;
use crate::spec::electronics::{AdcRange, Electronics, TorqueLimit};
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

/// The stated keys of `electronics:`, in the order of `spec::electronics::KEYS`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(transparent)]
pub struct ElectronicsRecord(pub Map<String, Value>);

impl ElectronicsRecord {
    pub fn new(e: &Electronics) -> Self {
        let num = |x: f64| serde_json::to_value(Num(x)).unwrap_or(Value::Null);
        let mut m = Map::new();
        if let Some(x) = e.pickoff_noise_rad_per_rthz {
            m.insert("pickoff_noise_rad_per_rthz".into(), num(x));
        }
        if let Some(a) = e.adc {
            m.insert("adc_bits".into(), Value::from(a.bits));
            let (k, x) = match a.range {
                AdcRange::Volts(v) => ("adc_range_v", v),
                AdcRange::Rad(r) => ("adc_range_rad", r),
            };
            m.insert(k.into(), num(x));
        }
        if let Some(b) = e.dac_bits {
            m.insert("dac_bits".into(), Value::from(b));
        }
        if let Some(t) = e.torque_limit {
            let (k, x) = match t {
                TorqueLimit::CurrentA(i) => ("torquer_current_limit_a", i),
                TorqueLimit::TorqueNm(t) => ("torque_limit_nm", t),
            };
            m.insert(k.into(), num(x));
        }
        if let Some([lo, hi]) = e.noise_band_hz {
            m.insert("noise_band_hz".into(), Value::from(vec![num(lo), num(hi)]));
        }
        Self(m)
    }
}
