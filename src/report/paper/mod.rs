//! Reproduction of the paper's cross-channel figures (Podchezertsev & Nguyen 2021):
//! Fig. 4 (cross error vs frequency up to 20 Hz, MG-4 and GVK-16, w_x0 = 10 °/s), the
//! 20 Hz values it quotes (MG-4 8.3 %, GVK-16 13.0 %) and the Fig. 2 statement (MG-4
//! orthogonal-channel error 41.7 % at 70 Hz), set beside the model's values, with every
//! difference investigated numerically. Nothing here tunes the model: each hypothesis is a
//! different *reading* of what the paper computed, evaluated on Table 1 as printed.
//!
//! Everything written (`fig4_cross_error.csv`, `fig4_cross_error.svg`, `README.md`) is generated from computed
//! values, deterministically, and written with [`crate::util::io::write_atomic`].

use crate::model::catalog;
use crate::model::controller::PiLeadLag;
use crate::model::{Controller, Gyro, LoopParams, RateSensor};
use crate::report::figures::FigureError;
use crate::report::{self, fixed, sig, CatalogTable};
use crate::verify;
use num_complex::Complex64;
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

mod readme;

/// The paper's input rate amplitude of Fig. 4, °/s.
pub const W_X0_DPS: f64 = 10.0;
/// The Fig. 2 condition: oscillation amplitude γ, degrees, and frequency, Hz.
pub const FIG2_GAMMA_DEG: f64 = 0.16;
pub const FIG2_FREQ_HZ: f64 = 10.0;

/// One figure the paper reports.
#[derive(Debug, Clone, Copy)]
pub struct PaperFigure {
    pub gyro: &'static str,
    pub freq_hz: f64,
    pub pct: f64,
    pub source: &'static str,
}

/// The paper's reported cross-channel errors.
pub const PAPER_FIGURES: [PaperFigure; 3] = [
    PaperFigure {
        gyro: "MG-4",
        freq_hz: 20.0,
        pct: 8.3,
        source: "Fig. 4 / text",
    },
    PaperFigure {
        gyro: "GVK-16",
        freq_hz: 20.0,
        pct: 13.0,
        source: "Fig. 4 / text",
    },
    PaperFigure {
        gyro: "MG-4",
        freq_hz: 70.0,
        pct: 41.7,
        source: "Fig. 2 / text",
    },
];

/// A reading of the paper's figure and its value for each of [`PAPER_FIGURES`].
#[derive(Debug, Clone)]
pub struct Hypothesis {
    pub id: &'static str,
    pub description: &'static str,
    /// One value per paper figure, percent (None: not computable).
    pub values: Vec<Option<f64>>,
}

/// A one-entry decade misprint of Table 1 (×10 or ×0.1) and the resulting values.
#[derive(Debug, Clone)]
pub struct Misprint {
    pub parameter: &'static str,
    pub factor: f64,
    pub values: Vec<f64>,
}

/// Where the model's curve reaches a paper figure (plot read-off hypothesis).
#[derive(Debug, Clone, Copy)]
pub struct ReadOff {
    /// Lowest frequency at which |cross| reaches the figure, Hz (None: never).
    pub freq_hz: Option<f64>,
    /// Global maximum of |cross| over the search range: (Hz, percent).
    pub peak: (f64, f64),
}

/// Everything the reproduction computes.
#[derive(Debug, Clone)]
pub struct Paper {
    /// (freq Hz, MG-4 %, GVK-16 %), 0.5 .. 20 Hz step 0.5.
    pub fig4: Vec<(f64, f64, f64)>,
    pub catalog: CatalogTable,
    pub hypotheses: Vec<Hypothesis>,
    pub misprints: Vec<Misprint>,
    pub read_off: Vec<ReadOff>,
    /// Absolute cross error at 20 Hz for w_x0 = 10 °/s, °/s (MG-4, GVK-16).
    pub abs_error_dps_20hz: [f64; 2],
    /// Percent at 20 Hz computed from absolute errors for several amplitudes:
    /// (amplitude label, MG-4 %, GVK-16 %).
    pub amplitude_check: Vec<(String, f64, f64)>,
}

fn sensor(name: &str) -> RateSensor {
    let e = catalog::find(name).expect("catalog gyro");
    RateSensor::new(e.gyro, e.lp)
}

