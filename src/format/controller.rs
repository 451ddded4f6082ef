//! The controller as design files write it: `controller: {structure, params, num, den}`
//! and, for the paper's structure, `loop: {K, T1, T2}`.

use super::design::Num;
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

/// The loop W(s) = K (T1 s + 1)/(T1 s (T2 s + 1)²).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct LoopRecord {
    #[serde(rename = "K")]
    pub k: Num,
    #[serde(rename = "T1")]
    pub t1: Num,
    #[serde(rename = "T2")]
    pub t2: Num,
}

/// The controller as written: its structure, named parameters (in the structure's
/// order), num/den in descending powers of s — Q(s) = num/den itself, or for a `fixed`
/// loop the num/den that its gain factor K multiplies (Q = K·num/den, as it is read) —
/// and the amplifier gain its loop gain implies (where it has one). C(z) itself is
/// `structure: discrete` alone: its coefficients are the design's `controller_z`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct ControllerRecord {
    pub structure: String,
    #[serde(skip_serializing_if = "Map::is_empty")]
    pub params: Map<String, Value>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub num: Vec<Num>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub den: Vec<Num>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub implied_amplifier_gain_a_per_v: Option<Num>,
}

impl ControllerRecord {
    pub fn new(gyro: &crate::model::Gyro, c: &crate::model::Controller) -> Self {
        let (n, d) = match c {
            crate::model::Controller::Fixed(f) => (f.num.clone(), f.den.clone()),
            // C(z)'s coefficients are `controller_z`'s, written once.
            crate::model::Controller::Discrete(_) => (Vec::new(), Vec::new()),
            _ => {
                let (n, d) = c.num_den();
                (n.descending(), d.descending())
            }
        };
        Self {
            structure: c.structure().name().to_string(),
            params: c
                .named_params()
                .into_iter()
                .map(|(p, x)| {
                    (
                        p.name.to_string(),
                        serde_json::to_value(Num(x)).unwrap_or(Value::Null),
                    )
                })
                .collect(),
            num: n.into_iter().map(Num).collect(),
            den: d.into_iter().map(Num).collect(),
            implied_amplifier_gain_a_per_v: c
                .loop_gain()
                .map(|k| Num(gyro.implied_amplifier_gain(k))),
        }
    }
}

impl LoopRecord {
    /// The paper's `loop: {K, T1, T2}` of a `pi_double_lag` controller.
    pub fn of(c: &crate::model::Controller) -> Option<Self> {
        c.as_pi_double_lag().map(|l| LoopRecord {
            k: Num(l.k),
            t1: Num(l.t1),
            t2: Num(l.t2),
        })
    }
}
