//! Number formatting shared by every output: JSON numbers ([`num`], [`opt`]), frequency
//! keys ([`hz_key`]) and the fixed-format text helpers ([`sig`], [`fixed`], [`sci`],
//! [`short`]). Deterministic: the same number always prints the same bytes.

use serde_json::{json, Value};

/// A JSON number, or null if not finite.
pub fn num(x: f64) -> Value {
    if x.is_finite() {
        // -0.0 -> 0.0 for stable output.
        json!(if x == 0.0 { 0.0 } else { x })
    } else {
        Value::Null
    }
}

/// `num` of an optional value.
pub fn opt(x: Option<f64>) -> Value {
    x.map(num).unwrap_or(Value::Null)
}

/// A frequency as an object key: shortest round-trip decimal, integers without a decimal
/// point ("20", "12.5", "0.5").
pub fn hz_key(f: f64) -> String {
    let f = if f == 0.0 { 0.0 } else { f };
    format!("{f}")
}

/// `n` significant digits: fixed notation for 1e-3 <= |x| < 1e6, else scientific
/// (`1.500e-7`). Non-finite: "inf", "-inf", "nan".
pub fn sig(x: f64, n: usize) -> String {
    let n = n.max(1);
    if x.is_nan() {
        return "nan".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    if x == 0.0 {
        return "0".into();
    }
    // Decide the exponent after rounding to n digits (9.9996 -> 10.00).
    let sci = format!("{:.*e}", n - 1, x);
    let e: i32 = sci
        .split('e')
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    if (-3..6).contains(&e) {
        let decimals = (n as i32 - 1 - e).max(0) as usize;
        clean_zero(format!("{:.*}", decimals, x))
    } else {
        sci
    }
}

/// Fixed decimals; non-finite as in [`sig`]; never "-0.00".
pub fn fixed(x: f64, decimals: usize) -> String {
    if !x.is_finite() {
        return sig(x, 1);
    }
    clean_zero(format!("{:.*}", decimals, x))
}

/// Scientific notation with `n` significant digits (`1.50e-2`); non-finite as in [`sig`].
pub fn sci(x: f64, n: usize) -> String {
    if !x.is_finite() {
        return sig(x, 1);
    }
    if x == 0.0 {
        return "0".into();
    }
    format!("{:.*e}", n.max(1) - 1, x)
}

pub fn clean_zero(s: String) -> String {
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// A short plain number for inputs and settings: Rust's shortest round-trip form where it
/// is at most 8 characters ("10", "0.0015", "12.5"), else [`sig`] with 4 digits.
pub fn short(x: f64) -> String {
    let s = format!("{}", if x == 0.0 { 0.0 } else { x });
    if s.len() <= 8 {
        s
    } else {
        sig(x, 4)
    }
}

/// `n` significant digits for the sweep's summary tables and axis labels: fixed notation
/// for 1e-3 <= |x| < 1e6 (exponent taken before rounding) with trailing zeros and point
/// trimmed ("12.5", "0.002"), else scientific (`1.500e-7`); non-finite as "-".
pub fn sig_trimmed(x: f64, n: usize) -> String {
    if !x.is_finite() {
        return "-".into();
    }
    if x == 0.0 {
        return "0".into();
    }
    let e = x.abs().log10().floor() as i32;
    if !(-3..6).contains(&e) {
        return format!("{:.*e}", n.saturating_sub(1), x);
    }
    let dec = (n as i32 - 1 - e).max(0) as usize;
    let s = format!("{x:.dec$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// The text of a finite float (`1e-7`, `2.57e2`, `257`, `0.5`) in the form that YAML 1.1
/// readers (PyYAML) as well as YAML 1.2 ones read as a float: a `.` in the mantissa and a
/// signed exponent (`1.0e-7`, `2.57e+2`), or a plain decimal with a `.` (`257.0`). The
/// digits are kept, so the value parses back to the same f64. Other text is returned as is.
pub fn yaml_float_text(text: &str) -> String {
    let (mantissa, exponent) = match text.find(['e', 'E']) {
        Some(i) => (&text[..i], Some(&text[i + 1..])),
        None => (text, None),
    };
    let digits = mantissa.strip_prefix(['-', '+']).unwrap_or(mantissa);
    if digits.is_empty() || !digits.chars().all(|c| c.is_ascii_digit() || c == '.') {
        return text.to_string();
    }
    let mut o = mantissa.to_string();
    if !mantissa.contains('.') {
        o.push_str(".0");
    } else if mantissa.ends_with('.') {
        o.push('0');
    }
    if let Some(e) = exponent {
        o.push('e');
        if !e.starts_with(['-', '+']) {
            o.push('+');
        }
        o.push_str(e);
    }
    o
}

/// A float for hand-written YAML: scientific notation in the form of [`yaml_float_text`]
/// (`5.0e-1`, `1.5e+2`), shortest round-trip digits; `.inf`, `-.inf`, `.nan` if not finite.
pub fn yaml_sci(x: f64) -> String {
    if x.is_nan() {
        ".nan".into()
    } else if x.is_infinite() {
        if x > 0.0 { ".inf" } else { "-.inf" }.into()
    } else {
        yaml_float_text(&format!("{x:e}"))
    }
}

/// A duration in seconds as `1 h 02 min`, `3 min 20 s`, `12 s`; `?` if not finite.
pub fn duration(s: f64) -> String {
    if !s.is_finite() {
        return "?".into();
    }
    let t = s.round() as u64;
    if t >= 3600 {
        format!("{} h {:02} min", t / 3600, (t % 3600) / 60)
    } else if t >= 60 {
        format!("{} min {:02} s", t / 60, t % 60)
    } else {
        format!("{t} s")
    }
}

#[cfg(test)]
mod yaml_tests {
    use super::*;

    #[test]
    fn yaml_floats_have_a_dot_and_a_signed_exponent() {
        for (t, want) in [
            ("1e0", "1.0e+0"),
            ("2.57e2", "2.57e+2"),
            ("-1e-7", "-1.0e-7"),
            ("1.5e16", "1.5e+16"),
            ("257", "257.0"),
            ("0.5", "0.5"),
            ("-3.0", "-3.0"),
            ("1.", "1.0"),
            ("nan", "nan"),
        ] {
            assert_eq!(yaml_float_text(t), want, "{t}");
        }
        for x in [
            1.0,
            257.0,
            0.1,
            -2.661082623326383e-7,
            1e300,
            5e-324,
            f64::MAX,
        ] {
            let s = yaml_sci(x);
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{s}");
            assert!(
                s.contains('.') && (s.contains("e+") || s.contains("e-")),
                "{s}"
            );
        }
        assert_eq!(yaml_sci(f64::NEG_INFINITY), "-.inf");
    }
}

/// Longest text quoted from an input in a message, in characters ([`quoted`]).
pub const MAX_QUOTED_CHARS: usize = 60;

/// Longest message of an input error, in characters ([`bounded`]).
pub const MAX_MESSAGE_CHARS: usize = 2000;

/// `s` quoted (Rust string syntax: control characters escaped), cut to its first
/// [`MAX_QUOTED_CHARS`] characters with the total count when longer:
/// `"aaaa..." (470000 characters)`.
pub fn quoted(s: &str) -> String {
    let n = s.chars().count();
    if n <= MAX_QUOTED_CHARS {
        return format!("{s:?}");
    }
    let head: String = s.chars().take(MAX_QUOTED_CHARS).collect();
    format!("{head:?}... ({n} characters)")
}

/// `m` cut to [`MAX_MESSAGE_CHARS`] characters (its head and tail, with what was left out
/// counted): a message never repeats a whole large file.
pub fn bounded(m: &str) -> std::borrow::Cow<'_, str> {
    let n = m.chars().count();
    if n <= MAX_MESSAGE_CHARS {
        return std::borrow::Cow::Borrowed(m);
    }
    let tail = MAX_MESSAGE_CHARS / 4;
    let head: String = m.chars().take(MAX_MESSAGE_CHARS - tail).collect();
    let end: String = m.chars().skip(n - tail).collect();
    let left_out = n - MAX_MESSAGE_CHARS;
    std::borrow::Cow::Owned(format!(
        "{head} [... {left_out} characters left out ...] {end}"
    ))
}

#[cfg(test)]
mod bound_tests {
    use super::*;

    #[test]
    fn quoted_and_bounded_texts_stay_short() {
        assert_eq!(quoted("ab"), "\"ab\"");
        assert_eq!(quoted("a\0b"), "\"a\\0b\"");
        let long = "x".repeat(470_000);
        let q = quoted(&long);
        assert!(q.len() < 100 && q.ends_with("(470000 characters)"), "{q}");
        assert_eq!(bounded("short"), "short");
        let b = bounded(&long);
        assert!(b.chars().count() < MAX_MESSAGE_CHARS + 60, "{}", b.len());
        assert!(b.contains("[... 468000 characters left out ...]"));
    }
}
