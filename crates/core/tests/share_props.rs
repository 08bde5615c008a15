//! Round-trip properties of share links over random valid scenarios (native: proptest), and a
//! bounded fuzz of the decoder with arbitrary text (the cargo-fuzz target in `fuzz/` runs the
//! same check unbounded).
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::unwrap_used)]

use proptest::prelude::*;
use smclab_core::share::{decode, encode};
use smclab_core::{presets, Scenario};

fn joint(lo: f64, hi: f64) -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![(lo..hi).prop_map(|x| [x; 3]), [lo..hi, lo..hi, lo..hi],]
}

prop_compose! {
    fn valid_scenario()(
        preset in prop::sample::select(presets::names()),
        t_end in 0.5f64..60.0,
        q0 in joint(-3.0, 3.0),
        omega in joint(0.0, 5.0),
        visc in joint(0.0, 30.0),
        dist in joint(-100.0, 100.0),
        inertia in 0.2f64..5.0,
        c in joint(0.01, 50.0),
        lq in prop_oneof![Just((5.0, 3.0)), Just((7.0, 5.0)), Just((13.0, 7.0))],
        alpha in joint(1e-3, 0.999),
        s1 in joint(0.0, 500.0),
        ctrl in prop::sample::subsequence(vec!["smc", "nftsmc", "ftsmc"], 1..=3),
    ) -> Scenario {
        let mut s = presets::get(preset).unwrap().scenario();
        s.t_end = t_end;
        s.q0 = q0;
        s.traj.omega = omega;
        s.friction.viscous = visc;
        s.disturbance.amplitude = dist;
        s.plant.inertia_scale = inertia;
        s.smc.c = c;
        s.nftsmc.l = [lq.0; 3];
        s.nftsmc.q = [lq.1; 3];
        s.ftsmc.alpha = alpha;
        s.ftsmc.sigma1 = s1;
        s.set("controllers", &ctrl.join(",")).unwrap();
        s
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn encode_then_decode_is_the_identity(s in valid_scenario()) {
        prop_assume!(s.validate().is_ok());
        let d = decode(&encode(&s));
        prop_assert!(d.rejected.is_empty(), "{:?}", d.rejected);
        prop_assert_eq!(d.scenario, s);
    }

    #[test]
    fn decode_then_encode_is_stable_for_any_text(text in ".{0,300}") {
        let once = decode(&text);
        prop_assert!(once.scenario.validate().is_ok());
        let frag = encode(&once.scenario);
        let twice = decode(&frag);
        prop_assert!(twice.rejected.is_empty());
        prop_assert_eq!(&twice.scenario, &once.scenario);
        prop_assert_eq!(encode(&twice.scenario), frag);
    }

    #[test]
    fn decode_survives_link_shaped_junk(parts in prop::collection::vec((prop::sample::select(vec!["v", "preset", "q0", "smc.c", "ftsmc.alpha", "nftsmc.l", "t_end", "dt", "x", "%", ""]), "[-0-9.,eEpi/%a-z]{0,12}"), 0..20)) {
        let text: String = parts.iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>().join("&");
        let d = decode(&text);
        prop_assert!(d.scenario.validate().is_ok());
    }
}
