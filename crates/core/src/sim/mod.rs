//! The simulation loop: one controller on the true plant, integrated at a fixed step, logged at
//! every major step. Resumable ([`Simulator::advance`]) so a UI can spread a long run over frames.

use crate::controller::Controller;
use crate::integrator::Integrator;
use crate::model::{solve_sym3, ModelCoeffs, Puma560, Trig};
use crate::params::ParamError;
use crate::plant::{friction_and_disturbance, Disturbance, Friction};
mod realistic;

use crate::registry::{AnyController, ControllerId};
pub use crate::run::Logging;
use crate::run::{Run, RunStatus};
use crate::scenario::Scenario;
use crate::trajectory::{Desired, Phase, StageRotations, Trajectory};
use crate::NJ;
use nalgebra::Vector3;
pub use realistic::{saturate, Extras, Held};

/// A run is declared diverged when a joint rate exceeds this (rad/s)…
pub const RATE_LIMIT: f64 = 1e3;
/// …or a joint angle exceeds this (rad), or the state or torque is not finite.
pub const ANGLE_LIMIT: f64 = 1e4;

/// Most samples a run logs: a longer horizon logs every k-th step (k = ⌈steps/(MAX_SAMPLES−1)⌉),
/// so a run's memory stays below ≈ 25 MB (≈ 250 bytes a sample); the paper's 30 s at 1 ms
/// (30 001 samples) logs every step. Whole-run metrics cover every step ([`Run::totals`]).
pub const MAX_SAMPLES: usize = 100_001;

/// State y = (θ, θ̇, z).
pub type State = [f64; 3 * NJ];

/// What is logged besides the state at a major step.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Aux {
    pub qd: [f64; NJ],
    pub dqd: [f64; NJ],
    /// Applied torque, and the controller's commanded torque (equal without actuator limits).
    pub tau: [f64; NJ],
    pub tau_cmd: [f64; NJ],
    pub s: [f64; NJ],
    /// The lumped perturbation D = −M̂⁻¹Δu (eqs. 2–5) = θ̈ − w (only when logging).
    pub d: [f64; NJ],
}

/// The closed loop: controller, nominal model, true plant. Pure function of (t, y).
#[derive(Clone, Debug)]
pub struct ClosedLoop {
    pub controller: AnyController,
    /// The controllers' nominal model M̂, Q̂, Ĝ.
    pub model: ModelCoeffs,
    /// True plant = nominal × these (EQUATIONS.md: Δu = ΔM θ̈ + ΔQ θ̇ + ΔG + fr + δd).
    pub inertia_scale: f64,
    pub gravity_scale: f64,
    pub friction: Friction,
    pub disturbance: Disturbance,
    pub traj: Trajectory,
    /// |τ_i| ≤ τmax_i (0 = no limit; used by `realistic` only).
    pub tau_max: [f64; NJ],
}

impl ClosedLoop {
    pub fn new(scn: &Scenario, id: ControllerId) -> ClosedLoop {
        ClosedLoop {
            controller: scn.controller(id),
            model: Puma560::nominal().coeffs(),
            inertia_scale: scn.plant.inertia_scale,
            gravity_scale: scn.plant.gravity_scale,
            friction: scn.friction,
            disturbance: scn.disturbance,
            traj: scn.traj,
            tau_max: scn.actuator.tau_max,
        }
    }

