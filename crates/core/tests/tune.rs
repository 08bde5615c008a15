//! The auto-tuner: Nelder–Mead finds the minima of standard test functions within a stated
//! tolerance and budget and is deterministic for a seed; the tuning problem's cost, its
//! perturbed plants and its refused input.

#![allow(clippy::unwrap_used)]
use smclab_core::sweep::ErrorKind;
use smclab_core::tune::nelder_mead::{minimize, NelderMead, Options};
use smclab_core::tune::robust::{Perturbation, MODEL_FACTOR, TORQUE_FACTOR};
use smclab_core::tune::{Aggregate, Cost, Free, Problem, TuneSpec};
use smclab_core::{ControllerId, Scenario};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// x = lo + (hi − lo)·u on each axis.
fn to_box(u: &[f64], lo: f64, hi: f64) -> Vec<f64> {
    u.iter().map(|u| lo + (hi - lo) * u).collect()
}

fn rosenbrock(u: &[f64]) -> f64 {
    let x = to_box(u, -2.0, 2.0);
    (1.0 - x[0]).powi(2) + 100.0 * (x[1] - x[0] * x[0]).powi(2)
}

const CENTRE: [f64; 4] = [1.3, -2.1, 0.7, 3.3];

fn shifted_sphere(u: &[f64]) -> f64 {
    let x = to_box(u, -5.0, 5.0);
    x.iter().zip(CENTRE).map(|(x, c)| (x - c).powi(2)).sum()
}

fn opts(budget: usize, seed: u64) -> Options {
    Options {
        budget,
        seed,
        ..Default::default()
    }
}

#[test]
fn rosenbrock_within_1e_4_of_its_minimum_in_600_evaluations() {
    // Start at the classic (−1.2, 1): u = (0.2, 0.75) on [−2, 2]².
    for seed in [1, 2, 3] {
        let nm = minimize(rosenbrock, &[0.2, 0.75], opts(600, seed));
        let (u, f) = nm.best().unwrap();
        let x = to_box(u, -2.0, 2.0);
        assert!(nm.evaluations() <= 600);
        assert!(
            (x[0] - 1.0).abs() < 1e-4 && (x[1] - 1.0).abs() < 1e-4,
            "seed {seed}: {x:?}, f = {f:e}, {} evaluations",
            nm.evaluations()
        );
    }
}

#[test]
fn a_shifted_sphere_within_1e_5_in_4_dimensions_and_800_evaluations() {
    for seed in [1, 7] {
        let nm = minimize(shifted_sphere, &[0.5; 4], opts(800, seed));
        let x = to_box(nm.best().unwrap().0, -5.0, 5.0);
        for (x, c) in x.iter().zip(CENTRE) {
            assert!((x - c).abs() < 1e-5, "seed {seed}: {x} vs {c}");
        }
    }
    // A minimum outside the box: the search ends on its face.
    let nm = minimize(
        |u| (u[0] - 1.5).powi(2) + (u[1] - 0.3).powi(2),
        &[0.5, 0.5],
        opts(300, 1),
    );
    let u = nm.best().unwrap().0;
    assert!(u[0] == 1.0 && (u[1] - 0.3).abs() < 1e-5, "{u:?}");
}

#[test]
fn the_same_seed_gives_the_same_search_and_another_seed_another() {
    let a = minimize(rosenbrock, &[0.2, 0.75], opts(200, 42));
    let b = minimize(rosenbrock, &[0.2, 0.75], opts(200, 42));
    let bits = |nm: &NelderMead| nm.costs().iter().map(|c| c.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a), bits(&b));
    assert_eq!(a.best().unwrap().0, b.best().unwrap().0);
    let c = minimize(rosenbrock, &[0.2, 0.75], opts(200, 43));
    assert_ne!(bits(&a), bits(&c));
    // The first evaluation is the start either way.
    assert_eq!(a.costs()[0], c.costs()[0]);
}

