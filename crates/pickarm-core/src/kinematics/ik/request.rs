//! What an inverse-kinematics request asks: the target, the orientation goal, the solver,
//! the selection rule and the search's extent, with the checks every front end relies on.
use nalgebra::{Matrix3, Vector3};

use super::error::IkError;
use super::numeric::IkOptions;
use crate::model::Model;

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
    /// [`default_joint_weights`](super::select::default_joint_weights).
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
    /// all zero. Every front end calls this (via [`solve_ik`](super::solve_ik)), so none needs checks
    /// of its own.
    pub fn validate(&self, model: &Model) -> Result<(), IkError> {
        super::super::joint_values::check_len(model, &self.from)?;
        self.check_target()?;
        self.check_tolerance()?;
        self.check_start()?;
        self.check_redundancy(model)?;
        self.check_selection(model)
    }

    /// The position within the length limit and a finite orientation goal.
    fn check_target(&self) -> Result<(), IkError> {
        let bad = |reason: String| Err(IkError::BadRequest { reason });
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
        Ok(())
    }

    /// The cone's half-angle within 0-180 deg, and only about an approach or a pitch.
    fn check_tolerance(&self) -> Result<(), IkError> {
        let bad = |reason: String| Err(IkError::BadRequest { reason });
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
        Ok(())
    }

    /// Finite start joint values within the angle limit.
    fn check_start(&self) -> Result<(), IkError> {
        let bad = |reason: String| Err(IkError::BadRequest { reason });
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
        Ok(())
    }

    /// Redundancy options only for a 7-DOF arm with a closed form, within their limits.
    fn check_redundancy(&self, model: &Model) -> Result<(), IkError> {
        let bad = |reason: String| Err(IkError::BadRequest { reason });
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
        Ok(())
    }

    /// Joint weights for every joint, not negative and not all zero; a positive default
    /// speed.
    fn check_selection(&self, model: &Model) -> Result<(), IkError> {
        let bad = |reason: String| Err(IkError::BadRequest { reason });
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
