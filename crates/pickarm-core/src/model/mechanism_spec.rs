//! The `[mechanism]` and `[simulation]` sections of a model file as written: file units,
//! source spans, nothing checked yet. Compiled by [`crate::mbd::compile_mechanism`].
//!
//! Lengths are in the file's `[units]` length unit, angles in its angle unit, masses in
//! kg, inertias in kg * (length unit)^2, densities in kg/m^3 and gravity in m/s^2.
//! Motion functions are ADAMS expressions (radians unless a number has the `d` suffix;
//! translational motions in the file's length unit).
use serde::Deserialize;
use toml::Spanned;

/// `[mechanism]`: parts, markers, joints and motions.
///
/// With no `parts`, the mechanism is generated from the robot's D-H rows and the
/// `motions` drive the robot's joints by name.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MechanismSpec {
    /// Gravity `[gx, gy, gz]` in m/s^2 (always SI); default `[0, 0, -9.80665]`.
    #[serde(default, deserialize_with = "super::numbers::opt_array")]
    pub gravity: Option<Spanned<[f64; 3]>>,
    /// Height of the floor plane z = floor (length unit), checked for clearance.
    #[serde(default, deserialize_with = "super::numbers::opt_number")]
    pub floor: Option<Spanned<f64>>,
    /// Rigid parts (the part `ground` exists implicitly).
    #[serde(default)]
    pub parts: Vec<Spanned<PartSpec>>,
    /// Marker frames fixed on parts.
    #[serde(default)]
    pub markers: Vec<Spanned<MarkerSpec>>,
    /// Joints between markers.
    #[serde(default)]
    pub joints: Vec<Spanned<MechanismJointSpec>>,
    /// Prescribed joint motions.
    #[serde(default)]
    pub motions: Vec<Spanned<MotionSpec>>,
}

/// `[[mechanism.parts]]`: a rigid part, as assembled.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PartSpec {
    /// Part name (unique; `ground` is reserved).
    pub name: Spanned<String>,
    /// Mass (kg); optional for kinematics, needed for torques.
    #[serde(default, deserialize_with = "super::numbers::opt_number")]
    pub mass: Option<Spanned<f64>>,
    /// Centre of mass in world coordinates at assembly (length unit).
    #[serde(default, deserialize_with = "super::numbers::opt_array")]
    pub cm: Option<Spanned<[f64; 3]>>,
    /// `[Ixx, Iyy, Izz, Ixy, Ixz, Iyz]` about the centre of mass, world axes at assembly,
    /// kg * (length unit)^2.
    #[serde(default, deserialize_with = "super::numbers::opt_array")]
    pub inertia: Option<Spanned<[f64; 6]>>,
    /// Shape, for mass properties (with `density`), floor checks and drawing.
    #[serde(default)]
    pub geometry: Option<Spanned<GeometrySpec>>,
    /// Density (kg/m^3): mass, centre of mass and inertia from the geometry.
    #[serde(default, deserialize_with = "super::numbers::opt_number")]
    pub density: Option<Spanned<f64>>,
}

/// A part's shape: exactly one of `cylinder` or `box`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeometrySpec {
    /// A (possibly hollow) cylinder between two points.
    #[serde(default)]
    pub cylinder: Option<Spanned<CylinderSpec>>,
    /// A rectangular box.
    #[serde(default, rename = "box")]
    pub cuboid: Option<Spanned<BoxSpec>>,
}

/// A cylinder (a tube when `inner_radius` is given), in world coordinates at assembly.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CylinderSpec {
    /// Centre of one end face (length unit).
    #[serde(deserialize_with = "super::numbers::array")]
    pub from: Spanned<[f64; 3]>,
    /// Centre of the other end face (length unit).
    #[serde(deserialize_with = "super::numbers::array")]
    pub to: Spanned<[f64; 3]>,
    /// Outer radius (length unit).
    #[serde(deserialize_with = "super::numbers::number")]
    pub radius: Spanned<f64>,
    /// Inner radius of a tube (length unit), default 0 (solid).
    #[serde(default, deserialize_with = "super::numbers::opt_number")]
    pub inner_radius: Option<Spanned<f64>>,
}

