//! What the app shows of a controller, read from its row in the core's table
//! (`smclab_core::registry`: id, key prefix, label, colour, gains, paper row): its egui colour,
//! its group in the gain panel and the copy of one controller's gains. Nothing here is per
//! controller: a new controller needs no change in the app.

use egui::Color32;
use smclab_core::params::{Group, PARAMS};
use smclab_core::scenario::FieldMut;
use smclab_core::{ControllerId, Scenario};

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

/// The row's colour, gain group (`params::Group::Gains`) and heading (its label).
pub const fn style(id: ControllerId) -> Style {
    let info = id.info();
    Style {
        rgb: info.rgb,
        group: Group::Gains(id),
        heading: info.label,
    }
}

/// The colour-blind-safe palette of Okabe and Ito (2008), in the order controllers take it
/// (by their index in the core's table): orange, blue, reddish purple, then the rest. The first
/// three differ in hue and in lightness for every common colour-vision deficiency, so the
/// paper's three controllers are told apart without red against green.
pub const COLOUR_BLIND: [[u8; 3]; 7] = [
    [230, 159, 0],
    [0, 114, 178],
    [204, 121, 167],
    [0, 158, 115],
    [213, 94, 0],
    [86, 180, 233],
    [240, 228, 66],
];

thread_local! {
    /// The palette in use (per thread: the browser has one; each native test its own).
    static PALETTE_CB: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Chooses the palette every figure, arm, legend and table reads from the next draw on.
pub fn set_colour_blind(on: bool) {
    PALETTE_CB.with(|p| p.set(on));
}

/// Whether the colour-blind-safe palette is in use.
pub fn colour_blind() -> bool {
    PALETTE_CB.with(|p| p.get())
}

/// The controller's colour in the palette in use (its row's colour by default).
pub fn rgb(id: ControllerId) -> [u8; 3] {
    if colour_blind() {
        COLOUR_BLIND[id.index() % COLOUR_BLIND.len()]
    } else {
        style(id).rgb
    }
}

/// The controller's colour.
pub fn color(id: ControllerId) -> Color32 {
    let [r, g, b] = rgb(id);
    Color32::from_rgb(r, g, b)
}

/// The controller whose gains form `group`, if any.
pub fn of_group(group: Group) -> Option<ControllerId> {
    match group {
        Group::Gains(id) => Some(id),
        _ => None,
    }
}

/// `scn` with controller `id`'s gains (the keys of its group) taken from `base`: a reset of
/// one controller, and how the runs tell that only that controller's gains changed.
pub fn with_gains_of(mut scn: Scenario, base: &Scenario, id: ControllerId) -> Scenario {
    let mut base = base.clone();
    let group = style(id).group;
    for p in PARAMS.iter().filter(|p| p.group == group) {
        match (scn.field_mut(p.key), base.field_mut(p.key)) {
            (Some(FieldMut::Number(a)), Some(FieldMut::Number(b))) => *a = *b,
            (Some(FieldMut::Joint(a)), Some(FieldMut::Joint(b))) => *a = *b,
            _ => {
                if let Some(v) = base.get(p.key) {
                    let _ = scn.set(p.key, &v);
                }
            }
        }
    }
    scn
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

    #[test]
    fn a_controller_reset_takes_only_its_gains_from_the_base() {
        let base = Scenario::paper();
        let mut scn = base.clone();
        scn.smc.c = [9.0; 3];
        scn.ftsmc.alpha = [0.7, 0.8, 0.9];
        scn.ftsmc.sigma1 = [1.0; 3];
        let r = with_gains_of(scn.clone(), &base, ControllerId::Ftsmc);
        assert_eq!(r.ftsmc, base.ftsmc);
        assert_eq!(r.smc.c, [9.0; 3], "the other controllers keep their gains");
        let r = with_gains_of(scn, &base, ControllerId::Smc);
        assert_eq!(r.smc, base.smc);
        assert_eq!(r.ftsmc.alpha, [0.7, 0.8, 0.9]);
    }
}