#[test]
fn ask_and_tell_respects_the_budget_and_a_short_answer_ends_the_search() {
    let mut nm = NelderMead::new(&[0.5, 0.5, 0.5], opts(3, 1));
    let first = nm.ask();
    assert_eq!(
        first.len(),
        3,
        "the initial simplex (4 points) is cut to the budget"
    );
    nm.tell(&[1.0, 2.0, 3.0]);
    assert!(nm.is_done() && nm.ask().is_empty());
    assert_eq!(nm.best().unwrap().1, 1.0);
    let mut nm = NelderMead::new(&[0.5, 0.5], opts(100, 1));
    let _ = nm.ask();
    nm.tell(&[f64::NAN, 2.0]);
    assert!(nm.is_done());
    assert_eq!(nm.best().unwrap().1, 2.0, "NaN counts as +∞");
}

fn spec(free: &[(&str, &str)], cost: &str, budget: usize, robust: Option<usize>) -> TuneSpec {
    TuneSpec {
        free: free
            .iter()
            .map(|(k, r)| Free::parse("free", k, r).unwrap())
            .collect(),
        cost: Cost::parse("cost", cost).unwrap(),
        seed: 5,
        budget,
        robust,
        aggregate: Aggregate::Mean,
    }
}

fn short() -> Scenario {
    let mut s = Scenario::paper();
    s.set("t_end", "2").unwrap();
    s
}

#[test]
fn tuning_ftsmc_gains_lowers_the_cost_below_the_start_and_is_reproducible() {
    let free = [
        ("ftsmc.sigma1", "5:200"),
        ("ftsmc.sigma2", "5:200"),
        ("ftsmc.gamma1", "0.2:5"),
    ];
    let p = Problem::new(&spec(&free, "e=1,tv=0.1", 40, None), &short()).unwrap();
    assert_eq!(p.controller, ControllerId::Ftsmc);
    let u0 = p.start();
    // The paper's gains (40, 50, 1) exactly are the starting point, and cost Σ w = 1.1 there.
    let g = p.gains(&u0);
    assert_eq!(g[0].0, "ftsmc.sigma1");
    let values: Vec<f64> = g.iter().map(|(_, v)| *v).collect();
    assert_eq!(values, [40.0, 50.0, 1.0]);
    assert_eq!(p.evaluate(&u0).cost, 1.1);
    let run = |p: &Problem| minimize(|u| p.evaluate(u).cost, &p.start(), p.options());
    let nm = run(&p);
    let (u, best) = nm.best().unwrap();
    assert!(best < 1.0, "best cost {best}");
    assert_eq!(nm.evaluations(), 40);
    // The best point's scenario gives the same cost again, and the same seed the same gains.
    assert_eq!(p.evaluate(u).cost, best);
    let again = run(&p);
    assert_eq!(again.best().unwrap().0, u);
}

#[test]
fn robust_costs_use_the_seeded_perturbed_plants() {
    let plants = Perturbation::draw(20, 9);
    assert_eq!(plants, Perturbation::draw(20, 9));
    assert_ne!(plants, Perturbation::draw(20, 10));
    for p in &plants {
        for f in [p.inertia, p.gravity] {
            assert!((MODEL_FACTOR.0..MODEL_FACTOR.1).contains(&f));
        }
        for f in p.viscous.iter().chain(&p.coulomb).chain(&p.disturbance) {
            assert!((TORQUE_FACTOR.0..TORQUE_FACTOR.1).contains(f));
        }
    }
    let free = [("ftsmc.sigma1", "5:200")];
    let mut s = spec(&free, "e", 10, Some(3));
    let p = Problem::new(&s, &short()).unwrap();
    let scns = p.scenarios(&p.start());
    assert_eq!((scns.len(), p.runs_per_point()), (3, 3));
    let nominal = Problem::new(&spec(&free, "e", 10, None), &short()).unwrap();
    assert_eq!(
        (
            nominal.scenarios(&nominal.start()).len(),
            nominal.runs_per_point()
        ),
        (1, 1)
    );
    assert_eq!(scns[0], p.plants[0].apply(&p.scenario(&p.start())));
    assert_ne!(scns[0].plant, scns[1].plant);
    let e = p.evaluate(&p.start());
    assert!(
        e.worst >= e.mean && e.mean > 0.0 && e.cost == e.mean,
        "{e:?}"
    );
    assert!(
        (e.mean - 1.0).abs() > 1e-6,
        "the perturbed plants are not the base's"
    );
    s.aggregate = Aggregate::Worst;
    let w = Problem::new(&s, &short()).unwrap().evaluate(&p.start());
    assert_eq!((w.cost, w.mean), (e.worst, e.mean));
}

