//! The test-bench plan section (paper, second half; eqs. 5-6): test frequencies, voltages
//! on the measuring resistors and the qualifying ADC modules.

use super::ReportOptions;
use crate::model::testbench::{self, BenchOptions, BenchPlan, RateLimit};
use crate::report::doc::Block;
use crate::report::verified::Verified;
use crate::spec::{Requirements, DEFAULT_CROSS_ERROR_AT_HZ};
use crate::util::fmt::{short, sig};

/// Frequencies of the bench plan: 1, 2, 5, 10, 20, 50 ... Hz up to the requirement's
/// cross-error frequency (or the top of its band), that frequency included.
pub fn bench_freqs(req: &Requirements) -> Vec<f64> {
    let top = req
        .cross_error_band_hz
        .map(|b| b[1])
        .unwrap_or(req.cross_error_at_hz);
    if !(top.is_finite() && top > 0.0) {
        return vec![DEFAULT_CROSS_ERROR_AT_HZ];
    }
    let mut v = Vec::new();
    let mut decade = 1.0;
    'outer: while decade <= top {
        for m in [1.0, 2.0, 5.0] {
            let f = m * decade;
            if f > top * (1.0 + 1e-12) {
                break 'outer;
            }
            v.push(f);
        }
        decade *= 10.0;
    }
    if v.last().is_none_or(|&l| (l / top - 1.0).abs() > 1e-9) {
        v.push(top);
    }
    v
}

/// The test-bench plan section (paper, second half) for the loop's own outputs.
/// The section; of a sampled design (`sampled`), said to be of its analog loop.
pub(crate) fn bench_blocks(v: &Verified, opts: &ReportOptions, sampled: bool) -> Vec<Block> {
    let mut adcs = testbench::table2();
    adcs.extend(opts.extra_adcs.iter().cloned());
    let bo = BenchOptions {
        resistor_ohm: opts.resistor_ohm,
        target_rate_dps: Some(opts.rate_dps),
        adcs,
        ..BenchOptions::default()
    };
    let freqs = bench_freqs(&v.req);
    let plan = testbench::bench_plan(&v.rs, &freqs, &bo);
    let mut b = vec![Block::Heading(2, "Test-bench plan".into())];
    if sampled {
        b.push(Block::Para(
            "**Of the analog loop**: the plan's rates and voltages are the analog loop's \
             outputs, without the sampling (hold, controller in z, delay); the sampled loop's \
             outputs at the test frequencies are not in this plan."
                .into(),
        ));
    }
    b.extend(intro(v, opts, &bo, &plan));
    b.extend(points_table(&plan));
    b.extend(summary(&plan));
    b.extend(modules_table(&plan, &bo));
    b.extend(notes(opts, &bo, &plan));
    b
}

/// What the bench does and which voltages the tables give (eqs. 5-6).
fn intro(v: &Verified, opts: &ReportOptions, bo: &BenchOptions, plan: &BenchPlan) -> Vec<Block> {
    let g = &v.rs.gyro;
    let mut b = Vec::new();
    b.push(Block::Para(format!(
        "Rotary-vibration bench of the paper (second half): the case oscillates about x as \
         γ·sin ωt, so the set rate amplitude is w_x0 = γ·ω (eq. 5). Wanted amplitude {} °/s \
         (the paper's Fig. 4), capped by the gyro's range (eq. 6: γ <= w_max/ω{}) and by the \
         bench's {}° amplitude. The voltages are those on the measuring resistors \
         R_x = R_y = {} Ω, U = R·J = R·H·|w_meas|/K_tq (H = {} N·m·s, K_tq = {} N·m/A), of \
         the loop's own outputs{}. Resolution for a {} % measurement: U_cross >= 100·U_min; \
         sampling at least 2·f (the paper recommends >= {} kHz). Test frequencies up to the \
         requirement's cross-error frequency.",
        short(opts.rate_dps),
        match plan.rate_range_dps {
            Some(r) => format!(", w_max = {} °/s", short(r)),
            None => ", no range given: no eq. 6 limit".into(),
        },
        short(bo.bench_amplitude_limit_deg),
        short(opts.resistor_ohm),
        short(g.h),
        short(g.torquer_gain),
        if v.comp.is_some() {
            " (the decoupling compensator acts in software after the ADC and does not \
             change them)"
        } else {
            ""
        },
        short(bo.relative_error_pct),
        short(bo.recommended_sample_rate_hz / 1e3),
    )));
    b
}

/// One row per test frequency: amplitude, rate, voltages, resolution, sampling, modules.
fn points_table(plan: &BenchPlan) -> Vec<Block> {
    let mut b = Vec::new();
    let limit_text = |l: RateLimit| match l {
        RateLimit::Target => "wanted rate",
        RateLimit::GyroRange => "gyro range (eq. 6)",
        RateLimit::BenchAmplitude => "bench 2° limit",
    };
    let mut rows = Vec::new();
    for p in &plan.points {
        let q: Vec<String> = p
            .modules
            .iter()
            .filter(|m| m.qualifies)
            .filter_map(|m| m.range_v.map(|r| format!("{} (±{} V)", m.name, short(r))))
            .collect();
        rows.push(vec![
            format!(
                "{}{}",
                short(p.freq_hz),
                if p.within_bench_range {
                    ""
                } else {
                    " (beyond the bench)"
                }
            ),
            sig(p.amplitude_deg, 4),
            sig(p.rate_amplitude_dps, 4),
            limit_text(p.rate_limit).into(),
            sig(p.main_voltage_v, 4),
            sig(p.cross_voltage_v * 1e3, 4),
            sig(p.cross_error_pct, 4),
            sig(p.required_resolution_mv, 4),
            short(p.required_sample_rate_hz),
            if q.is_empty() {
                "none".into()
            } else {
                q.join(", ")
            },
        ]);
    }
    b.push(Block::Table {
        head: [
            "f, Hz",
            "γ, deg",
            "w_x0, °/s",
            "w_x0 set by",
            "U main, V",
            "U cross, mV",
            "cross, %",
            "U_min needed, mV",
            "sampling >= 2f, Hz",
            "qualifying ADC modules (range)",
        ]
        .map(String::from)
        .to_vec(),
        right: vec![true, true, true, false, true, true, true, true, true, false],
        rows,
    });
    b
}

