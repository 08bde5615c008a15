//! Sweeps: the order of the cells, sharding, the axes, the text form, refused input, and that a
//! cell is the single run of its scenario.

#![allow(clippy::unwrap_used)]
use smclab_core::objective::{Measure, Metric};
use smclab_core::sweep::{
    coarse_to_fine, codec, Axis, CellStatus, ErrorKind, GridCell, Plan, Scale, Shard, Sweep,
    SweepError, MAX_STEPS,
};
use smclab_core::{metrics::Summary, simulate, ControllerId, Scenario};
use std::collections::HashSet;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

fn axis(text: &str) -> Axis {
    Axis::parse("x", text, Scale::Linear).unwrap()
}

fn kind(r: Result<impl std::fmt::Debug, SweepError>) -> ErrorKind {
    r.unwrap_err().kind
}

#[test]
fn the_order_visits_every_cell_once_coarse_to_fine() {
    let mut sizes: Vec<(usize, usize)> = (1..=17)
        .flat_map(|nx| [1, 2, 3, 8, 9, 16].map(|ny| (nx, ny)))
        .collect();
    sizes.extend([(64, 64), (256, 1), (1, 256), (33, 64), (256, 256)]);
    for (nx, ny) in sizes {
        let order = coarse_to_fine(nx, ny);
        assert_eq!(order.len(), nx * ny, "{nx}×{ny}");
        let set: HashSet<GridCell> = order.iter().copied().collect();
        assert_eq!(set.len(), nx * ny, "{nx}×{ny}: a cell twice");
        assert!(order.iter().all(|c| c.ix < nx && c.iy < ny));
        assert_eq!(order[0], GridCell { ix: 0, iy: 0 });
        // Coarse to fine: each cell's coarseness (the largest power of two dividing both its
        // indices, capped by the grid) never increases along the order.
        let top = (nx.max(ny) as u64).next_power_of_two() as usize;
        let level = |c: &GridCell| {
            let mut s = top;
            while s > 1 && (!c.ix.is_multiple_of(s) || !c.iy.is_multiple_of(s)) {
                s /= 2;
            }
            s
        };
        assert!(
            order.windows(2).all(|w| level(&w[0]) >= level(&w[1])),
            "{nx}×{ny}: not coarse to fine"
        );
    }
    // A 64 × 64 grid shows its 8 × 8 map (every 8th cell) after the first 64 cells.
    let first: HashSet<GridCell> = coarse_to_fine(64, 64)[..64].iter().copied().collect();
    let every_8th: HashSet<GridCell> = (0..8)
        .flat_map(|iy| {
            (0..8).map(move |ix| GridCell {
                ix: 8 * ix,
                iy: 8 * iy,
            })
        })
        .collect();
    assert_eq!(first, every_8th);
}

#[test]
fn shards_are_disjoint_and_concatenate_to_the_whole() {
    for len in [0, 1, 5, 64, 4096, 65536] {
        for n in [1, 2, 3, 7, 64, 100] {
            let mut next = 0;
            for i in 1..=n {
                let r = Shard { index: i, count: n }.range(len);
                assert_eq!(r.start, next, "len {len}, shard {i}/{n}");
                next = r.end;
            }
            assert_eq!(next, len);
        }
    }
    assert_eq!(
        Shard::parse("shard", "2/8"),
        Ok(Shard { index: 2, count: 8 })
    );
    for bad in [
        "0/4",
        "5/4",
        "1/0",
        "1",
        "a/b",
        "-1/4",
        "1/4/2",
        " 1/4",
        "1/99999999999",
    ] {
        assert!(
            matches!(kind(Shard::parse("shard", bad)), ErrorKind::Shard(_)),
            "{bad} accepted"
        );
    }
}

