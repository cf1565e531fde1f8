//! The arm of a scenario study as data that design variants edit: a TOML model's spec,
//! or a URDF's links and joints, compiled again for every design (models are immutable).
use std::path::PathBuf;

use toml::Spanned;

use super::variable::{DhField, VariableTarget};
use crate::mbd::{Mechanism, compile_mechanism, mechanism_from_model};
use crate::model::urdf::load::{read_urdf_robot, urdf_chain_path, urdf_robot_model};
use crate::model::urdf::parse::UrdfRobot;
use crate::model::{
    LinkSpec, Model, ModelError, ModelSpec, UrdfOptions, compile, parse_spec, resolve_model_source,
};
use crate::pick::Scenario;
use crate::spatial::Pose;

/// The arm as read from its file.
// One per study, built once and never moved in a loop: the variants' sizes do not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub(crate) enum ArmSource {
    /// A TOML model file (or a built-in).
    Toml {
        /// The file as written.
        spec: Box<ModelSpec>,
        /// Its text and name, for located errors.
        text: String,
        /// The name errors give.
        file: String,
    },
    /// A URDF file.
    Urdf {
        /// Its links and joints as written.
        robot: Box<UrdfRobot>,
        /// Its text (the written variant splices the edited origins into it).
        text: String,
        /// The name errors give.
        file: String,
        /// Where its meshes are looked up.
        dir: Option<PathBuf>,
        /// The scenario's chain selection and tool.
        options: UrdfOptions,
        /// The joints on that chain (indices into `robot.joints`).
        chain: Vec<usize>,
    },
}

/// One edit of the arm: a variable's target and its value in the file's unit.
pub(crate) type ArmEdit<'a> = (&'a VariableTarget, f64);

impl ArmSource {
    /// The scenario's arm (a task that compiled with it, so its options fit).
    pub(crate) fn load(scenario: &Scenario) -> Result<Self, ModelError> {
        let source = resolve_model_source(&scenario.model)?;
        if source.urdf {
            let robot = read_urdf_robot(&source.text, &source.file)?;
            let options = UrdfOptions {
                tip: scenario.tip.clone(),
                base: scenario.base_link.clone(),
                package_paths: Vec::new(),
                tool: scenario.tool,
            };
            let chain = urdf_chain_path(&robot, &source.text, &source.file, &options)?;
            return Ok(Self::Urdf {
                robot: Box::new(robot),
                text: source.text,
                file: source.file,
                dir: source.dir,
                options,
                chain,
            });
        }
        let spec = parse_spec(&source.text, &source.file)?;
        Ok(Self::Toml {
            spec: Box::new(spec),
            text: source.text,
            file: source.file,
        })
    }

    /// Whether the arm is a URDF.
    pub(crate) fn is_urdf(&self) -> bool {
        matches!(self, Self::Urdf { .. })
    }

    /// The index of the URDF joint named `name`, which must lie on the scenario's chain
    /// (a joint off it shapes nothing); the reason when it cannot be varied.
    pub(crate) fn urdf_joint(&self, name: &str) -> Result<usize, String> {
        let Self::Urdf { robot, chain, .. } = self else {
            return Err("the arm is not a URDF".into());
        };
        let excerpt = crate::text::excerpt(name);
        let k = robot
            .joints
            .iter()
            .position(|j| j.name == name)
            .ok_or_else(|| format!("the URDF has no joint named `{excerpt}`"))?;
        if !chain.contains(&k) {
            let on: Vec<&str> = chain
                .iter()
                .map(|&j| robot.joints[j].name.as_str())
                .collect();
            return Err(format!(
                "joint `{excerpt}` is not on the chain the scenario picks ({}): its origin shapes nothing",
                on.join(", ")
            ));
        }
        Ok(k)
    }

    /// The value a target has as written (file units), for arm targets.
    pub(crate) fn written_value(&self, target: &VariableTarget) -> Option<f64> {
        match (self, target) {
            (Self::Toml { spec, .. }, VariableTarget::Dh { link, field }) => {
                let row = spec.robot.as_ref()?.get_ref().links.get(*link)?.get_ref();
                Some(dh_value(row, *field).unwrap_or(0.0))
            }
            (Self::Urdf { robot, .. }, VariableTarget::Origin { joint, field }) => {
                let j = robot.joints.get(*joint)?;
                let k = field.index();
                Some(if k < 3 {
                    j.origin_xyz[k]
                } else {
                    j.origin_rpy[k - 3]
                })
            }
            _ => None,
        }
    }

