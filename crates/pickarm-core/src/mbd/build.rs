//! Building a [`Mechanism`] from its parts (shared by the model-file compiler and the
//! D-H conversion), and the automatic mechanism of a D-H robot.
use nalgebra::{Matrix3, Vector3};

use super::equations::{MarkerGeom, Source, displacement_primitive, joint_equations};
use super::function::MotionFunction;
use super::mechanism::{
    Freedom, Geometry, Joint, JointId, JointType, Marker, MarkerId, Mechanism, Motion, MotionId,
    MotionType, Part, PartId, SimulationSettings,
};
use crate::kinematics::{KinematicsData, compute_forward_kinematics, get_frame, get_gripper_pose};
use crate::model::{Convention, DisplayUnits, JointKind, Model};
use crate::spatial::Pose;

type V3 = Vector3<f64>;

/// Standard gravity, -z (m/s^2).
pub const STANDARD_GRAVITY: [f64; 3] = [0.0, 0.0, -9.80665];

/// Density of aluminium (kg/m^3), used for the parts of generated mechanisms.
pub const ALUMINIUM_DENSITY: f64 = 2700.0;

/// A mechanism under construction: markers still in world coordinates.
#[derive(Debug, Clone, Default)]
pub(crate) struct Draft {
    pub parts: Vec<Part>,
    pub markers: Vec<(String, PartId, Pose)>,
    pub joints: Vec<Joint>,
    pub motions: Vec<Motion>,
}

/// Everything besides the draft that a mechanism carries.
pub(crate) struct Settings {
    pub name: String,
    pub gravity: V3,
    pub floor: Option<f64>,
    pub end: f64,
    pub steps: usize,
    pub outputs: Option<Vec<MarkerId>>,
    pub display: DisplayUnits,
    pub robot: Option<Model>,
    pub from_dh: bool,
    pub warnings: Vec<String>,
}

impl Draft {
    /// A draft holding only ground.
    pub(crate) fn with_ground() -> Self {
        Self {
            parts: vec![Part {
                name: "ground".into(),
                mass: None,
                cm: V3::zeros(),
                inertia: Matrix3::zeros(),
                geometry: None,
            }],
            ..Self::default()
        }
    }

    pub(crate) fn marker_id(&self, name: &str) -> Option<MarkerId> {
        self.markers.iter().position(|m| m.0 == name).map(MarkerId)
    }

    /// Compiles the equations and finishes the mechanism.
    pub(crate) fn finish(self, s: Settings) -> Mechanism {
        let markers: Vec<Marker> = self
            .markers
            .into_iter()
            .map(|(name, part, world)| {
                let part_from_marker = self.parts[part.0].declared_pose().inverse().compose(&world);
                Marker {
                    name,
                    part,
                    part_from_marker,
                }
            })
            .collect();
        let geom = |m: MarkerId| {
            let mk = &markers[m.0];
            let r = mk.part_from_marker.rotation;
            MarkerGeom {
                part: mk.part.0,
                pos: mk.part_from_marker.translation,
                x: r.column(0).into_owned(),
                y: r.column(1).into_owned(),
                z: r.column(2).into_owned(),
            }
        };
        let mut equations = Vec::new();
        let mut measures = Vec::new();
        for (k, j) in self.joints.iter().enumerate() {
            let (gi, gj) = (geom(j.i), geom(j.j));
            equations.extend(joint_equations(j.kind, JointId(k), &gi, &gj));
            measures.push(j.freedom.map(|f| displacement_primitive(f, &gi, &gj)));
        }
        for (k, m) in self.motions.iter().enumerate() {
            let j = &self.joints[m.joint.0];
            let prim = displacement_primitive(m.freedom, &geom(j.i), &geom(j.j));
            let label = match m.freedom {
                Freedom::Rotational => "rotation",
                Freedom::Translational => "translation",
            };
            equations.push(super::equations::Equation {
                source: Source::Motion(MotionId(k)),
                label,
                prim,
            });
        }
        let outputs = s.outputs.unwrap_or_else(|| {
            match markers
                .iter()
                .position(|m| m.name == "gripper" && s.from_dh)
            {
                Some(g) => vec![MarkerId(g)],
                None => (0..markers.len())
                    .filter(|&k| markers[k].part != PartId::GROUND)
                    .map(MarkerId)
                    .collect(),
            }
        });
        Mechanism {
            name: s.name,
            parts: self.parts,
            markers,
            joints: self.joints,
            motions: self.motions,
            gravity: s.gravity,
            floor: s.floor,
            simulation: SimulationSettings {
                end: s.end,
                steps: s.steps,
                outputs,
            },
            display: s.display,
            robot: s.robot,
            from_dh: s.from_dh,
            warnings: s.warnings,
            equations,
            measures,
        }
    }
}

