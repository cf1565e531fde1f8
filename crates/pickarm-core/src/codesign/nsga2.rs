//! NSGA-II (Deb, Pratap, Agarwal and Meyarivan, "A fast and elitist multiobjective
//! genetic algorithm: NSGA-II", IEEE TEVC 6(2), 2002) with Deb's constraint domination
//! (a feasible design beats an infeasible one; of two infeasible ones the smaller total
//! violation wins), simulated binary crossover (SBX, eta 15, probability 0.9, each
//! variable with probability 0.5) and bounded polynomial mutation (eta 20, probability
//! 1/n per variable): the defaults of pymoo's `NSGA2`, so a run compares with pymoo's at
//! the same budget. Stepped and listed variables are snapped onto their domain after
//! every operator; an offspring equal to a survivor or to an earlier offspring is
//! mutated again, and after a few tries one of its variables is drawn anew (small
//! polynomial steps rarely leave a discrete value).
//!
//! The search is ask / tell: [`Nsga2::ask`] gives the designs of the next generation
//! that have not been scored yet, [`Nsga2::tell`] takes their scores in the same order.
//! Who scores them (rayon here, a Dask cluster from Python) does not change the run:
//! every random choice is drawn from one seeded sequence in a fixed order, and equal
//! designs are scored once (the archive is keyed by the values' bits).
use std::collections::HashMap;

use super::evaluate::DesignScore;
use super::metric::Sense;
use super::study::{CodesignStudy, SearchSettings};
use super::variable::Variable;
use crate::rng::SplitMix64;

/// SBX distribution index.
pub const SBX_ETA: f64 = 15.0;
/// SBX probability per pair.
pub const SBX_PROBABILITY: f64 = 0.9;
/// Polynomial-mutation distribution index.
pub const MUTATION_ETA: f64 = 20.0;
/// Tries to make an offspring that is not already in the population.
const DUPLICATE_TRIES: usize = 20;

/// What a search varies and minimises: the variables, and per objective the index of
/// its metric in a score with its sense.
#[derive(Debug, Clone)]
pub struct Problem {
    /// The variables (bounds and domains).
    pub variables: Vec<Variable>,
    /// `(index into a score's metrics, sense)` per objective.
    pub objectives: Vec<(usize, Sense)>,
    /// Metrics per score.
    pub metric_count: usize,
}

/// The state of one NSGA-II run.
#[derive(Debug, Clone)]
pub struct Nsga2 {
    variables: Vec<Variable>,
    /// `(index into a score's metrics, sense)` per objective.
    objectives: Vec<(usize, Sense)>,
    metric_count: usize,
    population_size: usize,
    generations: usize,
    max_evaluations: usize,
    rng: SplitMix64,
    /// Every design scored, in the order scored.
    archive: Vec<DesignScore>,
    index: HashMap<Vec<u64>, usize>,
    /// The survivors (archive indices) with their rank and crowding distance.
    population: Vec<Member>,
    /// The generation asked for, waiting for its scores.
    pending: Vec<Vec<f64>>,
    /// Generations selected so far (0 before the first population is scored).
    completed: usize,
    done: bool,
}

#[derive(Debug, Clone, Copy)]
struct Member {
    design: usize,
    rank: usize,
    crowding: f64,
}

impl Nsga2 {
    /// A run of `study`'s search; the first population is the design as written (on the
    /// variables' domains) and uniform random designs.
    pub fn new(study: &CodesignStudy) -> Self {
        let objectives: Vec<(usize, Sense)> = study
            .objectives
            .iter()
            .map(|o| {
                let k = study.metrics.iter().position(|m| *m == o.metric);
                (k.expect("objectives are measured"), o.sense)
            })
            .collect();
        let problem = Problem {
            variables: study.variables.clone(),
            objectives,
            metric_count: study.metrics.len(),
        };
        Self::for_problem(problem, &study.search, &study.written_values)
    }

    /// A run over any `problem` (scores with `metric_count` metrics, objectives taken
    /// from them), starting from `first` and random designs.
    pub fn for_problem(problem: Problem, settings: &SearchSettings, first: &[f64]) -> Self {
        Self {
            variables: problem.variables,
            objectives: problem.objectives,
            metric_count: problem.metric_count,
            population_size: settings.population,
            generations: settings.generations,
            max_evaluations: settings.max_evaluations,
            rng: SplitMix64::new(settings.seed),
            archive: Vec::new(),
            index: HashMap::new(),
            population: Vec::new(),
            pending: Vec::new(),
            completed: 0,
            done: false,
        }
        .with_first_generation(first)
    }

