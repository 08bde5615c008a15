//! Text for the screen: core text made drawable with egui's built-in fonts, and numbers with a
//! few significant digits. Used by every panel (a leaf module: it uses nothing of the crate).

/// Text from the core made drawable with egui's built-in fonts (no combining dot, no ϖ/ϕ
/// glyphs there): θ̇ → θ', θ̈ → θ'', M̂ → M^, ė → ė (precomposed), ϕ → φ, ϖ → varpi,
/// ⁻¹ → ^-1, arrows spelled.
pub fn drawable(s: &str) -> String {
    s.replace("θ\u{307}", "θ'")
        .replace("e\u{307}", "\u{117}")
        .replace('\u{307}', "'")
        .replace('\u{308}', "''")
        .replace('\u{302}', "^")
        .replace('ϕ', "φ")
        .replace('ϖ', "varpi ")
        .replace("⁻¹", "^-1")
        .replace('⁻', "^-")
        .replace('→', "->")
        .replace('←', "<-")
}

/// Three numbers, or one when they agree.
pub fn fmt_j3(v: &[f64; 3]) -> String {
    if v[0] == v[1] && v[1] == v[2] {
        fmt_sig(v[0])
    } else {
        format!("{}, {}, {}", fmt_sig(v[0]), fmt_sig(v[1]), fmt_sig(v[2]))
    }
}

/// A number with 3 significant digits (scientific form when very small or large): the
/// notation chosen for this value alone (`fmt_sig_as` for numbers shown together).
pub fn fmt_sig(x: f64) -> String {
    fmt_sig_as(x, (1e-3..1e5).contains(&x.abs()))
}

/// Whether the labels of an axis from `lo` to `hi` are written in plain digits: where every
/// magnitude on it lies within [10⁻³, 10⁶) (on a linear axis, which may cross 0, its largest
/// magnitude); else [`fmt_sig_as`] writes them all in scientific form. One notation per axis:
/// a value-by-value choice mixed them ("10.0, 215, 4642, 1.00e5").
pub fn plain_axis(lo: f64, hi: f64, log: bool) -> bool {
    let (a, b) = (lo.abs().min(hi.abs()), lo.abs().max(hi.abs()));
    (if log { a } else { b }) >= 1e-3 && b < 1e6
}

/// x with 3 significant digits, in plain digits (`plain`; a number of 1000 or more keeps all its
/// integer digits: "62349") or in scientific form ("2.60e6").
pub fn fmt_sig_as(x: f64, plain: bool) -> String {
    if !x.is_finite() {
        return "—".into();
    }
    if x == 0.0 {
        return "0".into();
    }
    if !plain {
        return format!("{x:.2e}");
    }
    // The exponent of |x| rounded to 3 significant digits (0.09999… is 0.100, not 0.1000).
    let a = x.abs();
    let mut e = a.log10().floor() as i32;
    if (a / 10f64.powi(e) * 100.0).round() >= 1000.0 {
        e += 1;
    }
    let decimals = (2 - e).max(0) as usize;
    format!("{x:.decimals$}")
}

/// [`fmt_sig_as`] for an axis' label: a scientific mantissa without its trailing zeros ("2e5",
/// "4.64e3"; a column of a table keeps them, so that its digits line up).
pub fn fmt_tick_as(x: f64, plain: bool) -> String {
    let s = fmt_sig_as(x, plain);
    match s.split_once('e') {
        Some((m, e)) if m.contains('.') => {
            format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.'))
        }
        _ => s,
    }
}

/// Numbers shown side by side (a table's row) in one notation ([`plain_axis`] over their
/// nonzero magnitudes): `fmt_sig` value by value put "2.16e5" beside "62349", which reads as
/// the larger at a glance.
pub fn fmt_sig_row<const N: usize>(v: [f64; N]) -> [String; N] {
    let mags = v
        .iter()
        .map(|x| x.abs())
        .filter(|a| a.is_finite() && *a > 0.0);
    let (lo, hi) = mags.fold((f64::INFINITY, 0.0f64), |(l, h), a| (l.min(a), h.max(a)));
    let plain = lo > hi || plain_axis(lo, hi, true);
    v.map(|x| fmt_sig_as(x, plain))
}

/// What a gain's text entry shows while it is not being edited: `full`, the value in the
/// syntax of links (`Scenario::get`), with each number of more than [`ENTRY_DIGITS`]
/// significant digits rounded to them, and then marked "≈". A gain loaded from a map's cell on
/// a log axis is such a number (51.79474679231213), whose seventeen digits the entry would cut
/// at its edge. The value itself is not rounded: the entry holds `full` while it is edited
/// (`ui/gain_entry.rs`), and a link or an export carries every digit.
pub fn entry_text(full: &str) -> String {
    entry_text_digits(full, ENTRY_DIGITS)
}

/// [`entry_text`] with `digits` significant digits (at least one): a narrow row shows fewer.
pub fn entry_text_digits(full: &str, digits: usize) -> String {
    let digits = digits.max(1);
    let mut rounded = false;
    let parts: Vec<String> = full
        .split(',')
        .map(|part| match part.parse::<f64>() {
            Ok(x) if x.is_finite() => {
                let short = smclab_core::value::fmt_num(
                    format!("{x:.*e}", digits - 1).parse().unwrap_or(x),
                );
                if short.parse::<f64>() == Ok(x) {
                    part.to_string()
                } else {
                    rounded = true;
                    short
                }
            }
            _ => part.to_string(),
        })
        .collect();
    if rounded {
        format!("≈{}", parts.join(","))
    } else {
        full.to_string()
    }
}

