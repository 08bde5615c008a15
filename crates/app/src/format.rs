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

/// A number with 3 significant digits (scientific form when very small or large).
pub fn fmt_sig(x: f64) -> String {
    if !x.is_finite() {
        return "—".into();
    }
    let a = x.abs();
    if a == 0.0 {
        return "0".into();
    }
    if !(1e-3..1e5).contains(&a) {
        return format!("{x:.2e}");
    }
    let decimals = (2 - a.log10().floor() as i32).max(0) as usize;
    format!("{x:.decimals$}")
}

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
    fn drawable_text() {
        assert_eq!(drawable("θ\u{307}(0)"), "θ'(0)");
        assert_eq!(drawable("e\u{307}"), "\u{117}");
        assert_eq!(drawable("ϖ⁻¹"), "varpi ^-1");
    }
}
