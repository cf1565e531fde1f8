//! A deterministic derivative-free minimiser for box-bounded design problems with a
//! coverage constraint: coarse grid, then a mesh-adaptive direct search.
//!
//! Why this method: the coverage constraint is a step function of the design (the
//! fraction of discrete zone points reached), and sampled objectives (area, volume)
//! are piecewise constant at the grid's scale, so there are no gradients; the design
//! spaces are small (2-6 lengths). The coarse grid explores the whole box (no local
//! trap, and its values draw the objective figure); the search then polls, around the
//! best point, the coordinate directions plus seeded random directions (as in
//! MADS, Audet & Dennis 2006), keeps the best improving poll point and doubles the mesh
//! (up to the grid spacing), or halves the mesh when none improves. Infeasible points are ranked after every feasible one (the
//! extreme barrier of Audet & Dennis 2006, with the coverage deficit ranking infeasible
//! points among themselves), so a search that starts infeasible first climbs to
//! feasibility. The random directions become dense as the mesh refines, which lets the
//! search slide along a curved constraint boundary where fixed coordinate directions
//! would stall.
//!
//! Stopping: the mesh size falls below `min_step` in every variable (converged: no poll
//! direction improves at that resolution), or the evaluation budget is spent.
use rayon::prelude::*;

use super::error::DesignError;
use crate::rng::SplitMix64;

/// One evaluated design.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// Variable values (model length unit).
    pub x: Vec<f64>,
    /// Objective value (model units).
    pub objective: f64,
    /// Covered fraction of the zone.
    pub coverage: f64,
    /// Whether the coverage meets the requirement.
    pub feasible: bool,
}

impl Evaluation {
    /// Whether `self` ranks before `other`: feasible first, then lower objective;
    /// infeasible ones by higher coverage, then lower objective.
    pub fn better_than(&self, other: &Evaluation) -> bool {
        match (self.feasible, other.feasible) {
            (true, false) => true,
            (false, true) => false,
            (true, true) => self.objective < other.objective,
            (false, false) => {
                self.coverage > other.coverage
                    || (self.coverage == other.coverage && self.objective < other.objective)
            }
        }
    }
}

/// Why the search stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    /// The mesh fell below `min_step` with no improving poll point.
    MeshConverged,
    /// The evaluation budget was spent.
    EvaluationBudget,
}

/// The search's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchResult {
    /// The best design found.
    pub best: Evaluation,
    /// Coarse-grid evaluations, first variable fastest.
    pub grid: Vec<Evaluation>,
    /// Grid points per variable.
    pub grid_points: usize,
    /// Evaluations in all.
    pub evaluations: usize,
    /// Final mesh size per variable (model length unit).
    pub final_step: Vec<f64>,
    /// Why it stopped.
    pub stop: StopReason,
    /// Poll points of the last failed poll around the optimum (at the final mesh): what
    /// tells which constraints are active.
    pub last_poll: Vec<Evaluation>,
}

/// Search settings (see [`super::SolverOptions`] for the study-file form).
#[derive(Debug, Clone, PartialEq)]
pub struct SearchOptions {
    /// Coarse grid points per variable (at least 2).
    pub grid_points: usize,
    /// Final mesh size (model length unit).
    pub min_step: f64,
    /// Evaluation budget.
    pub max_evaluations: usize,
    /// Seed of the random poll bases.
    pub seed: u64,
}

/// Minimises `eval` over the box `bounds` (the `design` module docs describe the method).
/// `eval` is called from several threads; errors abort the search.
pub fn minimize(
    bounds: &[[f64; 2]],
    options: &SearchOptions,
    eval: &(dyn Fn(&[f64]) -> Result<Evaluation, DesignError> + Sync),
) -> Result<SearchResult, DesignError> {
    let g = options.grid_points.max(2);
    let width: Vec<f64> = bounds.iter().map(|b| b[1] - b[0]).collect();
    let grid = evaluate_coarse_grid(bounds, &width, g, options.max_evaluations, eval)?;
    let mut best_i = 0;
    for (i, e) in grid.iter().enumerate() {
        if e.better_than(&grid[best_i]) {
            best_i = i;
        }
    }
    let start = grid[best_i].clone();
    let mesh = mesh_adaptive_search(bounds, &width, g, options, eval, start, grid.len())?;
    Ok(SearchResult {
        best: mesh.best,
        grid,
        grid_points: g,
        evaluations: mesh.evaluations,
        final_step: width.iter().map(|w| w * mesh.step).collect(),
        stop: mesh.stop,
        last_poll: mesh.last_poll,
    })
}

/// Points per variable of the coarse grid: `grid`, or for 0 the default for `variables`
/// (41, 21, 9, 5, then 3), lowered (not below 2) until the grid fits the evaluation
/// budget. A grid given explicitly that exceeds the budget is an error, as is one of 2
/// points per variable that still does.
pub fn coarse_grid_points(
    grid: usize,
    variables: usize,
    max_evaluations: usize,
) -> Result<usize, String> {
    let size = |g: usize| {
        g.checked_pow(variables as u32)
            .filter(|n| *n <= max_evaluations)
    };
    let mut g = match grid {
        0 => [41, 21, 9, 5]
            .get(variables.max(1) - 1)
            .copied()
            .unwrap_or(3),
        g => g,
    };
    if grid == 0 {
        while g > 2 && size(g).is_none() {
            g -= 1;
        }
    }
    match size(g) {
        Some(_) => Ok(g),
        None => Err(format!(
            "a coarse grid of {g} points per variable over {variables} variables is {} designs, more than solver max_evaluations = {max_evaluations}: lower [solver] grid or raise max_evaluations",
            g.checked_pow(variables as u32)
                .map_or_else(|| format!("{g}^{variables}"), |n| n.to_string())
        )),
    }
}

