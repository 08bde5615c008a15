//! The one parameter namespace of `shared/spec/PARAMETERS.md`: every key with its symbol, unit,
//! meaning and group. The keys of the scenario's own sections are listed here; each controller's
//! gains come from its law's file (`<law>::KEYS`) through its row in `registry`, in
//! [`ControllerId::ALL`] order. Parsing, formatting and errors are in `value` (re-exported here).

use crate::registry::ControllerId;
pub use crate::value::{
    check, clip, escape_controls, fmt_joint, fmt_num, join_errors, parse_joint, parse_number,
    GainKey, Kind, ParamError, MAX_VALUE_LEN,
};

/// Which group a key belongs to (for the UI's panels).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    Run,
    Initial,
    Trajectory,
    Plant,
    /// Beyond the paper: actuator limits, digital controller, measurement noise (`hardware`).
    Hardware,
    /// A controller's gains (the keys `<prefix>.*` of its row).
    Gains(ControllerId),
}

/// Description of one key.
#[derive(Clone, Copy, Debug)]
pub struct ParamSpec {
    pub key: &'static str,
    pub symbol: &'static str,
    pub unit: &'static str,
    pub kind: Kind,
    pub group: Group,
    /// What it does (the UI's tooltip, `smclab --help`).
    pub doc: &'static str,
    /// A sensible slider range (validation is separate and may accept more).
    pub slider: (f64, f64),
    /// Slider on a log scale.
    pub log: bool,
}

const fn p(
    key: &'static str,
    symbol: &'static str,
    unit: &'static str,
    kind: Kind,
    group: Group,
    slider: (f64, f64),
    log: bool,
    doc: &'static str,
) -> ParamSpec {
    ParamSpec {
        key,
        symbol,
        unit,
        kind,
        group,
        doc,
        slider,
        log,
    }
}

use Group as G;
use Kind as K;

/// The keys of the scenario's own sections (run, initial state, trajectory, plant), in
/// PARAMETERS.md's order.
#[rustfmt::skip]
const SCENARIO_KEYS: &[ParamSpec] = &[
    p("preset", "", "", K::Text, G::Run, (0.0, 0.0), false, "Built-in scenario the other values are applied on top of."),
    p("controllers", "", "", K::Text, G::Run, (0.0, 0.0), false, "Which controllers run and are compared: any of smc, nftsmc, ftsmc, comma-separated."),
    p("t_end", "T", "s", K::Scalar, G::Run, (1.0, 60.0), false, "Simulated horizon."),
    p("dt", "h", "s", K::Scalar, G::Run, (1e-4, 1e-2), true, "Fixed integration step (the paper: 1 ms)."),
    p("integrator", "", "", K::Text, G::Run, (0.0, 0.0), false, "ode3 (Bogacki–Shampine, as Simulink; the paper's), rk4 or euler."),
    p("q0", "θ(0)", "rad", K::Joint, G::Initial, (-1.5, 1.5), false, "Initial joint angles (the paper does not state them; 0 here)."),
    p("dq0", "θ̇(0)", "rad/s", K::Joint, G::Initial, (-2.0, 2.0), false, "Initial joint rates."),
    p("traj.offset", "c", "rad", K::Joint, G::Trajectory, (-2.0, 2.0), false, "Centre of the desired sinusoid θd = c + A sin(ωt + φ)."),
    p("traj.amplitude", "A", "rad", K::Joint, G::Trajectory, (0.0, 2.0), false, "Amplitude of the desired sinusoid."),
    p("traj.omega", "ω", "rad/s", K::Joint, G::Trajectory, (0.0, 6.0), false, "Angular frequency of the desired sinusoid (faster is harder to track)."),
    p("traj.phase", "φ", "rad", K::Joint, G::Trajectory, (-3.2, 3.2), false, "Phase of the desired sinusoid."),
    p("friction.viscous", "a", "N·m·s/rad", K::Joint, G::Plant, (0.0, 20.0), false, "Viscous friction fr = a θ̇ + b sgn(θ̇), unknown to the controllers."),
    p("friction.coulomb", "b", "N·m", K::Joint, G::Plant, (0.0, 20.0), false, "Coulomb friction, unknown to the controllers."),
    p("disturbance.amplitude", "d", "N·m", K::Joint, G::Plant, (0.0, 50.0), false, "External disturbance δd = d sin(θ̇), unknown to the controllers."),
    p("plant.inertia_scale", "k_I", "", K::Scalar, G::Plant, (0.5, 2.0), false, "True plant inertias = nominal × this; the controllers keep the nominal model (ΔM, ΔQ)."),
    p("plant.gravity_scale", "k_G", "", K::Scalar, G::Plant, (0.5, 2.0), false, "True plant gravity constants = nominal × this (ΔG)."),
    p("actuator.tau_max", "τmax", "N·m", K::Joint, G::Hardware, (0.0, 300.0), false, "Actuator limit |τ_i| ≤ τmax_i between controller and plant; 0 = no limit (the paper). The torque plot shows the applied torque, the CSV also the commanded one."),
    p("actuator.rate_max", "rmax", "N·m/s", K::Joint, G::Hardware, (0.0, 20000.0), false, "Actuator rate limit |τ_i(t) − τ_i(t − h)| ≤ rmax_i h after the torque limit, the applied torque updated once per step h and held over its ode3 stages; 0 = no limit (the paper)."),
    p("control.sample_time", "Ts", "s", K::Scalar, G::Hardware, (0.0, 0.02), false, "Digital controller: the law is evaluated every Ts (a multiple of h) and held in between (zero-order hold); 0 = at every ode3 stage (the paper)."),
    p("noise.theta", "σθ", "rad", K::Joint, G::Hardware, (0.0, 1e-3), false, "Standard deviation of Gaussian noise on θ as the controller measures it (drawn at each controller sample); 0 = exact (the paper)."),
    p("noise.theta_dot", "σθ̇", "rad/s", K::Joint, G::Hardware, (0.0, 0.05), false, "Standard deviation of Gaussian noise on θ̇ as the controller measures it; 0 = exact."),
    p("noise.seed", "seed", "", K::Scalar, G::Hardware, (0.0, 100.0), false, "Seed of the noise generator (a whole number): the same seed gives the same run, in the browser as on the CLI."),
];

