//! Per-joint motion limits (velocity, acceleration, jerk) and their defaults.
use std::f64::consts::PI;

use crate::model::{Joint, JointKind, Model};

/// Default speed of a revolute joint without `max_velocity` (rad/s): 90 deg/s.
pub const DEFAULT_REVOLUTE_VELOCITY: f64 = PI / 2.0;
/// Default speed of a prismatic joint without `max_velocity` (m/s).
pub const DEFAULT_PRISMATIC_VELOCITY: f64 = 0.5;
/// A missing acceleration limit is this many times the velocity limit (1/s): the joint
/// reaches full speed in about a quarter of a second.
pub const DEFAULT_ACCELERATION_PER_VELOCITY: f64 = 4.0;
/// A missing jerk limit is this many times the acceleration limit (1/s).
pub const DEFAULT_JERK_PER_ACCELERATION: f64 = 4.0;

/// The motion limits of one joint, SI (rad or m, per s, s^2, s^3), with the joint's
/// name, kind and range for checking waypoints. Symmetric: the joint may move as fast
/// in either direction.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MotionLimits {
    /// The joint's name (used in error messages; may be empty).
    pub name: String,
    /// Revolute (rad) or prismatic (m).
    pub kind: JointKind,
    /// `[lower, upper]` position range (infinite for an unlimited joint); waypoints must
    /// lie inside it.
    pub range: [f64; 2],
    /// Largest speed |qd| (rad/s or m/s).
    pub velocity: f64,
    /// Largest acceleration |qdd| (rad/s^2 or m/s^2).
    pub acceleration: f64,
    /// Largest jerk |qddd| (rad/s^3 or m/s^3).
    pub jerk: f64,
}

impl MotionLimits {
    /// Limits of an unnamed, unlimited revolute joint.
    pub fn new(velocity: f64, acceleration: f64, jerk: f64) -> Self {
        Self {
            name: String::new(),
            kind: JointKind::Revolute,
            range: [f64::NEG_INFINITY, f64::INFINITY],
            velocity,
            acceleration,
            jerk,
        }
    }

    /// The limits of a model joint, each missing one filled in from the others:
    /// velocity `max_velocity`, else [`DEFAULT_REVOLUTE_VELOCITY`] (pi/2 rad/s) or
    /// [`DEFAULT_PRISMATIC_VELOCITY`] (0.5 m/s); acceleration `max_acceleration`, else
    /// 4/s times the velocity; jerk `max_jerk`, else 4/s times the acceleration. So a
    /// joint with none of them gets 2 pi rad/s^2 and 8 pi rad/s^3 (revolute) or
    /// 2 m/s^2 and 8 m/s^3 (prismatic). Name, kind and range are the joint's.
    pub fn of_joint(joint: &Joint) -> Self {
        let velocity = joint.max_velocity().unwrap_or(match joint.kind() {
            JointKind::Revolute => DEFAULT_REVOLUTE_VELOCITY,
            JointKind::Prismatic => DEFAULT_PRISMATIC_VELOCITY,
        });
        let acceleration = joint
            .max_acceleration()
            .unwrap_or(DEFAULT_ACCELERATION_PER_VELOCITY * velocity);
        let jerk = joint
            .max_jerk()
            .unwrap_or(DEFAULT_JERK_PER_ACCELERATION * acceleration);
        Self {
            name: joint.name().to_string(),
            kind: joint.kind(),
            range: joint.limits(),
            velocity,
            acceleration,
            jerk,
        }
    }

    /// Every limit (velocity, acceleration, jerk) multiplied by `factor`.
    pub fn scaled(&self, factor: f64) -> Self {
        self.scaled_each(factor, factor, factor)
    }

    /// The velocity, acceleration and jerk limits multiplied by their own factors.
    pub fn scaled_each(&self, velocity: f64, acceleration: f64, jerk: f64) -> Self {
        Self {
            velocity: self.velocity * velocity,
            acceleration: self.acceleration * acceleration,
            jerk: self.jerk * jerk,
            ..self.clone()
        }
    }

