//! Native checks of the layouts at the browser layout test's screen sizes
//! (`tests/e2e/layout.test.mjs` checks the same in the browser): in *Present* every figure is
//! whole on screen and its axis text larger, the top bar is one row, no number of Table 2 is
//! clipped at any layout (read from the painted text itself, italics included), and no text of
//! the gain panel is cut at its edge.

mod common;
use common::settle;
use egui::{Pos2, Rect, Shape};
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use egui_kittest::Harness;
use smclab_app::TunerApp;
use smclab_core::Scenario;

const FIGURES: [&str; 5] = ["theta", "e", "de", "tau", "s"];
const TOP: [&str; 12] = [
    "title",
    "play",
    "step_back",
    "step_forward",
    "speed",
    "scrubber",
    "progress",
    "gains_toggle",
    "metrics_toggle",
    "theme",
    "presentation",
    "help_open",
];

/// The app at `w`×`h` CSS pixels on a 5 s paper run (as the browser test), in *Present* mode
/// or not, once its runs and its layout have settled.
fn app(w: f32, h: f32, present: bool) -> Harness<'static, TunerApp> {
    let mut scn = Scenario::paper();
    scn.t_end = 5.0;
    let app = TunerApp::with_scenario(scn, "test".into());
    let mut hs = Harness::builder()
        .with_size(egui::vec2(w, h))
        .build_ui_state(|ui, app: &mut TunerApp| app.frame_ui(ui), app);
    settle(&mut hs);
    if present {
        hs.get_by_label("Present").click();
    }
    // The zoom applies from the next frame, widths measured in one frame from the next.
    for _ in 0..8 {
        hs.step();
    }
    hs
}

fn rect(h: &Harness<'static, TunerApp>, name: &str) -> [f32; 4] {
    *h.state()
        .hook()
        .widgets
        .get(name)
        .unwrap_or_else(|| panic!("{name} on screen"))
}

/// `r` lies inside `outer` (both `[x, y, w, h]`), to a pixel.
fn within(r: [f32; 4], outer: [f32; 4]) -> bool {
    r[0] >= outer[0] - 1.0
        && r[1] >= outer[1] - 1.0
        && r[0] + r[2] <= outer[0] + outer[2] + 1.0
        && r[1] + r[3] <= outer[1] + outer[3] + 1.0
}

#[test]
fn present_shows_every_figure_whole_on_screen() {
    for (w, hgt) in [(1920.0, 1080.0), (1280.0, 720.0), (1024.0, 768.0)] {
        for joints in [
            [true, false, false],
            [true, true, false],
            [true, true, true],
        ] {
            let mut h = app(w, hgt, true);
            h.state_mut().plots.joints = joints;
            for _ in 0..6 {
                h.step();
            }
            let n = joints.iter().filter(|&&j| j).count();
            let screen = [0.0, 0.0, w, hgt];
            let plots = rect(&h, "plots");
            for f in FIGURES {
                let b = rect(&h, &format!("plot_box:{f}"));
                let what = format!("{w}×{hgt} Present, {n} joint(s): plot_box:{f} {b:?}");
                assert!(within(b, screen), "{what} inside the screen");
                assert!(within(b, plots), "{what} inside the plots area {plots:?}");
                for j in (1..=3).filter(|j| joints[j - 1]) {
                    // Room for three labelled y ticks in the larger text.
                    let p = rect(&h, &format!("plot:{f}:{j}"));
                    assert!(p[3] >= 48.0, "{what}: joint {j}'s plot is {} px high", p[3]);
                    assert!(within(p, b), "{what}: joint {j}'s plot {p:?} in its box");
                }
            }
        }
    }
}

