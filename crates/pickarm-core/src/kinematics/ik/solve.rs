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
use nalgebra::{Matrix3, Vector3};
use serde::Serialize;

use super::analytic::Branch;
use super::closed::{Coverage, Raw, Sink, closed_form_candidates};
use super::configurations::{representative, same_configuration, turn_copies};
use super::error::IkError;
use super::goal::{Goal, GoalCheck};
use super::numeric::{IkOptions, lm_start, polish};
use super::search::{Search, SearchStats, numeric_search};
use super::select::{LimitViolation, default_joint_weights, limit_violations};
use super::six::{Branch6, Singularity};
use crate::kinematics::{KinematicsData, gripper_pose};
use crate::model::Model;

pub use super::goal::{VERIFY_ORIENTATION, VERIFY_POSITION};
/// What the gripper's orientation must be at the target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum OrientationGoal {
    /// Any orientation (numeric solver, position only).
    Free,
    /// Approach direction (gripper z) in world coordinates.
    Approach(Vector3<f64>),
    /// Approach pitch above the horizontal, pointing away from the waist axis (rad).
    Pitch(f64),
    /// Full gripper orientation (`world_from_gripper` rotation).
    Rotation(Matrix3<f64>),
}

/// Which solver to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum IkMethod {
    /// Analytic when a closed form applies to the model and the goal, else numeric.
    #[default]
    Auto,
    /// Closed form only (error if none applies).
    Analytic,
    /// Damped least squares only.
    Numeric,
}

/// How to pick one solution among several.
#[derive(Debug, Clone, PartialEq)]
pub enum Selection {
    /// Least weighted joint travel `sum w_i |q_i - from_i|`; `None` weights are
    /// [`default_joint_weights`].
    Nearest(Option<Vec<f64>>),
    /// Least time at the joint speed limits, all joints starting and stopping together:
    /// `max_i |q_i - from_i| / v_i`; the value is the speed used for joints without a
    /// limit (rad/s or m/s). Ties go to the smaller total travel.
    Shortest(f64),
}

impl Default for Selection {
    fn default() -> Self {
        Self::Nearest(None)
    }
}

/// How a 7-DOF arm's redundancy is resolved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Redundancy {
    /// The redundant joint held at this value (rad).
    Fixed(f64),
    /// The redundant joint sampled at this many values evenly over its range (within
    /// [-pi, pi] when unlimited).
    Sampled(usize),
}

impl Default for Redundancy {
    fn default() -> Self {
        Self::Sampled(16)
    }
}

/// Whether a request wants every solution or only a reachability decision.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum IkSearch {
    /// Every closed-form solution (of an approach cone, those at the least deviation
    /// that has one inside the limits), and up to [`MAX_NUMERIC_SOLUTIONS`] numeric
    /// ones: for listing and choosing.
    #[default]
    All,
    /// Stop at the first solution inside the limits: the same decision, sooner.
    First,
}

/// At most this many distinct numeric solutions are collected per request.
pub const MAX_NUMERIC_SOLUTIONS: usize = 4;

/// A full inverse-kinematics request.
#[derive(Debug, Clone, PartialEq)]
pub struct IkRequest {
    /// Gripper centre, world coordinates (m).
    pub position: Vector3<f64>,
    /// Orientation goal.
    pub orientation: OrientationGoal,
    /// Half-angle (rad) of the cone about an approach or pitch goal the approach may
    /// lie in; 0 asks for the exact approach. Must be 0 for free and full-pose goals.
    pub tolerance: f64,
    /// Current configuration: the start of the motion for selection (never the
    /// decision: see the module docs).
    pub from: Vec<f64>,
    /// Solver.
    pub method: IkMethod,
    /// Selection rule.
    pub selection: Selection,
    /// Numeric solver options.
    pub options: IkOptions,
    /// 7-DOF arms: the redundancy parameter (`None`: the default sampling). Given for
    /// another arm, the request is refused.
    pub redundancy: Option<Redundancy>,
    /// Every solution or only the decision.
    pub search: IkSearch,
    /// List each solution's whole-turn copies within the joint ranges too.
    pub turns: bool,
}