/// |cross| at f, percent of the input rate.
pub fn cross_pct(rs: &RateSensor, f_hz: f64) -> f64 {
    100.0 * rs.channels_hz(f_hz).cross.norm()
}

/// The paper's loop with a single lag, K (T1 s + 1)/(T1 s (T2 s + 1)): the lead-lag
/// structure with its zero on its pole (T3 = T4 = T2).
fn single_lag_cross(lp: LoopParams, gyro: &Gyro, f_hz: f64) -> f64 {
    let p = crate::model::Controller::from(lp).params();
    let (k, t1, t2) = (p[0], p[1], p[2]);
    let single = PiLeadLag {
        k,
        t1,
        t2,
        t3: t2,
        t4: t2,
    };
    cross_pct(
        &RateSensor::new(gyro.clone(), Controller::PiLeadLag(single)),
        f_hz,
    )
}

/// Response of num/den to u = cos(ωt) from rest: max |y(t)| over [0, horizon].
/// y(t) = Re(G(jω) e^{jωt}) + Σ r_i e^{p_i t}, r_i = num(p_i)/den'(p_i) · p_i/(p_i² + ω²).
/// None if the partial fractions fail their check y(0) = 0 (near-repeated poles).
pub fn max_from_rest(
    num: &crate::util::poly::Poly,
    den: &crate::util::poly::Poly,
    f_hz: f64,
    horizon_s: f64,
) -> Option<f64> {
    let w = 2.0 * PI * f_hz;
    let jw = Complex64::new(0.0, w);
    let g = num.eval(jw) / den.eval(jw);
    let roots = den.roots();
    let dd = den.derivative();
    let res: Vec<Complex64> = roots
        .iter()
        .map(|&p| num.eval(p) / dd.eval(p) * p / (p * p + w * w))
        .collect();
    let y = |t: f64| -> f64 {
        (g * Complex64::new(0.0, w * t).exp()).re
            + roots
                .iter()
                .zip(&res)
                .map(|(p, r)| (r * (p * t).exp()).re)
                .sum::<f64>()
    };
    if !(y(0.0).abs() <= 1e-6 * g.norm().max(1e-12)) || roots.iter().any(|p| p.re >= 0.0) {
        return None;
    }
    let fastest = roots
        .iter()
        .map(|p| p.norm() / (2.0 * PI))
        .fold(f_hz, f64::max);
    let n = ((horizon_s * fastest * 200.0).ceil() as usize).clamp(1000, 2_000_000);
    let dt = horizon_s / n as f64;
    Some((0..=n).map(|i| y(i as f64 * dt).abs()).fold(0.0, f64::max))
}

/// Lowest frequency where |cross| reaches `pct` (scan 0.01 Hz then bisection), and the
/// global peak.
fn read_off(rs: &RateSensor, pct: f64) -> ReadOff {
    let top = verify::search_range_rad_s(rs).1 / (2.0 * PI);
    let (pf, pv) = verify::worst_cross_error_pct(rs, None, [0.0, top]);
    let mut freq = None;
    if pv >= pct {
        let step = 0.01;
        let mut f0 = step;
        let g = |f: f64| cross_pct(rs, f) - pct;
        if g(f0) >= 0.0 {
            freq = Some(f0);
        } else {
            while f0 < pf {
                let f1 = f0 + step;
                if g(f1) >= 0.0 {
                    let (mut a, mut b) = (f0, f1);
                    for _ in 0..60 {
                        let mid = 0.5 * (a + b);
                        if g(mid) >= 0.0 {
                            b = mid;
                        } else {
                            a = mid;
                        }
                    }
                    freq = Some(0.5 * (a + b));
                    break;
                }
                f0 = f1;
            }
            if freq.is_none() {
                freq = Some(pf);
            }
        }
    }
    ReadOff {
        freq_hz: freq,
        peak: (pf, pv),
    }
}

/// A paper figure's loop (Table 1 as printed) and frequency, Hz.
type Target = (RateSensor, f64);

