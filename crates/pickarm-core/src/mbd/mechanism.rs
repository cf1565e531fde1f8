//! The compiled mechanism: parts, markers, joints, motions, in SI units, immutable.
use nalgebra::Vector3;

use super::element::{Joint, JointId, Marker, MarkerId, Motion, MotionId, Part, PartId};
use super::equations::{Equation, Primitive, Source};
use super::tree::Tree;
use crate::model::{DisplayUnits, Model};
use crate::spatial::Pose;

/// Built-in end time of a run (s) when neither the caller nor the model file gives one.
pub const DEFAULT_END_TIME: f64 = 5.0;

/// Built-in number of output steps of a run.
pub const DEFAULT_STEPS: usize = 500;

/// The `[simulation]` settings of a model file: how to run its mechanism, not part of
/// the mechanism itself (defaults [`DEFAULT_END_TIME`], [`DEFAULT_STEPS`], and
/// [`Mechanism::default_outputs`]). [`SimulationSettings::options`] turns them into the
/// [`SimulationOptions`](super::SimulationOptions) that [`simulate`](super::simulate)
/// takes.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationSettings {
    /// End time (s).
    pub end: f64,
    /// Number of output steps.
    pub steps: usize,
    /// Markers whose motion is reported.
    pub outputs: Vec<MarkerId>,
}

impl SimulationSettings {
    /// The built-in settings for `mech`: 5 s, 500 steps, its default outputs.
    pub fn defaults(mech: &Mechanism) -> Self {
        Self {
            end: DEFAULT_END_TIME,
            steps: DEFAULT_STEPS,
            outputs: mech.default_outputs(),
        }
    }
}

/// A model file's mechanism as loaded: the compiled, immutable [`Mechanism`], the run
/// settings of its `[simulation]` section, and the warnings found while loading
/// (likely unit mistakes in motion functions, each located `file:line:column`; URDF
/// chain warnings), rendered for printing. Made by [`LoadedMechanism::load`] /
/// [`LoadedMechanism::parse`] (and [`compile_mechanism`](super::compile_mechanism));
/// [`load_mechanism`](super::load_mechanism) returns the mechanism alone.
#[derive(Debug, Clone)]
pub struct LoadedMechanism {
    /// The compiled mechanism.
    pub mechanism: Mechanism,
    /// The `[simulation]` settings (the defaults where the file gives none).
    pub settings: SimulationSettings,
    /// Load warnings, rendered.
    pub warnings: Vec<String>,
}

/// A compiled multibody mechanism, SI units, immutable (`Send + Sync`). State and
/// scratch live in [`MechanismData`](super::MechanismData); how to run it (end time,
/// steps, output markers) in [`SimulationOptions`](super::SimulationOptions), and
/// what its file said about that in [`LoadedMechanism`].
#[derive(Debug, Clone)]
pub struct Mechanism {
    pub(crate) name: String,
    pub(crate) parts: Vec<Part>,
    pub(crate) markers: Vec<Marker>,
    pub(crate) joints: Vec<Joint>,
    pub(crate) motions: Vec<Motion>,
    pub(crate) gravity: Vector3<f64>,
    pub(crate) floor: Option<f64>,
    pub(crate) display: DisplayUnits,
    pub(crate) robot: Option<Model>,
    pub(crate) generated: bool,
    pub(crate) equations: Vec<Equation>,
    /// Per joint, the primitive measuring its displacement (when it has a freedom).
    pub(crate) measures: Vec<Option<Primitive>>,
    /// The joint tree of the recursive solver, when it applies.
    pub(crate) tree: Option<Tree>,
}

