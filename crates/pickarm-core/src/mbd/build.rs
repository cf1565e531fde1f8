//! Building a [`Mechanism`] from its parts (shared by the model-file compiler and the
//! D-H conversion), and the automatic mechanism of a D-H robot.
use nalgebra::{Matrix3, Vector3};

use super::element::MassOrigin;
use super::element::{
    Freedom, Joint, JointId, JointType, Marker, MarkerId, Motion, MotionId, MotionType, Part,
    PartId,
};
use super::equations::{MarkerGeom, Source, displacement_primitive, joint_equations};
use super::function::MotionFunction;
use super::mechanism::DEFAULT_END_TIME;
use super::mechanism::{LoadedMechanism, Mechanism};
use crate::kinematics::gripper_pose;
use crate::model::{
    Body, DisplayUnits, Joint as RobotJoint, JointKind, Model, Visual, rotation_z_to,
};
use crate::shape::Shape;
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

/// Everything besides the draft that a mechanism carries (run settings and load
/// warnings are not part of it: see [`super::LoadedMechanism`]).
pub(crate) struct Settings {
    pub name: String,
    pub gravity: V3,
    pub floor: Option<f64>,
    pub display: DisplayUnits,
    pub robot: Option<Model>,
    pub generated: bool,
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
                mass_origin: MassOrigin::Declared,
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
        let mut mech = Mechanism {
            name: s.name,
            parts: self.parts,
            markers,
            joints: self.joints,
            motions: self.motions,
            gravity: s.gravity,
            floor: s.floor,
            display: s.display,
            robot: s.robot,
            generated: s.generated,
            equations,
            measures,
            tree: None,
        };
        mech.tree = super::tree::Tree::of(&mech);
        mech
    }
}

impl Mechanism {
    /// This mechanism with `added` (world axes and position at the declared
    /// configuration) combined into part `id` by the parallel-axis theorem: a gripper or
    /// a payload carried by the arm, as a parameter of the run rather than an edit of the
    /// model file. Markers stay where they are in the world (the part's frame follows its
    /// new centre of mass); the equations and the recursive tree are compiled again.
    /// Works alike for every model format. `id` must not be ground.
    pub fn with_added_mass(&self, id: PartId, added: &crate::model::Inertial) -> Mechanism {
        assert!(id != PartId::GROUND, "ground carries no mass");
        let mut parts = self.parts.clone();
        let markers: Vec<(String, PartId, Pose)> = self
            .markers
            .iter()
            .map(|m| {
                let world = self.parts[m.part.0]
                    .declared_pose()
                    .compose(&m.part_from_marker);
                (m.name.clone(), m.part, world)
            })
            .collect();
        let p = &mut parts[id.0];
        let own = crate::model::Inertial {
            mass: p.mass.unwrap_or(0.0),
            cm: p.cm,
            inertia: p.inertia,
        };
        let total = own.combine(added);
        p.mass = Some(total.mass);
        p.cm = total.cm;
        p.inertia = total.inertia;
        Draft {
            parts,
            markers,
            joints: self.joints.clone(),
            motions: self.motions.clone(),
        }
        .finish(Settings {
            name: self.name.clone(),
            gravity: self.gravity,
            floor: self.floor,
            display: self.display,
            robot: self.robot.clone(),
            generated: self.generated,
        })
    }
}

/// The parts, markers and joints of a robot chain at its zero configuration: one part
/// per moving body, markers `<joint>_i` / `<joint>_j` at each joint (z along the joint
/// axis, x fixed so the joint displacement equals the joint value), revolute or
/// translational joints with the robot's limits, and a marker `gripper` at the tool
/// frame. No motions.
///
/// A body's mass properties are its URDF `<inertial>` when it has one; otherwise the
/// part is a solid aluminium cylinder from its joint to the next joint (or a short one
/// along the axis when they coincide), marked [`MassOrigin::Default`]. Its shape is the
/// body's visuals (a mesh that could not be loaded is replaced by that cylinder), else
/// the cylinder. Returns the draft and its warnings.
pub(crate) fn draft_from_model(model: &Model) -> (Draft, Vec<String>) {
    let n = model.dof();
    let zero = model.zero_configuration();
    let frames = model.joint_frames(&zero);
    let gripper = gripper_pose(model, &zero);
    let radius = (model.reach_bound() / 40.0).clamp(0.005, 0.05);
    let mut draft = Draft::with_ground();
    let mut stand_ins = 0usize;
    let base_pose = *model.world_from_base();
    let base_visuals =
        visuals_geometry(&model.bodies()[0].visuals, &base_pose, None, &mut stand_ins);
    draft.parts[0].geometry = base_visuals;
    for (i, joint) in model.joints().iter().enumerate() {
        let jf = frames[i];
        let at = Pose::new(jf.rotation * rotation_z_to(joint.axis()), jf.translation);
        let next = if i + 1 < n {
            frames[i + 1].translation
        } else {
            gripper.translation
        };
        let cylinder = link_cylinder(&at, next, radius);
        let body = &model.bodies()[i + 1];
        let part = body_part(body, joint.name(), &jf, cylinder, &mut stand_ins);
        draft.parts.push(part);
        push_chain_joint(&mut draft, joint, i, at);
    }
    draft.markers.push(("gripper".into(), PartId(n), gripper));
    // The loader already warned about the meshes it could not load.
    let warnings = Vec::new();
    (draft, warnings)
}

