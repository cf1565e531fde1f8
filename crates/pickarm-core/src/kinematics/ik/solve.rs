//! One entry point over every solver: the reachability decision every command shares
//! (`ik`, zone coverage, the dexterity map, picking) and the solutions behind it, each
//! verified by forward kinematics, listed once per distinct configuration, checked
//! against the limits, and the one a selection rule picks.
//!
//! The decision is [`solve_ik`]: the closed forms where they apply (exactly for the
//! goals they cover, sampled for approach cones, gripper rolls, held and redundant
//! joints); then, when none of their answers is inside the limits, the numeric search
//! of [`super::search`] from a fixed list of starts seeded by those answers; and when
//! that finds nothing, the reason: out of reach (proved), outside the joint limits,
//! approach impossible, or not found after so many starts. The caller's current
//! configuration chooses among the solutions but never changes the decision.
use super::answer::{IkAnswer, IkCandidate, SolverUsed};
use super::closed::{Coverage, Raw, Sink, closed_form_candidates};
use super::collect::Collector;
use super::configurations::{MAX_TURN_COPIES, turn_copies};
use super::error::IkError;
use super::goal::Goal;
use super::request::{IkMethod, IkRequest, IkSearch, MAX_NUMERIC_SOLUTIONS, Selection};
use super::search::SearchStats;
use super::select::default_joint_weights;
use crate::kinematics::data::KinematicsData;
use crate::model::Model;

/// Solves `request` on `model`: the reachability decision and every solution behind it
/// (see the module docs), each verified by FK, their limit checks, the chosen one.
/// Errors say why there is none: proved out of reach, outside the joint limits only,
/// approach impossible, not found after so many starts, or a malformed request.
pub fn solve_ik(model: &Model, request: &IkRequest) -> Result<IkAnswer, IkError> {
    let mut data = KinematicsData::new(model);
    solve_ik_with(model, &mut data, request)
}

/// [`solve_ik`] with the caller's scratch (no allocation for the numeric solver's
/// buffers; a binding calling in a loop reuses one `data`).
pub fn solve_ik_with(
    model: &Model,
    data: &mut KinematicsData,
    request: &IkRequest,
) -> Result<IkAnswer, IkError> {
    decide(model, data, request, true)
}

/// Whether `request`'s target is reachable inside the limits: the decision of
/// [`solve_ik`] without listing the solutions or classifying a failure (what design
/// loops ask per point).
pub fn reaches(model: &Model, data: &mut KinematicsData, request: &IkRequest) -> bool {
    let first = IkRequest {
        search: IkSearch::First,
        turns: false,
        ..request.clone()
    };
    matches!(decide(model, data, &first, false), Ok(a) if a.chosen.is_some())
}

/// The solver [`solve_ik`] uses first for `request` on `model` (also when it then fails).
pub fn solver_for(model: &Model, request: &IkRequest) -> SolverUsed {
    if request.method == IkMethod::Numeric {
        return SolverUsed::Numeric;
    }
    match Goal::of(model, request) {
        Ok(goal) => {
            let mut probe = NullSink;
            match closed_form_candidates(model, request, &goal, &mut probe) {
                Coverage::None(_) => SolverUsed::Numeric,
                _ => SolverUsed::Analytic,
            }
        }
        Err(_) => SolverUsed::Numeric,
    }
}

/// A sink that takes nothing (asks to stop at once): probes which closed form applies.
struct NullSink;

impl Sink for NullSink {
    fn push(&mut self, _: Raw) -> bool {
        true
    }
    fn end_direction(&mut self) -> bool {
        true
    }
}

/// The decision of [`solve_ik`] (see the module docs); with `classify` false a failure
/// is reported as not found without finding out why.
fn decide(
    model: &Model,
    data: &mut KinematicsData,
    request: &IkRequest,
    classify: bool,
) -> Result<IkAnswer, IkError> {
    request.validate(model)?;
    let goal = Goal::of(model, request)?;
    check_reach_bound(model, &goal)?;
    let first = request.search == IkSearch::First;
    let mut found = Collector::new(model, data, request, &goal);
    let coverage = match request.method {
        IkMethod::Numeric => Coverage::None(String::new()),
        _ => closed_form_candidates(model, request, &goal, &mut found),
    };
    let (mut solver, mut note) = first_solver(&coverage, request.method)?;
    let mut stats = SearchStats::default();
    let sampled = !matches!(coverage, Coverage::Complete(_));
    if !found.any_within && sampled && request.method != IkMethod::Analytic {
        // The closed forms' answers outside the limits seed the numeric search.
        let seeds = numeric_seeds(model, &found.raw_seeds);
        stats = found.numeric(
            &goal,
            true,
            &seeds,
            if first { 1 } else { MAX_NUMERIC_SOLUTIONS },
        );
        if found.any_within && solver == SolverUsed::Analytic {
            solver = SolverUsed::Numeric;
            note = Some("numeric IK: no closed-form solution within the limits at the sampled approaches and joint values; found from the closed-form answers and seeded starts".into());
        }
    }
    if found.any_within && !first && solver == SolverUsed::Numeric {
        found.numeric_from_start(&goal);
    }
    if !found.any_within {
        if !classify {
            return Err(IkError::NotFound {
                starts: stats.starts,
                iterations: stats.iterations,
                position_error: stats.best_position_error,
                orientation_error: stats.best_orientation_error,
            });
        }
        if found.candidates.is_empty() {
            found.classify(&goal, &coverage, stats)?;
        }
    }
    let Collector {
        candidates,
        turns_cut,
        ..
    } = found;
    let mut solutions = candidates;
    if request.turns {
        list_turn_copies(model, &mut solutions, &mut note);
    }
    let _ = turns_cut;
    let chosen = choose(model, &solutions, request);
    Ok(IkAnswer {
        solver,
        solutions,
        chosen,
        note,
    })
}

