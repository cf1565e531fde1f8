//! What a request asks of the gripper, in world terms, and the check every answer of
//! every solver passes: the position by forward kinematics, the orientation against the
//! exact goal or within the approach cone.
use nalgebra::{Matrix3, Vector3};

use super::error::IkError;
use super::numeric::{PoseTarget, TaskMask};
use super::request::{IkRequest, OrientationGoal};
use crate::model::Model;
use crate::spatial::{Pose, rotation_log};

type V3 = Vector3<f64>;

/// The orientation part of a goal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Aim {
    /// Position only.
    Free,
    /// The approach (gripper z) within `cone` (rad) of the unit `axis`. With `elevation`
    /// (a pitch goal on an arm whose approach stays in its vertical plane: the pitch and
    /// the horizontal direction away from the base) the horizontal direction is the arm
    /// plane's and only the pitch in that plane is held.
    Approach {
        axis: V3,
        cone: f64,
        elevation: Option<(f64, V3)>,
    },
    /// The full gripper rotation.
    Rotation(Matrix3<f64>),
}

/// A request's goal in world terms (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Goal {
    pub position: V3,
    pub aim: Aim,
}

/// How an answer meets a goal, by forward kinematics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct GoalCheck {
    /// Gripper centre error (m).
    pub position_error: f64,
    /// Orientation error beyond what the goal allows (rad; 0 inside an approach cone).
    pub orientation_error: f64,
    /// Angle of the approach from the goal's axis (rad; 0 for free and rotation goals).
    pub deviation: f64,
}

/// Accepted forward-kinematics errors of a returned solution.
pub const VERIFY_POSITION: f64 = 1e-10;
/// Accepted orientation error (rad).
pub const VERIFY_ORIENTATION: f64 = 1e-9;

impl GoalCheck {
    /// Whether the answer meets the goal to [`VERIFY_POSITION`] and [`VERIFY_ORIENTATION`].
    pub fn passes(&self) -> bool {
        self.position_error <= VERIFY_POSITION && self.orientation_error <= VERIFY_ORIENTATION
    }
}

/// The horizontal unit direction from the vertical line through `origin` to `p`, or
/// `None` on that line.
pub(crate) fn outward(origin: &V3, p: &V3) -> Option<V3> {
    V3::new(p.x - origin.x, p.y - origin.y, 0.0).try_normalize(1e-12)
}

/// The approach at pitch `psi` above the horizontal, pointing along the horizontal unit
/// `out` (straight up or down when `cos psi` vanishes).
pub(crate) fn pitched(out: &V3, psi: f64) -> V3 {
    if psi.cos().abs() <= 1e-12 {
        V3::z() * psi.sin().signum()
    } else {
        out * psi.cos() + V3::z() * psi.sin()
    }
}

impl Goal {
    /// The goal of `request` on `model`: a pitch becomes the direction at that pitch
    /// away from the vertical line through the base origin; approach vectors are
    /// normalised. Errors for a goal that defines no direction.
    pub fn of(model: &Model, request: &IkRequest) -> Result<Self, IkError> {
        let p = request.position;
        let cone = request.tolerance;
        let aim = match request.orientation {
            OrientationGoal::Free => Aim::Free,
            OrientationGoal::Approach(a) => Aim::Approach {
                axis: crate::spatial::unit_direction(&a).ok_or(IkError::ZeroApproach)?,
                cone,
                elevation: None,
            },
            OrientationGoal::Pitch(psi) => {
                let base = model.world_from_base().translation;
                let out = match outward(&base, &p) {
                    Some(out) => out,
                    None if psi.cos().abs() <= 1e-12 => V3::x(),
                    None => return Err(IkError::PitchOnAxis),
                };
                let planar = model.arm_geometry().is_some() || model.locked_joint().is_some();
                Aim::Approach {
                    axis: pitched(&out, psi),
                    cone,
                    elevation: planar.then_some((psi, out)),
                }
            }
            OrientationGoal::Rotation(r) => {
                if !r.iter().all(|v| v.is_finite()) {
                    return Err(IkError::BadTarget {
                        reason: "the target rotation is not finite".into(),
                    });
                }
                Aim::Rotation(r)
            }
        };
        Ok(Self { position: p, aim })
    }

