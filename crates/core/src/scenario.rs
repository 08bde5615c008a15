//! The scenario: every key of PARAMETERS.md as plain data (serde JSON), its validation, and
//! setting a value by key. Pure data: the built-in presets are one layer up (`presets`), and
//! reading a JSON text on top of a preset is in `load`.

use crate::ftsmc::FtsmcGains;
use crate::hardware::{Actuator, Noise, Sampling};
use crate::integrator::Integrator;
use crate::nftsmc::NftsmcGains;
use crate::params::{check, clip, fmt_joint, fmt_num, parse_joint, parse_number, ParamError};
use crate::plant::{Disturbance, Friction, PlantError};
use crate::registry::{AnyController, ControllerId, GainsMut, GainsRef};
use crate::smc::SmcGains;
use crate::trajectory::Trajectory;
use serde::{Deserialize, Serialize};

/// The per-joint serde helper, under its old path.
pub use crate::joint as j3;
pub use crate::joint::J3;

/// Longest horizon accepted, in steps (memory: a run logs ~250 bytes per logged sample).
pub const MAX_STEPS: usize = 600_000;

/// Everything a simulation depends on. Field names are the keys of PARAMETERS.md (nested
/// objects for dotted keys).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Built-in preset the scenario was derived from (the base of share links).
    pub preset: String,
    /// Controllers to run, in display order.
    #[serde(with = "controller_list")]
    pub controllers: Vec<ControllerId>,
    pub t_end: f64,
    pub dt: f64,
    pub integrator: Integrator,
    #[serde(with = "crate::joint")]
    pub q0: J3,
    #[serde(with = "crate::joint")]
    pub dq0: J3,
    pub traj: Trajectory,
    pub friction: Friction,
    pub disturbance: Disturbance,
    pub plant: PlantError,
    /// Beyond the paper (`hardware`; absent = off, the paper).
    #[serde(default)]
    pub actuator: Actuator,
    #[serde(default)]
    pub control: Sampling,
    #[serde(default)]
    pub noise: Noise,
    // One field per controller, named by its key prefix (a controller the paper does not have
    // may take `#[serde(default)]` and its law's defaults instead of values in paper.json).
    pub smc: SmcGains,
    pub nftsmc: NftsmcGains,
    pub ftsmc: FtsmcGains,
}