/// Compute everything.
pub fn reproduce() -> Paper {
    let mg4 = sensor("MG-4");
    let gvk16 = sensor("GVK-16");
    let fig4 = (1..=40)
        .map(|i| {
            let f = 0.5 * i as f64;
            (f, cross_pct(&mg4, f), cross_pct(&gvk16, f))
        })
        .collect();
    let targets: Vec<Target> = PAPER_FIGURES
        .iter()
        .map(|p| (sensor(p.gyro), p.freq_hz))
        .collect();
    let hypotheses = hypotheses(&targets);
    let misprints = misprints(&targets);
    let read_off = PAPER_FIGURES
        .iter()
        .map(|p| read_off(&sensor(p.gyro), p.pct))
        .collect();

    let abs_mg4 = cross_pct(&mg4, 20.0) / 100.0 * W_X0_DPS;
    let abs_gvk = cross_pct(&gvk16, 20.0) / 100.0 * W_X0_DPS;
    let amplitude_check = amplitude_check(&mg4, &gvk16);

    Paper {
        fig4,
        catalog: report::catalog_table(),
        hypotheses,
        misprints,
        read_off,
        abs_error_dps_20hz: [abs_mg4, abs_gvk],
        amplitude_check,
    }
}

/// The readings H0 (the model as printed) to H10 of the paper's figures, each evaluated
/// at every target.
fn hypotheses(targets: &[Target]) -> Vec<Hypothesis> {
    let each = |f: &dyn Fn(&RateSensor, f64) -> Option<f64>| -> Vec<Option<f64>> {
        targets.iter().map(|(rs, fr)| f(rs, *fr)).collect()
    };
    let deg = PI / 180.0;
    vec![        Hypothesis {
            id: "H0",
            description: "model as printed (eqs. 3-4): |w_y_meas / w_x|, % of the input rate amplitude",
            values: each(&|rs, f| Some(cross_pct(rs, f))),
        },
        Hypothesis {
            id: "H1",
            description: "relative to the measured (main-channel output) rate: |cross / main|",
            values: each(&|rs, f| {
                let c = rs.channels_hz(f);
                Some(100.0 * (c.cross / c.main).norm())
            }),
        },
        Hypothesis {
            id: "H2",
            description: "main-channel dynamic error |1 - main| (complex difference)",
            values: each(&|rs, f| Some(100.0 * (1.0 - rs.channels_hz(f).main).norm())),
        },
        Hypothesis {
            id: "H3",
            description: "main-channel amplitude error | |main| - 1 |",
            values: each(&|rs, f| Some(100.0 * (rs.channels_hz(f).main.norm() - 1.0).abs())),
        },
        Hypothesis {
            id: "H4",
            description: "total error vector sqrt(|1 - main|² + |cross|²)",
            values: each(&|rs, f| {
                let c = rs.channels_hz(f);
                Some(100.0 * ((1.0 - c.main).norm().powi(2) + c.cross.norm_sqr()).sqrt())
            }),
        },
        Hypothesis {
            id: "H5",
            description: "Fig. 2 condition held at every f: gamma = 0.16° (rate amplitude gamma·2πf), error in % of 10 °/s",
            values: each(&|rs, f| {
                Some(cross_pct(rs, f) * FIG2_GAMMA_DEG * 2.0 * PI * f / W_X0_DPS)
            }),
        },
        Hypothesis {
            id: "H6a",
            description: "degrees/radians mix: error computed in rad/s, divided by w_x0 in °/s",
            values: each(&|rs, f| Some(cross_pct(rs, f) * deg)),
        },
        Hypothesis {
            id: "H6b",
            description: "degrees/radians mix: error computed in °/s, divided by w_x0 in rad/s",
            values: each(&|rs, f| Some(cross_pct(rs, f) / deg)),
        },
        Hypothesis {
            id: "H7",
            description: "frequency axis in rad/s labelled Hz: model at omega = 20 (70) rad/s",
            values: each(&|rs, f| Some(cross_pct(rs, f / (2.0 * PI)))),
        },
        Hypothesis {
            id: "H8",
            description: "single lag in W: K(T1 s + 1)/(T1 s (T2 s + 1)) instead of (T2 s + 1)²",
            values: each(&|rs, f| {
                rs.controller
                    .as_pi_double_lag()
                    .map(|lp| single_lag_cross(lp, &rs.gyro, f))
            }),
        },
        Hypothesis {
            id: "H9",
            description: "leading term of the cross channel A·omega/H (low-frequency approximation)",
            values: each(&|rs, f| Some(100.0 * rs.gyro.a * 2.0 * PI * f / rs.gyro.h)),
        },
        Hypothesis {
            id: "H10",
            description: "time history from rest (as Fig. 2a): max |w_y_meas(t)| over 0..0.5 s, w_x = w_x0 cos(omega t)",
            values: each(&|rs, f| {
                let (n, d) = rs.cross_tf();
                max_from_rest(&n, &d, f, 0.5).map(|v| 100.0 * v)
            }),
        },
    ]
}

