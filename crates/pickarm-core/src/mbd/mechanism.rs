//! The compiled mechanism: parts, markers, joints, motions, in SI units, immutable.
use nalgebra::{Matrix3, Vector3};

use super::equations::{Equation, Primitive};
use super::function::MotionFunction;
use crate::model::{DisplayUnits, Model};
use crate::spatial::Pose;

macro_rules! typed_id {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub struct $name(pub(crate) usize);
        impl $name {
            /// The index into the mechanism's list.
            pub fn index(self) -> usize {
                self.0
            }
        }
    };
}

typed_id!(
    /// A part of a [`Mechanism`]; [`PartId::GROUND`] is the fixed world.
    PartId
);
typed_id!(
    /// A marker of a [`Mechanism`].
    MarkerId
);
typed_id!(
    /// A joint of a [`Mechanism`].
    JointId
);
typed_id!(
    /// A motion of a [`Mechanism`].
    MotionId
);

impl PartId {
    /// The ground part (index 0), fixed in the world.
    pub const GROUND: PartId = PartId(0);
}

/// A part's shape, in world coordinates at the declared (assembly) positions.
#[derive(Debug, Clone, PartialEq)]
pub enum Geometry {
    /// A cylinder, hollow when `inner_radius > 0` (m).
    Cylinder {
        /// Centre of one end face.
        from: Vector3<f64>,
        /// Centre of the other end face.
        to: Vector3<f64>,
        /// Outer radius.
        radius: f64,
        /// Inner radius (0 for a solid cylinder).
        inner_radius: f64,
    },
    /// A rectangular box.
    Cuboid {
        /// Centre.
        center: Vector3<f64>,
        /// Edge lengths along the box axes.
        size: Vector3<f64>,
        /// Box axes (columns) in world coordinates.
        rotation: Matrix3<f64>,
    },
    /// A sphere.
    Sphere {
        /// Centre.
        center: Vector3<f64>,
        /// Radius.
        radius: f64,
    },
    /// A triangle mesh (URDF `<mesh>`), kept in its own frame.
    Mesh {
        /// `world_from_mesh`.
        pose: Pose,
        /// Scale per mesh axis, applied before `pose`.
        scale: Vector3<f64>,
        /// The triangles, in the mesh frame.
        mesh: std::sync::Arc<crate::model::TriangleMesh>,
    },
    /// Several shapes of one part (a URDF link with several visuals).
    Compound(Vec<Geometry>),
}

/// Where a part's mass properties came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum MassOrigin {
    /// Given in the file: mass, centre of mass, inertia (TOML, or a URDF `<inertial>`).
    Declared,
    /// Computed from the part's geometry and a declared density.
    Density,
    /// Made up: a solid aluminium cylinder along the link, because the file gave none.
    /// Torques computed with such parts are estimates only.
    Default,
}

/// A rigid part. Its body frame has its origin at the centre of mass and the world's
/// axes at the declared positions; poses reported during a run are `world_from_part`.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    pub(crate) name: String,
    pub(crate) mass: Option<f64>,
    pub(crate) cm: Vector3<f64>,
    pub(crate) inertia: Matrix3<f64>,
    pub(crate) geometry: Option<Geometry>,
    pub(crate) mass_origin: MassOrigin,
}

impl Part {
    /// The part's name (`ground` for [`PartId::GROUND`]).
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Mass (kg), if known.
    pub fn mass(&self) -> Option<f64> {
        self.mass
    }
    /// Centre of mass at the declared positions (world, m): the body frame's origin.
    pub fn cm(&self) -> Vector3<f64> {
        self.cm
    }
    /// Inertia about the centre of mass, body (= world at declaration) axes (kg m^2);
    /// zero when unknown.
    pub fn inertia(&self) -> &Matrix3<f64> {
        &self.inertia
    }
    /// Shape at the declared positions (world, m).
    pub fn geometry(&self) -> Option<&Geometry> {
        self.geometry.as_ref()
    }
    /// Where the mass properties came from (declared, density, or made-up default).
    pub fn mass_origin(&self) -> MassOrigin {
        self.mass_origin
    }
    /// `world_from_part` at the declared positions (translation to the cm).
    pub fn declared_pose(&self) -> Pose {
        Pose::from_translation(self.cm)
    }
}

/// A frame fixed on a part.
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    pub(crate) name: String,
    pub(crate) part: PartId,
    pub(crate) part_from_marker: Pose,
}

impl Marker {
    /// The marker's name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The part it is fixed on.
    pub fn part(&self) -> PartId {
        self.part
    }
    /// `part_from_marker` (constant).
    pub fn part_from_marker(&self) -> &Pose {
        &self.part_from_marker
    }
}

/// The kinds of joint, with the number of equations each imposes (ADAMS counts).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum JointType {
    /// Locks all six relative freedoms.
    Fixed,
    /// Rotation about the common z axis of the markers.
    Revolute,
    /// Translation along z_j, no rotation.
    Translational,
    /// Rotation about and translation along z_j.
    Cylindrical,
    /// Coincident origins, free rotation.
    Spherical,
    /// Coincident origins, z_i perpendicular to z_j.
    Universal,
    /// Origin of i in the x-y plane of j, z axes parallel.
    Planar,
}