    fn with_first_generation(mut self, written: &[f64]) -> Self {
        let mut designs: Vec<Vec<f64>> = vec![self.snap(written)];
        let mut tries = 0;
        while designs.len() < self.population_size && tries < self.population_size * 50 {
            tries += 1;
            let x: Vec<f64> = self
                .variables
                .iter()
                .map(|v| v.snap(self.rng.uniform(v.bounds[0], v.bounds[1])))
                .collect();
            if !designs.contains(&x) {
                designs.push(x);
            }
        }
        self.pending = designs;
        self
    }

    /// The designs of the pending generation not scored yet (each once, in order, at
    /// most the budget left); `None` when the search is over.
    pub fn ask(&self) -> Option<Vec<Vec<f64>>> {
        if self.done {
            return None;
        }
        let mut out: Vec<Vec<f64>> = Vec::new();
        let left = self.max_evaluations.saturating_sub(self.archive.len());
        for x in &self.pending {
            if out.len() >= left {
                break;
            }
            if !self.index.contains_key(&key(x)) && !out.contains(x) {
                out.push(x.clone());
            }
        }
        Some(out)
    }

    /// Takes the scores of what [`ask`](Self::ask) gave (same order), selects the
    /// survivors and makes the next generation.
    pub fn tell(&mut self, scores: Vec<DesignScore>) -> Result<(), String> {
        let asked = self.ask().unwrap_or_default();
        if scores.len() != asked.len() {
            return Err(format!(
                "the search asked for {} designs, got {} scores",
                asked.len(),
                scores.len()
            ));
        }
        for (x, s) in asked.iter().zip(&scores) {
            if &s.values != x {
                return Err(format!(
                    "a score is of design {:?}, the search asked for {x:?}",
                    s.values
                ));
            }
            if s.metrics.len() != self.metric_count {
                return Err(format!(
                    "a score has {} metrics, the study measures {}",
                    s.metrics.len(),
                    self.metric_count
                ));
            }
            let objectives_finite = self
                .objectives
                .iter()
                .all(|&(k, _)| s.metrics[k].is_finite());
            let consistent = if s.feasible {
                s.violation == 0.0 && objectives_finite
            } else {
                s.violation > 0.0
            };
            if !consistent {
                return Err(format!(
                    "a score of design {x:?} is not consistent: feasible {}, violation {}, objectives finite {objectives_finite}",
                    s.feasible, s.violation
                ));
            }
        }
        for (x, s) in asked.iter().zip(scores) {
            self.index.insert(key(x), self.archive.len());
            self.archive.push(s);
        }
        let mut members: Vec<usize> = self
            .population
            .iter()
            .map(|m| m.design)
            .chain(
                self.pending
                    .iter()
                    .filter_map(|x| self.index.get(&key(x)).copied()),
            )
            .collect();
        let mut seen = std::collections::HashSet::new();
        members.retain(|d| seen.insert(*d));
        self.population = self.survivors(&members);
        self.completed += 1;
        self.pending.clear();
        if self.completed > self.generations || self.archive.len() >= self.max_evaluations {
            self.done = true;
        } else {
            self.pending = self.offspring();
        }
        Ok(())
    }

    /// Every design scored, in the order scored.
    pub fn archive(&self) -> &[DesignScore] {
        &self.archive
    }

    /// The survivors of the last generation (archive indices), best rank first.
    pub fn population(&self) -> Vec<usize> {
        self.population.iter().map(|m| m.design).collect()
    }

    /// Generations selected (the first population counts as generation 0).
    pub fn generations_done(&self) -> usize {
        self.completed.saturating_sub(1)
    }

    fn snap(&self, x: &[f64]) -> Vec<f64> {
        self.variables
            .iter()
            .zip(x)
            .map(|(v, &x)| v.snap(x))
            .collect()
    }

    /// Objective values as minimised.
    fn objectives_of(&self, d: usize) -> Vec<f64> {
        let s = &self.archive[d];
        self.objectives
            .iter()
            .map(|&(k, sense)| sense.minimised(s.metrics[k]))
            .collect()
    }