/// The significant digits of [`entry_text`].
pub const ENTRY_DIGITS: usize = 6;

/// A size for messages: `2.0 kB`, `1.5 MB`.
pub fn human_bytes(n: usize) -> String {
    if n >= 1 << 20 {
        format!("{:.1} MB", n as f64 / (1u64 << 20) as f64)
    } else if n >= 1 << 10 {
        format!("{:.1} kB", n as f64 / 1024.0)
    } else {
        format!("{n} B")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits() {
        assert_eq!(fmt_sig(0.0077864), "0.00779");
        assert_eq!(fmt_sig(0.011943), "0.0119");
        assert_eq!(fmt_sig(183.42), "183");
        assert_eq!(fmt_sig(2.5), "2.50");
        assert_eq!(fmt_sig(3.2e-7), "3.20e-7");
        assert_eq!(fmt_sig(f64::NAN), "—");
        assert_eq!(fmt_j3(&[1.0, 1.0, 1.0]), "1.00");
        assert_eq!(fmt_j3(&[1.0, 2.0, 3.0]), "1.00, 2.00, 3.00");
        assert_eq!(human_bytes(2048), "2.0 kB");
    }

    #[test]
    fn a_long_value_is_shown_rounded_and_marked() {
        assert_eq!(entry_text("51.79474679231213"), "≈51.7947");
        assert_eq!(entry_text("0.27549999999999997"), "≈0.2755");
        assert_eq!(entry_text("1.2345678e-7"), "≈1.23457e-7");
        assert_eq!(entry_text("0.1,51.79474679231213,-3"), "≈0.1,51.7947,-3");
        // Values of six digits or fewer, and text that is not a number, are shown as they are.
        for full in [
            "40",
            "0.6",
            "1.25e-5",
            "123456",
            "0.1,0.2,0.3",
            "ode3",
            "smc,ftsmc",
            "",
        ] {
            assert_eq!(entry_text(full), full);
        }
        // Fewer digits for a narrow row.
        let omega = "0.5235987755982988,0.5235987755982988,0.6283185307179586";
        assert_eq!(entry_text(omega), "≈0.523599,0.523599,0.628319");
        assert_eq!(entry_text_digits(omega, 4), "≈0.5236,0.5236,0.6283");
        assert_eq!(entry_text_digits("0.6,47", 1), "≈0.6,50");
    }

    #[test]
    fn drawable_text() {
        assert_eq!(drawable("θ\u{307}(0)"), "θ'(0)");
        assert_eq!(drawable("e\u{307}"), "\u{117}");
        assert_eq!(drawable("ϖ⁻¹"), "varpi ^-1");
    }

    #[test]
    fn an_axis_notation_for_all_its_values() {
        assert!(plain_axis(10.0, 1e5, true) && plain_axis(1e-3, 999_999.0, true));
        assert!(!plain_axis(1e-4, 1.0, true) && !plain_axis(10.0, 1e6, true));
        assert!(plain_axis(-0.5, 0.5, false) && !plain_axis(0.0, 1e-4, false));
        let plain: Vec<String> = [10.0, 215.443, 4641.59, 1e5]
            .iter()
            .map(|&x| fmt_sig_as(x, true))
            .collect();
        assert_eq!(plain, ["10.0", "215", "4642", "100000"]);
        assert_eq!(fmt_sig_as(0.099_999_9, true), "0.100");
        assert_eq!(fmt_sig_as(-0.0850, true), "-0.0850");
        let sci: Vec<String> = [1e-5, 2.154e-4, 0.5, 2e6, -1.5e7]
            .iter()
            .map(|&x| fmt_tick_as(x, false))
            .collect();
        assert_eq!(sci, ["1e-5", "2.15e-4", "5e-1", "2e6", "-1.5e7"]);
        assert_eq!(fmt_sig_as(2.6e6, false), "2.60e6");
        assert_eq!(fmt_tick_as(100000.0, true), "100000");
        assert_eq!(fmt_tick_as(0.0, false), "0");
        assert_eq!(fmt_sig_as(f64::INFINITY, true), "—");
    }

    #[test]
    fn a_row_of_numbers_shares_one_notation() {
        assert_eq!(
            fmt_sig_row([215_987.4, 472_831.0, 62_349.2]),
            ["215987", "472831", "62349"]
        );
        assert_eq!(
            fmt_sig_row([2.6e6, 4.7e5, 62_349.0]),
            ["2.60e6", "4.70e5", "6.23e4"]
        );
        assert_eq!(
            fmt_sig_row([0.0441, 0.0, 3e-4]),
            ["4.41e-2", "0", "3.00e-4"]
        );
        assert_eq!(
            fmt_sig_row([0.0441, 0.0, 0.0297]),
            ["0.0441", "0", "0.0297"]
        );
        assert_eq!(fmt_sig_row([0.0, f64::NAN, 0.0]), ["0", "—", "0"]);
    }
}