/// The design at point `u` of the unit box (clamped into it): the box `bounds` of
/// widths `width`.
fn design_point(bounds: &[[f64; 2]], width: &[f64], u: &[f64]) -> Vec<f64> {
    (0..bounds.len())
        .map(|i| bounds[i][0] + u[i].clamp(0.0, 1.0) * width[i])
        .collect()
}

/// Evaluates the coarse grid of `g` points per variable over the box, in parallel,
/// first variable fastest; a grid beyond the evaluation budget is an error.
fn evaluate_coarse_grid(
    bounds: &[[f64; 2]],
    width: &[f64],
    g: usize,
    max_evaluations: usize,
    eval: &(dyn Fn(&[f64]) -> Result<Evaluation, DesignError> + Sync),
) -> Result<Vec<Evaluation>, DesignError> {
    let k = bounds.len();
    let total = g
        .checked_pow(k as u32)
        .filter(|n| *n <= max_evaluations.max(1))
        .ok_or_else(|| {
            DesignError::Solver(format!(
                "a coarse grid of {g}^{k} points exceeds the budget of {max_evaluations} evaluations"
            ))
        })?;
    (0..total)
        .into_par_iter()
        .map(|mut idx| {
            let mut u = vec![0.0; k];
            for ui in u.iter_mut() {
                *ui = (idx % g) as f64 / (g - 1) as f64;
                idx /= g;
            }
            eval(&design_point(bounds, width, &u))
        })
        .collect::<Result<_, _>>()
}

/// Where the mesh-adaptive search ended.
struct MeshSearch {
    best: Evaluation,
    /// Evaluations in all, the coarse grid's included.
    evaluations: usize,
    /// Final mesh size in the unit box.
    step: f64,
    stop: StopReason,
    last_poll: Vec<Evaluation>,
}

/// The mesh-adaptive direct search in the unit box from `start` (the best grid point),
/// with `evaluations` already spent: poll, move to the best improving point and double
/// the mesh (up to the grid spacing), else halve it.
fn mesh_adaptive_search(
    bounds: &[[f64; 2]],
    width: &[f64],
    g: usize,
    options: &SearchOptions,
    eval: &(dyn Fn(&[f64]) -> Result<Evaluation, DesignError> + Sync),
    start: Evaluation,
    mut evaluations: usize,
) -> Result<MeshSearch, DesignError> {
    let k = bounds.len();
    let mut best = start;
    let mut u: Vec<f64> = (0..k)
        .map(|i| (best.x[i] - bounds[i][0]) / width[i])
        .collect();
    let max_width = width.iter().copied().fold(0.0, f64::max);
    let h_min = options.min_step / max_width;
    let h0 = 1.0 / (g - 1) as f64;
    let mut h = h0;
    let mut rng = SplitMix64::new(options.seed);
    let mut last_poll = Vec::new();
    let stop = loop {
        if h < h_min {
            break StopReason::MeshConverged;
        }
        if evaluations >= options.max_evaluations {
            break StopReason::EvaluationBudget;
        }
        let dirs = poll_directions(k, &mut rng);
        let mut points: Vec<Vec<f64>> = Vec::with_capacity(dirs.len());
        for d in &dirs {
            let p: Vec<f64> = (0..k).map(|i| (u[i] + h * d[i]).clamp(0.0, 1.0)).collect();
            if p.iter().zip(&u).any(|(a, b)| (a - b).abs() > 1e-15) && !points.contains(&p) {
                points.push(p);
            }
        }
        let polled: Vec<(Vec<f64>, Evaluation)> = points
            .into_par_iter()
            .map(|p| eval(&design_point(bounds, width, &p)).map(|e| (p, e)))
            .collect::<Result<_, _>>()?;
        evaluations += polled.len();
        let mut winner: Option<usize> = None;
        for (i, (_, e)) in polled.iter().enumerate() {
            if e.better_than(winner.map_or(&best, |w| &polled[w].1)) {
                winner = Some(i);
            }
        }
        match winner {
            Some(w) => {
                u = polled[w].0.clone();
                best = polled[w].1.clone();
                h = (2.0 * h).min(h0);
            }
            None => {
                last_poll = polled.into_iter().map(|(_, e)| e).collect();
                h *= 0.5;
            }
        }
    };
    Ok(MeshSearch {
        best,
        evaluations,
        step: h,
        stop,
        last_poll,
    })
}

/// `+-e_i`, and `8 k` seeded random unit directions with their negatives (for two
/// variables, 16 directions evenly spread on the circle from a random angle).
fn poll_directions(k: usize, rng: &mut SplitMix64) -> Vec<Vec<f64>> {
    let mut out = Vec::with_capacity(18 * k);
    for i in 0..k {
        let mut e = vec![0.0; k];
        e[i] = 1.0;
        out.push(e.clone());
        e[i] = -1.0;
        out.push(e);
    }
    if k == 2 {
        let phase = rng.uniform(0.0, std::f64::consts::TAU);
        for j in 0..16 {
            let t = phase + std::f64::consts::TAU * j as f64 / 16.0;
            out.push(vec![t.cos(), t.sin()]);
        }
        return out;
    }
    for _ in 0..8 * k {
        // A uniform direction: normalised Gaussian-free sample of the cube, rejected outside the ball.
        let v = loop {
            let v: Vec<f64> = (0..k).map(|_| rng.uniform(-1.0, 1.0)).collect();
            let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
            if n > 1e-3 && n <= 1.0 {
                break v.into_iter().map(|x| x / n).collect::<Vec<f64>>();
            }
        };
        out.push(v.iter().map(|x| -x).collect());
        out.push(v);
    }
    out
}