#[test]
fn bad_tuning_input_is_refused_by_name() {
    let free = |k: &str, r: &str| Free::parse("--free", k, r).map(|_| ()).unwrap_err();
    assert_eq!(
        free("ftsmc.sigma", "1:2").kind,
        ErrorKind::UnknownKey("ftsmc.sigma".into())
    );
    assert_eq!(
        free("preset", "1:2").kind,
        ErrorKind::NotNumeric("preset".into())
    );
    assert_eq!(
        free("smc.c", "2:1").kind,
        ErrorKind::EmptyRange { lo: 2.0, hi: 1.0 }
    );
    assert!(matches!(free("smc.c", "2").kind, ErrorKind::Malformed(_)));
    assert!(matches!(free("smc.c", "x:2").kind, ErrorKind::BadNumber(_)));
    let cost = |t: &str| Cost::parse("--cost", t).unwrap_err();
    assert!(matches!(cost("rms=1").kind, ErrorKind::UnknownMetric(m) if m.contains("'rms'")));
    assert!(matches!(cost("e=-1").kind, ErrorKind::BadNumber(m) if m.contains("weight of e")));
    assert!(matches!(cost("e=1,e=2").kind, ErrorKind::Malformed(m) if m.contains("twice")));
    assert!(matches!(cost("e=0").kind, ErrorKind::Malformed(_)));
    assert_eq!(Cost::parse("c", "e,tv=0.5").unwrap().terms.len(), 2);
    assert!(Aggregate::parse("--aggregate", "median").is_err());
    let problem = |s: &TuneSpec, scn: &Scenario| Problem::new(s, scn).map(|_| ()).unwrap_err();
    let twice = spec(&[("smc.c", "1:3"), ("smc.c", "1:4")], "e", 10, None);
    assert_eq!(
        problem(&twice, &short()).kind,
        ErrorKind::SameKey("smc.c".into())
    );
    let two = spec(&[("smc.c", "1:3"), ("ftsmc.sigma1", "1:4")], "e", 10, None);
    assert!(matches!(
        problem(&two, &short()).kind,
        ErrorKind::Controller(_)
    ));
    let none = spec(&[("plant.gravity_scale", "0.5:1.5")], "e", 10, None);
    assert!(matches!(
        problem(&none, &short()).kind,
        ErrorKind::Controller(_)
    ));
    let mut budget = spec(&[("smc.c", "1:3")], "e", 0, None);
    assert_eq!(problem(&budget, &short()).field, "budget");
    budget.budget = 10;
    budget.robust = Some(0);
    assert_eq!(problem(&budget, &short()).field, "robust");
    // A bound the scenario refuses, and a start that diverges.
    let alpha = spec(&[("ftsmc.alpha", "0.5:1.5")], "e", 10, None);
    assert!(
        matches!(problem(&alpha, &short()).kind, ErrorKind::InvalidValue { key, .. } if key == "ftsmc.alpha")
    );
    let mut wild = short();
    wild.set("dt", "0.01").unwrap();
    wild.set("ftsmc.sigma1", "1e5").unwrap();
    let s = spec(&[("ftsmc.sigma2", "1:100")], "e", 10, None);
    assert!(matches!(problem(&s, &wild).kind, ErrorKind::Start(_)));
}
