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
         (a 4-DOF arm can only approach within that plane)",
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
    /// Whether the target is out of reach (as opposed to the solver failing or the
    /// request being malformed): what `"reachable": false` means.
    pub fn is_unreachable(&self) -> bool {
        matches!(
            self,
            Self::Unreachable { .. }
                | Self::NoRealSolution { .. }
                | Self::ApproachOutOfPlane { .. }
        )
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
