//! The `design.yaml` a synthesis writes, as one typed record: written by the output
//! (`serde_json::to_value` then YAML), read back by the report for the synthesis-only
//! sections (status, objective, robust worst case, infeasibility, search record).
//!
//! Reading is lenient: every key is optional and a section of an unexpected shape reads
//! as absent, so a design file written by hand or by an older version still reports.
//! The metrics are the report's JSON (`report::metrics_json`, a higher layer), kept as a
//! value here.

use crate::spec::requirement::SETTLING_PARAMETER_KEY;
use crate::spec::{Objective, Requirement, Requirements, Spec, DEFAULT_SETTLING_BAND_PCT};
use crate::synthesis::{why_not_met, ActiveConstraint, ActiveKind, BoundSide, Synthesis};
use crate::verify::checks::Check;
use serde::de::{DeserializeOwned, Deserializer};
use serde::{Deserialize, Serialize, Serializer};
use serde_json::{Map, Value};

pub use super::controller::{ControllerRecord, LoopRecord};

/// A number of the file: non-finite -> null, -0.0 -> 0.0 (as `util::fmt::num`); null reads
/// back as NaN.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num(pub f64);

/// Absent reads as null (NaN), not as zero.
impl Default for Num {
    fn default() -> Self {
        Num(f64::NAN)
    }
}

impl Serialize for Num {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let x = self.0;
        if x.is_finite() {
            s.serialize_f64(if x == 0.0 { 0.0 } else { x })
        } else {
            s.serialize_none()
        }
    }
}

impl<'de> Deserialize<'de> for Num {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        Ok(Num(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN)))
    }
}

fn nums(v: &[f64]) -> Vec<Num> {
    v.iter().map(|&x| Num(x)).collect()
}

/// Any value of the wrong shape reads as the default (absent).
fn lenient<'de, D: Deserializer<'de>, T: DeserializeOwned + Default>(d: D) -> Result<T, D::Error> {
    let v = Value::deserialize(d)?;
    Ok(serde_json::from_value(v).unwrap_or_default())
}

/// The gyro: a catalog name, or its parameters (eqs. 1-4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum GyroRecord {
    Catalog(String),
    Params(GyroParams),
}

impl Default for GyroRecord {
    fn default() -> Self {
        GyroRecord::Catalog(String::new())
    }
}

#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct GyroParams {
    pub name: String,
    #[serde(rename = "A")]
    pub a: Num,
    #[serde(rename = "H")]
    pub h: Num,
    pub angle_sensor_gain: Num,
    pub torquer_gain: Num,
    pub amplifier_gain: Num,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rate_range_dps: Option<Num>,
}

#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct CompensatorRecord {
    pub num: Vec<Num>,
    pub den: Vec<Num>,
}

/// The compensator's discrete form for firmware (Tustin).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct DiscreteRecord {
    pub method: String,
    pub sample_rate_hz: Num,
    pub form: String,
    pub b: Vec<Num>,
    pub a: Vec<Num>,
}

/// The stated requirements by key, in the order of the file (each stated limit, the
/// cross-error frequency after `cross_error_pct`, the band last); absent keys are not
/// written.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(transparent)]
pub struct RequirementsRecord(pub Map<String, Value>);

impl RequirementsRecord {
    fn new(r: &Requirements) -> Self {
        let num = |x: f64| serde_json::to_value(Num(x)).unwrap_or(Value::Null);
        // With a band the frequency is written only where it lies in the band (the parser
        // rejects a frequency outside it as a contradiction).
        let at_in_band = r
            .cross_error_band_hz
            .map(|[a, b]| r.cross_error_at_hz >= a && r.cross_error_at_hz <= b)
            .unwrap_or(true);
        let mut m = Map::new();
        for q in Requirement::STATED {
            if let Some(v) = r.limit(q) {
                m.insert(q.key().into(), num(v));
            }
            if q == Requirement::CrossErrorPct && at_in_band {
                m.insert("cross_error_at_hz".into(), num(r.cross_error_at_hz));
            }
            // The band is written with the settling requirement, or where it is not the
            // default.
            let band = r.settling_band_pct;
            let settling = r.limit(Requirement::SettlingTimeS).is_some();
            if q == Requirement::SettlingTimeS && (settling || band != DEFAULT_SETTLING_BAND_PCT) {
                m.insert(SETTLING_PARAMETER_KEY.into(), num(band));
            }
        }
        if let Some([a, b]) = r.cross_error_band_hz {
            m.insert(
                "cross_error_band_hz".into(),
                Value::from(vec![num(a), num(b)]),
            );
        }
        Self(m)
    }
}

