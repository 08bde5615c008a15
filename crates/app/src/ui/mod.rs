//! The panels. Each draws from the app's state and returns [`crate::action::Action`]s; none
//! changes the scenario itself. Widget rectangles go to [`crate::widgets::Widgets`].

pub mod arm;
pub mod backdrop;
pub mod banner;
pub mod equations;
pub mod gain_entry;
pub mod gains;
pub mod heatmap;
pub mod help;
pub mod layout;
pub mod legend;
pub mod lesson_bar;
pub mod metrics;
pub mod plots;
pub mod presets;
pub mod qr_window;
pub mod side;
pub mod sigma_plane;
pub mod stack;
pub mod strip;
pub mod sweep_window;
pub mod theory;
pub mod top;
pub mod tradeoff;
pub mod tune_panel;

/// A plot whose view the app sets (no pan, zoom, scroll or reset by the pointer, no hover
/// readout): the panels' own clicks and drags on it mean something else (the Σ plane, the
/// gain map, the trade-off view).
pub fn fixed_plot<'a>(id: impl egui::AsIdSalt) -> egui_plot::Plot<'a> {
    egui_plot::Plot::new(id)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_double_click_reset(false)
        .show_x(false)
        .show_y(false)
}

/// The section under the arm view (`side.rs`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SideTab {
    /// The paper's Table 2 (the default).
    #[default]
    Table2,
    /// The paper's conditions, live.
    Theory,
    /// The controllers' equations.
    Equations,
}

/// What is shown (the view toggles of the top bar).
#[derive(Clone, Debug)]
pub struct View {
    pub show_gains: bool,
    pub show_metrics: bool,
    pub presentation: bool,
    pub dark: bool,
    /// The section under the arm view.
    pub side: SideTab,
    /// The "Sweep and tune" window (`sweep_window.rs`).
    pub show_sweep: bool,
}

impl Default for View {
    fn default() -> Self {
        View {
            show_gains: true,
            show_metrics: true,
            presentation: false,
            dark: true,
            side: SideTab::Table2,
            show_sweep: false,
        }
    }
}
