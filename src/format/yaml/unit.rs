//! A unit file (`bench-sim --unit`): the true parameters of one unit, as an inline gyro
//! table whose gains may be per-channel pairs `[x, y]`.

use super::ctx::{as_number, describe, name_or_file_stem, ranges, Ctx, Range, Rule, Table, R};
use super::read_text;
use crate::calibrate::PARAM_NAMES;
use crate::model::unit::UnitParams;
use crate::model::Compensator;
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
    unit_of_root(file, &ctx, &root)
}

/// The unit of a loaded unit file's tree `root` (after [`Ctx::load`]).
fn unit_of_root(file: &str, ctx: &Ctx, root: &Value) -> Result<UnitParams, InputError> {
    let t = ctx.table(root, Vec::new(), UNIT_KEYS, &[])?;
    let name = name_or_file_stem(ctx, &t, file, "unit")?;
    let num = |key: &str, range: Range| -> R<f64> {
        ctx.number(ctx.require(&t, key)?, &t.path_of(key), Rule::In(range))
    };
    let a = num("A", ranges::INERTIA)?;
    let h = num("H", ranges::MOMENTUM)?;
    let angle_sensor_gain =
        gain(ctx, &t, "angle_sensor_gain", ranges::ANGLE_SENSOR_GAIN)?.expect("required");
    let torquer_gain = gain(ctx, &t, "torquer_gain", ranges::TORQUER_GAIN)?.expect("required");
    let amplifier_gain = gain(ctx, &t, "amplifier_gain", ranges::AMPLIFIER_GAIN)?;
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

/// What a unit file (`verify --unit`) holds.
#[derive(Debug, Clone, PartialEq)]
pub enum UnitFile {
    /// A true unit's parameters ([`parse_unit`]).
    True(UnitParams),
    /// The `unit.yaml` written by `calibrate` (it has a `fitted:` table).
    Fitted {
        /// Natural logarithms of the fitted `fitted.<name>.value`, in the order of
        /// [`PARAM_NAMES`].
        log_params: [f64; 5],
        /// `compensator:`: None when absent, `Some(None)` for `none`; else checked as a
        /// design file's is (at most 33 coefficients, nonzero magnitudes within
        /// 1e-100..1e100, proper, strictly Hurwitz denominator).
        compensator: Option<Option<Compensator>>,
    },
}

/// Keys of a fitted unit file's compensator besides `num` and `den`.
const FITTED_COMPENSATOR_NOTES: &[&str] = &["predicted_worst_cross_error_pct"];

/// Parse a unit file of either kind ([`UnitFile`]); errors name the file, field and line.
pub fn parse_unit_file(file: &str, text: &str) -> Result<UnitFile, InputError> {
    let text = super::limits::strip_bom(text);
    let ctx = Ctx::new(file, text);
    let root = ctx.load(text, UNIT_KEYS)?;
    let Some(fitted) = root.get("fitted") else {
        return unit_of_root(file, &ctx, &root).map(UnitFile::True);
    };
    let mut log_params = [0.0; 5];
    for (slot, name) in log_params.iter_mut().zip(PARAM_NAMES) {
        let path = vec!["fitted".to_string(), name.to_string(), "value".to_string()];
        let x = fitted
            .get(name)
            .and_then(|t| t.get("value"))
            .and_then(|v| as_number(v).ok())
            .filter(|x| *x > 0.0 && x.is_finite())
            .ok_or_else(|| ctx.at(&path, "a positive number is required"))?;
        *slot = x.ln();
    }
    let compensator = match root.get("compensator") {
        None => None,
        Some(v) => Some(super::compensator::compensator_with(
            &ctx,
            v,
            vec!["compensator".to_string()],
            FITTED_COMPENSATOR_NOTES,
        )?),
    };
    Ok(UnitFile::Fitted {
        log_params,
        compensator,
    })
}

/// Read and parse a unit file of either kind ([`parse_unit_file`]).
pub fn read_unit_file(path: &Path) -> Result<UnitFile, InputError> {
    let text = read_text(path)?;
    parse_unit_file(&path.display().to_string(), &text)
}
