//! The banner: what a link, a file or the saved data could not carry (`session::banner`),
//! `key: reason` per line with repeats counted, the first [`BANNER_LINES`] of them (the whole
//! list is a download), saved data held unreadable (a download), and a Dismiss button.

use crate::action::{Action, ExportFormat};
use crate::colors;
use crate::format::drawable;
use crate::session::Session;
use crate::widgets::Widgets;
use egui::{RichText, Ui};

/// Lines of the banner drawn (the rest: "… and N more", and the whole list as a download).
pub const BANNER_LINES: usize = 12;

pub fn ui(ui: &mut Ui, session: &Session, widgets: &mut Widgets) -> Vec<Action> {
    let banner = &session.banner;
    let mut actions = Vec::new();
    let (bg, fg) = colors::banner(ui.visuals().dark_mode);
    let r = egui::Frame::new()
        .fill(bg)
        .inner_margin(6.0)
        .corner_radius(4.0)
        .show(ui, |ui| {
            ui.set_width(ui.available_width());
            let mut close = false;
            ui.horizontal(|ui| {
                ui.label(RichText::new("(!)").color(fg).strong());
                let titles: Vec<&str> = banner.notices().iter().map(|n| n.title.as_str()).collect();
                ui.label(RichText::new(titles.join("  ")).color(fg).strong());
                ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                    let b = ui.button("Dismiss");
                    widgets.add(ui, "banner_close", b.rect);
                    close = b.clicked();
                });
            });
            if let Some(held) = session.store.held() {
                ui.horizontal_wrapped(|ui| {
                    ui.label(
                        RichText::new(
                            "Your saved data could not be read and is kept unchanged; \
                             nothing is saved until you have a copy.",
                        )
                        .color(fg),
                    )
                    .on_hover_text(drawable(&held.why));
                    if held.text.is_some() {
                        let b = ui.button("Download it");
                        widgets.add(ui, "banner_download_saved", b.rect);
                        if b.clicked() {
                            actions.push(Action::Export(ExportFormat::HeldSavedData));
                        }
                    }
                });
            }
            // Only the first lines are laid out (an import can be rejected 150 000 times);
            // the whole list is a download.
            let total: usize = banner.iter().map(|n| n.lines.len()).sum();
            egui::ScrollArea::vertical()
                .id_salt("banner")
                .max_height(110.0)
                .show(ui, |ui| {
                    let lines = banner.iter().flat_map(|n| n.lines.iter());
                    for (line, count) in lines.take(BANNER_LINES) {
                        let text = if *count > 1 {
                            format!("• {line}  (×{count})")
                        } else {
                            format!("• {line}")
                        };
                        ui.label(RichText::new(drawable(&text)).color(fg));
                    }
                });
            // Below the scrolled lines, so that it is always in view.
            if total > BANNER_LINES {
                ui.horizontal(|ui| {
                    let more = total - BANNER_LINES;
                    ui.label(
                        RichText::new(format!("… and {more} more"))
                            .color(fg)
                            .strong(),
                    );
                    let b = ui.small_button("Download the full list");
                    widgets.add(ui, "banner_download_list", b.rect);
                    if b.clicked() {
                        actions.push(Action::Export(ExportFormat::Rejections));
                    }
                });
            }
            close
        });
    widgets.add(ui, "banner", r.response.rect);
    if r.inner {
        actions.push(Action::DismissBanner);
    }
    actions
}