    /// The arm with `edits` applied, and its load warnings.
    pub(crate) fn model(&self, edits: &[ArmEdit]) -> Result<(Model, Vec<String>), ModelError> {
        match self {
            Self::Toml { spec, text, file } => {
                let spec = edited_spec(spec, edits);
                Ok((compile(&spec, text, file)?, Vec::new()))
            }
            Self::Urdf {
                robot,
                text,
                file,
                dir,
                options,
                ..
            } => {
                let robot = edited_robot(robot, edits);
                urdf_robot_model(&robot, text, file, dir.as_deref(), options)
            }
        }
    }

    /// The mechanism of the arm at `edits` (its parts carry the masses).
    pub(crate) fn mechanism(
        &self,
        model: &Model,
        edits: &[ArmEdit],
    ) -> Result<Mechanism, ModelError> {
        match self {
            Self::Toml { spec, text, file } => {
                let spec = edited_spec(spec, edits);
                Ok(compile_mechanism(&spec, Some(model.clone()), text, file)?.mechanism)
            }
            Self::Urdf { .. } => Ok(mechanism_from_model(model)),
        }
    }

    /// The edited spec (TOML arms) or robot (URDF arms), for the variant's files.
    pub(crate) fn edited(&self, edits: &[ArmEdit]) -> ArmSource {
        match self {
            Self::Toml { spec, text, file } => Self::Toml {
                spec: Box::new(edited_spec(spec, edits)),
                text: text.clone(),
                file: file.clone(),
            },
            Self::Urdf {
                robot,
                text,
                file,
                dir,
                options,
                chain,
            } => Self::Urdf {
                robot: Box::new(edited_robot(robot, edits)),
                text: text.clone(),
                file: file.clone(),
                dir: dir.clone(),
                options: options.clone(),
                chain: chain.clone(),
            },
        }
    }
}

/// A D-H row's value of `field` as written (file units), `None` when not given.
pub(crate) fn dh_value(row: &LinkSpec, field: DhField) -> Option<f64> {
    let slot = match field {
        DhField::A => &row.a,
        DhField::D => &row.d,
        DhField::Alpha => &row.alpha,
        DhField::Theta => &row.theta,
    };
    slot.as_ref().map(|v| *v.get_ref())
}

/// A D-H row's slot of `field`, to set.
fn dh_slot(row: &mut LinkSpec, field: DhField) -> &mut Option<Spanned<f64>> {
    match field {
        DhField::A => &mut row.a,
        DhField::D => &mut row.d,
        DhField::Alpha => &mut row.alpha,
        DhField::Theta => &mut row.theta,
    }
}

/// The TOML spec with the D-H edits put in (spans kept: errors point at the field).
fn edited_spec(spec: &ModelSpec, edits: &[ArmEdit]) -> ModelSpec {
    let mut spec = spec.clone();
    let Some(robot) = spec.robot.as_mut().map(Spanned::get_mut) else {
        return spec;
    };
    for (target, value) in edits {
        let VariableTarget::Dh { link, field } = target else {
            continue;
        };
        let slot = dh_slot(robot.links[*link].get_mut(), *field);
        let span = slot.as_ref().map_or(0..0, |s| s.span());
        *slot = Some(Spanned::new(span, *value));
    }
    spec
}

/// The URDF with the origin edits put in.
fn edited_robot(robot: &UrdfRobot, edits: &[ArmEdit]) -> UrdfRobot {
    let mut robot = robot.clone();
    for (target, value) in edits {
        let VariableTarget::Origin { joint, field } = target else {
            continue;
        };
        let j = &mut robot.joints[*joint];
        let k = field.index();
        if k < 3 {
            j.origin_xyz[k] = *value;
        } else {
            j.origin_rpy[k - 3] = *value;
        }
        j.origin = Pose::from_xyz_rpy(j.origin_xyz, j.origin_rpy);
    }
    robot
}