/// The stand-in shape of a link: a solid cylinder from its joint origin to the next
/// one, or a short one along the joint axis when the two coincide (a zero-length
/// cylinder has no mass).
fn link_cylinder(at: &Pose, next: V3, radius: f64) -> Shape {
    let (from, to) = if (next - at.translation).norm() > 1e-9 {
        (at.translation, next)
    } else {
        let z = at.rotation.column(2).into_owned();
        (at.translation - z * radius, at.translation + z * radius)
    };
    Shape::Cylinder {
        from,
        to,
        radius,
        inner_radius: 0.0,
    }
}

/// The part of a moving body: its `<inertial>` in world coordinates at `jf` when it has
/// one, else aluminium filling `cylinder`; shaped by its visuals, else the cylinder;
/// named after the body, else `<joint>_link`.
fn body_part(
    body: &Body,
    joint_name: &str,
    jf: &Pose,
    cylinder: Shape,
    stand_ins: &mut usize,
) -> Part {
    let (mass, cm, inertia, mass_origin) = match &body.inertial {
        Some(inertial) => {
            let w = inertial.transformed(jf);
            (w.mass, w.cm, w.inertia, MassOrigin::Declared)
        }
        None => {
            let mp = cylinder.mass_properties(ALUMINIUM_DENSITY);
            (mp.mass, mp.cm, mp.inertia, MassOrigin::Default)
        }
    };
    let geometry =
        visuals_geometry(&body.visuals, jf, Some(&cylinder), stand_ins).or(Some(cylinder));
    Part {
        name: if body.name.is_empty() {
            format!("{joint_name}_link")
        } else {
            body.name.clone()
        },
        mass: Some(mass),
        cm,
        inertia,
        geometry,
        mass_origin,
    }
}