/// A rectangular box, in world coordinates at assembly.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxSpec {
    /// Centre (length unit).
    #[serde(deserialize_with = "super::numbers::array")]
    pub center: Spanned<[f64; 3]>,
    /// Edge lengths along the box axes (length unit).
    #[serde(deserialize_with = "super::numbers::array")]
    pub size: Spanned<[f64; 3]>,
    /// Box axes as roll-pitch-yaw (angle unit), default aligned with the world.
    #[serde(default, deserialize_with = "super::numbers::opt_array")]
    pub rpy: Option<Spanned<[f64; 3]>>,
}

/// `[[mechanism.markers]]`: a frame fixed on a part.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MarkerSpec {
    /// Marker name (unique).
    pub name: Spanned<String>,
    /// The part it is fixed on, or `"ground"`.
    pub part: Spanned<String>,
    /// Origin in world coordinates at assembly (length unit), default zero.
    #[serde(default, deserialize_with = "super::numbers::opt_array")]
    pub position: Option<Spanned<[f64; 3]>>,
    /// Axes as roll-pitch-yaw in world coordinates at assembly (angle unit), default
    /// zero; z is a revolute, cylindrical or translational joint's axis.
    #[serde(default, deserialize_with = "super::numbers::opt_array")]
    pub rpy: Option<Spanned<[f64; 3]>>,
}

/// `[[mechanism.joints]]`: a joint between marker `i` (on the moving part) and `j`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MechanismJointSpec {
    /// Joint name (unique).
    pub name: Spanned<String>,
    /// `fixed`, `revolute`, `translational`, `cylindrical`, `spherical`, `universal` or
    /// `planar`.
    #[serde(rename = "type")]
    pub kind: Spanned<String>,
    /// Marker on the moving part.
    pub i: Spanned<String>,
    /// Marker on the other part (or on ground).
    pub j: Spanned<String>,
    /// Range of the joint displacement `[lower, upper]` (angle or length unit); when
    /// absent, the robot link of the same name gives it.
    #[serde(default, deserialize_with = "super::numbers::opt_limits")]
    pub limits: Option<Spanned<[f64; 2]>>,
}

/// `[[mechanism.motions]]`: a prescribed joint motion.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotionSpec {
    /// Motion name, default `<joint>_motion`.
    #[serde(default)]
    pub name: Option<Spanned<String>>,
    /// The joint it drives.
    pub joint: Spanned<String>,
    /// `displacement` (default), `velocity` or `acceleration`.
    #[serde(default, rename = "type")]
    pub kind: Option<Spanned<String>>,
    /// `rotational` or `translational`; needed only on a cylindrical joint.
    #[serde(default)]
    pub freedom: Option<Spanned<String>>,
    /// ADAMS function expression of `time`.
    pub function: Spanned<String>,
    /// Initial displacement of a velocity or acceleration motion (angle or length unit);
    /// default: the displacement at the declared positions.
    #[serde(default, deserialize_with = "super::numbers::opt_number")]
    pub initial: Option<Spanned<f64>>,
    /// Initial velocity of an acceleration motion (unit per second), default 0.
    #[serde(default, deserialize_with = "super::numbers::opt_number")]
    pub initial_velocity: Option<Spanned<f64>>,
}

/// `[simulation]`: the kinematic run.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulationSpec {
    /// End time (s), default 5.
    #[serde(default, deserialize_with = "super::numbers::opt_number")]
    pub end: Option<Spanned<f64>>,
    /// Number of output steps (the run reports `steps + 1` instants), default 500.
    #[serde(default, deserialize_with = "super::numbers::opt_steps")]
    pub steps: Option<Spanned<i64>>,
    /// Markers whose motion is reported.
    #[serde(default)]
    pub outputs: Option<Spanned<Vec<Spanned<String>>>>,
}
