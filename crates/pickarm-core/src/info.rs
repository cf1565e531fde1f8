//! A model described as data: what `pickarm info --json` prints (SI throughout). It sits
//! above `model` and `mbd` because it describes both: the chain and, when the file has
//! one, its multibody mechanism's mass properties.
use serde::Serialize;

use crate::mbd::{Mechanism, PartMassProperties, mass_properties_table};
use crate::model::{Convention, DhTable, JointKind, Model, ModelFormat};
use crate::spatial::{Pose, rpy_from_rotation};

/// A rigid transform as URDF writes it: translation (m) and roll-pitch-yaw (rad).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TransformInfo {
    /// `[x, y, z]` (m).
    pub translation: [f64; 3],
    /// `[roll, pitch, yaw]` (rad), `R = Rz(yaw) Ry(pitch) Rx(roll)`.
    pub rpy: [f64; 3],
}

impl From<&Pose> for TransformInfo {
    fn from(p: &Pose) -> Self {
        let t = p.translation;
        Self {
            translation: [t.x, t.y, t.z],
            rpy: rpy_from_rotation(&p.rotation),
        }
    }
}

/// One joint of the chain.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JointInfo {
    /// Name.
    pub name: String,
    /// `revolute` or `prismatic`.
    #[serde(rename = "type")]
    pub kind: JointKind,
    /// `[lower, upper]` (rad or m); `null` for an unlimited joint.
    pub limits: Option<[f64; 2]>,
    /// Speed limit (rad/s or m/s).
    pub max_velocity: Option<f64>,
    /// Acceleration limit (rad/s^2 or m/s^2).
    pub max_acceleration: Option<f64>,
    /// Jerk limit (rad/s^3 or m/s^3).
    pub max_jerk: Option<f64>,
    /// Effort limit (N m or N).
    pub max_effort: Option<f64>,
    /// Axis in the joint frame (unit).
    pub axis: [f64; 3],
    /// Parent joint frame -> joint frame at q = 0.
    pub placement: TransformInfo,
}

/// One D-H row, SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DhRowInfo {
    /// Link length (m).
    pub a: f64,
    /// Link twist (rad).
    pub alpha: f64,
    /// Link offset (m).
    pub d: f64,
    /// Joint offset (rad).
    pub theta: f64,
}

/// The D-H table forward kinematics uses.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DhInfo {
    /// `standard` or `modified`.
    pub convention: Convention,
    /// Whether the rows were converted from the chain (URDF) rather than given.
    pub derived: bool,
    /// Rows, base first.
    pub rows: Vec<DhRowInfo>,
    /// World -> frame 0.
    pub base: TransformInfo,
    /// Frame n -> gripper.
    pub tool: TransformInfo,
}

impl DhInfo {
    fn of(table: &DhTable, derived: bool) -> Self {
        Self {
            convention: table.convention(),
            derived,
            rows: table
                .rows()
                .iter()
                .map(|r| DhRowInfo {
                    a: r.a(),
                    alpha: r.alpha(),
                    d: r.d(),
                    theta: r.theta(),
                })
                .collect(),
            base: table.world_from_base().into(),
            tool: table.last_from_gripper().into(),
        }
    }
}

/// Everything `info` reports about a model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelInfo {
    /// Model name.
    pub model: String,
    /// `toml` or `urdf`.
    pub format: ModelFormat,
    /// The unit lengths are displayed in (`mm` or `m`); JSON values are SI.
    pub length_unit: &'static str,
    /// The unit angles are displayed in (`deg` or `rad`).
    pub angle_unit: &'static str,
    /// Both display units, for rendering ([`ModelInfo::to_text`]).
    #[serde(skip)]
    pub units: crate::model::DisplayUnits,
    /// Degrees of freedom.
    pub dof: usize,
    /// Base frame (URDF base link; `base`).
    pub base: String,
    /// Gripper frame (URDF tip link; `gripper`).
    pub tip: String,
    /// Joints in chain order, base to tip.
    pub joints: Vec<JointInfo>,
    /// Last joint frame -> gripper.
    pub tool: TransformInfo,
    /// The D-H table (given or converted); `null` when the chain has no accurate one.
    pub dh: Option<DhInfo>,
    /// Whether the closed-form inverse kinematics applies.
    pub analytic_ik: bool,
    /// The closed-form family, when it applies.
    pub analytic_family: Option<String>,
    /// Why it does not apply.
    pub analytic_reason: Option<String>,
    /// Upper bound of the reach from the base origin (m).
    pub reach: f64,
    /// Mass properties of every moving part of the mechanism.
    pub parts: Vec<PartMassProperties>,
    /// Whether any part's mass properties were made up from defaults.
    pub default_masses: bool,
}

/// The description of `model` (and its mechanism's parts, when given).
pub fn model_info(model: &Model, mechanism: Option<&Mechanism>) -> ModelInfo {
    let units = model.display_units();
    let family = model.analytic_family();
    let arm = family.is_some();
    let parts = mechanism.map(mass_properties_table).unwrap_or_default();
    ModelInfo {
        model: model.name().to_string(),
        format: model.format().clone(),
        length_unit: units.length.symbol(),
        angle_unit: units.angle.symbol(),
        units,
        dof: model.dof(),
        base: model.base_link().to_string(),
        tip: model.tip_link().to_string(),
        joints: model
            .joints()
            .iter()
            .map(|j| JointInfo {
                name: j.name().to_string(),
                kind: j.kind(),
                limits: (!j.is_unlimited()).then(|| j.limits()),
                max_velocity: j.max_velocity(),
                max_acceleration: j.max_acceleration(),
                max_jerk: j.max_jerk(),
                max_effort: j.max_effort(),
                axis: [j.axis().x, j.axis().y, j.axis().z],
                placement: j.parent_from_joint().into(),
            })
            .collect(),
        tool: model.last_from_gripper().into(),
        dh: match model.dh_given() {
            Some(t) => Some(DhInfo::of(t, false)),
            None => model.dh().map(|t| DhInfo::of(t, true)),
        },
        analytic_ik: arm,
        analytic_family: family,
        analytic_reason: (!arm).then(|| model.analytic_reason().to_string()),
        reach: model.reach_bound(),
        default_masses: parts
            .iter()
            .any(|p| p.origin == crate::mbd::MassOrigin::Default),
        parts,
    }
}