#[test]
fn axes_include_both_ends_and_space_linearly_or_by_ratio() {
    let lin = axis("ftsmc.sigma1:10:100:10");
    assert_eq!(lin.values()[..3], [10.0, 20.0, 30.0]);
    assert_eq!(lin.value(9), 100.0);
    let log = Axis::parse("x", "ftsmc.sigma1:1:1000:4", Scale::Log).unwrap();
    let v = log.values();
    assert_eq!((v[0], v[3]), (1.0, 1000.0));
    for (got, want) in v.iter().zip([1.0, 10.0, 100.0, 1000.0]) {
        assert!((got / want - 1.0).abs() < 1e-14, "{v:?}");
    }
    // A per-axis scale overrides the default; one value is LO.
    assert_eq!(axis("smc.c:1:100:3:log").value(1), 10.000000000000002);
    assert_eq!(axis("smc.c:1:2:1").values(), [1.0]);
    assert_eq!(axis("smc.c:pi/6:1:2").lo, std::f64::consts::PI / 6.0);
}

#[test]
fn bad_axes_and_metrics_are_refused_by_name() {
    let parse = |t: &str| Axis::parse("x", t, Scale::Linear);
    let log = |t: &str| Axis::parse("x", t, Scale::Log);
    assert_eq!(
        kind(parse("ftsmc.sigma9:1:2:3")),
        ErrorKind::UnknownKey("ftsmc.sigma9".into())
    );
    assert_eq!(
        kind(parse("controllers:1:2:3")),
        ErrorKind::NotNumeric("controllers".into())
    );
    assert_eq!(
        kind(parse("integrator:1:2:3")),
        ErrorKind::NotNumeric("integrator".into())
    );
    assert_eq!(
        kind(parse("smc.c:2:2:3")),
        ErrorKind::EmptyRange { lo: 2.0, hi: 2.0 }
    );
    assert_eq!(
        kind(parse("smc.c:3:2:3")),
        ErrorKind::EmptyRange { lo: 3.0, hi: 2.0 }
    );
    assert_eq!(
        kind(log("smc.c:0:2:3")),
        ErrorKind::LogNotPositive { lo: 0.0 }
    );
    assert_eq!(
        kind(parse("smc.c:-1:2:3:log")),
        ErrorKind::LogNotPositive { lo: -1.0 }
    );
    assert_eq!(kind(parse("smc.c:1:2:0")), ErrorKind::Steps("0".into()));
    assert_eq!(kind(parse("smc.c:1:2:257")), ErrorKind::Steps("257".into()));
    assert!(parse(&format!("smc.c:1:2:{MAX_STEPS}")).is_ok());
    for n in ["", "1.5", "-3", "1e2", "99999999999"] {
        assert!(
            matches!(kind(parse(&format!("smc.c:1:2:{n}"))), ErrorKind::Steps(_)),
            "N={n}"
        );
    }
    assert!(matches!(kind(parse("smc.c:one:2:3")), ErrorKind::BadNumber(m) if m.starts_with("LO")));
    assert!(matches!(kind(parse("smc.c:1:inf:3")), ErrorKind::BadNumber(m) if m.starts_with("HI")));
    for t in [
        "smc.c:1:2",
        "smc.c:1:2:3:cubic",
        "smc.c",
        "smc.c:1:2:3:log:x",
    ] {
        assert!(matches!(kind(parse(t)), ErrorKind::Malformed(_)), "{t}");
    }
    let e = parse("ftsmc.sigma9:1:2:3").unwrap_err().to_string();
    assert!(e.starts_with("x: unknown key 'ftsmc.sigma9'"), "{e}");
    let e = parse("smc.c:1:2:300").unwrap_err().to_string();
    assert!(e.contains("from 1 to 256") && e.contains("'300'"), "{e}");
    let err = Metric::parse("rms").unwrap_err();
    assert!(err.contains("unknown metric 'rms'"), "{err}");
    let same = Sweep::new(
        axis("smc.c:1:2:2"),
        axis("smc.c:1:3:2"),
        Metric::all(Measure::MeanAbs),
    );
    assert_eq!(kind(same), ErrorKind::SameKey("smc.c".into()));
}

