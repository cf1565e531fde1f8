//! URDF import: a URDF file's chain from a base link to a tip link, as a [`Model`].
//!
//! Fixed joints are merged into the placements of the movable joints after them (or
//! into the tool); `continuous` joints are revolute joints without limits; `<limit>`
//! gives the range, `velocity` and `effort`. Mimic, floating and planar joints on the
//! chain are errors naming the joint; joints off the chain (fingers) are held at 0 and
//! ride with their bodies, with a warning. Every body (the links rigidly attached behind
//! one movable joint) carries the merged `<inertial>` (parallel-axis theorem) and the
//! visuals and collisions; STL meshes are loaded when found (`package://` against the
//! package paths, relative names against the URDF's folder), other meshes are drawn as
//! stand-ins with one warning. Lengths are metres, angles radians.
//!
//! Read but not used: `<dynamics>`, `<calibration>`, `<safety_controller>`,
//! `<transmission>`, `<gazebo>`, collision materials.

mod chain;
mod mesh;
mod parse;

use std::path::Path;

pub use chain::UrdfOptions;
pub use mesh::{MAX_MESH_BYTES, parse_stl, read_stl, resolve_mesh};

use super::Model;
use super::error::{Locator, ModelError};

/// Parses URDF text and builds the chain `options` selects; `file` names the source in
/// errors and `urdf_dir` is where relative mesh names are looked up. Returns the model
/// and the load warnings (meshes replaced by stand-ins, joints held at 0).
pub fn load_urdf_str(
    text: &str,
    file: &str,
    urdf_dir: Option<&Path>,
    options: &UrdfOptions,
) -> Result<(Model, Vec<String>), ModelError> {
    let loc = Locator { file, text };
    let robot = parse::parse_urdf(&loc)?;
    let elements = robot.links.len() + robot.joints.len();
    if elements > crate::limits::MAX_URDF_ELEMENTS {
        return Err(ModelError::Chain {
            file: file.to_string(),
            message: crate::limits::exceeded(
                "the number of links and joints",
                elements,
                crate::limits::MAX_URDF_ELEMENTS,
            ),
        });
    }
    let (model, warnings) = chain::urdf_model(&robot, &loc, urdf_dir, options)?;
    if model.dof() > crate::limits::MAX_JOINTS {
        return Err(ModelError::Chain {
            file: file.to_string(),
            message: crate::limits::exceeded(
                "the number of movable joints of the chain",
                model.dof(),
                crate::limits::MAX_JOINTS,
            ),
        });
    }
    Ok((model, warnings))
}

/// Reads a URDF file (see [`load_urdf_str`]).
pub fn load_urdf_file(
    path: &Path,
    options: &UrdfOptions,
) -> Result<(Model, Vec<String>), ModelError> {
    let file = path.display().to_string();
    let text = super::compile::read_model_text(path)?;
    load_urdf_str(&text, &file, path.parent(), options)
}
