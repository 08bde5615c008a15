//! The controllers of the lab, one row each: id, key prefix, label, display colour, the paper's
//! Table 2 rows, the law that runs and its gains (whose keys, `<law>::KEYS`, form the
//! controller's group of `params::PARAMS`). Adding a controller: its law's own file (the gains
//! with their keys and the [`Gains`] impl, the [`Controller`] impl), one row here, its field in
//! `scenario.rs` (and the two arms the compiler points at there), and its `pub mod` line in
//! `lib.rs` (ARCHITECTURE.md lists the steps).

use crate::controller::{Command, Controller, Gains};
use crate::value::{GainKey, ParamError};
use crate::{ftsmc::Ftsmc, ftsmc::FtsmcGains, nftsmc::Nftsmc, nftsmc::NftsmcGains};
use crate::{smc::Smc, smc::SmcGains, NJ};
use serde::{Deserialize, Serialize};
use std::fmt;

/// What the lab knows about one controller besides its law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControllerInfo {
    pub id: ControllerId,
    /// The key prefix and the id in JSON, URLs and on the CLI (`smc` → keys `smc.*`).
    pub key: &'static str,
    /// The name shown to users (also the heading of its gains in the app).
    pub label: &'static str,
    /// Its colour in plots, arms, legends and tables (sRGB bytes; data only, the app draws it).
    pub rgb: [u8; 3],
    /// Its gains' keys (`<law>::KEYS`), all under `key` + `.`.
    pub keys: &'static [GainKey],
    /// The paper's Table 2: E_j = mean |e_j| (rad) over [0, 10 s] and [0, 30 s]; `None` for a
    /// controller the paper does not have.
    pub table2_10s: Option<[f64; NJ]>,
    pub table2_30s: Option<[f64; NJ]>,
}

/// Declares [`ControllerId`], [`ControllerId::ALL`], the [`ControllerInfo`] rows, the
/// [`AnyController`] dispatch and the dispatch over the gains ([`GainsRef`], [`GainsMut`]) from
/// one list. A macro because the enum, the list of all ids and the dispatch must agree, and a
/// row that is left out anywhere would otherwise compile.
macro_rules! controllers {
    ($($variant:ident($law:ident, $gains:ty) { key: $key:literal, label: $label:literal,
        rgb: $rgb:expr, table2_10s: $t10:expr, table2_30s: $t30:expr $(,)? }),+ $(,)?) => {
        /// The controllers, in display order.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
        #[serde(rename_all = "lowercase")]
        pub enum ControllerId {
            $($variant),+
        }

        impl ControllerId {
            pub const ALL: [ControllerId; [$(stringify!($variant)),+].len()] =
                [$(ControllerId::$variant),+];

            /// This controller's row.
            pub const fn info(self) -> &'static ControllerInfo {
                const ROWS: &[ControllerInfo] = &[$(ControllerInfo {
                    id: ControllerId::$variant,
                    key: $key,
                    label: $label,
                    rgb: $rgb,
                    keys: <$gains as Gains>::KEYS,
                    table2_10s: $t10,
                    table2_30s: $t30,
                }),+];
                &ROWS[self as usize]
            }

            /// The keys reset together with `key` when it fails validation ([`Gains::partners`]).
            pub fn partners(self, key: &str) -> &'static [&'static str] {
                match self {
                    $(ControllerId::$variant => <$gains as Gains>::partners(key)),+
                }
            }
        }

        /// One controller's gains in a scenario (`Scenario::gains`).
        #[derive(Clone, Copy, Debug)]
        pub enum GainsRef<'a> {
            $($variant(&'a $gains)),+
        }

        /// One controller's gains in a scenario, to change (`Scenario::gains_mut`).
        #[derive(Debug)]
        pub enum GainsMut<'a> {
            $($variant(&'a mut $gains)),+
        }

        impl GainsRef<'_> {
            /// The law with these gains (validate them first).
            pub fn law(self) -> AnyController {
                match self {
                    $(GainsRef::$variant(g) => AnyController::$variant($law::new(*g))),+
                }
            }

            pub fn validate(self, errs: &mut Vec<ParamError>) {
                match self {
                    $(GainsRef::$variant(g) => g.validate(errs)),+
                }
            }
        }

        impl<'a> GainsMut<'a> {
            /// The per-joint value behind one of its keys.
            pub fn field_mut(self, key: &str) -> Option<&'a mut [f64; NJ]> {
                match self {
                    $(GainsMut::$variant(g) => g.field_mut(key)),+
                }
            }
        }

        /// Static dispatch over the laws (no trait object in the step loop).
        #[derive(Clone, Debug, PartialEq)]
        pub enum AnyController {
            $($variant($law)),+
        }

        impl AnyController {
            pub fn id(&self) -> ControllerId {
                match self {
                    $(AnyController::$variant(_) => ControllerId::$variant),+
                }
            }
        }

        impl Controller for AnyController {
            #[inline]
            fn command(
                &self,
                e: &[f64; NJ],
                de: &[f64; NJ],
                ddqd: &[f64; NJ],
                z: &[f64; NJ],
            ) -> Command {
                match self {
                    $(AnyController::$variant(c) => c.command(e, de, ddqd, z)),+
                }
            }

            fn reaching(&self, i: usize, s: f64, z: f64) -> f64 {
                match self {
                    $(AnyController::$variant(c) => c.reaching(i, s, z)),+
                }
            }

            fn equations(&self) -> &'static [crate::controller::Equation] {
                match self {
                    $(AnyController::$variant(c) => c.equations()),+
                }
            }
        }
    };
}

