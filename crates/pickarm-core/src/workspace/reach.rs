//! Whether the gripper can reach a point with a required approach inside the joint
//! limits, and why not: the reachability decision of
//! [`solve_ik`](crate::kinematics::ik::solve_ik) (closed forms where they apply, the
//! seeded numeric search otherwise), asked the way a picking task asks it, so that zone
//! coverage, the dexterity map, `ik` and `pick` never disagree on a point.
use nalgebra::{DMatrix, Vector3};

use crate::kinematics::ik::{IkRequest, IkSearch, OrientationGoal, reaches, solve_ik_with};
use crate::kinematics::{JacobianFrame, KinematicsData, compute_jacobian, get_jacobian};
use crate::model::Model;

pub use crate::kinematics::ik::Unreached as UnreachableReason;
pub use crate::kinematics::ik::{ANY_PITCH_STEP, PITCH_STEP};

/// The approach direction the gripper must have.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Approach {
    /// Horizontal, pointing away from the vertical line through the base origin (pitch
    /// 0): the natural approach to hanging fruit from the aisle (the paper's `theta4 =
    /// -(theta2 + theta3)`), a picking scenario's `direction = "radial"`.
    Horizontal,
    /// Any approach: only the position matters.
    Any,
    /// This direction (world coordinates, any length > 0).
    Vector(Vector3<f64>),
}

impl Approach {
    /// The approach of a name: `horizontal` (or `radial`, a scenario's word for it) and
    /// `any`; one list for zone files, the CLI and Python.
    pub fn named(name: &str) -> Option<Self> {
        match name {
            "horizontal" | "radial" => Some(Self::Horizontal),
            "any" => Some(Self::Any),
            _ => None,
        }
    }

    /// The approach along `v` (normalised): `None` when `v` has no direction (zero
    /// length, or not finite).
    pub fn along(v: &Vector3<f64>) -> Option<Self> {
        crate::spatial::unit_direction(v).map(Self::Vector)
    }
}

impl std::str::FromStr for Approach {
    type Err = String;

    /// `horizontal` (or `radial`), `any`, or `ax,ay,az` (a direction of non-zero length).
    fn from_str(text: &str) -> Result<Self, String> {
        let t = text.trim();
        if let Some(a) = Self::named(t) {
            return Ok(a);
        }
        let values: Result<Vec<f64>, _> = t.split(',').map(|p| p.trim().parse::<f64>()).collect();
        match values {
            Ok(v) if v.len() == 3 && v.iter().all(|x| x.is_finite()) => {
                Self::along(&Vector3::new(v[0], v[1], v[2]))
                    .ok_or_else(|| format!("`{t}` has no direction (zero length)"))
            }
            _ => Err(format!(
                "expected `horizontal` (or `radial`), `any` or three finite numbers `ax,ay,az`, got `{t}`"
            )),
        }
    }
}

impl std::fmt::Display for Approach {
    /// `horizontal`, `any`, or the direction as `[0, 1, 0]` (up to 4 decimals).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Horizontal => f.write_str("horizontal"),
            Self::Any => f.write_str("any"),
            Self::Vector(v) => {
                let c = |x: f64| crate::model::fixed_trimmed(x, 4);
                write!(f, "[{}, {}, {}]", c(v.x), c(v.y), c(v.z))
            }
        }
    }
}

/// A required approach with its tolerance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ApproachRequirement {
    /// The nominal approach.
    pub approach: Approach,
    /// Largest angle allowed off the nominal approach (rad); 0 for [`Approach::Any`].
    pub tolerance: f64,
}

impl std::fmt::Display for ApproachRequirement {
    /// `horizontal`, `[0, 1, 0] within 10.00 deg`, `any`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.approach)?;
        if self.tolerance > 0.0 && self.approach != Approach::Any {
            write!(f, " within {:.2} deg", self.tolerance.to_degrees())?;
        }
        Ok(())
    }
}

impl Default for ApproachRequirement {
    fn default() -> Self {
        Self {
            approach: Approach::Horizontal,
            tolerance: 0.0,
        }
    }
}

/// The answer for one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Reachability {
    /// Reachable; `manipulability` is Yoshikawa's measure of the 3 x n position Jacobian
    /// (m^min(3,n)), the best over the in-limit solutions found, when it was asked for.
    Reachable {
        /// Yoshikawa manipulability (0 when not computed).
        manipulability: f64,
    },
    /// Not reachable, with the reason.
    Unreachable(UnreachableReason),
}

impl Reachability {
    /// Whether the point is reachable.
    pub fn is_reachable(&self) -> bool {
        matches!(self, Self::Reachable { .. })
    }
}

