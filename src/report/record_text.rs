//! The text of `dtg-synth bench-record RECORD`: a bench record's setup and one line per
//! test (form a: the sine fit of each voltage at the test frequency; form b: its rows).

use crate::format::record::Record;
use crate::util::quote::terminal;
use std::fmt::Write as _;

/// The report of the record `rec` read from the file named `file`.
pub fn record_text(file: &str, rec: &Record) -> String {
    let (header, rows, what) = match rec {
        Record::TimeSeries { header, data, .. } => {
            let n: usize = data.iter().map(|d| d.t_s.len()).sum();
            (
                header,
                crate::calibrate::observe::response_rows(header, data),
                format!("time series, {} tests, {n} samples", header.tests.len()),
            )
        }
        Record::FrequencyResponse { header, rows } => (
            header,
            rows.clone(),
            format!("frequency response, {} rows", rows.len()),
        ),
    };
    let mut o = String::new();
    let _ = writeln!(
        o,
        "{}: {what}; gyro {}, design {}, R = {} Ω, ADC {} at {} Hz",
        terminal(file),
        terminal(&header.gyro.name),
        terminal(&header.design.name),
        header.resistor_ohm,
        terminal(&header.adc.name),
        header.adc.sample_rate_hz
    );
    let _ = writeln!(
        o,
        "axis  f (Hz)  w0 (°/s)  main (V)  main (°)  cross (V)  cross (°)"
    );
    for r in rows {
        let _ = writeln!(
            o,
            "{:<4} {:>7} {:>9.4} {:>9.5} {:>9.3} {:>10.4e} {:>10.3}",
            r.axis.name(),
            r.freq_hz,
            r.rate_amplitude_dps,
            r.main_amplitude_v,
            r.main_phase_deg,
            r.cross_amplitude_v,
            r.cross_phase_deg
        );
    }
    o
}
