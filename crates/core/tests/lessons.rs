//! Lessons (`assets/lessons/*.json`): every shipped lesson decodes, every step's scenario is
//! valid, and every numeric claim its steps state holds (what `smclab lesson check` runs); bad
//! lesson files are refused with errors naming the lesson, the step and the field.

#![allow(clippy::unwrap_used)]
use smclab_core::lesson::claim::{eq23_k_max, evaluate};
use smclab_core::lesson::{self, Lesson, LessonError};
use smclab_core::Scenario;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

#[test]
fn every_claim_of_every_shipped_lesson_holds() {
    let all = lesson::all();
    assert!(all.len() >= 3, "the three lessons of issue 11 are shipped");
    let mut claims = 0;
    let mut failed = Vec::new();
    for l in all {
        let l = l.unwrap_or_else(|e| panic!("{}", e[0]));
        for (i, step) in l.steps.iter().enumerate() {
            let mut outcomes = evaluate(&step.checks, &step.scenario);
            if let Some(t) = &step.try_this {
                outcomes.extend(evaluate(&t.checks, &t.scenario));
            }
            for o in outcomes {
                claims += 1;
                if !o.holds {
                    failed.push(format!(
                        "{}, step {}: {} ({})",
                        l.name,
                        i + 1,
                        o.claim,
                        o.detail
                    ));
                }
            }
        }
    }
    assert!(
        failed.is_empty(),
        "claims that do not hold:\n{}",
        failed.join("\n")
    );
    assert!(claims >= 30, "only {claims} claims");
}

#[test]
fn the_paper_lesson_has_its_six_steps() {
    let l = lesson::get("paper-in-six-steps").unwrap().unwrap();
    assert_eq!(l.title, "The paper in six steps");
    assert_eq!(l.steps.len(), 6);
    assert_eq!(l.steps[0].scenario.preset, "chattering");
    assert_eq!(l.steps[5].scenario.preset, "eq23-violated");
    // The step's link: the scenario's fragment, then its view keys.
    let f = l.steps[0].fragment();
    assert!(f.starts_with("v=1&preset=chattering"), "{f}");
    assert!(
        f.contains("&view.joints=1") && f.contains("&view.t=2"),
        "{f}"
    );
    let t = l.steps[0].try_this.as_ref().unwrap();
    assert_eq!(t.set, vec![("smc.sigma".to_string(), "5".to_string())]);
    assert_eq!(t.scenario.smc.sigma, [5.0; 3]);
}

#[test]
fn a_claim_that_is_false_is_reported_as_such() {
    let text = r#"{"title": "t", "summary": "s", "steps": [{"title": "a", "text": "b",
        "scenario": {"preset": "paper", "t_end": 2},
        "checks": [{"claim": "SMC beats FTSMC", "lt": ["smc.E1", "ftsmc.E1"]},
                   {"claim": "FTSMC beats SMC", "lt": ["ftsmc.E1", "smc.E1"]}]}]}"#;
    let l = Lesson::from_json("x", text).unwrap();
    let o = evaluate(&l.steps[0].checks, &l.steps[0].scenario);
    assert!(!o[0].holds, "{:?}", o[0]);
    assert!(o[1].holds, "{:?}", o[1]);
    assert!(
        o[0].detail.starts_with("smc.E1 = ") && o[0].detail.contains(" < ftsmc.E1 = "),
        "{}",
        o[0].detail
    );
}

#[test]
fn eq23_k_max_is_the_edge_of_eq23() {
    let mut g = Scenario::paper().ftsmc;
    // Σ1 = 40, Σ2 = 50: 160K² + 8200K − 4000 = 0 → K ≈ 0.4833.
    let k = eq23_k_max(&g, 0);
    assert!((k - 0.48331).abs() < 1e-4, "{k}");
    assert!(g.satisfies_eq23(0, k * 0.999) && !g.satisfies_eq23(0, k * 1.001));
    g.sigma1 = [3.0; 3];
    g.sigma2 = [2.0; 3];
    let k = eq23_k_max(&g, 2);
    assert!((k - 0.2158).abs() < 1e-3, "{k}");
}

fn errors(text: &str) -> Vec<String> {
    Lesson::from_json("bad", text)
        .unwrap_err()
        .iter()
        .map(LessonError::to_string)
        .collect()
}

fn with_step(step: &str) -> String {
    format!(
        r#"{{"title": "t", "summary": "s", "steps": [{{"title": "a", "text": "b", "scenario": {{"preset": "paper"}}}}, {step}]}}"#
    )
}