/// The reachability request of world point `p` (m) with `approach` and `tolerance`
/// (rad): a horizontal approach is pitch 0 (as a scenario's radial direction), a
/// vector the approach itself, any approach position only. The request zone coverage,
/// the dexterity map and picking all make.
pub fn reach_request(
    model: &Model,
    p: Vector3<f64>,
    approach: Approach,
    tolerance: f64,
) -> IkRequest {
    let (orientation, tolerance) = match approach {
        Approach::Horizontal => (OrientationGoal::Pitch(0.0), tolerance),
        Approach::Any => (OrientationGoal::Free, 0.0),
        Approach::Vector(v) => (OrientationGoal::Approach(v), tolerance),
    };
    IkRequest {
        tolerance,
        search: IkSearch::First,
        ..IkRequest::new(model, p, orientation)
    }
}

/// Decides reachability of points for one model. Build once, query from many threads
/// (each with its own [`KinematicsData`]).
#[derive(Debug, Clone)]
pub struct ReachChecker<'a> {
    model: &'a Model,
    requirement: ApproachRequirement,
}

impl<'a> ReachChecker<'a> {
    /// A checker for `model` and `requirement`.
    pub fn new(model: &'a Model, requirement: ApproachRequirement) -> Self {
        Self { model, requirement }
    }

    /// Whether a closed form decides (exactly or by its sampled scans) before the numeric
    /// search: the 4-DOF family (also with a held joint), a 6R or 7R arm with a closed form.
    pub fn is_analytic(&self) -> bool {
        let m = self.model;
        m.arm_geometry().is_some()
            || m.locked_joint().is_some()
            || m.six_geometry().is_some()
            || m.redundant_joint().is_some()
    }

    /// The request for `p` with the requirement, or with `approach` when given (a
    /// per-point override, same tolerance).
    pub fn request(&self, p: Vector3<f64>, approach: Option<Vector3<f64>>) -> IkRequest {
        let a = approach.map_or(self.requirement.approach, Approach::Vector);
        reach_request(self.model, p, a, self.requirement.tolerance)
    }

    /// Reachability of world point `p` (m) with the requirement, or with `approach` when
    /// given. `manipulability` asks for the Yoshikawa measure (the best over the in-limit
    /// solutions; the search then lists them all, which costs more).
    pub fn check(
        &self,
        data: &mut KinematicsData,
        p: Vector3<f64>,
        approach: Option<Vector3<f64>>,
        manipulability: bool,
    ) -> Reachability {
        let mut request = self.request(p, approach);
        if manipulability {
            request.search = IkSearch::All;
        }
        match solve_ik_with(self.model, data, &request) {
            Ok(answer) if answer.chosen.is_some() => {
                let mut best = 0.0f64;
                if manipulability {
                    for s in answer.solutions.iter().filter(|s| s.within_limits) {
                        best = best.max(position_manipulability(self.model, data, &s.joints));
                    }
                }
                Reachability::Reachable {
                    manipulability: best,
                }
            }
            Ok(_) => Reachability::Unreachable(UnreachableReason::JointLimit),
            Err(e) => {
                Reachability::Unreachable(e.unreached().unwrap_or(UnreachableReason::NotFound))
            }
        }
    }

    /// Whether `p` is reachable with the requirement (or `approach`), without the
    /// classification of failures that [`ReachChecker::check`] does: the cheap test for
    /// coverage fractions in design loops. The same decision.
    pub fn reaches(
        &self,
        data: &mut KinematicsData,
        p: Vector3<f64>,
        approach: Option<Vector3<f64>>,
    ) -> bool {
        reaches(self.model, data, &self.request(p, approach))
    }
}

/// Yoshikawa's manipulability of the 3 x n position rows of the world Jacobian at `q`.
pub fn position_manipulability(model: &Model, data: &mut KinematicsData, q: &[f64]) -> f64 {
    compute_jacobian(model, data, q, JacobianFrame::World);
    let j = get_jacobian(data);
    let jp = DMatrix::from_fn(3, model.dof(), |r, c| j[(r, c)]);
    crate::kinematics::manipulability(&jp).yoshikawa
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_approach_along_a_vector_needs_a_direction() {
        assert_eq!(
            Approach::along(&Vector3::new(0.0, 2.0, 0.0)),
            Some(Approach::Vector(Vector3::y()))
        );
        assert_eq!(Approach::along(&Vector3::zeros()), None);
        assert_eq!(
            "0,0,0".parse::<Approach>().unwrap_err(),
            "`0,0,0` has no direction (zero length)"
        );
    }
}