#[test]
fn the_top_bar_is_one_row_on_wide_screens() {
    for (w, hgt, present) in [
        (1920.0, 1080.0, true),
        (1280.0, 720.0, false),
        (1280.0, 720.0, true),
        (1024.0, 768.0, false),
    ] {
        let h = app(w, hgt, present);
        // The strip under it is one row too (copy link … import, the video and ? buttons).
        let strip = [
            "copy_link",
            "presets_open",
            "lessons_open",
            "export_csv",
            "export_png",
            "record",
            "import",
        ];
        let rs: Vec<[f32; 4]> = strip.iter().map(|n| rect(&h, n)).collect();
        let low = rs.iter().map(|r| r[1]).fold(f32::MIN, f32::max);
        let high = rs.iter().map(|r| r[1] + r[3]).fold(f32::MAX, f32::min);
        assert!(
            low < high,
            "{w}×{hgt} present={present}: the strip wraps: {:?}",
            strip.iter().zip(&rs).collect::<Vec<_>>()
        );
        let rects: Vec<[f32; 4]> = TOP.iter().map(|n| rect(&h, n)).collect();
        let lowest_top = rects.iter().map(|r| r[1]).fold(f32::MIN, f32::max);
        let highest_bottom = rects.iter().map(|r| r[1] + r[3]).fold(f32::MAX, f32::min);
        assert!(
            lowest_top < highest_bottom,
            "{w}×{hgt} present={present}: the top bar wraps: {:?}",
            TOP.iter().zip(&rects).collect::<Vec<_>>()
        );
        for (n, r) in TOP.iter().zip(&rects) {
            assert!(within(*r, [0.0, 0.0, w, hgt]), "{n} {r:?} inside {w}×{hgt}");
        }
    }
}

/// A text painted in the last frame, in points.
struct Painted {
    text: String,
    size: f32,
    italics: bool,
    /// Where its glyphs are painted (an italic glyph's slant included).
    painted: Rect,
    /// What it is clipped to.
    clip: Rect,
}

/// Every text painted in the last frame.
fn texts(h: &Harness<'static, TunerApp>) -> Vec<Painted> {
    fn walk(shape: &Shape, clip: Rect, out: &mut Vec<Painted>) {
        match shape {
            Shape::Vec(v) => v.iter().for_each(|s| walk(s, clip, out)),
            Shape::Text(t) => {
                let mut painted = Rect::NOTHING;
                for row in &t.galley.rows {
                    let b = row.row.visuals.mesh_bounds;
                    if b.is_positive() {
                        painted = painted.union(b.translate(row.pos.to_vec2() + t.pos.to_vec2()));
                    }
                }
                let format = t.galley.job.sections.first().map(|s| &s.format);
                if painted.is_positive() {
                    out.push(Painted {
                        text: t.galley.text().to_string(),
                        size: format.map_or(0.0, |f| f.font_id.size),
                        italics: format.is_some_and(|f| f.italics),
                        painted,
                        clip,
                    });
                }
            }
            _ => {}
        }
    }
    let mut out = Vec::new();
    for s in &h.output().shapes {
        walk(&s.shape, s.clip_rect, &mut out);
    }
    out
}

/// A hook rectangle (CSS px) in points.
fn points(h: &Harness<'static, TunerApp>, r: [f32; 4]) -> Rect {
    let z = h.ctx.zoom_factor();
    Rect::from_min_size(
        Pos2::new(r[0] / z, r[1] / z),
        egui::vec2(r[2] / z, r[3] / z),
    )
}

#[test]
fn no_number_of_table_2_is_clipped_at_any_layout() {
    for (w, hgt, present) in [
        (1920.0, 1080.0, true),
        (1280.0, 720.0, false),
        (1280.0, 720.0, true),
        (1024.0, 768.0, false),
        // A phone's page scrolls; one tall enough shows the table without scrolling.
        (390.0, 2400.0, false),
    ] {
        let h = app(w, hgt, present);
        let table = points(&h, rect(&h, "metrics"));
        let mut numbers = 0;
        let mut italic_paper = 0;
        for Painted {
            text,
            italics,
            painted,
            clip,
            ..
        } in texts(&h)
        {
            if !table.contains(clip.center()) || !text.chars().any(|c| c.is_ascii_digit()) {
                continue;
            }
            // Rows scrolled under the header are cut at the top or bottom on purpose; no
            // number may lose anything sideways, nor be shortened to "…".
            let what = format!("{w}×{hgt} present={present}: {text:?} painted {painted:?}");
            assert!(!text.contains('…'), "{what}: truncated");
            if clip.y_range().intersection(painted.y_range()).span() <= 0.0 {
                continue;
            }
            assert!(
                painted.left() >= clip.left() - 0.5 && painted.right() <= clip.right() + 0.5,
                "{what} is clipped by {clip:?}"
            );
            numbers += 1;
            italic_paper += italics as usize;
        }
        assert!(
            numbers >= 12,
            "{w}×{hgt}: only {numbers} numbers seen in Table 2"
        );
        assert!(
            italic_paper > 0,
            "{w}×{hgt}: the paper's italic rows on screen"
        );
    }
}

