//! Nelder–Mead (1965) on the unit box [0, 1]^d, as an ask/tell state machine: `ask` gives the
//! points to evaluate next, `tell` takes their costs. So a caller may evaluate a batch on
//! threads or Web Workers, stop, and go on later; the core itself never loops over a cost.
//!
//! Hand-written rather than a crate: `cmaes` reads the system clock and panics on wasm32, and
//! the argmin-style crates drive the cost function themselves (no ask/tell). Deterministic for
//! a seed: the seed (SplitMix64) only orients and sizes the initial simplex and the restarts.
//! Points are kept in the box by clamping each coordinate. Coefficients are the standard
//! ones: reflection 1, expansion 2, contraction ½, shrink ½. When the simplex has collapsed
//! (every vertex within `tol` of the best in every coordinate) and budget remains, it restarts
//! around the best point.

use super::rng::SplitMix64;

/// Settings.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Most cost evaluations.
    pub budget: usize,
    /// Edge of the initial simplex (and of a restart's), in box units.
    pub step: f64,
    /// The simplex has collapsed when every vertex is within this of the best.
    pub tol: f64,
    pub seed: u64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            budget: 100,
            step: 0.1,
            tol: 1e-7,
            seed: 1,
        }
    }
}

#[derive(Clone, Debug)]
enum Stage {
    /// Vertices to evaluate before the simplex is complete (the start or a restart).
    Fill(Vec<Vec<f64>>),
    Reflect(Vec<f64>),
    Expand {
        xr: Vec<f64>,
        fr: f64,
        xe: Vec<f64>,
    },
    Contract {
        fr: f64,
        xc: Vec<f64>,
        outside: bool,
    },
    Shrink(Vec<Vec<f64>>),
    Done,
}

/// The optimiser's state.
#[derive(Clone, Debug)]
pub struct NelderMead {
    opts: Options,
    rng: SplitMix64,
    /// Vertices and their costs, best first (complete only outside `Stage::Fill`).
    simplex: Vec<(Vec<f64>, f64)>,
    stage: Stage,
    evals: usize,
    restarts: usize,
    best: Option<(Vec<f64>, f64)>,
    /// The cost of each evaluation, in order.
    costs: Vec<f64>,
}

impl NelderMead {
    /// Starts from `x0` (clamped into the box); the initial simplex is x0 and x0 ± s·step·e_i
    /// with a random sign and s ∈ [0.75, 1.25) per axis.
    pub fn new(x0: &[f64], opts: Options) -> NelderMead {
        let mut rng = SplitMix64::new(opts.seed);
        let x0 = clamp(x0.to_vec());
        let mut fill = vec![x0.clone()];
        fill.extend(around(&x0, opts.step, &mut rng));
        NelderMead {
            opts,
            rng,
            simplex: Vec::new(),
            stage: Stage::Fill(fill),
            evals: 0,
            restarts: 0,
            best: None,
            costs: Vec::new(),
        }
    }

    /// The points to evaluate next (empty: finished). Never more than the budget left.
    pub fn ask(&self) -> Vec<Vec<f64>> {
        let left = self.opts.budget.saturating_sub(self.evals);
        let mut pts = match &self.stage {
            Stage::Fill(p) | Stage::Shrink(p) => p.clone(),
            Stage::Reflect(x) => vec![x.clone()],
            Stage::Expand { xe, .. } => vec![xe.clone()],
            Stage::Contract { xc, .. } => vec![xc.clone()],
            Stage::Done => Vec::new(),
        };
        pts.truncate(left);
        pts
    }

    /// The costs of the points `ask` gave, in order (NaN counts as +∞). Fewer costs than
    /// points (the budget ran out) end the search.
    pub fn tell(&mut self, costs: &[f64]) {
        let asked = self.ask();
        let costs: Vec<f64> = costs
            .iter()
            .take(asked.len())
            .map(|&c| if c.is_nan() { f64::INFINITY } else { c })
            .collect();
        for (x, &c) in asked.iter().zip(&costs) {
            self.evals += 1;
            self.costs.push(c);
            if self.best.as_ref().is_none_or(|(_, b)| c < *b) {
                self.best = Some((x.clone(), c));
            }
        }
        let complete = costs.len() == self.pending_len();
        if !complete || self.evals >= self.opts.budget {
            self.stage = Stage::Done;
            return;
        }
        let stage = std::mem::replace(&mut self.stage, Stage::Done);
        let n = self.simplex.len().saturating_sub(1);
        match stage {
            Stage::Fill(pts) => {
                self.simplex.extend(pts.into_iter().zip(costs));
            }
            Stage::Shrink(pts) => {
                for (i, p) in pts.into_iter().zip(costs).enumerate() {
                    self.simplex[i + 1] = p;
                }
            }
            Stage::Reflect(xr) => {
                let fr = costs[0];
                let (f0, f_second) = (self.simplex[0].1, self.simplex[n - 1].1);
                if fr < f0 {
                    let c = self.centroid();
                    let xe = clamp(lerp(&c, &xr, 2.0));
                    self.stage = Stage::Expand { xr, fr, xe };
                    return;
                }
                if fr < f_second {
                    self.simplex[n] = (xr, fr);
                } else {
                    let c = self.centroid();
                    let outside = fr < self.simplex[n].1;
                    let toward = if outside { &xr } else { &self.simplex[n].0 };
                    let xc = clamp(lerp(&c, toward, 0.5));
                    self.stage = Stage::Contract { fr, xc, outside };
                    return;
                }
            }
            Stage::Expand { xr, fr, xe } => {
                let fe = costs[0];
                self.simplex[n] = if fe < fr { (xe, fe) } else { (xr, fr) };
            }
            Stage::Contract { fr, xc, outside } => {
                let fc = costs[0];
                let accept = if outside {
                    fc <= fr
                } else {
                    fc < self.simplex[n].1
                };
                if accept {
                    self.simplex[n] = (xc, fc);
                } else {
                    let x0 = self.simplex[0].0.clone();
                    let pts = self.simplex[1..]
                        .iter()
                        .map(|(x, _)| clamp(lerp(&x0, x, 0.5)))
                        .collect();
                    self.stage = Stage::Shrink(pts);
                    return;
                }
            }
            Stage::Done => return,
        }
        self.next_iteration();
    }