/// The parts, markers and joints of a D-H robot at its zero configuration: one part
/// per link (a solid aluminium cylinder from the joint's origin to the next joint's, or
/// a short one along the axis when they coincide), markers `<joint>_i` / `<joint>_j`
/// at each joint axis (z along the axis, x along the D-H x so the joint displacement
/// equals the joint value), revolute or translational joints with the robot's limits,
/// and a marker `gripper` at the tool frame. No motions.
pub(crate) fn draft_from_dh(model: &Model) -> Draft {
    let n = model.dof();
    let mut kd = KinematicsData::new(model);
    compute_forward_kinematics(model, &mut kd, &model.zero_configuration());
    let axis_frame = |i: usize| -> Pose {
        match model.convention() {
            Convention::Standard => *get_frame(&kd, i),
            Convention::Modified => *get_frame(&kd, i + 1),
        }
    };
    let gripper = *get_gripper_pose(&kd);
    let radius = (model.reach_bound() / 40.0).clamp(0.005, 0.05);
    let mut draft = Draft::with_ground();
    for (i, joint) in model.joints().iter().enumerate() {
        let at = axis_frame(i);
        let next = if i + 1 < n {
            axis_frame(i + 1).translation
        } else {
            gripper.translation
        };
        let (from, to) = if (next - at.translation).norm() > 1e-9 {
            (at.translation, next)
        } else {
            let z = at.rotation.column(2).into_owned();
            (at.translation - z * radius, at.translation + z * radius)
        };
        let geometry = Geometry::Cylinder {
            from,
            to,
            radius,
            inner_radius: 0.0,
        };
        let mp = geometry.mass_properties(ALUMINIUM_DENSITY);
        draft.parts.push(Part {
            name: format!("{}_link", joint.name()),
            mass: Some(mp.mass),
            cm: mp.cm,
            inertia: mp.inertia,
            geometry: Some(geometry),
        });
        let (part, parent) = (PartId(i + 1), PartId(i));
        let mi = MarkerId(draft.markers.len());
        draft
            .markers
            .push((format!("{}_i", joint.name()), part, at));
        draft
            .markers
            .push((format!("{}_j", joint.name()), parent, at));
        let (kind, freedom) = match joint.kind() {
            JointKind::Revolute => (JointType::Revolute, Freedom::Rotational),
            JointKind::Prismatic => (JointType::Translational, Freedom::Translational),
        };
        draft.joints.push(Joint {
            name: joint.name().to_string(),
            kind,
            i: mi,
            j: MarkerId(mi.0 + 1),
            freedom: Some(freedom),
            limits: joint.limits(),
        });
    }
    draft.markers.push(("gripper".into(), PartId(n), gripper));
    draft
}

/// The automatic mechanism of a D-H robot (see the module docs): parts, markers and
/// joints generated from the rows, standard gravity, no floor, no motions (so it has
/// as many degrees of freedom as the robot has joints until motions are added in the
/// model file's `[mechanism]`), output marker `gripper`.
pub fn mechanism_from_dh(model: &Model) -> Mechanism {
    draft_from_dh(model).finish(Settings {
        name: model.name().to_string(),
        gravity: V3::from(STANDARD_GRAVITY),
        floor: None,
        end: 5.0,
        steps: 500,
        outputs: None,
        display: model.display_units(),
        robot: Some(model.clone()),
        from_dh: true,
        warnings: Vec::new(),
    })
}

/// Zero-displacement motions on every joint of a generated mechanism (holds the arm
/// still in its zero pose: useful for a static torque check).
pub fn hold_still(mech: &Mechanism) -> Mechanism {
    let mut out = mech.clone();
    out.motions = (0..mech.joints.len())
        .filter_map(|k| {
            let j = &mech.joints[k];
            j.freedom.map(|freedom| Motion {
                name: format!("{}_motion", j.name),
                joint: JointId(k),
                kind: MotionType::Displacement,
                freedom,
                function: MotionFunction::zero(),
                initial: None,
                initial_velocity: 0.0,
            })
        })
        .collect();
    rebuild(out)
}

/// Recompiles the equations of a mechanism whose motions changed.
fn rebuild(mech: Mechanism) -> Mechanism {
    let markers = mech
        .markers
        .iter()
        .map(|m| {
            (
                m.name.clone(),
                m.part,
                mech.parts[m.part.0]
                    .declared_pose()
                    .compose(&m.part_from_marker),
            )
        })
        .collect();
    let draft = Draft {
        parts: mech.parts,
        markers,
        joints: mech.joints,
        motions: mech.motions,
    };
    draft.finish(Settings {
        name: mech.name,
        gravity: mech.gravity,
        floor: mech.floor,
        end: mech.simulation.end,
        steps: mech.simulation.steps,
        outputs: Some(mech.simulation.outputs),
        display: mech.display,
        robot: mech.robot,
        from_dh: mech.from_dh,
        warnings: mech.warnings,
    })
}