    /// Deb's constrained domination of design `a` over `b`.
    fn dominates(&self, a: usize, b: usize) -> bool {
        let (sa, sb) = (&self.archive[a], &self.archive[b]);
        match (sa.feasible, sb.feasible) {
            (true, false) => true,
            (false, true) => false,
            (false, false) => sa.violation < sb.violation,
            (true, true) => pareto_dominates(&self.objectives_of(a), &self.objectives_of(b)),
        }
    }

    /// Fast non-dominated sort of `designs` into fronts (each in input order).
    fn fronts(&self, designs: &[usize]) -> Vec<Vec<usize>> {
        let n = designs.len();
        let mut dominated_by = vec![0usize; n];
        let mut dominates: Vec<Vec<usize>> = vec![Vec::new(); n];
        for i in 0..n {
            for j in 0..n {
                if i != j && self.dominates(designs[i], designs[j]) {
                    dominates[i].push(j);
                    dominated_by[j] += 1;
                }
            }
        }
        let mut fronts = Vec::new();
        let mut current: Vec<usize> = (0..n).filter(|&i| dominated_by[i] == 0).collect();
        while !current.is_empty() {
            let mut next = Vec::new();
            for &i in &current {
                for &j in &dominates[i] {
                    dominated_by[j] -= 1;
                    if dominated_by[j] == 0 {
                        next.push(j);
                    }
                }
            }
            next.sort_unstable();
            fronts.push(current.iter().map(|&i| designs[i]).collect());
            current = next;
        }
        fronts
    }

    /// Crowding distances of one front (same order).
    // `k` is the objective within every design's values, not an index into one list.
    #[allow(clippy::needless_range_loop)]
    fn crowding(&self, front: &[usize]) -> Vec<f64> {
        let n = front.len();
        let mut distance = vec![0.0; n];
        let values: Vec<Vec<f64>> = front.iter().map(|&d| self.objectives_of(d)).collect();
        if values.iter().any(|v| v.iter().any(|x| !x.is_finite())) {
            return distance;
        }
        for k in 0..self.objectives.len() {
            let mut order: Vec<usize> = (0..n).collect();
            order.sort_by(|&a, &b| values[a][k].total_cmp(&values[b][k]).then(a.cmp(&b)));
            let (lo, hi) = (values[order[0]][k], values[order[n - 1]][k]);
            distance[order[0]] = f64::INFINITY;
            distance[order[n - 1]] = f64::INFINITY;
            if hi > lo {
                for w in 1..n.saturating_sub(1) {
                    distance[order[w]] +=
                        (values[order[w + 1]][k] - values[order[w - 1]][k]) / (hi - lo);
                }
            }
        }
        distance
    }

    /// The best `population_size` of `designs` by rank, then crowding distance.
    fn survivors(&self, designs: &[usize]) -> Vec<Member> {
        let mut out = Vec::new();
        for (rank, front) in self.fronts(designs).into_iter().enumerate() {
            let crowding = self.crowding(&front);
            let mut members: Vec<Member> = front
                .iter()
                .zip(&crowding)
                .map(|(&design, &crowding)| Member {
                    design,
                    rank,
                    crowding,
                })
                .collect();
            if out.len() + members.len() > self.population_size {
                members.sort_by(|a, b| {
                    b.crowding
                        .total_cmp(&a.crowding)
                        .then(a.design.cmp(&b.design))
                });
                members.truncate(self.population_size - out.len());
            }
            out.extend(members);
            if out.len() >= self.population_size {
                break;
            }
        }
        out
    }

    /// Binary tournament: the lower rank, then the larger crowding distance, then the
    /// first drawn.
    fn tournament(&mut self) -> usize {
        let n = self.population.len();
        let a = self.population[(self.rng.next_u64() % n as u64) as usize];
        let b = self.population[(self.rng.next_u64() % n as u64) as usize];
        let a_wins = a.rank < b.rank || (a.rank == b.rank && a.crowding >= b.crowding);
        if a_wins { a.design } else { b.design }
    }

