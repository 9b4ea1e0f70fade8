//! Numbers in messages: as written for ordinary magnitudes, in scientific notation for extreme ones, so
//! an error about `1e300` does not print three hundred digits.

/// `v` as a person would write it: `0.5`, `155`, `4294967295`, `1e300`, `4.367e6`, `1e-9`, `NaN`,
/// `inf`; whole numbers below 1e10 (counts) are exact, other extreme magnitudes keep four significant
/// digits.
pub fn shown(v: f64) -> String {
    let a = v.abs();
    let whole = a < 1e10 && v.fract() == 0.0;
    if v.is_finite() && a != 0.0 && !whole && !(1e-4..1e6).contains(&a) {
        let text = format!("{v:.3e}");
        match text.split_once('e') {
            Some((mantissa, exp)) if mantissa.contains('.') => {
                format!(
                    "{}e{exp}",
                    mantissa.trim_end_matches('0').trim_end_matches('.')
                )
            }
            _ => text,
        }
    } else {
        format!("{v}")
    }
}

#[cfg(test)]
mod tests {
    use super::shown;

    #[test]
    fn extreme_values_are_short_and_ordinary_ones_unchanged() {
        assert_eq!(shown(1e300), "1e300");
        assert_eq!(shown(-1e-9), "-1e-9");
        assert_eq!(shown(4.367460671016658e6), "4.367e6");
        assert_eq!(shown(4294967295.0), "4294967295");
        assert_eq!(shown(0.5), "0.5");
        assert_eq!(shown(155.0), "155");
        assert_eq!(shown(0.0), "0");
        assert_eq!(shown(f64::NAN), "NaN");
        assert_eq!(shown(f64::INFINITY), "inf");
    }
}
