//! The closed loop with what the paper idealises away (`hardware`): the controller sees noisy
//! measurements, may be sampled and held (zero-order hold), and its torque passes an actuator
//! limit and an optional rate limit before the true plant. Used by `sim` only when one of them
//! is on; with all of them off the simulation takes the paper's path, bit for bit as before
//! they existed.
//!
//! The rate limit (`actuator.rate_max`) is the one extension with a state of its own, the
//! torque the actuator applies. It is updated once per integration step h, at the major step
//! (`Extras::at_step`): τ_i(t_k) = τ_i(t_{k−1}) + clamp(sat(τ_c,i(t_k)) − τ_i(t_{k−1}), ±rmax_i h),
//! with τ_c the command at (t_k, y_k) (the held one for a digital controller), and held over
//! the step's ode3 stages, so |τ_i(t_k) − τ_i(t_{k−1})| ≤ rmax_i h exactly, step by step. The
//! first step applies sat(τ_c(0)) itself: the arm is taken as held at its initial state before
//! t = 0. The controller itself is unchanged (continuous: evaluated at every stage, its state
//! integrated by ode3; digital: sampled and held); a joint with rmax_i = 0 is not rate limited.

use super::{Aux, ClosedLoop, State};
use crate::controller::Controller;
use crate::gauss::Gauss;
use crate::hardware::rate_limit;
use crate::model::{solve_sym3, Trig};
use crate::plant::friction_and_disturbance;
use crate::scenario::Scenario;
use crate::trajectory::Desired;
use crate::NJ;
use nalgebra::Vector3;

/// What the controller holds between its samples (zero-order hold).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Held {
    /// Commanded torque τ_c = M̂ w + ĥ + Ĝ at the measured state (N·m).
    pub tau: [f64; NJ],
    /// Its sliding surface and the rate of its state at the sample.
    pub s: [f64; NJ],
    pub dz: [f64; NJ],
}

/// The state of the extensions during a run: the measurement noise of the current sample and,
/// for a digital controller, the held command.
#[derive(Clone, Debug)]
pub struct Extras {
    /// Noise added to (θ, θ̇) as the controller sees them, drawn at each controller sample.
    pub noise: [f64; 2 * NJ],
    /// `Some` for a digital controller (after its first sample).
    pub held: Option<Held>,
    /// Integration steps per controller sample (1 when continuous).
    pub steps_per_sample: usize,
    /// The torque the rate-limited actuator applies over the current step (`Some` from the
    /// first step on when `actuator.rate_max` is on).
    pub applied: Option<[f64; NJ]>,
    rate_max: [f64; NJ],
    rate_limited: bool,
    dt: f64,
    digital: bool,
    sigma: [f64; 2 * NJ],
    rng: Option<Gauss>,
}

impl Extras {
    /// `None` when every extension is off (the paper's path).
    pub fn new(scn: &Scenario) -> Option<Extras> {
        if scn.actuator.is_off() && scn.control.is_off() && scn.noise.is_off() {
            return None;
        }
        let n = &scn.noise;
        Some(Extras {
            noise: [0.0; 2 * NJ],
            held: None,
            steps_per_sample: scn.control.steps_per_sample(scn.dt),
            applied: None,
            rate_max: scn.actuator.rate_max,
            rate_limited: scn.actuator.is_rate_limited(),
            dt: scn.dt,
            digital: !scn.control.is_off(),
            sigma: [
                n.theta[0],
                n.theta[1],
                n.theta[2],
                n.theta_dot[0],
                n.theta_dot[1],
                n.theta_dot[2],
            ],
            rng: (!n.is_off()).then(|| Gauss::new(n.seed as u64)),
        })
    }

    /// Called at the start of every integration step k (before its first stage): at a
    /// controller sample (k a multiple of the steps per sample) draws the sample's noise and,
    /// for a digital controller, evaluates the law at (t_k, y_k) and holds it; then, with a
    /// rate limit, moves the applied torque towards the saturated command at (t_k, y_k) by at
    /// most rmax·h and holds it over the step (the module's doc).
    pub fn at_step(&mut self, k: usize, cl: &ClosedLoop, des: &Desired, y: &State) {
        if k.is_multiple_of(self.steps_per_sample) {
            self.at_sample(cl, des, y);
        }
        if self.rate_limited {
            let tau_c = match &self.held {
                Some(h) => h.tau,
                None => cl.control(des, y, &self.noise).0,
            };
            let target: [f64; NJ] = std::array::from_fn(|i| saturate(tau_c[i], cl.tau_max[i]));
            self.applied = Some(match self.applied {
                None => target,
                Some(p) => {
                    std::array::from_fn(|i| rate_limit(p[i], target[i], self.rate_max[i], self.dt))
                }
            });
        }
    }

