//! Reading bench records: the JSON header (serde_json, whose positions are mapped back
//! to the file's lines and columns), the column line, and the rows, each field checked.

use super::{
    BenchColumn, Form, Record, RecordError, RecordHeader, ResponseRow, SeriesData, FORMAT_NAME,
    FORMAT_VERSION, RESPONSE_COLUMNS, RESPONSE_SIGMA_COLUMNS, SERIES_COLUMNS,
};
use crate::model::unit::Axis;
use crate::spec::validate::check_name;
use std::path::Path;

type R<T> = Result<T, RecordError>;

/// Largest record read, bytes (a record of 20 million rows is about 1 GB).
pub const MAX_RECORD_BYTES: u64 = 2 << 30;

/// Read and parse a record file: a regular file of at most [`MAX_RECORD_BYTES`] (the
/// checks of every input file, `format::yaml::read_regular_file`: a FIFO or device is
/// refused before it is opened for reading), UTF-8. An unreadable file is an error
/// without a line.
pub fn read_record(path: &Path) -> R<Record> {
    let file = path.display().to_string();
    let bytes = crate::format::yaml::read_regular_file(path, MAX_RECORD_BYTES, "a bench record")
        .map_err(|e| RecordError {
            file: file.clone(),
            line: None,
            column: None,
            message: e.message,
        })?;
    let text = String::from_utf8(bytes).map_err(|e| {
        let upto = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = upto.iter().filter(|&&b| b == b'\n').count() + 1;
        RecordError {
            file: file.clone(),
            line: Some(line),
            column: None,
            message: "not UTF-8 text".into(),
        }
    })?;
    parse_record(&file, &text)
}

struct Ctx<'a> {
    file: &'a str,
}

impl Ctx<'_> {
    fn at(&self, line: usize, column: Option<usize>, m: impl Into<String>) -> RecordError {
        RecordError {
            file: self.file.to_string(),
            line: Some(line),
            column,
            message: m.into(),
        }
    }
}

/// Parse a record; `file` names it in errors.
pub fn parse_record(file: &str, text: &str) -> R<Record> {
    let ctx = Ctx { file };
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let lines: Vec<&str> = text
        .split('\n')
        .map(|l| l.strip_suffix('\r').unwrap_or(l))
        .collect();
    let n_header = lines.iter().take_while(|l| l.starts_with('#')).count();
    if n_header == 0 {
        return Err(ctx.at(
            1,
            Some(1),
            "missing header: a record starts with its JSON header in `# ` lines \
             (docs/bench-record.md)",
        ));
    }
    let header = parse_header(&ctx, &lines[..n_header])?;
    let Some(col_line) = lines.get(n_header).filter(|l| !l.is_empty()) else {
        return Err(ctx.at(
            n_header + 1,
            Some(1),
            "missing column line after the header",
        ));
    };
    let first_row = n_header + 1; // 0-based index of the first data line
    let mut end = lines.len();
    while end > first_row && lines[end - 1].is_empty() {
        end -= 1; // trailing newline(s)
    }
    let rows: Vec<(usize, &str)> = (first_row..end).map(|i| (i + 1, lines[i])).collect();
    match header.form {
        Form::TimeSeries => {
            let bench_column = series_columns(&ctx, n_header + 1, col_line)?;
            let data = series_rows(&ctx, &header, &rows, end + 1)?;
            Ok(Record::TimeSeries {
                header,
                bench_column,
                data,
            })
        }
        Form::FrequencyResponse => {
            let cols = response_columns(col_line);
            expect_columns(&ctx, n_header + 1, col_line, &cols)?;
            let rows = response_rows(&ctx, &rows, &cols)?;
            Ok(Record::FrequencyResponse { header, rows })
        }
    }
}

