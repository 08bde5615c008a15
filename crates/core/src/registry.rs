//! The controllers of the lab, one row each: id, key prefix, label, the paper's Table 2 rows and
//! the law that runs. Adding a controller: its law's own file (gains with `validate`, the
//! [`Controller`] impl), one row here, its field and keys in `scenario.rs`, and its keys in
//! `params.rs` (ARCHITECTURE.md lists the steps).

use crate::controller::{Command, Controller};
use crate::{ftsmc::Ftsmc, nftsmc::Nftsmc, smc::Smc, NJ};
use serde::{Deserialize, Serialize};
use std::fmt;

/// What the lab knows about one controller besides its law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControllerInfo {
    pub id: ControllerId,
    /// The key prefix and the id in JSON, URLs and on the CLI (`smc` → keys `smc.*`).
    pub key: &'static str,
    /// The name shown to users.
    pub label: &'static str,
    /// The paper's Table 2: E_j = mean |e_j| (rad) over [0, 10 s] and [0, 30 s]; `None` for a
    /// controller the paper does not have.
    pub table2_10s: Option<[f64; NJ]>,
    pub table2_30s: Option<[f64; NJ]>,
}

/// Declares [`ControllerId`], [`ControllerId::ALL`], the [`ControllerInfo`] rows and the
/// [`AnyController`] dispatch from one list. A macro because the enum, the list of all ids and
/// the dispatch must agree, and a row that is left out anywhere would otherwise compile.
macro_rules! controllers {
    ($($variant:ident($law:ty) { key: $key:literal, label: $label:literal,
        table2_10s: $t10:expr, table2_30s: $t30:expr $(,)? }),+ $(,)?) => {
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
            pub fn info(self) -> &'static ControllerInfo {
                const ROWS: &[ControllerInfo] = &[$(ControllerInfo {
                    id: ControllerId::$variant,
                    key: $key,
                    label: $label,
                    table2_10s: $t10,
                    table2_30s: $t30,
                }),+];
                &ROWS[self as usize]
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
        }
    };
}

controllers! {
    Smc(Smc) {
        key: "smc",
        label: "SMC",
        table2_10s: Some([0.03102, 0.01946, 0.03113]),
        table2_30s: Some([0.01077, 0.00671, 0.01082]),
    },
    Nftsmc(Nftsmc) {
        key: "nftsmc",
        label: "NFTSMC",
        table2_10s: Some([0.02322, 0.01284, 0.02208]),
        table2_30s: Some([0.00774, 0.00428, 0.00737]),
    },
    Ftsmc(Ftsmc) {
        key: "ftsmc",
        label: "FTSMC (proposed)",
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
}
