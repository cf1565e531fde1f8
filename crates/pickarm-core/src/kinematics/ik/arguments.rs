//! The combinations of inverse-kinematics arguments a front end may give, checked once
//! for the CLI and Python: at most one orientation goal (approach, pitch, full
//! orientation), at most one way of handling a 7-DOF arm's redundant joint, joint
//! weights only with the nearest selection; and, for a request refused by
//! [`IkRequest::validate`](super::IkRequest::validate), the argument to blame.
use super::error::IkError;
use super::request::{Redundancy, Selection};

/// A combination of arguments no request can have. The front end says it with its
/// own argument names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum IkArgumentError {
    /// More than one of an approach, a pitch and a full orientation.
    #[error("give at most one of an approach, a pitch and a full orientation")]
    Orientations,
    /// Both a fixed value and a number of samples of the redundant joint.
    #[error("give at most one of a redundant joint value and a number of its samples")]
    Redundancy,
    /// Joint weights with the shortest-time selection (they weigh the nearest one).
    #[error("the weights are for the nearest selection")]
    WeightsWithShortest,
}

/// Which orientation goal the arguments ask for (the front end then reads that one).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OrientationKind {
    /// None given: position only.
    Free,
    /// An approach direction.
    Approach,
    /// An approach pitch.
    Pitch,
    /// A full orientation (roll, pitch, yaw).
    Rotation,
}

impl OrientationKind {
    /// The goal of the arguments given: at most one of an approach, a pitch and a full
    /// orientation.
    pub fn of(approach: bool, pitch: bool, rotation: bool) -> Result<Self, IkArgumentError> {
        match (approach, pitch, rotation) {
            (false, false, false) => Ok(Self::Free),
            (true, false, false) => Ok(Self::Approach),
            (false, true, false) => Ok(Self::Pitch),
            (false, false, true) => Ok(Self::Rotation),
            _ => Err(IkArgumentError::Orientations),
        }
    }
}

/// The selection rule by name (`nearest`, `shortest`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SelectionRule {
    /// Least weighted joint travel.
    Nearest,
    /// Least time at the joint speed limits.
    Shortest,
}

impl Selection {
    /// The selection of `rule`: `weights` only for [`SelectionRule::Nearest`],
    /// `default_speed` for the joints without a speed limit under
    /// [`SelectionRule::Shortest`].
    pub fn with_rule(
        rule: SelectionRule,
        weights: Option<Vec<f64>>,
        default_speed: f64,
    ) -> Result<Self, IkArgumentError> {
        match rule {
            SelectionRule::Nearest => Ok(Self::Nearest(weights)),
            SelectionRule::Shortest if weights.is_some() => {
                Err(IkArgumentError::WeightsWithShortest)
            }
            SelectionRule::Shortest => Ok(Self::Shortest(default_speed)),
        }
    }
}

impl Redundancy {
    /// The redundant joint held at `fixed`, or sampled at `samples` values: at most
    /// one of them; neither is the default (`None`).
    pub fn of(fixed: Option<f64>, samples: Option<usize>) -> Result<Option<Self>, IkArgumentError> {
        match (fixed, samples) {
            (Some(_), Some(_)) => Err(IkArgumentError::Redundancy),
            (Some(v), None) => Ok(Some(Self::Fixed(v))),
            (None, Some(n)) => Ok(Some(Self::Sampled(n))),
            (None, None) => Ok(None),
        }
    }
}

impl IkError {
    /// For a request error that one argument is to blame for, that argument and what
    /// is wrong with it: `("approach", "the vector has zero length")`.
    pub fn argument_problem(&self) -> Option<(&'static str, &'static str)> {
        match self {
            Self::ZeroApproach => Some(("approach", "the vector has zero length")),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn at_most_one_orientation_goal() {
        assert_eq!(
            OrientationKind::of(false, false, false),
            Ok(OrientationKind::Free)
        );
        assert_eq!(
            OrientationKind::of(true, false, false),
            Ok(OrientationKind::Approach)
        );
        assert_eq!(
            OrientationKind::of(false, true, false),
            Ok(OrientationKind::Pitch)
        );
        assert_eq!(
            OrientationKind::of(false, false, true),
            Ok(OrientationKind::Rotation)
        );
        for (a, p, r) in [
            (true, true, false),
            (true, false, true),
            (false, true, true),
        ] {
            assert_eq!(
                OrientationKind::of(a, p, r),
                Err(IkArgumentError::Orientations)
            );
        }
        assert_eq!(
            OrientationKind::of(true, true, true),
            Err(IkArgumentError::Orientations)
        );
    }

    #[test]
    fn weights_only_for_the_nearest_selection() {
        let w = Some(vec![1.0, 2.0]);
        assert_eq!(
            Selection::with_rule(SelectionRule::Nearest, w.clone(), 1.0),
            Ok(Selection::Nearest(w.clone()))
        );
        assert_eq!(
            Selection::with_rule(SelectionRule::Shortest, None, 2.0),
            Ok(Selection::Shortest(2.0))
        );
        assert_eq!(
            Selection::with_rule(SelectionRule::Shortest, w, 1.0),
            Err(IkArgumentError::WeightsWithShortest)
        );
    }

    #[test]
    fn at_most_one_redundancy_option() {
        assert_eq!(Redundancy::of(None, None), Ok(None));
        assert_eq!(
            Redundancy::of(Some(0.5), None),
            Ok(Some(Redundancy::Fixed(0.5)))
        );
        assert_eq!(
            Redundancy::of(None, Some(8)),
            Ok(Some(Redundancy::Sampled(8)))
        );
        assert_eq!(
            Redundancy::of(Some(0.5), Some(8)),
            Err(IkArgumentError::Redundancy)
        );
    }

    #[test]
    fn a_zero_approach_blames_the_approach() {
        assert_eq!(
            IkError::ZeroApproach.argument_problem(),
            Some(("approach", "the vector has zero length"))
        );
        assert_eq!(IkError::PitchOnAxis.argument_problem(), None);
        let m = crate::model::builtin_model("eggplant").unwrap();
        let zero = super::super::OrientationGoal::Approach(nalgebra::Vector3::zeros());
        let r = super::super::IkRequest::new(&m, nalgebra::Vector3::new(0.3, 0.2, 0.6), zero);
        assert_eq!(r.validate(&m), Err(IkError::ZeroApproach));
    }
}