impl IkRequest {
    /// A request for `position` with `orientation` and every other field at its
    /// default: from the zero configuration, automatic solver, nearest selection.
    pub fn new(model: &Model, position: Vector3<f64>, orientation: OrientationGoal) -> Self {
        Self {
            position,
            orientation,
            tolerance: 0.0,
            from: model.zero_configuration(),
            method: IkMethod::default(),
            selection: Selection::default(),
            options: IkOptions::default(),
            redundancy: None,
            search: IkSearch::default(),
            turns: false,
        }
    }

    /// Checks the request against `model` and [`crate::limits`]: one value per joint,
    /// finite numbers, the tolerance only with an approach goal and within 0-180 deg,
    /// the redundancy only for 7-DOF arms and within its limit, weights that are not
    /// all zero. Every front end calls this (via [`solve_ik`]), so none needs checks
    /// of its own.
    pub fn validate(&self, model: &Model) -> Result<(), IkError> {
        let bad = |reason: String| Err(IkError::BadRequest { reason });
        super::super::check_len(model, &self.from)?;
        if !self.position.iter().all(|v| v.is_finite()) {
            return Err(IkError::BadTarget {
                reason: "the target position is not finite".into(),
            });
        }
        let max_len = crate::limits::MAX_LENGTH;
        if self.position.iter().any(|v| v.abs() > max_len) {
            return bad(format!(
                "the target position is beyond the {max_len:e} m limit on lengths"
            ));
        }
        match self.orientation {
            OrientationGoal::Approach(a) if !a.iter().all(|v| v.is_finite()) => {
                return bad("the approach vector is not finite".into());
            }
            OrientationGoal::Approach(a) if crate::spatial::unit_direction(&a).is_none() => {
                return Err(IkError::ZeroApproach);
            }
            OrientationGoal::Pitch(p) if !p.is_finite() || p.abs() > crate::limits::MAX_ANGLE => {
                return bad(format!(
                    "the pitch must be a finite angle within {} rad, got {p}",
                    crate::limits::MAX_ANGLE
                ));
            }
            _ => {}
        }
        if !(self.tolerance.is_finite() && (0.0..=std::f64::consts::PI).contains(&self.tolerance)) {
            return bad(format!(
                "the approach tolerance must be 0 to 180 deg, got {} deg",
                self.tolerance.to_degrees()
            ));
        }
        if self.tolerance > 0.0
            && !matches!(
                self.orientation,
                OrientationGoal::Approach(_) | OrientationGoal::Pitch(_)
            )
        {
            return bad(
                "an approach tolerance needs an approach or a pitch (a cone around that approach)"
                    .into(),
            );
        }
        if let Some(v) = self
            .from
            .iter()
            .find(|v| !v.is_finite() || v.abs() > crate::limits::MAX_ANGLE)
        {
            return bad(format!(
                "the start configuration holds {v}, not a finite joint value within {:e}",
                crate::limits::MAX_ANGLE
            ));
        }
        let seven = model.redundant_joint().is_some();
        match self.redundancy {
            Some(_) if !seven => {
                return bad(format!(
                    "the redundant joint options apply to 7-DOF arms with a closed form; `{}` has {} joints{}",
                    model.name(),
                    model.dof(),
                    if model.dof() == 7 {
                        " and no joint whose holding leaves a closed form"
                    } else {
                        ""
                    }
                ));
            }
            Some(Redundancy::Fixed(v)) if !v.is_finite() || v.abs() > crate::limits::MAX_ANGLE => {
                return bad(format!("the redundant joint value must be finite, got {v}"));
            }
            Some(Redundancy::Sampled(n)) if n == 0 || n > crate::limits::MAX_REDUNDANT_SAMPLES => {
                return bad(format!(
                    "the redundant joint samples must be 1 to {}, got {n}",
                    crate::limits::MAX_REDUNDANT_SAMPLES
                ));
            }
            _ => {}
        }
        match &self.selection {
            Selection::Nearest(Some(w)) => {
                if w.len() != model.dof() {
                    return bad(format!("{} weights for {} joints", w.len(), model.dof()));
                }
                if w.iter().any(|x| !x.is_finite() || *x < 0.0) {
                    return bad("the joint weights must be finite and not negative".into());
                }
                if w.iter().all(|x| *x == 0.0) {
                    return bad(
                        "the joint weights are all zero: `nearest` would not be defined".into(),
                    );
                }
            }
            Selection::Shortest(v) if !(v.is_finite() && *v > 0.0) => {
                return bad(format!("the default speed must be positive, got {v}"));
            }
            _ => {}
        }
        Ok(())
    }
}