    fn at_sample(&mut self, cl: &ClosedLoop, des: &Desired, y: &State) {
        if let Some(rng) = &mut self.rng {
            for (n, s) in self.noise.iter_mut().zip(&self.sigma) {
                *n = s * rng.normal();
            }
        }
        if self.digital {
            let (tau, cmd) = cl.control(des, y, &self.noise);
            self.held = Some(Held {
                tau,
                s: cmd.s,
                dz: cmd.dz,
            });
        }
    }
}

impl ClosedLoop {
    /// The controller at the measured state (θ, θ̇) + noise: its command and the torque
    /// τ_c = M̂ w + ĥ + Ĝ with the nominal model evaluated where it believes the arm is.
    pub fn control(
        &self,
        des: &Desired,
        y: &State,
        noise: &[f64; 2 * NJ],
    ) -> ([f64; NJ], crate::controller::Command) {
        let q: [f64; NJ] = std::array::from_fn(|i| y[i] + noise[i]);
        let dq: [f64; NJ] = std::array::from_fn(|i| y[NJ + i] + noise[NJ + i]);
        let z = [y[6], y[7], y[8]];
        let e: [f64; NJ] = std::array::from_fn(|i| q[i] - des.q[i]);
        let de: [f64; NJ] = std::array::from_fn(|i| dq[i] - des.dq[i]);
        let cmd = self.controller.command(&e, &de, &des.ddq, &z);
        let trig = Trig::new(&q);
        let m = self.model.mass_matrix(&trig);
        let tau =
            m * Vector3::from(cmd.w) + self.model.coriolis(&trig, &dq) + self.model.gravity(&trig);
        (tau.into(), cmd)
    }

    /// ẏ = f(t, y) with the extensions: τ_c from the controller (now, or held), the applied
    /// torque τ = sat(τ_c) with |τ_i| ≤ τmax_i (or, on a rate-limited joint, the torque the
    /// actuator holds over the step, `Extras::applied`), then the true plant (eq. 1)
    /// k_I M̂ θ̈ = τ − k_I ĥ − k_G Ĝ − fr − δd at the true state.
    pub(crate) fn eval_real(
        &self,
        des: &Desired,
        y: &State,
        log: bool,
        ex: &Extras,
    ) -> (State, Aux) {
        let (tau_c, s, dz) = match &ex.held {
            Some(h) => (h.tau, h.s, h.dz),
            None => {
                let (tau, cmd) = self.control(des, y, &ex.noise);
                (tau, cmd.s, cmd.dz)
            }
        };
        let tau: [f64; NJ] = std::array::from_fn(|i| match ex.applied {
            Some(a) if ex.rate_max[i] > 0.0 => a[i],
            _ => saturate(tau_c[i], self.tau_max[i]),
        });
        let q = [y[0], y[1], y[2]];
        let dq = [y[3], y[4], y[5]];
        let trig = Trig::new(&q);
        let m = self.model.mass_matrix(&trig);
        let (h, g) = (self.model.coriolis(&trig, &dq), self.model.gravity(&trig));
        let fd = friction_and_disturbance(&self.friction, &self.disturbance, &dq);
        let t = Vector3::from(tau);
        let r = t - self.inertia_scale * h - self.gravity_scale * g - fd;
        let ddq = solve_sym3(&m, &r) / self.inertia_scale;
        // D = θ̈ − M̂⁻¹(τ − ĥ − Ĝ): the paper's perturbation at the true state and applied torque
        let d = if log {
            (ddq - solve_sym3(&m, &(t - h - g))).into()
        } else {
            [0.0; NJ]
        };
        let dy = [
            dq[0], dq[1], dq[2], ddq[0], ddq[1], ddq[2], dz[0], dz[1], dz[2],
        ];
        (
            dy,
            Aux {
                qd: des.q,
                dqd: des.dq,
                tau,
                tau_cmd: tau_c,
                s,
                d,
            },
        )
    }
}

/// The actuator limit: τ clamped to [−τmax, τmax]; τmax = 0 means no limit.
#[inline]
pub fn saturate(tau: f64, tau_max: f64) -> f64 {
    if tau_max > 0.0 {
        tau.clamp(-tau_max, tau_max)
    } else {
        tau
    }
}
