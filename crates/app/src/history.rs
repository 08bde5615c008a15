//! Undo and redo of scenario changes, without UI: a bounded stack of the scenarios the user
//! left, as a plain state machine (tested natively).
//!
//! Every change of the edited scenario is recorded by the app's one apply path
//! (`TunerApp::load`, with its [`Why`]): an edit, a preset, a reset, a saved preset, an
//! imported file, a link. Edits coalesce into one step while the pointer stays down (a slider
//! drag is one step, however long) and, once it is up, while they keep coming within
//! [`COALESCE_MS`] of each other (typing a value), the debounce the share link's history uses
//! (`share::DEBOUNCE_MS`): one undo step is what one `replaceState` of the address bar
//! records. A new press of the pointer, or any change that is not an edit, closes the step.
//! Undo and redo are applied through the same path as every other change (`Action::Undo`,
//! `Action::Redo`, `Why::Undo`) and are not recorded themselves.
//!
//! Memory: at most [`MAX_STEPS`] steps in the undo and redo stacks together (a new step beyond
//! it drops the oldest), each one `Scenario` (fixed-size numbers, a preset name of at most
//! `params::MAX_VALUE_LEN` bytes, at most three controllers: under 2 kB) and a label of at most
//! [`MAX_LABEL_KEYS`] key names: well under 1 MB in all.

use crate::action::Why;
use smclab_core::{presets, Scenario};
use std::collections::VecDeque;

/// Most steps kept (undo and redo together).
pub const MAX_STEPS: usize = 100;
/// Edits closer than this (ms of frame time) with the pointer up are one step.
pub const COALESCE_MS: f64 = crate::share::DEBOUNCE_MS;
/// Keys named in a step's label; more are counted.
pub const MAX_LABEL_KEYS: usize = 3;

/// One step: the scenario to go back (or forward) to, and what the step did.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    pub scenario: Scenario,
    /// What the step changed, e.g. "edit of ftsmc.alpha", "preset Chattering".
    pub what: String,
}

/// The undo and redo stacks.
#[derive(Clone, Debug, Default)]
pub struct History {
    undo: VecDeque<Step>,
    redo: Vec<Step>,
    /// The step edits still coalesce into: the frame time of its last edit (ms).
    open: Option<f64>,
}

impl History {
    /// Called once a frame before its changes are recorded: a pointer pressed in this frame
    /// starts a new gesture (closing the open step); with the pointer up, the open step closes
    /// once no edit came for [`COALESCE_MS`].
    pub fn frame(&mut self, now: f64, pointer_down: bool, pressed: bool) {
        if pressed || (!pointer_down && self.open.is_some_and(|t| now - t > COALESCE_MS)) {
            self.open = None;
        }
    }

    /// The edited scenario changes from `before` to `after` for `why` at `now` (ms).
    /// `Why::Undo` is not recorded (undo and redo move between the stacks themselves).
    pub fn record(&mut self, before: &Scenario, after: &Scenario, why: Why, now: f64) {
        if why == Why::Undo || before == after {
            return;
        }
        if why == Why::Edit && self.open.is_some() {
            if let Some(top) = self.undo.back_mut() {
                self.open = Some(now);
                if top.scenario == *after {
                    // Dragged back to where the step started: nothing left to undo.
                    self.undo.pop_back();
                    self.open = None;
                } else {
                    top.what = describe(why, &top.scenario, after);
                }
                return;
            }
        }
        self.redo.clear();
        self.undo.push_back(Step {
            scenario: before.clone(),
            what: describe(why, before, after),
        });
        while self.undo.len() > MAX_STEPS {
            self.undo.pop_front();
        }
        self.open = (why == Why::Edit).then_some(now);
    }

    /// Undoes the last step: returns the scenario to load; `current` (the edited scenario)
    /// goes onto the redo stack.
    pub fn undo(&mut self, current: &Scenario) -> Option<Scenario> {
        self.open = None;
        let step = self.undo.pop_back()?;
        self.redo.push(Step {
            scenario: current.clone(),
            what: step.what.clone(),
        });
        Some(step.scenario)
    }