/// The header: `#` and one space stripped from each line, parsed as JSON, then checked.
fn parse_header(ctx: &Ctx, lines: &[&str]) -> R<RecordHeader> {
    let mut offsets = Vec::with_capacity(lines.len());
    let mut json = String::new();
    for l in lines {
        let body = &l[1..];
        let (body, off) = match body.strip_prefix(' ') {
            Some(b) => (b, 2),
            None => (body, 1),
        };
        offsets.push(off);
        json.push_str(body);
        json.push('\n');
    }
    let h: RecordHeader = serde_json::from_str(&json).map_err(|e| {
        let line = e.line().clamp(1, lines.len());
        let col = e.column() + offsets[line - 1];
        let full = e.to_string();
        let suffix = format!(" at line {} column {}", e.line(), e.column());
        let m = full.strip_suffix(&suffix).unwrap_or(&full);
        ctx.at(line, Some(col), format!("header: {m}"))
    })?;
    check_header(ctx, lines, &h)?;
    Ok(h)
}

/// 1-based line of the `nth` (0-based) header line holding `"key"` (or 1).
fn key_line(lines: &[&str], key: &str, nth: usize) -> usize {
    let pat = format!("\"{key}\"");
    lines
        .iter()
        .enumerate()
        .filter(|(_, l)| l.contains(&pat))
        .nth(nth)
        .map(|(i, _)| i + 1)
        .unwrap_or(1)
}

/// The header's values: format and version, positive physical values, the tests.
fn check_header(ctx: &Ctx, lines: &[&str], h: &RecordHeader) -> R<()> {
    let err = |key: &str, nth: usize, m: String| ctx.at(key_line(lines, key, nth), None, m);
    if h.format != FORMAT_NAME {
        return Err(err(
            "format",
            0,
            format!(
                "header: field `format`: expected {FORMAT_NAME:?}, found {:?}",
                h.format
            ),
        ));
    }
    if h.version != FORMAT_VERSION {
        return Err(err(
            "version",
            0,
            format!(
                "header: field `version`: this reader knows version {FORMAT_VERSION}, found {}",
                h.version
            ),
        ));
    }
    let names = [
        ("gyro", Some(&h.gyro.name)),
        ("design", Some(&h.design.name)),
        ("adc", Some(&h.adc.name)),
        ("simulated_unit", h.simulated_unit.as_ref().map(|u| &u.name)),
    ];
    for (k, name) in names {
        if let Some(Err(m)) = name.map(|n| check_name(n)) {
            return Err(err(k, 0, format!("header: field `{k}.name`: {m}")));
        }
    }
    let positive = [
        ("A", h.gyro.a),
        ("H", h.gyro.h),
        ("torquer_gain", h.gyro.torquer_gain),
        ("resistor_ohm", h.resistor_ohm),
        ("sample_rate_hz", h.adc.sample_rate_hz),
        ("T1", h.design.lp.params()[1]),
        ("T2", h.design.lp.params()[2]),
    ];
    for (k, v) in positive {
        if !(v.is_finite() && v > 0.0) {
            return Err(err(
                k,
                0,
                format!("header: field `{k}`: must be > 0, found {v}"),
            ));
        }
    }
    match h.form {
        Form::FrequencyResponse if !h.tests.is_empty() => Err(err(
            "tests",
            0,
            "header: field `tests`: a frequency_response record has no tests list (its rows \
             are the tests)"
                .into(),
        )),
        Form::TimeSeries if h.tests.is_empty() => Err(err(
            "tests",
            0,
            "header: field `tests`: a time_series record needs a non-empty tests list".into(),
        )),
        _ => check_tests(h, &err),
    }
}

fn check_tests(h: &RecordHeader, err: &dyn Fn(&str, usize, String) -> RecordError) -> R<()> {
    for (i, t) in h.tests.iter().enumerate() {
        let p = format!("header: field `tests.{}", i + 1);
        if t.id as usize != i + 1 {
            return Err(err(
                "id",
                i,
                format!(
                    "{p}.id`: expected {} (ids count 1, 2, ...), found {}",
                    i + 1,
                    t.id
                ),
            ));
        }
        for (k, v) in [
            ("freq_hz", t.freq_hz),
            ("amplitude_deg", t.amplitude_deg),
            ("rate_amplitude_dps", t.rate_amplitude_dps),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(err(k, i, format!("{p}.{k}`: must be > 0, found {v}")));
            }
        }
        if !t.t_start_s.is_finite() || t.samples == 0 {
            return Err(err(
                "samples",
                i,
                format!("{p}`: t_start_s must be finite and samples >= 1"),
            ));
        }
    }
    Ok(())
}

