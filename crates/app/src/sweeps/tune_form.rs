//! What the auto-tune form holds: the controller, which of its gains are free and their bounds
//! (as typed), the cost's weights, the robustness (N perturbed plants, mean or worst), the seed
//! and the budget; read into the core's `TuneSpec` with its named errors.

use smclab_core::objective::{Measure, Metric};
use smclab_core::params::{self, fmt_num, parse_number, Group};
use smclab_core::sweep::{ErrorKind, SweepError};
use smclab_core::tune::{Aggregate, Cost, Free, TuneSpec};
use smclab_core::ControllerId;

/// One gain of the controller: free or not, and its bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct FreeForm {
    pub key: &'static str,
    pub on: bool,
    pub lo: String,
    pub hi: String,
}

#[derive(Clone, Debug, PartialEq)]
pub struct TuneForm {
    pub controller: ControllerId,
    pub free: Vec<FreeForm>,
    /// A weight per measure (all joints), in `Measure::ALL` order.
    pub weights: [f64; 6],
    pub robust: bool,
    pub plants: usize,
    pub worst: bool,
    pub seed: u64,
    pub budget: usize,
}

/// The gains of a controller, with bounds from their slider ranges (a positive lower bound, so
/// the search runs on a log scale where the gain is positive).
pub fn gains_of(c: ControllerId) -> Vec<FreeForm> {
    params::PARAMS
        .iter()
        .filter(|p| p.group == Group::Gains(c))
        .map(|p| FreeForm {
            key: p.key,
            on: false,
            lo: fmt_num(if p.slider.0 > 0.0 {
                p.slider.0
            } else {
                p.slider.1 / 40.0
            }),
            hi: fmt_num(p.slider.1),
        })
        .collect()
}

impl Default for TuneForm {
    /// FTSMC's Σ1, Σ2 and γ1 free; cost E + 0.1·Σ|Δτ| (tracking, with chattering penalised);
    /// 100 evaluations, seed 1, the base plant only.
    fn default() -> Self {
        let mut f = TuneForm::for_controller(ControllerId::Ftsmc);
        for g in &mut f.free {
            g.on = matches!(g.key, "ftsmc.sigma1" | "ftsmc.sigma2" | "ftsmc.gamma1");
        }
        f
    }
}

impl TuneForm {
    /// The form for another controller (its gains, none free; the rest kept at the defaults).
    pub fn for_controller(c: ControllerId) -> TuneForm {
        TuneForm {
            controller: c,
            free: gains_of(c),
            weights: [1.0, 0.0, 0.0, 0.0, 0.1, 0.0],
            robust: false,
            plants: 8,
            worst: false,
            seed: 1,
            budget: 100,
        }
    }

    /// The spec the form describes, or the first thing wrong (by field).
    pub fn spec(&self) -> Result<TuneSpec, SweepError> {
        let free = self
            .free
            .iter()
            .filter(|g| g.on)
            .map(|g| Free::parse("free", g.key, &format!("{}:{}", g.lo.trim(), g.hi.trim())))
            .collect::<Result<Vec<_>, _>>()?;
        if free.is_empty() {
            return Err(SweepError::new(
                "free",
                ErrorKind::Malformed("tick at least one gain to tune".into()),
            ));
        }
        let terms: Vec<String> = Measure::ALL
            .iter()
            .zip(self.weights)
            .filter(|(_, w)| *w != 0.0)
            .map(|(m, w)| format!("{}={}", Metric::all(*m), fmt_num(w)))
            .collect();
        if terms.is_empty() {
            return Err(SweepError::new(
                "cost",
                ErrorKind::Malformed("give at least one metric a weight above 0".into()),
            ));
        }
        let cost = Cost::parse("cost", &terms.join(","))?;
        Ok(TuneSpec {
            free,
            cost,
            seed: self.seed,
            budget: self.budget,
            robust: self.robust.then_some(self.plants),
            aggregate: if self.worst {
                Aggregate::Worst
            } else {
                Aggregate::Mean
            },
        })
    }

    /// `smclab tune`'s arguments for the same search (shown beside the result).
    pub fn cli(&self) -> String {
        let mut out = String::from("smclab tune");
        for g in self.free.iter().filter(|g| g.on) {
            out.push_str(&format!(
                " --free {}={}:{}",
                g.key,
                g.lo.trim(),
                g.hi.trim()
            ));
        }
        let terms: Vec<String> = Measure::ALL
            .iter()
            .zip(self.weights)
            .filter(|(_, w)| *w != 0.0)
            .map(|(m, w)| format!("{}={}", m.name(), fmt_num(w)))
            .collect();
        out.push_str(&format!(
            " --cost {} --seed {} --budget {}",
            terms.join(","),
            self.seed,
            self.budget
        ));
        if self.robust {
            let agg = if self.worst { "worst" } else { "mean" };
            out.push_str(&format!(" --robust {} --aggregate {agg}", self.plants));
        }
        out
    }
}

/// Reads a typed bound (for the form's own check while typing).
pub fn bound_ok(text: &str) -> bool {
    parse_number(text.trim()).is_ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_form_frees_three_ftsmc_gains_with_log_bounds() {
        let s = TuneForm::default().spec().unwrap();
        let keys: Vec<&str> = s.free.iter().map(|f| f.key).collect();
        assert_eq!(keys, ["ftsmc.gamma1", "ftsmc.sigma1", "ftsmc.sigma2"]);
        assert!(s.free.iter().all(Free::is_log));
        assert_eq!(s.cost.terms.len(), 2);
        assert_eq!((s.budget, s.seed, s.robust), (100, 1, None));
        assert!(TuneForm::default()
            .cli()
            .contains("--free ftsmc.sigma1=5:200"));
    }

    #[test]
    fn wrong_fields_are_named() {
        let mut f = TuneForm::default();
        f.free.iter_mut().for_each(|g| g.on = false);
        assert_eq!(f.spec().unwrap_err().field, "free");
        let f = TuneForm {
            weights: [0.0; 6],
            ..Default::default()
        };
        assert_eq!(f.spec().unwrap_err().field, "cost");
        let mut f = TuneForm::default();
        f.free[5].lo = "x".into();
        assert_eq!(f.spec().unwrap_err().field, "free");
        let g = TuneForm::for_controller(ControllerId::Smc);
        assert!(g.free.iter().all(|x| x.key.starts_with("smc.") && !x.on));
        assert!(!bound_ok("abc") && bound_ok("pi/6"));
    }
}
