//! The scenario: the paper preset carries PARAMETERS.md's values, keys set and read by name,
//! validation names the field, JSON files apply on top of a preset.

#![allow(clippy::unwrap_used)]
mod common;
use smclab_core::params::PARAMS;
use smclab_core::{presets, Integrator, Scenario};
use std::f64::consts::PI;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

#[test]
fn paper_preset_has_the_values_of_parameters_md() {
    let s = Scenario::paper();
    let want: &[(&str, &str)] = &[
        ("preset", "paper"),
        ("controllers", "smc,nftsmc,ftsmc"),
        ("t_end", "30"),
        ("dt", "0.001"),
        ("integrator", "ode3"),
        ("q0", "0"),
        ("dq0", "0"),
        ("traj.offset", "-0.4,-1,-0.4"),
        ("traj.amplitude", "1,0.6,1"),
        ("friction.viscous", "2.3,4.5,1.7"),
        ("friction.coulomb", "2.14,2.35,1.24"),
        ("disturbance.amplitude", "7.6,6.6,4.23"),
        ("plant.inertia_scale", "1"),
        ("plant.gravity_scale", "1"),
        ("smc.c", "2"),
        ("smc.sigma", "20"),
        ("smc.xi", "0.01"),
        ("nftsmc.l", "5"),
        ("nftsmc.q", "3"),
        ("nftsmc.varpi", "2"),
        ("nftsmc.sigma", "20"),
        ("nftsmc.xi", "0.01"),
        ("ftsmc.gamma1", "1"),
        ("ftsmc.gamma2", "1"),
        ("ftsmc.mu1", "1.2"),
        ("ftsmc.mu2", "1.4"),
        ("ftsmc.alpha", "0.6"),
        ("ftsmc.sigma1", "40"),
        ("ftsmc.sigma2", "50"),
    ];
    for (k, v) in want {
        assert_eq!(s.get(k).as_deref(), Some(*v), "{k}");
    }
    assert_eq!(s.traj.omega, [PI / 6.0, PI / 6.0, 0.2 * PI]);
    assert_eq!(s.traj.phase, [PI / 2.0; 3]);
    assert!(s.validate().is_ok());
}

#[test]
fn every_key_can_be_read_and_written_back() {
    let mut s = Scenario::paper();
    for p in PARAMS {
        let v = s
            .get(p.key)
            .unwrap_or_else(|| panic!("{} has no field", p.key));
        s.set(p.key, &v).unwrap_or_else(|e| panic!("{e}"));
    }
    assert_eq!(s, Scenario::paper());
}

#[test]
fn setting_by_key_reports_the_key() {
    let mut s = Scenario::paper();
    s.set("ftsmc.alpha", "0.75").unwrap();
    assert_eq!(s.ftsmc.alpha, [0.75; 3]);
    s.set("q0", "0.2,-0.3,pi/6").unwrap();
    assert_eq!(s.q0, [0.2, -0.3, PI / 6.0]);
    s.set("integrator", "rk4").unwrap();
    assert_eq!(s.integrator, Integrator::Rk4);
    let e = s.set("ftsmc.alpah", "0.5").unwrap_err();
    assert_eq!(e.key, "ftsmc.alpah");
    let e = s.set("alpha", "0.5").unwrap_err();
    assert!(e.message.contains("ftsmc.alpha"), "{e}");
    let e = s.set("smc.c", "banana").unwrap_err();
    assert_eq!(e.key, "smc.c");
    assert!(e.message.contains("banana"));
    let e = s.set("q0", "1e400").unwrap_err();
    assert_eq!(e.key, "q0");
    assert!(s
        .set("controllers", "smc,pid")
        .unwrap_err()
        .message
        .contains("pid"));
    assert!(s.set("preset", "nonesuch").is_err());
    assert_eq!(
        s.q0,
        [0.2, -0.3, PI / 6.0],
        "a failed set leaves the value alone"
    );
}

#[test]
fn validation_names_the_field() {
    let cases: &[(&str, &str, &str)] = &[
        ("ftsmc.alpha", "1.2", "ftsmc.alpha"),
        ("ftsmc.alpha", "0", "ftsmc.alpha"),
        ("nftsmc.l", "4", "nftsmc.l"),
        ("nftsmc.l", "7", "nftsmc.l"), // 7/3 > 2
        ("nftsmc.q", "5", "nftsmc.l"), // 5/5 = 1
        ("ftsmc.sigma1", "-5", "ftsmc.sigma1"),
        ("ftsmc.gamma1", "0", "ftsmc.gamma1"),
        ("smc.c", "0", "smc.c"),
        ("dt", "0", "dt"),
        ("t_end", "-1", "t_end"),
        ("plant.inertia_scale", "0", "plant.inertia_scale"),
        ("controllers", "", "controllers"),
        ("t_end", "3000", "t_end"), // 3e6 steps
    ];
    for (k, v, field) in cases {
        let mut s = Scenario::paper();
        s.set(k, v).unwrap();
        let errs = s.validate().expect_err(&format!("{k}={v} must be invalid"));
        assert!(errs.iter().any(|e| e.key == *field), "{k}={v}: {errs:?}");
    }
    // Σ = 0 is allowed (it may diverge, which is a result).
    let mut s = Scenario::paper();
    s.set("smc.sigma", "0").unwrap();
    s.set("ftsmc.sigma1", "0").unwrap();
    assert!(s.validate().is_ok());
}

#[test]
fn json_files_apply_on_top_of_their_preset_and_report_bad_keys() {
    let s = Scenario::from_json(r#"{"ftsmc": {"alpha": 0.7}, "q0": [0.1, 0.2, 0.3], "t_end": 5}"#)
        .unwrap();
    assert_eq!(s.ftsmc.alpha, [0.7; 3]);
    assert_eq!(s.q0, [0.1, 0.2, 0.3]);
    assert_eq!(s.smc.c, [2.0; 3]);
    let (s, errs) = Scenario::from_json_lenient(
        r#"{"ftsmc": {"alpha": 1.2, "gamma1": 2}, "bogus": 1, "smc": {"c": "x"}}"#,
    );
    let keys: Vec<_> = errs.iter().map(|e| e.key.as_str()).collect();
    assert!(
        keys.contains(&"ftsmc.alpha") && keys.contains(&"bogus") && keys.contains(&"smc.c"),
        "{keys:?}"
    );
    assert_eq!(s.ftsmc.gamma1, [2.0; 3], "the valid rest applies");
    assert_eq!(
        s.ftsmc.alpha, [0.6; 3],
        "the invalid value falls back to the preset"
    );
    assert!(s.validate().is_ok());
    let (_, errs) = Scenario::from_json_lenient("{\"t_end\": ");
    assert_eq!(errs[0].key, "json");
    let (_, errs) = Scenario::from_json_lenient("[1,2]");
    assert_eq!(errs[0].key, "json");
    // A complete export reads back identically.
    let mut s = Scenario::paper();
    s.set("smc.sigma", "12,13,14").unwrap();
    assert_eq!(Scenario::from_json(&s.to_json_pretty()).unwrap(), s);
}

#[test]
fn presets_are_valid_and_paper_comes_first() {
    let all = presets::all();
    assert_eq!(all[0].name, "paper");
    for p in all {
        assert!(p.scenario().validate().is_ok(), "{}", p.name);
        assert!(!p.title.is_empty() && !p.description.is_empty());
        assert_eq!(p.scenario().preset, p.name);
    }
}