/// Robot joint `i` between parts `i + 1` and `i`: markers `<joint>_i` on the child and
/// `<joint>_j` on the parent, both at `at` (so the joint starts closed), and a
/// revolute or translational joint with the robot's limits.
fn push_chain_joint(draft: &mut Draft, joint: &RobotJoint, i: usize, at: Pose) {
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

/// The world-coordinate shape of a body's visuals at the declared positions
/// (`world_from_body`); meshes that were not loaded become `stand_in` (counted).
fn visuals_geometry(
    visuals: &[Visual],
    world_from_body: &Pose,
    stand_in: Option<&Shape>,
    stand_ins: &mut usize,
) -> Option<Shape> {
    let mut shapes = Vec::new();
    for v in visuals {
        match &v.shape {
            Shape::Mesh { mesh: None, .. } => {
                *stand_ins += 1;
                if let Some(g) = stand_in {
                    if !shapes.contains(g) {
                        shapes.push(g.clone());
                    }
                }
            }
            _ => shapes.push(v.shape_in(world_from_body)),
        }
    }
    match shapes.len() {
        0 => None,
        1 => shapes.pop(),
        _ => Some(Shape::Compound(shapes)),
    }
}

/// The automatic mechanism of a robot chain (see `draft_from_model`): parts, markers
/// and joints generated from the chain, standard gravity, no floor, no motions (so it
/// has as many degrees of freedom as the robot has joints until motions are added in
/// the model file's `[mechanism]`), output marker `gripper`.
pub fn mechanism_from_model(model: &Model) -> Mechanism {
    let (draft, _warnings) = draft_from_model(model);
    draft.finish(Settings {
        name: model.name().to_string(),
        gravity: V3::from(STANDARD_GRAVITY),
        floor: None,
        display: model.display_units(),
        robot: Some(model.clone()),
        generated: true,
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

/// A rest-to-rest cosine move from 0 to `amplitude` over `duration` seconds, then held:
/// `f = A (1 - cos(pi t / T)) / 2` (zero velocity at both ends).
#[derive(Debug, Clone, Copy)]
struct CosineMove {
    amplitude: f64,
    duration: f64,
}

impl super::function::TimeFunction for CosineMove {
    fn eval(&self, time: f64) -> Result<[f64; 3], String> {
        let (a, t) = (self.amplitude, self.duration);
        if time >= t {
            return Ok([a, 0.0, 0.0]);
        }
        let w = std::f64::consts::PI / t;
        let (s, c) = (w * time.max(0.0)).sin_cos();
        Ok([a * (1.0 - c) / 2.0, a * w * s / 2.0, a * w * w * c / 2.0])
    }
}

/// The default drive of a generated mechanism that has no motions: every joint moves
/// from its zero value by a smooth rest-to-rest cosine move over `duration` seconds, to
/// 45 deg (revolute) or 0.1 m (prismatic) toward its farther limit, at most 90 % of the
/// way to it. Used by `simulate` so a URDF or D-H arm without drives can be simulated.
pub fn sweep_motions(mech: &Mechanism, duration: f64) -> Mechanism {
    let mut out = mech.clone();
    out.motions = (0..mech.joints.len())
        .filter_map(|k| {
            let j = &mech.joints[k];
            let freedom = j.freedom?;
            let step = match freedom {
                Freedom::Rotational => std::f64::consts::FRAC_PI_4,
                Freedom::Translational => 0.1,
            };
            let [lo, hi] = j.limits;
            let (room, sign) = if hi.max(0.0) >= (-lo).max(0.0) {
                (hi.max(0.0), 1.0)
            } else {
                ((-lo).max(0.0), -1.0)
            };
            let amplitude = sign * step.min(0.9 * room);
            let unit = match freedom {
                Freedom::Rotational => "rad",
                Freedom::Translational => "m",
            };
            Some(Motion {
                name: format!("{}_motion", j.name),
                joint: JointId(k),
                kind: MotionType::Displacement,
                freedom,
                function: MotionFunction::new(
                    format!("{amplitude:.6} {unit} * (1 - cos(pi*time/{duration}))/2"),
                    1.0,
                    std::sync::Arc::new(CosineMove {
                        amplitude,
                        duration,
                    }),
                ),
                initial: None,
                initial_velocity: 0.0,
            })
        })
        .collect();
    rebuild(out)
}

/// A mechanism ready to simulate: a robot's mechanism without motions (generated, or
/// with parts whose joints are the robot's) gets the [`sweep_motions`] over
/// `duration` seconds (the run's end time), with a note saying so; any other one is
/// returned as it is.
pub fn with_default_drive_over(mech: Mechanism, duration: f64) -> (Mechanism, Option<String>) {
    let chain_joints = mech.robot.as_ref().is_some_and(|robot| {
        mech.joints
            .iter()
            .filter(|j| j.freedom.is_some())
            .all(|j| robot.joint_index(&j.name).is_some())
    });
    if !(mech.motions.is_empty() && chain_joints) {
        return (mech, None);
    }
    let driven = sweep_motions(&mech, duration);
    let note = format!(
        "the model has no motions: every joint is driven by a smooth rest-to-rest move over {duration} s \
         (45 deg or 0.1 m toward its farther limit); add [[mechanism.motions]] or use `traj` for your own"
    );
    (driven, Some(note))
}

/// [`with_default_drive_over`] the built-in run of [`DEFAULT_END_TIME`] s (for a
/// mechanism loaded without its settings; [`super::LoadedMechanism::with_default_drive`]
/// sweeps over the file's end time).
pub fn with_default_drive(mech: Mechanism) -> (Mechanism, Option<String>) {
    with_default_drive_over(mech, DEFAULT_END_TIME)
}

/// Recompiles the equations of a mechanism whose motions changed.
pub(crate) fn rebuild(mech: Mechanism) -> Mechanism {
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
        display: mech.display,
        robot: mech.robot,
        generated: mech.generated,
    })
}

impl LoadedMechanism {
    /// [`with_default_drive_over`] the settings' end time: a robot's mechanism without
    /// motions gets the default sweep over the run.
    pub fn with_default_drive(self) -> (Self, Option<String>) {
        let (mechanism, note) = with_default_drive_over(self.mechanism, self.settings.end);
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