/// A mutable view of one field, reached by key.
pub enum FieldMut<'a> {
    Number(&'a mut f64),
    Joint(&'a mut J3),
    Integrator(&'a mut Integrator),
    Controllers(&'a mut Vec<ControllerId>),
    Text(&'a mut String),
}

impl Scenario {
    /// Number of integration steps: round(T/h).
    pub fn steps(&self) -> usize {
        let n = (self.t_end / self.dt).round();
        if n.is_finite() && n >= 0.0 {
            n as usize
        } else {
            0
        }
    }

    /// The law of a controller with this scenario's gains (validate the scenario first).
    pub fn controller(&self, id: ControllerId) -> AnyController {
        self.gains(id).law()
    }

    /// A controller's gains (its field).
    pub fn gains(&self, id: ControllerId) -> GainsRef<'_> {
        match id {
            ControllerId::Smc => GainsRef::Smc(&self.smc),
            ControllerId::Nftsmc => GainsRef::Nftsmc(&self.nftsmc),
            ControllerId::Ftsmc => GainsRef::Ftsmc(&self.ftsmc),
        }
    }

    /// A controller's gains, to change.
    pub fn gains_mut(&mut self, id: ControllerId) -> GainsMut<'_> {
        match id {
            ControllerId::Smc => GainsMut::Smc(&mut self.smc),
            ControllerId::Nftsmc => GainsMut::Nftsmc(&mut self.nftsmc),
            ControllerId::Ftsmc => GainsMut::Ftsmc(&mut self.ftsmc),
        }
    }

    /// The field behind a key of PARAMETERS.md.
    pub fn field_mut(&mut self, key: &str) -> Option<FieldMut<'_>> {
        use FieldMut as F;
        Some(match key {
            "preset" => F::Text(&mut self.preset),
            "controllers" => F::Controllers(&mut self.controllers),
            "t_end" => F::Number(&mut self.t_end),
            "dt" => F::Number(&mut self.dt),
            "integrator" => F::Integrator(&mut self.integrator),
            "q0" => F::Joint(&mut self.q0),
            "dq0" => F::Joint(&mut self.dq0),
            "traj.offset" => F::Joint(&mut self.traj.offset),
            "traj.amplitude" => F::Joint(&mut self.traj.amplitude),
            "traj.omega" => F::Joint(&mut self.traj.omega),
            "traj.phase" => F::Joint(&mut self.traj.phase),
            "friction.viscous" => F::Joint(&mut self.friction.viscous),
            "friction.coulomb" => F::Joint(&mut self.friction.coulomb),
            "disturbance.amplitude" => F::Joint(&mut self.disturbance.amplitude),
            "plant.inertia_scale" => F::Number(&mut self.plant.inertia_scale),
            "plant.gravity_scale" => F::Number(&mut self.plant.gravity_scale),
            "actuator.tau_max" => F::Joint(&mut self.actuator.tau_max),
            "actuator.rate_max" => F::Joint(&mut self.actuator.rate_max),
            "control.sample_time" => F::Number(&mut self.control.sample_time),
            "noise.theta" => F::Joint(&mut self.noise.theta),
            "noise.theta_dot" => F::Joint(&mut self.noise.theta_dot),
            "noise.seed" => F::Number(&mut self.noise.seed),
            _ => {
                let id = ControllerId::of_key(key)?;
                return self.gains_mut(id).field_mut(key).map(F::Joint);
            }
        })
    }

    /// The value of a key as text (the form `set` accepts and share links carry).
    pub fn get(&self, key: &str) -> Option<String> {
        let mut copy = self.clone();
        let text = match copy.field_mut(key)? {
            FieldMut::Number(x) => fmt_num(*x),
            FieldMut::Joint(v) => fmt_joint(v),
            FieldMut::Integrator(i) => i.as_str().to_string(),
            FieldMut::Controllers(c) => c.iter().map(|c| c.as_str()).collect::<Vec<_>>().join(","),
            FieldMut::Text(s) => s.clone(),
        };
        Some(text)
    }

    /// Sets one key from text. Only the syntax is checked here (and the field is left unchanged
    /// on error); call [`Scenario::validate`] for ranges and combinations. Setting `preset`
    /// only renames the base (to a built-in preset's name); `presets::get` loads one.
    pub fn set(&mut self, key: &str, value: &str) -> Result<(), ParamError> {
        let err = |m: String| ParamError::new(key, m);
        let Some(field) = self.field_mut(key) else {
            return Err(unknown_key(key));
        };
        match field {
            FieldMut::Number(x) => *x = parse_number(value).map_err(err)?,
            FieldMut::Joint(v) => *v = parse_joint(value).map_err(err)?,
            FieldMut::Integrator(i) => {
                *i = Integrator::parse(value).ok_or_else(|| {
                    err(format!(
                        "unknown integrator '{}' (ode3, rk4 or euler)",
                        clip(value)
                    ))
                })?
            }
            FieldMut::Controllers(c) => *c = parse_controllers(value).map_err(err)?,
            FieldMut::Text(s) => {
                if !crate::preset_files::exists(value.trim()) {
                    return Err(err(format!(
                        "unknown preset '{}' (one of: {})",
                        clip(value),
                        crate::preset_files::names_text()
                    )));
                }
                *s = value.trim().to_string()
            }
        }
        Ok(())
    }

    /// Checks ranges and combinations; every error names its key.
    pub fn validate(&self) -> Result<(), Vec<ParamError>> {
        let mut errs = Vec::new();
        let e = &mut errs;
        if self.controllers.is_empty() {
            e.push(ParamError::new(
                "controllers",
                format!(
                    "choose at least one of {}",
                    ControllerId::ALL.map(|c| c.as_str()).join(", ")
                ),
            ));
        }
        check(
            e,
            "t_end",
            &[self.t_end],
            |x| x > 0.0 && x <= 3600.0,
            "must be in (0, 3600] s",
        );
        check(
            e,
            "dt",
            &[self.dt],
            |x| (1e-6..=0.05).contains(&x),
            "must be in [1e-6, 0.05] s",
        );
        if e.is_empty() {
            if self.steps() == 0 {
                e.push(ParamError::new(
                    "t_end",
                    "the horizon is shorter than half a step",
                ));
            } else if self.steps() > MAX_STEPS {
                e.push(ParamError::new(
                    "t_end",
                    format!(
                        "T/h = {} steps exceeds the limit of {MAX_STEPS}: shorten T or enlarge h",
                        self.steps()
                    ),
                ));
            }
        }
        check(
            e,
            "q0",
            &self.q0,
            |x| x.abs() <= 10.0,
            "must be within ±10 rad",
        );
        check(
            e,
            "dq0",
            &self.dq0,
            |x| x.abs() <= 100.0,
            "must be within ±100 rad/s",
        );
        check(
            e,
            "traj.offset",
            &self.traj.offset,
            |x| x.abs() <= 10.0,
            "must be within ±10 rad",
        );
        check(
            e,
            "traj.amplitude",
            &self.traj.amplitude,
            |x| x.abs() <= 10.0,
            "must be within ±10 rad",
        );
        check(
            e,
            "traj.omega",
            &self.traj.omega,
            |x| x.abs() <= 100.0,
            "must be within ±100 rad/s",
        );
        check(
            e,
            "traj.phase",
            &self.traj.phase,
            |x| x.abs() <= 1000.0,
            "must be within ±1000 rad",
        );
        check(
            e,
            "friction.viscous",
            &self.friction.viscous,
            |x| (0.0..=1e4).contains(&x),
            "must be in [0, 1e4]",
        );
        check(
            e,
            "friction.coulomb",
            &self.friction.coulomb,
            |x| (0.0..=1e4).contains(&x),
            "must be in [0, 1e4]",
        );
        check(
            e,
            "disturbance.amplitude",
            &self.disturbance.amplitude,
            |x| x.abs() <= 1e4,
            "must be within ±1e4 N·m",
        );
        check(
            e,
            "plant.inertia_scale",
            &[self.plant.inertia_scale],
            |x| (0.1..=10.0).contains(&x),
            "must be in [0.1, 10]",
        );
        check(
            e,
            "plant.gravity_scale",
            &[self.plant.gravity_scale],
            |x| (0.0..=10.0).contains(&x),
            "must be in [0, 10]",
        );
        self.actuator.validate(e);
        self.control.validate(self.dt, e);
        self.noise.validate(e);
        for id in ControllerId::ALL {
            self.gains(id).validate(e);
        }
        // A guard on the gains' magnitude: keeps every product in the laws finite. (Every check
        // above is written so that NaN fails it.)
        let mut copy = self.clone();
        for spec in crate::params::PARAMS
            .iter()
            .filter(|p| ControllerId::of_key(p.key).is_some())
        {
            if let Some(FieldMut::Joint(v)) = copy.field_mut(spec.key) {
                if e.iter().all(|x| x.key != spec.key) {
                    check(e, spec.key, v, |x| x.abs() <= 1e6, "must be within ±1e6");
                }
            }
        }
        if errs.is_empty() {
            Ok(())
        } else {
            Err(errs)
        }
    }

    /// Applies key/value pairs in order (the keys of PARAMETERS.md, values as text). Unknown
    /// keys and bad values are collected and skipped; the rest applies. A `preset` pair only
    /// renames the base here: `load` (one layer up) resolves it to the preset's values first.
    pub fn apply_pairs(&mut self, pairs: &[(String, String)], errs: &mut Vec<ParamError>) {
        for (k, v) in pairs {
            if let Err(e) = self.set(k, v) {
                errs.push(e);
            }
        }
    }

    /// The scenario as a complete, pretty JSON document (every key).
    pub fn to_json_pretty(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }

    /// Returns a valid scenario: every key that fails validation is reset to its value in
    /// `base` (the scenario's preset), and the failures are appended to `errs`, each naming the
    /// keys that were reset.
    pub fn repaired_against(mut self, base: &Scenario, errs: &mut Vec<ParamError>) -> Scenario {
        for _ in 0..4 {
            let Err(bad) = self.validate() else {
                return self;
            };
            for mut e in bad {
                let mut keys = vec![e.key.clone()];
                // Combinations: reset the partner keys too.
                if e.key == "t_end" {
                    keys.push("dt".into());
                } else if let Some(id) = ControllerId::of_key(&e.key) {
                    keys.extend(id.partners(&e.key).iter().map(|k| k.to_string()));
                }
                let mut reset = Vec::new();
                for k in &keys {
                    let (Some(was), Some(v)) = (self.get(k), base.get(k)) else {
                        continue;
                    };
                    if was != v && self.set(k, &v).is_ok() {
                        reset.push(k.as_str());
                    }
                }
                if !reset.is_empty() && reset != [e.key.as_str()] {
                    e.message.push_str(&format!(
                        "; reset to the preset's values: {}",
                        reset.join(", ")
                    ));
                }
                errs.push(e);
            }
        }
        base.clone()
    }

    /// The keys whose values differ from `base`, with their values (share links).
    pub fn diff(&self, base: &Scenario) -> Vec<(&'static str, String)> {
        crate::params::PARAMS
            .iter()
            .filter(|p| p.key != "preset")
            .filter_map(|p| {
                let v = self.get(p.key)?;
                (base.get(p.key).as_deref() != Some(v.as_str())).then_some((p.key, v))
            })
            .collect()
    }
}

fn unknown_key(key: &str) -> ParamError {
    let mut msg = "unknown key".to_string();
    if let Some(close) = crate::params::PARAMS.iter().map(|p| p.key).find(|k| {
        // `alpha` → `ftsmc.alpha` (no allocation: this runs once per unknown key)
        k.eq_ignore_ascii_case(key) || k.strip_suffix(key).is_some_and(|head| head.ends_with('.'))
    }) {
        msg.push_str(&format!(" (did you mean '{close}'?)"));
    }
    ParamError::new(clip(key), msg)
}

/// Parses a controller list: `smc,nftsmc,ftsmc` (duplicates dropped, order kept).
pub fn parse_controllers(text: &str) -> Result<Vec<ControllerId>, String> {
    let mut out = Vec::new();
    for part in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let id = ControllerId::parse(part).ok_or_else(|| {
            format!(
                "unknown controller '{}' ({})",
                clip(part),
                ControllerId::list_text("or")
            )
        })?;
        if !out.contains(&id) {
            out.push(id);
        }
    }
    Ok(out)
}

mod controller_list {
    use crate::registry::ControllerId;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer>(v: &[ControllerId], s: S) -> Result<S::Ok, S::Error> {
        v.serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<ControllerId>, D::Error> {
        let v = Vec::<ControllerId>::deserialize(d)?;
        let mut out = Vec::new();
        for c in v {
            if !out.contains(&c) {
                out.push(c);
            }
        }
        Ok(out)
    }
}
