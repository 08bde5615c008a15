//! The app's table per controller: its colour and its group in the gain panel, keyed by
//! `smclab_core::ControllerId` (whose `ALL`, `as_str` (key prefix) and `label` the core keeps,
//! and whose paper row is `smclab_core::paper::table2`). A new controller adds one arm to
//! [`style`]; the compiler points here.

use egui::Color32;
use smclab_core::params::Group;
use smclab_core::ControllerId;

/// What the app shows of one controller.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Style {
    /// Colour of its plots, arm, legends and table rows (the browser tests look for these bytes
    /// in screenshots).
    pub rgb: [u8; 3],
    /// Its gains in `smclab_core::params::PARAMS`, and the gain panel's heading for them.
    pub group: Group,
    pub heading: &'static str,
}

/// SMC orange, NFTSMC blue, FTSMC green (distinct hues, readable on light and dark themes and
/// for the common forms of colour blindness when combined with the legend labels).
pub const fn style(id: ControllerId) -> Style {
    match id {
        ControllerId::Smc => Style {
            rgb: [240, 120, 20],
            group: Group::Smc,
            heading: "SMC",
        },
        ControllerId::Nftsmc => Style {
            rgb: [40, 120, 230],
            group: Group::Nftsmc,
            heading: "NFTSMC",
        },
        ControllerId::Ftsmc => Style {
            rgb: [30, 175, 70],
            group: Group::Ftsmc,
            heading: "FTSMC (proposed)",
        },
    }
}

/// The controller's colour.
pub fn color(id: ControllerId) -> Color32 {
    let [r, g, b] = style(id).rgb;
    Color32::from_rgb(r, g, b)
}

/// The controller whose gains form `group`, if any.
pub fn of_group(group: Group) -> Option<ControllerId> {
    ControllerId::ALL
        .into_iter()
        .find(|&c| style(c).group == group)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_controller_has_its_own_colour_and_group() {
        for a in ControllerId::ALL {
            assert_eq!(of_group(style(a).group), Some(a));
            for b in ControllerId::ALL.into_iter().filter(|&b| b != a) {
                assert_ne!(style(a).rgb, style(b).rgb);
                assert_ne!(style(a).group, style(b).group);
            }
            // Its gains are keys of its own prefix.
            assert!(smclab_core::params::PARAMS
                .iter()
                .filter(|p| p.group == style(a).group)
                .all(|p| p.key.starts_with(&format!("{}.", a.as_str()))));
        }
        assert_eq!(of_group(Group::Plant), None);
    }
}