#[test]
fn present_draws_larger_axis_text() {
    // The tick labels and the name of the θ figure's y axis (left of its plot).
    let size = |present: bool| {
        let h = app(1280.0, 720.0, present);
        let p = points(&h, rect(&h, "plot:theta"));
        let axis = Rect::from_min_max(Pos2::new(0.0, p.top()), Pos2::new(p.left(), p.bottom()));
        let sizes: Vec<f32> = texts(&h)
            .into_iter()
            .filter(|t| axis.contains(t.painted.center()))
            .map(|t| t.size)
            .collect();
        assert!(sizes.len() >= 3, "present={present}: y labels {sizes:?}");
        sizes.iter().copied().fold(f32::MAX, f32::min)
    };
    let (normal, present) = (size(false), size(true));
    assert!(
        present >= 1.2 * normal,
        "Present's axis text {present} pt, normal {normal} pt"
    );
}

/// Turns the mouse wheel by `dy` points over `at`, and lets the scroll settle.
fn wheel(h: &mut Harness<'static, TunerApp>, at: egui::Pos2, dy: f32) {
    h.hover_at(at);
    h.event(egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: egui::vec2(0.0, dy),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Wheel,
        modifiers: egui::Modifiers::NONE,
    });
    for _ in 0..4 {
        h.step();
    }
}

/// Scrolls (at `panel`) back to the top.
fn to_top(h: &mut Harness<'static, TunerApp>, panel: egui::Pos2) {
    let mut last = None;
    for _ in 0..20 {
        wheel(h, panel, 1e5);
        let now = Some(painted(h));
        if now == last {
            return;
        }
        last = now;
    }
    panic!("never reached the top");
}

/// Shows the gain panel (a phone shows it from its View menu).
fn show_gains(h: &mut Harness<'static, TunerApp>) {
    if h.state().hook().widgets.contains_key("view_menu") {
        let p = common::widget(h, "view_menu").center();
        common::click_at(h, p);
        h.step();
        let p = common::widget(h, "gains_toggle").center();
        common::click_at(h, p);
        h.step();
        h.key_press(egui::Key::Escape);
        h.step();
    }
}

/// The gain panel's group headers: (label, open).
fn groups(h: &Harness<'static, TunerApp>) -> Vec<(String, bool)> {
    h.query_all_by_role(egui::accesskit::Role::DisclosureTriangle)
        .map(|n| {
            let open = n.accesskit_node().data().is_expanded() == Some(true);
            (n.accesskit_node().label().unwrap_or_default(), open)
        })
        .collect()
}

/// Scrolls to the group `label` (at `panel`) and opens or closes it, then scrolls back to
/// the top.
fn toggle_group(h: &mut Harness<'static, TunerApp>, panel: egui::Pos2, label: &str) {
    let screen = h.ctx.content_rect();
    let mut toggled = false;
    for _ in 0..40 {
        let at = h
            .query_all_by_role(egui::accesskit::Role::DisclosureTriangle)
            .find(|n| n.accesskit_node().label().as_deref() == Some(label))
            .map(|n| n.rect().center())
            .filter(|p| screen.shrink(40.0).contains(*p));
        if let Some(p) = at {
            common::click_at(h, p);
            h.hover_at(panel);
            for _ in 0..6 {
                h.step();
            }
            toggled = true;
            break;
        }
        wheel(h, panel, -0.3 * screen.height());
    }
    assert!(toggled, "group {label:?} reached");
    to_top(h, panel);
}

/// The texts of the last frame painted wider than their clip, sideways (rows scrolled out
/// of view at the top or bottom are not counted), and how many were seen.
fn cut_sideways(h: &Harness<'static, TunerApp>) -> (Vec<String>, usize) {
    let mut seen = 0;
    let mut cut = Vec::new();
    for t in texts(h) {
        if t.clip.y_range().intersection(t.painted.y_range()).span() <= 0.0 {
            continue;
        }
        seen += 1;
        if t.painted.left() < t.clip.left() - 0.5 || t.painted.right() > t.clip.right() + 0.5 {
            cut.push(format!(
                "{:?} painted {:?} clip {:?}",
                t.text, t.painted, t.clip
            ));
        }
    }
    (cut, seen)
}