    /// Redoes the last undone step: returns the scenario to load; `current` goes back onto the
    /// undo stack.
    pub fn redo(&mut self, current: &Scenario) -> Option<Scenario> {
        self.open = None;
        let step = self.redo.pop()?;
        self.undo.push_back(Step {
            scenario: current.clone(),
            what: step.what.clone(),
        });
        Some(step.scenario)
    }

    /// What undo would undo, if anything.
    pub fn undo_what(&self) -> Option<&str> {
        self.undo.back().map(|s| s.what.as_str())
    }

    /// What redo would redo, if anything.
    pub fn redo_what(&self) -> Option<&str> {
        self.redo.last().map(|s| s.what.as_str())
    }

    /// Steps in the undo and in the redo stack.
    pub fn lens(&self) -> (usize, usize) {
        (self.undo.len(), self.redo.len())
    }
}

/// A step's label: why it happened and, for an edit, which keys it changed.
pub fn describe(why: Why, before: &Scenario, after: &Scenario) -> String {
    match why {
        Why::Edit | Why::Undo => {
            let mut keys: Vec<&str> = after.diff(before).into_iter().map(|(k, _)| k).collect();
            if before.preset != after.preset {
                keys.insert(0, "preset");
            }
            let more = keys.len().saturating_sub(MAX_LABEL_KEYS);
            keys.truncate(MAX_LABEL_KEYS);
            let mut s = format!("edit of {}", keys.join(", "));
            if more > 0 {
                s.push_str(&format!(" and {more} more"));
            }
            s
        }
        Why::Preset => format!(
            "preset {}",
            presets::get(&after.preset).map_or(after.preset.as_str(), |p| p.title.as_str())
        ),
        Why::Reset(None) => "reset of every key".into(),
        Why::Reset(Some(c)) => format!("reset of the {} gains", c.label()),
        Why::SavedPreset => "loading a saved preset".into(),
        Why::File => "file import".into(),
        Why::Link => "opening a link".into(),
        Why::Lesson => "a lesson step".into(),
        Why::LessonTry => "the lesson's Try".into(),
        Why::Sweep => "a gain map's cell".into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with_alpha(a: f64) -> Scenario {
        let mut s = Scenario::paper();
        s.ftsmc.alpha = [a; 3];
        s
    }

    #[test]
    fn a_drag_is_one_step_however_long_and_undo_restores_its_start() {
        let mut h = History::default();
        let start = Scenario::paper();
        let mut cur = start.clone();
        // Pressed, then 5 s of dragging (frames every 16 ms, far apart in time).
        for i in 0..300 {
            let now = 1000.0 + i as f64 * 16.0;
            h.frame(now, true, i == 0);
            let next = with_alpha(0.6 + 0.001 * (i + 1) as f64);
            h.record(&cur, &next, Why::Edit, now);
            cur = next;
        }
        assert_eq!(h.lens(), (1, 0));
        assert_eq!(h.undo_what(), Some("edit of ftsmc.alpha"));
        assert_eq!(h.undo(&cur), Some(start.clone()));
        assert_eq!(h.lens(), (0, 1));
        assert_eq!(h.redo(&start), Some(cur));
    }

    #[test]
    fn edits_coalesce_within_the_debounce_and_a_new_press_or_a_pause_starts_a_step() {
        let mut h = History::default();
        let (a, b, c, d) = (
            with_alpha(0.6),
            with_alpha(0.61),
            with_alpha(0.62),
            with_alpha(0.63),
        );
        h.frame(0.0, false, false);
        h.record(&a, &b, Why::Edit, 0.0);
        h.frame(COALESCE_MS, false, false);
        h.record(&b, &c, Why::Edit, COALESCE_MS);
        assert_eq!(h.lens(), (1, 0), "typing within the debounce: one step");
        // A pause longer than the debounce closes it.
        h.frame(2.0 * COALESCE_MS + 1.0, false, false);
        h.record(&c, &d, Why::Edit, 2.0 * COALESCE_MS + 1.0);
        assert_eq!(h.lens(), (2, 0));
        // A second drag started at once: a new press is a new step.
        h.frame(2.0 * COALESCE_MS + 10.0, true, true);
        h.record(&d, &a, Why::Edit, 2.0 * COALESCE_MS + 10.0);
        assert_eq!(h.lens(), (3, 0));
        assert_eq!(h.undo(&a), Some(d.clone()));
        assert_eq!(h.undo(&d), Some(c.clone()));
        assert_eq!(h.undo(&c), Some(a.clone()));
        assert_eq!(h.undo(&a), None);
    }

    #[test]
    fn a_deliberate_change_is_its_own_step_and_closes_the_edit() {
        let mut h = History::default();
        let paper = Scenario::paper();
        let edited = with_alpha(0.7);
        h.record(&paper, &edited, Why::Edit, 0.0);
        let chat = presets::base("chattering").expect("chattering preset");
        h.record(&edited, &chat, Why::Preset, 10.0);
        let mut again = chat.clone();
        again.smc.c = [3.0; 3];
        h.record(&chat, &again, Why::Edit, 20.0);
        assert_eq!(h.lens(), (3, 0));
        assert_eq!(h.undo(&again), Some(chat.clone()));
        assert!(h.undo_what().is_some_and(|w| w.starts_with("preset ")));
        assert_eq!(h.undo(&chat), Some(edited));
        // The same scenario again is no step.
        h.record(&paper, &paper, Why::Preset, 30.0);
        assert_eq!(h.lens(), (1, 2));
    }

    #[test]
    fn a_new_change_clears_redo() {
        let mut h = History::default();
        let (a, b, c) = (with_alpha(0.6), with_alpha(0.7), with_alpha(0.8));
        h.record(&a, &b, Why::Reset(None), 0.0);
        assert_eq!(h.undo(&b), Some(a.clone()));
        assert_eq!(h.redo_what(), Some("reset of every key"));
        h.record(&a, &c, Why::Edit, 10.0);
        assert_eq!(h.lens(), (1, 0));
        assert_eq!(h.redo(&c), None);
        // An undo closes the open edit: the next edit is a step of its own, and clears redo.
        assert_eq!(h.undo(&c), Some(a.clone()));
        h.record(&a, &b, Why::Edit, 20.0);
        assert_eq!(h.lens(), (1, 0));
    }

    #[test]
    fn dragging_back_to_the_start_leaves_nothing_to_undo() {
        let mut h = History::default();
        let (a, b) = (with_alpha(0.6), with_alpha(0.7));
        h.frame(0.0, true, true);
        h.record(&a, &b, Why::Edit, 0.0);
        h.frame(16.0, true, false);
        h.record(&b, &a, Why::Edit, 16.0);
        assert_eq!(h.lens(), (0, 0));
    }

    #[test]
    fn the_stacks_are_bounded() {
        let mut h = History::default();
        let mut cur = with_alpha(0.5);
        for i in 0..(3 * MAX_STEPS) {
            let next = with_alpha(0.5 + 1e-3 * (i + 1) as f64);
            h.record(&cur, &next, Why::Link, i as f64);
            cur = next;
        }
        assert_eq!(h.lens(), (MAX_STEPS, 0));
        // The oldest steps went: undoing everything ends MAX_STEPS back, not at the start.
        let mut n = 0;
        while let Some(s) = h.undo(&cur) {
            cur = s;
            n += 1;
        }
        assert_eq!(n, MAX_STEPS);
        assert_eq!(cur, with_alpha(0.5 + 1e-3 * (2 * MAX_STEPS) as f64));
        assert_eq!(h.lens(), (0, MAX_STEPS));
        // The memory bound stated in the module's documentation.
        assert!(MAX_STEPS * (std::mem::size_of::<Step>() + 256 + 64) < 1 << 20);
    }

    #[test]
    fn labels_name_the_keys_and_count_the_rest() {
        let a = Scenario::paper();
        let mut b = a.clone();
        b.smc.c = [1.0; 3];
        b.smc.sigma = [1.0; 3];
        b.smc.xi = [0.5; 3];
        b.t_end = 3.0;
        b.dt = 1e-3 / 2.0;
        assert_eq!(
            describe(Why::Edit, &a, &b),
            "edit of t_end, dt, smc.c and 2 more"
        );
        assert_eq!(
            describe(Why::Reset(Some(smclab_core::ControllerId::Smc)), &b, &a),
            "reset of the SMC gains"
        );
    }
}
