//! One job of a pool of workers (the browser's Web Workers, the CLI's threads): a scenario and a
//! controller in, how its run ended and its whole-run [`Summary`] out. A sweep cell
//! (`sweep::Plan::result_from`) and a tuning candidate (`tune::Problem::outcome_cost`) are both
//! computed from an [`Outcome`], so a cell computed by a worker is the cell the CLI computes.
//!
//! The scenario travels as its share-link fragment (`share::encode`): every number in it is the
//! shortest text that reads back as the same `f64` (Rust's `Display` and `parse` round-trip), so
//! the worker runs exactly the caller's scenario. The outcome travels as a flat list of `f64`s
//! ([`Outcome::to_floats`]), which a `Float64Array` carries bit for bit (JSON text would need
//! the round-trip promise of its parser too).

use crate::metrics::Summary;
use crate::registry::ControllerId;
use crate::run::Run;
use crate::scenario::Scenario;
use crate::{share, NJ};

/// The protocol's version: a worker that answers with another one is refused by the page
/// (a cached old worker beside a new page). Bump it with any change to the messages.
pub const PROTOCOL: u32 = 1;

/// This build of the core: a hash of its sources, the files compiled into it and the lock file
/// (`build.rs`). A worker reports it on start; the page refuses one of another build (the
/// numbers of a changed core could differ even when the protocol is the same).
pub const BUILD: &str = env!("SMCLAB_BUILD_ID");

/// How one run ended, reduced to what sweeps and the tuner read.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// `None` when nothing was logged (a run that diverged at its first step).
    pub summary: Option<Summary>,
    /// The time of divergence, if the run diverged.
    pub diverged_at: Option<f64>,
    /// The time of the last logged sample (`Run::t_last`).
    pub t_last: f64,
}

impl Outcome {
    pub fn of(run: &Run) -> Outcome {
        Outcome {
            summary: Summary::of(run),
            diverged_at: run.diverged().map(|(t, _)| t),
            t_last: run.t_last(),
        }
    }

    /// The flat form: `[version, has_summary, diverged?, diverged_at, t_last, fields…]` (see
    /// [`FLOATS`]). A settling time that is `None` is NaN (a real one is never NaN), a
    /// `diverged_reason` is not carried (the views show only where, not why).
    pub fn to_floats(&self) -> Vec<f64> {
        let mut v = Vec::with_capacity(FLOATS);
        v.push(f64::from(PROTOCOL));
        v.push(if self.summary.is_some() { 1.0 } else { 0.0 });
        v.push(if self.diverged_at.is_some() { 1.0 } else { 0.0 });
        v.push(self.diverged_at.unwrap_or(0.0));
        v.push(self.t_last);
        let zero = [0.0; NJ];
        let s = self.summary.as_ref();
        let arr = |f: fn(&Summary) -> [f64; NJ]| s.map_or(zero, f);
        for a in [
            arr(|s| s.mean_abs_error),
            arr(|s| s.mean_square_error),
            arr(|s| s.rms_error),
            arr(|s| s.max_abs_error),
            arr(|s| s.steady_max_abs_error),
            arr(|s| s.steady_rms_error),
            arr(|s| s.torque_total_variation),
            arr(|s| s.peak_torque),
            arr(|s| s.settling_time.map(|t| t.unwrap_or(f64::NAN))),
        ] {
            v.extend_from_slice(&a);
        }
        let w = s.map_or([0.0; 2], |s| s.steady_window);
        v.extend_from_slice(&w);
        v.push(s.map_or(0.0, |s| s.settle_tol));
        v.push(s.map_or(0.0, |s| s.samples as f64));
        v.push(s.map_or(0.0, |s| if s.diverged { 1.0 } else { 0.0 }));
        v.push(s.and_then(|s| s.diverged_at).unwrap_or(f64::NAN));
        v
    }

    /// Reads [`Outcome::to_floats`] back; an error names what is wrong (a list of another
    /// length or protocol, a flag that is not 0 or 1).
    pub fn from_floats(v: &[f64]) -> Result<Outcome, String> {
        if v.len() != FLOATS {
            return Err(format!(
                "an outcome has {FLOATS} numbers, this one {}",
                v.len()
            ));
        }
        if v[0] != f64::from(PROTOCOL) {
            return Err(format!(
                "the worker speaks protocol {}, the page {PROTOCOL}",
                v[0]
            ));
        }
        let flag = |i: usize, name: &str| match v[i] {
            0.0 => Ok(false),
            1.0 => Ok(true),
            x => Err(format!("the outcome's {name} flag is {x}, not 0 or 1")),
        };
        let has_summary = flag(1, "summary")?;
        let diverged_at = flag(2, "divergence")?.then_some(v[3]);
        let t_last = v[4];
        let mut at = 5;
        let mut arr = || {
            let a = [v[at], v[at + 1], v[at + 2]];
            at += NJ;
            a
        };
        let (mae, mse, rms, max, ss_max, ss_rms, tv, peak, settle) = (
            arr(),
            arr(),
            arr(),
            arr(),
            arr(),
            arr(),
            arr(),
            arr(),
            arr(),
        );
        let rest = &v[at..];
        let summary = has_summary.then(|| Summary {
            mean_abs_error: mae,
            mean_square_error: mse,
            rms_error: rms,
            max_abs_error: max,
            steady_window: [rest[0], rest[1]],
            steady_max_abs_error: ss_max,
            steady_rms_error: ss_rms,
            settling_time: settle.map(|t| (!t.is_nan()).then_some(t)),
            settle_tol: rest[2],
            torque_total_variation: tv,
            peak_torque: peak,
            samples: rest[3] as usize,
            diverged: rest[4] == 1.0,
            diverged_at: (!rest[5].is_nan()).then_some(rest[5]),
            diverged_reason: None,
        });
        Ok(Outcome {
            summary,
            diverged_at,
            t_last,
        })
    }
}