/// Number of keys: the scenario's own and every controller's gains.
const N_KEYS: usize = {
    let mut n = SCENARIO_KEYS.len();
    let mut i = 0;
    while i < ControllerId::ALL.len() {
        n += ControllerId::ALL[i].info().keys.len();
        i += 1;
    }
    n
};

/// [`SCENARIO_KEYS`] followed by each controller's gains in [`ControllerId::ALL`] order, built at
/// compile time (a `const` table, so every use stays a plain slice with no initialisation).
const TABLE: [ParamSpec; N_KEYS] = {
    let mut out = [SCENARIO_KEYS[0]; N_KEYS];
    let mut n = 0;
    while n < SCENARIO_KEYS.len() {
        out[n] = SCENARIO_KEYS[n];
        n += 1;
    }
    let mut i = 0;
    while i < ControllerId::ALL.len() {
        let id = ControllerId::ALL[i];
        let keys = id.info().keys;
        let mut k = 0;
        while k < keys.len() {
            let g = keys[k];
            out[n] = ParamSpec {
                key: g.key,
                symbol: g.symbol,
                unit: g.unit,
                kind: Kind::Joint,
                group: Group::Gains(id),
                doc: g.doc,
                slider: g.slider,
                log: g.log,
            };
            n += 1;
            k += 1;
        }
        i += 1;
    }
    out
};

/// Every key of PARAMETERS.md, in its order.
pub const PARAMS: &[ParamSpec] = &TABLE;

/// The spec of a key.
pub fn spec(key: &str) -> Option<&'static ParamSpec> {
    PARAMS.iter().find(|p| p.key == key)
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn every_key_of_the_spec_is_listed_once() {
        let mut keys: Vec<_> = PARAMS.iter().map(|p| p.key).collect();
        let n = keys.len();
        keys.sort_unstable();
        keys.dedup();
        assert_eq!(keys.len(), n);
        // 16 of the paper, 6 beyond it (actuator ×2, control, noise ×3)
        assert_eq!(SCENARIO_KEYS.len(), 22);
    }

    #[test]
    fn the_controller_rows_and_the_gain_keys_agree() {
        for id in ControllerId::ALL {
            let prefix = format!("{}.", id.as_str());
            let keys: Vec<_> = PARAMS
                .iter()
                .filter(|p| p.group == Group::Gains(id))
                .collect();
            assert!(!keys.is_empty(), "{id} has no keys");
            for p in keys {
                assert!(
                    p.key.starts_with(&prefix),
                    "{} is not under {prefix}",
                    p.key
                );
                assert_eq!(p.kind, Kind::Joint, "{}", p.key);
            }
        }
        // Every key under a controller's prefix is one of its gains, and every other key is
        // one of the scenario's own.
        for p in PARAMS {
            let owner = ControllerId::ALL.into_iter().find(|c| {
                p.key
                    .strip_prefix(c.as_str())
                    .is_some_and(|rest| rest.starts_with('.'))
            });
            match owner {
                Some(id) => assert_eq!(p.group, Group::Gains(id), "{}", p.key),
                None => assert!(
                    !matches!(p.group, Group::Gains(_)),
                    "{} is in a gain group without its prefix",
                    p.key
                ),
            }
            assert_eq!(ControllerId::of_key(p.key), owner, "{}", p.key);
        }
    }
}
