//! A unit file (`bench-sim --unit`): the true parameters of one unit, as an inline gyro
//! table whose gains may be per-channel pairs `[x, y]`.

use super::ctx::{describe, name_string, ranges, Ctx, Range, Rule, Table, R};
use super::read_text;
use crate::model::unit::UnitParams;
use crate::spec::validate::name_from;
use crate::spec::InputError;
use serde_yaml::Value;
use std::path::Path;

pub(super) const UNIT_KEYS: &[&str] = &[
    "name",
    "A",
    "H",
    "angle_sensor_gain",
    "torquer_gain",
    "amplifier_gain",
];

/// Parse a unit file:
///
/// ```yaml
/// name: MG-4 no. 0127        # optional (default: the file's stem)
/// A: 5.15e-7                 # required, N·m·s²
/// H: 1.485e-3                # required, N·m·s
/// angle_sensor_gain: 6.0     # required, V/rad; a number or a pair [x, y]
/// torquer_gain: [0.01326, 0.01274]   # required, N·m/A; number or pair
/// amplifier_gain: 4.0        # optional, A/V (default: the design's K/(K_as·K_tq))
/// ```
///
/// Channel x is the loop that drives the x torquer (its angle sensor reads β); see
/// `model::unit`.
pub fn parse_unit(file: &str, text: &str) -> Result<UnitParams, InputError> {
    let text = super::limits::strip_bom(text);
    let ctx = Ctx::new(file, text);
    let root = ctx.load(text, UNIT_KEYS)?;
    let t = ctx.table(&root, Vec::new(), UNIT_KEYS, &[])?;
    let name = match t.get("name") {
        Some(v) => name_string(&ctx, v, t.path_of("name"))?,
        None => name_from(
            &Path::new(file)
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default(),
            "unit",
        ),
    };
    let num = |key: &str, range: Range| -> R<f64> {
        ctx.number(ctx.require(&t, key)?, &t.path_of(key), Rule::In(range))
    };
    let a = num("A", ranges::INERTIA)?;
    let h = num("H", ranges::MOMENTUM)?;
    let angle_sensor_gain =
        gain(&ctx, &t, "angle_sensor_gain", ranges::ANGLE_SENSOR_GAIN)?.expect("required");
    let torquer_gain = gain(&ctx, &t, "torquer_gain", ranges::TORQUER_GAIN)?.expect("required");
    let amplifier_gain = gain(&ctx, &t, "amplifier_gain", ranges::AMPLIFIER_GAIN)?;
    Ok(UnitParams {
        name,
        a,
        h,
        angle_sensor_gain,
        torquer_gain,
        amplifier_gain,
    })
}

/// A gain: one number for both channels or a pair `[x, y]`; None only for the optional
/// `amplifier_gain` when absent.
fn gain(ctx: &Ctx, t: &Table, key: &str, range: Range) -> R<Option<[f64; 2]>> {
    let path = t.path_of(key);
    let v = if key == "amplifier_gain" {
        match t.get(key) {
            Some(v) => v,
            None => return Ok(None),
        }
    } else {
        ctx.require(t, key)?
    };
    match v {
        Value::Sequence(s) if s.len() == 2 => {
            let mut out = [0.0; 2];
            for (i, (slot, x)) in out.iter_mut().zip(s).enumerate() {
                *slot = ctx.number(x, &path, Rule::In(range)).map_err(|mut e| {
                    let which = if i == 0 { "x" } else { "y" };
                    e.message = format!("channel {which} (element {}): {}", i + 1, e.message);
                    e
                })?;
            }
            Ok(Some(out))
        }
        Value::Sequence(s) => Err(ctx.at(
            &path,
            format!(
                "expected a number or a pair [x, y], found a list of {} item{}",
                s.len(),
                if s.len() == 1 { "" } else { "s" }
            ),
        )),
        Value::Number(_) => Ok(Some([ctx.number(v, &path, Rule::In(range))?; 2])),
        other => Err(ctx.at(
            &path,
            format!(
                "expected a number or a pair [x, y], found {}",
                describe(other)
            ),
        )),
    }
}

/// Read and parse a unit file ([`parse_unit`]).
pub fn read_unit(path: &Path) -> Result<UnitParams, InputError> {
    let text = read_text(path)?;
    parse_unit(&path.display().to_string(), &text)
}