    fn pending_len(&self) -> usize {
        match &self.stage {
            Stage::Fill(p) | Stage::Shrink(p) => p.len(),
            Stage::Done => 0,
            _ => 1,
        }
    }

    /// Sorts the simplex; restarts it if it has collapsed, else reflects the worst vertex.
    fn next_iteration(&mut self) {
        // Stable: equal costs keep their order, so the run is the same for a seed.
        self.simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        let x0 = self.simplex[0].0.clone();
        let collapsed = self.simplex.iter().all(|(x, _)| {
            x.iter()
                .zip(&x0)
                .all(|(a, b)| (a - b).abs() <= self.opts.tol)
        });
        if collapsed {
            self.restarts += 1;
            self.simplex.truncate(1);
            let pts = around(&x0, self.opts.step, &mut self.rng);
            self.stage = Stage::Fill(pts);
            return;
        }
        let n = self.simplex.len() - 1;
        let c = self.centroid();
        let xr = clamp(lerp(&c, &self.simplex[n].0, -1.0));
        self.stage = Stage::Reflect(xr);
    }

    /// Centroid of every vertex but the worst.
    fn centroid(&self) -> Vec<f64> {
        let n = self.simplex.len() - 1;
        let d = self.simplex[0].0.len();
        let mut c = vec![0.0; d];
        for (x, _) in &self.simplex[..n] {
            for i in 0..d {
                c[i] += x[i];
            }
        }
        c.iter().map(|s| s / n as f64).collect()
    }

    /// The best point and its cost so far.
    pub fn best(&self) -> Option<(&[f64], f64)> {
        self.best.as_ref().map(|(x, f)| (x.as_slice(), *f))
    }

    /// Every evaluation's cost, in order.
    pub fn costs(&self) -> &[f64] {
        &self.costs
    }

    pub fn evaluations(&self) -> usize {
        self.evals
    }

    pub fn restarts(&self) -> usize {
        self.restarts
    }

    pub fn is_done(&self) -> bool {
        matches!(self.stage, Stage::Done)
    }
}

/// Minimises `f` over the box by asking and telling one batch at a time (on this thread).
pub fn minimize(f: impl Fn(&[f64]) -> f64, x0: &[f64], opts: Options) -> NelderMead {
    let mut nm = NelderMead::new(x0, opts);
    loop {
        let pts = nm.ask();
        if pts.is_empty() {
            return nm;
        }
        let costs: Vec<f64> = pts.iter().map(|p| f(p)).collect();
        nm.tell(&costs);
    }
}

/// a + t (b − a)  (t = −1: the reflection of b through a; ½: halfway; 2: expansion).
fn lerp(a: &[f64], b: &[f64], t: f64) -> Vec<f64> {
    a.iter().zip(b).map(|(a, b)| a + t * (b - a)).collect()
}

fn clamp(mut x: Vec<f64>) -> Vec<f64> {
    for v in &mut x {
        *v = if v.is_nan() { 0.5 } else { v.clamp(0.0, 1.0) };
    }
    x
}

/// d vertices x0 ± s·step·e_i (the sign pointing into the box when one side is too close).
fn around(x0: &[f64], step: f64, rng: &mut SplitMix64) -> Vec<Vec<f64>> {
    (0..x0.len())
        .map(|i| {
            let s = step * rng.uniform(0.75, 1.25);
            let mut sign = if rng.next_u64() & 1 == 0 { 1.0 } else { -1.0 };
            if x0[i] + sign * s > 1.0 || x0[i] + sign * s < 0.0 {
                sign = -sign;
            }
            let mut x = x0.to_vec();
            x[i] += sign * s;
            clamp(x)
        })
        .collect()
}
