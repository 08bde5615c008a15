//! What the panels ask for. A frame collects a list of [`Action`]s from input and panels; the
//! app applies them in one place (`TunerApp::apply`: the scenario, the history, saved work,
//! the banner), then the runs recompute and the views draw. Panels never change the scenario
//! themselves.

use smclab_core::{ControllerId, Scenario};

/// Why the edited scenario changes: how the address bar's history follows it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Why {
    /// A slider or a typed value: the history entry is replaced, debounced.
    Edit,
    /// A built-in preset chosen (gain panel or presets window): one pushed entry.
    Preset,
    /// A reset button: every key (`None`) or one controller's gains. One pushed entry.
    Reset(Option<ControllerId>),
    /// One of the user's saved presets loaded: one pushed entry.
    SavedPreset,
    /// A scenario file imported: one pushed entry.
    File,
    /// The address bar changed under the app (back/forward, a typed link): the address bar is
    /// made canonical at once, without a new entry.
    Link,
    /// Undo or redo (`history.rs`): the current history entry is replaced at once
    /// (`replaceState`, no new entry), so *back* and the undo stack stay two histories.
    Undo,
    /// A lesson step chosen (the lesson bar, the Lessons menu): one pushed entry.
    Lesson,
    /// A lesson step's "Try" applied (the lesson bar's *Try it*): one pushed entry.
    LessonTry,
    /// A gain map's cell (or the tuner's best gains) loaded: one pushed entry.
    Sweep,
}

/// The part of the window a PNG export shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PngPart {
    Window,
    /// The plots panel (`plots` in the hook's widgets).
    Plots,
    /// The 3D view (`arm`).
    Arm,
}

impl PngPart {
    /// The widget it is cropped to (`None`: the whole window).
    pub fn widget(self) -> Option<&'static str> {
        match self {
            PngPart::Window => None,
            PngPart::Plots => Some("plots"),
            PngPart::Arm => Some("arm"),
        }
    }

    /// The file's name.
    pub fn file_name(self) -> &'static str {
        match self {
            PngPart::Window => "smclab.png",
            PngPart::Plots => "smclab-plots.png",
            PngPart::Arm => "smclab-arm.png",
        }
    }
}

/// The files the app writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportFormat {
    /// Every logged sample of the runs on screen.
    Csv,
    /// The scenario, every key.
    Json,
    /// A screenshot of the window, or of a part of it.
    Png(PngPart),
    /// The user's presets: all (`None`) or one.
    Presets(Option<usize>),
    /// Every line of the banner (it draws only the first ones).
    Rejections,
    /// Saved data found unreadable at start-up and held unchanged; once it is downloaded,
    /// saving resumes.
    HeldSavedData,
}

/// One request from input or a panel.
// A frame carries a handful of these: boxing the scenario would buy nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// Replace the edited scenario.
    Load {
        scenario: Scenario,
        why: Why,
    },
    /// Load the user's preset at this index.
    LoadSaved(usize),
    /// A file's text arrived (picker, drop, path field), or the reason it could not be read.
    Import {
        name: String,
        text: Result<String, String>,
    },
    /// Open the file picker.
    PickFile,
    Export(ExportFormat),
    /// Save the running scenario as a preset under this name (made unique).
    SavePreset {
        name: String,
    },
    RenamePreset {
        index: usize,
        name: String,
    },
    DeletePreset(usize),
    /// Copy the share link to the clipboard.
    CopyLink,
    /// Close the copy-link confirmation or fallback field.
    CloseCopy,
    DismissBanner,
    /// Move the playback to this time and pause (a click in a plot).
    Seek(f64),
    SetDark(bool),
    SetPresentation(bool),
    /// Open or close the "Share to the room" window (the link's QR code).
    ShowQr(bool),
    /// Show a link's view (figures, joints, log |e|, focus, window, playback time, reference).
    ApplyView(crate::view_link::ViewState),
    /// Open a shipped lesson at a step (from 0): its scenario and view are loaded.
    LessonStep {
        name: String,
        step: usize,
    },
    /// Close the lesson bar (the scenario stays).
    CloseLesson,
    /// Open or close the "Keys and display" window.
    ToggleHelp,
    /// Start (true) or stop (false) recording the playback as a video.
    Record(bool),
    /// The colour-blind-safe palette on or off.
    SetColourBlind(bool),
    /// Undo the last scenario change (`history.rs`).
    Undo,
    /// Redo the last undone scenario change.
    Redo,
    /// Pin the runs on screen as the reference (`reference.rs`).
    PinReference,
    /// Drop the pinned reference.
    UnpinReference,
    /// Compute this gain map on the running scenario (`sweeps/`).
    StartSweep(smclab_core::sweep::Sweep),
    /// Stop the gain map being computed (its cells stay).
    CancelSweep,
    /// Start, stop or resume the auto-tune (`sweeps/tune/`).
    Tune(crate::sweeps::tune::TuneAsk),
}