/// The objective of the synthesis and its value.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct ObjectiveRecord {
    pub name: String,
    pub value: Num,
    pub unit: String,
}

/// The unit of an objective's value.
pub fn objective_unit(o: Objective) -> &'static str {
    match o {
        Objective::MinCrossError => "%",
        Objective::MaxPhaseMargin => "deg",
        Objective::MinGain => "N·m/rad",
    }
}

/// One check as written (same keys as `report::checks_json`).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct CheckRecord {
    pub requirement: String,
    pub kind: String,
    pub limit: Num,
    pub value: Num,
    pub unit: String,
    pub met: bool,
    pub note: String,
}

impl CheckRecord {
    pub fn new(c: &Check) -> Self {
        Self {
            requirement: c.requirement.key().to_string(),
            kind: c.kind().as_str().to_string(),
            limit: Num(c.limit),
            value: Num(c.value.unwrap_or(f64::NAN)),
            unit: c.unit().to_string(),
            met: c.met,
            note: c.note.clone(),
        }
    }

    pub fn list(checks: &[Check]) -> Vec<Self> {
        checks.iter().map(Self::new).collect()
    }
}

/// A binding requirement of an infeasible synthesis.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct ShortfallRecord {
    pub requirement: String,
    pub limit: Num,
    pub achieved: Num,
    pub shortfall: Num,
    pub unit: String,
    pub met: bool,
}

/// Why a synthesis is infeasible: the binding requirements and the search bounds hit.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct Infeasibility {
    pub binding: Vec<ShortfallRecord>,
    pub search_bounds_hit: Vec<String>,
    /// Why the spec's compensator could not be designed, when it could not.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub compensator: Option<String>,
}

/// One constraint that sets the design (`synthesis::ActiveConstraint`): a requirement or a
/// search bound active at the loop, and what relaxing it is worth to the objective.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct ActiveConstraintRecord {
    /// A requirement key, or `search.K`, `search.T1`, `search.T2`.
    pub constraint: String,
    /// `min` or `max`: the requirement's kind, or a lower or upper search bound.
    pub kind: String,
    pub limit: Num,
    /// The design's value (the verifier's figure, or the loop parameter).
    pub value: Num,
    pub unit: String,
    /// d(objective)/d(limit), in `sensitivity_unit`; for a bound per unit relative change
    /// of the bound (d/d ln bound).
    pub sensitivity: Num,
    pub sensitivity_unit: String,
    /// The limit relaxed by 10 % (a minimum lowered, a maximum raised).
    pub relaxed_limit: Num,
    /// First-order change of the objective for that relaxation, in the objective's unit.
    pub objective_change: Num,
}

/// The analog loop's optimum for a sampled spec: its controller, whether the analog loop
/// meets the spec, and its objective on the analog loop.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct AnalogOptimumRecord {
    pub controller: ControllerRecord,
    /// `met` or `infeasible`, on the analog loop.
    pub status: String,
    pub objective: Num,
}

impl ActiveConstraintRecord {
    pub fn new(a: &ActiveConstraint, objective: Objective) -> Self {
        let ou = objective_unit(objective);
        let (constraint, kind, unit, per) = match a.constraint {
            ActiveKind::Requirement(r) => (
                r.key().to_string(),
                r.kind().as_str(),
                r.unit(),
                if r.unit().is_empty() {
                    "unit"
                } else {
                    r.unit()
                },
            ),
            ActiveKind::Bound { param, side } => (
                format!("search.{}", param.name()),
                match side {
                    BoundSide::Lower => "min",
                    BoundSide::Upper => "max",
                },
                param.unit(),
                "unit relative change",
            ),
        };
        Self {
            constraint,
            kind: kind.to_string(),
            limit: Num(a.limit),
            value: Num(a.value),
            unit: unit.to_string(),
            sensitivity: Num(a.sensitivity),
            sensitivity_unit: format!("{ou} per {per}"),
            relaxed_limit: Num(a.relaxed_limit),
            objective_change: Num(a.objective_change),
        }
    }