    /// The same position with any orientation.
    pub fn position_only(&self) -> Self {
        Self {
            position: self.position,
            aim: Aim::Free,
        }
    }

    /// Whether the goal constrains the orientation.
    pub fn has_orientation(&self) -> bool {
        !matches!(self.aim, Aim::Free)
    }

    /// The cone half-angle of an approach goal (0 otherwise).
    pub fn cone(&self) -> f64 {
        match self.aim {
            Aim::Approach { cone, .. } => cone,
            _ => 0.0,
        }
    }

    /// The rows the numeric solver matches.
    pub fn mask(&self) -> TaskMask {
        match self.aim {
            Aim::Free => TaskMask::Position,
            Aim::Approach { .. } => TaskMask::PositionApproach,
            Aim::Rotation(_) => TaskMask::FullPose,
        }
    }

    /// The numeric solver's target: for an approach goal the cone about the axis (an
    /// exact pitch aims at the axis, the radial direction at that pitch).
    pub fn target(&self) -> PoseTarget {
        match self.aim {
            Aim::Free => PoseTarget::new(Pose::from_translation(self.position)),
            Aim::Approach { axis, cone, .. } => {
                PoseTarget::position_cone(self.position, axis, cone)
            }
            Aim::Rotation(r) => PoseTarget::new(Pose::new(r, self.position)),
        }
    }

    /// The target a solution at gripper pose `pose` is polished toward: the goal's,
    /// except that an elevation goal keeps the solution's own horizontal direction.
    pub fn polish_target(&self, pose: &Pose) -> PoseTarget {
        match self.aim {
            Aim::Approach {
                elevation: Some((psi, out)),
                cone,
                ..
            } => {
                let a = pose.rotation.column(2).into_owned();
                let h = match V3::new(a.x, a.y, 0.0).try_normalize(1e-12) {
                    Some(h) if h.dot(&out) < 0.0 => -h,
                    Some(h) => h,
                    None => out,
                };
                PoseTarget::position_cone(self.position, pitched(&h, psi), cone)
            }
            _ => self.target(),
        }
    }

    /// How the gripper at `pose` meets the goal.
    pub fn check(&self, pose: &Pose) -> GoalCheck {
        let position_error = (pose.translation - self.position).norm();
        let (orientation_error, deviation) = match self.aim {
            Aim::Free => (0.0, 0.0),
            Aim::Approach {
                axis,
                cone,
                elevation,
            } => {
                let a = pose.rotation.column(2).into_owned();
                let dev = match elevation {
                    // The pitch in the approach's own vertical plane, measured away from
                    // the base (an approach turned past the vertical counts its full turn).
                    Some((psi, out)) => {
                        let h = V3::new(a.x, a.y, 0.0).norm();
                        let along = if V3::new(a.x, a.y, 0.0).dot(&out) < 0.0 {
                            -h
                        } else {
                            h
                        };
                        crate::kinematics::angles::wrap_angle(a.z.atan2(along) - psi).abs()
                    }
                    None => angle_between(&a, &axis),
                };
                ((dev - cone).max(0.0), dev)
            }
            Aim::Rotation(r) => (rotation_log(&(pose.rotation * r.transpose())).norm(), 0.0),
        };
        GoalCheck {
            position_error,
            orientation_error,
            deviation,
        }
    }
}

/// The angle between two unit vectors, accurate near 0 and pi (atan2 of the cross and
/// dot products rather than acos of the dot).
pub(crate) fn angle_between(a: &V3, b: &V3) -> f64 {
    a.cross(b).norm().atan2(a.dot(b))
}
