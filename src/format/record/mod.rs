//! Bench records (docs/bench-record.md): what an acceptance test of one unit
//! leaves behind, as CSV under a JSON header in `#` comment lines, in two forms:
//! (a) `time_series`, the samples as the ADC records them (bench angle or rate, the
//! voltages on R_x and R_y); (b) `frequency_response`, one row per test (frequency, main and
//! cross voltage amplitude and phase). The data is `model::bench_record`'s; this module reads
//! and writes its text, naming file, line and column of every error.

mod read;

pub use crate::model::bench_record::*;
pub use read::{parse_record, read_record, MAX_RECORD_BYTES};

/// An error in a record: file, 1-based line and column where known, and what.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordError {
    pub file: String,
    pub line: Option<usize>,
    pub column: Option<usize>,
    pub message: String,
}

impl std::fmt::Display for RecordError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(l) = self.line {
            write!(f, ":{l}")?;
            if let Some(c) = self.column {
                write!(f, ":{c}")?;
            }
        }
        write!(f, ": {}", self.message)
    }
}

impl std::error::Error for RecordError {}

/// The text of a record: the header as pretty JSON in `# ` lines, the column line, rows.
/// Numbers are written in Rust's shortest round-trip form, so reading gives the same values.
pub fn write_record(rec: &Record) -> String {
    let (h, body) = match rec {
        Record::TimeSeries {
            header,
            bench_column,
            data,
        } => (header, series_body(header, *bench_column, data)),
        Record::FrequencyResponse { header, rows } => (header, response_body(rows)),
    };
    let json = serde_json::to_string_pretty(h).expect("header is plain data");
    let mut out = String::with_capacity(json.len() + body.len() + 64);
    for l in json.lines() {
        out.push_str("# ");
        out.push_str(l);
        out.push('\n');
    }
    out.push_str(&body);
    out
}

fn series_body(h: &RecordHeader, col: BenchColumn, data: &[SeriesData]) -> String {
    use std::fmt::Write;
    let mut cols = SERIES_COLUMNS;
    if col == BenchColumn::RateDps {
        cols[2] = "rate_dps";
    }
    let rows: usize = data.iter().map(|d| d.t_s.len()).sum();
    let mut s = String::with_capacity(64 + rows * 64);
    s.push_str(&cols.join(","));
    s.push('\n');
    for (t, d) in h.tests.iter().zip(data) {
        for i in 0..d.t_s.len() {
            let _ = writeln!(
                s,
                "{},{},{},{},{}",
                t.id, d.t_s[i], d.bench[i], d.u_x_v[i], d.u_y_v[i]
            );
        }
    }
    s
}

/// Form (b)'s rows; with [`RESPONSE_SIGMA_COLUMNS`] when every row has its standard errors.
fn response_body(rows: &[ResponseRow]) -> String {
    use std::fmt::Write;
    let with_sigma = rows.iter().all(|r| r.sigma_v.is_some());
    let mut cols = RESPONSE_COLUMNS.to_vec();
    if with_sigma {
        cols.extend(RESPONSE_SIGMA_COLUMNS);
    }
    let mut s = cols.join(",");
    s.push('\n');
    for r in rows {
        let _ = write!(
            s,
            "{},{},{},{},{},{},{}",
            r.axis.name(),
            r.freq_hz,
            r.rate_amplitude_dps,
            r.main_amplitude_v,
            r.main_phase_deg,
            r.cross_amplitude_v,
            r.cross_phase_deg
        );
        if let (true, Some([m, c])) = (with_sigma, r.sigma_v) {
            let _ = write!(s, ",{m},{c}");
        }
        s.push('\n');
    }
    s
}