controllers! {
    // SMC orange, NFTSMC blue, FTSMC green: distinct hues, readable on light and dark themes and,
    // with the legend labels, for the common forms of colour blindness (the browser tests find
    // the traces by these hues).
    Smc(Smc, SmcGains) {
        key: "smc",
        label: "SMC",
        rgb: [240, 120, 20],
        table2_10s: Some([0.03102, 0.01946, 0.03113]),
        table2_30s: Some([0.01077, 0.00671, 0.01082]),
    },
    Nftsmc(Nftsmc, NftsmcGains) {
        key: "nftsmc",
        label: "NFTSMC",
        rgb: [40, 120, 230],
        table2_10s: Some([0.02322, 0.01284, 0.02208]),
        table2_30s: Some([0.00774, 0.00428, 0.00737]),
    },
    Ftsmc(Ftsmc, FtsmcGains) {
        key: "ftsmc",
        label: "FTSMC (proposed)",
        rgb: [30, 175, 70],
        table2_10s: Some([0.01939, 0.01037, 0.01793]),
        table2_30s: Some([0.00646, 0.00345, 0.00597]),
    },
}

impl ControllerId {
    /// The key prefix and the id in JSON, URLs and on the CLI.
    pub fn as_str(self) -> &'static str {
        self.info().key
    }

    /// The name shown to users.
    pub fn label(self) -> &'static str {
        self.info().label
    }

    /// Position in [`ControllerId::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// The controller whose gains `key` is (`smc.c` → SMC), if any.
    pub fn of_key(key: &str) -> Option<Self> {
        ControllerId::ALL.into_iter().find(|c| {
            key.strip_prefix(c.as_str())
                .is_some_and(|rest| rest.starts_with('.'))
        })
    }

    pub fn parse(s: &str) -> Option<Self> {
        ControllerId::ALL
            .into_iter()
            .find(|c| c.as_str().eq_ignore_ascii_case(s.trim()))
    }

    /// The ids as text, `smc, nftsmc or ftsmc` (for messages).
    pub fn list_text(conjunction: &str) -> String {
        let names: Vec<&str> = ControllerId::ALL.iter().map(|c| c.as_str()).collect();
        match names.split_last() {
            Some((last, rest)) if !rest.is_empty() => {
                format!("{} {conjunction} {last}", rest.join(", "))
            }
            _ => names.join(""),
        }
    }
}

impl fmt::Display for ControllerId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn rows_follow_the_enum_and_ids_parse_back() {
        for (i, id) in ControllerId::ALL.into_iter().enumerate() {
            assert_eq!(id.index(), i);
            assert_eq!(id.info().id, id);
            assert_eq!(ControllerId::parse(id.as_str()), Some(id));
            let json = serde_json::to_string(&id).unwrap_or_default();
            assert_eq!(json, format!("\"{}\"", id.as_str()));
        }
        assert_eq!(ControllerId::list_text("or"), "smc, nftsmc or ftsmc");
    }

    #[test]
    fn the_paper_colours_stay_and_each_row_differs() {
        let rgb: Vec<_> = ControllerId::ALL.iter().map(|c| c.info().rgb).collect();
        assert_eq!(rgb[..3], [[240, 120, 20], [40, 120, 230], [30, 175, 70]]);
        for a in ControllerId::ALL {
            for b in ControllerId::ALL.into_iter().filter(|&b| b != a) {
                assert_ne!(a.info().rgb, b.info().rgb);
                assert_ne!(a.as_str(), b.as_str());
                assert!(!a.as_str().starts_with(&format!("{}.", b.as_str())));
            }
        }
    }
}