impl Mechanism {
    /// The model's name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Every part, ground first ([`PartId::GROUND`]).
    pub fn parts(&self) -> &[Part] {
        &self.parts
    }
    /// A part.
    pub fn part(&self, id: PartId) -> &Part {
        &self.parts[id.0]
    }
    /// Number of moving parts (all but ground; parts fixed to ground count).
    pub fn moving_parts(&self) -> usize {
        self.parts.len() - 1
    }
    /// Every marker.
    pub fn markers(&self) -> &[Marker] {
        &self.markers
    }
    /// A marker.
    pub fn marker(&self, id: MarkerId) -> &Marker {
        &self.markers[id.0]
    }
    /// Every joint.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }
    /// A joint.
    pub fn joint(&self, id: JointId) -> &Joint {
        &self.joints[id.0]
    }
    /// Every motion.
    pub fn motions(&self) -> &[Motion] {
        &self.motions
    }
    /// Gravity (m/s^2, world).
    pub fn gravity(&self) -> Vector3<f64> {
        self.gravity
    }
    /// Height of the floor plane z = floor (m), if declared.
    pub fn floor(&self) -> Option<f64> {
        self.floor
    }
    /// The units of the model file (for printing).
    pub fn display_units(&self) -> DisplayUnits {
        self.display
    }
    /// The D-H robot of the same file, if it has one.
    pub fn robot(&self) -> Option<&Model> {
        self.robot.as_ref()
    }
    /// Whether the parts, markers and joints were generated from the robot's D-H rows.
    pub fn is_generated(&self) -> bool {
        self.generated
    }
    /// The markers a run reports when nothing else is asked for: the `gripper` marker of
    /// a generated mechanism, else every marker not on ground.
    pub fn default_outputs(&self) -> Vec<MarkerId> {
        match self
            .markers
            .iter()
            .position(|m| m.name == "gripper" && self.generated)
        {
            Some(g) => vec![MarkerId(g)],
            None => (0..self.markers.len())
                .filter(|&k| self.markers[k].part != PartId::GROUND)
                .map(MarkerId)
                .collect(),
        }
    }
    /// Whether the recursive (joint-coordinate) solver applies: an open chain grown
    /// from ground with every revolute and translational joint driven by a
    /// displacement motion ([`Formulation::Auto`](super::Formulation::Auto) then uses it).
    pub fn is_recursive(&self) -> bool {
        self.tree.is_some()
    }
    /// Number of scalar constraint equations (joints, then motions).
    pub fn equation_count(&self) -> usize {
        self.equations.len()
    }
    /// A readable name of equation `k` (`joint `waist`: z_i . x_j`).
    pub fn equation_name(&self, k: usize) -> String {
        self.equations[k].describe(self)
    }
    /// The part called `name`.
    pub fn part_id(&self, name: &str) -> Option<PartId> {
        self.parts.iter().position(|p| p.name == name).map(PartId)
    }
    /// The marker called `name`.
    pub fn marker_id(&self, name: &str) -> Option<MarkerId> {
        self.markers
            .iter()
            .position(|m| m.name == name)
            .map(MarkerId)
    }
    /// The joint called `name`.
    pub fn joint_id(&self, name: &str) -> Option<JointId> {
        self.joints.iter().position(|j| j.name == name).map(JointId)
    }
    /// The motion driving `joint`, if any.
    pub fn motion_of(&self, joint: JointId) -> Option<MotionId> {
        self.motions
            .iter()
            .position(|m| m.joint == joint)
            .map(MotionId)
    }
    /// `world_from_marker` at the declared positions.
    pub fn declared_marker_pose(&self, id: MarkerId) -> Pose {
        let m = &self.markers[id.0];
        self.parts[m.part.0]
            .declared_pose()
            .compose(&m.part_from_marker)
    }
}

impl Equation {
    /// `joint `waist`: z_i . x_j` or `motion `m` (joint `waist`)`.
    fn describe(&self, mech: &Mechanism) -> String {
        match self.source {
            Source::Joint(j) => format!("joint `{}`: {}", mech.joints[j.0].name, self.label),
            Source::Motion(m) => {
                let motion = &mech.motions[m.0];
                format!(
                    "motion `{}` ({} of joint `{}`)",
                    motion.name, self.label, mech.joints[motion.joint.0].name
                )
            }
        }
    }
}