#[test]
fn a_plan_refuses_grid_values_the_scenario_refuses_and_ambiguous_controllers() {
    let base = Scenario::paper();
    let m = Metric::all(Measure::MeanAbs);
    // α must stay below 1: the first cell past it (α = 0.5 + 0.7·5/7 = 1) is named.
    let s = Sweep::new(
        axis("ftsmc.alpha:0.5:1.2:8"),
        axis("ftsmc.sigma1:10:20:2"),
        m,
    )
    .unwrap();
    let e = Plan::new(&s, &base).unwrap_err();
    assert_eq!(e.field, "x");
    assert!(
        matches!(&e.kind, ErrorKind::InvalidValue { key, message } if key == "ftsmc.alpha" && message.contains("(at ftsmc.alpha=1, ftsmc.sigma1=10)")),
        "{e}"
    );
    let s = Sweep::new(axis("smc.c:1:2:2"), axis("ftsmc.sigma1:10:20:2"), m).unwrap();
    assert!(
        matches!(kind(Plan::new(&s, &base)), ErrorKind::Controller(m) if m.contains("smc and ftsmc"))
    );
    // Keys of no controller: the base must run one.
    let s = Sweep::new(
        axis("plant.inertia_scale:0.8:1.2:2"),
        axis("t_end:1:2:2"),
        m,
    )
    .unwrap();
    assert!(matches!(
        kind(Plan::new(&s, &base)),
        ErrorKind::Controller(_)
    ));
    let mut one = base.clone();
    one.controllers = vec![ControllerId::Nftsmc];
    assert_eq!(
        Plan::new(&s, &one).unwrap().controller,
        ControllerId::Nftsmc
    );
}

#[test]
fn the_text_form_reads_back_and_is_strict() {
    let s = Sweep::new(
        Axis::parse("x", "ftsmc.sigma1:10:100:64", Scale::Log).unwrap(),
        axis("ftsmc.sigma2:0.5:2:3"),
        Metric::parse("tv2").unwrap(),
    )
    .unwrap();
    let text = codec::encode(&s);
    assert_eq!(
        text,
        "sweep.x=ftsmc.sigma1:10:100:64:log&sweep.y=ftsmc.sigma2:0.5:2:3:lin&sweep.metric=tv2"
    );
    let link = format!("http://h/#v=1&preset=paper&{text}&ftsmc.alpha=0.7");
    let (back, rest) = codec::from_fragment(&link).unwrap();
    assert_eq!(back, Some(s.clone()));
    assert_eq!(rest, "v=1&preset=paper&ftsmc.alpha=0.7");
    assert_eq!(
        codec::from_fragment("#v=1&preset=paper").unwrap(),
        (None, "v=1&preset=paper".into())
    );
    // Percent-encoded entries read as they are.
    let (back, _) = codec::from_fragment(&text.replace(':', "%3A")).unwrap();
    assert_eq!(back, Some(s));
    for (bad, field) in [
        ("sweep.x=ftsmc.sigma1:10:100:64:log&sweep.metric=e", "sweep.y"),
        ("sweep.x=smc.c:1:2:3:lin&sweep.y=smc.sigma:1:2:3:lin", "sweep.metric"),
        ("sweep.x=smc.c:1:2:3:lin&sweep.x=smc.c:1:2:3:lin&sweep.y=smc.sigma:1:2:3:lin&sweep.metric=e", "sweep.x"),
        ("sweep.x=smc.c:1:2:3&sweep.y=smc.sigma:1:2:3:lin&sweep.metric=e", "sweep.x"),
        ("sweep.x=smc.c:1:2:3:lin&sweep.y=smc.sigma:1:2:3:lin&sweep.metric=e&sweep.z=1", "sweep.z"),
        ("sweep.x=smc.c:1:2:3:lin&sweep.y=smc.sigma:1:2:0:lin&sweep.metric=e", "sweep.y"),
        ("sweep.x=smc.c:1:2:3:lin&sweep.y=smc.sigma:1:2:3:lin&sweep.metric=E", "sweep.metric"),
        ("sweep.x=smc.c:1:2:3:lin&sweep.y=smc.sigma:1:2:3:lin&sweep.metric=e%zz", "sweep.metric"),
    ] {
        let e = codec::from_fragment(bad).unwrap_err();
        assert_eq!(e.field, field, "{bad}: {e}");
    }
}

/// A short scenario for the runs below (1 s, so the browser's run of these tests stays quick).
fn short() -> Scenario {
    let mut s = Scenario::paper();
    s.set("t_end", "1").unwrap();
    s
}

