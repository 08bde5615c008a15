//! The QR code as drawn: `qr_widget`'s painted shapes are rasterised and decoded with `rqrr`
//! (an independent decoder), and give the link back: a short link, and the longest link a QR
//! code holds. Black on white with the quiet zone in both themes.

#![allow(clippy::unwrap_used)]
use egui::epaint::{ClippedShape, Shape};
use egui::{Color32, Context, Pos2, RawInput, Rect, Vec2};
mod common;
use egui_kittest::kittest::Queryable as _;
use smclab_app::qr::QrMatrix;
use smclab_app::session::Session;
use smclab_app::ui::qr_window::qr_widget;
use smclab_app::TunerApp;

const SIDE: usize = 900;

/// One frame with only `qr_widget(text, size)` in a central panel; its rectangle and shapes.
fn draw(text: &str, size: f32, dark: bool) -> (Rect, Vec<ClippedShape>) {
    let ctx = Context::default();
    ctx.set_theme(if dark {
        egui::Theme::Dark
    } else {
        egui::Theme::Light
    });
    let input = RawInput {
        screen_rect: Some(Rect::from_min_size(Pos2::ZERO, Vec2::splat(SIDE as f32))),
        ..Default::default()
    };
    let mut rect = Rect::NOTHING;
    let mut out = ctx.run_ui(input, |ui| {
        egui::CentralPanel::default().show(ui, |ui| {
            rect = qr_widget(ui, text, size).rect;
        });
    });
    // Nothing uploads the font texture here.
    out.textures_delta.clear();
    (rect, out.shapes)
}

/// Paints the filled rectangles of `shapes` (in order) into a grey image of SIDE² pixels
/// (1 point = 1 pixel): what a renderer draws of the widget, which paints nothing else.
fn raster(shapes: &[ClippedShape]) -> Vec<u8> {
    let square = Rect::from_min_size(Pos2::ZERO, Vec2::splat(SIDE as f32));
    raster_region(shapes, square)
}

/// The filled rectangles of `shapes` (in order) within `region` (1 point = 1 pixel), into a
/// grey image of `region`'s size: the region's pixels as a renderer paints them, text aside.
fn raster_region(shapes: &[ClippedShape], region: Rect) -> Vec<u8> {
    let (w, h) = (region.width() as usize, region.height() as usize);
    fn paint(s: &Shape, clip: Rect, region: Rect, w: usize, px: &mut [u8], rects: &mut usize) {
        match s {
            Shape::Vec(v) => v.iter().for_each(|s| paint(s, clip, region, w, px, rects)),
            Shape::Rect(r) if r.fill != Color32::TRANSPARENT => {
                let area = r.rect.intersect(clip).intersect(region);
                if !area.is_positive() {
                    return;
                }
                *rects += 1;
                let r8 = r.fill.to_array();
                let luma =
                    ((r8[0] as u32 * 299 + r8[1] as u32 * 587 + r8[2] as u32 * 114) / 1000) as u8;
                let area = area.translate(-region.min.to_vec2());
                let h = px.len() / w;
                for y in area.min.y.round() as usize..(area.max.y.round() as usize).min(h) {
                    for x in area.min.x.round() as usize..(area.max.x.round() as usize).min(w) {
                        px[y * w + x] = luma;
                    }
                }
            }
            _ => {}
        }
    }
    let mut px = vec![128u8; w * h];
    let mut rects = 0;
    for c in shapes {
        paint(&c.shape, c.clip_rect, region, w, &mut px, &mut rects);
    }
    assert!(rects > 20, "the widget paints rectangles ({rects})");
    px
}

fn decode(px: &[u8]) -> Vec<String> {
    decode_image(px, SIDE, SIDE)
}

fn decode_image(px: &[u8], w: usize, h: usize) -> Vec<String> {
    let mut img = rqrr::PreparedImage::prepare_from_greyscale(w, h, |x, y| px[y * w + x]);
    img.detect_grids()
        .iter()
        .map(|g| g.decode().map(|(_, text)| text).unwrap())
        .collect()
}