    /// ẏ = f(t, y) for the desired values at t, plus what gets logged (τ only when `log`).
    #[inline]
    fn eval(&self, des: &Desired, y: &State, log: bool) -> (State, Aux) {
        let q = [y[0], y[1], y[2]];
        let dq = [y[3], y[4], y[5]];
        let z = [y[6], y[7], y[8]];
        let e: [f64; NJ] = std::array::from_fn(|i| q[i] - des.q[i]);
        let de: [f64; NJ] = std::array::from_fn(|i| dq[i] - des.dq[i]);
        // Nominal model, shared by the control law and the true plant. It comes before the
        // law, whose result it does not need: the law's long chain (FTSMC: ln → exp → √) then
        // ends the evaluation, the model's divisions already done (≈ 5 % faster than the
        // other order, docs/benchmarks.md; the same operations, so the same bits).
        let trig = Trig::new(&q);
        let m = self.model.mass_matrix(&trig);
        // True plant (eq. 1) with M = k_I M̂, h = k_I ĥ, G = k_G Ĝ and τ = M̂w + ĥ + Ĝ:
        //   θ̈ = M⁻¹ (τ − h − G − fr − δd) = (w + M̂⁻¹ ((1 − k_I) ĥ + (1 − k_G) Ĝ − fr − δd)) / k_I
        // so without model error the intermediate stages need neither ĥ nor Ĝ.
        let fd = friction_and_disturbance(&self.friction, &self.disturbance, &dq);
        let exact_model = self.inertia_scale == 1.0 && self.gravity_scale == 1.0;
        let (h, g) = if log || !exact_model {
            (self.model.coriolis(&trig, &dq), self.model.gravity(&trig))
        } else {
            (Vector3::zeros(), Vector3::zeros())
        };
        let r = if exact_model {
            -fd
        } else {
            (1.0 - self.inertia_scale) * h + (1.0 - self.gravity_scale) * g - fd
        };
        let x = solve_sym3(&m, &r);
        let cmd = self.controller.command(&e, &de, &des.ddq, &z);
        let w = Vector3::from(cmd.w);
        let ddq = (w + x) / self.inertia_scale;
        let dy = [
            dq[0], dq[1], dq[2], ddq[0], ddq[1], ddq[2], cmd.dz[0], cmd.dz[1], cmd.dz[2],
        ];
        // τ = M̂ w + Q̂θ̇ + Ĝ  (every law of the paper has this form)
        let tau = if log {
            (m * w + h + g).into()
        } else {
            [0.0; NJ]
        };
        // D = −M̂⁻¹Δu with Δu = ΔMθ̈ + ΔQθ̇ + ΔG + fr + δd (eqs. 2–5); with ΔM = (k_I − 1)M̂,
        // ΔQθ̇ = (k_I − 1)ĥ, ΔG = (k_G − 1)Ĝ this is M̂⁻¹r − (k_I − 1)θ̈ = θ̈ − w, and with
        // θ̈ = (w + M̂⁻¹r)/k_I it is (M̂⁻¹r + (1 − k_I)w)/k_I (= M̂⁻¹r exactly without model error).
        let d = if !log {
            [0.0; NJ]
        } else if self.inertia_scale == 1.0 {
            x.into()
        } else {
            ((x + (1.0 - self.inertia_scale) * w) / self.inertia_scale).into()
        };
        (
            dy,
            Aux {
                qd: des.q,
                dqd: des.dq,
                tau,
                tau_cmd: tau,
                s: cmd.s,
                d,
            },
        )
    }

    /// ẏ = f(t, y).
    pub fn derivative(&self, t: f64, y: &State) -> State {
        self.eval(&self.traj.at(t), y, false).0
    }
}

/// A resumable simulation of one controller.
#[derive(Clone, Debug)]
pub struct Simulator {
    pub closed_loop: ClosedLoop,
    integrator: Integrator,
    dt: f64,
    steps: usize,
    /// Index of the current major step (the last logged sample).
    k: usize,
    y: State,
    k1: State,
    /// sin/cos of the trajectory's arguments at the current major step.
    phase: Phase,
    rotations: StageRotations,
    /// Steps per logged sample.
    stride: usize,
    logging: Logging,
    run: Run,
    /// The extensions beyond the paper (`None`: all off, the paper's path).
    extras: Option<Extras>,
}

impl Simulator {
    /// Validates the scenario and logs the sample at t = 0 (at most [`MAX_SAMPLES`] samples).
    pub fn new(scn: &Scenario, id: ControllerId) -> Result<Simulator, Vec<ParamError>> {
        Self::with_sample_cap(scn, id, MAX_SAMPLES)
    }