/// Which branch of a closed form a solution comes from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
pub enum SolutionBranch {
    /// 4-DOF: waist front/back, elbow up/down.
    Arm4(Branch),
    /// 6-DOF (and 7-DOF at a redundancy value): shoulder, elbow, wrist.
    Arm6(Branch6),
}

impl SolutionBranch {
    /// `waist front, elbow up` / `shoulder front, elbow up, wrist no flip`.
    pub fn describe(&self) -> String {
        let name = |v: &dyn erased::Named| v.name();
        match self {
            Self::Arm4(b) => format!("waist {}, elbow {}", name(&b.waist), name(&b.elbow)),
            Self::Arm6(b) => format!(
                "shoulder {}, elbow {}, wrist {}",
                name(&b.shoulder),
                name(&b.elbow),
                name(&b.wrist)
            ),
        }
    }
}

mod erased {
    //! The lower-case names the branch enums serialise to.
    use super::super::analytic::{ElbowBranch, WaistBranch};
    use super::super::six::{ElbowSide, ShoulderBranch, WristBranch};
    pub trait Named {
        fn name(&self) -> &'static str;
    }
    impl Named for WaistBranch {
        fn name(&self) -> &'static str {
            match self {
                WaistBranch::Front => "front",
                WaistBranch::Back => "back",
            }
        }
    }
    impl Named for ElbowBranch {
        fn name(&self) -> &'static str {
            match self {
                ElbowBranch::Up => "up",
                ElbowBranch::Down => "down",
            }
        }
    }
    impl Named for ShoulderBranch {
        fn name(&self) -> &'static str {
            match self {
                ShoulderBranch::Front => "front",
                ShoulderBranch::Back => "back",
            }
        }
    }
    impl Named for ElbowSide {
        fn name(&self) -> &'static str {
            match self {
                ElbowSide::Up => "up",
                ElbowSide::Down => "down",
            }
        }
    }
    impl Named for WristBranch {
        fn name(&self) -> &'static str {
            match self {
                WristBranch::NoFlip => "no flip",
                WristBranch::Flip => "flip",
            }
        }
    }
}

/// One solution, verified by forward kinematics and checked against the joint limits.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IkCandidate {
    /// Joint values (rad / m).
    pub joints: Vec<f64>,
    /// The closed-form branch (`None` for a numeric solution).
    pub branch: Option<SolutionBranch>,
    /// Whether every joint is inside its range.
    pub within_limits: bool,
    /// The joints outside their range, with the excess.
    pub violations: Vec<LimitViolation>,
    /// A singular configuration: the solution is one of a family.
    pub singular: Option<Singularity>,
    /// 7-DOF: the redundant joint's value this solution was found at.
    pub redundant: Option<f64>,
    /// Gripper position error of the solution by forward kinematics (m).
    pub position_error: f64,
    /// Gripper orientation error (rad; the approach axis only for approach goals,
    /// beyond the cone for a cone).
    pub orientation_error: f64,
    /// Angle of the approach from the requested one (rad; 0 for free and full-pose
    /// goals).
    pub deviation: f64,
    /// The other joint values of this configuration within the ranges (whole-turn
    /// copies), when the request asked for them.
    pub turns: Vec<Vec<f64>>,
}

/// The solver actually used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SolverUsed {
    /// Closed form.
    Analytic,
    /// Damped least squares.
    Numeric,
}