    /// Limits for the same motion played `factor` times as fast: velocity times
    /// `factor`, acceleration times `factor^2`, jerk times `factor^3`. The time-optimal
    /// trajectory under the new limits is the old one with time divided by `factor`
    /// (`factor` 0.5: half speed, twice the duration, the same path).
    pub fn time_scaled(&self, factor: f64) -> Self {
        self.scaled_each(factor, factor * factor, factor * factor * factor)
    }

    /// These limits with the velocity limit replaced.
    pub fn with_velocity(&self, velocity: f64) -> Self {
        Self {
            velocity,
            ..self.clone()
        }
    }

    /// These limits with the acceleration limit replaced.
    pub fn with_acceleration(&self, acceleration: f64) -> Self {
        Self {
            acceleration,
            ..self.clone()
        }
    }

    /// These limits with the jerk limit replaced.
    pub fn with_jerk(&self, jerk: f64) -> Self {
        Self {
            jerk,
            ..self.clone()
        }
    }

    /// The joint as error messages name it: `` `name` ``, or its 1-based position
    /// `index + 1` when unnamed.
    pub(crate) fn label(&self, index: usize) -> String {
        if self.name.is_empty() {
            format!("{}", index + 1)
        } else {
            format!("`{}`", self.name)
        }
    }

    /// `rad` or `m`.
    pub(crate) fn unit(&self) -> &'static str {
        match self.kind {
            JointKind::Revolute => "rad",
            JointKind::Prismatic => "m",
        }
    }
}

/// The limits each joint of `model` takes from the documented defaults because the
/// model gives none: `(joint name, ["acceleration", "jerk", ...])`, joints that give
/// every limit left out. `given` marks limits supplied elsewhere (a scenario's
/// `[limits]` overrides: velocity, acceleration, jerk).
pub fn defaulted_limits(model: &Model, given: [bool; 3]) -> Vec<(String, Vec<&'static str>)> {
    model
        .joints()
        .iter()
        .filter_map(|j| {
            let missing: Vec<&'static str> = [
                ("velocity", j.max_velocity(), given[0]),
                ("acceleration", j.max_acceleration(), given[1]),
                ("jerk", j.max_jerk(), given[2]),
            ]
            .iter()
            .filter(|(_, v, g)| v.is_none() && !g)
            .map(|(n, _, _)| *n)
            .collect();
            (!missing.is_empty()).then(|| (j.name().to_string(), missing))
        })
        .collect()
}

/// One sentence naming the joints whose limits are defaults and the rule that made
/// them (`None` when every limit is given): what `traj` and `pick` both say.
pub fn defaulted_limits_note(model: &Model, given: [bool; 3]) -> Option<String> {
    let d = defaulted_limits(model, given);
    if d.is_empty() {
        return None;
    }
    let list: Vec<String> = d
        .iter()
        .map(|(n, what)| format!("`{n}` ({})", what.join(", ")))
        .collect();
    Some(format!(
        "motion limits the model does not give are defaults: {}; a missing velocity is 90 deg/s (revolute) or 0.5 m/s (prismatic), acceleration 4/s times the velocity, jerk 4/s times the acceleration",
        list.join(", ")
    ))
}

/// The motion limits of every joint of a model, base first ([`MotionLimits::of_joint`]:
/// the model's `max_velocity`, `max_acceleration`, `max_jerk`, with the documented
/// defaults for those it does not give).
///
/// ```
/// use pickarm_core::traj::motion_limits;
/// let model = pickarm_core::model::builtin_model("eggplant").unwrap();
/// let limits = motion_limits(&model);
/// assert_eq!(limits.len(), model.dof());
/// assert!(limits.iter().all(|l| l.acceleration > 0.0 && l.jerk > 0.0));
/// ```
pub fn motion_limits(model: &Model) -> Vec<MotionLimits> {
    model.joints().iter().map(MotionLimits::of_joint).collect()
}