/// Decade misprints of one Table 1 entry (K_as, K_amp, K_tq enter only through K).
fn misprints(targets: &[Target]) -> Vec<Misprint> {
    let mut misprints = Vec::new();
    for parameter in ["A", "H", "K", "T1", "T2"] {
        for factor in [0.1, 10.0] {
            let values = targets
                .iter()
                .map(|(rs, f)| {
                    let mut g = rs.gyro.clone();
                    let mut c = rs.controller.clone();
                    match parameter {
                        "A" => g.a *= factor,
                        "H" => g.h *= factor,
                        p => c = c.with_param_scaled(p, factor).unwrap_or(c),
                    }
                    cross_pct(&RateSensor::new(g, c), *f)
                })
                .collect();
            misprints.push(Misprint {
                parameter,
                factor,
                values,
            });
        }
    }
    misprints
}

/// Percent at 20 Hz from absolute errors for several input amplitudes (linear: all
/// equal): (amplitude label, MG-4 %, GVK-16 %).
fn amplitude_check(mg4: &RateSensor, gvk16: &RateSensor) -> Vec<(String, f64, f64)> {
    let deg = PI / 180.0;
    let mut amplitude_check = Vec::new();
    for (label, w0_dps) in [
        ("w_x0 = 10 °/s (Fig. 4)".to_string(), W_X0_DPS),
        (
            format!(
                "w_x0 = gamma·omega, gamma = 0.16°, f = 10 Hz (Fig. 2): {} °/s",
                sig(FIG2_GAMMA_DEG * 2.0 * PI * FIG2_FREQ_HZ, 4)
            ),
            FIG2_GAMMA_DEG * 2.0 * PI * FIG2_FREQ_HZ,
        ),
        ("w_x0 = 10 rad/s".to_string(), 10.0 / deg),
        (
            "w_x0 = measuring range (MG-4 150 °/s), gamma by eq. 6".to_string(),
            150.0,
        ),
    ] {
        let e1 = mg4.channels_hz(20.0).cross.norm() * w0_dps;
        let e2 = gvk16.channels_hz(20.0).cross.norm() * w0_dps;
        amplitude_check.push((label, 100.0 * e1 / w0_dps, 100.0 * e2 / w0_dps));
    }
    amplitude_check
}

impl Paper {
    /// `fig4_cross_error.csv`.
    pub fn fig4_csv(&self) -> String {
        let mut o = String::from("freq_hz,mg4_pct,gvk16_pct\n");
        for &(f, a, b) in &self.fig4 {
            let _ = writeln!(o, "{},{},{}", fixed(f, 1), fixed(a, 4), fixed(b, 4));
        }
        o
    }

    /// `fig4_cross_error.svg`: the data of [`Paper::fig4_csv`] drawn on log-log axes, with
    /// the paper's printed Fig. 4 values ([`PAPER_FIGURES`] from Fig. 4) marked.
    pub fn fig4_svg(&self) -> Result<String, FigureError> {
        let names = ["MG-4", "GVK-16"];
        let curves: Vec<report::figures::Fig4Curve> = names
            .iter()
            .enumerate()
            .map(|(k, n)| {
                let pts = self
                    .fig4
                    .iter()
                    .map(|&(f, a, b)| (f, if k == 0 { a } else { b }))
                    .collect();
                (format!("{n}, Table 1 loop (model)"), pts)
            })
            .collect();
        let points: Vec<report::figures::Fig4Point> = PAPER_FIGURES
            .iter()
            .filter(|p| p.source.starts_with("Fig. 4"))
            .filter_map(|p| {
                let ci = names.iter().position(|n| *n == p.gyro)?;
                Some((ci, p.freq_hz, p.pct, format!("paper {}:", p.gyro)))
            })
            .collect();
        report::figures::paper_fig4_svg(&curves, &points)
    }