/// Every solution found and the chosen one.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IkAnswer {
    /// Which solver ran.
    pub solver: SolverUsed,
    /// Every solution found, each distinct configuration once (its copies by whole
    /// turns in [`IkCandidate::turns`] when asked).
    pub solutions: Vec<IkCandidate>,
    /// Index into `solutions` of the chosen one; `None` when none is within the limits.
    pub chosen: Option<usize>,
    /// Why the numeric solver was used for an `Auto` request, or other remarks.
    pub note: Option<String>,
}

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

fn decide(
    model: &Model,
    data: &mut KinematicsData,
    request: &IkRequest,
    classify: bool,
) -> Result<IkAnswer, IkError> {
    request.validate(model)?;
    let goal = Goal::of(model, request)?;
    let base = model.world_from_base().translation;
    let distance = (goal.position - base).norm();
    let bound = model.reach_bound();
    if distance > bound * (1.0 + 1e-12) + 1e-12 {
        return Err(IkError::OutOfReach { distance, bound });
    }
    let first = request.search == IkSearch::First;
    let mut found = Collector::new(model, data, request, &goal);
    let coverage = match request.method {
        IkMethod::Numeric => Coverage::None(String::new()),
        _ => closed_form_candidates(model, request, &goal, &mut found),
    };
    let mut note = None;
    let mut solver = SolverUsed::Analytic;
    match (&coverage, request.method) {
        (Coverage::None(reason), IkMethod::Analytic) => {
            return Err(IkError::NotInFamily {
                reason: reason.clone(),
            });
        }
        (Coverage::None(reason), IkMethod::Auto) => {
            solver = SolverUsed::Numeric;
            note = Some(format!("numeric IK: {reason}"));
        }
        (Coverage::None(_), IkMethod::Numeric) => solver = SolverUsed::Numeric,
        _ => {}
    }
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
        for s in &mut solutions {
            let (copies, total) = turn_copies(model, &s.joints);
            if total > copies.len() {
                let cut = total - copies.len();
                let msg = format!(
                    "{cut} whole-turn copies of a solution not listed (at most {} per solution)",
                    super::configurations::MAX_TURN_COPIES
                );
                note = Some(match note.take() {
                    Some(n) => format!("{n}; {msg}"),
                    None => msg,
                });
            }
            s.turns = copies;
        }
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

/// The scan group of the numeric search's answers (kept beside any closed-form group).
const NUMERIC_GROUP: usize = usize::MAX;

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

/// Verifies candidates as the closed forms and the numeric search produce them and
/// keeps each distinct configuration once.
struct Collector<'m, 'd, 'r> {
    model: &'m Model,
    data: &'d mut KinematicsData,
    request: &'r IkRequest,
    goal: Goal,
    first: bool,
    candidates: Vec<IkCandidate>,
    /// The approach direction (closed-form scan group) of each candidate;
    /// [`NUMERIC_GROUP`] for the numeric search's answers.
    groups: Vec<usize>,
    /// The closed-form scan group being pushed (counted by `end_direction`).
    direction: usize,
    /// Verified answers outside the limits, as found (numeric seeds).
    raw_seeds: Vec<Vec<f64>>,
    rejected: usize,
    any_within: bool,
    turns_cut: usize,
}

impl<'m, 'd, 'r> Collector<'m, 'd, 'r> {
    fn new(
        model: &'m Model,
        data: &'d mut KinematicsData,
        request: &'r IkRequest,
        goal: &Goal,
    ) -> Self {
        Self {
            model,
            data,
            request,
            goal: *goal,
            first: request.search == IkSearch::First,
            candidates: Vec::new(),
            groups: Vec::new(),
            direction: 0,
            raw_seeds: Vec::new(),
            rejected: 0,
            any_within: false,
            turns_cut: 0,
        }
    }

