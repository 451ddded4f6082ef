//! Axis ranges and tick labels: fixed, locale-free number formats, so the same design
//! gives the same bytes.

/// A decade tick 10^k as "0.01", "0.1", "1", "10", "100", "1000", "1e4"...
pub(super) fn decade_label(v: f64) -> String {
    if !(v.is_finite() && v > 0.0) {
        return String::new();
    }
    let k = v.log10().round() as i32;
    let mant = v / 10f64.powi(k);
    if (mant - 1.0).abs() > 1e-6 {
        // a light key point between decades
        return tick_label(v);
    }
    match k {
        -3..=-1 => format!("{:.*}", (-k) as usize, 10f64.powi(k)),
        0..=3 => format!("{}", 10i64.pow(k as u32)),
        _ => format!("1e{k}"),
    }
}

/// The ticks of a logarithmic axis over [lo, hi]: 1-9 times each power of ten within it,
/// each once (plotters' own key points of a log axis give a decade's end twice).
pub(super) fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let (k0, k1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    (k0..=k1)
        .flat_map(|k| (1..=9).map(move |m| f64::from(m) * 10f64.powi(k)))
        .filter(|f| (lo..=hi).contains(f))
        .collect()
}

/// The tick labels of a logarithmic axis over [lo, hi], one format for all its ticks:
/// plain decimals ("0.001" ... "10000") when every decade of the axis lies within
/// 1e-3 ..= 1e4, else powers of ten for all ("10⁻⁵", "10⁻⁴", ... "10²"), so that an
/// axis never mixes "0.001" with "1e-4". A key point between decades keeps its linear
/// label ([`tick_label`]).
pub(super) fn log_axis_labels(lo: f64, hi: f64) -> impl Fn(&f64) -> String {
    let k_lo = (lo * (1.0 - 1e-6)).log10().ceil() as i32;
    let k_hi = (hi * (1.0 + 1e-6)).log10().floor() as i32;
    let powers = k_lo < -3 || k_hi > 4;
    move |v: &f64| {
        let v = *v;
        if !(v.is_finite() && v > 0.0) {
            return String::new();
        }
        let k = v.log10().round() as i32;
        if (v / 10f64.powi(k) - 1.0).abs() > 1e-6 {
            return tick_label(v);
        }
        if powers {
            power_of_ten(k)
        } else if k < 0 {
            format!("{:.*}", (-k) as usize, 10f64.powi(k))
        } else {
            format!("{}", 10i64.pow(k as u32))
        }
    }
}

/// "10" with the exponent `k` in superscript digits.
fn power_of_ten(k: i32) -> String {
    const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut s = String::from("10");
    if k < 0 {
        s.push('⁻');
    }
    for d in k.unsigned_abs().to_string().bytes() {
        s.push(SUP[(d - b'0') as usize]);
    }
    s
}

/// A linear tick: up to 3 significant decimals, no trailing zeros, never "-0".
pub(super) fn tick_label(v: f64) -> String {
    if !v.is_finite() {
        return String::new();
    }
    let a = v.abs();
    let s = if a == 0.0 || a >= 100.0 {
        format!("{v:.0}")
    } else if a >= 10.0 {
        format!("{v:.1}")
    } else if a >= 1.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.3}")
    };
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

/// `x` rounded down to a multiple of `step` (axis bounds).
pub(super) fn floor_to(x: f64, step: f64) -> f64 {
    (x / step).floor() * step
}

/// `x` rounded up to a multiple of `step` (axis bounds).
pub(super) fn ceil_to(x: f64, step: f64) -> f64 {
    (x / step).ceil() * step
}

/// Smallest and largest finite value, (inf, -inf) when there is none.
pub(super) fn finite_extent(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for y in values.filter(|x| x.is_finite()) {
        lo = lo.min(y);
        hi = hi.max(y);
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels() {
        assert_eq!(decade_label(0.1), "0.1");
        assert_eq!(decade_label(1.0000000001), "1");
        assert_eq!(decade_label(1000.0), "1000");
        assert_eq!(decade_label(1e5), "1e5");
        assert_eq!(tick_label(-0.0001), "0");
        assert_eq!(tick_label(12.5), "12.5");
        assert_eq!(tick_label(20.0), "20");
    }

    /// One format per axis: decimals within 1e-3..1e4, powers of ten for every tick of
    /// an axis reaching past them.
    #[test]
    fn log_axis_labels_use_one_format_per_axis() {
        let f = log_axis_labels(0.1 * (1.0 - 1e-9), 1e4 * (1.0 + 1e-9));
        let got: Vec<String> = [0.1, 1.0, 10.0, 1e4].iter().map(&f).collect();
        assert_eq!(got, ["0.1", "1", "10", "10000"]);
        let f = log_axis_labels(1e-5, 100.0);
        let got: Vec<String> = [1e-5, 1e-3, 1.0, 10.0, 100.0].iter().map(&f).collect();
        assert_eq!(got, ["10⁻⁵", "10⁻³", "10⁰", "10¹", "10²"]);
        assert_eq!(f(&20.0), "20");
        let f = log_axis_labels(1.0, 1e5);
        assert_eq!(f(&1e5), "10⁵");
    }
}