#[test]
fn a_cell_is_the_single_run_of_its_scenario_bit_for_bit() {
    let s = Sweep::new(
        axis("ftsmc.sigma1:10:100:3"),
        Axis::parse("y", "ftsmc.alpha:0.3:0.9:2", Scale::Log).unwrap(),
        Metric::parse("e2").unwrap(),
    )
    .unwrap();
    let plan = Plan::new(&s, &short()).unwrap();
    assert_eq!(plan.controller, ControllerId::Ftsmc);
    let cell = GridCell { ix: 1, iy: 0 };
    let got = plan.evaluate(cell).unwrap();
    // The same scenario by hand, as `smclab run --set` builds it.
    let mut scn = short();
    scn.set("ftsmc.sigma1", "55").unwrap();
    scn.set("ftsmc.alpha", "0.3").unwrap();
    scn.set("controllers", "ftsmc").unwrap();
    assert_eq!(plan.scenario(cell), scn);
    let want = Summary::of(&simulate(&scn, ControllerId::Ftsmc).unwrap()).unwrap();
    assert_eq!((got.x, got.y), (55.0, 0.3));
    assert_eq!(got.status, CellStatus::Ok);
    assert_eq!(
        got.value.map(f64::to_bits),
        Some(want.mean_abs_error[1].to_bits())
    );
    assert_eq!(got.mean_abs_error, Some(want.mean_abs_error));
    assert_eq!(
        got.torque_total_variation,
        Some(want.torque_total_variation)
    );
    // Another cell is another run.
    let other = plan.evaluate(GridCell { ix: 0, iy: 1 }).unwrap();
    assert_ne!(other.value, got.value);
}

#[test]
fn diverged_cells_are_flagged_without_a_value() {
    let mut base = short();
    base.set("dt", "0.01").unwrap();
    let s = Sweep::new(
        Axis::parse("x", "ftsmc.sigma1:10:1e5:2", Scale::Log).unwrap(),
        axis("ftsmc.sigma2:40:50:1"),
        Metric::parse("e").unwrap(),
    )
    .unwrap();
    let plan = Plan::new(&s, &base).unwrap();
    let calm = plan.evaluate(GridCell { ix: 0, iy: 0 }).unwrap();
    assert_eq!(calm.status, CellStatus::Ok);
    assert!(calm.value.unwrap().is_finite());
    let wild = plan.evaluate(GridCell { ix: 1, iy: 0 }).unwrap();
    assert_eq!(wild.status, CellStatus::Diverged);
    assert_eq!((wild.value, wild.mean_abs_error), (None, None));
    assert!(wild.diverged_at.unwrap() > 0.0);
    // The settling time of a run that does not settle within 1 s is undefined, not a number.
    let s = Sweep::new(
        axis("ftsmc.sigma1:10:20:1"),
        axis("ftsmc.sigma2:40:50:1"),
        Metric::parse("settle").unwrap(),
    )
    .unwrap();
    let r = Plan::new(&s, &short())
        .unwrap()
        .evaluate(GridCell { ix: 0, iy: 0 })
        .unwrap();
    assert_eq!((r.status, r.value), (CellStatus::Undefined, None));
}

#[test]
fn a_cell_from_a_workers_outcome_equals_the_cell_run_here() {
    // What the browser's workers do: the cell's scenario as a fragment, run by `job::run`, its
    // outcome carried as floats and read back, then the cell's result from it.
    use smclab_core::job;
    let s = Sweep::new(
        axis("ftsmc.sigma1:10:100:3"),
        axis("ftsmc.sigma2:10:100:2"),
        Metric::parse("tv").unwrap(),
    )
    .unwrap();
    let plan = Plan::new(&s, &short()).unwrap();
    for &cell in plan.order() {
        let (fragment, c) = job::request(&plan.scenario(cell), plan.controller);
        let floats = job::run(&fragment, c).unwrap().to_floats();
        let outcome = job::Outcome::from_floats(&floats).unwrap();
        assert_eq!(
            plan.result_from(cell, &outcome),
            plan.evaluate(cell).unwrap()
        );
    }
}
