//! The session's input, before the panels: the address bar changed under the app, files that
//! arrived, the running import's slice, the screenshot that arrived, the copy confirmation.

use super::*;

impl Session {
    /// Before the panels: the address bar changed under the app (decoded → a load), files
    /// that arrived (→ imports), the screenshot that arrived (→ the PNG export).
    pub fn input(&mut self, ctx: &egui::Context, now: f64) -> Vec<Action> {
        let mut actions = Vec::new();
        self.now = now;
        if !self.listening {
            self.listening = true;
            platform::listen_navigation(ctx);
        }
        if self.browser && platform::IS_WEB {
            let frag = platform::read_fragment();
            if self.sync.external(&frag) {
                let (scenario, rejected, view) = view_link::decode_link(&frag);
                self.notify(Source::Link, rejected);
                // The address bar shows the canonical form at once (even when the scenario
                // equals the one running, so no change would be observed).
                self.seen_view = view.encode();
                let canonical = view_link::fragment(&scenario, &self.seen_view);
                let navs = self.sync.change(&canonical, now, Change::Immediate);
                self.write(navs);
                actions.push(Action::Load {
                    scenario,
                    why: Why::Link,
                });
                self.view_in = Some(view);
            }
        }
        // A link's view, after its scenario (at start-up: the first frame).
        if let Some(view) = self.view_in.take() {
            actions.push(Action::ApplyView(view));
        }
        let dropped: Vec<egui::DroppedFileHandle> = ctx.input(|i| i.raw.dropped_files.clone());
        for f in dropped {
            let name = f
                .path()
                .file_name()
                .map(|n| n.to_string_lossy().to_string())
                .unwrap_or_else(|| "dropped file".into());
            platform::read_dropped(ctx, f, name, &self.inbox);
        }
        let arrived = self
            .inbox
            .lock()
            .map(|mut q| std::mem::take(&mut *q))
            .unwrap_or_default();
        for (name, text) in arrived {
            actions.push(Action::Import { name, text });
        }
        // A slice of the running import (a scenario file ends in a load, applied last).
        actions.extend(self.import_frame(now));
        if self.importing.is_some() || !self.queue.is_empty() {
            ctx.request_repaint();
        }
        let shot = self.shot.lock().ok().and_then(|mut s| s.take());
        if let Some(img) = shot {
            let (rect, name) = self
                .shot_pending
                .take()
                .map_or((None, "smclab.png"), |(_, r, n)| (r, n));
            let css_width = ctx.content_rect().width() * ctx.zoom_factor();
            match png::encode_image(&img, rect, css_width) {
                Ok(bytes) => self.export(name, "image/png", &bytes, now),
                Err(e) => self.set_status(format!("PNG export failed: {e}"), true, now),
            }
        } else if let Some((t, _, _)) = self.shot_pending {
            if now - t > SHOT_TIMEOUT_MS {
                self.shot_pending = None;
                self.set_status(
                    "PNG export failed: the renderer did not deliver a screenshot",
                    true,
                    now,
                );
            } else {
                // The screenshot is taken when a frame is painted: keep painting (an idle,
                // paused app would otherwise never deliver it).
                ctx.request_repaint();
            }
        }
        if let Some(c) = &self.copy {
            if c.outcome() == Some(Ok(())) && now - c.at > CONFIRM_MS {
                self.copy = None;
            }
        }
        actions
    }
}
