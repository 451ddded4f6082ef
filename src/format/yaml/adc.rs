//! Extra ADC modules for the test-bench plan (`--adc-file`).

use super::compensator::coefficients;
use super::ctx::{describe, fmt_num, name_string, nonempty_string, Ctx, Rule, R};
use super::read_text;
use crate::model::testbench::AdcModule;
use crate::spec::InputError;
use serde_yaml::Value;
use std::path::Path;

/// Parse a file of extra ADC modules for the test-bench plan (added to the paper's
/// Table 2):
///
/// ```yaml
/// adc_modules:
///   - name: NI USB-6211          # required, non-empty
///     bits: 16                   # required, integer 1..=32
///     ranges_v: [10, 5, 1, 0.2]  # required, ± full scale, V, each > 0
///     resolution_mv: [0.31, 0.15, 0.031, 0.0061]  # optional, per range, mV (default 2·range/2^bits)
///     max_sample_rate_hz: 250000 # required, > 0
///     note: "datasheet rev. B"   # optional
/// ```
pub fn parse_adcs(file: &str, text: &str) -> Result<Vec<AdcModule>, InputError> {
    let text = super::limits::strip_bom(text);
    let ctx = Ctx::new(file, text);
    let root = ctx.load(text, &["adc_modules"])?;
    let top = ctx.table(&root, Vec::new(), &["adc_modules"], &[])?;
    let list_path = top.path_of("adc_modules");
    let list = match ctx.require(&top, "adc_modules")? {
        Value::Sequence(s) if !s.is_empty() => s,
        other => {
            return Err(ctx.at(
                &list_path,
                format!(
                    "expected a non-empty list of ADC modules, found {}",
                    describe(other)
                ),
            ))
        }
    };
    let mut out = Vec::with_capacity(list.len());
    for (i, item) in list.iter().enumerate() {
        let m = adc_module(&ctx, item, &list_path, i)?;
        out.push(m);
    }
    Ok(out)
}

pub(super) fn adc_module(ctx: &Ctx, item: &Value, list_path: &[String], i: usize) -> R<AdcModule> {
    let mut path = list_path.to_vec();
    path.push(format!("{}", i + 1));
    let t = ctx.table(item, path.clone(), ADC_KEYS, &[])?;
    let name = name_string(ctx, ctx.require(&t, "name")?, t.path_of("name"))?;
    let bits_path = t.path_of("bits");
    let bits = ctx.number(ctx.require(&t, "bits")?, &bits_path, Rule::Positive)?;
    if bits.fract() != 0.0 || bits > 32.0 {
        return Err(ctx.at(
            &bits_path,
            format!("must be an integer from 1 to 32, found {}", fmt_num(bits)),
        ));
    }
    let bits = bits as u32;
    let positive_list = |key: &str| -> R<Vec<f64>> {
        let p = t.path_of(key);
        let v = coefficients(ctx, ctx.require(&t, key)?, &p)?;
        for (j, &x) in v.iter().enumerate() {
            if x <= 0.0 {
                return Err(ctx.at(
                    &p,
                    format!("element {}: must be > 0, found {}", j + 1, fmt_num(x)),
                ));
            }
        }
        Ok(v)
    };
    let ranges_v = positive_list("ranges_v")?;
    let resolution_mv = match t.get("resolution_mv") {
        Some(_) => {
            let r = positive_list("resolution_mv")?;
            if r.len() != ranges_v.len() {
                return Err(ctx.at(
                    &t.path_of("resolution_mv"),
                    format!(
                        "expected one resolution per range ({} ranges), found {}",
                        ranges_v.len(),
                        r.len()
                    ),
                ));
            }
            r
        }
        None => ranges_v
            .iter()
            .map(|&r| 2.0 * r / 2f64.powi(bits as i32) * 1e3)
            .collect(),
    };
    let max_sample_rate_hz = ctx.number(
        ctx.require(&t, "max_sample_rate_hz")?,
        &t.path_of("max_sample_rate_hz"),
        Rule::Positive,
    )?;
    let note = match t.get("note") {
        Some(v) => Some(nonempty_string(ctx, v, t.path_of("note"))?),
        None => None,
    };
    Ok(AdcModule {
        name,
        bits,
        ranges_v,
        resolution_mv,
        max_sample_rate_hz,
        printed_value_doubtful: false,
        note,
        qualification_sample_rate_hz: None,
    })
}

/// Read and parse a file of extra ADC modules ([`parse_adcs`]).
pub fn read_adcs(path: &Path) -> Result<Vec<AdcModule>, InputError> {
    let text = read_text(path)?;
    parse_adcs(&path.display().to_string(), &text)
}

pub(super) const ADC_KEYS: &[&str] = &[
    "name",
    "bits",
    "ranges_v",
    "resolution_mv",
    "max_sample_rate_hz",
    "note",
];