    /// [`Simulator::new`] logging at most `cap` samples (≥ 2): every k-th step with
    /// k = ⌈steps/(cap−1)⌉.
    pub fn with_sample_cap(
        scn: &Scenario,
        id: ControllerId,
        cap: usize,
    ) -> Result<Simulator, Vec<ParamError>> {
        Self::with_logging(scn, id, cap, Logging::Full)
    }

    /// [`Simulator::with_sample_cap`] logging only what `logging` says.
    pub fn with_logging(
        scn: &Scenario,
        id: ControllerId,
        cap: usize,
        logging: Logging,
    ) -> Result<Simulator, Vec<ParamError>> {
        scn.validate()?;
        let closed_loop = ClosedLoop::new(scn, id);
        let steps = scn.steps();
        let stride = steps.div_ceil(cap.max(2) - 1).max(1);
        let y = [
            scn.q0[0], scn.q0[1], scn.q0[2], scn.dq0[0], scn.dq0[1], scn.dq0[2], 0.0, 0.0, 0.0,
        ];
        let mut sim = Simulator {
            closed_loop,
            integrator: scn.integrator,
            dt: scn.dt,
            steps,
            k: 0,
            y,
            k1: [0.0; 3 * NJ],
            phase: scn.traj.phase_at(0.0),
            rotations: StageRotations::new(&scn.traj, scn.dt),
            stride,
            logging,
            run: Run::with_capacity(
                id,
                scn.dt * stride as f64,
                stride,
                steps / stride + 1,
                logging,
            ),
            extras: Extras::new(scn),
        };
        if let Some(ex) = &mut sim.extras {
            let des = sim.closed_loop.traj.from_phase(&sim.phase);
            ex.at_step(0, &sim.closed_loop, &des, &sim.y);
        }
        if log_sample(
            &sim.closed_loop,
            sim.extras.as_ref(),
            0.0,
            &sim.phase,
            &sim.y,
            &mut sim.k1,
            &mut sim.run,
            Some(logging),
        ) && steps == 0
        {
            sim.run.status = RunStatus::Finished;
        }
        Ok(sim)
    }

    /// Runs up to `max_steps` more steps. Returns true when the run is done (finished or
    /// diverged). No allocation: the run's buffers were reserved up front.
    pub fn advance(&mut self, max_steps: usize) -> bool {
        let cl = &self.closed_loop;
        let (h, rot) = (self.dt, &self.rotations);
        let mut todo = max_steps;
        while todo > 0 && matches!(self.run.status, RunStatus::Running) {
            let t = self.k as f64 * h;
            let base = self.phase;
            let ex = self.extras.as_ref();
            let mut f = |c: f64, y: &State| {
                let des = cl.traj.from_phase(&rot.advance(&cl.traj, &base, t, h, c));
                match ex {
                    None => cl.eval(&des, y, false).0,
                    Some(ex) => cl.eval_real(&des, y, false, ex).0,
                }
            };
            let next = self.integrator.step(&mut f, &self.y, &self.k1, h);
            let t_next = (self.k + 1) as f64 * self.dt;
            if let Some(reason) = divergence(&next) {
                self.run.status = RunStatus::Diverged { t: t_next, reason };
                break;
            }
            self.y = next;
            self.k += 1;
            todo -= 1;
            self.phase = cl.traj.phase_at(t_next);
            if let Some(ex) = &mut self.extras {
                ex.at_step(self.k, cl, &cl.traj.from_phase(&self.phase), &self.y);
            }
            if !log_sample(
                cl,
                self.extras.as_ref(),
                t_next,
                &self.phase,
                &self.y,
                &mut self.k1,
                &mut self.run,
                self.k.is_multiple_of(self.stride).then_some(self.logging),
            ) {
                break;
            }
            if self.k == self.steps {
                self.run.status = RunStatus::Finished;
            }
        }
        self.run.is_done()
    }

