//! The math font (`assets/fonts/`, `fonts.rs`): the presets window draws the preset texts with
//! their combining marks (M̂, θ̇, θ̈) on their letters, where egui's built-in font drops them.

use egui::{FontFamily, FontId};
use smclab_app::fonts;

fn ctx() -> egui::Context {
    let ctx = egui::Context::default();
    ctx.set_fonts(fonts::definitions());
    let mut out = ctx.run_ui(egui::RawInput::default(), |_| {});
    out.textures_delta.clear();
    ctx
}

/// The glyphs drawn for `text` (those with a bitmap): their x ranges in points.
fn drawn(ctx: &egui::Context, text: &str, family: FontFamily) -> Vec<(f32, f32)> {
    let galley = ctx.fonts_mut(|f| {
        f.layout_no_wrap(
            text.to_string(),
            FontId::new(16.0, family),
            egui::Color32::WHITE,
        )
    });
    galley
        .rows
        .iter()
        .flat_map(|r| r.glyphs.iter())
        .filter(|g| g.uv_rect.size.x > 0.0)
        .map(|g| {
            let x = g.pos.x + g.uv_rect.offset.x;
            (x, x + g.uv_rect.size.x)
        })
        .collect()
}

#[test]
fn combining_marks_sit_on_their_letter_in_the_math_font() {
    let ctx = ctx();
    // Where Unicode has the letter with its mark precomposed (Ĝ, ė), the shaper draws that.
    let cases = [
        ("M\u{302}", None),
        ("Q\u{302}", None),
        ("θ\u{307}", None),
        ("θ\u{308}", None),
        ("G\u{302}", Some("\u{11C}")),
        ("e\u{307}", Some("\u{117}")),
    ];
    for (text, precomposed) in cases {
        let g = drawn(&ctx, text, fonts::math());
        if let Some(one) = precomposed {
            assert_eq!(
                g,
                drawn(&ctx, one, fonts::math()),
                "{text:?} drawn as {one}"
            );
        } else {
            assert_eq!(
                g.len(),
                2,
                "{text:?}: the letter and its mark are drawn: {g:?}"
            );
            let (base, mark) = (g[0], g[1]);
            assert!(
                mark.0 >= base.0 - 0.5 && mark.1 <= base.1 + 0.5,
                "{text:?}: the mark {mark:?} lies over its letter {base:?}"
            );
        }
        // Egui's built-in font has no combining marks: the reason for the math font.
        assert_eq!(
            drawn(&ctx, text, FontFamily::Proportional).len(),
            1,
            "{text:?} in the built-in font"
        );
    }
}

#[test]
fn preset_texts_have_every_glyph_in_the_math_font() {
    let ctx = ctx();
    let font = FontId::new(14.0, fonts::math());
    let mut missing: Vec<char> = ctx.fonts_mut(|f| {
        smclab_core::presets::all()
            .iter()
            .flat_map(|p| p.title.chars().chain(p.description.chars()))
            .filter(|&c| !f.has_glyph(&font, c))
            .collect()
    });
    missing.sort_unstable();
    missing.dedup();
    assert!(
        missing.is_empty(),
        "missing from the math font: {missing:?}"
    );
}