/// Fields of a CSV line with their 1-based start columns.
fn fields(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start = 0;
    for (i, c) in line.char_indices() {
        if c == ',' {
            out.push((start, &line[start..i]));
            start = i + 1;
        }
    }
    out.push((start, &line[start..]));
    out.into_iter()
        .map(|(b, f)| (line[..b].chars().count() + 1, f))
        .collect()
}

fn expect_columns(ctx: &Ctx, line: usize, text: &str, want: &[&str]) -> R<()> {
    let got = fields(text);
    for (i, w) in want.iter().enumerate() {
        match got.get(i) {
            Some((_, g)) if g == w => {}
            Some((c, g)) => {
                return Err(ctx.at(
                    line,
                    Some(*c),
                    format!(
                        "column {}: expected `{w}`, found `{g}` (columns: {})",
                        i + 1,
                        want.join(",")
                    ),
                ))
            }
            None => {
                return Err(ctx.at(
                    line,
                    Some(text.chars().count() + 1),
                    format!("missing column `{w}` (columns: {})", want.join(",")),
                ))
            }
        }
    }
    if let Some((c, g)) = got.get(want.len()) {
        return Err(ctx.at(
            line,
            Some(*c),
            format!("unknown column `{g}` (columns: {})", want.join(",")),
        ));
    }
    Ok(())
}

/// Form (a)'s columns; the third may be `angle_deg` or `rate_dps`.
fn series_columns(ctx: &Ctx, line: usize, text: &str) -> R<BenchColumn> {
    let mut want = SERIES_COLUMNS;
    let third = fields(text).get(2).map(|f| f.1);
    let col = if third == Some("rate_dps") {
        want[2] = "rate_dps";
        BenchColumn::RateDps
    } else {
        BenchColumn::AngleDeg
    };
    expect_columns(ctx, line, text, &want)?;
    Ok(col)
}

/// The fields of a row, exactly `n` of them.
fn row_fields<'a>(
    ctx: &Ctx,
    line: usize,
    text: &'a str,
    cols: &[&str],
) -> R<Vec<(usize, &'a str)>> {
    let f = fields(text);
    if f.len() != cols.len() {
        let col = if f.len() > cols.len() {
            f[cols.len()].0
        } else {
            text.chars().count() + 1
        };
        return Err(ctx.at(
            line,
            Some(col),
            format!(
                "expected {} fields ({}), found {}",
                cols.len(),
                cols.join(","),
                f.len()
            ),
        ));
    }
    Ok(f)
}

fn number(ctx: &Ctx, line: usize, (col, s): (usize, &str), name: &str) -> R<f64> {
    match s.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(ctx.at(
            line,
            Some(col),
            format!("column `{name}`: expected a finite number, found `{s}`"),
        )),
    }
}

fn series_rows(
    ctx: &Ctx,
    h: &RecordHeader,
    rows: &[(usize, &str)],
    eof_line: usize,
) -> R<Vec<SeriesData>> {
    let empty = || SeriesData {
        t_s: Vec::new(),
        bench: Vec::new(),
        u_x_v: Vec::new(),
        u_y_v: Vec::new(),
    };
    let mut data: Vec<SeriesData> = h.tests.iter().map(|_| empty()).collect();
    let mut cur = 0usize; // index of the current test
    let count_ok = |i: usize, d: &SeriesData, line: usize| -> R<()> {
        if d.t_s.len() as u64 != h.tests[i].samples {
            return Err(ctx.at(
                line,
                None,
                format!(
                    "test {}: header says {} samples, found {}",
                    i + 1,
                    h.tests[i].samples,
                    d.t_s.len()
                ),
            ));
        }
        Ok(())
    };
    for &(line, text) in rows {
        let f = row_fields(ctx, line, text, &SERIES_COLUMNS)?;
        let id: usize = match f[0].1.parse::<u32>() {
            Ok(v) if v >= 1 && v as usize <= h.tests.len() => v as usize,
            _ => {
                return Err(ctx.at(
                    line,
                    Some(f[0].0),
                    format!(
                        "column `test`: expected a test id 1..{} of the header, found `{}`",
                        h.tests.len(),
                        f[0].1
                    ),
                ))
            }
        };
        if id - 1 != cur {
            if id - 1 != cur + 1 || data[cur].t_s.is_empty() {
                return Err(ctx.at(
                    line,
                    Some(f[0].0),
                    format!(
                        "column `test`: test {id} here, but the rows of test {} come first, \
                         each test's rows together and in order",
                        if data[cur].t_s.is_empty() {
                            cur + 1
                        } else {
                            cur + 2
                        }
                    ),
                ));
            }
            count_ok(cur, &data[cur], line)?;
            cur += 1;
        }
        let t = number(ctx, line, f[1], "t_s")?;
        let d = &mut data[cur];
        if let Some(&prev) = d.t_s.last() {
            if !(t > prev) {
                return Err(ctx.at(
                    line,
                    Some(f[1].0),
                    format!("column `t_s`: time {t} does not increase (previous row {prev})"),
                ));
            }
        }
        d.t_s.push(t);
        d.bench.push(number(ctx, line, f[2], SERIES_COLUMNS[2])?);
        d.u_x_v.push(number(ctx, line, f[3], "u_x_v")?);
        d.u_y_v.push(number(ctx, line, f[4], "u_y_v")?);
    }
    count_ok(cur, &data[cur], eof_line)?;
    if cur + 1 < h.tests.len() {
        return Err(ctx.at(
            eof_line,
            None,
            format!(
                "no rows for test {} (the header lists {})",
                cur + 2,
                h.tests.len()
            ),
        ));
    }
    Ok(data)
}