    /// The records of a synthesis (None when it is infeasible: nothing was computed).
    /// None for an unmet design and for a sampled synthesis (whose sensitivities are not
    /// computed).
    pub fn list(r: &Synthesis, objective: Objective) -> Option<Vec<Self>> {
        (r.met && r.analog_optimum.is_none()).then(|| {
            r.active_constraints
                .iter()
                .map(|a| Self::new(a, objective))
                .collect()
        })
    }
}

/// Worst cross error over the compensator band: the loop alone and compensated.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct BandCrossRecord {
    pub band_hz: [Num; 2],
    pub loop_worst_pct: Num,
    pub loop_worst_at_hz: Num,
    pub compensated_worst_pct: Num,
    pub compensated_worst_at_hz: Num,
}

/// Tolerances of the robust design, percent.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct TolerancesRecord {
    #[serde(rename = "A_pct")]
    pub a_pct: Option<f64>,
    #[serde(rename = "H_pct")]
    pub h_pct: Option<f64>,
    #[serde(rename = "K_pct")]
    pub k_pct: Option<f64>,
}

/// Where on the tolerance box the worst band cross error lies.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct BoxPoint {
    #[serde(rename = "A_factor")]
    pub a_factor: Num,
    #[serde(rename = "H_factor")]
    pub h_factor: Num,
    #[serde(rename = "K_factor")]
    pub k_factor: Num,
    pub freq_hz: Num,
}

/// The robust worst case over the tolerance box.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct RobustRecord {
    pub tolerances: TolerancesRecord,
    pub design_plants: Option<usize>,
    pub samples_per_axis: Option<usize>,
    pub samples: Option<usize>,
    pub all_stable: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub worst_checks: Option<Vec<CheckRecord>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub worst_band_cross_pct: Option<Num>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub worst_band_cross_at: Option<BoxPoint>,
}

/// The catalog loop of the gyro with its metrics (`report::metrics_json`).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct CatalogMetrics {
    #[serde(rename = "loop")]
    pub lp: LoopRecord,
    pub met: bool,
    pub metrics: Value,
}

/// `design.yaml`, keys in the order of the file.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct DesignRecord {
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub generated_by: Option<String>,
    #[serde(default, deserialize_with = "lenient")]
    pub name: String,
    #[serde(default, deserialize_with = "lenient")]
    pub gyro: GyroRecord,
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub controller: Option<ControllerRecord>,
    #[serde(
        rename = "loop",
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub lp: Option<LoopRecord>,
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub compensator: Option<CompensatorRecord>,
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub compensator_discrete: Option<DiscreteRecord>,
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub sampling: Option<super::sampling::SamplingRecord>,
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub controller_z: Option<super::sampling::ControllerZRecord>,
    /// A sampled synthesis's analog optimum, the point its search started from.
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub analog_optimum: Option<AnalogOptimumRecord>,
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub electronics: Option<super::electronics::ElectronicsRecord>,
    #[serde(default, deserialize_with = "lenient")]
    pub requirements: RequirementsRecord,
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub status: Option<String>,
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub objective: Option<ObjectiveRecord>,
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub implied_amplifier_gain_a_per_v: Option<Num>,
    #[serde(default, deserialize_with = "lenient")]
    pub checks: Vec<CheckRecord>,
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub infeasibility: Option<Infeasibility>,
    /// What sets the design: the active constraints and their sensitivities (met designs).
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub active_constraints: Option<Vec<ActiveConstraintRecord>>,
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Value::is_null"
    )]
    pub metrics: Value,
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub band_cross_error: Option<BandCrossRecord>,
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub robust: Option<RobustRecord>,
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub catalog_metrics: Option<CatalogMetrics>,
    /// The synthesis's counts (`synthesis::SearchRecord`), with any extra key of the file.
    #[serde(
        default,
        deserialize_with = "lenient",
        skip_serializing_if = "Option::is_none"
    )]
    pub search_record: Option<Map<String, Value>>,
}