fn round_trip(link: &str, size: f32) {
    for dark in [true, false] {
        let (rect, shapes) = draw(link, size, dark);
        assert!(
            rect.width() <= size + 0.01 && rect.width() > size * 0.8,
            "{rect:?} for {size}"
        );
        let px = raster(&shapes);
        // Quiet zone white and the top-left finder's corner black, whatever the theme.
        let at = |p: Pos2| px[p.y as usize * SIDE + p.x as usize];
        assert_eq!(
            at(rect.min + Vec2::splat(1.0)),
            255,
            "quiet zone (dark theme: {dark})"
        );
        let module = rect.width() / (QrMatrix::new(link).unwrap().width() + 8) as f32;
        assert_eq!(
            at(rect.min + Vec2::splat(module * 4.5)),
            0,
            "finder pattern (dark theme: {dark})"
        );
        assert_eq!(decode(&px), vec![link.to_string()], "dark theme: {dark}");
    }
}

#[test]
fn a_short_link_decodes_from_the_drawn_code() {
    round_trip(
        "http://127.0.0.1:8080/smclab/#v=1&preset=chattering&smc.sigma=30",
        300.0,
    );
}

/// A link of `n` bytes in the share link's alphabet.
fn link_of(n: usize) -> String {
    let mut s = String::from("https://host.example/smclab/#v=1&preset=paper");
    let mut i = 0;
    while s.len() < n {
        s.push_str(&format!("&ftsmc.sigma1={}.{}", 30 + i % 50, i));
        i += 1;
    }
    s.truncate(n);
    s
}

#[test]
fn the_longest_link_a_qr_code_holds_decodes_and_one_byte_more_is_refused() {
    // The longest link that encodes (by bisection), whatever the encoder's segment choice.
    let (mut lo, mut hi) = (100, 8000);
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if QrMatrix::new(&link_of(mid)).is_ok() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    assert!(
        lo >= 2331,
        "a QR code holds at least 2331 bytes at level M ({lo})"
    );
    let longest = link_of(lo);
    let m = QrMatrix::new(&longest).unwrap();
    assert_eq!(m.width(), 177, "version 40");
    round_trip(&longest, 3.0 * 185.0);
    let e = QrMatrix::new(&link_of(lo + 1)).unwrap_err();
    assert!(
        e.starts_with("no QR code for this link") && e.contains(&format!("{} bytes", lo + 1)),
        "{e}"
    );
}

#[test]
fn a_link_too_long_shows_why_instead_of_a_code() {
    let (_, shapes) = draw(&link_of(6000), 300.0, true);
    let text: Vec<String> = shapes
        .iter()
        .filter_map(|c| match &c.shape {
            Shape::Text(t) => Some(t.galley.text().to_string()),
            _ => None,
        })
        .collect();
    assert!(
        text.iter()
            .any(|t| t.contains("no QR code for this link") && t.contains("6000 bytes")),
        "{text:?}"
    );
}

#[test]
fn the_share_window_encodes_the_link_with_its_view_as_copy_link_gives_it() {
    // A link with view keys: the code in "Share to the room" carries them, as the address bar
    // and Copy link do (it carried only the scenario).
    let fragment = "v=1&preset=chattering&t_end=1&view.focus=tau&view.log_e=1";
    let (mut session, scn) =
        Session::startup(Box::new(smclab_app::storage::Memory::default()), fragment);
    session.set_browser(true);
    let mut h = common::harness_for(TunerApp::with_session(scn, session, "test".into()));
    common::settle(&mut h);
    h.get_by_label("QR").click();
    for _ in 0..4 {
        h.step(); // the click, then the new window's sizing pass
    }
    let link = h.state().hook().work.link.clone();
    assert!(
        link.contains("#v=1&preset=chattering&t_end=1&")
            && link.contains("view.focus=tau")
            && link.contains("view.log_e=1"),
        "{link}"
    );
    let r = h.state().hook().widgets["qr_code"];
    let z = h.ctx.zoom_factor();
    let region = Rect::from_min_size(Pos2::new(r[0], r[1]) / z, Vec2::new(r[2], r[3]) / z)
        .expand(8.0)
        .round();
    let px = raster_region(&h.output().shapes, region);
    let (w, hgt) = (region.width() as usize, region.height() as usize);
    assert_eq!(decode_image(&px, w, hgt), vec![link]);
}
