//! The collector of a reachability decision: verifies every candidate the closed forms
//! and the numeric search produce (forward kinematics, polish, limits), keeps each
//! distinct configuration once, and says why there is none when nothing passes.
use super::analytic::{GripperTarget, TargetOrientation, solve_arm};
use super::answer::{IkCandidate, SolutionBranch};
use super::closed::{ANY_PITCH_STEP, Coverage, Raw, Sink, closed_form_candidates};
use super::configurations::{representative, same_configuration};
use super::error::{IkError, describe_ik_error};
use super::goal::{Aim, Goal, GoalCheck};
use super::numeric::{lm_start, polish};
use super::request::{IkMethod, IkRequest, IkSearch, MAX_NUMERIC_SOLUTIONS, OrientationGoal};
use super::search::{Search, SearchStats, numeric_search};
use super::select::limit_violations;
use super::six::Singularity;
use crate::kinematics::data::KinematicsData;
use crate::kinematics::fk::gripper_pose;
use crate::model::Model;

/// The scan group of the numeric search's answers (kept beside any closed-form group).
const NUMERIC_GROUP: usize = usize::MAX;
/// Verifies candidates as the closed forms and the numeric search produce them and
/// keeps each distinct configuration once.
pub(super) struct Collector<'m, 'd, 'r> {
    model: &'m Model,
    data: &'d mut KinematicsData,
    request: &'r IkRequest,
    goal: Goal,
    first: bool,
    pub(super) candidates: Vec<IkCandidate>,
    /// The approach direction (closed-form scan group) of each candidate;
    /// [`NUMERIC_GROUP`] for the numeric search's answers.
    groups: Vec<usize>,
    /// The closed-form scan group being pushed (counted by `end_direction`).
    direction: usize,
    /// Verified answers outside the limits, as found (numeric seeds).
    pub(super) raw_seeds: Vec<Vec<f64>>,
    rejected: usize,
    pub(super) any_within: bool,
    pub(super) turns_cut: usize,
}

impl<'m, 'd, 'r> Collector<'m, 'd, 'r> {
    pub(super) fn new(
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
    pub(super) fn numeric(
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
    pub(super) fn numeric_from_start(&mut self, goal: &Goal) {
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
    pub(super) fn classify(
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
        if self.list_outside_limits(goal, coverage) {
            return Ok(());
        }
        if goal.has_orientation() {
            self.check_position_alone(goal, coverage, &stats)?;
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

    /// The goal, ignoring the limits: true when solutions outside them are found (and
    /// listed, with a try to slide them into the ranges). Only where the closed forms do
    /// not cover the goal and the numeric search may run.
    fn list_outside_limits(&mut self, goal: &Goal, coverage: &Coverage) -> bool {
        if matches!(coverage, Coverage::Complete(_)) || self.request.method == IkMethod::Analytic {
            return false;
        }
        let want = if self.first { 1 } else { MAX_NUMERIC_SOLUTIONS };
        self.numeric(goal, false, &[], MAX_NUMERIC_SOLUTIONS.max(want));
        if self.candidates.is_empty() {
            return false;
        }
        // Slide those into the ranges: a solution just outside a limit often
        // has an inside neighbour along the arm's self-motion.
        let seeds: Vec<Vec<f64>> = self.candidates.iter().map(|c| c.joints.clone()).collect();
        self.numeric_with(goal, true, &seeds, want, false);
        true
    }

    /// For a goal with an orientation: whether the position alone is reachable. `Err`
    /// when that decides the failure (approach impossible, or reachable only outside the
    /// limits, or an approach proved out of every arm plane); `Ok` when it does not.
    fn check_position_alone(
        &mut self,
        goal: &Goal,
        coverage: &Coverage,
        stats: &SearchStats,
    ) -> Result<(), IkError> {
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
        let (position_within, position_outside) = (probe.any_within, !probe.candidates.is_empty());
        if position_within {
            let proven = matches!(coverage, Coverage::Complete(Some(_)));
            let detail = self.approach_impossible_detail(goal, coverage, stats);
            return Err(IkError::ApproachImpossible { detail, proven });
        }
        if position_outside {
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
        Ok(())
    }

    /// Why the approach is impossible when the position alone is reachable within the
    /// limits: the closed form's proof in the model's units, or what the search tried.
    fn approach_impossible_detail(
        &self,
        goal: &Goal,
        coverage: &Coverage,
        stats: &SearchStats,
    ) -> String {
        match coverage {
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
                describe_ik_error(self.model, e)
            ),
            _ if self.goal.cone() > 0.0 => format!(
                "the position is reachable within the joint limits, but no solution has its approach within {:.2} deg of the requested one (after {} numeric starts)",
                self.goal.cone().to_degrees(),
                stats.starts
            ),
            _ => format!(
                "the position is reachable within the joint limits, but no solution with the requested {} was found (after {} numeric starts)",
                if matches!(goal.aim, Aim::Rotation(_)) {
                    "orientation"
                } else {
                    "approach"
                },
                stats.starts
            ),
        }
    }
}

/// For the 4-DOF family: whether every in-plane pitch misses the position (too far or
/// too close), with the nearest miss; the closed form's statement of out of reach.
fn probe_miss(model: &Model, goal: &Goal) -> Option<IkError> {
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
        psi += ANY_PITCH_STEP;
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