    /// Adds a verified solution (its representative nearest the start) unless its
    /// configuration is listed already. Of a sampled closed-form scan (a cone's
    /// directions, in order of deviation) only one direction's answers are kept: the
    /// first with an answer inside the limits, or without one the first with any, so a
    /// cone lists the configurations at its least feasible deviation, not every sample
    /// of a continuum (thousands on a lift arm).
    fn add(&mut self, joints: Vec<f64>, raw: &RawInfo, check: GoalCheck, group: usize) {
        let joints = representative(self.model, &joints, &self.request.from);
        let violations = limit_violations(self.model, &joints);
        let within_limits = violations.is_empty();
        if group != NUMERIC_GROUP {
            let earlier = |g: usize| g != NUMERIC_GROUP && g < group;
            if self.groups.iter().any(|&g| earlier(g)) {
                if !within_limits {
                    return;
                }
                // The first direction with an answer inside the limits: the earlier
                // directions' answers (all outside them) give way.
                let mut keep = self.groups.iter().map(|&g| !earlier(g));
                self.candidates.retain(|_| keep.next().unwrap_or(true));
                self.groups.retain(|&g| !earlier(g));
            }
        }
        if self
            .candidates
            .iter()
            .any(|c| same_configuration(self.model, &c.joints, &joints))
        {
            return;
        }
        self.any_within |= within_limits;
        self.groups.push(group);
        self.candidates.push(IkCandidate {
            joints,
            branch: raw.branch,
            within_limits,
            violations,
            singular: raw.singular,
            redundant: raw.redundant,
            position_error: check.position_error,
            orientation_error: check.orientation_error,
            deviation: check.deviation,
            turns: Vec::new(),
        });
    }

    /// The numeric search for the goal (within the limits or not) from `seeds`; its
    /// answers are added as numeric solutions.
    fn numeric(
        &mut self,
        goal: &Goal,
        within_limits: bool,
        seeds: &[Vec<f64>],
        want: usize,
    ) -> SearchStats {
        self.numeric_with(goal, within_limits, seeds, want, true)
    }

    /// [`Collector::numeric`], from the seeds only when `restarts` is false.
    fn numeric_with(
        &mut self,
        goal: &Goal,
        within_limits: bool,
        seeds: &[Vec<f64>],
        want: usize,
        restarts: bool,
    ) -> SearchStats {
        let mut out = Vec::new();
        let stats = numeric_search(
            self.model,
            self.data,
            &Search {
                goal,
                options: &self.request.options,
                within_limits,
                want,
                restarts,
            },
            seeds,
            &mut out,
        );
        for f in out {
            let check = GoalCheck {
                position_error: f.position_error,
                orientation_error: f.orientation_error,
                deviation: f.deviation,
            };
            self.add(f.joints, &RawInfo::NUMERIC, check, NUMERIC_GROUP);
        }
        stats
    }

    /// One more numeric start, from the caller's configuration: its answer is the one a
    /// tracking controller expects, added when it is a new configuration inside the
    /// limits (only once the decision is made: it never changes it).
    fn numeric_from_start(&mut self, goal: &Goal) {
        let mut q = self.request.from.clone();
        let target = goal.target();
        let run = lm_start(
            self.model,
            self.data,
            &target,
            goal.mask(),
            &self.request.options,
            true,
            &mut q,
        );
        if !run.converged {
            return;
        }
        let t = goal.polish_target(&gripper_pose(self.model, &q));
        polish(self.model, self.data, &t, goal.mask(), &mut q, true);
        let check = goal.check(&gripper_pose(self.model, &q));
        if check.passes()
            && self
                .model
                .joints()
                .iter()
                .zip(&q)
                .all(|(j, v)| j.within_limits(*v))
        {
            self.add(q, &RawInfo::NUMERIC, check, NUMERIC_GROUP);
        }
    }