impl DesignRecord {
    /// The record of a synthesis of `spec` (read from `spec_file`). `metrics`,
    /// `catalog_metrics` and `compensator_discrete` are filled in by the output.
    pub fn new(spec: &Spec, spec_file: &str, r: &Synthesis) -> Self {
        let controller = r.controller.clone();
        Self {
            generated_by: Some(format!(
                "dtg-synth {} from {}; regenerate with `dtg-synth {}`",
                env!("CARGO_PKG_VERSION"),
                spec_file,
                spec_file
            )),
            name: spec.name.clone(),
            gyro: gyro_record(spec),
            controller: Some(ControllerRecord::new(&spec.gyro, &controller)),
            lp: LoopRecord::of(&controller),
            compensator: r.compensator.as_ref().map(|d| CompensatorRecord {
                num: nums(&d.c.num),
                den: nums(&d.c.den),
            }),
            compensator_discrete: None,
            sampling: spec
                .sampling
                .as_ref()
                .map(super::sampling::SamplingRecord::new),
            controller_z: spec
                .sampling
                .as_ref()
                .and_then(|s| super::sampling::ControllerZRecord::new(&controller, s)),
            analog_optimum: r.analog_optimum.as_ref().map(|a| AnalogOptimumRecord {
                controller: ControllerRecord::new(&spec.gyro, &a.controller),
                status: if a.met { "met" } else { "infeasible" }.to_string(),
                objective: Num(a.objective_value),
            }),
            electronics: spec
                .electronics
                .as_ref()
                .map(super::electronics::ElectronicsRecord::new),
            requirements: RequirementsRecord::new(&spec.requirements),
            status: Some(if r.met { "met" } else { "infeasible" }.to_string()),
            objective: Some(ObjectiveRecord {
                name: spec.objective.name().to_string(),
                value: Num(r.objective_value),
                unit: objective_unit(spec.objective).to_string(),
            }),
            implied_amplifier_gain_a_per_v: controller
                .loop_gain()
                .map(|k| Num(spec.gyro.implied_amplifier_gain(k))),
            checks: CheckRecord::list(&r.checks),
            infeasibility: (!r.met).then(|| infeasibility(spec, r)),
            active_constraints: ActiveConstraintRecord::list(r, spec.objective),
            metrics: Value::Null,
            band_cross_error: r.band_cross.as_ref().map(|bc| BandCrossRecord {
                band_hz: [Num(bc.band_hz[0]), Num(bc.band_hz[1])],
                loop_worst_pct: Num(bc.loop_only.1),
                loop_worst_at_hz: Num(bc.loop_only.0),
                compensated_worst_pct: Num(bc.compensated.1),
                compensated_worst_at_hz: Num(bc.compensated.0),
            }),
            robust: robust_record(spec, r),
            catalog_metrics: None,
            search_record: match serde_json::to_value(&r.record) {
                Ok(Value::Object(m)) => Some(m),
                _ => None,
            },
        }
    }

    /// The record of a parsed design file (any shape reads; see the module doc).
    pub fn from_value(v: &Value) -> Self {
        serde_json::from_value(v.clone()).unwrap_or_default()
    }
}

fn gyro_record(spec: &Spec) -> GyroRecord {
    if crate::model::catalog::loop_of(&spec.gyro).is_some() {
        return GyroRecord::Catalog(spec.gyro.name.clone());
    }
    let g = &spec.gyro;
    GyroRecord::Params(GyroParams {
        name: g.name.clone(),
        a: Num(g.a),
        h: Num(g.h),
        angle_sensor_gain: Num(g.angle_sensor_gain),
        torquer_gain: Num(g.torquer_gain),
        amplifier_gain: Num(g.amplifier_gain),
        rate_range_dps: g.rate_range_dps.map(Num),
    })
}

