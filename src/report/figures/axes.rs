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
}