    /// Why there is no solution (nothing verified at all): proved by a closed form, the
    /// position alone reachable (approach impossible), or nothing found. `Ok` when the
    /// goal has solutions outside the limits: they are listed.
    fn classify(
        &mut self,
        goal: &Goal,
        coverage: &Coverage,
        stats: SearchStats,
    ) -> Result<(), IkError> {
        if self.rejected > 0 && matches!(coverage, Coverage::Complete(None)) {
            return Err(IkError::VerificationFailed {
                candidates: self.rejected,
            });
        }
        // The goal, ignoring the limits: solutions outside them are listed.
        if !matches!(coverage, Coverage::Complete(_)) && self.request.method != IkMethod::Analytic {
            let want = if self.first { 1 } else { MAX_NUMERIC_SOLUTIONS };
            self.numeric(goal, false, &[], MAX_NUMERIC_SOLUTIONS.max(want));
            if !self.candidates.is_empty() {
                // Slide those into the ranges: a solution just outside a limit often
                // has an inside neighbour along the arm's self-motion.
                let seeds: Vec<Vec<f64>> =
                    self.candidates.iter().map(|c| c.joints.clone()).collect();
                self.numeric_with(goal, true, &seeds, want, false);
                return Ok(());
            }
        }
        if goal.has_orientation() {
            let position = goal.position_only();
            let request = IkRequest {
                orientation: OrientationGoal::Free,
                tolerance: 0.0,
                search: IkSearch::First,
                turns: false,
                ..self.request.clone()
            };
            let mut probe = Collector::new(self.model, self.data, &request, &position);
            // The 4-DOF closed form scans every pitch quickly; any other arm (a held
            // joint would multiply that scan) has three equations for more unknowns,
            // which the numeric search meets from almost any start.
            let c = if self.model.arm_geometry().is_some() {
                closed_form_candidates(self.model, &request, &position, &mut probe)
            } else {
                Coverage::None(String::new())
            };
            if !probe.any_within && !matches!(c, Coverage::Complete(_)) {
                probe.numeric(&position, true, &[], 1);
            }
            if probe.any_within {
                let proven = matches!(coverage, Coverage::Complete(Some(_)));
                let detail = match coverage {
                    Coverage::Complete(Some(IkError::ApproachOutOfPlane { deviation }))
                        if self.goal.cone() > 0.0 =>
                    {
                        format!(
                            "the requested approach is {:.2} deg out of the arm's vertical plane through the target, beyond the {:.2} deg tolerance (this arm approaches only within that plane)",
                            deviation.to_degrees(),
                            self.goal.cone().to_degrees()
                        )
                    }
                    Coverage::Complete(Some(e)) => format!(
                        "{}; the position alone is reachable within the joint limits",
                        crate::kinematics::describe_ik_error(self.model, e)
                    ),
                    _ if self.goal.cone() > 0.0 => format!(
                        "the position is reachable within the joint limits, but no solution has its approach within {:.2} deg of the requested one (after {} numeric starts)",
                        self.goal.cone().to_degrees(),
                        stats.starts
                    ),
                    _ => format!(
                        "the position is reachable within the joint limits, but no solution with the requested {} was found (after {} numeric starts)",
                        if matches!(goal.aim, super::goal::Aim::Rotation(_)) {
                            "orientation"
                        } else {
                            "approach"
                        },
                        stats.starts
                    ),
                };
                return Err(IkError::ApproachImpossible { detail, proven });
            }
            if !probe.candidates.is_empty() {
                return Err(IkError::OnlyOutsideLimits {
                    detail: "the position is reachable only with a joint outside its range, and not with the approach".into(),
                });
            }
            // No arm plane through the target comes within the cone: proved whatever
            // the position alone does (here the search did not reach it either).
            if let Coverage::Complete(Some(IkError::ApproachOutOfPlane { deviation })) = coverage {
                let cone = self.goal.cone();
                let beyond = if cone > 0.0 {
                    format!(", beyond the {:.2} deg tolerance", cone.to_degrees())
                } else {
                    String::new()
                };
                return Err(IkError::ApproachImpossible {
                    detail: format!(
                        "the requested approach is {:.2} deg out of the arm's vertical plane through the target{beyond} (this arm approaches only within that plane); the position alone was not reached either",
                        deviation.to_degrees()
                    ),
                    proven: true,
                });
            }
        }
        // The closed form's own statement when the position alone does not help.
        if let Coverage::Complete(Some(proof)) = coverage {
            if !matches!(
                proof,
                IkError::ApproachOutOfPlane { .. } | IkError::PitchOnAxis
            ) {
                return Err(proof.clone());
            }
        }
        if let Some(miss) = probe_miss(self.model, goal) {
            return Err(miss);
        }
        Err(IkError::NotFound {
            starts: stats.starts,
            iterations: stats.iterations,
            position_error: stats.best_position_error,
            orientation_error: stats.best_orientation_error,
        })
    }
}