impl JointType {
    /// Every joint type, in report order.
    pub const ALL: [JointType; 7] = [
        Self::Fixed,
        Self::Revolute,
        Self::Translational,
        Self::Cylindrical,
        Self::Spherical,
        Self::Universal,
        Self::Planar,
    ];
    /// The name used in model files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Fixed => "fixed",
            Self::Revolute => "revolute",
            Self::Translational => "translational",
            Self::Cylindrical => "cylindrical",
            Self::Spherical => "spherical",
            Self::Universal => "universal",
            Self::Planar => "planar",
        }
    }
    /// Parses a model-file name.
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|t| t.name() == s)
    }
    /// Equations (removed freedoms): fixed 6, revolute 5, translational 5, cylindrical 4,
    /// universal 4, spherical 3, planar 3.
    pub fn constraint_count(self) -> usize {
        match self {
            Self::Fixed => 6,
            Self::Revolute | Self::Translational => 5,
            Self::Cylindrical | Self::Universal => 4,
            Self::Spherical | Self::Planar => 3,
        }
    }
    /// The scalar freedom a displacement is measured along, if there is one and it is
    /// unambiguous (cylindrical: the rotation unless a motion says otherwise).
    pub fn natural_freedom(self) -> Option<Freedom> {
        match self {
            Self::Revolute | Self::Cylindrical => Some(Freedom::Rotational),
            Self::Translational => Some(Freedom::Translational),
            _ => None,
        }
    }
}

/// Rotation about or translation along a joint's z axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Freedom {
    /// Rotation of marker i's x axis from marker j's about z_j (rad).
    Rotational,
    /// Displacement of marker i's origin from marker j's along z_j (m).
    Translational,
}

/// A joint between marker `i` (on the moving part) and marker `j`.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    pub(crate) name: String,
    pub(crate) kind: JointType,
    pub(crate) i: MarkerId,
    pub(crate) j: MarkerId,
    pub(crate) freedom: Option<Freedom>,
    pub(crate) limits: [f64; 2],
}

impl Joint {
    /// The joint's name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Its type.
    pub fn kind(&self) -> JointType {
        self.kind
    }
    /// Marker on the moving part.
    pub fn i(&self) -> MarkerId {
        self.i
    }
    /// Marker on the other part.
    pub fn j(&self) -> MarkerId {
        self.j
    }
    /// The scalar displacement reported for this joint, if any.
    pub fn freedom(&self) -> Option<Freedom> {
        self.freedom
    }
    /// `[lower, upper]` range of the displacement (rad or m), infinite when unlimited.
    pub fn limits(&self) -> [f64; 2] {
        self.limits
    }
}

/// What a motion prescribes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MotionType {
    /// The displacement as a function of time.
    Displacement,
    /// The velocity; the displacement is integrated from `initial`.
    Velocity,
    /// The acceleration; integrated twice from `initial` and `initial_velocity`.
    Acceleration,
}

impl MotionType {
    /// The name used in model files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Displacement => "displacement",
            Self::Velocity => "velocity",
            Self::Acceleration => "acceleration",
        }
    }
}

/// A prescribed joint motion (one driver equation).
#[derive(Debug, Clone)]
pub struct Motion {
    pub(crate) name: String,
    pub(crate) joint: JointId,
    pub(crate) kind: MotionType,
    pub(crate) freedom: Freedom,
    pub(crate) function: MotionFunction,
    pub(crate) initial: Option<f64>,
    pub(crate) initial_velocity: f64,
}

impl Motion {
    /// The motion's name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The driven joint.
    pub fn joint(&self) -> JointId {
        self.joint
    }
    /// Displacement, velocity or acceleration.
    pub fn kind(&self) -> MotionType {
        self.kind
    }
    /// Rotational or translational.
    pub fn freedom(&self) -> Freedom {
        self.freedom
    }
    /// The function of time (SI: rad, m, per s, per s^2).
    pub fn function(&self) -> &MotionFunction {
        &self.function
    }
    /// Initial displacement of a velocity / acceleration motion (SI), if given.
    pub fn initial(&self) -> Option<f64> {
        self.initial
    }
    /// Initial velocity of an acceleration motion (SI).
    pub fn initial_velocity(&self) -> f64 {
        self.initial_velocity
    }
}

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

    /// Simulation options with this grid and these outputs, every other option at its
    /// default.
    pub fn options(&self) -> super::SimulationOptions {
        super::SimulationOptions {
            end: Some(self.end),
            steps: Some(self.steps),
            outputs: Some(self.outputs.clone()),
            ..Default::default()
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

impl LoadedMechanism {
    /// A built-in model name or a model-file path (TOML or URDF), with the URDF chain
    /// options; see [`load_mechanism_with`](super::load_mechanism_with).
    pub fn load(
        name_or_path: &str,
        options: &crate::model::UrdfOptions,
    ) -> Result<Self, crate::model::ModelError> {
        super::compile::load(name_or_path, options)
    }

    /// Parses and compiles model-file text (`file` names it in errors); see
    /// [`load_mechanism_str`](super::load_mechanism_str).
    pub fn parse(text: &str, file: &str) -> Result<Self, crate::model::ModelError> {
        super::compile::parse(text, file)
    }

    /// [`verify`](super::verify) of the mechanism, with the load warnings in the report.
    pub fn verify(&self, options: &super::VerifyOptions) -> super::VerifyReport {
        let mut report = super::verify(&self.mechanism, options);
        report.warnings.splice(0..0, self.warnings.iter().cloned());
        report
    }

    /// [`SimulationSettings::options`] of the file's settings.
    pub fn simulation_options(&self) -> super::SimulationOptions {
        self.settings.options()
    }

    /// [`with_default_drive_over`](super::with_default_drive_over) the settings' end
    /// time: a robot's mechanism without motions gets the default sweep over the run.
    pub fn with_default_drive(self) -> (Self, Option<String>) {
        let (mechanism, note) = super::with_default_drive_over(self.mechanism, self.settings.end);
        (
            Self {
                mechanism,
                settings: self.settings,
                warnings: self.warnings,
            },
            note,
        )
    }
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
    pub(crate) tree: Option<super::recursive::Tree>,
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