impl DiscreteRecord {
    /// The record of a compensator's Tustin form at `sample_rate_hz`: coefficients `b`, `a`
    /// of z⁻ᵏ ([`crate::model::tustin::tustin`]).
    pub fn tustin(sample_rate_hz: f64, b: &[f64], a: &[f64]) -> Self {
        Self {
            method: "tustin".into(),
            sample_rate_hz: Num(sample_rate_hz),
            form: "C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - \
                   sum_{i>=1} a_i y[k-i]"
                .into(),
            b: nums(b),
            a: nums(a),
        }
    }
}

/// Why a synthesis is infeasible, as `design.yaml` records it ([`why_not_met`]).
pub fn infeasibility(spec: &Spec, r: &Synthesis) -> Infeasibility {
    let w = why_not_met(spec, r);
    Infeasibility {
        binding: w
            .binding
            .iter()
            .map(|s| ShortfallRecord {
                requirement: s.requirement.key().to_string(),
                limit: Num(s.limit),
                achieved: Num(s.achieved.unwrap_or(f64::NAN)),
                shortfall: Num(s.shortfall),
                unit: s.unit().to_string(),
                met: s.met,
            })
            .collect(),
        search_bounds_hit: w.search_bounds_hit,
        compensator: w.compensator.as_ref().map(ToString::to_string),
    }
}

fn robust_record(spec: &Spec, r: &Synthesis) -> Option<RobustRecord> {
    let rb = r.robust.as_ref()?;
    let t = spec.tolerances.unwrap_or_default();
    Some(RobustRecord {
        tolerances: TolerancesRecord {
            a_pct: Some(t.a_pct),
            h_pct: Some(t.h_pct),
            k_pct: Some(t.k_pct),
        },
        design_plants: Some(rb.design_plants),
        samples_per_axis: Some(rb.per_axis),
        samples: Some(rb.samples),
        all_stable: rb.all_stable,
        worst_checks: Some(CheckRecord::list(&rb.checks)),
        worst_band_cross_pct: rb.worst_band_cross_pct.map(|(v, _)| Num(v)),
        worst_band_cross_at: rb.worst_band_cross_pct.map(|(_, at)| BoxPoint {
            a_factor: Num(at[0]),
            h_factor: Num(at[1]),
            k_factor: Num(at[2]),
            freq_hz: Num(at[3]),
        }),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The keys of `requirements:` are the spec's requirement keys, every one.
    #[test]
    fn requirement_keys_are_the_specs() {
        let mut r = Requirements::default();
        for q in Requirement::STATED {
            r.set_limit(q, Some(1.0));
        }
        r.cross_error_band_hz = Some([0.5, 100.0]);
        let v = serde_json::to_value(RequirementsRecord::new(&r)).unwrap();
        let mut keys: Vec<&str> = v.as_object().unwrap().keys().map(|k| k.as_str()).collect();
        let mut want = crate::spec::requirement_keys();
        keys.sort();
        want.sort();
        assert_eq!(keys, want);
        for q in Requirement::STATED {
            assert_eq!(v[q.key()].as_f64(), r.limit(q));
        }
    }

    #[test]
    fn numbers_as_util_fmt_num() {
        let v =
            serde_json::to_value([Num(-0.0), Num(f64::NAN), Num(f64::INFINITY), Num(2.5)]).unwrap();
        assert_eq!(v, serde_json::json!([0.0, null, null, 2.5]));
        let back: Vec<Num> = serde_json::from_value(v).unwrap();
        assert!(back[1].0.is_nan());
    }

    #[test]
    fn a_hand_written_file_reads_without_the_synthesis_sections() {
        let v = serde_json::json!({"name": "x", "gyro": "MG-4", "robust": 3, "search_record": []});
        let r = DesignRecord::from_value(&v);
        assert_eq!(r.name, "x");
        assert!(r.robust.is_none() && r.search_record.is_none() && r.status.is_none());
    }
}