    /// Write `fig4_cross_error.csv`, `fig4_cross_error.svg` and `README.md` into `out`
    /// (created if missing). All content is computed before the first file is written;
    /// each file is written atomically.
    pub fn write(&self, out: &Path) -> std::io::Result<Vec<PathBuf>> {
        let svg = self.fig4_svg().map_err(std::io::Error::other)?;
        let files = [
            ("fig4_cross_error.csv", self.fig4_csv()),
            ("fig4_cross_error.svg", svg),
            ("README.md", self.readme()),
        ];
        crate::util::io::create_dir_all(out)?;
        // All or none: each file to a temporary file, renamed once both are written.
        let files: Vec<(PathBuf, &[u8])> = files
            .iter()
            .map(|(name, text)| (out.join(name), text.as_bytes()))
            .collect();
        crate::util::io::write_all_atomic(&files).map_err(|e| {
            std::io::Error::new(e.error.kind(), format!("{}: {e}", e.path.display()))
        })?;
        Ok(files.into_iter().map(|(p, _)| p).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fig4_grid_and_model_values() {
        let p = reproduce();
        assert_eq!(p.fig4.len(), 40);
        assert_eq!(p.fig4[0].0, 0.5);
        assert_eq!(p.fig4[39].0, 20.0);
        // Monotone growth up to 20 Hz (Fig. 4).
        assert!(p
            .fig4
            .windows(2)
            .all(|w| w[1].1 > w[0].1 && w[1].2 > w[0].2));
        let mg4_20 = p.hypotheses[0].values[0].unwrap();
        assert!((mg4_20 - 7.41).abs() < 0.01, "{mg4_20}");
        // Linear model: the percentage is the same for every amplitude.
        for (_, a, b) in &p.amplitude_check {
            assert!((a - mg4_20).abs() < 1e-9);
            assert!(b.is_finite());
        }
    }

    #[test]
    fn from_rest_matches_steady_state_when_transient_is_small() {
        // At 20 Hz the MG-4 cross response from rest peaks at its steady amplitude or above.
        let rs = sensor("MG-4");
        let (n, d) = rs.cross_tf();
        let v = max_from_rest(&n, &d, 20.0, 0.5).unwrap();
        assert!(v * 100.0 >= cross_pct(&rs, 20.0) - 1e-6);
    }

    /// The Fig. 4 SVG parses, is deterministic, marks both printed 20 Hz values and the
    /// model's value beside each, and draws each curve through the CSV's points.
    #[test]
    fn fig4_svg_parses_and_marks_the_printed_values() {
        let p = reproduce();
        let svg = p.fig4_svg().unwrap();
        assert_eq!(svg, reproduce().fig4_svg().unwrap());
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let texts: Vec<&str> = doc
            .descendants()
            .filter_map(|n| n.text())
            .map(str::trim)
            .collect();
        let (mg4, gvk) = (p.fig4[39].1, p.fig4[39].2);
        for want in [
            format!("paper MG-4: 8.3 % at 20 Hz; model {} %", fixed(mg4, 2)),
            format!("paper GVK-16: 13.0 % at 20 Hz; model {} %", fixed(gvk, 2)),
        ] {
            assert!(texts.contains(&want.as_str()), "{want} not in {texts:?}");
        }
        // One polyline per curve with one vertex per CSV row.
        let lines: Vec<usize> = doc
            .descendants()
            .filter(|n| n.has_tag_name("polyline"))
            .map(|n| n.attribute("points").unwrap().split_whitespace().count())
            .filter(|&k| k == p.fig4.len())
            .collect();
        assert_eq!(lines.len(), 2, "curves with {} points", p.fig4.len());
        assert!(p.readme().contains("fig4_cross_error.svg"));
    }

    #[test]
    fn readme_is_deterministic() {
        let a = reproduce().readme();
        let b = reproduce().readme();
        assert_eq!(a, b);
        assert!(a.contains("8.3") && a.contains("41.7"));
    }
}
