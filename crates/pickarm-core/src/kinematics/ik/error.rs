use crate::model::Model;

/// Why an inverse-kinematics problem has no (accepted) solution.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IkError {
    /// The model is not of the family the analytic solver handles.
    #[error("analytic IK does not apply to this model: {reason}")]
    NotInFamily {
        /// Which condition failed.
        reason: String,
    },
    /// The requested approach direction is not in the vertical plane of the target,
    /// which a 4-DOF waist-shoulder-elbow-wrist arm cannot reach.
    #[error(
        "approach direction is {:.4} deg out of the arm's vertical plane through the target \
         (this arm approaches only within that plane)",
        deviation.to_degrees()
    )]
    ApproachOutOfPlane {
        /// Angle between the approach and the plane (rad).
        deviation: f64,
    },
    /// The target cannot be reached by any branch.
    #[error(
        "target unreachable: {kind}, the wrist point is {:.6} m outside the reachable annulus",
        distance_outside
    )]
    Unreachable {
        /// Which side of the workspace.
        kind: UnreachableKind,
        /// The smallest distance (over the branches) from the wrist point to the
        /// annulus `|L2 - L3| <= r <= L2 + L3` around the shoulder (m).
        distance_outside: f64,
    },
    /// A zero-length approach vector was given.
    #[error("approach vector has zero length")]
    ZeroApproach,
    /// A pitch target on the waist axis has no defined horizontal direction.
    #[error(
        "target is on the waist axis: a pitch does not define an approach there; give an approach vector"
    )]
    PitchOnAxis,
    /// A joint vector of the wrong length was passed.
    #[error("expected {expected} joint values, got {got}")]
    WrongJointCount {
        /// Joints in the model.
        expected: usize,
        /// Values given.
        got: usize,
    },
    /// The closed form has no real solution: the target is out of reach of the arm (for
    /// a 6R arm, the wrist point out of the arm's reach or the orientation impossible).
    #[error("target unreachable: no real solution of the {family} closed form")]
    NoRealSolution {
        /// The family solved.
        family: String,
    },
    /// Every candidate failed the forward-kinematics check (numerically ill-conditioned:
    /// near a singularity); none is returned.
    #[error(
        "no solution passed the forward-kinematics check ({candidates} candidate(s) rejected: the target is at a singularity where the closed form loses precision)"
    )]
    VerificationFailed {
        /// Candidates rejected.
        candidates: usize,
    },
    /// The target itself is malformed (not finite).
    #[error("bad target: {reason}")]
    BadTarget {
        /// What is wrong.
        reason: String,
    },
    /// Proved out of reach: the target is farther from the base origin than the
    /// arm's longest reach (the sum of its fixed offsets and prismatic travel).
    #[error(
        "target out of reach: {distance:.6} m from the base origin, beyond the arm's longest reach of {bound:.6} m"
    )]
    OutOfReach {
        /// Distance of the target from the base origin (m).
        distance: f64,
        /// The arm's reach bound (m).
        bound: f64,
    },
    /// The position is reachable within the joint limits, but not with the approach.
    #[error("approach impossible: {detail}")]
    ApproachImpossible {
        /// Why, in words (the arm plane's deviation, or what the search found).
        detail: String,
        /// Whether it is proved (a closed form) rather than not found by the search.
        proven: bool,
    },
    /// Neither the goal nor the position alone has a solution within the joint
    /// limits; the position does outside them.
    #[error("outside the joint limits: {detail}")]
    OnlyOutsideLimits {
        /// Which joints, in words.
        detail: String,
    },
    /// The search found no solution: reachability unknown (not proved either way).
    #[error(
        "no solution found after {starts} numeric starts (best residual {position_error:.3e} m, {orientation_error:.3e} rad); the target may still be reachable"
    )]
    NotFound {
        /// Starts tried.
        starts: usize,
        /// Iterations over all starts.
        iterations: usize,
        /// Position residual of the best start (m).
        position_error: f64,
        /// Orientation residual of the best start (rad).
        orientation_error: f64,
    },
    /// The request itself is malformed (an option out of range or meaningless for
    /// this arm or goal).
    #[error("{reason}")]
    BadRequest {
        /// What is wrong, naming the option.
        reason: String,
    },
    /// The numeric solver did not reach the tolerance from any start.
    #[error(
        "numeric IK did not converge: best residual {position_error:.3e} m, {orientation_error:.3e} rad \
         after {iterations} iterations from {starts} starts"
    )]
    NotConverged {
        /// Iterations over all starts.
        iterations: usize,
        /// Starts tried (the initial guess plus random restarts).
        starts: usize,
        /// Position residual of the best iterate (m).
        position_error: f64,
        /// Orientation residual of the best iterate (rad).
        orientation_error: f64,
    },
}

