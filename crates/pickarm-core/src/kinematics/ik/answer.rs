//! What a solved request returns: every verified solution with its branch, limit check
//! and errors, and the chosen one.
use serde::Serialize;

use super::analytic::Branch;
use super::select::LimitViolation;
use super::six::{Branch6, Singularity};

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
    use crate::kinematics::ik::analytic::{ElbowBranch, WaistBranch};
    use crate::kinematics::ik::six::{ElbowSide, ShoulderBranch, WristBranch};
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