/// Form (b)'s columns: [`RESPONSE_COLUMNS`], then [`RESPONSE_SIGMA_COLUMNS`] when the
/// column line goes on after them.
fn response_columns(text: &str) -> Vec<&'static str> {
    let mut cols = RESPONSE_COLUMNS.to_vec();
    if fields(text).len() > RESPONSE_COLUMNS.len() {
        cols.extend(RESPONSE_SIGMA_COLUMNS);
    }
    cols
}

fn response_rows(ctx: &Ctx, rows: &[(usize, &str)], cols: &[&str]) -> R<Vec<ResponseRow>> {
    let mut out = Vec::with_capacity(rows.len());
    for &(line, text) in rows {
        let f = row_fields(ctx, line, text, cols)?;
        let axis = match f[0].1 {
            "x" => Axis::X,
            "y" => Axis::Y,
            other => {
                return Err(ctx.at(
                    line,
                    Some(f[0].0),
                    format!("column `axis`: expected x or y, found `{other}`"),
                ))
            }
        };
        let mut v = [0.0; 6];
        for (i, slot) in v.iter_mut().enumerate() {
            *slot = number(ctx, line, f[i + 1], RESPONSE_COLUMNS[i + 1])?;
        }
        for (i, name) in [(0, "freq_hz"), (1, "rate_amplitude_dps")] {
            if v[i] <= 0.0 {
                return Err(ctx.at(
                    line,
                    Some(f[i + 1].0),
                    format!("column `{name}`: must be > 0"),
                ));
            }
        }
        for i in [2, 4] {
            if v[i] < 0.0 {
                return Err(ctx.at(
                    line,
                    Some(f[i + 1].0),
                    format!("column `{}`: must be >= 0", RESPONSE_COLUMNS[i + 1]),
                ));
            }
        }
        let mut sigma_v = None;
        if cols.len() > RESPONSE_COLUMNS.len() {
            let mut sv = [0.0; 2];
            for (k, slot) in sv.iter_mut().enumerate() {
                let i = RESPONSE_COLUMNS.len() + k;
                *slot = number(ctx, line, f[i], cols[i])?;
                if !(*slot > 0.0) {
                    return Err(ctx.at(
                        line,
                        Some(f[i].0),
                        format!("column `{}`: must be > 0", cols[i]),
                    ));
                }
            }
            sigma_v = Some(sv);
        }
        out.push(ResponseRow {
            sigma_v,
            axis,
            freq_hz: v[0],
            rate_amplitude_dps: v[1],
            main_amplitude_v: v[2],
            main_phase_deg: v[3],
            cross_amplitude_v: v[4],
            cross_phase_deg: v[5],
        });
    }
    if out.is_empty() {
        return Err(ctx.at(rows.first().map(|r| r.0).unwrap_or(1), None, "no rows"));
    }
    Ok(out)
}
