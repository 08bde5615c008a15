//! The extensions beyond the paper (actuator limits, digital controller, measurement noise,
//! boundary layer) are off by default and leave the runs bit for bit as they were before they
//! existed: the fingerprints below were recorded from the code before the extensions (commit
//! 5f36b9d), natively; the wasm32 build must give the same bits. FTSMC's three were recorded
//! again when its eˣ and ln x became `math`'s own table-driven functions (issue 9; within 1 ulp
//! of `libm`'s, so its runs moved in their last bits): the code between is the same.

#![allow(clippy::unwrap_used)]
mod common;
use common::fingerprint;
use smclab_core::{presets, simulate, ControllerId, Scenario};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// (preset, controller, fingerprint of its first 10 s) recorded before the extensions.
const BEFORE: [(&str, ControllerId, u64); 9] = [
    ("paper", ControllerId::Smc, 0x4a2a_3c29_9755_33c8),
    ("paper", ControllerId::Nftsmc, 0x444e_eca2_8808_102f),
    ("paper", ControllerId::Ftsmc, 0xb9e3_1cd2_e5fa_2c4c),
    ("chattering", ControllerId::Smc, 0xaf37_ff5a_e265_a604),
    ("chattering", ControllerId::Nftsmc, 0x866c_072c_1d21_f551),
    ("chattering", ControllerId::Ftsmc, 0xb9e3_1cd2_e5fa_2c4c),
    ("inertia-error-30", ControllerId::Smc, 0xcad7_55b3_a1e8_9d59),
    (
        "inertia-error-30",
        ControllerId::Nftsmc,
        0x5012_073a_fc59_af63,
    ),
    (
        "inertia-error-30",
        ControllerId::Ftsmc,
        0x14dd_ee32_9bf6_88f6,
    ),
];

fn ten_seconds(preset: &str) -> Scenario {
    let mut scn = presets::get(preset).unwrap().scenario();
    scn.t_end = 10.0;
    scn
}

#[test]
fn default_runs_are_bit_identical_to_before_the_extensions() {
    for (preset, id, want) in BEFORE {
        let run = simulate(&ten_seconds(preset), id).unwrap();
        assert_eq!(run.len(), 10_001);
        assert_eq!(fingerprint(&run), want, "{preset} {id}");
    }
}
