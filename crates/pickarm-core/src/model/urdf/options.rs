//! What to cut out of a URDF tree and where its meshes are: the `--tip`, `--base`,
//! `--package-path` and `--tool` options.
use std::path::PathBuf;

use crate::spatial::Pose;

/// How to cut a chain out of a URDF tree, and where its meshes are.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct UrdfOptions {
    /// The end link (default: the only end link of the longest chain of movable joints).
    pub tip: Option<String>,
    /// The base link (default: the root link).
    pub base: Option<String>,
    /// Directories `package://PKG/...` mesh names are looked up in (as `DIR/PKG/...`,
    /// then `DIR/...`).
    pub package_paths: Vec<PathBuf>,
    /// A tool frame beyond the tip link (`tip_from_tool`, SI): the gripper frame the
    /// kinematics and every verdict use, for arms whose approach is not the tip's z axis
    /// (Kinova's end effector approaches along its x). The frame is named
    /// `<tip>_tool`.
    pub tool: Option<Pose>,
}
