//! The elements of a mechanism, ADAMS-style: parts, markers, joints and motions with
//! their typed ids, in SI units.
use nalgebra::{Matrix3, Vector3};

use super::function::MotionFunction;
use crate::shape::Shape;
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
    /// Shape in world coordinates at the declared (assembly) positions.
    pub(crate) geometry: Option<Shape>,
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
    pub fn geometry(&self) -> Option<&Shape> {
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
