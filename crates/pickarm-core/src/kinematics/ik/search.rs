//! The numeric search of a reachability decision: Levenberg-Marquardt from a fixed,
//! seeded list of starts (the closed-form answers outside the limits first, so the
//! solver slides them into the ranges; then the zero configuration; then the points of
//! a seeded low-discrepancy sequence over the joint ranges, which cover them more evenly
//! than random points), each converged answer polished and checked against the goal. The
//! list never depends on the caller's current configuration, so every command asking
//! the same question gets the same answer.
use super::goal::Goal;
use super::numeric::{IkOptions, lm_start, polish};
use crate::kinematics::data::KinematicsData;
use crate::kinematics::fk::gripper_pose;
use crate::model::JointKind;
use crate::model::Model;
use crate::rng::Kronecker;

/// One checked numeric answer.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Found {
    pub joints: Vec<f64>,
    pub position_error: f64,
    pub orientation_error: f64,
    pub deviation: f64,
}

/// How a search went.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct SearchStats {
    /// Starts run.
    pub starts: usize,
    /// Iterations over all starts.
    pub iterations: usize,
    /// Position residual of the best start that did not converge (m).
    pub best_position_error: f64,
    /// Orientation residual of that start (rad).
    pub best_orientation_error: f64,
}

/// What to search for.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Search<'a> {
    pub goal: &'a Goal,
    pub options: &'a IkOptions,
    /// Hold every joint inside its range (else the ranges are ignored).
    pub within_limits: bool,
    /// Stop after this many distinct answers.
    pub want: usize,
    /// After the seeds, the zero configuration and the seeded random starts too.
    pub restarts: bool,
}

/// Runs `search` from `seeds`, then the zero configuration, then
/// `options.max_starts` seeded random configurations; answers go into `found` (distinct
/// configurations only, checked by forward kinematics).
pub(crate) fn numeric_search(
    model: &Model,
    data: &mut KinematicsData,
    search: &Search,
    seeds: &[Vec<f64>],
    found: &mut Vec<Found>,
) -> SearchStats {
    let n = model.dof();
    let target = search.goal.target();
    let mask = search.goal.mask();
    let sequence = Kronecker::new(n, search.options.seed);
    let reach = model.reach_bound().max(1.0);
    let mut stats = SearchStats {
        best_position_error: f64::INFINITY,
        best_orientation_error: f64::INFINITY,
        ..SearchStats::default()
    };
    let mut best_cost = f64::INFINITY;
    let mut q = vec![0.0; n];
    let total = if search.restarts {
        seeds.len() + 1 + search.options.max_starts
    } else {
        seeds.len()
    };
    for start in 0..total {
        if found.len() >= search.want {
            break;
        }
        start_configuration(model, seeds, start, &sequence, reach, &mut q);
        let run = lm_start(
            model,
            data,
            &target,
            mask,
            search.options,
            search.within_limits,
            &mut q,
        );
        stats.starts += 1;
        stats.iterations += run.iterations;
        if !run.converged {
            if run.cost < best_cost {
                best_cost = run.cost;
                stats.best_position_error = run.position_error;
                stats.best_orientation_error = run.orientation_error;
            }
            continue;
        }
        if let Some(f) = polished_answer(model, data, search, &mut q, found) {
            found.push(f);
        }
    }
    stats
}

/// Start `start` of the list into `q`: a seed, the zero configuration, or point
/// `start - seeds - 1` of the low-discrepancy sequence over the joint ranges (a revolute
/// joint's within one turn about 0, a prismatic one's within the reach).
#[inline]
fn start_configuration(
    model: &Model,
    seeds: &[Vec<f64>],
    start: usize,
    sequence: &Kronecker,
    reach: f64,
    q: &mut [f64],
) {
    if start < seeds.len() {
        q.copy_from_slice(&seeds[start]);
    } else if start == seeds.len() {
        q.iter_mut().for_each(|v| *v = 0.0);
    } else {
        let index = (start - seeds.len()) as u64;
        for (k, (v, j)) in q.iter_mut().zip(model.joints()).enumerate() {
            let [lo, hi] = j.limits();
            let (a, b) = match j.kind() {
                JointKind::Revolute => {
                    (lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI))
                }
                JointKind::Prismatic => (lo.max(-reach), hi.min(reach)),
            };
            *v = (a + (b - a) * sequence.unit(index, k)).clamp(lo, hi);
        }
    }
}

/// A converged start's answer polished and checked: the goal met by forward kinematics,
/// inside the ranges when the search holds them, and a configuration not found yet.
#[inline]
fn polished_answer(
    model: &Model,
    data: &mut KinematicsData,
    search: &Search,
    q: &mut [f64],
    found: &[Found],
) -> Option<Found> {
    let mask = search.goal.mask();
    let polish_target = search.goal.polish_target(&gripper_pose(model, q));
    polish(model, data, &polish_target, mask, q, search.within_limits);
    let check = search.goal.check(&gripper_pose(model, q));
    if !check.passes() {
        return None;
    }
    if search.within_limits
        && !model
            .joints()
            .iter()
            .zip(q.iter())
            .all(|(j, v)| j.within_limits(*v))
    {
        return None;
    }
    if found
        .iter()
        .any(|f| super::configurations::same_configuration(model, &f.joints, q))
    {
        return None;
    }
    Some(Found {
        joints: q.to_vec(),
        position_error: check.position_error,
        orientation_error: check.orientation_error,
        deviation: check.deviation,
    })
}
