//! The tune on the native pool against the CLI's loop (`smclab tune`) on this thread.

use super::*;
use smclab_core::tune::nelder_mead::minimize;
use smclab_core::tune::{Aggregate, Cost, Free};

fn spec(robust: Option<usize>) -> TuneSpec {
    TuneSpec {
        free: vec![
            Free::parse("free", "ftsmc.sigma1", "10:100").unwrap(),
            Free::parse("free", "ftsmc.sigma2", "10:100").unwrap(),
        ],
        cost: Cost::parse("cost", "e=1,tv=0.1").unwrap(),
        seed: 7,
        budget: 12,
        robust,
        aggregate: Aggregate::Worst,
    }
}

/// The scenario of the tests: the paper's over 0.3 s.
pub(crate) fn base() -> Scenario {
    let mut s = Scenario::paper();
    s.t_end = 0.3;
    s
}

/// The CLI's loop (`smclab tune`) on [`base`], on this thread: every cost, the best gains.
pub(crate) fn reference(spec: &TuneSpec) -> (Vec<f64>, Vec<(&'static str, f64)>) {
    let p = Problem::new(spec, &base()).unwrap();
    let nm = minimize(|u| p.evaluate(u).cost, &p.start(), p.options());
    let (u, _) = nm.best().unwrap();
    (nm.costs().to_vec(), p.gains(u))
}

/// Polls and pumps, a millisecond apart, until `done` (at most 20 s: a stuck tune fails).
fn pump_until(job: &mut TuneJob, pool: &mut Pool, done: impl Fn(&TuneJob) -> bool) {
    for _ in 0..20_000 {
        let got = pool.poll();
        job.pump(pool, got);
        if done(job) {
            return;
        }
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
    panic!("the tune did not get there: {:?}", job.state);
}

fn run(job: &mut TuneJob, pool: &mut Pool) {
    pump_until(job, pool, |j| {
        matches!(
            j.state,
            TuneState::Done | TuneState::Failed | TuneState::Stopped
        )
    });
}

#[test]
fn the_pool_finds_the_gains_the_cli_finds_for_a_seed() {
    for robust in [None, Some(3)] {
        let s = spec(robust);
        let (costs, gains) = reference(&s);
        let mut pool = Pool::new(&egui::Context::default());
        let mut job = TuneJob::new(&s, &base(), &mut pool).unwrap();
        assert_eq!(job.state, TuneState::Starting);
        run(&mut job, &mut pool);
        assert_eq!(job.state, TuneState::Done, "{:?}", job.error);
        let got: Vec<f64> = job.evaluations.iter().map(|e| e.cost).collect();
        assert_eq!(got, costs, "robust {robust:?}");
        assert_eq!(job.best().unwrap().0, gains);
        // The best cost never rises from one generation to the next.
        assert!(job.history.windows(2).all(|w| w[1] <= w[0]));
        let scn = job.best_scenario().unwrap();
        assert_eq!(scn.controllers, base().controllers);
        assert_eq!(scn.ftsmc.sigma1[0], gains[0].1);
    }
}

#[test]
fn as_the_pools_feeder_it_runs_to_the_end_without_a_pump() {
    use crate::platform::pool::SharedFeeder;
    use std::{cell::RefCell, rc::Rc};
    let s = spec(Some(2));
    let (costs, gains) = reference(&s);
    let mut pool = Pool::new(&egui::Context::default());
    let job = Rc::new(RefCell::new(TuneJob::new(&s, &base(), &mut pool).unwrap()));
    pool.set_feeder(Some(Rc::clone(&job) as SharedFeeder));
    for _ in 0..20_000 {
        // What finishes goes to the feeder, which sends the next batch itself.
        assert_eq!(pool.poll(), Vec::new());
        if job.borrow().state == TuneState::Done {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
    let job = job.borrow();
    assert_eq!(job.state, TuneState::Done, "{:?}", job.error);
    let got: Vec<f64> = job.evaluations.iter().map(|e| e.cost).collect();
    assert_eq!(got, costs);
    assert_eq!(job.best().unwrap().0, gains);
}

#[test]
fn what_lands_while_the_feeder_is_borrowed_goes_to_poll() {
    use crate::platform::pool::SharedFeeder;
    use std::{cell::RefCell, rc::Rc};
    let s = spec(None);
    let mut pool = Pool::new(&egui::Context::default());
    let job = Rc::new(RefCell::new(TuneJob::new(&s, &base(), &mut pool).unwrap()));
    pool.set_feeder(Some(Rc::clone(&job) as SharedFeeder));
    let held = job.borrow_mut();
    let mut got = Vec::new();
    for _ in 0..5_000 {
        got.extend(pool.poll());
        if !got.is_empty() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
    drop(held);
    assert_eq!(got.len(), 1, "the starting run, returned to the caller");
    assert_eq!(got[0].id, START);
    job.borrow_mut().pump(&mut pool, got);
    assert_eq!(job.borrow().state, TuneState::Running);
}

#[test]
fn stop_and_resume_reach_the_same_result() {
    let s = spec(None);
    let (costs, _) = reference(&s);
    let mut pool = Pool::new(&egui::Context::default());
    let mut job = TuneJob::new(&s, &base(), &mut pool).unwrap();
    // Run until the first batch has been told, then stop.
    pump_until(&mut job, &mut pool, |j| !j.history.is_empty());
    job.stop();
    for _ in 0..50 {
        let got = pool.poll();
        job.pump(&mut pool, got);
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    assert_eq!(job.state, TuneState::Stopped);
    let held = job.evaluations.len();
    assert!(held < costs.len());
    job.resume();
    run(&mut job, &mut pool);
    let got: Vec<f64> = job.evaluations.iter().map(|e| e.cost).collect();
    assert_eq!(got, costs);
}

#[test]
fn a_tune_interrupted_mid_batch_sends_the_missing_runs_again_on_resume() {
    let s = spec(Some(2));
    let (costs, _) = reference(&s);
    let mut pool = Pool::new(&egui::Context::default());
    let mut job = TuneJob::new(&s, &base(), &mut pool).unwrap();
    pump_until(&mut job, &mut pool, |j| j.state != TuneState::Starting);
    job.pump(&mut pool, Vec::new());
    assert!(job.batch.is_some(), "a batch is out");
    pool.cancel();
    job.interrupted();
    assert_eq!(job.state, TuneState::Stopped);
    job.resume();
    run(&mut job, &mut pool);
    let got: Vec<f64> = job.evaluations.iter().map(|e| e.cost).collect();
    assert_eq!(got, costs);
}

#[test]
fn a_spec_the_core_refuses_is_named() {
    let mut s = spec(None);
    s.free.clear();
    let mut pool = Pool::new(&egui::Context::default());
    let e = TuneJob::new(&s, &base(), &mut pool).err().unwrap();
    assert!(e.contains("free"), "{e}");
}