impl IkError {
    /// Whether the request itself is wrong (joint count, family, options, target
    /// values), not the target unreached: front ends report it as a usage error.
    pub fn is_request_error(&self) -> bool {
        matches!(
            self,
            Self::ZeroApproach
                | Self::WrongJointCount { .. }
                | Self::NotInFamily { .. }
                | Self::BadRequest { .. }
                | Self::BadTarget { .. }
        )
    }

    /// Whether the target is proved out of reach with its approach (as opposed to the
    /// search not finding a solution, or the request being malformed): what
    /// `"reachable": false` means.
    pub fn is_unreachable(&self) -> bool {
        matches!(
            self,
            Self::Unreachable { .. }
                | Self::NoRealSolution { .. }
                | Self::ApproachOutOfPlane { .. }
                | Self::OutOfReach { .. }
                | Self::ApproachImpossible { proven: true, .. }
        )
    }

    /// The reachability verdict this error states, or `None` for a malformed request
    /// or a solver defect. The one mapping every command uses (`ik`, zone coverage,
    /// the dexterity map, picking).
    pub fn unreached(&self) -> Option<Unreached> {
        Some(match self {
            Self::OutOfReach { .. } | Self::NoRealSolution { .. } => Unreached::OutOfReach,
            Self::Unreachable { kind, .. } => match kind {
                UnreachableKind::TooFar => Unreached::OutOfReach,
                UnreachableKind::TooClose | UnreachableKind::InsideOffset => Unreached::TooClose,
            },
            Self::ApproachOutOfPlane { .. } | Self::ApproachImpossible { .. } => {
                Unreached::ApproachImpossible
            }
            Self::OnlyOutsideLimits { .. } => Unreached::JointLimit,
            Self::NotFound { .. } | Self::NotConverged { .. } | Self::VerificationFailed { .. } => {
                Unreached::NotFound
            }
            Self::PitchOnAxis | Self::ZeroApproach => Unreached::ApproachImpossible,
            Self::NotInFamily { .. }
            | Self::WrongJointCount { .. }
            | Self::BadTarget { .. }
            | Self::BadRequest { .. } => return None,
        })
    }
}

/// Why a target is not reachable with its approach inside the joint limits: the one
/// verdict of `ik`, zone coverage, the dexterity map and picking.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Unreached {
    /// Proved beyond the arm's reach, whatever the approach.
    OutOfReach,
    /// Proved inside the folded arm's dead zone (or the lateral-offset cylinder).
    TooClose,
    /// Reachable only with a joint outside its range.
    JointLimit,
    /// Reachable inside the limits, but not with the required approach.
    ApproachImpossible,
    /// No solution found by the search (not proved unreachable).
    NotFound,
}

impl Unreached {
    /// Short name for reports, the words picking reports for the same verdict (`out of
    /// reach`, `too close`, `outside the joint limits`, `approach impossible`, `no IK
    /// solution found`).
    pub fn name(self) -> &'static str {
        match self {
            Self::OutOfReach => "out of reach",
            Self::TooClose => "too close",
            Self::JointLimit => "outside the joint limits",
            Self::ApproachImpossible => "approach impossible",
            Self::NotFound => "no IK solution found",
        }
    }
}

/// Which side of the reachable annulus an unreachable wrist point lies on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum UnreachableKind {
    /// Farther than the stretched arm `L2 + L3`.
    TooFar,
    /// Closer than the folded arm `|L2 - L3|`.
    TooClose,
    /// Inside the cylinder swept by the arm plane's lateral offset.
    InsideOffset,
}

impl std::fmt::Display for UnreachableKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::TooFar => "too far",
            Self::TooClose => "too close",
            Self::InsideOffset => "inside the lateral-offset cylinder",
        })
    }
}

/// The IK error as a sentence with lengths in the model's unit (the error's own
/// `Display` speaks SI): the one wording `ik`, `pick`, coverage and the report use.
pub fn describe_ik_error(model: &Model, e: &IkError) -> String {
    let u = model.display_units().length;
    let (ls, lsym) = (u.from_si(), u.symbol());
    let len = |v: f64| u.format(v);
    match e {
        IkError::Unreachable {
            kind,
            distance_outside,
        } => format!(
            "target unreachable: {kind}, the wrist point is {} outside the reachable annulus",
            len(*distance_outside)
        ),
        IkError::OutOfReach { distance, bound } => format!(
            "target out of reach: {} from the base origin, beyond the arm's longest reach of {}",
            len(*distance),
            len(*bound)
        ),
        IkError::NotFound {
            starts,
            position_error,
            orientation_error,
            ..
        } => format!(
            "no solution found after {starts} numeric starts (best residual {:.3e} {lsym}, {:.3} deg); the target may still be reachable",
            position_error * ls,
            orientation_error.to_degrees()
        ),
        IkError::NotConverged {
            iterations,
            starts,
            position_error,
            orientation_error,
        } => format!(
            "numeric IK did not converge: best residual {:.3e} {lsym}, {orientation_error:.3e} rad after {iterations} iterations from {starts} starts",
            position_error * ls
        ),
        other => other.to_string(),
    }
}