/// Where the last frame painted its texts (to see that a scroll moved something).
fn painted(h: &Harness<'static, TunerApp>) -> Vec<Rect> {
    texts(h).iter().map(|t| t.painted).collect()
}

/// Scrolls (at `panel`) from the top to the end and returns the texts cut sideways on the
/// way, how many texts were seen and how many scrolls it took.
fn cut_while_scrolling(
    h: &mut Harness<'static, TunerApp>,
    panel: egui::Pos2,
) -> (Vec<String>, usize, usize) {
    let hgt = h.ctx.content_rect().height();
    let (mut cut, mut seen, mut scrolls) = (Vec::new(), 0, 0);
    let mut last = Vec::new();
    while scrolls < 80 {
        let (c, n) = cut_sideways(h);
        cut.extend(c);
        seen += n;
        let now = painted(h);
        if now == last {
            break;
        }
        last = now;
        wheel(h, panel, -0.5 * hgt);
        scrolls += 1;
    }
    (cut, seen, scrolls)
}

#[test]
fn no_text_is_cut_sideways_in_any_group_of_the_gain_panel() {
    // A phone, and the narrowest and the usual wide layouts (whose panel starts at its default
    // width), at the screen's own height (with the scroll bar it brings). Each group that
    // starts closed is opened alone (a row wider than the panel widens it: with every group
    // open, a narrow row would be checked in a wider panel than a user sees), and the panel
    // scrolled from its top to its end (a phone's page scrolls as a whole). Tooltips are
    // checked in tooltips.rs.
    for (w, hgt) in [(390.0, 844.0), (1024.0, 768.0), (1280.0, 720.0)] {
        let mut h = app(w, hgt, false);
        // A still arm and scrubber: what moves is what the scroll moved.
        h.state_mut().playback.playing = false;
        let panel = if w < 600.0 {
            egui::pos2(w / 2.0, hgt / 2.0)
        } else {
            egui::pos2(100.0, hgt / 2.0)
        };
        show_gains(&mut h);
        if w == 1280.0 {
            // Every heading one line in the default panel (a wrapped one pushed the FTSMC
            // gains under the screen's edge, where the browser tests reach for them).
            let heights: Vec<f32> = h
                .query_all_by_role(egui::accesskit::Role::DisclosureTriangle)
                .map(|n| n.rect().height())
                .collect();
            let one = heights.iter().copied().fold(f32::MAX, f32::min);
            assert!(
                heights.iter().all(|&x| x < 1.5 * one),
                "{w}×{hgt}: heading heights {heights:?}"
            );
        }
        let closed: Vec<String> = groups(&h)
            .into_iter()
            .filter(|(_, open)| !open)
            .map(|(l, _)| l)
            .collect();
        assert!(closed.len() >= 5, "{w}×{hgt}: closed groups {closed:?}");
        let mut cut = Vec::new();
        let mut seen = 0;
        for label in [None].into_iter().chain(closed.iter().map(Some)) {
            if let Some(l) = label {
                toggle_group(&mut h, panel, l);
                assert!(
                    groups(&h).iter().any(|(g, open)| g == l && *open),
                    "{l} opens"
                );
            }
            let (c, n, scrolls) = cut_while_scrolling(&mut h, panel);
            assert!(
                (2..80).contains(&scrolls),
                "{w}×{hgt}, {label:?}: {scrolls} scrolls to the end"
            );
            cut.extend(c.into_iter().map(|c| format!("{label:?} open: {c}")));
            seen += n;
            to_top(&mut h, panel);
            if let Some(l) = label {
                toggle_group(&mut h, panel, l);
            }
        }
        cut.sort();
        cut.dedup();
        assert!(seen > 1000, "{w}×{hgt}: only {seen} texts");
        assert!(cut.is_empty(), "{w}×{hgt}, cut:\n{}", cut.join("\n"));
    }
}