/// For the 4-DOF family: whether every in-plane pitch misses the position (too far or
/// too close), with the nearest miss; the closed form's statement of out of reach.
fn probe_miss(model: &Model, goal: &Goal) -> Option<IkError> {
    use super::analytic::{GripperTarget, TargetOrientation, solve_arm};
    let geo = model.arm_geometry()?;
    let mut miss: Option<IkError> = None;
    let mut psi = -std::f64::consts::PI;
    while psi < std::f64::consts::PI {
        match solve_arm(
            geo,
            &GripperTarget {
                position: goal.position,
                orientation: TargetOrientation::Pitch(psi),
            },
        ) {
            Ok(_) => return None,
            Err(
                e @ IkError::Unreachable {
                    distance_outside, ..
                },
            ) => {
                let nearer = match &miss {
                    Some(IkError::Unreachable {
                        distance_outside: d,
                        ..
                    }) => distance_outside < *d,
                    _ => true,
                };
                if nearer {
                    miss = Some(e);
                }
            }
            Err(_) => {}
        }
        psi += super::closed::ANY_PITCH_STEP;
    }
    miss
}

/// The solver-side facts of an answer (branch, singularity, redundancy).
struct RawInfo {
    branch: Option<SolutionBranch>,
    singular: Option<Singularity>,
    redundant: Option<f64>,
}

impl RawInfo {
    const NUMERIC: Self = Self {
        branch: None,
        singular: None,
        redundant: None,
    };
}

impl Sink for Collector<'_, '_, '_> {
    /// Checks a closed-form answer by forward kinematics; a geometry only nearly of
    /// its family (or a near-singular answer) is polished by Newton steps on the true
    /// model first, within the limits when the answer is inside them. A joint beyond
    /// its limit by at most 1e-9 is put on the limit when the answer still passes.
    fn push(&mut self, raw: Raw) -> bool {
        let model = self.model;
        let mut q = raw.joints;
        let pose = gripper_pose(model, &q);
        let mut check = self.goal.check(&pose);
        let tight = 1e-13 * model.reach_bound().max(1.0);
        let inside = model
            .joints()
            .iter()
            .zip(&q)
            .all(|(j, v)| j.within_limits(*v));
        if !raw.exact || check.position_error > tight || check.orientation_error > 1e-12 {
            let mut p = q.clone();
            let target = self.goal.polish_target(&pose);
            polish(model, self.data, &target, self.goal.mask(), &mut p, inside);
            let c2 = self.goal.check(&gripper_pose(model, &p));
            if c2.position_error + c2.orientation_error
                < check.position_error + check.orientation_error
            {
                q = p;
                check = c2;
            }
        }
        if !inside {
            // Onto the limit: a joint beyond it by rounding only (at most 1e-9).
            let rep = representative(model, &q, &self.request.from);
            let snapped: Vec<f64> = model
                .joints()
                .iter()
                .zip(&rep)
                .map(|(j, &v)| {
                    let e = j.limit_excess(v);
                    if e != 0.0 && e.abs() <= 1e-9 {
                        v - e
                    } else {
                        v
                    }
                })
                .collect();
            if snapped != rep {
                let c2 = self.goal.check(&gripper_pose(model, &snapped));
                if c2.passes() {
                    q = snapped;
                    check = c2;
                }
            }
        }
        if !check.passes() {
            self.rejected += 1;
            return false;
        }
        let within = model
            .joints()
            .iter()
            .zip(&q)
            .all(|(j, v)| j.within_limits(*v));
        if !within {
            self.raw_seeds.push(q.clone());
        }
        let info = RawInfo {
            branch: raw.branch,
            singular: raw.singular,
            redundant: raw.redundant,
        };
        self.add(q, &info, check, self.direction);
        self.first && self.any_within
    }

    fn end_direction(&mut self) -> bool {
        self.direction += 1;
        self.any_within
    }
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