#[test]
fn bad_lessons_are_refused_naming_lesson_step_and_field() {
    let cases: &[(String, &str)] = &[
        ("[]".into(), "lesson 'bad': expected a JSON object"),
        (r#"{"title": "t", "summary": "s"}"#.into(), "lesson 'bad', steps: missing"),
        (r#"{"title": "t", "summary": "s", "steps": []}"#.into(), "lesson 'bad', steps: no steps"),
        (r#"{"title": "t", "title": "u", "summary": "s", "steps": []}"#.into(), "lesson 'bad', title: given more than once"),
        (r#"{"titel": "t", "summary": "s", "steps": [1]}"#.into(), "lesson 'bad', title: missing"),
        (r#"{"titel": "t", "summary": "s", "steps": [1]}"#.into(), "lesson 'bad', titel: unknown field"),
        (r#"{"title": "t", "summary": "s", "steps": [1]}"#.into(), "lesson 'bad', step 1: expected a JSON object"),
        (with_step(r#"{"title": "a", "text": "b"}"#), "lesson 'bad', step 2, scenario: missing"),
        (with_step(r#"{"title": "a", "text": "", "scenario": {}}"#), "lesson 'bad', step 2, text: is empty"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {"preset": "nope"}}"#), "lesson 'bad', step 2, scenario.preset: unknown preset 'nope'"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {"ftsmc.alpha": 1.2}}"#), "lesson 'bad', step 2, scenario.ftsmc.alpha:"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {"smc.sigmaa": 1}}"#), "lesson 'bad', step 2, scenario.smc.sigmaa: unknown key"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {}, "view": {"view.colour": "red"}}"#), "lesson 'bad', step 2, view.view.colour: unknown view key"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {}, "view": {"view.t": -1}}"#), "lesson 'bad', step 2, view.view.t: expected a playback time"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {}, "view": {"view.zoom": "3:1"}}"#), "lesson 'bad', step 2, view.view.zoom: expected a time window"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {}, "try": {"text": "x"}}"#), "lesson 'bad', step 2, try.set: missing"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {}, "try": {"text": "x", "set": {"smc.c": -1}}}"#), "lesson 'bad', step 2, try.set.smc.c:"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {}, "checks": {}}"#), "lesson 'bad', step 2, checks: expected a list of claims"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {}, "checks": [{"claim": "c", "lt": ["smc.E1"]}]}"#), "lesson 'bad', step 2, checks[0].lt: expected two operands"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {}, "checks": [{"claim": "c", "lt": ["smc.E4", 1]}]}"#), "lesson 'bad', step 2, checks[0].lt[0]: 'E4': a metric ends with its joint"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {}, "checks": [{"claim": "c", "gt": [1, "pid.E1"]}]}"#), "lesson 'bad', step 2, checks[0].gt[1]: unknown controller 'pid'"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {}, "checks": [{"claim": "c", "gt": [1, "smc.rms1"]}]}"#), "lesson 'bad', step 2, checks[0].gt[1]: unknown metric 'rms'"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {}, "checks": [{"claim": "c", "gt": [1, "smc.eq23_k1"]}]}"#), "eq23_k is a property of FTSMC's gains"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {"controllers": "ftsmc"}, "checks": [{"claim": "c", "lt": ["ftsmc.E1", "smc.E1"]}]}"#), "lesson 'bad', step 2, checks[0].lt[1]: 'smc.E1': SMC is not among the step's controllers"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {}, "checks": [{"claim": "c", "lt": [1, 2], "gt": [1, 2]}]}"#), "lesson 'bad', step 2, checks[0]: give exactly one of lt, gt"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {}, "checks": [{"claim": "c", "lt": [1, 2], "factor": 0}]}"#), "lesson 'bad', step 2, checks[0].factor: expected a positive number"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {}, "checks": [{"lt": [1, 2]}]}"#), "lesson 'bad', step 2, checks[0].claim: missing"),
        (with_step(r#"{"title": "a", "text": "b", "scenario": {}, "chex": []}"#), "lesson 'bad', step 2, chex: unknown field (expected one of: title, text, scenario, view, try, checks)"),
    ];
    for (text, want) in cases {
        let got = errors(text);
        assert!(
            got.iter().any(|e| e.starts_with(want) || e.contains(want)),
            "{text}\nwant: {want}\ngot: {got:#?}"
        );
    }
}

#[test]
fn a_valid_second_step_after_a_broken_first_is_still_checked() {
    // Every problem is reported, not only the first.
    let text = with_step(
        r#"{"title": "a", "text": "b", "scenario": {"smc.c": -1}, "view": {"view.t": "x"}}"#,
    );
    let got = errors(&text);
    assert_eq!(got.len(), 2, "{got:#?}");
}
