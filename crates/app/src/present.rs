//! The presentation flag the figures read: whether *Present* is on, and how much larger their
//! axis text and how much thicker their lines should be. The layout (`ui/layout.rs`) stores
//! it in egui's memory once per frame; a figure reads it with [`Present::of`], so nothing has
//! to pass it down (a leaf module: it uses nothing of the crate).

use egui::{Context, Id};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Present {
    pub on: bool,
    /// Factor on the axis text (tick labels, axis names).
    pub text: f32,
    /// Factor on the width of the traces and of the playback line.
    pub line: f32,
}

impl Default for Present {
    fn default() -> Self {
        Present::OFF
    }
}

impl Present {
    pub const OFF: Present = Present {
        on: false,
        text: 1.0,
        line: 1.0,
    };
    pub const ON: Present = Present {
        on: true,
        text: 1.25,
        line: 2.0,
    };

    fn id() -> Id {
        Id::unique("smclab-present")
    }

    /// The flag for this frame (off until the layout set it).
    pub fn of(ctx: &Context) -> Present {
        ctx.data(|d| d.get_temp(Present::id())).unwrap_or_default()
    }

    pub fn set(ctx: &Context, on: bool) {
        let p = if on { Present::ON } else { Present::OFF };
        ctx.data_mut(|d| d.insert_temp(Present::id(), p));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_flag_round_trips_through_the_context() {
        let ctx = Context::default();
        assert_eq!(Present::of(&ctx), Present::OFF);
        Present::set(&ctx, true);
        assert!(Present::of(&ctx).on && Present::of(&ctx).line > 1.0);
        Present::set(&ctx, false);
        assert_eq!(Present::of(&ctx), Present::OFF);
    }
}