/// The length of [`Outcome::to_floats`]: 5 heads, 9 per-joint arrays, 6 scalars.
pub const FLOATS: usize = 5 + 9 * NJ + 6;

/// What a worker is asked: the scenario's fragment and the controller to run.
pub fn request(scn: &Scenario, controller: ControllerId) -> (String, &'static str) {
    (share::encode(scn), controller.as_str())
}

/// What a worker does with a request: decodes the scenario strictly (any rejected entry is an
/// error: the page only sends fragments it encoded), runs the controller to the end.
pub fn run(fragment: &str, controller: &str) -> Result<Outcome, String> {
    let id = ControllerId::ALL
        .into_iter()
        .find(|c| c.as_str() == controller)
        .ok_or_else(|| format!("no controller '{controller}'"))?;
    let decoded = share::decode(fragment);
    if let Some(e) = decoded.rejected.first() {
        return Err(format!("the job's scenario: {}: {}", e.key, e.message));
    }
    let run = crate::sim::simulate_metrics(&decoded.scenario, id).map_err(|e| {
        e.first().map_or_else(
            || "invalid scenario".to_string(),
            |e| format!("{}: {}", e.key, e.message),
        )
    })?;
    Ok(Outcome::of(&run))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn short(scn: &mut Scenario) {
        scn.set("t_end", "0.5").unwrap();
    }

    #[test]
    fn a_job_runs_exactly_the_scenario_it_was_sent() {
        let mut scn = Scenario::paper();
        short(&mut scn);
        // Numbers with long decimal expansions: they must survive the fragment exactly.
        scn.set("ftsmc.sigma1", &format!("{}", 1.0 / 3.0 * 100.0))
            .unwrap();
        scn.set("plant.inertia_scale", "1.1000000000000001")
            .unwrap();
        let (fragment, c) = request(&scn, ControllerId::Ftsmc);
        let by_job = run(&fragment, c).unwrap();
        let direct = Outcome::of(&crate::sim::simulate(&scn, ControllerId::Ftsmc).unwrap());
        assert_eq!(by_job, direct);
        assert!(by_job.summary.is_some());
    }

    #[test]
    fn the_flat_form_reads_back_bit_for_bit_with_and_without_a_summary() {
        let mut scn = Scenario::paper();
        short(&mut scn);
        let o = Outcome::of(&crate::sim::simulate(&scn, ControllerId::Smc).unwrap());
        let s = o.summary.as_ref().unwrap();
        // One joint that never settles, so the None of a settling time is carried too.
        let mut o2 = o.clone();
        o2.summary.as_mut().unwrap().settling_time[1] = None;
        for o in [
            o.clone(),
            o2,
            Outcome {
                summary: None,
                diverged_at: Some(0.25),
                t_last: 0.25,
            },
        ] {
            let back = Outcome::from_floats(&o.to_floats()).unwrap();
            let strip = |mut o: Outcome| {
                if let Some(s) = o.summary.as_mut() {
                    s.diverged_reason = None;
                }
                o
            };
            assert_eq!(back, strip(o));
        }
        assert_eq!(o.to_floats().len(), FLOATS);
        assert!(s.mean_abs_error[0] > 0.0);
    }

    #[test]
    fn a_diverged_run_keeps_its_time() {
        let mut scn = Scenario::paper();
        short(&mut scn);
        scn.set("dt", "0.01").unwrap();
        scn.set("ftsmc.sigma1", "1e5").unwrap();
        let o = run(&request(&scn, ControllerId::Ftsmc).0, "ftsmc").unwrap();
        assert!(o.diverged_at.unwrap() > 0.0);
        let back = Outcome::from_floats(&o.to_floats()).unwrap();
        assert_eq!(back.diverged_at, o.diverged_at);
    }

    #[test]
    fn the_build_id_is_a_hash_of_sixteen_hex_digits() {
        assert_eq!(BUILD.len(), 16);
        assert!(BUILD.bytes().all(|b| b.is_ascii_hexdigit()), "{BUILD}");
    }

    #[test]
    fn bad_requests_and_bad_answers_are_named() {
        assert!(run("v=1&preset=paper", "pid")
            .unwrap_err()
            .contains("'pid'"));
        let e = run("v=1&preset=paper&nosuch=1", "smc").unwrap_err();
        assert!(e.contains("nosuch"), "{e}");
        assert!(Outcome::from_floats(&[1.0; 3]).unwrap_err().contains("3"));
        let mut v = vec![0.0; FLOATS];
        v[0] = 99.0;
        assert!(Outcome::from_floats(&v)
            .unwrap_err()
            .contains("protocol 99"));
        v[0] = f64::from(PROTOCOL);
        v[1] = 0.5;
        assert!(Outcome::from_floats(&v)
            .unwrap_err()
            .contains("summary flag"));
    }
}
