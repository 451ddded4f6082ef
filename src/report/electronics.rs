//! The electronics figures of a verification (`verify::electronics`), as the text of
//! `verify`, its JSON and the design report's table print them: one list of rows for all.

use crate::model::RateSensor;
use crate::spec::electronics::{AdcRange, Electronics, TorqueLimit};
use crate::spec::DesignFile;
use crate::util::fmt::{num, opt, sci, sig, sig_trimmed};
use crate::verify::electronics::{electronics_figures, ElectronicsFigures};
use crate::verify::Metrics;
use serde_json::{json, Value};
use std::fmt::Write as _;

/// The figures of `design`'s `electronics:` on the loop whose metrics are `m` (None: no
/// `electronics:`; Err: the sampled loop cannot be built, why).
pub(crate) fn figures_of(
    design: &DesignFile,
    m: &Metrics,
) -> Option<Result<(Electronics, ElectronicsFigures), crate::model::lti::LtiError>> {
    let e = design.electronics?;
    let rs = RateSensor::new(design.gyro.clone(), design.controller.clone());
    Some(electronics_figures(&e, &rs, m).map(|f| (e, f)))
}

/// (what, value with its unit) rows, inputs first.
pub(crate) fn rows(
    design: &DesignFile,
    e: &Electronics,
    f: &ElectronicsFigures,
) -> Vec<(String, String)> {
    let g = &design.gyro;
    let mut r: Vec<(String, String)> = Vec::new();
    if let Some(n) = &f.noise {
        r.push((
            "loop the noise goes through".into(),
            match n.rate_hz {
                Some(fs) => format!("sampled at {} Hz (ADC quantization added)", sig(fs, 6)),
                None => "analog, s = jω (no ADC in the loop)".into(),
            },
        ));
        r.push((
            "pickoff noise (white, each axis), rad/√Hz".into(),
            sci(n.pickoff_rad_per_rthz, 4),
        ));
        if let (Some(a), Some(q)) = (e.adc, n.adc_lsb_rad) {
            let range = match a.range {
                AdcRange::Volts(v) => format!(
                    "±{} V = ±{} rad (K_as {} V/rad)",
                    sig(v, 5),
                    sci(a.range.rad(g), 4),
                    sig(g.angle_sensor_gain, 4)
                ),
                AdcRange::Rad(x) => format!("±{} rad", sci(x, 4)),
            };
            r.push((
                "ADC".into(),
                format!("{} bits over {range}, LSB q = {} rad", a.bits, sci(q, 4)),
            ));
            r.push((
                "ADC quantization density q/√(6 fs), rad/√Hz".into(),
                n.adc_rad_per_rthz
                    .map(|x| sci(x, 4))
                    .unwrap_or_else(|| "none (analog loop)".into()),
            ));
        }
        r.push((
            "angle-measurement density, rad/√Hz".into(),
            sci(n.angle_rad_per_rthz, 4),
        ));
        let [lo, hi] = n.band_hz;
        r.push((
            format!("rate noise density at {} Hz, °/s/√Hz", sig_trimmed(lo, 6)),
            sci(n.density_lo_dps_per_rthz, 4),
        ));
        r.push((
            format!("rate noise density at {} Hz, °/s/√Hz", sig_trimmed(hi, 6)),
            sci(n.density_hi_dps_per_rthz, 4),
        ));
        r.push((
            format!(
                "ARW equivalent at {} Hz (60 × density), °/√h",
                sig_trimmed(lo, 6)
            ),
            sci(n.arw_deg_per_rt_h, 4),
        ));
        r.push((
            format!(
                "rate noise rms over [{}, {}] Hz (one-sided PSD), °/s",
                sig_trimmed(lo, 6),
                sig_trimmed(hi, 6)
            ),
            sci(n.rms_dps, 4),
        ));
    }
    if let Some(t) = &f.torquer {
        let limit = match e.torque_limit {
            Some(TorqueLimit::CurrentA(i)) => format!(
                "{} ({} A × K_tq {} N·m/A)",
                sci(t.torque_limit_nm, 4),
                sig(i, 5),
                sig(g.torquer_gain, 4)
            ),
            _ => sci(t.torque_limit_nm, 4),
        };
        r.push(("torque limit, N·m".into(), limit));
        let covers = match (t.covers_gyro_range(), t.gyro_range_dps) {
            (Some(c), Some(w)) => format!(
                " ({} the gyro's ±{} °/s)",
                if c { "covers" } else { "SHORT OF" },
                sig(w, 4)
            ),
            _ => String::new(),
        };
        r.push((
            "largest measurable rate (torque limit / H), °/s".into(),
            format!("{}{covers}", sig(t.max_rate_dps, 5)),
        ));
        if let (Some(b), Some(lsb), Some(res)) = (e.dac_bits, t.dac_lsb_nm, t.rate_resolution_dps) {
            r.push((
                format!("DAC LSB ({b} bits over ± the limit), N·m"),
                sci(lsb, 4),
            ));
            r.push(("rate resolution (one DAC LSB / H), °/s".into(), sci(res, 4)));
        }
    }
    r
}

