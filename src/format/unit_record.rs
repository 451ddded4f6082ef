//! The calibrated unit file that `calibrate --out DIR` writes (DIR/unit.yaml): the fitted
//! parameters with their 95 % intervals (units in comments), the unit compensator and the
//! 2×2 verifier's figures on the fitted model. `format::yaml::read_unit_file` reads it back.

use crate::calibrate::{UnitCalibration, Verified, FIRST_SCALED_ROW, UNIT_BAND_HZ};
use crate::model::unit::Axis;
use crate::util::fmt::yaml_sci;

/// The text of unit.yaml for the calibration of `record_file` under `design_file`.
pub fn unit_yaml(
    cal: &UnitCalibration,
    v: &Verified,
    record_file: &str,
    design_file: &str,
) -> String {
    let mut s = fitted_yaml(cal, record_file, design_file);
    s += &compensator_yaml(cal);
    s += &verified_yaml(v);
    s
}

/// The header and the `fitted:` table.
fn fitted_yaml(cal: &UnitCalibration, rf: &str, df: &str) -> String {
    let q = |s: &str| serde_json::to_string(s).unwrap_or_default();
    let f = &cal.fit;
    let mut s = String::from(
        "# dtg-synth calibrate: the fitted parameters of one unit, 95 % intervals\n\
         # (docs/calibration.md)\n",
    );
    s += &format!("record: {}\ndesign: {}\n", q(rf), q(df));
    s += &format!(
        "chi2_per_dof: {}\ndof: {}\n",
        yaml_sci(f.chi2_per_dof()),
        f.dof
    );
    s += &format!(
        "torquer_gain_x_assumed: {}   # N·m/A, the design's (see below)\n",
        yaml_sci(cal.torquer_gain_x_assumed())
    );
    s += "fitted:\n  # identified by the voltages alone\n";
    for (i, r) in cal.rows.iter().enumerate() {
        if i == FIRST_SCALED_ROW {
            s +=
                "  # with K_tq,x = torquer_gain_x_assumed: A, H, K_x, K_y and K_tq,y are known\n  \
                  # only up to the common factor K_tq,x(true)/torquer_gain_x_assumed\n";
        }
        s += &format!(
            "  {}: {{value: {}, ci95: [{}, {}]}}   # {}\n",
            r.name,
            yaml_sci(r.value),
            yaml_sci(r.ci95[0]),
            yaml_sci(r.ci95[1]),
            r.unit
        );
    }
    s
}

/// The compensator (design-file convention: descending powers of s) and its predicted
/// worst cross error; a comment when there is none.
fn compensator_yaml(cal: &UnitCalibration) -> String {
    match &cal.compensator {
        Ok(c) => {
            let list = |v: &[f64]| {
                v.iter()
                    .map(|&x| yaml_sci(x))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            format!(
                "compensator:   # unit-specific, on the fitted model; x_c = x + C·y, y_c = y − C·x\n  \
                 num: [{}]\n  den: [{}]\n\
                 predicted_worst_cross_error_pct: {}   # {}-{} Hz, both axes, fitted model\n",
                list(&c.design.c.num),
                list(&c.design.c.den),
                yaml_sci(c.predicted_worst_cross_error_pct),
                UNIT_BAND_HZ[0],
                UNIT_BAND_HZ[1]
            )
        }
        Err(m) => format!(
            "# no unit compensator: {}\n",
            m.to_string().replace('\n', " ")
        ),
    }
}

/// The `verified:` block: the 2×2 verifier's figures on the fitted model closed by the
/// design's loop, with the unit compensator if any.
fn verified_yaml(v: &Verified) -> String {
    let m = &v.metrics;
    let o = |x: Option<f64>| x.map(yaml_sci).unwrap_or_else(|| "null".into());
    let mut s = String::from(
        "verified:   # 2×2 verifier (verify::unit) on the fitted model, design's T1, T2, with the \
         unit compensator above if any\n",
    );
    s += &format!(
        "  stable: {}\n  max_real_pole_per_s: {}\n",
        m.stable,
        yaml_sci(v.max_real_pole_per_s)
    );
    s += "  loop_at_a_time:   # one channel broken at its torquer, the other closed\n";
    for ch in [Axis::X, Axis::Y] {
        let g = &m.loop_at_a_time[ch.index()];
        s += &format!(
            "    {}: {{gain_margin_db: {}, gain_margin_hz: {}, phase_margin_deg: {}, phase_margin_hz: {}}}\n",
            ch.name(),
            o(g.gain_margin_db),
            o(g.gain_margin_hz),
            o(g.phase_margin_deg),
            o(g.phase_margin_hz)
        );
    }
    let r = &m.robustness;
    s += &format!(
        "  disk_margin_deg: {}\n  sensitivity_peak_db: {}\n  complementary_peak_db: {}\n",
        yaml_sci(r.disk.phase_margin_deg),
        yaml_sci(r.sensitivity.peak_db),
        yaml_sci(r.complementary.peak_db)
    );
    let w = v.worst_cross_error_pct;
    s += &format!(
        "  worst_cross_error_pct: {{x: {}, y: {}}}   # {}-{} Hz, {} outputs\n",
        yaml_sci(w[0]),
        yaml_sci(w[1]),
        UNIT_BAND_HZ[0],
        UNIT_BAND_HZ[1],
        if v.compensated { "compensated" } else { "loop" }
    );
    s
}