/// Proved out of reach: the goal farther from the base origin than the reach bound.
fn check_reach_bound(model: &Model, goal: &Goal) -> Result<(), IkError> {
    let base = model.world_from_base().translation;
    let distance = (goal.position - base).norm();
    let bound = model.reach_bound();
    if distance > bound * (1.0 + 1e-12) + 1e-12 {
        return Err(IkError::OutOfReach { distance, bound });
    }
    Ok(())
}

/// The solver that answers first, with why the numeric one does for an automatic
/// request; an analytic-only request without a closed form is refused.
fn first_solver(
    coverage: &Coverage,
    method: IkMethod,
) -> Result<(SolverUsed, Option<String>), IkError> {
    match (coverage, method) {
        (Coverage::None(reason), IkMethod::Analytic) => Err(IkError::NotInFamily {
            reason: reason.clone(),
        }),
        (Coverage::None(reason), IkMethod::Auto) => {
            Ok((SolverUsed::Numeric, Some(format!("numeric IK: {reason}"))))
        }
        (Coverage::None(_), IkMethod::Numeric) => Ok((SolverUsed::Numeric, None)),
        _ => Ok((SolverUsed::Analytic, None)),
    }
}

/// Each solution's whole-turn copies within the joint ranges, with a note when some are
/// left out (at most [`MAX_TURN_COPIES`] per solution).
fn list_turn_copies(model: &Model, solutions: &mut [IkCandidate], note: &mut Option<String>) {
    for s in solutions {
        let (copies, total) = turn_copies(model, &s.joints);
        if total > copies.len() {
            let cut = total - copies.len();
            let msg = format!(
                "{cut} whole-turn copies of a solution not listed (at most {} per solution)",
                MAX_TURN_COPIES
            );
            *note = Some(match note.take() {
                Some(n) => format!("{n}; {msg}"),
                None => msg,
            });
        }
        s.turns = copies;
    }
}

/// At most this many closed-form answers outside the limits seed the numeric search.
const MAX_CLOSED_FORM_SEEDS: usize = 32;

/// The seeds of the numeric search from the closed forms' answers outside the limits:
/// those nearest the ranges first (least total excess; ties in the order found), at most
/// [`MAX_CLOSED_FORM_SEEDS`]. A sampled scan of a lift arm's cone yields thousands, each
/// a Levenberg-Marquardt run; the nearest slide into the ranges soonest.
fn numeric_seeds(model: &Model, raw: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let excess = |q: &[f64]| -> f64 {
        model
            .joints()
            .iter()
            .zip(q)
            .map(|(j, &v)| j.limit_excess(v).abs())
            .sum()
    };
    let mut order: Vec<(f64, usize)> = raw
        .iter()
        .enumerate()
        .map(|(i, q)| (excess(q), i))
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    order
        .into_iter()
        .take(MAX_CLOSED_FORM_SEEDS)
        .map(|(_, i)| raw[i].clone())
        .collect()
}
fn choose(model: &Model, solutions: &[IkCandidate], request: &IkRequest) -> Option<usize> {
    let from = &request.from;
    let travel = |q: &[f64]| -> f64 { q.iter().zip(from).map(|(a, b)| (a - b).abs()).sum() };
    let key = |q: &[f64]| -> (f64, f64) {
        match &request.selection {
            Selection::Nearest(w) => {
                let weights = w.clone().unwrap_or_else(|| default_joint_weights(model));
                let c = q
                    .iter()
                    .zip(from)
                    .zip(&weights)
                    .map(|((a, b), w)| w * (a - b).abs())
                    .sum();
                (c, travel(q))
            }
            Selection::Shortest(speed) => {
                let t = model
                    .joints()
                    .iter()
                    .zip(q.iter().zip(from))
                    .map(|(j, (a, b))| (a - b).abs() / j.max_velocity().unwrap_or(*speed))
                    .fold(0.0, f64::max);
                (t, travel(q))
            }
        }
    };
    let mut best: Option<(usize, (f64, f64))> = None;
    for (i, s) in solutions.iter().enumerate() {
        if !s.within_limits {
            continue;
        }
        let k = key(&s.joints);
        let better = match &best {
            None => true,
            Some((_, b)) => {
                if (k.0 - b.0).abs() > 1e-12 * b.0.abs().max(1.0) {
                    k.0 < b.0
                } else {
                    k.1 < b.1
                }
            }
        };
        if better {
            best = Some((i, k));
        }
    }
    best.map(|(i, _)| i)
}