    pub fn run(&self) -> &Run {
        &self.run
    }

    pub fn into_run(self) -> Run {
        self.run
    }

    pub fn state(&self) -> &State {
        &self.y
    }

    pub fn is_done(&self) -> bool {
        self.run.is_done()
    }
}

/// Evaluates f at a major step, adds it to the run's totals, logs the sample when `keep` says
/// what to log, and keeps k1 for the next step. Returns false (and marks the run diverged) when the torque is
/// not finite.
#[allow(clippy::too_many_arguments)]
fn log_sample(
    cl: &ClosedLoop,
    extras: Option<&Extras>,
    t: f64,
    phase: &Phase,
    y: &State,
    k1: &mut State,
    r: &mut Run,
    keep: Option<Logging>,
) -> bool {
    let des = cl.traj.from_phase(phase);
    let (dy, aux) = match extras {
        None => cl.eval(&des, y, true),
        Some(ex) => cl.eval_real(&des, y, true, ex),
    };
    if !aux.tau.iter().chain(&dy).all(|x| x.is_finite()) {
        r.status = RunStatus::Diverged {
            t,
            reason: "the control torque is not finite".into(),
        };
        return false;
    }
    *k1 = dy;
    let q = [y[0], y[1], y[2]];
    let dq = [y[3], y[4], y[5]];
    let e = std::array::from_fn(|i| q[i] - aux.qd[i]);
    r.totals.add(t, &e, &aux.tau);
    let Some(logging) = keep else {
        return true;
    };
    r.t.push(t);
    r.e.push(e);
    if logging == Logging::Metrics {
        return true;
    }
    r.qd.push(aux.qd);
    r.dqd.push(aux.dqd);
    r.q.push(q);
    r.dq.push(dq);
    r.de.push(std::array::from_fn(|i| dq[i] - aux.dqd[i]));
    r.tau.push(aux.tau);
    r.tau_cmd.push(aux.tau_cmd);
    r.s.push(aux.s);
    r.z.push([y[6], y[7], y[8]]);
    r.d.push(aux.d);
    true
}

/// Why a state is not acceptable, if it is not.
fn divergence(y: &State) -> Option<String> {
    if let Some(i) = y.iter().position(|x| !x.is_finite()) {
        let what = ["θ", "θ̇", "the controller state"][i / NJ];
        return Some(format!("{what} became non-finite (joint {})", i % NJ + 1));
    }
    for i in 0..NJ {
        if y[NJ + i].abs() > RATE_LIMIT {
            return Some(format!(
                "joint {} rate |θ̇{}| = {:.3e} rad/s exceeded {RATE_LIMIT:.0} rad/s",
                i + 1,
                i + 1,
                y[NJ + i].abs()
            ));
        }
        if y[i].abs() > ANGLE_LIMIT {
            return Some(format!(
                "joint {} angle |θ{}| = {:.3e} rad exceeded {ANGLE_LIMIT:.0} rad",
                i + 1,
                i + 1,
                y[i].abs()
            ));
        }
    }
    None
}

/// Runs one controller over the whole horizon.
pub fn simulate(scn: &Scenario, id: ControllerId) -> Result<Run, Vec<ParamError>> {
    simulate_logging(scn, id, Logging::Full)
}

/// [`simulate`], logging only what the metrics read ([`Logging::Metrics`]): the run's `t`, `e`
/// and totals, and every metric of it the same as [`simulate`]'s.
pub fn simulate_metrics(scn: &Scenario, id: ControllerId) -> Result<Run, Vec<ParamError>> {
    simulate_logging(scn, id, Logging::Metrics)
}

/// [`simulate`] logging what `logging` says.
pub fn simulate_logging(
    scn: &Scenario,
    id: ControllerId,
    logging: Logging,
) -> Result<Run, Vec<ParamError>> {
    let mut sim = Simulator::with_logging(scn, id, MAX_SAMPLES, logging)?;
    sim.advance(usize::MAX);
    Ok(sim.into_run())
}
