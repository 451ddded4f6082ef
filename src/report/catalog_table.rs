//! The five catalog loops of Table 1 with their metrics: text, Markdown and JSON.

use super::cells::{bw_text, opt_sig};
use super::verify_json::{gyro_json, loop_json, metrics_json};
use crate::model::{catalog, LoopParams, RateSensor};
use crate::util::fmt::{fixed, sci, sig};
use crate::verify::{self, checks, Metrics};
use serde_json::{json, Value};
use std::fmt::Write as _;

/// Frequencies of the catalog table's cross errors, Hz: the paper's 20 Hz (Fig. 4) and
/// 70 Hz (Fig. 2).
pub const CATALOG_CROSS_HZ: [f64; 2] = [20.0, 70.0];

/// One catalog loop and its metrics.
#[derive(Debug, Clone)]
pub struct CatalogRow {
    pub rs: RateSensor,
    /// The Table 1 loop's parameters (the paper's form).
    pub lp: LoopParams,
    pub metrics: Metrics,
}

/// The five catalog loops of Table 1 with their metrics.
#[derive(Debug, Clone)]
pub struct CatalogTable {
    pub rows: Vec<CatalogRow>,
}

/// Verify the five catalog loops (catalog::all()).
pub fn catalog_table() -> CatalogTable {
    CatalogTable {
        rows: catalog::all()
            .into_iter()
            .map(|e| {
                let rs = RateSensor::new(e.gyro, e.lp);
                let metrics = verify::verify(&rs, None, &CATALOG_CROSS_HZ);
                CatalogRow {
                    rs,
                    lp: e.lp,
                    metrics,
                }
            })
            .collect(),
    }
}

const CATALOG_HEADERS: [&str; 15] = [
    "gyro",
    "K, N·m/rad",
    "T1, s",
    "T2, s",
    "stable",
    "BW, Hz",
    "peak, dB",
    "GM lat, dB",
    "PM lat, deg",
    "GM sim, dB",
    "PM sim, deg",
    "cross 20 Hz, %",
    "cross 70 Hz, %",
    "overshoot, %",
    "settling, s",
];

fn margin_cell(x: Option<f64>) -> String {
    x.map(|v| fixed(v, 2)).unwrap_or_else(|| "inf".into())
}

impl CatalogTable {
    fn cells(&self) -> Vec<Vec<String>> {
        self.rows
            .iter()
            .map(|r| {
                let m = &r.metrics;
                let ch = &m.loop_channels;
                let (_, above) = checks::bandwidth_value(&r.rs, None, m);
                let p = r.rs.controller.params();
                let (t1, t2) = (p[1], p[2]);
                let cross = |f: f64| {
                    ch.cross_error_pct
                        .iter()
                        .find(|x| x.0 == f)
                        .map(|x| fixed(x.1, 3))
                        .unwrap_or_else(|| "-".into())
                };
                vec![
                    r.rs.gyro.name.clone(),
                    sig(r.lp.k, 4),
                    sci(t1, 3),
                    sci(t2, 3),
                    if m.stable { "yes".into() } else { "NO".into() },
                    bw_text(ch.bandwidth_hz, above, m.freq_range_hz[1]),
                    fixed(ch.peak_db, 2),
                    margin_cell(m.loop_at_a_time.gain_margin_db),
                    margin_cell(m.loop_at_a_time.phase_margin_deg),
                    margin_cell(m.simultaneous.gain_margin_db),
                    margin_cell(m.simultaneous.phase_margin_deg),
                    cross(20.0),
                    cross(70.0),
                    fixed(ch.step.overshoot_pct, 1),
                    opt_sig(ch.step.settling_time_s, 3, "-"),
                ]
            })
            .collect()
    }

    /// Aligned plain-text table.
    pub fn text(&self) -> String {
        let cells = self.cells();
        let ncol = CATALOG_HEADERS.len();
        let mut w = vec![0usize; ncol];
        for (i, h) in CATALOG_HEADERS.iter().enumerate() {
            w[i] = h.chars().count();
        }
        for row in &cells {
            for (i, c) in row.iter().enumerate() {
                w[i] = w[i].max(c.chars().count());
            }
        }
        let pad = |s: &str, width: usize, left: bool| {
            let n = width.saturating_sub(s.chars().count());
            if left {
                format!("{s}{}", " ".repeat(n))
            } else {
                format!("{}{s}", " ".repeat(n))
            }
        };
        let mut o = String::new();
        let line = |o: &mut String, row: &[String]| {
            let parts: Vec<String> = row
                .iter()
                .enumerate()
                .map(|(i, c)| pad(c, w[i], i == 0))
                .collect();
            let _ = writeln!(o, "{}", parts.join("  ").trim_end());
        };
        let hdr: Vec<String> = CATALOG_HEADERS.iter().map(|s| s.to_string()).collect();
        line(&mut o, &hdr);
        for row in &cells {
            line(&mut o, row);
        }
        let _ = writeln!(o);
        let _ = writeln!(o, "{}", CATALOG_LEGEND);
        o
    }

    /// Markdown table (with the legend below).
    pub fn markdown(&self) -> String {
        let mut o = String::new();
        let _ = writeln!(o, "| {} |", CATALOG_HEADERS.join(" | "));
        let aligns: Vec<&str> = (0..CATALOG_HEADERS.len())
            .map(|i| if i == 0 { "---" } else { "---:" })
            .collect();
        let _ = writeln!(o, "|{}|", aligns.join("|"));
        for row in self.cells() {
            let _ = writeln!(o, "| {} |", row.join(" | "));
        }
        let _ = writeln!(o);
        let _ = writeln!(o, "{}", CATALOG_LEGEND);
        o
    }

    /// JSON array: one object per gyro with its gyro, loop and metrics.
    pub fn json(&self) -> Value {
        Value::Array(
            self.rows
                .iter()
                .map(|r| {
                    json!({
                        "gyro": gyro_json(&r.rs.gyro),
                        "loop": loop_json(&r.rs.gyro, &r.rs.controller),
                        "metrics": metrics_json(&r.rs, None, &r.metrics, &[]),
                    })
                })
                .collect(),
        )
    }
}

const CATALOG_LEGEND: &str =
    "Catalog loops of Table 1 (K = K_as·K_amp·K_tq). BW: -3 dB bandwidth of \
the main channel. GM/PM lat: loop-at-a-time (classical, one channel broken) gain and phase \
margins, minimum over every crossing; GM/PM sim: simultaneous margins of the complex loop \
(both frequency halves); inf: no crossover. cross: |w_y_meas/w_x| in percent of the input \
rate. overshoot/settling (2 %): unit step of the main channel.";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn catalog_json_has_no_nan_and_all_five() {
        let t = catalog_table();
        let j = t.json();
        assert_eq!(j.as_array().unwrap().len(), 5);
        let s = serde_json::to_string(&j).unwrap();
        assert!(!s.contains("NaN") && !s.contains("inf"));
        assert!(j[3]["metrics"]["cross_error_pct"]["20"].is_number());
        let text = t.text();
        assert!(text.contains("MG-4") && text.contains("KIND 05-91"));
    }
}
