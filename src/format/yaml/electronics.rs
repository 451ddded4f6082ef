//! `electronics: {pickoff_noise_rad_per_rthz, adc_bits, adc_range_v | adc_range_rad,
//! dac_bits, torquer_current_limit_a | torque_limit_nm, noise_band_hz}` of a spec or design
//! file, field by field (the rules are `crate::spec::electronics`'s; the checks between
//! the keys, the requirements and the sampling are `Electronics::check`, run by the
//! file's validation).

use super::ctx::{as_number, Ctx, Rule, Table, R};
use crate::spec::electronics::{
    self as el, Adc, AdcRange, Electronics, ElectronicsError, TorqueLimit, KEYS,
};
use serde_yaml::Value;

/// The `electronics:` mapping at `path`.
pub(super) fn electronics(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<Electronics> {
    let t = ctx.table(v, path, KEYS, &[])?;
    let num = |key: &str, range| -> R<Option<f64>> {
        t.get(key)
            .map(|x| ctx.number(x, &t.path_of(key), Rule::In(range)))
            .transpose()
    };
    let bits = |key: &str| -> R<Option<u32>> {
        t.get(key)
            .map(|x| {
                let at = t.path_of(key);
                let n = as_number(x).map_err(|e| ctx.at(&at, e.to_string()))?;
                el::check_bits(n).map_err(|e| ctx.at(&at, e.to_string()))
            })
            .transpose()
    };
    let pickoff_noise_rad_per_rthz = num("pickoff_noise_rad_per_rthz", el::PICKOFF_NOISE)?;
    let adc_bits = bits("adc_bits")?;
    let range_v = num("adc_range_v", el::ADC_RANGE_V)?;
    let range_rad = num("adc_range_rad", el::ADC_RANGE_RAD)?;
    let range = one_of(
        ctx,
        &t,
        ["adc_range_v", "adc_range_rad"],
        range_v.map(AdcRange::Volts),
        range_rad.map(AdcRange::Rad),
    )?;
    let adc = match (adc_bits, range) {
        (Some(bits), Some(range)) => Some(Adc { bits, range }),
        (None, None) => None,
        (Some(_), None) => {
            return Err(ctx.at(
                &t.path_of("adc_bits"),
                ElectronicsError::AdcIncomplete("adc_range_v` or `adc_range_rad").to_string(),
            ))
        }
        (None, Some(_)) => {
            let key = if range_v.is_some() {
                "adc_range_v"
            } else {
                "adc_range_rad"
            };
            return Err(ctx.at(
                &t.path_of(key),
                ElectronicsError::AdcIncomplete("adc_bits").to_string(),
            ));
        }
    };
    let dac_bits = bits("dac_bits")?;
    let current = num("torquer_current_limit_a", el::CURRENT_LIMIT)?;
    let torque = num("torque_limit_nm", el::TORQUE_LIMIT)?;
    let torque_limit = one_of(
        ctx,
        &t,
        ["torquer_current_limit_a", "torque_limit_nm"],
        current.map(TorqueLimit::CurrentA),
        torque.map(TorqueLimit::TorqueNm),
    )?;
    let noise_band_hz = match t.get("noise_band_hz") {
        None => None,
        Some(x) => {
            let at = t.path_of("noise_band_hz");
            let b = ctx.pair(x, &at)?;
            Some(el::check_noise_band(b).map_err(|e| ctx.at(&at, e.to_string()))?)
        }
    };
    Ok(Electronics {
        pickoff_noise_rad_per_rthz,
        adc,
        dac_bits,
        torque_limit,
        noise_band_hz,
    })
}

/// At most one of two alternative keys: the one given, or an error at the second.
fn one_of<T>(
    ctx: &Ctx,
    t: &Table,
    [a, b]: [&'static str; 2],
    x: Option<T>,
    y: Option<T>,
) -> R<Option<T>> {
    match (x, y) {
        (Some(_), Some(_)) => Err(ctx.at(&t.path_of(b), ElectronicsError::Both(a, b).to_string())),
        (x, None) => Ok(x),
        (None, y) => Ok(y),
    }
}