/// One range for the whole test: the smallest cross voltage and the largest to hold.
fn summary(plan: &BenchPlan) -> Vec<Block> {
    let s = &plan.summary;
    let mut b = Vec::new();
    b.push(Block::Para(format!(
        "**One range for the whole test:** the smallest cross voltage, {} mV at {} Hz, asks \
         for a resolution U_min <= {} mV; the largest voltage to hold is {} V; sampling \
         >= {} Hz.",
        s.min_cross_voltage_v
            .map(|x| sig(x * 1e3, 4))
            .unwrap_or_else(|| "-".into()),
        s.worst_case_freq_hz
            .map(short)
            .unwrap_or_else(|| "-".into()),
        s.required_resolution_mv
            .map(|x| sig(x, 4))
            .unwrap_or_else(|| "-".into()),
        s.max_peak_voltage_v
            .map(|x| sig(x, 4))
            .unwrap_or_else(|| "-".into()),
        short(s.required_sample_rate_hz)
    )));
    b
}

/// Every ADC module against the whole test.
fn modules_table(plan: &BenchPlan, bo: &BenchOptions) -> Vec<Block> {
    let s = &plan.summary;
    let mut b = Vec::new();
    let yes = |x: bool| if x { "yes" } else { "no" }.to_string();
    let rows: Vec<Vec<String>> = s
        .modules
        .iter()
        .zip(&bo.adcs)
        .map(|(q, a)| {
            vec![
                q.name.clone(),
                format!("{}", a.bits),
                q.range_v
                    .map(|r| format!("±{}", short(r)))
                    .unwrap_or_else(|| "none holds the peak".into()),
                match (q.resolution_mv, q.computed_resolution_mv) {
                    (Some(p), Some(c)) => format!("{} ({})", short(p), sig(c, 3)),
                    _ => "-".into(),
                },
                format!(
                    "{}{}",
                    short(q.sample_rate_hz / 1e3),
                    if a.printed_value_doubtful {
                        format!(" (printed {})", short(a.max_sample_rate_hz / 1e3))
                    } else {
                        String::new()
                    }
                ),
                yes(q.resolution_ok),
                yes(q.sample_rate_ok),
                yes(q.meets_recommended_sample_rate),
                if q.qualifies {
                    "**yes**".into()
                } else {
                    "no".into()
                },
            ]
        })
        .collect();
    b.push(Block::Table {
        head: [
            "ADC module",
            "bits",
            "range to use, V",
            "resolution, mV (2·range/2^bits)",
            "sample rate, kHz",
            "resolution <= U_min",
            "sampling >= 2f",
            ">= 200 kHz (paper)",
            "qualifies",
        ]
        .map(String::from)
        .to_vec(),
        right: vec![false, true, true, true, true, false, false, false, false],
        rows,
    });
    b
}

/// Notes: ranges, the paper's recommendation, a resistor that fits, module notes.
fn notes(opts: &ReportOptions, bo: &BenchOptions, plan: &BenchPlan) -> Vec<Block> {
    let s = &plan.summary;
    let mut b = Vec::new();
    let mut notes = vec![
        "The range is the smallest one holding the largest of the main and cross voltages \
         (one range for both channels, as on a single-range module such as ZETLAB 210); a \
         module with per-channel ranges can put the cross channel on a smaller range."
            .to_string(),
        "The paper's conclusion asks for a resolution of at most 0.3 mV and at least 200 kHz \
         and recommends L-Card E14-440, ZETLAB 210 and QMBox17-16."
            .to_string(),
    ];
    let widest = bo
        .adcs
        .iter()
        .flat_map(|a| a.ranges_v.iter().copied())
        .fold(0.0, f64::max);
    if let Some(peak) = s.max_peak_voltage_v.filter(|&p| p > widest && widest > 0.0) {
        notes.push(format!(
            "The largest voltage, {} V, exceeds every input range (widest ±{} V): a measuring \
             resistor of at most {} Ω keeps it within range (`dtg-synth report DESIGN.yaml \
             --resistor-ohm R`; every voltage scales with R), or a smaller rate amplitude \
             (`--rate-dps`).",
            sig(peak, 4),
            short(widest),
            sig(opts.resistor_ohm * widest / peak, 3)
        ));
    }
    for a in &bo.adcs {
        if let Some(n) = &a.note {
            notes.push(format!("{}: {n}.", a.name));
        }
    }
    notes.push(match &opts.adc_source {
        Some(src) => format!(
            "ADC modules: the paper's Table 2 and {} from `{src}`.",
            opts.extra_adcs.len()
        ),
        None => "ADC modules: the paper's Table 2 (add modules with `dtg-synth report \
                 DESIGN.yaml --adc FILE.yaml`)."
            .to_string(),
    });
    if !plan.skipped_freqs_hz.is_empty() {
        notes.push(format!(
            "skipped frequencies (not > 0): {:?}",
            plan.skipped_freqs_hz
        ));
    }
    b.push(Block::List(notes));
    b
}
