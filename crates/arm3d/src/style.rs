//! Colours of the surroundings, for egui's dark and light themes.

/// Colours of the surroundings (sRGB).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Style {
    /// Background gradient, top of the view.
    pub background_top: [f32; 4],
    /// Background gradient, bottom of the view.
    pub background_bottom: [f32; 4],
    /// Floor slab.
    pub floor: [f32; 4],
    /// Grid lines every 0.1 m.
    pub grid_minor: [f32; 4],
    /// Grid lines every 0.5 m.
    pub grid_major: [f32; 4],
    /// The fixed pedestal.
    pub pedestal: [f32; 4],
    /// Trail width (points).
    pub trail_width: f32,
}

impl Style {
    /// For egui's dark theme.
    pub fn dark() -> Self {
        Self {
            background_top: [0.13, 0.15, 0.19, 1.0],
            background_bottom: [0.05, 0.055, 0.07, 1.0],
            floor: [0.22, 0.23, 0.26, 1.0],
            grid_minor: [0.36, 0.38, 0.42, 1.0],
            grid_major: [0.52, 0.54, 0.6, 1.0],
            pedestal: [0.55, 0.56, 0.6, 1.0],
            trail_width: 2.5,
        }
    }

    /// For egui's light theme.
    pub fn light() -> Self {
        Self {
            background_top: [0.93, 0.95, 0.98, 1.0],
            background_bottom: [0.78, 0.81, 0.86, 1.0],
            floor: [0.86, 0.87, 0.89, 1.0],
            grid_minor: [0.7, 0.72, 0.76, 1.0],
            grid_major: [0.5, 0.52, 0.57, 1.0],
            pedestal: [0.45, 0.46, 0.5, 1.0],
            trail_width: 2.5,
        }
    }
}