/// The section of the `verify` text (nothing without `electronics:`).
pub(crate) fn electronics_text(o: &mut String, design: &DesignFile, m: &Metrics) {
    let Some(fig) = figures_of(design, m) else {
        return;
    };
    let _ = writeln!(
        o,
        "electronics (rate noise of the loop outputs, before any compensator; one-sided \
         densities):"
    );
    match fig {
        Ok((e, f)) => {
            for (label, value) in rows(design, &e, &f) {
                let _ = writeln!(o, "  {label:<62} {value}");
            }
            if !m.stable {
                let _ = writeln!(
                    o,
                    "  (UNSTABLE loop: the noise figures describe no steady state)"
                );
            }
        }
        Err(why) => {
            let _ = writeln!(o, "  not computed: {why}");
        }
    }
    let _ = writeln!(o);
}

/// `electronics` of `verify --json` (null without `electronics:`): the inputs as the
/// file states them and the figures, each key with its unit.
pub(crate) fn electronics_json(design: &DesignFile, m: &Metrics) -> Value {
    let Some(Ok((e, f))) = figures_of(design, m) else {
        return Value::Null;
    };
    let inputs = serde_json::to_value(crate::format::electronics::ElectronicsRecord::new(&e))
        .unwrap_or(Value::Null);
    let noise = f.noise.map_or(Value::Null, |n| {
        json!({
            "band_hz": [num(n.band_hz[0]), num(n.band_hz[1])],
            "sampled_rate_hz": opt(n.rate_hz),
            "pickoff_rad_per_rthz": num(n.pickoff_rad_per_rthz),
            "adc_lsb_rad": opt(n.adc_lsb_rad),
            "adc_quantization_rad_per_rthz": opt(n.adc_rad_per_rthz),
            "angle_noise_rad_per_rthz": num(n.angle_rad_per_rthz),
            "rate_density_lo_dps_per_rthz": num(n.density_lo_dps_per_rthz),
            "rate_density_hi_dps_per_rthz": num(n.density_hi_dps_per_rthz),
            "arw_deg_per_rt_h": num(n.arw_deg_per_rt_h),
            "arw_at_hz": num(n.band_hz[0]),
            "rate_noise_dps_rms": num(n.rms_dps),
        })
    });
    let torquer = f.torquer.map_or(Value::Null, |t| {
        json!({
            "torque_limit_nm": num(t.torque_limit_nm),
            "max_rate_dps": num(t.max_rate_dps),
            "dac_lsb_nm": opt(t.dac_lsb_nm),
            "rate_resolution_dps": opt(t.rate_resolution_dps),
            "gyro_rate_range_dps": opt(t.gyro_range_dps),
            "covers_gyro_range": t.covers_gyro_range(),
        })
    });
    json!({"inputs": inputs, "rate_noise": noise, "torquer": torquer})
}