    /// The next generation: pairs of tournament winners crossed (SBX) and mutated; an
    /// offspring equal to a survivor or an earlier offspring is mutated again.
    fn offspring(&mut self) -> Vec<Vec<f64>> {
        let existing: Vec<Vec<f64>> = self
            .population
            .iter()
            .map(|m| self.archive[m.design].values.clone())
            .collect();
        let mut out: Vec<Vec<f64>> = Vec::new();
        while out.len() < self.population_size {
            let (w1, w2) = (self.tournament(), self.tournament());
            let p1 = self.archive[w1].values.clone();
            let p2 = self.archive[w2].values.clone();
            let (c1, c2) = self.crossover(&p1, &p2);
            for child in [c1, c2] {
                if out.len() >= self.population_size {
                    break;
                }
                let mutated = self.mutate(&child);
                let mut x = self.snap(&mutated);
                for attempt in 0..DUPLICATE_TRIES {
                    if !existing.contains(&x) && !out.contains(&x) {
                        break;
                    }
                    // Small polynomial steps rarely leave a stepped or listed value:
                    // after a few, one variable is drawn anew.
                    let mutated = if attempt < DUPLICATE_TRIES / 4 {
                        self.mutate(&x)
                    } else {
                        self.reset_one(&x)
                    };
                    x = self.snap(&mutated);
                }
                out.push(x);
            }
        }
        out
    }

    /// SBX of two parents (bounded form, as in Deb's and pymoo's code).
    fn crossover(&mut self, p1: &[f64], p2: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let mut c1 = p1.to_vec();
        let mut c2 = p2.to_vec();
        if self.rng.next_f64() > SBX_PROBABILITY {
            return (c1, c2);
        }
        for (i, v) in self.variables.iter().enumerate() {
            if self.rng.next_f64() > 0.5 || (p1[i] - p2[i]).abs() <= 1e-14 {
                continue;
            }
            let [lo, hi] = v.bounds;
            let (y1, y2) = (p1[i].min(p2[i]), p1[i].max(p2[i]));
            let u = self.rng.next_f64();
            let spread = |beta: f64| {
                let alpha = 2.0 - beta.powf(-(SBX_ETA + 1.0));
                if u <= 1.0 / alpha {
                    (u * alpha).powf(1.0 / (SBX_ETA + 1.0))
                } else {
                    (1.0 / (2.0 - u * alpha)).powf(1.0 / (SBX_ETA + 1.0))
                }
            };
            let bq1 = spread(1.0 + 2.0 * (y1 - lo) / (y2 - y1));
            let bq2 = spread(1.0 + 2.0 * (hi - y2) / (y2 - y1));
            let a = (0.5 * ((y1 + y2) - bq1 * (y2 - y1))).clamp(lo, hi);
            let b = (0.5 * ((y1 + y2) + bq2 * (y2 - y1))).clamp(lo, hi);
            if self.rng.next_f64() <= 0.5 {
                c1[i] = b;
                c2[i] = a;
            } else {
                c1[i] = a;
                c2[i] = b;
            }
        }
        (c1, c2)
    }

    /// `x` with one variable (drawn uniformly) set to a uniform value in its bounds.
    fn reset_one(&mut self, x: &[f64]) -> Vec<f64> {
        let mut y = x.to_vec();
        let i = (self.rng.next_u64() % self.variables.len() as u64) as usize;
        let [lo, hi] = self.variables[i].bounds;
        y[i] = self.rng.uniform(lo, hi);
        y
    }

    /// Bounded polynomial mutation, each variable with probability 1/n.
    fn mutate(&mut self, x: &[f64]) -> Vec<f64> {
        let n = self.variables.len();
        let mut y = x.to_vec();
        for (i, v) in self.variables.iter().enumerate() {
            if self.rng.next_f64() > 1.0 / n as f64 {
                continue;
            }
            let [lo, hi] = v.bounds;
            let width = hi - lo;
            if width <= 0.0 {
                continue;
            }
            let d1 = (y[i] - lo) / width;
            let d2 = (hi - y[i]) / width;
            let u = self.rng.next_f64();
            let power = 1.0 / (MUTATION_ETA + 1.0);
            let dq = if u < 0.5 {
                let val = 2.0 * u + (1.0 - 2.0 * u) * (1.0 - d1).powf(MUTATION_ETA + 1.0);
                val.powf(power) - 1.0
            } else {
                let val = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * (1.0 - d2).powf(MUTATION_ETA + 1.0);
                1.0 - val.powf(power)
            };
            y[i] = (y[i] + dq * width).clamp(lo, hi);
        }
        y
    }
}

/// The archive key of a design: its values' bits.
fn key(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

/// Whether `a` is no worse than `b` in every objective and better in one (minimised).
pub fn pareto_dominates(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| x <= y) && a.iter().zip(b).any(|(x, y)| x < y)
}
