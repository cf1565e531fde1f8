//! A URDF file or text to a [`Model`] with the load warnings, within the size limits.
use std::path::Path;

use super::chain::urdf_model;
use super::options::UrdfOptions;
use super::parse::{UrdfRobot, parse_urdf};
use crate::model::error::{Locator, ModelError};
use crate::model::robot::Model;
use crate::model::text_file::read_model_text;

/// Parses URDF text and builds the chain `options` selects; `file` names the source in
/// errors and `urdf_dir` is where relative mesh names are looked up. Returns the model
/// and the load warnings (meshes replaced by stand-ins, joints held at 0).
pub fn load_urdf_str(
    text: &str,
    file: &str,
    urdf_dir: Option<&Path>,
    options: &UrdfOptions,
) -> Result<(Model, Vec<String>), ModelError> {
    let robot = read_urdf_robot(text, file)?;
    urdf_robot_model(&robot, text, file, urdf_dir, options)
}

/// The URDF's links and joints as written, within the element limit.
pub(crate) fn read_urdf_robot(text: &str, file: &str) -> Result<UrdfRobot, ModelError> {
    let robot = parse_urdf(&Locator { file, text })?;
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
    Ok(robot)
}

/// The joints (indices into the URDF's joints, fixed ones too) on the chain `options`
/// select: the joints whose origins shape the arm.
pub(crate) fn urdf_chain_path(
    robot: &UrdfRobot,
    text: &str,
    file: &str,
    options: &UrdfOptions,
) -> Result<Vec<usize>, ModelError> {
    super::chain::chain_path(robot, &Locator { file, text }, options)
}

/// The chain `options` selects from a read URDF (design variants edit the joints'
/// origins and build again here); `text` and `file` place errors.
pub(crate) fn urdf_robot_model(
    robot: &UrdfRobot,
    text: &str,
    file: &str,
    urdf_dir: Option<&Path>,
    options: &UrdfOptions,
) -> Result<(Model, Vec<String>), ModelError> {
    let loc = Locator { file, text };
    let (model, warnings) = urdf_model(robot, &loc, urdf_dir, options)?;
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
    let text = read_model_text(path)?;
    load_urdf_str(&text, &file, path.parent(), options)
}
