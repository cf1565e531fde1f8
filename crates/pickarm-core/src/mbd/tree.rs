//! The joint tree of the recursive solver: the parts from ground outward, each with the
//! joint it hangs from (built by `Tree::of` in `recursive.rs`, stored in the mechanism).
use super::element::JointType;
use crate::spatial::Pose;

/// One moving part in the tree: how it hangs from its parent.
#[derive(Debug, Clone)]
pub(crate) struct TreeLink {
    pub(super) part: usize,
    pub(super) parent: usize,
    pub(super) joint: usize,
    pub(super) kind: JointType,
    /// The motion driving the joint (revolute / translational).
    pub(super) motion: Option<usize>,
    /// `parent_from_marker_j` and `child_from_marker_i` (constant).
    pub(super) parent_from_j: Pose,
    pub(super) i_from_child: Pose,
}

/// The parts in order from ground outward, each with the joint it hangs from.
#[derive(Debug, Clone)]
pub(crate) struct Tree {
    pub(super) links: Vec<TreeLink>,
}
